"""Unit tests of supercav_fmu.cavity_unsteady.UnsteadyCavity (Logvinovich independent sections).

[P] = Semenenko et al. (``shared/seed``).  The section law and its steady limit are those of
physics-notes section 2; each test states its reference and tolerance.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from supercav_fmu import cavity_steady as cs
from supercav_fmu.cavitator import base_diameter_for_equivalent_disk
from supercav_fmu.cavity_unsteady import FIELD_NAMES, SECTION_EXPANSION_CONSTANT, UnsteadyCavity
from supercav_fmu.checks import ParameterError
from supercav_fmu.water import Water

WATER = Water()
#: Water with negligible gravity: the hydrostatic change of dp along a section's life vanishes,
#: so the section law has exactly constant dp (used where round-off exactness is tested).  Its
#: surface pressure is that of WATER at H = 10 m so that the same sigma needs the same p_c.
WATER_NO_G = Water(gravity=1e-12, atmospheric_pressure=float(WATER.pressure_at_depth(10.0)))
DISK = math.pi
D_N = 0.07
V = 120.0
H = 10.0
SIGMA = 0.02
DT = 1e-3


def cavity_pressure(water=WATER, depth=H, speed=V, sigma=SIGMA):
    """p_c giving cavitation number sigma at the depth: p_c = p_inf(H) - sigma rho V^2 / 2."""
    return float(water.pressure_at_depth(depth)) - sigma * water.density * speed ** 2 / 2


def steady_cavity(water=WATER, beta=DISK, d_n=D_N, lift=0.0, max_sections=4096):
    cav = UnsteadyCavity(max_sections)
    cav.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, d_n, beta, SIGMA, water, V * DT,
                          lift_coefficient=lift)
    return cav


def run_straight(cav, steps, water=WATER, beta=DISK, d_n=D_N, p_c=None, lift=0.0, start=0.0, dt=DT):
    p_c = cavity_pressure(water) if p_c is None else p_c
    x = start
    for _ in range(steps):
        x += V * dt
        cav.advance(dt, (x, -H, 0.0), (1.0, 0.0, 0.0), V, d_n, beta, p_c, water, lift)
    return x


# ---------------------------------------------------------------------------------------------
# the section law
# ---------------------------------------------------------------------------------------------
@settings(max_examples=25, deadline=None)
@given(st.lists(st.floats(1e-4, 3e-3), min_size=3, max_size=40))
def test_section_law_exact_for_any_steps(steps):
    """Reference: the section law d2S/dt2 = -k dp / rho with constant dp, solved in closed form:
    S(t) = S_1 + S'_0 t - k dp t^2 / (2 rho), S'_0 = (2 pi / A) R_n V sqrt(c_x0), S_1 from eq. (6)
    (physics-notes section 2).  Any sequence of step sizes: exact to 1e-12 relative (round-off),
    because each step is integrated exactly for constant dp."""
    cav = UnsteadyCavity(64)
    p_c = cavity_pressure(WATER_NO_G)
    x = 0.0
    for dt in steps:
        x += V * dt
        cav.advance(dt, (x, -H, 0.0), (1.0, 0.0, 0.0), V, D_N, DISK, p_c, WATER_NO_G)
    sec = cav.sections()
    age = cav.time - sec["birth_time"]
    dp = float(WATER_NO_G.pressure_at_depth(H)) - p_c
    s_1 = cs.agreement_section_area(D_N, DISK)
    rate = cs.initial_expansion_rate_per_length(D_N, 0.8275) * V
    expected = s_1 + rate * age - SECTION_EXPANSION_CONSTANT * dp * age ** 2 / (2 * WATER_NO_G.density)
    np.testing.assert_allclose(sec["area"], expected, rtol=1e-12, atol=1e-15)


def test_initial_rate_reproduces_eq7_slope():
    """dS/dt at birth / V = dS/dx of eq. (7) at x_1 (steady limit, physics-notes section 2).
    Reference: section_area_slope (eq. (7) differentiated), evaluated 1e-7 D_n behind x_1 (where eq. (7)
    starts).  Tolerances (relative): 1e-5 on the rate, 1e-14 on the birth area, 1e-12 on sigma."""
    cav = UnsteadyCavity(8)
    cav.advance(DT, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, D_N, DISK, cavity_pressure(), WATER)
    sec = cav.sections()
    assert sec["area_rate"][-1] / V == pytest.approx(cs.section_area_slope(D_N * 1.0000001, D_N, DISK, SIGMA), rel=1e-5)
    assert sec["area"][-1] == pytest.approx(cs.agreement_section_area(D_N, DISK), rel=1e-14)
    assert sec["sigma"][-1] == pytest.approx(SIGMA, rel=1e-12)


def test_section_born_x1_behind_cavitator():
    """Birth point = cavitator position - x_1 d, x_1 = D_n ([P] section 3)."""
    cav = UnsteadyCavity(8)
    d = np.array([3.0, 4.0, 0.0]) / 5.0
    cav.advance(DT, (1.0, -5.0, 2.0), d, V, D_N, DISK, cavity_pressure(depth=5.0), WATER)
    sec = cav.sections()
    birth = np.array([sec["birth_x"][-1], sec["birth_y"][-1], sec["birth_z"][-1]])
    np.testing.assert_allclose(birth, np.array([1.0, -5.0, 2.0]) - D_N * d, rtol=0, atol=1e-15)


def test_pressure_depth_option_tank_rig_evidence():
    """Evidence for the default pressure_depth="path" (docs/physics-cavity.md).  Tank rig of [P]
    section 2: disk D_n = 50 mm, V = 8 m/s, H = 0.15 m, sigma = 0.035 (sigma Fr_d < 1).  With p_inf
    at the birth-point depth the cavity closes at closure_length (2.746 m, tolerance 1e-3
    relative); with p_inf at the centre floated up by eq. (10) (h_g = 0.40 m at 2.75 m, more than
    sigma q / (rho g) = 0.11 m) it never closes: after 1.5 s its length is still the path length."""
    water, speed, depth, sigma, d_n = WATER, 8.0, 0.15, 0.035, 0.05
    p_c = float(water.pressure_at_depth(depth)) - sigma * water.density * speed ** 2 / 2
    lengths = {}
    for mode in ("path", "centre"):
        cav = UnsteadyCavity(2048, pressure_depth=mode)
        for i in range(1500):
            cav.advance(DT, (speed * DT * (i + 1), -depth, 0.0), (1, 0, 0), speed, d_n, DISK, p_c, water)
        lengths[mode] = cav.length
    assert lengths["path"] == pytest.approx(cs.closure_length(d_n, DISK, sigma), rel=1e-3)
    assert lengths["centre"] == pytest.approx(d_n + 1499 * speed * DT, rel=1e-9)
    with pytest.raises(ParameterError, match="pressure_depth"):
        UnsteadyCavity(16, pressure_depth="surface")


def test_deeper_section_expands_less():
    """dp uses the depth of the section (its birth point): with the same p_c, a cavity 5 m deeper
    has dp larger by rho g 5 m, so its sections grow less (physics-notes section 2)."""
    shallow, deep = UnsteadyCavity(64), UnsteadyCavity(64)
    p_c = cavity_pressure()
    for i in range(30):
        shallow.advance(DT, (V * DT * i, -H, 0.0), (1, 0, 0), V, D_N, DISK, p_c, WATER)
        deep.advance(DT, (V * DT * i, -H - 5.0, 0.0), (1, 0, 0), V, D_N, DISK, p_c, WATER)
    assert deep.sections()["area"][0] < shallow.sections()["area"][0]


# ---------------------------------------------------------------------------------------------
# steady start and queries
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("beta_deg", [40.0, 180.0])
def test_initialize_steady_reproduces_profile(beta_deg):
    """initialize_steady + query on the axis reproduces section_area (eqs. (6)/(8)+(7)) at every
    x, between sections too (cubic Hermite interpolation is exact for the parabola (7)).
    Tolerance: 1e-12 relative where S > 1e-3 S_max, 1e-12 S_max absolute elsewhere."""
    beta = math.radians(beta_deg)
    cav = steady_cavity(beta=beta)
    x = np.linspace(-0.2, 7.2, 997)
    radius, centre = cav.query(np.column_stack([-x, np.full_like(x, -H), np.zeros_like(x)]))
    expected = cs.section_area(x, D_N, beta, SIGMA)
    np.testing.assert_allclose(math.pi * radius ** 2, expected, rtol=1e-12, atol=1e-12 * expected.max())


def test_initialize_steady_offsets_match_eqs_9_10():
    """Centres at the section planes = birth point + h_g(x) e_y + h_f(x) e_lift, the steady eqs. (10)
    and (9) (cavity_steady, evaluated with the arrays' sigma), also in the frontal part.
    Tolerance 1e-12 m (round-off) at section planes, 1e-6 m in between (linear interpolation
    of a quadratic over 0.12 m)."""
    c_y = 0.1
    cav = steady_cavity(lift=c_y)
    x_planes = D_N + V * DT * np.arange(0, 50)
    x_front = np.linspace(0.0, D_N, 7)
    for x, tol in ((x_planes, 1e-12), (x_front, 1e-12), (np.linspace(0.0, 6.0, 101), 1e-6)):
        _, centre = cav.query(np.column_stack([-x, np.full_like(x, -H), np.zeros_like(x)]))
        expected_y = -H + cs.axis_offset_gravity(x, V, SIGMA) + cs.axis_offset_lift(x, D_N, DISK, SIGMA, c_y)
        np.testing.assert_allclose(centre[:, 1], expected_y, rtol=0, atol=tol)
        np.testing.assert_allclose(centre[:, 0], -x, rtol=0, atol=1e-12)


@pytest.mark.parametrize("lift_offset", ["section", "current"])
def test_inclined_initialize_steady_is_what_advance_keeps_on_that_path(lift_offset):
    """initialize_steady(cavity_pressure=p_c) on a straight path climbing at 3 deg (40 deg cone, c_y = 0.1)
    is the steady state of advance() along that path at constant p_c: after 0.3 s of advance from it,
    every living section equals a fresh layout at the new cavitator position (area, area rate, birth
    points, sigma, axis offsets; birth path relative to the current path) to 1e-9 relative / 1e-12 m.
    With lift_offset "current" the fresh layout gets the eq. (9) offsets at the current cavitator's sigma
    (lift_sigma), as the time loop sets them. A single-sigma layout differs by > 1e-4 in area (the
    sigma gradient along the climbing path: 2 g sin(3 deg) L_c / V^2 ~ 5e-4 against sigma = 0.02)."""
    beta, c_y, theta, p_c = math.radians(40.0), 0.1, math.radians(3.0), cavity_pressure()
    d_n = float(base_diameter_for_equivalent_disk(D_N, beta))
    direction = (math.cos(theta), math.sin(theta), 0.0)

    def position(distance):
        return (distance * direction[0], -H + distance * direction[1], 0.0)

    def sigma_at(point):
        return 2.0 * (float(WATER.pressure_at_depth(-point[1])) - p_c) / (WATER.density * V ** 2)

    def layout(distance, time, lift_sigma=None, inclined=True):
        cav = UnsteadyCavity(4096, lift_offset=lift_offset)
        cav.initialize_steady(time, position(distance), direction, V, d_n, beta, sigma_at(position(distance)),
                              WATER, V * DT, lift_coefficient=c_y, lift_direction=(0.0, 1.0, 0.0),
                              lift_sigma=lift_sigma, cavity_pressure=p_c if inclined else None)
        return cav

    current = (lambda point: sigma_at(point)) if lift_offset == "current" else (lambda point: None)
    run = layout(0.0, 0.0, current(position(0.0)))
    steps = 300
    for k in range(1, steps + 1):
        run.advance(DT, position(V * DT * k), direction, V, d_n, beta, p_c, WATER, c_y, (0.0, 1.0, 0.0))
    end = V * DT * steps
    fresh = layout(end, steps * DT, current(position(end)))
    a, b = run.sections(), fresh.sections()
    assert len(a["area"]) == len(b["area"])
    for name in FIELD_NAMES:
        got, want = np.asarray(a[name]), np.asarray(b[name])
        if name == "birth_path":
            got, want = got - run.path, want - fresh.path
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12, err_msg=name)
    single = layout(end, steps * DT, current(position(end)), inclined=False).sections()
    n = min(len(single["area"]), len(b["area"]))
    assert np.max(np.abs(np.asarray(single["area"])[-n:] - np.asarray(b["area"])[-n:])
                  / np.max(b["area"])) > 1e-4


def test_query_outside_length_is_zero():
    cav = steady_cavity()
    r, c = cav.query([[0.5, -H, 0.0], [-50.0, -H, 0.0]])
    assert r[0] == 0.0 and r[1] == 0.0
    np.testing.assert_allclose(c[0], [0.0, -H, 0.0])


def test_query_axis_direction():
    """axis direction is the unit chord between neighbouring section centres, pointing to the
    cavitator: (1, 0, 0) within the offsets' slope (< 1e-2 rad here)."""
    cav = steady_cavity(lift=0.1)
    _, _, axis = cav.query([[-1.0, -H, 0.0], [-0.03, -H, 0.0]], return_axis=True)
    np.testing.assert_allclose(np.linalg.norm(axis, axis=1), 1.0, rtol=1e-12)
    assert np.all(axis[:, 0] > 0.9999)


def test_length_volume_diameter_against_steady():
    """length vs closure_length (1e-4 relative: linear closure interpolation), volume vs the
    integral of section_area (1e-5 relative: Hermite-corrected trapezoid, exact for the parabola,
    plus the closing triangle), max_diameter (the largest section) vs the profile maximum
    (2e-4 relative: a section may miss the peak by h/2, |S''| h^2 / (16 S_max) = 1.7e-4 for
    h = 0.12 m)."""
    from scipy.integrate import quad

    cav = steady_cavity()
    closure = cs.closure_length(D_N, DISK, SIGMA)
    assert cav.length == pytest.approx(closure, rel=1e-4)
    volume = quad(lambda x: cs.section_area(x, D_N, DISK, SIGMA), 0.0, closure, limit=200, points=[D_N])[0]
    assert cav.volume == pytest.approx(volume, rel=1e-5)
    x = np.linspace(0.0, closure, 100001)
    assert cav.max_diameter == pytest.approx(2 * math.sqrt(cs.section_area(x, D_N, DISK, SIGMA).max() / math.pi), rel=2e-4)
    assert cav.section_count == math.ceil((closure - D_N) / (V * DT))


def test_closed_sections_are_dropped_and_memory_is_bounded():
    """Sections die at S <= 0; the buffer compacts itself: 3000 steps with max_sections = 60
    (steady cavity needs 56) run without error and the count stays constant."""
    cav = steady_cavity(max_sections=60)
    count = cav.section_count
    run_straight(cav, 3000, water=WATER_NO_G)
    assert cav.section_count == count
    assert cav.sections()["area"][0] <= 0.0 < cav.sections()["area"][1]


def test_capacity_exhausted_raises():
    cav = UnsteadyCavity(10)
    with pytest.raises(RuntimeError, match="max_sections"):
        run_straight(cav, 20)
    with pytest.raises(ParameterError, match="spacing"):
        steady_cavity(max_sections=20)


def test_growth_from_empty():
    """Without initialize_steady the cavity grows from the cavitator: until it closes its length is
    x_1 + the path travelled since the first section was born (9 steps after 10 births)."""
    cav = UnsteadyCavity(256)
    run_straight(cav, 10)
    assert cav.length == pytest.approx(D_N + 9 * V * DT, rel=1e-12)


# ---------------------------------------------------------------------------------------------
# state
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("mode", ["path", "centre"])
def test_state_round_trip_bit_identical(mode):
    """get_state -> JSON text -> set_state restores bit-identically: subsequent steps and queries
    of the restored object equal those of the original exactly (==, no tolerance)."""
    cav = UnsteadyCavity(4096, pressure_depth=mode)
    cav.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, 0.139, math.radians(40.0), SIGMA, WATER,
                          V * DT, lift_coefficient=0.05)
    x = run_straight(cav, 37, beta=math.radians(40.0), d_n=0.139, lift=0.05)
    state = json.loads(json.dumps(cav.get_state()))
    other = UnsteadyCavity(4096, pressure_depth=mode)
    other.set_state(state)
    assert other.get_state() == cav.get_state()
    for obj in (cav, other):
        for i in range(25):
            obj.advance(DT, (x + V * DT * (i + 1), -H + 1e-3 * i, 0.01 * i), (1.0, 0.001 * i, 0.0), V, 0.139,
                        math.radians(40.0 + i), cavity_pressure() + 50.0 * i, WATER, 0.05, (0.0, 1.0, 0.1))
    assert other.get_state() == cav.get_state()
    pts = np.array([[x - 1.0, -H, 0.0], [x - 3.3, -H + 0.05, 0.02]])
    r1, c1 = cav.query(pts)
    r2, c2 = other.query(pts)
    assert np.array_equal(r1, r2) and np.array_equal(c1, c2)
    assert cav.volume == other.volume and cav.length == other.length


