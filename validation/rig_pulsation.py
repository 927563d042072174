"""What the cavity's gas treatment does to the rig's regimes (docs/rig-runs.md section 13).

The model's tank cavity self-oscillates: its breathing mode (gas spring of the free volume against
the Logvinovich sections' inertia) is linearly unstable at the rig's sigma_v / sigma ~ 135, as
Paryshev's criterion expects, and the leakage laws hardly damp it (docs/rig-runs.md section 12,
:mod:`supercav_fmu.cavity_breathing`). This module reruns rig cases under the model option
``cavity_pressure_mode`` (:data:`GAS_TREATMENTS`): the gas balance (the model); the cavity pressure
held at its value at the start (the gas equilibrium ``Simulation.initialize`` finds); the cavitation
number held at its start value at the cavitator's current depth (p_c follows the cavitator's depth
at once). The last two have no breathing mode; they differ in how p_c answers the motion (not at all,
or through the depth), so together they separate the pulsation from the quasi-static coupling of p_c to
the pitch motion. Everything else (sections expanding against ``p_inf(birth depth) - p_c``, the loads,
the rig, the classifier) is the report's.

This is a DIAGNOSTIC: modes 1 and 2 are simplifications the model offers, not the paper's model (which
has the gas balance) nor the shipped default, and no check of the report depends on them. The report
reruns its lower-wall trim cases with both through the FMU and draws one of them (figure
``rig_pulsation``), so that the reader of the failing lower-wall checks sees what they show.

Run: ``python -m validation.rig_pulsation [--whole-map]``: in process, the lower-wall trims of the map
at the nose-up adapters and their 0.1 deg neighbours under the three treatments (about 15 s); with
``--whole-map`` also the regime counts of the map (150 cases on the default rig, 147 on the earlier one) under each
(about 80 s).

Public API
----------
``GAS_TREATMENTS``
    ``("gas balance", "p_c held", "sigma held")``; ``TREATMENT_PARAMETERS`` their interface parameters.
``lower_trim_cases(grid=None) -> list[MapCase]``
    The map's starts at the model's lower-wall trims and 0.1 deg either side.
``pulsation_table(cases, treatments=GAS_TREATMENTS, frames=None, run=rig.run_in_process) -> DataFrame``
    One row per case and treatment (columns :data:`COLUMNS`).
``for_report(cases, table, frames, run)``, ``diagnostic_note(rows)``
    The report's use: held reruns of its own map's lower-wall cases, and the sentence for its checks.
``long_runs(cases, run, treatments=LONG_RUN_TREATMENTS, duration=2.0) -> DataFrame``, ``long_run_note(table, f)``
    The grid starts run to 2 s and classified over 0.5-2 s (the model's slow wall-to-wall cycles), and the
    sentence for the report's ricochet checks.
``whole_map_counts(treatments=GAS_TREATMENTS) -> DataFrame``
    Regime counts of the report's map under each treatment.
``main(argv=None)``
"""

from __future__ import annotations

import argparse
import math
import time as _time

import numpy as np
import pandas as pd

from supercav_fmu import simulation as _simulation
from supercav_fmu.checks import ParameterError, check_positive

from . import rig
from .tank_data import load_rig_assumptions, load_tank_test

GAS_BALANCE = "gas balance"
HELD = "p_c held"
SIGMA_HELD = "sigma held"
#: The gas treatments compared: the model's own gas balance; p_c held at the start's value; sigma held at
#: the start's value at the cavitator's current depth (p_c follows the depth at once: the linearisation's
#: gas-in-equilibrium limit). Neither of the last two has the breathing mode.
GAS_TREATMENTS = (GAS_BALANCE, HELD, SIGMA_HELD)
#: Start of the window of the sigma statistics [s] (after the start transient, as the ringing window of
#: :mod:`validation.rig_convergence`).
SIGMA_WINDOW_START = 0.3
#: The case the report draws: the middle towing speed of the grid, the first nose-up adapter, the
#: neighbour 0.1 deg above the model's lower-wall trim there (chosen as the first such case of the map,
#: not on its outcome).
REPORT_CASE = {"speed": 8.5, "rotary_angle_deg": 7.5, "offset_deg": rig.TRIM_START_OFFSET_DEG}
#: Columns of :func:`pulsation_table`.
COLUMNS = ["start_pitch_deg", "towing_speed_m_s", "cone_angle_deg", "rotary_angle_deg", "start_data",
           "trim_pitch_deg", "gas", "regime", "lower_fraction", "pitch_range_deg", "amplification",
           "sigma_min", "sigma_max", "sigma_std", "error"]


