"""The rig runner's plumbing (validation/rig.py): parameters, in-process runs, stops, checks.

| test                                   | reference                                             | tolerance |
|----------------------------------------|-------------------------------------------------------|-----------|
| parameters from the assumptions        | tank_data/rig_assumptions.toml, tank_test.toml (§2)   | exact     |
| inertia about the mass centre          | parallel axes I_p = I_cg + m d^2                      | 1e-12     |
| in-process run frame                   | interface codes (0 none, 1 lower, 2 upper, 3 side)    | exact     |
| a run the model stops                  | RigRunStopped, recorded by regime_map                 | exact     |
| regime / frequency checks              | 4.6 Hz, paper section 10; tolerance 9 % (1 frame/cycle) | as stated |
| rig geometry in the model's own cavity | the sizing claims of rig_assumptions.toml (issue 5)   | as stated |

No paper value is typed into the model; 4.6 Hz is read from tank_data (paper section 10).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from supercav_fmu.checks import ParameterError
from validation import regimes as rg
from validation import rig
from validation.report import basis_label
from validation.tank_data import TANK_DATA_DIR, load_rig_assumptions, load_tank_test

RICOCHET_FREQUENCY = 4.6  # [Hz] paper section 10


@pytest.fixture(scope="module")
def rig_data():
    return load_rig_assumptions(), load_tank_test()


def test_parameters_come_from_the_assumption_files(rig_data):
    assumptions, tank = rig_data
    p = rig.rig_parameters(assumptions, tank, start_pitch_deg=2.0, towing_speed=9.0)
    assert p["rig_mode"] is True and p["start_balanced"] is False and p["autopilot"] is False
    assert p["body_length"] == assumptions.model_length == 1.2  # rig_assumptions.toml: 1.2 m
    assert p["body_diameter"] == pytest.approx(0.100, abs=1e-12)  # 100 mm (the default since 2026-12-13)
    assert p["pivot_station"] == assumptions.pivot_station
    assert p["fin_layout"] == rig.HORIZONTAL_FIN_PAIR == 2
    assert p["initial_depth"] == pytest.approx(0.150, abs=1e-12)  # H = 150 mm, paper section 2
    assert p["gas_supply_rate_initial"] == pytest.approx(0.0068, abs=1e-12)  # middle of 6.4-7.2 l/s
    assert p["leakage_law"] == 2 and p["initial_pitch"] == 2.0 and p["initial_speed"] == 9.0
    inputs = rig.rig_inputs(assumptions, tank)
    assert inputs["cone_angle"] == pytest.approx(40.0) and inputs["delta_z"] == pytest.approx(0.0)


def test_bad_arguments_name_argument_value_and_range(rig_data):
    assumptions, tank = rig_data
    with pytest.raises(ParameterError, match=r"start_pitch_deg = 45.*\[-30, 30\]"):
        rig.rig_parameters(assumptions, tank, start_pitch_deg=45.0, towing_speed=9.0)
    with pytest.raises(ParameterError, match="not an FMU parameter"):
        rig.rig_parameters(assumptions, tank, start_pitch_deg=0.0, towing_speed=9.0, pivot=0.5)
    with pytest.raises(ParameterError, match="cone_angle_deg"):
        rig.rig_inputs(assumptions, tank, cone_angle_deg=10.0)
    with pytest.raises(ParameterError, match="pitch_inertia_about_pivot"):
        rig.inertia_about_mass_centre(0.01, 1.66, 0.2, 0.6)


@settings(max_examples=50, deadline=None)
@given(inertia=st.floats(0.05, 5.0), mass=st.floats(0.1, 5.0), offset=st.floats(-0.1, 0.1))
def test_inertia_about_the_mass_centre_inverts_the_parallel_axes(inertia, mass, offset):
    assume(inertia > mass * offset ** 2 * (1 + 1e-9))
    about_cg = rig.inertia_about_mass_centre(inertia, mass, 0.6 - offset, 0.6)
    assert about_cg + mass * offset ** 2 == pytest.approx(inertia, rel=1e-12)


def test_in_process_run_frame(rig_data):
    assumptions, tank = rig_data
    frame = rig.run_in_process(rig.rig_parameters(assumptions, tank, start_pitch_deg=2.0, towing_speed=9.0),
                               rig.rig_inputs(assumptions, tank), duration=0.05, communication_step=0.01)
    assert tuple(frame.columns) == rig.FRAME_COLUMNS
    assert frame["time_s"].tolist() == pytest.approx([0.0, 0.01, 0.02, 0.03, 0.04, 0.05], abs=1e-12)
    assert frame["pitch_deg"].iloc[0] == pytest.approx(2.0, abs=1e-12)  # the starting pitch
    assert set(frame["wall_contact"]) <= set(rg.WALL_CONTACT_CODES)
    assert frame.attrs["stop_reason"] == ""
    # towed at constant speed: sigma of the gas model near sigma0 at the start (no jump)
    assert np.all(np.isfinite(frame.to_numpy(dtype=float)))


def test_a_stopped_run_is_recorded_not_classified(rig_data):
    """psi0 = 6 deg puts the assumed tail beyond the lower wall at once (0.147 m): the model stops the run."""
    assumptions, tank = rig_data
    kept = {}
    run_case = rig.case_runner(rig.run_in_process, assumptions, tank, duration=0.05, keep=kept)
    with pytest.raises(rig.RigRunStopped, match="stopped at t"):
        run_case(6.0, 9.0, 40.0)
    table = rg.regime_map(run_case, [6.0], [9.0], [40.0], on_error="record")
    assert table["regime"].tolist() == [rg.UNDETERMINED]
    assert "RigRunStopped" in table["error"].iloc[0]
    assert (6.0, 9.0, 40.0, 0.0) in kept  # case_key: the assumed 0 deg adapter


def test_grid_from_the_assumptions(rig_data):
    assumptions, tank = rig_data
    grid = rig.default_grid(assumptions, tank)
    assert grid.cone_angles_deg[0] == pytest.approx(40.0)  # the assumed cone first
    # the tank's adapters, paper section 2 (tank_test.toml [rotary_angles]), the assumed 0 deg first
    assert grid.rotary_angles_deg == pytest.approx((0.0, -14.0, -7.5, 7.5, 14.0))
    cases = grid.cases()
    n_p, n_v, n_b = len(grid.start_pitches_deg), len(grid.speeds), len(grid.cone_angles_deg)
    n_r = len(grid.rotary_angles_deg)
    assert len(cases) == n_p * n_v + n_p * (n_b - 1) + (n_r - 1) * n_p * n_v
    assert grid.partial_speed in grid.speeds
    assert len({c.key for c in cases}) == len(cases)  # no case twice
    assert all(c.cone_angle_deg == grid.cone_angles_deg[0] for c in cases if c.rotary_angle_deg != 0.0)
    assert all(c.start_data == rig.GRID_START and math.isnan(c.trim_pitch_deg) for c in cases)


def test_rotary_angle_reaches_the_inputs_and_is_range_checked(rig_data):
    assumptions, tank = rig_data
    assert rig.rig_inputs(assumptions, tank)["delta_z"] == 0.0  # the assumed adapter
    assert rig.rig_inputs(assumptions, tank, rotary_angle_deg=-7.5)["delta_z"] == -7.5
    with pytest.raises(ParameterError, match="rotary_angle_deg"):
        rig.rig_inputs(assumptions, tank, rotary_angle_deg=25.0)


def test_trim_cases_start_at_each_trim_and_either_side():
    grid = rig.MapGrid((0.0,), (7.0, 10.0), (40.0, 60.0), 7.0, (0.0, 7.5))
    asked = []

    def find(speed, cone, rotary):
        asked.append((speed, cone, rotary))
        return [(-1.5, "lower")] if rotary > 0 else [(-7.0, "upper")]

    cases = rig.trim_cases(grid, find, offset_deg=0.1)
    assert asked == [(7.0, 40.0, 0.0), (10.0, 40.0, 0.0), (7.0, 40.0, 7.5), (10.0, 40.0, 7.5)]
    assert len(cases) == 3 * len(asked)
    lower = [c for c in cases if c.rotary_angle_deg == 7.5 and c.speed == 7.0]
    assert [c.start_pitch_deg for c in lower] == pytest.approx([-1.6, -1.5, -1.4])
    assert [c.start_data for c in lower] == ["lower-wall trim -0.1 deg", "lower-wall trim", "lower-wall trim +0.1 deg"]
    assert all(c.trim_pitch_deg == -1.5 for c in lower)
    with pytest.raises(ParameterError, match=r"^rig\.trim_cases: offset_deg = 0\.0 is outside the valid range "
                                             r"\(0, inf\] deg$"):
        rig.trim_cases(grid, find, offset_deg=0.0)


def test_regime_table_passes_the_rotary_angle_and_labels_the_starts():
    seen = []

    def run_case(pitch, speed, cone, rotary):
        seen.append(rotary)
        t = np.arange(0.0, 1.0 + 1e-9, 0.01)
        contact = np.full(t.size, rg.LOWER_WALL if rotary > 0 else rg.UPPER_WALL)
        return pd.DataFrame({"time_s": t, "pitch_deg": np.full(t.size, pitch), "wall_contact": contact})

    cases = [rig.MapCase(-2.0, 8.5, 40.0, -7.5), rig.MapCase(-1.4, 8.5, 40.0, 7.5, "lower-wall trim", -1.4)]
    table = rig.regime_table(run_case, cases)
    assert seen == [-7.5, 7.5]
    assert list(table.columns) == rig.RIG_MAP_COLUMNS
    assert table["regime"].tolist() == [rg.UPPER_WALL_PLANING, rg.LOWER_WALL_PLANING]
    assert table["start_data"].tolist() == ["grid", "lower-wall trim"]
    assert rig.row_key(table.iloc[1]) == (-1.4, 8.5, 40.0, 7.5)
    assert rig.regime_table(run_case, []).empty


def _table(regimes):
    rows = []
    for k, regime in enumerate(regimes):
        row = dict.fromkeys(rg.MAP_COLUMNS, math.nan)
        row.update(start_pitch_deg=float(k), towing_speed_m_s=9.0, cone_angle_deg=40.0, regime=regime,
                   reason="synthetic", error="", lower_fraction=0.1 * k, upper_fraction=0.0,
                   wall_alternations=k, rotary_angle_deg=0.0, start_data=rig.GRID_START)
        rows.append(row)
    return pd.DataFrame(rows, columns=rig.RIG_MAP_COLUMNS)


def test_regime_check_passes_only_when_the_regime_was_found():
    table = _table([rg.NO_CONTACT, rg.LOWER_WALL_PLANING])
    found = rig.regime_check(table, rg.LOWER_WALL_PLANING, "")
    assert (found.value, found.reference, found.status) == (1.0, 1.0, "pass")
    assert found.id == "tank/regime/lower_wall_planing" and "section 10" in found.source
    missing = rig.regime_check(table, rg.RICOCHET, "")
    assert (missing.value, missing.status) == (0.0, "fail")
    assert missing.note.startswith("[not reproduced]") and "Closest case" in missing.note


def test_regime_check_says_when_only_trim_starts_found_the_regime():
    table = _table([rg.NO_CONTACT, rg.LOWER_WALL_PLANING, rg.NO_CONTACT])
    table["rotary_angle_deg"] = 7.5
    table["start_data"] = ["lower-wall trim -0.1 deg", "lower-wall trim", "lower-wall trim +0.1 deg"]
    check = rig.regime_check(table, rg.LOWER_WALL_PLANING, "")
    # a start on the trim is an equilibrium of the model: it does not count as the regime
    assert (check.value, check.status) == (0.0, "fail")
    assert check.note.startswith("[not reproduced] classified lower_wall_planing only in 1 runs started on the "
                                 "model's own trim")
    assert "started there, 1 of 1 classified lower_wall_planing; started 0.1 deg either side, 0 of 2" in check.note
    upper = rig.regime_check(table, rg.UPPER_WALL_PLANING, "")
    assert upper.status == "fail" and "no upper-wall trim" in upper.note
    grid_found = rig.regime_check(_table([rg.LOWER_WALL_PLANING]), rg.LOWER_WALL_PLANING, "")
    assert grid_found.note.startswith("[predicted] found")


def test_a_start_beside_a_trim_counts_only_if_its_disturbance_decays():
    """regime_evidence: 0.1 deg beside the trim psi* = 1 deg, classified lower-wall planing; it counts when
    max |psi - psi*| over the settled window is <= 0.1 deg (amplification <= 1), not when it grows."""
    table = _table([rg.LOWER_WALL_PLANING, rg.LOWER_WALL_PLANING])
    table["start_data"] = ["lower-wall trim -0.1 deg", "lower-wall trim +0.1 deg"]
    table["trim_pitch_deg"] = 1.0
    t = np.arange(0.0, 1.0 + 1e-9, 0.01)
    keys = [rig.row_key(row) for _, row in table.iterrows()]
    decaying = {keys[0]: pd.DataFrame({"time_s": t, "pitch_deg": 1.0 - 0.1 * np.exp(-5.0 * t)}),
                keys[1]: pd.DataFrame({"time_s": t, "pitch_deg": 1.0 + 0.1 * np.exp(-5.0 * t)})}
    growing = {key: pd.DataFrame({"time_s": t, "pitch_deg": 1.0 + 0.1 * np.exp(2.0 * t)}) for key in keys}
    assert len(rig.regime_evidence(table, rg.LOWER_WALL_PLANING, decaying)) == 2
    assert rig.regime_check(table, rg.LOWER_WALL_PLANING, "", decaying).status == "pass"
    assert len(rig.regime_evidence(table, rg.LOWER_WALL_PLANING, growing)) == 0
    assert rig.regime_check(table, rg.LOWER_WALL_PLANING, "", growing).status == "fail"
    assert len(rig.regime_evidence(table, rg.LOWER_WALL_PLANING)) == 0  # no frames: not counted


def test_a_ricochet_frequency_check_per_adapter(rig_data):
    _, tank = rig_data
    table = _table([rg.RICOCHET, rg.RICOCHET, rg.RICOCHET])
    table["rotary_angle_deg"] = [-7.5, 0.0, -7.5]
    t = np.arange(0.0, 1.0 + 1e-9, 0.01)
    frames = {rig.row_key(row): pd.DataFrame({"time_s": t, "pitch_deg": np.sin(2 * np.pi * f * t)})
              for (_, row), f in zip(table.iterrows(), (8.0, 4.6, 3.0))}
    checks, spectrum_case = rig.ricochet_frequency_checks(table, frames, tank, 0.0, "")
    assert [c.id for c in checks] == ["tank/ricochet_frequency", "tank/ricochet_frequency/delta_z/-7.5"]
    assert checks[0].status == "pass" and checks[1].status == "fail"  # 4.6 Hz at 0 deg, 8 Hz at -7.5 deg
    assert checks[1].value == pytest.approx(8.0, rel=0.05) and "delta_z = -7.5 deg" in checks[1].note
    assert spectrum_case == (1.0, 9.0, 40.0, 0.0)
    none, case = rig.ricochet_frequency_checks(_table([rg.NO_CONTACT]), {}, tank, 0.0, "")
    assert [c.id for c in none] == ["tank/ricochet_frequency"] and math.isnan(none[0].value) and case is None


def test_ricochet_choices_name_adapter_speed_and_start_and_show_the_fallback(rig_data):
    """ricochet_choices on a synthetic classified map (no run): the main check takes the assumed 0 deg
    adapter's first ricochet when there is one; without it, the lowest other adapter's first ricochet,
    and the note then opens with FALLBACK. Every note names adapter, speed and start."""
    _, tank = rig_data
    table = _table([rg.RICOCHET, rg.NO_CONTACT, rg.RICOCHET, rg.RICOCHET, rg.RICOCHET])
    table["rotary_angle_deg"] = [14.0, 0.0, 7.5, 7.5, 0.0]
    table["towing_speed_m_s"] = [7.0, 7.0, 8.5, 7.0, 10.0]
    table["start_data"] = [rig.GRID_START, rig.GRID_START, "upper-wall trim +0.1 deg", rig.GRID_START,
                           rig.GRID_START]
    with_assumed = rig.ricochet_choices(table, 0.0)
    assert [(c.check_id, c.rotary_angle_deg, c.fallback) for c in with_assumed] == [
        ("tank/ricochet_frequency", 0.0, False), ("tank/ricochet_frequency/delta_z/7.5", 7.5, False),
        ("tank/ricochet_frequency/delta_z/14", 14.0, False)]
    assert with_assumed[0].row["start_pitch_deg"] == 4.0  # the ricochet at 0 deg, not the no-contact run
    assert with_assumed[0].provenance == ("from the assumed delta_z = +0 deg adapter's first ricochet run, "
                                          "psi0 = 4 deg, V = 10 m/s, beta_n = 40 deg, start: the study grid")
    assert with_assumed[1].provenance.startswith("from the delta_z = +7.5 deg adapter's first ricochet run "
                                                 "(assumed adapter: +0 deg), psi0 = 2 deg, V = 8.5 m/s")

    without = table[table["rotary_angle_deg"] != 0.0].reset_index(drop=True)
    fallback = rig.ricochet_choices(without, 0.0)
    assert [(c.check_id, c.rotary_angle_deg, c.fallback) for c in fallback] == [
        ("tank/ricochet_frequency", 7.5, True), ("tank/ricochet_frequency/delta_z/14", 14.0, False)]
    assert fallback[0].provenance == (
        "FALLBACK, no ricochet run at the assumed delta_z = +0 deg adapter: read from the delta_z = +7.5 deg "
        "adapter's first ricochet run, psi0 = 2 deg, V = 8.5 m/s, beta_n = 40 deg, "
        "start: the model's upper-wall trim +0.1 deg")
    assert rig.ricochet_choices(_table([rg.NO_CONTACT]), 0.0) == []

    # the checks: same run, same value as before; the note opens with the run after its tag
    t = np.arange(0.0, 1.0 + 1e-9, 0.01)
    frames = {rig.row_key(row): pd.DataFrame({"time_s": t, "pitch_deg": np.sin(2 * np.pi * f * t)})
              for (_, row), f in zip(without.iterrows(), (3.0, 4.6, 8.0))}
    checks, spectrum_case = rig.ricochet_frequency_checks(without, frames, tank, 0.0, "")
    assert [c.id for c in checks] == ["tank/ricochet_frequency", "tank/ricochet_frequency/delta_z/14"]
    assert checks[0].value == pytest.approx(4.6, rel=0.05) and checks[0].status == "pass"
    assert checks[0].note.startswith("[predicted] FALLBACK, no ricochet run at the assumed delta_z = +0 deg")
    assert checks[1].note.startswith("[predicted] from the delta_z = +14 deg adapter's first ricochet run")
    assert spectrum_case == rig.row_key(without.iloc[1])


def test_frequency_check_tolerance_is_one_video_frame_per_cycle(rig_data):
    _, tank = rig_data
    assert rig.FREQUENCY_TOLERANCE == pytest.approx(0.02 * RICOCHET_FREQUENCY)  # 0.02 s x 4.6 Hz = 9.2 %
    t = np.arange(0.0, 1.0, 0.01)
    for f, status in ((4.6, "pass"), (4.6 * 1.05, "pass"), (4.6 * 1.15, "fail")):
        estimate = rg.oscillation_frequency(t, np.sin(2 * np.pi * f * t))
        check = rig.frequency_check(estimate, tank, "synthetic", "")
        assert check.status == status, (f, check.value)
        assert check.reference == pytest.approx(RICOCHET_FREQUENCY) and check.unit == "Hz"
        assert check.note.startswith("[predicted]")
    absent = rig.frequency_check(None, tank, "", "")
    assert absent.status == "fail" and math.isnan(absent.value)


def _synthetic_frame(pitch_deg, contact):
    t = np.arange(0.0, 1.0 + 1e-9, 0.01)
    frame = pd.DataFrame({name: np.zeros(t.size) for name in rig.FRAME_COLUMNS})
    frame["time_s"], frame["pitch_deg"], frame["wall_contact"] = t, pitch_deg(t), contact(t)
    frame["cavitation_number"] = 0.02
    frame.attrs["stop_reason"] = ""
    return frame


def test_figures_and_sigma_summary_from_a_synthetic_map(tmp_path, rig_data):
    """Every figure of the part is drawn and registered; the closest ricochet case is the oscillating one."""
    from validation import figures_rig, report

    _, tank = rig_data
    table = _table([rg.LOWER_WALL_PLANING, rg.NO_CONTACT])
    table["pitch_range_deg"] = [0.1, 4.0]
    frames = {(0.0, 9.0, 40.0, 0.0): _synthetic_frame(lambda t: 1.0 + 0 * t, lambda t: np.ones(t.size, int)),
              (1.0, 9.0, 40.0, 0.0): _synthetic_frame(lambda t: 2.0 * np.sin(2 * np.pi * 4.6 * t),
                                                      lambda t: np.zeros(t.size, int))}
    chosen = figures_rig.representative_cases(table, frames)
    assert chosen[rg.LOWER_WALL_PLANING][0] == (0.0, 9.0, 40.0, 0.0)
    assert chosen[rg.RICOCHET][0] == (1.0, 9.0, 40.0, 0.0) and chosen[rg.RICOCHET][1].startswith("NOT FOUND")
    records = figures_rig.write_figures(tmp_path, table, frames, None, tank)
    assert sorted(r.name for r in records) == ["regime_map", "spectrum", "time_series"]
    assert all(report.is_png(tmp_path / r.file) for r in records)
    # with the pulsation diagnostic's case (validation.rig_pulsation) the fourth figure is drawn
    case = rig.MapCase(1.1, 9.0, 40.0, 7.5, "lower-wall trim +0.1 deg", 1.0)
    by_treatment = {"gas balance": frames[(0.0, 9.0, 40.0, 0.0)], "p_c held": frames[(1.0, 9.0, 40.0, 0.0)]}
    records = figures_rig.write_figures(tmp_path, table, frames, None, tank, pulsation=(case, by_treatment))
    assert sorted(r.name for r in records) == ["pulsation", "regime_map", "spectrum", "time_series"]
    assert all(report.is_png(tmp_path / r.file) for r in records)
    # with the mass-balance sensitivity's rows (validation.rig_mass_balance) the fifth; empty rows: not drawn
    rows = pd.DataFrame({"mass_centre_offset_m": [0.0, 0.0, 0.1, 0.1], "rotary_angle_deg": [0.0, 7.5, 0.0, 7.5],
                         "regime": [rg.UPPER_WALL_PLANING, rg.UNDETERMINED, rg.UNDETERMINED, rg.LOWER_WALL_PLANING]})
    records = figures_rig.write_figures(tmp_path, table, frames, None, tank, mass_balance=rows)
    assert sorted(r.name for r in records) == ["mass_balance", "regime_map", "spectrum", "time_series"]
    assert all(report.is_png(tmp_path / r.file) for r in records)
    records = figures_rig.write_figures(tmp_path, table, frames, None, tank, mass_balance=rows.iloc[0:0])
    assert "mass_balance" not in {r.name for r in records}
    # with the 2 s diagnostic's ricochets (validation.rig_pulsation.long_runs) the figure rig_long_runs
    ricochets = {("p_c held", (1.0, 9.0, 40.0, 0.0)): frames[(1.0, 9.0, 40.0, 0.0)],
                 ("gas balance", (0.0, 9.0, 40.0, 0.0)): frames[(0.0, 9.0, 40.0, 0.0)]}
    records = figures_rig.write_figures(tmp_path, table, frames, None, tank, long_ricochets=ricochets)
    assert sorted(r.name for r in records) == ["long_runs", "regime_map", "spectrum", "time_series"]
    assert all(report.is_png(tmp_path / r.file) for r in records)
    records = figures_rig.write_figures(tmp_path, table, frames, None, tank, long_ricochets={})
    assert "long_runs" not in {r.name for r in records}
    assert rig.initial_cavitation_numbers(frames) == {(9.0, 40.0): 0.02}
    assert "0.0200 (9 m/s, 40 deg)" in rig.cavitation_number_text(frames, tank)


# ------------------------------------------------------------------------------------------------
# The assumed geometry against the model's own tank cavity (validation/rig_geometry.py, issue 5)
# ------------------------------------------------------------------------------------------------

from validation import rig_geometry  # noqa: E402

SECTION5_DENSITY = 600.0 / (math.pi / 4 * 0.340 ** 2 * 5.0)  # [kg/m^3] paper section 5: m, D_b, L
SECTION5_GAP_RATIO = 0.28  # Delta' of the section 5 vehicle in the model's own cavity (rig_assumptions.toml)


@pytest.fixture(scope="module")
def margins(rig_data):
    """The sizing numbers of the earlier default rig (tank_data/rig_assumptions_balanced_120mm.toml, 120 mm body),
    which the "basis" fields of both rig files quote for the entries they share."""
    _, tank = rig_data
    earlier = load_rig_assumptions(TANK_DATA_DIR / "rig_assumptions_balanced_120mm.toml")
    return {speed: rig_geometry.geometry_margins(earlier, tank, speed) for speed in (7.0, 8.5, 10.0)}


def test_the_default_rigs_own_sizing_numbers_are_those_its_file_quotes(rig_data):
    """rig_assumptions.toml (100 mm body) body_diameter basis and fin_span affects, with the consistent twin-vortex
    fit (docs/rig-runs.md section 26, 2026-12-13): shoulder clearance 16.1 / 16.7 / 17.1 mm, tail gap Delta' 0.69 /
    0.82 / 0.90, fin tips 35 / 5 / -11 mm beyond the wall at the level start at 7 / 8.5 / 10 m/s (1 mm, 0.01), inside
    it at the tail-centred pitch (validation.rig_geometry). The file quotes these beside the values the rig was sized
    with (k_tv 0.0971: 15.7 / 16.4 / 16.9 mm, 0.61 / 0.76 / 0.85, 39 / 8 / -8 mm)."""
    assumptions, tank = rig_data
    own = {speed: rig_geometry.geometry_margins(assumptions, tank, speed) for speed in (7.0, 8.5, 10.0)}
    for speed, clearance, gap, fin in ((7.0, 0.0161, 0.69, 0.035), (8.5, 0.0167, 0.82, 0.005),
                                       (10.0, 0.0171, 0.90, -0.011)):
        assert own[speed].shoulder_clearance == pytest.approx(clearance, abs=1e-3)
        assert own[speed].gap_ratio == pytest.approx(gap, abs=0.01)
        assert own[speed].fin_tip_immersion_level == pytest.approx(fin, abs=1e-3)
        assert own[speed].fin_tip_immersion_centred < 0.0


def test_mass_is_the_section5_density_times_the_model_body(rig_data):
    """rig_assumptions.toml: mass = 1322 kg/m^3 (section 5) x the body volume in the model's shape (0.5 %)."""
    assumptions, _ = rig_data
    assert SECTION5_DENSITY == pytest.approx(1322.0, abs=0.5)
    assert assumptions.mass == pytest.approx(SECTION5_DENSITY * rig_geometry.model_volume(assumptions), rel=5e-3)


