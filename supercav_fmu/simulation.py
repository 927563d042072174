"""The simulation: the one object that owns the time-stepping state.

A :class:`Simulation` holds the rigid-body state of the vehicle, its unsteady cavity (the history
of sections), the gas in the cavity, the controller and the time. One internal step of fixed size
``h`` (time ``t = t0 + n h``, so rounding does not accumulate):

1. the rotary angle delta_z is commanded (autopilot law (16)/(17), program-path control, or the
   input), the other inputs are held over the step;
2. the rigid body advances by classical RK4 with all loads of ``dynamics`` evaluated at every
   stage against the cavity of the stage's instant: the sections of the start of the step aged to
   it where they were born (p_c held over the step), the quasi-steady frontal part moved with the
   cavitator (``dynamics._rk4_in_cavity``, ``VehicleDynamics.loads(stage_time=...)``);
3. the cavity advances: every section expands under its own pressure difference, a new section
   is born at the cavitator's new position with the cavitator's lift there (eq. (9); Logvinovich's
   principle);
4. the gas balance advances with the new cavity volume (implicit, ``ventilation``).

Events stop the run with :class:`SimulationStop` and a reason: the cavitator or the mass centre,
whichever first, reaches the water surface ("surface"), the cavity closes on the forebody ("cavity
collapse"), the afterbody leaves the cavity ("afterbody out of the cavity"), a load law leaves its
validity ("model range"), a non-finite state, or any other failure inside a step ("model failure", e.g. the gas
balance's solver not converging).

The parameter, input and output names and units are those of ``supercav_fmu.interface`` (the FMU's
interface): degrees at that edge, SI and radians inside.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import interface
from .autopilot import DepthStabilizer, ProgramPathController, law_for_cone_angle
from .balancing import Balance, balance, level_state, pivot_state
from .cavitator import Cavitator, base_diameter_for_equivalent_disk, drag_coefficient_zero_sigma
from .cavity_steady import SIGMA_MAX, cavity_max_diameter, max_diameter_kernel
from .cavity_unsteady import LIFT_OFFSET_CHOICES as CAVITY_AXIS_LIFT
from .cavity_unsteady import (_advance_sections, _cone, _frontal_volume_kernel, _length_kernel,
                              _lift_unit, _normalised, _sections_volume, raise_zero_lift_direction)
from .checks import ParameterError, check_finite, check_range
from .dynamics import (FIN_MODELS, PLANING_MODELS, VALUE_IMMERSION,
                       Controls, VehicleDynamics, lift_input_kernel, loads_from_values)
from .fast_paths import all_finite, jit, jitable
from .fmu_experiment import STOP_TIME_MARGIN
from .fins import DEFAULT_WETTING_BAND
from .frames import (angle_of_attack, euler_angles_kernel, euler_from_quaternion, path_angles, rotation_matrix,
                     rotation_rows)
from .rigid_body import ANGULAR_VELOCITY_B, rk4_step
from .vehicle import DEFAULT_FIN_SETBACK, Vehicle, fin_set_geometry, volume_ahead_kernel
from .ventilation import VentilatedCavityGas, _gas_step_kernel, mid_step_cavity_pressure
from .water import Water, cavitation_number_kernel


class SimulationStop(RuntimeError):
    """The simulation cannot continue; ``reason`` says why, ``event`` names it."""

    def __init__(self, event: str, reason: str):
        super().__init__(reason)
        self.event = event
        self.reason = reason


#: Columns of :meth:`Simulation.results` and their units (in the column names), in the order of the rows
#: :meth:`Simulation._record` keeps. (Until 2026-12-12 this listed 16 columns, of which results() built 10.)
RESULT_COLUMNS = (
    ("time", "s"), ("distance", "m"), ("depth", "m"), ("lateral_offset", "m"), ("pitch", "deg"),
    ("pitch_rate", "deg/s"), ("cavity_length", "m"), ("cavity_pressure", "Pa"), ("planing_force", "N"),
    ("wall_contact", "1"),
)


#: Changes between planing contact and none of the afterbody [1] from which a free vehicle's run counts as in
#: tail-slap (ten contact cycles), and the internal step [s] above which such a run's open-loop amplitude is known not
#: to be converged (docs/vehicle.md "The step of the section 7 runs"). Measured 2026-12-14 with the stages' own eq. (9)
#: axis lift, the Fig. 9 a open loops' max |H - H0| over 500 m at 1 / 0.5 / 0.1 ms: 40 deg 281.0 / 283.1 / 284.5 mm,
#: 60 deg 795.5 / 800.4 / 801.0 mm, the disk 1348.5 / 1447.6 / 1460.4 mm (and 1487.5 mm at 0.8 ms: not yet in the
#: asymptotic range at 1 ms; 126 contact changes at 1 ms). Before that change (the stages reading the step start's
#: axis lift) the 40 deg run converged at first order, 186 / 234 / 275 mm, and the step was 0.2 ms. Both CHOICES, set after
#: those counts and steps were measured (a caution, not a check: nothing is decided by them).
TAIL_SLAP_CONTACT_CHANGES = 20
TAIL_SLAP_CONVERGED_STEP = 5.0e-4

#: The step number ``h |lambda|`` [1] beyond which a fixed-step run goes unstable, ``lambda`` the largest |eigenvalue|
#: of the angular-rate Jacobian (:meth:`Simulation.rate_jacobian`, with the loads an RK4 stage sees): RK4's stability
#: boundary on the negative real axis, |1 + z + z^2/2 + z^3/6 + z^4/24| = 1 at z = -2.7853 ([HNW] section IV.2,
#: Fig. 2.1), for every axis. MEASURED 2026-12-14 on the free section 5 vehicle at 40 deg (bisection on inertia_y, 0.5 s
#: runs seeded with initial_pitch_rate = 0.1 deg/s; unstable: a change between planing contact and none, which the
#: 0.1 ms runs of the same vehicles never have; the time loop since ee1dc7d): with the depth stabiliser inertia_y =
#: 247.3 / 121.1 / 24.18 kg m^2 at h = 1 / 0.5 / 0.1 ms, where h lambda = -2.878 / -2.938 / -2.943; open loop 14.87 /
#: 8.244 kg m^2 at 1 / 0.5 ms, h lambda = -3.32 / -2.994: the runs go unstable 3-19 % beyond RK4's boundary of the
#: start's linearisation (the caution errs on the safe side). Roll: unstable between inertia_x = 0.1719 and 0.1703 kg
#: m^2 at 1 ms, h |lambda| = 2.770-2.795. Until 2026-12-14 the Jacobian held the cavity's eq. (9) axis at the step
#: start's lift, which left out the damping that the quasi-steady axis bend adds through the cavitator's lift (the lift
#: changes with the pitch rate, the axis at the transom with it): its |lambda| was 5.1 times smaller at 40 deg with the
#: stabiliser, 2.9 open loop (a review of 2026-12-14), and the limits were fitted to it (0.56 with the stabiliser, 1.03
#: without; 0.25 / 0.93 with the stages' held axis lift of the loop before ee1dc7d, whose measured boundaries were
#: 550.6 / 272.1 / 54.4 and 18.3 / 7.25 kg m^2). Below the boundary the afterbody chatters on the cavity wall (planing force
#: 0-1855 N against a steady 844 N at inertia_y = 560 kg m^2, 1 ms, with the first loop of 2026-12-14), with no model
#: stop.
STEP_RATE_LIMIT = 2.7853
#: Share [1] of the boundary above which :attr:`Simulation.step_stability_warning` cautions (CHOICE: a 15 % margin
#: for the estimate; the section 5 vehicle at the default 1 ms is at 0.28 of it in pitch, h |lambda| = 0.791, and at
#: 0.02 of it in roll).
STEP_RATE_MARGIN = 0.85
#: Angular-rate step [rad/s] of the central differences of :meth:`Simulation.rate_jacobian` (CHOICE: 1e-4 rad/s moves
#: the transom 0.2 mm/s and the fins' angle of attack 2e-6 rad at 120 m/s; 1e-3 and 1e-5 rad/s give the same h |lambda|
#: to 2e-10, measured 2026-12-14 at the default, 577 kg m^2, inertia_x = 0.1703 kg m^2 and the 37 kg m^2 open loop).
RATE_JACOBIAN_STEP = 1.0e-4
#: Stage time [s] of the loads of :meth:`Simulation.rate_jacobian`: those of an RK4 stage an instant into the step
#: (``VehicleDynamics.loads(stage_time=...)``), whose cavity bends its eq. (9) axis with the perturbed state's own
#: cavitator lift as every stage after the first does (the default ``cavity_axis_lift`` = 1); the sections' ageing by
#: 1e-9 s is negligible (CHOICE).
RATE_JACOBIAN_STAGE_TIME = 1.0e-9


class RecordedRows:
    """The rows behind :meth:`Simulation.results`: float64 blocks of ``BLOCK_ROWS`` rows of ``columns`` values.

    A row costs ``8 * columns`` bytes (80 B for :data:`RESULT_COLUMNS`; until 2026-12-13 the rows were Python lists of
    floats, about 360 B a row, measured by ``benchmarks/bench_memory.py``), plus the unfilled rest of the last block
    (at most ``8 * columns * BLOCK_ROWS`` bytes, 82 kB). Filled block by block, so a long run allocates one block at a
    time and never copies what it already holds. The block size is read at construction (``BLOCK_ROWS``).
    """

    BLOCK_ROWS = 1024

    def __init__(self, columns: int):
        self.columns = int(columns)
        self.block_rows = int(self.BLOCK_ROWS)
        self._blocks: list[np.ndarray] = []
        self._count = 0  # rows held

    def __len__(self) -> int:
        return self._count

    def append(self, row) -> None:
        """Append one row (a sequence of ``columns`` numbers)."""
        block, index = divmod(self._count, self.block_rows)
        if block == len(self._blocks):
            self._blocks.append(np.empty((self.block_rows, self.columns)))
        self._blocks[block][index] = row
        self._count += 1

    def last(self) -> np.ndarray:
        """The last row, as a writable view (IndexError when empty)."""
        if not self._count:
            raise IndexError("RecordedRows.last: no row recorded")
        block, index = divmod(self._count - 1, self.block_rows)
        return self._blocks[block][index]

    def drop_after(self, time: float) -> None:
        """Drop the rows whose first value (the time [s]) is later than ``time`` (a rewind by ``set_state``)."""
        while self._count and self.last()[0] > time:
            self._count -= 1
        blocks_needed = -(-self._count // self.block_rows)  # ceil
        del self._blocks[blocks_needed:]

    def clear(self) -> None:
        """Drop every row."""
        self._blocks, self._count = [], 0

    def array(self) -> np.ndarray:
        """The rows as one ``(len, columns)`` array (a new array of exactly those rows)."""
        if not self._count:
            return np.zeros((0, self.columns))
        filled = self._count - (len(self._blocks) - 1) * self.block_rows  # rows in the last block
        return np.concatenate(self._blocks[:-1] + [self._blocks[-1][:filled]])


#: ``cavity_pressure_mode`` values (interface): the gas balance, p_c held at the start's value, sigma held
#: at the start's value at the cavitator's current depth and the vehicle's current speed, and the cavity open to the
#: atmosphere (p_c = the water's atmospheric pressure from the start on: a cavity vented through the free surface or
#: a surface-piercing strut; docs/rig-runs.md section 28).
GAS_BALANCE, PRESSURE_HELD, SIGMA_HELD, VENTED = 0, 1, 2, 3

#: ``gas_supply_reference`` values (interface): the supply volume rate referred to the cavity gas state
#: (``ventilation`` ``supply_pressure=None``, the DECISION of docs/physics-ventilation.md section 1.1) or to
#: the atmospheric pressure of the water (a fixed mass rate).
SUPPLY_AT_CAVITY, SUPPLY_AT_ATMOSPHERE = 0, 1


@dataclass
class SimulationSettings:
    """Model options (all SI/radians; see ``interface`` for the user-facing names).

    The defaults are the interface's (``Simulation()`` runs the model ``Simulation.from_parameters({})`` and the FMU
    run by default), except ``pivot_station``: here the rig's pivot station from the cavitator base [m] as it is,
    where the interface's 0 ("at the mass centre") is resolved by :meth:`Simulation.from_parameters`. (Until an
    audit of 2026-12-13 ``cavity_axis_lift`` defaulted here to "section", the interface to "current".)
    """

    internal_step: float = 1.0e-3
    speed_mode: int = 0
    ventilated: bool = True
    cavity_pressure_mode: int = 0
    planing_model: str = "logvinovich"
    fin_model: str = "tulin"
    fin_wetting: int = 0
    fin_wetting_band: float = DEFAULT_WETTING_BAND  # [fin chords]
    start_balanced: bool = True
    autopilot: bool = True
    delta_z_from_balance: bool = False
    k1: float = 2.0
    k2: float = 5.0
    k3: float = 10.0
    leakage_law: int = 0
    gas_supply_reference: int = SUPPLY_AT_CAVITY
    program_path: bool = False
    roll_control: bool = True
    planing_rate_factor: float = 1.0
    cavity_axis_lift: str = CAVITY_AXIS_LIFT[int(interface.default_parameters()["cavity_axis_lift"])]
    rig_mode: bool = False
    pivot_station: float = 0.0
    initial_pitch: float = 0.0
    initial_pitch_rate: float = 0.0  # [rad/s], added to the start by :meth:`Simulation.seed_pitch_rate`'s rule


class Simulation:
    """Vehicle in its unsteady ventilated cavity, integrated with a fixed step.

    Parameters
    ----------
    vehicle : Vehicle
    settings : SimulationSettings
    initial_speed : float
        [m/s].
    initial_depth : float
        Depth of the mass centre [m].
    initial_supply_rate : float
        Gas supply rate that sets up the initial steady cavity [m^3/s].
    water : Water
    record : bool
        Keep a row of results every internal step (for :meth:`results`): 80 B a step in blocks of 1024 rows
        (:class:`RecordedRows`), e.g. 0.41 MB for the paper's 500 m run (4167 steps of the default 1 ms, 5 blocks).
        A long run that needs only the end state or a few samples is cheaper with ``record=False`` and
        :meth:`outputs` at the times it needs.
    """

    def __init__(self, vehicle: Vehicle = Vehicle(), settings: SimulationSettings | None = None,
                 initial_speed: float = 120.0, initial_depth: float = 10.0,
                 initial_supply_rate: float = 0.072125, water: Water = Water(), record: bool = True):
        self.vehicle = vehicle
        self.settings = settings or SimulationSettings()
        self.water = water
        self.initial_speed = float(initial_speed)
        self.initial_depth = float(initial_depth)
        self.initial_supply_rate = float(initial_supply_rate)
        self.record = record
        self.inputs = {k: float(v) for k, v in interface.default_inputs().items()}
        self.initialized = False
        self.step_index, self.t0 = 0, 0.0
        # changes between planing contact and none, and the last contact (None before a step): tail_slap_step_warning
        self.contact_changes, self._in_contact = 0, None
        self._step_stability_warning = None  # set by initialize() (step_stability_warning)
        #: the SimulationStop that ended the run (None while it can go on; reset by initialize() and set_state())
        self.stop_event: SimulationStop | None = None
        #: how the last :meth:`run` ended (its docstring); None before one, and after initialize() or set_state()
        self.run_end: dict | None = None
        self._rows = RecordedRows(len(RESULT_COLUMNS))
        self._held_cavity_pressure = None  # [Pa], set by initialize() with cavity_pressure_mode = HELD
        # [Pa] p_c at the start of the last step (the gas balance integrated), for the mid-step p_c of the next
        # (ventilation.mid_step_cavity_pressure); None before the first step
        self._previous_cavity_pressure = None
        #: the interface parameters given to :meth:`from_parameters` away from their defaults (named in a start's
        #: error: a load law's range error names its inner quantity, e.g. a Reynolds number, not the parameter)
        self.parameters_set: dict = {}

    # ------------------------------------------------------------------------------------------
    # construction from the interface names
    # ------------------------------------------------------------------------------------------
    @classmethod
    def from_parameters(cls, params: dict | None = None, record: bool = False) -> "Simulation":
        """Build from interface parameter names (``supercav_fmu.interface.PARAMETERS``).

        Unknown names and out-of-range or non-finite values raise :class:`ParameterError` naming
        the parameter, its value and the valid range.
        """
        defaults = interface.default_parameters()
        values = dict(defaults)
        spec = {v.name: v for v in interface.PARAMETERS}
        params = _mapping(params or {}, "params", "Simulation.from_parameters")
        for name, value in params.items():
            if name not in spec:
                raise ParameterError(f"Simulation.from_parameters: unknown parameter {name!r}; "
                                     f"valid names: {sorted(spec)}")
            values[name] = _checked_value(spec[name], value, "Simulation.from_parameters")
        smallest = spec["equivalent_disk_diameter"].minimum  # the smallest cavitator the interface admits [m]
        if 0.0 < values["cavitator_diameter"] < smallest:
            raise ParameterError(f"Simulation.from_parameters: cavitator_diameter = {values['cavitator_diameter']!r} "
                                 f"is outside the valid range: 0 (derived from the equivalent disk, eq. 5) or "
                                 f"[{smallest:g}, {spec['cavitator_diameter'].maximum:g}] m")
        length = values["body_length"]
        fin_station = values["fin_station"] if values["fin_station"] > 0.0 else length - DEFAULT_FIN_SETBACK
        if not 0.0 < fin_station <= length:
            raise ParameterError(f"Simulation.from_parameters: fin_station = {fin_station!r} is outside the valid "
                                 f"range (0, body_length = {length!r}] m")
        # fin_span = 0 (inside the interface range) is no fins, as fin_layout = 0: a fin of no span has no load
        fins = () if values["fin_span"] == 0.0 else fin_set_geometry(
            int(values["fin_layout"]), fin_station, 0.5 * values["body_diameter"], values["fin_span"],
            values["fin_chord"])
        cylinder_start = min(Vehicle().cylinder_start, 0.3 * length)
        vehicle = Vehicle().with_changes(
            length=length, body_diameter=values["body_diameter"], mass=values["mass"],
            x_cg=values["x_cg"], inertia_x=values["inertia_x"], inertia_y=values["inertia_y"],
            equivalent_disk_diameter=values["equivalent_disk_diameter"],
            cavitator_diameter=values["cavitator_diameter"], cylinder_start=cylinder_start, fins=fins)
        settings = SimulationSettings(
            internal_step=values["internal_step"], speed_mode=int(values["speed_mode"]),
            ventilated=bool(values["ventilated"]), cavity_pressure_mode=int(values["cavity_pressure_mode"]),
            planing_model=PLANING_MODELS[int(values["planing_model"])],
            fin_model=FIN_MODELS[int(values["fin_model"])], fin_wetting=int(values["fin_wetting"]),
            fin_wetting_band=values["fin_wetting_band"], start_balanced=bool(values["start_balanced"]),
            autopilot=bool(values["autopilot"]), delta_z_from_balance=bool(values["delta_z_from_balance"]),
            k1=values["k1"], k2=values["k2"], k3=values["k3"],
            leakage_law=int(values["leakage_law"]), gas_supply_reference=int(values["gas_supply_reference"]),
            rig_mode=bool(values["rig_mode"]),
            roll_control=bool(values["roll_control"]), planing_rate_factor=values["planing_rate_factor"],
            cavity_axis_lift=CAVITY_AXIS_LIFT[int(values["cavity_axis_lift"])],
            program_path=bool(values["program_path"]),
            pivot_station=values["pivot_station"] if values["pivot_station"] > 0.0 else values["x_cg"],
            initial_pitch=math.radians(values["initial_pitch"]),
            initial_pitch_rate=math.radians(values["initial_pitch_rate"]))
        if settings.rig_mode and settings.start_balanced:
            settings.start_balanced = False  # the rig starts from the given pitch (paper section 10)
        if settings.delta_z_from_balance and not settings.start_balanced:
            raise ParameterError("Simulation.from_parameters: delta_z_from_balance = true needs a balanced start "
                                 f"(start_balanced = true and rig_mode = false; got start_balanced = "
                                 f"{bool(values['start_balanced'])}, rig_mode = {settings.rig_mode}): there is no "
                                 f"delta_z* to offset from")
        if settings.rig_mode and settings.pivot_station > length:
            raise ParameterError(f"Simulation.from_parameters: pivot_station = {settings.pivot_station!r} is "
                                 f"outside the valid range [0, body_length = {length!r}] m")
        simulation = cls(vehicle, settings, initial_speed=values["initial_speed"],
                         initial_depth=values["initial_depth"], initial_supply_rate=values["gas_supply_rate_initial"],
                         record=record)
        simulation.parameters_set = {name: values[name] for name in params if values[name] != defaults[name]}
        return simulation

    def set_inputs(self, inputs: dict) -> None:
        """Set inputs by interface name (degrees where the interface says deg); all or nothing: a bad value
        raises before any input is changed."""
        spec = {v.name: v for v in interface.INPUTS}
        checked = {}
        for name, value in _mapping(inputs, "inputs", "Simulation.set_inputs").items():
            if name not in spec:
                raise ParameterError(f"Simulation.set_inputs: unknown input {name!r}; valid names: {sorted(spec)}")
            checked[name] = float(_checked_value(spec[name], value, "Simulation.set_inputs"))
        self.inputs.update(checked)

    # ------------------------------------------------------------------------------------------
    # initialisation
    # ------------------------------------------------------------------------------------------
    def initialize(self) -> None:
        """Size the cavitator, find the gas equilibrium, balance, and lay the developed cavity.

        A restart: called again, it begins a new run at t = 0 from the current inputs and settings; the recorded
        rows of the run before are dropped (call :meth:`results` first to keep them), and a stop event is cleared.
        """
        vehicle, water, settings = self.vehicle, self.water, self.settings
        _check_settings(settings, "Simulation.initialize")
        self._held_cavity_pressure = None
        self._previous_cavity_pressure = None
        cone_angle = math.radians(self.inputs["cone_angle"])
        self.initial_cone_angle = cone_angle
        if vehicle.cavitator_diameter > 0.0:
            base_diameter = vehicle.cavitator_diameter
        else:
            base_diameter = float(base_diameter_for_equivalent_disk(vehicle.equivalent_disk_diameter, cone_angle))
        self.cavitator = Cavitator(base_diameter, cone_angle, on_out_of_range="clip")
        self.dynamics = VehicleDynamics(vehicle, water, self.cavitator, settings.planing_model,
                                        settings.fin_model, settings.speed_mode,
                                        roll_control=settings.roll_control,
                                        planing_rate_factor=settings.planing_rate_factor,
                                        cavity_axis_lift=settings.cavity_axis_lift,
                                        fin_wetting=settings.fin_wetting,
                                        fin_wetting_band=settings.fin_wetting_band)
        h = settings.internal_step
        speed, depth = self.initial_speed, self.initial_depth
        self.spacing = speed * h
        # the constants of _after_rigid_step: water, body geometry (for the free gas volume)
        self._step_constants = np.array((water.density, water.gravity, water.atmospheric_pressure, vehicle.length,
                                         vehicle.cylinder_start, vehicle.body_radius, 0.5 * base_diameter))

        # gas: equilibrium cavitation number of the initial supply (leakage with D_c of eq. 4). The
        # automatic choice is the re-entrant jet unless its equilibrium lies in the gravity-dominated
        # regime sigma Fr_d < 1 (ventilation.closure_regime); both laws can have a self-consistent
        # equilibrium (the regimes overlap, hysteresis), so a case known to close in twin vortices
        # (the section 2 tank, sigma Fr_d ~ 0.45 by the paper's numbers) sets leakage_law = 2.
        c_x0 = float(drag_coefficient_zero_sigma(cone_angle))
        laws = {1: ["re-entrant-jet"], 2: ["twin-vortex"]}.get(settings.leakage_law, ["re-entrant-jet", "twin-vortex"])
        froude_d = speed / math.sqrt(water.gravity * base_diameter)
        supply_pressure = self._supply_pressure()
        for law in laws:
            self.leakage_law = law
            self.gas = VentilatedCavityGas(water, leakage_law=law, ventilated=settings.ventilated,
                                           supply_pressure=supply_pressure)
            if not settings.ventilated:
                sigma0 = float(water.cavitation_number(depth, water.vapour_pressure, speed))
                break
            if settings.cavity_pressure_mode == VENTED:  # p_c = p_atm: sigma = 2 g H / V^2, whatever the supply
                sigma0 = float(water.cavitation_number(depth, water.atmospheric_pressure, speed))
                break
            try:
                sigma0 = self.gas.equilibrium_sigma(
                    self.initial_supply_rate, speed, depth,
                    lambda s: float(cavity_max_diameter(base_diameter, c_x0, min(s, SIGMA_MAX))),
                    lambda s: self._steady_volume(base_diameter, cone_angle, min(s, SIGMA_MAX)))
            except ParameterError as error:  # name the interface values it comes from (FMU audit, 2026-12-13)
                raise ParameterError(
                    f"Simulation.initialize: no gas equilibrium for the start's supply (parameter "
                    f"gas_supply_rate_initial) = {self.initial_supply_rate!r} m^3/s with this cavitator (base diameter "
                    f"{1e3 * base_diameter:.4g} mm from equivalent_disk_diameter / cavitator_diameter, cone angle "
                    f"{self.inputs['cone_angle']:g} deg), initial_speed = {speed:g} m/s, initial_depth = {depth:g} m: "
                    f"{error}") from error
            if sigma0 * froude_d >= 1.0:
                break
        self.initial_sigma = sigma0
        self._check_section_count(base_diameter, cone_angle, sigma0)

        # balance (paper section 6) or the level start at the input rotary angle
        if settings.start_balanced:
            try:
                self.balance: Balance | None = balance(self.dynamics, cone_angle, speed, depth, sigma0, self.spacing)
            except ParameterError as error:  # e.g. a trial pitch lifts the cavitator above the surface
                raise self._start_error(error) from error
            pitch, delta_z = self.balance.pitch, self.balance.delta_z
        else:
            self.balance = None
            pitch, delta_z = settings.initial_pitch, math.radians(self.inputs["delta_z"])
        self.delta_z_balanced, self.pitch_balanced = delta_z, pitch
        if self.balance is not None and self.balance.extrapolated:
            # the balance needed eq. (1) beyond 20 deg (80-90 deg cones, as Table 3): keep that policy
            self.cavitator.on_out_of_range = "extrapolate"
        self.law = law_for_cone_angle(cone_angle)
        self.stabilizer = DepthStabilizer(delta_z, pitch, settings.k1, settings.k2, settings.k3, self.law,
                                          vehicle.length)
        self.program = ProgramPathController(delta_z, self.law, vehicle.length)
        self.state = level_state(depth, speed, pitch)
        if settings.rig_mode:
            # the pivot is at the initial depth, towed at the initial speed; the mass centre hangs on it
            self.pivot_body = np.array([vehicle.x_cg - settings.pivot_station, 0.0, 0.0])
            self.state = pivot_state(depth, speed, pitch, self.pivot_body)
        self.reference_height = -depth
        if settings.ventilated and settings.cavity_pressure_mode == VENTED and not settings.start_balanced:
            # vented: p_c = p_atm at the cavitator's depth, which the start's pitch moves off the initial depth (the
            # rig's pivot; a review of 2026-12-13 found the cavity laid at the pivot's sigma, 0.0601 against 0.0737
            # at -3.5 deg, 7 m/s). A balanced start keeps the sigma its balance was solved at (the initial depth's;
            # the section 5 vehicle's cavitator is 3 cm above its mass centre at psi* = 0.5 deg).
            sigma0 = self.start_sigma(self.state)
            self.initial_sigma = sigma0
            self._check_section_count(base_diameter, cone_angle, sigma0)
        # the developed cavity of the motion before t = 0: at the balanced (or input) rotary angle
        controls = Controls(delta_z=delta_z, cone_angle=cone_angle)
        try:
            self.cavity, pressure = self.dynamics.steady_cavity(self.state, controls, sigma0, self.spacing)
            free = self._free_volume()
            # sigma is referred to the cavitator's depth, as in the balance and in every step
            depth_cavitator = -float(self.dynamics.cavitator_position(self.state)[1])
            self.gas.initialize_for_sigma(sigma0, free, speed, depth_cavitator)
        except ParameterError as error:
            raise self._start_error(error) from error
        if self.balance is not None:
            self._check_balance_in_domain()
        if settings.cavity_pressure_mode == PRESSURE_HELD:
            # the start's p_c for the whole run; the gas balance is no longer integrated (step)
            self._held_cavity_pressure = self.cavity_pressure()
        if settings.initial_pitch_rate != 0.0:  # the interface's seed (parameter initial_pitch_rate)
            self._add_pitch_rate(settings.initial_pitch_rate)
        self.step_index = 0
        self.t0 = 0.0
        self.initialized = True
        self.stop_event = None
        self.run_end = None
        self._last_loads = None
        self.contact_changes, self._in_contact = 0, None
        self._step_stability_warning = self._step_stability_caution()
        self._rows.clear()
        if self.record:
            self._record()

    def _check_balance_in_domain(self) -> None:
        """ParameterError when the balanced start has the body wetted ahead of its cylinder (the nose frustum beyond
        the cavity wall, :attr:`planing.BodyWetting.forebody_wetted`): the balance of paper section 6 (planing at
        the transom only) is then outside the model's domain. An FMU review of 2026-12-14 found body_diameter =
        0.5-2 m, wider than the 0.494 m cavity, "balanced" at psi* = 0.0892 deg whatever the diameter, and then run
        with fmi2OK with the forebody wetted."""
        wetting = self.dynamics.body_wetting(self.state, self.cavity)
        if not wetting.forebody_wetted:
            return
        vehicle = self.vehicle
        station = wetting.first_wetted_station
        first = int(np.argmax(wetting.wetted))
        raise ParameterError(
            f"Simulation.initialize: the balanced start is outside the model's domain: the body is wetted ahead of "
            f"its cylinder (from {station:.3g} m behind the cavitator base, {-1e3 * wetting.clearance[first]:.3g} mm "
            f"beyond the cavity wall there; body_diameter = {vehicle.body_radius * 2.0:g} m, the cylinder from "
            f"{vehicle.cylinder_start:.3g} m, the cavity's largest diameter {1e3 * self.cavity.max_diameter:.4g} mm "
            f"at sigma0 = {self.initial_sigma:.4g}); the balance (paper section 6) loads the afterbody at the "
            f"transom only; valid: a body inside its cavity ahead of the transom (a smaller body_diameter, or a "
            f"larger cavity: a lower sigma, a larger cavitator)")

    def rate_jacobian(self) -> np.ndarray:
        """d(d omega / dt) / d omega at the current state [1/s]: the angular-rate block of the rigid-body derivative's
        Jacobian, by central differences of step :data:`RATE_JACOBIAN_STEP` (body rates omega_x roll, omega_y yaw,
        omega_z pitch; 3 x 3; on the rig 1 x 1, pitch about the pivot, states of ``balancing.pivot_state``).

        The loads are those of an RK4 stage an instant into a step from this state (``VehicleDynamics.loads`` with
        ``stage_time`` = :data:`RATE_JACOBIAN_STAGE_TIME`): with the quasi-steady axis lift the cavity's axis bends
        with each perturbed state's own cavitator lift, as in the stages after the first (since 2026-12-14; before,
        with the step start's lift held, the estimate missed that damping). The control angles are re-evaluated at
        each perturbed state (:meth:`controls`: the stabiliser's pitch-rate feedback is in it). The rigid-body derivative of ``rigid_body.RigidBody.derivative`` (the free vehicle, [SL]
        ch. 1) or ``VehicleDynamics.pivot_derivative`` (the rig, paper section 10)."""
        self._require_initialized("rate_jacobian")
        dynamics, step, pressure = self.dynamics, RATE_JACOBIAN_STEP, self.cavity_pressure()
        if self.settings.rig_mode:
            # the pivot's state consistent with each pitch rate (position and velocity follow from it)
            pitch_rate = float(self.state[ANGULAR_VELOCITY_B][2])

            def perturbed(column, change):
                return pivot_state(self.initial_depth, self.initial_speed, self.pitch_balanced, self.pivot_body,
                                   pitch_rate + change)

            def rate_derivative(state, loads):
                return dynamics.pivot_derivative(state, loads, self.pivot_body)[12:13]
            size = 1
        else:
            def perturbed(column, change):
                state = self.state.copy()
                state[ANGULAR_VELOCITY_B.start + column] += change
                return state

            def rate_derivative(state, loads):
                return dynamics.rigid_body.derivative(state, loads.force_earth, loads.moment_body)[10:13]
            size = 3
        jacobian = np.empty((size, size))
        for column in range(size):
            sides = []
            for sign in (1.0, -1.0):
                state = perturbed(column, sign * step)
                loads = dynamics.loads(state, self.controls(state), self.cavity, pressure,
                                       stage_time=RATE_JACOBIAN_STAGE_TIME)
                sides.append(rate_derivative(state, loads))
            jacobian[:, column] = (sides[0] - sides[1]) / (2.0 * step)
        return jacobian

    def _step_stability_caution(self) -> str | None:
        """The caution of :attr:`step_stability_warning` at the start (None when the step is inside the margin, or
        when the estimate cannot be made: a load law out of range at a perturbed rate; the start itself is not
        refused for it). Each eigenvalue of :meth:`rate_jacobian` is taken with the limit of its axis (the largest
        component of its eigenvector: roll, or pitch/yaw)."""
        try:
            eigenvalues, vectors = np.linalg.eig(self.rate_jacobian())
        except (ParameterError, ValueError, ArithmeticError, np.linalg.LinAlgError):
            return None
        h, limit = self.settings.internal_step, STEP_RATE_LIMIT
        worst = None  # (|lambda| [1/s], axis)
        for index, eigenvalue in enumerate(eigenvalues):
            roll = not self.settings.rig_mode and int(np.argmax(np.abs(vectors[:, index]))) == 0
            rate = float(abs(eigenvalue))
            if not math.isfinite(rate):
                return None
            if worst is None or rate > worst[0]:
                worst = (rate, "roll" if roll else "pitch/yaw")
        rate, axis = worst
        if h * rate / limit <= STEP_RATE_MARGIN:
            return None
        largest_stable = limit / rate
        vehicle = self.vehicle
        boundary = "RK4's own, on the negative real axis"
        return (f"internal_step = {h:g} s is too large for this vehicle's {axis} damping: h |lambda| = {h * rate:.3g}, "
                f"|lambda| = {rate:.4g} 1/s the largest |eigenvalue| of the angular-rate Jacobian at the start "
                f"(inertia_y = {vehicle.inertia_y:g} kg m^2, inertia_x = {vehicle.inertia_x:g} kg m^2), against the "
                f"stability boundary h |lambda| = {limit:g} ({boundary}; the section 5 vehicle at the default 1 ms: "
                f"0.791 in pitch): beyond it the run goes unstable without saying so ("
                + ("the afterbody chatters on the cavity wall, planing contact on and off every few steps"
                   if axis != "roll" else "the roll rate grows until a load law leaves its range")
                + f"); largest stable step about {largest_stable:.3g} s, use internal_step <= "
                f"{STEP_RATE_MARGIN * largest_stable:.3g} s (docs/fmi.md 'Bad input and model stops')")

    def _supply_pressure(self) -> float | None:
        """Pressure the gas supply rates refer to by ``gas_supply_reference`` [Pa]: None (the cavity gas state)
        or the water's atmospheric pressure; the gas model calibrates its leakage constant with it."""
        reference = self.settings.gas_supply_reference
        if reference == SUPPLY_AT_CAVITY:
            return None
        if reference == SUPPLY_AT_ATMOSPHERE:
            return float(self.water.atmospheric_pressure)
        raise ParameterError(f"Simulation.initialize: gas_supply_reference = {reference!r} is outside the valid range "
                             f"[{SUPPLY_AT_CAVITY}, {SUPPLY_AT_ATMOSPHERE}] (0 cavity gas state, 1 atmospheric pressure)")

    def _check_section_count(self, base_diameter: float, cone_angle: float, sigma: float) -> None:
        """ParameterError naming ``internal_step`` when the start's steady cavity needs more sections, V h apart,
        than the cavity holds (``cavity_unsteady.DEFAULT_MAX_SECTIONS``). The cavity's own check named only its
        inner ``spacing`` (FMU audit, 2026-12-13: internal_step = 1e-5 s, inside its published range, was refused
        as "spacing = 0.0012 ... m")."""
        from .cavity_steady import closure_length
        from .cavity_unsteady import DEFAULT_MAX_SECTIONS

        main_part = float(closure_length(base_diameter, cone_angle, min(sigma, SIGMA_MAX))) - base_diameter
        needed = main_part / self.spacing + 2.0  # the closed last section and round-off (initialize_steady)
        if needed > DEFAULT_MAX_SECTIONS:
            smallest = main_part / ((DEFAULT_MAX_SECTIONS - 2) * self.initial_speed)
            raise ParameterError(
                f"Simulation.initialize: internal_step = {self.settings.internal_step!r} s is too small for this "
                f"start: its cavity sections, V h = {1e3 * self.spacing:.3g} mm apart at initial_speed = "
                f"{self.initial_speed:g} m/s, would number {needed:.0f} over the {main_part:.3g} m cavity (sigma0 "
                f"= {sigma:.4g}), more than the {DEFAULT_MAX_SECTIONS} the cavity holds; valid range here "
                f"[{smallest:.3g}, {interface.by_name()['internal_step'].maximum:g}] s")

    def _start_error(self, error: ParameterError) -> ParameterError:
        """``error`` of a layer below (cavity, gas balance) raised while :meth:`initialize` set up the start,
        with the start's own values in front: the layer's message names its inner quantity (e.g. the
        cavitator position of a trial pitch), the user set ``initial_depth``, ``initial_speed`` and the cone angle."""
        changed = ", ".join(f"{name} = {value!r}" for name, value in self.parameters_set.items()
                            if name not in ("initial_depth", "initial_speed"))
        return ParameterError(f"Simulation.initialize: no start at initial_depth = {self.initial_depth:g} m, "
                              f"initial_speed = {self.initial_speed:g} m/s, cone angle "
                              f"{self.inputs['cone_angle']:g} deg"
                              + (f" (parameters set away from their defaults: {changed})" if changed else "")
                              + f": {error}")

    def seed_pitch_rate(self, pitch_rate: float) -> None:
        """Raise the initialised start's body pitch rate omega_z by ``pitch_rate`` [rad/s].

        A balance is an equilibrium of the model to round-off; a run that is to show whether it is
        stable needs a disturbance, and this is the one used by the validation (Fig. 9 seed,
        linear-against-nonlinear runs). At zero yaw and roll omega_z (body) is dpsi/dt. On the rig the
        state is laid again on the pivot constraint (``balancing.pivot_state``: the mass centre's
        velocity v_pivot + omega x d), so the pivot stays at rest relative to the carriage.

        Raises
        ------
        RuntimeError
            Before :meth:`initialize` or after the first step (the seed belongs to the start).
        """
        if not self.initialized or self.step_index != 0:
            raise RuntimeError("Simulation.seed_pitch_rate: only right after initialize() (the seed is part "
                               f"of the start; step_index = {getattr(self, 'step_index', None)})")
        self._add_pitch_rate(pitch_rate)
        if self.record:  # the start's row is of the seeded state (its pitch rate was the unseeded one)
            self._rows.clear()
            self._record()

    def _add_pitch_rate(self, pitch_rate: float) -> None:
        """The start state with its body pitch rate omega_z raised by ``pitch_rate`` [rad/s] (on the rig laid again on
        the pivot constraint); :meth:`seed_pitch_rate` and the parameter ``initial_pitch_rate``."""
        if self.settings.rig_mode:
            self.state = pivot_state(self.initial_depth, self.initial_speed, self.pitch_balanced, self.pivot_body,
                                     float(self.state[ANGULAR_VELOCITY_B][2]) + pitch_rate)
        else:
            state = self.state.copy()
            state[ANGULAR_VELOCITY_B.start + 2] += pitch_rate
            self.state = state
        self._last_loads = None

    # ------------------------------------------------------------------------------------------
    # time stepping
    # ------------------------------------------------------------------------------------------
    @property
    def time(self) -> float:
        """t = t0 + n h [s]."""
        return self.t0 + self.step_index * self.settings.internal_step

    def start_sigma(self, state) -> float:
        """sigma0 [1] of a start at the rigid-body ``state``: the initial one (the gas equilibrium of the initial supply,
        or a vapour cavity's, or a balanced start's), or, vented (``cavity_pressure_mode = 3``) and not balanced, that
        of p_c = p_atm at the cavitator's depth in ``state`` and the initial speed (``linear.RigMomentCurve`` lays
        each pitch's cavity with it)."""
        if (self.settings.ventilated and self.settings.cavity_pressure_mode == VENTED
                and not self.settings.start_balanced):
            depth = -float(self.dynamics.cavitator_position(state)[1])
            return float(self.water.cavitation_number(depth, self.water.atmospheric_pressure, self.initial_speed))
        return self.initial_sigma

    def cavity_pressure(self) -> float:
        """p_c [Pa] by ``cavity_pressure_mode``: the gas model's (or the vapour pressure for a vapour
        cavity); the value at the start (:meth:`initialize`) for the whole run; the p_c that holds the
        start's sigma0 at the cavitator's current depth and the vehicle's (mass centre's) speed V,
        ``p_inf(depth) - sigma0 rho V^2 / 2`` (the definition of sigma, :class:`Water`; the speed of the
        outputs' sigma, so that it reads sigma0); or, vented, the water's atmospheric pressure."""
        mode = self.settings.cavity_pressure_mode
        if mode == PRESSURE_HELD and self._held_cavity_pressure is not None:
            return self._held_cavity_pressure
        if mode == VENTED and self.settings.ventilated:
            return self.water.atmospheric_pressure
        if mode == SIGMA_HELD and self.initialized:
            state = self.state
            depth = -float(self.dynamics.cavitator_position(state)[1])
            speed = math.sqrt(float(state[3:6] @ state[3:6]))
            return self.water.cavity_pressure_for_sigma(depth, self.initial_sigma, speed)
        return self.gas.cavity_pressure if self.settings.ventilated else self.water.vapour_pressure

    def gas_relaxation_time(self) -> float:
        """Relaxation time of the cavity's gas content at the current state, the cavity held [s]
        (``VentilatedCavityGas.relaxation_time`` with the leakage inputs of a step: the cavitator's depth and
        sigma, D_c of eq. (4) at that sigma, the cavity and free volumes, the speed, the supply input).

        That of the gas balance: with ``cavity_pressure_mode`` 1-3 the balance is not integrated and this is the time
        it would have from the gas state of the start, not a time of the run (ParameterError for a vapour cavity)."""
        if not self.settings.ventilated:
            raise ParameterError("Simulation.gas_relaxation_time: the cavity is a vapour cavity (ventilated = false): "
                                 "it has no gas content")
        state = self.state
        depth = -float(self.dynamics.cavitator_position(state)[1])
        speed = math.sqrt(float(state[3:6] @ state[3:6]))
        sigma = float(self.water.cavitation_number(depth, self.gas.cavity_pressure, speed))
        diameter = float(max_diameter_kernel(self.cavitator.base_diameter,
                                             self._drag_coefficient_zero_sigma(self.cavitator.cone_angle),
                                             min(max(sigma, 1e-4), 0.2)))  # as _after_rigid_step
        return self.gas.relaxation_time(self.inputs["gas_supply_rate"], self.cavity.volume, self._free_volume(),
                                        speed, depth, diameter)

    def controls(self, state) -> Controls:
        """The control angles [rad] the model applies at rigid-body ``state`` (13,): the inputs ``delta_z``,
        ``delta_y``, ``fin_deflection`` and ``cone_angle``, with the program-path controller's, the stabiliser's
        (laws (16)/(17)) or the balanced delta_z* added to ``delta_z`` (and the program path's to the fins) as the
        settings select. No checks on ``state``: it is the simulation's own (docs/performance.md)."""
        inputs = self.inputs
        delta_z = math.radians(inputs["delta_z"])
        fin_deflection = math.radians(inputs["fin_deflection"])
        if self.settings.program_path:
            # end of section 8: delta_z from the depth error and the path angle, fins from the course
            vartheta, chi = path_angles(state[3:6])
            height_error = float(state[1]) + inputs["path_depth"]
            delta_z += self.program.delta_z(height_error, vartheta)
            fin_deflection += self.program.fin_deflection(chi, math.radians(inputs["path_course"]))
        elif self.settings.autopilot:
            # the state is the simulation's own (finite, unit-norm quaternion): the frames kernels,
            # without the public functions' checks (docs/performance.md)
            qw, qx, qy, qz, wx, wy, wz = state[6:13].tolist()
            norm_squared = qw * qw + qx * qx + qy * qy + qz * qz
            _, pitch, _ = euler_angles_kernel(qw, qx, qy, qz, norm_squared)
            row_z = rotation_rows(qw, qx, qy, qz, norm_squared)[2]
            pitch_rate = row_z[0] * wx + row_z[1] * wy + row_z[2] * wz  # (R omega_B)_z
            vx, vy, vz = state[3:6].tolist()
            speed = math.sqrt(vx * vx + vy * vy + vz * vz)
            command = self.stabilizer.command(float(state[1]) - self.reference_height, pitch, pitch_rate, speed)
            delta_z = command + delta_z
        elif self.settings.delta_z_from_balance:
            delta_z += self.delta_z_balanced  # an open loop from the trim: the input is the offset
        return Controls(delta_z=delta_z, delta_y=math.radians(inputs["delta_y"]),
                        fin_deflection=fin_deflection, cone_angle=math.radians(inputs["cone_angle"]))

    def step(self) -> None:
        """One internal step of size ``internal_step``.

        Raises
        ------
        SimulationStop
            An event ends the run (kept as :attr:`stop_event`); once stopped, every later step raises it again
            without stepping (the state beyond an event is outside the model; API audit, 2026-12-13) until
            :meth:`initialize` or :meth:`set_state`. Also ``"model failure"``: any other error inside the step
            (``ValueError``, ``RuntimeError``, ``ArithmeticError``), with its type and message.
        RuntimeError
            Before :meth:`initialize`.
        """
        if self.stop_event is not None:
            raise SimulationStop(self.stop_event.event, f"Simulation.step: the run stopped at t = {self.time:.6g} s "
                                                        f"({self.stop_event.reason}); initialize() or set_state() "
                                                        f"to go on")
        self._require_initialized("step")
        try:
            self._step()
        except SimulationStop as stop:
            self.stop_event = stop
            raise
        except (ValueError, RuntimeError, ArithmeticError) as error:
            # any other failure inside the step (the gas balance's solver, the cavity's section store, a law's own
            # check): a stop with the reason, as the events, not an exception of the caller's (an audit of
            # 2026-12-13: a gas-balance ValueError escaped run() with run_end and stop_event None, and the next
            # step went on). The step may be partly applied (the cavity advances in place); the run cannot go on.
            stop = SimulationStop("model failure", f"Simulation.step at t = {self.time:.6g} s: "
                                                   f"{type(error).__name__}: {error}")
            self.stop_event = stop
            raise stop from error

    def _require_initialized(self, where: str) -> None:
        if not self.initialized:
            raise RuntimeError(f"Simulation.{where}: call initialize() first (or run(), which does)")

    def _step(self) -> None:
        h = self.settings.internal_step
        state = self.state
        controls = self.controls(state)
        ventilated = self.settings.ventilated and self.settings.cavity_pressure_mode == GAS_BALANCE  # integrate?
        # p_c held over the step (the RK4 stages, the sections' ageing): with the gas balance integrated, its
        # mid-step value extrapolated from this step's and the last one's start values (second order; the coupling
        # was half a step late until 2026-12-14: docs/physics-cavity.md section 2 item 3)
        pressure_start = self.cavity_pressure()
        pressure = (mid_step_cavity_pressure(pressure_start, self._previous_cavity_pressure) if ventilated
                    else pressure_start)
        cavity = self.cavity
        dynamics = self.dynamics

        try:
            if self.settings.rig_mode:
                new_state, loads = self._rig_rk4_step(state, h, controls, pressure)
                motion = dynamics.cavitator_motion(new_state)
                immersion = loads.immersion
                lift_coefficient, lift_e = ((dynamics.cavitator_lift(new_state, controls, cavity, pressure))
                                            if all_finite(new_state) else (0.0, np.zeros(3)))
            else:
                # compiled: the four RK4 stages with the loads against the cavity of each stage's instant; the
                # Loads of the first stage only for the record (or an error message), the lift at the new state
                new_state, values, motion, end_lift = dynamics.rk4_step_in_cavity_values(state, h, controls, cavity,
                                                                                         pressure)
                loads = loads_from_values(values) if self.record else None
                lift_coefficient, lift_e, immersion = end_lift[0], end_lift[1:], values[VALUE_IMMERSION]
        except ParameterError as error:
            # a load law left its validity inside the step (e.g. the fins' sigma > 1 when the
            # ventilated cavity's pressure swings, docs/rig-runs.md section 6): the run cannot go on,
            # and the caller should see it as a stop with the reason, like the other events
            raise SimulationStop("model range", f"Simulation.step at t = {self.time:.4f} s: {error}") from error
        if not all_finite(new_state):
            raise SimulationStop("non-finite", f"Simulation.step: the state became non-finite at t = {self.time:.6f} s")
        if self.record and loads is not None:
            self._fill_row_loads(self.time, loads)  # before anything below can stop the step
        # cavity: new section at the cavitator's new position with the cavitator's lift there (eq. (9); until
        # 2026-12-14 the first stage's, a lag of one step: docs/vehicle.md "The step of the section 7 runs"); then
        # the gas balance with the new cavity volume (compiled: _after_rigid_step)
        where = "UnsteadyCavity.advance"
        cone_angle = _cone(controls.cone_angle, where)
        _, sqrt_cx0, factor, gamma = cavity.cone_parameters(cone_angle)
        gas = self.gas
        (start, end, cavity_time, cavity_path, cavity_status, gas_mass, gas_status, free_volume, depth_n,
         speed) = _after_rigid_step(
            cavity._sections, cavity._cavitator, cavity._start, cavity._end, cavity.max_sections, float(cavity.time),
            float(cavity.path), float(h), motion, float(lift_coefficient), lift_e, pressure,
            self._step_constants, cavity._depth_at_centre, cavity._lift_offset_current,
            float(self.cavitator.base_diameter), cone_angle, sqrt_cx0,
            factor, gamma, ventilated, float(gas.gas_mass), gas._kernel_values(), float(self.inputs["gas_supply_rate"]),
            self._drag_coefficient_zero_sigma(controls.cone_angle))
        if cavity_status == _LIFT_DIRECTION_ZERO:
            c_y, lift_direction = dynamics.lift_input(lift_coefficient, lift_e)
            raise_zero_lift_direction(where, lift_direction, c_y)
        cavity.accept_advance(start, end, cavity_time, cavity_path, cavity_status, where)
        self.state = new_state
        self.step_index += 1
        self._previous_cavity_pressure = pressure_start
        if ventilated:
            try:
                gas.accept_step(h, gas_mass, gas_status, free_volume, depth_n, self.inputs["gas_supply_rate"],
                                "VentilatedCavityGas.advance")
            except ParameterError as error:
                # the gas balance left its validity (a supply the leakage cannot balance in one step, a depth
                # out of range): a stop with the reason, as a load law's (review of 2026-12-13: it escaped
                # Simulation.run as an exception)
                raise SimulationStop("model range", f"Simulation.step at t = {self.time:.4f} s: {error}") from error
        self._last_loads = None
        in_contact = immersion > 0.0
        if self._in_contact is not None and in_contact != self._in_contact:
            self.contact_changes += 1
        self._in_contact = in_contact
        if self.record:
            self._record()
        self._check_events(immersion, -float(motion[0][1]))

    @property
    def step_stability_warning(self) -> str | None:
        """A caution, or None: the internal step is beyond :data:`STEP_RATE_MARGIN` of RK4's stability boundary for this
        vehicle's angular-rate damping, estimated at :meth:`initialize` from the largest |eigenvalue| of
        :meth:`rate_jacobian` (``h |lambda|`` against :data:`STEP_RATE_LIMIT`); the message names h |lambda|, the step
        and the largest stable step. The FMU logs it once as a warning at fmi2ExitInitializationMode; the start is not
        refused (a caution: the estimate is the start's linearisation; the section 5 vehicle's runs go unstable 3-19 %
        beyond it). None before :meth:`initialize`."""
        return self._step_stability_warning

    @property
    def tail_slap_step_warning(self) -> str | None:
        """A caution, or None: the free vehicle's afterbody has changed between planing contact and none at least
        :data:`TAIL_SLAP_CONTACT_CHANGES` times (tail-slap) at an internal step above :data:`TAIL_SLAP_CONVERGED_STEP`,
        where an open-loop run's amplitude is known not to be converged (the FMU logs it once as a warning). None in
        rig mode (its step dependence: docs/rig-runs.md section 10)."""
        h = self.settings.internal_step
        if self.settings.rig_mode or h <= TAIL_SLAP_CONVERGED_STEP or self.contact_changes < TAIL_SLAP_CONTACT_CHANGES:
            return None
        return (f"the afterbody tail-slaps on the cavity wall ({self.contact_changes} changes between planing contact "
                f"and none by t = {self.time:.3g} s) at internal_step = {h:g} s: in this phase an open-loop run's "
                f"depth and pitch may depend on the step (the section 7 open loop of the disk: max |H - H0| over "
                f"500 m 1349 mm at 1 ms, 1448 mm at 0.5 ms, 1460 mm at 0.1 ms); for such runs use internal_step <= "
                f"{TAIL_SLAP_CONVERGED_STEP:g} s and compare with half that (docs/vehicle.md 'The step of the section "
                f"7 runs')")

    def _drag_coefficient_zero_sigma(self, cone_angle) -> float:
        """c_x0 of eq. (13) at ``cone_angle``, cached for the last angle (it changes only with the input)."""
        cached = getattr(self, "_c_x0_cached", None)
        if cached is None or cached[0] != cone_angle:
            cached = (cone_angle, float(drag_coefficient_zero_sigma(cone_angle)))
            self._c_x0_cached = cached
        return cached[1]

    def _rig_rk4_step(self, state, h, controls, pressure):
        """RK4 step of the towing-tank rig (pitch about the towed pivot), the loads as in
        :meth:`VehicleDynamics.rk4_step_in_cavity`: each stage at ``t`` against the cavity of its instant
        (``VehicleDynamics.loads(stage_time=t - t_n, cavity_shift=...)``: the sections aged to it where they were
        born, the quasi-steady frontal part moved with the cavitator; until 2026-12-14 the whole snapshot moved).

        Returns the new state and the loads of the first stage (at ``state``)."""
        dynamics, cavity = self.dynamics, self.cavity
        point_0 = dynamics.cavitator_position(state)
        velocity_0 = dynamics.cavitator_velocity(state)
        path_0 = velocity_0 / math.sqrt(float(velocity_0 @ velocity_0))
        stage_loads = []

        def f(t, y):
            advance = float((dynamics.cavitator_position(y) - point_0) @ path_0)
            loads = dynamics.loads(y, controls, cavity, pressure, cavity_shift=advance * path_0,
                                   stage_time=t - self.time)
            stage_loads.append(loads)
            return dynamics.pivot_derivative(y, loads, self.pivot_body)

        return rk4_step(f, self.time, state, h), stage_loads[0]

    def advance_to(self, t_end: float) -> None:
        """Step until ``time >= t_end`` [s] (to within half a step); a time behind the current one (by more than half
        a step) is an error, not a silent no-op."""
        where = "Simulation.advance_to"
        check_finite("t_end", _check_number("t_end", t_end, where, "s", "a time in s (a real number)"), where)
        if not self.initialized:
            self.initialize()
        h = self.settings.internal_step
        if t_end < self.time - 0.5 * h:
            raise ParameterError(f"{where}: t_end = {t_end!r} s is behind the simulation's time {self.time!r} s "
                                 f"(valid range [{self.time:g}, inf) s; to go back, set_state() a saved state)")
        n_end = int(math.floor((t_end - self.t0) / h + 0.5))
        while self.step_index < n_end:
            self.step()

    def run(self, stop_distance: float | None = None, stop_time: float | None = None, progress=None):
        """Run until the horizontal distance or the time is reached, or an event stops the run.

        Parameters
        ----------
        stop_distance : float, optional
            Horizontal distance [m] from the start at which the run ends (checked after each internal step).
        stop_time : float, optional
            End time [s]. Without it the time is bounded by ``fmu_experiment.STOP_TIME_MARGIN`` (3) x
            ``stop_distance`` / ``initial_speed``, the bound ``fmu_driver.simulate`` uses; a run that ends there
            returns None as one that reached the distance: :attr:`run_end` tells them apart.
        progress : callable, optional
            Called with the simulation every 500 internal steps.

        Returns
        -------
        str or None
            The event that stopped the run ("surface", ...), None if it ran to the end. How it ended is kept in
            :attr:`run_end`: ``{"how", "reason", "time", "distance"}`` with ``how`` one of ``"model"`` (an event;
            ``reason`` its message), ``"stop_distance"`` (the distance reached) or ``"stop_time"`` (the time
            reached, given or bounded, before the distance), the vocabulary of ``fmu_driver.end_of_run``; ``time``
            [s] and ``distance`` [m] where it ended.
        """
        if stop_time is None and stop_distance is None:
            raise ParameterError("Simulation.run: give stop_distance [m] or stop_time [s]")
        for name, value, unit in (("stop_distance", stop_distance, "m"), ("stop_time", stop_time, "s")):
            if value is not None:
                check_range(name, _check_number(name, value, "Simulation.run", unit), 0.0, math.inf, "Simulation.run",
                            unit, low_inclusive=False, high_inclusive=False)
        self.run_end = None  # until this run ends (an exception other than a model stop leaves it None)
        if not self.initialized:
            self.initialize()
        if self.stop_event is not None:  # the run already stopped: no step beyond the event
            self._end_run("model", self.stop_event.reason)
            return self.stop_event.event
        if stop_time is None:
            stop_time = STOP_TIME_MARGIN * stop_distance / self.initial_speed
        h = self.settings.internal_step
        n_end = int(math.floor((stop_time - self.t0) / h + 0.5))
        try:
            while self.step_index < n_end:
                self.step()
                if stop_distance is not None and self.state[0] >= stop_distance:
                    break
                if progress is not None and self.step_index % 500 == 0:
                    progress(self)
        except SimulationStop as stop:
            self._end_run("model", stop.reason)
            return stop.event
        reached = stop_distance is not None and self.state[0] >= stop_distance
        self._end_run("stop_distance" if reached else "stop_time")
        return None

    def _end_run(self, how: str, reason: str | None = None) -> None:
        """Keep how :meth:`run` ended in :attr:`run_end`."""
        self.run_end = {"how": how, "reason": reason, "time": self.time, "distance": float(self.state[0])}

    def _steady_volume(self, base_diameter, cone_angle, sigma) -> float:
        """Volume of the steady cavity (6)-(8) at sigma [m^3] (input of the twin-vortex leakage law)."""
        from .cavity_steady import steady_cavity_volume

        return steady_cavity_volume(base_diameter, cone_angle, sigma)

    def _free_volume(self, cavity_volume: float | None = None) -> float:
        """Gas volume: cavity volume (``cavity_volume`` if the caller has it) minus the body volume
        inside it [m^3]."""
        volume = self.cavity.volume if cavity_volume is None else cavity_volume
        vehicle = self.vehicle
        return _free_volume_kernel(volume, float(self.cavity.length), vehicle.length, vehicle.cylinder_start,
                                   vehicle.body_radius, 0.5 * self.cavitator.base_diameter)

    def free_gas_volume(self) -> float:
        """The cavity's free gas volume now [m^3]: its volume minus the body volume inside it (what the gas balance
        divides the gas mass by)."""
        self._require_initialized("free_gas_volume")
        return self._free_volume()

    def cavitation_number(self) -> float:
        """sigma now [1]: ``2 (p_inf - p_c) / (rho V^2)`` at the cavitator's depth and the vehicle's speed, p_c by
        ``cavity_pressure_mode`` (the output ``cavitation_number``, without computing the loads)."""
        self._require_initialized("cavitation_number")
        state = self.state
        speed = math.sqrt(float(state[3:6] @ state[3:6]))
        point = self.dynamics.cavitator_position(state)
        return float(self.water.cavitation_number(-float(point[1]), self.cavity_pressure(), speed))

    def _check_events(self, immersion, cavitator_depth) -> None:
        """Raise :class:`SimulationStop` for an event at the current state; ``immersion`` [m] is the
        transom's of the step's first-stage loads, ``cavitator_depth`` [m] the cavitator's depth at the
        current state.

        The "surface" event is the first of the cavitator and the mass centre to reach the water surface.
        The cavitator is the source of the cavity: above the surface the cavity is open to the atmosphere
        and p_inf = p_atm + rho g H < p_atm, outside every relation of the model (the cavity API refuses it,
        docs/physics-cavity.md section 2 item 13). Until 2026-12-13 only the mass centre was checked and the
        section 8 runs computed the cavitator above the surface for their last 33-36 steps
        (docs/physics-cavity.md section 4).
        """
        depth = -float(self.state[1])
        if cavitator_depth <= 0.0 or depth <= 0.0:
            which = "cavitator" if cavitator_depth <= 0.0 else "mass centre"
            raise SimulationStop("surface", f"the {which} reached the water surface at t = {self.time:.4f} s, "
                                            f"distance {float(self.state[0]):.2f} m (mass centre depth "
                                            f"{depth:.4f} m, cavitator depth {cavitator_depth:.4f} m)")
        if self.cavity.length < self.vehicle.cylinder_start:
            raise SimulationStop("cavity collapse",
                                 f"the cavity (length {self.cavity.length:.3f} m) closed on the forebody "
                                 f"(cylinder starts at {self.vehicle.cylinder_start:.3f} m) at t = {self.time:.4f} s")
        if immersion > self.vehicle.body_diameter:
            raise SimulationStop("afterbody out of the cavity",
                                 f"the transom is {immersion:.3f} m into the cavity wall (more than the body "
                                 f"diameter) at t = {self.time:.4f} s")

    # ------------------------------------------------------------------------------------------
    # outputs
    # ------------------------------------------------------------------------------------------
    def current_loads(self):
        """Loads at the current state (cached until the next step).

        Raises
        ------
        SimulationStop
            ``"model range"`` when a load law is outside its validity at this state (as in
            :meth:`step`: e.g. the fins' sigma > 1 in a pulsating cavity), with the law's message.
        """
        self._require_initialized("current_loads")
        if self._last_loads is None:
            try:
                self._last_loads = self.dynamics.loads(self.state, self.controls(self.state), self.cavity,
                                                       self.cavity_pressure())
            except ParameterError as error:
                raise SimulationStop("model range", f"Simulation.current_loads at t = {self.time:.4f} s: "
                                                    f"{error}") from error
        return self._last_loads

    def outputs(self) -> dict:
        """Outputs by interface name (degrees where the interface says deg)."""
        self._require_initialized("outputs")
        state = self.state
        loads = self.current_loads()
        yaw, pitch, roll = euler_from_quaternion(state[6:10])
        rot = rotation_matrix(state[6:10])
        v_body = rot.T @ state[3:6]
        rates = state[10:13]
        speed = math.sqrt(float(state[3:6] @ state[3:6]))
        pressure = self.cavity_pressure()
        sigma = self.cavitation_number()
        controls = self.controls(state)
        wetting = self.dynamics.body_wetting(state, self.cavity)
        return {
            "distance": float(state[0]),
            "depth": -float(state[1]),
            "lateral_offset": float(state[2]),
            "speed": speed,
            "pitch": math.degrees(pitch),
            "yaw": math.degrees(yaw),
            "roll": math.degrees(roll),
            "angle_of_attack": math.degrees(angle_of_attack(v_body)),
            "roll_rate": math.degrees(float(rates[0])),
            "yaw_rate": math.degrees(float(rates[1])),
            "pitch_rate": math.degrees(float(rates[2])),
            "cavity_length": float(self.cavity.length),
            "cavity_diameter": float(self.cavity.max_diameter),
            "cavitation_number": sigma,
            "cavity_pressure": pressure,
            "cavitator_drag": float(loads.cavitator_drag),
            "cavitator_lift": float(loads.cavitator_lift),
            "planing_force": float(loads.planing_force),
            "wall_contact": int(loads.wall_contact),
            "fin_force_normal": float(loads.fin_force_body[1]),
            "fin_force_side": float(loads.fin_force_body[2]),
            "body_wetted_fraction": wetting.wetted_fraction,
            "forebody_wetted": wetting.forebody_wetted,
            "delta_z_applied": math.degrees(controls.delta_z),
            "delta_z_balanced": math.degrees(self.delta_z_balanced),
            "pitch_balanced": math.degrees(self.pitch_balanced),
            "cavitator_base_diameter": float(self.cavitator.base_diameter),
        }

    def _record(self):
        """Append the row of the current time; its planing force and wall contact are NaN until known
        (:meth:`_fill_row_loads`, or :meth:`results` for the last row)."""
        state = self.state
        _, pitch, _ = euler_from_quaternion(state[6:10])
        self._rows.append((self.time, float(state[0]), -float(state[1]), float(state[2]), pitch,
                           float(state[12]), self.cavity.length, self.cavity_pressure(), math.nan, math.nan))

    def _fill_row_loads(self, time: float, loads) -> None:
        """Give the recorded row of ``time`` [s] the loads of its state: those of the first RK4 stage of the step
        that starts from it (:meth:`step`). Only that row: with recording paused, or after :meth:`set_state` to a
        time no row has, nothing is filled (review of 2026-12-13: until then every row carried the loads of the
        row before it, and the first row a placeholder 0 N, "no contact")."""
        if self._rows and self._rows.last()[0] == time:
            self._rows.last()[8:10] = (loads.planing_force, loads.wall_contact)

    def results(self):
        """Recorded history as a pandas DataFrame, units in the column names (:data:`RESULT_COLUMNS`: one row
        per internal step with ``record=True``; every interface output at the current time is in :meth:`outputs`).

        Every column of a row is of that row's time and state, the planing force and wall contact included (the
        last row's computed here; missing, ``NaN`` / ``<NA>``, only where the model could not evaluate its loads,
        e.g. after a :class:`SimulationStop`). ``wall_contact`` is a nullable integer column."""
        import pandas as pd

        if self._rows and math.isnan(self._rows.last()[8]) and self._rows.last()[0] == self.time:
            try:
                self._fill_row_loads(self.time, self.current_loads())
            except SimulationStop:
                pass  # a state the loads cannot be evaluated at: the last row keeps NaN
        rows = self._rows.array()
        columns = {}
        for index, (name, unit) in enumerate(RESULT_COLUMNS):
            values = np.degrees(rows[:, index]) if unit.startswith("deg") else rows[:, index]  # recorded in rad
            columns[f"{name} [{unit}]"] = pd.array(values, dtype="Float64").astype("Int64") \
                if name == "wall_contact" else values
        return pd.DataFrame(columns)

    # ------------------------------------------------------------------------------------------
    # state for FMU rollback
    # ------------------------------------------------------------------------------------------
    def get_state(self) -> dict:
        """The whole time-stepping state, JSON-safe (lists, floats)."""
        self._require_initialized("get_state")
        return {"state": [float(x) for x in self.state], "step_index": int(self.step_index), "t0": float(self.t0),
                "inputs": dict(self.inputs), "cavity": self.cavity.get_state(), "gas": self.gas.get_state(),
                "cone_angle": float(self.cavitator.cone_angle),
                "cavity_pressure_mode": int(self.settings.cavity_pressure_mode),
                "gas_supply_reference": int(self.settings.gas_supply_reference),
                "held_cavity_pressure": self._held_cavity_pressure,
                "previous_cavity_pressure": self._previous_cavity_pressure, "model": self.model_fingerprint()}

    def model_fingerprint(self) -> str:
        """sha256 of what a state belongs to: the vehicle, the settings, the water, the start's speed, depth and
        supply, the cavitator sized at initialisation, the initial cone angle and the balance (delta_z*, psi*) the
        stabiliser holds. :meth:`set_state` refuses a state of another (a state of a 0.5 ms run read into a 1 ms one
        came back at twice its time; API audit, 2026-12-13; with a fixed cavitator_diameter a 40 deg run's state
        was accepted into a 60 deg run until a second audit of that day added the cone angle and the balance)."""
        import hashlib

        text = repr((self.vehicle, self.settings, self.water, self.initial_speed, self.initial_depth,
                     self.initial_supply_rate, float(self.cavitator.base_diameter), self.leakage_law,
                     float(getattr(self, "initial_cone_angle", math.nan)),
                     float(getattr(self, "delta_z_balanced", math.nan)), float(getattr(self, "pitch_balanced", math.nan))))
        return hashlib.sha256(text.encode("utf-8")).hexdigest()

    def set_state(self, saved: dict) -> None:
        """Restore a state of :meth:`get_state` (bit-identical replay).

        A state saved with another ``cavity_pressure_mode`` or ``gas_supply_reference`` (a state without the
        key is of the default) is refused with a :class:`ParameterError`, before anything is restored: the gas
        mass of one supply reference would be integrated with the other's supply term and leakage constant
        (until the review of 2026-12-13 that was accepted silently; the FMU slave rebuilds the model from the
        snapshot's parameters, so it never mixed them).
        """
        where = "Simulation.set_state"
        self._require_initialized("set_state")
        try:
            for name, default in (("cavity_pressure_mode", GAS_BALANCE), ("gas_supply_reference", SUPPLY_AT_CAVITY)):
                value, own = int(saved.get(name, default)), int(getattr(self.settings, name))
                if value != own:
                    raise ParameterError(f"{where}: the state was saved with {name} = {value}, this simulation "
                                         f"has {own}")
            saved_model, own_model = saved.get("model"), self.model_fingerprint()
            if saved_model is not None and saved_model != own_model:
                raise ParameterError(f"{where}: the state belongs to another model (vehicle, settings, water, start or "
                                     f"cavitator: fingerprint {saved_model[:12]}..., this simulation's "
                                     f"{own_model[:12]}...); restore it into a Simulation built and initialised with "
                                     f"the same parameters and initial inputs")
            self._check_saved(saved, where)
        except ParameterError:
            raise
        except (KeyError, TypeError, ValueError, AttributeError) as error:
            raise ParameterError(f"{where}: the state is malformed ({type(error).__name__}: {error}); expected a "
                                 f"dict of Simulation.get_state") from error
        # all or nothing (FMU audit, 2026-12-13: a corrupt state was half restored and failed at the next step)
        backup = self.get_state()
        try:
            self._restore(saved)
        except Exception as error:
            self._restore(backup)
            if isinstance(error, ParameterError):
                raise
            raise ParameterError(f"{where}: the state is malformed ({type(error).__name__}: {error}); nothing "
                                 f"restored") from error
        self.stop_event = None  # the restored state is one the run could go on from
        self.run_end = None
        # the recorded history after the restored time is no longer the run's history
        now = self.time
        self._rows.drop_after(now)

    def _check_saved(self, saved: dict, where: str) -> None:
        """ParameterError naming the first entry of a :meth:`get_state` dict that cannot be this simulation's state."""
        state = np.asarray(saved["state"], dtype=float)
        if state.shape != self.state.shape or not np.all(np.isfinite(state)):
            raise ParameterError(f"{where}: state = {saved['state']!r} is not {self.state.size} finite values "
                                 f"(position [m], quaternion, velocity [m/s], angular velocity [rad/s])")
        step_index = saved["step_index"]
        if isinstance(step_index, bool) or not float(step_index).is_integer() or step_index < 0:
            raise ParameterError(f"{where}: step_index = {step_index!r} is not an integer >= 0")
        check_finite("t0", saved["t0"], where)
        by_name = {variable.name: variable for variable in interface.INPUTS}
        for name, value in saved["inputs"].items():
            if name not in by_name:
                raise ParameterError(f"{where}: inputs has {name!r}, not an input of the interface "
                                     f"({', '.join(by_name)})")
            _checked_value(by_name[name], value, where)
        missing = [name for name in by_name if name not in saved["inputs"]]
        if missing:  # the next step would raise a KeyError (an audit of 2026-12-13)
            raise ParameterError(f"{where}: inputs lacks {', '.join(missing)} (a state holds every input of the "
                                 f"interface: {', '.join(by_name)})")
        cone = by_name["cone_angle"]
        cone_deg = math.degrees(float(saved["cone_angle"]))
        if not cone.minimum - 1e-9 <= cone_deg <= cone.maximum + 1e-9:
            raise ParameterError(f"{where}: cone_angle = {saved['cone_angle']!r} rad ({cone_deg!r} deg) is outside "
                                 f"the valid range [{cone.minimum:g}, {cone.maximum:g}] deg")
        sections = np.asarray(saved["cavity"]["sections"], dtype=float)
        if not np.all(np.isfinite(sections)):
            raise ParameterError(f"{where}: the cavity's sections hold a non-finite value")
        held = saved.get("held_cavity_pressure")
        if held is not None:
            check_finite("held_cavity_pressure", held, where)
        previous = saved.get("previous_cavity_pressure")
        if previous is not None:
            check_finite("previous_cavity_pressure", previous, where)

    def _restore(self, saved: dict) -> None:
        self.state = np.array(saved["state"], dtype=float)
        self.step_index = int(saved["step_index"])
        self.t0 = float(saved["t0"])
        self.inputs = {k: float(v) for k, v in saved["inputs"].items()}
        self.cavity.set_state(saved["cavity"])
        self.gas.set_state(saved["gas"])
        self.cavitator.cone_angle = float(saved["cone_angle"])
        held = saved.get("held_cavity_pressure")
        self._held_cavity_pressure = None if held is None else float(held)
        previous = saved.get("previous_cavity_pressure")  # (a state saved before 2026-12-14 has none: restarted)
        self._previous_cavity_pressure = None if previous is None else float(previous)
        self._last_loads = None
        self._in_contact = None  # the count of contact changes goes on from here (a caution, not the model's state)


