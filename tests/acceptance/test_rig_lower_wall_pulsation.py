"""The model's rig has no steady lower-wall planing: what its cavity gas treatment has to do with it.

Not a paper number: a check of what the failing ``tank/regime/lower_wall_planing/steady`` ([P] section
10, regime 1) depends on, documented in docs/rig-runs.md sections 12-13. Case
``validation.rig_pulsation.REPORT_CASE`` (8.5 m/s, +7.5 deg adapter, start 0.1 deg above the model's
lower-wall trim psi* = -1.414 deg), in process, 1 s, under the three ``cavity_pressure_mode`` values:

* 0, the model's gas balance: the cavity pulsates (the breathing mode is linearly unstable, section 12)
  and the 0.1 deg disturbance grows: measured 2026-12-12 amplification 13.75, sigma between 0.0000 and
  0.0572 over t >= 0.3 s (sigma0 = 0.0206);
* 1, the cavity pressure held at the start's value (no breathing mode, p_c independent of the motion):
  it decays, amplification 0.71;
* 2, sigma held at the cavitator's current depth (no breathing mode, p_c following the depth at once):
  it grows again, amplification 9.62.

Thresholds (set after these measurements, stated): modes 0 and 2 amplify the disturbance more than 2x,
mode 0 brings sigma below half of its start value (since 2026-12-14: swings it by more than half of it, below),
mode 1 does not amplify it (< 1). So on the assumed
statically balanced rig the lower-wall planing is steady only with a constant cavity pressure (a tail-heavy
rig holds it through the pulsation for the 1 s window: tests/acceptance/test_rig_mass_balance_regimes.py, docs/rig-runs.md
section 14). A model change that damped the breathing mode,
or changed how p_c answers the pitch motion, would move these and fail the test.

The numbers above were measured on 2026-12-12, before the k_tv 0.0735 refit; they were not re-measured with the 48 pinned tests
of docs/rig-runs.md section 26. Re-measured by the h19 audit on 2026-12-13 with the consistent k_tv 0.0735 (same case,
same code path, this module's earlier rig): psi* = -1.267 deg (start -1.167 deg); amplification 8.24 (mode 0), 0.85
(mode 1), 11.53 (mode 2); in mode 0 sigma between 0.0001 and 0.0554 over t >= 0.3 s, sigma0 = 0.0190. The thresholds
are unchanged and hold; mode 1's margin to its bound 1 is now 0.15.

Re-measured on 2026-12-14 with the time loop of that day (the RK4 stages against the sections aged to their instant,
and p_c held over a step at its extrapolated mid-step value: docs/physics-cavity.md section 2 item 3): amplification
9.86 (mode 0), 0.90 (mode 1), 12.41 (mode 2); in mode 0 sigma between 0.0140 and 0.0353 over t >= 0.3 s (sigma0 =
0.0190), no longer below half of sigma0: the coupling half a step late had deepened the pulsation. The sigma
threshold is therefore restated as the pulsation itself: in mode 0 sigma's range over the window above half of
sigma0 (measured 1.12 sigma0), in mode 1 below a tenth of it (measured 0.028 sigma0). The gain thresholds hold.
"""

from __future__ import annotations

import pytest

from validation import rig, rig_pulsation

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = [pytest.mark.slow, pytest.mark.earlier_rig]


def test_lower_wall_planing_is_steady_only_with_a_constant_cavity_pressure():
    case, frames = rig_pulsation.report_case_frames()
    offset = case.start_pitch_deg - case.trim_pitch_deg
    assert offset == pytest.approx(rig.TRIM_START_OFFSET_DEG)
    gains = {treatment: rig.disturbance_amplification(frame, case.trim_pitch_deg, offset)
             for treatment, frame in frames.items()}
    balance = frames[rig_pulsation.GAS_BALANCE]
    sigma0 = float(balance["cavitation_number"].iloc[0])
    window = balance["time_s"] >= rig_pulsation.SIGMA_WINDOW_START
    assert gains[rig_pulsation.GAS_BALANCE] > 2.0, gains
    swing = balance.loc[window, "cavitation_number"]
    assert float(swing.max() - swing.min()) > 0.5 * sigma0
    held = frames[rig_pulsation.HELD]
    held_swing = held.loc[held["time_s"] >= rig_pulsation.SIGMA_WINDOW_START, "cavitation_number"]
    assert float(held_swing.max() - held_swing.min()) < 0.1 * sigma0
    assert gains[rig_pulsation.HELD] < 1.0, gains
    assert gains[rig_pulsation.SIGMA_HELD] > 2.0, gains
