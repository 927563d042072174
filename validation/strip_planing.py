"""A probe: the rig's trims with the planing load spread along the wetted body (cross-flow momentum strips).

Why. At the earlier default rig's upper-wall trims (tank_data/rig_assumptions_balanced_120mm.toml) the body surface
lies beyond the cavity wall over 85-95 % of its length, its nose frustum included (docs/rig-runs.md section 18), while the model's planing law loads the transom
only ([DK03]; ``supercav_fmu.planing``). This module asks what the same law's momentum reading gives when it is
applied to the whole wetted length, at the same states and in the same cavities. It is a study, and the independent
check of the model's planing law "strip" (``planing_model = 3``, ``dynamics.strip_planing_kernel``, which does the
same on the load path's contact geometry with analytic incidences): nothing is fitted, and the report does not run
it (``python -m validation.strip_planing``, about 15 s).

The load (DERIVED from the momentum form of ``supercav_fmu.planing``, model "logvinovich-unsteady"; slender-body
cross-flow momentum as in the strip models of planing hulls, [Z78] there). A water layer passes the body at the
speed V; at station s the body surface lies h(s) beyond the cavity wall (the five-point clearance of
``planing.body_wetting``, here on the body's upper and lower generatrix, the pitch plane of the rig), so the layer
is pushed at w = V dh/ds and carries the momentum m(h) w per unit length, with m(h) the added mass per length the
[DK03] formula implies (``planing.planing_added_mass_per_length``, with the local gap R_c - R). Steady, the force
per unit length is f = d(V m w)/ds, normal to the body axis and away from the wall:

* **strip**: f as it is. Its total is V m(h_T) w_T at the transom, i.e. the [DK03] force with the incidence
  dh/ds at the transom: the model's law, spread along the body (its moment differs, its force does not, up to
  the load path's approximation of the contact geometry, docs/physics-planing-fins.md section 1);
* **strip, no suction**: f floored at 0 along the body, the module's own rule ("alpha <= 0 gives no force": a
  free surface at cavity pressure cannot pull) applied to every strip instead of to the total. Where the wetted
  strip's momentum falls going aft (w decreasing faster than m grows) the plain strip load pulls; floored, the
  total exceeds the transom law's.

Only the normal force is spread; the transom law's pressure drag (axial, a few per cent of the normal force here)
is left out with it, and its rate terms too (the curve is steady: pitch rate zero, as ``linear.RigMomentCurve``).
The trims are the roots of the pivot moment with the model's planing group replaced by the strip load, on the
scan of ``RigMomentCurve.equilibria``; the static frequency is sqrt(-k) / (2 pi), k the slope of the pivot
acceleration against pitch, which for the transom law is compared with the linearised pitch mode at the same
trim (the cavity's memory and gas are in the latter, not in k).
"""

from __future__ import annotations

import dataclasses
import math
import sys
from dataclasses import dataclass

import numpy as np

from supercav_fmu import planing
from supercav_fmu.checks import ParameterError, check_positive
from supercav_fmu.vehicle import Vehicle

from .linear import RIG_CONTACTS, RigMomentCurve, check_rig_arguments
from .rig import RIG_CONE_ANGLES_DEG, RIG_SPEEDS, MapCase, case_simulation

#: Stations along the body for the strip load (evenly spaced, cavitator base to transom) [1]: those of the model's
#: planing law "strip" (``dynamics.STRIP_STATIONS`` = 48 segments, 25 mm on the rig). CHOICE, measured: the floored
#: total does not converge as the stations get finer than the cavity's sections (4 mm apart on the rig): at the
#: 8.5 m/s, 40 deg trim 62 / 66 / 120 / 350 N with 49 / 97 / 400 / 1600 stations, the floor rectifying the kinks of
#: dh/ds between sections; the model's law, with the wall slope over the station spacing, gives 68.1 / 68.7 /
#: 69.1 / 70.9 N with 24 / 48 / 96 / 192 stations (docs/rig-runs.md section 19).
STRIP_STATIONS = 49

#: The probe's cases: towing speeds [m/s] and cone angles [deg] (the report's rig trims, docs/rig-runs.md s. 18).
PROBE_SPEEDS = RIG_SPEEDS
PROBE_CONES = RIG_CONE_ANGLES_DEG