def test_model_volume_is_the_vehicle_modules_volume(rig_data):
    """The same body the simulation moves: supercav_fmu.vehicle.Vehicle.volume (1e-12)."""
    from supercav_fmu.vehicle import Vehicle

    assumptions, _ = rig_data
    vehicle = Vehicle().with_changes(length=assumptions.model_length, body_diameter=assumptions.body_diameter,
                                     x_cg=assumptions.mass_centre_station, cylinder_start=rig_geometry.cylinder_start(assumptions.model_length))
    expected = vehicle.volume(0.5 * assumptions.cavitator_base_diameter)
    assert rig_geometry.model_volume(assumptions) == pytest.approx(expected, rel=1e-12)


def test_the_sizing_uses_the_models_own_sigma(margins):
    """The model's twin-vortex sigma0 at Q_in = 6.8 l/s for the 40 deg cone (docs/rig-runs.md:
    0.0244 / 0.0206 / 0.0179 at 7 / 8.5 / 10 m/s with k_tv 0.0971; 0.0225 / 0.0190 / 0.0166 since the consistent fit
    of section 26; 2 %), below [P] section 2's 0.03-0.04: the reason the rig is no longer sized on eq. (4) at
    sigma = 0.035."""
    for speed, sigma in ((7.0, 0.0225), (8.5, 0.0190), (10.0, 0.0166)):
        assert margins[speed].sigma0 == pytest.approx(sigma, rel=0.02)


