"""Validation part ``tables``: paper Tables 1 and 2 and the numbers of the text (sections 3-5).

Computes with :mod:`supercav_fmu` (never from the published values), compares with
:mod:`validation.paper_reference` and prints the paper's tables beside the computed ones.

Check ids and tolerances (set by the project's validation plan):

=================================  ======  ===========================================
id                                 unit    tolerance
=================================  ======  ===========================================
``table1/gamma/<beta>``            1       +/- 0.0005 absolute
``table1/c_x0/<beta>``             1       +/- 0.001 absolute
``table1/c_y0_delta/<beta>``       1/rad   +/- 0.001 absolute
``table2/D_n/<beta>``              mm      +/- 0.05 absolute
``table2/F_nx/<beta>``             kN      +/- 1 % relative
``text/beta_critical``             deg     +/- 0.01 absolute
``text/disk_efficiency``           1/rad   +/- 0.0005 absolute (3 printed decimals); by construction
``text/efficiency_crossover``      deg     +/- 0.1 absolute
``text/efficiency_gain/60``        %       +/- 1 % relative (of the 41.5 %)
``text/efficiency_gain/40``        1       +/- 1 % relative (of the factor 4.4)
``text/cavity_length``             m       +/- 0.5 % relative (set after seeing +0.16 %; rejects eq. (4), -3.0 %)
=================================  ======  ===========================================

Case of Table 2 and the cavity length ([P] section 5): D_n^(e) = 70 mm, V = 120 m/s, sigma = 0.02,
rho = 1000 kg/m^3, nu = 1e-6 m^2/s. The cavity length is computed for the equivalent disk itself
(D_n = 70 mm, beta_n = 180 deg), the cavitator the paper's case is built around.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pandas as pd

from supercav_fmu import cavitator as cav
from supercav_fmu.water import Water

from . import paper_reference as ref
from .report import tagged_note
from .results import Check, compare

#: Tolerances of the checks (see the module docstring): (tolerance, kind).
TOLERANCES = {
    "table1/gamma": (0.0005, "absolute"),
    "table1/c_x0": (0.001, "absolute"),
    "table1/c_y0_delta": (0.001, "absolute"),
    "table2/D_n": (0.05, "absolute"),
    "table2/F_nx": (0.01, "relative"),
    "text/beta_critical": (0.01, "absolute"),
    "text/disk_efficiency": (0.0005, "absolute"),
    "text/efficiency_crossover": (0.1, "absolute"),
    "text/efficiency_gain/60": (0.01, "relative"),
    "text/efficiency_gain/40": (0.01, "relative"),
    "text/cavity_length": (0.005, "relative"),  # was 0.015; tightened 2026-12-12 after seeing +0.16 %
}


@dataclass(frozen=True)
class Case:
    """The calculation case of [P] section 5 (inputs, not references)."""

    equivalent_disk_diameter: float = 0.070  # D_n^(e) [m] - [P] section 5
    speed: float = 120.0  # V [m/s] - [P] section 5
    sigma: float = 0.02  # [1] - [P] section 5
    density: float = 1000.0  # rho [kg/m^3] - consistent with Table 2 (docs/physics-cavitator.md)
    kinematic_viscosity: float = 1.0e-6  # nu [m^2/s] - fresh water near 20 degC (ASSUMPTION: not printed)
    friction: str = cav.DEFAULT_FRICTION

    @property
    def water(self) -> Water:
        return Water(density=self.density, kinematic_viscosity=self.kinematic_viscosity)


PAPER_CASE = Case()


def _beta_id(beta_deg: float) -> str:
    return f"{beta_deg:g}"


#: Note of the checks that hold by construction: the model's disk lift slope is the published -0.783
#: (cavitator.DISK_LIFT_SLOPE_ZERO_SIGMA; eq. (2) itself gives -0.79036 at 180 deg), so these are not predictions.
BY_CONSTRUCTION = ("by construction (the model's disk c_y0^delta is the section 2 value -0.783 of [P]'s ref. [1], "
                   "which Table 1 also prints; docs/physics-cavitator.md section 3)")

#: The disk's published lift slope was preferred to the cubic's -0.7904 with these numbers among the evidence.
_DISK_VALUE_CHOSEN = ("the disk's |c_y0^delta| = 0.783 is [P]'s section 2 value, preferred to the cubic's 0.7904 with "
                      "this number among the evidence (docs/physics-cavitator.md section 3)")

#: Basis of each check (the report's column, docs/report.md): (tag, why), by id prefix. "calibrated" where a
#: choice of the model was made on this very reference (a printed sign corrected, a published value preferred,
#: which length is reported), "predicted" where the paper's formulas are evaluated and nothing was chosen on it.
BASIS = {
    "table1/gamma": ("predicted", "eq. (5) with c_x0 of eq. (13) evaluated; nothing fitted on Table 1 (the paper "
                                  "computed Table 1 by the same formulas, so this checks their implementation and the "
                                  "printed coefficients, not the physics)"),
    "table1/c_x0": ("predicted", "eq. (13) evaluated; nothing fitted on Table 1 (the paper computed Table 1 by the "
                                 "same formula: a check of its implementation and its printed coefficients)"),
    "table1/c_y0_delta": ("calibrated", "the sign of eq. (2)'s cubic term was chosen on Table 1 and beta_cr "
                                        "(printed +, the model's -; docs/physics-cavitator.md section 2); its "
                                        "coefficients are the paper's"),
    "table2/D_n": ("predicted", "eq. (5) with D_n^(e) = 70 mm; nothing fitted on Table 2 (gamma D_n^(e): a check of "
                                "the implementation, as table1/gamma)"),
    "table2/F_nx": ("predicted", "eq. (11) with the flat-plate Prandtl-Schlichting friction the architecture "
                                 "names; no friction factor fitted on Table 2 (docs/physics-cavitator.md section 4)"),
    "text/beta_critical": ("calibrated", "root of eq. (2), whose cubic term's sign was chosen on Table 1 and on this "
                                         "value (docs/physics-cavitator.md section 2)"),
    "text/disk_efficiency": ("calibrated", BY_CONSTRUCTION),
    "text/efficiency_crossover": ("calibrated", _DISK_VALUE_CHOSEN),
    "text/efficiency_gain/60": ("calibrated", _DISK_VALUE_CHOSEN),
    "text/efficiency_gain/40": ("calibrated", _DISK_VALUE_CHOSEN),
    "text/cavity_length": ("calibrated", "which length the model reports (the closure of the composite profile, "
                                         "not eq. (4)'s L_c, -3.0 %) was chosen on this value "
                                         "(supercav_fmu/cavity_steady.py, docs/physics-cavity.md)"),
}


def _check(prefix, key, value, reference: ref.Reference, unit=None, note="", basis=None):
    """One check of this part; its note starts with its basis (:data:`BASIS` ``[prefix]``, or ``basis``:
    (tag, why)), then ``note``."""
    tolerance, kind = TOLERANCES[prefix]
    tag, why = basis or BASIS[prefix]
    check_id = f"{prefix}/{key}" if key is not None else prefix
    return compare(check_id, value, reference.value, unit or reference.unit, tolerance, reference.source,
                   kind, tagged_note(tag, "; ".join(text for text in (why, note) if text)))


def table1_checks() -> list[Check]:
    """gamma (eq. 5), c_x0 (eq. 13), c_y0^delta (eq. 2) against Table 1."""
    checks = []
    for beta_deg in ref.TABLE_CONE_ANGLES_DEG:
        beta = math.radians(beta_deg)
        key = _beta_id(beta_deg)
        checks.append(_check("table1/gamma", key, cav.equivalent_disk_ratio(beta), ref.TABLE1_GAMMA[beta_deg]))
        checks.append(_check("table1/c_x0", key, cav.drag_coefficient_zero_sigma(beta), ref.TABLE1_C_X0[beta_deg]))
        checks.append(_check("table1/c_y0_delta", key, cav.lift_slope_zero_sigma(beta),
                             ref.TABLE1_C_Y0_DELTA[beta_deg],
                             basis=("calibrated", BY_CONSTRUCTION) if beta_deg == 180.0 else None))
    return checks


def table2_values(case: Case = PAPER_CASE, friction: str | None = None) -> pd.DataFrame:
    """Computed D_n [mm], F_nx, F_nx1, F_nx2 [kN] and Re for the Table 2 cone angles."""
    rows = []
    water = case.water
    for beta_deg in ref.TABLE_CONE_ANGLES_DEG:
        beta = math.radians(beta_deg)
        diameter = cav.base_diameter_for_equivalent_disk(case.equivalent_disk_diameter, beta)
        drag = cav.cavitator_drag_zero_rotation(diameter, beta, case.speed, case.sigma, water,
                                                friction or case.friction)
        rows.append({
            "beta_n [deg]": beta_deg,
            "D_n [mm]": diameter * 1e3,
            "F_nx [kN]": drag.total / 1e3,
            "F_nx1 [kN]": drag.pressure / 1e3,
            "F_nx2 [kN]": drag.friction / 1e3,
            "Re_l [1]": cav.generatrix_reynolds(diameter, beta, case.speed, case.kinematic_viscosity),
        })
    return pd.DataFrame(rows)


def table2_checks(case: Case = PAPER_CASE) -> list[Check]:
    """D_n (eq. 5) and F_nx (eq. 11) against Table 2."""
    values = table2_values(case)
    checks = []
    for row in values.itertuples(index=False):
        beta_deg = row[0]
        key = _beta_id(beta_deg)
        checks.append(_check("table2/D_n", key, row[1], ref.TABLE2_BASE_DIAMETER_MM[beta_deg]))
        note = ""
        if beta_deg == 180.0:
            note = ("disk: eq. (13) c_x0 = 0.8275, no friction; the table's value matches the classical "
                    "0.82 (1 + sigma) (docs/physics-cavitator.md)")
        else:
            # eq. (5) gives every column the disk's pressure drag; the friction share says what the column tests
            # (an audit of 2026-12-13: a model without friction passes the 90-150 deg columns)
            share = row[4] / row[2]
            tolerance = TOLERANCES["table2/F_nx"][0]
            note = (f"pressure drag {row[3]:.3f} kN (eqs. 12-13; the same in every column by eq. 5), friction "
                    f"{row[4]:.3f} kN = {share:.2%} of F_nx"
                    + (f", less than the {tolerance:.0%} tolerance: this column does not resolve eq. (11)'s "
                       f"friction" if share < tolerance else ""))
        checks.append(_check("table2/F_nx", key, row[2], ref.TABLE2_DRAG_KN[beta_deg], note=note))
    return checks


def text_checks(case: Case = PAPER_CASE, include_cavity_length: bool = True) -> list[Check]:
    """beta_cr, efficiency crossover and gains ([P] sections 3-4), cavity length (section 5)."""
    checks = [
        _check("text/beta_critical", None, math.degrees(cav.critical_cone_angle()), ref.CRITICAL_CONE_ANGLE_DEG),
        _check("text/disk_efficiency", None, abs(cav.efficiency(math.pi)), ref.DISK_EFFICIENCY,
               note="|mu_disk| = 0.783 / 0.8275"),
        _check("text/efficiency_crossover", None, math.degrees(cav.efficiency_crossover_angle()),
               ref.EFFICIENCY_CROSSOVER_DEG),
        _check("text/efficiency_gain/60", None,
               100.0 * (cav.efficiency_relative_to_disk(math.radians(60.0)) - 1.0), ref.EFFICIENCY_GAIN_60_PERCENT),
        _check("text/efficiency_gain/40", None, cav.efficiency_relative_to_disk(math.radians(40.0)),
               ref.EFFICIENCY_RATIO_40),
    ]
    if include_cavity_length:
        checks.append(_check("text/cavity_length", None, cavity_length(case), ref.CAVITY_LENGTH_M,
                             note="closure of the composite profile (6)+(7), equivalent disk 70 mm"))
    return checks


def cavity_length(case: Case = PAPER_CASE) -> float:
    """Reported cavity length L_c [m] of the equivalent disk (cavity_steady.closure_length)."""
    from supercav_fmu.cavity_steady import closure_length

    return float(closure_length(case.equivalent_disk_diameter, math.pi, case.sigma))


def all_checks(case: Case = PAPER_CASE) -> list[Check]:
    """Every check of this part, in a stable order."""
    return table1_checks() + table2_checks(case) + text_checks(case)


# --------------------------------------------------------------------------------------------
# printing
# --------------------------------------------------------------------------------------------

def _side_by_side(checks: list[Check], prefixes: list[str], labels: list[str]) -> pd.DataFrame:
    by_id = {check.id: check for check in checks}
    rows = []
    for beta_deg in ref.TABLE_CONE_ANGLES_DEG:
        row = {"beta_n [deg]": beta_deg}
        for prefix, label in zip(prefixes, labels):
            check = by_id.get(f"{prefix}/{_beta_id(beta_deg)}")
            if check is None:
                continue
            row[f"{label} paper"] = check.reference
            row[f"{label} model"] = check.value
            row[f"{label} rel.err [%]"] = 100.0 * check.relative_error
            row[f"{label} ok"] = "yes" if check.passed else "NO"
        rows.append(row)
    return pd.DataFrame(rows)


def comparison_tables(checks: list[Check]) -> dict[str, pd.DataFrame]:
    """Paper against model: Table 1, Table 2 and the text numbers, as DataFrames."""
    text = [check for check in checks if check.id.startswith("text/")]
    return {
        "Table 1": _side_by_side(checks, ["table1/gamma", "table1/c_x0", "table1/c_y0_delta"],
                                 ["gamma", "c_x0", "c_y0^d"]),
        "Table 2": _side_by_side(checks, ["table2/D_n", "table2/F_nx"], ["D_n mm", "F_nx kN"]),
        "Text": pd.DataFrame([{
            "id": check.id, "paper": check.reference, "model": check.value, "unit": check.unit,
            "rel.err [%]": 100.0 * check.relative_error,
            "tolerance": f"{check.tolerance:g} {'rel' if check.tolerance_kind == 'relative' else check.unit}",
            "ok": "yes" if check.passed else "NO", "source": check.source} for check in text]),
    }


def friction_formula_comparison(case: Case = PAPER_CASE) -> pd.DataFrame:
    """Relative error [%] of F_nx against Table 2 for each skin-friction formula (evaluated outside
    its validity if need be, e.g. laminar Blasius at Re ~ 1e7, to show why it is not used)."""
    from supercav_fmu.friction import FORMULAS, skin_friction_coefficient

    water = case.water
    rows = []
    for beta_deg in ref.TABLE_CONE_ANGLES_DEG:
        beta = math.radians(beta_deg)
        diameter = cav.base_diameter_for_equivalent_disk(case.equivalent_disk_diameter, beta)
        q_area = water.dynamic_pressure(case.speed) * 0.25 * math.pi * diameter ** 2
        reynolds = cav.generatrix_reynolds(diameter, beta, case.speed, case.kinematic_viscosity)
        pressure = q_area * cav.pressure_drag_coefficient(beta, case.sigma)
        row = {"beta_n [deg]": beta_deg, "no friction": pressure}
        for formula in FORMULAS:
            c_f = skin_friction_coefficient(reynolds, formula, extrapolate=True)
            friction = 0.0 if beta_deg == 180.0 else q_area * c_f / math.sin(0.5 * beta)
            row[formula] = pressure + friction
        reference = ref.TABLE2_DRAG_KN[beta_deg].value * 1e3
        rows.append({key: (value if key == "beta_n [deg]" else 100.0 * (value / reference - 1.0))
                     for key, value in row.items()})
    return pd.DataFrame(rows)


def print_comparison(checks: list[Check], stream=None) -> None:
    """Print the paper's tables beside the computed ones with the relative error."""
    import sys

    stream = stream or sys.stdout
    with pd.option_context("display.width", 200, "display.max_columns", 40, "display.float_format", "{:.5g}".format):
        for title, frame in comparison_tables(checks).items():
            print(f"\n== {title}: paper vs model ==", file=stream)
            print(frame.to_string(index=False), file=stream)
        print("\n== Table 2, F_nx: relative error [%] per skin-friction formula "
              "(disk: no friction) ==", file=stream)
        print(friction_formula_comparison().to_string(index=False), file=stream)


def run(out_dir=None) -> list[Check]:
    """The ``tables`` part of ``python -m validation``: compute, print, return the checks."""
    print("tables: Table 1 (eqs. 2, 5, 13), Table 2 (eqs. 5, 11), text numbers (sections 3-5)", flush=True)
    checks = all_checks()
    print_comparison(checks)
    return checks
