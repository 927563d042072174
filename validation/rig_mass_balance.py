"""The rig's mass balance about its pivot: what a gravity moment does to the regimes (docs/rig-runs.md section 14).

The study was made on the rig that was the default until 2026-12-13 (``tank_data/rig_assumptions_balanced_120mm.toml``),
statically balanced: its mass centre on the pivot, so that gravity exerts no moment and the hydrodynamic moments
alone decide the regime. The default rig since (``tank_data/rig_assumptions.toml``, docs/rig-runs.md section 21) has
its mass centre 0.05 m aft of the pivot; the offsets below are absolute (0 is balanced), the report marks the assumed
rig's own (:func:`own_offset`) and takes its rows from the rig part's map. [P] section 10
gives neither the pivot nor the mass centre (Fig. 14 is a scheme without dimensions), so a model that is
tail-heavy about its suspension is as much an assumption as a balanced one. This module moves the mass
centre aft of the pivot by an offset ``d`` (the pivot, the body, the fins and the cavitator stay where they
are; only the mass distribution changes): gravity then pulls the tail down with the moment
``m g d cos(psi)``. Two things change with it, and the study says which it keeps: by default the inertia about
the mass centre is kept (an ASSUMPTION: real ballast would change it too), so the inertia about the pivot grows
by ``m d^2`` (parallel axes; +46 % at 0.2 m); ``inertia="pivot"`` keeps the inertia about the pivot instead, a
control that changes the gravity moment alone. It reruns the report's grid starts at the assumed cone over the
tank's rotary-angle adapters.

This is a SENSITIVITY study: nothing here is adopted (the default rig's 0.05 m offset came from another rule, the
planing-law domain of docs/rig-runs.md section 20, not from this study), and the offsets are a grid of study
choices, not fitted values. It answers one question the
gas-treatment diagnostic (:mod:`validation.rig_pulsation`, docs/rig-runs.md section 13) leaves open: is the
model's lower-wall planing lost through its pulsating cavity whatever the rig, or only on a rig that
nothing holds against the lower wall?

Run: ``python -m validation.rig_mass_balance [--offsets 0 0.05 0.1 0.2] [--inertia mass-centre|pivot]
[--assumed-adapter] [--persistence]``: in process, the 90 grid starts per offset (5 adapters; about 15 s per
offset; 18 starts with ``--assumed-adapter``) and, with ``--persistence``, the lower-wall planing runs of the
offset that has the most of them continued to 3 s.

Public API
----------
``OFFSETS_M``
    The study's offsets of the mass centre aft of the pivot [m] (CHOICE).
``offset_rig(rig, offset, inertia="mass-centre") -> RigAssumptions``
    The assumed rig with its mass centre ``offset`` m aft of the pivot.
``gravity_moment(rig, offset) -> float``
    ``m g d`` [N m], the tail-down moment at zero pitch.
``grid_cases(rig=None, tank=None, all_adapters=True) -> list[MapCase]``
    The report's grid starts at the assumed cone, at every adapter or at the assumed one.
``balance_table(offsets=OFFSETS_M, cases=None, run=rig.run_in_process, inertia="mass-centre") -> DataFrame``
    One row per offset and case (columns :data:`COLUMNS`).
``regime_counts(table) -> DataFrame``
    Regime counts, one column per offset.
``window_verdicts(frame, width=0.5) -> list[str]``
    The classifier's verdict on each ``width`` s window of a run (persistence beyond the 1 s runs).
``for_report(table, frames, run) -> DataFrame``
    The report's use: the assumed rig's own offset from the part's own map, the other offsets through its FMU.
``own_offset(rig) -> float``
    The rig's own mass-centre offset aft of its pivot [m].
``report_note(table, own=None) -> str``
    One sentence on the table for the report's lower-wall checks (``own``: the assumed rig's offset, marked).
``main(argv=None)``

References
----------
[P] Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone cavitators"
    (``shared/seed``), section 10, Fig. 14.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import time as _time

import pandas as pd

from supercav_fmu.checks import ParameterError, check_range
from supercav_fmu.constants import GRAVITY

from . import regimes as rg
from . import rig
from .tank_data import RigAssumptions, TankTest, load_rig_assumptions, load_tank_test

#: Offsets of the mass centre aft of the pivot [m] (CHOICE of study grid: 0, the earlier default's balanced rig;
#: 0.05 and 0.1 m, a few per cent of the 1.2 m model, what a rig's trimming ballast could leave; 0.2 m, a
#: clearly tail-heavy model, about the gravity moment at which the first in-process sweep of 2026-12-12
#: saw the lower-wall planing take over).
OFFSETS_M = (0.0, 0.05, 0.1, 0.2)
#: Duration of the persistence runs [s] (as :data:`validation.rig_pulsation.PERSISTENCE_DURATION`).
PERSISTENCE_DURATION = 3.0
#: Width of the windows :func:`window_verdicts` classifies [s] (the map's settled window).
WINDOW_WIDTH = 1.0 - rig.SETTLE_TIME
#: Columns of :func:`balance_table`.
COLUMNS = ["mass_centre_offset_m", "gravity_moment_N_m", "pivot_inertia_kg_m2", "start_pitch_deg", "towing_speed_m_s", "cone_angle_deg",
           "rotary_angle_deg", "regime", "lower_fraction", "upper_fraction", "pitch_range_deg", "mean_pitch_deg",
           "sigma_min", "sigma_max", "error"]


#: What :func:`offset_rig` keeps of the assumed inertia: about the mass centre (default) or about the pivot.
INERTIA_KEPT = ("mass-centre", "pivot")


def offset_rig(assumptions: RigAssumptions, offset: float, inertia: str = "mass-centre") -> RigAssumptions:
    """The assumed rig with its mass centre ``offset`` [m] aft of the pivot (> 0: tail-heavy).

    ``inertia="mass-centre"`` (default): the inertia about the mass centre is the assumed rig's
    (:func:`validation.rig.inertia_about_mass_centre`, an ASSUMPTION) and the inertia about the pivot becomes
    ``I_cg + m offset^2`` (parallel axes). ``inertia="pivot"``: the inertia about the pivot is kept (the
    gravity moment is then the only change; needs ``I_pivot > m offset^2``). Mass, body, fins, pivot and
    cavitator are unchanged.

    Raises
    ------
    ParameterError
        If the mass centre would leave the body (``offset`` outside
        ``[-pivot_station, model_length - pivot_station]``), ``inertia`` is not one of :data:`INERTIA_KEPT`, or
        the kept pivot inertia is below ``m offset^2``.
    """
    where = "rig_mass_balance.offset_rig"
    check_range("offset", offset, -assumptions.pivot_station, assumptions.model_length - assumptions.pivot_station,
                where, "m")
    if inertia not in INERTIA_KEPT:
        raise ParameterError(f"{where}: inertia = {inertia!r} is not one of {list(INERTIA_KEPT)}")
    offset = float(offset)
    if inertia == "pivot":
        pivot_inertia = assumptions.pitch_inertia_about_pivot
        rig.inertia_about_mass_centre(pivot_inertia, assumptions.mass, assumptions.pivot_station,
                                      assumptions.pivot_station + offset)  # raises if below m d^2
    else:
        inertia_cg = rig.inertia_about_mass_centre(assumptions.pitch_inertia_about_pivot, assumptions.mass,
                                                   assumptions.pivot_station, assumptions.mass_centre_station)
        pivot_inertia = inertia_cg + assumptions.mass * offset ** 2
    return dataclasses.replace(assumptions, mass_centre_station=assumptions.pivot_station + offset,
                               pitch_inertia_about_pivot=pivot_inertia)


def gravity_moment(assumptions: RigAssumptions, offset: float) -> float:
    """Tail-down gravity moment about the pivot at zero pitch, ``m g d`` [N m]."""
    return assumptions.mass * GRAVITY * float(offset)


def grid_cases(assumptions: RigAssumptions | None = None, tank: TankTest | None = None,
               all_adapters: bool = True) -> list[rig.MapCase]:
    """The report's grid starts (:func:`validation.rig.default_grid`) at the assumed cone: at every rotary-angle
    adapter of the tank (90 starts), or at the assumed adapter only (18) with ``all_adapters=False``."""
    assumptions = load_rig_assumptions() if assumptions is None else assumptions
    tank = load_tank_test() if tank is None else tank
    return rig.assumed_cone_grid_cases(rig.default_grid(assumptions, tank), all_adapters)


def _sigma_range(frame) -> tuple[float, float]:
    if frame is None or not len(frame):
        return math.nan, math.nan
    window = frame.loc[frame["time_s"] >= rig.SETTLE_TIME, "cavitation_number"]
    if window.empty:
        return math.nan, math.nan
    return float(window.min()), float(window.max())


def offset_rows(variant: RigAssumptions, offset: float, cases, table: pd.DataFrame, frames: dict) -> pd.DataFrame:
    """The :data:`COLUMNS` rows of ``cases`` run on the rig ``variant`` (mass centre ``offset`` [m] aft of its
    pivot), from their map ``table`` (rows in the order of ``cases``, :func:`validation.rig.regime_table`) and
    run ``frames`` (case key -> frame)."""
    gravity = gravity_moment(variant, offset)
    rows = []
    for case, (_, row) in zip(cases, table.iterrows()):
        sigma = _sigma_range(frames.get(case.key))
        rows.append([float(offset), gravity, variant.pitch_inertia_about_pivot, case.start_pitch_deg, case.speed,
                     case.cone_angle_deg, case.rotary_angle_deg, row["regime"], row["lower_fraction"],
                     row["upper_fraction"], row["pitch_range_deg"], row["mean_pitch_deg"], *sigma, row["error"]])
    return pd.DataFrame(rows, columns=COLUMNS)


def balance_table(offsets=OFFSETS_M, cases=None, run=rig.run_in_process, progress=None,
                  inertia: str = "mass-centre") -> pd.DataFrame:
    """The ``cases`` (default :func:`grid_cases`) on the rig of each offset [m]: verdict and its numbers.

    ``run`` is :func:`validation.rig.run_in_process` or ``FmuRig(...).run``; ``progress(text)`` is called
    after each offset; ``inertia`` as :func:`offset_rig`. Everything but the mass centre and the pivot inertia
    is the report's rig run.
    """
    assumptions, tank = load_rig_assumptions(), load_tank_test()
    cases = grid_cases(assumptions, tank) if cases is None else list(cases)
    parts = []
    for offset in offsets:
        frames: dict = {}
        variant = offset_rig(assumptions, offset, inertia)
        table = rig.regime_table(rig.case_runner(run, variant, tank, keep=frames), cases)
        parts.append(offset_rows(variant, offset, cases, table, frames))
        if progress is not None:
            progress(f"mass centre {offset:+g} m aft of the pivot: "
                     + ", ".join(f"{k} {v}" for k, v in table["regime"].value_counts().items()))
    return pd.concat(parts, ignore_index=True)


def for_report(table: pd.DataFrame, frames: dict, run, progress=None) -> pd.DataFrame:
    """The report's use: the grid starts of :func:`grid_cases` at the offsets of :data:`OFFSETS_M` and at the
    assumed rig's own offset (:func:`own_offset`), that rig's rows taken from the rig part's own map ``table`` and
    ``frames`` (the same runs), the others run with ``run`` (``FmuRig(...).run``); rows in increasing offset."""
    cases = grid_cases()
    by_key = {rig.row_key(row): row for _, row in table.iterrows()}
    missing = [case.key for case in cases if case.key not in by_key]
    if missing:
        raise ParameterError(f"rig_mass_balance.for_report: the map lacks the grid starts {missing[:3]} "
                             f"({len(missing)} of {len(cases)})")
    assumptions = load_rig_assumptions()
    own = own_offset(assumptions)
    assumed = offset_rows(assumptions, own, cases, pd.DataFrame([by_key[case.key] for case in cases]), frames)
    others = [offset for offset in OFFSETS_M if not math.isclose(offset, own, abs_tol=1e-9)]
    table = pd.concat([assumed, balance_table(others, cases, run, progress)], ignore_index=True)
    return table.sort_values("mass_centre_offset_m", kind="stable", ignore_index=True)


def own_offset(assumptions: RigAssumptions) -> float:
    """The assumed rig's own mass-centre offset aft of its pivot [m] (``mass_centre_station - pivot_station``)."""
    return round(assumptions.mass_centre_station - assumptions.pivot_station, 9)


