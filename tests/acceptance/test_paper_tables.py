"""Acceptance: the paper's Tables 1 and 2 and the numbers of its text, one test per published value.

Reference: Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone
cavitators" (``shared/seed/000_0d79225a8f5f3f9b.txt``). The published values are written inline
below, with their table / section; the model computes everything from its formulas.

Case of Table 2 ([P] section 5): D_n^(e) = 70 mm, V = 120 m/s, sigma = 0.02, rho = 1000 kg/m^3,
nu = 1e-6 m^2/s, skin friction Prandtl-Schlichting on the cone generatrix.

Tolerances: Table 1 c_x0, c_y0^delta +/- 0.001, gamma +/- 0.0005 (absolute); D_n +/- 0.05 mm;
F_nx +/- 1 %; beta_cr +/- 0.01 deg; crossover +/- 0.1 deg; +41.5 % and x4.4 within 1 % relative;
L_c +/- 0.5 % (set after seeing the result, test_text_cavity_length).

Known and documented (docs/physics-cavitator.md):
* Table 1, c_y0^delta: reproduced only with the sign of eq. (2)'s cubic term corrected (-2.05e-7).
* Table 2, disk column (23.165 kN): the model (eq. 13's 0.8275, no friction on a disk) gives
  23.388 kN, +0.96 %: inside the 1 % tolerance but with a small margin; the printed value matches the
  classical 0.82 (1 + sigma) to 0.05 %. The 1 % is the validation plan's (validation/tables.py
  TOLERANCES); whether it was fixed before this result was seen is not recorded.
* Table 2, cone columns: all within 1 %, systematically low (-0.85 % at 30 deg to -0.08 % at
  150 deg): the paper's friction term is about 14 % larger than the flat-plate formulas give.
"""

from __future__ import annotations

import math

import pytest

from supercav_fmu import cavitator as cav
from supercav_fmu import cavity_steady
from supercav_fmu.water import Water

WATER = Water(density=1000.0, kinematic_viscosity=1.0e-6)  # [P] section 5 case (nu: ASSUMPTION 20 degC)
EQUIVALENT_DISK_DIAMETER = 0.070  # D_n^(e) [m], [P] section 5
SPEED = 120.0  # [m/s], [P] section 5
SIGMA = 0.02  # [1], [P] section 5

BETAS = (30.0, 40.0, 60.0, 80.0, 90.0, 120.0, 150.0, 180.0)
# Table 1 of [P]: gamma (eq. 5), c_x0 (eq. 13), c_y0^delta (eq. 2)
TABLE1_GAMMA = (2.4072, 1.9851, 1.5710, 1.3588, 1.2865, 1.1399, 1.0531, 1.0000)
TABLE1_C_X0 = (0.1428, 0.2100, 0.3353, 0.4482, 0.5000, 0.6369, 0.7461, 0.8275)
TABLE1_C_Y0_DELTA = (1.119, 0.874, 0.449, 0.102, -0.044, -0.393, -0.631, -0.783)
# Table 2 of [P]: D_n [mm] and F_nx [kN] (eq. 11)
TABLE2_D_N_MM = (168.52, 138.95, 109.97, 95.12, 90.05, 79.79, 73.72, 70.00)
TABLE2_F_NX_KN = (25.113, 24.346, 23.840, 23.672, 23.622, 23.550, 23.515, 23.165)


def _cases(values):
    return [pytest.param(beta, value, id=f"beta={beta:g}") for beta, value in zip(BETAS, values)]


@pytest.mark.parametrize("beta_deg, reference", _cases(TABLE1_GAMMA))
def test_table1_gamma(beta_deg, reference):
    """Table 1, gamma = sqrt(0.8275 / c_x0), eq. (5); tolerance +/- 0.0005."""
    assert cav.equivalent_disk_ratio(math.radians(beta_deg)) == pytest.approx(reference, abs=0.0005)


@pytest.mark.parametrize("beta_deg, reference", _cases(TABLE1_C_X0))
def test_table1_c_x0(beta_deg, reference):
    """Table 1, c_x0, eq. (13); tolerance +/- 0.001."""
    assert cav.drag_coefficient_zero_sigma(math.radians(beta_deg)) == pytest.approx(reference, abs=0.001)


