"""Steady axisymmetric cavity behind a cone or disk cavitator: eqs. (4), (6)-(10) of [P].

The cavity is described by its cross-section area ``S(x)`` at the distance ``x`` behind the
cavitator base (``x = 0`` at the base, ``x > 0`` downstream) and by the offsets of its axis from
the cavitator's line of motion.

Composite profile ([P] section 3, after the disk-cavitator formulae of its refs. [1, 3]):

* frontal part ``0 <= x <= x_1 = D_n``: eq. (6) for ``90 deg <= beta_n <= 180 deg``,
  eq. (8) for ``30 deg <= beta_n < 90 deg`` (eq. (8) equals eq. (6) at 90 deg);
* main part ``x > x_1``: eq. (7), a parabola in ``xi = x - x_1`` that starts at the agreement
  section ``S_1 = S(x_1)``, has its maximum at ``xi = L_c/2`` (``L_c`` of eq. (4)), returns to
  ``S_1`` at ``xi = L_c`` and reaches ``S = 0`` a little further;
* ``S = 0`` ahead of the cavitator base (``x < 0``) and behind the closure.

The "cavity length" this model reports is :func:`closure_length`, the distance from the
cavitator base to the point where the composite profile closes (``S = 0``).  Evidence: for the
case of [P] section 5 (disk, ``D_n = 70 mm``, ``sigma = 0.02``) it is 6.5755 m against the printed
``L_c = 6.565 m`` (+0.16 %), while eq. (4) gives 6.368 m (-3.0 %).  See ``docs/physics-cavity.md``.

Eq. (9) as printed, ``h_f = -gamma c_y R_n (0.46 - sigma + 2 xbar)``, does not vanish at the
cavitator.  This module applies it as printed for ``x >= x_1`` and ramps it linearly from 0 over
the frontal part ``0 <= x < x_1`` (**assumption**; reason and evidence, a momentum balance that
reproduces the constant 0.46, in :func:`axis_offset_lift` and ``docs/physics-cavity.md``).

Units: SI and radians.  Functions are vectorised in ``x`` (numpy broadcasting); the other
arguments are scalars or arrays broadcastable with ``x``.

References
----------
[P]   Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone
      cavitators" (``shared/seed``), eqs. (4)-(10), (13) and section 5.
[L69] Logvinovich, G. V., *Hydrodynamics of Free-Boundary Flows*, Naukova Dumka, Kiev, 1969
      (principle of independent section expansion; the slender-cavity momentum balance used
      here as evidence for the reading of eq. (9)).
"""

from __future__ import annotations

import math

import numpy as np

from . import constants
from .cavitator import drag_coefficient_zero_sigma, equivalent_disk_ratio
from .checks import check_finite, check_positive, check_range
from .fast_paths import jitable

#: Validity of the cavitation number in this module [1].  Assumption: the empirical constants
#: kappa = 0.96 and A = 2.0 of eq. (4) are slender-cavity constants fitted at small sigma; the
#: paper uses sigma = 0.02-0.05.  Above 0.2 the cavity is no longer slender (L_c/D_n < 10 for the
#: disk) and the formulae are not claimed valid.
SIGMA_MAX = 0.2

#: k_1 = 4 pi / A^2 of eq. (7) [1] - [P] section 3 (= pi for A = 2).
SECTION_EXPANSION_CONSTANT = 4.0 * math.pi / constants.CAVITY_A ** 2

_HALF_PI = 0.5 * math.pi

#: Cone-angle bounds [rad] (validity of eqs. (2), (13): 30-180 deg, [P] section 3) and the
#: round-off tolerance accepted at the bounds [deg]: math.radians(30.0) converts back to
#: 29.999999999999996 deg.
CONE_ANGLE_MIN = math.radians(30.0)
CONE_ANGLE_MAX = math.pi
_CONE_TOLERANCE_DEG = 1e-9
# smallest angle that supercav_fmu.cavitator's own degree check accepts
_CONE_ANGLE_MIN_SAFE = float(np.nextafter(CONE_ANGLE_MIN, 1.0))
while np.degrees(_CONE_ANGLE_MIN_SAFE) < 30.0:  # pragma: no cover - at most a few ulps
    _CONE_ANGLE_MIN_SAFE = float(np.nextafter(_CONE_ANGLE_MIN_SAFE, 1.0))


