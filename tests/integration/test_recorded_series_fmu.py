"""A recorded series listed in tank_data, compared by the report's rig part through the real FMU (issue 5).

| check                                              | reference                                | tolerance       |
|----------------------------------------------------|------------------------------------------|-----------------|
| recorded_runs.for_report through the FMU: the      | the fixture is that run (psi0 0 deg,     | regime equal;   |
| series' regime check, table and figure             | 10 m/s, classified lower-wall planing)   | pitch 1e-9 deg  |

The series is a FIXTURE (tests/conftest.py ``listed_series``): the in-process rig run written in the recorded
schema in a copy of tank_data; the FMU run from its header's starting data must reproduce it to round-off.
"""

from __future__ import annotations

import json

import pandas as pd
import pytest

from validation import recorded_runs, report, rig
from validation.tank_data import load_rig_assumptions, load_tank_test


@pytest.fixture(scope="module")
def fmu_rig(fmu_path):
    instance = rig.FmuRig(fmu_path)
    yield instance
    instance.close()


def test_listed_series_is_compared_through_the_fmu(fmu_rig, listed_series, tmp_path):
    assumptions, tank = load_rig_assumptions(), load_tank_test()
    # a FIXTURE: the default rig's lower-wall planing run (0 deg, 10 m/s; the report's map), written as a record
    parameters = rig.rig_parameters(assumptions, tank, start_pitch_deg=0.0, towing_speed=10.0)
    recorded = rig.run_in_process(parameters, rig.rig_inputs(assumptions, tank), duration=1.0)
    toml = listed_series("lower_wall_planing", "tank_run_10", recorded,
                         ["# start_pitch_deg: 0", "# towing_speed_m_s: 10", "# rotary_angle_deg: 0"])
    out = tmp_path / "report"
    checks = recorded_runs.for_report(out, load_tank_test(toml), fmu_rig.run, assumptions)
    (check,) = checks
    assert check.id == "tank/series/tank_run_10/regime" and check.status == "pass", check.note
    table = pd.read_csv(out / "recorded_series.csv").set_index("column")
    assert table.loc["pitch_deg", "max_abs_error"] < 1e-9
    assert table.loc["wall_contact", "agreement_fraction"] == 1.0
    figure = out / "figures" / "rig_recorded_tank_run_10.png"
    assert figure.read_bytes()[:8] == report.PNG_SIGNATURE
    manifest = json.loads((out / "figures" / "manifest.json").read_text(encoding="utf-8"))
    assert [f["name"] for f in manifest["figures"]] == ["recorded_tank_run_10"]
