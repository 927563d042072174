"""The compiled time loop (numba, ``supercav_fmu.fast_paths``) against the same code run as Python.

Reference: the pure-Python run of the same functions (``SUPERCAV_JIT=0``, or the ``py_func`` of a
compiled entry point). The source is one; what differs is the arithmetic's implementation: LLVM's
``math`` functions (atan2, pow, log10, ...) may differ from CPython's libm in the last bit, and
``x ** 2`` may be computed as ``x * x``. No fast-math, so no reassociation. These last-bit
differences are then amplified by the run itself: the paper's 500 m run (section 7, Fig. 9 b)
settles into a tail-slap limit cycle whose contact on/off switching grows any perturbation, so the
trajectory is compared over its first 0.2 s only (200 steps of 1 ms), and the loads at identical
states.

Measured (2026-12-12, this machine): over 0.2 s the largest differences were 3e-14 m/s in the
vertical velocity, 2.4e-14 rad/s in the pitch rate, 6e-17 in the quaternion, 5e-11 Pa in the cavity
pressure (1e5 Pa), 2e-15 m in the cavity length. Tolerances (below) are 100-1000 times those and
still 1e-8 or less of any quantity the validation looks at.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numba  # noqa: F401  pinned in pyproject.toml: a missing install is a collection error, not a skip
import numpy as np
import pytest

from supercav_fmu import dynamics as dynamics_module
from supercav_fmu.fast_paths import python_function

STEPS = 200  # 0.2 s at the default internal step of 1 ms

#: Absolute tolerances per state block over the 0.2 s stretch (see the module docstring).
POSITION_ATOL = 1e-11      # [m]
VELOCITY_ATOL = 1e-11      # [m/s]
QUATERNION_ATOL = 1e-13    # [1]
RATE_ATOL = 1e-11          # [rad/s]
PRESSURE_RTOL = 1e-12      # cavity pressure, relative
LENGTH_ATOL = 1e-12        # cavity length [m]

_RUN = """
import json, sys
from supercav_fmu.simulation import Simulation
sim = Simulation.from_parameters({"autopilot": True})
sim.set_inputs({"cone_angle": 40.0})
sim.initialize()
rows = []
for _ in range(int(sys.argv[1])):
    sim.step()
    rows.append([float(x) for x in sim.state] + [sim.cavity_pressure(), sim.cavity.length])
