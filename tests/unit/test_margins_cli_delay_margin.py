"""``supercav margins`` and ``--export``: every gain crossover of the exact-delay loop and its delay margin
(``validation.margins_cli._delay_margin_rows``, ``validation.linear_export._delay_margin_entries``).

References: :func:`validation.linear.loop_delay_margins` (verified by root counts in
tests/unit/test_loop_delay_margins.py) and the printout's own verdict; a control-engineer review of 2026-12-14 found
only python-control's single phase margin printed (38.66 deg at 5.834 rad/s at 180 deg, read as 116 ms of tolerable
delay; the loop tolerates 3.89 ms). What is verified: the printout lists every crossover with its frequency in rad/s
and Hz, phase margin and delay margin, and a delay-margin row naming the binding crossover and setting
python-control's pick beside it; an unstable closed loop (80 deg) has none; the exported file carries the same
numbers in every format (no NaN or Infinity in JSON); the report's linear table (linear_points.csv) has the delay
margin column (nan for an unstable closed loop); the row's words for the gas balance and a loop without a gain
crossover.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from validation import linear as lin
from validation import linear_export as export
from validation import margins_cli


def _run(capsys, *words) -> str:
    assert margins_cli.margins_main(list(words)) == 0
    return capsys.readouterr().out


def _rows(text: str, start: str) -> list[str]:
    return [line for line in text.splitlines() if line.strip().startswith(start)]


def test_margins_prints_every_gain_crossover_and_the_binding_delay_margin_at_180_deg(capsys):
    text = _run(capsys, "--cone-angle", "180")
    margins = lin.loop_delay_margins(lin.cached_analysis(180.0))
    header, = _rows(text, "every gain crossover (exact delay)")
    assert header.split()[5] == "5" and "delay margin (PM mod 360 deg) / omega [ms]" in header
    for number, (omega, phase, delay) in enumerate(
            zip(margins.gain_crossovers, margins.phase_margins, margins.delay_margins), start=1):
        row, = [line for line in text.splitlines() if line.strip().startswith(f"{number} ")]
        assert f"{omega:.4g} ({omega / (2 * math.pi):.4g} Hz)" in row
        assert f"PM {phase:+.3f} deg, delay margin {1e3 * delay:.4g} ms" in row
    row, = _rows(text, "delay margin ")
    assert "3.889 ms" in row and "at gain crossover 5 of 5, 333.7 rad/s (53.11 Hz" in row
    assert "38.664 deg at 5.834 rad/s" in row and "115.7 ms is not a tolerable delay" in row
    assert "no actuator or sensor dynamics" in row


def test_margins_says_the_delay_margin_is_the_printed_phase_margins_crossover_at_40_deg(capsys):
    text = _run(capsys, "--cone-angle", "40")
    row, = _rows(text, "delay margin ")
    assert "2.096 ms" in row and "gain crossover 1 of 1, 768.1 rad/s" in row
    assert "the crossover of the phase margin above" in row


def test_an_unstable_closed_loop_has_no_delay_margin(capsys):
    text = _run(capsys, "--cone-angle", "80")
    row, = _rows(text, "delay margin ")
    assert row.split()[2] == "none" and "closed loop unstable" in row
    assert _rows(text, "every gain crossover (exact delay)")[0].split()[5] == "3"


def test_the_delay_margin_rows_without_an_exact_loop_or_a_gain_crossover():
    assert "not computed" in margins_cli._delay_margin_rows(None, True, (math.nan, math.nan, ""), 0.04)[0][1]
    empty = lin.LoopDelayMargins(np.zeros(0), np.zeros(0), np.zeros(0), (1e-6, 1e5))
    rows = margins_cli._delay_margin_rows(empty, True, (math.nan, math.nan, ""), 0.04)
    assert rows[0][1] == "0" and rows[-1][:2] == ("  delay margin", "inf")
    assert empty.delay_margin == math.inf and math.isnan(empty.binding_crossover)


@pytest.mark.parametrize("suffix", export.EXPORT_FORMATS)
def test_the_export_carries_every_gain_crossover_and_the_delay_margin(tmp_path, suffix):
    # reference: loop_delay_margins of the same analysis; exact in every format (1 crossover at 40 deg: MATLAB's
    # squeeze must not turn it into a scalar)
    for cone in (40.0, 180.0):
        result = lin.cached_analysis(cone)
        margins = lin.loop_delay_margins(result)
        path = export.write_linear_model(export.linear_model_record(result, command="test"),
                                         tmp_path / f"m{cone:g}{suffix}")
        record = export.read_linear_model(path)
        np.testing.assert_array_equal(record["loop_gain_crossovers_rad_s"], margins.gain_crossovers)
        np.testing.assert_array_equal(record["loop_phase_margins_deg"], margins.phase_margins)
        np.testing.assert_array_equal(record["loop_delay_margins_s"], margins.delay_margins)
        assert record["loop_delay_margin_s"] == margins.delay_margin
        assert record["loop_delay_margin_crossover_rad_s"] == margins.binding_crossover
        if suffix == ".json":
            def refuse(constant):
                raise AssertionError(f"JSON constant {constant} written")
            json.loads(path.read_text(), parse_constant=refuse)


def test_the_export_of_an_unstable_closed_loop_has_crossovers_but_no_delay_margin():
    result = lin.cached_analysis(80.0)
    record = export.linear_model_record(result, closed_loop_stable=False)
    assert record["loop_gain_crossovers_rad_s"].size == 3
    assert "loop_delay_margin_s" not in record and "unstable" in record["loop_delay_margin_note"]
    assert "loop_delay_margin_s" in export.linear_model_record(lin.cached_analysis(40.0))


def test_the_reports_linear_table_has_the_delay_margin_column():
    # reference: loop_delay_margins of the same analyses; nan for the unstable closed loop at 80 deg (no delay margin);
    # the python-control columns are unchanged by it
    analyses = {40.0: lin.cached_analysis(40.0), 80.0: lin.cached_analysis(80.0), 85.0: None}
    table = lin.results_table(analyses).set_index("beta_n [deg]")
    margins = lin.loop_delay_margins(analyses[40.0])
    assert table.loc[40.0, "delay margin [ms]"] == pytest.approx(1e3 * margins.delay_margin, rel=1e-12)
    assert table.loc[40.0, "delay margin crossover [rad/s]"] == margins.binding_crossover
    assert table.loc[40.0, "phase margin [deg]"] == pytest.approx(92.26, abs=0.01)
    assert math.isnan(table.loc[80.0, "delay margin [ms]"])
    assert table.loc[80.0, "gain crossovers, exact delay [rad/s: PM deg / delay margin ms]"].count(";") == 2


def test_margins_bode_figure_marks_every_exact_delay_gain_crossover_and_the_delay_margin_at_180_deg(
        capsys, tmp_path, monkeypatch):
    """``supercav margins --cone-angle 180 --figures DIR``: the Bode figure marks, on its phase axes, every gain
    crossover of the exact-delay loop and the binding one with the delay margin the printout gives, beside
    python-control's single PM (labelled as its smallest |PM|). Until 2026-12-14 only python-control's crossover,
    5.834 rad/s (PM / omega = 115.7 ms), was marked; the loop tolerates 3.889 ms at 333.7 rad/s.

    Reference: :func:`validation.linear.loop_delay_margins` of the same analysis, and the value measured on
    2026-12-14 (docs/linearisation.md section 2, "Delay margin": 3.889 ms at 333.7 rad/s). The marks are read off
    the figure the CLI draws (its plot_bode captured): x positions against the crossovers, 1e-9 relative; heights
    -180 deg + PM modulo 360 deg, 1e-9 deg."""
    from validation import figures_linear

    drawn = []

    def capture(*args, **kwargs):
        drawn.append(original(*args, **kwargs))
        return drawn[-1]

    original = figures_linear.plot_bode
    monkeypatch.setattr(figures_linear, "plot_bode", capture)
    text = _run(capsys, "--cone-angle", "180", "--figures", str(tmp_path))
    assert (tmp_path / "linear_bode_180.png").is_file() and len(drawn) == 1
    figure = drawn[0]
    margins = lin.loop_delay_margins(lin.cached_analysis(180.0))
    phase_axes = figure.axes[1]

    def mark(gid):
        found = [line for line in phase_axes.get_lines() if line.get_gid() == gid]
        assert len(found) == 1, gid
        return found[0]

    every = mark("gain_crossovers:exact")
    assert every.get_xdata().size == margins.gain_crossovers.size == 5
    np.testing.assert_allclose(every.get_xdata(), margins.gain_crossovers, rtol=1e-9)
    wrapped = np.mod(np.asarray(every.get_ydata()) + 180.0 - margins.phase_margins + 180.0, 360.0) - 180.0
    np.testing.assert_allclose(wrapped, 0.0, atol=1e-9)
    binding = mark("delay_margin:exact")
    assert binding.get_xdata()[0] == pytest.approx(margins.binding_crossover, rel=1e-9)
    assert binding.get_xdata()[0] == pytest.approx(margins.gain_crossovers[4], rel=1e-9)  # crossover 5 of 5
    assert binding.get_ydata()[0] == pytest.approx(every.get_ydata()[4], abs=1e-9)
    labels = [t.get_text() for legend in figure.legends for t in legend.get_texts()]
    label = f"delay margin {1e3 * margins.delay_margin:.4g} ms at {margins.binding_crossover:.4g} rad/s"
    assert label == "delay margin 3.889 ms at 333.7 rad/s"
    assert sum(t.startswith(label) for t in labels) == 1, labels
    printed, = _rows(text, "delay margin ")
    assert printed.split()[2:4] == ["3.889", "ms"]  # the figure's value is the printout's
    # python-control's mark is kept, at its own crossover, named as its smallest |PM|
    result = lin.cached_analysis(180.0)
    assert mark("phase_margin:full").get_xdata()[0] == pytest.approx(result.gain_crossover, rel=1e-9)
    assert any(t.startswith(f"full loop: PM {result.phase_margin:.3f} deg at {result.gain_crossover:.4g} rad/s")
               and t.endswith("python-control's smallest |PM|") for t in labels), labels
    import matplotlib.pyplot as plt

    plt.close(figure)
