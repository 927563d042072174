"""Unit tests of what ``supercav margins --export`` says about its signals (validation.linear_export): the signs,
units and FMU variables of every state, input, output and delayed signal (``<block>_signal_conventions``), the
rotary-angle limit of eq. (1) and the code version that wrote the file.

A control engineer's review of 2026-12-14 found the file silent on them: names and units only, a constant
``supercav_version``. What is verified (each test states its reference and tolerance):

* the conventions are written for every label of every block, in every format, and read back with plain numpy /
  scipy / json as well as with ``read_linear_model``;
* each sign and conversion the file states is the model's: central differences of ``Simulation.outputs()`` (the
  FMU's outputs) over the linearisation's own rigid-body state, a step of each FMU input through ``Simulation``
  against the file's exact-delay B, the file's C against the vehicle's geometry, the rig the same way;
* ``rotary_angle_limit_deg`` is eq. (1)'s 20 deg and the 80 deg trim (Table 3: 24.7 deg) is flagged beyond it;
* the provenance names the git commit of a checkout and says "unknown" without git, outside a checkout, inside
  another repository, or on a git timeout.
"""

from __future__ import annotations

import json
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from supercav_fmu import interface
from supercav_fmu.cavitator import ROTARY_ANGLE_MAX, lift_slope_zero_sigma
from supercav_fmu.frames import cavitator_axis
from supercav_fmu.simulation import Simulation
from validation import linear as lin
from validation import linear_export as export

# the 40 deg balance and the 8.5 m/s rig trim with their records, as the export's own tests build them
from test_linear_export import CONE, rig, vehicle  # noqa: F401  (fixtures)

#: FMU outputs that a core state maps onto (docs/fmu-interface.md)
FMU_STATE_OUTPUTS = ("depth", "pitch", "pitch_rate", "lateral_offset", "yaw", "yaw_rate", "roll_rate")
#: Central-difference steps of the core states [m, m/s, rad, rad/s, ...] (validation.linear.DEFAULT_STEPS' sizes)
STEPS = (1e-4, 1e-3, 1e-5, 1e-4, 1e-4, 1e-3, 1e-5, 1e-4)
#: A small step of an FMU input [deg]: linear response (1e-3 of the 20 deg range)
INPUT_STEP_DEG = 0.05
#: Internal steps of the input-step comparison: 10 ms, well inside one transit time (41.7 ms at 40 deg), so that the
#: delayed cavitator signals are still the trim's and the exact-delay form reduces to dx/dt = A x + B u
RESPONSE_STEPS = 10



@pytest.fixture(scope="module")
def simulation(vehicle):
    """The FMU's model at the 40 deg balance, open loop from the trim (autopilot off, delta_z an offset)."""
    sim = Simulation.from_parameters({"autopilot": False, "delta_z_from_balance": True})
    sim.set_inputs({"cone_angle": CONE})
    sim.initialize()
    record = vehicle[1]
    # the same balance as the file's trim (validation.linear.trim_point builds it the same way); exact
    assert sim.delta_z_balanced == record["delta_z_trim_rad"] and sim.pitch_balanced == record["pitch_trim_rad"]
    return sim


def _outputs_at(sim, saved, rigid_state, names=FMU_STATE_OUTPUTS) -> np.ndarray:
    state = dict(saved)
    state["state"] = [float(v) for v in rigid_state]
    sim.set_state(state)
    values = sim.outputs()
    return np.array([values[name] for name in names])


def _conventions_by_name(record: dict, block: str, kind: str = "delay_states") -> dict:
    return {entry["name"]: entry for entry in record[f"{block}_signal_conventions"][kind]}


def _blocks(record: dict) -> list[str]:
    return sorted(name[:-len(export.CONVENTIONS_SUFFIX)] for name in record if name.endswith(export.CONVENTIONS_SUFFIX))


