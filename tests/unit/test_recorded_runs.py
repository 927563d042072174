"""validation.recorded_runs: a recorded series listed in tank_data is compared with the simulated rig (issue 5).

[P] prints no time series and tank_data holds none, so these tests write their own series into a copy of the
tank data in a temporary folder (the ``listed_series`` fixture of tests/conftest.py). FIXTURES, not data: the
"recorded" series of the first tests is a simulated rig run written in the recorded-series schema (its source
line says so), which the comparison must reproduce to round-off; the others are hand-written. Nothing is
written into tank_data/.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from validation import recorded_runs, rig
from validation import regimes as rg
from validation.tank_data import (TANK_DATA_DIR, TankDataError, compare_series, load_rig_assumptions,
                                  load_tank_test, load_time_series)

# The fixture run is the earlier default rig's upper-wall planing (tests/conftest.py); what is tested is the comparison
# of a listed series with its run, which does not depend on the rig.
pytestmark = pytest.mark.earlier_rig
ASSUMED = load_rig_assumptions(TANK_DATA_DIR / "rig_assumptions_balanced_120mm.toml")
#: The start whose run the earlier rig's map classifies an upper-wall planing (docs/rig-runs.md, the map's evidence).
START = {"start_pitch_deg": -6.0, "towing_speed": 7.0}
FIXTURE_SOURCE = "TEST FIXTURE: hand-written by tests/unit/test_recorded_runs.py, not a measurement"


@pytest.fixture(scope="module")
def simulated_upper():
    tank = load_tank_test()
    parameters = rig.rig_parameters(ASSUMED, tank, start_pitch_deg=START["start_pitch_deg"],
                                    towing_speed=START["towing_speed"])
    return rig.run_in_process(parameters, rig.rig_inputs(ASSUMED, tank), duration=1.0)


def test_the_same_run_compares_to_round_off_and_its_regime_check_passes(listed_series, simulated_upper):
    """A series that is the rig's own run (header: its starting data; times offset by 2 s, as a record that
    starts later) compares with zero error; the listed regime (the run's own) passes."""
    assert rg.classify_run(simulated_upper, settle_time=rig.SETTLE_TIME).regime == rg.UPPER_WALL_PLANING
    toml = listed_series("upper_wall_planing", "run_a", simulated_upper,
                         ["# start_pitch_deg: -6", "# towing_speed_m_s: 7"], time_offset=2.0)
    tank = load_tank_test(toml)
    (comparison,) = recorded_runs.comparisons(tank, rig.run_in_process, ASSUMED)
    assert comparison.start == {"start_pitch_deg": -6.0, "towing_speed": 7.0, "rotary_angle_deg": 0.0,
                                "cone_angle_deg": 40.0}
    errors = comparison.errors.set_index("column")
    assert set(errors.index) == {"pitch_deg", "wall_contact", "cavitation_number"}
    assert errors.loc["pitch_deg", "n_points"] == len(simulated_upper)
    assert errors.loc["pitch_deg", "max_abs_error"] < 1e-12
    assert errors.loc["cavitation_number", "max_abs_error"] < 1e-12
    assert errors.loc["wall_contact", "agreement_fraction"] == 1.0
    (check,) = recorded_runs.checks(comparison)
    assert check.id == "tank/series/run_a/regime" and check.status == "pass" and check.value == 1.0
    assert "classified upper_wall_planing" in check.note and "pitch_deg RMS " in check.note
    assert "wall_contact agrees in 100% of 101 samples" in check.note
    assert "run_a.csv" in check.source and "upper_wall_planing" in check.source
    table = recorded_runs.error_table([comparison])
    assert list(table.columns) == recorded_runs.TABLE_COLUMNS and len(table) == 3


def test_listed_under_another_regime_the_check_fails_and_a_ricochet_gets_a_frequency_check(listed_series,
                                                                                            simulated_upper):
    toml = listed_series("ricochet", "run_b", simulated_upper, ["# towing_speed_m_s: 7"])
    (comparison,) = recorded_runs.comparisons(load_tank_test(toml), rig.run_in_process, ASSUMED)
    assert comparison.start["start_pitch_deg"] == pytest.approx(-6.0)   # the first recorded pitch
    regime_check, frequency_check = recorded_runs.checks(comparison)
    assert regime_check.id == "tank/series/run_b/regime" and regime_check.status == "fail"
    assert frequency_check.id == "tank/series/run_b/frequency" and frequency_check.unit == "Hz"
    assert frequency_check.tolerance == rig.FREQUENCY_TOLERANCE
    # the same pitch signal on both sides; the upper-wall run's swing lies below the 0.5 s window's search band (from
    # 1.5 cycles per window, 2.94 Hz): no peak inside it, so no frequency on either side, and the note says why (until
    # an audit of 2026-12-13 both read 2.47 Hz, the band's edge moved by the peak interpolation, and passed)
    assert math.isnan(frequency_check.value) and math.isnan(frequency_check.reference)
    assert frequency_check.status == "fail"
    assert frequency_check.note.count("no spectral peak inside the search band") == 2


def test_a_series_without_a_speed_is_not_compared_and_says_why(listed_series, simulated_upper):
    toml = listed_series("lower_wall_planing", "run_c", simulated_upper)
    (comparison,) = recorded_runs.comparisons(load_tank_test(toml), rig.run_in_process, ASSUMED)
    assert comparison.simulated is None
    (check,) = recorded_runs.checks(comparison)
    assert check.status == "fail" and math.isnan(check.value)
    assert "[not compared]" in check.note and "'# towing_speed_m_s:'" in check.note


def test_a_towing_speed_column_is_used_when_the_header_has_none(tmp_path):
    path = tmp_path / "run_d.csv"
    path.write_text(f"# source: {FIXTURE_SOURCE}\n# recorded: true\n"
                    "# units: time_s=s, pitch_deg=deg, towing_speed_m_s=m/s\n"
                    "time_s,pitch_deg,towing_speed_m_s\n0.0,1.5,8.4\n0.5,1.6,8.6\n", encoding="utf-8")
    start, reason = recorded_runs.run_start(load_time_series(path), ASSUMED)
    assert reason == "" and start["towing_speed"] == pytest.approx(8.5) and start["start_pitch_deg"] == 1.5


@pytest.mark.parametrize("line, message", [
    ("# towing_speed_m_s: fast", r"'fast' is not a number \[m/s\]"),
    ("# start_pitch_deg: 45", r"45 deg is outside the valid range \[-30, 30\] deg"),
    ("# cone_angle_deg: nan", r"nan is not finite \(valid range \[30, 180\] deg\)"),
])
def test_a_bad_starting_data_line_is_named_with_its_line(tmp_path, line, message):
    path = tmp_path / "bad.csv"
    path.write_text(f"# source: {FIXTURE_SOURCE}\n# recorded: true\n# units: time_s=s, pitch_deg=deg\n{line}\n"
                    "time_s,pitch_deg\n0.0,1.0\n0.1,1.1\n", encoding="utf-8")
    with pytest.raises(TankDataError, match=message) as error:
        load_time_series(path)
    assert f"bad.csv:4: {line.split(':')[0]}: " in str(error.value)   # file, line, header key


def test_the_report_has_no_series_checks_while_tank_data_lists_none():
    assert all(not regime.series for regime in load_tank_test().regimes)
    assert recorded_runs.comparisons(load_tank_test(), rig.run_in_process, ASSUMED) == []
    assert recorded_runs.error_table([]).empty and np.all(recorded_runs.error_table([]).columns
                                                          == recorded_runs.TABLE_COLUMNS)


def test_values_taken_from_columns_are_held_to_the_rigs_ranges(tmp_path):
    """The first recorded pitch (45 deg) and a speed column's mean (0.5 m/s) are outside what the rig run accepts
    (+/-30 deg, 1-20 m/s, the tank's): not compared, and the reason names the value, its origin, the range."""
    path = tmp_path / "steep.csv"
    path.write_text(f"# source: {FIXTURE_SOURCE}\n# recorded: true\n"
                    "# units: time_s=s, pitch_deg=deg, towing_speed_m_s=m/s\n"
                    "time_s,pitch_deg,towing_speed_m_s\n0.0,45.0,8.0\n0.5,40.0,8.0\n", encoding="utf-8")
    start, reason = recorded_runs.run_start(load_time_series(path), ASSUMED)
    assert start is None
    assert reason == ("start_pitch_deg = 45 deg (from its first pitch_deg) is outside the range the rig run accepts, "
                      "[-30, 30] deg")
    path.write_text(path.read_text().replace("0.0,45.0,8.0\n0.5,40.0,8.0", "0.0,2.0,0.5\n0.5,2.1,0.5"))
    assert "towing_speed_m_s = 0.5 m/s (from the mean of its towing_speed_m_s)" in recorded_runs.run_start(
        load_time_series(path), ASSUMED)[1]


def test_a_header_speed_below_the_rigs_range_is_refused_at_load(tmp_path):
    path = tmp_path / "slow.csv"
    path.write_text(f"# source: {FIXTURE_SOURCE}\n# recorded: true\n# units: time_s=s, pitch_deg=deg\n"
                    "# towing_speed_m_s: 0.5\ntime_s,pitch_deg\n0.0,1.0\n0.1,1.1\n", encoding="utf-8")
    with pytest.raises(TankDataError, match=r"slow.csv:4: # towing_speed_m_s: 0.5 m/s is outside the valid range "
                                            r"\[1, 20\] m/s"):
        load_time_series(path)


def test_a_misspelt_header_key_is_named(tmp_path):
    path = tmp_path / "typo.csv"
    path.write_text(f"# source: {FIXTURE_SOURCE}\n# recorded: true\n# units: time_s=s, pitch_deg=deg\n"
                    "# start_pitch_dg: 2\n# operator: J. Smith\ntime_s,pitch_deg\n0.0,1.0\n0.1,1.1\n",
                    encoding="utf-8")
    with pytest.raises(TankDataError, match=r"typo.csv:4: # start_pitch_dg: unknown header key; did you mean "
                                            r"'# start_pitch_deg:'\?"):
        load_time_series(path)
    path.write_text(path.read_text().replace("# start_pitch_dg: 2\n", ""))
    assert load_time_series(path).attrs["run"] == {}   # other '# key: value' lines stay free notes


@pytest.mark.parametrize("file_name, words", [("run 12.csv", "must be ASCII letters, digits"),
                                              ("lauf_\u00fc.csv", "must be ASCII letters, digits")])
# present=False: the listed file is missing, so the loader refuses the series alone (RecordedRegime.refused); its
# name still names its failing check, so it is checked as well (review of 2026-12-12: untested until then)
@pytest.mark.parametrize("present", [True, False])
def test_a_series_file_name_that_cannot_name_a_check_is_refused(listed_series, simulated_upper, file_name, words,
                                                                present):
    toml = listed_series("upper_wall_planing", "run_ok", simulated_upper)
    (toml.parent / "series" / "run_ok.csv").rename(toml.parent / "series" / file_name)
    if not present:
        (toml.parent / "series" / file_name).unlink()
    toml.write_text(toml.read_text(encoding="utf-8").replace("series/run_ok.csv", f"series/{file_name}"),
                    encoding="utf-8")
    with pytest.raises(TankDataError, match=words):
        load_tank_test(toml)


def test_the_same_series_name_twice_is_refused(listed_series, simulated_upper):
    """Two listings of one stem would give the same check id (merge_results keeps the last) and one figure."""
    listed_series("upper_wall_planing", "run_x", simulated_upper)
    toml = listed_series("ricochet", "run_x", simulated_upper)
    with pytest.raises(TankDataError, match="'run_x.csv' is listed twice or shares its name"):
        load_tank_test(toml)


def test_two_series_under_one_regime_are_both_compared(listed_series, simulated_upper):
    listed_series("upper_wall_planing", "run_one", simulated_upper, ["# towing_speed_m_s: 7"])
    toml = listed_series("upper_wall_planing", "run_two", simulated_upper, ["# towing_speed_m_s: 7"])
    found = recorded_runs.comparisons(load_tank_test(toml), rig.run_in_process, ASSUMED)
    assert sorted(item.name for item in found) == ["run_one", "run_two"]


@pytest.mark.parametrize("offset", [0.1234567, 1.14, 1.16, 7.77, 1234.5678, 0.994])
def test_every_recorded_sample_is_compared_whatever_the_start_time(listed_series, simulated_upper, offset):
    """Times offset and read back from text differ from the simulation's by round-off: the span test and the
    zero-order hold allow 1e-9 s, so none of the 101 samples drops out (found by a review: 96 of 1999 offsets
    lost the last one)."""
    toml = listed_series("upper_wall_planing", "run_t", simulated_upper, time_offset=offset)
    recorded = recorded_runs.from_first_sample(load_time_series(toml.parent / "series" / "run_t.csv"))
    errors = compare_series(recorded, simulated_upper).set_index("column")
    assert (errors["n_points"] == 101).all()
    assert errors.loc["wall_contact", "agreement_fraction"] == 1.0


def test_run_duration_covers_the_record_up_to_the_limit():
    def span(end):
        return pd.DataFrame({"time_s": [0.0, end]})
    assert recorded_runs.run_duration(span(0.994)) == pytest.approx(1.0)      # rounded up, not to 0.99
    assert recorded_runs.run_duration(span(1.0)) == pytest.approx(1.0)
    assert recorded_runs.run_duration(span(0.001)) == pytest.approx(rig.COMMUNICATION_STEP)
    assert recorded_runs.run_duration(span(60.0)) == pytest.approx(recorded_runs.MAX_DURATION)


def test_a_long_record_is_classified_over_the_simulated_window_only(listed_series, tmp_path):
    """A 20 s record: its classification and frequency use its first MAX_DURATION s, the simulated window."""
    path = tmp_path / "long.csv"
    rows = "\n".join(f"{0.01 * k:.2f},{2.0 * math.sin(2 * math.pi * (4.6 if k < 500 else 2.0) * 0.01 * k):.6f},"
                      f"{1 if k % 22 < 11 else 2}" for k in range(2001))
    path.write_text(f"# source: {FIXTURE_SOURCE}\n# recorded: true\n# units: time_s=s, pitch_deg=deg, wall_contact=1\n"
                    f"time_s,pitch_deg,wall_contact\n{rows}\n", encoding="utf-8")
    comparison = recorded_runs.compare_recorded(path, rg.RICOCHET, rig.run_in_process, ASSUMED, load_tank_test())
    assert comparison.start is None                       # no speed: not simulated
    assert float(comparison.recorded["time_s"].iloc[-1]) == pytest.approx(recorded_runs.MAX_DURATION)
    assert comparison.frequency_recorded == pytest.approx(4.6, rel=0.05)   # not the 2 Hz of the later record


def test_a_short_record_says_why_it_is_not_classified(listed_series, simulated_upper):
    short = simulated_upper[simulated_upper["time_s"] <= 0.3]
    toml = listed_series("upper_wall_planing", "run_s", short, ["# towing_speed_m_s: 7"])
    (comparison,) = recorded_runs.comparisons(load_tank_test(toml), rig.run_in_process, ASSUMED)
    (check,) = recorded_runs.checks(comparison)
    assert check.status == "fail"
    assert "the run ends before the classifier's settled window starts at 0.5 s" in check.note
    assert "the recorded series is not classified (the run ends before" in check.note


def test_a_failing_comparison_is_a_failing_check_not_a_lost_part(listed_series, simulated_upper):
    listed_series("upper_wall_planing", "run_good", simulated_upper, ["# towing_speed_m_s: 7"])
    toml = listed_series("lower_wall_planing", "run_bad", simulated_upper, ["# towing_speed_m_s: 7"])

    def flaky(parameters, inputs, duration, step):   # the first run (run_bad: lower-wall regime, listed first) fails
        flaky.calls += 1
        if flaky.calls == 1:
            raise RuntimeError("the host died")
        return rig.run_in_process(parameters, inputs, duration, step)
    flaky.calls = 0

    found = recorded_runs.comparisons(load_tank_test(toml), flaky, ASSUMED)
    checks = {check.id: check for item in found for check in recorded_runs.checks(item)}
    assert checks["tank/series/run_good/regime"].status == "pass"
    bad = checks["tank/series/run_bad/regime"]
    assert bad.status == "fail" and "the comparison failed: RuntimeError: the host died" in bad.note


def test_the_figure_of_a_series_not_simulated_has_no_simulated_line(listed_series, simulated_upper):
    from validation import figures_rig

    toml = listed_series("upper_wall_planing", "run_n", simulated_upper)
    (comparison,) = recorded_runs.comparisons(load_tank_test(toml), rig.run_in_process, ASSUMED)
    figure = figures_rig.recorded_run_figure(comparison, rig.SETTLE_TIME)
    labels = [text.get_text() for text in figure.axes[0].get_legend().get_texts()]
    assert labels == ["recorded"]
    assert "not simulated" in figure.axes[0].get_title()


def test_a_frequency_that_cannot_be_estimated_says_whose_and_why(listed_series, simulated_upper):
    short = simulated_upper[simulated_upper["time_s"] <= 0.3]   # nothing after the 0.5 s settle time
    toml = listed_series("ricochet", "run_f", short, ["# towing_speed_m_s: 7"])
    (comparison,) = recorded_runs.comparisons(load_tank_test(toml), rig.run_in_process, ASSUMED)
    _, frequency = recorded_runs.checks(comparison)
    assert frequency.status == "fail" and math.isnan(frequency.value) and math.isnan(frequency.reference)
    assert "; recorded: not estimated: " in frequency.note and "; simulated: not estimated: " in frequency.note


# ------------------------------------------------------------------------------------------------
# A new user's review, 2026-12-12: a malformed listed series, columns not compared, the stop reason twice,
# the comparison alone
# ------------------------------------------------------------------------------------------------
MALFORMED_TEXT = (f"# source: {FIXTURE_SOURCE}\n# recorded: true\n# units: time_s=s, pitch_deg=deg\n"
                  "# towing_speed_m_s: 7\ntime_s,pitch_deg\n0.00,-6.0\n0.01,-6.1\n0.01,-6.2\n0.02,-6.3\n")


def test_a_malformed_listed_series_is_a_failing_check_and_the_others_are_still_compared(listed_series,
                                                                                         simulated_upper, tmp_path):
    """Two equal time stamps (line 8) stopped load_tank_test, so the rig part lost every check; now the series is
    refused alone: its regime check fails with the loader's message (file, line, field), the console names the
    file, the other series is compared."""
    listed_series("upper_wall_planing", "run_fine", simulated_upper, ["# towing_speed_m_s: 7"])
    toml = listed_series("ricochet", "run_dup", text=MALFORMED_TEXT)
    printed = []
    checks = recorded_runs.for_report(tmp_path / "out", load_tank_test(toml), rig.run_in_process, ASSUMED,
                                      progress=printed.append)
    by_id = {check.id: check for check in checks}
    assert set(by_id) == {"tank/series/run_fine/regime", "tank/series/run_dup/regime", "tank/series/run_dup/frequency"}
    assert by_id["tank/series/run_fine/regime"].status == "pass"
    message = (f"{toml.parent / 'series' / 'run_dup.csv'}:8: time_s: time is not strictly increasing "
               f"(0.01 s then 0.01 s)")
    for check_id in ("tank/series/run_dup/regime", "tank/series/run_dup/frequency"):
        check = by_id[check_id]
        assert check.status == "fail" and math.isnan(check.value) and message in check.note, check.note
        assert check.note.startswith("[not compared] ")
    assert "run_dup.csv (ricochet) REFUSED, not compared: " + message in printed[-1]
    assert "()" not in by_id["tank/series/run_dup/regime"].source   # no empty source or classifier reason
    assert sorted(path.name for path in (tmp_path / "out" / "figures").glob("*.png")) == ["rig_recorded_run_fine.png"]


def test_the_gauge_pressure_is_compared_and_the_inputs_are_named_as_not_compared(listed_series, simulated_upper,
                                                                                   capsys):
    """A series with the sensor's gauge pressure, depth, speed and air supply (the FIXTURE is the rig run itself, its
    gauge pressure the run's p_c minus the standard atmosphere, 101325 Pa): the gauge pressure is compared to
    round-off; the three inputs the run holds are named, with why, in the note, on the console and by supercav rig."""
    frame = simulated_upper.assign(cavity_gauge_pressure_Pa=simulated_upper["cavity_pressure_Pa"] - 101325.0,
                                   depth_m=0.15, towing_speed_m_s=7.0, air_supply_rate_m3_s=0.0068)
    units = {"time_s": "s", "pitch_deg": "deg", "cavity_gauge_pressure_Pa": "Pa", "depth_m": "m",
             "towing_speed_m_s": "m/s", "air_supply_rate_m3_s": "m^3/s"}
    toml = listed_series("upper_wall_planing", "run_gauge", frame, ["# start_pitch_deg: -6"], units=units)
    printed = []
    (comparison,) = recorded_runs.comparisons(load_tank_test(toml), rig.run_in_process, ASSUMED, printed.append)
    errors = comparison.errors.set_index("column")
    assert set(errors.index) == {"pitch_deg", "cavity_gauge_pressure_Pa"}
    assert errors.loc["cavity_gauge_pressure_Pa", "n_points"] == 101
    assert errors.loc["cavity_gauge_pressure_Pa", "max_abs_error"] < 1e-9
    skipped = ("not compared: depth_m (the run holds its pivot at the tank's immersion depth (tank_test.toml), an "
               "input); towing_speed_m_s (the run is towed at one constant speed, an input: the header's, or this "
               "column's mean); air_supply_rate_m3_s (the run blows the constant Q_in of tank_test.toml, an input)")
    (check,) = recorded_runs.checks(comparison)
    assert check.status == "pass" and skipped in check.note and "cavity_gauge_pressure_Pa RMS " in check.note
    assert skipped in printed[-1]
    from validation import rig_cli

    assert rig_cli.main(["--recorded", str(toml.parent / "series" / "run_gauge.csv"), "--in-process", "--no-plot",
                         "--out", str(toml.parent / "cli")]) == 0
    assert f"  {skipped}\n" in capsys.readouterr().out


def test_a_run_the_model_stopped_gives_its_stop_reason_once(listed_series, simulated_upper):
    def stopped(parameters, inputs, duration, step):
        frame = simulated_upper[simulated_upper["time_s"] <= 0.705].copy()
        frame.attrs["stop_reason"] = "SimulationStop: a stop written by the test at t = 0.71 s"
        return frame

    toml = listed_series("upper_wall_planing", "run_stop", simulated_upper, ["# towing_speed_m_s: 7"])
    (comparison,) = recorded_runs.comparisons(load_tank_test(toml), stopped, ASSUMED)
    (check,) = recorded_runs.checks(comparison)
    assert check.status == "fail" and check.note.count("a stop written by the test") == 1, check.note
    assert ("over 0.70 s, undetermined (stopped by the model: SimulationStop: a stop written by the test at "
            "t = 0.71 s)") in check.note


def test_the_comparison_alone_runs_every_listed_series(listed_series, simulated_upper, tmp_path, monkeypatch, capsys):
    """``python -m validation rig --recorded-only``: the listed series' checks printed with their notes, the table
    written, results.json untouched; the runs in process here (the FMU replaced), the tank test a copy."""
    from validation import __main__ as validation_main
    from validation import fmu_step, tank_data

    listed_series("upper_wall_planing", "run_only", simulated_upper, ["# towing_speed_m_s: 7"])
    toml = listed_series("ricochet", "run_dup", text=MALFORMED_TEXT)
    monkeypatch.setattr(tank_data, "TANK_TEST_FILE", toml)

    class InProcess:   # stands for rig.FmuRig
        def __init__(self, path):
            self.run = rig.run_in_process

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            return None

    monkeypatch.setattr(fmu_step, "ensure_fmu", lambda out_dir: out_dir / "SupercavVehicle.fmu")
    monkeypatch.setattr(rig, "FmuRig", InProcess)
    out = tmp_path / "only"
    assert validation_main.main(["rig", "--recorded-only", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "[rig]   PASS tank/series/run_only/regime: 1 vs 1 1" in text
    assert "[rig]   FAIL tank/series/run_dup/regime: nan vs 1 1" in text and "REFUSED, not compared" in text
    assert "validation: recorded series only: 3 checks, 1 passed, 2 failed" in text
    assert (out / "recorded_series.csv").is_file() and not (out / "results.json").exists()
    # --strict: a failed series check (the refused file) is exit 3, for a CI job gating on the comparison
    assert validation_main.main(["rig", "--recorded-only", "--strict", "--out", str(out)]) == 3


def test_the_comparison_alone_with_no_listed_series_says_so_and_builds_no_fmu(tmp_path, monkeypatch, capsys):
    """The shipped tank_data lists no series ([P] prints none): ``python -m validation rig --recorded-only`` says
    so, builds no FMU (ensure_fmu is replaced by a failure here) and exits 0 with 0 checks. Reference:
    recorded_runs.run_listed's docstring; text. Review of 2026-12-12: this branch, the shipped case, was untested."""
    from validation import __main__ as validation_main
    from validation import fmu_step

    assert not load_tank_test().refused_series()
    assert not any(regime.series for regime in load_tank_test().regimes)

    def no_fmu(out_dir):
        raise AssertionError("an FMU was asked for with no series to compare")

    monkeypatch.setattr(fmu_step, "ensure_fmu", no_fmu)
    out = tmp_path / "none"
    assert validation_main.main(["rig", "--recorded-only", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "tank_test.toml lists no recorded series: nothing to compare" in text
    assert "validation: recorded series only: 0 checks, 0 passed, 0 failed, 0 not reproduced" in text
    assert not (out / "recorded_series.csv").exists()
    assert validation_main.main(["rig", "--recorded-only", "--strict", "--out", str(out)]) == 0  # nothing failed


def test_a_run_the_model_stopped_gets_no_frequency(listed_series):
    """An audit of 2026-12-13: a simulated run stopped at 0.75 s was classified "undetermined" (stopped), yet its
    frequency check compared the truncated record with the series and could pass. Now a stopped run has no frequency:
    the check fails with the value NaN and its note names the stop. Reference: a synthetic 4.6 Hz ricochet (pitch
    3 deg sin, contact upper / lower by its sign) recorded over 1 s, whose own estimate is 4.6 Hz within 2 %, and the
    same signal as the stub's run, stopped at 0.95 s (its truncated window would still give a finite frequency)."""
    time = np.round(np.arange(0.0, 1.0 + 1e-9, 0.01), 10)
    pitch = 3.0 * np.sin(2.0 * np.pi * 4.6 * time)
    ricochet = pd.DataFrame({"time_s": time, "pitch_deg": pitch, "wall_contact": np.where(pitch > 0.0, 1, 2),
                             "cavitation_number": np.full(time.size, 0.035)})

    def stopped_run(parameters, inputs, duration, step):
        frame = ricochet[ricochet["time_s"] <= 0.95].copy()
        frame.attrs["stop_reason"] = "SimulationStop: a stub stop at 0.95 s"
        return frame

    truncated = ricochet[ricochet["time_s"] <= 0.95]
    assert math.isfinite(rg.oscillation_frequency(truncated["time_s"][truncated["time_s"] >= 0.5],
                                                  truncated["pitch_deg"][truncated["time_s"] >= 0.5]).spectral)
    toml = listed_series("ricochet", "run_stop", ricochet, ["# towing_speed_m_s: 7"])
    (comparison,) = recorded_runs.comparisons(load_tank_test(toml), stopped_run, ASSUMED)
    assert comparison.simulated_regime == rg.UNDETERMINED
    _, frequency = recorded_runs.checks(comparison)
    assert frequency.reference == pytest.approx(4.6, rel=0.02)  # the 0.5 s window's bias: -1.3..+0.3 % (the audit)
    assert frequency.status == "fail" and math.isnan(frequency.value)
    assert "the run stopped early (SimulationStop: a stub stop at 0.95 s)" in frequency.note
