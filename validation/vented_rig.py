"""An assumed rig inside the planing law's domain with the tank cavity vented: the rule and its sweep (docs/rig-runs.md
section 29; a study, nothing adopted by it).

docs/rig-runs.md section 28 found the model's closed tank cavity reaching the free surface, and wrote down what adopting
the vented reading (``cavity_pressure_mode = 3``, p_c = p_atm) would take first: section 20's domain criterion re-run
with the vented cavity, over the pivot and the diameter and, since the vented 40 deg cavity is 0.92 m long at 7 m/s,
the model's length as well; the rig chosen as section 21 says. This module is that rule.

The rule (written down, and committed, before the sweep was run):

* Geometries: every model length of :data:`LENGTHS` (0.6-1.2 m) x pivot of :data:`PIVOT_FRACTIONS` (the section 20
  grid's 0.60 / 0.55 / 0.50 / 0.45 m on the 1.2 m model, scaled with the length) x body diameter of :data:`DIAMETERS`
  (120 / 100 / 80 mm). At a length the rest follows ``validation.rig_length``'s rule (the mass centre at half the
  length, the fins at the tail, the cylinder from 0.3 L, mass = 1322 kg/m^3 x the body's volume, inertia 0.060 m L^2
  about the mass centre); the cavitator (50 mm), the fins (20 x 10 mm) and everything else as
  ``tank_data/rig_assumptions.toml``. ALL ASSUMED.
* Criterion: section 20's, with ``cavity_pressure_mode = 3``: for each tank cone (40, 60, 120 deg) at each towing speed
  (7, 8.5, 10 m/s), a statically restoring equilibrium (pivot stiffness < 0) in [-15, 10] deg with the nose frustum
  dry, law "strip" (``strip_planing.in_domain_trims``).
* Choice: among the geometries meeting it, the nearest to the default rig (1.2 m, pivot 0.55 m, 100 mm) in grid steps
  (the sum of the steps in length, pivot and diameter); ties: the longer model, then the larger diameter, then the
  pivot further aft.
* Fallback, stated now: if no geometry meets all nine cases, the 7 m/s cases are dropped and the choice made among
  those meeting the six at 8.5 and 10 m/s. Reason: the printed Fr_d 11.5-14.3 means 8.05-10 m/s (tank_data/README.md),
  so the paper's ventilated conditions (sigma ~ 0.03-0.04) were not at 7 m/s, and vented the cavity at 7 m/s has
  sigma 0.060. If none meets those six either, no rig is chosen, and the counts are the result.
* Nothing is fitted to 4.6 Hz, and the sweep adopts nothing: a chosen rig would be the candidate for the vented
  report, to be run and recorded as a prediction.
"""

from __future__ import annotations

import argparse
import math
import sys

from supercav_fmu.checks import ParameterError, check_range
from supercav_fmu.planing import LOWER_WALL, UPPER_WALL
from supercav_fmu.simulation import VENTED

from .results import write_study_rows
from .rig import RIG_CONE_ANGLES_DEG, RIG_SPEEDS, MapCase, case_simulation

#: The sweep's model lengths [m] (the rule above; the default 1.2 m among them).
LENGTHS = (0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2)
#: Pivot stations as fractions of the model length: section 20's 0.60 / 0.55 / 0.50 / 0.45 m on 1.2 m.
PIVOT_FRACTIONS = (0.60 / 1.2, 0.55 / 1.2, 0.50 / 1.2, 0.45 / 1.2)
#: Body diameters [m]: section 20's.
DIAMETERS = (0.120, 0.100, 0.080)
#: The default rig's place in the grid (1.2 m, 0.55 m, 100 mm), for the choice's distance.
DEFAULT_INDEX = (LENGTHS.index(1.2), 1, 1)
#: The cavity treatment of the rule: vented, p_c = p_atm (``cavity_pressure_mode``).
VENTED_MODE = VENTED
#: The speeds the fallback keeps [m/s] (the printed Fr_d's 8.05-10 m/s).
FALLBACK_SPEEDS = (8.5, 10.0)