#: The interface parameters of each treatment (on top of :func:`validation.rig.rig_parameters`).
TREATMENT_PARAMETERS = {GAS_BALANCE: {}, HELD: {"cavity_pressure_mode": _simulation.PRESSURE_HELD},
                        SIGMA_HELD: {"cavity_pressure_mode": _simulation.SIGMA_HELD}}


def treatment_parameters(treatment: str) -> dict:
    """The interface parameters of a gas treatment (:data:`TREATMENT_PARAMETERS`)."""
    if treatment not in TREATMENT_PARAMETERS:
        raise ParameterError(f"rig_pulsation.treatment_parameters: treatment = {treatment!r} is not one of "
                             f"{list(TREATMENT_PARAMETERS)}")
    return dict(TREATMENT_PARAMETERS[treatment])


def lower_trim_cases(grid: rig.MapGrid | None = None) -> list[rig.MapCase]:
    """The map's starts at the model's lower-wall trims and 0.1 deg either side (every adapter and speed
    of ``grid``, default the report's :func:`validation.rig.default_grid`)."""
    if grid is None:
        grid = rig.default_grid(load_rig_assumptions(), load_tank_test())
    return [case for case in rig.trim_cases(grid) if case.start_data.startswith("lower-wall trim")]


def _sigma_statistics(frame: pd.DataFrame) -> tuple[float, float, float]:
    window = frame.loc[frame["time_s"] >= SIGMA_WINDOW_START, "cavitation_number"].to_numpy()
    if window.size == 0:
        return math.nan, math.nan, math.nan
    return float(window.min()), float(window.max()), float(window.std())


def pulsation_table(cases, treatments=GAS_TREATMENTS, frames: dict | None = None,
                    run=rig.run_in_process) -> pd.DataFrame:
    """Each case under each gas treatment: verdict, lower-wall share, pitch range, amplification of the
    0.1 deg start offset (:func:`validation.rig.disturbance_amplification`; NaN at the trim itself) and
    sigma's range and standard deviation from :data:`SIGMA_WINDOW_START` on.

    ``frames``, if given, is filled with ``(treatment, case key) -> frame``; ``run`` is
    :func:`validation.rig.run_in_process` or ``FmuRig(...).run``.
    """
    assumptions, tank = load_rig_assumptions(), load_tank_test()
    parts = []
    for treatment in treatments:
        keep: dict = {}
        run_case = rig.case_runner(run, assumptions, tank, keep=keep, **treatment_parameters(treatment))
        parts.append(treatment_rows(cases, rig.regime_table(run_case, cases), keep, treatment))
        if frames is not None:
            frames.update({(treatment, key): frame for key, frame in keep.items()})
    return pd.concat(parts, ignore_index=True)


