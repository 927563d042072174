"""Unit test of validation.vehicle_domain (the planing domain along a vehicle run).

Reference: docs/vehicle.md "The planing law's domain along the runs" (measured 2026-12-13): from the 40 deg
balance the body is wetted at the transom only (1 of the 100 stations, share 0.01) and the nose frustum is dry.
The run here is the first 11 m (10 samples of 0.01 s) of the Fig. 9 b case; tolerance: exact for the flags, 0.005 on the share.
"""

from __future__ import annotations

import math

import pytest

from supercav_fmu.checks import ParameterError
from validation import vehicle as vh
from validation import vehicle_domain


def test_the_balanced_40_deg_run_stays_in_the_domain_over_its_first_11_m():
    run = vehicle_domain.domain_run("Fig. 9 b start", 40.0, True, None, 0.0, vh.FIG9_PITCH_RATE_SEED, 11.0)
    assert run.samples == 10 and run.event is None and run.distance >= 11.0
    assert run.frustum_wetted_share == 0.0 and math.isnan(run.first_frustum_wetting)
    assert run.max_wetted_share == pytest.approx(0.01, abs=0.005)
    assert "nose frustum wetted in 0.0 %" in run.text()


def test_bad_sample_interval_is_refused():
    with pytest.raises(ParameterError, match="sample_interval"):
        vehicle_domain.domain_run("x", 40.0, True, None, 0.0, 0.0, 12.0, sample_interval=0.0)
