"""The rule of ``validation.vented_rig`` (docs/rig-runs.md section 29): an assumed rig inside the planing law's domain
with the tank cavity vented.

What is verified (references: ``tank_data/rig_assumptions.toml``, ALL ASSUMED; ``validation.rig_length``'s rule; no paper
value):

* at 1.2 m, pivot fraction 0.55 / 1.2 and 100 mm the rule's parameters are the default rig's (stations exact, mass to
  0.01 kg, inertia 1e-3 kg m^2), vented and with the law "strip";
* at another length the pivot scales with it (off the mass centre, at half the length), the fins stay at the tail,
  the mass is 1321.70 kg/m^3 times the body's volume and the inertia 0.060 m L^2;
* the grid's default index and the fallback's speeds are the docstring's;
* the choice: the nearest geometry in grid steps meeting all nine cases (ties: the longer model, the larger
  diameter, the pivot further aft); else the fallback's six at 8.5 and 10 m/s; else none (synthetic rows);
* the candidate's predictions at 40 deg, 8.5 m/s (measured 2026-12-13, docs/rig-runs.md section 29): the transom
  law's upper-wall trim and its pitch mode, and the ricochet of the run from 0 deg;
* why the candidate's runs under law "strip" stop (the pitch-moment budget of its 40 deg, 8.5 m/s run, measured
  2026-12-13): the frustum's share of the strip load cancels the cylinder's restoring moment;
* an out-of-range pivot fraction is refused with its range.
"""

from __future__ import annotations

import pytest

from supercav_fmu.checks import ParameterError
from validation import rig as rig_module
from validation import vented_rig
from validation.tank_data import load_rig_assumptions, load_tank_test


def test_the_rule_at_the_default_geometry_is_the_default_rig_vented():
    default = rig_module.rig_parameters(load_rig_assumptions(), load_tank_test(), start_pitch_deg=0.0,
                                        towing_speed=8.5)
    rule = vented_rig.vented_rig_overrides(1.2, 0.55 / 1.2, 0.100)
    for name in ("body_length", "pivot_station", "x_cg", "fin_station", "body_diameter"):
        assert rule[name] == pytest.approx(default[name], abs=1e-12), name
    assert rule["mass"] == pytest.approx(default["mass"], abs=0.01)
    assert rule["inertia_y"] == pytest.approx(default["inertia_y"], abs=1e-3)
    assert rule["cavity_pressure_mode"] == 3 and rule["planing_model"] == 3


def test_the_grid_and_the_fallback_are_the_rules():
    # the docstring's grid: the default (1.2 m, 0.55 m, 100 mm) at DEFAULT_INDEX; the fallback keeps 8.5 and 10 m/s
    i, j, k = vented_rig.DEFAULT_INDEX
    assert vented_rig.LENGTHS[i] == 1.2 and vented_rig.PIVOT_FRACTIONS[j] * 1.2 == pytest.approx(0.55)
    assert vented_rig.DIAMETERS[k] == 0.100
    assert [f * 1.2 for f in vented_rig.PIVOT_FRACTIONS] == pytest.approx([0.60, 0.55, 0.50, 0.45])
    assert vented_rig.FALLBACK_SPEEDS == (8.5, 10.0)


def test_the_rule_scales_the_pivot_and_the_mass():
    # a pivot off the mass centre (0.4 of the length against the mass centre at half), so that the two cannot swap
    # unnoticed; the fins at the tail (trailing edge at the model end: quarter chord 7.5 mm ahead of it for the
    # 10 mm chord); mass = the section 5 vehicle's 1321.70 kg/m^3 (strip_planing.RIG_DENSITY) x the body's volume
    # (rig_geometry.model_volume), I = 0.060 m L^2 (1e-12)
    import dataclasses

    from validation.rig_geometry import model_volume

    short = vented_rig.vented_rig_overrides(0.8, 0.4, 0.080)
    assert short["pivot_station"] == pytest.approx(0.32) and short["x_cg"] == pytest.approx(0.4)
    assert short["body_length"] == 0.8 and short["body_diameter"] == 0.080
    assert short["fin_station"] == pytest.approx(0.8 - 0.0075, abs=1e-12)
    body = dataclasses.replace(load_rig_assumptions(), model_length=0.8, body_diameter=0.080)
    assert short["mass"] == pytest.approx(1321.7019495520717 * model_volume(body), rel=1e-12)
    assert short["inertia_y"] == pytest.approx(0.060 * short["mass"] * 0.8 ** 2, rel=1e-12)


def _row(index, met, fallback):
    i, j, k = index
    return {"index": index, "length_m": vented_rig.LENGTHS[i], "pivot_m": vented_rig.PIVOT_FRACTIONS[j],
            "diameter_m": vented_rig.DIAMETERS[k], "cases_met": met, "fallback_cases_met": fallback}


def test_the_choice():
    near_full, far_full = _row((5, 1, 1), 9, 6), _row((0, 3, 2), 9, 6)
    assert vented_rig.choose([far_full, near_full]) == (near_full, "all nine")
    tie_long, tie_short = _row((6, 2, 1), 9, 6), _row((5, 1, 1), 9, 6)  # both one step from the default
    assert vented_rig.choose([tie_short, tie_long])[0] is tie_long
    # ties at the same length: the larger diameter, then the pivot further aft (a larger fraction)
    wide, narrow = _row((6, 1, 0), 9, 6), _row((6, 1, 2), 9, 6)
    assert vented_rig.choose([narrow, wide])[0] is wide
    aft, fore = _row((6, 0, 1), 9, 6), _row((6, 2, 1), 9, 6)
    assert vented_rig.choose([fore, aft])[0] is aft
    partial = _row((2, 1, 1), 8, 6)
    assert vented_rig.choose([partial, _row((6, 1, 1), 4, 4)]) == (partial, "fallback")
    assert vented_rig.choose([_row((6, 1, 1), 4, 4)]) == (None, "none")


