"""Physical and paper constants, each with its unit and origin.

References
----------
[P]  Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone
     cavitators" (the paper, ``shared/seed``).
[ISO] ISO 80000 / CODATA standard values.
[IAPWS] IAPWS-95 saturation pressure of water.
"""

GRAVITY = 9.81  # gravitational acceleration [m/s^2] - ASSUMPTION: the paper prints none; the rounded standard value ([ISO] 9.80665)
WATER_DENSITY = 1000.0  # fresh water density [kg/m^3] - consistent with Table 2 of [P] (see docs/physics-cavitator.md)
WATER_KINEMATIC_VISCOSITY = 1.0e-6  # [m^2/s] - fresh water at 20 degC, rounded (IAPWS 2008: dynamic viscosity 1.0016e-3 Pa s, i.e. 1.0034e-6 m^2/s)
ATMOSPHERIC_PRESSURE = 101325.0  # standard atmosphere [Pa] - [ISO]
VAPOUR_PRESSURE = 2340.0  # saturation pressure of water at 20 degC [Pa] - [IAPWS]
AIR_GAS_CONSTANT = 287.05  # specific gas constant of dry air [J/(kg K)] - [ISO]
GAS_TEMPERATURE = 293.15  # isothermal cavity gas temperature [K] - assumption (water temperature)

CAVITY_KAPPA = 0.96  # empirical constant kappa of eq. (4) [1] - [P] section 3
CAVITY_A = 2.0  # empirical constant A of eq. (4) [1] - [P] section 3
DISK_DRAG_COEFFICIENT_ZERO_SIGMA = 0.8275  # c_x0 of the disk, the numerator of eq. (5) [1] - [P] eq. (5)
