"""validation.compare: the difference of two validation runs by check id (exit 1 on a regression)."""

from __future__ import annotations

import csv
import json
import math

import pytest

from validation import compare as cmp
from validation.results import compare as make_check
from validation.results import merge_results


def _record(check_id, value, reference=1.0, tolerance=0.1, note=""):
    """A results.json record as the suite writes it (results.compare, then the JSON conversion of
    merge_results: non-finite numbers are null)."""
    check = make_check(check_id, value, reference, "m", tolerance, "test", "absolute", note)
    record = dict(check.__dict__)
    record["value"] = None if not math.isfinite(check.value) else check.value
    return record


def test_a_value_beyond_rtol_is_changed_and_within_it_is_not():
    """Reference: |new - old| > rtol max(|old|, |new|) lists the check as 'changed' (same outcome); exact."""
    old = [_record("a", 1.00), _record("b", 1.00)]
    new = [_record("a", 1.02), _record("b", 1.0000001)]
    (difference,) = cmp.compare_records(old, new, rtol=1e-3)
    assert (difference.id, difference.change) == ("a", "changed")
    assert difference.relative_change == pytest.approx(0.02)
    assert not cmp.is_regression([difference])
    assert [d.id for d in cmp.compare_records(old, new)] == ["a", "b"]  # rtol 0: any difference


def test_nan_equals_nan_and_a_value_appearing_is_a_change():
    old = [_record("a", math.nan, tolerance=0.0), _record("b", math.nan, tolerance=0.0)]
    new = [_record("a", math.nan, tolerance=0.0), _record("b", 1.0, tolerance=0.0)]
    differences = cmp.compare_records(old, new)
    assert [(d.id, d.change) for d in differences] == [("b", "better")]  # nan fails, 1.0 == reference passes


@pytest.mark.parametrize("old_value, new_value, note, change, regression", [
    (1.0, 2.0, "", "worse", True),                             # pass -> fail
    (2.0, 1.0, "", "better", False),                           # fail -> pass
    (1.0, 2.0, "[not reproduced] documented", "worse", True),  # pass -> not reproduced
])
def test_outcome_order_pass_not_reproduced_fail(old_value, new_value, note, change, regression):
    """Reference: the order pass < not reproduced < fail of report.check_outcome (a tagged failing note of a
    documented disagreement, here table3/psi/150, is 'not reproduced'); a move to the right is a regression."""
    old = [_record("table3/psi/150", old_value, note=note if old_value == 2.0 else "")]
    new = [_record("table3/psi/150", new_value, note=note if new_value == 2.0 else "")]
    (difference,) = cmp.compare_records(old, new)
    assert difference.change == change
    assert cmp.is_regression([difference]) is regression


def test_not_reproduced_to_fail_is_worse():
    old = [_record("table3/psi/150", 2.0, note="[not reproduced] documented")]
    new = [_record("table3/psi/150", 2.0)]
    (difference,) = cmp.compare_records(old, new)
    assert (difference.old_outcome, difference.new_outcome, difference.change) == ("not reproduced", "fail", "worse")


def test_added_removed_and_a_changed_reference():
    old = [_record("kept", 1.0), _record("gone", 1.0)]
    new = [_record("kept", 1.0, reference=1.05), _record("new", 1.0)]
    differences = cmp.compare_records(old, new)
    assert [(d.id, d.change) for d in differences] == [("kept", "changed"), ("new", "added"), ("gone", "removed")]
    assert differences[0].fields == ("reference",)
    assert cmp.is_regression(differences)  # a removed check


def test_negative_rtol_is_refused():
    with pytest.raises(ValueError, match=r"rtol = -1 is outside the valid range \[0, inf\)"):
        cmp.compare_records([], [], rtol=-1)


@pytest.mark.parametrize("content, message", [
    ("{not json", "cannot be read as JSON"),
    ('{"results": []}', "no 'checks' list at the top level"),
    ('{"checks": [{"value": 1}]}', "check 0 has no string 'id'"),
    ('{"checks": [{"id": "a"}, {"id": "a"}]}', "check 1 repeats the id 'a'"),
])
def test_unreadable_results_name_the_file(tmp_path, content, message):
    path = tmp_path / "results.json"
    path.write_text(content, encoding="utf-8")
    with pytest.raises(cmp.ComparisonInputError) as refused:
        cmp.read_records(tmp_path)  # the folder form
    assert str(path) in str(refused.value) and message in str(refused.value)


def test_command_exit_status_and_csv(tmp_path, capsys):
    """The command on two folders written by the suite's own writer (results.merge_results): exit 0 when
    only values changed, 1 on a worse outcome, 2 for a missing file; the CSV has CSV_COLUMNS."""
    old_dir, new_dir, worse_dir = tmp_path / "old", tmp_path / "new", tmp_path / "worse"
    merge_results(old_dir, [make_check("a", 1.0, 1.0, "m", 0.1, "s"), make_check("b", 1.0, 1.0, "m", 0.1, "s")])
    merge_results(new_dir, [make_check("a", 1.05, 1.0, "m", 0.1, "s"), make_check("b", 1.0, 1.0, "m", 0.1, "s")])
    merge_results(worse_dir, [make_check("a", 1.5, 1.0, "m", 0.1, "s"), make_check("b", 1.0, 1.0, "m", 0.1, "s")])
    table = tmp_path / "differences.csv"
    assert cmp.main([str(old_dir), str(new_dir), "--csv", str(table)]) == 0
    out = capsys.readouterr().out
    assert "CHANGED  a: 1 -> 1.05 (+5.000%); pass" in out
    assert "2 checks in the new run; 1 differ: 0 worse, 0 better, 1 changed, 0 added, 0 removed" in out
    with table.open(newline="", encoding="utf-8") as stream:
        rows = list(csv.reader(stream))
    assert tuple(rows[0]) == cmp.CSV_COLUMNS and rows[1][:2] == ["a", "changed"]
    assert cmp.main([str(old_dir), str(worse_dir / "results.json")]) == 1
    assert "WORSE    a: 1 -> 1.5 (+50.000%); pass -> fail" in capsys.readouterr().out
    assert cmp.main([str(old_dir), str(tmp_path / "missing")]) == 2
    assert "missing: no such results file" in capsys.readouterr().err


def test_written_null_values_read_as_nan(tmp_path):
    """merge_results writes non-finite values as null; two runs with the same null value do not differ."""
    for name in ("old", "new"):
        merge_results(tmp_path / name, [make_check("a", math.nan, 1.0, "m", 0.1, "s")])
    assert json.loads((tmp_path / "old" / "results.json").read_text())["checks"][0]["value"] is None
    assert cmp.compare_records(cmp.read_records(tmp_path / "old"), cmp.read_records(tmp_path / "new")) == []
