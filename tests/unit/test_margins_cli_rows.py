"""The rows of ``supercav margins`` that a review of 2026-12-13 found misleading (``validation.margins_cli``).

References: the printout's own numbers (no paper value): the full loop's root count (``lin.vehicle_root_count``),
the depth-mode plant's feedthrough (``lin.depth_mode_plant``), the split ``lin.DEPTH_MODE_LIMIT`` = 20 rad/s and
docs/linearisation.md sections 3 and 8. What is verified:

* 80 deg, law (17) unstable at K: the full loop's row gives the stable interval nearest to 1 (1.226 ... inf,
  measured 2026-12-13) said to be so, not "nan ... nan";
* with x_cg = 4.9 m at 40 deg the depth-mode loop's upper end 2.661 is named the artefact it is (the residualised
  plant's feedthrough, 1 - a K D = 0 at a = 2.684, within 5 %), its phase margin at 300 rad/s is "not resolved"
  as beyond the reduction's 20 rad/s, not beyond a Pade order, and the open-loop mode at -19.2 rad/s is warned of;
* with sigma held (``--gas equilibrium``) the depth-mode loop's rows are replaced by one saying why;
* at the default 40 deg balance none of these notes appears.
"""

from __future__ import annotations

import pytest

from validation import margins_cli


def _run(capsys, *words) -> str:
    assert margins_cli.margins_main(list(words)) == 0
    return capsys.readouterr().out


def _row(text: str, start: str, after: str = "") -> str:
    lines = text.splitlines()
    first = next(i for i, line in enumerate(lines) if after in line) if after else 0
    return next(line for line in lines[first:] if line.strip().startswith(start))


def test_an_unstable_nominal_loop_gives_the_nearest_stable_range(capsys):
    text = _run(capsys, "--cone-angle", "80")
    row = _row(text, "stable for K times", after="full loop")
    assert "1.226 ... inf" in row and "K itself unstable: the scan's stable interval nearest to 1" in row
    assert "nan" not in row


def test_the_depth_loop_names_its_artefact_and_its_range(capsys):
    text = _run(capsys, "--cone-angle", "40", "--set", "x_cg=4.9")
    row = _row(text, "stable for K times", after="depth-mode loop")
    assert "2.661" in row and "an artefact of the reduction, not a margin of the vehicle" in row
    assert "a = 2.684" in row
    phase = _row(text, "phase margin", after="depth-mode loop")
    assert "not resolved" in phase and "> 20: beyond the depth-mode reduction's range" in phase
    assert "Pade" not in phase
    warning = _row(text, "WARNING")
    assert "|s| = 19.2 1/s" in warning and "depth-mode split (20 rad/s" in warning


def test_sigma_held_gives_no_depth_loop_numbers(capsys):
    text = _run(capsys, "--cone-angle", "40", "--gas", "equilibrium")
    row = _row(text, "depth-mode loop")
    assert "not given" in row and "section 8" in row
    assert "closed-loop poles" not in text.split("depth-mode loop")[1].split("full loop")[0]


def test_the_default_balance_has_none_of_the_notes(capsys):
    text = _run(capsys, "--cone-angle", "40")
    assert "WARNING" not in text and "artefact" not in text and "K itself unstable" not in text
    assert "0.008913 ... inf" in _row(text, "stable for K times", after="depth-mode loop")


def test_margins_figures_naming_a_file_is_a_usage_error_before_the_analysis(tmp_path, capsys):
    # reference: the CLI's error policy (exit 2, one line naming the option and the value); a review of 2026-12-14
    # found "supercav: [Errno 17] File exists" (exit 1) after the whole analysis had been printed
    existing = tmp_path / "notes.txt"
    existing.write_text("a file\n")
    with pytest.raises(SystemExit) as raised:
        margins_cli.margins_main(["--cone-angle", "40", "--figures", str(existing)])
    assert raised.value.code == 2
    captured = capsys.readouterr()
    assert f"--figures {existing}: is a file, not a folder" in captured.err
    assert "Linearised stability" not in captured.out   # refused before the analysis

