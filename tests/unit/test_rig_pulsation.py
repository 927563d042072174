"""validation.rig_pulsation: the p_c-held diagnostic of the rig (docs/rig-runs.md section 13).

Unit tests of the harness (no paper number): the held pressure is held and nothing else changes, the
rows and the report note are built from the frames as documented, bad input is named.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from supercav_fmu.checks import ParameterError
from validation import regimes as rg
from validation import rig, rig_pulsation
from validation.tank_data import load_rig_assumptions, load_tank_test


def _parameters(start_pitch_deg=-1.3, speed=8.5):
    assumptions, tank = load_rig_assumptions(), load_tank_test()
    return (rig.rig_parameters(assumptions, tank, start_pitch_deg=start_pitch_deg, towing_speed=speed),
            {**rig.rig_inputs(assumptions, tank), "delta_z": 7.5})


def test_held_pressure_is_the_start_equilibrium_and_stays():
    """p_c after initialize() is the model's own (the same start), then constant while the gas state
    moves."""
    from supercav_fmu.simulation import Simulation

    parameters, inputs = _parameters()
    held = rig_pulsation.HeldPressureSimulation.from_parameters(parameters)
    model = Simulation.from_parameters(parameters)
    for sim in (held, model):
        sim.set_inputs(inputs)
        sim.initialize()
    start = held.cavity_pressure()
    assert start == model.cavity_pressure()  # identical start: the same gas equilibrium
    for sim in (held, model):
        sim.advance_to(0.2)
    assert held.cavity_pressure() == start
    assert held.gas.cavity_pressure != start  # the gas balance still runs, it no longer acts
    assert model.cavity_pressure() != start


def test_run_function_names_the_treatments():
    assert rig_pulsation.run_function(rig_pulsation.GAS_BALANCE) is rig.run_in_process
    with pytest.raises(ParameterError, match=r"treatment = 'frozen' is not one of \['gas balance', 'p_c held'\]"):
        rig_pulsation.run_function("frozen")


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
    assert "amplification 3.00-3.00" in note and "Diagnostic, not the model" in note
    assert rig_pulsation.diagnostic_note(rows.iloc[[1]]) == ""
