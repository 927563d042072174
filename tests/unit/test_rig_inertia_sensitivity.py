"""Unit tests of the rig pitch mode's sensitivity to the assumed pivot inertia (validation.linear.rig_inertia_frequency,
rig_inertia_scan; the note of the report's linear/rig/<V>/40/pitch_mode_frequency; docs/rig-runs.md section 24).

What is verified (each test states its reference and tolerance):

* at factor 1 the frequency is the analysis's own (its oscillatory pole);
* the row scaling is the model: a rig file with the pivot inertia x 0.8 (everything else the default's), trimmed and
  linearised anew, gives the same frequency as the scaled matrices;
* the scan's values at the default rig's 8.5 m/s lower-wall trim, and the finding: no inertia reaches 4.6 Hz there;
* bad arguments are named.
"""

from __future__ import annotations

import re

import pytest

from supercav_fmu.checks import ParameterError
from validation import linear as lin
from validation.tank_data import selected_file

SPEED, CONE = 8.5, 40.0


@pytest.fixture(scope="module")
def analysis():
    return lin.rig_analyse(lin.rig_point_trim(SPEED, CONE), lin.DEFAULT_PADE_ORDER, "frozen")


def test_factor_one_is_the_analysis_own_frequency(analysis):
    # reference: RigAnalysis.frequency (the confirmed Pade pole); tolerance 1e-6 relative (Pade against exact root)
    assert lin.rig_inertia_frequency(analysis, 1.0) == pytest.approx(analysis.frequency, rel=1e-6)


def test_the_scaled_matrices_are_a_rig_with_another_inertia(analysis, tmp_path, monkeypatch):
    # reference: the rig with pitch_inertia_about_pivot x 0.8 in its file, trimmed and linearised anew (the same trim:
    # the inertia does not enter it); tolerance 1e-6 relative (the central differences of the two linearisations)
    text = selected_file("rig_assumptions").read_text()
    inertia = float(re.search(r"\[assumed\.pitch_inertia_about_pivot\]\nvalue = ([0-9.]+)", text).group(1))
    edited = text.replace(f"[assumed.pitch_inertia_about_pivot]\nvalue = {inertia!r}",
                          f"[assumed.pitch_inertia_about_pivot]\nvalue = {0.8 * inertia!r}")
    assert edited != text
    path = tmp_path / "rig_inertia_08.toml"
    path.write_text(edited)
    monkeypatch.setenv("SUPERCAV_RIG_ASSUMPTIONS", str(path))
    other = lin.rig_analyse(lin.rig_point_trim(SPEED, CONE), lin.DEFAULT_PADE_ORDER, "frozen")
    assert other.trim.pivot_inertia == pytest.approx(0.8 * analysis.trim.pivot_inertia, rel=1e-12)
    assert other.trim.pitch == pytest.approx(analysis.trim.pitch, abs=1e-12)
    assert other.frequency == pytest.approx(lin.rig_inertia_frequency(analysis, 0.8), rel=1e-6)


def test_no_inertia_brings_the_mode_to_the_tank_frequency(analysis):
    # reference: docs/rig-runs.md section 24, re-measured 2026-12-13 with the consistent twin-vortex fit (section 26):
    # 3.185 / 2.904 Hz at x 0.8 / x 1.25, at most 3.346 Hz at x 0.294 over x 0.02-2, 3.303 Hz at x 0.02 (with
    # k_tv 0.0971: 3.244 / 2.994, 3.353 at x 0.356, 3.302); tolerance 0.001 Hz (printed digits)
    assert lin.rig_inertia_frequency(analysis, 0.8) == pytest.approx(3.185, abs=1e-3)
    assert lin.rig_inertia_frequency(analysis, 1.25) == pytest.approx(2.904, abs=1e-3)
    scan = lin.rig_inertia_scan(analysis)
    best = max(scan, key=scan.get)
    assert scan[best] == pytest.approx(3.346, abs=1e-3) and best == pytest.approx(0.294, abs=1e-3)
    assert scan[0.02] == pytest.approx(3.303, abs=1e-3)
    assert max(scan.values()) < lin.tank_ricochet_frequency().value


def test_bad_arguments_are_named(analysis):
    with pytest.raises(ParameterError, match=r"factor = 0.0 is outside the valid range \(0, 100\]"):
        lin.rig_inertia_frequency(analysis, 0.0)
    balance = lin.rig_analyse(analysis.trim, lin.DEFAULT_PADE_ORDER, "balance")
    with pytest.raises(ParameterError, match="result.gas = 'balance'"):
        lin.rig_inertia_frequency(balance, 0.8)


def test_the_delay_lowers_the_mode(analysis):
    # reference: docs/rig-runs.md section 24 at 8.5 m/s, re-measured 2026-12-13 with the consistent twin-vortex fit
    # (section 26): 4.435 Hz with the transit delay taken to zero (eig of A0 + A1), 3.925 Hz at half the delay, 3.060 Hz
    # at the model's (with k_tv 0.0971: 4.694, 4.087, 3.138); the delay factor's small limit is the quasi-steady value
    # (0.02 x tau, within 0.05 Hz); tolerances 0.001 Hz (printed digits)
    quasi_steady = lin.rig_quasi_steady_frequency(analysis)
    assert quasi_steady == pytest.approx(4.435, abs=1e-3)
    assert lin.rig_scaled_frequency(analysis, delay_factor=0.5, steps=40) == pytest.approx(3.925, abs=1e-3)
    assert lin.rig_scaled_frequency(analysis, delay_factor=0.02, steps=60) == pytest.approx(quasi_steady, abs=0.05)
    assert lin.rig_scaled_frequency(analysis) == pytest.approx(analysis.frequency, rel=1e-6)
    with pytest.raises(ParameterError, match="delay_factor = -1.0 is outside"):
        lin.rig_scaled_frequency(analysis, delay_factor=-1.0)
