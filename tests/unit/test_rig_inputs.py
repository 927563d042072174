"""Other rig and tank files for a run: ``--rig-assumptions FILE`` / ``--tank-test FILE`` (issue: a user's rig).

``python -m validation`` and ``supercav rig`` select the files for their run through the environment variables
``SUPERCAV_RIG_ASSUMPTIONS`` / ``SUPERCAV_TANK_TEST``, which the loaders read when called without a path
(``validation.tank_data.selected_files``). These tests use the cheapest paths: the loaders themselves,
``rig_parameters``, ``python -m validation rig --recorded-only`` on the shipped tank test (it lists no series:
the rig file is loaded and nothing is simulated), stand-in parts for results.json / index.html, and a 0.05 s
in-process rig run. No report part runs. tests/conftest.py removes the two variables for the session, so
every test starts with nothing selected.
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from validation import __main__ as validation_main
from validation import linear, rig, rig_cli, tank_data
from validation.compare import read_records
from validation.results import compare
from validation.tank_data import RIG_ASSUMPTIONS_ENV, TANK_TEST_ENV, load_rig_assumptions, load_tank_test

#: The default rig's fin span [m] (tank_data/rig_assumptions.toml: 20 mm) and the user's (25 mm).
DEFAULT_SPAN, USER_SPAN = 0.020, 0.025
SPAN_LINE = "[assumed.fin_span]\nvalue = 20.0\n"


def _copy(tmp_path: Path, name: str, replacements: list[tuple[str, str]]) -> Path:
    """A copy of the repository's rig file with each ``old`` text replaced by ``new`` (each must occur)."""
    text = tank_data.RIG_ASSUMPTIONS_FILE.read_text(encoding="utf-8")
    for old, new in replacements:
        assert old in text, old
        text = text.replace(old, new, 1)
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


@pytest.fixture()
def user_rig(tmp_path) -> Path:
    """The default rig file with fin_span 20 -> 25 mm (nothing else changed)."""
    return _copy(tmp_path, "my_rig.toml", [(SPAN_LINE, "[assumed.fin_span]\nvalue = 25.0\n")])


@pytest.fixture()
def malformed_rig(tmp_path) -> Path:
    """The default rig file with a fin span that is not a number (on the line after ``[assumed.fin_span]``)."""
    return _copy(tmp_path, "bad_rig.toml", [(SPAN_LINE, '[assumed.fin_span]\nvalue = "x"\n')])


def test_a_selected_file_is_what_the_loader_returns_and_the_rig_parameters_follow_it(user_rig):
    """While the user's file is selected, load_rig_assumptions() returns its fin span (25 mm) and the FMU parameters
    of a rig run (rig.rig_parameters: fin_span, body_length) are computed from it; after the block the repository's
    file is read again and the variable is unset."""
    with tank_data.selected_files(rig_assumptions=user_rig):
        assumptions, tank = load_rig_assumptions(), load_tank_test()
        assert assumptions.path == user_rig.resolve()
        assert assumptions.fin_span == pytest.approx(USER_SPAN)
        parameters = rig.rig_parameters(assumptions, tank, start_pitch_deg=0.0, towing_speed=9.0)
        assert parameters["fin_span"] == pytest.approx(USER_SPAN)
        assert parameters["body_length"] == pytest.approx(assumptions.model_length)
        assert os.environ[RIG_ASSUMPTIONS_ENV] == str(user_rig.resolve())
        assert tank.path == tank_data.TANK_TEST_FILE  # the tank test was not selected: the repository's
    assert RIG_ASSUMPTIONS_ENV not in os.environ
    assert load_rig_assumptions().fin_span == pytest.approx(DEFAULT_SPAN)
    assert load_rig_assumptions().path == tank_data.RIG_ASSUMPTIONS_FILE


