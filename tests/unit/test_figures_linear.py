"""Figures of the linear part (validation.figures_linear: the pole map, the control effectiveness, the pitch-rate
perturbation): what each figure draws, read off its artists.

The data are small synthetic stand-ins with the attributes the drawing reads (no linearisation or
simulation is run), so each test checks the drawing only. References: the synthetic numbers themselves
(chosen so that a figure that draws one in place of the other fails: the force root differs from the
moment root, the depth poles sit at |s| < DEPTH_MODE_LIMIT far inside the fast ones), the paper's
beta_cr = 86.85 deg (section 3, validation.paper_reference) and the tolerances of the checks in
validation.linear.run (+/- 0.05 deg on the root; 2 % / 10 % on the perturbation agreement).
Tolerance: exact for labels and point sets taken unchanged from the inputs.
"""

from __future__ import annotations

from types import SimpleNamespace

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from validation import figures_linear, linear
from validation import paper_reference as ref


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _by_gid(figure, gid):
    found = [artist for ax in figure.axes for artist in ax.get_children() if artist.get_gid() == gid]
    assert found, f"no artist with gid {gid!r}"
    return found


def _legend_texts(axis):
    legend = axis.get_legend()
    return [] if legend is None else [text.get_text() for text in legend.get_texts()]


# -- pole map ------------------------------------------------------------------------------------
#: Synthetic balances: depth modes (|s| < 20 rad/s) open loop with one Re > 0, closed loop all Re < 0;
#: fast delay-planing modes near |s| = 170 rad/s; one far-left Pade pole outside the drawn window.
_FAST = np.array([-5 + 170j, -5 - 170j, -400 + 0j])
_OPEN_DEPTH = {40.0: np.array([-1.2, 1.2]), 120.0: np.array([0.004 + 0.46j, 0.004 - 0.46j])}
_CLOSED_DEPTH = {40.0: np.array([-3.0 + 7.6j, -3.0 - 7.6j]), 120.0: np.array([-0.97 + 4.4j, -0.97 - 4.4j])}


def _analyses():
    def one(beta, law):
        trim = SimpleNamespace(transit_time=0.04, stabilizer=SimpleNamespace(law=law))
        return SimpleNamespace(open_loop_poles=np.concatenate([_FAST, _OPEN_DEPTH[beta]]),
                               closed_loop_poles=np.concatenate([_FAST, _CLOSED_DEPTH[beta]]), trim=trim)
    return {40.0: one(40.0, 17), 120.0: one(120.0, 16), 80.0: None}


def test_pole_map_zooms_on_the_depth_modes_the_section_7_checks_read():
    # reference: the checks linear/depth_mode_* read the poles with |s| < DEPTH_MODE_LIMIT (paper section 7:
    # open loop unstable, closed loop stable); the full window (Re >= -150 1/s) shrinks them to a dot
    figure = figures_linear.plot_pole_map(_analyses())
    for kind, depth in (("open", _OPEN_DEPTH), ("closed", _CLOSED_DEPTH)):
        for beta, poles in depth.items():
            (line,) = _by_gid(figure, f"depth:{kind}:{beta:g}")
            np.testing.assert_array_equal(line.get_xdata(), poles.real)
            np.testing.assert_array_equal(line.get_ydata(), poles.imag)
            ax = line.axes
            low, high = ax.get_xlim()
            assert low <= poles.real.min() and poles.real.max() <= high
            assert high - low < 20.0, "the depth panel must zoom (its Re span is under the depth-mode limit)"
            assert any(f"{beta:g} deg" in text and f"{poles.real.max():+.3f} 1/s" in text
                       for text in _legend_texts(ax)), _legend_texts(ax)
            assert "section 7" in ax.get_title()
    (rhp,) = [patch for patch in _by_gid(figure, "rhp")][:1]
    assert rhp.get_gid() == "rhp"


