"""Unit tests of the section 7 divergence criteria and the Fig. 9 checks of validation.vehicle on synthetic
runs (no simulation).

The criteria themselves are assumptions of the validation (the paper prints no numbers for Fig. 9):
docs/vehicle.md "What the simulation shows".
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from validation import vehicle


def synthetic_run(distance, depth, event=None, simulation=None):
    frame = pd.DataFrame({"distance [m]": distance, "depth [m]": depth})
    return vehicle.Run(40.0, frame, event, event or "ran to the end", simulation, 0.0)


def fig9_pair(open_error, held_error, held_event=None):
    """Synthetic Fig. 9 runs over 500 m from H0 = 10 m: the open loop's |H - H0| = open_error exp((s - 500 m)
    / 100 m) (largest at the end, growing e = 2.72 x per 100 m), the stabilised run's a ramp to held_error
    (law (17), as at 40 deg). Returns {check id: Check} of vehicle.fig9_checks."""
    distance = np.arange(0.0, 500.5, 0.5)
    free = synthetic_run(distance, 10.0 + open_error * np.exp((distance - 500.0) / 100.0))
    held = synthetic_run(distance, 10.0 + held_error * distance / 500.0, held_event, SimpleNamespace(law=17))
    return {check.id: check for check in vehicle.fig9_checks({40.0: free}, {40.0: held})}


def test_departure_distance_is_the_first_exceedance_of_the_band():
    """|H - H0| = 1e-3 exp(s / 100 m): exceeds 1 m first at s = 100 ln(1000) = 690.8 m (grid of 1 m)."""
    distance = np.arange(0.0, 1500.0, 1.0)
    run = synthetic_run(distance, 10.0 + 1e-3 * np.exp(distance / 100.0))
    assert vehicle.departure_distance(run) == pytest.approx(691.0, abs=1e-12)
    climbing = synthetic_run(distance, 10.0 - 1e-3 * np.exp(distance / 100.0))  # either direction counts
    assert vehicle.departure_distance(climbing) == pytest.approx(691.0, abs=1e-12)


def test_departure_distance_of_a_bounded_run_is_nan_and_its_check_fails():
    """A run that stays within 0.5 m of H0 has not left the 1 m band: NaN, check 'fail', value = its end."""
    distance = np.arange(0.0, 1500.0, 1.0)
    run = synthetic_run(distance, 10.0 + 0.5 * np.sin(distance / 50.0))
    assert math.isnan(vehicle.departure_distance(run))
    (check,) = vehicle.departure_checks({40.0: run})
    assert check.status == "fail" and check.value == pytest.approx(1499.0)
    assert check.id == "stability/open_loop_departure/40" and check.reference == vehicle.DEPARTURE_DISTANCE


def test_a_divergence_event_counts_as_departure_where_it_ended_the_run():
    """Reaching the surface (or leaving the cavity) inside the band counts at the event's distance; a run
    stopped by the model's own failure ('model range') does not."""
    distance = np.arange(0.0, 400.0, 1.0)
    depth = 10.0 + 0.1 * distance / 400.0
    assert vehicle.departure_distance(synthetic_run(distance, depth, "surface")) == pytest.approx(399.0)
    assert math.isnan(vehicle.departure_distance(synthetic_run(distance, depth, "model range")))
    (check,) = vehicle.departure_checks({40.0: synthetic_run(distance, depth, "surface")})
    assert check.status == "pass"


def test_a_departure_without_growth_fails():
    """An audit of 2026-12-13: a slow drift of the balance is not the instability of section 7. Reference: the
    Fig. 9 a growth rule, vehicle.OPEN_LOOP_GROWTH_PER_100M = 1.5 per 100 m, exact. Synthetic runs stopped 25 m
    after leaving the 1 m band: a ramp H - H0 = s / 1000 m (growth (1.025) / (0.925) = 1.11) fails with the exit
    named; 1e-3 exp(s / 100 m) (growth about e) passes at 691 m. Until then any exit passed."""
    distance = np.arange(0.0, 1025.5, 0.5)
    (drift,) = vehicle.departure_checks({40.0: synthetic_run(distance, 10.0 + distance / 1000.0)})
    assert drift.status == "fail" and "left the band at 1000 m without growing" in drift.note
    assert drift.value == pytest.approx(1025.0)
    distance = np.arange(0.0, 716.5, 0.5)
    (growing,) = vehicle.departure_checks({40.0: synthetic_run(distance, 10.0 + 1e-3 * np.exp(distance / 100.0))})
    assert growing.status == "pass" and growing.value == pytest.approx(691.0, abs=0.5)