#: The strip load's variants (see the module docstring).
VARIANTS = ("transom", "strip", "strip-no-suction")


@dataclass(frozen=True)
class StripLoad:
    """The steady strip load of one side of the body (the upper or the lower generatrix).

    Attributes
    ----------
    segment_station : ndarray (n - 1,)
        Mid-station of each segment between two stations [m].
    segment_force : ndarray (n - 1,)
        Normal force on each segment [N], > 0 away from the wall (floored at 0 for "no suction").
    total : float
        Sum of ``segment_force`` [N].
    transom_flux : float
        V m(h_T) w_T, the momentum flux past the transom [N]: the total of the plain strip load.
    """

    segment_station: np.ndarray
    segment_force: np.ndarray
    total: float
    transom_flux: float

    @property
    def centre_of_pressure(self) -> float:
        """Station of the resultant [m]; nan without load."""
        if not self.total > 0.0:
            return math.nan
        return float(np.sum(self.segment_station * self.segment_force) / self.total)


def strip_load(stations, immersion, gap, radius, speed, density, suction: bool = True) -> StripLoad:
    """Cross-flow momentum load of a body wetted over part of its length (module docstring).

    Parameters
    ----------
    stations : array_like (n,)
        Body stations [m], increasing (aft from the cavitator base).
    immersion : array_like (n,)
        Depth of the body surface beyond the cavity wall at each station [m] (0 where dry).
    gap : array_like (n,)
        Cavity radius minus body radius at each station [m].
    radius : array_like (n,)
        Body radius at each station [m], > 0.
    speed : float
        V [m/s], > 0.
    density : float
        rho [kg/m^3], > 0.
    suction : bool
        False: every segment's force floored at 0.

    Returns
    -------
    StripLoad
    """
    where = "strip_planing.strip_load"
    stations = np.asarray(stations, dtype=float)
    if stations.ndim != 1 or stations.size < 3 or np.any(np.diff(stations) <= 0.0):
        raise ParameterError(f"{where}: stations must be at least 3 increasing values [m], got {stations!r}")
    arrays = [np.broadcast_to(np.asarray(a, dtype=float), stations.shape) for a in (immersion, gap, radius)]
    for name, values in zip(("immersion", "gap", "radius"), arrays):
        if not np.all(np.isfinite(values)):
            raise ParameterError(f"{where}: {name} must be finite [m], got {values!r}")
    immersion, gap, radius = (np.maximum(arrays[0], 0.0), arrays[1], arrays[2])
    check_positive("radius", radius, where, "m")
    check_positive("speed", speed, where, "m/s")
    check_positive("density", density, where, "kg/m^3")
    mass = planing.planing_added_mass_per_length(immersion, gap, radius, density)
    push = speed * np.gradient(immersion, stations)           # w = V dh/ds [m/s]
    flux = speed * mass * push                                 # V m w [N]
    segment = np.diff(flux)
    if not suction:
        segment = np.maximum(segment, 0.0)
    return StripLoad(0.5 * (stations[1:] + stations[:-1]), segment, float(np.sum(segment)), float(flux[-1]))


@dataclass(frozen=True)
class SideProfile:
    """The body's upper or lower generatrix against the cavity wall at a state (pitch plane)."""

    stations: np.ndarray
    immersion: np.ndarray     # [m], 0 where dry
    gap: np.ndarray           # cavity radius minus body radius [m]
    radius: np.ndarray        # body radius [m]
    clearance: np.ndarray     # cavity radius minus the generatrix point's distance from the cavity axis [m]


