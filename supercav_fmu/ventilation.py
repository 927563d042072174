"""Gas balance of a ventilated cavity: gas pressure, leakage laws, the vapour option.

The paper (Semenenko, Moroz, Kochin & Naumova, "Dynamics of supercavitating vehicles with cone
cavitators", section 3 item 3) uses "the equation of the mass of gas in the cavity balance for the
ventilated cavity (see [6, 11])" but does not print it. What is implemented here, and why, is in
``docs/physics-ventilation.md``; the short version:

* State: the mass of gas ``m_g`` in the cavity [kg]. The gas fills the *free* volume ``W`` (cavity
  volume minus the part of the body inside it) [m^3].
* Gas pressure (ideal gas): isothermal ``p_g = m_g R T / W``; polytropic option
  ``p_g = K (m_g / W)^n`` with ``K`` fixed at initialisation so that the initial state has the
  temperature ``T``. Cavity pressure ``p_c = p_g + p_v`` (Dalton; the cavity gas is saturated with
  water vapour) [literature: physics-notes section 3; Semenenko 2001, ref. below].
* Mass balance ``dm_g/dt = mdot_in - rho_g Q_out``, ``rho_g = m_g / W``. The supply ``Q_in`` is a
  volume rate; by default it is referred to the *cavity* gas state (``mdot_in = rho_g Q_in``).
  DECISION (physics-notes section 3's reading): with that reference the leakage constant calibrated on
  the paper's section 5 case is 0.0096, as the notes derive; referred to atmospheric pressure it would be
  about 0.018 (see :func:`calibrate_leakage_constant`); the literature's 0.01-0.02 does not tell them apart,
  and the choice sets the gas relaxation time (docs/physics-ventilation.md section 1.1). Any other
  reference pressure can be chosen (``supply_pressure``; the vehicle model's interface parameter
  ``gas_supply_reference`` offers the atmospheric one); the leakage constant is then calibrated with it.
* Leakage laws (volume rate of gas, at cavity state, carried away at the closure) [m^3/s]:

  - ``"re-entrant-jet"`` (high Froude number, sigma Fr_d > 1):
    ``Q_out = gamma V S_c (sigma_v / sigma - 1)``, zero for ``sigma >= sigma_v``.
    Semenenko's ventilated-cavity model [S2001]; constant gamma ~ 0.01-0.02 there.
    Here gamma is CALIBRATED on the paper's section 5 case by :func:`calibrate_leakage_constant`.
  - ``"twin-vortex"`` (gravity dominated, sigma Fr_d < 1):
    ``Q_out = k_tv g^2 W_c^2 / (2 pi sigma V^3 b^2)``, ``b`` the spacing of the two trailing
    vortices (taken = D_c). ASSUMPTION: this form is *derived here* from the hollow-vortex picture of
    the twin-vortex closure (Cox & Clayden 1956; Campbell & Hilborne 1958): the cavity's buoyancy
    ``rho g W_c`` is carried as lift by a vortex pair ``rho V Gamma b``, each vortex core is hollow at
    the cavity pressure (Rankine core radius ``a^2 = Gamma^2 / (4 pi^2 sigma V^2)``) and its gas moves
    with the stream, ``Q = 2 pi a^2 V``. The published forms of those authors could not be verified
    here; ``k_tv`` (1 for the idealised argument) is CALIBRATED on the paper's tank rig (section 2)
    by :func:`calibrate_twin_vortex_constant`.
  - ``"none"``: no leakage (a closed cavity; used by the conservation tests).

* Vapour option (``ventilated=False``): no gas, ``p_c = p_v`` and ``sigma = sigma_v``.

References
----------
[P]     The paper (``shared/seed``), sections 2, 3, 5.
[S2001] Semenenko, V.N., "Artificial supercavitation. Physics and calculation", RTO-EN-010
        (Lecture Series "Supercavitating flows"), VKI, 2001: gas-leakage law for the re-entrant-jet
        closure Q_out = gamma V S_c (sigma_v/sigma - 1) [literature, as recalled in
        shared/design/physics-notes.md section 3; not checked against the original text].
[CC1956] Cox, R.N., Clayden, W.A., "Air entrainment at the rear of a steady cavity", Proc. Symp.
        on Cavitation in Hydrodynamics, NPL, London, 1956 (twin-vortex closure).
[CH1958] Campbell, I.J., Hilborne, D.V., "Air entrainment behind artificially inflated cavities",
        Proc. 2nd Symp. on Naval Hydrodynamics, Washington, 1958 (twin-vortex criterion
        sigma Fr_d < 1, as quoted in physics-notes section 3).
[SO1951] Swanson, W.W., O'Neill, J.P., "The stability of an air-maintained cavity behind a stationary
        object in flowing water", Caltech Hydrodynamics Lab. memorandum, 1951 (DTIC AD0208556;
        abstract only seen): disks in a free-surface tunnel; the entrainment coefficient has a
        minimum at the transition from the double-vortex to the re-entrant-jet closure and rises
        steeply towards lower sigma in the double-vortex regime, where gravity matters. Qualitative
        support only for the twin-vortex form (for the eq. (4) cavity it gives Q ~ (1+sigma)/sigma^4).
[Par]   Paryshev, E.V., self-oscillation of ventilated cavities above sigma_v/sigma ~ 2.6 (as quoted by
        physics-notes section 3 and [S2001]); qualitative.

All quantities SI. Pressures absolute [Pa].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from . import constants
from .cavity_steady import SECTION_EXPANSION_CONSTANT, cavity_length_eq4, cavity_max_diameter
from .checks import ParameterError, check_finite, check_positive, check_range, check_scalar, check_scalars
from .fast_paths import ROOT_CONVERGED, ROOT_NAN, brent_root, jit, jitable
from .water import Water, dynamic_pressure_kernel, hydrostatic_pressure_kernel

#: Threshold of sigma_v / sigma above which a ventilated cavity is expected to self-oscillate [1]
#: - [Par], quoted in physics-notes section 3 (approximate; qualitative check only).
PARYSHEV_SELF_OSCILLATION_RATIO = 2.6

#: Froude-number criterion of the twin-vortex closure: sigma * Fr_d < 1 [1] - [CH1958] as quoted in
#: physics-notes section 3.
TWIN_VORTEX_CRITERION = 1.0

#: Smallest cavitation number the gas update accepts [1]: the leakage laws diverge as sigma -> 0+
#: (the gas pressure reaching the ambient pressure), the bracket of the implicit update stops here.
_SIGMA_FLOOR = 1.0e-9

LEAKAGE_LAWS = ("re-entrant-jet", "twin-vortex", "none")


# --------------------------------------------------------------------------------------------------
# Paper cases used for calibration (inputs of the paper's own calculations, not results)
# --------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class CalibrationCase:
    """A steady ventilated cavity whose gas supply is known.

    Attributes
    ----------
    speed : float
        V [m/s].
    depth : float
        H [m].
    sigma : float
        Cavitation number sigma [1].
    supply_rate : float
        Q_in [m^3/s].
    cavitator_diameter : float
        D_n of the (equivalent) cavitator used in eq. (4) [m].
    cone_angle : float
        Cone angle of that cavitator [rad] (pi: disk).
    source : str
        Where the numbers are printed.
    """

    speed: float
    depth: float
    sigma: float
    supply_rate: float
    cavitator_diameter: float
    cone_angle: float
    source: str


#: The paper's section 5 calculation case: V = 120 m/s, H = 10 m, sigma = 0.02, Q_in = 72.125 l/s,
#: cavitators equivalent to the disk D_n^(e) = 70 mm. All cones equivalent to that disk have the
#: cavity of the disk (eq. 4 depends on D_n sqrt(c_x0) only), so the disk is used.
PAPER_SECTION5_CASE = CalibrationCase(
    speed=120.0, depth=10.0, sigma=0.02, supply_rate=72.125e-3, cavitator_diameter=0.070,
    cone_angle=math.pi, source="[P] section 5")

#: The tank rig of the paper's section 2, mid-points of the printed ranges: Q_in 6.4-7.2 l/s,
#: sigma 0.03-0.04, Fr_d 11.5-14.3 (V = Fr_d sqrt(g D_n) = 9.0 m/s at Fr_d = 12.9, inside the
#: towing range 7-10 m/s), H = 150 mm, base diameter 50 mm. ASSUMPTION: the disk model (the cone
#: models give smaller cavities; the printed ranges are for all four models together). The air-flow
#: sensor is at the fan inlet (atmospheric pressure); at this depth and sigma the cavity pressure is
#: within 0.2 % of atmospheric, but the gas in it is at p_c - p_v, 2.3 % below: referred to atmospheric
#: pressure the calibrated k_tv is 2.3 % higher (tested; the default refers it to the cavity gas state).
PAPER_TANK_RIG_CASE = CalibrationCase(
    speed=12.9 * math.sqrt(constants.GRAVITY * 0.050), depth=0.150, sigma=0.035, supply_rate=6.8e-3,
    cavitator_diameter=0.050, cone_angle=math.pi, source="[P] section 2 (mid-points of ranges)")


# --------------------------------------------------------------------------------------------------
# Small pure functions
# --------------------------------------------------------------------------------------------------
def _cone_drag_coefficient_zero_sigma(cone_angle: float) -> float:
    from .cavitator import drag_coefficient_zero_sigma
    return float(drag_coefficient_zero_sigma(cone_angle))


#: The steady cavity of eq. (4), from the cavity module (one formula, one place).
steady_cavity_max_diameter = cavity_max_diameter
steady_cavity_length = cavity_length_eq4


def mid_step_cavity_pressure(current: float, previous: float | None) -> float:
    """The cavity pressure p_c [Pa] a time loop holds over its step from t_n to t_n + h: the value at mid-step,
    extrapolated from the step's start value ``current`` (p_n) and the last step's ``previous`` (p_n-1, the same h),
    ``1.5 p_n - 0.5 p_n-1`` (linear extrapolation to t_n + h/2, the weights of the two-step Adams-Bashforth method:
    Hairer, Norsett, Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., 1993, section III.1; second order
    in h for a smooth p_c); ``current`` at the first step (``previous`` None).

    Why: the gas balance's new p_c is known only after the cavity's step (its volume), so a loop that holds p_n over
    the step couples cavity and gas half a step late, a first-order error in h. Measured 2026-12-14 (the rig at its
    8.5 m/s, 40 deg lower-wall trim, 2.5 s; docs/physics-cavity.md section 2 item 3): the range of p_c 2165 / 1966 /
    1893 / 1846 Pa at h = 1 / 0.5 / 0.25 / 0.1 ms with p_n held, 1775 / 1811 / 1799 / 1805 Pa with this value."""
    if previous is None:
        return current
    return 1.5 * current - 0.5 * previous


def ellipsoid_cavity_volume(max_diameter, length):
    """Volume of an ellipsoid of revolution of diameter D_c and length L_c: pi D_c^2 L_c / 6 [m^3].

    ASSUMPTION for a cavity volume without a cavity model. Until 2026-12-13 it was the volume of the twin-vortex
    law's calibration, which the simulation then fed a different one (docs/rig-runs.md section 26); no part of the
    model uses it now.
    """
    check_positive("max_diameter", max_diameter, "ellipsoid_cavity_volume", "m")
    check_positive("length", length, "ellipsoid_cavity_volume", "m")
    return math.pi * max_diameter ** 2 * length / 6.0


def gas_pressure(gas_mass, free_volume, temperature=constants.GAS_TEMPERATURE,
                 gas_constant=constants.AIR_GAS_CONSTANT, polytropic_exponent=1.0,
                 reference_density=None):
    """Partial pressure of the cavity gas (ideal gas) [Pa].

    Isothermal (``polytropic_exponent = 1``): p_g = m R T / W.
    Polytropic: p_g = K rho^n with rho = m / W and K = R T rho_ref^(1-n), i.e. the gas is at the
    temperature T when its density is ``reference_density`` (the state at initialisation).

    Parameters
    ----------
    gas_mass : float
        m_g [kg], >= 0.
    free_volume : float
        Volume the gas fills, W [m^3], > 0.
    temperature : float
        T [K] (isothermal) or the temperature at the reference density (polytropic).
    gas_constant : float
        Specific gas constant R [J/(kg K)] (air: 287.05, constants.AIR_GAS_CONSTANT).
    polytropic_exponent : float
        n in [1, 1.4] [1]; 1 isothermal, 1.4 adiabatic air.
    reference_density : float, optional
        rho_ref [kg/m^3]; required when n != 1.

    Returns
    -------
    float
        p_g [Pa].
    """
    where = "gas_pressure"
    check_range("gas_mass", gas_mass, 0.0, math.inf, where, "kg")
    check_positive("free_volume", free_volume, where, "m^3")
    check_positive("temperature", temperature, where, "K")
    check_positive("gas_constant", gas_constant, where, "J/(kg K)")
    check_range("polytropic_exponent", polytropic_exponent, 1.0, 1.4, where)
    if polytropic_exponent != 1.0:
        if reference_density is None:
            raise ParameterError(f"{where}: reference_density = None is outside the valid range (0, inf) "
                                 "kg/m^3 (required when polytropic_exponent != 1)")
        check_positive("reference_density", reference_density, where, "kg/m^3")
    return _gas_pressure_kernel(gas_mass, free_volume, temperature, gas_constant, polytropic_exponent,
                                reference_density)


@jitable
def _gas_pressure_kernel(gas_mass, free_volume, temperature, gas_constant, polytropic_exponent,
                         reference_density):
    """:func:`gas_pressure` without argument checks (inner loop of the implicit update)."""
    density = gas_mass / free_volume
    if polytropic_exponent == 1.0:
        return density * gas_constant * temperature
    constant = gas_constant * temperature * reference_density ** (1.0 - polytropic_exponent)
    return constant * density ** polytropic_exponent


def cavity_pressure_from_gas(gas_pressure_value, vapour_pressure=constants.VAPOUR_PRESSURE):
    """p_c = p_g + p_v [Pa] (gas saturated with vapour, Dalton's law) [literature: physics-notes section 3]."""
    check_range("gas_pressure_value", gas_pressure_value, 0.0, math.inf, "cavity_pressure_from_gas", "Pa")
    check_range("vapour_pressure", vapour_pressure, 0.0, math.inf, "cavity_pressure_from_gas", "Pa")
    return gas_pressure_value + vapour_pressure


def vapour_cavitation_number(speed, depth, water: Water = Water()):
    """sigma_v = 2 (p_inf(H) - p_v) / (rho V^2) [1]: the cavitation number of a vapour cavity.

    ``speed`` V [m/s], > 0, and ``depth`` H [m], >= 0: scalars.
    """
    _check_speed_and_depth("vapour_cavitation_number", speed, depth)
    return float(water.cavitation_number(depth, water.vapour_pressure, speed))


def _check_speed_and_depth(where, speed, depth, names=("speed", "depth")):
    """The checks of :func:`vapour_cavitation_number` (V > 0 m/s, H in [0, inf) m, scalars), named ``names``
    and placed at ``where``: a public function that calls it checks first, so that an error names the
    function the caller called (before the review of 2026-12-12 a depth above the surface given to
    ``VentilatedCavityGas.equilibrium_sigma`` was reported by ``vapour_cavitation_number``)."""
    speed_name, depth_name = names
    check_scalars(where, **{speed_name: speed, depth_name: depth})
    check_positive(speed_name, speed, where, "m/s")
    check_range(depth_name, depth, 0.0, math.inf, where, "m")


def froude_number(speed, length, gravity=constants.GRAVITY):
    """Fr = V / sqrt(g l) [1] (Fr_d with l = D_n, [P] section 2).

    ``speed`` V [m/s], > 0; ``length`` l [m], > 0; ``gravity`` g [m/s^2], > 0: scalars.
    """
    check_scalars("froude_number", speed=speed, length=length, gravity=gravity)
    check_positive("speed", speed, "froude_number", "m/s")
    check_positive("length", length, "froude_number", "m")
    check_positive("gravity", gravity, "froude_number", "m/s^2")
    return speed / math.sqrt(gravity * length)


def closure_regime(sigma, froude_d):
    """Cavity closure regime by the criterion sigma Fr_d < 1 [CH1958] (physics-notes section 3).

    Returns
    -------
    str
        ``"twin-vortex"`` if sigma Fr_d < 1 (gravity dominated), else ``"re-entrant-jet"``.

    ``sigma`` [1] and ``froude_d`` [1], > 0: scalars.
    """
    check_scalars("closure_regime", sigma=sigma, froude_d=froude_d)
    check_positive("sigma", sigma, "closure_regime")
    check_positive("froude_d", froude_d, "closure_regime")
    return "twin-vortex" if sigma * froude_d < TWIN_VORTEX_CRITERION else "re-entrant-jet"


def reentrant_jet_leakage(speed, mid_section_area, sigma, vapour_sigma, leakage_constant):
    """Gas leakage of the re-entrant-jet (high-Froude) closure [S2001] [m^3/s at cavity state].

    Q_out = gamma V S_c (sigma_v / sigma - 1) for sigma < sigma_v, 0 for sigma >= sigma_v.

    A collapsed cavity, ``S_c = 0``, leaks nothing: Q_out = 0 (the law's own value; DECISION of the
    degenerate-input review, 2026-12-12, see :func:`leakage_rate`).

    Parameters
    ----------
    speed : float
        V [m/s], > 0.
    mid_section_area : float
        S_c = pi D_c^2 / 4, the cavity mid-section area [m^2], >= 0 (0: collapsed cavity, Q_out = 0).
    sigma : float
        Cavitation number of the ventilated cavity [1], > 0.
    vapour_sigma : float
        sigma_v [1], > 0.
    leakage_constant : float
        gamma [1], >= 0 (CALIBRATED, :func:`calibrate_leakage_constant`).

    Returns
    -------
    float
        Q_out [m^3/s].
    """
    where = "reentrant_jet_leakage"
    check_scalars(where, speed=speed, mid_section_area=mid_section_area, sigma=sigma, vapour_sigma=vapour_sigma,
                   leakage_constant=leakage_constant)
    check_positive("speed", speed, where, "m/s")
    check_range("mid_section_area", mid_section_area, 0.0, math.inf, where, "m^2")
    check_positive("sigma", sigma, where)
    check_positive("vapour_sigma", vapour_sigma, where)
    check_range("leakage_constant", leakage_constant, 0.0, math.inf, where)
    return _reentrant_kernel(speed, mid_section_area, sigma, vapour_sigma, leakage_constant)


@jitable
def _reentrant_kernel(speed, mid_section_area, sigma, vapour_sigma, leakage_constant):
    """:func:`reentrant_jet_leakage` without argument checks."""
    if sigma >= vapour_sigma:
        return 0.0
    return leakage_constant * speed * mid_section_area * (vapour_sigma / sigma - 1.0)


def twin_vortex_leakage(speed, cavity_volume, vortex_spacing, sigma, leakage_constant=1.0,
                        gravity=constants.GRAVITY):
    """Gas leakage through the two trailing vortices of a gravity-dominated cavity [m^3/s].

    Q_out = k_tv g^2 W_c^2 / (2 pi sigma V^3 b^2).

    ASSUMPTION (derived here, see the module docstring and docs/physics-ventilation.md): buoyancy
    carried by a vortex pair (Gamma = g W_c / (V b)), hollow Rankine cores at the cavity pressure,
    gas convected at V; after the twin-vortex picture of [CC1956], [CH1958], whose own forms were
    not verified. ``k_tv`` is CALIBRATED (:func:`calibrate_twin_vortex_constant`).

    ``W_c = 0`` gives Q_out = 0 (no buoyancy, no vortex pair to carry it). ``b = 0`` is an error: the
    circulation ``g W_c / (V b)`` of the lift argument has no meaning without two vortices (for a collapsed
    cavity, D_c = 0 and W_c = 0, :func:`leakage_rate` gives 0).

    Parameters
    ----------
    speed : float
        V [m/s], > 0.
    cavity_volume : float
        W_c, the cavity volume whose buoyancy the vortices carry [m^3], >= 0 (0: Q_out = 0).
    vortex_spacing : float
        b, distance between the two vortices [m], > 0 (D_c by default).
    sigma : float
        [1], > 0.
    leakage_constant : float
        k_tv [1], >= 0.
    gravity : float
        g [m/s^2].

    Returns
    -------
    float
        Q_out [m^3/s].
    """
    where = "twin_vortex_leakage"
    check_positive("speed", speed, where, "m/s")
    check_range("cavity_volume", cavity_volume, 0.0, math.inf, where, "m^3")
    check_positive("vortex_spacing", vortex_spacing, where, "m")
    check_positive("sigma", sigma, where)
    check_range("leakage_constant", leakage_constant, 0.0, math.inf, where)
    check_positive("gravity", gravity, where, "m/s^2")
    return _twin_vortex_kernel(speed, cavity_volume, vortex_spacing, sigma, leakage_constant, gravity)


@jitable
def _twin_vortex_kernel(speed, cavity_volume, vortex_spacing, sigma, leakage_constant, gravity):
    """:func:`twin_vortex_leakage` without argument checks."""
    return (leakage_constant * gravity ** 2 * cavity_volume ** 2
            / (2.0 * math.pi * sigma * speed ** 3 * vortex_spacing ** 2))


def self_oscillation_expected(sigma, vapour_sigma, threshold=PARYSHEV_SELF_OSCILLATION_RATIO):
    """Paryshev's criterion: a ventilated cavity self-oscillates when sigma_v / sigma > ~2.6 [Par].

    Qualitative (the threshold is approximate); a check of the cavity-gas coupling, not a law.

    Returns
    -------
    bool
    """
    check_positive("sigma", sigma, "self_oscillation_expected")
    check_positive("vapour_sigma", vapour_sigma, "self_oscillation_expected")
    return vapour_sigma / sigma > threshold


def cavity_breathing_frequency(cavity_length, free_volume, cavity_pressure, density=constants.WATER_DENSITY,
                               polytropic_exponent=1.0):
    """Natural frequency of the volume ("breathing") oscillation of a ventilated cavity [Hz], lumped.

    Derived here (not from the paper or a verified source) from the two laws the model integrates:
    the unsteady section law of Logvinovich's principle, ``d2S/dt2 = -k (p_inf - p_c) / rho`` with
    ``k = 4 pi / A^2`` (the form behind eq. (7), ``cavity_unsteady``), and the ideal gas of the cavity,
    ``p_g W^n = const`` over a cycle fast against the supply and the leakage. A uniform pressure
    perturbation accelerates every living section alike, ``delta S'' = k delta p_c / rho``; summed over
    the cavity length, ``delta W'' = k L_c delta p_c / rho``; with ``delta p_c = -n p_c delta W / W``::

        f = (1 / 2 pi) sqrt(n k L_c p_c / (rho W))

    Ignored: the sections born and closed within a cycle, the vapour part of p_c (the gas spring is
    strictly ``n p_g``, ``p_g = p_c - p_v``; with ``p_c`` the frequency is ``sqrt(p_c / p_g)`` high, about
    1.2 % in the tank and 2.2 % at the section 5 case, by a review of 2026-12-12; pass ``p_g`` for the
    strict value, as ``cavity_breathing`` does), the leakage and the supply (which set the damping, not the
    frequency), radiation into the water.

    Parameters
    ----------
    cavity_length : float
        L_c [m], > 0.
    free_volume : float
        Gas volume W (cavity volume minus the body inside it) [m^3], > 0.
    cavity_pressure : float
        p_c [Pa] (absolute), > 0.
    density : float
        Water density [kg/m^3].
    polytropic_exponent : float
        n [1] of the gas (1: isothermal, the model's default).

    Returns
    -------
    float
        [Hz]
    """
    where = "cavity_breathing_frequency"
    for name, value in (("cavity_length", cavity_length), ("free_volume", free_volume),
                        ("cavity_pressure", cavity_pressure), ("density", density),
                        ("polytropic_exponent", polytropic_exponent)):
        check_scalar(name, value, where)
        check_positive(name, value, where)
    stiffness = polytropic_exponent * SECTION_EXPANSION_CONSTANT * cavity_length * cavity_pressure / (
        density * free_volume)
    return math.sqrt(stiffness) / (2.0 * math.pi)


def _steady_mid_section_area(case: CalibrationCase, sigma: float) -> float:
    c_x0 = _cone_drag_coefficient_zero_sigma(case.cone_angle)
    d_c = steady_cavity_max_diameter(case.cavitator_diameter, c_x0, sigma)
    return math.pi * d_c ** 2 / 4.0


def supply_volume_at_cavity(supply_rate, supply_pressure, cavity_gas_pressure):
    """Convert a supply volume rate referred to ``supply_pressure`` to the cavity gas state [m^3/s].

    Isothermal ideal gas: Q_cavity = Q p_supply / p_g. ``supply_pressure = None`` means the supply is
    already referred to the cavity gas (returned unchanged).
    """
    check_range("supply_rate", supply_rate, 0.0, math.inf, "supply_volume_at_cavity", "m^3/s")
    if supply_pressure is None:
        return supply_rate
    check_positive("supply_pressure", supply_pressure, "supply_volume_at_cavity", "Pa")
    check_positive("cavity_gas_pressure", cavity_gas_pressure, "supply_volume_at_cavity", "Pa")
    return supply_rate * supply_pressure / cavity_gas_pressure


def calibrate_leakage_constant(case: CalibrationCase = PAPER_SECTION5_CASE, water: Water = Water(),
                               supply_pressure=None):
    """CALIBRATED gamma of the re-entrant-jet law from a steady case with known supply.

    At equilibrium Q_in (at cavity state) = gamma V S_c (sigma_v/sigma - 1), S_c = pi D_c^2/4 with
    D_c from eq. (4). With the paper's section 5 case (default) and the supply referred to the
    cavity gas (``supply_pressure=None``), gamma = 0.0096 (physics-notes section 3 expects ~0.0096;
    the literature value is ~0.01). Referred to atmospheric pressure (``supply_pressure=101325``)
    the same numbers need gamma = 0.018. This is a calibration, not a validation.

    Parameters
    ----------
    case : CalibrationCase
        Steady case (default: the paper's section 5).
    water : Water
    supply_pressure : float or None
        Pressure the printed Q_in refers to [Pa]; None: the cavity gas pressure (default, DECISION).

    Returns
    -------
    float
        gamma [1].
    """
    _check_speed_and_depth("calibrate_leakage_constant", case.speed, case.depth, ("case.speed", "case.depth"))
    sigma_v = vapour_cavitation_number(case.speed, case.depth, water)
    if case.sigma >= sigma_v:
        raise ParameterError(f"calibrate_leakage_constant: sigma = {case.sigma!r} is outside the valid "
                             f"range (0, {sigma_v:g}) (must be below the vapour cavitation number)")
    q_in = _case_supply_at_cavity(case, water, supply_pressure)
    area = _steady_mid_section_area(case, case.sigma)
    return q_in / (case.speed * area * (sigma_v / case.sigma - 1.0))


def _case_supply_at_cavity(case: CalibrationCase, water: Water, supply_pressure) -> float:
    """The supply Q_in of ``case`` referred to its cavity gas state [m^3/s] (:func:`supply_volume_at_cavity`
    at p_g = p_c - p_v, p_c from the case's sigma, depth and speed; ``supply_pressure`` [Pa] or None)."""
    p_c = water.cavity_pressure_for_sigma(case.depth, case.sigma, case.speed)
    return supply_volume_at_cavity(case.supply_rate, supply_pressure, p_c - water.vapour_pressure)


def calibration_cavity_volume(case: CalibrationCase = PAPER_TANK_RIG_CASE) -> float:
    """The cavity volume W_c [m^3] :func:`calibrate_twin_vortex_constant` gives the twin-vortex law: the steady
    cavity of eqs. (6)-(8) at the case's sigma (``cavity_steady.steady_cavity_volume``), the volume the simulation
    gives the same law (``Simulation._steady_volume``), so that the model returns the case's sigma at the case's
    supply. Until 2026-12-13 the fit used an ellipsoid on eq. (4)'s D_c and L_c (86.7 l against 99.7 l at the tank
    case: the model's disk was then at sigma = 0.0378 there, not the fitted 0.035; docs/rig-runs.md section 26)."""
    from .cavity_steady import steady_cavity_volume

    return steady_cavity_volume(case.cavitator_diameter, case.cone_angle, case.sigma)


def calibrate_twin_vortex_constant(case: CalibrationCase = PAPER_TANK_RIG_CASE, water: Water = Water(),
                                   supply_pressure=None):
    """CALIBRATED k_tv of :func:`twin_vortex_leakage` from a steady case with known supply.

    Default: the paper's tank rig, section 2 (mid-points of the printed ranges; see
    :data:`PAPER_TANK_RIG_CASE`). Cavity volume of the steady profile, eqs. (6)-(8)
    (:func:`calibration_cavity_volume`, the volume the simulation gives the law); b = D_c of eq. (4). The tank rig's sigma Fr_d is about 0.45 (< 1, twin-vortex regime).
    At equilibrium the supply at cavity state equals the leakage (as :func:`calibrate_leakage_constant`).

    Parameters
    ----------
    case : CalibrationCase
        Steady case (default: the paper's tank rig).
    water : Water
    supply_pressure : float or None
        Pressure the case's Q_in refers to [Pa]; None: the cavity gas pressure (default). In the tank the
        cavity pressure is within 0.2 % of atmospheric but its gas (p_c - p_v) 2.3 % below it, so k_tv referred
        to atmospheric pressure is 2.3 % higher.

    Returns
    -------
    float
        k_tv [1].
    """
    c_x0 = _cone_drag_coefficient_zero_sigma(case.cone_angle)
    d_c = float(steady_cavity_max_diameter(case.cavitator_diameter, c_x0, case.sigma))
    unit_leakage = twin_vortex_leakage(case.speed, calibration_cavity_volume(case), d_c, case.sigma, 1.0,
                                       water.gravity)
    return _case_supply_at_cavity(case, water, supply_pressure) / unit_leakage


def leakage_rate(law, *, speed, sigma, vapour_sigma, max_diameter, cavity_volume, leakage_constant,
                 gravity=constants.GRAVITY):
    """Gas leakage Q_out [m^3/s] by the named law (one of :data:`LEAKAGE_LAWS`).

    ``max_diameter`` gives S_c = pi D_c^2/4 (re-entrant jet) and the vortex spacing b = D_c
    (twin vortex). For sigma >= sigma_v (gas pressure <= 0) every law gives 0.

    Collapsed cavity (DECISION of the degenerate-input review, 2026-12-12): ``D_c = 0`` is a cavity that
    has shrunk to nothing, and it leaks nothing, Q_out = 0: the re-entrant-jet law's own value (S_c = 0),
    and for the twin-vortex law the limit of W_c^2 / D_c^2 as a cavity of volume W_c ~ D_c^2 L_c shrinks,
    so that law needs ``cavity_volume = 0`` with it. ``D_c = 0`` with ``W_c > 0`` under the twin-vortex
    law is no cavity (a volume without a diameter; the law would give an infinite leakage, which emptied
    the cavity in one step before this review): :class:`ParameterError`.

    Parameters
    ----------
    law : str
        One of :data:`LEAKAGE_LAWS`.
    speed : float
        V [m/s], > 0.
    sigma : float
        Cavitation number of the cavity [1], > 0.
    vapour_sigma : float
        sigma_v [1], > 0.
    max_diameter : float
        D_c [m], >= 0 (0: collapsed cavity, see above).
    cavity_volume : float
        W_c [m^3], >= 0 (used by the twin-vortex law only).
    leakage_constant : float
        gamma or k_tv [1], >= 0.
    gravity : float
        g [m/s^2], > 0.

    Returns
    -------
    float
        Q_out [m^3/s] at cavity state, >= 0.
    """
    where = "leakage_rate"
    if law not in LEAKAGE_LAWS:
        raise ParameterError(f"{where}: law = {law!r} is outside the valid range {LEAKAGE_LAWS}")
    check_scalars(where, speed=speed, sigma=sigma, vapour_sigma=vapour_sigma, max_diameter=max_diameter,
                   cavity_volume=cavity_volume, leakage_constant=leakage_constant, gravity=gravity)
    check_positive("speed", speed, where, "m/s")
    check_positive("sigma", sigma, where)
    check_positive("vapour_sigma", vapour_sigma, where)
    check_range("max_diameter", max_diameter, 0.0, math.inf, where, "m")
    check_range("cavity_volume", cavity_volume, 0.0, math.inf, where, "m^3")
    check_range("leakage_constant", leakage_constant, 0.0, math.inf, where)
    check_positive("gravity", gravity, where, "m/s^2")
    if law == "twin-vortex" and max_diameter == 0.0 and cavity_volume > 0.0:
        raise ParameterError(f"{where}: max_diameter = {max_diameter!r} is outside the valid range (0, inf] m "
                             f"for cavity_volume = {cavity_volume!r} m^3 > 0 (twin-vortex law: a cavity with a "
                             "volume has a diameter; D_c = 0 only with cavity_volume = 0, a collapsed cavity)")
    return _leakage_kernel(law, float(speed), float(sigma), float(vapour_sigma), float(max_diameter),
                           float(cavity_volume), float(leakage_constant), float(gravity))


@jitable
def _leakage_kernel(law, speed, sigma, vapour_sigma, max_diameter, cavity_volume, leakage_constant, gravity):
    """:func:`leakage_rate` without argument checks (inner loop)."""
    if law == "none" or sigma >= vapour_sigma:
        return 0.0
    if law == "re-entrant-jet":
        return _reentrant_kernel(speed, math.pi * max_diameter ** 2 / 4.0, sigma, vapour_sigma,
                                 leakage_constant)
    if max_diameter <= 0.0:  # collapsed (W_c = 0: 0); D_c = 0 with W_c > 0 is rejected by the public checks
        return 0.0 if cavity_volume <= 0.0 else math.inf
    return _twin_vortex_kernel(speed, cavity_volume, max_diameter, sigma, leakage_constant, gravity)


# --------------------------------------------------------------------------------------------------
# The object that owns the gas mass
# --------------------------------------------------------------------------------------------------
class VentilatedCavityGas:
    """Gas content of a ventilated cavity; integrates the gas mass balance.

    Parameters
    ----------
    water : Water
        Ambient water (density, vapour and atmospheric pressure, gravity).
    leakage_law : str
        One of :data:`LEAKAGE_LAWS` (default ``"re-entrant-jet"``).
    leakage_constant : float, optional
        gamma (re-entrant jet) or k_tv (twin vortex) [1]; default: CALIBRATED at construction by
        :func:`calibrate_leakage_constant` / :func:`calibrate_twin_vortex_constant` on the paper's
        cases (computed, never typed in), with the paper's supply referred to ``supply_pressure`` as this
        gas's supply is (so the calibration case is an equilibrium whatever the reference: at the section 5
        case gamma = 0.00964 with None, 0.0184 with p_atm). Until 2026-12-12 the constant was calibrated with
        the cavity reference whatever ``supply_pressure`` said (no caller in the model gave one).
    ventilated : bool
        False: vapour cavity (no gas, p_c = p_v, sigma = sigma_v).
    polytropic_exponent : float
        n in [1, 1.4]; 1 isothermal (default).
    temperature : float
        Gas temperature [K] (constants.GAS_TEMPERATURE, ASSUMPTION: water temperature).
    gas_constant : float
        [J/(kg K)], air by default.
    supply_pressure : float or None
        Pressure the supply volume rate is referred to [Pa]; None: the current cavity gas state
        (DECISION, see module docstring). Note: with None an empty cavity cannot be filled
        (mdot_in = rho_g Q_in = 0); give a pressure to start from no gas.

    Notes
    -----
    :meth:`advance` is backward Euler in the gas mass, solved exactly (bracketed root,
    ``fast_paths.brent_root``, compiled) for the new mass with the new volume and flow state. It is
    unconditionally stable, which matters because the relaxation time W / (dQ_out/dp p) becomes
    small for small cavities (stiff); it is first order in dt. The free volume is an input of each
    step, so volume changes are exact (the pressure follows from m/W).
    """

    def __init__(self, water: Water = Water(), leakage_law: str = "re-entrant-jet", leakage_constant=None,
                 ventilated: bool = True, polytropic_exponent: float = 1.0,
                 temperature: float = constants.GAS_TEMPERATURE,
                 gas_constant: float = constants.AIR_GAS_CONSTANT, supply_pressure=None):
        where = "VentilatedCavityGas"
        if leakage_law not in LEAKAGE_LAWS:
            raise ParameterError(f"{where}: leakage_law = {leakage_law!r} is outside the valid range "
                                 f"{LEAKAGE_LAWS}")
        check_range("polytropic_exponent", polytropic_exponent, 1.0, 1.4, where)
        check_positive("temperature", temperature, where, "K")
        check_positive("gas_constant", gas_constant, where, "J/(kg K)")
        if supply_pressure is not None:
            check_positive("supply_pressure", supply_pressure, where, "Pa")
        if leakage_constant is None:  # calibrated with the supply referred as this gas refers it
            if leakage_law == "re-entrant-jet":
                leakage_constant = calibrate_leakage_constant(water=water, supply_pressure=supply_pressure)
            elif leakage_law == "twin-vortex":
                leakage_constant = calibrate_twin_vortex_constant(water=water, supply_pressure=supply_pressure)
            else:
                leakage_constant = 0.0
        check_range("leakage_constant", leakage_constant, 0.0, math.inf, where)
        self.water = water
        self.leakage_law = leakage_law
        self.leakage_constant = float(leakage_constant)
        self.ventilated = bool(ventilated)
        self.polytropic_exponent = float(polytropic_exponent)
        self.temperature = float(temperature)
        self.gas_constant = float(gas_constant)
        self.supply_pressure = supply_pressure
        self.gas_mass = 0.0                 # m_g [kg]
        self.free_volume = 1.0              # W [m^3] of the last update
        self.reference_density = None       # rho_ref [kg/m^3] of the polytropic law
        self.time = 0.0                     # [s]

    # ---- pressures -------------------------------------------------------------------------------
    def _gas_pressure(self, gas_mass, free_volume):
        if not self.ventilated:
            return 0.0
        return _gas_pressure_kernel(gas_mass, free_volume, self.temperature, self.gas_constant,
                                    self.polytropic_exponent, self.reference_density)

    def _gas_density_for_pressure(self, p_g):
        """rho_g [kg/m^3] at gas pressure p_g (inverse of the equation of state)."""
        return _gas_density_kernel(p_g, self.temperature, self.gas_constant, self.polytropic_exponent,
                                   self.reference_density)

    @property
    def gas_pressure(self) -> float:
        """p_g [Pa] at the last update."""
        return self._gas_pressure(self.gas_mass, self.free_volume)

    @property
    def cavity_pressure(self) -> float:
        """p_c = p_g + p_v [Pa] at the last update."""
        return self.gas_pressure + self.water.vapour_pressure

    def cavitation_number(self, speed, depth) -> float:
        """sigma = 2 (p_inf(H) - p_c) / (rho V^2) from the cavity pressure (not prescribed) [1].

        ``speed`` V [m/s], > 0; ``depth`` H [m], >= 0 (a depth above the surface, or nan, is an error: it
        gave a negative or nan sigma before the review of 2026-12-12).
        """
        check_positive("speed", speed, "VentilatedCavityGas.cavitation_number", "m/s")
        check_range("depth", depth, 0.0, math.inf, "VentilatedCavityGas.cavitation_number", "m")
        return float(self.water.cavitation_number(depth, self.cavity_pressure, speed))

    # ---- initialisation --------------------------------------------------------------------------
    def initialize_for_sigma(self, sigma, free_volume, speed, depth):
        """Fill the cavity with the gas mass that gives cavitation number ``sigma``.

        Sets the polytropic reference density to the resulting density.
        """
        where = "VentilatedCavityGas.initialize_for_sigma"
        check_positive("free_volume", free_volume, where, "m^3")
        check_positive("speed", speed, where, "m/s")
        check_range("depth", depth, 0.0, math.inf, where, "m")
        self.free_volume = float(free_volume)
        if not self.ventilated:
            self.gas_mass = 0.0
            return
        sigma_v = vapour_cavitation_number(speed, depth, self.water)
        check_range("sigma", sigma, 0.0, sigma_v, where, low_inclusive=False)
        p_c = self.water.cavity_pressure_for_sigma(depth, sigma, speed)
        p_g = p_c - self.water.vapour_pressure
        density = p_g / (self.gas_constant * self.temperature)
        self.reference_density = density if self.polytropic_exponent != 1.0 else None
        self.gas_mass = density * self.free_volume

    def equilibrium_sigma(self, supply_rate, speed, depth, max_diameter, cavity_volume=None):
        """Cavitation number at which the leakage balances the supply [1].

        Parameters
        ----------
        supply_rate : float
            Q_in [m^3/s], > 0 (referred as set by ``supply_pressure``).
        speed, depth : float
            V [m/s], > 0, and H [m], >= 0.
        max_diameter : float or callable
            D_c [m], > 0, or a function D_c(sigma) [m] with values > 0 (e.g. eq. 4 for the steady cavity).
        cavity_volume : float or callable, optional
            W_c [m^3] or W_c(sigma); required, and > 0, by the twin-vortex law (ignored by the re-entrant
            jet, but checked, >= 0, when given).

        Returns
        -------
        float
            sigma in (0, sigma_v).

        Raises
        ------
        ParameterError
            For an argument outside its range; a collapsed cavity (``D_c = 0``, or ``W_c = 0`` or no
            ``cavity_volume`` for the twin-vortex law) leaks nothing (:func:`leakage_rate`), so no supply
            can be balanced: the error names ``max_diameter`` / ``cavity_volume``, not the supply (before
            the review of 2026-12-12 it blamed ``supply_rate``, and a negative D_c was taken as |D_c|).
        """
        return self._equilibrium_sigma("VentilatedCavityGas.equilibrium_sigma", supply_rate, speed, depth,
                                       max_diameter, cavity_volume)

    def _equilibrium_sigma(self, where, supply_rate, speed, depth, max_diameter, cavity_volume):
        """:meth:`equilibrium_sigma`, its errors naming ``where`` (the public method the caller called)."""
        check_positive("supply_rate", supply_rate, where, "m^3/s")
        _check_speed_and_depth(where, speed, depth)
        sigma_v = vapour_cavitation_number(speed, depth, self.water)
        if self.leakage_law == "none":
            raise ParameterError(f"{where}: leakage_law = 'none' is outside the valid range "
                                 "('re-entrant-jet', 'twin-vortex') (no equilibrium without leakage)")
        twin_vortex = self.leakage_law == "twin-vortex"
        if cavity_volume is None and twin_vortex:
            raise ParameterError(f"{where}: cavity_volume = None is outside the valid range (0, inf] m^3 "
                                 "(the twin-vortex law needs the cavity volume)")

        def checked(name, value, unit, positive):
            """``value`` [unit] as a float, > 0 (``positive``) or >= 0, else the error naming ``name``."""
            value = float(value)
            if not ((value > 0.0 if positive else value >= 0.0) and value < math.inf):
                check_range(name, value, 0.0, math.inf, where, unit, low_inclusive=not positive)
            return value

        def diameter(sigma):
            if callable(max_diameter):
                return checked(f"max_diameter({sigma!r})", max_diameter(sigma), "m", True)
            return max_diameter

        def volume(sigma):
            if cavity_volume is None:
                return 0.0
            if callable(cavity_volume):
                return checked(f"cavity_volume({sigma!r})", cavity_volume(sigma), "m^3", twin_vortex)
            return cavity_volume

        if not callable(max_diameter):
            max_diameter = checked("max_diameter", max_diameter, "m", True)
        if cavity_volume is not None and not callable(cavity_volume):
            cavity_volume = checked("cavity_volume", cavity_volume, "m^3", twin_vortex)
        q_dyn = float(self.water.dynamic_pressure(speed))
        p_inf = float(self.water.pressure_at_depth(depth))

        def rates(sigma):
            """(Q_in, Q_out) at sigma [m^3/s at the cavity gas state]."""
            p_g = p_inf - sigma * q_dyn - self.water.vapour_pressure
            q_in = supply_volume_at_cavity(supply_rate, self.supply_pressure, p_g)
            q_out = leakage_rate(self.leakage_law, speed=speed, sigma=sigma, vapour_sigma=sigma_v,
                                 max_diameter=diameter(sigma), cavity_volume=volume(sigma),
                                 leakage_constant=self.leakage_constant, gravity=self.water.gravity)
            return q_in, q_out

        def imbalance(sigma):
            q_in, q_out = rates(sigma)
            return q_out - q_in

        low = max(_SIGMA_FLOOR, 1e-6 * sigma_v)
        high = sigma_v * (1.0 - 1e-12)
        if imbalance(low) * imbalance(high) > 0.0:
            (in_low, out_low), (in_high, out_high) = rates(low), rates(high)
            raise ParameterError(
                f"{where}: supply_rate = {supply_rate!r} m^3/s is outside the valid range of rates the "
                f"{self.leakage_law} leakage can balance for this cavity: between sigma = {low:.3g} and sigma_v = "
                f"{sigma_v:.4g} the leakage runs from {out_low:.4g} to {out_high:.4g} m^3/s against a supply of "
                f"{in_low:.4g} to {in_high:.4g} m^3/s at the cavity's state (no crossing)")
        return brentq(imbalance, low, high, xtol=1e-14, rtol=1e-13, maxiter=200)

    def initialize_for_supply(self, supply_rate, free_volume, speed, depth, max_diameter, cavity_volume=None):
        """Start at the equilibrium of supply and leakage (see :meth:`equilibrium_sigma`).

        Returns
        -------
        float
            The equilibrium sigma [1].
        """
        sigma = self._equilibrium_sigma("VentilatedCavityGas.initialize_for_supply", supply_rate, speed, depth,
                                        max_diameter, cavity_volume)
        self.initialize_for_sigma(sigma, free_volume, speed, depth)
        return sigma

    # ---- time stepping ---------------------------------------------------------------------------
    def mass_rates(self, gas_mass, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter):
        """Supply and leakage mass rates (mdot_in, mdot_out) [kg/s] at gas mass ``gas_mass`` [kg], >= 0.

        The other arguments as :meth:`advance` (same checks: D_c > 0, W_c > 0 for the twin-vortex law).
        """
        where = "VentilatedCavityGas.mass_rates"
        check_range("gas_mass", gas_mass, 0.0, math.inf, where, "kg")
        self._check_step_inputs(where, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter)
        return _mass_rates_kernel(gas_mass, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter,
                                  self._kernel_values())

    def _kernel_values(self) -> np.ndarray:
        """The gas model's constants as the float array of :func:`_mass_rates_kernel` (names as indices,
        None as nan)."""
        water = self.water
        return np.array((float(self.ventilated), self.temperature, self.gas_constant, self.polytropic_exponent,
                         math.nan if self.reference_density is None else self.reference_density,
                         math.nan if self.supply_pressure is None else self.supply_pressure,
                         LEAKAGE_LAWS.index(self.leakage_law), self.leakage_constant, water.atmospheric_pressure,
                         water.density, water.gravity, water.vapour_pressure), dtype=float)

    def _check_step_inputs(self, where, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter):
        """The checks of :meth:`advance`, :meth:`derivative` and :meth:`mass_rates`.

        The gas fills ``free_volume > 0``, part of the cavity, so the cavity has not collapsed: D_c > 0, and
        the twin-vortex law (which uses it) needs W_c > 0. DECISION of the degenerate-input review
        (2026-12-12): before it, D_c = 0 was accepted and the twin-vortex kernel's infinite leakage emptied
        the cavity in one step (p_c -> p_v), while the re-entrant jet silently stopped leaking.
        """
        check_range("supply_rate", supply_rate, 0.0, math.inf, where, "m^3/s")
        check_range("cavity_volume", cavity_volume, 0.0, math.inf, where, "m^3",
                    low_inclusive=self.leakage_law != "twin-vortex")
        check_positive("free_volume", free_volume, where, "m^3")
        check_positive("speed", speed, where, "m/s")
        check_range("depth", depth, 0.0, math.inf, where, "m")
        check_positive("max_diameter", max_diameter, where, "m")

    def relaxation_time(self, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter):
        """Relaxation time of the gas content at the current gas mass, the cavity held [s].

        tau = -1 / (d(mdot_in - mdot_out)/dm_g), the derivative at fixed W, W_c, D_c, V, H (linearised mass
        balance; derived here). Isothermal, re-entrant jet, at an equilibrium: tau = W / (p_g dQ_out/dp_g)
        with the supply referred to the cavity gas (mdot_in = rho_g Q_in grows with m_g as rho_g Q_out
        does), W / (Q_out + p_g dQ_out/dp_g) with a fixed mass rate (``supply_pressure`` given). Evaluated
        by a central difference of :meth:`mass_rates` (relative step 1e-6). Arguments as :meth:`advance`.

        Returns
        -------
        float
            tau [s]; inf when the balance does not restore (derivative >= 0).

        Raises
        ------
        ParameterError
            For a vapour cavity (``ventilated=False``: no gas content) or no gas (m_g = 0), and the
            checks of :meth:`mass_rates`.
        """
        where = "VentilatedCavityGas.relaxation_time"
        if not self.ventilated or self.gas_mass <= 0.0:
            raise ParameterError(f"{where}: gas_mass = {self.gas_mass!r} is outside the valid range (0, inf) kg "
                                 f"(ventilated = {self.ventilated}: a relaxation time needs gas in the cavity)")
        step = 1e-6 * self.gas_mass
        rates = [self.mass_rates(self.gas_mass + sign * step, supply_rate, cavity_volume, free_volume, speed, depth,
                                 max_diameter) for sign in (1.0, -1.0)]
        slope = ((rates[0][0] - rates[0][1]) - (rates[1][0] - rates[1][1])) / (2.0 * step)  # [1/s]
        return -1.0 / slope if slope < 0.0 else math.inf

    def derivative(self, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter):
        """dm_g/dt = mdot_in - rho_g Q_out [kg/s] at the current gas mass (0 for a vapour cavity)."""
        self._check_step_inputs("VentilatedCavityGas.derivative", supply_rate, cavity_volume, free_volume,
                                speed, depth, max_diameter)
        if not self.ventilated:
            return 0.0
        mdot_in, mdot_out = _mass_rates_kernel(self.gas_mass, supply_rate, cavity_volume, free_volume, speed, depth,
                                               max_diameter, self._kernel_values())
        return mdot_in - mdot_out

    def advance(self, dt, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter):
        """Advance the gas mass by ``dt`` (backward Euler, exact root; see class notes).

        Parameters
        ----------
        dt : float
            Step [s], > 0.
        supply_rate : float
            Q_in [m^3/s] over the step (referred as set by ``supply_pressure``).
        cavity_volume : float
            W_c, whole cavity volume [m^3], >= 0 (> 0 for the twin-vortex law, which uses it).
        free_volume : float
            W, volume the gas fills at the end of the step [m^3], > 0.
        speed, depth : float
            V [m/s], > 0, and the depth H [m], >= 0, that sets p_inf for sigma.
        max_diameter : float
            D_c [m], > 0 (a cavity that holds gas has not collapsed; :meth:`_check_step_inputs`).

        Returns
        -------
        float
            The new cavity pressure p_c [Pa].
        """
        where = "VentilatedCavityGas.advance"
        check_positive("dt", dt, where, "s")
        self._check_step_inputs(where, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter)
        mass, status = _gas_step_entry(float(self.gas_mass), float(dt), float(supply_rate), float(cavity_volume),
                                       float(free_volume), float(speed), float(depth), float(max_diameter),
                                       self._kernel_values())
        self.accept_step(dt, mass, status, free_volume, depth, supply_rate, where)
        return self.cavity_pressure

    def accept_step(self, dt, mass, status, free_volume, depth, supply_rate, where):
        """Take the result of one :func:`_gas_step_kernel` step (from :meth:`advance` or a compiled caller):
        raise for a failed ``status`` (:meth:`raise_for_status`), else advance the time by ``dt`` [s] and store
        the gas mass [kg] and the free volume [m^3]."""
        self.time += dt
        self.raise_for_status(status, mass, depth, supply_rate, where)
        self.gas_mass = mass
        self.free_volume = float(free_volume)

    @staticmethod
    def raise_for_status(status, mass, depth, supply_rate, where):
        """The error of a failed :func:`_gas_step_kernel` (status), or nothing for status 0."""
        if status == ROOT_CONVERGED:
            return
        if status == _GAS_SHALLOW:
            raise ParameterError(f"{where}: depth = {depth!r} is outside the valid range of depths with "
                                 "ambient pressure above the vapour pressure")
        if status == _GAS_TOO_MUCH:
            raise ParameterError(f"{where}: the gas pressure would exceed the ambient pressure at the cavitator's "
                                 f"depth {depth:.4g} m (sigma <= 0, cavity undefined): the supply (supply_rate = "
                                 f"{supply_rate:.4g} m^3/s) is more than the cavity's leakage takes, or the cavity's "
                                 "pressure swings (the breathing mode) took it above ambient; valid: sigma > 0")
        if status == ROOT_NAN:
            raise ValueError(f"{where}: the gas balance is nan at gas mass {mass!r} kg; the solver cannot continue")
        raise RuntimeError(f"{where}: the gas balance did not converge in 200 iterations, value is {mass!r}")

    # ---- state -----------------------------------------------------------------------------------
    def get_state(self) -> dict:
        """JSON-safe state."""
        return {"gas_mass": float(self.gas_mass), "free_volume": float(self.free_volume),
                "reference_density": None if self.reference_density is None else float(self.reference_density),
                "time": float(self.time)}

    def set_state(self, state: dict) -> None:
        """Restore a state from :meth:`get_state`."""
        where = "VentilatedCavityGas.set_state"
        check_range("gas_mass", state["gas_mass"], 0.0, math.inf, where, "kg")
        check_positive("free_volume", state["free_volume"], where, "m^3")
        check_finite("time", state["time"], where)
        self.gas_mass = float(state["gas_mass"])
        self.free_volume = float(state["free_volume"])
        ref = state.get("reference_density")
        self.reference_density = None if ref is None else float(ref)
        self.time = float(state["time"])


@jitable
def _mass_rates_kernel(gas_mass, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter, values):
    """Kernel of :meth:`VentilatedCavityGas.mass_rates` (floats; ``values`` its ``_kernel_values``)."""
    (ventilated, temperature, gas_constant, polytropic_exponent, reference_density, supply_pressure, law,
     leakage_constant, atmospheric_pressure, water_density, gravity, vapour_pressure) = (
        values[0], values[1], values[2], values[3], values[4], values[5], values[6], values[7], values[8], values[9],
        values[10], values[11])
    if ventilated != 0.0:
        p_g = _gas_pressure_kernel(gas_mass, free_volume, temperature, gas_constant, polytropic_exponent,
                                   reference_density)
    else:
        p_g = 0.0
    density = gas_mass / free_volume
    if math.isnan(supply_pressure):  # referred to the current cavity gas state
        mdot_in = density * supply_rate
    else:
        mdot_in = supply_pressure * supply_rate / (gas_constant * temperature)
    p_inf = atmospheric_pressure + water_density * gravity * depth
    q_dyn = 0.5 * water_density * speed * speed
    sigma = (p_inf - p_g - vapour_pressure) / q_dyn
    sigma_v = (p_inf - vapour_pressure) / q_dyn
    if sigma <= 0.0:
        return mdot_in, math.inf
    q_out = _leakage_kernel(LEAKAGE_LAWS[int(law)], speed, sigma, sigma_v, max_diameter, cavity_volume,
                            leakage_constant, gravity)
    return mdot_in, density * q_out


@jitable
def _gas_residual(m_new, arguments):
    """Backward-Euler residual of the gas mass, m_new - m_old - dt (mdot_in - mdot_out)(m_new)."""
    m_old, dt, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter, values = arguments
    mdot_in, mdot_out = _mass_rates_kernel(m_new, supply_rate, cavity_volume, free_volume, speed, depth,
                                           max_diameter, values)
    return m_new - m_old - dt * (mdot_in - mdot_out)


#: Statuses of :func:`_gas_step_kernel` beyond those of ``fast_paths.brent_root``.
_GAS_TOO_MUCH, _GAS_SHALLOW = 10, 11


@jitable
def _gas_density_kernel(p_g, temperature, gas_constant, polytropic_exponent, reference_density):
    """rho_g [kg/m^3] at gas pressure p_g (inverse of the equation of state; floats)."""
    n = polytropic_exponent
    if n == 1.0:
        return p_g / (gas_constant * temperature)
    constant = gas_constant * temperature * reference_density ** (1.0 - n)
    return (p_g / constant) ** (1.0 / n)


@jitable
def _gas_step_kernel(m_old, dt, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter, values):
    """The new gas mass of :meth:`VentilatedCavityGas.advance` (floats, no checks; ``values`` its
    ``_kernel_values``): backward Euler in the gas mass, solved exactly, (mass, status) with status 0
    or the error that :meth:`VentilatedCavityGas.raise_for_status` raises.

    The root of :func:`_gas_residual` is bracketed by no gas (p_g = 0, sigma = sigma_v) and the gas
    at p_c = p_inf (sigma -> 0).
    """
    (ventilated, temperature, gas_constant, polytropic_exponent, reference_density, supply_pressure, law,
     atmospheric_pressure, water_density, gravity, vapour_pressure) = (
        values[0], values[1], values[2], values[3], values[4], values[5], values[6], values[8], values[9],
        values[10], values[11])
    if ventilated == 0.0:
        return m_old, ROOT_CONVERGED
    if LEAKAGE_LAWS[int(law)] == "none" and not math.isnan(supply_pressure):
        return m_old + dt * supply_pressure * supply_rate / (gas_constant * temperature), ROOT_CONVERGED
    q_dyn = dynamic_pressure_kernel(water_density, speed)
    p_g_max = (hydrostatic_pressure_kernel(atmospheric_pressure, water_density, gravity, depth) - vapour_pressure
               - _SIGMA_FLOOR * q_dyn)
    if p_g_max <= 0.0:
        return m_old, _GAS_SHALLOW
    m_high = _gas_density_kernel(p_g_max, temperature, gas_constant, polytropic_exponent,
                                 reference_density) * free_volume
    arguments = (m_old, dt, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter, values)
    r_low, r_high = _gas_residual(0.0, arguments), _gas_residual(m_high, arguments)
    if r_high < 0.0:
        return 0.0, _GAS_TOO_MUCH
    if r_low >= 0.0:
        return 0.0, ROOT_CONVERGED
    return brent_root(_gas_residual, 0.0, m_high, arguments, 1e-15 * max(m_high, 1e-30), 1e-14, 200)


@jit
def _gas_step_entry(m_old, dt, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter, values):
    """Compiled entry point of :func:`_gas_step_kernel` (:meth:`VentilatedCavityGas.advance`)."""
    return _gas_step_kernel(m_old, dt, supply_rate, cavity_volume, free_volume, speed, depth, max_diameter, values)
