"""Unit tests of ``supercav margins --export`` (validation.linear_export): the linear models as a file.

What is verified (each test states its reference and tolerance):

* every format (.npz, .mat, .json) gives back exactly the record written (matrices with their shapes, names,
  complex modes);
* the file's state-space form is the one the printout is computed from: its eigenvalues are the open-loop
  poles of validation.linear.analyse, its closed-loop matrix gives the closed-loop poles, the loop rebuilt
  from it (python-control, as a user would) has the printout's frequency response;
* the file's exact-delay form is exact: its characteristic matrix s I - A0 - exp(-s tau) A1 is singular at the
  modes written beside it (vehicle open and closed loop; rig, p_c frozen and gas in equilibrium) and not one
  unit (1 1/s) away from them;
* bad input: a suffix that is no format, a file that is no such record, a block that is not in it, each with
  a message naming the value; the command line refuses a bad suffix before it analyses, exit 2.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import control as ct

from supercav_fmu.checks import ParameterError
from validation import linear as lin
from validation import linear_export as export
from validation import margins_cli

CONE = 40.0
RIG_SPEED = 8.5


@pytest.fixture(scope="module")
def vehicle():
    result = lin.cached_analysis(CONE)
    return result, export.linear_model_record(result, command="test")


@pytest.fixture(scope="module")
def rig():
    trim = lin.rig_point_trim(RIG_SPEED, CONE)
    results = {gas: lin.rig_analyse(trim, lin.DEFAULT_PADE_ORDER, gas) for gas in lin.TrimLinearisation.GAS_MODELS}
    return results, export.linear_model_record(results, command="test")


def _same_record(back: dict, record: dict) -> None:
    assert set(back) == set(record), set(back) ^ set(record)
    for name, value in record.items():
        if isinstance(value, np.ndarray):
            assert back[name].shape == value.shape, name
            np.testing.assert_array_equal(back[name], value, err_msg=name)
        else:
            assert back[name] == value, name


#: Relative tolerance [1] on poles of the exported form against the analysis' (1e-9 until the dead states were removed,
#: 2026-12-14): the analysis' matrix has each Pade pole three times (three identical chains), where round-off moves the
#: eigenvalues by up to 1.7e-9 relative (measured: -203.930418 +- 41.642336j at 40 deg); the exported form has them
#: twice and is the more accurate of the two.
POLE_RTOL = 1e-8


def _with_removed_poles(record: dict, block: str, poles) -> np.ndarray:
    """``poles`` of a block's exported form with the poles of its removed delay chains (``<block>_removed_states``,
    the Pade chain of one delayed signal each, validation.linear.delay_system) put back: the analysis' poles."""
    signals = sorted({name[len("delay_"):name.rindex("_x[")] for name in record.get(f"{block}_removed_states", [])})
    chains = [np.linalg.eigvals(np.asarray(lin.delay_system(record["transit_time_s"], record["pade_order"], signal).A,
                                           dtype=float)) for signal in signals]
    return np.sort_complex(np.concatenate([np.asarray(poles), *chains]))


@pytest.mark.parametrize("suffix", export.EXPORT_FORMATS)
def test_every_format_gives_back_the_record(vehicle, rig, tmp_path, suffix):
    # reference: the record written; tolerance: exact (binary formats keep the doubles; JSON writes them in full)
    for name, record in (("vehicle", vehicle[1]), ("rig", rig[1])):
        path = export.write_linear_model(record, tmp_path / "sub" / f"{name}{suffix}")
        _same_record(export.read_linear_model(path), record)


def test_the_state_space_form_is_the_printouts(vehicle):
    # reference: validation.linear.analyse at the 40 deg balance (the numbers supercav margins prints);
    # tolerance 1e-9 relative on the poles (eigenvalues of the same matrices), 1e-12 on the frequency response
    result, record = vehicle
    # (the file's form lacks the 6 dead delay states of the delayed lift, whose Pade poles the analysis keeps:
    # test_the_exported_forms_without_their_dead_states_have_the_unreduced_response; tolerance POLE_RTOL)
    poles = np.linalg.eigvals(record["longitudinal_A"])
    np.testing.assert_allclose(_with_removed_poles(record, "longitudinal", poles), result.open_loop_poles, rtol=POLE_RTOL)
    closed = np.linalg.eigvals(record["closed_loop_A"])
    np.testing.assert_allclose(_with_removed_poles(record, "longitudinal", closed), result.closed_loop_poles,
                               rtol=POLE_RTOL)
    np.testing.assert_allclose(_with_removed_poles(record, "longitudinal", record["longitudinal_poles"]),
                               result.open_loop_poles, rtol=POLE_RTOL)
    plant = export.state_space(record, "longitudinal")
    assert list(plant.output_labels) == record["gain_signals"] == ["height", "vertical_velocity", "pitch", "pitch_rate"]
    loop = lin.loop_transfer(plant, record["gain_K"])  # L = -K G from the file's entries alone
    omega = np.array([0.1, 1.0, 10.0, 70.0, 300.0])
    np.testing.assert_allclose(np.squeeze(loop(1j * omega)), np.squeeze(result.loop(1j * omega)), rtol=1e-12)
    assert record["law"] == "(17)" and record["gas"] == "frozen" and record["pade_order"] == lin.DEFAULT_PADE_ORDER
    assert record["pitch_trim_rad"] == pytest.approx(result.trim.pitch, rel=0, abs=0)


