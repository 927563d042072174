"""The cavity an RK4 stage sees, and the lift a new section takes (the time loop of 2026-12-14).

Reference: Logvinovich's principle as the model applies it ([P] section 4, eq. (7)): every section expands where it
was born under its own pressure difference, and a section takes the cavitator lift at its birth for the axis bend of
eq. (9). Until 2026-12-14 the RK4 stages saw the snapshot of the step's start moved along the path with the cavitator
(exact in steady motion only) and the new section took the lift of the step's start; docs/vehicle.md "The step of the
section 7 runs" has what that did to the section 7 open loops (the disk's max |H - H0| over 500 m 116 mm at 1 ms
against 1477 mm at 0.1 ms).
"""

from __future__ import annotations

import numpy as np
import pytest

from supercav_fmu import cavity_unsteady
from supercav_fmu import dynamics as dynamics_module
from supercav_fmu.simulation import Simulation

_LIFT = cavity_unsteady._F["lift_coefficient"]


def _balanced(cone_angle=40.0, **parameters):
    simulation = Simulation.from_parameters({"autopilot": False, **parameters})
    simulation.set_inputs({"cone_angle": cone_angle})
    simulation.initialize()
    return simulation


@pytest.mark.parametrize("depth_at_centre", [False, True])
def test_the_stage_query_reads_the_sections_aged_by_the_section_law(depth_at_centre):
    """A query with a stage cavitator of tau (cavity_unsteady.stage_cavitator, its position unmoved) at time t + tau
    equals the query of the snapshot aged in place by _age_sections over tau (the step's formula, eq. (7) with p_c
    held: S + dS/dt tau - k dp tau^2 / (2 rho)) with the stored cavitator: radius to 1e-12 relative at points along
    the body (both pressure-depth choices); tau = 0 is the snapshot itself. A pressure 2 kPa above the one the cavity
    was laid with makes the ages differ from a translation."""
    simulation = _balanced()
    cavity = simulation.cavity
    block = cavity._sections[:, cavity._start:cavity._end]
    pressure = simulation.cavity_pressure() + 2000.0
    tau, time = 5e-4, float(cavity.time)
    water = simulation.water
    rho, gravity, p_atm = water.density, water.gravity, water.atmospheric_pressure
    stage = cavity_unsteady.stage_cavitator(cavity._cavitator, (0.0, 0.0, 0.0), tau, pressure, rho, gravity, p_atm,
                                            depth_at_centre)
    aged = np.ascontiguousarray(block).copy()
    cavity_unsteady._age_sections(aged, tau, time, pressure, rho, gravity, p_atm, depth_at_centre)
    nose = simulation.dynamics.cavitator_position(simulation.state)
    axis = simulation.state[3:6] / np.linalg.norm(simulation.state[3:6])
    differs = 0
    for distance in np.linspace(0.3, 5.0, 25):
        point = nose - distance * axis + np.array([0.0, -0.01, 0.0])
        staged = cavity_unsteady._query_point(block, stage, time + tau, *point)
        reference = cavity_unsteady._query_point(aged, cavity._cavitator, time + tau, *point)
        assert staged[0] == pytest.approx(reference[0], rel=1e-12)
        untouched = cavity_unsteady._query_point(block, cavity._cavitator, time + tau, *point)
        differs += untouched[0] != pytest.approx(reference[0], rel=1e-9)
    assert differs > 20
    snapshot = cavity_unsteady.stage_cavitator(cavity._cavitator, (0.0, 0.0, 0.0), 0.0, pressure, rho, gravity, p_atm,
                                               depth_at_centre)
    assert cavity_unsteady._query_point(block, snapshot, time, *nose) == cavity_unsteady._query_point(
        block, cavity._cavitator, time, *nose)


