"""The three regimes of the pitch-free tank model, paper section 10, on the re-derived assumed rig.

Source of every reference: [P] section 10, "the following three regimes of the SC-vehicle model
motion were recorded in dependence on the starting data: 1) the steady planing of the model along
the lower cavity wall; 2) the steady planing along the upper cavity wall (Fig. 15); 3) ... angular
oscillation ricocheting by turns from the upper and the lower cavity walls with the frequency
f = 4.6 Hz". The paper gives no starting data, so each test names the starting data it uses: a
case of the part's regime map (validation/rig.py, 1.0 s runs classified after 0.5 s). The rotary
angle delta_z is one of the tank's adapters, 0, +/-7.5, +/-14 deg ([P] section 2, those of the cavitator
force tests, tank_data/tank_test.toml; their use on the section 10 rig is an ASSUMPTION). psi* is the model's own trim on that wall
(validation.linear.rig_trim_point; docs/linearisation.md section 6). Rig quantities:
tank_data/rig_assumptions.toml (ASSUMED, sized on the model's own tank cavity, issue 5; nothing
fitted on the 4.6 Hz, so the frequency is a prediction).

| regime (paper section 10)  | starting data (psi0, V, beta_n, delta_z) | verdict (measured)                          | test          |
|----------------------------|------------------------------------------|---------------------------------------------|---------------|
| 2 upper-wall planing       | -4 deg, 8.5 m/s, 40 deg, 0               | upper_wall_planing (upper 88 %, range 0.31 deg) | must pass |
| 2 ... steady               | psi* -/+ 0.1 deg, 8.5 m/s, 40, 0 (psi* -6.939 deg) | both upper_wall_planing, amplification 0.05-0.06 | must pass |
| 3 ricochet                 | +2 deg, 7 m/s, 40 deg, +14 deg           | undetermined: 1 alternation of contacts >= 0.039 s (12 counting flicker) | xfail strict |
| 3 ricochet, f vs 4.6 Hz    | same                                     | swing at spectral 2.43 Hz, crossings 2.65 Hz (-47 %) | xfail strict  |
| 3 ricochet at an adapter   | 0 deg, 7 m/s, 40 deg, +7.5 deg           | undetermined: 1 alternation (6 counting flicker) | xfail strict |
| 3 ... f vs 4.6 Hz          | same                                     | spectral 2.15 Hz (< 1 cycle in the window)  | xfail strict  |
| 3 ... what the runs show   | both cases above                         | wall-to-wall swing, both walls touched      | must pass     |
| 1 lower-wall trim (consistency) | psi*, 10 m/s, 40, +14 deg (psi* +0.350 deg) | stays on the equilibrium (range 0.00 deg): not regime evidence | must pass |
| 1 ... steady               | psi* -/+ 0.1 deg, same                   | amplification 4.2 / 2.5 (grows)             | xfail strict  |

"Steady" (a rule of these tests and of the check tank/regime/<wall>/steady, not of the
classifier): started 0.1 deg either side of the trim, the largest |psi - psi*|
over the settled window is at most the starting 0.1 deg (amplification <= 1): the disturbance of the
start does not grow. The classifier's 1 deg range over 0.5 s does not see a departure that is still
small at 1 s (docs/rig-runs.md section 8). Tolerance of the frequency: one 50 frame/s video frame
(0.02 s, [P] section 2) in one 0.217 s period, 9.2 %. The runs are in process: the FMU gives the
same frames to 1e-9 (tests/integration/test_rig_fmu.py). A strict xfail turns into a failure the
day the model reproduces the regime: then move the case into the passing tests and the part's checks.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from validation import regimes as rg
from validation import rig
from validation.tank_data import load_rig_assumptions, load_tank_test

RICOCHET_FREQUENCY = 4.6  # [Hz] paper section 10
FREQUENCY_TOLERANCE = 0.092  # relative: one 50 frame/s video frame (0.02 s, section 2) per 0.217 s period


@pytest.fixture(scope="module")
def rig_data():
    return load_rig_assumptions(), load_tank_test()


TRIM_OFFSET = 0.1  # [deg] the neighbouring starts of validation.rig.trim_cases
STEADY_AMPLIFICATION = 1.0  # [1] the disturbance of the start must not grow (module docstring)


def _run(rig_data, start_pitch_deg, speed, cone_angle_deg, rotary_angle_deg=0.0):
    assumptions, tank = rig_data
    run_case = rig.case_runner(rig.run_in_process, assumptions, tank)
    return run_case(start_pitch_deg, speed, cone_angle_deg, rotary_angle_deg)


def _trim_runs(rig_data, contact, speed, rotary_angle_deg):
    """psi* [deg] of the model's trim on ``contact`` and the runs from psi* - 0.1, psi*, psi* + 0.1 deg."""
    from validation import linear

    trim = math.degrees(linear.rig_trim_point(speed, 40.0, contact, delta_z_deg=rotary_angle_deg).pitch)
    return trim, {offset: _run(rig_data, trim + offset, speed, 40.0, rotary_angle_deg)
                  for offset in (-TRIM_OFFSET, 0.0, TRIM_OFFSET)}


