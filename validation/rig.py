"""Validation part ``rig``: the pitch-free towing-tank rig of [P] section 10, run through the FMU.

The rig is a configuration of the shipped vehicle model (``SupercavVehicle.fmu``, interface
``supercav_fmu/interface.py``): ``rig_mode = True`` tows the model at constant speed with the pivot
at the initial depth and leaves it free in pitch only about ``pivot_station``
(``VehicleDynamics.pivot_derivative``; [P] section 10, Fig. 14). Everything the paper does not give
(model length, mass, inertia, pivot, fins) comes from ``tank_data/rig_assumptions.toml`` (ALL
ASSUMED, each with its reason) and the tank conditions from ``tank_data/tank_test.toml`` ([P]
section 2), through the loaders of :mod:`validation.tank_data`. The assumed geometry is sized on
the model's own steady tank cavity at its own sigma0 (issue 5; the numbers behind it:
:mod:`validation.rig_geometry`, held to the TOML by ``tests/unit/test_rig.py``); nothing is fitted
on the 4.6 Hz, so the frequency check is a prediction.

Public API
----------
``rig_parameters(rig, tank, start_pitch_deg, towing_speed, ...) -> dict``
    FMU parameters of one rig run (interface names and units).
``rig_inputs(rig, tank, cone_angle_deg) -> dict``
    FMU inputs of one rig run.
``run_in_process(parameters, inputs, duration, communication_step) -> DataFrame``
    The same run with :class:`supercav_fmu.simulation.Simulation` in this process (fast tests).
``FmuRig(fmu_path)``
    One fmpy ``FMU2Slave`` instance, reset between runs (sweeps reuse it); ``.run(...)`` as above.
``case_runner(run, rig, tank, ...) -> callable(start_pitch_deg, speed, cone_angle_deg, rotary_angle_deg=None)``
    The runner :func:`validation.regimes.regime_map` calls; a run the model stopped raises
    :class:`RigRunStopped` (the map records it as "undetermined" with the reason).
``default_grid(rig, tank) -> MapGrid``, ``trim_cases(grid) -> list[MapCase]``
    The map's cases: the study grid of ``rig_assumptions.toml`` at the assumed 0 deg adapter and, for
    the assumed cone, at every rotary-angle adapter of the tank (``tank_test.toml``, [P] section 2);
    starts at the model's own wall trims (:func:`model_trims`) and 0.1 deg either side.
``regime_table(run_case, cases) -> DataFrame``
    The map (columns :data:`RIG_MAP_COLUMNS`).
``ricochet_choices(table, assumed_rotary_angle) -> list[RicochetChoice]``
    Which classified run each ricochet-frequency check reads (pure: from the map table alone); the
    main check falls back to another adapter when the assumed one has no ricochet, and says so.
``run(out_dir) -> list[Check]``
    The part: regime map through the FMU, the three regimes, the ricochet frequencies, figures, and two
    studies for the lower-wall checks' notes: the gas-treatment diagnostic (:mod:`validation.rig_pulsation`)
    and the mass-balance sensitivity (:mod:`validation.rig_mass_balance`); and for the ricochet checks' notes
    the grid starts run to 2 s (:func:`validation.rig_pulsation.long_runs`).

Run frames have the columns of :data:`FRAME_COLUMNS` (unit in the name; the FMU outputs, then the gauge cavity
pressure ``cavity_gauge_pressure_Pa`` = p_c - :data:`ATMOSPHERIC_PRESSURE`); ``wall_contact`` carries
the FMU's codes (0 none, 1 lower wall, 2 upper wall, 3 elsewhere). ``frame.attrs["stop_reason"]``
is "" for a run that reached its end, else the model's reason.

Choices of this module (not from [P]), each with its reason:

* :data:`LEAKAGE_LAW` = 2 (twin vortex): the tank has sigma Fr_d ~ 0.45 < 1 (tank_data/README.md,
  consistency checks), the gravity-dominated closure (physics notes section 3); set explicitly, as
  ``Simulation``'s automatic law tries the re-entrant jet first.
* :data:`RUN_DURATION` = 1.0 s, :data:`SETTLE_TIME` = 0.5 s: the model's ventilated tank cavity
  keeps its length only for about 1 s before its gas/cavity oscillation grows (measured here:
  the cavitation number starts to leave sigma0 +/- 0.003 at 0.8-1.5 s for internal steps of
  4e-3 to 5e-4 s, even with the model held level), so longer runs measure the cavity's
  instability, not the rig's regime. 0.5 s settled window = 2.3 periods of 4.6 Hz.
  Since 2026-12-12 that oscillation is identified: the cavity's breathing mode, linearly unstable in
  this model (+7.2 1/s at 26 Hz at the earlier default rig's upper-wall trim; docs/rig-runs.md section 12), so the 1 s
  window shows the regimes *before* it has grown from its small seed: continued to 3 s, the
  trim neighbours leave the trim after 1 s (the earlier default rig's upper-wall ones at about 1.3 s, the default
  rig's lower-wall ones at 1.1-1.3 s), while with the cavity pressure held they stay (docs/rig-runs.md sections
  13, 21; the report's ``rig_persistence.csv``).
* :data:`INTERNAL_STEP` = 1e-3 s (the interface default): cavity section spacing V h = 9 mm at
  9 m/s. (An earlier measurement here, a 0.02 s supply pulse with the model level, had the cavity mode
  "nearly neutral" at 1e-3 and 5e-4 s; the breathing-mode analysis of 2026-12-12 measures it growing
  at +7.6-8.2 1/s at 0.125-0.5 ms, step-converged: it was not neutral.) The regime verdicts of the
  1 s runs hold at 0.5-0.125 ms (docs/rig-runs.md section 10).
* :data:`COMMUNICATION_STEP` = 0.01 s: 100 samples/s, twice the paper's 50 frames/s video ([P] §2).
* The map's cases (:func:`default_grid`, :func:`trim_cases`; docs/rig-runs.md section 8): the
  ``[regime_map]`` grid of ``rig_assumptions.toml`` at the assumed 0 deg adapter, the same pitch x
  speed grid of the assumed cone at the tank's other adapters (-14, -7.5, +7.5, +14 deg: the adapters
  of [P] section 2's cavitator-force tests, ``tank_test.toml``; their use on the section 10 pitch-free
  model is an ASSUMPTION, section 10 gives no rotary angle), and starts at the model's own wall trims and
  :data:`TRIM_START_OFFSET_DEG` = 0.1 deg either side (the grid's 2 deg step cannot hit an
  equilibrium; the neighbours ask whether the planing there is steady): 147 runs, about 2 min.
* :data:`FREQUENCY_TOLERANCE` = 9 % relative: one video frame (0.02 s) in one 0.217 s period of
  4.6 Hz, the resolution of a frequency read from the paper's 50 frame/s video over a single cycle
  ([P] gives neither the number of cycles counted nor an uncertainty; tank_data/README.md).

References
----------
[P] Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone
    cavitators" (``shared/seed``), sections 2 and 10.
"""

from __future__ import annotations

import dataclasses
import math
import time as _time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Mapping

import numpy as np
import pandas as pd

from supercav_fmu import interface
from supercav_fmu.checks import ParameterError, check_positive, check_range
from supercav_fmu.water import Water

from . import regimes as rg
from .results import Check, compare
from .tank_data import SERIES_RUN_KEYS, RigAssumptions, TankTest, load_rig_assumptions, load_tank_test

PART = "rig"

#: Leakage law of the rig runs: 2 = twin vortex (sigma Fr_d < 1 in the tank, see module docstring).
LEAKAGE_LAW = 2
#: Fin layout code of a horizontal pair (``supercav_fmu/interface.py``: 2 horizontal pair).
HORIZONTAL_FIN_PAIR = 2
#: Fixed internal step of the model in rig runs [s] (CHOICE, module docstring).
INTERNAL_STEP = 1.0e-3
#: Communication step of the FMU and sample interval of the run frames [s] (CHOICE).
COMMUNICATION_STEP = 0.01
#: Simulated time of one rig run [s] (CHOICE, module docstring: the cavity's ~1 s of steadiness).
RUN_DURATION = 1.0
#: Start of the settled window the regimes are classified on [s] (CHOICE).
SETTLE_TIME = 0.5
#: Towing speeds [m/s] and cone angles [deg] of the report's rig points and of the studies at them (paper section 2:
#: 7-10 m/s, its low, middle and high; the cones 40, 60, 120 deg of the tank tests; the rig map of docs/rig-runs.md).
RIG_SPEEDS = (7.0, 8.5, 10.0)
RIG_CONE_ANGLES_DEG = (40.0, 60.0, 120.0)
#: The rotary-angle adapters of the tank tests [deg] (paper section 2): delta_z is fixed in a run.
RIG_ROTARY_ANGLES_DEG = (-14.0, -7.5, 0.0, 7.5, 14.0)
#: Relative tolerance of the ricochet frequency against 4.6 Hz (one 50 frame/s video frame per cycle).
FREQUENCY_TOLERANCE = 0.02 / (1.0 / 4.6)