def test_forebody_shoulder_is_inside_the_cavity(margins):
    """rig_assumptions.toml body_diameter: 6 mm clearance at the shoulder (8.5 m/s), > 0 at every map speed
    (6.7 mm since the consistent twin-vortex fit of docs/rig-runs.md section 26; 6.4 mm before)."""
    assert margins[8.5].shoulder_clearance == pytest.approx(0.0067, abs=1e-3)
    assert all(m.shoulder_clearance > 0.0 for m in margins.values())


def test_tail_gap_is_of_the_section5_order(margins):
    """Delta' at the transom between the section 5 vehicle's 0.28 and twice it (the old rig: 3.4);
    rig_assumptions.toml quotes 0.46 at 8.5 m/s as sized (k_tv 0.0971), 0.51 since the consistent twin-vortex fit
    (docs/rig-runs.md section 26; 0.01)."""
    assert margins[8.5].gap_ratio == pytest.approx(0.51, abs=0.01)
    for m in margins.values():
        assert SECTION5_GAP_RATIO < m.gap_ratio < 2.0 * SECTION5_GAP_RATIO + 0.05


def test_fins_pierce_the_wall_at_the_level_start_and_are_dry_on_the_axis(margins):
    """rig_assumptions.toml fin_span, as sized (k_tv 0.0971): tips 16 mm beyond the wall at psi = 0, 8.5 m/s; 45 mm
    at 7 m/s; just reaching it at 10 m/s; inside the cavity at the tail-centred pitch. Since the consistent twin-vortex
    fit (docs/rig-runs.md section 26): 12.7 / 41.4 mm, and at 10 m/s the tips stop 2.1 mm short of the wall (2 mm)."""
    assert margins[8.5].fin_tip_immersion_level == pytest.approx(0.0127, abs=2e-3)
    assert margins[7.0].fin_tip_immersion_level == pytest.approx(0.0414, abs=2e-3)
    assert margins[10.0].fin_tip_immersion_level == pytest.approx(-0.0021, abs=2e-3)
    assert all(m.fin_tip_immersion_centred < 0.0 for m in margins.values())


