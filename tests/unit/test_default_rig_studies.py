"""The rig studies on the default rig (tank_data/rig_assumptions.toml since 2026-12-13, its mass centre 0.05 m aft of
its pivot; docs/rig-runs.md section 21): what changed with the rig, not a measurement of either rig.

* the mass-balance sensitivity takes the assumed rig's own offset from the map and runs the others
  (``rig_mass_balance.for_report``), and its note marks it;
* the 3 s persistence runs take the lower-wall trim neighbours when the rig has no upper-wall trim
  (``rig.persistence_cases``);
* the scan of section 15 keeps the rig's offset (``rig_scan.scan_rig``: its plain case is the assumed rig).
"""

from __future__ import annotations

import pandas as pd
import pytest

from validation import regimes as rg
from validation import rig, rig_mass_balance, rig_scan
from validation.tank_data import load_rig_assumptions


def _map_rows(cases, regime):
    return pd.DataFrame([{"start_pitch_deg": c.start_pitch_deg, "towing_speed_m_s": c.speed,
                          "cone_angle_deg": c.cone_angle_deg, "rotary_angle_deg": c.rotary_angle_deg,
                          "regime": regime, "lower_fraction": 1.0, "upper_fraction": 0.0,
                          "pitch_range_deg": 0.1, "mean_pitch_deg": -1.0, "error": ""} for c in cases])


def test_the_mass_balance_takes_the_rigs_own_offset_from_the_map(monkeypatch):
    """Reference: rig_assumptions.toml, mass centre 0.60 m, pivot 0.55 m (own offset 0.05 m, one of OFFSETS_M), pivot
    inertia 0.969 kg m^2: its rows from the map at 0.05 m with that inertia; offsets 0, 0.1, 0.2 m run."""
    assumed = load_rig_assumptions()
    assert rig_mass_balance.own_offset(assumed) == pytest.approx(0.05, abs=1e-12)
    cases = rig_mass_balance.grid_cases()
    calls = []

    def fake_balance_table(offsets, cases_, run, progress=None):
        calls.append(tuple(offsets))
        return pd.DataFrame([{"mass_centre_offset_m": offset, "regime": rg.UNDETERMINED} for offset in offsets],
                            columns=rig_mass_balance.COLUMNS)

    monkeypatch.setattr(rig_mass_balance, "balance_table", fake_balance_table)
    rows = rig_mass_balance.for_report(_map_rows(cases, rg.LOWER_WALL_PLANING), {}, run="the fmu")
    assert calls == [(0.0, 0.1, 0.2)]
    assert list(rows["mass_centre_offset_m"]) == sorted(rows["mass_centre_offset_m"])
    own = rows[rows["mass_centre_offset_m"] == 0.05]
    assert len(own) == 90 and set(own["regime"]) == {rg.LOWER_WALL_PLANING}
    assert set(own["pivot_inertia_kg_m2"]) == {assumed.pitch_inertia_about_pivot}
    note = rig_mass_balance.report_note(own, rig_mass_balance.own_offset(assumed))
    assert "0.05 m, the assumed rig (5 N m): lower 90" in note


def test_the_persistence_runs_fall_back_to_the_lower_wall_trim():
    """A map with lower-wall trim starts only (the default rig at delta_z = 0): the lower wall's neighbours at the
    speed and adapter asked for; with an upper-wall trim there, the upper wall's; with none, no case."""
    lower = [rig.MapCase(-1.3 + d, 8.5, 40.0, 0.0, f"lower-wall trim {d:+.1f} deg", -1.3) for d in (-0.1, 0.1)]
    other = [rig.MapCase(0.1, 10.0, 40.0, 0.0, "lower-wall trim", 0.1), rig.MapCase(0.0, 8.5, 40.0, 0.0)]
    assert rig.persistence_cases(lower + other, 0.0, 8.5) == ("lower", lower)
    upper = [rig.MapCase(-7.0, 8.5, 40.0, 0.0, "upper-wall trim -0.1 deg", -6.9)]
    assert rig.persistence_cases(lower + upper, 0.0, 8.5) == ("upper", upper)
    assert rig.persistence_cases(other, 0.0, 8.5) == ("upper", [])


def test_the_scan_keeps_the_rigs_mass_centre_offset():
    """rig_scan.scan_rig: the plain case is the assumed rig itself (it put the mass centre on the pivot before, 0.55
    instead of 0.60 m); a moved pivot carries the mass centre 0.05 m behind it; a shorter model adds m d^2."""
    assumed = load_rig_assumptions()
    assert rig_scan.scan_rig(rig_scan.ScanCase("adapters x speeds", 2.0, 8.5)) == assumed
    moved = rig_scan.scan_rig(rig_scan.ScanCase("pivot x inertia", 2.0, 8.5, pivot_station=0.3,
                                                inertia_about_mass_centre=0.4))
    assert (moved.pivot_station, moved.pitch_inertia_about_pivot) == (0.3, 0.4)
    assert moved.mass_centre_station == pytest.approx(0.35, abs=1e-12)
    shorter = rig_scan.scan_rig(rig_scan.ScanCase("model size", 0.0, 10.0, pivot_station=0.45, model_length=0.9,
                                                  body_diameter=0.10, fin_span=0.042))
    assert shorter.pitch_inertia_about_pivot == pytest.approx((0.06 * 0.9 ** 2 + 0.05 ** 2) * shorter.mass, rel=1e-12)


def test_the_ricochet_note_counts_the_stops_by_reason():
    """rig.stop_text (the ricochet check's note): the map's stopped runs by reason, from its error column (the note
    said "tail out of the cavity" for every stop; on the default rig one of the 24 is a fin law's sigma range)."""
    stop = "RigRunStopped: ... SimulationStop: "
    table = pd.DataFrame({"error": ["", stop + "the transom is 0.105 m into the cavity wall",
                                    stop + "the transom is 0.100 m into the cavity wall",
                                    stop + "Simulation.step at t = 0.98 s: fin_normal_force: sigma = 2.3 is outside "
                                           "the valid range [0, 1]"]})
    text = rig.stop_text(table)
    assert text.startswith("3 runs were stopped by the model (2 with the transom more than a body diameter into the "
                           "wall; 1 for another reason of the model's range (e.g. Simulation.step at t = 0.98 s: "
                           "fin_normal")
    assert rig.stop_text(table.iloc[:1]) == "no run was stopped by the model"


def test_the_long_runs_cover_every_tank_cone():
    """rig.long_run_cases: the assumed cone's 90 grid starts (6 pitches x 3 speeds x 5 adapters) and, at the assumed
    adapter, the other cones' 36 (6 x 3 x 60 and 120 deg), 126 in all."""
    from validation.tank_data import load_tank_test

    cases = rig.long_run_cases(rig.default_grid(load_rig_assumptions(), load_tank_test()))
    assert len(cases) == 126 and len({case.key for case in cases}) == 126
    others = [case for case in cases if case.cone_angle_deg != 40.0]
    assert {case.cone_angle_deg for case in others} == {60.0, 120.0}
    assert {case.rotary_angle_deg for case in others} == {0.0} and {case.speed for case in others} == {7.0, 8.5, 10.0}
