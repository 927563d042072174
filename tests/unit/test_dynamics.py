"""Unit tests of the vehicle's equations of motion, balancing, autopilot and simulation object.

References are the model's own definitions (docs/vehicle.md, docs/architecture.md) and exact
mechanics; the paper's numbers are tested in tests/acceptance.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from supercav_fmu.autopilot import DepthStabilizer, law_for_cone_angle
from supercav_fmu.balancing import balance, level_state
from supercav_fmu.cavitator import Cavitator
from supercav_fmu.checks import ParameterError
from supercav_fmu.dynamics import Controls, VehicleDynamics
from supercav_fmu import simulation
from supercav_fmu.simulation import Simulation, SimulationStop
from supercav_fmu.vehicle import Vehicle
from supercav_fmu.water import Water

WATER = Water()
SPEED, DEPTH, SIGMA, SPACING = 120.0, 10.0, 0.02, 0.12


def dynamics_for(cone_deg, vehicle=Vehicle(), axes="body"):
    cavitator = Cavitator.equivalent_to_disk(vehicle.equivalent_disk_diameter, math.radians(cone_deg),
                                             on_out_of_range="clip")
    return VehicleDynamics(vehicle, WATER, cavitator, cavitator_force_axes=axes)


@pytest.fixture(scope="module")
def balanced_40():
    dynamics = dynamics_for(40.0)
    result = balance(dynamics, math.radians(40.0), SPEED, DEPTH, SIGMA, SPACING)
    return dynamics, result


def test_balance_zeroes_vertical_force_and_pitching_moment(balanced_40):
    """Section 6 definition: at the balance the sum of the forces (vertical; the thrust takes the
    axial one) and of the moments about the mass centre vanish: residuals < 1e-6 N and N m."""
    dynamics, result = balanced_40
    state = level_state(DEPTH, SPEED, result.pitch)
    controls = Controls(delta_z=result.delta_z, cone_angle=math.radians(40.0))
    cavity, pressure = dynamics.steady_cavity(state, controls, SIGMA, SPACING)
    loads = dynamics.loads(state, controls, cavity, pressure)
    assert abs(loads.force_earth[1]) < 1e-6
    assert abs(loads.moment_body[2]) < 1e-6
    assert abs(loads.force_earth[0]) < 1e-6  # the thrust holds the speed
    assert loads.wall_contact == 1  # planing on the lower wall
    # weight carried by the cavitator lift, the planing force and the horizontal fins (vehicle.py:
    # cross of four fins); thrust, drag and the small angles give the remaining ~1 %
    assert loads.fin_force_body[1] > 0.0
    assert loads.planing_force + loads.cavitator_lift + loads.fin_force_body[1] == pytest.approx(600 * 9.81, rel=0.01)


def test_cavitator_force_in_body_axes_is_axial_drag_plus_normal_lift(balanced_40):
    """docs/vehicle.md: with cavitator_force_axes='body' the drag c_x acts along -x_b and the lift c_y
    normal to x_b."""
    dynamics, result = balanced_40
    state = level_state(DEPTH, SPEED, result.pitch)
    controls = Controls(delta_z=result.delta_z, cone_angle=math.radians(40.0))
    cavity, pressure = dynamics.steady_cavity(state, controls, SIGMA, SPACING)
    loads = dynamics.loads(state, controls, cavity, pressure)
    velocity_b = np.array([SPEED * math.cos(result.pitch), -SPEED * math.sin(result.pitch), 0.0])
    cav = dynamics.cavitator.loads(velocity_b, SIGMA, result.delta_z, 0.0, WATER)
    force = dynamics._cavitator_force_body(cav)
    assert loads.cavitator_drag == pytest.approx(cav.drag, rel=1e-9)  # the loads evaluate the same inflow
    assert force[0] == pytest.approx(-cav.drag, rel=1e-12)
    assert force[1] == pytest.approx(abs(cav.lift), rel=1e-4)
    assert force[2] == 0.0


def test_flow_axes_option_changes_the_balance():
    """The 'flow' resolution adds the drag's moment arm: its balanced delta_z* differs."""
    body = balance(dynamics_for(40.0), math.radians(40.0), SPEED, DEPTH, SIGMA, SPACING)
    flow = balance(dynamics_for(40.0, axes="flow"), math.radians(40.0), SPEED, DEPTH, SIGMA, SPACING)
    assert abs(body.delta_z - flow.delta_z) > math.radians(0.05)


def test_no_planing_force_when_the_transom_is_clear():
    """With the pitch at zero the transom lies inside the 40 deg cone's cavity: no contact, no force."""
    dynamics = dynamics_for(40.0)
    state = level_state(DEPTH, SPEED, 0.0)
    controls = Controls(delta_z=0.0, cone_angle=math.radians(40.0))
    cavity, pressure = dynamics.steady_cavity(state, controls, SIGMA, SPACING)
    loads = dynamics.loads(state, controls, cavity, pressure)
    assert loads.planing_force == 0.0 and loads.wall_contact == 0 and loads.immersion < 0.0


