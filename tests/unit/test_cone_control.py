"""Unit tests of supercav_fmu.cone_control (section cavity, eq. (18) coefficients, schedules).

[P]: Semenenko, Moroz, Kochin & Naumova, "Dynamics of supercavitating vehicles with cone cavitators".
"""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from supercav_fmu import cavity_steady
from supercav_fmu import cone_control as cc
from supercav_fmu.checks import ParameterError
from supercav_fmu.friction import skin_friction_coefficient
from supercav_fmu.vehicle import Vehicle
from supercav_fmu.water import Water

WATER = Water()
Q_DYN_120 = 0.5 * 1000.0 * 120.0 ** 2  # rho V^2 / 2 at V = 120 m/s [Pa]


@given(beta_deg=st.floats(30.0, 180.0), sigma=st.floats(0.01, 0.1), d_n=st.floats(0.03, 0.15))
@settings(max_examples=40, deadline=None)
def test_steady_initialisation_lies_on_eq7_and_closes_at_closure_length(beta_deg, sigma, d_n):
    # Reference: cavity_steady.section_area (eqs. 6/8 + 7) and closure_length ([P] section 3).
    # The sections are placed on the profile exactly (tolerance 1e-9 relative); the closure is the
    # linear interpolation between two sections 0.05 m apart: tolerance 1 % of the length.
    beta = math.radians(beta_deg)
    cavity = cc.StraightRunCavity(d_n)
    cavity.initialize_steady(beta, 120.0, sigma, spacing=0.05)
    open_sections = cavity.area > 0.0
    expected = cavity_steady.section_area(cavity.stations[open_sections], d_n, beta, sigma)
    np.testing.assert_allclose(cavity.area[open_sections], expected, rtol=1e-9)
    closure = float(cavity_steady.closure_length(d_n, beta, sigma))
    assert cavity.length == pytest.approx(closure, rel=0.01)


def test_frozen_pressure_reproduces_the_steady_profile_after_advancing():
    # Logvinovich's section law with dp = sigma rho V^2 / 2 held fixed is eq. (7) (physics-notes
    # section 2): after 300 steps every section is still on the steady profile (rtol 1e-9).
    d_n, beta, sigma = 0.05, math.radians(60.0), 0.015
    cavity = cc.StraightRunCavity(d_n)
    cavity.initialize_steady(beta, 120.0, sigma, spacing=120.0 * 2e-3)
    for _ in range(300):
        cavity.advance(2e-3, 120.0, beta, sigma * Q_DYN_120, 1000.0)
    open_sections = cavity.area > 0.0
    expected = cavity_steady.section_area(cavity.stations[open_sections], d_n, beta, sigma)
    np.testing.assert_allclose(cavity.area[open_sections], expected, rtol=1e-9)
    assert cavity.length == pytest.approx(float(cavity_steady.closure_length(d_n, beta, sigma)), rel=0.01)


def test_cavity_volume_and_max_diameter_match_the_steady_profile():
    # Reference: integral of cavity_steady.section_area over [0, closure] (fine grid) and its maximum;
    # tolerances 1 % (trapezoid over 0.06 m sections) and 0.5 %.
    d_n, beta, sigma = 0.05, math.radians(90.0), 0.015
    cavity = cc.StraightRunCavity(d_n)
    cavity.initialize_steady(beta, 120.0, sigma, spacing=0.06)
    x = np.linspace(0.0, float(cavity_steady.closure_length(d_n, beta, sigma)), 20001)
    area = cavity_steady.section_area(x, d_n, beta, sigma)
    assert cavity.volume == pytest.approx(float(np.trapezoid(area, x)), rel=0.01)
    assert cavity.max_diameter == pytest.approx(2.0 * math.sqrt(area.max() / math.pi), rel=0.005)


def test_cavity_state_round_trip():
    cavity = cc.StraightRunCavity(0.05)
    cavity.initialize_steady(math.radians(60.0), 120.0, 0.015, spacing=0.24)
    cavity.advance(2e-3, 120.0, math.radians(90.0), 0.014 * Q_DYN_120, 1000.0)
    twin = cc.StraightRunCavity(0.05)
    twin.set_state(json.loads(json.dumps(cavity.get_state())))
    for c in (cavity, twin):
        c.advance(2e-3, 120.0, math.radians(90.0), 0.014 * Q_DYN_120, 1000.0)
    assert twin.get_state() == cavity.get_state()
    assert twin.length == cavity.length and twin.volume == cavity.volume


