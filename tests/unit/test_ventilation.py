"""Unit tests of supercav_fmu.ventilation (gas balance, leakage laws, vapour option).

Reference values and their sources are stated in each test. The paper is Semenenko, Moroz,
Kochin & Naumova, "Dynamics of supercavitating vehicles with cone cavitators" ([P]).
"""

from __future__ import annotations

import json
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from supercav_fmu import constants
from supercav_fmu.checks import ParameterError
from supercav_fmu.water import Water
from supercav_fmu import ventilation as vent

WATER = Water()


def _paper_d_c(sigma):
    """D_c(sigma) of eq. (4) for the 70 mm disk of [P] section 5."""
    return vent.steady_cavity_max_diameter(0.070, 0.8275, sigma)


# ---- calibration ------------------------------------------------------------------------------------
def test_leakage_constant_calibrated_on_section5_case_matches_physics_notes():
    # Reference: gamma ~ 0.0096 (shared/design/physics-notes.md section 3, derived from [P] section 5:
    # V = 120 m/s, H = 10 m, sigma = 0.02, Q_in = 72.125 l/s, D_c of eq. 4 with the 70 mm disk).
    # Tolerance 1 % (the note gives two significant figures). CALIBRATION, not validation.
    gamma = vent.calibrate_leakage_constant()
    assert gamma == pytest.approx(0.0096, rel=0.01)


def test_cavity_pressure_reference_is_the_consistent_one():
    # Decision check: the literature gamma is ~0.01 ([S2001], physics-notes section 3). Referring the
    # printed Q_in to the cavity gas gives gamma within 10 % of 0.01; referring it to atmospheric
    # pressure gives a value nearly twice as large (ratio p_atm / p_g = 101325 / 53085 = 1.909).
    at_cavity = vent.calibrate_leakage_constant()
    at_atm = vent.calibrate_leakage_constant(supply_pressure=constants.ATMOSPHERIC_PRESSURE)
    assert abs(at_cavity - 0.01) / 0.01 < 0.10
    assert abs(at_atm - 0.01) / 0.01 > 0.5
    p_g = 199425.0 - 0.02 * 0.5 * 1000.0 * 120.0 ** 2 - constants.VAPOUR_PRESSURE  # hand value [Pa]
    assert at_atm / at_cavity == pytest.approx(constants.ATMOSPHERIC_PRESSURE / p_g, rel=1e-12)


def test_equilibrium_reproduces_the_calibration_point_exactly():
    # Reference: sigma = 0.02 at Q_in = 72.125 l/s ([P] section 5); the constant was calibrated on
    # this point, so the equilibrium must return it to round-off (tolerance 1e-9 relative).
    gas = vent.VentilatedCavityGas()
    sigma = gas.initialize_for_supply(72.125e-3, free_volume=0.6, speed=120.0, depth=10.0,
                                      max_diameter=_paper_d_c)
    assert sigma == pytest.approx(0.02, rel=1e-9)
    assert gas.cavitation_number(120.0, 10.0) == pytest.approx(0.02, rel=1e-9)
    # and the mass balance is zero there: a step changes nothing
    p_before = gas.cavity_pressure
    gas.advance(0.05, 72.125e-3, 0.6, 0.6, 120.0, 10.0, float(_paper_d_c(0.02)))
    assert gas.cavity_pressure == pytest.approx(p_before, rel=1e-9)


P_ATM = constants.ATMOSPHERIC_PRESSURE


@pytest.mark.parametrize("law", ["re-entrant-jet", "twin-vortex"])
def test_the_gas_model_calibrates_with_its_own_supply_reference(law):
    # The constant of a VentilatedCavityGas is calibrated with the supply referred as that gas refers it
    # (docs/physics-ventilation.md section 1.1): the default (cavity gas state) is unchanged, bit for bit.
    calibrate = {"re-entrant-jet": vent.calibrate_leakage_constant,
                 "twin-vortex": vent.calibrate_twin_vortex_constant}[law]
    assert vent.VentilatedCavityGas(leakage_law=law).leakage_constant == calibrate()
    assert calibrate(supply_pressure=None) == calibrate()
    at_atm = vent.VentilatedCavityGas(leakage_law=law, supply_pressure=P_ATM).leakage_constant
    assert at_atm == calibrate(supply_pressure=P_ATM)
    # Either constant scales with the supply at cavity state, Q_in p_atm / p_g (isothermal), p_g = p_c - p_v at
    # the calibration case (tolerance 1e-12 relative: the same arithmetic).
    case = vent.PAPER_SECTION5_CASE if law == "re-entrant-jet" else vent.PAPER_TANK_RIG_CASE
    p_g = WATER.cavity_pressure_for_sigma(case.depth, case.sigma, case.speed) - constants.VAPOUR_PRESSURE
    assert at_atm / calibrate() == pytest.approx(P_ATM / p_g, rel=1e-12)
    if law == "re-entrant-jet":
        # Reference: gamma = 0.0184 referred to atmospheric pressure (docs/physics-ventilation.md section 1.1:
        # 0.00964 x p_atm / p_g = 0.00964 x 1.909); tolerance 0.1 % (the docs' three figures).
        assert at_atm == pytest.approx(0.0184, rel=1e-3)
    else:
        # Hand value: in the tank ([P] section 2 mid-points) p_c = 102796.5 - 0.035 x 40812 = 101368 Pa, within
        # 0.05 % of p_atm, but the gas is p_c - p_v = 99028 Pa: k_tv is 2.32 % higher (tolerance 0.1 %).
        assert at_atm / calibrate() == pytest.approx(1.0232, rel=1e-3)