def test_pivot_derivative_keeps_the_pivot_fixed_in_the_towed_frame():
    """Rig mode: with the pivot 0.4 m ahead of the mass centre, the velocity derivative is that of a
    point on a body rotating about the pivot: a = alpha x d + omega x (omega x d)."""
    dynamics = dynamics_for(40.0)
    state = level_state(DEPTH, SPEED, math.radians(1.0))
    state[12] = 0.3  # pitch rate [rad/s]
    pivot_b = np.array([0.4, 0.0, 0.0])
    from supercav_fmu.dynamics import Loads

    zero = np.zeros(3)
    loads = Loads(np.array([0.0, -100.0, 0.0]), np.array([0.0, 0.0, 50.0]), 0, 0, 0, zero, 0, 0, 0, zero, 0, 0, 0)
    derivative = dynamics.pivot_derivative(state, loads, pivot_b)
    inertia = 900.0 + 600.0 * 0.4 ** 2
    rot = np.array([[math.cos(math.radians(1)), -math.sin(math.radians(1)), 0],
                    [math.sin(math.radians(1)), math.cos(math.radians(1)), 0], [0, 0, 1]])
    force_b = rot.T @ np.array([0.0, -100.0, 0.0])
    moment = 50.0 + np.cross(-pivot_b, force_b)[2]
    assert derivative[12] == pytest.approx(moment / inertia, rel=1e-12)
    alpha = derivative[12]
    d = -pivot_b
    expected_b = np.cross([0, 0, alpha], d) + np.cross([0, 0, 0.3], np.cross([0, 0, 0.3], d))
    assert np.allclose(derivative[3:6], rot @ expected_b, rtol=1e-12, atol=1e-12)
    assert derivative[10] == derivative[11] == 0.0



def test_pivot_inertia_is_the_parallel_axis_term_about_z_b():
    """I_P = I_zz + m (d_x^2 + d_y^2) about the pivot's z_b axis (parallel axes): the section 5 vehicle's I_z = 900
    kg m^2, m = 600 kg; an offset along z_b (parallel to the axis) adds nothing (exact to round-off)."""
    dynamics = dynamics_for(40.0)
    assert dynamics.pivot_inertia(np.array([0.4, 0.0, 0.0])) == pytest.approx(900.0 + 600.0 * 0.16, rel=1e-15)
    assert dynamics.pivot_inertia(np.array([0.3, -0.4, 0.7])) == pytest.approx(900.0 + 600.0 * 0.25, rel=1e-15)

# ----------------------------------------------------------------------------------------------
def test_law_choice_by_the_sign_of_the_lift_slope():
    """Section 7: law (16) for beta_n > beta_cr, law (17) for beta_n < beta_cr = 86.85 deg."""
    assert law_for_cone_angle(math.radians(40.0)) == 17
    assert law_for_cone_angle(math.radians(86.0)) == 17
    assert law_for_cone_angle(math.radians(87.5)) == 16
    assert law_for_cone_angle(math.pi) == 16


def test_law_17_reverses_every_feedback_sign():
    """(17) = (16) with every feedback term's sign reversed, around delta_z*."""
    common = dict(delta_z_balanced=0.01, pitch_balanced=0.005, k1=2.0, k2=5.0, k3=10.0, reference_length=5.0)
    law16, law17 = DepthStabilizer(law=16, **common), DepthStabilizer(law=17, **common)
    for args in [(0.3, 0.008, 0.02, 120.0), (-0.1, 0.0, -0.05, 120.0)]:
        d16, d17 = law16.command(*args), law17.command(*args)
        assert d16 - 0.01 == pytest.approx(-(d17 - 0.01), rel=1e-12)
    # dimensionless: y / L [1], angles [rad]: 0.5 m above the path -> k1 * 0.1 rad
    assert law16.command(0.5, 0.005, 0.0, 120.0) == pytest.approx(0.01 + 2.0 * 0.1, rel=1e-12)


# ----------------------------------------------------------------------------------------------
def test_from_parameters_rejects_bad_values_with_name_value_range():
    with pytest.raises(ParameterError, match=r"mass = -1.0 is outside the valid range"):
        Simulation.from_parameters({"mass": -1.0})
    with pytest.raises(ParameterError, match="initial_speed = nan is not finite"):
        Simulation.from_parameters({"initial_speed": float("nan")})
    with pytest.raises(ParameterError, match="unknown parameter 'massa'"):
        Simulation.from_parameters({"massa": 1.0})
    # a cavitator below the smallest the interface admits (its equivalent disk, 5 mm) but not 0 (derived):
    # found by the FMU fuzz test, where 5e-324 m made eq. (6) divide 0 by 0
    with pytest.raises(ParameterError, match=r"cavitator_diameter = 5e-324 is outside the valid range: 0 \(derived"):
        Simulation.from_parameters({"cavitator_diameter": 5e-324})
    assert Simulation.from_parameters({"cavitator_diameter": 0.05}).vehicle.cavitator_diameter == 0.05
    sim = Simulation.from_parameters({})
    with pytest.raises(ParameterError, match=r"cone_angle = 20.0 is outside the valid range \[30, 180\] deg"):
        sim.set_inputs({"cone_angle": 20.0})
    # a non-finite value names the range too (interface.value_problem, shared with the FMU slave)
    with pytest.raises(ParameterError, match=r"^Simulation.set_inputs: delta_z = nan is not finite \(valid range "
                                             r"\[-20, 20\] deg\)$"):
        sim.set_inputs({"delta_z": float("nan")})
    with pytest.raises(ParameterError, match=r"leakage_law = 'x' is not an integer"):
        Simulation.from_parameters({"leakage_law": "x"})


@pytest.fixture(scope="module")
def short_simulation():
    sim = Simulation.from_parameters({"internal_step": 1e-3}, record=True)
    sim.set_inputs({"cone_angle": 40.0})
    sim.initialize()
    return sim


def test_state_round_trip_replays_bit_identically(short_simulation):
    """get_state -> JSON -> set_state, then the same steps give bit-identical outputs (FMU rollback)."""
    sim = short_simulation
    sim.advance_to(0.02)
    saved = json.loads(json.dumps(sim.get_state()))
    sim.advance_to(0.05)
    first = sim.outputs()
    sim.set_state(saved)
    sim.advance_to(0.05)
    assert sim.outputs() == first


