"""examples/external_autopilot.py: law (16)/(17) closed outside the FMU through supercav_fmu.fmu_driver.FmuInstance.

Reference: the model computes its controls once per internal step, at the step's start (Simulation._step), so the
stabiliser sampled outside the FMU at the internal step (1 ms) is the same law as the FMU's own: the two runs agree
to round-off, tolerance 1e-9 m in depth (measured 2026-12-13: 9e-15 m over 500 m). The stabilised run holds the
depth within Fig. 9 b's band of the report (validation.vehicle.CLOSED_LOOP_LIMIT = 0.01 m, [P] section 7).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from supercav_fmu.checks import ParameterError
from supercav_fmu.fmu_driver import FmuInstance

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "external_autopilot.py"


@pytest.fixture(scope="module")
def example():
    spec = importlib.util.spec_from_file_location("external_autopilot", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_law_closed_outside_the_fmu_is_the_fmus_own_to_round_off(example, fmu_path):
    options = dict(cone_angle=40.0, distance=100.0, supply_drop=0.2, drop_time=0.2)
    internal = example.run(fmu_path, external=False, **options)
    external = example.run(fmu_path, external=True, **options)
    assert internal.attrs["stop_reason"] == "" and external.attrs["stop_reason"] == ""
    assert len(internal) == len(external) and internal["distance"].iloc[-1] >= 100.0
    result = example.compare(internal, external)
    assert result["difference_m"] <= 1e-9
    assert 0.0 < result["external_m"] < 0.01
    # the external run sets delta_z itself, held over each step: its delta_z_applied after step k is the command of
    # the state at the step's start, which the FMU's own stabiliser reports at that point (its output is the
    # control of the current state)
    assert external["delta_z_applied"].iloc[1:].to_numpy() == pytest.approx(
        internal["delta_z_applied"].iloc[:-1].to_numpy(), abs=1e-9)


def test_the_example_writes_its_table_and_figure_and_refuses_a_bad_option(example, fmu_path, tmp_path, capsys):
    assert example.main([str(fmu_path), "--distance", "20", "--out", str(tmp_path / "run")]) == 0
    assert (tmp_path / "run" / "runs.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    table = (tmp_path / "run" / "runs.csv").read_text().splitlines()
    assert table[0].startswith("time,distance,depth") and any(",external" in line for line in table)
    assert example.main([str(fmu_path), "--supply-drop", "1.5"]) == 2
    assert "supply_drop = 1.5" in capsys.readouterr().err


def test_an_fmu_instance_names_an_unknown_variable_with_the_nearest_ones(fmu_path):
    with FmuInstance(fmu_path, instance_name="names") as fmu:
        fmu.start({})
        with pytest.raises(ParameterError, match=r"'dpeth' is not a variable of SupercavVehicle.fmu \(did you mean depth"):
            fmu.get(["dpeth"])
        assert fmu.do_step(0.001) == "" and fmu.time == pytest.approx(0.001)


def test_the_fmu_takes_the_fig9_seed_as_a_parameter(fmu_path):
    # Reference: the report's Fig. 9 open-loop run (validation.vehicle.run_case: balanced start, autopilot off, the
    # seed Simulation.seed_pitch_rate(0.01 rad/s)); through the FMU with initial_pitch_rate = 0.5730 deg/s the same
    # run to round-off (1e-9 relative to 1 + |value|) after 0.2 s, and an unseeded FMU run differs.
    import math

    from supercav_fmu.simulation import Simulation

    seed = 0.01
    names = ["depth", "pitch", "pitch_rate", "planing_force"]
    sim = Simulation.from_parameters({"autopilot": False, "delta_z_from_balance": True})
    sim.set_inputs({"cone_angle": 40.0})
    sim.initialize()
    sim.seed_pitch_rate(seed)
    sim.advance_to(0.2)
    expected = [sim.outputs()[name] for name in names]
    runs = {}
    with FmuInstance(fmu_path, instance_name="seed") as fmu:
        for label, rate in (("seeded", math.degrees(seed)), ("unseeded", 0.0)):
            fmu.start({"autopilot": False, "delta_z_from_balance": True, "initial_pitch_rate": rate})
            for k in range(200):
                assert fmu.do_step(0.001, time=k * 0.001) == ""
            runs[label] = fmu.get(names)
    for got, want in zip(runs["seeded"], expected):
        assert abs(got - want) <= 1e-9 * (1.0 + abs(want))
    assert abs(runs["unseeded"][2] - runs["seeded"][2]) > 1e-3


def test_the_example_refuses_options_before_running_and_fails_a_start_the_fmu_refuses(example, fmu_path, tmp_path,
                                                                                       capsys):
    # Reference (review of 2026-12-13): --drop-time nan never dropped the supply and exited 0; --cone-angle 500 ran
    # the internal run, then failed in the law with 'lift_slope_zero_sigma: cone_angle = 500.00000000000006'; --out
    # naming a file raised FileExistsError after both runs; a start without a balance (86.85 deg, beta_cr) printed a
    # 0.00 mm comparison of two placeholder rows and exited 0 (supercav simulate exits 1 there).
    out = ["--distance", "2", "--out", str(tmp_path / "run")]
    assert example.main([str(fmu_path), "--drop-time", "nan", *out]) == 2
    assert "drop_time = nan" in capsys.readouterr().err
    assert example.main([str(fmu_path), "--cone-angle", "500", *out]) == 2
    assert "external_autopilot.run: cone_angle = 500.0 is outside the valid range [30, 180] deg" in capsys.readouterr().err
    (tmp_path / "file").write_text("")
    assert example.main([str(fmu_path), "--distance", "2", "--out", str(tmp_path / "file")]) == 2
    assert "is a file, not a folder" in capsys.readouterr().err
    assert example.main([str(fmu_path), "--cone-angle", "86.85", *out]) == 1
    captured = capsys.readouterr()
    assert "could not initialise" in captured.err and "max |H - H0|" not in captured.out


def test_the_law_closed_outside_runs_where_the_balanced_delta_z_is_beyond_the_inputs_range(example, fmu_path):
    # Reference (review of 2026-12-13): at 90 deg delta_z* = -64.95 deg; the external loop set it absolute and the FMU
    # stopped the run at its first step (input delta_z outside [-20, 20] deg) while its own stabiliser ran. Set as the
    # offset from the balance (delta_z_from_balance) both run, the same law to round-off (1e-9 m, as at 40 deg).
    options = dict(cone_angle=90.0, distance=5.0, supply_drop=0.2, drop_time=0.05)
    internal = example.run(fmu_path, external=False, **options)
    external = example.run(fmu_path, external=True, **options)
    assert internal.attrs["stop_reason"] == "" and external.attrs["stop_reason"] == ""
    assert len(internal) == len(external) and example.compare(internal, external)["difference_m"] <= 1e-9


def test_an_fmu_instance_refuses_a_parameter_during_a_run_and_a_value_of_the_wrong_type(fmu_path):
    # A review of 2026-12-13: a parameter set after start() was accepted by the driver, and the FMU then discarded
    # the next step and stayed stopped until the next start; fin_layout = 1.9 became 1 and autopilot = 0.5 True.
    with FmuInstance(fmu_path, instance_name="checks") as fmu:
        fmu.start({"autopilot": False})
        with pytest.raises(ParameterError, match="'k1' is a parameter: set it in start"):
            fmu.set("k1", 3.0)
        with pytest.raises(ParameterError, match="is not a Boolean"):
            fmu.start({"autopilot": 0.5})
        fmu.start({"fin_layout": 1})
        fmu.set("delta_z", 1.0)  # an input: any time
        assert fmu.do_step(0.001) == ""
        assert fmu.get("delta_z_applied") == pytest.approx(fmu.get(["delta_z_applied"]))


def test_an_fmu_instance_refuses_a_value_outside_its_range_at_once(fmu_path):
    # Reference: the interface's range of cone_angle, [30, 180] deg (supercav_fmu/interface.py); the FMU itself
    # refuses it only at the next step (a discard), which an external loop would meet one step late.
    with FmuInstance(fmu_path, instance_name="ranges") as fmu:
        fmu.start({})
        with pytest.raises(ParameterError, match=r"cone_angle = 500.*valid range \[30, 180\] deg"):
            fmu.set("cone_angle", 500.0)
        with pytest.raises(ParameterError, match="delta_z = nan is not finite"):
            fmu.set("delta_z", float("nan"))
        assert fmu.do_step(0.001) == ""
