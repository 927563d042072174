"""tank/regime/<regime>: a regime found on a rig picked while looking at the regimes is calibrated, not predicted.

[P] section 10: three regimes recorded 'in dependence on the starting data'. Reference 1 (some case of the map shows
the regime), tolerance 0. The default rig's summary (rig.assumptions_summary) says its length, fins and cone were
'picked from a hand sweep while looking at which regimes appeared ...: the regimes found are not an independent
prediction'; by the project's rule (a model choice made on this very reference) a pass on that rig is tagged
[calibrated]. A rig without that sentence (a user's file) keeps [predicted]. Synthetic map rows.
"""

from __future__ import annotations

import math

import pandas as pd

from validation import regimes as rg
from validation import rig
from validation.report import basis_label


def _table():
    rows = []
    for k, regime in enumerate((rg.NO_CONTACT, rg.LOWER_WALL_PLANING)):
        row = dict.fromkeys(rg.MAP_COLUMNS, math.nan)
        row.update(start_pitch_deg=float(k), towing_speed_m_s=9.0, cone_angle_deg=40.0, regime=regime,
                   reason="synthetic", error="", lower_fraction=0.1 * k, upper_fraction=0.0,
                   wall_alternations=k, rotary_angle_deg=0.0, start_data=rig.GRID_START)
        rows.append(row)
    return pd.DataFrame(rows, columns=rig.RIG_MAP_COLUMNS)


def test_a_regime_found_on_the_default_rig_is_calibrated():
    note = f"ASSUMED rig (tank_data/rig_assumptions.toml): ... picked from a hand sweep: {rig.NOT_INDEPENDENT}."
    check = rig.regime_check(_table(), rg.LOWER_WALL_PLANING, note)
    assert check.status == "pass" and basis_label(check.note) == "calibrated"


def test_a_regime_found_on_another_rig_stays_predicted():
    check = rig.regime_check(_table(), rg.LOWER_WALL_PLANING, "user-supplied rig (x.toml)")
    assert check.status == "pass" and basis_label(check.note) == "predicted"
