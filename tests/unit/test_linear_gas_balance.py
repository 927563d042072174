"""The rig linearisation with the model's gas balance (``gas = "balance"``, docs/linearisation.md section 6).

References: the closed forms of ``supercav_fmu.cavity_breathing`` (derived there from the section law and the
gas balance) and the time loop with its own gas balance (``cavity_pressure_mode`` 0). Tolerances stated
before the measurement (2026-12-12): memory line 1e-6 relative at the breathing frequency (tightened to 1e-9
after the review measured 4e-11, see LINE_TOLERANCE); gas block alone
1e-6 relative against ``breathing_eigenvalue``; coupled breathing pole 1 % in frequency, 0.5 1/s in growth
rate; time loop 2 % of the pitch peak over 0.1 s, 10 % over 0.25 s (the existing rig checks' tolerances).
"""

import math

import numpy as np
import pytest

from supercav_fmu import cavity_breathing as cb
from supercav_fmu.cavity_steady import SECTION_EXPANSION_CONSTANT as K
from validation import linear, memory_line

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = pytest.mark.earlier_rig

T, TAU, V, RHO = 0.275, 0.14, 8.5, 1000.0
POINTS = (7.2 + 164.7j, 0.5j, 20.0 + 20.0j, -5.0 + 300.0j)


@pytest.fixture(scope="module")
def line():
    return memory_line.MemoryLine(memory_line.cell_nodes((TAU, T), 406.0), memory_line.DEFAULT_CELL_ORDER)


#: Relative tolerance of the memory line per point: 1e-9 up to the breathing frequency (measured 4e-11 there
#: at the default cells, 2026-12-12, by the review; tightened from 1e-6 after that measurement), 1e-6 at
#: 300 rad/s, nearer the line's design limit (406 rad/s here; measured about 1e-7).
LINE_TOLERANCE = {POINTS[0]: 1e-9, POINTS[1]: 1e-9, POINTS[2]: 1e-9, POINTS[3]: 1e-6}


@pytest.mark.parametrize("s", POINTS)
def test_memory_line_against_closed_forms(line, s):
    """E(tau, s), G(s) and exp(-s tau) of the line against cavity_breathing's closed forms
    (:data:`LINE_TOLERANCE`)."""
    tolerance = LINE_TOLERANCE[s]
    e = K / RHO * line.response(line.convolution(memory_line.section_weight, TAU), s)
    assert e == pytest.approx(cb.section_area_response(TAU, s, RHO), rel=tolerance)
    g = K * V / RHO * line.response(line.convolution(memory_line.volume_weight(T), T), s)
    assert g == pytest.approx(cb.section_volume_response(s, T, V, RHO), rel=tolerance)
    row, direct = line.delayed(TAU)
    assert line.response(row, s, direct) == pytest.approx(np.exp(-s * TAU), rel=tolerance)


def test_birth_depth_kernel(line):
    """integral_0^T a^2/2 exp(-s a) da (closed form, derived in linear.gas_balance_system) to 1e-6."""
    s = 7.2 + 164.7j
    exact = 1.0 / s ** 3 - np.exp(-s * T) * (T * T / (2.0 * s) + T / s ** 2 + 1.0 / s ** 3)
    assert line.response(line.convolution(memory_line.birth_depth_weight, T), s) == pytest.approx(exact, rel=1e-6)


def test_line_has_no_integrator_modes(line):
    """The exact division of the moments leaves no spurious s = 0 modes: every line pole is damped."""
    assert np.max(np.linalg.eigvals(line.A).real) < -1.0


@pytest.fixture(scope="module")
def upper_trim():
    return linear.rig_trim_point(8.5, 40.0, "upper")


def test_gas_block_alone_is_the_breathing_equation(upper_trim):
    """The gas block without the pitch: its least stable pole is breathing_eigenvalue of the same case (1e-6)."""
    case = linear.rig_breathing_case(upper_trim)
    reference = cb.breathing_eigenvalue(case)
    poles = np.linalg.eigvals(linear.gas_balance_system(upper_trim, case).A)
    nearest = poles[np.argmin(np.abs(poles - reference))]
    assert nearest == pytest.approx(reference, rel=1e-6)
    # rig-runs section 12: 26.21 Hz, +7.20 1/s with k_tv 0.0971; 24.41 Hz, +6.79 1/s with the consistent fit (s. 26)
    assert abs(reference.imag / (2 * math.pi) - 24.41) < 0.01 and abs(reference.real - 6.79) < 0.01


