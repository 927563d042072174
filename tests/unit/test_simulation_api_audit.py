"""The in-process API's answers to a user's mistakes, from an audit of 2026-12-13 (each was a silent wrong result or
a bare Python error before).

Reference: the standard's "bad input gets a clear error, naming the value, the valid range and the place; nothing is
lost". What is verified:

* a state of another model (another internal step) is refused by name, not read at twice its time;
* after a stop event the run does not step on (run returns the event again, advance_to raises it) until
  initialize() or set_state(); initialize() clears it; ``run_end`` says the model ended it, with its reason;
* run()'s stop arguments, advance_to's time (behind, not a number), the accessors before initialize(), set_inputs
  all or nothing, True or a string for a Real, a non-dict, a SimulationSettings built in code with a bad value;
* fmu_driver.start_values refuses a value not of its FMI type (fmpy rounded 1.9 to an Integer 1); a communication
  step longer than the run is refused.
"""

from __future__ import annotations

import math

import pytest

from supercav_fmu import fmu_driver
from supercav_fmu import simulation as sim_module
from supercav_fmu.checks import ParameterError
from supercav_fmu.simulation import Simulation, SimulationStop


def _started(**parameters):
    sim = Simulation.from_parameters(parameters)
    sim.initialize()
    return sim


def test_a_state_of_another_model_is_refused():
    other = _started(internal_step=5e-4)
    other.advance_to(0.01)
    sim = _started()
    with pytest.raises(ParameterError, match="the state belongs to another model"):
        sim.set_state(other.get_state())
    assert sim.time == 0.0
    same = _started()
    same.advance_to(0.01)
    sim.set_state(same.get_state())
    assert sim.time == pytest.approx(0.01, abs=1e-12)



def test_a_state_of_another_cone_angle_is_refused():
    """A second audit of 2026-12-13: with a fixed cavitator_diameter a 40 deg run's state was accepted into a 60 deg
    run (the fingerprint left out the initial cone angle and the balance; at 0.5 s the depth was 10.0002 against
    9.4975 m). Reference: Simulation.model_fingerprint's docstring; the same cone angle is accepted. The diameter is
    0.13 m since 2026-12-14: the audit's 0.06 m gives a 263 mm cavity at 40 deg, narrower than the 340 mm body, a
    balanced start that Simulation.initialize now refuses (tests/unit/test_balanced_start_domain.py)."""
    def started(cone):
        sim = Simulation.from_parameters({"cavitator_diameter": 0.13})
        sim.set_inputs({"cone_angle": cone})
        sim.initialize()
        return sim

    forty = started(40.0)
    forty.advance_to(0.01)
    sixty = started(60.0)
    with pytest.raises(ParameterError, match="the state belongs to another model"):
        sixty.set_state(forty.get_state())
    started(40.0).set_state(forty.get_state())

def test_no_step_beyond_a_stop_event():
    # reference: section 8's 60 deg delta-control run reaches the surface (measured 2026-12-14 with the time loop of
    # stage-aged sections and the mid-step cavity pressure: 461.85 m, t = 3.850 s; 454 m, t = 3.788 s before; with the
    # stages' own eq. (9) axis lift, 462.21 m, t = 3.853 s)
    sim = Simulation.from_parameters({"autopilot": False})
    sim.set_inputs({"cone_angle": 60.0, "delta_z": 4.3})
    assert sim.run(stop_distance=600.0) == "surface"
    stopped_at, state = sim.time, sim.state.copy()
    assert sim.run_end["how"] == "model" and "surface" in sim.run_end["reason"]
    assert sim.run_end["time"] == stopped_at and sim.run_end["distance"] < 600.0
    assert sim.run(stop_distance=700.0) == "surface" and sim.time == stopped_at
    assert sim.run_end["how"] == "model"
    with pytest.raises(SimulationStop, match="the run stopped at t = 3.853 s .*initialize\\(\\) or set_state\\(\\)"):
        sim.advance_to(stopped_at + 0.01)
    assert (sim.state == state).all()
    sim.initialize()
    assert sim.stop_event is None and sim.run_end is None and sim.time == 0.0


@pytest.mark.parametrize("value, message", [
    (math.nan, r"stop_distance = nan is not finite \(valid range \(0, inf\) m\)"),
    (-5.0, r"stop_distance = -5.0 is outside the valid range \(0, inf\) m"),
    ("10", r"stop_distance = '10' is not a real number \[m\]"),
    (math.inf, r"stop_distance = inf is not finite")])
def test_run_checks_its_stop(value, message):
    with pytest.raises(ParameterError, match=message):
        Simulation.from_parameters({}).run(stop_distance=value)


def test_time_and_order_are_checked():
    sim = _started()
    sim.advance_to(0.01)
    with pytest.raises(ParameterError, match=r"t_end = 0.001 s is behind the simulation's time 0.01 s"):
        sim.advance_to(0.001)
    with pytest.raises(ParameterError, match=r"t_end = '0.02' is not a time in s"):
        sim.advance_to("0.02")
    fresh = Simulation()
    for accessor in (fresh.outputs, fresh.get_state, fresh.free_gas_volume, fresh.cavitation_number,
                     fresh.current_loads, fresh.step):
        with pytest.raises(RuntimeError, match=r"call initialize\(\) first"):
            accessor()
    assert fresh.time == 0.0 and fresh.stop_event is None


