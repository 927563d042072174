"""Notes that say what a passing check resolves (an audit of 2026-12-13 of the tables, rig and linear checks).

* table2/F_nx: eq. (5) gives every column the disk's pressure drag, 23.388 kN; the column tests eq. (11)'s friction
  only where the friction share exceeds the 1 % tolerance (60 deg: 1.65 %; 90 deg: 0.86 %, where a model without
  friction passes, -0.99 %). Exact, from the formulas of validation.tables.table2_values.
* linear/depth_mode_open_loop_unstable: the sign test passes on +0.001 1/s (the 90 deg cone's depth mode), an
  e-folding time of about 800 s against Fig. 9's 500 m / 120 m/s = 4.17 s ([P] sections 5, 7): the note says so.
"""

from __future__ import annotations

import numpy as np

from validation import linear, tables


def test_the_table2_drag_notes_say_which_columns_resolve_the_friction():
    notes = {check.id: check.note for check in tables.table2_checks() if check.id.startswith("table2/F_nx/")}
    assert "does not resolve" not in notes["table2/F_nx/60"] and "1.65% of F_nx" in notes["table2/F_nx/60"]
    for beta in ("90", "120", "150"):
        assert "does not resolve eq. (11)'s friction" in notes[f"table2/F_nx/{beta}"]
    assert "pressure drag 23.388 kN" in notes["table2/F_nx/30"]


def test_the_open_loop_depth_note_gives_the_e_folding_time_against_the_run():
    slow, fast = (linear._depth_mode_checks(beta, poles, np.array([-1.0]), law)[0]
                  for beta, poles, law in ((90.0, np.array([0.00124 + 0.0936j, 0.00124 - 0.0936j]), 16),
                                           (40.0, np.array([1.2]), 17)))
    assert slow.status == "pass" and "e-folding time 1 / Re = 806 s against the 4.17 s" in slow.note
    assert "the growth within the figure's run is small" in slow.note
    assert "1 / Re = 0.833 s" in fast.note and "small" not in fast.note


def test_a_slow_open_loop_depth_mode_counts_only_if_smaller_jacobian_steps_confirm_its_sign():
    """linear/depth_mode_open_loop_unstable at a slow mode (an audit of 2026-12-13: +0.00124 1/s at 90 deg, halved by
    four times the Jacobian steps): the refined poles (linear.refined_depth_poles, a quarter of the steps) must have
    Re > 0 too. Synthetic poles: confirmed passes and says "resolved"; a refined pole with Re < 0 fails and says
    "not resolved, so no verdict". Exact."""
    slow = np.array([0.00124 + 0.0936j, 0.00124 - 0.0936j])
    confirmed = linear._depth_mode_checks(90.0, slow, np.array([-1.0]), 16, refined_open_depth=slow * 1.0001)[0]
    assert confirmed.status == "pass" and "the sign is resolved" in confirmed.note
    flipped = linear._depth_mode_checks(90.0, slow, np.array([-1.0]), 16,
                                        refined_open_depth=np.array([-0.0002 + 0.09j, -0.0002 - 0.09j]))[0]
    assert flipped.status == "fail" and flipped.value == 0.0 and "is not resolved, so no verdict" in flipped.note


def test_the_slow_depth_modes_are_resolved_by_the_default_jacobian_steps():
    """Measured 2026-12-13: the open-loop depth mode of the 120 deg balance is +0.00378 +/- 0.4630j 1/s with the
    default Jacobian steps (linear.DEFAULT_STEPS) and the same with a quarter of them (to 1e-5 1/s in Re, 1e-4 in
    Im); the default steps are converged, four times them are not (+0.00357 +/- 0.4416j)."""
    default = linear.cached_analysis(120.0).open_loop_depth_poles
    refined = linear.refined_depth_poles(linear.cached_trim(120.0))
    top, top_refined = default[np.argmax(default.real)], refined[np.argmax(refined.real)]
    assert abs(top.real - 0.00378) < 1e-5
    assert abs(top_refined.real - top.real) < 1e-5 and abs(abs(top_refined.imag) - abs(top.imag)) < 1e-4
