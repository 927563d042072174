"""Fixtures of the FMU integration tests.

* The FMU is built once per session, in a temporary folder, by a child process
  (``supercav_fmu.fmu_build.build_fmu_in_subprocess``): pythonfmu imports the slave script by its
  module name in the building process, which must not be this one (docs/fmi.md, pitfall 1).
* Every test of this folder runs with a working folder outside the source tree (pitfall 6: a
  module that was not packed would still import from the source tree's working folder).
* ``run_host`` runs the FMU in fmpy, libcosim or Ecos in a child process (``fmu_host_runner.py``)
  that does not import ``supercav_fmu`` itself, so the child runs the package packed in the FMU.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from supercav_fmu import interface

HERE = Path(__file__).resolve().parent
RUNNER = HERE / "fmu_host_runner.py"
REAL_OUTPUTS = [v.name for v in interface.OUTPUTS if v.type == "Real"]
ALL_OUTPUTS = [v.name for v in interface.OUTPUTS]


@pytest.fixture(scope="session")
def fmu_workdir(tmp_path_factory):
    """A working folder outside the source tree, for the whole FMU session."""
    return tmp_path_factory.mktemp("fmu_work")


@pytest.fixture(autouse=True)
def _outside_source_tree(fmu_workdir, monkeypatch):
    monkeypatch.chdir(fmu_workdir)


@pytest.fixture(scope="session")
def fmu_path(tmp_path_factory):
    """SupercavVehicle.fmu, built once per session in a temporary folder."""
    from supercav_fmu.fmu_build import build_fmu_in_subprocess
    return build_fmu_in_subprocess(tmp_path_factory.mktemp("fmu_build"))


def run_host(host: str, fmu_path: Path, parameters: dict, inputs: dict, step: float, n_steps: int,
             workdir: Path, outputs: list[str] = ALL_OUTPUTS, timeout: float = 240.0) -> dict:
    """Run the FMU in ``host`` (fmpy, libcosim, ecos) in a child process; the trajectory as a dict.

    libcosim's worker threads fight the GIL on this 2-core machine (50-190 us a step, docs/fmi.md):
    the child is pinned to one core with ``taskset -c 0`` when taskset exists.
    """
    table = interface.by_name()
    spec = {"fmu": str(fmu_path), "parameters": parameters, "inputs": inputs, "step": step,
            "n_steps": n_steps, "outputs": outputs,
            "types": {name: table[name].type for name in [*parameters, *inputs, *outputs]}}
    spec_path = workdir / f"spec_{host}.json"
    spec_path.write_text(json.dumps(spec))
    command = [sys.executable, str(RUNNER), host, str(spec_path)]
    if host == "libcosim" and shutil.which("taskset"):
        command = ["taskset", "-c", "0", *command]
    done = subprocess.run(command, cwd=workdir, capture_output=True, text=True, timeout=timeout)
    lines = [line for line in done.stdout.splitlines() if line.startswith("RESULT")]
    assert done.returncode == 0 and lines, (
        f"{host} run failed (exit {done.returncode}):\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    return json.loads(lines[-1][len("RESULT"):])


def run_in_process(parameters: dict, inputs: dict, step: float, n_steps: int,
                   outputs: list[str] = ALL_OUTPUTS) -> dict:
    """The same run with :class:`supercav_fmu.simulation.Simulation` in this process (the reference)."""
    from supercav_fmu.simulation import Simulation
    params = {**interface.default_parameters(), **parameters}
    all_inputs = {**interface.default_inputs(), **inputs}
    simulation = Simulation.from_parameters(params)
    simulation.set_inputs(all_inputs)
    simulation.initialize()
    times, columns = [], {name: [] for name in outputs}
    for k in range(n_steps):
        simulation.advance_to((k + 1) * step)
        # the FMU's own status output (interface.SLAVE_OUTPUTS) is true at every step the model made
        values = {**simulation.outputs(), "model_running": True}
        times.append((k + 1) * step)
        for name in outputs:
            columns[name].append(values[name])
    return {"time": times, "outputs": columns}


def assert_trajectories_match(result: dict, reference: dict, tolerance: float = 1e-9, label: str = "") -> None:
    """Every output at every communication point within ``tolerance * (1 + |reference|)``.

    On failure, prints a table of every output that differs (name, worst step, values, difference).
    """
    failures = []
    for name, expected in reference["outputs"].items():
        got = result["outputs"][name]
        assert len(got) == len(expected), f"{label}{name}: {len(got)} samples, reference {len(expected)}"
        worst = max(range(len(expected)), key=lambda i: abs(float(got[i]) - float(expected[i])))
        difference = abs(float(got[worst]) - float(expected[worst]))
        if difference > tolerance * (1.0 + abs(float(expected[worst]))):
            failures.append(f"  {name:22s} step {worst:4d}: {got[worst]!r} vs {expected[worst]!r} "
                            f"(diff {difference:.3e})")
    assert not failures, f"{label}outputs differ beyond {tolerance:g}:\n" + "\n".join(failures)
