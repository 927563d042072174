"""pythonfmu slave: the supercavitating-vehicle model as an FMI 2.0 co-simulation unit.

A thin FMI facade. It declares the interface of :mod:`supercav_fmu.interface` (the single source
of names, units, starts and ranges) and delegates all physics to
:class:`supercav_fmu.simulation.Simulation`, which is packed into the FMU's resources by
:mod:`supercav_fmu.fmu_build`. Units and ranges are written into ``modelDescription.xml`` by the
build step, because pythonfmu 0.7.0 writes none (docs/fmi.md).

Rules that this file keeps (measured on pythonfmu 0.7.0, see ``docs/fmi.md``):

* The script and class names are project-unique (``supercav_vehicle_slave`` /
  ``SupercavVehicle``): pythonfmu resolves the slave by module name, so two FMUs with the same
  script name in one process silently share a class.
* Module-level code runs at build time and twice per load: import-light, no side effects; the
  model itself is imported only in :meth:`SupercavVehicle.exit_initialization_mode`.
* **Never raise** from a setter, ``do_step`` or the state hooks: an exception in the slave leaves
  dangling Python references in the C++ wrapper that corrupt the host interpreter later. Bad input
  is reported by a log message (variable, value, valid range) and an ``fmi2Discard`` from the next
  ``do_step``; the instance then stays stopped until ``fmi2Reset``.
* Outputs are never non-finite with an OK status: a step that would produce a non-finite output is
  discarded and the outputs keep their last finite values. The Boolean output ``model_running`` says
  whether the model steps (false before a successful initialisation, after a failed one, once stopped),
  so a host that runs with logging off (fmpy's default) sees why the other outputs are 0 or frozen.
* The whole model state (including the cavity history) goes through ``Simulation.get_state`` /
  ``set_state`` (JSON-safe), so ``fmi2GetFMUstate`` / ``fmi2SerializeFMUstate`` replay
  bit-identically.
* Output reads are cheap (docs/performance.md, "FMU"): the outputs are converted and checked once
  per ``do_step`` into one value list per FMI type, and ``get_real`` / ``get_integer`` /
  ``get_boolean`` answer a request made only of outputs from those lists (a request of all of a
  type's outputs in value-reference order, as fmpy's recorder makes every step, with a copy of the
  list; another by value reference); any other request (a parameter, an input, a reference of
  another type or an unknown one) takes pythonfmu's general per-variable path, unchanged.
"""

from __future__ import annotations

import copy
import json
import math
import operator

from pythonfmu import Boolean, DefaultExperiment, Fmi2Causality, Fmi2Initial, Fmi2Slave, Fmi2Variability
from pythonfmu import Integer, Real
from pythonfmu.enums import Fmi2Status

from supercav_fmu import interface
from supercav_fmu.fmu_experiment import DEFAULT_COMMUNICATION_STEP, default_stop_time

_FMI_TYPES = {"Real": Real, "Integer": Integer, "Boolean": Boolean}
_PYTHON_TYPES = {"Real": float, "Integer": int, "Boolean": bool}
# what a get of a bad value reference answers (with an error logged; every later step is discarded)
_PLACEHOLDERS = {"Real": math.nan, "Integer": 0, "Boolean": False, "String": ""}
# Output names per FMI type, in interface order: the order of the slave's output value lists.
_OUTPUT_NAMES = {kind: tuple(v.name for v in interface.OUTPUTS if v.type == kind)
                 for kind in ("Real", "Integer", "Boolean")}
# where the slave's own status output sits in the Boolean value list (interface.SLAVE_OUTPUTS)
_RUNNING_INDEX = (_OUTPUT_NAMES["Boolean"].index("model_running") if "model_running" in _OUTPUT_NAMES["Boolean"]
                  else None)
# the Real outputs of a Simulation.outputs() dict as a tuple, in that order
_READ_REALS = (operator.itemgetter(*_OUTPUT_NAMES["Real"]) if len(_OUTPUT_NAMES["Real"]) > 1
               else lambda outputs: tuple(outputs[name] for name in _OUTPUT_NAMES["Real"]))


#: How far a step's currentCommunicationPoint may lie from the end of the last step [s], as
#: TIME_TOLERANCE * max(1, |t|), at most TIME_TOLERANCE_STEPS internal steps: round-off of a host that computes its
#: time points as n * h instead of adding h (2e-10 relative after 1e6 steps); a thousand times below the model's
#: 1 ms internal step.
TIME_TOLERANCE = 1e-9


#: The most internal steps one fmi2DoStep may ask for: a longer step is discarded (this step only) with a message,
#: not run. Reason: a step of 1e9 s held its host for ever (FMU audit, 2026-12-13); 1e6 steps are 1000 s of model
#: time at the default 1 ms step (120 km of the section 5 vehicle's run, about a minute of wall time at the
#: benchmark's speed), far beyond any communication step a co-simulation takes.
MAX_INTERNAL_STEPS_PER_STEP = 1_000_000