def test_results_have_units_in_column_names(short_simulation):
    """results() has exactly the columns simulation.RESULT_COLUMNS names (the constant listed 16 while results()
    built 10 until 2026-12-12), units in the names (issue 3), the last row the current state (outputs()).
    Tolerance: 1e-12 (the same numbers, pitch converted to degrees once in each)."""
    frame = short_simulation.results()
    assert list(frame.columns) == [f"{name} [{unit}]" for name, unit in simulation.RESULT_COLUMNS]
    assert np.all(np.diff(frame["time [s]"]) > 0)
    last, now = frame.iloc[-1], short_simulation.outputs()
    for name in ("distance", "depth", "pitch", "pitch_rate", "cavity_length", "cavity_pressure"):
        unit = dict(simulation.RESULT_COLUMNS)[name]
        assert last[f"{name} [{unit}]"] == pytest.approx(now[name], rel=1e-12, abs=1e-12), name
    assert frame["wall_contact [1]"].dtype.kind == "i"


def test_time_is_t0_plus_n_h():
    """Time is t0 + n h, not accumulated: after 1000 steps of 1e-3 s exactly 1.0 s."""
    sim = Simulation.from_parameters({"internal_step": 1e-3, "autopilot": True})
    sim.set_inputs({"cone_angle": 40.0})
    sim.initialize()
    sim.step_index = 999
    assert sim.time == 0.999
    sim.step_index = 1000
    assert sim.time == 1.0


def test_surface_event_stops_the_run():
    """A vehicle started 0.3 m below the surface with a climbing command reaches it: 'surface' event
    (measured 2026-12-13: the cavitator at t = 0.088 s, 10.56 m; the afterbody is still in the cavity then)."""
    sim = Simulation.from_parameters({"initial_depth": 0.3, "autopilot": False, "internal_step": 1e-3})
    sim.set_inputs({"cone_angle": 40.0})
    sim.initialize()
    sim.set_inputs({"delta_z": 5.0})
    event = sim.run(stop_distance=200.0)
    assert event == "surface", sim.stop_event.reason
    with pytest.raises(SimulationStop):
        sim.step()


@pytest.mark.parametrize("depth, parameters", [
    (0.0, {}), (0.01, {}),
    # no balance: the given pitch, 3 deg nose up at the surface, lifts the cavitator 0.157 m out (measured
    # 2026-12-12); refused by the start's steady cavity, the second wrapped call (untested before the review)
    (0.0, {"start_balanced": False, "initial_pitch": 3.0})])
def test_a_start_too_shallow_for_the_cavitator_names_initial_depth(depth, parameters):
    """A balanced start whose trim pitch puts the cavitator above the free surface (inside initial_depth's
    interface range [0, 1000] m; measured 2026-12-12: at 0 and 0.01 m the balance's trial pitch lifts it 2.6 mm
    and 0.5 mm out) is refused under Simulation.initialize with the start's own values, then the cavity's
    reason; it named only the cavitator position of a trial pitch the user never set. Tolerance: text."""
    sim = Simulation.from_parameters({"initial_depth": depth, **parameters})
    with pytest.raises(ParameterError) as refused:
        sim.initialize()
    message = str(refused.value)
    # the parameters set away from their defaults are named too (FMU audit, 2026-12-13; initial_depth is in front)
    named = ", ".join(f"{name} = {value!r}" for name, value in parameters.items())
    assert message.startswith(f"Simulation.initialize: no start at initial_depth = {depth:g} m, initial_speed = "
                              f"120 m/s, cone angle 40 deg"
                              + (f" (parameters set away from their defaults: {named})" if named else "")
                              + ": "), message
    assert "is above the free surface" in message
    assert not sim.initialized


def test_surface_event_is_the_cavitator_breaking_the_surface_when_it_comes_first():
    """The public cavity API refuses a cavitator above the free surface (UnsteadyCavity.advance, review of
    2026-12-12); the time loop's compiled step does not go through it, so the 'surface' event is the first of the
    cavitator and the mass centre to reach the surface (Simulation._check_events, 2026-12-13). Until then only the
    mass centre was checked, and this run (the start of test_surface_event_stops_the_run) computed 52 steps with the
    cavitator above the surface, from step 88 (of 1 ms) to the mass-centre event at step 140 (measured 2026-12-12).
    Reference: the run stops at the first step whose end has the cavitator at or above the surface (exact), and
    the reason names the cavitator and both depths."""
    sim = Simulation.from_parameters({"initial_depth": 0.3, "autopilot": False, "internal_step": 1e-3})
    sim.set_inputs({"cone_angle": 40.0})
    sim.initialize()
    sim.set_inputs({"delta_z": 5.0})
    cavitator_depths = []
    with pytest.raises(SimulationStop) as stop:
        for _ in range(1000):
            sim.step()
            cavitator_depths.append(-float(sim.dynamics.cavitator_position(sim.state)[1]))
    assert stop.value.event == "surface", stop.value.reason
    assert stop.value.reason.startswith("the cavitator reached the water surface at t = 0.0880 s"), stop.value.reason
    # depths re-measured 2026-12-14 with the time loop of stage-aged sections (-0.0009 m and 0.2155 m before), and again
    # with the stages' own eq. (9) axis lift (-0.0018 m and 0.2158 m before)
    assert "cavitator depth -0.0019 m" in stop.value.reason and "mass centre depth 0.2159 m" in stop.value.reason
    # every completed step had the cavitator in the water; the stopping step's end has it at the surface
    assert sim.step_index == 88 and min(cavitator_depths) > 0.0
    assert -float(sim.dynamics.cavitator_position(sim.state)[1]) <= 0.0
    velocity = sim.dynamics.cavitator_velocity(sim.state)
    speed = float(np.linalg.norm(velocity))
    with pytest.raises(ParameterError, match=r"^UnsteadyCavity\.advance: cavitator_position = .* is above the free "):
        sim.cavity.advance(1e-3, sim.dynamics.cavitator_position(sim.state), velocity / speed, speed,
                           sim.cavitator.base_diameter, sim.cavitator.cone_angle, sim.cavity_pressure(), sim.water)


