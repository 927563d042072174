"""The worked example examples/design_from_export.py (docs/linearisation.md section 9) runs and holds its claims.

Reference: `supercav margins --cone-angle 40`'s printout (law (17): gain margin 0.08738, phase margin 93.524 deg on
the Pade loop, 92.260 deg with the exact delay, no unstable closed-loop root); tolerances 1e-4 relative and 0.01 deg
(the example's frequency grid). The example's own design (LQR without the delay) must be stable with the exact delay
(no root with Re > 0 by the argument principle) with a positive phase margin.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "design_from_export.py"


def test_the_example_reproduces_the_printout_and_checks_its_design(tmp_path, capsys):
    spec = importlib.util.spec_from_file_location("design_from_export", EXAMPLE)
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    result = example.main([str(tmp_path / "m40.npz")])  # exports first (the documented command), then designs
    gm, pm = result["law_margins"]
    assert gm == pytest.approx(0.08738, rel=1e-4) and pm == pytest.approx(93.524, abs=0.01)
    assert result["law_exact_margins"][1] == pytest.approx(92.260, abs=0.01)
    assert result["law_unstable"] == 0
    assert result["pade_stable"] and result["unstable"] == 0 and result["margins"][1] > 30.0
    out = capsys.readouterr().out
    assert "LQR without the delay" in out
    # a docs review of 2026-12-14: a mistyped path silently gave the 40 deg results; the export and the model's
    # cone angle are now said
    assert "m40.npz not found: exporting the section 5 vehicle's 40 deg balance there first" in out
    assert "cone angle 40 deg" in out