def _check_number(name: str, value, where: str, unit: str, what: str = ""):
    """ParameterError unless ``value`` is one real number (:func:`supercav_fmu.interface.is_real_number`: not a bool,
    not a string), saying it is not ``what`` (default "a real number [unit]"); returns it."""
    if not interface.is_real_number(value):
        raise ParameterError(f"{where}: {name} = {value!r} is not {what or f'a real number [{unit}]'}")
    return value


def _check_settings(settings: SimulationSettings, where: str) -> None:
    """ParameterError naming a setting outside its valid values: a SimulationSettings built in code bypasses the
    interface's checks (internal_step = 0 ended in a ZeroDivisionError, leakage_law = 7 ran the automatic law and
    cavity_pressure_mode = 9 stopped the gas balance without a word; API audit, 2026-12-13). gas_supply_reference is
    checked where it is used (:meth:`Simulation._supply_pressure`)."""
    check_range("internal_step", _check_number("internal_step", settings.internal_step, where, "s"), 0.0, math.inf,
                where, "s", low_inclusive=False, high_inclusive=False)
    choices = {"speed_mode": (0, 1), "cavity_pressure_mode": (GAS_BALANCE, PRESSURE_HELD, SIGMA_HELD, VENTED),
               "leakage_law": (0, 1, 2), "fin_wetting": (0, 1), "planing_model": PLANING_MODELS,
               "fin_model": FIN_MODELS, "cavity_axis_lift": CAVITY_AXIS_LIFT}
    for name, valid in choices.items():
        value = getattr(settings, name)
        if isinstance(value, bool) or value not in valid:
            raise ParameterError(f"{where}: {name} = {value!r} is not one of {list(valid)}")
    if settings.cavity_pressure_mode == VENTED and not settings.ventilated:
        # a vapour cavity open to the atmosphere is an air cavity: the combination would silently run the vapour one
        raise ParameterError(f"{where}: cavity_pressure_mode = {VENTED} (vented, p_c = p_atm) needs ventilated = true "
                             f"(a vapour cavity, ventilated = false, is at the vapour pressure)")