def test_export_conventions_cover_every_label_in_every_format(vehicle, rig, tmp_path):
    # reference: the record's own name and unit lists; exact. Without the change the file had no conventions at all.
    for name, record in (("vehicle", vehicle[1]), ("rig", rig[1])):
        expected = (["depth_modes", "lateral", "longitudinal"] if name == "vehicle" else
                    ["rig_balance", "rig_equilibrium", "rig_frozen"])
        assert _blocks(record) == expected
        for block in expected:
            conventions = record[f"{block}_signal_conventions"]
            for kind, labels in conventions.items():
                assert [entry["name"] for entry in labels] == record[f"{block}_{kind}"], (block, kind)
                for entry in labels:
                    assert entry["unit"] and entry["positive"] and entry["meaning"] and entry["text"], entry
            units = {"inputs": "input_units", "outputs": "output_units", "delay_states": "delay_state_units",
                     "delay_inputs": "delay_input_units", "delay_signals": "delay_signal_units"}
            for kind, unit_list in units.items():
                if kind in conventions:
                    assert [e["unit"] for e in conventions[kind]] == record[f"{block}_{unit_list}"], (block, kind)
        # read back with the readers a user has, not the project's: numpy, scipy.io and json (MATLAB: jsondecode)
        npz = export.write_linear_model(record, tmp_path / f"{name}.npz")
        with np.load(npz, allow_pickle=False) as data:
            for block in expected:
                assert json.loads(str(data[f"{block}_signal_conventions"])) == record[f"{block}_signal_conventions"]
        from scipy.io import loadmat

        mat = loadmat(export.write_linear_model(record, tmp_path / f"{name}.mat"), squeeze_me=True)
        assert json.loads(str(mat[f"{expected[0]}_signal_conventions"])) == record[f"{expected[0]}_signal_conventions"]
        plain = json.loads(export.write_linear_model(record, tmp_path / f"{name}.json").read_text())
        assert plain[f"{expected[-1]}_signal_conventions"] == record[f"{expected[-1]}_signal_conventions"]
        for suffix in export.EXPORT_FORMATS:
            back = export.read_linear_model(tmp_path / f"{name}{suffix}")
            for block in expected:
                assert back[f"{block}_signal_conventions"] == record[f"{block}_signal_conventions"], (suffix, block)


def test_export_conventions_map_the_states_onto_the_fmu_outputs(vehicle, simulation):
    # reference: Simulation.outputs() (the FMU's outputs, docs/fmu-interface.md) at the rigid-body state that the
    # linearisation makes of each perturbed state (TrimLinearisation.rigid_state); central differences, steps STEPS.
    # Each file entry says FMU value = fmu_offset + fmu_scale * state: offset to 1e-9, scale to 1e-6 relative, every
    # other mapped FMU output unchanged (< 1e-6 of the scale). The velocities have no FMU output: the file's
    # exact-delay A must make them the derivatives of the positions (rows exact to 1e-12).
    result, record = vehicle
    sim = simulation
    saved = sim.get_state()
    core = lin.TrimLinearisation(result.trim)
    try:
        at_trim = _outputs_at(sim, saved, core.rigid_state(np.zeros(8)))
        jacobian = np.zeros((len(FMU_STATE_OUTPUTS), 8))
        for k, step in enumerate(STEPS):
            x = np.zeros(8)
            x[k] = step
            plus = _outputs_at(sim, saved, core.rigid_state(x))
            minus = _outputs_at(sim, saved, core.rigid_state(-x))
            jacobian[:, k] = (plus - minus) / (2.0 * step)
    finally:
        sim.set_state(saved)
    conventions = {**_conventions_by_name(record, "longitudinal"), **_conventions_by_name(record, "lateral")}
    mapped = 0
    for k, name in enumerate(lin.STATES):
        entry = conventions[name]
        if entry["fmu_variable"] is None:
            continue
        mapped += 1
        row = FMU_STATE_OUTPUTS.index(entry["fmu_variable"])
        assert at_trim[row] == pytest.approx(entry["fmu_offset"], abs=1e-9), name
        assert jacobian[row, k] == pytest.approx(entry["fmu_scale"], rel=1e-6), name
        others = [r for r in range(len(FMU_STATE_OUTPUTS) - 1) if r != row]  # roll_rate: see yaw_rate below
        assert np.all(np.abs(jacobian[others, k]) < 1e-6 * abs(entry["fmu_scale"])), (name, jacobian[:, k])
    assert mapped == 6
    # the signs in words: depth is down (height up), lateral_offset to starboard, pitch nose up, yaw nose to port
    assert conventions["height"]["fmu_scale"] == -1.0 and conventions["height"]["positive"] == "up"
    assert conventions["lateral_offset"]["fmu_scale"] == 1.0
    assert conventions["lateral_offset"]["positive"] == "to starboard"
    assert conventions["pitch"]["positive"] == "nose up" and conventions["yaw"]["positive"] == "nose to port"
    # the note of yaw_rate: the FMU's roll_rate is sin(psi*) degrees(yaw_rate)
    roll_rate = jacobian[FMU_STATE_OUTPUTS.index("roll_rate"), lin.STATES.index("yaw_rate")]
    assert roll_rate == pytest.approx(math.sin(record["pitch_trim_rad"]) * math.degrees(1.0), rel=1e-6)
    for block, position, velocity in (("longitudinal", 0, 1), ("lateral", 0, 1)):
        row = record[f"{block}_delay_A"][position]
        np.testing.assert_allclose(row, np.eye(4)[velocity], atol=1e-12)