def test_depth_error_growth_compares_the_last_two_100_m():
    """H - H0 = 1e-3 (exp(s / 100 m) - 1) over 500 m: (e^5 - 1) / (e^4 - 1) = 2.750; a constant offset gives 1."""
    distance = np.arange(0.0, 500.5, 0.5)
    growing = synthetic_run(distance, 10.0 + 1e-3 * np.exp(distance / 100.0))
    assert vehicle.depth_error_growth(growing) == pytest.approx((math.e ** 5 - 1) / (math.e ** 4 - 1), rel=1e-12)
    offset = synthetic_run(distance, np.where(distance > 0.0, 10.2, 10.0))
    assert vehicle.depth_error_growth(offset) == pytest.approx(1.0)


@pytest.mark.parametrize("held_error, status", [(0.0099, "pass"), (0.02, "fail")])
def test_closed_loop_check_is_the_absolute_band(held_error, status):
    """fig9/closed_loop_depth_error: reference vehicle.CLOSED_LOOP_LIMIT = 0.01 m (docs/vehicle.md "Holds
    depth"), exact comparison. With an open loop of 1 m (50-100 x, growing: it diverges) a stabilised error of
    9.9 mm passes and one of 20 mm fails."""
    checks = fig9_pair(1.0, held_error)
    held = checks["fig9/closed_loop_depth_error/40"]
    assert held.value == pytest.approx(held_error, rel=1e-12)
    assert held.reference == vehicle.CLOSED_LOOP_LIMIT
    assert held.status == status
    assert checks["fig9/open_loop_depth_change/40"].status == "pass"


def test_the_open_to_closed_loop_ratio_is_tested_once_in_the_open_loop_check():
    """The 10 x ratio (vehicle.OPEN_LOOP_GROWTH_FACTOR) belongs to the divergence criterion only: stabilised
    5 mm (inside the 0.01 m band) against an open loop of 30 mm (6 x, growing) passes the closed-loop check
    and fails the open-loop one (reference 10 x 5 mm = 0.05 m). Exact comparisons. (Before the review of
    2026-12-12 the closed-loop check also asked for < 0.1 x the open loop and failed here too.)"""
    checks = fig9_pair(0.03, 0.005)
    held, free = checks["fig9/closed_loop_depth_error/40"], checks["fig9/open_loop_depth_change/40"]
    assert held.status == "pass" and held.reference == vehicle.CLOSED_LOOP_LIMIT
    assert free.status == "fail"
    assert free.reference == pytest.approx(vehicle.OPEN_LOOP_GROWTH_FACTOR * 0.005, rel=1e-12)


def test_closed_loop_check_fails_a_run_ended_by_an_event():
    """A stabilised run that ended by an event ('afterbody out of the cavity') has not held depth over 500 m,
    however small its error (1 mm): status 'fail'."""
    checks = fig9_pair(1.0, 0.001, held_event="afterbody out of the cavity")
    assert checks["fig9/closed_loop_depth_error/40"].status == "fail"