def test_both_supply_references_share_the_calibration_point():
    # Each reference's constant is calibrated on [P] section 5, so Q_in = 72.125 l/s balances at sigma = 0.02
    # with either (tolerance 1e-9 relative, as for the default): the references differ in the dynamics only.
    for supply_pressure in (None, P_ATM):
        gas = vent.VentilatedCavityGas(supply_pressure=supply_pressure)
        sigma = gas.equilibrium_sigma(72.125e-3, 120.0, 10.0, _paper_d_c)
        assert sigma == pytest.approx(0.02, rel=1e-9)


def _decay_time(gas, free_volume, d_c, dt=1.0e-3, perturbation=1.0e-3):
    """Time [s] for a gas-mass perturbation (relative ``perturbation``) of the section 5 equilibrium to decay
    to 1/e, in the time loop of VentilatedCavityGas.advance (step ``dt``, cavity held), interpolated linearly
    in the log of the deviation between the two steps around 1/e."""
    gas.initialize_for_sigma(0.02, free_volume, 120.0, 10.0)
    equilibrium = gas.gas_mass
    gas.gas_mass = equilibrium * (1.0 + perturbation)
    time, previous = 0.0, perturbation
    while True:
        gas.advance(dt, 72.125e-3, free_volume, free_volume, 120.0, 10.0, d_c)
        time += dt
        deviation = gas.gas_mass / equilibrium - 1.0
        if deviation <= perturbation / math.e:
            fraction = math.log(previous * math.e / perturbation) / math.log(previous / deviation)
            return time - dt + fraction * dt
        previous = deviation


@pytest.mark.parametrize("supply_pressure, review_tau", [(None, 6.08), (P_ATM, 1.84)])
def test_gas_relaxation_time_of_the_supply_references(supply_pressure, review_tau):
    # Reference: the review of 2026-12-12 (docs/physics-ventilation.md section 1.1): at the [P] section 5 case
    # (V = 120 m/s, H = 10 m, sigma = 0.02, Q_in = 72.125 l/s, D_c of eq. 4, the 0.6 m^3 cavity of the
    # relaxation test below) tau = W / (p_g dQ/dp_g) = 6.08 s with the supply at cavity state and
    # W / (Q_out + p_g dQ/dp_g) = 1.84 s referred to atmospheric pressure (gamma recalibrated). Measured here
    # in the time loop at 1 ms from a 0.1 % gas-mass perturbation: tolerance 0.5 % (the review's three
    # figures, 0.3 %; backward Euler's first-order lag dt / (2 tau) < 0.03 %; the perturbation's nonlinearity
    # ~0.1 %). relaxation_time (the linearised balance) must agree with the loop to 0.2 %.
    d_c = float(_paper_d_c(0.02))
    gas = vent.VentilatedCavityGas(supply_pressure=supply_pressure)
    measured = _decay_time(gas, 0.6, d_c)
    assert measured == pytest.approx(review_tau, rel=5e-3)
    gas.initialize_for_sigma(0.02, 0.6, 120.0, 10.0)
    linearised = gas.relaxation_time(72.125e-3, 0.6, 0.6, 120.0, 10.0, d_c)
    assert linearised == pytest.approx(measured, rel=2e-3)
    # the closed forms of relaxation_time's docstring (isothermal re-entrant jet at the equilibrium)
    q_dyn, p_g = 0.5 * 1000.0 * 120.0 ** 2, gas.gas_pressure
    sigma_v = vent.vapour_cavitation_number(120.0, 10.0)
    area = math.pi * d_c ** 2 / 4.0
    q_out = vent.reentrant_jet_leakage(120.0, area, 0.02, sigma_v, gas.leakage_constant)
    slope = gas.leakage_constant * 120.0 * area * sigma_v / (0.02 ** 2 * q_dyn)  # dQ_out/dp_g [m^3/(s Pa)]
    closed_form = 0.6 / ((0.0 if supply_pressure is None else q_out) + p_g * slope)
    assert linearised == pytest.approx(closed_form, rel=1e-6)