def safe_cone_angle(cone_angle):
    """cone_angle clipped into [30, 180] deg by at most round-off, for the cavitator functions.

    ``math.radians(30.0)`` is 29.999999999999996 deg after ``np.degrees``; the checks of
    :mod:`supercav_fmu.cavitator` would reject it.  Call after the range check.  A Python float
    gives a float (``min``/``max``, the value ``np.clip`` gives, without its few microseconds of
    overhead per call: the time loop calls this once per internal step); anything else goes
    through ``np.clip``.
    """
    if type(cone_angle) is float:
        return min(max(cone_angle, _CONE_ANGLE_MIN_SAFE), CONE_ANGLE_MAX)
    return np.clip(cone_angle, _CONE_ANGLE_MIN_SAFE, CONE_ANGLE_MAX)


# --------------------------------------------------------------------------------------------
# argument checks (shared with cavity_unsteady)
# --------------------------------------------------------------------------------------------
def _check_common(where, base_diameter=None, cone_angle=None, sigma=None, c_x0=None):
    if base_diameter is not None:
        check_positive("base_diameter", base_diameter, where, "m")
    if cone_angle is not None:
        check_range("cone_angle", np.degrees(cone_angle), 30.0 - _CONE_TOLERANCE_DEG,
                    180.0 + _CONE_TOLERANCE_DEG, where, "deg")
    if sigma is not None:
        check_range("sigma", sigma, 0.0, SIGMA_MAX, where, "", low_inclusive=False)
    if c_x0 is not None:
        check_range("c_x0", c_x0, 0.0, 2.0, where, "", low_inclusive=False)


# --------------------------------------------------------------------------------------------
# eq. (4): main dimensions
# --------------------------------------------------------------------------------------------
def cavity_max_diameter(base_diameter, c_x0, sigma):
    """Maximum cavity diameter D_c, eq. (4) of [P].

    ``D_c = D_n sqrt(c_x0 (1 + sigma) / (kappa sigma))``, ``kappa = 0.96`` ([P] section 3).

    Parameters
    ----------
    base_diameter : float or array_like
        Cavitator base diameter D_n [m], > 0.
    c_x0 : float or array_like
        Cavitation drag coefficient at sigma = 0 [1], eq. (13), in (0, 2].
    sigma : float or array_like
        Cavitation number [1], in (0, 0.2].

    Returns
    -------
    float or ndarray
        D_c [m].
    """
    _check_common("cavity_max_diameter", base_diameter=base_diameter, sigma=sigma, c_x0=c_x0)
    return max_diameter_kernel(np.asarray(base_diameter, dtype=float), np.asarray(c_x0, dtype=float),
                               np.asarray(sigma, dtype=float))


@jitable
def max_diameter_kernel(base_diameter, c_x0, sigma):
    """Eq. (4) without checks, floats or arrays: D_n sqrt(c_x0 (1 + sigma) / (kappa sigma)) [m]."""
    return base_diameter * np.sqrt(c_x0 * (1.0 + sigma) / (constants.CAVITY_KAPPA * sigma))


def cavity_length_eq4(base_diameter, c_x0, sigma):
    """Cavity length L_c of eq. (4) of [P].

    ``L_c = D_n A sqrt(c_x0) / sigma``, ``A = 2.0`` ([P] section 3).  This is the length scale of
    the parabola (7) (eq. (7) returns to S_1 at ``x - x_1 = L_c``) and the L_c of
    ``xbar = x / L_c`` in eqs. (9)-(10).  It is *not* the length this model reports as the cavity
    length: see :func:`closure_length`.

    Parameters
    ----------
    base_diameter : float or array_like
        D_n [m], > 0.
    c_x0 : float or array_like
        c_x0 [1], in (0, 2].
    sigma : float or array_like
        Cavitation number [1], in (0, 0.2].

    Returns
    -------
    float or ndarray
        L_c [m].
    """
    _check_common("cavity_length_eq4", base_diameter=base_diameter, sigma=sigma, c_x0=c_x0)
    return (np.asarray(base_diameter, dtype=float) * constants.CAVITY_A
            * np.sqrt(np.asarray(c_x0, dtype=float)) / np.asarray(sigma, dtype=float))


