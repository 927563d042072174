"""Unit tests of the FMU build machinery (modelDescription rewrite, interface table) and of the
slave's FMI plumbing, the latter with a TEST DOUBLE of the model.

The test double (``_TEST_DOUBLE_SIMULATION``, below) is a stand-in for
``supercav_fmu.simulation.Simulation`` with the same contract and trivial physics (a point moving
at constant speed, climbing at a constant rate). It is packed into a throw-away FMU built in a
temporary folder and is used ONLY here, to exercise the slave's plumbing (statuses, bad-input
handling, state hooks, reset, instances) independently of the real model. The integration tests
(tests/integration) run the real model.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import stat
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import pytest

from supercav_fmu import fmu_build, interface

ROOT = Path(__file__).resolve().parents[2]

_TEST_DOUBLE_SIMULATION = '''
"""TEST DOUBLE of supercav_fmu.simulation (tests/unit/test_fmu_build.py only): not the model."""
import math
from supercav_fmu import interface
from supercav_fmu.checks import ParameterError, check_range

class SimulationStop(RuntimeError):
    pass

class Simulation:
    def __init__(self, params):
        self.params = dict(params)
        self.inputs = interface.default_inputs()
        self.n = 0
        self.depth = 0.0
        self.distance = 0.0

    @classmethod
    def from_parameters(cls, params):
        for v in interface.PARAMETERS:
            if v.type == "Real":
                check_range(v.name, params[v.name], v.minimum, v.maximum, "TestDouble.from_parameters")
        return cls(params)

    def set_inputs(self, inputs):
        self.inputs.update(inputs)

    def initialize(self):
        self.depth = self.params["initial_depth"]
        self.h = self.params["internal_step"]

    def advance_to(self, t):
        n_end = round(t / self.h)
        while self.n < n_end:
            self.n += 1
            self.distance += self.params["initial_speed"] * self.h
            self.depth -= 1.0e-3 * self.inputs["cone_angle"] * self.h * (1.0 + math.sin(self.distance))
            if self.depth < 0.0:
                raise SimulationStop("vehicle out of the water (depth < 0)")

    def outputs(self):
        out = {v.name: 0.0 for v in interface.OUTPUTS}
        out["wall_contact"] = 0
        out["distance"] = self.distance
        out["depth"] = self.depth
        out["speed"] = self.params["initial_speed"]
        out["cavity_length"] = math.nan if self.inputs["gas_supply_rate"] == 9.5 else 6.5
        return out

    def get_state(self):
        return {"n": self.n, "depth": self.depth, "distance": self.distance, "inputs": dict(self.inputs)}

    def set_state(self, state):
        self.n, self.depth, self.distance = state["n"], state["depth"], state["distance"]
        self.inputs = dict(state["inputs"])
'''

_PLUMBING_SCRIPT = r'''
import json, math, sys
import numpy as np
import fmpy
from fmpy import read_model_description, extract
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi1 import FMICallException

path = sys.argv[1]
md = read_model_description(path)
vr = {v.name: v.valueReference for v in md.modelVariables}
unzipped = extract(path)
report = {}

def make(name):
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName=name)
    fmu.instantiate(loggingOn=True)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    return fmu

# 1. a plain run: distance = V t exactly as the double computes it
fmu = make("a")
fmu.setReal([vr["initial_depth"]], [5.0])
fmu.exitInitializationMode()
for k in range(10):
    fmu.doStep(k * 0.01, 0.01)
report["depth_a"] = fmu.getReal([vr["depth"]])[0]
report["distance_a"] = fmu.getReal([vr["distance"]])[0]

# 2. rollback: get state, 10 steps, set state, same 10 steps -> bit-identical
state = fmu.getFMUstate()
first = []
for k in range(10, 20):
    fmu.doStep(k * 0.01, 0.01)
    first.append(fmu.getReal([vr["depth"]])[0])
fmu.setFMUstate(state)
second = []
for k in range(10, 20):
    fmu.doStep(k * 0.01, 0.01)
    second.append(fmu.getReal([vr["depth"]])[0])
report["rollback_identical"] = first == second
serialized = fmu.serializeFMUstate(state)
fmu.freeFMUstate(state)
state2 = fmu.deSerializeFMUstate(serialized)
fmu.setFMUstate(state2)
third = []
for k in range(10, 20):
    fmu.doStep(k * 0.01, 0.01)
    third.append(fmu.getReal([vr["depth"]])[0])
report["serialized_identical"] = first == third

# 3. an out-of-range input: OK setter, then a discard, outputs stay finite
fmu.setReal([vr["cone_angle"]], [500.0])
try:
    fmu.doStep(0.2, 0.01)
    report["bad_input_status"] = "ok"
except FMICallException as e:
    report["bad_input_status"] = e.status
report["after_bad_input_finite"] = all(math.isfinite(x) for x in fmu.getReal([vr[v.name] for v in md.modelVariables if v.causality == "output" and v.type == "Real"]))

# 4. reset: back to defaults, runs again
fmu.reset()
fmu.setupExperiment(startTime=0.0)
fmu.enterInitializationMode()
fmu.exitInitializationMode()
fmu.doStep(0.0, 0.01)
report["after_reset_depth"] = fmu.getReal([vr["depth"]])[0]
report["after_reset_cone"] = fmu.getReal([vr["cone_angle"]])[0]
fmu.terminate(); fmu.freeInstance()

# 5. two instances stay independent
b = make("b"); b.setReal([vr["initial_depth"]], [3.0]); b.exitInitializationMode()
c = make("c"); c.setReal([vr["initial_depth"]], [7.0]); c.exitInitializationMode()
b.doStep(0.0, 0.01); c.doStep(0.0, 0.01)
report["two_instances"] = [b.getReal([vr["depth"]])[0], c.getReal([vr["depth"]])[0]]

# 6. a non-finite output (the double returns NaN at gas_supply_rate 9.5) -> discard, finite outputs
b.setReal([vr["gas_supply_rate"]], [9.5])
try:
    b.doStep(0.01, 0.01)
    report["nan_status"] = "ok"
except FMICallException as e:
    report["nan_status"] = e.status
report["nan_output"] = b.getReal([vr["cavity_length"]])[0]

# 7. a bad parameter: initialisation completes, the first step is discarded
d = make("d"); d.setReal([vr["mass"]], [float("nan")]); d.exitInitializationMode()
try:
    d.doStep(0.0, 0.01)
    report["bad_parameter_status"] = "ok"
except FMICallException as e:
    report["bad_parameter_status"] = e.status

# 9. reads: the slave's per-type output lists (one request of outputs only) against single reads and
#    requests that mix outputs with parameters and inputs (pythonfmu's per-variable path)
outs = {t: [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == t]
        for t in ("Real", "Integer")}
e = make("e"); e.exitInitializationMode()
for k in range(3):
    e.doStep(k * 0.01, 0.01)
whole = e.getReal(outs["Real"])
report["reads_whole_equals_singles"] = whole == [e.getReal([r])[0] for r in outs["Real"]]
report["reads_reversed"] = e.getReal(outs["Real"][::-1]) == whole[::-1]
mixed = [outs["Real"][1], vr["mass"], vr["cone_angle"], outs["Real"][0]]
report["reads_mixed"] = e.getReal(mixed)
report["reads_mixed_expected"] = [whole[1], 600.0, 40.0, whole[0]]
report["reads_integer"] = e.getInteger(outs["Integer"] + [vr["speed_mode"]])
report["reads_boolean"] = [bool(x) for x in e.getBoolean([vr["autopilot"], vr["rig_mode"]])]
state = e.getFMUstate()
e.doStep(0.03, 0.01)
moved = e.getReal(outs["Real"])
e.setFMUstate(state)
report["reads_restored"] = e.getReal(outs["Real"]) == whole and moved != whole
e.terminate(); e.freeInstance()

# 8. simulate_fmu ends with the rows up to the model's stop (depth < 0), no exception
result = fmpy.simulate_fmu(path, stop_time=2.0, output_interval=0.01, start_values={"initial_depth": 0.01, "cone_angle": 180.0})
report["stop_rows"] = len(result)
report["stop_last_depth"] = float(result["depth"][-1])
print("REPORT" + json.dumps(report), flush=True)
import os; os._exit(0)
'''


@pytest.fixture(scope="module")
def test_double_fmu(tmp_path_factory):
    """An FMU of the real slave with the TEST DOUBLE Simulation packed in place of the model."""
    work = tmp_path_factory.mktemp("fmu_test_double")
    package = work / "pkg" / "supercav_fmu"
    shutil.copytree(ROOT / "supercav_fmu", package, ignore=shutil.ignore_patterns("__pycache__"))
    (package / "simulation.py").write_text(_TEST_DOUBLE_SIMULATION)
    code = ("import sys; from supercav_fmu.fmu_build import build_fmu; "
            "print(build_fmu(sys.argv[1], package_source=sys.argv[2]))")
    done = subprocess.run([sys.executable, "-c", code, str(work / "out"), str(package)], cwd=work,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return work / "out" / "SupercavVehicle.fmu"


def _model_description(fmu_path: Path) -> ET.Element:
    with zipfile.ZipFile(fmu_path) as archive:
        return ET.fromstring(archive.read("modelDescription.xml"))


def test_model_description_carries_the_interface(test_double_fmu):
    """Every interface variable has its unit, range, exact start; outputs initial="calculated" without a start,
    each listed in <InitialUnknowns> by its index (reference: supercav_fmu/interface.py, FMI 2.0 standard sections
    2.2.7-2.2.8; exact equality; until 2026-12-13 initial="exact" with start 0, which a review found promised a
    vehicle at 0 m and 0 m/s)."""
    root = _model_description(test_double_fmu)
    units = {u.get("name") for u in root.find("UnitDefinitions")}
    table = interface.by_name()
    seen = set()
    for sv in root.find("ModelVariables"):
        variable = table[sv.get("name")]
        seen.add(variable.name)
        node = sv.find(variable.type)
        assert sv.get("causality") == variable.causality
        if variable.causality == "output":
            assert sv.get("initial") == "calculated" and node.get("start") is None
            assert sv.get("variability") == ("continuous" if variable.type == "Real" else "discrete")
        else:
            start = node.get("start")
            expected = variable.start
            if variable.type == "Real":
                assert float(start) == float(expected)
            elif variable.type == "Boolean":
                assert start == ("true" if expected else "false")
            else:
                assert int(start) == expected
        if variable.type == "Real":
            assert node.get("unit") == variable.unit and variable.unit in units
            assert node.get("displayUnit") == fmu_build.DISPLAY_UNIT_BY_NAME.get(variable.name, variable.unit)
            if variable.minimum is not None:
                assert float(node.get("min")) == variable.minimum
                assert float(node.get("max")) == variable.maximum
    assert seen == set(table)
    variables = list(root.find("ModelVariables"))
    outputs = [str(i) for i, sv in enumerate(variables, start=1) if sv.get("causality") == "output"]
    structure = root.find("ModelStructure")
    assert [u.get("index") for u in structure.find("InitialUnknowns")] == outputs
    assert [child.tag for child in structure].index("InitialUnknowns") > [child.tag for child in structure].index(
        "Outputs")
    stop = float(root.find("DefaultExperiment").get("stopTime"))
    # paper sections 5, 7: 500 m at 120 m/s, 4.16667 s, rounded up to the 1 ms internal-step grid (since 2026-12-13)
    assert stop == pytest.approx(4.167, rel=1e-15)
    assert 0.0 <= stop - 500.0 / 120.0 < 1e-3


def test_the_test_double_fmu_validates(test_double_fmu):
    """fmpy.validation.validate_fmu finds no problem (docs/fmi.md: calculated outputs need <InitialUnknowns>)."""
    assert fmu_build.validate(test_double_fmu) == []


@pytest.mark.parametrize("mode", [0o644, 0o640])
def test_rewriting_the_description_keeps_the_archive_mode(test_double_fmu, tmp_path, mode):
    """The rewritten FMU keeps the mode pythonfmu gave the archive (the umask's); it became 0600 (the temporary
    file's), unreadable to a toolchain running as another user (new-user review, 2026-12-12). Exact."""
    copy = tmp_path / "SupercavVehicle.fmu"
    shutil.copyfile(test_double_fmu, copy)
    os.chmod(copy, mode)
    fmu_build.rewrite_fmu_model_description(copy)
    assert stat.S_IMODE(copy.stat().st_mode) == mode
    assert not list(tmp_path.glob("*.tmp"))


def test_degree_unit_converts_to_radians():
    """deg has base unit rad with factor pi/180 (definition of the degree; exact to 1 ulp)."""
    node = fmu_build.unit_definitions_element(["deg"]).find("Unit/BaseUnit")
    assert node.get("rad") == "1"
    assert float(node.get("factor")) == pytest.approx(math.pi / 180.0, rel=1e-16)


def test_rewrite_refuses_a_description_that_disagrees_with_the_interface(test_double_fmu):
    """A missing variable is an error, not a silently incomplete description."""
    root = _model_description(test_double_fmu)
    variables = root.find("ModelVariables")
    variables.remove(variables[0])
    with pytest.raises(fmu_build.FmuBuildError, match="differently from interface.py"):
        fmu_build.rewrite_model_description(ET.tostring(root))


@pytest.mark.parametrize("document", ["README.md", "docs/fmu-interface.md"])
def test_readme_interface_table_is_generated_from_the_interface(document):
    """README.md and docs/fmu-interface.md hold the table exactly as interface_table_markdown() writes it."""
    text = (ROOT / document).read_text()
    expected = f"{fmu_build.TABLE_BEGIN}\n{fmu_build.interface_table_markdown()}{fmu_build.TABLE_END}"
    assert expected in text, (f"{document} is stale: run "
                              f"`python -m supercav_fmu.fmu_build --update-doc {document}`")


@pytest.fixture(scope="module")
def plumbing_report(test_double_fmu, tmp_path_factory):
    """Run the plumbing script in a child process (working folder outside the source tree)."""
    work = tmp_path_factory.mktemp("plumbing")
    done = subprocess.run([sys.executable, "-c", _PLUMBING_SCRIPT, str(test_double_fmu)], cwd=work,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr
    line = [l for l in done.stdout.splitlines() if l.startswith("REPORT")][0]
    return json.loads(line[len("REPORT"):])


def test_slave_delegates_to_the_model(plumbing_report):
    """Test double: distance = 120 m/s * 0.1 s = 12 m (default speed; round-off tolerance 1e-12)."""
    assert plumbing_report["distance_a"] == pytest.approx(12.0, rel=1e-12)
    assert plumbing_report["depth_a"] < 5.0


def test_rollback_and_serialized_state_replay_bit_identically(plumbing_report):
    assert plumbing_report["rollback_identical"] is True
    assert plumbing_report["serialized_identical"] is True


def test_out_of_range_input_gives_discard_and_finite_outputs(plumbing_report):
    """cone_angle = 500 deg is outside [30, 180] deg (interface.py): fmi2Discard = 2."""
    assert plumbing_report["bad_input_status"] == 2
    assert plumbing_report["after_bad_input_finite"] is True


def test_reset_restores_defaults(plumbing_report):
    """After fmi2Reset the defaults hold again (initial_depth 10 m, cone_angle 40 deg, interface.py)."""
    assert plumbing_report["after_reset_cone"] == 40.0
    assert 9.9 < plumbing_report["after_reset_depth"] <= 10.0


def test_instances_are_independent(plumbing_report):
    depth_b, depth_c = plumbing_report["two_instances"]
    assert depth_b < 3.0 and 6.9 < depth_c < 7.0


def test_non_finite_output_is_discarded_never_returned(plumbing_report):
    assert plumbing_report["nan_status"] == 2
    assert plumbing_report["nan_output"] == 6.5


def test_bad_parameter_discards_the_first_step(plumbing_report):
    assert plumbing_report["bad_parameter_status"] == 2


def test_output_reads_agree_with_the_general_path(plumbing_report):
    """The slave's fast read of outputs (docs/performance.md, "FMU") gives what single reads, any
    order, and requests mixing outputs with parameters/inputs (pythonfmu's per-variable getters) give;
    a restored FMU state restores the values read. Defaults: mass 600 kg, cone_angle 40 deg,
    speed_mode 0, autopilot true, rig_mode false (interface.py); the double's wall_contact is 0."""
    assert plumbing_report["reads_whole_equals_singles"] is True
    assert plumbing_report["reads_reversed"] is True
    assert plumbing_report["reads_mixed"] == plumbing_report["reads_mixed_expected"]
    assert plumbing_report["reads_integer"] == [0, 0]
    assert plumbing_report["reads_boolean"] == [True, False]
    assert plumbing_report["reads_restored"] is True


def test_model_stop_ends_simulate_fmu_with_the_good_rows(plumbing_report):
    """SimulationStop -> discard -> fmpy returns the rows up to the last good step."""
    assert 1 < plumbing_report["stop_rows"] < 201
    assert plumbing_report["stop_last_depth"] >= 0.0


def test_stale_sources_names_changed_added_and_removed_files(tmp_path):
    """fmu_build.stale_sources (used by validation.fmu_step.ensure_fmu to rebuild a report folder's FMU
    after the code changed): byte-for-byte comparison of the packed sources with the current ones."""
    import zipfile

    from supercav_fmu.fmu_build import stale_sources

    package = tmp_path / "supercav_fmu"
    package.mkdir()
    (package / "a.py").write_text("A = 1\n")
    (package / "b.py").write_text("B = 2\n")
    slave = tmp_path / "supercav_vehicle_slave.py"
    slave.write_text("SLAVE = 1\n")

    def pack(files):
        path = tmp_path / "x.fmu"
        with zipfile.ZipFile(path, "w") as archive:
            for name, text in files.items():
                archive.writestr(name, text)
        return path

    same = {"resources/supercav_vehicle_slave.py": "SLAVE = 1\n", "resources/supercav_fmu/a.py": "A = 1\n",
            "resources/supercav_fmu/b.py": "B = 2\n", "modelDescription.xml": "<x/>"}
    assert stale_sources(pack(same), slave, package) == []
    changed = {**same, "resources/supercav_fmu/b.py": "B = 3\n"}
    assert stale_sources(pack(changed), slave, package) == ["resources/supercav_fmu/b.py"]
    (package / "c.py").write_text("C = 3\n")  # added to the package since the build
    removed = {k: v for k, v in same.items() if not k.endswith("a.py")}
    assert stale_sources(pack(removed), slave, package) == ["resources/supercav_fmu/a.py",
                                                           "resources/supercav_fmu/c.py"]
    (package / "data.toml").write_text("x = 1\n")  # not only .py files: everything the build packs
    assert "resources/supercav_fmu/data.toml" in stale_sources(pack(same), slave, package)
    (tmp_path / "broken.fmu").write_text("not a zip")
    problem = stale_sources(tmp_path / "broken.fmu", slave, package)
    assert len(problem) == 1 and "broken.fmu" in problem[0]


def test_the_build_subprocess_is_not_shadowed_by_files_beside_the_output_folder(tmp_path):
    """``supercav simulate --out run/`` builds the FMU in a child process whose working directory is the output
    folder's parent. Until 2026-12-14 that folder was on the child's ``sys.path`` (``python -c``), and a user's
    ``bisect.py`` there shadowed the standard library's: the build failed with an ImportError from inside
    ``tempfile`` (found 2026-12-14 with a scratch script of that name). Reference: the build succeeds and gives a
    valid zip with modelDescription.xml, with files that raise on import beside the output folder, named like
    standard-library modules the build imports (``bisect``/``random``: shadowed in a fresh virtual environment;
    ``json``/``argparse``: also where a ``.pth`` file has imported the first two at start-up, as on this machine's
    system Python; the old command failed with each of the four, measured)."""
    for name in ("bisect.py", "random.py", "json.py", "argparse.py"):
        (tmp_path / name).write_text("raise RuntimeError('a user file shadowed the standard library')\n")
    out = tmp_path / "run"
    fmu_path = fmu_build.build_fmu_in_subprocess(out)
    with zipfile.ZipFile(fmu_path) as archive:
        assert "modelDescription.xml" in archive.namelist()