def _mapping(values, name: str, where: str) -> dict:
    """``values`` as a dict of names, or a ParameterError naming what it is instead."""
    if not hasattr(values, "items"):
        raise ParameterError(f"{where}: {name} = {values!r} is not a mapping of names to values (a dict)")
    return dict(values)


def _checked_value(variable, value, where):
    """Check a parameter/input value against its interface declaration (type, then finite and in range)."""
    problem = interface.type_problem(variable, value)
    if problem is not None:
        raise ParameterError(f"{where}: {problem}")
    if variable.type == "Boolean":
        return bool(value)
    if variable.type == "Integer":
        value = int(value)
    problem = interface.value_problem(variable, value)
    if problem is not None:
        raise ParameterError(f"{where}: {problem}")
    return value if variable.type == "Integer" else float(value)


@jitable
def _free_volume_kernel(cavity_volume, cavity_length, body_length, cylinder_start, body_radius, cavitator_radius):
    """Gas volume: the cavity volume minus the body volume inside the cavity [m^3] (at least 1e-6)."""
    inside = min(cavity_length, body_length)
    body = volume_ahead_kernel(inside, body_length, cylinder_start, body_radius, cavitator_radius)
    return max(cavity_volume - body, 1e-6)


#: Statuses of :func:`_after_rigid_step`'s cavity part.
_LIFT_DIRECTION_ZERO = 20