# --------------------------------------------------------------------------------------------
# eqs. (6), (8): frontal part
# --------------------------------------------------------------------------------------------
def frontal_length(base_diameter):
    """Length of the frontal cavity part x_1 = D_n [m] ([P] section 3, after eq. (7))."""
    check_positive("base_diameter", base_diameter, "frontal_length", "m")
    return np.asarray(base_diameter, dtype=float) * 1.0


def frontal_expansion_factor(cone_angle):
    """Factor multiplying ``3 x / R_n`` in the frontal-part formula [1].

    ``tan(beta_n / 2)`` for ``30 deg <= beta_n < 90 deg`` (eq. (8), the paper's empirical formula
    for sharp cones) and ``1`` for ``90 deg <= beta_n <= 180 deg`` (eq. (6)).  Continuous at 90 deg
    because ``tan(45 deg) = 1``.

    Parameters
    ----------
    cone_angle : float or array_like
        Full cone angle beta_n [rad], 30-180 deg.
    """
    _check_common("frontal_expansion_factor", cone_angle=cone_angle)
    beta = np.asarray(cone_angle, dtype=float)
    return np.where(beta < _HALF_PI, np.tan(0.5 * np.minimum(beta, _HALF_PI)), 1.0)


@jitable
def _frontal_area(x, radius, factor):
    """Eq. (6)/(8) without checks: S_n (1 + factor 3 x / R_n)^(2/3) [m^2]."""
    return math.pi * radius ** 2 * (1.0 + factor * 3.0 * x / radius) ** (2.0 / 3.0)


def frontal_section_area(x, base_diameter, cone_angle):
    """Cross-section area of the frontal cavity part, eq. (6) or eq. (8) of [P] [m^2].

    ``S = S_n (1 + f 3 x / R_n)^(2/3)``, ``S_n = pi R_n^2``, ``R_n = D_n / 2``, ``f`` from
    :func:`frontal_expansion_factor`.  Valid for ``0 <= x <= x_1 = D_n``; evaluated as written for
    any ``x >= 0`` (the caller restricts it).

    Parameters
    ----------
    x : float or array_like
        Distance behind the cavitator base [m], >= 0.
    base_diameter : float
        D_n [m].
    cone_angle : float
        beta_n [rad].
    """
    where = "frontal_section_area"
    check_range("x", x, 0.0, math.inf, where, "m")
    _check_common(where, base_diameter=base_diameter, cone_angle=cone_angle)
    radius = 0.5 * np.asarray(base_diameter, dtype=float)
    return _frontal_area(np.asarray(x, dtype=float), radius, frontal_expansion_factor(cone_angle))


def agreement_section_area(base_diameter, cone_angle):
    """S_1 = S(x_1), the "agreement section" of the frontal and main parts [m^2] ([P] eq. (7)).

    ``S_1 = S_n (1 + 6 f)^(2/3)`` since ``x_1 / R_n = 2``.
    """
    _check_common("agreement_section_area", base_diameter=base_diameter, cone_angle=cone_angle)
    radius = 0.5 * np.asarray(base_diameter, dtype=float)
    return _frontal_area(2.0 * radius, radius, frontal_expansion_factor(cone_angle))


