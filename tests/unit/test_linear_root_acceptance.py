"""Unit tests of the acceptance of a Pade pole as a root of the exact-delay characteristic equation
(validation.linear.accepted_root, confirmed_roots).

The rule until 2026-12-12 (Newton from the pole converges within 1 % of |pole|) scaled with |s|: 20 rad/s at
2000 rad/s, about the spacing of the gas balance's breathing ladder there. The rule now: the pole is a root of
the Pade model's own characteristic matrix (where it is given), Newton converges to a root of the exact one
(singular relative to its own scale), and that root is where the pole's Pade error points (within a quarter of
the first Newton step). Each test states its reference and tolerance.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import lambertw

from validation import linear as lin

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = pytest.mark.earlier_rig


def _old_rule(pole, matrix) -> bool:
    """The acceptance until 2026-12-12: Newton from the pole converges within 1 % of |pole|."""
    root = lin.characteristic_root(matrix, pole)
    return bool(np.isfinite(root) and abs(root - pole) <= 0.01 * abs(pole))


#: s - a - b exp(-s tau) = 0 with a root at 47.0 +/- 4764.2j 1/s (|s| tau = 4.8, inside the range of a
#: Pade approximant of order 6) and spurious Pade poles near -18148 +/- 23395j (|s| tau = 30).
A, B, TAU, ORDER = -200.0, 5000.0, 1e-3, 6


def _scalar_case():
    exact = lambda s: lin.retarded_matrix(np.array([[A]]), np.array([[B]]), TAU, s)  # noqa: E731
    pade = lin.pade_delay(ORDER)
    approximant = lambda s: lin.retarded_matrix(np.array([[A]]), np.array([[B]]), TAU, s, pade)  # noqa: E731
    import control as ct

    numerator, denominator = (np.poly1d(np.asarray(c) * TAU ** np.arange(len(c) - 1, -1, -1))
                              for c in ct.pade(1.0, ORDER))  # P(s tau) as polynomials in s
    poles = (np.poly1d([1.0, -A]) * denominator - B * numerator).roots
    return exact, approximant, np.sort_complex(poles)


def test_true_root_at_high_frequency_is_accepted():
    """Reference: the Lambert-W root of s - a - b exp(-s tau), a + W_k(b tau exp(-a tau)) / tau (scipy.special.
    lambertw, the branch nearest the pole), at |s| = 4764 rad/s: the Pade pole (order 6) is accepted and its root
    is the Lambert-W root to 1e-12 relative."""
    exact, approximant, poles = _scalar_case()
    pole = poles[np.argmin(np.abs(poles - (47.0 + 4764.2j)))]
    assert abs(pole - (47.0 + 4764.2j)) < 1.0
    root = lin.accepted_root(pole, exact, approximant)
    x = B * TAU * math.exp(-A * TAU)
    reference = min((A + complex(lambertw(x, k)) / TAU for k in range(-3, 4)), key=lambda r: abs(r - pole))
    assert abs(reference) > 2000.0
    assert root == pytest.approx(reference, rel=1e-12)


def test_spurious_poles_are_rejected_at_high_frequency():
    """(1) The scalar case's Pade poles far beyond the approximant's range (|s| tau ~ 30) stand for no root: both
    rules reject them. (2) A pole of rounding noise 0.5 % of |s| off the 4764 rad/s root (as the defective
    memory lines' scattered eigenvalues): Newton takes it to that root within 1 % of |s|, so the old rule
    accepted it; it is no root of the Pade model's characteristic matrix (relative singularity far above
    lin.PADE_RESIDUAL_TOLERANCE), so the new rule rejects it, while the pole it imitates is kept."""
    from validation.root_count import relative_singularity

    exact, approximant, poles = _scalar_case()
    far = poles[np.abs(poles) * TAU > 20.0]
    assert far.size >= 2
    for pole in far:
        assert not np.isfinite(lin.accepted_root(pole, exact, approximant))
    true = poles[np.argmin(np.abs(poles - (47.0 + 4764.2j)))]
    noise = true * (1.0 + 0.005j)
    assert _old_rule(noise, exact)
    assert relative_singularity(*approximant(noise), noise) > 1e-3  # measured 4.9e-3
    assert relative_singularity(*approximant(true), true) < 1e-12  # measured 7e-16
    assert not np.isfinite(lin.accepted_root(noise, exact, approximant))
    kept, roots = lin.confirmed_roots([noise, true], exact, approximant)
    assert kept.tolist() == [true]


def test_gas_balance_cell_chain_poles_near_2000_rad_s_are_no_longer_accepted():
    """The rig's gas balance at 8.5 m/s, 40 deg (the Pade model has ~480 poles, most of them the memory lines'
    cell chains, whose defective matrix scatters them). Above 1500 rad/s the old rule accepted at least 5
    of them (measured 2026-12-12: 17 pairs, each Newton end point 0.2-0.97 % of |s| away, on a damped root of
    the breathing ladder, Re -15 ... -26 1/s); their Newton steps after the first are 1.2-14 times that
    first step, not a Pade error's first-order shift, and the new rule accepts none of them. Its growing
    modes are unchanged: the 18 of docs/linearisation.md section 6 (regression, exact), which the argument
    principle counts too (test_linear_root_count)."""
    result = lin.cached_rig_analysis(8.5, 40.0, "upper", gas="balance")
    matrix = lambda s: lin.rig_characteristic_matrix(result, s)  # noqa: E731
    high = [p for p in result.poles if abs(p) > 1500.0 and p.imag > 0.0]
    with np.errstate(all="ignore"):
        old = [p for p in high if _old_rule(p, matrix)]
        assert len(old) >= 5
        for pole in old:
            root, first = lin._newton(matrix, pole)
            assert abs(root - pole - first) > lin.FIRST_ORDER_FRACTION * abs(first)
            assert not np.isfinite(lin.accepted_root(pole, matrix))
    assert np.max(np.abs(result.roots)) < 1500.0
    assert int(np.sum(result.roots.real > 0.0)) == 18


@pytest.mark.parametrize("beta", [40.0, 80.0])
def test_vehicle_modes_are_unchanged_by_the_new_rule(beta):
    """At 40 and 80 deg (open and closed loop) the new rule keeps exactly the modes of the old one (the verdicts'
    roots, docs/linearisation.md section 3, e.g. +1.819 +/- 173.381j closed loop at 80 deg); reference: the old
    rule applied to the same poles (1e-9 relative), and every kept root is singular to
    lin.ROOT_RESIDUAL_TOLERANCE relative to its matrix's scale."""
    from validation.root_count import relative_singularity

    result = lin.cached_analysis(beta)
    for closed, poles, roots in ((False, result.open_loop_poles, result.open_loop_roots),
                                 (True, result.closed_loop_poles, result.closed_loop_roots)):
        matrix = lambda s: lin.vehicle_characteristic_matrix(result, s, closed)  # noqa: E731
        with np.errstate(all="ignore"):
            old = np.sort_complex(np.array(sorted({complex(np.round(lin.characteristic_root(matrix, p), 6))
                                                   for p in poles if _old_rule(p, matrix)},
                                                  key=lambda z: (z.real, z.imag))))
        assert roots.size == old.size
        assert np.allclose(np.sort_complex(roots), old, rtol=1e-9, atol=1e-6)
        for root in roots:
            assert relative_singularity(*matrix(root), root) <= lin.ROOT_RESIDUAL_TOLERANCE
    if beta == 80.0:
        unstable = result.closed_loop_roots[result.closed_loop_roots.real > 0.0]
        assert unstable[unstable.imag > 0][0] == pytest.approx(1.819 + 173.381j, abs=1e-3)


def test_a_newton_end_point_that_is_no_root_is_refused():
    """Condition (2) of lin.accepted_root: Newton's stop (relative step <= 1e-12) is not taken as proof of a root;
    the end point's matrix must be singular to lin.ROOT_RESIDUAL_TOLERANCE relative to its scale. Here M = [[1]]
    is never singular, and a derivative 1e13 makes Newton's first step 1e-13 at s = 1e-6 1/s, below its stop:
    it "converges" at once, the first-order test (3) holds exactly (root = pole + eta), and only the residual,
    relative_singularity = 1 / (1 + 1e-6 x 1e13) = 1e-7 (its definition, root_count), refuses it. Review of
    2026-12-12: no test reached this condition before."""
    from validation.root_count import relative_singularity

    def matrix(s):
        return np.array([[1.0 + 0j]]), np.array([[1e13 + 0j]])

    pole = 1e-6 + 0j
    root, first = lin._newton(matrix, pole)
    assert np.isfinite(root) and root == pole + first  # Newton stopped after one step
    assert relative_singularity(*matrix(root), root) == pytest.approx(1e-7, rel=1e-6)
    assert not np.isfinite(lin.accepted_root(pole, matrix))
