"""The rig cavity's pinch-offs follow the breathing mode, they do not start it (docs/rig-runs.md section 22).

Measured 2026-12-13 (``python -m validation.rig_pinch_off``, in process, the report's default rig): at every one
of the 30 lower-wall trim starts the first detached piece of at least 0.1 % of the cavity volume comes
0.10-0.30 s *after* the cavitation number first reaches zero (checked every step; the breathing mode of section 12
grown to full amplitude); removing the detached gas from the cavity (mass-conserving, not the model's treatment)
stops 24 of the 30 runs within 2 s against 6 of 30 with the gas kept. The test reruns one start (8.5 m/s, the
0 deg adapter, trim + 0.1 deg) and asserts the two orderings stated there, no tolerance on times: the first
piece after the first sigma = 0; the run with the gas removed stopping before 2 s and before the run with it kept.

The 30-start numbers above were measured before the k_tv 0.0735 refit (commit e5eb2f0, 09:38, against 8876fc0,
14:28). Re-run by the h19 audit on 2026-12-13 (``python -m validation.rig_pinch_off``, consistent k_tv 0.0735): with
the gas removed 20 of the 30 runs stop within 2 s, against 6 of 30 with it kept (the ordering the test asserts
holds; the 0.10-0.30 s delay was not re-derived).
"""

from __future__ import annotations

import math

import pytest

from validation import rig_pinch_off, rig_pulsation


@pytest.fixture(scope="module")
def runs():
    case = next(c for c in rig_pulsation.lower_trim_cases()
                if c.speed == 8.5 and c.rotary_angle_deg == 0.0 and c.start_data.endswith("+0.1 deg"))
    return {remove: rig_pinch_off.pinch_off_run(case, remove_gas=remove, duration=2.0) for remove in (False, True)}


def test_pieces_detach_only_after_sigma_has_reached_zero(runs):
    for run in runs.values():
        assert not math.isnan(run.first_sigma_zero_time) and not math.isnan(run.first_pinch_time)
        assert run.first_pinch_time > run.first_sigma_zero_time, rig_pinch_off.format_run(run)


def test_removing_the_detached_gas_does_not_bound_the_pulsation(runs):
    kept, removed = runs[False], runs[True]
    assert removed.gas_removed > 0.0 and kept.gas_removed == 0.0
    assert removed.stop_reason, rig_pinch_off.format_run(removed)
    assert removed.end_time < 2.0 and removed.end_time < kept.end_time, (rig_pinch_off.format_run(kept),
                                                                         rig_pinch_off.format_run(removed))


def test_the_linear_breathing_theory_gives_the_growth_at_the_default_rig_trim():
    """Section 22's reading rests on section 12's linear theory (no pinch-off in it) giving the time loop's growth
    on the default rig too. Measured 2026-12-13 (``python -m validation.breathing --cases rig-lower-trim``, 8.5 m/s,
    delta_z 0, start at the lower-wall trim, gas mass x (1 + 1e-6), 0.6 s, h = 0.5 ms): 23.05 Hz, +7.32 1/s against
    the predicted 23.07 Hz, +6.52 1/s. Tolerances section 12's, fixed there before this case was run (but written
    after section 12's own exploratory runs of 2026-12-12, as its test module says:
    tests/acceptance/test_cavity_breathing_stability.py): frequency 2 %, growth rate 15 % (the O(h) growth of the
    explicit section update; +6.99 1/s at 0.25 ms). Re-measured 2026-12-13 with the
    consistent twin-vortex fit (docs/rig-runs.md section 26) on the 0.8 s record ``breathing.DURATIONS`` now gives:
    24.03 Hz, +6.82 1/s against the predicted 24.12 Hz, +6.25 1/s (on 0.6 s the pencil's growth was +5.36, -14 %, its
    fit not converged in the record's length)."""
    from validation import breathing

    result, linear, _ = breathing.measure("rig-lower-trim", 5e-4, breathing.DURATIONS["rig-lower-trim"])
    frequency, rate = breathing.prediction(linear)
    nearest = min(result.modes, key=lambda mode: abs(mode[0] - frequency))
    assert nearest[0] == pytest.approx(frequency, rel=0.02), (result.modes, frequency, rate)
    assert nearest[1] == pytest.approx(rate, rel=0.15), (result.modes, frequency, rate)