def _singularity(a0, a1, tau, s) -> float:
    """sigma_min / sigma_max of s I - A0 - exp(-s tau) A1 (row scaled): ~1e-16 at a root."""
    m = s * np.eye(a0.shape[0]) - a0 - np.exp(-s * tau) * a1
    m = m / np.abs(m).max(axis=1, keepdims=True)
    values = np.linalg.svd(m, compute_uv=False)
    return values[-1] / values[0]


def test_the_exact_delay_form_has_the_modes_as_roots(vehicle):
    # reference: the modes written beside it (the Pade poles confirmed as exact-delay roots by validation.linear);
    # tolerance: relative singularity below 1e-12 at each mode (measured <= 5e-17 on 2026-12-13), above 1e-6
    # one unit (1 1/s) away (measured >= 3e-5)
    _, record = vehicle
    a, b, e, c, d = (record[f"longitudinal_delay_{m}"] for m in "ABECD")
    assert a.shape == (4, 4) and b.shape == (4, 1) and e.shape == (4, 3) and c.shape == (3, 4) and d.shape == (3, 1)
    tau, k = record["transit_time_s"], record["gain_K"]
    assert tau == pytest.approx(lin.cached_analysis(CONE).trim.transit_time, rel=1e-15)
    cases = (("open loop", a, e @ c, record["open_loop_roots"]),
             ("law (17)", a + b @ k, e @ c + e @ d @ k, record["closed_loop_roots"]))
    for name, a0, a1, roots in cases:
        assert roots.size >= 4, name
        for s in roots:
            assert _singularity(a0, a1, tau, s) < 1e-12, (name, s)
            assert _singularity(a0, a1, tau, s + 1.0) > 1e-6, (name, s)
    assert record["longitudinal_delay_state_units"] == ["m", "m/s", "rad", "rad/s"]
    assert record["longitudinal_delay_signals"] == ["cavitator_height", "cavitator_path_angle", "cavitator_lift_vertical"]


def test_the_rig_file_has_each_gas_model(rig, tmp_path):
    # reference: validation.linear.rig_analyse of the report's 8.5 m/s, 40 deg rig trim, for the three gas models;
    # tolerance as above (singularity < 1e-12 at the modes, > 1e-6 one unit away; eigenvalues 1e-9 relative)
    results, record = rig
    assert record["kind"] == "rig" and record["contact"] == results["frozen"].trim.contact
    for gas, analysis in results.items():
        if gas == "balance":
            # the gas balance's cell chains make this block's eigenvalues ill-conditioned (removing the exactly
            # decoupled lift chain moves some of them by 2 %): its A is the analysis' without those rows and columns
            names = list(analysis.plant.state_labels)
            keep = [names.index(name) for name in record["rig_balance_states"]]
            np.testing.assert_array_equal(record["rig_balance_A"], np.asarray(analysis.plant.A)[np.ix_(keep, keep)])
            continue
        np.testing.assert_allclose(_with_removed_poles(record, f"rig_{gas}", np.linalg.eigvals(record[f"rig_{gas}_A"])),
                                   analysis.poles, rtol=POLE_RTOL)
        np.testing.assert_array_equal(record[f"rig_{gas}_roots"], analysis.roots)
    assert "rig_balance_delay_A" not in record  # the gas balance's memory is not of the exact-delay form
    tau = record["transit_time_s"]
    for gas in ("frozen", "equilibrium"):
        a, e, c = (record[f"rig_{gas}_delay_{m}"] for m in "AEC")
        assert record[f"rig_{gas}_delay_states"] == ["pitch", "pitch_rate"]
        for s in record[f"rig_{gas}_roots"]:
            assert _singularity(a, e @ c, tau, s) < 1e-12, (gas, s)
            assert _singularity(a, e @ c, tau, s + 1.0) > 1e-6, (gas, s)
    back = export.read_linear_model(export.write_linear_model(record, tmp_path / "rig.mat"))
    assert back["rig_frozen_inputs"] == ["delta_z"]  # a one-name list, which MATLAB squeezes to a string