@pytest.mark.parametrize("stage_time", [1e-3, 2e-3])
def test_in_steady_motion_the_aged_cavity_is_the_cavity_moved_with_the_cavitator(stage_time):
    """At the 40 deg balance (steady horizontal motion, the cavity laid steady with sections V h apart, h = 1 ms): the
    loads at the state moved along the path by V tau against the sections aged by tau (the frontal part moved with the
    cavitator) equal those against the snapshot moved by V tau (the earlier time loop, exact in steady motion): to
    1e-9 of the largest load (the planing force, about 1.4 kN; the totals are zero at the balance), for tau a whole number of steps (the section law is quadratic in time and the query's
    Hermite interpolation exact for it). At tau = h / 2 the query points fall half a spacing elsewhere between the
    sections, and the centres' linear interpolation (eq. (10)'s x^2 bend, about 1e-6 m over 0.12 m) moves the
    transom's planing force by 2.2 N of 1412 N (measured 2026-12-14): the discretisation, not a difference of model.
    The rotary angle is the balance's (``delta_z_from_balance``), so that the cavitator lift of the moved state is the
    one the cavity was laid with (eq. (9)'s axis lift "current" is the stage state's since 2026-12-14)."""
    simulation = _balanced(delta_z_from_balance=True)
    dynamics = simulation.dynamics
    state = simulation.state.copy()
    speed = float(np.linalg.norm(state[3:6]))
    path = state[3:6] / speed
    moved = state.copy()
    moved[0:3] += speed * stage_time * path
    shift = speed * stage_time * path
    controls = simulation.controls(simulation.state)
    pressure = simulation.cavity_pressure()
    inputs = dynamics._kernel_inputs(controls, simulation.cavity, pressure)
    aged = np.array(dynamics_module._loads_entry_stage(moved, *inputs, shift, stage_time))
    translated = np.array(dynamics_module._loads_entry(moved, *inputs, shift))
    scale = max(abs(translated[6]), abs(translated[12]))      # the cavitator drag, the planing force [N]
    assert scale > 1e3                                        # (at the balance the totals are zero)
    np.testing.assert_allclose(aged[:6], translated[:6], rtol=0.0, atol=1e-9 * scale)
    np.testing.assert_allclose(aged[12], translated[12], rtol=1e-9)
    assert aged[14] == pytest.approx(translated[14], abs=1e-9)       # the transom's immersion [m]


def test_off_steady_the_stage_sees_the_sections_aged_not_moved():
    """With a cavity pressure 2 kPa above the laid one (the sections then shrink in place), the stage's transom
    immersion differs from the translated snapshot's: the two treatments are not the same model off the steady state
    (the difference is -k dp tau^2 / (2 rho) in every area, about 5e-5 of the transom section's at tau = 1 ms)."""
    simulation = _balanced()
    dynamics = simulation.dynamics
    state = simulation.state.copy()
    speed = float(np.linalg.norm(state[3:6]))
    shift = 1e-3 * state[3:6]
    moved = state.copy()
    moved[0:3] += shift
    inputs = dynamics._kernel_inputs(simulation.controls(state), simulation.cavity, simulation.cavity_pressure() + 2e3)
    aged = dynamics_module._loads_entry_stage(moved, *inputs, shift, 1e-3)
    translated = dynamics_module._loads_entry(moved, *inputs, shift)
    assert speed > 100.0 and abs(aged[14] - translated[14]) > 1e-8


@pytest.mark.parametrize("rig", [False, True])
def test_a_new_section_takes_the_cavitator_lift_at_its_birth(rig):
    """eq. (9) with Logvinovich's principle: the section born at the end of a step carries the cavitator's c_y at the
    step's end state (to 1e-12), not at its start (the lag of one step until 2026-12-14; with a pitch rate of 0.05
    rad/s the two differ by more than 1e-7)."""
    if rig:
        from validation.rig import rig_inputs, rig_parameters
        from validation.tank_data import load_rig_assumptions, load_tank_test

        rig_assumptions, tank = load_rig_assumptions(), load_tank_test()
        simulation = Simulation.from_parameters(rig_parameters(rig_assumptions, tank, start_pitch_deg=2.0,
                                                               towing_speed=8.5))
        simulation.set_inputs(rig_inputs(rig_assumptions, tank, cone_angle_deg=40.0))
        simulation.initialize()
    else:
        simulation = _balanced()
        simulation.set_inputs({"delta_z": -3.0})
        simulation.seed_pitch_rate(0.05)
    controls = simulation.controls(simulation.state)
    pressure = simulation.cavity_pressure()
    start = simulation.dynamics.loads(simulation.state, controls, simulation.cavity, pressure)
    simulation.step()
    cavity = simulation.cavity
    born = cavity._sections[_LIFT, cavity._end - 1]
    at_end, _ = simulation.dynamics.cavitator_lift(simulation.state, controls, cavity, pressure)
    assert born == pytest.approx(at_end, rel=1e-12, abs=1e-15)
    assert abs(born - start.cavitator_lift_coefficient) > 1e-7