#: Columns of a run frame: (frame column, FMU output, factor from the FMU unit to the frame unit).
_OUTPUT_COLUMNS = (
    ("pitch_deg", "pitch"),
    ("pitch_rate_deg_s", "pitch_rate"),
    ("wall_contact", "wall_contact"),
    ("cavity_length_m", "cavity_length"),
    ("cavity_diameter_m", "cavity_diameter"),
    ("cavity_pressure_Pa", "cavity_pressure"),
    ("cavitation_number", "cavitation_number"),
    ("planing_force_N", "planing_force"),
    ("cavitator_lift_N", "cavitator_lift"),
    ("forebody_wetted", "forebody_wetted"),
)
#: The model's atmospheric pressure [Pa] (the default water of ``Simulation`` and of the FMU; no parameter sets it).
ATMOSPHERIC_PRESSURE = Water().atmospheric_pressure
#: Columns derived from the FMU outputs: the gauge pressure p_c - p_atm [Pa] (the recorded-series schema's
#: ``cavity_gauge_pressure_Pa``: what a differential sensor referenced to the atmosphere reads), so that a recorded
#: gauge column is compared (validation.recorded_runs).
_DERIVED_COLUMNS = ("cavity_gauge_pressure_Pa",)
FRAME_COLUMNS = ("time_s",) + tuple(column for column, _ in _OUTPUT_COLUMNS) + _DERIVED_COLUMNS
FMU_OUTPUTS = tuple(output for _, output in _OUTPUT_COLUMNS)


class RigRunStopped(RuntimeError):
    """The model stopped a rig run before its end (``reason``: the model's message; ``frame``: the rows so far)."""

    def __init__(self, reason: str, frame: pd.DataFrame):
        super().__init__(reason)
        self.reason = reason
        self.frame = frame


# ------------------------------------------------------------------------------------------------
# Parameters and inputs of a rig run
# ------------------------------------------------------------------------------------------------

def mid_range(interval) -> float:
    """Middle of a tank-data interval (``Interval.low``, ``.high``), in its SI unit."""
    return 0.5 * (interval.low + interval.high)


def inertia_about_mass_centre(pitch_inertia_about_pivot: float, mass: float, pivot_station: float,
                              mass_centre_station: float) -> float:
    """I_zz about the mass centre from the rig's inertia about the pivot (parallel axes) [kg m^2].

    ``I_cg = I_pivot - m d^2``, ``d = mass_centre_station - pivot_station``: the model's
    ``pivot_derivative`` adds ``m d^2`` back (``supercav_fmu/dynamics.py``).

    Raises
    ------
    ParameterError
        If the result is not positive (the pivot inertia is below ``m d^2``).
    """
    where = "rig.inertia_about_mass_centre"
    offset = mass_centre_station - pivot_station
    inertia = pitch_inertia_about_pivot - mass * offset ** 2
    if not inertia > 0.0:
        raise ParameterError(f"{where}: pitch_inertia_about_pivot = {pitch_inertia_about_pivot!r} kg m^2 is "
                             f"outside the valid range (m d^2 = {mass * offset ** 2:g}, inf) kg m^2 for the "
                             f"pivot {abs(offset):g} m from the mass centre")
    return inertia


def rig_parameters(rig: RigAssumptions, tank: TankTest, *, start_pitch_deg: float, towing_speed: float,
                   internal_step: float = INTERNAL_STEP, **overrides) -> dict:
    """FMU parameters (``supercav_fmu/interface.py`` names and units) of one rig run.

    Parameters
    ----------
    rig : RigAssumptions
        ``load_rig_assumptions()`` (ALL ASSUMED, SI).
    tank : TankTest
        ``load_tank_test()`` ([P] section 2, SI).
    start_pitch_deg : float
        Starting pitch psi(0) [deg], > 0 nose up (the model starts at rest in pitch).
    towing_speed : float
        Carriage speed [m/s], within the interface range of ``initial_speed`` (1-400 m/s).
    internal_step : float
        Fixed internal step of the model [s].
    **overrides
        Any further interface parameter (for studies; named in the run's record).

    Notes
    -----
    * ``initial_depth``: the pivot at the tank's cavitator immersion H = 150 mm ([P] section 2);
      at zero pitch the cavitator is at H. ASSUMED: the paper gives H for the fixed cavitator tests.
    * ``gas_supply_rate_initial``: the middle of Q_in = 6.4-7.2 l/s ([P] section 2). ASSUMED: the
      paper does not give Q_in per run.
    * ``inertia_x``: a solid cylinder's m R^2 / 2; it does not act (the rig locks roll).
    * ``cavitator_diameter``: the tank cavitators' 50 mm base ([P] section 2), not the eq. (5) sizing.
    """
    where = "rig.rig_parameters"
    check_range("start_pitch_deg", start_pitch_deg, *SERIES_RUN_KEYS["start_pitch_deg"][1:], where, "deg")
    speed = interface.by_name()["initial_speed"]  # the model's range, so that the FMU and in-process runs agree
    check_range("towing_speed", towing_speed, speed.minimum, speed.maximum, where, "m/s")
    if rig.fin_count != 2:
        raise ParameterError(f"{where}: fin_count = {rig.fin_count!r} is outside the valid range [2, 2] "
                             f"(only a horizontal pair acts in pitch; interface fin_layout 2)")
    parameters = {
        "rig_mode": True,
        "start_balanced": False,
        "autopilot": False,
        "leakage_law": LEAKAGE_LAW,
        "body_length": rig.model_length,
        "body_diameter": rig.body_diameter,
        "mass": rig.mass,
        "x_cg": rig.mass_centre_station,
        "inertia_y": inertia_about_mass_centre(rig.pitch_inertia_about_pivot, rig.mass, rig.pivot_station,
                                               rig.mass_centre_station),
        "inertia_x": 0.5 * rig.mass * (0.5 * rig.body_diameter) ** 2,
        "pivot_station": rig.pivot_station,
        "cavitator_diameter": rig.cavitator_base_diameter,
        "fin_layout": HORIZONTAL_FIN_PAIR,
        "fin_span": rig.fin_span,
        "fin_chord": rig.fin_chord,
        "fin_station": rig.fin_station,
        "initial_speed": float(towing_speed),
        "initial_depth": tank.suspension.immersion_depth.value,
        "gas_supply_rate_initial": mid_range(tank.conditions.air_supply_rate),
        "initial_pitch": float(start_pitch_deg),
        "internal_step": float(internal_step),
    }
    known = {v.name for v in interface.PARAMETERS}
    for name in overrides:
        if name not in known:
            raise ParameterError(f"{where}: {name!r} is not an FMU parameter; valid names: {sorted(known)}")
    parameters.update(overrides)
    return parameters


def assumed_rotary_angle_deg(rig: RigAssumptions) -> float:
    """The assumed rotary angle of a single rig run [deg] (``cavitator_rotary_angle``: the 0 deg adapter)."""
    return round(math.degrees(rig.cavitator_rotary_angle), 9)  # round: deg -> rad -> deg


def rig_inputs(rig: RigAssumptions, tank: TankTest, *, cone_angle_deg: float | None = None,
               rotary_angle_deg: float | None = None) -> dict:
    """FMU inputs of one rig run: cone angle [deg], rotary angle [deg], gas supply [m^3/s].

    ``cone_angle_deg`` defaults to the assumed cavitator's; ``rotary_angle_deg`` (delta_z, fixed for
    the run: the tank's adapters are 0, +/-7.5, +/-14 deg, [P] section 2) to the assumed 0 deg
    adapter; the supply is the middle of [P] section 2's Q_in (held constant).
    """
    where = "rig.rig_inputs"
    cone = round(math.degrees(rig.cavitator_cone_angle), 9) if cone_angle_deg is None else float(cone_angle_deg)
    check_range("cone_angle_deg", cone, *SERIES_RUN_KEYS["cone_angle_deg"][1:], where, "deg")
    rotary = assumed_rotary_angle_deg(rig) if rotary_angle_deg is None else float(rotary_angle_deg)
    check_range("rotary_angle_deg", rotary, *SERIES_RUN_KEYS["rotary_angle_deg"][1:], where, "deg")
    return {"cone_angle": cone, "delta_z": rotary, "delta_y": 0.0,
            "fin_deflection": 0.0, "gas_supply_rate": mid_range(tank.conditions.air_supply_rate)}


def run_frame(times, rows, stop_reason: str, host: str) -> pd.DataFrame:
    """A run frame (:data:`FRAME_COLUMNS`) from the sample times [s] and the rows of :data:`FMU_OUTPUTS`, with the
    stop reason ("" for a run that reached its end) and the host ("in-process", "fmu") in its ``attrs``."""
    frame = pd.DataFrame(rows, columns=FMU_OUTPUTS)
    frame.columns = [column for column, _ in _OUTPUT_COLUMNS]
    frame.insert(0, "time_s", np.asarray(times, dtype=float))
    frame["cavity_gauge_pressure_Pa"] = frame["cavity_pressure_Pa"] - ATMOSPHERIC_PRESSURE
    frame["wall_contact"] = frame["wall_contact"].astype(int)
    frame["forebody_wetted"] = frame["forebody_wetted"].astype(bool)
    frame.attrs["stop_reason"] = stop_reason
    frame.attrs["host"] = host
    return frame


def check_run_arguments(duration, communication_step, where):
    """Refuse a non-positive run duration [s] or a communication step [s] outside 1e-5 s..duration (``where`` in the
    message)."""
    check_positive("duration", duration, where, "s")
    check_range("communication_step", communication_step, 1e-5, duration, where, "s")


def case_setup(case: "MapCase", internal_step: float = INTERNAL_STEP, **overrides) -> tuple[dict, dict]:
    """FMU parameters and inputs of the selected rig file's run started at ``case`` (its start pitch, speed, cone
    and adapter; :func:`rig_parameters`, :func:`rig_inputs`); ``overrides`` are extra interface parameters."""
    assumptions, tank = load_rig_assumptions(), load_tank_test()
    parameters = rig_parameters(assumptions, tank, start_pitch_deg=case.start_pitch_deg, towing_speed=case.speed,
                                internal_step=internal_step, **overrides)
    inputs = rig_inputs(assumptions, tank, cone_angle_deg=case.cone_angle_deg, rotary_angle_deg=case.rotary_angle_deg)
    return parameters, inputs


