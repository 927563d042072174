"""The FMU's planing-domain outputs (body_wetted_fraction, forebody_wetted; added 2026-12-13) through fmpy.

Reference: the in-process Simulation of the same case (the FMU packs the same code): the outputs at the first
communication point equal Simulation.outputs() after the same 0.01 s (1e-9 for the Real, exact for the Boolean).
The two cases are the section 5 vehicle's balanced start (in the domain: only the transom strip wetted, about
1 % of the stations) and the default rig started at -6.94 deg (8.5 m/s, 40 deg: the earlier default rig's
upper-wall trim pitch, docs/rig-runs.md section 18; on the default rig a start of the map, the nose frustum wetted).
"""

from __future__ import annotations

import pytest

from supercav_fmu.fmu_driver import simulate
from supercav_fmu.simulation import Simulation


def _in_process(parameters, inputs):
    sim = Simulation.from_parameters(parameters)
    sim.set_inputs(inputs)
    sim.initialize()
    sim.run(stop_time=0.01)
    return sim.outputs()


def _rig_case():
    from validation.rig import rig_inputs, rig_parameters
    from validation.tank_data import load_rig_assumptions, load_tank_test

    rig, tank = load_rig_assumptions(), load_tank_test()
    return (rig_parameters(rig, tank, start_pitch_deg=-6.94, towing_speed=8.5),
            rig_inputs(rig, tank, cone_angle_deg=40.0))


@pytest.mark.parametrize("case", ["vehicle", "rig"])
def test_domain_outputs_match_the_in_process_model(fmu_path, case):
    parameters, inputs = ({}, {"cone_angle": 40.0}) if case == "vehicle" else _rig_case()
    frame = simulate(fmu_path, parameters=parameters, inputs=inputs, stop_distance=None, stop_time=0.01,
                     communication_step=0.01)
    expected = _in_process(parameters, inputs)
    last = frame.iloc[-1]
    assert last["time"] == pytest.approx(0.01, abs=1e-12)
    assert frame.attrs["units"]["body_wetted_fraction"] == "1"
    assert last["body_wetted_fraction"] == pytest.approx(expected["body_wetted_fraction"], rel=1e-9, abs=1e-12)
    assert bool(last["forebody_wetted"]) is expected["forebody_wetted"]
    if case == "vehicle":
        assert not expected["forebody_wetted"] and expected["body_wetted_fraction"] <= 0.02
    else:
        assert expected["forebody_wetted"] and expected["body_wetted_fraction"] > 0.8