def test_cavitator_drag_coefficient_is_eq11_with_eq12_and_13():
    # Hand value for beta = 60 deg, D_n = 50 mm, sigma = 0.015, V = 120 m/s:
    # c_x0 = 0.5 + 1.81 (60/360 - 0.25) - 2 (60/360 - 0.25)^2 (eq. 13); l = R_n / sin 30 deg = 0.05 m;
    # Re = 120 * 0.05 / 1e-6 = 6e6; c_nx = c_x0 (1 + sigma) + c_f(Re) / sin 30 deg (eqs. 11, 12).
    u = 60.0 / 360.0 - 0.25
    c_x0 = 0.5 + 1.81 * u - 2.0 * u ** 2
    c_f = 0.455 / math.log10(6.0e6) ** 2.58  # Prandtl-Schlichting [Schlichting]
    expected = c_x0 * 1.015 + c_f / 0.5
    assert cc.cavitator_drag_coefficient(0.05, math.radians(60.0), 0.015, 120.0) == pytest.approx(
        expected, rel=1e-9)


def test_body_friction_coefficient_hand_value_and_zero_area():
    # c_bx = c_f(V l / nu) A / (pi D_n^2 / 4), eq. (18); l = 1 m, A = pi 0.34 * 1 m^2, D_n = 0.05 m.
    area = math.pi * 0.34 * 1.0
    c_f = float(skin_friction_coefficient(120.0 * 1.0 / 1.0e-6))
    expected = c_f * area / (math.pi * 0.05 ** 2 / 4.0)
    assert cc.body_friction_coefficient(area, 1.0, 0.05, 120.0) == pytest.approx(expected, rel=1e-12)
    assert cc.body_friction_coefficient(0.0, 0.0, 0.05, 120.0) == 0.0
    with pytest.raises(ParameterError, match="wetted_area"):
        cc.body_friction_coefficient(-1.0, 1.0, 0.05, 120.0)


def test_wetted_start_models():
    vehicle = Vehicle()
    cavity = cc.StraightRunCavity(0.05)
    cavity.initialize_steady(math.radians(60.0), 120.0, 0.013, spacing=0.1)
    behind = cc.wetted_start(cavity, vehicle, "behind-closure")
    assert behind == pytest.approx(min(cavity.length, vehicle.length))
    contact = cc.wetted_start(cavity, vehicle, "body-contact")
    assert cavity.frontal_length < contact <= behind
    with pytest.raises(ParameterError, match="model"):
        cc.wetted_start(cavity, vehicle, "none")
    assert 0.0 < cc.free_volume(cavity, vehicle) < cavity.volume


@pytest.mark.parametrize("model", cc.CAVITY_MODELS)
def test_constant_cone_angle_run_stays_steady(model):
    # Equilibrium start, nothing changes: L_c, p_c and c_x stay within 0.1 % over 1 s (residual drift
    # of the shared model: the hydrostatic pressure of the sections floating up, eq. (10)).
    frame = cc.run_cone_control(cc.ConeControlCase(cone_angle=math.radians(60.0), duration=1.0,
                                                   time_step=4e-3, cavity_model=model))
    for column in ("cavity_length_m", "cavity_pressure_Pa", "c_x"):
        assert frame[column].iloc[-1] == pytest.approx(frame[column].iloc[0], rel=1e-3)
    assert isinstance(frame, pd.DataFrame)
    row = frame.iloc[0]
    assert row["c_x"] == pytest.approx(row["c_nx"] + row["c_bx"], rel=1e-15)
    assert row["cavity_length_ratio"] == pytest.approx(row["cavity_length_m"] / 5.0)
    assert row["cavity_pressure_ratio"] == pytest.approx(2.0 * row["cavity_pressure_Pa"] / (1000.0 * 120.0 ** 2))
    # sigma is computed from p_c, not prescribed
    assert row["sigma"] == pytest.approx(float(WATER.cavitation_number(10.0, row["cavity_pressure_Pa"], 120.0)))