def _file_response(record: dict, block: str, column: int, seconds: float, du: float, frozen: bool = False):
    """The file's exact-delay form over t < tau (w(t - tau) = 0): x(t) = int_0^t exp(A s) ds B du."""
    a = record[f"{block}_delay_A"]
    b = record[f"{block}_delay_B_cavity_frozen" if frozen else f"{block}_delay_B"][:, column]
    n = a.shape[0]
    augmented = np.zeros((n + 1, n + 1))
    augmented[:n, :n], augmented[:n, n] = a, b
    return scipy.linalg.expm(augmented * seconds)[:n, n] * du


def test_export_conventions_input_signs_match_the_simulation(vehicle, simulation):
    # reference: supercav_fmu.simulation.Simulation (the FMU's model) stepped RESPONSE_STEPS internal steps from the
    # balance with one FMU input stepped by INPUT_STEP_DEG [deg], minus the run without; against the file's
    # exact-delay form (dx/dt = A x + B u while t < tau), converted to the FMU's output by the file's fmu_scale.
    # Tolerance: the same sign at every step, and 5 % at 10 ms: the time loop lays the quasi-steady cavity axis of
    # eq. (9) with the lift of the step before (measured 2026-12-14: the pitch-rate response to delta_z is the
    # cavity-frozen B's over the first 1 ms step, 0.0161 against 0.0157 deg/s, then follows the file's B one step
    # late; 0.532 against 0.549 deg/s at 10 ms, 3 %). Since the new section takes the lift at the step's end
    # (2026-12-14, docs/vehicle.md "The step of the section 7 runs"): 0.0160 deg/s after the first step (the bend is
    # laid at its end), 0.103 against 0.167 after the second, 0.541 against 0.549 deg/s at 10 ms (1.5 %). The
    # cavity-frozen B is 80 % off there: the FMU follows the B with the axis bend folded in (docs/linearisation.md
    # section 9).
    result, record = vehicle
    sim = simulation
    saved = sim.get_state()
    h = sim.settings.internal_step
    tau = record["transit_time_s"]
    assert RESPONSE_STEPS * h < tau

    def run(inputs):
        sim.set_state(saved)
        sim.set_inputs({"delta_z": 0.0, "delta_y": 0.0, "fin_deflection": 0.0, **inputs})
        rows = []
        for _ in range(RESPONSE_STEPS):
            sim.step()
            values = sim.outputs()
            rows.append([values["pitch_rate"], values["yaw_rate"]])
        return np.array(rows)

    try:
        base = run({})
        cases = (("delta_z", "longitudinal", "pitch_rate", 0), ("delta_y", "lateral", "yaw_rate", 1),
                 ("fin_deflection", "lateral", "yaw_rate", 1))
        for name, block, output, column in cases:
            response = (run({name: INPUT_STEP_DEG}) - base)[:, column]
            inputs = _conventions_by_name(record, block, "delay_inputs")
            state = _conventions_by_name(record, block)[output]
            index = record[f"{block}_delay_states"].index(output)
            input_column = record[f"{block}_delay_inputs"].index(name)
            assert inputs[name]["fmu_variable"] == name and inputs[name]["fmu_scale"] == pytest.approx(math.degrees(1))
            du = INPUT_STEP_DEG / inputs[name]["fmu_scale"]  # the file's input [rad] of the FMU's step [deg]
            predicted = np.array([_file_response(record, block, input_column, (k + 1) * h, du)[index]
                                  for k in range(RESPONSE_STEPS)]) * state["fmu_scale"]
            assert np.all(np.sign(response) == np.sign(record[f"{block}_delay_B"][index, input_column])), name
            assert np.all(np.sign(predicted) == np.sign(response)), (name, predicted, response)
            assert response[-1] == pytest.approx(predicted[-1], rel=0.05), name
            if name == "delta_z":
                frozen = _file_response(record, block, input_column, RESPONSE_STEPS * h, du, frozen=True)[index]
                assert abs(frozen * state["fmu_scale"] / response[-1] - 1.0) > 0.5
    finally:
        sim.set_state(saved)
        sim.set_inputs({"delta_z": 0.0, "delta_y": 0.0, "fin_deflection": 0.0})
    # the words against the code: delta_z > 0 turns the cavitator axis up, delta_y > 0 to port (-z_b), docs/frames.md
    assert cavitator_axis(0.1, 0.0)[1] > 0.0 and cavitator_axis(0.0, 0.1)[2] < 0.0
    lateral = _conventions_by_name(record, "lateral", "delay_inputs")
    assert "nose up" in _conventions_by_name(record, "longitudinal", "delay_inputs")["delta_z"]["positive"]
    assert "nose to port" in lateral["delta_y"]["positive"]
    # a positive fin deflection turns the vehicle to starboard: the yaw (positive to port) accelerates negative
    assert "turns to starboard" in lateral["fin_deflection"]["positive"]
    assert record["lateral_delay_B"][record["lateral_delay_states"].index("yaw_rate"),
                                     record["lateral_delay_inputs"].index("fin_deflection")] < 0.0


