"""Review of 2026-12-12 (session 9, second review) of fin_model 2 (free-streamline plate) and fin_wetting.

* ``aspect_ratio_correction`` is a "tulin"-only option (supercav_fmu/fins.py: "No lifting-line option
  (aspect_ratio_correction is "tulin" only)"); with the other models it was silently ignored, so a caller who
  asked for the span correction got the two-dimensional law without notice. Now a ParameterError.
* The compiled time-loop kernels and their pure-Python forms agree for every fin_model x fin_wetting, on the
  tank rig (the rig branch of Simulation.step evaluates VehicleDynamics.loads) and at the vehicle's balance;
  the existing tests covered tulin with fin_wetting = 1 only.
* The FMU range of fin_wetting_band, [0.01, 10] chords, is enforced by Simulation.from_parameters.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from supercav_fmu import fins
from supercav_fmu.checks import ParameterError

RHO, SPEED = 1000.0, 120.0


@pytest.mark.parametrize("model", ["free-streamline", "dzielski-kurdila"])
def test_aspect_ratio_correction_is_refused_with_a_model_other_than_tulin(model):
    options = {"reference_area": 0.004} if model == "dzielski-kurdila" else {}
    with pytest.raises(ParameterError, match=r"fin_normal_force: aspect_ratio_correction = True .*tulin"):
        fins.fin_normal_force(0.07, 0.06, 0.05, SPEED, 0.02, RHO, model, aspect_ratio_correction=True, **options)
    with pytest.raises(ParameterError, match=r"aspect_ratio_correction = True .*tulin"):
        fins.fin_drag(0.07, 0.06, 0.05, SPEED, 0.02, RHO, model, aspect_ratio_correction=True, **options)
    top = fins.FinSet(roll_angles=0.0, axial_positions=-1.95, root_radii=0.17, spans=0.10, chords=0.06)
    with pytest.raises(ParameterError, match=r"aspect_ratio_correction = True .*tulin"):
        fins.fin_set_loads(top, [SPEED, 0.0, 2.0], 0.2, 0.02, RHO, model=model, aspect_ratio_correction=True,
                           **options)
    # False (the default) stays accepted with every model
    fins.fin_normal_force(0.07, 0.06, 0.05, SPEED, 0.02, RHO, model, aspect_ratio_correction=False, **options)


def test_aspect_ratio_correction_still_works_with_tulin():
    # lifting line a0 / (1 + a0 / (pi AR)), AR = s / c (fins.py); hand value at s = 0.07, c = 0.06, sigma 0.02
    a0 = 0.5 * math.pi * 1.02
    slope = a0 / (1.0 + a0 / (math.pi * 0.07 / 0.06))
    expected = 0.5 * RHO * SPEED ** 2 * 0.06 * 0.07 * slope * 0.05
    assert fins.fin_normal_force(0.07, 0.06, 0.05, SPEED, 0.02, RHO, "tulin",
                                 aspect_ratio_correction=True) == pytest.approx(expected, rel=1e-12)


def _rig_simulation(model, wetting, steps):
    from supercav_fmu.simulation import Simulation
    from validation.rig import rig_inputs, rig_parameters
    from validation.tank_data import load_rig_assumptions, load_tank_test

    rig, tank = load_rig_assumptions(), load_tank_test()
    simulation = Simulation.from_parameters(rig_parameters(rig, tank, start_pitch_deg=2.0, towing_speed=8.5,
                                                           fin_model=model, fin_wetting=wetting))
    simulation.set_inputs(rig_inputs(rig, tank, cone_angle_deg=40.0))
    simulation.initialize()
    for _ in range(steps):
        simulation.step()
    return simulation


@pytest.mark.parametrize("model, wetting", list(itertools.product(range(len(fins.FIN_MODELS)),
                                                                  range(len(fins.FIN_WETTING)))))
def test_compiled_and_python_rig_loads_agree_for_every_fin_model_and_wetting(model, wetting):
    # the rig at its level start (the horizontal fins wholly in the water: weight 1 with fin_wetting = 1) and 150
    # steps later; VehicleDynamics.loads (the rig branch of Simulation.step) against the py_func of its entry point
    from supercav_fmu import dynamics as dynamics_module
    from supercav_fmu.dynamics import Controls
    from supercav_fmu.fast_paths import python_function

    for steps in (0, 150):
        simulation = _rig_simulation(model, wetting, steps)
        dyn = simulation.dynamics
        assert (dyn.fin_model, dyn.fin_wetting) == (fins.FIN_MODELS[model], wetting)
        inputs = dyn._kernel_inputs(simulation.controls(simulation.state), simulation.cavity,
                                    simulation.cavity_pressure())
        shift = np.array([1e-4, 0.0, 0.0])
        compiled = dynamics_module._loads_entry(simulation.state, *inputs, shift)
        python = python_function(dynamics_module._loads_entry)(simulation.state, *inputs, shift)
        np.testing.assert_allclose(compiled, python, rtol=1e-12, atol=1e-12)
        public = dyn.loads(simulation.state, Controls(cone_angle=simulation.initial_cone_angle), simulation.cavity,
                           simulation.cavity_pressure())
        assert np.all(np.isfinite(public.fin_force_body))


@pytest.mark.parametrize("model", range(len(fins.FIN_MODELS)))
def test_compiled_and_python_vehicle_step_agree_with_fin_wetting_1(model):
    # the paper's 40 deg balance with fin_wetting = 1 (the bottom fin in the blend band): one RK4 step compiled
    # against its py_func, for each fin model (test_fast_paths covers tulin only with fin_wetting = 1)
    from supercav_fmu import dynamics as dynamics_module
    from supercav_fmu.fast_paths import python_function
    from supercav_fmu.simulation import Simulation

    simulation = Simulation.from_parameters({"fin_model": model, "fin_wetting": 1})
    simulation.set_inputs({"cone_angle": 40.0})
    simulation.initialize()
    dyn = simulation.dynamics
    inputs = dyn._kernel_inputs(simulation.controls(simulation.state), simulation.cavity,
                                simulation.cavity_pressure())
    state_c, _, _, _ = dynamics_module._rk4_in_cavity(simulation.state, 1e-3, *inputs)
    state_p, _, _, _ = python_function(dynamics_module._rk4_in_cavity)(simulation.state, 1e-3, *inputs)
    np.testing.assert_allclose(state_c, state_p, rtol=1e-13, atol=1e-15)


@pytest.mark.parametrize("band, accepted", [(0.005, False), (0.01, True), (10.0, True), (10.5, False)])
def test_fin_wetting_band_fmu_range_is_enforced(band, accepted):
    from supercav_fmu.simulation import Simulation

    if accepted:
        settings = Simulation.from_parameters({"fin_wetting": 1, "fin_wetting_band": band}).settings
        assert settings.fin_wetting_band == band
    else:
        with pytest.raises(ParameterError, match=r"fin_wetting_band = .* is outside the valid range \[0.01, 10\]"):
            Simulation.from_parameters({"fin_wetting": 1, "fin_wetting_band": band})


def test_with_cavitator_keeps_every_load_option():
    """VehicleDynamics.with_cavitator carries every constructor option (review of 2026-12-13:
    linear.control_effectiveness rebuilt the dynamics per cone angle with five of the nine, so a non-default
    roll_control, planing_rate_factor, cavity_axis_lift or cavitator_force_axes was dropped silently).
    Reference: the attributes of the original, every one set away from its default; exact."""
    import inspect
    import math

    from supercav_fmu.cavitator import Cavitator
    from supercav_fmu.dynamics import VehicleDynamics
    from supercav_fmu.vehicle import Vehicle
    from supercav_fmu.water import Water

    options = dict(planing_model="logvinovich-unsteady", fin_model="free-streamline", speed_mode=1,
                   cavitator_force_axes="flow", roll_control=False, planing_rate_factor=3.0,
                   cavity_axis_lift="current", fin_wetting=1, fin_wetting_band=0.25)
    parameters = set(inspect.signature(VehicleDynamics.__init__).parameters) - {"self", "vehicle", "water",
                                                                                 "cavitator"}
    assert set(options) == parameters  # a new option must be added here (and to with_cavitator)
    original = VehicleDynamics(Vehicle(), Water(), Cavitator(0.07, math.pi), **options)
    other = original.with_cavitator(Cavitator(0.09, math.radians(60.0)))
    assert {name: getattr(other, name) for name in options} == options
    assert other.cavitator.cone_angle == math.radians(60.0) and other.vehicle is original.vehicle