# --------------------------------------------------------------------------------------------
# eq. (7): main part
# --------------------------------------------------------------------------------------------
def initial_expansion_rate_per_length(base_diameter, c_x0):
    """dS/dx of eq. (7) at x = x_1 [m]: ``k_1 R_n A sqrt(c_x0) / 2 = (2 pi / A) R_n sqrt(c_x0)``.

    Multiplied by the speed V it is the initial section expansion rate dS/dt of Logvinovich's
    principle that makes the unsteady cavity reproduce eq. (7) (physics-notes section 2).
    """
    _check_common("initial_expansion_rate_per_length", base_diameter=base_diameter, c_x0=c_x0)
    return (0.5 * SECTION_EXPANSION_CONSTANT * 0.5 * np.asarray(base_diameter, dtype=float)
            * constants.CAVITY_A * np.sqrt(np.asarray(c_x0, dtype=float)))


def _main_area(xi, s_1, radius, sqrt_cx0, sigma):
    """Eq. (7) without checks: S_1 + k_1 xi/2 (R_n A sqrt(c_x0) - sigma xi/2) [m^2].

    The ``sigma_0`` printed in eq. (7) is read as the cavitation number sigma (the only sigma of
    the steady problem; with it eq. (7) is the steady solution of d2S/dt2 = -k dp / rho with
    dp = sigma rho V^2 / 2, physics-notes section 2).
    """
    k_1 = SECTION_EXPANSION_CONSTANT
    return s_1 + k_1 * 0.5 * xi * (radius * constants.CAVITY_A * sqrt_cx0 - 0.5 * sigma * xi)


def _main_slope(xi, radius, sqrt_cx0, sigma):
    """d/dxi of eq. (7) [m]."""
    k_1 = SECTION_EXPANSION_CONSTANT
    return k_1 * 0.5 * (radius * constants.CAVITY_A * sqrt_cx0 - sigma * xi)


def _profile_parameters(base_diameter, cone_angle):
    radius = 0.5 * np.asarray(base_diameter, dtype=float)
    factor = frontal_expansion_factor(cone_angle)
    sqrt_cx0 = np.sqrt(drag_coefficient_zero_sigma(safe_cone_angle(cone_angle)))
    s_1 = _frontal_area(2.0 * radius, radius, factor)
    return radius, factor, sqrt_cx0, s_1


def section_area(x, base_diameter, cone_angle, sigma):
    """Cavity cross-section area S(x) of the composite steady profile [m^2].

    * ``x < 0`` (ahead of the cavitator base): 0;
    * ``0 <= x <= x_1 = D_n``: eq. (6) (90-180 deg) or eq. (8) (30-90 deg);
    * ``x > x_1``: eq. (7) with ``c_x0`` of eq. (13) (:func:`supercav_fmu.cavitator.
      drag_coefficient_zero_sigma`), clipped at 0 behind the closure (:func:`closure_length`).

    Continuous at x_1 (eq. (7) starts at S_1 = S(x_1)); its slope jumps there (physics-notes
    section 1).

    Parameters
    ----------
    x : float or array_like
        Distance behind the cavitator base [m], finite.
    base_diameter : float or array_like
        Cavitator base diameter D_n [m], > 0.
    cone_angle : float or array_like
        Full cone angle beta_n [rad], 30-180 deg (180 deg = disk).
    sigma : float or array_like
        Cavitation number [1], in (0, 0.2].

    Returns
    -------
    float or ndarray
        S [m^2], >= 0, shape of the broadcast arguments.
    """
    where = "section_area"
    check_finite("x", x, where)
    _check_common(where, base_diameter=base_diameter, cone_angle=cone_angle, sigma=sigma)
    x = np.asarray(x, dtype=float)
    sigma = np.asarray(sigma, dtype=float)
    radius, factor, sqrt_cx0, s_1 = _profile_parameters(base_diameter, cone_angle)
    x_1 = 2.0 * radius
    frontal = _frontal_area(np.clip(x, 0.0, x_1), radius, factor)
    main = np.maximum(_main_area(x - x_1, s_1, radius, sqrt_cx0, sigma), 0.0)
    area = np.where(x < 0.0, 0.0, np.where(x <= x_1, frontal, main))
    return area[()] if area.ndim == 0 else area


