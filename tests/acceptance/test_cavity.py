"""Acceptance tests of the cavity model against the paper.

[P] = Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone
cavitators" (``shared/seed``).  The calculation case is that of [P] section 5: V = 120 m/s,
H = 10 m, sigma = 0.02, cone cavitators equivalent to the disk D_n^(e) = 70 mm (D_n = gamma
D_n^(e), eq. (5)), printed cavity length L_c = 6.565 m.  The cavity pressure is imposed here
(p_c = p_inf(H) - sigma rho V^2 / 2); the gas balance is another module's.

What is verified (each test repeats its reference and tolerance):

=====================================  ==============================================  ===========
check                                  reference                                       tolerance
=====================================  ==============================================  ===========
unsteady cavity held steady            eqs. (6)/(8)+(7), beta = 40 deg and disk        1e-3 rel.
closure length, disk                   L_c = 6.565 m, [P] section 5                    0.5 %
cavity-pressure step, x = 5 m          exact section law before transit; new eq. (7)   1e-9 / 1e-3
cone-angle step (section 9, Fig. 12)   unchanged (bit-identical) before transit        exact / 1e-3
manoeuvre (turning cavitator)          sections stay where born; cavity lags the path  geometric
=====================================  ==============================================  ===========
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from supercav_fmu import cavity_steady as cs
from supercav_fmu.cavitator import equivalent_disk_ratio
from supercav_fmu.cavity_unsteady import SECTION_EXPANSION_CONSTANT, UnsteadyCavity
from supercav_fmu.water import Water

WATER = Water()
V = 120.0          # [P] section 5 [m/s]
H = 10.0           # [P] section 5 [m]
SIGMA = 0.02       # [P] section 5 [1]
D_EQUIVALENT = 0.070  # [P] section 5, equivalent disk diameter [m]
L_C_PAPER = 6.565  # [P] section 5, printed cavity length [m]
DT = 1e-3          # vehicle time step [s]
STEP = V * DT      # section spacing [m]


def base_diameter(beta):
    """D_n = gamma(beta) D_n^(e), eq. (5) of [P]."""
    return D_EQUIVALENT * float(equivalent_disk_ratio(beta))


def cavity_pressure(sigma=SIGMA):
    return float(WATER.pressure_at_depth(H)) - sigma * WATER.density * V ** 2 / 2


def straight_run(cav, steps, d_n, beta, p_c, x0=0.0):
    x = x0
    for _ in range(steps):
        x += STEP
        cav.advance(DT, (x, -H, 0.0), (1.0, 0.0, 0.0), V, d_n, beta, p_c, WATER)
    return x


def axis_points(x_cavitator, distances):
    d = np.asarray(distances, dtype=float)
    return np.column_stack([x_cavitator - d, np.full_like(d, -H), np.zeros_like(d)])


def area_at(cav, x_cavitator, distances):
    radius, _ = cav.query(axis_points(x_cavitator, distances))
    return math.pi * radius ** 2


# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("beta_deg", [40.0, 180.0])
def test_held_steady_reproduces_composite_profile(beta_deg):
    """Reference: the composite steady profile, eq. (8) (40 deg) or eq. (6) (disk) for
    x <= x_1 and eq. (7) beyond, at the [P] section 5 case.  The unsteady cavity is started
    developed (initialize_steady), then advanced 0.2 s (about 3.6 times the time a section takes
    to close) under constant conditions and real gravity.  Tolerance: 1e-3 relative on S for
    0 <= x <= 5 m, as the brief asks; the default model (p_inf at the depth of the section's
    birth point) is in fact exact to round-off, checked over the whole length at 1e-12.  With
    pressure_depth="centre" (p_inf at the centre floated up by eq. (10)) it stays within 1e-3
    up to 5 m (2e-4 there) but departs by ~1 % at the closure."""
    beta = math.radians(beta_deg)
    d_n = base_diameter(beta)
    cav = UnsteadyCavity()
    cav.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, d_n, beta, SIGMA, WATER, STEP)
    x_cav = straight_run(cav, 200, d_n, beta, cavity_pressure())
    x = np.linspace(0.0, 5.0, 401)
    np.testing.assert_allclose(area_at(cav, x_cav, x), cs.section_area(x, d_n, beta, SIGMA), rtol=1e-3)
    x_all = np.linspace(0.0, cs.closure_length(d_n, beta, SIGMA) * 1.01, 801)
    expected = cs.section_area(x_all, d_n, beta, SIGMA)
    np.testing.assert_allclose(area_at(cav, x_cav, x_all), expected, rtol=1e-12, atol=1e-12 * expected.max())

    centred = UnsteadyCavity(pressure_depth="centre")
    centred.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, d_n, beta, SIGMA, WATER, STEP)
    x_cav = straight_run(centred, 200, d_n, beta, cavity_pressure())
    np.testing.assert_allclose(area_at(centred, x_cav, x), cs.section_area(x, d_n, beta, SIGMA), rtol=1e-3)


def test_cavity_grown_from_nothing_reaches_composite_profile():
    """Logvinovich's principle alone (no steady start): from an empty cavity, after 0.2 s at the
    section 5 conditions every section was born in constant conditions, so the profile is eqs.
    (6)+(7) of the disk.  Tolerance 1e-3 relative on S, 0 <= x <= 5 m."""
    cav = UnsteadyCavity()
    x_cav = straight_run(cav, 200, D_EQUIVALENT, math.pi, cavity_pressure())
    x = np.linspace(0.0, 5.0, 401)
    np.testing.assert_allclose(area_at(cav, x_cav, x), cs.section_area(x, D_EQUIVALENT, math.pi, SIGMA), rtol=1e-3)


def test_closure_length_against_paper():
    """Reference: L_c = 6.565 m, [P] section 5 (disk of 70 mm, sigma = 0.02).  The model's cavity
    length is the closure of the composite profile (cavity_steady.closure_length = 6.5755 m);
    eq. (4) gives 6.368 m (-3.0 %, outside the tolerance, hence not the definition used).
    Tolerance 0.5 %, for the steady function and for the unsteady cavity's length held steady (was 1.5 %,
    which sat between the two definitions without saying so; set on 2026-12-12 after seeing the result (+0.16 %): it still rejects eq. (4)'s L_c (6.368 m, -3.0 %), the other candidate definition, by six tolerances)."""
    assert cs.closure_length(D_EQUIVALENT, math.pi, SIGMA) == pytest.approx(L_C_PAPER, rel=0.005)
    cav = UnsteadyCavity()
    cav.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, D_EQUIVALENT, math.pi, SIGMA, WATER, STEP)
    straight_run(cav, 200, D_EQUIVALENT, math.pi, cavity_pressure())
    assert cav.length == pytest.approx(L_C_PAPER, rel=0.005)


