"""Figures of the tables part (validation.figures_tables): what each figure draws, read off its artists.

The curves are the model's own functions (cheap: no simulation); the tests check the drawing only:
which quantity is on which panel, the labels, which reference is drawn where and as what, the bands.
References: paper Tables 1-2 and sections 3-5 (validation.paper_reference).
"""

from __future__ import annotations

import json
import math

import matplotlib.pyplot as plt
import numpy as np
import pytest

from supercav_fmu import cavitator as cav
from supercav_fmu import cavity_steady
from validation import figures_tables as ft
from validation import paper_reference as ref
from validation.tables import PAPER_CASE, TOLERANCES

ANGLES = np.array(ref.TABLE_CONE_ANGLES_DEG)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _legend_texts(axis):
    legend = axis.get_legend()
    return [] if legend is None else [text.get_text() for text in legend.get_texts()]


def _line(axis, label_start):
    (line,) = [line for line in axis.get_lines() if line.get_label().startswith(label_start)]
    return line


def _span_limits(patch, along="y"):
    """(low, high) in data units of an axhspan/axvspan patch (Rectangle from matplotlib 3.9, Polygon before)."""
    if hasattr(patch, "get_xy") and not hasattr(patch, "get_height"):
        values = patch.get_xy()[:, 1 if along == "y" else 0]
        return float(min(values)), float(max(values))
    start, size = (patch.get_y(), patch.get_height()) if along == "y" else (patch.get_x(), patch.get_width())
    return float(start), float(start + size)


# -- Table 1 -------------------------------------------------------------------------------------
def test_table1_draws_gamma_with_the_table1_row():
    gamma_axis = ft.draw_table1().axes[0]
    assert gamma_axis.get_ylabel().startswith("gamma")
    paper = _line(gamma_axis, "paper, Table 1")
    assert list(paper.get_xdata()) == list(ANGLES)
    assert list(paper.get_ydata()) == [ref.TABLE1_GAMMA[beta].value for beta in ANGLES]


def test_table1_disk_lift_slope_has_its_sign_and_is_not_joined_to_the_cone_curve():
    c_y0_axis = ft.draw_table1().axes[2]
    assert c_y0_axis.get_ylabel() == "c_y0^delta [1/rad]"
    cones = _line(c_y0_axis, "model, eq. (2)")
    assert max(cones.get_xdata()) < 180.0 and "sign" in cones.get_label()
    disk = _line(c_y0_axis, "model disk")
    assert "-0.783" in disk.get_label()
    assert list(disk.get_xdata()) == [180.0] and list(disk.get_ydata()) == [cav.DISK_LIFT_SLOPE_ZERO_SIGMA]


def test_table1_mu_panel_draws_the_section4_gains_and_the_model_crossover():
    mu_axis = ft.draw_table1().axes[3]
    gains = _line(mu_axis, "paper, section 4")
    assert list(gains.get_xdata()) == [60.0, 40.0]
    assert list(gains.get_ydata()) == pytest.approx([0.946 * 1.415, 0.946 * 4.4])
    crossover = _line(mu_axis, "model crossover")
    assert crossover.get_xdata()[0] == pytest.approx(math.degrees(cav.efficiency_crossover_angle()))
    assert not mu_axis.patches  # no band: the section 4 tolerances are in the caption, not drawn


# -- Table 2 -------------------------------------------------------------------------------------
def test_table2_cone_drag_curve_stops_before_the_disk_which_is_drawn_apart():
    drag_axis, deviation_axis = ft.draw_table2().axes[1:]
    cones = _line(drag_axis, "model F_nx of the cones")
    assert max(cones.get_xdata()) < 180.0
    disk = _line(drag_axis, "model F_nx of the disk")
    assert list(disk.get_xdata()) == [180.0]
    assert disk.get_ydata()[0] == pytest.approx(ft.table2_curves(PAPER_CASE, [180.0])["F_nx_kN"][0])
    deviation = _line(deviation_axis, "model / Table 2")
    assert deviation.get_linestyle() == "None"  # points at the table's angles, not a curve through the disk


def test_table2_deviation_band_is_the_checked_tolerance():
    deviation_axis = ft.draw_table2().axes[2]
    (band,) = deviation_axis.patches
    tolerance, kind = TOLERANCES["table2/F_nx"]
    assert kind == "relative" and _span_limits(band) == pytest.approx((-100 * tolerance, 100 * tolerance))
    assert any("checked" in text for text in _legend_texts(deviation_axis))


