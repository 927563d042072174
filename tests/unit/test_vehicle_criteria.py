"""Unit tests of the section 7 divergence criteria of validation.vehicle on synthetic runs (no simulation).

The criteria themselves are assumptions of the validation (the paper prints no numbers for Fig. 9):
docs/vehicle.md "What the simulation shows".
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from validation import vehicle


def synthetic_run(distance, depth, event=None):
    frame = pd.DataFrame({"distance [m]": distance, "depth [m]": depth})
    return vehicle.Run(40.0, frame, event, event or "ran to the end", None, 0.0)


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


def test_depth_error_growth_compares_the_last_two_100_m():
    """H - H0 = 1e-3 (exp(s / 100 m) - 1) over 500 m: (e^5 - 1) / (e^4 - 1) = 2.750; a constant offset gives 1."""
    distance = np.arange(0.0, 500.5, 0.5)
    growing = synthetic_run(distance, 10.0 + 1e-3 * np.exp(distance / 100.0))
    assert vehicle.depth_error_growth(growing) == pytest.approx((math.e ** 5 - 1) / (math.e ** 4 - 1), rel=1e-12)
    offset = synthetic_run(distance, np.where(distance > 0.0, 10.2, 10.0))
    assert vehicle.depth_error_growth(offset) == pytest.approx(1.0)