def test_pole_map_legends_do_not_cover_the_poles():
    # reference: the report's linear_poles.png of 2026-12-12, whose legends lay over the poles at
    # Im ~ +160..+215 rad/s; each legend must lie outside its axes' plotting area
    figure = figures_linear.plot_pole_map(_analyses())
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    for ax in figure.axes:
        legend = ax.get_legend()
        assert legend is not None
        box, area = legend.get_window_extent(renderer), ax.get_window_extent(renderer)
        assert box.x0 >= area.x1 - 1.0, f"legend of {ax.get_title()!r} overlaps its axes"


def test_pole_map_names_the_law_only_for_the_closed_loop_and_counts_the_cut_poles():
    # reference: law (17) below beta_cr, (16) above (paper section 7); the open loop has no law;
    # the synthetic -400 1/s pole lies outside the full window of each balance (2 balances, 2 loops)
    figure = figures_linear.plot_pole_map(_analyses())
    (open_line,) = _by_gid(figure, "poles:open:40")
    (closed_line,) = _by_gid(figure, "poles:closed:120")
    assert "law" not in open_line.get_label()
    assert closed_line.get_label() == "120 deg, law (16)"
    assert "(17) below beta_cr = 86.85 deg, (16) above" in closed_line.axes.get_title()
    title = figure._suptitle.get_text()
    assert "2 open- and 2 closed-loop Pade poles lie outside the window" in title
    assert f"Pade order {linear.DEFAULT_PADE_ORDER}" in title and "p_c frozen" in title


def test_pole_map_tells_the_cones_apart_shades_the_right_half_plane_and_rings_unstable_closed_loop_roots():
    # a review of the report's figures, 2026-12-13: 8 cones told apart by colour only (120 / 180 deg on top of each
    # other), the closed-loop roots in Re s > 0 not marked and the upper row not shaded, the |s| tau circle drawn as
    # an ellipse without a word; reference: the synthetic poles (one closed-loop pair at Re s = +2 1/s, added here)
    analyses = _analyses()
    analyses[120.0].closed_loop_poles = np.concatenate([analyses[120.0].closed_loop_poles, [2 + 150j, 2 - 150j]])
    figure = figures_linear.plot_pole_map(analyses)
    for kind in ("open", "closed"):
        markers = [_by_gid(figure, f"poles:{kind}:{beta:g}")[0].get_marker() for beta in (40.0, 120.0)]
        assert len(set(markers)) == 2
        assert [_by_gid(figure, f"depth:{kind}:{beta:g}")[0].get_marker() for beta in (40.0, 120.0)] == markers
    assert len(set(figures_linear.POLE_MARKERS)) == len(figures_linear.POLE_MARKERS)
    assert {patch.axes for patch in _by_gid(figure, "rhp")} == set(figure.axes)  # every panel shaded
    (ring,) = _by_gid(figure, "unstable:poles")
    np.testing.assert_array_equal(ring.get_xdata(), [2.0, 2.0])
    np.testing.assert_array_equal(sorted(ring.get_ydata()), [-150.0, 150.0])
    assert ring.axes is _by_gid(figure, "poles:closed:40")[0].axes
    (depth_ring,) = _by_gid(figure, "unstable:depth")
    assert not len(depth_ring.get_xdata())  # the synthetic closed-loop depth modes are all stable
    assert any("a circle in s" in text for text in _legend_texts(ring.axes))


# -- control effectiveness -------------------------------------------------------------------------
def test_effectiveness_draws_each_root_in_its_own_panel_with_the_check_band():
    # reference: the checks linear/effectiveness_root/{moment,force} compare two different roots with
    # beta_cr = 86.85 deg (paper section 3) at +/- 0.05 deg; before, the force panel showed the moment's root
    grid = np.arange(30.0, 180.0 + 1e-9, 0.5)
    moment, force = 1e3 * (86.8 - grid), 1e3 * (86.9 - grid)
    roots = (86.8, 86.9)
    figure = figures_linear.plot_effectiveness(grid, moment, force, roots)
    for name, root, label in (("moment", 86.8, "dM_z"), ("force", 86.9, "dF_y")):
        (line,) = _by_gid(figure, f"root:{name}")
        assert line.get_xdata()[0] == root
        assert label in line.get_label() and f"{root:.3f} deg" in line.get_label()
        assert line.axes.get_ylabel().startswith(label)
        low, high = line.axes.get_xlim()
        assert low < ref.CRITICAL_CONE_ANGLE_DEG.value < high and high - low <= 2.0 + 1e-12
    bands = _by_gid(figure, "tolerance")
    assert len(bands) == 2
    for band in bands:
        xs = band.get_xy()[:, 0] if not hasattr(band, "get_width") else [band.get_x(), band.get_x() + band.get_width()]
        assert min(xs) == pytest.approx(86.80, abs=1e-12) and max(xs) == pytest.approx(86.90, abs=1e-12)
    assert all(line.get_xdata()[0] == ref.CRITICAL_CONE_ANGLE_DEG.value for line in _by_gid(figure, "critical"))
    assert "40 deg balance" in figure._suptitle.get_text()


