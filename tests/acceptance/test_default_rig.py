"""The default assumed rig (tank_data/rig_assumptions.toml, since 2026-12-13): why it is the default, and its
linearised pitch mode against the tank's 4.6 Hz ([P] section 10).

Decision rule (docs/rig-runs.md section 21, stated in the file's header): the report's rig is an assumed rig whose
trims the model can describe, i.e. inside the planing law's domain: for each tank cone (40, 60, 120 deg) at each
towing speed (7, 8.5, 10 m/s) a restoring trim with the nose frustum dry, under the law "strip"
(``validation.strip_planing.in_domain_trims``, the criterion of section 20); among those the geometry nearest to the
earlier default (``tank_data/rig_assumptions_balanced_120mm.toml``), which meets it in 3 of the 9 cases. The
linearisation is verified at the default rig's lower-wall trim (8.5 m/s, 40 deg) by the same checks as at the
earlier rig's upper-wall trim (tests/rig_linear_checks.py). Nothing here is fitted to the 4.6 Hz: the frequencies
are predictions, and the strict xfail holds the disagreement.
"""

from __future__ import annotations

import pytest

import rig_linear_checks as checks
from validation import linear as lin
from validation import strip_planing as sp
from validation import tank_data

RICOCHET_FREQUENCY = 4.6  # [Hz] paper section 10
FREQUENCY_TOLERANCE = 0.092  # relative: one 50 frame/s video frame (0.02 s, section 2) per 0.217 s period
SPEED, CONE = 8.5, 40.0
STRIP_LAW = {"planing_model": 3}  # the law of the criterion (docs/rig-runs.md section 19)


def _cases_in_domain() -> int:
    return sum(bool(sp.in_domain_trims(speed, cone, STRIP_LAW)) for cone in sp.DOMAIN_CONES
               for speed in sp.DOMAIN_SPEEDS)


def test_the_default_rig_meets_the_domain_criterion_and_the_earlier_default_does_not():
    """The rule's premise, recomputed: the default rig has a restoring trim with the nose frustum dry in 9 of the 9
    cases; the earlier default in 3 (docs/rig-runs.md section 20's sweep table: pivot 0.60 m, 120 mm)."""
    assert tank_data.is_default_file("rig_assumptions", tank_data.selected_file("rig_assumptions"))
    assert _cases_in_domain() == 9
    earlier = tank_data.TANK_DATA_DIR / "rig_assumptions_balanced_120mm.toml"
    with tank_data.selected_files(rig_assumptions=earlier):
        assert _cases_in_domain() == 3


@pytest.fixture(scope="module")
def trim():
    return checks.cached_trim(SPEED, CONE, "lower",
                              "the default rig has a lower-wall trim at 8.5 m/s, 40 deg (docs/rig-runs.md section 21)")


@pytest.fixture(scope="module")
def core(trim):
    return lin.RigLinearisation(trim)


def test_the_lower_wall_trim_is_a_restoring_equilibrium(trim, core):
    """psi* = -1.082 deg (measured; 0.01 deg), tail on the lower wall. Re-measured on 2026-12-13 with the consistent
    k_tv 0.0735 (docs/rig-runs.md section 26); was -1.263 deg (-0.022044 rad) with k_tv 0.0971."""
    checks.assert_trim_is_a_restoring_equilibrium(trim, core, "lower")
    assert trim.pitch == pytest.approx(-0.018881, abs=2e-4)  # -1.082 deg [rad]


def test_the_jacobian_matches_forward_differences(core):
    checks.assert_jacobian_matches_forward_differences(core)


def test_the_quasi_steady_stiffness_matches_the_moment_curve(trim):
    checks.assert_quasi_steady_stiffness_matches_the_moment_curve(trim)


def test_the_static_gain_matches_two_nonlinear_trims(trim):
    checks.assert_static_gain_matches_two_nonlinear_trims(trim, SPEED, CONE, "lower")


def test_the_pitch_response_matches_the_nonlinear_rig():
    checks.assert_pitch_response_matches_the_nonlinear_rig(SPEED, CONE, "lower")


