"""Step-convergence study of the rig's regime map (docs/rig-runs.md section 10).

Reruns, in process (:func:`validation.rig.run_in_process`, tested equal to the FMU to 1e-9), the cases
of the rig part's regime map whose verdict is one of the recorded regimes ([P] section 10: upper-wall
planing, ricochet, lower-wall planing) and the starts at the model's lower-wall trims and 0.1 deg either
side at the nose-up adapters (the "lower wall not steady" evidence, docs/rig-runs.md section 8), at
several fixed internal steps h of the model. The cavity section spacing follows V h (``Simulation``);
the communication step, the run length, the classifier and its settle time are those of the report
(:data:`validation.rig.COMMUNICATION_STEP`, :data:`~validation.rig.RUN_DURATION`,
:data:`~validation.rig.SETTLE_TIME`). Nothing of the model, the rig assumptions or the checks is changed;
the study is not part of the report (about 4 minutes on 2 cores).

Run: ``python -m validation.rig_convergence [--map report/rig_regime_map.csv] [--steps 1e-3 5e-4 2.5e-4]
[--jobs 2] [--whole-map] [--min-contact-dwell 0.039]``. Without ``--map`` the map (150 cases on the default rig, 147
on the earlier one) is first run in process at the report's 1 ms step to select the cases; ``--whole-map`` reruns
all of them instead.

Public API
----------
``map_cases() -> list[MapCase]``
    The report's map cases (:func:`validation.rig.default_grid`, :func:`validation.rig.trim_cases`).
``study_cases(table) -> list[MapCase]``
    The cases of a map table that the study reruns.
``convergence_table(cases, steps, ...) -> DataFrame``
    One row per case and step (columns :data:`COLUMNS`).
``verdict_changes(table) -> DataFrame``
    The cases whose verdict differs between the steps.
``format_table(table) -> str``
    A Markdown table, one line per case, a cell per step.
``main(argv=None)``
    Runs the study and prints the tables.
"""

from __future__ import annotations

import argparse
import math
import time as _time
from concurrent.futures import ProcessPoolExecutor
from functools import partial
from typing import Iterable, Sequence

import numpy as np
import pandas as pd

from . import regimes as rg
from . import rig
from .tank_data import load_rig_assumptions, load_tank_test

#: Internal steps of the study [s]: the report's 1 ms, halved and quartered.
STEPS = (1.0e-3, 5.0e-4, 2.5e-4)
#: The nose-up adapters whose lower-wall trims (and 0.1 deg neighbours) are rerun whatever their verdict [deg].
LOWER_TRIM_ADAPTERS_DEG = (7.5, 14.0)
#: Start of the window of the cavity-ringing amplitude (std of sigma) [s]: after the start transient.
RINGING_WINDOW_START = 0.3
#: The cavity-ringing reference case: 8.5 m/s, -6.9 deg (near the earlier default rig's upper-wall trim), 40 deg cone,
#: 0 deg adapter.
RINGING_CASE = rig.MapCase(-6.9, 8.5, 40.0, 0.0, "ringing reference")
#: Columns of :func:`convergence_table`.
COLUMNS = ["start_pitch_deg", "towing_speed_m_s", "cone_angle_deg", "rotary_angle_deg", "start_data",
           "trim_pitch_deg", "internal_step_s", "regime", "lower_fraction", "upper_fraction",
           "wall_alternations", "pitch_range_deg", "mean_pitch_deg", "frequency_Hz",
           "frequency_crossings_Hz", "frequency_cycles", "amplification", "sigma_std", "error",
           "run_time_s"]
_CASE_COLUMNS = COLUMNS[:6]
_SHORT = {rg.UPPER_WALL_PLANING: "UPPER", rg.LOWER_WALL_PLANING: "LOWER", rg.RICOCHET: "RICO",
          rg.NO_CONTACT: "none", rg.UNDETERMINED: "undet."}


def map_cases() -> list[rig.MapCase]:
    """The cases of the report's rig map: the grid of :func:`validation.rig.default_grid`, then
    :func:`validation.rig.trim_cases` (150 cases on the default rig, 147 on the earlier one)."""
    grid = rig.default_grid(load_rig_assumptions(), load_tank_test())
    return grid.cases() + rig.trim_cases(grid)


