"""The scan of the rig's unknowns and options for a ricochet (docs/rig-runs.md section 15).

Section 15's energy study ran a scan of 181 rig runs over what the paper does not give (pivot, inertia,
model size, fin span) and over the model's selectable laws (planing, fins, the planing rate factor, the
gas treatment), looking for a ricochet the report's classifier would name. It was first made with scratch
scripts outside the repository; this module is that scan as code, so that its numbers can be rerun. The
case families (:func:`scan_cases`) are the scratch's, case for case; the measurement is the report's:

* each run is :func:`validation.rig_energy.energy_run` (the model's own ``Simulation.step``, the run
  bit-identical to :func:`validation.rig.run_in_process`, tested there), so the contact episodes carry the
  pitch rates at entry and exit (restitution) from the same run;
* ``regime_1s``: the report's rule, the classifier over 0.5-1 s of the first second of the run
  (undetermined when the model stopped the run before 1 s, as in the map); ``regime_long``: the same
  classifier over 0.5 s to the end of a run longer than 1 s (section 16's rule; undetermined when the run
  was stopped before its duration);
* ``changes_settled``: lower/upper changes (contacts >= the classifier's 39 ms dwell) over 0.5 s to the end
  of what ran, stopped or not (the scan's "best 3 changes");
* ``restitution_<wall>``: median of ``|omega_out / omega_in|`` over the run's contacts on that wall that last
  at least the dwell and reverse the pitch rate (the first contact of a run started on a wall excluded: it
  starts at rest).

This is a DIAGNOSTIC, outside the report's checks: the rig variants (pivot moved with the mass centre at its offset
from it, other inertias, shorter models, other fin spans) and the non-default laws are study choices, none adopted.
Section 15's 181 runs were made on the earlier default rig (``tank_data/rig_assumptions_balanced_120mm.toml``, pivot
at the mass centre; set ``SUPERCAV_RIG_ASSUMPTIONS`` to it to reproduce them); the case families' inertias and model
sizes (:data:`MODEL_SIZES`) are that rig's, and on another rig file they are only a grid of variants.

Run: ``python -m validation.rig_scan [--families NAME ...] [--csv rig_scan.csv]``: in process, 84-98 s for the
181 runs on the development machine; progress on the console, a summary per family at the end.

Public API
----------
``ScanCase``
    One run of the scan: family, starting data, rig variant, model options.
``FAMILIES``, ``scan_cases(families=FAMILIES) -> list[ScanCase]``
    The scan's case families (the scratch's ``s0``-``s5``).
``scan_rig(case, assumptions=None) -> RigAssumptions``
    The rig of a case.
``run_case(case) -> dict``, ``scan_table(cases, progress=None) -> DataFrame``
    One row per case (columns :data:`COLUMNS`).
``summary(table) -> DataFrame``
    Per family and gas treatment: runs, regimes by both rules, most changes, restitution medians.
``main(argv=None)``

References
----------
[P] Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone cavitators"
    (``shared/seed``), section 10 (the rig, its regimes, 4.6 Hz).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import time as _time
from dataclasses import dataclass

import pandas as pd

from supercav_fmu import simulation as _simulation
from supercav_fmu.checks import ParameterError

from . import regimes as rg
from . import rig
from . import rig_energy, rig_pulsation
from .rig_geometry import model_volume
from .tank_data import RigAssumptions, load_rig_assumptions, load_tank_test

#: Names of the gas treatments by ``cavity_pressure_mode`` (:mod:`validation.rig_pulsation`'s).
GAS_NAMES = {_simulation.GAS_BALANCE: rig_pulsation.GAS_BALANCE, _simulation.PRESSURE_HELD: rig_pulsation.HELD}
#: Length of the report's map runs [s]: ``regime_1s`` classifies this much of every run.
MAP_RUN = rig.RUN_DURATION
#: The pitch-inertia ratio I / (m L^2) of the assumed rig (section 5's vehicle, tank_data) used for the
#: shorter models.
INERTIA_RATIO = 0.06
#: Columns of :func:`scan_table`.
COLUMNS = ["family", "gas", "start_pitch_deg", "towing_speed_m_s", "rotary_angle_deg", "cone_angle_deg",
           "duration_s", "pivot_station_m", "pivot_inertia_kg_m2", "model_length_m", "body_diameter_mm",
           "fin_span_mm", "options", "t_end_s", "stop_reason", "regime_1s", "changes_1s", "regime_long",
           "changes_long", "changes_settled", "frequency_Hz", "frequency_crossings_Hz", "pitch_min_deg",
           "pitch_max_deg", "contacts_lower", "contacts_upper", "restitution_lower", "restitution_upper",
           "wall_s"]


@dataclass(frozen=True)
class ScanCase:
    """One run of the scan.

    Attributes
    ----------
    family : str
        The case family (:data:`FAMILIES`).
    start_pitch_deg, towing_speed, rotary_angle_deg, cone_angle_deg : float
        Starting pitch [deg], towing speed [m/s], the adapter's rotary angle [deg], the cone [deg].
    cavity_pressure_mode : int
        0 the model's gas balance, 1 p_c held (the model option; docs/rig-runs.md section 13).
    duration : float
        Simulated time [s].
    pivot_station : float or None
        Pivot [m from the cavitator base]; the mass centre moves with it (a balanced rig). None: assumed.
    inertia_about_mass_centre : float or None
        Pitch inertia [kg m^2] (about the pivot, which is the mass centre). None: assumed.
    model_length, body_diameter, fin_span : float or None
        A shorter model [m], its diameter [m], the fin span [m]; None: assumed. A shorter model keeps the
        assumed mean density (mass ~ body volume) and its fins 0.75 chord ahead of the transom, as the
        assumed rig.
    options : tuple of (name, value)
        Further interface parameters (``planing_model``, ``fin_model``, ``planing_rate_factor``).
    """

    family: str
    start_pitch_deg: float
    towing_speed: float
    rotary_angle_deg: float = 0.0
    cone_angle_deg: float = 40.0
    cavity_pressure_mode: int = _simulation.PRESSURE_HELD
    duration: float = 1.0
    pivot_station: float | None = None
    inertia_about_mass_centre: float | None = None
    model_length: float | None = None
    body_diameter: float | None = None
    fin_span: float | None = None
    options: tuple = ()


SPEEDS = (8.5, 10.0)
MODES = (_simulation.PRESSURE_HELD, _simulation.GAS_BALANCE)
#: The shorter models of family "model size": (length [m], diameter [m], fin span [m]), the assumed rig's size
#: first (CHOICE of the study: shoulder clearance >= 7 mm at 10 m/s). Every model of the family gets the
#: inertia 0.06 m L^2, so its 1.2 m model has 1.3306 kg m^2, not the assumed rig's rounded 1.33: a
#: near-duplicate of the assumed rig, as in the study.
MODEL_SIZES = ((1.2, 0.12, 0.02), (1.0, 0.11, 0.035), (0.9, 0.10, 0.042), (0.8, 0.09, 0.048))


def _adapters_speeds():
    return [ScanCase("adapters x speeds", 2.0, v, r, cavity_pressure_mode=m)
            for m in MODES for r in (0.0, 7.5, 14.0) for v in rig.RIG_SPEEDS]


def _pivot_inertia():
    return [ScanCase("pivot x inertia", 2.0, v, r, cavity_pressure_mode=m, pivot_station=p,
                     inertia_about_mass_centre=i)
            for m in MODES for p in (0.6, 0.45, 0.3) for i in (1.33, 0.67, 0.4) for v in SPEEDS for r in (0.0, 7.5)]


def _cycle_inertia():
    return [ScanCase("cycle: inertia x pivot", 2.0, 10.0, duration=2.0, pivot_station=p, inertia_about_mass_centre=i)
            for i in (1.33, 0.8, 0.5, 0.3) for p in (0.6, 0.5, 0.4)]


def _model_size():
    cases = []
    for length, diameter, span in MODEL_SIZES:
        for pitch in (0.0, 2.0, 4.0):
            if length == 1.2 and pitch == 2.0:
                continue  # as the study: near the cycle family's first case (which has I = 1.33)
            cases.append(ScanCase("model size", pitch, 10.0, duration=2.0, pivot_station=length / 2,
                                  model_length=length, body_diameter=diameter, fin_span=span))
    return cases


def _laws_fins_adapters():
    cases = [ScanCase("laws, fins, adapters", 2.0, v, r, cavity_pressure_mode=m, duration=2.0,
                      options=(("planing_model", law),))
             for law in (1, 2) for v in SPEEDS for r in (0.0, 7.5) for m in MODES]
    cases += [ScanCase("laws, fins, adapters", 2.0, v, cavity_pressure_mode=m, duration=2.0, options=(("fin_model", 1),))
              for v in SPEEDS for m in MODES]
    cases += [ScanCase("laws, fins, adapters", 2.0, v, cavity_pressure_mode=m, duration=2.0, fin_span=span)
              for span in (0.03, 0.045, 0.06) for v in SPEEDS for m in MODES]
    cases += [ScanCase("laws, fins, adapters", p, v, r, cavity_pressure_mode=m, duration=2.0)
              for r in (-7.5, -14.0) for v in SPEEDS for p in (-2.0, 2.0) for m in MODES]
    return cases


def _rate_factor_cones():
    cases = [ScanCase("rate factor, cones", 2.0, v, cavity_pressure_mode=m, duration=2.0,
                      options=(("planing_rate_factor", k),))
             for k in (0.0, 0.5) for v in SPEEDS for m in MODES]
    cases += [ScanCase("rate factor, cones", 2.0, v, cone_angle_deg=cone, cavity_pressure_mode=m, duration=2.0)
              for cone in (60.0, 120.0, 180.0) for v in SPEEDS for m in MODES]
    return cases


#: The case families, in the scratch's order (s0-s5): name -> builder.
FAMILY_BUILDERS = {"adapters x speeds": _adapters_speeds, "pivot x inertia": _pivot_inertia,
                   "cycle: inertia x pivot": _cycle_inertia, "model size": _model_size,
                   "laws, fins, adapters": _laws_fins_adapters, "rate factor, cones": _rate_factor_cones}
FAMILIES = tuple(FAMILY_BUILDERS)


def scan_cases(families=FAMILIES) -> list[ScanCase]:
    """The scan's cases of ``families`` (181 for all; some repeat a case of another family, as the scratch's did).

    Raises
    ------
    ParameterError
        For a family name not in :data:`FAMILIES`.
    """
    cases = []
    for name in families:
        if name not in FAMILY_BUILDERS:
            raise ParameterError(f"rig_scan.scan_cases: family {name!r} is not one of {list(FAMILIES)}")
        cases += FAMILY_BUILDERS[name]()
    return cases


def scan_rig(case: ScanCase, assumptions: RigAssumptions | None = None) -> RigAssumptions:
    """The rig of ``case``: the assumed rig (``tank_data/rig_assumptions.toml``) with the case's variant.

    A shorter model keeps the assumed mean density (mass scaled with :func:`validation.rig_geometry.model_volume`),
    its fins 0.75 chord ahead of the transom and, unless the case gives one, the inertia ratio
    :data:`INERTIA_RATIO` about the mass centre (plus m d^2 for the rig's pivot offset d); the pivot is at
    ``pivot_station`` (the assumed rig's when None) and the mass centre keeps the assumed rig's offset from it (0 on
    the earlier default rig of section 15, for which the scan was made: the mass centre moved with the pivot; 0.05 m
    aft on the default since 2026-12-13). A given inertia is about the pivot.
    """
    base = load_rig_assumptions() if assumptions is None else assumptions
    offset = base.mass_centre_station - base.pivot_station
    variant = base
    if case.model_length is not None:
        sized = dataclasses.replace(base, model_length=case.model_length,
                                    body_diameter=case.body_diameter if case.body_diameter is not None else base.body_diameter,
                                    fin_station=case.model_length - 0.75 * base.fin_chord)
        variant = dataclasses.replace(sized, mass=base.mass * model_volume(sized) / model_volume(base))
        variant = dataclasses.replace(variant, pitch_inertia_about_pivot=(INERTIA_RATIO * case.model_length ** 2
                                                                          + offset ** 2) * variant.mass)
    pivot = variant.pivot_station if case.pivot_station is None else case.pivot_station
    inertia = variant.pitch_inertia_about_pivot if case.inertia_about_mass_centre is None else case.inertia_about_mass_centre
    fin_span = variant.fin_span if case.fin_span is None else case.fin_span
    return dataclasses.replace(variant, pivot_station=pivot, mass_centre_station=pivot + offset,
                               pitch_inertia_about_pivot=inertia, fin_span=fin_span)


def bounce_restitution(episodes: pd.DataFrame, wall: str, min_dwell: float) -> tuple[int, float]:
    """(count of contacts on ``wall`` lasting >= ``min_dwell`` s, median restitution of those that reverse the
    pitch rate and do not start at rest; NaN when there is none)."""
    on_wall = episodes[(episodes["wall"] == wall) & (episodes["duration_ms"] >= 1e3 * min_dwell - 1e-9)]
    bounces = on_wall[on_wall["reversed"] & (on_wall["omega_in"] != 0.0)]
    return len(on_wall), float(bounces["restitution"].median()) if len(bounces) else math.nan


def _verdict(frame: pd.DataFrame, end: float, complete: bool) -> tuple[str, int]:
    """The classifier's regime and changes over ``SETTLE_TIME .. end`` of ``frame``; undetermined (with the
    changes of what ran) when the run did not reach ``end``."""
    part = frame[frame["time_s"] <= end + 1e-9]
    if rg.ends_before_window(part, rig.SETTLE_TIME):
        return rg.UNDETERMINED, 0
    diagnostics = rg.classify_run(part, settle_time=rig.SETTLE_TIME)
    return (diagnostics.regime if complete else rg.UNDETERMINED), diagnostics.wall_alternations


def run_case(case: ScanCase) -> dict:
    """Run ``case`` (:func:`validation.rig_energy.energy_run`) and measure it: one row of :data:`COLUMNS`."""
    tank = load_tank_test()
    assumptions = scan_rig(case)
    parameters = rig.rig_parameters(assumptions, tank, start_pitch_deg=case.start_pitch_deg,
                                    towing_speed=case.towing_speed,
                                    cavity_pressure_mode=case.cavity_pressure_mode, **dict(case.options))
    inputs = rig.rig_inputs(assumptions, tank, cone_angle_deg=case.cone_angle_deg,
                            rotary_angle_deg=case.rotary_angle_deg)
    started = _time.perf_counter()
    run = rig_energy.energy_run(parameters, inputs, duration=case.duration)
    frame = run.frame
    t = frame["time_s"].to_numpy()
    t_end = float(t[-1]) if len(t) else 0.0
    finished = not run.stop_reason
    regime_1s, changes_1s = _verdict(frame, MAP_RUN, finished or t_end >= MAP_RUN - 1e-9)
    regime_long, changes_long = (_verdict(frame, case.duration, finished) if case.duration > MAP_RUN
                                 else ("", 0))
    _, changes_settled = _verdict(frame, t_end, True)
    frequency = crossings = math.nan
    settled = t >= rig.SETTLE_TIME
    if settled.sum() >= 16:
        try:
            estimate = rg.oscillation_frequency(t[settled], frame["pitch_deg"].to_numpy()[settled])
            frequency, crossings = estimate.spectral, estimate.crossings
        except ParameterError:
            pass   # too few samples or no oscillation: left NaN
    episodes = rig_energy.contact_episodes(run)
    dwell = rg.ClassificationThresholds().min_contact_dwell
    lower, e_lower = bounce_restitution(episodes, "lower", dwell)
    upper, e_upper = bounce_restitution(episodes, "upper", dwell)
    pitch = frame["pitch_deg"].to_numpy()
    return {"family": case.family, "gas": GAS_NAMES[case.cavity_pressure_mode],
            "start_pitch_deg": case.start_pitch_deg, "towing_speed_m_s": case.towing_speed,
            "rotary_angle_deg": case.rotary_angle_deg, "cone_angle_deg": case.cone_angle_deg,
            "duration_s": case.duration, "pivot_station_m": assumptions.pivot_station,
            "pivot_inertia_kg_m2": assumptions.pitch_inertia_about_pivot, "model_length_m": assumptions.model_length,
            "body_diameter_mm": 1e3 * assumptions.body_diameter, "fin_span_mm": 1e3 * assumptions.fin_span,
            "options": " ".join(f"{k}={v:g}" for k, v in case.options), "t_end_s": t_end,
            "stop_reason": run.stop_reason, "regime_1s": regime_1s, "changes_1s": changes_1s,
            "regime_long": regime_long, "changes_long": changes_long, "changes_settled": changes_settled,
            "frequency_Hz": frequency, "frequency_crossings_Hz": crossings,
            "pitch_min_deg": float(pitch.min()), "pitch_max_deg": float(pitch.max()),
            "contacts_lower": lower, "contacts_upper": upper, "restitution_lower": e_lower,
            "restitution_upper": e_upper, "wall_s": _time.perf_counter() - started}


def scan_table(cases, progress=None) -> pd.DataFrame:
    """:func:`run_case` of every case; ``progress(done, total, row)`` after each."""
    rows = []
    for done, case in enumerate(cases, start=1):
        rows.append(run_case(case))
        if progress is not None:
            progress(done, len(cases), rows[-1])
    return pd.DataFrame(rows, columns=COLUMNS)


def summary(table: pd.DataFrame) -> pd.DataFrame:
    """Per family and gas treatment: runs, ricochets by the 1 s rule and by the long rule, the most changes
    over the settled part of any run, runs the model stopped, and the medians of the runs' restitutions."""
    rows = []
    for (family, gas), group in table.groupby(["family", "gas"], sort=False):
        long = group[group["duration_s"] > MAP_RUN]
        rows.append({"family": family, "gas": gas, "runs": len(group),
                     "ricochet_1s": int((group["regime_1s"] == rg.RICOCHET).sum()),
                     "ricochet_long": int((long["regime_long"] == rg.RICOCHET).sum()) if len(long) else 0,
                     "long_runs": len(long), "most_changes": int(group["changes_settled"].max()),
                     "stopped": int((group["stop_reason"] != "").sum()),
                     "restitution_lower": float(group["restitution_lower"].median()),
                     "restitution_upper": float(group["restitution_upper"].median())})
    return pd.DataFrame(rows)


def _case_text(row) -> str:
    extra = [f"pivot {row['pivot_station_m']:g} m, I {row['pivot_inertia_kg_m2']:.3g}"]
    if row["model_length_m"] != 1.2:
        extra.append(f"L {row['model_length_m']:g} m")
    if row["options"]:
        extra.append(row["options"])
    return (f"{row['gas']}, psi0 {row['start_pitch_deg']:+g} deg, {row['towing_speed_m_s']:g} m/s, "
            f"delta_z {row['rotary_angle_deg']:+g}, cone {row['cone_angle_deg']:g}, fin {row['fin_span_mm']:g} mm, "
            + ", ".join(extra))


def main(argv=None) -> int:
    """``python -m validation.rig_scan``: exit 0 when the scan was made, 2 for an invalid argument."""
    parser = argparse.ArgumentParser(prog="python -m validation.rig_scan", description=__doc__.splitlines()[0])
    parser.add_argument("--families", nargs="+", default=list(FAMILIES), metavar="NAME",
                        help=f"case families to run (default all: {', '.join(FAMILIES)})")
    parser.add_argument("--csv", default="rig_scan.csv", help="where to write the table (default %(default)s)")
    args = parser.parse_args(argv)
    try:
        cases = scan_cases(args.families)
    except ParameterError as error:
        print(f"error: {error}")
        return 2
    started = _time.perf_counter()

    def progress(done, total, row):
        tag = "  <== ricochet" if rg.RICOCHET in (row["regime_1s"], row["regime_long"]) else ""
        print(f"[scan {done}/{total}] {_case_text(row)}: 1 s {row['regime_1s']}, long {row['regime_long'] or '-'}, "
              f"changes {row['changes_settled']}, {row['t_end_s']:.2f} s{tag}", flush=True)

    table = scan_table(cases, progress)
    table.to_csv(args.csv, index=False)
    with pd.option_context("display.width", 200, "display.max_columns", 20):
        print(summary(table).to_string(index=False, float_format=lambda x: f"{x:.3f}"))
    print(f"({len(table)} runs in {_time.perf_counter() - started:.0f} s; table in {args.csv})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