def test_copy_is_independent():
    cav = steady_cavity()
    twin = cav.copy()
    run_straight(twin, 5)
    assert twin.time != cav.time
    assert cav.get_state() == steady_cavity().get_state()


def test_set_state_rejects_foreign_state():
    cav = steady_cavity()
    state = cav.get_state()
    with pytest.raises(ParameterError, match="max_sections"):
        UnsteadyCavity(100).set_state(state)
    with pytest.raises(ParameterError, match="pressure_depth"):
        UnsteadyCavity(4096, pressure_depth="centre").set_state(state)
    state["version"] = 99
    with pytest.raises(ParameterError, match="state"):
        UnsteadyCavity(4096).set_state(state)


def test_set_state_takes_the_stored_cavitator_of_earlier_versions():
    """A saved state of an earlier version has a shorter stored cavitator: 20 values before the stage fields (before
    2026-12-14), 24 before ``stage_lift_offsets`` (2026-12-14). The stage fields are 0 outside a stage, so such a state
    restores to the same cavity (get_state equal after the restore); any other length is refused with a message
    naming the length and the lengths taken, not a numpy broadcast error."""
    from supercav_fmu.cavity_unsteady import CAVITATOR_FIELDS

    cav = steady_cavity()
    state = cav.get_state()
    assert len(state["cavitator"]) == len(CAVITATOR_FIELDS) == 25
    stage = CAVITATOR_FIELDS.index("stage_time")
    for kept in (stage, len(CAVITATOR_FIELDS) - 2):
        earlier = dict(state, cavitator=state["cavitator"][:kept] + state["cavitator"][-1:])
        other = UnsteadyCavity(4096)
        other.set_state(earlier)
        assert other.get_state() == state
    broken = dict(state, cavitator=state["cavitator"][:7])
    with pytest.raises(ParameterError, match=r"UnsteadyCavity.set_state: cavitator = <7 values> .*25 values, or 20 or 24"):
        UnsteadyCavity(4096).set_state(broken)


