"""Unit tests of the report's check of the tank's stable cavity (validation.breathing.tank_cavity_check).

What is verified (each test states its reference and tolerance):

* the Paryshev ratio over the tank's printed conditions, against the hand formula of sigma_v;
* the check's rule: the largest growth rate is the value, < 0 passes (tag "predicted"), otherwise a failure tagged
  "not reproduced"; no rows is an error;
* the roots at a lower-wall trim are the breathing theory's at that rig Simulation (the rig-lower-trim case of
  validation.breathing, docs/rig-runs.md section 22: +6.52 1/s at 23.07 Hz; +6.25 1/s at 24.12 Hz since the
  consistent twin-vortex fit of section 26).
"""

from __future__ import annotations

import math

import pytest

from supercav_fmu import constants
from supercav_fmu.checks import ParameterError
from validation import breathing
from validation.report import note_tag


def test_the_tank_paryshev_ratios_follow_the_printed_conditions():
    # reference: sigma_v = (p_atm + rho g H - p_v) / (rho V^2 / 2) over the printed sigma 0.03-0.04, V 7-10 m/s,
    # H = 0.15 m ([P] section 2); tolerance 1e-12 relative (the same formula)
    def ratio(speed, sigma):
        sigma_v = (constants.ATMOSPHERIC_PRESSURE + constants.WATER_DENSITY * constants.GRAVITY * 0.15
                   - constants.VAPOUR_PRESSURE) / (0.5 * constants.WATER_DENSITY * speed ** 2)
        return sigma_v / sigma

    low, high = breathing.tank_paryshev_ratios()
    assert low == pytest.approx(ratio(10.0, 0.04), rel=1e-12)
    assert high == pytest.approx(ratio(7.0, 0.03), rel=1e-12)
    assert low > 2.645 * 10  # far above the threshold the breathing theory reproduces (section 12)


def _row(rate, speed=8.5):
    return breathing.TankCavityRoot(speed, 40.0, 0.0, -1.0, 0.02, 2.78, 23.0, rate)


def test_the_check_passes_only_when_every_trim_is_damped():
    # reference: the criterion "value < 0 1/s at every lower-wall trim"; the value is the largest growth rate
    damped = breathing.tank_cavity_check([_row(-3.0), _row(-0.5, 10.0)])
    assert damped.passed and damped.value == -0.5 and note_tag(damped.note) == "predicted"
    growing = breathing.tank_cavity_check([_row(-3.0), _row(+0.2, 10.0)])
    assert not growing.passed and growing.value == 0.2 and note_tag(growing.note) == "not reproduced"
    assert "largest at 10 m/s" in growing.note and growing.id == "tank/cavity/breathing_stable"
    assert "stable supercavitation flow" in growing.source
    with pytest.raises(ParameterError, match="rows is empty"):
        breathing.tank_cavity_check([])


def test_the_roots_are_the_breathing_theorys_at_the_trim():
    # reference: docs/rig-runs.md section 22, the rig-lower-trim case (8.5 m/s, delta_z 0, the default rig's lower-wall
    # trim): predicted +6.52 1/s at 23.07 Hz, re-measured 2026-12-13 with the consistent twin-vortex fit (section 26)
    # +6.25 1/s at 24.12 Hz; tolerance 0.01 1/s and 0.01 Hz (printed digits); and exactly the
    # prediction of the same Simulation built by validation.breathing.build_simulation
    trims = [case for case in breathing.lower_trim_cases() if case.start_data == "lower-wall trim"
             and case.speed == 8.5 and case.rotary_angle_deg == 0.0]
    assert len(trims) == 1
    (row,) = breathing.tank_cavity_roots(trims)
    frequency, rate = breathing.prediction(breathing.breathing_case(breathing.build_simulation("rig-lower-trim", 2.5e-4)))
    assert (row.frequency, row.growth_rate) == (frequency, rate)
    assert row.growth_rate == pytest.approx(6.25, abs=0.01) and row.frequency == pytest.approx(24.12, abs=0.01)
    assert row.paryshev_ratio == pytest.approx(row.vapour_sigma / row.sigma) and row.paryshev_ratio > 100
    assert math.isclose(row.trim_pitch_deg, trims[0].start_pitch_deg)
