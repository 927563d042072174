"""Acceptance: the tank's ventilated cavity is stable ([P] section 2), on the model's rig (report check
``tank/cavity/breathing_stable``).

Reference: [P] section 2, "Such air-supply rate [Q_in = 6.4-7.2 l/s] made it possible ... to achieve a stable
supercavitation flow", read as a cavity without self-sustained pulsation (ASSUMPTION of reading; docs/rig-runs.md
section 23). Criterion: the least stable oscillatory root of the breathing theory (supercav_fmu.cavity_breathing) has
a negative real part at every lower-wall trim of the report's rig map; tolerance: none (a sign).

Not reproduced: the model's cavity breathes unstably at all ten trims, +6.24 to +6.58 1/s at 21.6-26.6 Hz (measured
2026-12-13 on the default rig with the consistent twin-vortex fit of docs/rig-runs.md section 26; +6.51 to +6.75 at
23-26 Hz before it), as the same theory's Paryshev threshold (sigma_v / sigma > 2.645; here 121-183)
says it must; no mechanism of the model damps it, nor would a fan supply that answers the cavity pressure
(docs/rig-runs.md sections 12, 22, 23). A strict xfail, so that a change that damps it is noticed.
"""

from __future__ import annotations

import pytest

from validation import breathing


@pytest.mark.xfail(strict=True, raises=AssertionError, reason="not reproduced: the model's tank cavity breathes unstably at every lower-wall "
                                       "trim (+6.2 to +6.6 1/s, docs/rig-runs.md sections 23, 26)")
def test_the_tank_cavity_is_stable_at_every_lower_wall_trim():
    rows = breathing.tank_cavity_roots()
    assert len(rows) == 10  # the report map's lower-wall trims (40 deg cone; adapters and speeds with a trim)
    check = breathing.tank_cavity_check(rows)
    assert check.passed, check.note
