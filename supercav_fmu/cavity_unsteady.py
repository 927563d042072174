"""Unsteady cavity by Logvinovich's principle of independent section expansion.

[P] section 3 states that eqs. (6)-(10) "are generalized to the case of unsteady cavities using the
G. V. Logvinovich principle of independence of the cavity section expansion (see [2, 3])".  The
generalisation implemented here (physics-notes section 2, [L69]):

* Every time step the cavitator gives birth to one **section**, a plane slice of the cavity fixed
  in the water (earth frame E).  It is born ``x_1 = D_n`` behind the cavitator base, on the
  cavitator's line of motion, with the normal ``d`` = direction of motion of the cavitator at birth.
* A section expands independently of all others::

      d2S/dt2 = -k dp(t) / rho,   k = 4 pi / A^2,   dp = p_inf(depth of the section) - p_c(t),

  the depth being that of the section's birth point on the cavitator path (default; option
  ``pressure_depth="centre"`` takes the centre displaced by eqs. (9)-(10), see
  :class:`UnsteadyCavity`),

  from ``S = S_1`` (eq. (6) or (8) at ``x_1``) and ``dS/dt = (2 pi / A) R_n V sqrt(c_x0)``, all at
  birth.  With constant ``dp = sigma rho V^2 / 2`` this is eq. (7) exactly (time ``t = (x - x_1)/V``
  since birth).  The initial rate uses ``c_x0`` and **not** ``c_x0 (1 + sigma)``: eq. (7), the
  steady formula the unsteady model must reproduce, is written with ``sqrt(c_x0)``; with
  ``c_x0 (1 + sigma)`` the steady limit would differ from eq. (7) by ``sqrt(1 + sigma) - 1``
  (1 % at sigma = 0.02) in the expansion rate.
* Each step is integrated exactly for ``dp`` constant over the step (quadratic in time), with the
  cavity pressure ``p_c`` the caller passes held over the step (the vehicle's time loop and
  ``cone_control`` pass its mid-step value, extrapolated from the last two steps,
  ``ventilation.mid_step_cavity_pressure``; until 2026-12-14 the start value, a coupling of the cavity
  and its gas half a step late); only the depth of the displaced centre (``pressure_depth="centre"``)
  is taken at the middle of the step. So constant conditions on a horizontal path reproduce eq. (7)
  to round-off. An RK4 stage's query reads the sections aged by the same law to the stage's time
  (:func:`stage_cavitator`, :func:`_stage_area`).
* The frontal part ``0 <= x < x_1`` is quasi-steady: eq. (6)/(8) with the current cavitator.
* The axis of a section is displaced from its birth point by eqs. (9) (applied for x >= x_1, see
  :func:`supercav_fmu.cavity_steady.axis_offset_lift`) and (10), evaluated at the section's
  distance behind the cavitator in steady motion, ``x = x_1 + V_birth * age``, with the
  cavitator's lift coefficient, lift direction and sigma *at birth*:
  ``centre = birth_point + h_g(x) e_y + h_f(x) e_lift``.
* **Closure**: a section dies when ``S <= 0``.  The newest dead section is kept as the closing
  section (the tail marker, used to interpolate the closure point); every section older than it
  is discarded (a pinched-off piece of cavity is no longer part of the cavity).

Storage: one preallocated array ``(n_fields, 2 * max_sections)``; the living sections are the
contiguous block ``[start, end)``, oldest first.  Births append at ``end``, deaths advance
``start``; when ``end`` reaches the capacity the block is moved to the front (amortised O(1)).
No Python loop over sections anywhere.

References
----------
[P]   Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone
      cavitators" (``shared/seed``), eqs. (4)-(10).
[L69] Logvinovich, G. V., *Hydrodynamics of Free-Boundary Flows*, Naukova Dumka, Kiev, 1969.
"""

from __future__ import annotations

import math

import numpy as np

from . import cavity_steady as steady
from . import constants
from .cavitator import drag_coefficient_zero_sigma
from .checks import ParameterError, check_finite, check_positive, check_range
from .fast_paths import jit, jitable

#: k = 4 pi / A^2 of the section law [1] ([P] eq. (7), k_1; physics-notes section 2).
SECTION_EXPANSION_CONSTANT = steady.SECTION_EXPANSION_CONSTANT

#: Names of the per-section fields, in storage order (rows of the section array).
FIELD_NAMES = (
    "birth_time",            # [s]
    "birth_path",            # arc length of the cavitator path at birth [m]
    "birth_x", "birth_y", "birth_z",  # section centre on the undeformed axis, earth frame [m]
    "dir_x", "dir_y", "dir_z",        # unit direction of motion of the cavitator at birth [1]
    "speed",                 # cavitator speed at birth [m/s]
    "birth_distance",        # distance behind the cavitator base at birth, x_1 = D_n [m]
    "area",                  # S [m^2]
    "area_rate",             # dS/dt [m^2/s]
    "sigma",                 # cavitation number at birth (at the cavitator) [1]
    "lift_coefficient",      # cavitator c_y at birth [1]
    "lift_x", "lift_y", "lift_z",     # unit lift direction at birth [1]
    "offset0_x", "offset0_y", "offset0_z",  # axis offset = offset0 + x offset1 + x^2 offset2 [m]
    "offset1_x", "offset1_y", "offset1_z",  # [1]
    "offset2_x", "offset2_y", "offset2_z",  # [1/m]
    "base_diameter",         # D_n at birth [m]
    "cone_angle",            # beta_n at birth [rad]
    "plane",                 # d . birth_point [m] (plane constant)
)
_F = {name: i for i, name in enumerate(FIELD_NAMES)}
_T, _PATH = _F["birth_time"], _F["birth_path"]
_B = slice(_F["birth_x"], _F["birth_z"] + 1)
_BY = _F["birth_y"]
_D = slice(_F["dir_x"], _F["dir_z"] + 1)
_V, _X0 = _F["speed"], _F["birth_distance"]
_S, _SD = _F["area"], _F["area_rate"]
_O0 = slice(_F["offset0_x"], _F["offset0_z"] + 1)
_O1 = slice(_F["offset1_x"], _F["offset1_z"] + 1)
_O2 = slice(_F["offset2_x"], _F["offset2_z"] + 1)
_O0Y, _O1Y, _O2Y = _F["offset0_y"], _F["offset1_y"], _F["offset2_y"]
_PLANE = _F["plane"]
# single components as integer constants (compiled code reads them as constants)
_BX, _DX, _DY, _DZ = _F["birth_x"], _F["dir_x"], _F["dir_y"], _F["dir_z"]
_O0X, _O1X, _O2X = _F["offset0_x"], _F["offset1_x"], _F["offset2_x"]
_SIGMA = _F["sigma"]
_NF = len(FIELD_NAMES)

#: Names of the stored current-cavitator values (the quasi-steady frontal part).
CAVITATOR_FIELDS = ("pos_x", "pos_y", "pos_z", "dir_x", "dir_y", "dir_z", "speed",
                    "base_diameter", "cone_angle", "frontal_factor",
                    "offset0_x", "offset0_y", "offset0_z", "offset1_x", "offset1_y", "offset1_z",
                    "offset2_x", "offset2_y", "offset2_z",
                    "stage_time", "stage_acceleration", "stage_depth_gain", "stage_depth_at_centre",
                    "stage_lift_offsets", "valid")
_NC = len(CAVITATOR_FIELDS)
#: Indices of the stage fields: the query of an RK4 stage ``stage_time`` [s] after the snapshot ages every section it
#: reads by it (:func:`_stage_area`; 0 in the stored cavitator: the snapshot itself).
_C_STAGE = CAVITATOR_FIELDS.index("stage_time")
_C_ACC = CAVITATOR_FIELDS.index("stage_acceleration")
_C_GAIN = CAVITATOR_FIELDS.index("stage_depth_gain")
_C_CENTRE = CAVITATOR_FIELDS.index("stage_depth_at_centre")
#: ... and of the stage's eq. (9) axis lift (``lift_offset="current"``): with ``stage_lift_offsets`` = 1 the stage
#: copy's offset0/offset1 are those of the stage's own cavitator lift, and the query bends every section's axis by them
#: (:func:`set_stage_lift_offsets`, :func:`_stage_centre`; 0 in the stored cavitator).
_C_LIFT = CAVITATOR_FIELDS.index("stage_lift_offsets")
_C_OFFSETS = CAVITATOR_FIELDS.index("offset0_x")
#: Lengths of the stored cavitator of earlier versions' states (:meth:`UnsteadyCavity.set_state`): without the stage
#: fields (before 2026-12-14), without ``stage_lift_offsets`` (2026-12-14). Their stage fields are 0 outside a stage.
_EARLIER_CAVITATOR_LENGTHS = (CAVITATOR_FIELDS.index("stage_time") + 1, _NC - 1)