def test_export_conventions_of_the_delayed_signals_follow_the_geometry(vehicle):
    # reference: the section 5 vehicle's geometry (the cavitator x_cg = 3 m ahead of the mass centre) and the signals'
    # definitions (earth y up, z to starboard, the course angle to port); the file's exact-delay C and D. Tolerance 1 %
    # (the pitch trim's cosine and the cavitator's base station; measured 0.01 %).
    result, record = vehicle
    x_cg = float(result.trim.dynamics.vehicle.x_cg)
    speed = record["speed_m_s"]
    for block in ("longitudinal", "lateral"):
        names = _conventions_by_name(record, block, "delay_signals")
        assert list(names) == record[f"{block}_delay_signals"]
    c_long, c_lat = record["longitudinal_delay_C"], record["lateral_delay_C"]
    long_signals, lat_signals = record["longitudinal_delay_signals"], record["lateral_delay_signals"]
    height, path = long_signals.index("cavitator_height"), long_signals.index("cavitator_path_angle")
    assert c_long[height, 0] == pytest.approx(1.0, rel=1e-9)  # the cavitator rises with the mass centre: up
    assert c_long[height, 2] == pytest.approx(x_cg, rel=0.01)  # nose up raises the cavitator ahead of it
    assert c_long[path, 1] == pytest.approx(1.0 / speed, rel=0.01)  # climbing: positive path angle
    offset, course = lat_signals.index("cavitator_lateral_offset"), lat_signals.index("cavitator_course_angle")
    assert c_lat[offset, 0] == pytest.approx(1.0, rel=1e-9)  # to starboard
    assert c_lat[offset, 2] == pytest.approx(-x_cg, rel=0.01)  # nose to port moves the cavitator to port
    assert c_lat[course, 1] == pytest.approx(-1.0 / speed, rel=0.01)  # a starboard velocity: course to starboard < 0
    # the vertical lift component grows with delta_z at 40 deg, where eq. (2)'s c_y0^delta > 0 (law (17), sharp cone)
    lift = long_signals.index("cavitator_lift_vertical")
    assert lift_slope_zero_sigma(math.radians(CONE)) > 0.0 and record["longitudinal_delay_D"][lift, 0] > 0.0


def test_export_conventions_of_the_rig_match_its_simulation(rig):
    # reference: the rig Simulation (FMU rig_mode) of the trim, validation.rig.case_simulation as the linearisation's
    # gas case builds it: central differences of its outputs over RigLinearisation.rigid_state (scale 1e-6 relative,
    # offset 1e-9 deg), and a delta_z step of INPUT_STEP_DEG on its absolute input: the pitch-rate response has the
    # sign of the file's B over 10 internal steps (the trim is the simulation's own to 1e-6 rad/s^2,
    # lin.RIG_TRIM_TOLERANCE, so the response is the difference from the run without the step).
    from validation.rig import MapCase, case_simulation

    results, record = rig
    trim = results["frozen"].trim
    sim = case_simulation(MapCase(math.degrees(trim.pitch), trim.speed, math.degrees(trim.cone_angle),
                                  math.degrees(trim.delta_z)))
    saved = sim.get_state()
    core = lin.RigLinearisation(trim)
    names = ("pitch", "pitch_rate")
    conventions = _conventions_by_name(record, "rig_frozen")
    at_trim = _outputs_at(sim, saved, core.rigid_state(np.zeros(2)), names)
    for k, step in enumerate((1e-5, 1e-4)):
        x = np.zeros(2)
        x[k] = step
        derivative = (_outputs_at(sim, saved, core.rigid_state(x), names)
                      - _outputs_at(sim, saved, core.rigid_state(-x), names)) / (2.0 * step)
        entry = conventions[names[k]]
        assert entry["fmu_variable"] == names[k] and entry["positive"] == "nose up"
        assert at_trim[k] == pytest.approx(entry["fmu_offset"], abs=1e-9)
        assert derivative[k] == pytest.approx(entry["fmu_scale"], rel=1e-6)
        assert abs(derivative[1 - k]) < 1e-6 * entry["fmu_scale"]
    delta = _conventions_by_name(record, "rig_frozen", "delay_inputs")["delta_z"]
    assert delta["fmu_offset"] == pytest.approx(math.degrees(trim.delta_z), abs=1e-12)

    def run(delta_z_deg):
        sim.set_state(saved)
        sim.set_inputs({"delta_z": delta_z_deg})
        rows = []
        for _ in range(RESPONSE_STEPS):
            sim.step()
            rows.append(sim.outputs()["pitch_rate"])
        return np.array(rows)

    response = run(delta["fmu_offset"] + INPUT_STEP_DEG) - run(delta["fmu_offset"])
    du = INPUT_STEP_DEG / delta["fmu_scale"]  # the file's input [rad] of the FMU's step [deg]
    predicted = record["rig_frozen_delay_B"][1, 0] * du * conventions["pitch_rate"]["fmu_scale"]  # initial slope
    assert np.all(np.sign(response) == np.sign(predicted)), (response, predicted)


