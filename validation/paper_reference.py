"""Published numbers of the paper, with their sources: the REFERENCES of the validation.

Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone cavitators"
(``shared/seed/000_0d79225a8f5f3f9b.txt``). These values are typed from the paper and are used only
for comparison: no module of ``supercav_fmu`` imports this file.

Units as printed in the paper (deg, mm, kN, m, Hz, %).
"""

from __future__ import annotations

from dataclasses import dataclass

PAPER = "Semenenko et al., Dynamics of supercavitating vehicles with cone cavitators"

#: Cone angles of the columns of Tables 1-3 [deg].
TABLE_CONE_ANGLES_DEG = (30.0, 40.0, 60.0, 80.0, 90.0, 120.0, 150.0, 180.0)


@dataclass(frozen=True)
class Reference:
    """One published number.

    Attributes
    ----------
    value : float
        As printed.
    unit : str
    source : str
        Table / equation / section of the paper.
    """

    value: float
    unit: str
    source: str


def _row(values, unit, source):
    return {beta: Reference(v, unit, source) for beta, v in zip(TABLE_CONE_ANGLES_DEG, values)}


#: Table 1: gamma (eq. 5), c_x0 (eq. 13), c_y0^delta (eq. 2) per cone angle [deg].
TABLE1_GAMMA = _row((2.4072, 1.9851, 1.5710, 1.3588, 1.2865, 1.1399, 1.0531, 1.0000), "1",
                    "Table 1, gamma (eq. 5)")
TABLE1_C_X0 = _row((0.1428, 0.2100, 0.3353, 0.4482, 0.5000, 0.6369, 0.7461, 0.8275), "1",
                   "Table 1, c_x0 (eq. 13)")
TABLE1_C_Y0_DELTA = _row((1.119, 0.874, 0.449, 0.102, -0.044, -0.393, -0.631, -0.783), "1/rad",
                         "Table 1, c_y0^delta (eq. 2)")

#: Table 2: base diameter D_n and total drag F_nx (eq. 11) at the section 5 case. The text attributes D_n
#: to "formula (4)" (sections 4 and 5: "Table 2 shows values of the diameters D_n (4)"); eq. (4) gives the
#: cavity's D_c and L_c, and the printed D_n are eq. (5), D_n = gamma D_n^(e) with D_n^(e) = 70 mm
#: (docs/physics-cavitator.md section 5).
TABLE2_BASE_DIAMETER_MM = _row((168.52, 138.95, 109.97, 95.12, 90.05, 79.79, 73.72, 70.00), "mm",
                               "Table 2, D_n = gamma D_n^(e), D_n^(e) = 70 mm (eq. 5; the text says 'D_n (4)')")
TABLE2_DRAG_KN = _row((25.113, 24.346, 23.840, 23.672, 23.622, 23.550, 23.515, 23.165), "kN",
                      "Table 2, F_nx (eq. 11)")

#: Table 3: balanced rotary angle delta_z* and pitch psi* [deg] (section 6).
TABLE3_DELTA_Z_DEG = _row((0.1008, 0.8356, 3.8168, 24.6956, -65.1021, -9.7079, -7.1789, -5.7742), "deg",
                          "Table 3, delta_z* (section 6)")
TABLE3_PSI_DEG = _row((0.6282, 0.5377, 0.4734, 0.4601, 0.4621, 0.4083, 0.3891, 0.3725), "deg",
                      "Table 3, psi* (section 6)")

#: Numbers of the text.
CRITICAL_CONE_ANGLE_DEG = Reference(86.85, "deg", "section 3, root of eq. (2): beta_cr = 86.85 deg")
WEDGE_CRITICAL_ANGLE_DEG = Reference(101.17, "deg", "section 3, plane wedge theory [25] (not computed)")
DISK_EFFICIENCY = Reference(0.946, "1/rad", "section 4, |mu| of the disk (eq. 15)")
EFFICIENCY_CROSSOVER_DEG = Reference(65.4, "deg", "section 4 and Conclusions, mu > 0.946 for beta_n < 65.4 deg")
EFFICIENCY_GAIN_60_PERCENT = Reference(41.5, "%", "section 4, beta_n = 60 deg: efficiency higher by 41.5 %")
EFFICIENCY_RATIO_40 = Reference(4.4, "1", "section 4, beta_n = 40 deg: efficiency higher 4.4 times")

#: Section 5 calculation case (its inputs V, H, sigma, D_n^(e) are set in validation.tables).
CAVITY_LENGTH_M = Reference(6.565, "m", "section 5, L_c = 6.565 m")
GAS_SUPPLY_L_PER_S = Reference(72.125, "l/s", "section 5, Q_in = 72.125 l/s")

#: Section 8 and section 10.
SURFACE_DISTANCE_40_M = Reference(416.0, "m", "section 8, beta_n = 40 deg, delta_z = 1.2 deg: surface at 416 m")
SURFACE_DISTANCE_60_M = Reference(474.0, "m", "section 8, beta_n = 60 deg, delta_z = 4.3 deg: surface at 474 m")
#: The rig's frequency check reads the same number from tank_data/tank_test.toml (regimes.ricochet.frequency);
#: tests/acceptance/test_paper_tables.py holds the two equal.
RICOCHET_FREQUENCY_HZ = Reference(4.6, "Hz", "section 10, ricochet oscillation f = 4.6 Hz")
