"""Unit tests of validation.results (Check, merge into results.json) and the validation CLI."""

from __future__ import annotations

import json
import math

import pytest

from validation import __main__ as cli
from validation.results import Check, compare, merge_results, read_results, summary, within


def test_within_absolute_and_relative():
    assert within(1.0004, 1.0, 0.0005)
    assert not within(1.0006, 1.0, 0.0005)
    assert within(101.0, 100.0, 0.01, "relative")
    assert not within(101.5, 100.0, 0.01, "relative")
    assert not within(math.nan, 1.0, 1.0)
    with pytest.raises(ValueError, match="tolerance_kind"):
        within(1.0, 1.0, 0.1, "percent")


def test_compare_sets_status():
    ok = compare("a/1", 2.0, 2.0005, "m", 0.001, "Table 9")
    bad = compare("a/2", 2.0, 2.1, "m", 0.01, "Table 9", "relative")
    assert ok.status == "pass" and bad.status == "fail"
    assert bad.relative_error == pytest.approx(-0.1 / 2.1)
    assert summary([ok, bad]) == "2 checks, 1 passed, 1 failed, 0 not reproduced"


def test_merge_replaces_same_id_and_keeps_others(tmp_path):
    merge_results(tmp_path, [compare("x/1", 1.0, 1.0, "1", 0.1, "s"), compare("x/2", 5.0, 1.0, "1", 0.1, "s")])
    merge_results(tmp_path, [compare("x/2", 1.0, 1.0, "1", 0.1, "s"), compare("y/1", 1.0, 1.0, "1", 0.1, "s")])
    records = read_results(tmp_path)
    assert [r["id"] for r in records] == ["x/1", "x/2", "y/1"]
    assert records[1]["status"] == "pass"
    for key in ("id", "value", "reference", "unit", "tolerance", "source", "status"):
        assert key in records[0]



def test_every_record_carries_the_pages_outcome_and_the_file_counts_them(tmp_path, document_disagreement):
    # a pass, a failure, and a failure whose note tags it "[not reproduced]" (validation.report.check_outcome), an id
    # registered as a documented disagreement (validation.known_disagreements): the JSON says which failing checks
    # the page shows as documented disagreements, and counts them as the page does
    document_disagreement("o/known", "the test double's entry")
    merge_results(tmp_path, [compare("o/pass", 1.0, 1.0, "1", 0.1, "s"), compare("o/fail", 5.0, 1.0, "1", 0.1, "s"),
                             compare("o/known", 5.0, 1.0, "1", 0.1, "s", note="[not reproduced] documented")])
    merge_results(tmp_path, [compare("o/later", 1.0, 1.0, "1", 0.1, "s")])  # a later part keeps the others' outcomes
    data = json.loads((tmp_path / "results.json").read_text())
    assert {r["id"]: (r["status"], r["outcome"]) for r in data["checks"]} == {
        "o/pass": ("pass", "pass"), "o/fail": ("fail", "fail"), "o/known": ("fail", "not reproduced"),
        "o/later": ("pass", "pass")}
    assert data["outcomes"] == {"total": 4, "pass": 2, "fail": 1, "not reproduced": 1}
    # the documented disagreement says where it is explained (its entry's doc and heading); no other record does
    assert {r["id"]: r.get("explained_in") for r in data["checks"]} == {
        "o/pass": None, "o/fail": None, "o/known": "docs/report.md: the test double's entry", "o/later": None}

def test_non_finite_values_are_written_as_null(tmp_path):
    merge_results(tmp_path, [Check("n/1", math.nan, 1.0, "1", 0.1, "s", "fail")])
    data = json.loads((tmp_path / "results.json").read_text())
    assert data["checks"][0]["value"] is None


def test_cli_tables_writes_results_and_exits_zero(tmp_path, capsys):
    assert cli.main(["--out", str(tmp_path), "tables"]) == 0
    output = capsys.readouterr().out
    assert "Table 1: paper vs model" in output and "checks," in output
    ids = {record["id"] for record in read_results(tmp_path)}
    assert {"table1/gamma/30", "table2/F_nx/180", "text/beta_critical", "text/efficiency_crossover",
            "text/efficiency_gain/60", "text/efficiency_gain/40"} <= ids


def test_registry_has_the_four_parts():
    assert list(cli.PART_TARGETS) == ["tables", "vehicle", "rig", "linear"]
    assert cli.load_part("tables") is not None


def test_a_failing_part_does_not_stop_the_others(tmp_path, monkeypatch):
    def broken(out_dir):
        raise RuntimeError("boom")

    def good(out_dir):
        return [compare("good/1", 1.0, 1.0, "1", 0.1, "s")]

    monkeypatch.setattr(cli, "PART_TARGETS", {"broken": broken, "good": good})
    assert cli.main(["--out", str(tmp_path)]) == 1
    assert [r["id"] for r in read_results(tmp_path)] == ["good/1"]
