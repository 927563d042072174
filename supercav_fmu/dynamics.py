"""The equations of motion, in one place.

The vehicle is a 6-DOF rigid body (``rigid_body``) moving in its own unsteady cavity
(``cavity_unsteady``). The loads on it (paper section 3, items 1-6):

1. the cavitator force at the cavitator's real local inflow, body rates included (eqs. 1-3, 11-13);
2. planing / ricochet of the afterbody on the cavity wall, from the immersion of the transom in the
   unsteady cavity (shape and axis offset) in any direction around the axis (``planing``);
3. the cavity-piercing fins (``fins``);
4. gravity;
5. thrust along the body axis through the mass centre holding the speed (``speed_mode = 0``), or no
   thrust (``speed_mode = 1``);
6. the skin friction and buoyancy of the part of the body behind the cavity closure (partial
   cavitation; paper section 9, F_bx).

Frames and signs: ``docs/architecture.md``. Loads are returned as the force in the earth frame and
the moment about the mass centre in body axes, the form ``rigid_body`` integrates.

Modelling choices that the paper does not state (each also in docs/vehicle.md):

* The planing incidence is the angle between the body generatrix and the cavity wall in the plane
  of contact, from two cavity sections 0.1 m apart at the transom, plus the transom's velocity into
  the wall, relative to the cavity profile travelling with the cavitator, divided by the speed
  (the immersion-rate term of the unsteady planing relations; zero in steady motion).
* The cavity is advanced once per time step; an RK4 stage at time tau into the step sees the cavity of
  that instant (:func:`_rk4_in_cavity`, ``loads(stage_time=...)``): every section where it was born,
  aged by tau (area and area rate, eq. (7) with p_c held over the step), and the quasi-steady frontal
  part at the cavitator, moved along the path by its advance (docs/vehicle.md "The step of the section
  7 runs"; until 2026-12-14 the whole snapshot moved with the cavitator, exact in steady motion only).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from . import fins as fins_module
from . import friction
from . import planing as planing_module
from .cavitator import Cavitator, cavitator_loads_kernel, cavitator_parameters_from_values
from .cavity_unsteady import (LIFT_OFFSET_CHOICES, _cone, _disc_search_start, _offset_vectors, _query_point,
                              _query_point_from, _section_normal_sines, set_stage_lift_offsets, stage_cavitator)
from .checks import ParameterError, RangeError
from .fast_paths import cross3 as _cross3
from .fast_paths import all_finite, jit, jitable
from .frames import ZeroQuaternionError, euler_angles_kernel, rotation_matrix, rotation_rows
from .rigid_body import RigidBody, derivative_kernel, rk4_kernel_from
from .vehicle import Vehicle, _frustum_radius
from .water import Water

#: Stations of the planing model "strip" along the body [1]: evenly spaced, the last at the transom (CHOICE: about
#: 0.1 m apart on the section 5 vehicle, 25 mm on the tank rig; docs/physics-planing-fins.md section 3b).
STRIP_STATIONS = 48

#: Distance between the two cavity points that give the wall slope at the transom [m]
#: (ASSUMPTION: short against the 5 m body; at the default step the section spacing V h = 0.12 m
#: is larger, so the slope comes from the cubic-Hermite interpolation between sections).
WALL_SLOPE_BASE = 0.1

PLANING_MODELS = planing_module.PLANING_MODELS
FIN_MODELS = fins_module.FIN_MODELS
CAVITATOR_FORCE_AXES = ("body", "flow")
#: Natural frequency of the ideal roll stabilisation [rad/s] (ASSUMPTION, docs/vehicle.md).
ROLL_CONTROL_FREQUENCY = 30.0


@dataclass
class Controls:
    """Control inputs of the vehicle, SI/radians.

    Attributes
    ----------
    delta_z, delta_y : float
        Cavitator rotary angles [rad] (docs/architecture.md).
    fin_deflection : float
        Deflection of the vertical fins [rad], positive turns the fins' leading edges to port (trailing edges to
        starboard): the fin force pushes the tail to port and yaws the nose to starboard (``autopilot``
        ``ProgramPathController.fin_deflection``; docs/vehicle.md).
    cone_angle : float
        Cone angle beta_n [rad].
    """

    delta_z: float = 0.0
    delta_y: float = 0.0
    fin_deflection: float = 0.0
    cone_angle: float = math.radians(40.0)


@dataclass
class Loads:
    """Loads on the vehicle and what they are made of (for outputs and plots).

    Attributes
    ----------
    force_earth : ndarray (3,)
        Total force [N] in the earth frame.
    moment_body : ndarray (3,)
        Total moment about the mass centre [N m] in body axes.
    cavitator_drag, cavitator_lift : float
        [N], along and normal to the cavitator's inflow.
    cavitator_lift_coefficient : float
        c_y of eq. (1) (signed, along the lift direction) [1].
    cavitator_lift_direction_earth : ndarray (3,)
    planing_force : float
        Normal planing force [N] (0 without contact).
    wall_contact : int
        0 none, 1 lower wall, 2 upper wall, 3 elsewhere.
    immersion : float
        Transom immersion into the wall [m] (negative: clearance).
    fin_force_body : ndarray (3,)
    thrust : float
        [N] along the body axis.
    wetted_length : float
        Length of body behind the cavity closure [m].
    body_friction : float
        Skin friction of the wetted part [N].
    """

    force_earth: np.ndarray
    moment_body: np.ndarray
    cavitator_drag: float
    cavitator_lift: float
    cavitator_lift_coefficient: float
    cavitator_lift_direction_earth: np.ndarray
    planing_force: float
    wall_contact: int
    immersion: float
    fin_force_body: np.ndarray
    thrust: float
    wetted_length: float
    body_friction: float


def _cross(a, b):
    return np.array(_cross3(a, b))


@jitable
def wall_contact_code(direction_earth) -> int:
    """0 none is decided by the caller; 1 lower wall, 2 upper wall, 3 elsewhere (side walls).

    The contact direction (from the cavity centre towards the body) within 45 deg of straight down
    is the lower wall, within 45 deg of straight up the upper wall.
    """
    vertical = direction_earth[1]
    if vertical <= -math.sqrt(0.5):
        return 1
    if vertical >= math.sqrt(0.5):
        return 2
    return 3


#: Default number of body stations of :meth:`VehicleDynamics.body_wetting` (evenly spaced, the last at the
#: transom; CHOICE: a station every 1 % of the length).
BODY_WETTING_STATIONS = 100


def _check_cavity_laid(cavity, where: str) -> None:
    """ParameterError naming ``where`` when ``cavity`` holds no section yet (the compiled entry points read its
    arrays)."""
    if cavity._cavitator[-1] == 0.0:
        raise ParameterError(f"{where}: the cavity is empty; call initialize_steady or advance first")


class VehicleDynamics:
    """Loads and state derivative of the vehicle in its cavity.

    Parameters
    ----------
    vehicle : Vehicle
    water : Water
    cavitator : Cavitator
        Sized cavitator (base diameter fixed; its cone angle follows ``Controls.cone_angle``).
    planing_model : str
        One of :data:`PLANING_MODELS`.
    fin_model : str
        One of :data:`FIN_MODELS`.
    fin_wetting : int
        Index of ``fins.FIN_WETTING``: 0 the ventilated fin law always (default), 1 the fully wetted plate
        where a fin does not pierce the cavity (``fins`` module docstring).
    fin_wetting_band : float
        Width of the blend band of ``fin_wetting = 1`` [fin chords] > 0 (ASSUMPTION, ``fins``).
    speed_mode : int
        0: thrust along the axis holds the speed; 1: no thrust.
    cavity_axis_lift : {"section", "current"}
        Which cavitator lift bends the cavity axis by eq. (9) in the cavities this object lays
        (``UnsteadyCavity(lift_offset=...)``; docs/physics-cavity.md).
    """

    def __init__(self, vehicle: Vehicle, water: Water, cavitator: Cavitator,
                 planing_model: str = "logvinovich", fin_model: str = "tulin", speed_mode: int = 0,
                 cavitator_force_axes: str = "body", roll_control: bool = True,
                 planing_rate_factor: float = 1.0, cavity_axis_lift: str = "section", fin_wetting: int = 0,
                 fin_wetting_band: float = fins_module.DEFAULT_WETTING_BAND):
        if planing_model not in PLANING_MODELS:
            raise ValueError(f"VehicleDynamics: planing_model = {planing_model!r} is not one of {PLANING_MODELS}")
        if fin_model not in FIN_MODELS:
            raise ValueError(f"VehicleDynamics: fin_model = {fin_model!r} is not one of {FIN_MODELS}")
        if speed_mode not in (0, 1):
            raise ValueError(f"VehicleDynamics: speed_mode = {speed_mode!r} is not 0 (held) or 1 (free)")
        if cavitator_force_axes not in CAVITATOR_FORCE_AXES:
            raise ValueError(f"VehicleDynamics: cavitator_force_axes = {cavitator_force_axes!r} is not one of "
                             f"{CAVITATOR_FORCE_AXES}")
        fins_module.check_wetting("VehicleDynamics", fin_wetting, fin_wetting_band)
        self.fin_wetting = int(fin_wetting)
        self.fin_wetting_band = float(fin_wetting_band)
        self.cavitator_force_axes = cavitator_force_axes
        self.roll_control = bool(roll_control)
        if not (math.isfinite(planing_rate_factor) and planing_rate_factor >= 0.0):
            raise ValueError(f"VehicleDynamics: planing_rate_factor = {planing_rate_factor!r} is outside the valid "
                             "range [0, inf)")
        self.planing_rate_factor = float(planing_rate_factor)
        if cavity_axis_lift not in LIFT_OFFSET_CHOICES:
            raise ValueError(f"VehicleDynamics: cavity_axis_lift = {cavity_axis_lift!r} is not one of "
                             f"{LIFT_OFFSET_CHOICES}")
        self.cavity_axis_lift = cavity_axis_lift
        self.vehicle = vehicle
        self.water = water
        self.cavitator = cavitator
        self.planing_model = planing_model
        self.fin_model = fin_model
        self.speed_mode = speed_mode
        self.inertia = vehicle.inertia_tensor
        # body-axis positions relative to the mass centre [m]
        self.r_cavitator = np.array([vehicle.x_cg, 0.0, 0.0])
        self.r_transom = np.array([vehicle.x_cg - vehicle.length, 0.0, 0.0])
        self.r_transom_forward = self.r_transom + np.array([WALL_SLOPE_BASE, 0.0, 0.0])
        self.cavitator_radius = 0.5 * cavitator.base_diameter
        self.gravity_force = np.array([0.0, -vehicle.mass * water.gravity, 0.0])
        self.rigid_body = RigidBody(vehicle.mass, self.inertia)
        self.fin_set = fins_module.FinSet.from_fin_geometries(vehicle.fins, origin_station=vehicle.x_cg)
        # fin stations on the body axis, relative to the mass centre (body axes)
        stations = sorted({fin.station for fin in vehicle.fins})
        self.r_fin_stations = [np.array([vehicle.x_cg - station, 0.0, 0.0]) for station in stations]
        # Plain-float copies for the time loop (loads() works on tuples of floats, speed)
        self._r_cavitator = tuple(self.r_cavitator.tolist())
        self._r_transom = tuple(self.r_transom.tolist())
        self._r_transom_forward = tuple(self.r_transom_forward.tolist())
        self._r_fin_stations = [tuple(r.tolist()) for r in self.r_fin_stations]
        self._gravity_components = tuple(self.gravity_force.tolist())
        self._density = float(water.density)
        self._viscosity = float(water.kinematic_viscosity)
        self._inertia_xx = float(self.inertia[0, 0])
        #: index in r_fin_stations of each fin's station (FinSet order = vehicle.fins order)
        self._fin_station_index = [stations.index(fin.station) for fin in vehicle.fins]
        self._fin_options = ({"reference_area": cavitator.base_area} if fin_model == "dzielski-kurdila" else {})
        self._fin_options.update(wetting=self.fin_wetting, wetting_band=self.fin_wetting_band)
        self._deflected_fins = None
        # body_wetting's default stations and the body radii there, read-only: handed out in every BodyWetting
        self._wetting_stations = np.linspace(0.0, vehicle.length, BODY_WETTING_STATIONS + 1)[1:]
        self._wetting_radii = np.array(vehicle.radius_at(self._wetting_stations, self.cavitator_radius), dtype=float)
        self._wetting_stations.setflags(write=False)
        self._wetting_radii.setflags(write=False)
        # the constants of loads_kernel as arrays (compiled entry points take arrays and floats:
        # numba types those at C speed, tuples in Python), unpacked by _unpack_model
        self._model_arrays = (
            np.array([*self._r_cavitator, *self._r_transom, *self._r_transom_forward, *self._gravity_components,
                      self._density, self._viscosity, float(water.gravity), float(water.atmospheric_pressure),
                      self._inertia_xx, float(vehicle.body_radius), float(vehicle.length),
                      float(vehicle.cylinder_start), float(vehicle.x_cg), float(cavitator_force_axes == "flow"),
                      float(PLANING_MODELS.index(planing_model)), self.planing_rate_factor,
                      float(FIN_MODELS.index(fin_model)), float(cavitator.base_area), float(self.roll_control),
                      float(speed_mode), float(vehicle.mass), *self.inertia.ravel().tolist(),
                      *self.rigid_body.inverse_inertia.ravel().tolist(), float(self.fin_set is not None),
                      float(self.fin_wetting), self.fin_wetting_band, float(self.cavitator_radius)]),
            np.array(self._r_fin_stations, dtype=float).reshape(-1, 3),
            np.array(self._fin_station_index, dtype=np.int64))

    # ------------------------------------------------------------------------------------------
    def with_cavitator(self, cavitator: Cavitator) -> "VehicleDynamics":
        """The same vehicle, water and every load option of this object, with another ``cavitator`` (e.g. the
        equivalent cavitator of another cone angle). One place that lists the options, so that a caller
        comparing cone angles cannot drop one (review of 2026-12-13: linear.control_effectiveness passed five of
        the nine)."""
        return VehicleDynamics(self.vehicle, self.water, cavitator, self.planing_model, self.fin_model,
                               self.speed_mode, cavitator_force_axes=self.cavitator_force_axes,
                               roll_control=self.roll_control, planing_rate_factor=self.planing_rate_factor,
                               cavity_axis_lift=self.cavity_axis_lift, fin_wetting=self.fin_wetting,
                               fin_wetting_band=self.fin_wetting_band)

    def cavitator_position(self, state) -> np.ndarray:
        """Cavitator base centre in the earth frame [m]."""
        return self.cavitator_motion(state)[0]

    def cavitator_velocity(self, state) -> np.ndarray:
        """Velocity of the cavitator base relative to the water, earth frame [m/s]."""
        return self.cavitator_motion(state)[1]

    def cavitator_motion(self, state) -> np.ndarray:
        """(position, velocity relative to the water) of the cavitator base, earth frame: an array
        (2, 3) [m], [m/s]."""
        return _cavitator_motion_entry(np.asarray(state, dtype=float), self._model_arrays[0])

    def body_wetting(self, state, cavity, stations=None) -> "planing_module.BodyWetting":
        """Clearance of the whole body to the cavity wall at ``state``: the planing law's domain.

        A diagnostic, not a load: the model loads the afterbody at the transom only
        (``planing`` module docstring); :class:`planing.BodyWetting` says where else the body surface lies
        beyond the wall (e.g. the nose frustum of a model pitched into its cavity). The same geometry as
        :func:`planing.body_wetting` (at each station the least clearance round the body's section circle from
        four points and their first harmonic, five cavity queries), compiled.

        Parameters
        ----------
        state : ndarray (13,)
            Rigid-body state (``rigid_body`` module docstring).
        cavity : UnsteadyCavity
            The cavity (sections in the earth frame), e.g. ``Simulation.cavity``.
        stations : array_like, optional
            Body stations behind the cavitator base [m], increasing, in [0, L]; default
            :data:`BODY_WETTING_STATIONS` evenly spaced stations ending at the transom.

        Returns
        -------
        planing.BodyWetting
        """
        vehicle = self.vehicle
        if stations is None:
            stations, radii = self._wetting_stations, self._wetting_radii
        else:
            stations = planing_module.check_stations(stations, vehicle.length, "VehicleDynamics.body_wetting")
            radii = np.asarray(vehicle.radius_at(stations, self.cavitator_radius), dtype=float)
        _check_cavity_laid(cavity, "VehicleDynamics.body_wetting")
        clearance = self._clearance(state, cavity, stations, radii, True)
        return planing_module.BodyWetting(stations, clearance, float(vehicle.cylinder_start), float(vehicle.length))

    def _clearance(self, state, cavity, stations, radii, disc_search: bool) -> np.ndarray:
        """:func:`_body_clearance_entry` at ``state`` in ``cavity`` for stations and body radii [m] as given (no
        checks): :meth:`body_wetting`'s computation, with the disc search or the full search (tests, benchmarks)."""
        return _body_clearance_entry(np.asarray(state, dtype=float), stations, radii, float(self.vehicle.x_cg),
                                     cavity._sections, cavity._start, cavity._end, cavity._cavitator,
                                     float(cavity.time), disc_search)

    def loads(self, state, controls: Controls, cavity, cavity_pressure: float, cavity_shift=None,
              stage_time=None) -> Loads:
        """All loads on the vehicle at ``state`` against the cavity snapshot (optionally moved, below).

        Written on Python floats (3-vectors as tuples) with the unchecked kernels of the load
        modules (``Cavitator.loads_kernel``, ``planing.*_kernel``, ``fins.fin_set_force_moment``,
        ``frames.rotation_rows``): the state and the cavity are the simulation's own data, so the
        public functions' argument checks are not repeated at every RK4 stage (docs/performance.md).

        Parameters
        ----------
        state : ndarray (13,)
            Rigid-body state (``rigid_body`` module docstring).
        controls : Controls
        cavity : UnsteadyCavity
            The cavity (sections in the earth frame).
        cavity_pressure : float
            p_c [Pa].
        cavity_shift : ndarray (3,), optional
            How far [m] the cavity has moved with the cavitator along its path since the cavity
            snapshot was taken (within a time step). The cavity is queried at the points moved
            back by it and the centres found are moved forward by it: in steady motion this is
            exactly the cavity of the current instant (the section profile travels with the
            cavitator), where a frozen snapshot would show the transom sections one step too
            young (an error of V h |dR/dx|, 5 mm at h = 1 ms against a 1.4 mm immersion). Without
            ``stage_time`` the whole snapshot is moved: the time loop's stages until 2026-12-14, exact in steady
            motion only (docs/vehicle.md "The step of the section 7 runs").
        stage_time : float, optional
            With it [s], the cavity of the instant ``stage_time`` after the snapshot, as the time loop's RK4 stages
            see it (:func:`_rk4_in_cavity`): every section aged by ``stage_time`` where it was born (p_c held), and
            only the quasi-steady frontal part moved by ``cavity_shift`` (the cavitator's advance; zero if None).
        """
        return loads_from_values(self._load_values(state, controls, cavity, cavity_pressure, cavity_shift,
                                                   stage_time))

    def _load_values(self, state, controls: Controls, cavity, cavity_pressure: float, cavity_shift=None,
                     stage_time=None) -> tuple:
        """The tuple of :func:`loads_kernel` (arguments as :meth:`loads`)."""
        _check_cavity_laid(cavity, "UnsteadyCavity.query")
        shift = (0.0, 0.0, 0.0) if cavity_shift is None else tuple(float(c) for c in cavity_shift)
        if stage_time is None:
            return _loads_entry(np.asarray(state, dtype=float),
                                *self._kernel_inputs(controls, cavity, cavity_pressure), np.array(shift))
        return _loads_entry_stage(np.asarray(state, dtype=float),
                                  *self._kernel_inputs(controls, cavity, cavity_pressure), np.array(shift),
                                  float(stage_time))

    def cavitator_lift(self, state, controls: Controls, cavity, cavity_pressure: float) -> tuple:
        """The cavitator's signed lift coefficient c_y [1] and lift direction in earth axes (ndarray (3,)) at
        ``state`` (arguments as :meth:`loads`; the cavity only for the kernel's inputs): the lift of the section
        born at the end of a rig step (eq. (9), ``Simulation._step``)."""
        model_values, r_fin_stations, fin_station_index, cavitator_values, step_values = (
            self._kernel_inputs(controls, cavity, cavity_pressure)[:5])
        c_y, direction = _cavitator_lift_entry(np.asarray(state, dtype=float), model_values, r_fin_stations,
                                               fin_station_index, cavitator_values, step_values)
        return c_y, np.array(direction)

    def load_groups(self, state, controls: Controls, cavity, cavity_pressure: float,
                    cavity_shift=None, stage_time=None) -> tuple[Loads, dict]:
        """:meth:`loads` and the same loads split by group (:func:`load_groups_from_values`), from one
        evaluation of :func:`loads_kernel` (arguments as :meth:`loads`)."""
        values = self._load_values(state, controls, cavity, cavity_pressure, cavity_shift, stage_time)
        return loads_from_values(values), load_groups_from_values(values, np.asarray(state, dtype=float),
                                                                  self.gravity_force)

    def _kernel_inputs(self, controls, cavity, cavity_pressure) -> tuple:
        """The arguments of the compiled entry points after the state, for controls and a cavity
        snapshot held over a time step: the model arrays (:func:`_unpack_model`), the cavitator's
        ``kernel_values``, the step values (delta_z, delta_y, p_c, cavity time, wetted length and
        lateral area of the body behind the closure; then for the stages, :func:`_stage_inputs`: whether p_inf is
        taken at the sections' displaced centres, whether eq. (9) bends the axis with the current lift, the cone's
        gamma and sqrt(c_x0) and D_n [m] for it), the (deflected) fin set's rows, the cavity's block of sections and
        its stored cavitator."""
        self.cavitator.cone_angle = controls.cone_angle
        fin_set = self.fin_set
        if fin_set is not None and controls.fin_deflection != 0.0:
            fin_set = self._deflected_fin_set(controls.fin_deflection)
        fin_rows = fin_set.kernel_array if fin_set is not None else np.zeros((0, 10))
        # 6. partial cavitation: the snapshot's closure, hence the wetted part, is the same at every
        # stage (the cavity_shift moves the profile along the path, not its length)
        wetted_length = max(0.0, self.vehicle.length - float(cavity.length))
        wetted_area = (self.vehicle.wetted_surface_behind(self.vehicle.length - wetted_length, self.cavitator_radius)
                       if wetted_length > 0.0 else 0.0)
        # eq. (9)'s axis lift of lift_offset "current" at each stage's own instant (_stage_inputs): the cone's gamma and
        # sqrt(c_x0) and D_n of the section the stage's state would give birth to
        lift_current = cavity._lift_offset_current
        _, sqrt_cx0, _, gamma = (cavity.cone_parameters(_cone(controls.cone_angle, "VehicleDynamics.loads"))
                                 if lift_current else (0.0, 0.0, 0.0, 0.0))
        step_values = np.array((controls.delta_z, controls.delta_y, cavity_pressure, cavity.time, wetted_length,
                                wetted_area, float(cavity._depth_at_centre), float(lift_current), gamma, sqrt_cx0,
                                float(self.cavitator.base_diameter)))
        # the whole (C-contiguous) section storage and the bounds of the living block: numba types a
        # contiguous array at C speed, a strided view through Python (about 1 us per argument)
        return (*self._model_arrays, self.cavitator.kernel_values(), step_values, fin_rows, cavity._sections,
                cavity._start, cavity._end, cavity._cavitator)

    def rk4_step_in_cavity(self, state, h, controls: Controls, cavity, cavity_pressure: float):
        """One RK4 step of the free vehicle (``rigid_body.rk4_kernel``) with the loads of
        :func:`loads_kernel` at every stage against the cavity of the stage's instant (the sections
        aged to it, the frontal part moved with the cavitator: :func:`_rk4_in_cavity`;
        ``Simulation.step``), in one compiled call (docs/performance.md).

        Returns
        -------
        new_state : ndarray (13,)
            At t + h (unnormalised and non-finite values as ``rigid_body.rk4_step``).
        start_loads : Loads
            The loads of the first stage (at ``state``, the unmoved snapshot).
        cavitator_motion : ndarray (2, 3)
            :meth:`cavitator_motion` at ``new_state``.
        """
        new_state, values, motion, _ = self.rk4_step_in_cavity_values(state, h, controls, cavity, cavity_pressure)
        return new_state, loads_from_values(values), motion

    def rk4_step_in_cavity_values(self, state, h, controls: Controls, cavity, cavity_pressure: float):
        """:meth:`rk4_step_in_cavity` with the first-stage loads as the tuple of :func:`loads_kernel`
        (the time loop reads a few of them by the ``VALUE_*`` indices and builds the :class:`Loads`
        with :func:`loads_from_values` only when it needs them all).

        Returns
        -------
        new_state : ndarray (13,)
        start_values : tuple of float
            The loads of the first stage, in the order of :func:`loads_from_values`.
        cavitator_motion : ndarray (2, 3)
        end_lift : tuple of 4 floats
            The cavitator's signed c_y and lift direction in earth axes (3) at ``new_state`` (the lift of the
            section born at t + h, eq. (9)); zeros when the new state is not finite.
        """
        if cavity._cavitator[-1] == 0.0:
            raise ParameterError("UnsteadyCavity.query: the cavity is empty; call initialize_steady or advance first")
        return _rk4_in_cavity(np.asarray(state, dtype=float), float(h),
                              *self._kernel_inputs(controls, cavity, cavity_pressure))

    def _cavitator_force_body(self, cav) -> np.ndarray:
        """Cavitator force in body axes from ``Cavitator.loads()`` (see
        :meth:`_cavitator_force_body_components`)."""
        f, d = cav.force, cav.lift_direction
        return np.array(cavitator_force_body_components(f[0], f[1], f[2], cav.drag, cav.lift, d[0], d[1], d[2],
                                                        self.cavitator_force_axes == "flow"))

    def _deflected_fin_set(self, deflection):
        """The fin set with a common rudder deflection [rad], cached for the last value."""
        cached = self._deflected_fins
        if cached is None or cached[0] != deflection:
            cached = (deflection, self.fin_set.with_common_deflection(about_y=deflection))
            self._deflected_fins = cached
        return cached[1]

    def pivot_inertia(self, pivot_body) -> float:
        """The rig's moment of inertia about the pivot's z_b axis, ``I_zz + m (d_x^2 + d_y^2)`` [kg m^2] (parallel
        axes; ``pivot_body`` the pivot relative to the mass centre in body axes [m], d = -pivot_body)."""
        d_x, d_y = -float(pivot_body[0]), -float(pivot_body[1])
        return float(self.inertia[2, 2] + self.vehicle.mass * (d_x * d_x + d_y * d_y))

    def pivot_derivative(self, state, loads: Loads, pivot_body) -> np.ndarray:
        """d state / dt of the towing-tank rig: free in pitch only about a pivot towed at constant velocity.

        Paper section 10, Fig. 14. The pivot moves with a constant velocity; the body rotates about
        the pivot's z axis (body z_b, horizontal). With ``d`` the vector from the pivot to the mass
        centre, ``I_P = I_zz + m (d_x^2 + d_y^2)`` (parallel axes, about z_b; = I_zz + m |d|^2 for the
        rig's pivot on the body axis), the moment of all loads about the pivot
        ``M_P = M_G + d x F`` gives ``d omega_z / dt = M_P,z / I_P``; ``omega_x = omega_y = 0``; the
        mass centre follows the constraint ``v = v_pivot + omega x d``,
        ``dv/dt = domega/dt x d + omega x (omega x d)``. The reaction of the rig carries the rest.

        Parameters
        ----------
        state : ndarray (13,)
            Consistent with the constraint (as :meth:`Simulation.initialize` makes it).
        loads : Loads
        pivot_body : ndarray (3,)
            Pivot relative to the mass centre in body axes [m].
        """
        rot = rotation_matrix(state[6:10])
        force_b = rot.T @ loads.force_earth
        d_b = -np.asarray(pivot_body, dtype=float)
        moment_pivot = loads.moment_body + _cross(d_b, force_b)
        inertia_pivot = self.pivot_inertia(pivot_body)
        omega_z = float(state[12])
        alpha_z = float(moment_pivot[2]) / inertia_pivot
        omega_b = np.array([0.0, 0.0, omega_z])
        accel_b = _cross(np.array([0.0, 0.0, alpha_z]), d_b) + _cross(omega_b, _cross(omega_b, d_b))
        q = state[6:10]
        derivative = np.empty(13)
        derivative[0:3] = state[3:6]
        derivative[3:6] = rot @ accel_b
        derivative[6] = 0.5 * (-q[3] * omega_z)
        derivative[7] = 0.5 * (q[2] * omega_z)
        derivative[8] = 0.5 * (-q[1] * omega_z)
        derivative[9] = 0.5 * (q[0] * omega_z)
        derivative[10:12] = 0.0
        derivative[12] = alpha_z
        return derivative

    def steady_cavity(self, state, controls: Controls, sigma: float, spacing: float, cavity=None,
                      iterations: int = 2):
        """The developed steady cavity of straight motion at ``state`` (eqs. 6-10).

        The cavity is laid along the direction of motion of the cavitator with the cavitator's
        lift coefficient of eq. (9) at that state; because the lift depends on sigma only (not on
        the cavity), two passes make the axis deformation consistent.

        Parameters
        ----------
        state : ndarray (13,)
        controls : Controls
        sigma : float
            Cavitation number at the cavitator [1].
        spacing : float
            Distance between sections [m] (V times the time step).
        cavity : UnsteadyCavity, optional
            Reused if given.

        Returns
        -------
        cavity : UnsteadyCavity
        cavity_pressure : float
            p_c consistent with sigma at the cavitator depth [Pa].
        """
        from .cavity_unsteady import UnsteadyCavity

        if cavity is None:
            cavity = UnsteadyCavity(lift_offset=self.cavity_axis_lift)
        water = self.water
        point = self.cavitator_position(state)
        velocity = self.cavitator_velocity(state)
        speed = math.sqrt(float(velocity @ velocity))
        direction = velocity / speed
        cavity_pressure = water.cavity_pressure_for_sigma(-point[1], sigma, speed)
        lift_coefficient, lift_direction = 0.0, (0.0, 1.0, 0.0)
        for _ in range(iterations):
            cavity.initialize_steady(0.0, point, direction, speed, self.cavitator.base_diameter,
                                     controls.cone_angle, sigma, water, spacing,
                                     lift_coefficient=lift_coefficient, lift_direction=lift_direction)
            loads = self.loads(state, controls, cavity, cavity_pressure)
            lift_coefficient, lift_direction = self.cavity_lift_input(loads)
        return cavity, cavity_pressure

    @staticmethod
    def cavity_lift_input(loads: Loads):
        """(|c_y|, unit lift direction in E) of the cavitator, the input of eq. (9)."""
        return VehicleDynamics.lift_input(loads.cavitator_lift_coefficient, loads.cavitator_lift_direction_earth)

    @staticmethod
    def lift_input(lift_coefficient, lift_direction):
        """(|c_y|, unit lift direction in E) of the cavitator's signed c_y and lift direction (3 floats)."""
        c_y, x, y, z = lift_input_kernel(float(lift_coefficient), float(lift_direction[0]), float(lift_direction[1]),
                                         float(lift_direction[2]))
        return c_y, (x, y, z)


