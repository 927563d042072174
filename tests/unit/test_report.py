"""Unit tests of validation.report (the HTML report) and of the report steps of ``python -m validation``.

The parts here are TEST DOUBLES (``fake_part``, ``broken_part``): they return made-up checks with
made-up references ("fake source"), so that the report's bookkeeping can be checked without any
physics. The real ``tables`` part is exercised in tests/integration/test_report_html.py.
"""

from __future__ import annotations

import html
import json
import re
from datetime import datetime, timezone
from html.parser import HTMLParser

import matplotlib.pyplot as plt
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from supercav_fmu.checks import ParameterError
from validation import __main__ as cli
from validation import fmu_step, report
from validation.results import Check, compare, merge_results, read_results

FIXED_ENVIRONMENT = {"date (UTC)": "2026-01-01 00:00:00", "numpy": "test"}



@pytest.fixture(autouse=True)
def documented_test_doubles(document_disagreement):
    """The test doubles' tagged failures are documented disagreements (conftest.document_disagreement)."""
    for check_id in ("fake/known", "known/1"):
        document_disagreement(check_id)


# ------------------------------------------------------------------------------------------------
# test doubles
# ------------------------------------------------------------------------------------------------

def fake_part(out_dir):
    """Test double of a part: one pass, one fail, one known non-reproduction, one calibrated check,
    and one registered figure."""
    figure, axis = plt.subplots()
    axis.plot([0, 1], [0, 1])
    report.register_figure(out_dir, "fake", "line", figure=figure, caption="a <line> & nothing else",
                           compared_with="fake reference", tolerance="± 1 m", source="fake source, Table 0")
    plt.close(figure)
    return [
        compare("fake/pass", 1.0, 1.0, "m", 0.1, "fake source"),
        compare("fake/fail", 2.0, 1.0, "m", 0.1, "fake source"),
        compare("fake/known", 3.0, 1.0, "m", 0.1, "fake source", note=report.tagged_note("not reproduced", "why")),
        compare("fake/fitted", 1.0, 1.0, "Hz", 0.01, "fake source", "relative",
                note=report.tagged_note("calibrated", "fitted on fake/fitted")),
    ]


def broken_part(out_dir):
    """Test double of a part that raises."""
    raise RuntimeError("fake failure <in> the part")


class _PageParser(HTMLParser):
    """Collects img sources, hrefs, ids and the table rows of a page."""

    def __init__(self):
        super().__init__()
        self.images, self.links, self.ids, self.rows, self._row = [], [], [], [], None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if "id" in attrs:
            self.ids.append(attrs["id"])
        if tag == "img":
            self.images.append(attrs["src"])
        if tag == "a":
            self.links.append(attrs["href"])
        if tag == "tr":
            self._row = []
        if tag == "td" and self._row is not None:
            self._row.append("")

    def handle_endtag(self, tag):
        if tag == "tr" and self._row is not None:
            self.rows.append(self._row)
            self._row = None

    def handle_data(self, data):
        if self._row:
            self._row[-1] += data


def _parse(path):
    parser = _PageParser()
    parser.feed(path.read_text(encoding="utf-8"))
    return parser


@pytest.fixture
def fake_run(tmp_path, monkeypatch):
    """``python -m validation --skip-fmu`` with the two test-double parts; returns (exit code, dir)."""
    monkeypatch.setattr(cli, "PART_TARGETS", {"fake": fake_part, "broken": broken_part,
                                               "missing": "validation.no_such_module_for_test:run"})
    monkeypatch.setattr(cli, "FIGURE_TARGETS", {})
    code = cli.main(["--out", str(tmp_path), "--skip-fmu"])
    return code, tmp_path