@pytest.mark.parametrize("beta_deg, reference", [
    *_cases(TABLE1_C_Y0_DELTA)[:-1],
    pytest.param(180.0, TABLE1_C_Y0_DELTA[-1], id="beta=180-by-construction")])
def test_table1_c_y0_delta(beta_deg, reference):
    """Table 1, c_y0^delta [1/rad], eq. (2) (sign-corrected cubic); tolerance +/- 0.001. Calibrated: the cubic
    term's sign was chosen on this table and on beta_cr (docs/physics-cavitator.md section 2); the coefficients are
    the paper's, so the other columns check their transcription and evaluation.
    beta = 180 holds by construction: the model's disk slope is the section 2 value -0.783, which is also
    Table 1's disk entry (test_table1_disk_lift_slope_is_the_section2_constant)."""
    assert cav.lift_slope_zero_sigma(math.radians(beta_deg)) == pytest.approx(reference, abs=0.001)


def test_table1_disk_lift_slope_is_the_section2_constant():
    """By construction, not computed by eq. (2): the model's disk c_y0^delta is the section 2 value
    -0.783 (cavitator.DISK_LIFT_SLOPE_ZERO_SIGMA, docs/physics-cavitator.md section 3), Table 1's disk
    entry. Eq. (2) itself (sign-corrected cubic) at 180 deg: -2.05e-7 180^3 + 1.355e-4 180^2
    - 3.325e-2 180 + 2 = -0.79036 (hand arithmetic; docs: -0.7904), tolerance 5e-6 (round-off); that is
    0.0074 from Table 1, outside its +/- 0.001, so the model's choice of the constant is what passes."""
    assert cav.lift_slope_zero_sigma(math.pi) == cav.DISK_LIFT_SLOPE_ZERO_SIGMA == -0.783
    assert float(cav._lift_slope_cubic(180.0)) == pytest.approx(-0.79036, abs=5e-6)
    assert abs(float(cav._lift_slope_cubic(180.0)) - TABLE1_C_Y0_DELTA[-1]) > 0.001


@pytest.mark.parametrize("beta_deg, reference", _cases(TABLE2_D_N_MM))
def test_table2_base_diameter(beta_deg, reference):
    """Table 2, D_n = gamma D_n^(e) [mm], eq. (5); tolerance +/- 0.05 mm."""
    diameter = cav.base_diameter_for_equivalent_disk(EQUIVALENT_DISK_DIAMETER, math.radians(beta_deg))
    assert diameter * 1e3 == pytest.approx(reference, abs=0.05)


@pytest.mark.parametrize("beta_deg, reference", _cases(TABLE2_F_NX_KN))
def test_table2_drag(beta_deg, reference):
    """Table 2, F_nx [kN], eq. (11) with Prandtl-Schlichting c_f on the generatrix; tolerance 1 %."""
    beta = math.radians(beta_deg)
    diameter = cav.base_diameter_for_equivalent_disk(EQUIVALENT_DISK_DIAMETER, beta)
    drag = cav.cavitator_drag_zero_rotation(diameter, beta, SPEED, SIGMA, WATER)
    assert drag.total / 1e3 == pytest.approx(reference, rel=0.01)


def test_text_critical_cone_angle():
    """Section 3: c_y0^delta = 0 at beta_cr = 86.85 deg (root of eq. 2); tolerance +/- 0.01 deg.

    Calibrated, not predicted: the sign of eq. (2)'s cubic term was chosen on Table 1 and on this value
    (docs/physics-cavitator.md section 2; with the printed + sign the cubic has no real root in 30-180 deg,
    c_y0^delta > 0 throughout: its roots are -862 deg and a complex pair), so the check
    confirms that choice and the root finder (the report's text/beta_critical is tagged calibrated)."""
    assert math.degrees(cav.critical_cone_angle()) == pytest.approx(86.85, abs=0.01)