@pytest.fixture(scope="module")
def ricochet_run(rig_data):
    return _run(rig_data, 2.0, 7.0, 40.0, 14.0)


@pytest.fixture(scope="module")
def adapter_ricochet_run(rig_data):
    return _run(rig_data, 0.0, 7.0, 40.0, 7.5)


@pytest.fixture(scope="module")
def lower_wall_trim_runs(rig_data):
    return _trim_runs(rig_data, "lower", 10.0, 14.0)


@pytest.fixture(scope="module")
def upper_wall_trim_runs(rig_data):
    return _trim_runs(rig_data, "upper", 8.5, 0.0)


def _spectral_frequency(run) -> float:
    """Spectral pitch frequency [Hz] over the settled window (validation.regimes.oscillation_frequency)."""
    return rg.oscillation_frequency(run["time_s"], np.radians(run["pitch_deg"]), settle_time=rig.SETTLE_TIME).spectral


def _assert_wall_to_wall(run, rig_data, speed):
    """Nose-up on the lower wall, nose-down on the upper, by at least the band in which the transom
    crosses the gap (validation.rig_geometry)."""
    from validation import rig_geometry

    window = run[run["time_s"] >= rig.SETTLE_TIME]
    on_lower = window.loc[window["wall_contact"] == rg.LOWER_WALL, "pitch_deg"].mean()
    on_upper = window.loc[window["wall_contact"] == rg.UPPER_WALL, "pitch_deg"].mean()
    band = math.degrees(rig_geometry.geometry_margins(*rig_data, speed).wall_band)
    assert on_lower - on_upper >= band, (on_lower, on_upper, band)


def test_upper_wall_planing_is_classified(rig_data):
    """Regime 2: nose down (tail on the upper wall, which the buoyant cavity axis lifts), steady
    (-4 deg, 8.5 m/s, 40 deg, delta_z 0; measured upper 88 %, range 0.31 deg, mean pitch -6.87 deg)."""
    frame = _run(rig_data, -4.0, 8.5, 40.0)
    diagnostics = rg.classify_run(frame, settle_time=rig.SETTLE_TIME)
    assert diagnostics.regime == rg.UPPER_WALL_PLANING, diagnostics
    assert diagnostics.lower_fraction == 0.0
    assert diagnostics.mean_pitch < 0.0  # nose down, tail up on the upper wall


def test_upper_wall_planing_is_steady(upper_wall_trim_runs):
    """Regime 2, steady: from 0.1 deg either side of the model's upper-wall trim (8.5 m/s, delta_z 0,
    psi* = -6.939 deg) the model is still planing on the upper wall and the disturbance has decayed
    (measured amplification 0.05 / 0.06): the control that the steadiness rule can be met."""
    trim, runs = upper_wall_trim_runs
    for offset in (-TRIM_OFFSET, TRIM_OFFSET):
        assert rg.classify_run(runs[offset], settle_time=rig.SETTLE_TIME).regime == rg.UPPER_WALL_PLANING
        assert rig.disturbance_amplification(runs[offset], trim, TRIM_OFFSET) <= STEADY_AMPLIFICATION


@pytest.mark.xfail(strict=True, reason=(
    "not reproduced: with the flicker-robust alternation count (contact episodes of at least one cavity "
    "ringing period, 0.039 s; validation.regimes.CAVITY_RINGING_PERIOD) this run (+2 deg, 7 m/s, +14 deg) has 1 "
    "lower/upper alternation in the settled window (12 counting every contact sample): through its 6-10 deg "
    "swing the contact changes wall every sample or two (the cavity at the tail rings at 26 Hz with more than "
    "the gap), no run of the 147-case map is a ricochet at any internal step; continued past 1 s this run stops "
    "at 1.07 s (transom more than a body diameter into the wall): a transient swing, and at 2.4 Hz a 0.51 s "
    "window could not hold 4 clean alternations anyway; docs/rig-runs.md section 11"))
def test_ricochet_is_classified(ricochet_run, rig_data):
    """Regime 3: the tail strikes the lower and the upper wall by turns (>= 4 alternations of contact
    episodes lasting at least one cavity-ringing period, validation.regimes.ClassificationThresholds)."""
    diagnostics = rg.classify_run(ricochet_run, settle_time=rig.SETTLE_TIME)
    assert diagnostics.regime == rg.RICOCHET, diagnostics


@pytest.mark.xfail(strict=True, reason=(
    "not reproduced: delta_z = +7.5 deg, 7 m/s, psi0 = 0 deg has 1 alternation of contact episodes of at least "
    "0.039 s (6 counting every sample); continued past 1 s it stops at 1.14 s (a fin's sigma above 1 in the "
    "cavity pulsation); docs/rig-runs.md section 11"))
