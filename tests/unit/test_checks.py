"""The shared argument checks, supercav_fmu/checks.py: the one formatter of every ParameterError.

| check                                             | reference                                          | tolerance |
|---------------------------------------------------|----------------------------------------------------|-----------|
| out-of-range message: place, name, value, range   | the developers' guide ("name the value, the valid  | exact     |
|                                                   | range and the place"); checks.py's format          | text      |
| open / closed brackets, units, infinite bounds    | the ``low_inclusive`` / ``high_inclusive`` flags    | exact     |
| arrays                                            | numpy.array2string (threshold 6) of the value       | exact     |
| non-finite values                                 | "is not finite", place, name, value                 | exact     |
| RangeError (the kernels' error)                   | the same text as check_range                        | exact     |
| bounds themselves, return value, types            | ``low <= value <= high``; value returned unchanged  | exact     |
| check_scalar: an array where one number is needed | the place, name, value and shape in the message     | exact     |
| output_folder_problem: an output folder that is a | the CLI's error policy (docs/architecture.md        | exact     |
| file; None for a folder or a path not there yet   | "Errors"): the option, the path, what goes there    | text      |
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from supercav_fmu.checks import (ParameterError, RangeError, check_finite, check_positive, check_range,
                                 check_scalar, output_folder_problem)


@pytest.mark.parametrize("kwargs, message", [
    (dict(value=5.0, low=0.0, high=1.0, unit="m"), "place: x = 5.0 is outside the valid range [0, 1] m"),
    (dict(value=-0.5, low=0.0, high=1.0), "place: x = -0.5 is outside the valid range [0, 1]"),
    (dict(value=0.0, low=0.0, high=1.0, low_inclusive=False), "place: x = 0.0 is outside the valid range (0, 1]"),
    (dict(value=1.0, low=0.0, high=1.0, high_inclusive=False), "place: x = 1.0 is outside the valid range [0, 1)"),
    (dict(value=-3, low=0.0, high=math.inf, unit="m/s"), "place: x = -3.0 is outside the valid range [0, inf] m/s"),
    (dict(value=np.float64(2.5e9), low=1e5, high=1e9), "place: x = 2500000000.0 is outside the valid range "
                                                       "[100000, 1e+09]"),
    (dict(value=[0.5, 2.0], low=0.0, high=1.0, unit="rad"), "place: x = [0.5 2. ] is outside the valid range "
                                                            "[0, 1] rad"),
    (dict(value=np.arange(10.0), low=0.0, high=5.0), "place: x = [0. 1. 2. ... 7. 8. 9.] is outside the valid "
                                                     "range [0, 5]"),
], ids=["closed-unit", "below-no-unit", "open-low", "open-high", "int-inf-bound", "float64-g-format",
        "array", "long-array-summarised"])
def test_check_range_message_names_place_name_value_and_range(kwargs, message):
    with pytest.raises(ParameterError) as raised:
        check_range("x", where="place", **kwargs)
    assert str(raised.value) == message


def test_check_positive_is_the_open_range_to_infinity():
    with pytest.raises(ParameterError) as raised:
        check_positive("speed", 0.0, "place", "m/s")
    assert str(raised.value) == "place: speed = 0.0 is outside the valid range (0, inf] m/s"


@pytest.mark.parametrize("value, described", [(math.nan, "nan"), (math.inf, "inf"), (-math.inf, "-inf"),
                                              ([1.0, math.nan], "[ 1. nan]")])
def test_check_finite_message_names_place_name_and_value(value, described):
    with pytest.raises(ParameterError) as raised:
        check_finite("x", value, "place")
    assert str(raised.value) == f"place: x = {described} is not finite"


@pytest.mark.parametrize("value", [math.nan, math.inf, [0.5, math.nan]])
def test_check_range_of_a_non_finite_value_says_not_finite(value):
    with pytest.raises(ParameterError, match=r"^place: x = .* is not finite \(valid range \[0, 1\] m\)$"):
        check_range("x", value, 0.0, 1.0, "place", "m")


def _raise_range_error():
    raise RangeError("x", math.nan, 0.0, 1.0, "place", "m")


@pytest.mark.parametrize("raise_it", [lambda: check_range("x", math.nan, 0.0, 1.0, "place", "m"), _raise_range_error],
                         ids=["check_range", "RangeError"])
def test_non_finite_message_also_names_the_valid_range(raise_it):
    """A non-finite value of a range check names the place, the value and the valid range (mended
    2026-12-12 after the test review's finding; check_finite alone has no range to name)."""
    with pytest.raises(ParameterError) as raised:
        raise_it()
    assert str(raised.value) == "place: x = nan is not finite (valid range [0, 1] m)"


@pytest.mark.parametrize("value", [2.0, -1.0, 0.25])
def test_range_error_has_the_text_of_check_range(value):
    """RangeError (raised by the compiled kernels) formats its pieces with the same code as check_range."""
    error = RangeError("x", value, 0.0, 1.0, "place", "m")
    assert isinstance(error, ParameterError) and isinstance(error, ValueError)
    if value > 1.0 or value < 0.0:
        with pytest.raises(ParameterError) as raised:
            check_range("x", value, 0.0, 1.0, "place", "m")
        assert str(error) == str(raised.value) == f"place: x = {value!r} is outside the valid range [0, 1] m"
    else:
        assert check_range("x", value, 0.0, 1.0, "place", "m") == value


def test_range_error_of_a_non_finite_value():
    assert str(RangeError("x", math.inf, 0.0, 1.0, "place", "m")) == "place: x = inf is not finite (valid range [0, 1] m)"


@pytest.mark.parametrize("value", [0.0, 1.0, 0, 1, np.float64(0.5), 0.5, [0.0, 0.5, 1.0]])
def test_closed_bounds_accept_the_bounds_and_return_the_value(value):
    assert check_range("x", value, 0.0, 1.0, "place") is value


@pytest.mark.parametrize("low_inclusive, high_inclusive, value", [(False, True, 0.0), (True, False, 1.0),
                                                                  (False, True, [0.5, 0.0])])
def test_open_bounds_reject_the_bound(low_inclusive, high_inclusive, value):
    with pytest.raises(ParameterError):
        check_range("x", value, 0.0, 1.0, "place", low_inclusive=low_inclusive, high_inclusive=high_inclusive)


@pytest.mark.parametrize("value", [1.0, 3, [1.0, -2.0], np.float64(7.0)])
def test_check_finite_returns_a_finite_value_unchanged(value):
    assert check_finite("x", value, "place") is value


def test_non_finite_message_with_open_bounds_says_any_finite_value():
    """Bounds (-inf, inf): the message does not print a range that reads as if inf were allowed."""
    with pytest.raises(ParameterError) as raised:
        check_range("x", math.nan, -math.inf, math.inf, "place")
    assert str(raised.value) == "place: x = nan is not finite (any finite value is valid)"


# ---- check_scalar (review of 2026-12-12) ------------------------------------------------------------
def test_check_scalar_passes_numbers_and_names_an_array():
    for value in (1.5, 2, np.float64(0.5), np.array(3.0)):
        assert check_scalar("x", value, "place") is value
    with pytest.raises(ParameterError) as info:
        check_scalar("x", np.array([1.0, 2.0]), "place")
    assert str(info.value) == "place: x = [1. 2.] is not a scalar (shape (2,); one number is needed)"


def _scalar_only_calls():
    from supercav_fmu import cavitator, planing, ventilation
    from supercav_fmu.water import Water
    pair = np.array([1.0, 1.1])
    return [
        ("vapour_cavitation_number", "depth", lambda: ventilation.vapour_cavitation_number(120.0, 10.0 * pair)),
        ("froude_number", "length", lambda: ventilation.froude_number(9.0, 0.05 * pair)),
        ("closure_regime", "sigma", lambda: ventilation.closure_regime(0.03 * pair, 12.0)),
        ("reentrant_jet_leakage", "sigma",
         lambda: ventilation.reentrant_jet_leakage(120.0, 0.07, 0.02 * pair, 0.027, 0.01)),
        ("leakage_rate", "sigma", lambda: ventilation.leakage_rate(
            "re-entrant-jet", speed=120.0, sigma=0.02 * pair, vapour_sigma=0.027, max_diameter=0.3, cavity_volume=0.3,
            leakage_constant=0.01)),
        ("cavity_breathing_frequency", "free_volume",
         lambda: ventilation.cavity_breathing_frequency(6.0, 0.2 * pair, 1e5)),
        ("cavitator_drag_zero_rotation", "speed", lambda: cavitator.cavitator_drag_zero_rotation(
            0.07, math.pi, 120.0 * pair, 0.02, Water())),
        ("planing_wetted_area", "immersion", lambda: planing.planing_wetted_area(0.005 * pair, 0.003, 0.01, 0.1, 1.0)),
        ("planing_drag", "density", lambda: planing.planing_drag(0.005, 0.003, 0.01, 0.1, 120.0, 1000.0 * pair,
                                                                 kinematic_viscosity=1e-6, wetted_length_limit=1.0)),
    ]


@pytest.mark.parametrize("where, name, call", _scalar_only_calls(), ids=lambda v: v if isinstance(v, str) else "")
def test_scalar_only_functions_name_an_array_argument(where, name, call):
    # These functions take scalars only. Before the review an array of valid values raised numpy's "The
    # truth value of an array ... is ambiguous", "only 0-dimensional arrays can be converted to Python
    # scalars" or "operands could not be broadcast", naming neither the argument nor the function.
    with pytest.raises(ParameterError, match=rf"^{where}: {name} = \[.*\] is not a scalar \(shape \(2,\)"):
        call()


def test_output_folder_problem_names_the_option_and_the_file_and_passes_folders(tmp_path):
    # the one wording of supercav simulate / build-fmu / rig --out, margins --figures (review of 2026-12-14:
    # four copies, each with its own wording)
    existing = tmp_path / "notes.txt"
    existing.write_text("a file\n")
    assert output_folder_problem("--out", existing, "run.csv") == (
        f"--out {existing}: is a file, not a folder (give the folder for run.csv)")
    assert output_folder_problem("--figures", str(existing), "the PNGs").startswith(f"--figures {existing}: ")
    assert output_folder_problem("--out", tmp_path, "run.csv") is None
    assert output_folder_problem("--out", tmp_path / "not_yet", "run.csv") is None