class LoadModel(NamedTuple):
    """The constants of :func:`loads_kernel`: the vehicle, the water and the model options as floats,
    tuples and arrays (:func:`_unpack_model` of the arrays built once by :class:`VehicleDynamics`;
    compiled code reads the fields by name).

    Positions relative to the mass centre in body axes [m]; SI throughout.
    """

    r_cavitator: tuple
    r_transom: tuple
    r_transom_forward: tuple
    r_fin_stations: np.ndarray      # (stations, 3)
    fin_station_index: np.ndarray   # (fins,) index into r_fin_stations of each fin's station
    has_fins: bool
    gravity_force: tuple            # earth axes [N]
    density: float                  # [kg/m^3]
    viscosity: float                # kinematic [m^2/s]
    gravity: float                  # [m/s^2]
    atmospheric_pressure: float     # [Pa]
    inertia_xx: float               # [kg m^2]
    body_radius: float
    length: float
    cylinder_start: float
    x_cg: float
    force_axes_flow: bool           # cavitator_force_axes == "flow"
    planing_model: str
    planing_rate_factor: float
    fin_model: str
    fin_reference_area: float       # S_n, the "dzielski-kurdila" fin reference [m^2]
    roll_control: bool
    speed_mode: int
    mass: float
    inertia_rows: tuple
    inverse_inertia_rows: tuple
    fin_wetting: int                # index of fins.FIN_WETTING
    fin_wetting_band: float         # blend band of fin_wetting = 1 [fin chords]
    cavitator_radius: float         # R_n, the nose radius of the body's frustum [m]


