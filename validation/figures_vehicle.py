"""Figures of the vehicle part (plotting only; the numbers come from :mod:`validation.vehicle`)."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import paper_reference as ref  # noqa: E402

PAPER = "paper"


def _save(figure, path, layout=True):
    """Save ``figure`` as PNG to ``path`` (after ``tight_layout`` when ``layout``), close it, return ``path``."""
    if layout:
        figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return path


#: Shown range of the delta_z* panel [deg]; a value outside it is drawn at the edge as an arrow with its number.
TABLE3_DELTA_RANGE = (-20.0, 30.0)


def _split_at(beta, value, critical):
    """``value`` against ``beta`` [deg] as two pieces, either side of ``critical`` [deg].

    Returns
    -------
    list of (pandas.Series, pandas.Series)
        (beta, value) below and above ``critical``: Table 3's delta_z* jumps there (section 6), so the
        computed points are not joined across it.
    """
    below = beta < critical
    return [(beta[below], value[below]), (beta[~below], value[~below])]


def _mark_off_scale(axis, frame, column, low, high):
    """Mark the cone angles at which the simulated or the paper's ``column`` [deg] lies outside
    [``low``, ``high``] [deg]: an arrow at the axis edge with both values written beside it.

    Returns
    -------
    int
        The number of cone angles marked.
    """
    beta = frame["cone_angle [deg]"]
    computed, paper = frame[f"{column} [deg]"], frame[f"{column} paper [deg]"]
    outside = (computed < low) | (computed > high) | (paper < low) | (paper > high)
    for b, c, p in zip(beta[outside], computed[outside], paper[outside]):
        below = min(c, p) < low
        edge = low if below else high
        text = f"off scale at {b:g} deg:\nsupercav {c:.1f}, paper {p:.1f}"
        axis.annotate(text, xy=(b, edge), xytext=(b + 3.0, edge + (0.25 if below else -0.25) * (high - low)),
                      fontsize=7, ha="left", arrowprops=dict(arrowstyle="->", color="k"))
    return int(outside.sum())


def _table3_panel(axis, frame, column, tolerance, sign_only, critical, checked_label):
    """One quantity of Table 3 [deg]: computed line (broken at ``critical``), the paper's points with the
    relative ``tolerance`` band where a tolerance is checked, open points where ``sign_only`` (or nothing)
    is checked."""
    beta = frame["cone_angle [deg]"]
    computed, paper = frame[f"{column} [deg]"], frame[f"{column} paper [deg]"]
    for index, (b, v) in enumerate(_split_at(beta, computed, critical)):
        axis.plot(b, v, "o-", color="C0", label="supercav (simulated balance)" if index == 0 else None)
    checked = ~beta.isin(sign_only)
    axis.errorbar(beta[checked], paper[checked], yerr=tolerance * paper[checked].abs(), fmt="s", mfc="none",
                  color="C1", capsize=3, label=f"paper Table 3 (+/-{tolerance:.0%} checked)")
    if (~checked).any():  # no legend entry for an empty set (the report checks every column since 2026-12-14)
        axis.plot(beta[~checked], paper[~checked], "D", mfc="none", color="C2", label=checked_label)
    axis.axvline(critical, color="grey", ls=":", label=f"beta_cr = {critical:g} deg (paper)")
    axis.grid(alpha=0.3)


def draw_table3(frame, sign_only=(), critical=ref.CRITICAL_CONE_ANGLE_DEG.value):
    """Figure of Table 3: delta_z*, psi* [deg] against beta_n [deg], simulated and the paper's.

    Parameters
    ----------
    frame : pandas.DataFrame
        :func:`validation.vehicle.table3_frame` (columns ``cone_angle [deg]``, ``delta_z* [deg]``,
        ``delta_z* paper [deg]``, ``psi* [deg]``, ``psi* paper [deg]``).
    sign_only : tuple of float
        Cone angles [deg] at which only the sign of delta_z* is checked (and not psi*): drawn without a tolerance
        band. None in the report since 2026-12-14 (80 and 90 deg were, until their values were checked too).
    critical : float
        beta_cr [deg] (paper section 3), where the computed line is broken.

    Returns
    -------
    matplotlib.figure.Figure
    """
    tolerances = {"delta_z*": 0.10, "psi*": 0.05}  # the checks' (validation.vehicle.TABLE3_TOLERANCE_DELTA, _PSI)
    figure, (top, bottom, deviation) = plt.subplots(3, 1, figsize=(7, 9.0), sharex=True,
                                                    gridspec_kw={"height_ratios": (1.0, 1.0, 0.8)})
    _table3_panel(top, frame, "delta_z*", tolerances["delta_z*"], sign_only, critical, "paper Table 3 (sign checked)")
    _table3_panel(bottom, frame, "psi*", tolerances["psi*"], sign_only, critical, "paper Table 3 (not checked)")
    low, high = TABLE3_DELTA_RANGE
    top.set_ylim(low, high)
    _mark_off_scale(top, frame, "delta_z*", low, high)
    top.set_ylabel("delta_z* [deg]")
    bottom.set_ylabel("psi* [deg]")
    top.legend(fontsize=7, loc="upper left")
    bottom.legend(fontsize=7, loc="upper right")
    # the checked columns' relative deviations against their tolerances (a review of 2026-12-13: the disk's delta_z*,
    # 11 % off, could not be seen on the -20..30 deg axis)
    beta = frame["cone_angle [deg]"]
    checked = ~beta.isin(sign_only)
    for column, marker, color in (("delta_z*", "o", "C0"), ("psi*", "s", "C3")):
        tolerance = tolerances[column]
        paper = frame[f"{column} paper [deg]"][checked]
        error = 100.0 * (frame[f"{column} [deg]"][checked] / paper - 1.0)
        outside = error.abs() > 100.0 * tolerance
        deviation.axhspan(-100.0 * tolerance, 100.0 * tolerance, color=color, alpha=0.08)
        deviation.plot(beta[checked], error, marker, color=color, mfc="none",
                       label=f"{column}: supercav / paper - 1 (band: the check's +-{tolerance:.0%})")
        deviation.plot(beta[checked][outside], error[outside], marker, color=color, ms=9,
                       label=f"{column} outside its tolerance (not reproduced)" if outside.any() else None)
    deviation.axhline(0.0, color="k", lw=0.6)
    deviation.axvline(critical, color="grey", ls=":")
    deviation.set_ylabel("deviation [%]")
    deviation.grid(alpha=0.3)
    deviation.legend(fontsize=6, loc="upper left", ncol=2)
    deviation.set_xlabel("cone angle beta_n [deg]")
    top.set_title("Balanced motion: supercav vs paper Table 3 (section 6)")
    figure.tight_layout()
    return figure


def table3_figure(frame, path, sign_only=()):
    """Save :func:`draw_table3` to ``path`` (PNG); return ``path``."""
    return _save(draw_table3(frame, sign_only), path)


def draw_fig8(frame, table3=None, table3_position=0.6, critical=ref.CRITICAL_CONE_ANGLE_DEG.value):
    """Figure of Fig. 8: delta_z*, psi* [deg] against x_c / L, in the paper's panels (a: beta_n > beta_cr,
    b: beta_n < beta_cr), one line per cone angle.

    Parameters
    ----------
    frame : pandas.DataFrame
        :func:`validation.vehicle.fig8_frame` (columns ``cone_angle [deg]``, ``x_c/L [1]``,
        ``delta_z* [deg]``, ``psi* [deg]``, ``planing contact``). Balances without planing contact (the fins
        carry the afterbody alone) are drawn as open markers.
    table3 : mapping of (float, float) -> (float, float), optional
        Table 3's (delta_z*, psi*) [deg] by cone angle, drawn at ``table3_position``.
    table3_position : float
        x_c / L of the section 5 vehicle [1] (3.0 m / 5.0 m), where Table 3 applies.
    critical : float
        beta_cr [deg] (paper section 3): the cone angles above it go to panel a, below it to panel b.

    Returns
    -------
    matplotlib.figure.Figure
    """
    figure, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    for column, (panel, above) in enumerate((("a", True), ("b", False))):
        labelled = set()  # legend entries of this panel column already drawn
        for index, (beta, group) in enumerate(frame.groupby("cone_angle [deg]", sort=True)):
            if (beta > critical) != above:
                continue
            colour = f"C{index}"
            label = "disk" if beta == 180.0 else f"{beta:g} deg"
            planes = group["planing contact"].to_numpy(dtype=bool)
            x = group["x_c/L [1]"]
            for row, quantity in enumerate(("delta_z*", "psi*")):
                axis = axes[row, column]
                y = group[f"{quantity} [deg]"]
                axis.plot(x, y, "-", color=colour, label=label if row == 0 else None)
                axis.plot(x[planes], y[planes], "o", color=colour, ms=3)
                fin_borne = ~planes & np.isfinite(y.to_numpy())  # a missing balance (NaN) is no marker at all
                if fin_borne.any():
                    axis.plot(x[fin_borne], y[fin_borne], "o", color=colour, mfc="none", ms=5,
                              label=_once(labelled, row, "no planing: the fins carry the tail"))
                if table3 is not None and beta in table3:
                    axis.plot([table3_position], [table3[beta][row]], "s", mfc="none", color=colour, ms=8,
                              label=_once(labelled, row, f"paper Table 3 (x_c / L = {table3_position:g})"))
        axes[0, column].set_title(f"({panel}) beta_n {'>' if above else '<'} beta_cr = {critical:g} deg")
        axes[0, column].set_ylabel("delta_z* [deg]")
        axes[1, column].set_ylabel("psi* [deg]")
        axes[1, column].set_xlabel("mass centre x_c / L [1]")
        for row in range(2):
            axes[row, column].grid(alpha=0.3)
    # one legend below the panels, the markers' meaning in grey (a review of 2026-12-13: the panels' legends sat on
    # the 60 deg curve and its Table 3 square, with the markers' entries in the first cone's colour)
    from matplotlib.lines import Line2D

    handles, labels = [], []
    for ax in axes[0]:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            if label.endswith(" deg") or label == "disk":
                handles.append(handle)
                labels.append(label)
    fin_borne = ~frame["planing contact"].to_numpy(dtype=bool) & np.isfinite(frame["psi* [deg]"].to_numpy(dtype=float))
    if fin_borne.any():  # a missing balance (NaN) is no fin-borne point
        handles.append(Line2D([], [], ls="", marker="o", mfc="none", color="0.3", ms=5))
        labels.append("open: no planing, the fins carry the tail")
    if table3 is not None:
        handles.append(Line2D([], [], ls="", marker="s", mfc="none", color="0.3", ms=8))
        labels.append(f"square: paper Table 3 (x_c / L = {table3_position:g})")
    figure.legend(handles, labels, loc="lower center", ncol=min(len(labels), 5), fontsize=8, frameon=False)
    figure.suptitle("Balanced delta_z*, psi* against the mass-centre position: supercav (Fig. 8's statement: "
                    "linear for any cone angle)", fontsize=10)
    figure.tight_layout(rect=(0.0, 0.07 if len(labels) <= 5 else 0.11, 1.0, 1.0))
    return figure


def _once(labelled, row, label):
    """``label`` the first time it is asked for in ``row`` (recorded in the set ``labelled``), else None."""
    if (row, label) in labelled:
        return None
    labelled.add((row, label))
    return label


def fig8_figure(frame, path, table3=None, table3_position=0.6):
    """Save :func:`draw_fig8` to ``path`` (PNG); return ``path``. Saved without a second ``tight_layout`` (as
    Fig. 9): :func:`draw_fig8` lays the panels out above the band its figure legend needs."""
    return _save(draw_fig8(frame, table3, table3_position), path, layout=False)


def deflection(frame, length):
    """Dimensionless deflection y / L of the mass centre from its starting height, up + [1] (the
    paper's Fig. 9 ordinate; ``frame`` has ``depth [m]``, ``length`` is L [m])."""
    depth = frame["depth [m]"]
    return -(depth - depth.iloc[0]) / length


def draw_fig9(open_loop, closed_loop, length, closed_loop_limit, paper_case=40.0, open_loop_criteria=None):
    """Fig. 9: pitch psi [deg] and deflection y / L [1] against distance [m], simulated.

    Parameters
    ----------
    open_loop : dict
        :class:`validation.vehicle.Run` without stabilisation by cone angle [deg] (panel a).
    closed_loop : Run
        The run with law (17) at ``paper_case`` (panel b).
    length : float
        Vehicle length L [m] that makes the deflection dimensionless.
    closed_loop_limit : float
        Band [m] on |H - H0| that the report's closed-loop check holds the stabilised run to; drawn
        in panel b as +/- ``closed_loop_limit / length``.
    paper_case : float
        Cone angle [deg] of the paper's Fig. 9.
    open_loop_criteria : dict, optional
        Per cone angle [deg] of ``open_loop``: (threshold [m], growth [1], needed growth [1]) of the report's
        divergence check (``validation.vehicle.fig9_checks``): the threshold on max |H - H0| is drawn in panel a
        as +/- threshold / ``length`` (dotted, the run's colour) and the growth of |H - H0| over the last 100 m
        against the 100 m before goes into the run's label.

    Returns
    -------
    matplotlib.figure.Figure
    """
    figure, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    criteria = open_loop_criteria or {}
    for beta, run in open_loop.items():
        frame = run.frame
        label = f"beta_n = {beta:g} deg" + (" (the paper's case)" if beta == paper_case else "")
        if beta in criteria:
            threshold, growth, needed = criteria[beta]
            label += f"; growth {growth:.2f}× per 100 m (check: ≥ {needed:g}×)"
        (line,) = axes[0, 0].plot(frame["distance [m]"], frame["pitch [deg]"], label=label)
        axes[1, 0].plot(frame["distance [m]"], deflection(frame, length), color=line.get_color())
        if beta in criteria:
            distance = frame["distance [m]"]
            axes[1, 0].hlines([-threshold / length, threshold / length], distance.iloc[0], distance.iloc[-1],
                              colors=line.get_color(), linestyles=":", linewidth=1.0)
    frame = closed_loop.frame
    axes[0, 1].plot(frame["distance [m]"], frame["pitch [deg]"], color="C0")
    axes[1, 1].plot(frame["distance [m]"], deflection(frame, length), color="C0")
    band = closed_loop_limit / length
    axes[1, 1].axhspan(-band, band, color="C2", alpha=0.12,
                       label=f"check: |H - H0| < {closed_loop_limit:g} m (y / L within +/-{band:g})")
    axes[1, 1].legend(fontsize=8, loc="upper right")
    if criteria:
        axes[1, 0].text(0.02, 0.03, "dotted: the divergence check's threshold on |H - H0|, +/- threshold / L",
                        transform=axes[1, 0].transAxes, fontsize=7, color="0.3")
    axes[0, 0].set_title("(a) supercav, without stabilisation")
    axes[0, 1].set_title(f"(b) supercav, law (17), k = (2, 5, 10), {paper_case:g} deg")
    for axis in axes[0]:
        axis.set_ylabel("pitch psi [deg]")
    for axis in axes[1]:
        axis.set_ylabel("deflection y / L [1] (up +)")
        axis.set_xlabel("distance s [m]")
    for axis in axes.flat:
        axis.grid(alpha=0.3)
    # one run a row when the labels carry the growth (three to a row would leave the figure)
    columns = 1 if criteria else 3
    figure.legend(*axes[0, 0].get_legend_handles_labels(), loc="lower left", ncol=columns, fontsize=8,
                  title="panel (a)", title_fontsize=8)
    figure.suptitle("Simulated Fig. 9 cases (paper section 7); the paper shows curves only, no numbers")
    rows = math.ceil(len(open_loop) / columns)
    figure.tight_layout(rect=(0, 0.04 + 0.035 * rows, 1, 1))
    return figure


def fig9_figure(open_loop, closed_loop, path, length=5.0, closed_loop_limit=0.01, open_loop_criteria=None):
    """Save :func:`draw_fig9` to ``path`` (PNG); return ``path``."""
    return _save(draw_fig9(open_loop, closed_loop, length, closed_loop_limit,
                           open_loop_criteria=open_loop_criteria), path, layout=False)


#: Lowest |H - H0| shown on the departure figure, as a fraction of the departure threshold [1] (three
#: decades: below, the log scale spends its height on the notches where H - H0 changes sign).
DEPARTURE_FLOOR = 1.0e-3


def draw_departure(runs, limit, figure_distance, horizon):
    """|H - H0| [m] of the long open-loop runs against distance [m] on a log scale.

    Parameters
    ----------
    runs : dict
        :class:`validation.vehicle.Run` by cone angle [deg].
    limit : float
        Departure threshold [m] of the check.
    figure_distance : float
        Length [m] of the paper's Fig. 9 a.
    horizon : float
        Distance [m] within which the check asks for the departure.

    Returns
    -------
    matplotlib.figure.Figure
    """
    figure, axis = plt.subplots(figsize=(10, 4.5))
    for beta, run in runs.items():
        frame = run.frame
        error = (frame["depth [m]"] - frame["depth [m]"].iloc[0]).abs()
        axis.semilogy(frame["distance [m]"], error.clip(lower=1e-6), label=f"supercav, beta_n = {beta:g} deg")
    axis.axhline(limit, color="k", ls="--", lw=1, label=f"check: departure threshold {limit:g} m")
    axis.axvline(horizon, color="k", ls="-.", lw=1, label=f"check: within {horizon:g} m")
    axis.axvline(figure_distance, color="0.4", ls=":", lw=1, label=f"end of paper Fig. 9 a ({figure_distance:g} m)")
    axis.set_ylim(DEPARTURE_FLOOR * limit, None)
    axis.set_xlim(0.0, 1.03 * horizon)
    axis.set_xlabel("distance s [m]")
    axis.set_ylabel("|H - H0| [m]")
    axis.set_title("Section 7, simulated open loop from the seeded balance (0.01 rad/s pitch rate);\n"
                   "the paper shows no curve beyond Fig. 9 a", fontsize=10)
    axis.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # outside: the curves fill the axes
    axis.grid(alpha=0.3, which="both")
    return figure


def departure_figure(runs, limit, figure_distance, path, horizon=1500.0):
    """Save :func:`draw_departure` to ``path`` (PNG); return ``path``."""
    return _save(draw_departure(runs, limit, figure_distance, horizon), path)


def draw_fig10(runs, cases, tolerance=0.10):
    """Fig. 10: height [m] of the mass centre against distance [m], simulated, with the paper's
    distances to the surface and their relative ``tolerance`` band; the end of a run stopped by its
    "surface" event is marked with the distance and the part that reached the surface (the cavitator,
    ahead of and above the mass centre, in the report's runs).

    Parameters
    ----------
    runs : dict
        :class:`validation.vehicle.Run` by cone angle [deg].
    cases : dict
        Cone angle [deg] -> (delta_z [deg], :class:`validation.paper_reference.Reference` [m]).
    tolerance : float
        Relative tolerance [1] of the check.

    Returns
    -------
    matplotlib.figure.Figure
    """
    figure, axis = plt.subplots(figsize=(8, 4))
    for beta, run in runs.items():
        frame = run.frame
        line, = axis.plot(frame["distance [m]"], -frame["depth [m]"],
                          label=f"supercav: beta_n = {beta:g} deg, delta_z = {cases[beta][0]} deg")
        if run.event == "surface":
            end_distance, end_height = float(frame["distance [m]"].iloc[-1]), -float(frame["depth [m]"].iloc[-1])
            which = "cavitator" if run.reason.startswith("the cavitator") else "mass centre"
            axis.plot([end_distance], [end_height], marker="x", color=line.get_color())
            axis.annotate(f"{end_distance:.0f} m: {which}\nat the surface", xy=(end_distance, end_height),
                          xytext=(6, -4), textcoords="offset points", ha="left", va="top", fontsize=7,
                          color=line.get_color())
        reference = cases[beta][1].value
        axis.axvspan((1 - tolerance) * reference, (1 + tolerance) * reference, color=line.get_color(), alpha=0.12)
        axis.axvline(reference, color=line.get_color(), ls="--", lw=1,
                     label=f"paper: surface at {reference:g} m (+/-{tolerance:.0%} checked)")
    axis.axhline(0.0, color="k", lw=1)
    axis.set_xlabel("distance s [m]")
    axis.set_ylabel("height of the mass centre [m]")
    axis.set_title("Paper section 8, Fig. 10: simulated delta-control in depth (autopilot off)")
    axis.legend(fontsize=8, loc="lower right")
    axis.grid(alpha=0.3)
    return figure


def fig10_figure(runs, cases, path, tolerance=0.10):
    """Save :func:`draw_fig10` to ``path`` (PNG); return ``path``."""
    return _save(draw_fig10(runs, cases, tolerance), path)


def draw_fig11(runs, delta_y_deg):
    """Fig. 11: lateral offset [m] against distance [m], simulated, with |offset| at the end written
    (the quantity whose order the report checks).

    Parameters
    ----------
    runs : dict
        :class:`validation.vehicle.Run` by cone angle [deg].
    delta_y_deg : float
        Rotary angle in the horizontal plane [deg] (chosen by this project: the paper gives none).

    Returns
    -------
    matplotlib.figure.Figure
    """
    figure, axis = plt.subplots(figsize=(8, 4))
    for beta, run in runs.items():
        frame = run.frame
        end = float(frame["lateral_offset [m]"].iloc[-1])
        line, = axis.plot(frame["distance [m]"], frame["lateral_offset [m]"],
                          label=f"supercav: beta_n = {beta:g} deg" + (" (disk)" if beta == 180.0 else ""))
        axis.annotate(f"|z| = {abs(end):.1f} m", xy=(float(frame["distance [m]"].iloc[-1]), end),
                      xytext=(4, 0), textcoords="offset points", va="center", fontsize=8, color=line.get_color())
    axis.margins(x=0.12)
    axis.set_xlabel("distance s [m]")
    axis.set_ylabel("lateral offset z [m] (starboard +)")
    axis.set_title(f"Paper section 8, Fig. 11: simulated course manoeuvre, stabilisation on,\n"
                   f"delta_y = {delta_y_deg:g} deg (chosen here; the paper gives no value)", fontsize=10)
    axis.legend(fontsize=8, title="check: |z| at the end, 40 > 60 deg > disk", title_fontsize=8)
    axis.grid(alpha=0.3)
    return figure


def fig11_figure(runs, path, delta_y_deg=0.3):
    """Save :func:`draw_fig11` to ``path`` (PNG); return ``path``."""
    return _save(draw_fig11(runs, delta_y_deg), path)


def _joint_legend(axis, twin, **options):
    """One legend in ``axis`` for the lines of ``axis`` and of its twin axis ``twin`` (two legends of
    twin axes are placed independently and can cover each other)."""
    handles, labels = axis.get_legend_handles_labels()
    more_handles, more_labels = twin.get_legend_handles_labels()
    return axis.legend(handles + more_handles, labels + more_labels, **options)


def draw_fig12(frame, step_time):
    """Fig. 12, simulated: (a) L_c / L [1], beta_n [rad] and p_c' [1], (b) c_nx, c_bx, c_x [1] against time [s].

    Parameters
    ----------
    frame : pandas.DataFrame
        :func:`supercav_fmu.cone_control.run_cone_control` (columns ``time_s``, ``cavity_length_ratio``,
        ``cone_angle_rad``, ``cavity_pressure_ratio``, ``c_nx``, ``c_bx``, ``c_x``).
    step_time : float
        Time [s] of the beta_n step.

    Returns
    -------
    matplotlib.figure.Figure
    """
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    time = frame["time_s"]
    top.plot(time, frame["cavity_length_ratio"], label="L_c / L")
    top.plot(time, frame["cone_angle_rad"], "-.", label="beta_n [rad]")
    right = top.twinx()
    right.plot(time, frame["cavity_pressure_ratio"], color="C3", label="p_c' = 2 p_c / (rho V0^2) (right axis)")
    top.set_ylabel("L_c / L [1], beta_n [rad]")
    right.set_ylabel("p_c' [1]")
    bottom.plot(time, frame["c_nx"], label="c_nx (cavitator)")
    bottom.plot(time, frame["c_bx"], label="c_bx (wetted body)")
    bottom.plot(time, frame["c_x"], label="c_x (total)")
    bottom.set_ylabel("drag coefficients, eq. (18) [1]")
    for axis in (top, bottom):
        axis.axvline(step_time, color="grey", ls=":", label=f"beta_n step, t = {step_time:g} s")
        axis.grid(alpha=0.3)
    _joint_legend(top, right, fontsize=8, ncol=2, loc="lower left", bbox_to_anchor=(0.0, 1.01))  # above: no data
    bottom.legend(fontsize=8, loc="upper right")
    bottom.set_xlabel("time [s]")
    figure.suptitle("Paper section 9, Fig. 12, simulated (the paper shows curves only; D_n = 50 mm ASSUMPTION)",
                    fontsize=10)
    return figure


def fig12_figure(frame, step_time, path):
    """Save :func:`draw_fig12` to ``path`` (PNG); return ``path``."""
    return _save(draw_fig12(frame, step_time), path)


def draw_fig13(runs):
    """Fig. 13, simulated: cavity length [m], total drag coefficient [1], and the schedules H(t) [m],
    beta_n(t) [rad] that the paper plots with them, against time [s].

    Parameters
    ----------
    runs : dict
        Label -> :func:`supercav_fmu.cone_control.run_cone_control` frame (columns ``time_s``,
        ``cavity_length_m``, ``c_x``, ``depth_m``, ``cone_angle_rad``).

    Returns
    -------
    matplotlib.figure.Figure
    """
    figure, (top, middle, depth, cone) = plt.subplots(4, 1, figsize=(8, 8.5), sharex=True,
                                                      gridspec_kw={"height_ratios": (3, 3, 1.5, 1.5)})
    for index, (label, frame) in enumerate(runs.items()):
        color = f"C{index}"
        top.plot(frame["time_s"], frame["cavity_length_m"], color=color, label=f"supercav, {label}")
        middle.plot(frame["time_s"], frame["c_x"], color=color, label=f"supercav, {label}")
        cone.plot(frame["time_s"], frame["cone_angle_rad"], color=color, label=label)
    first = next(iter(runs.values()))
    depth.plot(first["time_s"], first["depth_m"], "k-.", label="depth H (input, both runs)")
    top.set_ylabel("cavity length L_c [m]")
    middle.set_ylabel("total drag c_x [1]")
    depth.set_ylabel("H [m]")
    cone.set_ylabel("beta_n [rad]")
    cone.set_xlabel("time [s]")
    for axis in (top, middle, depth, cone):
        axis.legend(fontsize=7, loc="upper right" if axis in (top, middle) else "center right")
        axis.grid(alpha=0.3)
    top.set_title("Paper section 9, Fig. 13, simulated: depth step 5 -> 10 m (the paper shows curves only)",
                  fontsize=10)
    return figure


def fig13_figure(runs, path):
    """Save :func:`draw_fig13` to ``path`` (PNG); return ``path``."""
    return _save(draw_fig13(runs), path)
