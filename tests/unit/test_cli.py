"""Unit tests of the ``supercav`` console script's parser (supercav_fmu.cli).

What is verified:

* building the parser, ``supercav --help`` and ``supercav simulate --help`` do not import
  ``validation`` (validation.linear pulls in control, validation.figures_linear matplotlib; supercav_fmu must stay
  usable without the validation package): checked in a fresh interpreter, where sys.modules is clean;
* ``supercav margins`` hands every word after its name, unchanged and in order, to
  ``validation.margins_cli.margins_main`` and returns its exit status;
* a subcommand with its own arguments still rejects unknown words (exit 2, "unrecognized arguments");
* ``supercav simulate`` refuses an out-of-range or non-finite value before it builds or runs the FMU
  (exit 2, the interface's message), and a ``--fmu`` file that is not an FMU with a message (exit 2).
"""

from __future__ import annotations

import subprocess
import sys

import pytest

from cli_bad_arguments import assert_refused, cases
from supercav_fmu import cli

_PROBE = """
import sys
from supercav_fmu.cli import build_parser, main
build_parser()
sys.argv = {argv!r}
status = main()
print("STATUS", status)
print("IMPORTED", sorted(name for name in sys.modules if name == "validation" or name.startswith("validation.")))
"""


@pytest.mark.parametrize("argv", [["supercav", "--help"], ["supercav", "simulate", "--help"],
                                  ["supercav", "build-fmu", "--help"]])
def test_parser_and_help_do_not_import_validation(argv):
    # reference: item 1 of the review; the parser is built and --help printed without validation.linear
    done = subprocess.run([sys.executable, "-c", _PROBE.format(argv=argv)], capture_output=True, text=True,
                          timeout=120, check=False)
    assert done.returncode == 0, done.stderr
    assert "usage: supercav" in done.stdout
    assert "STATUS 0" in done.stdout
    assert "IMPORTED []" in done.stdout, done.stdout


def test_margins_forwards_its_words_to_margins_main(monkeypatch):
    # reference: the margins command is validation.margins_cli.margins_main, given the rest of the command line
    from validation import margins_cli  # in-repo: an ImportError must fail the test, not skip it
    seen = []
    monkeypatch.setattr(margins_cli, "margins_main", lambda argv: seen.append(list(argv)) or 7)
    words = ["--rig", "--speed", "8.5", "--cone-angle", "-40", "--contact=lower", "--pade-order", "4", "--help"]
    assert cli.run(["margins", *words]) == 7
    assert seen == [words]


def test_other_subcommands_still_reject_unknown_words(capsys):
    # reference: argparse's parse_args behaviour before the margins command forwarded its words
    with pytest.raises(SystemExit) as exit_request:
        cli.run(["build-fmu", "--out", "somewhere", "--no-such-option"])
    assert exit_request.value.code == 2
    assert "unrecognized arguments: --no-such-option" in capsys.readouterr().err


@pytest.mark.parametrize("words, message", cases("simulate"))
def test_simulate_refuses_a_bad_value_before_running_the_fmu(words, message, tmp_path, capsys):
    # the cases, their history and the check: tests/cli_bad_arguments.py
    assert_refused("simulate", words, message, tmp_path, capsys)


def test_simulate_names_a_file_that_is_not_an_fmu(tmp_path, capsys):
    # reference: the CLI's error policy (exit 2, a message); it was zipfile's BadZipFile traceback
    bogus = tmp_path / "notes.txt"
    bogus.write_text("not an FMU\n")
    assert cli.run(["simulate", "--fmu", str(bogus), "--out", str(tmp_path), "--quiet"]) == 2
    assert f"fmu_driver.simulate: {bogus} is not an FMU (BadZipFile" in capsys.readouterr().err


@pytest.mark.parametrize("command", [["simulate", "--quiet"], ["build-fmu"]])
def test_out_naming_a_file_is_refused_with_the_option_named(command, tmp_path, capsys):
    # reference: the CLI's error policy (docs/architecture.md "Errors": exit 2, one line naming the value and
    # the place); a review of 2026-12-14 found `supercav simulate --out FILE` printing the FMU build's
    # FileExistsError traceback twice (parent and child process) and `build-fmu --out FILE` "supercav: [Errno 17]"
    existing = tmp_path / "notes.txt"
    existing.write_text("a file, not a folder\n")
    assert cli.run([command[0], "--out", str(existing), *command[1:]]) == 2
    err = capsys.readouterr().err
    assert f"supercav {command[0]}: --out {existing}: is a file, not a folder" in err
    assert "Traceback" not in err
    assert existing.read_text() == "a file, not a folder\n"