@jitable
def _unpack_model(values, r_fin_stations, fin_station_index):
    """The :class:`LoadModel` of the arrays ``VehicleDynamics._model_arrays`` (same order)."""
    v = values
    return LoadModel((v[0], v[1], v[2]), (v[3], v[4], v[5]), (v[6], v[7], v[8]), r_fin_stations, fin_station_index,
                     v[47] != 0.0, (v[9], v[10], v[11]), v[12], v[13], v[14], v[15], v[16], v[17], v[18], v[19],
                     v[20], v[21] != 0.0, PLANING_MODELS[int(v[22])], v[23], FIN_MODELS[int(v[24])], v[25],
                     v[26] != 0.0, int(v[27]), v[28], ((v[29], v[30], v[31]), (v[32], v[33], v[34]), (v[35], v[36], v[37])),
                     ((v[38], v[39], v[40]), (v[41], v[42], v[43]), (v[44], v[45], v[46])), int(v[48]), v[49],
                     v[50])


#: Positions in the tuple of :func:`loads_kernel` of the values the time loop reads without a
#: :class:`Loads` (``Simulation.step``): the cavitator's signed c_y, its lift direction in E, the
#: transom's immersion.
VALUE_LIFT_COEFFICIENT = 8
VALUE_LIFT_DIRECTION = slice(9, 12)
VALUE_IMMERSION = 14
#: Positions of the load parts :func:`loads_kernel` returns after the :class:`Loads` fields.
VALUE_GROUP_PARTS = slice(21, 43)
#: The load groups of :func:`load_groups_from_values`.
LOAD_GROUPS = ("cavitator", "planing", "fins", "gravity", "other")


