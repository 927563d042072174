"""validation.rig_pulsation: the p_c-held diagnostic of the rig (docs/rig-runs.md section 13).

Unit tests of the harness (no paper number): the treatments' parameters, the rows and the report
note built from the frames as documented, bad input named. The model option itself
(``cavity_pressure_mode``) is tested in tests/unit/test_dynamics.py.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pandas as pd
import pytest

from supercav_fmu.checks import ParameterError
from validation import regimes as rg
from validation import rig, rig_pulsation


def test_treatment_parameters_name_the_treatments():
    assert rig_pulsation.treatment_parameters(rig_pulsation.GAS_BALANCE) == {}
    assert rig_pulsation.treatment_parameters(rig_pulsation.HELD) == {"cavity_pressure_mode": 1}
    assert rig_pulsation.treatment_parameters(rig_pulsation.SIGMA_HELD) == {"cavity_pressure_mode": 2}
    with pytest.raises(ParameterError, match=r"treatment = 'frozen' is not one of \['gas balance', 'p_c held', "
                                             r"'sigma held'\]"):
        rig_pulsation.treatment_parameters("frozen")


def _frame(pitch, sigma):
    t = np.arange(0.0, 1.0 + 1e-9, 0.01)
    frame = pd.DataFrame({name: np.zeros(t.size) for name in rig.FRAME_COLUMNS})
    frame["time_s"], frame["pitch_deg"], frame["cavitation_number"] = t, pitch(t), sigma(t)
    frame["wall_contact"] = 1
    return frame


def test_rows_and_note_from_frames():
    """Amplification = max |psi - psi*| over t >= 0.5 s / start offset; sigma statistics over t >= 0.3 s;
    NaN amplification at the trim itself; the note counts the neighbours only."""
    trim = -1.0
    cases = [rig.MapCase(trim + 0.1, 8.5, 40.0, 7.5, "lower-wall trim +0.1 deg", trim),
             rig.MapCase(trim, 8.5, 40.0, 7.5, "lower-wall trim", trim)]
    frames = {cases[0].key: _frame(lambda t: trim + 0.1 + 0.2 * t, lambda t: 0.02 + 0.01 * (t >= 0.3) * np.sin(50 * t)),
              cases[1].key: _frame(lambda t: trim + 0 * t, lambda t: 0.02 + 0 * t)}
    table = pd.DataFrame({"regime": [rg.UNDETERMINED, rg.LOWER_WALL_PLANING], "lower_fraction": [1.0, 1.0],
                          "pitch_range_deg": [0.2, 0.0], "error": ["", ""]})
    rows = rig_pulsation.treatment_rows(cases, table, frames, rig_pulsation.GAS_BALANCE)
    assert list(rows.columns) == rig_pulsation.COLUMNS
    # max over t >= 0.5 of 0.1 + 0.2 t is 0.3 at t = 1: amplification 3
    assert rows.loc[0, "amplification"] == pytest.approx(3.0)
    assert math.isnan(rows.loc[1, "amplification"])
    assert rows.loc[0, "sigma_max"] == pytest.approx(0.03, abs=2e-4)
    assert rows.loc[0, "sigma_min"] == pytest.approx(0.01, abs=2e-4)
    note = rig_pulsation.diagnostic_note(rows)
    assert "the 1 trim neighbours" in note and "gas balance: 0 of 1 classified lower-wall planing" in note
    assert "amplification 3.00-3.00" in note and "Diagnostic, not the shipped model" in note
    assert rig_pulsation.diagnostic_note(rows.iloc[[1]]) == ""


def test_persistence_note_counts_departures_and_stops():
    """The report sentence on the runs continued past 1 s: departures (first |psi - psi*| > 1 deg), model
    stops (a stop reason) and the largest deviation after the 1 s window, per treatment."""
    rows = pd.DataFrame([
        {"gas": "gas balance", "left_trim_at_s": 1.28, "max_deviation_after_window_deg": 8.1, "ran_to_s": 2.66,
         "stop_reason": "SimulationStop: fin sigma"},
        {"gas": "gas balance", "left_trim_at_s": 1.30, "max_deviation_after_window_deg": 7.0, "ran_to_s": 3.0,
         "stop_reason": ""},
        {"gas": "p_c held", "left_trim_at_s": math.nan, "max_deviation_after_window_deg": 0.036, "ran_to_s": 3.0,
         "stop_reason": ""}])
    note = rig_pulsation.persistence_note(rows)
    assert ("gas balance: 2 of 2 left the trim by more than 1 deg (at 1.28-1.30 s), 1 stopped by the model at "
            "2.66-2.66 s, largest |psi - psi*| after 1 s 8.100 deg") in note
    assert "p_c held: 0 of 1 left the trim by more than 1 deg, largest |psi - psi*| after 1 s 0.036 deg" in note
    assert rig_pulsation.persistence_note(rows.iloc[0:0]) == ""
    # the cases continued are named (the map's start_data, adapter and speed; since 2026-12-13 they may be the
    # lower-wall trim's neighbours, rig.persistence_cases)
    named = rows.assign(start_data=["lower-wall trim -0.1 deg", "lower-wall trim +0.1 deg", "lower-wall trim -0.1 deg"],
                        rotary_angle_deg=0.0, towing_speed_m_s=8.5)
    assert ("(lower-wall trim -0.1 deg (delta_z +0 deg, 8.5 m/s), lower-wall trim +0.1 deg (delta_z +0 deg, 8.5 m/s) "
            "continued to 3 s") in rig_pulsation.persistence_note(named)


def test_a_run_that_stops_at_its_start_is_an_empty_frame_with_the_reason(monkeypatch):
    """rig.run_in_process: a SimulationStop from the start's outputs (a load law out of range at t = 0) gives
    an empty frame carrying the reason, and the case runner reports it as stopped at t = 0 s."""
    from supercav_fmu import simulation as simulation_module
    from supercav_fmu.simulation import SimulationStop
    from validation.tank_data import load_rig_assumptions, load_tank_test

    def stop(self):
        raise SimulationStop("model range", "fin sigma out of range at the start")

    monkeypatch.setattr(simulation_module.Simulation, "outputs", stop)
    assumptions, tank = load_rig_assumptions(), load_tank_test()
    frame = rig.run_in_process(rig.rig_parameters(assumptions, tank, start_pitch_deg=0.0, towing_speed=8.5),
                               rig.rig_inputs(assumptions, tank), duration=0.05)
    assert frame.empty and frame.attrs["stop_reason"] == "SimulationStop: fin sigma out of range at the start"
    with pytest.raises(rig.RigRunStopped, match=r"^stopped at t = 0\.00 s: SimulationStop: fin sigma"):
        rig.case_runner(rig.run_in_process, assumptions, tank, duration=0.05)(0.0, 8.5, 40.0)


def test_long_runs_pass_the_duration_and_treatment_and_classify_over_the_long_window():
    """validation.rig_pulsation.long_runs: each case run to 2 s under the gas balance and with p_c held (the
    run sees the duration and cavity_pressure_mode), classified over 0.5-2 s: a synthetic 2 Hz wall-to-wall
    swing (pitch 3 sin(2 pi 2 t) deg, upper wall above +1 deg, lower below -1 deg, 0.1 s contacts) is a
    ricochet at 2 Hz there, with 6 lower/upper changes."""
    seen = []

    def fake_run(parameters, inputs, duration, communication_step):
        seen.append((parameters.get("cavity_pressure_mode", 0), duration))
        t = np.arange(0.0, duration + 1e-9, communication_step)
        frame = pd.DataFrame({name: np.zeros(t.size) for name in rig.FRAME_COLUMNS})
        pitch = 3.0 * np.sin(2 * np.pi * 2.0 * t)
        frame["time_s"], frame["pitch_deg"] = t, pitch
        frame["wall_contact"] = np.where(pitch > 1.0, 2, np.where(pitch < -1.0, 1, 0)).astype(int)
        frame.attrs["stop_reason"] = ""
        return frame

    cases = [rig.MapCase(2.0, 10.0, 40.0, 0.0)]
    kept: dict = {}
    table = rig_pulsation.long_runs(cases, fake_run, frames=kept)
    assert seen == [(0, 2.0), (1, 2.0)]
    assert set(kept) == {(rig_pulsation.GAS_BALANCE, cases[0].key), (rig_pulsation.HELD, cases[0].key)}
    assert list(table["gas"]) == [rig_pulsation.GAS_BALANCE, rig_pulsation.HELD]
    assert set(table["regime"]) == {rg.RICOCHET}
    assert table["frequency_Hz"].to_numpy() == pytest.approx([2.0, 2.0], rel=0.02)
    note = rig_pulsation.long_run_note(table, 4.6)
    assert "the 1 grid starts of the assumed cone; run to 2 s and classified over 0.5-2 s" in note
    assert re.search(r"gas balance: lower-wall planing 0, upper-wall 0, ricochet 1 of 1 \(\d\.\d\d / \d\.\d\d Hz "
                     r"\(-5[67] %\) at psi0 \+2 deg, 10 m/s, delta_z \+0 deg\)", note), note
    assert rig_pulsation.long_run_note(table.iloc[0:0], 4.6) == ""
    # several cones (the report's starts since 2026-12-13, rig.long_run_cases): counted per cone, each ricochet names
    # its cone and, when wetted, its frustum share
    other = table.assign(cone_angle_deg=120.0, forebody_wetted_share=0.25)
    note = rig_pulsation.long_run_note(pd.concat([table, other], ignore_index=True), 4.6)
    assert "2 starts: 1 of the 40 deg cone, 1 of the 120 deg cone; the other cones since 2026-12-13" in note
    assert "delta_z +0 deg, 120 deg cone, nose frustum wetted 25% of the window" in note
    with pytest.raises(ParameterError, match=r"long_runs: duration = -1\.0 is outside the valid range"):
        rig_pulsation.long_runs(cases, fake_run, duration=-1.0)


def test_long_run_note_refuses_mixed_run_lengths_and_the_ricochet_checks_are_named():
    table = pd.DataFrame({"gas": ["gas balance", "gas balance"], "duration_s": [2.0, 3.0],
                          "regime": [rg.UNDETERMINED, rg.UNDETERMINED]})
    with pytest.raises(ParameterError, match=r"long_run_note: the table mixes run lengths \[2\.0, 3\.0\] s"):
        rig_pulsation.long_run_note(table, 4.6)
    assert rig.is_ricochet_check("tank/regime/ricochet") and rig.is_ricochet_check("tank/ricochet_frequency")
    assert rig.is_ricochet_check("tank/ricochet_frequency/delta_z/7.5")
    assert not rig.is_ricochet_check("tank/regime/lower_wall_planing")