def side_profiles(dynamics, state, cavity, n_stations: int = STRIP_STATIONS) -> dict:
    """``{"upper": SideProfile, "lower": SideProfile}``: the generatrix points at +y_b and -y_b of each station.

    For a body in the vertical plane of its cavity (the rig) the least clearance round a section lies at one of
    the two (tested against ``VehicleDynamics.body_wetting``).
    """
    from supercav_fmu.frames import rotation_matrix

    vehicle = dynamics.vehicle
    stations = np.linspace(0.0, vehicle.length, n_stations)
    radius = np.asarray(vehicle.radius_at(stations, dynamics.cavitator_radius), dtype=float)
    rotation = rotation_matrix(np.asarray(state[6:10], dtype=float))
    axis_points = np.asarray(state[0:3], dtype=float) + np.outer(vehicle.x_cg - stations, rotation[:, 0])
    queried = {}
    for side, sign in (("upper", 1.0), ("lower", -1.0)):
        points = axis_points + sign * radius[:, None] * rotation[:, 1]
        cavity_radius, centre, axis = cavity.query(points, return_axis=True)
        clearance = np.array([planing.point_clearance_kernel(*points[i], *centre[i], *axis[i], cavity_radius[i])
                              for i in range(stations.size)])
        queried[side] = (cavity_radius, clearance)
    # ASSUMPTION: the strips begin where the cavity first surrounds the body on both sides (cavity radius above the
    # body radius); ahead of that, at the cavitator base, the body's edge lies in the cavitator's own flow (the
    # frontal part of eqs. 6/8), not in a layer crossing the cavity wall
    surrounded = np.all([queried[side][0] > radius for side in queried], axis=0)
    start = int(np.argmax(surrounded)) if surrounded.any() else stations.size
    profiles = {}
    for side, (cavity_radius, clearance) in queried.items():
        immersion = np.maximum(-clearance, 0.0)
        immersion[:start] = 0.0
        profiles[side] = SideProfile(stations, immersion, cavity_radius - radius, radius, clearance)
    return profiles


class StripMomentCurve(RigMomentCurve):
    """:class:`validation.linear.RigMomentCurve` with the model's planing group replaced by a strip load.

    ``variant`` is one of :data:`VARIANTS` ("transom": the model as it is). The loads returned carry the strip
    load in their totals and ``wall_contact`` 2 (upper) or 1 (lower) by the side with the larger strip force,
    0 without one, so that :meth:`equilibria` names the contacts as for the model.
    """

    def __init__(self, sim, delta_z: float, variant: str):
        if variant not in VARIANTS:
            raise ParameterError(f"StripMomentCurve: variant = {variant!r} is not one of {VARIANTS}")
        super().__init__(sim, delta_z)
        self.variant = variant

    def strip_loads(self, state, cavity) -> dict:
        """``{side: StripLoad}`` at ``state`` in ``cavity``."""
        speed = float(np.linalg.norm(state[3:6]))
        return {side: strip_load(p.stations, p.immersion, p.gap, p.radius, speed, self.sim.water.density,
                                 suction=self.variant == "strip")
                for side, p in side_profiles(self.dynamics, state, cavity).items()}

    def evaluate(self, pitch: float):
        if self.variant == "transom":
            return super().evaluate(pitch)
        state = self.state(pitch)
        try:
            cavity, pressure = self.dynamics.steady_cavity(state, self.controls, self.sim.initial_sigma,
                                                           self.sim.spacing)
            loads, groups = self.dynamics.load_groups(state, self.controls, cavity, pressure)
        except ParameterError:
            return math.nan, None, None, math.nan
        from supercav_fmu.frames import rotation_matrix

        rotation = rotation_matrix(state[6:10])
        strips = self.strip_loads(state, cavity)
        x_cg = self.dynamics.vehicle.x_cg
        force_b, moment_b = np.zeros(3), np.zeros(3)
        for side, sign in (("upper", 1.0), ("lower", -1.0)):
            strip = strips[side]
            # force -sign * y_b (away from the wall) at the axis point (x_cg - s, 0, 0) of each segment
            force_b[1] -= sign * strip.total
            moment_b[2] -= sign * float(np.sum((x_cg - strip.segment_station) * strip.segment_force))
        planing_force_b, planing_moment_b = groups["planing"]
        force_earth = loads.force_earth + rotation @ (force_b - planing_force_b)
        moment_body = loads.moment_body + moment_b - planing_moment_b
        upper, lower = strips["upper"].total, strips["lower"].total
        contact = RIG_CONTACTS["upper"] if upper > max(lower, 0.0) else (
            RIG_CONTACTS["lower"] if lower > 0.0 else RIG_CONTACTS["free"])
        replaced = dataclasses.replace(loads, force_earth=force_earth, moment_body=moment_body,
                                       planing_force=max(upper, lower, 0.0), wall_contact=contact)
        derivative = self.dynamics.pivot_derivative(state, replaced, self.sim.pivot_body)
        return float(derivative[12]), replaced, cavity, pressure