def _case_of(row) -> rig.MapCase:
    start = row["start_data"] if isinstance(row["start_data"], str) and row["start_data"] else rig.GRID_START
    return rig.MapCase(float(row["start_pitch_deg"]), float(row["towing_speed_m_s"]), float(row["cone_angle_deg"]),
                       float(row["rotary_angle_deg"]), start, float(row["trim_pitch_deg"]))


def study_cases(table: pd.DataFrame, lower_trim_adapters_deg: Iterable[float] = LOWER_TRIM_ADAPTERS_DEG
                ) -> list[rig.MapCase]:
    """The cases of a map table (columns :data:`validation.rig.RIG_MAP_COLUMNS`) the study reruns.

    Every row classified one of :data:`validation.regimes.RECORDED_REGIMES`, and every start derived
    from a lower-wall trim (the trim and its neighbours) at ``lower_trim_adapters_deg``, in table order.
    """
    start = table["start_data"].fillna("").astype(str)
    classified = table["regime"].isin(rg.RECORDED_REGIMES)
    lower_trim = start.str.startswith("lower-wall trim") & table["rotary_angle_deg"].isin(
        [float(r) for r in lower_trim_adapters_deg])
    return [_case_of(row) for _, row in table[classified | lower_trim].iterrows()]


def _rows(case: rig.MapCase, steps: Sequence[float], duration: float, communication_step: float,
          ringing_window_start: float, thresholds: rg.ClassificationThresholds | None = None) -> list[dict]:
    """The rows of one case at every step (a worker of :func:`convergence_table`)."""
    assumptions, tank = load_rig_assumptions(), load_tank_test()
    rows = []
    for step in steps:
        frames: dict = {}
        run_case = rig.case_runner(rig.run_in_process, assumptions, tank, duration=duration,
                                   communication_step=communication_step, keep=frames, internal_step=step)
        started = _time.perf_counter()
        mapped = rig.regime_table(run_case, [case], thresholds=thresholds).iloc[0]
        elapsed = _time.perf_counter() - started
        row = {column: mapped[column] for column in COLUMNS if column in mapped.index}
        row.update(start_data=case.start_data, trim_pitch_deg=case.trim_pitch_deg, internal_step_s=float(step),
                   frequency_cycles=0, amplification=math.nan, sigma_std=math.nan, run_time_s=elapsed)
        frame = frames.get(case.key)
        if frame is not None and len(frame):
            ringing = frame.loc[frame["time_s"] >= ringing_window_start, "cavitation_number"].to_numpy()
            row["sigma_std"] = float(np.std(ringing)) if ringing.size else math.nan
            if case.start_data.startswith(("lower-wall trim ", "upper-wall trim ")):
                row["amplification"] = rig.disturbance_amplification(frame, case.trim_pitch_deg,
                                                                     rig.TRIM_START_OFFSET_DEG)
            if row["regime"] == rg.RICOCHET:  # the report's estimator (rig.ricochet_frequency_checks)
                estimate = rg.oscillation_frequency(frame["time_s"], np.radians(frame["pitch_deg"]),
                                                    settle_time=rig.SETTLE_TIME)
                row.update(frequency_Hz=estimate.spectral, frequency_crossings_Hz=estimate.crossings,
                           frequency_cycles=estimate.n_cycles)
        rows.append(row)
    return rows


