"""Figures of the rig part (plotting only; the runs and verdicts come from :mod:`validation.rig`).

* ``rig_time_series``: pitch and wall contact of one run per recorded regime ([P] section 10); where
  no case of the map was classified so, the closest case, labelled with its own verdict.
* ``rig_regime_map``: :func:`validation.regimes.plot_regime_map` of the map.
* ``rig_spectrum``: pitch spectrum of the ricochet run (or of the closest candidate, labelled), with
  the paper's 4.6 Hz and the tolerance band, the band the estimate does not search and, for a ricochet, the
  checked estimate (:func:`draw_spectrum`; the spectrum is :func:`validation.regimes.amplitude_spectrum`).
* ``rig_pulsation``: one lower-wall trim neighbour with the model's gas balance and with the cavity
  pressure held (:mod:`validation.rig_pulsation`, a diagnostic): pitch and sigma against time.
* ``rig_mass_balance``: lower- and upper-wall planing among the grid starts against the mass centre's
  offset aft of the pivot, per adapter (:mod:`validation.rig_mass_balance`, a sensitivity).
* ``rig_long_runs``: pitch and wall contact of every run the 2 s diagnostic classified a ricochet
  (:func:`validation.rig_pulsation.long_runs`), its frequencies and one period of the paper's 4.6 Hz.
* ``rig_recorded_<name>``: a recorded series of ``tank_data`` and the simulated run from its starting data
  (:mod:`validation.recorded_runs`; only when a user has listed one: [P] prints none).

Every figure says its runs are simulated, on an ASSUMED rig (:data:`ASSUMED_RIG`, :data:`ASSUMED_CAPTION`).
"""

from __future__ import annotations

import math
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import regimes as rg  # noqa: E402
from . import report  # noqa: E402

PART = "rig"
SOURCE = "paper section 10 (regimes, f = 4.6 Hz); section 2 (tank conditions)"
CONTACT_LABELS = {0: "none", 1: "lower", 2: "upper", 3: "side"}
#: What the figures say of the rig (every quantity [P] does not give is in tank_data/rig_assumptions.toml).
ASSUMED_RIG = "rig ASSUMED (length, body, mass, inertia, pivot, fins: tank_data/rig_assumptions.toml)"
#: The same for a caption.
ASSUMED_CAPTION = ("All runs simulated on an ASSUMED rig: [P] gives no model length, body, mass, inertia, pivot or "
                   "fins; tank_data/rig_assumptions.toml, docs/tank-rig.md section 3.")
#: Characters per line of a figure's wrapped title.
TITLE_WIDTH = 95
#: Characters per inch of figure width of a wrapped 9 pt suptitle (about 13.5 fit).
SUPTITLE_CHARACTERS_PER_INCH = 12


def representative_cases(table, frames):
    """{regime: (key, label)} for the three recorded regimes: a case that counts as evidence of it
    (:func:`validation.rig.regime_evidence`), else one classified so but not evidence (started on, or
    beside and departing from, the model's own trim; labelled so), else the closest case."""
    from .rig import nearest_candidate, regime_evidence, row_key

    chosen = {}
    for regime in rg.RECORDED_REGIMES:
        found = table[table["regime"] == regime]
        evidence = regime_evidence(table, regime, frames)
        if len(evidence):
            row, label = evidence.iloc[0], f"{regime.replace('_', ' ')} (classified)"
        elif len(found):
            row = found.iloc[0]
            label = (f"{regime.replace('_', ' ')} (classified, but started on or beside the model's own trim: "
                     f"not evidence)")
        else:
            row = nearest_candidate(table, regime)
            if row is None:
                continue
            verdict = row["regime"] if not row["error"] else "stopped"
            label = f"NOT FOUND: closest to {regime.replace('_', ' ')} (classified {verdict})"
        key = row_key(row)
        if key in frames:
            chosen[regime] = (key, label)
    return chosen


def _pitch_and_contact(top, bottom, frame, settle_time, title):
    """Pitch [deg] on ``top`` and the wall-contact code on ``bottom`` of one run frame, the classified window's
    start dotted, ``title`` over ``top``."""
    top.plot(frame["time_s"], frame["pitch_deg"], color="C0")
    bottom.step(frame["time_s"], frame["wall_contact"], where="post", color="C3")
    for axis in (top, bottom):
        axis.axvline(settle_time, color="grey", ls=":", lw=1)
        axis.grid(alpha=0.3)
    top.set_title(title, fontsize=8)
    bottom.set_yticks(list(CONTACT_LABELS), list(CONTACT_LABELS.values()))
    bottom.set_xlabel("time [s]")


def time_series_figure(table, frames, settle_time):
    """Pitch [deg] and wall contact of the representative run of each recorded regime."""
    chosen = representative_cases(table, frames)
    figure, axes = plt.subplots(2, 3, figsize=(13, 5.5), sharex=True, squeeze=False)
    for column, regime in enumerate(rg.RECORDED_REGIMES):
        top, bottom = axes[0][column], axes[1][column]
        if regime not in chosen:
            top.set_title(f"{regime.replace('_', ' ')}: no run")
            continue
        key, label = chosen[regime]
        frame = frames[key]
        title = f"{label}\npsi0 {key[0]:.4g} deg, V {key[1]:g} m/s, beta_n {key[2]:g} deg, delta_z {key[3]:+g} deg"
        if frame.attrs.get("stop_reason", ""):
            title += "\n(stopped by the model)"
        _pitch_and_contact(top, bottom, frame, settle_time, title)
    return _finish_columns(figure, axes, f"Simulated runs of the pitch-free rig through the FMU (the paper prints no "
                                         f"time series); {ASSUMED_RIG}. Dotted: start of the classified window",
                           "pitch psi [deg] (+ nose up)", "wall contact (FMU code)")


