"""``supercav rig``: one run of the pitch-free tank rig ([P] section 10) through the FMU, classified.

The rig of the report (``tank_data/rig_assumptions.toml``, ALL ASSUMED; tank conditions of
``tank_data/tank_test.toml``, [P] section 2) with the starting data on the command line: start pitch,
towing speed, cone angle, rotary-angle adapter, the cavity gas treatment (``cavity_pressure_mode``), the
mass centre's offset aft of the pivot (:mod:`validation.rig_mass_balance`, a sensitivity) and the run's
length. Writes ``OUT/rig_run.csv`` (the run frame, units in the column names), ``OUT/rig_run.json`` (how the run
was made: options, input files with their sha256, FMU parameters and inputs, the end, the summary) and ``OUT/rig_run.png``
(pitch, wall contact, cavitation number, planing force), and prints the classifier's verdict
(:func:`validation.regimes.classify_run` over ``SETTLE_TIME .. duration``) with its numbers and the pitch
frequency of the settled window (:func:`validation.regimes.oscillation_frequency`).

Examples::

    supercav rig --start-pitch 0 --speed 10                                     # lower-wall planing
    supercav rig --start-pitch -6 --speed 8.5 --rotary-angle -14                # upper-wall planing, frustum wetted
    supercav rig --start-pitch -4 --speed 8.5 --cone-angle 120 --pressure-mode 1 --duration 4  # ricochet, 1.75 Hz, p_c held
    supercav rig --recorded tank_data/series/run12.csv                          # a recorded run's start, compared

With ``--recorded CSV`` (a series in the schema of ``tank_data/README.md``) the starting data come from the
series (:func:`validation.recorded_runs.run_start`: its header lines ``# start_pitch_deg:``,
``# towing_speed_m_s:``, ``# rotary_angle_deg:``, ``# cone_angle_deg:``), the run lasts its span (at most 5 s)
unless ``--duration`` is given, and the run is compared with it (``compare_series``; printed and written to
``OUT/rig_compare.csv``; the recorded columns drawn in black on the plot); recorded columns the run does not
compute are named, with the reason ("not compared: ..."). The report makes the same comparison
for every series ``tank_data/tank_test.toml`` lists (:mod:`validation.recorded_runs`).

``--rig-assumptions FILE`` / ``--tank-test FILE`` run the rig of other files than ``tank_data/``'s (a user's
rig file with the real model's dimensions, say; schema of ``tank_data/README.md``): they are selected for the
run as ``python -m validation`` selects them (:func:`validation.tank_data.selected_files`) before the parser
is built, so that the defaults of ``--speed``, ``--cone-angle`` and ``--rotary-angle`` (and ``--help``) are the
selected rig's. The files used are printed with their sha256.

Exit status 0 when the run was made (whatever its regime, also when the model stopped it: the frame holds
the rows up to the stop and the reason is printed), 2 for an invalid argument or an input file that does not
load (the loader's message: file, line, field).

References
----------
[P] Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone cavitators"
    (``shared/seed``), sections 2 and 10.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

from supercav_fmu import simulation as _simulation
from supercav_fmu.checks import ParameterError, output_folder_problem

from . import regimes as rg
from . import rig
from .tank_data import load_rig_assumptions, load_tank_test

#: The choices of ``--pressure-mode`` (interface parameter ``cavity_pressure_mode``).
PRESSURE_MODES = {_simulation.GAS_BALANCE: "gas balance (the model)",
                  _simulation.PRESSURE_HELD: "p_c held at the start's value (diagnostic)",
                  _simulation.SIGMA_HELD: "sigma held at the cavitator's depth (diagnostic)",
                  _simulation.VENTED: "vented, p_c = p_atm (the cavity open to the atmosphere; rig-runs.md s. 28)"}


def add_case_arguments(parser: argparse.ArgumentParser, start_pitch_deg: float = 0.0,
                       duration_help: str = "simulated time [s]", duration_default=rig.RUN_DURATION) -> None:
    """The starting data of one rig run as options of ``parser`` (also ``python -m validation.rig_energy``'s):
    start pitch, speed, cone, adapter, gas treatment, mass-centre offset, duration; defaults the report's
    assumed rig (``start_pitch_deg`` the default start pitch [deg]; ``duration_help`` and ``duration_default``
    the duration's help and default, ``argparse.SUPPRESS`` to leave it unset when not given)."""
    assumptions = load_rig_assumptions()
    speeds = load_tank_test().conditions.towing_speed
    parser.add_argument("--start-pitch", type=float, default=start_pitch_deg, help="starting pitch psi(0) [deg], + nose up")
    parser.add_argument("--speed", type=float, default=assumptions.towing_speed,
                        help=f"towing speed [m/s] (the tank's: {speeds.low:g}-{speeds.high:g}; outside them the run is "
                             f"made with a warning)")
    parser.add_argument("--cone-angle", type=float, default=round(math.degrees(assumptions.cavitator_cone_angle), 9),
                        help="cone angle beta_n [deg], 30-180")
    parser.add_argument("--rotary-angle", type=float, default=rig.assumed_rotary_angle_deg(assumptions),
                        help="rotary angle delta_z of the cavitator's adapter [deg] (the tank's: 0, +/-7.5, +/-14)")
    parser.add_argument("--pressure-mode", type=int, choices=sorted(PRESSURE_MODES), default=0,
                        help="cavity gas treatment: " + "; ".join(f"{k} {v}" for k, v in PRESSURE_MODES.items()))
    parser.add_argument("--mass-centre-offset", type=float, default=None,
                        help="mass centre aft of the pivot [m] (default: the rig file's own, 0.05 m for the report's "
                             "rig; 0: balanced on the pivot; a sensitivity, validation.rig_mass_balance)")
    parser.add_argument("--duration", type=float, default=duration_default, help=duration_help)


def mass_centre_offset(args) -> float:
    """The run's mass-centre offset aft of the pivot [m]: ``--mass-centre-offset`` or the rig file's own."""
    from . import rig_mass_balance

    if args.mass_centre_offset is not None:
        return float(args.mass_centre_offset)
    return rig_mass_balance.own_offset(load_rig_assumptions())


def case_parameters(args, warn: bool = True) -> tuple[dict, dict]:
    """``(parameters, inputs)`` of the run the options of :func:`add_case_arguments` ask for; with ``warn`` a
    ``--speed`` outside the tank's towing speeds is printed as a warning (the run is still made).

    Raises
    ------
    ParameterError
        An argument out of its range (the message names it, its valid range and the function).
    """
    from . import rig_mass_balance

    tank = load_tank_test()
    assumptions = load_rig_assumptions()
    speeds = tank.conditions.towing_speed
    if warn and not speeds.contains(args.speed):
        print(f"supercav rig: warning: --speed {args.speed:g} m/s is outside the tank's towing speeds "
              f"{speeds.low:g}-{speeds.high:g} m/s ({speeds.source}); the assumed rig and the leakage constant were "
              f"set for them", file=sys.stderr, flush=True)
    if args.mass_centre_offset is not None:
        assumptions = rig_mass_balance.offset_rig(assumptions, args.mass_centre_offset)
    parameters = rig.rig_parameters(assumptions, tank, start_pitch_deg=args.start_pitch, towing_speed=args.speed,
                                    cavity_pressure_mode=args.pressure_mode)
    inputs = rig.rig_inputs(assumptions, tank, cone_angle_deg=args.cone_angle, rotary_angle_deg=args.rotary_angle)
    return parameters, inputs


def build_parser() -> argparse.ArgumentParser:
    """The parser of ``supercav rig`` (defaults: the report's assumed rig and a single run's speed)."""
    parser = argparse.ArgumentParser(prog="supercav rig", description=__doc__.splitlines()[0],
                                     formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    add_case_arguments(parser, duration_help=f"simulated time [s] (default {rig.RUN_DURATION:g}; with --recorded "
                                             f"the record's span, at most 5 s)",
                       duration_default=argparse.SUPPRESS)   # resolved in main: an explicit one survives --recorded
    parser.add_argument("--fmu", type=Path, default=None,
                        help="SupercavVehicle.fmu to run (default: build or reuse OUT/SupercavVehicle.fmu)")
    parser.add_argument("--in-process", action="store_true",
                        help="run the model in this process (supercav_fmu.simulation) instead of the FMU")
    parser.add_argument("--out", type=Path, default=Path("supercav_rig"), help="folder for rig_run.csv / .json / .png")
    parser.add_argument("--no-plot", action="store_true", help="do not write the PNG plot")
    from .tank_data import add_input_file_arguments

    add_input_file_arguments(parser)
    parser.add_argument("--recorded", type=Path, default=None, metavar="CSV",
                        help="a recorded series (schema of tank_data/README.md): the run starts from its header's "
                             "starting data (or its first pitch and its speed column) and lasts its span (at most "
                             "5 s) unless --duration is given; the run is compared with it (OUT/rig_compare.csv)")
    return parser


#: The options the starting data of a ``--recorded`` series replace (argparse destinations).
RECORDED_START_OPTIONS = ("start_pitch", "speed", "rotary_angle", "cone_angle")


def recorded_case(args, parser):
    """For ``--recorded``: the series from its first sample over the run's window, with ``args``' starting data
    (and, when not given, the duration) set from it. Errors: ParameterError (a start option given too, no
    starting data) or TankDataError (a malformed series), with the file named. A start option given with its
    default value cannot be told from one left out; it is replaced by the series' value."""
    from . import recorded_runs
    from .tank_data import load_time_series

    given = [name for name in RECORDED_START_OPTIONS if getattr(args, name) != parser.get_default(name)]
    if given:
        raise ParameterError(f"--recorded {args.recorded}: the starting data come from the series; "
                             f"do not give {', '.join('--' + n.replace('_', '-') for n in given)} too")
    series = load_time_series(args.recorded)
    start, reason = recorded_runs.run_start(series, load_rig_assumptions())
    if start is None:
        raise ParameterError(f"--recorded {args.recorded}: {reason}")
    args.start_pitch, args.speed = start["start_pitch_deg"], start["towing_speed"]
    args.rotary_angle, args.cone_angle = start["rotary_angle_deg"], start["cone_angle_deg"]
    recorded = recorded_runs.from_first_sample(series)
    if args.duration is None:
        args.duration = recorded_runs.run_duration(recorded)
    return recorded[recorded["time_s"] <= args.duration + 1e-9]   # the window the run covers


def comparison_lines(recorded, frame) -> tuple[list[str], "rig.pd.DataFrame"]:
    """The comparison of a ``--recorded`` series with the run: printed lines and the compare_series table (None
    when they have no common column or time)."""
    from .tank_data import compare_series

    from .recorded_runs import classify_recorded, not_compared

    regime, reason = classify_recorded(recorded)
    verdict = (f"  the recorded series itself is classified {regime} by the same classifier" if regime else
               f"  the recorded series is not classified ({reason})")
    skipped = [f"  {not_compared(recorded, frame)}"] if not_compared(recorded, frame) else []
    try:
        errors = compare_series(recorded, frame)
    except ValueError as error:   # no common column, or the run stopped before the first recorded time
        return [f"not compared with the recorded series: {error}", *skipped, verdict], None
    lines = [f"compared with the recorded series over {errors['n_points'].max()} recorded samples "
             f"(simulated - recorded):"]
    lines += ["  " + line for line in errors.to_string(index=False, float_format=lambda x: f"{x:.4g}").splitlines()]
    return lines + skipped + [verdict], errors


def run_case(args) -> "rig.pd.DataFrame":
    """The run the arguments ask for (a frame of :data:`validation.rig.FRAME_COLUMNS`).

    Raises
    ------
    ParameterError
        An argument out of its range (the message names it, its valid range and the function).
    """
    parameters, inputs = case_parameters(args)
    if args.in_process:
        return rig.run_in_process(parameters, inputs, args.duration)
    from .fmu_step import ensure_fmu

    fmu_path = args.fmu if args.fmu is not None else ensure_fmu(args.out)
    with rig.FmuRig(fmu_path) as fmu_rig:
        return fmu_rig.run(parameters, inputs, args.duration)


def summary(frame, duration: float) -> list[str]:
    """Lines describing a run: how it ended, the verdict with its numbers, the settled window's frequency."""
    lines = []
    end = float(frame["time_s"].iloc[-1]) if len(frame) else 0.0
    stop = frame.attrs.get("stop_reason", "")
    lines.append(f"run: {end:.2f} of {duration:g} s" + (f", stopped by the model: {stop}" if stop else ""))
    too_short = rg.ends_before_window(frame, rig.SETTLE_TIME)
    if too_short:
        lines.append(f"regime: not classified ({too_short})")
        return lines
    diagnostics = rg.classify_run(frame, settle_time=rig.SETTLE_TIME)
    lines.append(f"regime over {rig.SETTLE_TIME:g}-{end:.2f} s: {diagnostics.regime}"
                 + (f" ({diagnostics.reason})" if diagnostics.reason else "")
                 + (" [a truncated run: the report counts it as undetermined]" if stop else ""))
    lines.append(f"  wall contact: lower {diagnostics.lower_fraction:.0%}, upper {diagnostics.upper_fraction:.0%}, "
                 f"none {diagnostics.free_fraction:.0%}; lower/upper changes {diagnostics.wall_alternations} "
                 f"(every contact: {diagnostics.all_wall_alternations}); pitch range "
                 f"{math.degrees(diagnostics.pitch_range):.2f} deg, mean {math.degrees(diagnostics.mean_pitch):.2f} deg")
    share = rig.forebody_wetted_share(frame)
    if math.isfinite(share):
        lines.append(f"  nose frustum wetted in {share:.0%} of the settled window"
                     + (" (outside the transom planing law's domain: docs/rig-runs.md section 18)" if share > 0 else ""))
    try:
        estimate = rg.oscillation_frequency(frame["time_s"], np.radians(frame["pitch_deg"]),
                                            settle_time=rig.SETTLE_TIME)
    except ParameterError as error:
        lines.append(f"  pitch frequency: not estimated ({error})")
    else:
        spectral = (f"{estimate.spectral:.2f} Hz" if math.isfinite(estimate.spectral) else
                    "n/a (no peak inside the search band, from 1.5 cycles per window)")
        lines.append(f"  dominant pitch frequency of the settled window (meaningful for an oscillating run): spectral "
                     f"{spectral}, crossings "
                     + ("n/a" if not math.isfinite(estimate.crossings) else f"{estimate.crossings:.2f} Hz")
                     + f" over {estimate.n_cycles} whole cycles (the tank's ricochet: 4.6 Hz, [P] section 10)")
    return lines


def plot(frame, args, recorded=None):
    """Pitch, wall contact, cavitation number and planing force against time (a matplotlib figure); a
    ``recorded`` series (``--recorded``) drawn in black over the columns it has."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .figures_rig import CONTACT_LABELS

    figure, axes = plt.subplots(4, 1, figsize=(8, 8), sharex=True)
    axes[0].plot(frame["time_s"], frame["pitch_deg"], color="C0")
    axes[0].set_ylabel("pitch psi [deg]")
    axes[1].step(frame["time_s"], frame["wall_contact"], where="post", color="C3")
    axes[1].set_yticks(list(CONTACT_LABELS), list(CONTACT_LABELS.values()))
    axes[1].set_ylabel("wall contact")
    axes[2].plot(frame["time_s"], frame["cavitation_number"], color="C2")
    axes[2].set_ylabel("sigma")
    axes[3].plot(frame["time_s"], frame["planing_force_N"], color="C1")
    axes[3].set_ylabel("planing force [N]")
    axes[3].set_xlabel("time [s]")
    if recorded is not None:
        for axis, column in zip(axes, ("pitch_deg", "wall_contact", "cavitation_number")):
            if column in recorded:
                draw = axis.step if column == "wall_contact" else axis.plot
                kwargs = {"where": "post"} if column == "wall_contact" else {}
                draw(recorded["time_s"], recorded[column], color="k", lw=1, label=f"recorded: {args.recorded.name}",
                     **kwargs)
        axes[0].legend(fontsize=7)
    for axis in axes:
        axis.axvline(rig.SETTLE_TIME, color="grey", ls=":", lw=1)
        axis.grid(alpha=0.3)
    axes[0].set_title(f"Simulated rig run (assumed rig): psi0 {args.start_pitch:g} deg, V {args.speed:g} m/s, beta_n "
                      f"{args.cone_angle:g} deg, delta_z {args.rotary_angle:+g} deg\n"
                      f"{PRESSURE_MODES[args.pressure_mode]}; mass centre {mass_centre_offset(args):+g} m aft of "
                      f"the pivot\ndotted: start of the classified window; sampled at "
                      f"{rig.COMMUNICATION_STEP:g} s", fontsize=8)
    figure.tight_layout()
    return figure


#: The option of ``supercav rig`` behind each argument name its checks report (the review of 2026-12-13: the
#: messages named ``rig.rig_parameters``'s ``towing_speed`` for ``--speed``).
OPTION_NAMES = {"towing_speed": "--speed", "start_pitch_deg": "--start-pitch", "cone_angle_deg": "--cone-angle",
                "rotary_angle_deg": "--rotary-angle", "offset": "--mass-centre-offset", "duration": "--duration"}


def as_options(message: str) -> str:
    """``message`` with a leading "<where>: <argument> = <value> ..." said in the option's name, the function's own
    name kept in brackets at the end (unchanged when the argument is not one of :data:`OPTION_NAMES`)."""
    import re

    found = re.match(r"^(?P<where>[\w.]+): (?P<name>\w+) = (?P<rest>.*)$", message, flags=re.DOTALL)
    if found is None or found["name"] not in OPTION_NAMES:
        return message
    return f"{OPTION_NAMES[found['name']]} = {found['rest']} ({found['where']}: {found['name']})"


def main(argv=None) -> int:
    """``supercav rig [options]``: run, write, print; returns the exit status.

    ``--rig-assumptions`` / ``--tank-test`` are read first (a parser of those two options alone), and the files
    selected while the full parser is built and the run made; the selection is restored on return."""
    from . import tank_data
    from .report import run_on_input_files

    files = argparse.ArgumentParser(prog="supercav rig", add_help=False)
    tank_data.add_input_file_arguments(files)
    given, _ = files.parse_known_args(argv)

    def parse():
        parser = build_parser()   # the selected rig's defaults
        args = parser.parse_args(argv)
        args._words = list(sys.argv[1:] if argv is None else argv)  # the command line as typed, for rig_run.json
        return args, parser

    return run_on_input_files("supercav rig", given.rig_assumptions, given.tank_test, lambda parsed: _run(*parsed),
                              error_exit=2, error_file=sys.stderr, parse=parse)


def _run(args, parser) -> int:
    """The run :func:`main` parsed, with the input files selected."""
    args.duration = getattr(args, "duration", None)   # None: not given (the help's default, or the record's span)
    if args.in_process and args.fmu is not None:
        parser.error("--fmu and --in-process exclude each other (--in-process runs no FMU)")
    problem = output_folder_problem("--out", args.out, "rig_run.csv, .json, .png")
    if problem is not None:  # before the run (it was "supercav: [Errno 17]" after it)
        parser.error(problem)
    from .tank_data import TankDataError

    try:
        recorded = recorded_case(args, parser) if args.recorded is not None else None
        if args.duration is None:
            args.duration = rig.RUN_DURATION
        frame = run_case(args)
    except (ParameterError, FileNotFoundError, TankDataError) as error:
        print(f"supercav rig: {as_options(str(error))}", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    csv_path = args.out / "rig_run.csv"
    frame.to_csv(csv_path, index=False)
    lines = summary(frame, args.duration)
    written = ["rig_run.csv", "rig_run.json"]
    if recorded is not None:
        compared, errors = comparison_lines(recorded, frame)
        if errors is not None:
            errors.to_csv(args.out / "rig_compare.csv", index=False)
            written.append("rig_compare.csv")
        lines += compared
    if not args.no_plot:
        import matplotlib.pyplot as plt

        figure = plot(frame, args, recorded)
        figure.savefig(args.out / "rig_run.png", dpi=110)
        plt.close(figure)
        written.append("rig_run.png")
    record_path = args.out / "rig_run.json"
    record = run_record(args, frame, lines, written)
    record_path.write_text(json.dumps(record, indent=2) + "\n", encoding="utf-8")
    print("\n".join(lines))
    print(f"wrote {csv_path}, {record_path}" + ("" if args.no_plot else f" and {args.out / 'rig_run.png'}"))
    return 0


def run_record(args, frame, lines: list[str], written: list[str]) -> dict:
    """What ``rig_run.json`` keeps of a run: the options as given (``--`` names), the input files (path, sha256,
    default or not: :func:`validation.tank_data.input_files`), the FMU parameters and inputs of the run, the time
    reached, the stop reason ("" if none), the FMU run (path, sha256; None in process), the files ``written`` into
    ``OUT`` and the printed summary lines (the classification), so that a run's CSV can be traced to how it was
    made (``supercav simulate`` writes ``run.json`` alike)."""
    from .fmu_step import fmu_path
    from .tank_data import file_sha256, input_files

    parameters, inputs = case_parameters(args, warn=False)
    end = float(frame["time_s"].iloc[-1]) if len(frame) else 0.0
    fmu = None
    if not args.in_process:
        path = Path(args.fmu if args.fmu is not None else fmu_path(args.out)).resolve()
        fmu = {"path": str(path), "sha256": file_sha256(path)}
    import shlex

    words = getattr(args, "_words", None)
    return {"command": "supercav rig" + ("" if words is None else "".join(f" {shlex.quote(w)}" for w in words)),
            "options": {f"--{k.replace('_', '-')}": (str(v) if isinstance(v, Path) else v) for k, v in vars(args).items()
                        if not k.startswith("_")},
            "options_note": "as run: with --recorded the starting data are the series' (its header)",
            "input_files": input_files(), "fmu": fmu, "parameters": parameters, "inputs": inputs,
            "time_reached_s": end, "stop_reason": frame.attrs.get("stop_reason", ""),
            "host": frame.attrs.get("host", ""), "files": written, "summary": lines}


if __name__ == "__main__":
    raise SystemExit(main())
