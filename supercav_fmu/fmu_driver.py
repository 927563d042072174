"""Run the vehicle FMU through fmpy: a pandas DataFrame, a CSV file, a plot, progress on long runs.

This is the FMU path of the project (``supercav simulate``); the in-process path is
:class:`supercav_fmu.simulation.Simulation`. Both take the names and units of
:mod:`supercav_fmu.interface` (degrees at the interface).

Process exit: pythonfmu 0.7.0's binary can abort at interpreter exit in any process that
instantiated one of its FMUs (docs/fmi.md). :data:`FMU_LOADED` records that this process did, so
that the console script can leave with ``os._exit`` after flushing (see :mod:`supercav_fmu.cli`).
"""

from __future__ import annotations

import difflib
import math
import sys
import time as _time
from pathlib import Path
from typing import Callable, Mapping

from supercav_fmu import interface
from supercav_fmu.checks import ParameterError, check_range, output_folder_problem
from supercav_fmu.fmu_experiment import DEFAULT_COMMUNICATION_STEP, PAPER_RUN_DISTANCE, STOP_TIME_MARGIN

FMU_LOADED = {"value": False}  # set once this process has instantiated a pythonfmu FMU


# fmpy 0.3.32's native logger proxy (``fmpy.logging.addLoggerProxy``) keeps ONE global pointer to
# the last Python logger it wrapped. ``simulate_fmu(logger=f)`` wraps ``f`` in a ctypes thunk that
# is freed when the call returns, so the next FMU instance that logs through fmpy's default
# callbacks jumps into freed memory (segfault, measured here). The driver therefore instantiates
# the FMU itself with callbacks that live as long as the process and never go through the proxy
# (pythonfmu passes its messages unformatted, so the proxy is not needed).
_LOG_SINK: dict[str, list | None] = {"messages": None}
_CALLBACKS = {"value": None}
#: The log of each live :class:`FmuInstance`, by the ``componentEnvironment`` of its own callbacks (a message of
#: another instance, e.g. ``simulate``'s, goes to ``_LOG_SINK``). One global sink let the newest instance take every
#: instance's messages, and closing one dropped the others' (a review of 2026-12-13: the first instance's discard
#: then read "FMU status 2" without its reason).
_INSTANCE_SINKS: dict[int, list] = {}
#: Every per-instance callbacks struct made, kept for the process's lifetime (the FMU holds a pointer to it).
_INSTANCE_CALLBACKS: list = []


def _persistent_callbacks():
    """fmi2CallbackFunctions whose logger appends to ``_LOG_SINK["messages"]`` (created once)."""
    if _CALLBACKS["value"] is None:
        from fmpy import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)

        def log_message(env, _instance, _status, _category, message):
            sink = _INSTANCE_SINKS.get(env) if env else None
            if sink is None:
                sink = _LOG_SINK["messages"]
            if sink is not None:
                # an FMI message is a printf format (the slave doubles every '%'); this logger takes no arguments,
                # so the only conversion it can hold is '%%'
                text = message.decode("utf-8", errors="replace") if message else ""
                sink.append(text.replace("%%", "%"))

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(log_message)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        _CALLBACKS["value"] = callbacks
    return _CALLBACKS["value"]


def _instance_callbacks(messages: list):
    """(callbacks, key): fmi2CallbackFunctions with the persistent logger whose messages go to ``messages`` (registered
    in ``_INSTANCE_SINKS`` under ``key``, the struct's componentEnvironment, until the caller removes it)."""
    from fmpy.fmi2 import fmi2CallbackFunctions

    shared = _persistent_callbacks()
    callbacks = fmi2CallbackFunctions()
    callbacks.logger, callbacks.allocateMemory, callbacks.freeMemory = (shared.logger, shared.allocateMemory,
                                                                        shared.freeMemory)
    key = len(_INSTANCE_CALLBACKS) + 1
    callbacks.componentEnvironment = key
    _INSTANCE_CALLBACKS.append(callbacks)
    _INSTANCE_SINKS[key] = messages
    return callbacks, key


class Progress:
    """Print ``simulate: 40 % (200 m of 500 m, 1.3 s wall)`` lines on stderr every 10 %.

    Nothing is printed during the first ``quiet_for`` seconds of wall time, so that short runs stay
    silent.
    """

    def __init__(self, total_distance: float, stream=None, quiet_for: float = 1.0):
        self.total_distance = float(total_distance)
        self.stream = stream if stream is not None else sys.stderr
        self.quiet_for = quiet_for
        self.started = _time.perf_counter()
        self.next_fraction = 0.1

    def __call__(self, distance: float) -> None:
        fraction = distance / self.total_distance if self.total_distance > 0 else 1.0
        if fraction < self.next_fraction:
            return
        self.next_fraction = (int(fraction * 10) + 1) / 10.0
        elapsed = _time.perf_counter() - self.started
        if elapsed >= self.quiet_for:
            print(f"simulate: {min(fraction, 1.0) * 100:3.0f} % ({distance:.0f} m of "
                  f"{self.total_distance:.0f} m, {elapsed:.1f} s wall)", file=self.stream, flush=True)