def test_a_child_process_reads_the_selected_file(user_rig):
    """The selection is an environment variable, so a child process (the rig studies' worker pools, a
    subprocess) reads the same file: a fresh interpreter started inside the block prints the user's span."""
    code = "from validation.tank_data import load_rig_assumptions; print(load_rig_assumptions().fin_span)"
    with tank_data.selected_files(rig_assumptions=user_rig):
        shown = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                               env={**os.environ, "PYTHONPATH": str(Path(tank_data.__file__).parents[1])},
                               cwd=user_rig.parent)
    assert float(shown.stdout) == pytest.approx(USER_SPAN)


def test_an_earlier_selection_is_restored_not_dropped(user_rig, tmp_path, monkeypatch):
    """selected_files restores what the variable held before (here another file), also after an exception."""
    other = _copy(tmp_path, "other.toml", [])
    monkeypatch.setenv(RIG_ASSUMPTIONS_ENV, str(other))
    with pytest.raises(RuntimeError):
        with tank_data.selected_files(rig_assumptions=user_rig):
            assert load_rig_assumptions().fin_span == pytest.approx(USER_SPAN)
            raise RuntimeError("stop")
    assert os.environ[RIG_ASSUMPTIONS_ENV] == str(other)


def test_recorded_only_reads_the_given_rig_file_and_main_restores_the_selection(user_rig, tmp_path, monkeypatch,
                                                                                capsys):
    """``python -m validation rig --recorded-only --rig-assumptions FILE``: recorded_runs.run_listed (which loads
    the rig file at its start) gets the user's rig; the console names the file with its sha256; after main()
    returns nothing is selected, and a second main() without the option gets the repository's rig again."""
    seen = []
    original = tank_data.load_rig_assumptions

    def spy(path=None):
        loaded = original(path)
        seen.append((path, loaded.fin_span))
        return loaded

    monkeypatch.setattr(tank_data, "load_rig_assumptions", spy)
    out = tmp_path / "out"
    assert validation_main.main(["rig", "--recorded-only", "--rig-assumptions", str(user_rig), "--out", str(out)]) == 0
    assert (None, pytest.approx(USER_SPAN)) in seen  # run_listed's own call, without a path
    sha = hashlib.sha256(user_rig.read_bytes()).hexdigest()
    assert f"rig assumptions: {user_rig.resolve()} (user-supplied, sha256 {sha})" in capsys.readouterr().out
    assert RIG_ASSUMPTIONS_ENV not in os.environ and TANK_TEST_ENV not in os.environ
    seen.clear()
    assert validation_main.main(["rig", "--recorded-only", "--out", str(out)]) == 0
    assert seen == [(None, pytest.approx(DEFAULT_SPAN))]


@pytest.mark.parametrize("option", ["--rig-assumptions", "--tank-test"])
def test_a_missing_or_malformed_file_stops_python_m_validation_with_the_file_named(option, malformed_rig, tmp_path,
                                                                                   capsys):
    """A given file that does not exist, or does not load (here a rig file given as either option: a number that is
    not one, or a tank test with unknown keys), exits INPUT_FILE_EXIT (2) before any part runs, with the loader's
    message (file, and line and field where there is one) and no traceback; nothing stays selected."""
    missing = tmp_path / "absent.toml"
    out = tmp_path / "out"
    assert validation_main.main(["rig", "--recorded-only", option, str(missing), "--out", str(out)]) == 2
    error = capsys.readouterr().err
    assert f"validation: {missing.resolve()}: <file>: file not found" in error and "Traceback" not in error
    assert validation_main.main(["rig", "--recorded-only", option, str(malformed_rig), "--out", str(out)]) == 2
    error = capsys.readouterr().err
    assert str(malformed_rig.resolve()) in error and "Traceback" not in error
    if option == "--rig-assumptions":
        line = malformed_rig.read_text().splitlines().index('value = "x"') + 1
        assert f"{malformed_rig.resolve()}:{line}: assumed.fin_span.value: expected a number" in error
    assert not out.exists()  # stopped before the output folder was made
    assert RIG_ASSUMPTIONS_ENV not in os.environ and TANK_TEST_ENV not in os.environ


