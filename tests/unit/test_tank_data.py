"""Tank data (tank_data/) and its loader (validation/tank_data.py).

Reference values are the paper's (Semenenko, Moroz, Kochin, Naumova, shared/seed), sections 2 and
10, quoted in each test with their place; derived checks state their arithmetic. Malformed-file
tests write a modified copy of a shipped file and check that the error names the file, the line and
the field.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from supercav_fmu import constants
from validation import tank_data as td
from validation.tank_data import TankDataError


@pytest.fixture(scope="module")
def tank_test():
    return td.load_tank_test()


@pytest.fixture(scope="module")
def rig():
    return td.load_rig_assumptions()


# ------------------------------------------------------------------------------------------
# The shipped data say what the paper says
# ------------------------------------------------------------------------------------------

def test_tank_dimensions_are_the_papers(tank_test):
    # Paper section 2: "length 140 meters, the width 4 meters, and the depth 1.8 meters". Exact.
    assert (tank_test.tank.length.value, tank_test.tank.width.value, tank_test.tank.depth.value) \
        == (140.0, 4.0, 1.8)
    assert all("section 2" in q.source for q in (tank_test.tank.length, tank_test.tank.depth))


def test_cavitator_models_are_the_papers(tank_test):
    # Paper section 2 / Fig. 1: four models, base diameter 50 mm, cones 40, 60, 120 deg and a disk.
    angles = sorted(round(math.degrees(c.cone_angle.value), 9) for c in tank_test.cavitators)
    assert angles == [40.0, 60.0, 120.0, 180.0]
    assert {c.base_diameter.value for c in tank_test.cavitators} == {0.05}
    assert tank_test.cavitator("disk").shape == "disk"


def test_rotary_angles_and_conditions_are_the_papers(tank_test):
    # Section 2: delta = 0, +/-7.5, +/-14 deg; V 7-10 m/s; sigma 0.03-0.04; Fr_d 11.5-14.3;
    # Q_in 0.0064-0.0072 m^3/s; H = 150 mm; pipe 30 mm. Tolerance 1e-12 (unit conversion only).
    assert np.allclose(np.degrees(tank_test.rotary_angles.values), [-14, -7.5, 0, 7.5, 14], atol=1e-12)
    c = tank_test.conditions
    assert (c.towing_speed.low, c.towing_speed.high) == (7.0, 10.0)
    assert (c.cavitation_number.low, c.cavitation_number.high) == (0.03, 0.04)
    assert (c.froude_number_diameter.low, c.froude_number_diameter.high) == (11.5, 14.3)
    assert math.isclose(c.air_supply_rate.low, 0.0064) and math.isclose(c.air_supply_rate.high, 0.0072)
    assert math.isclose(tank_test.suspension.immersion_depth.value, 0.150)
    assert math.isclose(tank_test.suspension.pipe_outer_diameter.value, 0.030)


def test_sources_cite_the_place_and_the_form_the_paper_prints(tank_test):
    # Paper section 2 prints the test conditions as approximate ranges "a ÷ b" (sigma ≈ 0.03 ÷ 0.04,
    # Fr_d ≈ 11.5 ÷ 14.3, Q_in ≈ 0.0064 ÷ 0.0072 m^3/s); the sources quote that form (they printed
    # "0.03 / 0.04", which reads as two values). The disk as beta_n = 180 deg is stated in section 2
    # (the Fig. 5 paragraph: "the cone degenerates into a disk ... when beta_n -> 180"), not in
    # section 3 as the source said. Exact string checks (provenance, no tolerance).
    c = tank_test.conditions
    assert "0.03 ÷ 0.04" in c.cavitation_number.source
    assert "11.5 ÷ 14.3" in c.froude_number_diameter.source
    assert "0.0064 ÷ 0.0072" in c.air_supply_rate.source
    assert all("approximate range" in q.source
               for q in (c.cavitation_number, c.froude_number_diameter, c.air_supply_rate))
    disk = tank_test.cavitator("disk").cone_angle.source
    assert "section 2" in disk and "Fig. 5 paragraph" in disk and "section 3" not in disk
    assert "not stated" in tank_test.rotary_angles.source   # the viewing side of "clockwise"


def test_video_and_sensors_are_the_papers(tank_test):
    # Section 2: 50 frames/s, 1920 x 1080; MPXV5004DP pressure sensor; AWM720P1 air-flow sensor.
    assert tank_test.video.frame_rate.value == 50.0
    assert (tank_test.video.width.value, tank_test.video.height.value) == (1920, 1080)
    models = {s.quantity: s.model for s in tank_test.sensors}
    assert models["cavity_pressure"] == "MPXV5004DP"
    assert models["air_supply_rate"] == "AWM720P1"


def test_three_recorded_regimes_and_only_the_ricochet_has_a_number(tank_test):
    # Section 10: regimes 1) lower-wall planing, 2) upper-wall planing (Fig. 15), 3) ricochet at
    # f = 4.6 Hz. Only the 4.6 Hz is a number; no time series is printed.
    names = [r.name for r in tank_test.regimes]
    assert names == ["lower_wall_planing", "upper_wall_planing", "ricochet"]
    assert tank_test.regime("ricochet").frequency.value == 4.6
    assert tank_test.regime("lower_wall_planing").frequency is None
    assert tank_test.regime("upper_wall_planing").frequency is None
    assert "Fig. 15" in tank_test.regime("upper_wall_planing").figure
    assert all(r.series == () for r in tank_test.regimes)


def test_no_time_series_is_shipped_and_none_is_simulated():
    # The paper prints no time series: tank_data/series holds none, and every CSV that a user
    # adds there must be recorded.
    assert td.recorded_series_paths() == [] or all(
        td.load_time_series(p).attrs["recorded"] for p in td.recorded_series_paths())
    assert not list(td.TANK_DATA_DIR.glob("**/*simulated*"))


# ------------------------------------------------------------------------------------------
# Derived consistency checks (recorded in tank_data/README.md)
# ------------------------------------------------------------------------------------------

def froude_number_diameter(speed, diameter, gravity=constants.GRAVITY):
    """Fr_d = V / sqrt(g D_n) (paper section 2, 'with respect to the cavitator diameter')."""
    return speed / np.sqrt(gravity * diameter)


def test_froude_number_against_speed_and_diameter(tank_test):
    # Fr_d = V / sqrt(g D_n), D_n = 50 mm: 7 m/s -> 10.0, 8 m/s -> 11.4, 10 m/s -> 14.3 (brief's
    # arithmetic). Tolerance 0.05 (the paper prints Fr_d to 3 significant digits).
    diameter = tank_test.cavitator("cone40").base_diameter.value
    assert froude_number_diameter(7.0, diameter) == pytest.approx(10.0, abs=0.05)
    assert froude_number_diameter(8.0, diameter) == pytest.approx(11.4, abs=0.05)
    assert froude_number_diameter(10.0, diameter) == pytest.approx(14.3, abs=0.05)
    # The paper's Fr_d range maps to V = 8.05 ... 10.02 m/s: inside the towing range 7-10 m/s
    # to within the 0.2 % rounding of "14.3". So the ventilated runs were at V >= 8 m/s.
    fr = tank_test.conditions.froude_number_diameter
    speeds = np.array([fr.low, fr.high]) * math.sqrt(constants.GRAVITY * diameter)
    assert speeds == pytest.approx([8.05, 10.02], abs=0.01)
    assert tank_test.conditions.towing_speed.low <= speeds[0]
    assert speeds[1] <= tank_test.conditions.towing_speed.high * 1.002


def test_cavity_pressure_is_near_atmospheric_at_the_papers_sigma(tank_test):
    # sigma = 2 (p_atm + rho g H - p_c) / (rho V^2). At the Fr_d-consistent corners
    # (V = 8.05 m/s, sigma = 0.04) and (V = 10.02 m/s, sigma = 0.03) the implied gauge pressure
    # p_c - p_atm = rho g H - sigma rho V^2 / 2 is +0.17 kPa and -0.03 kPa: the ventilated cavity is
    # within 0.2 kPa of atmospheric, well inside the 0-3.92 kPa span of the MPXV5004DP (data sheet).
    rho, g = constants.WATER_DENSITY, constants.GRAVITY
    depth = tank_test.suspension.immersion_depth.value
    fr = tank_test.conditions.froude_number_diameter
    sigma = tank_test.conditions.cavitation_number
    speed_low = fr.low * math.sqrt(g * 0.05)
    speed_high = fr.high * math.sqrt(g * 0.05)
    gauge = np.array([rho * g * depth - sigma.high * 0.5 * rho * speed_low ** 2,
                      rho * g * depth - sigma.low * 0.5 * rho * speed_high ** 2])
    assert gauge == pytest.approx([174.0, -34.6], abs=2.0)
    span = next(s for s in tank_test.sensors if s.quantity == "cavity_pressure").measuring_range
    assert np.all(np.abs(gauge) < 0.1 * span.high)


def test_video_frames_per_ricochet_cycle(tank_test):
    # 50 frames/s over a 4.6 Hz cycle: 10.9 frames (physics notes section 6).
    frames = tank_test.video.frame_rate.value / tank_test.regime("ricochet").frequency.value
    assert frames == pytest.approx(10.87, abs=0.01)


# ------------------------------------------------------------------------------------------
# Rig assumptions
# ------------------------------------------------------------------------------------------

def test_every_rig_quantity_is_labelled_assumed_with_reason_and_effect(rig):
    assert set(rig.entries) == set(td.RIG_ASSUMPTION_FIELDS)
    for entry in rig.entries.values():
        assert entry.reason.startswith("ASSUMED"), entry.name
        assert entry.affects.strip(), entry.name


def test_rig_assumptions_are_self_consistent(rig):
    # The pivot 0.05 m ahead of the mass centre (stated assumption, docs/rig-runs.md section 20); fins behind the
    # pivot, at the tail; the body is wider than the 30 mm pipe; the fin tip lies outside the eq. (4) cavity radius
    # (63.6 mm for the 40 deg cone at sigma = 0.035). Against the model's own tank cavity (shoulder clearance, tail
    # gap, fin immersion): tests/unit/test_rig.py.
    assert rig.mass_centre_station - rig.pivot_station == pytest.approx(0.05, abs=1e-12)
    assert rig.pivot_station < rig.fin_station <= rig.model_length
    assert rig.body_diameter > 0.030
    assert rig.body_diameter / 2 + rig.fin_span > 0.0636
    # Inertia from the section 5 ratio I_z / (m L^2) = 900 / (600 * 5^2) = 0.06 about the mass centre, plus m d^2
    # for the pivot offset (parallel axes; 0.1 % rounding of the printed 0.969 kg m^2).
    offset = rig.mass_centre_station - rig.pivot_station
    assert rig.pitch_inertia_about_pivot == pytest.approx(0.06 * rig.mass * rig.model_length ** 2
                                                          + rig.mass * offset ** 2, rel=1e-3)


def test_assumed_mass_says_which_density_it_uses_and_that_the_inertia_depends_on_it(rig):
    # Paper section 5: m = 600 kg, L = 5.0 m, D_b = 340 mm, no body volume. The assumed 10.90 kg (15.4 kg on the
    # earlier default's 120 mm body) is
    # m / (pi/4 D_b^2 L) = 1321.7 kg/m^3 (the circumscribing cylinder) x the model's body volume; the
    # entry called it "the mean density of the section 5 vehicle", which in the model's own shape of that
    # vehicle (supercav_fmu.vehicle.Vehicle.volume, 0.374-0.389 m^3) is 1541-1602 kg/m^3. And the inertia
    # is derived from the mass (0.060 m L^2), which "affects" did not say. Density to 0.5 kg/m^3.
    from supercav_fmu.vehicle import Vehicle
    from supercav_fmu import cavitator as cav

    # The densities are computed here and must be the ones the entry prints (its basis and reason), and the
    # assumed mass must be the cylinder density x the model's body volume to the printed 0.1 kg.
    from validation.rig_geometry import model_volume

    cylinder = 600.0 / (math.pi / 4 * 0.340 ** 2 * 5.0)
    assert cylinder == pytest.approx(1322.0, abs=0.5)
    vehicle = Vehicle()
    volumes = [vehicle.volume(0.5 * cav.base_diameter_for_equivalent_disk(0.070, math.radians(beta)))
               for beta in (180.0, 40.0)]
    shaped = [600.0 / v for v in volumes]
    assert shaped == pytest.approx([1602.4, 1541.2], abs=0.5)
    entry = rig.entries["mass"]
    assert rig.mass == pytest.approx(cylinder * model_volume(rig), abs=0.05)
    assert f"= {cylinder:.0f} kg/m^3" in entry.basis and f"{cylinder:.0f} x {model_volume(rig):.5f}" in entry.basis
    assert "circumscribing cylinder" in entry.reason
    assert f"{min(volumes):.3f}-{max(volumes):.3f} m^3, i.e. {min(shaped):.0f}-{max(shaped):.0f} kg/m^3" in entry.reason
    assert "mean density of the section 5 vehicle applied" not in entry.reason
    assert "inertia" in entry.affects and "frequency" in entry.affects


def test_default_map_grid_is_read_from_the_assumptions_file(rig):
    assert len(rig.map_start_pitch) >= 3 and len(rig.map_towing_speed) >= 2
    assert np.degrees(rig.map_cone_angle) == pytest.approx([40.0, 60.0, 120.0])


# ------------------------------------------------------------------------------------------
# Malformed TOML: each error names file, line and field
# ------------------------------------------------------------------------------------------

def _modified_copy(tmp_path: Path, source: Path, old: str, new: str) -> Path:
    text = source.read_text(encoding="utf-8")
    assert text.count(old) >= 1, old
    path = tmp_path / source.name
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return path


def _line_containing(path: Path, fragment: str) -> int:
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        if fragment in line:
            return number
    raise AssertionError(fragment)


TOML_CASES = [
    # (id, old text, new text, expected field, fragment on the expected line, words in the message)
    ("wrong unit", 'length = { value = 140.0, unit = "m"', 'length = { value = 140.0, unit = "ft"',
     "tank.length.unit", 'unit = "ft"', "not a unit of length"),
    ("out of range", 'cavitation_number = { min = 0.03, max = 0.04',
     'cavitation_number = { min = 0.03, max = 4.0', "conditions.cavitation_number.max",
     "max = 4.0", "outside the valid range"),
    ("not finite", 'width = { value = 4.0', 'width = { value = nan', "tank.width.value",
     "value = nan", "not finite"),
    # the valid range named with a NaN or inf as with a number outside it (a review of 2026-12-14: "nan is not
    # finite" alone); the ranges are RIG_ASSUMPTION_FIELDS' / the tank test's loader's, in the file's unit
    ("not finite, range named", 'cavitation_number = { min = 0.03', 'cavitation_number = { min = inf',
     "conditions.cavitation_number.min", "min = inf", "inf is not finite (valid range ["),
    ("unknown key", 'depth = { value = 1.8, unit = "m", source = "paper section 2" }',
     'depth = { value = 1.8, unit = "m", source = "paper section 2" }\ndepht = 3',
     "tank.depht", "depht = 3", "unknown key"),
    ("misspelt key", 'depth = { value = 1.8, unit = "m", source = "paper section 2" }',
     'depht = { value = 1.8, unit = "m", source = "paper section 2" }', "tank.depht", "depht = {",
     "unknown key"),
    ("missing key", 'depth = { value = 1.8, unit = "m", source = "paper section 2" }\n', "",
     "tank.depth", "[tank]", "required key is missing"),
    ("missing unit", 'height = { value = 1080, unit = "px",', 'height = { value = 1080,',
     "video.height.unit", "height = { value = 1080,", "required key is missing"),
    ("bad regime name", 'name = "ricochet"', 'name = "porpoising"', "regimes[2].name",
     'name = "porpoising"', "not a recorded regime"),
    ("TOML syntax", 'width = { value = 4.0', 'width = { value = 4.0,,', "<syntax>",
     "value = 4.0,,", "invalid TOML"),
]


@pytest.mark.parametrize("case", TOML_CASES, ids=[c[0] for c in TOML_CASES])
def test_malformed_tank_test_names_file_line_and_field(tmp_path, case):
    _, old, new, field_name, fragment, words = case
    path = _modified_copy(tmp_path, td.TANK_TEST_FILE, old, new)
    with pytest.raises(TankDataError) as info:
        td.load_tank_test(path)
    error = info.value
    assert error.path == str(path)
    assert error.field == field_name
    assert error.line == _line_containing(path, fragment), str(error)
    assert words in str(error)
    assert str(path) in str(error) and field_name in str(error)


RIG_CASES = [
    ("no reason", 'reason = "ASSUMED: aspect ratio 2 (span / chord), as the previous small fin"\n', "",
     "assumed.fin_chord.reason", "[assumed.fin_chord]", "required key is missing"),
    ("no affects", 'affects = "the fin force (wetted area)"\n', "", "assumed.fin_chord.affects",
     "[assumed.fin_chord]", "required key is missing"),
    ("status", 'status = "ASSUMED"', 'status = "MEASURED"', "status", 'status = "MEASURED"',
     "must be 'ASSUMED'"),
    ("wrong unit", 'value = 0.969\nunit = "kg m^2"', 'value = 0.969\nunit = "kg m"',
     "assumed.pitch_inertia_about_pivot.unit", 'unit = "kg m"', "not a unit of inertia"),
    ("station beyond the model", 'value = 1.1925', 'value = 1.5', "assumed.fin_station.value",
     "value = 1.5", "beyond the model length"),
    ("not finite, range named", 'value = 100.0\nunit = "mm"', 'value = nan\nunit = "mm"',
     "assumed.body_diameter.value", "value = nan", "nan is not finite (valid range ["),
    # the README: every reason starts with "ASSUMED"; the loader did not check it (a reason "measured on
    # the rig" would have loaded as an assumption)
    ("reason not marked ASSUMED", 'reason = "ASSUMED: a horizontal pair', 'reason = "measured: a horizontal pair',
     "assumed.fin_count.reason", 'reason = "measured: a horizontal pair', "must start with 'ASSUMED'"),
]


def test_a_missing_series_file_is_refused_with_its_listing_line_and_the_tank_test_still_loads(tmp_path):
    # a user's listed series is not the paper's data: it no longer stops the load (it stopped the whole rig part)
    path = _modified_copy(tmp_path, td.TANK_TEST_FILE, 'series = []\n\n[[regimes]]\nname = "upper_wall_planing"',
                          'series = ["series/run_missing.csv"]\n\n[[regimes]]\nname = "upper_wall_planing"')
    tank = td.load_tank_test(path)
    regime = tank.regimes[0]
    assert regime.series == () and [item.path.name for item in regime.refused] == ["run_missing.csv"]
    error = regime.refused[0].error
    assert error.path == str(path) and error.field == "regimes[0].series" and "not found" in str(error)
    assert error.line == _line_containing(path, 'series = ["series/run_missing.csv"]')
    assert tank.refused_series() == [(regime.name, regime.refused[0])]


@pytest.mark.parametrize("case", RIG_CASES, ids=[c[0] for c in RIG_CASES])
def test_malformed_rig_assumptions_name_file_line_and_field(tmp_path, case):
    _, old, new, field_name, fragment, words = case
    path = _modified_copy(tmp_path, td.RIG_ASSUMPTIONS_FILE, old, new)
    with pytest.raises(TankDataError) as info:
        td.load_rig_assumptions(path)
    error = info.value
    assert error.field == field_name
    assert error.line == _line_containing(path, fragment), str(error)
    assert words in str(error)


def test_missing_file_is_named(tmp_path):
    with pytest.raises(TankDataError, match="file not found") as info:
        td.load_tank_test(tmp_path / "absent.toml")
    assert "absent.toml" in str(info.value)


# ------------------------------------------------------------------------------------------
# Time series CSV
# ------------------------------------------------------------------------------------------

HEADER = ("# source: synthetic test file written by tests/unit/test_tank_data.py (not data)\n"
          "# recorded: false\n"
          "# units: time_s=s, pitch_deg=deg, wall_contact=1\n")
GOOD_ROWS = "time_s,pitch_deg,wall_contact\n0.00,1.0,1\n0.02,1.5,0\n0.04,2.0,2\n"


def _write(tmp_path: Path, text: str, name: str = "run.csv") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_valid_series_loads_with_its_header(tmp_path):
    frame = td.load_time_series(_write(tmp_path, HEADER + GOOD_ROWS))
    assert list(frame.columns) == ["time_s", "pitch_deg", "wall_contact"]
    assert frame["pitch_deg"].tolist() == [1.0, 1.5, 2.0]
    assert frame.attrs["recorded"] is False
    assert frame.attrs["units"]["pitch_deg"] == "deg"
    assert "synthetic" in frame.attrs["source"]


CSV_CASES = [
    # (id, file text, field, line, words)
    ("missing time column", HEADER.replace("time_s=s, ", "") + "pitch_deg,wall_contact\n1.0,-1\n2.0,0\n",
     "time_s", 4, "required column is missing"),
    ("unknown column", HEADER.replace("wall_contact=1", "wall_contact=1, yaw_deg=deg")
     + "time_s,pitch_deg,wall_contact,yaw_deg\n0,1,0,0\n1,1,0,0\n", "yaw_deg", 4, "unknown column"),
    ("wrong unit", HEADER.replace("pitch_deg=deg", "pitch_deg=rad") + GOOD_ROWS, "pitch_deg", 3,
     "does not match"),
    ("undeclared unit", HEADER.replace(", wall_contact=1", "") + GOOD_ROWS, "wall_contact", 3,
     "not declared"),
    ("time not increasing", HEADER + GOOD_ROWS.replace("0.04,2.0,2", "0.02,2.0,2"), "time_s", 7,
     "not strictly increasing"),
    ("NaN", HEADER + GOOD_ROWS.replace("0.02,1.5,0", "0.02,nan,0"), "pitch_deg", 6, "not finite"),
    ("out of range", HEADER + GOOD_ROWS.replace("0.02,1.5,0", "0.02,95.0,0"), "pitch_deg", 6,
     "outside the valid range"),
    ("not a number", HEADER + GOOD_ROWS.replace("0.02,1.5,0", "0.02,1.5deg,0"), "pitch_deg", 6,
     "not a number"),
    ("time only", HEADER.replace(", pitch_deg=deg, wall_contact=1", "") + "time_s\n0.0\n0.01\n", "<columns>", 4,
     "no recorded quantity besides time_s"),
    # float() reads "1_5" as 15 (an audit of 2026-12-13): refused, not loaded as another number
    ("underscore in a number", HEADER + GOOD_ROWS.replace("0.02,1.5,0", "0.02,1_5,0"), "pitch_deg", 6,
     "'1_5' is not a number"),
    ("wall contact code", HEADER + GOOD_ROWS.replace("0.02,1.5,0", "0.02,1.5,0.5"), "wall_contact", 6,
     "not a contact code"),
    ("short row", HEADER + GOOD_ROWS.replace("0.02,1.5,0", "0.02,1.5"), "<row>", 6, "2 values for 3"),
    ("recorded flag", HEADER.replace("false", "maybe") + GOOD_ROWS, "# recorded", 2, "not true or false"),
    # a semicolon-separated export: "required column is missing" alone did not say why
    ("semicolon separator", HEADER + GOOD_ROWS.replace(",", ";"), "time_s", 4,
     "required column is missing; the column line contains ';': the columns must be separated by ','"),
]


@pytest.mark.parametrize("case", CSV_CASES, ids=[c[0] for c in CSV_CASES])
def test_malformed_series_names_file_line_and_column(tmp_path, case):
    _, text, field_name, line, words = case
    path = _write(tmp_path, text)
    with pytest.raises(TankDataError) as info:
        td.load_time_series(path)
    error = info.value
    assert (error.path, error.field, error.line) == (str(path), field_name, line), str(error)
    assert words in str(error)
    assert re.match(re.escape(f"{path}:{line}: {field_name}: "), str(error))


def test_missing_header_line_is_named(tmp_path):
    path = _write(tmp_path, HEADER.replace("# recorded: false\n", "") + GOOD_ROWS)
    with pytest.raises(TankDataError, match="required header line") as info:
        td.load_time_series(path)
    assert info.value.field == "# recorded"


def test_simulated_series_may_not_be_stored_in_a_series_folder(tmp_path):
    _write(tmp_path, HEADER + GOOD_ROWS, "sim.csv")
    with pytest.raises(TankDataError, match="must not be stored in tank_data"):
        td.recorded_series_paths(tmp_path)
    recorded = tmp_path / "rec"
    recorded.mkdir()
    _write(recorded, HEADER.replace("false", "true") + GOOD_ROWS, "rec.csv")
    assert td.recorded_series_paths(recorded) == [recorded / "rec.csv"]


# ------------------------------------------------------------------------------------------
# Comparison with a simulation
# ------------------------------------------------------------------------------------------

def test_compare_series_interpolates_onto_recorded_times():
    # Simulated pitch = 2 t deg on a coarse grid (linear, so interpolation is exact); recorded
    # = 2 t + 0.1 deg at other times -> RMS and max error 0.1 deg (tolerance 1e-12).
    sim_t = np.linspace(0.0, 2.0, 11)
    simulated = pd.DataFrame({"time_s": sim_t, "pitch_deg": 2.0 * sim_t,
                              "wall_contact": np.where(sim_t < 1.0, 1.0, 2.0)})
    rec_t = np.array([0.05, 0.33, 0.97, 1.51, 1.99, 2.5])  # the last lies outside the simulation
    recorded = pd.DataFrame({"time_s": rec_t, "pitch_deg": 2.0 * rec_t + 0.1,
                             "wall_contact": np.where(rec_t < 1.5, 1.0, 2.0)})
    table = td.compare_series(recorded, simulated).set_index("column")
    assert table.loc["pitch_deg", "n_points"] == 5
    assert table.loc["pitch_deg", "rms_error"] == pytest.approx(0.1, abs=1e-12)
    assert table.loc["pitch_deg", "max_abs_error"] == pytest.approx(0.1, abs=1e-12)
    # Contact (zero-order hold of the simulation): recorded switches side at 1.5 s, simulated at
    # 1.0 s; no recorded sample falls between, so all 5 agree. Then one recorded sample is moved
    # to 1.2 s on the lower wall, where the simulation is on the upper wall: 4 of 5 agree.
    assert table.loc["wall_contact", "agreement_fraction"] == 1.0
    recorded.loc[3, "time_s"] = 1.2  # recorded lower wall at 1.2 s, simulated upper -> 4 of 5 agree
    recorded.loc[3, "wall_contact"] = 1.0
    table = td.compare_series(recorded, simulated).set_index("column")
    assert table.loc["wall_contact", "agreement_fraction"] == pytest.approx(0.8)
    assert math.isnan(table.loc["pitch_deg", "agreement_fraction"])


def test_compare_series_refuses_frames_without_overlap():
    a = pd.DataFrame({"time_s": [0.0, 1.0], "pitch_deg": [0.0, 1.0]})
    b = pd.DataFrame({"time_s": [2.0, 3.0], "pitch_deg": [0.0, 1.0]})
    with pytest.raises(ValueError, match="no recorded time within"):
        td.compare_series(a, b)
    with pytest.raises(ValueError, match="no common column"):
        td.compare_series(a, pd.DataFrame({"time_s": [0.0, 1.0], "depth_m": [0.1, 0.1]}))
    with pytest.raises(ValueError, match="simulated has no rows"):   # a run stopped at once: not an IndexError
        td.compare_series(a, b.iloc[:0])


# ------------------------------------------------------------------------------------------
# The documented way to add a recorded run (tank_data/README.md, "To add a recorded run")
# ------------------------------------------------------------------------------------------

RECORDED = HEADER.replace("# recorded: false", "# recorded: true")


def test_a_listed_series_is_loaded_and_checked_with_the_tank_test(tmp_path, listed_series):
    # reference: the README's schema; before, only the file's existence was checked at load
    tank = td.load_tank_test(listed_series("lower_wall_planing", "run12", text=RECORDED + GOOD_ROWS))
    assert tank.regimes[0].series == ((tmp_path / "tank_data" / "series" / "run12.csv").resolve(),)


@pytest.mark.parametrize("text, field_name, words", [
    (RECORDED + GOOD_ROWS.replace("0.02,1.5,0", "0.02,nan,0"), "pitch_deg", "not finite"),
    (HEADER + GOOD_ROWS, "regimes[0].series", "says '# recorded: false'"),
])
def test_a_listed_series_that_is_malformed_or_simulated_is_refused_at_load(listed_series, text, field_name, words):
    # refused alone, with the loader's error; the tank test (the paper's data) still loads
    tank = td.load_tank_test(listed_series("lower_wall_planing", "run12", text=text))
    (regime_name, refused), = tank.refused_series()
    assert regime_name == "lower_wall_planing" and tank.regime(regime_name).series == ()
    assert refused.path.name == "run12.csv" and refused.error.field == field_name and words in str(refused.error)


@pytest.mark.parametrize("written", ["tank_data/series/run12.csv", "run12.csv"])
def test_a_series_listed_by_another_path_than_the_readmes_is_refused_with_the_form_to_use(listed_series, written):
    # reference: tank_data/README.md, "To add a recorded run": the path relative to tank_data/,
    # series = ["series/run12.csv"]. The repository-root path (the one `supercav rig --recorded` takes) and
    # the bare file name are the two natural misreadings; the error now says which form is meant.
    toml = listed_series("lower_wall_planing", "run12", text=RECORDED + GOOD_ROWS)
    toml.write_text(toml.read_text(encoding="utf-8").replace('"series/run12.csv"', f'"{written}"'), encoding="utf-8")
    (_, refused), = td.load_tank_test(toml).refused_series()
    assert refused.error.field == "regimes[0].series" and "e.g. 'series/<name>.csv'" in str(refused.error)


def test_the_readme_gives_the_series_path_in_the_form_the_loader_takes():
    # The README's procedure is followed literally only if it shows the form (relative to tank_data/).
    for readme in (td.TANK_DATA_DIR / "README.md", td.SERIES_DIR / "README.md"):
        assert 'series = ["series/' in readme.read_text(encoding="utf-8"), readme


def test_a_series_saved_by_a_spreadsheet_with_a_byte_order_mark_loads(tmp_path):
    # reference: Excel's "CSV UTF-8" starts the file with U+FEFF; the header was reported missing
    frame = td.load_time_series(_write(tmp_path, "\ufeff" + RECORDED + GOOD_ROWS))
    assert frame.attrs["recorded"] is True and list(frame.columns) == ["time_s", "pitch_deg", "wall_contact"]


def test_a_file_that_is_not_utf8_is_named_with_its_line(tmp_path):
    # reference: the loader's contract (TankDataError naming file and line); it was a UnicodeDecodeError
    path = tmp_path / "run.csv"
    path.write_bytes((RECORDED.replace("synthetic", "caf\xe9") + GOOD_ROWS).encode("latin-1"))
    with pytest.raises(TankDataError, match=r"run\.csv:1: <file>: not UTF-8 text \(byte 0xe9\)"):
        td.load_time_series(path)


def test_the_documented_comparison_of_a_recorded_run_with_a_rig_run(tmp_path, capsys):
    """The README's recipe: ``supercav rig`` with the recorded run's starting data, then ``compare_series``
    of the recorded CSV with the run's ``rig_run.csv`` (common columns pitch_deg, wall_contact)."""
    from validation import rig_cli

    assert rig_cli.main(["--start-pitch", "2", "--speed", "9", "--duration", "0.05", "--in-process", "--no-plot",
                         "--out", str(tmp_path / "rig")]) == 0
    capsys.readouterr()
    recorded = td.load_time_series(_write(tmp_path, RECORDED + GOOD_ROWS))
    table = td.compare_series(recorded, pd.read_csv(tmp_path / "rig" / "rig_run.csv")).set_index("column")
    assert list(table.index) == ["pitch_deg", "wall_contact"]
    assert table.loc["pitch_deg", "n_points"] == 3 and math.isfinite(table.loc["pitch_deg", "rms_error"])


