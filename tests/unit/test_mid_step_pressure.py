"""The cavity pressure a time loop holds over its step: its mid-step value, extrapolated (2026-12-14).

Reference: docs/physics-cavity.md section 2 item 3. The gas balance's new p_c is known only after the cavity's step
(its volume); holding the step's start value couples cavity and gas half a step late, a first-order error in h. The
extrapolation 1.5 p_n - 0.5 p_n-1 is the mid-step value to second order.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from supercav_fmu.simulation import Simulation
from supercav_fmu.ventilation import mid_step_cavity_pressure


def test_mid_step_pressure_is_the_linear_extrapolation_to_half_a_step():
    """1.5 p_n - 0.5 p_n-1 (exact for a p_c linear in time: p(t_n + h/2)); p_n at the first step."""
    assert mid_step_cavity_pressure(1000.0, None) == 1000.0
    assert mid_step_cavity_pressure(1000.0, 990.0) == 1005.0
    slope, h = 37.0, 1e-3
    assert mid_step_cavity_pressure(2000.0 + slope * h, 2000.0) == pytest.approx(2000.0 + 1.5 * slope * h, abs=1e-9)


def _rig_pressure_range(internal_step):
    from validation.rig import rig_inputs, rig_parameters
    from validation.tank_data import load_rig_assumptions, load_tank_test

    rig, tank = load_rig_assumptions(), load_tank_test()
    simulation = Simulation.from_parameters(rig_parameters(rig, tank, start_pitch_deg=-1.082, towing_speed=8.5,
                                                           internal_step=internal_step))
    simulation.set_inputs(rig_inputs(rig, tank, cone_angle_deg=40.0))
    simulation.initialize()
    every = int(round(1e-3 / internal_step))
    pressures = []
    for k in range(int(round(2.5 / internal_step))):
        simulation.step()
        if k % every == 0:
            pressures.append(simulation.outputs()["cavity_pressure"])
    return max(pressures) - min(pressures)


def test_the_rigs_breathing_converges_at_the_default_step():
    """The rig (gas balance) from its 8.5 m/s, 40 deg lower-wall trim (psi* = -1.082 deg, the report's
    linear/rig/8.5/40 point), 2.5 s: the range of p_c, which the cavity's breathing mode sets, at 1 ms within 3 % of
    0.25 ms. Measured 2026-12-14: 1775 / 1811 / 1799 / 1805 Pa at 1 / 0.5 / 0.25 / 0.1 ms; with p_n held over the
    step (before) 2165 / 1966 / 1893 / 1846 Pa, 14 % apart at 1 ms and 0.25 ms. Tolerance set after measuring."""
    coarse, fine = _rig_pressure_range(1e-3), _rig_pressure_range(2.5e-4)
    assert 1500.0 < fine < 2100.0
    assert coarse == pytest.approx(fine, rel=0.03)


def _started_at_40_deg():
    simulation = Simulation.from_parameters({"internal_step": 1e-3})
    simulation.set_inputs({"cone_angle": 40.0})
    simulation.initialize()
    return simulation


def test_a_restored_state_replays_the_extrapolated_pressure():
    """get_state -> JSON -> set_state into a fresh simulation: the next steps give outputs equal to the uninterrupted
    run's (the last step's p_c travels with the state); a state without the entry (saved before 2026-12-14) restarts
    the extrapolation (p_n at the first step) and still runs."""
    running = _started_at_40_deg()
    running.advance_to(0.02)
    saved = json.loads(json.dumps(running.get_state()))
    assert saved["previous_cavity_pressure"] is not None
    running.advance_to(0.04)
    reference = running.outputs()
    fresh = _started_at_40_deg()
    fresh.set_state(saved)
    fresh.advance_to(0.04)
    assert fresh.outputs() == reference
    old_format = {key: value for key, value in saved.items() if key != "previous_cavity_pressure"}
    restarted = _started_at_40_deg()
    restarted.set_state(old_format)
    restarted.advance_to(0.04)
    assert np.isfinite(restarted.outputs()["cavity_pressure"])


def test_initialize_restarts_the_extrapolation():
    """initialize() forgets the last step's p_c (Simulation._previous_cavity_pressure): a simulation run for 20 ms and
    initialised again replays a fresh simulation's first 20 ms exactly (equal outputs; a p_c of the earlier run
    would enter the first step's 1.5 p_n - 0.5 p_n-1)."""
    reused = _started_at_40_deg()
    reused.set_inputs({"gas_supply_rate": 1.2 * reused.inputs["gas_supply_rate"]})  # p_c moves in the first run
    reused.advance_to(0.02)
    reused.set_inputs({"gas_supply_rate": _started_at_40_deg().inputs["gas_supply_rate"]})
    reused.initialize()
    reused.advance_to(0.02)
    fresh = _started_at_40_deg()
    fresh.advance_to(0.02)
    assert reused.outputs() == fresh.outputs()
