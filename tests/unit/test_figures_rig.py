"""Figures of the rig part (validation.figures_rig): what each figure draws, read off its artists.

The data are small synthetic run frames and map rows with the columns of the real ones (no simulation is
run), so each test checks the drawing only: what is labelled simulated, which reference of [P] section 10
(4.6 Hz, its 9.2 % tolerance) or section 2 (sigma 0.03-0.04) is drawn, and what the captions say.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from validation import figures_rig as fr
from validation import regimes as rg
from validation import rig
from validation.tank_data import load_tank_test

RICOCHET_FREQUENCY = 4.6  # Hz, paper section 10
TOLERANCE = 0.092  # 0.02 s x 4.6 Hz: one 50 frame/s video frame per cycle (validation.rig.FREQUENCY_TOLERANCE)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _frame(pitch_deg, contact, duration=1.0):
    """A run frame sampled at the rig's 0.01 s: ``pitch_deg(t)`` [deg], ``contact(t)`` (FMU codes)."""
    t = np.arange(0.0, duration + 1e-9, 0.01)
    frame = pd.DataFrame({name: np.zeros(t.size) for name in rig.FRAME_COLUMNS})
    frame["time_s"], frame["pitch_deg"], frame["wall_contact"] = t, pitch_deg(t), contact(t)
    frame["cavitation_number"] = 0.02
    frame.attrs["stop_reason"] = ""
    return frame


def _sine(frequency):
    return _frame(lambda t: 2.0 * np.sin(2 * np.pi * frequency * t), lambda t: np.where(np.sin(
        2 * np.pi * frequency * t) > 0, 2, 1))


def _row(pitch, regime, **extra):
    row = dict.fromkeys(rig.RIG_MAP_COLUMNS, math.nan)
    row.update(start_pitch_deg=pitch, towing_speed_m_s=8.5, cone_angle_deg=40.0, rotary_angle_deg=0.0,
               regime=regime, reason="synthetic", error="", lower_fraction=0.0, upper_fraction=0.0,
               wall_alternations=0, pitch_range_deg=0.0, start_data=rig.GRID_START)
    row.update(extra)
    return row


def _map(ricochet=False):
    """A grid of three starts: upper-wall planing, an oscillating undetermined case and (optionally) a ricochet."""
    rows = [_row(-4.0, rg.UPPER_WALL_PLANING, upper_fraction=0.9, pitch_range_deg=0.5),
            _row(2.0, rg.UNDETERMINED, wall_alternations=2, pitch_range_deg=4.0)]
    if ricochet:
        rows.append(_row(4.0, rg.RICOCHET, wall_alternations=6, pitch_range_deg=4.0, frequency_Hz=4.5))
    table = pd.DataFrame(rows, columns=rig.RIG_MAP_COLUMNS)
    frames = {rig.row_key(row): _sine(4.5) for _, row in table.iterrows()}
    return table, frames


def _legend_texts(axis):
    legend = axis.get_legend()
    return [] if legend is None else [text.get_text() for text in legend.get_texts()]


def _span_limits(patch):
    """(low, high) along x of an axvspan patch, or along y of an axhspan one (Rectangle or, before matplotlib
    3.9, Polygon): the longer data extent is the axis the span runs across the whole of."""
    if hasattr(patch, "get_width"):
        return patch.get_x(), patch.get_x() + patch.get_width(), patch.get_y(), patch.get_y() + patch.get_height()
    xy = patch.get_xy()
    return min(xy[:, 0]), max(xy[:, 0]), min(xy[:, 1]), max(xy[:, 1])


# -- rig_spectrum --------------------------------------------------------------------------------
def _spectrum(estimate=None, title="t"):
    frame = _sine(4.5)
    return fr.spectrum_figure(frame, rig.SETTLE_TIME, RICOCHET_FREQUENCY, TOLERANCE, title, estimate)


def test_spectrum_draws_the_paper_frequency_its_tolerance_and_labels_the_curve_simulated():
    axis = _spectrum().axes[0]
    texts = _legend_texts(axis)
    assert any(text.startswith("simulated pitch") for text in texts)
    assert "paper 4.6 Hz (section 10)" in texts
    assert "tolerance +/-9.2%" in texts  # not rounded to 9 %: the check's tolerance is 9.2 %
    limits = [_span_limits(patch)[:2] for patch in axis.patches]
    assert any(low == pytest.approx(4.6 * (1 - TOLERANCE)) and high == pytest.approx(4.6 * (1 + TOLERANCE))
               for low, high in limits)


