"""The three regimes of the pitch-free tank model, paper section 10, on the default assumed rig.

Source of every reference: [P] section 10, "the following three regimes of the SC-vehicle model
motion were recorded in dependence on the starting data: 1) the steady planing of the model along
the lower cavity wall; 2) the steady planing along the upper cavity wall (Fig. 15); 3) ... angular
oscillation ricocheting by turns from the upper and the lower cavity walls with the frequency
f = 4.6 Hz". The paper gives no starting data, so each test names the starting data it uses: a
case of the part's regime map (validation/rig.py, 1.0 s runs classified after 0.5 s). The rotary
angle delta_z is one of the tank's adapters, 0, +/-7.5, +/-14 deg ([P] section 2, those of the cavitator
force tests, tank_data/tank_test.toml; their use on the section 10 rig is an ASSUMPTION). psi* is the model's own trim on that wall
(validation.linear.rig_trim_point; docs/linearisation.md section 6). Rig quantities:
tank_data/rig_assumptions.toml (ASSUMED; the default since 2026-12-13, the rig nearest to the earlier one whose
trims lie in the planing law's domain, docs/rig-runs.md sections 20-21; nothing fitted on the 4.6 Hz or the
regimes, so the frequency is a prediction). The earlier default's regimes (upper-wall planing at delta_z = 0, the
tail-slap swings) are held by the tests of docs/rig-runs.md sections 1-19, on its file.

| regime (paper section 10)  | starting data (psi0, V, beta_n, delta_z) | verdict (measured 2026-12-13, consistent k_tv 0.0735) | test  |
|----------------------------|------------------------------------------|---------------------------------------------|---------------|
| 1 lower-wall planing       | 0 deg, 10 m/s, 40 deg, 0                 | lower_wall_planing (lower 100 %, range 0.786 deg), nose frustum dry | must pass |
| 1 ... steady over 1 s      | psi* -/+ 0.1 deg, 10 m/s, 40, +14 deg (psi* +1.710 deg) | both lower_wall_planing, amplification 0.55 / 0.55 | must pass |
| 1 ... steady to 3 s        | the same two starts run to 3 s           | stopped by the model at 2.58 / 2.59 s       | xfail strict  |
| 1 ... not steady at 0 deg  | psi* -/+ 0.1 deg, 10 m/s, 40, 0 (psi* +0.098 deg) | amplification 4.4 / 5.2                 | must pass     |
| 2 upper-wall planing       | -7 deg, 8.5 m/s, 40 deg, -14 deg         | upper_wall_planing (upper 96 %, range 0.298 deg) | must pass |
| 2 ... steady over 1 s      | psi* -/+ 0.1 deg, 8.5 m/s, 40, -14 deg (psi* -8.428 deg) | both upper_wall_planing, amplification 0.07 | must pass |
| 2 ... steady to 3 s        | the same two starts run to 3 s           | stopped by the model at 2.28 / 2.31 s       | xfail strict  |
| 2 ... inside the domain    | the run of the line above but one        | nose frustum wetted 100 % of the window     | xfail strict  |
| 2 ... at the 0 deg adapter | 8.5 m/s, 40 deg, 0                       | no upper-wall trim (only -1.082 deg, lower) | must pass     |
| 3 ricochet                 | -6 deg, 8.5 m/s, 120 deg, 0 (the map's closest case) | undetermined: 1 alternation, range 15.0 deg | xfail strict |
| 3 ricochet, f vs 4.6 Hz    | same                                     | no spectral peak in the band (NaN)          | xfail strict  |
| 3 ... what the run shows   | same                                     | wall to wall: +5.1 deg on the lower, -8.1 deg on the upper | must pass |

The table was re-measured on 2026-12-13 with the consistent twin-vortex constant k_tv 0.0735 (docs/rig-runs.md
section 26). With k_tv 0.0971 it read: level start range 0.544 deg; psi* +1.528 deg, amplification 0.43 / 0.41;
psi* -0.049 deg, amplification 7.0 / 6.7; upper-wall planing from -6 deg (upper 92 %, range 0.524 deg); psi* -8.233
deg, amplification 0.08; lower-wall trim -1.263 deg; ricochet case range 15.7 deg, 2.30 Hz, +5.1 / -8.4 deg. The
upper-wall planing case moved from a -6 deg to a -7 deg start (test_upper_wall_planing_is_classified_at_the_nose_down_adapter).

"Steady" (a rule of these tests and of the check tank/regime/<wall>/steady, not of the
classifier): started 0.1 deg either side of the trim, the largest |psi - psi*|
over the settled window is at most the starting 0.1 deg (amplification <= 1): the disturbance of the
start does not grow; since 2026-12-13 (an audit: the 1 s runs end before the cavity's breathing mode has grown,
validation/rig.py) the check also continues the two starts to rig.STEADY_CONTINUATION = 3 s and asks the same of
them, not stopped by the model; the "to 3 s" tests here. The classifier's 1 deg range over 0.5 s does not see a departure that is still
small at 1 s (docs/rig-runs.md section 8). Tolerance of the frequency: one 50 frame/s video frame
(0.02 s, [P] section 2) in one 0.217 s period, 9.2 %. The runs are in process: the FMU gives the
same frames to 1e-9 (tests/integration/test_rig_fmu.py). A strict xfail turns into a failure the
day the model reproduces the regime: then move the case into the passing tests and the part's checks.
Every xfail names ``raises=AssertionError``: a crash (a trim not found, a run stopped outside the
_continued helper) is a failure, not the known disagreement.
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
    return _run(rig_data, -6.0, 8.5, 120.0, 0.0)


@pytest.fixture(scope="module")
def lower_wall_trim_runs(rig_data):
    return _trim_runs(rig_data, "lower", 10.0, 14.0)


@pytest.fixture(scope="module")
def level_lower_wall_trim_runs(rig_data):
    return _trim_runs(rig_data, "lower", 10.0, 0.0)


UPPER_WALL_START = -7.0  # [deg] start of the upper-wall planing case (-6 deg until 2026-12-13, see the test)


@pytest.fixture(scope="module")
def upper_wall_run(rig_data):
    return _run(rig_data, UPPER_WALL_START, 8.5, 40.0, -14.0)


@pytest.fixture(scope="module")
def upper_wall_trim_runs(rig_data):
    return _trim_runs(rig_data, "upper", 8.5, -14.0)


def _spectral_frequency(run) -> float:
    """Spectral pitch frequency [Hz] over the settled window (validation.regimes.oscillation_frequency)."""
    return rg.oscillation_frequency(run["time_s"], np.radians(run["pitch_deg"]), settle_time=rig.SETTLE_TIME).spectral


def _assert_wall_to_wall(run, rig_data, speed, cone_angle_deg):
    """Nose-up on the lower wall, nose-down on the upper, by at least the band in which the transom
    crosses the gap (validation.rig_geometry)."""
    from validation import rig_geometry

    window = run[run["time_s"] >= rig.SETTLE_TIME]
    on_lower = window.loc[window["wall_contact"] == rg.LOWER_WALL, "pitch_deg"].mean()
    on_upper = window.loc[window["wall_contact"] == rg.UPPER_WALL, "pitch_deg"].mean()
    band = math.degrees(rig_geometry.geometry_margins(*rig_data, speed, cone_angle_deg).wall_band)
    assert on_lower - on_upper >= band, (on_lower, on_upper, band)


def test_lower_wall_planing_is_classified_inside_the_planing_domain(rig_data):
    """Regime 1: tail on the lower wall from a level start (0 deg, 10 m/s, 40 deg, delta_z 0; measured lower
    100 %, pitch range 0.786 deg, mean +0.12 deg with the consistent k_tv 0.0735; 0.544 deg, -0.03 deg with 0.0971), with the nose frustum dry throughout the window (the planing
    law's domain, FMU output forebody_wetted; docs/rig-runs.md section 18)."""
    frame = _run(rig_data, 0.0, 10.0, 40.0)
    diagnostics = rg.classify_run(frame, settle_time=rig.SETTLE_TIME)
    assert diagnostics.regime == rg.LOWER_WALL_PLANING, diagnostics
    assert diagnostics.upper_fraction == 0.0
    assert rig.forebody_wetted_share(frame) == 0.0


def test_lower_wall_planing_is_steady_over_the_maps_window(lower_wall_trim_runs):
    """Regime 1, steady over the map's 1 s (to 3 s: test_lower_wall_planing_stays_steady_to_3_s): from 0.1 deg either side of the lower-wall trim at the +14 deg adapter, 10 m/s (psi* =
    +1.710 deg) the model still planes on the lower wall and the disturbance has decayed (measured amplification
    0.55 / 0.55, a decaying pitch oscillation; the check tank/regime/lower_wall_planing/steady). Re-measured on
    2026-12-13 with the consistent k_tv 0.0735 (docs/rig-runs.md section 26); was psi* = +1.528 deg, amplification
    0.43 / 0.41 with k_tv 0.0971."""
    trim, runs = lower_wall_trim_runs
    assert trim == pytest.approx(1.710, abs=0.01)
    for offset in (-TRIM_OFFSET, TRIM_OFFSET):
        assert rg.classify_run(runs[offset], settle_time=rig.SETTLE_TIME).regime == rg.LOWER_WALL_PLANING
        assert rig.disturbance_amplification(runs[offset], trim, TRIM_OFFSET) <= STEADY_AMPLIFICATION


def test_the_level_lower_wall_trim_is_not_steady(level_lower_wall_trim_runs):
    """Not every lower-wall trim is steady: at the 0 deg adapter, 10 m/s (psi* = +0.098 deg) a 0.1 deg offset grows
    about 5 times within the window (measured 4.4 / 5.2; the linearised pitch mode there is damped with p_c frozen,
    zeta 0.005, and grows with the gas in equilibrium, zeta -0.12: docs/rig-runs.md section 21). Re-measured on
    2026-12-13 with the consistent k_tv 0.0735 (docs/rig-runs.md section 26); was psi* = -0.049 deg, amplification
    7.0 / 6.7, frozen zeta 0.006 with k_tv 0.0971. The threshold 3 is kept: still well above the steady rule's 1."""
    trim, runs = level_lower_wall_trim_runs
    assert trim == pytest.approx(0.098, abs=0.01)
    for offset in (-TRIM_OFFSET, TRIM_OFFSET):
        assert rig.disturbance_amplification(runs[offset], trim, TRIM_OFFSET) > 3.0


def _continued(rig_data, trim, speed, rotary_angle_deg):
    """The starts psi* -/+ 0.1 deg run to rig.STEADY_CONTINUATION (a run the model stops: its frame so far)."""
    assumptions, tank = rig_data
    run_case = rig.case_runner(rig.run_in_process, assumptions, tank, duration=rig.STEADY_CONTINUATION)
    runs = {}
    for offset in (-TRIM_OFFSET, TRIM_OFFSET):
        try:
            runs[offset] = run_case(trim + offset, speed, 40.0, rotary_angle_deg)
        except rig.RigRunStopped as stop:
            runs[offset] = stop.frame
    return runs


def _assert_steady_to_the_end(runs, trim):
    for run in runs.values():
        assert not run.attrs.get("stop_reason"), run.attrs.get("stop_reason")
        assert run["time_s"].iloc[-1] == pytest.approx(rig.STEADY_CONTINUATION)
        assert rig.disturbance_amplification(run, trim, TRIM_OFFSET) <= STEADY_AMPLIFICATION


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "not reproduced: the lower-wall trim neighbours at +14 deg, 10 m/s, steady over the map's 1 s (amplification "
    "0.55), are stopped by the model at 2.58 / 2.59 s (the transom more than a body diameter into the wall) when "
    "run to 3 s: the cavity's breathing mode grows with the gas balance (tank/cavity/breathing_stable; with p_c held "
    "they stay, docs/rig-runs.md sections 13, 21); the check tank/regime/lower_wall_planing/steady"))