def test_a_pivot_outside_the_body_is_refused():
    with pytest.raises(ParameterError, match=r"pivot_fraction = 1.5 is outside the valid range \[0.1, 0.9\]"):
        vented_rig.vented_rig_overrides(1.0, 1.5, 0.1)


def test_the_candidate_predictions_at_8_5_m_s():
    # measured 2026-12-13 on the sweep's choice (0.9 m, pivot 0.45 m, 80 mm, vented; docs/rig-runs.md section 29):
    # with the report's planing law the 40 deg point's trim is on the upper wall at -3.49 deg, pitch mode 3.621 Hz
    # growing (zeta -0.257); the run from 0 deg is a ricochet at 2.657 Hz by the spectrum (1 %, the estimator's
    # resolution over the 3.5 s window is finer)
    from validation import regimes
    from validation.strip_planing import domain_rig_runs

    overrides = vented_rig.vented_rig_overrides(0.9, 0.5, 0.080)
    (trim,) = vented_rig.candidate_trims(overrides, cones=(40.0,), speeds=(8.5,))
    assert trim["contact"] == "upper" and trim["pitch_deg"] == pytest.approx(-3.49, abs=0.01)
    assert trim["frequency_hz"] == pytest.approx(3.621, rel=0.01) and trim["damping"] < 0.0
    (run,) = domain_rig_runs(planing_model=0, cavity_pressure_mode=3, overrides=overrides, start_pitches=(0.0,),
                             speeds=(8.5,), cones=(40.0,))
    assert run["regime"] == regimes.RICOCHET and run["frequency_hz"] == pytest.approx(2.657, rel=0.01)


def test_the_strip_runs_stop_because_the_frustum_cancels_the_tails_moment():
    # measured 2026-12-13 (docs/rig-runs.md section 29, "Why law strip's runs stop"), the candidate's 40 deg run at
    # 8.5 m/s from 0 deg; moments about the pivot, positive nose-up. With law "strip", at 0.20 s (pitch -9.05 deg,
    # upper wall): the steady probe's frustum share is -3.45 N m against the cylinder's +3.31 N m, the model's strip
    # planing moment only +0.49 N m (it was +7.97 at 0.16 s) and the total -1.42 N m (the cavitator's -3.88 wins over
    # the fins' +1.97); the run stops by 0.25 s with the transom a body diameter into the wall. With the transom law,
    # at the same time the planing moment is +8.50 N m, the total +4.93 N m, and the run goes on (tolerance 0.05 N m
    # on each measured moment, 0.05 deg on the pitch). Re-measured 2026-12-14 with the time loop of stage-aged sections and the new
    # section's lift at the step's end (docs/vehicle.md "The step of the section 7 runs"): -9.12 deg, frustum -3.51,
    # cylinder +3.30, strip planing +0.43 (+7.98 at 0.16 s), total -1.47, cavitator -3.89 N m; transom law +8.47 and
    # +4.88 N m; the same story
    overrides = vented_rig.vented_rig_overrides(0.9, 0.5, 0.080)
    strip = {row["time"]: row for row in vented_rig.pivot_moment_budget(overrides, 3)}
    at = strip[0.20]
    assert at["contact"] == 2 and at["pitch_deg"] == pytest.approx(-9.12, abs=0.05)
    assert at["upper_frustum_Nm"] == pytest.approx(-3.51, abs=0.05)
    assert at["upper_cylinder_Nm"] == pytest.approx(3.30, abs=0.05)
    assert at["planing_Nm"] == pytest.approx(0.43, abs=0.05)
    assert strip[0.16]["planing_Nm"] == pytest.approx(7.98, abs=0.05)
    assert at["total_Nm"] == pytest.approx(-1.47, abs=0.05) and at["cavitator_Nm"] == pytest.approx(-3.89, abs=0.05)
    assert "into the cavity wall (more than the body diameter)" in strip[0.25]["stop"]
    transom = {row["time"]: row for row in vented_rig.pivot_moment_budget(overrides, 0)}
    assert transom[0.20]["planing_Nm"] == pytest.approx(8.47, abs=0.05)
    assert transom[0.20]["total_Nm"] == pytest.approx(4.88, abs=0.05) and "stop" not in transom[0.25]


def test_the_budget_needs_a_candidate(capsys):
    with pytest.raises(SystemExit) as exit_info:
        vented_rig.main(["--budget"])
    assert exit_info.value.code == 2
    assert "--budget needs --candidate LENGTH PIVOT_FRACTION DIAMETER" in capsys.readouterr().err


def test_the_candidates_frustum_dry_window_in_its_steady_vented_cavity():
    # measured 2026-12-13 (docs/rig-runs.md section 29): at 40 deg, 8.5 m/s, scanned every 0.5 deg with the transom law,
    # the nose frustum is dry from -5.0 to +3.5 deg, the tail on the upper wall at and below -3.5 deg and on the lower
    # wall at and above -1.5 deg (exact on the scan's grid); the transom law's limit cycle reaches -9.3 deg, outside it
    rows = vented_rig.frustum_dry_window(vented_rig.vented_rig_overrides(0.9, 0.5, 0.080))
    assert vented_rig.dry_window_text(rows) == ("frustum dry from -5 to +3.5 deg; the tail on the upper wall at and "
                                                "below -3.5 deg, on the lower wall at and above -1.5 deg")
    by_pitch = {row["pitch_deg"]: row for row in rows}
    assert by_pitch[-5.5]["frustum_wetted"] and by_pitch[4.0]["frustum_wetted"]
    assert by_pitch[-2.5]["contact"] == 0  # between the walls