def test_field_names_documented():
    assert len(set(FIELD_NAMES)) == len(FIELD_NAMES)
    assert len(steady_cavity().get_state()["sections"]) == len(FIELD_NAMES)


# ---------------------------------------------------------------------------------------------
# errors
# ---------------------------------------------------------------------------------------------
GOOD = dict(dt=DT, cavitator_position=(0.0, -H, 0.0), direction=(1.0, 0.0, 0.0), speed=V,
            base_diameter=D_N, cone_angle=DISK, cavity_pressure=cavity_pressure(), water=WATER)


@pytest.mark.parametrize("name, value, problem", [
    ("dt", 0.0, r"0\.0 is outside the valid range \(0, inf\] s"), ("dt", float("nan"), r"nan is not finite \(valid range \(0, inf\] s\)"),
    ("cavitator_position", (0.0, float("nan"), 0.0), r"\[ 0\. nan  0\.\] is not finite"),
    ("cavitator_position", (1.0, 2.0), r"\(1\.0, 2\.0\) is not a 3-vector"),
    ("direction", (0.0, 0.0, 0.0), r"\[0\.0, 0\.0, 0\.0\] has zero length; a direction is needed"),
    ("speed", -1.0, r"-1\.0 is outside the valid range \(0, inf\] m/s"),
    ("speed", 0.0, r"0\.0 is outside the valid range \(0, inf\] m/s"),
    ("base_diameter", -0.07, r"-0\.07 is outside the valid range \(0, inf\] m"),
    ("cone_angle", math.radians(20.0), r"20\.0 is outside the valid range \[30, 180\] deg"),
    ("cone_angle", float("nan"), r"nan is not finite \(valid range \[30, 180\] deg\)"),
    ("cavity_pressure", -1.0, r"-1\.0 is outside the valid range \[0, inf\] Pa"),
    ("cavity_pressure", float("inf"), r"inf is not finite \(valid range \[0, inf\] Pa\)"),
    ("cavitator_position", (0.0, 0.25, 0.0), r"\[0\.0, 0\.25, 0\.0\] m is above the free surface y_E = 0: the "
                                             r"cavitator depth -cavitator_position\[1\] = -0\.25 is outside the "
                                             r"valid range \[0, inf\] m"),
])
def test_advance_bad_input(name, value, problem):
    """Bad input: ParameterError whose whole message is 'UnsteadyCavity.advance: <name> = <value> ...'
    with the valid range (checks.py's format; the cone angle in deg, as the user knows it; a non-finite
    value of a range check names the range too since 2026-12-12; a 3-vector's finiteness check has none)."""
    cav = UnsteadyCavity(16)
    kwargs = dict(GOOD, **{name: value})
    with pytest.raises(ParameterError, match=rf"^UnsteadyCavity\.advance: {name} = {problem}$"):
        cav.advance(**kwargs)


