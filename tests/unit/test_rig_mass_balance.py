"""validation.rig_mass_balance: the rig with its mass centre moved aft of the pivot (docs/rig-runs.md section 14).

Unit tests of the harness (no paper number): the variant rig's mass centre and inertia (parallel axes),
the gravity moment, that nothing else of the rig changes, the window verdicts and the report note built
as documented, bad input named.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from supercav_fmu.checks import ParameterError
from supercav_fmu.constants import GRAVITY
from validation import regimes as rg
from validation import rig, rig_mass_balance
from validation.tank_data import load_rig_assumptions, load_tank_test

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = pytest.mark.earlier_rig


def test_offset_rig_moves_the_mass_centre_and_adds_m_d_squared():
    """Parallel axes: I_pivot = I_cg + m d^2, with the assumed I_cg = 1.33 kg m^2 (the earlier default rig,
    tank_data/rig_assumptions_balanced_120mm.toml, pivot at the mass centre) and m = 15.4 kg; d = 0.2 m: 1.33 + 15.4 x 0.04 = 1.946 kg m^2 (exact arithmetic)."""
    assumed = load_rig_assumptions()
    variant = rig_mass_balance.offset_rig(assumed, 0.2)
    assert variant.mass_centre_station == pytest.approx(assumed.pivot_station + 0.2, abs=1e-15)
    assert variant.pitch_inertia_about_pivot == pytest.approx(1.33 + 15.4 * 0.2 ** 2, rel=1e-12)
    assert variant.pivot_station == assumed.pivot_station and variant.mass == assumed.mass


def test_only_the_mass_distribution_changes_in_the_run_parameters():
    """The interface takes the inertia about the mass centre (inertia_y) and the pivot separately: the variant
    changes x_cg alone; offset 0 gives the report's parameters exactly."""
    assumed, tank = load_rig_assumptions(), load_tank_test()
    base = rig.rig_parameters(assumed, tank, start_pitch_deg=0.0, towing_speed=8.5)
    same = rig.rig_parameters(rig_mass_balance.offset_rig(assumed, 0.0), tank, start_pitch_deg=0.0, towing_speed=8.5)
    assert same == base
    moved = rig.rig_parameters(rig_mass_balance.offset_rig(assumed, 0.1), tank, start_pitch_deg=0.0, towing_speed=8.5)
    changed = {name for name in base if moved[name] != base[name]}
    assert changed == {"x_cg"}, changed
    assert moved["inertia_y"] == pytest.approx(base["inertia_y"], rel=1e-12)
    assert moved["x_cg"] == pytest.approx(base["pivot_station"] + 0.1, abs=1e-15)


def test_gravity_moment_is_m_g_d():
    assumed = load_rig_assumptions()
    assert rig_mass_balance.gravity_moment(assumed, 0.2) == pytest.approx(15.4 * GRAVITY * 0.2, rel=1e-12)
    assert rig_mass_balance.gravity_moment(assumed, 0.0) == 0.0


@pytest.mark.parametrize("offset", [0.61, -0.61, float("nan")])
def test_a_mass_centre_off_the_body_is_refused(offset):
    """The 1.2 m model with its pivot at 0.6 m: the mass centre must stay on the body, offset in [-0.6, 0.6] m."""
    with pytest.raises(ParameterError, match=r"rig_mass_balance\.offset_rig: offset = .* (is outside the |is not "
                                             r"finite \()valid range \[-0\.6, 0\.6\] m"):
        rig_mass_balance.offset_rig(load_rig_assumptions(), offset)


def test_grid_cases_are_the_report_grid_at_the_assumed_cone():
    """6 start pitches x 3 speeds (rig_assumptions.toml [regime_map]) at each of the 5 adapters (tank_test.toml)."""
    cases = rig_mass_balance.grid_cases()
    assert len(cases) == 90 and {case.cone_angle_deg for case in cases} == {40.0}
    assert {case.rotary_angle_deg for case in cases} == {-14.0, -7.5, 0.0, 7.5, 14.0}
    assumed = rig_mass_balance.grid_cases(all_adapters=False)
    assert len(assumed) == 18 and {case.rotary_angle_deg for case in assumed} == {0.0}


def test_for_report_takes_the_balanced_rig_from_the_map_and_runs_the_others(monkeypatch):
    """Offset 0 comes from the part's own map (no run); the other offsets of OFFSETS_M through ``run``; a map
    without the grid starts is refused."""
    cases = rig_mass_balance.grid_cases()
    table = pd.DataFrame([{"start_pitch_deg": c.start_pitch_deg, "towing_speed_m_s": c.speed,
                           "cone_angle_deg": c.cone_angle_deg, "rotary_angle_deg": c.rotary_angle_deg,
                           "regime": rg.UPPER_WALL_PLANING, "lower_fraction": 0.0, "upper_fraction": 1.0,
                           "pitch_range_deg": 0.1, "mean_pitch_deg": -7.0, "error": ""} for c in cases])
    calls = []

    def fake_balance_table(offsets, cases_, run, progress=None):
        calls.append((tuple(offsets), len(cases_), run))
        return pd.DataFrame(columns=rig_mass_balance.COLUMNS)

    monkeypatch.setattr(rig_mass_balance, "balance_table", fake_balance_table)
    rows = rig_mass_balance.for_report(table, {}, run="the fmu")
    assert calls == [(tuple(o for o in rig_mass_balance.OFFSETS_M if o != 0.0), 90, "the fmu")]
    assert len(rows) == 90 and set(rows["mass_centre_offset_m"]) == {0.0}
    assert set(rows["regime"]) == {rg.UPPER_WALL_PLANING}
    with pytest.raises(ParameterError, match=r"for_report: the map lacks the grid starts .* \(18 of 90\)"):
        rig_mass_balance.for_report(table[table["rotary_angle_deg"] != 0.0], {}, run="the fmu")