def test_export_rotary_angle_limit_is_eq_1s_and_flags_the_80_deg_trim(vehicle, tmp_path):
    # reference: eq. (1)'s validity |delta| <= 20 deg ([P] section 2; supercav_fmu.cavitator.ROTARY_ANGLE_MAX), the
    # FMU's delta_z range [-20, 20] deg (supercav_fmu.interface); the 80 deg trim's delta_z* = 24.66 deg (paper
    # Table 3: 24.7 deg), which the balance extrapolates (TrimPoint.extrapolated). Exact.
    _, record = vehicle
    limit = math.degrees(ROTARY_ANGLE_MAX)
    assert record["rotary_angle_limit_deg"] == limit == interface.by_name()["delta_z"].maximum == 20.0
    assert record["trim_beyond_rotary_angle_limit"] == "no" and "within" in record["rotary_angle_note"]
    for beta in (80.0, 90.0):
        trim = lin.cached_trim(beta)
        entries = export.rotary_angle_entries(trim)
        assert trim.extrapolated and entries["trim_beyond_rotary_angle_limit"] == "yes"
        assert "BEYOND" in entries["rotary_angle_note"] and f"{math.degrees(trim.delta_z):.4g} deg" in \
            entries["rotary_angle_note"]
    back = export.read_linear_model(export.write_linear_model(record, tmp_path / "m.mat"))
    assert back["rotary_angle_limit_deg"] == 20.0 and back["rotary_angle_note"] == record["rotary_angle_note"]


def test_export_provenance_names_the_commit_or_says_unknown(vehicle, tmp_path, monkeypatch):
    # reference: git itself (rev-parse HEAD of the checkout the tests run from) and the cases without one; exact
    _, record = vehicle
    from supercav_fmu import __version__

    assert record["supercav_version"] == __version__
    root = Path(export.__file__).resolve().parent.parent
    if shutil.which("git") and (root / ".git").exists():
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True,
                              check=True).stdout.strip()
        assert record["source_commit"] == head and len(head) == 40
        assert record["source_tree_dirty"] in ("true", "false")
    else:  # an installed package: nothing to name
        assert record["source_commit"] == "unknown"
    # no repository at all (an installed package in a plain folder)
    plain = tmp_path / "site" / "validation"
    plain.mkdir(parents=True)
    entries = export.provenance_entries(plain)
    assert entries["source_commit"] == "unknown" and entries["source_tree_dirty"] == "unknown"
    if shutil.which("git"):
        # inside another repository (e.g. a virtual environment in some project): not that repository's commit
        other = tmp_path / "other"
        (other / "lib" / "validation").mkdir(parents=True)
        subprocess.run(["git", "init", "-q", str(other)], check=True, capture_output=True)
        inside = export.provenance_entries(other / "lib" / "validation")
        assert inside["source_commit"] == "unknown" and "inside the repository" in inside["source_note"]

    # git missing, or hanging past the timeout
    def no_git(*args, **kwargs):
        raise FileNotFoundError("git")

    def hanging(*args, **kwargs):
        raise subprocess.TimeoutExpired(args[0], export.GIT_TIMEOUT)

    for fake in (no_git, hanging):
        monkeypatch.setattr(export.subprocess, "run", fake)
        entries = export.provenance_entries()
        assert entries["source_commit"] == "unknown" and entries["source_tree_dirty"] == "unknown", fake
        assert entries["supercav_version"] == __version__