def test_tail_centred_pitch_and_wall_band(margins):
    """The cavity rises by buoyancy (eq. 10) at the tail: centre 66 mm above the cavitator at 8.5 m/s
    (3 mm), the tail centred at -3.2 deg (0.1 deg), the tail crosses the gap within 2.7 deg as sized (k_tv 0.0971),
    2.9 deg since the consistent twin-vortex fit's larger cavity (docs/rig-runs.md section 26; 0.1 deg)."""
    m = margins[8.5]
    assert m.tail_centre_height == pytest.approx(0.0665, abs=3e-3)
    assert math.degrees(m.centred_pitch) == pytest.approx(-3.2, abs=0.1)
    assert math.degrees(m.wall_band) == pytest.approx(2.94, abs=0.1)


def test_tank_cavity_rejects_a_bad_speed(rig_data):
    assumptions, tank = rig_data
    with pytest.raises(ParameterError, match=r"towing_speed = -1"):
        rig_geometry.tank_cavity(assumptions, tank, -1.0)


def test_disturbance_amplification_and_the_steady_check():
    """Synthetic starts 0.1 deg either side of a trim at -1 deg: decaying (steady) or growing (not)."""
    t = np.arange(0.0, 1.0 + 1e-9, 0.01)

    def frame(offset, rate, contact):
        return pd.DataFrame({"time_s": t, "pitch_deg": -1.0 + offset * np.exp(rate * t) * np.cos(20.0 * t),
                             "wall_contact": np.full(t.size, contact)})

    decaying = frame(0.1, -3.0, rg.LOWER_WALL)
    late = t >= rig.SETTLE_TIME
    expected = np.max(np.exp(-3.0 * t[late]) * np.abs(np.cos(20.0 * t[late])))  # the 0.1 deg offset cancels
    assert rig.disturbance_amplification(decaying, -1.0, 0.1) == pytest.approx(expected, rel=1e-12)
    assert rig.disturbance_amplification(frame(0.1, 3.0, rg.LOWER_WALL), -1.0, 0.1) > 4.0
    assert math.isnan(rig.disturbance_amplification(decaying, -1.0, 0.1, settle_time=2.0))

    def table_and_frames(rate):
        starts = (("lower-wall trim -0.1 deg", -0.1), ("lower-wall trim", 0.0), ("lower-wall trim +0.1 deg", 0.1))
        rows, frames = [], {}
        for label, offset in starts:
            run = frame(offset, rate, rg.LOWER_WALL)
            diag = rg.classify_run(run, settle_time=rig.SETTLE_TIME)
            row = dict.fromkeys(rig.RIG_MAP_COLUMNS, math.nan)
            row.update(start_pitch_deg=-1.0 + offset, towing_speed_m_s=10.0, cone_angle_deg=40.0, regime=diag.regime,
                       error="", rotary_angle_deg=14.0, start_data=label, trim_pitch_deg=-1.0)
            rows.append(row)
            frames[rig.row_key(row)] = run
        return pd.DataFrame(rows, columns=rig.RIG_MAP_COLUMNS), frames

    check = rig.steady_check(*table_and_frames(-3.0), rg.LOWER_WALL_PLANING)
    assert (check.id, check.value, check.status) == ("tank/regime/lower_wall_planing/steady", 1.0, "pass")
    growing = rig.steady_check(*table_and_frames(1.5), rg.LOWER_WALL_PLANING)  # still within the 1 deg range
    assert growing.status == "fail" and growing.note.startswith("[not reproduced]")
    assert "neighbours both lower_wall_planing" in growing.note  # the classifier alone calls it steady
    absent = rig.steady_check(*table_and_frames(-3.0), rg.UPPER_WALL_PLANING)
    assert absent.status == "fail" and "no upper-wall trim" in absent.note
    # the report's basis column: a prediction, passed or not (no rig parameter is fitted on a regime); the
    # not-reproduced notes read "—" there (new-user review, 2026-12-12)
    from validation import report
    assert [report.basis_label(c.note) for c in (check, growing, absent)] == ["predicted"] * 3