def start_values(parameters: Mapping[str, object] | None = None,
                 inputs: Mapping[str, float] | None = None) -> dict[str, object]:
    """Merge parameter and input values after checking their names against the interface.

    Raises
    ------
    ParameterError
        For a name that is not a parameter or input of :mod:`supercav_fmu.interface`, or a value not of its FMI type
        (:func:`supercav_fmu.interface.type_problem`: fmpy would round 1.9 down to an Integer 1 and take 0.5 as a
        Boolean true, silently; API audit, 2026-12-13). The range is the FMU's to check (a discarded run with the
        reason).
    """
    table = interface.by_name()
    merged: dict[str, object] = {}
    for group, expected in (("parameters", "parameter"), ("inputs", "input")):
        for name, value in dict((parameters if group == "parameters" else inputs) or {}).items():
            variable = table.get(name)
            if variable is None or variable.causality != expected:
                valid = ", ".join(v.name for v in interface.ALL_VARIABLES if v.causality == expected)
                raise ParameterError(f"fmu_driver.start_values: {name!r} is not an FMU {expected}; "
                                     f"valid names: {valid}")
            problem = interface.type_problem(variable, value)
            if problem is not None:
                raise ParameterError(f"fmu_driver.start_values: {problem}")
            merged[name] = value
    return merged


def read_fmu_description(fmu_path: Path | str, where: str):
    """fmpy's model description of the FMU at ``fmu_path``, for the caller ``where``.

    Raises
    ------
    FileNotFoundError
        No file at ``fmu_path``.
    ParameterError
        The file is not an FMU (not a zip archive, or no readable ``modelDescription.xml`` in it).
    """
    import fmpy

    if not Path(fmu_path).is_file():
        raise FileNotFoundError(f"{where}: no FMU at {fmu_path} (build it: supercav build-fmu)")
    try:
        return fmpy.read_model_description(str(fmu_path))
    except Exception as error:  # zipfile.BadZipFile, KeyError (no modelDescription.xml), XML errors
        raise ParameterError(f"{where}: {fmu_path} is not an FMU ({type(error).__name__}: {error}); "
                             f"build one with supercav build-fmu") from None