def test_values_and_containers_are_checked():
    sim = Simulation.from_parameters({})
    with pytest.raises(ParameterError, match=r"cone_angle = 10.0 is outside the valid range \[30, 180\] deg"):
        sim.set_inputs({"delta_z": 3.0, "cone_angle": 10.0})
    assert sim.inputs["delta_z"] == 0.0  # nothing of the call applied
    for params, message in (({"mass": True}, "mass = True is not a real number"),
                            ({"mass": "600"}, "mass = '600' is not a real number"),
                            ({"autopilot": 0.5}, r"autopilot = 0.5 is not a Boolean"),
                            ([1, 2], r"params = \[1, 2\] is not a mapping")):
        with pytest.raises(ParameterError, match=message):
            Simulation.from_parameters(params)
    with pytest.raises(ParameterError, match=r"inputs = None is not a mapping"):
        sim.set_inputs(None)
    for settings, message in (({"internal_step": 0.0}, r"internal_step = 0.0 is outside the valid range \(0, inf\) s"),
                              ({"leakage_law": 7}, r"leakage_law = 7 is not one of \[0, 1, 2\]"),
                              ({"cavity_pressure_mode": 9}, r"cavity_pressure_mode = 9 is not one of \[0, 1, 2, 3\]")):
        with pytest.raises(ParameterError, match=message):
            Simulation(settings=sim_module.SimulationSettings(**settings)).initialize()


def test_the_fmu_driver_checks_types_and_the_step():
    for parameters, message in (({"fin_layout": 1.9}, "fin_layout = 1.9 is not an integer"),
                                ({"autopilot": 0.5}, "autopilot = 0.5 is not a Boolean"),
                                ({"mass": True}, "mass = True is not a real number")):
        with pytest.raises(ParameterError, match=message):
            fmu_driver.start_values(parameters)
    assert fmu_driver.start_values({"fin_layout": 1, "autopilot": True, "mass": 600}) == {
        "fin_layout": 1, "autopilot": True, "mass": 600}
    with pytest.raises(ParameterError, match=r"communication_step = 1000000000.0 s is longer than the run"):
        fmu_driver.simulate("no.fmu", stop_distance=10.0, communication_step=1e9)


def test_the_default_settings_are_the_interfaces():
    """An audit of 2026-12-13: Simulation() ran the per-section axis memory ("section") while the interface and the FMU
    default to the current lift ("current"), so a 2 s run differed (depth 9.99555 against 10.00012 m). Reference: the
    settings Simulation.from_parameters({}) builds from the interface's defaults, field by field, exact; only
    pivot_station differs by its documented meaning (here a station, there 0 = the mass centre, resolved to x_cg)."""
    import dataclasses

    built = Simulation.from_parameters({}).settings
    default = sim_module.SimulationSettings()
    differing = {f.name for f in dataclasses.fields(default) if getattr(built, f.name) != getattr(default, f.name)}
    assert differing == {"pivot_station"}
    assert built.pivot_station == Simulation.from_parameters({}).vehicle.x_cg and default.pivot_station == 0.0


def test_a_failure_inside_a_step_is_a_stop_with_its_reason(monkeypatch):
    """An audit of 2026-12-13: a ValueError of the gas balance inside a step escaped Simulation.run with run_end and
    stop_event None, and the next step went on. Reference: Simulation.step's docstring: any ValueError, RuntimeError
    or ArithmeticError inside the step is a SimulationStop "model failure" naming the error; the run ends by the model
    and a later step raises the same stop without stepping."""
    sim = Simulation.from_parameters({})
    sim.set_inputs({"cone_angle": 40.0})
    sim.initialize()
    calls = {"n": 0}
    original = sim.gas.accept_step

    def failing(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 5:
            raise ValueError("the gas balance is nan (injected by the test)")
        return original(*args, **kwargs)

    monkeypatch.setattr(sim.gas, "accept_step", failing)
    event = sim.run(stop_time=0.02)
    assert event == "model failure" and sim.stop_event.event == "model failure"
    assert "ValueError: the gas balance is nan (injected by the test)" in sim.stop_event.reason
    assert sim.run_end["how"] == "model"
    time = sim.time
    with pytest.raises(sim_module.SimulationStop, match="model failure|the run stopped"):
        sim.step()
    assert sim.time == time


def test_a_state_without_an_input_is_refused():
    """An audit of 2026-12-13: a state with delta_z deleted from its inputs was accepted, and the next step raised
    KeyError. Reference: set_state refuses it, naming the missing input; nothing is restored."""
    sim = _started()
    sim.advance_to(0.01)
    saved = sim.get_state()
    del saved["inputs"]["delta_z"]
    fresh = _started()
    with pytest.raises(ParameterError, match="inputs lacks delta_z"):
        fresh.set_state(saved)
    assert fresh.time == 0.0