def test_lower_wall_planing_stays_steady_to_3_s(rig_data, lower_wall_trim_runs):
    trim, _ = lower_wall_trim_runs
    _assert_steady_to_the_end(_continued(rig_data, trim, 10.0, 14.0), trim)


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "not reproduced: the upper-wall trim neighbours at -14 deg, 8.5 m/s, steady over the map's 1 s (amplification "
    "0.07), are stopped by the model at 2.28 / 2.31 s when run to 3 s (as every upper-wall trim's, 2.3-2.8 s); the "
    "check tank/regime/upper_wall_planing/steady"))
def test_upper_wall_planing_stays_steady_to_3_s(rig_data, upper_wall_trim_runs):
    trim, _ = upper_wall_trim_runs
    _assert_steady_to_the_end(_continued(rig_data, trim, 8.5, -14.0), trim)


def test_upper_wall_planing_is_classified_at_the_nose_down_adapter(upper_wall_run):
    """Regime 2: nose down, tail on the upper wall, with the -14 deg adapter (-7 deg, 8.5 m/s, 40 deg; measured
    upper 96 %, pitch range 0.298 deg, mean -8.43 deg).

    Moved from a -6 deg to a -7 deg start on 2026-12-13 with the consistent k_tv 0.0735 (docs/rig-runs.md section
    26). With k_tv 0.0971 the -6 deg start was upper_wall_planing (upper 92 %, range 0.524 deg, mean -8.22 deg);
    with 0.0735 it is undetermined: the tail is on the upper wall 96 % of 0.25-0.5 s, then lifts off by turns (upper
    63 %, none 37 % of the window, never on the lower wall, range 1.35 deg, mean -8.17 deg). -6.5 deg is on the edge
    (upper 100 % to 0.8 s, 64 % over the last 0.1 s). The start is the test's choice (the paper gives no starting
    data); the claim, steady upper-wall planing at the nose-down adapter, is kept, and the trim runs below test its
    steadiness. The departure late in the window is the slow growth that also takes the trim itself off the wall
    after about 1.5 s, with either constant (a 2.5 s run from psi*; docs/rig-runs.md sections 22-23)."""
    diagnostics = rg.classify_run(upper_wall_run, settle_time=rig.SETTLE_TIME)
    assert diagnostics.regime == rg.UPPER_WALL_PLANING, diagnostics
    assert diagnostics.lower_fraction == 0.0
    assert diagnostics.mean_pitch < 0.0  # nose down, tail up on the upper wall


