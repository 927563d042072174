"""linear/closed_loop_all_modes_stable: which failures are the documented disagreement (audit of the report's checks).

Reference 1 ([P] section 7, Fig. 9 b: law (16)/(17), k = (2, 5, 10) stabilises the motion), tolerance 0 (a yes/no
check). The documented disagreement (docs/linearisation.md) is the fast delay-planing modes, |s| > 20 rad/s
(linear.DEPTH_MODE_LIMIT), e.g. +1.819±173.381j 1/s at 80 deg: only a failure of that kind is "not reproduced". An
unstable depth mode (|s| < 20 rad/s, e.g. +0.5±2j 1/s) is a plain failure, and its note must not call it a fast mode.
"""

from __future__ import annotations

import numpy as np

from validation import linear
from validation.report import check_outcome, note_tag


def _record(check):
    return {"id": check.id, "status": check.status, "note": check.note}


def test_fast_planing_modes_alone_are_the_documented_not_reproduced():
    roots = np.array([1.819 + 173.381j, 1.819 - 173.381j, -0.411 + 2.877j, -0.411 - 2.877j])
    check = linear.closed_loop_check(80.0, 16, roots)
    assert check.status == "fail" and check_outcome(_record(check)) == "not reproduced"
    assert "+1.819±173.381j 1/s: the fast delay-planing modes" in check.note


def test_an_unstable_depth_mode_is_a_failure_not_a_documented_disagreement():
    roots = np.array([0.5 + 2.0j, 0.5 - 2.0j, -3.0 + 50.0j, -3.0 - 50.0j])
    check = linear.closed_loop_check(40.0, 17, roots)
    assert check.status == "fail"
    assert check_outcome(_record(check)) == "fail" and note_tag(check.note) == "predicted"
    assert "fast delay-planing" not in check.note and "an unstable depth mode" in check.note


def test_a_stable_closed_loop_passes_without_the_fast_mode_story():
    check = linear.closed_loop_check(40.0, 17, np.array([-2.99 + 7.6j, -2.99 - 7.6j, -5.0 + 60.0j, -5.0 - 60.0j]))
    assert check.status == "pass" and check.value == 1.0 and "fast delay-planing" not in check.note


def test_no_roots_is_a_failure():
    check = linear.closed_loop_check(40.0, 17, np.array([]))
    assert check.status == "fail"
