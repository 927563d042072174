"""Argument checks with error messages that name the argument, its value, the valid range and
the place. Used by every public function of ``supercav_fmu``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np


class ParameterError(ValueError):
    """An argument is non-finite or outside its valid range."""


def _range_text(low, high, unit, low_inclusive=True, high_inclusive=True) -> str:
    lb = "[" if low_inclusive else "("
    hb = "]" if high_inclusive else ")"
    unit_text = f" {unit}" if unit else ""
    return f"{lb}{low:g}, {high:g}{hb}{unit_text}"


def _range_message(where, name, described, low, high, unit, low_inclusive=True, high_inclusive=True) -> str:
    return (f"{where}: {name} = {described} is outside the valid range "
            f"{_range_text(low, high, unit, low_inclusive, high_inclusive)}")


def _non_finite_message(where, name, described, low, high, unit, low_inclusive=True, high_inclusive=True) -> str:
    if low == -math.inf and high == math.inf:
        return f"{where}: {name} = {described} is not finite (any finite value is valid)"
    return (f"{where}: {name} = {described} is not finite (valid range "
            f"{_range_text(low, high, unit, low_inclusive, high_inclusive)})")


class RangeError(ParameterError):
    """The error of :func:`check_range` for one float, raised by the scalar kernels.

    Constructed from the check's pieces, ``RangeError(name, value, low, high, where, unit)``, and
    formatted by the same code as :func:`check_range` / :func:`check_finite`, so a kernel (also a
    numba-compiled one, which can raise an exception class with runtime arguments but cannot format
    strings) reports exactly the message of the checked public function.
    """

    def __init__(self, name, value, low, high, where, unit=""):
        value = float(value)
        if math.isfinite(value):
            message = _range_message(where, name, repr(value), low, high, unit)
        else:
            message = _non_finite_message(where, name, repr(value), low, high, unit)
        super().__init__(message)


def _describe(value) -> str:
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        return repr(float(arr))
    return np.array2string(arr, threshold=6)


def check_finite(name: str, value, where: str):
    """Raise :class:`ParameterError` unless every element of ``value`` is finite.

    Returns ``value`` unchanged so that the check can be used inline.
    """
    if type(value) is float or type(value) is int:  # fast path: this is called in the time loop
        if math.isfinite(value):
            return value
        raise ParameterError(f"{where}: {name} = {_describe(value)} is not finite")
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ParameterError(f"{where}: {name} = {_describe(value)} is not finite")
    return value


def check_range(name: str, value, low: float, high: float, where: str, unit: str = "",
                low_inclusive: bool = True, high_inclusive: bool = True):
    """Raise :class:`ParameterError` unless ``low <= value <= high`` (element-wise).

    Parameters
    ----------
    name : str
        Argument name as the user knows it.
    value : float or array_like
        Value to check.
    low, high : float
        Bounds of the valid range (``-inf``/``inf`` for open ends).
    where : str
        The function or place that checks (appears first in the message).
    unit : str
        Unit of the bounds for the message.
    """
    if type(value) is float or type(value) is int or type(value) is np.float64:  # fast path (time loop)
        v = float(value)
        if (math.isfinite(v) and (v >= low if low_inclusive else v > low)
                and (v <= high if high_inclusive else v < high)):
            return value
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ParameterError(_non_finite_message(where, name, _describe(value), low, high, unit, low_inclusive,
                                                 high_inclusive))
    ok_low = arr >= low if low_inclusive else arr > low
    ok_high = arr <= high if high_inclusive else arr < high
    if not (np.all(ok_low) and np.all(ok_high)):
        raise ParameterError(_range_message(where, name, _describe(value), low, high, unit, low_inclusive,
                                            high_inclusive))
    return value


def check_positive(name: str, value, where: str, unit: str = ""):
    """Raise :class:`ParameterError` unless ``value > 0`` (element-wise)."""
    return check_range(name, value, 0.0, math.inf, where, unit, low_inclusive=False)


def check_scalar(name: str, value, where: str):
    """Raise :class:`ParameterError` unless ``value`` is one real number (a Python or numpy scalar or a
    0-d array), for the functions that take scalars only (an array gave numpy's "truth value of an array
    is ambiguous" or "only 0-dimensional arrays can be converted" instead).

    Returns ``value`` unchanged so that the check can be used inline; its range is checked apart.
    """
    if type(value) is float or type(value) is int:  # fast path
        return value
    if np.ndim(value) != 0:
        raise ParameterError(f"{where}: {name} = {_describe(value)} is not a scalar "
                             f"(shape {np.shape(value)}; one number is needed)")
    return value


def check_scalars(where: str, **values):
    """:func:`check_scalar` for each named value, ``check_scalars("place", speed=speed, depth=depth)``."""
    for name, value in values.items():
        check_scalar(name, value, where)


def output_folder_problem(option: str, path, contents: str) -> str | None:
    """The usage error when the output folder given to a command-line ``option`` names an existing file, else
    None; checked before the run, which would otherwise stop after it on ``mkdir``'s "[Errno 17] File exists".

    One wording for every command (``supercav simulate`` / ``build-fmu`` / ``rig --out``, ``supercav margins
    --figures``, ``examples/external_autopilot.py``); the caller turns it into its exit 2 (``parser.error`` or
    its one-line message).

    Parameters
    ----------
    option : str
        The option as typed, e.g. ``"--out"``.
    path : str or path
        Its value.
    contents : str
        What the command writes into the folder, e.g. ``"run.csv, run.json, run.png"``.

    Returns
    -------
    str or None
        ``"--out PATH: is a file, not a folder (give the folder for CONTENTS)"``, or None when ``path`` is a
        folder or does not exist yet.
    """
    if Path(path).exists() and not Path(path).is_dir():
        return f"{option} {path}: is a file, not a folder (give the folder for {contents})"
    return None
