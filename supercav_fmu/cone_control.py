"""Cavity control by the cavitator cone angle at fixed base diameter ([P] section 9, eq. (18), Figs. 12-13).

A run of the cavity alone: the cone angle beta_n(t) is varied at FIXED base diameter D_n, the
cavity follows by Logvinovich's principle of independent section expansion and its pressure by the
gas balance of :mod:`supercav_fmu.ventilation`; the cavitation number is computed from the cavity
pressure, never prescribed. Output: a pandas DataFrame over time (:func:`run_cone_control`).

IDEALISATION (stated, not hidden): the vehicle is held straight and level on its axis at the speed
V(t) and depth H(t) of the schedules; no rigid-body dynamics, no cavitator rotation (delta = 0, so
no eq. (9) lift offset), no planing. A depth step is a jump of the cavitator's depth (Fig. 13's
"stepwise increase of the immersion depth" read literally).

Cavity: by default the team's ``cavity_unsteady.UnsteadyCavity`` on a straight level path
(:class:`SharedCavityRun`; sections fixed in the water, each under the hydrostatic pressure at the
depth of its birth point (``pressure_depth="path"``, the class default; docs/physics-cavity.md
section 2.4), so a depth step leaves the older sections at the old depth). Option
``cavity_model="straight-run"``: this module's private :class:`StraightRunCavity`, written before the
shared class landed and kept as an independent cross-check (the two agree to 0.2 % in L_c on the
Fig. 12 step, unit-tested): sections are born at x_1 = D_n behind the cavitator base with the
agreement area S_1 of eq. (6)/(8) at the current beta_n and the expansion rate dS/dt = V dS/dx of
eq. (7) at x_1; each expands as d^2S/dt^2 = -k (p_inf(H(t)) - p_c)/rho, k = 4 pi / A^2
(physics-notes section 2), integrated exactly over a step with p_c, p_inf frozen (with steady p_c
this is exactly eq. (7)); p_inf(H(t)) acts on all sections at once. In both, the frontal part
x < x_1 follows beta_n instantly (quasi-steady; it is one cavitator diameter long, transit time
D_n/V ~ 0.4 ms). Reported cavity length L_c: distance from the cavitator base to the closure S = 0
(linear interpolation between the last open and the first closed section), the definition of
``cavity_steady.closure_length``.

Drag, eq. (18), both coefficients referred to pi D_n^2/4 and rho V^2/2:

* c_nx: cavitator drag at delta = 0, eqs. (11)-(13): c_x0(beta_n)(1 + sigma) + c_f(Re_l)/sin(beta_n/2),
  Re_l on the generatrix (``cavitator.drag_coefficient``), sigma from the cavity pressure.
* c_bx: skin friction of the wetted part of the body (partial cavitation, [P] section 9 citing its
  refs. [10, 11]): c_bx = c_f(Re_w) A_w / (pi D_n^2/4), c_f turbulent flat plate
  (``friction.skin_friction_coefficient``, Prandtl-Schlichting) at Re_w = V l_w / nu on the wetted
  length l_w = L - x_w. MODEL (documented in docs/physics-ventilation.md), two options:

  - ``wetted_model="behind-closure"`` (default; what [P] section 9 describes): the body surface aft of
    the cavity closure is wetted, x_w = min(L_c, L); A_w = body surface aft of x_w
    (``Vehicle.wetted_surface_behind``). Free closure (L_c >= L): c_bx = 0.
  - ``wetted_model="body-contact"``: wetted from the first station x_w behind the frontal part where
    the body radius reaches the cavity radius (the cavity closes on the body there).

Gas free volume W, paired with the wetted model:

  - ``"behind-closure"``: W = cavity volume. ASSUMPTION, reason: a cavity shorter than this body is
    narrower than it (eq. (4): D_c / L_c = sqrt(sigma (1 + sigma) / kappa) / A = 0.07 at sigma = 0.02,
    so L_c < 5 m means D_c < 0.36 m, and D_c < D_b = 0.34 m over most of the partial-cavitation range).
    The free-cavity profile cannot contain the body there; the model that counts only the body aft of
    the closure treats the body as not displacing the cavity, and so does its gas volume.
  - ``"body-contact"``: W = integral of max(S_cavity - S_body, 0) dx (the body of
    ``vehicle.Vehicle``: cone frustum then cylinder, its own ASSUMPTIONS). With the default case this
    leaves only the gap around the forebody (~0.004 m^3): a stiff gas balance.

Leakage by the re-entrant-jet law with the
CALIBRATED gamma of :func:`ventilation.calibrate_leakage_constant`, S_c from the current maximum
section of the cavity (the calibration used eq. (4)'s D_c; the profile's maximum is ~2 % larger in
area, so the equilibrium sigma differs from eq. (4)'s by that much - a known, small inconsistency).

ASSUMPTIONS of the default Fig. 12 case (the paper does not give them):

* D_n = 50 mm: the base diameter of all the paper's tank models (section 2). With the paper's supply
  72.125 l/s (section 5) and V = 120 m/s, H = 10 m, the 60 deg cavity closes ahead of the transom
  (partial cavitation, c_bx > 0 at the start, as Fig. 12 b requires).
* Supply Q_in = 72.125 l/s held constant (section 5), referred to the cavity gas state.
* The step beta_n 60 -> 90 deg at t = 0.5 s ("stepwise ... per 1 s" is read as a step; the time
  origin of Fig. 12 is not readable from the text).

References
----------
[P] Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone cavitators"
    (``shared/seed``): eqs. (4), (6)-(8), (11)-(13), (18); sections 5, 9; Figs. 12, 13.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Callable

import numpy as np
import pandas as pd

from . import cavity_steady
from .cavitator import drag_coefficient, drag_coefficient_zero_sigma, generatrix_reynolds
from .checks import ParameterError, check_positive, check_range
from .friction import VALID_REYNOLDS, skin_friction_coefficient
from .vehicle import Vehicle
from .ventilation import VentilatedCavityGas, mid_step_cavity_pressure
from .water import Water

#: k = 4 pi / A^2 of the section law d^2S/dt^2 = -k dp / rho [1] - [P] eq. (7) (k_1), physics-notes section 2.
SECTION_EXPANSION_CONSTANT = cavity_steady.SECTION_EXPANSION_CONSTANT

WETTED_MODELS = ("behind-closure", "body-contact")

Schedule = Callable[[float], float]


# --------------------------------------------------------------------------------------------------
# schedules
# --------------------------------------------------------------------------------------------------
def step_schedule(before: float, after: float, step_time: float) -> Schedule:
    """f(t) = before for t < step_time, after for t >= step_time."""
    check_range("step_time", step_time, 0.0, math.inf, "step_schedule", "s")

    def schedule(t):
        return before if t < step_time else after
    return schedule


def ramp_schedule(before: float, after: float, start_time: float, duration: float) -> Schedule:
    """Linear ramp from ``before`` (t <= start_time) to ``after`` (t >= start_time + duration)."""
    check_range("start_time", start_time, 0.0, math.inf, "ramp_schedule", "s")
    check_positive("duration", duration, "ramp_schedule", "s")

    def schedule(t):
        fraction = min(max((t - start_time) / duration, 0.0), 1.0)
        return before + (after - before) * fraction
    return schedule


def constant_schedule(value: float) -> Schedule:
    """f(t) = value."""
    return lambda t: value


def _as_schedule(value) -> Schedule:
    return value if callable(value) else constant_schedule(float(value))


@lru_cache(maxsize=256)
def _birth_geometry(base_diameter, cone_angle):
    """(S_1 [m^2], dS/dx at x_1 [m]) of a newborn section, eqs. (6)/(8) and (7); cached (pure)."""
    s_1 = float(cavity_steady.agreement_section_area(base_diameter, cone_angle))
    rate = float(cavity_steady.initial_expansion_rate_per_length(
        base_diameter, float(drag_coefficient_zero_sigma(cone_angle))))
    return s_1, rate


@lru_cache(maxsize=256)
def _frontal_profile(base_diameter, cone_angle):
    """(x, S) of the frontal part 0 <= x <= x_1, eq. (6)/(8), 9 points; cached (pure)."""
    x = np.linspace(0.0, base_diameter, 9)
    area = cavity_steady.frontal_section_area(x, base_diameter, cone_angle)
    x.setflags(write=False)
    area.setflags(write=False)
    return x, area


# --------------------------------------------------------------------------------------------------
# the straight-run section cavity (private cavity model, see module docstring)
# --------------------------------------------------------------------------------------------------
class StraightRunCavity:
    """Logvinovich independent-section cavity of a cavitator moving straight on its axis.

    Sections are stored oldest first: distance travelled by the cavitator when each was born
    ``birth_path`` [m], area ``area`` [m^2], rate ``area_rate`` [m^2/s]. The section that closed
    last (first S <= 0 from the cavitator) is kept for the interpolation of the closure.

    Parameters
    ----------
    base_diameter : float
        D_n [m] (fixed).
    """

    def __init__(self, base_diameter: float):
        check_positive("base_diameter", base_diameter, "StraightRunCavity", "m")
        self.base_diameter = float(base_diameter)
        self.path = 0.0
        self.birth_path = np.zeros(0)
        self.area = np.zeros(0)
        self.area_rate = np.zeros(0)
        self.cone_angle = math.pi
        self._profile = None

    # ---- geometry at birth -----------------------------------------------------------------------
    @property
    def frontal_length(self) -> float:
        """x_1 = D_n [m] ([P] section 3)."""
        return self.base_diameter

    def _birth(self, cone_angle, speed):
        s_1, rate_per_length = _birth_geometry(self.base_diameter, float(cone_angle))
        return s_1, speed * rate_per_length

    def initialize_steady(self, cone_angle, speed, sigma, spacing):
        """Sections on the steady profile of eq. (7) at ``sigma``, ``spacing`` apart [m], to one past closure."""
        where = "StraightRunCavity.initialize_steady"
        check_positive("speed", speed, where, "m/s")
        check_positive("spacing", spacing, where, "m")
        self.cone_angle = float(cone_angle)
        closure = float(cavity_steady.closure_length(self.base_diameter, cone_angle, sigma))
        count = int(math.ceil((closure - self.frontal_length) / spacing)) + 2
        xi = spacing * np.arange(count)[::-1]  # oldest first
        s_1, rate = self._birth(cone_angle, speed)
        k = SECTION_EXPANSION_CONSTANT
        dp_over_rho = 0.5 * sigma * speed ** 2
        age = xi / speed
        self.area = s_1 + rate * age - 0.5 * k * dp_over_rho * age ** 2  # eq. (7) at xi = V age
        self.area_rate = rate - k * dp_over_rho * age
        self.path = 0.0
        self.birth_path = -xi
        self._trim()

    def advance(self, dt, speed, cone_angle, pressure_difference, density):
        """Advance by ``dt`` [s]: expand every section under ``pressure_difference`` = p_inf - p_c [Pa]
        (frozen over the step, exact quadratic), move the cavitator ``speed * dt``, give birth to a new
        section at x_1 with the new ``cone_angle``."""
        acceleration = -SECTION_EXPANSION_CONSTANT * pressure_difference / density
        self.area = self.area + self.area_rate * dt + 0.5 * acceleration * dt ** 2
        self.area_rate = self.area_rate + acceleration * dt
        self.path += speed * dt
        self.cone_angle = float(cone_angle)
        s_1, rate = self._birth(cone_angle, speed)
        self.birth_path = np.append(self.birth_path, self.path)
        self.area = np.append(self.area, s_1)
        self.area_rate = np.append(self.area_rate, rate)
        self._trim()

    def _trim(self):
        self._profile = None
        closed = np.nonzero(self.area <= 0.0)[0]
        if closed.size:
            first_closed = closed[-1]  # the closed section nearest the cavitator
            self.birth_path = self.birth_path[first_closed:]
            self.area = self.area[first_closed:]
            self.area_rate = self.area_rate[first_closed:]

    # ---- queries ---------------------------------------------------------------------------------
    @property
    def stations(self) -> np.ndarray:
        """x of each section behind the cavitator base [m] (oldest first)."""
        return self.path - self.birth_path + self.frontal_length

    @property
    def length(self) -> float:
        """Closure distance L_c from the cavitator base [m]."""
        x, s = self.stations, self.area
        if s[0] > 0.0:  # not yet closed (start-up): last section
            return float(x[0])
        return float(x[0] + (x[1] - x[0]) * (0.0 - s[0]) / (s[1] - s[0]))

    def profile(self):
        """(x [m], S [m^2]) of the whole cavity from the base to the closure, ascending x."""
        if self._profile is not None:
            return self._profile
        x_front, s_front = _frontal_profile(self.base_diameter, self.cone_angle)
        x_main = self.stations[::-1]
        s_main = np.maximum(self.area[::-1], 0.0)
        if self.area[0] <= 0.0:
            x_main = np.append(x_main[:-1], self.length)
            s_main = np.append(s_main[:-1], 0.0)
        self._profile = (np.concatenate([x_front, x_main[1:]]), np.concatenate([s_front, s_main[1:]]))
        return self._profile

    @property
    def volume(self) -> float:
        """Cavity volume [m^3] (trapezoidal rule over the sections)."""
        x, s = self.profile()
        return float(np.trapezoid(s, x))

    @property
    def max_diameter(self) -> float:
        """Diameter of the largest section [m]."""
        return float(2.0 * math.sqrt(max(float(np.max(self.area)), 0.0) / math.pi))

    def get_state(self) -> dict:
        """JSON-safe state."""
        return {"path": self.path, "birth_path": self.birth_path.tolist(), "area": self.area.tolist(),
                "area_rate": self.area_rate.tolist(), "cone_angle": self.cone_angle}

    def set_state(self, state: dict) -> None:
        """Restore :meth:`get_state`."""
        self.path = float(state["path"])
        self.birth_path = np.asarray(state["birth_path"], dtype=float)
        self.area = np.asarray(state["area"], dtype=float)
        self.area_rate = np.asarray(state["area_rate"], dtype=float)
        self.cone_angle = float(state["cone_angle"])
        self._profile = None


class SharedCavityRun:
    """The team's :class:`supercav_fmu.cavity_unsteady.UnsteadyCavity` on a straight, level path,
    with the interface of :class:`StraightRunCavity` (length, volume, max_diameter, profile, ...).

    The cavitator moves along +x_E at depth H(t) (position (path, -H, 0)); sections stay where they
    were born and expand under the hydrostatic pressure at the depth of their birth point
    (``UnsteadyCavity``'s default ``pressure_depth="path"``: the eq. (10) floating of the centre does
    not enter), so a depth step leaves the older sections at the old depth (unlike
    :class:`StraightRunCavity`, where p_inf(H(t)) acts on all sections). No cavitator lift
    (delta = 0): eq. (9) offsets vanish.
    """

    def __init__(self, base_diameter: float, water: Water = Water(), max_sections: int = 4096):
        from .cavity_unsteady import UnsteadyCavity
        check_positive("base_diameter", base_diameter, "SharedCavityRun", "m")
        self.base_diameter = float(base_diameter)
        self.water = water
        self.cavity = UnsteadyCavity(max_sections)
        self.cone_angle = math.pi
        self.depth = 0.0
        self._profile = None

    @property
    def frontal_length(self) -> float:
        """x_1 = D_n [m]."""
        return self.base_diameter

    def _position(self, depth):
        return (self.cavity.path, -depth, 0.0)

    def initialize_steady(self, cone_angle, speed, sigma, spacing, depth=0.0):
        """Steady history at ``sigma`` (see ``UnsteadyCavity.initialize_steady``) with the cavitator at
        ``depth`` [m], in [0, inf) (above the surface: :class:`ParameterError`, as in ``UnsteadyCavity``)."""
        check_range("depth", depth, 0.0, math.inf, "SharedCavityRun.initialize_steady", "m")
        self.cone_angle, self.depth = float(cone_angle), float(depth)
        self.cavity.initialize_steady(0.0, (0.0, -depth, 0.0), (1.0, 0.0, 0.0), speed, self.base_diameter,
                                      cone_angle, sigma, self.water, spacing)
        self._profile = None

    def advance(self, dt, speed, cone_angle, cavity_pressure, depth):
        """One step at ``cavity_pressure`` p_c [Pa] (absolute) with the cavitator at ``depth`` [m], in
        [0, inf) (above the surface: :class:`ParameterError`, as in ``UnsteadyCavity``)."""
        check_range("depth", depth, 0.0, math.inf, "SharedCavityRun.advance", "m")
        self.cone_angle, self.depth = float(cone_angle), float(depth)
        position = (self.cavity.path + speed * dt, -depth, 0.0)
        self.cavity.advance(dt, position, (1.0, 0.0, 0.0), speed, self.base_diameter, cone_angle,
                            cavity_pressure, self.water)
        self._profile = None

    @property
    def length(self) -> float:
        """Closure distance from the cavitator base [m] (``UnsteadyCavity.length``)."""
        return self.cavity.length

    @property
    def volume(self) -> float:
        """[m^3] (``UnsteadyCavity.volume``)."""
        return self.cavity.volume

    @property
    def max_diameter(self) -> float:
        """[m] (``UnsteadyCavity.max_diameter``)."""
        return self.cavity.max_diameter

    def profile(self):
        """(x [m], S [m^2]) from the base to the closure along the path, ascending x."""
        if self._profile is not None:
            return self._profile
        sections = self.cavity.sections()
        x_front, s_front = _frontal_profile(self.base_diameter, self.cone_angle)
        x_main = (self.cavity.path - sections["birth_path"] + sections["birth_distance"])[::-1]
        s_main = np.maximum(sections["area"][::-1], 0.0)
        if sections["area"][0] <= 0.0:
            x_main = np.append(x_main[:-1], self.length)
            s_main = np.append(s_main[:-1], 0.0)
        self._profile = (np.concatenate([x_front, x_main[1:]]), np.concatenate([s_front, s_main[1:]]))
        return self._profile


# --------------------------------------------------------------------------------------------------
# drag coefficients of eq. (18)
# --------------------------------------------------------------------------------------------------
def cavitator_drag_coefficient(base_diameter, cone_angle, sigma, speed, water: Water = Water()):
    """c_nx of eq. (18) at delta = 0: eqs. (11)-(13) with skin friction on the generatrix [1]."""
    reynolds = generatrix_reynolds(base_diameter, cone_angle, speed, water.kinematic_viscosity)
    return float(drag_coefficient(cone_angle, sigma, 0.0, reynolds=reynolds))


def body_friction_coefficient(wetted_area, wetted_length, base_diameter, speed, water: Water = Water(),
                              friction="prandtl-schlichting"):
    """c_bx of eq. (18): c_f(Re_w) A_w / (pi D_n^2 / 4), Re_w = V l_w / nu [1].

    A wetted length so short that Re_w is below the formula's validity (l_w < ~1 mm at 120 m/s) is
    evaluated at the lower bound of validity (its area is negligible); zero area gives 0.
    """
    where = "body_friction_coefficient"
    check_range("wetted_area", wetted_area, 0.0, math.inf, where, "m^2")
    check_range("wetted_length", wetted_length, 0.0, math.inf, where, "m")
    check_positive("base_diameter", base_diameter, where, "m")
    check_positive("speed", speed, where, "m/s")
    if wetted_area == 0.0 or wetted_length == 0.0:
        return 0.0
    low, high = VALID_REYNOLDS[friction]
    reynolds = min(max(speed * wetted_length / water.kinematic_viscosity, low), high)
    c_f = float(skin_friction_coefficient(reynolds, friction))
    return c_f * wetted_area / (0.25 * math.pi * base_diameter ** 2)


def wetted_start(cavity: StraightRunCavity, vehicle: Vehicle, model: str) -> float:
    """Body station x_w [m] from which the body is wetted (see module docstring)."""
    if model not in WETTED_MODELS:
        raise ParameterError(f"wetted_start: model = {model!r} is outside the valid range {WETTED_MODELS}")
    closure = min(cavity.length, vehicle.length)
    if model == "behind-closure":
        return closure
    x, s = cavity.profile()
    behind = x > cavity.frontal_length
    body_area = math.pi * vehicle.radius_at(x, 0.5 * cavity.base_diameter) ** 2
    contact = np.nonzero(behind & (body_area >= s) & (x <= vehicle.length))[0]
    return float(min(x[contact[0]], closure)) if contact.size else closure


def free_volume(cavity: StraightRunCavity, vehicle: Vehicle) -> float:
    """W = integral of max(S_cavity - S_body, 0) dx [m^3]: the volume the gas fills."""
    x, s = cavity.profile()
    body_area = np.where(x <= vehicle.length,
                         math.pi * vehicle.radius_at(x, 0.5 * cavity.base_diameter) ** 2, 0.0)
    return float(np.trapezoid(np.maximum(s - body_area, 0.0), x))


# --------------------------------------------------------------------------------------------------
# the run
# --------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ConeControlCase:
    """Settings of a cone-control run (defaults: Fig. 12, see the module docstring's ASSUMPTIONS).

    Attributes
    ----------
    cone_angle : float or callable
        beta_n [rad] or schedule beta_n(t).
    speed : float or callable
        V [m/s] or V(t) (paper section 5: 120 m/s).
    depth : float or callable
        H [m] or H(t) (paper section 5: 10 m).
    supply_rate : float or callable
        Q_in [m^3/s] or Q_in(t) (paper section 5: 72.125 l/s).
    base_diameter : float
        D_n [m], fixed (ASSUMPTION 50 mm).
    vehicle : Vehicle
        Body (L = 5.0 m, D_b = 0.34 m, paper section 5).
    duration : float
        Simulated time [s].
    time_step : float
        Fixed step [s]; the section spacing is V dt.
    wetted_model : str
        One of :data:`WETTED_MODELS`; also selects the gas volume (module docstring).
    cavity_model : str
        ``"shared"`` (default): the team's ``cavity_unsteady.UnsteadyCavity`` (:class:`SharedCavityRun`);
        ``"straight-run"``: this module's private :class:`StraightRunCavity`.
    """

    cone_angle: object = field(default_factory=lambda: step_schedule(math.radians(60.0), math.radians(90.0), 0.5))
    speed: object = 120.0
    depth: object = 10.0
    supply_rate: object = 72.125e-3
    base_diameter: float = 0.050
    vehicle: Vehicle = field(default_factory=Vehicle)
    duration: float = 3.0
    time_step: float = 2.0e-3
    wetted_model: str = "behind-closure"
    cavity_model: str = "shared"


CAVITY_MODELS = ("shared", "straight-run")


def fig13_case(**changes) -> ConeControlCase:
    """Fig. 13: depth 5 m -> 10 m compensated by beta_n 60 -> 89 deg (both steps at t = 1 s;
    ASSUMPTION: simultaneous steps; [P] section 9 says "from 5 m to 10 m per 5 s", which may mean a step at 5 s or a
    change over 5 s, and gives no time for the cone angle's step)."""
    settings = dict(cone_angle=step_schedule(math.radians(60.0), math.radians(89.0), 1.0),
                    depth=step_schedule(5.0, 10.0, 1.0), duration=6.0)
    settings.update(changes)
    return ConeControlCase(**settings)


def run_cone_control(case: ConeControlCase = ConeControlCase(), water: Water = Water(),
                     gas: VentilatedCavityGas | None = None) -> pd.DataFrame:
    """Run the cavity alone under the schedules of ``case``; start at the steady equilibrium of t = 0.

    Each step: (1) the sections expand under p_inf(H) - p_c of the start of the step, the cavitator
    moves on and a section is born with the new beta_n; (2) the gas mass is advanced implicitly with
    the new free volume and cavity size; (3) sigma from the new p_c; (4) eq. (18) coefficients.

    Returns
    -------
    pandas.DataFrame
        Columns (units in the names): time_s, cone_angle_rad, speed_m_s, depth_m, supply_rate_m3_s,
        cavity_length_m, cavity_length_ratio (L_c/L), cavity_max_diameter_m, cavity_volume_m3,
        free_volume_m3, cavity_pressure_Pa, cavity_pressure_ratio (p_c' = 2 p_c/(rho V0^2), V0 the
        speed at t = 0), sigma, c_nx, c_bx, c_x, wetted_start_m, wetted_area_m2, gas_mass_kg.
    """
    where = "run_cone_control"
    check_positive("duration", case.duration, where, "s")
    check_positive("time_step", case.time_step, where, "s")
    check_positive("base_diameter", case.base_diameter, where, "m")
    if case.wetted_model not in WETTED_MODELS:
        raise ParameterError(f"{where}: wetted_model = {case.wetted_model!r} is outside the valid range "
                             f"{WETTED_MODELS}")
    if case.cavity_model not in CAVITY_MODELS:
        raise ParameterError(f"{where}: cavity_model = {case.cavity_model!r} is outside the valid range "
                             f"{CAVITY_MODELS}")
    beta_of, speed_of, depth_of, supply_of = (_as_schedule(case.cone_angle), _as_schedule(case.speed),
                                              _as_schedule(case.depth), _as_schedule(case.supply_rate))
    gas = gas if gas is not None else VentilatedCavityGas(water=water)
    dt = case.time_step
    steps = int(round(case.duration / dt))
    vehicle = case.vehicle

    # initial steady equilibrium: sigma where leakage (profile max section) balances the supply
    beta0, speed0, depth0, supply0 = beta_of(0.0), speed_of(0.0), depth_of(0.0), supply_of(0.0)
    shared = case.cavity_model == "shared"

    def new_cavity():
        return SharedCavityRun(case.base_diameter, water) if shared else StraightRunCavity(case.base_diameter)

    def initialize(cav, sigma):
        if shared:
            cav.initialize_steady(beta0, speed0, sigma, speed0 * dt, depth0)
        else:
            cav.initialize_steady(beta0, speed0, sigma, speed0 * dt)

    def steady_max_diameter(sigma):
        # the largest section of the sectioned steady cavity (consistent with the run's leakage)
        probe = StraightRunCavity(case.base_diameter)
        probe.initialize_steady(beta0, speed0, min(max(sigma, 1e-4), cavity_steady.SIGMA_MAX), speed0 * dt)
        return probe.max_diameter

    cavity = new_cavity()

    if gas.ventilated:
        sigma0 = gas.equilibrium_sigma(supply0, speed0, depth0, steady_max_diameter)
    else:
        sigma0 = float(water.cavitation_number(depth0, water.vapour_pressure, speed0))
    initialize(cavity, sigma0)
    def gas_volume(cav):
        return cav.volume if case.wetted_model == "behind-closure" else free_volume(cav, vehicle)

    gas.initialize_for_sigma(sigma0, gas_volume(cavity), speed0, depth0)

    rows = []

    def record(t, beta, speed, depth, supply):
        p_c = gas.cavity_pressure
        sigma = gas.cavitation_number(speed, depth)
        x_w = wetted_start(cavity, vehicle, case.wetted_model)
        area = vehicle.wetted_surface_behind(x_w, 0.5 * case.base_diameter) if x_w < vehicle.length else 0.0
        c_nx = cavitator_drag_coefficient(case.base_diameter, beta, sigma, speed, water)
        c_bx = body_friction_coefficient(area, vehicle.length - x_w, case.base_diameter, speed, water)
        rows.append({
            "time_s": t, "cone_angle_rad": beta, "speed_m_s": speed, "depth_m": depth,
            "supply_rate_m3_s": supply, "cavity_length_m": cavity.length,
            "cavity_length_ratio": cavity.length / vehicle.length,
            "cavity_max_diameter_m": cavity.max_diameter, "cavity_volume_m3": cavity.volume,
            "free_volume_m3": gas.free_volume, "cavity_pressure_Pa": p_c,
            "cavity_pressure_ratio": 2.0 * p_c / (water.density * speed0 ** 2), "sigma": sigma,
            "c_nx": c_nx, "c_bx": c_bx, "c_x": c_nx + c_bx, "wetted_start_m": x_w,
            "wetted_area_m2": area, "gas_mass_kg": gas.gas_mass})

    record(0.0, beta0, speed0, depth0, supply0)
    previous_pressure = None
    for n in range(1, steps + 1):
        t_old, t = (n - 1) * dt, n * dt  # time = n h (no accumulated rounding)
        beta, speed, depth, supply = beta_of(t), speed_of(t), depth_of(t), supply_of(t)
        # p_c held over the step: its mid-step value, extrapolated (ventilation.mid_step_cavity_pressure)
        pressure = gas.cavity_pressure
        step_pressure = mid_step_cavity_pressure(pressure, previous_pressure) if gas.ventilated else pressure
        previous_pressure = pressure
        if shared:
            cavity.advance(dt, speed, beta, step_pressure, depth)
        else:
            pressure_difference = float(water.pressure_at_depth(depth_of(t_old))) - step_pressure
            cavity.advance(dt, speed, beta, pressure_difference, water.density)
        gas.advance(dt, supply, cavity.volume, gas_volume(cavity), speed, depth, cavity.max_diameter)
        record(t, beta, speed, depth, supply)
    return pd.DataFrame(rows)


def response_time(frame: pd.DataFrame, column: str, step_time: float, fraction: float = 0.9) -> float:
    """Settling time [s] after ``step_time``: from then on ``column`` stays within
    ``(1 - fraction)`` of its total change (value just before the step -> final value of the run).

    A 90 % response time that is robust to over- and undershoots of the cavity-gas coupling.
    Returns 0 if the column never leaves the band after the step, inf if the change is zero.
    """
    check_range("fraction", fraction, 0.0, 1.0, "response_time", low_inclusive=False, high_inclusive=False)
    before = float(frame.loc[frame["time_s"] < step_time, column].iloc[-1])
    final = float(frame[column].iloc[-1])
    change = final - before
    if change == 0.0:
        return math.inf
    after = frame[frame["time_s"] >= step_time]
    outside = np.abs(after[column].to_numpy() - final) > (1.0 - fraction) * abs(change)
    if not outside.any():
        return 0.0
    last_outside = int(np.nonzero(outside)[0][-1])
    times = after["time_s"].to_numpy()
    if last_outside + 1 >= len(times):
        return math.inf
    return float(times[last_outside + 1] - step_time)