def test_repository_files_are_shown_by_their_place_in_tank_data(tmp_path):
    # the printouts (supercav margins --rig, recorded series, check notes) name a file of the repository's
    # tank_data/ as tank_data/<path> and a user's file by its own path
    from validation import tank_data

    default = tank_data.default_file("rig_assumptions")
    assert tank_data.is_repository_file(default)
    assert tank_data.shown_path(default) == "tank_data/rig_assumptions.toml"
    assert tank_data.shown_path(tank_data.TANK_DATA_DIR / "series" / "run.csv") == "tank_data/series/run.csv"
    user = tmp_path / "my_rig.toml"
    assert not tank_data.is_repository_file(user)
    assert tank_data.shown_path(user) == str(user)
    assert not tank_data.is_repository_file(tank_data.TANK_DATA_DIR / "series" / "run.csv")  # not directly in it


# A unit or status that is a TOML array (or table) is not hashable: the loader raised a raw TypeError
# ("unhashable type: 'list'") instead of naming the file, the line and the field (an audit of 2026-12-13).
NOT_A_STRING_CASES = [
    ("tank unit list", "tank_test", 'length = { value = 140.0, unit = "m"', 'length = { value = 140.0, unit = ["m"]',
     "tank.length.unit", 'unit = ["m"]'),
    ("rig unit table", "rig", 'value = 1.2\nunit = "m"', 'value = 1.2\nunit = { si = "m" }',
     "assumed.model_length.unit", 'unit = { si = "m" }'),
    ("rig status list", "rig", 'status = "ASSUMED"', 'status = ["ASSUMED"]', "status", 'status = ["ASSUMED"]'),
]