@pytest.mark.parametrize("method", ["advance", "initialize_steady", "initialize_steady with cavity_pressure"])
def test_cavitator_above_the_free_surface_is_refused_and_the_surface_itself_is_not(method):
    """A cavitator above the free surface (depth H = -y_E < 0, docs/architecture.md) has no water around it:
    p_inf = p_atm + rho g H would be below the atmospheric pressure. Every entry that takes the cavitator's
    position refuses it with the value, the valid depth range [0, inf) m and its own name (it was accepted
    silently before the review of 2026-12-12: advance stored a section with sigma from that p_inf), and
    leaves the cavity as it was; 1e-9 m above is refused, the surface itself (H = 0, p_inf = p_atm, the
    gas balance's bound too) is accepted."""
    where = method.split()[0]

    def call(cav, y):
        if method == "advance":
            cav.advance(**dict(GOOD, cavitator_position=(V * DT, y, 0.0)))
        else:
            extra = {"cavity_pressure": WATER.vapour_pressure} if "cavity_pressure" in method else {}
            cav.initialize_steady(0.0, (0.0, y, 0.0), (1.0, 0.0, 0.0), V, D_N, DISK, SIGMA, WATER, V * DT,
                                  **extra)

    cav = steady_cavity()
    before = json.dumps(cav.get_state())
    pattern = (rf"^UnsteadyCavity\.{where}: cavitator_position = \[.*, 1e-09, 0\.0\] m is above the free surface "
               r"y_E = 0: the cavitator depth -cavitator_position\[1\] = -1e-09 is outside the valid range "
               r"\[0, inf\] m$")
    with pytest.raises(ParameterError, match=pattern):
        call(cav, 1e-9)
    assert json.dumps(cav.get_state()) == before
    call(cav, 0.0)
    assert cav.length > 0.0


