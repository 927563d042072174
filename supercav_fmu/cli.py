"""The ``supercav`` console script.

Subcommands are listed in :data:`COMMANDS`; each names the functions that add its arguments and
run it, imported only when needed. To add a subcommand, write ``add_cli_arguments(parser)`` and
``run_cli(args) -> int`` in its module and add one :class:`Command` line to :data:`COMMANDS`. A
subcommand whose module parses its own command line (``margins``: ``validation.margins_cli.margins_main``;
``rig``: ``validation.rig_cli.main``)
has no ``add_arguments``: it is handed the rest of the command line, so that building the parser
(``supercav --help``, the other subcommands) imports nothing of its module. ``supercav_fmu`` does
not import ``validation`` (control, matplotlib) unless ``supercav margins`` or ``supercav rig`` is run.

Exit: pythonfmu 0.7.0's binary can abort at interpreter exit (exit status 134, after the output
was printed) in any process that instantiated one of its FMUs (docs/fmi.md). When the console
script ran an FMU in this process, :func:`main` flushes and leaves with ``os._exit(status)``, also
after an exception (an ``OSError`` is printed as one line, any other with its traceback; exit 1).
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import traceback
from dataclasses import dataclass


@dataclass(frozen=True)
class Command:
    """One subcommand: its name, help line and ``module:function`` of its two entry points.

    ``add_arguments`` None: ``run`` parses its own arguments; it is called with the list of the
    command line's words after the subcommand's name (``--help`` included) and imported only then.
    """

    name: str
    help: str
    add_arguments: str | None
    run: str


COMMANDS: tuple[Command, ...] = (
    Command("build-fmu", "build DIR/SupercavVehicle.fmu (units added, validated)",
            "supercav_fmu.fmu_build:add_cli_arguments", "supercav_fmu.fmu_build:run_cli"),
    Command("simulate", "run the FMU through fmpy; write a CSV and a plot",
            "supercav_fmu.fmu_driver:add_cli_arguments", "supercav_fmu.fmu_driver:run_cli"),
    Command("margins", "linearised stability of a trim point: poles, gain, phase and delay margins "
                       "(validation.margins_cli)",
            None, "validation.margins_cli:margins_main"),
    Command("rig", "one run of the pitch-free tank rig through the FMU, classified; a CSV and a plot "
                   "(validation.rig_cli)", None, "validation.rig_cli:main"),
)


def _resolve(reference: str):
    module_name, function_name = reference.split(":")
    return getattr(importlib.import_module(module_name), function_name)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every subcommand of :data:`COMMANDS`."""
    parser = argparse.ArgumentParser(
        prog="supercav", description="Supercavitating vehicles with cone cavitators (FMI 2.0 FMU, model, validation)")
    subparsers = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for command in COMMANDS:
        if command.add_arguments is None:  # run parses the rest itself (its --help too)
            subparser = subparsers.add_parser(command.name, help=command.help, add_help=False)
            subparser.set_defaults(_run=command.run, _forward=True)
            continue
        subparser = subparsers.add_parser(command.name, help=command.help, description=command.help)
        _resolve(command.add_arguments)(subparser)
        subparser.set_defaults(_run=command.run, _forward=False)
    return parser


def run(argv: list[str]) -> int:
    """Parse ``argv`` and run the subcommand; returns the exit status (never exits)."""
    parser = build_parser()
    args, rest = parser.parse_known_args(argv)
    if args._forward:
        return int(_resolve(args._run)(rest))
    if rest:
        parser.error(f"unrecognized arguments: {' '.join(rest)}")
    return int(_resolve(args._run)(args))


def main(argv: list[str] | None = None) -> int:
    """Console-script entry point.

    With ``argv`` given (tests, other Python code) it returns the exit status. Called without
    arguments (the ``supercav`` console script, ``python -m supercav_fmu.cli``) it leaves with
    ``os._exit`` after flushing when an FMU was instantiated in this process.
    """
    if argv is not None:
        return run(argv)
    try:
        status = run(sys.argv[1:])
    except SystemExit as exit_request:  # argparse errors and --help
        status = exit_request.code if isinstance(exit_request.code, int) else (0 if exit_request.code is None else 2)
    except OSError as error:  # e.g. --out names a file: the system's message (it names the path), exit 1
        print(f"supercav: {error}", file=sys.stderr)
        status = 1
    except Exception:  # a bug: its traceback, exit 1 -- and still through os._exit below when an FMU ran
        traceback.print_exc()
        status = 1
    from supercav_fmu.fmu_driver import FMU_LOADED
    if FMU_LOADED["value"]:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(status)
    return status


if __name__ == "__main__":
    sys.exit(main())