def _at_equilibrium(curve: RigMomentCurve, equilibrium):
    """``(state, loads, cavity, wetting)`` of ``curve`` at ``equilibrium``: the rig's state at rest there, the curve's
    loads in its steady cavity and ``VehicleDynamics.body_wetting`` of the body in it."""
    _, loads, cavity, _ = curve.evaluate(equilibrium.pitch)
    state = curve.state(equilibrium.pitch)
    return state, loads, cavity, curve.dynamics.body_wetting(state, cavity)


def probe_case(speed: float, cone_angle_deg: float, variant: str) -> list[dict]:
    """Every equilibrium of the rig with ``variant``'s planing load at one towing speed and cone angle.

    Each row: variant, speed, cone, contact, pitch [deg], stiffness k [1/s^2], static frequency [Hz] (nan unless
    k < 0), the wetted frustum length [m] (``validation.body_wetting.forebody_wetted_length`` of
    ``VehicleDynamics.body_wetting`` at the equilibrium), transom immersion [mm], and for the strip variants the
    strip force [N] and its centre of pressure [m] on the loaded side.
    """
    from .body_wetting import forebody_wetted_length

    check_rig_arguments(speed, cone_angle_deg, 0.0, "strip_planing.probe_case")
    sim = case_simulation(MapCase(0.0, speed, cone_angle_deg, 0.0))
    curve = StripMomentCurve(sim, 0.0, variant)
    rows = []
    for equilibrium in curve.equilibria():
        state, loads, cavity, wetting = _at_equilibrium(curve, equilibrium)
        row = {"variant": variant, "speed": speed, "cone_angle": cone_angle_deg, "contact": equilibrium.contact,
               "pitch_deg": math.degrees(equilibrium.pitch), "stiffness": equilibrium.stiffness,
               "static_frequency_hz": (math.sqrt(-equilibrium.stiffness) / (2.0 * math.pi)
                                       if equilibrium.stiffness < 0.0 else math.nan),
               "frustum_wetted_m": forebody_wetted_length(wetting),
               "transom_immersion_mm": 1e3 * wetting.transom_immersion,
               "planing_force_n": float(loads.planing_force), "centre_of_pressure_m": math.nan}
        if variant != "transom":
            strips = curve.strip_loads(state, cavity)
            side = "upper" if equilibrium.contact == "upper" else "lower"
            row["centre_of_pressure_m"] = strips[side].centre_of_pressure
        rows.append(row)
    if not rows:
        rows.append({"variant": variant, "speed": speed, "cone_angle": cone_angle_deg, "contact": "none found",
                     "pitch_deg": math.nan})
    return rows


# ---------------------------------------------------------------------------------------------------------------
# An assumed rig inside the law's domain (docs/rig-runs.md section 20)
# ---------------------------------------------------------------------------------------------------------------

#: The study grid of the in-domain rig: pivot stations [m] and body diameters [m] (CHOICE: the earlier default
#: rig's 0.60 m and 120 mm, then steps of 0.05 m forward and 20 mm thinner; section 18's probes moved these two).
DOMAIN_PIVOTS = (0.60, 0.55, 0.50, 0.45)
DOMAIN_DIAMETERS = (0.120, 0.100, 0.080)
#: The cases of the criterion: the tank's cones [deg] and towing speeds [m/s] (paper section 2).
DOMAIN_CONES = RIG_CONE_ANGLES_DEG
DOMAIN_SPEEDS = RIG_SPEEDS
#: The rules of tank_data/rig_assumptions.toml kept for a changed body: the section 5 vehicle's (``Vehicle()``, [P]
#: section 5: m = 600 kg, D_b = 340 mm, L = 5.0 m, I_z = 900 kg m^2) mass per volume of its circumscribing cylinder
#: [kg/m^3], times the body volume, and its I_z / (m L^2) [1], here about the mass centre.
_SECTION5 = Vehicle()
RIG_DENSITY = _SECTION5.mass / (math.pi / 4.0 * _SECTION5.body_diameter ** 2 * _SECTION5.length)
RIG_INERTIA_RATIO = _SECTION5.inertia_y / (_SECTION5.mass * _SECTION5.length ** 2)


