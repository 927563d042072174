"""fig9/open_loop_depth_change: a run the model stopped (not a divergence event) does not count as diverged.

Criterion (validation.vehicle.fig9_checks): diverged = a divergence event (DIVERGENCE_EVENTS: surface, afterbody out
of the cavity, cavity collapse), or max |H - H0| > reference (10 x the stabilised run's) and still growing >= 1.5 x
per 100 m ([P] section 7, Fig. 9 a: unstable in depth). "model range" and "non-finite" are the model's own failures,
not an instability (vehicle.DIVERGENCE_EVENTS); a run they stop at 150 m has growth windows that reach back to its
start, so a linear ramp of 0.05 m measured 3.0 x 'growth' and passed. Synthetic runs; tolerance 0 (yes/no).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from validation import vehicle


def _run(distance, depth, event=None):
    run = vehicle.Run(40.0, pd.DataFrame({"distance [m]": distance, "depth [m]": depth}), event, "synthetic",
                      None, 0.0)
    run.simulation = type("Stub", (), {"law": 17})()
    return run


def _held():
    return _run(np.linspace(0.0, 500.0, 501), np.full(501, 10.0) + 1e-4)


def test_a_run_stopped_by_the_model_is_not_a_divergence():
    distance = np.linspace(0.0, 150.0, 151)
    stopped = _run(distance, 10.0 + 0.05 * distance / 150.0, event="non-finite")
    check = vehicle.fig9_checks({40.0: stopped}, {40.0: _held()})[0]
    assert check.id == "fig9/open_loop_depth_change/40" and check.status == "fail"
    # its growth (3.0) and value (0.05 m > 0.001 m) meet the numbers the note gives, so the note and the criterion
    # must say why it fails
    assert "stopped by the model (non-finite) before its distance, so its growth does not count" in check.note
    assert "in a run no other event stopped" in check.criterion


def test_a_growing_run_to_its_distance_and_a_divergence_event_still_pass():
    distance = np.linspace(0.0, 500.0, 501)
    growing = _run(distance, 10.0 + 1e-3 * np.exp(distance / 100.0))
    assert vehicle.fig9_checks({40.0: growing}, {40.0: _held()})[0].status == "pass"
    surfaced = _run(np.linspace(0.0, 150.0, 151), np.linspace(10.0, 9.9, 151), event="surface")
    assert vehicle.fig9_checks({40.0: surfaced}, {40.0: _held()})[0].status == "pass"
