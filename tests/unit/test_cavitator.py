"""Unit tests of supercav_fmu.cavitator: coefficients, ranges and errors, the 3-D force.

Values here are the formulas' own (algebra); the paper's tables are compared in
tests/acceptance/test_paper_tables.py.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from supercav_fmu import cavitator as cav
from supercav_fmu.checks import ParameterError
from supercav_fmu.friction import skin_friction_coefficient
from supercav_fmu.water import Water

WATER = Water(density=1000.0, kinematic_viscosity=1.0e-6)
DEG = math.pi / 180.0

cone_angles = st.floats(min_value=30.0, max_value=179.0).map(math.radians)
rotary_angles = st.floats(min_value=-20.0, max_value=20.0).map(math.radians)
sigmas = st.floats(min_value=0.0, max_value=0.2)


def rotation_z(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rotation_x(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


# ------------------------------------------------------------------------------------------------
# coefficients
# ------------------------------------------------------------------------------------------------

def test_c_x0_formula_points():
    # eq. (13): u = beta/360 - 0.25 = 0 at 90 deg -> 0.5 exactly; at 180 deg u = 0.25 -> 0.8275
    assert cav.drag_coefficient_zero_sigma(90 * DEG) == pytest.approx(0.5, abs=1e-14)
    assert cav.drag_coefficient_zero_sigma(math.pi) == pytest.approx(0.8275, abs=1e-14)


def test_lift_slope_cubic_has_corrected_sign():
    # eq. (2) with -2.05e-7 b^3 (sign correction, see module docstring): b = 100 deg
    expected = -2.05e-7 * 100 ** 3 + 1.355e-4 * 100 ** 2 - 3.325e-2 * 100 + 2.0
    assert cav.lift_slope_zero_sigma(100 * DEG) == pytest.approx(expected, rel=1e-12)


def test_disk_lift_slope_is_the_disk_value_and_step_is_small():
    assert cav.lift_slope_zero_sigma(math.pi) == cav.DISK_LIFT_SLOPE_ZERO_SIGMA == -0.783
    near_disk = cav.lift_slope_zero_sigma(math.pi - 1e-6)
    # documented step at the disk end: the cubic's own residual there (-0.7904 vs -0.783)
    assert abs(near_disk - (-0.783)) == pytest.approx(0.0074, abs=2e-4)


def test_equivalent_disk_ratio_and_base_diameter():
    assert cav.equivalent_disk_ratio(math.pi) == pytest.approx(1.0)
    beta = 60 * DEG
    assert cav.base_diameter_for_equivalent_disk(0.07, beta) == pytest.approx(
        0.07 * math.sqrt(0.8275 / cav.drag_coefficient_zero_sigma(beta)))
    # equivalence (eq. 5): D_n^2 c_x0 is the same for every cone
    for beta_deg in (30, 45, 100, 170):
        b = beta_deg * DEG
        d = cav.base_diameter_for_equivalent_disk(0.07, b)
        assert d ** 2 * cav.drag_coefficient_zero_sigma(b) == pytest.approx(0.07 ** 2 * 0.8275)


def test_generatrix_length():
    assert cav.generatrix_length(0.1, math.pi) == pytest.approx(0.05)  # disk: radius
    assert cav.generatrix_length(0.1, 60 * DEG) == pytest.approx(0.1)  # sin 30 deg = 1/2


def test_critical_angle_is_root_and_lift_vanishes_there():
    beta_cr = cav.critical_cone_angle()
    assert 80 * DEG < beta_cr < 90 * DEG
    assert abs(cav.lift_slope_zero_sigma(beta_cr)) < 1e-12
    assert cav.lift_slope_zero_sigma(beta_cr - 1 * DEG) > 0 > cav.lift_slope_zero_sigma(beta_cr + 1 * DEG)
    assert cav.lift_coefficient(beta_cr, 0.02, 15 * DEG) == pytest.approx(0.0, abs=1e-12)


def test_crossover_is_where_cone_equals_disk_efficiency():
    beta_x = cav.efficiency_crossover_angle()
    assert abs(cav.efficiency(beta_x)) == pytest.approx(abs(cav.efficiency(math.pi)), rel=1e-10)
    assert cav.efficiency_relative_to_disk(beta_x - 2 * DEG) > 1.0 > cav.efficiency_relative_to_disk(beta_x + 2 * DEG)


def test_drag_coefficient_parts():
    beta, sigma, delta, reynolds = 40 * DEG, 0.02, 10 * DEG, 2e7
    c_y = cav.lift_coefficient(beta, sigma, delta)
    assert c_y == pytest.approx(cav.lift_slope_zero_sigma(beta) * 1.02 * delta)  # eq. (1)
    without = cav.drag_coefficient(beta, sigma, delta)
    assert without == pytest.approx(cav.drag_coefficient_zero_sigma(beta) * 1.02 + c_y * math.sin(delta))  # (12)+(3)
    with_friction = cav.drag_coefficient(beta, sigma, delta, reynolds)
    assert with_friction - without == pytest.approx(skin_friction_coefficient(reynolds) / math.sin(20 * DEG))  # (11)
    assert cav.drag_coefficient(beta, sigma, delta, reynolds, friction="ittc-1957") - without == pytest.approx(
        skin_friction_coefficient(reynolds, "ittc-1957") / math.sin(20 * DEG))


def test_disk_has_no_friction_term():
    assert cav.friction_drag_coefficient(math.pi, 4e6) == 0.0
    assert cav.drag_coefficient(math.pi, 0.02, 0.0, 4e6) == pytest.approx(0.8275 * 1.02)


def test_inclined_disk_drag_decreases_and_sharp_cone_drag_increases():
    # eq. (3): c_y sin(delta) has the sign of c_y0^delta
    assert cav.drag_coefficient(math.pi, 0.02, 10 * DEG) < cav.drag_coefficient(math.pi, 0.02, 0.0)
    assert cav.drag_coefficient(40 * DEG, 0.02, 10 * DEG) > cav.drag_coefficient(40 * DEG, 0.02, 0.0)


def test_zero_rotation_drag_sums_its_parts():
    diameter, beta = 0.1389, 40 * DEG
    drag = cav.cavitator_drag_zero_rotation(diameter, beta, 120.0, 0.02, WATER)
    q_area = 0.5 * 1000 * 120 ** 2 * math.pi * diameter ** 2 / 4
    reynolds = 120 * diameter / 2 / math.sin(beta / 2) / 1e-6
    assert drag.pressure == pytest.approx(q_area * cav.drag_coefficient_zero_sigma(beta) * 1.02)
    assert drag.friction == pytest.approx(q_area * skin_friction_coefficient(reynolds) / math.sin(beta / 2))
    assert drag.total == pytest.approx(drag.pressure + drag.friction)


# ------------------------------------------------------------------------------------------------
# ranges and errors
# ------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("beta_deg", [29.9, 180.1, -10.0])
def test_cone_angle_out_of_range(beta_deg):
    with pytest.raises(ParameterError) as info:
        cav.drag_coefficient_zero_sigma(math.radians(beta_deg))
    message = str(info.value)
    assert "drag_coefficient_zero_sigma" in message and "cone_angle" in message
    assert "[30, 180] deg" in message


def test_cavitator_cone_angle_bounds_accept_round_off():
    # math.radians(30) -> 29.999999999999996 deg on the way back: must be accepted
    assert cav.lift_slope_zero_sigma(math.radians(30.0)) == pytest.approx(1.118915)
    assert cav.drag_coefficient_zero_sigma(math.radians(180.0)) == pytest.approx(0.8275)


def test_nan_is_rejected():
    with pytest.raises(ParameterError, match="not finite"):
        cav.lift_coefficient(40 * DEG, 0.02, math.nan)


def test_rotary_angle_out_of_range_raises_by_default():
    with pytest.raises(ParameterError) as info:
        cav.lift_coefficient(40 * DEG, 0.02, 21 * DEG)
    assert "lift_coefficient: delta" in str(info.value) and "[-20, 20] deg" in str(info.value)


def test_clip_policy_saturates():
    beta = 40 * DEG
    assert cav.lift_coefficient(beta, 0.02, 35 * DEG, on_out_of_range="clip") == pytest.approx(
        cav.lift_coefficient(beta, 0.02, 20 * DEG))
    assert cav.drag_coefficient(beta, 0.02, -35 * DEG, on_out_of_range="clip") == pytest.approx(
        cav.drag_coefficient(beta, 0.02, -20 * DEG))
    assert cav.lift_coefficient(beta, -0.5, 5 * DEG, on_out_of_range="clip") == pytest.approx(
        cav.lift_coefficient(beta, 0.0, 5 * DEG))


def _set_cone_angle(value):
    cavitator = cav.Cavitator(0.1, 40 * DEG)
    cavitator.cone_angle = value


@pytest.mark.parametrize("call, pattern", [
    pytest.param(lambda: cav.lift_coefficient(40 * DEG, 0.02, 0.0, on_out_of_range="ignore"),
                 r"^lift_coefficient: on_out_of_range = 'ignore' is not one of \['raise', 'clip', 'extrapolate'\]$",
                 id="lift_coefficient-policy"),
    pytest.param(lambda: cav.lift_coefficient(40 * DEG, -0.01, 0.0),
                 r"^lift_coefficient: sigma = -0\.01 is outside the valid range \[0, 1\]$", id="lift_coefficient-sigma"),
    pytest.param(lambda: cav.Cavitator(0.0, 40 * DEG),
                 r"^Cavitator: base_diameter = 0\.0 is outside the valid range \(0, inf\] m$", id="Cavitator-base_diameter"),
    pytest.param(lambda: cav.Cavitator(0.1, 40 * DEG, friction="none"),
                 r"^Cavitator: friction = 'none' is not one of \['prandtl-schlichting', 'ittc-1957', 'blasius'\]$",
                 id="Cavitator-friction"),
    pytest.param(lambda: _set_cone_angle(10 * DEG),
                 r"^Cavitator\.cone_angle: cone_angle = 10\.0 is outside the valid range \[30, 180\] deg$",
                 id="Cavitator.cone_angle"),
])
def test_bad_input_message_names_place_argument_value_and_range(call, pattern):
    # reference: checks.py's message (the cone angle in deg, as the user knows it)
    with pytest.raises(ParameterError, match=pattern):
        call()


# ------------------------------------------------------------------------------------------------
# the force vector
# ------------------------------------------------------------------------------------------------

def cone40():
    return cav.Cavitator.equivalent_to_disk(0.07, 40 * DEG)


def test_aligned_inflow_gives_pure_drag():
    c = cone40()
    loads = c.loads([120.0, 0.0, 0.0], 0.02, 0.0, 0.0, WATER)
    q_area = 0.5 * 1000 * 120 ** 2 * c.base_area
    expected = c.drag_zero_rotation(120.0, 0.02, WATER).total
    np.testing.assert_allclose(loads.force, [-expected, 0.0, 0.0], rtol=1e-12, atol=1e-9)
    assert loads.lift == 0.0 and not np.any(loads.lift_direction)
    assert loads.drag == pytest.approx(q_area * loads.drag_coefficient)


def test_sign_convention_cone_lifts_to_its_axis_disk_away():
    # docs/architecture.md: delta_z > 0 turns the nose up; a sharp cone lifts up, the disk down
    up = 5 * DEG
    assert cone40().force([120.0, 0, 0], 0.02, up, 0.0, WATER)[1] > 0
    disk = cav.Cavitator(0.07, math.pi)
    assert disk.force([120.0, 0, 0], 0.02, up, 0.0, WATER)[1] < 0
    # delta_y > 0 turns the nose to port (-z): the cone's lateral force goes to -z
    assert cone40().force([120.0, 0, 0], 0.02, 0.0, up, WATER)[2] < 0


def test_symmetry_in_plus_minus_delta():
    c = cone40()
    plus = c.force([120.0, 0, 0], 0.02, 8 * DEG, 0.0, WATER)
    minus = c.force([120.0, 0, 0], 0.02, -8 * DEG, 0.0, WATER)
    assert plus[0] == pytest.approx(minus[0])
    assert plus[1] == pytest.approx(-minus[1])


def test_lift_vanishes_at_critical_angle():
    c = cav.Cavitator(0.09, cav.critical_cone_angle())
    loads = c.loads([120.0, 0, 0], 0.02, 12 * DEG, 0.0, WATER)
    assert abs(loads.lift) < 1e-9 * loads.drag


def test_disk_is_same_code_path():
    disk = cav.Cavitator(0.07, math.pi)
    assert disk.is_disk
    loads = disk.loads([120.0, 0, 0], 0.02, 0.0, 0.0, WATER)
    assert loads.drag == pytest.approx(0.5 * 1000 * 120 ** 2 * math.pi * 0.07 ** 2 / 4 * 0.8275 * 1.02)


def test_body_incidence_equals_cavitator_rotation_rotated():
    # F(R v, R e_n) = R F(v, e_n): an inflow at angle of attack alpha with delta_z = 0 is the
    # rotated picture of the axial inflow with delta_z = alpha
    c, alpha, speed = cone40(), 6 * DEG, 110.0
    rotated_inflow = c.force(speed * rotation_z(-alpha) @ np.array([1.0, 0, 0]), 0.03, 0.0, 0.0, WATER)
    rotated_axis = c.force([speed, 0.0, 0.0], 0.03, alpha, 0.0, WATER)
    np.testing.assert_allclose(rotated_inflow, rotation_z(-alpha) @ rotated_axis, rtol=1e-10, atol=1e-8)


def test_force_continuous_at_aligned_axis():
    c = cone40()
    aligned = c.force([120.0, 0, 0], 0.02, 0.0, 0.0, WATER)
    tiny = c.force([120.0, 0, 0], 0.02, 1e-9, 0.0, WATER)
    np.testing.assert_allclose(tiny, aligned, rtol=1e-8, atol=1e-3)  # N, against 24 kN


def test_zero_velocity_gives_zero_force():
    np.testing.assert_array_equal(cone40().force([0.0, 0.0, 0.0], 0.02, 0.1, 0.0, WATER), np.zeros(3))


def test_inclination_beyond_20_deg():
    c = cone40()
    with pytest.raises(ParameterError, match="inclination"):
        c.force(120.0 * rotation_z(-10 * DEG) @ np.array([1.0, 0, 0]), 0.02, 15 * DEG, 0.0, WATER)
    clipped = cav.Cavitator(c.base_diameter, c.cone_angle, on_out_of_range="clip")
    loads = clipped.loads(120.0 * rotation_z(-10 * DEG) @ np.array([1.0, 0, 0]), 0.02, 15 * DEG, 0.0, WATER)
    assert loads.inclination == pytest.approx(20 * DEG)
    assert np.all(np.isfinite(loads.force))


def test_cone_angle_is_mutable():
    c = cone40()
    before = c.drag_zero_rotation(120.0, 0.02, WATER).total
    c.cone_angle = 90 * DEG
    assert c.cone_angle == pytest.approx(90 * DEG)
    assert c.drag_zero_rotation(120.0, 0.02, WATER).total > before  # blunter: more pressure drag
    # the cached coefficients of the time loop follow the new angle
    loads = c.loads([120.0, 0, 0], 0.02, 7 * DEG, 0.0, WATER)
    reynolds = cav.generatrix_reynolds(c.base_diameter, 90 * DEG, 120.0, 1e-6)
    assert loads.drag_coefficient == pytest.approx(cav.drag_coefficient(90 * DEG, 0.02, 7 * DEG, reynolds))
    assert loads.lift_coefficient == pytest.approx(cav.lift_coefficient(90 * DEG, 0.02, 7 * DEG))
    with pytest.raises(AttributeError):
        c.base_diameter = 0.2


def test_reynolds_outside_friction_range():
    # Prandtl-Schlichting is accepted for Re >= 1e5; at 1 m/s the 40 deg cone has Re ~ 2e5, at 0.2 m/s 4e4
    c = cone40()
    with pytest.raises(ParameterError, match="reynolds"):
        c.force([0.2, 0.0, 0.0], 0.02, 0.0, 0.0, WATER)
    clipped = cav.Cavitator(c.base_diameter, c.cone_angle, on_out_of_range="clip")
    loads = clipped.loads([0.2, 0.0, 0.0], 0.02, 0.0, 0.0, WATER)
    q_area = 0.5 * 1000 * 0.2 ** 2 * c.base_area
    expected = cav.drag_coefficient_zero_sigma(c.cone_angle) * 1.02 + skin_friction_coefficient(1e5) / math.sin(20 * DEG)
    assert loads.drag == pytest.approx(q_area * expected)


# ------------------------------------------------------------------------------------------------
# property tests
# ------------------------------------------------------------------------------------------------

@given(cone_angles, st.floats(min_value=1e-7, max_value=1e-4))
def test_efficiency_is_continuous_on_cones(beta, step):
    # Lipschitz: |d mu / d beta| < 50 per rad on [30, 179] deg (largest, 32 per rad, at 30 deg)
    beta_2 = min(beta + step, 179 * DEG)
    assert abs(cav.efficiency(beta_2) - cav.efficiency(beta)) <= 50.0 * abs(beta_2 - beta) + 1e-15


@given(cone_angles, sigmas, rotary_angles)
def test_lift_odd_drag_even(beta, sigma, delta):
    assert cav.lift_coefficient(beta, sigma, -delta) == pytest.approx(-cav.lift_coefficient(beta, sigma, delta))
    assert cav.drag_coefficient(beta, sigma, -delta) == pytest.approx(cav.drag_coefficient(beta, sigma, delta))


@settings(max_examples=60, deadline=None)
@given(cone_angles, sigmas, st.floats(min_value=-12.0, max_value=12.0), st.floats(min_value=-12.0, max_value=12.0),
       st.floats(min_value=-8.0, max_value=8.0), st.floats(min_value=-8.0, max_value=8.0),
       st.floats(min_value=60.0, max_value=200.0))
def test_force_for_arbitrary_inflow(beta, sigma, dz_deg, dy_deg, pitch_deg, yaw_deg, speed):
    c = cav.Cavitator(0.1, beta)
    direction = rotation_z(math.radians(pitch_deg)) @ np.array(
        [math.cos(math.radians(yaw_deg)), 0.0, math.sin(math.radians(yaw_deg))])
    velocity = speed * direction
    delta_z, delta_y = math.radians(dz_deg), math.radians(dy_deg)
    axis = cav.cavitator_axis(delta_z, delta_y)
    v_hat = velocity / speed
    # within the 20 deg validity of eq. (1) (beyond it the "raise" policy raises, tested elsewhere)
    assume(math.degrees(math.acos(min(1.0, float(np.dot(axis, v_hat))))) < 19.9)
    loads = c.loads(velocity, sigma, delta_z, delta_y, WATER)
    q_area = 0.5 * WATER.density * speed ** 2 * c.base_area
    # the components along -v_hat and normal to it are q S c_x and q S c_y (architecture formula)
    assert -np.dot(loads.force, v_hat) == pytest.approx(q_area * loads.drag_coefficient, rel=1e-9)
    lateral = loads.force - np.dot(loads.force, v_hat) * v_hat
    assert np.linalg.norm(lateral) == pytest.approx(q_area * abs(loads.lift_coefficient), rel=1e-9, abs=1e-6)
    # the force lies in the plane of the inflow and the cavitator axis
    assert abs(np.dot(loads.force, np.cross(axis, v_hat))) <= 1e-9 * np.linalg.norm(loads.force)
    # inclination is the angle between axis and inflow
    assert loads.inclination == pytest.approx(math.acos(min(1.0, np.dot(axis, v_hat))), abs=1e-7)


@settings(max_examples=40, deadline=None)
@given(cone_angles, st.floats(min_value=-15.0, max_value=15.0), st.floats(min_value=0.0, max_value=360.0))
def test_roll_of_the_inflow_rolls_the_force(beta, incidence_deg, roll_deg):
    # axisymmetric cavitator on the body axis (delta_z = delta_y = 0): F(R_x v) = R_x F(v)
    c = cav.Cavitator(0.1, beta)
    velocity = 120.0 * rotation_z(math.radians(incidence_deg)) @ np.array([1.0, 0.0, 0.0])
    roll = rotation_x(math.radians(roll_deg))
    rolled = c.force(roll @ velocity, 0.02, 0.0, 0.0, WATER)
    np.testing.assert_allclose(rolled, roll @ c.force(velocity, 0.02, 0.0, 0.0, WATER), rtol=1e-9, atol=1e-6)


@given(cone_angles, sigmas, rotary_angles, st.floats(min_value=500.0, max_value=1100.0))
def test_force_scales_with_density(beta, sigma, delta, density):
    # Re does not depend on density, so F is proportional to rho (q S scaling)
    c = cav.Cavitator(0.1, beta)
    base = c.force([100.0, 0, 0], sigma, delta, 0.0, Water(density=1000.0))
    scaled = c.force([100.0, 0, 0], sigma, delta, 0.0, Water(density=density))
    np.testing.assert_allclose(scaled, base * density / 1000.0, rtol=1e-12, atol=1e-9)


@given(cone_angles, sigmas, rotary_angles, st.floats(min_value=0.05, max_value=0.3))
def test_force_over_q_s_is_the_coefficient_without_friction_dependence_on_area(beta, sigma, delta, diameter):
    # pressure + lift parts scale with S_n = pi D^2 / 4 exactly; friction through c_f(Re(D))
    c = cav.Cavitator(diameter, beta)
    loads = c.loads([100.0, 0, 0], sigma, delta, 0.0, WATER)
    q_area = 0.5 * 1000.0 * 100.0 ** 2 * math.pi * diameter ** 2 / 4
    reynolds = cav.generatrix_reynolds(diameter, beta, 100.0, 1e-6)
    assert loads.drag / q_area == pytest.approx(cav.drag_coefficient(beta, sigma, delta, reynolds), rel=1e-12)
    assert loads.force[1] / q_area == pytest.approx(cav.lift_coefficient(beta, sigma, delta), rel=1e-9, abs=1e-12)


# ---- degenerate inputs (review of 2026-12-12) -------------------------------------------------------
@pytest.mark.parametrize("delta_z, delta_y, text", [
    (math.nan, 0.0, "cavitator_axis: delta_z = nan is not finite"),
    (0.0, math.inf, "cavitator_axis: delta_y = inf is not finite"),
    (np.array([0.0, math.nan]), 0.0, "cavitator_axis: delta_z = array([ 0., nan]) is not a number"),
])
def test_cavitator_axis_rejects_non_finite_angles(delta_z, delta_y, text):
    # Before the review cavitator.cavitator_axis had no checks: a nan gave a nan axis, an inf raised
    # "math domain error" and an array a TypeError. Now the checks of frames.cavitator_axis.
    with pytest.raises(ParameterError) as info:
        cav.cavitator_axis(delta_z, delta_y)
    assert str(info.value).startswith(text)


@pytest.mark.parametrize("where, call", [
    ("equivalent_disk_ratio", lambda beta: cav.equivalent_disk_ratio(beta)),
    ("base_diameter_for_equivalent_disk", lambda beta: cav.base_diameter_for_equivalent_disk(0.07, beta)),
    ("efficiency", lambda beta: cav.efficiency(beta)),
    ("efficiency_relative_to_disk", lambda beta: cav.efficiency_relative_to_disk(beta)),
    ("lift_coefficient", lambda beta: cav.lift_coefficient(beta, 0.02, 0.05)),
    ("pressure_drag_coefficient", lambda beta: cav.pressure_drag_coefficient(beta, 0.02)),
    ("drag_coefficient", lambda beta: cav.drag_coefficient(beta, 0.02, 0.05)),
    ("generatrix_reynolds", lambda beta: cav.generatrix_reynolds(0.07, beta, 120.0, 1e-6)),
    ("cavitator_drag_zero_rotation", lambda beta: cav.cavitator_drag_zero_rotation(0.07, beta, 120.0, 0.02, WATER)),
])
@pytest.mark.parametrize("cone_angle", [math.nan, 0.1])
def test_cone_angle_error_names_the_function_called(where, call, cone_angle):
    # Review of 2026-12-12: these errors named an inner function the caller never called
    # (drag_coefficient_zero_sigma, lift_slope_zero_sigma, generatrix_length); the value and range are
    # those of eq. (13)'s validity, 30-180 deg.
    with pytest.raises(ParameterError, match=rf"^{where}: cone_angle = .* \[30, 180\] deg"):
        call(cone_angle)


@pytest.mark.parametrize("where, name, value, call", [
    ("cavitator_drag_zero_rotation", "sigma", "nan",
     lambda: cav.cavitator_drag_zero_rotation(0.07, math.pi, 120.0, math.nan, WATER)),
    ("friction_drag_coefficient", "reynolds", "-1.0", lambda: cav.friction_drag_coefficient(math.radians(40.0), -1.0)),
    ("drag_coefficient", "reynolds", "0.0", lambda: cav.drag_coefficient(math.radians(40.0), 0.02, 0.05, reynolds=0.0)),
])
def test_sigma_and_reynolds_errors_name_the_function_called(where, name, value, call):
    # They named pressure_drag_coefficient and skin_friction_coefficient before the review. Reference: the
    # error policy (the function called, the argument passed and its value); the argument of each case exact
    # (the pattern accepted either name for every case before).
    with pytest.raises(ParameterError, match=rf"^{where}: {name} = {re.escape(value)} "):
        call()
