"""Boundary-layer skin-friction coefficients c_f(Re) of a smooth flat plate.

This is the "known formula for the boundary layer" of the paper's eq. (11) (its ref. [24], which
the paper does not print). Three named formulas are offered; each gives the mean skin-friction
coefficient ``c_f = D_f / (q A_wetted)`` of a plate of length ``l`` at ``Re = V l / nu``.

Default: ``"prandtl-schlichting"``. Reason (see ``docs/physics-cavitator.md`` section 4): with the
cone generatrix as the length, the paper's Table 2 cone columns are reproduced within 0.85 % by
Prandtl-Schlichting and within 0.94 % by ITTC-1957 (both inside the 1 % tolerance), while laminar
Blasius is off by up to 6.3 %. At the paper's case Re = 4.6e6 ... 3.9e7, so the boundary layer on
the cone is turbulent; Prandtl-Schlichting is the formula the architecture contract names and the
one with the smaller deviation. The exact formula of ref. [24] is unknown.

References
----------
[S]    H. Schlichting, *Boundary-Layer Theory*, McGraw-Hill (7th ed. 1979, ch. XXI "turbulent flow
       past a flat plate"; 8th ed. with K. Gersten, Springer 2000, sec. 17.2 and 7.3):
       Prandtl-Schlichting law c_f = 0.455 / (log10 Re)^2.58, which agrees with measurement up to
       Re = 1e9; Blasius' laminar plate c_f = 1.328 / sqrt(Re).
[ITTC] 8th International Towing Tank Conference, Madrid 1957: the ITTC-1957 model-ship
       correlation line c_f = 0.075 / (log10 Re - 2)^2.
"""

from __future__ import annotations

import math

import numpy as np

from . import fast_paths
from .checks import ParameterError, check_finite, check_range
from .fast_paths import jitable

#: Formula name -> (lowest Re, highest Re) of its validity, [1].
#: * Prandtl-Schlichting: turbulent from the leading edge; Schlichting [S] states agreement with
#:   measurement up to Re = 1e9. Lower bound 1e5: below it a plate boundary layer is laminar in
#:   practice and the formula loses meaning (ASSUMPTION: the round bound 1e5 is ours, chosen so that
#:   the tank-rig cases of paper section 2, Re ~ 5e5, remain inside).
#: * ITTC-1957: used by towing tanks from model (Re ~ 1e5) to full scale (Re ~ 1e10) [ITTC];
#:   the formula is singular at Re = 100.
#: * Blasius: laminar plate; Re >= 1e3 for the boundary-layer approximation to hold and
#:   Re <= 5e5, the usual transition Reynolds number of a flat plate [S].
VALID_REYNOLDS = {
    "prandtl-schlichting": (1.0e5, 1.0e9),
    "ittc-1957": (1.0e5, 1.0e10),
    "blasius": (1.0e3, 5.0e5),
}

FORMULAS = tuple(VALID_REYNOLDS)


def _log10(x):
    """log10 of a Python float with ``math`` (the time loop's scalars: no numpy call), else numpy."""
    return math.log10(x) if type(x) is float else np.log10(x)


def _sqrt(x):
    """sqrt of a Python float with ``math``, else numpy (see :func:`_log10`)."""
    return math.sqrt(x) if type(x) is float else np.sqrt(x)


if fast_paths.JIT_ENABLED:
    # compiled kernels call the formulas below on floats: there _log10/_sqrt are the math functions
    from numba.extending import overload

    @overload(_log10)
    def _log10_compiled(x):
        return lambda x: math.log10(x)

    @overload(_sqrt)
    def _sqrt_compiled(x):
        return lambda x: math.sqrt(x)


@jitable
def prandtl_schlichting(reynolds):
    """Turbulent flat plate, Prandtl-Schlichting: c_f = 0.455 / (log10 Re)^2.58 [S].

    No range check (use :func:`skin_friction_coefficient`).
    """
    return 0.455 / _log10(reynolds) ** 2.58


@jitable
def ittc_1957(reynolds):
    """ITTC-1957 correlation line: c_f = 0.075 / (log10 Re - 2)^2 [ITTC].

    No range check (use :func:`skin_friction_coefficient`).
    """
    return 0.075 / (_log10(reynolds) - 2.0) ** 2


@jitable
def blasius(reynolds):
    """Laminar flat plate, Blasius: c_f = 1.328 / sqrt(Re) [S].

    No range check (use :func:`skin_friction_coefficient`).
    """
    return 1.328 / _sqrt(reynolds)


_IMPLEMENTATIONS = {
    "prandtl-schlichting": prandtl_schlichting,
    "ittc-1957": ittc_1957,
    "blasius": blasius,
}


_PRANDTL_SCHLICHTING_RANGE = VALID_REYNOLDS["prandtl-schlichting"]
_ITTC_1957_RANGE = VALID_REYNOLDS["ittc-1957"]
_BLASIUS_RANGE = VALID_REYNOLDS["blasius"]


@jitable
def formula_kernel(formula, reynolds):
    """c_f(Re) of a named formula on a float, unchecked (a valid name; kernels' form of
    :func:`formula_function`, which compiled code cannot call)."""
    if formula == "ittc-1957":
        return ittc_1957(reynolds)
    if formula == "blasius":
        return blasius(reynolds)
    return prandtl_schlichting(reynolds)


@jitable
def validity_kernel(formula):
    """(lowest, highest) Re of a named formula, :data:`VALID_REYNOLDS` (a valid name)."""
    if formula == "ittc-1957":
        return _ITTC_1957_RANGE
    if formula == "blasius":
        return _BLASIUS_RANGE
    return _PRANDTL_SCHLICHTING_RANGE


def formula_function(formula: str):
    """The unchecked c_f(Re) function of a named formula (for callers that check Re themselves)."""
    if formula not in _IMPLEMENTATIONS:
        raise ParameterError(f"formula_function: formula = {formula!r} is not one of {list(FORMULAS)}")
    return _IMPLEMENTATIONS[formula]


def skin_friction_coefficient(reynolds, formula: str = "prandtl-schlichting", extrapolate: bool = False):
    """Mean skin-friction coefficient of a smooth flat plate, c_f(Re).

    Parameters
    ----------
    reynolds : float or array_like
        Reynolds number on the wetted length, Re = V l / nu [1].
    formula : {"prandtl-schlichting", "ittc-1957", "blasius"}
        Named formula (see the module docstring for sources).
    extrapolate : bool
        If False (default), raise :class:`ParameterError` when ``reynolds`` lies outside the
        formula's validity :data:`VALID_REYNOLDS`. If True, evaluate the formula anyway (used by the
        validation report to show why a formula is rejected); Re must still be > 100.

    Returns
    -------
    float or ndarray
        c_f [1], referred to the wetted area and the dynamic pressure of the free stream.

    Raises
    ------
    ParameterError
        Unknown ``formula``, non-finite ``reynolds`` or ``reynolds`` out of range.
    """
    where = "skin_friction_coefficient"
    if formula not in _IMPLEMENTATIONS:
        raise ParameterError(f"{where}: formula = {formula!r} is not one of {list(FORMULAS)}")
    check_finite("reynolds", reynolds, where)
    low, high = VALID_REYNOLDS[formula]
    if extrapolate:
        check_range("reynolds", reynolds, 100.0, np.inf, where, low_inclusive=False)
    else:
        check_range("reynolds", reynolds, low, high, where)
    result = _IMPLEMENTATIONS[formula](np.asarray(reynolds, dtype=float))
    return float(result) if np.ndim(result) == 0 else result
