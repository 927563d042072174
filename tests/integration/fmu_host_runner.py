"""Run SupercavVehicle.fmu in one FMI host, in this (child) process, and print the trajectory.

Usage: ``python fmu_host_runner.py HOST SPEC_JSON`` with HOST one of ``fmpy``, ``libcosim``,
``ecos`` and SPEC_JSON a file ``{"fmu", "parameters", "inputs", "step", "n_steps", "outputs",
"types"}`` (``types``: FMI type of every name used).
Prints one line ``RESULT{"time": [...], "outputs": {name: [...]}, "status": ...}`` (JSON floats
round-trip exactly) and leaves with ``os._exit(0)``: pythonfmu 0.7.0's binary may abort at
interpreter exit (docs/fmi.md), and the tests run every host in a child process for that reason.
"""

from __future__ import annotations

import json
import os
import sys


def _types(spec):
    """FMI types by name, from the spec: this process must not import supercav_fmu itself, so that
    the FMU runs the package packed in its resources (docs/fmi.md, pitfall 6)."""
    return spec["types"]


def run_fmpy(spec):
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(spec["fmu"])
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(spec["fmu"]),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="vehicle")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    values = {**spec["parameters"], **spec["inputs"]}
    types = _types(spec)
    for name, value in values.items():
        getattr(fmu, "set" + types[name])([vr[name]], [value])
    fmu.exitInitializationMode()
    times, rows = [], []
    step = spec["step"]
    for k in range(spec["n_steps"]):
        fmu.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)
        times.append((k + 1) * step)
        rows.append([getattr(fmu, "get" + types[n])([vr[n]])[0] for n in spec["outputs"]])
    return times, rows


def run_libcosim(spec):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    from fmpy import read_model_description
    md = read_model_description(spec["fmu"])
    vr = {v.name: v.valueReference for v in md.modelVariables}
    step_ns = int(round(spec["step"] * 1e9))
    execution = CosimExecution.from_step_size(step_size=step_ns)
    slave = execution.add_local_slave(CosimLocalSlave(fmu_path=spec["fmu"], instance_name="vehicle"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    values = {**spec["parameters"], **spec["inputs"]}
    types = _types(spec)
    setters = {"Real": execution.real_initial_value, "Integer": execution.integer_initial_value,
               "Boolean": execution.boolean_initial_value}
    for name, value in values.items():
        setters[types[name]](slave, vr[name], value)
    getters = {"Real": observer.last_real_values, "Integer": observer.last_integer_values,
               "Boolean": observer.last_boolean_values}
    times, rows = [], []
    for k in range(spec["n_steps"]):
        if not execution.step():
            break
        times.append(execution.status().current_time * 1e-9)
        rows.append([getters[types[n]](slave, [vr[n]])[0] for n in spec["outputs"]])
    return times, rows


def run_ecos(spec):
    from ecospy import EcosSimulation, EcosSimulationStructure
    structure = EcosSimulationStructure()
    structure.add_model("vehicle", spec["fmu"])
    values = {**spec["parameters"], **spec["inputs"]}
    types = _types(spec)
    typed = {}
    for name, value in values.items():
        cast = {"Real": float, "Integer": int, "Boolean": bool}[types[name]]
        typed[f"vehicle::{name}"] = cast(value)
    if typed:
        structure.add_parameter_set("initial", typed)
    simulation = EcosSimulation(structure=structure, step_size=spec["step"])
    if not simulation.init(parameter_set="initial" if typed else None):
        raise RuntimeError("ecos: initialisation failed")
    getters = {"Real": simulation.get_real, "Integer": simulation.get_integer, "Boolean": simulation.get_bool}
    times, rows = [], []
    for _ in range(spec["n_steps"]):
        times.append(simulation.step())
        rows.append([getters[types[n]](f"vehicle::{n}") for n in spec["outputs"]])
    simulation.terminate()
    return times, rows


HOSTS = {"fmpy": run_fmpy, "libcosim": run_libcosim, "ecos": run_ecos}


def main(host: str, spec_path: str) -> None:
    with open(spec_path) as handle:
        spec = json.load(handle)
    times, rows = HOSTS[host](spec)
    outputs = {name: [row[i] for row in rows] for i, name in enumerate(spec["outputs"])}
    print("RESULT" + json.dumps({"time": times, "outputs": outputs}), flush=True)


if __name__ == "__main__":
    try:
        main(sys.argv[1], sys.argv[2])
        code = 0
    except BaseException:  # report, then leave without running the exit destructors
        import traceback
        traceback.print_exc()
        code = 1
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