def test_surface_event_names_the_mass_centre_when_it_reaches_the_surface_first():
    """The other half of the 'surface' rule (Simulation._check_events): a mass centre at the surface with the
    cavitator still in the water (a nose-down attitude) stops the run naming the mass centre. Direct call
    with the state's depth set to 0 and a cavitator depth of 0.05 m. Reference: the event and its text."""
    sim = Simulation.from_parameters({"autopilot": False})
    sim.set_inputs({"cone_angle": 40.0})
    sim.initialize()
    sim.state[1] = 0.0
    with pytest.raises(SimulationStop) as stop:
        sim._check_events(0.0, 0.05)
    assert stop.value.event == "surface"
    assert stop.value.reason.startswith("the mass centre reached the water surface at t = 0.0000 s")
    sim.state[1] = -1.0
    sim._check_events(0.0, 0.05)  # both in the water, transom clear: no event


def test_program_path_controller_turns_towards_the_commanded_course():
    """End of section 8: with program-path control, a course command of 2 deg to port turns the vehicle to
    port (lateral offset < 0, course path angle > 0) within 200 m while the depth stays within 5 cm."""
    sim = Simulation.from_parameters({"program_path": True}, record=True)
    sim.set_inputs({"cone_angle": 40.0})
    sim.initialize()
    sim.set_inputs({"path_course": 2.0})
    assert sim.run(stop_distance=200.0) is None
    from supercav_fmu.frames import path_angles

    _, chi = path_angles(sim.state[3:6])
    assert sim.outputs()["lateral_offset"] < -0.1
    assert chi > math.radians(0.2)
    frame = sim.results()
    assert float(np.max(np.abs(frame["depth [m]"] - 10.0))) < 0.05


def test_pitch_rate_seed_raises_omega_z_only_and_only_at_the_start():
    """Simulation.seed_pitch_rate (the Fig. 9 seed): the balanced start with omega_z raised by exactly the
    seed and nothing else changed; refused before initialize() and after the first step."""
    sim = Simulation.from_parameters({"internal_step": 1e-3})
    sim.set_inputs({"cone_angle": 40.0})
    with pytest.raises(RuntimeError, match="only right after initialize"):
        sim.seed_pitch_rate(0.01)
    sim.initialize()
    before = sim.state.copy()
    sim.seed_pitch_rate(0.01)
    change = sim.state - before
    assert change[12] == pytest.approx(0.01, abs=1e-15)  # omega_z (body) [rad/s]
    assert np.count_nonzero(change) == 1
    sim.step()
    with pytest.raises(RuntimeError, match="step_index = 1"):
        sim.seed_pitch_rate(0.01)


def test_pitch_rate_seed_on_the_rig_keeps_the_pivot_on_the_carriage():
    """Rig mode: the seeded start is laid on the pivot constraint: the pivot point moves at the towing
    speed along x_E (v_cg + omega x (p - cg) = (V, 0, 0)) while the body turns at the seed."""
    from supercav_fmu.frames import rotation_matrix

    sim = Simulation.from_parameters({"rig_mode": True, "start_balanced": False, "autopilot": False,
                                      "body_length": 1.2, "body_diameter": 0.12, "mass": 15.4, "x_cg": 0.6,
                                      "inertia_y": 0.5, "pivot_station": 0.5, "initial_depth": 0.15,
                                      "initial_speed": 8.5, "fin_layout": 2, "leakage_law": 2,
                                      "gas_supply_rate_initial": 0.0068, "equivalent_disk_diameter": 0.05})
    sim.set_inputs({"cone_angle": 40.0})
    sim.initialize()
    sim.seed_pitch_rate(0.2)
    state = sim.state
    assert state[12] == pytest.approx(0.2, abs=1e-15)
    omega_e = rotation_matrix(state[6:10]) @ state[10:13]
    pivot_from_cg_e = rotation_matrix(state[6:10]) @ sim.pivot_body
    pivot_velocity = state[3:6] + np.cross(omega_e, pivot_from_cg_e)
    assert np.allclose(pivot_velocity, [8.5, 0.0, 0.0], rtol=0.0, atol=1e-12)


@pytest.mark.filterwarnings("error::RuntimeWarning")
def test_loads_of_a_vehicle_at_rest_are_finite_and_the_cavitator_carries_none(balanced_40):
    """A state with zero velocity and zero rates (a body at rest in its laid cavity): the loads are
    finite (no division by the zero inflow speed in sigma or in the planing rate term w / V, found by the
    equation audit of 2026-12-12) and the cavitator force is zero (zero dynamic pressure)."""
    dynamics, result = balanced_40
    state = level_state(DEPTH, SPEED, result.pitch)
    controls = Controls(delta_z=result.delta_z, cone_angle=math.radians(40.0))
    cavity, pressure = dynamics.steady_cavity(state, controls, SIGMA, SPACING)
    state[3:6] = 0.0
    loads = dynamics.loads(state, controls, cavity, pressure)
    assert np.all(np.isfinite(loads.force_earth)) and np.all(np.isfinite(loads.moment_body))
    assert loads.cavitator_drag == 0.0 and loads.cavitator_lift == 0.0