#: The largest gap allowed between a step's currentCommunicationPoint and the last step's end, as a fraction of the
#: model's internal step: TIME_TOLERANCE * max(1, |t|) alone grew to 1.7 s at t = 1.7e9 s (FMU audit, 2026-12-13).
TIME_TOLERANCE_STEPS = 0.01

#: How far a communication point may lie from the model's step grid t0 + n h before the FMU warns that its outputs
#: are those of the nearest step, as a fraction of the internal step (round-off of host times, as above).
GRID_TOLERANCE = 1e-6


def printf_safe(message: str) -> str:
    """``message`` with every ``%`` doubled: FMI 2.0 (section 2.1.5) makes a log message a printf format string, and a
    host's logger that formats it (fmpy's default one does) read past its arguments at a ``%s`` in a value or an
    instance name and crashed the host (FMU audit, 2026-12-13)."""
    return message.replace("%", "%%")


def value_problem(variable: interface.Variable, value) -> str | None:
    """Why ``value`` is not acceptable for ``variable`` (:func:`supercav_fmu.interface.value_problem`,
    prefixed with the causality: ``"input cone_angle = 500.0 is outside the valid range [30, 180] deg"``),
    or None when it is."""
    problem = interface.value_problem(variable, value)
    return None if problem is None else f"{variable.causality} {problem}"


def _snapshot_problem(state: dict) -> str | None:
    """Why an FMU state's parameter and input values (a deserialised one may have been edited) cannot be restored,
    or None; the model's own state is checked by ``Simulation.set_state``."""
    for key, variables in (("parameters", interface.PARAMETERS), ("inputs", interface.INPUTS)):
        by_name = {variable.name: variable for variable in variables}
        values = state.get(key)
        if not isinstance(values, dict):
            return f"its {key} are {type(values).__name__}, not a mapping of names to values"
        for name, value in values.items():
            if name not in by_name:
                return f"its {key} name {name!r}, which is not one of the FMU's {key}"
            problem = value_problem(by_name[name], value)
            if problem is not None:
                return problem
    return None