class FmuInstance:
    """One instance of the vehicle FMU in this process, stepped by the caller through fmpy's ``FMU2Slave``.

    For the loops ``fmpy.simulate_fmu`` cannot close: a controller outside the FMU that reads its outputs and
    sets its inputs every communication step (``examples/external_autopilot.py``), the tank rig's runs
    (:class:`validation.rig.FmuRig`). Names and units are those of :mod:`supercav_fmu.interface` (degrees at the
    interface). The model's log messages (its stop reasons) collect in :attr:`messages` through the driver's
    persistent callbacks (fmpy 0.3.32's logger proxy, above).

    Parameters
    ----------
    fmu_path : path
        ``SupercavVehicle.fmu`` (``supercav build-fmu``).
    instance_name : str
        The FMI instance name.
    where : str
        The caller named in the errors (a wrapper's own name, e.g. ``"rig.FmuRig"``).

    Examples
    --------
    >>> with FmuInstance("build/SupercavVehicle.fmu") as fmu:             # doctest: +SKIP
    ...     fmu.start({"autopilot": False})
    ...     while not fmu.do_step(0.001) and fmu.get(["distance"])[0] < 500.0:
    ...         depth, pitch = fmu.get(["depth", "pitch"])
    ...         fmu.set("delta_z", my_law(depth, pitch))
    """

    def __init__(self, fmu_path: Path | str, instance_name: str = "vehicle", where: str = "fmu_driver.FmuInstance"):
        import fmpy
        from fmpy.fmi2 import FMU2Slave

        self.fmu_path = Path(fmu_path)
        self._where = where
        description = read_fmu_description(self.fmu_path, where)
        self._unzipped = fmpy.extract(str(self.fmu_path))
        self._references = {v.name: v.valueReference for v in description.modelVariables}
        self._types = {v.name: v.type for v in description.modelVariables}
        self._variables = interface.by_name()  # the interface's ranges and causalities, for set's checks
        #: The FMU's log messages since the last :meth:`start` (formatted, '%%' undone).
        self.messages: list[str] = []
        #: Time of the last communication point [s].
        self.time = 0.0
        self._fmu = None  # until instantiated (close() before then only removes the unzipped FMU)
        self._sink_key = None
        self._started = False
        self._initializing = False
        try:
            FMU_LOADED["value"] = True
            fmu = FMU2Slave(guid=description.guid, unzipDirectory=self._unzipped,
                            modelIdentifier=description.coSimulation.modelIdentifier, instanceName=instance_name)
            callbacks, self._sink_key = _instance_callbacks(self.messages)
            fmu.instantiate(callbacks=callbacks, loggingOn=True)
        except BaseException:
            self.close()
            raise
        self._fmu = fmu

    def _open(self):
        """The FMU2Slave; a closed instance is refused (its freed native instance would crash the process)."""
        if self._fmu is None:
            raise RuntimeError(f"{self._where}: the FMU instance is closed (make a new one)")
        return self._fmu

    def _reference(self, name: str) -> int:
        if name not in self._types:
            close = difflib.get_close_matches(name, list(self._types), n=3)
            hint = f" (did you mean {', '.join(close)}?)" if close else ""
            raise ParameterError(f"{self._where}: {name!r} is not a variable of {self.fmu_path.name}{hint}")
        return self._references[name]

    def set(self, name: str, value) -> None:
        """Set one variable by interface name: a parameter only through :meth:`start`'s values (in initialisation
        mode), an input at any time.

        Raises
        ------
        ParameterError
            An unknown name; a value not of the variable's FMI type (:func:`supercav_fmu.interface.type_problem`:
            fmpy would round 1.9 to an Integer 1 and take 0.5 as a Boolean true) or outside its range
            (:func:`supercav_fmu.interface.value_problem`, the FMU's own check); a parameter set during a run (the
            FMU would discard the next step and stay stopped until the next :meth:`start`; a review of 2026-12-13).
        """
        fmu = self._open()
        reference = self._reference(name)
        variable = self._variables.get(name)
        if variable is not None:
            problem = interface.type_problem(variable, value)
            if problem is None and variable.type != "Boolean":
                problem = interface.value_problem(variable, value)  # the FMU would refuse it at the next step
            if problem is not None:
                raise ParameterError(f"{self._where}: {problem}")
            if variable.causality == "parameter" and not self._initializing:
                raise ParameterError(f"{self._where}: {name!r} is a parameter: set it in start()'s values (it cannot "
                                     f"change during a run); inputs may be set at any time")
        kind = self._types[name]
        getattr(fmu, "set" + kind)([reference], [bool(value) if kind == "Boolean" else
                                                       int(value) if kind == "Integer" else float(value)])

    def get(self, names) -> list:
        """The values of ``names`` (interface names; one name as a string gives a list of one), in that order: one
        get call per FMI type."""
        fmu = self._open()
        if isinstance(names, str):
            names = [names]
        references = [self._reference(name) for name in names]
        kinds = [self._types[name] for name in names]
        values = {}
        for kind in set(kinds):
            values[kind] = iter(getattr(fmu, "get" + kind)([r for r, k in zip(references, kinds) if k == kind]))
        return [next(values[kind]) for kind in kinds]

    def start(self, values: Mapping[str, object] | None = None) -> None:
        """(Re)start a run at t = 0: reset a used instance, set ``values`` (parameters and inputs by interface name,
        each checked by :meth:`set`) in initialisation mode, and leave it; the log is cleared. A start the model
        refuses (a value out of range, no balance) is seen at the first :meth:`do_step`, its reason in the log."""
        fmu = self._open()
        self.messages.clear()
        if self._started:
            fmu.reset()
        self._started = True
        self.time = 0.0
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        self._initializing = True
        try:
            for name, value in dict(values or {}).items():
                self.set(name, value)
        finally:
            self._initializing = False
        fmu.exitInitializationMode()

    def do_step(self, step: float, time: float | None = None) -> str:
        """One communication step of ``step`` [s] from ``time`` [s] (default :attr:`time`; a loop of equal steps
        may pass k * step, free of the sum's round-off); returns "" when the FMU took it, :attr:`time` then its
        end, else why it did not (the model's "discarded"/"failed" log message, or the FMI status)."""
        from fmpy.fmi1 import FMICallException

        fmu = self._open()
        start = self.time if time is None else float(time)
        try:
            fmu.doStep(currentCommunicationPoint=start, communicationStepSize=step)
        except FMICallException as error:
            found = [m for m in self.messages if "discarded" in m or "failed" in m]
            return found[-1] if found else f"FMU status {error.status} at t = {start:g} s"
        self.time = start + step
        return ""

    def close(self) -> None:
        """Terminate and free the instance, remove the unzipped FMU; a second call does nothing (a second
        fmi2FreeInstance crashed the process), and the instance is refused from then on."""
        import shutil

        fmu, self._fmu = self._fmu, None
        try:
            if fmu is not None:
                try:
                    fmu.terminate()
                except Exception:  # noqa: BLE001 - a stopped instance may refuse terminate; free it anyway
                    pass
                fmu.freeInstance()
        finally:
            _INSTANCE_SINKS.pop(self._sink_key, None)
            shutil.rmtree(self._unzipped, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _input_signals(input_table):
    """fmpy input signals (structured array with a ``time`` column) from a DataFrame, or None."""
    if input_table is None:
        return None
    import numpy as np
    names = [c for c in input_table.columns if c != "time"]
    table = interface.by_name()
    for name in names:
        if name not in table or table[name].causality != "input":
            raise ParameterError(f"fmu_driver.simulate: input_table column {name!r} is not an FMU input")
    dtype = [("time", np.float64)] + [(name, np.float64) for name in names]
    rows = list(zip(input_table["time"].to_numpy(float), *(input_table[n].to_numpy(float) for n in names)))
    return np.array(rows, dtype=dtype)


def simulate(fmu_path: Path | str, parameters: Mapping[str, object] | None = None,
             inputs: Mapping[str, float] | None = None, stop_distance: float | None = PAPER_RUN_DISTANCE,
             stop_time: float | None = None, communication_step: float = DEFAULT_COMMUNICATION_STEP,
             input_table=None, progress: bool | Callable[[float], None] = False):
    """Run the FMU through ``fmpy.simulate_fmu`` and return the outputs as a DataFrame.

    Parameters
    ----------
    fmu_path : path
        ``SupercavVehicle.fmu`` (build it with ``supercav build-fmu``).
    parameters, inputs : mapping, optional
        Values by interface name, in interface units (deg where the table says deg); the rest keep
        their defaults (the paper's section 5 / Fig. 9 b case).
    stop_distance : float or None
        End the run once ``distance`` reaches this [m]; default the paper's 500 m. None: run to
        ``stop_time``.
    stop_time : float, optional
        End time [s]; default ``3 * stop_distance / initial_speed`` as a bound when the run ends
        by distance.
    communication_step : float
        fmpy ``output_interval`` = the communication step [s] (docs/fmi.md).
    input_table : pandas.DataFrame, optional
        Time-varying inputs: a ``time`` column [s] and input columns; fmpy interpolates them.
    progress : bool or callable
        True: print progress lines on stderr for long runs; a callable receives the distance [m].

    Returns
    -------
    pandas.DataFrame
        Columns ``time`` (strictly increasing: of fmpy's two rows at a discarded step's time the later is
        kept) and every output, by interface name, in interface units (``df.attrs["units"]``). ``df.attrs["messages"]`` holds the FMU's log messages and
        ``df.attrs["stop_reason"]`` the reason when the FMU stopped the run (fmi2Discard), else None.

    Raises
    ------
    ParameterError
        For an unknown name; a ``communication_step``, ``stop_distance`` or ``stop_time`` that is not
        finite and positive.
    """
    import shutil

    import fmpy
    import pandas as pd
    from fmpy.fmi2 import FMU2Slave

    values = start_values(parameters, inputs)
    where = "fmu_driver.simulate"
    # finite and positive: an infinite or nan end (stop_time, or stop_distance through it) made fmpy loop for ever
    for name, value, unit in (("communication_step", communication_step, "s"), ("stop_distance", stop_distance, "m"),
                              ("stop_time", stop_time, "s")):
        if value is not None:
            check_range(name, value, 0.0, math.inf, where, unit, low_inclusive=False, high_inclusive=False)
    speed_variable = interface.by_name()["initial_speed"]
    speed = values.get("initial_speed", speed_variable.start)
    if interface.value_problem(speed_variable, speed) is not None:  # the FMU refuses it at the first step
        speed = speed_variable.start
    speed = float(speed)
    if stop_time is None:
        distance = PAPER_RUN_DISTANCE if stop_distance is None else stop_distance
        stop_time = STOP_TIME_MARGIN * distance / speed if stop_distance is not None else distance / speed
    if communication_step > stop_time:
        # the distance is checked at communication points only: one step of 1e9 s ran a 10 m run to 30 m
        raise ParameterError(f"{where}: communication_step = {communication_step!r} s is longer than the run "
                             f"(valid range (0, {stop_time:g}] s: the stop time, or {STOP_TIME_MARGIN:g} x the stop "
                             f"distance at the initial speed)")

    messages: list[str] = []
    report = progress if callable(progress) else (Progress(stop_distance or 0.0) if progress else None)
    distance_column = {"index": None}

    def step_finished(_time_now, recorder):
        if stop_distance is None and report is None:
            return True
        if distance_column["index"] is None:
            distance_column["index"] = [c[0] for c in recorder.cols].index("distance")
        distance = float(recorder.rows[-1][distance_column["index"]])
        if report is not None:
            report(distance)
        return stop_distance is None or distance < stop_distance

    model_description = read_fmu_description(fmu_path, "fmu_driver.simulate")
    unzipped = fmpy.extract(str(fmu_path))
    FMU_LOADED["value"] = True
    fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipped,
                    modelIdentifier=model_description.coSimulation.modelIdentifier, instanceName="vehicle")
    _LOG_SINK["messages"] = messages
    try:
        fmu.instantiate(callbacks=_persistent_callbacks(), loggingOn=True)
        result = fmpy.simulate_fmu(unzipped, model_description=model_description, fmu_instance=fmu,
                                   start_time=0.0, stop_time=stop_time, output_interval=communication_step,
                                   start_values=values, input=_input_signals(input_table),
                                   output=[v.name for v in interface.OUTPUTS], step_finished=step_finished)
    finally:
        _LOG_SINK["messages"] = None
        try:
            fmu.freeInstance()
        finally:
            shutil.rmtree(unzipped, ignore_errors=True)
    frame = pd.DataFrame({name: result[name] for name in result.dtype.names})
    # fmpy records the time of a discarded step twice (the last good row, then the same values at the same
    # time); a repeated time stamp breaks interpolation of the run (new-user review, 2026-12-12): keep the later
    # row, whose model_running says the run stopped there
    frame = frame[frame["time"].diff(-1).ne(0.0)].reset_index(drop=True)
    frame.attrs["units"] = {"time": "s", **{v.name: v.unit for v in interface.OUTPUTS}}
    frame.attrs["messages"] = messages
    discards = [m for m in messages if "step discarded" in m]
    frame.attrs["stop_reason"] = discards[-1] if discards else None
    frame.attrs["stop"] = {"distance": stop_distance, "time": stop_time}
    return frame