def _finish_columns(figure, axes, title, pitch_label="pitch psi [deg]", contact_label="wall contact"):
    """Label the first column of a pitch / contact grid (:func:`_pitch_and_contact` columns), title it, lay out."""
    axes[0][0].set_ylabel(pitch_label)
    axes[1][0].set_ylabel(contact_label)
    figure.suptitle(textwrap.fill(title, int(SUPTITLE_CHARACTERS_PER_INCH * figure.get_figwidth())), fontsize=9)
    figure.tight_layout()
    return figure


def draw_spectrum(spectrum, reference, tolerance, title, estimate=None):
    """Amplitude spectrum of a simulated pitch record against the paper's ricochet frequency.

    Parameters
    ----------
    spectrum : validation.regimes.AmplitudeSpectrum or None
        Of the pitch [deg] over the settled window (:func:`validation.regimes.amplitude_spectrum`); None when
        the window holds too few samples (only the reference is drawn).
    reference : float
        The paper's ricochet frequency [Hz] (4.6 Hz, [P] section 10), drawn dashed with its band.
    tolerance : float
        Relative tolerance of the check [1], drawn as the band ``reference * (1 +/- tolerance)``.
    title : str
        Figure title (wrapped to :data:`TITLE_WIDTH` characters a line).
    estimate : float, optional
        The check's spectral estimate [Hz] (:func:`validation.rig.settled_frequency`), drawn as a solid line;
        None when no check reads this run.

    Returns
    -------
    matplotlib.figure.Figure
    """
    figure, axis = plt.subplots(figsize=(7.5, 4.4))
    if spectrum is not None:
        axis.plot(spectrum.frequency, spectrum.amplitude, color="C0",
                  label=f"simulated pitch, {spectrum.duration:.2f} s window (zero-padded: a smooth interpolation)")
        # the record's own resolution, 1 / window: the zero-padded curve between these bins carries no new
        # information (a review of 2026-12-13)
        bins = np.arange(0.0, min(20.0, float(spectrum.frequency[-1])) + 1e-9, 1.0 / spectrum.duration)
        axis.plot(bins, np.interp(bins, spectrum.frequency, spectrum.amplitude), "o", color="C0", ms=4,
                  label=f"independent bins, every 1 / window = {1.0 / spectrum.duration:.2f} Hz")
        axis.axvspan(0.0, spectrum.search_floor, color="grey", alpha=0.15,
                     label=f"below {spectrum.search_floor:.2f} Hz (1.5 / window): not searched by the estimate")
    axis.axvline(reference, color="C3", ls="--", label=f"paper {reference:g} Hz (section 10)")
    axis.axvspan(reference * (1 - tolerance), reference * (1 + tolerance), color="C3", alpha=0.15,
                 label=f"tolerance +/-{tolerance:.1%}")
    if estimate is not None:
        axis.axvline(estimate, color="C0", lw=1.5, label=f"simulated estimate {estimate:.2f} Hz (checked)")
    axis.set_xlim(0.0, 20.0)
    axis.set_xlabel("frequency [Hz]")
    axis.set_ylabel("pitch amplitude [deg]")
    axis.set_title(textwrap.fill(title, TITLE_WIDTH), fontsize=8)
    axis.grid(alpha=0.3)
    axis.legend(fontsize=7)
    figure.tight_layout()
    return figure


def spectrum_figure(frame, settle_time, reference, tolerance, label, estimate=None):
    """:func:`draw_spectrum` of the pitch [deg] of a run ``frame`` after ``settle_time`` [s]."""
    settled = int((frame["time_s"] >= settle_time).sum())
    spectrum = (rg.amplitude_spectrum(frame["time_s"], frame["pitch_deg"], settle_time=settle_time)
                if settled >= 8 else None)
    return draw_spectrum(spectrum, reference, tolerance, label, estimate)


def _case_caption(case) -> str:
    """A map case in words for a caption: start, speed, cone, adapter and the trim it was derived from."""
    trim = "" if math.isnan(case.trim_pitch_deg) else f", the trim at psi* {case.trim_pitch_deg:.3f} deg"
    return (f"{case.start_data}, psi0 {case.start_pitch_deg:.3f} deg, {case.speed:g} m/s, {case.cone_angle_deg:g} deg "
            f"cone, delta_z {case.rotary_angle_deg:+g} deg{trim}")


#: Line style and width of the gas treatments in ``rig_pulsation``, in the order given: the diagnostics' curves can
#: coincide (sigma with p_c or sigma held), so they differ in dash as well as colour.
PULSATION_STYLES = (("-", 1.0), ("--", 1.6), (":", 2.0))