def _started(mode):
    sim = Simulation.from_parameters({"autopilot": True, "cavity_pressure_mode": mode})
    sim.set_inputs({"cone_angle": 40.0})
    sim.initialize()
    return sim


def test_cavity_pressure_modes_share_the_start_and_hold_what_they_say():
    """cavity_pressure_mode (interface; docs/rig-runs.md section 13): the start is the model's own in every
    mode (same gas equilibrium, same p_c); then mode 0 lets p_c move with the gas balance, mode 1 holds p_c
    and mode 2 holds sigma at the cavitator (the output sigma stays sigma0 to round-off, 1e-12), and
    modes 1-2 do not integrate the gas."""
    runs = {}
    for mode in (0, 1, 2):
        sim = _started(mode)
        start = (sim.cavity_pressure(), sim.gas.gas_mass, sim.initial_sigma)
        sim.advance_to(0.1)
        runs[mode] = (start, sim)
    (start0, sim0), (start1, sim1), (start2, sim2) = runs[0], runs[1], runs[2]
    assert start0 == start1 and start0[1:] == start2[1:]
    assert start2[0] == pytest.approx(start0[0], rel=1e-12)   # mode 2: p_inf(H) - sigma0 q, the same p_c
    assert sim0.cavity_pressure() != start0[0] and sim0.gas.gas_mass != start0[1]
    assert sim1.cavity_pressure() == start1[0] and sim1.gas.gas_mass == start1[1]
    assert sim1.outputs()["cavity_pressure"] == start1[0]
    assert sim2.outputs()["cavitation_number"] == pytest.approx(start2[2], abs=1e-12)
    assert sim2.gas.gas_mass == start2[1]
    depth = -float(sim2.dynamics.cavitator_position(sim2.state)[1])
    speed = float(np.linalg.norm(sim2.state[3:6]))
    expected = WATER.pressure_at_depth(depth) - start2[2] * WATER.dynamic_pressure(speed)
    assert sim2.cavity_pressure() == pytest.approx(float(expected), rel=1e-14)


def test_gas_supply_reference_is_wired_to_the_gas_model():
    """gas_supply_reference (interface; docs/physics-ventilation.md section 1.1): 0 (default) gives the gas model
    the cavity-state supply and the default gamma, bit for bit; 1 the water's atmospheric pressure and the gamma
    calibrated with it on [P] section 5 (0.0184, tolerance 0.1 %: the docs' figures). Both start at the same
    equilibrium (the calibration point, sigma0 = 0.02 to 1e-12) and then relax differently: the linearised
    relaxation time of the start differs by more than 2x (the review's 6.08 / 1.84 s at W = 0.6 m^3), and 0.1 s
    after a seeded start the cavity pressures differ."""
    from supercav_fmu.ventilation import calibrate_leakage_constant

    starts = {}
    for reference in (0, 1):
        sim = Simulation.from_parameters({"gas_supply_reference": reference})
        sim.set_inputs({"cone_angle": 40.0})
        sim.initialize()
        tau = sim.gas_relaxation_time()
        sim.seed_pitch_rate(0.01)
        sim.advance_to(0.1)
        starts[reference] = (sim, tau)
    (default, tau_0), (atmospheric, tau_1) = starts[0], starts[1]
    assert default.settings.gas_supply_reference == simulation.SUPPLY_AT_CAVITY
    assert default.gas.supply_pressure is None
    assert default.gas.leakage_constant == calibrate_leakage_constant()
    assert atmospheric.gas.supply_pressure == WATER.atmospheric_pressure
    assert atmospheric.gas.leakage_constant == calibrate_leakage_constant(supply_pressure=WATER.atmospheric_pressure)
    assert atmospheric.gas.leakage_constant == pytest.approx(0.0184, rel=1e-3)
    assert default.initial_sigma == pytest.approx(0.02, rel=1e-12)
    assert atmospheric.initial_sigma == pytest.approx(default.initial_sigma, rel=1e-12)
    assert tau_0 > 2.0 * tau_1
    assert atmospheric.cavity_pressure() != default.cavity_pressure()


@pytest.mark.parametrize("value, message", [
    (2, r"^Simulation.from_parameters: gas_supply_reference = 2 is outside the valid range \[0, 1\]$"),
    (-1, r"^Simulation.from_parameters: gas_supply_reference = -1 is outside the valid range \[0, 1\]$"),
    (0.5, r"^Simulation.from_parameters: gas_supply_reference = 0.5 is not an integer$"),
    ("atm", r"^Simulation.from_parameters: gas_supply_reference = 'atm' is not an integer$")])
def test_gas_supply_reference_bad_value_names_value_range_and_place(value, message):
    with pytest.raises(ParameterError, match=message):
        Simulation.from_parameters({"gas_supply_reference": value})


def test_gas_supply_reference_bad_setting_is_refused_at_initialisation():
    """A SimulationSettings built in code (not through the interface's check) with a reference outside 0, 1."""
    sim = Simulation(settings=simulation.SimulationSettings(gas_supply_reference=3))
    with pytest.raises(ParameterError, match=r"^Simulation.initialize: gas_supply_reference = 3 is outside the valid "
                                             r"range \[0, 1\] \(0 cavity gas state, 1 atmospheric pressure\)$"):
        sim.initialize()


