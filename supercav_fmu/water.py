"""The water the vehicle moves in: density, viscosity and the hydrostatic pressure field."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import constants
from .checks import check_positive, check_range
from .fast_paths import jitable


@dataclass(frozen=True)
class Water:
    """Still water of constant density under an atmosphere.

    Attributes
    ----------
    density : float
        Water density [kg/m^3].
    kinematic_viscosity : float
        [m^2/s].
    atmospheric_pressure : float
        Pressure at the free surface [Pa].
    vapour_pressure : float
        Saturation pressure of the water [Pa].
    gravity : float
        [m/s^2].
    """

    density: float = constants.WATER_DENSITY
    kinematic_viscosity: float = constants.WATER_KINEMATIC_VISCOSITY
    atmospheric_pressure: float = constants.ATMOSPHERIC_PRESSURE
    vapour_pressure: float = constants.VAPOUR_PRESSURE
    gravity: float = constants.GRAVITY

    def __post_init__(self):
        where = "Water"
        check_positive("density", self.density, where, "kg/m^3")
        check_positive("kinematic_viscosity", self.kinematic_viscosity, where, "m^2/s")
        check_positive("atmospheric_pressure", self.atmospheric_pressure, where, "Pa")
        check_range("vapour_pressure", self.vapour_pressure, 0.0, self.atmospheric_pressure, where, "Pa")
        check_positive("gravity", self.gravity, where, "m/s^2")

    def pressure_at_depth(self, depth):
        """Hydrostatic pressure p = p_atm + rho g H [Pa] at depth ``depth`` [m] (H > 0 below the surface)."""
        return hydrostatic_pressure_kernel(self.atmospheric_pressure, self.density, self.gravity,
                                           np.asarray(depth, dtype=float))

    def cavitation_number(self, depth, cavity_pressure, speed):
        """sigma = 2 (p_inf(H) - p_c) / (rho V^2) [1]."""
        return cavitation_number_kernel(self.atmospheric_pressure, self.density, self.gravity,
                                        np.asarray(depth, dtype=float), cavity_pressure, np.asarray(speed))

    def dynamic_pressure(self, speed):
        """q = rho V^2 / 2 [Pa]."""
        return dynamic_pressure_kernel(self.density, np.asarray(speed, dtype=float))

    def cavity_pressure_for_sigma(self, depth: float, sigma: float, speed: float) -> float:
        """p_c = p_inf(H) - sigma rho V^2 / 2 [Pa]: the cavity pressure of cavitation number ``sigma`` [1]
        at depth ``depth`` [m] and speed ``speed`` [m/s] (the definition of sigma, the inverse of
        :meth:`cavitation_number`; floats)."""
        return float(self.pressure_at_depth(depth)) - sigma * float(self.dynamic_pressure(speed))


@jitable
def cavitation_number_kernel(atmospheric_pressure, density, gravity, depth, cavity_pressure, speed):
    """:meth:`Water.cavitation_number` on floats or arrays: 2 (p_atm + rho g H - p_c) / (rho V^2) [1]."""
    return (2.0 * (hydrostatic_pressure_kernel(atmospheric_pressure, density, gravity, depth) - cavity_pressure)
            / (density * speed ** 2))


@jitable
def hydrostatic_pressure_kernel(atmospheric_pressure, density, gravity, depth):
    """:meth:`Water.pressure_at_depth` on floats or arrays: p_atm + rho g H [Pa]."""
    return atmospheric_pressure + density * gravity * depth


@jitable
def dynamic_pressure_kernel(density, speed):
    """:meth:`Water.dynamic_pressure` on floats or arrays: rho V^2 / 2 [Pa]."""
    return 0.5 * density * speed ** 2