@pytest.mark.parametrize("case", NOT_A_STRING_CASES, ids=[c[0] for c in NOT_A_STRING_CASES])
def test_a_unit_that_is_not_a_string_names_file_line_and_field(tmp_path, case):
    _, which, old, new, field_name, fragment = case
    source, loader = ((td.TANK_TEST_FILE, td.load_tank_test) if which == "tank_test"
                      else (td.RIG_ASSUMPTIONS_FILE, td.load_rig_assumptions))
    path = _modified_copy(tmp_path, source, old, new)
    with pytest.raises(TankDataError) as info:
        loader(path)
    error = info.value
    assert (error.field, error.line) == (field_name, _line_containing(path, fragment)), str(error)
    assert "expected a string" in str(error)


_RICOCHET_FREQUENCY_LINE = ('frequency = { value = 4.6, unit = "Hz", source = "paper section 10 (f = 4.6 Hz; no '
                            'uncertainty, no amplitude given)" }\n')


def test_a_tank_test_without_the_ricochet_frequency_or_with_a_wrong_kind_is_refused_at_load(tmp_path):
    # The rig part reads tank.regime("ricochet").frequency.value (validation/rig.py, figures_rig.py): a user's
    # --tank-test without it loaded and then stopped the rig part with a raw AttributeError / KeyError (an audit
    # of 2026-12-13). Each is now the loader's error, naming the file, the line and the field.
    text = td.TANK_TEST_FILE.read_text(encoding="utf-8")
    no_frequency = tmp_path / "no_frequency.toml"
    no_frequency.write_text(text.replace(_RICOCHET_FREQUENCY_LINE, ""), encoding="utf-8")
    with pytest.raises(TankDataError) as info:
        td.load_tank_test(no_frequency)
    assert info.value.field == "regimes[2].frequency" and "required key is missing" in str(info.value)
    assert info.value.line == _line_containing(no_frequency, 'name = "ricochet"') - 1   # its [[regimes]] line

    no_ricochet = tmp_path / "no_ricochet.toml"
    no_ricochet.write_text(text[:text.index('[[regimes]]\nname = "ricochet"')], encoding="utf-8")
    with pytest.raises(TankDataError) as info:
        td.load_tank_test(no_ricochet)
    assert info.value.field == "regimes" and "'ricochet'" in str(info.value) and info.value.line is not None

    wrong_kind = _modified_copy(tmp_path, td.TANK_TEST_FILE, 'kind = "oscillating"', 'kind = "steady"')
    with pytest.raises(TankDataError) as info:
        td.load_tank_test(wrong_kind)
    assert info.value.field == "regimes[2].kind" and "'oscillating'" in str(info.value)
    assert info.value.line == _line_containing(wrong_kind, 'name = "ricochet"') + 2   # the ricochet's kind line
    steady_with_frequency = _modified_copy(tmp_path, td.TANK_TEST_FILE, 'figure = ""\nstarting_data',
                                           'figure = ""\nfrequency = { value = 1.0, unit = "Hz", source = "x" }'
                                           '\nstarting_data')
    with pytest.raises(TankDataError) as info:
        td.load_tank_test(steady_with_frequency)
    assert info.value.field == "regimes[0].frequency" and "steady" in str(info.value)