def test_the_rig_file_names_the_assumed_rig_it_was_made_with(rig, tmp_path):
    # reference: validation.tank_data.selected_file("rig_assumptions") (the file supercav margins --rig prints as
    # "ASSUMED rig of ...") and tank_data.file_sha256 of it; exact. A review of 2026-12-14 found the rig's file
    # silent on which rig geometry (selectable by SUPERCAV_RIG_ASSUMPTIONS) its matrices belong to.
    from validation.tank_data import file_sha256, selected_file, shown_path

    _, record = rig
    chosen = selected_file("rig_assumptions").resolve()
    assert record["rig_assumptions_file"] == shown_path(chosen)
    assert record["rig_assumptions_sha256"] == file_sha256(chosen) and len(record["rig_assumptions_sha256"]) == 64
    back = export.read_linear_model(export.write_linear_model(record, tmp_path / "rig.mat"))
    assert back["rig_assumptions_file"] == record["rig_assumptions_file"]


def test_bad_files_and_names_are_refused(vehicle, tmp_path):
    # reference: the standard's "an error naming the value, the valid range and the place"
    _, record = vehicle
    with pytest.raises(ParameterError, match=r"'\.csv'.*\.npz, \.mat, \.json"):
        export.write_linear_model(record, tmp_path / "model.csv")
    other = tmp_path / "other.json"
    other.write_text(json.dumps({"a": 1}))
    with pytest.raises(ParameterError, match="format None; expected 'supercav linear model 1'"):
        export.read_linear_model(other)
    with pytest.raises(ParameterError, match="no block 'vertical'.*lateral, longitudinal"):
        export.state_space(record, "vertical")
    with pytest.raises(ParameterError, match="expected a validation.linear.TrimAnalysis"):
        export.linear_model_record({})


def test_the_command_line_writes_the_file_and_refuses_a_bad_suffix(monkeypatch, tmp_path, capsys):
    # reference: exit codes 0 / 2 of margins_main; the file read back names the command that made it
    path = tmp_path / "m40.json"
    assert margins_cli.margins_main(["--cone-angle", "40", "--export", str(path)]) == 0
    assert "linear models written to" in capsys.readouterr().out
    record = export.read_linear_model(path)
    assert record["command"] == f"supercav margins --cone-angle 40 --export {path}"
    assert record["cone_angle_deg"] == pytest.approx(CONE, rel=1e-15) and record["kind"] == "vehicle"

    def no_analysis(*args, **kwargs):  # the suffix is checked before the (seconds-long) analysis
        raise AssertionError("analysed before the export suffix was checked")

    monkeypatch.setattr(margins_cli, "analyse", no_analysis)
    monkeypatch.setattr(margins_cli, "rig_analyse", no_analysis)
    assert margins_cli.margins_main(["--cone-angle", "40", "--export", str(tmp_path / "m.txt")]) == 2
    assert "--export: file" in capsys.readouterr().err
    assert margins_cli.margins_main(["--rig", "--export", str(tmp_path / "r.xlsx")]) == 2
    assert "has the suffix '.xlsx'" in capsys.readouterr().err


def test_the_export_message_names_the_blocks_written_in_each_form(monkeypatch, tmp_path, capsys):
    # reference: the record's own entries (<block>_A: state-space form; <block>_delay_A: exact-delay form); with the
    # gas balance the longitudinal block has no exact-delay form (docs/linearisation.md section 9), so the message
    # must not claim one (a review of 2026-12-14: it said "exact-delay and Pade state-space forms" regardless)
    record = {"longitudinal_A": 0, "lateral_A": 0, "lateral_delay_A": 0, "depth_modes_A": 0, "closed_loop_A": 0}
    monkeypatch.setattr(margins_cli, "linear_model_record", lambda *args, **kwargs: record)
    monkeypatch.setattr(margins_cli, "write_linear_model", lambda record, path: path)
    assert margins_cli._export(None, str(tmp_path / "m.npz"), "supercav margins") == 0
    out = capsys.readouterr().out
    assert "state-space forms, Pade delays: longitudinal, lateral, depth_modes;" in out
    assert "exact-delay forms: lateral;" in out


