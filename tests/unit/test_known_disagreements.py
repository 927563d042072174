"""The documented disagreements (validation.known_disagreements): a failing check counts as "not reproduced" only
when its id is listed there with the page that explains it (an audit of 2026-12-13: until then the tag alone
decided, so a regression of a check whose builder tags every failure would have been shown as the old, explained
disagreement)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from validation import known_disagreements as known
from validation import report

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("pattern", sorted(known.DOCUMENTED))
def test_every_documented_disagreement_names_a_heading_that_exists(pattern):
    """Reference: the repository's docs. Each entry's doc exists and has a heading (a line of ``#`` marks and a
    space) whose text starts with the entry's (exact text), so the report's "not reproduced" always points at a
    written explanation."""
    doc, heading = known.DOCUMENTED[pattern]
    lines = (ROOT / doc).read_text(encoding="utf-8").splitlines()
    headings = [line.lstrip("#").strip() for line in lines if re.match(r"#+ ", line)]
    assert any(text.startswith(heading) for text in headings), f"{doc} has no heading starting {heading!r}"


def test_parametrised_ids_match_their_pattern_and_others_do_not():
    assert known.documentation("linear/rig/8.5/40/lower_wall_trim_stable") == known.DOCUMENTED[
        "linear/rig/*/*/lower_wall_trim_stable"]
    assert known.is_documented("tank/cavity/below_free_surface/60")
    assert not known.is_documented("linear/rig/8.5/40/pitch_mode_frequency")  # a plain failure (3.06 vs 4.6 Hz)
    assert not known.is_documented("table3/psi/40")
    assert not known.is_documented(None) and not known.is_documented(3.0)


def test_an_undocumented_not_reproduced_claim_is_a_failure_and_says_why():
    """A tagged failure of an id outside the list (here table3/psi/40, which passes today) counts as a failure in
    the summary, the counts and --strict; the summary line names the list and keeps the numbers."""
    record = {"id": "table3/psi/40", "value": 0.60, "reference": 0.5499, "unit": "deg", "tolerance": 0.05,
              "tolerance_kind": "relative", "status": "fail", "note": "[not reproduced] an old explanation"}
    assert report.check_outcome(record) == report.OUTCOME_FAIL
    assert report.undocumented_claim(record)
    summary = report.problem_summary(record)
    assert summary.startswith("tagged 'not reproduced', but not one of the documented disagreements")
    assert "computed 0.6 deg, reference 0.5499 deg" in summary
    assert report.count_outcomes([record])[report.OUTCOME_FAIL] == 1
    documented = record | {"id": "table3/psi/150"}
    assert report.check_outcome(documented) == report.OUTCOME_NOT_REPRODUCED
    assert not report.undocumented_claim(documented)
    assert not report.undocumented_claim(record | {"status": "pass"})


def test_the_last_reports_not_reproduced_checks_are_all_documented():
    """The 31 checks of the report of 2801f94 (fresh clone, 2026-12-13) that were not reproduced, by id, less the two
    of Fig. 9 a, which pass since their runs are made at the converged step (2026-12-14,
    validation.vehicle.STABILITY_INTERNAL_STEP): each is in the list (this is the list's premise; a new one must be
    added with its explanation, not by the tag)."""
    ids = ["table3/psi/150", "table3/delta_z/180", "table3/psi/180", "fig8/linearity/delta_z/30",
           "fig8/linearity/psi/30", "fig10/surface_distance/40", "tank/regime/ricochet",
           "tank/regime/lower_wall_planing/steady",
           "tank/regime/upper_wall_planing/steady", "tank/regime/upper_wall_planing/in_planing_domain",
           "tank/ricochet_frequency", "tank/cavity/breathing_stable", "tank/conditions/cavitation_number/40",
           "tank/conditions/cavitation_number/60"]
    ids += [f"tank/cavity/below_free_surface/{cone}" for cone in (40, 60, 120, 180)]
    ids += ["linear/closed_loop_all_modes_stable/80", "linear/closed_loop_all_modes_stable/90"]
    ids += [f"linear/rig/{speed:g}/{cone}/lower_wall_trim_stable" for speed in (7, 8.5, 10) for cone in (40, 60, 120)]
    assert len(ids) == 29
    assert [check_id for check_id in ids if not known.is_documented(check_id)] == []


def test_the_fig9_open_loops_are_no_longer_listed():
    """Fig. 9 a's open loops diverge at every cone angle at validation.vehicle.STABILITY_INTERNAL_STEP (0.1 ms; at 1 ms
    the 40 deg and disk runs did not, a step artefact): their ids left the list, so a failure of theirs would now count
    as a failure, not as an explained disagreement."""
    for beta in (40, 60, 180):
        assert not known.is_documented(f"fig9/open_loop_depth_change/{beta}")


def test_the_summary_links_a_not_reproduced_check_to_its_explanation(tmp_path):
    """The page's list of checks that did not pass names, after a not-reproduced check, the doc and heading of
    validation.known_disagreements: a link to the report folder's copy (docs/<name>, report.copy_documents) when it
    is there, the doc's name otherwise; nothing after a pass or a plain failure."""
    record = {"id": "table3/psi/150", "status": "fail", "note": "[not reproduced] why"}
    text = report.explanation_link(record, tmp_path)
    assert text == " — explained in docs/vehicle.md, “Table 3 and the inflow angle…”"
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "vehicle.md").write_text("# copy\n", encoding="utf-8")
    assert '<a href="docs/vehicle.md">docs/vehicle.md</a>' in report.explanation_link(record, tmp_path)
    assert report.explanation_link(record | {"status": "pass"}, tmp_path) == ""
    assert report.explanation_link(record | {"id": "table3/psi/40"}, tmp_path) == ""  # a failure, not documented


@pytest.mark.parametrize("check_id", [
    "tank/cavity/below_free_surface/",                 # an empty cone segment
    "tank/cavity/below_free_surface/40/extra",         # a deeper id under a documented one
    "linear/rig///lower_wall_trim_stable",             # empty speed and cone segments
    "linear/rig/8.5/40/gas_balance/lower_wall_trim_stable",  # one segment too many
])
def test_a_pattern_segment_stands_for_one_segment_of_the_id(check_id):
    """A ``*`` in a DOCUMENTED key is one non-empty segment of the id (known_disagreements.id_pattern): with
    fnmatch's ``*`` (which crosses '/' and matches nothing) each of these ids was documented."""
    assert not known.is_documented(check_id)


@pytest.mark.parametrize("pattern", sorted(known.DOCUMENTED))
def test_every_pattern_compiles_with_whole_segment_wildcards(pattern):
    assert known.id_pattern(pattern).match(pattern.replace("*", "x"))


def test_a_wildcard_inside_a_segment_is_refused():
    with pytest.raises(ValueError, match="inside a segment"):
        known.id_pattern("linear/rig/*/*/lower_*")


def test_the_undocumented_claim_prefix_is_given_once_whatever_the_note():
    """report.problem_summary names the list once: a note that repeats its tag gave the prefix once per tag (it
    recursed on the untagged note), and a note of 1200 tags raised RecursionError."""
    prefix = "tagged 'not reproduced', but not one of the documented disagreements"
    record = {"id": "table3/psi/40", "status": "fail", "note": "[not reproduced] [not reproduced] why"}
    assert report.problem_summary(record).count(prefix) == 1
    assert report.problem_summary(record | {"note": "[not reproduced]" * 1200}).count(prefix) == 1