def test_advance_bad_lift():
    cav = UnsteadyCavity(16)
    with pytest.raises(ParameterError, match="lift_coefficient"):
        cav.advance(**GOOD, lift_coefficient=float("nan"))
    with pytest.raises(ParameterError, match="lift_direction"):
        cav.advance(**GOOD, lift_coefficient=0.1, lift_direction=(0.0, 0.0, 0.0))


def test_initialize_and_query_bad_input():
    cav = UnsteadyCavity(4096)
    with pytest.raises(ParameterError, match="empty"):
        cav.query([[0.0, 0.0, 0.0]])
    with pytest.raises(ParameterError, match="sigma"):
        cav.initialize_steady(0.0, (0, -H, 0), (1, 0, 0), V, D_N, DISK, 0.0, WATER, 0.12)
    with pytest.raises(ParameterError, match="spacing"):
        cav.initialize_steady(0.0, (0, -H, 0), (1, 0, 0), V, D_N, DISK, SIGMA, WATER, -0.12)
    cav = steady_cavity()
    with pytest.raises(ParameterError, match="points"):
        cav.query([[0.0, float("nan"), 0.0]])
    with pytest.raises(ParameterError, match="max_sections"):
        UnsteadyCavity(1)
    with pytest.raises(ParameterError, match="max_sections"):
        UnsteadyCavity(10.5)