def load_groups_from_values(values, state, gravity_force_earth) -> dict:
    """The loads of :func:`loads_kernel`'s tuple ``values`` split by group, in body axes.

    Returns ``group -> (force_body (3,), moment_body (3,))`` for each of :data:`LOAD_GROUPS` (force [N] in body
    axes; moment [N m] about the mass centre, body axes): ``cavitator`` (eqs. 1-3, 11-13, at the cavitator
    base), ``planing`` (the planing normal force and pressure drag: the transom's, or with the law "strip" the
    sum of its stations'), ``fins``,
    ``gravity`` (``gravity_force_earth`` [N] at the mass centre, the model's weight) and ``other`` (skin
    friction and buoyancy of the body behind the closure, the thrust along the body axis, the roll
    stabilisation). The groups sum to the kernel's total force and moment up to round-off (the totals are
    summed in another order).
    """
    v = values
    parts = v[VALUE_GROUP_PARTS]
    rot = _rotation_rows_checked(state[6], state[7], state[8], state[9])
    to_body = lambda e: np.array(_to_body(rot, (e[0], e[1], e[2])))  # noqa: E731
    cavitator_f, cavitator_m = np.array(parts[0:3]), np.array(parts[3:6])
    planing_f, planing_m = to_body(parts[6:9]), np.array(parts[9:12])
    fins_f, fins_m = np.array(v[15:18]), np.array(parts[12:15])
    other_f = to_body(parts[15:18]) + np.array([v[18], 0.0, 0.0])
    other_m = np.array(parts[18:21]) + np.array([parts[21], 0.0, 0.0])
    return {"cavitator": (cavitator_f, cavitator_m), "planing": (planing_f, planing_m), "fins": (fins_f, fins_m),
            "gravity": (to_body(gravity_force_earth), np.zeros(3)), "other": (other_f, other_m)}


def loads_from_values(values) -> Loads:
    """The :class:`Loads` of the tuple returned by :func:`loads_kernel`."""
    return Loads(force_earth=np.array(values[0:3]), moment_body=np.array(values[3:6]), cavitator_drag=values[6],
                 cavitator_lift=values[7], cavitator_lift_coefficient=values[VALUE_LIFT_COEFFICIENT],
                 cavitator_lift_direction_earth=np.array(values[VALUE_LIFT_DIRECTION]), planing_force=values[12],
                 wall_contact=int(values[13]), immersion=values[VALUE_IMMERSION], fin_force_body=np.array(values[15:18]),
                 thrust=values[18], wetted_length=values[19], body_friction=values[20])


@jitable
def _cavitator_motion(state, r_cavitator):
    """Position and velocity (relative to the water) of the cavitator base, earth frame, as 3-tuples."""
    rot = _rotation_rows_checked(state[6], state[7], state[8], state[9])
    offset = _to_earth(rot, r_cavitator)
    rate = _to_earth(rot, _cross3((state[10], state[11], state[12]), r_cavitator))
    return ((state[0] + offset[0], state[1] + offset[1], state[2] + offset[2]),
            (state[3] + rate[0], state[4] + rate[1], state[5] + rate[2]))


@jitable
def lift_input_kernel(lift_coefficient, dx, dy, dz):
    """(|c_y|, unit lift direction in E as three floats) of the cavitator, the input of eq. (9),
    from the signed c_y and the lift direction of :func:`loads_kernel`."""
    norm = math.sqrt(dx * dx + dy * dy + dz * dz)
    if norm == 0.0 or lift_coefficient == 0.0:
        return 0.0, 0.0, 1.0, 0.0
    scale = math.copysign(1.0, lift_coefficient) / norm
    return abs(lift_coefficient), dx * scale, dy * scale, dz * scale


@jitable
def _cavitator_motion_array(state, r_cavitator):
    """:func:`_cavitator_motion` as an array (2, 3)."""
    point, velocity = _cavitator_motion(state, r_cavitator)
    motion = np.empty((2, 3))
    for k in range(3):
        motion[0, k] = point[k]
        motion[1, k] = velocity[k]
    return motion


@jit
def _cavitator_motion_entry(state, model_values):
    """Compiled entry point of :meth:`VehicleDynamics.cavitator_motion`."""
    return _cavitator_motion_array(state, (model_values[0], model_values[1], model_values[2]))


@jitable
def _to_earth(rot, b):
    """R b for the rows ``rot`` of R(q) (``frames.rotation_rows``)."""
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rot
    return (r00 * b[0] + r01 * b[1] + r02 * b[2], r10 * b[0] + r11 * b[1] + r12 * b[2],
            r20 * b[0] + r21 * b[1] + r22 * b[2])


@jitable
def _to_body(rot, e):
    """R^T e for the rows ``rot`` of R(q)."""
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rot
    return (r00 * e[0] + r10 * e[1] + r20 * e[2], r01 * e[0] + r11 * e[1] + r21 * e[2],
            r02 * e[0] + r12 * e[1] + r22 * e[2])


@jitable
def _rotation_rows_checked(qw, qx, qy, qz):
    """Rows of R(q); a zero quaternion raises the error of ``frames.rotation_matrix``."""
    norm_squared = qw * qw + qx * qx + qy * qy + qz * qz
    if not norm_squared >= 1e-24:
        raise ZeroQuaternionError("rotation_matrix", "q", qw, qx, qy, qz)
    return rotation_rows(qw, qx, qy, qz, norm_squared)


