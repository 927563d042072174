"""The model's tank cavity against the free surface (checks ``tank/cavity/below_free_surface/<cone>``, rig part of the
report; docs/rig-runs.md section 28).

The gas balance of ``supercav_fmu.ventilation`` is that of a closed cavity: its gas leaves only by the leakage law at
the closure. In the tank the cavitator runs H = 150 mm below the free surface ([P] section 2), and at sigma Fr_d ~ 0.45
the cavity floats up along its length (eq. 10). Where its upper wall reaches the free surface the cavity is open to the
atmosphere, and a cavity open to the atmosphere cannot hold a pressure other than the atmospheric one: its sigma is
then 2 g H / V^2 whatever the supply (the definition of sigma with p_c = p_atm and p_inf = p_atm + rho g H). This module
measures, for each tank cavitator at the printed mid-points (Q_in 6.8 l/s, Fr_d 12.9: V = 9.03 m/s, the points of
``validation.tank_sigma``), how high the model's steady cavity (the start of a rig run at zero pitch: eqs. 6-8 with the
eq. (10) float) reaches relative to the free surface, with the report's gas balance and with the cavity vented
(``cavity_pressure_mode = 3``, p_c = p_atm).

The check is one of the model's own domain (like ``linear/planing_domain/...``): it passes when the closed cavity the
gas balance assumes stays below the free surface. Not a paper value: [P] does not say whether its tank cavities
reached the surface; Fig. 3 shows the 120 deg cone's cavity from an underwater camera.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# ``cavity_pressure_mode`` of the two treatments: the report's gas balance, the cavity open to the atmosphere
from supercav_fmu.simulation import GAS_BALANCE, VENTED  # noqa: F401 (GAS_BALANCE, VENTED: this module's names too)

#: The checks' id prefix; a cavitator's id ends in its cone angle [deg] (180 for the disk).
CHECK_PREFIX = "tank/cavity/below_free_surface"


@dataclass(frozen=True)
class CavityProfile:
    """The steady cavity of a rig start along its length, heights relative to the free surface (up positive) [m]."""

    distance: np.ndarray  # behind the cavitator, increasing [m]
    centre: np.ndarray  # the section centre's height [m] (the cavitator at -H)
    radius: np.ndarray  # [m]

    @property
    def top(self) -> np.ndarray:
        """Height of the upper wall [m]."""
        return self.centre + self.radius

    @property
    def bottom(self) -> np.ndarray:
        """Height of the lower wall [m]."""
        return self.centre - self.radius


@dataclass(frozen=True)
class SurfaceClearance:
    """One tank cavitator's steady cavity against the free surface, under one cavity-pressure treatment."""

    name: str
    cone_angle_deg: float
    cavity_pressure_mode: int
    speed: float  # towing speed [m/s]
    sigma: float  # [1]
    cavity_length: float  # [m]
    highest_top: float  # the upper wall's highest point above the free surface [m] (< 0: below it throughout)
    breach_distance: float  # behind the cavitator where the upper wall first reaches the surface [m]; NaN if never
    model_length: float  # the rig model's length [m] (ASSUMED, the rig file)
    profile: CavityProfile


def table_row(row: SurfaceClearance) -> dict:
    """The row of the report's table ``tank_free_surface.csv`` (units in the column names)."""
    return {"cavitator": row.name, "cone_angle [deg]": row.cone_angle_deg,
            "cavity_pressure_mode": row.cavity_pressure_mode, "speed [m/s]": row.speed, "sigma [1]": row.sigma,
            "cavity_length [m]": row.cavity_length, "highest_top [m]": row.highest_top,
            "breach_distance [m]": row.breach_distance, "model_length [m]": row.model_length}


def cavity_profile(simulation) -> CavityProfile:
    """The living sections of an initialised :class:`supercav_fmu.simulation.Simulation`'s cavity, ordered by the
    distance behind the cavitator, with the axis offsets of eqs. (9)-(10) (``UnsteadyCavity`` sections)."""
    from supercav_fmu.cavity_unsteady import FIELD_NAMES, _section_centre

    sections = simulation.cavity.sections()
    columns = np.array([sections[name] for name in FIELD_NAMES])
    x, y, _ = _section_centre(columns, simulation.cavity.time)
    cavitator = simulation.dynamics.cavitator_position(simulation.state)
    distance = float(cavitator[0]) - np.asarray(x, dtype=float)
    order = np.argsort(distance)
    radius = np.sqrt(np.maximum(sections["area"], 0.0) / math.pi)
    return CavityProfile(distance[order], np.asarray(y, dtype=float)[order], radius[order])