# ------------------------------------------------------------------------------------------------
# classification and formatting
# ------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("record, expected", [
    ({"status": "pass", "note": ""}, report.OUTCOME_PASS),
    ({"status": "fail", "note": ""}, report.OUTCOME_FAIL),
    ({"id": "table3/psi/150", "status": "fail", "note": "[not reproduced] documented"}, report.OUTCOME_NOT_REPRODUCED),
    ({"id": "table3/psi/150", "status": "fail", "note": "[Not-Reproduced] documented"},
     report.OUTCOME_NOT_REPRODUCED),
    ({"id": "tank/ricochet_frequency", "status": "xfail"}, report.OUTCOME_NOT_REPRODUCED),
    ({"id": "tank/cavity/below_free_surface/120", "status": "not-reproduced"}, report.OUTCOME_NOT_REPRODUCED),
    ({"id": "table3/psi/40", "status": "fail", "note": "[not reproduced] not a documented one"}, report.OUTCOME_FAIL),
    ({"status": "fail", "note": "[not reproduced] without an id"}, report.OUTCOME_FAIL),
    ({"status": "pass", "note": "[not reproduced] but it passes"}, report.OUTCOME_PASS),
    ({"status": "garbage"}, report.OUTCOME_FAIL),
    ({}, report.OUTCOME_FAIL),
])
def test_check_outcome(record, expected):
    assert report.check_outcome(record) == expected


@pytest.mark.parametrize("note, expected", [
    ("[calibrated] leakage constant fitted on section 5", "calibrated"),
    ("[predicted] nothing fitted", "predicted"),
    ("[verification] linear model against finite differences of the nonlinear one", "verification"),
    ("[Verification] fitted? no: the tag wins", "verification"),
    ("gamma calibrated on Q_in = 72.125 l/s", "calibrated"),
    ("rig parameters fitted on the tank frequency", "calibrated"),
    ("not calibrated: pure prediction", "predicted"),
    ("uncalibrated", "predicted"),
    # an untagged basis word after another tag: "nothing calibrated" denies a calibration (the Table 3
    # not-reproduced notes were labelled "calibrated" until 2026-12-12)
    ("[not reproduced] measured 0.364 deg (nothing calibrated on Table 3)", "predicted"),
    ("no parameter was calibrated on it", "predicted"),
    ("no rig parameter was calibrated on the frequency", "predicted"),
    ("nothing of the rig was calibrated on the 4.6 Hz", "predicted"),
    ("frequency predicted from the rig assumptions", "predicted"),
    # "nothing fitted" denies a fit too (the tank sigma checks of the 40 and 60 deg cones, whose notes go on to name
    # the k_tv fit on the disk, read "calibrated" until a review of 2026-12-13)
    ("[not reproduced] nothing fitted on this cavitator; k_tv fitted on the disk", "predicted"),
    ("disk: eq. (13) c_x0 = 0.8275, no friction", ""),
    ("", ""),
])
def test_basis_label(note, expected):
    assert report.basis_label(note) == expected


def test_tagged_note_round_trip_and_unknown_tag():
    for tag in report.NOTE_TAGS:
        assert report.note_tag(report.tagged_note(tag, "text")) == tag
    with pytest.raises(ParameterError, match=r"tagged_note: tag = 'fitted'"):
        report.tagged_note("fitted")


def test_formatting():
    assert report.format_tolerance(0.01, "relative", "kN") == "± 1 % of |reference|"
    assert report.format_tolerance(0.05, "absolute", "mm") == "± 0.05 mm"
    assert report.format_tolerance(None, "absolute", "mm") == "n/a"
    assert report.format_number(None) == "n/a"
    assert report.format_number(float("nan")) == "n/a"
    assert report.format_number(24.34567891) == "24.3457"
    assert report.format_deviation(101.0, 100.0) == "+1 (+1 %)"
    assert report.format_deviation(None, 100.0) == "n/a"
    assert report.format_deviation(0.5, 0.0) == "+0.5"


@settings(max_examples=50, deadline=None)
@given(st.lists(st.sampled_from(["pass", "fail", "xfail", "other"]), max_size=30))
def test_counts_add_up(statuses):
    counts = report.count_outcomes({"id": "table3/psi/150", "status": status} for status in statuses)
    assert counts["total"] == len(statuses)
    assert counts[report.OUTCOME_PASS] == statuses.count("pass")
    assert counts[report.OUTCOME_NOT_REPRODUCED] == statuses.count("xfail")


# ------------------------------------------------------------------------------------------------
# figure registry and part log
# ------------------------------------------------------------------------------------------------