def rig_mass_overrides(rig) -> dict:
    """``mass`` [kg], ``inertia_y`` about the mass centre and ``inertia_x`` [kg m^2] of a changed rig body by the rules
    of ``tank_data/rig_assumptions.toml`` (ASSUMED): mass = :data:`RIG_DENSITY` times ``rig_geometry.model_volume``;
    I_y = :data:`RIG_INERTIA_RATIO` m L^2 (the pivot's offset then adds m d^2 in the dynamics); I_x a solid
    cylinder's m R^2 / 2 (as ``rig.rig_parameters``). ``rig``: a ``RigAssumptions`` with the changed body."""
    from .rig_geometry import model_volume

    mass = RIG_DENSITY * model_volume(rig)
    return {"mass": mass, "inertia_y": RIG_INERTIA_RATIO * mass * rig.model_length ** 2,
            "inertia_x": 0.5 * mass * (0.5 * rig.body_diameter) ** 2}


def domain_rig_overrides(pivot_station: float, body_diameter: float, planing_model: int = 3) -> dict:
    """Interface parameters of the assumed rig with another pivot [m] and body diameter [m] (ASSUMED, see the module).

    Mass and inertia by :func:`rig_mass_overrides` for the changed body; the rest of the rig as in
    ``tank_data/rig_assumptions.toml``; ``planing_model`` 3 is the law "strip".
    """
    from .tank_data import load_rig_assumptions

    rig = dataclasses.replace(load_rig_assumptions(), body_diameter=float(body_diameter))
    return {"planing_model": int(planing_model), "pivot_station": float(pivot_station),
            "body_diameter": float(body_diameter), **rig_mass_overrides(rig)}


def in_domain_trims(speed: float, cone_angle_deg: float, overrides: dict) -> list[tuple[float, str]]:
    """The restoring equilibria (k < 0) with the nose frustum dry of the rig with ``overrides``: (pitch [deg], contact).

    The criterion of docs/rig-runs.md section 20 (stated before the sweep): a rig geometry is inside the law's domain
    when every cone of :data:`DOMAIN_CONES` at every speed of :data:`DOMAIN_SPEEDS` has one.
    """
    from .body_wetting import forebody_wetted_length

    check_rig_arguments(speed, cone_angle_deg, 0.0, "strip_planing.in_domain_trims")
    sim = case_simulation(MapCase(0.0, speed, cone_angle_deg, 0.0), **(overrides or {}))
    curve = RigMomentCurve(sim, 0.0)
    found = []
    for equilibrium in curve.equilibria():
        if not equilibrium.stiffness < 0.0:
            continue
        wetting = _at_equilibrium(curve, equilibrium)[3]
        if forebody_wetted_length(wetting) == 0.0:
            found.append((math.degrees(equilibrium.pitch), equilibrium.contact))
    return found


def domain_cases(overrides: dict) -> dict[str, list]:
    """"<cone>/<speed>" -> :func:`in_domain_trims` of the rig with ``overrides`` for every case of the criterion
    (:data:`DOMAIN_CONES` x :data:`DOMAIN_SPEEDS`); the rig meets it where every list is non-empty."""
    return {f"{cone:g}/{speed:g}": in_domain_trims(speed, cone, overrides)
            for cone in DOMAIN_CONES for speed in DOMAIN_SPEEDS}


def domain_sweep(pivots=DOMAIN_PIVOTS, diameters=DOMAIN_DIAMETERS, planing_model: int = 3) -> list[dict]:
    """One row per (pivot, diameter): the mass, the cases meeting the criterion (of 9) and each case's trims."""
    rows = []
    for pivot in pivots:
        for diameter in diameters:
            overrides = domain_rig_overrides(pivot, diameter, planing_model)
            cases = domain_cases(overrides)
            rows.append({"pivot_m": pivot, "diameter_m": diameter, "mass_kg": overrides["mass"],
                         "cases_in_domain": sum(bool(v) for v in cases.values()), **cases})
    return rows


def nearest_in_domain(rows: list[dict]) -> dict | None:
    """The row meeting the criterion in every case nearest to the earlier default rig (0.60 m, 120 mm) in grid steps
    (pivot steps + diameter steps; a tie goes to the larger diameter, then the pivot further aft): the choice rule of
    docs/rig-runs.md section 20, stated before any frequency of these geometries was computed."""
    full = [r for r in rows if r["cases_in_domain"] == len(DOMAIN_CONES) * len(DOMAIN_SPEEDS)]
    if not full:
        return None

    def steps(row):
        return (DOMAIN_PIVOTS.index(row["pivot_m"]) + DOMAIN_DIAMETERS.index(row["diameter_m"]),
                -row["diameter_m"], -row["pivot_m"])
    return min(full, key=steps)


