"""docs/rig-runs.md section 15 by validation.rig_energy: the energy of the rig's swings (measured numbers).

Numbers measured with the module on 2026-12-12 (h = 1 ms), tolerances set after measuring: the documented values
are given to two digits, and the tolerances (0.01 J, 0.01 Hz, 0.005 in restitution) keep them while catching a
change of the model or of the breakdown. Re-measured on 2026-12-13 with the consistent twin-vortex constant k_tv
0.0735 (docs/rig-runs.md section 26; same module, same step, same tolerances); the tests give the values of k_tv
0.0971 too, which are section 15's.
"""

from __future__ import annotations

import pytest

from validation import rig, rig_energy
from validation.tank_data import load_rig_assumptions, load_tank_test

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = pytest.mark.earlier_rig

def _run(start_pitch, speed, mode, duration):
    ASSUMED, TANK = load_rig_assumptions(), load_tank_test()  # noqa: N806 (read after the module's rig is selected)
    parameters = rig.rig_parameters(ASSUMED, TANK, start_pitch_deg=start_pitch, towing_speed=speed,
                                    cavity_pressure_mode=mode)
    inputs = rig.rig_inputs(ASSUMED, TANK, rotary_angle_deg=0.0)
    return rig_energy.energy_run(parameters, inputs, duration=duration)


def test_sustained_mode_1_cycle_planing_feeds_cavitator_drains():
    """Mode 1, 10 m/s, 0 deg adapter, psi0 +2 deg, 3 s: five whole cycles after 0.5 s at 2.07 Hz; per cycle the
    planing gives +0.648 J and the cavitator takes -0.681 J, fins +0.033 J; the works close on the kinetic energy to
    round-off. With k_tv 0.0971 (section 15: +0.49 / -0.52 J): four cycles at 2.14 Hz, +0.490 / -0.515 / +0.025 J.
    The claim is unchanged: the planing feeds the swing, the cavitator drains it, the sum is zero. Re-measured
    2026-12-14 with the time loop of stage-aged sections (docs/vehicle.md "The step of the section 7 runs"): five
    cycles at 2.107 Hz, +0.732 / -0.758 / +0.025 J; and again with the stages' own eq. (9) axis lift: five cycles at
    2.112 Hz, +0.750 / -0.774 / +0.023 J."""
    run = _run(2.0, 10.0, 1, 3.0)
    assert run.stop_reason == ""
    assert abs(run.closure_residual) < 1e-9
    cycle = rig_energy.cycle_works(run, rig.SETTLE_TIME)
    assert cycle["cycles"] == 5
    assert cycle["frequency_Hz"] == pytest.approx(2.112, abs=0.01)
    assert cycle["W_planing"] == pytest.approx(0.750, abs=0.01)
    assert cycle["W_cavitator"] == pytest.approx(-0.774, abs=0.01)
    assert cycle["W_fins"] == pytest.approx(0.023, abs=0.01)
    assert abs(cycle["W_sum"]) < 0.01   # a sustained cycle


def test_upper_wall_contact_restitution_mode_1():
    """Mode 1, 7 m/s, 0 deg adapter, psi0 -2 deg: the upper-wall contact at 0.204-0.313 s reverses the swing with
    restitution |omega_out / omega_in| = 12.91 / 52.62 deg/s = 0.245, the planing taking -0.613 J. With k_tv 0.0971:
    contact at 0.194-0.295 s, 7.65 / 55.02 = 0.139, -0.69 J (section 15's 0.12 took omega_out at the start of the
    last contact step). Re-measured 2026-12-14 with the time loop of stage-aged sections: contact at 0.205-0.312 s,
    restitution 0.229, -0.617 J."""
    run = _run(-2.0, 7.0, 1, 0.5)
    episodes = rig_energy.contact_episodes(run)
    upper = episodes[(episodes.wall == "upper") & (episodes.duration_ms > 50.0)]
    assert len(upper) == 1
    row = upper.iloc[0]
    assert row.t_in_s == pytest.approx(0.205, abs=1e-9) and row.reversed
    assert row.restitution == pytest.approx(0.229, abs=0.005)
    assert row.W_planing_J == pytest.approx(-0.617, abs=0.01)