def _frame(contact):
    t = np.arange(0.0, 0.01 * len(contact) - 1e-9, 0.01)
    return pd.DataFrame({"time_s": t, "pitch_deg": np.full(t.size, -1.0), "wall_contact": contact})


def test_window_verdicts_classify_each_half_second():
    """Three full 0.5 s windows (1.5 s at 0.01 s): on the lower wall, then free, then on the lower wall; the
    trailing 0.05 s is an incomplete window and is dropped."""
    contact = [1] * 50 + [0] * 50 + [1] * 50 + [1] * 5
    verdicts = rig_mass_balance.window_verdicts(_frame(contact))
    assert verdicts == [rg.LOWER_WALL_PLANING, rg.NO_CONTACT, rg.LOWER_WALL_PLANING]
    with pytest.raises(ParameterError, match=r"window_verdicts: width = 0\.0 is outside the valid range \[0\.05, 10\] s"):
        rig_mass_balance.window_verdicts(_frame(contact), width=0.0)


def test_counts_and_note():
    table = pd.DataFrame({"mass_centre_offset_m": [0.0, 0.0, 0.2, 0.2],
                          "gravity_moment_N_m": [0.0, 0.0, 30.2148, 30.2148],
                          "rotary_angle_deg": [-7.5, 0.0, 7.5, 14.0],
                          "regime": [rg.UPPER_WALL_PLANING, rg.UNDETERMINED, rg.LOWER_WALL_PLANING,
                                     rg.LOWER_WALL_PLANING]})
    counts = rig_mass_balance.regime_counts(table)
    assert counts.loc[rg.LOWER_WALL_PLANING, 0.2] == 2 and counts.loc[rg.LOWER_WALL_PLANING, 0.0] == 0
    assert counts.loc[rg.UPPER_WALL_PLANING, 0.0] == 1
    note = rig_mass_balance.report_note(table)
    assert ("0 m (0 N m): lower 0, upper 1 (delta_z -7.5 deg) of 2; 0.2 m (30 N m): lower 2 (delta_z +7.5, +14 deg), "
            "upper 0 of 2") in note
    assert note.startswith("Sensitivity, the other offsets not adopted")
    assert rig_mass_balance.report_note(table.iloc[0:0]) == ""


def test_command_line_refuses_an_offset_off_the_body(capsys):
    with pytest.raises(SystemExit) as exit_:
        rig_mass_balance.main(["--offsets", "0.9"])
    assert exit_.value.code == 2
    assert "offset = 0.9 is outside the valid range" in capsys.readouterr().err


@pytest.mark.parametrize("inertia, expected", [("mass-centre", 1.33 + 15.4 * 0.2 ** 2), ("pivot", 1.33)])
def test_the_model_swings_with_the_pivot_inertia_the_variant_says(inertia, expected):
    """What reaches the model: VehicleDynamics.pivot_derivative uses I_P = I_zz + m |d|^2 (parallel axes) with the
    interface's inertia_y about the mass centre and the pivot 0.2 m ahead of it; that I_P is the variant's."""
    from supercav_fmu.simulation import Simulation

    assumed, tank = load_rig_assumptions(), load_tank_test()
    variant = rig_mass_balance.offset_rig(assumed, 0.2, inertia)
    simulation = Simulation.from_parameters(rig.rig_parameters(variant, tank, start_pitch_deg=0.0, towing_speed=8.5))
    simulation.set_inputs(rig.rig_inputs(variant, tank))
    simulation.initialize()
    dynamics = simulation.dynamics
    pivot_inertia = dynamics.inertia[2, 2] + dynamics.vehicle.mass * float(simulation.pivot_body @ simulation.pivot_body)
    assert pivot_inertia == pytest.approx(expected, rel=1e-12)
    assert abs(simulation.pivot_body[0]) == pytest.approx(0.2, abs=1e-15)


def test_a_kept_pivot_inertia_below_m_d_squared_is_refused():
    """I_P = 1.33 kg m^2 kept with d = 0.3 m: m d^2 = 1.386 > 1.33, no positive inertia about the mass centre."""
    with pytest.raises(ParameterError, match=r"pitch_inertia_about_pivot = 1\.33 kg m\^2 is outside the valid range"):
        rig_mass_balance.offset_rig(load_rig_assumptions(), 0.3, "pivot")
    with pytest.raises(ParameterError, match=r"inertia = 'cg' is not one of \['mass-centre', 'pivot'\]"):
        rig_mass_balance.offset_rig(load_rig_assumptions(), 0.1, "cg")