@jitable
def cavitator_force_body_components(fx, fy, fz, drag, lift, lx, ly, lz, flow_axes):
    """Cavitator force in body axes (3-tuple) under the chosen resolution of c_x and c_y.

    "body" (default, ``flow_axes`` False): c_x of eq. (3) is the axial force coefficient (along
    -x_b) and c_y of eq. (1) the normal force coefficient (normal to x_b, in the plane of
    inclination of the cavitator axis to the inflow). "flow": drag along the inflow, lift normal
    to it (``Cavitator.loads().force``). Evidence for "body" (docs/vehicle.md): Table 3 implies
    through eq. (1) at delta = delta_z* + psi* the same cavitator lift (2331-2343 N) for every
    cone column, and the "body" balance needs 2334 / 2337 / 2342 N at 40 / 60 / 180 deg with the cross of fins
    (0.4 %; 2360 N with the earlier vertical fins; docs/vehicle.md "Loads"); with "flow" the
    drag's moment arm makes the needed lift differ by +/-6 % between cone angles.
    """
    if flow_axes:
        return fx, fy, fz
    norm = math.sqrt(ly * ly + lz * lz)
    if norm > 0.0:
        scale = lift / norm
        return -drag, scale * ly, scale * lz
    return -drag, 0.0, 0.0


@jitable
def _contact_incidence(body_axis, axis_0, e_x, e_y, e_z, generatrix_slope, centre_0, radius_0, centre_1, radius_1,
                       base, point_velocity, speed_n, path_0):
    """At a contact station: the geometric incidence [rad], the body generatrix's slope to the cavity wall in the
    plane of contact (``planing.body_slope_kernel`` minus the wall's slope from the cavity sections at the station,
    ``centre_0``/``radius_0``, and ``base`` [m] ahead of it, ``centre_1``/``radius_1``), and the immersion rate
    [m/s], the station's velocity along ``e`` relative to the cavity profile, which travels with the cavitator
    (speed ``speed_n``) along the path ``path_0`` on which the station's section was laid (zero in steady motion).
    The transom law and the law "strip" (docs/physics-planing-fins.md sections 2 and 3b)."""
    body_slope = planing_module.body_slope_kernel(body_axis[0], body_axis[1], body_axis[2],
                                                  axis_0[0], axis_0[1], axis_0[2], e_x, e_y, e_z, generatrix_slope)
    wall_shift = ((centre_0[0] - centre_1[0]) * e_x + (centre_0[1] - centre_1[1]) * e_y
                  + (centre_0[2] - centre_1[2]) * e_z + (radius_0 - radius_1))
    wall_slope = math.atan(wall_shift / base)
    immersion_rate = ((point_velocity[0] - speed_n * path_0[0]) * e_x + (point_velocity[1] - speed_n * path_0[1]) * e_y
                      + (point_velocity[2] - speed_n * path_0[2]) * e_z)
    return body_slope - wall_slope, immersion_rate


@jitable
def _quasi_steady_incidence(geometric, immersion_rate, rate_factor, speed):
    """The planing incidence of the quasi-steady laws [rad]: the geometric one plus the immersion-rate term
    k_w hdot / V (0 at rest, as ``planing.immersion_rate_incidence``), clipped to +-pi/2."""
    rate_term = rate_factor * immersion_rate / speed if speed > 0.0 else 0.0
    return min(max(geometric + rate_term, -0.5 * math.pi), 0.5 * math.pi)


@jitable
def strip_planing_kernel(rot, position, velocity, rates, speed_n, model, sections, cavitator_state, cavity_time,
                         cavity_shift):
    """The planing model "strip": the transom law's momentum reading at every body station (floats, no checks).

    At each of :data:`STRIP_STATIONS` stations s (body radius r(s), frustum then cylinder) the contact geometry,
    incidence and immersion rate of the transom law (``planing.contact_geometry_kernel``, ``body_slope_kernel``
    with the frustum's generatrix slope, the wall slope over :data:`WALL_SLOPE_BASE`) give the momentum flux
    P(s) = V m(h) w with w = V alpha + k hdot, i.e. ``planing.normal_force_kernel`` of model "logvinovich" there
    (0 where the station is dry, the cavity closed or w <= 0: the layer separates). The force on the body between
    two stations is the rise of P, floored at 0 (no suction, as the planing module's rule for the transom), along
    -e at the aft station's contact point, with the pressure drag rise * sin(alpha) along the body axis; a rise is
    taken from 0 where the contact turns to the opposite side of the body. A station loads only behind the first
    station the cavity surrounds (cavity radius above r; ahead of it the body's edge lies in the cavitator's own
    flow) and ahead of the first station behind that one where the body section lies beyond the wall all round
    (cavity radius plus the axis offset at most r) or the cavity has closed: the closure region, partial
    cavitation (the ``wetted_length`` branch of :func:`loads_kernel`), not planing. Where only the transom station
    is wetted this is the transom law (docs/physics-planing-fins.md section 3b), except at a transom wetted all
    round, which the transom law loads (an extrapolation) and this law does not.

    Returns
    -------
    tuple
        force in E (3) [N], moment about the mass centre in body axes (3) [N m], the normal force [N] (the sum of
        the rises), the wall-contact code of the largest rise (0 without load), the wetted stations' count.
    """
    fex, fey, fez, mx, my, mz = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    total, largest, contact, wetted = 0.0, 0.0, 0, 0
    body_axis = (rot[0][0], rot[1][0], rot[2][0])
    density = model.density
    frustum_slope = ((model.body_radius - model.cavitator_radius) / model.cylinder_start
                     if model.cylinder_start > 0.0 else 0.0)
    flux_before = 0.0
    surrounded, closed = False, False
    before_x, before_y, before_z = 0.0, 0.0, 0.0     # the previous wetted station's contact direction
    # the wall slope over the station spacing, at most WALL_SLOPE_BASE (the transom law's base)
    base = min(WALL_SLOPE_BASE, model.length / STRIP_STATIONS)
    # the stations' axis points move aft along -b: each one's section searched from where the previous one's was
    # found (cavity_unsteady._disc_search_start with radius 0; the same sections as the full search)
    sines, monotone = _section_normal_sines(sections, body_axis[0], body_axis[1], body_axis[2], 0.0)
    first = sections.shape[1] - 1
    for i in range(1, STRIP_STATIONS + 1):
        station = model.length if i == STRIP_STATIONS else model.length * i / STRIP_STATIONS
        radius = _frustum_radius(station, model.cylinder_start, model.body_radius, model.cavitator_radius)
        offset_b = (model.x_cg - station, 0.0, 0.0)
        offset = _to_earth(rot, offset_b)
        ax, ay, az = position[0] + offset[0], position[1] + offset[1], position[2] + offset[2]
        qx, qy, qz = ax - cavity_shift[0], ay - cavity_shift[1], az - cavity_shift[2]
        if monotone:
            first = _disc_search_start(sections, first, qx, qy, qz, 0.0, sines)
        q0 = _query_point_from(sections, cavitator_state, cavity_time, qx, qy, qz, first)
        flux = 0.0
        cavity_radius = q0[0]
        if cavity_radius > radius:
            surrounded = True
        elif surrounded and not cavity_radius > 0.0:
            closed = True                            # behind the closure: no planing further aft
        if surrounded and not closed:
            c0 = (q0[1] + cavity_shift[0], q0[2] + cavity_shift[1], q0[3] + cavity_shift[2])
            immersion, e_x, e_y, e_z, gap = planing_module.contact_geometry_kernel(
                ax, ay, az, c0[0], c0[1], c0[2], q0[4], q0[5], q0[6], radius, cavity_radius)
            # |d| = h - r + R_c: the section beyond the wall all round when R_c + |d| <= r (the closure region)
            if cavity_radius + (immersion - radius + cavity_radius) <= radius:
                closed = True
        if surrounded and not closed:
            q1 = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
            if immersion > 0.0:  # the wall slope's second query only where the station is wetted
                forward_b = (model.x_cg - station + base, 0.0, 0.0)
                forward = _to_earth(rot, forward_b)
                q1 = _query_point(sections, cavitator_state, cavity_time, position[0] + forward[0] - cavity_shift[0],
                                  position[1] + forward[1] - cavity_shift[1],
                                  position[2] + forward[2] - cavity_shift[2])
            if immersion > 0.0 and q1[0] > 0.0:
                wetted += 1
                generatrix = frustum_slope if station < model.cylinder_start else 0.0
                spin = _to_earth(rot, _cross3(rates, offset_b))
                v_station = (velocity[0] + spin[0], velocity[1] + spin[1], velocity[2] + spin[2])
                speed = math.sqrt(v_station[0] ** 2 + v_station[1] ** 2 + v_station[2] ** 2)
                geometric, immersion_rate = _contact_incidence(
                    body_axis, (q0[4], q0[5], q0[6]), e_x, e_y, e_z, generatrix, (q0[1], q0[2], q0[3]), cavity_radius,
                    (q1[1], q1[2], q1[3]), q1[0], base, v_station, speed_n, (q0[7], q0[8], q0[9]))
                incidence = _quasi_steady_incidence(geometric, immersion_rate, model.planing_rate_factor, speed)
                flux = planing_module.normal_force_kernel(immersion, gap, incidence, radius, speed, density,
                                                          "logvinovich")
                if before_x * e_x + before_y * e_y + before_z * e_z < 0.0:
                    flux_before = 0.0                # the contact has turned to the other side of the body
                before_x, before_y, before_z = e_x, e_y, e_z
                rise = flux - flux_before
                if rise > 0.0:
                    drag = rise * math.sin(max(incidence, 0.0))
                    part = planing_module.force_vector_kernel(rise, e_x, e_y, e_z, drag,
                                                              body_axis[0], body_axis[1], body_axis[2])
                    arm = (offset[0] + radius * e_x, offset[1] + radius * e_y, offset[2] + radius * e_z)
                    pm = _to_body(rot, _cross3(arm, part))
                    fex, fey, fez = fex + part[0], fey + part[1], fez + part[2]
                    mx, my, mz = mx + pm[0], my + pm[1], mz + pm[2]
                    total += rise
                    if rise > largest:
                        largest = rise
                        contact = wall_contact_code((e_x, e_y, e_z))
        flux_before = flux
    return fex, fey, fez, mx, my, mz, total, contact, wetted