def section_area_slope(x, base_diameter, cone_angle, sigma):
    """dS/dx of the composite profile [m] (0 ahead of the base and behind the closure).

    At ``x = x_1`` the slope of the main part (eq. (7)) is returned.  Used to start the
    unsteady cavity in a developed steady state (dS/dt = V dS/dx).
    """
    where = "section_area_slope"
    check_finite("x", x, where)
    _check_common(where, base_diameter=base_diameter, cone_angle=cone_angle, sigma=sigma)
    x = np.asarray(x, dtype=float)
    sigma = np.asarray(sigma, dtype=float)
    radius, factor, sqrt_cx0, s_1 = _profile_parameters(base_diameter, cone_angle)
    x_1 = 2.0 * radius
    xc = np.clip(x, 0.0, x_1)
    frontal_slope = (2.0 / 3.0) * math.pi * radius ** 2 * (1.0 + factor * 3.0 * xc / radius) ** (-1.0 / 3.0) \
        * factor * 3.0 / radius
    xi = x - x_1
    open_main = _main_area(xi, s_1, radius, sqrt_cx0, sigma) > 0.0
    main_slope = np.where(open_main, _main_slope(xi, radius, sqrt_cx0, sigma), 0.0)
    slope = np.where(x < 0.0, 0.0, np.where(x < x_1, frontal_slope, main_slope))
    return slope[()] if slope.ndim == 0 else slope


def section_radius(x, base_diameter, cone_angle, sigma):
    """Cavity radius sqrt(S(x)/pi) of the composite profile [m] (see :func:`section_area`; the same arguments,
    checked here so that an error names this function)."""
    where = "section_radius"
    check_finite("x", x, where)
    _check_common(where, base_diameter=base_diameter, cone_angle=cone_angle, sigma=sigma)
    return np.sqrt(section_area(x, base_diameter, cone_angle, sigma) / math.pi)


#: Points of the trapezoid rule of :func:`steady_cavity_volume` over the closure length [1].
STEADY_VOLUME_POINTS = 201


def steady_cavity_volume(base_diameter, cone_angle, sigma):
    """Volume of the steady composite cavity, eqs. (6)-(8), from the cavitator base to the closure [m^3].

    The trapezoid rule over :data:`STEADY_VOLUME_POINTS` points of :func:`section_area` (within 1e-4 of the
    profile's integral by adaptive quadrature, tested at 40 deg and the disk). It is the volume the simulation gives
    the twin-vortex leakage law (``Simulation._steady_volume``) and the one its constant is fitted with
    (``ventilation.calibration_cavity_volume``).
    """
    length = float(closure_length(base_diameter, cone_angle, sigma))
    x = np.linspace(0.0, length, STEADY_VOLUME_POINTS)
    return float(np.trapezoid(section_area(x, base_diameter, cone_angle, sigma), x))


def closure_length(base_diameter, cone_angle, sigma):
    """Distance from the cavitator base to the closure of the composite profile [m].

    The closure is the root ``S = 0`` of eq. (7) beyond its maximum:
    ``x_c = x_1 + xi_c``, ``a xi_c^2 - b xi_c - S_1 = 0`` with ``a = k_1 sigma / 4``,
    ``b = k_1 R_n A sqrt(c_x0) / 2``, i.e. ``xi_c = (b + sqrt(b^2 + 4 a S_1)) / (2 a)``.

    This is the cavity length the model reports (``L_c``).  Evidence ([P] section 5: disk
    D_n = 70 mm, sigma = 0.02, printed L_c = 6.565 m): ``closure_length`` = 6.5755 m (+0.16 %);
    eq. (4) gives 6.368 m (-3.0 %).  For every equivalent cone the frontal part's S_1, which scales
    with the cone's own D_n^2, is larger than the disk's and the closure slightly longer (40 deg:
    6.82 m; 90 deg: 6.683 m, with eq. (6)).

    Parameters
    ----------
    base_diameter : float or array_like
        D_n [m], > 0.
    cone_angle : float or array_like
        beta_n [rad], 30-180 deg.
    sigma : float or array_like
        Cavitation number [1], in (0, 0.2].

    Returns
    -------
    float or ndarray
        Closure distance [m] from the cavitator base.
    """
    _check_common("closure_length", base_diameter=base_diameter, cone_angle=cone_angle, sigma=sigma)
    sigma = np.asarray(sigma, dtype=float)
    radius, _factor, sqrt_cx0, s_1 = _profile_parameters(base_diameter, cone_angle)
    k_1 = SECTION_EXPANSION_CONSTANT
    a = 0.25 * k_1 * sigma
    b = 0.5 * k_1 * radius * constants.CAVITY_A * sqrt_cx0
    xi_c = (b + np.sqrt(b * b + 4.0 * a * s_1)) / (2.0 * a)
    return 2.0 * radius + xi_c