@pytest.mark.parametrize("speed, frozen_hz, gas_hz", [(7.0, 3.580, 2.527), (8.5, 3.060, 2.829), (10.0, 3.196, 3.089)])
def test_the_pitch_mode_about_the_lower_wall_trims(speed, frozen_hz, gas_hz):
    """The prediction (measured 2026-12-13; 0.5 %): the pitch mode at the 40 deg lower-wall trims, damped with p_c
    frozen (zeta 0.20 / 0.084 / 0.005) and growing with the gas in equilibrium (zeta -0.08 / -0.11 / -0.12), so
    the lower-wall planing is not steady with the model's gas balance at delta_z = 0 (docs/rig-runs.md section 21).
    Re-measured on 2026-12-13 with the consistent k_tv 0.0735 (docs/rig-runs.md section 26); with k_tv 0.0971 it
    was 3.885 / 3.138 / 3.268 Hz frozen (zeta 0.21 / 0.10 / 0.006) and 2.568 / 2.887 / 3.151 Hz with the gas in
    equilibrium (zeta -0.07 / -0.11 / -0.12)."""
    frozen = lin.cached_rig_analysis(speed, CONE, "lower")
    gas = lin.cached_rig_analysis(speed, CONE, "lower", gas="equilibrium")
    assert frozen.frequency == pytest.approx(frozen_hz, rel=0.005) and frozen.stable
    assert gas.frequency == pytest.approx(gas_hz, rel=0.005) and gas.damping < 0.0 and not gas.stable


@pytest.mark.xfail(strict=True, raises=AssertionError, reason="not reproduced (predicted, nothing fitted): the linearised pitch mode about "
                                       "the lower-wall trim at 8.5 m/s, 40 deg is at 3.06 Hz with p_c frozen "
                                       "(2.83 Hz with the gas in equilibrium), -33 % from 4.6 Hz; 3.1-3.6 Hz at "
                                       "7-10 m/s (the check linear/rig/<V>/40/pitch_mode_frequency; consistent "
                                       "k_tv 0.0735, docs/rig-runs.md section 26)")
def test_the_pitch_mode_is_at_the_tank_frequency():
    assert lin.cached_rig_analysis(SPEED, CONE, "lower").frequency == pytest.approx(RICOCHET_FREQUENCY,
                                                                                   rel=FREQUENCY_TOLERANCE)


def test_the_report_checks_the_lower_wall_trims_stability_and_tags_the_disagreement():
    """The linear part's check ``linear/rig/8.5/40/lower_wall_trim_stable`` ([P] section 10: steady lower-wall planing
    recorded): 0 here, because the pitch mode grows with the gas in equilibrium (measured +2.00 +/- 17.78j 1/s with
    the consistent k_tv 0.0735, docs/rig-runs.md section 26; +1.97 +/- 18.14j with k_tv 0.0971), and
    tagged "not reproduced"; the 8.5 m/s, 40 deg verifications are computed at this lower-wall trim."""
    from validation import report

    analyses = {(SPEED, CONE): lin.cached_rig_analysis(SPEED, CONE, "lower")}
    checks = {check.id: check for check in lin._rig_checks(analyses, lin.tank_ricochet_frequency())}
    stable = checks["linear/rig/8.5/40/lower_wall_trim_stable"]
    assert stable.value == 0.0 and "steady planing on the lower wall" in stable.source
    assert report.check_outcome({"id": stable.id, "status": stable.status, "note": stable.note}) == report.OUTCOME_NOT_REPRODUCED
    assert "linear/rig/8.5/40/upper_wall_trim_stable" not in checks
    assert "delays at DC" in checks["linear/rig/8.5/40/quasi_steady_stiffness"].note


def test_margins_rig_analyses_the_trim_the_report_analyses(capsys):
    """``supercav margins --rig`` without ``--contact`` takes the report's trim (the first statically restoring one of
    the upper-wall, lower-wall and free trims): here the lower-wall one at -1.082 deg (it asked for an upper-wall trim, which this rig has not, before);
    ``--contact upper`` names what was found. Trim and frequency re-measured on 2026-12-13 with the consistent k_tv
    0.0735 (docs/rig-runs.md section 26); they were -1.263 deg and 3.138 Hz with k_tv 0.0971."""
    from supercav_fmu.cli import main

    assert main(["margins", "--rig", "--speed", "8.5", "--cone-angle", "40"]) == 0
    out = capsys.readouterr().out
    assert "tail on the lower wall" in out and "-1.0818" in out and "3.060 Hz (p_c frozen)" in out
    assert main(["margins", "--rig", "--speed", "8.5", "--cone-angle", "40", "--contact", "upper"]) == 2
    assert "equilibria found: -1.082 deg (lower)" in capsys.readouterr().err  # errors on stderr since 2026-12-13


def test_margins_rig_names_the_selected_rig_file(capsys):
    """The header of ``supercav margins --rig`` names the rig file it used (it always printed
    tank_data/rig_assumptions.toml, also with another file selected)."""
    from supercav_fmu.cli import main

    earlier = tank_data.TANK_DATA_DIR / "rig_assumptions_balanced_120mm.toml"
    with tank_data.selected_files(rig_assumptions=earlier):
        assert main(["margins", "--rig", "--speed", "8.5", "--cone-angle", "40"]) == 0
    out = capsys.readouterr().out
    assert "ASSUMED rig of tank_data/rig_assumptions_balanced_120mm.toml)" in out and "tail on the upper wall" in out
