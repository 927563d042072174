"""Unit tests of supercav_fmu.friction: the named flat-plate skin-friction formulas."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from supercav_fmu.checks import ParameterError
from supercav_fmu.friction import FORMULAS, VALID_REYNOLDS, skin_friction_coefficient


def test_prandtl_schlichting_value():
    # Schlichting, Boundary-Layer Theory: c_f = 0.455 / (log10 Re)^2.58; at Re = 1e7: 0.455 / 7^2.58
    assert skin_friction_coefficient(1e7) == pytest.approx(0.455 / 7.0 ** 2.58, rel=1e-12)
    assert skin_friction_coefficient(1e7) == pytest.approx(0.0030037, abs=1e-7)


def test_ittc_1957_value():
    # ITTC 1957: 0.075 / (log10 Re - 2)^2; at Re = 1e7 exactly 0.075 / 25 = 0.003
    assert skin_friction_coefficient(1e7, "ittc-1957") == pytest.approx(0.003, rel=1e-12)


def test_blasius_value():
    # Blasius: 1.328 / sqrt(Re); at Re = 1e4 exactly 0.01328
    assert skin_friction_coefficient(1e4, "blasius") == pytest.approx(0.01328, rel=1e-12)


def test_default_is_prandtl_schlichting():
    assert skin_friction_coefficient(3e7) == skin_friction_coefficient(3e7, "prandtl-schlichting")


def test_vectorised():
    values = skin_friction_coefficient(np.array([1e6, 1e7, 1e8]))
    assert values.shape == (3,)
    assert values[0] > values[1] > values[2]


@pytest.mark.parametrize("formula", FORMULAS)
def test_out_of_range_raises_with_name_value_range_place(formula):
    low, high = VALID_REYNOLDS[formula]
    for bad in (low / 2.0, high * 2.0):
        with pytest.raises(ParameterError) as info:
            skin_friction_coefficient(bad, formula)
        message = str(info.value)
        assert "skin_friction_coefficient" in message and "reynolds" in message
        assert f"{low:g}" in message and f"{high:g}" in message


@pytest.mark.parametrize("bad, problem", [(math.nan, "is not finite"), (math.inf, "is not finite"),
                                          (-1.0, r"is outside the valid range \[100000, 1e\+09\]")])
def test_non_finite_or_negative_raises(bad, problem):
    # reference: checks.py's message, place: name = value, and the Prandtl-Schlichting validity range
    # 1e5 <= Re <= 1e9 of this module (non-finite values: no range, test_checks.py's strict xfail)
    with pytest.raises(ParameterError, match=rf"^skin_friction_coefficient: reynolds = {bad!r} {problem}$"):
        skin_friction_coefficient(bad)


def test_unknown_formula_raises():
    with pytest.raises(ParameterError, match=r"^skin_friction_coefficient: formula = 'karman' is not one of "
                                             r"\['prandtl-schlichting', 'ittc-1957', 'blasius'\]$"):
        skin_friction_coefficient(1e7, "karman")


def test_extrapolate_evaluates_outside_validity():
    # laminar Blasius at the cavitator Reynolds numbers of Table 2 (shown in the report only)
    assert skin_friction_coefficient(1e7, "blasius", extrapolate=True) == pytest.approx(1.328 / math.sqrt(1e7))
    with pytest.raises(ParameterError, match=r"^skin_friction_coefficient: reynolds = 50\.0 is outside the "
                                             r"valid range \(100, inf\]$"):
        skin_friction_coefficient(50.0, "ittc-1957", extrapolate=True)  # singular at Re = 100


@given(st.floats(min_value=5.0, max_value=8.5), st.floats(min_value=1e-3, max_value=0.5))
def test_turbulent_formulas_decrease_with_re(log_re, step):
    re_1, re_2 = 10.0 ** log_re, 10.0 ** (log_re + step)
    for formula in ("prandtl-schlichting", "ittc-1957"):
        assert skin_friction_coefficient(re_2, formula) < skin_friction_coefficient(re_1, formula)


@given(st.floats(min_value=6.0, max_value=9.0))
def test_turbulent_formulas_agree_where_both_are_used(log_re):
    # sanity bound, not a reference: the two turbulent lines differ by less than 5 % on 1e6..1e9
    # (ratio PS / ITTC: 0.954 at 1e6, 1.001 at 1e7, 1.026 at 1e9; 0.859 at 1e5)
    reynolds = 10.0 ** log_re
    ratio = skin_friction_coefficient(reynolds) / skin_friction_coefficient(reynolds, "ittc-1957")
    assert abs(ratio - 1.0) < 0.05
