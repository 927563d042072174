"""Simulation.step_stability_warning: an internal step beyond the stability boundary of the vehicle's rate damping.

Reference (measured 2026-12-14, supercav_fmu/simulation.py STEP_RATE_LIMIT; docs/fmi.md "Bad input and model
stops"): RK4's stability boundary on the negative real axis, h |lambda| = 2.7853 ([HNW] IV.2), |lambda| the largest
|eigenvalue| of the angular-rate Jacobian with the loads an RK4 stage sees (the cavity's axis bent with each perturbed
state's own cavitator lift, Simulation.RATE_JACOBIAN_STAGE_TIME). The section 5 vehicle at 40 deg, default parameters,
0.5 s runs seeded with initial_pitch_rate = 0.1 deg/s, the time loop since ee1dc7d. Bisection on inertia_y:
unstable (planing contact on and off, none in the 0.1 ms run) below 247.3 kg m^2 at 1 ms with the depth stabiliser,
where h |lambda| = 2.878; 121.1 kg m^2 at 0.5 ms (2.938), 24.18 kg m^2 at 0.1 ms (2.943); without the stabiliser
14.87 kg m^2 at 1 ms (3.320) and 8.244 kg m^2 at 0.5 ms (2.994): 3-19 % beyond RK4's boundary of the start's
linearisation. (With the Jacobian's axis held at the step start's lift, until 2026-12-14, the same boundaries were at
h |lambda| = 0.560 / 0.572 / 0.573 and 1.139 / 1.027, the limits fitted to them 0.56 and 1.03.) The default
inertia_y = 900 kg m^2 gives h |lambda| = 0.791. Roll: unstable below inertia_x = 0.1703-0.1719 kg m^2 at 1 ms,
h |lambda| = 2.795-2.770. The caution fires above 0.85 of the boundary (STEP_RATE_MARGIN). Tolerances: the thresholds
exactly as measured (bisection to 0.5 kg m^2), h |lambda| to 0.005 (the differences' spread between steps 1e-3 and
1e-5 rad/s was 2e-10 with the held axis).
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from supercav_fmu import simulation
from supercav_fmu.simulation import Simulation

SEED = 0.1  # initial_pitch_rate [deg/s] of the measurement


def _start(**parameters) -> Simulation:
    sim = Simulation.from_parameters(parameters)
    sim.initialize()
    return sim


def _step_number(sim: Simulation) -> float:
    return sim.settings.internal_step * float(np.max(np.abs(np.linalg.eigvals(sim.rate_jacobian()))))


def test_the_default_vehicle_at_1_ms_has_no_caution():
    sim = _start()
    assert sim.step_stability_warning is None
    assert _step_number(sim) == pytest.approx(0.791, abs=0.005)


@pytest.mark.parametrize("parameters, measured", [({"inertia_y": 247.3}, 2.878),
                                                  ({"inertia_y": 121.1, "internal_step": 5.0e-4}, 2.938),
                                                  ({"inertia_y": 24.18, "internal_step": 1.0e-4}, 2.943),
                                                  ({"inertia_y": 14.87, "autopilot": False, "delta_z_from_balance": True},
                                                   3.320),
                                                  ({"inertia_y": 8.244, "autopilot": False, "delta_z_from_balance": True,
                                                    "internal_step": 5.0e-4}, 2.994)])
def test_the_caution_fires_at_the_measured_pitch_boundary(parameters, measured):
    limit = simulation.STEP_RATE_LIMIT
    sim = _start(**parameters)
    text = sim.step_stability_warning
    assert text is not None, parameters
    assert f"internal_step = {sim.settings.internal_step:g} s" in text and "pitch/yaw damping" in text, text
    assert f"inertia_y = {parameters['inertia_y']:g} kg m^2" in text and f"h |lambda| = {limit:g}" in text, text
    rate = _step_number(sim) / sim.settings.internal_step
    assert f"largest stable step about {limit / rate:.3g} s" in text, text
    assert _step_number(sim) == pytest.approx(measured, abs=0.005)
    assert limit < _step_number(sim) < 1.2 * limit      # the runs go unstable within 20 % beyond RK4's boundary


def test_no_caution_inside_the_margin_open_loop():
    # 25 kg m^2 open loop: h |lambda| = 1.975 < 0.85 x 2.7853 (and stable at 1 ms: the boundary is 14.87 kg m^2)
    assert _start(inertia_y=25.0, autopilot=False, delta_z_from_balance=True).step_stability_warning is None


def test_the_caution_tells_the_unstable_run_from_the_stable_one():
    # the measured behaviour itself (0.5 s, 1 ms): at 240 kg m^2 (cautioned) the contact chatters, at 900 it does not
    # (and at 540 kg m^2, which chattered with the stages reading the step start's axis lift, it no longer does)
    for inertia, chatters in ((240.0, True), (540.0, False), (900.0, False)):
        sim = _start(inertia_y=inertia, initial_pitch_rate=SEED)
        assert (sim.step_stability_warning is not None) is chatters
        assert sim.run(stop_time=0.5) is None
        assert (sim.contact_changes > 0) is chatters, (inertia, sim.contact_changes)


def test_the_roll_mode_is_held_to_rk4s_boundary():
    unstable = _start(inertia_x=0.1703)
    text = unstable.step_stability_warning
    assert text is not None and "roll damping" in text and "h |lambda| = 2.7853" in text, text
    assert _step_number(unstable) == pytest.approx(2.795, abs=0.005)
    assert _start(inertia_x=1.0).step_stability_warning is None  # roll h |lambda| = 0.51, pitch 0.79, against 2.7853


def test_the_rig_defaults_have_no_caution():
    # the rig's map cases (validation.rig.default_grid; measured 2026-12-14: the largest h |lambda| of the 90 is 0.023)
    from validation import rig
    from validation.tank_data import load_rig_assumptions, load_tank_test

    cases = rig.assumed_cone_grid_cases(rig.default_grid(load_rig_assumptions(), load_tank_test()))
    for case in cases[::15]:
        sim = rig.case_simulation(case)
        assert sim.step_stability_warning is None, case
        assert _step_number(sim) < 0.05, case


def test_the_estimate_is_cheap():
    # measured 2026-12-14: 0.15-0.3 ms of a 45-50 ms initialize()
    sim = _start()
    times = []
    for _ in range(5):
        start = time.perf_counter()
        sim._step_stability_caution()
        times.append(time.perf_counter() - start)
    assert sorted(times)[2] < 0.02
