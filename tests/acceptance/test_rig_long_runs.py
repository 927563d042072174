"""Longer runs of the model's rig: ricochets by the map's count over a longer window, below the tank's frequency.

Not a paper number as a pass: a check of what the report's ricochet checks (``tank/regime/ricochet``,
``tank/ricochet_frequency``, [P] section 10: ricochet at f = 4.6 Hz) rest on, documented in docs/rig-runs.md
section 16. The report's map runs 1 s and classifies over 0.5-1 s (its cavity's breathing mode grows after
that, section 12); in that window four lower/upper changes need f >~ 3 Hz, and the model's wall-to-wall
cycles are slower (section 15). The 90 grid starts of the 40 deg cone run to 2 s and classified over 0.5-2 s
(``validation.rig_pulsation.long_runs``, in process, default 1 ms step), measured 2026-12-12 with k_tv 0.0971:

* gas balance (the model): ricochet 1 of 90 (psi0 -6 deg, 8.5 m/s, delta_z +7.5 deg: spectral 1.86 Hz,
  crossings 2.13 Hz, 5 changes), the other 89 undetermined (most stopped by the model within 2 s);
* p_c held (cavity_pressure_mode 1, a diagnostic): ricochet 3 (+2 deg, 10 m/s, 0 deg: 2.14 / 2.10 Hz;
  +4 deg, 8.5 m/s, +14 deg: 3.17 / 3.15 Hz; -2 deg, 8.5 m/s, 0 deg: 1.31 / 1.27 Hz), lower-wall planing 11,
  upper-wall planing 5.

The classifier is the map's, unchanged (>= 4 lower/upper changes, contacts >= 39 ms), which over the 1.5 s
window admits cycles down to about 1.3 Hz (two periods), where the map's 0.5 s window needs about 3 Hz; the 2 s
length was chosen after section 15's energy study. Tested here (three of those runs): each is classified a
ricochet over 0.5-2 s and its spectral frequency is within 5 % of the value measured above (tolerance set after
the measurement, stated; the frequency estimator itself is good to 1 %: tests/unit/test_regimes.py). All three
measured values are 31-60 % below 4.6 Hz, so the band alone keeps them below the tank's frequency: the model's
ricochet, where this longer window finds it, does not reproduce 4.6 Hz (a prediction, nothing fitted).

The three tested runs were re-measured on 2026-12-13 with the consistent twin-vortex constant k_tv 0.0735
(docs/rig-runs.md section 26; the 90-start survey above was not rerun): each is still a ricochet over 0.5-2 s, at
spectral 1.746 Hz (crossings 1.85 Hz, 5 changes; was 1.858), 2.074 Hz (6 changes; was 2.138) and 3.184 Hz
(8 changes; was 3.170), 31-62 % below 4.6 Hz. The expected values below are these; the 5 % tolerance is kept.

Re-measured on 2026-12-14 with the time loop of stage-aged sections and the new section's lift at the step's end
(docs/vehicle.md "The step of the section 7 runs"): the first two are ricochets as before (within the 5 %); the
third (p_c held, +4 deg, 8.5 m/s, 14 deg adapter) is no longer one: 2 alternations (36 counting every contact),
lower 23 % / upper 48 % / none 29 % of 0.5-2 s, undetermined. It stays in the list with that outcome. With the
cavity pressure held over a step at its extrapolated mid-step value (the same day; docs/physics-cavity.md section 2
item 3) the gas-balance run's ricochet is at 1.508 Hz (1.746 with the coupling half a step late).
"""

from __future__ import annotations

import pytest

from validation import regimes as rg
from validation import rig, rig_pulsation

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = [pytest.mark.slow, pytest.mark.earlier_rig]

CASES = [  # (treatment, start pitch [deg], speed [m/s], delta_z [deg], measured spectral frequency [Hz] or None)
    (rig_pulsation.GAS_BALANCE, -6.0, 8.5, 7.5, 1.508),  # 1.746 until 2026-12-14; 1.858 with k_tv 0.0971
    (rig_pulsation.HELD, 2.0, 10.0, 0.0, 2.074),  # 2.138 with k_tv 0.0971
    (rig_pulsation.HELD, 4.0, 8.5, 14.0, None),  # 3.184 until 2026-12-14 (3.170 with k_tv 0.0971); undetermined since
]


@pytest.mark.parametrize("treatment, pitch, speed, rotary, measured_hz", CASES)
def test_longer_runs_ricochet_below_the_tank_frequency(treatment, pitch, speed, rotary, measured_hz):
    case = rig.MapCase(pitch, speed, 40.0, rotary)
    table = rig_pulsation.long_runs([case], treatments=(treatment,))
    row = table.iloc[0]
    if measured_hz is None:
        assert row["regime"] == rg.UNDETERMINED and row["wall_alternations"] == 2, row.to_dict()
        return
    assert row["regime"] == rg.RICOCHET, row.to_dict()
    assert row["frequency_Hz"] == pytest.approx(measured_hz, rel=0.05)