def test_relaxation_time_needs_gas():
    gas = vent.VentilatedCavityGas(ventilated=False)
    gas.initialize_for_sigma(0.01, 1.0, 120.0, 10.0)
    with pytest.raises(ParameterError, match=r"VentilatedCavityGas.relaxation_time: gas_mass = 0.0 is outside the "
                                             r"valid range \(0, inf\) kg"):
        gas.relaxation_time(72.125e-3, 0.6, 0.6, 120.0, 10.0, 0.46)


def test_twin_vortex_leakage_at_a_hand_value():
    # Reference: the law as written (docs/physics-ventilation.md section 1.2), evaluated by hand at
    # V = 8 m/s, W_c = 0.004 m^3, b = 0.1 m, sigma = 0.04, k_tv = 0.5, g = 9.81 m/s^2:
    # 0.5 * 96.2361 * 1.6e-5 / (2 pi * 0.04 * 512 * 0.01) = 7.698888e-4 / 1.2867963 = 5.983e-4 m^3/s.
    # Each exponent matters: V^3, W_c^2, b^2, 1/sigma, g^2 (checked by scaling). Tolerance 1e-9 relative.
    hand = 0.5 * 9.81 ** 2 * 0.004 ** 2 / (2.0 * math.pi * 0.04 * 8.0 ** 3 * 0.1 ** 2)
    assert hand == pytest.approx(5.983e-4, rel=1e-3)
    q = vent.twin_vortex_leakage(8.0, 0.004, 0.1, 0.04, 0.5, gravity=9.81)
    assert q == pytest.approx(hand, rel=1e-9)
    assert vent.twin_vortex_leakage(16.0, 0.004, 0.1, 0.04, 0.5, gravity=9.81) == pytest.approx(q / 8.0, rel=1e-12)
    assert vent.twin_vortex_leakage(8.0, 0.008, 0.1, 0.04, 0.5, gravity=9.81) == pytest.approx(q * 4.0, rel=1e-12)
    assert vent.twin_vortex_leakage(8.0, 0.004, 0.2, 0.04, 0.5, gravity=9.81) == pytest.approx(q / 4.0, rel=1e-12)
    assert vent.twin_vortex_leakage(8.0, 0.004, 0.1, 0.08, 0.5, gravity=9.81) == pytest.approx(q / 2.0, rel=1e-12)


def test_twin_vortex_constant_reproduces_tank_rig_supply():
    # Reference: Q_in = 6.8 l/s, mid-point of 6.4-7.2 l/s at sigma 0.03-0.04 ([P] section 2). The
    # constant is CALIBRATED on that point; the law must give it back (tolerance 1e-12 relative) with the
    # volume the simulation gives it, the steady cavity of eqs. (6)-(8) (docs/rig-runs.md section 26: until
    # 2026-12-13 the fit used an ellipsoid, 13 % smaller, and k_tv was 0.0971), and the rig must lie in the
    # twin-vortex regime (sigma Fr_d < 1, [CH1958]).
    from supercav_fmu.cavity_steady import steady_cavity_volume

    k_tv = vent.calibrate_twin_vortex_constant()
    case = vent.PAPER_TANK_RIG_CASE
    c_x0 = 0.8275
    d_c = float(vent.steady_cavity_max_diameter(case.cavitator_diameter, c_x0, case.sigma))
    volume = steady_cavity_volume(case.cavitator_diameter, case.cone_angle, case.sigma)
    assert vent.calibration_cavity_volume(case) == volume
    q = vent.twin_vortex_leakage(case.speed, volume, d_c, case.sigma, k_tv)
    assert q == pytest.approx(6.8e-3, rel=1e-12)
    assert k_tv == pytest.approx(0.0735, abs=5e-5)
    fr = vent.froude_number(case.speed, case.cavitator_diameter)
    assert 11.5 <= fr <= 14.3  # [P] section 2 range
    assert vent.closure_regime(case.sigma, fr) == "twin-vortex"
    assert vent.closure_regime(0.02, vent.froude_number(120.0, 0.070)) == "re-entrant-jet"


# ---- pure functions -----------------------------------------------------------------------------------
def test_gas_pressure_isothermal_hand_value():
    # Hand value: 1 kg of air in 1 m^3 at 293.15 K: p = 287.05 * 293.15 = 84148.7 Pa (ideal gas).
    assert vent.gas_pressure(1.0, 1.0) == pytest.approx(287.05 * 293.15, rel=1e-12)
    assert vent.cavity_pressure_from_gas(1000.0) == pytest.approx(1000.0 + constants.VAPOUR_PRESSURE)