def treatment_rows(cases, table: pd.DataFrame, frames: dict, treatment: str) -> pd.DataFrame:
    """The :data:`COLUMNS` rows of ``cases`` from a map ``table`` of them (same order) and their run
    ``frames`` (case key -> frame), labelled ``treatment``."""
    rows = []
    for case, (_, row) in zip(cases, table.iterrows()):
        frame = frames.get(case.key)
        offset = case.start_pitch_deg - case.trim_pitch_deg
        amplification = (rig.disturbance_amplification(frame, case.trim_pitch_deg, abs(offset))
                         if frame is not None and abs(offset) > 1e-9 else math.nan)
        sigma = _sigma_statistics(frame) if frame is not None else (math.nan,) * 3
        rows.append([case.start_pitch_deg, case.speed, case.cone_angle_deg, case.rotary_angle_deg,
                     case.start_data, case.trim_pitch_deg, treatment, row["regime"], row["lower_fraction"],
                     row["pitch_range_deg"], amplification, *sigma, row["error"]])
    return pd.DataFrame(rows, columns=COLUMNS)


def for_report(cases, table: pd.DataFrame, frames: dict, run):
    """The report's use of this diagnostic, from the rig part's own map (the model's gas balance) and
    its ``run`` (``FmuRig(...).run``): its lower-wall trim cases rerun with p_c held.

    Returns
    -------
    (DataFrame, (MapCase, dict) or None)
        The :func:`pulsation_table` rows of both treatments, and the :data:`REPORT_CASE` with its two
        frames for the figure (None if the map has no such case).
    """
    lower = [case for case in cases if case.start_data.startswith("lower-wall trim")]
    if not lower:
        return pd.DataFrame(columns=COLUMNS), None
    by_key = {rig.row_key(row): row for _, row in table.iterrows()}
    model_table = pd.DataFrame([by_key[case.key] for case in lower])
    held_frames: dict = {}
    rows = pd.concat([treatment_rows(lower, model_table, frames, GAS_BALANCE),
                      pulsation_table(lower, (HELD, SIGMA_HELD), held_frames, run)], ignore_index=True)
    figure_case = next((case for case in lower if case.speed == REPORT_CASE["speed"]
                        and case.rotary_angle_deg == REPORT_CASE["rotary_angle_deg"]
                        and abs(case.start_pitch_deg - case.trim_pitch_deg - REPORT_CASE["offset_deg"]) < 1e-9),
                       None)
    if figure_case is None or figure_case.key not in frames:
        return rows, None
    by_treatment = {GAS_BALANCE: frames[figure_case.key]}
    by_treatment.update({treatment: held_frames[(treatment, figure_case.key)] for treatment in (HELD, SIGMA_HELD)})
    return rows, (figure_case, by_treatment)


def diagnostic_note(rows: pd.DataFrame) -> str:
    """One sentence for the lower-wall checks of the report: the trim neighbours' verdicts and
    amplifications under each treatment of ``rows`` (:func:`for_report`); "" without neighbours."""
    near = rows[rows["amplification"].notna()]
    if near.empty:
        return ""
    parts = []
    for treatment in dict.fromkeys(near["gas"]):
        group = near[near["gas"] == treatment]
        planing = int((group["regime"] == rig.rg.LOWER_WALL_PLANING).sum())
        parts.append(f"{treatment}: {planing} of {len(group)} classified lower-wall planing, amplification "
                     f"{group['amplification'].min():.2f}-{group['amplification'].max():.2f}, sigma "
                     f"{group['sigma_min'].min():.4f}-{group['sigma_max'].max():.4f}")
    return (f"Diagnostic, not the shipped model (cavity_pressure_mode 1: p_c held at the start's value; 2: sigma "
            f"held at the cavitator's current depth; neither has the cavity's unstable breathing mode; figure "
            f"rig_pulsation, docs/rig-runs.md sections 12-13), the {len(near) // len(parts)} trim neighbours: "
            + "; ".join(parts) + ".")


#: Length of the persistence runs [s] (three times the map's 1 s runs) and the pitch deviation that
#: counts as having left the trim [deg] (ten times the 0.1 deg start offset).
PERSISTENCE_DURATION = 3.0
PERSISTENCE_LIMIT_DEG = 1.0


