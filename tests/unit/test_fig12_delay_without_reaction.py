"""fig12/delay must fail for a cavity that does not react to the beta_n step (audit of the report's checks).

Reference: 10 cavity transit times L_c / V before the step (validation.vehicle.FIG12_DELAY_TRANSITS; [P] section 9:
'the cavity reaction onto the beta_n variation is of a delayed nature'), criterion value >= reference. With L_c
constant, cone_control.response_time returns inf (no change to settle), which passed the check: no reaction is not a
delayed reaction.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from validation import vehicle


def _frame(length):
    time = np.arange(0.0, 12.0 + 1e-9, vehicle.FIG12_TIME_STEP)
    return pd.DataFrame({"time_s": time, "cavity_length_m": length(time), "speed_m_s": 120.0,
                         "c_nx": np.where(time < 0.5, 0.35, 0.51), "c_bx": np.where(time < 0.5, 0.4, 0.1),
                         "c_x": np.where(time < 0.5, 0.75, 0.61)})


def test_a_cavity_without_reaction_fails_the_delay_check():
    check = vehicle.fig12_checks(_frame(lambda t: np.full_like(t, 5.0)))[0]
    assert check.id == "fig12/delay" and check.status == "fail"
    # the value is inf, which 'value >= reference' would pass: the criterion and the note must say why it fails
    assert check.criterion.startswith("value finite and >= reference")
    assert "L_c does not change after the beta_n step" in check.note and "inf s" not in check.note


def test_a_slow_reaction_still_passes():
    check = vehicle.fig12_checks(_frame(lambda t: 5.0 + np.where(t < 0.5, 0.0, 1.0 - np.exp(-(t - 0.5) / 2.0))))[0]
    assert check.status == "pass" and check.value > check.reference
