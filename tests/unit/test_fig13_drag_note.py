"""fig13/total_drag_up: the note says whether the depth step alone raises c_x (audit of the report's checks).

[P] section 9, Fig. 13: 'During the regulation, the total model drag increased due to the cavitation drag growth'.
Criterion: c_x after 6 s > c_x at the start (sign, tolerance 0). In the report's runs the regulated c_x goes
0.345 -> 0.702 (c_nx +0.162, c_bx +0.195) and with beta_n held at 60 deg 0.345 -> 0.836: the sign holds without any
cavitation-drag growth, so the note must say it (synthetic frames with those numbers).
"""

from __future__ import annotations

import pandas as pd

from validation import vehicle


def _frame(c_nx, c_bx, length):
    return pd.DataFrame({"c_nx": c_nx, "c_bx": c_bx, "c_x": [a + b for a, b in zip(c_nx, c_bx)],
                         "cavity_length_m": length})


def test_the_total_drag_note_gives_the_held_run_and_the_split():
    runs = {"with beta_n control": _frame([0.345, 0.507], [0.0, 0.195], [5.59, 4.87]),
            "beta_n held at 60 deg": _frame([0.345, 0.346], [0.0, 0.490], [5.59, 4.62])}
    check = {c.id: c for c in vehicle.fig13_checks(runs)}["fig13/total_drag_up"]
    assert check.status == "pass"
    assert "c_nx +0.162, c_bx +0.195" in check.note and "c_x 0.345 -> 0.836" in check.note
    assert "does not test 'due to the cavitation drag growth'" in check.note
