"""Co-simulation semantics of the FMU with the real model, through fmpy in this process.

| check                                  | reference                                  | tolerance        |
|----------------------------------------|--------------------------------------------|------------------|
| rollback get/set FMU state             | the first pass of the same steps           | bit-identical    |
| serialized state, replay               | the first pass                             | bit-identical    |
| fmi2Reset, then a run                  | a fresh instance's run                     | bit-identical    |
| two instances, cone 40 / 60 deg        | in-process Simulation of each              | 1e-9 (1 + |v|)  |
| out-of-range / non-finite input        | interface.py range, issue 4 item 4         | status discard   |
| its log message                        | name, value, interface.py range, instance  | text             |
| communication step independence        | 0.01 s steps vs 0.05 s steps               | 1e-9 (1 + |v|)  |
| a communication point off the 1 ms grid | the nearest step's outputs; one warning    | 1e-6; text       |
| outputs read in Initialization Mode    | in-process Simulation with the same values | 1e-12            |
| a bad reference named in the message   | FMI 2.0: outputs not set; types            | text, discard    |
| cavitator_base_diameter output         | in-process sizing (eq. 5), 138.944 mm      | 1e-12; 0.1 mm    |
| a parameter changed after initialisation | FMI 2.0 (fixed variability)              | status discard  |
| a start with the cavitator above the surface | cavity_unsteady's depth range [0, inf) m | discard, text   |
| model_running output                   | the slave's status (initialised, stopped)  | exact (Boolean)  |
"""

from __future__ import annotations

import math

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from supercav_fmu import fmu_driver, interface

from conftest import REAL_OUTPUTS, assert_trajectories_match, run_in_process

STEP = 0.01
DISCARD = 2  # fmi2Discard