def test_schedules():
    step = cc.step_schedule(1.0, 2.0, 0.5)
    assert step(0.49) == 1.0 and step(0.5) == 2.0
    ramp = cc.ramp_schedule(0.0, 1.0, 1.0, 2.0)
    assert ramp(0.0) == 0.0 and ramp(2.0) == pytest.approx(0.5) and ramp(5.0) == 1.0


@pytest.mark.parametrize("call, pattern", [
    pytest.param(lambda: cc.run_cone_control(cc.ConeControlCase(duration=0.0)),
                 r"^run_cone_control: duration = 0\.0 is outside the valid range \(0, inf\] s$", id="duration"),
    pytest.param(lambda: cc.run_cone_control(cc.ConeControlCase(wetted_model="wet")),
                 r"^run_cone_control: wetted_model = 'wet' is outside the valid range "
                 r"\('behind-closure', 'body-contact'\)$", id="wetted_model"),
    pytest.param(lambda: cc.run_cone_control(cc.ConeControlCase(cavity_model="bubble")),
                 r"^run_cone_control: cavity_model = 'bubble' is outside the valid range \('shared', 'straight-run'\)$",
                 id="cavity_model"),
    pytest.param(lambda: cc.ramp_schedule(0.0, 1.0, 0.0, -1.0),
                 r"^ramp_schedule: duration = -1\.0 is outside the valid range \(0, inf\] s$", id="ramp_schedule"),
])
def test_bad_cases_name_place_argument_value_and_range(call, pattern):
    # reference: checks.py's message (the choices as the valid range of a text argument)
    with pytest.raises(ParameterError, match=pattern):
        call()


@pytest.mark.parametrize("method", ["initialize_steady", "advance"])
def test_shared_cavity_run_refuses_a_cavitator_above_the_surface(method):
    """depth < 0 is above the free surface (UnsteadyCavity refuses such a cavitator position): each method
    names itself, the depth and its range [0, inf] m (checks.py's format), not the inner UnsteadyCavity call;
    the surface itself, depth 0 (the default of initialize_steady), is valid."""
    run = cc.SharedCavityRun(0.05)
    beta = math.radians(60.0)
    run.initialize_steady(beta, 30.0, 0.05, 0.03)
    pattern = rf"^SharedCavityRun\.{method}: depth = -0\.1 is outside the valid range \[0, inf\] m$"
    with pytest.raises(ParameterError, match=pattern):
        if method == "advance":
            run.advance(1e-3, 30.0, beta, 5.0e4, -0.1)
        else:
            run.initialize_steady(beta, 30.0, 0.05, 0.03, -0.1)


def test_response_time_on_a_first_order_signal():
    # y = 1 - exp(-(t - 1)/tau) after a step at t = 1 s: 90 % settling time = tau ln 10 (tolerance:
    # one sample of 1 ms).
    tau = 0.3
    t = np.arange(0.0, 6.0, 1e-3)
    y = np.where(t < 1.0, 0.0, 1.0 - np.exp(-(t - 1.0) / tau))
    frame = pd.DataFrame({"time_s": t, "y": y})
    assert cc.response_time(frame, "y", 1.0) == pytest.approx(tau * math.log(10.0), abs=1.5e-3)


def test_private_and_shared_cavity_models_agree_on_the_fig12_step():
    # Cross-check of two independent implementations of Logvinovich's principle (this module's
    # StraightRunCavity and cavity_unsteady.UnsteadyCavity): L_c within 0.2 % and p_c within 0.5 %
    # at every sample of a 1.5 s run with the 60 -> 90 deg step at 0.5 s (the shared model's volume
    # has a slope correction and its sections float up, eq. (10); hence not identical).
    runs = {m: cc.run_cone_control(cc.ConeControlCase(duration=1.5, time_step=4e-3, cavity_model=m))
            for m in cc.CAVITY_MODELS}
    a, b = runs["shared"], runs["straight-run"]
    np.testing.assert_allclose(a["cavity_length_m"], b["cavity_length_m"], rtol=2e-3)
    np.testing.assert_allclose(a["cavity_pressure_Pa"], b["cavity_pressure_Pa"], rtol=5e-3)