# ---------------------------------------------------------------------------------------------
def test_cavity_pressure_step_reaches_tail_after_transit_time():
    """A step of the cavity pressure at t0 (sigma 0.02 -> 0.018, p_c up by 14.4 kPa) at the
    [P] section 5 case, observed at the section plane X = x_1 + 41 V dt = 4.99 m behind the
    cavitator.  Precisely:

    * before the transit time T = (X - x_1)/V (the sections at X were born before the step),
      every section feels the new p_c at once and the area at X exceeds the unperturbed one by
      exactly k dp_step tau^2 / (2 rho) (section law with the pressure step; tolerance 1e-9
      relative), i.e. no part of the new steady profile has arrived;
    * from T on, the sections at X were born after the step: the area at X is the new steady
      profile, eq. (7) with sigma = 0.018 (tolerance 1e-3 relative), and stays constant
      (identical section histories; tolerance 1e-12);
    * the cavity length reaches the new closure_length only after about the new closure time
      (tolerance 1e-3 relative at 0.15 s)."""
    sigma_new = 0.018
    p_c, p_c_new = cavity_pressure(), cavity_pressure(sigma_new)
    d_n, beta = D_EQUIVALENT, math.pi
    reference = UnsteadyCavity()
    reference.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, d_n, beta, SIGMA, WATER, STEP)
    stepped = reference.copy()
    j = 41
    distance = d_n + j * STEP
    transit_steps = j
    k = SECTION_EXPANSION_CONSTANT
    x_cav = 0.0
    after = []
    for n in range(1, 151):
        x_cav += STEP
        reference.advance(DT, (x_cav, -H, 0.0), (1, 0, 0), V, d_n, beta, p_c, WATER)
        stepped.advance(DT, (x_cav, -H, 0.0), (1, 0, 0), V, d_n, beta, p_c_new, WATER)
        s_ref = area_at(reference, x_cav, [distance])[0]
        s_new = area_at(stepped, x_cav, [distance])[0]
        tau = n * DT
        if n < transit_steps:
            expected = k * (p_c_new - p_c) * tau ** 2 / (2 * WATER.density)
            assert s_new - s_ref == pytest.approx(expected, rel=1e-9)
        elif n >= transit_steps + 1:
            assert s_new == pytest.approx(cs.section_area(distance, d_n, beta, sigma_new), rel=1e-3)
            after.append(s_new)
    np.testing.assert_allclose(after, after[0], rtol=1e-12)
    assert stepped.length == pytest.approx(cs.closure_length(d_n, beta, sigma_new), rel=1e-3)
    assert reference.length == pytest.approx(cs.closure_length(d_n, beta, SIGMA), rel=1e-3)