def convergence_table(cases: Sequence[rig.MapCase], steps: Sequence[float] = STEPS, *,
                      duration: float = rig.RUN_DURATION, communication_step: float = rig.COMMUNICATION_STEP,
                      ringing_window_start: float = RINGING_WINDOW_START, jobs: int = 1,
                      progress=None, thresholds: rg.ClassificationThresholds | None = None) -> pd.DataFrame:
    """Run every case at every internal step and classify it as the report does.

    Parameters
    ----------
    cases : sequence of validation.rig.MapCase
        E.g. :func:`study_cases` of the map.
    steps : sequence of float
        Internal steps h of the model [s] (``rig_parameters(internal_step=...)``).
    duration, communication_step : float
        Run length and communication step [s] (the report's by default).
    ringing_window_start : float
        ``sigma_std`` is the standard deviation of the cavitation number over ``t >= ringing_window_start`` [s].
    jobs : int
        Worker processes (1: in this process).
    progress : callable, optional
        ``progress(done, total, rows)`` after each case.
    thresholds : validation.regimes.ClassificationThresholds, optional
        The classifier's thresholds (default: the report's, the defaults).

    Returns
    -------
    pandas.DataFrame
        Columns :data:`COLUMNS`, one row per case and step (cases in order, steps in order). ``regime`` ...
        ``mean_pitch_deg`` and ``error`` as in :func:`validation.rig.regime_table`; ``frequency_*`` the
        report's estimate (spectral, crossings, whole cycles) over the settled window for ricochets only;
        ``amplification`` :func:`validation.rig.disturbance_amplification` for starts beside a trim
        (NaN otherwise); ``run_time_s`` the wall time of the run [s].
    """
    work = partial(_rows, steps=tuple(steps), duration=duration, communication_step=communication_step,
                   ringing_window_start=ringing_window_start, thresholds=thresholds)
    results = []
    if jobs > 1:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            for done, rows in enumerate(pool.map(work, cases), start=1):
                results.extend(rows)
                if progress is not None:
                    progress(done, len(cases), rows)
    else:
        for done, case in enumerate(cases, start=1):
            rows = work(case)
            results.extend(rows)
            if progress is not None:
                progress(done, len(cases), rows)
    return pd.DataFrame(results, columns=COLUMNS)


def _by_case(table: pd.DataFrame):
    return table.groupby(_CASE_COLUMNS[:5], sort=False, dropna=False)


def verdict_changes(table: pd.DataFrame) -> pd.DataFrame:
    """The rows of the cases whose verdict is not the same at every step of ``table``."""
    changed = _by_case(table)["regime"].transform("nunique") > 1
    return table[changed]


def _cell(row) -> str:
    if row["error"]:
        return f"stopped ({row['error'].split(': ', 2)[-1][:30]})"
    text = (f"{_SHORT.get(row['regime'], row['regime'])} L{row['lower_fraction']:.0%}/U{row['upper_fraction']:.0%} "
            f"{row['pitch_range_deg']:.2f}°").replace("%", "")
    if row["regime"] == rg.RICOCHET:
        crossings = "-" if math.isnan(row["frequency_crossings_Hz"]) else f"{row['frequency_crossings_Hz']:.2f}"
        text += f" {row['wall_alternations']:.0f} alt. {row['frequency_Hz']:.2f}/{crossings} Hz"
    if not math.isnan(row["amplification"]):
        text += f" A {row['amplification']:.1f}"
    return text


def _case_text(row) -> str:
    start = "" if row["start_data"] == rig.GRID_START else f" ({row['start_data']})"
    return (f"{row['rotary_angle_deg']:+g} | {row['towing_speed_m_s']:g} | {row['cone_angle_deg']:g} | "
            f"{row['start_pitch_deg']:.3f}{start}")


def format_table(table: pd.DataFrame) -> str:
    """A Markdown table of :func:`convergence_table`: one line per case, a cell per step.

    Cell: verdict (UPPER / LOWER / RICO / none / undet.), lower / upper wall share of the settled window
    [%], pitch range [deg]; for a ricochet the alternations and the spectral / crossings frequency [Hz];
    beside a trim the amplification A; a changed verdict is marked "*" on the line.
    """
    steps = list(dict.fromkeys(table["internal_step_s"]))
    header = ("| delta_z [deg] | V [m/s] | cone [deg] | psi0 [deg] | "
              + " | ".join(f"h = {s * 1e3:g} ms" for s in steps) + " | changed |")
    lines = [header, "|" + "---|" * (5 + len(steps))]
    for _, group in _by_case(table):
        cells = {row["internal_step_s"]: _cell(row) for _, row in group.iterrows()}
        changed = "*" if group["regime"].nunique() > 1 else ""
        lines.append(f"| {_case_text(group.iloc[0])} | " + " | ".join(cells.get(s, "") for s in steps)
                     + f" | {changed} |")
    return "\n".join(lines)