def test_ricochet_at_the_plus_7_5_deg_adapter(adapter_ricochet_run, rig_data):
    """Regime 3 at another adapter (delta_z = +7.5 deg, 7 m/s, psi0 = 0 deg)."""
    diagnostics = rg.classify_run(adapter_ricochet_run, settle_time=rig.SETTLE_TIME)
    assert diagnostics.regime == rg.RICOCHET, diagnostics


def test_the_former_ricochet_runs_swing_from_wall_to_wall(ricochet_run, adapter_ricochet_run, rig_data):
    """What the model does show in the two runs above: an angular swing from wall to wall. The model is
    nose-up when its tail touches the lower wall and nose-down when it touches the upper wall, by at least
    the pitch band in which the transom crosses the gap (validation.rig_geometry, 7 m/s: 1.96 deg;
    measured: -1.9 / -4.9 deg at +14 deg, -2.7 / -6.6 deg at +7.5 deg, mean over the window), and both
    walls are touched. It is not counted as a ricochet (the contacts flicker, section 11 of
    docs/rig-runs.md); its frequency is in the strict xfails below."""
    for run in (ricochet_run, adapter_ricochet_run):
        diagnostics = rg.classify_run(run, settle_time=rig.SETTLE_TIME)
        assert diagnostics.lower_fraction > 0.0 and diagnostics.upper_fraction > 0.0
        _assert_wall_to_wall(run, rig_data, 7.0)


@pytest.mark.xfail(strict=True, reason="measured (predicted, nothing fitted): the wall-to-wall swing (not a "
                                       "classified ricochet, above) at spectral 2.43 Hz, crossings 2.65 Hz "
                                       "over the 0.5 s settled window (about one cycle), -47 % from 4.6 Hz; "
                                       "no rig parameter was calibrated on the frequency (docs/rig-runs.md)")
def test_ricochet_at_the_paper_frequency(ricochet_run):
    assert _spectral_frequency(ricochet_run) == pytest.approx(RICOCHET_FREQUENCY, rel=FREQUENCY_TOLERANCE)


@pytest.mark.xfail(strict=True, reason="measured (predicted, nothing fitted): swing (not a classified ricochet) "
                                       "at spectral 2.15 Hz over the 0.5 s "
                                       "window, less than one cycle (no crossing estimate; resolution 1.96 Hz), "
                                       "-53 % from 4.6 Hz")
def test_adapter_ricochet_at_the_paper_frequency(adapter_ricochet_run):
    assert _spectral_frequency(adapter_ricochet_run) == pytest.approx(RICOCHET_FREQUENCY, rel=FREQUENCY_TOLERANCE)


def test_lower_wall_trim_is_an_equilibrium_of_the_rig_run(lower_wall_trim_runs):
    """Consistency, not regime evidence: at the +14 deg adapter, 10 m/s, the trim solver's lower-wall root
    (psi* = +0.350 deg, validation.linear.rig_trim_point) is an equilibrium of the rig run started there
    (classified lower_wall_planing, pitch range over the window below 0.01 deg; measured 0.00 deg). A run
    started on an equilibrium stays there, so this does not show regime 1; the regime check does not count
    it (validation.rig.regime_evidence) and the steadiness test below is the regime test."""
    trim, runs = lower_wall_trim_runs
    assert 0.0 < trim < 1.0  # the trim solver's lower-wall root at this adapter, near level
    diagnostics = rg.classify_run(runs[0.0], settle_time=rig.SETTLE_TIME)
    assert diagnostics.regime == rg.LOWER_WALL_PLANING, diagnostics
    assert math.degrees(diagnostics.pitch_range) < 0.01


@pytest.mark.xfail(strict=True, reason="measured: the lower-wall trim is unstable: started 0.1 deg either side "
                                       "(10 m/s, delta_z +14 deg) max |psi - psi*| over the window is 4.2 / 2.5 "
                                       "times the starting offset, growing at about 1.5-3 1/s while the "
                                       "cavity's unstable breathing mode swings sigma down to 0 (with the cavity "
                                       "pressure held the same starts decay, A 0.56-0.57; with sigma held at the "
                                       "cavitator's depth they grow, A 4.0-4.4: docs/rig-runs.md sections 12-13, "
                                       "tests/acceptance/test_rig_lower_wall_pulsation.py); at "
                                       "8.5 m/s, +7.5 deg the neighbours leave the wall (undetermined)")
def test_lower_wall_planing_is_steady(lower_wall_trim_runs):
    trim, runs = lower_wall_trim_runs
    for offset in (-TRIM_OFFSET, TRIM_OFFSET):
        assert rig.disturbance_amplification(runs[offset], trim, TRIM_OFFSET) <= STEADY_AMPLIFICATION