def test_effectiveness_legends_cover_no_curve():
    # a review of the report's figures, 2026-12-13: the zoom panel's legend covered the curve at 86.0-86.4 deg;
    # reference: a synthetic decaying curve through beta_cr (the shape of the report's), every point of the drawn
    # polyline outside the legend's box, in each panel
    grid = np.arange(30.0, 180.0 + 1e-9, 0.5)
    moment = 1e3 * (560.0 * np.exp(-(grid - 30.0) / 14.0) - 65.0)
    moment -= np.interp(86.85, grid, moment)
    figure = figures_linear.plot_effectiveness(grid, moment, moment / 3.0, (86.85, 86.85))
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    for ax in figure.axes:
        legend = ax.get_legend()
        if legend is None:
            continue
        box = legend.get_window_extent(renderer)
        (curve,) = [line for line in ax.get_lines() if line.get_label() == "computed on the grid"]
        x = np.linspace(*ax.get_xlim(), 2000)  # the drawn polyline, densely (not only its grid points)
        points = ax.transData.transform(np.column_stack([x, np.interp(x, curve.get_xdata(), curve.get_ydata())]))
        inside = (points[:, 0] >= box.x0) & (points[:, 0] <= box.x1) & (points[:, 1] >= box.y0) & (points[:, 1] <= box.y1)
        assert not inside.any(), f"the legend of {ax.get_title()!r} covers the curve"
    legends = [ax.get_legend() for ax in figure.axes]
    assert sum(legend is not None for legend in legends) == 2  # one per row
    assert all(any("check tolerance" in t.get_text() for t in legend.get_texts()) for legend in legends if legend)


# -- pitch-rate perturbation -----------------------------------------------------------------------
def test_perturbation_names_the_loop_the_cavity_and_the_agreement_against_its_tolerance():
    # reference: the checks linear/nonlinear_agreement/{height,pitch}/40 (tolerances 2 % and 10 %, runs and
    # model with p_c frozen, linear model of Pade order DEFAULT_PADE_ORDER, delta_z held = open loop)
    time = np.linspace(0.0, 0.1, 11)
    frame = pd.DataFrame({"time [s]": time, "nonlinear height [m]": time, "linear height [m]": time,
                          "nonlinear pitch [rad]": time, "linear pitch [rad]": time})
    figure = figures_linear.plot_perturbation(frame, {"height": (0.003, 0.02), "pitch": (0.0217, 0.10)})
    (height,) = _by_gid(figure, "agreement:height")
    (pitch,) = _by_gid(figure, "agreement:pitch")
    assert "0.30 %" in height.get_text() and "tolerance 2 %" in height.get_text()
    assert "2.17 %" in pitch.get_text() and "tolerance 10 %" in pitch.get_text()
    labels = _legend_texts(figure.axes[0])
    assert any("p_c frozen" in text and "nonlinear" in text for text in labels)
    assert any(f"Pade order {linear.DEFAULT_PADE_ORDER}" in text for text in labels)
    assert "open loop" in figure._suptitle.get_text()


