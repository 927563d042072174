"""Planing and ricochet of the afterbody on the cavity wall (literature relations).

The paper computes these forces with its refs. [9, 14] and does not print them. The relations
here are taken from the wider literature; what is verified and what is recalled is stated for
each one (see also ``docs/physics-planing-fins.md``).

Geometry (any direction around the axis)
----------------------------------------
At a body station (normally the transom) the body section is a circle of radius R about the body
axis and the cavity section a circle of radius R_c about the cavity axis. With ``e`` the unit vector,
normal to the cavity axis, from the cavity centre towards the body's deepest point, the immersion is

    h = |d| + R - R_c,        d = offset of the body axis from the cavity axis, normal to it,

and the gap is Delta = R_c - R. The water pushes the body back along ``-e`` (the inward normal of
the wall at the contact): ricochet off the lower wall when ``e`` points down, off the upper wall
when it points up, off a side wall otherwise. See :func:`contact_geometry`.

Normal force, model "logvinovich" (default)
-------------------------------------------
Logvinovich's planing formula for a cylinder of radius R planing on the wall of a cavity of radius
R_c, in the form of the supercavitating-vehicle control benchmark [DK03]:

    F = pi rho V^2 R^2 [1 - (Delta'/(h' + Delta'))^2] (1 + h')/(1 + 2 h') alpha,
    h' = h / R,  Delta' = (R_c - R) / R,

alpha the angle between the body generatrix and the cavity wall in the plane of contact. [DK03]
writes F with a minus sign because it is the force along +y of a body whose transom dips below
the lower wall; here the magnitude is returned and the direction is ``-e``.

Status: RECALLED from [DK03] (also used in [Mok10] section 2.4 and [Van07]), checked against the
form quoted in ``shared/design/physics-notes.md`` section 4; the original text of [DK03] and of
Logvinovich [L72] could not be opened from this workplace. Its algebraic limits are tested.

Model "logvinovich-nonlinear"
-----------------------------
The same relation with alpha replaced by sin(alpha) cos(alpha), the form used for large planing
angles in the SCAV-type models (Kirschner et al. [K02]; [Mok10] section 2.4.1, "nonlinear
expression"). Status: RECALLED, not verified. It equals the default to O(alpha^3).

Model "logvinovich-unsteady" (momentum / impulse form)
-----------------------------------------------------
Slender-body (cross-flow momentum) theory - Logvinovich's principle applied to the planing body,
the method of the von Karman-Wagner impact theory and of the strip models of planing hulls
(Zarnick [Z78]) - gives the normal force of a body crossing a free surface as the rate of change of
the momentum m w of the water layers it passes: with x along the body, a layer moving aft past the
body at V, w the velocity with which the body section at x pushes the layer and m(h) the added mass
per unit length of the wetted section,

    f(x, t) = D/Dt (m w),   D/Dt = d/dt - V d/dx (following the layer),
    F = int f dx = V m(h_T) w_T + d/dt int_0^l m w dx.

The first term is the momentum carried off past the transom (m = 0 at the leading edge of the
wetted strip), the second the IMPULSE term: the momentum stored in the wetted strip changes when
the immersion changes. Steady (w = V alpha) the force is V^2 alpha m(h_T), which is the [DK03]
formula above when m(h) = pi rho R^2 [1 - (Delta'/(h'+Delta'))^2] (1+h')/(1+2h') (DERIVED: this
reading of Logvinovich's factor as the added mass of the wetted transom section is ours; it keeps
the published steady force unchanged, and m -> pi rho R^2 / 2 at deep immersion). With the
immersion rate hdot (the ``immersion_rate`` of :func:`planing_incidence`):

    w = V alpha + hdot,   F = V m(h) w + w (dM_w/dh) hdot,   M_w(h) = int_0^l m(h - alpha x) dx,

on the straight-wall, straight-generatrix strip of :func:`planing_wetted_area` (l = h/alpha):
dM_w/dh = m(h)/alpha, so that F = m(h) V^2 alpha (1 + hdot/(V alpha))^2. Linearised in hdot the
rate coefficient is 2 V m(h), TWICE that of the quasi-steady form (where hdot enters only through
the incidence): the damping the [DK03] form lacks is the impulse of the wetted strip, and it is as
large as the term already kept, not larger. Terms in dw/dt and dalpha/dt (added-mass forces of the
strip, M_w ~ m l / 2, a fraction of a kilogram for the section 5 vehicle at 1 mm immersion against
I_z / (L - x_c)^2 = 225 kg at the transom) are dropped.

Status: the momentum principle is textbook slender-body theory (RECALLED: [Z78], [L72]). Vasin &
Paryshev [VP01] (immersion of a cylinder through a cylindrical free surface) and Paryshev [P06] are
the specific sources for the cavity-wall case, but their texts could not be opened here (no stored
copy found by search): whether their relations coincide with this one is NOT verified. No constant
is taken from them: the added mass is the one implied by the [DK03] steady formula, and nothing is
calibrated.

Option ``exit_separation=True`` (an ASSUMPTION, recalled from the water-exit practice of the
Wagner-type strip models, not verified): the impulse term is kept only while it pushes
(w (dM_w/dh) hdot > 0), i.e. the momentum given to the water as the body enters is not returned
when it leaves. Default False: the plain momentum relation above, with no further assumption (it
is also the form the linearisation represents: it is smooth at hdot = 0). Both were measured
(docs/physics-planing-fins.md section 3a); the default was chosen on this ground, not on the
measured outcome. In either form F >= 0 and F = 0 when w <= 0 (no suction).

Through the shared signature :func:`planing_normal_force` the immersion rate cannot be separated
from the incidence, so ``model="logvinovich-unsteady"`` there equals "logvinovich" (impulse term
zero); the full relation is :func:`unsteady_planing_normal_force` /
:func:`unsteady_normal_force_kernel`, which ``VehicleDynamics.loads`` calls for that model with the
geometric incidence and the immersion rate separately (FMU ``planing_model = 2``).

Model "strip" (the law at every body station)
--------------------------------------------
For a body wetted along its length (docs/rig-runs.md sections 18-19): at each of
``dynamics.STRIP_STATIONS`` stations the transom law's momentum flux P(s) = V m(h) w, w = V alpha + k hdot (the
model "logvinovich" force at that station's immersion, incidence and body radius, the frustum's generatrix
slope included), and the body carries the rise of P between two stations, floored at 0 (no suction), at the aft
one's contact point. Its total is the sum of the rises of P along the body; where only the transom is wetted it
is the transom law. DERIVED here (the strip reading of model "logvinovich-unsteady" above, without its impulse
term), not verified against [VP01]/[P06]; ``dynamics.strip_planing_kernel``. Through the shared signature of
:func:`planing_normal_force` (one station) it equals "logvinovich".

Choices made here (ASSUMPTIONS, each with its reason)
-----------------------------------------------------
* ``alpha <= 0`` gives no force. Reason: a negative alpha means the body is leaving the wall; the
  formula would give suction, which a free surface at cavity pressure cannot exert.
* A negative gap (cavity narrower than the body at the station) is replaced by 0 in the gap factor.
  Reason: the factor has a pole at h' = -Delta', i.e. inside the physically reachable range when
  Delta < 0; with Delta' = 0 the factor is 1 (full-width contact), the largest value it takes.
  Consequence: for Delta <= 0 the force jumps at h = 0 (the formula itself does, at Delta = 0).
* The factor is evaluated as h'(h' + 2 Delta')/(h' + Delta')^2, algebraically identical to
  1 - (Delta'/(h' + Delta'))^2 and free of 0/0 at Delta' = 0.
* Extrapolation: [DK03] uses the relation for immersions up to about the body radius. For larger
  h' the relation is evaluated as is; it tends to (pi/2) rho V^2 R^2 alpha (tested), half the
  slender-body normal force pi rho V^2 R^2 alpha of a fully wetted cylinder end.
* Point of action: the transom edge (the aft end of the wetted zone), as in [DK03].

References
----------
Bibliographic details recalled unless marked verified (docs/physics-planing-fins.md).

[DK03]  Dzielski, J., Kurdila, A., "A benchmark control problem for supercavitating vehicles and
        an initial investigation of solutions", Journal of Vibration and Control 9 (7), 791-804,
        2003 (planing force of the benchmark model).
[L72]   Logvinovich, G.V., "Hydrodynamics of free-boundary flows", Naukova Dumka, Kiev, 1969;
        English translation, Israel Program for Scientific Translations, Jerusalem, 1972.
[K02]   Kirschner, I.N., Kring, D.C., Stokes, A.W., Fine, N.E., Uhlman, J.S., "Control strategies
        for supercavitating vehicles", Journal of Vibration and Control 8 (2), 219-242, 2002.
[Mok10] Mokhtarzadeh, H., "Supercavitating vehicle modeling and dynamics for control", M.S. thesis,
        University of Minnesota, 2010, section 2.4 (table of contents verified, text not).
[Van07] Vanek, B., Bokor, J., Balas, G.J., Arndt, R.E.A., "Longitudinal motion control of a
        high-speed supercavitation vehicle", Journal of Vibration and Control 13 (2), 159-184, 2007.
[Z78]   Zarnick, E.E., "A nonlinear mathematical model of motions of a planing boat in regular waves",
        David Taylor Naval Ship R&D Center, Report DTNSRDC-78/032, 1978 (strip theory of impacting
        sections, force = D/Dt of added mass times normal velocity).
[VP01]  Vasin, A.D., Paryshev, E.V., "Immersion of a cylinder in a fluid through a cylindrical free
        surface", Fluid Dynamics 36 (2), 2001 (title as given in the brief; text not seen).
[P06]   Paryshev, E.V., "Approximate mathematical models in high-speed hydrodynamics", Journal of
        Engineering Mathematics 55, 2006 (text not seen).
[SS07]  Savchenko, Yu.N., Savchenko, G.Yu., "Cylinder gliding on the supercavern surface", Applied
        Hydromechanics 9 (81), no. 1, 81-85, 2007 (in Russian; abstract verified: the lift of a
        cylinder gliding in a semicircular trough is 3-4 times the flat-surface value as the
        cylinder radius approaches the trough radius; the approximation relations are not
        available here and are NOT implemented).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import friction
from .checks import ParameterError, check_finite, check_positive, check_range, check_scalars
from .fast_paths import apply_kernel, finite_vector, jitable, stack_components

#: Planing normal-force models (see the module docstring). Index = the FMU parameter ``planing_model``.
PLANING_MODELS = ("logvinovich", "logvinovich-nonlinear", "logvinovich-unsteady", "strip")
#: Default model: the [DK03] form, the one whose constants are best documented in the control
#: literature and the one the physics notes propose; linear in alpha like the paper's eq. (1).
DEFAULT_PLANING_MODEL = "logvinovich"

#: Default threshold of :func:`wall_of_contact`: cos(45 deg) [1]. A contact direction within 45 deg of
#: straight down is the lower wall, within 45 deg of straight up the upper wall. ASSUMPTION (a
#: classification for output only; it does not change any force).
WALL_CLASS_THRESHOLD = math.cos(math.radians(45.0))

#: Contact classes returned by :func:`wall_of_contact`.
NO_CONTACT, LOWER_WALL, UPPER_WALL, OTHER_WALL = 0, 1, 2, 3

#: Earth-frame "up" (docs/architecture.md: y_E vertical up).
_UP_E = np.array([0.0, 1.0, 0.0])

#: Relative size below which an offset vector counts as zero (concentric sections) [1].
_CONCENTRIC_TOLERANCE = 1e-12


def _scalar_or_array(value):
    arr = np.asarray(value, dtype=float)
    return float(arr) if arr.ndim == 0 else arr


def _check_model(model, where):
    if model not in PLANING_MODELS:
        raise ParameterError(f"{where}: model = {model!r} is not one of {PLANING_MODELS}")


@jitable
def gap_factor_kernel(relative_immersion, relative_gap):
    """Scalar kernel of :func:`gap_factor` (floats, no checks)."""
    h = max(relative_immersion, 0.0)
    g = max(relative_gap, 0.0)
    if h > 0.0:
        denominator = (h + g) * (h + g)  # x * x, not x ** 2: inf rather than OverflowError
        return h * (h + 2.0 * g) / (denominator if denominator > 0.0 else 1.0)  # 1.0: (h + g)^2 underflows
    return 0.0


def gap_factor(relative_immersion, relative_gap):
    """Logvinovich gap factor 1 - (Delta'/(h' + Delta'))^2 [1], [DK03].

    Evaluated as h'(h' + 2 Delta')/(h' + Delta')^2 (identical, no 0/0 at Delta' = 0). A negative
    gap is replaced by 0 (module docstring, ASSUMPTION). Zero where h' <= 0.

    Parameters
    ----------
    relative_immersion : float or array_like
        h' = h / R [1].
    relative_gap : float or array_like
        Delta' = (R_c - R) / R [1].

    Both finite (a nan or inf gave nan, or 1 for -inf, before the review of 2026-12-12): otherwise
    :class:`ParameterError`.

    Returns
    -------
    float or ndarray
        Factor in [0, 1].
    """
    check_finite("relative_immersion", relative_immersion, "gap_factor")
    check_finite("relative_gap", relative_gap, "gap_factor")
    return apply_kernel(gap_factor_kernel, relative_immersion, relative_gap)


@jitable
def immersion_factor_kernel(relative_immersion):
    """Scalar kernel of :func:`immersion_factor` (floats, no checks)."""
    h = max(relative_immersion, 0.0)
    return (1.0 + h) / (1.0 + 2.0 * h)


def immersion_factor(relative_immersion):
    """Logvinovich immersion factor (1 + h')/(1 + 2 h') [1], [DK03]; 1 at h' = 0, 1/2 as h' -> inf.

    Parameters
    ----------
    relative_immersion : float or array_like
        h' = h / R [1], finite (h' <= 0 counts as 0; a nan or inf gave nan before the review of
        2026-12-12, now :class:`ParameterError`).

    Returns
    -------
    float or ndarray
        Factor in [1/2, 1].
    """
    check_finite("relative_immersion", relative_immersion, "immersion_factor")
    return apply_kernel(immersion_factor_kernel, relative_immersion)


@jitable
def _angle_term(incidence, model):
    """alpha ("logvinovich", "logvinovich-unsteady" at zero immersion rate, "strip" at one station) or
    sin(alpha) cos(alpha) ("logvinovich-nonlinear"), clipped at 0 (float)."""
    term = math.sin(incidence) * math.cos(incidence) if model == "logvinovich-nonlinear" else incidence
    return max(term, 0.0)


@jitable
def normal_force_kernel(immersion, gap, incidence, body_radius, speed, density, model=DEFAULT_PLANING_MODEL):
    """Scalar kernel of :func:`planing_normal_force` [N] on floats, without its checks.

    The time loop's fast path (``dynamics``): the caller guarantees a valid model, finite values,
    |incidence| <= pi/2, body_radius > 0, speed >= 0 and density > 0.
    """
    h_rel = immersion / body_radius
    if not h_rel > 0.0:
        return 0.0
    g_rel = gap / body_radius
    return (math.pi * density * (speed * speed) * (body_radius * body_radius) * gap_factor_kernel(h_rel, g_rel)
            * immersion_factor_kernel(h_rel) * _angle_term(incidence, model))


def _check_normal_force_arguments(where, immersion, gap, incidence, body_radius, speed, density, model):
    _check_model(model, where)
    check_finite("immersion", immersion, where)
    check_finite("gap", gap, where)
    check_range("incidence", incidence, -math.pi / 2, math.pi / 2, where, "rad")
    check_positive("body_radius", body_radius, where, "m")
    check_range("speed", speed, 0.0, math.inf, where, "m/s")
    check_positive("density", density, where, "kg/m^3")


def planing_normal_force(immersion, gap, incidence, body_radius, speed, density,
                         model=DEFAULT_PLANING_MODEL):
    """Normal planing force on the afterbody [N] (magnitude, >= 0).

    Acts on the body along the inward normal ``-e`` of the cavity wall at the contact (pushing the
    body back towards the cavity axis), at the transom. Model "logvinovich" ([DK03], default):

        F = pi rho V^2 R^2 [1 - (Delta'/(h'+Delta'))^2] (1+h')/(1+2h') alpha,

    "logvinovich-nonlinear" ([K02], [Mok10]): alpha -> sin(alpha) cos(alpha). Zero when
    ``immersion <= 0`` or ``incidence <= 0``. Vectorised (numpy broadcasting).

    Parameters
    ----------
    immersion : float or array_like
        h [m]: depth of the body's deepest point below the cavity wall at the station; <= 0 means
        no contact.
    gap : float or array_like
        Delta = R_c - R [m] at the station; may be negative (treated as 0, module docstring).
    incidence : float or array_like
        alpha [rad]: angle between the body generatrix and the cavity wall in the plane of contact,
        positive when the body digs into the wall going aft, including the immersion-rate term;
        form it with :func:`planing_incidence`. Valid range [-pi/2, pi/2].
    body_radius : float or array_like
        R [m] at the station, > 0.
    speed : float or array_like
        V [m/s], the speed of the body relative to the water, >= 0.
    density : float
        rho [kg/m^3], > 0.
    model : str
        One of :data:`PLANING_MODELS`.

    Returns
    -------
    float or ndarray
        F [N] >= 0.
    """
    where = "planing_normal_force"
    _check_normal_force_arguments(where, immersion, gap, incidence, body_radius, speed, density, model)
    return apply_kernel(normal_force_kernel, immersion, gap, incidence, body_radius, speed, density, model=model)


# ---------------------------------------------------------------------------------------------
# Model "logvinovich-unsteady": the momentum (impulse) form of the same relation
# ---------------------------------------------------------------------------------------------

@jitable
def added_mass_per_length_kernel(immersion, gap, body_radius, density):
    """Scalar kernel of :func:`planing_added_mass_per_length` (floats, no checks)."""
    h_rel = immersion / body_radius
    if not h_rel > 0.0:
        return 0.0
    return (math.pi * density * body_radius * body_radius * gap_factor_kernel(h_rel, gap / body_radius)
            * immersion_factor_kernel(h_rel))


def planing_added_mass_per_length(immersion, gap, body_radius, density):
    """Added mass per unit length of the wetted section at the transom, m(h) [kg/m] (DERIVED).

        m(h) = pi rho R^2 [1 - (Delta'/(h' + Delta'))^2] (1 + h')/(1 + 2 h'),

    the factor of the Logvinovich / [DK03] formula read as a momentum flux: F = V m(h) (V alpha), the
    slender-body (cross-flow momentum) result for the transom section, V alpha being the normal
    velocity with which the body section pushes the water layer it is passing (module docstring,
    model "logvinovich-unsteady"). Zero for h <= 0; tends to (pi/2) rho R^2 for h' -> inf.

    Parameters
    ----------
    immersion, gap, body_radius : float or array_like
        h, Delta = R_c - R, R [m] (as :func:`planing_normal_force`).
    density : float
        rho [kg/m^3].

    Returns
    -------
    float or ndarray
        m [kg/m] >= 0.
    """
    where = "planing_added_mass_per_length"
    check_finite("immersion", immersion, where)
    check_finite("gap", gap, where)
    check_positive("body_radius", body_radius, where, "m")
    check_positive("density", density, where, "kg/m^3")
    return apply_kernel(added_mass_per_length_kernel, immersion, gap, body_radius, density)


@jitable
def _added_mass_slope(immersion, gap, body_radius, density):
    """dm/dh [kg/m^2] of :func:`added_mass_per_length_kernel` (analytic; floats, h > 0)."""
    h = immersion / body_radius
    g = max(gap / body_radius, 0.0)
    gap_f = gap_factor_kernel(h, g)
    gap_slope = 2.0 * g * g / ((h + g) ** 3)                 # d/dh' [1 - (g/(h+g))^2]
    imm_f = immersion_factor_kernel(h)
    imm_slope = -1.0 / ((1.0 + 2.0 * h) ** 2)                # d/dh' (1+h')/(1+2h')
    return math.pi * density * body_radius * (gap_slope * imm_f + gap_f * imm_slope)


@jitable
def wetted_momentum_gradient_kernel(immersion, gap, geometric_incidence, body_radius, density,
                                    wetted_length_limit=None):
    """d/dh of the added mass of the whole wetted strip, d/dh int_0^l m(h - alpha x) dx [kg/m] (floats).

    Straight generatrix and straight wall near the contact (the geometry of
    :func:`planing_wetted_area`): the immersion falls linearly from h at the transom to 0 at
    l = h / alpha ahead of it, l capped at ``wetted_length_limit``. Then the gradient is
    (m(h) - m(h - alpha l)) / alpha, = m(h) / alpha without the cap, and l dm/dh as alpha -> 0.
    For alpha <= 0 (the wall is not cut going aft) it is l_max dm/dh with the cap, 0 without it
    (ASSUMPTION: no wetted strip can be defined).
    """
    if not immersion > 0.0:
        return 0.0
    limit = math.inf if wetted_length_limit is None else float(wetted_length_limit)
    if geometric_incidence > 0.0:
        length = min(immersion / geometric_incidence, limit)
        if length * geometric_incidence >= immersion:      # uncapped: m(0) = 0
            return added_mass_per_length_kernel(immersion, gap, body_radius, density) / geometric_incidence
        if length * geometric_incidence > 1e-9 * immersion:
            lower = immersion - geometric_incidence * length
            return (added_mass_per_length_kernel(immersion, gap, body_radius, density)
                    - added_mass_per_length_kernel(lower, gap, body_radius, density)) / geometric_incidence
        return length * _added_mass_slope(immersion, gap, body_radius, density)
    if math.isfinite(limit):
        return limit * _added_mass_slope(immersion, gap, body_radius, density)
    return 0.0


@jitable
def unsteady_normal_force_kernel(immersion, gap, geometric_incidence, immersion_rate, body_radius, speed,
                                 density, wetted_length_limit=None, exit_separation=False):
    """Scalar kernel of :func:`unsteady_planing_normal_force` [N] (floats, no checks)."""
    mass = added_mass_per_length_kernel(immersion, gap, body_radius, density)
    if not mass > 0.0:
        return 0.0
    normal_velocity = speed * geometric_incidence + immersion_rate       # w at the transom [m/s]
    if not normal_velocity > 0.0:
        return 0.0                                                       # no suction (module docstring)
    flux = speed * mass * normal_velocity                                # V m(h) w
    if immersion_rate == 0.0:
        return flux
    product = normal_velocity * immersion_rate
    if product == 0.0:
        return flux        # also when w hdot underflows: 0 * (an unbounded strip's inf) would be nan
    impulse = product * wetted_momentum_gradient_kernel(immersion, gap, geometric_incidence, body_radius,
                                                        density, wetted_length_limit)   # w dM/dt
    if exit_separation:
        impulse = max(impulse, 0.0)
    return max(flux + impulse, 0.0)


@jitable
def unsteady_pressure_drag_kernel(immersion, gap, geometric_incidence, immersion_rate, body_radius, speed, density,
                                  wetted_length_limit=None, exit_separation=False):
    """Pressure drag F_n sin(alpha_eff) [N] of the unsteady model, alpha_eff = alpha + hdot/V clipped to
    [0, pi/2] (floats, no checks; as :func:`pressure_drag_kernel`)."""
    normal = unsteady_normal_force_kernel(immersion, gap, geometric_incidence, immersion_rate, body_radius, speed,
                                          density, wetted_length_limit, exit_separation)
    effective = geometric_incidence + (immersion_rate / speed if speed > 0.0 else 0.0)
    return normal * math.sin(min(max(effective, 0.0), 0.5 * math.pi))


def unsteady_planing_normal_force(immersion, gap, geometric_incidence, immersion_rate, body_radius, speed,
                                  density, wetted_length_limit=None, exit_separation=False):
    """Normal planing force of model "logvinovich-unsteady" [N] (magnitude, >= 0).

    Slender-body momentum form (Logvinovich's principle for the planing body; module docstring):

        F = V m(h) w + w (dM_w/dh) hdot,      w = V alpha + hdot,
        M_w = int_0^l m(h - alpha x) dx,      m(h) = pi rho R^2 [1-(D'/(h'+D'))^2] (1+h')/(1+2h'),

    the first term the momentum carried off past the transom (the [DK03] force with the immersion-rate
    term w/V in the incidence), the second the rate of change of the momentum of the wetted strip
    (the impulse term the quasi-steady form lacks). Terms in dw/dt and dalpha/dt are dropped (their
    added mass is that of a strip a few centimetres long; module docstring). Without a cap on the
    wetted length, F = m(h) V^2 alpha (1 + hdot/(V alpha))^2: linearised in hdot, twice the rate
    coefficient of the quasi-steady form. Scalars only.

    Parameters
    ----------
    immersion : float
        h [m] at the transom (<= 0: no contact, F = 0).
    gap : float
        Delta = R_c - R [m] (negative treated as 0).
    geometric_incidence : float
        alpha [rad]: body slope minus wall slope in the plane of contact, WITHOUT the immersion-rate
        term (:func:`planing_incidence` with ``immersion_rate = 0``); [-pi/2, pi/2].
    immersion_rate : float
        hdot [m/s]: velocity of the transom relative to the water along the contact direction e
        (the ``immersion_rate`` of :func:`planing_incidence`).
    body_radius : float
        R [m] > 0.
    speed : float
        V [m/s] >= 0.
    density : float
        rho [kg/m^3] > 0.
    wetted_length_limit : float, optional
        Cap [m] of the wetted strip length h/alpha (e.g. the length of the cylindrical afterbody);
        None: no cap (and no impulse term when alpha <= 0). Without a cap the impulse term grows
        like m hdot^2 / alpha as alpha -> 0+ with hdot != 0 (the strip h/alpha becomes infinitely
        long): give a cap in a time loop.
    exit_separation : bool
        False (default): the plain momentum relation (the impulse term with its sign). True: drop the
        impulse term while it would reduce the force (ASSUMPTION, module docstring).

    Returns
    -------
    float
        F [N] >= 0. With ``immersion_rate = 0`` it equals ``planing_normal_force(..., "logvinovich")``.
    """
    where = "unsteady_planing_normal_force"
    check_range("geometric_incidence", geometric_incidence, -math.pi / 2, math.pi / 2, where, "rad")
    _check_normal_force_arguments(where, immersion, gap, geometric_incidence, body_radius, speed, density,
                                  "logvinovich-unsteady")
    check_finite("immersion_rate", immersion_rate, where)
    if wetted_length_limit is not None:
        check_positive("wetted_length_limit", wetted_length_limit, where, "m")
    check_scalars(where, immersion=immersion, gap=gap, geometric_incidence=geometric_incidence,
                  immersion_rate=immersion_rate, body_radius=body_radius, speed=speed, density=density,
                  wetted_length_limit=wetted_length_limit)
    return unsteady_normal_force_kernel(float(immersion), float(gap), float(geometric_incidence),
                                        float(immersion_rate), float(body_radius), float(speed), float(density),
                                        wetted_length_limit, bool(exit_separation))


def planing_incidence(body_slope_rel_axis, wall_slope, immersion_rate, speed):
    """Planing incidence alpha [rad] = body_slope_rel_axis - wall_slope + immersion_rate / speed.

    All in the plane of contact (the plane through the cavity axis and the contact direction
    ``e``), s the arc length along the cavity axis going aft (from the cavitator to the closure):

    * ``body_slope_rel_axis``: angle of the body generatrix at the contact to the cavity axis,
      positive when the generatrix moves outward (along ``e``) going aft. For a cylinder it is
      the angle between the body axis and the cavity axis projected on the contact plane; see
      :func:`body_slope_in_contact_plane`.
    * ``wall_slope``: angle of the cavity wall to the cavity axis at the station, positive when the
      cavity widens going aft (atan dR_c/ds at the station of contact).
    * ``immersion_rate``: the velocity [m/s] of the transom point along ``e`` relative to the cavity
      profile, which travels with the cavitator along the path on which the transom's section was
      laid: ``(v_transom - V_n p_path) . e`` (as ``VehicleDynamics.loads`` forms it; zero in steady
      motion). This is the immersion-rate term of the unsteady planing models (the w/V of [DK03]).
      The wall's own expansion must NOT be subtracted from it: it is already in ``wall_slope`` (a
      section expanding at dR_c/dt is seen by the body passing at speed V as the slope dR_c/dt / V). Checks: steady motion with an
      angle of attack (velocity along the cavity axis) gives alpha = body slope - wall slope; a body
      sliding along its own tilted axis gives body slope + immersion_rate/V = 0, i.e. its surface does
      not impinge on the water. The quasi-steady linearisation immersion_rate / V (not atan) is used,
      as in [DK03].

    Parameters
    ----------
    body_slope_rel_axis, wall_slope : float or array_like
        [rad].
    immersion_rate : float or array_like
        [m/s].
    speed : float or array_like
        [m/s], > 0.

    Returns
    -------
    float or ndarray
        alpha [rad].
    """
    where = "planing_incidence"
    check_finite("body_slope_rel_axis", body_slope_rel_axis, where)
    check_finite("wall_slope", wall_slope, where)
    check_finite("immersion_rate", immersion_rate, where)
    check_positive("speed", speed, where, "m/s")
    alpha = (np.asarray(body_slope_rel_axis, dtype=float) - np.asarray(wall_slope, dtype=float)
             + np.asarray(immersion_rate, dtype=float) / np.asarray(speed, dtype=float))
    return _scalar_or_array(alpha)


def _check_finite(name, value, where):
    """``checks.check_finite`` with a cheap first test for float arrays (fast_paths.finite_vector)."""
    if not finite_vector(value):
        check_finite(name, value, where)


def _unit(vectors, name, where):
    v = np.asarray(vectors, dtype=float)
    if v.shape == (3,) and finite_vector(v):  # the common case, without numpy's reductions
        x, y, z = v.tolist()
        norm = math.sqrt(x * x + y * y + z * z)
        if norm > 0.0:
            return v / norm
    check_finite(name, v, where)
    if v.shape[-1:] != (3,):
        raise ParameterError(f"{where}: {name} must have a last dimension of 3, got shape {v.shape}")
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    if np.any(norm <= 0.0):
        raise ParameterError(f"{where}: {name} = {v} has zero length")
    return v / norm


def contact_geometry(body_axis_point, body_axis_direction, body_radius, cavity_centre,
                     cavity_radius, cavity_axis_direction):
    """Immersion, contact direction and gap of a body section in a cavity section.

    Works in any direction around the axis and is vectorised over stations: vectors have a last
    dimension of 3 and broadcast with the radii (e.g. points (n, 3), radii (n,)).

    Method: d = projection, normal to the cavity axis, of (body axis point - cavity centre);
    e = d/|d|; h = |d| + R - R_c; Delta = R_c - R. APPROXIMATION: the body section is taken as a
    circle of radius R in the cavity's section plane, exact when the two axes are parallel; for an
    angle theta between them the cut of a cylinder is an ellipse of semi-axis R/cos(theta), so h is
    underestimated by at most R (1/cos(theta) - 1) (0.13 % of R at theta = 0.05 rad).
    ``body_axis_direction`` is checked but enters only through that neglected term; use it with
    :func:`body_slope_in_contact_plane`.

    Parameters
    ----------
    body_axis_point : array_like (..., 3)
        Point of the body axis at the station (e.g. the transom centre), earth frame [m].
    body_axis_direction : array_like (..., 3)
        Body axis direction (towards the nose, x_b in E); normalised here.
    body_radius : float or array_like (...)
        R [m], > 0.
    cavity_centre : array_like (..., 3)
        Centre of the cavity section at the station [m].
    cavity_radius : float or array_like (...)
        R_c [m], >= 0 (0: no cavity at the station, the section is fully wetted).
    cavity_axis_direction : array_like (..., 3)
        Tangent of the cavity axis at the station (either sense); normalised here.

    Returns
    -------
    immersion : float or ndarray
        h [m] (> 0 in contact).
    direction : ndarray (..., 3)
        Unit vector e from the cavity centre towards the body's deepest point, normal to the cavity
        axis; the zero vector when the sections are concentric (no preferred direction).
    gap : float or ndarray
        Delta = R_c - R [m].
    """
    where = "contact_geometry"
    check_positive("body_radius", body_radius, where, "m")
    check_range("cavity_radius", cavity_radius, 0.0, math.inf, where, "m")
    _unit(body_axis_direction, "body_axis_direction", where)
    axis = _unit(cavity_axis_direction, "cavity_axis_direction", where)
    point = np.asarray(body_axis_point, dtype=float)
    centre = np.asarray(cavity_centre, dtype=float)
    _check_finite("body_axis_point", point, where)
    _check_finite("cavity_centre", centre, where)
    for name, vector in (("body_axis_point", point), ("cavity_centre", centre)):
        if vector.shape[-1:] != (3,):
            raise ParameterError(f"{where}: {name} must have a last dimension of 3, got shape {vector.shape}")
    immersion, e_x, e_y, e_z, gap = apply_kernel(
        contact_geometry_kernel, point[..., 0], point[..., 1], point[..., 2], centre[..., 0], centre[..., 1],
        centre[..., 2], axis[..., 0], axis[..., 1], axis[..., 2], body_radius, cavity_radius, outputs=5)
    return immersion, stack_components(e_x, e_y, e_z), gap


@jitable
def offset_normal_to_axis(point_x, point_y, point_z, centre_x, centre_y, centre_z, axis_x, axis_y, axis_z):
    """``point - centre`` with its component along the axis (any non-zero length, normalised here) removed:
    the offset d of :func:`contact_geometry`, as three floats [m]."""
    norm = math.sqrt(axis_x * axis_x + axis_y * axis_y + axis_z * axis_z)
    ax, ay, az = axis_x / norm, axis_y / norm, axis_z / norm
    dx, dy, dz = point_x - centre_x, point_y - centre_y, point_z - centre_z
    along = dx * ax + dy * ay + dz * az
    return dx - along * ax, dy - along * ay, dz - along * az


@jitable
def contact_geometry_kernel(point_x, point_y, point_z, centre_x, centre_y, centre_z, axis_x, axis_y, axis_z,
                            body_radius, cavity_radius):
    """Scalar kernel of :func:`contact_geometry` on floats, without its checks.

    The time loop's fast path (``dynamics``). The cavity axis (any non-zero length) is normalised
    here. Returns ``(immersion, e_x, e_y, e_z, gap)`` (the direction e as three floats, all zero when
    the sections are concentric).
    """
    dx, dy, dz = offset_normal_to_axis(point_x, point_y, point_z, centre_x, centre_y, centre_z, axis_x, axis_y, axis_z)
    distance = math.sqrt(dx * dx + dy * dy + dz * dz)
    scale = max(body_radius + cavity_radius, 1.0)
    if distance <= _CONCENTRIC_TOLERANCE * scale:
        e_x = e_y = e_z = 0.0
    else:
        e_x, e_y, e_z = dx / distance, dy / distance, dz / distance
    return distance + body_radius - cavity_radius, e_x, e_y, e_z, cavity_radius - body_radius


def body_slope_in_contact_plane(body_axis_direction, cavity_axis_direction, direction,
                                generatrix_slope=0.0):
    """Angle [rad] of the body generatrix to the cavity axis in the plane of contact.

    Positive when the generatrix moves outward (along ``direction``) going aft: the
    ``body_slope_rel_axis`` of :func:`planing_incidence`. With b the body axis (towards the nose) and
    a the cavity axis tangent oriented aft, the body axis slope is atan2((-b).e, (-b).a); the
    generatrix adds atan(generatrix_slope), the rate dR/dx of the body radius going aft (0 for a
    cylinder, negative for a boat-tail).

    Parameters
    ----------
    body_axis_direction : array_like (..., 3)
        Body axis towards the nose.
    cavity_axis_direction : array_like (..., 3)
        Cavity axis tangent; its sense is taken so that it points aft (along -b).
    direction : array_like (..., 3)
        Contact direction e of :func:`contact_geometry` (zero vector: slope 0 is returned).
    generatrix_slope : float or array_like
        dR/dx going aft [1].

    Returns
    -------
    float or ndarray
        [rad].
    """
    where = "body_slope_in_contact_plane"
    _unit(body_axis_direction, "body_axis_direction", where)
    _unit(cavity_axis_direction, "cavity_axis_direction", where)
    body = np.asarray(body_axis_direction, dtype=float)
    axis = np.asarray(cavity_axis_direction, dtype=float)
    e = np.asarray(direction, dtype=float)
    _check_finite("direction", e, where)
    if e.shape[-1:] != (3,):
        raise ParameterError(f"{where}: direction must have a last dimension of 3, got shape {e.shape}")
    check_finite("generatrix_slope", generatrix_slope, where)
    return apply_kernel(body_slope_kernel, body[..., 0], body[..., 1], body[..., 2], axis[..., 0], axis[..., 1],
                        axis[..., 2], e[..., 0], e[..., 1], e[..., 2], generatrix_slope)


@jitable
def body_slope_kernel(body_x, body_y, body_z, axis_x, axis_y, axis_z, e_x, e_y, e_z, generatrix_slope=0.0):
    """Scalar kernel of :func:`body_slope_in_contact_plane` on floats, without its checks.

    The time loop's fast path (``dynamics``). The body and cavity axes (any non-zero length) are
    normalised here; the cavity axis is turned to point aft.
    """
    body_norm = math.sqrt(body_x * body_x + body_y * body_y + body_z * body_z)
    aft_x, aft_y, aft_z = -(body_x / body_norm), -(body_y / body_norm), -(body_z / body_norm)
    axis_norm = math.sqrt(axis_x * axis_x + axis_y * axis_y + axis_z * axis_z)
    ax, ay, az = axis_x / axis_norm, axis_y / axis_norm, axis_z / axis_norm
    if aft_x * ax + aft_y * ay + aft_z * az < 0.0:
        ax, ay, az = -ax, -ay, -az
    if not math.sqrt(e_x * e_x + e_y * e_y + e_z * e_z) > 0.0:
        return 0.0
    slope = math.atan2(aft_x * e_x + aft_y * e_y + aft_z * e_z, aft_x * ax + aft_y * ay + aft_z * az)
    return slope + math.atan(generatrix_slope)


@dataclass(frozen=True)
class BodyWetting:
    """Where the body surface crosses the cavity wall, station by station (the planing law's domain).

    The planing relations of this module load the afterbody at the transom only: they describe a
    cylinder whose aft end is immersed in the wall over a wetted strip ahead of the transom ([DK03],
    [L72]; "Point of action" and "Extrapolation" in the module docstring: the relation is used for
    immersions up to about the body radius). Whether a state lies in that domain is a question of
    geometry, answered here for the whole body, station by station, on the body's own surface
    (:func:`body_wetting`). A body wetted ahead of its cylinder start (on the nose frustum)
    is outside the domain: the model applies no pressure load there (behind a cavity closure only the
    friction and buoyancy of the partial cavitation, ``dynamics``); a dry frustum is a necessary condition
    of the domain, not a sufficient one (docs/physics-planing-fins.md section 1a).

    Attributes
    ----------
    stations : ndarray (n,)
        Body stations behind the cavitator base [m], increasing.
    clearance : ndarray (n,)
        At each station, the cavity radius minus the distance from the cavity axis of the body's surface
        point nearest the wall [m] (< 0: the surface lies beyond the wall, wetted; behind the closure the
        cavity radius is 0 and the clearance minus that distance). nan where the state or the cavity is.
    cylinder_start : float
        Station where the body becomes cylindrical [m].
    length : float
        Body length, cavitator base to transom [m].
    """

    stations: np.ndarray
    clearance: np.ndarray
    cylinder_start: float
    length: float

    @property
    def wetted(self) -> np.ndarray:
        """Boolean per station: the body surface crosses the wall (clearance < 0)."""
        return self.clearance < 0.0

    @property
    def first_wetted_station(self) -> float:
        """Foremost wetted station [m]; nan when the body is dry at every station."""
        wetted = self.wetted
        return float(self.stations[np.argmax(wetted)]) if wetted.any() else math.nan

    @property
    def wetted_fraction(self) -> float:
        """Share of the stations that are wetted [1] (evenly spaced stations: the share of the length, to one
        station spacing); nan when a clearance is nan."""
        if np.isnan(self.clearance).any():
            return math.nan
        return float(np.count_nonzero(self.wetted)) / float(self.stations.size)

    @property
    def forebody_wetted(self) -> bool:
        """True when a station ahead of the cylinder start is wetted: outside the planing law's domain (to one
        station spacing: a frustum wetted between two stations is not seen)."""
        return bool(np.any(self.wetted & (self.stations < self.cylinder_start)))

    @property
    def transom_immersion(self) -> float:
        """Immersion at the last station (the transom) [m], 0 when it is dry, nan when its clearance is."""
        last = float(self.clearance[-1])
        return math.nan if math.isnan(last) else max(0.0, -last)

    @property
    def deepest_immersion(self) -> float:
        """Largest immersion along the body [m], 0 when it is dry everywhere, nan when a clearance is nan."""
        if np.isnan(self.clearance).any():
            return math.nan
        return max(0.0, -float(np.min(self.clearance)))


#: The body-section directions of :func:`body_wetting` (in the basis e1, e2 normal to the body axis): four,
#: from which the first harmonic of the clearance round the section gives the direction of the deepest point.
_RING_DIRECTIONS = ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))


@jitable
def point_clearance_kernel(point_x, point_y, point_z, centre_x, centre_y, centre_z, axis_x, axis_y, axis_z,
                           cavity_radius):
    """Cavity radius minus the point's distance from the cavity axis [m], both of the section through the point
    (< 0: the point lies beyond the wall)."""
    dx, dy, dz = offset_normal_to_axis(point_x, point_y, point_z, centre_x, centre_y, centre_z, axis_x, axis_y, axis_z)
    return cavity_radius - math.sqrt(dx * dx + dy * dy + dz * dz)


@jitable
def deepest_direction_kernel(c_plus_1, c_plus_2, c_minus_1, c_minus_2):
    """Direction (cos, sin in the basis e1, e2) of the least clearance round a body section from the clearances at
    e1, e2, -e1, -e2: the first harmonic of c(phi) = c0 - w . u(phi) + ..., w = ((c(-e1) - c(e1)) / 2,
    (c(-e2) - c(e2)) / 2). Returns ``(cos, sin, flag)``, flag 0.0 when w vanishes (no preferred direction)."""
    w1, w2 = 0.5 * (c_minus_1 - c_plus_1), 0.5 * (c_minus_2 - c_plus_2)
    norm = math.sqrt(w1 * w1 + w2 * w2)
    if norm <= _CONCENTRIC_TOLERANCE:
        return 1.0, 0.0, 0.0
    return w1 / norm, w2 / norm, 1.0


def check_stations(stations, length, where) -> np.ndarray:
    """``stations`` as a float array, refused (ParameterError naming ``where``) unless at least 2 finite, increasing
    values within [0, ``length``] [m]: the body stations of :func:`body_wetting` and ``VehicleDynamics.body_wetting``."""
    stations = np.asarray(stations, dtype=float)
    _check_finite("stations", stations, where)
    if stations.ndim != 1 or stations.size < 2 or np.any(np.diff(stations) <= 0.0):
        raise ParameterError(f"{where}: stations must be at least 2 increasing values [m], got {stations!r}")
    check_range("stations", stations, 0.0, float(length), where, "m")
    return stations


def body_wetting(stations, body_radius, body_axis_points, section_axes, query, cylinder_start,
                 length) -> BodyWetting:
    """The :class:`BodyWetting` of a body whose axis points and radii are given, in the cavity of ``query``.

    Method (DERIVED; checked against sampling every section circle, ``tests/unit/test_body_wetting.py``): at each
    station the body's section circle (in the plane normal to the body axis, spanned by ``section_axes``) is
    evaluated at four points, e1, e2, -e1, -e2 (:func:`point_clearance_kernel`, each in the cavity section through
    the point); the first harmonic of the clearance round the circle gives the direction of its minimum
    (:func:`deepest_direction_kernel`), evaluated too; the clearance is the least of the five. Exact when the
    clearance round the section is a constant plus a first harmonic (a circle offset in a cylinder, a tilt in a
    linear taper); else the error is that of the harmonics neglected. ``VehicleDynamics.body_wetting`` is the same,
    compiled (five queries per station).

    Parameters
    ----------
    stations : array_like (n,)
        Body stations behind the cavitator base [m], increasing, within [0, ``length``].
    body_radius : array_like (n,)
        Body radius at each station [m], > 0.
    body_axis_points : array_like (n, 3)
        Earth-frame point of the body axis at each station [m].
    section_axes : array_like (2, 3)
        Two orthonormal earth-frame vectors normal to the body axis (the body's y and z axes, ``R(q)`` columns 1
        and 2).
    query : callable
        ``query(points (n, 3)) -> (radius (n,), centre (n, 3), axis (n, 3))``: the cavity section through each
        point (``lambda p: cavity.query(p, return_axis=True)`` for an ``UnsteadyCavity``).
    cylinder_start, length : float
        [m], as :class:`BodyWetting`.
    """
    where = "body_wetting"
    check_positive("length", length, where, "m")
    stations = check_stations(stations, length, where)
    check_range("cylinder_start", cylinder_start, 0.0, float(length), where, "m")
    radius_body = np.broadcast_to(np.asarray(body_radius, dtype=float), stations.shape)
    check_positive("body_radius", radius_body, where, "m")
    points = np.asarray(body_axis_points, dtype=float).reshape(stations.size, 3)
    _check_finite("body_axis_points", points, where)
    axes = np.asarray(section_axes, dtype=float)
    if axes.shape != (2, 3) or not np.allclose(axes @ axes.T, np.eye(2), atol=1e-9):
        raise ParameterError(f"{where}: section_axes must be two orthonormal 3-vectors, got {axes!r}")

    def clearance_at(directions):  # directions (n, 2) in the basis e1, e2 -> clearance (n,)
        ring = points + radius_body[:, None] * (directions @ axes)
        radius, centre, axis = query(ring)
        return np.array([point_clearance_kernel(*ring[i], *centre[i], *axis[i], radius[i])
                         for i in range(stations.size)])

    ring = [clearance_at(np.tile(direction, (stations.size, 1))) for direction in _RING_DIRECTIONS]
    deepest = np.array([deepest_direction_kernel(ring[0][i], ring[1][i], ring[2][i], ring[3][i])
                        for i in range(stations.size)])
    clearance = np.minimum.reduce(ring)
    has = deepest[:, 2] > 0.0
    if has.any():
        clearance = np.where(has, np.minimum(clearance, clearance_at(deepest[:, :2])), clearance)
    return BodyWetting(stations, clearance, float(cylinder_start), float(length))


def wall_of_contact(direction_E, immersion=None, threshold=WALL_CLASS_THRESHOLD):
    """Classify the wall of contact: 0 none, 1 lower, 2 upper, 3 elsewhere (side walls).

    Lower wall when e . y_E <= -threshold (e points down), upper wall when e . y_E >= threshold.
    "None" when the direction is the zero vector or, if ``immersion`` is given, immersion <= 0.

    Parameters
    ----------
    direction_E : array_like (..., 3)
        Contact direction e in the earth frame (y_E up), from :func:`contact_geometry`.
    immersion : float or array_like, optional
        h [m]; without it only the direction is used.
    threshold : float
        In (0, 1]; default cos(45 deg) (:data:`WALL_CLASS_THRESHOLD`).

    Returns
    -------
    int or ndarray of int
    """
    where = "wall_of_contact"
    check_range("threshold", threshold, 0.0, 1.0, where, low_inclusive=False)
    e = np.asarray(direction_E, dtype=float)
    check_finite("direction_E", e, where)
    if e.shape[-1:] != (3,):
        raise ParameterError(f"{where}: direction_E must have a last dimension of 3, got shape {e.shape}")
    norm = np.linalg.norm(e, axis=-1)
    vertical = np.sum(e * _UP_E, axis=-1) / np.where(norm > 0.0, norm, 1.0)
    result = np.where(vertical <= -threshold, LOWER_WALL,
                      np.where(vertical >= threshold, UPPER_WALL, OTHER_WALL))
    no_contact = norm <= 0.0
    if immersion is not None:
        check_finite("immersion", immersion, where)
        no_contact = no_contact | (np.asarray(immersion, dtype=float) <= 0.0)
    result = np.where(no_contact, NO_CONTACT, result).astype(int)
    return int(result) if result.ndim == 0 else result


# ---------------------------------------------------------------------------------------------
# Drag along the body axis
# ---------------------------------------------------------------------------------------------

#: Gauss-Legendre nodes for the wetted-area integral [1] (16 points: exact to ~1e-6 for the smooth
#: integrand; the kink at the start of contact lies at an end of the interval).
_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(16)


def wetted_half_angle(immersion, gap, body_radius):
    """Half-angle [rad] of the wetted arc of the body section (geometry of two circles).

    The body circle (radius R) whose centre is d = h + Delta from the cavity centre (radius
    R_c = R + Delta) lies outside the cavity where cos(phi) > (R_c^2 - d^2 - R^2)/(2 d R), phi measured
    from the contact direction. 0 out of contact, pi when the whole section is wetted.
    Pure geometry (no literature needed); used only by the optional friction estimate.

    Parameters
    ----------
    immersion : float or array_like
        h [m], finite (<= 0: out of contact).
    gap : float or array_like
        Delta = R_c - R [m], finite.
    body_radius : float or array_like
        R [m], > 0.

    Returns
    -------
    float or ndarray
        Half-angle [rad] in [0, pi].

    Raises
    ------
    ParameterError
        For a nan or infinite argument or R <= 0 (before the review of 2026-12-12 a nan gave 0, "out of
        contact", an inf a numpy warning and nan, R = 0 a division by zero).
    """
    where = "wetted_half_angle"
    check_finite("immersion", immersion, where)
    check_finite("gap", gap, where)
    check_positive("body_radius", body_radius, where, "m")
    h = np.asarray(immersion, dtype=float)
    radius = np.asarray(body_radius, dtype=float)
    cavity = radius + np.asarray(gap, dtype=float)
    d = h + cavity - radius
    safe_d = np.where(np.abs(d) > 0.0, np.abs(d), 1.0)
    cosine = (np.maximum(cavity, 0.0) ** 2 - d ** 2 - radius ** 2) / (2.0 * safe_d * radius)
    angle = np.arccos(np.clip(cosine, -1.0, 1.0))
    angle = np.where(np.abs(d) > 0.0, angle, np.where(cavity < radius, math.pi, 0.0))
    return _scalar_or_array(np.where(h > 0.0, angle, 0.0))


def planing_wetted_area(immersion, gap, incidence, body_radius, wetted_length_limit):
    """Wetted area [m^2] of a cylindrical afterbody planing on the wall (geometric ESTIMATE).

    ASSUMPTION (own geometric estimate, not from the literature): straight generatrix and straight
    wall near the contact, so the immersion grows linearly from 0 at l_w = h/alpha ahead of the
    transom to h at the transom; no spray root rise. A = int_0^l_w 2 R phi_w(h - alpha x) dx,
    phi_w from :func:`wetted_half_angle`; l_w is capped at ``wetted_length_limit`` (the length of
    the afterbody that can touch, e.g. the cylinder length) because l_w -> inf as alpha -> 0.
    Scalar arguments only.
    """
    where = "planing_wetted_area"
    check_scalars(where, immersion=immersion, gap=gap, incidence=incidence, body_radius=body_radius,
                  wetted_length_limit=wetted_length_limit)
    check_positive("body_radius", body_radius, where, "m")
    check_positive("wetted_length_limit", wetted_length_limit, where, "m")
    check_finite("immersion", immersion, where)
    check_finite("gap", gap, where)
    check_finite("incidence", incidence, where)
    if immersion <= 0.0:
        return 0.0
    if incidence > 0.0:
        length = min(immersion / incidence, wetted_length_limit)
        slope = incidence
    else:
        length, slope = wetted_length_limit, 0.0
    x = 0.5 * length * (_GAUSS_NODES + 1.0)
    phi = np.asarray(wetted_half_angle(immersion - slope * x, gap, body_radius))
    return float(0.5 * length * np.sum(_GAUSS_WEIGHTS * 2.0 * body_radius * phi))


def _friction_coefficient(reynolds, formula):
    """c_f from :func:`supercav_fmu.friction.skin_friction_coefficient`, Re clipped into the formula's
    validity range (ASSUMPTION: c_f held constant outside it, so a slow contact does not stop a run)."""
    if formula not in friction.VALID_REYNOLDS:
        raise ParameterError(f"planing_drag: friction_formula = {formula!r} is not one of {friction.FORMULAS}")
    low, high = friction.VALID_REYNOLDS[formula]
    return float(friction.skin_friction_coefficient(min(max(float(reynolds), low), high), formula))


@jitable
def pressure_drag_kernel(immersion, gap, incidence, body_radius, speed, density, model=DEFAULT_PLANING_MODEL):
    """Scalar kernel of the pressure part of :func:`planing_drag`, F_n sin(max(alpha, 0)) [N]
    (floats, no checks; the conditions of :func:`normal_force_kernel`)."""
    normal = normal_force_kernel(immersion, gap, incidence, body_radius, speed, density, model)
    return normal * math.sin(max(incidence, 0.0))


def planing_drag(immersion, gap, incidence, body_radius, speed, density, model=DEFAULT_PLANING_MODEL,
                 kinematic_viscosity=None, wetted_length_limit=None,
                 friction_formula="prandtl-schlichting"):
    """Planing force component along the body axis, opposing the motion [N] (>= 0).

    Pressure part: F_n sin(alpha). The pressure acts normal to the body surface; resolved along the
    flow (the cavity wall direction) it gives the induced planing drag F_n tan(alpha) ~ F_n sin(alpha)
    (momentum deflection by the angle alpha). ASSUMPTION: the small difference between the body
    axis and the flow direction is neglected. [DK03] keeps no planing drag in its benchmark.

    Friction part (optional, only when ``kinematic_viscosity`` is given): q c_f(Re) A_w with A_w from
    :func:`planing_wetted_area` (own geometric ESTIMATE) and Re = V l_w / nu, l_w the wetted length.
    No spray drag: no published relation for the cavity-wall case was available here.

    Parameters
    ----------
    immersion, gap, incidence, body_radius, speed, density, model
        As :func:`planing_normal_force` (scalars when friction is requested).
    kinematic_viscosity : float, optional
        nu [m^2/s]; None (default) = no friction term.
    wetted_length_limit : float, optional
        Cap of the wetted length [m]; required with ``kinematic_viscosity``.
    friction_formula : str
        "prandtl-schlichting" or "ittc-1957".

    Returns
    -------
    float or ndarray
        [N].
    """
    where = "planing_drag"
    _check_normal_force_arguments(where, immersion, gap, incidence, body_radius, speed, density,
                                  model)
    drag = apply_kernel(pressure_drag_kernel, immersion, gap, incidence, body_radius, speed, density, model=model)
    if kinematic_viscosity is None:
        return drag
    check_positive("kinematic_viscosity", kinematic_viscosity, where, "m^2/s")
    if wetted_length_limit is None:
        raise ParameterError(f"{where}: wetted_length_limit = None; it is required with kinematic_viscosity")
    check_positive("wetted_length_limit", wetted_length_limit, where, "m")
    check_scalars(where, immersion=immersion, incidence=incidence, speed=speed, gap=gap, body_radius=body_radius,
                  density=density, kinematic_viscosity=kinematic_viscosity, wetted_length_limit=wetted_length_limit)
    if immersion <= 0.0 or speed == 0.0:
        return float(drag)
    area = planing_wetted_area(immersion, gap, incidence, body_radius, wetted_length_limit)
    length = min(immersion / incidence, wetted_length_limit) if incidence > 0.0 else wetted_length_limit
    reynolds = speed * length / kinematic_viscosity
    friction = 0.5 * density * speed ** 2 * _friction_coefficient(reynolds, friction_formula) * area
    return float(drag + friction)


def planing_force_vector(normal_force, direction, drag=0.0, body_axis_direction=None):
    """Force vector of the planing contact [N], in the frame of ``direction``.

    F = -F_n e - D b: the normal force along the inward wall normal -e, the drag along -b (b the body
    axis towards the nose). Acts at the transom (point of action, module docstring).

    Parameters
    ----------
    normal_force : float or array_like (...)
        F_n [N] >= 0.
    direction : array_like (..., 3)
        Contact direction e (unit or zero).
    drag : float or array_like (...)
        D [N] >= 0.
    body_axis_direction : array_like (..., 3), optional
        b; required when any drag is non-zero.

    Returns
    -------
    ndarray (..., 3)
    """
    where = "planing_force_vector"
    check_range("normal_force", normal_force, 0.0, math.inf, where, "N")
    check_range("drag", drag, 0.0, math.inf, where, "N")
    e = np.asarray(direction, dtype=float)
    _check_finite("direction", e, where)
    if e.shape[-1:] != (3,):
        raise ParameterError(f"{where}: direction must have a last dimension of 3, got shape {e.shape}")
    if np.any(np.asarray(drag) != 0.0):
        if body_axis_direction is None:
            raise ParameterError(f"{where}: body_axis_direction = None; it is required with a drag")
        _unit(body_axis_direction, "body_axis_direction", where)
        b = np.asarray(body_axis_direction, dtype=float)
    else:
        b = np.array([1.0, 0.0, 0.0])  # not used: the drag is zero
        drag = np.zeros(np.shape(drag))
    f_x, f_y, f_z = apply_kernel(force_vector_kernel, normal_force, e[..., 0], e[..., 1], e[..., 2], drag,
                                 b[..., 0], b[..., 1], b[..., 2], outputs=3)
    return stack_components(f_x, f_y, f_z)


@jitable
def force_vector_kernel(normal_force, e_x, e_y, e_z, drag=0.0, body_x=1.0, body_y=0.0, body_z=0.0):
    """Scalar kernel of :func:`planing_force_vector`: F = -F_n e - D b/|b| as three floats (no checks)."""
    if drag == 0.0:
        return -normal_force * e_x, -normal_force * e_y, -normal_force * e_z
    norm = math.sqrt(body_x * body_x + body_y * body_y + body_z * body_z)
    return (-normal_force * e_x - drag * (body_x / norm), -normal_force * e_y - drag * (body_y / norm),
            -normal_force * e_z - drag * (body_z / norm))