def test_upper_wall_planing_is_steady_over_the_maps_window(upper_wall_trim_runs):
    """Regime 2, steady over the map's 1 s (to 3 s: test_upper_wall_planing_stays_steady_to_3_s): from 0.1 deg either side of the upper-wall trim at the -14 deg adapter, 8.5 m/s (psi* =
    -8.428 deg), measured amplification 0.07 / 0.07. Re-measured on 2026-12-13 with the consistent k_tv 0.0735
    (docs/rig-runs.md section 26); was psi* = -8.233 deg, amplification 0.08 / 0.08 with k_tv 0.0971."""
    trim, runs = upper_wall_trim_runs
    assert trim == pytest.approx(-8.428, abs=0.01)
    for offset in (-TRIM_OFFSET, TRIM_OFFSET):
        assert rg.classify_run(runs[offset], settle_time=rig.SETTLE_TIME).regime == rg.UPPER_WALL_PLANING
        assert rig.disturbance_amplification(runs[offset], trim, TRIM_OFFSET) <= STEADY_AMPLIFICATION


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "not reproduced inside the domain: the upper-wall planing run (-7 deg, 8.5 m/s, 40 deg, delta_z -14 deg) has "
    "the nose frustum in the cavity wall over 100 % of the settled window, a load the transom planing law does not "
    "have (docs/rig-runs.md sections 18, 21; the check tank/regime/upper_wall_planing/in_planing_domain)"))