# ------------------------------------------------------------------------------------------------
# files
def write_csv(frame, path: Path | str) -> Path:
    """Write the run as CSV with ``name [unit]`` headers; returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    units = frame.attrs.get("units", {})
    headers = [f"{c} [{units[c]}]" if units.get(c) else c for c in frame.columns]
    frame.to_csv(path, index=False, header=headers, float_format="%.17g")
    return path


def end_of_run(frame) -> dict:
    """How the run ended, as data: ``how`` is ``"model"`` (the FMU discarded a step: surface, cavity
    collapse, a refused value, a failed initialisation), ``"stop_distance"``, ``"stop_time"`` or
    ``"end"``; ``reason`` the model's message (None unless ``how == "model"``); ``time`` [s] and
    ``distance`` [m] of the last row."""
    end = {"time": float(frame["time"].iloc[-1]), "distance": float(frame["distance"].iloc[-1])}
    reason = frame.attrs.get("stop_reason")
    stop = frame.attrs.get("stop") or {}
    if reason:
        how = "model"
    elif stop.get("distance") is not None and end["distance"] >= stop["distance"]:
        how = "stop_distance"
    elif stop.get("time") is not None:
        how = "stop_time"
    else:
        how = "end"
    return {"how": how, "reason": reason or None, **end}


def planing_domain(frame) -> dict | None:
    """Where the run left the transom planing law's domain, as data (FMU outputs ``forebody_wetted``,
    ``body_wetted_fraction``; docs/physics-planing-fins.md section 1a): the share of the rows with the nose
    frustum wetted [1], the time [s] and distance [m] of the first such row (None when there is none) and the
    largest wetted share of the body [1]; None for a frame without those columns, for a run that never stepped (one
    row or none: the t = 0 row of a refused start holds placeholders) and when no row has a finite
    ``body_wetted_fraction``."""
    import numpy as np

    columns = ("time", "distance", "forebody_wetted", "body_wetted_fraction")
    if len(frame) < 2 or any(column not in frame.columns for column in columns):
        return None
    rows = frame[np.isfinite(frame["body_wetted_fraction"].to_numpy(dtype=float))]
    if len(rows) == 0:
        return None
    wetted = rows["forebody_wetted"].to_numpy(dtype=bool)
    first = None
    if wetted.any():
        row = rows.iloc[int(wetted.argmax())]
        first = {"time": float(row["time"]), "distance": float(row["distance"])}
    return {"forebody_wetted_share": float(wetted.mean()), "first_forebody_wetting": first,
            "max_body_wetted_fraction": float(rows["body_wetted_fraction"].max())}


def write_run_metadata(frame, path: Path | str, parameters: Mapping | None = None,
                       inputs: Mapping | None = None, fmu_path: Path | str | None = None) -> Path:
    """Write what the CSV cannot hold beside it, as JSON: how and why the run ended
    (:func:`end_of_run`, with :func:`stop_text`'s sentence), the stop requested, the planing law's domain along
    the run (:func:`planing_domain`), the values set (interface
    names and units), the column units and the FMU's log messages; returns the path.

    A run the model stopped (e.g. at the surface, paper section 8) and one that reached its stop distance
    give CSVs of the same shape: this file is where a script reads which it was."""
    import json

    from supercav_fmu import __version__

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    table = interface.by_name()
    values = {**dict(parameters or {}), **dict(inputs or {})}
    metadata = {
        "supercav_version": __version__,
        "fmu": None if fmu_path is None else str(fmu_path),
        "ended": {**end_of_run(frame), "text": stop_text(frame)},
        "stop_requested": frame.attrs.get("stop") or {},
        "planing_domain": planing_domain(frame),
        "values_set": {name: {"value": value, "unit": table[name].unit or None, "causality": table[name].causality}
                       for name, value in values.items()},
        "units": frame.attrs.get("units", {}),
        "fmu_messages": list(frame.attrs.get("messages", [])),
    }
    path.write_text(json.dumps(metadata, indent=2, allow_nan=False) + "\n")
    return path


def stop_text(frame) -> str:
    """Why and where the run ended, for the plot's title: the model's stop reason (``frame.attrs``), else the
    requested stop distance or time (``frame.attrs["stop"]``, set by :func:`simulate`)."""
    ended = end_of_run(frame)
    end = f"t = {ended['time']:.4g} s, distance = {ended['distance']:.4g} m"
    stop = frame.attrs.get("stop") or {}
    if ended["how"] == "model":
        return f"ended early by the model at {end}: {ended['reason']}"
    if ended["how"] == "stop_distance":
        return f"ended at the stop distance {stop['distance']:g} m ({end})"
    if ended["how"] == "stop_time":
        return f"ended at the stop time {stop['time']:g} s ({end})"
    return f"ended at {end}"


def domain_text(frame) -> str:
    """The plot title's sentence on the planing law's domain (:func:`planing_domain`): "" while the nose frustum
    stays dry (or without the outputs)."""
    domain = planing_domain(frame)
    first = None if domain is None else domain["first_forebody_wetting"]
    if first is None:
        return ""
    return (f"nose frustum wetted from t = {first['time']:.4g} s, {domain['forebody_wetted_share']:.0%} of the rows: "
            f"outside the planing law's domain")


def draw_run(frame, title: str = "SupercavVehicle FMU run (fmpy)"):
    """Figure of a run against distance: depth, pitch and rotary angle with their balanced values, cavity
    length, cavity pressure with the cavitation number, planing force; the title adds :func:`stop_text`.
    Artists carry gids (``depth``, ``pitch``, ``pitch_balanced``, ``delta_z_applied``, ``delta_z_balanced``,
    ``cavity_length``, ``cavity_pressure``, ``cavitation_number``, ``planing_force``) for the tests."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import ScalarFormatter

    figure, axes = plt.subplots(5, 1, figsize=(8, 11), sharex=True)
    x = frame["distance"]
    axes[0].plot(x, frame["depth"], gid="depth")
    axes[0].invert_yaxis()
    axes[0].set_ylabel("depth [m]")
    for column, label, color in (("pitch", "pitch psi", "C0"), ("delta_z_applied", "rotary angle delta_z applied",
                                                                "C1")):
        axes[1].plot(x, frame[column], color=color, gid=column, label=label)
    for column, label, color in (("pitch_balanced", "psi* (balanced)", "C0"),
                                 ("delta_z_balanced", "delta_z* (balanced)", "C1")):
        if column in frame:
            axes[1].plot(x, frame[column], color=color, ls="--", lw=0.9, gid=column, label=label)
    axes[1].set_ylabel("angle [deg]")
    axes[1].legend(loc="best", fontsize=8)
    axes[2].plot(x, frame["cavity_length"], gid="cavity_length")
    axes[2].set_ylabel("cavity length [m]")
    axes[3].plot(x, frame["cavity_pressure"] / 1000.0, color="C0", gid="cavity_pressure")
    axes[3].set_ylabel("cavity pressure [kPa]", color="C0")
    if "cavitation_number" in frame:
        sigma = axes[3].twinx()
        sigma.plot(x, frame["cavitation_number"], color="C2", ls="--", gid="cavitation_number")
        sigma.set_ylabel("cavitation number sigma [1]", color="C2")
        sigma.yaxis.set_major_formatter(ScalarFormatter(useOffset=False))
    axes[4].plot(x, frame["planing_force"] / 1000.0, gid="planing_force")
    axes[4].set_ylabel("planing force [kN]")
    axes[4].set_xlabel("distance [m]")
    for axis in axes:
        axis.grid(True, alpha=0.3)
        axis.yaxis.set_major_formatter(ScalarFormatter(useOffset=False))  # the values, not "+1e1" and deviations
    domain = domain_text(frame)
    text = f"{title}\n{stop_text(frame)}" + (f"\n{domain}" if domain else "")
    figure.suptitle(wrap_title(text, figure.get_figwidth(), 10), fontsize=10)
    figure.tight_layout()
    return figure


def wrap_title(text: str, width_inches: float, fontsize: float) -> str:
    """``text`` with each line wrapped to the figure's width (about 0.55 em a character; a review of 2026-12-13 found
    the stop reason's line cut off on both sides of ``run.png``)."""
    import textwrap

    columns = max(20, int(width_inches * 72.0 / (0.55 * fontsize)))
    return "\n".join(textwrap.fill(line, columns) for line in text.split("\n"))


def plot_run(frame, path: Path | str, title: str = "SupercavVehicle FMU run (fmpy)") -> Path:
    """Save :func:`draw_run` of the run into a PNG file; returns the path."""
    import matplotlib.pyplot as plt

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    figure = draw_run(frame, title)
    try:
        figure.savefig(path, dpi=120)
    finally:
        plt.close(figure)
    return path


def run_title(assignments: Mapping[str, object]) -> str:
    """Title of ``supercav simulate``'s plot: the cone angle and whether law (16)/(17) runs (the interface's
    defaults where not set)."""
    table = interface.by_name()
    cone = float(assignments.get("cone_angle", table["cone_angle"].start))
    autopilot = bool(assignments.get("autopilot", table["autopilot"].start))
    if autopilot:
        from supercav_fmu.autopilot import law_for_cone_angle
        control = f"autopilot on, law ({law_for_cone_angle(math.radians(cone))})"
    else:
        control = "autopilot off, delta_z as set"
    return f"SupercavVehicle FMU run (fmpy): beta_n = {cone:g} deg, {control}"


# ------------------------------------------------------------------------------------------------
# command line (`supercav simulate`)
def _settable_like(name: str) -> list[str]:
    """Parameters and inputs whose name contains ``name`` or is close to it (for a hint), by name."""
    settable = [v.name for v in interface.ALL_VARIABLES if v.causality != "output"]
    close = set(difflib.get_close_matches(name, settable, n=3, cutoff=0.7))
    return [candidate for candidate in settable if name.lower() in candidate.lower() or candidate in close]


def parse_assignment(text: str) -> tuple[str, object]:
    """``NAME=VALUE`` -> (name, value typed by the interface: bool, int or float).

    The messages start with ``--set``: ``run_cli`` puts ``supercav simulate:`` in front.

    Raises
    ------
    ParameterError
        For a malformed assignment, an unknown name or an output (with the parameters and inputs named
        like it) or a value of the wrong type.
    """
    if "=" not in text:
        raise ParameterError(f"--set {text!r} is not NAME=VALUE")
    name, raw = (part.strip() for part in text.split("=", 1))
    variable = interface.by_name().get(name)
    if variable is None or variable.causality == "output":
        what = (f"is an FMU output ({variable.description} [{variable.unit}]), which a run computes; only a "
                f"parameter or an input can be set" if variable is not None
                else "is not an FMU parameter or input")
        like = _settable_like(name)
        hint = f"; parameters and inputs named like it: {', '.join(like)}" if like else ""
        raise ParameterError(f"--set {text}: {name!r} {what}{hint} (all of them: docs/fmu-interface.md)")
    try:
        if variable.type == "Boolean":
            lowered = raw.lower()
            if lowered not in ("true", "false", "1", "0"):
                raise ValueError(raw)
            return name, lowered in ("true", "1")
        if variable.type == "Integer":
            return name, int(raw)
        return name, float(raw)
    except ValueError:
        raise ParameterError(f"--set {text}: {raw!r} is not a valid {variable.type} for {name}") from None


def add_cli_arguments(parser) -> None:
    """Arguments of ``supercav simulate``."""
    parser.add_argument("--fmu", type=Path, default=None,
                        help="SupercavVehicle.fmu to run (default: build one into OUT)")
    parser.add_argument("--out", type=Path, default=Path("supercav_run"),
                        help="folder for run.csv, run.json and run.png (default ./supercav_run)")
    parser.add_argument("--cone-angle", type=float, default=None, help="cone angle beta_n [deg]")
    parser.add_argument("--stop-distance", type=float, default=PAPER_RUN_DISTANCE,
                        help="stop at this horizontal distance [m] (default 500, the paper's run)")
    parser.add_argument("--stop-time", type=float, default=None, help="stop at this time [s]")
    parser.add_argument("--step", type=float, default=DEFAULT_COMMUNICATION_STEP,
                        help="communication step [s] (default 0.01)")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help="set a parameter or input by its FMU name (repeatable)")
    parser.add_argument("--no-plot", action="store_true", help="do not write the PNG plot")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")