def case_simulation(case: "MapCase", internal_step: float = INTERNAL_STEP, **overrides):
    """An initialised :class:`supercav_fmu.simulation.Simulation` of :func:`case_setup`'s parameters and inputs,
    for studies that step it themselves; ``overrides`` are extra interface parameters."""
    from supercav_fmu.simulation import Simulation

    parameters, inputs = case_setup(case, internal_step, **overrides)
    simulation = Simulation.from_parameters(parameters)
    simulation.set_inputs(inputs)
    simulation.initialize()
    return simulation


def run_in_process(parameters: Mapping[str, object], inputs: Mapping[str, float], duration: float = RUN_DURATION,
                   communication_step: float = COMMUNICATION_STEP) -> pd.DataFrame:
    """One rig run with :class:`supercav_fmu.simulation.Simulation` in this process.

    The same sequence as the FMU slave (``from_parameters``, ``set_inputs``, ``initialize``,
    ``advance_to`` each communication point, ``outputs``), so that it agrees with :class:`FmuRig`
    to round-off. A :class:`~supercav_fmu.simulation.SimulationStop` ends the run: the frame holds
    the rows up to the last completed communication step and ``attrs["stop_reason"]`` the reason.
    """
    from supercav_fmu.simulation import Simulation, SimulationStop

    check_run_arguments(duration, communication_step, "rig.run_in_process")
    simulation = Simulation.from_parameters(dict(parameters))
    simulation.set_inputs(dict(inputs))
    simulation.initialize()
    n_steps = int(round(duration / communication_step))
    try:
        values = simulation.outputs()
    except SimulationStop as stop:  # a load law out of range at the start itself
        return run_frame([], [], f"SimulationStop: {stop.reason}", "in-process")
    times, rows = [0.0], [[values[name] for name in FMU_OUTPUTS]]
    stop_reason = ""
    for k in range(1, n_steps + 1):
        try:
            simulation.advance_to(k * communication_step)
            values = simulation.outputs()
        except SimulationStop as stop:
            stop_reason = f"SimulationStop: {stop.reason}"
            break
        times.append(k * communication_step)
        rows.append([values[name] for name in FMU_OUTPUTS])
    return run_frame(times, rows, stop_reason, "in-process")


class FmuRig:
    """The rig through the FMU: one fmpy ``FMU2Slave`` instance, reset (fmi2Reset) between runs.

    Parameters
    ----------
    fmu_path : path
        ``SupercavVehicle.fmu`` (``supercav build-fmu`` / :func:`validation.fmu_step.ensure_fmu`).

    Notes
    -----
    The instance is a :class:`supercav_fmu.fmu_driver.FmuInstance` (its log collects the model's stop reasons
    through the driver's persistent callbacks, which avoid fmpy 0.3.32's logger-proxy segfault, docs/fmi.md). A
    process that has imported ``supercav_fmu`` runs the FMU on that imported copy of the package (Python's module
    cache, docs/fmi.md), the same source in this repository.
    """

    def __init__(self, fmu_path: Path | str):
        from supercav_fmu.fmu_driver import FmuInstance

        self.fmu_path = Path(fmu_path)
        self._instance = FmuInstance(self.fmu_path, instance_name="rig", where="rig.FmuRig")
        self.runs = 0

    def run(self, parameters: Mapping[str, object], inputs: Mapping[str, float], duration: float = RUN_DURATION,
            communication_step: float = COMMUNICATION_STEP) -> pd.DataFrame:
        """One rig run through the FMU; the frame of :func:`run_in_process` (``attrs["host"] = "fmu"``)."""
        check_run_arguments(duration, communication_step, "rig.FmuRig.run")
        self.runs += 1
        fmu = self._instance
        fmu.start({**parameters, **inputs})
        times, rows = [0.0], [fmu.get(FMU_OUTPUTS)]
        stop_reason = ""
        n_steps = int(round(duration / communication_step))
        for k in range(n_steps):
            stop_reason = fmu.do_step(communication_step, time=k * communication_step)
            if stop_reason:
                break
            times.append((k + 1) * communication_step)
            rows.append(fmu.get(FMU_OUTPUTS))
        if len(rows) == 1 and not stop_reason and any("failed" in m for m in fmu.messages):
            stop_reason = [m for m in fmu.messages if "failed" in m][-1]
        return run_frame(times, rows, stop_reason, "fmu")

    def close(self) -> None:
        """Terminate and free the instance, remove the unzipped FMU."""
        self._instance.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


# ------------------------------------------------------------------------------------------------
# Cases, regime map
# ------------------------------------------------------------------------------------------------

RunFunction = Callable[..., pd.DataFrame]


def case_runner(run: RunFunction, rig: RigAssumptions, tank: TankTest, *, duration: float = RUN_DURATION,
                communication_step: float = COMMUNICATION_STEP, keep: dict | None = None,
                **overrides) -> Callable[..., pd.DataFrame]:
    """``run_case(start_pitch_deg, speed, cone_angle_deg, rotary_angle_deg=None) -> frame``.

    The first three arguments are those :func:`validation.regimes.regime_map` passes; the rotary
    angle [deg] defaults to the assumed 0 deg adapter (:func:`assumed_rotary_angle_deg`).

    Parameters
    ----------
    run : callable
        :func:`run_in_process` or ``FmuRig(...).run``.
    keep : dict, optional
        Filled with :func:`case_key` ``-> frame`` of every run (figures).
    **overrides
        Extra interface parameters passed to :func:`rig_parameters`.

    A run the model stopped before ``duration`` raises :class:`RigRunStopped` (its frame attached),
    so that the map records it as undetermined with the reason instead of classifying a truncated run.
    """
    def run_case(start_pitch_deg: float, speed: float, cone_angle_deg: float,
                 rotary_angle_deg: float | None = None) -> pd.DataFrame:
        parameters = rig_parameters(rig, tank, start_pitch_deg=start_pitch_deg, towing_speed=speed, **overrides)
        inputs = rig_inputs(rig, tank, cone_angle_deg=cone_angle_deg, rotary_angle_deg=rotary_angle_deg)
        frame = run(parameters, inputs, duration, communication_step)
        if keep is not None:
            keep[case_key(start_pitch_deg, speed, cone_angle_deg, inputs["delta_z"])] = frame
        if frame.attrs.get("stop_reason"):
            end = frame["time_s"].iloc[-1] if len(frame) else 0.0
            raise RigRunStopped(f"stopped at t = {end:.2f} s: {frame.attrs['stop_reason']}", frame)
        return frame

    return run_case


def case_key(start_pitch_deg: float, speed: float, cone_angle_deg: float,
             rotary_angle_deg: float) -> tuple[float, float, float, float]:
    """Key of a run in the part's frame store: (start pitch [deg], speed [m/s], cone [deg], delta_z [deg])."""
    return (float(start_pitch_deg), float(speed), float(cone_angle_deg), float(rotary_angle_deg))


#: Label of a case on the study grid of ``rig_assumptions.toml`` (column ``start_data`` of the map).
GRID_START = "grid"
#: Offset of the two neighbouring starts around a model trim [deg] (CHOICE): 0.1 deg moves the transom
#: 1 mm at the 0.6 m arm, below what a tank model's starting pitch can be set to, so a regime a tank
#: records as *steady* should survive it; measured: the earlier default rig's upper-wall trims (delta_z <= 0) return
#: from it, the default rig's upper-wall trims too and its lower-wall trims at 1 of 10 (docs/rig-runs.md section 21).
TRIM_START_OFFSET_DEG = 0.1


@dataclass(frozen=True)
class MapCase:
    """One case of the part's regime map.

    Attributes
    ----------
    start_pitch_deg, speed, cone_angle_deg, rotary_angle_deg : float
        Starting pitch [deg], towing speed [m/s], cone angle [deg], fixed rotary angle delta_z [deg].
    start_data : str
        :data:`GRID_START`, or how the start was derived from a model trim (e.g. "lower-wall trim",
        "lower-wall trim +0.1 deg").
    trim_pitch_deg : float
        The model trim the start was derived from [deg] (NaN on the grid).
    """

    start_pitch_deg: float
    speed: float
    cone_angle_deg: float
    rotary_angle_deg: float
    start_data: str = GRID_START
    trim_pitch_deg: float = math.nan

    @property
    def key(self) -> tuple[float, float, float, float]:
        return case_key(self.start_pitch_deg, self.speed, self.cone_angle_deg, self.rotary_angle_deg)


@dataclass(frozen=True)
class MapGrid:
    """Cases of the part's regime map (run-time budget: docs/rig-runs.md section 8).

    At the assumed adapter ``rotary_angles_deg[0]``: the full pitch x speed grid at
    ``cone_angles_deg[0]`` and the pitch axis at ``partial_speed`` for the other cones (as before the
    adapters were added). At each other adapter of the tank: the full pitch x speed grid at
    ``cone_angles_deg[0]`` only.
    """

    start_pitches_deg: tuple[float, ...]
    speeds: tuple[float, ...]
    cone_angles_deg: tuple[float, ...]
    partial_speed: float
    rotary_angles_deg: tuple[float, ...] = (0.0,)

    def cases(self) -> list[MapCase]:
        """Every grid case, in run order."""
        first, *others = self.cone_angles_deg
        assumed, *adapters = self.rotary_angles_deg
        cases = [MapCase(p, v, first, assumed) for v in self.speeds for p in self.start_pitches_deg]
        cases += [MapCase(p, self.partial_speed, b, assumed) for b in others for p in self.start_pitches_deg]
        cases += [MapCase(p, v, first, r) for r in adapters for v in self.speeds for p in self.start_pitches_deg]
        return cases