def regime_counts(table: pd.DataFrame) -> pd.DataFrame:
    """Regime counts (rows: regime, columns: mass-centre offset [m]) of a :func:`balance_table`."""
    counts = table.groupby("mass_centre_offset_m")["regime"].value_counts().unstack(0)
    return counts.fillna(0).astype(int)


def window_verdicts(frame: pd.DataFrame, width: float = WINDOW_WIDTH) -> list[str]:
    """The classifier's verdict on each consecutive ``width`` s window of a run, from t = 0.

    Each window is classified as a whole (its own settled window; :func:`validation.regimes.classify_regime`
    with ``settle_time`` at the window's start); an incomplete last window is dropped.
    """
    check_range("width", width, 0.05, 10.0, "rig_mass_balance.window_verdicts", "s")
    time = frame["time_s"].to_numpy(dtype=float)
    verdicts = []
    start = 0.0
    while len(time) and start + width <= time[-1] + 1e-9:
        inside = (time >= start - 1e-9) & (time < start + width - 1e-9)
        window = frame[inside]
        verdicts.append(rg.classify_regime(window["time_s"].to_numpy(dtype=float),
                                           window["pitch_deg"].to_numpy(dtype=float) * math.pi / 180.0,
                                           window["wall_contact"].to_numpy(dtype=float), settle_time=start))
        start += width
    return verdicts