def test_register_figure_writes_png_and_manifest(tmp_path):
    figure, axis = plt.subplots()
    axis.plot([0, 1])
    record = report.register_figure(tmp_path, "fake", "one", figure=figure, caption="c", compared_with="w",
                                    tolerance="t", source="s")
    plt.close(figure)
    assert record.file == "figures/fake_one.png"
    assert report.is_png(tmp_path / record.file)
    # registering again replaces, not duplicates
    report.register_figure(tmp_path, "fake", "one", caption="c2", compared_with="", tolerance="", source="")
    manifest = report.read_figure_manifest(tmp_path)
    assert [f.caption for f in manifest] == ["c2"]


@pytest.mark.parametrize("kwargs, message", [
    ({"part": "bad part"}, r"register_figure: part = 'bad part'"),
    ({"name": "../escape"}, r"register_figure: name = '../escape'"),
    ({"caption": "  "}, r"register_figure: caption = '  '"),
    ({}, r"register_figure: figure file = .* is missing or not a PNG"),
])
def test_register_figure_errors(tmp_path, kwargs, message):
    arguments = {"part": "fake", "name": "absent", "caption": "c", "compared_with": "", "tolerance": "",
                 "source": ""} | kwargs
    part, name = arguments.pop("part"), arguments.pop("name")
    with pytest.raises(ParameterError, match=message):
        report.register_figure(tmp_path, part, name, **arguments)


def test_a_file_that_is_not_a_png_is_refused(tmp_path):
    path = report.figure_path(tmp_path, "fake", "text")
    path.parent.mkdir(parents=True)
    path.write_text("not a png")
    assert not report.is_png(path)
    with pytest.raises(ParameterError, match="not a PNG"):
        report.register_figure(tmp_path, "fake", "text", caption="c", compared_with="", tolerance="", source="")


def test_unregistered_png_is_attributed_by_prefix_and_flagged(tmp_path):
    figure, _ = plt.subplots()
    figure.savefig(tmp_path / "vehicle_fig9.png")
    figure.savefig(tmp_path / "stray.png")
    plt.close(figure)
    figures = {f.file: f for f in report.collect_figures(tmp_path, ["vehicle"])}
    assert figures["vehicle_fig9.png"].part == "vehicle"
    assert not figures["vehicle_fig9.png"].registered
    assert figures["stray.png"].part == "unattributed"


def test_part_outcome_log_replaces_by_name(tmp_path):
    report.record_part_outcome(tmp_path, report.PartOutcome("a", report.PART_ERROR, 1.0, (), "boom"))
    report.record_part_outcome(tmp_path, report.PartOutcome("b", report.PART_MISSING))
    report.record_part_outcome(tmp_path, report.PartOutcome("a", report.PART_RAN, 2.0, ("a/1",)))
    outcomes = report.read_part_outcomes(tmp_path)
    assert [(o.name, o.status, o.check_ids) for o in outcomes] == [("a", "ran", ("a/1",)),
                                                                   ("b", "not implemented", ())]
    with pytest.raises(ParameterError, match="PartOutcome: status = 'done'"):
        report.PartOutcome("c", "done")


def test_verification_basis_is_shown_in_the_basis_column():
    # reference: docs/report.md, tag [verification] -> basis "verification" (class, title, text of the cell)
    record = {"id": "fake/verified", "value": 1.0, "reference": 1.0, "unit": "1", "tolerance": 0.01,
              "tolerance_kind": "relative", "source": "fake source", "status": "pass",
              "note": report.tagged_note("verification", "linear against nonlinear")}
    parser = _PageParser()
    parser.feed(report._check_rows([record], {"fake/verified": "check-fake-verified"}))
    assert parser.rows[-1][7] == "verification"
    assert re.search(r'<td class="verification" title="numerical verification[^"]*">verification</td>',
                     report._check_rows([record], {"fake/verified": "a"}))


# ------------------------------------------------------------------------------------------------
# the page, from a run of test-double parts
# ------------------------------------------------------------------------------------------------

def test_run_with_a_broken_part_writes_the_page_and_exits_nonzero(fake_run):
    code, out_dir = fake_run
    assert code == 1  # the broken part raised
    assert [r["id"] for r in read_results(out_dir)] == ["fake/pass", "fake/fail", "fake/known", "fake/fitted"]
    statuses = {o.name: o.status for o in report.read_part_outcomes(out_dir)}
    assert statuses == {"fake": "ran", "broken": "error", "missing": "not implemented"}
    page = (out_dir / report.REPORT_FILE).read_text(encoding="utf-8")
    assert "RuntimeError: fake failure &lt;in&gt; the part" in page  # the traceback, escaped
    assert "<in>" not in page