def test_supercav_rig_stops_on_a_malformed_file_with_the_file_named(malformed_rig, tmp_path, capsys):
    """``supercav rig --rig-assumptions FILE`` (through the console script's dispatch, supercav_fmu.cli.run): a
    file that does not load is exit 2 with the loader's message, before the parser (whose defaults come from the
    rig file) is built."""
    from supercav_fmu import cli

    assert cli.run(["rig", "--rig-assumptions", str(malformed_rig), "--out", str(tmp_path / "o")]) == 2
    text = capsys.readouterr().err
    assert f"supercav rig: {malformed_rig.resolve()}:" in text and "assumed.fin_span.value" in text
    assert cli.run(["rig", "--tank-test", str(tmp_path / "absent.toml")]) == 2
    assert "absent.toml: <file>: file not found" in capsys.readouterr().err
    assert RIG_ASSUMPTIONS_ENV not in os.environ and TANK_TEST_ENV not in os.environ


@pytest.mark.parametrize("variable", [RIG_ASSUMPTIONS_ENV, TANK_TEST_ENV])
def test_a_file_selected_by_its_environment_variable_alone_is_refused_in_one_line(variable, malformed_rig, tmp_path,
                                                                                  monkeypatch, capsys):
    """The README's ``export SUPERCAV_RIG_ASSUMPTIONS=FILE`` (no option): a misspelt path or a file that does not load
    is exit 2 with the loader's message and the variable named, no traceback, before anything runs, in
    ``python -m validation``, ``supercav rig`` and ``supercav margins --rig`` (a review of 2026-12-14 found a traceback
    and exit 1 in all three: only the files given as options were checked first)."""
    from supercav_fmu import cli

    for selected in (tmp_path / "absent.toml", malformed_rig):
        monkeypatch.setenv(variable, str(selected))
        out = tmp_path / "out"
        assert validation_main.main(["rig", "--recorded-only", "--out", str(out)]) == 2
        error = capsys.readouterr().err
        assert f"validation: {selected}" in error and variable in error and "Traceback" not in error
        assert not out.exists()
        assert cli.run(["rig", "--in-process", "--out", str(out)]) == 2
        error = capsys.readouterr().err
        assert f"supercav rig: {selected}" in error and variable in error and "Traceback" not in error
        assert cli.run(["margins", "--rig"]) == 2
        error = capsys.readouterr().err
        assert f"supercav margins --rig: {selected}" in error and variable in error and "Traceback" not in error


def test_supercav_rig_runs_the_given_rig_with_its_defaults(tmp_path, monkeypatch, capsys):
    """``supercav rig --rig-assumptions FILE --in-process``: the run's FMU parameters carry the file's fin span and
    its towing speed (8 m/s, the default of --speed read from the selected file, not from the repository's 9 m/s
    at import); a 0.05 s run."""
    user = _copy(tmp_path, "my_rig.toml", [(SPAN_LINE, "[assumed.fin_span]\nvalue = 25.0\n"),
                                           ("[assumed.towing_speed]\nvalue = 9.0\n",
                                            "[assumed.towing_speed]\nvalue = 8.0\n")])
    runs = []
    original = rig.run_in_process
    monkeypatch.setattr(rig, "run_in_process", lambda p, i, d: runs.append(p) or original(p, i, d))
    argv = ["--rig-assumptions", str(user), "--in-process", "--duration", "0.05", "--no-plot",
            "--out", str(tmp_path / "run")]
    assert rig_cli.main(argv) == 0
    (parameters,) = runs
    assert parameters["fin_span"] == pytest.approx(USER_SPAN) and parameters["initial_speed"] == pytest.approx(8.0)
    assert f"supercav rig: rig assumptions: {user.resolve()} (user-supplied" in capsys.readouterr().out
    assert RIG_ASSUMPTIONS_ENV not in os.environ
    assert rig_cli.build_parser().get_default("speed") == pytest.approx(9.0)  # the repository's again


def _stand_in_part(part_name):
    """A part that returns one check whose value is the fin span [m] of the rig it loads (no simulation)."""
    def part(out_dir):
        return [compare(f"{part_name}/fin_span", load_rig_assumptions().fin_span, DEFAULT_SPAN, "m", 1e-12, "test")]
    return part