def test_spectrum_shades_the_band_the_estimate_does_not_search():
    axis = _spectrum().axes[0]
    window = 0.51  # 51 samples of 0.01 s in t >= 0.5 s
    limits = [_span_limits(patch)[:2] for patch in axis.patches]
    assert any(low == pytest.approx(0.0) and high == pytest.approx(1.5 / window) for low, high in limits)
    assert any("not searched" in text for text in _legend_texts(axis))


def test_spectrum_marks_the_checked_estimate_only_when_given():
    with_estimate = _spectrum(estimate=4.47).axes[0]
    marked = [line for line in with_estimate.get_lines() if "checked" in line.get_label()]
    assert len(marked) == 1 and marked[0].get_xdata()[0] == pytest.approx(4.47)
    without = _spectrum().axes[0]
    assert not [line for line in without.get_lines() if "checked" in line.get_label()]


def test_spectrum_title_is_wrapped_to_fit_the_figure():
    long = "NO ricochet found: pitch spectrum of the closest case " * 4
    title = _spectrum(title=long).axes[0].get_title()
    assert "\n" in title and max(len(line) for line in title.splitlines()) <= fr.TITLE_WIDTH


def test_spectrum_figure_and_caption_name_the_run_and_what_the_check_reads(tmp_path):
    tank = load_tank_test()
    table, frames = _map()
    records = {r.name: r for r in fr.write_figures(tmp_path, table, frames, None, tank)}
    caption = records["spectrum"].caption
    assert "psi0 2 deg, V 8.5 m/s, beta_n 40 deg, delta_z +0 deg" in caption  # the closest case, named
    assert "no check reads this spectrum" in caption and "ASSUMED" in caption
    assert records["spectrum"].tolerance.startswith("+/-9.2%")
    table, frames = _map(ricochet=True)
    key = rig.row_key(table.iloc[2])
    records = {r.name: r for r in fr.write_figures(tmp_path, table, frames, key, tank)}
    assert "Ricochet run (psi0 4 deg" in records["spectrum"].caption
    assert "reads the spectral peak" in records["spectrum"].caption


# -- rig_time_series and rig_regime_map captions ------------------------------------------------
def test_time_series_says_simulated_on_an_assumed_rig(tmp_path):
    table, frames = _map()
    figure = fr.time_series_figure(table, frames, rig.SETTLE_TIME)
    title = figure._suptitle.get_text()
    assert title.startswith("Simulated") and "ASSUMED" in title and "prints no time series" in title.replace("\n", " ")
    width = fr.SUPTITLE_CHARACTERS_PER_INCH * figure.get_figwidth()  # wrapped: not cut at the figure's edges
    assert "\n" in title and max(len(line) for line in title.splitlines()) <= width
    records = {r.name: r for r in fr.write_figures(tmp_path, table, frames, None, load_tank_test())}
    caption = records["time_series"].caption
    assert "not evidence" in caption and "NOT FOUND" in caption and "ASSUMED rig" in caption


def test_regime_map_caption_says_how_stopped_runs_are_drawn_and_that_the_adapters_are_assumed(tmp_path):
    table, frames = _map()
    records = {r.name: r for r in fr.write_figures(tmp_path, table, frames, None, load_tank_test())}
    caption = records["regime_map"].caption
    assert "open squares" in caption and "rig ASSUMED" in caption and "'no case'" in caption


# -- rig_pulsation -------------------------------------------------------------------------------
def test_pulsation_names_the_trim_the_shipped_model_and_draws_the_tank_sigma():
    case = rig.MapCase(-1.314, 8.5, 40.0, 7.5, "lower-wall trim +0.1 deg", -1.414)
    frames = {"gas balance": _sine(4.5), "p_c held": _sine(3.0), "sigma held": _sine(2.0)}
    figure = fr.pulsation_figure(case, frames, rig.SETTLE_TIME, (0.03, 0.04))
    top, bottom = figure.axes
    assert "psi* (the model's trim) -1.414 deg" in top.get_title()
    assert "Simulated" in top.get_title() and "ASSUMED" in top.get_title()
    (legend,) = figure.legends  # one legend for both panels (a review of the report's figures, 2026-12-13)
    texts = [text.get_text() for text in legend.get_texts()]
    assert texts[0] == "gas balance (shipped model)"
    assert "p_c held (diagnostic)" in texts
    (band,) = bottom.patches
    assert _span_limits(band)[2:] == pytest.approx((0.03, 0.04))
    assert any("[P] section 2" in text for text in texts)
    assert bottom.get_ylabel().endswith("[1]")


