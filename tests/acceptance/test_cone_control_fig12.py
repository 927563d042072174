"""Acceptance: cavity control by the cone angle, qualitative behaviour of Fig. 12 ([P] section 9).

Source: Semenenko, Moroz, Kochin & Naumova, "Dynamics of supercavitating vehicles with cone
cavitators", section 9 and Fig. 12 (step of beta_n from 60 to 90 deg at fixed D_n). The paper's
text (section 9) states:

1. "the cavity reaction onto the beta_n variation is of a delayed nature";
2. "The cavitation drag increases with increasing beta_n";
3. "the skin friction drag decreases due to decreasing the wetted surface of the model";
4. "In this case, the total drag decreases as well."

Fig. 12 is not printed as numbers, so these are qualitative checks. Case: module defaults of
cone_control (D_n = 50 mm ASSUMPTION, Q_in = 72.125 l/s, V = 120 m/s, H = 10 m, L = 5 m,
D_b = 0.34 m; paper section 5), step at t = 0.5 s, 12 s simulated at 4 ms (the gas relaxation time
of this cavity is ~5 s, so the run must be long enough for the final state to be near steady).
"""

from __future__ import annotations

import math

import pytest

from supercav_fmu import cone_control as cc

STEP_TIME = 0.5  # [s]
TIME_STEP = 4.0e-3  # [s]


@pytest.fixture(scope="module")
def fig12():
    case = cc.ConeControlCase(
        cone_angle=cc.step_schedule(math.radians(60.0), math.radians(90.0), STEP_TIME),
        duration=12.0, time_step=TIME_STEP)
    return cc.run_cone_control(case)


def _at(frame, time):
    return frame.iloc[(frame["time_s"] - time).abs().idxmin()]


def test_partial_cavitation_at_the_start(fig12):
    # Fig. 12 b has c_bx > 0 at the start: the 60 deg cavity closes ahead of the transom.
    start = fig12.iloc[0]
    assert start["cavity_length_ratio"] < 1.0
    assert start["c_bx"] > 0.0


def test_cavity_responds_with_a_delay(fig12):
    # Statement 1, "the cavity reaction ... is of a delayed nature", by the report's criterion (validation.vehicle:
    # fig12/delay): the 90 % settling times of L_c and p_c after the beta_n step are at least FIG12_DELAY_TRANSITS = 10
    # section transit times L_c / V (~0.04 s here; a cavity laid section by section without the gas balance settles
    # within about one). The factor was chosen on 2026-12-13 after the 6.6 s (L_c) and 4.9 s (p_c) had been seen.
    # Until then this test asked for one transit time, which the measured times exceed 130-170 times, and for L_c
    # and p_c one step after the step within 1 % of before, which holds by the order of the step's updates (an
    # acceptance audit of 2026-12-13).
    from validation.vehicle import FIG12_DELAY_TRANSITS

    before = _at(fig12, STEP_TIME - TIME_STEP)
    assert _at(fig12, STEP_TIME)["cone_angle_rad"] == pytest.approx(math.radians(90.0))
    transit_time = before["cavity_length_m"] / before["speed_m_s"]
    for column in ("cavity_length_m", "cavity_pressure_Pa"):
        assert cc.response_time(fig12, column, STEP_TIME, 0.9) >= FIG12_DELAY_TRANSITS * transit_time, column


def test_cavitation_drag_goes_up(fig12):
    # Statement 2: c_nx after the step (final) above c_nx before it.
    assert fig12["c_nx"].iloc[-1] > _at(fig12, STEP_TIME - TIME_STEP)["c_nx"]


def test_friction_drag_goes_down_as_the_cavity_grows(fig12):
    # Statement 3: the wetted surface shrinks (the cavity gets longer) and c_bx decreases.
    before = _at(fig12, STEP_TIME - TIME_STEP)
    final = fig12.iloc[-1]
    assert final["cavity_length_m"] > before["cavity_length_m"]
    assert final["wetted_area_m2"] < before["wetted_area_m2"]
    assert final["c_bx"] < before["c_bx"]


def test_total_drag_goes_down(fig12):
    # Statement 4: total c_x = c_nx + c_bx, final below the value before the step. (Honest note: in
    # this model c_x first jumps UP with c_nx at the step and falls below its old value only as the
    # cavity and its gas settle; see docs/physics-ventilation.md.)
    assert fig12["c_x"].iloc[-1] < _at(fig12, STEP_TIME - TIME_STEP)["c_x"]


def test_fig13_depth_step_is_partly_compensated_by_the_cone_angle():
    # [P] section 9, Fig. 13: depth 5 m -> 10 m compensated by beta_n 60 -> 89 deg; "During the
    # regulation, the total model drag increased due to the cavitation drag growth." Checked here:
    # after 6 s the compensated cavity is longer than the uncompensated one (beta_n held at 60 deg),
    # and c_nx and c_x are above their values before the step. Not checked (model result, see
    # docs/physics-ventilation.md): full restoration of the 5 m cavity length - with the supply held
    # at 72.125 l/s the compensation here is partial.
    compensated = cc.run_cone_control(cc.fig13_case(time_step=TIME_STEP, duration=6.0))
    uncompensated = cc.run_cone_control(cc.fig13_case(time_step=TIME_STEP, duration=6.0,
                                                      cone_angle=math.radians(60.0)))
    assert compensated["cavity_length_m"].iloc[-1] > uncompensated["cavity_length_m"].iloc[-1]
    start = compensated.iloc[0]
    assert compensated["c_nx"].iloc[-1] > start["c_nx"]
    assert compensated["c_x"].iloc[-1] > start["c_x"]