def test_threshold_checks_state_their_criterion_from_the_constants_they_use(monkeypatch):
    """The report shows a threshold check's criterion instead of its tolerance 0 (review of 2026-12-12: the
    page read '± 0 m' and a +1430 % deviation). The words come from the constants the status uses, so they
    follow them (here the defaults, then a growth factor of 20, a band of 0.02 m and a horizon of 900 m)."""
    checks = fig9_pair(open_error=0.05, held_error=0.001)
    assert checks["fig9/open_loop_depth_change/40"].criterion == (
        "value > reference (= 10 × the stabilised run's) and still growing ≥ 1.5× per 100 m in a run no other event "
        "stopped; or a divergence event")
    assert checks["fig9/closed_loop_depth_error/40"].criterion == "value < reference (= 0.01 m) and no event"
    flat = synthetic_run(np.arange(0.0, 100.0), np.full(100, 10.0))
    assert vehicle.departure_checks({40.0: flat})[0].criterion == (
        "|H - H0| > 1 m while still growing ≥ 1.5× per 100 m, or a divergence event, within reference (= 1500 m); "
        "value: where")
    monkeypatch.setattr(vehicle, "OPEN_LOOP_GROWTH_FACTOR", 20.0)
    monkeypatch.setattr(vehicle, "CLOSED_LOOP_LIMIT", 0.02)
    monkeypatch.setattr(vehicle, "DEPARTURE_DISTANCE", 900.0)
    checks = fig9_pair(open_error=0.05, held_error=0.001)
    assert "(= 20 × the stabilised run's)" in checks["fig9/open_loop_depth_change/40"].criterion
    assert "(= 0.02 m)" in checks["fig9/closed_loop_depth_error/40"].criterion
    assert "(= 900 m)" in vehicle.departure_checks({40.0: flat})[0].criterion


def test_the_fig12_delay_check_can_fail():
    """An audit of 2026-12-13: fig12/delay compared L_c one step after the beta_n step, which is unchanged by the order
    of the step's updates, so it could not fail. Reference: validation.vehicle.fig12_checks: L_c's 90 % settling time
    against FIG12_DELAY_TRANSITS transit times L_c / V. A synthetic cavity of 4.6 m at 120 m/s (transit 38.3 ms) that
    jumps to its new length at the step fails; one that settles over 2 s passes (exact)."""
    import numpy as np
    import pandas as pd

    from validation import vehicle

    time = np.arange(0.0, 4.0, vehicle.FIG12_TIME_STEP)
    step = vehicle.FIG12_STEP_TIME

    def frame(length):
        return pd.DataFrame({"time_s": time, "cavity_length_m": length, "speed_m_s": np.full(time.size, 120.0),
                             "c_nx": np.where(time < step, 0.35, 0.5), "c_bx": np.where(time < step, 0.5, 0.1),
                             "c_x": np.where(time < step, 0.85, 0.6)})

    jump = frame(np.where(time < step, 4.6, 4.9))
    slow = frame(np.where(time < step, 4.6, 4.9 - 0.3 * np.exp(-(time - step) / 0.8)))
    (jumped,) = [c for c in vehicle.fig12_checks(jump) if c.id == "fig12/delay"]
    (delayed,) = [c for c in vehicle.fig12_checks(slow) if c.id == "fig12/delay"]
    assert jumped.status == "fail" and jumped.value == 0.0
    assert jumped.reference == pytest.approx(vehicle.FIG12_DELAY_TRANSITS * 4.6 / 120.0, rel=1e-12)
    assert delayed.status == "pass" and delayed.value > 1.0


def test_the_fig13_drag_checks_follow_the_papers_statement_and_can_fail():
    """[P] section 9, Fig. 13: "During the regulation, the total model drag increased due to the cavitation drag
    growth". validation.vehicle.fig13_checks compares c_nx and c_x after the run with their start (exact, a sign).
    Synthetic runs: drag rising passes both; c_x falling fails fig13/total_drag_up alone; c_nx falling fails
    fig13/cavitator_drag_up alone. Until 2026-12-13 the statement was an acceptance test only, not in the report."""
    import numpy as np
    import pandas as pd

    from validation import vehicle

    time = np.linspace(0.0, 6.0, 7)

    def run(c_nx_end, c_x_end, length_end):
        c_nx, c_x = np.linspace(0.40, c_nx_end, time.size), np.linspace(0.60, c_x_end, time.size)
        return pd.DataFrame({"time_s": time, "cavity_length_m": np.linspace(5.6, length_end, time.size),
                             "c_nx": c_nx, "c_bx": c_x - c_nx, "c_x": c_x})

    held = run(0.40, 0.62, 4.6)

    def statuses(controlled):
        return {c.id: c.status for c in vehicle.fig13_checks({"with beta_n control": controlled,
                                                               "beta_n held at 60 deg": held})}

    assert statuses(run(0.55, 0.70, 4.9)) == {"fig13/partial_compensation": "pass", "fig13/cavitator_drag_up": "pass",
                                             "fig13/total_drag_up": "pass"}
    assert statuses(run(0.55, 0.58, 4.9))["fig13/total_drag_up"] == "fail"
    assert statuses(run(0.55, 0.58, 4.9))["fig13/cavitator_drag_up"] == "pass"
    assert statuses(run(0.35, 0.70, 4.9))["fig13/cavitator_drag_up"] == "fail"
    assert statuses(run(0.55, 0.70, 4.5))["fig13/partial_compensation"] == "fail"