def _one_step(simulation):
    """One step of ``simulation`` (p_c held) and what the stage tests compare: the dynamics, the start's controls and
    p_c, a copy of the start's cavity and its kernel inputs, the end state, the cavitator's advance along the start's
    path (the stage shift) and the step h."""
    dynamics = simulation.dynamics
    assert simulation.cavity.lift_offset == "current"
    state, h = simulation.state.copy(), simulation.settings.internal_step
    controls = simulation.controls(state)
    pressure = simulation.cavity_pressure()
    start_cavity = simulation.cavity.copy()
    inputs = dynamics._kernel_inputs(controls, start_cavity, pressure)
    simulation.step()
    end = simulation.state.copy()
    assert simulation.cavity_pressure() == pressure
    point_0 = dynamics.cavitator_position(state)
    velocity_0 = dynamics.cavitator_velocity(state)
    path_0 = velocity_0 / np.linalg.norm(velocity_0)
    shift = float((dynamics.cavitator_position(end) - point_0) @ path_0) * path_0
    return dynamics, controls, pressure, start_cavity, inputs, end, shift, h


def _without_stage_lift(inputs):
    """Kernel inputs with the stages' own-lift request off (``step_values[7]`` = 0): the step start's axis offsets."""
    held = list(inputs)
    held[4] = inputs[4].copy()
    held[4][7] = 0.0
    return held


def _after_a_delta_z_jump():
    """The 40 deg vehicle (p_c held) whose first step follows a delta_z jump from the balance to -3 deg with a 0.5
    rad/s pitch-rate seed."""
    simulation = _balanced(cavity_pressure_mode=1)
    simulation.set_inputs({"delta_z": -3.0})
    simulation.seed_pitch_rate(0.5)
    return simulation


@pytest.mark.parametrize("rig", [False, True])
def test_the_stage_at_the_step_end_sees_the_axis_the_step_gives_the_cavity(rig):
    """eq. (9) applied quasi-steadily (``cavity_axis_lift`` = 1, the cavity's ``lift_offset="current"``, the default):
    at every instant the whole axis is bent by the cavitator lift of that instant, and a step's end gives every section
    the new section's offsets. An RK4 stage must see the same: the loads at the end state against the start's snapshot
    aged and moved to t + h (``_loads_entry_stage``, the fourth stage's cavity) equal the loads at the end state against
    the advanced cavity: the transom immersion to 1e-12 m, the planing force to 1e-9 (relative; measured 2026-12-14:
    equal to the bit, and 5e-15). Until 2026-12-14 the stages read the offsets of the step's start (a zero-order hold
    of the lift over the step, the section 7 open loops' first-order error, docs/vehicle.md "The step of the section 7
    runs"); the step values with the stage request off (``step_values[7]`` = 0) give that and must differ by more than
    1e-7 m here (measured: 18.9 mm on the vehicle, whose first step follows a delta_z jump from the balance's 0.83 deg
    to -3 deg with a 0.5 rad/s pitch-rate seed, and 0.086 mm on the rig pitching 2 deg off its trim). p_c held
    (``cavity_pressure_mode`` 1) so that both cavities have the same pressure."""
    if rig:
        from validation.rig import rig_inputs, rig_parameters
        from validation.tank_data import load_rig_assumptions, load_tank_test

        rig_assumptions, tank = load_rig_assumptions(), load_tank_test()
        parameters = rig_parameters(rig_assumptions, tank, start_pitch_deg=2.0, towing_speed=8.5)
        simulation = Simulation.from_parameters({**parameters, "cavity_pressure_mode": 1})
        simulation.set_inputs(rig_inputs(rig_assumptions, tank, cone_angle_deg=40.0))
        simulation.initialize()
    else:
        simulation = _after_a_delta_z_jump()
    dynamics, controls, pressure, _, inputs, end, shift, h = _one_step(simulation)
    staged = dynamics_module._loads_entry_stage(end, *inputs, shift, h)
    advanced = dynamics._load_values(end, controls, simulation.cavity, pressure)
    assert staged[14] == pytest.approx(advanced[14], rel=0.0, abs=1e-12)
    assert staged[12] == pytest.approx(advanced[12], rel=1e-9, abs=1e-9)
    start_offsets = dynamics_module._loads_entry_stage(end, *_without_stage_lift(inputs), shift, h)
    assert abs(start_offsets[14] - advanced[14]) > 1e-7