#: Where p_inf of a section is taken: "path" = at the depth of its birth point on the cavitator
#: path (default; the steady limit is eq. (7) to round-off), "centre" = at the depth of its centre
#: displaced by the axis offsets of eqs. (9)-(10).  See the class docstring.
PRESSURE_DEPTH_CHOICES = ("path", "centre")
#: Which cavitator lift bends a section's axis by eq. (9): "section" = the lift at the section's birth
#: (Logvinovich's independence principle applied to the axis deflection as to the expansion; the
#: deflection reaches the transom one transit time after the lift changes), "current" = the lift of
#: the last step for every living section (eq. (9) applied quasi-steadily along the whole axis, as the
#: steady formula reads). See the class docstring and docs/physics-cavity.md.
LIFT_OFFSET_CHOICES = ("section", "current")

_CONE_MIN = steady.CONE_ANGLE_MIN - math.radians(steady._CONE_TOLERANCE_DEG)
_CONE_MAX = steady.CONE_ANGLE_MAX + math.radians(steady._CONE_TOLERANCE_DEG)
_INF = math.inf


def _finite(value: float) -> bool:
    return -_INF < value < _INF


def _vector3(name, value, where):
    """Three floats from a sequence; ParameterError if not finite or not of length 3."""
    try:
        a, b, c = value
        a, b, c = float(a), float(b), float(c)
    except (TypeError, ValueError):
        raise ParameterError(f"{where}: {name} = {value!r} is not a 3-vector") from None
    if not (_finite(a) and _finite(b) and _finite(c)):
        check_finite(name, [a, b, c], where)
    return a, b, c


def _submerged(position, where):
    """``position`` (the checked cavitator base centre, earth frame [m]) unchanged; :class:`ParameterError`
    when it is above the free surface.

    The cavitator depth ``H = -y_E`` (docs/architecture.md) sets ``p_inf = p_atm + rho g H``, the
    hydrostatic pressure of the water, at the section born there (its sigma of eqs. (9)-(10) and its
    expansion): above the surface (H < 0) there is no water and the formula gives a pressure below the
    atmospheric one. The surface itself (H = 0, p_inf = p_atm) is valid, as for the gas balance
    (``ventilation``: depth in [0, inf) m). Before the review of 2026-12-12 such a position was accepted
    silently.
    """
    depth = -position[1]
    if not depth >= 0.0:
        raise ParameterError(f"{where}: cavitator_position = {list(position)} m is above the free surface "
                             f"y_E = 0: the cavitator depth -cavitator_position[1] = {depth!r} is outside the "
                             f"valid range [0, inf] m")
    return position


def _unit3(name, value, where):
    a, b, c = _vector3(name, value, where)
    if not math.sqrt(a * a + b * b + c * c) > 0.0:
        raise ParameterError(f"{where}: {name} = {[a, b, c]} has zero length; a direction is needed")
    return _normalised(a, b, c)


@jitable
def _normalised(a, b, c):
    """(a, b, c) / |(a, b, c)| (non-zero)."""
    norm = math.sqrt(a * a + b * b + c * c)
    return a / norm, b / norm, c / norm


@jitable
def _lift_unit(lift_coefficient, a, b, c):
    """The unit lift direction of (a, b, c) and a status: 0, or 1 when it has zero length while the
    lift coefficient is not zero (the caller raises); (0, 1, 0) for zero length and zero lift."""
    norm = math.sqrt(a * a + b * b + c * c)
    if norm > 0.0:
        return a / norm, b / norm, c / norm, 0
    if lift_coefficient != 0.0:
        return a, b, c, 1
    return 0.0, 1.0, 0.0, 0


def _scalar_positive(name, value, where, unit):
    value = float(value)
    if not (value > 0.0 and value < _INF):
        check_positive(name, value, where, unit)
    return value


def _scalar_finite(name, value, where):
    value = float(value)
    if not _finite(value):
        check_finite(name, value, where)
    return value


def _cone(value, where):
    value = float(value)
    if not (_CONE_MIN <= value <= _CONE_MAX):
        check_range("cone_angle", math.degrees(value) if _finite(value) else value, 30.0, 180.0,
                    where, "deg")
        raise ParameterError(f"{where}: cone_angle = {value!r} rad is outside [30, 180] deg")
    return float(steady.safe_cone_angle(value))


@jitable
def _section_centre(column, time):
    """Centre of a section displaced by its axis offsets, x = x_0 + V (t - t_birth) behind the
    cavitator: birth point + offset0 + x offset1 + x^2 offset2 (eqs. (9)-(10) as stored).

    ``column`` is one section (a sequence or 1-d array of the :data:`FIELD_NAMES` values) or several
    (an array (_NF, k)); returns the three components (floats or (k,) arrays).  The one formula
    behind :meth:`UnsteadyCavity.query` and :meth:`UnsteadyCavity._centres`.
    """
    x = column[_X0] + column[_V] * (time - column[_T])
    x2 = x * x
    return (column[_BX] + column[_O0X] + x * column[_O1X] + x2 * column[_O2X],
            column[_BX + 1] + column[_O0X + 1] + x * column[_O1X + 1] + x2 * column[_O2X + 1],
            column[_BX + 2] + column[_O0X + 2] + x * column[_O1X + 2] + x2 * column[_O2X + 2])


@jitable
def _stage_centre(column, cavitator, time):
    """:func:`_section_centre` as the query of ``cavitator`` reads it: with the stage's eq. (9) axis lift
    (``stage_lift_offsets``, :func:`set_stage_lift_offsets`) the lift part of the offsets (offset0, offset1) is the
    stage cavitator's, for every section, as ``lift_offset="current"`` sets them at a step's end; eq. (10)'s
    offset2 stays the section's."""
    if cavitator[_C_LIFT] == 0.0:
        return _section_centre(column, time)
    x = column[_X0] + column[_V] * (time - column[_T])
    x2 = x * x
    o = _C_OFFSETS
    return (column[_BX] + cavitator[o] + x * cavitator[o + 3] + x2 * column[_O2X],
            column[_BX + 1] + cavitator[o + 1] + x * cavitator[o + 4] + x2 * column[_O2X + 1],
            column[_BX + 2] + cavitator[o + 2] + x * cavitator[o + 5] + x2 * column[_O2X + 2])


@jitable
def set_stage_lift_offsets(stage, offsets):
    """Give a stage copy of the cavitator (:func:`stage_cavitator`) the axis-offset vectors ``offsets`` of its own
    instant (:func:`_offset_vectors` of the stage's cavitator lift, sigma and speed) and mark them for every section
    (``stage_lift_offsets``): the cavity of ``lift_offset="current"`` at that instant, where eq. (9) bends the whole
    axis with the current lift (in place; for the stage copy only, never the stored cavitator). Until 2026-12-14 the
    stages read the offsets of the step's start, held over the step: a first-order error of the time loop
    (docs/vehicle.md "The step of the section 7 runs")."""
    k = _C_OFFSETS
    for vector in offsets:
        for component in range(3):
            stage[k] = vector[component]
            k += 1
    stage[_C_LIFT] = 1.0


@jitable
def _query_point(v, cavitator, time, px, py, pz):
    """Kernel of :meth:`UnsteadyCavity.query` for one earth-frame point (floats, no checks).

    ``v`` is the block of living sections (_NF, m), oldest first; ``cavitator`` the stored current
    cavitator (:data:`CAVITATOR_FIELDS`). Returns ``(radius, centre (3), axis (3), path (3))`` as
    ten floats (the method's docstring says what each is).
    """
    return _query_point_from(v, cavitator, time, px, py, pz, v.shape[1] - 1)


