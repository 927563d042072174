"""Unit tests of validation.linear.loop_delay_margins: every gain crossover of the exact-delay full loop, its phase
margin and its delay margin, and the loop's delay margin (the smallest).

The delay margin is verified without the function's own formula: the found delay T is added to the loop
(``delta_z(t) = K x(t - T)``, an extra ``exp(-s T)`` on the law) and the right-half-plane roots of the resulting
two-delay characteristic function

    det(s I - A - z E C - w (B + z E D) K),   z = exp(-s tau), w = exp(-s T),

are counted by the argument principle (:func:`validation.root_count.right_half_plane_zeros`, the project's exact-delay
root count; no Pade approximation) at 0.99 T and 1.01 T: 0 and 2 (the pair +-j omega_c crossing). Newton's method on
the same determinant from j omega_c at T itself lands on the imaginary axis. Reference values of the delay margin:
2.10 ms at 40 deg and 3.89 ms at 180 deg, from a control-engineer review's own script (2026-12-14, numpy and
control only, on the exported exact-delay matrices, 4e5 frequencies 1e-3 ... 1e5 rad/s, no refinement; its own
Nyquist count with the exported open-loop roots bracketed them: stable at 2.0 / 3 ms, unstable at 2.5 / 4 ms);
tolerance 0.5 % (their printed 3 digits). python-control's single phase margin at 180 deg, 38.66 deg at 5.834 rad/s,
would read as 116 ms: the loop is unstable at 0.99 of that (test below), so a function that returned it fails.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from supercav_fmu.checks import ParameterError
from validation import linear as lin
from validation import root_count

#: Reference delay margins [s] of the review (see the module docstring) and their tolerance [1, relative].
REVIEW_DELAY_MARGINS = {40.0: 2.10e-3, 180.0: 3.89e-3}
REVIEW_TOLERANCE = 0.005
#: How far below / above the found delay margin the loop is counted [1, relative].
BRACKET = 0.01


@pytest.fixture(scope="module", params=[40.0, 180.0], ids=["40deg", "180deg"])
def analysis(request):
    result = lin.cached_analysis(request.param)
    assert result is not None, f"the {request.param:g} deg cone must balance (Table 3)"
    return request.param, result


def _extra_delay_determinant(result, extra_delay: float):
    """``(f, f'/f)`` of ``f(s) = det(s I - A - z E C - w (B + z E D) K)``, z = exp(-s tau), w = exp(-s T), vectorised;
    and R [1/s] beyond which f has no zero with Re s >= 0 (|z|, |w| <= 1 there, so a zero is an eigenvalue of
    ``A + z E C + w B K + z w E D K``: |s| <= the sum of the 2-norms)."""
    a, b, e, c, d = lin.core_blocks(result.jacobians, lin.LONGITUDINAL)
    gain, tau, delay = np.asarray(result.gain, float), result.trim.transit_time, float(extra_delay)
    ec, bk, edk = e @ c, b @ gain, e @ d @ gain
    identity = np.eye(a.shape[0])

    def function(s):
        s = np.atleast_1d(np.asarray(s, dtype=complex))
        z, w = np.exp(-tau * s)[:, None, None], np.exp(-delay * s)[:, None, None]
        matrix = s[:, None, None] * identity - a - z * ec - w * bk - z * w * edk
        derivative = identity + tau * z * ec + delay * w * bk + (tau + delay) * z * w * edk
        return np.linalg.det(matrix), np.trace(np.linalg.solve(matrix, derivative), axis1=1, axis2=2)

    radius = 1.01 * sum(np.linalg.norm(m, 2) for m in (a, ec, bk, edk)) + 1.0
    return function, radius, tau + delay


def _unstable_roots(result, extra_delay: float) -> int:
    function, radius, longest = _extra_delay_determinant(result, extra_delay)
    count = root_count.right_half_plane_zeros(function, radius, longest)
    assert count.resolved, f"root count unresolved at T = {extra_delay!r} s"
    return count.count


def test_loop_delay_margin_matches_the_reviews_independent_value(analysis):
    beta, result = analysis
    margins = lin.loop_delay_margins(result)
    assert margins.delay_margin == pytest.approx(REVIEW_DELAY_MARGINS[beta], rel=REVIEW_TOLERANCE)
    assert margins.delay_margin == pytest.approx(float(np.min(margins.delay_margins)), rel=0.0)
    assert margins.binding_crossover == margins.gain_crossovers[margins.binding_index]


def test_loop_delay_margin_is_where_the_closed_loop_loses_stability(analysis):
    # reference: argument principle on the two-delay characteristic function (module docstring); 0 roots with Re > 0
    # at 0.99 T, the pair at +-j omega_c at 1.01 T
    _, result = analysis
    delay = lin.loop_delay_margins(result).delay_margin
    assert _unstable_roots(result, 0.0) == 0
    assert _unstable_roots(result, (1.0 - BRACKET) * delay) == 0
    assert _unstable_roots(result, (1.0 + BRACKET) * delay) == 2


def test_loop_delay_margin_puts_a_root_on_the_imaginary_axis(analysis):
    # reference: Newton on log det of the two-delay matrix from j omega_c, at T = the delay margin, converges to
    # j omega_c (tolerance 1e-6 relative to omega_c; the crossover is refined to 1e-12)
    _, result = analysis
    margins = lin.loop_delay_margins(result)
    a, b, e, c, d = lin.core_blocks(result.jacobians, lin.LONGITUDINAL)
    gain, tau, delay = np.asarray(result.gain, float), result.trim.transit_time, margins.delay_margin

    def matrix(s):
        z, w = np.exp(-tau * s), np.exp(-delay * s)
        value = s * np.eye(4) - a - z * e @ c - w * (b + z * e @ d) @ gain
        derivative = np.eye(4) + tau * z * e @ c + delay * w * b @ gain + (tau + delay) * z * w * e @ d @ gain
        return value, derivative

    omega = margins.binding_crossover
    root = lin.characteristic_root(matrix, 1j * omega)
    assert abs(root.real) <= 1e-6 * omega
    assert root.imag == pytest.approx(omega, rel=1e-6)


def test_python_controls_single_phase_margin_is_not_the_delay_margin_at_180_deg():
    # ct.stability_margins' phase margin (the smallest |PM|, ExactDelayMargins.binding) at 180 deg is 38.66 deg at
    # 5.834 rad/s; its PM / omega (116 ms) is no tolerable delay: at 0.99 of it the closed loop is unstable
    result = lin.cached_analysis(180.0)
    pm, omega = lin.exact_loop_margins(result).binding("phase")
    picked = math.radians(pm) / omega
    assert picked == pytest.approx(0.1157, rel=0.01)
    assert _unstable_roots(result, (1.0 - BRACKET) * picked) > 0
    margins = lin.loop_delay_margins(result)
    assert margins.delay_margin < 0.1 * picked
    assert margins.gain_crossovers.size == 5  # 5.83, 66.9, 102.4, 117.0, 333.7 rad/s (review, measured 2026-12-14)
    assert margins.binding_index == 4


def test_loop_delay_margins_crossovers_agree_with_control_on_the_exact_loop(analysis):
    # reference: ct.stability_margins(ct.frd(delay_loop_response, MARGIN_FREQUENCIES), returnall=True), its own
    # interpolation on the coarser grid: same crossovers within 1e-3 relative, phase margins within 0.05 deg
    _, result = analysis
    margins, exact = lin.loop_delay_margins(result), lin.exact_loop_margins(result)
    assert margins.gain_crossovers.size == exact.gain_crossovers.size
    np.testing.assert_allclose(margins.gain_crossovers, exact.gain_crossovers, rtol=1e-3)
    np.testing.assert_allclose(margins.phase_margins, exact.phase_margins, atol=0.05)
    np.testing.assert_allclose(np.abs(lin.delay_loop_response(result, margins.gain_crossovers)), 1.0, rtol=1e-10)
    expected = np.radians(np.mod(margins.phase_margins, 360.0)) / margins.gain_crossovers
    np.testing.assert_allclose(margins.delay_margins, expected, rtol=1e-14)


def test_delay_loop_response_equals_the_loops_scalar_response(analysis):
    # reference: -K G(j omega) of delay_plant_response, one frequency at a time (the scalar form the vectorised loop
    # replaced); rounding only (1e-12 relative)
    _, result = analysis
    omega = np.logspace(-3, 4, 57)
    blocks = lin._longitudinal_blocks(result.jacobians)
    tau = result.trim.transit_time
    scalar = [complex(-(result.gain @ lin.delay_plant_response(blocks, 1j * w, np.exp(-1j * w * tau)))[0, 0])
              for w in omega]
    np.testing.assert_allclose(lin.delay_loop_response(result, omega), scalar, rtol=1e-12)


def test_no_gain_crossover_lies_beyond_the_bound(analysis):
    # reference: the Neumann-series bound of gain_crossover_bound; |L| < 1 sampled from the bound to 100 x it
    _, result = analysis
    bound = lin.gain_crossover_bound(result)
    assert 1e3 < bound < 1e6
    beyond = np.logspace(math.log10(bound), math.log10(bound) + 2, 401)
    assert np.max(np.abs(lin.delay_loop_response(result, beyond))) < 1.0
    assert lin.loop_delay_margins(result).searched[1] >= bound


def test_loop_delay_margins_refuse_the_gas_balance():
    result = lin.cached_analysis(40.0, gas="balance")
    with pytest.raises(ParameterError, match="balance"):
        lin.loop_delay_margins(result)