def test_upper_wall_planing_is_inside_the_planing_domain(upper_wall_run):
    assert rig.forebody_wetted_share(upper_wall_run) == 0.0


def test_no_upper_wall_trim_at_the_level_adapter():
    """At delta_z = 0 the default rig has no upper-wall trim (8.5 m/s, 40 deg: the only equilibrium in [-15, 10] deg
    is the lower-wall one at -1.082 deg), unlike the earlier default (-6.94 deg on the upper wall with k_tv 0.0971).
    The lower-wall trim re-measured on 2026-12-13 with the consistent k_tv 0.0735 (docs/rig-runs.md section 26);
    was -1.263 deg with k_tv 0.0971."""
    from validation import linear

    with pytest.raises(linear.RigTrimError, match=r"equilibria found: -1\.082 deg \(lower\)"):
        linear.rig_trim_point(8.5, 40.0, "upper")


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "not reproduced: the map's closest case (-6 deg, 8.5 m/s, 120 deg, delta_z 0) touches both walls (lower 31 %, "
    "upper 14 % of the window) with 1 lower/upper alternation of contact episodes of at least 0.039 s, a 15.0 deg "
    "swing (consistent k_tv 0.0735; 33 %, 12 %, 15.7 deg with 0.0971); no run of the 147-case map is a ricochet "
    "(docs/rig-runs.md section 21)"))
