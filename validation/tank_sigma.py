"""The model's cavitation number at the tank's air supply against [P] section 2 (checks
``tank/conditions/cavitation_number/<cone>``, rig part of the report).

[P] section 2: "the air-supply rate was Q_in ~ 0.0064-0.0072 m^3/s. Such air-supply rate made it possible ... to achieve
the very low cavitation number sigma ~ 0.03-0.04 ... the Froude numbers Fr_d ... were ~ 11.5-14.3", cavitator immersion
H = 150 mm, four cavitators of 50 mm base (40, 60, 120 deg cones and the disk). The model's sigma at a supply is its
gas equilibrium at the start (``Simulation.initialize``: the twin-vortex law, ``supercav_fmu.ventilation``, with the
steady cavity of eqs. (4) and (6)-(8) at the cavitator's depth; the body behind the cavitator does not enter it).

* The twin-vortex constant k_tv is CALIBRATED on one point of this statement: the disk at the printed mid-points
  (sigma = 0.035, Q_in = 6.8 l/s, Fr_d = 12.9; ``ventilation.PAPER_TANK_RIG_CASE``), with the model's own steady
  cavity volume, so the model returns it there. The disk's check is therefore tagged calibrated (it verifies that the
  fit and the model agree), the three cones' predicted.
* READING (ASSUMED): the printed range holds for each tested cavitator; the paper gives it for "these experiments" as
  a whole and does not say which cavitator gave which sigma.
* Value: sigma at the printed mid-points (Q_in 6.8 l/s, Fr_d 12.9, i.e. V = 9.03 m/s); reference the printed range
  0.03-0.04 as 0.035 +/- 0.005. The note gives the range over the printed supplies and the Fr_d-consistent speeds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from supercav_fmu.checks import ParameterError

#: The checks' id prefix; a cavitator's id ends in its cone angle [deg] (180 for the disk).
CHECK_PREFIX = "tank/conditions/cavitation_number"


@dataclass(frozen=True)
class TankSigma:
    """The model's equilibrium sigma [1] of one tank cavitator at the printed conditions."""

    name: str
    cone_angle_deg: float
    sigma_mid: float  # at the mid supply and the mid Fr_d speed
    sigma_low: float  # the least over the corners of the printed supplies x the Fr_d-consistent speeds
    sigma_high: float  # the largest over them
    speed_mid: float  # [m/s]
    speeds: tuple  # (low, high) [m/s]
    supplies: tuple  # (low, high) [m^3/s]


def rig_start(cone_angle_deg: float, speed: float, supply_rate: float, cavity_pressure_mode: int = 0, rig=None,
              tank=None):
    """The initialised rig simulation at zero pitch with the tank cavitator turned to ``cone_angle_deg`` [deg], towing
    ``speed`` [m/s], supply ``supply_rate`` [m^3/s] and ``cavity_pressure_mode`` (0 the gas balance, the report's; 3
    vented) (``rig.rig_parameters``: H = 150 mm, the twin-vortex law; ``Simulation.initialize``). ``rig``, ``tank``: the
    rig assumptions and the tank test (default: the selected files, read at each call)."""
    from supercav_fmu.simulation import Simulation

    from .rig import rig_inputs, rig_parameters
    from .tank_data import load_rig_assumptions, load_tank_test

    rig, tank = rig or load_rig_assumptions(), tank or load_tank_test()
    sim = Simulation.from_parameters(rig_parameters(rig, tank, start_pitch_deg=0.0, towing_speed=speed,
                                                    gas_supply_rate_initial=float(supply_rate),
                                                    cavity_pressure_mode=int(cavity_pressure_mode)))
    sim.set_inputs({**rig_inputs(rig, tank, cone_angle_deg=cone_angle_deg), "gas_supply_rate": float(supply_rate)})
    sim.initialize()
    return sim


def equilibrium_sigma(cone_angle_deg: float, speed: float, supply_rate: float, rig=None, tank=None) -> float:
    """The model's gas-equilibrium sigma [1] of the rig's cavitator turned to ``cone_angle_deg`` [deg] at towing
    ``speed`` [m/s] with the supply ``supply_rate`` [m^3/s]: the start of :func:`rig_start` with the gas balance."""
    return float(rig_start(cone_angle_deg, speed, supply_rate, 0, rig, tank).cavitation_number())


def froude_speeds(tank) -> tuple[float, float, float]:
    """(low, mid, high) towing speeds [m/s] of the printed Fr_d = V / sqrt(g D_n) range (D_n the 50 mm base, g of
    ``supercav_fmu.water.Water``), the ends within the printed towing speeds; mid at the middle Fr_d."""
    from supercav_fmu.water import Water

    diameters = {c.base_diameter.value for c in tank.cavitators}
    if len(diameters) != 1:
        raise ParameterError(f"tank_sigma.froude_speeds: the tank file's cavitators have base diameters "
                             f"{sorted(diameters)} m; expected one (paper section 2: all four 50 mm)")
    scale = math.sqrt(Water().gravity * diameters.pop())
    froude, towing = tank.conditions.froude_number_diameter, tank.conditions.towing_speed
    low, high = max(froude.low * scale, towing.low), min(froude.high * scale, towing.high)
    return low, 0.5 * (froude.low + froude.high) * scale, high