def test_offset_formulas_agree_with_steady_module():
    """The float-level offset formulas in UnsteadyCavity equal cavity_steady's
    lift_offset_coefficients / gravity_offset_coefficient.  Tolerance 1e-14 relative."""
    for beta in (math.radians(30.0), math.radians(60.0), DISK):
        for sigma in (0.01, 0.05, 0.2):
            cav = UnsteadyCavity(4)
            c_x0, sqrt_cx0, factor, gamma = cav.cone_parameters(beta)
            off0, off1, off2 = cav._offset_vectors(0.1, gamma, sqrt_cx0, sigma, 50.0, 9.81, 0.3, (0.0, 1.0, 0.0))
            c_0, c_1 = cs.lift_offset_coefficients(0.1, beta, sigma, 0.3)
            assert off0[1] == pytest.approx(c_0, rel=1e-14)
            assert off1[1] == pytest.approx(c_1, rel=1e-14)
            assert off2[1] == pytest.approx(cs.gravity_offset_coefficient(50.0, sigma, 9.81), rel=1e-14)


def test_storage_is_bounded_in_a_long_run():
    """Structural guard instead of a timing test (speed is measured in benchmarks/): 300 steps of
    advance + a 5-point query keep the preallocated section storage (no reallocation) and a constant
    number of living sections (the closed ones are dropped): the cost per step stays O(sections)."""
    cav = steady_cavity()
    p_c = cavity_pressure()
    pts = np.array([[-1.0, -H, 0.0], [-2.0, -H, 0.1], [-3.0, -H, 0.0], [-4.0, -H, 0.0], [-4.5, -H, 0.2]])
    storage, count = cav._sections, cav.section_count
    x = 0.0
    for _ in range(300):
        x += V * DT
        cav.advance(DT, (x, -H, 0.0), (1.0, 0.0, 0.0), V, D_N, DISK, p_c, WATER)
        cav.query(pts + [x, 0.0, 0.0])
    assert cav._sections is storage
    assert abs(cav.section_count - count) <= 2