def test_the_fig13_compensation_is_the_share_of_the_shortening():
    """[P] section 9, Fig. 13: raising beta_n compensates the cavity's shortening by the depth step. The check's value
    is the compensated share (L_c controlled - L_c held) / (L_c start - L_c held): synthetic lengths 5.6 m at the
    start, 4.6 m held, 4.9 m controlled give 0.3 (exact, 1e-12); 5.6 m (the start restored) 1; a controlled cavity
    shorter than the held one a negative share and "fail"; a held cavity that did not shorten NaN and "fail".
    Until 2026-12-13 the value was 1 or 0, which hid how much of the shortening the control undid."""
    import numpy as np
    import pandas as pd

    from validation import vehicle

    time = np.linspace(0.0, 6.0, 7)

    def run(length_end, length_start=5.6):
        c_nx, c_x = np.linspace(0.40, 0.55, time.size), np.linspace(0.60, 0.70, time.size)
        return pd.DataFrame({"time_s": time, "cavity_length_m": np.linspace(length_start, length_end, time.size),
                             "c_nx": c_nx, "c_bx": c_x - c_nx, "c_x": c_x})

    def compensation(controlled, held):
        checks = vehicle.fig13_checks({"with beta_n control": controlled, "beta_n held at 60 deg": held})
        return next(c for c in checks if c.id == "fig13/partial_compensation")

    partial = compensation(run(4.9), run(4.6))
    assert partial.value == pytest.approx(0.3, rel=1e-12) and partial.status == "pass"
    assert "30 % of the shortening compensated" in partial.note
    assert compensation(run(5.6), run(4.6)).value == pytest.approx(1.0, rel=1e-12)
    worse = compensation(run(4.4), run(4.6))
    assert worse.value == pytest.approx(-0.2, rel=1e-12) and worse.status == "fail"
    unshortened = compensation(run(5.7), run(5.6))
    assert math.isnan(unshortened.value) and unshortened.status == "fail"
    assert "did not shorten, so there is no shortening to compensate" in unshortened.note and "nan" not in unshortened.note


def _stepped(run, internal_step):
    """``run`` with a simulation stub that names its time step [s] (what fig9_step_checks reads)."""
    return vehicle.Run(run.cone_angle, run.frame, run.event, run.reason,
                       SimpleNamespace(settings=SimpleNamespace(internal_step=internal_step), law=17), 0.0)


#: The coarse open loops of test_step_doubled_check_asks_for_the_same_verdict: |H - H0| [m] against distance [m].
COARSE_OPEN_LOOPS = {
    "growing": lambda distance: 0.2 * np.exp((distance - 500.0) / 100.0),  # 0.2 m, e per 100 m: diverged
    "not growing": lambda distance: 0.04 * np.minimum(distance / 200.0, 1.0),  # 0.04 m from 200 m on: growth 1
}


