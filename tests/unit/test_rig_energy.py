"""validation.rig_energy: the work of each load group on the rig's pitch motion (docs/rig-runs.md section 15).

Unit tests (no paper number): the run is rig.run_in_process's to the bit; the breakdown gives the kernel's total
force and moment to round-off at the stage states of real runs (both walls, each planing law); the works add up to
the change of kinetic energy (closure); gravity's work is -m g Delta y of the mass centre on a tail-heavy rig (a
known answer); the contact table of a synthetic step series; the CLI.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from supercav_fmu.checks import ParameterError
from supercav_fmu.frames import rotation_matrix
from supercav_fmu.simulation import Simulation
from validation import rig, rig_energy, rig_mass_balance
from validation.tank_data import load_rig_assumptions, load_tank_test

# The runs are those of section 15's energy study, on the rig that was the default until 2026-12-13 (balanced on its
# pivot; tests/conftest.py): what is tested is the bookkeeping of the works, with runs that touch both walls.
pytestmark = pytest.mark.earlier_rig


def _case(start_pitch=2.0, speed=10.0, mode=1, offset=None, **overrides):
    """The module's rig (``offset`` None) or its variant with the mass centre ``offset`` m aft of the pivot."""
    assumed, tank = load_rig_assumptions(), load_tank_test()
    assumptions = assumed if offset is None else rig_mass_balance.offset_rig(assumed, offset)
    parameters = rig.rig_parameters(assumptions, tank, start_pitch_deg=start_pitch, towing_speed=speed,
                                    cavity_pressure_mode=mode, **overrides)
    return parameters, rig.rig_inputs(assumptions, tank, rotary_angle_deg=0.0)


@pytest.fixture(scope="module")
def short_run():
    """0.3 s of the sustained mode-1 cycle's start (10 m/s, 0 deg, psi0 +2 deg): a lower and an upper contact."""
    return rig_energy.energy_run(*_case(), duration=0.3)


def test_the_run_is_run_in_process_to_the_bit(short_run):
    """The recorder only observes: the frame equals rig.run_in_process's exactly (not to a tolerance)."""
    reference = rig.run_in_process(*_case(), duration=0.3)
    pd.testing.assert_frame_equal(short_run.frame, reference, check_exact=True)
    assert len(short_run.steps) == 300 and short_run.stop_reason == ""


def test_closure_sum_of_works_is_the_kinetic_energy_change(short_run):
    """Measured 6e-16 J over 0.3 s (Delta KE about 0.3 J); the bound 1e-9 J leaves room for compiled-vs-Python
    round-off. Per step too, and the model's own total moment closes the same way."""
    assert abs(short_run.closure_residual) < 1e-9
    steps = short_run.steps
    per_step = sum(steps["W_" + g] for g in rig_energy.GROUPS) - steps["dKE"]
    assert per_step.abs().max() < 1e-12
    assert (steps["W_total"] - steps["dKE"]).abs().max() < 1e-12
    assert set(steps["contact"]) >= {1, 2}, "the short run should touch both walls"


def test_first_stage_moments_do_not_close(short_run):
    """Why the stages are needed: h omega_avg M(first stage) misses Delta KE by far more than round-off."""
    steps = short_run.steps
    first = float((short_run.internal_step * steps["omega_avg"] * steps["M_total"]).sum())
    assert abs(first - short_run.kinetic_energy_change) > 1e-4


@pytest.mark.parametrize("planing_model", [0, 1, 2])
def test_breakdown_sums_to_the_kernel_total_at_stage_states(planing_model):
    """At every RK4 stage of 0.25 s (contacts on both walls), the groups' forces and moments (body axes) add up to
    loads_kernel's to 1e-9 N / N m (measured about 1e-13)."""
    parameters, inputs = _case(planing_model=planing_model)
    simulation = Simulation.from_parameters(dict(parameters))
    simulation.set_inputs(dict(inputs))
    simulation.initialize()
    pairs = []

    def observe(state, controls, cavity, pressure, shift, stage_time):
        return rig_energy.load_groups(simulation.dynamics, state, controls, cavity, pressure, shift, stage_time)

    with rig_energy.recorded_stage_loads(simulation, observe) as calls:
        for _ in range(250):
            simulation.step()
        for state, _, _, _, _, loads, parts in calls:
            pairs.append((state, loads, parts))
    assert "loads" not in vars(simulation.dynamics), "the recorder must remove itself"
    contacts = set()
    for state, loads, parts in pairs:
        force = sum(parts[g][0] for g in rig_energy.GROUPS)
        moment = sum(parts[g][1] for g in rig_energy.GROUPS)
        np.testing.assert_allclose(force, rotation_matrix(state[6:10]).T @ loads.force_earth, rtol=0, atol=1e-9)
        np.testing.assert_allclose(moment, loads.moment_body, rtol=0, atol=1e-9)
        assert parts["contact"] == loads.wall_contact
        contacts.add(loads.wall_contact)
    assert len(pairs) >= 1000 and contacts >= {1, 2}