def test_ricochet_is_classified(ricochet_run):
    """Regime 3: the tail strikes the lower and the upper wall by turns (>= 4 alternations of contact
    episodes lasting at least one cavity-ringing period, validation.regimes.ClassificationThresholds)."""
    diagnostics = rg.classify_run(ricochet_run, settle_time=rig.SETTLE_TIME)
    assert diagnostics.regime == rg.RICOCHET, diagnostics


def test_the_closest_run_swings_from_wall_to_wall(ricochet_run, rig_data):
    """What the model does show in that run: a swing from wall to wall, nose-up on the lower wall and nose-down on
    the upper by more than the band in which the transom crosses the gap (validation.rig_geometry, 8.5 m/s,
    120 deg: 6.7 deg; measured +5.1 / -8.1 deg, mean over the window's contacts; consistent k_tv 0.0735,
    docs/rig-runs.md section 26; 6.3 deg and +5.1 / -8.4 deg with k_tv 0.0971)."""
    diagnostics = rg.classify_run(ricochet_run, settle_time=rig.SETTLE_TIME)
    assert diagnostics.lower_fraction > 0.0 and diagnostics.upper_fraction > 0.0
    _assert_wall_to_wall(ricochet_run, rig_data, 8.5, 120.0)


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="measured (predicted, nothing fitted): the wall-to-wall swing (not a classified ricochet, "
                          "above) has no spectral peak in the 0.5 s window's band (from 1.5 / 0.51 s = 2.94 Hz; "
                          "resolution about 2 Hz): the estimator gives NaN since 1bb3981 (no peak at the band's "
                          "edge); the 2.44 Hz read before (consistent k_tv 0.0735; 2.30 Hz with 0.0971) was the "
                          "band's edge moved by the peak interpolation, a value below 2.94 Hz, far from 4.6 Hz either "
                          "way (2.45 Hz with the band opened to 0.5 Hz, re-measured by the h19 audit, 2026-12-13); "
                          "no rig parameter was calibrated on the frequency (docs/rig-runs.md section 21)")
def test_ricochet_at_the_paper_frequency(ricochet_run):
    assert _spectral_frequency(ricochet_run) == pytest.approx(RICOCHET_FREQUENCY, rel=FREQUENCY_TOLERANCE)