def persistence(cases, run, treatments=(GAS_BALANCE, HELD), duration: float = PERSISTENCE_DURATION) -> pd.DataFrame:
    """Trim-neighbour ``cases`` continued to ``duration`` s under each treatment: when the pitch first
    leaves the trim by more than :data:`PERSISTENCE_LIMIT_DEG` (NaN: never), the largest deviation after
    the map's 1 s window (:data:`validation.rig.RUN_DURATION`), how far the run got and why it stopped
    (the model's stop reason; "" if it ran to the end). ``run`` as :func:`pulsation_table`'s."""
    assumptions, tank = load_rig_assumptions(), load_tank_test()
    rows = []
    for treatment in treatments:
        run_case = rig.case_runner(run, assumptions, tank, duration=duration, **treatment_parameters(treatment))
        for case in cases:
            try:
                frame = run_case(case.start_pitch_deg, case.speed, case.cone_angle_deg, case.rotary_angle_deg)
            except rig.RigRunStopped as stopped:  # a stop is a result here: keep its rows and reason
                frame = stopped.frame
            deviation = (frame["pitch_deg"] - case.trim_pitch_deg).abs()
            left = frame.loc[deviation > PERSISTENCE_LIMIT_DEG, "time_s"]
            after = deviation[frame["time_s"] >= rig.RUN_DURATION]
            rows.append({"start_data": case.start_data, "towing_speed_m_s": case.speed,
                         "rotary_angle_deg": case.rotary_angle_deg, "gas": treatment,
                         "left_trim_at_s": float(left.iloc[0]) if len(left) else math.nan,
                         "max_deviation_after_window_deg": float(after.max()) if len(after) else math.nan,
                         "ran_to_s": float(frame["time_s"].iloc[-1]),
                         "stop_reason": frame.attrs.get("stop_reason", "")})
    return pd.DataFrame(rows)


def persistence_note(rows: pd.DataFrame) -> str:
    """One sentence on :func:`persistence` rows for the report's regime checks ("" without rows)."""
    if rows.empty:
        return ""
    parts = []
    for treatment in dict.fromkeys(rows["gas"]):
        group = rows[rows["gas"] == treatment]
        left = group["left_trim_at_s"].dropna()
        stopped = group[group["stop_reason"].fillna("").astype(str) != ""]
        text = (f"{treatment}: {len(left)} of {len(group)} left the trim by more than {PERSISTENCE_LIMIT_DEG:g} deg"
                + (f" (at {left.min():.2f}-{left.max():.2f} s)" if len(left) else "")
                + (f", {len(stopped)} stopped by the model at {stopped['ran_to_s'].min():.2f}-"
                   f"{stopped['ran_to_s'].max():.2f} s" if len(stopped) else "")
                + f", largest |psi - psi*| after {rig.RUN_DURATION:g} s "
                  f"{group['max_deviation_after_window_deg'].max():.3f} deg")
        parts.append(text)
    named = {"start_data", "rotary_angle_deg", "towing_speed_m_s"} <= set(rows.columns)
    starts = ", ".join(dict.fromkeys(f"{row.start_data} (delta_z {row.rotary_angle_deg:+g} deg, "
                                     f"{row.towing_speed_m_s:g} m/s)" for row in rows.itertuples())) if named \
        else "the trim neighbours"
    return (f"Beyond the 1 s window ({starts} continued to {PERSISTENCE_DURATION:g} s, "
            f"rig_persistence.csv; docs/rig-runs.md sections 13, 21): " + "; ".join(parts) + ".")


#: Length of the longer runs of :func:`long_runs` [s] (CHOICE, 2026-12-12, after a study found the model's
#: wall-to-wall cycles at 1.7-2.6 Hz with p_c held, which the classifier cannot count as a ricochet in the map's
#: 0.5 s window: four lower/upper changes need f >~ 3 Hz there; docs/rig-runs.md sections 15-16). The settled
#: window stays :data:`validation.rig.SETTLE_TIME` = 0.5 s onward, so it is 1.5 s long.
LONG_RUN_DURATION = 2.0
#: The treatments of the longer runs: the model, and p_c held (no breathing mode, which ends most gas-balance
#: runs within 2 s).
LONG_RUN_TREATMENTS = (GAS_BALANCE, HELD)