def test_text_disk_efficiency_by_construction():
    """Section 4: |mu| = 0.946 for the disk (eq. 15); tolerance +/- 0.0005 (3 printed decimals).
    By construction: |mu_disk| = 0.783 / 0.8275 (the section 2 constant over eq. (13) at 180 deg, exactly
    0.8275), test_table1_disk_lift_slope_is_the_section2_constant; with eq. (2)'s -0.79036 it would be
    0.79036 / 0.8275 = 0.9551. The derived 65.4 deg, +41.5 % and x4.4 below are calibrated, not genuine
    predictions: the disk's 0.783 was preferred to the cubic's 0.7904 with them among the evidence (with 0.955 the
    crossover is 65.28 deg, outside its +/- 0.1 deg; docs/physics-cavitator.md section 3; the report's basis
    validation.tables._DISK_VALUE_CHOSEN). They still check eq. (13), the cubic at 40 / 60 deg and the root finder."""
    assert abs(cav.efficiency(math.pi)) == pytest.approx(0.946, abs=0.0005)
    assert abs(cav.efficiency(math.pi)) == pytest.approx(-cav.DISK_LIFT_SLOPE_ZERO_SIGMA / 0.8275, rel=1e-12)


def test_text_efficiency_crossover():
    """Section 4 and Conclusions: cones beat the equivalent disk for beta_n < 65.4 deg; +/- 0.1 deg.
    Calibrated: the disk value 0.783 was chosen with this number among the evidence (test above)."""
    assert math.degrees(cav.efficiency_crossover_angle()) == pytest.approx(65.4, abs=0.1)


def test_text_efficiency_gain_60():
    """Section 4: at beta_n = 60 deg the efficiency is higher by 41.5 %; within 1 % (relative).
    Calibrated: the disk value 0.783 was chosen with this number among the evidence (with 0.955: +40.1 %)."""
    gain_percent = 100.0 * (cav.efficiency_relative_to_disk(math.radians(60.0)) - 1.0)
    assert gain_percent == pytest.approx(41.5, rel=0.01)


def test_text_efficiency_ratio_40():
    """Section 4: at beta_n = 40 deg the efficiency is 4.4 times higher; within 1 % (relative).
    Calibrated: the disk value 0.783 was chosen with this number among the evidence (with 0.955: x4.355)."""
    assert cav.efficiency_relative_to_disk(math.radians(40.0)) == pytest.approx(4.4, rel=0.01)


def test_text_cavity_length():
    """Section 5: L_c = 6.565 m at sigma = 0.02 for the 70 mm disk; tolerance 0.5 % (relative).

    L_c is the closure of the composite profile (6)+(7) (cavity_steady.closure_length). The tolerance
    selects that definition: it was 1.5 % until 2026-12-12 and was set on 2026-12-12 after seeing the result (+0.16 %): it still rejects eq. (4)'s L_c (6.368 m, -3.0 %), the other candidate definition, by six tolerances."""
    length = cavity_steady.closure_length(EQUIVALENT_DISK_DIAMETER, math.pi, SIGMA)
    assert float(length) == pytest.approx(6.565, rel=0.005)


def test_validation_part_reports_every_check_as_pass():
    """The ``tables`` part of ``python -m validation`` computes the same values; all its checks pass
    (each with the tolerance and source listed above)."""
    from validation import tables

    checks = tables.all_checks()
    ids = {check.id for check in checks}
    for beta in BETAS:
        for prefix in ("table1/gamma", "table1/c_x0", "table1/c_y0_delta", "table2/D_n", "table2/F_nx"):
            assert f"{prefix}/{beta:g}" in ids
    failed = [f"{c.id}: {c.value:.6g} vs {c.reference:.6g} {c.unit}" for c in checks if not c.passed]
    assert not failed, "\n".join(failed)