def test_a_half_step_stage_bends_the_axis_with_its_own_state_lift():
    """The RK4 stages at t = h/2 (not only the one at t = h) see the axis of eq. (9) bent by their own state's cavitator
    lift (``cavity_axis_lift`` = 1, ``lift_offset="current"``; docs/vehicle.md "The step of the section 7 runs" item 3).
    Reference, built independently of the stage path (``set_stage_lift_offsets``, ``_stage_centre``): a copy of the
    step start's cavity whose living sections and stored cavitator take the eq. (9)-(10) offset vectors of that state
    (``_offset_vectors`` of its c_y, lift direction in earth axes, sigma at the cavitator depth with the step's p_c, the
    cavitator speed), as ``_advance_sections`` writes them at a step's end, queried as a stage without the request
    (``step_values[7]`` = 0): the transom immersion equal to 1e-12 m and the planing force to 1e-9 (relative; measured
    in a review of 2026-12-14: 0 m and 0 N apart). The snapshot's own offsets must be more than 1e-7 m off (so a
    variant that bends the axis at t = h only fails: measured, it leaves the 40 deg Fig. 9 a open loop at 214.8 mm at
    1 ms against 281.0 mm). The state is the step's end after the delta_z jump of
    :func:`test_the_stage_at_the_step_end_sees_the_axis_the_step_gives_the_cavity`; p_c held."""
    simulation = _after_a_delta_z_jump()
    dynamics, controls, pressure, start_cavity, inputs, stage_state, shift, h = _one_step(simulation)
    staged = dynamics_module._loads_entry_stage(stage_state, *inputs, shift, 0.5 * h)

    water = simulation.water
    c_y, lift_direction = dynamics.cavitator_lift(stage_state, controls, start_cavity, pressure)
    speed = float(np.linalg.norm(dynamics.cavitator_velocity(stage_state)))
    depth = -float(dynamics.cavitator_position(stage_state)[1])
    sigma = 2.0 * (water.atmospheric_pressure + water.density * water.gravity * depth - pressure) / (
        water.density * speed ** 2)
    _, sqrt_cx0, _, gamma = start_cavity.cone_parameters(cavity_unsteady._cone(controls.cone_angle, "test"))
    offsets = cavity_unsteady._offset_vectors(float(simulation.cavitator.base_diameter), gamma, sqrt_cx0, sigma, speed,
                                              water.gravity, float(c_y), tuple(float(c) for c in lift_direction))
    bent = start_cavity.copy()
    block = bent._sections[:, bent._start:bent._end]
    o0, o1 = cavity_unsteady._O0X, cavity_unsteady._O1X
    for k in range(3):
        block[o0 + k, :] = offsets[0][k]
        block[o1 + k, :] = offsets[1][k]
    first = cavity_unsteady.CAVITATOR_FIELDS.index("offset0_x")
    bent._cavitator[first:first + 9] = np.concatenate(offsets)
    held = _without_stage_lift(dynamics._kernel_inputs(controls, bent, pressure))
    reference = dynamics_module._loads_entry_stage(stage_state, *held, shift, 0.5 * h)
    assert staged[14] == pytest.approx(reference[14], rel=0.0, abs=1e-12)
    assert staged[12] == pytest.approx(reference[12], rel=1e-9, abs=1e-9)
    snapshot = _without_stage_lift(inputs)
    assert abs(dynamics_module._loads_entry_stage(stage_state, *snapshot, shift, 0.5 * h)[14] - reference[14]) > 1e-7