def domain_rig_linear(pivot_station: float, body_diameter: float, planing_model: int = 3, cones=DOMAIN_CONES,
                      speeds=DOMAIN_SPEEDS) -> list[dict]:
    """The linearised pitch mode at each lower-wall trim of the rig with that pivot and diameter
    (``linear.rig_analyse``: p_c frozen, and the gas in equilibrium), one row per cone and speed."""
    from . import linear

    overrides = domain_rig_overrides(pivot_station, body_diameter, planing_model)
    rows = []
    for cone in cones:
        for speed in speeds:
            trim = linear.rig_trim_point(speed, cone, "lower", overrides=overrides)
            frozen, gas = linear.rig_analyse(trim), linear.rig_analyse(trim, gas="equilibrium")
            rows.append({"cone_angle": cone, "speed": speed, "pitch_deg": math.degrees(trim.pitch),
                         "frequency_hz": frozen.frequency, "damping": frozen.damping, "stable": frozen.stable,
                         "frequency_gas_equilibrium_hz": gas.frequency, "damping_gas_equilibrium": gas.damping,
                         "stable_gas_equilibrium": gas.stable})
    return rows


#: The run grid of :func:`domain_rig_runs`: starting pitches [deg] (the report's map grid at delta_z = 0).
DOMAIN_START_PITCHES = (-6.0, -4.0, -2.0, 0.0, 2.0, 4.0)


def domain_rig_runs(pivot_station: float = 0.55, body_diameter: float = 0.100, planing_model: int = 0,
                    cavity_pressure_mode: int = 0, duration: float = 4.0, start_pitches=DOMAIN_START_PITCHES,
                    speeds=DOMAIN_SPEEDS, cones=DOMAIN_CONES, progress=None, overrides: dict | None = None) -> list[dict]:
    """Runs of the rig with that pivot and diameter over the map grid at delta_z = 0, in process, classified.

    One row per run: the start, the regime and reason of ``validation.regimes.classify_run`` over the report map's
    window (from ``rig.SETTLE_TIME`` = 0.5 s to the end, as ``rig.regime_table`` and ``rig_pulsation.long_runs``),
    the pitch frequency of ``rig.settled_frequency`` (spectral and crossings, the same window) for a ricochet, the
    share of that window with the nose frustum wetted (``rig.forebody_wetted_share``), and the stop reason of a run
    the model ended early (then "undetermined": a truncated run is not classified). ``planing_model`` defaults to
    0, the model's default law (section 20's in-domain rig has the same trims with "strip"; the vented rig of
    docs/rig-runs.md section 29 does not). ``overrides``: the interface parameters of another rig, used instead of those
    ``pivot_station`` and ``body_diameter`` give (which are then ignored; ``validation.vented_rig``), with
    ``planing_model`` and ``cavity_pressure_mode`` as given here.
    """
    from . import regimes
    from . import rig as rig_module
    from .tank_data import load_rig_assumptions, load_tank_test

    rig, tank = load_rig_assumptions(), load_tank_test()
    base = domain_rig_overrides(pivot_station, body_diameter, planing_model) if overrides is None else overrides
    overrides = {**base, "planing_model": int(planing_model), "cavity_pressure_mode": int(cavity_pressure_mode)}
    rows = []
    for cone in cones:
        for speed in speeds:
            for start in start_pitches:
                parameters = rig_module.rig_parameters(rig, tank, start_pitch_deg=start, towing_speed=speed,
                                                       **overrides)
                frame = rig_module.run_in_process(parameters, rig_module.rig_inputs(rig, tank, cone_angle_deg=cone),
                                                  duration)
                stop = frame.attrs.get("stop_reason") or ""
                row = {"cone_angle": cone, "speed": speed, "start_pitch_deg": start, "regime": "undetermined",
                       "reason": stop, "frequency_hz": math.nan, "frequency_crossings_hz": math.nan,
                       "forebody_wetted_share": rig_module.forebody_wetted_share(frame), "stopped": bool(stop)}
                if not stop:
                    diagnostics = regimes.classify_run(frame, settle_time=rig_module.SETTLE_TIME)
                    row.update(regime=diagnostics.regime, reason=diagnostics.reason)
                    if diagnostics.regime == regimes.RICOCHET:
                        estimate = rig_module.settled_frequency(frame)
                        row.update(frequency_hz=estimate.spectral, frequency_crossings_hz=estimate.crossings)
                rows.append(row)
                if progress is not None:
                    progress(len(rows), row)
    return rows


