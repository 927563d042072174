"""Regime classifier, oscillation-frequency estimator and regime-map helpers (validation/regimes.py).

The synthetic runs are generated here, with a known regime by construction. The only paper number
is the ricochet frequency f = 4.6 Hz (paper section 10) and the 50 frame/s video (section 2).
Conventions: pitch > 0 nose up; wall_contact as the FMU output: 0 none, 1 lower wall, 2 upper wall,
3 side wall (supercav_fmu/interface.py).
"""

from __future__ import annotations

import math

import matplotlib
import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from supercav_fmu.checks import ParameterError
from validation import regimes as rg

RICOCHET_FREQUENCY = 4.6  # [Hz] paper section 10
VIDEO_RATE = 50.0  # [frames/s] paper section 2


# ------------------------------------------------------------------------------------------
# Synthetic runs of known regime
# ------------------------------------------------------------------------------------------

def planing_run(side: int, duration=3.0, rate=200.0, settled_pitch_deg=1.5, seed=0):
    """A decaying pitch transient that settles on one wall (side: rg.LOWER_WALL or rg.UPPER_WALL)."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, duration, 1.0 / rate)
    pitch = np.radians(settled_pitch_deg + 4.0 * np.exp(-t / 0.2) * np.cos(2 * np.pi * 5.0 * t)
                       + 0.02 * rng.standard_normal(t.size))
    contact = np.where(t < 0.5, np.where(np.sin(2 * np.pi * 5.0 * t) > 0, rg.UPPER_WALL, rg.LOWER_WALL),
                       side).astype(float)
    return t, pitch, contact


def ricochet_run(frequency=RICOCHET_FREQUENCY, duration=3.0, rate=200.0, amplitude_deg=5.0,
                 contact_level=0.7, phase=0.0):
    """Pitch oscillation; nose up (tail down) touches the lower wall, nose down the upper wall."""
    t = np.arange(0.0, duration, 1.0 / rate)
    s = np.sin(2 * np.pi * frequency * t + phase)
    contact = np.where(s > contact_level, rg.LOWER_WALL, np.where(s < -contact_level, rg.UPPER_WALL, 0))
    return t, np.radians(amplitude_deg * s), contact.astype(float)


def test_lower_wall_planing_is_recognised():
    t, pitch, contact = planing_run(rg.LOWER_WALL)
    d = rg.regime_diagnostics(t, pitch, contact)
    assert d.regime == rg.LOWER_WALL_PLANING, d.reason
    assert d.lower_fraction == 1.0 and d.wall_alternations == 0
    assert math.degrees(d.mean_pitch) == pytest.approx(1.5, abs=0.05)


def test_upper_wall_planing_is_recognised():
    t, pitch, contact = planing_run(rg.UPPER_WALL, settled_pitch_deg=-2.0)
    assert rg.classify_regime(t, pitch, contact) == rg.UPPER_WALL_PLANING


def test_ricochet_is_recognised_and_its_frequency_measured():
    t, pitch, contact = ricochet_run()
    d = rg.regime_diagnostics(t, pitch, contact)
    assert d.regime == rg.RICOCHET, d.reason
    # 1.5 s settled window at 4.6 Hz: about 2 x 6.9 = 13.8 side changes.
    assert 12 <= d.wall_alternations <= 15
    estimate = rg.oscillation_frequency(t, pitch, settle_time=d.window_start)
    assert estimate.spectral == pytest.approx(RICOCHET_FREQUENCY, rel=0.01)
    assert estimate.crossings == pytest.approx(RICOCHET_FREQUENCY, rel=0.01)


def test_no_contact_is_recognised():
    t = np.linspace(0.0, 2.0, 401)
    assert rg.classify_regime(t, np.full(t.size, 0.01), np.zeros(t.size)) == rg.NO_CONTACT


def test_transient_is_discarded():
    # Ricochet for the first 2 s, then steady on the lower wall for 2 s: the default settled window
    # (second half) sees planing; a window from t = 0 sees the ricochet.
    t = np.arange(0.0, 4.0, 0.005)
    s = np.sin(2 * np.pi * RICOCHET_FREQUENCY * t)
    pitch = np.radians(np.where(t < 2.0, 5.0 * s, 1.0))
    contact = np.where(t < 2.0, np.where(s > 0.7, rg.LOWER_WALL, np.where(s < -0.7, rg.UPPER_WALL, 0)),
                       rg.LOWER_WALL).astype(float)
    assert rg.classify_regime(t, pitch, contact) == rg.LOWER_WALL_PLANING
    assert rg.classify_regime(t, pitch, contact, settle_time=0.0) == rg.RICOCHET


def test_undetermined_when_planing_is_not_steady():
    # Contact with the lower wall all the time but the pitch drifts by 3 deg: not "steady".
    t = np.linspace(0.0, 2.0, 401)
    pitch = np.radians(3.0 * t)
    d = rg.regime_diagnostics(t, pitch, np.full(t.size, rg.LOWER_WALL))
    assert d.regime == rg.UNDETERMINED
    assert "not steady" in d.reason


def test_undetermined_when_no_rule_holds():
    # Half the window on the lower wall, half on the upper: one alternation, no dominant wall.
    t = np.linspace(0.0, 2.0, 401)
    contact = np.where(t < 1.5, rg.LOWER_WALL, rg.UPPER_WALL)
    assert rg.classify_regime(t, np.zeros(t.size), contact) == rg.UNDETERMINED


def test_undetermined_with_too_few_settled_samples():
    t = np.linspace(0.0, 1.0, 12)
    d = rg.regime_diagnostics(t, np.zeros(12), np.full(12, rg.LOWER_WALL))
    assert d.regime == rg.UNDETERMINED and "samples" in d.reason


def test_classify_run_takes_the_rig_frame_in_degrees():
    t, pitch, contact = ricochet_run()
    frame = pd.DataFrame({"time_s": t, "pitch_deg": np.degrees(pitch), "wall_contact": contact})
    assert rg.classify_run(frame).regime == rg.RICOCHET
    with pytest.raises(ParameterError, match="lacks columns"):
        rg.classify_run(frame.drop(columns="wall_contact"))


def test_wall_alternations_skip_free_samples():
    # codes: 0 none, 1 lower, 2 upper, 3 side wall (skipped like 0)
    assert rg.count_wall_alternations([1, 0, 0, 2, 2, 3, 1]) == 2
    assert rg.count_wall_alternations([0, 0, 1, 1]) == 0
    assert rg.count_wall_alternations([]) == 0


# Contact flicker (docs/rig-runs.md section 11): the rig samples at 0.01 s; the model's cavity rings at
# about 26 Hz (period CAVITY_RINGING_PERIOD = 0.039 s), and while the tail crosses the band between the
# walls it touches the opposite wall for a sample or two.
RIG_SAMPLE = 0.01  # [s] the rig's communication step


def wall_to_wall_run(duration=2.0, frequency=2.4, rate=1.0 / RIG_SAMPLE, contact_level=0.5):
    """A slow wall-to-wall swing sampled like the rig: tail down (nose up) on the lower wall."""
    t = np.arange(0.0, duration, 1.0 / rate)
    s = np.sin(2 * np.pi * frequency * t)
    contact = np.where(s > contact_level, rg.LOWER_WALL, np.where(s < -contact_level, rg.UPPER_WALL, rg.NO_WALL))
    return t, np.radians(5.0 * s), contact.astype(float)


def with_flicker(t, contact, frequency=2.4, width=(1, 2)):
    """``contact`` with opposite-wall blips of 1-2 samples where the swing crosses the band between the walls.

    At each mean crossing of the swing, the samples just before it touch the wall the tail is heading
    for, then the one it comes from, then the one it heads for, each for ``width`` samples.
    """
    flickered = contact.copy()
    s = np.sin(2 * np.pi * frequency * t)
    crossings = np.flatnonzero(np.diff(np.sign(s)) != 0)
    for k, i in enumerate(crossings):
        heading = rg.LOWER_WALL if s[i + 1] > s[i] else rg.UPPER_WALL
        coming = rg.UPPER_WALL if heading == rg.LOWER_WALL else rg.LOWER_WALL
        n = width[k % len(width)]
        pattern = [heading] * n + [rg.NO_WALL] + [coming] * n + [rg.NO_WALL] + [heading] * n
        j = max(i - len(pattern) // 2, 0)
        flickered[j:j + len(pattern)] = pattern[:flickered.size - j]
    return flickered


def test_clean_wall_to_wall_swing_keeps_its_alternation_count():
    t, pitch, contact = wall_to_wall_run()
    clean = rg.count_wall_alternations(contact)
    # 2.4 Hz over 2 s: 4.8 cycles, about 9 side changes; each contact lasts a third of the period (139 ms).
    assert 8 <= clean <= 10
    assert rg.count_wall_alternations(contact, t, min_dwell=rg.CAVITY_RINGING_PERIOD) == clean
    d = rg.regime_diagnostics(t, pitch, contact, settle_time=0.0)
    assert d.wall_alternations == d.all_wall_alternations == clean
    assert d.regime == rg.RICOCHET


def test_contact_flicker_is_not_counted_with_the_dwell_rule():
    t, pitch, contact = wall_to_wall_run()
    clean = rg.count_wall_alternations(contact)
    flickered = with_flicker(t, contact)
    assert np.count_nonzero(flickered != contact) > 0
    # threshold 0: the earlier count, every blip is two more changes
    old = rg.count_wall_alternations(flickered)
    assert old >= clean + 2 * 8
    assert rg.count_wall_alternations(flickered, t, min_dwell=0.0) == old
    # the dwell rule: blips of 1-2 samples (10-20 ms < 39 ms) are dropped, the clean count is left
    assert rg.count_wall_alternations(flickered, t, min_dwell=rg.CAVITY_RINGING_PERIOD) == clean
    d = rg.regime_diagnostics(t, pitch, flickered, settle_time=0.0)
    assert d.wall_alternations == clean and d.all_wall_alternations == old
    assert "counting every contact" in d.reason


def test_flicker_alone_is_no_ricochet_with_the_dwell_rule():
    # One slow swing (one real alternation) with a flickering passage: a ricochet only by the old count.
    t = np.arange(0.0, 1.0, RIG_SAMPLE)
    contact = np.where(t < 0.4, rg.UPPER_WALL, np.where(t >= 0.6, rg.LOWER_WALL, rg.NO_WALL)).astype(float)
    contact[[45, 49, 53]] = rg.LOWER_WALL
    contact[[47, 51]] = rg.UPPER_WALL
    pitch = np.radians(np.linspace(-8.0, -1.0, t.size))
    assert rg.count_wall_alternations(contact) == 5
    assert rg.count_wall_alternations(contact, t, min_dwell=rg.CAVITY_RINGING_PERIOD) == 1
    old = rg.ClassificationThresholds(min_contact_dwell=0.0)
    assert rg.classify_regime(t, pitch, contact, settle_time=0.0, thresholds=old) == rg.RICOCHET
    assert rg.classify_regime(t, pitch, contact, settle_time=0.0) == rg.UNDETERMINED


def test_contact_time_is_the_sum_of_sample_intervals():
    # An episode's free samples do not lengthen it: 3 contact samples at 0.01 s (30 ms) spread over
    # 90 ms are flicker; 4 (40 ms) are a contact; the threshold is compared with the contact time.
    t = np.arange(0.0, 0.3, RIG_SAMPLE)
    base = np.zeros(t.size)
    base[:5], base[-5:] = rg.UPPER_WALL, rg.UPPER_WALL
    three = base.copy()
    three[[10, 13, 16]] = rg.LOWER_WALL
    four = three.copy()
    four[19] = rg.LOWER_WALL
    dwell = rg.CAVITY_RINGING_PERIOD
    assert rg.count_wall_alternations(three, t, min_dwell=dwell) == 0
    assert rg.count_wall_alternations(four, t, min_dwell=dwell) == 2
    assert rg.count_wall_alternations(four, t, min_dwell=0.041) == 0
    # The same samples at 5 ms: half the contact time.
    assert rg.count_wall_alternations(four, t / 2, min_dwell=dwell) == 0


def test_dwell_rule_needs_the_sample_times_and_a_non_negative_dwell():
    with pytest.raises(ParameterError, match="sample times"):
        rg.count_wall_alternations([1, 2, 1], min_dwell=0.01)
    with pytest.raises(ParameterError, match="min_dwell"):
        rg.count_wall_alternations([1, 2, 1], [0.0, 0.1, 0.2], min_dwell=-0.01)
    with pytest.raises(ParameterError, match="differ in length"):
        rg.count_wall_alternations([1, 2, 1], [0.0, 0.1], min_dwell=0.01)
    with pytest.raises(ParameterError, match="min_contact_dwell"):
        rg.ClassificationThresholds(min_contact_dwell=-1.0)
    assert rg.ClassificationThresholds().min_contact_dwell == rg.CAVITY_RINGING_PERIOD == 0.039


def test_fast_oscillation_with_short_contacts_is_no_ricochet_with_the_dwell_rule():
    # The rule's known limit (ClassificationThresholds.min_contact_dwell): a 15 Hz wall-to-wall
    # oscillation whose contacts last a quarter period (17 ms) is flicker to it; the old count calls it
    # a ricochet. The paper's 4.6 Hz with the same contact share (55 ms) stays a ricochet.
    t, pitch, contact = ricochet_run(frequency=15.0)
    old = rg.ClassificationThresholds(min_contact_dwell=0.0)
    assert rg.classify_regime(t, pitch, contact, thresholds=old) == rg.RICOCHET
    assert rg.classify_regime(t, pitch, contact) != rg.RICOCHET
    t, pitch, contact = ricochet_run(frequency=RICOCHET_FREQUENCY)
    assert rg.classify_regime(t, pitch, contact) == rg.RICOCHET


@pytest.mark.parametrize("kwargs, name", [
    (dict(time=[0, 1, 1, 2]), "time"), (dict(pitch=[0, math.nan, 0, 0]), "pitch"),
    (dict(wall_contact=[0, 0, 0]), "differ in length"),
    (dict(wall_contact=[0, -1, 0, 0]), "not a contact code")])
def test_classifier_rejects_bad_input(kwargs, name):
    args = dict(time=[0, 1, 2, 3], pitch=[0, 0, 0, 0], wall_contact=[0, 0, 0, 0])
    args.update(kwargs)
    with pytest.raises(ParameterError, match=name):
        rg.classify_regime(args["time"], args["pitch"], args["wall_contact"])


def test_thresholds_are_checked():
    with pytest.raises(ParameterError, match="dominant_contact_fraction"):
        rg.ClassificationThresholds(dominant_contact_fraction=0.4)


# ------------------------------------------------------------------------------------------
# Frequency estimator
# ------------------------------------------------------------------------------------------

def noisy_sine(frequency, duration, rate, noise, seed, phase=0.3):
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, duration, 1.0 / rate)
    return t, np.sin(2 * np.pi * frequency * t + phase) + noise * rng.standard_normal(t.size)


@pytest.mark.parametrize("seed", range(5))
def test_frequency_of_a_4_6_hz_sine_at_1_khz_within_1_percent(seed):
    # 4.6 Hz (paper section 10), 3 s at 1 kHz, white noise 10 % of the amplitude.
    # Tolerance 1 % for both estimates (brief). Observed worst over 200 seeds: 0.04 % / 0.2 %.
    t, x = noisy_sine(RICOCHET_FREQUENCY, 3.0, 1000.0, 0.1, seed)
    estimate = rg.oscillation_frequency(t, x)
    assert estimate.spectral == pytest.approx(RICOCHET_FREQUENCY, rel=0.01)
    assert estimate.crossings == pytest.approx(RICOCHET_FREQUENCY, rel=0.01)
    assert estimate.agree
    assert estimate.n_cycles >= 12


@pytest.mark.parametrize("seed", range(5))
def test_frequency_at_the_videos_50_frames_per_second(seed):
    # The tank video's 50 frames/s (paper section 2): 10.9 frames per 4.6 Hz cycle, 3 s = 150
    # frames, white noise 10 % of the amplitude. Honest tolerance: 1 % for both estimates (observed
    # worst over 200 seeds: spectral 0.18 %, crossings 0.44 %; at 20 % noise 0.4 % / 0.8 %).
    t, x = noisy_sine(RICOCHET_FREQUENCY, 3.0, VIDEO_RATE, 0.1, seed)
    estimate = rg.oscillation_frequency(t, x)
    assert estimate.spectral == pytest.approx(RICOCHET_FREQUENCY, rel=0.01)
    assert estimate.crossings == pytest.approx(RICOCHET_FREQUENCY, rel=0.01)
    assert estimate.sample_rate == pytest.approx(VIDEO_RATE)


def test_frequency_of_a_non_sinusoidal_ricochet_like_signal():
    # A clipped sine (flat where the afterbody rests on a wall) and a triangle wave at 4.6 Hz,
    # sampled at 50 frames/s for 3 s: fundamental within 1 %.
    t = np.arange(0.0, 3.0, 1.0 / VIDEO_RATE)
    s = np.sin(2 * np.pi * RICOCHET_FREQUENCY * t)
    for x in (np.clip(s, -0.6, 0.6), 2.0 / math.pi * np.arcsin(s)):
        estimate = rg.oscillation_frequency(t, x)
        assert estimate.spectral == pytest.approx(RICOCHET_FREQUENCY, rel=0.01)
        assert estimate.crossings == pytest.approx(RICOCHET_FREQUENCY, rel=0.01)


def test_frequency_with_jittered_sample_times():
    # Non-uniform samples (video frame-time jitter of +/-2 ms) are interpolated onto a uniform grid.
    rng = np.random.default_rng(7)
    t = np.arange(0.0, 3.0, 0.02) + rng.uniform(-0.002, 0.002, 150)
    t[0] = 0.0
    x = np.sin(2 * np.pi * RICOCHET_FREQUENCY * t)
    estimate = rg.oscillation_frequency(t, x)
    assert estimate.spectral == pytest.approx(RICOCHET_FREQUENCY, rel=0.01)
    assert estimate.crossings == pytest.approx(RICOCHET_FREQUENCY, rel=0.01)


def test_crossings_are_nan_without_oscillation_and_estimates_disagree():
    t = np.linspace(0.0, 3.0, 301)
    estimate = rg.oscillation_frequency(t, t ** 2)
    assert math.isnan(estimate.crossings) and not estimate.agree


def test_frequency_rejects_too_short_signal():
    with pytest.raises(ParameterError, match="at least 8"):
        rg.oscillation_frequency([0, 1, 2], [0, 1, 0])


@settings(max_examples=40, deadline=None)
@given(frequency=st.floats(2.0, 20.0), phase=st.floats(0.0, 2 * math.pi),
       amplitude=st.floats(1e-3, 1e3), offset=st.floats(-10.0, 10.0))
def test_frequency_invariant_over_frequency_phase_amplitude_offset(frequency, phase, amplitude, offset):
    # Any tone of 2-20 Hz sampled at 200 Hz for 4 s (8 or more cycles): both estimates within 1 %
    # and independent of amplitude and offset (the signal is detrended).
    t = np.arange(0.0, 4.0, 1.0 / 200.0)
    x = offset + amplitude * np.sin(2 * np.pi * frequency * t + phase)
    estimate = rg.oscillation_frequency(t, x)
    assert estimate.spectral == pytest.approx(frequency, rel=0.01)
    assert estimate.crossings == pytest.approx(frequency, rel=0.01)


@settings(max_examples=30, deadline=None)
@given(side=st.sampled_from([rg.LOWER_WALL, rg.UPPER_WALL]), pitch_deg=st.floats(-8.0, 8.0),
       seed=st.integers(0, 1000))
def test_steady_planing_is_classified_by_its_wall(side, pitch_deg, seed):
    t, pitch, contact = planing_run(side, settled_pitch_deg=pitch_deg, seed=seed)
    expected = rg.LOWER_WALL_PLANING if side == rg.LOWER_WALL else rg.UPPER_WALL_PLANING
    assert rg.classify_regime(t, pitch, contact) == expected


@settings(max_examples=30, deadline=None)
@given(frequency=st.floats(2.0, 15.0), phase=st.floats(0.0, 2 * math.pi))
def test_any_wall_to_wall_oscillation_is_a_ricochet_by_the_plain_count(frequency, phase):
    # min_contact_dwell = 0: every contact counts (the count of docs/rig-runs.md sections 4-10).
    t, pitch, contact = ricochet_run(frequency=frequency, phase=phase)
    old = rg.ClassificationThresholds(min_contact_dwell=0.0)
    assert rg.classify_regime(t, pitch, contact, thresholds=old) == rg.RICOCHET


@settings(max_examples=30, deadline=None)
@given(frequency=st.floats(2.0, 6.0), phase=st.floats(0.0, 2 * math.pi))
def test_any_wall_to_wall_oscillation_with_contacts_of_a_ringing_period_is_a_ricochet(frequency, phase):
    # Default rule: each contact lasts a quarter period (s > 0.7), >= 42 ms up to 6 Hz, above the
    # 39 ms dwell; faster oscillations: test_fast_oscillation_with_short_contacts_is_no_ricochet_...
    t, pitch, contact = ricochet_run(frequency=frequency, phase=phase)
    assert rg.classify_regime(t, pitch, contact) == rg.RICOCHET


# ------------------------------------------------------------------------------------------
# Regime map
# ------------------------------------------------------------------------------------------

def fake_rig(start_pitch_deg: float, speed: float, cone_angle_deg: float) -> pd.DataFrame:
    """Stand-in for the rig runner: regime chosen by the starting pitch (by construction)."""
    if start_pitch_deg > 2.0:
        t, pitch, contact = ricochet_run(frequency=RICOCHET_FREQUENCY * speed / 9.0)
    elif start_pitch_deg < -2.0:
        t, pitch, contact = planing_run(rg.UPPER_WALL, settled_pitch_deg=-1.0)
    else:
        t, pitch, contact = planing_run(rg.LOWER_WALL)
    return pd.DataFrame({"time_s": t, "pitch_deg": np.degrees(pitch), "wall_contact": contact})


def test_regime_map_tabulates_every_case():
    seen = []
    table = rg.regime_map(fake_rig, [-4.0, 0.0, 4.0], [8.0, 9.0], [40.0, 120.0],
                          progress=lambda done, total, row: seen.append((done, total)))
    assert list(table.columns) == rg.MAP_COLUMNS
    assert len(table) == 12 and seen[-1] == (12, 12)
    counts = rg.regimes_found(table)
    assert counts[rg.RICOCHET] == counts[rg.UPPER_WALL_PLANING] == counts[rg.LOWER_WALL_PLANING] == 4
    ricochets = table[table["regime"] == rg.RICOCHET]
    expected = RICOCHET_FREQUENCY * ricochets["towing_speed_m_s"] / 9.0
    assert np.allclose(ricochets["frequency_Hz"], expected, rtol=0.01)
    assert table.loc[table["regime"] != rg.RICOCHET, "frequency_Hz"].isna().all()


def test_regime_map_records_or_raises_a_failing_run():
    def broken(start_pitch_deg, speed, cone_angle_deg):
        raise RuntimeError("cavity closed on the body")

    with pytest.raises(RuntimeError):
        rg.regime_map(broken, [0.0], [9.0], [40.0])
    table = rg.regime_map(broken, [0.0], [9.0], [40.0], on_error="record")
    assert table.loc[0, "regime"] == rg.UNDETERMINED
    assert "cavity closed" in table.loc[0, "error"]


def test_default_map_grid_comes_from_the_rig_assumptions():
    pitches, speeds, cones = rg.default_map_grid()
    assert cones == pytest.approx((40.0, 60.0, 120.0))
    assert min(speeds) >= 7.0 and max(speeds) <= 10.0  # paper section 2 towing range


def test_regime_map_figure_is_a_png(tmp_path):
    table = rg.regime_map(fake_rig, [-4.0, 0.0, 4.0], [8.0, 10.0], [40.0, 60.0])
    fig = rg.plot_regime_map(table)
    assert isinstance(fig, matplotlib.figure.Figure)
    assert len(fig.axes) == 2
    path = tmp_path / "map.png"
    fig.savefig(path, dpi=60)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    import matplotlib.pyplot as plt
    plt.close(fig)


def test_regime_map_figure_draws_stopped_runs_apart_from_undetermined_ones():
    """A case whose run the model stopped (non-empty ``error``, regime "undetermined") gets the STOPPED_STYLE
    marker and legend entry; a run that ran and matched no rule keeps the "undetermined" one.

    Reference: plot_regime_map's rule (commit 51044db), by construction of the three runs: start pitch +4 deg
    stopped (SimulationStop), 0 deg ran and is undetermined (lower wall, pitch drifting 3 deg/s: "not
    steady", as test_undetermined_when_planing_is_not_steady), -4 deg upper-wall planing. Exact: each
    marker's points are the (speed, start pitch) of its cases and no other."""
    def rig(pitch0, speed, cone):
        if pitch0 > 0.0:
            raise RuntimeError("SimulationStop: transom more than a body diameter into the wall")
        if pitch0 == 0.0:
            t = np.linspace(0.0, 2.0, 401)
            return pd.DataFrame({"time_s": t, "pitch_deg": 3.0 * t, "wall_contact": np.full(t.size, rg.LOWER_WALL)})
        return fake_rig(pitch0, speed, cone)

    table = rg.regime_map(rig, [-4.0, 0.0, 4.0], [8.0], [40.0], on_error="record")
    assert table.set_index("start_pitch_deg").loc[0.0, "regime"] == rg.UNDETERMINED
    assert table.set_index("start_pitch_deg").loc[4.0, "regime"] == rg.UNDETERMINED
    fig = rg.plot_regime_map(table)
    labels = [text.get_text() for text in fig.legends[0].get_texts()]
    assert rg.STOPPED_STYLE[2] in labels and "undetermined" in labels
    def offsets(label):
        found = [c for c in fig.axes[0].collections if c.get_label() == label]
        assert len(found) == 1, label
        return found[0].get_offsets().tolist()
    assert offsets(rg.STOPPED_STYLE[2]) == [[8.0, 4.0]]
    assert offsets("undetermined") == [[8.0, 0.0]]
    assert offsets("upper wall planing") == [[8.0, -4.0]]
    import matplotlib.pyplot as plt
    plt.close(fig)


def test_regime_map_figure_has_a_panel_per_cone_and_rotary_angle():
    """The rig part's map over the tank's adapters (column rotary_angle_deg): one panel per pair."""
    table = rg.regime_map(fake_rig, [-4.0, 0.0], [8.0, 10.0], [40.0, 60.0])
    adapters = table[table["cone_angle_deg"] == 40.0].assign(rotary_angle_deg=7.5, start_data="lower-wall trim")
    table = pd.concat([table.assign(rotary_angle_deg=0.0, start_data="grid"), adapters], ignore_index=True)
    assert rg.map_panels(table) == [(40.0, 0.0), (40.0, 7.5), (60.0, 0.0)]
    fig = rg.plot_regime_map(table, columns=2)
    visible = [ax for ax in fig.axes if ax.get_visible()]
    assert len(visible) == 3 and len(fig.axes) == 4  # 2 x 2 layout, the fourth panel hidden
    assert visible[1].get_title() == "cone angle 40 deg, delta_z +7.5 deg"
    import matplotlib.pyplot as plt
    plt.close(fig)
    assert rg.map_panels(table.drop(columns="rotary_angle_deg")) == [(40.0, None), (60.0, None)]


def test_side_wall_contact_is_neither_wall_nor_free():
    # Code 3 (FMU: contact "elsewhere", a side wall) is not planing on the lower or upper wall.
    t = np.linspace(0.0, 2.0, 401)
    d = rg.regime_diagnostics(t, np.zeros(t.size), np.full(t.size, rg.SIDE_WALL))
    assert d.regime == rg.UNDETERMINED
    assert d.lower_fraction == d.upper_fraction == d.free_fraction == 0.0


def test_frequency_comparison_reads_the_paper_value_and_states_its_status():
    # Reference: f = 4.6 Hz, paper section 10 (read from tank_data/tank_test.toml).
    predicted = rg.compare_ricochet_frequency(4.83, status="predicted")
    assert predicted.reference == 4.6 and "section 10" in predicted.reference_source
    assert predicted.relative_error == pytest.approx(0.05, abs=1e-12)
    calibrated = rg.compare_ricochet_frequency(4.6, status="calibrated",
                                               calibrated_parameters=["pitch_inertia_about_pivot"])
    assert calibrated.as_dict()["calibrated_parameters"] == ["pitch_inertia_about_pivot"]
    with pytest.raises(ParameterError, match="must name the parameters"):
        rg.compare_ricochet_frequency(4.6, status="calibrated")
    with pytest.raises(ParameterError, match="calibrated, not predicted"):
        rg.compare_ricochet_frequency(4.6, status="predicted", calibrated_parameters=["fin_span"])


@pytest.mark.parametrize("times, expected_short", [
    ((), True),                      # no sample
    ((0.0,), True),                  # one sample
    ((0.0, 0.25, 0.5), True),        # last sample exactly at the window's start: nothing after it
    ((0.0, 0.5, 0.5001), False),     # one sample after the start: classifiable (then "undetermined" by count)
])
def test_ends_before_window_refuses_runs_without_a_settled_window(times, expected_short):
    """The guard shared by the rig CLI, the recorded-series comparison and the scan: a run is refused when it
    has fewer than two samples or its last time is not after the settle time (0.5 s here); the reason names
    the settle time."""
    frame = pd.DataFrame({"time_s": list(times), "pitch_deg": [0.0] * len(times),
                          "wall_contact": [1] * len(times)})
    reason = rg.ends_before_window(frame, 0.5)
    assert bool(reason) is expected_short
    if expected_short:
        assert "0.5 s" in reason
    else:
        assert rg.classify_run(frame, settle_time=0.5).regime == rg.UNDETERMINED


def test_ends_before_window_names_a_nan_settle_time():
    with pytest.raises(ParameterError, match="ends_before_window: settle_time = nan"):
        rg.ends_before_window(pd.DataFrame({"time_s": [0.0, 1.0]}), math.nan)


def test_regime_map_legend_lists_every_recorded_regime_and_a_single_speed_panel_has_a_narrow_range():
    """A recorded regime ([P] section 10) no case shows is in the legend as 'no case' (its absence is read off
    the figure, not guessed from a missing entry), with no marker (a review of the report's figures, 2026-12-13:
    it had the ricochet's red diamond, which no case shows); the panels of several speeds share the map's speed
    range, a panel of one speed gets a narrow range around it (the review: the 60 and 120 deg panels were one
    column in the 7-10 m/s range)."""
    import matplotlib.pyplot as plt

    table = rg.regime_map(fake_rig, [-4.0, 0.0], [8.0, 10.0], [40.0])
    table = pd.concat([table, rg.regime_map(fake_rig, [-4.0], [9.0], [60.0])], ignore_index=True)
    table = table[table["regime"] != rg.RICOCHET]
    fig = rg.plot_regime_map(table)
    legend = fig.legends[0]
    labels = [text.get_text() for text in legend.get_texts()]
    assert "ricochet: no case" in labels
    recorded = [label for label in labels if label.split(":")[0] in ("lower wall planing", "upper wall planing",
                                                                      "ricochet")]
    assert len(recorded) == 3
    assert labels.index(recorded[0]) < labels.index(recorded[1]) < labels.index(recorded[2])
    (no_case,) = [h for h, label in zip(legend.legend_handles, labels) if label == "ricochet: no case"]
    assert no_case.get_marker() in ("None", "", None) and no_case.get_linestyle() in ("None", "none", "")
    several, single = [ax for ax in fig.axes if ax.get_visible()]
    low, high = several.get_xlim()
    assert low < 8.0 and high > 10.0
    shared = high - low
    low, high = single.get_xlim()
    assert low < 9.0 < high and high - low < 0.6 * shared
    assert 9.0 - low == pytest.approx(high - 9.0)
    plt.close(fig)


def test_regime_map_markers_are_distinct_and_trim_starts_hide_no_grid_start():
    """A review of the report's figures, 2026-12-13: "no contact" and the trim starts' ring were both circles, the
    ring and trim marker lay on the grid start of the same speed, and the title quoted the paper's 4.6 Hz. Now each
    regime, the stopped runs and the ring have their own marker; the trim starts are drawn right of their speed's
    column (trim at +TRIM_COLUMN_OFFSET shifts, neighbours one shift left / right), their rings under them; the
    grid starts stay on the column. Exact: the offsets of the synthetic cases."""
    import matplotlib.pyplot as plt

    markers = [marker for marker, _ in rg.REGIME_STYLE.values()] + [rg.STOPPED_STYLE[0], "o"]  # "o": the ring
    assert len(set(markers)) == len(markers)
    grid = rg.regime_map(fake_rig, [-4.0, 0.0], [8.0, 10.0], [40.0]).assign(start_data="grid", trim_pitch_deg=np.nan)
    trims = rg.regime_map(fake_rig, [-0.1, 0.0, 0.1], [8.0], [40.0])
    trims = trims.assign(start_data=["lower-wall trim -0.1 deg", "lower-wall trim", "lower-wall trim +0.1 deg"],
                         trim_pitch_deg=0.0)
    fig = rg.plot_regime_map(pd.concat([grid, trims], ignore_index=True))
    ax = fig.axes[0]
    shift = rg.TRIM_NEIGHBOUR_SHIFT * 2.0  # of the 2 m/s speed range
    lower = [c for c in ax.collections if c.get_label() == "lower wall planing"][0].get_offsets().tolist()
    expected = [8.0 + shift * (rg.TRIM_COLUMN_OFFSET + k) for k in (-1, 0, 1)]
    drawn = np.array(sorted(lower))
    wanted = np.array(sorted([[8.0, 0.0], [10.0, 0.0]] + [[x, p] for x, p in zip(expected, (-0.1, 0.0, 0.1))]))
    np.testing.assert_allclose(drawn, wanted, rtol=0.0, atol=1e-12)
    (ring,) = [c for c in ax.collections if c.get_label() == rg.TRIM_RING_LABEL]
    assert ring.get_offsets()[:, 0].tolist() == pytest.approx(expected)
    assert ring.get_zorder() < min(c.get_zorder() for c in ax.collections if c is not ring)
    assert all(x > 8.0 + 0.5 * shift for x in ring.get_offsets()[:, 0])  # off the 8 m/s column of the grid
    assert "Hz" not in fig._suptitle.get_text()
    plt.close(fig)


def test_amplitude_spectrum_peaks_where_the_estimate_is_with_the_sine_amplitude():
    # A 4.6 Hz sine of 2 deg over 3 s at 100 Hz: the figure's spectrum peaks at the estimate, height ~2 deg.
    t = np.arange(0.0, 3.0, 0.01)
    pitch = 2.0 * np.sin(2 * np.pi * 4.6 * t)
    spectrum = rg.amplitude_spectrum(t, pitch, settle_time=0.5)
    peak = spectrum.frequency[np.argmax(spectrum.amplitude)]
    estimate = rg.spectral_peak_frequency(t[t >= 0.5], pitch[t >= 0.5])
    assert peak == pytest.approx(estimate, abs=spectrum.frequency[1])
    assert spectrum.amplitude.max() == pytest.approx(2.0, rel=0.02)
    assert spectrum.duration == pytest.approx(2.5) and spectrum.search_floor == pytest.approx(1.5 / 2.5)


def test_the_spectral_peak_refuses_a_signal_without_oscillation_and_a_band_without_a_peak():
    """An audit of 2026-12-13: a constant returned 0.557 Hz, a ramp 0.379 Hz, and a 0.4 Hz tone searched from 1 Hz
    returned 0.90 Hz (the band's edge). Reference: the docstring. A constant or linear signal raises "no spectral
    content"; a band whose largest component sits at its edge with the spectrum rising beyond it gives NaN; a tone
    inside the band is unchanged (4.6 Hz over 2 s at 100 Hz: within 0.01 %)."""
    import math

    import numpy as np

    from supercav_fmu.checks import ParameterError

    time = np.arange(0.0, 2.0, 0.01)
    for flat in (np.full(time.size, 2.0), 0.5 * time):
        with pytest.raises(ParameterError, match="no spectral content"):
            rg.spectral_peak_frequency(time, flat)
    assert math.isnan(rg.spectral_peak_frequency(time, np.sin(2 * np.pi * 0.4 * time), min_frequency=1.0))
    assert math.isnan(rg.spectral_peak_frequency(time, np.sin(2 * np.pi * 30.0 * time), max_frequency=10.0))
    assert rg.spectral_peak_frequency(time, np.sin(2 * np.pi * 4.6 * time)) == pytest.approx(4.6, rel=1e-4)


def test_contact_shares_are_time_shares_for_a_non_uniform_record():
    """An audit of 2026-12-13: 0.5 s on the lower wall at 1 ms, then 0.5 s free at 50 ms, settle time 0, read 98 %
    lower and was classified lower-wall planing. Reference: each sample holds until the next, so the shares are the
    times, 50 % each (to the last sample's step), and no planing regime is named on half the window."""
    import numpy as np

    planing = np.arange(0.0, 0.5, 0.001)
    free = np.arange(0.5, 1.0 + 1e-9, 0.05)
    time = np.concatenate([planing, free])
    contact = np.concatenate([np.full(planing.size, rg.LOWER_WALL), np.full(free.size, rg.NO_WALL)])
    pitch = np.zeros(time.size)
    diagnostics = rg.regime_diagnostics(time, pitch, contact, settle_time=0.0)
    assert diagnostics.lower_fraction == pytest.approx(0.5, abs=0.05)
    assert diagnostics.free_fraction == pytest.approx(0.5, abs=0.05)
    assert diagnostics.regime != rg.LOWER_WALL_PLANING