def test_the_compiled_step_is_the_python_step_of_the_stage_cavity():
    """The vehicle's compiled RK4 step (``dynamics._rk4_in_cavity``: the sections aged to the stage times 0, h/2, h,
    the stage chosen from t) and a Python RK4 step (``rigid_body.rk4_step``) whose stages take
    ``VehicleDynamics.loads(stage_time=t - t_n, cavity_shift=...)``, as the rig's ``Simulation._rig_rk4_step`` does,
    are one model: the same new state to 1e-12 (relative; measured 2026-12-14: equal to the bit), and the same end lift.
    The state is off-steady (60 deg open loop, 0.05 rad/s seed, delta_z 4.3 deg, after 0.3 s) and p_c 300 Pa above the
    gas's, so that the aged sections differ from the translated snapshot of the earlier loop (checked: more than
    1e-9 apart), and a stage that read the wrong block would show."""
    from supercav_fmu.rigid_body import rk4_step

    simulation = _balanced(60.0)
    simulation.set_inputs({"delta_z": 4.3})
    simulation.seed_pitch_rate(0.05)
    simulation.advance_to(0.3)
    dynamics, cavity = simulation.dynamics, simulation.cavity
    state, h = simulation.state.copy(), simulation.settings.internal_step
    controls = simulation.controls(state)
    pressure = simulation.cavity_pressure() + 300.0
    compiled, _, _, end_lift = dynamics.rk4_step_in_cavity_values(state, h, controls, cavity, pressure)
    point_0 = dynamics.cavitator_position(state)
    velocity_0 = dynamics.cavitator_velocity(state)
    path_0 = velocity_0 / np.linalg.norm(velocity_0)

    def python_step(stage_times):
        def derivative(t, y):
            advance = float((dynamics.cavitator_position(y) - point_0) @ path_0)
            loads = dynamics.loads(y, controls, cavity, pressure, cavity_shift=advance * path_0,
                                   stage_time=(t - simulation.time) if stage_times else None)
            return dynamics.rigid_body.derivative(y, loads.force_earth, loads.moment_body)
        return rk4_step(derivative, simulation.time, state, h)

    python = python_step(True)
    scale = np.abs(state) + 1.0
    np.testing.assert_allclose(compiled / scale, python / scale, rtol=0.0, atol=1e-12)
    c_y, direction = dynamics.cavitator_lift(compiled, controls, cavity, pressure)
    assert end_lift[0] == pytest.approx(c_y, rel=1e-12, abs=1e-15)
    np.testing.assert_allclose(end_lift[1:], direction, rtol=0.0, atol=1e-12)
    assert np.abs((compiled - python_step(False)) / scale).max() > 1e-9


def test_the_rigs_step_asks_for_the_cavity_of_each_stage_time():
    """The rig's Python step (``Simulation._rig_rk4_step``) evaluates its four RK4 stages against the cavity of the
    stage times 0, h/2, h/2, h after the step's start (``VehicleDynamics.loads(stage_time=...)``, the model of
    :func:`test_the_compiled_step_is_the_python_step_of_the_stage_cavity`), at whatever time the step starts; to 1e-15
    s (the rounding of t - t_n)."""
    from validation import rig_energy
    from validation.rig import rig_inputs, rig_parameters
    from validation.tank_data import load_rig_assumptions, load_tank_test

    rig_assumptions, tank = load_rig_assumptions(), load_tank_test()
    simulation = Simulation.from_parameters(rig_parameters(rig_assumptions, tank, start_pitch_deg=2.0, towing_speed=8.5))
    simulation.set_inputs(rig_inputs(rig_assumptions, tank, cone_angle_deg=40.0))
    simulation.initialize()
    h = simulation.settings.internal_step
    with rig_energy.recorded_stage_loads(simulation, lambda *arguments: arguments[-1]) as calls:
        for _ in range(3):
            calls.clear()
            simulation.step()
            np.testing.assert_allclose([call[-1] for call in calls], [0.0, 0.5 * h, 0.5 * h, h], rtol=0.0,
                                       atol=1e-15)