def test_gas_block_real_pole_is_the_gas_relaxation_root(upper_trim):
    """The gas block's real pole nearest 0 is cavity_breathing.gas_relaxation_root of the same case (the
    gas content's relaxation, docs/rig-runs.md section 12): tolerance 1e-6 relative (measured 2e-11,
    2026-12-12), and -0.2997 1/s (re-measured 2026-12-13 with the consistent twin-vortex fit, docs/rig-runs.md
    section 26; -0.3444 1/s with k_tv 0.0971)."""
    case = linear.rig_breathing_case(upper_trim)
    poles = np.linalg.eigvals(linear.gas_balance_system(upper_trim, case).A)
    real = poles[np.abs(poles.imag) < 1e-9].real
    pole = real[np.argmin(np.abs(real))]
    assert pole == pytest.approx(cb.gas_relaxation_root(case), rel=1e-6)
    assert pole == pytest.approx(-0.2997, abs=1e-4)


def test_coupled_breathing_pole(upper_trim):
    """With the pitch coupled, the breathing pole stays within 1 % / 0.5 1/s of breathing_eigenvalue."""
    reference = cb.breathing_eigenvalue(linear.rig_breathing_case(upper_trim))
    poles = linear.rig_analyse(upper_trim, linear.DEFAULT_PADE_ORDER, "balance").poles
    pole = poles[np.argmin(np.abs(poles - reference))]
    assert abs(pole.imag / reference.imag - 1.0) < 0.01
    assert abs(pole.real - reference.real) < 0.5


def _errors(frame):
    out = []
    for window in (0.1, 0.25):
        rows = frame[frame["time [s]"] <= window + 1e-9]
        nl, li = rows["nonlinear pitch [rad]"].to_numpy(), rows["linear pitch [rad]"].to_numpy()
        out.append(np.max(np.abs(nl - li)) / np.max(np.abs(nl)))
    return out


def test_birth_pressure_outputs(upper_trim):
    """The gas block's birth-pressure outputs are dp_c delayed by tau and its rate, exp(-s tau) and
    s exp(-s tau) times dp_c, to 1e-6 (measured <= 2.4e-8, 2026-12-12)."""
    gas = linear.gas_balance_system(upper_trim, linear.rig_breathing_case(upper_trim))
    names = list(linear.GAS_INPUTS)
    tau = upper_trim.transit_time
    for s in POINTS[:3]:
        h = gas.C @ np.linalg.solve(s * np.eye(gas.nstates) - gas.A, gas.B) + gas.D
        p_c = h[names.index("cavity_pressure_perturbation"), 0]
        delayed = p_c * np.exp(-s * tau)
        assert h[names.index("birth_pressure_perturbation"), 0] == pytest.approx(delayed, rel=1e-6)
        assert h[names.index("birth_pressure_rate_perturbation"), 0] == pytest.approx(s * delayed, rel=1e-6)