@jitable
def _query_point_from(v, cavitator, time, px, py, pz, first):
    """:func:`_query_point` with the search for the point's section starting at section ``first``
    (``m - 1``, the newest, in :func:`_query_point`).

    The result is the same as :func:`_query_point`'s whenever the point lies behind the plane of
    every section newer than ``first`` (eta >= 0 there), which :func:`_disc_search_start` ensures for
    the points of a body section; for any other ``first`` it is undefined.
    """
    m = v.shape[1]
    # the plane distance eta = d . (b - p) of the point to each section (> 0: behind the plane);
    # the first section, from the newest, with the point ahead of it (eta < 0)
    j = first
    eta_j = 0.0
    while j >= 0:
        eta_j = v[_PLANE, j] - (px * v[_DX, j] + py * v[_DY, j] + pz * v[_DZ, j])
        if eta_j < 0.0:
            break
        j -= 1
    if j < 0:                      # behind every section: outside the cavity
        oldest = v[:, 0]
        area = 0.0
        cx, cy, cz = _stage_centre(oldest, cavitator, time)
        ax, ay, az = oldest[_DX], oldest[_DY], oldest[_DZ]
        wx, wy, wz = ax, ay, az
    elif j < m - 1:                # between the newer section a = j + 1 and the older b = j
        newer, older = v[:, j + 1], v[:, j]
        e_a = v[_PLANE, j + 1] - (px * newer[_DX] + py * newer[_DY] + pz * newer[_DZ])
        span = e_a - eta_j
        s = e_a / span
        area_a, rate_a = _stage_area(newer, cavitator, time)
        area_b, rate_b = _stage_area(older, cavitator, time)
        slope_a = rate_a / newer[_V] * span
        slope_b = rate_b / older[_V] * span
        s2 = s * s
        s3 = s2 * s
        h01 = 3.0 * s2 - 2.0 * s3
        area = ((1.0 - h01) * area_a + h01 * area_b + (s3 - 2.0 * s2 + s) * slope_a
                + (s3 - s2) * slope_b)
        area = max(area, 0.0)
        ca_x, ca_y, ca_z = _stage_centre(newer, cavitator, time)
        cb_x, cb_y, cb_z = _stage_centre(older, cavitator, time)
        cx, cy, cz = ca_x + s * (cb_x - ca_x), ca_y + s * (cb_y - ca_y), ca_z + s * (cb_z - ca_z)
        mx = newer[_DX] + s * (older[_DX] - newer[_DX])
        my = newer[_DY] + s * (older[_DY] - newer[_DY])
        mz = newer[_DZ] + s * (older[_DZ] - newer[_DZ])
        norm = math.sqrt(mx * mx + my * my + mz * mz)
        wx, wy, wz = mx / norm, my / norm, mz / norm
        chord_x, chord_y, chord_z = ca_x - cb_x, ca_y - cb_y, ca_z - cb_z
        norm = math.sqrt(chord_x * chord_x + chord_y * chord_y + chord_z * chord_z)
        if norm > 0.0:
            ax, ay, az = chord_x / norm, chord_y / norm, chord_z / norm
        else:
            ax, ay, az = cavitator[3], cavitator[4], cavitator[5]
    else:
        # quasi-steady frontal part, current cavitator: eq. (6)/(8); axis offsets: eq. (9)
        # ramped linearly over 0..x_1 (cavity_steady.axis_offset_lift) plus eq. (10)
        x_front = ((cavitator[0] - px) * cavitator[3] + (cavitator[1] - py) * cavitator[4]
                   + (cavitator[2] - pz) * cavitator[5])
        d_n = cavitator[7]
        xf = min(max(x_front, 0.0), d_n)
        area = 0.0 if x_front < 0.0 else steady._frontal_area(xf, 0.5 * d_n, cavitator[9])
        ramp = xf / d_n
        xf2 = xf * xf
        cx = cavitator[0] - xf * cavitator[3] + ramp * (cavitator[10] + d_n * cavitator[13]) + xf2 * cavitator[16]
        cy = cavitator[1] - xf * cavitator[4] + ramp * (cavitator[11] + d_n * cavitator[14]) + xf2 * cavitator[17]
        cz = cavitator[2] - xf * cavitator[5] + ramp * (cavitator[12] + d_n * cavitator[15]) + xf2 * cavitator[18]
        ax, ay, az = cavitator[3], cavitator[4], cavitator[5]
        wx, wy, wz = ax, ay, az
    return math.sqrt(area / math.pi), cx, cy, cz, ax, ay, az, wx, wy, wz


@jitable
def _stage_area(column, cavitator, time):
    """Area S [m^2] and area rate dS/dt [m^2/s] of one section (a column of :data:`FIELD_NAMES` values) as the query
    at ``time`` reads them: the stored values aged by the cavitator's ``stage_time`` tau (0 for the snapshot itself)
    with the section law of :func:`_age_sections`, S + dS/dt tau + acc tau^2 / 2, dS/dt + acc tau, acc =
    ``stage_acceleration`` + ``stage_depth_gain`` y, y the birth point's height (or, with ``stage_depth_at_centre``,
    the displaced centre's at mid-stage, ``time - tau / 2``): eq. (7) with p_c held over the step, the cavity an RK4
    stage sees (``dynamics._rk4_in_cavity``) without copying the sections."""
    tau = cavitator[_C_STAGE]
    if tau == 0.0:
        return column[_S], column[_SD]
    height = _pressure_height(column, time - 0.5 * tau, cavitator[_C_CENTRE] != 0.0)
    acc = cavitator[_C_GAIN] * height + cavitator[_C_ACC]
    return column[_S] + column[_SD] * tau + (0.5 * tau * tau) * acc, column[_SD] + acc * tau


@jitable
def stage_cavitator(cavitator, shift, tau, cavity_pressure, rho, gravity, p_atm, depth_at_centre):
    """A copy of the stored cavitator for the query of an RK4 stage ``tau`` [s] after the snapshot: its position (the
    quasi-steady frontal part) moved by ``shift`` (3) [m], and the stage fields that make the query age the sections
    it reads by tau (:func:`_stage_area`: acc = -k (p_atm + rho g (-y) - p_c) / rho, p_c held; the formula of
    :func:`_area_acceleration`)."""
    stage = cavitator.copy()
    for k in range(3):
        stage[k] = cavitator[k] + shift[k]
    stage[_C_GAIN], stage[_C_ACC] = _expansion_coefficients(cavity_pressure, rho, gravity, p_atm)
    stage[_C_STAGE] = tau
    stage[_C_CENTRE] = 1.0 if depth_at_centre else 0.0
    return stage


#: Margin of :func:`_disc_search_start` [m per m of plane distance, and m]: a section is skipped only
#: when every point of the disc lies behind its plane by more than this, so that rounding in the plane
#: distances (about 1e-16 of their size) cannot make a skipped section one a point lies ahead of.
_DISC_MARGIN_RELATIVE, _DISC_MARGIN_ABSOLUTE = 1.0e-9, 1.0e-9


@jitable
def _section_normal_sines(v, bx, by, bz, slope):
    """Per living section j, ``|d_j x b|`` (the sine of its plane's tilt to the unit vector b, times |d_j|),
    and whether every section satisfies ``d_j . b >= slope |d_j x b|`` (a bool).

    That condition makes the disc bound of :func:`_disc_search_start` grow monotonically for discs
    moving along -b (aft along a body axis b) whose radius changes by at most ``slope`` per unit
    length: then the search of one station can start where the previous station's ended.
    """
    m = v.shape[1]
    sines = np.empty(m)
    monotone = True
    for j in range(m):
        dx, dy, dz = v[_DX, j], v[_DY, j], v[_DZ, j]
        along = dx * bx + dy * by + dz * bz
        ox, oy, oz = dx - along * bx, dy - along * by, dz - along * bz
        sines[j] = math.sqrt(ox * ox + oy * oy + oz * oz)
        if not along >= slope * sines[j]:
            monotone = False
    return sines, monotone


@jitable
def _disc_search_start(v, first, px, py, pz, radius, sines):
    """The newest section, at most ``first``, whose plane a point of the disc of ``radius`` about
    (px, py, pz), normal to b, may lie ahead of [index; -1 when none].

    Every point q of the disc has eta_j(q) >= eta_j(p) - radius |d_j x b| (``sines[j]``); sections
    newer than the returned one have that bound above the margin, so every point of the disc lies behind
    them and :func:`_query_point_from` started at the returned index finds what :func:`_query_point`
    finds. DERIVED; tested bit-identical (tests/unit/test_body_wetting.py).
    """
    j = first
    while j >= 0:
        plane = v[_PLANE, j]
        bound = plane - (px * v[_DX, j] + py * v[_DY, j] + pz * v[_DZ, j]) - radius * sines[j]
        if bound < _DISC_MARGIN_ABSOLUTE + _DISC_MARGIN_RELATIVE * abs(plane):
            break
        j -= 1
    return j


