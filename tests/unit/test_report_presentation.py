"""Unit tests of what ``python -m validation`` and its page say about the checks (new-user review of
2026-12-12): the same three outcomes in every count, which run each part of a merged page comes from, and
how threshold, yes/no and tables checks are shown.

The parts are TEST DOUBLES with made-up checks ("fake source"); no physics is run.
"""

from __future__ import annotations

import html
import re

import pytest

from validation import __main__ as cli
from validation import report, tables, vehicle
from validation.results import Check, compare


@pytest.fixture(autouse=True)
def documented_test_doubles(document_disagreement):
    """The test doubles' tagged failures are documented disagreements (conftest.document_disagreement)."""
    for check_id in ("three/known",):
        document_disagreement(check_id)


def three_outcomes(out_dir):
    """Test double of a part: two passes, one failure, one documented non-reproduction."""
    return [compare("three/pass", 1.0, 1.0, "m", 0.1, "fake source"),
            compare("three/pass2", 2.0, 2.0, "m", 0.1, "fake source"),
            compare("three/fail", 2.0, 1.0, "m", 0.1, "fake source"),
            compare("three/known", 3.0, 1.0, "m", 0.1, "fake source",
                    note=report.tagged_note("not reproduced", "documented"))]


def one_pass(out_dir):
    """Test double of a second part: one pass."""
    return [compare("single/pass", 1.0, 1.0, "m", 0.1, "fake source")]


@pytest.fixture
def fake_parts(monkeypatch):
    monkeypatch.setattr(cli, "PART_TARGETS", {"three": three_outcomes, "single": one_pass})
    monkeypatch.setattr(cli, "FIGURE_TARGETS", {})


def _console_lines(capsys):
    return capsys.readouterr().out.splitlines()


# ------------------------------------------------------------------------------------------------
# finding 1: every count in the words of the page
# ------------------------------------------------------------------------------------------------

def test_part_line_and_final_line_use_the_three_outcomes_of_the_page(tmp_path, fake_parts, capsys):
    # the part line said "4 checks, 2 passed, 2 failed" (a not-reproduced check counted as failed)
    assert cli.main(["--out", str(tmp_path), "--skip-fmu"]) == 0
    lines = _console_lines(capsys)
    part_line = next(line for line in lines if line.startswith("[three] 4 checks"))
    assert "4 checks, 2 passed, 1 failed, 1 not reproduced" in part_line
    final = lines[-1]
    assert final.startswith("validation: 5 checks, 3 passed, 1 failed, 1 not reproduced (the page shows the same)")
    page = (tmp_path / report.REPORT_FILE).read_text(encoding="utf-8")
    assert "<p>4 checks, 2 passed, 1 failed, 1 not reproduced, " in page  # the part's section: the same words
    # the failure lines name the outcome and give the page's numbers
    assert any(line.startswith("[three]   NOT REPRODUCED three/known: computed 3 m, reference 1 m") for line in lines)
    assert any(line.startswith("[three]   FAIL three/fail: computed 2 m") for line in lines)


# ------------------------------------------------------------------------------------------------
# finding 2: a run of one part into a folder with earlier results
# ------------------------------------------------------------------------------------------------

def test_one_part_run_says_what_the_page_holds_and_where_each_part_comes_from(tmp_path, fake_parts, capsys):
    assert cli.main(["--out", str(tmp_path), "--skip-fmu"]) == 0
    capsys.readouterr()
    assert cli.main(["--out", str(tmp_path), "single"]) == 0
    final = _console_lines(capsys)[-1]
    outcomes = {o.name: o for o in report.read_part_outcomes(tmp_path)}
    assert outcomes["single"].run_started > outcomes["three"].run_started  # the stamps tell the runs apart
    provenance = report.provenance_text(outcomes.values())
    assert provenance.startswith("single from this run (started ")
    assert "; three from an earlier run (started " in provenance
    # it said "validation: 1 checks, 1 passed, 0 failed, 0 not reproduced" while the page showed 5
    assert final.startswith("validation: this run (single): 1 checks, 1 passed, 0 failed, 0 not reproduced; "
                            f"the page: 5 checks, 3 passed, 1 failed, 1 not reproduced ({provenance}); ")
    page = html.unescape((tmp_path / report.REPORT_FILE).read_text(encoding="utf-8"))
    assert "This page holds checks of more than one run: 5 checks, 3 passed, 1 failed, 1 not reproduced" in page
    assert f"<tr><th>results from</th><td>{provenance}</td></tr>" in page
    assert re.search(r"Part <code>single</code> <span[^>]*>ran</span> <span[^>]*>this run</span>", page)
    assert re.search(r"Part <code>three</code> <span[^>]*>ran</span> <span[^>]*>from an earlier run</span>", page)
    assert "(this run: " in page and "the rest from earlier runs)" in page


def test_a_part_log_without_run_stamps_reads_as_an_earlier_run():
    old = [report.PartOutcome("tables", report.PART_RAN, 1.0, ("a",))]  # parts.json before the stamps
    (group,) = report.run_provenance(old)
    assert not group.latest and group.label() == "an earlier run (start not recorded)"
    stamped = old + [report.PartOutcome("vehicle", report.PART_RAN, 1.0, ("b",), run_started="2026-12-12 21:00:00.5")]
    assert report.provenance_text(stamped) == ("vehicle from this run (started 2026-12-12 21:00:00 UTC); "
                                               "tables from an earlier run (start not recorded)")