def test_held_cavity_pressure_is_restored_from_the_saved_state():
    """The held p_c travels with get_state -> JSON -> set_state into a fresh simulation of the same mode
    (its own held value wiped first, so that only the restore can set it), and a state saved in another
    mode is refused with both modes named."""
    held = _started(1)
    held.advance_to(0.05)
    saved = json.loads(json.dumps(held.get_state()))
    held.advance_to(0.1)
    reference = held.outputs()
    other = _started(1)
    other._held_cavity_pressure = math.nan  # a value the restore must replace
    other.set_state(saved)
    assert other.cavity_pressure() == saved["held_cavity_pressure"]
    other.advance_to(0.1)
    assert other.outputs() == reference
    with pytest.raises(ParameterError, match=r"saved with cavity_pressure_mode = 1, this simulation has 0"):
        _started(0).set_state(saved)


def test_a_load_law_out_of_range_in_the_outputs_is_a_stop_with_its_reason(monkeypatch):
    """As in Simulation.step, a load law's ParameterError when the outputs evaluate the loads (e.g. the
    fins' sigma > 1 in a pulsating rig cavity, found 2026-12-12 in a 3 s rig run) is a SimulationStop
    "model range" naming the law's message, not an exception of another kind."""
    sim = _started(0)

    def out_of_range(*args, **kwargs):
        raise ParameterError("fin_normal_force: sigma = 2.6 is outside the valid range [0, 1]")

    monkeypatch.setattr(sim.dynamics, "loads", out_of_range)
    sim._last_loads = None
    with pytest.raises(SimulationStop) as stopped:
        sim.outputs()
    assert stopped.value.event == "model range"
    assert stopped.value.reason == ("Simulation.current_loads at t = 0.0000 s: fin_normal_force: sigma = 2.6 is "
                                    "outside the valid range [0, 1]")


def test_a_gas_balance_error_inside_a_step_is_a_stop_with_its_reason(monkeypatch):
    """The gas balance's ParameterError after a step (VentilatedCavityGas.accept_step: a supply the leakage
    cannot balance within the step, a depth out of its range) is a SimulationStop "model range" naming the
    message, like a load law's; it escaped Simulation.run as a ParameterError (review of 2026-12-13). Not
    reachable with the interface's supply range in a probe (10 m3/s at 0.5 and 10 m depth, either reference,
    3 s), hence the double of accept_step."""
    sim = _started(0)

    def too_much(*args, **kwargs):
        raise ParameterError("VentilatedCavityGas.advance: supply_rate = 10.0 is outside the valid range")

    monkeypatch.setattr(sim.gas, "accept_step", too_much)
    assert sim.run(stop_distance=1.0) == "model range"
    assert sim.stop_event.reason == ("Simulation.step at t = 0.0010 s: VentilatedCavityGas.advance: supply_rate = "
                                     "10.0 is outside the valid range")


def test_delta_z_from_balance_offsets_the_open_loop_input_from_the_trim():
    """delta_z_from_balance (interface): with the autopilot off the input delta_z is an offset from delta_z*; a
    user had to read delta_z_balanced after initialisation and set delta_z before the first step, or the
    'balanced' open loop dived 71 m in 500 m (new-user review, 2026-12-12). Reference: the absolute run with
    delta_z = delta_z* + offset (paper section 8's delta-control, 40 deg, delta_z 1.2 deg). Tolerance 1e-9 (1 + |v|)
    over 0.2 s (the two differ by the round-off of the degree-radian conversion)."""
    probe = Simulation.from_parameters({"autopilot": False})
    probe.initialize()
    trim = math.degrees(probe.delta_z_balanced)
    runs = {}
    for label, parameters, delta_z in (("absolute", {}, 1.2), ("offset", {"delta_z_from_balance": True}, 1.2 - trim)):
        sim = Simulation.from_parameters({"autopilot": False, **parameters})
        sim.set_inputs({"delta_z": delta_z})
        sim.initialize()
        sim.advance_to(0.2)
        runs[label] = sim.outputs()
    for name, value in runs["absolute"].items():
        assert runs["offset"][name] == pytest.approx(value, rel=1e-9, abs=1e-9), name
    assert runs["offset"]["delta_z_applied"] == pytest.approx(1.2, abs=1e-12)


@pytest.mark.parametrize("parameters", [{"start_balanced": False}, {"rig_mode": True}])
def test_delta_z_from_balance_needs_a_balanced_start(parameters):
    with pytest.raises(ParameterError, match=r"delta_z_from_balance = true needs a balanced start"):
        Simulation.from_parameters({"autopilot": False, "delta_z_from_balance": True, **parameters})