def test_page_summary_rows_and_labels(fake_run):
    _, out_dir = fake_run
    parsed = _parse(out_dir / report.REPORT_FILE)
    text = (out_dir / report.REPORT_FILE).read_text(encoding="utf-8")
    assert re.search(r"<th>checks</th><td>4</td>", text)
    assert re.search(r"<th>passed</th><td class=\"pass\">2</td>", text)
    assert re.search(r"<th>failed</th><td class=\"fail\">1</td>", text)
    assert re.search(r"not reproduced \(known, documented; status \"fail\" in results.json, where \"outcome\" "
                     r"says \"not reproduced\"\)</th><td class=\"not-reproduced\">1</td>", text)
    check_rows = {row[0]: row for row in parsed.rows if len(row) == 10}
    assert set(check_rows) == {"fake/pass", "fake/fail", "fake/known", "fake/fitted"}
    assert check_rows["fake/fail"][6] == "fail"
    assert check_rows["fake/known"][6] == "not reproduced"
    assert check_rows["fake/fitted"][7] == "calibrated"
    assert check_rows["fake/fitted"][5] == "± 1 % of |reference|"
    assert check_rows["fake/pass"][8] == "fake source"
    # the summary's list of checks that did not pass gives each one's numbers, not only its id
    assert "fake/fail</code></a>: fail <span class=\"muted\">(computed 2 m, reference 1 m ± 0.1 m; deviation " \
           "+1 (+100 %))</span>" in html.unescape(text)
    assert "fake/known</code></a>: not reproduced <span class=\"muted\">(computed 3 m, reference 1 m" in html.unescape(text)


def test_problem_summary_without_a_tolerance_comparison_gives_the_note():
    """A check without a value, or a yes/no check (tolerance 0), is summarised by its note, tag removed, cut
    at SUMMARY_NOTE_LENGTH characters with an ellipsis."""
    missing = {"id": "fake/known", "value": None, "reference": 1.0, "unit": "m", "tolerance": 0.1,
               "note": "[not reproduced] the part raised"}
    assert report.problem_summary(missing) == "the part raised"
    yes_no = {"id": "y", "value": 0.0, "reference": 1.0, "unit": "1", "tolerance": 0.0, "note": "[predicted] " + "w" * 300}
    summary = report.problem_summary(yes_no)
    assert len(summary) == report.SUMMARY_NOTE_LENGTH and summary == "w" * (report.SUMMARY_NOTE_LENGTH - 1) + "…"
    assert report.problem_summary({"id": "z", "value": 0.0, "reference": 1.0, "tolerance": 0.0}) == "see its row"


def test_page_links_resolve_and_figures_are_pngs(fake_run):
    _, out_dir = fake_run
    parsed = _parse(out_dir / report.REPORT_FILE)
    assert parsed.images == ["figures/fake_line.png"]
    for target in parsed.links:
        if target.startswith("#"):
            assert target[1:] in parsed.ids, target
        else:
            assert (out_dir / target).is_file(), target
    text = (out_dir / report.REPORT_FILE).read_text(encoding="utf-8")
    assert "a &lt;line&gt; &amp; nothing else" in text
    assert "fake source, Table 0" in text and "± 1 m" in text
    assert "docs/architecture.md" in parsed.links


def test_a_registered_figure_whose_file_vanished_is_flagged_not_linked(tmp_path):
    figure, _ = plt.subplots()
    report.register_figure(tmp_path, "fake", "gone", figure=figure, caption="c", compared_with="", tolerance="",
                           source="")
    plt.close(figure)
    (tmp_path / "figures" / "fake_gone.png").unlink()
    page = report.write_report(tmp_path, environment=FIXED_ENVIRONMENT).read_text(encoding="utf-8")
    assert "Figure missing or not a PNG" in page
    assert "<img" not in page


def test_checks_without_a_part_log_are_shown_under_other(tmp_path):
    merge_results(tmp_path, [compare("orphan/1", 1.0, 1.0, "1", 0.1, "s")])
    page = report.write_report(tmp_path, environment=FIXED_ENVIRONMENT).read_text(encoding="utf-8")
    assert 'id="part-other"' in page and "orphan/1" in page


