"""Linearised stability of balanced points with python-control (issue 5, part 4).

At a balanced (trim) point of paper section 6 the nonlinear model of ``supercav_fmu`` is
linearised numerically and wrapped as python-control systems:

* **Longitudinal**: states height deviation y [m] (up), vertical velocity v_y [m/s] (earth frame),
  pitch deviation psi - psi* [rad], pitch rate dpsi/dt [rad/s]; input delta_z [rad]. The speed is
  held by the thrust (``speed_mode = 0``, the model's default): v_x = sqrt(V^2 - v_y^2 - v_z^2).
* **Lateral**: states lateral offset z [m] (starboard), lateral velocity v_z [m/s], yaw phi [rad]
  (nose to port positive), yaw rate dphi/dt [rad/s]; inputs delta_y [rad] and the vertical-fin
  deflection [rad]. Roll is held at zero (a simpler model: the roll degree of freedom, I_x = 8 kg m^2,
  is not represented; any roll moment is taken as absorbed).
* **Cavity memory**: the cavity wall at the transom was laid by the cavitator a transit time
  ``tau = s / V`` earlier, ``s`` the horizontal distance from the cavitator to the transom at the
  trim (``L cos psi*``). The loads are evaluated with a steady cavity (``UnsteadyCavity.
  initialize_steady``, eqs. 6-10) laid along the straight path tangent to the cavitator's path at
  that earlier time: through the delayed cavitator height, with the delayed path angle (and the
  delayed lateral offset and course angle), and with the delayed cavitator lift vector c_y e_lift
  that bends the axis by eq. (9). Each of these six "cavitator signals" passes through a Pade
  approximation of the delay ``exp(-tau s)`` (``ct.pade``, order :data:`DEFAULT_PADE_ORDER`).
  This is an approximation of the Logvinovich cavity of the nonlinear model: the section at the
  transom (and the fins, 0.05 m ahead of it) is exact to first order, the sections in between
  are replaced by the tangent line (they carry no load). The cavity pressure p_c is frozen at its
  trim value by default (ASSUMPTION, stated in docs/linearisation.md; the report's results); ``analyse(...,
  gas="balance")`` closes the longitudinal plant through the model's gas balance linearised instead
  (:func:`gas_balance_system` of :func:`vehicle_breathing_case`, docs/linearisation.md section 8: it slows the
  40 deg depth mode by 30 %, it does not stabilise it).
* **Jacobian**: central finite differences of :meth:`VehicleDynamics.loads` (the real nonlinear
  loads: cavitator at its local inflow, planing, fins, gravity, thrust) with the steps of
  :data:`DEFAULT_STEPS`: 2 x 17 load evaluations per trim point. The same core is also a
  ``ct.nlsys`` (:meth:`TrimLinearisation.nonlinear_core`) so that ``ct.linearize`` gives an
  independent (forward-difference) Jacobian for the tests.
* **Rigid body**: the translational and rotational equations of ``rigid_body`` (``dv/dt = F/m``,
  ``domega_B/dt = I^-1 (M - omega x I omega)``); the Euler accelerations are the components of
  ``R domega_B/dt`` along y_E (yaw) and along the pitch axis ``R_y(phi) z`` (pitch), the roll
  component being discarded (roll held).

Closed loops: law (16)/(17) of section 7 through :class:`supercav_fmu.autopilot.DepthStabilizer`
(its own units and signs: y / L, radians, omega_z L / V), linearised by differences of
``DepthStabilizer.command``; loop broken at delta_z: ``L(s) = -K G(s)`` (negative-feedback
convention of ``ct.stability_margins``).

Control effectiveness: d(pitching moment)/d(delta_z) and d(vertical force)/d(delta_z) with the cavity
frozen (the instantaneous effect of the rotary angle), on a grid of cone angles at the level
state, delta_z = 0 and the trim sigma; by eq. (2) it vanishes at beta_cr = 86.85 deg.

The towing-tank rig (paper section 10; ``validation.rig``'s ``rig_mode`` configuration): the trim is
the root of the moment about the pivot (:class:`RigMomentCurve`: the model in its own steady tank
cavity at each pitch; scan + Brent, :func:`rig_trim_point`, :class:`RigTrimError` when no root has
the requested wall contact); :class:`RigLinearisation` is the same core with the rig's one degree
of freedom (states :data:`RIG_STATES`, ``VehicleDynamics.pivot_derivative``), the same delayed
cavity and Pade delays, and the gas either frozen (p_c held) or in equilibrium (sigma held), the
two limits, or the model's gas balance linearised (``gas = "balance"``, :func:`gas_balance_system`;
the limits do not bracket it, docs/linearisation.md section 6) (:meth:`TrimLinearisation.cavity_pressure`). The rig is not
controlled (fixed rotary-angle adapters): open-loop poles and the delta_z -> pitch frequency
response, no loop margins (docs/linearisation.md, section 6).

Units: SI and radians inside; degrees only in the printed tables, the figures and the check ids.

The report's ``linear`` part is :func:`run` (its figures are drawn by :mod:`validation.figures_linear`, imported
inside it, as the other parts import their figure modules); the ``supercav margins`` command line is
:mod:`validation.margins_cli`. Both import this module; at import time this module imports neither of them nor
matplotlib (``python -m validation.linear`` still runs ``supercav margins``).
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from functools import cached_property, lru_cache

import numpy as np

from supercav_fmu import interface
from supercav_fmu.autopilot import DepthStabilizer
from supercav_fmu.balancing import BalanceError, level_state, pivot_state
from supercav_fmu.cavitator import Cavitator, base_diameter_for_equivalent_disk
from supercav_fmu.cavity_unsteady import UnsteadyCavity
from supercav_fmu.checks import ParameterError, check_range
from supercav_fmu.dynamics import Controls, VehicleDynamics
from supercav_fmu.frames import quaternion_from_euler, rotation_matrix
from supercav_fmu.rigid_body import ANGULAR_VELOCITY_B, ATTITUDE, make_state
from supercav_fmu.fmu_experiment import PAPER_RUN_DISTANCE
from supercav_fmu.simulation import GAS_BALANCE, PRESSURE_HELD, SIGMA_HELD

from .rig import RIG_CONE_ANGLES_DEG, RIG_ROTARY_ANGLES_DEG, RIG_SPEEDS

#: Speed of the paper's vehicle runs [m/s] (section 5; the interface default initial_speed).
PAPER_SPEED = float(interface.by_name()["initial_speed"].start)
#: Cone angles of Table 3 [deg] (paper section 6); 80 and 90 deg are used when a balance exists.
TABLE3_CONE_ANGLES_DEG = (30.0, 40.0, 60.0, 80.0, 90.0, 120.0, 150.0, 180.0)

#: Order of the Pade approximation of the transit delay (convergence shown by
#: :func:`pade_convergence`, docs/linearisation.md).
DEFAULT_PADE_ORDER = 6
#: Valid Pade orders [1] of the transit delay: any linearisation (``delay_system``), ``supercav margins``
#: with and without ``--rig``. With the time-scaled realisation of :func:`delay_system` the loop's frequency
#: response is the Pade transfer function's to 1e-12 up to order 11 and wrong at 12 (measured 2026-12-12,
#: 40 deg; test_linear.py); 10 keeps a margin.
PADE_ORDERS = (1, 10)
#: Towing speed of ``supercav margins --rig`` when ``--speed`` is not given [m/s].
RIG_DEFAULT_SPEED = 8.5

#: States of the full (longitudinal + lateral) core, deviations from the trim, SI.
STATES = ("height", "vertical_velocity", "pitch", "pitch_rate",
          "lateral_offset", "lateral_velocity", "yaw", "yaw_rate")
STATE_UNITS = ("m", "m/s", "rad", "rad/s", "m", "m/s", "rad", "rad/s")
#: Control inputs [rad].
INPUTS = ("delta_z", "delta_y", "fin_deflection")
#: Units of :data:`INPUTS`.
INPUT_UNITS = ("rad", "rad", "rad")
#: Cavitator signals whose delayed values lay the cavity at the transom (deviations from the trim):
#: height [m], path angle in the vertical plane [rad], vertical component of the lift vector c_y e_lift
#: [1], lateral offset [m], course path angle (to port positive) [rad], lateral component of c_y e_lift [1].
SIGNALS = ("cavitator_height", "cavitator_path_angle", "cavitator_lift_vertical",
           "cavitator_lateral_offset", "cavitator_course_angle", "cavitator_lift_lateral")
#: Units of :data:`SIGNALS`.
SIGNAL_UNITS = ("m", "rad", "1", "m", "rad", "1")
DELAYED = tuple(f"{name}_delayed" for name in SIGNALS)
#: The cavitator-lift signals (eq. (9)): not delayed when the cavity axis follows the current lift
#: (``cavity_axis_lift = 1``, :func:`undelayed`).
LIFT_SIGNALS = (SIGNALS.index("cavitator_lift_vertical"), SIGNALS.index("cavitator_lift_lateral"))

#: Inputs of the core from the linearised gas balance (``gas = "balance"``, :func:`gas_balance_system`):
#: the cavity-pressure perturbation dp_c [Pa]; the transom section's area perturbation by the p_c
#: history, dS_t = (k / rho) E(tau, s) dp_c [m^2]; and its slope along the section age,
#: d(dS)/da at a = tau, = (k / rho) tau dp_c(t - tau) [m^2/s] (derived here from the section law, module
#: ``memory_line``; the slope is the planing incidence's wall-slope part); the p_c of the transom section's
#: birth, dp_c(t - tau) [Pa], and its rate d/dt dp_c(t - tau) [Pa/s] (the birth sigma of the sections near
#: the transom, :func:`_add_birth_sigma`: their eq. (10) offsets, and eq. (9)'s with the per-section axis).
GAS_INPUTS = ("cavity_pressure_perturbation", "transom_area_perturbation", "transom_area_slope_perturbation",
              "birth_pressure_perturbation", "birth_pressure_rate_perturbation")
#: Central-difference steps of :data:`GAS_INPUTS` (ASSUMPTION, as :data:`DEFAULT_STEPS`: 1 Pa changes
#: sigma by 3e-5; 4e-6 m^2 moves the transom radius, ~0.06 m, by 1e-5 m; 1e-4 m^2/s moves the wall
#: 6e-7 m^2 over the 6 ms from the transom to the fins; 1 Pa at birth changes the birth sigma by 3e-5;
#: 100 Pa/s changes it by 2e-5 at 6 ms from the transom's age; all enter the layout linearly).
GAS_STEPS = (1.0, 4e-6, 1e-4, 1.0, 100.0)

LONGITUDINAL = {"states": (0, 1, 2, 3), "inputs": (0,), "signals": (0, 1, 2)}
LATERAL = {"states": (4, 5, 6, 7), "inputs": (1, 2), "signals": (3, 4, 5)}

#: Central-difference steps per state [SI], input [rad] and delayed signal (ASSUMPTION: chosen so
#: that the transom immersion, 1-2 mm at the trims, changes by < 1e-4 m; the tests show that
#: halving/doubling them changes the Jacobian by < 1e-3 relative).
DEFAULT_STEPS = {
    "states": (1e-4, 1e-3, 1e-5, 1e-4, 1e-4, 1e-3, 1e-5, 1e-4),
    "inputs": (1e-5, 1e-5, 1e-5),
    "delayed": (1e-4, 1e-5, 1e-5, 1e-4, 1e-5, 1e-5),
}

#: Gains k1, k2, k3 of section 7 (Fig. 9 b: k1 = 2.0, k2 = 5.0, k3 = 10.0) [1] - paper section 7.
PAPER_GAINS = (2.0, 5.0, 10.0)

#: Poles slower than this [rad/s] are the depth (rigid-body) modes of paper section 7; the faster ones
#: are the delay-planing modes of the afterbody on the cavity wall (ASSUMPTION of the split, with its
#: evidence: at every Table 3 balance the slow poles have |s| < 10 rad/s and the fast ones
#: |s| > 44 rad/s, open and closed loop; 20 rad/s is also below 1/tau = 24 rad/s and far above the
#: time scale of Fig. 9, 500 m in 4.2 s).
DEPTH_MODE_LIMIT = 20.0

#: Duration [s] and internal step [s] of the nonlinear perturbation runs of the report (the open loop
#: is unstable; the unperturbed run keeps its planing contact over this time). The step is a quarter
#: of the interface default: the agreement improves with the step (see :func:`perturbation_response`),
#: and at 2.5e-4 s the linear model agrees with the
#: nonlinear difference to 0.30 % (height) and 2.17 % (pitch), against 1.18 % and 7.50 % at 1e-3 s
#: (docs/linearisation.md section 4).
PERTURBATION_DURATION = 0.1
PERTURBATION_STEP = 2.5e-4

#: The representations of the gas in the cavity (:attr:`TrimLinearisation.GAS_MODELS`: its keys, in this
#: order) and the model option ``cavity_pressure_mode`` of each one's nonlinear run
#: (:func:`_prescribed_pressure_run`; the codes are ``supercav_fmu.simulation``'s, the interface parameter's
#: 0 / 1 / 2): ``"frozen"``, p_c held at the start's value; ``"equilibrium"``, sigma held at its start value;
#: ``"balance"``, the model's own gas balance. The interface's 3 (vented, p_c = p_atm) has no gas model of its own:
#: a vented trim (``overrides={"cavity_pressure_mode": 3}``) is linearised "frozen", its p_c being p_atm.
RUN_PRESSURE_MODES = {"frozen": PRESSURE_HELD, "equilibrium": SIGMA_HELD, "balance": GAS_BALANCE}


# ------------------------------------------------------------------------------------------------
# trim point
# ------------------------------------------------------------------------------------------------
@dataclass
class TrimPoint:
    """A balanced point of paper section 6 and what the linearisation needs of it.

    Attributes
    ----------
    cone_angle : float
        beta_n [rad].
    dynamics : VehicleDynamics
        The model's equations of motion (cavitator sized for ``cone_angle``).
    delta_z, pitch : float
        delta_z*, psi* [rad].
    speed, depth : float
        V [m/s], H [m] of the mass centre.
    sigma : float
        Cavitation number of the balance [1].
    spacing : float
        Cavity section spacing [m] (as in the simulation).
    cavity_pressure : float
        p_c of the balanced steady cavity [Pa], frozen in the linearisation.
    lift_vector : ndarray (3,)
        c_y e_lift of the cavitator at the trim (earth frame) [1], the input of eq. (9).
    stabilizer : DepthStabilizer
        Law (16)/(17) with the gains of the simulation settings.
    extrapolated : bool
        |delta_z*| > 20 deg (eq. (1) continued beyond its validity).
    planing_force, fin_force : float
        The afterbody's load at the balance [N]: the transom's planing force on the lower wall and the fins'
        normal force (``balancing.Balance``; planing 0 when the fins carry it alone).
    parameters : dict or None
        The interface parameters the trim was balanced with (:func:`trim_point`, gains included), for
        rebuilding its ``Simulation`` (:func:`vehicle_breathing_case`); None when not made by :func:`trim_point`.
    """

    cone_angle: float
    dynamics: VehicleDynamics
    delta_z: float
    pitch: float
    speed: float
    depth: float
    sigma: float
    spacing: float
    cavity_pressure: float
    lift_vector: np.ndarray
    stabilizer: DepthStabilizer
    extrapolated: bool = False
    planing_force: float = math.nan
    fin_force: float = math.nan
    parameters: dict | None = None

    @property
    def state(self) -> np.ndarray:
        """Rigid-body state (13,) of the trim."""
        return level_state(self.depth, self.speed, self.pitch)

    @property
    def controls(self) -> Controls:
        return Controls(delta_z=self.delta_z, cone_angle=self.cone_angle)

    @property
    def transit_distance(self) -> float:
        """Horizontal distance cavitator -> transom at the trim, L cos psi* [m]."""
        return self.dynamics.vehicle.length * math.cos(self.pitch)

    @property
    def transit_time(self) -> float:
        """tau = (distance cavitator -> transom) / V [s]: age of the cavity section at the transom."""
        return self.transit_distance / self.speed


def trim_point(cone_angle_deg: float, parameters: dict | None = None, gains=PAPER_GAINS) -> TrimPoint:
    """Balance the model at ``cone_angle_deg`` as :class:`supercav_fmu.simulation.Simulation` does.

    Parameters
    ----------
    cone_angle_deg : float
        beta_n [deg], 30-180.
    parameters : dict, optional
        Interface parameters of ``Simulation.from_parameters`` (default: the paper's section 5 case).
    gains : (float, float, float)
        k1, k2, k3 of law (16)/(17) [1] (default: section 7).

    Raises
    ------
    ParameterError
        Cone angle outside [30, 180] deg.
    supercav_fmu.balancing.BalanceError
        When no balance exists (near beta_cr, paper section 6).
    """
    check_range("cone_angle_deg", cone_angle_deg, 30.0, 180.0, "linear.trim_point", "deg")
    params = dict(parameters or {})
    params.update({"k1": gains[0], "k2": gains[1], "k3": gains[2], "start_balanced": True})
    sim = _balanced_simulation(cone_angle_deg, params)
    dynamics, bal = sim.dynamics, sim.balance
    # The balance is solved with eq. (1) continued beyond 20 deg ("extrapolate", balancing.balance);
    # the simulation's cavitator clips at 20 deg. Linearise with the balance's policy, so that the trim
    # is an equilibrium of the linearised loads (identical to "clip" while |delta_z| < 20 deg).
    dynamics.cavitator.on_out_of_range = "extrapolate"
    cone_angle = math.radians(cone_angle_deg)
    state = level_state(sim.initial_depth, sim.initial_speed, bal.pitch)
    controls = Controls(delta_z=bal.delta_z, cone_angle=cone_angle)
    # the cavity of the balance itself (balancing.balance lays it the same way)
    cavity, pressure = dynamics.steady_cavity(state, controls, sim.initial_sigma, sim.spacing)
    loads = dynamics.loads(state, controls, cavity, pressure)
    c_y, direction = dynamics.cavity_lift_input(loads)
    return TrimPoint(cone_angle=cone_angle, dynamics=dynamics, delta_z=bal.delta_z, pitch=bal.pitch,
                     speed=sim.initial_speed, depth=sim.initial_depth, sigma=sim.initial_sigma,
                     spacing=sim.spacing, cavity_pressure=pressure,
                     lift_vector=c_y * np.asarray(direction, dtype=float), stabilizer=sim.stabilizer,
                     extrapolated=bal.extrapolated, planing_force=bal.planing_force, fin_force=bal.fin_force,
                     parameters=params)


def _balanced_simulation(cone_angle_deg: float, parameters: dict):
    """``Simulation.from_parameters(parameters)`` at ``cone_angle_deg`` [deg], initialised (at its balance
    with ``start_balanced``)."""
    from supercav_fmu.simulation import Simulation

    sim = Simulation.from_parameters(parameters)
    sim.set_inputs({"cone_angle": float(cone_angle_deg)})
    sim.initialize()
    return sim


def vehicle_breathing_case(trim: TrimPoint):
    """``cavity_breathing.BreathingCase`` of the vehicle's time loop started at the trim (``validation.breathing``).

    The vehicle ``Simulation`` initialised at the balance, as :func:`trim_point` builds it (its laid steady
    cavity and gas, the state the runs of :func:`perturbation_response` start from): closure age T, birth
    speed, free volume W, p_g, the leakage law's derivatives at the cavitator's sigma (the re-entrant jet's
    dQ/dp_inf included), the polytropic exponent. The gas is the time loop's start, which is not exactly at
    its supply/leakage equilibrium (docs/vehicle.md, "What the simulation shows": 0.5 % at 40 deg); the
    derivatives are taken there.
    """
    from .breathing import breathing_case

    return breathing_case(_trim_simulation(trim, "linear.vehicle_breathing_case"))


def vehicle_supply_excess(trim: TrimPoint) -> float:
    """Q_in - Q_out [m^3/s at cavity state] of the vehicle's time loop started at the trim
    (``validation.breathing.supply_excess``): the start's gas imbalance, a constant forcing ``dM/dt`` of the gas
    content of :func:`gas_balance_system` (0.53 % of Q_in at 40 deg; docs/linearisation.md section 8)."""
    from .breathing import supply_excess

    return supply_excess(_trim_simulation(trim, "linear.vehicle_supply_excess"))


def _trim_simulation(trim: TrimPoint, where: str):
    """The vehicle ``Simulation`` of ``trim`` initialised at its balance (:func:`_balanced_simulation` with
    ``trim.parameters``); ``where`` names the caller in the error for a trim not made by :func:`trim_point`."""
    if trim.parameters is None:
        raise ParameterError(f"{where}: trim.parameters is None (a trim not made by linear.trim_point); expected "
                             "the interface parameters of its Simulation")
    # the cone angle back in degrees, rounded off the radians round trip (30 deg would come back 29.999...)
    return _balanced_simulation(round(math.degrees(trim.cone_angle), 9), trim.parameters)


# ------------------------------------------------------------------------------------------------
# the nonlinear core around a trim
# ------------------------------------------------------------------------------------------------
@dataclass
class CoreJacobians:
    """Jacobians of the core at the trim (all deviations, SI/radians).

    ``dx/dt = A x + B u + E d``; cavitator signals ``w = C x + D u``; ``d`` = ``w`` delayed by tau.
    Rows/columns in the order of :data:`STATES`, :data:`INPUTS`, :data:`SIGNALS`.
    """

    A: np.ndarray
    B: np.ndarray
    E: np.ndarray
    C: np.ndarray
    D: np.ndarray
    F: np.ndarray | None = None  # dw/dd: zero (the cavitator does not see the cavity: no algebraic loop)
    #: B with the cavity frozen (before :func:`undelayed` folded signals into it); None: B itself
    B_cavity_frozen: np.ndarray | None = None
    #: d(dx/dt)/d(:data:`GAS_INPUTS`) (``gas = "balance"``, :meth:`TrimLinearisation.gas_jacobian`); None otherwise
    gas: np.ndarray | None = None
    #: The cavity gas the Jacobians were taken with (a key of :attr:`TrimLinearisation.GAS_MODELS`): ``analyse``
    #: refuses Jacobians of another gas than the one it is asked for
    gas_model: str = "frozen"


def undelayed(jac: CoreJacobians, signals) -> CoreJacobians:
    """The Jacobians with the cavitator signals ``signals`` acting without the transit delay.

    ``d_k = w_k`` instead of ``w_k`` delayed: ``A += E_k C_k``, ``B += E_k D_k``, ``E_k = 0`` (exact, since
    the signals do not depend on the delayed ones, ``F = 0``). Used for the quasi-steady axis deflection
    of eq. (9) (``cavity_axis_lift = 1``: the whole axis follows the current cavitator lift).
    """
    import dataclasses

    A, B, E = jac.A.copy(), jac.B.copy(), jac.E.copy()
    for k in signals:
        A += np.outer(E[:, k], jac.C[k])
        B += np.outer(E[:, k], jac.D[k])
        E[:, k] = 0.0
    frozen = jac.B if jac.B_cavity_frozen is None else jac.B_cavity_frozen
    return dataclasses.replace(jac, A=A, B=B, E=E, B_cavity_frozen=frozen)


def _add_transom_area(cavity: UnsteadyCavity, area: float, slope: float, transit_time: float) -> None:
    """Add the sections' response to the p_c history near the transom to a laid cavity (in place).

    Section j of age a_j gets ``dS_j = area + (a_j - tau) slope`` and ``d(dS/dt)_j = slope``: the
    first-order Taylor expansion about the transom's age tau of the area perturbation (area [m^2],
    slope d(dS)/da [m^2/s], :data:`GAS_INPUTS`), with the area rate (the Hermite slope of
    ``UnsteadyCavity.query``, ``dS/dt = V dS/dx`` in a laid cavity) carrying its age slope, so that the
    radius at the transom and the wall slope between the transom and the fins follow (derived here).
    Private access to the cavity's section array (validation code, not the model).
    """
    from supercav_fmu.cavity_unsteady import FIELD_NAMES

    block = cavity._sections[:, cavity._start:cavity._end]
    age = cavity.time - block[FIELD_NAMES.index("birth_time")]
    block[FIELD_NAMES.index("area")] += area + (age - transit_time) * slope
    block[FIELD_NAMES.index("area_rate")] += slope
    cavity._length = None


def _add_birth_sigma(cavity: UnsteadyCavity, pressure: float, rate: float, transit_time: float, water,
                     lift_per_section: bool) -> None:
    """Add the sections' birth sigma perturbed by the p_c of their birth to a laid cavity (in place).

    Section j of age a_j was born at ``dp_c(t - a_j) = pressure - (a_j - tau) rate`` (first-order Taylor
    about the transom's age tau; pressure = dp_c(t - tau) [Pa], rate its time derivative [Pa/s],
    :data:`GAS_INPUTS`), so its birth sigma changes by ``-dp_c(t - a_j) / q_j`` (q_j = rho V_j^2 / 2 of its
    birth speed), as ``UnsteadyCavity.advance`` computes it against the current p_c at birth. What that
    sigma sets in the layout at first order: the eq. (10) gravity offset, c_g = (1 + sigma) g / (3 V^2);
    with the per-section axis (``lift_per_section``, ``cavity_axis_lift = 0``) also eq. (9)'s c_0, c_1
    (with the quasi-steady axis those take the current sigma, :meth:`TrimLinearisation.delayed_cavity`).
    The offsets are linear in sigma (inside its clip, :func:`cavity_unsteady._offset_vectors`), so the
    increments are exact per unit sigma. The section's expansion is not affected (``advance`` ages it against
    the current p_c, the area inputs of :data:`GAS_INPUTS`). Private access to the cavity's section array
    (validation code, not the model).
    """
    from supercav_fmu import cavity_steady
    from supercav_fmu.cavity_unsteady import FIELD_NAMES, _offset_vectors

    field = FIELD_NAMES.index
    block = cavity._sections[:, cavity._start:cavity._end]
    age = cavity.time - block[field("birth_time")]
    speed = block[field("speed")]
    d_sigma = -(pressure - (age - transit_time) * rate) / water.dynamic_pressure(speed)
    block[field("sigma")] += d_sigma
    # a laid cavity (``initialize_steady``): every section has the newest one's diameter, speed and lift
    newest = block[:, -1]
    _, sqrt_cx0, _, gamma = cavity.cone_parameters(float(newest[field("cone_angle")]))
    args = (float(newest[field("base_diameter")]), gamma, sqrt_cx0)
    rest = (float(newest[field("speed")]), float(water.gravity), float(newest[field("lift_coefficient")]),
            tuple(float(newest[field(f"lift_{c}")]) for c in "xyz"))
    low, high = 0.25 * cavity_steady.SIGMA_MAX, 0.75 * cavity_steady.SIGMA_MAX  # inside the clip
    per_sigma = [(np.array(a) - np.array(b)) / (high - low)
                 for a, b in zip(_offset_vectors(*args, high, *rest), _offset_vectors(*args, low, *rest))]
    for vector, prefix in zip(per_sigma, ("offset0", "offset1", "offset2")):
        if prefix == "offset2" or lift_per_section:
            for k, c in enumerate("xyz"):
                block[field(f"{prefix}_{c}")] += vector[k] * d_sigma
    cavity._length = None


def equilibrium_cavity_pressure(trim, water, depth: float) -> float:
    """p_c [Pa] that holds the trim's sigma0 at ``depth`` [m]: the gas-in-equilibrium limit
    (``p_inf(depth) - sigma0 rho V^2 / 2``, the definition of sigma, at the trim's speed)."""
    return water.cavity_pressure_for_sigma(depth, trim.sigma, trim.speed)


class TrimLinearisation:
    """The nonlinear core of the linearisation at a trim point.

    ``evaluate(x, u, d)`` builds the rigid-body state of the deviations ``x`` (:data:`STATES`), lays
    the cavity of the delayed cavitator signals ``d`` (:data:`DELAYED`), calls the model's
    ``VehicleDynamics.loads`` and returns ``(dx/dt, w)`` with ``w`` the current cavitator signals.

    Parameters
    ----------
    trim : TrimPoint
    """

    #: Names of the core states (deviations from the trim) and the default central-difference steps.
    state_names = STATES
    default_steps = DEFAULT_STEPS

    #: Representations of the gas in the cavity (:meth:`cavity_pressure`): the two limits and the
    #: model's gas balance linearised (``"balance"``: :data:`GAS_INPUTS` as inputs of the core, closed by
    #: :func:`gas_balance_system`; the rig's and the vehicle's longitudinal plant, :func:`analyse` /
    #: :func:`rig_analyse`). The keys of :data:`RUN_PRESSURE_MODES`, in its order.
    GAS_MODELS = tuple(RUN_PRESSURE_MODES)

    def __init__(self, trim: TrimPoint, gas: str = "frozen"):
        if gas not in self.GAS_MODELS:
            raise ParameterError(f"linear.TrimLinearisation: gas = {gas!r} is not one of {list(self.GAS_MODELS)}")
        self.gas = gas
        self.trim = trim
        self.dynamics = trim.dynamics
        self._cavity = UnsteadyCavity()
        state = trim.state
        self._cavitator_trim = self.dynamics.cavitator_position(state)
        velocity = self.dynamics.cavitator_velocity(state)
        self._cavitator_speed = float(np.linalg.norm(velocity))
        self._path_trim = _path_angles(velocity)
        self.evaluations = 0
        #: current values of :data:`GAS_INPUTS` (``gas = "balance"``; set by :meth:`evaluate`)
        self._gas_inputs = np.zeros(len(GAS_INPUTS))

    # -- building blocks ---------------------------------------------------------------------
    def rigid_state(self, x) -> np.ndarray:
        """Rigid-body state (13,) of the deviations ``x`` (roll zero, speed V)."""
        trim = self.trim
        height, v_y, pitch, pitch_rate, lateral, v_z, yaw, yaw_rate = (float(value) for value in x)
        v_x = math.sqrt(trim.speed ** 2 - v_y ** 2 - v_z ** 2)
        q = quaternion_from_euler(yaw, trim.pitch + pitch, 0.0)
        rot = rotation_matrix(q)
        pitch_axis = _yaw_matrix(yaw) @ np.array([0.0, 0.0, 1.0])
        omega_e = yaw_rate * np.array([0.0, 1.0, 0.0]) + pitch_rate * pitch_axis
        return make_state((0.0, -trim.depth + height, lateral), (v_x, v_y, v_z), q, rot.T @ omega_e)

    def controls(self, u) -> Controls:
        """Controls of the input deviations ``u`` (:data:`INPUTS`) [rad]."""
        return Controls(delta_z=self.trim.delta_z + float(u[0]), delta_y=float(u[1]),
                        fin_deflection=float(u[2]), cone_angle=self.trim.cone_angle)

    def delayed_cavity(self, d, cavitator_x: float, cavitator_height: float | None = None) -> UnsteadyCavity:
        """The steady cavity of the straight path tangent to the cavitator's path tau ago.

        The section at the transom's station was born at the delayed cavitator position
        ``(x_n - s, y_n* + d_0, z_n* + d_3)`` moving along the delayed direction (path angle
        ``theta* + d_1``, course ``chi* + d_4``); the cavity is laid (eqs. 6-10) from the point
        ``s`` ahead of it along that direction, ``s`` the transit distance, each section at the sigma
        of its own birth depth on that line against one p_c (``initialize_steady(cavity_pressure=...)``:
        the exact cavity of straight inclined motion at that p_c, so that the wall slope at the transom
        carries the sigma gradient of the climbing or sinking path): the trim's with ``gas = "frozen"``
        (exact); with ``"equilibrium"`` (p_c holding sigma0 at the cavitator's depth at every instant)
        the p_c of the transom section's birth (an approximation, chosen by measurement). With the
        quasi-steady axis the eq. (9) offsets take the current sigma (sigma0 in equilibrium), with the
        delayed lift vector
        ``c_y e_lift + (0, d_2, d_5)`` for eq. (9). With the quasi-steady axis deflection (``cavity_axis_lift = 1``) the eq. (9) offsets
        take the sigma of the current cavitator height ``cavitator_height`` [m] (earth y; the trim's
        if None), as the time loop does (``UnsteadyCavity.initialize_steady(lift_sigma=...)``).
        """
        trim = self.trim
        theta = self._path_trim[0] + float(d[1])
        chi = self._path_trim[1] + float(d[4])
        direction = np.array([math.cos(theta) * math.cos(chi), math.sin(theta), -math.cos(theta) * math.sin(chi)])
        s = trim.transit_distance
        birth = np.array([cavitator_x - s * direction[0], self._cavitator_trim[1] + float(d[0]),
                          self._cavitator_trim[2] + float(d[3])])
        start = birth + s * direction
        water = self.dynamics.water
        height = self._cavitator_trim[1] if cavitator_height is None else float(cavitator_height)
        if self.gas == "frozen":
            pressure = trim.cavity_pressure
            current_sigma = self._sigma_at(-height, pressure)
        elif self.gas == "balance":
            # the frozen layout (each section at its birth depth's sigma against the trim's p_c) plus the
            # sections' response to the p_c history and their birth sigma against the p_c of their birth,
            # added below (:data:`GAS_INPUTS`); the eq. (9) offsets of the quasi-steady axis at the current
            # sigma, against the current p_c
            pressure = trim.cavity_pressure
            current_sigma = self._sigma_at(-height, pressure + float(self._gas_inputs[0]))
        else:
            # p_c(t) holds sigma0 at the cavitator's depth at every instant; the sections are laid against
            # the p_c of the transom section's birth (sigma0 there, each other section at its own birth
            # depth's sigma against it). Chosen by measurement against the time loop run with that p_c
            # (docs/linearisation.md section 6): better than the p_c of the current depth, of a depth a
            # third of the way to it, or one sigma for all sections
            pressure = equilibrium_cavity_pressure(trim, water, -birth[1])
            current_sigma = trim.sigma
        sigma = self._sigma_at(-birth[1], pressure)
        lift_sigma = current_sigma if getattr(self.dynamics, "cavity_axis_lift", "section") == "current" else None
        lift = trim.lift_vector + np.array([0.0, float(d[2]), float(d[5])])
        lift_coefficient = float(np.linalg.norm(lift))
        lift_direction = lift / lift_coefficient if lift_coefficient > 0.0 else (0.0, 1.0, 0.0)
        self._cavity.initialize_steady(0.0, start, direction, self._cavitator_speed,
                                       self.dynamics.cavitator.base_diameter, trim.cone_angle, sigma, water,
                                       trim.spacing, lift_coefficient=lift_coefficient,
                                       lift_direction=lift_direction, lift_sigma=lift_sigma,
                                       cavity_pressure=pressure)
        if self.gas == "balance" and np.any(self._gas_inputs[1:3] != 0.0):
            _add_transom_area(self._cavity, float(self._gas_inputs[1]), float(self._gas_inputs[2]),
                              trim.transit_time)
        if self.gas == "balance" and np.any(self._gas_inputs[3:5] != 0.0):
            _add_birth_sigma(self._cavity, float(self._gas_inputs[3]), float(self._gas_inputs[4]),
                             trim.transit_time, water, lift_sigma is None)
        return self._cavity

    def _sigma_at(self, depth: float, cavity_pressure: float) -> float:
        """sigma [1] at ``depth`` [m] against ``cavity_pressure`` [Pa] (cavitator speed)."""
        return float(self.dynamics.water.cavitation_number(depth, cavity_pressure, self._cavitator_speed))

    def evaluate(self, x, u, d, gas_inputs=None):
        """``(dx/dt (8,), w (6,))`` at deviations ``x``, ``u``, delayed signals ``d``.

        ``gas_inputs``: values of :data:`GAS_INPUTS` (``gas = "balance"`` only; default zero).
        Every call evaluates the model's nonlinear loads once (``VehicleDynamics.loads``).
        """
        if gas_inputs is not None and self.gas != "balance":
            raise ParameterError(f"linear.TrimLinearisation.evaluate: gas_inputs need gas = 'balance' (gas = {self.gas!r})")
        self._gas_inputs = np.zeros(len(GAS_INPUTS)) if gas_inputs is None else np.asarray(gas_inputs, dtype=float)
        dynamics = self.dynamics
        state = self.rigid_state(x)
        controls = self.controls(u)
        cavitator = dynamics.cavitator_position(state)
        cavity = self.delayed_cavity(d, float(cavitator[0]), float(cavitator[1]))
        loads = dynamics.loads(state, controls, cavity, self.cavity_pressure(state))
        self.evaluations += 1
        return self.state_derivative(x, state, loads), self.signals(state, loads)

    def cavity_pressure(self, state) -> float:
        """p_c [Pa] of the loads.

        ``gas = "frozen"`` (default): the trim's p_c (the gas balance slow against the motion; each
        section expands at the sigma of its birth depth). ``gas = "equilibrium"``: the gas balance
        in equilibrium at every instant, sigma held at the trim's sigma0 at the cavitator's current
        depth (the fast-gas limit; the steady trim curve of :class:`RigMomentCurve` is this limit).
        ``gas = "balance"``: the trim's p_c plus the perturbation of :data:`GAS_INPUTS` (the state of
        :func:`gas_balance_system`).
        """
        if self.gas == "frozen":
            return self.trim.cavity_pressure
        if self.gas == "balance":
            return self.trim.cavity_pressure + float(self._gas_inputs[0])
        return equilibrium_cavity_pressure(self.trim, self.dynamics.water,
                                           -float(self.dynamics.cavitator_position(state)[1]))

    def state_derivative(self, x, state, loads) -> np.ndarray:
        """dx/dt of the core states (:attr:`state_names`) from the rigid-body state and its loads."""
        rate = self.dynamics.rigid_body.derivative(state, loads.force_earth, loads.moment_body)
        rot = rotation_matrix(state[6:10])
        angular_acceleration_e = rot @ rate[10:13]
        pitch_axis = _yaw_matrix(float(x[6])) @ np.array([0.0, 0.0, 1.0])
        return np.array([
            state[4], rate[4], float(x[3]), float(angular_acceleration_e @ pitch_axis),
            state[5], rate[5], float(x[7]), float(angular_acceleration_e[1]),
        ])

    def signals(self, state, loads) -> np.ndarray:
        """Current cavitator signals (:data:`SIGNALS`) as deviations from the trim."""
        position = self.dynamics.cavitator_position(state)
        theta, chi = _path_angles(self.dynamics.cavitator_velocity(state))
        lift = loads.cavitator_lift_coefficient * loads.cavitator_lift_direction_earth
        return np.array([position[1] - self._cavitator_trim[1], theta - self._path_trim[0],
                         lift[1] - self.trim.lift_vector[1], position[2] - self._cavitator_trim[2],
                         chi - self._path_trim[1], lift[2] - self.trim.lift_vector[2]])

    # -- Jacobians -----------------------------------------------------------------------------
    def jacobians(self, steps: dict | None = None, raw: bool = False) -> CoreJacobians:
        """Central-difference Jacobians of the core at the trim (2 x 17 load evaluations).

        With the quasi-steady axis deflection (``cavity_axis_lift = 1``) the cavitator-lift signals are
        folded into A and B (:func:`undelayed`) unless ``raw``: ``raw=True`` gives the Jacobians of
        :meth:`nonlinear_core` itself (every signal through its delay), for the tests.
        """
        steps = steps or self.default_steps
        n_x, n_u = len(self.state_names), len(INPUTS)
        columns = []
        for block in ("states", "inputs", "delayed"):
            for i, step in enumerate(steps[block]):
                plus, minus = self._point(), self._point()
                plus[block][i] += step
                minus[block][i] -= step
                f_plus, w_plus = self.evaluate(plus["states"], plus["inputs"], plus["delayed"])
                f_minus, w_minus = self.evaluate(minus["states"], minus["inputs"], minus["delayed"])
                columns.append(((f_plus - f_minus) / (2 * step), (w_plus - w_minus) / (2 * step)))
        f_cols = np.array([c[0] for c in columns]).T
        w_cols = np.array([c[1] for c in columns]).T
        jac = CoreJacobians(A=f_cols[:, :n_x], B=f_cols[:, n_x:n_x + n_u], E=f_cols[:, n_x + n_u:],
                            C=w_cols[:, :n_x], D=w_cols[:, n_x:n_x + n_u], F=w_cols[:, n_x + n_u:],
                            gas_model=self.gas)
        if not raw and getattr(self.trim.dynamics, "cavity_axis_lift", "section") == "current":
            jac = undelayed(jac, LIFT_SIGNALS)
        return jac

    def _point(self):
        return {"states": np.zeros(len(self.state_names)), "inputs": np.zeros(len(INPUTS)),
                "delayed": np.zeros(len(SIGNALS))}

    def gas_jacobian(self, jac: CoreJacobians, steps=GAS_STEPS) -> np.ndarray:
        """d(dx/dt)/d(gas input) (states x :data:`GAS_INPUTS`) by central differences (``gas = "balance"``).

        With the quasi-steady axis (``cavity_axis_lift = 1``) the cavitator-lift signals act undelayed
        (:func:`undelayed`), so their change with p_c (the cavitator's c_y at the current sigma) is folded
        in: ``+ E_lift dw_lift/dg`` (``jac`` must be the raw Jacobians for that, ``jacobians(raw=True)``).
        """
        if self.gas != "balance":
            raise ParameterError(f"linear.TrimLinearisation.gas_jacobian: gas = {self.gas!r}, expected 'balance'")
        point = self._point()
        columns = []
        for i, step in enumerate(steps):
            plus, minus = np.zeros(len(GAS_INPUTS)), np.zeros(len(GAS_INPUTS))
            plus[i], minus[i] = step, -step
            f_plus, w_plus = self.evaluate(point["states"], point["inputs"], point["delayed"], plus)
            f_minus, w_minus = self.evaluate(point["states"], point["inputs"], point["delayed"], minus)
            column = (f_plus - f_minus) / (2 * step)
            if getattr(self.trim.dynamics, "cavity_axis_lift", "section") == "current":
                dw = (w_plus - w_minus) / (2 * step)
                for k in LIFT_SIGNALS:
                    column = column + jac.E[:, k] * dw[k]
            columns.append(column)
        self._gas_inputs = np.zeros(len(GAS_INPUTS))
        return np.array(columns).T

    def nonlinear_core(self):
        """The core as ``ct.nlsys``: inputs :data:`INPUTS` + :data:`DELAYED`, outputs states + :data:`SIGNALS`.

        The equilibrium is the origin (all deviations zero).
        """
        import control as ct

        n_u = len(INPUTS)
        cache = {}

        def evaluate(x, u):
            key = (tuple(np.asarray(x, dtype=float)), tuple(np.asarray(u, dtype=float)))
            if key not in cache:
                cache.clear()
                cache[key] = self.evaluate(x, u[:n_u], u[n_u:])
            return cache[key]

        def update(t, x, u, params):
            return evaluate(x, u)[0]

        def output(t, x, u, params):
            return np.concatenate([x, evaluate(x, u)[1]])

        return ct.nlsys(update, output, states=list(self.state_names), inputs=list(INPUTS + DELAYED),
                        outputs=list(self.state_names + SIGNALS), name="supercav_core")


def core_jacobians(core: TrimLinearisation) -> CoreJacobians:
    """The core's Jacobians (:meth:`TrimLinearisation.jacobians`), with ``gas = "balance"`` also those of
    :data:`GAS_INPUTS` (:meth:`TrimLinearisation.gas_jacobian` of the raw Jacobians) in ``gas``."""
    import dataclasses

    jac = core.jacobians()
    if core.gas != "balance":
        return jac
    return dataclasses.replace(jac, gas=core.gas_jacobian(core.jacobians(raw=True)))


def _yaw_matrix(yaw: float) -> np.ndarray:
    """R_y(phi): rotation about y_E (docs/architecture.md)."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _path_angles(velocity):
    """(path angle theta, course angle chi) [rad] of an earth-frame velocity; chi > 0 to port."""
    v_x, v_y, v_z = (float(v) for v in velocity)
    return math.atan2(v_y, math.hypot(v_x, v_z)), math.atan2(-v_z, v_x)


# ------------------------------------------------------------------------------------------------
# python-control systems
# ------------------------------------------------------------------------------------------------
def delay_system(transit_time: float, order: int, signal: str):
    """Pade approximation (``ct.pade``) of ``exp(-tau s)`` from ``signal`` to ``signal_delayed``.

    Realised in normalised time: the approximant of ``exp(-s')`` (``ct.pade(1, n)``, ``ct.tf2ss``) with
    ``s' = tau s``, i.e. its A and B divided by tau. The same transfer function as ``ct.tf2ss`` of
    ``ct.pade(tau, n)``, whose companion matrix carries tau^n in its coefficients (condition number
    1e14 at order 6 and tau = 42 ms, 8e5 here) and whose interconnected loop's frequency response was
    wrong from order 8 (docs/linearisation.md, "The cavity memory").

    Parameters
    ----------
    transit_time : float
        tau [s], > 0.
    order : int
        Pade order n [1], within :data:`PADE_ORDERS`.
    signal : str
        Name of the input; the output is ``signal + "_delayed"``.
    """
    import control as ct

    check_range("transit_time", transit_time, 0.0, math.inf, "linear.delay_system", "s", low_inclusive=False)
    check_range("order", order, *PADE_ORDERS, "linear.delay_system", "")
    numerator, denominator = ct.pade(1.0, int(order))
    unit = ct.tf2ss(ct.tf(numerator, denominator))
    return ct.ss(np.asarray(unit.A) / transit_time, np.asarray(unit.B) / transit_time, unit.C, unit.D,
                 inputs=[signal], outputs=[f"{signal}_delayed"], name=f"delay_{signal}")


def _subsystem(jac: CoreJacobians, trim: TrimPoint, order: int, part: dict, name: str,
               extra_inputs: np.ndarray | None = None, extra_input_names=(), extra_systems=()):
    """Core block (states, inputs, delayed signals of ``part``) closed through the Pade delays.

    ``extra_inputs`` (columns of the core's state derivative, rows as ``jac.A``), named
    ``extra_input_names``, are further core inputs, closed by the ``extra_systems`` joined in the same
    interconnection (the gas balance of the rig: :data:`GAS_INPUTS`, :func:`gas_balance_system`).
    """
    import control as ct

    s, i, g = list(part["states"]), list(part["inputs"]), list(part["signals"])
    state_names = [part.get("state_names", STATES)[k] for k in s]
    input_names = [INPUTS[k] for k in i]
    signal_names = [SIGNALS[k] for k in g]
    extra = np.zeros((len(s), 0)) if extra_inputs is None else np.asarray(extra_inputs)[s, :]
    A = jac.A[np.ix_(s, s)]
    B = np.hstack([jac.B[np.ix_(s, i)], jac.E[np.ix_(s, g)], extra])
    C = np.vstack([np.eye(len(s)), jac.C[np.ix_(g, s)]])
    D = np.vstack([np.zeros((len(s), B.shape[1])),
                   np.hstack([jac.D[np.ix_(g, i)], np.zeros((len(g), len(g) + extra.shape[1]))])])
    core = ct.ss(A, B, C, D, states=state_names,
                 inputs=input_names + [f"{n}_delayed" for n in signal_names] + list(extra_input_names),
                 outputs=state_names + signal_names, name=f"{name}_core")
    delays = [delay_system(trim.transit_time, order, n) for n in signal_names]
    return ct.interconnect([core, *delays, *extra_systems], inputs=input_names, outputs=state_names, name=name)


def _gas_closed_subsystem(jac: CoreJacobians, trim: TrimPoint, order: int, part: dict, name: str, gas_case,
                          cell_order: int | None = None, cell_phase: float | None = None):
    """:func:`_subsystem` of ``part``; with ``jac.gas`` (``gas = "balance"``) its :data:`GAS_INPUTS` closed
    through :func:`gas_balance_system` of ``gas_case`` (a ``cavity_breathing.BreathingCase``; required then)."""
    if jac.gas is None:
        return _subsystem(jac, trim, order, part, name)
    if gas_case is None:
        raise ParameterError(f"linear._gas_closed_subsystem: gas_case is None for the gas balance of {name!r}; "
                             "expected a cavity_breathing.BreathingCase")
    gas = gas_balance_system(trim, gas_case, cell_order, cell_phase)
    return _subsystem(jac, trim, order, part, name, jac.gas, GAS_INPUTS, (gas,))


def longitudinal_system(trim: TrimPoint, order: int = DEFAULT_PADE_ORDER, jacobians: CoreJacobians | None = None,
                        gas_case=None):
    """Longitudinal plant delta_z -> (height, vertical_velocity, pitch, pitch_rate), ``ct.StateSpace``.

    With ``jacobians.gas`` (``gas = "balance"``) the core's :data:`GAS_INPUTS` are closed through
    :func:`gas_balance_system` of ``gas_case`` (default :func:`vehicle_breathing_case` of the trim).
    """
    jac = jacobians or TrimLinearisation(trim).jacobians()
    if jac.gas is not None and gas_case is None:
        gas_case = vehicle_breathing_case(trim)
    return _gas_closed_subsystem(jac, trim, order, LONGITUDINAL, "longitudinal", gas_case)


def lateral_system(trim: TrimPoint, order: int = DEFAULT_PADE_ORDER, jacobians: CoreJacobians | None = None):
    """Lateral plant (delta_y, fin_deflection) -> (lateral_offset, lateral_velocity, yaw, yaw_rate)."""
    jac = jacobians or TrimLinearisation(trim).jacobians()
    return _subsystem(jac, trim, order, LATERAL, "lateral")


def stabilizer_gain(trim: TrimPoint) -> np.ndarray:
    """Row K (1, 4) with ``delta_z - delta_z* = K (y, v_y, psi - psi*, dpsi/dt)`` of law (16)/(17).

    Central differences of ``DepthStabilizer.command`` (the model's units and signs; the law is
    linear, so the differences are exact up to round-off).
    """
    law, trim_pitch, speed = trim.stabilizer, trim.pitch, trim.speed
    steps = (1e-3, 1.0, 1e-4, 1e-4)
    gain = np.zeros((1, 4))
    for k, step in enumerate(steps):
        plus, minus = np.zeros(4), np.zeros(4)
        plus[k], minus[k] = step, -step
        c_plus = law.command(plus[0], trim_pitch + plus[2], plus[3], speed)
        c_minus = law.command(minus[0], trim_pitch + minus[2], minus[3], speed)
        gain[0, k] = (c_plus - c_minus) / (2 * step)
    return gain


def loop_transfer(plant, gain):
    """Loop broken at delta_z: ``L = -K G`` (so that the closed loop is ``feedback(L)`` with -1)."""
    import control as ct

    controller = ct.ss([], [], [], -np.asarray(gain), inputs=list(plant.output_labels), outputs=["delta_z_return"])
    return ct.series(plant, controller)


def closed_loop(plant, gain):
    """Plant with ``delta_z = K x`` (law 16/17), input: an additive delta_z disturbance."""
    import control as ct

    return ct.feedback(plant, ct.ss([], [], [], np.asarray(gain)), sign=+1)


# ------------------------------------------------------------------------------------------------
# analysis of one trim point
# ------------------------------------------------------------------------------------------------
@dataclass
class TrimAnalysis:
    """Linearised results at one trim point (SI/radians; ``validation.margins_cli.margins_main`` prints degrees)."""

    trim: TrimPoint
    jacobians: CoreJacobians
    order: int
    longitudinal: object
    lateral: object
    gain: np.ndarray
    open_loop_poles: np.ndarray
    closed_loop_poles: np.ndarray
    lateral_poles: np.ndarray
    loop: object
    gain_margin: float
    phase_margin: float  # [deg], as ct.stability_margins returns it
    gain_crossover: float  # [rad/s] (where |L| = 1, the phase-margin frequency; nan: no such crossover)
    phase_crossover: float  # [rad/s] (where arg L = -180 deg, the gain-margin frequency; nan: none)
    moment_effectiveness: float  # dM_z/d(delta_z) at the trim [N m/rad]
    force_effectiveness: float  # dF_y/d(delta_z) at the trim [N/rad]
    depth_loop: object = None  # L = -K G of the depth-mode plant (depth_mode_plant)
    depth_closed_loop_poles: np.ndarray = None  # [1/s]
    depth_gain_margin: float = math.nan  # [1]
    depth_phase_margin: float = math.nan  # [deg]
    depth_gain_crossover: float = math.nan  # [rad/s] (nan: |L| never 1)
    depth_phase_crossover: float = math.nan  # [rad/s] (nan: arg L never -180 deg)
    depth_stable_gains: tuple = (math.nan, math.nan)  # factors of K that keep the depth loop stable [1]
    gas: str = "frozen"  # "frozen", "equilibrium" or "balance" (TrimLinearisation.GAS_MODELS)
    gas_case: object = None  # cavity_breathing.BreathingCase of the gas balance (gas = "balance")

    @cached_property
    def open_loop_roots(self) -> np.ndarray:
        """Open-loop Pade poles confirmed as roots with the exact delay, the roots themselves (:func:`delay_roots`) [1/s]."""
        return delay_roots(self, self.open_loop_poles, closed=False)

    @cached_property
    def closed_loop_roots(self) -> np.ndarray:
        """Closed-loop (law 16/17) Pade poles confirmed as roots with the exact delay (:func:`delay_roots`) [1/s]."""
        return delay_roots(self, self.closed_loop_poles, closed=True)

    @cached_property
    def open_loop_root_count(self):
        """Open-loop exact-delay roots with Re > 0 by the argument principle (:func:`vehicle_root_count`,
        a :class:`root_count.WindingCount`): the independent check of :attr:`open_loop_roots`."""
        return vehicle_root_count(self, closed=False)

    @cached_property
    def delay_margins(self) -> "LoopDelayMargins":
        """Every gain crossover of the exact-delay full loop with its phase and delay margins
        (:func:`loop_delay_margins`), computed once per analysis (the report's table and Bode captions, ``supercav
        margins`` and its export read it)."""
        return loop_delay_margins(self)

    @cached_property
    def closed_loop_root_count(self):
        """Closed-loop (law 16/17) exact-delay roots with Re > 0 by the argument principle (:func:`vehicle_root_count`)."""
        return vehicle_root_count(self, closed=True)

    def root_count_mismatch(self, closed: bool) -> str:
        """'' when the argument principle counts as many roots with Re > 0 as the confirmed modes have,
        else what differs (:func:`root_count_mismatch`)."""
        if closed:
            return root_count_mismatch(self.closed_loop_root_count, self.closed_loop_roots)
        return root_count_mismatch(self.open_loop_root_count, self.open_loop_roots)

    @property
    def open_loop_unstable(self) -> bool:
        """An open-loop mode (:attr:`open_loop_roots`) with Re > 0."""
        return bool(_max_real(self.open_loop_roots) > 0.0)

    @property
    def open_loop_depth_poles(self) -> np.ndarray:
        """Open-loop poles with |s| < :data:`DEPTH_MODE_LIMIT` (the depth modes of section 7)."""
        return depth_poles(self.open_loop_poles)

    @property
    def closed_loop_depth_poles(self) -> np.ndarray:
        """Closed-loop poles with |s| < :data:`DEPTH_MODE_LIMIT`."""
        return depth_poles(self.closed_loop_poles)

    @property
    def closed_loop_stable(self) -> bool:
        """Every closed-loop mode (:attr:`closed_loop_roots`, the Pade poles confirmed with the exact delay,
        whatever their |s| tau; before 2026-12-12 the poles with |s| tau <= order) with Re < 0."""
        return bool(_max_real(self.closed_loop_roots) < 0.0)


def depth_mode_plant(plant, limit: float = DEPTH_MODE_LIMIT):
    """The plant reduced to its depth modes (|s| < ``limit``), the fast modes residualised.

    The slow invariant subspace is spanned by the real and imaginary parts of the slow eigenvectors
    (orthonormal basis Q, ``A Q = Q A_s``); the slow subsystem is ``(Q^T A Q, Q^T P_s B, C Q)`` with
    P_s the spectral projector on the slow modes. The fast subsystem is replaced by its static gain
    (singular-perturbation residualisation): ``D_s = G(0) - G_slow(0)``, G(0) = ``ct.dcgain`` of the
    whole plant (the Pade blocks have unit DC gain). This is the classical depth-stability picture
    with the planing-delay dynamics taken as instantaneous; the tests show that its closed-loop poles
    are within 10 % of the full model's depth modes.
    """
    import control as ct

    a, b, c, d = (np.asarray(m, dtype=float) for m in (plant.A, plant.B, plant.C, plant.D))
    basis, projector = _slow_subspace(a, limit, "linear.depth_mode_plant")
    a_slow = basis.T @ a @ basis
    b_slow = basis.T @ projector @ b
    c_slow = c @ basis
    dc_slow = d - c_slow @ np.linalg.solve(a_slow, b_slow)
    dc_total = np.asarray(ct.dcgain(plant), dtype=float).reshape(c.shape[0], b.shape[1])
    return ct.ss(a_slow, b_slow, c_slow, d + dc_total - dc_slow, inputs=list(plant.input_labels),
                 outputs=list(plant.output_labels), name=f"{plant.name}_depth_modes")


def _slow_subspace(a: np.ndarray, limit: float, where: str):
    """``(Q, P_s)``: an orthonormal basis of the invariant subspace of the eigenvalues of ``a`` with |s| <
    ``limit`` [rad/s] (real and imaginary parts of their eigenvectors, ``a Q = Q (Q^T a Q)``) and the spectral
    projector on it (real). ``where`` names the caller in the errors."""
    eigenvalues, vectors = np.linalg.eig(a)
    slow = np.abs(eigenvalues) < limit
    k, n = int(np.sum(slow)), a.shape[0]
    if k == 0 or k == n:
        raise ParameterError(f"{where}: limit = {limit!r} rad/s leaves {k} of {n} modes slow; "
                             f"expected some slow and some fast")
    left = np.linalg.inv(vectors)
    projector = np.real(vectors[:, slow] @ left[slow, :])
    spanning = np.hstack([vectors[:, slow].real, vectors[:, slow].imag])
    singular_vectors, singular_values, _ = np.linalg.svd(spanning, full_matrices=False)
    rank = int(np.sum(singular_values > 1e-9 * singular_values[0]))
    if rank != k:
        raise ParameterError(f"{where}: the slow subspace has rank {rank}, expected {k}")
    return singular_vectors[:, :rank], projector


#: |s| [1/s] below which a root counts as s = 0 (the neutral depth with sigma held: measured within 1e-3 of 0,
#: docs/linearisation.md section 8; the slowest physical root, the gas relaxation, is 0.11-0.18 1/s).
ZERO_ROOT_TOLERANCE = 1.0e-2


def depth_mode_initial_response(plant, x0, times, limit: float = DEPTH_MODE_LIMIT, forcing=None) -> np.ndarray:
    """The depth modes' share of the response of ``plant`` from ``x0``: outputs (rows) at ``times`` [s].

    ``x0`` (and ``forcing``, a constant addition to dx/dt, the plant's state units per second; default none)
    projected on the invariant subspace of the modes with |s| < ``limit`` [rad/s] (spectral projector,
    :func:`_slow_subspace`) and propagated there exactly (matrix exponential): ``C Q (exp(A_s t) z0 +
    A_s^-1 (exp(A_s t) - I) f)``, ``z0 = Q^T P_s x0``, ``f = Q^T P_s forcing``. This is what the linear model
    says of the slow depth motion alone, without its fast planing modes (which the nonlinear model's contact
    keeps bounded, docs/linearisation.md section 8). ``times`` >= 0; the slow modes must not include s = 0
    when ``forcing`` is given.
    """
    from scipy.linalg import expm

    a, c = np.asarray(plant.A, dtype=float), np.asarray(plant.C, dtype=float)
    times = np.asarray(times, dtype=float)
    if times.ndim != 1 or np.any(times < 0.0) or not np.all(np.isfinite(times)):
        raise ParameterError("linear.depth_mode_initial_response: times must be a 1-D array of finite values >= 0 s")
    basis, projector = _slow_subspace(a, limit, "linear.depth_mode_initial_response")
    a_slow, start = basis.T @ a @ basis, basis.T @ projector @ np.asarray(x0, dtype=float)
    if forcing is not None:
        smallest = float(np.min(np.abs(np.linalg.eigvals(a_slow))))
        if smallest < ZERO_ROOT_TOLERANCE:
            raise ParameterError(f"linear.depth_mode_initial_response: a slow mode at |s| = {smallest:.3g} 1/s "
                                 f"(< {ZERO_ROOT_TOLERANCE:g}, i.e. s = 0: e.g. sigma held, where the depth is "
                                 "neutral) has no steady answer to a constant forcing; give forcing=None")
    source = np.zeros_like(start) if forcing is None else basis.T @ projector @ np.asarray(forcing, dtype=float)
    steady = np.linalg.solve(a_slow, source) if forcing is not None else source
    return np.array([c @ basis @ (expm(a_slow * t) @ (start + steady) - steady) for t in times]).T


def nearest_stable_run(factors, flags) -> tuple[int, int] | None:
    """(first, last) index of the run of stable ``flags`` over the increasing ``factors`` nearest to a = 1 in log a
    (the one containing it if any); None when no factor is stable."""
    stable = np.flatnonzero(np.asarray(flags, dtype=bool))
    if not stable.size:
        return None
    logs = np.abs(np.log(np.asarray(factors, dtype=float)))
    low = high = int(stable[np.argmin(logs[stable])])
    while low > 0 and flags[low - 1]:
        low -= 1
    while high < len(factors) - 1 and flags[high + 1]:
        high += 1
    return low, high


def stable_gain_range(plant, gain, factors=None, nearest: bool = False):
    """Range of loop-gain factors ``a`` for which ``delta_z = a K x`` is stable (scan of the poles).

    Parameters
    ----------
    plant : ct.StateSpace
        Without direct feedthrough from delta_z to the measured states, or with (handled).
    gain : ndarray (1, 4)
        K of :func:`stabilizer_gain`.
    factors : array_like, optional
        Factors scanned [1] (default 1e-4 ... 1e3, 1401 points, logarithmic).
    nearest : bool
        When the nominal loop is unstable: the stable interval of the scan nearest to a = 1 instead of nan, nan
        (``supercav margins``; the review of 2026-12-13: "nan ... nan" read as "no factor stabilises it").

    Returns
    -------
    (low, high) : float, float
        The smallest and largest scanned factor of the stable interval that contains 1; nan, nan
        when the nominal loop (a = 1) is unstable (unless ``nearest``) or no factor is stable. An independent check
        of the gain margins of ``ct.stability_margins`` (lower and upper).
    """
    factors = np.logspace(-4, 3, 1401) if factors is None else np.asarray(factors, dtype=float)
    a, b, c, d = (np.asarray(m, dtype=float) for m in (plant.A, plant.B, plant.C, plant.D))
    gain = np.asarray(gain, dtype=float)

    def stable(factor):
        k = factor * gain
        feedback = np.linalg.solve(np.eye(k.shape[0]) - k @ d, k @ c)
        return bool(np.max(np.linalg.eigvals(a + b @ feedback).real) < 0.0)

    if not (stable(1.0) or nearest):
        return math.nan, math.nan
    flags = np.array([stable(f) for f in factors])
    run = nearest_stable_run(factors, flags)
    if run is None:
        return math.nan, math.nan
    low, high = run
    return float(factors[low]), (math.inf if high == len(factors) - 1 else float(factors[high]))


def depth_poles(poles, limit: float = DEPTH_MODE_LIMIT) -> np.ndarray:
    """The poles with |s| < ``limit`` [rad/s] (the slow depth modes; :data:`DEPTH_MODE_LIMIT`)."""
    poles = np.asarray(poles)
    return poles[np.abs(poles) < limit]


def _longitudinal_plant(trim: TrimPoint, order: int, jacobians: CoreJacobians | None, gas: str):
    """(Jacobians, longitudinal plant, breathing case or None) of :func:`analyse` and :func:`depth_modes`:
    ``jacobians`` checked against ``gas`` (or taken), the plant closed through the gas balance of the vehicle's
    breathing case when ``gas = "balance"``."""
    jac = jacobians or core_jacobians(TrimLinearisation(trim, gas=gas))
    if jac.gas_model != gas:
        raise ParameterError(f"linear.analyse: gas = {gas!r} with jacobians taken with gas = {jac.gas_model!r}; "
                             "give the Jacobians of the same gas (core_jacobians(TrimLinearisation(trim, gas=...)))")
    if (gas == "balance") != (jac.gas is not None):
        raise ParameterError(f"linear.analyse: gas = {gas!r} with jacobians.gas "
                             f"{'None' if jac.gas is None else 'set'}; expected jacobians.gas set exactly for "
                             "'balance'")
    case = vehicle_breathing_case(trim) if gas == "balance" else None
    return jac, longitudinal_system(trim, order, jac, gas_case=case), case


#: Factor on the Jacobian steps (:data:`DEFAULT_STEPS`) with which a slow open-loop depth mode's sign is confirmed
#: (:func:`refined_depth_poles`): a growth rate of 1e-3 1/s is a small difference of large terms, so its sign is
#: only a result if smaller steps give it too (an audit of 2026-12-13; four times the steps halve it at 90 deg).
REFINED_STEP_FACTOR = 0.25


def refined_depth_poles(trim: TrimPoint, factor: float = REFINED_STEP_FACTOR,
                        order: int = DEFAULT_PADE_ORDER) -> np.ndarray:
    """The open-loop depth poles (p_c frozen) of ``trim`` with the Jacobian steps times ``factor``.

    Parameters
    ----------
    trim : TrimPoint
    factor : float
        Multiplies every step of :data:`DEFAULT_STEPS` [1].
    order : int
        Pade order of the transit delay.

    Returns
    -------
    numpy.ndarray
        The poles with |s| < :data:`DEPTH_MODE_LIMIT` [1/s], sorted, as ``analyse(trim).open_loop_depth_poles``.
    """
    import control as ct

    if not (math.isfinite(factor) and factor > 0.0):
        raise ParameterError(f"linear.refined_depth_poles: factor = {factor!r}, expected a finite number > 0")
    steps = {block: tuple(factor * step for step in values) for block, values in DEFAULT_STEPS.items()}
    _, plant, _ = _longitudinal_plant(trim, order, TrimLinearisation(trim).jacobians(steps=steps), "frozen")
    return depth_poles(np.sort_complex(ct.poles(plant)))


def depth_modes(trim: TrimPoint, order: int = DEFAULT_PADE_ORDER, gas: str = "frozen") -> tuple[np.ndarray, np.ndarray]:
    """The depth modes of :func:`analyse` alone, without its margins and root counts (which cost most of its
    time with the gas balance's 71 states).

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        The open-loop and the closed-loop (law (16)/(17) of ``trim.stabilizer``) longitudinal Pade poles with
        |s| < :data:`DEPTH_MODE_LIMIT` [1/s], sorted: ``analyse(trim, order, gas=gas)``'s
        ``open_loop_depth_poles`` and ``closed_loop_depth_poles``.
    """
    import control as ct

    _, plant, _ = _longitudinal_plant(trim, order, None, gas)
    closed = closed_loop(plant, stabilizer_gain(trim))
    return (depth_poles(np.sort_complex(ct.poles(plant))), depth_poles(np.sort_complex(ct.poles(closed))))


def analyse(trim: TrimPoint, order: int = DEFAULT_PADE_ORDER, jacobians: CoreJacobians | None = None,
            gas: str = "frozen") -> TrimAnalysis:
    """Open- and closed-loop poles, margins and control effectiveness at ``trim``.

    ``gas``: the cavity gas of the linearisation (:meth:`TrimLinearisation.cavity_pressure`; default p_c
    frozen); ``"balance"`` closes the longitudinal plant through the model's gas balance linearised
    (:func:`gas_balance_system` of :func:`vehicle_breathing_case`; ``jacobians``, when given, must then carry
    ``gas``, :func:`core_jacobians`). The lateral plant is the same (the gas does not act on it at the
    symmetric trim).
    """
    import control as ct

    jac, plant, case = _longitudinal_plant(trim, order, jacobians, gas)
    lateral = lateral_system(trim, order, jac)
    gain = stabilizer_gain(trim)
    loop = loop_transfer(plant, gain)
    gm, pm, wpc, wgc = loop_margins(loop)
    mass, inertia = trim.dynamics.vehicle.mass, trim.dynamics.inertia[2, 2]
    frozen_b = jac.B if jac.B_cavity_frozen is None else jac.B_cavity_frozen  # effectiveness: cavity frozen
    depth_plant = depth_mode_plant(plant)
    depth_loop = loop_transfer(depth_plant, gain)
    dgm, dpm, dwpc, dwgc = loop_margins(depth_loop)
    return TrimAnalysis(
        trim=trim, jacobians=jac, order=order, longitudinal=plant, lateral=lateral, gain=gain,
        open_loop_poles=np.sort_complex(ct.poles(plant)), closed_loop_poles=np.sort_complex(ct.poles(closed_loop(plant, gain))),
        lateral_poles=np.sort_complex(ct.poles(lateral)), loop=loop, gain_margin=float(gm), phase_margin=float(pm),
        gain_crossover=wgc, phase_crossover=wpc,
        moment_effectiveness=float(frozen_b[3, 0] * inertia), force_effectiveness=float(frozen_b[1, 0] * mass),
        depth_loop=depth_loop, depth_closed_loop_poles=np.sort_complex(ct.poles(closed_loop(depth_plant, gain))),
        depth_gain_margin=dgm, depth_phase_margin=dpm, depth_gain_crossover=dwgc, depth_phase_crossover=dwpc,
        depth_stable_gains=stable_gain_range(depth_plant, gain), gas=gas, gas_case=case)


#: Frequency grid of the fallback margin computation [rad/s] (covers the delay-planing modes, 10-500 rad/s).
MARGIN_FREQUENCIES = np.logspace(-3, 4, 20001)


def loop_margins(loop):
    """``(gain margin [1], phase margin [deg], phase crossover [rad/s], gain crossover [rad/s])``.

    ``ct.stability_margins`` (its polynomial method), which returns ``gm, pm, sm, wpc, wgc, wms``:
    the gain margin is read at the phase crossover ``wpc`` (arg L = -180 deg), the phase margin at the
    gain crossover ``wgc`` (|L| = 1). A margin without its crossover is infinite and its frequency nan
    (no gain crossover: |L| > 1 or < 1 at every frequency; no phase crossover). When the polynomial
    method fails numerically (a nan margin, or a nan frequency beside a finite margin: high Pade
    orders make the polynomial ill-conditioned) the margins of the frequency response on
    :data:`MARGIN_FREQUENCIES` (``ct.frd``).
    """
    def consistent(margins):
        gm, pm, _, wpc, wgc, _ = margins
        return (not (np.isnan(gm) or np.isnan(pm))
                and (np.isfinite(wpc) or np.isinf(gm)) and (np.isfinite(wgc) or np.isinf(pm)))

    gm, pm, _, wpc, wgc, _ = _stability_margins(loop, False, consistent)
    return float(gm), float(pm), float(wpc), float(wgc)


def _stability_margins(loop, returnall: bool, usable):
    """``ct.stability_margins(loop, returnall)`` by its polynomial method, or, when that fails numerically
    (``usable(margins)`` false, or a linear-algebra error: high Pade orders make the polynomial
    ill-conditioned), of the frequency response on :data:`MARGIN_FREQUENCIES` (``ct.frd``)."""
    import control as ct

    try:
        with np.errstate(all="ignore"):
            margins = ct.stability_margins(loop, returnall=returnall)
        if not usable(margins):
            raise ValueError("non-finite margins")
    except (np.linalg.LinAlgError, ValueError):
        margins = ct.stability_margins(ct.frd(loop, MARGIN_FREQUENCIES), returnall=returnall)
    return margins


#: A phase crossover at or below this frequency [rad/s] is the one at DC (:func:`phase_crossovers`).
DC_CROSSOVER_FREQUENCY = 1e-6


def phase_crossovers(loop) -> list[tuple[float, float]]:
    """Every phase crossover of ``loop`` as ``(gain margin [1], frequency [rad/s])``, by frequency.

    ``ct.stability_margins(..., returnall=True)`` (polynomial method; its frequency-response fallback on
    :data:`MARGIN_FREQUENCIES` as in :func:`loop_margins`, which cannot see a crossover at 0 rad/s). A loop
    with several (40 deg, law (17): 0.00885 at 0 rad/s and 0.0874 at 67.7 rad/s) is stable only between
    limits; :func:`loop_margins` reports the one closest to 1, the binding one. Empty when arg L never
    reaches -180 deg.
    """
    margins, _, _, frequencies, _, _ = _stability_margins(
        loop, True, lambda found: not (np.any(np.isnan(found[0])) or np.any(np.isnan(found[3]))))
    found = [(float(g), float(w)) for g, w in zip(np.atleast_1d(margins), np.atleast_1d(frequencies))
             if math.isfinite(float(g)) and math.isfinite(float(w))]
    if not any(w <= DC_CROSSOVER_FREQUENCY for _, w in found):
        # the frequency-response fallback starts above 0 rad/s: a loop whose L(0) is real and negative crosses -180
        # deg at DC (the 40 deg gas-balance loop, L(0) = -192; a review of 2026-12-13 found it missing there)
        try:
            dc = complex(loop(0.0))
        except (ValueError, ZeroDivisionError, np.linalg.LinAlgError):
            dc = complex(math.nan)
        if math.isfinite(abs(dc)) and dc.real < 0.0 and abs(dc.imag) <= 1e-9 * abs(dc):
            found.append((1.0 / abs(dc), 0.0))
    return sorted(found, key=lambda crossing: crossing[1])


def delay_loop_response(result: TrimAnalysis, omega, delay=None) -> np.ndarray:
    """L(j omega) = -K G(j omega) of the longitudinal loop with the transit delay taken exactly [1].

    ``G(s) = (s I - A - z(s) E C)^-1 (B + z(s) E D)`` from the Jacobians of ``result`` (the longitudinal
    block; the undelayed lift signals are in A and B already), with ``z(s) = exp(-tau s)`` or ``delay(s)``
    (e.g. a Pade approximant evaluated as a ratio of polynomials, for the tests). No state-space
    realisation of the delay is involved: the reference of the Pade loop's frequency response and of
    its margins (``ct.stability_margins(ct.frd(delay_loop_response(...), omega))``).

    All frequencies are solved at once (``numpy.linalg.solve`` on stacked 4 x 4 systems; about 1 microsecond a
    frequency; :func:`loop_delay_margins` samples the loop on 4000 points a decade).

    Parameters
    ----------
    result : TrimAnalysis
    omega : array_like
        Frequencies [rad/s].
    delay : callable, optional
        z(s) [1], called with one complex s at a time; default the exact delay ``exp(-tau s)``.

    Raises
    ------
    ParameterError
        ``result.gas == "balance"``: this loop has no gas states (the gas-balance loop's margins are the
        state-space loop's, :attr:`TrimAnalysis.loop`).
    """
    if result.gas == "balance":
        raise ParameterError("linear.delay_loop_response: result.gas = 'balance'; the exact-delay loop is built "
                             "for 'frozen' or 'equilibrium' only (use result.loop)")
    a, b, e, c, d = _longitudinal_blocks(result.jacobians)
    s = 1j * np.atleast_1d(np.asarray(omega, dtype=float))
    z = (np.exp(-result.trim.transit_time * s) if delay is None
         else np.array([delay(point) for point in s], dtype=complex))[:, None, None]
    # G(s) of delay_plant_response, for every s at once
    plant = np.linalg.solve(s[:, None, None] * np.eye(a.shape[0]) - a - z * (e @ c), b[None, :, :] + z * (e @ d))
    return -(np.asarray(result.gain, dtype=float) @ plant)[:, 0, 0]


def delay_plant_response(blocks, s: complex, z: complex) -> np.ndarray:
    """``G(s) = (s I - A - z E C)^-1 (B + z E D)`` of a block's exact-delay form ``blocks = (A, B, E, C, D)``
    (:func:`core_blocks`), states out, inputs in, with the delay's value ``z`` (``exp(-s tau)``, or an approximant's).
    ``s`` [1/s]."""
    a, b, e, c, d = blocks
    return np.linalg.solve(s * np.eye(a.shape[0]) - a - z * (e @ c), b + z * (e @ d))


@dataclass(frozen=True)
class ExactDelayMargins:
    """Every crossover of the full loop with the transit delay taken exactly (:func:`exact_loop_margins`).

    Attributes
    ----------
    gain_margins, phase_crossovers : numpy.ndarray
        Gain margin [1] at each phase crossover [rad/s] (arg L = -180 deg), by frequency.
    phase_margins, gain_crossovers : numpy.ndarray
        Phase margin [deg] at each gain crossover [rad/s] (|L| = 1), by frequency.
    """

    gain_margins: np.ndarray
    phase_crossovers: np.ndarray
    phase_margins: np.ndarray
    gain_crossovers: np.ndarray

    def binding(self, kind: str) -> tuple[float, float]:
        """``(margin, crossover)`` of ``kind`` ("gain" or "phase" margin) that binds, by ``ct.stability_margins``' own
        rule: the gain margin closest to 1 on a log scale, the phase margin smallest in magnitude; ``(nan, nan)`` when
        the exact loop has no such crossover. (Until an audit of 2026-12-13 the crossover nearest in frequency to the
        Pade loop's was taken, which at Pade orders other than the default, where that crossover is spurious, printed
        a margin unrelated to the loop's: 132.1 deg for -8.5 deg at 80 deg, order 4.)"""
        margins, frequencies = ((self.gain_margins, self.phase_crossovers) if kind == "gain"
                                else (self.phase_margins, self.gain_crossovers))
        finite = np.isfinite(margins) & ((margins > 0.0) if kind == "gain" else True)
        if not np.any(finite):
            return math.nan, math.nan
        with np.errstate(divide="ignore", invalid="ignore"):
            closeness = np.abs(np.log(margins)) if kind == "gain" else np.abs(margins)
        index = int(np.argmin(np.where(finite, closeness, np.inf)))
        return float(margins[index]), float(frequencies[index])


def exact_loop_margins(result: TrimAnalysis) -> ExactDelayMargins:
    """Margins of the full loop L = -K G with the delay exp(-tau s) taken exactly: ``ct.stability_margins``
    (``returnall``) of the frequency response :func:`delay_loop_response` on :data:`MARGIN_FREQUENCIES`
    (``ct.frd``; it cannot see a crossover at 0 rad/s). The reference where a Pade loop's crossover lies
    beyond the approximant's range (omega tau > order): at 40 deg the Pade loop's phase margin 93.52 deg is
    read at 734 rad/s, omega tau = 30.6 (measured 2026-12-12; exact: 92.26 deg at 768 rad/s)."""
    import control as ct

    response = ct.frd(delay_loop_response(result, MARGIN_FREQUENCIES), MARGIN_FREQUENCIES)
    gms, pms, _, wpcs, wgcs, _ = ct.stability_margins(response, returnall=True)
    gm, wpc = _by_frequency(gms, wpcs)
    pm, wgc = _by_frequency(pms, wgcs)
    return ExactDelayMargins(gain_margins=gm, phase_crossovers=wpc, phase_margins=pm, gain_crossovers=wgc)


def _by_frequency(margins, frequencies) -> tuple[np.ndarray, np.ndarray]:
    """``(margins, frequencies)`` as arrays, sorted by frequency [rad/s]."""
    margins, frequencies = np.atleast_1d(np.asarray(margins, float)), np.atleast_1d(np.asarray(frequencies, float))
    order = np.argsort(frequencies)
    return margins[order], frequencies[order]


#: Lowest frequency of the gain-crossover search of :func:`loop_delay_margins` [rad/s]: the DC crossover's
#: :data:`DC_CROSSOVER_FREQUENCY` (CHOICE; the frozen-gas loops have a finite, real L(0), |L(0)| = 84-414 at the
#: Table 3 balances (104-120 at the six with a stable closed loop; 84 at 80 deg, 414 at 90 deg), and |L| > 1 from
#: there to the first crossover, 1.9-1235 rad/s, measured 2026-12-14).
DELAY_MARGIN_LOWEST_FREQUENCY = 1e-6

#: Points per decade of the gain-crossover search grid of :func:`loop_delay_margins` [1] (CHOICE: neighbours
#: 0.06 % apart, 1.4 times finer than :data:`MARGIN_FREQUENCIES`' 2857 a decade; two crossovers closer than that
#: would cancel unseen. At the Table 3 balances ten times finer, 40000 a decade, finds the same crossovers, measured
#: 2026-12-14).
DELAY_MARGIN_POINTS_PER_DECADE = 4000


@dataclass(frozen=True)
class LoopDelayMargins:
    """Every gain crossover of the exact-delay full loop with its phase and delay margins
    (:func:`loop_delay_margins`).

    The delay margin of a gain crossover omega_c is the smallest extra loop delay T >= 0 (an actuator's or a sensor's
    lag, a sampled law's hold) that puts ``L(j omega_c) exp(-j omega_c T)`` on -1, i.e. a closed-loop root on the
    imaginary axis at j omega_c: ``T = (PM mod 360 deg) / omega_c`` (PM in radians). A root reaches the imaginary axis
    only where |L| = 1, so the loop's delay margin is the smallest of these: the extra delay up to which the closed
    loop stays stable, when it is stable without it (a delay does not move the roots at omega = 0, and the
    characteristic equation stays retarded, so none comes from infinity).

    Attributes
    ----------
    gain_crossovers : numpy.ndarray
        Every omega_c [rad/s] with |L(j omega_c)| = 1, by frequency.
    phase_margins : numpy.ndarray
        PM = 180 deg + arg L(j omega_c) [deg], wrapped to (-180, 180] (``ct.stability_margins``' convention).
    delay_margins : numpy.ndarray
        (PM mod 360 deg) / omega_c [s] at each crossover.
    searched : tuple of float
        (lowest, highest) frequency [rad/s] searched; no crossover lies above the highest (the bound of
        :func:`gain_crossover_bound`).
    """

    gain_crossovers: np.ndarray
    phase_margins: np.ndarray
    delay_margins: np.ndarray
    searched: tuple

    @property
    def binding_index(self) -> int | None:
        """Index of the crossover with the smallest delay margin (None: the loop has no gain crossover)."""
        return int(np.argmin(self.delay_margins)) if self.delay_margins.size else None

    @property
    def delay_margin(self) -> float:
        """The loop's delay margin [s]: the smallest of :attr:`delay_margins`; inf without a gain crossover (|L| < 1
        or > 1 at every frequency: no delay puts a root on the imaginary axis). The extra delay up to which the
        closed loop stays stable only when it is stable without it."""
        index = self.binding_index
        return math.inf if index is None else float(self.delay_margins[index])

    @property
    def binding_crossover(self) -> float:
        """The gain crossover [rad/s] of :attr:`delay_margin` (nan without a gain crossover)."""
        index = self.binding_index
        return math.nan if index is None else float(self.gain_crossovers[index])


def gain_crossover_bound(result: TrimAnalysis) -> float:
    """A frequency [rad/s] above which |L(j omega)| < 1 for the exact-delay loop of :func:`delay_loop_response`.

    For ``|s| > ||X||``, ``||(s I - X)^-1|| <= 1 / (|s| - ||X||)`` (Neumann series), and ``|exp(-j omega tau)| = 1``,
    so ``|L| <= ||K T^-1|| (||T B|| + ||T E D||) / (omega - ||T A T^-1|| - ||T E C T^-1||)`` (2-norms; L is unchanged
    by the similarity T): |L| < 1 beyond ``||T A T^-1|| + ||T E C T^-1|| + ||K T^-1|| (||T B|| + ||T E D||)``. The
    smaller of T = I and the diagonal balancing of ``|A| + |E C|`` (``scipy.linalg.matrix_balance``, as
    :func:`root_count.retarded_root_bound`). 4.8e4-6.7e4 rad/s at the Table 3 balances (measured 2026-12-14).
    """
    from scipy.linalg import matrix_balance

    a, b, e, c, d = _longitudinal_blocks(result.jacobians)
    ec, ed, gain = e @ c, e @ d, np.asarray(result.gain, dtype=float)
    _, (scale, _) = matrix_balance(np.abs(a) + np.abs(ec), permute=False, separate=True)

    def norm(matrix):
        return float(np.linalg.norm(matrix, 2))

    bounds = []
    for t in (np.ones_like(scale), scale):
        similar = t[:, None] / t[None, :]  # T X T^-1 for diagonal T
        bounds.append(norm(a * similar) + norm(ec * similar)
                      + norm(gain / t[None, :]) * (norm(b * t[:, None]) + norm(ed * t[:, None])))
    return min(bounds)


def loop_delay_margins(result: TrimAnalysis) -> LoopDelayMargins:
    """Every gain crossover of the full loop with the exact transit delay, its phase margin and its delay margin.

    The loop is :func:`delay_loop_response` (L = -K G, broken at delta_z, the delay exp(-tau s) exact; the loop
    ``supercav margins`` reads its margins on, :func:`exact_loop_margins`). |L| - 1 is sampled on a logarithmic grid
    (:data:`DELAY_MARGIN_POINTS_PER_DECADE`) from :data:`DELAY_MARGIN_LOWEST_FREQUENCY` to the bound of
    :func:`gain_crossover_bound` (no crossover beyond it); each sign change is refined by Brent's method on
    log |L| to 1e-12 relative. Phase margin PM = 180 deg + arg L, wrapped to (-180, 180]; delay margin
    (PM mod 360 deg) / omega_c (:class:`LoopDelayMargins`). ``ct.stability_margins`` gives one phase margin, the
    smallest in magnitude (:meth:`ExactDelayMargins.binding`), whose PM / omega_c is not the loop's delay margin
    where another crossover lies at a higher frequency: at 180 deg, 38.66 deg at 5.834 rad/s (116 ms), while the
    crossover at 333.6 rad/s (PM 74.4 deg) allows 3.89 ms (measured 2026-12-14; unit test).

    Parameters
    ----------
    result : TrimAnalysis
        With ``gas`` "frozen" or "equilibrium".

    Returns
    -------
    LoopDelayMargins
        The delay margin is the tolerable extra delay only where the closed loop is stable without it (the callers
        say "none" otherwise).

    Raises
    ------
    ParameterError
        ``result.gas == "balance"``.
    """
    from scipy.optimize import brentq

    low = DELAY_MARGIN_LOWEST_FREQUENCY
    high = max(gain_crossover_bound(result), MARGIN_FREQUENCIES[-1])
    points = int(math.ceil(DELAY_MARGIN_POINTS_PER_DECADE * math.log10(high / low))) + 1
    omega = np.logspace(math.log10(low), math.log10(high), points)
    excess = np.log(np.abs(delay_loop_response(result, omega)))  # log |L|: zero at a gain crossover

    def log_gain(w: float) -> float:
        return float(np.log(np.abs(delay_loop_response(result, [w])[0])))

    crossings = np.nonzero(np.signbit(excess[:-1]) != np.signbit(excess[1:]))[0]
    frequencies = np.array([brentq(log_gain, omega[i], omega[i + 1], xtol=1e-300, rtol=1e-12) for i in crossings])
    values = delay_loop_response(result, frequencies) if frequencies.size else np.zeros(0, dtype=complex)
    phase = 180.0 + np.degrees(np.angle(values))  # (0, 360]
    phase_margins = np.where(phase > 180.0, phase - 360.0, phase)
    delays = np.radians(np.mod(phase_margins, 360.0)) / frequencies if frequencies.size else np.zeros(0)
    return LoopDelayMargins(gain_crossovers=frequencies, phase_margins=phase_margins, delay_margins=delays,
                            searched=(low, float(high)))


def trusted_margins(result: TrimAnalysis, exact: ExactDelayMargins | None = None) -> dict:
    """The full loop's gain and phase margins, each from the Pade loop (:func:`loop_margins`) where its
    crossover lies within the approximant's range (omega tau <= order), else the exact-delay loop's binding one
    (:func:`exact_loop_margins`, :meth:`ExactDelayMargins.binding`).

    Returns
    -------
    dict
        ``{"gain": (margin [1], crossover [rad/s], source), "phase": (margin [deg], crossover [rad/s],
        source)}``, source ``"pade"`` or ``"exact delay"``.
    """
    limit = result.order / result.trim.transit_time
    found = {}
    for kind, margin, omega in (("gain", result.gain_margin, result.phase_crossover),
                                ("phase", result.phase_margin, result.gain_crossover)):
        if math.isfinite(omega) and omega > limit:
            exact = exact_loop_margins(result) if exact is None else exact
            found[kind] = (*exact.binding(kind), "exact delay")
        else:
            found[kind] = (float(margin), float(omega), "pade")
    return found


def core_blocks(jac: CoreJacobians, part: dict):
    """(A, B, E, C, D) of one block of the core Jacobians (``part``: :data:`LONGITUDINAL`, :data:`LATERAL` or
    :data:`RIG_PITCH`): ``dx/dt = A x + B u + E w(t - tau)``, ``w = C x + D u`` over that block's states,
    inputs and cavitator signals (the exact-delay form that :func:`_subsystem` closes through Pade delays)."""
    s, i, g = (list(part[key]) for key in ("states", "inputs", "signals"))
    return (jac.A[np.ix_(s, s)], jac.B[np.ix_(s, i)], jac.E[np.ix_(s, g)], jac.C[np.ix_(g, s)],
            jac.D[np.ix_(g, i)])


def _longitudinal_blocks(jac: CoreJacobians):
    """(A, B, E, C, D) of the longitudinal block (:data:`LONGITUDINAL`) of the core Jacobians."""
    return core_blocks(jac, LONGITUDINAL)


#: A Newton root counts as a root of the exact-delay characteristic equation when its characteristic matrix
#: is singular to this level relative to its own scale (:func:`root_count.relative_singularity`: sigma_min
#: of M over sigma_max of its terms' magnitudes |M| + |s| |dM/ds|, rows and columns equilibrated; for a
#: scalar, the root's relative backward error) [1]. Measured 2026-12-12 at the 164 confirmed roots of the
#: Table 3 balances (open and closed loop) and the 9 rig points (p_c frozen, gas in equilibrium) and the 104
#: of the gas balance at 8.5 m/s, 40 deg: <= 1.1e-16.
ROOT_RESIDUAL_TOLERANCE = 1e-10

#: A Pade pole must be a root of the Pade model's own characteristic matrix (the same Jacobians with the
#: approximant P_n(s tau) in place of exp(-s tau)) to this relative level [1], where that matrix is given
#: (vehicle; rig with p_c frozen or in equilibrium): the pole is the Pade model's, not rounding noise of its
#: eigenvalues. Measured 2026-12-12 at the accepted poles of those cases: <= 2.4e-15 (ASSUMPTION of the
#: margin); a pole 0.5 % of |s| off a root of the Pade matrix: ~5e-3 (unit test).
PADE_RESIDUAL_TOLERANCE = 1e-8

#: The root that Newton reaches from a Pade pole p must be the one that the pole's own Pade error points at:
#: ``|root - p - eta| <= FIRST_ORDER_FRACTION |eta| + ROOT_ROUNDOFF max(|p|, 1 1/s)``, eta the first Newton step
#: (the first-order shift of the root produced by the approximant's error at p, exp(-p tau) - P_n(p tau):
#: at p the Pade characteristic function vanishes, so the exact one is that error times its sensitivity;
#: the rest of the way, root - p - eta, is second order). Measured 2026-12-12 (docs/linearisation.md
#: section 1, "Root acceptance"): <= 0.035 at every vehicle root (Table 3, open and closed loop) whose eta is
#: above rounding, <= 0.15 at the rig's (p_c frozen, gas in equilibrium); 0.36-0.50 at the rig's next pair
#: (|s| tau ~ 11, the Pade pole 6-7 % off its root: rejected, as by the 1 % rule before) and 0.2-0.6 at the
#: vehicle's poles that Newton takes 10-100 % of |p| away; 0.1-50 for the gas balance's cell-chain poles
#: beyond ~600 rad/s (the defective line's scattered eigenvalues). ASSUMPTION of the value, with that evidence.
FIRST_ORDER_FRACTION = 0.25

#: Relative floor of that test [1], for the poles whose first step is at rounding level (|eta| / |p| ~ 1e-14
#: ... 1e-10: the depth modes, |s| tau << 1).
ROOT_ROUNDOFF = 1e-9


def _newton(matrix, guess: complex, iterations: int = 60) -> tuple[complex, complex]:
    """Newton's method on ``log det M`` from ``guess``: ``(root, first step)`` [1/s] (see :func:`characteristic_root`)."""
    s, first = complex(guess), complex(math.nan, math.nan)
    for iteration in range(iterations):
        with np.errstate(over="ignore", invalid="ignore"):  # far in the left half plane exp(-tau s) overflows
            value, derivative = matrix(s)
            if not (np.all(np.isfinite(value)) and np.all(np.isfinite(derivative))):
                return complex(math.nan, math.nan), first
            try:
                step = 1.0 / np.trace(np.linalg.solve(value, derivative))
            except (np.linalg.LinAlgError, ZeroDivisionError):
                return s, (0j if iteration == 0 else first)  # M(s) singular: s is a root
        if not np.isfinite(step):
            return complex(math.nan, math.nan), first
        s -= step
        if iteration == 0:
            first = -step
        if abs(step) <= 1e-12 * max(1.0, abs(s)):
            return s, first
    return complex(math.nan, math.nan), first


def characteristic_root(matrix, guess: complex, iterations: int = 60) -> complex:
    """A root of ``det M(s) = 0`` by Newton's method on ``log det M`` from ``guess`` [1/s].

    The step is ``1 / tr(M^-1 dM/ds)`` (the derivative of log det M). Shared by the vehicle
    (:func:`delay_root`) and the rig (:func:`rig_delay_root`).

    Parameters
    ----------
    matrix : callable
        ``matrix(s) -> (M, dM/ds)``, complex square arrays of the characteristic matrix at ``s`` [1/s]
        (entire in s: no Pade approximation).
    guess : complex
        Start [1/s], e.g. a pole of the Pade model.
    iterations : int
        Largest number of Newton steps.

    Returns
    -------
    complex
        The root [1/s] (relative step <= 1e-12), or nan+nanj when Newton does not converge.
    """
    return _newton(matrix, guess, iterations)[0]


def accepted_root(pole: complex, matrix, pade_matrix=None) -> complex:
    """The exact-delay root that the Pade ``pole`` stands for, or nan+nanj when it stands for none [1/s].

    Newton (:func:`characteristic_root`) from the pole; accepted when (1) the pole is a root of the Pade
    model's characteristic matrix ``pade_matrix(s) -> (M_P, dM_P/ds)`` (when given) to
    :data:`PADE_RESIDUAL_TOLERANCE`, (2) Newton converged to a root of the exact matrix, singular to
    :data:`ROOT_RESIDUAL_TOLERANCE` (:func:`root_count.relative_singularity`: relative to the matrix's own
    scale), and (3) that root is the one the pole's own Pade error points at: within
    :data:`FIRST_ORDER_FRACTION` of the first Newton step eta of ``pole + eta`` (plus
    :data:`ROOT_ROUNDOFF` max(|pole|, 1 1/s)). No tolerance grows with |s| (until 2026-12-12: within 1 % of |pole|,
    20 rad/s at 2000 rad/s).
    """
    from .root_count import relative_singularity

    nan = complex(math.nan, math.nan)
    pole = complex(pole)
    if pade_matrix is not None and relative_singularity(*pade_matrix(pole), pole) > PADE_RESIDUAL_TOLERANCE:
        return nan
    root, first = _newton(matrix, pole)
    if not (np.isfinite(root) and np.isfinite(first)):
        return nan
    with np.errstate(over="ignore", invalid="ignore"):
        if relative_singularity(*matrix(root), root) > ROOT_RESIDUAL_TOLERANCE:
            return nan
    if abs(root - pole - first) > FIRST_ORDER_FRACTION * abs(first) + ROOT_ROUNDOFF * max(abs(pole), 1.0):
        return nan
    return root


def confirmed_roots(poles, matrix, pade_matrix=None):
    """The Pade ``poles`` that stand for a root of ``det M(s) = 0`` (:func:`accepted_root`), and those roots.

    Roots reached from two poles are kept once (the first pole).

    Parameters
    ----------
    poles : array_like
        Poles of the Pade model [1/s].
    matrix : callable
        ``matrix(s) -> (M, dM/ds)`` of the exact-delay characteristic equation.
    pade_matrix : callable, optional
        The same with the Pade approximant in place of the delay (the pole's own characteristic matrix).

    Returns
    -------
    (ndarray, ndarray)
        The confirmed poles and their roots [1/s], sorted by the root (``np.sort_complex``).
    """
    kept, roots = [], []
    for pole in np.asarray(poles, dtype=complex):
        root = accepted_root(pole, matrix, pade_matrix)
        if not np.isfinite(root):
            continue
        if any(abs(root - other) <= 1e-9 * max(abs(root), 1.0) for other in roots):
            continue
        kept.append(complex(pole))
        roots.append(root)
    roots_array, kept_array = np.array(roots, dtype=complex), np.array(kept, dtype=complex)
    order = np.lexsort((roots_array.imag, roots_array.real))  # the order of np.sort_complex
    return kept_array[order], roots_array[order]


def pade_delay(order: int):
    """``P(x)``, the Pade approximant of ``exp(-x)`` of :func:`delay_system` (``ct.pade(1, order)``), and
    ``dP/dx``, as callables of complex x [1]."""
    import control as ct

    numerator, denominator = (np.poly1d(c) for c in ct.pade(1.0, int(order)))
    d_numerator, d_denominator = numerator.deriv(), denominator.deriv()

    # at a pole of P itself (a candidate root of the Pade model is one of them at order 1) the values are inf / nan,
    # which the root tests read as "not a root" (root_count.relative_singularity): no RuntimeWarning for that
    def value(x):
        with np.errstate(divide="ignore", invalid="ignore"):
            return numerator(x) / denominator(x)

    def derivative(x):
        with np.errstate(divide="ignore", invalid="ignore"):
            return (d_numerator(x) * denominator(x) - numerator(x) * d_denominator(x)) / denominator(x) ** 2

    return value, derivative


def retarded_matrix(a0, a1, tau: float, s: complex, delay=None):
    """``(M(s), dM/ds)`` of ``M = s I - A0 - z(s) A1`` with ``z = exp(-s tau)`` or, with ``delay = (P, dP/dx)``
    (:func:`pade_delay`), the Pade approximant ``z = P(s tau)`` (the Pade model's own characteristic matrix).
    ``s`` [1/s]; M [1/s], dM/ds [1]."""
    s = complex(s)
    if delay is None:
        z = np.exp(-tau * s)
        dz = -tau * z
        return s * np.eye(a0.shape[0]) - a0 - z * a1, np.eye(a0.shape[0]) - dz * a1
    with np.errstate(invalid="ignore", over="ignore"):  # inf / nan of P at its own pole: "not a root" downstream
        z, dz = delay[0](tau * s), tau * delay[1](tau * s)
        return s * np.eye(a0.shape[0]) - a0 - z * a1, np.eye(a0.shape[0]) - dz * a1


def vehicle_delay_matrices(result: TrimAnalysis, closed: bool = True, gain_factor: float = 1.0):
    """``(A0, A1)`` of the longitudinal loop's characteristic matrix ``s I - A0 - exp(-s tau) A1`` [1/s]:
    ``A0 = A + B K'``, ``A1 = E C + E D K'``, ``K' = gain_factor K`` (law 16/17, ``closed``) or 0 (open loop)."""
    a, b, e, c, d = _longitudinal_blocks(result.jacobians)
    gain = gain_factor * result.gain if closed else np.zeros_like(result.gain)
    return a + b @ gain, e @ c + e @ d @ gain


def vehicle_characteristic_matrix(result: TrimAnalysis, s: complex, closed: bool = True, delay=None):
    """``(M(s), dM/ds)`` of the longitudinal loop with the exact delay (2 x 4 x 4 complex arrays).

    ``M(s) = s I - A - z E C - (B + z E D) K'``, ``z = exp(-tau s)``, ``K' = K`` (law 16/17, ``closed``) or
    0 (open loop); ``dM/ds = I + tau z (E C + E D K')`` (:func:`vehicle_delay_matrices`,
    :func:`retarded_matrix`; ``delay``: the Pade approximant instead). Jacobians: the longitudinal block of
    ``result`` (the undelayed lift signals in A and B already). ``s`` [1/s]; M [1/s], dM/ds [1].
    With the gas balance (``result.gas == "balance"``, 5 x 5): the gas states reduced exactly to dp_c
    (:func:`gas_balance_matrix`; no Pade form, ``delay`` must be None).
    """
    core, d_core = retarded_matrix(*vehicle_delay_matrices(result, closed), result.trim.transit_time, s, delay)
    if result.gas != "balance":
        return core, d_core
    if delay is not None:
        raise ParameterError("linear.vehicle_characteristic_matrix: delay is given with the gas balance, whose "
                             "Pade model is the memory lines' cell chains; expected None")
    return gas_balance_matrix(core, d_core, result.jacobians.gas[list(LONGITUDINAL["states"]), :],
                              _vehicle_height_row(result, closed), result.trim, result.gas_case, s)


def _vehicle_height_row(result: TrimAnalysis, closed: bool) -> np.ndarray:
    """The current cavitator height per longitudinal state [m per state unit], ``C_h + D_h K'`` (K' = K closed,
    0 open loop)."""
    _, _, _, c, d = _longitudinal_blocks(result.jacobians)
    height = LONGITUDINAL["signals"].index(SIGNALS.index("cavitator_height"))
    row = c[height].astype(float)
    return row + (d[height] @ result.gain)[0] if closed else row


def delay_root(result: TrimAnalysis, pole: complex, closed: bool = True, iterations: int = 60) -> complex:
    """The root of the longitudinal characteristic equation with the exact delay nearest ``pole`` [1/s].

    ``det M(s) = 0`` of :func:`vehicle_characteristic_matrix` (``closed``: law 16/17, else open loop),
    Newton's method from ``pole`` (:func:`characteristic_root`). No Pade approximation is involved.
    Returns nan+nanj when it does not converge (relative step 1e-12).
    """
    return characteristic_root(lambda s: vehicle_characteristic_matrix(result, s, closed), pole, iterations)


def delay_roots(result: TrimAnalysis, poles, closed: bool) -> np.ndarray:
    """The exact-delay roots (:func:`delay_root`) that the Pade ``poles`` stand for (:func:`accepted_root`,
    against the Pade model's own characteristic matrix): the modes of the linearised model that the Pade
    model resolves, whatever their |s| tau (sorted; one per root, conjugates included; :func:`confirmed_roots`)."""
    pade = pade_delay(result.order)
    # the gas balance's Pade model is the memory lines' cell chains: no Pade characteristic matrix
    return confirmed_roots(poles, lambda s: vehicle_characteristic_matrix(result, s, closed),
                           None if result.gas == "balance"
                           else (lambda s: vehicle_characteristic_matrix(result, s, closed, pade)))[1]


def vehicle_root_count(result: TrimAnalysis, closed: bool = True, gain_factor: float = 1.0):
    """Zeros with Re s > 0 of the longitudinal exact-delay characteristic function by the argument principle
    (:func:`root_count.right_half_plane_zeros` of ``det M``, :func:`vehicle_characteristic_matrix`; the law's
    K scaled by ``gain_factor``), inside R = 1.01 x :func:`root_count.retarded_root_bound` + 1 1/s, beyond
    which no zero with Re s >= 0 exists."""
    from . import root_count

    tau = result.trim.transit_time
    if result.gas == "balance":
        if gain_factor != 1.0:
            raise ParameterError(f"linear.vehicle_root_count: gain_factor = {gain_factor!r} with the gas balance; "
                                 "expected 1 (the gas balance's matrix is built with the law's own K)")
        return gas_balance_root_count(lambda s: vehicle_characteristic_matrix(result, s, closed), tau,
                                      float(result.gas_case.lifetime))
    a0, a1 = vehicle_delay_matrices(result, closed, gain_factor)
    radius = 1.01 * root_count.retarded_root_bound(a0, a1) + 1.0
    return root_count.right_half_plane_zeros(root_count.retarded_determinant(a0, a1, tau), radius, tau)


#: Factors of K at which :func:`full_loop_stable_gain_range` first samples the exact closed loop [1]
#: (8 a decade; up to 100 only: the contour's radius, bounded by the matrix norms, grows with the gain, and
#: one count costs 0.2 s at 100 x K, 3 s at 1000 x K; measured 2026-12-12 at 40 deg).
FULL_LOOP_GAIN_FACTORS = np.logspace(-4, 2, 49)


def full_loop_stable_gain_range(result: TrimAnalysis, factors=None, relative_tolerance: float = 1e-3,
                                nearest: bool = False):
    """Range of factors ``a`` for which ``delta_z = a K x`` keeps the full longitudinal loop stable, exactly.

    The full loop's stable-gain range (:func:`stable_gain_range` scans the depth-mode loop's poles): stable
    at ``a`` when the exact-delay characteristic function with ``a K`` has no zero with Re s > 0 by the
    argument principle (:func:`vehicle_root_count`, resolved; no Pade approximation, so the modes beyond
    the Pade range count). Scan of ``factors`` (default :data:`FULL_LOOP_GAIN_FACTORS`, 8 a decade, 1e-4 ... 100) outward
    from the nominal a = 1, then bisection (in log a) of each end to ``relative_tolerance``.

    With ``nearest``, when the nominal loop is unstable: every factor is counted, and the stable interval nearest to
    a = 1 (in log a) is returned, its inner ends bisected as above (``supercav margins``; the review of 2026-12-13
    found "nan ... nan" printed at 80 deg, where a = 1.25-100 is stable).

    Returns
    -------
    (low, high) : float, float
        The ends of the stable interval containing 1 (``high`` inf when stable up to the last factor, ``low``
        the smallest factor when stable down to it, 1 when no factor is below 1); nan, nan when the nominal
        loop is unstable (with ``nearest``: the nearest stable interval's ends, nan, nan when no factor is stable).
    """
    factors = FULL_LOOP_GAIN_FACTORS if factors is None else np.sort(np.asarray(factors, dtype=float))

    def stable(factor):
        count = vehicle_root_count(result, True, float(factor))
        return count.resolved and count.count == 0

    def edge(inside: float, outside: float) -> float:
        while abs(math.log(outside / inside)) > relative_tolerance:
            middle = math.sqrt(inside * outside)
            inside, outside = (middle, outside) if stable(middle) else (inside, middle)
        return inside

    if not stable(1.0):
        if not nearest:
            return math.nan, math.nan
        grid = np.concatenate([factors, [1.0]])
        order = np.argsort(grid)
        grid = grid[order]
        flags = np.array([False if value == 1.0 else stable(value) for value in grid])
        run = nearest_stable_run(grid, flags)
        if run is None:
            return math.nan, math.nan
        first, last = run
        low = grid[first] if first == 0 else edge(float(grid[first]), float(grid[first - 1]))
        high = math.inf if last == len(grid) - 1 else edge(float(grid[last]), float(grid[last + 1]))
        return float(low), float(high)

    ends = []
    for side in (factors[factors < 1.0][::-1], factors[factors > 1.0]):
        inside, end = 1.0, None
        for factor in side:
            if not stable(factor):
                end = edge(inside, float(factor))
                break
            inside = float(factor)
        ends.append((end, inside))
    # stable down to the smallest factor: that factor, or 1 when none is below 1 (until the review of 2026-12-12
    # factors[0], above 1 then: an interval without the nominal loop)
    (low, smallest), (high, _) = ends
    return (smallest if low is None else low), (math.inf if high is None else high)


def root_count_mismatch(count, roots) -> str:
    """'' when the :class:`root_count.WindingCount` ``count`` is resolved and equals the number of ``roots``
    [1/s] with Re > 0, else a description of the mismatch (the callers raise it to a failing check)."""
    confirmed = int(np.sum(np.asarray(roots).real > 0.0))
    if not count.resolved:
        return (f"argument principle unresolved (count {count.count}, refined {count.refined_count}: a root on or "
                f"next to the imaginary axis or the arc of radius {count.radius:.4g} 1/s); {confirmed} confirmed")
    if count.count != confirmed:
        return f"argument principle {count.count} roots with Re > 0, confirmed modes {confirmed}"
    return ""


def _root_count_text(roots, count) -> str:
    """``"confirmed / argument principle"`` counts of roots with Re > 0, ``MISMATCH`` appended when they differ."""
    confirmed = int(np.sum(np.asarray(roots).real > 0.0))
    counted = "unresolved" if not count.resolved else f"{count.count}"
    return f"{confirmed} / {counted}" + (" MISMATCH" if root_count_mismatch(count, roots) else "")


def root_count_check(check_id: str, cases, source: str):
    """A report check: how many ``cases`` ``(label, WindingCount, roots)`` have a mismatch between the argument
    principle and the confirmed modes with Re > 0 (:func:`root_count_mismatch`); reference 0, tolerance 0,
    so one mismatch fails it, and so does an empty ``cases`` (value nan: nothing verified). The note lists
    every case as ``label confirmed/counted``."""
    from .report import tagged_note
    from .results import compare

    mismatches = [(label, root_count_mismatch(count, roots)) for label, count, roots in cases]
    listed = ", ".join(f"{label} {_root_count_text(roots, count)}" for label, count, roots in cases)
    failed = "; ".join(f"{label}: {text}" for label, text in mismatches if text)
    note = (f"exact-delay roots with Re > 0, confirmed modes / argument principle on det M (R from the matrix "
            f"norms): {listed or 'no case (no analysis to count: nothing verified)'}"
            + (f". MISMATCH: {failed}" if failed else ""))
    # no case at all (every trim or analysis failed) verifies nothing: nan, a failing check, not 0 mismatches
    value = float(sum(1 for _, text in mismatches if text)) if mismatches else math.nan
    return compare(check_id, value, 0.0, "1", 0.0, source,
                   note=tagged_note("verification", note),
                   criterion="0 cases where the two counts differ (or the winding number is unresolved)")


def resolved_poles(poles, transit_time: float, order: int = DEFAULT_PADE_ORDER) -> np.ndarray:
    """Poles with |s| tau <= ``order``: the modes that the Pade approximation of the delay resolves.

    A Pade approximant of order n follows the phase -omega tau of the delay closely up to about
    omega tau = n; modes far beyond depend on the order (``pade_convergence``, docs/linearisation.md:
    at 30 deg a 495 rad/s mode of order 6 is gone at order 7). ASSUMPTION of the cut-off, with that
    evidence.
    """
    poles = np.asarray(poles)
    return poles[np.abs(poles) * transit_time <= order]


def pade_convergence(trim: TrimPoint, orders=(1, 2, 3, 4, 6, 8), jacobians: CoreJacobians | None = None,
                     frequency_limit: float | None = None):
    """Rightmost open- and closed-loop poles [1/s] against the Pade order.

    Only poles with |s| <= ``frequency_limit`` [rad/s] count (default ``DEFAULT_PADE_ORDER / tau``,
    :func:`resolved_poles`), the same limit for every order.

    Returns
    -------
    pandas.DataFrame
        ``pade_order``, ``open_loop_max_real [1/s]``, ``closed_loop_max_real [1/s]``.
    """
    import control as ct
    import pandas as pd

    jac = jacobians or TrimLinearisation(trim).jacobians()
    gain = stabilizer_gain(trim)
    limit = DEFAULT_PADE_ORDER / trim.transit_time if frequency_limit is None else float(frequency_limit)
    rows = []
    for order in orders:
        plant = longitudinal_system(trim, order, jac)
        open_poles = ct.poles(plant)
        closed_poles = ct.poles(closed_loop(plant, gain))
        rows.append({"pade_order": order,
                     "open_loop_max_real [1/s]": float(np.max(open_poles[np.abs(open_poles) <= limit].real)),
                     "closed_loop_max_real [1/s]": float(np.max(closed_poles[np.abs(closed_poles) <= limit].real))})
    return pd.DataFrame(rows)


#: Gains k1, k2, k3 tried by :func:`gain_study` [1] (the paper's 2, 5, 10 are among them).
GAIN_STUDY_VALUES = (0.0, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0)


def gain_study(trim: TrimPoint, values=GAIN_STUDY_VALUES, order: int = DEFAULT_PADE_ORDER,
               jacobians: CoreJacobians | None = None):
    """Rightmost closed-loop pole for every (k1, k2, k3) of ``values`` with the structure of law (16)/(17).

    The law's sign (16 or 17) and units are those of ``trim.stabilizer``; only the gains change.

    Returns
    -------
    pandas.DataFrame
        Columns ``k1``, ``k2``, ``k3``, ``closed_loop_max_real [1/s]``, sorted by the last.
    """
    import itertools

    import pandas as pd

    plant = longitudinal_system(trim, order, jacobians or TrimLinearisation(trim).jacobians())
    a, b, c = plant.A, plant.B, plant.C
    if np.max(np.abs(plant.D)) != 0.0:
        raise ParameterError("linear.gain_study: the plant has a direct feedthrough; expected none")
    base = trim.stabilizer
    rows = []
    for k1, k2, k3 in itertools.product(values, values, values):
        law = DepthStabilizer(base.delta_z_balanced, base.pitch_balanced, k1, k2, k3, base.law, base.reference_length)
        gain = stabilizer_gain(_with_stabilizer(trim, law))
        rows.append({"k1": k1, "k2": k2, "k3": k3,
                     "closed_loop_max_real [1/s]": float(np.max(np.linalg.eigvals(a + b @ gain @ c).real))})
    return pd.DataFrame(rows).sort_values("closed_loop_max_real [1/s]", ignore_index=True)


def _with_stabilizer(trim: TrimPoint, stabilizer: DepthStabilizer) -> TrimPoint:
    from dataclasses import replace

    return replace(trim, stabilizer=stabilizer)


# ------------------------------------------------------------------------------------------------
# the linear model against the nonlinear simulation
# ------------------------------------------------------------------------------------------------
def core_state_index(system, name: str) -> int:
    """Index of the core state ``name`` (:data:`STATES`) among the states of an interconnected system."""
    labels = list(system.state_labels)
    matches = [k for k, label in enumerate(labels) if label == name or label.endswith(f"_core_{name}")]
    if len(matches) != 1:
        raise ParameterError(f"linear.core_state_index: name = {name!r} is not a core state of {system.name!r} "
                             f"(states: {labels[:8]} ...)")
    return matches[0]


def perturbation_response(cone_angle_deg: float = 40.0, pitch_rate_perturbation: float = 0.01,
                          duration: float = 0.15, closed_loop_law: bool = False,
                          order: int = DEFAULT_PADE_ORDER, internal_step: float | None = None,
                          gas: str = "frozen"):
    """Response to a pitch-rate perturbation: the nonlinear ``Simulation`` against the linear model.

    Two nonlinear runs start from the balance, one with ``dpsi/dt`` raised by
    ``pitch_rate_perturbation`` [rad/s]; their difference (which cancels, to first order, the slow
    drift of the time-stepped model away from the trim) is compared with the linear model's initial
    response (core state perturbed, Pade states zero = the cavity history of the trim). Both runs
    use the true unsteady cavity of ``cavity_unsteady``; the cavity gas is ``gas`` in both the runs and the
    linear model (:func:`_prescribed_pressure_run`, the model option ``cavity_pressure_mode``): by default p_c
    frozen at the trim's (the linearisation's default assumption); ``"balance"``, the plain model's own gas
    balance against :func:`analyse` with ``gas = "balance"`` (gas states zero: the start's gas, whose slight
    supply/leakage imbalance the difference of the two runs cancels to first order).

    Parameters
    ----------
    cone_angle_deg : float
        beta_n [deg].
    pitch_rate_perturbation : float
        [rad/s].
    duration : float
        [s]; the runs are stopped there (keep it short: the open loop is unstable).
    closed_loop_law : bool
        With law (16)/(17) on (``autopilot``) instead of delta_z held at delta_z*.
    order : int
        Pade order of the linear model.
    internal_step : float, optional
        Internal step of the simulation [s] (default: the interface's). The smaller the step, the
        closer the nonlinear difference to the linear model (docs/linearisation.md, section 4).
    gas : str
        ``"frozen"``, ``"equilibrium"`` or ``"balance"`` (:data:`RUN_PRESSURE_MODES`).

    Returns
    -------
    pandas.DataFrame
        Columns ``time [s]``, ``nonlinear height [m]``, ``linear height [m]``, ``nonlinear pitch [rad]``,
        ``linear pitch [rad]``, ``nonlinear pitch_rate [rad/s]``, ``linear pitch_rate [rad/s]``,
        ``base planing_force [N]`` (the unperturbed run's; 0 means contact lost).
    """
    import pandas as pd

    check_range("duration", duration, 0.0, 2.0, "linear.perturbation_response", "s", low_inclusive=False)
    parameters = {} if internal_step is None else {"internal_step": float(internal_step)}
    trim = trim_point(cone_angle_deg, parameters)
    run_parameters = {**parameters, "autopilot": bool(closed_loop_law)}
    inputs = {"cone_angle": float(cone_angle_deg)}
    result = analyse(trim, order, gas=gas)
    system = closed_loop(result.longitudinal, result.gain) if closed_loop_law else result.longitudinal
    base, difference, linear = _perturbed_runs(trim, system, run_parameters, inputs, pitch_rate_perturbation,
                                               duration, gas)
    return pd.DataFrame({
        "time [s]": base[:, 0],
        "nonlinear height [m]": difference[:, 1], "linear height [m]": linear[0],
        "nonlinear pitch [rad]": difference[:, 2], "linear pitch [rad]": linear[2],
        "nonlinear pitch_rate [rad/s]": difference[:, 3], "linear pitch_rate [rad/s]": linear[3],
        "base planing_force [N]": base[:, 4],
    })


def _perturbed_runs(trim: TrimPoint, system, parameters: dict, inputs: dict, pitch_rate_perturbation: float,
                    duration: float, gas: str = "frozen"):
    """``(base rows, nonlinear difference rows, linear outputs)`` of a pitch-rate perturbation.

    Two :func:`_prescribed_pressure_run` runs (unperturbed, perturbed) and the initial response of the
    linear ``system`` (core pitch rate perturbed, Pade states zero) at the same times; the linear
    outputs are those of ``system`` (rows), one column per run row.
    """
    import control as ct

    base = _prescribed_pressure_run(trim, parameters, inputs, 0.0, duration, gas)
    perturbed = _prescribed_pressure_run(trim, parameters, inputs, pitch_rate_perturbation, duration, gas)
    x0 = np.zeros(system.nstates)
    x0[core_state_index(system, "pitch_rate")] = pitch_rate_perturbation
    times = np.concatenate([[0.0], base[:, 0]])
    linear = ct.initial_response(system, T=times, X0=x0).outputs[:, 1:]
    return base, perturbed - base, linear


def _prescribed_pressure_run(trim: TrimPoint, parameters: dict, inputs: dict, pitch_rate_perturbation: float,
                             duration: float, gas: str = "frozen"):
    """Rows (time, height deviation, pitch deviation, dpsi/dt, planing force) of one nonlinear run.

    ``Simulation.from_parameters(parameters)`` with ``inputs``, started as it starts itself (the
    balance, or the rig at its initial pitch), the pitch rate raised by ``pitch_rate_perturbation``
    [rad/s]; with the autopilot off and a balance, delta_z is held at delta_z*. On the rig the
    mass centre's velocity is kept on the pivot constraint ``v = v_pivot + omega x d``. ``gas``: the
    cavity pressure of the run, as the linearisation's limits (:meth:`TrimLinearisation.cavity_pressure`),
    through the model option ``cavity_pressure_mode`` (:data:`RUN_PRESSURE_MODES`): ``"frozen"``, p_c held at
    the run's start (the trim's p_c: identical on the rig, to 1e-10 relative for the vehicle, whose balance
    lays its p_c at the same sigma0 and depth); ``"equilibrium"``, the p_c holding sigma0 at the
    cavitator's current depth at every step (the time loop then integrates each section's expansion
    against it); ``"balance"``: the model's own gas balance.
    """
    from supercav_fmu.frames import euler_from_quaternion
    from supercav_fmu.simulation import Simulation

    if gas not in RUN_PRESSURE_MODES:
        raise ParameterError(f"linear._prescribed_pressure_run: gas = {gas!r} is not one of "
                             f"{list(TrimLinearisation.GAS_MODELS)}")
    sim = Simulation.from_parameters({**parameters, "cavity_pressure_mode": RUN_PRESSURE_MODES[gas]})
    sim.set_inputs(inputs)
    sim.initialize()
    if not sim.settings.autopilot and sim.balance is not None:
        sim.set_inputs({"delta_z": math.degrees(sim.balance.delta_z)})
    sim.seed_pitch_rate(pitch_rate_perturbation)  # on the rig: on the pivot constraint
    rows = []
    for _ in range(int(round(duration / sim.settings.internal_step))):
        sim.step()
        state = sim.state
        pitch = euler_from_quaternion(state[ATTITUDE])[1]
        rows.append((sim.time, float(state[1]) + sim.initial_depth, pitch - trim.pitch,
                     float(state[ANGULAR_VELOCITY_B][2]),
                     float(sim.current_loads().planing_force)))
    return np.array(rows)


# ------------------------------------------------------------------------------------------------
# control effectiveness against the cone angle
# ------------------------------------------------------------------------------------------------
def control_effectiveness(cone_angles, reference: TrimPoint, pitch: float | None = None,
                          delta_step: float = 1e-5):
    """d(pitching moment)/d(delta_z) [N m/rad] and d(vertical force)/d(delta_z) [N/rad] against beta_n.

    The cavity is frozen (the instantaneous effect of the rotary angle); each cone angle gets its
    cavitator sized to the vehicle's equivalent disk (eq. 5), at the reference trim's speed, depth,
    sigma and cavity section spacing, delta_z = 0 and pitch ``pitch`` (default the reference
    trim's psi*). The cavity (eqs. 6-10) is laid for each cone angle at that state.

    Parameters
    ----------
    cone_angles : array_like
        beta_n [rad], within [30, 180] deg.
    reference : TrimPoint
    pitch : float, optional
        [rad].

    Returns
    -------
    (moment, force) : ndarray, ndarray
    """
    where = "linear.control_effectiveness"
    base = reference.dynamics
    vehicle = base.vehicle
    pitch = reference.pitch if pitch is None else pitch
    state = level_state(reference.depth, reference.speed, pitch)
    moment, force = [], []
    for cone_angle in np.atleast_1d(np.asarray(cone_angles, dtype=float)):
        check_range("cone_angle", cone_angle, math.radians(30.0) - 1e-12, math.pi + 1e-12, where, "rad")
        diameter = float(base_diameter_for_equivalent_disk(vehicle.equivalent_disk_diameter, cone_angle))
        dynamics = base.with_cavitator(Cavitator(diameter, cone_angle, on_out_of_range="clip"))
        cavity, pressure = dynamics.steady_cavity(state, Controls(cone_angle=cone_angle), reference.sigma,
                                                  reference.spacing)
        plus = dynamics.loads(state, Controls(delta_z=delta_step, cone_angle=cone_angle), cavity, pressure)
        minus = dynamics.loads(state, Controls(delta_z=-delta_step, cone_angle=cone_angle), cavity, pressure)
        moment.append((plus.moment_body[2] - minus.moment_body[2]) / (2 * delta_step))
        force.append((plus.force_earth[1] - minus.force_earth[1]) / (2 * delta_step))
    return np.array(moment), np.array(force)


def effectiveness_root(cone_angles, moment) -> float:
    """Cone angle [rad] where the moment effectiveness changes sign (linear interpolation on the grid).

    Raises
    ------
    ParameterError
        When it does not change sign exactly once on the grid.
    """
    cone_angles, moment = np.asarray(cone_angles, dtype=float), np.asarray(moment, dtype=float)
    changes = np.nonzero(np.sign(moment[:-1]) * np.sign(moment[1:]) < 0.0)[0]
    if len(changes) != 1:
        raise ParameterError(f"linear.effectiveness_root: the effectiveness changes sign {len(changes)} times "
                             f"on the grid [{math.degrees(cone_angles[0]):.2f}, {math.degrees(cone_angles[-1]):.2f}] deg "
                             f"(expected exactly 1)")
    k = int(changes[0])
    a, b = cone_angles[k], cone_angles[k + 1]
    return float(a - moment[k] * (b - a) / (moment[k + 1] - moment[k]))


# ------------------------------------------------------------------------------------------------
# trims of Table 3 (cached: one balance costs about 0.5 s)
# ------------------------------------------------------------------------------------------------
@lru_cache(maxsize=None)
def cached_trim(cone_angle_deg: float) -> TrimPoint | None:
    """:func:`trim_point` of the default vehicle, or None when no balance exists (cached)."""
    try:
        return trim_point(cone_angle_deg)
    except BalanceError:
        return None


@lru_cache(maxsize=None)
def cached_analysis(cone_angle_deg: float, order: int = DEFAULT_PADE_ORDER, gas: str = "frozen") -> TrimAnalysis | None:
    """:func:`analyse` of :func:`cached_trim` with the cavity ``gas`` (None without balance)."""
    trim = cached_trim(cone_angle_deg)
    return None if trim is None else analyse(trim, order, gas=gas)


def equilibrium_residual(trim: TrimPoint) -> float:
    """Largest |dx/dt| component of the core at the trim, in each state's SI unit per second (m/s, m/s^2, rad/s or
    rad/s^2): ~0 at a true balance."""
    x_dot, _ = TrimLinearisation(trim).evaluate(np.zeros(len(STATES)), np.zeros(len(INPUTS)), np.zeros(len(SIGNALS)))
    return float(np.max(np.abs(x_dot)))


def results_table(analyses: dict):
    """One row per cone angle [deg]: trim, poles, margins, effectiveness (display units).

    The report prints it and writes it as ``linear_points.csv`` (:func:`run`). Beside python-control's gain and
    phase margins (:func:`_table_margins`) every gain crossover of the exact-delay loop with its phase margin and
    delay margin, and the loop's delay margin [ms] (:func:`_table_delay_margins`; no paper value, no check)."""
    import pandas as pd

    rows = []
    for beta, result in analyses.items():
        if result is None:
            rows.append({"beta_n [deg]": beta, "balance": "none"})
            continue
        trim = result.trim
        rows.append({
            "beta_n [deg]": beta, "balance": "yes" + (" (extrapolated eq. 1)" if trim.extrapolated else ""),
            "delta_z* [deg]": math.degrees(trim.delta_z), "psi* [deg]": math.degrees(trim.pitch),
            "law": trim.stabilizer.law, "tau [ms]": 1e3 * trim.transit_time,
            "depth modes open loop [1/s]": _pole_text(result.open_loop_depth_poles),
            "depth modes closed loop [1/s]": _pole_text(result.closed_loop_depth_poles),
            "open-loop max Re, exact-delay roots [1/s]": _max_real(result.open_loop_roots),
            "closed-loop max Re, exact-delay roots [1/s]": _max_real(result.closed_loop_roots),
            "roots Re > 0, open loop: confirmed / argument principle": _root_count_text(
                result.open_loop_roots, result.open_loop_root_count),
            "roots Re > 0, closed loop: confirmed / argument principle": _root_count_text(
                result.closed_loop_roots, result.closed_loop_root_count),
            **_table_margins(result),
            **_table_delay_margins(result),
            "depth-loop gain margin [1]": result.depth_gain_margin,
            "depth-loop phase margin [deg]": result.depth_phase_margin,
            "depth-loop stable gain factors [1]": "%.4g - %.4g" % result.depth_stable_gains,
            "dM/d(delta_z) [kN m/rad]": 1e-3 * result.moment_effectiveness,
            "dF_y/d(delta_z) [kN/rad]": 1e-3 * result.force_effectiveness,
            "lateral max Re [1/s]": float(np.max(result.lateral_poles.real)),
            "trim residual max|dx/dt| [SI]": equilibrium_residual(trim),
        })
    return pd.DataFrame(rows)


# ------------------------------------------------------------------------------------------------
# the towing-tank rig (paper section 10): trim about the pivot and its linearisation
# ------------------------------------------------------------------------------------------------
#: States of the rig core (deviations from the rig trim): pitch psi - psi* [rad], pitch rate [rad/s].
RIG_STATES = ("pitch", "pitch_rate")
RIG_STATE_UNITS = ("rad", "rad/s")
#: The rig's block of the core: pitch and pitch rate, input delta_z, the three vertical-plane signals.
RIG_PITCH = {"state_names": RIG_STATES, "states": (0, 1), "inputs": (0,), "signals": (0, 1, 2)}
#: Central-difference steps of the rig core: the vehicle's pitch and pitch-rate steps (transom
#: displacement 0.6 m x 1e-5 rad = 6e-6 m), the vehicle's input and delayed-signal steps.
RIG_STEPS = {"states": (DEFAULT_STEPS["states"][2], DEFAULT_STEPS["states"][3]),
             "inputs": DEFAULT_STEPS["inputs"], "delayed": DEFAULT_STEPS["delayed"]}
#: Wall of the rig trims: name -> ``Loads.wall_contact`` code (0 none, 1 lower wall, 2 upper wall).
RIG_CONTACTS = {"upper": 2, "lower": 1, "free": 0}
#: Pitch range [rad] and grid step [rad] of the scan for rig equilibria (CHOICE: beyond +/-10 deg
#: the transom is more than a body diameter into the tank cavity's wall at 7-10 m/s, where the
#: simulation stops "afterbody out of the cavity"; 0.25 deg is a tenth of the 2.7 deg band in which
#: the tail crosses the cavity, docs/rig-runs.md).
RIG_PITCH_SCAN = (math.radians(-15.0), math.radians(10.0))
RIG_PITCH_SCAN_STEP = math.radians(0.25)
#: Largest |d omega/dt| [rad/s^2] accepted at a root of the pivot moment: a sign change across a
#: jump of the planing force at first contact is not an equilibrium (the moment curve is discontinuous there).
RIG_TRIM_TOLERANCE = 1e-6


class RigTrimError(BalanceError):
    """No equilibrium of the rig's pivot moment with the requested wall contact."""


@dataclass
class RigTrimPoint(TrimPoint):
    """An equilibrium of the pitch-free rig: zero moment about the pivot (paper section 10, Fig. 14).

    The fields of :class:`TrimPoint` with ``depth`` the pivot's depth (the tank's immersion H),
    ``speed`` the towing speed, ``delta_z`` the fixed rotary angle of the cavitator adapter, and
    ``stabilizer`` None (the rig is not controlled). Further:

    Attributes
    ----------
    pivot_body : ndarray (3,)
        Pivot relative to the mass centre in body axes [m] (``Simulation.pivot_body``).
    contact : str
        "upper", "lower" or "free" (:data:`RIG_CONTACTS`).
    pivot_inertia : float
        I_zz + m |d|^2 about the pivot [kg m^2].
    stiffness : float
        Slope of the steady pivot acceleration against pitch at the trim, d(d omega/dt)/d psi by
        central differences of :class:`RigMomentCurve` [1/s^2] (negative: statically restoring).
    """

    pivot_body: np.ndarray = None
    contact: str = "upper"
    pivot_inertia: float = math.nan
    stiffness: float = math.nan

    @property
    def state(self) -> np.ndarray:
        """Rigid-body state (13,) of the trim: the pivot at depth H, the mass centre hanging on it."""
        return pivot_state(self.depth, self.speed, self.pitch, self.pivot_body)


def check_rig_arguments(speed, cone_angle_deg, delta_z_deg, where):
    """Refuse a towing speed [m/s] outside the tank's, a cone angle outside 30-180 deg or a rotary angle outside
    +/-20 deg (``where`` in the message)."""
    from .tank_data import load_tank_test

    speeds = load_tank_test().conditions.towing_speed
    check_range("speed", speed, speeds.low, speeds.high, where, "m/s (paper section 2: the tank's towing speeds)")
    check_range("cone_angle_deg", cone_angle_deg, 30.0, 180.0, where, "deg")
    check_range("delta_z_deg", delta_z_deg, -20.0, 20.0, where, "deg")


@dataclass(frozen=True)
class RigEquilibrium:
    """One root of the pivot moment: pitch [rad], wall contact (name) and stiffness [1/s^2]."""

    pitch: float
    contact: str
    stiffness: float


class RigMomentCurve:
    """Steady pivot acceleration of the rig against pitch, each point with its own steady tank cavity.

    At pitch psi (pitch rate zero) the model is laid in the developed steady cavity of the towed
    motion (``VehicleDynamics.steady_cavity``: eqs. 6-10 with the buoyancy rise of eq. 10, at the
    gas equilibrium sigma0 of the supplied Q_in at the cavitator, or, vented, the sigma of p_c = p_atm at the
    cavitator's depth at that pitch: ``Simulation.start_sigma``), exactly as
    ``Simulation.initialize`` lays it for a run started at ``initial_pitch = psi``; the loads give
    ``d omega/dt`` about the pivot (``VehicleDynamics.pivot_derivative``).
    """

    def __init__(self, sim, delta_z: float):
        self.sim = sim
        self.dynamics = sim.dynamics
        self.controls = Controls(delta_z=float(delta_z), cone_angle=sim.initial_cone_angle)

    def state(self, pitch: float) -> np.ndarray:
        """Rigid-body state at rest in pitch ``pitch`` [rad] on the pivot."""
        sim = self.sim
        return pivot_state(sim.initial_depth, sim.initial_speed, pitch, sim.pivot_body)

    def evaluate(self, pitch: float):
        """``(d omega/dt [rad/s^2], loads, cavity, p_c)`` at ``pitch``; nan when a load law leaves its range."""
        state = self.state(pitch)
        try:
            cavity, pressure = self.dynamics.steady_cavity(state, self.controls, self.sim.start_sigma(state),
                                                           self.sim.spacing)
            loads = self.dynamics.loads(state, self.controls, cavity, pressure)
        except ParameterError:
            return math.nan, None, None, math.nan
        return float(self.dynamics.pivot_derivative(state, loads, self.sim.pivot_body)[12]), loads, cavity, pressure

    def acceleration(self, pitch: float) -> float:
        return self.evaluate(pitch)[0]

    def equilibria(self, pitch_range=RIG_PITCH_SCAN, step=RIG_PITCH_SCAN_STEP) -> list[RigEquilibrium]:
        """Every root of the pivot moment on the scan (each sign change refined by Brent's method).

        A sign change across a jump of the moment (first contact of the transom) is rejected by
        :data:`RIG_TRIM_TOLERANCE`; so is a bracket with a point outside the load laws' range.
        """
        from scipy.optimize import brentq

        grid = np.arange(pitch_range[0], pitch_range[1] + 0.5 * step, step)
        values = np.array([self.acceleration(p) for p in grid])
        found = []
        for k in np.nonzero(np.sign(values[:-1]) * np.sign(values[1:]) < 0.0)[0]:
            a, b = float(grid[k]), float(grid[k + 1])
            root = brentq(self.acceleration, a, b, xtol=1e-13, rtol=1e-13, maxiter=200)
            value, loads, _, _ = self.evaluate(root)
            if loads is None or not abs(value) < RIG_TRIM_TOLERANCE:
                continue
            names = {code: name for name, code in RIG_CONTACTS.items()}
            h = RIG_STEPS["states"][0]
            stiffness = (self.acceleration(root + h) - self.acceleration(root - h)) / (2.0 * h)
            found.append(RigEquilibrium(root, names.get(int(loads.wall_contact), "elsewhere"), float(stiffness)))
        return found


def rig_trim_point(speed: float = 8.5, cone_angle_deg: float = 40.0, contact: str = "upper",
                   delta_z_deg: float = 0.0, overrides: dict | None = None) -> RigTrimPoint:
    """The rig's equilibrium pitch with the tail on ``contact`` at a towing speed and cone angle.

    Parameters
    ----------
    speed : float
        Towing speed [m/s], within the tank's 7-10 m/s (paper section 2).
    cone_angle_deg : float
        beta_n [deg], 30-180 (the tank's cones: 40, 60, 120).
    contact : str
        "upper" (tail planing on the upper wall, nose down: the earlier default rig's trims at delta_z = 0,
        docs/rig-runs.md section 4), "lower" (the default rig's, section 21), or "free" (no wall contact).
    delta_z_deg : float
        The fixed rotary angle of the cavitator adapter [deg] (tank: 0, +/-7.5, +/-14).
    overrides : dict, optional
        Further interface parameters for :func:`validation.rig.rig_parameters` (studies).

    The rig is ``validation.rig``'s (``tank_data/rig_assumptions.toml``, ALL ASSUMED, and the tank
    conditions of ``tank_test.toml``). When several equilibria have that contact, the statically
    restoring one nearest to zero pitch is taken.

    Raises
    ------
    ParameterError
        Speed, cone angle, rotary angle or contact out of range.
    RigTrimError
        No equilibrium with that contact in the scanned pitch range (the message lists those found).
    """
    where = "linear.rig_trim_point"
    check_rig_arguments(speed, cone_angle_deg, delta_z_deg, where)
    if contact not in RIG_CONTACTS:
        raise ParameterError(f"{where}: contact = {contact!r} is not one of {list(RIG_CONTACTS)}")
    from .rig import MapCase, case_simulation

    sim = case_simulation(MapCase(0.0, speed, cone_angle_deg, delta_z_deg), **(overrides or {}))
    curve = RigMomentCurve(sim, math.radians(delta_z_deg))
    equilibria = curve.equilibria()
    matching = [e for e in equilibria if e.contact == contact]
    if not matching:
        found = ", ".join(f"{math.degrees(e.pitch):+.3f} deg ({e.contact})" for e in equilibria) or "none"
        raise RigTrimError(
            f"{where}: no rig equilibrium with contact {contact!r} at V = {speed:g} m/s, beta_n = "
            f"{cone_angle_deg:g} deg, delta_z = {delta_z_deg:g} deg in pitch "
            f"[{math.degrees(RIG_PITCH_SCAN[0]):g}, {math.degrees(RIG_PITCH_SCAN[1]):g}] deg "
            f"(equilibria found: {found})")
    chosen = min(matching, key=lambda e: (e.stiffness >= 0.0, abs(e.pitch)))
    _, loads, _, pressure = curve.evaluate(chosen.pitch)
    c_y, direction = sim.dynamics.cavity_lift_input(loads)
    return RigTrimPoint(
        cone_angle=sim.initial_cone_angle, dynamics=sim.dynamics, delta_z=math.radians(delta_z_deg),
        pitch=chosen.pitch, speed=sim.initial_speed, depth=sim.initial_depth,
        sigma=sim.start_sigma(curve.state(chosen.pitch)), spacing=sim.spacing, cavity_pressure=pressure,
        lift_vector=c_y * np.asarray(direction, dtype=float), stabilizer=None, pivot_body=np.asarray(sim.pivot_body, dtype=float).copy(), contact=contact,
        pivot_inertia=sim.dynamics.pivot_inertia(sim.pivot_body),
        stiffness=chosen.stiffness)


class RigLinearisation(TrimLinearisation):
    """The nonlinear core of the rig at a :class:`RigTrimPoint`: pitch about the pivot only.

    The same delayed-cavity construction as the vehicle's (:meth:`TrimLinearisation.delayed_cavity`:
    the cavity at the transom laid from the cavitator signals tau ago, each through a Pade delay);
    the rigid body is the rig's constraint (``VehicleDynamics.pivot_derivative``): states
    :data:`RIG_STATES`, the pivot towed at constant velocity, roll and yaw locked.
    """

    state_names = RIG_STATES
    default_steps = RIG_STEPS

    def rigid_state(self, x) -> np.ndarray:
        """Rigid-body state (13,) on the pivot at pitch psi* + x[0], pitch rate x[1]."""
        trim = self.trim
        pitch, pitch_rate = (float(value) for value in x)
        return pivot_state(trim.depth, trim.speed, trim.pitch + pitch, trim.pivot_body, pitch_rate)

    def state_derivative(self, x, state, loads) -> np.ndarray:
        """(d psi/dt, d omega/dt) about the pivot."""
        return np.array([float(x[1]), float(self.dynamics.pivot_derivative(state, loads, self.trim.pivot_body)[12])])


def rig_system(trim: RigTrimPoint, order: int = DEFAULT_PADE_ORDER, jacobians: CoreJacobians | None = None,
               gas_case=None, cell_order: int | None = None, cell_phase: float | None = None):
    """The rig plant delta_z -> (pitch, pitch_rate), ``ct.StateSpace`` (core + Pade delays).

    With ``jacobians.gas`` (``gas = "balance"``) the core's :data:`GAS_INPUTS` are closed through
    :func:`gas_balance_system` of ``gas_case`` (a ``cavity_breathing.BreathingCase``, default
    :func:`rig_breathing_case` of the trim) with its memory-line settings ``cell_order``, ``cell_phase``.
    """
    jac = jacobians or RigLinearisation(trim).jacobians()
    if jac.gas is not None and gas_case is None:
        gas_case = rig_breathing_case(trim)
    return _gas_closed_subsystem(jac, trim, order, RIG_PITCH, "rig", gas_case, cell_order, cell_phase)


def rig_breathing_case(trim: RigTrimPoint):
    """``cavity_breathing.BreathingCase`` of the rig's time loop started at the trim (``validation.breathing``).

    The rig ``Simulation`` initialised at psi* (its laid steady cavity and gas equilibrium, as the runs of
    :func:`rig_perturbation_response` start): closure age T, birth speed, free volume W, p_g, the leakage
    law's derivatives at the cavitator's sigma, the polytropic exponent.
    """
    from .breathing import breathing_case
    from .rig import MapCase, case_simulation

    sim = case_simulation(MapCase(math.degrees(trim.pitch), trim.speed, math.degrees(trim.cone_angle),
                                  math.degrees(trim.delta_z)))
    return breathing_case(sim)


def gas_balance_system(trim: TrimPoint, case, cell_order: int | None = None, cell_phase: float | None = None):
    """The model's gas balance linearised: cavitator height -> :data:`GAS_INPUTS`, ``ct.StateSpace``.

    Derived here from the laws of ``ventilation`` and ``cavity_unsteady`` (the breathing theory of
    ``cavity_breathing``, docs/rig-runs.md section 12, with the cavitator's depth added). States: the gas
    content ``M = W dm/m = dW + W dp_c / (n p_g)`` [m^3] (isothermal/polytropic gas, ``ln m = ln W + ln p_g / n``)
    and two :class:`memory_line.MemoryLine` (ages 0..T, a node at the transom's tau) carrying dp_c and the
    cavitator height dy:

    * ``dM/dt = -dQ_out = -dQ/dp_c dp_c + dQ/dp_inf rho g dy - dQ/dW_c dW`` (supply Q_in constant, referred
      to the cavity gas; the leakage at the cavitator's depth, where a height change dy moves p_inf by
      ``-rho g dy``; ``dQ/dp_inf`` = ``case.ambient_derivative``: ``-dQ/dp_c`` for a law of sigma =
      (p_inf - p_c) / q alone, the rig's twin vortex, so that dy acts as ``+rho g dy`` on p_c; the vehicle's
      re-entrant jet also through sigma_v, ``cavity_breathing.reentrant_jet_ambient_derivative``);
    * ``dp_c = (n p_g / W) (M - dW)``;
    * ``dW = G(s) dp_c + V k g integral_0^T (a^2 / 2) dy(t - a) da``: the sections' response to the p_c
      history (``cavity_breathing.section_volume_response``) and to their birth depth (the section law's
      forcing ``k g dy_birth`` is constant over a section's life; derived here);
    * outputs dp_c, ``dS_t = (k / rho) E(tau, s) dp_c``, ``(k / rho) tau dp_c(t - tau)``, ``dp_c(t - tau)``
      (the p_c of the transom section's birth: its birth sigma, :func:`_add_birth_sigma`) and its time
      derivative, ``c (A z + B dy)`` of that output's row ``c`` (the one output with a feedthrough of dy;
      no algebraic loop, the core's gas inputs act on its state derivative only).

    Neglected (first order, stated in docs/linearisation.md section 6): the change of the body volume
    inside the cavity with pitch (the tail's immersion, mm against the 0.12 m body); the moving closure
    (at S = 0, second order); the section spacing's change with the path angle (second order); the
    birth depth of a section taken at the cavitator (it is born x_1 = D_n behind it).

    Parameters
    ----------
    trim : TrimPoint
        For tau (the transom section's age) [s].
    case : cavity_breathing.BreathingCase
        T, V, W, p_g, leakage derivatives, rho, n (:func:`rig_breathing_case`, :func:`vehicle_breathing_case`).
    cell_order, cell_phase : optional
        Pade order of each age cell and the largest |s| Delta at the highest frequency resolved,
        ``max(2.5 omega_0, 3 pi / T)`` (that of ``cavity_breathing.breathing_eigenvalues``)
        (defaults :data:`memory_line.DEFAULT_CELL_ORDER`, :data:`memory_line.DEFAULT_CELL_PHASE`).
    """
    import control as ct

    from supercav_fmu.cavity_breathing import lumped_angular_frequency
    from supercav_fmu.cavity_steady import SECTION_EXPANSION_CONSTANT

    from . import memory_line

    k, rho, gravity = SECTION_EXPANSION_CONSTANT, case.density, float(trim.dynamics.water.gravity)
    tau, lifetime = float(trim.transit_time), float(case.lifetime)
    if not 0.0 < tau < lifetime:
        raise ParameterError(f"linear.gas_balance_system: tau = {tau!r} s is not inside the cavity's life T = {lifetime!r} s")
    if case.body_area_at_closure > 0.0:
        raise ParameterError("linear.gas_balance_system: the cavity closes on the body (the length term of "
                             "cavity_breathing is not represented here)")
    highest = max(2.5 * lumped_angular_frequency(case), 3.0 * math.pi / lifetime)
    nodes = memory_line.cell_nodes((tau, lifetime), highest,
                                   memory_line.DEFAULT_CELL_PHASE if cell_phase is None else cell_phase)
    order = memory_line.DEFAULT_CELL_ORDER if cell_order is None else int(cell_order)
    p_line, y_line = memory_line.MemoryLine(nodes, order), memory_line.MemoryLine(nodes, order)
    n_p, n_y = p_line.state_count, y_line.state_count
    n = 1 + n_p + n_y
    volume_p = np.zeros(n)  # dW = volume_p @ z (strictly proper)
    volume_p[1:1 + n_p] = (k * case.speed / rho) * p_line.convolution(memory_line.volume_weight(lifetime), lifetime)
    volume_p[1 + n_p:] = (case.speed * k * gravity) * y_line.convolution(memory_line.birth_depth_weight, lifetime)
    stiffness = case.polytropic_exponent * case.gas_pressure / case.free_volume  # n p_g / W [Pa/m^3]
    pressure = -stiffness * volume_p
    pressure[0] += stiffness  # dp_c = pressure @ z
    A = np.zeros((n, n))
    B = np.zeros((n, 1))
    A[0] = -case.leakage_pressure_derivative * pressure - case.leakage_volume_derivative * volume_p
    B[0, 0] = case.ambient_derivative * rho * gravity  # dp_inf = -rho g dy
    A[1:1 + n_p, 1:1 + n_p] = p_line.A
    A[1:1 + n_p] += np.outer(p_line.B, pressure)
    A[1 + n_p:, 1 + n_p:] = y_line.A
    B[1 + n_p:, 0] = y_line.B
    area = np.zeros(n)
    area[1:1 + n_p] = (k / rho) * p_line.convolution(memory_line.section_weight, tau)
    delayed_row, delayed_direct = p_line.delayed(tau)
    slope = delayed_direct * pressure
    slope[1:1 + n_p] += delayed_row
    birth = slope.copy()  # dp_c(t - tau)
    slope *= k * tau / rho
    # d/dt dp_c(t - tau) of the realisation itself: birth (A z + B dy)
    states = ["gas_content"] + [f"pressure_line_{j}" for j in range(n_p)] + [f"height_line_{j}" for j in range(n_y)]
    C = np.vstack([pressure, area, slope, birth, birth @ A])
    D = np.zeros((len(GAS_INPUTS), 1))
    D[4, 0] = float(birth @ B[:, 0])
    return ct.ss(A, B, C, D, states=states, inputs=[SIGNALS[0]], outputs=list(GAS_INPUTS), name="gas_balance")


#: |s a| below which :func:`age_moments` sums the power series (above it: the upward recursion, whose
#: error grows by at most k / |s a| <= 4 per step there; the series' 40 terms are exact to round-off below 1).
AGE_MOMENT_SERIES_LIMIT = 1.0


def age_moments(s: complex, age: float, count: int = 5) -> np.ndarray:
    """``I_k(s) = integral_0^age r^k exp(-s r) dr``, k = 0 .. count - 1 [s^(k+1)] (derived here).

    The exact kernels of the memory line (:mod:`validation.memory_line`: its weights are polynomials of
    degree <= 2 in the age r), and their s-derivatives, ``dI_k/ds = -I_(k+1)``. Power series
    ``I_k = age^(k+1) sum_j (-z)^j / (j! (k + j + 1))``, ``z = s age``, for ``|z| <`` :data:`AGE_MOMENT_SERIES_LIMIT`;
    otherwise ``I_0 = (1 - exp(-z)) / s``, ``I_k = (k I_(k-1) - age^k exp(-z)) / s``.

    Parameters
    ----------
    s : complex
        Laplace variable [1/s].
    age : float
        Upper end of the age interval [s], > 0.
    count : int
        Number of moments.
    """
    s = complex(s)
    z = s * age
    moments = np.zeros(count, dtype=complex)
    if abs(z) < AGE_MOMENT_SERIES_LIMIT:
        j = np.arange(40)
        terms = (-z) ** j / np.cumprod(np.concatenate([[1.0], np.arange(1.0, 40.0)]))
        for k in range(count):
            moments[k] = age ** (k + 1) * np.sum(terms / (k + j + 1))
        return moments
    decay = np.exp(-z)
    moments[0] = (1.0 - decay) / s
    for k in range(1, count):
        moments[k] = (k * moments[k - 1] - age ** k * decay) / s
    return moments


@dataclass(frozen=True)
class GasBalanceResponse:
    """The linearised gas balance at one s, exactly (no memory line): ``dp_c = (numerator / denominator) dy``.

    ``denominator dp_c = numerator dy`` is the gas balance of :func:`gas_balance_system` with its
    convolutions taken exactly (:func:`age_moments`), dy the cavitator height [m]; ``outputs dp_c`` are the
    core's :data:`GAS_INPUTS`. Each with its derivative in s (``d_...``) for Newton's method.

    Attributes
    ----------
    outputs, d_outputs : ndarray (5,)
        :data:`GAS_INPUTS` per dp_c: ``(1, (k/rho) E(tau, s), (k/rho) tau exp(-s tau), exp(-s tau),
        s exp(-s tau))`` [1, m^2/Pa, m^2/(Pa s), 1, 1/s]; their s-derivatives [times s].
    numerator, d_numerator : complex
        ``-((s + dQ/dW) V k g Y(s) - dQ/dp_inf rho g)`` (``dQ/dp_inf = -dQ/dp_c`` for a law of sigma alone),
        ``Y(s) = integral_0^T (a^2/2) exp(-s a) da`` [m^2/s];
        its s-derivative [m^2].
    denominator, d_denominator : complex
        ``s / (n p_g / W) + (s + dQ/dW) G(s) + dQ/dp_c`` [m^3/(Pa s)] (``G`` =
        ``cavity_breathing.section_volume_response``; its zeros are the breathing eigenvalues of
        ``cavity_breathing.characteristic_function``); its s-derivative [m^3/Pa].
    """

    outputs: np.ndarray
    d_outputs: np.ndarray
    numerator: complex
    d_numerator: complex
    denominator: complex
    d_denominator: complex


def gas_balance_response(trim: TrimPoint, case, s: complex) -> GasBalanceResponse:
    """The exact transfer of :func:`gas_balance_system` at ``s`` [1/s] (its memory lines replaced by the
    kernels they approximate; derivation in :func:`gas_balance_system`).

    From ``dM/dt = -dQ/dp_c dp_c + dQ/dp_inf rho g dy - dQ/dW dW``, ``dp_c = (n p_g / W)(M - dW)`` and
    ``dW = G(s) dp_c + V k g Y(s) dy``: ``(s / (n p_g / W) + (s + dQ/dW) G + dQ/dp_c) dp_c =
    -((s + dQ/dW) V k g Y - dQ/dp_inf rho g) dy``; the outputs: ``dS_t = (k / rho) E(tau, s) dp_c`` with
    ``E(tau, s) = integral_0^tau a exp(-s a) da``, and ``dp_c(t - tau) = exp(-s tau) dp_c``.

    Parameters
    ----------
    trim : TrimPoint
        For tau [s] and g [m/s^2].
    case : cavity_breathing.BreathingCase
        The case of :func:`gas_balance_system` (:func:`rig_breathing_case`).
    s : complex
        [1/s].
    """
    from supercav_fmu.cavity_steady import SECTION_EXPANSION_CONSTANT

    s = complex(s)
    k, rho, gravity = SECTION_EXPANSION_CONSTANT, case.density, float(trim.dynamics.water.gravity)
    tau, lifetime, speed = float(trim.transit_time), float(case.lifetime), float(case.speed)
    life, transom = age_moments(s, lifetime), age_moments(s, tau)
    volume = k * speed / rho * (lifetime * life[1] - life[2])  # G(s) [m^3/Pa]
    d_volume = k * speed / rho * (-lifetime * life[2] + life[3])
    birth, d_birth = 0.5 * life[2], -0.5 * life[3]  # Y(s) [s^3]
    q_p, q_w = case.leakage_pressure_derivative, case.leakage_volume_derivative
    stiffness = case.polytropic_exponent * case.gas_pressure / case.free_volume  # n p_g / W [Pa/m^3]
    forcing = speed * k * gravity
    z = np.exp(-s * tau)
    return GasBalanceResponse(
        outputs=np.array([1.0, k / rho * transom[1], k / rho * tau * z, z, s * z]),
        d_outputs=np.array([0.0, -k / rho * transom[2], -k / rho * tau * tau * z, -tau * z, z - tau * s * z]),
        numerator=-((s + q_w) * forcing * birth - case.ambient_derivative * rho * gravity),
        d_numerator=-(forcing * birth + (s + q_w) * forcing * d_birth),
        denominator=s / stiffness + (s + q_w) * volume + q_p,
        d_denominator=1.0 / stiffness + volume + (s + q_w) * d_volume)


@dataclass
class RigAnalysis:
    """Linearised results at one rig trim (SI/radians)."""

    trim: RigTrimPoint
    jacobians: CoreJacobians
    order: int
    gas: str  # "frozen", "equilibrium" or "balance" (TrimLinearisation.GAS_MODELS)
    plant: object  # ct.StateSpace delta_z -> (pitch, pitch_rate)
    poles: np.ndarray  # [1/s], plant + Pade states
    pitch_transfer: object  # ct.TransferFunction delta_z -> pitch [rad/rad]; None with gas = "balance"
    gas_case: object = None  # cavity_breathing.BreathingCase of the gas balance (gas = "balance")

    @property
    def resolved_poles(self) -> np.ndarray:
        """Poles with |s| tau <= order (:func:`resolved_poles`; the rig's criterion until 2026-12-12)."""
        return resolved_poles(self.poles, self.trim.transit_time, self.order)

    @cached_property
    def _confirmation(self):
        delay = pade_delay(self.order)

        def pade(s):
            return retarded_matrix(*rig_delay_matrices(self), self.trim.transit_time, s, delay)

        # the gas balance's Pade model is the memory lines' cell chains: no Pade characteristic matrix
        return confirmed_roots(self.poles, lambda s: rig_characteristic_matrix(self, s),
                               None if self.gas == "balance" else pade)

    @cached_property
    def root_count(self):
        """Exact-delay roots with Re > 0 by the argument principle (:func:`rig_root_count`, a
        :class:`root_count.WindingCount`): the independent check of :attr:`roots`."""
        return rig_root_count(self)

    @property
    def root_count_mismatch(self) -> str:
        """'' when :attr:`root_count` agrees with the modes with Re > 0 (:func:`root_count_mismatch`)."""
        return root_count_mismatch(self.root_count, self.roots)

    @property
    def confirmed_poles(self) -> np.ndarray:
        """The Pade poles confirmed as roots with the exact delay (:func:`confirmed_roots`) [1/s]."""
        return self._confirmation[0]

    @property
    def roots(self) -> np.ndarray:
        """The modes: the exact-delay roots (:func:`rig_characteristic_matrix`) of :attr:`confirmed_poles`,
        whatever their |s| tau [1/s]."""
        return self._confirmation[1]

    @property
    def oscillatory_pole(self) -> complex:
        """The confirmed Pade pole with Im > 0 of the lowest frequency (the pitch mode on the wall) [1/s]."""
        upper = self.confirmed_poles[self.confirmed_poles.imag > 1e-9]
        if not upper.size:
            return complex(math.nan, math.nan)
        return complex(upper[np.argmin(np.abs(upper))])

    @property
    def frequency(self) -> float:
        """Damped frequency Im(s) / 2 pi of the oscillatory pole [Hz]."""
        return self.oscillatory_pole.imag / (2.0 * math.pi)

    @property
    def damping(self) -> float:
        """Damping ratio -Re(s) / |s| of the oscillatory pole [1] (negative: growing)."""
        pole = self.oscillatory_pole
        return -pole.real / abs(pole)

    @property
    def stable(self) -> bool:
        """Every mode (:attr:`roots`, the Pade poles confirmed with the exact delay, whatever their |s| tau;
        until 2026-12-12 the poles with |s| tau <= order) with Re < 0."""
        return bool(_max_real(self.roots) < 0.0)

    @property
    def moment_effectiveness(self) -> float:
        """d(pivot moment)/d(delta_z), cavity frozen (the instantaneous effect) [N m/rad]."""
        jac = self.jacobians
        frozen_b = jac.B if jac.B_cavity_frozen is None else jac.B_cavity_frozen
        return float(frozen_b[1, 0] * self.trim.pivot_inertia)

    @property
    def quasi_steady_stiffness(self) -> float:
        """d(d omega/dt)/d psi with the cavity at the transom following (delays at DC) [1/s^2].

        ``A[1, 0] + E[1, :3] C[:3, 0]``: the slope of the steady moment curve of
        :class:`RigMomentCurve` at the trim, by another route (tests).
        """
        jac = self.jacobians
        return float(jac.A[1, 0] + jac.E[1, :3] @ jac.C[:3, 0])

    @property
    def static_gain(self) -> float:
        """DC gain of the delta_z -> pitch transfer function of this linearisation [rad/rad].

        With the gas in equilibrium (sigma held) it is d psi* / d delta_z of the trim (the trim solver's
        slope, tests); with p_c frozen it is not a property of the trim (a new trim has its own p_c).
        """
        return float(np.real(self.pitch_transfer(0.0)))


def rig_analyse(trim: RigTrimPoint, order: int = DEFAULT_PADE_ORDER, gas: str = "frozen") -> RigAnalysis:
    """Poles and the delta_z -> pitch transfer function at a rig trim (gas: :meth:`TrimLinearisation.cavity_pressure`)."""
    import control as ct

    jac = core_jacobians(RigLinearisation(trim, gas=gas))
    case = rig_breathing_case(trim) if gas == "balance" else None
    plant = rig_system(trim, order, jac, gas_case=case)
    pitch_transfer = ct.ss2tf(plant[0, 0]) if gas != "balance" else None
    return RigAnalysis(trim=trim, jacobians=jac, order=order, gas=gas, plant=plant,
                       poles=np.sort_complex(ct.poles(plant)), pitch_transfer=pitch_transfer, gas_case=case)


def rig_delay_matrices(result: RigAnalysis):
    """``(A0, A1) = (A, E C)`` of the rig's characteristic matrix ``s I - A0 - exp(-s tau) A1`` (p_c frozen or
    in equilibrium; the rig is not controlled) [1/s]."""
    jac = result.jacobians
    signals = list(RIG_PITCH["signals"])
    return jac.A, jac.E[:, signals] @ jac.C[signals, :]


#: Radius of the gas balance's argument-principle contour [1/s] (not derived: :func:`rig_root_count` requires
#: the same count at twice it). The growing modes reach 265 rad/s at the 12 trims of docs/linearisation.md.
GAS_BALANCE_COUNT_RADIUS = 1000.0


def rig_root_count(result: RigAnalysis):
    """Zeros with Re s > 0 of the rig's exact-delay characteristic function (``det M``,
    :func:`rig_characteristic_matrix`) by the argument principle (:func:`root_count.right_half_plane_zeros`).

    p_c frozen or in equilibrium: inside R = 1.01 x :func:`root_count.retarded_root_bound` + 1 1/s, beyond
    which no zero with Re s >= 0 exists. Gas balance (3 x 3, not of that form): R =
    :data:`GAS_BALANCE_COUNT_RADIUS`, and the count must be the same at 2 R, else it is returned unresolved
    (``refined_count`` None; :func:`gas_balance_root_count`).
    """
    from . import root_count

    tau = result.trim.transit_time
    if result.gas != "balance":
        a0, a1 = rig_delay_matrices(result)
        radius = 1.01 * root_count.retarded_root_bound(a0, a1) + 1.0
        return root_count.right_half_plane_zeros(root_count.retarded_determinant(a0, a1, tau), radius, tau)
    return gas_balance_root_count(lambda s: rig_characteristic_matrix(result, s), tau,
                                  float(result.gas_case.lifetime))


def gas_balance_root_count(matrix, tau: float, lifetime: float):
    """Zeros with Re s > 0 of ``det M`` of a core closed through the exact gas balance
    (:func:`gas_balance_matrix`; ``matrix(s) -> (M, dM/ds)``) by the argument principle, R =
    :data:`GAS_BALANCE_COUNT_RADIUS` (not derived), returned unresolved (``refined_count`` None) unless the count
    is the same at 2 R. ``tau``, ``lifetime`` [s]: the delays, for the contour's step."""
    import dataclasses

    from . import root_count

    def determinant(points):
        values, rates = np.empty(len(points), dtype=complex), np.empty(len(points), dtype=complex)
        for index, point in enumerate(points):
            value, derivative = matrix(point)
            values[index], rates[index] = np.linalg.det(value), np.trace(np.linalg.solve(value, derivative))
        return values, rates

    delay = max(tau, lifetime)
    count = root_count.right_half_plane_zeros(determinant, GAS_BALANCE_COUNT_RADIUS, delay)
    doubled = root_count.right_half_plane_zeros(determinant, 2.0 * GAS_BALANCE_COUNT_RADIUS, delay)
    if not (count.resolved and doubled.resolved and doubled.count == count.count):
        return dataclasses.replace(count, refined_count=None)
    return count


#: Pivot-inertia factors of the rig's frequency sensitivity in the report (:func:`rig_inertia_frequency`) [1].
RIG_INERTIA_FACTORS = (0.8, 1.25)


def rig_inertia_frequency(result: RigAnalysis, factor: float, steps: int = 12) -> float:
    """The rig's pitch-mode frequency [Hz] with the pivot inertia scaled by ``factor`` (p_c frozen or in equilibrium).

    The loads about the pivot do not depend on the inertia (``d omega/dt = M_pivot / I_pivot``), so the pitch-rate
    row of the exact-delay characteristic matrix ``s I - A0 - exp(-s tau) A1`` (:func:`rig_delay_matrices`) scales
    by ``1 / factor``, exactly (:func:`rig_scaled_frequency`). A sensitivity of the ASSUMED inertia
    (tank_data/rig_assumptions.toml), nothing adopted.
    """
    return rig_scaled_frequency(result, inertia_factor=factor, steps=steps)


def rig_scaled_frequency(result: RigAnalysis, inertia_factor: float = 1.0, delay_factor: float = 1.0,
                         steps: int = 12) -> float:
    """The rig's pitch-mode frequency [Hz] of ``s I - A0 / f_I - exp(-s f_tau tau) A1 / f_I`` (the pitch-rate row
    divided by ``f_I = inertia_factor``; the transit delay times ``f_tau = delay_factor``), p_c frozen or in equilibrium.

    The inertia factor is a rig with that inertia, exactly (:func:`rig_inertia_frequency`). The delay factor is a
    structural probe, not a rig: the same loads with the cavity's answer at the transom laid f_tau times later (a
    longer model would change the cavity there too); its limit 0 is :func:`rig_quasi_steady_frequency`. The root is
    followed from the oscillatory pole (the refined exact-delay root, :func:`rig_delay_root`) over ``steps``
    geometric steps of both factors, Newton's method at each (:func:`characteristic_root`).

    Raises
    ------
    ParameterError
        A factor not in (0, 100], the gas balance (no such matrix), or the root lost on the way.
    """
    where = "linear.rig_scaled_frequency"
    check_range("inertia_factor", inertia_factor, 0.0, 100.0, where, "", low_inclusive=False)
    check_range("delay_factor", delay_factor, 0.0, 100.0, where, "", low_inclusive=False)
    if result.gas == "balance":
        raise ParameterError(f"{where}: result.gas = 'balance'; expected 'frozen' or 'equilibrium'")
    a0, a1 = rig_delay_matrices(result)
    tau = result.trim.transit_time
    root = rig_delay_root(result, result.oscillatory_pole)
    for k in range(1, steps + 1):
        scale = np.array([[1.0], [inertia_factor ** (-k / steps)]])  # the pitch-rate row: 1 / (inertia factor)
        delay = tau * delay_factor ** (k / steps)
        previous = root
        root = characteristic_root(lambda s: retarded_matrix(a0 * scale, a1 * scale, delay, s), previous)
        if not np.isfinite(root) or abs(root - previous) > 0.5 * abs(previous):
            raise ParameterError(f"{where}: the pitch mode was lost at inertia factor "
                                 f"{inertia_factor ** (k / steps):.4g}, delay factor {delay_factor ** (k / steps):.4g} "
                                 f"(from {previous!r} 1/s); take factors nearer 1")
    return root.imag / (2.0 * math.pi)


def rig_quasi_steady_frequency(result: RigAnalysis) -> float:
    """The rig's pitch-mode frequency [Hz] with the transit delay taken to zero: the oscillatory eigenvalue of
    ``A0 + A1`` (:func:`rig_delay_matrices`), the cavity at the transom answering the cavitator at once. A structural
    probe (the limit of :func:`rig_scaled_frequency`'s delay factor), not a rig. Measured 2026-12-13 at the default
    rig's lower-wall trims (40 deg, p_c frozen), with the consistent twin-vortex fit (docs/rig-runs.md section 26):
    3.96 / 4.44 / 4.68 Hz at 7 / 8.5 / 10 m/s against the delayed 3.58 / 3.06 / 3.20 Hz (section 24)."""
    if result.gas == "balance":
        raise ParameterError("linear.rig_quasi_steady_frequency: result.gas = 'balance'; expected 'frozen' or "
                             "'equilibrium'")
    a0, a1 = rig_delay_matrices(result)
    eigenvalues = np.linalg.eigvals(a0 + a1)
    oscillatory = eigenvalues[eigenvalues.imag > 1e-9]
    if not oscillatory.size:
        return math.nan
    return float(oscillatory.imag.min() / (2.0 * math.pi))


#: Pivot-inertia factors of :func:`rig_inertia_scan` [1]: 0.02-2, 25 geometric steps.
RIG_INERTIA_SCAN = tuple(float(f) for f in np.geomspace(0.02, 2.0, 25))


def rig_inertia_scan(result: RigAnalysis, factors=RIG_INERTIA_SCAN) -> dict[float, float]:
    """factor -> the pitch-mode frequency [Hz] with the pivot inertia scaled by it (:func:`rig_inertia_frequency`,
    each followed from factor 1 over 40 steps). With the frequency's largest value over the scan it says whether
    any inertia would put the linearised mode at a given frequency: measured 2026-12-13 at the default rig's
    lower-wall trims (40 deg, p_c frozen; the consistent twin-vortex fit of docs/rig-runs.md section 26), at most
    4.02 / 3.35 / 3.73 Hz at 7 / 8.5 / 10 m/s, at 0.36 / 0.29 / 0.09
    of the assumed inertia, against 4.6 Hz: not an inertial mode (it survives without inertia; docs/rig-runs.md
    section 24). Diagnostic only: fitting the inertia would be a calibration on the 4.6 Hz (docs/tank-rig.md
    section 7)."""
    return {float(factor): rig_inertia_frequency(result, factor, steps=40) for factor in factors}


def rig_study_row(trim: RigTrimPoint | None, row: dict, gas_equilibrium: bool = False,
                  inertia_scan: bool = False) -> dict:
    """Fill a study's row (``validation.rig_length``, ``validation.rig_load_laws``) with a rig trim and its pitch mode.

    Parameters
    ----------
    trim : RigTrimPoint or None
        The trim (:func:`rig_point_trim`); None: ``problem`` = "no trim" and nothing else set.
    row : dict
        The row, updated in place and returned: ``contact``, ``pitch_deg`` [deg], ``stiffness`` [1/s^2] (the pivot
        acceleration's slope against pitch, < 0 restoring), ``transit_time_s`` [s]; ``frequency_hz`` [Hz] and
        ``damping`` [1] with p_c frozen (the report's check), ``frequency_no_delay_hz`` [Hz]
        (:func:`rig_quasi_steady_frequency`); with ``gas_equilibrium`` ``frequency_gas_hz``, ``damping_gas`` (the
        gas in equilibrium); with ``inertia_scan`` ``frequency_max_over_inertia_hz`` [Hz] and
        ``inertia_factor_at_max`` [1] (:func:`rig_inertia_scan`). What cannot be computed (e.g. no oscillatory
        pitch mode at the trim) is named in ``problem``.
    """
    if trim is None:
        row["problem"] = "no trim"
        return row
    row.update(contact=trim.contact, pitch_deg=math.degrees(trim.pitch), stiffness=trim.stiffness,
               transit_time_s=trim.transit_time)
    try:
        frozen = rig_analyse(trim)
        row.update(frequency_hz=frozen.frequency, damping=frozen.damping,
                   frequency_no_delay_hz=rig_quasi_steady_frequency(frozen))
        if gas_equilibrium:
            gas = rig_analyse(trim, gas="equilibrium")
            row.update(frequency_gas_hz=gas.frequency, damping_gas=gas.damping)
        if inertia_scan:
            scan = rig_inertia_scan(frozen)
            factor = max(scan, key=scan.get)
            row.update(frequency_max_over_inertia_hz=scan[factor], inertia_factor_at_max=factor)
    except (ParameterError, ValueError) as error:
        row["problem"] = str(error)
    return row


def rig_characteristic_matrix(result: RigAnalysis, s: complex):
    """``(M(s), dM/ds)`` of the rig's characteristic equation with the exact delay (complex arrays).

    p_c frozen or in equilibrium (2 x 2, the core's states psi, dpsi/dt): ``M = s I - A - z E C``,
    ``z = exp(-tau s)``, ``dM/ds = I + tau z E C`` (the rig is not controlled: no K). With the gas balance
    (``result.gas == "balance"``, 3 x 3): the gas states reduced exactly to one unknown, the cavity pressure
    dp_c (:func:`gas_balance_response`, no memory line)::

        M = [[s I - A - z E C, -J h(s)],
             [-N(s) C_h,        D(s)  ]]

    with J = ``jacobians.gas`` (d(dx/dt)/d :data:`GAS_INPUTS`), h the gas inputs per dp_c, C_h the current
    cavitator height's row of C, ``D dp_c = N dy``; ``det M = D det(s I - A - z E C - J h (N / D) C_h)``,
    entire in s (its zeros are the coupled modes, the breathing ones included). ``s`` [1/s].
    """
    jac, tau = result.jacobians, result.trim.transit_time
    core, d_core = retarded_matrix(*rig_delay_matrices(result), tau, complex(s))
    if result.gas != "balance":
        return core, d_core
    return gas_balance_matrix(core, d_core, jac.gas, jac.C[SIGNALS.index("cavitator_height"), :], result.trim,
                              result.gas_case, s)


def gas_balance_matrix(core, d_core, gas_columns, height_row, trim: TrimPoint, case, s: complex):
    """The characteristic matrix ``(M, dM/ds)`` of a core closed through the exact gas balance (one more
    row and column, the unknown dp_c; :func:`rig_characteristic_matrix`)::

        M = [[core,               -J h(s)],
             [-N(s) height_row,    D(s)  ]]

    ``core``, ``d_core``: the core's exact-delay matrix and its s-derivative (n x n); ``gas_columns`` J: d(dx/dt)/d
    :data:`GAS_INPUTS` of the same n states; ``height_row``: the current cavitator height per state [m] (with
    a control law, the law's share included); h, N, D: :func:`gas_balance_response` of ``case`` at ``s`` [1/s].
    """
    gas = gas_balance_response(trim, case, s)
    n = core.shape[0]
    value, derivative = np.zeros((n + 1, n + 1), dtype=complex), np.zeros((n + 1, n + 1), dtype=complex)
    value[:n, :n], derivative[:n, :n] = core, d_core
    value[:n, n], derivative[:n, n] = -gas_columns @ gas.outputs, -gas_columns @ gas.d_outputs
    value[n, :n], derivative[n, :n] = -gas.numerator * height_row, -gas.d_numerator * height_row
    value[n, n], derivative[n, n] = gas.denominator, gas.d_denominator
    return value, derivative


def rig_delay_root(result: RigAnalysis, pole: complex, iterations: int = 60) -> complex:
    """The root of the rig's exact-delay characteristic equation (:func:`rig_characteristic_matrix`) that
    Newton's method reaches from ``pole`` [1/s] (:func:`characteristic_root`; nan+nanj: no convergence)."""
    return characteristic_root(lambda s: rig_characteristic_matrix(result, s), pole, iterations)


def cached_rig_trim(speed: float, cone_angle_deg: float, contact: str = "upper") -> RigTrimPoint | None:
    """:func:`rig_trim_point` at delta_z = 0, or None when no such trim exists (cached per selected rig and tank
    file, :func:`validation.tank_data.inputs_key`: another ``--rig-assumptions`` file is never served the
    default rig's trim)."""
    from .tank_data import inputs_key

    return _cached_rig_trim(speed, cone_angle_deg, contact, inputs_key())


@lru_cache(maxsize=None)
def _cached_rig_trim(speed: float, cone_angle_deg: float, contact: str, inputs: tuple) -> RigTrimPoint | None:
    try:
        return rig_trim_point(speed, cone_angle_deg, contact)
    except RigTrimError:
        return None


def cached_rig_analysis(speed: float, cone_angle_deg: float, contact: str = "upper",
                        order: int = DEFAULT_PADE_ORDER, gas: str = "frozen") -> RigAnalysis | None:
    """:func:`rig_analyse` of :func:`cached_rig_trim` (None when no such trim exists; cached per selected
    rig and tank file, as :func:`cached_rig_trim`)."""
    from .tank_data import inputs_key

    return _cached_rig_analysis(speed, cone_angle_deg, contact, order, gas, inputs_key())


@lru_cache(maxsize=None)
def _cached_rig_analysis(speed: float, cone_angle_deg: float, contact: str, order: int, gas: str,
                         inputs: tuple) -> RigAnalysis | None:
    trim = cached_rig_trim(speed, cone_angle_deg, contact)
    return None if trim is None else rig_analyse(trim, order, gas)


def rig_point_trim(speed: float, cone_angle_deg: float, overrides: dict | None = None) -> RigTrimPoint | None:
    """The rig point's trim at delta_z = 0 that the report analyses: the first statically restoring one (pivot
    stiffness < 0) in :data:`RIG_CONTACTS` order, the upper-wall trim, else the lower-wall one, else the free one;
    if none of them is restoring, the first that exists in that order; None when the rig has none there.
    ``overrides``: further interface parameters (studies, e.g. ``validation.rig_length``; not cached).

    (Until 2026-12-13 a trim on an earlier wall was taken whether it restored or not: with the law "strip" on the
    default rig the 40 deg point then analysed an upper-wall trim that diverges statically, k = +137..+309 1/s^2,
    instead of its restoring lower-wall one; docs/rig-runs.md section 27. With the report's law every rig trim of
    the default and the earlier rig file restores, so the report analysed the same trims.)"""
    def trim_on(contact):
        if overrides is None:
            return cached_rig_trim(speed, cone_angle_deg, contact)
        try:
            return rig_trim_point(speed, cone_angle_deg, contact, overrides=overrides)
        except RigTrimError:
            return None

    fallback = None
    for trim in map(trim_on, RIG_CONTACTS):
        if trim is not None and trim.stiffness < 0.0:
            return trim
        fallback = fallback or trim
    return fallback


def rig_point_analysis(speed: float, cone_angle_deg: float) -> RigAnalysis | None:
    """The analysis (p_c frozen) of :func:`rig_point_trim`; None when the rig has no trim there."""
    trim = rig_point_trim(speed, cone_angle_deg)
    return None if trim is None else cached_rig_analysis(speed, cone_angle_deg, trim.contact)


def rig_results_table(points=None):
    """One row per rig point (towing speed [m/s], cone angle [deg]) at delta_z = 0: trim, poles, frequency.

    ``points`` default: every (speed, cone) of :data:`RIG_SPEEDS` x :data:`RIG_CONE_ANGLES_DEG`; the
    trim is :func:`rig_point_trim`'s (the first restoring one of the upper, lower and free ones).
    """
    import pandas as pd

    reference = tank_ricochet_frequency().value
    rows = []
    for speed, cone in points or [(v, b) for b in RIG_CONE_ANGLES_DEG for v in RIG_SPEEDS]:
        result = rig_point_analysis(speed, cone)
        if result is None:
            rows.append({"speed [m/s]": speed, "beta_n [deg]": cone, "contact": "no trim"})
            continue
        trim = result.trim
        fast_gas = cached_rig_analysis(speed, cone, trim.contact, result.order, "equilibrium")
        rows.append({
            "speed [m/s]": speed, "beta_n [deg]": cone, "contact": trim.contact,
            "psi* [deg]": math.degrees(trim.pitch), "sigma0 [1]": trim.sigma, "tau [ms]": 1e3 * trim.transit_time,
            "modes (exact-delay roots), p_c frozen [1/s]": _pole_text(result.roots),
            "f [Hz]": result.frequency, "zeta [1]": result.damping,
            "f, gas in equilibrium [Hz]": fast_gas.frequency, "zeta, gas in equilibrium [1]": fast_gas.damping,
            "f / 4.6 Hz - 1 [1]": result.frequency / reference - 1.0,
            "stable": result.stable and fast_gas.stable,
            "roots Re > 0, p_c frozen: confirmed / argument principle": _root_count_text(result.roots,
                                                                                         result.root_count),
            "roots Re > 0, gas in equilibrium: confirmed / argument principle": _root_count_text(
                fast_gas.roots, fast_gas.root_count),
            "dM/d(delta_z) [N m/rad]": result.moment_effectiveness,
            "dpsi*/d(delta_z) [1]": fast_gas.static_gain,
        })
    return pd.DataFrame(rows)


def rig_perturbation_response(speed: float = 8.5, cone_angle_deg: float = 40.0, pitch_rate_perturbation: float = 0.01,
                              duration: float = 0.1, order: int = DEFAULT_PADE_ORDER, gas: str = "frozen",
                              contact: str = "upper", delta_z_deg: float = 0.0, internal_step: float | None = None):
    """Pitch-rate perturbation at a rig trim: the nonlinear rig ``Simulation`` against the linear model.

    As :func:`perturbation_response`: two runs of ``Simulation`` in ``rig_mode`` started at psi*
    (the true unsteady cavity; p_c as ``gas``, :func:`_prescribed_pressure_run`: with ``"balance"`` the
    plain model, its own gas balance), one with the pitch rate raised; their difference against the
    linear model's initial response (gas states zero: the trim's gas equilibrium). ``contact``,
    ``delta_z_deg``: the trim (:func:`rig_trim_point`); ``internal_step`` [s]: the runs' step (default
    the rig's).

    Returns
    -------
    pandas.DataFrame
        ``time [s]``, ``nonlinear pitch [rad]``, ``linear pitch [rad]``, ``nonlinear pitch_rate [rad/s]``,
        ``linear pitch_rate [rad/s]``, ``base planing_force [N]``.
    """
    import pandas as pd

    from .rig import MapCase, case_setup

    check_range("duration", duration, 0.0, 2.0, "linear.rig_perturbation_response", "s", low_inclusive=False)
    trim = rig_trim_point(speed, cone_angle_deg, contact, delta_z_deg)
    overrides = None if internal_step is None else {"internal_step": float(internal_step)}
    start = MapCase(math.degrees(trim.pitch), speed, cone_angle_deg, math.degrees(trim.delta_z))
    parameters, inputs = case_setup(start, **(overrides or {}))
    base, difference, linear = _perturbed_runs(trim, rig_analyse(trim, order, gas).plant, parameters, inputs,
                                               pitch_rate_perturbation, duration, gas)
    return pd.DataFrame({
        "time [s]": base[:, 0],
        "nonlinear pitch [rad]": difference[:, 2], "linear pitch [rad]": linear[0],
        "nonlinear pitch_rate [rad/s]": difference[:, 3], "linear pitch_rate [rad/s]": linear[1],
        "base planing_force [N]": base[:, 4],
    })


# ------------------------------------------------------------------------------------------------
# text shared by the tables, the checks, `supercav margins` (validation.margins_cli) and the figures
# (validation.figures_linear); the tank's reference frequency and the rig's adapter trims
# ------------------------------------------------------------------------------------------------
def _max_real(poles) -> float:
    poles = np.asarray(poles)
    return float(np.max(poles.real)) if poles.size else math.nan


def _pole_text(poles) -> str:
    """Compact text of a few poles, one per conjugate pair (``-2.92±7.51j``)."""
    items = []
    for p in np.sort_complex(np.asarray(poles)):
        if p.imag < 0.0:
            continue
        items.append(f"{p.real:+.3f}" + (f"±{p.imag:.3f}j" if p.imag > 0.0 else ""))
    return ", ".join(items) if items else "-"


def _gain_margin_text(margin: float) -> str:
    """The gain margin as a ratio [1] with its dB value; ``inf`` spelled out (no phase crossover)."""
    if math.isfinite(margin) and margin > 0.0:
        return f"{margin:.4g} ({20.0 * math.log10(margin):+.2f} dB)"
    if math.isinf(margin):
        return "inf (no phase crossover)"
    return f"{margin}"


def _table_margins(result: TrimAnalysis) -> dict:
    """The full loop's margins for :func:`results_table` (:func:`trusted_margins`) with where each was read."""
    margins = trusted_margins(result)
    return {"gain margin [1]": margins["gain"][0], "phase margin [deg]": margins["phase"][0],
            "margins from": ", ".join(f"{kind}: {source}" + (f" at {omega:.4g} rad/s" if source != "pade" else "")
                                      for kind, (_, omega, source) in margins.items())}


def _table_delay_margins(result: TrimAnalysis) -> dict:
    """The exact-delay loop's gain crossovers and delay margin for :func:`results_table` (:func:`loop_delay_margins`):
    the delay margin [ms] is the smallest extra loop delay (actuator, sensor, sampling; the model has none) that puts
    a closed-loop root on the imaginary axis, nan where the closed loop is unstable without it."""
    margins = result.delay_margins
    stable = result.closed_loop_stable
    return {"gain crossovers, exact delay [rad/s: PM deg / delay margin ms]": "; ".join(
                f"{omega:.4g}: {phase:+.2f} / {1e3 * delay:.4g}" for omega, phase, delay in
                zip(margins.gain_crossovers, margins.phase_margins, margins.delay_margins)) or "none",
            "delay margin [ms]": 1e3 * margins.delay_margin if stable else math.nan,
            "delay margin crossover [rad/s]": margins.binding_crossover if stable else math.nan}


def tank_ricochet_frequency():
    """The tank's ricochet frequency (``tank_data``: 4.6 Hz, paper section 10) as a ``Quantity``."""
    from . import regimes
    from .tank_data import load_tank_test

    return load_tank_test().regime(regimes.RICOCHET).frequency


def adapter_trims(speed: float, cone_angle_deg: float, contact: str = "upper",
                  rotary_angles_deg=RIG_ROTARY_ANGLES_DEG) -> dict[float, float]:
    """Trim pitch psi* [rad] of the rig at each fixed rotary angle [deg] (nan where no such trim exists)."""
    trims = {}
    for angle in rotary_angles_deg:
        try:
            trims[float(angle)] = rig_trim_point(speed, cone_angle_deg, contact, delta_z_deg=angle).pitch
        except RigTrimError:
            trims[float(angle)] = math.nan
    return trims


# ------------------------------------------------------------------------------------------------
# the numbers behind the figures (validation.figures_linear) and the report part's rig checks
# ------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class MarginMarks:
    """Where the printed margins of one loop sit in its Bode and Nyquist plots (:func:`margin_marks`).

    Attributes
    ----------
    name : str
        "full" or "depth" (the loop of :attr:`TrimAnalysis.loop` / :attr:`TrimAnalysis.depth_loop`).
    gain_margin : float
        [1] (inf: no phase crossover), as ``supercav margins`` prints it.
    phase_margin : float
        [deg] (inf: no gain crossover).
    phase_crossover, gain_crossover : float
        [rad/s] (arg L = -180 deg; |L| = 1); nan where there is none.
    phase_crossover_value, gain_crossover_value : complex
        L(j omega) at the crossovers [1] (nan where there is none): about -1 / GM, and on the unit circle
        at the angle -180 deg + PM.
    pade_limit : float
        order / tau [rad/s]: beyond it (omega tau > order) the Pade approximation of the delay is not
        trusted, the rule of :func:`validation.margins_cli._margin_rows`.
    exact_gain, exact_phase : tuple or None
        (margin, crossover [rad/s]) of the exact-delay loop that ``supercav margins`` prints instead where the Pade
        crossover lies beyond the Pade range (:func:`trusted_margins`; full loop only), else None. The marks stay
        on the plotted Pade loop; the legend names the printed value (review of 2026-12-13: the Bode legend showed
        the Pade PM 93.524 deg where the printout gives 92.260 deg, exact delay).
    """

    name: str
    gain_margin: float
    phase_margin: float
    phase_crossover: float
    gain_crossover: float
    phase_crossover_value: complex
    gain_crossover_value: complex
    pade_limit: float
    exact_gain: tuple | None = None
    exact_phase: tuple | None = None

    def gain_margin_label(self) -> str:
        """Legend text of the gain-margin mark: the value and its crossover, as printed."""
        if math.isnan(self.phase_crossover):
            return f"{self.name} loop: GM {_gain_margin_text(self.gain_margin)}"
        printed = ("" if self.exact_gain is None else
                   f"; printed: {_gain_margin_text(self.exact_gain[0])} at {self.exact_gain[1]:.4g} rad/s, exact delay")
        return (f"{self.name} loop: GM {_gain_margin_text(self.gain_margin)} at {self.phase_crossover:.4g} rad/s"
                f"{self._beyond(self.phase_crossover, printed)}")

    def phase_margin_label(self) -> str:
        """Legend text of the phase-margin mark: the value and its crossover, as printed."""
        if math.isnan(self.gain_crossover):
            return f"{self.name} loop: PM {self.phase_margin:.3f} deg (no gain crossover)"
        printed = ("" if self.exact_phase is None else
                   f"; printed: {self.exact_phase[0]:.3f} deg at {self.exact_phase[1]:.4g} rad/s, exact delay")
        return (f"{self.name} loop: PM {self.phase_margin:.3f} deg at {self.gain_crossover:.4g} rad/s"
                f"{self._beyond(self.gain_crossover, printed)}")

    def _beyond(self, omega: float, printed: str = "") -> str:
        return f" (beyond the Pade range{printed})" if omega > self.pade_limit else ""


def margin_marks(result: TrimAnalysis, loop: str = "full") -> MarginMarks:
    """The margins of :func:`analyse` (``loop_margins``, the Pade loop's, and for the full loop the exact-delay
    values ``supercav margins`` prints where a crossover lies beyond the Pade range) with the
    loop's value at each crossover and the Pade limit ``order / tau`` [rad/s], for the figures
    (:mod:`validation.figures_linear`).

    Parameters
    ----------
    result : TrimAnalysis
    loop : str
        "full" (all modes) or "depth" (the depth-mode loop, fast modes residualised).
    """
    if loop == "full":
        system, margins = result.loop, (result.gain_margin, result.phase_margin, result.phase_crossover,
                                        result.gain_crossover)
    elif loop == "depth":
        system, margins = result.depth_loop, (result.depth_gain_margin, result.depth_phase_margin,
                                              result.depth_phase_crossover, result.depth_gain_crossover)
    else:
        raise ParameterError(f"linear.margin_marks: loop = {loop!r} is not 'full' or 'depth'")
    gm, pm, wpc, wgc = (float(value) for value in margins)

    def value(omega: float) -> complex:
        return complex(math.nan, math.nan) if math.isnan(omega) else complex(system(1j * omega))

    exact = {"gain": None, "phase": None}
    if loop == "full":
        for kind, (margin, omega, source) in trusted_margins(result).items():
            if source == "exact delay" and math.isfinite(omega):
                exact[kind] = (float(margin), float(omega))
    return MarginMarks(name=loop, gain_margin=gm, phase_margin=pm, phase_crossover=wpc, gain_crossover=wgc,
                       phase_crossover_value=value(wpc), gain_crossover_value=value(wgc),
                       pade_limit=result.order / result.trim.transit_time, exact_gain=exact["gain"],
                       exact_phase=exact["phase"])


#: Windows [s] of the rig's nonlinear-agreement checks: before the transit delay tau (~0.14 s at
#: 8.5 m/s; the instantaneous loads) and through it (the delayed cavity at the transom), with their
#: tolerances [1] on max |nonlinear - linear| / max |nonlinear| of the pitch (CHOICE: the second is
#: loose because the tangent-line cavity of the delay representation is an approximation).
#: History of the second tolerance (docs/linearisation.md section 6): 25 % was set AFTER 14 % had been
#: measured at 8.5 m/s, 40 deg (0f0db4a), and the same measure had grown to 22.8 % (33.7 % at 7 m/s)
#: when the delayed cavity missed two things the time loop does: the quasi-steady eq. (9) offsets at
#: the current cavitator's sigma, and each section's own birth sigma along the climbing or sinking
#: path (the wall slope at the transom). With both (2026-12-12) the error over 0.25 s is 2.3-5.4 % at
#: 7 / 8.5 / 10 m/s for 40 and 60 deg (0.1 s: 0.28-0.66 %); the tolerance was then set to 10 %, about
#: twice the worst of those six points, so that a regression of that size is caught (chosen after
#: the measurement, as the 25 % was).
RIG_AGREEMENT_WINDOWS = ((0.1, 0.02), (0.25, 0.10))


def _rig_checks(analyses, reference, forebody_wetted=None) -> list:
    """The rig's linear checks; ``forebody_wetted``: (speed, cone) -> wetted nose-frustum length [m] at the
    trim (:mod:`validation.body_wetting`), named in the frequency check's note when positive."""
    from .report import tagged_note
    from .results import compare
    from .rig import FREQUENCY_TOLERANCE

    checks = []
    for (speed, cone), result in sorted(analyses.items()):
        point = f"linear/rig/{speed:g}/{cone:g}"
        fast_gas = cached_rig_analysis(speed, cone, result.trim.contact, result.order, "equilibrium")
        poles = f"{_pole_text(result.roots)} 1/s (p_c frozen), {_pole_text(fast_gas.roots)} 1/s " \
                f"(gas in equilibrium)"
        if result.trim.contact in ("upper", "lower"):
            wall = result.trim.contact
            stable = result.stable and fast_gas.stable
            growing = [f"{_pole_text(r.roots[r.roots.real > 0.0])} 1/s ({name})"
                       for name, r in (("p_c frozen", result), ("gas in equilibrium", fast_gas)) if not r.stable]
            text = (f"1 = every mode (Pade poles confirmed as roots with the exact delay) Re < 0 at psi* = "
                    f"{math.degrees(result.trim.pitch):.3f} deg, with p_c frozen and with the gas in equilibrium: "
                    f"{poles}" + (f"; growing: {', '.join(growing)}" if growing else ""))
            # Documented (docs/rig-runs.md sections 20-21): the lower-wall trims' pitch mode grows with the gas in
            # equilibrium (at three of them also with p_c frozen). Any other instability (an upper-wall trim, or a
            # lower-wall trim growing with p_c frozen alone) is a failure, not tagged.
            documented = wall == "lower" and not fast_gas.stable
            checks.append(compare(f"{point}/{wall}_wall_trim_stable", float(stable), 1.0,
                                  "1", 0.0, f"paper section 10: steady planing on the {wall} wall recorded",
                                  note=(tagged_note("not reproduced", f"predicted: {text}; docs/rig-runs.md section "
                                                                      f"21") if documented and not stable
                                        else tagged_note("predicted", text))))
        if cone == 40.0:
            wetted = (forebody_wetted or {}).get((speed, cone), 0.0)
            domain = (f"; the trim is outside the transom planing law's domain: the nose frustum is wetted over "
                      f"{wetted:.3f} m, a load the model does not have (linear/planing_domain/rig/{speed:g}/{cone:g})"
                      if wetted > 0.0 else "")
            low, high = (rig_inertia_frequency(result, factor) for factor in RIG_INERTIA_FACTORS)
            scan = rig_inertia_scan(result)
            best = max(scan, key=scan.get)
            reach = ("no pivot inertia brings this mode to the tank's frequency" if scan[best] < reference.value
                     else f"{reference.value:g} Hz is within reach of the inertia")
            inertia = (f"; sensitivity to the ASSUMED pivot inertia (exact: the loads do not depend on it): x"
                       f"{RIG_INERTIA_FACTORS[0]:g} {low:.3f} Hz, x{RIG_INERTIA_FACTORS[1]:g} {high:.3f} Hz; over "
                       f"x{RIG_INERTIA_SCAN[0]:g}-{RIG_INERTIA_SCAN[-1]:g} at most {scan[best]:.3f} Hz (x{best:.3g}): "
                       f"{reach}; with the cavity's transit delay taken to zero (a probe, not a rig) "
                       f"{rig_quasi_steady_frequency(result):.3f} Hz: the delay lowers the mode (docs/rig-runs.md "
                       f"section 24); for the ASSUMED model length (0.8-1.4 m by a rule stated first, with and "
                       f"without the inertia scan) see section 25, python -m validation.rig_length; for the "
                       f"selectable planing, fin and cavity-axis laws (none reaches it) section 27, python -m "
                       f"validation.rig_load_laws")
            checks.append(compare(
                f"{point}/pitch_mode_frequency", result.frequency, reference.value, "Hz", FREQUENCY_TOLERANCE,
                reference.source, "relative",
                note=tagged_note("predicted", f"oscillatory pole of the linearised rig about steady "
                                              f"{result.trim.contact}-wall contact (p_c frozen; "
                                              f"{fast_gas.frequency:.3f} Hz with the gas in equilibrium), nothing "
                                              f"fitted on the 4.6 Hz; the tank's ricochet is a wall-to-wall "
                                              f"oscillation; tolerance: one 50 frame/s video frame per period "
                                              f"(validation.rig){domain}{inertia}")))
    cases = []
    for (speed, cone), result in sorted(analyses.items()):
        fast_gas = cached_rig_analysis(speed, cone, result.trim.contact, result.order, "equilibrium")
        cases += [(f"{speed:g} m/s {cone:g} deg {name}", r.root_count, r.roots)
                  for name, r in (("p_c frozen", result), ("gas in equilibrium", fast_gas))]
    checks.append(root_count_check(
        "linear/unstable_root_count/rig", cases,
        "argument principle (winding number of det M along the right half disc) against the confirmed modes: "
        "no unstable root missed (numerical verification, no paper value)"))
    verified = rig_point_analysis(8.5, 40.0)  # the verifications at the trim the 8.5 m/s, 40 deg checks analyse
    if verified is not None:
        trim = verified.trim
        fast_gas = cached_rig_analysis(8.5, 40.0, trim.contact, DEFAULT_PADE_ORDER, "equilibrium")
        at_trim = f"at the {trim.contact}-wall trim, psi* = {math.degrees(trim.pitch):.3f} deg"
        checks.append(compare("linear/rig/8.5/40/quasi_steady_stiffness", fast_gas.quasi_steady_stiffness,
                              trim.stiffness, "1/s^2", 0.01,
                              "central difference of the steady pivot-moment curve (RigMomentCurve) at the trim",
                              "relative", note=tagged_note("verification", "Jacobian A + E C (gas in equilibrium, "
                                                                           "delays at DC) against the trim solver's "
                                                                           f"curve, {at_trim}")))
        pade = [rig_analyse(trim, order).frequency for order in (DEFAULT_PADE_ORDER, DEFAULT_PADE_ORDER + 2)]
        checks.append(compare("linear/rig/8.5/40/pade_convergence", pade[0], pade[1], "Hz", 0.01,
                              f"Pade order {DEFAULT_PADE_ORDER} against {DEFAULT_PADE_ORDER + 2}: pitch-mode frequency "
                              f"(numerical convergence, no paper value)", "relative",
                              note=tagged_note("verification", f"Pade approximation of the cavity transit delay, "
                                                               f"{at_trim}")))
        for duration, tolerance in RIG_AGREEMENT_WINDOWS:
            frame = rig_perturbation_response(8.5, 40.0, duration=duration, contact=trim.contact)
            nonlinear, linear = frame["nonlinear pitch [rad]"], frame["linear pitch [rad]"]
            error = float(np.max(np.abs(nonlinear - linear)) / np.max(np.abs(nonlinear)))
            checks.append(compare(f"linear/rig/8.5/40/nonlinear_agreement/pitch/{duration:g}s", error, 0.0, "1",
                                  tolerance, "difference of two nonlinear rig Simulation runs (pitch-rate perturbation "
                                  f"0.01 rad/s, {duration:g} s, p_c frozen) vs the linear model",
                                  note=tagged_note("verification", "max |nonlinear - linear| / max |nonlinear|; "
                                                                   f"transit delay tau = {1e3 * trim.transit_time:.0f} "
                                                                   f"ms; {at_trim}")))
    return checks


def _rig_contact_text(analyses) -> str:
    """Which wall the analysed rig trims are on, per cone (for the figure's caption), e.g. "tail on the lower wall:
    40, 60, 120 deg"."""
    cones: dict = {}
    for (_, cone), result in sorted(analyses.items(), key=lambda item: item[0][1]):
        cones.setdefault(result.trim.contact, []).append(cone)
    return "; ".join(("free" if contact == "free" else f"tail on the {contact} wall") + ": "
                     + ", ".join(f"{c:g}" for c in dict.fromkeys(found)) + " deg"
                     for contact, found in cones.items()) or "no trim"


#: The part's name in the report (figures ``figures/linear_*.png``, ``python -m validation linear``).
PART = "linear"


#: Why the effectiveness roots are calibrated, not predicted: with the cavity frozen only the cavitator's lift answers
#: delta_z, so both roots are the root of the model's c_y0^delta (cavitator.critical_cone_angle, the check
#: text/beta_critical), whose cubic term's sign was chosen on this very 86.85 deg (an audit of 2026-12-13: any lift
#: law with that root passes, e.g. a straight line through it, 1.65 / -1.17 1/rad at 40 / 120 deg against Table 1's
#: 0.874 / -0.393; with the printed sign the effectiveness root moves to 179.8 deg, while the cubic itself then
#: has no real root in 30-180 deg: roots -862 deg and a complex pair, an acceptance audit of 2026-12-13).
EFFECTIVENESS_BASIS = ("the root of the model's c_y0^delta of eq. (2) (the cavity frozen: only the cavitator answers "
                       "delta_z; the same root as text/beta_critical), whose cubic term's sign was chosen on Table 1 "
                       "and on this value (docs/physics-cavitator.md section 2)")


def effectiveness_checks(root: float, root_force: float) -> list:
    """``linear/effectiveness_root/moment`` and ``.../force``: the cone angles [deg] where dM_z/d(delta_z) and
    dF_y/d(delta_z) change sign (:func:`effectiveness_root`) against [P] section 3's beta_cr = 86.85 deg, tagged
    calibrated (:data:`EFFECTIVENESS_BASIS`)."""
    from .report import tagged_note
    from .results import compare

    from .paper_reference import CRITICAL_CONE_ANGLE_DEG

    critical = CRITICAL_CONE_ANGLE_DEG.value
    source = f"paper section 3: c_y0^delta of eq. (2) vanishes at beta_cr = {critical:g} deg"
    return [compare(f"linear/effectiveness_root/{name}", value, critical, "deg", 0.05, source,
                    note=tagged_note("calibrated", f"{EFFECTIVENESS_BASIS}; sign change of {what} on a 0.5 deg grid"))
            for name, value, what in (("moment", root, "dM_z/d(delta_z)"), ("force", root_force, "dF_y/d(delta_z)"))]


def _depth_mode_checks(beta: float, open_depth, closed_depth, law: int, gas: str = "frozen",
                       extrapolated_delta_z: float | None = None, refined_open_depth=None) -> list:
    """The section 7 verdicts on the depth modes of one balance: ``.../depth_mode_open_loop_unstable/<beta>``
    (Fig. 9 a, a depth mode with Re > 0) and ``.../depth_mode_closed_loop_stable/<beta>`` (Fig. 9 b, law (16)/(17)
    ``law`` with k = (2, 5, 10): every depth mode with Re < 0), from the depth poles [1/s] of the linearisation
    with the cavity ``gas``: ids under ``linear/`` for p_c frozen (the main result), ``linear/gas_balance/`` for
    the model's gas balance linearised. ``refined_open_depth``: the open-loop depth poles with smaller Jacobian steps
    (:func:`refined_depth_poles`), given for a slow mode (growth within Fig. 9's run small); the open loop then
    counts as unstable only if they have a pole with Re > 0 too."""
    from .report import tagged_note
    from .results import compare

    beta_id = f"{beta:g}"
    prefix, open_text, closed_text = (
        ("linear/", "", "") if gas == "frozen" else
        ("linear/gas_balance/", "with the model's gas balance linearised (the p_c-frozen check above: "
                                "linear/depth_mode_open_loop_unstable): ", "with the model's gas balance linearised: "))
    open_unstable = bool(open_depth.size and np.max(open_depth.real) > 0.0)
    refined = ""
    if refined_open_depth is not None:
        refined_depth = np.asarray(refined_open_depth)
        confirmed = bool(refined_depth.size and np.max(refined_depth.real) > 0.0)
        refined = (f"; with {REFINED_STEP_FACTOR:g} x the Jacobian steps {_pole_text(refined_depth)} 1/s: the sign "
                   + ("is resolved" if confirmed == open_unstable else "is not resolved, so no verdict"))
        open_unstable = open_unstable and confirmed
    extrapolated = extrapolation_text(extrapolated_delta_z)
    closed_stable = bool(closed_depth.size and np.max(closed_depth.real) < 0.0)
    growth = ""
    if open_unstable:
        # how fast: a growth rate of 0.001 1/s passes the sign test but needs ~1000 s to grow by e (an audit of
        # 2026-12-13: the 90-180 deg cones' modes at +0.001 to +0.005 1/s), while Fig. 9 lasts 500 m / 120 m/s
        e_folding = 1.0 / float(np.max(open_depth.real))
        growth = (f"; e-folding time 1 / Re = {e_folding:.3g} s against the {PAPER_RUN_DISTANCE / PAPER_SPEED:.3g} s "
                  f"of Fig. 9's {PAPER_RUN_DISTANCE:g} m at {PAPER_SPEED:g} m/s"
                  + (" (the growth within the figure's run is small)" if _grows_slowly(open_depth) else ""))
    return [
        compare(f"{prefix}depth_mode_open_loop_unstable/{beta_id}", float(open_unstable), 1.0, "1", 0.0,
                "paper section 7, Fig. 9 a: the balanced motion is unstable in depth for any beta_n",
                note=tagged_note("predicted", f"{open_text}1 = a depth mode (|s| < {DEPTH_MODE_LIMIT:g} rad/s) "
                                              f"with Re > 0: {_pole_text(open_depth)} 1/s{growth}{refined}"
                                              f"{extrapolated}")),
        compare(f"{prefix}depth_mode_closed_loop_stable/{beta_id}", float(closed_stable), 1.0, "1", 0.0,
                NEAR_CRITICAL_SOURCE if extrapolated_delta_z is not None else
                f"paper section 7, Fig. 9 b: law ({law}), k = (2, 5, 10) stabilises the depth",
                note=tagged_note("predicted", f"{closed_text}1 = every depth mode with Re < 0: "
                                              f"{_pole_text(closed_depth)} 1/s{extrapolated}")),
    ]


def _grows_slowly(depth_poles) -> bool:
    """True when the fastest-growing of ``depth_poles`` [1/s] grows, but by less than e over Fig. 9's run:
    0 < max Re < V / s (120 m/s over 500 m, [P] sections 5 and 7)."""
    depth_poles = np.asarray(depth_poles)
    return bool(depth_poles.size) and 0.0 < float(np.max(depth_poles.real)) < PAPER_SPEED / PAPER_RUN_DISTANCE


#: The paper's words on the stabilisation near beta_cr ([P] section 7), for the closed-loop checks at the balances that
#: continue eq. (1) beyond its 20 deg (80, 90 deg: |delta_z*| 24.7, 65 deg), where Table 3 is checked by its sign and
#: (since 2026-12-14) its values.
NEAR_CRITICAL_SOURCE = ("paper section 7: law (16)/(17), k = (2, 5, 10), shown stabilising at 40 deg only (Fig. 9 b); "
                        "'for the cone angles close to the critical value beta_n = 86.85 deg this motion stabilization "
                        "system will not work'")


def extrapolation_text(delta_z: float | None) -> str:
    """The sentence a linear check's note carries at a balance with |delta_z*| > 20 deg.

    Parameters
    ----------
    delta_z : float or None
        The balance's rotary angle delta_z* [rad]; None for a balance within eq. (1)'s domain (the text is then "").
    """
    if delta_z is None:
        return ""
    return (f"; the balance continues eq. (1) beyond its 20 deg (delta_z* = {math.degrees(delta_z):+.2f} deg; Table 3 "
            f"continues it there too, table3/sign and table3/delta_z): this point is outside the lift law's domain")


def closed_loop_check(beta: float, law: int, roots, extrapolated_delta_z: float | None = None):
    """``linear/closed_loop_all_modes_stable/<beta>``: 1 if every closed-loop root (Pade poles confirmed with the exact
    delay) has Re < 0, reference 1 ([P] section 7, Fig. 9 b).

    A failure is tagged "not reproduced" (the documented disagreement, docs/linearisation.md) only when every unstable
    root is one of the fast delay-planing modes (|s| > :data:`DEPTH_MODE_LIMIT`), the modes the nonlinear model bounds
    as a contact/no-contact cycle; an unstable depth mode (|s| < the limit) is a plain failure, and the note names
    the fast modes only when there are some (an audit of 2026-12-13: every failure was tagged and described as
    fast modes, whatever the unstable roots were).

    Parameters
    ----------
    beta : float
        Cone angle [deg] (the id's last segment).
    law : int
        The stabilisation law, 16 or 17 (named in the source).
    roots : array_like of complex
        The closed-loop roots [1/s].
    extrapolated_delta_z : float or None
        delta_z* [rad] of a balance beyond eq. (1)'s 20 deg (:func:`extrapolation_text`), else None.

    Returns
    -------
    validation.results.Check
    """
    from .report import tagged_note
    from .results import compare

    roots = np.asarray(roots)
    unstable = roots[roots.real > 0.0]
    fast = unstable[np.abs(unstable) > DEPTH_MODE_LIMIT]
    slow = unstable[np.abs(unstable) <= DEPTH_MODE_LIMIT]
    stable = bool(_max_real(roots) < 0.0)  # as TrimAnalysis.closed_loop_stable
    text = (f"1 = every closed-loop mode with Re < 0; unstable modes (Pade poles confirmed as roots with the "
            f"exact delay, delay_root): {_pole_text(unstable)} 1/s")
    if fast.size:
        text += (f"; {_pole_text(fast)} 1/s: the fast delay-planing modes (|s| > {DEPTH_MODE_LIMIT:g} rad/s) of "
                 f"continuous planing; the nonlinear model turns them into a bounded contact/no-contact cycle; "
                 f"docs/linearisation.md")
    if slow.size:
        text += (f"; {_pole_text(slow)} 1/s: an unstable depth mode (|s| <= {DEPTH_MODE_LIMIT:g} rad/s), not the "
                 f"documented fast planing modes")
    text += extrapolation_text(extrapolated_delta_z)
    documented = bool(unstable.size) and not slow.size
    note = (tagged_note("predicted", text) if stable or not documented
            else tagged_note("not reproduced", f"predicted: {text}"))
    source = (NEAR_CRITICAL_SOURCE if extrapolated_delta_z is not None else
              f"paper section 7, Fig. 9 b: law ({law}), k = (2, 5, 10) stabilises the motion")
    return compare(f"linear/closed_loop_all_modes_stable/{beta:g}", float(stable), 1.0, "1", 0.0, source, note=note)


def run(out_dir) -> list:
    """The ``linear`` part of ``python -m validation``: checks and figures (PNG) into ``out_dir``.

    The checks are built here from this module's numbers (the rig's: :func:`_rig_checks`); the tables are
    printed and ``out_dir/linear_points.csv`` (:func:`results_table`, the Table 3 balances) and
    ``out_dir/linear_rig_points.csv`` written; the figures are :mod:`validation.figures_linear`'s.

    Parameters
    ----------
    out_dir : str or pathlib.Path
        The report folder; the figures go to its ``figures/`` (:func:`validation.report.register_figure`).

    Returns
    -------
    list of validation.results.Check
    """
    from pathlib import Path

    import matplotlib.pyplot as plt

    from . import figures_linear  # plotting only; imported here, so that this module imports no matplotlib
    from .report import register_figure, tagged_note
    from .results import compare

    out_dir = Path(out_dir)
    checks = []
    analyses = {beta: cached_analysis(beta) for beta in TABLE3_CONE_ANGLES_DEG}
    print("linear: longitudinal poles and margins at the balanced points (Pade order %d)" % DEFAULT_PADE_ORDER,
          flush=True)
    table = results_table(analyses)
    print(table.to_string(index=False), flush=True)
    table.to_csv(out_dir / "linear_points.csv", index=False)
    for beta, result in analyses.items():
        if result is None:
            continue
        law = result.trim.stabilizer.law
        beyond = result.trim.delta_z if result.trim.extrapolated else None  # 80, 90 deg: eq. (1) beyond 20 deg
        open_depth = result.open_loop_depth_poles
        checks += _depth_mode_checks(beta, open_depth, result.closed_loop_depth_poles, law, extrapolated_delta_z=beyond,
                                     refined_open_depth=(refined_depth_poles(result.trim)
                                                         if _grows_slowly(open_depth) else None))
        checks.append(closed_loop_check(beta, law, result.closed_loop_roots, extrapolated_delta_z=beyond))

    # The same section 7 verdicts with the model's own gas balance linearised (docs/linearisation.md section 8):
    # the frozen p_c above is the main result, as for the rig; this says whether the verdicts hold for the
    # cavity gas the nonlinear model runs with (cavity_pressure_mode 0, the default).
    print("linear: depth modes with the model's gas balance linearised (docs/linearisation.md section 8)", flush=True)
    for beta in TABLE3_CONE_ANGLES_DEG:
        if analyses.get(beta) is None:
            continue
        trim = cached_trim(beta)
        open_depth, closed_depth = depth_modes(trim, gas="balance")
        print(f"  {beta:g} deg: open loop {_pole_text(open_depth)}, law ({trim.stabilizer.law}) "
              f"{_pole_text(closed_depth)} 1/s", flush=True)
        checks += _depth_mode_checks(beta, open_depth, closed_depth, trim.stabilizer.law, gas="balance",
                                     extrapolated_delta_z=trim.delta_z if trim.extrapolated else None)

    checks.append(root_count_check(
        "linear/unstable_root_count/vehicle",
        [(f"{beta:g} deg {loop}", getattr(result, f"{loop}_loop_root_count"), getattr(result, f"{loop}_loop_roots"))
         for beta, result in analyses.items() if result is not None for loop in ("open", "closed")],
        "argument principle (winding number of det M along the right half disc) against the confirmed modes: "
        "no unstable root missed (numerical verification, no paper value)"))

    convergence = pade_convergence(cached_trim(40.0), orders=(DEFAULT_PADE_ORDER, DEFAULT_PADE_ORDER + 2))
    low, high = convergence["closed_loop_max_real [1/s]"]
    checks.append(compare("linear/pade_convergence/40", low, high, "1/s", 0.01,
                          f"Pade order {DEFAULT_PADE_ORDER} against {DEFAULT_PADE_ORDER + 2}: rightmost closed-loop "
                          f"pole, beta_n = 40 deg (numerical convergence, no paper value)", tolerance_kind="relative",
                          note=tagged_note("verification", "Pade approximation of the cavity transit delay; this pole "
                                                           "is the closed loop's depth mode (|s| tau ~ 0.3), which "
                                                           "hardly depends on the order (even order 1 is within 0.4 "
                                                           "%): the open-loop check beside it is the one that moves")))
    # the open loop's rightmost resolved pole is the planing-delay mode, which does depend on the order (20.3 / 4.30
    # / 2.69 / 2.58 1/s at orders 1 / 2 / 3 / 4, 2.5787 at 6 and 8; an audit of 2026-12-13 found the closed-loop check
    # above unable to fail)
    low, high = convergence["open_loop_max_real [1/s]"]
    checks.append(compare("linear/pade_convergence/open_loop/40", low, high, "1/s", 0.01,
                          f"Pade order {DEFAULT_PADE_ORDER} against {DEFAULT_PADE_ORDER + 2}: rightmost open-loop "
                          f"pole with |s| tau <= {DEFAULT_PADE_ORDER}, beta_n = 40 deg (numerical convergence, no "
                          f"paper value)", tolerance_kind="relative",
                          note=tagged_note("verification", "Pade approximation of the cavity transit delay: the "
                                                           "planing-delay mode, which at orders 1-3 lies 4-690 % off")))
    print(pade_convergence(cached_trim(40.0)).to_string(index=False), flush=True)

    study = gain_study(cached_trim(40.0), jacobians=analyses[40.0].jacobians)
    print("linear: law (17) structure, beta_n = 40 deg: the 5 best gain sets of the grid "
          f"{GAIN_STUDY_VALUES}:", flush=True)
    print(study.head(5).to_string(index=False), flush=True)

    response = perturbation_response(40.0, duration=PERTURBATION_DURATION, internal_step=PERTURBATION_STEP)
    agreement = {}
    for quantity, unit, tolerance in (("height", "m", 0.02), ("pitch", "rad", 0.10)):
        nonlinear, linear = response[f"nonlinear {quantity} [{unit}]"], response[f"linear {quantity} [{unit}]"]
        error = float(np.max(np.abs(nonlinear - linear)) / np.max(np.abs(nonlinear)))
        agreement[quantity] = (error, tolerance)
        checks.append(compare(f"linear/nonlinear_agreement/{quantity}/40", error, 0.0, "1", tolerance,
                              "difference of two nonlinear Simulation runs (pitch-rate perturbation 0.01 rad/s, "
                              f"{PERTURBATION_DURATION:g} s, step {PERTURBATION_STEP:g} s, p_c frozen) vs the "
                              "linear model",
                              note=tagged_note("verification", "max |nonlinear - linear| / max |nonlinear|")))

    reference = cached_trim(40.0)
    grid = np.radians(np.arange(30.0, 180.0 + 1e-9, 0.5))
    moment, force = control_effectiveness(grid, reference)
    root = math.degrees(effectiveness_root(grid, moment))
    root_force = math.degrees(effectiveness_root(grid, force))
    checks += effectiveness_checks(root, root_force)

    figures = [
        ("effectiveness", figures_linear.plot_effectiveness(np.degrees(grid), moment, force, (root, root_force)),
         "Control effectiveness dM_z/d(delta_z), dF_y/d(delta_z) against beta_n (cavity frozen, at the 40 deg "
         "balance's speed, depth, sigma and psi*), each with its own root, and zoomed on beta_cr with the checks' "
         "band",
         "beta_cr = 86.85 deg", "+/- 0.05 deg", "paper section 3, eq. (2)"),
        ("poles", figures_linear.plot_pole_map(analyses),
         "Open-loop (delta_z held) and closed-loop (law (17) below beta_cr, (16) above, k = (2, 5, 10)) "
         f"longitudinal Pade poles (order {DEFAULT_PADE_ORDER}, p_c frozen) at the Table 3 balances; lower row: "
         f"the depth modes (|s| < {DEPTH_MODE_LIMIT:g} rad/s) the section 7 checks read; a marker per cone angle, "
         f"Re s > 0 shaded, closed-loop roots with Re s > 0 ringed in red; table: linear_points.csv (per balance "
         f"the trim, poles and margins, and every gain crossover of the exact-delay loop with its phase margin and "
         f"delay margin (PM mod 360 deg) / omega; 'delay margin [ms]', the smallest, is the extra loop delay "
         f"(actuator, sensor, sampling: the model has none) at which the closed loop loses stability, no paper "
         f"value, no check)",
         "section 7: depth modes open loop unstable (Re > 0), closed loop stable (Re < 0)", "sign of Re",
         "paper section 7, Fig. 9 (open loop unstable for any beta_n, law (16)/(17) stabilises)"),
    ]
    figures.append(("perturbation", figures_linear.plot_perturbation(response, agreement),
                    "Response to a pitch-rate perturbation of 0.01 rad/s, beta_n = 40 deg, open loop (delta_z held "
                    f"at delta_z*): linear model (Pade order {DEFAULT_PADE_ORDER}) vs the difference of two nonlinear "
                    "Simulation runs (true unsteady cavity), both with p_c frozen at the trim",
                    "difference of two nonlinear runs", "2 % (height), 10 % (pitch) of the peak",
                    "supercav_fmu.simulation (the model itself)"))
    # what the loop figures show beside the curves (a review of 2026-12-13 found their captions' fields empty)
    margin_figure_fields = ("the margins supercav margins prints (the checks linear/closed_loop*)",
                            "the same numbers (marks drawn from linear.margin_marks)",
                            "paper section 7 (laws (16)/(17), k = (2, 5, 10)); ct.stability_margins")
    for beta in (40.0, 180.0):
        result = analyses.get(beta)
        if result is not None:
            delay = result.delay_margins
            delay_text = (f"its delay margin is {1e3 * delay.delay_margin:.4g} ms at {delay.binding_crossover:.4g} "
                          f"rad/s (the smallest extra loop delay that destabilises it)" if result.closed_loop_stable
                          else "its closed loop is unstable: no delay margin")
            figures.append((f"bode_{beta:g}", figures_linear.plot_bode(result, beta, delay,
                                                                         result.closed_loop_stable),
                            f"Bode plot of the loop broken at delta_z (full and depth-mode loops), "
                            f"beta_n = {beta:g} deg; "
                            f"the full loop (exact delay) crosses |L| = 1 {delay.gain_crossovers.size} time(s), "
                            f"{delay_text}; every crossover: linear_points.csv",
                            *margin_figure_fields))
            figures.append((f"nyquist_{beta:g}", figures_linear.plot_nyquist(result, beta),
                            f"Nyquist plots of the loop broken at delta_z (full and depth-mode loops), "
                            f"beta_n = {beta:g} deg; below, the same curves near -1", *margin_figure_fields))
    rig_analyses = {}
    for speed in RIG_SPEEDS:
        for cone in RIG_CONE_ANGLES_DEG:
            result = rig_point_analysis(speed, cone)
            if result is not None:
                rig_analyses[(speed, cone)] = result
    reference = tank_ricochet_frequency()
    rig_table = rig_results_table()
    print("linear: the towing-tank rig linearised about its trims (delta_z = 0; ASSUMED rig):", flush=True)
    print(rig_table.to_string(index=False), flush=True)
    rig_table.to_csv(out_dir / "linear_rig_points.csv", index=False)
    from . import body_wetting  # the planing law's domain at the same trims (docs/rig-runs.md section 18)

    wetting_points = body_wetting.wetting_points(
        {beta: result.trim for beta, result in analyses.items() if result is not None},
        {key: result.trim for key, result in rig_analyses.items()})
    wetting_table = body_wetting.wetting_table(wetting_points)
    print("linear: the body in its steady cavity at those trims (the transom planing law's domain):", flush=True)
    print(wetting_table.to_string(index=False), flush=True)
    wetting_table.to_csv(out_dir / "body_wetting.csv", index=False)
    checks.extend(body_wetting.wetting_checks(wetting_points))
    forebody = {(float(row["speed [m/s]"]), float(row["beta_n [deg]"])): float(row["forebody wetted [m]"])
                for _, row in wetting_table.iterrows() if row["kind"] == "rig"}
    checks.extend(_rig_checks(rig_analyses, reference, forebody))
    figures.append(("body_wetting", figures_linear.plot_body_wetting(body_wetting.clearance_profiles(wetting_points),
                                                                       wetting_table),
                    "Clearance of the body surface to the cavity wall along the body at the Table 3 balances and at "
                    "the rig's linearised trims (each in its own developed steady cavity); table: body_wetting.csv",
                    "the transom planing law's domain: wetted at the transom only, nose frustum dry", "exact",
                    "supercav_fmu.planing (Logvinovich's relation, Dzielski & Kurdila 2003)"))
    from .rig import FREQUENCY_TOLERANCE as rig_frequency_tolerance

    gas_analyses = {key: cached_rig_analysis(key[0], key[1], result.trim.contact, result.order, "equilibrium")
                    for key, result in rig_analyses.items()}
    figures.append(("rig", figures_linear.plot_rig(rig_analyses, reference.value, gas_analyses,
                                                    rig_frequency_tolerance),
                    f"Rig trims at delta_z = 0 ({_rig_contact_text(rig_analyses)}): resolved poles (markers: "
                    "p_c frozen, the pitch-mode checks; dots: the gas in equilibrium, the trim-stability checks) "
                    "and the Bode plot delta_z -> pitch at 40 deg; table: linear_rig_points.csv",
                    "the tank's ricochet frequency", "9 % (one video frame per period)", "paper section 10"))
    for name, figure, caption, compared, tolerance, source in figures:
        try:
            register_figure(out_dir, PART, name, caption=caption, compared_with=compared, tolerance=tolerance,
                            source=source, figure=figure)
        finally:
            plt.close(figure)
    return checks


if __name__ == "__main__":  # python -m validation.linear: `supercav margins` (validation.margins_cli)
    from validation.margins_cli import margins_main

    sys.exit(margins_main())