def default_grid(rig: RigAssumptions, tank: TankTest) -> MapGrid:
    """The study grid of ``rig_assumptions.toml`` ([regime_map]) over the tank's rotary-angle adapters.

    Pitch x speed at the assumed cone, pitch only at the middle speed for the other cones, and the
    pitch x speed grid of the assumed cone at every adapter of ``tank_test.toml`` ([rotary_angles],
    [P] section 2: the adapters of the cavitator-force tests; their use on the section 10 pitch-free
    suspension is an ASSUMPTION, section 10 gives no rotary angle), the assumed 0 deg adapter first.
    """
    pitches = tuple(round(math.degrees(p), 9) for p in rig.map_start_pitch)  # round: deg -> rad -> deg
    speeds = tuple(rig.map_towing_speed)
    assumed_cone = round(math.degrees(rig.cavitator_cone_angle), 9)
    cones = tuple(sorted({round(math.degrees(b), 9) for b in rig.map_cone_angle},
                         key=lambda b: (b != assumed_cone, b)))
    assumed_rotary = assumed_rotary_angle_deg(rig)
    rotary = tuple(sorted({round(math.degrees(r), 9) for r in tank.rotary_angles.values} | {assumed_rotary},
                          key=lambda r: (r != assumed_rotary, r)))
    return MapGrid(pitches, speeds, cones, speeds[len(speeds) // 2], rotary)


def assumed_cone_grid_cases(grid: MapGrid, all_adapters: bool = True) -> list[MapCase]:
    """The grid starts of ``grid`` at its first (the assumed) cone: at every adapter, or at the assumed one
    (``grid.rotary_angles_deg[0]``) with ``all_adapters=False``."""
    cone, rotary = grid.cone_angles_deg[0], grid.rotary_angles_deg[0]
    return [case for case in grid.cases() if case.cone_angle_deg == cone
            and (all_adapters or case.rotary_angle_deg == rotary)]


def long_run_cases(grid: MapGrid) -> list[MapCase]:
    """The starts of the report's 2 s diagnostic (:func:`validation.rig_pulsation.long_runs`): the assumed cone's grid
    starts at every adapter (:func:`assumed_cone_grid_cases`) and, since 2026-12-13, the other tank cones' over the
    grid's pitches and every speed at the assumed adapter (the map has them at ``partial_speed`` only; docs/rig-runs.md
    section 21: with p_c held the 120 deg cone ricochets)."""
    cases = assumed_cone_grid_cases(grid)
    assumed = grid.rotary_angles_deg[0]
    return cases + [MapCase(p, v, cone, assumed) for cone in grid.cone_angles_deg[1:] for v in grid.speeds
                    for p in grid.start_pitches_deg]


TrimFinder = Callable[[float, float, float], list]


def model_trims(speed: float, cone_angle_deg: float, rotary_angle_deg: float) -> list[tuple[float, str]]:
    """The rig's equilibria with the tail on a wall: ``[(pitch [deg], "lower" | "upper"), ...]``.

    From the trim solver of :func:`validation.linear.rig_trim_point` (the model laid at rest in its
    own steady tank cavity, the pivot moment's root; docs/linearisation.md section 6), the same rig.
    """
    from . import linear

    found = []
    for contact in ("lower", "upper"):
        try:
            trim = linear.rig_trim_point(speed, cone_angle_deg, contact, delta_z_deg=rotary_angle_deg)
        except linear.RigTrimError:
            continue
        found.append((math.degrees(trim.pitch), contact))
    return found


def trim_cases(grid: MapGrid, find_trims: TrimFinder = model_trims,
               offset_deg: float = TRIM_START_OFFSET_DEG) -> list[MapCase]:
    """Starts at the model's own wall trims and at +/- ``offset_deg`` around them [deg].

    At every adapter and speed of ``grid`` at its first cone: for each trim ``find_trims(speed, cone,
    rotary)`` returns, the starts psi* - offset, psi*, psi* + offset ([P] section 10 gives no starting
    data; starting at an equilibrium asks whether the model can plane there, the neighbours whether
    that planing is steady).
    """
    check_positive("offset_deg", offset_deg, "rig.trim_cases", "deg")
    cone = grid.cone_angles_deg[0]
    cases = []
    for rotary in grid.rotary_angles_deg:
        for speed in grid.speeds:
            for pitch, contact in find_trims(speed, cone, rotary):
                for offset in (-offset_deg, 0.0, offset_deg):
                    label = f"{contact}-wall trim" + (f" {offset:+g} deg" if offset else "")
                    cases.append(MapCase(pitch + offset, speed, cone, rotary, label, pitch))
    return cases


#: Columns of the part's map: those of :func:`validation.regimes.regime_map`, then the adapter and start.
RIG_MAP_COLUMNS = rg.MAP_COLUMNS + ["rotary_angle_deg", "start_data", "trim_pitch_deg", "forebody_wetted_share"]


def forebody_wetted_share(frame: pd.DataFrame | None, settle_time: float = SETTLE_TIME) -> float:
    """Share of a run's samples from ``settle_time`` on (the classified window) with the nose frustum wetted [1]
    (FMU output ``forebody_wetted``: outside the transom planing law's domain, docs/rig-runs.md section 18);
    nan for a run without samples there."""
    if frame is None or "forebody_wetted" not in frame.columns:
        return math.nan
    settled = frame.loc[frame["time_s"] >= settle_time - 1e-9, "forebody_wetted"]
    return float(settled.mean()) if len(settled) else math.nan


def regime_table(run_case, cases, progress=None, thresholds=None) -> pd.DataFrame:
    """:func:`validation.regimes.regime_map` of every :class:`MapCase` (failed runs recorded).

    ``run_case(start_pitch_deg, speed, cone_angle_deg, rotary_angle_deg)`` as :func:`case_runner`
    makes it; ``progress(done, total, row)`` after each case; ``thresholds`` the classifier's
    (:class:`validation.regimes.ClassificationThresholds`, default its defaults). Columns :data:`RIG_MAP_COLUMNS`.
    """
    tables = []
    for done, case in enumerate(cases, start=1):
        ran = {}

        def run_one(pitch, speed, cone, rotary=case.rotary_angle_deg):
            ran["frame"] = run_case(pitch, speed, cone, rotary)
            return ran["frame"]

        table = rg.regime_map(run_one, [case.start_pitch_deg], [case.speed], [case.cone_angle_deg],
                              settle_time=SETTLE_TIME, thresholds=thresholds, on_error="record")
        table["rotary_angle_deg"] = float(case.rotary_angle_deg)
        table["start_data"] = case.start_data
        table["trim_pitch_deg"] = float(case.trim_pitch_deg)
        table["forebody_wetted_share"] = forebody_wetted_share(ran.get("frame"))
        tables.append(table)
        if progress is not None:
            progress(done, len(cases), table.iloc[0])
    if not tables:
        return pd.DataFrame(columns=RIG_MAP_COLUMNS)
    return pd.concat(tables, ignore_index=True)[RIG_MAP_COLUMNS]


def row_key(row) -> tuple[float, float, float, float]:
    """:func:`case_key` of a map row (the frame store's key)."""
    return case_key(row["start_pitch_deg"], row["towing_speed_m_s"], row["cone_angle_deg"], row["rotary_angle_deg"])


# ------------------------------------------------------------------------------------------------
# The part
# ------------------------------------------------------------------------------------------------

SECTION10 = "paper section 10 (three regimes recorded 'in dependence on the starting data')"
REGIME_CHECKS = {
    rg.LOWER_WALL_PLANING: "tank/regime/lower_wall_planing",
    rg.UPPER_WALL_PLANING: "tank/regime/upper_wall_planing",
    rg.RICOCHET: "tank/regime/ricochet",
}
#: The ricochet-frequency check at the assumed adapter (:func:`ricochet_choices`).
MAIN_FREQUENCY_CHECK = "tank/ricochet_frequency"


def _case_text(row) -> str:
    text = (f"psi0 = {row['start_pitch_deg']:.4g} deg, V = {row['towing_speed_m_s']:g} m/s, "
            f"beta_n = {row['cone_angle_deg']:g} deg, delta_z = {row.get('rotary_angle_deg', 0.0):+g} deg")
    start = row.get("start_data", GRID_START)
    return text if start == GRID_START else f"{text} (start: the model's {start})"


_TRIM_CONTACT = {rg.LOWER_WALL_PLANING: "lower", rg.UPPER_WALL_PLANING: "upper"}


def _trim_rows(table: pd.DataFrame, contact: str) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(starts at the model's ``contact``-wall trims, their neighbours) of a map table."""
    if "start_data" not in table:
        empty = table.iloc[0:0]
        return empty, empty
    label = f"{contact}-wall trim"
    return table[table["start_data"] == label], table[table["start_data"].str.startswith(label + " ")]


def trim_start_summary(table: pd.DataFrame, regime: str) -> str:
    """How the starts at the model's own trims on ``regime``'s wall, and their neighbours, were classified."""
    contact = _TRIM_CONTACT.get(regime)
    if contact is None:
        return ""
    at_trim, near = _trim_rows(table, contact)
    if at_trim.empty:
        return f"The model has no {contact}-wall trim at the mapped adapters and speeds."
    where = ", ".join(f"{r['rotary_angle_deg']:+g} deg / {r['towing_speed_m_s']:g} m/s: "
                      f"{r['start_pitch_deg']:.3f} deg" for _, r in at_trim.iterrows())
    hits = int((at_trim["regime"] == regime).sum())
    near_hits = int((near["regime"] == regime).sum())
    return (f"The model's {contact}-wall trims (delta_z / V: psi*) {where}: started there, {hits} of "
            f"{len(at_trim)} classified {regime}; started {TRIM_START_OFFSET_DEG:g} deg either side, "
            f"{near_hits} of {len(near)}.")


def nearest_candidate(table: pd.DataFrame, regime: str) -> pd.Series | None:
    """The map row that comes closest to ``regime`` when none was classified so (for the notes)."""
    finished = table[table["error"] == ""]
    if finished.empty:
        return None
    if regime == rg.LOWER_WALL_PLANING:
        score = finished["lower_fraction"]
    elif regime == rg.UPPER_WALL_PLANING:
        score = finished["upper_fraction"]
    else:  # most lower/upper alternations, then the largest pitch oscillation
        score = 1.0e3 * finished["wall_alternations"].astype(float) + finished["pitch_range_deg"].fillna(0.0)
    return finished.loc[score.idxmax()]


def regime_evidence(table: pd.DataFrame, regime: str, frames: dict | None = None) -> pd.DataFrame:
    """The map rows that count as evidence of ``regime``: classified so, and not started on an equilibrium.

    A start exactly at the model's own trim (``start_data`` "<wall>-wall trim") is an equilibrium of the
    model (``Simulation.initialize`` lays the cavity the trim solver uses), so staying there tests the
    trim solver, not the regime: it never counts. A start 0.1 deg beside a trim counts only if its
    disturbance does not grow by the settled window (:func:`disturbance_amplification` <= 1; without
    ``frames`` it does not count). Grid starts count as classified.
    """
    found = table[table["regime"] == regime]
    if "start_data" not in found or found.empty:
        return found
    keep = found["start_data"] == GRID_START
    if frames is not None:
        for contact in _TRIM_CONTACT.values():
            _, beside = _trim_rows(found, contact)
            for index, row in beside.iterrows():
                keep[index] = _start_amplification(row, frames) <= 1.0  # NaN (no frame) does not count
    return found[keep]


def _start_amplification(row, frames: dict) -> float:
    """:func:`disturbance_amplification` of the run of a map row started beside a trim (NaN without a
    finished run in ``frames``)."""
    if row["error"] or row_key(row) not in frames:
        return math.nan
    return disturbance_amplification(frames[row_key(row)], row["trim_pitch_deg"], TRIM_START_OFFSET_DEG)


def domain_text(found: pd.DataFrame) -> str:
    """The sentence of a regime check's note on the planing law's domain in the runs ``found`` ("" without the
    ``forebody_wetted_share`` column or with the frustum dry in every settled window)."""
    if "forebody_wetted_share" not in found or found["forebody_wetted_share"].isna().all():
        return ""
    shares = found["forebody_wetted_share"].dropna()
    wetted = int((shares > 0.0).sum())
    if wetted == 0:
        return " The nose frustum stays dry in every one of these runs (the transom planing law's domain)."
    return (f" Outside the transom planing law's domain: the nose frustum is wetted in {wetted} of these "
            f"{len(shares)} runs, over a median {shares.median():.0%} of the settled window (docs/rig-runs.md "
            f"section 18).")


def regime_check(table: pd.DataFrame, regime: str, assumptions_note: str, frames: dict | None = None) -> Check:
    """``tank/regime/<regime>``: 1 if some case of the map shows ``regime`` (:func:`regime_evidence`), reference 1."""
    classified = table[table["regime"] == regime]
    found = regime_evidence(table, regime, frames)
    trims = trim_start_summary(table, regime)
    trims = f" {trims}" if trims else ""
    if len(found) == 0 and len(classified):
        note = (f"[not reproduced] classified {regime} only in {len(classified)} runs started on the model's own "
                f"trim (an equilibrium: it tests the trim solver) or beside it with a growing disturbance "
                f"(an unstable equilibrium, not the paper's steady regime; tank/regime/<wall>/steady).{trims} "
                f"{assumptions_note}")
        return compare(REGIME_CHECKS[regime], 0.0, 1.0, "1", 0.0, SECTION10, note=note)
    if len(found):
        first = found.iloc[0]
        from_trims_only = "start_data" in found and (found["start_data"] != GRID_START).all()
        # a rig chosen while looking at which regimes appeared makes the regime a calibrated result (the project's
        # rule for "calibrated": a model choice made on this very reference; an audit of 2026-12-13 found it
        # tagged predicted beside the note's own "not an independent prediction")
        basis = "[calibrated]" if NOT_INDEPENDENT in assumptions_note else "[predicted]"
        tag = (f"{basis} only from starts within {TRIM_START_OFFSET_DEG:g} deg of the model's own trim whose "
               f"disturbance decays, never from the study grid:" if from_trims_only else basis)
        window = (f" Classified over the map's window, t = {SETTLE_TIME:g}-{RUN_DURATION:g} s: whether the regime lasts "
                  f"beyond it is tank/regime/<wall>/steady's question (its trim neighbours continued to "
                  f"{STEADY_CONTINUATION:g} s)." if regime in STEADY_CHECKS else "")
        note = (f"{tag} found in {len(found)} of {len(table)} cases, e.g. {_case_text(first)}: "
                f"{first['reason']}.{domain_text(found)}{window}{trims} {assumptions_note}")
        value = 1.0
    else:
        value = 0.0
        near = nearest_candidate(table, regime)
        near_text = (f" Closest case: {_case_text(near)}: {near['reason']}." if near is not None else "")
        note = (f"[not reproduced] no case of the {len(table)}-case map was classified {regime}; "
                f"{stop_text(table)}.{near_text}"
                f"{trims} {assumptions_note}")
    return compare(REGIME_CHECKS[regime], value, 1.0, "1", 0.0, SECTION10, note=note)


def stop_text(table: pd.DataFrame) -> str:
    """How many map runs the model stopped, and why (from the map's ``error`` column; rig_regime_map.csv)."""
    errors = table["error"].fillna("").astype(str)
    stopped = errors[errors != ""]
    if stopped.empty:
        return "no run was stopped by the model"
    transom = stopped.str.contains("into the cavity wall")
    others = stopped[~transom]
    reasons = []
    if transom.any():
        reasons.append(f"{int(transom.sum())} with the transom more than a body diameter into the wall")
    if len(others):
        example = others.iloc[0].split('SimulationStop: ')[-1]
        reasons.append(f"{len(others)} for another reason of the model's range (e.g. "
                       f"{example if len(example) <= 240 else example[:239] + '…'})")
    return (f"{len(stopped)} runs were stopped by the model ({'; '.join(reasons)}; column error of "
            f"rig_regime_map.csv)")


#: Why a dry nose frustum on the default rig is a calibrated result (docs/rig-runs.md sections 20-21).
CHOSEN_IN_DOMAIN = ("the default rig was chosen so that a restoring trim of every tank cone and speed keeps the nose "
                    "frustum dry (docs/rig-runs.md sections 20-21), so a dry run of the regime is what it was chosen for")


def domain_check(table: pd.DataFrame, regime: str, frames: dict | None = None,
                 rig_chosen_in_domain: bool = False) -> Check | None:
    """``<regime check>/in_planing_domain``: 1 if a run that shows ``regime`` (:func:`regime_evidence`) keeps the nose
    frustum dry over its whole settled window (map column ``forebody_wetted_share`` = 0: inside the transom planing
    law's domain, docs/rig-runs.md section 18), reference 1; None when no run shows the regime (nothing to qualify).

    Criterion set on 2026-12-13 after the map's shares had been seen (every upper-wall planing run wetted): it
    asks whether the regime the model shows is one the model describes, not a paper number. A pass is tagged
    calibrated when ``rig_chosen_in_domain`` (the default rig, :data:`CHOSEN_IN_DOMAIN`; an audit of 2026-12-13 found
    it tagged predicted), predicted otherwise."""
    found = regime_evidence(table, regime, frames)
    if len(found) == 0 or "forebody_wetted_share" not in found or found["forebody_wetted_share"].isna().all():
        return None
    shares = found["forebody_wetted_share"].dropna()
    dry = int((shares == 0.0).sum())
    classified = (table.loc[table["regime"] == regime, "forebody_wetted_share"].dropna()
                  if {"regime", "forebody_wetted_share"} <= set(table.columns) else shares)
    text = (f"{dry} of the {len(found)} runs counted as evidence of {regime} (rig.regime_evidence) keep the nose "
            f"frustum dry over the settled window; median share wetted {shares.median():.2f}; of all "
            f"{len(classified)} runs classified {regime}, {int((classified == 0.0).sum())} dry (FMU output "
            f"forebody_wetted; docs/rig-runs.md section 18)")
    passed = f"[calibrated] {CHOSEN_IN_DOMAIN}: {text}" if rig_chosen_in_domain else f"[predicted] {text}"
    note = passed if dry else (f"[not reproduced] predicted, nothing calibrated: {text}. The model shows the regime "
                               f"only outside the transom planing law's domain on the assumed rig")
    return compare(f"{REGIME_CHECKS[regime]}/in_planing_domain", float(dry > 0), 1.0, "1", 0.0, SECTION10, note=note,
                   criterion="exact: at least one run of the regime with the nose frustum dry")


STEADY_CHECKS = {
    rg.LOWER_WALL_PLANING: "tank/regime/lower_wall_planing/steady",
    rg.UPPER_WALL_PLANING: "tank/regime/upper_wall_planing/steady",
}
#: The checks of regime 1 whose note carries the p_c-held diagnostic (:mod:`validation.rig_pulsation`).
LOWER_WALL_CHECK_IDS = (REGIME_CHECKS[rg.LOWER_WALL_PLANING], STEADY_CHECKS[rg.LOWER_WALL_PLANING])
#: The checks of regime 2 whose note carries the persistence beyond the 1 s window (:mod:`validation.rig_pulsation`).
UPPER_WALL_CHECK_IDS = (REGIME_CHECKS[rg.UPPER_WALL_PLANING], STEADY_CHECKS[rg.UPPER_WALL_PLANING])
#: The checks whose note carries the longer runs of :func:`validation.rig_pulsation.long_runs`: the ricochet
#: regime check and every ricochet-frequency check (the main one and those per adapter, ``.../delta_z/...``).
RICOCHET_CHECK_IDS = (REGIME_CHECKS[rg.RICOCHET], MAIN_FREQUENCY_CHECK)


def persistence_cases(cases, rotary_angle_deg: float, speed: float) -> tuple[str, list]:
    """The trim neighbours the report continues beyond the 1 s window (:func:`validation.rig_pulsation.persistence`):
    the map's starts at the upper-wall trim at ``rotary_angle_deg`` [deg] and ``speed`` [m/s] and 0.1 deg either side,
    or the lower-wall trim's when the rig has no upper-wall trim there; (wall, cases), wall "upper" or "lower"."""
    for wall in ("upper", "lower"):
        chosen = [case for case in cases if case.start_data.startswith(f"{wall}-wall trim ")
                  and case.rotary_angle_deg == rotary_angle_deg and case.speed == speed]
        if chosen:
            return wall, chosen
    return "upper", []


def is_ricochet_check(check_id: str) -> bool:
    """Whether ``check_id`` is one of :data:`RICOCHET_CHECK_IDS` or a per-adapter frequency check under them."""
    return check_id in RICOCHET_CHECK_IDS or check_id.startswith(MAIN_FREQUENCY_CHECK + "/")


def disturbance_amplification(frame: pd.DataFrame, trim_pitch_deg: float, offset_deg: float,
                              settle_time: float = SETTLE_TIME) -> float:
    """max |psi - psi*| over the settled window divided by the starting offset |psi(0) - psi*| [1].

    Below 1: the disturbance of the start has decayed by the window (the trim holds the model);
    above 1: it has grown. NaN for a run without a sample in the window.
    """
    check_positive("offset_deg", offset_deg, "rig.disturbance_amplification", "deg")
    window = frame[frame["time_s"] >= settle_time]
    if window.empty:
        return math.nan
    return float(np.max(np.abs(window["pitch_deg"].to_numpy() - trim_pitch_deg)) / offset_deg)


#: How long the starts beside a trim that pass :func:`steady_check`'s rule over the map's window are continued [s]
#: (as ``validation.rig_pulsation.PERSISTENCE_DURATION``): the map's 1 s ends before the cavity's breathing mode has
#: grown from its seed (module docstring), so a pass on it alone says nothing of a disturbance growing after 1 s.
STEADY_CONTINUATION = 3.0


def steady_neighbours(table: pd.DataFrame, frames: dict, regime: str) -> list["MapCase"]:
    """The starts 0.1 deg either side of every ``regime``-wall trim whose two neighbours pass :func:`steady_check`'s
    rule over the map's window: the runs :func:`steady_check` needs continued to :data:`STEADY_CONTINUATION`."""
    contact = _TRIM_CONTACT[regime]
    at_trim, near = _trim_rows(table, contact)
    chosen = []
    for _, centre in at_trim.iterrows():
        same = _trim_neighbours(near, centre)
        gains = [_start_amplification(row, frames) for _, row in same.iterrows()]
        if len(same) and (same["regime"] == regime).all() and all(np.isfinite(gains)) and max(gains) <= 1.0:
            chosen += [MapCase(row["start_pitch_deg"], row["towing_speed_m_s"], row["cone_angle_deg"],
                               row["rotary_angle_deg"], row["start_data"], row["trim_pitch_deg"])
                       for _, row in same.iterrows()]
    return chosen


def _trim_neighbours(near: pd.DataFrame, centre) -> pd.DataFrame:
    """The rows of ``near`` (starts beside a trim) at the trim ``centre``'s adapter, speed and cone."""
    return near[(near["rotary_angle_deg"] == centre["rotary_angle_deg"])
                & (near["towing_speed_m_s"] == centre["towing_speed_m_s"])
                & (near["cone_angle_deg"] == centre["cone_angle_deg"])]


def _continued_amplification(row, continued: dict) -> tuple[float, str]:
    """(:func:`disturbance_amplification` of the continued run of a start beside a trim over t >= SETTLE_TIME to its
    end, what happened): inf when the model stopped it, NaN when it was not continued."""
    frame = continued.get(row_key(row))
    if frame is None:
        return math.nan, "not continued"
    end = float(frame["time_s"].iloc[-1]) if len(frame) else 0.0
    if frame.attrs.get("stop_reason"):  # also a run stopped at its start (no row: run_in_process)
        return math.inf, f"stopped by the model at {end:.2f} s"
    if not len(frame):
        return math.nan, "continued run without rows"
    return disturbance_amplification(frame, row["trim_pitch_deg"], TRIM_START_OFFSET_DEG), f"ran to {end:.2f} s"


def steady_check(table: pd.DataFrame, frames: dict, regime: str, continued: dict | None = None) -> Check:
    """``tank/regime/<regime>/steady``: 1 if, at some model trim on that wall, both starts 0.1 deg either
    side are classified ``regime`` and neither amplifies its disturbance by the settled window
    (:func:`disturbance_amplification` <= 1); reference 1 ([P] section 10: the *steady* planing).

    A rule of this check, not of the classifier (unchanged): the classifier's 1 deg pitch range over a
    0.5 s window does not see a departure from an unstable trim that is still small at 1 s
    (docs/rig-runs.md section 8). ``continued``: :func:`row_key` -> the same start run to
    :data:`STEADY_CONTINUATION` (:func:`steady_neighbours`); when given, a trim passes only if neither neighbour's
    continued run is stopped by the model or amplifies its disturbance over t >= SETTLE_TIME to its end (an audit of
    2026-12-13: the +14 deg adapter's neighbours at 8.5 and 10 m/s, amplification 0.95 and 0.55 over the map's 1 s,
    left their trims by 1 deg at 1.75-2.13 s and were stopped by the model at 2.4-2.6 s).
    """
    contact = _TRIM_CONTACT[regime]
    at_trim, near = _trim_rows(table, contact)
    parts, steady = [], False
    for _, centre in at_trim.iterrows():
        same = _trim_neighbours(near, centre)
        gains = [_start_amplification(row, frames) for _, row in same.iterrows()]
        classified = bool(len(same)) and bool((same["regime"] == regime).all())
        worst = max(gains) if gains and all(np.isfinite(gains)) else math.nan
        ok = classified and worst <= 1.0
        longer = ""
        if ok and continued is not None:
            late = [_continued_amplification(row, continued) for _, row in same.iterrows()]
            # NaN (not continued) does not pass: whichever neighbour it is (max() kept a NaN only in first place)
            worst_late = (math.nan if any(math.isnan(gain) for gain, _ in late) else max(gain for gain, _ in late))
            ok = worst_late <= 1.0
            longer = (f"; continued to {STEADY_CONTINUATION:g} s: amplification {worst_late:.2f} ("
                      + ", ".join(dict.fromkeys(what for _, what in late)) + ")")
        steady = steady or ok
        parts.append(f"delta_z {centre['rotary_angle_deg']:+g} deg, {centre['towing_speed_m_s']:g} m/s "
                     f"(psi* {centre['trim_pitch_deg']:.3f} deg): neighbours "
                     f"{'both' if classified else 'not both'} {regime}, amplification {worst:.2f}{longer}")
    if not parts:
        note = f"[not reproduced] predicted: the model has no {contact}-wall trim at the mapped adapters and speeds"
    else:
        tag = "[predicted]" if steady else "[not reproduced] predicted:"  # the basis column reads "predicted"
        rule = ("" if continued is None else
                f", and the same over the two starts continued to {STEADY_CONTINUATION:g} s, neither stopped by the "
                f"model")
        note = (f"{tag} starts {TRIM_START_OFFSET_DEG:g} deg either side of each {contact}-wall trim; steady = both "
                f"classified {regime} and max |psi - psi*| over t >= {SETTLE_TIME:g} s at most the starting offset "
                f"(amplification <= 1){rule}. " + "; ".join(parts) + "." + domain_text(near))
    return compare(STEADY_CHECKS[regime], 1.0 if steady else 0.0, 1.0, "1", 0.0,
                   f"{SECTION10}; regime {'1' if regime == rg.LOWER_WALL_PLANING else '2'}: 'the steady planing'",
                   note=note)


def frequency_check(estimate, tank: TankTest, case_text: str, assumptions_note: str,
                    check_id: str = MAIN_FREQUENCY_CHECK) -> Check:
    """``check_id`` [Hz] against 4.6 Hz ([P] section 10), status predicted (nothing fitted).

    ``case_text`` (which run the frequency was read from, :attr:`RicochetChoice.provenance`) opens the
    note, right after its tag."""
    reference = tank.regime(rg.RICOCHET).frequency
    tolerance_text = (f"tolerance {FREQUENCY_TOLERANCE:.0%}: one 50 frame/s video frame (0.02 s, [P] section 2) "
                      f"in one period of the paper's 4.6 Hz (0.217 s)")
    if estimate is None:
        return compare(check_id, math.nan, reference.value, "Hz", FREQUENCY_TOLERANCE,
                       reference.source, "relative",
                       note=f"[not reproduced] no ricochet in the regime map, so no frequency; {tolerance_text}. "
                            f"{assumptions_note}")
    peak = (f"spectral {estimate.spectral:.3f} Hz" if math.isfinite(estimate.spectral) else
            "no spectral peak inside the search band (from 1.5 cycles per window to the Nyquist frequency: the "
            "dominant content lies outside it)")
    note = (f"[predicted] {case_text}: {peak}, crossings {estimate.crossings:.3f} Hz "
            f"({estimate.n_cycles} cycles over {estimate.duration:.2f} s); no rig parameter "
            f"was fitted on the 4.6 Hz; {tolerance_text}. {assumptions_note}")
    if not math.isfinite(estimate.spectral):  # no frequency: a failing check that says why (not an error of the part)
        return compare(check_id, math.nan, reference.value, "Hz", FREQUENCY_TOLERANCE, reference.source, "relative",
                       note=note)
    comparison = rg.compare_ricochet_frequency(estimate, status="predicted", tank_test=tank)
    return compare(check_id, comparison.computed, comparison.reference, "Hz",
                   FREQUENCY_TOLERANCE, reference.source, "relative", note=note)


#: The words of the default rig's summary that make a regime found on it a calibrated result, not a prediction (the
#: rig was picked from a hand sweep while looking at which regimes appeared): :func:`regime_check` tags on them.
NOT_INDEPENDENT = "the regimes found are not an independent prediction"


def assumptions_summary(rig: RigAssumptions, tank: TankTest) -> str:
    """One sentence naming the assumed rig (for the check notes): the repository's rig, a variant of it in
    ``tank_data/`` (no entry marked measured), or a user's file (``--rig-assumptions``) by its path, with the entries
    its file marks as measured by the user."""
    from .tank_data import is_default_file, is_repository_file

    path = Path(rig.path).resolve()
    if is_default_file("rig_assumptions", path):
        return (f"ASSUMED rig (tank_data/rig_assumptions.toml): {_rig_numbers(rig, tank)} Its body diameter and "
                f"pivot (with the mass and inertia their rules give) are the nearest to the earlier default rig whose "
                f"trims lie inside the planing law's domain for every tank cone and speed, a rule stated before the "
                f"sweep and adopted after the report had been run on this rig (docs/rig-runs.md sections 20-21); its "
                f"length, fins and cone are the earlier rig's, sized from "
                f"the model's own tank cavity and picked from a hand sweep while looking at which regimes appeared "
                f"(never at the frequency): {NOT_INDEPENDENT}.")
    if is_repository_file(path) and not rig.measured_names():
        return (f"ASSUMED rig variant of the repository (tank_data/{path.name}, not the default; its reasons and "
                f"tank_data/README.md say how it was chosen): {_rig_numbers(rig, tank)}")
    measured = rig.measured_names()
    return (f"user-supplied rig ({rig.path}; measured by the user: {', '.join(measured) or 'none'}; the other "
            f"values as its file's reasons say): {_rig_numbers(rig, tank)}")


def _rig_numbers(rig: RigAssumptions, tank: TankTest) -> str:
    return (f"L = {rig.model_length:g} m, "
            f"D = {rig.body_diameter * 1e3:g} mm, m = {rig.mass:g} kg, I_pivot = {rig.pitch_inertia_about_pivot:g} "
            f"kg m^2, pivot {rig.pivot_station:g} m, mass centre {rig.mass_centre_station:g} m, "
            f"fins {rig.fin_count} x {rig.fin_span * 1e3:g} x "
            f"{rig.fin_chord * 1e3:g} mm; "
            f"H = {tank.suspension.immersion_depth.value * 1e3:g} mm, Q_in = "
            f"{mid_range(tank.conditions.air_supply_rate) * 1e3:g} l/s ({_tank_source(tank)}); twin-vortex leakage; "
            f"runs of {RUN_DURATION:g} s classified after {SETTLE_TIME:g} s.")


def initial_cavitation_numbers(frames: dict) -> dict[tuple[float, float], float]:
    """sigma [1] at t = 0 (the model's initial equilibrium cavity) per (towing speed [m/s], cone angle [deg]),
    from the run with the rotary angle, then the starting pitch, nearest to 0 (the cavitator then at the
    immersion H). ``frames``: :func:`case_key` -> run frame."""
    nearest: dict = {}
    for (pitch, speed, cone, rotary), frame in frames.items():
        rank = (abs(rotary), abs(pitch))
        if len(frame) and rank < nearest.get((speed, cone), ((math.inf, math.inf), 0.0))[0]:
            nearest[(speed, cone)] = (rank, float(frame["cavitation_number"].iloc[0]))
    return {key: value for key, (_, value) in sorted(nearest.items())}


def cavitation_number_text(frames: dict, tank: TankTest) -> str:
    """The model's sigma0 per speed and cone against [P] section 2's sigma range (for the notes)."""
    sigma = initial_cavitation_numbers(frames)
    interval = tank.conditions.cavitation_number
    values = ", ".join(f"{s:.4f} ({v:g} m/s, {b:g} deg)" for (v, b), s in sigma.items())
    return (f"Model sigma0 (twin-vortex equilibrium at the supplied Q_in): {values}; {_tank_source(tank)}: "
            f"{interval.low:g}-{interval.high:g}. The rig's length and fins were sized on the model's own cavity at "
            f"these sigma0 (with the earlier default's 120 mm body; rig_assumptions.toml, validation/rig_geometry.py), "
            f"not on eq. (4) at sigma = 0.035.")


def _tank_source(tank: TankTest) -> str:
    """Where the tank conditions of the notes come from: "[P] section 2" for the repository's tank file, else the
    file's path (a user's values are not the paper's)."""
    from .tank_data import is_default_file

    if is_default_file("tank_test", tank.path):
        return "[P] section 2"
    return f"tank file {tank.path}"


def _rig_fmu(out_dir: Path) -> Path:
    from .fmu_step import ensure_fmu

    return ensure_fmu(out_dir)


def ricochet_cases(table: pd.DataFrame, assumed_rotary_angle: float) -> dict[float, pd.Series]:
    """The first ricochet row of the map per rotary angle [deg], the assumed adapter first."""
    ricochets = table[table["regime"] == rg.RICOCHET]
    first = {}
    for _, row in ricochets.iterrows():
        first.setdefault(float(row["rotary_angle_deg"]), row)
    return dict(sorted(first.items(), key=lambda item: (item[0] != assumed_rotary_angle, item[0])))


@dataclass(frozen=True)
class RicochetChoice:
    """The run a ricochet-frequency check reads: its check id, the map row and the assumed adapter [deg]."""

    check_id: str
    row: pd.Series
    assumed_rotary_angle_deg: float

    @property
    def rotary_angle_deg(self) -> float:
        return float(self.row["rotary_angle_deg"])

    @property
    def fallback(self) -> bool:
        """True for the main check when the assumed adapter had no ricochet (another adapter's run stands in)."""
        return self.check_id == MAIN_FREQUENCY_CHECK and self.rotary_angle_deg != self.assumed_rotary_angle_deg

    @property
    def provenance(self) -> str:
        """Which adapter, speed and start the ricochet came from; a fallback says so in its first word."""
        row = self.row
        start = row.get("start_data", GRID_START)
        start_text = "the study grid" if start == GRID_START else f"the model's {start}"
        run = (f"psi0 = {row['start_pitch_deg']:.4g} deg, V = {row['towing_speed_m_s']:g} m/s, "
               f"beta_n = {row['cone_angle_deg']:g} deg, start: {start_text}")
        adapter, assumed = f"{self.rotary_angle_deg:+g} deg", f"{self.assumed_rotary_angle_deg:+g} deg"
        if self.fallback:
            return (f"FALLBACK, no ricochet run at the assumed delta_z = {assumed} adapter: read from the "
                    f"delta_z = {adapter} adapter's first ricochet run, {run}")
        if self.check_id == MAIN_FREQUENCY_CHECK:
            return f"from the assumed delta_z = {adapter} adapter's first ricochet run, {run}"
        return f"from the delta_z = {adapter} adapter's first ricochet run (assumed adapter: {assumed}), {run}"


def ricochet_choices(table: pd.DataFrame, assumed_rotary_angle: float) -> list[RicochetChoice]:
    """The runs the ricochet-frequency checks read, from the classified map alone (no run is made).

    :data:`MAIN_FREQUENCY_CHECK` reads the first ricochet row at the assumed adapter, or, when that
    adapter has none, at the lowest other rotary angle with one (:attr:`RicochetChoice.fallback`);
    ``tank/ricochet_frequency/delta_z/<deg>`` the first ricochet row at every other adapter. Empty
    without a ricochet."""
    return [RicochetChoice(MAIN_FREQUENCY_CHECK if n == 0 else f"{MAIN_FREQUENCY_CHECK}/delta_z/{rotary:g}", row,
                           float(assumed_rotary_angle))
            for n, (rotary, row) in enumerate(ricochet_cases(table, assumed_rotary_angle).items())]


def settled_frequency(frame: pd.DataFrame) -> rg.FrequencyEstimate:
    """The pitch frequency the ricochet checks read: :func:`validation.regimes.oscillation_frequency` of a run
    frame's pitch over ``time >= SETTLE_TIME``."""
    return rg.oscillation_frequency(frame["time_s"], np.radians(frame["pitch_deg"]), settle_time=SETTLE_TIME)


def ricochet_frequency_checks(table: pd.DataFrame, frames: dict, tank: TankTest, assumed_rotary_angle: float,
                              note: str) -> tuple[list[Check], tuple | None]:
    """The ricochet frequency against 4.6 Hz at the runs of :func:`ricochet_choices`, spectral estimate
    over the settled window; each note opens with the run it was read from (and FALLBACK when the main
    check's run is not at the assumed adapter). Also returns the key of the main check's run (for the
    spectrum figure; None without a ricochet)."""
    checks, spectrum_case = [], None
    for choice in ricochet_choices(table, assumed_rotary_angle):
        key = row_key(choice.row)
        estimate = settled_frequency(frames[key])
        spectrum_case = key if choice.check_id == MAIN_FREQUENCY_CHECK else spectrum_case
        checks.append(frequency_check(estimate, tank, choice.provenance, note, choice.check_id))
    if not checks:
        checks.append(frequency_check(None, tank, "", note))
    return checks, spectrum_case


def run(out_dir) -> list[Check]:
    """The rig part: regime map through the FMU (grid and model-trim starts over the tank's adapters),
    the three regimes, the ricochet frequencies, figures, the recorded series ``tank_data`` lists against the
    runs from their starting data (:mod:`validation.recorded_runs`, ``recorded_series.csv``); and, for the
    checks' notes and the tables ``rig_pulsation.csv``, ``rig_persistence.csv``, ``rig_mass_balance.csv``, ``rig_long_runs.csv``, the
    gas-treatment diagnostic, the runs continued to 3 s, the mass-balance sensitivity and the 2 s runs; the cavity's
    breathing mode at the lower-wall trims against the tank's stable cavity (:func:`validation.breathing.tank_cavity_check`,
    table ``rig_breathing.csv``); the model's cavitation number at the tank's supply for each tank cavitator against
    [P] section 2's 0.03-0.04 (:mod:`validation.tank_sigma`, table ``tank_sigma.csv``) and its steady cavity against
    the free surface (:mod:`validation.tank_surface`, table ``tank_free_surface.csv``)."""
    out_dir = Path(out_dir)
    rig = load_rig_assumptions()
    tank = load_tank_test()
    grid = default_grid(rig, tank)
    cases = grid.cases() + trim_cases(grid)
    frames: dict = {}
    started = _time.perf_counter()

    def progress(done, total, row):
        print(f"[rig] {done}/{total} psi0 {row['start_pitch_deg']:+.4g} deg, V {row['towing_speed_m_s']:g} m/s, "
              f"beta_n {row['cone_angle_deg']:g} deg, delta_z {row['rotary_angle_deg']:+g} deg: {row['regime']} "
              f"({_time.perf_counter() - started:.0f} s)", flush=True)

    from . import recorded_runs, rig_mass_balance, rig_pulsation

    with FmuRig(_rig_fmu(out_dir)) as fmu_rig:
        run_case = case_runner(fmu_rig.run, rig, tank, keep=frames)
        table = regime_table(run_case, cases, progress)
        print("[rig] diagnostic: the lower-wall trim starts again with the cavity pressure held", flush=True)
        pulsation_rows, pulsation_case = rig_pulsation.for_report(cases, table, frames, fmu_rig.run)
        persisted_wall, neighbours = persistence_cases(cases, assumed_rotary_angle_deg(rig),
                                                       rig_pulsation.REPORT_CASE["speed"])
        print(f"[rig] the {len(neighbours)} {persisted_wall}-wall trim neighbours at "
              f"{rig_pulsation.REPORT_CASE['speed']:g} m/s continued to {rig_pulsation.PERSISTENCE_DURATION:g} s",
              flush=True)
        persistence_rows = rig_pulsation.persistence(neighbours, fmu_rig.run)
        print("[rig] sensitivity: the grid starts with the mass centre at other offsets from the pivot", flush=True)
        balance_rows = rig_mass_balance.for_report(table, frames, fmu_rig.run,
                                                   progress=lambda text: print(f"[rig] {text}", flush=True))
        long_cases = long_run_cases(grid)
        print(f"[rig] diagnostic: {len(long_cases)} starts (the assumed cone at every adapter, the other cones at the "
              f"assumed one) run to "
              f"{rig_pulsation.LONG_RUN_DURATION:g} s (gas balance, p_c held)", flush=True)
        long_ricochets: dict = {}
        long_rows = rig_pulsation.long_runs(long_cases, fmu_rig.run, frames=long_ricochets)
        steady_starts = [case for regime in STEADY_CHECKS for case in steady_neighbours(table, frames, regime)]
        print(f"[rig] the {len(steady_starts)} trim neighbours that hold over the map's window continued to "
              f"{STEADY_CONTINUATION:g} s (steady checks)", flush=True)
        continued: dict = {}
        run_long = case_runner(fmu_rig.run, rig, tank, duration=STEADY_CONTINUATION, keep=continued)
        for case in steady_starts:
            try:
                run_long(case.start_pitch_deg, case.speed, case.cone_angle_deg, case.rotary_angle_deg)
            except RigRunStopped:  # a stop is a result here: its frame (kept, with its stop_reason) says when
                pass
        recorded_checks = recorded_runs.for_report(out_dir, tank, fmu_rig.run, rig,
                                                   progress=lambda text: print(f"[rig] {text}", flush=True))
    print("[rig] the cavity's breathing mode at the lower-wall trims (linear theory, in process)", flush=True)
    from . import breathing

    breathing_rows = breathing.tank_cavity_roots()
    pd.DataFrame([dataclasses.asdict(row) | {"paryshev_ratio": row.paryshev_ratio} for row in breathing_rows]).to_csv(
        out_dir / "rig_breathing.csv", index=False)
    table.to_csv(out_dir / "rig_regime_map.csv", index=False)
    pulsation_rows.to_csv(out_dir / "rig_pulsation.csv", index=False)
    persistence_rows.to_csv(out_dir / "rig_persistence.csv", index=False)
    balance_rows.to_csv(out_dir / "rig_mass_balance.csv", index=False)
    long_rows.to_csv(out_dir / "rig_long_runs.csv", index=False)
    diagnostic = rig_pulsation.diagnostic_note(pulsation_rows)
    persistence = rig_pulsation.persistence_note(persistence_rows)
    own_offset = rig_mass_balance.own_offset(rig)
    balance = rig_mass_balance.report_note(balance_rows, own_offset)
    note = assumptions_summary(rig, tank) + " " + cavitation_number_text(frames, tank)
    checks = [regime_check(table, regime, note, frames) for regime in rg.RECORDED_REGIMES]
    checks += [steady_check(table, frames, regime, continued) for regime in STEADY_CHECKS]
    from .tank_data import is_default_file

    chosen_in_domain = is_default_file("rig_assumptions", Path(rig.path).resolve())
    checks += [check for check in (domain_check(table, regime, frames, chosen_in_domain)
                                   for regime in rg.RECORDED_REGIMES) if check is not None]
    checks = [dataclasses.replace(check, note=f"{check.note} {diagnostic}")
              if diagnostic and check.id in LOWER_WALL_CHECK_IDS else check for check in checks]
    checks = [dataclasses.replace(check, note=f"{check.note} {balance}")
              if balance and check.id in LOWER_WALL_CHECK_IDS + UPPER_WALL_CHECK_IDS else check for check in checks]
    persisted_ids = UPPER_WALL_CHECK_IDS if persisted_wall == "upper" else LOWER_WALL_CHECK_IDS
    checks = [dataclasses.replace(check, note=f"{check.note} {persistence}")
              if persistence and check.id in persisted_ids else check for check in checks]
    frequency_checks, spectrum_case = ricochet_frequency_checks(table, frames, tank, assumed_rotary_angle_deg(rig),
                                                                note)
    checks += frequency_checks
    checks.append(breathing.tank_cavity_check(breathing_rows))
    from . import tank_sigma

    print("[rig] the model's cavitation number at the tank's air supply, each tank cavitator (in process)", flush=True)
    sigma_rows = tank_sigma.tank_sigma_rows(tank)
    pd.DataFrame([dataclasses.asdict(row) for row in sigma_rows]).to_csv(out_dir / "tank_sigma.csv", index=False)
    checks += tank_sigma.tank_sigma_checks(sigma_rows, tank)
    from . import tank_surface

    print("[rig] the model's tank cavity against the free surface, each tank cavitator (in process)", flush=True)
    surface_rows = tank_surface.clearance_rows(tank)
    pd.DataFrame([tank_surface.table_row(row) for row in surface_rows]).to_csv(out_dir / "tank_free_surface.csv",
                                                                              index=False)
    checks += tank_surface.clearance_checks(surface_rows, tank)
    long_note = rig_pulsation.long_run_note(long_rows, tank.regime(rg.RICOCHET).frequency.value)
    checks = [dataclasses.replace(check, note=f"{check.note} {long_note}")
              if long_note and is_ricochet_check(check.id) else check for check in checks]
    from . import figures_rig

    figures_rig.write_figures(out_dir, table, frames, spectrum_case, tank, pulsation=pulsation_case,
                              mass_balance=balance_rows, long_ricochets=long_ricochets, long_rows=long_rows,
                              mass_balance_own_offset=own_offset, sigma_rows=sigma_rows,
                              surface_rows=surface_rows, rig=rig)
    return checks + recorded_checks