# -- cavity shape --------------------------------------------------------------------------------
def test_cavity_shape_profiles_end_at_their_closure_and_the_paper_length_has_the_checked_band():
    whole, front = ft.draw_cavity_shape().axes
    disk = _line(whole, "model disk")
    closure = cavity_steady.closure_length(PAPER_CASE.equivalent_disk_diameter, math.pi, PAPER_CASE.sigma)
    assert disk.get_xdata()[-1] == pytest.approx(closure) and disk.get_ydata()[-1] == pytest.approx(0.0, abs=1e-9)
    (band,) = whole.patches
    tolerance, _ = TOLERANCES["text/cavity_length"]
    assert _span_limits(band, along="x") == pytest.approx((6.565 * (1 - tolerance), 6.565 * (1 + tolerance)))
    assert "[m]" in whole.get_xlabel() and "[m]" in whole.get_ylabel() and "[mm]" in front.get_ylabel()
    assert not front.patches


def test_cavity_shape_zooms_on_the_checked_closure_and_labels_the_paper_length():
    # a review of the report's figures, 2026-12-13: the check's band (6.565 m +/- 0.5 %) was a hairline at the scale of
    # the cavity and the solid line of the paper's L_c had no legend entry; reference: paper section 5, L_c = 6.565 m,
    # the tolerance of text/cavity_length, the disk's closure of the model (inside the band)
    whole = ft.draw_cavity_shape().axes[0]
    (inset,) = whole.child_axes
    assert inset.get_gid() == "closure inset"
    tolerance, _ = TOLERANCES["text/cavity_length"]
    band = (6.565 * (1 - tolerance), 6.565 * (1 + tolerance))
    (zoomed,) = inset.patches
    assert _span_limits(zoomed, along="x") == pytest.approx(band)
    low, high = inset.get_xlim()
    closure = cavity_steady.closure_length(PAPER_CASE.equivalent_disk_diameter, math.pi, PAPER_CASE.sigma)
    assert low < band[0] and band[1] < high and low < closure < high
    assert (band[1] - band[0]) / (high - low) > 0.2  # the band is no hairline in the inset
    assert any(line.get_xdata()[0] == 6.565 for line in inset.get_lines())
    (paper,) = [line for line in whole.get_lines() if line.get_gid() == "paper length"]
    assert paper.get_xdata()[0] == 6.565 and "paper L_c = 6.565 m" in paper.get_label()
    assert any("paper L_c = 6.565 m" in text for text in _legend_texts(whole))


def test_cavity_shape_frontal_panel_starts_at_the_base_radius_of_each_cone():
    front = ft.draw_cavity_shape().axes[1]
    for beta in ft.CAVITY_CONE_ANGLES_DEG:
        name = "disk" if beta == 180.0 else f"{beta:g} deg"
        line = _line(front, f"model {name}")
        base = cav.base_diameter_for_equivalent_disk(PAPER_CASE.equivalent_disk_diameter, math.radians(beta))
        assert line.get_ydata()[0] == pytest.approx(0.5e3 * base)


# -- Fig. 4 relations ----------------------------------------------------------------------------
def test_fig4_relations_lift_slopes_have_the_sign_of_eq2_and_nothing_is_compared():
    cone_axis, disk_axis = ft.draw_fig4_relations().axes
    for axis, sign in ((cone_axis, 1.0), (disk_axis, -1.0)):
        c_y = _line(axis, "model c_y")
        assert np.sign(c_y.get_ydata()[-1]) == sign and max(c_y.get_xdata()) == 20.0
        assert not axis.patches and not any(text.startswith("paper") for text in _legend_texts(axis))
    assert "disk" in disk_axis.get_title() and "0.05" in disk_axis.get_title()


# -- registration --------------------------------------------------------------------------------
def test_write_figures_registers_each_figure_with_what_it_compares(tmp_path):
    records = {record.name: record for record in ft.write_figures(tmp_path)}
    assert set(records) == {"table1_coefficients", "table2_diameter_drag", "cavity_shape", "fig4_relations"}
    assert "gamma" in records["table1_coefficients"].compared_with
    assert "table1/gamma" in records["table1_coefficients"].tolerance
    assert records["fig4_relations"].compared_with == "" and records["fig4_relations"].tolerance == ""
    assert "text/cavity_length" in records["cavity_shape"].tolerance
    manifest = json.loads((tmp_path / "figures" / "manifest.json").read_text())
    assert len(manifest["figures"]) == 4