def test_polytropic_pressure_equals_isothermal_at_reference_and_scales_with_power():
    rho_ref = 0.7
    iso = vent.gas_pressure(rho_ref * 2.0, 2.0)
    poly = vent.gas_pressure(rho_ref * 2.0, 2.0, polytropic_exponent=1.4, reference_density=rho_ref)
    assert poly == pytest.approx(iso, rel=1e-12)
    # halving the volume: p x 2^1.4 (adiabatic), x 2 (isothermal)
    poly_half = vent.gas_pressure(rho_ref * 2.0, 1.0, polytropic_exponent=1.4, reference_density=rho_ref)
    assert poly_half / poly == pytest.approx(2.0 ** 1.4, rel=1e-12)


def test_reentrant_leakage_zero_at_and_above_vapour_sigma():
    sigma_v = vent.vapour_cavitation_number(120.0, 10.0)
    assert vent.reentrant_jet_leakage(120.0, 0.17, sigma_v, sigma_v, 0.01) == 0.0
    assert vent.reentrant_jet_leakage(120.0, 0.17, 1.5 * sigma_v, sigma_v, 0.01) == 0.0
    assert vent.reentrant_jet_leakage(120.0, 0.17, 0.5 * sigma_v, sigma_v, 0.01) == pytest.approx(
        0.01 * 120.0 * 0.17 * 1.0)


@given(sigma_fraction=st.floats(0.05, 0.999), speed=st.floats(5.0, 300.0), depth=st.floats(0.0, 200.0))
@settings(max_examples=60, deadline=None)
def test_reentrant_leakage_positive_and_decreasing_in_sigma(sigma_fraction, speed, depth):
    sigma_v = vent.vapour_cavitation_number(speed, depth)
    q1 = vent.reentrant_jet_leakage(speed, 0.1, sigma_fraction * sigma_v, sigma_v, 0.01)
    q2 = vent.reentrant_jet_leakage(speed, 0.1, min(sigma_fraction * 1.001, 1.0) * sigma_v, sigma_v, 0.01)
    assert q1 > 0.0
    assert q2 <= q1


def test_paryshev_criterion():
    # [Par]: self-oscillation expected for sigma_v / sigma > ~2.6 (qualitative).
    assert vent.self_oscillation_expected(0.01, 0.03)
    assert not vent.self_oscillation_expected(0.02, 0.0274)


@pytest.mark.parametrize("call, name", [
    (lambda: vent.gas_pressure(-1.0, 1.0), "gas_mass"),
    (lambda: vent.gas_pressure(1.0, 0.0), "free_volume"),
    (lambda: vent.gas_pressure(1.0, 1.0, polytropic_exponent=1.4), "reference_density"),
    (lambda: vent.reentrant_jet_leakage(120.0, 0.1, float("nan"), 0.03, 0.01), "sigma"),
    (lambda: vent.reentrant_jet_leakage(-1.0, 0.1, 0.02, 0.03, 0.01), "speed"),
    (lambda: vent.twin_vortex_leakage(9.0, 0.1, 0.0, 0.03), "vortex_spacing"),
    (lambda: vent.VentilatedCavityGas(leakage_law="foam"), "leakage_law"),
    (lambda: vent.VentilatedCavityGas(polytropic_exponent=2.0), "polytropic_exponent"),
    (lambda: vent.VentilatedCavityGas().initialize_for_sigma(0.5, 1.0, 120.0, 10.0), "sigma"),
    (lambda: vent.VentilatedCavityGas().advance(-0.1, 0.07, 1.0, 1.0, 120.0, 10.0, 0.4), "dt"),
])
def test_bad_input_names_the_argument(call, name):
    with pytest.raises(ParameterError, match=name):
        call()


@pytest.mark.parametrize("call, where, name", [
    (lambda: vent.VentilatedCavityGas().equilibrium_sigma(0.07, 120.0, -0.5, 0.4),
     "VentilatedCavityGas.equilibrium_sigma", "depth"),
    (lambda: vent.VentilatedCavityGas().initialize_for_supply(0.07, 1.0, 120.0, -0.5, 0.4),
     "VentilatedCavityGas.initialize_for_supply", "depth"),
    (lambda: vent.calibrate_leakage_constant(vent.CalibrationCase(120.0, -0.5, 0.02, 0.07, 0.07, math.pi, "test")),
     "calibrate_leakage_constant", "case.depth"),
    (lambda: vent.vapour_cavitation_number(120.0, -0.5), "vapour_cavitation_number", "depth"),
])
def test_a_depth_above_the_surface_is_refused_by_the_function_called(call, where, name):
    """A depth above the free surface (H < 0) is refused with the value and the valid range [0, inf] m by the
    public function the caller called (checks.py's format; until the review of 2026-12-12 the first three
    were reported by the inner vapour_cavitation_number)."""
    with pytest.raises(ParameterError, match=rf"^{where}: {name} = -0\.5 is outside the valid range \[0, inf\] m$"):
        call()