@jit
def _query_points(storage, start, end, cavitator, time, points):
    """:func:`_query_point` for each row of ``points`` (n, 3) against the living sections
    ``storage[:, start:end]``: an array (n, 10)."""
    v = storage[:, start:end]
    n = points.shape[0]
    out = np.empty((n, 10))
    for i in range(n):
        out[i, :] = _query_point(v, cavitator, time, points[i, 0], points[i, 1], points[i, 2])
    return out


@jitable
def _offset_vectors(base_diameter, gamma, sqrt_cx0, sigma, speed, gravity, lift_coefficient, lift_dir):
    """Axis-offset vectors: ``offset(x) = offset0 + x offset1 + x^2 offset2`` for ``x >= x_1``.

    eq. (10): ``h_g = c_g x^2`` upward, ``c_g = (1 + sigma) g / (3 V^2)``; eq. (9):
    ``h_f = c_0 + c_1 x`` along the lift direction, ``c_0 = -gamma c_y R_n (0.46 - sigma)``,
    ``c_1 = -2 gamma c_y R_n / L_c`` (the formulae of
    :func:`supercav_fmu.cavity_steady.lift_offset_coefficients` and
    :func:`supercav_fmu.cavity_steady.gravity_offset_coefficient`, written out in floats for
    speed; a unit test checks that both agree).  Extrapolation (documented): sigma is clipped
    to ``[0, SIGMA_MAX]`` for the offsets, since an unsteady cavity can see ``sigma <= 0``
    (cavity pressure above ambient) where eq. (4)'s L_c is undefined; at sigma = 0 the
    ``x``-term of eq. (9) vanishes (L_c infinite).
    """
    s = min(max(sigma, 0.0), steady.SIGMA_MAX)
    c_g = (1.0 + s) * gravity / (3.0 * speed * speed)
    scale = -gamma * lift_coefficient * 0.5 * base_diameter
    c_0 = scale * (steady.LIFT_OFFSET_CONSTANT - s)
    # 1 / L_c = sigma / (D_n A sqrt(c_x0)), eq. (4)
    c_1 = scale * 2.0 * s / (base_diameter * constants.CAVITY_A * sqrt_cx0)
    lx, ly, lz = lift_dir
    return (c_0 * lx, c_0 * ly, c_0 * lz), (c_1 * lx, c_1 * ly, c_1 * lz), (0.0, c_g, 0.0)


@jitable
def _store_cavitator(cavitator, position, direction, speed, base_diameter, cone_angle, factor, offsets):
    """Write the current cavitator (:data:`CAVITATOR_FIELDS`) into the array ``cavitator``."""
    off0, off1, off2 = offsets
    values = (position[0], position[1], position[2], direction[0], direction[1], direction[2], speed, base_diameter,
              cone_angle, factor, off0[0], off0[1], off0[2], off1[0], off1[1], off1[2], off2[0], off2[1], off2[2],
              0.0, 0.0, 0.0, 0.0, 0.0, 1.0)
    for i in range(_NC):
        cavitator[i] = values[i]


@jitable
def _section_values(time, path, position, direction, speed, base_diameter, cone_angle, sigma, lift_coefficient,
                    lift_dir, gravity, distance_behind, area, area_rate, sqrt_cx0, gamma):
    """One section (the :data:`FIELD_NAMES` values as a tuple) born ``distance_behind`` the cavitator
    on its line of motion, and its axis-offset vectors."""
    offsets = _offset_vectors(base_diameter, gamma, sqrt_cx0, sigma, speed, gravity, lift_coefficient, lift_dir)
    off0, off1, off2 = offsets
    px, py, pz = position
    dx, dy, dz = direction
    bx, by, bz = px - distance_behind * dx, py - distance_behind * dy, pz - distance_behind * dz
    return (time, path, bx, by, bz, dx, dy, dz, speed, distance_behind, area, area_rate, sigma, lift_coefficient,
            lift_dir[0], lift_dir[1], lift_dir[2], off0[0], off0[1], off0[2], off1[0], off1[1], off1[2], off2[0],
            off2[1], off2[2], base_diameter, cone_angle, dx * bx + dy * by + dz * bz), offsets


#: Sections an :class:`UnsteadyCavity` holds by default (its storage is twice this) [1].
DEFAULT_MAX_SECTIONS = 4096

#: Status of :func:`_advance_sections`: ``max_sections`` reached.
_FULL = 1


@jit
def _advance_sections(sections, cavitator, start, end, max_sections, time, path, dt, position, direction, speed,
                      base_diameter, cone_angle, cavity_pressure, rho, gravity, p_atm, lift_coefficient, lift_dir,
                      depth_at_centre, lift_offset_current, sqrt_cx0, factor, gamma):
    """Kernel of :meth:`UnsteadyCavity.advance` on the storage (no checks): age, close, birth.

    With ``lift_offset_current`` the lift part of the axis offsets (eq. (9): offset0, offset1) of every
    living section is set to the new section's, i.e. to the current cavitator lift
    (``lift_offset="current"``, :class:`UnsteadyCavity`).

    Returns ``(start, end, time, path, status)``, the new block bounds, time and path, status 0 or
    :data:`_FULL` (nothing born; the caller raises).
    """
    # 1. age the sections (exact for dp constant over the step); 2. closure
    if end > start:
        start += _age_sections(sections[:, start:end], dt, time, cavity_pressure, rho, gravity, p_atm, depth_at_centre)
    time = time + dt
    path = path + speed * dt
    # 3. birth
    radius = 0.5 * base_diameter
    s_1 = steady._frontal_area(base_diameter, radius, factor)            # eq. (6)/(8) at x_1
    rate = (2.0 * math.pi / constants.CAVITY_A) * radius * speed * sqrt_cx0
    depth = -position[1]
    sigma = 2.0 * (p_atm + rho * gravity * depth - cavity_pressure) / (rho * speed * speed)
    row, offsets = _section_values(time, path, position, direction, speed, base_diameter, cone_angle, sigma,
                                   lift_coefficient, lift_dir, gravity, base_diameter, s_1, rate, sqrt_cx0, gamma)
    if end - start >= max_sections:
        return start, end, time, path, _FULL
    if end >= sections.shape[1]:
        n = end - start
        sections[:, :n] = sections[:, start:end].copy()
        start, end = 0, n
    for i in range(_NF):
        sections[i, end] = row[i]
    if lift_offset_current:
        for k in range(3):
            for j in range(start, end):
                sections[_O0X + k, j] = row[_O0X + k]
                sections[_O1X + k, j] = row[_O1X + k]
    _store_cavitator(cavitator, position, direction, speed, base_diameter, cone_angle, factor, offsets)
    return start, end + 1, time, path, 0


@jit
def _age_sections(v, dt, time, cavity_pressure, rho, gravity, p_atm, depth_at_centre):
    """Age the living sections ``v`` (_NF, m) by ``dt`` in place (:meth:`UnsteadyCavity.advance`,
    steps 1-2); returns how many of the oldest to drop (all older than the newest closed one).

    Exact for dp constant over the step: S += dS/dt dt - k dp dt^2 / (2 rho), dS/dt += -k dp dt / rho,
    dp = p_inf(depth) - p_c at the birth point's depth (or the displaced centre's at mid-step), p_c the
    value passed, held over the step.
    """
    acc = _area_acceleration(v, dt, time, cavity_pressure, rho, gravity, p_atm, depth_at_centre)
    v[_S] += v[_SD] * dt + (0.5 * dt * dt) * acc
    v[_SD] += acc * dt
    # closure: keep the newest closed section as the tail, drop everything older
    closed = np.flatnonzero(v[_S] <= 0.0)
    if closed.size:
        return int(closed[-1])
    return 0


@jitable
def _area_acceleration(v, dt, time, cavity_pressure, rho, gravity, p_atm, depth_at_centre):
    """d^2 S / dt^2 of every section of the block ``v`` over a step ``dt`` from ``time`` [m^2/s^2]: eq. (7)'s
    -k dp / rho, dp = p_inf(depth) - p_c at the birth point's depth (or the displaced centre's at mid-step), p_c
    held over the step (:func:`_age_sections`; the stage query's :func:`_stage_area` has the same formula)."""
    gain, constant = _expansion_coefficients(cavity_pressure, rho, gravity, p_atm)
    return gain * _pressure_height(v, time + 0.5 * dt, depth_at_centre) + constant