def main(argv=None) -> int:
    """Print the probe's table (``python -m validation.strip_planing [--cones ...] [--speeds ...] [--csv FILE]``)."""
    import argparse

    import pandas as pd

    parser = argparse.ArgumentParser(prog="python -m validation.strip_planing",
                                     description="The rig's equilibria with the planing load spread along the wetted "
                                                 "body (docs/rig-runs.md section 19).")
    parser.add_argument("--cones", type=float, nargs="+", default=list(PROBE_CONES), help="cone angles [deg]")
    parser.add_argument("--speeds", type=float, nargs="+", default=list(PROBE_SPEEDS), help="towing speeds [m/s]")
    parser.add_argument("--variants", nargs="+", choices=VARIANTS, default=list(VARIANTS), help="planing loads")
    parser.add_argument("--csv", default=None, help="also write the table to this CSV file")
    parser.add_argument("--domain-rig", action="store_true",
                        help="instead: the sweep of pivot and diameter for a rig inside the law's domain, the "
                             "geometry chosen by the stated rule and its linearised pitch mode (section 20, ~20 s)")
    parser.add_argument("--domain-runs", type=int, choices=(0, 1, 2, 3), default=None, metavar="PRESSURE_MODE",
                        help="instead: 4 s runs of the in-domain rig (pivot 0.55 m, 100 mm, the default planing law) "
                             "over the map grid with this cavity_pressure_mode, classified (section 20, ~1 min)")
    args = parser.parse_args(argv)
    if args.domain_rig:
        return _domain_rig_main(args)
    if args.domain_runs is not None:
        rows = domain_rig_runs(cavity_pressure_mode=args.domain_runs, progress=lambda n, row: print(
            f"{n}: {row['cone_angle']:g} deg, {row['speed']:g} m/s, {row['start_pitch_deg']:+g} deg: {row['regime']}",
            file=sys.stderr, flush=True))
        table = pd.DataFrame(rows)
        if args.csv:
            table.to_csv(args.csv, index=False)
        with pd.option_context("display.width", 250, "display.max_columns", 20, "display.max_colwidth", 70):
            print(table.drop(columns=["reason"]).to_string(index=False, float_format=lambda v: f"{v:.4g}"))
            print(table["regime"].value_counts().to_string())
        return 0
    rows = []
    for variant in args.variants:
        for cone in args.cones:
            for speed in args.speeds:
                try:
                    rows.extend(probe_case(speed, cone, variant))
                except ParameterError as error:
                    parser.exit(2, f"python -m validation.strip_planing: {error}\n")
                print(f"{variant}, {cone:g} deg, {speed:g} m/s: {len(rows)} equilibria so far", file=sys.stderr,
                      flush=True)
    table = pd.DataFrame(rows)
    if args.csv:
        table.to_csv(args.csv, index=False)
    with pd.option_context("display.width", 200, "display.max_columns", 20, "display.max_rows", 200):
        print(table.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    return 0


def _domain_rig_main(args) -> int:
    import pandas as pd

    sweep = domain_sweep()
    options = {"display.width": 250, "display.max_columns": 20, "display.max_colwidth": 60}
    with pd.option_context(*[x for kv in options.items() for x in kv]):
        print(pd.DataFrame(sweep)[["pivot_m", "diameter_m", "mass_kg", "cases_in_domain"]].to_string(index=False))
    chosen = nearest_in_domain(sweep)
    if chosen is None:
        print("no geometry of the grid meets the criterion in every case")
        return 0
    print(f"chosen (nearest to the earlier default rig, 0.60 m and 120 mm; the default since 2026-12-13): "
          f"pivot {chosen['pivot_m']:g} m, diameter {chosen['diameter_m']:g} m")
    table = pd.DataFrame(domain_rig_linear(chosen["pivot_m"], chosen["diameter_m"]))
    if args.csv:
        table.to_csv(args.csv, index=False)
    with pd.option_context(*[x for kv in options.items() for x in kv]):
        print(table.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