def test_error_message_has_value_range_and_place():
    with pytest.raises(ValueError) as info:
        vent.gas_pressure(1.0, -2.0)
    text = str(info.value)
    assert text.startswith("gas_pressure: free_volume = -2.0 is outside the valid range (0, inf")
    assert text.endswith("m^3")


# ---- the gas object -------------------------------------------------------------------------------
@given(m0=st.floats(0.01, 10.0), w=st.floats(0.05, 5.0), q=st.floats(0.0, 0.5),
       dt=st.floats(1e-4, 0.5), n=st.integers(1, 20))
@settings(max_examples=60, deadline=None)
def test_mass_conservation_without_leakage(m0, w, q, dt, n):
    # No leakage and a supply referred to p_atm (fixed mass rate mdot = p_atm Q / (R T)):
    # m(t) = m0 + mdot t exactly (to round-off), whatever the volume does.
    gas = vent.VentilatedCavityGas(leakage_law="none", supply_pressure=constants.ATMOSPHERIC_PRESSURE)
    gas.set_state({"gas_mass": m0, "free_volume": w, "reference_density": None, "time": 0.0})
    mdot = constants.ATMOSPHERIC_PRESSURE * q / (constants.AIR_GAS_CONSTANT * constants.GAS_TEMPERATURE)
    volume = w
    for k in range(n):
        volume = w * (1.0 + 0.5 * math.sin(k))
        gas.advance(dt, q, volume, volume, 120.0, 10000.0, 0.4)
    assert gas.gas_mass == pytest.approx(m0 + mdot * n * dt, rel=1e-12)


@given(m0=st.floats(0.01, 2.0), w=st.floats(0.2, 3.0), ratio=st.floats(0.3, 3.0))
@settings(max_examples=40, deadline=None)
def test_closed_cavity_keeps_its_mass_and_obeys_boyle(m0, w, ratio):
    # No supply, no leakage: mass constant; isothermal p W = const (Boyle).
    gas = vent.VentilatedCavityGas(leakage_law="none")
    gas.set_state({"gas_mass": m0, "free_volume": w, "reference_density": None, "time": 0.0})
    p0 = gas.gas_pressure
    gas.advance(0.01, 0.0, w * ratio, w * ratio, 120.0, 10000.0, 0.4)
    assert gas.gas_mass == pytest.approx(m0, rel=1e-12)
    assert gas.gas_pressure * w * ratio == pytest.approx(p0 * w, rel=1e-12)


def test_implicit_update_is_stable_for_a_tiny_cavity_and_large_step():
    # Stiff case: W = 1e-4 m^3, supply 72 l/s, dt = 0.1 s (relaxation time ~1e-4 s). Backward Euler
    # must land on the equilibrium sigma, not oscillate or go negative.
    gas = vent.VentilatedCavityGas()
    d_c = 0.4
    sigma_eq = gas.equilibrium_sigma(72.125e-3, 120.0, 10.0, d_c)
    gas.initialize_for_sigma(0.5 * sigma_eq, 1e-4, 120.0, 10.0)
    for _ in range(5):
        gas.advance(0.1, 72.125e-3, 1e-4, 1e-4, 120.0, 10.0, d_c)
        assert gas.gas_mass > 0.0
    assert gas.cavitation_number(120.0, 10.0) == pytest.approx(sigma_eq, rel=1e-6)


def test_relaxation_towards_equilibrium_is_monotonic_from_both_sides():
    # Relaxation time here is ~6 s (W = 0.6 m^3, p_g ~ 5e4 Pa, dQ_out/dp_g ~ 2e-6 m^3/(s Pa)):
    # 40 s simulated at dt = 0.1 s; end within 2e-4 of the equilibrium sigma = 0.02.
    d_c = float(_paper_d_c(0.02))
    for start in (0.015, 0.026):
        gas = vent.VentilatedCavityGas()
        gas.initialize_for_sigma(start, 0.6, 120.0, 10.0)
        sigmas = [gas.cavitation_number(120.0, 10.0)]
        for _ in range(400):
            gas.advance(0.1, 72.125e-3, 0.6, 0.6, 120.0, 10.0, d_c)
            sigmas.append(gas.cavitation_number(120.0, 10.0))
        steps = [b - a for a, b in zip(sigmas, sigmas[1:])]
        assert all(s * (0.02 - start) >= -1e-15 for s in steps)
        assert sigmas[-1] == pytest.approx(0.02, abs=2e-4)


