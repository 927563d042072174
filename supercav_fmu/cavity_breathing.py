"""Linear stability of the breathing mode of a ventilated cavity (gas spring + Logvinovich sections).

``ventilation.cavity_breathing_frequency`` gives the lumped *frequency* of the volume oscillation of
the model's ventilated cavity. This module gives its complex growth rate ``s`` (frequency and growth
/ decay rate) from the same laws, linearised about a steady cavity, with the memory of each section's
birth and the leakage laws' partial derivatives. Everything here is DERIVED HERE from the laws the
model integrates (docs/rig-runs.md section 12, with the comparison against the time loop):

* **Sections** (``cavity_unsteady``, Logvinovich's principle, [P] section 3): every living section
  obeys ``d2S/dt2 = -k (p_inf(depth at birth) - p_c(t)) / rho``, ``k = 4 pi / A^2``; it is born with
  ``S = S_1`` and ``dS/dt = (2 pi / A) R_n V sqrt(c_x0)``, neither of which depends on p_c. A uniform
  perturbation ``dp_c(t)`` therefore changes a section of age ``a`` by::

      dS(a, t) = (k / rho) * integral_{t-a}^{t} (t - t') dp_c(t') dt'         (zero at birth)

  and with ``dp_c = P exp(s t)``, ``dS(a, t) = (k P / rho) exp(s t) E(a, s)``,
  ``E(a, s) = (1 - exp(-s a)) / s^2 - a exp(-s a) / s``.
* **Cavity volume**: the sections sit ``V h`` apart along the path (one birth per step ``h``), so the
  volume of the living sections is ``V * integral_0^T S(a) da``, ``T`` the age of the closure. The
  closure moves with the perturbation (a section dies at ``S = 0``), but since ``S = 0`` there, that
  shift changes the volume only at second order. The frontal part (eq. (6)/(8), current cavitator)
  does not depend on p_c. Hence ``dW_c = G(s) P exp(s t)`` with the *distributed-delay* kernel::

      G(s) = (k V / rho) integral_0^T E(a, s) da
           = (k V / rho) [ T (1 + exp(-s T)) / s^2 - 2 (1 - exp(-s T)) / s^3 ]      [m^3/Pa]

  Its first term alone, ``k V T / (rho s^2) = k L / (rho s^2)`` with ``L = V T``, is the lumped law
  ``dW'' = k L dp_c / rho`` of ``cavity_breathing_frequency`` ("no memory"); the ``exp(-s T)`` terms
  are the sections near the closure, whose perturbation remembers the pressure at their birth and has
  grown with their age (Paryshev's mechanism of the self-oscillation of a ventilated cavity, [Par]).
* **Cavity length**: the closure age moves by ``dT = dS(T) / |dS/dt(T)|`` (the closing section's
  area rate), so ``dL_c = V dT``. It enters the free volume ``W = W_c - (body volume ahead of
  min(L_c, L_body))`` only while the cavity closes on the body: ``dW = dW_c - A_body(L_c) dL_c``.
* **Gas** (``ventilation``, isothermal ideal gas by default, ``p_g = p_c - p_v``, polytropic
  ``p_g ~ (m / W)^n`` as an option): ``dm/dt = (m / W) (Q_in - Q_out)`` with the supply referred to the
  cavity gas state (the model's DECISION, ``supply_pressure=None``), i.e. ``d ln m / dt = (Q_in -
  Q_out) / W``. With ``ln m = ln W + ln p_g / n + const`` and ``Q_in = Q_out`` in the steady state::

      (W / (n p_g)) dp_c' + dW' = -(dQ/dp_c dp_c' + dQ/dW_c dW_c')

  giving the **characteristic function** (zero at an eigenvalue ``s``)::

      F(s) = s W / n + p_g [ s G_W(s) + dQ/dW_c G(s) + dQ/dp_c ]

  with ``G_W = G - A_body V G_T / |dS/dt(T)|``, ``G_T(s) = (k / rho) E(T, s)``. A supply that answers the
  cavity pressure, ``dQ_in = -Y(s) dp_c`` (``BreathingCase.supply_admittance``: a line from a fixed pressure,
  :func:`supply_line_admittance`, or a gas volume behind a neck, :func:`plenum_admittance`; not the model's, whose
  supply is a fixed volume rate), adds ``p_g Y(s)`` inside the bracket, as a leakage growing with p_c would.

Limits (unit tests): with no memory, no length term and no leakage derivatives,
``F = 0`` gives ``s^2 = -n k L p_g / (rho W)``, the lumped frequency (with p_g for p_c) and zero
damping. With a leakage that grows with p_c alone (``dQ/dp_c > 0``) the lumped mode is damped at
``n p_g dQ/dp_c / (2 W)`` [1/s] (n = 1 in the unit test). In the steady cavity of eq. (7) with no
leakage the only parameter is ``Omega^2 = (omega_0 T)^2 = 12 (sigma_v / sigma - 1)``
(:func:`steady_memory_parameter`).

Two kinds of roots. ``F`` has a ladder of **oscillatory** roots (Im s > 0, with their conjugates), the
breathing mode and its neighbours; :func:`breathing_eigenvalues` searches only these, and
:func:`breathing_eigenvalue` without a guess returns the least stable of them, *the breathing mode*
(not necessarily the least stable root of ``F``). ``F`` also has a **real** root, damped in every
documented case: the gas content relaxing to its leakage equilibrium (a change of the gas mass moves
p_c and W_c, the leakage imbalance ``dQ/dp_c dp_c + dQ/dW_c dW_c`` takes it back), given by
:func:`gas_relaxation_root`: rig upper-wall trim (the earlier default rig, docs/rig-runs.md section 12) -0.3444 1/s,
rig swing case (t = 0) -0.4609 1/s, section 5 vehicle -0.1148 1/s (docs/rig-runs.md section 12). For the vehicle it
is less stable than the breathing mode (-22.40 1/s), i.e. the slowest mode of its gas-cavity system; for the rig
the breathing mode (+7.20 1/s, growing) is the least stable. A real *growing* root is searched by neither function
(none in the documented cases; a limit, see :func:`gas_relaxation_root`).

References
----------
[P]   Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone cavitators"
      (``shared/seed``), eqs. (4), (7), section 3.
[Par] Paryshev, E.V., self-oscillation of ventilated cavities above sigma_v / sigma ~ 2.6, as quoted in
      physics-notes section 3 (qualitative; ``ventilation.PARYSHEV_SELF_OSCILLATION_RATIO``).

All quantities SI; pressures absolute [Pa]; ``s`` in [1/s] (complex: growth rate + i angular frequency).
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass, replace

from scipy.optimize import brentq, newton

from . import constants
from .cavity_steady import SECTION_EXPANSION_CONSTANT
from .checks import ParameterError, check_finite, check_positive, check_range, check_scalars

#: |s T| below which the kernels use their Taylor series (the closed forms cancel catastrophically).
_SERIES_LIMIT = 1.0e-2
#: |s| T interval of :func:`gas_relaxation_root`'s search on the negative real axis [1].
_REAL_SEARCH_INTERVAL = (1.0e-12, 100.0)


@dataclass(frozen=True)
class BreathingCase:
    """The linearisation point of a ventilated cavity's breathing mode.

    Attributes
    ----------
    lifetime : float
        T, age of the closure (time from a section's birth to its death) [s], > 0.
    speed : float
        V, speed of the cavitator at the sections' births (their path spacing per unit time) [m/s], > 0.
    free_volume : float
        W, gas volume (cavity volume minus the body inside it) [m^3], > 0.
    gas_pressure : float
        p_g = p_c - p_v [Pa], > 0.
    leakage_pressure_derivative : float
        dQ_out/dp_c at constant cavity volume [m^3/(s Pa)] (:func:`twin_vortex_derivatives`,
        :func:`reentrant_jet_derivatives`; 0: no leakage or one independent of p_c).
    leakage_volume_derivative : float
        dQ_out/dW_c at constant p_c [1/s] (twin vortex: 2 Q / W_c; re-entrant jet: 0).
    body_area_at_closure : float
        Cross-section area of the body at the closure [m^2]; 0 when the cavity closes behind the body
        (then L_c does not enter the free volume).
    closure_area_rate : float
        |dS/dt| of the closing section [m^2/s] (used only with ``body_area_at_closure > 0``).
    density : float
        Water density rho [kg/m^3].
    polytropic_exponent : float
        n of the gas [1] (1: isothermal, the model's default).
    memory : bool
        True: the distributed-delay kernel G(s); False: the lumped ``k L / (rho s^2)``.
    supply_admittance : callable or None
        ``Y(s)`` [m^3/(s Pa)], the fall of the supply's volume rate per unit rise of p_c, ``dQ_in = -Y(s) dp_c``
        (a supply that answers the cavity pressure: :func:`supply_line_admittance`, :func:`plenum_admittance`);
        None: the model's supply, a fixed volume rate at the cavity gas state (Y = 0).
    leakage_ambient_derivative : float or None
        dQ_out/dp_inf at constant p_c and W_c [m^3/(s Pa)], p_inf the ambient pressure at the cavitator's
        depth (used only where the depth moves, ``validation.linear.gas_balance_system``; the breathing mode
        itself is at constant depth). None: a law that depends on the depth only through sigma (twin vortex),
        ``-leakage_pressure_derivative``; the re-entrant jet also through sigma_v
        (:func:`reentrant_jet_ambient_derivative`).
    """

    lifetime: float
    speed: float
    free_volume: float
    gas_pressure: float
    leakage_pressure_derivative: float = 0.0
    leakage_volume_derivative: float = 0.0
    body_area_at_closure: float = 0.0
    closure_area_rate: float = 1.0
    density: float = constants.WATER_DENSITY
    polytropic_exponent: float = 1.0
    memory: bool = True
    leakage_ambient_derivative: float | None = None
    supply_admittance: object = None

    def __post_init__(self):
        where = "BreathingCase"
        for name, unit in (("lifetime", "s"), ("speed", "m/s"), ("free_volume", "m^3"), ("gas_pressure", "Pa"),
                           ("closure_area_rate", "m^2/s"), ("density", "kg/m^3")):
            check_positive(name, getattr(self, name), where, unit)
        check_range("body_area_at_closure", self.body_area_at_closure, 0.0, math.inf, where, "m^2")
        check_range("polytropic_exponent", self.polytropic_exponent, 1.0, 1.4, where)
        if self.leakage_ambient_derivative is not None:
            check_finite("leakage_ambient_derivative", self.leakage_ambient_derivative, where)
        if self.supply_admittance is not None and not callable(self.supply_admittance):
            raise ParameterError(f"{where}: supply_admittance = {self.supply_admittance!r} is not a function of s "
                                 "(or None)")

    @property
    def ambient_derivative(self) -> float:
        """dQ_out/dp_inf at constant p_c and W_c [m^3/(s Pa)]: :attr:`leakage_ambient_derivative`, or for a
        law of sigma alone (None) ``-leakage_pressure_derivative`` (sigma = (p_inf - p_c) / q)."""
        if self.leakage_ambient_derivative is None:
            return -self.leakage_pressure_derivative
        return self.leakage_ambient_derivative

    @property
    def cavity_length(self) -> float:
        """L = V T [m], the length of the living sections (without the frontal part)."""
        return self.speed * self.lifetime

    def without_leakage(self) -> "BreathingCase":
        """The same case with the leakage derivatives set to zero."""
        return replace(self, leakage_pressure_derivative=0.0, leakage_volume_derivative=0.0,
                       leakage_ambient_derivative=None)


def section_area_response(age, s, density=constants.WATER_DENSITY):
    """dS / (P exp(s t)) of a section of age ``a`` under ``dp_c = P exp(s t)`` [m^2/Pa] (derived here).

    ``(k / rho) E(a, s)``, ``E = (1 - exp(-s a)) / s^2 - a exp(-s a) / s``: the double integral of the
    section law ``d2 dS/dt2 = k dp_c / rho`` from zero at birth (module docstring). Series for small
    ``|s a|``: ``E = a^2 (1/2 - z/3 + z^2/8 - z^3/30)``, ``z = s a``.
    """
    z = complex(s) * age
    if abs(z) < _SERIES_LIMIT:
        e = age * age * (0.5 - z / 3.0 + z * z / 8.0 - z * z * z / 30.0)
    else:
        decay = cmath.exp(-z)
        e = age * age * ((1.0 - decay) / (z * z) - decay / z)
    return SECTION_EXPANSION_CONSTANT * e / density


def section_volume_response(s, lifetime, speed, density=constants.WATER_DENSITY, memory=True):
    """G(s) = dW_c / (P exp(s t)) of the living sections [m^3/Pa] (derived here, module docstring).

    ``memory=True``: ``(k V / rho) [T (1 + exp(-sT)) / s^2 - 2 (1 - exp(-sT)) / s^3]`` (series
    ``(k V / rho) T^3 (1/6 - z/12 + z^2/40 - z^3/180)``, ``z = sT``, for small ``|sT|``); ``memory=False``: the lumped
    ``k V T / (rho s^2)``.
    """
    s = complex(s)
    scale = SECTION_EXPANSION_CONSTANT * speed / density
    if not memory:
        return scale * lifetime / (s * s)
    z = s * lifetime
    if abs(z) < _SERIES_LIMIT:
        bracket = 1.0 / 6.0 - z / 12.0 + z * z / 40.0 - z * z * z / 180.0
    else:
        decay = cmath.exp(-z)
        bracket = (1.0 + decay) / (z * z) - 2.0 * (1.0 - decay) / (z * z * z)
    return scale * lifetime ** 3 * bracket


def characteristic_function(s, case: BreathingCase):
    """F(s) / W [1/s] of the breathing mode (module docstring); its zeros are the eigenvalues s."""
    s = complex(s)
    g = section_volume_response(s, case.lifetime, case.speed, case.density, case.memory)
    g_free = g
    if case.body_area_at_closure > 0.0:
        g_length = case.speed * section_area_response(case.lifetime, s, case.density) / case.closure_area_rate
        g_free = g - case.body_area_at_closure * g_length
    p_g = case.gas_pressure
    pressure_term = case.leakage_pressure_derivative
    if case.supply_admittance is not None:  # dQ_in = -Y dp_c enters as a leakage that grows with p_c
        pressure_term = pressure_term + case.supply_admittance(s)
    value = (s * case.free_volume / case.polytropic_exponent
             + p_g * (s * g_free + case.leakage_volume_derivative * g + pressure_term))
    return value / case.free_volume


def supply_line_admittance(resistance: float, inertance: float):
    """``Y(s) = 1 / (R + s I)`` [m^3/(s Pa)] of a supply through a line from a fixed upstream pressure (derived here).

    The flow through a line of resistance ``R`` [Pa s/m^3] (the line's loss and the fan's characteristic at the
    operating point, ``R = 2 dp_line / Q - dp_fan/dQ`` for a quadratic loss) and inertance ``I = rho_air L / A``
    [kg/m^4] (the gas in a line of length L and bore A) obeys ``I dQ'/dt + R dQ' = -dp_c'``. For any R >= 0,
    ``Re Y(i omega) <= 1 / (2 omega I)`` (at R = omega I): the damping an inertive line can give a mode at omega.
    """
    check_range("resistance", resistance, 0.0, math.inf, "cavity_breathing.supply_line_admittance", "Pa s/m^3",
                low_inclusive=False)
    check_range("inertance", inertance, 0.0, math.inf, "cavity_breathing.supply_line_admittance", "kg/m^4")

    def admittance(s):
        return 1.0 / (resistance + complex(s) * inertance)

    return admittance


def plenum_admittance(resistance: float, inertance: float, volume: float, pressure: float,
                      polytropic_exponent: float = 1.0):
    """``Y(s) = 1 / (R + s I + 1 / (s C))``, ``C = V_p / (n p)`` [m^3/(s Pa)]: a gas volume ``V_p`` [m^3] at
    ``pressure`` [Pa] joined to the cavity by a neck of resistance ``R`` [Pa s/m^3] and inertance ``I`` [kg/m^4], fed
    by a fixed flow (a Helmholtz resonator on the cavity; derived here). Its real part peaks, at 1 / R, at
    ``omega_H = 1 / sqrt(I C)``."""
    where = "cavity_breathing.plenum_admittance"
    check_range("resistance", resistance, 0.0, math.inf, where, "Pa s/m^3", low_inclusive=False)
    check_range("inertance", inertance, 0.0, math.inf, where, "kg/m^4")
    check_positive("volume", volume, where, "m^3")
    check_positive("pressure", pressure, where, "Pa")
    compliance = volume / (polytropic_exponent * pressure)

    def admittance(s):
        s = complex(s)
        return 1.0 / (resistance + s * inertance + 1.0 / (s * compliance))

    return admittance


def lumped_angular_frequency(case: BreathingCase) -> float:
    """omega_0 = sqrt(n k L p_g / (rho W)) [rad/s]: ``cavity_breathing_frequency`` with p_g for p_c."""
    return math.sqrt(case.polytropic_exponent * SECTION_EXPANSION_CONSTANT * case.cavity_length
                     * case.gas_pressure / (case.density * case.free_volume))


def _secant_root(case: BreathingCase, guess):
    """The zero of :func:`characteristic_function` (deflated with no leakage) by the secant method
    (``scipy.optimize.newton``) from ``guess``, or None when it does not converge or overflows."""
    function = characteristic_function
    if case.leakage_pressure_derivative == 0.0 and case.leakage_volume_derivative == 0.0:
        # no leakage: s = 0 (a change of the gas mass persists) is a root; deflate it
        function = _deflated_characteristic_function
    try:
        root = complex(newton(lambda s: function(s, case), complex(guess), tol=1e-10, maxiter=200))
    except (RuntimeError, OverflowError, ZeroDivisionError):
        return None
    residual = abs(function(root, case))
    if not residual <= 1e-6 * max(abs(root), 1.0):
        return None
    return root


def breathing_eigenvalues(case: BreathingCase, frequency_factor: float = 2.5) -> list:
    """The oscillatory eigenvalues s [1/s] (Im s > 0) with angular frequencies in
    [0.1 omega_0, top], ``top = max(frequency_factor omega_0, 3 pi / T)``, least stable first.

    Secant searches (:func:`_secant_root`) started on a grid of ``Im s = 0.2 omega_0 .. top`` in steps
    of ``pi / (2 T)`` (a quarter of the spacing 2 pi / T of the delay equation's roots) and
    ``Re s T = -6, -2, 2, 6``, duplicates removed. Only oscillatory roots: the real root of
    :func:`characteristic_function` (the gas content's relaxation to the leakage equilibrium, damped:
    -0.3444 1/s at the (earlier default) rig's upper-wall trim, -0.4609 1/s in the rig swing case, -0.1148 1/s for the
    section 5 vehicle) is :func:`gas_relaxation_root`, and is not in this list even when it is less
    stable than every entry (the vehicle).
    """
    omega_0 = lumped_angular_frequency(case)
    top = max(frequency_factor * omega_0, 3.0 * math.pi / case.lifetime)
    bottom = 0.2 * omega_0
    count = max(int(math.ceil((top - bottom) * case.lifetime / (0.5 * math.pi))), 8)
    found = []
    for imag in [bottom + (top - bottom) * j / (count - 1) for j in range(count)]:
        for real_t in (-6.0, -2.0, 2.0, 6.0):
            root = _secant_root(case, complex(real_t / case.lifetime, imag))
            if root is None or not 0.5 * bottom <= root.imag <= top:
                continue
            if all(abs(root - other) > 1e-6 * abs(root) for other in found):
                found.append(root)
    return sorted(found, key=lambda r: -r.real)


def breathing_eigenvalue(case: BreathingCase, guess=None) -> complex:
    """The eigenvalue s [1/s] of the breathing mode.

    With ``guess``: the zero of :func:`characteristic_function` reached from it by the secant method
    (any root, real ones included, whichever the guess leads to).
    Without: the least stable *oscillatory* root, the first of :func:`breathing_eigenvalues` (Im s > 0;
    with memory the delay equation has a ladder of roots spaced about 2 pi / T; for a long cavity the
    least stable lies near the lumped frequency omega_0, for a short one, Omega = omega_0 T of order 1,
    well above it). This is the breathing mode, not necessarily the least stable root of
    :func:`characteristic_function`: its real root, the gas content's relaxation
    (:func:`gas_relaxation_root`), is excluded. In the documented cases (docs/rig-runs.md section 12)
    the breathing mode is the least stable root at the rig (the earlier default's upper-wall trim +6.78 1/s at 24.41 Hz
    against the real root's -0.2997 1/s; swing case +6.73 1/s against -0.4010 1/s; with the twin-vortex constant of
    before 2026-12-13, section 26: +7.20 at 26.21 Hz, -0.3444; +7.29, -0.4609), but not at the
    section 5 vehicle (-22.40 1/s at 15.51 Hz against -0.1148 1/s).

    Returns
    -------
    complex
        ``s = growth rate [1/s] + i * angular frequency [rad/s]`` (growth rate < 0: damped); without
        ``guess``, Im s > 0.

    Raises
    ------
    ParameterError
        No root found.
    """
    if guess is not None:
        root = _secant_root(case, guess)
        if root is None:
            raise ParameterError(f"breathing_eigenvalue: guess = {guess!r} gives no converged root")
        return root
    roots = breathing_eigenvalues(case)
    if not roots:
        raise ParameterError("breathing_eigenvalue: no root found (breathing_eigenvalues)")
    return roots[0]


def gas_relaxation_root(case: BreathingCase) -> float:
    """The real, non-oscillating root s [1/s] of :func:`characteristic_function`: the gas content
    relaxing to its leakage equilibrium (derived here from the model's gas balance; no literature value).

    More gas raises p_c; the sections, decelerated less, grow larger, so the cavity volume follows
    (quasi-statically ``dW_c = G(0) dp_c``, ``G(0) = k V T^3 / (6 rho)``), and the leakage excess
    ``dQ/dp_c dp_c + dQ/dW_c dW_c`` takes the gas back to the equilibrium ``Q_in = Q_out``.
    To first order in ``s T`` (derived here from ``F(0) + s F'(0) = 0``, without the ``dQ/dW_c G'(0)``
    term)::

        s ~ -p_g (dQ/dW_c G(0) + dQ/dp_c) / (W / n + p_g G(0))

    (within 0.2 % of the root in the documented cases). Values (docs/rig-runs.md section 12, t = 0
    states of ``validation.breathing``): the earlier default rig's upper-wall trim -0.3444 1/s, rig swing case
    -0.4609 1/s, section 5 vehicle -0.1148 1/s (time constant 8.7 s; there the slowest mode of the gas-cavity
    system, slower than the damped breathing mode of :func:`breathing_eigenvalue`).

    Search: ``F`` is real on the real axis; ``F(0) = p_g (dQ/dW_c G(0) + dQ/dp_c) / W > 0`` for the
    model's leakage laws (both derivatives >= 0, one > 0), and without a body term ``F -> -inf`` as
    ``s -> -inf``. The search steps outward from ``s = -1e-12 / T`` by factors of 2 down to
    ``s = -100 / T`` (:data:`_REAL_SEARCH_INTERVAL`) and refines the first sign change with
    :func:`scipy.optimize.brentq`, so it returns the real negative root nearest 0 (the least stable
    one, if there are several). Real roots with s > 0 (an unstable gas content; there is one when
    ``F(0) < 0``, e.g. for a leakage falling with p_c, since ``F -> +inf`` as ``s -> +inf``) are not
    searched (a scan of 1e-6 <= s <= 1e5 1/s finds none in the documented cases).

    Parameters
    ----------
    case : BreathingCase
        The linearisation point (with ``memory=False`` the lumped kernel has a pole at s = 0 and a root
        is found only when ``dQ/dW_c > 0``).

    Returns
    -------
    float
        s [1/s], < 0 (damped; time constant ``-1 / s`` [s]). With no leakage derivatives (both zero)
        the only real root is s = 0, exactly (a change of the gas mass persists: no relaxation), and
        0.0 is returned.

    Raises
    ------
    ParameterError
        No sign change of ``F`` on ``-100 / T <= s <= -1e-12 / T`` (the message names the case and
        the interval), e.g. ``F(0) < 0``.
    """
    if case.leakage_pressure_derivative == 0.0 and case.leakage_volume_derivative == 0.0:
        return 0.0

    def real_part(s):
        return characteristic_function(s, case).real

    low, high = (bound / case.lifetime for bound in _REAL_SEARCH_INTERVAL)
    inner, inner_value = -low, real_part(-low)
    outer = inner
    while inner_value > 0.0 and -outer < high:
        outer = max(2.0 * outer, -high)
        outer_value = real_part(outer)
        if outer_value == 0.0:
            return float(outer)
        if outer_value < 0.0:
            return float(brentq(real_part, outer, inner, xtol=1e-14 * abs(inner)))
        inner, inner_value = outer, outer_value
    raise ParameterError(f"gas_relaxation_root: no real root of characteristic_function on "
                         f"[{-high:.6g}, {-low:.6g}] 1/s (F(-1e-12/T) = {real_part(-low):.6g} 1/s; "
                         f"needs > 0) for {case!r}")


def _deflated_characteristic_function(s, case: BreathingCase):
    """F(s) / (W s) [1] with no leakage derivatives (the root s = 0 removed)."""
    return characteristic_function(s, case) / complex(s)


def steady_memory_parameter(sigma, vapour_sigma) -> float:
    """Omega = omega_0 T of the steady cavity of eq. (7) with no body (derived here) [1].

    The steady section ``S(a) = dS_0 a - k sigma V^2 a^2 / 4`` closes at ``T`` with
    ``S_max = k sigma V^2 T^2 / 16`` and ``W = (2/3) S_max V T = k sigma V^3 T^3 / 24``; with
    ``p_g = q (sigma_v - sigma)``, ``q = rho V^2 / 2``, and ``n = 1``:
    ``Omega^2 = k V T p_g T^2 / (rho W) = 12 (sigma_v / sigma - 1)``.
    """
    check_positive("sigma", sigma, "steady_memory_parameter")
    check_range("vapour_sigma", vapour_sigma, sigma, math.inf, "steady_memory_parameter")
    return math.sqrt(12.0 * (vapour_sigma / sigma - 1.0))


def memory_case(omega) -> BreathingCase:
    """The dimensionless case of Omega = omega_0 T with no leakage and no body: T = 1 s, V = 1 m/s,
    W = 1 m^3, rho = 1 kg/m^3 and p_g chosen so that omega_0 = Omega [rad/s]."""
    check_positive("omega", omega, "memory_case")
    return BreathingCase(lifetime=1.0, speed=1.0, free_volume=1.0, density=1.0,
                         gas_pressure=omega ** 2 / SECTION_EXPANSION_CONSTANT)


def memory_growth_rate(omega, guess=None) -> complex:
    """sT [1] of the breathing eigenvalue of :func:`memory_case` (no leakage) at Omega from ``guess``
    (default ``i Omega``, the lumped root)."""
    return breathing_eigenvalue(memory_case(omega), guess)


def neutral_memory_parameter(mode=1) -> float:
    """Omega_n = n pi sqrt(2) [1]: where the n-th breathing eigenvalue of :func:`memory_case` (no
    leakage, no body) crosses the imaginary axis, at ``s T = 2 pi n i`` (derived here).

    On ``s T = i y`` the imaginary part of ``1 + Omega^2 [(1 + exp(-sT)) / (sT)^2 - 2 (1 - exp(-sT)) /
    (sT)^3]`` vanishes for ``tan(y/2) = y/2`` or ``y = 2 pi n``; on the first family the real part of the
    bracket vanishes too (no root at finite Omega), on the second ``exp(-sT) = 1`` and the equation is
    ``1 - 2 Omega^2 / y^2 = 0``. The unit test follows the eigenvalue through Omega_1 (Re s < 0 below,
    > 0 above).
    """
    check_positive("mode", mode, "neutral_memory_parameter")
    return mode * math.pi * math.sqrt(2.0)


def self_oscillation_ratio(mode=1) -> float:
    """sigma_v / sigma = 1 + (n pi)^2 / 6 [1] at which the steady eq. (7) cavity's n-th breathing mode
    turns unstable with no leakage (:func:`neutral_memory_parameter` with
    :func:`steady_memory_parameter`; derived here). n = 1: 2.645, Paryshev's ~2.6 [Par]."""
    return 1.0 + neutral_memory_parameter(mode) ** 2 / 12.0


# --------------------------------------------------------------------------------------------------
# Leakage partial derivatives of the model's laws (ventilation.py), at constant speed and depth
# --------------------------------------------------------------------------------------------------
def _check_leakage_and_sigma(where, leakage, sigma):
    """Q_out >= 0 [m^3/s] and sigma > 0 [1], scalars, for the leakage derivatives below: sigma <= 0 is a
    cavity pressure at or above the ambient one, where both laws are undefined (``ventilation.leakage_rate``
    refuses it; before the review of 2026-12-12 these functions divided by zero at sigma = 0 (re-entrant
    jet) or -1 (twin vortex) and returned values of the wrong sign between)."""
    check_scalars(where, leakage=leakage, sigma=sigma)
    check_range("leakage", leakage, 0.0, math.inf, where, "m^3/s")
    check_positive("sigma", sigma, where)


def twin_vortex_derivatives(leakage, sigma, cavity_volume, dynamic_pressure, sigma_clip=0.2):
    """(dQ/dp_c [m^3/(s Pa)], dQ/dW_c [1/s]) of the twin-vortex law as the time loop evaluates it.

    ``Q = k_tv g^2 W_c^2 / (2 pi sigma V^3 b^2)`` (``ventilation.twin_vortex_leakage``) with the vortex
    spacing ``b = D_c(sigma)`` of eq. (4), ``D_c^2 = D_n^2 c_x0 (1 + sigma) / (kappa sigma)``
    (``simulation._after_rigid_step``: sigma clipped to ``sigma_clip`` for D_c). So
    ``Q ~ W_c^2 / (1 + sigma)`` below the clip (derived here): ``dQ/dsigma = -Q / (1 + sigma)``,
    ``dQ/dp_c = -dQ/dsigma / q``, ``dQ/dW_c = 2 Q / W_c``. Above the clip b is constant and
    ``dQ/dsigma = -Q / sigma``. ``leakage`` Q [m^3/s] >= 0 and ``sigma`` [1] > 0, scalars.
    """
    _check_leakage_and_sigma("twin_vortex_derivatives", leakage, sigma)
    check_positive("dynamic_pressure", dynamic_pressure, "twin_vortex_derivatives", "Pa")
    check_positive("cavity_volume", cavity_volume, "twin_vortex_derivatives", "m^3")
    d_sigma = -leakage / (1.0 + sigma) if sigma < sigma_clip else -leakage / sigma
    return -d_sigma / dynamic_pressure, 2.0 * leakage / cavity_volume


def twin_vortex_derivatives_own_spacing(leakage, sigma, cavity_volume, dynamic_pressure, spacing_follows_volume=False):
    """(dQ/dp_c [m^3/(s Pa)], dQ/dW_c [1/s]) of the twin-vortex law with the vortex spacing ``b`` the cavity's own
    width, which does not follow sigma at once (a variant, not what the time loop evaluates; docs/rig-runs.md
    section 22).

    ``Q = k_tv g^2 W_c^2 / (2 pi sigma V^3 b^2)`` (``ventilation.twin_vortex_leakage``): with ``b`` independent of
    sigma, ``dQ/dp_c = Q / (q sigma)`` (the hollow cores answer p_c; :func:`twin_vortex_derivatives` has
    ``Q / (q (1 + sigma))`` because there ``b = D_c(sigma)`` cancels the 1/sigma). ``dQ/dW_c = 2 Q / W_c`` with
    ``b`` held, or ``Q / W_c`` with ``spacing_follows_volume`` (``b^2 ~ W_c``, a cavity scaled in width only).
    Derived here. ``leakage`` Q [m^3/s] >= 0, ``sigma`` [1] > 0, ``cavity_volume`` W_c [m^3] > 0, ``dynamic_pressure``
    q [Pa] > 0, scalars.
    """
    where = "twin_vortex_derivatives_own_spacing"
    _check_leakage_and_sigma(where, leakage, sigma)
    check_positive("dynamic_pressure", dynamic_pressure, where, "Pa")
    check_positive("cavity_volume", cavity_volume, where, "m^3")
    return leakage / (dynamic_pressure * sigma), (1.0 if spacing_follows_volume else 2.0) * leakage / cavity_volume


def reentrant_jet_derivatives(leakage, sigma, vapour_sigma, dynamic_pressure, sigma_clip=0.2):
    """(dQ/dp_c [m^3/(s Pa)], dQ/dW_c = 0) of the re-entrant-jet law as the time loop evaluates it.

    ``Q = gamma V (pi/4) D_c^2 (sigma_v / sigma - 1)`` (``ventilation.reentrant_jet_leakage``) with
    ``D_c^2 ~ (1 + sigma) / sigma`` (eq. (4), sigma clipped to ``sigma_clip``): ``d ln Q / d sigma =
    1 / (1 + sigma) - 1 / sigma - 1 / (sigma_v - sigma) - 1 / sigma`` (derived here),
    ``dQ/dp_c = -dQ/dsigma / q``. ``leakage`` Q [m^3/s] >= 0 and ``sigma`` [1] > 0, scalars.
    """
    _check_leakage_and_sigma("reentrant_jet_derivatives", leakage, sigma)
    check_positive("dynamic_pressure", dynamic_pressure, "reentrant_jet_derivatives", "Pa")
    check_range("vapour_sigma", vapour_sigma, sigma, math.inf, "reentrant_jet_derivatives", low_inclusive=False)
    d_log = -1.0 / sigma - 1.0 / (vapour_sigma - sigma)
    if sigma < sigma_clip:
        d_log += 1.0 / (1.0 + sigma) - 1.0 / sigma
    return -leakage * d_log / dynamic_pressure, 0.0


def reentrant_jet_ambient_derivative(leakage, sigma, vapour_sigma, dynamic_pressure, sigma_clip=0.2):
    """dQ/dp_inf [m^3/(s Pa)] of the re-entrant-jet law at constant p_c (a depth change at the cavitator).

    p_inf moves sigma and sigma_v = (p_inf - p_v) / q alike, ``d sigma = d sigma_v = dp_inf / q``; with
    ``d ln Q / d sigma_v = 1 / (sigma_v - sigma)`` (``Q ~ sigma_v / sigma - 1``): ``dQ/dp_inf = -dQ/dp_c +
    Q / (q (sigma_v - sigma))`` (derived here; :func:`reentrant_jet_derivatives` for dQ/dp_c). The
    sigma_v - sigma = (p_c - p_v) / q of the law does not change with the depth, so only the mid-section
    area and the 1/sigma of the law answer it. Arguments as :func:`reentrant_jet_derivatives`.
    """
    d_pressure, _ = reentrant_jet_derivatives(leakage, sigma, vapour_sigma, dynamic_pressure, sigma_clip)
    return -d_pressure + leakage / (dynamic_pressure * (vapour_sigma - sigma))
