"""validation.fin_wetting: the study of the fin_wetting option (docs/physics-planing-fins.md section 5).

The default column must be the report's: the rig's linearised pitch mode at 7 / 8.5 / 10 m/s, 40 deg cone,
1.35 / 1.62 / 2.07 Hz (docs/linearisation.md section 6, the report's ``linear/rig/<V>/40/pitch_mode_frequency``;
tolerance 0.005 Hz, the docs' rounding); with ``fin_wetting = 1`` the table's values of 2026-12-12 (tolerance
1e-3 Hz: the linearisation is deterministic, this guards the documented numbers). Re-measured 2026-12-13 with the
consistent twin-vortex fit (docs/rig-runs.md section 26): 1.330 / 1.609 / 2.088 Hz and, with ``fin_wetting = 1``,
1.351 / 2.263 / 2.430 Hz (the values above were measured with k_tv 0.0971).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from validation import fin_wetting

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = pytest.mark.earlier_rig


@pytest.mark.parametrize("wetting, expected", [(0, [1.330, 1.609, 2.088]), (1, [1.351, 2.263, 2.430])])
def test_pitch_mode_table_reproduces_the_documented_frequencies(wetting, expected):
    table = fin_wetting.pitch_mode_table(wetting)
    assert list(table["speed [m/s]"]) == list(fin_wetting.FREQUENCY_SPEEDS)
    assert list(table["contact"]) == ["upper"] * 3
    tolerance = 0.005 if wetting == 0 else 1e-3
    np.testing.assert_allclose(table["f [Hz]"], expected, rtol=0, atol=tolerance)


def test_regime_counts_lists_the_ricochets_with_their_frequency():
    table = pd.DataFrame({"regime": ["ricochet", "undetermined", "undetermined"], "start_pitch_deg": [2.0, 0.0, 4.0],
                          "towing_speed_m_s": [8.5, 7.0, 7.0], "cone_angle_deg": [40.0] * 3,
                          "rotary_angle_deg": [0.0] * 3, "frequency_Hz": [2.0675, np.nan, np.nan]})
    counts = fin_wetting.regime_counts(table)
    assert counts["undetermined"] == 2 and counts["ricochet"] == 1
    assert counts["ricochet cases"] == "psi0 +2 deg, 8.5 m/s, 40 deg, delta_z +0 deg: 2.07 Hz"