json.dump(rows, sys.stdout)
"""

pytestmark = pytest.mark.skipif(os.environ.get("SUPERCAV_JIT", "1").strip() == "0",
                                reason="SUPERCAV_JIT=0: the compiled path is switched off for this session")


def _run(jit: bool) -> np.ndarray:
    env = dict(os.environ, SUPERCAV_JIT="1" if jit else "0")
    result = subprocess.run([sys.executable, "-c", _RUN, str(STEPS)], capture_output=True, text=True, env=env,
                            check=True, timeout=600)
    return np.array(json.loads(result.stdout))


@pytest.mark.slow
def test_compiled_and_python_runs_agree_over_the_first_0_2_s_of_the_500_m_run():
    compiled, python = _run(jit=True), _run(jit=False)
    assert compiled.shape == python.shape == (STEPS, 15)
    np.testing.assert_allclose(compiled[:, 0:3], python[:, 0:3], rtol=0, atol=POSITION_ATOL)
    np.testing.assert_allclose(compiled[:, 3:6], python[:, 3:6], rtol=0, atol=VELOCITY_ATOL)
    np.testing.assert_allclose(compiled[:, 6:10], python[:, 6:10], rtol=0, atol=QUATERNION_ATOL)
    np.testing.assert_allclose(compiled[:, 10:13], python[:, 10:13], rtol=0, atol=RATE_ATOL)
    np.testing.assert_allclose(compiled[:, 13], python[:, 13], rtol=PRESSURE_RTOL, atol=0)
    np.testing.assert_allclose(compiled[:, 14], python[:, 14], rtol=0, atol=LENGTH_ATOL)


@pytest.fixture(scope="module")
def running_simulation():
    from supercav_fmu.simulation import Simulation

    simulation = Simulation.from_parameters({"autopilot": True})
    simulation.set_inputs({"cone_angle": 40.0})
    simulation.initialize()
    return simulation


@pytest.mark.parametrize("steps", [0, 150, 400])
def test_compiled_and_python_loads_agree_at_identical_states(running_simulation, steps):
    # loads and one RK4 step at the same state, compiled entry point against its py_func; the states
    # are those of the 500 m run after 0, 150 and 400 further steps (with and without wall contact)
    simulation = running_simulation
    for _ in range(steps):
        simulation.step()
    dyn = simulation.dynamics
    controls = simulation.controls(simulation.state)
    inputs = dyn._kernel_inputs(controls, simulation.cavity, simulation.cavity_pressure())
    shift = np.array([1e-3, -2e-5, 0.0])
    compiled = dynamics_module._loads_entry(simulation.state, *inputs, shift)
    python = python_function(dynamics_module._loads_entry)(simulation.state, *inputs, shift)
    np.testing.assert_allclose(compiled, python, rtol=1e-12, atol=1e-9)  # N, N m: 1e-9 of loads ~1e4
    state_c, loads_c, motion_c, lift_c = dynamics_module._rk4_in_cavity(simulation.state, 1e-3, *inputs)
    state_p, loads_p, motion_p, lift_p = python_function(dynamics_module._rk4_in_cavity)(simulation.state, 1e-3, *inputs)
    np.testing.assert_allclose(motion_c, motion_p, rtol=1e-13, atol=1e-12)
    np.testing.assert_allclose(state_c, state_p, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(loads_c, loads_p, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(lift_c, lift_p, rtol=1e-12, atol=1e-15)
    stage = dynamics_module._loads_entry_stage(simulation.state, *inputs, shift, 5e-4)
    stage_python = python_function(dynamics_module._loads_entry_stage)(simulation.state, *inputs, shift, 5e-4)
    np.testing.assert_allclose(stage, stage_python, rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("steps", [0, 100, 300])
def test_compiled_and_python_loads_agree_on_the_rig_with_fin_wetting_1(steps):
    # the tank rig (validation.rig's parameters, 8.5 m/s, 40 deg cone, psi0 = 2 deg) with fin_wetting = 1: at
    # the start the horizontal fins are wholly in the water (the wetted plate, weight 1); the later states of the
    # run move them through the blend band. Loads and one RK4 step, compiled entry point against its py_func.
    from supercav_fmu.simulation import Simulation
    from validation.rig import rig_inputs, rig_parameters
    from validation.tank_data import load_rig_assumptions, load_tank_test

    rig, tank = load_rig_assumptions(), load_tank_test()
    simulation = Simulation.from_parameters(rig_parameters(rig, tank, start_pitch_deg=2.0, towing_speed=8.5,
                                                           fin_wetting=1))
    simulation.set_inputs(rig_inputs(rig, tank, cone_angle_deg=40.0))
    simulation.initialize()
    for _ in range(steps):
        simulation.step()
    dyn = simulation.dynamics
    inputs = dyn._kernel_inputs(simulation.controls(simulation.state), simulation.cavity,
                                simulation.cavity_pressure())
    shift = np.array([1e-4, 0.0, 0.0])
    compiled = dynamics_module._loads_entry(simulation.state, *inputs, shift)
    python = python_function(dynamics_module._loads_entry)(simulation.state, *inputs, shift)
    np.testing.assert_allclose(compiled, python, rtol=1e-12, atol=1e-12)  # rig loads ~1-100 N
    state_c, _, _, _ = dynamics_module._rk4_in_cavity(simulation.state, 1e-3, *inputs)
    state_p, _, _, _ = python_function(dynamics_module._rk4_in_cavity)(simulation.state, 1e-3, *inputs)
    np.testing.assert_allclose(state_c, state_p, rtol=1e-13, atol=1e-15)


# ---------------------------------------------------------------------------------------------
# fast_paths.jit: the disk cache and its fallbacks (docs/performance.md, "Compile time and cache")
# ---------------------------------------------------------------------------------------------

def test_entry_point_without_a_usable_cache_location_compiles_without_cache(monkeypatch):
    import numba

    from supercav_fmu import fast_paths

    real_njit = numba.njit

    def njit(*args, cache=False, **kwargs):
        if cache:
            raise RuntimeError("cannot cache function 'kernel': no locator available for file '<test>'")
        return real_njit(*args, cache=cache, **kwargs)

    monkeypatch.setattr(numba, "njit", njit)

    def kernel(x):
        return 2.0 * x

    with pytest.warns(RuntimeWarning, match="without a disk cache"):
        compiled = fast_paths.jit(kernel)
    assert compiled(1.5) == 3.0
    assert fast_paths.python_function(compiled) is kernel


def test_the_cache_is_keyed_by_the_package_sources_not_by_file_paths(tmp_path):
    # a copy of the package elsewhere (as the FMU packs it, or an installed wheel) has the same
    # fingerprint, hence the same cache directory, whatever its path or file times
    import shutil

    from supercav_fmu import fast_paths

    copy = tmp_path / "supercav_fmu"
    shutil.copytree(fast_paths._PACKAGE_DIR, copy, ignore=shutil.ignore_patterns("__pycache__"))
    script = ("import sys; sys.path.insert(0, sys.argv[1]); from supercav_fmu import fast_paths as f; "
              "print(f.__file__); print(f._cache_directory(f._source_fingerprint()))")
    result = subprocess.run([sys.executable, "-c", script, str(tmp_path)], capture_output=True, text=True,
                            check=True, cwd=tmp_path)
    imported_from, directory = result.stdout.split()
    assert imported_from.startswith(str(copy))
    assert directory == fast_paths._cache_directory(fast_paths._source_fingerprint())