def vented_rig_overrides(model_length: float, pivot_fraction: float, body_diameter: float) -> dict:
    """Interface parameters of the rule's rig (ALL ASSUMED): ``validation.rig_length``'s rig at ``model_length`` [m]
    with its pivot at ``pivot_fraction`` of the length and the body ``body_diameter`` [m], vented, law "strip"."""
    from .rig_length import length_rig_overrides

    where = "vented_rig.vented_rig_overrides"
    check_range("pivot_fraction", pivot_fraction, 0.1, 0.9, where, "1")
    check_range("body_diameter", body_diameter, 0.06, 0.2, where, "m")
    overrides = length_rig_overrides(model_length, planing_model=3, body_diameter=body_diameter)
    overrides.update(pivot_station=float(pivot_fraction) * float(model_length), cavity_pressure_mode=VENTED_MODE)
    return overrides


def geometry_row(length_index: int, pivot_index: int, diameter_index: int) -> dict:
    """One geometry of the grid: its parameters, each case's restoring in-domain trims, and the counts of cases met
    (all nine; the fallback's six at 8.5 and 10 m/s) (about 0.5 s)."""
    from .strip_planing import domain_cases

    length, fraction, diameter = (LENGTHS[length_index], PIVOT_FRACTIONS[pivot_index], DIAMETERS[diameter_index])
    overrides = vented_rig_overrides(length, fraction, diameter)
    cases = domain_cases(overrides)
    fallback = {key: trims for key, trims in cases.items() if float(key.split("/")[1]) in FALLBACK_SPEEDS}
    return {"length_m": length, "pivot_m": fraction * length, "diameter_m": diameter, "mass_kg": overrides["mass"],
            "index": (length_index, pivot_index, diameter_index),
            "cases_met": sum(bool(trims) for trims in cases.values()),
            "fallback_cases_met": sum(bool(trims) for trims in fallback.values()), **cases}


def sweep(progress=None) -> list[dict]:
    """:func:`geometry_row` over the whole grid (84 geometries, about 45 s on one core)."""
    rows = []
    for i in range(len(LENGTHS)):
        for j in range(len(PIVOT_FRACTIONS)):
            for k in range(len(DIAMETERS)):
                row = geometry_row(i, j, k)
                rows.append(row)
                if progress is not None:
                    progress(row)
    return rows


def choose(rows: list[dict]) -> tuple[dict | None, str]:
    """The rule's choice: (the chosen row or None, which criterion chose it: "all nine", "fallback" or "none")."""
    def rank(row):
        i, j, k = row["index"]
        steps = abs(i - DEFAULT_INDEX[0]) + abs(j - DEFAULT_INDEX[1]) + abs(k - DEFAULT_INDEX[2])
        return steps, -row["length_m"], -row["diameter_m"], -row["pivot_m"]

    from .strip_planing import DOMAIN_CONES, DOMAIN_SPEEDS

    full = [row for row in rows if row["cases_met"] == len(DOMAIN_CONES) * len(DOMAIN_SPEEDS)]
    if full:
        return min(full, key=rank), "all nine"
    fallback = [row for row in rows if row["fallback_cases_met"] == len(DOMAIN_CONES) * len(FALLBACK_SPEEDS)]
    if fallback:
        return min(fallback, key=rank), "fallback"
    return None, "none"


def candidate_trims(overrides: dict, cones=RIG_CONE_ANGLES_DEG, speeds=RIG_SPEEDS) -> list[dict]:
    """The candidate rig's report trims (``linear.rig_point_trim``, the report's planing law) and their pitch modes with
    p_c frozen, which vented is p_c = p_atm (``linear.rig_study_row``), by cone and speed (a few seconds)."""
    from . import linear

    rows = []
    for cone in cones:
        for speed in speeds:
            trim = linear.rig_point_trim(speed, cone, overrides={**overrides, "planing_model": 0})
            rows.append(linear.rig_study_row(trim, {"cone_angle": cone, "speed": speed, "contact": None,
                                                    "pitch_deg": math.nan, "frequency_hz": math.nan, "problem": ""}))
    return rows