def pulsation_figure(case, frames_by_treatment, settle_time, tank_sigma=None):
    """Pitch deviation from the trim and cavitation number of one rig case under each gas treatment.

    Each treatment has its own colour and line style (:data:`PULSATION_STYLES`: solid, dashed, dotted), so that
    curves that coincide stay apart; one legend for both panels, below them, also names the starting offset
    (dash-dotted), the start of the classified window (dotted vertical) and the tank's sigma band.

    Parameters
    ----------
    case : validation.rig.MapCase
        The start beside a trim (its ``trim_pitch_deg`` [deg] is written in the title).
    frames_by_treatment : dict
        ``{treatment: run frame}`` of :mod:`validation.rig_pulsation`; the treatment
        :data:`validation.rig_pulsation.GAS_BALANCE` is labelled as the shipped model.
    settle_time : float
        Start of the classified window [s], dotted.
    tank_sigma : (float, float), optional
        The cavitation-number range of the tank tests [1] ([P] section 2: 0.03-0.04), drawn as a band.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .rig_pulsation import GAS_BALANCE

    figure, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6.4), sharex=True)
    for index, (treatment, frame) in enumerate(frames_by_treatment.items()):
        label = f"{treatment} (shipped model)" if treatment == GAS_BALANCE else f"{treatment} (diagnostic)"
        line, width = PULSATION_STYLES[index % len(PULSATION_STYLES)]
        style = {"color": f"C{index}", "ls": line, "lw": width, "label": label}
        top.plot(frame["time_s"], frame["pitch_deg"] - case.trim_pitch_deg, **style)
        bottom.plot(frame["time_s"], frame["cavitation_number"], **style)
    offset = case.start_pitch_deg - case.trim_pitch_deg
    for sign in (-1.0, 1.0):
        top.axhline(sign * abs(offset), color="grey", ls="-.", lw=0.8,
                    label=f"+/- the starting offset |psi0 - psi*| = {abs(offset):.2g} deg" if sign > 0 else None)
    if tank_sigma is not None:
        bottom.axhspan(*tank_sigma, color="grey", alpha=0.2,
                       label=f"tank tests {tank_sigma[0]:g}-{tank_sigma[1]:g} ([P] section 2)")
    for axis in (top, bottom):
        axis.axvline(settle_time, color="grey", ls=":", lw=1,
                     label=f"start of the classified window ({settle_time:g} s)" if axis is top else None)
        axis.grid(alpha=0.3)
    top.set_ylabel("psi - psi* [deg]")
    bottom.set_ylabel("cavitation number sigma [1]")
    bottom.set_xlabel("time [s]")
    top.set_title(f"Simulated, {ASSUMED_RIG}\n{case.start_data}: psi0 {case.start_pitch_deg:.4g} deg, psi* (the "
                  f"model's trim) {case.trim_pitch_deg:.4g} deg, V {case.speed:g} m/s, beta_n {case.cone_angle_deg:g} "
                  f"deg, delta_z {case.rotary_angle_deg:+g} deg\n'p_c held' / 'sigma held' (cavity_pressure_mode "
                  f"1 / 2) are diagnostics, not the shipped model", fontsize=8)
    entries = {}
    for axis in (top, bottom):  # one legend for both panels, below them (the curves fill the panels)
        for handle, label in zip(*axis.get_legend_handles_labels()):
            entries.setdefault(label, handle)
    figure.legend(list(entries.values()), list(entries), loc="lower center", ncol=2, fontsize=7, frameon=False)
    figure.tight_layout(rect=(0.0, 0.11, 1.0, 1.0))
    return figure


#: Horizontal spacing of the adapters' points at one offset in ``rig_mass_balance`` [share of one offset's category]:
#: equal counts would otherwise hide one another.
MASS_BALANCE_DODGE = 0.15


def _dodged(positions, index, count):
    """``positions`` (the offsets' category positions 0, 1, ...) shifted for the ``index``-th of ``count`` adapters by
    :data:`MASS_BALANCE_DODGE` of a category, centred."""
    return [position + (index - 0.5 * (count - 1)) * MASS_BALANCE_DODGE for position in positions]


def mass_balance_figure(rows, own_offset: float = 0.0):
    """Grid starts classified lower- (left) and upper-wall planing (right) against the mass centre's offset.

    Parameters
    ----------
    rows : pandas.DataFrame
        :func:`validation.rig_mass_balance.balance_table` rows (``mass_centre_offset_m`` [m],
        ``rotary_angle_deg`` [deg], ``regime``). One line per rotary-angle adapter; the adapters' points at one
        offset are drawn side by side (:func:`_dodged`), so that equal counts stay visible.
    own_offset : float
        The report's rig's own offset [m] (:func:`validation.rig_mass_balance.own_offset`), named in the title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    figure, axes = plt.subplots(1, 2, figsize=(9, 3.8), sharey=True)
    offsets = sorted(set(rows["mass_centre_offset_m"]))
    # the offsets as categories, evenly spaced and labelled with their values, the adapters side by side in each and
    # not joined (a review of 2026-12-13: dodged on a numeric axis, the joined points read as other offsets)
    positions = list(range(len(offsets)))
    groups = list(rows.groupby("rotary_angle_deg"))
    markers = "osD^v<>p"
    for axis, regime in zip(axes, (rg.LOWER_WALL_PLANING, rg.UPPER_WALL_PLANING)):
        for index, (rotary, group) in enumerate(groups):
            counts = [int(((group["mass_centre_offset_m"] == offset) & (group["regime"] == regime)).sum())
                      for offset in offsets]
            total = int((group["mass_centre_offset_m"] == offsets[0]).sum())
            axis.plot(_dodged(positions, index, len(groups)), counts, marker=markers[index % len(markers)], ms=6,
                      ls="none", color=f"C{index}", label=f"delta_z {rotary:+g} deg (of {total})")
        for position, offset in zip(positions, offsets):
            if math.isclose(offset, own_offset, abs_tol=1e-9):
                axis.axvspan(position - 0.45, position + 0.45, color="0.9", zorder=0)
        axis.set_title(f"{regime.replace('_', ' ')} (simulated)", fontsize=9)
        axis.set_xlabel("mass centre aft of the pivot d [m]")
        axis.set_xticks(positions, [f"{offset:g}" for offset in offsets])
        axis.set_xlim(-0.5, len(offsets) - 0.5)
        axis.grid(alpha=0.3, axis="y")
    axes[0].set_ylabel("grid starts classified")
    axes[1].legend(fontsize=7)
    figure.suptitle(f"Sensitivity: the ASSUMED rig with a gravity moment m g d about its pivot, the model's gas "
                    f"balance; d = {own_offset:g} m (shaded) is the report's rig.\nThe adapters' points at one d are "
                    f"drawn side by side", fontsize=8)
    figure.tight_layout()
    return figure


def long_run_frequencies(rows):
    """``{(treatment, case key): (spectral [Hz], crossings [Hz])}`` of the ricochet rows of
    :func:`validation.rig_pulsation.long_runs` (the keys of its ``frames``)."""
    from .rig import row_key

    ricochets = rows[rows["regime"] == rg.RICOCHET]
    return {(row["gas"], row_key(row)): (float(row["frequency_Hz"]), float(row["frequency_crossings_Hz"]))
            for _, row in ricochets.iterrows()}


#: Runs a row in :func:`long_run_figure`.
LONG_RUN_COLUMNS = 4


def _period_bar(axis, start, reference):
    """A bar one period of the paper's ``reference`` frequency [Hz] long, from ``start`` [s], above the data."""
    low, high = axis.get_ylim()
    level = high + 0.08 * (high - low)
    label = f"one period at {reference:g} Hz (paper section 10)"
    axis.plot([start, start + 1.0 / reference], [level, level], color="k", lw=3, solid_capstyle="butt", label=label)
    # above the bar from its start, inside the panel (beside its end it ran past narrow panels' right edge)
    axis.annotate(label, (start, level), xytext=(0, 3), textcoords="offset points", va="bottom", fontsize=7)
    axis.set_ylim(low, high + 0.2 * (high - low))


def long_run_figure(ricochets, settle_time, frequencies=None, reference=None):
    """Pitch (top) and wall contact (bottom) of the 2 s runs classified a ricochet, one column each.

    Parameters
    ----------
    ricochets : dict
        ``(treatment, case key) -> run frame`` (:func:`validation.rig_pulsation.long_runs`).
    settle_time : float
        Start of the classified window [s], dotted.
    frequencies : dict, optional
        ``(treatment, case key) -> (spectral, crossings)`` [Hz] (:func:`long_run_frequencies`), written in the
        column titles against ``reference``.
    reference : float, optional
        The paper's ricochet frequency [Hz]; drawn as a bar one period long on each pitch panel.

    Returns
    -------
    matplotlib.figure.Figure
    """
    count = len(ricochets)
    frequencies = frequencies or {}
    # at most LONG_RUN_COLUMNS runs a row (a review of 2026-12-13: eight runs in one row made a 37 x 6 inch figure whose
    # titles could not be read at a browser's width)
    columns = max(1, min(count, LONG_RUN_COLUMNS))
    rows = max(1, math.ceil(count / columns))
    # one subfigure a row of runs, so that the titles of one row do not set the gap between pitch and contact
    figure = plt.figure(figsize=(4.2 * columns, 5.0 * rows + 0.6), layout="constrained")
    blocks = [block.subplots(2, columns, sharex=True, squeeze=False, gridspec_kw={"height_ratios": (2.0, 1.0)})
              for block in (figure.subfigures(rows, 1, squeeze=False)[:, 0])]
    axes = [[None] * count, [None] * count]
    for index in range(rows * columns):
        row, column = divmod(index, columns)
        if index < count:
            axes[0][index], axes[1][index] = blocks[row][0][column], blocks[row][1][column]
        else:
            blocks[row][0][column].set_visible(False)
            blocks[row][1][column].set_visible(False)
    for column, ((treatment, key), frame) in enumerate(ricochets.items()):
        title = (f"{treatment}: psi0 {key[0]:+g} deg, V {key[1]:g} m/s,\nbeta_n {key[2]:g} deg, "
                 f"delta_z {key[3]:+g} deg")
        if (treatment, key) in frequencies:
            spectral, crossings = frequencies[(treatment, key)]
            title += f"\nsimulated f = {spectral:.2f} / {crossings:.2f} Hz (spectral / crossings)"
            if reference:
                title += f",\n{100.0 * (spectral / reference - 1.0):+.0f} % against {reference:g} Hz"
        _pitch_and_contact(axes[0][column], axes[1][column], frame, settle_time, title)
        if reference:
            _period_bar(axes[0][column], settle_time, reference)
    end = max(float(frame["time_s"].iloc[-1]) for frame in ricochets.values())
    for block in blocks:
        block[0][0].set_ylabel("pitch psi [deg]")
        block[1][0].set_ylabel("wall contact")
    title = (f"Simulated {end:g} s runs classified a ricochet over {settle_time:g}-{end:g} s (a diagnostic outside the "
             f"checks; 'p_c held' is an option of the model, not its gas balance); {ASSUMED_RIG}. Dotted: start of "
             f"the classified window")
    figure.suptitle(textwrap.fill(title, int(SUPTITLE_CHARACTERS_PER_INCH * figure.get_figwidth())), fontsize=9)
    return figure


def recorded_run_figure(comparison, settle_time):
    """Recorded (black) and simulated (colour) pitch [deg] and wall contact of one
    :class:`validation.recorded_runs.RecordedComparison`."""
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    recorded, simulated = comparison.recorded, comparison.simulated
    if simulated is not None:
        _pitch_and_contact(top, bottom, simulated, settle_time,
                           f"{comparison.path}, listed under {comparison.regime}: simulated "
                           f"{comparison.simulated_regime or '-'}, recorded {comparison.recorded_regime or '-'}")
    else:
        top.set_title(f"{comparison.path}: not simulated ({comparison.reason})", fontsize=8)
    if "pitch_deg" in recorded:
        top.plot(recorded["time_s"], recorded["pitch_deg"], color="k", lw=1, label="recorded")
    if "wall_contact" in recorded:
        bottom.step(recorded["time_s"], recorded["wall_contact"], where="post", color="k", lw=1)
    if simulated is not None:
        top.plot([], [], color="C0", label="simulated (shipped model, through the FMU)")
    if top.get_legend_handles_labels()[0]:   # a series with neither pitch_deg nor a run has no line
        top.legend(fontsize=7)
    top.set_ylabel("pitch psi [deg]")
    bottom.set_ylabel("wall contact")
    bottom.set_yticks(list(CONTACT_LABELS), list(CONTACT_LABELS.values()))
    bottom.set_xlabel("time from the record's first sample [s]")
    figure.tight_layout()
    return figure


def _saved(out_dir, name: str, figure, **fields):
    """Register ``figure`` as the rig part's figure ``name`` (:func:`validation.report.register_figure`, which saves it
    as PNG; ``fields``: its caption, compared_with, tolerance and source) and close it; returns the record."""
    try:
        return report.register_figure(out_dir, PART, name, figure=figure, **fields)
    finally:
        plt.close(figure)


def write_recorded_figures(out_dir, found):
    """Draw and register ``rig_recorded_<name>`` for every comparison of ``found``; returns the records."""
    from .rig import SETTLE_TIME

    records = []
    for comparison in found:
        figure = recorded_run_figure(comparison, SETTLE_TIME)
        records.append(_saved(
            out_dir, f"recorded_{comparison.name}", figure,
            caption=(f"Recorded series {comparison.path} ({comparison.source}) and the rig run the shipped model "
                     f"makes from its starting data (validation/recorded_runs.py); table recorded_series.csv"
                     if comparison.simulated is not None else
                     f"Recorded series {comparison.path} ({comparison.source}); NOT simulated: {comparison.reason}"),
            compared_with=f"the recorded series, listed under {comparison.regime}", tolerance="",
            source="tank_data/tank_test.toml; paper section 10"))
    return records


def _case_title(key) -> str:
    """``psi0 .. deg, V .. m/s, beta_n .. deg, delta_z .. deg`` of a case key (:func:`validation.rig.row_key`)."""
    return f"psi0 {key[0]:.4g} deg, V {key[1]:g} m/s, beta_n {key[2]:g} deg, delta_z {key[3]:+g} deg"


def _spectrum_inputs(table, frames, spectrum_case):
    """(frame, case key, title, estimate [Hz] or None) of the ``rig_spectrum`` figure: the main ricochet check's
    run with the check's estimate, else the closest case (None when there is none)."""
    from .rig import settled_frequency

    if spectrum_case is not None:
        key = spectrum_case
        return (frames[key], key, f"Ricochet run ({_case_title(key)}): pitch spectrum (simulated) vs 4.6 Hz",
                settled_frequency(frames[key]).spectral)
    chosen = representative_cases(table, frames).get(rg.RICOCHET)
    if not chosen:
        return None
    key = chosen[0]
    return (frames[key], key, f"NO ricochet found: pitch spectrum of the closest case ({_case_title(key)}; most wall "
                              f"alternations, then largest pitch range); not a ricochet, 0.5 s window: resolution "
                              f"2 Hz", None)


def cavitator_name(cone_angle_deg: float) -> str:
    """A tank cavitator in words for a figure: "disk" (180 deg) or "<beta> deg cone"."""
    return "disk" if cone_angle_deg >= 180.0 else f"{cone_angle_deg:g} deg cone"


def tank_sigma_figure(rows, printed: tuple[float, float], calibrated: str = "disk"):
    """The model's cavitation number at the tank's air supply per cavitator (:mod:`validation.tank_sigma` rows:
    marker at the printed mid-points, bar over the printed supplies and Fr_d speeds) against the printed range
    ``printed`` = (low, high) [1], shaded; ``calibrated`` names the row (``name``) of the cavitator the leakage
    constant is fitted on (orange square, "*" on its tick). A mid-point outside the printed range (the checks'
    criterion, |sigma - mid| > half-width: the check does not pass, a documented "not reproduced") is a red cross
    labelled so; the others blue circles.
    Every kind of marker drawn has a legend entry (below the axes); the ticks name the cavitators ("40 deg cone",
    "disk")."""
    from matplotlib.lines import Line2D

    figure, axis = plt.subplots(figsize=(6.4, 4.2))
    axis.axhspan(*printed, color="0.85", label=f"[P] section 2: sigma ~ {printed[0]:g}-{printed[1]:g}")
    reference, tolerance = 0.5 * (printed[0] + printed[1]), 0.5 * (printed[1] - printed[0])  # as tank_sigma_checks
    kinds = {}
    for k, row in enumerate(rows):
        outside = abs(row.sigma_mid - reference) > tolerance
        marker = "s" if row.name == calibrated else ("X" if outside else "o")
        colour = "C3" if outside else ("C1" if row.name == calibrated else "C0")
        axis.errorbar([k], [row.sigma_mid], yerr=[[row.sigma_mid - row.sigma_low], [row.sigma_high - row.sigma_mid]],
                      fmt=marker, color=colour, capsize=4, ms=8 if marker == "X" else 6)
        axis.annotate(f"{row.sigma_mid:.4f}" + (" outside" if outside else ""), (k, row.sigma_mid),
                      textcoords="offset points", xytext=(8, -3), fontsize=8, color="C3" if outside else "k")
        if row.name == calibrated:
            kinds.setdefault(f"calibration point of the leakage constant ({cavitator_name(row.cone_angle_deg)} *)",
                             (marker, colour))
        if outside:
            kinds.setdefault("outside the printed range: not reproduced", (marker, colour))
        elif row.name != calibrated:
            kinds.setdefault("predicted, inside the printed range", (marker, colour))
    axis.set_xticks(range(len(rows)), [cavitator_name(row.cone_angle_deg) + (" *" if row.name == calibrated else "")
                                       for row in rows])
    axis.set_xlim(-0.5, len(rows) - 0.5)
    axis.set_ylabel("cavitation number sigma [1]")
    axis.set_title("The model's sigma at the tank's air supply (gas equilibrium, twin-vortex law)", fontsize=9)
    handles, labels = axis.get_legend_handles_labels()
    for label, (marker, colour) in kinds.items():
        handles.append(Line2D([], [], marker=marker, color=colour, ls="none", ms=7))
        labels.append(label)
    axis.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2, fontsize=7.5,
                frameon=False)  # below the axes: over the points it would hide a bar
    axis.grid(True, axis="y", alpha=0.3)
    figure.tight_layout()
    return figure