def test_time_series_figure_labels_a_trim_start_as_not_evidence():
    """validation.figures_rig.representative_cases: a lower-wall verdict that comes only from a start on the
    model's own trim is shown, but labelled as not evidence (rig.regime_evidence excludes it); a grid
    start classified upper-wall planing is shown as evidence; a regime with no case is 'NOT FOUND'."""
    import pandas as pd

    from validation import figures_rig, regimes as rg_

    rows = [
        dict(start_pitch_deg=-3.4, towing_speed_m_s=7.0, cone_angle_deg=40.0, rotary_angle_deg=7.5,
             regime=rg_.LOWER_WALL_PLANING, start_data="lower-wall trim", error="", wall_alternations=0,
             lower_fraction=1.0, upper_fraction=0.0, free_fraction=0.0, pitch_range_deg=0.0),
        dict(start_pitch_deg=-6.0, towing_speed_m_s=7.0, cone_angle_deg=40.0, rotary_angle_deg=0.0,
             regime=rg_.UPPER_WALL_PLANING, start_data=rig.GRID_START, error="", wall_alternations=0,
             lower_fraction=0.0, upper_fraction=0.9, free_fraction=0.1, pitch_range_deg=0.5),
        dict(start_pitch_deg=2.0, towing_speed_m_s=8.5, cone_angle_deg=40.0, rotary_angle_deg=14.0,
             regime=rg_.UNDETERMINED, start_data=rig.GRID_START, error="", wall_alternations=2,
             lower_fraction=0.3, upper_fraction=0.1, free_fraction=0.6, pitch_range_deg=6.5),
    ]
    table = pd.DataFrame(rows)
    frames = {rig.row_key(row): None for _, row in table.iterrows()}
    chosen = figures_rig.representative_cases(table, frames)
    assert "not evidence" in chosen[rg_.LOWER_WALL_PLANING][1]
    assert chosen[rg_.UPPER_WALL_PLANING][1] == "upper wall planing (classified)"
    assert chosen[rg_.RICOCHET][1].startswith("NOT FOUND")