@jitable
def _cavitator_inflow_loads(state, rot, model, cavitator_parameters, delta_z, delta_y, cavity_pressure):
    """Part 1 of :func:`loads_kernel`: the cavitator at its local inflow (body rates included), eqs. (1)-(3),
    (11)-(13). Returns the body's velocity in body axes (3), the cavitator's (3), its speed [m/s], sigma at its
    depth, ``cavitator_loads_kernel``'s force components (3), drag and lift [N], lift direction in body axes (3)
    and signed c_y."""
    density = model.density
    rates = (state[10], state[11], state[12])
    r_cav = model.r_cavitator
    c_off = _to_earth(rot, r_cav)
    depth_n = -(state[1] + c_off[1])
    vb = _to_body(rot, (state[3], state[4], state[5]))
    wr = _cross3(rates, r_cav)
    v_cavitator_b = (vb[0] + wr[0], vb[1] + wr[1], vb[2] + wr[2])
    speed_n = math.sqrt(v_cavitator_b[0] ** 2 + v_cavitator_b[1] ** 2 + v_cavitator_b[2] ** 2)
    p_inf = model.atmospheric_pressure + density * model.gravity * depth_n
    # sigma at the cavitator's inflow; undefined at rest, where every load that uses it has zero dynamic
    # pressure: taken as 0 there, so that a state at rest has finite (cavitator-free) loads. Not a limit:
    # the cavitator drag c_x0 (1 + sigma) q S_n tends to c_x0 S_n (p_inf - p_c) as V -> 0, and at small
    # nonzero V the fins' sigma leaves its validity (a ParameterError)
    sigma = 2.0 * (p_inf - cavity_pressure) / (density * speed_n ** 2) if speed_n > 0.0 else 0.0
    (c_x0, c_y0_delta, generatrix_length, friction_factor, base_area, friction_formula, reynolds_low, reynolds_high,
     policy) = cavitator_parameters
    (cfx, cfy, cfz, cav_drag, cav_lift, _, _, _, lx, ly, lz, _, _, c_y_signed, _) = cavitator_loads_kernel(
        v_cavitator_b[0], v_cavitator_b[1], v_cavitator_b[2], sigma, delta_z, delta_y, density, model.viscosity,
        c_x0, c_y0_delta, generatrix_length, friction_factor, base_area, friction_formula, reynolds_low,
        reynolds_high, policy)
    return vb, v_cavitator_b, speed_n, sigma, cfx, cfy, cfz, cav_drag, cav_lift, lx, ly, lz, c_y_signed


@jitable
def loads_kernel(state, model, cavitator_parameters, step_values, fin_rows, sections, cavitator_state, cavity_shift):
    """All loads on the vehicle at ``state`` against a cavity snapshot moved by ``cavity_shift``.

    The kernel of :meth:`VehicleDynamics.loads` (which documents the loads and the shift), on floats
    with the unchecked kernels of the load modules (``cavitator_loads_kernel``, ``planing.*_kernel``,
    ``fins._fin_loads_kernel``, ``cavity_unsteady._query_point``, ``frames.rotation_rows``); compiled
    by the time loop. The inputs: a :class:`LoadModel`, ``Cavitator.kernel_parameters()``, the step
    values and arrays of :meth:`VehicleDynamics._kernel_inputs`, and the shift (3).

    Returns
    -------
    tuple of 43 floats
        force_earth (3), moment_body (3), cavitator drag, lift, signed c_y, lift direction in E (3),
        planing force, wall contact code, immersion, fin force in body axes (3), thrust, wetted length,
        body friction (the fields of :class:`Loads`); then the parts the totals are summed from
        (:data:`VALUE_GROUP_PARTS`, read by :func:`load_groups_from_values`): the cavitator's force in body
        axes (3) and moment (3), the planing force in E (3) and moment (3), the fins' moment (3), the
        friction and buoyancy of the body behind the closure in E (3) and their moment (3), the roll
        stabilisation's moment about x_b. Moments in body axes about the mass centre. The totals are
        accumulated exactly as before the parts were returned (the parts are copies of the terms added).
    """
    (delta_z, delta_y, cavity_pressure, cavity_time, wetted_length, wetted_area, lift_current, gamma, sqrt_cx0,
     base_diameter) = step_values
    px, py, pz = state[0], state[1], state[2]
    vx, vy, vz = state[3], state[4], state[5]
    qw, qx, qy, qz = state[6], state[7], state[8], state[9]
    wx, wy, wz = state[10], state[11], state[12]
    rot = _rotation_rows_checked(qw, qx, qy, qz)
    body_axis = (rot[0][0], rot[1][0], rot[2][0])
    rates = (wx, wy, wz)
    velocity = (vx, vy, vz)
    density = model.density

    # 1. cavitator at its local inflow (body rates included), eqs. (1)-(3), (11)-(13)
    r_cav = model.r_cavitator
    (vb, v_cavitator_b, speed_n, sigma, cfx, cfy, cfz, cav_drag, cav_lift, lx, ly, lz,
     c_y_signed) = _cavitator_inflow_loads(state, rot, model, cavitator_parameters, delta_z, delta_y, cavity_pressure)
    force_b = cavitator_force_body_components(cfx, cfy, cfz, cav_drag, cav_lift, lx, ly, lz, model.force_axes_flow)
    mx, my, mz = _cross3(r_cav, force_b)
    fbx, fby, fbz = force_b
    cavitator_moment_b = (mx, my, mz)
    lift_dir_e = _to_earth(rot, (lx, ly, lz))
    if lift_current != 0.0 and speed_n > 0.0:
        # an RK4 stage of lift_offset "current" (_stage_inputs): eq. (9) bends every section's axis with this state's
        # cavitator lift, sigma and speed, the offsets a section born at this state takes (_offset_vectors), as the
        # step's end sets them. Until 2026-12-14 the stages read the step start's, a zero-order hold of the lift over
        # the step: the section 7 open loops' first-order error (docs/vehicle.md "The step of the section 7 runs")
        cavitator_state = cavitator_state.copy()
        set_stage_lift_offsets(cavitator_state, _offset_vectors(base_diameter, gamma, sqrt_cx0, sigma, speed_n,
                                                                model.gravity, c_y_signed, lift_dir_e))

    # the cavity at the transom, a point WALL_SLOPE_BASE ahead of it and the fin stations, queried
    # at the points moved back by the shift (the centres found moved forward by it)
    n_stations = model.r_fin_stations.shape[0] if model.has_fins else 0
    queried = np.empty((2 + n_stations, 10))
    axis_points = np.empty((2 + n_stations, 3))
    for i in range(2 + n_stations):
        if i == 0:
            offset = _to_earth(rot, model.r_transom)
        elif i == 1:
            offset = _to_earth(rot, model.r_transom_forward)
        else:
            station = model.r_fin_stations[i - 2]
            offset = _to_earth(rot, (station[0], station[1], station[2]))
        axis_points[i, 0] = px + offset[0]
        axis_points[i, 1] = py + offset[1]
        axis_points[i, 2] = pz + offset[2]
        queried[i, :] = _query_point(sections, cavitator_state, cavity_time, axis_points[i, 0] - cavity_shift[0],
                                     axis_points[i, 1] - cavity_shift[1], axis_points[i, 2] - cavity_shift[2])
        queried[i, 1] += cavity_shift[0]
        queried[i, 2] += cavity_shift[1]
        queried[i, 3] += cavity_shift[2]

    # 2. planing / ricochet of the transom on the cavity wall
    planing_force = 0.0
    wall_contact = 0
    immersion = -math.inf
    planing_force_e, planing_moment_b = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    wetted_force_e, wetted_moment_b = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    t_off = _to_earth(rot, model.r_transom)
    fex, fey, fez = model.gravity_force
    body_friction = 0.0
    radius_b = model.body_radius
    wt = _to_earth(rot, _cross3(rates, model.r_transom))
    v_transom = (vx + wt[0], vy + wt[1], vz + wt[2])
    speed_t = math.sqrt(v_transom[0] ** 2 + v_transom[1] ** 2 + v_transom[2] ** 2)
    radius_0, radius_1 = queried[0, 0], queried[1, 0]
    if radius_0 > 0.0:
        wetted_length = 0.0
        c0 = (queried[0, 1], queried[0, 2], queried[0, 3])
        a0 = (queried[0, 4], queried[0, 5], queried[0, 6])
        immersion, e_x, e_y, e_z, gap = planing_module.contact_geometry_kernel(
            axis_points[0, 0], axis_points[0, 1], axis_points[0, 2], c0[0], c0[1], c0[2], a0[0], a0[1], a0[2],
            radius_b, radius_0)
        if immersion > 0.0 and radius_1 > 0.0 and model.planing_model != "strip":
            c1 = (queried[1, 1], queried[1, 2], queried[1, 3])
            # speed_n = |v_cavitator| (the same in body and earth axes)
            geometric, immersion_rate = _contact_incidence(
                body_axis, a0, e_x, e_y, e_z, 0.0, c0, radius_0, c1, radius_1, WALL_SLOPE_BASE, v_transom, speed_n,
                (queried[0, 7], queried[0, 8], queried[0, 9]))
            if model.planing_model == "logvinovich-unsteady":
                # momentum form: the geometric incidence and the immersion rate enter separately
                # (docs/physics-planing-fins.md section 3a)
                geometric = min(max(geometric, -0.5 * math.pi), 0.5 * math.pi)
                rate = model.planing_rate_factor * immersion_rate
                strip_cap = model.length - model.cylinder_start  # the cylinder that can touch
                planing_force = planing_module.unsteady_normal_force_kernel(
                    immersion, gap, geometric, rate, radius_b, speed_t, density, strip_cap, False)
                drag = (planing_module.unsteady_pressure_drag_kernel(
                    immersion, gap, geometric, rate, radius_b, speed_t, density, strip_cap, False)
                    if planing_force > 0.0 else 0.0)
            else:
                incidence = _quasi_steady_incidence(geometric, immersion_rate, model.planing_rate_factor, speed_t)
                planing_force = planing_module.normal_force_kernel(
                    immersion, gap, incidence, radius_b, speed_t, density, model.planing_model)
                drag = (planing_module.pressure_drag_kernel(
                    immersion, gap, incidence, radius_b, speed_t, density, model.planing_model)
                    if planing_force > 0.0 else 0.0)
            if planing_force > 0.0:
                planing_e = planing_module.force_vector_kernel(planing_force, e_x, e_y, e_z, drag,
                                                               body_axis[0], body_axis[1], body_axis[2])
                # contact point relative to the mass centre: transom offset + R e
                arm = (t_off[0] + radius_b * e_x, t_off[1] + radius_b * e_y, t_off[2] + radius_b * e_z)
                fex, fey, fez = fex + planing_e[0], fey + planing_e[1], fez + planing_e[2]
                pm = _to_body(rot, _cross3(arm, planing_e))
                mx, my, mz = mx + pm[0], my + pm[1], mz + pm[2]
                wall_contact = wall_contact_code((e_x, e_y, e_z))
                planing_force_e, planing_moment_b = planing_e, pm
    elif wetted_length > 0.0 and speed_t > 0.0:
        # 6. partial cavitation: the cavity closes ahead of the transom; the body behind the
        # closure (``wetted_length``, lateral surface ``wetted_area``) is wetted (skin friction,
        # paper section 9 F_bx, with friction.skin_friction_coefficient, and buoyancy).
        reynolds = max(speed_t * wetted_length / model.viscosity, 1.0e5)  # lower bound of friction.VALID_REYNOLDS
        low, high = friction.validity_kernel("prandtl-schlichting")
        if not low <= reynolds <= high:
            raise RangeError("reynolds", reynolds, low, high, "skin_friction_coefficient", "")
        c_f = friction.formula_kernel("prandtl-schlichting", reynolds)
        body_friction = 0.5 * density * speed_t ** 2 * c_f * wetted_area
        scale = body_friction / speed_t
        fex, fey, fez = fex - scale * v_transom[0], fey - scale * v_transom[1], fez - scale * v_transom[2]
        buoyancy = density * model.gravity * math.pi * radius_b ** 2 * wetted_length
        fey += buoyancy
        centroid_b = (model.x_cg - model.length + 0.5 * wetted_length, 0.0, 0.0)
        bm = _cross3(centroid_b, _to_body(rot, (0.0, buoyancy, 0.0)))
        mx, my, mz = mx + bm[0], my + bm[1], mz + bm[2]
        wetted_force_e = (-scale * v_transom[0], -scale * v_transom[1] + buoyancy, -scale * v_transom[2])
        wetted_moment_b = bm
    if model.planing_model == "strip":
        # 2b. the planing model "strip": the same law at every body station (docs/physics-planing-fins.md 3b)
        sfx, sfy, sfz, smx, smy, smz, strip_force, strip_contact, _ = strip_planing_kernel(
            rot, (px, py, pz), velocity, rates, speed_n, model, sections, cavitator_state, cavity_time, cavity_shift)
        if strip_force > 0.0:
            fex, fey, fez = fex + sfx, fey + sfy, fez + sfz
            mx, my, mz = mx + smx, my + smy, mz + smz
            planing_force, wall_contact = strip_force, strip_contact
            planing_force_e, planing_moment_b = (sfx, sfy, sfz), (smx, smy, smz)

    # 3. cavity-piercing fins: the deflection input rotates the vertical fins' chords right-handed
    # about +y_b (leading edges to port), ``FinSet.with_common_deflection(about_y=...)`` (fin_rows)
    fin_force_b, fin_moment_b = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    if model.has_fins:
        count = model.fin_station_index.shape[0]
        # one cavity radius and centre offset (y_b, z_b) per fin: the fins of one station share its section
        radii_per_fin = np.empty(count)
        offsets_per_fin = np.empty((count, 2))
        for k in range(count):
            i = 2 + model.fin_station_index[k]
            d = (queried[i, 1] - axis_points[i, 0], queried[i, 2] - axis_points[i, 1],
                 queried[i, 3] - axis_points[i, 2])
            d_b = _to_body(rot, d)
            radii_per_fin[k] = queried[i, 0]
            offsets_per_fin[k, 0] = d_b[1]
            offsets_per_fin[k, 1] = d_b[2]
        fin_force_b, fin_moment_b, _ = fins_module._fin_loads_kernel(
            fin_rows, vb, rates, radii_per_fin, offsets_per_fin, max(sigma, 0.0), density, (0.0, 0.0, 0.0),
            model.fin_model, model.viscosity, 0.0, "ittc-1957", False, model.fin_reference_area,
            fins_module.DK_DISK_DRAG_COEFFICIENT, fins_module.DK_FIN_EFFECTIVENESS, None, model.fin_wetting,
            model.fin_wetting_band)
        fbx, fby, fbz = fbx + fin_force_b[0], fby + fin_force_b[1], fbz + fin_force_b[2]
        mx, my, mz = mx + fin_moment_b[0], my + fin_moment_b[1], mz + fin_moment_b[2]

    # 7. ideal roll stabilisation (ASSUMPTION, docs/vehicle.md): a moment about x_b that holds
    # the roll angle at zero like a second-order loop of natural frequency ROLL_CONTROL_FREQUENCY
    # and damping ratio 0.7; the paper shows no roll, and I_x = 8 kg m^2 alone rolls the vehicle
    # under the small asymmetric fin/planing moments
    roll_moment = 0.0
    if model.roll_control:
        roll = euler_angles_kernel(qw, qx, qy, qz, qw * qw + qx * qx + qy * qy + qz * qz)[2]
        omega = ROLL_CONTROL_FREQUENCY
        roll_moment = model.inertia_xx * (2.0 * 0.7 * omega * wx + omega * omega * roll)
        mx -= roll_moment

    # 5. thrust along the body axis through the mass centre holding the speed
    fb_e = _to_earth(rot, (fbx, fby, fbz))
    tx, ty, tz = fex + fb_e[0], fey + fb_e[1], fez + fb_e[2]
    thrust = 0.0
    if model.speed_mode == 0:
        speed = math.sqrt(vx * vx + vy * vy + vz * vz)
        if speed > 0.0:
            hx, hy, hz = vx / speed, vy / speed, vz / speed
            along = body_axis[0] * hx + body_axis[1] * hy + body_axis[2] * hz
            if abs(along) > 1e-6:
                thrust = -(tx * hx + ty * hy + tz * hz) / along
                tx, ty, tz = tx + thrust * body_axis[0], ty + thrust * body_axis[1], tz + thrust * body_axis[2]

    return (tx, ty, tz, mx, my, mz, cav_drag, cav_lift, c_y_signed, lift_dir_e[0], lift_dir_e[1], lift_dir_e[2],
            planing_force, float(wall_contact), immersion, fin_force_b[0], fin_force_b[1], fin_force_b[2], thrust,
            wetted_length, body_friction,
            force_b[0], force_b[1], force_b[2], cavitator_moment_b[0], cavitator_moment_b[1], cavitator_moment_b[2],
            planing_force_e[0], planing_force_e[1], planing_force_e[2],
            planing_moment_b[0], planing_moment_b[1], planing_moment_b[2],
            fin_moment_b[0], fin_moment_b[1], fin_moment_b[2],
            wetted_force_e[0], wetted_force_e[1], wetted_force_e[2],
            wetted_moment_b[0], wetted_moment_b[1], wetted_moment_b[2], -roll_moment)