def test_vapour_option():
    # p_c = p_v and sigma = sigma_v = 2 (p_atm + rho g H - p_v) / (rho V^2); no gas.
    gas = vent.VentilatedCavityGas(ventilated=False)
    gas.initialize_for_sigma(0.01, 1.0, 120.0, 10.0)
    gas.advance(0.1, 0.07, 1.0, 1.0, 120.0, 10.0, 0.4)
    assert gas.gas_mass == 0.0
    assert gas.cavity_pressure == constants.VAPOUR_PRESSURE
    expected = 2.0 * (101325.0 + 1000.0 * 9.81 * 10.0 - 2340.0) / (1000.0 * 120.0 ** 2)
    assert gas.cavitation_number(120.0, 10.0) == pytest.approx(expected, rel=1e-12)


def test_state_round_trip_is_json_safe_and_replays_bit_identically():
    d_c = float(_paper_d_c(0.02))
    gas = vent.VentilatedCavityGas(polytropic_exponent=1.2)
    gas.initialize_for_sigma(0.018, 0.6, 120.0, 10.0)
    gas.advance(0.01, 0.08, 0.6, 0.6, 120.0, 10.0, d_c)
    state = json.loads(json.dumps(gas.get_state()))
    twin = vent.VentilatedCavityGas(polytropic_exponent=1.2)
    twin.set_state(state)
    for g in (gas, twin):
        for _ in range(10):
            g.advance(0.01, 0.08, 0.62, 0.62, 120.0, 10.0, d_c)
    assert twin.get_state() == gas.get_state()
    assert twin.cavity_pressure == gas.cavity_pressure


def test_more_supply_gives_smaller_sigma():
    gas = vent.VentilatedCavityGas()
    s1 = gas.equilibrium_sigma(0.05, 120.0, 10.0, _paper_d_c)
    s2 = gas.equilibrium_sigma(0.10, 120.0, 10.0, _paper_d_c)
    assert s2 < s1 < vent.vapour_cavitation_number(120.0, 10.0)


def test_twin_vortex_leakage_scaling_for_the_eq4_cavity():
    # Derived law Q = k g^2 W^2 / (2 pi sigma V^3 D_c^2) with the eq. (4) ellipsoid cavity
    # (W ~ D_c^2 L_c, D_c^2 ~ (1+sigma)/sigma, L_c ~ 1/sigma): Q ~ (1 + sigma) / sigma^4 exactly
    # (tolerance 1e-12). Qualitatively as [SO1951]: steep rise towards low sigma.
    def q(sigma):
        d_c = float(vent.steady_cavity_max_diameter(0.05, 0.8275, sigma))
        l_c = float(vent.steady_cavity_length(0.05, 0.8275, sigma))
        return vent.twin_vortex_leakage(9.0, vent.ellipsoid_cavity_volume(d_c, l_c), d_c, sigma, 1.0)
    s1, s2 = 0.03, 0.04
    assert q(s1) / q(s2) == pytest.approx((1 + s1) / (1 + s2) * (s2 / s1) ** 4, rel=1e-12)


def test_cavity_breathing_frequency_formula():
    """f = sqrt(n k L_c p_c / (rho W)) / (2 pi), k = 4 pi / A^2 = pi (A = 2): L_c = 2 m, W = 0.02 m^3,
    p_c = 1e5 Pa, rho = 1000 -> sqrt(pi * 1e4) / 2 pi = 28.209 Hz; n = 1.4 scales it by sqrt(1.4)."""
    from supercav_fmu.ventilation import cavity_breathing_frequency

    f = cavity_breathing_frequency(2.0, 0.02, 1.0e5, 1000.0)
    assert f == pytest.approx(math.sqrt(math.pi * 1.0e4) / (2.0 * math.pi), rel=1e-12)
    assert f == pytest.approx(28.209, abs=1e-3)
    assert cavity_breathing_frequency(2.0, 0.02, 1.0e5, 1000.0, 1.4) == pytest.approx(f * math.sqrt(1.4), rel=1e-12)
    with pytest.raises(ParameterError, match="free_volume"):
        cavity_breathing_frequency(2.0, 0.0, 1.0e5)


# ---- degenerate inputs: a collapsed cavity (review of 2026-12-12) ---------------------------------
# DECISION (ventilation.leakage_rate): D_c = 0 is a collapsed cavity and leaks nothing; the gas balance
# (gas in a free volume > 0) needs a cavity that has not collapsed, so there D_c = 0 is an error.
_TANK = dict(speed=9.0, depth=0.15, supply=6.8e-3, max_diameter=0.2, cavity_volume=0.01)