def test_cone_angle_bound_and_empty_query():
    """The 30 deg bound given as math.radians(30.0) is accepted; a query of no points returns
    empty arrays; a point behind the only section of a new cavity is outside it (radius 0)."""
    cav = UnsteadyCavity(16)
    cav.advance(DT, (0.0, -H, 0.0), (1, 0, 0), V, D_N, math.radians(30.0), cavity_pressure(), WATER)
    radius, centre = cav.query(np.zeros((0, 3)))
    assert radius.shape == (0,) and centre.shape == (0, 3)
    radius, _ = cav.query([[-1.0, -H, 0.0], [-0.01, -H, 0.0]])
    assert radius[0] == 0.0 and radius[1] > 0.0


# ---------------------------------------------------------------------------------------------
# eq. (9) with a changing lift: per-section memory or the current lift (lift_offset)
# ---------------------------------------------------------------------------------------------
def _lift_offsets(cav):
    block = cav.get_state()["sections"]
    index = {name: k for k, name in enumerate(FIELD_NAMES)}
    return np.array([block[index[f"offset{order}_{axis}"]] for order in (0, 1) for axis in "xyz"])


@pytest.mark.parametrize("mode", ["section", "current"])
def test_lift_change_bends_the_axis_by_birth_lift_or_by_current_lift(mode):
    """eq. (9): the lift part of the axis offsets (offset0, offset1) after the lift changes from 0.05 to
    0.02. "section": the sections born before the change keep the offsets of c_y = 0.05 and only the
    new ones have those of 0.02 (Logvinovich memory); "current": every living section has the newest
    section's offsets (quasi-steady). Exact equality (the same floats are copied)."""
    beta, d_n = math.radians(40.0), 0.139
    cav = UnsteadyCavity(4096, lift_offset=mode)
    cav.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, d_n, beta, SIGMA, WATER, V * DT,
                          lift_coefficient=0.05)
    before = _lift_offsets(cav)
    x = run_straight(cav, 10, beta=beta, d_n=d_n, lift=0.02)
    after = _lift_offsets(cav)
    newest = after[:, -1]
    assert not np.allclose(newest, before[:, -1])  # the lift changed
    if mode == "current":
        assert np.array_equal(after, np.repeat(newest[:, None], after.shape[1], axis=1))
    else:
        old = after.shape[1] - 10  # the sections of the steady start
        np.testing.assert_array_equal(after[:, :old], before[:, -old:])
    assert x > 0.0