@pytest.mark.parametrize("coarse, value", [("growing", 1.0), ("not growing", 0.0)])
def test_step_doubled_check_asks_for_the_same_verdict(coarse, value):
    """fig9/open_loop_step_doubled (2026-12-14): the open loop repeated at twice the step must give Fig. 9 a's verdict
    again (reference 1, exact), judged against the fine step's threshold (10 x its stabilised run). Synthetic runs: the
    fine open loop 0.3 m growing e per 100 m against a held 0.3 mm (threshold 3 mm): diverged. A coarse one of 0.2 m
    growing e again: the same verdict, 1. A coarse one of 0.04 m, above the threshold, that has stopped growing
    (flat over the last 200 m, growth 1 < 1.5): not diverged by the growth rule alone, 0, and the check fails. The
    1 ms open loop at 40 deg was like that one (38 mm, growth 0.96) while the 0.1 ms run diverges (217 mm, 3.24).
    (Until a review of 2026-12-14 the second case was 0.04 exp((s - 500 m) / 1e9 m), whose |H - H0| from its own
    start is 2e-8 m: below the threshold, so the growth rule was never reached.)"""
    distance = np.arange(0.0, 500.5, 0.5)
    fine = _stepped(synthetic_run(distance, 10.0 + 0.3 * np.exp((distance - 500.0) / 100.0)), 1e-4)
    coarse = _stepped(synthetic_run(distance, 10.0 + COARSE_OPEN_LOOPS[coarse](distance)), 2e-4)
    assert coarse.frame["depth [m]"].sub(10.0).abs().max() > 10 * 3e-4  # above the threshold in both cases
    held = _stepped(synthetic_run(distance, 10.0 + 3e-4 * distance / 500.0), 1e-4)
    (check,) = vehicle.fig9_step_checks({40.0: fine}, {40.0: held}, {40.0: coarse})
    assert check.id == "fig9/open_loop_step_doubled/40" and check.reference == 1.0
    assert check.value == value and check.status == ("pass" if value else "fail")
    assert "at h = 0.1 ms" in check.note and "at 0.2 ms" in check.note
    # a numerical verification (the code against itself at another step), and the part's tagging keeps it so
    assert check.note.startswith("[verification] ") and vehicle._tagged(check).note == check.note


def test_open_loop_diverged_is_the_fig9_rule():
    """vehicle.open_loop_diverged, the rule fig9_checks and fig9_step_checks share: a divergence event alone; else
    max |H - H0| above the reference and growing >= 1.5 x per 100 m in a run no other event stopped."""
    distance = np.arange(0.0, 500.5, 0.5)
    growing = 10.0 + 0.3 * np.exp((distance - 500.0) / 100.0)
    assert vehicle.open_loop_diverged(synthetic_run(distance, growing), 0.003)
    assert not vehicle.open_loop_diverged(synthetic_run(distance, growing), 0.5)  # below the reference
    assert not vehicle.open_loop_diverged(synthetic_run(distance, growing, "model range"), 0.003)
    assert vehicle.open_loop_diverged(synthetic_run(distance, np.full_like(distance, 10.0), "surface"), 0.003)
    flat = 10.0 + 0.3 * np.minimum(distance / 100.0, 1.0)  # stopped growing after 100 m
    assert not vehicle.open_loop_diverged(synthetic_run(distance, flat), 0.003)


def test_table3_checks_the_values_beyond_eq1_too():
    """Table 3 at 80 and 90 deg (balances beyond eq. (1)'s 20 deg): since 2026-12-14 (a review) the values are checked
    as at the other columns (10 % / 5 %) besides the sign; reference the paper's columns, e.g. delta_z* 24.6956 deg at
    80 (validation.paper_reference.TABLE3_DELTA_Z_DEG). A synthetic frame 1 % off passes, 20 % off fails, and the
    note says that eq. (1) was continued."""
    from validation import paper_reference as ref
    rows = [{"cone_angle [deg]": beta, "delta_z* [deg]": factor * ref.TABLE3_DELTA_Z_DEG[beta].value,
             "delta_z* paper [deg]": ref.TABLE3_DELTA_Z_DEG[beta].value,
             "psi* [deg]": factor * ref.TABLE3_PSI_DEG[beta].value, "psi* paper [deg]": ref.TABLE3_PSI_DEG[beta].value,
             "note": ""} for beta, factor in ((80.0, 1.01), (90.0, 1.2))]
    checks = {check.id: check for check in vehicle.table3_checks(pd.DataFrame(rows))}
    assert set(checks) == {f"table3/{kind}/{beta}" for kind in ("sign", "delta_z", "psi") for beta in (80, 90)}
    assert checks["table3/delta_z/80"].status == "pass" and checks["table3/psi/80"].status == "pass"
    assert checks["table3/delta_z/90"].status == "fail" and checks["table3/psi/90"].status == "fail"
    assert checks["table3/sign/90"].status == "pass"
    assert "eq. (1) continued linearly" in checks["table3/psi/80"].note