def test_birth_sigma_in_the_gravity_offset(upper_trim):
    """The birth-pressure inputs move each section's sigma by -dp_c(t - a) / q (Taylor about tau) and its
    eq. (10) offset by (g / 3 V^2) d sigma; eq. (9)'s stay at the current sigma (quasi-steady axis)."""
    from supercav_fmu.cavity_unsteady import FIELD_NAMES

    core = linear.RigLinearisation(upper_trim, gas="balance")
    point = core._point()

    def block(gas_inputs):
        core.evaluate(point["states"], point["inputs"], point["delayed"], gas_inputs)
        cavity = core._cavity
        return cavity.time, cavity._sections[:, cavity._start:cavity._end].copy()

    _, base = block(None)
    time, moved = block([0.0, 0.0, 0.0, 10.0, 2000.0])
    field = FIELD_NAMES.index
    age = time - base[field("birth_time")]
    speed = base[field("speed")]
    d_sigma = -(10.0 - (age - upper_trim.transit_time) * 2000.0) / (0.5 * RHO * speed ** 2)
    assert np.allclose(moved[field("sigma")] - base[field("sigma")], d_sigma, rtol=1e-9, atol=1e-15)
    gravity = float(upper_trim.dynamics.water.gravity)
    assert np.allclose(moved[field("offset2_y")] - base[field("offset2_y")], gravity / (3 * speed ** 2) * d_sigma,
                       rtol=1e-6, atol=1e-15)
    assert np.array_equal(moved[field("offset0_y")], base[field("offset0_y")])
    assert np.array_equal(moved[field("offset1_y")], base[field("offset1_y")])


def test_time_loop_upper_wall():
    """8.5 m/s, 40 deg, upper wall: measured 0.37 % / 4.14 % (tolerances 2 % / 10 %), 1 ms step, ~2 s
    (0.37 % / 4.16 % before the birth sigma of the eq. (10) offset was linearised, 2026-12-12)."""
    short, long = _errors(linear.rig_perturbation_response(8.5, 40.0, 0.01, 0.25, gas="balance"))
    assert short < 0.02 and long < 0.10


def test_time_loop_lower_wall():
    """8.5 m/s, 40 deg, delta_z +7.5 deg, lower wall, at a 0.5 ms step: 1.10 % / 3.17 % (tolerances 2 % / 10 %, stated
    beforehand for the rig's 1 ms), measured 2026-12-13 with the consistent twin-vortex fit (docs/rig-runs.md section
    26). At the rig's 1 ms the short window's error is 1.98 % (2.15 % with k_tv 0.0971, when this was a strict xfail:
    1.14 % at 0.5 ms, 0.76 % at 0.25 ms), mostly the time loop's O(h) step error, which the p_c-frozen linearisation
    shows the same way (2.01 / 1.01 / 0.91 % at 1 / 0.5 / 0.25 ms). So the comparison of the linear model is made at
    0.5 ms, where the step error no longer decides it (a review of 2026-12-13: at 1 ms it passed by 1 %); the
    tolerances are unchanged."""
    short, long = _errors(linear.rig_perturbation_response(8.5, 40.0, 0.01, 0.25, gas="balance",
                                                           contact="lower", delta_z_deg=7.5, internal_step=5e-4))
    assert short < 0.02 and long < 0.10


@pytest.mark.parametrize("s", POINTS)
def test_exact_gas_balance_response_against_its_realisation(upper_trim, s):
    """linear.gas_balance_response (the gas balance with exact kernels, no memory line) against the frequency
    response of gas_balance_system (memory lines of Pade cells), every output of GAS_INPUTS per unit cavitator
    height: 1e-6 relative (measured <= 1.5e-7, 2026-12-12; the line's own error, LINE_TOLERANCE, amplified
    near the breathing root where the denominator vanishes). Its denominator times p_g / W is
    cavity_breathing.characteristic_function (closed form, derived there): 1e-9 (measured 2e-12)."""
    case = linear.rig_breathing_case(upper_trim)
    gas = linear.gas_balance_system(upper_trim, case)
    realised = (gas.C @ np.linalg.solve(s * np.eye(gas.nstates) - gas.A, gas.B) + gas.D)[:, 0]
    exact = linear.gas_balance_response(upper_trim, case, s)
    assert exact.outputs * exact.numerator / exact.denominator == pytest.approx(realised, rel=1e-6)
    assert exact.denominator * case.gas_pressure / case.free_volume == pytest.approx(
        cb.characteristic_function(s, case), rel=1e-9)