def long_runs(cases, run=rig.run_in_process, treatments=LONG_RUN_TREATMENTS,
              duration: float = LONG_RUN_DURATION, frames: dict | None = None) -> pd.DataFrame:
    """The ``cases`` run to ``duration`` s under each treatment and classified over ``SETTLE_TIME .. duration``:
    the map table of :func:`validation.rig.regime_table` (ricochet frequencies included) with a column ``gas``.
    A run the model stops before ``duration`` is "undetermined" with the reason, as in the map. ``frames``, if
    given, is filled with ``(treatment, case key) -> frame`` of the runs classified a ricochet (figures)."""
    check_positive("duration", duration, "rig_pulsation.long_runs", "s")
    assumptions, tank = load_rig_assumptions(), load_tank_test()
    parts = []
    for treatment in treatments:
        keep: dict = {}
        table = rig.regime_table(rig.case_runner(run, assumptions, tank, duration=duration, keep=keep,
                                                 **treatment_parameters(treatment)), cases)
        if frames is not None:
            for _, row in table[table["regime"] == rig.rg.RICOCHET].iterrows():
                frames[(treatment, rig.row_key(row))] = keep[rig.row_key(row)]
        table.insert(0, "duration_s", float(duration))
        table.insert(0, "gas", treatment)
        parts.append(table)
    return pd.concat(parts, ignore_index=True)


def long_run_note(table: pd.DataFrame, reference_hz: float) -> str:
    """One sentence on :func:`long_runs` for the report's ricochet checks: per treatment, the regime counts and
    each ricochet's case and frequency (spectral / crossings) against ``reference_hz`` ("" without rows)."""
    if table.empty:
        return ""
    parts = []
    cones = sorted(set(table["cone_angle_deg"])) if "cone_angle_deg" in table else []
    several_cones = len(cones) > 1
    for treatment in dict.fromkeys(table["gas"]):
        group = table[table["gas"] == treatment]
        counts = {regime: int((group["regime"] == regime).sum()) for regime in rig.rg.RECORDED_REGIMES}
        ricochets = group[group["regime"] == rig.rg.RICOCHET]
        cycles = "; ".join(
            f"{row['frequency_Hz']:.2f} / {row['frequency_crossings_Hz']:.2f} Hz "
            f"({100 * (row['frequency_Hz'] / reference_hz - 1):+.0f} %) at psi0 {row['start_pitch_deg']:+g} deg, "
            f"{row['towing_speed_m_s']:g} m/s, delta_z {row['rotary_angle_deg']:+g} deg"
            + (f", {row['cone_angle_deg']:g} deg cone" if several_cones else "")
            + (f", nose frustum wetted {row['forebody_wetted_share']:.0%} of the window"
               if row.get("forebody_wetted_share", 0.0) > 0.0 else "")
            for _, row in ricochets.iterrows())
        parts.append(f"{treatment}: lower-wall planing {counts[rig.rg.LOWER_WALL_PLANING]}, upper-wall "
                     f"{counts[rig.rg.UPPER_WALL_PLANING]}, ricochet {counts[rig.rg.RICOCHET]} of {len(group)}"
                     + (f" ({cycles})" if cycles else ""))
    any_ricochet = bool((table["regime"] == rig.rg.RICOCHET).any())
    durations = sorted(set(table["duration_s"]))
    if len(durations) != 1:
        raise ParameterError(f"rig_pulsation.long_run_note: the table mixes run lengths {durations} s")
    duration = durations[0]
    starts = (f"the {len(table) // len(parts)} grid starts of the assumed cone" if not several_cones else
              f"{len(table) // len(parts)} starts: " + ", ".join(
                  f"{int((table['cone_angle_deg'] == cone).sum()) // len(parts)} of the {cone:g} deg cone"
                  for cone in cones) + "; the other cones since 2026-12-13, after docs/rig-runs.md section 20 found "
                                      "ricochets at 120 deg with p_c held")
    return (f"Longer runs, a diagnostic outside the checks ({starts}; run to {duration:g} s and classified over "
            f"{rig.SETTLE_TIME:g}-{duration:g} s by the map's unchanged count of >= 4 lower/upper changes, which over this longer window admits cycles down "
            f"to about 1.3 Hz; the length was chosen after the energy study of docs/rig-runs.md section 15; "
            f"rig_long_runs.csv, section 16): " + "; ".join(parts)
            + (f"; frequencies against {reference_hz:g} Hz." if any_ricochet else "."))


