"""Figures of the linear part (plotting only; the numbers come from :mod:`validation.linear`).

The figures of the report's ``linear`` part (drawn by :func:`validation.linear.run`): the control
effectiveness against beta_n, the pole map of the Table 3 balances, the pitch-rate perturbation (linear
model vs nonlinear runs), the Bode and Nyquist plots of the loop broken at delta_z (also written by
``supercav margins --figures``, :mod:`validation.margins_cli`), and the rig's modes and delta_z -> pitch
response. This module imports :mod:`validation.linear`; that one imports this only inside its ``run``,
as the other parts import their figure modules.

Units: as :mod:`validation.linear` (SI and radians) in the arguments; degrees, kN, mm, mrad, ms and Hz
only on the axes and in the labels.
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .linear import (  # noqa: E402
    DEFAULT_PADE_ORDER,
    DEPTH_MODE_LIMIT,
    PERTURBATION_DURATION,
    PERTURBATION_STEP,
    RIG_SPEEDS,
    depth_poles,
    margin_marks,
)
from .paper_reference import CRITICAL_CONE_ANGLE_DEG  # noqa: E402



def _loop_response(loop, omega) -> np.ndarray:
    """L(j omega) of a SISO loop [1].

    Parameters
    ----------
    loop : ct.StateSpace
        The loop L = -K G (:attr:`validation.linear.TrimAnalysis.loop` or ``depth_loop``).
    omega : array_like
        Frequencies [rad/s].

    Returns
    -------
    numpy.ndarray
        L(j omega) [1], complex, one per frequency.
    """
    return np.array([complex(loop(1j * w)) for w in omega])


#: Half-width [deg] of the window around beta_cr of the zoomed panels of the effectiveness figure.
EFFECTIVENESS_ZOOM_DEG = 1.0


def plot_effectiveness(grid_deg, moment, force, roots_deg, critical_deg=None, tolerance_deg=0.05,
                        reference_deg=40.0):
    """dM_z/d(delta_z) [N m/rad] and dF_y/d(delta_z) [N/rad] against beta_n (left) and zoomed on beta_cr (right),
    each with its own computed root and the paper's beta_cr with the checks' tolerance band; each row's legend
    sits in the upper right of its full-range panel, where the curve leaves room (not over the zoomed curve).

    Parameters
    ----------
    grid_deg : array_like
        Cone angles beta_n [deg] of the grid.
    moment, force : array_like
        dM_z/d(delta_z) [N m/rad] and dF_y/d(delta_z) [N/rad] on the grid
        (:func:`validation.linear.control_effectiveness`); drawn in kN m/rad and kN/rad.
    roots_deg : tuple of float
        (moment root, force root) [deg], the checks' ``linear/effectiveness_root/*``
        (:func:`validation.linear.effectiveness_root`).
    critical_deg : float, optional
        beta_cr [deg]; default the paper's 86.85 deg (:data:`validation.paper_reference.CRITICAL_CONE_ANGLE_DEG`).
    tolerance_deg : float
        Half-width [deg] of the checks' tolerance band around beta_cr.
    reference_deg : float
        Cone angle [deg] of the balance whose speed, depth, sigma and psi* the grid was computed at (the title).

    Returns
    -------
    matplotlib.figure.Figure
        Artists carry gids (``root:<moment|force>``, ``critical``, ``tolerance``) for the tests.
    """
    critical_deg = CRITICAL_CONE_ANGLE_DEG.value if critical_deg is None else critical_deg
    figure, axes = plt.subplots(2, 2, figsize=(11, 6.5), sharex="col", gridspec_kw={"width_ratios": (2.2, 1)})
    grid_deg = np.asarray(grid_deg, dtype=float)
    near = np.abs(grid_deg - critical_deg) <= EFFECTIVENESS_ZOOM_DEG + 0.5
    for row, (values, root, name, ylabel, color) in enumerate((
            (moment, roots_deg[0], "moment", "dM_z/d(delta_z) [kN m/rad]", "C0"),
            (force, roots_deg[1], "force", "dF_y/d(delta_z) [kN/rad]", "C1"))):
        values = 1e-3 * np.asarray(values, dtype=float)
        for column, ax in enumerate(axes[row]):
            ax.plot(grid_deg[near] if column else grid_deg, values[near] if column else values, "-",
                    marker="." if column else None, color=color, label="computed on the grid")
            ax.axhline(0.0, color="k", lw=0.6)
            ax.axvspan(critical_deg - tolerance_deg, critical_deg + tolerance_deg, color="r", alpha=0.15,
                       gid="tolerance" if column else None,
                       label=f"check tolerance +/- {tolerance_deg:g} deg" if column else None)
            ax.axvline(critical_deg, color="r", ls="--", lw=0.8, gid="critical" if column else None,
                       label=f"paper: beta_cr = {critical_deg:g} deg (section 3, eq. 2)")
            ax.axvline(root, color="g", ls=":", lw=1.2, gid=f"root:{name}" if column else None,
                       label=f"computed root of d{'M_z' if name == 'moment' else 'F_y'}/d(delta_z): {root:.3f} deg")
            ax.grid(True, alpha=0.3)
        for ax in axes[row]:
            ax.set_ylabel(ylabel)
        axes[row, 1].set_xlim(critical_deg - EFFECTIVENESS_ZOOM_DEG, critical_deg + EFFECTIVENESS_ZOOM_DEG)
        window = values[np.abs(grid_deg - critical_deg) <= EFFECTIVENESS_ZOOM_DEG]
        if window.size:
            span = 1.1 * max(float(np.max(np.abs(window))), 1e-9)
            axes[row, 1].set_ylim(-span, span)
        # the legend (of the zoom's artists) in the full-range panel's empty upper right: in the zoom, whose
        # curve crosses it corner to corner, any place covers a part of the curve
        axes[row, 0].legend(*axes[row, 1].get_legend_handles_labels(), fontsize=7.5, loc="upper right")
    axes[0, 0].set_title("30-180 deg", fontsize=9)
    axes[0, 1].set_title(f"zoom: beta_cr +/- {EFFECTIVENESS_ZOOM_DEG:g} deg", fontsize=9)
    for ax in axes[1]:
        ax.set_xlabel("cone angle beta_n [deg]")
    figure.suptitle(f"Control effectiveness of the rotary angle delta_z, cavity frozen (laid at each beta_n), "
                    f"level state at the {reference_deg:g} deg balance's speed, depth, sigma and psi*, delta_z = 0",
                    fontsize=9)
    figure.tight_layout()
    return figure


def plot_perturbation(frame, agreement=None, duration=PERTURBATION_DURATION, step=PERTURBATION_STEP,
                       order=DEFAULT_PADE_ORDER, cone_angle_deg=40.0):
    """Height and pitch deviations after a pitch-rate perturbation, open loop: the difference of two
    nonlinear runs and the linear model.

    Parameters
    ----------
    frame : pandas.DataFrame
        :func:`validation.linear.perturbation_response` (columns ``time [s]``, ``nonlinear height [m]``,
        ``linear height [m]``, ``nonlinear pitch [rad]``, ``linear pitch [rad]``); drawn in ms, mm and mrad.
    agreement : dict, optional
        ``{quantity: (measured, tolerance)}`` [1] of the checks ``linear/nonlinear_agreement/<quantity>``,
        written in each panel (gid ``agreement:<quantity>``).
    duration, step : float
        Duration [s] and internal step [s] of the nonlinear runs (the title).
    order : int
        Pade order [1] of the linear model (the legend).
    cone_angle_deg : float
        Cone angle [deg] of the balance (the title).

    Returns
    -------
    matplotlib.figure.Figure
    """
    agreement = agreement or {}
    figure, axes = plt.subplots(2, 1, figsize=(7, 6.4), sharex=True)
    time = 1e3 * frame["time [s]"]
    for ax, quantity, unit, scale in ((axes[0], "height", "m", 1e3), (axes[1], "pitch", "rad", 1e3)):
        ax.plot(time, scale * frame[f"nonlinear {quantity} [{unit}]"],
                label="nonlinear Simulation: perturbed - unperturbed run (unsteady cavity, p_c frozen)")
        ax.plot(time, scale * frame[f"linear {quantity} [{unit}]"], "--",
                label=f"linear model (Pade order {order}, p_c frozen)")
        ax.set_ylabel(f"{quantity} deviation [m{unit}]")
        ax.grid(True, alpha=0.3)
        if quantity in agreement:
            measured, tolerance = agreement[quantity]
            ax.text(0.98, 0.04, f"max |nonlinear - linear| / max |nonlinear| = {100 * measured:.2f} % "
                                f"(check tolerance {100 * tolerance:g} %)", transform=ax.transAxes, ha="right",
                    va="bottom", fontsize=8, gid=f"agreement:{quantity}",
                    bbox=dict(facecolor="white", edgecolor="0.7", alpha=0.9))
    axes[0].legend(fontsize=7, loc="upper left")
    axes[1].set_xlabel("time [ms]")
    figure.suptitle(f"Pitch-rate perturbation 0.01 rad/s at the {cone_angle_deg:g} deg balance, open loop (delta_z "
                    f"held at delta_z*, law off)\n{duration:g} s, internal step {step:g} s", fontsize=9)
    figure.tight_layout()
    return figure


def _rightmost_text(poles) -> str:
    """Re of the rightmost of ``poles`` [1/s] for a legend ("none" for an empty set)."""
    return "none" if not np.size(poles) else f"{float(np.max(np.real(poles))):+.3f} 1/s"


#: Markers of the balances in the pole map, one per cone angle (in ascending order), drawn open: overlapping poles
#: of two balances stay readable (colours alone did not tell 8 cones apart).
POLE_MARKERS = ("o", "s", "^", "v", "D", "x", "P", "*", "h", "<")


def plot_pole_map(analyses):
    """Longitudinal Pade poles of the balances, open loop (delta_z held) and closed loop (law (16)/(17)).

    Upper row: the poles up to the Pade range of the delay (the far-left Pade poles are cut; how many,
    the suptitle says), with the circle |s| tau = :data:`DEFAULT_PADE_ORDER` (a circle in s, drawn as an ellipse:
    the axes' scales differ); lower row: the depth modes (|s| < :data:`DEPTH_MODE_LIMIT`), those of the checks
    ``linear/depth_mode_open_loop_unstable`` and ``..._closed_loop_stable`` (paper section 7), with each
    balance's rightmost depth mode in the legend. Each balance has its own colour and open marker
    (:data:`POLE_MARKERS`); the right half-plane is shaded in every panel and each closed-loop root in it is ringed
    in red. Legends sit outside the axes.

    Parameters
    ----------
    analyses : dict
        Cone angle [deg] -> :class:`validation.linear.TrimAnalysis` (None where there is no balance: not drawn).

    Returns
    -------
    matplotlib.figure.Figure
        Artists carry gids (``poles:<open|closed>:<beta>``, ``depth:<open|closed>:<beta>``, ``rhp``,
        ``unstable:<poles|depth>``) for the tests.
    """
    figure, axes = plt.subplots(2, 2, figsize=(13, 9.5))
    shown = [(beta, result) for beta, result in sorted(analyses.items()) if result is not None]
    full_window = (-150.0, 40.0, 250.0)  # Re from, Re to, |Im| [1/s]
    depth = {kind: [depth_poles(getattr(result, f"{kind}_loop_poles")) for _, result in shown]
             for kind in ("open", "closed")}
    every_depth = np.concatenate([np.ravel(p) for p in depth["open"] + depth["closed"]] + [np.zeros(1)])
    re_span = 1.2 * max(float(np.max(np.abs(every_depth.real))), 0.5)
    im_span = 1.2 * max(float(np.max(np.abs(every_depth.imag))), 0.5)
    cut = {}
    for column, kind in enumerate(("open", "closed")):
        cut[kind] = 0
        for k, (beta, result) in enumerate(shown):
            marker = POLE_MARKERS[k % len(POLE_MARKERS)]
            size = 1.4 if marker == "*" else 1.0  # the star reads small beside the others
            style = dict(color=f"C{k % 10}", marker=marker, ls="none", mfc="none", mew=1.1)
            poles = getattr(result, f"{kind}_loop_poles")
            label = f"{beta:g} deg" + (f", law ({result.trim.stabilizer.law})" if kind == "closed" else "")
            axes[0, column].plot(poles.real, poles.imag, ms=7 * size, gid=f"poles:{kind}:{beta:g}", label=label,
                                 **style)
            cut[kind] += int(np.sum((poles.real < full_window[0]) | (poles.real > full_window[1])
                                    | (np.abs(poles.imag) > full_window[2])))
            slow = depth[kind][k]
            axes[1, column].plot(slow.real, slow.imag, ms=8 * size, gid=f"depth:{kind}:{beta:g}",
                                 label=f"{label}: rightmost {_rightmost_text(slow)}", **style)
    # the closed-loop roots in the right half-plane, ringed (the law should leave none there)
    for row, (ax, sets) in enumerate(((axes[0, 1], [result.closed_loop_poles for _, result in shown]),
                                      (axes[1, 1], depth["closed"]))):
        every = np.concatenate([np.ravel(p) for p in sets] + [np.zeros(0, dtype=complex)])
        unstable = every[every.real > 0.0]
        ax.plot(unstable.real, unstable.imag, "o", ms=15, mfc="none", mec="r", mew=1.4, ls="none", zorder=4,
                gid=f"unstable:{'poles' if row == 0 else 'depth'}",
                label=f"closed-loop roots in Re s > 0 (ringed): {unstable.size}")
    limits = [DEFAULT_PADE_ORDER / result.trim.transit_time for _, result in shown]
    angle = np.linspace(0.0, 2.0 * np.pi, 400)
    law_text = "law (17) below beta_cr = 86.85 deg, (16) above, k = (2, 5, 10)"
    depth_text = f"depth modes (|s| < {DEPTH_MODE_LIMIT:g} rad/s)"
    titles = (("open loop (delta_z held at delta_z*)", f"closed loop, {law_text}"),
              (f"open loop, {depth_text}\npaper section 7, Fig. 9 a: unstable for any beta_n",
               f"closed loop, {depth_text}\npaper section 7, Fig. 9 b: the law stabilises"))
    for column in (0, 1):
        top, bottom = axes[0, column], axes[1, column]
        if limits:
            top.plot(min(limits) * np.cos(angle), min(limits) * np.sin(angle), color="0.6", lw=0.8, ls=":",
                     label=f"|s| tau = {DEFAULT_PADE_ORDER} (Pade range): a circle in s,\n"
                           f"an ellipse here (unequal axis scales)")
        top.set_xlim(full_window[0], full_window[1])
        top.set_ylim(-full_window[2], full_window[2])
        bottom.set_xlim(-re_span, re_span)
        bottom.set_ylim(-im_span, im_span)
        for ax, high in ((top, full_window[1]), (bottom, re_span)):
            ax.axvspan(0.0, high, color="r", alpha=0.07, zorder=0, gid="rhp", label="Re s > 0: unstable")
        for row, ax in enumerate((top, bottom)):
            ax.axvline(0.0, color="k", lw=0.6)
            ax.axhline(0.0, color="k", lw=0.6)
            ax.set_xlabel("Re s [1/s]")
            ax.set_ylabel("Im s [rad/s]")
            ax.set_title(titles[row][column], fontsize=9)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    figure.suptitle(f"Longitudinal poles at the balanced points: linear model, cavity transit delay as Pade order "
                    f"{DEFAULT_PADE_ORDER}, p_c frozen (left open loop, right closed loop; a marker per cone angle)"
                    f"\nupper row: {cut['open']} open- "
                    f"and {cut['closed']} closed-loop Pade poles lie outside the window (far left); beyond |s| tau = "
                    f"{DEFAULT_PADE_ORDER} the Pade poles are not trusted\n(the all-mode verdicts count the roots "
                    f"confirmed with the exact delay)", fontsize=9)
    figure.tight_layout()
    return figure


#: Frequencies of the Bode plot [rad/s] (the gain crossovers of the full loop, 730-770 rad/s, inside); widened at
#: this density to take in every exact-delay gain crossover passed in (1235 rad/s at 30 deg; :func:`plot_bode`).
BODE_FREQUENCIES = np.logspace(-1, 3, 800)
#: Frequencies of the Nyquist plot [rad/s].
NYQUIST_FREQUENCIES = np.logspace(-2, 3.5, 3000)


def _bode_frequencies(delay_margins) -> np.ndarray:
    """The Bode plot's frequencies [rad/s]: :data:`BODE_FREQUENCIES`, widened (at its density) to take in every gain
    crossover of ``delay_margins`` (a :class:`validation.linear.LoopDelayMargins` or None) with a margin of 25 %."""
    if delay_margins is None or not np.size(delay_margins.gain_crossovers):
        return BODE_FREQUENCIES
    low = min(BODE_FREQUENCIES[0], float(np.min(delay_margins.gain_crossovers)) / 1.25)
    high = max(BODE_FREQUENCIES[-1], 1.25 * float(np.max(delay_margins.gain_crossovers)))
    if low == BODE_FREQUENCIES[0] and high == BODE_FREQUENCIES[-1]:
        return BODE_FREQUENCIES
    density = (BODE_FREQUENCIES.size - 1) / math.log10(BODE_FREQUENCIES[-1] / BODE_FREQUENCIES[0])  # a decade [1]
    return np.logspace(math.log10(low), math.log10(high), int(math.ceil(density * math.log10(high / low))) + 1)


def _on_plotted_branch(phase_deg, omega, plotted_phase, frequencies) -> np.ndarray:
    """``phase_deg`` [deg] at ``frequencies`` [rad/s] shifted by k 360 deg to the branch nearest the plotted
    (unwrapped) phase ``plotted_phase`` [deg] on the grid ``omega`` [rad/s] (interpolated in log omega)."""
    frequencies, phase_deg = np.atleast_1d(frequencies), np.atleast_1d(phase_deg)
    reference = np.interp(np.log(frequencies), np.log(omega), plotted_phase)
    return phase_deg + 360.0 * np.round((reference - phase_deg) / 360.0)


def _mark_delay_margins(axes, delay_margins, omega, full_phase, closed_loop_stable: bool) -> None:
    """Mark on the Bode axes every gain crossover of the exact-delay full loop (small dots on the phase axes, at
    arg L = -180 deg + PM on the branch of the plotted full-loop phase) and the binding one, the delay margin (a star
    and a dash-dotted vertical on both axes), as :func:`validation.margins_cli._delay_margin_rows` prints them.

    Parameters
    ----------
    axes : sequence of matplotlib.axes.Axes
        (magnitude, phase) axes of :func:`plot_bode`.
    delay_margins : LoopDelayMargins
        :func:`validation.linear.loop_delay_margins` (crossovers [rad/s], PM [deg], delay margins [s]).
    omega, full_phase : numpy.ndarray
        The plotted frequencies [rad/s] and the full (Pade) loop's unwrapped phase [deg] on them.
    closed_loop_stable : bool
        The closed loop without extra delay is stable (else there is no delay margin: "none", no star).
    """
    crossovers = np.asarray(delay_margins.gain_crossovers, dtype=float)
    count = crossovers.size
    phase = _on_plotted_branch(-180.0 + np.asarray(delay_margins.phase_margins, dtype=float), omega, full_phase,
                               crossovers) if count else np.zeros(0)
    axes[1].plot(crossovers, phase, "o", color="k", ms=3.5, ls="none", zorder=5, gid="gain_crossovers:exact",
                 label=f"full loop, exact delay: its {count} gain crossover{'' if count == 1 else 's'} |L| = 1, at arg L = "
                       f"-180 deg + PM (each with its PM and delay margin in supercav margins)")
    index = delay_margins.binding_index
    if not closed_loop_stable:
        axes[1].plot([], [], " ", label="delay margin none: the closed loop is unstable without extra delay")
        return
    if index is None:
        axes[1].plot([], [], " ", label="delay margin inf: the exact-delay loop has no gain crossover")
        return
    binding = float(crossovers[index])
    axes[1].plot([binding], [phase[index]], "*", color="C3", ms=14, mec="k", mew=0.6, ls="none", zorder=6,
                 gid="delay_margin:exact",
                 label=f"delay margin {1e3 * delay_margins.delay_margin:.4g} ms at {binding:.4g} rad/s (exact delay, "
                       f"PM {float(delay_margins.phase_margins[index]):.3f} deg; crossover {index + 1} of {count}): "
                       f"the smallest extra loop delay that destabilises the closed loop")
    for ax in axes:
        ax.axvline(binding, color="C3", ls="-.", lw=0.9, gid="delay_margin_crossover:exact")


def plot_bode(result, beta, delay_margins=None, closed_loop_stable=None):
    """Bode plot of the full and depth-mode loops with the margins marked at their crossovers and the band
    omega tau > order shaded; with ``delay_margins``, every gain crossover of the exact-delay full loop and its
    delay margin too.

    Parameters
    ----------
    result : TrimAnalysis
        :func:`validation.linear.analyse` of the trim; the marks are :func:`validation.linear.margin_marks`
        (the margins ``supercav margins`` prints; the PM is python-control's, the smallest |PM| over the gain
        crossovers of the plotted Pade loop).
    beta : float
        Cone angle beta_n [deg] (the title).
    delay_margins : LoopDelayMargins, optional
        :func:`validation.linear.loop_delay_margins` of the same analysis (computed by the caller): each gain
        crossover of the exact-delay full loop is marked on the phase axes at its arg L = -180 deg + PM [deg]
        (on the k 360 deg branch of the plotted curve; small dots), the binding one (the delay margin) with a
        large star and a dash-dotted vertical on both axes, its value in the legend. The frequency band is widened
        to take in every crossover. None (default): not drawn.
    closed_loop_stable : bool, optional
        The caller's verdict on the closed loop without extra delay (``supercav margins``' verdict; the report's
        ``result.closed_loop_stable``); default ``result.closed_loop_stable``. An unstable closed loop has no delay
        margin: the crossovers are marked, the star is not, the legend says "none".

    Returns
    -------
    matplotlib.figure.Figure
        Artists carry gids (``gain_margin:<loop>``, ``phase_margin:<loop>``, ``pade_untrusted``, and with
        ``delay_margins`` ``gain_crossovers:exact`` and ``delay_margin:exact``) for the tests.
    """
    omega = _bode_frequencies(delay_margins)
    figure, axes = plt.subplots(2, 1, figsize=(9, 8.5), sharex=True)
    phase_range = [math.inf, -math.inf]
    full_phase = None
    for loop, name, style, color in ((result.loop, "full", "-", "C0"), (result.depth_loop, "depth", "--", "C1")):
        marks = margin_marks(result, name)
        response = _loop_response(loop, omega)
        phase = np.degrees(np.unwrap(np.angle(response)))
        if name == "full":
            full_phase = phase
        phase_range = [min(phase_range[0], float(np.min(phase))), max(phase_range[1], float(np.max(phase)))]
        axes[0].loglog(omega, np.abs(response), style, color=color, label=f"{name} loop")
        axes[1].semilogx(omega, phase, style, color=color)
        if not math.isnan(marks.phase_crossover):  # GM: |L| at arg L = -180 deg
            inside = marks.phase_crossover >= omega[0]  # a crossover at DC is marked at the left edge
            axes[0].plot([marks.phase_crossover if inside else omega[0]], [abs(marks.phase_crossover_value)],
                         "v" if inside else "<", color=color, ms=8, gid=f"gain_margin:{name}",
                         label=marks.gain_margin_label() + ("" if inside else " (marked at the left edge)"))
            if inside:  # on the magnitude axes, where the GM is read (the legend's row below)
                axes[0].axvline(marks.phase_crossover, color=color, ls=":", lw=0.8, gid=f"phase_crossover:{name}")
        if not math.isnan(marks.gain_crossover):  # PM: arg L at |L| = 1, read on the plotted (unwrapped) phase
            index = int(np.argmin(np.abs(omega - marks.gain_crossover)))
            shift = 360.0 * round((phase[index] - math.degrees(np.angle(marks.gain_crossover_value))) / 360.0)
            # python-control's one PM, the smallest |PM| (a review of 2026-12-14: at 180 deg its PM / omega read as
            # 115.7 ms of tolerable delay where the loop tolerates 3.889 ms, the delay margin marked below)
            axes[1].plot([marks.gain_crossover], [math.degrees(np.angle(marks.gain_crossover_value)) + shift], "o",
                         color=color, ms=7, mfc="none", gid=f"phase_margin:{name}",
                         label=marks.phase_margin_label() + ", python-control's smallest |PM|")
            # on the phase axes, where the PM is read (until a review of 2026-12-14 the two verticals were drawn on
            # the other axes, the opposite of the legend's "gain crossover on the phase axes, phase crossover on
            # the magnitude")
            axes[1].axvline(marks.gain_crossover, color=color, ls=":", lw=0.8, gid=f"gain_crossover:{name}")
        else:
            axes[1].plot([], [], " ", label=marks.phase_margin_label())
    if delay_margins is not None:
        _mark_delay_margins(axes, delay_margins, omega, full_phase,
                            result.closed_loop_stable if closed_loop_stable is None else closed_loop_stable)
    limit = margin_marks(result).pade_limit
    for k, ax in enumerate(axes):
        ax.axvspan(limit, omega[-1], color="0.85", zorder=0, gid="pade_untrusted" if k == 0 else None,
                   label=(f"omega tau > {result.order} (omega > {limit:.4g} rad/s): Pade approximation of the delay "
                          f"not trusted") if k == 0 else None)
    axes[0].axhline(1.0, color="k", lw=0.6)
    axes[0].set_ylabel("|L(j omega)| [1]")
    # every phase crossover line the unwrapped phase reaches, -180 deg + k 360 deg (a review of 2026-12-13: only
    # +-180 deg were drawn while the phase ran to +630 deg and a GM mark sat at +540 deg)
    lowest, highest = math.ceil((phase_range[0] - 180.0) / 360.0), math.floor((phase_range[1] - 180.0) / 360.0)
    for k in range(min(lowest, 0), max(highest, 0) + 1):
        axes[1].axhline(180.0 + 360.0 * k, color="k", lw=0.6)
    axes[1].plot([], [], ":", color="0.4", lw=0.8, label="dotted verticals: the loop's crossover frequencies of "
                                                         "ct.stability_margins (gain crossover on the phase axes, "
                                                         "phase crossover on the magnitude)")
    axes[1].plot([], [], "-", color="k", lw=0.6, label="black: |L| = 1; arg L = -180 deg + k 360 deg")
    axes[1].set_ylabel("arg L [deg]")
    axes[1].set_xlabel("omega [rad/s]")
    # one legend below the axes, not over the curves (a review of 2026-12-13: the two legends hid the full loop's
    # magnitude at 3-40 rad/s and the phase below -100 deg)
    handles, labels = [], []
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            handles.append(handle)
            labels.append(label)
    figure.legend(handles, labels, loc="lower center", ncol=1, fontsize=7, frameon=False)
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
    from supercav_fmu.fmu_driver import wrap_title

    exact_text = ("" if delay_margins is None else
                  "; dots: every gain crossover of the exact-delay full loop at its arg L (beyond the Pade range off "
                  "the plotted Pade curve), star: the one of its delay margin")
    figure.suptitle(wrap_title(f"Loop broken at delta_z, L = -K G, beta_n = {beta:g} deg, law "
                               f"({result.trim.stabilizer.law}), k = (2, 5, 10), Pade order {result.order}\nmargins of "
                               f"ct.stability_margins on the plotted Pade loop (v: GM at the phase crossover, o: PM at "
                               f"the gain crossover, the smallest |PM|){exact_text}; beyond the Pade range supercav "
                               f"margins prints the exact-delay value, named in the legend. A GM below 1 (the plant is open-loop unstable) is the "
                               f"factor by which the gains may be reduced before the loop loses stability",
                               figure.get_figwidth(), 8), fontsize=8)
    figure.tight_layout(rect=(0.0, 0.02 + 0.022 * len(labels), 1.0, 1.0))
    return figure


#: Half-width of the Nyquist figure's lower row, about the critical point -1 [1]: where the encirclements that the
#: open- and closed-loop RHP counts rest on are seen (the upper row's axes run to the gain-margin point).
NYQUIST_ZOOM = 2.5


def _nyquist_curves(ax, response, trusted, marks, name, order, tagged):
    """Draw one loop's Nyquist curve (trusted part, Pade-untrusted part in grey), the unit circle, -1 and the
    margin marks on ``ax``; ``tagged``: give the artists the gids the tests read (one axes per loop only)."""
    circle = np.exp(1j * np.linspace(0.0, 2.0 * np.pi, 400))
    gid = (lambda kind: f"{kind}:{name}") if tagged else (lambda kind: None)
    ax.plot(response.real[trusted], response.imag[trusted], color="C0", label="omega > 0")
    ax.plot(response.real[trusted], -response.imag[trusted], color="C0", ls="--", label="omega < 0")
    ax.plot(response.real[~trusted], response.imag[~trusted], color="0.6", lw=0.8, gid=gid("pade_untrusted"),
            label=f"omega tau > {order} (omega > {marks.pade_limit:.4g} rad/s): Pade not trusted")
    ax.plot(response.real[~trusted], -response.imag[~trusted], color="0.6", lw=0.8, ls="--")
    ax.plot(circle.real, circle.imag, color="k", lw=0.5, ls=":")
    ax.plot([-1.0], [0.0], "r+", ms=12, label="-1")
    if not math.isnan(marks.phase_crossover):
        point = marks.phase_crossover_value
        ax.plot([point.real], [point.imag], "v", color="C3", ms=8, gid=gid("gain_margin"),
                label=marks.gain_margin_label())
    if not math.isnan(marks.gain_crossover):
        point = marks.gain_crossover_value
        ax.plot([point.real], [point.imag], "o", color="C2", ms=7, mfc="none", gid=gid("phase_margin"),
                label=marks.phase_margin_label())
    else:
        ax.plot([], [], " ", label=marks.phase_margin_label())
    ax.set_xlabel("Re L")
    ax.set_ylabel("Im L")
    ax.grid(True, alpha=0.3)


def plot_nyquist(result, beta):
    """Nyquist plots of the full and depth-mode loops: the crossover points with the margins, the unit
    circle, and the part of the curve with omega tau > order drawn apart; below each, the same curve near -1.

    Parameters
    ----------
    result : TrimAnalysis
        :func:`validation.linear.analyse` of the trim; the marks are :func:`validation.linear.margin_marks`.
    beta : float
        Cone angle beta_n [deg] (the title).

    Returns
    -------
    matplotlib.figure.Figure
        Artists of the upper row carry gids (``gain_margin:<loop>``, ``phase_margin:<loop>``,
        ``pade_untrusted:<loop>``) for the tests.
    """
    omega = NYQUIST_FREQUENCIES
    figure, grid = plt.subplots(2, 2, figsize=(12, 11), gridspec_kw={"height_ratios": (1.0, 0.8)})
    largest = 0.0
    for column, (loop, poles, name, title) in enumerate((
            (result.loop, result.closed_loop_poles, "full", "full loop (planing-delay modes included)"),
            (result.depth_loop, result.depth_closed_loop_poles, "depth", "depth-mode loop (fast modes residualised)"))):
        ax, zoom = grid[0, column], grid[1, column]
        marks = margin_marks(result, name)
        response = _loop_response(loop, omega)
        largest = max(largest, float(np.max(np.abs(response))))
        trusted = omega <= marks.pade_limit
        _nyquist_curves(ax, response, trusted, marks, name, result.order, tagged=True)
        _nyquist_curves(zoom, response, trusted, marks, name, result.order, tagged=False)
        shown = [5.0]
        if not math.isnan(marks.phase_crossover):
            shown.append(1.2 * abs(marks.phase_crossover_value))
        open_rhp = int(np.sum(np.real(np.linalg.eigvals(np.asarray(loop.A))) > 0.0))
        closed_rhp = int(np.sum(np.real(poles) > 0.0))
        ax.set_title(f"{title}\n{open_rhp} open-loop, {closed_rhp} closed-loop RHP pole(s)", fontsize=9)
        limit = max(shown)
        ax.set_xlim(-limit, limit)
        ax.set_ylim(-limit, limit)
        ax.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.1), frameon=False)
        zoom.set_xlim(-1.0 - NYQUIST_ZOOM, -1.0 + NYQUIST_ZOOM)
        zoom.set_ylim(-NYQUIST_ZOOM, NYQUIST_ZOOM)
        zoom.set_aspect("equal")
        zoom.set_title(f"{name} loop near -1 (zoom, +-{NYQUIST_ZOOM:g})", fontsize=9)
    figure.suptitle(f"Nyquist plots, beta_n = {beta:g} deg, law ({result.trim.stabilizer.law}), k = (2, 5, 10), Pade "
                    f"order {result.order}; marks on the Pade loop, the printed exact-delay values in the legend\n(upper "
                    f"axes cut at 5 or 1.2 x the gain-margin point; |L| reaches {largest:.3g} over the plotted band; "
                    f"the loop is broken at delta_z, L = -K G)\nlower row: the same curves near -1, where the "
                    f"encirclements that the RHP counts rest on are seen", fontsize=8)
    figure.tight_layout()
    return figure


#: Highest frequency [Hz] of the rig's pole panel: the pitch modes (3-8 Hz) in view, not the 20-30 Hz delay modes.
RIG_POLE_PLOT_MAX_HZ = 12.0


def plot_rig(analyses, reference_hz, equilibrium=None, tolerance=None):
    """The rig's modes (Re s [1/s], Im s / 2 pi [Hz]) at its trims and the Bode plot delta_z -> pitch at 40 deg
    (p_c frozen), with the tank's ricochet frequency marked.

    Parameters
    ----------
    analyses : dict
        (speed [m/s], cone angle [deg]) -> :class:`validation.linear.RigAnalysis` (p_c frozen).
    reference_hz : float
        The tank's ricochet frequency [Hz] (:func:`validation.linear.tank_ricochet_frequency`).
    equilibrium : dict, optional
        The same keys -> the analyses with the gas in equilibrium (the ``lower_wall_trim_stable`` checks' poles),
        drawn as filled markers.
    tolerance : float, optional
        The frequency checks' relative tolerance [1] (``rig.FREQUENCY_TOLERANCE``), drawn as a band about
        ``reference_hz``.

    Returns
    -------
    matplotlib.figure.Figure
    """
    figure, axes = plt.subplots(1, 3, figsize=(15, 5.4))
    markers = {40.0: "x", 60.0: "+", 120.0: "^"}
    highest = 8.0
    for (speed, cone), result in sorted(analyses.items()):
        color, marker = f"C{RIG_SPEEDS.index(speed)}", markers.get(cone, "o")
        poles = result.roots
        axes[0].plot(poles.real, poles.imag / (2.0 * math.pi), marker, color=color, ms=7)
        highest = max(highest, float(np.max(poles.imag, initial=0.0)) / (2.0 * math.pi))
        if equilibrium is not None and (speed, cone) in equilibrium:
            gas = equilibrium[(speed, cone)].roots
            axes[0].plot(gas.real, gas.imag / (2.0 * math.pi), "o", color=color, ms=4, alpha=0.7)
    highest = min(highest, RIG_POLE_PLOT_MAX_HZ)
    # two legends' worth in one: colour = speed, marker = cone, filled dot = the gas in equilibrium
    for speed in RIG_SPEEDS:
        axes[0].plot([], [], "s", color=f"C{RIG_SPEEDS.index(speed)}", label=f"{speed:g} m/s")
    for cone in sorted({cone for _, cone in analyses}):
        axes[0].plot([], [], markers.get(cone, "o"), color="0.3", label=f"{cone:g} deg, p_c frozen")
    if equilibrium is not None:
        axes[0].plot([], [], "o", color="0.3", ms=4, label="dot: the same trim, gas in equilibrium")
    axes[0].axhline(reference_hz, color="r", ls="--", lw=0.8, label=f"tank ricochet {reference_hz:g} Hz ([P] section 10)")
    if tolerance is not None:
        axes[0].axhspan(reference_hz * (1.0 - tolerance), reference_hz * (1.0 + tolerance), color="r", alpha=0.08,
                        label=f"the checks' tolerance (+-{100 * tolerance:.1f} %)")
    axes[0].axvline(0.0, color="k", lw=0.6)
    left, right = axes[0].get_xlim()
    axes[0].axvspan(0.0, max(right, 1.0), color="C3", alpha=0.05, zorder=0)
    axes[0].set_xlim(left, max(right, 1.0))
    axes[0].text(0.98, 0.02, "Re s > 0: growing", transform=axes[0].transAxes, ha="right", fontsize=7, color="C3")
    axes[0].set_xlabel("Re s [1/s]")
    axes[0].set_ylabel("Im s / 2 pi [Hz]")
    axes[0].set_ylim(-1.0, highest + 1.0)
    axes[0].set_title("rig modes (markers: p_c frozen" + ("; dots: the gas in equilibrium" if equilibrium else "")
                      + "; Pade order %d poles confirmed with the exact delay)" % DEFAULT_PADE_ORDER, fontsize=8)
    axes[0].legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3, frameon=False)
    hertz = np.logspace(-1, 1.3, 400)
    for speed in RIG_SPEEDS:
        result = analyses.get((speed, 40.0))
        if result is None:
            continue
        response = np.array([complex(result.pitch_transfer(2j * math.pi * f)) for f in hertz])
        axes[1].loglog(hertz, np.abs(response), label=f"{speed:g} m/s, 40 deg, {result.trim.contact} wall")
        axes[2].semilogx(hertz, np.degrees(np.unwrap(np.angle(response))))
    for ax in axes[1:]:
        ax.axvline(reference_hz, color="r", ls="--", lw=0.8)
        ax.set_xlabel("frequency [Hz]")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].grid(True, alpha=0.3)
    axes[1].set_ylabel("|psi / delta_z| [rad/rad]")
    axes[1].legend(fontsize=7)
    axes[2].set_ylabel("arg(psi / delta_z) [deg]")
    axes[1].set_title("Bode: delta_z -> pitch (open loop; the rig is not controlled; p_c frozen)", fontsize=9)
    figure.suptitle("Towing-tank rig linearised about its trims (ASSUMED rig, tank_data/rig_assumptions.toml); "
                    "red: the tank's 4.6 Hz, compared as a prediction", fontsize=9)
    figure.tight_layout()
    return figure


def plot_body_wetting(profiles, table):
    """Clearance of the body to its cavity wall along the body at the Table 3 balances and the rig's trims.

    Parameters
    ----------
    profiles : dict
        point id ("vehicle/<beta>" or "rig/<V>/<beta>") -> (stations / L [1], clearance [m])
        (:func:`validation.body_wetting.clearance_profiles`).
    table : pandas.DataFrame
        :func:`validation.body_wetting.wetting_table` (contact, psi*, cylinder start of each point).

    Returns
    -------
    matplotlib.figure.Figure
    """
    figure, axes = plt.subplots(1, 2, figsize=(13, 6.2))
    rows = {row["point"]: row for _, row in table.iterrows()}
    speed_styles = ("-", "--", ":", "-.")
    for ax, kind, title in ((axes[0], "vehicle", "section 5 vehicle at the Table 3 balances"),
                            (axes[1], "rig", "tank rig at its linearised trims (ASSUMED rig)")):
        points = sorted((p for p in profiles if p.startswith(kind)),
                        key=lambda p: (float(rows[p]["speed [m/s]"]), float(rows[p]["beta_n [deg]"])))
        cones = sorted({float(rows[p]["beta_n [deg]"]) for p in points})
        speeds = sorted({float(rows[p]["speed [m/s]"]) for p in points})
        for k, point in enumerate(points):
            x, clearance = profiles[point]
            row = rows[point]
            # the rig: colour by cone, line style by speed (a review of 2026-12-13: nine default colours said neither)
            colour, style = ((f"C{k % 10}", "-") if kind == "vehicle" else
                             (f"C{cones.index(float(row['beta_n [deg]'])) % 10}",
                              speed_styles[speeds.index(float(row["speed [m/s]"])) % len(speed_styles)]))
            wall = "no wall contact" if row["contact"] == "free" else f"{row['contact']} wall"
            label = (f"{row['beta_n [deg]']:g} deg" if kind == "vehicle" else
                     f"{row['speed [m/s]']:g} m/s, {row['beta_n [deg]']:g} deg, {wall}")
            label += f", psi* {row['psi* [deg]']:+.2f} deg"
            ax.plot(x, 1e3 * clearance, style, color=colour, lw=1.2, label=label)
        cylinder = [float(rows[p]["cylinder start [m]"]) / float(rows[p]["length [m]"]) for p in points]
        if cylinder:
            ax.axvspan(0.0, min(cylinder), color="0.9", zorder=0, label="nose frustum (no pressure load modelled)")
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xlabel("station / L (cavitator base 0, transom 1)")
        ax.set_ylabel("clearance body - cavity wall [mm] (< 0: wetted)")
        lengths = sorted({float(rows[p]["length [m]"]) for p in points})
        ax.set_title(title + "".join(f", L = {length:g} m" for length in lengths), fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, frameon=False)  # off the curves
    figure.suptitle("The body in its steady cavity at the trims: the transom planing law describes a wetted strip at "
                    "the transom, the rest dry (the checks: the nose frustum dry)", fontsize=10)
    figure.tight_layout()
    return figure