def test_null_values_are_shown_as_not_available(tmp_path):
    merge_results(tmp_path, [Check("nan/1", float("nan"), 416.0, "m", 0.1, "section 8", "fail", "relative")])
    page = report.write_report(tmp_path, environment=FIXED_ENVIRONMENT).read_text(encoding="utf-8")
    assert '<td class="num">n/a</td>' in page


@settings(max_examples=30, deadline=None)
@given(st.text(min_size=1, max_size=40), st.text(max_size=60))
def test_any_id_and_note_is_escaped(check_id, note):
    record = {"id": check_id, "value": 1.0, "reference": 1.0, "unit": "m", "tolerance": 0.1,
              "tolerance_kind": "absolute", "source": "s", "status": "pass", "note": note}
    page = report.render_html(".", [record], [], [], FIXED_ENVIRONMENT, [])
    parser = _PageParser()
    parser.feed(page)
    rows = [row for row in parser.rows if len(row) == 10]
    assert len(rows) == 1
    assert rows[0][0] == check_id and rows[0][9] == note


# ------------------------------------------------------------------------------------------------
# environment, documents, FMU step
# ------------------------------------------------------------------------------------------------

def test_environment_lists_the_packages_git_and_date():
    info = report.environment_info(now=datetime(2026, 1, 2, 3, 4, 5, tzinfo=timezone.utc))
    assert info["date (UTC)"] == "2026-01-02 03:04:05"
    for name in ("numpy", "scipy", "control", "fmpy", "pythonfmu"):
        assert info[name] != "not installed", name
    assert info["git commit"]
    assert report.package_version("no-such-distribution-for-test") == "not installed"


def test_documents_are_copied_with_their_titles(tmp_path):
    repo = tmp_path / "repo"
    (repo / "docs").mkdir(parents=True)
    (repo / "docs" / "physics-x.md").write_text("intro\n# Physics of x\n")
    (repo / "tank_data").mkdir()
    (repo / "tank_data" / "README.md").write_text("# Tank data\n")
    links = report.copy_documents(tmp_path / "out", repo)
    assert [(d.title, d.file) for d in links] == [("Physics of x", "docs/physics-x.md"),
                                                   ("Tank data", "docs/tank_data-README.md")]
    assert (tmp_path / "out" / "docs" / "tank_data-README.md").is_file()
    assert report.copy_documents(tmp_path / "out2", tmp_path / "nowhere") == []


def test_referenced_files_skips_anchors_and_urls():
    page = '<a href="#x"></a><img src="figures/a.png"><a href="https://example.org/x">'
    assert report.referenced_files(page) == ["figures/a.png"]


def test_fmu_step_path_matches_the_builder():
    from supercav_fmu.fmu_build import FMU_NAME

    assert fmu_step.FMU_FILE == f"{FMU_NAME}.fmu"


def test_fmu_build_failure_is_reported_and_the_parts_still_run(tmp_path, monkeypatch):
    def failing_build(out_dir, timeout=300.0):
        raise RuntimeError("fake build failure")

    monkeypatch.setattr(fmu_step, "build_fmu", failing_build)
    monkeypatch.setattr(cli, "PART_TARGETS", {"fake": fake_part})
    monkeypatch.setattr(cli, "FIGURE_TARGETS", {})
    assert cli.main(["--out", str(tmp_path)]) == 1
    outcomes = {o.name: o for o in report.read_part_outcomes(tmp_path)}
    assert outcomes["fmu"].status == "error" and "fake build failure" in outcomes["fmu"].error
    assert outcomes["fake"].status == "ran"
    page = (tmp_path / report.REPORT_FILE).read_text(encoding="utf-8")
    assert "fake build failure" in page


def test_a_figure_step_that_raises_keeps_the_checks(tmp_path, monkeypatch):
    def broken_figures(out_dir):
        raise ValueError("fake plotting failure")

    monkeypatch.setattr(cli, "PART_TARGETS", {"fake": fake_part})
    monkeypatch.setattr(cli, "FIGURE_TARGETS", {"fake": broken_figures})
    assert cli.main(["--out", str(tmp_path), "--skip-fmu"]) == 1
    outcome = report.read_part_outcomes(tmp_path)[0]
    assert outcome.status == "error" and "fake plotting failure" in outcome.error
    assert len(outcome.check_ids) == 4
    assert json.loads((tmp_path / "results.json").read_text())["checks"]