class Instance:
    """One FMU2Slave instance with name-based access (logging on, messages collected).

    The FMU logs through the driver's process-lifetime callbacks (``fmu_driver._persistent_callbacks``,
    which append to ``fmu_driver._LOG_SINK["messages"]``), not through a per-instance Python logger:
    fmpy 0.3.32's logger proxy can jump into a freed thunk (docs/fmi.md). The slave prefixes every
    message with its instance name, so :attr:`messages` picks this instance's from the shared list.
    """

    def __init__(self, fmu_path, unzipped, name, log):
        self.md = read_model_description(str(fmu_path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.name, self._log = name, log
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=unzipped,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(loggingOn=True, callbacks=fmu_driver._persistent_callbacks())
        self.time = 0.0

    @property
    def messages(self):
        return [message for message in self._log if message.startswith(f"{self.name}: ")]

    def start(self, values=None):
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for name, value in (values or {}).items():
            self.set(name, value)
        self.fmu.exitInitializationMode()
        self.time = 0.0

    def set(self, name, value):
        getattr(self.fmu, "set" + self.types[name])([self.vr[name]], [value])

    def get(self, name):
        return getattr(self.fmu, "get" + self.types[name])([self.vr[name]])[0]

    def outputs(self):
        return [self.get(name) for name in REAL_OUTPUTS]

    def step(self, size=STEP):
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=size)
        self.time += size

    def run(self, n, size=STEP):
        rows = []
        for _ in range(n):
            self.step(size)
            rows.append(self.outputs())
        return rows

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


@pytest.fixture(scope="module")
def unzipped(fmu_path):
    return extract(str(fmu_path))


@pytest.fixture
def make(fmu_path, unzipped):
    created, log = [], []
    fmu_driver._LOG_SINK["messages"] = log

    def factory(name="vehicle"):
        instance = Instance(fmu_path, unzipped, name, log)
        created.append(instance)
        return instance

    yield factory
    for instance in created:
        try:
            instance.close()
        except FMICallException:
            pass
    fmu_driver._LOG_SINK["messages"] = None


def test_rollback_replays_bit_identically(make):
    vehicle = make()
    vehicle.start({"autopilot": True})
    vehicle.run(10)
    state = vehicle.fmu.getFMUstate()
    t_saved = vehicle.time
    first = vehicle.run(15)
    vehicle.fmu.setFMUstate(state)
    vehicle.time = t_saved
    second = vehicle.run(15)
    assert second == first
    serialized = vehicle.fmu.serializeFMUstate(state)
    vehicle.fmu.freeFMUstate(state)
    restored = vehicle.fmu.deSerializeFMUstate(serialized)
    vehicle.fmu.setFMUstate(restored)
    vehicle.time = t_saved
    assert vehicle.run(15) == first


def test_serialized_state_restores_into_a_fresh_instance(make):
    """A state serialized by one instance continues bit-identically in another instance."""
    source = make("source")
    source.start()
    source.run(8)
    blob = source.fmu.serializeFMUstate(source.fmu.getFMUstate())
    expected = source.run(8)
    target = make("target")
    target.start()
    target.fmu.setFMUstate(target.fmu.deSerializeFMUstate(blob))
    target.time = 8 * STEP
    assert target.run(8) == expected


def restored_into_another_instance(make, source_values, target_values, n=5):
    """Run a source started with ``source_values`` n steps, serialize its state, run n more (the expected
    outputs); restore the state into a target started with ``target_values``: (expected, target), the target at
    the restored time."""
    source = make("source")
    source.start(source_values)
    source.run(n)
    blob = source.fmu.serializeFMUstate(source.fmu.getFMUstate())
    expected = source.run(n)
    target = make("target")
    target.start(target_values)
    target.fmu.setFMUstate(target.fmu.deSerializeFMUstate(blob))
    target.time = n * STEP
    return expected, target


def test_state_of_a_differently_built_instance_restores_its_model(make):
    """A snapshot taken with other parameters and cone angle brings its own model along: the
    target continues exactly as the source does (not with the target's own vehicle)."""
    expected, target = restored_into_another_instance(make, {"cone_angle": 60.0, "mass": 650.0}, {"cone_angle": 40.0})
    assert target.run(5) == expected
    assert target.get("mass") == 650.0


def test_reset_gives_a_fresh_run(make):
    fresh = make("fresh")
    fresh.start({"cone_angle": 60.0})
    expected = fresh.run(10)
    vehicle = make("reused")
    vehicle.start({"cone_angle": 40.0, "autopilot": False})
    vehicle.run(7)
    vehicle.fmu.reset()
    vehicle.start({"cone_angle": 60.0})
    assert vehicle.run(10) == expected


def test_two_instances_with_different_cone_angles_are_independent(make):
    """beta_n 40 and 60 deg in one process, stepped alternately, each equals its own in-process run."""
    n = 20
    a, b = make("cone40"), make("cone60")
    a.start({"cone_angle": 40.0})
    b.start({"cone_angle": 60.0})
    rows_a, rows_b = [], []
    for _ in range(n):
        a.step()
        b.step()
        rows_a.append(a.outputs())
        rows_b.append(b.outputs())
    for rows, cone in ((rows_a, 40.0), (rows_b, 60.0)):
        reference = run_in_process({}, {"cone_angle": cone}, STEP, n, outputs=REAL_OUTPUTS)
        result = {"outputs": {name: [row[i] for row in rows] for i, name in enumerate(REAL_OUTPUTS)}}
        assert_trajectories_match(result, reference, 1e-9, label=f"cone {cone:g} deg: ")
    assert rows_a[-1] != rows_b[-1]
    # Paper Table 2 (computed there from eq. 5): D_n(40 deg) = 138.95 mm > D_n(60 deg) = 109.97 mm,
    # so the 40 deg cone's drag, at equal equivalent disk, differs; here only "each its own answer".


def assert_logged(instance, name, value, valid_range):
    """A message of ``instance`` (the place: its instance name) names ``name = value`` and the valid range,
    and the discarded step's message repeats it."""
    problem = f"{name} = {value!r} "
    text = "\n".join(instance.messages)
    assert any(problem in m and f"valid range {valid_range}" in m and "every step is discarded until fmi2Reset" in m
               for m in instance.messages), text
    assert any(m.startswith(f"{instance.name}: step discarded: ") and problem in m for m in instance.messages), text


# Valid ranges: supercav_fmu/interface.py (written into modelDescription.xml).
@pytest.mark.parametrize("name, value, valid_range", [("cone_angle", 500.0, "[30, 180] deg"),
                                                      ("cone_angle", math.nan, "[30, 180] deg"),
                                                      ("delta_z", math.inf, "[-20, 20] deg"),
                                                      ("gas_supply_rate", -1.0, "[0, 10] m3/s")])
def test_bad_input_gives_discard_finite_outputs_and_a_message(make, name, value, valid_range):
    vehicle = make()
    vehicle.start()
    vehicle.run(2)
    before = vehicle.outputs()
    vehicle.set(name, value)                       # a setter never fails: OK status
    with pytest.raises(FMICallException) as raised:
        vehicle.step()
    assert raised.value.status == DISCARD
    after = vehicle.outputs()
    assert all(math.isfinite(x) for x in after)
    assert after == before
    assert_logged(vehicle, name, value, valid_range)
    with pytest.raises(FMICallException) as again:  # the rejected value stops the instance until fmi2Reset
        vehicle.step()
    assert again.value.status == DISCARD


def test_bad_parameter_gives_discard_and_a_message(make):
    vehicle = make()
    vehicle.start({"mass": -5.0})
    with pytest.raises(FMICallException) as raised:
        vehicle.step()
    assert raised.value.status == DISCARD
    assert_logged(vehicle, "mass", -5.0, "[0.01, 1e+06] kg")      # interface.py: mass in [0.01, 1e6] kg


def test_a_start_with_the_cavitator_above_the_surface_is_refused_with_a_message(make):
    """initial_depth = 0 (inside its interface range [0, 1000] m) with the balanced start: the nose-up trim
    lifts the cavitator above the free surface, which the cavity refuses (UnsteadyCavity, review of
    2026-12-12). The FMU does not raise into the host: initialisation fails with a logged message naming
    initial_depth, then the cavitator depth and its valid range, every step is discarded, and a second instance in the same process
    runs normally."""
    shallow, normal = make("shallow"), make("normal")
    shallow.start({"initial_depth": 0.0})
    with pytest.raises(FMICallException) as raised:
        shallow.step()
    assert raised.value.status == DISCARD
    problem = "is above the free surface y_E = 0: the cavitator depth -cavitator_position[1] = -"
    text = "\n".join(shallow.messages)
    assert any(m.startswith("shallow: initialisation failed: ParameterError: Simulation.initialize: no start at "
                            "initial_depth = 0 m, ")
               and problem in m and "outside the valid range [0, inf] m" in m for m in shallow.messages), text
    assert any(m.startswith("shallow: step discarded: ") and problem in m for m in shallow.messages), text
    normal.start()
    rows = normal.run(2)
    assert all(math.isfinite(x) for x in rows[-1])


def test_a_parameter_changed_after_initialisation_discards_the_next_step(make):
    """FMI 2.0: a fixed parameter cannot change after initialisation. Setting one to its own value is
    accepted (a host may re-send its parameters); another value is refused like a bad input: logged with the
    value the model was built with, and the next step discarded (before, it was logged and ignored, and the
    run went on as if nothing had been asked)."""
    same, changed = make("same"), make("changed")
    for vehicle in (same, changed):
        vehicle.start({"mass": 600.0})
        vehicle.run(1)
    same.set("mass", 600.0)
    same.step()                                    # no error: the value did not change
    assert not any("mass" in m for m in same.messages), same.messages
    changed.set("mass", 700.0)                     # a setter never fails: OK status
    with pytest.raises(FMICallException) as raised:
        changed.step()
    assert raised.value.status == DISCARD
    problem = "parameter mass = 700.0 cannot change after initialisation (the model was built with 600.0"
    assert any(problem in m for m in changed.messages), changed.messages
    assert any(m.startswith("changed: step discarded: ") and problem in m for m in changed.messages), changed.messages


def test_communication_step_does_not_change_the_answer(make):
    """Fixed internal substeps: 5 steps of 0.01 s end where 1 step of 0.05 s ends."""
    fine, coarse = make("fine"), make("coarse")
    fine.start()
    coarse.start()
    fine.run(5, 0.01)
    coarse.run(1, 0.05)
    reference = {"outputs": {n: [v] for n, v in zip(REAL_OUTPUTS, fine.outputs())}}
    result = {"outputs": {n: [v] for n, v in zip(REAL_OUTPUTS, coarse.outputs())}}
    assert_trajectories_match(result, reference, 1e-9, label="0.05 s vs 5 x 0.01 s: ")
    assert not [m for m in fine.messages + coarse.messages if "not a whole number of internal steps" in m]


def test_a_communication_point_off_the_step_grid_is_logged_once(make):
    """The model steps on t0 + n h (h = internal_step, 1 ms) and stops at the nearest step: with steps of 0.0137 s
    the outputs at 0.0137 s are the model's at 0.014 s (120 m/s x 0.014 s = 1.68 m, not 1.644 m; the review of
    2026-12-13). The FMU says so once per instance, as a warning naming both times, and the step is made (OK)."""
    vehicle = make("offgrid")
    vehicle.start()
    vehicle.run(2, 0.0137)
    assert vehicle.get("distance") == pytest.approx(120.0 * 0.027, rel=1e-6)  # the nearest step to 0.0274 s
    warnings = [m for m in vehicle.messages if "not a whole number of internal steps" in m]
    assert len(warnings) == 1, vehicle.messages
    assert "communication point 0.0137 s" in warnings[0] and "nearest step, 0.014 s" in warnings[0]


def test_declared_defaults_are_the_interface_defaults(make):
    """What the FMU reports before any set equals interface.py (single source)."""
    vehicle = make()
    for variable in interface.PARAMETERS + interface.INPUTS:
        assert vehicle.get(variable.name) == variable.start


def test_a_set_call_of_the_wrong_type_discards_instead_of_failing(make):
    """fmi2SetInteger on a Real's value reference: pythonfmu raises (fmi2Fatal, and a corrupted host
    later, docs/fmi.md); the slave logs it and every step is discarded until fmi2Reset (issue 4 item 4: a non-OK
    status with a message, never a crash)."""
    vehicle = make()
    vehicle.start()
    vehicle.fmu.setInteger([vehicle.vr["delta_z"]], [3])   # delta_z is Real: no exception here
    with pytest.raises(FMICallException) as raised:
        vehicle.step()
    assert raised.value.status == DISCARD
    text = "\n".join(vehicle.messages)
    assert any(f"fmi2SetInteger of value references [{vehicle.vr['delta_z']}] failed" in m
               and f"delta_z (value reference {vehicle.vr['delta_z']}) is a Real, not an Integer" in m
               for m in vehicle.messages), text


@pytest.mark.parametrize("call, expected", [
    (lambda v: v.fmu.setReal([v.vr["depth"]], [1.0]), "depth (value reference {depth}) is an output and cannot be set"),
    (lambda v: v.fmu.setInteger([9999], [1]), "value reference 9999 is not a variable of this FMU"),
    (lambda v: v.fmu.getBoolean([v.vr["mass"]]), "mass (value reference {mass}) is a Real, not a Boolean")])
def test_a_bad_reference_is_named_in_the_message(make, call, expected):
    """The review of 2026-12-13: setting an output logged "'NoneType' object is not callable", an unknown reference
    "failed: 9999". The message names the variable and what is wrong with the call (FMI 2.0: outputs cannot be
    set; a reference of another type), and the next step is discarded as for any bad call."""
    vehicle = make()
    vehicle.start()
    call(vehicle)
    text = expected.format(**vehicle.vr)
    assert any(text in m for m in vehicle.messages), vehicle.messages
    with pytest.raises(FMICallException) as raised:
        vehicle.step()
    assert raised.value.status == DISCARD


def test_an_fmu_built_from_another_interface_says_so(fmu_path, tmp_path):
    """A host process that imported another supercav_fmu than the FMU packs registers that version's
    variables (module cache, docs/fmi.md): the slave compares them with its modelDescription.xml and,
    when they differ, discards every step with a message naming the first difference. Simulated here
    by renaming one variable in a copy of the FMU's modelDescription.xml."""
    import shutil

    unzipped = tmp_path / "fmu"
    shutil.copytree(extract(str(fmu_path)), unzipped)
    description = unzipped / "modelDescription.xml"
    text = description.read_text(encoding="utf-8")
    assert text.count('name="mass"') == 1
    description.write_text(text.replace('name="mass"', 'name="mass_renamed"'), encoding="utf-8")
    log = []
    fmu_driver._LOG_SINK["messages"] = log
    try:
        instance = Instance(fmu_path, str(unzipped), "stale", log)
        instance.start()
        with pytest.raises(FMICallException) as raised:
            instance.step()
        assert raised.value.status == DISCARD
        joined = "\n".join(instance.messages)
        assert any("modelDescription.xml declares" in m
                   and "'mass_renamed parameter Real' against 'mass parameter Real'" in m
                   for m in instance.messages), joined
        instance.close()
    finally:
        fmu_driver._LOG_SINK["messages"] = None


def test_model_running_says_whether_the_model_steps(make):
    """The Boolean output model_running (interface.SLAVE_OUTPUTS): a host running with logging off (fmpy's
    default) read rows of zeros after a refused start value, with an OK status and no message (new-user review,
    2026-12-12). Reference: the slave's status: true after a good initialisation and while it steps; false after
    a refused value, at the step the model stops at (the surface, paper section 8), and again true once an FMU
    state from before the stop is restored. Tolerance: exact (a Boolean)."""
    good, refused, surfacing = make("good"), make("refused"), make("surfacing")
    good.start()
    assert good.get("model_running")
    good.run(3)
    assert good.get("model_running")
    good.fmu.terminate()  # FMI 2.0: no step after fmi2Terminate (until fmi2Reset)
    assert not good.get("model_running")

    refused.start({"cone_angle": 500.0})  # outside [30, 180] deg: rejected, initialisation not made
    assert not refused.get("model_running")
    assert refused.get("depth") == 0.0  # the outputs were never set: model_running says why
    with pytest.raises(FMICallException):
        refused.step()
    assert not refused.get("model_running")

    # 0.3 m below the surface with a climbing command (tests/unit/test_dynamics.py: the cavitator at the surface
    # at t = 0.088 s, since 2026-12-13; the mass centre at 0.140 s before)
    surfacing.start({"initial_depth": 0.3, "autopilot": False, "internal_step": 1e-3})
    surfacing.set("delta_z", 5.0)
    state = surfacing.fmu.getFMUstate()  # fmi2Boolean reads as an int (1 / 0)
    with pytest.raises(FMICallException):
        for _ in range(100):
            surfacing.step()
            assert surfacing.get("model_running")
    assert not surfacing.get("model_running")
    assert surfacing.time == pytest.approx(0.08)  # the step from 0.08 s was discarded: it reaches t = 0.088 s
    surfacing.fmu.setFMUstate(state)
    surfacing.time = 0.0
    assert surfacing.get("model_running")
    surfacing.step()


def test_model_running_is_in_fmpys_result_of_a_refused_start(fmu_path):
    """fmpy.simulate_fmu with logging off (its default) of a refused start value: the result rows are zeros (no
    model output was ever set) and model_running is false in every row, which is what tells them from a result."""
    import fmpy

    result = fmpy.simulate_fmu(str(fmu_path), start_values={"cone_angle": 500.0}, stop_time=0.05,
                               output_interval=0.01)
    assert len(result) >= 1
    assert not result["model_running"].any()
    assert (result["depth"] == 0.0).all()


def test_model_running_is_false_before_initialisation_after_a_rejected_value_and_after_reset(make):
    """The other cases of model_running's definition (interface.py: false before a successful initialisation;
    docs/fmu-interface.md: false after a refused value): read in initialisation mode, before any model exists;
    read right after an input outside its range is rejected mid-run (the instance records the problem, the
    stop comes at the next fmi2DoStep, but the next step cannot be made: false already); after fmi2Reset
    (pythonfmu re-creates the slave: not initialised) and true again after a new initialisation. Reference:
    the slave's status (_running); exact (a Boolean). Review of 2026-12-12: none of these was read before."""
    vehicle = make("statuses")
    vehicle.fmu.setupExperiment(startTime=0.0)
    vehicle.fmu.enterInitializationMode()
    assert not vehicle.get("model_running")  # no Simulation yet
    vehicle.fmu.exitInitializationMode()
    assert vehicle.get("model_running")
    vehicle.run(2)
    vehicle.set("cone_angle", 500.0)  # outside [30, 180] deg: rejected, every later step discarded
    assert not vehicle.get("model_running")
    with pytest.raises(FMICallException) as raised:
        vehicle.step()
    assert raised.value.status == DISCARD and not vehicle.get("model_running")
    vehicle.fmu.reset()
    assert not vehicle.get("model_running")
    vehicle.start()
    assert vehicle.get("model_running")
    vehicle.run(1)
    assert vehicle.get("model_running")


def test_the_sized_cavitator_diameter_is_an_output(make):
    """The review of 2026-12-13: the D_n the FMU sizes by eq. (5) (the equivalent 70 mm disk at 40 deg) could not be
    read, the parameter cavitator_diameter reading 0 (its "size it" value). Reference: the in-process Simulation's
    cavitator (1e-12) and docs/physics-cavitator.md's D_n(40 deg) = 138.944 mm (0.1 mm); with the parameter set, its
    value."""
    from supercav_fmu.simulation import Simulation

    vehicle = make("sized")
    vehicle.start()
    sim = Simulation.from_parameters({})
    sim.initialize()
    assert vehicle.get("cavitator_base_diameter") == pytest.approx(sim.cavitator.base_diameter, rel=1e-12)
    assert vehicle.get("cavitator_base_diameter") == pytest.approx(0.1389, abs=1e-4)
    assert vehicle.get("cavitator_diameter") == 0.0
    given = make("given")
    given.start({"cavitator_diameter": 0.12})
    assert given.get("cavitator_base_diameter") == 0.12


def test_outputs_are_calculated_in_initialization_mode(make):
    """Outputs are declared initial="calculated" (FMI 2.0 section 2.2.7): read in Initialization Mode, after the
    values are set, they are the model's at initialisation, not the 0 they read until the review of 2026-12-13.
    Reference: the in-process Simulation with the same values (1e-12); a value changed in Initialization Mode is
    followed at the next read; a read of a parameter builds nothing (no time spent, no log); a start that cannot be
    built (cone angle 87 deg, no balance near beta_cr) leaves the outputs at 0 there and is logged at
    fmi2ExitInitializationMode, as before."""
    from supercav_fmu.simulation import Simulation

    vehicle = make("initmode")
    vehicle.fmu.setupExperiment(startTime=0.0)
    vehicle.fmu.enterInitializationMode()
    assert vehicle.get("mass") == 600.0 and vehicle.messages == []
    sim = Simulation.from_parameters({})
    sim.initialize()
    expected = sim.outputs()
    for name in ("depth", "speed", "pitch", "cavity_length", "cavitator_base_diameter"):
        assert vehicle.get(name) == pytest.approx(expected[name], rel=1e-12, abs=1e-12), name
    vehicle.set("initial_depth", 5.0)
    assert vehicle.get("depth") == pytest.approx(5.0, rel=1e-12)
    vehicle.fmu.exitInitializationMode()
    assert vehicle.get("depth") == pytest.approx(5.0, rel=1e-12)
    vehicle.step()
    assert vehicle.get("distance") == pytest.approx(120.0 * STEP, rel=1e-9)

    refused = make("initfail")
    refused.fmu.setupExperiment(startTime=0.0)
    refused.fmu.enterInitializationMode()
    refused.set("cone_angle", 87.0)
    assert refused.get("depth") == 0.0 and refused.messages == []
    refused.fmu.exitInitializationMode()
    assert any("initialisation failed" in m for m in refused.messages), refused.messages


def test_a_failed_initialisation_leaves_no_provisional_outputs(make):
    """A second audit of 2026-12-13: outputs read in Initialization Mode (a provisional model: depth 10 m, speed 120
    m/s) stayed after a later value made fmi2ExitInitializationMode fail, while fmu-interface.md says every output is
    at the placeholder 0 when the model never ran. Reference: that statement; exact 0 after the failed exit."""
    vehicle = make("initlater")
    vehicle.fmu.setupExperiment(startTime=0.0)
    vehicle.fmu.enterInitializationMode()
    assert vehicle.get("depth") == pytest.approx(10.0) and vehicle.get("speed") == pytest.approx(120.0)
    vehicle.set("cone_angle", 87.0)  # no balance near beta_cr: the exit fails
    vehicle.fmu.exitInitializationMode()
    assert any("initialisation failed" in m for m in vehicle.messages), vehicle.messages
    assert vehicle.get("depth") == 0.0 and vehicle.get("speed") == 0.0