def test_the_table3_figure_names_what_table3_checks_checks():
    """The report's Table 3 figure descriptor (vehicle.table3_figure_comparison) names the columns whose delta_z* and
    psi* table3_checks compares and those where it also checks the sign; reference: the ids table3_checks makes from a
    frame of every paper column (validation.paper_reference.TABLE3_DELTA_Z_DEG). A review of 2026-12-14 found the
    figure saying "at 80, 90 deg only the sign of delta_z* (psi* not compared)" after those values were checked too."""
    import re

    from validation import paper_reference as ref
    rows = [{"cone_angle [deg]": beta, "delta_z* [deg]": ref.TABLE3_DELTA_Z_DEG[beta].value,
             "delta_z* paper [deg]": ref.TABLE3_DELTA_Z_DEG[beta].value, "psi* [deg]": ref.TABLE3_PSI_DEG[beta].value,
             "psi* paper [deg]": ref.TABLE3_PSI_DEG[beta].value, "note": ""} for beta in sorted(ref.TABLE3_DELTA_Z_DEG)]
    ids = [check.id for check in vehicle.table3_checks(pd.DataFrame(rows))]
    compared, tolerance = vehicle.table3_figure_comparison()
    valued = re.match(r"Table 3 delta_z\*, psi\* at ([0-9, ]+) deg; at ([0-9, ]+) deg", compared)
    assert valued, compared
    assert [f"table3/psi/{beta}" for beta in valued.group(1).split(", ")] == [i for i in ids if "/psi/" in i]
    assert [f"table3/sign/{beta}" for beta in valued.group(2).split(", ")] == [i for i in ids if "/sign/" in i]
    assert "not compared" not in compared and "10 %" in tolerance and "5 %" in tolerance


def test_the_fig9_checks_compute_the_open_loop_criteria_once(monkeypatch):
    """vehicle.run's Fig. 9 part (vehicle.fig9_all_checks, 2026-12-14): fig9_checks and fig9_step_checks each computed
    open_loop_criteria for the same runs; now once, with the same checks (ids, values, references, statuses, notes:
    exact equality with the two functions called alone) and the same criteria for the figure. Synthetic runs of
    test_step_doubled_check_asks_for_the_same_verdict at two cone angles, one coarse open loop growing, one not."""
    distance = np.arange(0.0, 500.5, 0.5)
    fine = {beta: _stepped(synthetic_run(distance, 10.0 + 0.3 * np.exp((distance - 500.0) / 100.0)), 1e-4)
            for beta in (40.0, 60.0)}
    held = {beta: _stepped(synthetic_run(distance, 10.0 + 3e-4 * distance / 500.0), 1e-4) for beta in fine}
    coarse = {40.0: _stepped(synthetic_run(distance, 10.0 + COARSE_OPEN_LOOPS["growing"](distance)), 2e-4),
              60.0: _stepped(synthetic_run(distance, 10.0 + COARSE_OPEN_LOOPS["not growing"](distance)), 2e-4)}
    alone = vehicle.fig9_checks(fine, held) + vehicle.fig9_step_checks(fine, held, coarse)
    expected_criteria = vehicle.open_loop_criteria(fine, held)
    calls = []
    original = vehicle.open_loop_criteria
    monkeypatch.setattr(vehicle, "open_loop_criteria", lambda *args: calls.append(args) or original(*args))
    together, criteria = vehicle.fig9_all_checks(fine, held, coarse)
    assert len(calls) == 1
    assert together == alone and criteria == expected_criteria
    assert [check.status for check in together if "step_doubled" in check.id] == ["pass", "fail"]