def test_with_the_gas_balance_only_the_state_space_form_is_written():
    # reference: docs/linearisation.md section 8 (the gas balance's memory is its cell chains, not one delay);
    # the lateral block does not see the gas and keeps its exact-delay form
    result = lin.analyse(lin.cached_analysis(CONE).trim, lin.DEFAULT_PADE_ORDER, gas="balance")
    record = export.linear_model_record(result)
    assert "longitudinal_delay_A" not in record and "lateral_delay_A" in record
    # the gas balance's cell chains make the eigenvalues ill-conditioned (removing the exactly decoupled lift chain
    # moves some by 1.2e-4 relative): the file's A is the analysis' without the removed rows and columns
    names = list(result.longitudinal.state_labels)
    keep = [names.index(name) for name in record["longitudinal_states"]]
    assert len(keep) == len(names) - lin.DEFAULT_PADE_ORDER
    np.testing.assert_array_equal(record["longitudinal_A"], np.asarray(result.longitudinal.A)[np.ix_(keep, keep)])
    assert record["gas"] == "balance" and math.isfinite(record["sigma"])
    assert isinstance(export.state_space(record, "longitudinal"), ct.StateSpace)


def test_the_exact_delay_response_is_the_printouts_loop_and_the_pade_plants_at_low_frequency(vehicle):
    # reference: validation.linear.delay_loop_response (the exact-delay loop the printed exact margins come from),
    # tolerance 1e-12 relative; and the Pade plant of the file below omega tau = 1 (order 6: the approximant's phase
    # error is ~(omega tau)^13 / 10^9 there), tolerance 1e-6 relative
    result, record = vehicle
    omega = np.array([0.3, 3.0, 20.0, 300.0])
    loop = np.array([complex(-(record["gain_K"] @ export.exact_delay_response(record, "longitudinal", 1j * w))[0, 0])
                     for w in omega])
    np.testing.assert_allclose(loop, lin.delay_loop_response(result, omega), rtol=1e-12)
    plant = export.state_space(record, "longitudinal")
    for w in (0.3, 3.0, 20.0):
        np.testing.assert_allclose(np.squeeze(export.exact_delay_response(record, "longitudinal", 1j * w)),
                                   np.squeeze(plant(1j * w)), rtol=1e-6)
    with pytest.raises(ParameterError, match="no exact-delay form of block 'rig_balance'"):
        export.exact_delay_response({"transit_time_s": 0.04}, "rig_balance", 1j)


def test_the_printed_effectiveness_and_the_depth_mode_plant_are_in_the_file(vehicle):
    # reference: validation.linear.analyse (dM_z/d delta_z = B_frozen[3] I_z, dF_y/d delta_z = B_frozen[1] m, the
    # printout's values) and depth_mode_plant (the printout's depth-mode loop); tolerances 1e-12 and 1e-9 relative
    result, record = vehicle
    frozen = record["longitudinal_delay_B_cavity_frozen"]
    assert record["moment_effectiveness_N_m_per_rad"] == pytest.approx(frozen[3, 0] * record["pitch_inertia_kg_m2"],
                                                                       rel=1e-12)
    assert record["force_effectiveness_N_per_rad"] == pytest.approx(frozen[1, 0] * record["mass_kg"], rel=1e-12)
    assert record["moment_effectiveness_N_m_per_rad"] == pytest.approx(result.moment_effectiveness, rel=1e-12)
    assert not np.allclose(frozen, record["longitudinal_delay_B"])  # B has the axis bend folded in (docs section 9)
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(record["depth_modes_A"])),
                               result.open_loop_depth_poles, rtol=1e-9)
    assert record["longitudinal_output_units"] == ["m", "m/s", "rad", "rad/s"]
    assert record["longitudinal_input_units"] == ["rad"]


def test_the_export_to_a_missing_folder_makes_it_and_says_so(vehicle, monkeypatch, tmp_path, capsys):
    # reference: --out of supercav simulate / build-fmu / rig and --figures make a missing folder (mkdir parents) and
    # refuse a path through a file before the run (supercav_fmu.checks.output_folder_problem, exit 2); --export now
    # does the same and says that it made the folder (until 2026-12-14 it made it without a word)
    monkeypatch.setattr(margins_cli, "linear_model_record", lambda *args, **kwargs: vehicle[1])
    target = tmp_path / "new" / "deeper" / "m.npz"
    assert margins_cli._export(None, str(target), "supercav margins") == 0
    out = capsys.readouterr().out
    assert target.is_file() and f"made the folder {target.parent}, which did not exist" in out, out
    assert margins_cli._export(None, str(target), "supercav margins") == 0  # the folder exists now: not said again
    assert "made the folder" not in capsys.readouterr().out


