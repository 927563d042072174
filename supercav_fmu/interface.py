"""The co-simulation interface of the vehicle model: parameters, inputs and outputs.

This table is the single source of the interface. The FMU slave (``fmu_src``) declares its FMI
variables from it, the build step writes units and ranges into ``modelDescription.xml`` from it,
the README's interface table is generated from it, and :class:`supercav_fmu.simulation.Simulation`
reads its parameters and inputs by these names.

Units at the interface are the display units engineers use (deg, deg/s); the model converts to SI
and radians inside. Defaults reproduce the paper's section 5 calculation model with the Fig. 9 b case
(beta_n = 40 deg, balanced start, depth stabilisation on).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

Causality = Literal["parameter", "input", "output"]
VarType = Literal["Real", "Integer", "Boolean", "String"]


@dataclass(frozen=True)
class Variable:
    """One interface variable.

    Attributes
    ----------
    name : str
        FMI variable name.
    causality : {"parameter", "input", "output"}
    type : {"Real", "Integer", "Boolean", "String"}
    unit : str
        Unit symbol at the interface ("1" dimensionless, "" for Boolean/Integer/String).
    start : float | int | bool | str | None
        Default (parameters, inputs); None for outputs.
    minimum, maximum : float | None
        Valid range (inclusive); None when unbounded or not applicable.
    description : str
    """

    name: str
    causality: Causality
    type: VarType
    unit: str
    start: object
    minimum: float | None
    maximum: float | None
    description: str


def _p(name, unit, start, lo, hi, text, type_="Real"):
    return Variable(name, "parameter", type_, unit, start, lo, hi, text)


def _i(name, unit, start, lo, hi, text):
    return Variable(name, "input", "Real", unit, start, lo, hi, text)


def _o(name, unit, text, type_="Real"):
    return Variable(name, "output", type_, unit, None, None, None, text)


PARAMETERS: tuple[Variable, ...] = (
    _p("equivalent_disk_diameter", "m", 0.070, 0.005, 1.0,
       "Diameter of the disk cavitator equivalent to the cone (eq. 5); paper section 5: 70 mm"),
    _p("cavitator_diameter", "m", 0.0, 0.0, 1.0,
       "Cone base diameter D_n (0, or at least the smallest equivalent disk, 5 mm); 0: derived from the "
       "equivalent disk and the initial cone angle (eq. 5)"),
    _p("body_length", "m", 5.0, 0.5, 50.0, "Length L from the cavitator to the transom (paper section 5)"),
    _p("body_diameter", "m", 0.34, 0.01, 5.0, "Diameter D_b of the cylindrical part (paper section 5)"),
    _p("mass", "kg", 600.0, 0.01, 1.0e6, "Vehicle mass m (paper section 5)"),
    _p("x_cg", "m", 3.0, 0.0, 50.0, "Mass-centre position x_c from the cavitator (paper section 5)"),
    _p("inertia_x", "kg.m2", 8.0, 1.0e-6, 1.0e7, "Roll moment of inertia I_x (paper section 5)"),
    _p("inertia_y", "kg.m2", 900.0, 1.0e-6, 1.0e8, "Pitch/yaw moment of inertia I_y = I_z (paper section 5)"),
    _p("initial_speed", "m/s", 120.0, 1.0, 400.0, "Initial speed V (paper section 5)"),
    _p("initial_depth", "m", 10.0, 0.0, 1000.0, "Initial depth H of the mass centre (paper section 5)"),
    _p("gas_supply_rate_initial", "m3/s", 0.072125, 0.0, 10.0,
       "Gas supply used for the initial (steady) cavity; paper section 5: 72.125 l/s"),
    _p("start_balanced", "", True, None, None,
       "Start at the balanced delta_z*, psi* of paper section 6", "Boolean"),
    _p("autopilot", "", True, None, None,
       "Depth stabilisation by law (16) (beta_n > beta_cr) or (17) (beta_n < beta_cr), chosen by the cone angle at "
       "initialisation and kept: a later cone_angle across beta_cr is logged as a warning (the law then feeds back "
       "with the wrong sign)", "Boolean"),
    _p("delta_z_from_balance", "", False, None, None,
       "With the autopilot and the program path off: the input delta_z is an offset from the balanced delta_z* "
       "(as it is with the autopilot on) instead of absolute, for open-loop runs from the trim; needs "
       "start_balanced", "Boolean"),
    _p("program_path", "", False, None, None,
       "Program-path control of the end of section 8 instead of law (16)/(17): delta_z from the depth error "
       "and the path angle, the vertical fins from the course path angle (gains: ASSUMPTION, "
       "supercav_fmu/autopilot.py)", "Boolean"),
    _p("k1", "1", 2.0, 0.0, 1.0e3,
       "Gain of the depth deviation y / L in laws (16)/(17) [rad per unit y/L] (units: supercav_fmu/autopilot.py)"),
    _p("k2", "1", 5.0, 0.0, 1.0e3, "Gain of the pitch deviation psi - psi* [rad/rad] in laws (16)/(17)"),
    _p("k3", "1", 10.0, 0.0, 1.0e3,
       "Gain of the dimensionless pitch rate omega_z L / V in laws (16)/(17) (units: supercav_fmu/autopilot.py)"),
    _p("speed_mode", "", 0, 0, 1, "0: speed held by thrust along the axis; 1: free (no thrust)", "Integer"),
    _p("ventilated", "", True, None, None, "True: ventilated cavity with gas balance; False: vapour cavity",
       "Boolean"),
    _p("cavity_pressure_mode", "", 0, 0, 3,
       "Cavity pressure: 0 the gas balance (the paper's model); 1 held at its value at the start (the gas "
       "equilibrium of the initial supply); 2 the cavitation number held at its start value at the cavitator's "
       "current depth and the vehicle's current speed; 3 vented: the cavity open to the atmosphere, p_c = the "
       "atmospheric pressure from the start on (sigma = 2 g H / V^2; docs/rig-runs.md section 28). 1-3 are "
       "simplifications without the gas balance (not integrated, gas_supply_rate then ignored; no breathing mode of "
       "the cavity; docs/rig-runs.md section 13)", "Integer"),
    _p("planing_model", "", 0, 0, 3, "Planing: 0 Logvinovich (default), 1 sin*cos, 2 unsteady impulse form, 3 strip: "
       "the same law at 48 body stations, for a body wetted along its length (docs/physics-planing-fins.md 3b)",
       "Integer"),
    _p("planing_rate_factor", "1", 1.0, 0.0, 1000.0,
       "Factor k_w on the immersion-rate term w/V of the planing incidence (1: the quasi-steady "
       "Logvinovich/Dzielski-Kurdila form; docs/vehicle.md)"),
    _p("fin_model", "", 0, 0, 2,
       "Fin relation: 0 Tulin linear supercavitating plate (default), 1 Dzielski-Kurdila, 2 free-streamline "
       "(Kirchhoff-Rayleigh) plate, nonlinear in the angle of attack (docs/physics-planing-fins.md)", "Integer"),
    _p("fin_wetting", "", 0, 0, 1,
       "Fin wetting: 0 the fin relation's ventilated law always (default); 1 the fully wetted plate (2 pi per rad "
       "with a lifting-line span correction) where a fin does not pierce the cavity, blended with the ventilated "
       "law over fin_wetting_band chords of its depth in the cavity (a modelling option, not adopted; "
       "docs/physics-planing-fins.md section 5)", "Integer"),
    _p("fin_wetting_band", "1", 0.5, 0.01, 10.0,
       "Width of the fin_wetting = 1 blend band, in fin chords, of the fin's depth in the cavity (ASSUMPTION, "
       "not from a source; supercav_fmu/fins.py)"),
    _p("cavity_axis_lift", "", 1, 0, 1,
       "Cavity-axis deflection by the cavitator lift, eq. (9): 0 the lift at each section's birth (Logvinovich "
       "memory: it reaches the transom one transit time later), 1 the current lift along the whole axis "
       "(quasi-steady; docs/physics-cavity.md)", "Integer"),
    _p("internal_step", "s", 1.0e-3, 1.0e-5, 1.0e-2,
       "Fixed internal integration step (also the cavity section spacing divided by the speed); 1 ms converges the "
       "stabilised runs, the section 8 distances and the 40 and 60 deg open loops' tail-slap (within about 1 %), "
       "the disk's open loop wants 0.5 ms (docs/vehicle.md 'The step of the section 7 runs')"),
    _p("leakage_law", "", 0, 0, 2,
       "Gas leakage law: 0 automatic (re-entrant jet unless its equilibrium has sigma Fr_d < 1), 1 re-entrant "
       "jet, 2 twin vortex (the section 2 tank rig: sigma Fr_d ~ 0.45)", "Integer"),
    _p("gas_supply_reference", "", 0, 0, 1,
       "Pressure the gas supply volume rates refer to: 0 the cavity gas state (mass rate rho_g Q_in; default), 1 "
       "atmospheric pressure (a fixed mass rate p_atm Q_in / (R T)); the leakage constant is calibrated on paper "
       "section 5 with the same reference (gamma 0.0096 / 0.018; docs/physics-ventilation.md section 1.1)", "Integer"),
    _p("fin_layout", "", 3, 0, 3,
       "Cavity-piercing fins: 0 none, 1 vertical pair (top, bottom), 2 horizontal pair, 3 cross of four",
       "Integer"),
    _p("fin_span", "m", 0.25, 0.0, 5.0, "Span of each fin from the body surface (ASSUMPTION for section 5); 0: no fins, as fin_layout = 0"),
    _p("fin_chord", "m", 0.06, 0.001, 5.0, "Chord of each fin (ASSUMPTION for section 5)"),
    _p("fin_station", "m", 0.0, 0.0, 50.0,
       "Body station of the fins from the cavitator; 0: 0.05 m ahead of the transom"),
    _p("roll_control", "", True, None, None,
       "Ideal roll stabilisation holding the roll angle at zero (ASSUMPTION: the paper shows no roll)",
       "Boolean"),
    _p("rig_mode", "", False, None, None,
       "Towing-tank rig (paper section 10, Fig. 14): towed at constant speed, free in pitch only about the pivot",
       "Boolean"),
    _p("pivot_station", "m", 0.0, 0.0, 50.0, "Rig pivot station from the cavitator; 0: at the mass centre"),
    _p("initial_pitch", "deg", 0.0, -30.0, 30.0, "Initial pitch when start_balanced is false"),
    _p("initial_pitch_rate", "deg/s", 0.0, -60.0, 60.0,
       "Pitch rate omega_z added to the start (balanced or not; on the rig about the pivot): the seed of a stability "
       "run, as a balance is an equilibrium to round-off; the report's Fig. 9 runs seed 0.01 rad/s = 0.5730 deg/s"),
)

INPUTS: tuple[Variable, ...] = (
    _i("cone_angle", "deg", 40.0, 30.0, 180.0,
       "Cone angle beta_n; its value at initialisation sizes and balances the cavitator, later changes vary "
       "beta_n at fixed D_n (paper section 9)"),
    _i("delta_z", "deg", 0.0, -20.0, 20.0,
       "Rotary angle in the vertical plane: absolute when the autopilot is off (an offset from delta_z* with "
       "delta_z_from_balance), an offset added to the autopilot's command when it is on"),
    _i("delta_y", "deg", 0.0, -20.0, 20.0,
       "Rotary angle in the horizontal plane (course control), absolute"),
    _i("fin_deflection", "deg", 0.0, -30.0, 30.0, "Deflection of the vertical fins (course): positive turns their "
       "leading edges to port, pushing the tail to port and turning the vehicle to starboard"),
    _i("gas_supply_rate", "m3/s", 0.072125, 0.0, 10.0, "Gas supply rate Q_in into the cavity"),
    _i("path_depth", "m", 10.0, 0.0, 1000.0, "Program path: commanded depth of the mass centre"),
    _i("path_course", "deg", 0.0, -180.0, 180.0,
       "Program path: commanded course path angle chi (positive to port, as the yaw)"),
)

OUTPUTS: tuple[Variable, ...] = (
    _o("distance", "m", "Horizontal distance of the mass centre along the initial heading"),
    _o("depth", "m", "Depth of the mass centre"),
    _o("lateral_offset", "m", "Horizontal offset of the mass centre to starboard"),
    _o("speed", "m/s", "Speed of the mass centre"),
    _o("pitch", "deg", "Pitch angle psi"),
    _o("yaw", "deg", "Yaw angle phi"),
    _o("roll", "deg", "Roll angle"),
    _o("angle_of_attack", "deg", "Angle of attack alpha"),
    _o("roll_rate", "deg/s", "Body rate omega_x"),
    _o("yaw_rate", "deg/s", "Body rate omega_y"),
    _o("pitch_rate", "deg/s", "Body rate omega_z"),
    _o("cavity_length", "m", "Cavity length (closure of the section profile)"),
    _o("cavity_diameter", "m", "Maximum cavity diameter"),
    _o("cavitation_number", "1", "Cavitation number sigma from the cavity pressure"),
    _o("cavity_pressure", "Pa", "Cavity pressure p_c"),
    _o("cavitator_drag", "N", "Cavitator drag q S_n c_x, eqs. (3), (11), (12) (acts along -x_b: docs/vehicle.md)"),
    _o("cavitator_lift", "N", "Cavitator lift q S_n c_y, eq. (1), signed along the inclination plane"),
    _o("planing_force", "N", "Planing force of the afterbody on the cavity wall (the normal force at the transom; "
                             "with planing_model 3 the sum over the wetted stations)"),
    _o("wall_contact", "", "0 none, 1 lower wall, 2 upper wall, 3 elsewhere", "Integer"),
    _o("fin_force_normal", "N", "Fins' force along the body's y axis (up in the plane of symmetry): their share of "
                                "the afterbody load in pitch"),
    _o("fin_force_side", "N", "Fins' force along the body's z axis (to starboard): the rudder's and the fins' side force"),
    _o("delta_z_applied", "deg", "Rotary angle delta_z applied to the cavitator"),
    _o("delta_z_balanced", "deg", "Balanced delta_z* (computed at initialisation); without a balanced start "
                                  "(start_balanced = false, or rig_mode) the initial delta_z input instead: the "
                                  "reference law (16)/(17) holds either way"),
    _o("pitch_balanced", "deg", "Balanced pitch psi* (computed at initialisation); without a balanced start "
                                "(start_balanced = false, or rig_mode) initial_pitch instead: the reference law "
                                "(16)/(17) holds either way"),
    _o("model_running", "", "True while the model steps; false before a successful initialisation, after a failed "
                            "one and once the FMU stopped the run (fmi2Discard; the reason is in the log). The other "
                            "outputs are 0 when it was never true", "Boolean"),
    # appended (2026-12-13) after every earlier output, so that their value references stay as they were
    _o("body_wetted_fraction", "1", "Share of the body's 100 stations whose surface lies beyond the cavity wall "
                                    "(0.01 while only the transom planes: one station; behind a cavity closure the "
                                    "partially cavitating afterbody; docs/physics-planing-fins.md section 1a)"),
    _o("forebody_wetted", "", "True when the body surface lies beyond the cavity wall at a station of the nose "
                              "frustum (ahead of the cylinder start): outside the domain of the transom planing law, "
                              "which puts no pressure load there", "Boolean"),
    # appended (2026-12-13, a review: the sized D_n was named only in an error message)
    _o("cavitator_base_diameter", "m", "Cavitator base diameter D_n of the run: the eq. (5) sizing from "
                                       "equivalent_disk_diameter at the initial cone_angle, or the parameter "
                                       "cavitator_diameter when it is set"),
)

#: The outputs the FMU slave computes itself (its own status), not :meth:`Simulation.outputs`.
SLAVE_OUTPUTS: tuple[str, ...] = ("model_running",)

ALL_VARIABLES: tuple[Variable, ...] = PARAMETERS + INPUTS + OUTPUTS


def by_name() -> dict[str, Variable]:
    """The interface variables keyed by name."""
    return {v.name: v for v in ALL_VARIABLES}


def default_parameters() -> dict[str, object]:
    """Default parameter values keyed by name."""
    return {v.name: v.start for v in PARAMETERS}


def default_inputs() -> dict[str, float]:
    """Default input values keyed by name."""
    return {v.name: v.start for v in INPUTS}


def range_text(variable: Variable) -> str:
    """Human-readable valid range of an interface variable, e.g. ``[30, 180] deg``."""
    if variable.minimum is None and variable.maximum is None:
        return "any value"
    low = "-inf" if variable.minimum is None else f"{variable.minimum:g}"
    high = "inf" if variable.maximum is None else f"{variable.maximum:g}"
    unit = f" {variable.unit}" if variable.unit and variable.unit != "1" else ""
    return f"[{low}, {high}]{unit}"


def _is_bool(value) -> bool:
    """A Python or numpy bool (numpy 2 names its type ``bool``, numpy 1 ``bool_``)."""
    return isinstance(value, bool) or type(value).__name__ in ("bool", "bool_")


def is_real_number(value) -> bool:
    """One real number, a Python or numpy scalar, not a bool (``float(True)`` is 1) and not a string."""
    import numbers

    return isinstance(value, numbers.Real) and not _is_bool(value)


def type_problem(variable: Variable, value) -> str | None:
    """Why ``value`` is not of ``variable``'s FMI type, or None: a Boolean takes a bool or 0 / 1, an Integer a
    whole number (not a bool), a Real a real number (not a bool, not a string). A Python API takes any object,
    and ``float(True)`` or ``float("600")`` would pass a Real's range check (API audit, 2026-12-13)."""
    import numbers

    if variable.type == "Boolean":
        if _is_bool(value) or (
                isinstance(value, numbers.Integral) and value in (0, 1)):
            return None
        return f"{variable.name} = {value!r} is not a Boolean (true / false, or 1 / 0)"
    if not is_real_number(value):
        kind = "an integer" if variable.type == "Integer" else "a real number"
        return f"{variable.name} = {value!r} is not {kind}"
    if variable.type == "Integer" and not (math.isfinite(float(value)) and float(value).is_integer()):
        return f"{variable.name} = {value!r} is not an integer"
    return None


def value_problem(variable: Variable, value) -> str | None:
    """Why ``value`` is not acceptable for ``variable`` (a number, finite, within its range), or None.

    The one formatter of the interface's value checks (the FMU slave's setters and
    ``Simulation.from_parameters`` / ``set_inputs``); Booleans and the integer type are checked by the
    callers. The message names the variable, its value and its valid range, e.g.
    ``"cone_angle = nan is not finite (valid range [30, 180] deg)"``.
    """
    if variable.type == "Boolean":
        return None
    try:
        number = float(value)
    except (TypeError, ValueError):
        return f"{variable.name} = {value!r} is not a number"
    if not math.isfinite(number):
        return f"{variable.name} = {number!r} is not finite (valid range {range_text(variable)})"
    too_low = variable.minimum is not None and number < variable.minimum
    too_high = variable.maximum is not None and number > variable.maximum
    if too_low or too_high:
        shown = value if isinstance(value, (int, float)) else number
        return f"{variable.name} = {shown!r} is outside the valid range {range_text(variable)}"
    return None
