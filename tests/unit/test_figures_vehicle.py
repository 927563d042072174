"""Figures of the vehicle part (validation.figures_vehicle): what each figure draws, read off its artists.

The data are small synthetic frames with the columns of the real runs (no simulation is run), so
each test checks the drawing only: labels, which reference is drawn where, and the ranges.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest
from matplotlib.container import ErrorbarContainer

from validation import figures_vehicle as fv
from validation import paper_reference as ref


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _table3_frame():
    """Table 3 itself as the 'computed' column (the drawing does not care what the numbers are)."""
    beta = list(ref.TABLE_CONE_ANGLES_DEG)
    delta = [ref.TABLE3_DELTA_Z_DEG[b].value for b in beta]
    psi = [ref.TABLE3_PSI_DEG[b].value for b in beta]
    return pd.DataFrame({"cone_angle [deg]": beta, "delta_z* [deg]": delta, "delta_z* paper [deg]": delta,
                         "psi* [deg]": psi, "psi* paper [deg]": psi})


def _legend_texts(axis):
    legend = axis.get_legend()
    return [] if legend is None else [text.get_text() for text in legend.get_texts()]


# -- Table 3 -------------------------------------------------------------------------------------
def test_table3_tolerance_bars_only_where_a_tolerance_is_checked():
    figure = fv.draw_table3(_table3_frame(), sign_only=(80.0, 90.0))
    for axis in figure.axes:
        bars = [c for c in axis.containers if isinstance(c, ErrorbarContainer)]
        assert len(bars) == 1
        x = bars[0].lines[0].get_xdata()
        assert 80.0 not in x and 90.0 not in x and 30.0 in x and 180.0 in x


def test_table3_each_panel_has_its_own_legend_with_its_tolerance():
    top, bottom = fv.draw_table3(_table3_frame()).axes
    assert any("10%" in text for text in _legend_texts(top))
    assert any("5%" in text for text in _legend_texts(bottom))
    assert any("not checked" in text for text in _legend_texts(bottom))
    assert any("sign checked" in text for text in _legend_texts(top))


def test_table3_simulated_line_is_not_joined_across_beta_cr():
    critical = ref.CRITICAL_CONE_ANGLE_DEG.value
    for axis in fv.draw_table3(_table3_frame()).axes:
        simulated = [line for line in axis.get_lines() if line.get_color() == "C0"]
        assert len(simulated) == 2
        for line in simulated:
            x = np.asarray(line.get_xdata())
            assert (x < critical).all() or (x > critical).all()


def test_table3_off_scale_points_are_written_out():
    top = fv.draw_table3(_table3_frame()).axes[0]
    low, high = top.get_ylim()
    texts = [text.get_text() for text in top.texts]
    assert ref.TABLE3_DELTA_Z_DEG[90.0].value < low
    assert any("90 deg" in text and "-65.1" in text for text in texts)