def test_an_error_on_a_tables_own_key_names_its_line_not_an_inline_tables_key_of_that_name(tmp_path):
    # [video] has `frame_rate = { ..., source = "..." }` (line 59) before its own `source = "..."` (line 62): an error
    # on video.source was reported at the frame_rate line (an audit of 2026-12-13).
    path = _modified_copy(tmp_path, td.TANK_TEST_FILE, 'source = "paper section 2: remotely', 'source = 5 #: remotely')
    path.write_text(path.read_text(encoding="utf-8").replace('5 #: remotely controlled camera with illuminators in an '
                                                             'underwater container moved parallel to the model; '
                                                             'recording in the towing-carriage frame"', '5'),
                    encoding="utf-8")
    with pytest.raises(TankDataError) as info:
        td.load_tank_test(path)
    assert info.value.field == "video.source" and "expected a string" in str(info.value)
    assert info.value.line == _line_containing(path, "source = 5"), str(info.value)
    # a key inside an inline table is still found on its line
    assert td._line_of(path.read_text(encoding="utf-8").splitlines(), "video.frame_rate.source") == \
        _line_containing(path, "frame_rate = {")


def test_a_unit_declared_twice_for_one_column_is_refused(tmp_path):
    # "# units: ..., pitch_deg=rad, pitch_deg=deg" loaded, the last declaration silently winning over the wrong
    # one (an audit of 2026-12-13).
    path = _write(tmp_path, HEADER.replace("pitch_deg=deg", "pitch_deg=rad, pitch_deg=deg") + GOOD_ROWS)
    with pytest.raises(TankDataError) as info:
        td.load_time_series(path)
    assert (info.value.field, info.value.line) == ("pitch_deg", 3), str(info.value)
    assert "declared twice" in str(info.value)


