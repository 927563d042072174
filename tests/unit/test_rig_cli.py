"""``supercav rig`` (validation/rig_cli.py): one rig run, classified, written as CSV and PNG.

No paper number: the command's plumbing. References: the report's map verdict of the same start
(psi0 -6 deg, 10 m/s, 40 deg cone, -14 deg adapter: upper-wall planing, docs/rig-runs.md sections 8, 21, 26), the
interface's ranges for the error messages, the classifier's "not classified" rule for a run that ends
before the settled window.
"""

from __future__ import annotations

import pandas as pd
import pytest

from cli_bad_arguments import assert_refused, cases
from supercav_fmu import cli
from validation import report, rig, rig_cli


def test_the_rig_command_forwards_its_words(monkeypatch):
    seen = []
    monkeypatch.setattr(rig_cli, "main", lambda argv: seen.append(list(argv)) or 5)
    assert cli.run(["rig", "--speed", "8.5", "--help"]) == 5
    assert seen == [["--speed", "8.5", "--help"]]


def test_a_run_in_process_is_classified_and_written(tmp_path, capsys):
    # the default rig's upper-wall planing: only with the nose-down adapters (the report's map, docs/rig-runs.md
    # section 21); at 10 m/s since the consistent twin-vortex fit of section 26 (the 8.5 m/s start of this grid point
    # was upper-wall planing with k_tv 0.0971, and is undetermined with it)
    status = rig_cli.main(["--start-pitch", "-6", "--speed", "10", "--rotary-angle", "-14", "--in-process",
                           "--out", str(tmp_path)])
    assert status == 0
    out = capsys.readouterr().out
    assert "run: 1.00 of 1 s" in out
    assert "regime over 0.5-1.00 s: upper_wall_planing" in out
    # docs/rig-runs.md sections 18, 21: the upper-wall planing of the assumed rig wets the nose frustum throughout
    assert "nose frustum wetted in 100% of the settled window (outside the transom planing law's domain" in out
    frame = pd.read_csv(tmp_path / "rig_run.csv")
    assert list(frame.columns) == list(rig.FRAME_COLUMNS) and len(frame) == 101
    assert report.is_png(tmp_path / "rig_run.png")


def test_a_run_stopped_at_its_start_is_reported_not_classified(tmp_path, capsys):
    """+4 deg at 7 m/s puts the transom 0.154 m into the wall at once (docs/rig-runs.md section 14's table)."""
    status = rig_cli.main(["--start-pitch", "4", "--speed", "7", "--in-process", "--no-plot", "--out", str(tmp_path)])
    assert status == 0
    out = capsys.readouterr().out
    assert "stopped by the model" in out and "into the cavity wall" in out
    assert "regime: not classified (the run ends before the classifier's settled window starts at 0.5 s)" in out
    assert not (tmp_path / "rig_run.png").exists()


@pytest.mark.parametrize("words, message", cases("rig"))
def test_bad_arguments_exit_2_with_the_range(words, message, tmp_path, capsys):
    # the cases, their history and the check: tests/cli_bad_arguments.py
    assert_refused("rig", words, message, tmp_path, capsys)


