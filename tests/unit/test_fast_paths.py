"""The time loop's fast paths (scalar kernels, issue 3 "Speed") against reference implementations.

Reference: the numpy implementations of the same formulas as they were before the speed work
(``fins.py`` / ``planing.py`` at commit c7c85e0, ``cavitator.py`` at 1690a45), restated below in
condensed form as the oracle, plus the loads of ``dynamics.VehicleDynamics.loads`` re-assembled
from the *checked public* functions (the pre-speed ``loads``). Every comparison is to 1e-12
relative (``RTOL``), with an absolute floor of 1e-12 times the scale of the inputs for components
that cancel to zero. Random inputs: hypothesis.
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from supercav_fmu import fins, frames, planing
from supercav_fmu.cavitator import Cavitator, cavitator_axis
from supercav_fmu.checks import ParameterError
from supercav_fmu.fast_paths import apply_kernel, cross3
from supercav_fmu.water import Water

#: Relative tolerance of every fast-path comparison (the brief: round-off only).
RTOL = 1e-12

finite = st.floats(min_value=-10.0, max_value=10.0, allow_nan=False)
positive = st.floats(min_value=1e-3, max_value=10.0)
unit_vectors = st.tuples(finite, finite, finite).filter(lambda v: math.hypot(*v) > 1e-3)


def close(actual, expected, scale=1.0):
    np.testing.assert_allclose(actual, expected, rtol=RTOL, atol=1e-12 * scale)


# ---------------------------------------------------------------------------------------------
# fast_paths helpers
# ---------------------------------------------------------------------------------------------

def test_apply_kernel_returns_float_for_scalars_and_broadcast_arrays_otherwise():
    assert apply_kernel(lambda a, b: a * b, 2.0, 3) == 6.0
    assert type(apply_kernel(lambda a, b: a * b, np.float64(2.0), 3)) is float
    out = apply_kernel(lambda a, b: a + b, [1.0, 2.0], [[10.0], [20.0]])
    assert out.shape == (2, 2)
    close(out, [[11.0, 12.0], [21.0, 22.0]])
    first, second = apply_kernel(lambda a: (a, -a), np.zeros((0,)), outputs=2)
    assert first.shape == (0,) and second.shape == (0,)


@given(unit_vectors, unit_vectors)
def test_cross3_is_numpy_cross(a, b):
    close(cross3(a, b), np.cross(a, b), scale=100.0)


# ---------------------------------------------------------------------------------------------
# fins: reference = the numpy code before the speed work
# ---------------------------------------------------------------------------------------------

def _reference_wetted_segments(root, tip, cavity, a, b):
    root, tip, cavity, a, b = (np.asarray(x, dtype=float) for x in (root, tip, cavity, a, b))
    half_chord_sq = cavity ** 2 - b ** 2
    crosses = half_chord_sq > 0.0
    half = np.sqrt(np.where(crosses, half_chord_sq, 0.0))
    end1 = np.clip(np.where(crosses, a - half, tip), root, tip)
    start2 = np.clip(np.where(crosses, a + half, tip), root, tip)
    length1 = np.where(crosses, end1 - root, tip - root)
    length2 = np.where(crosses, tip - start2, 0.0)
    length = length1 + length2
    centroid_sum = length1 * 0.5 * (root + np.where(crosses, end1, tip)) + length2 * 0.5 * (start2 + tip)
    centroid = np.where(length > 0.0, centroid_sum / np.where(length > 0.0, length, 1.0), 0.5 * (root + tip))
    return length, centroid


def _reference_fin_set_loads(fin_set, velocity, radii, sigma, density, omega, offsets, model="tulin",
                             reference_area=None, nu=1e-6, wetting=0, band=0.5):
    count = fin_set.count
    offsets = np.broadcast_to(np.asarray(offsets, dtype=float), (count, 2))
    radii = np.broadcast_to(np.asarray(radii, dtype=float), (count,))
    phi = np.asarray(fin_set.roll_angles)
    e_s = np.stack([np.zeros_like(phi), np.cos(phi), np.sin(phi)], axis=-1)
    e_n = np.stack([np.zeros_like(phi), -np.sin(phi), np.cos(phi)], axis=-1)
    offset3 = np.column_stack([np.zeros(count), offsets])
    along = np.sum(offset3 * e_s, axis=1)
    across = np.sum(offset3 * e_n, axis=1)
    root = np.asarray(fin_set.root_radii)
    tip = root + np.asarray(fin_set.spans)
    spans, centroids = _reference_wetted_segments(root, tip, radii, along, across)
    x_b = np.array([1.0, 0.0, 0.0])
    points = np.asarray(fin_set.axial_positions)[:, None] * x_b + centroids[:, None] * e_s
    delta = np.asarray(fin_set.deflections)[:, None]
    n_p = np.cos(delta) * e_n + np.sin(delta) * x_b
    t_p = -np.cos(delta) * x_b + np.sin(delta) * e_n
    water = -(np.asarray(velocity) + np.cross(omega, points))
    u_n = np.sum(water * n_p, axis=1)
    u_t = np.sum(water * t_p, axis=1)
    speed = np.hypot(u_n, u_t)
    alpha = np.where(speed > 0.0, np.arctan2(u_n, u_t), 0.0)
    chords = np.asarray(fin_set.chords)
    q = 0.5 * density * speed ** 2
    if model == "tulin":
        normal = q * chords * spans * (math.pi / 2.0) * (1.0 + sigma) * alpha
    elif model == "free-streamline":  # Kirchhoff-Rayleigh plate, odd in alpha, times (1 + sigma)
        normal = q * chords * spans * (1.0 + sigma) * 2.0 * math.pi * np.sin(alpha) / (4.0 + math.pi * np.abs(np.sin(alpha)))
    else:  # dzielski-kurdila, half of the pair force per fin
        normal = 0.5 * (0.5 * q * reference_area * 0.82 * (1.0 + sigma) * alpha * np.where(spans > 0.0, 1.0, 0.0))
    reynolds = np.clip(speed * chords / nu, 1.0e5, 1.0e10)
    c_f = 0.075 / (np.log10(reynolds) - 2.0) ** 2  # ITTC-1957, the fins' default
    chordwise = q * chords * spans * c_f
    if wetting:  # fin_wetting = 1 (fins.py, "Fully wetted fins"): depth of the fin in the cavity, smooth step
        nearest = np.clip(along, root, tip)
        depth = radii - np.hypot(nearest - along, across)
        t = np.clip(depth / (band * chords), 0.0, 1.0)
        weight = 1.0 - t * t * (3.0 - 2.0 * t)
        aspect = spans / chords
        slope = np.where(aspect > 0.0, 2.0 * math.pi / (1.0 + 1.0 / np.where(aspect > 0.0, aspect, 1.0)), 0.0)
        normal = weight * q * chords * spans * slope * alpha + (1.0 - weight) * normal
        chordwise = weight * 2.0 * chordwise + (1.0 - weight) * chordwise
    forces = normal[:, None] * n_p + chordwise[:, None] * t_p
    return forces.sum(axis=0), np.cross(points, forces).sum(axis=0), spans, alpha, normal


@settings(max_examples=200, deadline=None)
@given(st.floats(0.0, 0.5), st.floats(0.01, 0.5), st.floats(0.0, 0.6), st.floats(-0.3, 0.3), st.floats(-0.3, 0.3))
def test_wetted_segment_kernel_matches_the_numpy_reference(root, span, cavity, along, across):
    length, centroid = fins._wetted_segment(root, root + span, cavity, along, across)
    ref_length, ref_centroid = _reference_wetted_segments(root, root + span, cavity, along, across)
    close(length, ref_length)
    close(centroid, ref_centroid)
    close(fins.fin_immersed_span(root, root + span, cavity, along, across), ref_length)


@settings(max_examples=150, deadline=None)
@given(st.sampled_from(fins.FIN_MODELS), st.sampled_from(range(len(fins.FIN_WETTING))),
       st.tuples(st.floats(100.0, 130.0), st.floats(-3.0, 3.0), st.floats(-3.0, 3.0)),
       st.tuples(st.floats(-0.5, 0.5), st.floats(-0.5, 0.5), st.floats(-0.5, 0.5)),
       st.floats(0.05, 0.3), st.floats(0.0, 0.1), st.floats(-0.05, 0.05), st.floats(-0.05, 0.05),
       st.floats(-0.1, 0.1))
def test_fin_set_kernel_matches_the_numpy_reference(model, wetting, velocity, omega, radius, sigma, off_y, off_z,
                                                    deflection):
    # radius 0.05-0.3 m about the root 0.17 m and the tip 0.29 m: with fin_wetting = 1 the fins are wholly wetted,
    # in the blend band (0.05 m: half the 0.1 m chord) or ventilated
    # the default vehicle's layout: top and bottom fins 0.05 m ahead of the transom (vehicle.default_fins)
    fin_set = fins.FinSet(roll_angles=(0.0, math.pi), axial_positions=(-1.95, -1.95), root_radii=0.17,
                          spans=0.12, chords=0.1).with_common_deflection(about_y=deflection)
    options = {"reference_area": 0.0154} if model == "dzielski-kurdila" else {}
    force, moment = fins.fin_set_force_moment(fin_set, velocity, [radius, radius], sigma, 1000.0, omega,
                                              [(off_y, off_z)] * 2, model=model, wetting=wetting, **options)
    ref_force, ref_moment, ref_spans, ref_alpha, ref_normal = _reference_fin_set_loads(
        fin_set, velocity, radius, sigma, 1000.0, omega, (off_y, off_z), model, options.get("reference_area"),
        wetting=wetting)
    scale = float(np.max(np.abs(np.concatenate([ref_force, ref_moment])))) + 1.0
    close(force, ref_force, scale)
    close(moment, ref_moment, scale)
    public = fins.fin_set_loads(fin_set, velocity, radius, sigma, 1000.0, angular_velocity_B=omega,
                                cavity_offset_B=(off_y, off_z), model=model, wetting=wetting, **options)
    close(public.force_B, ref_force, scale)
    close(public.moment_B, ref_moment, scale)
    close(public.immersed_spans, ref_spans)
    close(public.angles_of_attack, ref_alpha)
    close(public.normal_forces, ref_normal, scale)


def test_fin_kernel_keeps_the_range_checks_of_the_public_functions():
    fin_set = fins.FinSet(roll_angles=(0.0,), axial_positions=(-1.95,), root_radii=0.17, spans=0.12, chords=0.1)
    with pytest.raises(ParameterError, match="sigma"):
        fins.fin_set_force_moment(fin_set, (120.0, 0.0, 0.0), [0.1], 1.5, 1000.0, (0.0, 0.0, 0.0), [(0.0, 0.0)])
    with pytest.raises(ParameterError, match="angle_of_attack"):  # water from behind the fin
        fins.fin_set_force_moment(fin_set, (-120.0, 0.0, 10.0), [0.1], 0.02, 1000.0, (0.0, 0.0, 0.0), [(0.0, 0.0)])


# ---------------------------------------------------------------------------------------------
# planing: reference = the numpy code before the speed work
# ---------------------------------------------------------------------------------------------

def _reference_planing_normal_force(immersion, gap, incidence, radius, speed, density, model):
    h = max(immersion / radius, 0.0)
    g = max(gap / radius, 0.0)
    denominator = (h + g) ** 2
    gap_factor = h * (h + 2.0 * g) / (denominator if denominator > 0.0 else 1.0) if h > 0.0 else 0.0
    immersion_factor = (1.0 + h) / (1.0 + 2.0 * h)
    term = np.sin(incidence) * np.cos(incidence) if model == "logvinovich-nonlinear" else incidence
    force = math.pi * density * speed ** 2 * radius ** 2 * gap_factor * immersion_factor * max(term, 0.0)
    return force if immersion / radius > 0.0 else 0.0


def _reference_contact_geometry(point, radius, centre, cavity, axis):
    axis = np.asarray(axis) / np.linalg.norm(axis)
    offset = np.asarray(point) - np.asarray(centre)
    offset = offset - np.dot(offset, axis) * axis
    distance = np.linalg.norm(offset)
    direction = np.zeros(3) if distance <= 1e-12 * max(radius + cavity, 1.0) else offset / distance
    return distance + radius - cavity, direction, cavity - radius


def _reference_body_slope(body, axis, e):
    aft = -np.asarray(body) / np.linalg.norm(body)
    axis = np.asarray(axis) / np.linalg.norm(axis)
    if np.dot(aft, axis) < 0.0:
        axis = -axis
    if np.linalg.norm(e) == 0.0:
        return 0.0
    return float(np.arctan2(np.dot(aft, e), np.dot(aft, axis)))


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(planing.PLANING_MODELS), st.floats(-0.05, 0.2), st.floats(-0.05, 0.1),
       st.floats(-1.5, 1.5), st.floats(0.05, 0.5), st.floats(0.0, 150.0))
def test_planing_kernels_match_the_reference(model, immersion, gap, incidence, radius, speed):
    expected = _reference_planing_normal_force(immersion, gap, incidence, radius, speed, 1000.0, model)
    scale = 1000.0 * speed ** 2 * radius ** 2 + 1.0
    close(planing.normal_force_kernel(immersion, gap, incidence, radius, speed, 1000.0, model), expected, scale)
    close(planing.planing_normal_force(immersion, gap, incidence, radius, speed, 1000.0, model), expected, scale)
    close(planing.pressure_drag_kernel(immersion, gap, incidence, radius, speed, 1000.0, model),
          expected * math.sin(max(incidence, 0.0)), scale)
    vector = planing.planing_normal_force([immersion, immersion], gap, incidence, radius, speed, 1000.0, model)
    close(vector, [expected, expected], scale)


@settings(max_examples=200, deadline=None)
@given(st.tuples(finite, finite, finite), st.tuples(finite, finite, finite), unit_vectors, unit_vectors,
       st.floats(0.05, 0.5), st.floats(0.0, 1.0))
def test_contact_geometry_and_slope_kernels_match_the_reference(point, centre, axis, body, radius, cavity):
    # well-conditioned cases only: the contact direction of a body axis within 1 mm of the cavity axis
    # is round-off amplified by 1/distance in any implementation
    assume(np.linalg.norm(np.cross(np.subtract(point, centre), axis)) >= 1e-3 * np.linalg.norm(axis))
    immersion, e_x, e_y, e_z, gap = planing.contact_geometry_kernel(*point, *centre, *axis, radius, cavity)
    ref_immersion, ref_direction, ref_gap = _reference_contact_geometry(point, radius, centre, cavity, axis)
    close(immersion, ref_immersion, 10.0)
    close((e_x, e_y, e_z), ref_direction, 1e3)
    close(gap, ref_gap)
    public = planing.contact_geometry(point, body, radius, centre, cavity, axis)
    close(public[0], ref_immersion, 10.0)
    close(public[1], ref_direction, 1e3)
    close(public[2], ref_gap)
    slope = planing.body_slope_kernel(*body, *axis, e_x, e_y, e_z)
    close(slope, _reference_body_slope(body, axis, (e_x, e_y, e_z)), 1e3)
    close(planing.body_slope_in_contact_plane(body, axis, (e_x, e_y, e_z)), slope)
    force = planing.force_vector_kernel(2.0, e_x, e_y, e_z, 0.5, *body)
    close(force, -2.0 * np.array([e_x, e_y, e_z]) - 0.5 * np.asarray(body) / np.linalg.norm(body), 10.0)
    close(planing.planing_force_vector(2.0, (e_x, e_y, e_z), 0.5, body), force)


def test_planing_vectorised_over_stations_keeps_its_shapes():
    points = np.array([[0.0, -0.1, 0.0], [0.0, 0.2, 0.0], [0.0, 0.0, 0.0]])
    immersion, direction, gap = planing.contact_geometry(points, (1.0, 0.0, 0.0), 0.17, np.zeros(3), 0.2,
                                                         (1.0, 0.0, 0.0))
    assert immersion.shape == (3,) and direction.shape == (3, 3) and gap.shape == (3,)
    close(direction[0], (0.0, -1.0, 0.0))
    close(direction[2], (0.0, 0.0, 0.0))
    assert isinstance(planing.gap_factor(0.5, 0.1), float)


# ---------------------------------------------------------------------------------------------
# cavitator and frames
# ---------------------------------------------------------------------------------------------

def _reference_cavitator_loads(cavitator, velocity, sigma, delta_z, delta_y, water):
    velocity = np.asarray(velocity, dtype=float)
    speed = float(np.linalg.norm(velocity))
    v_hat = velocity / speed
    axis = cavitator_axis(delta_z, delta_y)
    normal = axis - np.dot(axis, v_hat) * v_hat
    sin_delta = float(np.linalg.norm(normal))
    inclination = math.atan2(sin_delta, float(np.dot(axis, v_hat)))
    lift_direction = normal / sin_delta if sin_delta > 0.0 else np.zeros(3)
    reynolds = speed * cavitator.generatrix_length / water.kinematic_viscosity
    c_f = 0.0 if cavitator.is_disk else 0.455 / np.log10(reynolds) ** 2.58 / math.sin(0.5 * cavitator.cone_angle)
    c_y = cavitator._c_y0_delta * (1.0 + sigma) * inclination
    c_x = cavitator._c_x0 * (1.0 + sigma) + c_y * math.sin(inclination) + c_f
    q_area = 0.5 * water.density * speed ** 2 * cavitator.base_area
    return -q_area * c_x * v_hat + q_area * c_y * lift_direction, lift_direction


@settings(max_examples=150, deadline=None)
@given(st.floats(30.0, 180.0), st.tuples(st.floats(80.0, 150.0), st.floats(-10.0, 10.0), st.floats(-10.0, 10.0)),
       st.floats(0.0, 0.2), st.floats(-0.15, 0.15), st.floats(-0.15, 0.15))
def test_cavitator_kernel_matches_the_reference(cone_deg, velocity, sigma, delta_z, delta_y):
    water = Water()
    cavitator = Cavitator(0.1, math.radians(cone_deg))
    loads = cavitator.loads(velocity, sigma, delta_z, delta_y, water)
    kernel = cavitator.loads_kernel(*velocity, sigma, delta_z, delta_y, water.density, water.kinematic_viscosity)
    ref_force, ref_lift_direction = _reference_cavitator_loads(cavitator, velocity, sigma, delta_z, delta_y, water)
    scale = float(np.linalg.norm(ref_force))
    close(loads.force, ref_force, scale)
    close(kernel[0:3], ref_force, scale)
    close(kernel[8:11], ref_lift_direction)
    assert kernel[3] == loads.drag and kernel[13] == loads.lift_coefficient


@given(st.tuples(finite, finite, finite, finite).filter(lambda q: math.hypot(*q) > 1e-2), unit_vectors)
def test_rotation_rows_rotate_as_the_quaternion_product(q, v):
    # reference: v_E = q (0, v) q* / |q|^2 with the Hamilton product of frames.quaternion_multiply
    rows = np.array(frames.rotation_rows(*q))
    pure = frames.quaternion_multiply(frames.quaternion_multiply(q, (0.0, *v)), frames.quaternion_conjugate(q))
    close(rows @ np.asarray(v), np.asarray(pure[1:]) / float(np.dot(q, q)), 100.0)
    close(frames.rotation_matrix(q), rows)
    close(frames.cavitator_axis(0.1, -0.2), frames.cavitator_axis_components(0.1, -0.2))


# ---------------------------------------------------------------------------------------------
# dynamics: VehicleDynamics.loads against the loads assembled from the checked public functions
# ---------------------------------------------------------------------------------------------

def _reference_vehicle_loads(dynamics, state, controls, cavity, cavity_pressure):
    """``VehicleDynamics.loads`` as of ce33d35 (before the dynamics.py patch of 21e20d5, applied in 2796803) written with the public,
    checked functions.
    Update together with ``dynamics.loads`` when its physics changes."""
    from supercav_fmu.dynamics import WALL_SLOPE_BASE

    water, vehicle = dynamics.water, dynamics.vehicle
    position, velocity, rates = state[0:3], state[3:6], state[10:13]
    rot = frames.rotation_matrix(state[6:10])
    body_axis = rot[:, 0]
    v_cav_b = rot.T @ velocity + np.cross(rates, dynamics.r_cavitator)
    depth_n = -float((position + rot @ dynamics.r_cavitator)[1])
    sigma = 2.0 * (float(water.pressure_at_depth(depth_n)) - cavity_pressure) / (water.density * float(v_cav_b @ v_cav_b))
    dynamics.cavitator.cone_angle = controls.cone_angle
    cav = dynamics.cavitator.loads(v_cav_b, sigma, controls.delta_z, controls.delta_y, water)
    force_b = dynamics._cavitator_force_body(cav)
    moment_b = np.cross(dynamics.r_cavitator, force_b)
    transom = position + rot @ dynamics.r_transom
    points = [transom, position + rot @ dynamics.r_transom_forward]
    points.extend(position + rot @ r for r in dynamics.r_fin_stations)
    radii, centres, axes, paths = cavity.query(np.stack(points), return_axis=True, return_path=True)
    force_e = dynamics.gravity_force.copy()
    radius_b = vehicle.body_radius
    v_transom = velocity + rot @ np.cross(rates, dynamics.r_transom)
    speed_t = float(np.linalg.norm(v_transom))
    planing_force = 0.0
    assert radii[0] > 0.0, "the reference covers the transom inside the cavity"
    immersion, direction, gap = planing.contact_geometry(transom, body_axis, radius_b, centres[0], radii[0], axes[0])
    if immersion > 0.0 and radii[1] > 0.0:
        body_slope = planing.body_slope_in_contact_plane(body_axis, axes[0], direction)
        wall_shift = float((centres[0] - centres[1]) @ direction) + float(radii[0] - radii[1])
        profile_velocity = float(np.linalg.norm(v_cav_b)) * paths[0]
        immersion_rate = float((v_transom - profile_velocity) @ direction)
        incidence = (body_slope - math.atan(wall_shift / WALL_SLOPE_BASE)
                     + dynamics.planing_rate_factor * immersion_rate / speed_t)
        incidence = min(max(incidence, -0.5 * math.pi), 0.5 * math.pi)
        planing_force = planing.planing_normal_force(immersion, gap, incidence, radius_b, speed_t, water.density,
                                                     dynamics.planing_model)
        if planing_force > 0.0:
            drag = planing.planing_drag(immersion, gap, incidence, radius_b, speed_t, water.density,
                                        dynamics.planing_model)
            planing_e = planing.planing_force_vector(planing_force, direction, drag, body_axis)
            force_e += planing_e
            moment_b += rot.T @ np.cross(transom + radius_b * direction - position, planing_e)
    if dynamics.fin_set is not None:
        offsets = np.array([(rot.T @ (c - p))[1:] for c, p in zip(centres[2:], points[2:])])
        fin = fins.fin_set_loads(dynamics.fin_set, rot.T @ velocity, radii[2:], max(sigma, 0.0), water.density,
                                 angular_velocity_B=rates, cavity_offset_B=offsets, model=dynamics.fin_model,
                                 **dynamics._fin_options)
        force_b += fin.force_B
        moment_b += fin.moment_B
    if dynamics.roll_control:
        from supercav_fmu.dynamics import ROLL_CONTROL_FREQUENCY as omega

        roll = frames.euler_from_quaternion(state[6:10])[2]
        moment_b[0] -= dynamics.inertia[0, 0] * (2.0 * 0.7 * omega * float(rates[0]) + omega * omega * roll)
    total_e = force_e + rot @ force_b
    v_hat = velocity / np.linalg.norm(velocity)
    thrust = -float(total_e @ v_hat) / float(body_axis @ v_hat)
    return total_e + thrust * body_axis, moment_b, planing_force


def _balanced_simulation(parameters):
    from supercav_fmu.simulation import Simulation

    simulation = Simulation.from_parameters(parameters)
    simulation.set_inputs({"cone_angle": 40.0})
    simulation.initialize()
    return simulation


@pytest.fixture(scope="module")
def balanced_simulation():
    return _balanced_simulation({})


@pytest.fixture(scope="module", params=[(k, 0) for k in range(len(fins.FIN_MODELS))] + [(0, 1)],
                ids=[*fins.FIN_MODELS, "tulin-fin_wetting-1"])
def balanced_simulation_per_fin_model(request):
    """The 40 deg balance with each FMU ``fin_model`` index (and ``fin_wetting = 1``, where the bottom fin, 2 mm
    into the cavity at the balance, is in the blend band): the interface parameters must reach
    ``VehicleDynamics`` (and through it the compiled loads) as the model of that index."""
    model, wetting = request.param
    simulation = _balanced_simulation({"fin_model": model, "fin_wetting": wetting})
    assert simulation.dynamics.fin_model == fins.FIN_MODELS[model]
    assert simulation.dynamics.fin_wetting == wetting
    return simulation


@settings(max_examples=40, deadline=None)
@given(st.floats(-0.02, 0.02), st.floats(-0.01, 0.01), st.floats(-0.3, 0.3), st.floats(-0.5, 0.5),
       st.floats(-0.02, 0.02))
def test_vehicle_loads_match_the_public_function_assembly(balanced_simulation_per_fin_model, d_depth, d_pitch,
                                                          d_rate, d_vy, d_delta):
    # states near the balanced start of the paper's 40 deg run (sections 6-7), transom in the cavity; each
    # fin model, so that an index the interface accepts but the loads do not use fails here
    simulation = balanced_simulation_per_fin_model
    dynamics = simulation.dynamics
    state = simulation.state.copy()
    state[1] += d_depth
    q = frames.quaternion_multiply(state[6:10], frames.quaternion_from_axis_angle((0.0, 0.0, 1.0), d_pitch))
    state[6:10] = q
    state[12] += d_rate
    state[4] += d_vy
    controls = simulation.controls(simulation.state)
    controls.delta_z += d_delta
    pressure = simulation.cavity_pressure()
    loads = dynamics.loads(state, controls, simulation.cavity, pressure)
    ref_force, ref_moment, ref_planing = _reference_vehicle_loads(dynamics, state, controls, simulation.cavity,
                                                                  pressure)
    # near the balance the totals are residues of cancelling terms: the round-off scale is the size
    # of the terms, the weight m g [N] and its moment over the body length m g L [N m]
    weight = dynamics.vehicle.mass * dynamics.water.gravity
    close(loads.force_earth, ref_force, weight)
    close(loads.moment_body, ref_moment, weight * dynamics.vehicle.length)
    close(loads.planing_force, ref_planing, weight)


# ---------------------------------------------------------------------------------------------
# cavity_unsteady.query: reference = the vectorised numpy query before the speed work (034f8a8)
# ---------------------------------------------------------------------------------------------

def _reference_query(cavity, points):
    from supercav_fmu import cavity_steady as steady
    from supercav_fmu import cavity_unsteady as cu

    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    cav = cavity._cavitator
    n = pts.shape[0]
    area, centre, axis = np.zeros(n), np.empty((n, 3)), np.empty((n, 3))
    v = cavity._sections[:, cavity._start:cavity._end]
    m = v.shape[1]

    def centres(cols):
        x = cols[cu._X0] + cols[cu._V] * (cavity.time - cols[cu._T])
        return (cols[cu._B] + cols[cu._O0] + x * cols[cu._O1] + (x * x) * cols[cu._O2]).T

    eta = v[cu._PLANE] - pts @ v[cu._D]
    ahead_rev = eta[:, ::-1] < 0.0
    r = ahead_rev.argmax(axis=1)
    found = ahead_rev[np.arange(n), r]
    inside, frontal, behind_all = found & (r > 0), found & (r == 0), ~found
    for i in np.flatnonzero(inside):
        ia = m - r[i]
        ib = ia - 1
        span = eta[i, ia] - eta[i, ib]
        s = eta[i, ia] / span
        slope_a = v[cu._SD, ia] / v[cu._V, ia] * span
        slope_b = v[cu._SD, ib] / v[cu._V, ib] * span
        h01 = 3.0 * s * s - 2.0 * s ** 3
        area[i] = max((1.0 - h01) * v[cu._S, ia] + h01 * v[cu._S, ib] + (s ** 3 - 2.0 * s * s + s) * slope_a
                      + (s ** 3 - s * s) * slope_b, 0.0)
        ca, cb = centres(v[:, [ia]])[0], centres(v[:, [ib]])[0]
        centre[i] = ca + s * (cb - ca)
        chord = ca - cb
        axis[i] = chord / np.linalg.norm(chord) if np.linalg.norm(chord) > 0.0 else cav[3:6]
    for i in np.flatnonzero(behind_all):
        centre[i] = centres(v[:, :1])[0]
        axis[i] = v[cu._D, 0]
    for i in np.flatnonzero(frontal):
        c_pos, c_dir, d_n = cav[0:3], cav[3:6], cav[7]
        x_front = float((c_pos - pts[i]) @ c_dir)
        xf = min(max(x_front, 0.0), d_n)
        area[i] = 0.0 if x_front < 0.0 else steady._frontal_area(xf, 0.5 * d_n, cav[9])
        centre[i] = c_pos - xf * c_dir + (xf / d_n) * (cav[10:13] + d_n * cav[13:16]) + xf * xf * cav[16:19]
        axis[i] = c_dir
    return np.sqrt(area / math.pi), centre, axis


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(-8.0, 0.5), st.floats(-0.4, 0.4), st.floats(-0.4, 0.4)), min_size=1,
                max_size=6), st.integers(0, 60))
def test_cavity_query_matches_the_vectorised_reference(balanced_simulation, offsets, steps):
    # points around the axis of the paper's developed 40 deg cavity (section 5), from ahead of the
    # cavitator to beyond the closure, after some steps of the stabilised run (curved, ageing sections)
    simulation = balanced_simulation
    for _ in range(steps % 7):
        simulation.step()
    cavitator = simulation.dynamics.cavitator_position(simulation.state)
    direction = np.array([1.0, 0.0, 0.0])
    points = np.array([cavitator + along * direction + np.array([0.0, dy, dz]) for along, dy, dz in offsets])
    radius, centre, axis = simulation.cavity.query(points, return_axis=True)
    ref_radius, ref_centre, ref_axis = _reference_query(simulation.cavity, points)
    close(radius, ref_radius)
    close(centre, ref_centre, 100.0)
    close(axis, ref_axis)
    radius_only, centre_only = simulation.cavity.query(points)
    close(radius_only, ref_radius)
    close(centre_only, ref_centre, 100.0)


def test_all_finite_of_the_time_loop_is_np_isfinite_all():
    """``fast_paths.all_finite`` (compiled) has the semantics of ``np.all(np.isfinite(a))``: NaN,
    +inf and -inf anywhere are non-finite; the largest and the smallest floats are finite."""
    from supercav_fmu.fast_paths import all_finite as _all_finite

    base = np.array([1.0, -2.0, np.finfo(float).max, -np.finfo(float).max, 5e-324, 0.0, -0.0])
    assert _all_finite(base)
    for bad in (np.nan, np.inf, -np.inf):
        for k in range(base.size):
            values = base.copy()
            values[k] = bad
            assert not _all_finite(values) and not np.all(np.isfinite(values))


@pytest.mark.parametrize("jit_setting, warned", [("1", True), ("0", False)])
def test_a_missing_numba_is_said_once_unless_the_pure_python_path_was_asked_for(jit_setting, warned):
    """Without numba the time loop runs uncompiled (same results, slower); an FMU host venv without it ran
    ~9x slower with no word (new-user review, 2026-12-12). Reference: fast_paths.NUMBA_MISSING, a RuntimeWarning
    at import when SUPERCAV_JIT is not "0"; none when it is. numba is hidden in a child process."""
    import subprocess
    import sys

    code = ("import sys, warnings; sys.modules['numba'] = None; warnings.simplefilter('always'); "
            "from supercav_fmu import fast_paths; print('JIT', fast_paths.JIT_ENABLED)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                          env={**os.environ, "SUPERCAV_JIT": jit_setting})
    assert done.returncode == 0, done.stderr
    assert "JIT False" in done.stdout
    from supercav_fmu.fast_paths import NUMBA_MISSING
    assert (NUMBA_MISSING in done.stderr) is warned, done.stderr
    assert done.stderr.count("numba is not installed") == (1 if warned else 0)