@jit
def _after_rigid_step(storage, cavitator, start, end, max_sections, cavity_time, cavity_path, h, motion,
                      lift_coefficient, lift_direction, cavity_pressure, constants, depth_at_centre,
                      lift_offset_current, base_diameter, cone_angle, sqrt_cx0, factor, gamma, ventilated, gas_mass,
                      gas_values, supply_rate, c_x0):
    """Steps 3-4 of :meth:`Simulation.step` after the rigid body, compiled: the cavity advance
    (``UnsteadyCavity.advance``: a new section at the cavitator's new position ``motion`` with the
    cavitator's lift there, ``lift_coefficient`` / ``lift_direction`` of the step's end state (eq. (9); the
    first stage's until 2026-12-14), every section aged with ``cavity_pressure``, the p_c the RK4 stages held) and
    the gas balance with the new cavity volume (``VentilatedCavityGas.advance``: sigma at the cavitator depth, D_c of
    eq. (4), the free gas
    volume = cavity volume - body volume inside it).

    ``constants``: water density, gravity, atmospheric pressure, body length, cylinder start, body
    radius, cavitator radius. Returns ``(start, end, cavity time, cavity path, cavity status, gas mass,
    gas status, free volume, cavitator depth, speed)``; a non-zero status is an error the caller
    raises (:data:`_LIFT_DIRECTION_ZERO`, the cavity's max_sections, the gas statuses of
    ``VentilatedCavityGas.raise_for_status``).
    """
    rho, gravity, p_atm = constants[0], constants[1], constants[2]
    length_b, cylinder_start, body_radius, cavitator_radius = constants[3], constants[4], constants[5], constants[6]
    c_y, lx, ly, lz = lift_input_kernel(lift_coefficient, lift_direction[0], lift_direction[1], lift_direction[2])
    lx, ly, lz, lift_status = _lift_unit(c_y, lx, ly, lz)
    vx, vy, vz = motion[1, 0], motion[1, 1], motion[1, 2]
    speed = math.sqrt(vx * vx + vy * vy + vz * vz)
    depth_n = max(-motion[0, 1], 0.0)
    if lift_status:
        return start, end, cavity_time, cavity_path, _LIFT_DIRECTION_ZERO, gas_mass, 0, 0.0, depth_n, speed
    direction = _normalised(vx / speed, vy / speed, vz / speed)
    start, end, cavity_time, cavity_path, status = _advance_sections(
        storage, cavitator, start, end, max_sections, cavity_time, cavity_path, h,
        (motion[0, 0], motion[0, 1], motion[0, 2]), direction, speed, base_diameter, cone_angle, cavity_pressure,
        rho, gravity, p_atm, c_y, (lx, ly, lz), depth_at_centre, lift_offset_current, sqrt_cx0, factor, gamma)
    if status or not ventilated:
        return start, end, cavity_time, cavity_path, status, gas_mass, 0, 0.0, depth_n, speed
    sigma = max(cavitation_number_kernel(p_atm, rho, gravity, depth_n, cavity_pressure, speed), 1e-4)
    diameter = max_diameter_kernel(base_diameter, c_x0, min(sigma, 0.2))
    volume = _frontal_volume_kernel(cavitator) + _sections_volume(storage, start, end)
    free_volume = _free_volume_kernel(volume, _length_kernel(storage[:, start:end], cavitator, cavity_path), length_b,
                                      cylinder_start, body_radius, cavitator_radius)
    gas_mass, gas_status = _gas_step_kernel(gas_mass, h, supply_rate, volume, free_volume, speed, depth_n, diameter,
                                            gas_values)
    return start, end, cavity_time, cavity_path, 0, gas_mass, gas_status, free_volume, depth_n, speed
