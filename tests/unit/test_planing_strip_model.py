"""The planing law "strip" (interface ``planing_model = 3``; ``dynamics.strip_planing_kernel``).

References: the transom law ("logvinovich", the model's default) where only the transom is wetted (the law is
that law there, by construction: docs/physics-planing-fins.md section 3b); the independent probe of
``validation.strip_planing`` (the body surface's profile, finite differences) where the body is wetted along its
length; the Python run of the same kernel (``SUPERCAV_JIT=0`` semantics via ``python_function``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from supercav_fmu import planing
from supercav_fmu.dynamics import STRIP_STATIONS, VehicleDynamics
from supercav_fmu.simulation import Simulation

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = pytest.mark.earlier_rig


def strip_twin(dynamics: VehicleDynamics) -> VehicleDynamics:
    """The same dynamics with the planing law "strip"."""
    return VehicleDynamics(dynamics.vehicle, dynamics.water, dynamics.cavitator, "strip", dynamics.fin_model,
                           dynamics.speed_mode, roll_control=dynamics.roll_control,
                           planing_rate_factor=dynamics.planing_rate_factor,
                           cavity_axis_lift=dynamics.cavity_axis_lift, fin_wetting=dynamics.fin_wetting)


def test_strip_is_a_planing_model_of_the_interface():
    assert planing.PLANING_MODELS.index("strip") == 3
    assert STRIP_STATIONS == 48
    # through the one-station signature it is the transom law
    args = (0.001, 0.02, math.radians(1.0), 0.17, 120.0, 1000.0)
    assert planing.planing_normal_force(*args, model="strip") == planing.planing_normal_force(*args)


@pytest.mark.parametrize("beta", [40.0, 180.0])
def test_at_the_table_3_balances_the_strip_law_is_the_transom_law_to_the_bit(beta):
    # Reference: the default law at the same state, cavity and controls (Table 3 balance, validation.linear.trim_point):
    # the balances wet the transom station alone (docs/rig-runs.md section 18), so every other station's momentum
    # flux is 0 and the strip law's one rise is the transom law's force at the same geometry (np.array_equal).
    from validation import linear

    trim = linear.trim_point(beta)
    cavity, pressure = trim.dynamics.steady_cavity(trim.state, trim.controls, trim.sigma, trim.spacing)
    default = trim.dynamics.loads(trim.state, trim.controls, cavity, pressure)
    strip = strip_twin(trim.dynamics).loads(trim.state, trim.controls, cavity, pressure)
    assert default.planing_force > 0.0
    assert strip.planing_force == default.planing_force
    assert np.array_equal(strip.force_earth, default.force_earth)
    assert np.array_equal(strip.moment_body, default.moment_body)
    assert strip.wall_contact == default.wall_contact == 1


def test_the_paper_run_is_unchanged_while_only_the_transom_planes():
    # Reference: the default run (section 7, law (17), beta_n = 40 deg, balanced start) over 0.3 s: the same states
    # with planing_model = 3, the transom alone being wetted along it (docs/vehicle.md, the planing law's domain
    # along the runs): to 1e-12 (m, m/s, rad/s), the round-off of a different order of the same sums (the balance
    # itself is equal to the bit, above).
    parameters = {"start_balanced": True, "autopilot": True, "k1": 2.0, "k2": 5.0, "k3": 10.0}
    runs = []
    for model in (0, 3):
        simulation = Simulation.from_parameters({**parameters, "planing_model": model})
        simulation.set_inputs({"cone_angle": 40.0})
        simulation.initialize()
        simulation.run(stop_time=0.3)
        assert simulation.current_loads().planing_force > 800.0   # the transom planes throughout (844-845 N)
        runs.append(np.array(simulation.state))
    np.testing.assert_allclose(runs[1], runs[0], rtol=0, atol=1e-12)


def test_on_the_rig_the_strip_law_leaves_no_upper_wall_trim_and_keeps_the_in_domain_one():
    # Reference: the transom law's trims of the report (validation.linear.rig_trim_point; docs/rig-runs.md section
    # 18-19): at 8.5 m/s, 40 deg the transom law's upper-wall trim -6.939 deg has the frustum wetted; with the strip
    # law the moment curve has no equilibrium with the upper wall and none that restores (measured 2026-12-13: one,
    # +1.58 deg, lower wall, not restoring). At 7 m/s, 120 deg the trim is in the domain (transom alone wetted): the
    # strip law's equilibrium is the transom law's, within 0.01 deg (measured 0.0009 deg: on the 1.2 m rig the strip
    # law takes the wall slope over its 25 mm station spacing, the transom law over 0.1 m).
    from validation import linear
    from validation.linear import RigMomentCurve
    from validation.rig import MapCase, case_simulation

    sim = case_simulation(MapCase(0.0, 8.5, 40.0, 0.0), planing_model=3)
    equilibria = RigMomentCurve(sim, 0.0).equilibria()
    assert equilibria and all(e.contact != "upper" and e.stiffness > 0.0 for e in equilibria)
    sim = case_simulation(MapCase(0.0, 7.0, 120.0, 0.0), planing_model=3)
    restoring = [e for e in RigMomentCurve(sim, 0.0).equilibria() if e.stiffness < 0.0]
    assert len(restoring) == 1 and restoring[0].contact == "lower"
    reference = linear.cached_rig_trim(7.0, 120.0, "lower").pitch
    assert math.degrees(restoring[0].pitch) == pytest.approx(math.degrees(reference), abs=0.01)


def test_along_the_wetted_body_the_strip_law_agrees_with_the_independent_probe():
    # Reference: validation.strip_planing, "strip-no-suction" (the body surface's generatrix profile at 49 stations,
    # w = V dh/ds by finite differences) at the 8.5 m/s, 40 deg upper-wall trim, where 92 % of the body is wetted:
    # measured 62.2 N against the law's 68.7 N (the law takes the contact geometry of the load path and the wall
    # slope over the station spacing); tolerance 15 %. Both resultants act ahead of the pivot (0.60 m behind the
    # cavitator), so the moment about it is nose-down (M_z < 0), the opposite of the transom law's.
    from validation import linear
    from validation import strip_planing as sp
    from validation.linear import RigMomentCurve
    from validation.rig import MapCase, case_simulation

    trim = linear.cached_rig_trim(8.5, 40.0, "upper")
    sim = case_simulation(MapCase(0.0, 8.5, 40.0, 0.0), planing_model=3)
    _, loads, cavity, pressure = RigMomentCurve(sim, 0.0).evaluate(trim.pitch)
    _, groups = sim.dynamics.load_groups(trim.state, trim.controls, cavity, pressure)
    probe = sp.StripMomentCurve(case_simulation(MapCase(0.0, 8.5, 40.0, 0.0)), 0.0, "strip-no-suction")
    _, probe_loads, probe_cavity, _ = probe.evaluate(trim.pitch)
    assert loads.wall_contact == 2
    assert loads.planing_force == pytest.approx(probe_loads.planing_force, rel=0.15)
    assert groups["planing"][1][2] < 0.0
    assert probe.strip_loads(probe.state(trim.pitch), probe_cavity)["upper"].centre_of_pressure < 0.6
    _, default_groups = linear.cached_rig_trim(8.5, 40.0, "upper").dynamics.load_groups(
        trim.state, trim.controls, cavity, pressure)
    assert default_groups["planing"][1][2] > 0.0


def test_the_compiled_strip_law_equals_its_python_run():
    # Reference: the same kernel run as Python (fast_paths.python_function), at the rig's upper-wall state with a
    # pitch rate (the immersion-rate term of every station): equal to 1e-12 relative.
    from supercav_fmu import dynamics as dynamics_module
    from supercav_fmu.fast_paths import python_function
    from validation import linear
    from validation.rig import MapCase, case_simulation

    trim = linear.cached_rig_trim(8.5, 40.0, "upper")
    sim = case_simulation(MapCase(0.0, 8.5, 40.0, 0.0), planing_model=3)
    dynamics = sim.dynamics
    cavity, pressure = dynamics.steady_cavity(trim.state, trim.controls, trim.sigma, trim.spacing)
    state = np.array(trim.state, dtype=float)
    state[12] = 0.3
    compiled = dynamics._load_values(state, trim.controls, cavity, pressure)
    entry = python_function(dynamics_module._loads_entry)
    arguments = (state, *dynamics._kernel_inputs(trim.controls, cavity, pressure), np.zeros(3))
    python = entry(*arguments)
    np.testing.assert_allclose(np.array(python, dtype=float), np.array(compiled, dtype=float), rtol=1e-12,
                               atol=1e-9)


def test_in_partial_cavitation_the_closure_region_carries_no_strip_load():
    # Reference: the rule of dynamics.strip_planing_kernel (docs/physics-planing-fins.md section 3b): behind the
    # first station where the body section lies beyond the wall all round (R_c + |d| <= r: the closure region,
    # the wetted_length branch) nothing is loaded as planing. The Table 3 40 deg balance in the steady cavity of
    # 1.6 sigma (4.42 m long, shorter than the 5 m body; the cavity radius falls below the 170 mm body at 3.54 m):
    # the strip law's resultant acts at 3.28 m (measured), ahead of 3.4 m; before the rule (a review found it) the
    # closing stations carried 269 kN and the resultant lay aft. The 98 kN left come from the converging wall ahead
    # of the closure on the offset body: the planing law extrapolated (see the docs), as the transom law does when
    # its transom lies there (135 kN at 1.3 sigma).
    from validation import linear

    trim = linear.trim_point(40.0)
    cavity, pressure = trim.dynamics.steady_cavity(trim.state, trim.controls, 1.6 * trim.sigma, trim.spacing)
    assert cavity.length < trim.dynamics.vehicle.length
    loads, groups = strip_twin(trim.dynamics).load_groups(trim.state, trim.controls, cavity, pressure)
    force, moment = groups["planing"]
    resultant_station = trim.dynamics.vehicle.x_cg - moment[2] / force[1]
    assert loads.planing_force > 0.0 and resultant_station < 3.4
    default = trim.dynamics.loads(trim.state, trim.controls, cavity, pressure)
    assert default.planing_force == 0.0 and default.wetted_length > 0.0   # the transom behind the closure
