"""Unit tests of supercav_fmu.cavity_breathing (linear stability of the breathing mode).

Reference values are limits derived in the module docstring (no paper numbers): the lumped frequency
of ventilation.cavity_breathing_frequency, the lumped damping by a pressure-dependent leakage, the
closed-form kernels against numerical quadrature, the leakage derivatives against finite differences
of the model's own laws, and the neutral point Omega_1 = pi sqrt(2) of the no-leakage mode.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from supercav_fmu import cavity_breathing as cb
from supercav_fmu.cavity_steady import SECTION_EXPANSION_CONSTANT, max_diameter_kernel
from supercav_fmu.ventilation import (PARYSHEV_SELF_OSCILLATION_RATIO, cavity_breathing_frequency,
                                      reentrant_jet_leakage, twin_vortex_leakage)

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