def persistence(table: pd.DataFrame, offset: float, duration: float = PERSISTENCE_DURATION,
                run=rig.run_in_process, inertia: str = "mass-centre") -> pd.DataFrame:
    """The lower-wall planing runs of ``table`` at ``offset`` continued to ``duration`` s: the verdict of
    each :data:`WINDOW_WIDTH` window, how far the run got and why it stopped ("" if it ran to the end);
    ``inertia`` as :func:`offset_rig` (use the table's)."""
    assumptions, tank = load_rig_assumptions(), load_tank_test()
    variant = offset_rig(assumptions, offset, inertia)
    selected = table[(table["mass_centre_offset_m"] == offset) & (table["regime"] == rg.LOWER_WALL_PLANING)]
    rows = []
    for _, row in selected.iterrows():
        parameters = rig.rig_parameters(variant, tank, start_pitch_deg=row["start_pitch_deg"],
                                        towing_speed=row["towing_speed_m_s"])
        inputs = rig.rig_inputs(variant, tank, cone_angle_deg=row["cone_angle_deg"],
                                rotary_angle_deg=row["rotary_angle_deg"])
        frame = run(parameters, inputs, duration, rig.COMMUNICATION_STEP)
        verdicts = window_verdicts(frame)
        kept = next((k for k, verdict in enumerate(verdicts) if verdict != rg.LOWER_WALL_PLANING and k > 0),
                    len(verdicts))
        rows.append({"start_pitch_deg": row["start_pitch_deg"], "towing_speed_m_s": row["towing_speed_m_s"],
                     "windows": " ".join(verdicts), "planing_until_s": kept * WINDOW_WIDTH,
                     "ran_to_s": float(frame["time_s"].iloc[-1]) if len(frame) else 0.0,
                     "stop_reason": frame.attrs.get("stop_reason", "")})
    return pd.DataFrame(rows)