def tank_sigma_rows(tank=None) -> list[TankSigma]:
    """:class:`TankSigma` for every cavitator of the tank file (about 0.2 s each)."""
    from .rig import mid_range
    from .tank_data import load_rig_assumptions, load_tank_test

    tank, rig = tank or load_tank_test(), load_rig_assumptions()
    low, mid, high = froude_speeds(tank)
    supply = tank.conditions.air_supply_rate
    rows = []
    for cavitator in tank.cavitators:
        cone = round(math.degrees(cavitator.cone_angle.value), 9)
        corners = [equilibrium_sigma(cone, v, q, rig, tank) for v in (low, high) for q in (supply.low, supply.high)]
        rows.append(TankSigma(cavitator.name, cone, equilibrium_sigma(cone, mid, mid_range(supply), rig, tank),
                              min(corners), max(corners), mid, (low, high), (supply.low, supply.high)))
    return rows


def is_calibration_point(row: TankSigma) -> bool:
    """True for the cavitator k_tv is calibrated on (``ventilation.PAPER_TANK_RIG_CASE``'s cone angle)."""
    from supercav_fmu.ventilation import PAPER_TANK_RIG_CASE

    return math.isclose(math.radians(row.cone_angle_deg), PAPER_TANK_RIG_CASE.cone_angle, abs_tol=1e-9)


def calibration_volumes() -> tuple[float, float]:
    """(the volume k_tv's calibration gives the law, the model's steady volume eqs. 6-8) [m^3] at the calibration
    point (``ventilation.PAPER_TANK_RIG_CASE``)."""
    from supercav_fmu.cavity_steady import steady_cavity_volume
    from supercav_fmu.ventilation import PAPER_TANK_RIG_CASE, calibration_cavity_volume

    case = PAPER_TANK_RIG_CASE
    return calibration_cavity_volume(case), steady_cavity_volume(case.cavitator_diameter, case.cone_angle, case.sigma)


def tank_sigma_checks(rows: list[TankSigma], tank=None) -> list:
    """One check per cavitator: its sigma at the mid-points against the printed 0.03-0.04 (0.035 +/- 0.005)."""
    from .report import tagged_note
    from .results import compare
    from .tank_data import load_tank_test

    from .tank_surface import atmospheric_sigma

    tank = tank or load_tank_test()
    depth = tank.suspension.immersion_depth.value
    printed = tank.conditions.cavitation_number
    reference, tolerance = 0.5 * (printed.low + printed.high), 0.5 * (printed.high - printed.low)
    supply, froude = tank.conditions.air_supply_rate, tank.conditions.froude_number_diameter
    source = (f"paper section 2: Q_in ~ {1e3 * supply.low:g}-{1e3 * supply.high:g} l/s 'made it possible ... to achieve "
              f"the very low cavitation number sigma ~ {printed.low:g}-{printed.high:g}', Fr_d ~ "
              f"{froude.low:g}-{froude.high:g}")
    # the mid-points of the tank file (a user's file has its own; until 2026-12-13 the notes printed the shipped ones)
    supply_mid, froude_mid = 0.5 * (supply.low + supply.high), 0.5 * (froude.low + froude.high)
    checks = []
    for row in rows:
        text = (f"the model's gas equilibrium (twin-vortex law, the steady cavity of eqs. 4, 6-8, H = "
                f"{1e3 * depth:g} mm) at Q_in {1e3 * supply_mid:.3g} l/s and V = {row.speed_mid:.2f} m/s (Fr_d "
                f"{froude_mid:.3g}): {row.sigma_mid:.4f}; over Q_in "
                f"{1e3 * row.supplies[0]:g}-{1e3 * row.supplies[1]:g} l/s and V {row.speeds[0]:.2f}-"
                f"{row.speeds[1]:.2f} m/s (the printed Fr_d): {row.sigma_low:.4f}-{row.sigma_high:.4f}. Reading "
                f"(ASSUMED): the printed range holds for each cavitator. Whether the law's closed cavity stays below "
                f"the free surface: tank/cavity/below_free_surface/{row.cone_angle_deg:g}; open to the atmosphere "
                f"(p_c = p_atm) every cavitator would have sigma = 2 g H / V^2 = "
                f"{atmospheric_sigma(depth, row.speed_mid):.4f} (docs/rig-runs.md section 28)")
        within = abs(row.sigma_mid - reference) <= tolerance
        if is_calibration_point(row):
            _, model = calibration_volumes()
            tag = "calibrated"
            text = (f"k_tv fitted on this cavitator at these mid-points (sigma {reference:g}; "
                    f"ventilation.calibrate_twin_vortex_constant). {text}. The fit gives the law the volume the "
                    f"model gives it, its steady cavity's (eqs. 6-8, {1e3 * model:.1f} l), so the model returns the "
                    f"fitted value at the fit's point; until 2026-12-13 the fit used an ellipsoid 13 % smaller "
                    f"(86.7 l) and the model gave 0.0378 here (docs/rig-runs.md section 26)")
        else:
            tag = "predicted" if within else "not reproduced"
            text = f"nothing fitted on this cavitator; {text} (docs/rig-runs.md section 26)"
        checks.append(compare(f"{CHECK_PREFIX}/{row.cone_angle_deg:g}", row.sigma_mid, reference, "1", tolerance,
                              source, "absolute", note=tagged_note(tag, text)))
    return checks