def test_steady_cavity_is_the_same_with_either_lift_offset():
    """Both choices give the same steady cavity (initialize_steady lays every section with one lift)."""
    states = []
    for mode in ("section", "current"):
        cav = UnsteadyCavity(4096, lift_offset=mode)
        cav.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, 0.139, math.radians(40.0), SIGMA, WATER,
                              V * DT, lift_coefficient=0.05)
        state = cav.get_state()
        state.pop("lift_offset")
        states.append(state)
    assert states[0] == states[1]


def test_lift_offset_is_checked_and_kept_in_the_state():
    with pytest.raises(ParameterError, match="lift_offset = 'birth' is not one of"):
        UnsteadyCavity(4096, lift_offset="birth")
    cav = UnsteadyCavity(4096, lift_offset="current")
    cav.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, 0.139, math.radians(40.0), SIGMA, WATER, V * DT)
    assert cav.copy().lift_offset == "current"
    with pytest.raises(ParameterError, match="lift_offset"):
        UnsteadyCavity(4096).set_state(cav.get_state())


def test_inclined_layout_names_the_sigma_that_leaves_its_range():
    """initialize_steady(cavity_pressure=...) on a steep dive at 50 m/s: sigma falls to 0 along the cavity
    before it closes; the error names sigma, where, and the valid range (not max_sections); a negative
    p_c is refused by name."""
    direction = (math.cos(math.radians(-20.0)), math.sin(math.radians(-20.0)), 0.0)
    p_c = cavity_pressure(speed=50.0)
    cav = UnsteadyCavity(4096)
    with pytest.raises(ParameterError, match=r"gives sigma = .* behind the cavitator, before the cavity closes; "
                                             r"valid range \(0, 0.2\]"):
        cav.initialize_steady(0.0, (0.0, -H, 0.0), direction, 50.0, D_N, DISK, SIGMA, WATER, 50.0 * DT,
                              cavity_pressure=p_c)
    with pytest.raises(ParameterError, match="cavity_pressure"):
        cav.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, D_N, DISK, SIGMA, WATER, V * DT,
                              cavity_pressure=-49325.0)


def test_length_cache_follows_every_change_of_the_cavity():
    """The cached ``length`` (computed once per state) equals a fresh evaluation of its kernel after
    each method that changes the cavity: initialize_steady, advance (accept_advance), set_state,
    copy; a new, empty cavity has the length of its (zero) stored cavitator."""
    from supercav_fmu.cavity_unsteady import _length_kernel

    def fresh(cav):
        return float(_length_kernel(cav._block, cav._cavitator, cav.path))

    cav = UnsteadyCavity()
    assert cav.length == fresh(cav) == 0.0
    cav.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, D_N, DISK, SIGMA, WATER, V * DT)
    developed = cav.length
    assert developed == fresh(cav) > 0.0
    saved = cav.get_state()
    lengths = [developed]
    p_c = cavity_pressure()
    for k in range(5):  # a lower p_c than the steady one: the cavity grows every step
        cav.advance(DT, (V * DT * (k + 1), -H, 0.0), (1.0, 0.0, 0.0), V, D_N, DISK, 0.9 * p_c, WATER)
        assert cav.length == fresh(cav)
        lengths.append(cav.length)
    assert len(set(lengths)) == len(lengths)  # every step changed it: a stale cache would show
    other = cav.copy()
    assert other.length == cav.length == fresh(other)
    cav.set_state(saved)
    assert cav.length == developed == fresh(cav)
    assert other.length == lengths[-1]  # the copy is independent
    cav.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, D_N, DISK, 2.0 * SIGMA, WATER, V * DT)
    assert cav.length == fresh(cav) < developed


def test_empty_cavity_has_zero_volume():
    # Before initialize_steady / advance the cavity is empty: length 0 and max_diameter 0, and now volume 0
    # (review of 2026-12-12: it was nan, 0/0 of the frontal integral with the stored D_n = 0).
    empty = UnsteadyCavity()
    assert empty.volume == 0.0 and empty.length == 0.0 and empty.max_diameter == 0.0