def test_single_part_run_keeps_results_and_updates_the_page(tmp_path, monkeypatch):
    monkeypatch.setattr(cli, "PART_TARGETS", {"fake": fake_part, "other": fake_part})
    monkeypatch.setattr(cli, "FIGURE_TARGETS", {})
    assert cli.main(["--out", str(tmp_path), "fake"]) == 0
    assert not (tmp_path / fmu_step.FMU_FILE).exists()  # one part: no FMU build
    assert (tmp_path / report.REPORT_FILE).is_file()
    assert [o.name for o in report.read_part_outcomes(tmp_path)] == ["fake"]
    assert html.escape("fake/fail") in (tmp_path / report.REPORT_FILE).read_text(encoding="utf-8")


def test_a_full_run_starts_from_a_clean_folder_but_keeps_other_files(tmp_path, monkeypatch):
    merge_results(tmp_path, [compare("stale/1", 1.0, 1.0, "1", 0.1, "s")])
    report.record_part_outcome(tmp_path, report.PartOutcome("stale", report.PART_RAN, 1.0, ("stale/1",)))
    figure, _ = plt.subplots()
    report.register_figure(tmp_path, "stale", "old", figure=figure, caption="c", compared_with="", tolerance="",
                           source="")
    plt.close(figure)
    (tmp_path / "notes.txt").write_text("the user's file")
    monkeypatch.setattr(cli, "PART_TARGETS", {"fake": fake_part})
    monkeypatch.setattr(cli, "FIGURE_TARGETS", {})
    assert cli.main(["--out", str(tmp_path), "--skip-fmu"]) == 0
    assert "stale/1" not in {r["id"] for r in read_results(tmp_path)}
    assert [o.name for o in report.read_part_outcomes(tmp_path)] == ["fake"]
    assert not (tmp_path / "figures" / "stale_old.png").exists()
    assert (tmp_path / "notes.txt").read_text() == "the user's file"
    page = (tmp_path / report.REPORT_FILE).read_text(encoding="utf-8")
    # nor compared with: the stale log lacks the part "fake", so it is not a complete run of these parts
    assert "stale" not in page and 'id="changes"' not in page


def test_the_page_lists_the_checks_changed_since_the_previous_full_run(tmp_path, monkeypatch, capsys):
    """A full run keeps the previous results.json as previous_results.json (report.clear_previous_run) and the
    page and the console list what differs by check id (validation.compare: values compared exactly). Two
    runs of the same part: none differs; then a part whose check got worse and one new check."""
    monkeypatch.setattr(cli, "PART_TARGETS", {"fake": fake_part})
    monkeypatch.setattr(cli, "FIGURE_TARGETS", {})
    assert cli.main(["--out", str(tmp_path), "--skip-fmu"]) == 0
    page = (tmp_path / report.REPORT_FILE).read_text(encoding="utf-8")
    assert 'id="changes"' not in page and not (tmp_path / report.PREVIOUS_RESULTS_FILE).exists()
    capsys.readouterr()
    assert cli.main(["--out", str(tmp_path), "--skip-fmu"]) == 0
    assert "<p>No check changed.</p>" in (tmp_path / report.REPORT_FILE).read_text(encoding="utf-8")
    assert ("validation: against the previous full run: 4 checks in the new run; 0 differ"
            in capsys.readouterr().out)

    def changed_part(out_dir):
        checks = fake_part(out_dir)
        return [compare("fake/pass", 1.5, 1.0, "m", 0.1, "fake source"), *checks[1:],
                compare("fake/new", 1.0, 1.0, "m", 0.1, "fake source")]

    monkeypatch.setattr(cli, "PART_TARGETS", {"fake": changed_part})
    assert cli.main(["--out", str(tmp_path), "--skip-fmu"]) == 0
    parser = _parse(tmp_path / report.REPORT_FILE)
    assert "changes" in parser.ids and report.PREVIOUS_RESULTS_FILE in parser.links
    rows = [row for row in parser.rows if row and row[0] in ("fake/pass", "fake/new")][:2]
    assert rows == [["fake/pass", "worse", "1", "1.5", "+50.000%", "pass → fail", ""],
                    ["fake/new", "added", "n/a", "1", "", "- → pass", ""]]
    out = capsys.readouterr().out
    assert "validation: since the previous run: WORSE    fake/pass: 1 -> 1.5 (+50.000%); pass -> fail" in out
    assert "2 differ: 1 worse, 0 better, 0 changed, 1 added, 0 removed" in out