def candidate_runs(overrides: dict, progress=None) -> list[dict]:
    """The candidate rig on the map grid at delta_z = 0, vented, the report's planing law: 54 runs of 4 s in process,
    classified (``strip_planing.domain_rig_runs``; about 30 s)."""
    from .strip_planing import domain_rig_runs

    return domain_rig_runs(planing_model=0, cavity_pressure_mode=VENTED_MODE, overrides=overrides, progress=progress)


#: The case of :func:`pivot_moment_budget` (docs/rig-runs.md section 29): cone [deg], towing speed [m/s], start pitch
#: [deg]; the candidate's 40 deg case at 8.5 m/s, which ricochets from every start with the transom law and stops
#: with law "strip".
BUDGET_CASE = (40.0, 8.5, 0.0)
#: Its sampled times [s]: before the first upper-wall contact (0.15 s), through it, past the strip run's stop (0.244 s).
BUDGET_TIMES = (0.10, 0.16, 0.18, 0.20, 0.22, 0.24, 0.25)


def pivot_moment_budget(overrides: dict, planing_model: int, case=BUDGET_CASE, times=BUDGET_TIMES) -> list[dict]:
    """Why the candidate's runs under law "strip" stop: the pitch moments about the pivot along one run, by load group.

    The run: the rig of ``overrides`` (:func:`vented_rig_overrides`), vented, with ``planing_model`` (0 transom, 3
    strip), at ``case`` = (cone [deg], towing speed [m/s], start pitch [deg]); the model's own
    ``VehicleDynamics.load_groups`` at each of ``times`` [s] (``rig_energy.load_groups`` / ``pivot_moment``), and,
    as an independent steady reading of where the strip load acts, ``strip_planing.side_profiles`` /
    ``strip_load`` (floored) on the body's upper and lower generatrix split at the cylinder's start: the nose
    frustum's share and the cylinder's, force [N] and moment about the pivot [N m]. Moments are positive nose-up.

    Returns
    -------
    list of dict
        One row per time reached: ``time`` [s], ``pitch_deg``, ``contact`` (wall code), ``<group>_Nm`` for each
        of ``rig_energy.GROUPS``, ``total_Nm``, and for ``side`` in upper / lower ``<side>_first_wetted_m`` (the
        foremost wetted station, nan if dry), ``<side>_frustum_N``, ``<side>_frustum_Nm``, ``<side>_cylinder_N``,
        ``<side>_cylinder_Nm``; a run the model stops ends the list with a row holding only ``time`` and ``stop``.
    """
    import numpy as np

    from supercav_fmu.simulation import SimulationStop

    from .rig_energy import GROUPS, load_groups, pivot_moment
    from .strip_planing import side_profiles, strip_load

    cone, speed, start = case
    simulation = case_simulation(MapCase(start, speed, cone, 0.0), **{**overrides, "planing_model": int(planing_model),
                                                                       "cavity_pressure_mode": VENTED_MODE})
    pivot = simulation.pivot_body
    pivot_station = simulation.vehicle.x_cg - pivot[0]
    cylinder_start = simulation.vehicle.cylinder_start
    rows = []
    for time in times:
        try:
            simulation.advance_to(time)
        except SimulationStop as stop:
            rows.append({"time": float(time), "stop": stop.reason})
            break
        state = simulation.state
        groups = load_groups(simulation.dynamics, state, simulation.controls(state), simulation.cavity,
                             simulation.cavity_pressure())
        row = {"time": float(time), "pitch_deg": simulation.outputs()["pitch"], "contact": int(groups["contact"])}
        for group in GROUPS:
            row[f"{group}_Nm"] = pivot_moment(*groups[group], pivot)
        row["total_Nm"] = sum(row[f"{group}_Nm"] for group in GROUPS)
        body_speed = float(np.linalg.norm(state[3:6]))
        profiles = side_profiles(simulation.dynamics, state, simulation.cavity)
        for side, sign in (("upper", 1.0), ("lower", -1.0)):
            profile = profiles[side]
            load = strip_load(profile.stations, profile.immersion, profile.gap, profile.radius, body_speed,
                              simulation.water.density, suction=False)
            wetted = profile.stations[profile.immersion > 0.0]
            row[f"{side}_first_wetted_m"] = float(wetted[0]) if wetted.size else math.nan
            # the force acts along -sign y_b (away from the wall) at the segment's station s
            moment = -sign * (pivot_station - load.segment_station) * load.segment_force
            forebody = load.segment_station < cylinder_start
            for part, where in (("frustum", forebody), ("cylinder", ~forebody)):
                row[f"{side}_{part}_N"] = float(np.sum(load.segment_force[where]))
                row[f"{side}_{part}_Nm"] = float(np.sum(moment[where]))
        rows.append(row)
    return rows


