"""Unit tests of the body-in-cavity clearance (``planing.body_wetting``, ``VehicleDynamics.body_wetting``)
and of the report's planing-domain checks (``validation.body_wetting``).

References: closed-form clearances of a body in a cylindrical cavity (coaxial, offset, tilted); sampling the
body's section circle densely (the minimum over 360 points of R_c - distance from the cavity axis, each point in
the cavity section through it: an independent method); the domain statement of the ``planing`` module docstring
(the transom law's wetted strip lies on the cylindrical afterbody).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from supercav_fmu import planing
from supercav_fmu.checks import ParameterError

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = pytest.mark.earlier_rig

LENGTH = 1.2        # [m] test body (the rig's length, a test value)
CYLINDER = 0.36     # [m] cylinder start (0.3 L, the model's rule)
R_BODY = 0.06       # [m] cylinder radius
R_NOSE = 0.025      # [m] radius at the cavitator base
AXIS = np.array([1.0, 0.0, 0.0])   # body and cavity axes along x_E (body towards the nose = +x)
SECTION = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])  # the body section's plane (normal to AXIS)


def body(stations):
    return R_NOSE + (R_BODY - R_NOSE) * np.clip(stations / CYLINDER, 0.0, 1.0)


def cylinder_query(radius, offset_y=0.0, tilt=0.0):
    """An analytic cavity for ``planing.body_wetting``: a circular cylinder of ``radius`` (a float, or a function of
    the distance aft of the origin) about an axis through (0, -offset_y, 0), inclined by ``tilt`` [rad] in the
    vertical plane to the body axis (+x)."""
    axis = np.array([math.cos(tilt), math.sin(tilt), 0.0])
    origin = np.array([0.0, -offset_y, 0.0])

    def query(points):
        points = np.asarray(points, dtype=float)
        along = (points - origin) @ axis
        centre = origin + np.outer(along, axis)
        r = radius(-along) if callable(radius) else np.full(len(points), float(radius))
        return np.asarray(r, dtype=float), centre, np.tile(axis, (len(points), 1))
    return query


def wetting(stations, cavity_radius, offset_y, tilt=0.0):
    """A body along -x from the origin in the cavity of :func:`cylinder_query`."""
    stations = np.asarray(stations, dtype=float)
    points = np.column_stack([-stations, np.zeros_like(stations), np.zeros_like(stations)])
    return planing.body_wetting(stations, body(stations), points, SECTION, cylinder_query(cavity_radius, offset_y, tilt),
                                CYLINDER, LENGTH)


def sampled_clearance(stations, radii, points, direction, query, n=360):
    """The independent reference: min over n points of the body's section circle (in the plane normal to the body
    axis) of the cavity radius minus the point's distance from the cavity axis, each in the section through it."""
    direction = np.asarray(direction, dtype=float) / np.linalg.norm(direction)
    e1 = np.cross(direction, [0.0, 0.0, 1.0])
    if np.linalg.norm(e1) < 1e-9:
        e1 = np.cross(direction, [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(direction, e1)
    phi = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    out = []
    for point, r in zip(points, radii):
        ring = point + r * (np.outer(np.cos(phi), e1) + np.outer(np.sin(phi), e2))
        radius, centre, axis = query(ring)
        v = ring - centre
        v -= (v * axis).sum(axis=1)[:, None] * axis
        out.append(np.min(radius - np.linalg.norm(v, axis=1)))
    return np.array(out)


def test_coaxial_body_in_a_wider_cylinder_is_dry_with_the_radius_difference_as_clearance():
    # Reference: clearance = R_c - R(x) exactly for coaxial sections (contact_geometry, parallel axes).
    stations = np.linspace(0.012, LENGTH, 100)
    result = wetting(stations, 0.08, 0.0)
    np.testing.assert_allclose(result.clearance, 0.08 - body(stations), rtol=0, atol=1e-15)
    assert not result.wetted.any()
    assert math.isnan(result.first_wetted_station)
    assert result.wetted_fraction == 0.0 and not result.forebody_wetted
    assert result.transom_immersion == 0.0 and result.deepest_immersion == 0.0


def test_offset_body_is_wetted_where_the_offset_exceeds_the_gap():
    # Reference: clearance = R_c - R(x) - |d|; with R_c = 0.07 m, |d| = 0.02 m the cylinder (R = 0.06 m) is
    # 10 mm into the wall, the frustum wetted where R(x) > 0.05 m, i.e. x > 0.36 (0.025/0.035) = 0.2571 m.
    stations = np.linspace(0.012, LENGTH, 100)
    result = wetting(stations, 0.07, 0.02)
    np.testing.assert_allclose(result.clearance, 0.05 - body(stations), rtol=0, atol=1e-15)
    assert result.transom_immersion == pytest.approx(0.010, abs=1e-15)
    assert result.deepest_immersion == pytest.approx(0.010, abs=1e-15)
    first = CYLINDER * (0.05 - R_NOSE) / (R_BODY - R_NOSE)
    assert result.first_wetted_station == pytest.approx(stations[stations > first][0], abs=0.0)
    assert result.forebody_wetted
    assert result.wetted_fraction == pytest.approx(np.count_nonzero(stations > first) / stations.size)


def test_wetting_on_the_cylinder_only_is_within_the_domain():
    # Reference: a cavity of radius 0.0605 m whose axis is tilted by 1 mm over the body length (atan(1e-3 / L))
    # about the cavitator: the offset grows to about 1 mm at the transom, the cylinder (R = 0.06 m) wetted aft of
    # about x = 0.6 m (offset > 0.5 mm), the frustum dry; transom immersion 0.5 mm to 1e-6 m (tilt cosine).
    stations = np.linspace(0.012, LENGTH, 100)
    result = wetting(stations, 0.0605, 0.0, tilt=-math.atan(1e-3 / LENGTH))
    assert result.wetted[-1] and not result.forebody_wetted
    assert 0.58 < result.first_wetted_station < 0.62
    assert result.transom_immersion == pytest.approx(0.0005, abs=1e-6)


def test_tilted_body_matches_sampling_its_section_circle():
    # Reference: sampled_clearance (360 points of each section circle), for a body tilted by 7 deg to a tapering
    # cavity (radius 0.03 m + 0.05 x behind the origin; the rig's upper-wall trims have 5-9 deg between the axes).
    # Tolerance: 1e-6 m at every station (the sampling's own resolution at 360 points is below 1e-7 m here).
    stations = np.linspace(0.012, LENGTH, 100)
    points = np.column_stack([-stations, np.zeros_like(stations), np.zeros_like(stations)])
    query = cylinder_query(lambda x: 0.03 + 0.05 * np.maximum(x, 0.0), 0.0, tilt=math.radians(7.0))
    result = planing.body_wetting(stations, body(stations), points, SECTION, query, CYLINDER, LENGTH)
    reference = sampled_clearance(stations, body(stations), points, AXIS, query)
    np.testing.assert_allclose(result.clearance, reference, rtol=0, atol=1e-6)
    assert result.forebody_wetted and result.first_wetted_station == pytest.approx(
        stations[np.argmax(reference < 0.0)])


def test_a_wetting_exactly_at_the_cylinder_start_is_not_the_frustum():
    # Reference: BodyWetting.forebody_wetted counts stations strictly ahead of the cylinder start: wetted from the
    # cylinder start on is within the domain; one station ahead of it is not.
    stations = np.array([0.12, 0.24, CYLINDER, 0.6, LENGTH])
    clearance = np.array([0.01, 0.01, -0.001, -0.002, -0.003])
    assert not planing.BodyWetting(stations, clearance, CYLINDER, LENGTH).forebody_wetted
    clearance[1] = -0.0001
    assert planing.BodyWetting(stations, clearance, CYLINDER, LENGTH).forebody_wetted


def test_nan_clearance_is_not_read_as_dry():
    stations = np.array([0.5, 1.0])
    result = planing.BodyWetting(stations, np.array([0.01, math.nan]), CYLINDER, LENGTH)
    assert math.isnan(result.wetted_fraction) and math.isnan(result.transom_immersion)
    assert math.isnan(result.deepest_immersion)


def test_stations_behind_the_closure_are_wetted():
    # Reference: cavity radius 0 (behind the closure, UnsteadyCavity.query) gives clearance -(|d| + R).
    stations = np.linspace(0.012, LENGTH, 10)
    result = wetting(stations, lambda x: np.where(x > 1.0, 0.0, 0.08), 0.0)
    np.testing.assert_allclose(result.clearance[stations > 1.0], -R_BODY, rtol=0, atol=1e-15)
    assert result.first_wetted_station == pytest.approx(stations[stations > 1.0][0])


@pytest.mark.parametrize("stations, word", [
    ([0.5, 0.4, 0.6], "increasing"),
    ([0.5], "increasing"),
    ([0.5, 1.3], "stations"),
    ([-0.1, 0.5], "stations"),
    ([0.1, math.nan], "stations"),
])
def test_bad_stations_are_refused_with_their_name(stations, word):
    stations = np.asarray(stations, dtype=float)
    n = stations.size
    with pytest.raises(ParameterError, match=word):
        planing.body_wetting(stations, np.full(n, R_BODY), np.zeros((n, 3)), SECTION, cylinder_query(0.08), CYLINDER,
                             LENGTH)


def test_vehicle_balance_clearance_matches_sampling_and_shows_the_load_paths_approximation():
    # Reference: sampled_clearance at the 40 deg Table 3 balance (an independent method): equal to 1e-6 m on the
    # cylinder (0.2476 mm at the transom, measured 2026-12-13). The load kernel's transom immersion
    # (Loads.immersion, contact_geometry: the body section taken in the cavity's plane) is 0.320 mm there:
    # docs/physics-planing-fins.md section 1, the taper over R sin(theta); both within 0.1 mm, the same wall.
    from supercav_fmu.frames import rotation_matrix
    from validation import linear
    from validation.body_wetting import forebody_wetted_length, trim_wetting

    trim = linear.trim_point(40.0)
    result = trim_wetting(trim)
    dynamics, state = trim.dynamics, trim.state
    cavity, pressure = dynamics.steady_cavity(state, trim.controls, trim.sigma, trim.spacing)
    vehicle = dynamics.vehicle
    rotation = rotation_matrix(state[6:10])
    stations = result.stations
    points = state[0:3] + np.column_stack([vehicle.x_cg - stations, 0 * stations, 0 * stations]) @ rotation.T
    reference = sampled_clearance(stations, vehicle.radius_at(stations, dynamics.cavitator_radius), points,
                                  rotation[:, 0], lambda p: cavity.query(p, return_axis=True))
    # every station, the nose ones too (where the offset from the cavity axis is below 0.1 mm and the tilt in the
    # widening cavity sets the deepest point: a second review's find against the first, two-query method)
    np.testing.assert_allclose(result.clearance, reference, rtol=0, atol=1e-6)
    loads = dynamics.loads(state, trim.controls, cavity, pressure)
    assert result.stations[-1] == pytest.approx(vehicle.length)
    assert result.transom_immersion == pytest.approx(0.2476e-3, abs=0.001e-3)
    assert loads.immersion == pytest.approx(result.transom_immersion, abs=1e-4)
    assert forebody_wetted_length(result) == 0.0


def test_forebody_wetted_length_and_the_domain_check():
    # Reference: the check's value is cylinder start - first wetted station when that is on the frustum, else 0;
    # it passes only at exactly 0 (criterion "exact").
    from validation.body_wetting import forebody_wetted_length

    stations = np.linspace(0.012, LENGTH, 100)
    wetted = wetting(stations, 0.07, 0.02)
    assert forebody_wetted_length(wetted) == pytest.approx(CYLINDER - wetted.first_wetted_station)
    assert forebody_wetted_length(wetting(stations, 0.08, 0.0)) == 0.0


def test_domain_checks_pass_only_with_a_dry_frustum():
    # Reference: validation.body_wetting.wetting_checks, value = wetted frustum length [m], reference 0, exact.
    from types import SimpleNamespace

    from validation.body_wetting import wetting_checks

    trim = SimpleNamespace(pitch=0.0, dynamics=SimpleNamespace(vehicle=SimpleNamespace(body_radius=R_BODY)))
    stations = np.linspace(0.012, LENGTH, 100)
    checks = wetting_checks([("rig/8.5/40", "rig", trim, wetting(stations, 0.07, 0.02), "upper"),
                             ("rig/8.5/120", "rig", trim, wetting(stations, 0.08, 0.0), "lower")])
    assert [c.id for c in checks] == ["linear/planing_domain/rig/8.5/40", "linear/planing_domain/rig/8.5/120"]
    assert [c.status for c in checks] == ["fail", "pass"]
    assert checks[0].value > 0.0 and checks[1].value == 0.0
    assert checks[0].note.startswith("[verification]") and "upper wall" in checks[0].note


def test_compiled_clearance_equals_the_checked_functions_at_a_rig_trim():
    # Reference: planing.body_wetting (contact_geometry on UnsteadyCavity.query's sections) at the same state and
    # stations: VehicleDynamics.body_wetting is the same geometry compiled; equal to 1e-12 m.
    from supercav_fmu.frames import rotation_matrix
    from validation import linear

    trim = linear.cached_rig_trim(8.5, 40.0, "upper")
    dynamics, state = trim.dynamics, trim.state
    cavity, _ = dynamics.steady_cavity(state, trim.controls, trim.sigma, trim.spacing)
    compiled = dynamics.body_wetting(state, cavity)
    vehicle = dynamics.vehicle
    stations = compiled.stations
    rotation = rotation_matrix(state[6:10])
    points = state[0:3] + np.column_stack([vehicle.x_cg - stations, 0 * stations, 0 * stations]) @ rotation.T
    def query(p):
        return cavity.query(p, return_axis=True)

    checked = planing.body_wetting(stations, vehicle.radius_at(stations, dynamics.cavitator_radius), points,
                                   rotation[:, 1:].T, query, vehicle.cylinder_start, vehicle.length)
    np.testing.assert_allclose(compiled.clearance, checked.clearance, rtol=0, atol=1e-12)
    # and the independent reference (sampling the section circles): measured equal to 1e-10 m at this trim
    reference = sampled_clearance(stations, vehicle.radius_at(stations, dynamics.cavitator_radius), points,
                                  rotation[:, 0], query)
    np.testing.assert_allclose(compiled.clearance, reference, rtol=0, atol=1e-6)
    # 0.096 m since the consistent twin-vortex fit (docs/rig-runs.md section 26; 0.108 m with k_tv 0.0971)
    assert compiled.first_wetted_station == pytest.approx(0.096) and compiled.forebody_wetted
    with pytest.raises(ValueError):
        compiled.stations[0] = 0.5  # the cached default stations are read-only
    assert compiled.stations.size == 100 and compiled.stations[-1] == pytest.approx(vehicle.length)
    given = dynamics.body_wetting(state, cavity, stations[::10])
    np.testing.assert_allclose(given.clearance, checked.clearance[::10], rtol=0, atol=1e-12)


@pytest.mark.parametrize("stations, word", [([0.5, 0.4], "increasing"), ([0.5, 1.3], "stations"),
                                            ([0.1, math.inf], "stations")])
def test_vehicle_dynamics_refuses_bad_stations(stations, word):
    from validation import linear

    trim = linear.cached_rig_trim(8.5, 40.0, "upper")
    cavity, _ = trim.dynamics.steady_cavity(trim.state, trim.controls, trim.sigma, trim.spacing)
    with pytest.raises(ParameterError, match=word):
        trim.dynamics.body_wetting(trim.state, cavity, stations)


def test_a_turning_vehicle_out_of_the_pitch_plane_matches_sampling():
    # Reference: sampled_clearance (360 points) at the disk's course turn (delta_y 0.3 deg, law (16)) after 2 s: the
    # body yawed and the cavity bent sideways, the deepest points out of the vertical plane. Tolerance 1e-6 m.
    from supercav_fmu.frames import rotation_matrix
    from validation import vehicle as vh

    sim = vh.started_case(180.0, True, None, 0.3, vh.INTERNAL_STEP, None, 0.0)
    sim.run(stop_time=2.0)
    result = sim.dynamics.body_wetting(sim.state, sim.cavity)
    vehicle, rotation = sim.dynamics.vehicle, rotation_matrix(sim.state[6:10])
    assert abs(rotation[2, 0]) > 1e-4  # the body axis has turned out of the x-y plane
    points = sim.state[0:3] + np.column_stack([vehicle.x_cg - result.stations, 0 * result.stations,
                                               0 * result.stations]) @ rotation.T
    reference = sampled_clearance(result.stations, vehicle.radius_at(result.stations, sim.dynamics.cavitator_radius),
                                  points, rotation[:, 0], lambda p: sim.cavity.query(p, return_axis=True))
    np.testing.assert_allclose(result.clearance, reference, rtol=0, atol=1e-6)


def _full_and_disc_search_clearances(dynamics, state, cavity, stations=None):
    """The compiled clearance with each point's section searched from the newest section and with the disc search
    (``cavity_unsteady._disc_search_start``); both arrays."""
    stations = dynamics.body_wetting(state, cavity).stations if stations is None else np.asarray(stations, float)
    radii = np.asarray(dynamics.vehicle.radius_at(stations, dynamics.cavitator_radius), dtype=float)
    return (dynamics._clearance(state, cavity, stations, radii, False),
            dynamics._clearance(state, cavity, stations, radii, True))


def test_the_disc_search_finds_the_same_sections_as_the_full_search():
    # Reference: the same kernel with every point's cavity section searched from the newest section (the search of
    # UnsteadyCavity.query). The disc search only skips sections that no point of the station's section circle can
    # lie ahead of, so the clearances must be identical to the last bit (np.array_equal, no tolerance), here at the
    # rig's upper-wall trim (wetted along 92 % of its length), at the lower-wall trim of 120 deg, on a section 8
    # vehicle run and on the disk's course turn (body yawed out of the vertical plane), and with 400 stations.
    from validation import linear
    from validation import vehicle as vh

    cases = []
    for contact, cone in (("upper", 40.0), ("lower", 120.0)):
        trim = linear.cached_rig_trim(8.5 if contact == "upper" else 7.0, cone, contact)
        cavity, _ = trim.dynamics.steady_cavity(trim.state, trim.controls, trim.sigma, trim.spacing)
        cases.append((trim.dynamics, trim.state, cavity))
    for beta, delta_y in ((40.0, 0.0), (180.0, 0.3)):
        sim = vh.started_case(beta, True, None, delta_y, vh.INTERNAL_STEP, None, 0.0)
        sim.run(stop_time=1.0)
        cases.append((sim.dynamics, sim.state, sim.cavity))
    from supercav_fmu import cavity_unsteady as cu
    from supercav_fmu.frames import rotation_matrix

    for dynamics, state, cavity in cases:
        # the disc search is taken (monotone sections) and skips sections (the transom's start below the newest)
        v = cavity._sections[:, cavity._start:cavity._end]
        axis = rotation_matrix(state[6:10])[:, 0]
        sines, monotone = cu._section_normal_sines(v, *axis, 0.1)
        transom = state[0:3] + (dynamics.vehicle.x_cg - dynamics.vehicle.length) * axis
        assert monotone
        assert cu._disc_search_start(v, v.shape[1] - 1, *transom, dynamics.vehicle.body_radius, sines) < v.shape[1] - 1
        full, disc = _full_and_disc_search_clearances(dynamics, state, cavity)
        assert np.array_equal(full, disc)
        dense = np.linspace(0.001, dynamics.vehicle.length, 400)
        full, disc = _full_and_disc_search_clearances(dynamics, state, cavity, dense)
        assert np.array_equal(full, disc)
    # and the public method asks for the disc search (its last argument), and returns the full search's values
    from supercav_fmu import dynamics as dynamics_module

    dynamics, state, cavity = cases[0]
    seen = []
    entry = dynamics_module._body_clearance_entry

    def recording(*arguments):
        seen.append(arguments[-1])
        return entry(*arguments)
    try:
        dynamics_module._body_clearance_entry = recording
        clearance = dynamics.body_wetting(state, cavity).clearance
    finally:
        dynamics_module._body_clearance_entry = entry
    assert seen == [True]
    assert np.array_equal(clearance, _full_and_disc_search_clearances(dynamics, state, cavity)[0])


def test_the_disc_search_start_skips_only_sections_behind_the_whole_disc():
    # Reference: the bound eta_j(q) >= eta_j(p) - r |d_j x b| for every point q of the disc (cavity_unsteady
    # ._disc_search_start): every section newer than the returned index has each of 720 points of the disc behind
    # its plane (eta >= 0), and the returned one is reached by the disc's bound (< the margin), at every station of
    # the rig trim; and the monotonicity flag of _section_normal_sines is False for a radius slope steeper than the
    # sections' cotangent of tilt (the kernel then searches from the newest section).
    from supercav_fmu import cavity_unsteady as cu
    from supercav_fmu.frames import rotation_matrix
    from validation import linear

    trim = linear.cached_rig_trim(8.5, 40.0, "upper")
    cavity, _ = trim.dynamics.steady_cavity(trim.state, trim.controls, trim.sigma, trim.spacing)
    v = cavity._sections[:, cavity._start:cavity._end]
    rotation = rotation_matrix(trim.state[6:10])
    axis = rotation[:, 0]
    sines, monotone = cu._section_normal_sines(v, axis[0], axis[1], axis[2], 0.1)
    assert monotone
    assert not cu._section_normal_sines(v, axis[0], axis[1], axis[2], 1e6)[1]  # sines > 0: the tilt is not zero
    phi = np.linspace(0.0, 2 * math.pi, 720, endpoint=False)
    ring = np.outer(np.cos(phi), rotation[:, 1]) + np.outer(np.sin(phi), rotation[:, 2])
    vehicle = trim.dynamics.vehicle
    newest = v.shape[1] - 1
    for station in np.linspace(0.01, vehicle.length, 25):
        centre = trim.state[0:3] + (vehicle.x_cg - station) * axis
        radius = float(vehicle.radius_at(station, trim.dynamics.cavitator_radius))
        start = cu._disc_search_start(v, newest, *centre, radius, sines)
        points = centre + radius * ring
        eta = v[cu._PLANE][None, :] - points @ v[cu._D]
        assert np.all(eta[:, start + 1:] >= 0.0)
        if start >= 0:
            bound = v[cu._PLANE, start] - centre @ v[cu._D, start] - radius * sines[start]
            assert bound < cu._DISC_MARGIN_ABSOLUTE + cu._DISC_MARGIN_RELATIVE * abs(v[cu._PLANE, start])


def test_the_disc_search_is_not_taken_for_stations_that_do_not_increase():
    # Reference: the full search (disc_search False). The carried start needs stations moving aft; the kernel checks
    # it itself (VehicleDynamics.body_wetting refuses such stations before, planing.check_stations): with the
    # stations reversed the two searches must still agree to the bit (a review measured 0.060 m apart before).
    from validation import linear

    trim = linear.cached_rig_trim(8.5, 40.0, "upper")
    cavity, _ = trim.dynamics.steady_cavity(trim.state, trim.controls, trim.sigma, trim.spacing)
    reversed_stations = np.linspace(1.2, 0.012, 100)
    full, disc = _full_and_disc_search_clearances(trim.dynamics, trim.state, cavity, reversed_stations)
    assert np.array_equal(full, disc)