# -- rig -------------------------------------------------------------------------------------------
def test_rig_bode_names_the_cavity_pressure_treatment():
    # reference: RigAnalysis.pitch_transfer of the report's rig points is the p_c-frozen model
    # (cached_rig_analysis, gas = "frozen"); the pole panel named it, the Bode panel did not
    trim = SimpleNamespace(contact="upper")
    result = SimpleNamespace(roots=np.array([-1.6 + 10.2j, -1.6 - 10.2j]), trim=trim,
                             pitch_transfer=lambda s: 1.0 / (s * s + 3.2 * s + 106.0))
    figure = figures_linear.plot_rig({(8.5, 40.0): result}, 4.6)
    assert "p_c frozen" in figure.axes[1].get_title()
    assert "p_c frozen" in figure.axes[0].get_title()



def test_rig_poles_show_the_gas_equilibrium_and_the_tolerance_band():
    # a review of 2026-12-13: the trim-stability checks (gas in equilibrium) had no poles in the figure and the
    # frequency checks' band (rig.FREQUENCY_TOLERANCE, 9.2 %) was not drawn; reference: the values passed in, exact
    from validation.rig import FREQUENCY_TOLERANCE

    trim = SimpleNamespace(contact="lower")
    frozen = SimpleNamespace(roots=np.array([-1.6 + 20.0j, -1.6 - 20.0j]), trim=trim,
                             pitch_transfer=lambda s: 1.0 / (s * s + 3.2 * s + 400.0))
    gas = SimpleNamespace(roots=np.array([1.3 + 16.0j, 1.3 - 16.0j]), trim=trim)
    figure = figures_linear.plot_rig({(8.5, 40.0): frozen}, 4.6, {(8.5, 40.0): gas}, FREQUENCY_TOLERANCE)
    lines = [line for line in figure.axes[0].get_lines() if len(line.get_xdata()) == 2]
    assert any(np.allclose(line.get_xdata(), gas.roots.real) and np.allclose(line.get_ydata(),
                                                                              gas.roots.imag / (2 * np.pi))
               for line in lines)
    def vertical_extent(patch):  # axhspan: a Rectangle (matplotlib >= 3.9) or a Polygon
        if hasattr(patch, "get_height"):
            return [patch.get_y(), patch.get_y() + patch.get_height()]
        return sorted({round(y, 9) for y in np.asarray(patch.get_xy())[:, 1]})

    bands = [patch for patch in figure.axes[0].patches
             if np.allclose(vertical_extent(patch), [4.6 * (1 - FREQUENCY_TOLERANCE), 4.6 * (1 + FREQUENCY_TOLERANCE)])]
    assert len(bands) == 1
    assert any("gas in equilibrium" in text for text in _legend_texts(figure.axes[0]))

def test_body_wetting_draws_each_profile_in_its_own_panel_with_the_frustum_shaded():
    # Reference: the synthetic clearances themselves (mm on the axis, m in the data) and the frustum
    # 0 .. cylinder start / L shaded (validation.body_wetting: the transom law's domain).
    from validation.body_wetting import WETTING_COLUMNS

    x = np.linspace(0.01, 1.0, 100)
    profiles = {"vehicle/40": (x, 0.01 - 0.0103 * x), "rig/8.5/40": (x, 0.005 - 0.05 * x)}
    rows = []
    for point, kind, speed, contact in (("vehicle/40", "vehicle", 120.0, "lower"), ("rig/8.5/40", "rig", 8.5, "upper")):
        row = dict.fromkeys(WETTING_COLUMNS, 0.0)
        row.update({"point": point, "kind": kind, "speed [m/s]": speed, "beta_n [deg]": 40.0, "contact": contact,
                    "psi* [deg]": -6.9, "cylinder start [m]": 0.3, "length [m]": 1.0})
        rows.append(row)
    figure = figures_linear.plot_body_wetting(profiles, pd.DataFrame(rows))
    vehicle_axis, rig_axis = figure.axes
    for axis, point in ((vehicle_axis, "vehicle/40"), (rig_axis, "rig/8.5/40")):
        (line,) = [l for l in axis.get_lines() if len(l.get_xdata()) == x.size]
        np.testing.assert_allclose(line.get_ydata(), 1e3 * profiles[point][1])
        (span,) = axis.patches
        assert span.get_x() == 0.0 and span.get_width() == pytest.approx(0.3)
    assert any("upper wall" in text for text in _legend_texts(rig_axis))