# --------------------------------------------------------------------------------------------
# eqs. (9), (10): axis deformation
# --------------------------------------------------------------------------------------------
#: Constant 0.46 of eq. (9) [1] - [P] eq. (9), from the disk-cavitator approximation of its ref. [7].
LIFT_OFFSET_CONSTANT = 0.46


def lift_offset_coefficients(base_diameter, cone_angle, sigma, lift_coefficient, where="lift_offset_coefficients"):
    """Coefficients (c_0 [m], c_1 [1]) of eq. (9): ``h_f(x) = c_0 + c_1 x`` for ``x >= x_1``.

    ``h_f = -gamma c_y R_n (0.46 - sigma + 2 xbar)``, ``xbar = x / L_c`` (L_c of eq. (4)), so
    ``c_0 = -gamma c_y R_n (0.46 - sigma)`` and ``c_1 = -2 gamma c_y R_n / L_c``.
    See :func:`axis_offset_lift` for the frontal part ``x < x_1``. ``where``: the place named in
    argument errors (the public function that was called).
    """
    _check_common(where, base_diameter=base_diameter, cone_angle=cone_angle, sigma=sigma)
    check_finite("lift_coefficient", lift_coefficient, where)
    sigma = np.asarray(sigma, dtype=float)
    c_x0 = drag_coefficient_zero_sigma(safe_cone_angle(cone_angle))
    gamma = equivalent_disk_ratio(safe_cone_angle(cone_angle))
    radius = 0.5 * np.asarray(base_diameter, dtype=float)
    length = 2.0 * radius * constants.CAVITY_A * np.sqrt(c_x0) / sigma  # eq. (4)
    scale = -gamma * np.asarray(lift_coefficient, dtype=float) * radius
    return scale * (LIFT_OFFSET_CONSTANT - sigma), scale * 2.0 / length


