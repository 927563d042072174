"""The interface parameter initial_pitch_rate: the seed of a stability run, settable in an FMI toolchain.

Reference: Simulation.seed_pitch_rate, the seed of the report's Fig. 9 runs (validation.vehicle.FIG9_PITCH_RATE_SEED,
0.01 rad/s): the parameter applies the same rule at initialisation, so a run with initial_pitch_rate = 0.5730 deg/s
is the seeded run bit for bit (exact), on the vehicle and on the rig (the pivot constraint). Until 2026-12-13 the FMU
had no seed: a balanced start, an equilibrium to round-off, stayed there.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from supercav_fmu.checks import ParameterError
from supercav_fmu.simulation import Simulation

SEED_RAD_S = 0.01


def _run(parameters, seed=None, steps=300):
    sim = Simulation.from_parameters(parameters, record=True)
    sim.set_inputs({"cone_angle": 40.0})
    sim.initialize()
    if seed is not None:
        sim.seed_pitch_rate(seed)
    for _ in range(steps):
        sim.step()
    return sim


@pytest.mark.parametrize("parameters", [{"autopilot": False},
                                        {"rig_mode": True, "initial_speed": 8.5, "initial_depth": 0.15,
                                         "body_length": 1.0, "body_diameter": 0.1, "mass": 10.0, "x_cg": 0.6,
                                         "inertia_y": 0.6, "inertia_x": 0.01, "equivalent_disk_diameter": 0.05,
                                         "gas_supply_rate_initial": 0.0068, "leakage_law": 2, "fin_span": 0.03,
                                         "fin_chord": 0.02, "fin_layout": 2, "pivot_station": 0.5}],
                         ids=["vehicle", "rig"])
def test_the_parameter_is_the_seed_of_seed_pitch_rate(parameters):
    by_method = _run(parameters, seed=SEED_RAD_S)
    by_parameter = _run({**parameters, "initial_pitch_rate": math.degrees(SEED_RAD_S)})
    np.testing.assert_array_equal(by_parameter.state, by_method.state)
    # the recorded start is the seeded one (both starts are at rest in pitch before the seed)
    assert by_parameter.results().iloc[0]["pitch_rate [deg/s]"] == pytest.approx(math.degrees(SEED_RAD_S), rel=1e-12)
    unseeded = _run(parameters)
    assert not np.array_equal(unseeded.state, by_method.state)


def test_an_out_of_range_seed_is_refused_by_name():
    with pytest.raises(ParameterError, match="initial_pitch_rate.*valid range"):
        Simulation.from_parameters({"initial_pitch_rate": 100.0})
