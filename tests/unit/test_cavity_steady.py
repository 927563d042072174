"""Unit tests of supercav_fmu.cavity_steady (eqs. (4), (6)-(10) of the paper).

Reference values are either the paper's formulae written out independently here (the paper is
[P], Semenenko et al., ``shared/seed``) or derived numbers of physics-notes section 1; each test
states its reference, source and tolerance.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from supercav_fmu import cavity_steady as cs
from supercav_fmu.cavitator import drag_coefficient_zero_sigma, equivalent_disk_ratio
from supercav_fmu.checks import ParameterError

DISK = math.pi
D_DISK = 0.070  # [P] section 5: equivalent disk D_n^(e) = 70 mm
SIGMA_5 = 0.02  # [P] section 5

diameters = st.floats(0.01, 0.5)
cone_angles = st.floats(math.radians(30.0), math.pi)
sigmas = st.floats(0.005, cs.SIGMA_MAX)


def eq6(x, d_n):
    """Eq. (6) of [P], written out: S_n (1 + 3x/R_n)^(2/3)."""
    r_n = d_n / 2
    return math.pi * r_n ** 2 * (1 + 3 * x / r_n) ** (2 / 3)


def eq8(x, d_n, beta):
    """Eq. (8) of [P], written out: S_n (1 + tan(beta/2) 3x/R_n)^(2/3)."""
    r_n = d_n / 2
    return math.pi * r_n ** 2 * (1 + math.tan(beta / 2) * 3 * x / r_n) ** (2 / 3)


def eq7(x, d_n, c_x0, sigma, s_1):
    """Eq. (7) of [P], written out, with sigma_0 read as sigma, k_1 = 4 pi / A^2, A = 2."""
    r_n, a = d_n / 2, 2.0
    k_1 = 4 * math.pi / a ** 2
    xi = x - d_n
    return s_1 + k_1 * xi / 2 * (r_n * a * math.sqrt(c_x0) - sigma * xi / 2)


# ---------------------------------------------------------------------------------------------
# eq. (4)
# ---------------------------------------------------------------------------------------------
def test_eq4_paper_case_length():
    """Reference: L_c of eq. (4) = 6.37 m for the disk D_n = 70 mm, sigma = 0.02 (physics-notes
    section 1, [derived]); c_x0 = 0.8275 from eq. (13).  Tolerance 0.01 m (the rounding of 6.37)."""
    c_x0 = drag_coefficient_zero_sigma(DISK)
    assert cs.cavity_length_eq4(D_DISK, c_x0, SIGMA_5) == pytest.approx(6.37, abs=0.01)


@given(diameters, st.floats(0.1, 1.0), sigmas)
def test_eq4_formulae(d_n, c_x0, sigma):
    """Reference: eq. (4) of [P] written out, kappa = 0.96, A = 2.0.  Tolerance 1e-12 relative."""
    assert cs.cavity_max_diameter(d_n, c_x0, sigma) == pytest.approx(
        d_n * math.sqrt(c_x0 * (1 + sigma) / (0.96 * sigma)), rel=1e-12)
    assert cs.cavity_length_eq4(d_n, c_x0, sigma) == pytest.approx(d_n * 2.0 * math.sqrt(c_x0) / sigma, rel=1e-12)


def test_profile_maximum_close_to_eq4_diameter():
    """Consistency of the composite profile with eq. (4): at the paper's section 5 case (disk,
    70 mm, sigma = 0.02) the largest diameter of (6)+(7), 0.4698 m, is within 2 % of D_c of
    eq. (4), 0.4641 m ([derived]: the frontal area S1 of eq. (6) adds to the main part of eq. (7); the coefficients
    alone, sqrt(c_x0) in eq. (7) against sqrt(c_x0 (1+sigma)/kappa) in eq. (4), would make it 3 % smaller;
    docs/physics-cavity.md section 1.1).  Tolerance 2 %."""
    x = np.linspace(0.0, 7.0, 20001)
    d_max = 2 * np.sqrt(cs.section_area(x, D_DISK, DISK, SIGMA_5).max() / math.pi)
    d_c = cs.cavity_max_diameter(D_DISK, drag_coefficient_zero_sigma(DISK), SIGMA_5)
    assert d_max == pytest.approx(d_c, rel=0.02)


# ---------------------------------------------------------------------------------------------
# eqs. (6), (7), (8): the composite profile
# ---------------------------------------------------------------------------------------------
@given(st.floats(-1.0, 20.0), diameters, cone_angles, sigmas)
def test_area_non_negative(x, d_n, beta, sigma):
    """Invariant: S(x) >= 0 everywhere (it is clipped at the closure, 0 ahead of the base)."""
    assert cs.section_area(x, d_n, beta, sigma) >= 0.0


@given(diameters, cone_angles, sigmas)
def test_continuity_at_agreement_section(d_n, beta, sigma):
    """Eq. (7) starts at S_1 = S(x_1), x_1 = D_n ([P] section 3).  Tolerance: 1e-6 relative for a
    step of 1e-9 D_n either side (the slopes are O(S_1 / D_n))."""
    eps = 1e-9 * d_n
    left = cs.section_area(d_n - eps, d_n, beta, sigma)
    right = cs.section_area(d_n + eps, d_n, beta, sigma)
    assert left == pytest.approx(right, rel=1e-6)
    assert cs.section_area(d_n, d_n, beta, sigma) == pytest.approx(cs.agreement_section_area(d_n, beta), rel=1e-14)


@given(st.floats(0.0, 1.0), diameters)
def test_eq8_equals_eq6_at_90_degrees(fraction, d_n):
    """Eq. (8) equals eq. (6) at beta_n = 90 deg (physics-notes section 1, [derived]).
    Reference eq. (6) written out; tolerance 1e-12 relative, just below and at 90 deg."""
    x = fraction * d_n
    assert cs.section_area(x, d_n, math.radians(90.0), 0.02) == pytest.approx(eq6(x, d_n), rel=1e-12)
    assert cs.section_area(x, d_n, math.radians(90.0) - 1e-12, 0.02) == pytest.approx(eq6(x, d_n), rel=1e-9)


@pytest.mark.parametrize("beta_deg", [30.0, 40.0, 60.0, 80.0])
def test_frontal_part_sharp_cones_is_eq8(beta_deg):
    """30-90 deg: the frontal part is eq. (8) of [P] (written out here).  Tolerance 1e-12 rel."""
    beta = math.radians(beta_deg)
    for x in (0.0, 0.01, 0.05, 0.1):
        assert cs.section_area(x, 0.1, beta, 0.03) == pytest.approx(eq8(x, 0.1, beta), rel=1e-12)


@pytest.mark.parametrize("beta_deg", [90.0, 120.0, 150.0, 180.0])
def test_frontal_part_blunt_cones_is_eq6(beta_deg):
    """90-180 deg: the frontal part is eq. (6) of [P], independent of beta.  Tolerance 1e-12 rel."""
    beta = math.radians(beta_deg)
    for x in (0.0, 0.01, 0.05, 0.1):
        assert cs.section_area(x, 0.1, beta, 0.03) == pytest.approx(eq6(x, 0.1), rel=1e-12)


@pytest.mark.parametrize("beta_deg", [40.0, 120.0, 180.0])
def test_main_part_is_eq7(beta_deg):
    """x > x_1: eq. (7) of [P] written out (c_x0 of eq. (13)).  Tolerance 1e-12 relative."""
    beta = math.radians(beta_deg)
    d_n = D_DISK * equivalent_disk_ratio(beta)
    c_x0 = drag_coefficient_zero_sigma(beta)
    s_1 = cs.agreement_section_area(d_n, beta)
    for x in (0.2, 1.0, 3.0, 5.0, 6.0):
        assert cs.section_area(x, d_n, beta, SIGMA_5) == pytest.approx(eq7(x, d_n, c_x0, SIGMA_5, s_1), rel=1e-12)


@given(diameters, cone_angles, sigmas)
def test_eq7_parabola_landmarks(d_n, beta, sigma):
    """Eq. (7) is a parabola in xi = x - x_1 with its maximum at xi = L_c/2 and S = S_1 again at
    xi = L_c (L_c of eq. (4)), physics-notes section 1 [derived].  Tolerances 1e-9 relative."""
    c_x0 = drag_coefficient_zero_sigma(beta)
    length = cs.cavity_length_eq4(d_n, c_x0, sigma)
    s_1 = cs.agreement_section_area(d_n, beta)
    assert cs.section_area(d_n + length, d_n, beta, sigma) == pytest.approx(s_1, rel=1e-9)
    assert cs.section_area_slope(d_n + length / 2, d_n, beta, sigma) == pytest.approx(0.0, abs=1e-12 * s_1 / d_n)


@given(diameters, cone_angles, sigmas, st.floats(0.0, 1.2))
def test_slope_matches_finite_difference(d_n, beta, sigma, fraction):
    """section_area_slope = dS/dx of section_area (central difference, step 1e-6 x_c).  Tolerance:
    1e-5 of the largest slope (points within two steps of the jumps at 0, x_1, closure are skipped)."""
    closure = cs.closure_length(d_n, beta, sigma)
    x = fraction * closure
    h = 1e-6 * closure
    assume(x >= 2 * h and abs(x - d_n) >= 2 * h and abs(x - closure) >= 2 * h)
    numeric = (cs.section_area(x + h, d_n, beta, sigma) - cs.section_area(x - h, d_n, beta, sigma)) / (2 * h)
    scale = abs(cs.section_area_slope(d_n * 0.999999, d_n, beta, sigma)) + abs(cs.section_area_slope(closure * 0.999, d_n, beta, sigma))
    assert cs.section_area_slope(x, d_n, beta, sigma) == pytest.approx(numeric, abs=1e-5 * scale)


def test_zero_ahead_of_cavitator_and_behind_closure():
    """S = 0 for x < 0 and beyond the closure (definition of the composite profile)."""
    closure = cs.closure_length(D_DISK, DISK, SIGMA_5)
    assert cs.section_area(-0.01, D_DISK, DISK, SIGMA_5) == 0.0
    assert cs.section_area(closure * 1.0001, D_DISK, DISK, SIGMA_5) == 0.0
    assert cs.section_area(closure * 0.999, D_DISK, DISK, SIGMA_5) > 0.0
    assert cs.section_radius(1.0, D_DISK, DISK, SIGMA_5) == pytest.approx(
        math.sqrt(cs.section_area(1.0, D_DISK, DISK, SIGMA_5) / math.pi), rel=1e-15)


def test_vectorised_shapes():
    x = np.linspace(-1.0, 8.0, 50).reshape(5, 10)
    assert cs.section_area(x, D_DISK, DISK, SIGMA_5).shape == (5, 10)
    assert isinstance(cs.section_area(1.0, D_DISK, DISK, SIGMA_5), float)
    assert cs.axis_offset_lift(x, D_DISK, DISK, SIGMA_5, 0.1).shape == (5, 10)
    assert cs.axis_offset_gravity(x, 120.0, SIGMA_5).shape == (5, 10)


# ---------------------------------------------------------------------------------------------
# closure
# ---------------------------------------------------------------------------------------------
@given(diameters, cone_angles, sigmas)
def test_closure_is_the_zero_of_the_profile(d_n, beta, sigma):
    """closure_length is where eq. (7) reaches S = 0: |S(x_c)| below 1e-9 S_1 (unclipped eq. (7)
    written out) and x_c beyond x_1 + L_c (eq. (7) is back to S_1 > 0 there)."""
    closure = cs.closure_length(d_n, beta, sigma)
    c_x0 = drag_coefficient_zero_sigma(beta)
    s_1 = cs.agreement_section_area(d_n, beta)
    assert abs(eq7(closure, d_n, c_x0, sigma, s_1)) < 1e-9 * s_1
    assert closure > d_n + cs.cavity_length_eq4(d_n, c_x0, sigma)


def test_closure_length_paper_case_sharp_cone_is_longer():
    """Documented consequence of eq. (8): the 40 deg cone equivalent to the 70 mm disk closes at
    6.82 m, longer than the disk's 6.576 m. Both are regression values, measured 2026-12-12 (the model's
    own closure lengths; docs/physics-cavity.md has only "about 6.57 m" for the disk, and the paper's
    L_c = 6.565 m is test_paper_tables.py's reference); that the cone closes the root of eq. (7) is
    test_closure_is_the_zero_of_the_profile. Tolerance 0.01 m / 0.001 m."""
    beta = math.radians(40.0)
    assert cs.closure_length(D_DISK * equivalent_disk_ratio(beta), beta, SIGMA_5) == pytest.approx(6.82, abs=0.01)
    assert cs.closure_length(D_DISK, DISK, SIGMA_5) == pytest.approx(6.576, abs=0.001)


# ---------------------------------------------------------------------------------------------
# eqs. (9), (10): axis offsets
# ---------------------------------------------------------------------------------------------
@given(diameters, cone_angles, sigmas, st.floats(-1.0, 1.0), st.floats(1.0, 200.0))
def test_offsets_vanish_at_cavitator(d_n, beta, sigma, c_y, speed):
    """Both axis offsets are 0 at the cavitator (x = 0) and ahead of it (physics-notes section 1)."""
    assert cs.axis_offset_lift(0.0, d_n, beta, sigma, c_y) == 0.0
    assert cs.axis_offset_lift(-0.5, d_n, beta, sigma, c_y) == 0.0
    assert cs.axis_offset_gravity(0.0, speed, sigma) == 0.0
    assert cs.axis_offset_gravity(-0.5, speed, sigma) == 0.0


@given(st.floats(0.0, 20.0), st.floats(1.0, 200.0), sigmas, st.floats(0.5, 20.0))
def test_eq10_dimensional_form(x, speed, sigma, length):
    """Reference: eq. (10) as printed, h_g = L_c (1+sigma) xbar^2 / (3 Fr_l^2), xbar = x/L_c,
    Fr_l = V / sqrt(g L_c), for any L_c; equal to the dimensional form (1+sigma) g x^2/(3 V^2)
    (physics-notes section 1).  Tolerance 1e-12 relative (+1e-300 absolute at x = 0)."""
    g = 9.81
    froude = speed / math.sqrt(g * length)
    printed = length * (1 + sigma) * (x / length) ** 2 / (3 * froude ** 2)
    assert cs.axis_offset_gravity(x, speed, sigma, g) == pytest.approx(printed, rel=1e-12, abs=1e-300)
    assert cs.axis_offset_gravity(x, speed, sigma, g) >= 0.0  # the axis floats up (+y_E)


@given(st.floats(1.0, 5.0), diameters, cone_angles, sigmas, st.floats(-1.0, 1.0))
def test_eq9_as_printed_behind_frontal_part(factor, d_n, beta, sigma, c_y):
    """Reference: eq. (9) as printed, -gamma c_y R_n (0.46 - sigma + 2 x/L_c), for x >= x_1 (the
    reading documented in axis_offset_lift).  Tolerance 1e-12 relative."""
    x = factor * d_n
    gamma = equivalent_disk_ratio(beta)
    length = cs.cavity_length_eq4(d_n, drag_coefficient_zero_sigma(beta), sigma)
    printed = -gamma * c_y * d_n / 2 * (0.46 - sigma + 2 * x / length)
    assert cs.axis_offset_lift(x, d_n, beta, sigma, c_y) == pytest.approx(printed, rel=1e-12, abs=1e-300)


@given(st.floats(0.0, 1.0), diameters, cone_angles, sigmas, st.floats(-1.0, 1.0))
def test_eq9_frontal_ramp_continuous(fraction, d_n, beta, sigma, c_y):
    """Within 0..x_1 the lift offset is the linear ramp to h_f(x_1), continuous at x_1."""
    h_1 = cs.axis_offset_lift(d_n, d_n, beta, sigma, c_y)
    assert cs.axis_offset_lift(fraction * d_n, d_n, beta, sigma, c_y) == pytest.approx(fraction * h_1, rel=1e-12, abs=1e-300)
    assert cs.axis_offset_lift(d_n * (1 - 1e-12), d_n, beta, sigma, c_y) == pytest.approx(h_1, rel=1e-9, abs=1e-300)


def test_eq9_sign_opposite_to_lift_and_momentum_evidence():
    """The axis moves opposite to the cavitator lift.  Evidence for the constant term (see
    axis_offset_lift): the slender-body momentum balance dh/dx = -c_y S_n / (2 S(x)) integrated
    over the frontal part of the disk gives h(x_1) = -0.456 c_y R_n ([derived] here with the
    profile (6)); eq. (9) at x_1 gives -0.462 c_y R_n.  Tolerance 2 % between the two."""
    from scipy.integrate import quad

    r_n = D_DISK / 2
    s_n = math.pi * r_n ** 2
    momentum, _ = quad(lambda x: -s_n / (2 * cs.section_area(x, D_DISK, DISK, SIGMA_5)), 0.0, D_DISK)
    h_1 = cs.axis_offset_lift(D_DISK, D_DISK, DISK, SIGMA_5, 1.0)
    assert momentum / r_n == pytest.approx(-0.456, abs=0.001)
    assert h_1 == pytest.approx(momentum, rel=0.02)
    assert cs.axis_offset_lift(3.0, D_DISK, DISK, SIGMA_5, 0.1) < 0.0
    assert cs.axis_offset_lift(3.0, D_DISK, DISK, SIGMA_5, -0.1) > 0.0


# ---------------------------------------------------------------------------------------------
# errors
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("call, pattern", [
    pytest.param(lambda: cs.section_area(float("nan"), 0.07, DISK, 0.02),
                 r"^section_area: x = nan is not finite$", id="section_area-x-nan"),
    pytest.param(lambda: cs.section_area(1.0, -0.07, DISK, 0.02),
                 r"^section_area: base_diameter = -0\.07 is outside the valid range \(0, inf\] m$",
                 id="section_area-base_diameter"),
    pytest.param(lambda: cs.section_area(1.0, 0.07, math.radians(20.0), 0.02),
                 r"^section_area: cone_angle = 20\.0 is outside the valid range \[30, 180\] deg$",
                 id="section_area-cone_angle"),
    pytest.param(lambda: cs.section_area(1.0, 0.07, DISK, 0.0),
                 r"^section_area: sigma = 0\.0 is outside the valid range \(0, 0\.2\]$", id="section_area-sigma-0"),
    pytest.param(lambda: cs.section_area(1.0, 0.07, DISK, 0.5),
                 r"^section_area: sigma = 0\.5 is outside the valid range \(0, 0\.2\]$", id="section_area-sigma-0.5"),
    pytest.param(lambda: cs.closure_length(0.07, DISK, float("nan")),
                 r"^closure_length: sigma = nan is not finite \(valid range \(0, 0\.2\]\)$", id="closure_length-sigma-nan"),
    pytest.param(lambda: cs.cavity_max_diameter(0.07, 0.0, 0.02),
                 r"^cavity_max_diameter: c_x0 = 0\.0 is outside the valid range \(0, 2\]$", id="cavity_max_diameter"),
    pytest.param(lambda: cs.cavity_length_eq4(0.0, 0.8, 0.02),
                 r"^cavity_length_eq4: base_diameter = 0\.0 is outside the valid range \(0, inf\] m$",
                 id="cavity_length_eq4"),
    # the place is the public function that was called (mended 2026-12-12: it was the inner helper)
    pytest.param(lambda: cs.axis_offset_lift(1.0, 0.07, DISK, 0.02, float("inf")),
                 r"^axis_offset_lift: lift_coefficient = inf is not finite$", id="axis_offset_lift"),
    pytest.param(lambda: cs.axis_offset_gravity(1.0, -3.0, 0.02),
                 r"^axis_offset_gravity: speed = -3\.0 is outside the valid range \(0, inf\] m/s$",
                 id="axis_offset_gravity"),
])
def test_bad_input_raises_parameter_error(call, pattern):
    """Bad input: ParameterError (a ValueError) whose whole message names the place, the argument, its
    value and (finite values) the valid range of the function (checks.py's format; non-finite values
    carry no range, test_checks.py's strict xfail)."""
    with pytest.raises(ParameterError, match=pattern) as info:
        call()
    assert isinstance(info.value, ValueError)


def test_error_message_names_range_and_place():
    with pytest.raises(ParameterError, match=r"section_area: sigma = 0\.5 is outside the valid range \(0, 0\.2\]"):
        cs.section_area(1.0, 0.07, DISK, 0.5)


def test_cone_angle_bounds_accept_round_off():
    """math.radians(30.0) is 29.999999999999996 deg after np.degrees: accepted at the bound (the
    paper's range is 30-180 deg inclusive, eq. (13)), giving eq. (8) with tan(15 deg)."""
    beta = math.radians(30.0)
    assert cs.section_area(0.05, 0.1, beta, 0.03) == pytest.approx(eq8(0.05, 0.1, beta), rel=1e-12)
    assert cs.closure_length(0.1, beta, 0.03) > 0.0
    with pytest.raises(ParameterError, match="cone_angle"):
        cs.section_area(0.05, 0.1, math.radians(29.99), 0.03)


def test_section_radius_error_names_section_radius():
    # Review of 2026-12-12: the error named section_area, which the caller never called.
    with pytest.raises(ParameterError, match=r"^section_radius: sigma = 0.0 is outside the valid range \(0, 0.2\]"):
        cs.section_radius(1.0, 0.07, math.pi, 0.0)
    with pytest.raises(ParameterError, match=r"^section_radius: x = nan is not finite"):
        cs.section_radius(math.nan, 0.07, math.pi, 0.02)


def test_steady_cavity_volume_is_the_profiles_integral():
    # Reference: the integral of section_area (eqs. 6-8) over [0, closure_length], by scipy's adaptive quadrature
    # (the trapezoid rule of 201 points the simulation uses: relative error < 1e-4); the tank's disk at sigma 0.035
    # (docs/rig-runs.md section 26: 99.7 l, 15 % above the ellipsoid on eq. (4)'s D_c and L_c, 86.7 l, that the
    # twin-vortex fit used until 2026-12-13; the fit now uses this volume).
    from scipy.integrate import quad

    from supercav_fmu.cavity_steady import closure_length, section_area, steady_cavity_volume
    from supercav_fmu.ventilation import PAPER_TANK_RIG_CASE, calibration_cavity_volume

    for cone in (math.radians(40.0), math.pi):
        length = closure_length(0.05, cone, 0.035)
        exact, _ = quad(lambda x: float(section_area(x, 0.05, cone, 0.035)), 0.0, float(length), limit=200)
        assert steady_cavity_volume(0.05, cone, 0.035) == pytest.approx(exact, rel=1e-4)
    assert steady_cavity_volume(0.05, math.pi, 0.035) == pytest.approx(0.0997, abs=5e-4)
    assert calibration_cavity_volume(PAPER_TANK_RIG_CASE) == steady_cavity_volume(0.05, math.pi, 0.035)