def surface_clearance(name: str, cone_angle_deg: float, speed: float, supply_rate: float,
                      cavity_pressure_mode: int = GAS_BALANCE, rig=None, tank=None) -> SurfaceClearance:
    """:class:`SurfaceClearance` of one cavitator at one condition (about 0.1 s)."""
    from .tank_data import load_rig_assumptions

    from .tank_sigma import rig_start

    rig = rig or load_rig_assumptions()
    sim = rig_start(cone_angle_deg, speed, supply_rate, cavity_pressure_mode, rig, tank)
    profile = cavity_profile(sim)
    return SurfaceClearance(name, float(cone_angle_deg), int(cavity_pressure_mode), float(speed),
                            float(sim.cavitation_number()), float(sim.cavity.length), float(profile.top.max()),
                            breach_distance(profile), float(rig.model_length), profile)


def breach_distance(profile: CavityProfile) -> float:
    """Distance behind the cavitator [m] where the upper wall first reaches the free surface, interpolated linearly
    between the two sections that bracket it (a section spacing is V h, 9 mm at 9 m/s); NaN if it never does."""
    above = np.flatnonzero(profile.top >= 0.0)
    if not above.size:
        return math.nan
    k = int(above[0])
    if k == 0:
        return float(profile.distance[0])
    x0, x1, y0, y1 = profile.distance[k - 1], profile.distance[k], profile.top[k - 1], profile.top[k]
    return float(x0 + (x1 - x0) * (-y0) / (y1 - y0))


def clearance_rows(tank=None) -> list[SurfaceClearance]:
    """Every tank cavitator at the printed mid-points (:func:`validation.tank_sigma.froude_speeds`'s middle, the
    middle supply), with the gas balance and vented (8 rows, about 1 s)."""
    from .rig import mid_range
    from .tank_data import load_rig_assumptions, load_tank_test
    from .tank_sigma import froude_speeds

    tank, rig = tank or load_tank_test(), load_rig_assumptions()
    _, speed, _ = froude_speeds(tank)
    supply = mid_range(tank.conditions.air_supply_rate)
    return [surface_clearance(cavitator.name, round(math.degrees(cavitator.cone_angle.value), 9), speed, supply, mode,
                              rig, tank)
            for mode in (GAS_BALANCE, VENTED) for cavitator in tank.cavitators]


def atmospheric_sigma(depth: float, speed: float, water=None) -> float:
    """sigma [1] of a cavity at the water's atmospheric pressure at ``depth`` [m] and ``speed`` [m/s]: 2 g H / V^2
    (``Water.cavitation_number`` with p_c = p_atm; ``water`` default the model's ``Water()``, the rig's)."""
    from supercav_fmu.water import Water

    water = water or Water()
    return float(water.cavitation_number(depth, water.atmospheric_pressure, speed))


def clearance_checks(rows: list[SurfaceClearance], tank=None) -> list:
    """One check per cavitator, on the gas-balance rows: the upper wall's highest point against the free surface."""
    from .report import tagged_note
    from .results import Check
    from .tank_data import load_tank_test

    tank = tank or load_tank_test()
    depth = tank.suspension.immersion_depth.value
    vented = {row.cone_angle_deg: row for row in rows if row.cavity_pressure_mode == VENTED}
    checks = []
    for row in (r for r in rows if r.cavity_pressure_mode == GAS_BALANCE):
        open_row = vented.get(row.cone_angle_deg)
        breach = ("never reaches it" if math.isnan(row.breach_distance) else
                  f"reaches it {row.breach_distance:.2f} m behind the cavitator ("
                  + ("within" if row.breach_distance < row.model_length else "behind")
                  + f" the assumed {row.model_length:g} m model)")
        text = (f"the model's steady tank cavity at the printed mid-points (sigma {row.sigma:.4f}, length "
                f"{row.cavity_length:.2f} m, zero pitch, the eq. (10) float): its upper wall {breach}, at most "
                f"{1e3 * row.highest_top:+.0f} mm above the free surface (H = {1e3 * depth:g} mm). The gas balance is "
                f"that of a closed cavity; one open to the atmosphere would have p_c = p_atm, sigma = 2 g H / V^2 = "
                f"{atmospheric_sigma(depth, row.speed):.4f} for every cavitator (cavity_pressure_mode 3")
        if open_row is not None:
            text += (f": then the cavity is {open_row.cavity_length:.2f} m long and its upper wall at most "
                     f"{1e3 * open_row.highest_top:+.0f} mm")
        text += "; docs/rig-runs.md section 28)"
        below = row.highest_top < 0.0
        checks.append(Check(f"{CHECK_PREFIX}/{row.cone_angle_deg:g}", row.highest_top, 0.0, "m", 0.0,
                            f"the gas balance's domain: a closed cavity below the free surface (paper section 2: the "
                            f"cavitator {1e3 * depth:g} mm below it)", "pass" if below else "fail",
                            note=tagged_note("verification" if below else "not reproduced", text),
                            criterion="value < 0 m: the cavity's upper wall below the free surface throughout"))
    return checks