def test_the_fmu_path_checks_the_speed_before_it_runs_the_fmu(tmp_path, capsys):
    """Through the FMU (no --in-process) an out-of-range speed is refused by the same check, exit 2."""
    assert rig_cli.main(["--speed", "1e6", "--fmu", str(tmp_path / "none.fmu"), "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "--speed = 1000000.0 is outside the valid range [1, 400] m/s (rig.rig_parameters: towing_speed)" in err


def test_a_file_that_is_not_an_fmu_exits_2_with_its_name(tmp_path, capsys):
    """--fmu naming a file that is not a zip archive: a message, not zipfile's traceback."""
    bogus = tmp_path / "notes.txt"
    bogus.write_text("not an FMU\n")
    assert rig_cli.main(["--fmu", str(bogus), "--no-plot", "--out", str(tmp_path)]) == 2
    out = capsys.readouterr().err
    assert f"rig.FmuRig: {bogus} is not an FMU (BadZipFile" in out


def test_fmu_and_in_process_together_are_a_usage_error(tmp_path, capsys):
    # reference: argparse's usage error (exit 2); --fmu was silently ignored by an in-process run
    with pytest.raises(SystemExit) as raised:
        rig_cli.main(["--in-process", "--fmu", str(tmp_path / "x.fmu"), "--out", str(tmp_path)])
    assert raised.value.code == 2
    assert "--fmu and --in-process exclude each other" in capsys.readouterr().err


def test_rig_out_naming_a_file_is_a_usage_error_before_the_run(tmp_path, capsys):
    # reference: the CLI's error policy (exit 2, one line naming the option and the value); a review of 2026-12-14
    # found "supercav: [Errno 17] File exists" (exit 1), with --in-process only after the whole run
    existing = tmp_path / "notes.txt"
    existing.write_text("a file\n")
    with pytest.raises(SystemExit) as raised:
        rig_cli.main(["--in-process", "--duration", "0.05", "--out", str(existing)])
    assert raised.value.code == 2
    assert f"--out {existing}: is a file, not a folder" in capsys.readouterr().err


# ------------------------------------------------------------------------------------------------
# --recorded: the run from a recorded series' starting data, compared with it
# ------------------------------------------------------------------------------------------------
@pytest.fixture
def recorded_csv(listed_series):
    """A FIXTURE series (tests/conftest.py): the in-process run psi0 0 deg, 10 m/s, 1 s on the default rig (lower-wall
    planing in the report's map), with its starting data in the header, its times offset by 3 s."""
    from validation.tank_data import load_rig_assumptions, load_tank_test

    assumptions, tank = load_rig_assumptions(), load_tank_test()
    frame = rig.run_in_process(rig.rig_parameters(assumptions, tank, start_pitch_deg=0.0, towing_speed=10.0),
                               rig.rig_inputs(assumptions, tank), duration=1.0)
    toml = listed_series("lower_wall_planing", "run_cli", frame, ["# start_pitch_deg: 0", "# towing_speed_m_s: 10"],
                         time_offset=3.0)
    return toml.parent / "series" / "run_cli.csv"


def test_recorded_series_gives_the_start_and_is_compared(recorded_csv, tmp_path, capsys):
    status = rig_cli.main(["--recorded", str(recorded_csv), "--in-process", "--out", str(tmp_path)])
    assert status == 0
    out = capsys.readouterr().out
    assert "run: 1.00 of 1 s" in out    # the record's span, not the default duration's
    assert "regime over 0.5-1.00 s: lower_wall_planing" in out
    assert "the recorded series itself is classified lower_wall_planing" in out
    errors = pd.read_csv(tmp_path / "rig_compare.csv").set_index("column")
    assert errors.loc["pitch_deg", "max_abs_error"] < 1e-9 and errors.loc["pitch_deg", "n_points"] == 101
    assert errors.loc["wall_contact", "agreement_fraction"] == 1.0
    assert report.is_png(tmp_path / "rig_run.png")


@pytest.mark.parametrize("extra, message", [
    (["--speed", "8.5"], "the starting data come from the series; do not give --speed too"),
    (["--start-pitch", "1", "--cone-angle", "60"], "do not give --start-pitch, --cone-angle too"),
])
def test_recorded_series_and_start_options_exclude_each_other(recorded_csv, tmp_path, capsys, extra, message):
    assert rig_cli.main(["--recorded", str(recorded_csv), "--in-process", "--out", str(tmp_path), *extra]) == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "rig_run.csv").exists()


def test_recorded_series_without_a_speed_or_malformed_is_named(tmp_path, capsys):
    no_speed = tmp_path / "no_speed.csv"
    no_speed.write_text("# source: TEST FIXTURE, hand-written\n# recorded: true\n# units: time_s=s, pitch_deg=deg\n"
                        "time_s,pitch_deg\n0.0,1.0\n0.5,1.1\n", encoding="utf-8")
    assert rig_cli.main(["--recorded", str(no_speed), "--in-process", "--out", str(tmp_path)]) == 2
    assert "no_speed.csv: the series gives no towing speed (header line '# towing_speed_m_s:'" in capsys.readouterr().err
    bad = tmp_path / "bad.csv"
    bad.write_text("# source: TEST FIXTURE, hand-written\n# recorded: true\n# units: time_s=s, pitch_deg=deg\n"
                   "time_s,pitch_deg\n0.0,1.0\n0.0,1.1\n", encoding="utf-8")
    assert rig_cli.main(["--recorded", str(bad), "--in-process", "--out", str(tmp_path)]) == 2
    assert "bad.csv:6: time_s: time is not strictly increasing" in capsys.readouterr().err


def test_recorded_series_with_an_explicit_duration_keeps_it(recorded_csv, tmp_path, capsys):
    """--duration given with --recorded wins over the record's span (1 s), also when it equals the default."""
    for duration, rows in (("0.5", 51), ("1", 101)):
        assert rig_cli.main(["--recorded", str(recorded_csv), "--in-process", "--no-plot", "--duration", duration,
                             "--out", str(tmp_path)]) == 0
        out = capsys.readouterr().out
        assert f"run: {float(duration):.2f} of {duration} s" in out
        errors = pd.read_csv(tmp_path / "rig_compare.csv").set_index("column")
        assert errors.loc["pitch_deg", "n_points"] == rows


def test_help_and_usage_errors_print_nothing_before_the_parser(capsys):
    # review of 2026-12-13: with the input-file preamble shared (report.run_on_input_files) the input lines were
    # printed before --help and before a usage error; the command line is parsed first again
    for argv, code in ((["--help"], 0), (["--no-such-option"], 2)):
        with pytest.raises(SystemExit) as stopped:
            rig_cli.main(argv)
        assert stopped.value.code == code
        captured = capsys.readouterr()
        assert "supercav rig: rig assumptions" not in captured.out + captured.err
        assert (captured.out if code == 0 else captured.err).startswith("usage: supercav rig")


@pytest.mark.parametrize("speed, warned", [(12.0, True), (8.5, False)])
def test_a_speed_outside_the_tank_range_is_run_with_a_warning(tmp_path, capsys, speed, warned):
    # new-user review of 2026-12-13: --speed 50 was accepted silently; the tank's towing speeds are 7-10 m/s
    # ([P] section 2, tank_data/tank_test.toml), for which the assumed rig and the leakage constant were set
    status = rig_cli.main(["--speed", str(speed), "--in-process", "--duration", "0.05", "--out", str(tmp_path)])
    err = capsys.readouterr().err  # warnings and errors on stderr since 2026-12-13
    assert status == 0
    assert (f"warning: --speed {speed:g} m/s is outside the tank's towing speeds 7-10 m/s" in err) == warned


def test_the_run_record_says_how_the_run_was_made(tmp_path, capsys):
    # new-user review of 2026-12-13: supercav rig wrote only the CSV and the PNG; rig_run.json keeps the options,
    # the input files with their sha256, the run's FMU parameters and inputs, the end and the summary lines
    import json

    from validation import tank_data

    assert rig_cli.main(["--speed", "8.5", "--in-process", "--duration", "0.05", "--no-plot",
                         "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    record = json.loads((tmp_path / "rig_run.json").read_text(encoding="utf-8"))
    assert record["options"]["--speed"] == 8.5 and record["options"]["--in-process"] is True
    # the command as typed (a review of 2026-12-13: it was "supercav rig" alone)
    assert record["command"] == f"supercav rig --speed 8.5 --in-process --duration 0.05 --no-plot --out {tmp_path}"
    assert not any(key.startswith("--_") for key in record["options"])
    assert record["input_files"]["rig_assumptions"]["sha256"] == tank_data.file_sha256(
        tank_data.default_file("rig_assumptions"))
    assert record["parameters"]["rig_mode"] is True and record["inputs"]["delta_z"] == 0.0
    assert record["time_reached_s"] == pytest.approx(0.05) and record["stop_reason"] == ""
    assert record["summary"] and all(line in out for line in record["summary"])
    assert record["fmu"] is None and record["files"] == ["rig_run.csv", "rig_run.json"]  # in process, --no-plot
    assert f"wrote {tmp_path / 'rig_run.csv'}, {tmp_path / 'rig_run.json'}" in out
