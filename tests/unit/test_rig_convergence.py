"""The step-convergence study's plumbing (validation/rig_convergence.py, docs/rig-runs.md section 10).

| test                                  | reference                                               | tolerance |
|---------------------------------------|---------------------------------------------------------|-----------|
| case selection from a map table       | recorded regimes + lower-wall trims at +7.5 / +14 deg   | exact     |
| table of one short case at two steps  | columns, steps, rig.case_runner / rig.regime_table rows | exact     |
| amplification beside a trim           | rig.disturbance_amplification of the same frame         | 1e-12     |
| Markdown table and summary            | one line per case, a cell per step                      | exact     |

Tiny runs only (0.05 s: no sample in the settled window, so the verdict is "undetermined"); the study
itself is ``python -m validation.rig_convergence``.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from validation import regimes as rg
from validation import rig
from validation import rig_convergence as rc
from validation.tank_data import load_rig_assumptions, load_tank_test

STEPS = (2.0e-3, 1.0e-3)


def _map_row(pitch, regime, rotary=0.0, start=rig.GRID_START, trim=math.nan):
    return {"start_pitch_deg": pitch, "towing_speed_m_s": 8.5, "cone_angle_deg": 40.0, "regime": regime,
            "rotary_angle_deg": rotary, "start_data": start, "trim_pitch_deg": trim}


def test_study_cases_are_the_classified_rows_and_the_lower_wall_trims():
    table = pd.DataFrame([
        _map_row(-4.0, rg.UPPER_WALL_PLANING),
        _map_row(0.0, rg.NO_CONTACT),
        _map_row(2.0, rg.RICOCHET, rotary=14.0),
        _map_row(-1.514, rg.UNDETERMINED, 7.5, "lower-wall trim -0.1 deg", -1.414),
        _map_row(-1.414, rg.LOWER_WALL_PLANING, 7.5, "lower-wall trim", -1.414),
        _map_row(-2.0, rg.UNDETERMINED, -7.5, "lower-wall trim", -2.0),  # not a nose-up adapter
        _map_row(1.0, rg.UNDETERMINED),
    ])
    cases = rc.study_cases(table)
    assert [c.start_pitch_deg for c in cases] == [-4.0, 2.0, -1.514, -1.414]
    assert cases[2].start_data == "lower-wall trim -0.1 deg" and cases[2].trim_pitch_deg == -1.414
    assert cases[1].rotary_angle_deg == 14.0 and cases[0].start_data == rig.GRID_START


@pytest.fixture(scope="module")
def short_table():
    case = rig.MapCase(-1.314, 8.5, 40.0, 7.5, "lower-wall trim +0.1 deg", -1.414)
    return case, rc.convergence_table([case], STEPS, duration=0.05, ringing_window_start=0.0)


def test_convergence_table_of_one_short_case_at_two_steps(short_table):
    case, table = short_table
    assert list(table.columns) == rc.COLUMNS
    assert table["internal_step_s"].tolist() == list(STEPS)
    assert (table["start_pitch_deg"] == case.start_pitch_deg).all()
    assert (table["start_data"] == case.start_data).all()
    # 0.05 s: no sample after the report's 0.5 s settle time, so the report's classifier says undetermined
    assert (table["regime"] == rg.UNDETERMINED).all() and (table["error"] == "").all()
    assert np.isfinite(table["sigma_std"]).all() and (table["sigma_std"] >= 0.0).all()
    assert table["frequency_Hz"].isna().all() and (table["frequency_cycles"] == 0).all()
    assert (table["run_time_s"] > 0.0).all()


def test_the_step_reaches_the_model_and_the_amplification_is_the_rigs(short_table):
    case, table = short_table
    assumptions, tank = load_rig_assumptions(), load_tank_test()

    def frame_at(step, duration):
        return rig.run_in_process(rig.rig_parameters(assumptions, tank, start_pitch_deg=case.start_pitch_deg,
                                                     towing_speed=case.speed, internal_step=step),
                                  rig.rig_inputs(assumptions, tank, cone_angle_deg=case.cone_angle_deg,
                                                 rotary_angle_deg=case.rotary_angle_deg), duration=duration)

    short = frame_at(STEPS[1], 0.05)
    assert table["sigma_std"].iloc[1] == pytest.approx(float(np.std(short["cavitation_number"])), abs=1e-12)
    assert table["sigma_std"].iloc[0] != table["sigma_std"].iloc[1]  # the two steps are different runs
    assert math.isnan(table["amplification"].iloc[1])  # no sample after the report's 0.5 s settle time
    # a run reaching into the settled window (0.6 s, 2 ms: cheap): the rig's amplification of the same run
    longer = rc.convergence_table([case], (STEPS[0],), duration=0.6).iloc[0]
    expected = rig.disturbance_amplification(frame_at(STEPS[0], 0.6), case.trim_pitch_deg,
                                             rig.TRIM_START_OFFSET_DEG)
    assert longer["amplification"] == pytest.approx(expected, rel=1e-12) and expected > 0.0
    assert longer["regime"] in rg.REGIMES and longer["error"] == ""


def test_format_table_and_summary(short_table):
    _, table = short_table
    text = rc.format_table(table)
    lines = text.splitlines()
    assert len(lines) == 3  # header, rule, one case
    assert "h = 2 ms" in lines[0] and "h = 1 ms" in lines[0]
    assert lines[2].count("undet.") == 2 and lines[2].endswith("|  |")
    changed = table.copy()
    changed.loc[1, "regime"] = rg.LOWER_WALL_PLANING
    assert len(rc.verdict_changes(changed)) == 2 and rc.verdict_changes(table).empty
    assert rc.format_table(changed).splitlines()[2].endswith("| * |")
    assert "cases whose verdict changes with h: 0 of 1" in rc.summary(table)