@jitable
def _derivative_in_cavity(t, y, arguments):
    """d state / dt of the free vehicle at an RK4 stage at ``t`` into the step (``Simulation.step``): the loads
    of :func:`loads_kernel` against the cavity of that instant (:func:`_stage_cavitator`: the sections aged to it as
    the query reads them, the quasi-steady frontal part at the cavitator, moved along the start path ``path_0`` by
    the distance it has advanced from ``point_0``), into ``rigid_body.derivative_kernel``."""
    return _derivative_from_loads(y, _stage_loads(t, y, arguments), arguments[0])


@jitable
def _stage_loads(t, y, arguments):
    """The tuple of :func:`loads_kernel` at the state ``y`` of an RK4 stage ``t`` [s] into the step, against the cavity
    of that instant (:func:`_stage_cavitator`); ``arguments`` those of :func:`_derivative_in_cavity`."""
    model, cavitator_parameters, step_values, fin_rows, sections, cavitator_state, point_0, path_0 = arguments
    cavitator_stage, step_stage = _stage_cavitator(y, model, step_values, cavitator_state, point_0, path_0, t)
    return loads_kernel(y, model, cavitator_parameters, step_stage, fin_rows, sections, cavitator_stage,
                        (0.0, 0.0, 0.0))


@jitable
def _derivative_from_loads(y, values, model):
    """d state / dt at ``y`` under the force (earth axes) and moment (body axes) of a :func:`loads_kernel` tuple
    (``rigid_body.derivative_kernel``)."""
    return derivative_kernel(y[3], y[4], y[5], y[6], y[7], y[8], y[9], y[10], y[11], y[12], values[0], values[1],
                             values[2], values[3], values[4], values[5], model.mass, model.inertia_rows,
                             model.inverse_inertia_rows)


@jitable
def _stage_cavitator(y, model, step_values, cavitator_state, point_0, path_0, t):
    """The cavity of an instant ``t`` [s] into the step at the state ``y``: the stored cavitator (the quasi-steady
    frontal part of the query) moved along ``path_0`` by the distance the cavitator has advanced from ``point_0``,
    with the stage fields that make the query age every section it reads by ``t``
    (``cavity_unsteady.stage_cavitator``: the area law of eq. (7) with p_c, ``step_values[2]``, held), and the step
    values with the cavity's time ``t`` later (the sections' axis offsets of eqs. (9)-(10) at their distance behind
    the cavitator then). Returns both."""
    rot = _rotation_rows_checked(y[6], y[7], y[8], y[9])
    c_off = _to_earth(rot, model.r_cavitator)
    advance = ((y[0] + c_off[0] - point_0[0]) * path_0[0] + (y[1] + c_off[1] - point_0[1]) * path_0[1]
               + (y[2] + c_off[2] - point_0[2]) * path_0[2])
    return _stage_inputs(model, step_values, cavitator_state, (advance * path_0[0], advance * path_0[1],
                                                                advance * path_0[2]), t)