def test_a_blank_line_inside_the_header_does_not_hide_the_header_lines_after_it(tmp_path):
    # A blank line between '# source:' and '# recorded:' ended the header: the loader said '# recorded: required
    # header line is missing' (no line), although the line is in the file (an audit of 2026-12-13).
    path = _write(tmp_path, HEADER.replace("\n# recorded", "\n\n# recorded") + GOOD_ROWS)
    frame = td.load_time_series(path)
    assert frame.attrs["recorded"] is False and list(frame.columns) == ["time_s", "pitch_deg", "wall_contact"]
    assert frame["time_s"].tolist() == [0.0, 0.02, 0.04]


def test_cavitator_names_must_differ_in_a_tank_test(tmp_path):
    # Two [[cavitators]] called "cone40" loaded; TankTest.cavitator("cone40") then returned the first and the
    # 60 deg cone could not be found by name (an audit of 2026-12-13).
    path = _modified_copy(tmp_path, td.TANK_TEST_FILE, 'name = "cone60"', 'name = "cone40"')
    with pytest.raises(TankDataError) as info:
        td.load_tank_test(path)
    assert info.value.field == "cavitators[1].name" and "repeat" in str(info.value)
    assert info.value.line == _line_containing(path, 'cone_angle = { value = 60.0') - 2   # its name line