#: The pitches [deg] of :func:`frustum_dry_window`'s scan (0.5 deg apart).
WINDOW_PITCHES = tuple(-10.0 + 0.5 * k for k in range(33))


def frustum_dry_window(overrides: dict, case=BUDGET_CASE, pitches=WINDOW_PITCHES) -> list[dict]:
    """The body in its steady vented cavity over a scan of pitch, with the report's (transom) law: for each pitch
    [deg] of ``pitches`` at ``case`` = (cone [deg], towing speed [m/s], start pitch, unused), the wall contact, the
    transom immersion [m], whether the nose frustum lies beyond the wall (``VehicleDynamics.body_wetting``) and the
    foremost wetted station [m] (``linear.RigMomentCurve``: the rig at rest at that pitch in the developed cavity, no
    cavity memory). Where the frustum is dry the transom law is in its domain: a swing that stays in that window can
    ricochet inside the domain; one beyond it cannot (docs/rig-runs.md section 29). About 2 s."""
    from . import linear

    cone, speed, _ = case
    sim = case_simulation(MapCase(0.0, speed, cone, 0.0), **{**overrides, "planing_model": 0,
                                                             "cavity_pressure_mode": VENTED_MODE})
    curve = linear.RigMomentCurve(sim, 0.0)
    rows = []
    for pitch in pitches:
        _, loads, cavity, _ = curve.evaluate(math.radians(pitch))
        if loads is None:
            rows.append({"pitch_deg": float(pitch), "contact": None})
            continue
        wetting = sim.dynamics.body_wetting(curve.state(math.radians(pitch)), cavity)
        rows.append({"pitch_deg": float(pitch), "contact": int(loads.wall_contact), "immersion_m": loads.immersion,
                     "frustum_wetted": bool(wetting.forebody_wetted),
                     "first_wetted_m": float(wetting.first_wetted_station)})
    return rows


def dry_window_text(rows: list[dict]) -> str:
    """The frustum-dry window of :func:`frustum_dry_window`'s rows in words: its pitch range and where each wall is
    reached (the scan's own resolution)."""
    dry = [row["pitch_deg"] for row in rows if row.get("contact") is not None and not row["frustum_wetted"]]
    upper = [row["pitch_deg"] for row in rows if row.get("contact") == UPPER_WALL]
    lower = [row["pitch_deg"] for row in rows if row.get("contact") == LOWER_WALL]
    if not dry:
        return "the nose frustum is wetted at every pitch scanned"
    return (f"frustum dry from {min(dry):+g} to {max(dry):+g} deg; the tail on the upper wall at and below "
            f"{max(upper):+g} deg, on the lower wall at and above {min(lower):+g} deg" if upper and lower else
            f"frustum dry from {min(dry):+g} to {max(dry):+g} deg")


def format_budget_row(row: dict) -> str:
    """One printed line of :func:`pivot_moment_budget`."""
    from .rig_energy import GROUPS

    if "stop" in row:
        return f"t {row['time']:.2f} s: stopped ({row['stop']})"
    return (f"t {row['time']:.2f} s, pitch {row['pitch_deg']:+.2f} deg, contact {row['contact']}: pivot moments "
            + ", ".join(f"{group} {row[f'{group}_Nm']:+.2f}" for group in GROUPS) + f", total {row['total_Nm']:+.2f}"
            " N m; strip probe, upper side from " + (f"{row['upper_first_wetted_m']:.3f} m" if
                                                     math.isfinite(row["upper_first_wetted_m"]) else "(dry)")
            + f": frustum {row['upper_frustum_N']:.1f} N ({row['upper_frustum_Nm']:+.2f} N m), cylinder "
              f"{row['upper_cylinder_N']:.1f} N ({row['upper_cylinder_Nm']:+.2f} N m)")


