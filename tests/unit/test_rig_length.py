"""The length rule of ``validation.rig_length`` (docs/rig-runs.md section 25): a sensitivity of the ASSUMED rig.

What is verified (references: ``tank_data/rig_assumptions.toml``, the default rig, ALL ASSUMED; the report's check
``linear/rig/8.5/40/pitch_mode_frequency``, 3.060 Hz measured 2026-12-13 with the consistent twin-vortex fit,
docs/rig-runs.md sections 24-26; 3.138 Hz with k_tv 0.0971):

* at the default 1.2 m the rule gives the default rig's parameters (stations exact; mass to 0.01 kg, the file's
  rounding; inertia about the mass centre to 0.001 kg m^2, the file's 0.969 about the pivot being rounded);
* at another length the stations scale, the fins stay at the tail, the diameters and fins do not change, the mass
  follows the body's volume and the inertia 0.060 m L^2;
* a length outside 0.5-2 m is refused with its name, value and range;
* at 1.2 m, 8.5 m/s the sweep's point is the report's: the lower-wall trim and its pitch mode within 0.5 % of 3.060 Hz,
  the zero-delay probe of 4.435 Hz and the inertia scan's 3.346 Hz at x 0.294 (section 24; 0.5 %: the inertia's
  rounding in the file moves them by about 0.01 %);
* the command line refuses a length out of range with the range.
"""

from __future__ import annotations

import math

import pytest

from supercav_fmu.checks import ParameterError
from validation import rig as rig_module
from validation import rig_length
from validation.tank_data import load_rig_assumptions, load_tank_test


def test_the_rule_at_the_default_length_is_the_default_rig():
    default = rig_module.rig_parameters(load_rig_assumptions(), load_tank_test(), start_pitch_deg=0.0,
                                        towing_speed=8.5)
    rule = rig_length.length_rig_overrides(1.2)
    for name in ("body_length", "pivot_station", "x_cg", "fin_station"):
        assert rule[name] == pytest.approx(default[name], abs=1e-12), name
    assert rule["mass"] == pytest.approx(default["mass"], abs=0.01)
    assert rule["inertia_y"] == pytest.approx(default["inertia_y"], abs=1e-3)
    assert rule["planing_model"] == 0


def test_other_lengths_scale_the_stations_and_keep_the_section():
    short, default = rig_length.length_rig_overrides(0.8), rig_length.length_rig_overrides(1.2)
    assert short["pivot_station"] == pytest.approx(0.55 * 0.8 / 1.2)
    assert short["x_cg"] == pytest.approx(0.40)
    assert short["fin_station"] == pytest.approx(0.8 - 0.0075)  # trailing edge at the end, 10 mm chord
    assert short["inertia_x"] / short["mass"] == pytest.approx(default["inertia_x"] / default["mass"])  # same body
    # volume: the 0.3 L frustum from 50 to 100 mm, then the cylinder; both scale with L at a fixed section
    assert short["mass"] == pytest.approx(default["mass"] * 0.8 / 1.2, rel=1e-9)
    assert short["inertia_y"] == pytest.approx(default["inertia_y"] * (0.8 / 1.2) ** 3, rel=1e-9)
    assert rig_length.length_rig_overrides(1.0, planing_model=3)["planing_model"] == 3


@pytest.mark.parametrize("length", [0.3, 2.5, math.nan])
def test_a_length_out_of_range_is_refused_by_name(length):
    with pytest.raises(ParameterError, match=r"model_length = .*valid range \[0.5, 2\]"):
        rig_length.length_rig_overrides(length)


def test_the_default_length_reproduces_the_report_point():
    row = rig_length.length_point(1.2, 8.5)
    assert row["contact"] == "lower" and not row["problem"]
    assert row["frequency_hz"] == pytest.approx(3.060, rel=0.005)
    assert row["transit_time_s"] == pytest.approx(0.14, abs=0.01)  # docs/rig-runs.md section 24: 0.14 s at 8.5 m/s
    assert row["frequency_no_delay_hz"] == pytest.approx(4.435, rel=0.005)
    # section 24: over x 0.02-2 of the inertia at most 3.346 Hz, at x 0.29
    assert row["frequency_max_over_inertia_hz"] == pytest.approx(3.346, rel=0.005)
    assert row["inertia_factor_at_max"] == pytest.approx(0.294, rel=0.01)
    assert "L = 1.20 m, V = 8.5 m/s: lower trim" in rig_length.format_row(row)


def test_the_command_line_refuses_a_length_out_of_range(capsys):
    with pytest.raises(SystemExit) as stop:
        rig_length.main(["--lengths", "1.2", "3.0", "--no-domain", "--no-inertia-scan"])
    assert stop.value.code == 2
    assert "--lengths = 3.0 is outside the valid range [0.5, 2] m" in capsys.readouterr().err