# ------------------------------------------------------------------------------------------------
# finding 3: threshold, yes/no and exact checks; the tables' basis
# ------------------------------------------------------------------------------------------------

THRESHOLD = {"id": "fake/threshold", "value": 0.0382, "reference": 0.0025, "unit": "m", "tolerance": 0.0,
             "tolerance_kind": "absolute", "status": "pass", "note": "[predicted] x",
             "criterion": "value > reference (= 10 × the stabilised run's)"}
YES_NO = {"id": "fake/flag", "value": 0.0, "reference": 1.0, "unit": "1", "tolerance": 0.0,
          "tolerance_kind": "absolute", "status": "fail", "note": "[predicted] 1 = it holds"}


def test_a_threshold_check_shows_its_criterion_and_no_deviation():
    cells = report.check_cells(THRESHOLD)
    assert cells == report.CheckCells("0.0382", "0.0025", report.NOT_APPLICABLE, THRESHOLD["criterion"])
    assert report.problem_summary(THRESHOLD) == ("computed 0.0382 m, reference 0.0025 m; passes when "
                                                 "value > reference (= 10 × the stabilised run's)")


def test_a_yes_no_check_reads_yes_or_no():
    cells = report.check_cells(YES_NO)
    assert cells == report.CheckCells("no (0)", "yes (1)", report.NOT_APPLICABLE, "yes/no")
    # a check with a criterion shows its numbers (table3/sign: +1 / -1 is a sign, not yes / no)
    assert report.check_cells({**YES_NO, "value": 1.0, "criterion": "exact: the same sign"}) == \
        report.CheckCells("1", "1", report.NOT_APPLICABLE, "exact: the same sign")


def test_an_exact_comparison_reads_exact_and_a_tolerance_is_unchanged():
    exact = {"id": "x", "value": -1.0, "reference": -1.0, "unit": "1", "tolerance": 0.0, "tolerance_kind": "absolute"}
    assert report.check_cells(exact).tolerance == "exact"
    # a count that must be 0 (linear/unstable_root_count/*: mismatches) is not a yes/no check
    count = {**exact, "value": 0.0, "reference": 0.0}
    assert not report.is_yes_no(count) and report.check_cells(count) == report.CheckCells("0", "0", "+0", "exact")
    within = {"id": "y", "value": 2.0, "reference": 1.0, "unit": "m", "tolerance": 0.1, "tolerance_kind": "absolute"}
    assert report.check_cells(within) == report.CheckCells("2", "1", "+1 (+100 %)", "± 0.1 m")


def test_the_page_shows_no_zero_tolerance_and_no_percent_for_threshold_and_yes_no_rows(tmp_path, monkeypatch):
    def part(out_dir):
        return [Check(**{key: value for key, value in record.items()}, source="fake source")
                for record in (THRESHOLD, YES_NO)]

    monkeypatch.setattr(cli, "PART_TARGETS", {"fake": part})
    monkeypatch.setattr(cli, "FIGURE_TARGETS", {})
    assert cli.main(["--out", str(tmp_path), "--skip-fmu"]) == 0
    page = html.unescape((tmp_path / report.REPORT_FILE).read_text(encoding="utf-8"))
    rows = re.findall(r"<tr id=\"check-\d+\">(.*?)</tr>", page)
    assert len(rows) == 2
    for row in rows:
        assert "± 0" not in row and "%" not in row, row
    assert THRESHOLD["criterion"] in rows[0] and ">yes/no<" in rows[1] and ">no (0)<" in rows[1]


def test_every_tables_check_states_its_basis():
    # the 46 tables checks had basis "—" (no note, no tag)
    checks = tables.all_checks()
    labels = {check.id: report.basis_label(check.note) for check in checks}
    assert len(checks) == 46 and set(labels.values()) <= set(report.BASIS_TAGS), labels
    assert all(report.note_tag(check.note) in report.BASIS_TAGS for check in checks)  # tagged, not keywords
    assert labels["table1/gamma/40"] == "predicted" and labels["table2/F_nx/30"] == "predicted"
    assert labels["table1/c_y0_delta/40"] == "calibrated"  # the sign of eq. (2)'s cubic was chosen on Table 1
    assert labels["text/cavity_length"] == "calibrated"  # which length is reported was chosen on 6.565 m


def test_a_known_vehicle_disagreement_keeps_its_basis():
    # the vehicle's [not reproduced] checks (table3/delta_z/180, fig9/..., fig10/surface_distance/40) showed "—"
    failing = compare("fig10/surface_distance/40", 290.0, 416.0, "m", 0.1, "section 8", "relative",
                      "prediction; delta_z = 1.2 deg")
    record = vars(vehicle._tagged(failing))
    assert report.check_outcome(record) == report.OUTCOME_NOT_REPRODUCED
    assert report.basis_label(record["note"]) == "predicted"
    assert record["note"].endswith("delta_z = 1.2 deg; see docs/vehicle.md")