def report_case_frames() -> tuple[rig.MapCase, dict]:
    """The :data:`REPORT_CASE` run under both treatments: ``(case, {treatment: frame})``."""
    from . import linear

    speed, rotary = REPORT_CASE["speed"], REPORT_CASE["rotary_angle_deg"]
    assumptions = load_rig_assumptions()
    cone = round(math.degrees(assumptions.cavitator_cone_angle), 9)
    trim = math.degrees(linear.rig_trim_point(speed, cone, "lower", delta_z_deg=rotary).pitch)
    case = rig.MapCase(trim + REPORT_CASE["offset_deg"], speed, cone, rotary,
                       f"lower-wall trim {REPORT_CASE['offset_deg']:+g} deg", trim)
    frames: dict = {}
    pulsation_table([case], frames=frames)
    return case, {treatment: frames[(treatment, case.key)] for treatment in GAS_TREATMENTS
                  if (treatment, case.key) in frames}


def whole_map_counts(treatments=GAS_TREATMENTS) -> pd.DataFrame:
    """Regime counts (rows: regime, columns: treatment) of the report's 147-case map, in process."""
    assumptions, tank = load_rig_assumptions(), load_tank_test()
    grid = rig.default_grid(assumptions, tank)
    cases = grid.cases() + rig.trim_cases(grid)
    counts = {}
    for treatment in treatments:
        table = rig.regime_table(rig.case_runner(rig.run_in_process, assumptions, tank,
                                                 **treatment_parameters(treatment)), cases)
        counts[treatment] = table["regime"].value_counts()
    return pd.DataFrame(counts).fillna(0).astype(int)


def format_table(table: pd.DataFrame) -> str:
    """A Markdown table: one line per case, a cell per treatment (verdict, lower share, amplification,
    sigma range)."""
    treatments = list(dict.fromkeys(table["gas"]))
    lines = ["| case (40 deg cone) | " + " | ".join(treatments) + " |",
             "|---" * (len(treatments) + 1) + "|"]
    keys = ["rotary_angle_deg", "towing_speed_m_s", "start_data"]
    for (rotary, speed, start), group in table.groupby(keys, sort=False):
        cells = []
        for treatment in treatments:
            row = group[group["gas"] == treatment].iloc[0]
            amplification = "" if np.isnan(row["amplification"]) else f", A {row['amplification']:.2f}"
            cells.append(f"{row['regime']} L{100 * row['lower_fraction']:.0f}{amplification}, "
                         f"sigma {row['sigma_min']:.4f}-{row['sigma_max']:.4f}")
        lines.append(f"| {rotary:+g} deg, {speed:g} m/s, {start} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m validation.rig_pulsation", description=__doc__.splitlines()[0])
    parser.add_argument("--whole-map", action="store_true",
                        help="also the regime counts of the whole map (150 cases on the default rig)")
    args = parser.parse_args(argv)
    started = _time.perf_counter()
    table = pulsation_table(lower_trim_cases())
    print(format_table(table))
    print(f"({len(table)} runs in {_time.perf_counter() - started:.0f} s)", flush=True)
    if args.whole_map:
        started = _time.perf_counter()
        print(whole_map_counts().to_string())
        print(f"(whole map in {_time.perf_counter() - started:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