def test_pulsation_tells_coinciding_treatments_apart_and_has_one_legend_below_the_curves():
    # a review of the report's figures, 2026-12-13: 'p_c held' and 'sigma held' coincided in the sigma panel (same
    # style), the legend was repeated in each panel over the curves, the dotted window start had no entry;
    # reference: identical synthetic sigma series for the three treatments, the settle time 0.5 s
    case = rig.MapCase(-1.314, 8.5, 40.0, 7.5, "lower-wall trim +0.1 deg", -1.414)
    frames = {"gas balance": _sine(4.5), "p_c held": _sine(3.0), "sigma held": _sine(2.0)}
    figure = fr.pulsation_figure(case, frames, rig.SETTLE_TIME, (0.03, 0.04))
    top, bottom = figure.axes
    curves = [line for line in bottom.get_lines() if len(line.get_xdata()) > 2]
    assert len(curves) == 3 and len({line.get_linestyle() for line in curves}) == 3
    assert len({line.get_color() for line in curves}) == 3
    assert top.get_legend() is None and bottom.get_legend() is None
    (legend,) = figure.legends
    texts = [text.get_text() for text in legend.get_texts()]
    assert len(texts) == len(set(texts)) == 6
    assert f"start of the classified window ({rig.SETTLE_TIME:g} s)" in texts
    assert any("starting offset" in text for text in texts)
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    assert legend.get_window_extent(renderer).y1 <= bottom.get_window_extent(renderer).y0


# -- rig_mass_balance ----------------------------------------------------------------------------
def test_mass_balance_lines_of_equal_counts_do_not_hide_one_another():
    rows = pd.DataFrame({"mass_centre_offset_m": [0.0, 0.0, 0.0, 0.1, 0.1, 0.1],
                         "rotary_angle_deg": [-7.5, 0.0, 7.5, -7.5, 0.0, 7.5],
                         "regime": [rg.UNDETERMINED] * 6})  # every adapter: 0 and 0 of each regime
    figure = fr.mass_balance_figure(rows)
    for axis in figure.axes:
        lines = axis.get_lines()
        assert len(lines) == 3
        firsts = [float(line.get_xdata()[0]) for line in lines]
        assert len(set(firsts)) == 3  # drawn side by side, not on top of each other
        assert max(firsts) - min(firsts) < 0.5  # ... within the category of the offset they stand for
        assert len({line.get_marker() for line in lines}) == 3
        assert all(line.get_linestyle() == "None" for line in lines)  # not joined across offsets (review 2026-12-13)
        # the offsets as evenly spaced categories labelled with their values [m]
        assert list(axis.get_xticks()) == [0, 1] and [t.get_text() for t in axis.get_xticklabels()] == ["0", "0.1"]
    assert "(simulated)" in figure.axes[0].get_title()
    assert len(_legend_texts(figure.axes[1])) == 3


# -- rig_long_runs -------------------------------------------------------------------------------
def _long_rows():
    return pd.DataFrame([dict(gas="p_c held", start_pitch_deg=2.0, towing_speed_m_s=10.0, cone_angle_deg=40.0,
                              rotary_angle_deg=0.0, regime=rg.RICOCHET, frequency_Hz=2.138,
                              frequency_crossings_Hz=2.103),
                         dict(gas="p_c held", start_pitch_deg=4.0, towing_speed_m_s=10.0, cone_angle_deg=40.0,
                              rotary_angle_deg=0.0, regime=rg.UNDETERMINED, frequency_Hz=math.nan,
                              frequency_crossings_Hz=math.nan)])