@jitable
def _expansion_coefficients(cavity_pressure, rho, gravity, p_atm):
    """The section law's d^2 S / dt^2 = -k dp / rho ([P] eq. (7), k_1) with dp = p_atm + rho g (-y) - p_c, written
    ``gain y + constant``: ``(k g [m/s^2], -k (p_atm - p_c) / rho [m^2/s^2])``, y the height [m] where p_inf is taken
    (:func:`_pressure_height`), p_c [Pa] held over the step."""
    k = SECTION_EXPANSION_CONSTANT
    return k * gravity, -(k * (p_atm - cavity_pressure) / rho)


@jitable
def _pressure_height(v, time, depth_at_centre):
    """Height y [m] at which a section's p_inf is taken (``pressure_depth``): its birth point's, or with
    ``depth_at_centre`` its centre's displaced by eqs. (9)-(10) at ``time`` (the middle of the step or stage). ``v``
    one section (a column of :data:`FIELD_NAMES` values) or a block (_NF, m)."""
    if depth_at_centre:
        x = v[_X0] + v[_V] * (time - v[_T])
        return v[_BY] + v[_O0Y] + x * (v[_O1Y] + x * v[_O2Y])
    return v[_BY]


def _stored_cavitator(values, where) -> np.ndarray:
    """The stored cavitator of a saved state (:meth:`UnsteadyCavity.set_state`) in this version's layout: an earlier
    version's (:data:`_EARLIER_CAVITATOR_LENGTHS`) gets its missing stage fields as 0, their value outside a stage."""
    values = np.asarray(values, dtype=float).ravel()
    if values.size == _NC:
        return values
    if values.size in _EARLIER_CAVITATOR_LENGTHS:
        out = np.zeros(_NC)
        out[:_C_STAGE] = values[:_C_STAGE]
        out[-1] = values[-1]                       # "valid"
        return out
    raise ParameterError(f"{where}: cavitator = <{values.size} values> is not a stored cavitator "
                         f"({_NC} values, or {' or '.join(str(n) for n in _EARLIER_CAVITATOR_LENGTHS)} of an "
                         f"earlier version)")


def raise_zero_lift_direction(where, direction, lift_coefficient):
    """The error of a zero lift direction with a non-zero lift coefficient (``_lift_unit`` status 1)."""
    raise ParameterError(f"{where}: lift_direction = {list(direction)} has zero length while "
                         f"lift_coefficient = {lift_coefficient!r} is not zero")


@jitable
def _length_kernel(v, cavitator, path):
    """:attr:`UnsteadyCavity.length` of the living sections ``v``, the stored cavitator and the path [m]."""
    x_1 = cavitator[7]
    if v.shape[1] == 0:
        return x_1
    closed, f = _tail_kernel(v)
    if closed:
        p_close = v[_PATH, 1] - f * (v[_PATH, 1] - v[_PATH, 0])
    else:
        p_close = v[_PATH, 0]
    return x_1 + path - p_close


@jitable
def _frontal_volume_kernel(cavitator):
    """Exact integral of eq. (6)/(8) over 0..x_1 [m^3]: S_n 3/(5a) ((1 + a x_1)^(5/3) - 1), a = 3f/R_n."""
    d_n, factor = cavitator[7], cavitator[9]
    r_n = 0.5 * d_n
    a = 3.0 * factor / r_n
    return math.pi * r_n * r_n * 3.0 / (5.0 * a) * ((1.0 + a * d_n) ** (5.0 / 3.0) - 1.0)


@jitable
def _tail_kernel(v):
    """(has_closing_section, fraction) for the closure between the two oldest sections of ``v``."""
    if v.shape[1] >= 2 and v[_S, 0] <= 0.0:
        s_live, s_dead = v[_S, 1], v[_S, 0]
        return True, s_live / (s_live - s_dead)
    return False, 0.0


@jit
def _sections_volume(storage, start, end):
    """Volume [m^3] of the living sections ``storage[:, start:end]`` and the closure
    (:attr:`UnsteadyCavity.volume`)."""
    v = storage[:, start:end]
    if v.shape[1] == 0:
        return 0.0
    closed, f = _tail_kernel(v)
    live = v[:, 1:] if closed else v
    s = live[_S]
    slope = live[_SD] / live[_V]
    path = live[_PATH]
    h = path[1:] - path[:-1]
    volume = np.sum(0.5 * h * (s[1:] + s[:-1]) + h * h * (slope[1:] - slope[:-1]) / 12.0)
    if closed:
        volume += 0.5 * v[_S, 1] * f * (v[_PATH, 1] - v[_PATH, 0])
    return volume