def test_forebody_wetted_share_reads_the_settled_window_and_the_regime_note_names_it():
    # Reference: rig.forebody_wetted_share = mean of the FMU output forebody_wetted over t >= SETTLE_TIME (0.5 s);
    # a frame wetted from 0.7 s of a 0..1 s run at 0.1 s samples: 4 of the 6 settled samples, 2/3.
    t = np.round(np.arange(0.0, 1.0001, 0.1), 10)
    frame = pd.DataFrame({"time_s": t, "forebody_wetted": t >= 0.7})
    assert rig.forebody_wetted_share(frame) == pytest.approx(4.0 / 6.0)
    assert math.isnan(rig.forebody_wetted_share(None))
    assert math.isnan(rig.forebody_wetted_share(frame[frame["time_s"] < 0.4]))
    found = pd.DataFrame({"forebody_wetted_share": [1.0, 0.5, 0.0]})
    text = rig.domain_text(found)
    assert "wetted in 2 of these 3 runs" in text and "median 50%" in text
    assert "stays dry" in rig.domain_text(pd.DataFrame({"forebody_wetted_share": [0.0, 0.0]}))
    assert rig.domain_text(pd.DataFrame({"x": [1.0]})) == ""


def test_the_domain_check_asks_for_one_run_of_the_regime_with_a_dry_frustum(monkeypatch):
    # Reference: rig.domain_check (docs/rig-runs.md section 18): value 1 when a run showing the regime has
    # forebody_wetted_share 0, else 0 and a [not reproduced] note; None without such runs. Exact.
    found = pd.DataFrame({"forebody_wetted_share": [1.0, 1.0]})
    monkeypatch.setattr(rig, "regime_evidence", lambda table, regime, frames=None: found)
    check = rig.domain_check(pd.DataFrame(), rg.UPPER_WALL_PLANING)
    assert check.id == "tank/regime/upper_wall_planing/in_planing_domain"
    assert check.status == "fail" and check.note.startswith("[not reproduced]") and "0 of the 2 runs" in check.note
    found.loc[1, "forebody_wetted_share"] = 0.0
    check = rig.domain_check(pd.DataFrame(), rg.UPPER_WALL_PLANING)
    assert check.status == "pass" and check.value == 1.0 and "1 of the 2 runs counted as evidence" in check.note
    # with the map: the runs classified so but not counted as evidence are counted too (a review, 2026-12-13)
    table = pd.DataFrame({"regime": [rg.UPPER_WALL_PLANING] * 3, "forebody_wetted_share": [1.0, 0.0, 0.5]})
    assert "of all 3 runs classified upper_wall_planing, 1 dry" in rig.domain_check(table, rg.UPPER_WALL_PLANING).note
    monkeypatch.setattr(rig, "regime_evidence", lambda table, regime, frames=None: found.iloc[0:0])
    assert rig.domain_check(pd.DataFrame(), rg.UPPER_WALL_PLANING) is None
    unknown = pd.DataFrame({"forebody_wetted_share": [math.nan, math.nan]})  # no run reached the window
    monkeypatch.setattr(rig, "regime_evidence", lambda table, regime, frames=None: unknown)
    assert rig.domain_check(pd.DataFrame(), rg.UPPER_WALL_PLANING) is None


