"""Unit tests of the body-in-cavity clearance (``planing.body_wetting``, ``VehicleDynamics.body_wetting``)
and of the report's planing-domain checks (``validation.body_wetting``).

References: the geometry of ``planing.contact_geometry`` (clearance = R_c - R - |d| = -h, exact for parallel
axes); the domain statement of the ``planing`` module docstring (the transom law's wetted strip lies on the
cylindrical afterbody). The reference values below are closed-form for coaxial and offset cylinders.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from supercav_fmu import planing
from supercav_fmu.checks import ParameterError

LENGTH = 1.2        # [m] test body (the rig's length, a test value)
CYLINDER = 0.36     # [m] cylinder start (0.3 L, the model's rule)
R_BODY = 0.06       # [m] cylinder radius
R_NOSE = 0.025      # [m] radius at the cavitator base
AXIS = np.array([1.0, 0.0, 0.0])   # body and cavity axes along x_E (body towards the nose = +x)


def body(stations):
    return R_NOSE + (R_BODY - R_NOSE) * np.clip(stations / CYLINDER, 0.0, 1.0)


def wetting(stations, cavity_radius, offset_y):
    """A body along -x from the origin in a cavity of the given radius profile, its centre ``offset_y`` below."""
    stations = np.asarray(stations, dtype=float)
    points = np.column_stack([-stations, np.zeros_like(stations), np.zeros_like(stations)])
    centres = points - np.column_stack([np.zeros_like(stations), offset_y * np.ones_like(stations),
                                        np.zeros_like(stations)])
    return planing.body_wetting(stations, body(stations), points, AXIS, np.broadcast_to(cavity_radius, stations.shape),
                                centres, np.tile(AXIS, (stations.size, 1)), CYLINDER, LENGTH)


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
    # Reference: clearance 0.0605 - 0.06 - d at the cylinder with d growing linearly to 1 mm at the transom:
    # wetted only on the cylinder aft of x = 0.6 m (d > 0.5 mm there), the frustum dry.
    stations = np.linspace(0.012, LENGTH, 100)
    points = np.column_stack([-stations, np.zeros_like(stations), np.zeros_like(stations)])
    offset = 1e-3 * stations / LENGTH
    centres = points + np.column_stack([np.zeros_like(stations), offset, np.zeros_like(stations)])
    result = planing.body_wetting(stations, body(stations), points, AXIS, np.full(stations.size, 0.0605), centres,
                                  np.tile(AXIS, (stations.size, 1)), CYLINDER, LENGTH)
    assert result.wetted[-1] and not result.forebody_wetted
    assert result.first_wetted_station > 0.6
    assert result.transom_immersion == pytest.approx(0.0005, abs=1e-12)


def test_stations_behind_the_closure_are_wetted():
    # Reference: cavity radius 0 (behind the closure, UnsteadyCavity.query) gives clearance -(|d| + R).
    stations = np.linspace(0.012, LENGTH, 10)
    radius = np.where(stations > 1.0, 0.0, 0.08)
    result = wetting(stations, radius, 0.0)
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
        planing.body_wetting(stations, np.full(n, R_BODY), np.zeros((n, 3)), AXIS, np.full(n, 0.08),
                             np.zeros((n, 3)), np.tile(AXIS, (n, 1)), CYLINDER, LENGTH)


def test_vehicle_transom_clearance_is_the_planing_immersion_of_the_loads():
    # Reference: the load kernel's transom immersion (Loads.immersion) at the 40 deg Table 3 balance, in the
    # trim's steady cavity; body_wetting's last station is the transom, the same geometry: equal to 1e-9 m.
    from validation import linear
    from validation.body_wetting import forebody_wetted_length, trim_wetting

    trim = linear.trim_point(40.0)
    result = trim_wetting(trim)
    cavity, pressure = trim.dynamics.steady_cavity(trim.state, trim.controls, trim.sigma, trim.spacing)
    loads = trim.dynamics.loads(trim.state, trim.controls, cavity, pressure)
    assert result.stations[-1] == pytest.approx(trim.dynamics.vehicle.length)
    assert result.transom_immersion == pytest.approx(loads.immersion, abs=1e-9)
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
    radius, centre, axis = cavity.query(points, return_axis=True)
    checked = planing.body_wetting(stations, vehicle.radius_at(stations, dynamics.cavitator_radius), points,
                                   rotation[:, 0], radius, centre, axis, vehicle.cylinder_start, vehicle.length)
    np.testing.assert_allclose(compiled.clearance, checked.clearance, rtol=0, atol=1e-12)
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
