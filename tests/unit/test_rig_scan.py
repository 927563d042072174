"""validation.rig_scan: the scan of the rig's unknowns and options (docs/rig-runs.md section 15).

Unit tests of the harness (no paper number): the case families as the study listed them, the rig variants as
documented (mean density, fin station, inertia ratio, balanced pivot), the restitution statistic on a known
table, the measurement equal to the report's classifier on the same run, bad input named.
"""

from __future__ import annotations

import collections
import math

import pandas as pd
import pytest

from supercav_fmu.checks import ParameterError
from validation import regimes as rg
from validation import rig, rig_scan
from validation.rig_geometry import model_volume
from validation.tank_data import load_rig_assumptions, load_tank_test

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = pytest.mark.earlier_rig



@pytest.fixture(scope="module")
def assumed():
    """The module's rig (read once the conftest has selected it)."""
    return load_rig_assumptions()


def test_families_list_the_181_runs_of_section_15():
    cases = rig_scan.scan_cases()
    counts = collections.Counter(case.family for case in cases)
    assert len(cases) == 181
    assert counts == {"adapters x speeds": 18, "pivot x inertia": 72, "cycle: inertia x pivot": 12,
                      "model size": 11, "laws, fins, adapters": 48, "rate factor, cones": 20}
    assert {case.cavity_pressure_mode for case in cases} == {0, 1}


def test_unknown_family_is_named():
    with pytest.raises(ParameterError, match=r"family 'ricochets' is not one of \['adapters x speeds'"):
        rig_scan.scan_cases(["ricochets"])
    assert rig_scan.main(["--families", "ricochets"]) == 2


def test_shorter_model_keeps_density_fin_station_and_inertia_ratio(assumed):
    case = rig_scan.ScanCase("model size", 0.0, 10.0, pivot_station=0.45, model_length=0.9, body_diameter=0.10,
                             fin_span=0.042)
    variant = rig_scan.scan_rig(case)
    assert variant.mass / model_volume(variant) == pytest.approx(assumed.mass / model_volume(assumed), rel=1e-12)
    assert variant.fin_station == pytest.approx(0.9 - 0.75 * assumed.fin_chord, abs=1e-12)
    assert variant.pitch_inertia_about_pivot == pytest.approx(0.06 * variant.mass * 0.9 ** 2, rel=1e-12)
    assert variant.pivot_station == variant.mass_centre_station == 0.45
    assert variant.fin_span == 0.042 and variant.body_diameter == 0.10


def test_default_case_is_the_assumed_rig(assumed):
    assert rig_scan.scan_rig(rig_scan.ScanCase("adapters x speeds", 2.0, 8.5)) == assumed
    moved = rig_scan.scan_rig(rig_scan.ScanCase("pivot x inertia", 2.0, 8.5, pivot_station=0.3,
                                                inertia_about_mass_centre=0.4))
    assert (moved.pivot_station, moved.mass_centre_station, moved.pitch_inertia_about_pivot) == (0.3, 0.3, 0.4)


def test_bounce_restitution_counts_dwell_and_skips_rest_starts():
    episodes = pd.DataFrame({
        "wall": ["lower", "upper", "lower", "lower", "upper", "lower"],
        "duration_ms": [80.0, 60.0, 50.0, 20.0, 45.0, 40.0],
        "omega_in": [0.0, -1.0, 0.5, 0.5, -0.8, 0.4],
        "reversed": [True, True, True, True, False, True],
        "restitution": [math.nan, 0.2, 1.2, 9.0, 0.5, 0.6]})
    assert rig_scan.bounce_restitution(episodes, "lower", 0.039) == (3, pytest.approx(0.9))   # 1.2, 0.6
    count, value = rig_scan.bounce_restitution(episodes, "upper", 0.039)
    assert count == 2 and value == pytest.approx(0.2)
    assert math.isnan(rig_scan.bounce_restitution(episodes, "upper", 0.1)[1])


def test_run_case_classifies_as_the_report(assumed):
    """The 1 s verdict of a scan run is the report's classifier on the same run made by rig.run_in_process."""
    case = rig_scan.ScanCase("adapters x speeds", 2.0, 8.5, 7.5, cavity_pressure_mode=1)
    row = rig_scan.run_case(case)
    assert list(row) == rig_scan.COLUMNS
    tank = load_tank_test()
    frame = rig.run_in_process(rig.rig_parameters(assumed, tank, start_pitch_deg=2.0, towing_speed=8.5,
                                                  cavity_pressure_mode=1),
                               rig.rig_inputs(assumed, tank, cone_angle_deg=40.0, rotary_angle_deg=7.5))
    expected = rg.classify_run(frame, settle_time=rig.SETTLE_TIME)
    assert frame.attrs["stop_reason"] == row["stop_reason"] == ""
    assert (row["regime_1s"], row["changes_1s"]) == (expected.regime, expected.wall_alternations)
    assert row["regime_long"] == "" and row["gas"] == "p_c held"
    assert row["pitch_max_deg"] == pytest.approx(frame["pitch_deg"].max(), abs=0.0)


def test_stopped_run_is_undetermined():
    """A run the model stops before 1 s is undetermined (as in the map), with the reason kept."""
    row = rig_scan.run_case(rig_scan.ScanCase("adapters x speeds", 2.0, 8.5, 0.0, cavity_pressure_mode=1))
    assert row["stop_reason"].startswith("SimulationStop") and row["t_end_s"] < 1.0
    assert row["regime_1s"] == rg.UNDETERMINED
