"""Motion regimes of the pitch-free tank model: classifier, oscillation frequency, regime maps.

The paper ([P] section 10) recorded three regimes of the model free in pitch, "in dependence on
the starting data":

1. ``"lower_wall_planing"``: steady planing of the model along the lower cavity wall;
2. ``"upper_wall_planing"``: steady planing along the upper cavity wall (Fig. 15);
3. ``"ricochet"``: angular oscillation, ricocheting by turns from the upper and the lower cavity
   walls, at f = 4.6 Hz.

This module adds ``"no_contact"`` (the afterbody stays clear of the walls) and ``"undetermined"``
(none of the rules below holds: the run has not settled, or it is something else).

Classification rules (:func:`regime_diagnostics`), applied to the *settled window* of a run (the
samples with ``time >= settle_time``; by default the first half of the run is discarded as the
initial transient, :attr:`ClassificationThresholds.settle_fraction`):

* ``wall_contact`` is the code of the FMU output of the same name (``supercav_fmu/interface.py``):
  0 no contact, 1 lower wall, 2 upper wall, 3 elsewhere (a side wall). A *wall alternation* is a
  change between lower and upper wall in the sequence of contacts, samples with code 0 or 3 skipped.
  A side-wall contact counts as neither wall nor free. A *contact episode* is a maximal run of that
  sequence on one wall; its contact time is its number of samples times their sample interval. Episodes
  shorter than ``min_contact_dwell`` (default 0.039 s, one period of the model's cavity ringing) are
  dropped before the changes are counted: contact flicker, not a wall-to-wall swing
  (:func:`count_wall_alternations`; ``min_contact_dwell = 0`` is the earlier count, docs/rig-runs.md sections 4-10);
* fewer than ``min_settled_samples`` samples in the window -> ``"undetermined"``;
* at least ``min_wall_alternations`` alternations (of episodes of at least ``min_contact_dwell``) ->
  ``"ricochet"`` (default 4: two full cycles lower-upper-lower-upper-lower);
* else the lower (upper) wall in contact for at least ``dominant_contact_fraction`` of the window
  and the pitch range (max - min) in the window at most ``steady_pitch_range`` ->
  ``"lower_wall_planing"`` (``"upper_wall_planing"``);
* else no contact for at least ``dominant_contact_fraction`` of the window -> ``"no_contact"``
  (whatever the pitch does: a fin-only oscillation is also "no contact");
* else ``"undetermined"``, with the reason in :attr:`RegimeDiagnostics.reason`.

The thresholds are choices of this module (documented defaults, not from [P]); the paper gives
only the qualitative descriptions above.

Frequency (:func:`oscillation_frequency`) is estimated twice, independently: by the peak of a
Hann-windowed, zero-padded FFT with parabolic interpolation of the log-magnitude peak, and by the
mean period between upward mean crossings (with hysteresis against noise, crossing times
interpolated linearly between samples). Their relative difference is reported.

References
----------
[P]  Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone
     cavitators" (``shared/seed``), section 10.
[Q]  J. O. Smith, "Spectral Audio Signal Processing", W3K Publishing, 2011: quadratic
     interpolation of spectral peaks (parabolic fit to the log-magnitude of three bins).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Iterable

import numpy as np
import pandas as pd
from scipy import signal as sps

from supercav_fmu.checks import ParameterError, check_finite, check_positive, check_range

LOWER_WALL_PLANING = "lower_wall_planing"
UPPER_WALL_PLANING = "upper_wall_planing"
RICOCHET = "ricochet"
NO_CONTACT = "no_contact"
UNDETERMINED = "undetermined"

#: Every label :func:`classify_regime` can return.
REGIMES = (LOWER_WALL_PLANING, UPPER_WALL_PLANING, RICOCHET, NO_CONTACT, UNDETERMINED)
#: The regimes the paper recorded ([P] section 10).
RECORDED_REGIMES = (LOWER_WALL_PLANING, UPPER_WALL_PLANING, RICOCHET)

#: wall_contact codes, as the FMU output ``wall_contact`` (supercav_fmu/interface.py).
NO_WALL = 0
LOWER_WALL = 1
UPPER_WALL = 2
SIDE_WALL = 3
WALL_CONTACT_CODES = (NO_WALL, LOWER_WALL, UPPER_WALL, SIDE_WALL)

#: Period of the model's tank-cavity ringing [s]: the cavitation number of the rig's ringing reference
#: run (8.5 m/s, psi0 = -6.9 deg, 40 deg cone, delta_z = 0; ``validation.rig_convergence.RINGING_CASE``)
#: has its spectral peak over 0.3-1 s at 25.8 / 26.0 / 26.1 Hz at internal steps of 1 / 0.5 / 0.25 ms
#: (period 38.8 / 38.5 / 38.3 ms, measured 2026-12-12, docs/rig-runs.md section 11): the frequency does not
#: move with the step, the amplitude does (section 10). 38.8 ms rounded up to the millisecond.
CAVITY_RINGING_PERIOD = 0.039


# --------------------------------------------------------------------------------------------
# Input checks
# --------------------------------------------------------------------------------------------

def _as_series(name: str, values, where: str) -> np.ndarray:
    arr = np.asarray(values, dtype=float)
    if arr.ndim != 1:
        raise ParameterError(f"{where}: {name} must be one-dimensional, has shape {arr.shape}")
    check_finite(name, arr, where)
    return arr


def _check_time(time: np.ndarray, where: str, minimum: int = 2) -> None:
    if time.size < minimum:
        raise ParameterError(f"{where}: time has {time.size} samples; at least {minimum} are needed")
    steps = np.diff(time)
    if np.any(steps <= 0.0):
        i = int(np.argmax(steps <= 0.0))
        raise ParameterError(f"{where}: time must be strictly increasing; time[{i}] = {time[i]:g} s, "
                             f"time[{i + 1}] = {time[i + 1]:g} s")


def _same_length(where: str, **arrays: np.ndarray) -> None:
    lengths = {name: arr.size for name, arr in arrays.items()}
    if len(set(lengths.values())) != 1:
        raise ParameterError(f"{where}: arrays differ in length: {lengths}")


# --------------------------------------------------------------------------------------------
# Classifier
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class ClassificationThresholds:
    """Thresholds of the regime rules (choices of this module, not from the paper).

    Attributes
    ----------
    settle_fraction : float
        Share of the run discarded as the initial transient when no ``settle_time`` is given [1].
    dominant_contact_fraction : float
        Share of the settled window a wall (or no contact) must hold to name the regime [1].
    min_wall_alternations : int
        Lower/upper side changes that make a ricochet (4 = two full cycles) [1].
    min_contact_dwell : float
        Shortest contact episode that counts in the alternations [s] (:func:`count_wall_alternations`);
        default :data:`CAVITY_RINGING_PERIOD` (0.039 s, 4 samples at the rig's 0.01 s communication step).
        Reason: the model's ventilated tank cavity rings at about 26 Hz, with an amplitude set mostly by
        the internal step (docs/rig-runs.md sections 10-11); while the tail crosses the narrow band
        between the walls the ringing makes it touch one wall, then the other, for a sample or two, and
        a contact made by one ringing cycle lasts less than its period. A tail that stays on a wall for
        a ringing period or more is a wall contact of the swing. The number is the ringing period, not
        a fit to any case's verdict or to the paper's 4.6 Hz; a ricochet at 4.6 Hz whose contacts last
        a quarter of its period (54 ms) passes it. (Whether such a ricochet is then counted depends on the
        window: in the map's 0.5 s, 14 of 24 phases, docs/tank-rig.md section 4.) It also drops the contacts of a
        genuine wall-to-wall
        oscillation so fast that they last under 39 ms (above about 6.5 Hz at that quarter period).
        0 counts every contact sample: the earlier rule (docs/rig-runs.md sections 4-10).
    steady_pitch_range : float
        Largest pitch range (max - min) over the settled window of a *steady* planing [rad];
        default 1 deg, chosen as about a sixth of the angle through which the first assumed tail crossed the
        cavity gap (6 deg); on the default rig (``tank_data/rig_assumptions.toml``) that band is 3.9 deg at
        8.5 m/s (``validation.rig_geometry``; re-measured 2026-12-13), so 1 deg is about a quarter of it.
    min_settled_samples : int
        Fewest samples in the settled window for any verdict but "undetermined" [1]; default 10
        (0.2 s of the paper's 50 frame/s video).
    """

    settle_fraction: float = 0.5
    dominant_contact_fraction: float = 0.8
    min_wall_alternations: int = 4
    min_contact_dwell: float = CAVITY_RINGING_PERIOD
    steady_pitch_range: float = math.radians(1.0)
    min_settled_samples: int = 10

    def __post_init__(self):
        where = "ClassificationThresholds"
        check_range("settle_fraction", self.settle_fraction, 0.0, 1.0, where, "1", high_inclusive=False)
        check_range("dominant_contact_fraction", self.dominant_contact_fraction, 0.5, 1.0, where, "1",
                    low_inclusive=False)
        check_range("min_wall_alternations", self.min_wall_alternations, 1, 1e6, where, "1")
        check_range("min_contact_dwell", self.min_contact_dwell, 0.0, 10.0, where, "s")
        check_positive("steady_pitch_range", self.steady_pitch_range, where, "rad")
        check_range("min_settled_samples", self.min_settled_samples, 2, 1e9, where, "1")


@dataclass(frozen=True)
class RegimeDiagnostics:
    """The verdict of :func:`regime_diagnostics` and the numbers behind it.

    Attributes
    ----------
    regime : str
        One of :data:`REGIMES`.
    reason : str
        Which rule decided, in words.
    window_start, window_end : float
        Settled window [s].
    n_samples : int
        Samples in the window.
    lower_fraction, upper_fraction, free_fraction : float
        Shares of the window in contact with the lower wall, the upper wall, neither [1].
    wall_alternations : int
        Lower/upper side changes in the window, between contact episodes of at least
        ``min_contact_dwell``.
    pitch_range : float
        Max - min pitch over the window [rad].
    mean_pitch : float
        Mean pitch over the window [rad].
    all_wall_alternations : int
        Lower/upper side changes in the window counting every contact sample (``min_contact_dwell = 0``:
        the earlier count, docs/rig-runs.md sections 4-10), for audit.
    """

    regime: str
    reason: str
    window_start: float
    window_end: float
    n_samples: int
    lower_fraction: float
    upper_fraction: float
    free_fraction: float
    wall_alternations: int
    pitch_range: float
    mean_pitch: float
    all_wall_alternations: int = 0


def count_wall_alternations(wall_contact, time=None, *, min_dwell: float = 0.0) -> int:
    """Number of changes between lower and upper wall in the sequence of wall contacts.

    Samples without contact (0) or on a side wall (3) are skipped, so lower, free, upper counts one
    change. The remaining sequence falls into *contact episodes*, maximal runs on one wall; an
    episode's contact time is the sum of the sample intervals of its samples (sample i stands for
    ``time[i + 1] - time[i]``, the last one for the interval before it), so free samples inside a
    run do not lengthen it. Episodes with a contact time below ``min_dwell`` are dropped (contact
    flicker), neighbouring episodes on the same wall then join, and the changes between the episodes
    left are counted. With ``min_dwell = 0`` every episode counts: the plain count of changes.

    Parameters
    ----------
    wall_contact : array_like
        Contact code per sample: 0 none, 1 lower wall, 2 upper wall, 3 side wall [1].
    time : array_like, optional
        Strictly increasing sample times [s], as long as ``wall_contact``; needed when ``min_dwell > 0``.
    min_dwell : float
        Shortest contact episode that counts [s] (:attr:`ClassificationThresholds.min_contact_dwell`).
    """
    where = "count_wall_alternations"
    check_range("min_dwell", min_dwell, 0.0, math.inf, where, "s")
    codes = np.asarray(wall_contact, dtype=float)
    on_wall = (codes == LOWER_WALL) | (codes == UPPER_WALL)
    sides = codes[on_wall]
    if sides.size < 2:
        return 0
    if min_dwell > 0.0:
        if time is None:
            raise ParameterError(f"{where}: min_dwell = {min_dwell:g} s needs the sample times")
        time = _as_series("time", time, where)
        _same_length(where, time=time, wall_contact=codes)
        _check_time(time, where)
        steps = np.diff(time)
        durations = np.append(steps, steps[-1])[on_wall]
        starts = np.flatnonzero(np.r_[True, np.diff(sides) != 0])
        contact_time = np.add.reduceat(durations, starts)
        sides = sides[starts][contact_time >= min_dwell]
        if sides.size < 2:
            return 0
    return int(np.count_nonzero(np.diff(sides)))


def settled_window_start(time, settle_time: float | None = None,
                         settle_fraction: float = ClassificationThresholds.settle_fraction) -> float:
    """Start of the settled window [s]: ``settle_time`` if given, else after ``settle_fraction`` of the run."""
    time = np.asarray(time, dtype=float)
    if settle_time is not None:
        check_range("settle_time", settle_time, -math.inf, math.inf, "settled_window_start", "s")
        return float(settle_time)
    return float(time[0] + settle_fraction * (time[-1] - time[0]))


def regime_diagnostics(time, pitch, wall_contact, *, settle_time: float | None = None,
                       thresholds: ClassificationThresholds | None = None) -> RegimeDiagnostics:
    """Classify a pitch-free run and return the numbers behind the verdict (rules: module docstring).

    Parameters
    ----------
    time : array_like
        Strictly increasing sample times [s].
    pitch : array_like
        Pitch angle psi of the model [rad], > 0 nose up.
    wall_contact : array_like
        Contact code per sample [1]: 0 none, 1 lower wall, 2 upper wall, 3 side wall (the FMU's
        ``wall_contact``).
    settle_time : float, optional
        Start of the settled window [s]; default: after ``thresholds.settle_fraction`` of the run.
    thresholds : ClassificationThresholds, optional

    Returns
    -------
    RegimeDiagnostics
    """
    where = "regime_diagnostics"
    thresholds = thresholds or ClassificationThresholds()
    time = _as_series("time", time, where)
    pitch = _as_series("pitch", pitch, where)
    contact = _as_series("wall_contact", wall_contact, where)
    _same_length(where, time=time, pitch=pitch, wall_contact=contact)
    _check_time(time, where)
    unknown = ~np.isin(contact, WALL_CONTACT_CODES)
    if np.any(unknown):
        i = int(np.argmax(unknown))
        raise ParameterError(f"{where}: wall_contact[{i}] = {contact[i]:g} is not a contact code "
                             f"{WALL_CONTACT_CODES} (0 none, 1 lower, 2 upper, 3 side wall)")
    start = settled_window_start(time, settle_time, thresholds.settle_fraction)
    inside = time >= start
    n = int(np.count_nonzero(inside))
    end = float(time[-1])
    if n == 0:
        return RegimeDiagnostics(UNDETERMINED, f"no sample after the settle time {start:g} s", start, end,
                                 0, math.nan, math.nan, math.nan, 0, math.nan, math.nan)
    codes = contact[inside]
    window_pitch = pitch[inside]
    window_time = time[inside]
    lower, upper, free = (_time_share(codes == code, window_time) for code in (LOWER_WALL, UPPER_WALL, NO_WALL))
    alternations = (count_wall_alternations(codes, window_time, min_dwell=thresholds.min_contact_dwell)
                    if n >= 2 else 0)
    all_alternations = count_wall_alternations(codes)
    pitch_range = float(np.ptp(window_pitch))
    mean_pitch = float(np.mean(window_pitch))
    share = thresholds.dominant_contact_fraction
    steady = pitch_range <= thresholds.steady_pitch_range
    range_text = (f"pitch range {math.degrees(pitch_range):.3g} deg "
                  f"{'<=' if steady else '>'} {math.degrees(thresholds.steady_pitch_range):.3g} deg")

    def verdict(regime: str, reason: str) -> RegimeDiagnostics:
        return RegimeDiagnostics(regime, reason, start, end, n, lower, upper, free, alternations,
                                 pitch_range, mean_pitch, all_alternations)

    dwell_text = (f"contact episodes >= {thresholds.min_contact_dwell * 1e3:.3g} ms; "
                  f"{all_alternations} counting every contact")

    if n < thresholds.min_settled_samples:
        return verdict(UNDETERMINED, f"only {n} samples in the settled window "
                                     f"(< {thresholds.min_settled_samples})")
    if alternations >= thresholds.min_wall_alternations:
        return verdict(RICOCHET, f"{alternations} lower/upper wall alternations "
                                 f">= {thresholds.min_wall_alternations} ({dwell_text})")
    for fraction, regime, wall in ((lower, LOWER_WALL_PLANING, "lower"),
                                   (upper, UPPER_WALL_PLANING, "upper")):
        if fraction >= share:
            if steady:
                return verdict(regime, f"{wall} wall in contact {fraction:.0%} of the window, {range_text}")
            return verdict(UNDETERMINED, f"{wall} wall in contact {fraction:.0%} of the window but "
                                         f"not steady: {range_text}")
    if free >= share:
        return verdict(NO_CONTACT, f"no wall contact {free:.0%} of the window")
    return verdict(UNDETERMINED, f"no rule holds: lower {lower:.0%}, upper {upper:.0%}, none {free:.0%}, "
                                 f"{alternations} alternations ({dwell_text}), {range_text}")


def classify_regime(time, pitch, wall_contact, *, settle_time: float | None = None,
                    thresholds: ClassificationThresholds | None = None) -> str:
    """Name the regime of a pitch-free run: one of :data:`REGIMES` (rules: module docstring).

    Parameters as :func:`regime_diagnostics` (pitch in radians).
    """
    return regime_diagnostics(time, pitch, wall_contact, settle_time=settle_time,
                              thresholds=thresholds).regime


def _run_columns(frame: pd.DataFrame, where: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    missing = [c for c in ("time_s", "pitch_deg", "wall_contact") if c not in frame]
    if missing:
        raise ParameterError(f"{where}: run frame lacks columns {missing} "
                             f"(has {list(frame.columns)})")
    return (frame["time_s"].to_numpy(dtype=float), np.radians(frame["pitch_deg"].to_numpy(dtype=float)),
            frame["wall_contact"].to_numpy(dtype=float))


def classify_run(frame: pd.DataFrame, **kwargs) -> RegimeDiagnostics:
    """:func:`regime_diagnostics` of a run frame with ``time_s`` [s], ``pitch_deg`` [deg], ``wall_contact``."""
    time, pitch, contact = _run_columns(frame, "classify_run")
    return regime_diagnostics(time, pitch, contact, **kwargs)


def ends_before_window(frame: pd.DataFrame, settle_time: float) -> str:
    """Why a run frame cannot be classified over the window from ``settle_time`` [s]: it has fewer than two
    samples or its last ``time_s`` is not after ``settle_time``; ``""`` when it can (then classify it with
    :func:`classify_run` and ``settle_time``). Shared by the rig's command line, the recorded-series
    comparison and the ricochet scan, so that all three refuse the same runs with the same words."""
    check_range("settle_time", settle_time, -math.inf, math.inf, "ends_before_window", "s")
    if len(frame) < 2 or float(frame["time_s"].iloc[-1]) <= settle_time:
        return f"the run ends before the classifier's settled window starts at {settle_time:g} s"
    return ""


# --------------------------------------------------------------------------------------------
# Frequency
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class FrequencyEstimate:
    """Two independent estimates of the dominant oscillation frequency of a signal.

    Attributes
    ----------
    spectral : float
        Peak of the Hann-windowed, zero-padded spectrum, parabolic interpolation [Hz].
    crossings : float
        From the mean period between upward mean crossings [Hz]; NaN with fewer than two crossings.
    relative_difference : float
        ``|spectral - crossings| / spectral`` [1] (NaN if ``crossings`` is NaN).
    agree : bool
        ``relative_difference <= tolerance``.
    tolerance : float
        The agreement tolerance used [1].
    n_cycles : int
        Whole cycles between the first and last upward crossing.
    duration : float
        Length of the analysed window [s].
    sample_rate : float
        [Hz] (of the uniform grid analysed).
    resolution : float
        Rayleigh resolution ``1 / duration`` of the raw spectrum [Hz] (the interpolated peak is
        much finer for a clean single tone; the crossings estimate has its own error).
    """

    spectral: float
    crossings: float
    relative_difference: float
    agree: bool
    tolerance: float
    n_cycles: int
    duration: float
    sample_rate: float
    resolution: float

    @property
    def value(self) -> float:
        """The reported frequency: the spectral estimate [Hz]."""
        return self.spectral


def _median_step(time: np.ndarray, rtol: float = 1e-6) -> tuple[float, bool]:
    """(the median sample step [s], whether every step is within ``rtol`` of it: a uniform grid)."""
    steps = np.diff(time)
    step = float(np.median(steps))
    return step, bool(np.max(np.abs(steps - step)) <= rtol * step)


def _uniform(time: np.ndarray, values: np.ndarray, rtol: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
    """The samples on a uniform grid (linear interpolation at the median step if not uniform)."""
    step, uniform = _median_step(time, rtol)
    if uniform:
        return time, values
    grid = time[0] + step * np.arange(int(math.floor((time[-1] - time[0]) / step)) + 1)
    return grid, np.interp(grid, time, values)


def _time_share(flags: np.ndarray, time: np.ndarray) -> float:
    """Share of the time [1] during which ``flags`` hold, each sample holding until the next (the last for the
    step before it); on a uniform grid the share of samples, exactly (an audit of 2026-12-13: the shares counted
    samples, so 0.5 s at 1 ms then 0.5 s at 50 ms read 98 % for a 50 % share)."""
    if flags.size < 2 or _median_step(time)[1]:
        return float(np.mean(flags))
    steps = np.diff(time)
    weights = np.append(steps, steps[-1])
    return float(np.sum(weights * flags) / np.sum(weights))


#: Detrended amplitude below which :func:`spectral_peak_frequency` finds no oscillation, as a share of the signal's
#: peak-to-peak range [1] (round-off of the linear detrending is ~1e-16 of it; a real oscillation is far above).
NO_OSCILLATION = 1.0e-9


def spectral_peak_frequency(time, values, *, min_frequency: float | None = None,
                            max_frequency: float | None = None, zero_padding: int = 16) -> float:
    """Dominant frequency by a Hann-windowed, zero-padded FFT with parabolic peak interpolation [Hz].

    The signal is linearly detrended, multiplied by a Hann window, zero-padded to at least
    ``zero_padding`` times its length (next power of two), and the largest magnitude bin in
    ``[min_frequency, max_frequency]`` is refined by a parabola through the log-magnitudes of it and
    its two neighbours ([Q]).

    Parameters
    ----------
    time : array_like
        Uniform, strictly increasing sample times [s] (non-uniform samples are first interpolated
        linearly onto a uniform grid at the median step).
    values : array_like
        The signal (any unit).
    min_frequency : float, optional
        Lowest frequency searched [Hz]; default 1.5 / duration (at least 1.5 cycles in the window,
        which keeps the detrending residue at 0 Hz out).
    max_frequency : float, optional
        Highest frequency searched [Hz]; default the Nyquist frequency.
    zero_padding : int
        Minimum padding factor [1].

    Returns
    -------
    float
        The peak [Hz]; NaN when the band holds no peak: its largest component sits at an edge of the band with the
        spectrum still rising beyond it, i.e. the dominant content lies outside the band (an audit of 2026-12-13:
        a 0.4 Hz tone searched from 1 Hz returned 0.90 Hz, the band's edge).

    Raises
    ------
    ParameterError
        Fewer than 8 samples, or no oscillation (a constant or linear signal: nothing left after the detrending,
        which until that audit returned 0.56 Hz for a constant).
    """
    where = "spectral_peak_frequency"
    time = _as_series("time", time, where)
    values = _as_series("values", values, where)
    _same_length(where, time=time, values=values)
    _check_time(time, where, minimum=8)
    time, values = _uniform(time, values)
    step = time[1] - time[0]
    n = values.size
    duration = n * step
    nyquist = 0.5 / step
    low = 1.5 / duration if min_frequency is None else float(min_frequency)
    high = nyquist if max_frequency is None else float(max_frequency)
    check_range("min_frequency", low, 0.0, nyquist, where, "Hz")
    check_range("max_frequency", high, low, nyquist, where, "Hz", low_inclusive=False)
    detrended = sps.detrend(values, type="linear")
    spread = float(np.ptp(values))
    if not spread > 0.0 or float(np.max(np.abs(detrended))) <= NO_OSCILLATION * spread:
        raise ParameterError(f"{where}: no spectral content in [{low:g}, {high:g}] Hz (a constant or linear signal: "
                             f"nothing oscillates once its linear trend is removed)")
    x = detrended * np.hanning(n)
    nfft = 1 << int(math.ceil(math.log2(max(n * zero_padding, 2 * n))))
    magnitude = np.abs(np.fft.rfft(x, nfft))
    freqs = np.fft.rfftfreq(nfft, step)
    band = np.flatnonzero((freqs >= low) & (freqs <= high))
    if band.size == 0 or not np.any(magnitude[band] > 0):
        raise ParameterError(f"{where}: no spectral content in [{low:g}, {high:g}] Hz")
    k = int(band[np.argmax(magnitude[band])])
    rises_below = k == band[0] and k > 0 and magnitude[k - 1] > magnitude[k]
    rises_above = k == band[-1] and k + 1 < magnitude.size and magnitude[k + 1] > magnitude[k]
    if rises_below or rises_above:
        return math.nan
    if 0 < k < magnitude.size - 1 and np.all(magnitude[k - 1:k + 2] > 0):
        a, b, c = np.log(magnitude[k - 1:k + 2])
        denominator = a - 2.0 * b + c
        offset = 0.5 * (a - c) / denominator if denominator != 0 else 0.0
    else:
        offset = 0.0
    return float((k + offset) * (freqs[1] - freqs[0]))


def _settled_uniform(where: str, time, values, name: str, settle_time: float | None):
    """``(time [s], values)`` checked (same length, at least 8 samples), cut to ``time >= settle_time`` when
    given and put on a uniform grid (:func:`_uniform`); ``name`` is the values' name in the messages."""
    time = _as_series("time", time, where)
    values = _as_series(name, values, where)
    _same_length(where, **{"time": time, name: values})
    if settle_time is not None:
        keep = time >= settle_time
        time, values = time[keep], values[keep]
    _check_time(time, where, minimum=8)
    return _uniform(time, values)


@dataclass(frozen=True)
class AmplitudeSpectrum:
    """Single-sided amplitude spectrum of a signal, as :func:`spectral_peak_frequency` searches it.

    Attributes
    ----------
    frequency : numpy.ndarray
        Bin frequencies [Hz] of the zero-padded FFT.
    amplitude : numpy.ndarray
        Amplitude of a sine at that frequency (unit of the signal): the Hann-windowed magnitude
        times 2 / (sum of the window).
    search_floor : float
        The lowest frequency :func:`spectral_peak_frequency` searches by default, 1.5 / duration [Hz].
    duration : float
        Length of the analysed record, samples x step [s].
    """

    frequency: np.ndarray
    amplitude: np.ndarray
    search_floor: float
    duration: float


def amplitude_spectrum(time, values, *, settle_time: float | None = None,
                       zero_padding: int = 16) -> AmplitudeSpectrum:
    """The detrended, Hann-windowed, zero-padded spectrum of :func:`spectral_peak_frequency`, scaled to amplitude.

    For figures: the same window, detrending and padding as the frequency estimate, so that its peak is
    where the estimate is (the estimate itself is :func:`spectral_peak_frequency`).

    Parameters
    ----------
    time : array_like
        Strictly increasing sample times [s] (non-uniform samples are interpolated onto the median step).
    values : array_like
        The signal (any unit; the amplitude is in the same unit).
    settle_time : float, optional
        Analyse only ``time >= settle_time`` [s].
    zero_padding : int
        Minimum padding factor [1].

    Returns
    -------
    AmplitudeSpectrum
    """
    time, values = _settled_uniform("amplitude_spectrum", time, values, "values", settle_time)
    step = time[1] - time[0]
    n = values.size
    window = np.hanning(n)
    nfft = 1 << int(math.ceil(math.log2(max(n * zero_padding, 2 * n))))
    magnitude = np.abs(np.fft.rfft(sps.detrend(values, type="linear") * window, nfft))
    duration = float(n * step)
    return AmplitudeSpectrum(np.fft.rfftfreq(nfft, step), magnitude * 2.0 / window.sum(), 1.5 / duration,
                             duration)


def _low_pass(time: np.ndarray, values: np.ndarray, cutoff: float) -> np.ndarray:
    """Zero-phase 4th-order Butterworth low-pass at ``cutoff`` [Hz] of uniform samples.

    The signal is returned unchanged when the cutoff is above 0.8 of the Nyquist frequency or the
    record is too short (< 30 samples) for the filter's edge transients.
    """
    nyquist = 0.5 / (time[1] - time[0])
    if not 0.0 < cutoff < 0.8 * nyquist or values.size < 30:
        return values
    sos = sps.butter(4, cutoff / nyquist, output="sos")
    return sps.sosfiltfilt(sos, values)


def upward_crossing_times(time, values, *, hysteresis: float = 0.5) -> np.ndarray:
    """Times [s] at which the detrended signal crosses zero upwards, with hysteresis.

    A crossing counts only when the signal goes from below ``-h`` to above ``+h``,
    ``h = hysteresis * std(signal)``; its time is the last zero crossing in between, interpolated
    linearly between the two samples around it.

    Parameters
    ----------
    time : array_like
        Strictly increasing sample times [s].
    values : array_like
        The signal (any unit); its linear trend is removed first.
    hysteresis : float
        Half-width of the dead band in standard deviations of the signal [1].
    """
    where = "upward_crossing_times"
    time = _as_series("time", time, where)
    values = _as_series("values", values, where)
    _same_length(where, time=time, values=values)
    _check_time(time, where)
    check_range("hysteresis", hysteresis, 0.0, 3.0, where, "1")
    x = sps.detrend(values, type="linear")
    band = hysteresis * float(np.std(x))
    beyond = np.flatnonzero((x > band) | (x < -band))
    if beyond.size < 2:
        return np.empty(0)
    state = np.where(x[beyond] > band, 1, -1)
    rises = np.flatnonzero((state[1:] == 1) & (state[:-1] == -1)) + 1
    times = []
    for r in rises:
        start, stop = beyond[r - 1], beyond[r]  # last sample below -h, first above +h
        segment = x[start:stop + 1]
        up = np.flatnonzero((segment[:-1] <= 0.0) & (segment[1:] > 0.0))
        i = start + int(up[-1])
        fraction = -x[i] / (x[i + 1] - x[i])
        times.append(time[i] + fraction * (time[i + 1] - time[i]))
    return np.asarray(times)


def oscillation_frequency(time, signal, *, settle_time: float | None = None,
                          min_frequency: float | None = None, max_frequency: float | None = None,
                          hysteresis: float = 0.5, smoothing: float | None = 4.0,
                          tolerance: float = 0.02) -> FrequencyEstimate:
    """Dominant oscillation frequency of ``signal`` by spectrum and by zero crossings.

    Non-uniform samples are first interpolated linearly onto a uniform grid at the median step.

    Parameters
    ----------
    time : array_like
        Strictly increasing sample times [s].
    signal : array_like
        E.g. the pitch angle (any unit).
    settle_time : float, optional
        Analyse only ``time >= settle_time`` [s] (discard the initial transient).
    min_frequency, max_frequency : float, optional
        Search band of the spectral peak [Hz] (see :func:`spectral_peak_frequency`).
    hysteresis : float
        Dead band of the crossing detector in standard deviations [1].
    smoothing : float or None
        Before the crossings are counted, the signal is low-passed (4th-order Butterworth, zero
        phase) at ``smoothing`` times the spectral peak frequency, so that wide-band noise does not
        add crossings; None or 0 counts the raw signal. The filter passes the oscillation itself
        unchanged in phase, so the crossing period stays an estimate of its own (it is not pulled
        towards the spectral value); without it, white noise of 10 % of the amplitude at 1 kHz
        sampling adds spurious crossings.
    tolerance : float
        Relative difference of the two estimates below which they "agree" [1].

    Returns
    -------
    FrequencyEstimate
    """
    where = "oscillation_frequency"
    check_range("tolerance", tolerance, 0.0, 1.0, where, "1")
    time, values = _settled_uniform(where, time, signal, "signal", settle_time)
    spectral = spectral_peak_frequency(time, values, min_frequency=min_frequency,
                                       max_frequency=max_frequency)
    crossing_signal = _low_pass(time, values, smoothing * spectral) if smoothing else values
    ups = upward_crossing_times(time, crossing_signal, hysteresis=hysteresis)
    if ups.size >= 2:
        crossings = (ups.size - 1) / (ups[-1] - ups[0])
        difference = abs(spectral - crossings) / spectral
    else:
        crossings = difference = math.nan
    step = float(np.median(np.diff(time)))
    duration = float(time[-1] - time[0] + step)
    return FrequencyEstimate(spectral=spectral, crossings=float(crossings),
                             relative_difference=float(difference),
                             agree=bool(difference <= tolerance), tolerance=tolerance,
                             n_cycles=max(int(ups.size) - 1, 0), duration=duration,
                             sample_rate=1.0 / step, resolution=1.0 / duration)


@dataclass(frozen=True)
class FrequencyComparison:
    """A simulated ricochet frequency against the paper's 4.6 Hz, labelled predicted or calibrated.

    Attributes
    ----------
    computed : float
        Simulated frequency [Hz].
    reference : float
        Paper value [Hz] (read from ``tank_data/tank_test.toml``).
    reference_source : str
        Where the reference comes from.
    relative_error : float
        ``(computed - reference) / reference`` [1].
    status : str
        "predicted" (no rig quantity fitted on the tank frequency) or "calibrated".
    calibrated_parameters : tuple of str
        The rig parameters fitted on the 4.6 Hz (empty when predicted).
    """

    computed: float
    reference: float
    reference_source: str
    relative_error: float
    status: str
    calibrated_parameters: tuple[str, ...]

    def as_dict(self) -> dict:
        """JSON-safe dictionary (for results.json)."""
        return {"computed_Hz": self.computed, "reference_Hz": self.reference,
                "reference_source": self.reference_source, "relative_error": self.relative_error,
                "status": self.status, "calibrated_parameters": list(self.calibrated_parameters)}


def compare_ricochet_frequency(computed, *, status: str, calibrated_parameters: Iterable[str] = (),
                               tank_test=None) -> FrequencyComparison:
    """Compare a simulated ricochet frequency with the paper's (section 10), stating its status.

    Parameters
    ----------
    computed : float or FrequencyEstimate
        Simulated frequency [Hz] (an estimate gives its spectral value).
    status : {"predicted", "calibrated"}
        "calibrated" when any rig quantity was fitted on the tank frequency; then
        ``calibrated_parameters`` must name them. "predicted" requires that none was.
    calibrated_parameters : iterable of str
        Names of the fitted rig parameters.
    tank_test : TankTest, optional
        Loaded tank data (default: ``validation.tank_data.load_tank_test()``).

    Raises
    ------
    ParameterError
        Unknown status, a calibrated comparison without parameters, or a predicted one with some.
    """
    where = "compare_ricochet_frequency"
    parameters = tuple(calibrated_parameters)
    if status not in ("predicted", "calibrated"):
        raise ParameterError(f"{where}: status = {status!r} is not 'predicted' or 'calibrated'")
    if status == "calibrated" and not parameters:
        raise ParameterError(f"{where}: a calibrated frequency must name the parameters fitted on it")
    if status == "predicted" and parameters:
        raise ParameterError(f"{where}: parameters {parameters} were fitted, so the frequency is "
                             f"calibrated, not predicted")
    value = computed.spectral if isinstance(computed, FrequencyEstimate) else float(computed)
    check_positive("computed", value, where, "Hz")
    if tank_test is None:
        from validation.tank_data import load_tank_test

        tank_test = load_tank_test()
    reference = tank_test.regime(RICOCHET).frequency
    return FrequencyComparison(computed=value, reference=reference.value,
                               reference_source=reference.source,
                               relative_error=(value - reference.value) / reference.value,
                               status=status, calibrated_parameters=parameters)


# --------------------------------------------------------------------------------------------
# Regime map
# --------------------------------------------------------------------------------------------

#: Columns of the table returned by :func:`regime_map`.
MAP_COLUMNS = ["start_pitch_deg", "towing_speed_m_s", "cone_angle_deg", "regime", "reason",
               "frequency_Hz", "frequency_crossings_Hz", "lower_fraction", "upper_fraction",
               "free_fraction", "wall_alternations", "pitch_range_deg", "mean_pitch_deg", "error"]

RunCase = Callable[[float, float, float], pd.DataFrame]


def regime_map(run: RunCase, start_pitches_deg: Iterable[float], speeds: Iterable[float],
               cone_angles_deg: Iterable[float], *, settle_time: float | None = None,
               thresholds: ClassificationThresholds | None = None, on_error: str = "raise",
               progress: Callable[[int, int, dict], None] | None = None) -> pd.DataFrame:
    """Run and classify every case of a grid: starting pitch x towing speed x cone angle.

    Parameters
    ----------
    run : callable
        ``run(start_pitch_deg, speed, cone_angle_deg) -> DataFrame`` with ``time_s`` [s],
        ``pitch_deg`` [deg] and ``wall_contact`` (0 none, 1 lower, 2 upper, 3 side wall: the FMU's
        codes); speed in m/s.
        (The rig runner is another module's; this function only calls it.)
    start_pitches_deg, speeds, cone_angles_deg : iterable of float
        Grid axes [deg], [m/s], [deg].
    settle_time : float, optional
        Passed to the classifier [s].
    thresholds : ClassificationThresholds, optional
    on_error : {"raise", "record"}
        What to do when ``run`` raises: re-raise, or record the message in the ``error`` column and
        the regime as "undetermined".
    progress : callable, optional
        ``progress(done, total, row)`` after each case (e.g. for a console bar).

    Returns
    -------
    pandas.DataFrame
        One row per case, columns :data:`MAP_COLUMNS`. ``frequency_Hz`` is the spectral estimate
        of the pitch oscillation for "ricochet" cases (NaN otherwise).
    """
    if on_error not in ("raise", "record"):
        raise ParameterError(f"regime_map: on_error = {on_error!r} is not 'raise' or 'record'")
    cases = [(float(p), float(v), float(b)) for b in cone_angles_deg for v in speeds
             for p in start_pitches_deg]
    rows = []
    for done, (pitch0, speed, cone) in enumerate(cases, start=1):
        row = dict.fromkeys(MAP_COLUMNS, math.nan)
        row.update(start_pitch_deg=pitch0, towing_speed_m_s=speed, cone_angle_deg=cone, error="")
        try:
            frame = run(pitch0, speed, cone)
            diag = classify_run(frame, settle_time=settle_time, thresholds=thresholds)
        except Exception as exc:  # noqa: BLE001 - recorded on request, re-raised otherwise
            if on_error == "raise":
                raise
            row.update(regime=UNDETERMINED, reason="the run failed", error=f"{type(exc).__name__}: {exc}",
                       wall_alternations=0)
        else:
            row.update(regime=diag.regime, reason=diag.reason, lower_fraction=diag.lower_fraction,
                       upper_fraction=diag.upper_fraction, free_fraction=diag.free_fraction,
                       wall_alternations=diag.wall_alternations,
                       pitch_range_deg=math.degrees(diag.pitch_range),
                       mean_pitch_deg=math.degrees(diag.mean_pitch))
            if diag.regime == RICOCHET:
                time, pitch, _ = _run_columns(frame, "regime_map")
                estimate = oscillation_frequency(time, pitch, settle_time=diag.window_start)
                row.update(frequency_Hz=estimate.spectral, frequency_crossings_Hz=estimate.crossings)
        rows.append(row)
        if progress is not None:
            progress(done, len(cases), row)
    return pd.DataFrame(rows, columns=MAP_COLUMNS)


def default_map_grid(path=None) -> tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...]]:
    """The study grid of ``tank_data/rig_assumptions.toml``: (start pitches [deg], speeds [m/s], cones [deg])."""
    from validation.tank_data import load_rig_assumptions

    rig = load_rig_assumptions(path)
    return (tuple(math.degrees(p) for p in rig.map_start_pitch), tuple(rig.map_towing_speed),
            tuple(math.degrees(b) for b in rig.map_cone_angle))


def regimes_found(table: pd.DataFrame) -> dict[str, int]:
    """How many cases of a regime map fall in each regime (every label of :data:`REGIMES`)."""
    counts = table["regime"].value_counts()
    return {name: int(counts.get(name, 0)) for name in REGIMES}


# --------------------------------------------------------------------------------------------
# Plotting (kept apart from the classification)
# --------------------------------------------------------------------------------------------

#: Marker and colour of each regime in the map figure.
REGIME_STYLE = {
    LOWER_WALL_PLANING: ("v", "tab:blue"),
    UPPER_WALL_PLANING: ("^", "tab:orange"),
    RICOCHET: ("D", "tab:red"),
    NO_CONTACT: ("*", "tab:green"),  # not a circle: the circle is the trim starts' ring (TRIM_RING_STYLE)
    UNDETERMINED: ("x", "tab:gray"),
}
#: Marker, colour and legend label of the map's cases whose run failed or was stopped by the model (a
#: non-empty ``error``; classified "undetermined", drawn apart from the runs that ran and matched no rule).
STOPPED_STYLE = ("s", "black", "stopped by the model or failed (see the table's error column)")


#: Horizontal shift of a trim start's neighbours in :func:`plot_regime_map` [share of the speed range].
TRIM_NEIGHBOUR_SHIFT = 0.04
#: Where the trim starts are drawn in :func:`plot_regime_map`: their column's speed plus this many
#: :data:`TRIM_NEIGHBOUR_SHIFT` (the trim itself; its neighbours one shift left / right), so that neither they nor
#: their rings hide a grid start of the same speed.
TRIM_COLUMN_OFFSET = 2.5
#: Size [pt^2], edge colour, line width and line style of the open ring drawn under each trim start.
TRIM_RING_STYLE = (170, "0.3", 0.8, (0, (2.0, 1.5)))
#: Legend label of the trim starts' rings.
TRIM_RING_LABEL = "start at a model trim (dashed ring, right of its speed; left/right: 0.1 deg below/above)"
#: Entries per row of the map's legend.
MAP_LEGEND_COLUMNS = 4
#: Half-width [m/s] of the speed range of a panel with a single towing speed.
SINGLE_SPEED_MARGIN = 0.5


def map_panels(table: pd.DataFrame) -> list[tuple[float, float | None]]:
    """Panels of :func:`plot_regime_map`: ``(cone angle [deg], rotary angle [deg] or None)`` in order.

    One panel per cone angle; with a ``rotary_angle_deg`` column (the rig part's adapters), one per
    (cone angle, rotary angle) pair present, cones ascending, then rotary angles ascending.
    """
    if "rotary_angle_deg" not in table:
        return [(float(cone), None) for cone in sorted(table["cone_angle_deg"].unique())]
    pairs = {(float(b), float(r)) for b, r in zip(table["cone_angle_deg"], table["rotary_angle_deg"])}
    return sorted(pairs)


def _speed_limits(speeds: np.ndarray, shift: float) -> tuple[float, float]:
    """Towing-speed range of a map panel [m/s]: every speed of ``speeds`` and the trim starts drawn up to
    ``(TRIM_COLUMN_OFFSET + 1) * shift`` [m/s] right of their speed, with a margin (10 % of the speed range,
    at least two shifts left and ``(TRIM_COLUMN_OFFSET + 2) * shift`` right; a single speed: centred on it,
    1.2 times the larger of :data:`SINGLE_SPEED_MARGIN` and that right reach either side)."""
    low, high = float(np.min(speeds)), float(np.max(speeds))
    reach = (TRIM_COLUMN_OFFSET + 2.0) * shift
    if high <= low:
        half = 1.2 * max(SINGLE_SPEED_MARGIN, reach)
        return low - half, high + half
    return low - max(0.1 * (high - low), 2.0 * shift), high + max(0.1 * (high - low), reach)


def _map_legend_handles(axes) -> dict:
    """Legend entries of :func:`plot_regime_map`, label -> handle, in the order of :data:`REGIME_STYLE`, then
    the others; a recorded regime ([P] section 10) that no case shows is listed as "<regime>: no case"
    with an empty handle (no marker: nothing of it is drawn), so that its absence is read off the legend."""
    from matplotlib.lines import Line2D

    found = {}
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            found.setdefault(label, handle)
    handles = {}
    for regime in REGIME_STYLE:
        name = regime.replace("_", " ")
        if name in found:
            handles[name] = found.pop(name)
        elif regime in RECORDED_REGIMES:
            handles[f"{name}: no case"] = Line2D([], [], marker="None", ls="None", gid="no case")
    handles.update(found)
    return handles


def plot_regime_map(table: pd.DataFrame, *, title: str = "Regime map of the pitch-free rig (simulated)",
                    columns: int = 4):
    """Figure of a regime map: one panel per cone angle (and rotary angle), towing speed x starting pitch.

    The panels with more than one towing speed share the map's speed range; a panel with a single speed gets a
    narrow range around it (:data:`SINGLE_SPEED_MARGIN`). Each regime has its own marker (:data:`REGIME_STYLE`;
    runs the model stopped :data:`STOPPED_STYLE`). The starts derived from a model trim are drawn right of their
    speed's column (:data:`TRIM_COLUMN_OFFSET`: the trim, its neighbours 0.1 deg below / above left / right of it),
    each over a dashed open ring (:data:`TRIM_RING_STYLE`), so that they hide no grid start. The legend lists
    every recorded regime ([P] section 10); one no case shows as "<regime>: no case", without a marker.

    Parameters
    ----------
    table : pandas.DataFrame
        From :func:`regime_map`; optional columns ``rotary_angle_deg`` [deg] (one panel per cone and
        rotary angle, :func:`map_panels`), ``start_data`` (rows other than "grid" are starts derived
        from a model trim: drawn ringed, beside the column) and ``trim_pitch_deg`` [deg] (the trim they derive
        from: a start below it is drawn left of the trim, one above it right).
    title : str
        Figure title; it should say what is simulated and what it is compared with.
    columns : int
        Panels per row.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    panels = map_panels(table)
    if not panels:
        raise ParameterError("plot_regime_map: the table is empty")
    check_range("columns", columns, 1, 100, "plot_regime_map", "1")
    n_cols = min(len(panels), int(columns))
    n_rows = -(-len(panels) // n_cols)
    fig, axes = plt.subplots(n_rows, n_cols, figsize=(4.2 * n_cols, 3.6 * n_rows + 0.6), sharey=True,
                             squeeze=False)
    flat = list(axes.ravel())
    speeds = table["towing_speed_m_s"].to_numpy(dtype=float)
    spread = np.ptp(speeds) if speeds.size else 0.0
    shift = TRIM_NEIGHBOUR_SHIFT * (spread if spread > 0.0 else 1.0)
    common = _speed_limits(speeds, shift)
    ring_size, ring_colour, ring_width, ring_style = TRIM_RING_STYLE
    for ax, (cone, rotary) in zip(flat, panels):
        part = table[table["cone_angle_deg"] == cone]
        if rotary is not None:
            part = part[part["rotary_angle_deg"] == rotary]
        x = part["towing_speed_m_s"].astype(float)
        derived = (part["start_data"] != "grid") if "start_data" in part else pd.Series(False, part.index)
        # trim starts right of their speed's column (below the trim: left of it, above: right), off the grid starts
        offset = pd.Series(0.0, part.index)
        if "trim_pitch_deg" in part:
            offset = (part["start_pitch_deg"] - part["trim_pitch_deg"]).fillna(0.0)
        x = x + np.where(derived, shift * (TRIM_COLUMN_OFFSET + np.sign(np.round(offset.to_numpy(dtype=float), 9))),
                         0.0)
        stopped = (part["error"].fillna("").astype(str) != "") if "error" in part else pd.Series(False, part.index)
        if derived.any():
            ax.scatter(x[derived], part.loc[derived, "start_pitch_deg"], marker="o", s=ring_size, facecolors="none",
                       edgecolors=ring_colour, linewidths=ring_width, linestyles=[ring_style], label=TRIM_RING_LABEL,
                       zorder=1)
        for regime, (marker, colour) in REGIME_STYLE.items():
            cases = (part["regime"] == regime) & ~stopped
            if cases.any():
                ax.scatter(x[cases], part.loc[cases, "start_pitch_deg"], marker=marker, color=colour,
                           s=90 if marker == "*" else 60, label=regime.replace("_", " "), zorder=3)
        if stopped.any():
            marker, colour, label = STOPPED_STYLE
            ax.scatter(x[stopped], part.loc[stopped, "start_pitch_deg"], marker=marker, s=28, facecolors="none",
                       edgecolors=colour, linewidths=1.0, label=label, zorder=3)
        for index, case in part[part["regime"] == RICOCHET].iterrows():
            if np.isfinite(case["frequency_Hz"]):
                ax.annotate(f"{case['frequency_Hz']:.2f} Hz", (x[index],
                            case["start_pitch_deg"]), textcoords="offset points", xytext=(5, 5),
                            fontsize=7)
        name = f"cone angle {cone:g} deg"
        ax.set_title(name if rotary is None else f"{name}, delta_z {rotary:+g} deg", fontsize=9)
        ax.set_xlabel("towing speed [m/s]")
        ax.grid(True, alpha=0.3)
        own = np.unique(part["towing_speed_m_s"].to_numpy(dtype=float))
        if own.size == 1:  # one speed: a narrow range around it, not the map's empty one
            ax.set_xlim(*_speed_limits(own, shift))
            ax.set_xticks([own[0] - SINGLE_SPEED_MARGIN, own[0], own[0] + SINGLE_SPEED_MARGIN])
        else:
            ax.set_xlim(*common)
    for ax in flat[len(panels):]:
        ax.set_visible(False)
    for row in axes:
        row[0].set_ylabel("starting pitch [deg]")
    handles = list(_map_legend_handles(flat).items())
    legend_columns = min(len(handles), MAP_LEGEND_COLUMNS)
    legend_rows = -(-len(handles) // legend_columns)
    # matplotlib fills a legend column by column: reordered so that the entries read row by row
    ordered = [handles[r * legend_columns + c] for c in range(legend_columns) for r in range(legend_rows)
               if r * legend_columns + c < len(handles)]
    fig.legend([handle for _, handle in ordered], [label for label, _ in ordered], loc="lower center",
               ncol=legend_columns, fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, (0.25 * legend_rows + 0.1) / (3.6 * n_rows + 0.6) + 0.02, 1, 0.95))
    return fig
