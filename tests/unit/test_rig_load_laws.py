"""The rig's pitch mode against the selectable load laws (``validation.rig_load_laws``, docs/rig-runs.md section 27),
and the report's choice of trim (``linear.rig_point_trim``).

What is verified (references: the report's check ``linear/rig/<V>/40/pitch_mode_frequency``, 3.580 / 3.060 /
3.196 Hz at 7 / 8.5 / 10 m/s measured 2026-12-13, docs/rig-runs.md sections 24 and 26; the default rig,
``tank_data/rig_assumptions.toml``, ALL ASSUMED; nothing of it is a paper value):

* the report's trim is the first statically restoring one: with the law "strip" the default rig has an upper-wall
  equilibrium at -4.85 deg whose pivot stiffness is +212 1/s^2 (it diverges), and until 2026-12-13 the 40 deg, 8.5 m/s
  point analysed it; now its restoring lower-wall trim (-1.09 deg, k -1206 1/s^2); with the report's law the choice
  is the same as before (the lower-wall trim, 3.060 Hz within 0.5 %);
* the variants at 8.5 m/s, each value measured 2026-12-13 with a tolerance of 1 % (the linearisation's finite
  differences and the trim solver move them by far less): the report's 3.060 Hz; planing in the unsteady impulse
  form 3.127 Hz; the law "strip" 3.090 Hz; the cavity axis with the per-section memory 3.627 Hz; none of them 4.6 Hz;
* the fin relations change nothing at the rig's trims: the horizontal fins lie inside the cavity there (no fin
  force at the 8.5 m/s trim), so every fin variant gives the report's frequency to 1e-9;
* an unknown variant is refused by name with the valid ones.
"""

from __future__ import annotations

import math

import pytest

from supercav_fmu.checks import ParameterError
from validation import linear, rig_load_laws


def test_the_report_trim_is_the_first_restoring_one():
    strip = linear.rig_point_trim(8.5, 40.0, overrides={"planing_model": 3})
    assert strip.contact == "lower" and strip.stiffness < 0.0
    assert math.degrees(strip.pitch) == pytest.approx(-1.09, abs=0.01)
    upper = linear.rig_trim_point(8.5, 40.0, "upper", overrides={"planing_model": 3})
    assert math.degrees(upper.pitch) == pytest.approx(-4.85, abs=0.01) and upper.stiffness > 0.0  # what it was
    report = linear.rig_point_trim(8.5, 40.0)
    assert report.contact == "lower" and linear.rig_analyse(report).frequency == pytest.approx(3.060, rel=5e-3)


@pytest.mark.parametrize("variant, frequency", [
    ("report", 3.060), ("planing unsteady", 3.127), ("planing strip", 3.090), ("axis memory", 3.627)])
def test_each_law_at_8_5_m_s(variant, frequency):
    row = rig_load_laws.law_point(variant, 8.5)
    assert row["contact"] == "lower" and row["problem"] == ""
    assert row["frequency_hz"] == pytest.approx(frequency, rel=0.01)
    assert row["frequency_hz"] < 0.9 * 4.6


def test_the_fin_laws_do_not_act_at_the_trims():
    from supercav_fmu.simulation import Simulation
    from validation.rig import rig_inputs, rig_parameters
    from validation.tank_data import load_rig_assumptions, load_tank_test

    rig, tank = load_rig_assumptions(), load_tank_test()
    trim = linear.rig_point_trim(8.5, 40.0)
    sim = Simulation.from_parameters(rig_parameters(rig, tank, start_pitch_deg=math.degrees(trim.pitch),
                                                    towing_speed=8.5))
    sim.set_inputs(rig_inputs(rig, tank, cone_angle_deg=40.0))
    sim.initialize()
    outputs = sim.outputs()
    assert outputs["fin_force_normal"] == 0.0 and outputs["fin_force_side"] == 0.0
    assert outputs["planing_force"] > 1.0  # the tail planes on the wall [N]
    report = rig_load_laws.law_point("report", 8.5)["frequency_hz"]
    for variant in ("fins Dzielski-Kurdila", "fins free-streamline", "fins wetted"):
        assert rig_load_laws.law_point(variant, 8.5)["frequency_hz"] == pytest.approx(report, rel=1e-9), variant


def test_an_unknown_load_law_variant_is_refused():
    with pytest.raises(ParameterError, match=r"variant = 'stiffer walls' is not one of \['report', "):
        rig_load_laws.law_point("stiffer walls", 8.5)