def _synthetic_trim_map(run_of_offset):
    """A map table and its frames for a lower-wall trim at psi* = -1 deg (+14 deg adapter, 8.5 m/s, 40 deg) and its
    neighbours 0.1 deg either side; ``run_of_offset(offset)`` gives each start's run frame."""
    rows, frames = [], {}
    for label, offset in (("lower-wall trim -0.1 deg", -0.1), ("lower-wall trim", 0.0), ("lower-wall trim +0.1 deg", 0.1)):
        run = run_of_offset(offset)
        row = dict.fromkeys(rig.RIG_MAP_COLUMNS, math.nan)
        row.update(start_pitch_deg=-1.0 + offset, towing_speed_m_s=8.5, cone_angle_deg=40.0,
                   regime=rg.classify_run(run, settle_time=rig.SETTLE_TIME).regime, error="", rotary_angle_deg=14.0,
                   start_data=label, trim_pitch_deg=-1.0)
        rows.append(row)
        frames[rig.row_key(row)] = run
    return pd.DataFrame(rows, columns=rig.RIG_MAP_COLUMNS), frames


def test_steady_check_needs_the_continued_runs_to_hold():
    """A trim whose neighbours decay over the map's 1 s window but grow, or are stopped by the model, when continued
    to rig.STEADY_CONTINUATION is not steady (audit of 2026-12-13: every neighbour that passed at 1 s was stopped by
    the model at 2.3-2.8 s); continued runs that keep decaying still pass."""
    t1 = np.arange(0.0, 1.0 + 1e-9, 0.01)
    t3 = np.arange(0.0, rig.STEADY_CONTINUATION + 1e-9, 0.01)

    def frame(t, offset, rate):
        growth = np.exp(-3.0 * np.minimum(t, 1.0) + rate * np.maximum(t - 1.0, 0.0))
        return pd.DataFrame({"time_s": t, "pitch_deg": -1.0 + offset * growth * np.cos(20.0 * t),
                             "wall_contact": np.full(t.size, rg.LOWER_WALL)})

    table, frames = _synthetic_trim_map(lambda offset: frame(t1, offset, 0.0))
    neighbours = rig.steady_neighbours(table, frames, rg.LOWER_WALL_PLANING)
    assert sorted(case.start_data for case in neighbours) == ["lower-wall trim +0.1 deg", "lower-wall trim -0.1 deg"]
    assert rig.steady_check(table, frames, rg.LOWER_WALL_PLANING).status == "pass"  # the map's window alone

    def continued(rate, stop=""):
        runs = {}
        for case in neighbours:
            run = frame(t3, case.start_pitch_deg + 1.0, rate)
            run.attrs["stop_reason"] = stop
            runs[case.key] = run
        return runs

    holding = rig.steady_check(table, frames, rg.LOWER_WALL_PLANING, continued(-3.0))
    assert holding.status == "pass" and "continued to 3 s: amplification" in holding.note
    growing = rig.steady_check(table, frames, rg.LOWER_WALL_PLANING, continued(4.0))
    assert growing.status == "fail" and growing.note.startswith("[not reproduced]")
    stopped = rig.steady_check(table, frames, rg.LOWER_WALL_PLANING, continued(-3.0, "SimulationStop: the transom"))
    assert stopped.status == "fail" and "stopped by the model at 3.00 s" in stopped.note
    assert rig.steady_check(table, frames, rg.LOWER_WALL_PLANING, {}).status == "fail"  # not continued: no pass