def test_collapsed_cavity_leaks_nothing_by_either_law():
    # D_c = 0 (and W_c = 0 for the twin-vortex law, whose volume goes with D_c^2): Q_out = 0 exactly,
    # the re-entrant jet's own value (S_c = 0) and the limit of W_c^2 / D_c^2 for a shrinking cavity.
    # Before the review the twin-vortex law raised for D_c = 0 even with W_c = 0.
    for law in ("re-entrant-jet", "twin-vortex"):
        q = vent.leakage_rate(law, speed=9.0, sigma=0.03, vapour_sigma=0.05, max_diameter=0.0, cavity_volume=0.0,
                              leakage_constant=1.0)
        assert q == 0.0


def test_twin_vortex_volume_without_diameter_is_an_error():
    # D_c = 0 with W_c > 0 is no cavity; the law's kernel gives an infinite leakage.
    with pytest.raises(ParameterError, match=r"^leakage_rate: max_diameter = 0.0 is outside the valid range"):
        vent.leakage_rate("twin-vortex", speed=9.0, sigma=0.03, vapour_sigma=0.05, max_diameter=0.0,
                          cavity_volume=0.01, leakage_constant=1.0)


@pytest.mark.parametrize("name, value", [("max_diameter", -0.3), ("max_diameter", math.nan),
                                         ("cavity_volume", -1.0), ("speed", math.nan), ("vapour_sigma", math.nan)])
@pytest.mark.parametrize("law", vent.LEAKAGE_LAWS)
def test_leakage_rate_checks_its_own_arguments(law, name, value):
    # Before the review a negative D_c gave the re-entrant leakage of |D_c| (S_c = pi D_c^2 / 4), the law
    # "none" returned 0 for any input, a nan vapour_sigma passed the twin-vortex law, and the errors named
    # the inner law's arguments (mid_section_area, vortex_spacing), not those the caller passed.
    arguments = dict(speed=120.0, sigma=0.02, vapour_sigma=0.027, max_diameter=0.3, cavity_volume=0.3,
                     leakage_constant=0.01)
    arguments[name] = value
    with pytest.raises(ParameterError, match=rf"^leakage_rate: {name} = "):
        vent.leakage_rate(law, **arguments)


@pytest.mark.parametrize("law", ["re-entrant-jet", "twin-vortex"])
@pytest.mark.parametrize("max_diameter", [0.0, -0.2, math.nan, lambda sigma: 0.0])
def test_equilibrium_of_a_collapsed_cavity_names_the_diameter(law, max_diameter):
    # A collapsed cavity leaks nothing, so no supply is balanced: the error names max_diameter (before the
    # review: "supply_rate ... outside the valid range" for 0, the equilibrium of |D_c| for a negative
    # D_c, vortex_spacing of twin_vortex_leakage for the twin-vortex law).
    gas = vent.VentilatedCavityGas(leakage_law=law)
    with pytest.raises(ParameterError, match=r"^VentilatedCavityGas.equilibrium_sigma: max_diameter(\(.*\))? = "):
        gas.equilibrium_sigma(_TANK["supply"], _TANK["speed"], _TANK["depth"], max_diameter, _TANK["cavity_volume"])
    # and initialize_for_supply names itself, not equilibrium_sigma, which it calls (the error policy; the
    # pattern here was "max_diameter" alone, and the message named equilibrium_sigma until 2026-12-12)
    with pytest.raises(ParameterError, match=r"^VentilatedCavityGas.initialize_for_supply: max_diameter(\(.*\))? = "):
        gas.initialize_for_supply(_TANK["supply"], 0.009, _TANK["speed"], _TANK["depth"], max_diameter,
                                  _TANK["cavity_volume"])


@pytest.mark.parametrize("cavity_volume", [None, 0.0, math.nan, lambda sigma: 0.0])
def test_twin_vortex_equilibrium_needs_a_cavity_volume(cavity_volume):
    # W_c = 0 (or none given) gives no twin-vortex leakage: before the review the error blamed supply_rate.
    gas = vent.VentilatedCavityGas(leakage_law="twin-vortex")
    with pytest.raises(ParameterError, match=r"^VentilatedCavityGas.equilibrium_sigma: cavity_volume(\(.*\))? = "):
        gas.equilibrium_sigma(_TANK["supply"], _TANK["speed"], _TANK["depth"], _TANK["max_diameter"], cavity_volume)