class SupercavVehicle(Fmi2Slave):
    """Supercavitating vehicle with a cone cavitator (Semenenko et al.), FMI 2.0 co-simulation.

    Parameters are read once, at ``fmi2ExitInitializationMode``, where the cone-angle input sizes
    and balances the cavitator (paper sections 5-6). Inputs are held over each communication step;
    the model integrates with its own fixed internal step (parameter ``internal_step``).
    """

    author = "supercav team"
    description = ("Supercavitating underwater vehicle with a cone cavitator: 6-DOF dynamics, "
                   "unsteady ventilated cavity (Semenenko, Moroz, Kochin, Naumova)")
    version = "0.1.0"
    license = "MIT"
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=default_stop_time(),
                                           step_size=DEFAULT_COMMUNICATION_STEP)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._parameters = interface.default_parameters()
        self._inputs = interface.default_inputs()
        # output values, one list per FMI type in the order of _OUTPUT_NAMES (replaced as a whole
        # by _accept_outputs), and the index in its list of each output's value reference
        self._reset_outputs()
        self._output_slots = {kind: {} for kind in _OUTPUT_NAMES}
        self._output_refs = {kind: [] for kind in _OUTPUT_NAMES}   # value references in list order
        self._simulation = None
        self._initial_inputs = None      # inputs at initialisation (they size the cavitator)
        self._built_parameters = None    # parameters the current Simulation was built from
        self._inputs_dirty = True
        self._problems: list[str] = []   # rejected values and bad calls: do_step stops on any (until fmi2Reset)
        self._stop_reason: str | None = None
        self._start_time = 0.0
        self._stop_time = math.inf       # fmi2SetupExperiment's stopTime when defined [s]
        # the host's end of the last step made [s]: where the next fmi2DoStep must start
        self._communication_time = 0.0
        self._off_grid_warned = False    # a communication point off the internal-step grid was logged once
        self._law_warned = False         # a cone_angle across beta_cr from the initial one was logged once
        self._tail_slap_warned = False   # the tail-slap caution (Simulation.tail_slap_step_warning) was logged once
        self._initialization_mode = False  # between fmi2EnterInitializationMode and fmi2ExitInitializationMode
        # (parameters, inputs, Simulation or None) built to answer an output read in Initialization Mode
        self._provisional = None
        for variable in interface.PARAMETERS:
            self._register(variable, self._parameters)
        for variable in interface.INPUTS:
            self._register(variable, self._inputs)
        for variable in interface.OUTPUTS:
            self._register_output(variable)
        mismatch = self._description_mismatch()
        if mismatch is not None:
            self._problems.append(mismatch)
            self._log_error(mismatch)

    def _description_mismatch(self) -> str | None:
        """Why this FMU's ``modelDescription.xml`` does not declare the variables this slave registered
        (name, causality and type, in value-reference order), or None when it does (or cannot be read:
        then nothing is claimed).

        It happens when the host process had already imported another version of ``supercav_fmu``
        than the one packed in this FMU (Python's module cache; docs/fmi.md): the slave then registers
        that version's interface, and the host's value references would address other variables.
        """
        try:
            import os
            import xml.etree.ElementTree as ElementTree

            path = os.path.join(os.path.dirname(os.path.normpath(str(self.resources))), "modelDescription.xml")
            declared = [(element.get("name"), element.get("causality", "local"), child.tag)
                        for element in ElementTree.parse(path).getroot().iter("ScalarVariable")
                        for child in list(element)[:1]]
        except Exception:
            return None
        registered = [(variable.name, variable.causality.name, type(variable).__name__)
                      for variable in self.vars.values()]
        if declared == registered:
            return None
        first = next((i for i, (a, b) in enumerate(zip(declared, registered)) if a != b),
                     min(len(declared), len(registered)))
        shown = lambda items: " ".join(items[first]) if first < len(items) else "none"  # noqa: E731
        return (f"this FMU's modelDescription.xml declares {len(declared)} variables and the supercav_fmu "
                f"interface imported in this process {len(registered)} (first difference at value reference "
                f"{first}: '{shown(declared)}' against '{shown(registered)}'): the host process imported "
                f"another version of supercav_fmu than the one packed in the FMU; rebuild the FMU from that "
                f"version (supercav build-fmu) or run it in a process that has not imported supercav_fmu")

    # ----------------------------------------------------------------------------------------
    # variable declarations
    @staticmethod
    def _variability(variable: interface.Variable):
        if variable.causality == "parameter":
            return Fmi2Variability.fixed
        if variable.type == "Real":
            return Fmi2Variability.continuous
        return Fmi2Variability.discrete

    def _register(self, variable: interface.Variable, store: dict) -> None:
        """Declare a parameter or input with a getter from ``store`` and a checking setter."""
        name = variable.name

        def setter(value, _variable=variable, _store=store):
            self._set_value(_variable, _store, value)
        self.register_variable(_FMI_TYPES[variable.type](
            name, causality=getattr(Fmi2Causality, variable.causality),
            variability=self._variability(variable), description=variable.description,
            getter=lambda _name=name, _store=store: _store[_name], setter=setter))

    def _register_output(self, variable: interface.Variable) -> None:
        """Declare an output (written initial="calculated" by fmu_build: docs/fmi.md), read from its type's value
        list."""
        kind = variable.type
        index = _OUTPUT_NAMES[kind].index(variable.name)
        scalar = _FMI_TYPES[kind](
            variable.name, causality=Fmi2Causality.output, variability=self._variability(variable),
            initial=Fmi2Initial.exact, description=variable.description,
            getter=lambda _kind=kind, _index=index: self._output_values[_kind][_index])
        self.register_variable(scalar)
        self._output_slots[kind][scalar.value_reference] = index
        self._output_refs[kind].append(scalar.value_reference)

    # ----------------------------------------------------------------------------------------
    # reading values (fmi2GetReal / fmi2GetInteger / fmi2GetBoolean)
    def _get_outputs(self, kind: str, vrs):
        """Values of ``vrs`` if all are outputs of type ``kind``, else None. A request of all the
        kind's outputs in value-reference order (what fmpy's recorder asks every step) is a copy of
        the value list; another request is looked up reference by reference."""
        values = self._output_values[kind]
        if vrs == self._output_refs[kind]:
            return values[:]
        slots = self._output_slots[kind]
        try:
            return [values[slots[vr]] for vr in vrs]
        except Exception:  # not all outputs of this kind
            return None

    # setters: pythonfmu raises for a value reference of another type or an unknown one, which its
    # wrapper turns into fmi2Fatal and which can corrupt the host later (docs/fmi.md); here such a
    # call is logged and remembered, and do_step discards from then on (like a rejected value)
    def set_real(self, vrs, values):
        self._set_checked(super().set_real, "Real", vrs, values)

    def set_integer(self, vrs, values):
        self._set_checked(super().set_integer, "Integer", vrs, values)

    def set_boolean(self, vrs, values):
        self._set_checked(super().set_boolean, "Boolean", vrs, values)

    def set_string(self, vrs, values):
        self._set_checked(super().set_string, "String", vrs, values)

    def _set_checked(self, setter, kind, vrs, values) -> None:
        try:
            setter(vrs, values)
        except Exception as error:  # never raise into the FMI wrapper
            problem = (f"fmi2Set{kind} of value references {list(vrs)} failed: "
                       f"{self._references_text(vrs, kind, 'set') or error}")
            self._record_problem(problem)

    def _references_text(self, vrs, kind: str, action: str) -> str:
        """What is wrong with the references of a failed fmi2Get/fmi2Set call, by name ("" if nothing is found):
        unknown references, variables of another type, outputs to be set (the review of 2026-12-13: the messages
        read "'NoneType' object is not callable" and "failed: 9999")."""
        problems = []
        for vr in vrs:
            variable = self.vars.get(int(vr)) if isinstance(vr, (int, float)) else None
            if variable is None:
                problems.append(f"value reference {vr!r} is not a variable of this FMU")
                continue
            declared = type(variable).__name__
            causality = getattr(getattr(variable, "causality", None), "name", "")
            if declared != kind:
                problems.append(f"{variable.name} (value reference {vr}) is a{'n' if declared[0] in 'AEIOU' else ''} "
                                f"{declared}, not a{'n' if kind[0] in 'AEIOU' else ''} {kind}")
            elif action == "set" and causality == "output":
                problems.append(f"{variable.name} (value reference {vr}) is an output and cannot be set")
        return "; ".join(problems)

    # pythonfmu's per-variable path (parameters, inputs, and its errors for a bad reference) is
    # taken only when the request is not made of outputs of the asked type. Its errors (an unknown
    # reference, one of another type) raised into the wrapper: fmi2Fatal, then a segfault of the
    # host a few instances later (measured); here they are logged and remembered, the values are
    # placeholders (_PLACEHOLDERS) and do_step discards from then on, as for a bad set.
    def get_real(self, vrs):
        self._initial_outputs("Real", vrs)
        values = self._get_outputs("Real", vrs)
        return self._get_checked(super().get_real, "Real", vrs) if values is None else values

    def get_integer(self, vrs):
        self._initial_outputs("Integer", vrs)
        values = self._get_outputs("Integer", vrs)
        return self._get_checked(super().get_integer, "Integer", vrs) if values is None else values

    def get_boolean(self, vrs):
        self._initial_outputs("Boolean", vrs)
        self._refresh_status()
        values = self._get_outputs("Boolean", vrs)
        return self._get_checked(super().get_boolean, "Boolean", vrs) if values is None else values

    def get_string(self, vrs):
        return self._get_checked(super().get_string, "String", vrs)

    def _get_checked(self, getter, kind, vrs):
        try:
            return getter(vrs)
        except Exception as error:  # never raise into the FMI wrapper
            problem = (f"fmi2Get{kind} of value references {list(vrs)} failed: "
                       f"{self._references_text(vrs, kind, 'get') or repr(error)}")
            self._record_problem(problem, f"placeholder values returned ({_PLACEHOLDERS[kind]!r}), ")
            return [_PLACEHOLDERS[kind]] * len(vrs)

    def _set_value(self, variable: interface.Variable, store: dict, value) -> None:
        """Setter of a parameter or input: accept a valid value, log and remember a bad one."""
        try:
            if variable.causality == "parameter" and self._simulation is not None:
                # fixed parameters (FMI 2.0): a host may set one again to its value; another value is a
                # bad call like a rejected input (logged; the next step discarded, and with it the instance
                # stopped until fmi2Reset, as do_step stops on any problem), not a silent no-op
                held = store[variable.name]
                if not (isinstance(value, (int, float)) and value == held):
                    problem = (f"parameter {variable.name} = {value!r} cannot change after initialisation "
                               f"(the model was built with {held!r}; set it before fmi2ExitInitializationMode "
                               f"or after fmi2Reset)")
                    self._record_problem(problem, "value rejected, ")
                return
            problem = value_problem(variable, value)
            if problem is not None:
                self._record_problem(problem, "value rejected, ")
                return
            store[variable.name] = _PYTHON_TYPES[variable.type](value)
            if variable.causality == "input":
                self._inputs_dirty = True
        except Exception as error:  # never raise into the FMI wrapper
            self._problems.append(f"setting {variable.name} failed: {error!r}")

    # ----------------------------------------------------------------------------------------
    # logging
    def _record_problem(self, problem: str, action: str = "") -> None:
        """Remember a bad call or value (do_step then stops the instance until fmi2Reset) and log it, with
        ``action`` (what was done instead, e.g. "value rejected, ") before the consequence."""
        self._problems.append(problem)
        self._log_error(f"{problem}; {action}every step is discarded until fmi2Reset")

    def _log_error(self, message: str) -> None:
        self._log(message, Fmi2Status.error)

    def _log(self, message: str, status) -> None:
        """Log ``message`` with the instance name in front (printf-safe); a failing logger is ignored (the slave
        never raises)."""
        try:
            self.log(printf_safe(f"{self.instance_name}: {message}"), status)
        except Exception:
            pass

    def _stop(self, reason: str) -> bool:
        """Stop the instance for good (until fmi2Reset), log why, and discard the step."""
        if self._stop_reason is None:
            self._stop_reason = reason
        return self._discard(self._stop_reason)

    def _discard(self, reason: str) -> bool:
        """Log why this step is discarded and discard it."""
        self._log(f"step discarded: {reason}", Fmi2Status.discard)
        return False

    # ----------------------------------------------------------------------------------------
    # FMI life cycle
    def setup_experiment(self, start_time, stop_time=None, tolerance=None):
        if self._simulation is not None:  # FMI 2.0: only in the instantiated state (fmi2Reset first)
            self._record_problem("fmi2SetupExperiment after initialisation: the experiment is fixed until fmi2Reset")
            return
        try:
            self._start_time = float(start_time or 0.0)
        except Exception:
            self._start_time = math.nan
        if not math.isfinite(self._start_time):  # a model time of nan: no step could be made
            problem = f"fmi2SetupExperiment: startTime = {start_time!r} s is not finite"
            self._record_problem(problem)
            self._start_time = 0.0
        self._stop_time = math.inf
        if stop_time is not None:
            try:
                stop = float(stop_time)
            except Exception:
                stop = math.nan
            if math.isnan(stop) or stop < self._start_time:
                self._record_problem(f"fmi2SetupExperiment: stopTime = {stop_time!r} s is not a time at or after "
                                     f"startTime = {self._start_time!r} s")
            else:
                self._stop_time = stop
        self._communication_time = self._start_time

    def enter_initialization_mode(self):
        if self._simulation is not None:  # FMI 2.0: only from the instantiated state
            self._record_problem("fmi2EnterInitializationMode after initialisation: the model is built once "
                                 "(fmi2Reset first)")
            return
        self._initialization_mode = True

    def _build(self):
        """A Simulation built, sized, balanced and initialised from the current parameters and inputs, with its
        outputs (raises what the model raises)."""
        from supercav_fmu.simulation import Simulation
        simulation = Simulation.from_parameters(dict(self._parameters))
        simulation.set_inputs(dict(self._inputs))
        simulation.initialize()
        return simulation, simulation.outputs()

    def _reset_outputs(self) -> None:
        """Every output at its placeholder 0 (before a model is built, and after its initialisation failed)."""
        self._output_values = {kind: [_PYTHON_TYPES[kind](0)] * len(names) for kind, names in _OUTPUT_NAMES.items()}

    def _initial_outputs(self, kind: str, vrs) -> None:
        """In Initialization Mode, the outputs of the model the current values would build (FMI 2.0: outputs with
        initial="calculated" may be read there, after the parameters and inputs are set; a review of 2026-12-13 found
        them 0). Built once per set of values and adopted by fmi2ExitInitializationMode when nothing changed since; a
        failure leaves the outputs as they are and is logged by that call. Only a read that asks for an output of
        ``kind`` (value references ``vrs``) builds."""
        if not self._initialization_mode or self._simulation is not None or self._problems:
            return
        slots = self._output_slots[kind]
        if not any(vr in slots for vr in vrs):  # a read of parameters or inputs only: nothing to build
            return
        key = (dict(self._parameters), dict(self._inputs))
        if self._provisional is not None and self._provisional[:2] == key:
            return
        try:
            simulation, outputs = self._build()
        except Exception:  # never raise into the FMI wrapper; fmi2ExitInitializationMode says why
            self._provisional = (*key, None)
            return
        self._provisional = (*key, simulation)
        self._accept_outputs(outputs)

    def exit_initialization_mode(self):
        """Build, size, balance and initialise the model from the parameters and inputs."""
        self._initialization_mode = False
        provisional, self._provisional = self._provisional, None
        if self._simulation is not None:  # a second exit: the model is not rebuilt
            self._record_problem("fmi2ExitInitializationMode after initialisation: the model is built once "
                                 "(fmi2Reset first)")
            return
        if self._problems:
            self._stop_reason = "; ".join(self._problems)
            self._reset_outputs()
            return
        try:
            if (provisional is not None and provisional[2] is not None
                    and provisional[:2] == (dict(self._parameters), dict(self._inputs))):
                simulation = provisional[2]  # read in Initialization Mode with these values: the same model
                outputs = simulation.outputs()
            else:
                simulation, outputs = self._build()
        except Exception as error:  # ParameterError, SimulationStop or a bug: never raise
            self._stop_reason = f"initialisation failed: {type(error).__name__}: {error}"
            self._log_error(self._stop_reason)
            # no model: the outputs at their placeholder 0, not a provisional model's read in Initialization Mode
            # with other values (a second audit of 2026-12-13: depth 10, speed 120 after a failed exit)
            self._reset_outputs()
            return
        self._initial_inputs = dict(self._inputs)
        self._built_parameters = dict(self._parameters)
        self._simulation = simulation
        self._inputs_dirty = False
        self._accept_outputs(outputs)
        self._warn_step_stability()

    def terminate(self):
        """fmi2Terminate: no step after it (until fmi2Reset), as FMI 2.0's state machine says."""
        if self._stop_reason is None:
            self._stop_reason = "fmi2DoStep after fmi2Terminate (use fmi2Reset to run again)"

    def do_step(self, current_time, step_size):
        """Advance the model to ``current_time + step_size``; False (fmi2Discard) if it cannot."""
        try:
            if self._stop_reason is not None:
                return self._stop(self._stop_reason)
            if self._problems:
                return self._stop("; ".join(self._problems))
            if self._simulation is None:
                # a call out of order (before fmi2ExitInitializationMode), not a failed model: this step only
                return self._discard("fmi2DoStep before fmi2ExitInitializationMode: the model is not initialised; "
                                     "step not made")
            if not (math.isfinite(current_time) and math.isfinite(step_size) and step_size >= 0.0):
                # the host's arguments, not the model's state: this step only is discarded
                return self._discard(f"fmi2DoStep: currentCommunicationPoint = {current_time!r} s, "
                                     f"communicationStepSize = {step_size!r} s (both must be finite, "
                                     f"the step size in [0, inf) s); step not made")
            internal_step = float(self._parameters["internal_step"])  # fixed once initialised
            if step_size > MAX_INTERNAL_STEPS_PER_STEP * internal_step:
                return self._discard(f"fmi2DoStep: communicationStepSize = {step_size!r} s needs more than "
                                     f"{MAX_INTERNAL_STEPS_PER_STEP} internal steps of {internal_step!r} s (valid range "
                                     f"[0, {MAX_INTERNAL_STEPS_PER_STEP * internal_step:g}] s); step not made, make "
                                     f"shorter steps")
            expected = self._communication_time
            tolerance = min(TIME_TOLERANCE * max(1.0, abs(expected)), TIME_TOLERANCE_STEPS * internal_step)
            # a host may step to a stopTime it found "close" (fmpy: math.isclose, 1e-9 relative): twice that is allowed
            if current_time + step_size > self._stop_time + 2.0 * TIME_TOLERANCE * max(1.0, abs(self._stop_time)):
                return self._discard(f"fmi2DoStep: the step to {current_time + step_size!r} s goes past the stopTime "
                                     f"= {self._stop_time!r} s of fmi2SetupExperiment (FMI 2.0 section 4.2.2); step "
                                     f"not made")
            if abs(current_time - expected) > tolerance:
                # FMI 2.0 section 4.2.2: a step starts where the last one ended (or at a restored FMU
                # state); as in the Modelica Reference-FMUs, another point is refused, this step only
                return self._discard(f"fmi2DoStep: currentCommunicationPoint = {current_time!r} s, but the FMU is "
                                     f"at {expected!r} s (where its last step ended; to go back, restore an FMU "
                                     f"state or call fmi2Reset); step not made")
            if self._inputs_dirty:
                self._simulation.set_inputs(dict(self._inputs))
                self._inputs_dirty = False
                self._warn_law_crossing()
            target = current_time + step_size - self._start_time
            self._simulation.advance_to(target)
            self._warn_off_grid(target, internal_step, current_time + step_size)
            self._warn_tail_slap()
            if not self._accept_outputs(self._simulation.outputs()):
                return self._stop(self._stop_reason or "non-finite output")
            self._communication_time = current_time + step_size
            return True
        except Exception as error:  # SimulationStop (reason), ParameterError, or a bug
            return self._stop(f"{type(error).__name__}: {error}")

    def _warn_off_grid(self, target: float, internal_step: float, host_time: float) -> None:
        """Log once (fmi2Warning) when a communication point is not a whole number of internal steps: the model
        steps on its fixed grid t0 + n h and stops at the nearest point, so its outputs are then up to h / 2 from the
        host's time (the review of 2026-12-13). The tolerance allows the round-off of the host's time ``host_time``
        [s] (4 ulp: at a startTime of 1.7e9 s the model-relative target is only good to 1e-6 s; a second review)."""
        model_time = getattr(self._simulation, "time", None)  # (a test double of the model may not keep one)
        tolerance = max(GRID_TOLERANCE * internal_step, 4.0 * math.ulp(abs(host_time)))
        if self._off_grid_warned or not isinstance(model_time, float) or abs(model_time - target) <= tolerance:
            return
        self._off_grid_warned = True
        self._log(f"communication point {target + self._start_time!r} s is not a whole number of internal steps "
                  f"(internal_step = {internal_step!r} s): the outputs are the model's at the nearest step, "
                  f"{model_time + self._start_time!r} s (up to half a step from the host's time; logged once). Put "
                  f"the communication points on multiples of internal_step for outputs at the host's times",
                  Fmi2Status.warning)

    def _warn_tail_slap(self) -> None:
        """Log once (fmi2Warning) the model's caution that its afterbody tail-slaps at a step too coarse for an
        open-loop amplitude (``Simulation.tail_slap_step_warning``; found 2026-12-14: the section 7 open loop at 40 deg
        gave 38 mm at the default 1 ms against about 285 mm converged, with fmi2OK and no message; 184 mm with the
        stage-aged time loop since, 187 mm with the mid-step p_c of the same day, measured through the FMU). The run
        goes on."""
        if self._tail_slap_warned:
            return
        message = getattr(self._simulation, "tail_slap_step_warning", None)  # (a test double may have none)
        if not isinstance(message, str):
            return
        self._tail_slap_warned = True
        self._log(f"{message}; logged once", Fmi2Status.warning)

    def _warn_step_stability(self) -> None:
        """Log once (fmi2Warning), at fmi2ExitInitializationMode, the model's caution that its internal step is beyond
        the stability boundary of this vehicle's angular-rate damping (``Simulation.step_stability_warning``; found
        2026-12-14: the section 5 vehicle with inertia_y below 247.3 kg m^2 (550.6 and 577 with the time loops before
        that day's third change) chatters on the cavity wall at the default 1 ms with fmi2OK and no message). The run
        goes on."""
        message = getattr(self._simulation, "step_stability_warning", None)  # (a test double may have none)
        if isinstance(message, str):
            self._log(f"{message}; logged once, at initialisation", Fmi2Status.warning)

    def _warn_law_crossing(self) -> None:
        """Log once (fmi2Warning) when the input ``cone_angle`` lies across beta_cr from the cone angle the model was
        initialised with while the depth stabilisation (16)/(17) or the program path is on. The law, and with it the
        sign of every feedback term, is chosen once, at initialisation, from the sign of the lift slope c_y0^delta
        (``supercav_fmu.autopilot.law_for_cone_angle``, paper section 7); across beta_cr that slope changes sign, so
        the kept law feeds back with the wrong sign (measured through the FMU, 2026-12-14: 40 -> 120 deg at 0.2 s,
        law (17) kept, the depth 11.6 m off 3 s later; 120 -> 40 deg: the transom through the cavity wall in 0.3 s),
        and nothing said so. The run goes on (the value is within the input's range)."""
        if self._law_warned or not (self._parameters.get("autopilot") or self._parameters.get("program_path")):
            return
        law = getattr(self._simulation, "law", None)  # (a test double of the model may have none)
        if law not in (16, 17):
            return
        from supercav_fmu.autopilot import law_for_cone_angle
        from supercav_fmu.cavitator import critical_cone_angle
        cone = float(self._inputs["cone_angle"])
        if law_for_cone_angle(math.radians(cone)) == law:
            return
        self._law_warned = True
        initial = (self._initial_inputs or {}).get("cone_angle")
        self._log(f"input cone_angle = {cone!r} deg lies across beta_cr = {math.degrees(critical_cone_angle()):.2f} "
                  f"deg from the cone angle at initialisation ({initial!r} deg): the "
                  f"{'program path' if self._parameters.get('program_path') else 'depth stabilisation'} keeps law "
                  f"({law}) chosen there, whose feedback signs assume the other sign of the cavitator's lift slope "
                  f"(paper section 7), so it now feeds back with the wrong sign; logged once", Fmi2Status.warning)

    def _accept_outputs(self, outputs: dict) -> bool:
        """Copy the model outputs if every one is finite; otherwise keep the last finite ones."""
        reals = [*map(float, _READ_REALS(outputs))]
        if not math.isfinite(sum(reals)):  # a non-finite value, or (rarely) an overflowing sum
            for name, value in zip(_OUTPUT_NAMES["Real"], reals):
                if not math.isfinite(value):
                    self._stop_reason = f"output {name} = {value!r} is not finite"
                    return False
        integers = [int(outputs[name]) for name in _OUTPUT_NAMES["Integer"]]
        booleans = [False if name in interface.SLAVE_OUTPUTS else bool(outputs[name])
                    for name in _OUTPUT_NAMES["Boolean"]]  # model_running: set on each read (_refresh_status)
        self._output_values = {"Real": reals, "Integer": integers, "Boolean": booleans}
        return True

    def _running(self) -> bool:
        """Whether the next step can be made: initialised, not stopped, no rejected value or bad call."""
        return self._simulation is not None and self._stop_reason is None and not self._problems

    def _refresh_status(self) -> None:
        """Write the ``model_running`` output from the instance's status (read when it is read: every way
        of stopping, rejecting or restoring changes the status, so it is not kept up to date by each)."""
        if _RUNNING_INDEX is not None:
            self._output_values["Boolean"][_RUNNING_INDEX] = self._running()

    def _outputs_by_name(self) -> dict:
        """The current output values by interface name, in interface order (for the FMU state)."""
        return {v.name: self._output_values[v.type][_OUTPUT_NAMES[v.type].index(v.name)]
                for v in interface.OUTPUTS}

    def _restore_outputs(self, by_name: dict) -> None:
        """Set the outputs named in ``by_name`` (an FMU state's), keep the others."""
        restored = {}
        for kind, names in _OUTPUT_NAMES.items():
            values = list(self._output_values[kind])
            for index, name in enumerate(names):
                if name in by_name:
                    values[index] = _PYTHON_TYPES[kind](by_name[name])
            restored[kind] = values
        self._output_values = restored

    # ----------------------------------------------------------------------------------------
    # FMU state (fmi2GetFMUstate / fmi2SetFMUstate / serialisation through JSON)
    def _get_fmu_state(self):
        """A JSON-safe snapshot of everything: values, stop status and the model's whole state."""
        try:
            return {
                "parameters": dict(self._parameters),
                "inputs": dict(self._inputs),
                "outputs": self._outputs_by_name(),
                "initial_inputs": None if self._initial_inputs is None else dict(self._initial_inputs),
                "problems": list(self._problems),
                "stop_reason": self._stop_reason,
                "start_time": self._start_time,
                "communication_time": self._communication_time,
                "simulation": None if self._simulation is None else self._simulation.get_state(),
            }
        except Exception as error:
            self._log_error(f"getting the FMU state failed: {error!r}")
            return {"error": repr(error)}

    def _set_fmu_state(self, state):
        """Restore a snapshot of :meth:`_get_fmu_state` (the snapshot itself is left untouched)."""
        try:
            if "error" in state:
                self._stop_reason = f"restored an invalid FMU state: {state['error']}"
                self._log_error(self._stop_reason)
                return
            problem = _snapshot_problem(state)
            if problem is not None:  # checked before anything is restored (FMU audit, 2026-12-13)
                self._stop_reason = f"restored an invalid FMU state: {problem}"
                self._log_error(self._stop_reason)
                return
            # all or nothing: the instance's own values, put back if the model refuses the state (a second audit of
            # 2026-12-13: a refused state left the snapshot's outputs, e.g. distance 24 m at 0.5 s, over the model's)
            kept = (dict(self._parameters), dict(self._inputs), {k: list(v) for k, v in self._output_values.items()},
                    list(self._problems), self._stop_reason, self._start_time, self._communication_time,
                    getattr(self, "_initial_inputs_of_simulation", None), self._initial_inputs, self._simulation,
                    dict(self._built_parameters) if self._built_parameters is not None else None,
                    self._inputs_dirty)
            try:
                self._restore_snapshot(state)
            except Exception:
                (self._parameters, self._inputs, self._output_values, self._problems, self._stop_reason,
                 self._start_time, self._communication_time, self._initial_inputs_of_simulation, self._initial_inputs,
                 self._simulation, self._built_parameters, self._inputs_dirty) = kept
                raise
        except Exception as error:
            self._stop_reason = f"restoring the FMU state failed: {type(error).__name__}: {error}"
            self._log_error(self._stop_reason)

    def _restore_snapshot(self, state):
        """The restore of :meth:`_set_fmu_state` once the snapshot's values are checked; raises when the model
        refuses its state (the caller puts the instance's values back)."""
        self._parameters.update(state["parameters"])
        self._inputs.update(state["inputs"])
        self._restore_outputs(state["outputs"])
        self._problems = list(state["problems"])
        self._stop_reason = state["stop_reason"]
        self._start_time = float(state["start_time"])
        self._communication_time = float(state["communication_time"])
        self._initial_inputs_of_simulation = self._initial_inputs
        self._initial_inputs = None if state["initial_inputs"] is None else dict(state["initial_inputs"])
        if state["simulation"] is None:
            self._simulation = None
        else:
            built_differently = (self._built_parameters != state["parameters"]
                                 or self._initial_inputs_of_simulation != self._initial_inputs)
            if self._simulation is None or built_differently:
                self._simulation = self._rebuild_simulation()
            self._simulation.set_state(copy.deepcopy(state["simulation"]))
        self._inputs_dirty = True

    @staticmethod
    def _fmu_state_from_bytes(state):
        """The snapshot in a serialised FMU state (fmi2DeSerializeFMUstate), or ``{"error": why}`` for
        bytes that are not one (pythonfmu's own raised into the wrapper: fmi2Fatal, then a segfault of
        the host; fmi2SetFMUstate of the error stops the instance with the reason)."""
        try:
            snapshot = json.loads(bytes(state).decode("utf-8"))
            if not isinstance(snapshot, dict):
                raise ValueError(f"a JSON {type(snapshot).__name__}, not an object")
            return snapshot
        except Exception as error:
            return {"error": f"the serialised FMU state cannot be read ({type(error).__name__}: {error})"}

    def _rebuild_simulation(self):
        """A model object to receive a restored state: built from the snapshot's parameters and
        initial inputs (the instance was never initialised, or was built differently)."""
        from supercav_fmu.simulation import Simulation
        simulation = Simulation.from_parameters(dict(self._parameters))
        simulation.set_inputs(dict(self._initial_inputs or self._inputs))
        simulation.initialize()
        self._built_parameters = dict(self._parameters)
        return simulation
