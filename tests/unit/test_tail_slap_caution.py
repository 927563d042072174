"""Simulation.tail_slap_step_warning: a free vehicle's tail-slap at a step too coarse for an open-loop amplitude.

Reference: docs/vehicle.md "The step of the section 7 runs" (measured 2026-12-14): the Fig. 9 a open loop at 40 deg
(balanced start, autopilot off, the 0.01 rad/s seed) tail-slaps from about 1.2 s, with 48 changes between planing
contact and none over 500 m at 1 ms, and its max |H - H0| converges at first order in the step (38 mm at 1 ms, 217 mm
at 0.1 ms); the stabilised run (law (17)) keeps contact (0-2 changes). With the time loop of e1dd041/c642799
(re-measured 2026-12-14): 85 changes at 1 ms, 186 / 275 mm at 1 / 0.1 ms; the stabilised run 2 changes. With the
stages' own eq. (9) axis lift (re-measured 2026-12-14): 63 changes at 1 ms, 281.0 / 284.5 mm at 1 / 0.1 ms,
the stabilised run 0 changes, and the disk's open loop 1348.5 / 1447.6 / 1460.4 mm at 1 / 0.5 / 0.1 ms. The caution
needs >= 20 changes (simulation.TAIL_SLAP_CONTACT_CHANGES) at a step above 0.5 ms (TAIL_SLAP_CONVERGED_STEP; 0.2 ms
until then). Exact thresholds.
"""

from __future__ import annotations

from supercav_fmu import simulation
from validation import vehicle


def _run(autopilot, internal_step=1.0e-3, distance=500.0):
    return vehicle.run_case(40.0, autopilot=autopilot, internal_step=internal_step, stop_distance=distance,
                            pitch_rate_seed=vehicle.FIG9_PITCH_RATE_SEED).simulation


def test_the_fig9_open_loop_at_1_ms_is_cautioned():
    sim = _run(False)
    assert sim.contact_changes >= simulation.TAIL_SLAP_CONTACT_CHANGES
    text = sim.tail_slap_step_warning
    assert text is not None and "tail-slaps" in text and "internal_step = 0.001 s" in text
    assert f"{sim.contact_changes} changes" in text and "internal_step <= 0.0005 s" in text


def test_no_caution_before_the_tail_slap_or_for_the_stabilised_run():
    assert _run(False, distance=100.0).tail_slap_step_warning is None  # 0.83 s: before the tail-slap
    held = _run(True)
    assert held.contact_changes < simulation.TAIL_SLAP_CONTACT_CHANGES and held.tail_slap_step_warning is None


def test_no_caution_at_a_converged_step(monkeypatch):
    # the same open loop judged at a step at the limit: the count alone does not caution (the run is made at 1 ms and
    # its settings read as 0.5 ms, so that the test does not pay for a 0.5 ms run)
    sim = _run(False)
    monkeypatch.setattr(sim.settings, "internal_step", simulation.TAIL_SLAP_CONVERGED_STEP)
    assert sim.tail_slap_step_warning is None
    monkeypatch.setattr(sim.settings, "internal_step", 2.0 * simulation.TAIL_SLAP_CONVERGED_STEP)
    assert sim.tail_slap_step_warning is not None