def test_steady_check_fails_when_either_neighbour_was_not_continued_or_stopped_at_once():
    """rig.steady_check(..., continued): a neighbour without a continued run (NaN) fails the trim whichever of the two
    it is, and a continued run the model stopped at its start without a row (run_in_process's empty frame) is a stop
    (inf), not 'not continued'. Until this review the worst of (0.19, NaN) was 0.19 (max keeps NaN only in first
    place): the trim passed on one continued neighbour."""
    t1 = np.arange(0.0, 1.0 + 1e-9, 0.01)
    t3 = np.arange(0.0, rig.STEADY_CONTINUATION + 1e-9, 0.01)

    def frame(t, offset):
        return pd.DataFrame({"time_s": t, "pitch_deg": -1.0 + offset * np.exp(-3.0 * t) * np.cos(20.0 * t),
                             "wall_contact": np.full(t.size, rg.LOWER_WALL)})

    table, frames = _synthetic_trim_map(lambda offset: frame(t1, offset))
    first, second = rig.steady_neighbours(table, frames, rg.LOWER_WALL_PLANING)
    both = {first.key: frame(t3, -0.1), second.key: frame(t3, 0.1)}
    assert rig.steady_check(table, frames, rg.LOWER_WALL_PLANING, both).status == "pass"
    for missing in (first.key, second.key):
        one = {key: run for key, run in both.items() if key != missing}
        check = rig.steady_check(table, frames, rg.LOWER_WALL_PLANING, one)
        assert check.status == "fail" and "amplification nan" in check.note and "not continued" in check.note
    stopped_at_once = frame(t3, 0.1).iloc[0:0]
    stopped_at_once.attrs["stop_reason"] = "SimulationStop: model range at the start"
    check = rig.steady_check(table, frames, rg.LOWER_WALL_PLANING, {**both, second.key: stopped_at_once})
    assert check.status == "fail" and "stopped by the model at 0.00 s" in check.note


def test_a_dry_frustum_on_the_default_rig_is_a_calibrated_result(monkeypatch):
    """docs/rig-runs.md sections 20-21: the default rig was chosen so that its trims keep the nose frustum dry, so a
    pass of tank/regime/<regime>/in_planing_domain on it is tagged calibrated (rig.CHOSEN_IN_DOMAIN; an audit of
    2026-12-13 found it tagged predicted); on another rig predicted; a failure stays [not reproduced] either way."""
    found = pd.DataFrame({"forebody_wetted_share": [0.0, 1.0]})
    monkeypatch.setattr(rig, "regime_evidence", lambda table, regime, frames=None: found)
    chosen = rig.domain_check(pd.DataFrame(), rg.LOWER_WALL_PLANING, rig_chosen_in_domain=True)
    assert chosen.status == "pass" and basis_label(chosen.note) == "calibrated"
    assert rig.CHOSEN_IN_DOMAIN in chosen.note
    other = rig.domain_check(pd.DataFrame(), rg.LOWER_WALL_PLANING)
    assert other.status == "pass" and basis_label(other.note) == "predicted"
    found.loc[0, "forebody_wetted_share"] = 0.5
    wet = rig.domain_check(pd.DataFrame(), rg.LOWER_WALL_PLANING, rig_chosen_in_domain=True)
    assert wet.status == "fail" and wet.note.startswith("[not reproduced]")



def test_a_regime_found_on_the_default_rig_is_calibrated():
    """[P] section 10: three regimes recorded 'in dependence on the starting data'; reference 1 (some case of the map
    shows the regime), tolerance 0. The default rig's summary (rig.assumptions_summary) says its length, fins and
    cone were 'picked from a hand sweep while looking at which regimes appeared ...: the regimes found are not an
    independent prediction'; by the project's rule (a model choice made on this very reference) a pass on that rig
    is tagged [calibrated] (an audit of 2026-12-13 found it tagged predicted). Synthetic map rows."""
    note = rig.assumptions_summary(load_rig_assumptions(), load_tank_test())  # the default rig's own summary
    check = rig.regime_check(_table([rg.NO_CONTACT, rg.LOWER_WALL_PLANING]), rg.LOWER_WALL_PLANING, note)
    assert check.status == "pass" and basis_label(check.note) == "calibrated"


def test_a_regime_found_on_another_rig_stays_predicted():
    """A rig without the default's sentence (a user's file, the repository's variant) keeps [predicted]
    (rig.regime_check)."""
    for note in ("user-supplied rig (x.toml)",
                 rig.assumptions_summary(load_rig_assumptions(TANK_DATA_DIR / "rig_assumptions_balanced_120mm.toml"),
                                         load_tank_test())):
        check = rig.regime_check(_table([rg.NO_CONTACT, rg.LOWER_WALL_PLANING]), rg.LOWER_WALL_PLANING, note)
        assert check.status == "pass" and basis_label(check.note) == "predicted"