def tank_free_surface_figure(rows, depth: float, model_length: float, body_diameter: float):
    """The model's steady tank cavities against the free surface (:mod:`validation.tank_surface` rows): one panel per
    cavitator, upper and lower walls with the gas balance (solid) and vented (dashed), the free surface at 0, the
    rig model at zero pitch (grey); heights and distances in mm and m."""
    cavitators = list(dict.fromkeys(row.name for row in rows))
    figure, axes = plt.subplots(len(cavitators), 1, figsize=(7.0, 1.9 * len(cavitators) + 0.6), sharex=True,
                                squeeze=False)
    styles = {0: ("C0", "-", "gas balance"), 3: ("C1", "--", "vented, p_c = p_atm")}
    for index, (axis, name) in enumerate(zip(axes[:, 0], cavitators)):
        first = index == 0  # the entries common to every panel go once into the figure's legend
        axis.axhspan(0.0, 250.0, color="#dceefc", zorder=0, label="above the free surface" if first else None)
        axis.axhline(0.0, color="C9", lw=1.2, label="free surface" if first else None)
        axis.add_patch(matplotlib.patches.Rectangle((0.0, 1e3 * (-depth - 0.5 * body_diameter)), model_length,
                                                    1e3 * body_diameter, color="0.6", alpha=0.6,
                                                    label=f"rig model, {model_length:g} m (ASSUMED)" if first else None))
        if first:
            axis.plot([], [], "v", color="0.3", ls="", label="where the upper wall reaches the surface")
        cone = next(r.cone_angle_deg for r in rows if r.name == name)
        title = cavitator_name(cone)
        for row in (r for r in rows if r.name == name):
            colour, line, label = styles.get(row.cavity_pressure_mode, ("k", ":", str(row.cavity_pressure_mode)))
            profile = row.profile
            axis.plot(profile.distance, 1e3 * profile.top, color=colour, ls=line, gid="panel",
                      label=f"{label}: sigma {row.sigma:.4f}")
            axis.plot(profile.distance, 1e3 * profile.bottom, color=colour, ls=line)
            if not math.isnan(row.breach_distance):
                axis.plot([row.breach_distance], [0.0], marker="v", color=colour)
        axis.set_ylim(-1e3 * depth - 160.0, 230.0)
        axis.set_ylabel(f"{title}\nheight [mm]", fontsize=8)
        axis.grid(True, alpha=0.3)
        # the panel's own curves (their sigma) upper left, where the cavities leave the axes empty
        handles = [(h, l) for h, l in zip(*axis.get_legend_handles_labels()) if getattr(h, "get_gid", lambda: "")()
                   == "panel"]
        axis.legend(*zip(*handles), loc="upper left", fontsize=6.5, ncol=2) if handles else None
    axes[-1, 0].set_xlabel("distance behind the cavitator [m]")
    axes[0, 0].set_title("The model's steady tank cavity against the free surface (printed mid-points, zero pitch)\n"
                         "heights in mm against distances in m: not to scale", fontsize=8)
    common = [(h, l) for h, l in zip(*axes[0, 0].get_legend_handles_labels())
              if getattr(h, "get_gid", lambda: "")() != "panel"]
    figure.legend(*zip(*common), loc="lower center", ncol=len(common), fontsize=7, frameon=False)
    figure.tight_layout(rect=(0.0, 0.035, 1.0, 1.0))
    return figure