@pytest.fixture()
def stand_in_parts(monkeypatch):
    """PART_TARGETS replaced by two stand-in parts, rig and linear."""
    monkeypatch.setattr(validation_main, "PART_TARGETS", {name: _stand_in_part(name) for name in ("rig", "linear")})


def test_results_json_and_the_page_name_the_files_with_their_sha256(stand_in_parts, user_rig, tmp_path):
    """A run of one (stand-in) part with --rig-assumptions: its check was computed from the user's file (and fails
    against the default rig's number, as any rig check would: nothing is special-cased); results.json holds
    "inputs" with the path and sha256 of both files (the user's flagged not default), compare.read_records still
    reads it, parts.json records the part's inputs, and index.html says near the top "rig assumptions: <path>
    (user-supplied, sha256 ...)" and, for the tank test, that it is the repository's default."""
    out = tmp_path / "out"
    assert validation_main.main(["rig", "--rig-assumptions", str(user_rig), "--out", str(out)]) == 0
    data = json.loads((out / "results.json").read_text())
    (check,) = read_records(out)
    assert check["value"] == pytest.approx(USER_SPAN) and check["status"] == "fail"
    sha = hashlib.sha256(user_rig.read_bytes()).hexdigest()
    rig_record, tank_record = data["inputs"]["rig_assumptions"], data["inputs"]["tank_test"]
    assert (rig_record["path"], rig_record["sha256"], rig_record["default"]) == (str(user_rig.resolve()), sha, False)
    assert tank_record["path"] == str(tank_data.TANK_TEST_FILE.resolve()) and tank_record["default"] is True
    assert tank_record["sha256"] == hashlib.sha256(tank_data.TANK_TEST_FILE.read_bytes()).hexdigest()
    (part,) = json.loads((out / "parts.json").read_text())["parts"]
    assert part["inputs"] == data["inputs"]
    page = (out / "index.html").read_text()
    line = f"rig assumptions: {user_rig.resolve()} (user-supplied, sha256 {sha})"
    assert line in page and page.index(line) < page.index('<h2 id="summary">')
    # the repository's files by their place in it (portable; results.json keeps the absolute path)
    assert "tank test: tank_data/tank_test.toml (the repository&#x27;s default, sha256 " in page


def test_the_page_says_when_the_default_is_used_and_warns_when_parts_used_different_files(stand_in_parts, user_rig,
                                                                                        tmp_path):
    """A run on the repository's files says so on the page; a later run of another part on a user's file merged into
    the same folder names the user's file at the top and warns that the page's parts ran on different files."""
    out = tmp_path / "out"
    assert validation_main.main(["linear", "--out", str(out)]) == 0
    page = (out / "index.html").read_text()
    assert "rig assumptions: tank_data/rig_assumptions.toml (the repository&#x27;s default" in page
    assert "ran on different input files" not in page
    assert validation_main.main(["rig", "--rig-assumptions", str(user_rig), "--out", str(out)]) in (0, 3)
    page = (out / "index.html").read_text()
    assert f"rig assumptions: {user_rig.resolve()} (user-supplied" in page
    assert "The parts of this page ran on different input files: linear: rig assumptions" in page


def test_the_cached_rig_trims_are_kept_per_selected_file(user_rig, monkeypatch):
    """validation.linear caches rig trims (lru_cache); the cache is keyed on the selected files' paths and sha256
    (tank_data.inputs_key), so a trim computed on the repository's rig is not returned for the user's. The trim
    itself is replaced by the fin span it would be computed with (an otherwise unused speed, 8.123 m/s)."""
    monkeypatch.setattr(linear, "rig_trim_point", lambda speed, cone, contact: load_rig_assumptions().fin_span)
    try:
        assert linear.cached_rig_trim(8.123, 40.0, "upper") == pytest.approx(DEFAULT_SPAN)
        with tank_data.selected_files(rig_assumptions=user_rig):
            assert linear.cached_rig_trim(8.123, 40.0, "upper") == pytest.approx(USER_SPAN)
        assert linear.cached_rig_trim(8.123, 40.0, "upper") == pytest.approx(DEFAULT_SPAN)
    finally:
        linear._cached_rig_trim.cache_clear()   # the fin-span stand-ins must not stay in the process-wide cache