def test_a_note_in_the_toml_files_is_text_and_an_assumed_entry_may_have_one(tmp_path):
    # The README: "An optional `note` is allowed". A note that is not a string loaded unchecked (`note = 5`), and
    # an [assumed.<name>] entry refused one ("unknown key") (an audit of 2026-12-13).
    path = _modified_copy(tmp_path, td.TANK_TEST_FILE, 'shape = "disk"', 'shape = "disk"\nnote = 5')
    with pytest.raises(TankDataError) as info:
        td.load_tank_test(path)
    assert (info.value.field, info.value.line) == ("cavitators[3].note", _line_containing(path, "note = 5"))
    assert "expected a string" in str(info.value)
    rig_file = _modified_copy(tmp_path, td.RIG_ASSUMPTIONS_FILE, 'affects = "the fin force (wetted area)"',
                              'affects = "the fin force (wetted area)"\nnote = "a note"')
    assert td.load_rig_assumptions(rig_file).fin_chord == pytest.approx(0.010)


def test_an_empty_column_name_says_so_instead_of_an_unnamed_unknown_column(tmp_path):
    # "time_s,pitch_deg," (a spreadsheet's trailing comma) gave "run.csv:4: : unknown column": an empty field name
    # (an audit of 2026-12-13).
    path = _write(tmp_path, HEADER.replace(", wall_contact=1", "") + "time_s,pitch_deg,\n0,1,\n1,2,\n")
    with pytest.raises(TankDataError) as info:
        td.load_time_series(path)
    assert (info.value.field, info.value.line) == ("<columns>", 4), str(info.value)
    assert "column 3 has no name" in str(info.value)