def summary(table: pd.DataFrame) -> str:
    """Counts per step: verdicts, sigma std of the ringing reference case, run times."""
    lines = []
    for step, group in table.groupby("internal_step_s", sort=False):
        counts = group["regime"].value_counts()
        ringing = group[group["start_data"] == RINGING_CASE.start_data]["sigma_std"]
        ringing_text = f"{ringing.iloc[0]:.5f}" if len(ringing) else "-"
        lines.append(f"h = {step * 1e3:g} ms: " + ", ".join(f"{_SHORT.get(k, k)} {v}" for k, v in counts.items())
                     + f"; ringing sigma std (t >= {RINGING_WINDOW_START:g} s) {ringing_text}; "
                     f"run time {group['run_time_s'].sum():.0f} s (sum over runs)")
    changes = verdict_changes(table)
    lines.append(f"cases whose verdict changes with h: {len(_by_case(changes)) if len(changes) else 0} "
                 f"of {len(_by_case(table))}")
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> pd.DataFrame:
    """Run the study and print the table (Markdown), the summary and the changed cases.

    Parameters
    ----------
    argv : sequence of str, optional
        ``--map CSV`` (a report's ``rig_regime_map.csv``; default: run the map in process at the report's
        step), ``--whole-map`` (rerun every map case instead of :func:`study_cases`), ``--steps`` [s],
        ``--jobs``, ``--out CSV`` (the long table), ``--min-contact-dwell`` [s] (the classifier's
        :attr:`~validation.regimes.ClassificationThresholds.min_contact_dwell`; 0: the earlier count).

    Returns
    -------
    pandas.DataFrame
        :func:`convergence_table` of the study cases and the ringing reference case.
    """
    parser = argparse.ArgumentParser(prog="python -m validation.rig_convergence", description=__doc__.splitlines()[0])
    parser.add_argument("--map", help="a report's rig_regime_map.csv (default: run the map in process)")
    parser.add_argument("--steps", type=float, nargs="+", default=list(STEPS), help="internal steps [s]")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes")
    parser.add_argument("--whole-map", action="store_true", help="rerun all 147 map cases, not the selection")
    parser.add_argument("--out", help="write the long table to this CSV")
    parser.add_argument("--min-contact-dwell", type=float, default=rg.ClassificationThresholds.min_contact_dwell,
                        help="shortest wall-contact episode counted in the alternations [s] (0: every contact)")
    args = parser.parse_args(argv)
    thresholds = rg.ClassificationThresholds(min_contact_dwell=args.min_contact_dwell)
    started = _time.perf_counter()

    def progress(done, total, rows):
        print(f"[convergence] {done}/{total} {_case_text(rows[0])}: "
              + ", ".join(_SHORT.get(r["regime"], r["regime"]) for r in rows)
              + f" ({_time.perf_counter() - started:.0f} s)", flush=True)

    if args.whole_map:
        table = None
    elif args.map:
        table = pd.read_csv(args.map, keep_default_na=False, na_values=[""])
    else:
        print(f"[convergence] the map in process at h = {rig.INTERNAL_STEP * 1e3:g} ms", flush=True)
        found = convergence_table(map_cases(), (rig.INTERNAL_STEP,), jobs=args.jobs, thresholds=thresholds)
        table = found.rename(columns={"internal_step_s": "_step"})
    cases = (map_cases() if table is None else study_cases(table)) + [RINGING_CASE]
    print(f"[convergence] classifier: min_contact_dwell = {thresholds.min_contact_dwell:g} s", flush=True)
    result = convergence_table(cases, args.steps, jobs=args.jobs, progress=progress, thresholds=thresholds)
    if args.out:
        result.to_csv(args.out, index=False)
    print(format_table(result))
    print(summary(result))
    changes = verdict_changes(result)
    if len(changes):
        print(changes[["start_pitch_deg", "towing_speed_m_s", "rotary_angle_deg", "start_data", "internal_step_s",
                       "regime", "lower_fraction", "upper_fraction", "pitch_range_deg"]].to_string(index=False))
    print(f"[convergence] {len(cases)} cases x {len(args.steps)} steps in {_time.perf_counter() - started:.0f} s")
    return result


if __name__ == "__main__":
    main()