def test_an_export_path_through_a_file_or_onto_a_folder_is_refused_before_the_analysis(monkeypatch, tmp_path, capsys):
    # reference: exit 2 with a message naming the path and the parent that is a file, before the (seconds-long)
    # analysis, as --out's output_folder_problem (it failed after the analysis with "[Errno 17] File exists")
    def no_analysis(*args, **kwargs):
        raise AssertionError("analysed before the export path was checked")

    monkeypatch.setattr(margins_cli, "analyse", no_analysis)
    monkeypatch.setattr(margins_cli, "rig_analyse", no_analysis)
    blocker = tmp_path / "a_file"
    blocker.write_text("x")
    for argv in (["--cone-angle", "40"], ["--rig"]):
        assert margins_cli.margins_main([*argv, "--export", str(blocker / "m.npz")]) == 2
        err = capsys.readouterr().err
        assert f"--export {blocker / 'm.npz'}: {blocker} is a file, not a folder" in err, err
    folder = tmp_path / "folder.npz"
    folder.mkdir()
    assert margins_cli.margins_main(["--cone-angle", "40", "--export", str(folder)]) == 2
    assert f"--export {folder}: is a folder, not a file" in capsys.readouterr().err


def test_the_exported_forms_without_their_dead_states_have_the_unreduced_response(vehicle, rig):
    # reference: the unreduced Pade forms of validation.linear (analyse, rig_analyse: the interconnection of the core
    # with one Pade chain per delayed signal); tolerance 1e-9 relative on the frequency response (a removal of exactly
    # decoupled states changes it by round-off only). With cavity_axis_lift = current (the default) the delayed
    # cavitator lift enters nowhere (its column of the exact-delay E is zero), so its 6 Pade states are unobservable:
    # exactly those are removed, from every block
    result, record = vehicle
    results, rig_record = rig
    omega = np.array([0.1, 1.0, 10.0, 100.0, 300.0, 1000.0])
    pairs = [(record, "longitudinal", result.longitudinal), (record, "lateral", result.lateral)]
    pairs += [(rig_record, f"rig_{gas}", analysis.plant) for gas, analysis in results.items()]
    for file, block, unreduced in pairs:
        lift = "cavitator_lift_lateral" if block == "lateral" else "cavitator_lift_vertical"
        removed = [f"delay_{lift}_x[{k}]" for k in range(file["pade_order"])]
        assert file[f"{block}_removed_states"] == removed, block
        assert len(file[f"{block}_states"]) == len(unreduced.state_labels) - len(removed), block
        assert not set(removed) & set(file[f"{block}_states"]), block
        if f"{block}_delay_E" in file:  # the reason: the delayed lift's column of E is zero
            assert not np.any(file[f"{block}_delay_E"][:, file[f"{block}_delay_signals"].index(lift)]), block
        exported = export.state_space(file, block)
        for w in omega:
            np.testing.assert_allclose(exported(1j * w), unreduced(1j * w), rtol=1e-9, atol=0.0,
                                       err_msg=f"{block} at {w} rad/s")


def test_nothing_is_removed_when_the_delayed_lift_bends_the_cavity():
    # reference: cavity_axis_lift = section (docs/physics-cavity.md: each section's axis bent by the lift at its birth,
    # eq. 9), where the delayed lift enters the transom's cavity (its column of E is non-zero): no dead states
    from validation.margins_cli import PAPER_GAINS

    trim = lin.trim_point(CONE, {"cavity_axis_lift": 0}, PAPER_GAINS)
    record = export.linear_model_record(lin.analyse(trim, lin.DEFAULT_PADE_ORDER))
    assert "longitudinal_removed_states" not in record and "lateral_removed_states" not in record
    assert len(record["longitudinal_states"]) == 4 + 3 * lin.DEFAULT_PADE_ORDER


def test_dead_states_finds_both_kinds_exactly():
    # reference: the definition (a state read by no output and no other state; one driven by no input and no other
    # state); a coupling of 1e-300 is a coupling
    a = np.array([[-1.0, 0.0, 0.0, 0.0], [0.0, -2.0, 0.0, 0.0], [0.0, 0.0, -3.0, 0.0], [1.0, 0.0, 1e-300, -4.0]])
    b = np.array([[1.0], [0.0], [1.0], [0.0]])
    c = np.array([[1.0, 1.0, 0.0, 0.0]])
    # state 1: no input, nothing drives it (uncontrollable); state 3: driven, but no output and no state reads it
    # (unobservable); state 2 drives state 3 only, which nobody sees (unobservable with it)
    assert export.dead_states(a, b, c) == [1, 2, 3]
    assert export.dead_states(a, b, np.ones((1, 4))) == [1]