def test_the_readmes_cavity_diameters_at_the_tank_sigma_are_eq4s():
    # tank_data/README.md, "Cavity against the free surface": eq. (4) D_c = D_n sqrt(c_x0 (1 + sigma) / (kappa
    # sigma)), D_n = 50 mm, sigma = 0.035, kappa = 0.96, c_x0 of eq. (13). It printed 222 mm for the 120 deg cone:
    # eq. (4) gives 221.5 mm, i.e. 221 mm (an audit of 2026-12-13). Each printed value to the millimetre.
    from supercav_fmu import cavitator as cav

    sigma = 0.035
    diameters = [0.050 * math.sqrt(cav.drag_coefficient_zero_sigma(math.radians(beta)) * (1 + sigma)
                                   / (constants.CAVITY_KAPPA * sigma)) for beta in (40.0, 60.0, 120.0, 180.0)]
    printed = [f"{round(1000 * d)} mm" for d in diameters]
    assert printed == ["127 mm", "161 mm", "221 mm", "252 mm"]
    readme = (td.TANK_DATA_DIR / "README.md").read_text(encoding="utf-8")
    assert (f"D_c = {printed[0]} (40° cone), {printed[1]}\n  (60°), {printed[2]} (120°), {printed[3]} (disk)"
            in readme)


def test_a_non_finite_cell_is_named_with_the_columns_valid_range(tmp_path):
    # An out-of-range value was named with the column's valid range, a NaN or inf only as "not finite" (an audit
    # of 2026-12-13): both now say what the column accepts.
    for cell in ("nan", "inf", "-inf"):
        path = _write(tmp_path, HEADER + GOOD_ROWS.replace("0.02,1.5,0", f"0.02,{cell},0"))
        with pytest.raises(TankDataError) as info:
            td.load_time_series(path)
        assert (info.value.field, info.value.line) == ("pitch_deg", 6)
        assert "is not finite" in str(info.value) and "valid range [-90, 90] deg" in str(info.value)


def test_a_header_line_after_the_column_line_is_refused_with_its_line(tmp_path):
    # A '# recorded: false' placed after the column line was skipped as a comment: the file loaded as recorded
    # (an audit of 2026-12-13). A known header key there is refused at its line; other '#' lines stay comments.
    text = RECORDED + GOOD_ROWS.replace("time_s,pitch_deg,wall_contact\n",
                                        "time_s,pitch_deg,wall_contact\n# recorded: false\n")
    path = _write(tmp_path, text)
    with pytest.raises(TankDataError) as info:
        td.load_time_series(path)
    assert (info.value.field, info.value.line) == ("# recorded", 5), str(info.value)
    assert str(info.value).startswith(f"{path}:5: # recorded: header line after the column line (line 4)")
    # a required line given only after the column line is named there, not reported missing without a line
    path = _write(tmp_path, HEADER.replace("# recorded: false\n", "") + GOOD_ROWS.replace(
        "0.02,1.5,0\n", "0.02,1.5,0\n# recorded: false\n"))
    with pytest.raises(TankDataError) as info:
        td.load_time_series(path)
    assert (info.value.field, info.value.line) == ("# recorded", 6), str(info.value)
    # a starting-data line too; a free note or a plain comment between rows is still skipped
    path = _write(tmp_path, HEADER + GOOD_ROWS.replace("0.02,1.5,0\n", "0.02,1.5,0\n#  Start_Pitch_Deg : 2\n"))
    with pytest.raises(TankDataError) as info:
        td.load_time_series(path)
    assert (info.value.field, info.value.line) == ("# start_pitch_deg", 7), str(info.value)
    path = _write(tmp_path, HEADER + GOOD_ROWS.replace("0.02,1.5,0\n", "0.02,1.5,0\n# operator: J. Doe\n# gap\n"))
    assert td.load_time_series(path)["time_s"].tolist() == [0.0, 0.02, 0.04]


@pytest.mark.parametrize("written, words", [
    ("/etc/passwd", "is an absolute path"),
    ("{outside}", "is an absolute path"),
    ("../outside.csv", "leaves the folder of this file"),
    ("series/../../outside.csv", "leaves the folder of this file"),
])
def test_a_series_path_that_is_absolute_or_leaves_the_folder_is_refused_unread(listed_series, monkeypatch, written,
                                                                              words):
    # tank_data/README.md: a series path is relative to tank_data/. An absolute path or one with '..' out of the
    # folder was followed: /etc/passwd was read (then refused for its content), a valid series outside the folder
    # loaded as listed (an audit of 2026-12-13). Now refused before the file is opened, at the listing line.
    toml = listed_series("lower_wall_planing", "run12", text=RECORDED + GOOD_ROWS)
    outside = toml.parent.parent / "outside.csv"
    outside.write_text(RECORDED + GOOD_ROWS, encoding="utf-8")   # loads, if it is read
    written = written.format(outside=outside)
    toml.write_text(toml.read_text(encoding="utf-8").replace('"series/run12.csv"', f'"{written}"'), encoding="utf-8")
    opened = []
    monkeypatch.setattr(td, "load_time_series", lambda path: opened.append(path))
    tank = td.load_tank_test(toml)
    (_, refused), = tank.refused_series()
    assert tank.regimes[0].series == () and opened == []
    error = refused.error
    assert (error.path, error.field) == (str(toml), "regimes[0].series")
    assert error.line == _line_containing(toml, f'series = ["{written}"]'), str(error)
    assert words in str(error) and "e.g. 'series/<name>.csv'" in str(error)


