"""The section 5 vehicle linearised with the model's gas balance (``gas = "balance"``, docs/linearisation.md
section 8).

| verifies | reference | source | tolerance |
|---|---|---|---|
| dQ/dp_inf of the re-entrant jet at constant p_c | central difference of ``ventilation.leakage_rate`` | the leakage law | 1e-6 relative |
| the vehicle's breathing case carries that derivative | ``reentrant_jet_ambient_derivative`` of its own state | ``validation.breathing`` | exact |
| exact gas transfer (no memory line) = its realisation | ``gas_balance_system`` frequency response | the memory lines | 1e-6 relative |
| gas-input Jacobian | itself with halved steps | central differences | 1e-3 of each column's largest entry |
| gas block alone: breathing mode and gas relaxation | ``breathing_eigenvalue``, ``gas_relaxation_root`` | ``cavity_breathing`` closed forms | 1e-6 relative |
| depth modes are roots of the exact 5 x 5 characteristic matrix | sigma_min / sigma_max of M | ``gas_balance_matrix`` (no Pade) | 1e-10; Pade pole within 1e-6 of the root |
| argument principle counts the confirmed growing roots | confirmed roots | ``root_count`` | exact (40 deg: 3 open, 0 closed) |
| linear = nonlinear over 0.1 s from a pitch-rate seed (mode 0, the plain model) | difference of two ``Simulation`` runs | the model | 2 % height, 10 % pitch |
| depth-mode share of a response (free and forced) | eigenvector projection of a 2 x 2 system | linear algebra | 1e-12 |
| the start's excess gas supply | the gas model's own mass rates | ``ventilation`` | 1e-9 relative |
| bad input named (also by `supercav margins --gas balance`: exit 2) | | | ParameterError |

Tolerances stated before the measurement (2026-12-13); the time loop's are those of the p_c-frozen vehicle
check (tests/acceptance/test_linear_stability.py), measured 0.31 % / 2.17 % with the gas balance.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from supercav_fmu import cavity_breathing as cb
from supercav_fmu.checks import ParameterError
from supercav_fmu.ventilation import leakage_rate
from validation import linear


@pytest.fixture(scope="module")
def trim():
    return linear.trim_point(40.0)


@pytest.fixture(scope="module")
def result(trim):
    return linear.analyse(trim, gas="balance")


def test_reentrant_jet_ambient_derivative_against_the_law():
    """dQ/dp_inf at constant p_c: sigma and sigma_v both move by dp_inf / q (and D_c with sigma, eq. 4)."""
    q, speed, gamma = 7.2e6, 120.0, 0.01
    sigma, sigma_v = 0.02, 0.0274

    def flow(shift):
        s, s_v = sigma + shift / q, sigma_v + shift / q
        diameter = math.sqrt((1.0 + s) / s)  # D_c^2 ~ (1 + sigma) / sigma, eq. (4), a common factor
        return leakage_rate("re-entrant-jet", speed=speed, sigma=s, vapour_sigma=s_v, max_diameter=diameter,
                            cavity_volume=1.0, leakage_constant=gamma, gravity=9.81)

    step = 10.0  # [Pa]
    reference = (flow(step) - flow(-step)) / (2.0 * step)
    value = cb.reentrant_jet_ambient_derivative(flow(0.0), sigma, sigma_v, q)
    assert value == pytest.approx(reference, rel=1e-6)
    # the sigma_v term removes part of the depth effect of a law of sigma alone (-dQ/dp_c)
    d_pressure, _ = cb.reentrant_jet_derivatives(flow(0.0), sigma, sigma_v, q)
    assert abs(value) < abs(d_pressure)


def test_vehicle_breathing_case_carries_the_depth_derivative(trim):
    """The vehicle (re-entrant jet) case's dQ/dp_inf is that of its own state (exact: the same function of the
    same leakage, sigma, sigma_v, q), and differs from the sigma-only -dQ/dp_c."""
    from validation.breathing import _leakage_state

    case = linear.vehicle_breathing_case(trim)
    leakage, sigma, sigma_v, q_dyn, _ = _leakage_state(linear._trim_simulation(trim, "test"), "test")
    assert case.leakage_ambient_derivative == cb.reentrant_jet_ambient_derivative(leakage, sigma, sigma_v, q_dyn)
    assert case.ambient_derivative == case.leakage_ambient_derivative
    assert case.ambient_derivative != pytest.approx(-case.leakage_pressure_derivative, rel=0.1)
    assert case.without_leakage().ambient_derivative == 0.0


def test_vehicle_gas_block_alone(trim):
    """The gas block alone has the breathing eigenvalue and the gas relaxation root of the same case (1e-6)."""
    case = linear.vehicle_breathing_case(trim)
    poles = np.linalg.eigvals(linear.gas_balance_system(trim, case).A)
    breathing = cb.breathing_eigenvalue(case)
    assert poles[np.argmin(np.abs(poles - breathing))] == pytest.approx(breathing, rel=1e-6)
    relaxation = cb.gas_relaxation_root(case)
    assert poles[np.argmin(np.abs(poles - relaxation))] == pytest.approx(relaxation, rel=1e-6)


@pytest.mark.parametrize("s", (0.84 + 0.0j, 0.5j, -22.4 + 97.4j, 20.0 + 20.0j))
def test_exact_gas_response_against_its_realisation(trim, s):
    """The vehicle case (re-entrant jet, with dQ/dp_inf): gas_balance_response (exact kernels) against the
    frequency response of gas_balance_system (memory lines), every output per unit cavitator height, 1e-6
    relative (the rig's tolerance, test_linear_gas_balance.py; stated before the measurement, 2026-12-13), at
    the depth mode, on the axis, near the breathing root and off it."""
    case = linear.vehicle_breathing_case(trim)
    gas = linear.gas_balance_system(trim, case)
    realised = (gas.C @ np.linalg.solve(s * np.eye(gas.nstates) - gas.A, gas.B) + gas.D)[:, 0]
    exact = linear.gas_balance_response(trim, case, s)
    assert exact.outputs * exact.numerator / exact.denominator == pytest.approx(realised, rel=1e-6)


def test_gas_jacobian_step_independent(trim):
    """d(dx/dt)/d(gas inputs) of the vehicle core: halving GAS_STEPS changes no column by more than 1e-3 of
    its largest entry (central differences of the model's loads; as the state Jacobian's test)."""
    core = linear.TrimLinearisation(trim, gas="balance")
    raw = core.jacobians(raw=True)
    full = core.gas_jacobian(raw)
    half = core.gas_jacobian(raw, tuple(0.5 * step for step in linear.GAS_STEPS))
    scale = np.max(np.abs(full), axis=0)
    assert np.all(scale > 0.0)
    assert np.all(np.max(np.abs(full - half), axis=0) <= 1e-3 * scale)


@pytest.mark.parametrize("closed", (False, True))
def test_depth_modes_are_exact_roots(result, closed):
    """Every depth mode of the Pade/memory-line model is a root of the exact 5 x 5 characteristic matrix."""
    from validation import root_count

    poles = result.closed_loop_depth_poles if closed else result.open_loop_depth_poles
    roots = result.closed_loop_roots if closed else result.open_loop_roots
    assert poles.size == 3
    for pole in poles:
        root = roots[np.argmin(np.abs(roots - pole))]
        assert abs(root - pole) <= 1e-6 * max(abs(pole), 1.0)
        matrix, derivative = linear.vehicle_characteristic_matrix(result, root, closed)
        assert matrix.shape == (5, 5)
        assert root_count.relative_singularity(matrix, derivative, root) <= 1e-10


def test_root_count_matches(result):
    """The argument principle on the 5 x 5 det M counts the confirmed growing roots (40 deg: 3 open, 0 closed)."""
    assert result.root_count_mismatch(False) == "" and result.open_loop_root_count.count == 3
    assert result.root_count_mismatch(True) == "" and result.closed_loop_root_count.count == 0


def test_time_loop_over_0_1_s():
    """Open loop, 0.01 rad/s pitch-rate seed, 0.25 ms step: the plain model's runs (its own gas balance)
    against the gas-balance linearisation, 2 % of the height peak and 10 % of the pitch peak."""
    frame = linear.perturbation_response(40.0, 0.01, 0.1, internal_step=linear.PERTURBATION_STEP, gas="balance")
    for name, tolerance in (("height [m]", 0.02), ("pitch [rad]", 0.10)):
        nonlinear, model = frame[f"nonlinear {name}"].to_numpy(), frame[f"linear {name}"].to_numpy()
        assert np.max(np.abs(nonlinear - model)) <= tolerance * np.max(np.abs(nonlinear))


def test_depth_mode_initial_response_keeps_only_the_slow_modes():
    """A system with one slow (-1 1/s) and one fast (-100 1/s) mode, coupled: the slow share of the free
    response is the slow eigenvector's, exp(-t) times its projection (exact, 1e-12)."""
    import control as ct

    vectors = np.array([[1.0, 1.0], [0.5, -2.0]])
    a = vectors @ np.diag([-1.0, -100.0]) @ np.linalg.inv(vectors)
    plant = ct.ss(a, np.zeros((2, 1)), np.eye(2), np.zeros((2, 1)))
    x0 = np.array([1.0, 3.0])
    times = np.array([0.0, 0.5, 2.0])
    weight = np.linalg.solve(vectors, x0)[0]
    expected = np.outer(vectors[:, 0] * weight, np.exp(-times))
    assert np.allclose(linear.depth_mode_initial_response(plant, x0, times, limit=20.0), expected, rtol=1e-12,
                       atol=1e-12)
    forcing = np.array([2.0, -1.0])  # constant dx/dt: the slow part adds (1 - exp(-t)) times its projection
    forced = expected + np.outer(vectors[:, 0] * np.linalg.solve(vectors, forcing)[0], 1.0 - np.exp(-times))
    assert np.allclose(linear.depth_mode_initial_response(plant, x0, times, limit=20.0, forcing=forcing), forced,
                       rtol=1e-12, atol=1e-12)


def test_supply_excess_against_the_gas_model(trim):
    """validation.breathing.supply_excess (Q_in - Q_out, the leakage at the cavitator's sigma) against the gas
    model's own mass rates at the same state, (mdot_in - mdot_out) / rho_g (1e-9 relative); 0.526 % of Q_in at
    40 deg (docs/vehicle.md: 0.53 %)."""
    from supercav_fmu.cavitator import drag_coefficient_zero_sigma
    from supercav_fmu.cavity_steady import max_diameter_kernel
    from validation.breathing import supply_excess

    sim = linear._trim_simulation(trim, "test")
    outputs = sim.outputs()
    c_x0 = float(drag_coefficient_zero_sigma(sim.cavitator.cone_angle))
    diameter = max_diameter_kernel(sim.cavitator.base_diameter, c_x0, min(outputs["cavitation_number"], 0.2))
    free = sim.free_gas_volume()
    rates = sim.gas.mass_rates(sim.gas.gas_mass, sim.inputs["gas_supply_rate"], sim.cavity.volume, free,
                               outputs["speed"], -float(sim.dynamics.cavitator_position(sim.state)[1]), float(diameter))
    reference = (rates[0] - rates[1]) / (sim.gas.gas_mass / free)
    assert supply_excess(sim) == pytest.approx(reference, rel=1e-9)
    assert linear.vehicle_supply_excess(trim) / sim.inputs["gas_supply_rate"] == pytest.approx(0.00526, abs=5e-5)


def test_exact_loop_refuses_the_gas_balance(result):
    """The exact-delay loop (and so exact_loop_margins) has no gas states: refused rather than silently wrong."""
    with pytest.raises(ParameterError, match="result.gas = 'balance'"):
        linear.delay_loop_response(result, [1.0])
    with pytest.raises(ParameterError, match="gain_factor = 2.0"):
        linear.vehicle_root_count(result, True, 2.0)


def test_bad_input(trim):
    import dataclasses

    frozen = linear.TrimLinearisation(trim).jacobians()
    with pytest.raises(ParameterError, match="gas = 'balance'"):
        linear.analyse(trim, jacobians=frozen, gas="balance")
    with pytest.raises(ParameterError, match="trim.parameters is None"):
        linear.vehicle_breathing_case(dataclasses.replace(trim, parameters=None))
    with pytest.raises(ParameterError, match="times must be"):
        linear.depth_mode_initial_response(linear.longitudinal_system(trim, jacobians=frozen),
                                           np.zeros(22), [-1.0])
    with pytest.raises(ParameterError, match="gas_case is None"):
        linear._gas_closed_subsystem(dataclasses.replace(frozen, gas=np.zeros((8, 5))), trim, 6,
                                     linear.LONGITUDINAL, "longitudinal", None)


def test_margins_command_with_the_gas_balance(capsys):
    """``supercav margins --gas balance`` prints the gas-balance depth modes (those of analyse, to the digits
    printed) and says which margins it does not compute; --gas with --rig and with --figures is refused."""
    from validation import margins_cli

    assert margins_cli.margins_main(["--cone-angle", "40", "--gas", "balance"]) == 0
    out = capsys.readouterr().out
    assert "cavity gas" in out and "balance" in out
    assert "-0.816, -0.143, +0.838" in out  # measured 2026-12-13 (docs/linearisation.md section 8)
    assert "not computed" in out
    for words in (["--rig", "--gas", "balance"], ["--gas", "balance", "--figures", "x"]):
        with pytest.raises(SystemExit) as stop:
            margins_cli.margins_main(words)
        assert stop.value.code == 2
    assert "--gas" in capsys.readouterr().err


def test_margins_command_gas_balance_outside_its_theory(capsys):
    """``--gas balance`` with a supply referred to the atmosphere (``--set gas_supply_reference=1``, outside the
    linear breathing theory): the breathing case's ParameterError printed with exit 2, as the trim's errors are
    (review of 2026-12-13: it ended in a traceback, exit 1)."""
    from validation import margins_cli

    words = ["--cone-angle", "40", "--gas", "balance", "--set", "gas_supply_reference=1"]
    assert margins_cli.margins_main(words) == 2
    out = capsys.readouterr().err
    assert out.startswith("supercav margins: ") and "gas_supply_reference = 1" in out and "[0, 0]" in out


def test_the_gas_balance_loop_lists_its_crossover_at_dc():
    """A review of 2026-12-13: with the gas balance (71 states) ct.stability_margins falls back to a frequency grid
    that starts above 0 rad/s, and the printout's list of phase crossovers lost the one at DC, where L(0) = -192
    (GM 0.0052, as the depth-mode loop shows). Reference: L(0) of the loop itself (1e-9) and the p_c-frozen loop's
    list, which the polynomial method gives with its 0.00885 at 0 rad/s; the printed margin stays the 67.45 rad/s
    one, the closest to 1 (0.09014, measured the same day; 1e-3)."""
    from validation import linear as lin

    result = lin.cached_analysis(40.0, gas="balance")
    crossings = lin.phase_crossovers(result.loop)
    dc = complex(result.loop(0.0))
    assert dc.real < 0.0 and crossings[0] == (pytest.approx(1.0 / abs(dc), rel=1e-9), 0.0)
    assert crossings[0][0] == pytest.approx(0.0052, abs=1e-4)
    assert [w for _, w in crossings] == sorted(w for _, w in crossings)
    assert result.gain_margin == pytest.approx(0.09014, rel=1e-3)
    frozen = lin.phase_crossovers(lin.cached_analysis(40.0).loop)
    assert frozen[0] == (pytest.approx(0.008849, rel=1e-3), 0.0) and len(frozen) == 2
