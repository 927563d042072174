"""Unit tests of supercav_fmu.cavity_breathing (linear stability of the breathing mode).

Reference values are limits derived in the module docstring (no paper numbers): the lumped frequency
of ventilation.cavity_breathing_frequency, the lumped damping by a pressure-dependent leakage, the
closed-form kernels against numerical quadrature, the leakage derivatives against finite differences
of the model's own laws, the neutral point Omega_1 = pi sqrt(2) of the no-leakage mode, and the
small-leakage limit of the real root (the gas relaxation). The documented cases' real roots and
breathing modes are pinned to this computation and to docs/rig-runs.md section 12.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from supercav_fmu import cavity_breathing as cb
from supercav_fmu.cavity_steady import SECTION_EXPANSION_CONSTANT, max_diameter_kernel
from supercav_fmu.checks import ParameterError
from supercav_fmu.ventilation import (PARYSHEV_SELF_OSCILLATION_RATIO, cavity_breathing_frequency,
                                      reentrant_jet_leakage, twin_vortex_leakage)

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = pytest.mark.earlier_rig

#: A rig-like case (the upper-wall trim's numbers at t = 0, rounded).
RIG_LIKE = cb.BreathingCase(lifetime=0.275, speed=8.5, free_volume=0.0279, gas_pressure=1.004e5)


def _complex_quad(function, low, high):
    real = quad(lambda a: function(a).real, low, high, limit=400, epsabs=0.0, epsrel=1e-11)[0]
    imag = quad(lambda a: function(a).imag, low, high, limit=400, epsabs=0.0, epsrel=1e-11)[0]
    return complex(real, imag)


def test_lumped_limit_is_the_lumped_frequency_with_zero_damping():
    """Reference: ventilation.cavity_breathing_frequency(L = V T, W, p_c = p_g) (the lumped law
    dW'' = k L dp_c / rho without memory, leakage and vapour). Tolerance 1e-9 relative (round-off of
    the secant method)."""
    case = cb.BreathingCase(lifetime=0.275, speed=8.5, free_volume=0.0279, gas_pressure=1.004e5, memory=False)
    root = cb.breathing_eigenvalue(case, guess=1j * 100.0)
    expected = 2.0 * math.pi * cavity_breathing_frequency(case.cavity_length, case.free_volume, case.gas_pressure)
    assert root.imag == pytest.approx(expected, rel=1e-9)
    assert abs(root.real) <= 1e-9 * expected


def test_lumped_damping_by_pressure_leakage_and_destabilising_volume_leakage():
    """Reference: first-order perturbation of the lumped mode (derived in the module docstring),
    Re s = dQ/dW_c / 2 - p_g dQ/dp_c / (2 W). Small derivatives (rate 1e-3 of omega_0), tolerance
    1e-3 relative (the second-order term is (rate/omega_0)^2)."""
    omega_0 = cb.lumped_angular_frequency(RIG_LIKE)
    d_pressure = 2e-3 * omega_0 * RIG_LIKE.free_volume / RIG_LIKE.gas_pressure
    d_volume = 1e-3 * omega_0
    lumped = cb.BreathingCase(**{**RIG_LIKE.__dict__, "memory": False, "leakage_pressure_derivative": d_pressure,
                                 "leakage_volume_derivative": d_volume})
    root = cb.breathing_eigenvalue(lumped, guess=1j * omega_0)
    expected = 0.5 * d_volume - 0.5 * RIG_LIKE.gas_pressure * d_pressure / RIG_LIKE.free_volume
    assert expected < 0.0
    assert root.real == pytest.approx(expected, rel=1e-3)


@pytest.mark.parametrize("s", [3.0 + 160.0j, -5.0 + 20.0j, 0.03 + 0.01j, 0.0362 + 0.0j, 0.0364 + 0.0j])
def test_kernels_are_the_integrals_of_the_section_law(s):
    """Reference: numerical quadrature (scipy quad) of E(a, s) = exp(-s t) int_{t-a}^{t} (t - t')
    exp(s t') dt' and of G(s) = (k V / rho) int_0^T E(a, s) da; both sides of the series switch
    |s T| = 0.01 included. Tolerance 1e-8 relative."""
    age, lifetime, speed, rho = 0.2, 0.275, 8.5, 1000.0
    e_numeric = _complex_quad(lambda u: u * np.exp(-s * u), 0.0, age)
    assert cb.section_area_response(age, s, rho) == pytest.approx(SECTION_EXPANSION_CONSTANT * e_numeric / rho,
                                                                  rel=1e-8)
    g_numeric = speed * _complex_quad(lambda a: cb.section_area_response(a, s, rho), 0.0, lifetime)
    assert cb.section_volume_response(s, lifetime, speed, rho) == pytest.approx(g_numeric, rel=1e-8)


def test_memory_kernel_tends_to_the_lumped_kernel_for_a_growing_mode():
    """Reference: for Re(s) T >> 1 the exp(-sT) terms vanish and G -> k L / (rho s^2) (1 - 2 / (sT)).
    Tolerance 1e-9 relative at Re(s) T = 40."""
    s, lifetime, speed = 40.0 / 0.275 + 160.0j, 0.275, 8.5
    lumped = cb.section_volume_response(s, lifetime, speed, memory=False)
    assert cb.section_volume_response(s, lifetime, speed) == pytest.approx(lumped * (1.0 - 2.0 / (s * lifetime)),
                                                                           rel=1e-9)


def test_neutral_point_of_the_no_leakage_mode_and_paryshev_ratio():
    """Reference: the closed form Omega_1 = pi sqrt(2) (eigenvalue s T = 2 pi i there) and the ratio
    sigma_v / sigma = 1 + pi^2 / 6 = 2.645 of the eq. (7) cavity (derived in the module); Paryshev's
    ~2.6 (ventilation.PARYSHEV_SELF_OSCILLATION_RATIO, qualitative) within 3 %. The growth rate
    changes sign across Omega_1 (1 % either side). Tolerances 1e-9 (root), 3 % (Paryshev)."""
    omega_1 = cb.neutral_memory_parameter()
    assert cb.memory_growth_rate(omega_1, 6.3j) == pytest.approx(2j * math.pi, abs=1e-9)
    assert cb.memory_growth_rate(0.99 * omega_1, 6.3j).real < 0.0 < cb.memory_growth_rate(1.01 * omega_1, 6.3j).real
    assert cb.self_oscillation_ratio() == pytest.approx(1.0 + math.pi ** 2 / 6.0, rel=1e-12)
    assert cb.self_oscillation_ratio() == pytest.approx(PARYSHEV_SELF_OSCILLATION_RATIO, rel=0.03)
    assert cb.steady_memory_parameter(0.02, 0.02 * cb.self_oscillation_ratio()) == pytest.approx(omega_1, rel=1e-12)


def test_least_stable_eigenvalue_signs():
    """Reference: the no-leakage memory mode is damped below Omega_1 and grows above it (Omega = 2: the
    section 5 vehicle's order; Omega = 45: the tank rig's). Sign checks only."""
    assert cb.breathing_eigenvalue(cb.memory_case(2.0)).real < 0.0
    assert cb.breathing_eigenvalue(cb.memory_case(45.0)).real > 0.0


def test_twin_vortex_derivatives_are_those_of_the_model_law():
    """Reference: central finite differences of ventilation.twin_vortex_leakage with b = D_c(sigma) of
    eq. (4) (as simulation._after_rigid_step evaluates it), sigma = (p_inf - p_c) / q. Tolerance 1e-6."""
    speed, q, base, c_x0, constant = 8.5, 0.5 * 1000.0 * 8.5 ** 2, 0.05, 0.55, 1.3

    def leakage(sigma, volume):
        return twin_vortex_leakage(speed, volume, float(max_diameter_kernel(base, c_x0, sigma)), sigma, constant)

    sigma, volume, dp, dv = 0.02, 0.03, 1.0, 1e-6
    d_pressure, d_volume = cb.twin_vortex_derivatives(leakage(sigma, volume), sigma, volume, q)
    numeric_p = (leakage(sigma - dp / q, volume) - leakage(sigma + dp / q, volume)) / (2.0 * dp)
    numeric_v = (leakage(sigma, volume + dv) - leakage(sigma, volume - dv)) / (2.0 * dv)
    assert d_pressure == pytest.approx(numeric_p, rel=1e-6)
    assert d_volume == pytest.approx(numeric_v, rel=1e-6)


@pytest.mark.parametrize("follows", [False, True])
def test_twin_vortex_derivatives_with_the_cavity_own_spacing(follows):
    """Reference: central finite differences of ventilation.twin_vortex_leakage with the vortex spacing b held
    (or b^2 proportional to W_c), sigma = (p_inf - p_c) / q: dQ/dp_c = Q / (q sigma), (1 + sigma) / sigma times
    the model's D_c(sigma) value (docs/rig-runs.md section 22). Tolerance 1e-6."""
    speed, q, constant, sigma, volume, spacing = 8.5, 0.5 * 1000.0 * 8.5 ** 2, 1.3, 0.02, 0.03, 0.17

    def leakage(sigma_, volume_):
        b = spacing * math.sqrt(volume_ / volume) if follows else spacing
        return twin_vortex_leakage(speed, volume_, b, sigma_, constant)

    dp, dv = 0.05, 1e-6  # [Pa], [m^3]: the law's 1/sigma curves faster than D_c(sigma)'s 1/(1 + sigma)
    d_pressure, d_volume = cb.twin_vortex_derivatives_own_spacing(leakage(sigma, volume), sigma, volume, q, follows)
    assert d_pressure == pytest.approx((leakage(sigma - dp / q, volume) - leakage(sigma + dp / q, volume)) / (2 * dp),
                                       rel=1e-6)
    assert d_volume == pytest.approx((leakage(sigma, volume + dv) - leakage(sigma, volume - dv)) / (2 * dv), rel=1e-6)
    model_pressure, _ = cb.twin_vortex_derivatives(leakage(sigma, volume), sigma, volume, q)
    assert d_pressure / model_pressure == pytest.approx((1 + sigma) / sigma, rel=1e-12)


def test_reentrant_jet_derivative_is_that_of_the_model_law():
    """Reference: central finite difference of ventilation.reentrant_jet_leakage with S_c = pi D_c^2 / 4,
    D_c(sigma) of eq. (4). Tolerance 1e-6."""
    speed, q, base, c_x0, gamma, sigma_v = 120.0, 0.5 * 1000.0 * 120.0 ** 2, 0.07, 0.82, 0.0096, 0.0276

    def leakage(sigma):
        area = math.pi * float(max_diameter_kernel(base, c_x0, sigma)) ** 2 / 4.0
        return reentrant_jet_leakage(speed, area, sigma, sigma_v, gamma)

    sigma, dp = 0.02, 10.0
    d_pressure, d_volume = cb.reentrant_jet_derivatives(leakage(sigma), sigma, sigma_v, q)
    numeric = (leakage(sigma - dp / q) - leakage(sigma + dp / q)) / (2.0 * dp)
    assert d_pressure == pytest.approx(numeric, rel=1e-6)
    assert d_volume == 0.0


@pytest.mark.parametrize("leakage, sigma, refused", [
    (1e-3, 0.0, r"sigma = 0\.0 is outside the valid range \(0, inf\]"),
    (1e-3, -0.02, r"sigma = -0\.02 is outside the valid range \(0, inf\]"),
    (1e-3, -1.0, r"sigma = -1\.0 is outside the valid range \(0, inf\]"),
    # a negative leakage Q_out (the docstrings: Q >= 0 m^3/s): gave derivatives of the wrong sign, unchecked by
    # any test before the review of 2026-12-12
    (-1e-3, 0.02, r"leakage = -0\.001 is outside the valid range \[0, inf\] m\^3/s"),
])
@pytest.mark.parametrize("call, where", [
    (lambda leakage, sigma: cb.twin_vortex_derivatives(leakage, sigma, 0.03, 3.6e4), "twin_vortex_derivatives"),
    (lambda leakage, sigma: cb.reentrant_jet_derivatives(leakage, sigma, 0.0276, 7.2e6), "reentrant_jet_derivatives"),
])
def test_leakage_derivatives_refuse_a_cavity_pressure_at_or_above_the_ambient_one(call, where, leakage, sigma,
                                                                                    refused):
    """sigma <= 0 (p_c >= p_inf), where both leakage laws are undefined (ventilation.leakage_rate refuses it), and
    a negative leakage: ParameterError naming the function, the value and its range (checks.py's format). Before
    the review of 2026-12-12: ZeroDivisionError at sigma = 0 (re-entrant jet) and -1 (twin vortex), values between."""
    with pytest.raises(ParameterError, match=rf"^{where}: {refused}$"):
        call(leakage, sigma)


# --------------------------------------------------------------------------------------------------
# The real root: the gas content's relaxation (review of 2026-12-12)
# --------------------------------------------------------------------------------------------------
#: case -> (real root [1/s], breathing mode: frequency [Hz], growth rate [1/s]). Real roots: this
#: computation (gas_relaxation_root at the t = 0 states of validation.breathing, 0.25 ms, 2026-12-12);
#: the rig trim's is the linear gas block's real pole too (tests/unit/test_linear_gas_balance.py).
#: Breathing modes: the published docs/rig-runs.md section 12 numbers. The two rig cases re-measured 2026-12-13 with the
#: consistent twin-vortex fit (section 26); section 12's, with k_tv 0.0971: rig-trim (-0.344431, 26.21, 7.20),
#: rig-swing (-0.460886, 29.11, 7.29). The vehicle (re-entrant jet) does not use the constant.
DOCUMENTED_CASES = {"rig-trim": (-0.299714, 24.41, 6.78), "rig-swing": (-0.401044, 27.00, 6.73),
                    "vehicle": (-0.114836, 15.51, -22.40)}


def test_gas_relaxation_root_small_leakage_limit():
    """Reference: the first-order root s = -p_g (dQ/dW_c G(0) + dQ/dp_c) / (W / n + p_g G(0)),
    G(0) = k V T^3 / (6 rho) (derived in gas_relaxation_root's docstring), exact as the leakage
    derivatives tend to zero. Derivatives 1e-4 of the rig trim's (|s| T ~ 1e-5), tolerance 1e-4 relative."""
    case = cb.BreathingCase(**{**RIG_LIKE.__dict__, "leakage_pressure_derivative": 1.8e-11,
                               "leakage_volume_derivative": 3.4e-5})
    g_0 = SECTION_EXPANSION_CONSTANT * case.speed * case.lifetime ** 3 / (6.0 * case.density)
    expected = (-case.gas_pressure * (case.leakage_volume_derivative * g_0 + case.leakage_pressure_derivative)
                / (case.free_volume + case.gas_pressure * g_0))
    assert cb.gas_relaxation_root(case) == pytest.approx(expected, rel=1e-4)


def test_gas_relaxation_root_without_leakage_is_zero():
    """Reference: with no leakage derivatives F(s) = s (W / n + p_g G(s)) / W, whose only real root is
    s = 0 (documented: 0.0 returned, exactly)."""
    assert cb.gas_relaxation_root(RIG_LIKE) == 0.0
    assert cb.characteristic_function(0.0, RIG_LIKE) == 0.0


def test_gas_relaxation_root_error_names_case_and_interval():
    """A leakage falling with p_c (dQ/dp_c < 0) gives F(0) < 0: no root on the searched negative axis,
    ParameterError naming the function, the interval (-100 / T .. -1e-12 / T) and the case."""
    case = cb.BreathingCase(**{**RIG_LIKE.__dict__, "leakage_pressure_derivative": -1e-6})
    with pytest.raises(ParameterError, match=r"gas_relaxation_root: .*\[-363\.636, -3\.63636e-12\] 1/s.*"
                                                r"BreathingCase\(lifetime=0\.275"):
        cb.gas_relaxation_root(case)


@pytest.fixture(scope="module")
def documented_cases():
    from validation import breathing

    return {name: breathing.breathing_case(breathing.build_simulation(name, 2.5e-4)) for name in DOCUMENTED_CASES}


@pytest.mark.parametrize("name", list(DOCUMENTED_CASES))
def test_documented_real_root_and_breathing_mode(documented_cases, name):
    """The real root of each documented case (DOCUMENTED_CASES, tolerance 1e-4 relative: 6 digits, and
    the t = 0 state's step dependence, 2e-5 between 0.5 and 0.25 ms for the vehicle) is a zero of F and
    the only real one the search reports; breathing_eigenvalue() is oscillatory (Im s > 0) with the
    published frequency and growth rate (0.01 Hz, 0.01 1/s: the published digits), and so is every entry
    of breathing_eigenvalues. The breathing mode is the least stable root at the rig, the real root at
    the vehicle (docs/rig-runs.md section 12)."""
    case = documented_cases[name]
    real, frequency, rate = DOCUMENTED_CASES[name]
    root = cb.gas_relaxation_root(case)
    assert root == pytest.approx(real, rel=1e-4)
    assert abs(cb.characteristic_function(root, case)) < 1e-9
    mode = cb.breathing_eigenvalue(case)
    assert mode.imag > 0.0
    assert abs(mode.imag / (2.0 * math.pi) - frequency) < 0.01 and abs(mode.real - rate) < 0.01
    assert all(r.imag > 0.0 for r in cb.breathing_eigenvalues(case))
    assert (root > mode.real) == (name == "vehicle")


@pytest.mark.parametrize("s", [complex(-2.0, 25.0), complex(0.5, 60.0)])
def test_characteristic_function_length_term_is_the_body_area_times_the_closure_shift(s):
    """The cavity-length term of F(s) (module docstring, "Cavity length"; derived there, no paper number).

    While the cavity closes on the body, dW = dW_c - A_body dL_c with dL_c = V dS(T) / |dS/dt(T)| and
    dS(T) = (k P / rho) E(T, s), E(T, s) = (1 - exp(-sT)) / s^2 - T exp(-sT) / s (the double integral of
    the section law d2 dS/dt2 = k dp_c / rho from zero at birth). So F with A_body > 0 differs from F with
    A_body = 0 by exactly -p_g s A_body V (k / rho) E(T, s) / (|dS/dt(T)| W); E is written out here by hand
    (not taken from ``section_area_response``). Tolerance: relative 1e-9 of the difference (round-off).
    Guards the body-area correction G_W = G - A_body V G_T / |dS/dt|: replacing G_W by G passed every unit
    and acceptance test of the breathing mode (mutation audit 2026-12-13).
    """
    body_area, area_rate = 0.0227, 0.35
    without = cb.BreathingCase(**{**RIG_LIKE.__dict__, "leakage_volume_derivative": 0.8})
    with_body = cb.BreathingCase(**{**without.__dict__, "body_area_at_closure": body_area,
                                    "closure_area_rate": area_rate})
    t = RIG_LIKE.lifetime
    e = (1.0 - np.exp(-s * t)) / s ** 2 - t * np.exp(-s * t) / s
    expected = (-RIG_LIKE.gas_pressure * s * body_area * RIG_LIKE.speed * SECTION_EXPANSION_CONSTANT / RIG_LIKE.density
                * e / (area_rate * RIG_LIKE.free_volume))
    difference = cb.characteristic_function(s, with_body) - cb.characteristic_function(s, without)
    assert abs(difference - expected) <= 1e-9 * abs(expected)
    assert abs(expected) > 1e-3 * abs(cb.characteristic_function(s, without))  # the term is not negligible here
