"""Unit tests of supercav_fmu.frames: quaternion algebra, Euler angles, signs of the paper's angles.

References: the conventions of docs/architecture.md; elementary rotation matrices
R_x, R_y, R_z (right-handed) written independently below; Kuipers (1999) for the quaternion
identities. Tolerances: 1e-12 for identities that hold to rounding on O(1) numbers.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from supercav_fmu import frames
from supercav_fmu.checks import ParameterError

TOL = 1e-12

angles = st.floats(min_value=-math.pi, max_value=math.pi, allow_nan=False)
pitches = st.floats(min_value=-math.pi / 2, max_value=math.pi / 2, allow_nan=False)
components = st.floats(min_value=-10.0, max_value=10.0, allow_nan=False)
vectors = st.tuples(components, components, components)
quaternions = st.tuples(components, components, components, components).filter(
    lambda q: sum(c * c for c in q) > 1e-3)


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def same_rotation(p, q):
    """Quaternions p and q represent the same rotation (q or -q)."""
    p = np.asarray(p) / np.linalg.norm(p)
    q = np.asarray(q) / np.linalg.norm(q)
    return min(np.max(np.abs(p - q)), np.max(np.abs(p + q))) < 1e-10


# ------------------------------------------------------------------ quaternion algebra
@given(quaternions, quaternions)
def test_rotation_of_product_is_product_of_rotations(p, q):
    assert_allclose(frames.rotation_matrix(frames.quaternion_multiply(p, q)),
                    frames.rotation_matrix(p) @ frames.rotation_matrix(q), atol=TOL)


@given(quaternions, quaternions, quaternions)
def test_product_is_associative(p, q, r):
    left = frames.quaternion_multiply(frames.quaternion_multiply(p, q), r)
    right = frames.quaternion_multiply(p, frames.quaternion_multiply(q, r))
    assert_allclose(left, right, atol=1e-10 * max(1.0, np.max(np.abs(left))))


def test_hamilton_units():
    # i j = k, j i = -k, i^2 = -1 (Hamilton's rules).
    i, j, k = (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)
    assert_allclose(frames.quaternion_multiply(i, j), k)
    assert_allclose(frames.quaternion_multiply(j, i), -np.array(k))
    assert_allclose(frames.quaternion_multiply(i, i), (-1, 0, 0, 0))
    assert_allclose(frames.quaternion_multiply(j, k), i)


@given(quaternions)
def test_conjugate_is_inverse_of_unit_quaternion(q):
    unit = frames.quaternion_normalize(q)
    assert_allclose(frames.quaternion_multiply(unit, frames.quaternion_conjugate(unit)),
                    frames.IDENTITY_QUATERNION, atol=TOL)


@given(quaternions)
def test_normalize_gives_unit_with_nonnegative_scalar(q):
    unit = frames.quaternion_normalize(q)
    assert abs(np.linalg.norm(unit) - 1.0) < TOL
    assert unit[0] >= 0.0
    assert same_rotation(unit, q)


@given(quaternions)
def test_rotation_matrix_is_proper_orthonormal(q):
    r = frames.rotation_matrix(q)
    assert_allclose(r @ r.T, np.eye(3), atol=TOL)
    assert abs(np.linalg.det(r) - 1.0) < TOL


@given(quaternions)
def test_quaternion_from_rotation_matrix_round_trip(q):
    back = frames.quaternion_from_rotation_matrix(frames.rotation_matrix(q))
    assert same_rotation(back, q)


@pytest.mark.parametrize("q", [(0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1), (0, 1, 1, 0),
                               (1e-9, 0, 0, 1)])
def test_quaternion_from_rotation_matrix_half_turns(q):
    # Rotations by pi: trace = -1, the w pivot fails; Shepperd's other pivots must take over.
    assert same_rotation(frames.quaternion_from_rotation_matrix(frames.rotation_matrix(q)), q)


def test_quaternion_from_rotation_matrix_rejects_non_rotation():
    with pytest.raises(ParameterError, match="not a rotation"):
        frames.quaternion_from_rotation_matrix(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ParameterError, match="shape"):
        frames.quaternion_from_rotation_matrix(np.eye(2))


@given(vectors, angles)
def test_axis_angle_matches_rodrigues(axis, angle):
    assume(np.linalg.norm(axis) > 1e-3)
    n = np.asarray(axis) / np.linalg.norm(axis)
    cross = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    rodrigues = np.eye(3) + math.sin(angle) * cross + (1 - math.cos(angle)) * cross @ cross
    assert_allclose(frames.rotation_matrix(frames.quaternion_from_axis_angle(axis, angle)),
                    rodrigues, atol=TOL)


# ------------------------------------------------------------------ Euler angles
@given(angles, angles, angles)
def test_quaternion_from_euler_is_Ry_Rz_Rx(yaw, pitch, roll):
    # docs/architecture.md: R = R_y(phi) R_z(psi) R_x(gamma).
    expected = rot_y(yaw) @ rot_z(pitch) @ rot_x(roll)
    q = frames.quaternion_from_euler(yaw, pitch, roll)
    assert abs(np.linalg.norm(q) - 1.0) < TOL
    assert_allclose(frames.rotation_matrix(q), expected, atol=TOL)


@given(angles, pitches, angles)
def test_euler_round_trip(yaw, pitch, roll):
    # Away from the gimbal lock the angles come back (modulo 2 pi for yaw and roll).
    assume(math.cos(pitch) > 1e-6)
    back = frames.euler_from_quaternion(frames.quaternion_from_euler(yaw, pitch, roll))
    assert abs(back[1] - pitch) < 1e-9
    for got, want in ((back[0], yaw), (back[2], roll)):
        assert abs(math.remainder(got - want, 2 * math.pi)) < 1e-9


@given(quaternions)
def test_quaternion_euler_quaternion_round_trip_and_ranges(q):
    yaw, pitch, roll = frames.euler_from_quaternion(q)
    assert -math.pi / 2 <= pitch <= math.pi / 2
    assert -math.pi <= yaw <= math.pi and -math.pi <= roll <= math.pi
    # within 1e-4 rad of the gimbal lock yaw and roll are ill-conditioned (tested separately below)
    assume(math.cos(pitch) > 1e-4)
    assert same_rotation(frames.quaternion_from_euler(yaw, pitch, roll), q)


@pytest.mark.parametrize("pitch", [math.pi / 2, -math.pi / 2])
def test_euler_at_gimbal_lock(pitch):
    # Only phi -+ gamma is defined; roll is reported 0 and the rotation is still reproduced.
    q = frames.quaternion_from_euler(0.3, pitch, -0.5)
    yaw, pitch_back, roll = frames.euler_from_quaternion(q)
    assert roll == 0.0
    assert abs(pitch_back - pitch) < 1e-7
    assert same_rotation(frames.quaternion_from_euler(yaw, pitch_back, roll), q)


def test_pitch_beyond_quarter_turn_maps_into_range():
    # psi = 2 rad (nose past the vertical) is the same attitude as psi = pi - 2, yaw and roll + pi.
    q = frames.quaternion_from_euler(0.1, 2.0, 0.2)
    yaw, pitch, roll = frames.euler_from_quaternion(q)
    assert abs(pitch - (math.pi - 2.0)) < 1e-12
    assert same_rotation(frames.quaternion_from_euler(yaw, pitch, roll), q)


# ------------------------------------------------------------------ vector transforms
@given(quaternions, vectors)
def test_body_to_earth_is_rotation_matrix_and_inverse_of_earth_to_body(q, v):
    earth = frames.body_to_earth(q, v)
    assert_allclose(earth, frames.rotation_matrix(q) @ np.asarray(v), atol=1e-11)
    assert_allclose(frames.earth_to_body(q, earth), v, atol=1e-11)


def test_accepts_tuple_list_and_array():
    q = frames.quaternion_from_euler(0.1, 0.2, 0.3)
    expected = frames.body_to_earth(q, np.array([1.0, 2.0, 3.0]))
    assert_allclose(frames.body_to_earth(tuple(q), (1.0, 2.0, 3.0)), expected)
    assert_allclose(frames.body_to_earth(list(q), [1, 2, 3]), expected)


# ------------------------------------------------------------------ signs (architecture)
SMALL = math.radians(2.0)


def test_positive_pitch_raises_the_nose():
    nose = frames.body_to_earth(frames.quaternion_from_euler(0.0, SMALL, 0.0), (1, 0, 0))
    assert nose[1] > 0.0
    assert abs(nose[1] - math.sin(SMALL)) < TOL


def test_positive_yaw_turns_the_nose_to_port():
    nose = frames.body_to_earth(frames.quaternion_from_euler(SMALL, 0.0, 0.0), (1, 0, 0))
    assert nose[2] < 0.0  # z_E is starboard


def test_positive_roll_lowers_the_starboard_side():
    # Right-handed about +x_b (forward): y_b turns towards +z_E (starboard), z_b goes down.
    q = frames.quaternion_from_euler(0.0, 0.0, SMALL)
    assert frames.body_to_earth(q, (0, 0, 1))[1] < 0.0
    assert frames.body_to_earth(q, (0, 1, 0))[2] > 0.0


def test_frames_are_right_handed():
    q = frames.quaternion_from_euler(0.3, -0.2, 0.9)
    x, y, z = (frames.body_to_earth(q, e) for e in np.eye(3))
    assert_allclose(np.cross(x, y), z, atol=TOL)


def test_positive_delta_z_tilts_cavitator_axis_up():
    axis = frames.cavitator_axis(SMALL, 0.0)
    assert axis[1] > 0.0 and abs(axis[2]) < TOL
    assert abs(axis[1] - math.sin(SMALL)) < TOL


def test_positive_delta_y_turns_cavitator_axis_to_port():
    axis = frames.cavitator_axis(0.0, SMALL)
    assert axis[2] < 0.0 and abs(axis[1]) < TOL


@given(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0))
def test_cavitator_axis_is_Ry_Rz_applied_to_x_b(delta_z, delta_y):
    expected = rot_y(delta_y) @ rot_z(delta_z) @ np.array([1.0, 0.0, 0.0])
    axis = frames.cavitator_axis(delta_z, delta_y)
    assert_allclose(axis, expected, atol=TOL)
    assert abs(np.linalg.norm(axis) - 1.0) < TOL


def test_angle_of_attack_positive_when_nose_above_velocity():
    # Horizontal velocity, nose pitched up by SMALL: the water comes from below, alpha = SMALL.
    q = frames.quaternion_from_euler(0.0, SMALL, 0.0)
    v_body = frames.earth_to_body(q, (120.0, 0.0, 0.0))
    assert v_body[1] < 0.0
    assert abs(frames.angle_of_attack(v_body) - SMALL) < TOL


def test_sliding_angle_positive_for_starboard_velocity_component():
    # Nose yawed to port (phi > 0), velocity along x_E: the velocity is to starboard of the nose.
    q = frames.quaternion_from_euler(SMALL, 0.0, 0.0)
    v_body = frames.earth_to_body(q, (120.0, 0.0, 0.0))
    assert v_body[2] > 0.0
    assert abs(frames.sliding_angle(v_body) - SMALL) < TOL


@given(st.floats(0.1, 200.0), st.floats(-1.5, 1.5), st.floats(-1.5, 1.5))
def test_flow_angles_reconstruct_the_velocity(speed, alpha, beta):
    v_body = speed * np.array([math.cos(beta) * math.cos(alpha), -math.cos(beta) * math.sin(alpha),
                               math.sin(beta)])
    assert abs(frames.angle_of_attack(v_body) - alpha) < 1e-9
    assert abs(frames.sliding_angle(v_body) - beta) < 1e-9


@given(st.floats(-1.2, 1.2), st.floats(-0.3, 0.3), st.floats(1.0, 200.0))
def test_vertical_plane_path_angle_is_pitch_minus_attack(pitch, vartheta, speed):
    # Paper section 8: vartheta = psi - alpha (exact in the vertical plane, zero roll and yaw).
    q = frames.quaternion_from_euler(0.0, pitch, 0.0)
    v_earth = speed * np.array([math.cos(vartheta), math.sin(vartheta), 0.0])
    alpha = frames.angle_of_attack(frames.earth_to_body(q, v_earth))
    got_vartheta, got_chi = frames.path_angles(v_earth)
    assert abs(got_vartheta - vartheta) < 1e-9
    assert abs(got_vartheta - (pitch - alpha)) < 1e-9
    assert got_chi == 0.0


@given(st.floats(-1.2, 1.2), st.floats(-0.3, 0.3), st.floats(1.0, 200.0))
def test_course_path_angle_is_yaw_minus_sliding(yaw, chi, speed):
    # Paper section 8: chi = phi - beta_y (exact in the horizontal plane, zero roll and pitch).
    q = frames.quaternion_from_euler(yaw, 0.0, 0.0)
    v_earth = speed * np.array([math.cos(chi), 0.0, -math.sin(chi)])
    beta = frames.sliding_angle(frames.earth_to_body(q, v_earth))
    got_vartheta, got_chi = frames.path_angles(v_earth)
    assert abs(got_chi - chi) < 1e-9
    assert abs(got_chi - (yaw - beta)) < 1e-9
    assert abs(got_vartheta) < 1e-15


def test_climbing_path_angle_positive():
    vartheta, chi = frames.path_angles((100.0, 5.0, 0.0))
    assert vartheta > 0.0 and chi == 0.0
    assert frames.path_angles((100.0, 0.0, -5.0))[1] > 0.0  # velocity to port: chi > 0


def test_flow_angles_at_rest_are_zero():
    assert frames.angle_of_attack((0.0, 0.0, 0.0)) == 0.0
    assert frames.sliding_angle((0.0, 0.0, 0.0)) == 0.0
    assert frames.path_angles((0.0, 0.0, 0.0)) == (0.0, 0.0)


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize("call, pattern", [
    (lambda: frames.rotation_matrix((0.0, 0.0, 0.0, 0.0)), r"rotation_matrix: q = .* norm"),
    (lambda: frames.rotation_matrix((1.0, 0.0, math.nan, 0.0)), r"rotation_matrix: q = .* not finite"),
    (lambda: frames.body_to_earth((1, 0, 0, 0), (1.0, 2.0)), r"body_to_earth: v_body .* 2 components"),
    (lambda: frames.earth_to_body((1, 0, 0, 0), np.zeros((3, 1))), r"earth_to_body: v_earth has shape"),
    (lambda: frames.body_to_earth((1, 0, 0, 0), (1.0, math.inf, 0.0)), r"v_body = .* not finite"),
    (lambda: frames.quaternion_from_euler(math.nan, 0, 0), r"quaternion_from_euler: yaw = nan"),
    (lambda: frames.cavitator_axis(0.0, "a"), r"cavitator_axis: delta_y = 'a' is not a number"),
    (lambda: frames.angle_of_attack("abc"), r"angle_of_attack: v_body"),
    (lambda: frames.quaternion_normalize((1e-13, 0, 0, 0)), r"quaternion_normalize: q .* norm"),
    (lambda: frames.quaternion_from_axis_angle((0, 0, 0), 1.0), r"axis .* length"),
], ids=["rotation_matrix-zero", "rotation_matrix-nan", "body_to_earth-2-vector", "earth_to_body-shape",
        "body_to_earth-inf", "quaternion_from_euler-nan", "cavitator_axis-text", "angle_of_attack-text",
        "quaternion_normalize-tiny", "quaternion_from_axis_angle-zero-axis"])
def test_bad_input_raises_parameter_error_naming_argument(call, pattern):
    with pytest.raises(ParameterError, match=pattern):
        call()


def test_parameter_error_is_value_error():
    with pytest.raises(ValueError):
        frames.rotation_matrix((0, 0, 0, 0))


@settings(max_examples=30)
@given(quaternions)
@example((-5e-324, 0.0, -2.0, 0.0))
def test_non_unit_quaternion_rotates_like_its_normalised_self(q):
    # the Euler angles compared modulo 2 pi: at a roll of exactly +-pi both are the same attitude (hypothesis found
    # q = (-5e-324, 0, -2, 0) on 2026-12-14: roll +pi from q, -pi from its normalised (sign-canonical) self)
    unit = frames.quaternion_normalize(q)
    assert_allclose(frames.rotation_matrix(q), frames.rotation_matrix(unit), atol=TOL)
    difference = np.asarray(frames.euler_from_quaternion(q)) - np.asarray(frames.euler_from_quaternion(unit))
    assert_allclose(np.angle(np.exp(1j * difference)), 0.0, atol=1e-9)
