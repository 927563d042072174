"""Cone and disk cavitators: force coefficients and forces.

Equations of the paper [P] (Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles
with cone cavitators"): (1) lift, (2) lift slope, (3) drag of the inclined cone, (5) equivalent disk,
(11) drag with skin friction, (12) Reichardt's sigma correction, (13) c_x0(beta_n), (14)-(15)
efficiency as a control.

All angles in radians, all other quantities SI. The disk is the cone of angle pi (180 deg) and takes
the same code path. Three corrections of the printed text, each with its evidence in
``docs/physics-cavitator.md``:

* **Eq. (2), sign of the cubic term.** The text prints ``+2.05e-7 beta^3``; with it eq. (2) gives
  c_y0^delta(90 deg) = +0.254 and no root at 86.85 deg, against Table 1 (-0.044) and the text
  (beta_cr = 86.85 deg). With ``-2.05e-7 beta^3`` every Table 1 cone value (30-150 deg) is
  reproduced to 3 decimals and the root is 86.8505 deg. A minus sign lost in the PDF extraction.
* **Disk lift slope.** At 180 deg the cubic gives -0.7904, while the paper uses the disk's own value
  c_y0^delta = -0.783 [P] section 2 (citing its ref. [1], Logvinovich): Table 1's disk column and
  the text's |mu_disk| = 0.946 = 0.783 / 0.8275 (from which 65.4 deg, +41.5 % and x4.4 follow).
  So the disk (beta = pi) uses :data:`DISK_LIFT_SLOPE_ZERO_SIGMA`; cones use the cubic. The slope
  has a step of 0.0074 (0.9 %) at the disk end, the residual of the paper's cubic fit there.
* **Disk skin friction.** The friction term c_f / sin(beta/2) of eq. (11) is the cone's lateral
  (generatrix) surface. A disk has no lateral wetted surface: its only wetted face is normal to the
  flow, where the wall shear is radial and integrates to zero axial force by symmetry. The disk
  therefore has no friction term, as in the disk column of Table 2 (which, at face value, uses the
  classical Reichardt c_x = 0.82 (1 + sigma); the model keeps eq. (13)'s 0.8275, consistent with
  eq. (5) and Table 1: +0.96 % against Table 2, inside its 1 % tolerance).

References
----------
[P]   the paper, ``shared/seed/000_0d79225a8f5f3f9b.txt``.
[S]   H. Schlichting, Boundary-Layer Theory (see :mod:`supercav_fmu.friction`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from scipy.optimize import brentq

from . import constants, frames
from .checks import ParameterError, RangeError, check_finite, check_positive, check_range, check_scalars
from .fast_paths import finite_vector, jitable
from .frames import cavitator_axis_components
from .friction import FORMULAS, VALID_REYNOLDS, formula_kernel, skin_friction_coefficient

#: Validity of eq. (13): 30 deg <= beta_n <= 180 deg [P] section 3; the same range is used for eqs.
#: (1)-(2), as the paper's Tables 1-3 do, although [P] section 4 warns that below beta_n = 40 deg the
#: measured c_ny(delta) becomes non-monotonic (detachment moving to the leeward side) and "formulae
#: (1), (2) may not be applied": results at 30-40 deg are the formulas', not a validated range.
CONE_ANGLE_MIN = math.radians(30.0)
CONE_ANGLE_MAX = math.pi
#: Validity of eq. (1): |delta| <= 20 deg [P] section 2.
ROTARY_ANGLE_MAX = math.radians(20.0)
#: Lift-slope derivative of the disk at sigma = 0 [1/rad] - [P] section 2 ("the cone degenerates
#: into a disk with c_y0^delta = 0.783", citing its ref. [1]); negative: a disk turned nose up
#: lifts down (docs/architecture.md). Used at beta_n = pi only (see the module docstring).
DISK_LIFT_SLOPE_ZERO_SIGMA = -0.783
#: Upper bound accepted for the cavitation number [1]. ASSUMPTION: a guard, not a literature limit;
#: Reichardt's c_x0 (1 + sigma), eq. (12), is a small-sigma law and the paper uses sigma <= 0.05.
SIGMA_MAX = 1.0
#: Policies for arguments outside a formula's validity.
#: "extrapolate": eqs. (1) and (3) continued beyond |delta| = 20 deg (sigma and Re clipped as with
#: "clip"); used by the balancing of cone angles near beta_cr, where the paper's Table 3 itself goes
#: to 24.7 deg (80 deg) and -65.1 deg (90 deg). No physics is claimed there.
OUT_OF_RANGE_POLICIES = ("raise", "clip", "extrapolate")
#: Default skin-friction formula of eq. (11) (why: :mod:`supercav_fmu.friction`).
DEFAULT_FRICTION = "prandtl-schlichting"

_DEG_TOLERANCE = 1e-9  # [deg] round-off allowance of the cone-angle range check (radians(30) -> 29.999...)
_DISK_TOLERANCE = 1e-9  # [rad] a cone angle within this of pi is the disk


# --------------------------------------------------------------------------------------------
# argument handling
# --------------------------------------------------------------------------------------------

def _cone_angle_deg(cone_angle, where):
    """Check beta_n in [30, 180] deg (with round-off allowance); return it in degrees, clipped."""
    degrees = np.degrees(np.asarray(cone_angle, dtype=float))
    check_range("cone_angle", degrees, 30.0 - _DEG_TOLERANCE, 180.0 + _DEG_TOLERANCE, where, "deg")
    return np.clip(degrees, 30.0, 180.0)


def _is_disk(cone_angle):
    return np.abs(np.asarray(cone_angle, dtype=float) - math.pi) <= _DISK_TOLERANCE


def _check_policy(on_out_of_range, where):
    if on_out_of_range not in OUT_OF_RANGE_POLICIES:
        raise ParameterError(f"{where}: on_out_of_range = {on_out_of_range!r} is not one of "
                             f"{list(OUT_OF_RANGE_POLICIES)}")


def _rotary_angle(delta, where, on_out_of_range, name="delta"):
    """Rotary (inclination) angle within |delta| <= 20 deg: raise, or clip to +/-20 deg."""
    _check_policy(on_out_of_range, where)
    check_finite(name, delta, where)
    delta = np.asarray(delta, dtype=float)
    if on_out_of_range == "clip":
        return np.clip(delta, -ROTARY_ANGLE_MAX, ROTARY_ANGLE_MAX)
    if on_out_of_range == "extrapolate":
        return delta
    check_range(name, np.degrees(delta), -20.0 - _DEG_TOLERANCE, 20.0 + _DEG_TOLERANCE, where, "deg")
    return delta


def _sigma(sigma, where, on_out_of_range):
    _check_policy(on_out_of_range, where)
    check_finite("sigma", sigma, where)
    sigma = np.asarray(sigma, dtype=float)
    if on_out_of_range in ("clip", "extrapolate"):
        return np.clip(sigma, 0.0, SIGMA_MAX)
    check_range("sigma", sigma, 0.0, SIGMA_MAX, where)
    return sigma


def _scalar(value):
    return float(value) if np.ndim(value) == 0 else value


# --------------------------------------------------------------------------------------------
# coefficients at sigma = 0, delta = 0
# --------------------------------------------------------------------------------------------

def drag_coefficient_zero_sigma(cone_angle):
    """Cavitation drag coefficient c_x0 of the cone at sigma = 0, eq. (13).

    c_x0 = 0.5 + 1.81 (beta/360 - 0.25) - 2 (beta/360 - 0.25)^2, beta in degrees,
    valid for 30 deg <= beta <= 180 deg ([P], approximation of the numerical calculation of its
    ref. [8]). At the disk it gives 0.8275, the constant of eq. (5).

    Parameters
    ----------
    cone_angle : float or array_like
        Full cone angle beta_n [rad].

    Returns
    -------
    float or ndarray
        c_x0 [1].
    """
    u = _cone_angle_deg(cone_angle, "drag_coefficient_zero_sigma") / 360.0 - 0.25
    return _scalar(0.5 + 1.81 * u - 2.0 * u ** 2)


def _lift_slope_cubic(cone_angle_deg):
    """Eq. (2) with the sign of the cubic term corrected (module docstring) [1/rad], beta in deg."""
    b = np.asarray(cone_angle_deg, dtype=float)
    return -2.05e-7 * b ** 3 + 1.355e-4 * b ** 2 - 3.325e-2 * b + 2.0


def lift_slope_zero_sigma(cone_angle):
    """Lift-coefficient derivative c_y0^delta with respect to the rotary angle at sigma = 0, eq. (2).

    Cones (30 deg <= beta_n < 180 deg):
    c_y0^delta = -2.05e-7 b^3 + 1.355e-4 b^2 - 3.325e-2 b + 2.0, b = beta_n in degrees, per radian
    of rotary angle. CORRECTION: the text prints ``+2.05e-7``; the minus sign is required by Table 1
    and by beta_cr = 86.85 deg (module docstring). The curve starts from the cylinder limit 2.
    Disk (beta_n = pi): :data:`DISK_LIFT_SLOPE_ZERO_SIGMA` = -0.783, the value [P] takes from its
    ref. [1] (the cubic would give -0.7904).

    Parameters
    ----------
    cone_angle : float or array_like
        Full cone angle beta_n [rad].

    Returns
    -------
    float or ndarray
        c_y0^delta [1/rad]; positive for sharp cones, negative beyond beta_cr (and for the disk).
    """
    degrees = _cone_angle_deg(cone_angle, "lift_slope_zero_sigma")
    return _scalar(np.where(_is_disk(cone_angle), DISK_LIFT_SLOPE_ZERO_SIGMA, _lift_slope_cubic(degrees)))


def equivalent_disk_ratio(cone_angle):
    """gamma = sqrt(0.8275 / c_x0(beta_n)) = D_n / D_n^(e), eq. (5).

    The base diameter of the cone equivalent to a disk of diameter D_n^(e) is D_n = gamma D_n^(e)
    (cavities of equal main dimensions when D_n sqrt(c_x0) = const, [P] section 3).
    """
    _cone_angle_deg(cone_angle, "equivalent_disk_ratio")
    return _scalar(np.sqrt(constants.DISK_DRAG_COEFFICIENT_ZERO_SIGMA / drag_coefficient_zero_sigma(cone_angle)))


def base_diameter_for_equivalent_disk(equivalent_disk_diameter, cone_angle):
    """Base diameter D_n = gamma D_n^(e) of the cone equivalent to a disk, eq. (5) [m].

    Parameters
    ----------
    equivalent_disk_diameter : float or array_like
        Diameter D_n^(e) of the equivalent disk cavitator [m].
    cone_angle : float or array_like
        beta_n [rad].
    """
    check_positive("equivalent_disk_diameter", equivalent_disk_diameter,
                   "base_diameter_for_equivalent_disk", "m")
    _cone_angle_deg(cone_angle, "base_diameter_for_equivalent_disk")
    return _scalar(np.asarray(equivalent_disk_diameter, dtype=float) * equivalent_disk_ratio(cone_angle))


def generatrix_length(base_diameter, cone_angle):
    """Length of the cone generatrix l = R_n / sin(beta_n / 2) [m] (geometry; the length of the
    Reynolds number of eq. (11)). For the disk, l = R_n.

    Parameters
    ----------
    base_diameter : float or array_like
        D_n [m].
    cone_angle : float or array_like
        beta_n [rad].
    """
    check_positive("base_diameter", base_diameter, "generatrix_length", "m")
    _cone_angle_deg(cone_angle, "generatrix_length")
    return _scalar(0.5 * np.asarray(base_diameter, dtype=float) / np.sin(0.5 * np.asarray(cone_angle, dtype=float)))


def efficiency(cone_angle):
    """Efficiency of the cavitator as a control, mu = c_y0^delta / c_x0, eq. (15) [1/rad].

    Eq. (14): for cones equivalent to one disk, the lift per rotary angle is proportional to mu.
    """
    _cone_angle_deg(cone_angle, "efficiency")
    return _scalar(lift_slope_zero_sigma(cone_angle) / drag_coefficient_zero_sigma(cone_angle))


def efficiency_relative_to_disk(cone_angle):
    """|mu(beta_n)| / |mu(pi)|: the control efficiency of a cone against the equivalent disk,
    eqs. (14)-(15) [1]. [P] section 4 prints 1.415 at 60 deg ("+41.5 %") and 4.4 at 40 deg; these
    formulas give 1.41378 and 4.39618 (tests/acceptance, docs/physics-cavitator.md section 5)."""
    _cone_angle_deg(cone_angle, "efficiency_relative_to_disk")
    return _scalar(np.abs(efficiency(cone_angle)) / abs(efficiency(math.pi)))


def critical_cone_angle():
    """Critical cone angle beta_cr where c_y0^delta = 0, root of eq. (2) by Brent's method [rad].

    [P] section 3 states 86.85 deg. The root is searched in [30 deg, 179 deg], where the cubic
    changes sign once.
    """
    return brentq(lambda beta: float(_lift_slope_cubic(math.degrees(beta))),
                  CONE_ANGLE_MIN, math.radians(179.0), xtol=1e-14)


def efficiency_crossover_angle():
    """Cone angle below which a cone is a more efficient control than the equivalent disk [rad].

    Root of |mu(beta)| = |mu(pi)| (eq. 15) in [30 deg, beta_cr], by Brent's method. [P] section 4
    states 65.4 deg. |mu| falls monotonically from 7.8 at 30 deg to 0 at beta_cr.
    """
    disk = abs(efficiency(math.pi))
    return brentq(lambda beta: abs(efficiency(beta)) - disk, CONE_ANGLE_MIN, critical_cone_angle(),
                  xtol=1e-14)


# --------------------------------------------------------------------------------------------
# coefficients at sigma, delta
# --------------------------------------------------------------------------------------------

def lift_coefficient(cone_angle, sigma, delta, on_out_of_range="raise"):
    """Lift coefficient of the inclined cavitator, c_y = c_y0^delta (1 + sigma) delta, eq. (1).

    Parameters
    ----------
    cone_angle : float or array_like
        beta_n [rad].
    sigma : float or array_like
        Cavitation number [1], 0 <= sigma <= :data:`SIGMA_MAX`.
    delta : float or array_like
        Inclination of the cavitator axis to the flow [rad], |delta| <= 20 deg ([P] eq. 1).
    on_out_of_range : {"raise", "clip", "extrapolate"}
        "raise" (default): :class:`ParameterError` outside the validity. "clip": delta is clipped to
        +/-20 deg and sigma to [0, SIGMA_MAX], so that c_y saturates (EXTRAPOLATION policy for
        transients of the vehicle simulation; no physics is claimed beyond 20 deg). "extrapolate":
        eq. (1) continued linearly beyond 20 deg, sigma (and Re) still clipped silently as with "clip"
        (the balancing near beta_cr, where Table 3 itself goes to 24.7 and -65.1 deg).

    Returns
    -------
    float or ndarray
        c_y [1], referred to the base area pi D_n^2 / 4 and q = rho V^2 / 2.
    """
    where = "lift_coefficient"
    _cone_angle_deg(cone_angle, where)
    delta = _rotary_angle(delta, where, on_out_of_range)
    sigma = _sigma(sigma, where, on_out_of_range)
    return _scalar(lift_slope_zero_sigma(cone_angle) * (1.0 + sigma) * delta)


def pressure_drag_coefficient(cone_angle, sigma, on_out_of_range="raise"):
    """Cavitation (pressure) drag coefficient at delta = 0, c_x1 = c_x0 (1 + sigma), eq. (12)
    (Reichardt's law) [1]."""
    _cone_angle_deg(cone_angle, "pressure_drag_coefficient")
    sigma = _sigma(sigma, "pressure_drag_coefficient", on_out_of_range)
    return _scalar(drag_coefficient_zero_sigma(cone_angle) * (1.0 + sigma))


def friction_drag_coefficient(cone_angle, reynolds, friction=DEFAULT_FRICTION, on_out_of_range="raise"):
    """Skin-friction part of the cavitator drag coefficient, c_f(Re) / sin(beta_n / 2), eq. (11) [1].

    Referred to the base area: c_f acts on the lateral area S_n / sin(beta_n/2) of the cone. The
    disk (beta_n = pi) has no lateral surface and gets 0 (module docstring).

    Parameters
    ----------
    cone_angle : float or array_like
        beta_n [rad].
    reynolds : float or array_like
        Reynolds number on the generatrix, Re = V l / nu, l = :func:`generatrix_length` [1].
    friction : str
        Formula of :func:`supercav_fmu.friction.skin_friction_coefficient`.
    on_out_of_range : {"raise", "clip", "extrapolate"}
        "clip" and "extrapolate" evaluate c_f at Re clipped into the formula's validity range.
    """
    where = "friction_drag_coefficient"
    _check_policy(on_out_of_range, where)
    _cone_angle_deg(cone_angle, where)
    if friction not in VALID_REYNOLDS:
        raise ParameterError(f"{where}: friction = {friction!r} is not one of {list(VALID_REYNOLDS)}")
    check_finite("reynolds", reynolds, where)
    if on_out_of_range in ("clip", "extrapolate"):
        reynolds = np.clip(np.asarray(reynolds, dtype=float), *VALID_REYNOLDS[friction])
    else:
        check_range("reynolds", reynolds, *VALID_REYNOLDS[friction], where)
    c_f = skin_friction_coefficient(reynolds, friction)
    half = 0.5 * np.asarray(cone_angle, dtype=float)
    return _scalar(np.where(_is_disk(cone_angle), 0.0, c_f / np.sin(half)))


def drag_coefficient(cone_angle, sigma, delta, reynolds=None, friction=DEFAULT_FRICTION,
                     on_out_of_range="raise"):
    """Drag coefficient of the inclined cavitator, eqs. (3), (11), (12).

    c_x = c_x0 (1 + sigma)            (12, Reichardt)
        + c_y(delta) sin(delta)       (3), c_y of eq. (1)
        + c_f(Re) / sin(beta_n / 2)   (11), only when ``reynolds`` is given; 0 for the disk.

    ASSUMPTION: the friction term of eq. (11), stated at delta = 0, is kept unchanged at delta != 0
    (the paper gives no inclination dependence for it).

    Parameters
    ----------
    cone_angle : float or array_like
        beta_n [rad].
    sigma : float or array_like
        Cavitation number [1].
    delta : float or array_like
        Inclination to the flow [rad], |delta| <= 20 deg.
    reynolds : float or array_like or None
        Reynolds number on the generatrix; None: no skin friction (pure eqs. 3 and 12).
    friction : str
        Skin-friction formula (:mod:`supercav_fmu.friction`).
    on_out_of_range : {"raise", "clip", "extrapolate"}
        See :func:`lift_coefficient`.

    Returns
    -------
    float or ndarray
        c_x [1], referred to pi D_n^2 / 4 and rho V^2 / 2; even in delta.
    """
    where = "drag_coefficient"
    _cone_angle_deg(cone_angle, where)
    delta = _rotary_angle(delta, where, on_out_of_range)
    sigma = _sigma(sigma, where, on_out_of_range)
    c_y = lift_slope_zero_sigma(cone_angle) * (1.0 + sigma) * delta
    c_x = pressure_drag_coefficient(cone_angle, sigma) + c_y * np.sin(delta)
    if reynolds is not None:
        if on_out_of_range == "raise":  # the range error names this function (it named the inner one)
            check_finite("reynolds", reynolds, where)
            check_range("reynolds", reynolds, *VALID_REYNOLDS.get(friction, (-math.inf, math.inf)), where)
        c_x = c_x + friction_drag_coefficient(cone_angle, reynolds, friction, on_out_of_range)
    return _scalar(c_x)


def generatrix_reynolds(base_diameter, cone_angle, speed, kinematic_viscosity):
    """Reynolds number on the cone generatrix, Re = V l / nu, l = R_n / sin(beta_n/2) ([P] eq. 11) [1]."""
    check_positive("base_diameter", base_diameter, "generatrix_reynolds", "m")
    _cone_angle_deg(cone_angle, "generatrix_reynolds")
    check_range("speed", speed, 0.0, math.inf, "generatrix_reynolds", "m/s")
    check_positive("kinematic_viscosity", kinematic_viscosity, "generatrix_reynolds", "m^2/s")
    return _scalar(np.asarray(speed, dtype=float) * generatrix_length(base_diameter, cone_angle)
                   / kinematic_viscosity)


class ZeroRotationDrag(NamedTuple):
    """Cavitator drag at delta = 0, eq. (11) [N]."""

    total: float
    """F_nx = F_nx1 + F_nx2 [N]."""
    pressure: float
    """F_nx1, cavitation (pressure) drag q S_n c_x0 (1 + sigma) [N]."""
    friction: float
    """F_nx2, skin-friction drag q S_n c_f / sin(beta_n / 2) [N] (0 for the disk)."""


def cavitator_drag_zero_rotation(base_diameter, cone_angle, speed, sigma, water,
                                 friction=DEFAULT_FRICTION):
    """Drag of the cavitator at zero rotary angle, F_nx = F_nx1 + F_nx2, eq. (11).

    F_nx = (rho V^2 / 2) (pi D_n^2 / 4) (c_x0 (1 + sigma) + c_f(Re) / sin(beta_n / 2)),
    Re = V l / nu on the generatrix l = R_n / sin(beta_n / 2).

    Parameters
    ----------
    base_diameter : float
        D_n [m].
    cone_angle : float
        beta_n [rad].
    speed : float
        V [m/s], > 0.
    sigma : float
        Cavitation number [1].
    water : Water
        Density and kinematic viscosity.
    friction : str
        Skin-friction formula.

    Returns
    -------
    ZeroRotationDrag
        (total, pressure, friction) [N].
    """
    where = "cavitator_drag_zero_rotation"
    check_scalars(where, base_diameter=base_diameter, cone_angle=cone_angle, speed=speed, sigma=sigma)
    check_positive("speed", speed, where, "m/s")
    check_positive("base_diameter", base_diameter, where, "m")
    _cone_angle_deg(cone_angle, where)
    _sigma(sigma, where, "raise")
    dynamic_pressure_times_area = water.dynamic_pressure(speed) * 0.25 * math.pi * base_diameter ** 2
    reynolds = generatrix_reynolds(base_diameter, cone_angle, speed, water.kinematic_viscosity)
    pressure = float(dynamic_pressure_times_area * pressure_drag_coefficient(cone_angle, sigma))
    skin = float(dynamic_pressure_times_area * friction_drag_coefficient(cone_angle, reynolds, friction))
    return ZeroRotationDrag(pressure + skin, pressure, skin)


# --------------------------------------------------------------------------------------------
# the cavitator in 3-D
# --------------------------------------------------------------------------------------------

def cavitator_axis(delta_z, delta_y):
    """Unit vector of the cavitator axis in body axes, e_n = R_y(delta_y) R_z(delta_z) x_b.

    docs/architecture.md: delta_z > 0 turns the cavitator nose up (+y_b), delta_y > 0 turns it to
    port (-z_b). Same kernel and checks as :func:`supercav_fmu.frames.cavitator_axis`.

    Parameters
    ----------
    delta_z, delta_y : float
        Rotary angles [rad], finite.

    Returns
    -------
    ndarray, shape (3,)
        e_n in body axes [1], unit length.

    Raises
    ------
    ParameterError
        For a nan, an infinite or a non-scalar angle (before the review of 2026-12-12: a nan gave a nan axis,
        an inf "math domain error", an array a TypeError).
    """
    return frames.cavitator_axis(delta_z, delta_y)


@dataclass(frozen=True)
class CavitatorLoads:
    """Force on the cavitator, split as the paper does (all vectors in body axes).

    Attributes
    ----------
    force : ndarray (3,)
        F = drag * drag_direction + lift * lift_direction [N].
    drag : float
        q S_n c_x [N], along ``drag_direction`` (positive: opposes the motion).
    lift : float
        q S_n c_y [N], signed, along ``lift_direction``.
    drag_direction : ndarray (3,)
        -v_hat, v_hat the direction of motion of the cavitator relative to the water.
    lift_direction : ndarray (3,)
        Unit component of the cavitator axis normal to v_hat; the zero vector when the axis is
        aligned with the flow (then the lift is 0).
    inclination : float
        delta, angle between the cavitator axis and v_hat [rad] (>= 0; as used in the coefficients,
        i.e. after clipping under the "clip" policy).
    drag_coefficient, lift_coefficient : float
        c_x (eqs. 3, 11, 12) and c_y (eq. 1) [1].
    reynolds : float
        Reynolds number on the generatrix [1].
    """

    force: np.ndarray
    drag: float
    lift: float
    drag_direction: np.ndarray
    lift_direction: np.ndarray
    inclination: float
    drag_coefficient: float
    lift_coefficient: float
    reynolds: float


class Cavitator:
    """A cone (or disk, cone_angle = pi) cavitator of fixed base diameter.

    Parameters
    ----------
    base_diameter : float
        D_n [m].
    cone_angle : float
        beta_n [rad], 30 deg ... 180 deg; mutable (cavity control by the cone angle, [P] section 9).
    friction : str
        Skin-friction formula of eq. (11) (:mod:`supercav_fmu.friction`).
    on_out_of_range : {"raise", "clip", "extrapolate"}
        Policy when the inclination exceeds 20 deg, sigma leaves [0, SIGMA_MAX] or Re leaves the
        friction formula's range. "raise" (default), "clip" (coefficients saturate at the bound;
        for transients of the vehicle simulation) or "extrapolate" (eqs. (1), (3) continued beyond
        20 deg, sigma and Re clipped); see :func:`lift_coefficient`.
    """

    def __init__(self, base_diameter, cone_angle, friction=DEFAULT_FRICTION, on_out_of_range="raise"):
        where = "Cavitator"
        check_positive("base_diameter", base_diameter, where, "m")
        _check_policy(on_out_of_range, where)
        if friction not in VALID_REYNOLDS:
            raise ParameterError(f"{where}: friction = {friction!r} is not one of {list(VALID_REYNOLDS)}")
        self._base_diameter = float(base_diameter)
        self._base_area = 0.25 * math.pi * self._base_diameter ** 2  # S_n, cached (fixed diameter)
        self.friction = friction
        self.on_out_of_range = on_out_of_range
        self._reynolds_range = VALID_REYNOLDS[friction]
        self.cone_angle = cone_angle

    @classmethod
    def equivalent_to_disk(cls, equivalent_disk_diameter, cone_angle, **kwargs):
        """The cone equivalent (eq. 5) to a disk of diameter ``equivalent_disk_diameter`` [m]."""
        return cls(base_diameter_for_equivalent_disk(equivalent_disk_diameter, cone_angle), cone_angle, **kwargs)

    @property
    def cone_angle(self) -> float:
        """beta_n [rad]."""
        return self._cone_angle

    @cone_angle.setter
    def cone_angle(self, value):
        if value == getattr(self, "_cone_angle", None):
            return  # fast path (the time loop sets the same valid angle at every stage)
        _cone_angle_deg(value, "Cavitator.cone_angle")
        beta = float(min(max(float(value), CONE_ANGLE_MIN), CONE_ANGLE_MAX))
        if beta == getattr(self, "_cone_angle", None):
            return
        self._cone_angle = beta
        # per-angle coefficients, cached for the time loop (same formulas as the module functions)
        self._c_x0 = float(drag_coefficient_zero_sigma(beta))
        self._c_y0_delta = float(lift_slope_zero_sigma(beta))
        self._generatrix_length = float(generatrix_length(self.base_diameter, beta))
        self._friction_factor = 0.0 if _is_disk(beta) else 1.0 / math.sin(0.5 * beta)

    @property
    def base_diameter(self) -> float:
        """D_n [m] (fixed; build a new Cavitator for another diameter)."""
        return self._base_diameter

    @property
    def is_disk(self) -> bool:
        return bool(_is_disk(self._cone_angle))

    @property
    def base_area(self) -> float:
        """S_n = pi D_n^2 / 4 [m^2]."""
        return self._base_area

    @property
    def generatrix_length(self) -> float:
        """l = R_n / sin(beta_n / 2) [m]."""
        return self._generatrix_length

    def drag_zero_rotation(self, speed, sigma, water) -> ZeroRotationDrag:
        """Eq. (11) at this cavitator (see :func:`cavitator_drag_zero_rotation`)."""
        return cavitator_drag_zero_rotation(self.base_diameter, self._cone_angle, speed, sigma, water,
                                            self.friction)

    def loads(self, velocity_rel_water, sigma, delta_z, delta_y, water) -> CavitatorLoads:
        """Drag, lift and their directions for an arbitrary inflow (docs/architecture.md).

        F = q S_n [ -c_x(delta) v_hat + c_y(delta) e_perp ], q = rho |v|^2 / 2, v_hat = v / |v|,
        delta = angle(e_n, v_hat), e_perp the unit component of e_n normal to v_hat,
        c_y of eq. (1), c_x of eqs. (3), (11), (12) with Re = |v| l / nu.

        Parameters
        ----------
        velocity_rel_water : array_like (3,)
            Velocity of the cavitator relative to the water, in body axes [m/s]
            (forward motion: about (+V, 0, 0)).
        sigma : float
            Cavitation number [1].
        delta_z, delta_y : float
            Rotary angles of the cavitator relative to the body [rad] (docs/architecture.md).
        water : Water

        Returns
        -------
        CavitatorLoads
            All zero when the velocity is zero.
        """
        where = "Cavitator.loads"
        velocity = np.asarray(velocity_rel_water, dtype=float)
        if velocity.shape != (3,):
            raise ParameterError(f"{where}: velocity_rel_water has shape {velocity.shape}, expected (3,)")
        if not finite_vector(velocity):  # cheap test first; the full check raises the standard message
            check_finite("velocity_rel_water", velocity, where)
        vx, vy, vz = velocity.tolist()
        (fx, fy, fz, drag, lift, dx, dy, dz, lx, ly, lz, inclination, c_x, c_y,
         reynolds) = self.loads_kernel(vx, vy, vz, sigma, delta_z, delta_y, float(water.density),
                                       float(water.kinematic_viscosity))
        return CavitatorLoads(np.array((fx, fy, fz)), drag, lift, np.array((dx, dy, dz)), np.array((lx, ly, lz)),
                              inclination, c_x, c_y, reynolds)

    def loads_kernel(self, vx, vy, vz, sigma, delta_z, delta_y, density, kinematic_viscosity):
        """Kernel of :meth:`loads` on floats: :func:`cavitator_loads_kernel` with this cavitator's
        :meth:`kernel_parameters` (the velocity components must be finite, the caller's data).

        Returns
        -------
        tuple of 15 floats
            force (3), drag, lift, drag direction (3), lift direction (3), inclination, c_x, c_y,
            Reynolds number (the fields of :class:`CavitatorLoads`, vectors as components).
        """
        return cavitator_loads_kernel(vx, vy, vz, float(sigma), float(delta_z), float(delta_y), density,
                                      kinematic_viscosity, *self.kernel_parameters())

    def kernel_parameters(self) -> tuple:
        """The cone-angle-dependent constants and the options, in the order of the last arguments of
        :func:`cavitator_loads_kernel`: (c_x0, c_y0^delta, generatrix length, friction factor,
        base area, friction formula, Reynolds validity range (low, high), on_out_of_range)."""
        return cavitator_parameters_from_values(self.kernel_values())

    def kernel_values(self) -> np.ndarray:
        """:meth:`kernel_parameters` as a float array (names as their indices in
        ``friction.FORMULAS`` and :data:`OUT_OF_RANGE_POLICIES`): the form compiled entry points take."""
        low, high = self._reynolds_range
        return np.array((self._c_x0, self._c_y0_delta, self._generatrix_length, self._friction_factor,
                         self.base_area, FORMULAS.index(self.friction), low, high,
                         OUT_OF_RANGE_POLICIES.index(self.on_out_of_range)), dtype=float)

    def force(self, velocity_rel_water, sigma, delta_z, delta_y, water) -> np.ndarray:
        """Force vector on the cavitator in body axes [N] (see :meth:`loads`)."""
        return self.loads(velocity_rel_water, sigma, delta_z, delta_y, water).force

    def __repr__(self):
        return (f"Cavitator(base_diameter={self.base_diameter!r}, cone_angle={self._cone_angle!r}, "
                f"friction={self.friction!r}, on_out_of_range={self.on_out_of_range!r})")


@jitable
def cavitator_loads_kernel(vx, vy, vz, sigma, delta_z, delta_y, density, kinematic_viscosity, c_x0, c_y0_delta,
                           generatrix_length, friction_factor, base_area, friction, reynolds_low, reynolds_high,
                           on_out_of_range):
    """Kernel of :meth:`Cavitator.loads` on floats (the time loop's fast path; compiled there).

    The velocity components must be finite (the caller's data); delta_z, delta_y and sigma are
    checked here as in :meth:`Cavitator.loads` (float comparisons; the policy ``on_out_of_range``
    applies outside the validity; :class:`~supercav_fmu.checks.RangeError` with the messages of the
    checked functions). The cone-angle constants come from :meth:`Cavitator.kernel_parameters`.

    Returns
    -------
    tuple of 15 floats
        As :meth:`Cavitator.loads_kernel`.
    """
    where = "Cavitator.loads"
    if not (math.isfinite(delta_z) and math.isfinite(delta_y)):
        if not math.isfinite(delta_z):
            raise RangeError("delta_z", delta_z, -math.inf, math.inf, where, "")
        raise RangeError("delta_y", delta_y, -math.inf, math.inf, where, "")
    if not 0.0 <= sigma <= SIGMA_MAX:  # outside the validity: the policy (cavitator._sigma)
        if not math.isfinite(sigma) or on_out_of_range == "raise":
            raise RangeError("sigma", sigma, 0.0, SIGMA_MAX, where, "")
        sigma = min(max(sigma, 0.0), SIGMA_MAX)
    speed = math.sqrt(vx * vx + vy * vy + vz * vz)
    if speed == 0.0:
        return (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    hx, hy, hz = vx / speed, vy / speed, vz / speed  # v_hat
    # cavitator axis e_n = R_y(delta_y) R_z(delta_z) x_b (frames.cavitator_axis)
    ax, ay, az = cavitator_axis_components(delta_z, delta_y)
    along = ax * hx + ay * hy + az * hz
    nx, ny, nz = ax - along * hx, ay - along * hy, az - along * hz  # |normal| = sin(delta)
    sin_delta = math.sqrt(nx * nx + ny * ny + nz * nz)
    inclination = math.atan2(sin_delta, along)
    if inclination > ROTARY_ANGLE_MAX:  # the policy of cavitator._rotary_angle
        if on_out_of_range == "clip":
            inclination = ROTARY_ANGLE_MAX
        elif on_out_of_range == "raise" and math.degrees(inclination) > 20.0 + _DEG_TOLERANCE:
            raise RangeError("inclination", math.degrees(inclination), -20.0 - _DEG_TOLERANCE,
                             20.0 + _DEG_TOLERANCE, where, "deg")
    if sin_delta > 0.0:
        lx, ly, lz = nx / sin_delta, ny / sin_delta, nz / sin_delta
    else:
        lx = ly = lz = 0.0
    reynolds = speed * generatrix_length / kinematic_viscosity
    if friction_factor == 0.0:
        c_f = 0.0  # disk: no lateral surface
    elif reynolds_low <= reynolds <= reynolds_high:
        c_f = formula_kernel(friction, reynolds)
    elif on_out_of_range == "clip" or on_out_of_range == "extrapolate":
        c_f = formula_kernel(friction, min(max(reynolds, reynolds_low), reynolds_high))
    else:  # the error of skin_friction_coefficient
        raise RangeError("reynolds", reynolds, reynolds_low, reynolds_high, "skin_friction_coefficient", "")
    factor = 1.0 + sigma
    c_y = c_y0_delta * factor * inclination  # eq. (1)
    c_x = c_x0 * factor + c_y * math.sin(inclination) + c_f * friction_factor  # (12), (3), (11)
    q_area = 0.5 * density * speed * speed * base_area
    drag, lift = q_area * c_x, q_area * c_y
    # F = -drag v_hat + lift e_perp
    return (-drag * hx + lift * lx, -drag * hy + lift * ly, -drag * hz + lift * lz, drag, lift,
            -hx, -hy, -hz, lx, ly, lz, inclination, c_x, c_y, reynolds)


@jitable
def cavitator_parameters_from_values(values):
    """The tuple of :meth:`Cavitator.kernel_parameters` from :meth:`Cavitator.kernel_values`."""
    return (values[0], values[1], values[2], values[3], values[4], FORMULAS[int(values[5])], values[6], values[7],
            OUT_OF_RANGE_POLICIES[int(values[8])])