def axis_offset_lift(x, base_diameter, cone_angle, sigma, lift_coefficient):
    """Offset h_f of the cavity axis caused by the cavitator lift, eq. (9) of [P] [m].

    Implemented::

        h_f(x) = -gamma c_y R_n (0.46 - sigma + 2 xbar),   xbar = x / L_c,   x >= x_1 = D_n  (eq. (9))
        h_f(x) = h_f(x_1) x / x_1,                                            0 <= x < x_1
        h_f(x) = 0,                                                            x < 0

    ``gamma`` of eq. (5), ``c_y = 8 F_ny / (rho V^2 pi D_n^2)`` the cavitator's own lift
    coefficient (eq. (9)), ``R_n = D_n / 2``, ``L_c`` of eq. (4).  Measured along the direction
    of the cavitator lift force (negative: the axis moves opposite to the lift).

    Choice (**assumption**, evidence in ``docs/physics-cavity.md``): eq. (9) as printed is
    non-zero at the cavitator (``-0.46 gamma c_y R_n`` at x = 0), impossible since the cavity
    springs from the cavitator edge.  It is read as the approximation of its ref. [7] for the
    cavity proper, ``x >= x_1``, with the constant term = the deflection accumulated over the
    frontal part; within the frontal part the offset is ramped linearly from 0.  Evidence:
    Logvinovich's slender-body momentum balance [L69] (transverse momentum flux
    ``rho V^2 S(x) dh/dx`` of the cavity = cavitator lift, i.e. ``dh/dx = -c_y S_n / (2 S(x))``)
    integrated over ``0..x_1`` with the profile (6) of the disk gives ``h(x_1) = -0.456 c_y R_n``,
    against the printed ``-(0.46 - sigma + 2 x_1/L_c) c_y R_n = -0.462 c_y R_n`` at sigma = 0.02.
    The sign (opposite to the lift) agrees too.  The factor gamma is the conversion to the
    equivalent disk of eq. (5): the disk of radius ``R_n / gamma`` with the same lift force has
    ``c_y^(e) = gamma^2 c_y`` and ``c_y^(e) R_n^(e) = gamma c_y R_n``.

    Parameters
    ----------
    x : float or array_like
        Distance behind the cavitator base [m].
    base_diameter : float
        D_n [m].
    cone_angle : float
        beta_n [rad], 30-180 deg.
    sigma : float
        Cavitation number [1], in (0, 0.2].
    lift_coefficient : float
        Cavitator lift coefficient c_y [1] (signed, along the reference lift direction).

    Returns
    -------
    float or ndarray
        h_f [m] along the lift direction.
    """
    check_finite("x", x, "axis_offset_lift")
    c_0, c_1 = lift_offset_coefficients(base_diameter, cone_angle, sigma, lift_coefficient, "axis_offset_lift")
    x = np.asarray(x, dtype=float)
    x_1 = np.asarray(base_diameter, dtype=float)
    h_main = c_0 + c_1 * x
    h_front = (c_0 + c_1 * x_1) * np.maximum(x, 0.0) / x_1
    h = np.where(x < x_1, h_front, h_main)
    return h[()] if np.ndim(h) == 0 else h


def gravity_offset_coefficient(speed, sigma, gravity=constants.GRAVITY, where="gravity_offset_coefficient"):
    """c_g [1/m] with ``h_g(x) = c_g x^2``: ``c_g = (1 + sigma) g / (3 V^2)`` (eq. (10)). ``where``: the
    place named in argument errors (the public function that was called)."""
    check_positive("speed", speed, where, "m/s")
    check_range("sigma", sigma, 0.0, SIGMA_MAX, where, "", low_inclusive=False)
    check_positive("gravity", gravity, where, "m/s^2")
    speed = np.asarray(speed, dtype=float)
    return (1.0 + np.asarray(sigma, dtype=float)) * np.asarray(gravity, dtype=float) / (3.0 * speed * speed)


def axis_offset_gravity(x, speed, sigma, gravity=constants.GRAVITY):
    """Upward offset h_g of the cavity axis caused by buoyancy (gravity), eq. (10) of [P] [m].

    Printed: ``h_g = L_c (1 + sigma) xbar^2 / (3 Fr_l^2)``, ``xbar = x / L_c``,
    ``Fr_l = V / sqrt(g L_c)``; in dimensional form (L_c cancels, [derived])::

        h_g(x) = (1 + sigma) g x^2 / (3 V^2).

    Positive upwards (+y_E, docs/architecture.md): the cavity axis floats up.  Zero for x < 0.

    Parameters
    ----------
    x : float or array_like
        Distance behind the cavitator base [m].
    speed : float
        Cavitator speed V [m/s], > 0.
    sigma : float
        Cavitation number [1], in (0, 0.2].
    gravity : float
        g [m/s^2], default :data:`supercav_fmu.constants.GRAVITY`.

    Returns
    -------
    float or ndarray
        h_g [m], >= 0.
    """
    check_finite("x", x, "axis_offset_gravity")
    c_g = gravity_offset_coefficient(speed, sigma, gravity, "axis_offset_gravity")
    x = np.maximum(np.asarray(x, dtype=float), 0.0)
    h = c_g * x * x
    return h[()] if np.ndim(h) == 0 else h