def test_long_runs_write_the_simulated_frequency_and_draw_one_paper_period():
    rows = _long_rows()
    frequencies = fr.long_run_frequencies(rows)
    key = ("p_c held", (2.0, 10.0, 40.0, 0.0))
    assert list(frequencies) == [key]
    figure = fr.long_run_figure({key: _frame(lambda t: 3 * np.sin(2 * np.pi * 2.1 * t), lambda t: 0 * t, 2.0)},
                                rig.SETTLE_TIME, frequencies, RICOCHET_FREQUENCY)
    top = figure.axes[0]
    assert "simulated f = 2.14 / 2.10 Hz" in top.get_title() and "-54 % against 4.6 Hz" in top.get_title()
    (bar,) = [line for line in top.get_lines() if "period at 4.6 Hz" in line.get_label()]
    start, end = bar.get_xdata()
    assert end - start == pytest.approx(1.0 / RICOCHET_FREQUENCY) and start == pytest.approx(rig.SETTLE_TIME)
    assert bar.get_ydata()[0] < top.get_ylim()[1]  # the bar is inside the panel
    assert "one period at 4.6 Hz (paper section 10)" in [text.get_text() for text in top.texts]
    assert figure._suptitle.get_text().startswith("Simulated 2 s runs")
    assert "ASSUMED" in figure._suptitle.get_text()


def test_long_runs_caption_says_whether_the_map_has_a_ricochet(tmp_path):
    tank = load_tank_test()
    ricochets = {("p_c held", (2.0, 10.0, 40.0, 0.0)): _sine(2.1)}
    for with_ricochet, expected in ((False, "where none is"), (True, "which has ricochets of its own")):
        table, frames = _map(ricochet=with_ricochet)
        records = {r.name: r for r in fr.write_figures(tmp_path, table, frames, None, tank,
                                                       long_ricochets=ricochets, long_rows=_long_rows())}
        assert expected in records["long_runs"].caption


def test_the_tank_sigma_figure_draws_each_cavitator_against_the_printed_range(tmp_path):
    # Reference: [P] section 2, sigma ~ 0.03-0.04 (tank_test.toml), drawn as the shaded band; one marker per cavitator
    # row at its mid-point value with its bar from the lowest to the highest value; the calibration point marked
    # (synthetic rows, no simulation); write_figures registers it with its caption and a PNG
    from validation.tank_sigma import TankSigma

    rows = [TankSigma("cone40", 40.0, 0.018, 0.016, 0.020, 9.03, (8.05, 10.0), (0.0064, 0.0072)),
            TankSigma("disk", 180.0, 0.035, 0.032, 0.039, 9.03, (8.05, 10.0), (0.0064, 0.0072))]
    figure = fr.tank_sigma_figure(rows, (0.03, 0.04), "disk")
    axis = figure.axes[0]
    band = [patch for patch in axis.patches if "0.03-0.04" in str(patch.get_label())]
    assert len(band) == 1
    markers = [line for line in axis.lines if line.get_marker() in ("o", "s", "X")]  # not the bars' caps
    # the 40 deg cone's 0.018 lies outside 0.03-0.04 (its check fails): a cross (a review of 2026-12-13)
    assert [(float(line.get_ydata()[0]), line.get_marker()) for line in markers] == [(0.018, "X"), (0.035, "s")]
    bars = [segments for collection in axis.collections for segments in collection.get_segments()]
    assert sorted((float(seg[0][1]), float(seg[1][1])) for seg in bars) == [(0.016, 0.020), (0.032, 0.039)]
    assert [tick.get_text() for tick in axis.get_xticklabels()] == ["40 deg cone", "disk *"]
    table, frames = _map()
    records = {r.name: r for r in fr.write_figures(tmp_path, table, frames, None, load_tank_test(), sigma_rows=rows)}
    assert "calibration point of the leakage constant (disk)" in records["tank_sigma"].caption
    assert "tank_sigma" not in {r.name for r in fr.write_figures(tmp_path, table, frames, None, load_tank_test())}