def test_exact_gas_balance_response_derivatives(upper_trim):
    """The s-derivatives of gas_balance_response (Newton's dM/ds) against central differences, h = 1e-5 1/s,
    at s on both sides of the moments' series limit |s a| = 1: 1e-6 relative (truncation ~ h^2); the absolute
    1e-18 only lets through the derivative of the first output, identically 0 (its output is the constant 1).
    (The absolute 1e-12 of before was 7e-6 of the smallest derivative, 1.4e-7, and 4.5e-7 of d_denominator.)"""
    case = linear.rig_breathing_case(upper_trim)
    for s in (2.0 + 1.0j, 7.2 + 164.7j):
        h = 1e-5
        plus, minus = (linear.gas_balance_response(upper_trim, case, s + d) for d in (h, -h))
        exact = linear.gas_balance_response(upper_trim, case, s)
        for name in ("outputs", "numerator", "denominator"):
            difference = (np.asarray(getattr(plus, name)) - np.asarray(getattr(minus, name))) / (2 * h)
            assert np.asarray(getattr(exact, f"d_{name}")) == pytest.approx(difference, rel=1e-6, abs=1e-18), name


@pytest.mark.parametrize("z", [1.0, 1j, -1.0, complex(math.cos(0.7), math.sin(0.7)), 0.999])
def test_age_moments_series_and_recursion_agree(monkeypatch, z):
    """The two branches of linear.age_moments at the same s on their border |s a| = 1 (and just inside it),
    each forced through linear.AGE_MOMENT_SERIES_LIMIT: 1e-12 relative (reference: the other branch;
    measured <= 4e-14, 2026-12-12). (Compared before at s a = 1 -/+ 1e-9, where the moments themselves
    differ by 1.6e-9, so the 1e-8 it asserted measured the step in s, not the branches.)"""
    a = 0.275
    monkeypatch.setattr(linear, "AGE_MOMENT_SERIES_LIMIT", math.inf)
    series = linear.age_moments(z / a, a)
    monkeypatch.setattr(linear, "AGE_MOMENT_SERIES_LIMIT", 0.0)
    recursion = linear.age_moments(z / a, a)
    assert series == pytest.approx(recursion, rel=1e-12)


def test_age_moments_section_response():
    """The closed form of the section response, cavity_breathing.section_area_response = (k / rho) I_1, at the
    breathing root's s (recursion branch): 1e-12 relative (reference: that closed form)."""
    s = 7.2 + 164.7j
    assert K / RHO * linear.age_moments(s, TAU)[1] == pytest.approx(cb.section_area_response(TAU, s, RHO), rel=1e-12)


def test_balance_modes_are_exact_roots_and_include_the_breathing_ladder(upper_trim):
    """With the gas balance the rig's modes (RigAnalysis.roots, Newton on det M = 0 of rig_characteristic_matrix,
    the gas states reduced exactly to dp_c) make M singular (sigma_min / sigma_max <= 1e-10; measured <= 5e-12,
    2026-12-12), and include the breathing mode at |s| tau = 23 (left out by |s| tau <= 6 before): within 1 %
    in frequency and 0.5 1/s in growth rate of cavity_breathing.breathing_eigenvalue (the uncoupled theory,
    +7.197 + 164.700j 1/s). The growing oscillatory modes are 9 pairs (regression count, measured 2026-12-12;
    tolerance: exact): 8 beside the growing roots of the uncoupled breathing ladder at 79-228 rad/s
    (cavity_breathing.breathing_eigenvalues) and +1.086 +/- 33.617j beside its lowest, +0.149 + 32.627j; its
    56 rad/s root is damped when coupled (-0.639 +/- 55.604j)."""
    result = linear.rig_analyse(upper_trim, linear.DEFAULT_PADE_ORDER, "balance")
    for root in result.roots:
        values = np.linalg.svd(linear.rig_characteristic_matrix(result, root)[0], compute_uv=False)
        assert values[-1] / values[0] <= 1e-10, root
    reference = cb.breathing_eigenvalue(result.gas_case)
    breathing = result.roots[np.argmin(np.abs(result.roots - reference))]
    assert abs(breathing) * upper_trim.transit_time > 20.0
    assert abs(breathing.imag / reference.imag - 1.0) < 0.01 and abs(breathing.real - reference.real) < 0.5
    growing = result.roots[(result.roots.real > 0.0) & (result.roots.imag > 0.0)]
    assert growing.size == 9
    assert not result.stable
