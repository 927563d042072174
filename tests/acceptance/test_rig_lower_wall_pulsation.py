"""Why the model's rig has no steady lower-wall planing: the cavity's breathing-mode pulsation.

Not a paper number: a check of the mechanism behind the failing ``tank/regime/lower_wall_planing/steady``
([P] section 10, regime 1), documented in docs/rig-runs.md sections 12-13. Case
``validation.rig_pulsation.REPORT_CASE`` (8.5 m/s, +7.5 deg adapter, start 0.1 deg above the model's
lower-wall trim psi* = -1.414 deg), in process, 1 s:

* with the model's gas balance the cavity pulsates (the breathing mode is linearly unstable, section 12)
  and the 0.1 deg disturbance grows: measured 2026-12-12 amplification 13.75, sigma between 0.0000 and
  0.0572 over t >= 0.3 s (sigma0 = 0.0206);
* with the cavity pressure held at the start's value (the diagnostic) it decays: amplification 0.71,
  sigma 0.0207-0.0212.

Thresholds (set after these measurements, stated): the gas-balance run must amplify the disturbance
more than 2x and bring sigma below half of its start value; the held run must not amplify it (< 1). A
model change that damped the breathing mode, or one that made the lower-wall trim itself unstable with
p_c held, would fail this test.
"""

from __future__ import annotations

import pytest

from validation import rig, rig_pulsation

pytestmark = pytest.mark.slow


def test_pulsation_breaks_the_lower_wall_planing_and_held_pressure_keeps_it():
    case, frames = rig_pulsation.report_case_frames()
    offset = case.start_pitch_deg - case.trim_pitch_deg
    assert offset == pytest.approx(rig.TRIM_START_OFFSET_DEG)
    balance, held = frames[rig_pulsation.GAS_BALANCE], frames[rig_pulsation.HELD]
    sigma0 = float(balance["cavitation_number"].iloc[0])
    gain_balance = rig.disturbance_amplification(balance, case.trim_pitch_deg, offset)
    gain_held = rig.disturbance_amplification(held, case.trim_pitch_deg, offset)
    window = balance["time_s"] >= rig_pulsation.SIGMA_WINDOW_START
    assert gain_balance > 2.0, gain_balance
    assert float(balance.loc[window, "cavitation_number"].min()) < 0.5 * sigma0
    assert gain_held < 1.0, gain_held
