"""Unit tests of supercav_fmu.planing (planing / ricochet of the afterbody on the cavity wall).

Reference relation: Logvinovich's planing formula in the form of Dzielski & Kurdila (2003), J.
Vibration and Control 9, 791-804 ("[DK03]", recalled; physics-notes section 4):
    F = pi rho V^2 R^2 [1 - (D'/(h'+D'))^2] (1+h')/(1+2h') alpha.
No table of published planing forces was available, so the tests check the formula's value by an
independent hand evaluation, its published algebraic limits, and the invariants the model must keep
(zero out of contact, continuity, monotonicity where the formula is monotonic, symmetry around the axis).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

from supercav_fmu import planing
from supercav_fmu.checks import ParameterError

RHO = 1000.0       # [kg/m^3] test value
SPEED = 120.0      # [m/s] paper section 5 speed, a test value here
RADIUS = 0.17      # [m] paper section 5 body radius (D_b = 340 mm), a test value here
SCALE = math.pi * RHO * SPEED ** 2 * RADIUS ** 2   # pi rho V^2 R^2 [N]

immersions = st.floats(1e-6, 0.3)
gaps = st.floats(1e-4, 0.2)
incidences = st.floats(1e-5, 0.2)


def force(h, gap, alpha, model="logvinovich"):
    return planing.planing_normal_force(h, gap, alpha, RADIUS, SPEED, RHO, model=model)


# --- value and published limits ---------------------------------------------------------------

def test_value_matches_hand_evaluation_of_dk03_formula():
    # Reference: [DK03] formula evaluated by hand: h = 0.02 m, Delta = 0.03 m, alpha = 0.02 rad.
    h_rel, gap_rel, alpha = 0.02 / 0.17, 0.03 / 0.17, 0.02
    expected = SCALE * (1.0 - (gap_rel / (h_rel + gap_rel)) ** 2) * (1 + h_rel) / (1 + 2 * h_rel) * alpha
    assert force(0.02, 0.03, alpha) == pytest.approx(expected, rel=1e-12)  # tolerance: round-off


@given(h=immersions, alpha=incidences)
def test_zero_gap_limit(h, alpha):
    # [DK03] with Delta' = 0: the gap factor is 1, F = pi rho V^2 R^2 alpha (1+h')/(1+2h'). Tol: round-off.
    h_rel = h / RADIUS
    assert force(h, 0.0, alpha) == pytest.approx(SCALE * alpha * (1 + h_rel) / (1 + 2 * h_rel), rel=1e-12)


def test_deep_immersion_limit_is_half_the_slender_body_force():
    # [DK03] as h' -> inf: (1+h')/(1+2h') -> 1/2 and the gap factor -> 1, F -> (pi/2) rho V^2 R^2 alpha.
    # Tolerance 1e-3 relative at h' = 1e4 (the remainder is O(1/h')).
    alpha = 0.01
    assert force(1e4 * RADIUS, 0.02, alpha) == pytest.approx(0.5 * SCALE * alpha, rel=1e-3)


@given(alpha=st.floats(1e-6, 1e-3), h=immersions, gap=gaps)
def test_nonlinear_model_reduces_to_linear_for_small_angles(alpha, h, gap):
    # sin(a) cos(a) = a (1 - 2a^2/3 + ...): ratio within 1e-6 for a <= 1e-3.
    ratio = force(h, gap, alpha, "logvinovich-nonlinear") / force(h, gap, alpha)
    assert ratio == pytest.approx(1.0, abs=1e-6)


def test_default_model_is_logvinovich():
    assert planing.DEFAULT_PLANING_MODEL == "logvinovich"
    assert planing.DEFAULT_PLANING_MODEL in planing.PLANING_MODELS


# --- contact, continuity, monotonicity --------------------------------------------------------

@given(h=st.floats(-0.5, 0.0), gap=st.floats(-0.1, 0.2), alpha=st.floats(-1.0, 1.0))
def test_zero_force_out_of_contact(h, gap, alpha):
    assert force(h, gap, alpha) == 0.0
    assert force(h, gap, alpha, "logvinovich-nonlinear") == 0.0


@given(h=immersions, gap=gaps, alpha=st.floats(-1.5, 0.0))
def test_zero_force_when_leaving_the_wall(h, gap, alpha):
    # ASSUMPTION of the module: no suction for alpha <= 0.
    assert force(h, gap, alpha) == 0.0


@given(gap=gaps, alpha=incidences, h=st.floats(1e-9, 1e-5))
def test_continuous_at_zero_immersion_with_a_gap(gap, alpha, h):
    # Gap factor <= 2h'/D', immersion factor <= 1: F <= pi rho V^2 R^2 alpha 2h/Delta -> 0 as h -> 0.
    assert 0.0 <= force(h, gap, alpha) <= SCALE * alpha * 2.0 * h / gap * (1 + 1e-12)


@given(gap=gaps, alpha=incidences, a=st.floats(0.0, 1.0), b=st.floats(0.0, 1.0))
def test_increasing_in_immersion_up_to_the_gap(gap, alpha, a, b):
    # d ln F/dh' = 2D'^2/(h'(h'+2D')(h'+D')) - 1/((1+h')(1+2h')) > 0 for 0 < h' <= D' (derived).
    h1, h2 = sorted((a * gap, b * gap))
    assume(h2 - h1 >= 1e-9 * gap)
    assert force(h1, gap, alpha) < force(h2, gap, alpha)


def test_formula_decreases_with_immersion_at_zero_gap():
    # Property of the published formula (documented): with Delta = 0, (1+h')/(1+2h') decreases.
    hs = np.linspace(0.001, 0.3, 50)
    assert np.all(np.diff(force(hs, 0.0, 0.01)) < 0.0)


@given(h=immersions, gap=gaps, a=st.floats(0.0, 1.5), b=st.floats(0.0, 1.5))
def test_increasing_in_incidence(h, gap, a, b):
    a1, a2 = sorted((a, b))
    assume(a2 - a1 >= 1e-9)
    assert force(h, gap, a1) < force(h, gap, a2)
    if a2 <= math.pi / 4:  # sin a cos a increases up to pi/4
        assert force(h, gap, a1, "logvinovich-nonlinear") < force(h, gap, a2, "logvinovich-nonlinear")


def test_negative_gap_is_treated_as_zero_gap():
    assert force(0.05, -0.02, 0.01) == force(0.05, 0.0, 0.01)


def test_vectorised_matches_scalar():
    hs = np.array([-0.01, 0.0, 0.01, 0.05])
    gaps_ = np.array([0.02, 0.02, 0.03, 0.0])
    vector = force(hs, gaps_, 0.02)
    scalar = [force(float(h), float(g), 0.02) for h, g in zip(hs, gaps_)]
    np.testing.assert_allclose(vector, scalar, rtol=1e-14)


# --- geometry: contact in any direction around the axis ---------------------------------------

def test_contact_on_the_lower_wall():
    # body axis 0.05 m below the cavity axis, R = 0.17, R_c = 0.2: h = 0.05 + 0.17 - 0.2 = 0.02.
    h, e, gap = planing.contact_geometry([0.0, -0.05, 0.0], [1.0, 0.0, 0.0], 0.17, [0.0, 0.0, 0.0], 0.2,
                                         [1.0, 0.0, 0.0])
    assert h == pytest.approx(0.02, abs=1e-15)
    np.testing.assert_allclose(e, [0.0, -1.0, 0.0])
    assert gap == pytest.approx(0.03)
    assert planing.wall_of_contact(e, h) == planing.LOWER_WALL


def test_contact_on_the_upper_and_side_walls():
    h, e, _ = planing.contact_geometry([0.0, 0.06, 0.0], [1.0, 0.0, 0.0], 0.17, [0.0, 0.0, 0.0], 0.2,
                                       [1.0, 0.0, 0.0])
    assert h == pytest.approx(0.03)
    assert planing.wall_of_contact(e, h) == planing.UPPER_WALL
    h, e, _ = planing.contact_geometry([0.0, 0.0, -0.04], [1.0, 0.0, 0.0], 0.17, [0.0, 0.0, 0.0], 0.2,
                                       [1.0, 0.0, 0.0])
    assert planing.wall_of_contact(e, h) == planing.OTHER_WALL
    assert planing.wall_of_contact(e, -0.01) == planing.NO_CONTACT
    assert planing.wall_of_contact([0.0, 0.0, 0.0]) == planing.NO_CONTACT


def test_concentric_sections_have_no_direction():
    h, e, gap = planing.contact_geometry([1.0, 2.0, 3.0], [1.0, 0.0, 0.0], 0.17, [1.0, 2.0, 3.0], 0.2,
                                         [-1.0, 0.0, 0.0])
    assert h == pytest.approx(-0.03)
    np.testing.assert_array_equal(e, [0.0, 0.0, 0.0])


def test_offset_along_the_cavity_axis_is_ignored():
    h1, e1, _ = planing.contact_geometry([0.3, -0.05, 0.0], [1, 0, 0], 0.17, [0, 0, 0], 0.2, [1, 0, 0])
    h0, e0, _ = planing.contact_geometry([0.0, -0.05, 0.0], [1, 0, 0], 0.17, [0, 0, 0], 0.2, [1, 0, 0])
    assert h1 == pytest.approx(h0)
    np.testing.assert_allclose(e1, e0)


def _rotation_about(axis, angle):
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


@settings(max_examples=60)
@given(theta=st.floats(-math.pi, math.pi), offset=st.floats(0.001, 0.1),
       ax=st.floats(-0.3, 0.3), ay=st.floats(-0.3, 0.3))
def test_rotating_the_geometry_rotates_the_contact(theta, offset, ax, ay):
    axis = np.array([1.0, ax, ay]) / math.sqrt(1 + ax * ax + ay * ay)
    normal = np.cross(axis, [0.0, 0.0, 1.0])
    normal /= np.linalg.norm(normal)
    centre = np.array([2.0, -1.0, 0.5])
    point = centre + offset * normal
    rot = _rotation_about(axis, theta)
    h0, e0, g0 = planing.contact_geometry(point, axis, 0.17, centre, 0.2, axis)
    h1, e1, g1 = planing.contact_geometry(centre + rot @ (point - centre), axis, 0.17, centre, 0.2, axis)
    assert h1 == pytest.approx(h0, abs=1e-12)
    assert g1 == pytest.approx(g0)
    np.testing.assert_allclose(e1, rot @ e0, atol=1e-12)
    # the force vector (magnitude from h, direction -e) rotates with the geometry
    f0 = planing.planing_force_vector(force(h0, g0, 0.01), e0)
    f1 = planing.planing_force_vector(force(h1, g1, 0.01), e1)
    np.testing.assert_allclose(f1, rot @ f0, rtol=1e-9, atol=1e-9 * max(1.0, np.linalg.norm(f0)))


def test_contact_geometry_vectorised_over_stations():
    points = np.array([[0.0, -0.05, 0.0], [-0.5, -0.06, 0.01], [-1.0, 0.0, 0.0]])
    centres = np.zeros((3, 3))
    radii = np.array([0.17, 0.16, 0.15])
    cavity = np.array([0.2, 0.2, 0.19])
    h, e, gap = planing.contact_geometry(points, [1, 0, 0], radii, centres, cavity, [1, 0, 0])
    for i in range(3):
        hi, ei, gi = planing.contact_geometry(points[i], [1, 0, 0], radii[i], centres[i], cavity[i], [1, 0, 0])
        assert h[i] == pytest.approx(hi)
        np.testing.assert_allclose(e[i], ei)
        assert gap[i] == pytest.approx(gi)


def test_force_vector_pushes_back_towards_the_axis():
    f = planing.planing_force_vector(100.0, [0.0, -1.0, 0.0], drag=5.0, body_axis_direction=[1.0, 0.0, 0.0])
    np.testing.assert_allclose(f, [-5.0, 100.0, 0.0])


# --- incidence ---------------------------------------------------------------------------------

def test_incidence_adds_the_immersion_rate_term():
    # alpha = body slope - wall slope + (dh/dt)/V
    assert planing.planing_incidence(0.01, 0.004, 0.24, 120.0) == pytest.approx(0.01 - 0.004 + 0.002)


def test_body_slope_positive_when_tail_dips_into_the_lower_wall():
    # nose up by 0.01 rad: going aft the generatrix moves down, towards the lower-wall contact.
    slope = planing.body_slope_in_contact_plane([math.cos(0.01), math.sin(0.01), 0.0], [1.0, 0.0, 0.0],
                                                [0.0, -1.0, 0.0])
    assert slope == pytest.approx(0.01, rel=1e-12)
    assert planing.body_slope_in_contact_plane([1, 0, 0], [1, 0, 0], [0, 0, 0]) == 0.0
    boat_tail = planing.body_slope_in_contact_plane([1, 0, 0], [1, 0, 0], [0, -1, 0], generatrix_slope=-0.05)
    assert boat_tail == pytest.approx(math.atan(-0.05))


# --- drag ---------------------------------------------------------------------------------------

@given(h=immersions, gap=gaps, alpha=incidences)
def test_pressure_drag_is_normal_force_times_sin_incidence(h, gap, alpha):
    drag = planing.planing_drag(h, gap, alpha, RADIUS, SPEED, RHO)
    assert drag == pytest.approx(force(h, gap, alpha) * math.sin(alpha), rel=1e-12)
    assert drag >= 0.0


def test_friction_adds_drag_and_vanishes_out_of_contact():
    pressure = planing.planing_drag(0.02, 0.03, 0.02, RADIUS, SPEED, RHO)
    total = planing.planing_drag(0.02, 0.03, 0.02, RADIUS, SPEED, RHO, kinematic_viscosity=1e-6,
                                 wetted_length_limit=3.5)
    assert total > pressure
    assert planing.planing_drag(-0.01, 0.03, 0.02, RADIUS, SPEED, RHO, kinematic_viscosity=1e-6,
                                wetted_length_limit=3.5) == 0.0


def test_wetted_half_angle_limits():
    assert planing.wetted_half_angle(0.0, 0.03, RADIUS) == 0.0
    # a body far outside the cavity side: the whole section is wetted
    assert planing.wetted_half_angle(10.0, 0.03, RADIUS) == pytest.approx(math.pi)
    small = planing.wetted_half_angle(1e-6, 0.03, RADIUS)
    assert 0.0 < small < 0.05


def test_wetted_area_grows_with_immersion():
    a1 = planing.planing_wetted_area(0.01, 0.03, 0.02, RADIUS, 3.5)
    a2 = planing.planing_wetted_area(0.02, 0.03, 0.02, RADIUS, 3.5)
    assert 0.0 < a1 < a2


# --- errors ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("kwargs, name", [
    ({"body_radius": -0.1}, "body_radius"),
    ({"density": 0.0}, "density"),
    ({"speed": -1.0}, "speed"),
    ({"incidence": 2.0}, "incidence"),
    ({"immersion": float("nan")}, "immersion"),
])
def test_bad_input_raises_parameter_error_naming_the_argument(kwargs, name):
    args = dict(immersion=0.01, gap=0.02, incidence=0.01, body_radius=0.17, speed=120.0, density=1000.0)
    args.update(kwargs)
    with pytest.raises(ParameterError, match=f"planing_normal_force: {name}"):
        planing.planing_normal_force(**args)


def test_unknown_model_and_bad_vectors_raise():
    with pytest.raises(ParameterError, match="model"):
        force(0.01, 0.02, 0.01, model="paryshev")
    with pytest.raises(ParameterError, match="cavity_axis_direction"):
        planing.contact_geometry([0, 0, 0], [1, 0, 0], 0.17, [0, 0, 0], 0.2, [0, 0, 0])
    with pytest.raises(ParameterError, match="speed"):
        planing.planing_incidence(0.0, 0.0, 0.0, 0.0)
    with pytest.raises(ParameterError, match="wetted_length_limit"):
        planing.planing_drag(0.01, 0.02, 0.01, 0.17, 120.0, 1000.0, kinematic_viscosity=1e-6)
    with pytest.raises(ParameterError, match=r"^wall_of_contact: threshold = 0\.0 is outside the valid range "
                                             r"\(0, 1\]$"):
        planing.wall_of_contact([0, -1, 0], threshold=0.0)


@given(theta=st.floats(-0.1, 0.1))
def test_incidence_of_steady_attack_and_of_sliding_along_the_own_axis(theta):
    # Geometric checks of the planing_incidence convention (derived, module docstring):
    # (a) velocity along the cavity axis, body pitched by theta: alpha = body slope - wall slope;
    # (b) body sliding along its own tilted axis: body slope + (v . e)/V = 0 (no impingement).
    cavity_axis = np.array([-1.0, 0.0, 0.0])          # aft tangent
    body_axis = np.array([math.cos(theta), math.sin(theta), 0.0])
    e = np.array([0.0, -1.0, 0.0])                     # lower-wall contact
    slope = planing.body_slope_in_contact_plane(body_axis, cavity_axis, e)
    assert planing.planing_incidence(slope, 0.002, 0.0, SPEED) == pytest.approx(theta - 0.002, abs=1e-12)
    v_transom = SPEED * body_axis
    sliding = planing.planing_incidence(slope, 0.0, float(v_transom @ e), SPEED)
    # theta - sin(theta) = O(theta^3): zero to the order of the linearised (v . e)/V term
    assert sliding == pytest.approx(theta - math.sin(theta), abs=1e-12)
    assert abs(sliding) <= abs(theta) ** 3 / 6 + 1e-15


# --- model "logvinovich-unsteady": the momentum (impulse) form ---------------------------------
# Reference relation (module docstring, DERIVED from slender-body momentum theory, [Z78], with the
# added mass implied by the [DK03] steady formula):
#     F = V m(h) w + w (dM_w/dh) hdot,  w = V alpha + hdot,  M_w = int_0^l m(h - alpha x) dx,
# uncapped (l = h/alpha): F = m(h) V^2 alpha (1 + hdot/(V alpha))^2. No published force value exists
# to compare with; the tests check the closed forms, the limits and the invariants.

rates = st.floats(-1.0, 1.0)


def unsteady(h, gap, alpha, rate, **options):
    return planing.unsteady_planing_normal_force(h, gap, alpha, rate, RADIUS, SPEED, RHO, **options)


def added_mass(h, gap):
    return planing.planing_added_mass_per_length(h, gap, RADIUS, RHO)


def test_unsteady_model_is_index_2_and_the_fmu_range_selects_it():
    # Contract of the brief: index 2 of the FMU parameter planing_model selects the new model.
    from supercav_fmu import interface
    assert planing.PLANING_MODELS.index("logvinovich-unsteady") == 2
    parameter = next(v for v in interface.PARAMETERS if v.name == "planing_model")
    assert parameter.maximum == len(planing.PLANING_MODELS) - 1


def test_added_mass_hand_evaluation_and_deep_limit():
    # Reference: m = pi rho R^2 G(h', D') I(h') evaluated by hand at h = 0.02 m, Delta = 0.03 m; tol round-off.
    h_rel, gap_rel = 0.02 / RADIUS, 0.03 / RADIUS
    expected = math.pi * RHO * RADIUS ** 2 * (1 - (gap_rel / (h_rel + gap_rel)) ** 2) * (1 + h_rel) / (1 + 2 * h_rel)
    assert added_mass(0.02, 0.03) == pytest.approx(expected, rel=1e-12)
    # h' -> inf: m -> pi rho R^2 / 2 (the [DK03] deep limit read as an added mass); O(1/h') at h' = 1e4.
    assert added_mass(1e4 * RADIUS, 0.03) == pytest.approx(0.5 * math.pi * RHO * RADIUS ** 2, rel=1e-3)
    assert added_mass(0.0, 0.03) == 0.0 and added_mass(-0.01, 0.03) == 0.0


@given(h=immersions, gap=gaps, alpha=incidences)
def test_unsteady_equals_steady_formula_at_zero_rate(h, gap, alpha):
    # With hdot = 0 the impulse term vanishes and F = V^2 alpha m(h) = [DK03]; tolerance round-off.
    assert unsteady(h, gap, alpha, 0.0) == pytest.approx(force(h, gap, alpha), rel=1e-12)
    assert force(h, gap, alpha) == pytest.approx(SPEED ** 2 * alpha * added_mass(h, gap), rel=1e-12)


@given(h=immersions, gap=gaps, alpha=incidences, rate=rates)
def test_unsteady_closed_form_without_cap(h, gap, alpha, rate):
    # Derived: dM_w/dh = m(h)/alpha, so F = m V^2 alpha (1 + hdot/(V alpha))^2 while w > 0; tol 1e-10.
    w = SPEED * alpha + rate
    expected = added_mass(h, gap) * SPEED ** 2 * alpha * (1 + rate / (SPEED * alpha)) ** 2 if w > 0 else 0.0
    assert unsteady(h, gap, alpha, rate) == pytest.approx(expected, rel=1e-10, abs=1e-9)


@given(h=immersions, gap=gaps, alpha=st.floats(1e-3, 0.2))
def test_rate_coefficient_is_twice_the_quasi_steady_one(h, gap, alpha):
    # Derived: dF/dhdot at hdot = 0 is 2 V m(h) (unsteady) against V m(h) (quasi-steady: hdot/V in the
    # incidence). Central differences, step 1e-6 m/s; tolerance 1e-5 relative (truncation O(step^2)).
    step = 1e-6
    slope_unsteady = (unsteady(h, gap, alpha, step) - unsteady(h, gap, alpha, -step)) / (2 * step)
    slope_quasi = (force(h, gap, alpha + step / SPEED) - force(h, gap, alpha - step / SPEED)) / (2 * step)
    assert slope_unsteady == pytest.approx(2 * SPEED * added_mass(h, gap), rel=1e-5)
    assert slope_quasi == pytest.approx(SPEED * added_mass(h, gap), rel=1e-5)


@given(h=immersions, gap=gaps, alpha=st.floats(-0.2, 0.2), rate=rates)
@example(h=0.25, gap=0.125, alpha=2.225073858507e-311, rate=2.225073858507e-311)  # once gave nan (0 * inf)
def test_unsteady_force_never_pulls(h, gap, alpha, rate):
    # Module docstring: F >= 0, and F = 0 when the transom section does not push into the water (w <= 0).
    value = unsteady(h, gap, alpha, rate)
    assert value >= 0.0  # also not NaN (a subnormal alpha without a cap may give inf, documented)
    assert unsteady(h, gap, alpha, rate, wetted_length_limit=3.5) < math.inf
    if SPEED * alpha + rate <= 0.0:
        assert value == 0.0
    assert unsteady(-h, gap, alpha, rate) == 0.0


@given(h=immersions, gap=gaps, alpha=incidences, rate=rates)
def test_exit_separation_option(h, gap, alpha, rate):
    # Option exit_separation: the impulse term is dropped while it reduces the force. Entering (hdot > 0)
    # both forms agree; leaving (hdot < 0) the separated form keeps the momentum-flux term V m w only.
    separated = unsteady(h, gap, alpha, rate, exit_separation=True)
    plain = unsteady(h, gap, alpha, rate)
    if rate >= 0.0:
        assert separated == pytest.approx(plain, rel=1e-12)
    else:
        w = SPEED * alpha + rate
        assert separated == pytest.approx(max(SPEED * added_mass(h, gap) * w, 0.0), rel=1e-12, abs=1e-9)
        assert separated >= plain


@given(h=st.floats(1e-4, 0.3), gap=gaps, alpha=incidences, fraction=st.floats(0.01, 0.99))
def test_wetted_length_cap(h, gap, alpha, fraction):
    # With l = fraction * h / alpha: dM_w/dh = (m(h) - m(h - alpha l)) / alpha (derived); tolerance 1e-10.
    limit = fraction * h / alpha
    gradient = planing.wetted_momentum_gradient_kernel(h, gap, alpha, RADIUS, RHO, limit)
    expected = (added_mass(h, gap) - added_mass(h - alpha * limit, gap)) / alpha
    assert gradient == pytest.approx(expected, rel=1e-10)
    assert gradient <= planing.wetted_momentum_gradient_kernel(h, gap, alpha, RADIUS, RHO) * (1 + 1e-12)


@given(h=st.floats(1e-4, 0.3), gap=gaps, limit=st.floats(0.01, 1.0))
def test_wetted_length_cap_without_a_cut_wall_uses_the_slope_of_the_added_mass(h, gap, limit):
    # alpha <= 0 with a cap: dM_w/dh = l dm/dh; analytic dm/dh against central differences (tol 1e-5).
    step = 1e-7 * h
    slope = (added_mass(h + step, gap) - added_mass(h - step, gap)) / (2 * step)
    gradient = planing.wetted_momentum_gradient_kernel(h, gap, -0.01, RADIUS, RHO, limit)
    assert gradient == pytest.approx(limit * slope, rel=1e-5, abs=1e-9)
    assert planing.wetted_momentum_gradient_kernel(h, gap, -0.01, RADIUS, RHO) == 0.0  # no cap: no strip


@given(h=immersions, gap=gaps, alpha=incidences)
def test_shared_signature_cannot_see_the_rate(h, gap, alpha):
    # Documented: through planing_normal_force the immersion rate is not separable from the incidence,
    # so "logvinovich-unsteady" there equals "logvinovich" (tolerance: identical).
    assert force(h, gap, alpha, "logvinovich-unsteady") == force(h, gap, alpha)


@pytest.mark.parametrize("kwargs, name", [
    ({"immersion_rate": math.nan}, "immersion_rate"),
    ({"immersion_rate": math.inf}, "immersion_rate"),
    ({"geometric_incidence": 2.0}, "geometric_incidence"),
    ({"body_radius": 0.0}, "body_radius"),
    ({"speed": -1.0}, "speed"),
    ({"wetted_length_limit": 0.0}, "wetted_length_limit"),
    ({"immersion": np.array([0.01, 0.02])}, "immersion"),
])
def test_unsteady_bad_input_names_the_argument(kwargs, name):
    arguments = {"immersion": 0.01, "gap": 0.03, "geometric_incidence": 0.02, "immersion_rate": 0.1,
                 "body_radius": RADIUS, "speed": SPEED, "density": RHO}
    arguments.update(kwargs)
    with pytest.raises(ParameterError, match=name):
        planing.unsteady_planing_normal_force(**arguments)


# ---- degenerate inputs (review of 2026-12-12) -------------------------------------------------------
# Before the review these three public functions had no checks: a nan gave nan (gap_factor,
# immersion_factor) or 0.0, "out of contact" (wetted_half_angle, also for one nan in an array), an inf a
# numpy warning and nan, a zero body radius a division by zero. Now: ParameterError naming the value.
@pytest.mark.parametrize("call, text", [
    (lambda: planing.gap_factor(math.nan, 0.1), "gap_factor: relative_immersion = nan is not finite"),
    (lambda: planing.gap_factor(0.5, math.inf), "gap_factor: relative_gap = inf is not finite"),
    (lambda: planing.gap_factor(np.array([0.5, math.nan]), 0.1), "gap_factor: relative_immersion = [0.5 nan]"),
    (lambda: planing.immersion_factor(math.inf), "immersion_factor: relative_immersion = inf is not finite"),
    (lambda: planing.immersion_factor(np.array([0.1, math.nan])), "immersion_factor: relative_immersion = [0.1 nan]"),
    (lambda: planing.wetted_half_angle(math.nan, 0.03, RADIUS), "wetted_half_angle: immersion = nan is not finite"),
    (lambda: planing.wetted_half_angle(np.array([0.01, math.nan]), 0.03, RADIUS),
     "wetted_half_angle: immersion = [0.01  nan] is not finite"),
    (lambda: planing.wetted_half_angle(0.01, math.inf, RADIUS), "wetted_half_angle: gap = inf is not finite"),
    (lambda: planing.wetted_half_angle(0.01, 0.03, 0.0),
     "wetted_half_angle: body_radius = 0.0 is outside the valid range (0, inf] m"),
])
def test_factor_and_geometry_functions_reject_non_finite_input(call, text):
    with pytest.raises(ParameterError) as info:
        call()
    assert str(info.value).startswith(text)


def test_factor_functions_keep_their_values_for_valid_input():
    # Hand values of the formulas (module docstring, [DK03]): h' = 0.5, Delta' = 0.1:
    # 1 - (0.1 / 0.6)^2 = 35/36; (1 + 0.5)/(1 + 1) = 0.75. A negative immersion still gives 0 and 1.
    assert planing.gap_factor(0.5, 0.1) == pytest.approx(35.0 / 36.0, rel=1e-15)
    assert planing.immersion_factor(0.5) == pytest.approx(0.75, rel=1e-15)
    assert planing.gap_factor(-0.1, 0.1) == 0.0 and planing.immersion_factor(-0.1) == 1.0


@pytest.mark.parametrize("arguments, text", [
    (dict(immersion=math.nan), "planing_drag: immersion = nan is not finite"),
    (dict(density=0.0), "planing_drag: density = 0.0 is outside the valid range (0, inf] kg/m^3"),
    (dict(wetted_length_limit=0.0), "planing_drag: wetted_length_limit = 0.0 is outside the valid range (0, inf] m"),
])
def test_planing_drag_errors_name_planing_drag(arguments, text):
    # Review of 2026-12-12: they named planing_normal_force and planing_wetted_area.
    values = dict(immersion=0.005, gap=0.003, incidence=0.01, body_radius=RADIUS, speed=120.0, density=1000.0,
                  kinematic_viscosity=1e-6, wetted_length_limit=1.0)
    values.update(arguments)
    with pytest.raises(ParameterError) as info:
        planing.planing_drag(**values)
    assert str(info.value).startswith(text)