@jitable
def _stage_inputs(model, step_values, cavitator_state, shift, t):
    """The stage cavitator (``cavity_unsteady.stage_cavitator``: the stored one moved by ``shift`` (3) [m], its
    query ageing the sections by ``t`` [s] with p_c = ``step_values[2]`` held) and the step values of
    :func:`loads_kernel` with the cavity's time ``t`` later: the cavity an RK4 stage sees (:func:`_stage_cavitator`,
    :func:`_loads_entry_stage`).

    For ``t`` > 0 the stage's step values carry the request of the cavity's ``lift_offset="current"``
    (``step_values[7]``, the default axis lift, and its gamma, sqrt(c_x0) and D_n) on to :func:`loads_kernel`, which
    bends every section's axis with the stage state's own cavitator lift."""
    cavitator_stage = stage_cavitator(cavitator_state, shift, t, step_values[2], model.density, model.gravity,
                                      model.atmospheric_pressure, step_values[6] != 0.0)
    # t = 0 is the snapshot itself, its axis bent by the lift the newest section took (this state's, under the last
    # step's controls and p_c): the first stage's loads are the outputs' of the instant (tested)
    lift_request = step_values[7] if t > 0.0 else 0.0
    step_stage = (step_values[0], step_values[1], step_values[2], step_values[3] + t, step_values[4], step_values[5],
                  lift_request, step_values[8], step_values[9], step_values[10])
    return cavitator_stage, step_stage


@jit
def _rk4_in_cavity(state, h, model_values, r_fin_stations, fin_station_index, cavitator_values, step_values, fin_rows,
                   storage, start, end, cavitator_state):
    """Compiled entry point of :meth:`VehicleDynamics.rk4_step_in_cavity` (arrays and floats in).

    Returns the new state, the loads of the first stage (the tuple of :func:`loads_kernel`), the cavitator's
    motion at the new state and its lift there (signed c_y and the lift direction in earth axes, 3), the lift
    the section born at the step's end takes (eq. (9))."""
    sections = storage[:, start:end]
    # the cavity moves on with the cavitator during the step: along its path at the start
    point_0, velocity_0 = _cavitator_motion(state, (model_values[0], model_values[1], model_values[2]))
    speed_0 = math.sqrt(velocity_0[0] * velocity_0[0] + velocity_0[1] * velocity_0[1] + velocity_0[2] * velocity_0[2])
    path_0 = (velocity_0[0] / speed_0, velocity_0[1] / speed_0, velocity_0[2] / speed_0)
    model = _unpack_model(model_values, r_fin_stations, fin_station_index)
    cavitator_parameters = cavitator_parameters_from_values(cavitator_values)
    pressure = step_values[2]
    arguments = (model, cavitator_parameters, step_values, fin_rows, sections, cavitator_state, point_0, path_0)
    # the first stage's loads (the cavity of the step's start: the snapshot itself) for the record, and their
    # derivative for RK4
    start_loads = _stage_loads(0.0, state, arguments)
    start_rate = _derivative_from_loads(state, start_loads, model)
    new_state = rk4_kernel_from(_derivative_in_cavity, 0.0, state, h, arguments, start_rate, 6, 10)
    end_lift = (0.0, 0.0, 0.0, 0.0)     # a non-finite new state: the caller stops the run
    if all_finite(new_state):
        c_y, lift_e = _cavitator_lift(new_state, model, cavitator_parameters, step_values[0], step_values[1],
                                      pressure)
        end_lift = (c_y, lift_e[0], lift_e[1], lift_e[2])
    return new_state, start_loads, _cavitator_motion_array(new_state, model.r_cavitator), end_lift


@jitable
def _ring_clearance(sections, cavitator_state, cavity_time, px, py, pz, rot, radius, c, s, first):
    """Clearance [m] of the body's surface point at (cos, sin) = (c, s) in the body's y, z axes round the axis
    point (px, py, pz): ``planing.point_clearance_kernel`` in the cavity section through it (the section searched
    from ``first``, ``cavity_unsteady._query_point_from``)."""
    ex, ey, ez = rot[0][1] * c + rot[0][2] * s, rot[1][1] * c + rot[1][2] * s, rot[2][1] * c + rot[2][2] * s
    qx, qy, qz = px + radius * ex, py + radius * ey, pz + radius * ez
    q = _query_point_from(sections, cavitator_state, cavity_time, qx, qy, qz, first)
    return planing_module.point_clearance_kernel(qx, qy, qz, q[1], q[2], q[3], q[4], q[5], q[6], q[0])


@jit
def _body_clearance_entry(state, stations, body_radii, x_cg, storage, start, end, cavitator_state, cavity_time,
                          disc_search):
    """Compiled :meth:`VehicleDynamics.body_wetting`: the clearance [m] at each body station (arrays in).

    The body-axis point of station s is the mass centre plus R(q) (x_cg - s, 0, 0); the section circle is spanned
    by the body's y and z axes; then as ``planing.body_wetting``: four points, the first harmonic's direction, the
    least of the five clearances (``cavity_unsteady._query_point_from`` for each).

    With ``disc_search`` (the default of the method) the search for each point's cavity section starts at the newest
    section the station's section circle can reach (``cavity_unsteady._disc_search_start``), carried from station
    to station aft, instead of at the newest section of the cavity: the same sections are found (the result is
    bit-identical, tested) in 0.72-0.82 of the time (benchmarks/bench_outputs.py). It applies when the stations
    increase (checked here) and every section's
    plane satisfies the monotonicity condition of ``cavity_unsteady._section_normal_sines`` for the body's largest
    radius change per length (always, short of sections tilted by nearly 90 deg to the body); otherwise every search
    starts at the newest section.
    """
    sections = storage[:, start:end]
    newest = sections.shape[1] - 1
    rot = _rotation_rows_checked(state[6], state[7], state[8], state[9])
    n = stations.shape[0]
    slope = 0.0
    increasing = True
    for i in range(1, n):
        if not stations[i] > stations[i - 1]:
            increasing = False                       # the carried start needs stations moving aft
            break
        slope = max(slope, abs(body_radii[i] - body_radii[i - 1]) / (stations[i] - stations[i - 1]))
    sines, monotone = _section_normal_sines(sections, rot[0][0], rot[1][0], rot[2][0], slope)
    use_disc = disc_search and monotone and increasing
    first = newest
    clearance = np.empty(n)
    for i in range(n):
        offset = _to_earth(rot, (x_cg - stations[i], 0.0, 0.0))
        px, py, pz = state[0] + offset[0], state[1] + offset[1], state[2] + offset[2]
        r = body_radii[i]
        if use_disc:
            first = _disc_search_start(sections, first, px, py, pz, r, sines)
        c1 = _ring_clearance(sections, cavitator_state, cavity_time, px, py, pz, rot, r, 1.0, 0.0, first)
        c2 = _ring_clearance(sections, cavitator_state, cavity_time, px, py, pz, rot, r, 0.0, 1.0, first)
        c3 = _ring_clearance(sections, cavitator_state, cavity_time, px, py, pz, rot, r, -1.0, 0.0, first)
        c4 = _ring_clearance(sections, cavitator_state, cavity_time, px, py, pz, rot, r, 0.0, -1.0, first)
        least = min(min(c1, c2), min(c3, c4))
        cos_d, sin_d, flag = planing_module.deepest_direction_kernel(c1, c2, c3, c4)
        if flag > 0.0:
            least = min(least, _ring_clearance(sections, cavitator_state, cavity_time, px, py, pz, rot, r, cos_d,
                                               sin_d, first))
        clearance[i] = least
    return clearance


@jit
def _loads_entry(state, model_values, r_fin_stations, fin_station_index, cavitator_values, step_values, fin_rows,
                 storage, start, end, cavitator_state, cavity_shift):
    """Compiled entry point of :func:`loads_kernel` (:meth:`VehicleDynamics.loads`; arrays in)."""
    sections = storage[:, start:end]
    return loads_kernel(state, _unpack_model(model_values, r_fin_stations, fin_station_index),
                        cavitator_parameters_from_values(cavitator_values),
                        (step_values[0], step_values[1], step_values[2], step_values[3], step_values[4],
                         step_values[5], 0.0, 0.0, 0.0, 0.0), fin_rows, sections, cavitator_state,
                        (cavity_shift[0], cavity_shift[1], cavity_shift[2]))


@jit
def _loads_entry_stage(state, model_values, r_fin_stations, fin_station_index, cavitator_values, step_values,
                       fin_rows, storage, start, end, cavitator_state, cavitator_shift, stage_time):
    """Compiled entry point of :meth:`VehicleDynamics.loads` with ``stage_time``: :func:`loads_kernel` against the
    sections aged by ``stage_time`` [s] as the query reads them (``cavity_unsteady.stage_cavitator``) and the stored
    cavitator moved by ``cavitator_shift`` [m], at the cavity time ``stage_time`` later (the cavity of an RK4 stage,
    :func:`_rk4_in_cavity`)."""
    model = _unpack_model(model_values, r_fin_stations, fin_station_index)
    cavitator_stage, step_stage = _stage_inputs(model, step_values, cavitator_state,
                                                (cavitator_shift[0], cavitator_shift[1], cavitator_shift[2]),
                                                stage_time)
    return loads_kernel(state, model, cavitator_parameters_from_values(cavitator_values), step_stage, fin_rows,
                        storage[:, start:end], cavitator_stage, (0.0, 0.0, 0.0))


@jit
def _cavitator_lift_entry(state, model_values, r_fin_stations, fin_station_index, cavitator_values, step_values):
    """The cavitator's signed c_y and lift direction in earth axes (3) at ``state`` (part 1 of :func:`loads_kernel`:
    no cavity needed), :meth:`VehicleDynamics.cavitator_lift`."""
    model = _unpack_model(model_values, r_fin_stations, fin_station_index)
    return _cavitator_lift(state, model, cavitator_parameters_from_values(cavitator_values), step_values[0],
                           step_values[1], step_values[2])


@jitable
def _cavitator_lift(state, model, cavitator_parameters, delta_z, delta_y, cavity_pressure):
    """The cavitator's signed c_y [1] and lift direction in earth axes (3) at ``state`` (:func:`_cavitator_inflow_loads`
    rotated to earth axes): the lift a section born at ``state`` takes (eq. (9))."""
    rot = _rotation_rows_checked(state[6], state[7], state[8], state[9])
    lift = _cavitator_inflow_loads(state, rot, model, cavitator_parameters, delta_z, delta_y, cavity_pressure)
    lift_e = _to_earth(rot, (lift[9], lift[10], lift[11]))
    return lift[12], (lift_e[0], lift_e[1], lift_e[2])
