"""What the fin-wetting option (FMU ``fin_wetting``) changes: a measurement, nothing adopted.

``fin_wetting = 1`` gives a fin that does not pierce the cavity the fully wetted plate (``supercav_fmu/fins.py``,
"Fully wetted fins"). This module measures, with each ``fin_wetting`` value (docs/physics-planing-fins.md
section 5, the table "fin_wetting"):

* the rig's linearised pitch mode at 7 / 8.5 / 10 m/s, 40 deg cone, 0 deg adapter, as the report computes
  ``linear/rig/<V>/40/pitch_mode_frequency`` (:func:`validation.linear.rig_trim_point` with the contact of
  :func:`validation.linear.rig_results_table`: upper wall if such a trim exists, then lower, then free;
  :func:`validation.linear.rig_analyse`, p_c frozen and the gas in equilibrium);
* the rig's regime map in process (:func:`validation.rig.run_in_process`): the 30 grid starts at the assumed
  0 deg adapter, or the report's whole map (grid starts at every adapter and the starts at and around the
  model's own wall trims, found here with the same ``fin_wetting``), the counts per regime and the ricochet
  frequencies (:mod:`validation.regimes`);
* the 2 s runs of the grid starts of the 40 deg cone at every adapter (docs/rig-runs.md section 16,
  :func:`validation.rig_pulsation.long_runs`), gas balance and p_c held;
* the vehicle checks: Table 3 psi*, delta_z* (:func:`validation.vehicle.balance_at` with the parameter), the
  section 8 distances and the Fig. 9 a / b maxima (:func:`validation.vehicle.run_case`).

``python -m validation.fin_wetting --part frequency|map|full-map|long|vehicle [--wetting 0 1] [--band 0.5]``
prints the tables (about 1 s for the frequencies, 1-2 min for the 30 starts, 5-10 min for the full map and
for the vehicle runs, per wetting value).
"""

from __future__ import annotations

import argparse
import math

import pandas as pd

from supercav_fmu import fins

from .rig import RIG_SPEEDS

#: Towing speeds of the report's rig pitch-mode checks [m/s] (validation.linear, 40 deg cone).
FREQUENCY_SPEEDS = RIG_SPEEDS
#: Cone angle of those checks [deg].
FREQUENCY_CONE_DEG = 40.0


def _overrides(wetting: int, band: float) -> dict:
    return {"fin_wetting": int(wetting), "fin_wetting_band": float(band)}


def pitch_mode_table(wetting: int, band: float = fins.DEFAULT_WETTING_BAND) -> pd.DataFrame:
    """One row per towing speed: trim, static stiffness, pitch-mode frequency and damping (p_c frozen and the
    gas in equilibrium), as the report's ``linear/rig/<V>/40`` checks compute them, with ``fin_wetting``."""
    from . import linear

    rows = []
    for speed in FREQUENCY_SPEEDS:
        row = {"fin_wetting": wetting, "band [chords]": band, "speed [m/s]": speed}
        for contact in linear.RIG_CONTACTS:
            try:
                trim = linear.rig_trim_point(speed, FREQUENCY_CONE_DEG, contact, overrides=_overrides(wetting, band))
            except linear.RigTrimError:
                continue
            frozen, equilibrium = linear.rig_analyse(trim), linear.rig_analyse(trim, gas="equilibrium")
            row.update({"contact": contact, "psi* [deg]": math.degrees(trim.pitch),
                        "stiffness [1/s^2]": trim.stiffness, "f [Hz]": frozen.frequency, "zeta [1]": frozen.damping,
                        "f, gas in equilibrium [Hz]": equilibrium.frequency,
                        "zeta, gas in equilibrium [1]": equilibrium.damping,
                        "stable": bool(frozen.stable and equilibrium.stable)})
            break
        else:
            row["contact"] = "no trim"
        rows.append(row)
    return pd.DataFrame(rows)


def _trim_finder(wetting: int, band: float):
    """:func:`validation.rig.model_trims` with the ``fin_wetting`` parameters (the trims of the same model)."""
    from . import linear

    def find(speed, cone_angle_deg, rotary_angle_deg):
        found = []
        for contact in ("lower", "upper"):
            try:
                trim = linear.rig_trim_point(speed, cone_angle_deg, contact, delta_z_deg=rotary_angle_deg,
                                             overrides=_overrides(wetting, band))
            except linear.RigTrimError:
                continue
            found.append((math.degrees(trim.pitch), contact))
        return found

    return find


def map_cases(full: bool, wetting: int, band: float) -> list:
    """The 30 grid starts at the assumed adapter, or (``full``) the report's map: every grid start and the
    trim starts (:func:`validation.rig.trim_cases` with the trims of this ``fin_wetting``)."""
    from . import rig
    from .tank_data import load_rig_assumptions, load_tank_test

    assumptions, tank = load_rig_assumptions(), load_tank_test()
    grid = rig.default_grid(assumptions, tank)
    if full:
        return grid.cases() + rig.trim_cases(grid, _trim_finder(wetting, band))
    assumed = rig.assumed_rotary_angle_deg(assumptions)
    return [case for case in grid.cases() if case.rotary_angle_deg == assumed]