#: What the slave's stop reason says when ``fmi2ExitInitializationMode`` could not set up the run
#: (``fmu_src/supercav_vehicle_slave.py``).
INITIALISATION_FAILED = "initialisation failed:"


def run_cli(args) -> int:
    """``supercav simulate``: run the FMU, write ``OUT/run.csv``, ``OUT/run.json`` (how it ended) and ``OUT/run.png``.

    Exit status: 0 when the run was made (also when the model ended it early, e.g. at the surface); 1 when
    the FMU could not initialise it (e.g. no balance near beta_cr; the one-row CSV is still written); 2 for
    an invalid argument."""
    try:
        problem = output_folder_problem("--out", args.out, "run.csv, run.json, run.png")
        if problem is not None:  # before the build: it was its traceback
            raise ParameterError(problem)
        assignments = dict(parse_assignment(text) for text in args.set)
        if args.cone_angle is not None:
            if "cone_angle" in assignments and assignments["cone_angle"] != args.cone_angle:
                raise ParameterError(f"--cone-angle {args.cone_angle:g} and --set cone_angle="
                                     f"{assignments['cone_angle']:g} disagree; give the cone angle once")
            assignments["cone_angle"] = args.cone_angle
        table = interface.by_name()
        for name, value in assignments.items():  # before the FMU is built or run: exit 2, not a discarded run
            problem = interface.value_problem(table[name], value)
            if problem is not None:
                raise ParameterError(f"{table[name].causality} {problem}")
        parameters = {k: v for k, v in assignments.items() if table[k].causality == "parameter"}
        inputs = {k: v for k, v in assignments.items() if table[k].causality == "input"}
        fmu_path = args.fmu
        if fmu_path is None:
            from supercav_fmu.fmu_build import build_fmu_in_subprocess
            fmu_path = build_fmu_in_subprocess(args.out)
        stop_distance = None if args.stop_time is not None and args.stop_distance == PAPER_RUN_DISTANCE \
            else args.stop_distance
        frame = simulate(fmu_path, parameters, inputs, stop_distance=stop_distance,
                         stop_time=args.stop_time, communication_step=args.step,
                         progress=not args.quiet)
    except (ParameterError, FileNotFoundError) as error:
        print(f"supercav simulate: {error}", file=sys.stderr)
        return 2
    csv_path = write_csv(frame, Path(args.out) / "run.csv")
    print(f"wrote {csv_path} ({len(frame)} rows, t = {frame['time'].iloc[-1]:.4g} s, "
          f"distance = {frame['distance'].iloc[-1]:.4g} m)")
    print(f"wrote {write_run_metadata(frame, Path(args.out) / 'run.json', parameters, inputs, fmu_path)} "
          f"(how the run ended, the values set, the FMU's messages)")
    if not args.no_plot:
        print(f"wrote {plot_run(frame, Path(args.out) / 'run.png', run_title(assignments))}")
    reason = frame.attrs["stop_reason"]
    if reason and INITIALISATION_FAILED in reason:
        # No run was made (e.g. no balance near beta_cr, paper section 6): a failure of the command.
        print(f"supercav simulate: the FMU could not initialise the run: {reason}", file=sys.stderr)
        return 1
    if reason:
        # A physical end (e.g. the vehicle broke the surface, paper section 8) is a result, not a
        # failure of the command: report it, exit 0.
        print(f"the FMU ended the run early: {reason}", file=sys.stderr)
    return 0