def test_partial_cavitation_afterbody_buoyancy_and_friction_at_hand_values():
    """The body behind the closure (partial cavitation, ``wetted_length`` branch of ``loads_kernel``).

    At sigma = 0.05 (disk-equivalent 40 deg cone, 120 m/s, 10 m, zero pitch and rates, ``speed_mode = 1`` so
    that no thrust enters the ``other`` group) the cavity closes ahead of the transom, on the cylinder, so the
    wetted part is a cylinder of radius R = 0.17 m and length l_w = L - L_cavity. References, each evaluated
    here by hand:

    * buoyancy (Archimedes): B = rho g pi R^2 l_w upward, acting at the centroid of the wetted cylinder,
      x = x_cg - L + l_w / 2 in body axes (x forward from the mass centre), so M_z = x B (nose down);
    * skin friction F_bx ([P] section 9, "the skin friction drag of the wetted part of the body"):
      F = 1/2 rho V^2 c_f(Re) A_w, A_w = 2 pi R l_w, Re = V l_w / nu, with the Prandtl-Schlichting
      c_f = 0.455 / (log10 Re)^2.58 (Schlichting, Boundary-Layer Theory, 7th ed., ch. XXI, turbulent flat
      plate; written out here, not taken from ``friction``), directed against the motion (-x_b at zero pitch).

    The total force and moment (what the equations of motion integrate) must be the sum of the load groups.
    Tolerance: relative 1e-9 (the same arithmetic in another order). Guards the terms no other unit or
    acceptance test fixes: a buoyancy without pi (-68 %), its centroid at x_cg - L - l_w/2, the friction
    doubled, or along +v all passed the unit tier and the acceptance tier (mutation audit 2026-12-13).
    """
    vehicle = Vehicle()
    cavitator = Cavitator.equivalent_to_disk(vehicle.equivalent_disk_diameter, math.radians(40.0),
                                             on_out_of_range="clip")
    dynamics = VehicleDynamics(vehicle, WATER, cavitator, speed_mode=1)
    state = level_state(DEPTH, SPEED, 0.0)
    controls = Controls(delta_z=0.0, cone_angle=math.radians(40.0))
    cavity, pressure = dynamics.steady_cavity(state, controls, 0.05, SPACING)
    loads, groups = dynamics.load_groups(state, controls, cavity, pressure)
    wetted = vehicle.length - cavity.length
    assert vehicle.cylinder_start < cavity.length < vehicle.length - 0.5  # closes on the cylinder, 0.5 m ahead
    assert loads.wetted_length == pytest.approx(wetted, rel=1e-12)
    assert loads.planing_force == 0.0
    radius = 0.5 * vehicle.body_diameter
    buoyancy = WATER.density * WATER.gravity * math.pi * radius ** 2 * wetted
    reynolds = SPEED * wetted / WATER.kinematic_viscosity
    c_f = 0.455 / math.log10(reynolds) ** 2.58
    friction = 0.5 * WATER.density * SPEED ** 2 * c_f * 2.0 * math.pi * radius * wetted
    force, moment = groups["other"]
    assert loads.body_friction == pytest.approx(friction, rel=1e-9)
    assert force[0] == pytest.approx(-friction, rel=1e-9)
    assert force[1] == pytest.approx(buoyancy, rel=1e-9)
    assert abs(force[2]) < 1e-9 * buoyancy
    assert moment[2] == pytest.approx((vehicle.x_cg - vehicle.length + 0.5 * wetted) * buoyancy, rel=1e-9)
    # ... and the totals the equations of motion integrate are the sum of the groups (body axes = earth axes at
    # zero pitch; load_groups_from_values' contract), so the hand values above hold in the total as well
    np.testing.assert_allclose(loads.force_earth, sum(f for f, _ in groups.values()), rtol=0.0, atol=1e-9 * friction)
    np.testing.assert_allclose(loads.moment_body, sum(m for _, m in groups.values()), rtol=0.0, atol=1e-9 * friction)


@pytest.mark.parametrize("pitch_deg, pitch_rate", [(0.0, 0.5), (3.0, -0.8)])
def test_pivot_state_keeps_the_pivot_at_the_carriage(pitch_deg, pitch_rate):
    """``balancing.pivot_state``: the towed rig's pivot moves with the carriage.

    Reference, rigid-body kinematics (any mechanics text, e.g. [LL] section 31): a point P fixed in the
    body at p_B from the mass centre G has r_P = r_G + R p_B and v_P = v_G + R (omega_B x p_B). With the
    pivot 1.2 m ahead of the mass centre (pivot_station != x_cg, so p_B != 0) the state must give
    r_P = (0, -depth, 0) and v_P = (V, 0, 0) exactly, and omega_z = the given pitch rate. Tolerance 1e-12
    (round-off). Guards the sign of the omega x (-p_B) term: with (-p_B) x omega the mass centre starts with
    2 |omega| |p_B| of spurious vertical velocity; the unit tier missed it (mutation audit 2026-12-13).
    """
    from supercav_fmu.balancing import pivot_state
    from supercav_fmu.frames import rotation_matrix

    pivot_body = np.array([1.2, 0.0, 0.0])
    state = pivot_state(DEPTH, SPEED, math.radians(pitch_deg), pivot_body, pitch_rate)
    rot = rotation_matrix(state[6:10])
    omega = state[10:13]
    assert omega.tolist() == [0.0, 0.0, pitch_rate]
    np.testing.assert_allclose(state[0:3] + rot @ pivot_body, [0.0, -DEPTH, 0.0], atol=1e-12)
    np.testing.assert_allclose(state[3:6] + rot @ np.cross(omega, pivot_body), [SPEED, 0.0, 0.0], atol=1e-12)


