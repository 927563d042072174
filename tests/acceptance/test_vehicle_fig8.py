"""Acceptance: Fig. 8 of the paper (section 6), the balance against the mass-centre position.

Reference: [P] section 6, "Fig. 8, a, b shows graphs of dependence of the balanced parameters delta_z*, psi*
on the model mass center position x_c / L for the disk cavitator and for a number of equivalent cone
cavitators. As can be seen, these dependencies are linear for any cone angle." The graph is not in the
text: the statement is checked over x_c / L = 0.50-0.70 (ASSUMED, +/- 0.1 about the section 5 vehicle's 0.6),
11 balances per cone angle, the other parameters of the section 5 vehicle unchanged. Tolerance: a curve's
largest departure from its least-squares line <= 0.02 of the line's rise (validation.vehicle
FIG8_LINEARITY_TOLERANCE, fixed before the departures were computed). Nothing is fitted: predictions.
A known disagreement is a strict xfail with its measured value (docs/vehicle.md "Fig. 8").
"""

from __future__ import annotations

import numpy as np
import pytest

from validation import vehicle

pytestmark = pytest.mark.slow

_FIN_BORNE = ("measured 2026-12-13: at 30 deg the balance loses its planing contact below x_c / L = 0.53 (the "
              "horizontal fins, ASSUMED 0.25 m, then carry the whole tail load; the transom clears the wall by up "
              "to 2.7 mm at 0.50) and both curves bend there: departure 0.056 (delta_z*) and 1.64 (psi*) of their "
              "rise; with fins of 0.22 m or less they are straight (docs/vehicle.md 'Fig. 8')")


@pytest.fixture(scope="module")
def fig8():
    return vehicle.fig8_frame()


@pytest.mark.parametrize("quantity", ["delta_z", "psi"])
@pytest.mark.parametrize("beta", [pytest.param(30.0, marks=pytest.mark.xfail(strict=True, raises=AssertionError, reason=_FIN_BORNE)),
                                  40.0, 60.0, 120.0, 150.0, 180.0])
def test_fig8_balance_is_linear_in_the_mass_centre(fig8, beta, quantity):
    """[P] section 6, Fig. 8: delta_z*(x_c / L), psi*(x_c / L) linear for any cone angle; departure from the
    least-squares line <= 0.02 of its rise (measured 2026-12-13 at 40-180 deg: <= 0.0006)."""
    checks = {check.id: check for check in vehicle.fig8_checks(fig8)}
    check = checks[f"fig8/linearity/{quantity}/{beta:g}"]
    assert check.value <= vehicle.FIG8_LINEARITY_TOLERANCE, check.note


def test_fig8_passes_through_table3_balance(fig8):
    """At x_c / L = 0.6 the sweep is the Table 3 balance of the report (the same solver and vehicle: exact to
    1e-9 deg), so Fig. 8's lines and Table 3 cannot drift apart."""
    table3 = vehicle.table3_frame(vehicle.FIG8_CONE_ANGLES_DEG).set_index("cone_angle [deg]")
    at_section5 = fig8[np.isclose(fig8["x_c/L [1]"], 0.6)].set_index("cone_angle [deg]")
    for column in ("delta_z* [deg]", "psi* [deg]"):
        np.testing.assert_allclose(at_section5[column], table3.loc[at_section5.index, column], atol=1e-9)


@pytest.mark.parametrize("beta", [40.0, 180.0])
def test_fig8_cavitator_lift_follows_the_lever_rule(fig8, beta):
    """Moments about the mass centre with the tail loads at x_t = 4.95-5.0 m behind the cavitator (fins,
    transom) give L_n = W (x_t - x_c) / x_t, so dL_n / d(x_c / L) = -W L / x_t = -(1.00 to 1.01) W,
    W = m g = 5884 N. Tolerance 1 %: the thrust and the planing drag add small moments (measured 2026-12-13:
    -0.997 W at 40 deg)."""
    group = fig8[fig8["cone_angle [deg]"] == beta]
    slope, _ = vehicle.straight_line_departure(group["x_c/L [1]"], group["cavitator lift [N]"].abs())
    assert slope == pytest.approx(-600.0 * 9.80665, rel=0.01)