def test_a_listed_series_path_that_is_a_directory_is_said_to_be_one(listed_series, tmp_path):
    # A listed 'series/run12.csv' that is a folder was reported "not found" (an audit of 2026-12-13): the file is
    # there, it is a directory. Said so at the listing line, and by load_time_series itself.
    toml = listed_series("lower_wall_planing", "run12", text=RECORDED + GOOD_ROWS)
    listed = toml.parent / "series" / "run12.csv"
    listed.unlink()
    listed.mkdir()
    (_, refused), = td.load_tank_test(toml).refused_series()
    error = refused.error
    assert (error.path, error.field) == (str(toml), "regimes[0].series")
    assert error.line == _line_containing(toml, 'series = ["series/run12.csv"]'), str(error)
    assert "'series/run12.csv' is a directory, not a CSV file" in str(error) and "not found" not in str(error)
    with pytest.raises(TankDataError, match=r"run12\.csv: <file>: is a directory, not a file$"):
        td.load_time_series(listed)


def test_the_towing_speed_ranges_are_the_tank_rigs(tmp_path):
    # The towing speeds had three ranges (an audit of 2026-12-13): a series' '# towing_speed_m_s:' line took the
    # FMU's initial_speed range, 1-400 m/s (the full-scale vehicle of [P] section 5), its column 0-50 m/s, the
    # tank test's conditions 0-50 m/s, the rig file 1-20 m/s. All are a towing speed of the tank ([P] section 2:
    # 7-10 m/s) and now share td.TOWING_SPEED_RANGE; a column may also hold 0 (the carriage at rest).
    low, high = td.TOWING_SPEED_RANGE
    assert (low, high) == (1.0, 20.0)
    from supercav_fmu import interface
    speed = interface.by_name()["initial_speed"]   # a rig run at any tank speed is a valid FMU parameter
    assert speed.minimum <= low and high <= speed.maximum
    assert td.SERIES_RUN_KEYS["towing_speed_m_s"] == ("m/s", low, high)
    assert td.RIG_ASSUMPTION_FIELDS["towing_speed"] == ("speed", low, high) == td.RIG_MAP_FIELDS["towing_speed"]
    column = td.SERIES_COLUMNS["towing_speed_m_s"]
    assert (column.low, column.high) == (0.0, high)
    header = HEADER.replace("pitch_deg=deg", "pitch_deg=deg, towing_speed_m_s=m/s")
    rows = "time_s,pitch_deg,wall_contact,towing_speed_m_s\n0.00,1.0,1,0\n0.02,1.5,0,8.5\n"
    assert td.load_time_series(_write(tmp_path, header + "# towing_speed_m_s: 20\n" + rows)).attrs["run"] == {
        "towing_speed_m_s": 20.0}
    for text, field_name, line, words in [
            (header + "# towing_speed_m_s: 30\n" + rows, "# towing_speed_m_s", 4,
             "30 m/s is outside the valid range [1, 20] m/s"),
            (header + rows.replace("0.02,1.5,0,8.5", "0.02,1.5,0,30"), "towing_speed_m_s", 6,
             "30 m/s is outside the valid range [0, 20] m/s")]:
        path = _write(tmp_path, text)
        with pytest.raises(TankDataError) as info:
            td.load_time_series(path)
        assert (info.value.field, info.value.line) == (field_name, line) and words in str(info.value), str(info.value)
    path = _modified_copy(tmp_path, td.TANK_TEST_FILE, "towing_speed = { min = 7.0, max = 10.0",
                          "towing_speed = { min = 7.0, max = 30.0")
    with pytest.raises(TankDataError, match=r"conditions\.towing_speed\.max: 30 m/s is outside the valid range "
                                            r"\[1, 20\] m/s"):
        td.load_tank_test(path)
    readme = (td.TANK_DATA_DIR / "README.md").read_text(encoding="utf-8")
    for row in ("| `# towing_speed_m_s:` header line of a series | [1, 20] m/s |",
                "| `towing_speed_m_s` column of a series | [0, 20] m/s |",
                "| FMU parameter `initial_speed` (`supercav rig --speed`) | [1, 400] m/s |"):
        assert row in readme, row


def test_a_non_finite_starting_data_header_value_is_named_with_its_valid_range(tmp_path):
    # '# start_pitch_deg: nan' was reported "nan deg is outside the valid range [-30, 30] deg" (an audit of
    # 2026-12-13); a NaN is in no range and not comparable. It is now "not finite", with the valid range, as a NaN
    # cell is (test_a_non_finite_cell_is_named_with_the_columns_valid_range).
    for key, low, high, unit in [("start_pitch_deg", -30, 30, "deg"), ("towing_speed_m_s", 1, 20, "m/s"),
                                 ("cone_angle_deg", 30, 180, "deg")]:
        for value in ("nan", "inf", "-inf"):
            path = _write(tmp_path, HEADER + f"# {key}: {value}\n" + GOOD_ROWS)
            with pytest.raises(TankDataError) as info:
                td.load_time_series(path)
            assert (info.value.field, info.value.line) == (f"# {key}", 4), str(info.value)
            assert str(info.value) == (f"{path}:4: # {key}: {value} is not finite (valid range [{low}, {high}] "
                                       f"{unit})")


def test_the_readme_documents_the_series_rules_the_loader_enforces(tmp_path):
    # Three rules of load_time_series were not in tank_data/README.md (an audit of 2026-12-13): a series needs at
    # least 2 data rows, '#' lines between data rows are skipped, an unknown column is refused. Each README
    # sentence is checked against the loader's behaviour.
    schema = (td.TANK_DATA_DIR / "README.md").read_text(encoding="utf-8").split("### Time series (CSV)")[1]
    schema = " ".join(schema.split())
    rules = ["A series needs at least 2 data rows",
             "Lines starting with `#` between the data rows, and blank lines, are skipped as comments",
             "A column not in this list is an error (`unknown column`, naming the known ones)"]
    for rule in rules:
        assert rule in schema, rule
    with pytest.raises(TankDataError, match=r"run\.csv: <rows>: needs at least 2 data rows, has 1"):
        td.load_time_series(_write(tmp_path, HEADER + "time_s,pitch_deg,wall_contact\n0.00,1.0,1\n"))
    frame = td.load_time_series(_write(tmp_path, HEADER + GOOD_ROWS.replace("0.02,1.5,0\n",
                                                                            "# carriage at speed\n\n0.02,1.5,0\n")))
    assert frame["time_s"].tolist() == [0.0, 0.02, 0.04]
    with pytest.raises(TankDataError, match=r"run\.csv:4: yaw_deg: unknown column \(known: time_s, pitch_deg"):
        td.load_time_series(_write(tmp_path, HEADER.replace("wall_contact=1", "wall_contact=1, yaw_deg=deg")
                                   + GOOD_ROWS.replace("wall_contact\n", "wall_contact,yaw_deg\n")))