def write_figures(out_dir, table, frames, spectrum_case, tank, pulsation=None, mass_balance=None,
                  long_ricochets=None, long_rows=None, mass_balance_own_offset: float = 0.0, sigma_rows=None,
                  surface_rows=None, rig=None):
    """Draw and register the rig figures; returns the :class:`validation.report.FigureRecord` list.

    ``pulsation``: ``(case, {treatment: frame})`` of :mod:`validation.rig_pulsation` for the figure
    ``rig_pulsation``; ``mass_balance``: the rows of :func:`validation.rig_mass_balance.for_report` for the
    figure ``rig_mass_balance`` (``mass_balance_own_offset`` [m]: the report's rig's own offset,
    :func:`validation.rig_mass_balance.own_offset`); ``long_ricochets``: the frames :func:`validation.rig_pulsation.long_runs`
    kept for the figure ``rig_long_runs`` (None or empty: not drawn), ``long_rows`` its table (the frequencies
    written in that figure); ``sigma_rows``: :func:`validation.tank_sigma.tank_sigma_rows` for the figure
    ``tank_sigma`` (None: not drawn); ``surface_rows``: :func:`validation.tank_surface.clearance_rows` for the figure
    ``tank_free_surface``, drawn with the rig assumptions ``rig`` (None: not drawn)."""
    from .rig import FREQUENCY_TOLERANCE, SETTLE_TIME

    reference = tank.regime(rg.RICOCHET).frequency.value
    records = []
    figure = time_series_figure(table, frames, SETTLE_TIME)
    records.append(_saved(
        out_dir, "time_series", figure,
        caption="Pitch and wall contact of one simulated rig run per recorded regime: a run that counts as "
                "evidence of it, else one classified so but started on or beside the model's own trim (labelled "
                "'not evidence'), else the closest case (labelled NOT FOUND). " + ASSUMED_CAPTION,
        compared_with="the three regimes named in the paper (no recorded series exists)", tolerance="",
        source=SOURCE))
    figure = rg.plot_regime_map(table, title="Regime map of the pitch-free rig (simulated through the FMU, "
                                             "rig ASSUMED)")
    records.append(_saved(
        out_dir, "regime_map", figure,
        caption="Regime of every case of the map (starting pitch x towing speed, one panel per cone angle and "
                "rotary-angle adapter delta_z: the tank's adapters of paper section 2, their use on the section 10 "
                "rig ASSUMED); in dashed rings, drawn right of their speed's column: starts at the model's own wall "
                "trim (centre) and 0.1 deg below / above it (drawn left / right of it); a panel with one towing "
                "speed is drawn over a narrow speed range; runs stopped by the model (classified 'undetermined' in the table) "
                "drawn as open squares; a recorded regime no case shows is listed in the legend as 'no case'. "
                + ASSUMED_CAPTION,
        compared_with="the paper's three regimes", tolerance="", source=SOURCE))
    spectrum = _spectrum_inputs(table, frames, spectrum_case)
    if spectrum is not None:
        frame, key, label, estimate = spectrum
        figure = spectrum_figure(frame, SETTLE_TIME, reference, FREQUENCY_TOLERANCE, label, estimate)
        checked = ("the check tank/ricochet_frequency reads the spectral peak above 1.5 / window of the same "
                   "window (marked)" if estimate is not None else
                   "no check reads this spectrum (tank/ricochet_frequency has no ricochet run)")
        records.append(_saved(
            out_dir, "spectrum", figure,
            caption=f"{label}. Hann-windowed amplitude spectrum of the pitch over t >= {SETTLE_TIME:g} s; {checked}. "
                    + ASSUMED_CAPTION,
            compared_with="paper ricochet frequency 4.6 Hz",
            tolerance=f"+/-{FREQUENCY_TOLERANCE:.1%} (one 50 frame/s video frame per cycle)", source=SOURCE))
    if pulsation is not None:
        case, by_treatment = pulsation
        sigma = tank.conditions.cavitation_number
        figure = pulsation_figure(case, by_treatment, SETTLE_TIME, (sigma.low, sigma.high))
        records.append(_saved(
            out_dir, "pulsation", figure,
            caption=f"The lower-wall planing and the cavity's gas: a start 0.1 deg beside the model's lower-wall "
                    "trim with the model's gas balance (the cavity's breathing mode is unstable, sigma swings "
                    "towards 0, the disturbance grows) and, as diagnostics without the breathing mode, with the "
                    "cavity pressure held at the start's value (the disturbance decays) and with sigma held at the "
                    "cavitator's current depth (p_c follows the depth; the disturbance grows). Sampled at the 0.01 s "
                    f"communication step: the 26-45 Hz oscillation of sigma (measured on the earlier default rig, "
                    f"docs/rig-runs.md section 12) is under-resolved (its envelope is not). Case: "
                    f"{_case_caption(case)}. "
                    "Grey band: the tank tests' sigma range (paper section 2), for scale. "
                    "docs/rig-runs.md sections 12-13; table rig_pulsation.csv. " + ASSUMED_CAPTION,
            compared_with="", tolerance="", source="paper section 10 (regime 1: steady lower-wall planing)"))
    if mass_balance is not None and len(mass_balance):
        own = mass_balance_own_offset
        figure = mass_balance_figure(mass_balance, own)
        records.append(_saved(
            out_dir, "mass_balance", figure,
            caption="The regimes and the rig's mass balance (a sensitivity): the grid starts of the "
                    "40 deg cone with the mass centre placed d aft of the pivot (0: on it, balanced; gravity moment "
                    "m g d; the pivot, body, "
                    "fins, cavitator and the model's gas balance unchanged), 1 s runs through the FMU; the adapters' "
                    f"points at one offset are drawn side by side. The report's rig has d = {own:g} m (its pivot "
                    f"and body by the planing-domain rule, docs/rig-runs.md section 21; the other offsets not "
                    f"adopted). [P] gives neither pivot nor mass centre. docs/rig-runs.md section 14; "
                    f"table rig_mass_balance.csv",
            compared_with="", tolerance="", source="paper section 10 (regimes 1 and 2), Fig. 14 (no dimensions)"))
    if long_ricochets:
        frequencies = long_run_frequencies(long_rows) if long_rows is not None else {}
        figure = long_run_figure(long_ricochets, SETTLE_TIME, frequencies, reference)
        in_map = ("where none is" if not (table["regime"] == rg.RICOCHET).any() else
                  "which has ricochets of its own")
        records.append(_saved(
            out_dir, "long_runs", figure,
            caption="The runs of the 2 s diagnostic (the assumed cone's grid starts at every adapter, the other "
                    "cones' at the assumed one; the gas treatment in each column title, 'p_c held' a simplification "
                    "of the model's gas balance, docs/rig-runs.md section 13) classified a ricochet (the map's count "
                    "of lower/upper changes "
                    f"over 0.5-2 s, which admits cycles down to about 1.3 Hz; the report's checks use the 1 s map, "
                    f"{in_map}). Where the contact flickers from sample to sample, the count rests on the "
                    "episodes of at least 39 ms between the flickers. Simulated frequencies (spectral / crossings, "
                    "rig_long_runs.csv) in the column titles; black bar: one period of the paper's 4.6 Hz. "
                    "docs/rig-runs.md sections 16, 21. " + ASSUMED_CAPTION,
            compared_with="the tank's ricochet at 4.6 Hz (paper section 10)", tolerance="not checked",
            source="paper section 10 (regime 3)"))
    if sigma_rows:
        from .tank_sigma import is_calibration_point

        printed = tank.conditions.cavitation_number
        calibrated = next((row.name for row in sigma_rows if is_calibration_point(row)), "")
        figure = tank_sigma_figure(sigma_rows, (printed.low, printed.high), calibrated)
        records.append(_saved(
            out_dir, "tank_sigma", figure,
            caption="The model's cavitation number at the tank's air supply for each tank cavitator: the gas "
                    "equilibrium of the twin-vortex law with the steady cavity (markers at the printed mid-points, "
                    "6.8 l/s and Fr_d 12.9; bars over the printed 6.4-7.2 l/s and the Fr_d-consistent 8.05-10 m/s), "
                    "against the printed range (shaded; read as holding for each cavitator, an ASSUMPTION of "
                    f"reading); red crosses: outside it (those checks fail). * and orange square: the calibration "
                    f"point of the leakage constant ({calibrated}). The checks "
                    "tank/conditions/cavitation_number/<cone>; table tank_sigma.csv; docs/rig-runs.md section 26",
            compared_with=f"sigma ~ {printed.low:g}-{printed.high:g} at Q_in ~ 6.4-7.2 l/s",
            tolerance="the printed range", source="paper section 2"))
    if surface_rows and rig is not None:
        depth = tank.suspension.immersion_depth.value
        figure = tank_free_surface_figure(surface_rows, depth, rig.model_length, rig.body_diameter)
        records.append(_saved(
            out_dir, "tank_free_surface", figure,
            caption="The model's steady tank cavity at the printed mid-points (6.8 l/s, Fr_d 12.9), at zero pitch, "
                    "against the free surface: upper and lower walls (eqs. 6-8 with the eq. 10 float) with the "
                    "report's gas balance (solid; a closed cavity) and vented (dashed; p_c = p_atm, "
                    "cavity_pressure_mode 3); triangles where the upper wall first reaches the surface. The checks "
                    "tank/cavity/below_free_surface/<cone>; table tank_free_surface.csv; docs/rig-runs.md section "
                    "28. " + ASSUMED_CAPTION,
            compared_with="the free surface, the cavitator H = 150 mm below it", tolerance="below it",
            source="paper section 2 (H = 150 mm)"))
    return records
