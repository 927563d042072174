"""Command line of the validation suite: ``python -m validation [--out DIR] {tables,vehicle,rig,linear}``.

``--rig-assumptions FILE`` and ``--tank-test FILE`` run the parts on other files than ``tank_data/``'s (a
user's rig file, say): the options set ``SUPERCAV_RIG_ASSUMPTIONS`` / ``SUPERCAV_TANK_TEST`` for the run
(:func:`validation.tank_data.selected_files`; every loader called without a path, and every child process,
then reads them) and restore them when :func:`main` returns. A given file is loaded first: one that does not
load stops the run with the loader's message (file, line, field) and exit status
:data:`INPUT_FILE_EXIT`. The files used (path, sha256) are printed, written to ``DIR/results.json``
(``"inputs"``) and ``DIR/parts.json`` (per part), and named at the top of the page.

Each part is a callable ``part(out_dir) -> list[Check]`` registered in :data:`PART_TARGETS` (name ->
the callable itself or a lazy ``"module:function"`` string); its checks are merged into
``DIR/results.json`` (:func:`validation.results.merge_results`). With no subcommand every registered
part whose module exists runs. Failed checks are reported, not raised: the exit code is 0 unless a
part raises an error (then the other parts still run, and the exit code is 1), or, with ``--strict``, a check
of the run failed (exit 3; a documented "not reproduced" does not count), for a CI job that gates on it. A colleague adds a
part with one line in :data:`PART_TARGETS`.

The run without a subcommand first builds ``DIR/SupercavVehicle.fmu`` from this clone
(:mod:`validation.fmu_step`; ``--skip-fmu`` leaves it out) after clearing the previous run's results,
part log, page and registered figures (:func:`report.clear_previous_run`; the results are kept as
``DIR/previous_results.json``), then runs every part, timing each and showing progress, and finally writes
``DIR/index.html`` (:mod:`validation.report`) with the checks that changed since that previous run, which the
console lists too. A run of one part
(``tables --out DIR``) merges its checks into ``DIR/results.json`` as before and rewrites the page
from everything the folder holds. Parts whose own module draws no figures yet get them from
:data:`FIGURE_TARGETS` (plotting only, after the part). Each part's outcome (checks, time, error) is
kept in ``DIR/parts.json``, so the page shows a part that raised with its traceback.

``rig --recorded-only --out DIR`` runs only the rig part's comparison of the recorded series ``tank_data`` lists
(:func:`validation.recorded_runs.run_listed`: seconds, not the part's minutes) and prints every ``tank/series/...``
check with its note; it writes ``DIR/recorded_series.csv`` and the series' figures but leaves ``results.json`` and
the page alone (the report's series checks come from the rig part).
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import time
import traceback
from dataclasses import asdict
from pathlib import Path
from typing import Callable

from . import report
from .results import Check, merge_results, read_results, summary

DEFAULT_OUT = "report"

#: Time the whole run should stay under on the development machine (issue 5) [s].
TIME_BUDGET_SECONDS = 300.0

#: Part name -> "module:function" (imported lazily, so that a part still being written cannot
#: break the others). Order = order of the run.
PART_TARGETS: dict[str, str | Callable[[Path], list[Check]]] = {
    "tables": "validation.tables:run",
    "vehicle": "validation.vehicle:run",
    "rig": "validation.rig:run",
    "linear": "validation.linear:run",
}

#: Part name -> "module:function" ``figures(out_dir) -> list[report.FigureRecord]`` run after the
#: part (only if the part did not raise): figures drawn for a part by :mod:`validation.report`'s
#: owner while the part provides none itself.
FIGURE_TARGETS: dict[str, str | Callable[[Path], list]] = {
    "tables": "validation.figures_tables:write_figures",
}


def load_part(name: str) -> Callable[[Path], list[Check]] | None:
    """The callable of part ``name``, or None when its module does not exist (yet)."""
    return _load_target(PART_TARGETS[name])


def _load_target(target):
    if callable(target):
        return target
    module_name, function_name = target.split(":")
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as error:
        if error.name == module_name:
            return None
        raise
    return getattr(module, function_name)


def _run_figures(name: str, out_dir: Path) -> str:
    """Draw the figures of :data:`FIGURE_TARGETS` for part ``name``; return an error text or ""."""
    target = FIGURE_TARGETS.get(name)
    if target is None:
        return ""
    try:
        draw = _load_target(target)
        if draw is None:
            return ""
        figures = list(draw(out_dir))
    except Exception:  # noqa: BLE001 - the checks stand; the page shows the error
        traceback.print_exc()
        print(f"[{name}] ERROR while drawing its figures", flush=True)
        return "figures: " + traceback.format_exc()
    print(f"[{name}] {len(figures)} figure(s) -> {out_dir / report.FIGURES_DIR}", flush=True)
    return ""


def run_parts(names: list[str], out_dir: Path, require: bool, run_started: str = "") -> tuple[list[Check], list[str]]:
    """Run the parts ``names``, merge their checks into ``out_dir/results.json`` (with the input files in use,
    :func:`validation.tank_data.input_files`, as its ``"inputs"``).

    Each part's outcome is recorded in ``out_dir/parts.json`` (:func:`report.record_part_outcome`), with
    ``run_started`` (:func:`report.run_stamp` of this run; default now) and the input files. Returns the checks
    and the names of the parts that raised an error."""
    from .tank_data import input_files

    run_started = run_started or report.run_stamp()
    inputs = input_files()
    collected: list[Check] = []
    errors: list[str] = []
    for position, name in enumerate(names, start=1):
        progress = f"[{position}/{len(names)} {name}]"
        part = load_part(name)
        if part is None:
            if require:
                raise SystemExit(f"validation: part {name!r} is not implemented yet")
            print(f"{progress} not implemented yet: skipped", flush=True)
            report.record_part_outcome(out_dir, report.PartOutcome(name, report.PART_MISSING,
                                                                   run_started=run_started, inputs=inputs))
            continue
        print(f"{progress} running ...", flush=True)
        start = time.perf_counter()
        try:
            checks = list(part(out_dir))
        except Exception:  # noqa: BLE001 - report the error, run the other parts
            traceback.print_exc()
            print(f"[{name}] ERROR: the part raised; its checks are missing", flush=True)
            errors.append(name)
            report.record_part_outcome(out_dir, report.PartOutcome(
                name, report.PART_ERROR, time.perf_counter() - start, (), traceback.format_exc(),
                run_started=run_started, inputs=inputs))
            continue
        path = merge_results(out_dir, checks, inputs)
        figure_error = _run_figures(name, out_dir)
        seconds = time.perf_counter() - start
        if figure_error:
            errors.append(name)
        report.record_part_outcome(out_dir, report.PartOutcome(
            name, report.PART_ERROR if figure_error else report.PART_RAN, seconds,
            tuple(check.id for check in checks), figure_error, run_started=run_started, inputs=inputs))
        print(f"[{name}] {summary(checks)} ({seconds:.1f} s) -> {path}", flush=True)
        for check in checks:
            if not check.passed:
                print(problem_line(name, check), flush=True)
        collected.extend(checks)
    return collected, errors


def check_line(name: str, check: Check) -> str:
    """The console line of one check of part ``name``: outcome, id, value against reference, tolerance, source
    (``rig --recorded-only``'s lines, every check)."""
    label = report.check_outcome({"id": check.id, "status": check.status, "note": check.note}).upper()
    return (f"[{name}]   {label} {check.id}: {check.value:.6g} vs {check.reference:.6g} {check.unit} "
            f"(tol {check.tolerance:g} {check.tolerance_kind}; {check.source})")


def problem_line(name: str, check: Check) -> str:
    """The console line of a check of part ``name`` that did not pass: outcome, id, the words of the page's list
    of checks that did not pass (:func:`report.problem_summary`: the numbers, a threshold's criterion, or the
    start of the note of a yes/no check), source."""
    record = asdict(check)
    return (f"[{name}]   {report.check_outcome(record).upper()} {check.id}: {report.problem_summary(record)} "
            f"({check.source})")


#: Exit status of ``--strict`` when a check of the run failed (an error of a part, 1, wins).
STRICT_FAILURE_EXIT = 3


def strict_status(checks, strict: bool) -> int:
    """:data:`STRICT_FAILURE_EXIT` when ``strict`` and a check of ``checks`` failed (outcome "fail": a
    documented "not reproduced" does not count), else 0."""
    if strict and any(report.check_outcome(asdict(check)) == report.OUTCOME_FAIL for check in checks):
        return STRICT_FAILURE_EXIT
    return 0


def recorded_only(out_dir: Path, strict: bool = False) -> int:
    """``rig --recorded-only``: the recorded series' checks printed with their notes; 1 if the tank data raise,
    :data:`STRICT_FAILURE_EXIT` with ``strict`` when a series check failed."""
    from . import recorded_runs

    start = time.perf_counter()
    try:
        checks = recorded_runs.run_listed(out_dir)
    except Exception:  # noqa: BLE001 - e.g. malformed core tank data: the traceback names the file
        traceback.print_exc()
        print("[rig] ERROR: the recorded-series comparison raised", flush=True)
        return 1
    for check in checks:
        print(check_line("rig", check) + f"\n[rig]     {check.note}", flush=True)
    print(f"validation: recorded series only: {summary(checks)} ({time.perf_counter() - start:.1f} s); not merged "
          f"into {out_dir / 'results.json'} (the report's series checks come from the rig part)", flush=True)
    return strict_status(checks, strict)


def build_fmu_step(out_dir: Path, run_started: str = "") -> bool:
    """Build ``out_dir/SupercavVehicle.fmu`` (:mod:`validation.fmu_step`), log it as the pseudo-part
    ``fmu`` (with ``run_started``, default now); True on success."""
    run_started = run_started or report.run_stamp()
    from . import fmu_step

    print("[fmu] building SupercavVehicle.fmu from this clone ...", flush=True)
    start = time.perf_counter()
    try:
        path = fmu_step.build_fmu(out_dir)
    except Exception:  # noqa: BLE001 - the parts still run; the page shows the error
        traceback.print_exc()
        print("[fmu] ERROR: the FMU could not be built", flush=True)
        report.record_part_outcome(out_dir, report.PartOutcome(
            "fmu", report.PART_ERROR, time.perf_counter() - start, (), traceback.format_exc(),
            run_started=run_started))
        return False
    seconds = time.perf_counter() - start
    report.record_part_outcome(out_dir, report.PartOutcome(
        "fmu", report.PART_RAN, seconds, (), "", f"FMU built and validated (fmpy): {path.name}",
        run_started=run_started))
    print(f"[fmu] {path} ({seconds:.1f} s)", flush=True)
    return True


def write_page(out_dir: Path) -> Path | None:
    """Write ``out_dir/index.html``; None (and the error printed) if that fails."""
    try:
        path = report.write_report(out_dir)
    except Exception:  # noqa: BLE001
        traceback.print_exc()
        print("validation: ERROR: the HTML report could not be written", flush=True)
        return None
    print(f"validation: report -> {path}", flush=True)
    return path


#: Most differing checks listed on the console (the page lists them all).
CONSOLE_CHANGES = 20


def print_changes(out_dir: Path) -> None:
    """The console's account of what changed since the previous full run in ``out_dir`` (the page's
    "Changes" section, :func:`report.read_previous_results`); nothing when there was none."""
    from . import compare

    previous = report.read_previous_results(out_dir)
    if previous is None:
        return
    records = read_results(out_dir)
    differences = compare.compare_records(previous, records)
    for difference in differences[:CONSOLE_CHANGES]:
        print(f"validation: since the previous run: {compare.difference_line(difference)}", flush=True)
    more = f" (the first {CONSOLE_CHANGES} above, all on the page)" if len(differences) > CONSOLE_CHANGES else ""
    print(compare.summary_line(differences, len(records), prefix="validation: against the previous full run")
          + more, flush=True)


def final_line(out_dir: Path, checks: list[Check], names: list[str]) -> str:
    """The counts of the last console line: this run's checks and, when the page holds others too (a run of
    one part merged into a folder with earlier results), the page's, with where each part comes from, in the
    words of the page (:func:`report.counts_text`, :func:`report.provenance_text`)."""
    this_run = report.counts_text(report.count_outcomes(asdict(check) for check in checks))
    records = read_results(out_dir)
    outcomes = report.read_part_outcomes(out_dir)
    if {record["id"] for record in records} == {check.id for check in checks} \
            and len(report.run_provenance(outcomes)) <= 1:
        return f"{this_run} (the page shows the same)"
    return (f"this run ({', '.join(names)}): {this_run}; the page: "
            f"{report.counts_text(report.count_outcomes(records))} ({report.provenance_text(outcomes)})")


#: Exit status when a file given with ``--rig-assumptions`` / ``--tank-test`` does not load.
INPUT_FILE_EXIT = 2


def main(argv: list[str] | None = None) -> int:
    """``python -m validation [options] [part]`` (the module docstring); returns the exit status."""
    from . import tank_data

    parser = argparse.ArgumentParser(prog="python -m validation", description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=DEFAULT_OUT, help=f"output directory (default {DEFAULT_OUT}/)")
    parser.add_argument("--skip-fmu", action="store_true",
                        help="do not build the FMU first (the run without a subcommand builds it)")
    parser.add_argument("--recorded-only", action="store_true",
                        help="with the part rig: only compare the recorded series tank_data lists (printed; "
                             "results.json and the page unchanged)")
    parser.add_argument("--strict", action="store_true",
                        help=f"exit {STRICT_FAILURE_EXIT} when a check of this run failed (documented 'not "
                             "reproduced' checks do not count; a part's error still exits 1)")
    tank_data.add_input_file_arguments(parser)
    parser.add_argument("part", nargs="?", choices=list(PART_TARGETS), help="run one part only")
    args = parser.parse_args(argv)
    if args.recorded_only and args.part != "rig":
        parser.error("--recorded-only goes with the part rig: python -m validation rig --recorded-only --out DIR")
    return report.run_on_input_files("validation", args.rig_assumptions, args.tank_test, lambda: _run(args, parser),
                                     error_exit=INPUT_FILE_EXIT, error_file=sys.stderr)


def _run(args, parser) -> int:
    """The run :func:`main` parsed, with the input files selected."""
    out_dir = Path(args.out)
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as error:  # e.g. --out names a file
        parser.error(f"--out {args.out}: cannot make the output directory ({error})")
    if args.recorded_only:
        return recorded_only(out_dir, args.strict)
    start = time.perf_counter()
    run_started = report.run_stamp()
    fmu_ok = True
    if not args.part:  # a full run shows only its own results
        report.clear_previous_run(out_dir, PART_TARGETS)
    if not args.part and not args.skip_fmu:
        fmu_ok = build_fmu_step(out_dir, run_started)
    names = [args.part] if args.part else list(PART_TARGETS)
    checks, errors = run_parts(names, out_dir, require=bool(args.part), run_started=run_started)
    page = write_page(out_dir)
    print_changes(out_dir)
    elapsed = time.perf_counter() - start
    print(f"validation: {final_line(out_dir, checks, names)}; results in {out_dir / 'results.json'} "
          f"({elapsed:.1f} s)", flush=True)
    if elapsed > TIME_BUDGET_SECONDS:
        print(f"validation: WARNING: the run took {elapsed:.0f} s, over the {TIME_BUDGET_SECONDS:.0f} s budget",
              flush=True)
    if not fmu_ok:
        errors.insert(0, "fmu")
    if errors:
        print(f"validation: parts with errors: {', '.join(errors)}", flush=True)
    if errors or page is None:
        return 1
    return strict_status(checks, args.strict)


if __name__ == "__main__":
    # pythonfmu 0.7.0 can abort at interpreter exit in a process that instantiated one of its FMUs
    # (docs/fmi.md; tests/conftest.py does the same): leave with the real exit code instead.
    exit_code = main()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(exit_code)