def regime_map(wetting: int, band: float = fins.DEFAULT_WETTING_BAND, full: bool = False) -> pd.DataFrame:
    """The rig's regime map in process with ``fin_wetting`` (columns of :func:`validation.rig.regime_table`)."""
    from . import rig
    from .tank_data import load_rig_assumptions, load_tank_test

    assumptions, tank = load_rig_assumptions(), load_tank_test()
    run_case = rig.case_runner(rig.run_in_process, assumptions, tank, **_overrides(wetting, band))
    return rig.regime_table(run_case, map_cases(full, wetting, band))


def regime_counts(table: pd.DataFrame) -> dict:
    """Cases per regime, and the ricochet cases with their frequencies [Hz]."""
    counts = table["regime"].value_counts().to_dict()
    ricochets = table[table["regime"] == "ricochet"]
    counts["ricochet cases"] = "; ".join(
        f"psi0 {r.start_pitch_deg:+g} deg, {r.towing_speed_m_s:g} m/s, {r.cone_angle_deg:g} deg, delta_z "
        f"{r.rotary_angle_deg:+g} deg: {r.frequency_Hz:.2f} Hz" for r in ricochets.itertuples()) or "none"
    return counts


def long_run_table(wetting: int, band: float = fins.DEFAULT_WETTING_BAND) -> pd.DataFrame:
    """:func:`validation.rig_pulsation.long_runs` (the grid starts of the assumed cone at every adapter, run to
    2 s with the gas balance and with p_c held, docs/rig-runs.md section 16) with ``fin_wetting``."""
    from . import rig, rig_pulsation
    from .tank_data import load_rig_assumptions, load_tank_test

    def run(parameters, inputs, duration, communication_step):
        return rig.run_in_process({**parameters, **_overrides(wetting, band)}, inputs, duration, communication_step)

    grid = rig.default_grid(load_rig_assumptions(), load_tank_test())
    return rig_pulsation.long_runs(rig.assumed_cone_grid_cases(grid), run)


def vehicle_table(wetting: int, band: float = fins.DEFAULT_WETTING_BAND) -> pd.DataFrame:
    """The vehicle checks of the fin_model table of docs/physics-planing-fins.md with ``fin_wetting``: Table 3
    (the balance of :func:`validation.vehicle.balance_at` with the option), section 8 surface distances and the
    Fig. 9 a / b largest depth changes (:func:`validation.vehicle.run_case` as the report runs them)."""
    from . import vehicle as report_vehicle

    parameters = _overrides(wetting, band)
    rows = []
    for beta in (30.0, 40.0, 60.0, 120.0, 150.0, 180.0):
        result = report_vehicle.balance_at(beta, fin_wetting=wetting, fin_wetting_band=band)
        rows.append({"quantity": f"Table 3, {beta:g} deg", "psi* [deg]": math.degrees(result.pitch),
                     "delta_z* [deg]": math.degrees(result.delta_z)})
    for beta, (delta, _) in report_vehicle.FIG10_CASES.items():
        run = report_vehicle.run_case(beta, autopilot=False, delta_z_deg=delta, stop_distance=700.0,
                                      parameters=parameters)
        rows.append({"quantity": f"section 8, {beta:g} deg", "surface at [m]": run.surface_distance,
                     "run ended": run.reason})
    for beta in (40.0, 60.0, 180.0):
        for autopilot, label in ((False, "Fig. 9 a"), (True, "Fig. 9 b")):
            run = report_vehicle.run_case(beta, autopilot=autopilot,
                                          pitch_rate_seed=report_vehicle.FIG9_PITCH_RATE_SEED, parameters=parameters)
            rows.append({"quantity": f"{label}, {beta:g} deg",
                         "max dH [mm]": 1e3 * report_vehicle.depth_change(run), "run ended": run.reason})
    return pd.DataFrame(rows)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m validation.fin_wetting", description=__doc__.split("\n")[0])
    parser.add_argument("--part", choices=("frequency", "map", "full-map", "long", "vehicle"), default="frequency")
    parser.add_argument("--wetting", type=int, nargs="+", default=[0, 1], help="fin_wetting values")
    parser.add_argument("--band", type=float, default=fins.DEFAULT_WETTING_BAND, help="fin_wetting_band [chords]")
    parser.add_argument("--csv", default=None, help="map parts: write each map to CSV (PREFIX-<wetting>.csv)")
    args = parser.parse_args(argv)
    pd.set_option("display.width", 250)
    pd.set_option("display.max_columns", 30)
    pd.set_option("display.max_colwidth", 400)
    for wetting in args.wetting:
        if args.part == "frequency":
            print(pitch_mode_table(wetting, args.band).to_string(index=False), flush=True)
        elif args.part == "long":
            table = long_run_table(wetting, args.band)
            for gas, group in table.groupby("gas", sort=False):
                print(f"fin_wetting = {wetting}, long runs, gas {gas}, {len(group)} cases: {regime_counts(group)}",
                      flush=True)
            if args.csv:
                table.to_csv(f"{args.csv}-{wetting}.csv", index=False)
        elif args.part == "vehicle":
            print(f"fin_wetting = {wetting}, band {args.band:g} chords")
            print(vehicle_table(wetting, args.band).to_string(index=False), flush=True)
        else:
            table = regime_map(wetting, args.band, full=args.part == "full-map")
            print(f"fin_wetting = {wetting}, band {args.band:g} chords, {len(table)} cases: {regime_counts(table)}",
                  flush=True)
            if args.csv:
                table.to_csv(f"{args.csv}-{wetting}.csv", index=False)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
