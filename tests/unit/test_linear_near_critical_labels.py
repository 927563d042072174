"""The linear checks at the balances beyond eq. (1)'s 20 deg (80, 90 deg; audit of the report's checks).

[P] section 7 shows law (17), k = (2, 5, 10), stabilising at 40 deg only (Fig. 9 b) and says "for the cone angles
close to the critical value beta_n = 86.85 deg this motion stabilization system will not work"; Table 3's 80 / 90 deg
balances need |delta_z*| = 24.7 / 65 deg, beyond eq. (1)'s -20..20 deg (Table 3 is checked there by the sign and,
since 2026-12-14, its values).
Reference 1, tolerance 0 (yes/no checks): the status is unchanged; the source must not credit the paper with a
stabilisation at these angles, and the note must say the balance is outside the lift law's domain.
"""

from __future__ import annotations

import math

import numpy as np

from validation import linear


def test_closed_loop_checks_near_beta_cr_quote_the_paper_s_caveat():
    delta = math.radians(-64.95)
    open_check, closed_check = linear._depth_mode_checks(90.0, np.array([0.00124 + 0.0936j, 0.00124 - 0.0936j]),
                                                          np.array([-0.169 + 1.867j, -0.169 - 1.867j]), 16,
                                                          extrapolated_delta_z=delta)
    assert closed_check.status == "pass"
    assert "will not work" in closed_check.source and "stabilises the depth" not in closed_check.source
    for check in (open_check, closed_check):
        assert "beyond its 20 deg (delta_z* = -64.95 deg" in check.note
    all_modes = linear.closed_loop_check(90.0, 16, np.array([0.436 + 72.5j, 0.436 - 72.5j]), extrapolated_delta_z=delta)
    assert "will not work" in all_modes.source and "beyond its 20 deg" in all_modes.note


def test_balances_inside_eq_1_keep_the_fig_9b_source():
    _, closed_check = linear._depth_mode_checks(40.0, np.array([1.2]), np.array([-2.99 + 7.6j, -2.99 - 7.6j]), 17)
    assert closed_check.source == "paper section 7, Fig. 9 b: law (17), k = (2, 5, 10) stabilises the depth"
    assert "beyond its 20 deg" not in closed_check.note