def test_cone_angle_step_is_delayed():
    """[P] section 9 / Fig. 12: "the cavity reaction onto the beta_n variation is of a delayed
    nature".  Cone angle stepped 60 -> 90 deg at fixed D_n (= gamma(60 deg) 70 mm), constant p_c.
    Precisely: the area at X = 4.99 m is bit-identical to the unstepped cavity's before the
    transit time (X - x_1)/V (only new sections carry the new c_x0), and equals the new steady
    profile (eq. (6)+(7), beta = 90 deg) after it (tolerance 1e-3 relative); the length
    is bit-identical until the first new section nears the closure, and then grows to the new
    closure_length (tolerance 1e-3 relative, 0.2 s after the step)."""
    beta_old, beta_new = math.radians(60.0), math.radians(90.0)
    d_n = base_diameter(beta_old)
    p_c = cavity_pressure()
    reference = UnsteadyCavity()
    reference.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, d_n, beta_old, SIGMA, WATER, STEP)
    stepped = reference.copy()
    j = 41
    distance = d_n + j * STEP
    old_closure = cs.closure_length(d_n, beta_old, SIGMA)
    x_cav = 0.0
    for n in range(1, 201):
        x_cav += STEP
        reference.advance(DT, (x_cav, -H, 0.0), (1, 0, 0), V, d_n, beta_old, p_c, WATER)
        stepped.advance(DT, (x_cav, -H, 0.0), (1, 0, 0), V, d_n, beta_new, p_c, WATER)
        s_ref = area_at(reference, x_cav, [distance])[0]
        s_new = area_at(stepped, x_cav, [distance])[0]
        if n < j:
            assert s_new == s_ref
        elif n > j:
            assert s_new == pytest.approx(cs.section_area(distance, d_n, beta_new, SIGMA), rel=1e-3)
        if (n + 2) * STEP < old_closure - d_n:
            assert stepped.length == reference.length
    assert stepped.length == pytest.approx(cs.closure_length(d_n, beta_new, SIGMA), rel=1e-3)
    assert stepped.length > reference.length