@pytest.mark.parametrize("law", ["re-entrant-jet", "twin-vortex"])
def test_advance_of_a_collapsed_cavity_is_an_error_and_keeps_the_gas(law):
    # The gas fills a free volume > 0, so its cavity has not collapsed: D_c = 0 is an error, and the
    # state is untouched. Before the review the twin-vortex law's infinite leakage emptied the cavity
    # in one 1 ms step (gas mass 0, p_c = p_v) and the re-entrant jet silently stopped leaking.
    gas = vent.VentilatedCavityGas(leakage_law=law, supply_pressure=constants.ATMOSPHERIC_PRESSURE)
    gas.initialize_for_supply(_TANK["supply"], 0.009, _TANK["speed"], _TANK["depth"], _TANK["max_diameter"],
                              _TANK["cavity_volume"])
    before = gas.get_state()
    for method in ("advance", "derivative", "mass_rates"):
        with pytest.raises(ParameterError, match=rf"^VentilatedCavityGas.{method}: max_diameter = 0.0 is outside"):
            if method == "advance":
                gas.advance(1e-3, _TANK["supply"], _TANK["cavity_volume"], 0.009, _TANK["speed"], _TANK["depth"], 0.0)
            elif method == "derivative":
                gas.derivative(_TANK["supply"], _TANK["cavity_volume"], 0.009, _TANK["speed"], _TANK["depth"], 0.0)
            else:
                gas.mass_rates(gas.gas_mass, _TANK["supply"], _TANK["cavity_volume"], 0.009, _TANK["speed"],
                               _TANK["depth"], 0.0)
    assert gas.get_state() == before


def test_twin_vortex_advance_needs_a_cavity_volume():
    # W_c = 0 under the twin-vortex law: no leakage while gas fills 0.009 m^3 (before the review the
    # step raised "supply_rate ... the gas pressure would exceed the ambient pressure").
    gas = vent.VentilatedCavityGas(leakage_law="twin-vortex", supply_pressure=constants.ATMOSPHERIC_PRESSURE)
    gas.initialize_for_supply(_TANK["supply"], 0.009, _TANK["speed"], _TANK["depth"], _TANK["max_diameter"],
                              _TANK["cavity_volume"])
    with pytest.raises(ParameterError, match=r"^VentilatedCavityGas.advance: cavity_volume = 0.0 is outside the "
                                             r"valid range \(0, inf\] m\^3"):
        gas.advance(1e-3, _TANK["supply"], 0.0, 0.009, _TANK["speed"], _TANK["depth"], _TANK["max_diameter"])


def test_mass_rates_checks_the_gas_mass():
    # mass_rates had no checks: a nan D_c gave a nan leakage.
    gas = vent.VentilatedCavityGas()
    with pytest.raises(ParameterError, match=r"^VentilatedCavityGas.mass_rates: gas_mass = nan is not finite"):
        gas.mass_rates(math.nan, 0.07, 0.6, 0.6, 120.0, 10.0, 0.4)


@pytest.mark.parametrize("depth, text", [(-5.0, "is outside the valid range [0, inf] m"), (math.nan, "is not finite")])
def test_cavitation_number_rejects_a_depth_above_the_surface(depth, text):
    # Before the review: depth -5 m gave sigma = -0.00044 and nan gave nan, silently.
    gas = vent.VentilatedCavityGas()
    gas.initialize_for_sigma(0.02, 0.6, 120.0, 10.0)
    with pytest.raises(ParameterError, match=r"^VentilatedCavityGas.cavitation_number: depth = "):
        gas.cavitation_number(120.0, depth)
    with pytest.raises(ParameterError) as info:
        gas.cavitation_number(120.0, depth)
    assert text in str(info.value)


@pytest.mark.parametrize("gravity", [0.0, math.nan])
def test_froude_number_checks_gravity(gravity):
    # Before the review: gravity 0 raised a bare ZeroDivisionError, nan returned nan.
    with pytest.raises(ParameterError, match=r"^froude_number: gravity = "):
        vent.froude_number(9.0, 0.05, gravity)


def test_cavity_pressure_from_gas_names_its_argument():
    # The argument is gas_pressure_value; the message said gas_pressure (review of 2026-12-12).
    with pytest.raises(ParameterError, match=r"^cavity_pressure_from_gas: gas_pressure_value = -1.0 is outside"):
        vent.cavity_pressure_from_gas(-1.0)


def test_the_gas_above_ambient_message_names_both_causes():
    """A docs review of 2026-12-14: the stop of a pulsating tank cavity read 'supply_rate = 0.0068 is outside the valid
    range', though the supply was the tank's printed 6.8 l/s ([P] section 2) and the cavity's breathing swing had
    taken p_c above ambient. The message names sigma <= 0, the depth, the supply and both causes."""
    from supercav_fmu import ventilation

    with pytest.raises(ParameterError) as raised:
        ventilation.VentilatedCavityGas.raise_for_status(ventilation._GAS_TOO_MUCH, 1e-3, 0.15, 0.0068,
                                                         "VentilatedCavityGas.advance")
    text = str(raised.value)
    assert "sigma <= 0" in text and "0.15 m" in text and "supply_rate = 0.0068 m^3/s" in text
    assert "breathing mode" in text and "is outside the valid range" not in text