def test_pitch_rate_inclines_the_cavitator_inflow_at_a_hand_value():
    """The cavitator sees its local inflow v + omega x r_n (the pitch damping of the cavitator).

    Level state at 10 m, 120 m/s, zero pitch and delta_z, pitch rate omega_z = 0.5 rad/s; the cavitator base is
    r_n = (x_cg, 0, 0) = (3, 0, 0) m from the mass centre, so (rigid-body kinematics) it moves at
    v_n = (120, 1.5, 0) m/s: inclination delta = atan(1.5 / 120) of its axis x_b to the inflow, the water coming
    from above. Eq. (1) c_y = c_y0^delta (1 + sigma) delta with eq. (2) at 40 deg, c_y0^delta = -2.05e-7 (40)^3 +
    1.355e-4 (40)^2 - 3.325e-2 (40) + 2 = 0.87368 (the sign correction of docs/physics-cavitator.md), on the
    base area pi D_n^2 / 4 of the eq. (5) cone D_n = 0.07 sqrt(0.8275 / c_x0), c_x0 of eq. (13) at 40 deg, and
    q = rho |v_n|^2 / 2, sigma = 2 (p_a + rho g H - p_c) / (rho |v_n|^2) at the cavitator (all written out here).
    In the default "body" resolution the normal force is along -y_b (it pushes the rising nose down):
    F_y = -q S_n c_y, and its moment about the mass centre M_z = 3 F_y. Tolerance: relative 1e-9 (round-off).
    Guards the sign of omega x r_n (with r_n x omega the force pushes the nose up, an undamping cavitator) and
    the (1 + sigma) of eq. (1) in the time loop's kernel; before this test only a trajectory's pinned event
    digits (test_surface_event_is_the_cavitator_breaking_the_surface_when_it_comes_first) caught either
    (mutation audit 2026-12-13).
    """
    dynamics = dynamics_for(40.0)
    controls = Controls(delta_z=0.0, cone_angle=math.radians(40.0))
    still = level_state(DEPTH, SPEED, 0.0)
    cavity, pressure = dynamics.steady_cavity(still, controls, SIGMA, SPACING)
    turning = still.copy()
    turning[12] = 0.5
    _, groups = dynamics.load_groups(turning, controls, cavity, pressure)
    force, moment = groups["cavitator"]
    upward = 0.5 * 3.0  # (omega x r_n)_y [m/s]
    speed_squared = SPEED ** 2 + upward ** 2
    delta = math.atan2(upward, SPEED)
    slope = -2.05e-7 * 40.0 ** 3 + 1.355e-4 * 40.0 ** 2 - 3.325e-2 * 40.0 + 2.0
    assert slope == pytest.approx(0.87368, abs=1e-5)
    u = 40.0 / 360.0 - 0.25
    c_x0 = 0.5 + 1.81 * u - 2.0 * u ** 2
    area = 0.25 * math.pi * (0.07 * math.sqrt(0.8275 / c_x0)) ** 2
    sigma = 2.0 * (WATER.atmospheric_pressure + WATER.density * WATER.gravity * DEPTH - pressure) / (
        WATER.density * speed_squared)
    normal = 0.5 * WATER.density * speed_squared * area * slope * (1.0 + sigma) * delta
    assert force[1] == pytest.approx(-normal, rel=1e-9)
    assert abs(force[2]) <= 1e-12 * normal
    assert moment[2] == pytest.approx(3.0 * force[1], rel=1e-9)


def _planing_at(balanced, rates=(0.0, 0.0, 0.0), extra_velocity=(0.0, 0.0, 0.0)):
    """The 40 deg balance's loads (tail planing on the lower wall) with body rates [rad/s] and an added earth-frame
    velocity [m/s], in the balance's steady cavity."""
    from supercav_fmu.frames import rotation_matrix

    dynamics, result = balanced
    state = level_state(DEPTH, SPEED, result.pitch)
    controls = Controls(delta_z=result.delta_z, cone_angle=math.radians(40.0))
    cavity, pressure = dynamics.steady_cavity(state, controls, SIGMA, SPACING)
    state[3:6] += np.asarray(extra_velocity)
    state[10:13] = rates
    return dynamics.loads(state, controls, cavity, pressure), rotation_matrix(state[6:10]), dynamics.r_transom


def test_the_planing_force_sees_the_transom_velocity_including_the_rotation(balanced_40):
    """Rigid-body kinematics (v_T = v_G + R (omega x r_T), [LL] section 31): the transom law of the planing module
    sees only the transom's velocity, so a pitch rate q about the mass centre and, without it, the translation that
    gives the transom the same velocity must give the same planing force (rel. 1e-5, below). A pitch rate of 0.2 rad/s
    moves the transom (r_T = x_cg - L = -2 m) down at 0.4 m/s, into the lower wall: the immersion-rate term k hdot
    / V raises the force above the balance's (mutation audit of 2026-12-13: r_T x omega for omega x r_T passed every
    test but a trajectory's printed digits)."""
    rates = np.array([0.0, 0.0, 0.2])
    rotating, rot, r_transom = _planing_at(balanced_40, rates=rates)
    translated, _, _ = _planing_at(balanced_40, extra_velocity=rot @ np.cross(rates, r_transom))
    at_rest, _, _ = _planing_at(balanced_40)
    assert rotating.wall_contact == translated.wall_contact == at_rest.wall_contact == 1
    # rel. 1e-5: the wall's own velocity is referred to the cavitator's speed (dynamics._contact_incidence), which
    # the two states give differently, by (0.6^2 - 0.4^2) / (2 x 120) = 8e-4 m/s (the cavitator 3 m ahead)
    assert rotating.planing_force == pytest.approx(translated.planing_force, rel=1e-5)
    assert rotating.planing_force > at_rest.planing_force * (1.0 + 1e-3)


def test_the_planing_force_grows_with_the_transom_moving_into_the_wall(balanced_40):
    """Logvinovich's planing relation as used (docs/physics-planing-fins.md section 1: w = V alpha + k hdot, hdot > 0
    into the wall): at the same immersion the normal force is larger with the transom moving into the lower wall
    (down, -0.2 m/s added to the whole body), smaller moving out of it (+0.2 m/s), than at rest; the force is
    monotonic in hdot (a sign check, exact ordering). Mutation audit of 2026-12-13: the rate term's sign flipped
    passed every test but a trajectory's printed digits."""
    into, _, _ = _planing_at(balanced_40, extra_velocity=(0.0, -0.2, 0.0))
    rest, _, _ = _planing_at(balanced_40)
    out, _, _ = _planing_at(balanced_40, extra_velocity=(0.0, 0.2, 0.0))
    assert into.wall_contact == rest.wall_contact == out.wall_contact == 1
    assert into.planing_force > rest.planing_force > out.planing_force > 0.0