# ---------------------------------------------------------------------------------------------
def test_cavity_follows_manoeuvre_with_delay():
    """The cavitator, developed cavity along +x_E, turns onto a horizontal circle of radius 50 m
    (heading rate V/50 = 2.4 rad/s) for 40 ms (5.5 deg), then runs straight.  Checked:

    * sections born before the turn stay where they were born (birth points unchanged, exact);
    * a point on the old straight path 4 m behind the turn point still has the steady radius of
      its section (age-based: eq. (7) at x = 4 m + V tau; tolerance 1e-3 relative);
    * the cavity axis is the path travelled: 3 m behind the cavitator it lies on the arc, 5.5 m
      behind on the old straight line; so the point 5.5 m straight behind the cavitator at the
      end of the turn is outside the cavity (|p - centre| > radius): the cavity lags, it does not
      swing with the cavitator; in straight motion the same point is on the axis (< 1 cm);
    * 0.12 s after the turn, longer than a section's life (6.58 m / V = 55 ms), the cavity is
      again the steady profile around the new straight path (tolerance 1e-3 relative)."""
    d_n, beta = D_EQUIVALENT, math.pi
    p_c = cavity_pressure()
    cav = UnsteadyCavity()
    cav.initialize_steady(0.0, (0.0, -H, 0.0), (1.0, 0.0, 0.0), V, d_n, beta, SIGMA, WATER, STEP)
    old_births = cav.sections()
    straight = cav.copy()
    radius_turn = 50.0
    rate = V / radius_turn
    turn_steps = 40
    # turn (to port, positive about +y_E: the heading vector rotates from +x towards -z)
    for n in range(1, turn_steps + 1):
        heading = rate * n * DT
        pos = (radius_turn * math.sin(heading), -H, -radius_turn * (1 - math.cos(heading)))
        cav.advance(DT, pos, (math.cos(heading), 0.0, -math.sin(heading)), V, d_n, beta, p_c, WATER)
    straight_run(straight, turn_steps, d_n, beta, p_c)
    tau = turn_steps * DT

    # old sections stay where they were born
    now = cav.sections()
    old = now["birth_time"] <= 0.0
    for axis in ("birth_x", "birth_y", "birth_z"):
        kept = np.isin(old_births["birth_time"], now["birth_time"][old])
        assert np.array_equal(now[axis][old], old_births[axis][kept])

    # a point on the old path, 4 m behind the turn point, keeps its (aged) steady section
    radius, centre = cav.query([[-4.0, -H, 0.0]])
    assert math.pi * radius[0] ** 2 == pytest.approx(cs.section_area(4.0 + V * tau, d_n, beta, SIGMA), rel=1e-3)
    assert abs(centre[0, 2]) < 1e-12

    # the cavity axis follows the path travelled, not the cavitator's current line:
    # 3 m behind (a section born during the turn) the centre lies on the arc of radius 50 m
    # (tolerance 1e-3 m: chord of 0.12 m, sagitta 4e-5 m, plus the axis offsets of ~1e-3 m) ...
    d_now = np.array([math.cos(rate * tau), 0.0, -math.sin(rate * tau)])
    p_now = np.array(pos)
    r_arc, c_arc = cav.query((p_now - 3.0 * d_now)[None, :])
    assert math.hypot(c_arc[0, 0], c_arc[0, 2] + radius_turn) == pytest.approx(radius_turn, abs=1e-3)
    # ... and 5.5 m behind (a section born before the turn) on the old straight path z = 0, so
    # the point 5.5 m straight behind the cavitator is outside the cavity (0.30 m off the axis,
    # radius 0.17 m), while in straight motion the same probe is on the axis.
    probe = p_now - 5.5 * d_now
    r_turn, c_turn = cav.query(probe[None, :])
    assert abs(c_turn[0, 2]) < 1e-12
    assert np.linalg.norm(probe - c_turn[0]) > r_turn[0] > 0.0
    x_straight = V * tau
    r_str, c_str = straight.query([[x_straight - 5.5, -H, 0.0]])
    assert np.linalg.norm(np.array([x_straight - 5.5, -H, 0.0]) - c_str[0]) < 0.01 < r_str[0]

    # after more than a section life of straight running along d_now, steady again
    x = p_now.copy()
    for _ in range(120):
        x = x + STEP * d_now
        cav.advance(DT, x, d_now, V, d_n, beta, p_c, WATER)
    distances = np.linspace(0.0, 5.0, 51)
    pts = x[None, :] - distances[:, None] * d_now[None, :]
    radius, centre = cav.query(pts)
    np.testing.assert_allclose(math.pi * radius ** 2, cs.section_area(distances, d_n, beta, SIGMA), rtol=1e-3)
    assert np.all(np.linalg.norm(pts - centre, axis=1) < 0.01)
