"""Acceptance: the gas content's relaxation in the vehicle's own time loop, for both supply references.

What it verifies (interface parameter ``gas_supply_reference``, docs/physics-ventilation.md section 1.1):

| case | reference value | source | tolerance |
|---|---|---|---|
| section 5 vehicle, 40 deg, law (17), supply at cavity state (0, default) | tau = 1 / 0.1148 = 8.71 s | the linear breathing theory's real root, ``cavity_breathing.gas_relaxation_root`` at this start (docs/rig-runs.md section 12, case (c); independent of the time loop) | 3 % |
| the same, supply referred to atmospheric pressure (1) | shorter than half of case 0's; longer than the fixed-cavity tau of its start | the linearised gas balance (``Simulation.gas_relaxation_time``), the cavity's compliance slows it | inequalities |

Measurement: two runs per reference from the same initialised start, one with the start's gas mass raised by
1 %; the decay rate of their cavity-pressure difference is fitted (least squares on its log) over 1-6 s, after
the breathing mode (damped at 22 1/s, docs/rig-runs.md section 12) has died out. Measured 2026-12-12 at 1 ms:
8.66 s (0) and 2.87 s (1); the fixed-cavity tau of the start (W = 0.504 m^3) is 5.16 s and 1.56 s. The 3 %
covers the fit window, the 1 % perturbation's nonlinearity and the step (the theory's number is of a
0.25 ms start, the run's of 1 ms).

Order (an audit of 2026-12-13): the 3 % and the factor 0.5 of case 1 were committed with these measurements (b0f6413,
which added the test and quotes 8.66 / 2.87 s); that they were fixed before the measurement is not recorded, so read
them as set after seeing it (case 0 at -0.6 % of the reference, case 1 at 0.33 of case 0).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from supercav_fmu.simulation import Simulation

pytestmark = pytest.mark.slow

#: Real root of the gas balance of the section 5 vehicle's start [1/s] (docs/rig-runs.md section 12, case (c)).
BREATHING_THEORY_REAL_ROOT = -0.1148
FIT_WINDOW = (1.0, 6.0)  # [s]


def _pressure_history(reference: int, perturbation: float, duration: float = FIT_WINDOW[1] + 0.5):
    """(time [s], p_c [Pa], the start's fixed-cavity relaxation time [s]) of a law (17) run at 40 deg whose start's
    gas mass is raised by the fraction ``perturbation``."""
    sim = Simulation.from_parameters({"gas_supply_reference": reference, "autopilot": True}, record=True)
    sim.set_inputs({"cone_angle": 40.0})
    sim.initialize()
    fixed_cavity_tau = sim.gas_relaxation_time()
    sim.gas.gas_mass *= 1.0 + perturbation
    assert sim.run(stop_time=duration) is None
    frame = sim.results()
    return frame["time [s]"].to_numpy(), frame["cavity_pressure [Pa]"].to_numpy(), fixed_cavity_tau


def _coupled_relaxation_time(reference: int):
    time, unperturbed, fixed_cavity_tau = _pressure_history(reference, 0.0)
    _, perturbed, _ = _pressure_history(reference, 0.01)
    window = (time > FIT_WINDOW[0]) & (time < FIT_WINDOW[1])
    slope = np.polyfit(time[window], np.log(np.abs(perturbed - unperturbed)[window]), 1)[0]
    return -1.0 / slope, fixed_cavity_tau


@pytest.fixture(scope="module")
def relaxation():
    return {reference: _coupled_relaxation_time(reference) for reference in (0, 1)}


def test_the_cavity_state_supply_relaxes_as_the_breathing_theory_says(relaxation):
    tau, _ = relaxation[0]
    assert tau == pytest.approx(-1.0 / BREATHING_THEORY_REAL_ROOT, rel=0.03)


def test_the_atmospheric_supply_relaxes_faster(relaxation):
    tau_cavity, _ = relaxation[0]
    tau_atmospheric, fixed_cavity_tau = relaxation[1]
    assert math.isfinite(tau_atmospheric) and tau_atmospheric < 0.5 * tau_cavity
    assert tau_atmospheric > fixed_cavity_tau