def test_gravity_work_is_minus_m_g_delta_height_on_a_tail_heavy_rig():
    """Mass centre 0.1 m aft of the pivot: the weight's work on the pitch motion is -m g (y_cg(end) - y_cg(0)) up
    to the quadrature error of one group's work (second order: measured relative 2.2e-5 at h = 1 ms, 5.9e-6 at
    0.5 ms; tolerance 5e-5). Only the sum of the works is exact (the closure)."""
    parameters, inputs = _case(offset=0.1)
    run = rig_energy.energy_run(parameters, inputs, duration=0.3)
    simulation = Simulation.from_parameters(dict(parameters))
    simulation.set_inputs(dict(inputs))
    simulation.initialize()
    y0 = float(simulation.state[1])
    for _ in range(len(run.steps)):
        simulation.step()
    expected = -load_rig_assumptions().mass * simulation.water.gravity * (float(simulation.state[1]) - y0)
    assert abs(expected) > 0.05
    assert run.works["gravity"] == pytest.approx(expected, rel=5e-5)
    assert abs(run.closure_residual) < 1e-9


def test_contact_episodes_of_a_synthetic_series():
    """Two steps on the lower wall then free: entry/exit rates, restitution and the planing work summed."""
    steps = pd.DataFrame({"t_s": [0.0, 0.001, 0.002, 0.003], "omega": [1.0, 0.5, -0.4, -0.45],
                          "omega_end": [0.5, -0.4, -0.45, -0.5], "contact": [0, 1, 1, 0],
                          "immersion_m": [-1e-3, 2e-3, 3e-3, -1e-3],
                          **{"W_" + g: [0.1, 0.2, 0.3, 0.4] for g in rig_energy.GROUPS}})
    run = rig_energy.EnergyRun(steps, pd.DataFrame(), 1.0, 0.001)
    table = rig_energy.contact_episodes(run)
    assert len(table) == 1
    row = table.iloc[0]
    assert row.wall == "lower" and row.omega_in == 0.5 and row.omega_out == -0.45
    assert row.restitution == pytest.approx(0.9) and row.reversed
    assert row.W_planing_J == pytest.approx(0.5) and row.duration_ms == pytest.approx(2.0)
    assert row.t_in_s == 0.001 and row.t_out_s == pytest.approx(0.003) and row.max_immersion_mm == pytest.approx(3.0)


def test_not_a_rig_run_is_refused():
    with pytest.raises(ParameterError, match="rig_mode"):
        rig_energy.energy_run({"rig_mode": False}, {}, duration=0.01)


def test_cli_prints_the_works_closure_and_contacts(capsys):
    code = rig_energy.main(["--start-pitch", "2", "--speed", "10", "--rotary-angle", "0", "--pressure-mode", "1",
                            "--duration", "0.2"])
    out = capsys.readouterr().out
    assert code == 0
    for word in ("cavitator", "planing", "closure residual", "wall contact episodes", "restitution"):
        assert word in out
    assert rig_energy.main(["--speed", "-1"]) == 2


@pytest.mark.parametrize("value", ["nan", "-1"])
def test_cli_refuses_a_cycle_window_start_that_is_not_a_time(value, capsys):
    # reference: checks.py's message; it printed "fewer than two pitch maxima after nan s" with exit 0
    assert rig_energy.main(["--cycles-from", value, "--duration", "0.01"]) == 2
    out = capsys.readouterr().out
    assert f"rig_energy.main: cycles_from = {float(value)!r} " in out and "[0, inf] s" in out