def test_a_user_file_may_mark_measured_values_and_the_rig_note_names_it(tmp_path):
    """A user's file (status = "USER") may start a reason with MEASURED (measured by the user, not the paper's);
    the rig checks' note then names the file and the measured entries. The repository's status ("ASSUMED")
    refuses MEASURED, naming the field."""
    assumed = '[assumed.fin_span]\nvalue = 20.0\nunit = "mm"\nreason = "ASSUMED (issue 5'
    measured = '[assumed.fin_span]\nvalue = 25.0\nunit = "mm"\nreason = "MEASURED by the user on the model (issue 5'
    user = _copy(tmp_path, "user.toml", [('status = "ASSUMED"', 'status = "USER"'), (assumed, measured)])
    assumptions = load_rig_assumptions(user)
    assert assumptions.measured_names() == ["fin_span"] and assumptions.entries["fin_span"].measured
    note = rig.assumptions_summary(assumptions, load_tank_test())
    assert note.startswith(f"user-supplied rig ({user}; measured by the user: fin_span;") and "fins 2 x 25 x" in note
    assert rig.assumptions_summary(load_rig_assumptions(), load_tank_test()).startswith(
        "ASSUMED rig (tank_data/rig_assumptions.toml): L = 1.2 m")
    refused = _copy(tmp_path, "refused.toml", [(assumed, measured)])
    with pytest.raises(tank_data.TankDataError, match="assumed.fin_span.reason: must start with 'ASSUMED' with "
                                                      "status = 'ASSUMED'"):
        load_rig_assumptions(refused)


def test_notes_name_a_repository_variant_as_such_and_a_users_tank_values_by_their_file(tmp_path):
    """A review found a repository file (then tank_data/rig_assumptions_in_domain.toml) called "user-supplied ... measured
    by the user: none", and a user's tank file's H and Q_in tagged "[P] section 2". Now the variant is named as the
    repository's, not the default, and tank values from another file name that file, not the paper."""
    from validation.tank_data import load_rig_assumptions, load_tank_test

    variant = load_rig_assumptions(tank_data.TANK_DATA_DIR / "rig_assumptions_balanced_120mm.toml")
    note = rig.assumptions_summary(variant, load_tank_test())
    assert note.startswith("ASSUMED rig variant of the repository (tank_data/rig_assumptions_balanced_120mm.toml")
    assert "user" not in note and "[P] section 2" in note
    text = tank_data.TANK_TEST_FILE.read_text(encoding="utf-8")
    user_tank = tmp_path / "my_tank.toml"
    user_tank.write_text(text, encoding="utf-8")
    note = rig.assumptions_summary(load_rig_assumptions(), load_tank_test(user_tank))
    assert f"(tank file {user_tank})" in note and "[P] section 2" not in note


def test_a_shipped_variant_is_named_as_such_on_the_console_and_the_page():
    """A review found a shipped variant (then tank_data/rig_assumptions_in_domain.toml) printed as "user-supplied": the input records now
    carry "repository" (a file in tank_data/), and input_line names such a file "a variant in tank_data/, not the
    default"; a file elsewhere stays "user-supplied", the default file "the repository's default"."""
    from validation import report

    variant = tank_data.TANK_DATA_DIR / "rig_assumptions_balanced_120mm.toml"
    with tank_data.selected_files(rig_assumptions=variant):
        record = tank_data.input_files()["rig_assumptions"]
    assert record["repository"] and not record["default"]
    assert "(a variant in tank_data/, not the default, sha256" in report.input_line(record)
    default = tank_data.input_files()["rig_assumptions"]
    assert "(the repository's default, sha256" in report.input_line(default)
    assert "(user-supplied, sha256" in report.input_line({**default, "default": False, "repository": False})
