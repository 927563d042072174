"""Figures of the vehicle part (validation.figures_vehicle): what each figure draws, read off its artists.

The data are small synthetic frames with the columns of the real runs (no simulation is run), so
each test checks the drawing only: labels, which reference is drawn where, and the ranges.
Reference: the synthetic frames' own numbers (the "computed" columns differ from the paper's, so a
figure that draws one in place of the other fails), the paper's values in validation.paper_reference and
the checks' tolerances in validation.vehicle. Tolerance: exact for labels, point sets and values taken
unchanged from the frames; 1e-12 relative where the figure scales them (tolerance bars, y / L).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest
from matplotlib.container import ErrorbarContainer

from validation import figures_vehicle as fv
from validation import paper_reference as ref
from validation import vehicle


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


#: The synthetic "computed" Table 3 columns are the paper's times this factor, so that they differ from them.
COMPUTED_FACTOR = 1.03


def _table3_frame():
    """Table 3 as the paper column and 1.03 x Table 3 as the 'computed' one (the drawing does not care what
    the numbers are, but the two must differ for the figure's choice of column to be tested)."""
    beta = list(ref.TABLE_CONE_ANGLES_DEG)
    delta = [ref.TABLE3_DELTA_Z_DEG[b].value for b in beta]
    psi = [ref.TABLE3_PSI_DEG[b].value for b in beta]
    return pd.DataFrame({"cone_angle [deg]": beta, "delta_z* [deg]": [COMPUTED_FACTOR * v for v in delta],
                         "delta_z* paper [deg]": delta, "psi* [deg]": [COMPUTED_FACTOR * v for v in psi],
                         "psi* paper [deg]": psi})


def _span_limits(patch, along="y"):
    """(low, high) in data units of an axhspan (``along="y"``) or axvspan (``"x"``) patch: a Rectangle
    from matplotlib 3.9 on, a Polygon before."""
    if hasattr(patch, "get_xy") and not hasattr(patch, "get_height"):
        values = patch.get_xy()[:, 1 if along == "y" else 0]
        return float(min(values)), float(max(values))
    start, size = (patch.get_y(), patch.get_height()) if along == "y" else (patch.get_x(), patch.get_width())
    return float(start), float(start + size)


def _legend_texts(axis):
    legend = axis.get_legend()
    return [] if legend is None else [text.get_text() for text in legend.get_texts()]


# -- Table 3 -------------------------------------------------------------------------------------
def test_table3_tolerance_bars_only_where_a_tolerance_is_checked():
    # reference: the report's Table 3 checks (validation.vehicle): delta_z* within TABLE3_TOLERANCE_DELTA
    # (10 %) and psi* within TABLE3_TOLERANCE_PSI (5 %) of the paper's value (here with 80 and 90 deg drawn as sign
    # only, the report's until 2026-12-14); each bar is paper +/- tolerance x |paper| (1e-12 relative), centred on
    # the paper's point (exact)
    frame = _table3_frame()
    checked = frame[~frame["cone_angle [deg]"].isin((80.0, 90.0))]
    figure = fv.draw_table3(frame, sign_only=(80.0, 90.0))
    for axis, column, tolerance in zip(figure.axes, ("delta_z*", "psi*"),
                                       (vehicle.TABLE3_TOLERANCE_DELTA, vehicle.TABLE3_TOLERANCE_PSI)):
        bars = [c for c in axis.containers if isinstance(c, ErrorbarContainer)]
        assert len(bars) == 1
        data_line, _, (bar_lines,) = bars[0].lines
        assert list(data_line.get_xdata()) == list(checked["cone_angle [deg]"])
        assert list(data_line.get_ydata()) == list(checked[f"{column} paper [deg]"])
        paper = checked[f"{column} paper [deg]"].to_numpy()
        segments = np.array(bar_lines.get_segments())            # (point, end, xy)
        np.testing.assert_allclose(segments[:, :, 1].min(axis=1), paper - tolerance * np.abs(paper), rtol=1e-12)
        np.testing.assert_allclose(segments[:, :, 1].max(axis=1), paper + tolerance * np.abs(paper), rtol=1e-12)


def test_table3_each_panel_has_its_own_legend_with_its_tolerance():
    # reference: the checks' tolerances (validation.vehicle.TABLE3_TOLERANCE_DELTA, _PSI), written as printed
    top, bottom, deviation = fv.draw_table3(_table3_frame()).axes
    assert f"paper Table 3 (+/-{vehicle.TABLE3_TOLERANCE_DELTA:.0%} checked)" in _legend_texts(top)
    assert f"paper Table 3 (+/-{vehicle.TABLE3_TOLERANCE_PSI:.0%} checked)" in _legend_texts(bottom)
    # the report checks every column's values since 2026-12-14 (the default): no "sign checked" / "not checked"
    # entry then; with sign-only columns they are drawn and named
    assert not any("checked)" in text and "+/-" not in text for text in _legend_texts(top) + _legend_texts(bottom))
    top_signs, bottom_signs, _ = fv.draw_table3(_table3_frame(), sign_only=(80.0, 90.0)).axes
    assert any("not checked" in text for text in _legend_texts(bottom_signs))
    assert any("sign checked" in text for text in _legend_texts(top_signs))
    # the deviation panel (since 2026-12-13): each checked column's supercav / paper - 1 [%] with its band; the frame's
    # computed columns are 1.03 x the paper's, so every point lies at +3 %, inside both bands, and no "outside"
    # marker is drawn
    texts = _legend_texts(deviation)
    assert any(f"delta_z*: supercav / paper - 1 (band: the check's +-{vehicle.TABLE3_TOLERANCE_DELTA:.0%})" in t
               for t in texts)
    assert any(f"psi*: supercav / paper - 1 (band: the check's +-{vehicle.TABLE3_TOLERANCE_PSI:.0%})" in t for t in texts)
    assert not any("outside its tolerance" in t for t in texts)
    plotted = [y for line in deviation.get_lines() for y in line.get_ydata() if len(line.get_xdata()) > 2]
    assert plotted and np.allclose(plotted, 100.0 * (COMPUTED_FACTOR - 1.0))
    # a disk delta_z* 20 % off its paper value is drawn again, filled, as outside its tolerance
    frame = _table3_frame()
    frame.loc[frame["cone_angle [deg]"] == 180.0, "delta_z* [deg]"] *= 1.2 / COMPUTED_FACTOR
    deviation = fv.draw_table3(frame).axes[2]
    (outside,) = [line for line in deviation.get_lines() if line.get_label().startswith("delta_z* outside")]
    assert list(outside.get_xdata()) == [180.0] and outside.get_ydata()[0] == pytest.approx(20.0)


def test_table3_simulated_line_is_not_joined_across_beta_cr():
    # reference: beta_cr = 86.85 deg (paper section 3), where delta_z* changes sign; the two pieces together
    # are the frame's computed column (not the paper's), point for point (exact)
    critical = ref.CRITICAL_CONE_ANGLE_DEG.value
    frame = _table3_frame()
    for axis, column in zip(fv.draw_table3(frame).axes, ("delta_z*", "psi*")):
        simulated = [line for line in axis.get_lines() if line.get_color() == "C0"]
        assert len(simulated) == 2
        for line in simulated:
            x = np.asarray(line.get_xdata())
            assert (x < critical).all() or (x > critical).all()
        assert [x for line in simulated for x in line.get_xdata()] == list(frame["cone_angle [deg]"])
        assert [y for line in simulated for y in line.get_ydata()] == list(frame[f"{column} [deg]"])


def test_table3_off_scale_points_are_written_out():
    # reference: Table 3, delta_z* = -65.1021 deg at 90 deg, below the shown range TABLE3_DELTA_RANGE; the only
    # off-scale angle, written with both values to 0.1 deg (exact text)
    top = fv.draw_table3(_table3_frame()).axes[0]
    low, high = top.get_ylim()
    assert (low, high) == fv.TABLE3_DELTA_RANGE
    texts = [text.get_text() for text in top.texts]
    assert ref.TABLE3_DELTA_Z_DEG[90.0].value < low
    computed = COMPUTED_FACTOR * ref.TABLE3_DELTA_Z_DEG[90.0].value
    assert texts == [f"off scale at 90 deg:\nsupercav {computed:.1f}, paper -65.1"]


# -- Fig. 9 --------------------------------------------------------------------------------------
def _run(frame, event=None, reason=""):
    """A stand-in for validation.vehicle.Run: the figures read ``frame``, ``event`` and ``reason`` only."""
    from types import SimpleNamespace

    return SimpleNamespace(frame=frame, event=event, reason=reason)


def _path_frame(depth_end=10.5, lateral_end=0.0, n=51):
    distance = np.linspace(0.0, 500.0, n)
    return pd.DataFrame({"distance [m]": distance, "depth [m]": np.linspace(10.0, depth_end, n),
                         "lateral_offset [m]": np.linspace(0.0, lateral_end, n),
                         "pitch [deg]": np.full(n, 0.5)})


def test_fig9_plots_the_papers_dimensionless_deflection_up_positive():
    open_loop = {40.0: _run(_path_frame(depth_end=10.5)), 180.0: _run(_path_frame(depth_end=9.0))}
    figure = fv.draw_fig9(open_loop, _run(_path_frame(depth_end=10.001)), length=5.0, closed_loop_limit=0.01)
    lower_left = figure.axes[2]
    assert "y / L" in lower_left.get_ylabel() and "up +" in lower_left.get_ylabel()
    ends = sorted(line.get_ydata()[-1] for line in lower_left.get_lines())
    assert ends == pytest.approx([-0.1, 0.2])  # 0.5 m deeper = -0.1 L; 1 m higher = +0.2 L


def test_fig9_closed_loop_panel_draws_the_checked_band_and_the_legend_leaves_the_data():
    figure = fv.draw_fig9({40.0: _run(_path_frame())}, _run(_path_frame(depth_end=10.001)), length=5.0,
                          closed_loop_limit=0.01)
    open_pitch, closed_pitch, _, closed_depth = figure.axes
    (band,) = closed_depth.patches
    assert _span_limits(band) == pytest.approx((-0.002, 0.002))
    assert any("0.01 m" in text for text in _legend_texts(closed_depth))
    assert open_pitch.get_legend() is None and len(figure.legends) == 1
    assert "paper's case" in figure.legends[0].get_texts()[0].get_text()
    assert "supercav" in open_pitch.get_title() and "supercav" in closed_pitch.get_title()


# -- section 7 beyond Fig. 9, Figs. 10-11 --------------------------------------------------------
def test_departure_draws_the_checks_horizon_and_keeps_the_legend_outside():
    runs = {40.0: _run(_path_frame(depth_end=11.2)), 180.0: _run(_path_frame(depth_end=8.5))}
    figure = fv.draw_departure(runs, limit=1.0, figure_distance=500.0, horizon=1500.0)
    axis = figure.axes[0]
    assert [line.get_xdata()[0] for line in axis.get_lines() if line.get_linestyle() == "-."] == [1500.0]
    assert axis.get_xlim()[1] >= 1500.0
    assert axis.get_ylim()[0] == pytest.approx(1.0e-3)
    anchor = axis.get_legend().get_bbox_to_anchor().transformed(axis.transAxes.inverted())
    assert anchor.x0 > 1.0
    assert all(text.startswith(("supercav", "check", "end of paper")) for text in _legend_texts(axis))


def test_fig10_labels_simulated_and_papers_lines_with_the_checked_band():
    from validation.paper_reference import Reference

    cases = {40.0: (1.2, Reference(416.0, "m", "s. 8"))}
    figure = fv.draw_fig10({40.0: _run(_path_frame(depth_end=0.0))}, cases, tolerance=0.10)
    axis = figure.axes[0]
    texts = _legend_texts(axis)
    assert texts[0].startswith("supercav:") and texts[1].startswith("paper:") and "10%" in texts[1]
    assert _span_limits(axis.patches[0], along="x") == pytest.approx((374.4, 457.6))
    assert not axis.texts  # no surface event: no end mark


def test_fig10_marks_the_end_of_a_run_stopped_at_the_surface_with_the_part_that_reached_it():
    """A run stopped by its 'surface' event ends short of height 0 when the cavitator reached the surface first
    (Simulation._check_events, 2026-12-13): the end is marked with its distance and the part named."""
    from validation.paper_reference import Reference

    cases = {40.0: (1.2, Reference(416.0, "m", "s. 8"))}
    run = _run(_path_frame(depth_end=0.35), event="surface",
               reason="the cavitator reached the water surface at t = 2.3890 s, distance 286.44 m (...)")
    axis = fv.draw_fig10({40.0: run}, cases, tolerance=0.10).axes[0]
    assert [text.get_text() for text in axis.texts] == ["500 m: cavitator\nat the surface"]


def test_fig11_names_the_chosen_delta_y_and_writes_the_checked_end_offsets():
    runs = {40.0: _run(_path_frame(lateral_end=-25.0)), 180.0: _run(_path_frame(lateral_end=4.0))}
    axis = fv.draw_fig11(runs, delta_y_deg=0.3).axes[0]
    assert "0.3 deg" in axis.get_title() and "paper gives no value" in axis.get_title()
    assert sorted(text.get_text() for text in axis.texts) == ["|z| = 25.0 m", "|z| = 4.0 m"]
    assert all(text.startswith("supercav:") for text in _legend_texts(axis))


# -- Figs. 12-13 ---------------------------------------------------------------------------------
def _cone_frame(n=11):
    time = np.linspace(0.0, 2.0, n)
    return pd.DataFrame({"time_s": time, "cavity_length_ratio": np.full(n, 0.9),
                         "cone_angle_rad": np.where(time < 1.0, 1.05, 1.55), "cavity_pressure_ratio": np.full(n, 0.012),
                         "c_nx": np.full(n, 0.3), "c_bx": np.full(n, 0.5), "c_x": np.full(n, 0.8),
                         "cavity_length_m": np.full(n, 4.6), "depth_m": np.where(time < 1.0, 5.0, 10.0)})


def test_fig12_has_y_labels_and_one_legend_above_the_twin_axes():
    # reference: Fig. 12 of the paper (section 9): (a) L_c / L, beta_n [rad] and p_c' (right axis), (b) the drag
    # coefficients of eq. (18); each curve is its frame column unchanged (exact), the step at step_time
    frame = _cone_frame()
    figure = fv.draw_fig12(frame, step_time=1.0)
    top, bottom, right = figure.axes
    assert top.get_ylabel() == "L_c / L [1], beta_n [rad]"
    assert bottom.get_ylabel() == "drag coefficients, eq. (18) [1]" and right.get_ylabel() == "p_c' [1]"
    curves = {line.get_label(): list(line.get_ydata()) for axis in (top, bottom, right) for line in axis.get_lines()}
    for label, column in (("L_c / L", "cavity_length_ratio"), ("beta_n [rad]", "cone_angle_rad"),
                          ("p_c' = 2 p_c / (rho V0^2) (right axis)", "cavity_pressure_ratio"),
                          ("c_nx (cavitator)", "c_nx"), ("c_bx (wetted body)", "c_bx"), ("c_x (total)", "c_x")):
        assert curves[label] == list(frame[column]), label
    assert [line.get_xdata()[0] for line in top.get_lines() if line.get_linestyle() == ":"] == [1.0]
    assert right.get_legend() is None
    texts = _legend_texts(top)
    assert "beta_n [rad]" in texts and any(text.startswith("p_c'") for text in texts)
    anchor = top.get_legend().get_bbox_to_anchor().transformed(top.transAxes.inverted())
    assert anchor.y0 > 1.0


def test_fig13_plots_the_depth_and_cone_angle_schedules():
    # reference: Fig. 13 of the paper (section 9) plots H(t) and beta_n(t) with L_c and c_x; each curve is its
    # run's column unchanged (exact; the held run's beta_n is a constant 60 deg = 1.0472 rad, unlike the other)
    held = _cone_frame().assign(cone_angle_rad=np.radians(60.0), cavity_length_m=4.0, c_x=0.7)
    runs = {"with beta_n control": _cone_frame(), "beta_n held at 60 deg": held}
    figure = fv.draw_fig13(runs)
    assert len(figure.axes) == 4
    top, middle, depth, cone = figure.axes
    assert depth.get_ylabel() == "H [m]" and list(depth.get_lines()[0].get_ydata()) == list(_cone_frame()["depth_m"])
    assert cone.get_ylabel() == "beta_n [rad]" and len(cone.get_lines()) == 2
    for axis, column in ((top, "cavity_length_m"), (middle, "c_x"), (cone, "cone_angle_rad")):
        assert [list(line.get_ydata()) for line in axis.get_lines()] == [list(f[column]) for f in runs.values()], column
    assert all(text.startswith("supercav") for text in _legend_texts(figure.axes[0]))


# -- Fig. 8 --------------------------------------------------------------------------------------
def _fig8_frame():
    """Two cones below beta_cr and the disk above it, straight synthetic lines; the 30 deg cone without planing
    contact at its first point."""
    rows = []
    for beta, delta0, psi0 in ((30.0, 0.3, 0.62), (40.0, 1.2, 0.55), (180.0, -8.0, 0.36)):
        for k, x in enumerate(np.linspace(0.5, 0.7, 5)):
            rows.append({"cone_angle [deg]": beta, "x_c/L [1]": x, "delta_z* [deg]": delta0 - k,
                         "psi* [deg]": psi0 - 0.01 * k, "planing contact": not (beta == 30.0 and k == 0)})
    return pd.DataFrame(rows)


def test_fig8_panels_split_at_beta_cr_and_mark_fin_borne_points():
    """Panel a (left column) holds the disk only, panel b the cones (the paper's caption: a beta_n > beta_cr,
    b beta_n < beta_cr); delta_z* on top, psi* below, each line the frame's values unchanged; the one
    fin-borne point is an open marker; Table 3's squares sit at x_c / L = 0.6."""
    frame = _fig8_frame()
    table3 = {beta: (ref.TABLE3_DELTA_Z_DEG[beta].value, ref.TABLE3_PSI_DEG[beta].value) for beta in (30.0, 40.0, 180.0)}
    figure = fv.draw_fig8(frame, table3, 0.6)
    axes = figure.axes
    (a_delta, b_delta), (a_psi, b_psi) = (axes[0], axes[1]), (axes[2], axes[3])
    assert "beta_n >" in a_delta.get_title() and "beta_n <" in b_delta.get_title()
    # one legend below the panels (since 2026-12-13): the cones in their colours, the markers' meaning in grey
    (legend,) = figure.legends
    assert [t.get_text() for t in legend.get_texts()] == ["disk", "30 deg", "40 deg",
                                                          "open: no planing, the fins carry the tail",
                                                          "square: paper Table 3 (x_c / L = 0.6)"]
    assert all(ax.get_legend() is None for ax in axes)
    lines = [line for line in b_psi.get_lines() if line.get_linestyle() == "-"]
    np.testing.assert_array_equal(lines[0].get_ydata(), frame[frame["cone_angle [deg]"] == 30.0]["psi* [deg]"])
    open_markers = [line for line in b_psi.get_lines() if line.get_markerfacecolor() == "none"
                    and line.get_marker() == "o"]
    assert len(open_markers) == 1 and list(open_markers[0].get_xdata()) == [0.5]
    squares = [line for line in a_psi.get_lines() if line.get_marker() == "s"]
    assert [(list(s.get_xdata()), list(s.get_ydata())) for s in squares] == [([0.6], [ref.TABLE3_PSI_DEG[180.0].value])]


def test_fig8_draws_no_marker_for_a_missing_balance():
    """A point without balance (NaN, BalanceError; flagged 'planing contact' False by fig8_frame) gets no open
    'no planing' marker and no legend entry: only the fin-borne point of the frame does."""
    frame = _fig8_frame()
    frame.loc[(frame["cone_angle [deg]"] == 40.0) & (frame["x_c/L [1]"] == 0.7),
              ["delta_z* [deg]", "psi* [deg]", "planing contact"]] = [np.nan, np.nan, False]
    figure = fv.draw_fig8(frame)
    b_psi = figure.axes[3]
    open_markers = [line for line in b_psi.get_lines() if line.get_markerfacecolor() == "none"
                    and line.get_marker() == "o"]
    assert [list(line.get_xdata()) for line in open_markers] == [[0.5]]
    # and without the fin-borne point, no legend entry for it
    frame.loc[frame["cone_angle [deg]"] == 30.0, "planing contact"] = True
    (legend,) = fv.draw_fig8(frame).legends
    assert not any("no planing" in t.get_text() for t in legend.get_texts())


def test_fig9_open_loop_panel_draws_each_divergence_threshold_and_names_the_growth():
    # The report's fig9/open_loop_depth_change checks (validation.vehicle.fig9_checks) ask for max |H - H0| above a
    # threshold and a growth >= 1.5x per 100 m; until 2026-12-13 the figure showed neither. Thresholds 0.05 m and
    # 0.1 m on L = 5 m are drawn at +/-0.01 and +/-0.02 (exact); the growth is in the legend.
    open_loop = {40.0: _run(_path_frame(depth_end=10.5)), 180.0: _run(_path_frame(depth_end=9.0))}
    criteria = {40.0: (0.05, 0.96, 1.5), 180.0: (0.1, 1.42, 1.5)}
    figure = fv.draw_fig9(open_loop, _run(_path_frame(depth_end=10.001)), length=5.0, closed_loop_limit=0.01,
                          open_loop_criteria=criteria)
    lower_left = figure.axes[2]
    levels = sorted(float(y) for collection in lower_left.collections for y in
                    np.asarray(collection.get_segments())[:, 0, 1])
    assert levels == pytest.approx([-0.02, -0.01, 0.01, 0.02])
    texts = [text.get_text() for text in figure.legends[0].get_texts()]
    assert any("0.96×" in text and "≥ 1.5×" in text for text in texts)
    assert len(lower_left.get_lines()) == 2


def test_fig8_saved_figure_keeps_its_legend_clear_of_the_lower_axes(tmp_path, monkeypatch):
    """The saved Fig. 8 (``fig8_figure``, the report's PNG) reserves the band below the panels for the figure
    legend: the lower panels with their tick labels and x label end above the legend's top edge. Until
    2026-12-14 ``fig8_figure`` saved through ``_save`` with ``layout=True``, whose second ``tight_layout()``
    undid ``draw_fig8``'s ``rect`` and put the two-row legend (six cones + the two marker entries, as in the
    report) over the x labels. Reference: the figure's own geometry (display pixels), no tolerance."""
    rows = []
    for beta, delta0, psi0 in ((30.0, 0.3, 0.62), (40.0, 1.2, 0.55), (60.0, 4.8, 0.48), (120.0, -12.0, 0.40),
                               (150.0, -9.0, 0.38), (180.0, -8.0, 0.36)):
        for k, x in enumerate(np.linspace(0.5, 0.7, 5)):
            rows.append({"cone_angle [deg]": beta, "x_c/L [1]": x, "delta_z* [deg]": delta0 - k,
                         "psi* [deg]": psi0 - 0.01 * k, "planing contact": not (beta == 30.0 and k == 0)})
    frame = pd.DataFrame(rows)
    table3 = {beta: (ref.TABLE3_DELTA_Z_DEG[beta].value, ref.TABLE3_PSI_DEG[beta].value)
              for beta in (30.0, 40.0, 60.0, 120.0, 150.0, 180.0)}
    drawn = {}
    draw = fv.draw_fig8
    monkeypatch.setattr(fv, "draw_fig8", lambda *args, **kwargs: drawn.setdefault("figure", draw(*args, **kwargs)))
    fv.fig8_figure(frame, tmp_path / "fig8.png", table3, 0.6)
    figure = drawn["figure"]
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    renderer = FigureCanvasAgg(figure).get_renderer()  # the saved layout (closing detached pyplot's canvas)
    (legend,) = figure.legends
    legend_top = legend.get_window_extent(renderer).y1
    lower_axes_bottom = min(axis.get_tightbbox(renderer).y0 for axis in figure.axes[2:4])
    assert lower_axes_bottom >= legend_top, (lower_axes_bottom, legend_top)