# Table 3 of [P] (section 6): balanced delta_z*, psi* [deg]; and the numbers of the text with their places.
TABLE3_DELTA_Z_DEG = (0.1008, 0.8356, 3.8168, 24.6956, -65.1021, -9.7079, -7.1789, -5.7742)
TABLE3_PSI_DEG = (0.6282, 0.5377, 0.4734, 0.4601, 0.4621, 0.4083, 0.3891, 0.3725)
TEXT_NUMBERS = {  # name in validation.paper_reference: (printed value, unit, place that must be named)
    "CRITICAL_CONE_ANGLE_DEG": (86.85, "deg", "section 3"),
    "WEDGE_CRITICAL_ANGLE_DEG": (101.17, "deg", "section 3"),
    "DISK_EFFICIENCY": (0.946, "1/rad", "section 4"),
    "EFFICIENCY_CROSSOVER_DEG": (65.4, "deg", "section 4"),
    "EFFICIENCY_GAIN_60_PERCENT": (41.5, "%", "section 4"),
    "EFFICIENCY_RATIO_40": (4.4, "1", "section 4"),
    "CAVITY_LENGTH_M": (6.565, "m", "section 5"),
    "GAS_SUPPLY_L_PER_S": (72.125, "l/s", "section 5"),
    "SURFACE_DISTANCE_40_M": (416.0, "m", "section 8"),
    "SURFACE_DISTANCE_60_M": (474.0, "m", "section 8"),
    "RICOCHET_FREQUENCY_HZ": (4.6, "Hz", "section 10"),
}


@pytest.mark.parametrize("name, printed, place", [
    ("TABLE1_GAMMA", TABLE1_GAMMA, "Table 1"), ("TABLE1_C_X0", TABLE1_C_X0, "Table 1"),
    ("TABLE1_C_Y0_DELTA", TABLE1_C_Y0_DELTA, "Table 1"), ("TABLE2_BASE_DIAMETER_MM", TABLE2_D_N_MM, "Table 2"),
    ("TABLE2_DRAG_KN", TABLE2_F_NX_KN, "Table 2"), ("TABLE3_DELTA_Z_DEG", TABLE3_DELTA_Z_DEG, "Table 3"),
    ("TABLE3_PSI_DEG", TABLE3_PSI_DEG, "Table 3")])
def test_the_report_references_are_the_printed_tables(name, printed, place):
    """validation.paper_reference (what the report compares with) against Tables 1-3 typed here from the
    paper; exact (the values are typed as printed); each source names its table."""
    from validation import paper_reference as ref

    row = getattr(ref, name)
    assert tuple(row) == BETAS
    assert tuple(row[beta].value for beta in BETAS) == printed
    assert all(place in row[beta].source for beta in BETAS)


def test_the_report_reference_for_table2_d_n_names_eq5():
    """Table 2's D_n are eq. (5), D_n = gamma D_n^(e) (2.40743 x 70 mm = 168.52 mm at 30 deg); the text's
    "D_n (4)" (sections 4-5) names the cavity formula. The source said only "Table 2, D_n"."""
    from validation import paper_reference as ref

    assert "eq. 5" in ref.TABLE2_BASE_DIAMETER_MM[30.0].source
    gamma = math.sqrt(0.8275 / cav.drag_coefficient_zero_sigma(math.radians(30.0)))
    assert gamma * 70.0 == pytest.approx(168.52, abs=0.005)


@pytest.mark.parametrize("name", sorted(TEXT_NUMBERS))
def test_the_report_references_are_the_printed_text_numbers(name):
    """validation.paper_reference's text numbers against the paper: value exact, unit, and the section named."""
    from validation import paper_reference as ref

    printed, unit, place = TEXT_NUMBERS[name]
    reference = getattr(ref, name)
    assert (reference.value, reference.unit) == (printed, unit)
    assert reference.source.startswith(place + ",") or reference.source.startswith(place + " ")


def test_the_ricochet_frequency_is_one_number_in_both_places():
    """Section 10: f = 4.6 Hz. The rig's check reads tank_data/tank_test.toml, the report's reference module
    has its own copy: they must agree (exact)."""
    from validation import paper_reference as ref
    from validation import tank_data as td

    frequency = td.load_tank_test().regime("ricochet").frequency
    assert frequency.value == ref.RICOCHET_FREQUENCY_HZ.value == 4.6 and "section 10" in frequency.source