def test_the_tank_sigma_figure_flags_the_points_outside_the_range_and_explains_every_marker():
    # a review of the report's figures, 2026-12-13: the failing 40 and 60 deg points looked like the passing 120 deg
    # one and the orange calibration square had no legend entry; reference: the checks' criterion
    # |sigma - 0.035| <= 0.005 (validation.tank_sigma.tank_sigma_checks) on synthetic rows, the 120 deg one inside
    from validation.tank_sigma import TankSigma

    rows = [TankSigma(name, cone, mid, mid - 0.002, mid + 0.002, 9.03, (8.05, 10.0), (0.0064, 0.0072))
            for name, cone, mid in (("cone40", 40.0, 0.018), ("cone60", 60.0, 0.0228), ("cone120", 120.0, 0.0312),
                                    ("disk", 180.0, 0.035))]
    axis = fr.tank_sigma_figure(rows, (0.03, 0.04), "disk").axes[0]
    markers = {float(line.get_ydata()[0]): (line.get_marker(), line.get_color()) for line in axis.lines
               if line.get_marker() in ("o", "s", "X")}
    assert markers[0.018] == markers[0.0228] == ("X", "C3")
    assert markers[0.0312] == ("o", "C0") and markers[0.035] == ("s", "C1")
    assert [t.get_text() for t in axis.texts] == ["0.0180 outside", "0.0228 outside", "0.0312", "0.0350"]
    legend = axis.get_legend()
    entries = {text.get_text(): handle for text, handle in zip(legend.get_texts(), legend.legend_handles)}
    assert entries["outside the printed range: not reproduced"].get_marker() == "X"
    assert entries["calibration point of the leakage constant (disk *)"].get_marker() == "s"
    assert entries["predicted, inside the printed range"].get_marker() == "o"
    assert [tick.get_text() for tick in axis.get_xticklabels()] == ["40 deg cone", "60 deg cone", "120 deg cone",
                                                                    "disk *"]


def test_the_free_surface_figure_draws_each_cavitator_against_the_surface(tmp_path):
    # Reference: [P] section 2, the cavitator H = 150 mm below the free surface; synthetic rows (no simulation): one
    # panel per cavitator with the surface line at 0, the rig model's grey box at -H, each treatment's two walls and
    # a marker where the upper wall first reaches the surface; write_figures registers it only with the rows and a rig
    from validation.tank_data import load_rig_assumptions
    from validation.tank_surface import CavityProfile, SurfaceClearance

    distance = np.linspace(0.05, 2.0, 40)
    profile = CavityProfile(distance, -0.15 + 0.1 * distance, np.full(40, 0.08))
    rows = [SurfaceClearance("cone40", 40.0, 0, 9.03, 0.018, 2.0, 0.13, 0.7, 1.2, profile),
            SurfaceClearance("cone40", 40.0, 3, 9.03, 0.036, 2.0, 0.13, math.nan, 1.2, profile),
            SurfaceClearance("disk", 180.0, 0, 9.03, 0.035, 2.0, 0.13, 0.7, 1.2, profile)]
    figure = fr.tank_free_surface_figure(rows, 0.15, 1.2, 0.1)
    assert len(figure.axes) == 2
    first = figure.axes[0]
    assert first.get_ylabel().startswith("40 deg cone") and figure.axes[1].get_ylabel().startswith("disk")
    (box,) = [patch for patch in first.patches if "rig model" in str(patch.get_label())]
    assert box.get_y() == pytest.approx(-200.0) and box.get_height() == pytest.approx(100.0)
    assert box.get_width() == pytest.approx(1.2)
    walls = [line for line in first.lines if line.get_linestyle() in ("-", "--") and len(line.get_xdata()) == 40]
    assert len(walls) == 4  # two walls of each treatment
    breaches = [line for line in first.lines if line.get_marker() == "v" and len(line.get_xdata())]
    assert len(breaches) == 1 and float(breaches[0].get_xdata()[0]) == pytest.approx(0.7)
    # the entries common to the panels once, in the figure's legend; each panel's legend holds only its own curves
    (legend,) = figure.legends
    common = [t.get_text() for t in legend.get_texts()]
    assert common == ["above the free surface", "free surface", "rig model, 1.2 m (ASSUMED)",
                      "where the upper wall reaches the surface"]
    assert [t.get_text() for t in first.get_legend().get_texts()] == ["gas balance: sigma 0.0180",
                                                                      "vented, p_c = p_atm: sigma 0.0360"]
    table, frames = _map()
    tank = load_tank_test()
    names = {r.name for r in fr.write_figures(tmp_path, table, frames, None, tank, surface_rows=rows,
                                              rig=load_rig_assumptions())}
    assert "tank_free_surface" in names
    assert "tank_free_surface" not in {r.name for r in fr.write_figures(tmp_path, table, frames, None, tank)}