class UnsteadyCavity:
    """Slender unsteady cavity made of independently expanding sections (earth frame).

    Parameters
    ----------
    max_sections : int
        Largest number of sections kept at once (living sections plus the closing one).
        A cavity of length L at speed V and step dt needs about ``L / (V dt) + 2``.
    pressure_depth : {"path", "centre"}
        Depth at which a section's ``p_inf`` is taken.  ``"path"`` (default): the depth of its
        birth point on the cavitator path; ``"centre"``: the depth of its centre displaced by the
        axis offsets (eq. (9)-(10)).  Why "path" is the default (docs/physics-cavity.md): the
        paper's steady formulae (7) and (10) are one first-order solution with sigma constant
        along the cavity; feeding the float of eq. (10) back into dp is a second-order effect
        they do not contain.  With "centre" the steady limit departs from eq. (7) (2e-4 at 5 m,
        1 % at the closure in the paper's case) and a gravity-dominated cavity (the tank rig,
        sigma Fr_d < 1) floats into lower pressure faster than it closes, so it never closes.
    lift_offset : {"section", "current"}
        Which cavitator lift bends each section's axis by eq. (9) (:data:`LIFT_OFFSET_CHOICES`):
        ``"section"`` (default here): the lift at the section's birth, so a change of the lift reaches
        the transom one transit time later; ``"current"``: the lift of the last step for all living
        sections (quasi-steady axis deflection). Both give the same steady cavity. The vehicle's choice
        is the interface parameter ``cavity_axis_lift`` (docs/physics-cavity.md, docs/vehicle.md).

    Notes
    -----
    Typical use, once per time step of the vehicle::

        cav = UnsteadyCavity()
        cav.initialize_steady(0.0, pos, direction, V, D_n, beta, sigma, water, spacing=V * dt)
        cav.advance(dt, pos, direction, V, D_n, beta, p_c, water, c_y, lift_dir)
        radius, centre = cav.query(points)

    With ``initialize_steady`` the cavity pressure consistent with ``sigma`` at depth H is
    ``p_c = p_inf(H) - sigma rho V^2 / 2``.
    """

    def __init__(self, max_sections: int = DEFAULT_MAX_SECTIONS, pressure_depth: str = "path",
                 lift_offset: str = "section"):
        if isinstance(max_sections, bool) or not isinstance(max_sections, (int, np.integer)) or max_sections < 2:
            raise ParameterError(f"UnsteadyCavity: max_sections = {max_sections!r} is outside the valid "
                                 f"range [2, inf) (an integer)")
        if pressure_depth not in PRESSURE_DEPTH_CHOICES:
            raise ParameterError(f"UnsteadyCavity: pressure_depth = {pressure_depth!r} is not one of "
                                 f"{PRESSURE_DEPTH_CHOICES}")
        self.pressure_depth = pressure_depth
        self._depth_at_centre = pressure_depth == "centre"
        if lift_offset not in LIFT_OFFSET_CHOICES:
            raise ParameterError(f"UnsteadyCavity: lift_offset = {lift_offset!r} is not one of {LIFT_OFFSET_CHOICES}")
        self.lift_offset = lift_offset
        self._lift_offset_current = lift_offset == "current"
        self.max_sections = int(max_sections)
        self._capacity = 2 * self.max_sections
        self._sections = np.zeros((_NF, self._capacity))
        self._cavitator = np.zeros(_NC)
        self._start = 0
        self._end = 0
        self.time = 0.0
        self.path = 0.0
        self._cx0_cache = {}
        # :attr:`length` of the current sections, None until asked; every method that changes the
        # sections, the stored cavitator or the path sets it back to None (_set_cavitator,
        # initialize_steady, accept_advance - hence advance -, set_state)
        self._length = None

    # ---------------------------------------------------------------------------------------
    # helpers
    # ---------------------------------------------------------------------------------------
    def cone_parameters(self, cone_angle):
        """(c_x0, sqrt(c_x0), frontal factor, gamma) [1] of a cone angle [rad], cached: eq. (13)'s c_x0, the
        frontal-area factor of eqs. (6)/(8) (tan(beta_n / 2) below 90 deg, else 1) and eq. (5)'s gamma."""
        cached = self._cx0_cache.get(cone_angle)
        if cached is None:
            c_x0 = float(drag_coefficient_zero_sigma(cone_angle))
            factor = math.tan(0.5 * cone_angle) if cone_angle < 0.5 * math.pi else 1.0
            gamma = math.sqrt(constants.DISK_DRAG_COEFFICIENT_ZERO_SIGMA / c_x0)  # eq. (5)
            cached = (c_x0, math.sqrt(c_x0), factor, gamma)
            if len(self._cx0_cache) > 256:
                self._cx0_cache.clear()
            self._cx0_cache[cone_angle] = cached
        return cached

    _offset_vectors = staticmethod(_offset_vectors)

    def _set_cavitator(self, position, direction, speed, base_diameter, cone_angle, factor, offsets):
        self._length = None
        _store_cavitator(self._cavitator, position, direction, speed, base_diameter, cone_angle, factor, offsets)

    def _section_row(self, time, path, position, direction, speed, base_diameter, cone_angle,
                     sigma, lift_coefficient, lift_dir, gravity, distance_behind, area, area_rate):
        """One column of the section array, as a list of floats in FIELD_NAMES order."""
        c_x0, sqrt_cx0, factor, gamma = self.cone_parameters(cone_angle)
        row, offsets = _section_values(time, path, position, direction, speed, base_diameter, cone_angle, sigma,
                                       lift_coefficient, lift_dir, gravity, distance_behind, area, area_rate,
                                       sqrt_cx0, gamma)
        return list(row), factor, offsets

    @staticmethod
    def _lift_direction(lift_coefficient, lift_direction, where):
        a, b, c = _vector3("lift_direction", lift_direction, where)
        x, y, z, status = _lift_unit(lift_coefficient, a, b, c)
        if status:
            raise_zero_lift_direction(where, (a, b, c), lift_coefficient)
        return x, y, z

    @property
    def _block(self):
        return self._sections[:, self._start:self._end]

    # ---------------------------------------------------------------------------------------
    # set-up
    # ---------------------------------------------------------------------------------------
    def initialize_steady(self, time, cavitator_position, direction, speed, base_diameter, cone_angle,
                          sigma, water, spacing, lift_coefficient=0.0, lift_direction=(0.0, 1.0, 0.0),
                          lift_sigma=None, cavity_pressure=None):
        """Fill the history as if the cavitator had always moved straight at constant conditions.

        Sections are placed every ``spacing`` metres of path (choose ``spacing = V dt`` to match
        the later calls of :meth:`advance`, which births one section per call), at distances
        ``x = x_1 + j spacing`` behind the cavitator base, ``j = 0, 1, ...`` up to the first section
        past the closure (the closing section, ``S <= 0``).  Each gets the steady state of eq. (7):
        ``S = S_7(x)`` and ``dS/dt = V dS_7/dx`` (unclipped, so the closing section is exact too),
        its age ``(x - x_1) / V`` and its birth point on the straight line behind the cavitator.

        Parameters
        ----------
        time : float
            Current time [s].
        cavitator_position : array_like (3,)
            Cavitator base centre in the earth frame [m], at or below the free surface (depth
            ``-cavitator_position[1]`` in [0, inf) m; above it :class:`ParameterError`).
        direction : array_like (3,)
            Direction of motion (normalised here) [1].
        speed : float
            Cavitator speed relative to the water V [m/s], > 0.
        base_diameter : float
            D_n [m], > 0.
        cone_angle : float
            beta_n [rad], 30-180 deg.
        sigma : float
            Cavitation number [1], in (0, 0.2].
        water : supercav_fmu.water.Water
            Provides gravity for eq. (10).
        spacing : float
            Distance between sections [m], > 0; must give at most ``max_sections`` sections.
        lift_coefficient : float
            Cavitator c_y [1] for the axis offset of eq. (9).
        lift_direction : array_like (3,)
            Unit direction of the cavitator lift in the earth frame.
        lift_sigma : float, optional
            Cavitation number [1] of the eq. (9) lift offsets of every section, in (0, 0.2] (default
            ``sigma``). With ``lift_offset="current"`` the time loop bends the whole axis by the newest
            section's offsets, i.e. at the sigma of the current cavitator depth, while each section keeps
            its own sigma for its expansion; a cavity laid from delayed signals (the linearisation,
            ``validation.linear``) passes the current sigma here to represent that.
        cavity_pressure : float, optional
            p_c [Pa] (absolute). If given, each section expands at the sigma of its own birth depth on
            the straight line, ``2 (p_atm + rho g depth - p_c) / (rho V^2)``, as :meth:`advance` lets it
            (``pressure_depth="path"``): the exact cavity of straight motion inclined to the horizontal
            at constant p_c (``sigma`` then only seeds the search for the closure). Default: every
            section at ``sigma`` (exact for level motion).
        """
        where = "UnsteadyCavity.initialize_steady"
        time = _scalar_finite("time", time, where)
        position = _submerged(_vector3("cavitator_position", cavitator_position, where), where)
        direction = _unit3("direction", direction, where)
        speed = _scalar_positive("speed", speed, where, "m/s")
        base_diameter = _scalar_positive("base_diameter", base_diameter, where, "m")
        cone_angle = _cone(cone_angle, where)
        sigma = float(check_range("sigma", sigma, 0.0, steady.SIGMA_MAX, where, "", low_inclusive=False))
        spacing = _scalar_positive("spacing", spacing, where, "m")
        lift_coefficient = _scalar_finite("lift_coefficient", lift_coefficient, where)
        lift_dir = self._lift_direction(lift_coefficient, lift_direction, where)

        closure = float(steady.closure_length(base_diameter, cone_angle, sigma))
        x_1 = base_diameter
        count = int(math.ceil((closure - x_1) / spacing)) + 1  # j = 0 .. count-1, last one closed
        if count > self.max_sections:
            minimum = (closure - x_1) / (self.max_sections - 1)
            check_range("spacing", spacing, minimum, math.inf, where, "m")
        c_x0, sqrt_cx0, factor, gamma = self.cone_parameters(cone_angle)
        radius = 0.5 * base_diameter
        s_1 = steady._frontal_area(x_1, radius, factor)
        if steady._main_area((count - 1) * spacing, s_1, radius, sqrt_cx0, sigma) > 0.0:
            count += 1  # round-off at an exact multiple of the spacing: one more, closed, section
        if count > self.max_sections:
            raise ParameterError(f"{where}: spacing = {spacing!r} needs {count} sections, more than "
                                 f"max_sections = {self.max_sections}")
        xi = spacing * np.arange(count - 1, -1, -1, dtype=float)  # oldest first
        expansion_sigma = sigma
        if cavity_pressure is not None:
            xi, expansion_sigma, section_sigma = self._inclined_layout(
                position, direction, speed, x_1, s_1, radius, sqrt_cx0, spacing, count,
                _scalar_finite("cavity_pressure", cavity_pressure, where), water, where)
            count = xi.size
        area = steady._main_area(xi, s_1, radius, sqrt_cx0, expansion_sigma)
        area_rate = speed * steady._main_slope(xi, radius, sqrt_cx0, expansion_sigma)

        row, factor, offsets = self._section_row(time, 0.0, position, direction, speed, base_diameter,
                                                    cone_angle, sigma, lift_coefficient, lift_dir,
                                                    water.gravity, x_1, s_1, 0.0)
        if lift_sigma is not None:
            lift_sigma = float(check_range("lift_sigma", lift_sigma, 0.0, steady.SIGMA_MAX, where, "",
                                           low_inclusive=False))
            lift_offsets = _offset_vectors(base_diameter, gamma, sqrt_cx0, lift_sigma, speed, water.gravity,
                                           lift_coefficient, lift_dir)
            offsets = (lift_offsets[0], lift_offsets[1], offsets[2])  # eq. (10) keeps the section's sigma
            for k in range(3):
                row[_O0X + k] = offsets[0][k]
                row[_O1X + k] = offsets[1][k]
        self._length = None  # the sections change from here on
        block = self._sections[:, :count]
        block[:] = np.asarray(row)[:, None]
        if cavity_pressure is not None:  # each section's sigma at birth: its eq. (10) offset, and eq. (9)'s
            block[_SIGMA] = section_sigma
            for j, sigma_j in enumerate(section_sigma):
                own = _offset_vectors(base_diameter, gamma, sqrt_cx0, float(sigma_j), speed, water.gravity,
                                      lift_coefficient, lift_dir)
                block[_O2, j] = own[2]
                if lift_sigma is None:
                    block[_O0, j] = own[0]
                    block[_O1, j] = own[1]
            newest = block[:, count - 1]
            offsets = (tuple(newest[_O0]), tuple(newest[_O1]), tuple(newest[_O2]))
        block[_T] = time - xi / speed
        block[_PATH] = -xi
        d = np.asarray(direction)
        block[_B] = np.asarray(position)[:, None] - d[:, None] * (x_1 + xi)[None, :]
        block[_S] = area
        block[_SD] = area_rate
        block[_PLANE] = d @ block[_B]
        self._start, self._end = 0, count
        self.time = time
        self.path = 0.0
        self._set_cavitator(position, direction, speed, base_diameter, cone_angle, factor, offsets)

    def _inclined_layout(self, position, direction, speed, x_1, s_1, radius, sqrt_cx0, spacing, count,
                         cavity_pressure, water, where):
        """The sections of a straight cavity at constant p_c (:meth:`initialize_steady`, ``cavity_pressure``).

        Parameters
        ----------
        position, direction : tuple of 3 floats
            Cavitator base centre [m] and unit direction of motion [1], earth frame.
        speed : float
            V [m/s].
        x_1, s_1, radius, sqrt_cx0 : float
            Frontal length [m], agreement area [m^2], R_n [m], sqrt(c_x0) [1] of eqs. (6)-(8).
        spacing : float
            Distance between sections [m].
        count : int
            First guess of the number of sections (doubled until one is closed).
        cavity_pressure : float
            p_c [Pa], > 0 (absolute).
        water : Water
        where : str
            Name for error messages.

        Returns
        -------
        xi, expansion_sigma, born_sigma : ndarray
            Oldest first, up to and including the first closed section: distances behind x_1 [m], the
            sigma of each section's expansion (at its birth point's depth, as :meth:`advance` ages it) and
            the sigma it was born with (at the cavitator's depth then, as :meth:`advance` stores it for
            eqs. (9)-(10)) [1].

        Raises
        ------
        ParameterError
            p_c not positive; a sigma along the cavity outside (0, SIGMA_MAX] (named, with the range met
            before any closure); no closure within ``max_sections``.
        """
        check_positive("cavity_pressure", cavity_pressure, where, "Pa")

        def sigma_at(distance_behind):  # sigma at the depth of the point this far behind the cavitator
            depth = -(position[1] - direction[1] * distance_behind)
            return water.cavitation_number(depth, cavity_pressure, speed)

        while True:
            xi = spacing * np.arange(count, dtype=float)  # youngest first
            expansion = sigma_at(x_1 + xi)
            outside = np.flatnonzero((expansion <= 0.0) | (expansion > steady.SIGMA_MAX))
            if outside.size:  # reached before any closure: the cavity cannot be laid at this p_c
                area = steady._main_area(xi[:outside[0]], s_1, radius, sqrt_cx0, expansion[:outside[0]])
                if not np.any(area <= 0.0):
                    raise ParameterError(f"{where}: cavity_pressure = {cavity_pressure!r} Pa gives sigma = "
                                         f"{float(expansion[outside[0]]):.4g} at {float(x_1 + xi[outside[0]]):.3f} m "
                                         f"behind the cavitator, before the cavity closes; valid range "
                                         f"(0, {steady.SIGMA_MAX:g}]")
            closed = np.flatnonzero(steady._main_area(xi, s_1, radius, sqrt_cx0, expansion) <= 0.0)
            if closed.size:
                last = int(closed[0]) + 1
                born = sigma_at(xi[:last])
                both = np.concatenate([expansion[:last], born])
                if np.any(both <= 0.0) or np.any(both > steady.SIGMA_MAX):
                    raise ParameterError(f"{where}: cavity_pressure = {cavity_pressure!r} Pa gives sigmas "
                                         f"{float(both.min()):.4g} ... {float(both.max()):.4g} along the cavity, "
                                         f"outside (0, {steady.SIGMA_MAX:g}]")
                return xi[:last][::-1].copy(), expansion[:last][::-1].copy(), born[::-1].copy()
            if count >= self.max_sections:
                raise ParameterError(f"{where}: with cavity_pressure = {cavity_pressure!r} Pa the inclined cavity "
                                     f"does not close within max_sections = {self.max_sections} sections")
            count = min(2 * count, self.max_sections)

    # ---------------------------------------------------------------------------------------
    # time step
    # ---------------------------------------------------------------------------------------
    def advance(self, dt, cavitator_position, direction, speed, base_diameter, cone_angle,
                cavity_pressure, water, lift_coefficient=0.0, lift_direction=(0.0, 1.0, 0.0)):
        """Age every section by ``dt`` under its own pressure difference, then birth one section.

        For each section, with ``dp = p_inf(depth) - p_c`` held constant over the step (exact
        quadratic; depth of the birth point, or of the displaced centre at mid-step with
        ``pressure_depth="centre"``)::

            S     += dS/dt dt - k dp dt^2 / (2 rho)
            dS/dt += -k dp dt / rho

        Then the sections older than the newest closed one (``S <= 0``) are discarded, and a new
        section is born ``x_1 = D_n`` behind the new cavitator position with ``S = S_1`` and
        ``dS/dt = (2 pi / A) R_n V sqrt(c_x0)``; its sigma (for eqs. (9)-(10)) is
        ``2 (p_inf(cavitator depth) - p_c) / (rho V^2)``.

        Parameters
        ----------
        dt : float
            Time step [s], > 0.
        cavitator_position : array_like (3,)
            Cavitator base centre at the end of the step, earth frame [m], at or below the free surface
            (depth ``-cavitator_position[1]`` in [0, inf) m; above it :class:`ParameterError`).
        direction : array_like (3,)
            Direction of motion of the cavitator relative to the water (normalised here).
        speed : float
            Speed relative to the water [m/s], > 0.
        base_diameter : float
            D_n [m], > 0.
        cone_angle : float
            beta_n [rad], 30-180 deg.
        cavity_pressure : float
            p_c [Pa], >= 0 (absolute), held over the step. Not bounded by p_inf: a cavity pressure at or
            above the ambient one (sigma <= 0) is a documented extrapolation, not an error: the sections
            then grow, and :func:`_offset_vectors` clips sigma for eqs. (9)-(10).
        water : supercav_fmu.water.Water
            density, gravity, atmospheric pressure.
        lift_coefficient : float
            Cavitator c_y [1] (eq. (9); signed along ``lift_direction``).
        lift_direction : array_like (3,)
            Direction of the cavitator lift force, earth frame.
        """
        where = "UnsteadyCavity.advance"
        dt = _scalar_positive("dt", dt, where, "s")
        position = _submerged(_vector3("cavitator_position", cavitator_position, where), where)
        direction = _unit3("direction", direction, where)
        speed = _scalar_positive("speed", speed, where, "m/s")
        base_diameter = _scalar_positive("base_diameter", base_diameter, where, "m")
        cone_angle = _cone(cone_angle, where)
        cavity_pressure = float(cavity_pressure)
        if not (0.0 <= cavity_pressure < _INF):
            check_range("cavity_pressure", cavity_pressure, 0.0, math.inf, where, "Pa")
        lift_coefficient = _scalar_finite("lift_coefficient", lift_coefficient, where)
        lift_dir = self._lift_direction(lift_coefficient, lift_direction, where)
        rho = water.density
        gravity = water.gravity
        p_atm = water.atmospheric_pressure

        _, sqrt_cx0, factor, gamma = self.cone_parameters(cone_angle)
        start, end, time, path, status = _advance_sections(
            self._sections, self._cavitator, self._start, self._end, self.max_sections, float(self.time),
            float(self.path), dt, position, direction, speed, base_diameter, cone_angle, cavity_pressure, float(rho),
            float(gravity), float(p_atm), lift_coefficient, lift_dir, self._depth_at_centre, self._lift_offset_current,
            sqrt_cx0, factor, gamma)
        self.accept_advance(start, end, time, path, status, where)

    def accept_advance(self, start, end, time, path, status, where):
        """Take the result of one :func:`_advance_sections` step (from :meth:`advance` or a compiled caller):
        the new time [s] and path [m], then the living block ``start:end``; ``RuntimeError`` when the kernel
        found ``max_sections`` reached (status :data:`_FULL`)."""
        self._length = None  # the kernel has changed the sections in place
        self.time, self.path = time, path
        if status == _FULL:
            raise RuntimeError(
                f"{where}: max_sections = {self.max_sections} reached ({end - start} sections); "
                f"create UnsteadyCavity with a larger max_sections or use a larger dt")
        self._start, self._end = start, end

    # ---------------------------------------------------------------------------------------
    # queries
    # ---------------------------------------------------------------------------------------
    def query(self, points, return_axis=False, return_path=False):
        """Cavity radius and centre in the cross-section through each point.

        For each earth-frame point the section pair whose planes bracket it is found, scanning
        from the newest section (at the cavitator) backwards: the newer section ``a`` with the
        point behind or on its plane (``eta_a = d_a . (b_a - p) >= 0``) and the next older ``b``
        with the point ahead of its plane (``eta_b < 0``).  S is interpolated by cubic Hermite in
        ``u = eta_a`` on ``[0, eta_a - eta_b]`` with end slopes ``dS/du = (dS/dt) / V_birth``
        (exact for the parabola (7) in steady motion); the centre (with the axis offsets) linearly.
        Ahead of the newest section the quasi-steady frontal part (eq. (6)/(8), current
        cavitator) applies; ahead of the cavitator base, or behind the closing section, the
        radius is 0.

        Parameters
        ----------
        points : array_like (n, 3) or (3,)
            Earth-frame points [m].
        return_axis : bool
            Also return the unit axis direction (towards the cavitator) at each point.

        Returns
        -------
        radius : ndarray (n,)
            Cavity radius [m] (0 outside the cavity's length).
        centre : ndarray (n, 3)
            Cavity-axis point in the same cross-section [m].
        axis : ndarray (n, 3), only if ``return_axis``
        path : ndarray (n, 3), only if ``return_path``
            Unit direction of motion of the cavitator when the section through each point was born
            (interpolated between the bracketing sections): the direction in which the cavity profile
            travels in steady motion.
        """
        where = "UnsteadyCavity.query"
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        if not np.isfinite(pts).all():
            check_finite("points", pts, where)
        cav = self._cavitator
        if cav[-1] == 0.0:
            raise ParameterError(f"{where}: the cavity is empty; call initialize_steady or advance first")
        rows = _query_points(self._sections, self._start, self._end, cav, self.time, np.ascontiguousarray(pts))
        result = (rows[:, 0], rows[:, 1:4])
        if return_axis:
            result += (rows[:, 4:7],)
        if return_path:
            result += (rows[:, 7:10],)
        return result

    @staticmethod
    def _centres(cols, time):
        """Section centres (k, 3) with the axis offsets, for section columns ``cols`` (_NF, k)."""
        return np.array(_section_centre(cols, time)).T

    def _tail(self):
        """(has_closing_section, fraction) for the closure between the two oldest sections."""
        return _tail_kernel(self._block)

    @property
    def section_count(self) -> int:
        """Number of living sections (S > 0), not counting the closing one."""
        closed, _ = self._tail()
        return (self._end - self._start) - int(closed)

    @property
    def length(self) -> float:
        """Cavity length [m]: distance along the cavitator path from the cavitator base to the closure.

        ``x_1 + (path now - path at the birth of the closure point)``, the closure point being
        interpolated linearly in S between the oldest living and the closing section.  While the
        cavity has not closed yet (no closing section) the length to the oldest section.

        Computed once per state of the cavity (the time loop reads it twice a step: the events and
        the next step's loads).
        """
        length = self._length
        if length is None:
            length = self._length = float(_length_kernel(self._block, self._cavitator, self.path))
        return length

    def _frontal_volume(self):
        """Exact integral of eq. (6)/(8) over 0..x_1 [m^3]: S_n 3/(5a) ((1 + a x_1)^(5/3) - 1), a = 3f/R_n."""
        return _frontal_volume_kernel(self._cavitator)

    @property
    def volume(self) -> float:
        """Cavity volume [m^3].

        Frontal part: exact integral of eq. (6)/(8).  Living sections: integral of the cubic
        Hermite interpolant used by :meth:`query` over the path spacing ``h`` of neighbouring
        sections, ``h (S_a + S_b) / 2 + h^2 (m_a - m_b) / 12`` (trapezoid + slope correction,
        ``m = (dS/dt) / V_birth``, a newer, b older; exact for the parabola (7)).  Closure: the
        triangle from the oldest living section to the interpolated closure point.

        0 for an empty cavity (before :meth:`initialize_steady` or :meth:`advance`), as :attr:`length` and
        :attr:`max_diameter` (it was nan, 0/0 of the frontal integral with D_n = 0, before the review of
        2026-12-12).
        """
        if self._cavitator[-1] == 0.0:  # no cavitator stored yet (the flag of :meth:`query`)
            return 0.0
        return self._frontal_volume() + float(_sections_volume(self._sections, self._start, self._end))

    @property
    def max_diameter(self) -> float:
        """Largest section diameter 2 sqrt(S_max / pi) [m] among the living sections."""
        v = self._block
        s_max = float(v[_S].max()) if v.shape[1] else 0.0
        return 2.0 * math.sqrt(max(s_max, 0.0) / math.pi)

    def sections(self) -> dict:
        """Copy of the stored sections, oldest first: ``{field name: ndarray}`` (for plots/tests)."""
        v = self._block
        return {name: v[i].copy() for i, name in enumerate(FIELD_NAMES)}

    # ---------------------------------------------------------------------------------------
    # state
    # ---------------------------------------------------------------------------------------
    def get_state(self) -> dict:
        """JSON-safe state (lists and floats); :meth:`set_state` restores it bit-identically."""
        return {
            "version": 1,
            "max_sections": self.max_sections,
            "pressure_depth": self.pressure_depth,
            "lift_offset": self.lift_offset,
            "time": self.time,
            "path": self.path,
            "cavitator": self._cavitator.tolist(),
            "fields": list(FIELD_NAMES),
            "sections": self._block.tolist(),
        }

    def set_state(self, state: dict) -> None:
        """Restore a state produced by :meth:`get_state` (same ``max_sections``)."""
        where = "UnsteadyCavity.set_state"
        if state.get("version") != 1 or list(state.get("fields", ())) != list(FIELD_NAMES):
            raise ParameterError(f"{where}: state = <version {state.get('version')!r}> is not a "
                                 f"version-1 UnsteadyCavity state")
        if int(state["max_sections"]) != self.max_sections:
            raise ParameterError(f"{where}: max_sections = {state['max_sections']!r} differs from "
                                 f"this cavity's {self.max_sections}")
        if state.get("pressure_depth") != self.pressure_depth:
            raise ParameterError(f"{where}: pressure_depth = {state.get('pressure_depth')!r} differs from "
                                 f"this cavity's {self.pressure_depth!r}")
        if state.get("lift_offset", "section") != self.lift_offset:
            raise ParameterError(f"{where}: lift_offset = {state.get('lift_offset', 'section')!r} differs from "
                                 f"this cavity's {self.lift_offset!r}")
        sections = np.asarray(state["sections"], dtype=float).reshape(_NF, -1)
        n = sections.shape[1]
        self._sections[:, :n] = sections
        self._start, self._end = 0, n
        self._cavitator[:] = _stored_cavitator(state["cavitator"], where)
        self.time = float(state["time"])
        self.path = float(state["path"])
        self._length = None

    def copy(self) -> "UnsteadyCavity":
        """Independent copy (same sections, same time)."""
        other = UnsteadyCavity(self.max_sections, self.pressure_depth, self.lift_offset)
        n = self._end - self._start
        other._sections[:, :n] = self._block
        other._start, other._end = 0, n
        other._cavitator[:] = self._cavitator
        other.time = self.time
        other.path = self.path
        return other