def format_row(row: dict) -> str:
    """One printed line of the sweep."""
    missed = [key for key in row if "/" in key and not row[key]]
    return (f"L {row['length_m']:.1f} m, pivot {row['pivot_m']:.3f} m, {1e3 * row['diameter_m']:.0f} mm "
            f"({row['mass_kg']:.2f} kg): {row['cases_met']}/9 cases, {row['fallback_cases_met']}/6 at 8.5-10 m/s"
            + (f"; missed {', '.join(missed)}" if missed else ""))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m validation.vented_rig", description=__doc__.splitlines()[0])
    parser.add_argument("--csv", help="also write the rows to this CSV file (with --candidate: the map's runs)")
    parser.add_argument("--candidate", type=float, nargs=3, metavar=("LENGTH", "PIVOT_FRACTION", "DIAMETER"),
                        help="instead of the sweep: the predictions of one geometry (trims, pitch modes, the map's "
                             "runs), e.g. the sweep's choice 0.9 0.5 0.08 (docs/rig-runs.md section 29)")
    parser.add_argument("--budget", action="store_true",
                        help="with --candidate: instead of its predictions, the pitch-moment budget of its 40 deg, "
                             "8.5 m/s run from 0 deg under the transom law and law 'strip' (why the latter stops)")
    args = parser.parse_args(argv)
    if args.budget and args.candidate is None:
        parser.error("--budget needs --candidate LENGTH PIVOT_FRACTION DIAMETER")
    if args.candidate is not None:
        try:
            overrides = vented_rig_overrides(*args.candidate)
        except ParameterError as error:
            parser.exit(2, f"python -m validation.vented_rig: {error}\n")
        if args.budget:
            window = frustum_dry_window(overrides)
            print(f"steady vented cavity, {BUDGET_CASE[0]:g} deg, {BUDGET_CASE[1]:g} m/s, transom law: "
                  f"{dry_window_text(window)}", flush=True)
            rows = []
            for law, name in ((0, "transom"), (3, "strip")):
                print(f"law {name}:", flush=True)
                for row in pivot_moment_budget(overrides, law):
                    print("  " + format_budget_row(row), flush=True)
                    rows.append({"law": name, **row})
            write_study_rows(rows, args.csv)
            return 0
        for row in candidate_trims(overrides):
            print(f"{row['cone_angle']:g} deg, {row['speed']:g} m/s: "
                  + (f"{row['contact']} trim {row['pitch_deg']:+.2f} deg (k {row['stiffness']:+.0f} 1/s^2), pitch "
                     f"mode {row['frequency_hz']:.3f} Hz (zeta {row['damping']:+.3f})" if row["contact"] else
                     row["problem"]), flush=True)
        runs = candidate_runs(overrides, progress=lambda n, row: print(
            f"{n}: {row['cone_angle']:g} deg, {row['speed']:g} m/s, {row['start_pitch_deg']:+g} deg: {row['regime']}"
            + (f" {row['frequency_hz']:.3f} Hz" if row["regime"] == "ricochet" else ""), flush=True))
        write_study_rows(runs, args.csv)
        return 0
    try:
        rows = sweep(progress=lambda row: print(format_row(row), flush=True))
    except ParameterError as error:
        parser.exit(2, f"python -m validation.vented_rig: {error}\n")
    chosen, how = choose(rows)
    print(f"choice ({how}): " + (format_row(chosen) if chosen is not None else "no geometry meets the criterion"))
    write_study_rows([{k: (str(v) if isinstance(v, (list, tuple)) else v) for k, v in row.items()} for row in rows],
                     args.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