def test_strict_exits_3_on_a_failed_check_and_1_on_a_part_error(tmp_path, monkeypatch):
    """``--strict`` (validation/__main__.py): exit 3 when a check of the run failed (fake_part has one), 0 when
    the only non-passing check is a documented 'not reproduced', 1 when a part raised (the error wins)."""
    monkeypatch.setattr(cli, "FIGURE_TARGETS", {})
    monkeypatch.setattr(cli, "PART_TARGETS", {"fake": fake_part})
    assert cli.main(["--out", str(tmp_path / "a"), "--skip-fmu"]) == 0
    assert cli.main(["--out", str(tmp_path / "a"), "--skip-fmu", "--strict"]) == cli.STRICT_FAILURE_EXIT == 3
    monkeypatch.setattr(cli, "PART_TARGETS", {"known": lambda out: [
        compare("known/1", 3.0, 1.0, "m", 0.1, "s", note=report.tagged_note("not reproduced", "why"))]})
    assert cli.main(["--out", str(tmp_path / "b"), "--skip-fmu", "--strict"]) == 0
    monkeypatch.setattr(cli, "PART_TARGETS", {"fake": fake_part, "broken": broken_part})
    assert cli.main(["--out", str(tmp_path / "c"), "--skip-fmu", "--strict"]) == 1


def test_an_interrupted_run_does_not_replace_the_previous_complete_results(tmp_path, monkeypatch):
    """Review of 2026-12-13: a full run interrupted after some parts left a partial results.json, which the next
    full run copied over previous_results.json, losing the last complete run (its other parts then read as
    'added'). Reference: previous_results.json is replaced only by the results of a run whose part log holds
    every part (report.completed_parts); exact (the file's check ids)."""
    monkeypatch.setattr(cli, "FIGURE_TARGETS", {})
    monkeypatch.setattr(cli, "PART_TARGETS", {"fake": fake_part, "second": lambda out: [
        compare("second/one", 1.0, 1.0, "m", 0.1, "s")]})
    assert cli.main(["--out", str(tmp_path), "--skip-fmu"]) == 0  # complete: fake and second
    report.clear_previous_run(tmp_path, cli.PART_TARGETS)  # the start of the next full run ...
    merge_results(tmp_path, [compare("fake/pass", 1.0, 1.0, "m", 0.1, "s")])  # ... interrupted after "fake"
    report.record_part_outcome(tmp_path, report.PartOutcome("fake", report.PART_RAN, 0.1, ("fake/pass",)))
    complete = {r["id"] for r in json.loads((tmp_path / report.PREVIOUS_RESULTS_FILE).read_text())["checks"]}
    assert "second/one" in complete
    report.clear_previous_run(tmp_path, cli.PART_TARGETS)  # the run after the interrupted one
    kept = {r["id"] for r in json.loads((tmp_path / report.PREVIOUS_RESULTS_FILE).read_text())["checks"]}
    assert kept == complete


def test_an_unreadable_previous_results_file_leaves_the_page_without_the_comparison(tmp_path, capsys):
    (tmp_path / report.PREVIOUS_RESULTS_FILE).write_text("{broken", encoding="utf-8")
    assert report.read_previous_results(tmp_path) is None
    assert "no comparison with the previous run" in capsys.readouterr().err
    page = report.write_report(tmp_path, environment=FIXED_ENVIRONMENT).read_text(encoding="utf-8")
    assert 'id="changes"' not in page


def test_an_out_that_is_a_file_is_a_usage_error(tmp_path, capsys):
    # reference: argparse's usage error (exit 2) naming --out; it was mkdir's FileExistsError traceback
    target = tmp_path / "a_file"
    target.write_text("")
    with pytest.raises(SystemExit) as raised:
        cli.main(["tables", "--out", str(target)])
    assert raised.value.code == 2
    assert f"--out {target}: cannot make the output directory ([Errno 17] File exists" in capsys.readouterr().err
