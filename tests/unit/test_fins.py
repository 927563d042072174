"""Unit tests of supercav_fmu.fins (cavity-piercing fins).

References: Tulin (1953), DTMB Report 834: supercavitating flat plate C_L = (pi/2) alpha at sigma = 0
("[T53]", recalled), with the first-order (1 + sigma) correction; Dzielski & Kurdila (2003), J.
Vibration and Control 9: fin force = n x cavitator force, n = 0.5 ("[DK03]", recalled, physics-notes
section 4). The tests check these values and limits, the geometry of the immersed span, and the
invariants (odd in the angle of attack, zero with zero immersed span, symmetry around the axis).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from supercav_fmu import fins
from supercav_fmu.checks import ParameterError

RHO = 1000.0   # [kg/m^3] test value
SPEED = 120.0  # [m/s] test value (paper section 5 speed)
Q = 0.5 * RHO * SPEED ** 2


# --- immersed span -------------------------------------------------------------------------------

def test_immersed_span_concentric_cavity():
    # fin from r = 0.17 to 0.27 m, cavity radius 0.20 m: 0.07 m in the water (geometry).
    assert fins.fin_immersed_span(0.17, 0.27, 0.20) == pytest.approx(0.07)
    assert fins.fin_immersed_span(0.17, 0.27, 0.30) == 0.0
    assert fins.fin_immersed_span(0.17, 0.27, 0.10) == pytest.approx(0.10)
    assert fins.fin_immersed_span(0.17, 0.27, 0.0) == pytest.approx(0.10)


def test_immersed_span_with_offset_cavity():
    # cavity centre 0.05 m towards the fin: the cavity reaches r = 0.25 m along it.
    assert fins.fin_immersed_span(0.17, 0.27, 0.20, 0.05) == pytest.approx(0.02)
    # 0.10 m away from the fin: reaches r = 0.10 m, the whole fin is wetted
    assert fins.fin_immersed_span(0.17, 0.27, 0.20, -0.10) == pytest.approx(0.10)
    # 0.12 m across: the cavity chord along the fin is 2 sqrt(0.2^2 - 0.12^2) = 0.32, reaches r = 0.16
    assert fins.fin_immersed_span(0.17, 0.27, 0.20, 0.0, 0.12) == pytest.approx(0.10)
    # across more than R_c: no intersection, whole fin wetted
    assert fins.fin_immersed_span(0.17, 0.27, 0.20, 0.0, 0.25) == pytest.approx(0.10)


@given(root=st.floats(0.0, 0.3), span=st.floats(0.001, 0.3), rc=st.floats(0.0, 0.6),
       a=st.floats(-0.3, 0.3), b=st.floats(-0.3, 0.3))
def test_immersed_span_within_bounds(root, span, rc, a, b):
    s = fins.fin_immersed_span(root, root + span, rc, a, b)
    assert -1e-12 <= s <= span + 1e-12


# --- normal force ----------------------------------------------------------------------------------

def test_tulin_slope_at_zero_sigma_is_pi_over_two():
    # Reference: [T53] C_L = (pi/2) alpha at sigma = 0. Tolerance: round-off.
    alpha = 0.01
    assert fins.tulin_normal_force_coefficient(alpha, 0.0) == pytest.approx(math.pi / 2 * alpha, rel=1e-14)
    n = fins.fin_normal_force(0.07, 0.06, alpha, SPEED, 0.0, RHO)
    assert n == pytest.approx(Q * 0.06 * 0.07 * math.pi / 2 * alpha, rel=1e-14)


@given(sigma=st.floats(0.0, 1.0), alpha=st.floats(-0.3, 0.3))
def test_tulin_sigma_correction_is_one_plus_sigma(sigma, alpha):
    assert fins.tulin_normal_force_coefficient(alpha, sigma) == pytest.approx(
        (1 + sigma) * fins.tulin_normal_force_coefficient(alpha, 0.0), rel=1e-12, abs=1e-300)


@given(span=st.floats(0.0, 0.3), chord=st.floats(0.01, 0.3), alpha=st.floats(-1.5, 1.5),
       sigma=st.floats(0.0, 0.2), model=st.sampled_from(fins.FIN_MODELS))
def test_normal_force_is_odd_in_angle_of_attack(span, chord, alpha, sigma, model):
    options = {"reference_area": 0.004} if model == "dzielski-kurdila" else {}
    plus = fins.fin_normal_force(span, chord, alpha, SPEED, sigma, RHO, model, **options)
    minus = fins.fin_normal_force(span, chord, -alpha, SPEED, sigma, RHO, model, **options)
    assert plus == -minus
    if span > 0 and alpha != 0.0:
        assert math.copysign(1.0, plus) == math.copysign(1.0, alpha)


@given(chord=st.floats(0.01, 0.3), alpha=st.floats(-1.5, 1.5), model=st.sampled_from(fins.FIN_MODELS))
def test_zero_force_with_zero_immersed_span(chord, alpha, model):
    options = {"reference_area": 0.004} if model == "dzielski-kurdila" else {}
    assert fins.fin_normal_force(0.0, chord, alpha, SPEED, 0.02, RHO, model, **options) == 0.0
    assert fins.fin_drag(0.0, chord, alpha, SPEED, 0.02, RHO, model, **options) == 0.0


def test_lifting_line_correction_reduces_force_and_tends_to_2d():
    two_d = fins.fin_normal_force(0.07, 0.06, 0.05, SPEED, 0.02, RHO)
    three_d = fins.fin_normal_force(0.07, 0.06, 0.05, SPEED, 0.02, RHO, aspect_ratio_correction=True)
    a0 = math.pi / 2 * 1.02
    assert three_d == pytest.approx(two_d / (1 + a0 / (math.pi * 0.07 / 0.06)), rel=1e-12)
    long_fin = fins.fin_normal_force(1e4, 0.06, 0.05, SPEED, 0.02, RHO, aspect_ratio_correction=True)
    assert long_fin == pytest.approx(fins.fin_normal_force(1e4, 0.06, 0.05, SPEED, 0.02, RHO), rel=1e-4)


def test_dzielski_kurdila_fin_is_half_the_cavitator_force():
    # Reference: [DK03] / physics notes section 4: n = 0.5 times the disk cavitator force
    # q S_n c_x0 (1 + sigma) alpha with c_x0 = 0.82. Tolerance: round-off.
    area = math.pi * 0.035 ** 2  # 70 mm disk [m^2]
    alpha, sigma = 0.03, 0.02
    cavitator = Q * area * 0.82 * (1 + sigma) * alpha
    n = fins.fin_normal_force(0.07, 0.06, alpha, SPEED, sigma, RHO, "dzielski-kurdila", reference_area=area)
    assert n == pytest.approx(0.5 * cavitator, rel=1e-14)
    half = fins.fin_normal_force(0.035, 0.06, alpha, SPEED, sigma, RHO, "dzielski-kurdila",
                                 reference_area=area, reference_span=0.07)
    assert half == pytest.approx(0.25 * cavitator, rel=1e-14)


# --- free-streamline (Kirchhoff-Rayleigh) plate, fin_model 2 ------------------------------------------

def free_streamline(alpha, sigma=0.0):
    return fins.free_streamline_normal_force_coefficient(alpha, sigma)


def test_free_streamline_normal_plate_is_kirchhoffs_value():
    # Reference: Kirchhoff (1869) / Rayleigh (1876) as quoted in [B95] ch. 8 (recalled): the plate normal to
    # the flow at sigma = 0 has C_N = 2 pi / (4 + pi) = 0.8798; tolerance round-off (the closed form) and
    # 5e-5 absolute (the four printed digits).
    assert free_streamline(math.pi / 2) == pytest.approx(2 * math.pi / (4 + math.pi), rel=1e-15)
    assert free_streamline(math.pi / 2) == pytest.approx(0.8798, abs=5e-5)
    assert free_streamline(-math.pi / 2, 0.02) == pytest.approx(-1.02 * 0.8798, abs=1e-4)


@given(alpha=st.floats(-0.2, 0.2), sigma=st.floats(0.0, 1.0))
def test_free_streamline_equals_tulin_to_second_order(alpha, sigma):
    """Small angles. With s = sin|alpha| and x = pi s / 4, C_N / (1 + sigma) = (pi/2) s / (1 + x) and
    1 - x <= 1/(1 + x) <= 1, s <= |alpha| <= s + |alpha|^3 / 6, so (derived)
    0 <= |tulin| - |C_N| <= (1 + sigma) [(pi^2/8) alpha^2 + (pi/12) |alpha|^3]: the laws agree to O(alpha^2).
    Tolerance: that bound, plus 1e-15 for round-off."""
    tulin = fins.tulin_normal_force_coefficient(alpha, sigma)
    difference = abs(tulin) - abs(free_streamline(alpha, sigma))
    bound = (1 + sigma) * (math.pi ** 2 / 8 * alpha ** 2 + math.pi / 12 * abs(alpha) ** 3)
    assert -1e-15 <= difference <= bound + 1e-15


def test_free_streamline_second_order_coefficient():
    # Derived: C_N(0) = (pi/2) alpha - (pi^2/8) alpha |alpha| + O(alpha^3); at alpha = +/-1e-4 the ratio
    # (C_N - (pi/2) alpha) / (alpha |alpha|) is -pi^2/8 to O(alpha) (tolerance 1e-3 relative).
    for alpha in (1e-4, -1e-4):
        ratio = (free_streamline(alpha) - math.pi / 2 * alpha) / (alpha * abs(alpha))
        assert ratio == pytest.approx(-math.pi ** 2 / 8, rel=1e-3)


@pytest.mark.parametrize("degrees, excess", [(10.0, 0.14), (20.0, 0.29), (90.0, 1.80)])
def test_linear_law_excess_of_the_review(degrees, excess):
    # The review of 2026-12-12 (docs/physics-planing-fins.md section 5): the linear (pi/2) alpha is 14 % high
    # at 10 deg, 29 % at 20 deg and 2.8 times at 90 deg against the free-streamline plate (sigma = 0). Hand:
    # at 10 deg (pi/2)(0.174533) = 0.274156 against 2 pi (0.173648) / (4 + pi 0.173648) = 0.240030, ratio 1.1422.
    # Tolerance: the review's rounding, 0.005.
    alpha = math.radians(degrees)
    ratio = fins.tulin_normal_force_coefficient(alpha, 0.0) / free_streamline(alpha)
    assert ratio - 1.0 == pytest.approx(excess, abs=0.005)


@given(alpha=st.floats(-math.pi / 2, math.pi / 2), sigma=st.floats(0.0, 1.0))
def test_free_streamline_is_odd(alpha, sigma):
    # The flow at -alpha is the mirror image of the flow at alpha; exactly odd (|sin| in the denominator).
    assert free_streamline(-alpha, sigma) == -free_streamline(alpha, sigma)


@pytest.mark.parametrize("sigma", [0.0, 0.02, 1.0])
def test_free_streamline_is_increasing(sigma):
    # dC_N/ds = 8 pi (1 + sigma) / (4 + pi s)^2 > 0 with s = sin(alpha) increasing on [-pi/2, pi/2] (derived).
    alpha = np.linspace(-math.pi / 2, math.pi / 2, 20001)
    assert np.all(np.diff(free_streamline(alpha, sigma)) > 0.0)


def test_free_streamline_fin_force_is_q_c_s_c_n():
    # N = q c s C_N (module docstring); tolerance round-off
    alpha, sigma = 0.3, 0.02
    n = fins.fin_normal_force(0.07, 0.06, alpha, SPEED, sigma, RHO, "free-streamline")
    assert n == pytest.approx(Q * 0.06 * 0.07 * free_streamline(alpha, sigma), rel=1e-14)


@pytest.mark.parametrize("arguments, text", [
    ((2.0, 0.02), "free_streamline_normal_force_coefficient: angle_of_attack = 2.0 is outside the valid range "
                  "[-1.5708, 1.5708] rad"),
    ((math.nan, 0.02), "free_streamline_normal_force_coefficient: angle_of_attack = nan is not finite"),
    ((0.05, -0.1), "free_streamline_normal_force_coefficient: sigma = -0.1 is outside the valid range [0, 1]"),
])
def test_free_streamline_coefficient_rejects_bad_input(arguments, text):
    with pytest.raises(ParameterError) as info:
        free_streamline(*arguments)
    assert str(info.value).startswith(text)


def test_fin_model_index_of_the_interface_covers_the_models():
    # FMU parameter fin_model: index k selects fins.FIN_MODELS[k] (Simulation.from_parameters); the range must
    # end at the last model, and index 2 is the free-streamline plate (the brief's contract).
    from supercav_fmu import interface

    parameter = interface.by_name()["fin_model"]
    assert (parameter.minimum, parameter.maximum) == (0, len(fins.FIN_MODELS) - 1)
    assert fins.FIN_MODELS.index("free-streamline") == 2 and fins.DEFAULT_FIN_MODEL == fins.FIN_MODELS[0]


# --- drag -------------------------------------------------------------------------------------------

@given(alpha=st.floats(-1.0, 1.0), span=st.floats(0.0, 0.3))
def test_drag_is_even_and_non_negative(alpha, span):
    d_plus = fins.fin_drag(span, 0.06, alpha, SPEED, 0.02, RHO)
    d_minus = fins.fin_drag(span, 0.06, -alpha, SPEED, 0.02, RHO)
    assert d_plus == pytest.approx(d_minus, rel=1e-12, abs=1e-12)
    assert d_plus >= 0.0


def test_drag_at_zero_incidence_is_friction_of_one_face():
    # ITTC-1957 c_f = 0.075/(log10 Re - 2)^2, Re = V c / nu = 7.2e6 (one wetted face, c s area).
    re = SPEED * 0.06 / 1e-6
    cf = 0.075 / (math.log10(re) - 2.0) ** 2
    assert fins.fin_drag(0.07, 0.06, 0.0, SPEED, 0.02, RHO) == pytest.approx(Q * cf * 0.06 * 0.07, rel=1e-12)
    blunt = fins.fin_drag(0.07, 0.06, 0.0, SPEED, 0.02, RHO, thickness_drag_coefficient=0.1)
    assert blunt == pytest.approx(Q * 0.06 * 0.07 * (cf + 0.1 * 1.02), rel=1e-12)


# --- fin sets ------------------------------------------------------------------------------------------

def cruciform(deflections=0.0):
    return fins.FinSet(roll_angles=(0.0, math.pi / 2, math.pi, 3 * math.pi / 2), axial_positions=-1.95,
                       root_radii=0.17, spans=0.10, chords=0.06, deflections=deflections)


def test_no_fins_no_loads():
    loads = fins.fin_set_loads(None, [SPEED, 0, 0], 0.2, 0.02, RHO)
    np.testing.assert_array_equal(loads.force_B, 0.0)
    np.testing.assert_array_equal(loads.moment_B, 0.0)


def test_symmetric_set_in_axial_flow_gives_only_drag():
    loads = fins.fin_set_loads(cruciform(), [SPEED, 0, 0], 0.2, 0.02, RHO)
    assert loads.force_B[0] < 0.0
    np.testing.assert_allclose(loads.force_B[1:], 0.0, atol=1e-9)
    np.testing.assert_allclose(loads.moment_B, 0.0, atol=1e-9)
    np.testing.assert_allclose(loads.immersed_spans, 0.07)


def test_sideslip_gives_a_restoring_side_force_and_weathercock_moment():
    loads = fins.fin_set_loads(cruciform(), [SPEED, 0.0, 2.0], 0.2, 0.02, RHO)
    assert loads.force_B[2] < 0.0   # body moving to starboard: force to port
    assert loads.moment_B[1] < 0.0  # tail pushed to port: nose turns to starboard (negative about y_b)


def test_fins_out_of_the_water_give_nothing():
    loads = fins.fin_set_loads(cruciform(), [SPEED, 1.0, 2.0], 0.5, 0.02, RHO)
    np.testing.assert_allclose(loads.force_B, 0.0)


def test_common_deflection_acts_like_a_rudder():
    # about_y > 0 turns the vertical fins' trailing edges to starboard: the set pushes the tail to port.
    fin_set = cruciform().with_common_deflection(about_y=0.05)
    np.testing.assert_allclose(fin_set.deflections, [0.05, 0.0, -0.05, 0.0], atol=1e-15)
    loads = fins.fin_set_loads(fin_set, [SPEED, 0, 0], 0.2, 0.02, RHO)
    assert loads.force_B[2] < 0.0
    assert abs(loads.force_B[1]) < 1e-9
    np.testing.assert_allclose(loads.angles_of_attack[[0, 2]], [-0.05, 0.05], atol=1e-12)


def _rot_x(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


@settings(max_examples=50)
@given(theta=st.floats(-math.pi, math.pi), vy=st.floats(-3.0, 3.0), vz=st.floats(-3.0, 3.0),
       oy=st.floats(-0.03, 0.03), oz=st.floats(-0.03, 0.03), wx=st.floats(-2.0, 2.0),
       wy=st.floats(-0.5, 0.5), deflection=st.floats(-0.1, 0.1))
def test_rotating_the_geometry_rotates_the_loads(theta, vy, vz, oy, oz, wx, wy, deflection):
    base = fins.FinSet(roll_angles=(0.3, 2.4, 4.0), axial_positions=-1.95, root_radii=0.17, spans=0.10,
                       chords=0.06, deflections=(deflection, -deflection, 0.5 * deflection))
    rotated = fins.FinSet(roll_angles=tuple(a + theta for a in base.roll_angles), axial_positions=-1.95,
                          root_radii=0.17, spans=0.10, chords=0.06, deflections=base.deflections)
    rot = _rot_x(theta)
    v = np.array([SPEED, vy, vz])
    w = np.array([wx, wy, 0.0])
    off = np.array([0.0, oy, oz])
    l0 = fins.fin_set_loads(base, v, 0.2, 0.02, RHO, angular_velocity_B=w, cavity_offset_B=off[1:])
    off1 = rot @ off
    l1 = fins.fin_set_loads(rotated, rot @ v, 0.2, 0.02, RHO, angular_velocity_B=rot @ w,
                            cavity_offset_B=off1[1:])
    scale = max(1.0, np.linalg.norm(l0.force_B))
    np.testing.assert_allclose(l1.force_B, rot @ l0.force_B, atol=1e-9 * scale)
    np.testing.assert_allclose(l1.moment_B, rot @ l0.moment_B, atol=1e-8 * scale)


def test_moment_about_another_point():
    fin_set = cruciform()
    v = [SPEED, 1.0, -2.0]
    origin = fins.fin_set_loads(fin_set, v, 0.2, 0.02, RHO)
    point = np.array([0.5, 0.0, 0.0])
    shifted = fins.fin_set_loads(fin_set, v, 0.2, 0.02, RHO, moment_point_B=point)
    np.testing.assert_allclose(shifted.moment_B, origin.moment_B - np.cross(point, origin.force_B), atol=1e-9)


# --- errors ----------------------------------------------------------------------------------------------

@pytest.mark.parametrize("call, pattern", [
    pytest.param(lambda: fins.fin_normal_force(0.07, 0.0, 0.01, SPEED, 0.02, RHO),
                 r"^fin_normal_force: chord = 0\.0 is outside the valid range \(0, inf\] m$", id="chord"),
    pytest.param(lambda: fins.fin_normal_force(0.07, 0.06, 2.0, SPEED, 0.02, RHO),
                 r"^fin_normal_force: angle_of_attack = 2\.0 is outside the valid range \[-1\.5708, 1\.5708\] rad$",
                 id="angle_of_attack"),
    pytest.param(lambda: fins.fin_normal_force(0.07, 0.06, 0.01, SPEED, -0.1, RHO),
                 r"^fin_normal_force: sigma = -0\.1 is outside the valid range \[0, 1\]$", id="sigma"),
    pytest.param(lambda: fins.fin_normal_force(0.07, 0.06, 0.01, SPEED, 0.02, RHO, model="wedge"),
                 r"^fin_normal_force: model = 'wedge' is not one of \('tulin', 'dzielski-kurdila', 'free-streamline'\)$",
                 id="model"),
    pytest.param(lambda: fins.fin_normal_force(0.07, 0.06, 0.01, SPEED, 0.02, RHO, model="dzielski-kurdila"),
                 r"^fin_normal_force: reference_area = None; the dzielski-kurdila model needs the cavitator area",
                 id="reference_area"),
    pytest.param(lambda: fins.fin_immersed_span(0.27, 0.17, 0.2),
                 r"^fin_immersed_span: tip_radius = 0\.17 is below root_radius = 0\.27$", id="tip_radius"),
    pytest.param(lambda: fins.FinSet(roll_angles=(0.0, math.pi), axial_positions=(-1.0, -1.0, -1.0), root_radii=0.17,
                                     spans=0.1, chords=0.06),
                 r"^FinSet: axial_positions has 3 values for 2 fins$", id="FinSet-lengths"),
    pytest.param(lambda: fins.FinSet(roll_angles=(0.0,), axial_positions=-1.0, root_radii=0.17, spans=0.0, chords=0.06),
                 r"^FinSet: spans = \[0\.\] is outside the valid range \(0, inf\] m$", id="FinSet-spans"),
])
def test_fin_bad_input_raises_parameter_error(call, pattern):
    # reference: checks.py's message: place, argument, value and valid range (or what is wrong with it)
    with pytest.raises(ParameterError, match=pattern):
        call()


def test_fin_set_from_station_descriptions():
    from types import SimpleNamespace

    top = SimpleNamespace(station=4.95, roll_angle=0.0, root_radius=0.17, span=0.10, chord=0.06)
    bottom = SimpleNamespace(station=4.95, roll_angle=math.pi, root_radius=0.17, span=0.10, chord=0.06)
    fin_set = fins.FinSet.from_fin_geometries([top, bottom], origin_station=3.0)
    assert fin_set.count == 2
    np.testing.assert_allclose(fin_set.axial_positions, [-1.95, -1.95])
    assert fins.FinSet.from_fin_geometries((), origin_station=3.0) is None


def test_top_fin_in_sideslip_at_a_hand_value():
    """One fin of the cruciform (top, root 0.17 m, span 0.10 m, chord 0.06 m, at x_b = -1.95 m) in a cavity of radius
    0.2 m: immersed span 0.07 m, wetted centroid at r = 0.235 m. Body moving at v = (120, 0, 2) m/s: the water
    meets the fin at alpha = -atan(2 / 120) (the normal e_n = +z_b; u = -v) with in-plane speed sqrt(120^2 + 2^2);
    Tulin's law (docs/physics-planing-fins.md section 5): N = q c s (pi/2)(1 + sigma) alpha = -807.66 N along
    e_n (a physics review's hand value, 2026-12-12); the force is N n_p + T t_p in body axes, (-T, 0, N), T the
    chordwise friction, and its moment about the origin r x F. Tolerance 1e-9 relative."""
    top = fins.FinSet(roll_angles=(0.0,), axial_positions=-1.95, root_radii=0.17, spans=0.10, chords=0.06)
    loads = fins.fin_set_loads(top, [SPEED, 0.0, 2.0], 0.2, 0.02, RHO)
    alpha = -math.atan2(2.0, SPEED)
    q_in_plane = 0.5 * RHO * (SPEED ** 2 + 2.0 ** 2)
    normal = q_in_plane * 0.06 * 0.07 * (math.pi / 2.0) * 1.02 * alpha
    assert normal == pytest.approx(-807.66, abs=0.01)
    np.testing.assert_allclose(loads.immersed_spans, [0.07], rtol=1e-12)
    np.testing.assert_allclose(loads.angles_of_attack, [alpha], rtol=1e-12)
    np.testing.assert_allclose(loads.normal_forces, [normal], rtol=1e-9)
    point = loads.points_of_action_B[0]
    np.testing.assert_allclose(point, [-1.95, 0.235, 0.0], atol=1e-12)
    # force N n_p + T t_p, n_p = e_n = +z_b and t_p = -x_b (no deflection); T the chordwise friction at the
    # in-plane speed
    chordwise = fins.fin_chordwise_force(0.07, 0.06, math.sqrt(SPEED ** 2 + 2.0 ** 2), 0.02, RHO)
    np.testing.assert_allclose(loads.force_B, [-chordwise, 0.0, normal], rtol=1e-9, atol=1e-9)
    assert -chordwise == pytest.approx(-96.15, abs=0.01)        # the review's F_x
    # moment about the origin: r x F, r = (-1.95, 0.235, 0)
    expected = np.cross([-1.95, 0.235, 0.0], [-chordwise, 0.0, normal])
    np.testing.assert_allclose(loads.moment_B, expected, rtol=1e-9)
    np.testing.assert_allclose(expected, [-189.80, -1574.94, 22.60], atol=0.01)   # the review's, to its digits


# ---- degenerate inputs (review of 2026-12-12) -------------------------------------------------------
@pytest.mark.parametrize("arguments, text", [
    ((math.nan, 0.02), "tulin_normal_force_coefficient: angle_of_attack = nan is not finite"),
    ((math.inf, 0.02), "tulin_normal_force_coefficient: angle_of_attack = inf is not finite"),
    ((2.0, 0.02), "tulin_normal_force_coefficient: angle_of_attack = 2.0 is outside the valid range"),
    ((np.array([0.05, math.nan]), 0.02), "tulin_normal_force_coefficient: angle_of_attack = [0.05  nan]"),
    ((0.05, -1.0), "tulin_normal_force_coefficient: sigma = -1.0 is outside the valid range [0, 1]"),
    ((0.05, math.nan), "tulin_normal_force_coefficient: sigma = nan is not finite"),
    ((0.05, 0.02, math.nan), "tulin_normal_force_coefficient: aspect_ratio = nan is not finite"),
    ((0.05, 0.02, -2.0), "tulin_normal_force_coefficient: aspect_ratio = -2.0 is outside the valid range [0, inf]"),
])
def test_tulin_coefficient_rejects_bad_input(arguments, text):
    # Before the review the function had no checks: a nan angle or sigma gave nan, an inf angle inf, a
    # negative sigma and a nan or negative aspect ratio gave C_N = 0 silently. Ranges as fin_normal_force.
    with pytest.raises(ParameterError) as info:
        fins.tulin_normal_force_coefficient(*arguments)
    assert str(info.value).startswith(text)


def test_tulin_coefficient_of_zero_aspect_ratio_is_zero():
    # AR = 0 (no span): the lifting-line slope a0 / (1 + a0 / (pi AR)) -> 0, kept as the documented limit.
    assert fins.tulin_normal_force_coefficient(0.05, 0.02, 0.0) == 0.0


@pytest.mark.parametrize("arguments, text", [
    (dict(chord=0.0), "fin_drag: chord = 0.0 is outside the valid range (0, inf] m"),
    (dict(angle_of_attack=math.nan), "fin_drag: angle_of_attack = nan is not finite"),
    (dict(kinematic_viscosity=0.0), "fin_drag: kinematic_viscosity = 0.0 is outside the valid range (0, inf] m^2/s"),
])
def test_fin_drag_errors_name_fin_drag(arguments, text):
    # Review of 2026-12-12: they named fin_normal_force and fin_chordwise_force.
    values = dict(immersed_span=0.05, chord=0.05, angle_of_attack=0.05, speed=120.0, sigma=0.02, density=1000.0)
    values.update(arguments)
    with pytest.raises(ParameterError) as info:
        fins.fin_drag(**values)
    assert str(info.value).startswith(text)


# ---- the review's hand values of 2026-12-12, recomputed from the formulas --------------------------------
def top_fin(**geometry):
    values = dict(roll_angles=(0.0,), axial_positions=-1.95, root_radii=0.17, spans=0.10, chords=0.06)
    values.update(geometry)
    return fins.FinSet(**values)


def test_inflow_rotation_term_at_a_hand_value():
    """The inflow of a fin includes omega x r at its point of action. Top fin of the cruciform, concentric cavity
    R_c = 0.2 m: point r = (-1.95, 0.235, 0) m. Body rates omega = (2, 0.5, 0) rad/s, v = (120, 0, 0) m/s:
    (omega x r)_z = omega_x r_y - omega_y r_x = 2 (0.235) + 0.5 (1.95) = 1.445 m/s, the other components 0, so
    the fin sees the inflow of a sideslip v_z = 1.445 m/s: alpha = -atan(1.445 / 120) = -0.0120411 rad and
    N = q c s (pi/2)(1.02) alpha with q = rho (120^2 + 1.445^2) / 2. Tolerance 1e-12 relative (round-off)."""
    rotating = fins.fin_set_loads(top_fin(), [SPEED, 0.0, 0.0], 0.2, 0.02, RHO, angular_velocity_B=[2.0, 0.5, 0.0])
    sliding = fins.fin_set_loads(top_fin(), [SPEED, 0.0, 1.445], 0.2, 0.02, RHO)
    alpha = -math.atan2(1.445, SPEED)
    assert alpha == pytest.approx(-0.0120411, abs=1e-7)
    np.testing.assert_allclose(rotating.angles_of_attack, [alpha], rtol=1e-12)
    normal = 0.5 * RHO * (SPEED ** 2 + 1.445 ** 2) * 0.06 * 0.07 * (math.pi / 2) * 1.02 * alpha
    np.testing.assert_allclose(rotating.normal_forces, [normal], rtol=1e-12)
    np.testing.assert_allclose(rotating.force_B, sliding.force_B, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(rotating.moment_B, sliding.moment_B, rtol=1e-12, atol=1e-9)


def test_inflow_rotation_axial_term_at_a_hand_value():
    """The axial component of omega x r in a fin's inflow (the chordwise speed). Top fin of the cruciform, concentric
    cavity R_c = 0.2 m: point r = (-1.95, 0.235, 0) m. Pitch rate omega = (0, 0, 5) rad/s, v = (120, 0, 2) m/s:
    (omega x r)_x = omega_y r_z - omega_z r_y = -5 (0.235) = -1.175 m/s and (omega x r)_y = omega_z r_x = -9.75 m/s
    (spanwise, not seen by the section), so the fin sees u_t = 120 - 1.175 = 118.825 m/s, u_n = -2 m/s:
    alpha = -atan(2 / 118.825) and N = q c s (pi/2)(1.02) alpha with q = rho (118.825^2 + 2^2) / 2 (rigid-body
    kinematics v_P = v + omega x r, and the Tulin law of the module docstring, evaluated by hand). Tolerance 1e-12
    relative (round-off). With the sign of the axial term flipped the normal force is 2 % off (mutation audit
    2026-12-13: no test covered this component; the y and z ones are in the test above)."""
    rotating = fins.fin_set_loads(top_fin(), [SPEED, 0.0, 2.0], 0.2, 0.02, RHO, angular_velocity_B=[0.0, 0.0, 5.0])
    chordwise = SPEED - 5.0 * 0.235
    alpha = -math.atan2(2.0, chordwise)
    np.testing.assert_allclose(rotating.angles_of_attack, [alpha], rtol=1e-12)
    normal = 0.5 * RHO * (chordwise ** 2 + 2.0 ** 2) * 0.06 * 0.07 * (math.pi / 2) * 1.02 * alpha
    np.testing.assert_allclose(rotating.normal_forces, [normal], rtol=1e-12)


@pytest.mark.parametrize("along, across, span, centroid", [
    # cavity of radius 0.02 m centred 0.21 m out along the fin: it covers r in [0.19, 0.23]; wetted [0.17, 0.19]
    # (0.02 m, centroid 0.18) and [0.23, 0.27] (0.04 m, centroid 0.25): s = 0.06 m, centroid 0.0136 / 0.06
    (0.21, 0.0, 0.06, 0.0136 / 0.06),
    # also 0.012 m across: half chord sqrt(0.02^2 - 0.012^2) = 0.016, cavity r in [0.194, 0.226]; wetted 0.024 m
    # (centroid 0.182) and 0.044 m (centroid 0.248): s = 0.068 m, centroid 0.01528 / 0.068 = 0.224706 m
    (0.21, 0.012, 0.068, 0.01528 / 0.068),
])
def test_two_part_wetted_span_and_centroid(along, across, span, centroid):
    """A cavity circle that crosses the fin's line inside the span leaves two wetted parts (the geometry of
    ``_wetted_segment``); the point of action is at their length-weighted centroid. Tolerance 1e-12 m."""
    assert fins.fin_immersed_span(0.17, 0.27, 0.02, along, across) == pytest.approx(span, abs=1e-12)
    loads = fins.fin_set_loads(top_fin(), [SPEED, 0.0, 2.0], 0.02, 0.02, RHO, cavity_offset_B=(along, across))
    np.testing.assert_allclose(loads.immersed_spans, [span], atol=1e-12)
    np.testing.assert_allclose(loads.points_of_action_B[0], [-1.95, centroid, 0.0], atol=1e-12)


def test_dzielski_kurdila_share_per_fin_at_a_hand_value():
    """[DK03]: the fin pair of a plane gives 0.5 x the disk cavitator's force q S_n 0.82 (1 + sigma) alpha; in a
    FinSet each fin of the pair carries half (ASSUMPTION, module docstring). Vertical pair (top, bottom), 70 mm
    disk S_n = pi 0.035^2, v = (120, 0, 2) m/s: alpha = -/+ atan(2/120) (the bottom fin's normal is -z_b),
    q = rho (120^2 + 2^2)/2, so N_top = 0.25 q S_n 0.82 (1.02) alpha = -96.583 N and the side force of the pair
    2 N_top = -193.17 N along z_b. Tolerance 1e-12 relative; the hand value to its digits."""
    area = math.pi * 0.035 ** 2
    pair = fins.FinSet(roll_angles=(0.0, math.pi), axial_positions=-1.95, root_radii=0.17, spans=0.10, chords=0.06)
    loads = fins.fin_set_loads(pair, [SPEED, 0.0, 2.0], 0.2, 0.02, RHO, model="dzielski-kurdila", reference_area=area)
    alpha = -math.atan2(2.0, SPEED)
    top = 0.25 * 0.5 * RHO * (SPEED ** 2 + 4.0) * area * 0.82 * 1.02 * alpha
    assert top == pytest.approx(-96.583, abs=1e-3)
    np.testing.assert_allclose(loads.normal_forces, [top, -top], rtol=1e-12)
    assert loads.force_B[2] == pytest.approx(2 * top, rel=1e-12)


def test_tip_exactly_at_the_wall_gives_nothing():
    # Concentric cavity R_c = r_tip = 0.27 m: the wetted part [R_c, tip] is empty, immersed span 0 exactly, and
    # no normal or chordwise force (the fin is all in gas); a hair wider span is in the water by that hair.
    assert fins.fin_immersed_span(0.17, 0.27, 0.27) == 0.0
    loads = fins.fin_set_loads(top_fin(), [SPEED, 0.0, 2.0], 0.27, 0.02, RHO)
    assert loads.immersed_spans[0] == 0.0 and loads.normal_forces[0] == 0.0
    np.testing.assert_array_equal(loads.force_B, 0.0)
    assert fins.fin_immersed_span(0.17, 0.27 + 1e-6, 0.27) == pytest.approx(1e-6, rel=1e-6)


@pytest.mark.parametrize("model", fins.FIN_MODELS)
@pytest.mark.parametrize("radius", [0.0, 0.1, 0.17])
def test_fully_wetted_fin_is_handled_with_the_ventilated_law(model, radius):
    """With the default ``wetting = 0`` (FMU ``fin_wetting = 0``; docs/physics-planing-fins.md section 5): no cavity
    at the fin station (R_c = 0) or the cavity within the root (R_c <= r_root) wets the whole span, and the code
    keeps the ventilated plate's law (no switch to the fully wetted plate's 2 pi alpha: that is ``wetting = 1``,
    tested below). Checked: no error, the whole span 0.10 m, and the normal force of that law on the whole span
    (tolerance round-off)."""
    options = {"reference_area": 0.004} if model == "dzielski-kurdila" else {}
    loads = fins.fin_set_loads(top_fin(), [SPEED, 0.0, 2.0], radius, 0.02, RHO, model=model, **options)
    np.testing.assert_allclose(loads.immersed_spans, [0.10], rtol=1e-12)
    alpha = -math.atan2(2.0, SPEED)
    share = 0.5 if model == "dzielski-kurdila" else 1.0
    expected = share * fins.fin_normal_force(0.10, 0.06, alpha, math.hypot(SPEED, 2.0), 0.02, RHO, model, **options)
    np.testing.assert_allclose(loads.normal_forces, [expected], rtol=1e-12)


# ---- fin_wetting = 1: the fully wetted plate where a fin does not pierce the cavity ------------------------
# Thin-aerofoil slope 2 pi per radian (Glauert 1926, recalled) with Prandtl's lifting line at AR_e = 2 s / c
# (root on the body as a reflecting wall, ASSUMPTION): a = 2 pi / (1 + c / s) (supercav_fmu/fins.py).

def wetted_slope(span, chord):
    return 2.0 * math.pi / (1.0 + chord / span)


@pytest.mark.parametrize("aspect_ratio", [0.5, 1.0, 2.0, 4.0])
def test_wetted_plate_slope_at_small_angle_is_two_pi_with_the_span_correction(aspect_ratio):
    # tolerance 1e-12 relative: the law is linear in alpha, so only round-off remains
    alpha = 1e-3
    coefficient = fins.wetted_plate_normal_force_coefficient(alpha, aspect_ratio)
    assert coefficient / alpha == pytest.approx(2.0 * math.pi / (1.0 + 1.0 / aspect_ratio), rel=1e-12)
    # the correction vanishes as AR grows: within 1 / AR of 2 pi (lifting line, 2 pi / (1 + 1/AR))
    assert abs(fins.wetted_plate_normal_force_coefficient(alpha, 1e6) / alpha - 2.0 * math.pi) < 2.0 * math.pi * 1e-6
    assert fins.wetted_plate_normal_force_coefficient(alpha, 0.0) == 0.0


@pytest.mark.parametrize("radius", [0.0, 0.1, 0.17])
def test_fully_wetted_fin_gets_the_wetted_plate_with_fin_wetting_1(radius):
    # no cavity, cavity within the root, cavity wall exactly at the root: the whole span 0.10 m is in the water,
    # the fin does not pierce the cavity (depth <= 0), weight 1; N = q c s 2 pi alpha / (1 + c / s) to
    # round-off, and the chordwise force the friction of both faces
    loads = fins.fin_set_loads(top_fin(), [SPEED, 0.0, 2.0], radius, 0.02, RHO, wetting=1)
    np.testing.assert_allclose(loads.wetting_weights, [1.0])
    alpha = -math.atan2(2.0, SPEED)
    speed = math.hypot(SPEED, 2.0)
    q = 0.5 * RHO * speed ** 2
    expected = q * 0.06 * 0.10 * wetted_slope(0.10, 0.06) * alpha
    np.testing.assert_allclose(loads.normal_forces, [expected], rtol=1e-12)
    ventilated = fins.fin_normal_force(0.10, 0.06, alpha, speed, 0.02, RHO)
    assert expected / ventilated == pytest.approx(4.0 / (1.02 * (1.0 + 0.6)), rel=1e-12)  # 2 pi / (pi/2) / ...
    one_face = fins.fin_chordwise_force(0.10, 0.06, speed, 0.02, RHO)
    total = loads.force_B[0] * math.cos(alpha) - loads.force_B[2] * math.sin(alpha)  # along the inflow: -drag
    assert -total == pytest.approx(2.0 * one_face * math.cos(alpha) + expected * math.sin(alpha), rel=1e-9)


def test_default_wetting_gives_the_loads_of_before_exactly():
    # fin_wetting = 0 (default) must not change a bit: explicit 0 equals the default call, and with 1 a fin that
    # pierces the cavity by more than the band gets exactly the ventilated loads
    for radius, offset in [(0.0, (0.0, 0.0)), (0.17, (0.0, 0.0)), (0.20, (0.01, 0.0)), (0.22, (0.0, 0.03))]:
        default = fins.fin_set_loads(cruciform(), [SPEED, 1.0, -2.0], radius, 0.02, RHO, (0.3, -0.2, 0.1), offset)
        explicit = fins.fin_set_loads(cruciform(), [SPEED, 1.0, -2.0], radius, 0.02, RHO, (0.3, -0.2, 0.1), offset,
                                      wetting=0)
        for a, b in zip(default, explicit):
            np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(default.wetting_weights, 0.0)
    deep = fins.fin_set_loads(top_fin(), [SPEED, 0.0, 2.0], 0.17 + 0.5 * 0.06 + 1e-3, 0.02, RHO, wetting=1)
    ventilated = fins.fin_set_loads(top_fin(), [SPEED, 0.0, 2.0], 0.17 + 0.5 * 0.06 + 1e-3, 0.02, RHO)
    np.testing.assert_array_equal(deep.force_B, ventilated.force_B)
    np.testing.assert_array_equal(deep.wetting_weights, 0.0)


def test_cavity_depth_of_a_fin_at_hand_values():
    # root 0.17, tip 0.27 m: concentric cavity 0.20 m: the fin is 0.03 m deep in it; 0.15 m: 0.02 m short of it
    assert fins.fin_cavity_depth(0.17, 0.27, 0.20) == pytest.approx(0.03)
    assert fins.fin_cavity_depth(0.17, 0.27, 0.15) == pytest.approx(-0.02)
    assert fins.fin_cavity_depth(0.17, 0.27, 0.0) == pytest.approx(-0.17)
    # centre 0.05 m across the fin: distance to the root sqrt(0.17^2 + 0.05^2)
    assert fins.fin_cavity_depth(0.17, 0.27, 0.20, 0.0, 0.05) == pytest.approx(0.20 - math.hypot(0.17, 0.05))
    # centre 0.30 m out along the fin (a cavity crossed away from the root): nearest point the tip
    assert fins.fin_cavity_depth(0.17, 0.27, 0.05, 0.30) == pytest.approx(0.02)


@settings(max_examples=200, deadline=None)
@given(root=st.floats(0.0, 0.3), span=st.floats(0.01, 0.3), rc=st.floats(0.0, 0.6), a=st.floats(-0.3, 0.3),
       b=st.floats(-0.3, 0.3))
def test_the_fin_pierces_the_cavity_exactly_when_its_depth_is_positive(root, span, rc, a, b):
    depth = fins.fin_cavity_depth(root, root + span, rc, a, b)
    immersed = fins.fin_immersed_span(root, root + span, rc, a, b)
    if depth < -1e-12:
        assert immersed == pytest.approx(span, rel=1e-12, abs=1e-12)
    elif depth > 1e-9:
        assert immersed < span


def test_wetting_blend_is_continuous_and_monotone_across_the_band():
    # weight: 1 at depth <= 0, 0 at depth >= band, non-increasing; largest slope of the smooth step 1.5 / band,
    # so neighbouring samples differ by at most 1.5 dp / band (+ round-off): no jump
    band = 0.03
    depth = np.linspace(-0.5 * band, 1.5 * band, 4001)
    weight = fins.wetting_weight(depth, band)
    assert np.all((weight >= 0.0) & (weight <= 1.0))
    assert np.all(np.diff(weight) <= 1e-15)
    assert np.max(np.abs(np.diff(weight))) <= 1.5 * (depth[1] - depth[0]) / band + 1e-12
    assert np.all(weight[depth <= 0.0] == 1.0) and np.all(weight[depth >= band] == 0.0)
    assert fins.wetting_weight(0.5 * band, band) == pytest.approx(0.5)
    # the fin's normal force as the cavity widens through the band (depth p = R_c - r_root): continuous, and its
    # magnitude non-increasing (less wetted law, less span in the water), from the wetted to the ventilated value
    radii = 0.17 + np.linspace(-0.01, 0.06 * 0.5 + 0.01, 801)
    normal = np.array([fins.fin_set_loads(top_fin(), [SPEED, 0.0, 2.0], r, 0.02, RHO, wetting=1).normal_forces[0]
                       for r in radii])
    magnitude = np.abs(normal)
    assert np.all(np.diff(magnitude) <= 1e-9 * magnitude.max())
    assert np.max(np.abs(np.diff(normal))) < 0.02 * magnitude.max()  # 801 samples over a 4x change
    ventilated = fins.fin_set_loads(top_fin(), [SPEED, 0.0, 2.0], radii[-1], 0.02, RHO).normal_forces[0]
    assert normal[-1] == ventilated


@pytest.mark.parametrize("call, text", [
    (lambda: fins.fin_set_loads(top_fin(), [SPEED, 0, 0], 0.2, 0.02, RHO, wetting=2),
     "fin_set_loads: wetting = 2 is outside the valid range [0, 1]"),
    (lambda: fins.fin_set_loads(top_fin(), [SPEED, 0, 0], 0.2, 0.02, RHO, wetting=1, wetting_band=0.0),
     "fin_set_loads: wetting_band = 0.0 is outside the valid range (0, inf] chords"),
    (lambda: fins.wetting_weight(0.01, -1.0), "wetting_weight: band"),
    (lambda: fins.wetted_plate_normal_force_coefficient(2.0, 1.0), "wetted_plate_normal_force_coefficient: angle"),
    (lambda: fins.fin_cavity_depth(0.2, 0.1, 0.3), "fin_cavity_depth: tip_radius"),
])
def test_wetting_rejects_bad_input(call, text):
    with pytest.raises(ParameterError) as info:
        call()
    assert str(info.value).startswith(text)


def test_fin_wetting_parameter_is_refused_out_of_range_with_value_range_and_place():
    from supercav_fmu import interface
    from supercav_fmu.simulation import Simulation

    parameter = interface.by_name()["fin_wetting"]
    assert (parameter.type, parameter.start, parameter.minimum, parameter.maximum) == ("Integer", 0, 0,
                                                                                       len(fins.FIN_WETTING) - 1)
    assert interface.by_name()["fin_wetting_band"].start == fins.DEFAULT_WETTING_BAND
    for value, text in [(2, "fin_wetting = 2 is outside the valid range [0, 1]"),
                        (-1, "fin_wetting = -1 is outside the valid range [0, 1]"),
                        (0.5, "fin_wetting = 0.5 is not an integer")]:
        with pytest.raises(ParameterError) as info:
            Simulation.from_parameters({"fin_wetting": value})
        assert str(info.value).startswith("Simulation.from_parameters: ") and text in str(info.value)
    with pytest.raises(ParameterError, match="fin_wetting_band"):
        Simulation.from_parameters({"fin_wetting_band": 0.0})
    from supercav_fmu.dynamics import VehicleDynamics

    with pytest.raises(ParameterError, match="VehicleDynamics: wetting = 3"):
        VehicleDynamics(None, None, None, fin_wetting=3)


def test_fin_wetting_reaches_the_rig_loads_when_a_fin_is_fully_wetted():
    # the tank rig (validation.rig's parameters) at its level start, 8.5 m/s: the horizontal fins' roots are just
    # below the cavity wall (tank_data/rig_assumptions.toml, fin_span basis), the whole span in the water; with
    # fin_wetting = 1 the fin loads of the time loop's compiled kernel must change, with 0 stay as the default
    from supercav_fmu.dynamics import Controls
    from validation.rig import rig_inputs, rig_parameters
    from validation.tank_data import load_rig_assumptions, load_tank_test
    from supercav_fmu.simulation import Simulation

    rig, tank = load_rig_assumptions(), load_tank_test()
    forces = {}
    for wetting in (None, 0, 1):
        extra = {} if wetting is None else {"fin_wetting": wetting}
        sim = Simulation.from_parameters(rig_parameters(rig, tank, start_pitch_deg=2.0, towing_speed=8.5, **extra))
        sim.set_inputs(rig_inputs(rig, tank, cone_angle_deg=40.0))
        sim.initialize()
        assert sim.dynamics.fin_wetting == (wetting or 0)
        loads = sim.dynamics.loads(sim.state, Controls(cone_angle=sim.initial_cone_angle), sim.cavity,
                                   sim.cavity_pressure())
        forces[wetting] = loads.fin_force_body
    np.testing.assert_array_equal(forces[0], forces[None])
    assert abs(forces[1][1]) > 1.5 * abs(forces[0][1]) > 0.0