def report_note(table: pd.DataFrame, own: float | None = None) -> str:
    """One sentence for the report's lower-wall checks: lower- and upper-wall planing per offset, and the
    adapters [deg] they were found at ("" if empty); ``own`` [m]: the assumed rig's own offset, so marked."""
    if table.empty:
        return ""

    def label(offset):
        return ", the assumed rig" if own is not None and math.isclose(offset, own, abs_tol=1e-9) else ""

    def found(group, regime):
        hits = group[group["regime"] == regime]
        adapters = ", ".join(f"{r:+g}" for r in sorted(set(hits["rotary_angle_deg"])))
        return f"{len(hits)}" + (f" (delta_z {adapters} deg)" if len(hits) else "")

    parts = [f"{offset:g} m{label(offset)} ({group['gravity_moment_N_m'].iloc[0]:.0f} N m): lower "
             f"{found(group, rg.LOWER_WALL_PLANING)}, upper {found(group, rg.UPPER_WALL_PLANING)} of {len(group)}"
             for offset, group in table.groupby("mass_centre_offset_m")]
    return ("Sensitivity, the other offsets not adopted (the mass centre placed d aft of the pivot, 0 on it, the "
            "inertia about it kept, so that the pivot inertia is I_cg + m d^2; the rest of the rig and the gas "
            "balance unchanged; "
            "rig_mass_balance.csv, docs/rig-runs.md section 14), grid starts classified lower- / upper-wall "
            "planing per offset: " + "; ".join(parts) + ".")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m validation.rig_mass_balance", description=__doc__.splitlines()[0])
    parser.add_argument("--offsets", type=float, nargs="+", default=list(OFFSETS_M),
                        help="mass-centre offsets aft of the pivot [m] (default %(default)s)")
    parser.add_argument("--inertia", choices=INERTIA_KEPT, default="mass-centre",
                        help="which inertia the offset keeps (default %(default)s; 'pivot': the gravity moment alone)")
    parser.add_argument("--assumed-adapter", action="store_true",
                        help="the 18 grid starts at the assumed 0 deg adapter only (default: all five adapters)")
    parser.add_argument("--persistence", action="store_true",
                        help="continue the lower-wall planing runs of the offset with the most of them to 3 s")
    args = parser.parse_args(argv)
    started = _time.perf_counter()
    try:
        table = balance_table(args.offsets, grid_cases(all_adapters=not args.assumed_adapter),
                              progress=lambda text: print(f"[mass balance] {text}", flush=True), inertia=args.inertia)
    except ParameterError as error:
        parser.error(str(error))
    print(table.drop(columns=["cone_angle_deg", "rotary_angle_deg"]).to_string(index=False))
    print(regime_counts(table).to_string())
    print(f"({len(table)} runs in {_time.perf_counter() - started:.0f} s)", flush=True)
    if args.persistence:
        lower = table[table["regime"] == rg.LOWER_WALL_PLANING]
        if lower.empty:
            print("no lower-wall planing run to continue")
        else:
            offset = float(lower["mass_centre_offset_m"].value_counts().idxmax())
            print(f"lower-wall planing runs at {offset:g} m continued to {PERSISTENCE_DURATION:g} s "
                  f"(verdict per {WINDOW_WIDTH:g} s window):")
            print(persistence(table, offset, inertia=args.inertia).to_string(index=False))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
