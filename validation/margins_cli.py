"""``supercav margins``: the linearised stability of one trim point, printed (paper sections 6-7, 10).

The command line of :mod:`validation.linear` (printing only; every number comes from there):

* ``supercav margins --cone-angle DEG [--pade-order N] [--set NAME=VALUE ...] [--figures DIR]
  [--gas frozen|equilibrium|balance]`` (:func:`margins_main`; ``--gas``: the cavity gas of the linearisation,
  default p_c frozen, docs/linearisation.md section 8): the section 6 balance of the vehicle (or of the vehicle set by ``--set``,
  :func:`vehicle_parameters`; :data:`NOT_LINEARISED` names the options the linearisation does not
  represent), its depth modes, the gain and phase margins of the depth-mode and full loops broken at
  delta_z, every gain crossover of the full loop with the exact delay and its delay margin
  (:func:`validation.linear.loop_delay_margins`), the root counts and the poles; ``--figures`` also writes the
  Bode and Nyquist figures of :mod:`validation.figures_linear`;
* ``supercav margins --rig [--speed V] [--contact upper|lower|free]`` (:func:`rig_margins_main`): the
  towing-tank rig's trim about its pivot, its modes with the gas frozen, in equilibrium and its balance
  linearised, the frequency response delta_z -> pitch and the trims at the tank's rotary-angle adapters
  (no loop margins: the rig is not controlled).

With ``--export FILE`` (``.npz``, ``.mat`` or ``.json``) either form also writes the linear models it printed
(:mod:`validation.linear_export`: the exact-delay and Pade state-space forms, the law's gains, the modes, the
gain crossovers and the delay margin).

``supercav_fmu.cli`` hands the words after ``margins`` to :func:`margins_main`. Exit status 0, or 2 when
no balance exists or an argument is invalid. Units: SI and radians inside; degrees, ms, kN and Hz in the
printout.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from supercav_fmu.balancing import BalanceError
from supercav_fmu.checks import ParameterError, check_range, output_folder_problem

from .linear import (
    DEFAULT_PADE_ORDER,
    DEPTH_MODE_LIMIT,
    FULL_LOOP_GAIN_FACTORS,
    PADE_ORDERS,
    PAPER_GAINS,
    RIG_CONTACTS,
    RIG_DEFAULT_SPEED,
    ExactDelayMargins,
    RigTrimError,
    TrimAnalysis,
    TrimLinearisation,
    _gain_margin_text,
    _pole_text,
    _root_count_text,
    adapter_trims,
    analyse,
    depth_mode_plant,
    exact_loop_margins,
    full_loop_stable_gain_range,
    phase_crossovers,
    rig_analyse,
    rig_point_trim,
    rig_trim_point,
    stable_gain_range,
    tank_ricochet_frequency,
    trim_point,
    trusted_margins,
)
from .linear_export import (EXPORT_FORMATS, check_export_path, export_suffix, linear_model_record,
                            write_linear_model)
from .tank_data import selected_file, shown_path


def _margin_rows(loop, gain_margin: float, phase_margin: float, phase_crossover: float, gain_crossover: float,
                 closed_loop_stable: bool, transit_time: float, order: int,
                 exact: ExactDelayMargins | None = None, valid_below: float | None = None) -> list:
    """The rows (name, value, unit) of one loop's margins in ``supercav margins``.

    Parameters
    ----------
    loop : ct.StateSpace
        L = -K G (:func:`validation.linear.loop_transfer`), to tell "no gain crossover" as |L| > 1 or < 1 everywhere.
    gain_margin, phase_margin : float
        [1] (a ratio; dB printed beside it), [deg] (:func:`validation.linear.loop_margins`).
    phase_crossover, gain_crossover : float
        [rad/s]; nan where the loop has no such crossover.
    closed_loop_stable : bool
        The verdict (:func:`_closed_loop_verdict`); margins of an unstable closed loop are said to be no stability
        margins.
    transit_time : float
        tau [s]; a crossover with omega tau > ``order`` lies beyond the Pade approximant's range.
    order : int
        Pade order [1].
    exact : ExactDelayMargins, optional
        The loop's margins with the exact delay (:func:`validation.linear.exact_loop_margins`): a margin whose crossover lies
        beyond the Pade range is printed from it (its binding crossover, :meth:`ExactDelayMargins.binding`), the
        Pade value beside it; without it such a margin is "not resolved" (the depth loop has no exact counterpart).
    valid_below : float, optional
        [rad/s] For a loop without the delay's states (the depth-mode loop, its fast modes and the Pade states
        residualised): its range is |s| < ``valid_below`` (:data:`validation.linear.DEPTH_MODE_LIMIT`), and a
        crossover above it is said to be beyond that reduction's range, not beyond a Pade order's (the review of
        2026-12-13).
    """
    def beyond(omega: float) -> bool:
        if valid_below is not None:
            return math.isfinite(omega) and omega > valid_below
        return math.isfinite(omega) and omega * transit_time > order

    def why(omega: float) -> str:
        if valid_below is not None:
            return f"{omega:.4g} rad/s > {valid_below:g}: beyond the depth-mode reduction's range"
        return f"{omega:.4g} rad/s, omega tau = {omega * transit_time:.3g} > {order}: beyond the Pade order's range"

    # the kind of the gain margin as printed: the exact-delay loop's where the Pade crossover lies beyond its range
    # (an audit of 2026-12-13: the label followed the Pade value while the exact one was printed)
    printed_gain = (exact.binding("gain")[0] if exact is not None and beyond(phase_crossover) else gain_margin)
    if not closed_loop_stable:
        kind = "closed loop unstable: not a stability margin"
    elif printed_gain < 1.0:
        kind = "lower margin: K may be scaled down to this factor"
    else:
        kind = "upper margin: K may be scaled up to this factor"

    def frequency(omega: float, what: str) -> tuple[str, str]:
        if math.isnan(omega):
            if what == "gain":
                side = ">" if abs(complex(loop(1j))) > 1.0 else "<"
                return "none", f"(no gain crossover: |L| {side} 1 at every frequency)"
            return "none", "(arg L never -180 deg)"
        if valid_below is not None:
            return f"{omega:.4g}", "rad/s" + (f" ({why(omega)})" if beyond(omega) else "")
        note = f"rad/s (omega tau = {omega * transit_time:.3g}"
        return f"{omega:.4g}", note + (f" > {order}: beyond the Pade order's range)" if beyond(omega) else ")")

    def margin(kind: str, value: float, omega: float, text, unit: str) -> list:
        """The margin's rows: the Pade loop's within its range, else the exact-delay loop's (or none)."""
        crossover = "phase" if kind == "gain" else "gain"
        if not beyond(omega):
            return [(f"  {kind} margin", text(value), unit), (f"    at ({crossover} crossover)",
                                                                *frequency(omega, crossover))]
        exact_value, exact_omega = (math.nan, math.nan) if exact is None else exact.binding(kind)
        if math.isnan(exact_omega):
            owner = "the reduced loop's" if valid_below is not None else "the Pade loop's"
            return [(f"  {kind} margin", "not resolved", f"({owner} {text(value)} at {why(omega)})")]
        pade = f"the Pade loop's {text(value)} at {omega:.4g} rad/s, omega tau = {omega * transit_time:.3g} > {order}"
        return [(f"  {kind} margin", text(exact_value), f"{unit}, exact delay ({pade} is beyond its range)"),
                (f"    at ({crossover} crossover)", f"{exact_omega:.4g}",
                 f"rad/s (omega tau = {exact_omega * transit_time:.3g}, the delay taken exactly)")]

    rows = margin("gain", gain_margin, phase_crossover, _gain_margin_text, f"1 ({kind})")
    crossovers = phase_crossovers(loop)
    if len(crossovers) > 1:
        # the Pade loop's crossovers; the margin above is the exact-delay loop's when its crossover lies beyond
        # the Pade range (until the review of 2026-12-12 this row then still called it one of these)
        read_exactly = exact is not None and beyond(phase_crossover)
        rows.append(("    every phase crossover", "; ".join(f"{g:.4g} at {w:.4g}" for g, w in crossovers),
                     "1 at rad/s (the Pade loop's; the gain margin above is the exact-delay loop's binding one, "
                     "closest to 1)" if read_exactly
                     else "1 at rad/s (the gain margin above is the one closest to 1)"))
    return rows + margin("phase", phase_margin, gain_crossover, lambda value: f"{value:.3f}", "deg")


def _delay_margin_rows(margins, closed_loop_stable: bool, printed_phase: tuple, transit_time: float) -> list:
    """The rows of the full loop's gain crossovers and its delay margin in ``supercav margins``.

    Parameters
    ----------
    margins : LoopDelayMargins or None
        :func:`validation.linear.loop_delay_margins` of the exact-delay loop; None with the gas balance (no such
        loop).
    closed_loop_stable : bool
        The verdict (:func:`_closed_loop_verdict`): the delay margin of an unstable closed loop is none.
    printed_phase : tuple
        ``(phase margin [deg], gain crossover [rad/s], source)`` as printed above (:func:`validation.linear.
        trusted_margins`): python-control's single phase margin, whose PM / omega the delay margin row sets beside
        its own (a control-engineer review of 2026-12-14 found 38.7 deg at 5.83 rad/s read as 116 ms of tolerable
        delay at 180 deg, against 3.89 ms).
    transit_time : float
        tau [s] (omega tau of the binding crossover).
    """
    if margins is None:
        return [("  delay margin", "not computed",
                 "(the exact-delay loop has no gas states; --gas frozen or equilibrium gives every gain crossover "
                 "and the delay margin)")]
    rows = [("  every gain crossover (exact delay)", f"{margins.gain_crossovers.size}",
             "omega [rad/s] (f [Hz]): phase margin PM [deg], delay margin (PM mod 360 deg) / omega [ms]")]
    for number, (omega, phase, delay) in enumerate(
            zip(margins.gain_crossovers, margins.phase_margins, margins.delay_margins), start=1):
        rows.append((f"    {number}", f"{omega:.4g} ({omega / (2.0 * math.pi):.4g} Hz)",
                     f"PM {phase:+.3f} deg, delay margin {1e3 * delay:.4g} ms"))
    meaning = ("the smallest extra delay in the loop (actuator, sensor, a sampled law's hold) that puts a closed-loop "
               "root on the imaginary axis; the model has no actuator or sensor dynamics (docs/linearisation.md "
               "section 2)")
    if not closed_loop_stable:
        return rows + [("  delay margin", "none", "(closed loop unstable without extra delay: no delay margin)")]
    if margins.binding_index is None:
        return rows + [("  delay margin", "inf", "(no gain crossover: no delay puts a closed-loop root on the "
                                                 "imaginary axis)")]
    omega = margins.binding_crossover
    pm, pm_omega, _ = printed_phase
    if math.isfinite(pm_omega) and abs(pm_omega / omega - 1.0) < 1e-3:
        versus = "the crossover of the phase margin above"
    elif math.isfinite(pm_omega):
        versus = (f"not the phase margin above, {pm:.3f} deg at {pm_omega:.4g} rad/s, python-control's pick (the "
                  f"smallest |PM|), whose PM / omega = {1e3 * math.radians(pm % 360.0) / pm_omega:.4g} ms is not a "
                  f"tolerable delay")
    else:
        versus = "no phase margin printed above"
    return rows + [("  delay margin", f"{1e3 * margins.delay_margin:.4g} ms",
                    f"at gain crossover {margins.binding_index + 1} of {margins.gain_crossovers.size}, "
                    f"{omega:.4g} rad/s ({omega / (2.0 * math.pi):.4g} Hz, omega tau = {omega * transit_time:.3g}; "
                    f"{versus}): {meaning}")]


#: A pole with |s| below this [1/s] is tagged as a neutral mode (e.g. the free lateral position or heading; what is
#: left of zero is of the order of the finite-difference Jacobian's error, ASSUMPTION of the printout).
NEUTRAL_POLE = 1.0e-3
#: Relative distance [1] within which a pole is one of the delay's Pade approximant (the two delay chains' copies
#: of a Pade pole split by ~1e-6 at order 10; ASSUMPTION of the printout).
PADE_POLE_TOLERANCE = 1.0e-4


def _closed_loop_verdict(result) -> tuple[bool, str, str]:
    """(stable, the verdict's word, its note) of the full closed loop: the confirmed Pade poles' verdict
    (``TrimAnalysis.closed_loop_stable``), unless the argument principle on the exact-delay characteristic equation
    (``closed_loop_root_count``) resolves roots with Re > 0 that those poles miss. An audit of 2026-12-13 found
    "stable" printed beside a count of 2 such roots at 80 deg with Pade orders 1-3 (at the default order 6 the two
    agree at every Table 3 balance)."""
    confirmed = bool(result.closed_loop_stable)
    count = result.closed_loop_root_count
    if confirmed and count.resolved and count.count:
        return False, "UNSTABLE", (f"(the argument principle counts {count.count} root(s) with Re > 0 that the Pade "
                                   f"poles of order {result.order} miss: raise --pade-order)")
    return confirmed, "stable" if confirmed else "UNSTABLE", ""


def _format_poles(poles, transit_time: float | None = None, order: int | None = None) -> str:
    """One line per pole [1/s], real and imaginary parts, for the pole lists of ``supercav margins``.

    With ``transit_time`` tau [s] and the Pade ``order``, a pole equal (to :data:`PADE_POLE_TOLERANCE` relative) to a
    pole of the delay's Pade approximant alone (``ct.pade(tau, order)``) is tagged ``[Pade]``: a state of the delay's
    realisation, not a mode of the vehicle. A pole with |s| < :data:`NEUTRAL_POLE` is tagged ``[neutral]``."""
    import control as ct

    pade = () if transit_time is None else np.roots(ct.pade(float(transit_time), int(order))[1])
    lines = []
    for p in poles:
        tag = ""
        if abs(p) < NEUTRAL_POLE:
            tag = f"  [neutral: |s| < {NEUTRAL_POLE:g} 1/s, e.g. a free lateral position or heading]"
        elif any(abs(p - q) <= PADE_POLE_TOLERANCE * abs(q) for q in pade):
            tag = "  [Pade: a pole of the delay's approximant]"
        lines.append(f"    {p.real:+12.4f} {p.imag:+12.4f}j{tag}")
    return "\n".join(lines)


def add_rig_arguments(parser) -> None:
    """The rig options of ``supercav margins`` (:func:`margins_main`; ``supercav_fmu.cli`` hands it its arguments)."""
    parser.add_argument("--rig", action="store_true",
                        help="the pitch-free towing-tank rig (paper section 10) instead of a vehicle balance")
    parser.add_argument("--speed", type=float, default=None, help="with --rig: towing speed [m/s], 7-10 (default 8.5)")
    parser.add_argument("--contact", choices=tuple(RIG_CONTACTS), default=None,
                        help="with --rig: wall of the rig trim: upper, lower or free (default: the report's, the "
                             "first statically restoring one of the upper-wall, lower-wall and free trims)")


#: A depth-mode pole closer than this factor to the split :data:`validation.linear.DEPTH_MODE_LIMIT` (or a fast one
#: closer than its inverse) makes the depth-mode reduction doubtful (the split assumes a gap: docs/linearisation.md
#: section 3, slow < 10, fast > 44 rad/s at the Table 3 balances); ASSUMPTION of the printout.
SPLIT_WARNING_FACTOR = 1.25


def _split_warning(result) -> list:
    """A row when an open- or closed-loop mode lies near the depth-mode split (the review of 2026-12-13 found a mode
    at -19.2 rad/s, against the 20 rad/s split, printed without a word)."""
    from .linear import DEPTH_MODE_LIMIT

    poles = np.concatenate([result.open_loop_poles, result.closed_loop_poles])
    near = sorted({round(float(abs(p)), 1) for p in poles
                   if DEPTH_MODE_LIMIT / SPLIT_WARNING_FACTOR < abs(p) < DEPTH_MODE_LIMIT * SPLIT_WARNING_FACTOR})
    if not near:
        return []
    return [("  WARNING", f"|s| = {', '.join(f'{v:g}' for v in near)} 1/s",
             f"a mode near the depth-mode split ({DEPTH_MODE_LIMIT:g} rad/s, within x{SPLIT_WARNING_FACTOR:g}): the "
             f"slow/fast separation of the depth-mode loop is doubtful here (docs/linearisation.md section 3)")]


def _depth_loop_rows(result, gas: str) -> list:
    """The depth-mode loop's rows: poles, margins, stable gains; with sigma held a single row saying why they are not
    given (its depth modes are neutral, the loop near s = 0 not meaningful: docs/linearisation.md section 8; the
    review of 2026-12-13 found "unstable", a gain margin of 1e-11 and "nan ... nan" printed as results)."""
    from .linear import DEPTH_MODE_LIMIT

    if gas == "equilibrium":
        return [("depth-mode loop (fast modes residualised):", "not given",
                 "with sigma held the loads do not see the depth: its poles near s = 0 and margins say nothing "
                 "(docs/linearisation.md section 8); the full loop below holds")]
    plant = depth_mode_plant(result.longitudinal)
    stable, gains = _depth_stable_gains(result, plant)
    how = "(pole scan, 200 factors a decade: each end is the last stable factor scanned, to within 1.2 %)"
    artefact = _feedthrough_factor(result, plant)
    if math.isfinite(gains[1]) and math.isfinite(artefact) and abs(gains[1] / artefact - 1.0) < 0.05:
        how += (f"; the upper end is where the residualised plant's feedthrough gives 1 - a K D = 0 (a = "
                f"{artefact:.4g}): an artefact of the reduction, not a margin of the vehicle")
    return [("depth-mode loop (fast modes residualised):", "", ""),
            ("  closed-loop poles", _pole_text(result.depth_closed_loop_poles), "1/s"),
            *_margin_rows(result.depth_loop, result.depth_gain_margin, result.depth_phase_margin,
                          result.depth_phase_crossover, result.depth_gain_crossover, stable, result.trim.transit_time,
                          result.order, valid_below=DEPTH_MODE_LIMIT),
            _gain_range_row(stable, gains, how)]


def _feedthrough_factor(result, plant) -> float:
    """The factor a at which 1 - a K D of the depth-mode ``plant`` (``linear.depth_mode_plant``) is singular (nan when
    K D is 0): where a closed-loop pole of the residualised loop passes through infinity."""
    loop_gain = float((np.asarray(result.gain, dtype=float) @ np.asarray(plant.D, dtype=float)[:, :1]).item())
    return 1.0 / loop_gain if loop_gain != 0.0 else math.nan


def _depth_stable_gains(result, plant) -> tuple[bool, tuple[float, float]]:
    """(the depth-mode loop stable at K, its stable-gain range): the analysis's range, or, when K itself is unstable,
    the scan's stable interval nearest to 1 of the depth-mode ``plant`` (:func:`validation.linear.stable_gain_range`
    with ``nearest``)."""
    stable = bool(np.max(result.depth_closed_loop_poles.real) < 0.0)
    if stable:
        return True, result.depth_stable_gains
    return False, stable_gain_range(plant, result.gain, nearest=True)


def _full_loop_stable_gains(result) -> tuple[bool, tuple[float, float]]:
    """(the full loop stable at K, its stable-gain range), both by the argument principle of
    :func:`validation.linear.full_loop_stable_gain_range` (with ``nearest``: the interval nearest to 1 when K itself
    is unstable), so that the row's words and its range rest on one test (a review of 2026-12-13)."""
    low, high = full_loop_stable_gain_range(result, nearest=True)
    return bool(low <= 1.0 <= high), (low, high)


def _gain_range_row(nominal_stable: bool, gains: tuple[float, float], how: str) -> tuple[str, str, str]:
    """The row "stable for K times": the range containing 1, or, with K itself unstable, the nearest stable range
    (until the review of 2026-12-13 "nan ... nan", which read as "no factor of K stabilises it")."""
    low, high = gains
    if nominal_stable:
        return "  stable for K times", "%.4g ... %.4g" % (low, high), how
    if math.isnan(low):
        return "  stable for K times", "none", f"(K itself unstable, and no factor scanned stabilises the loop) {how}"
    return ("  stable for K times", "%.4g ... %.4g" % (low, high),
            f"(K itself unstable: the scan's stable interval nearest to 1) {how}")


def _pole_table(poles) -> str:
    """One line per pole with Im >= 0: s [1/s], frequency |Im s| / 2 pi [Hz], damping -Re s / |s| [1]."""
    lines = []
    for p in np.sort_complex(np.asarray(poles)):
        if p.imag < 0.0:
            continue
        lines.append(f"    {p.real:+10.4f} {p.imag:+10.4f}j   f = {p.imag / (2.0 * math.pi):7.3f} Hz   "
                     f"zeta = {-p.real / abs(p) if abs(p) > 0.0 else math.nan:+.3f}")
    return "\n".join(lines)


def _listed_modes(roots, transit_time: float, order: int):
    """The modes ``supercav margins --rig`` lists: those with |s| tau <= ``order`` and the growing ones
    beyond (the gas balance has some 80 pairs, mostly its damped breathing ladder); and how many are left out.

    Parameters
    ----------
    roots : array_like
        Modes [1/s] (:attr:`validation.linear.RigAnalysis.roots`).
    transit_time : float
        tau [s].
    order : int
        Pade order [1].
    """
    roots = np.asarray(roots, dtype=complex)
    listed = (np.abs(roots) * transit_time <= order) | (roots.real > 0.0)
    return roots[listed], int(np.sum(~listed & (roots.imag >= 0.0)))


#: The heading of each gas model's poles in ``supercav margins --rig`` (keys: ``TrimLinearisation.GAS_MODELS``).
RIG_GAS_LABELS = {"frozen": "p_c frozen at the trim's (as for the vehicle)",
                  "equilibrium": "gas in equilibrium: sigma held at sigma0 (the other limit)",
                  "balance": "the model's gas balance linearised (breathing mode included)"}


def _rig_trim(speed: float, cone_angle_deg: float, contact: str | None):
    """The rig trim on ``contact``, or with None the report's (:func:`validation.linear.rig_point_trim`;
    RigTrimError when no wall has one)."""
    if contact is not None:
        return rig_trim_point(speed, cone_angle_deg, contact)
    trim = rig_point_trim(speed, cone_angle_deg)
    if trim is None:
        raise RigTrimError(f"margins_cli: no rig trim on any wall ({', '.join(RIG_CONTACTS)}) at V = {speed:g} m/s, "
                           f"beta_n = {cone_angle_deg:g} deg, delta_z = 0 deg")
    return trim


def rig_margins_main(speed: float, cone_angle_deg: float, contact: str | None = None,
                     order: int = DEFAULT_PADE_ORDER, export: str | None = None, command: str = "") -> int:
    """``supercav margins --rig``: trim, poles and frequency response of the rig at one condition.

    ``contact`` None: the trim the report analyses (upper, else lower, else free wall; ``RIG_CONTACTS`` order).
    ``export``: also write the three gas models' linear models to that file
    (:mod:`validation.linear_export`; ``command`` is recorded in it).
    Returns the exit code (0; 2 when the input is out of range, no trim with that contact exists or the export
    cannot be written).
    """
    try:
        check_range("pade_order", order, *PADE_ORDERS, "margins_cli.rig_margins_main", "")
        if export is not None:
            export_suffix(export, "--export")
            check_export_path(export, "--export")
        trim = _rig_trim(speed, cone_angle_deg, contact)
        contact = trim.contact
    except (ParameterError, RigTrimError) as error:
        print(f"supercav margins --rig: {error}", file=sys.stderr)
        return 2
    results = {gas: rig_analyse(trim, order, gas) for gas in TrimLinearisation.GAS_MODELS}
    main = results["frozen"]
    reference = tank_ricochet_frequency()
    print(f"Linearised pitch dynamics of the towing-tank rig (paper section 10; ASSUMED rig of "
          f"{shown_path(selected_file('rig_assumptions').resolve())}), V = {speed:g} m/s, "
          f"beta_n = {cone_angle_deg:g} deg, "
          f"delta_z = {math.degrees(trim.delta_z):g} deg, tail on the {contact} wall")
    rows = [
        ("trim pitch psi*", f"{math.degrees(trim.pitch):.4f}", "deg (moment about the pivot zero)"),
        ("sigma0 (gas equilibrium)", f"{trim.sigma:.5f}", "1"),
        ("static stiffness d(domega/dt)/dpsi", f"{trim.stiffness:.2f}",
         "1/s^2 (the steady cavity at each pitch, its gas in equilibrium: the trim solver's moment curve; "
         "< 0 restoring)"),
        ("pivot inertia", f"{trim.pivot_inertia:.4g}", "kg m^2"),
        ("transit delay tau", f"{1e3 * trim.transit_time:.2f}", "ms"),
        ("Pade order", f"{order}", "(the modes are the Pade poles confirmed as roots with the exact delay, "
                                   "rig_delay_root)"),
        ("dM_pivot/d(delta_z), cavity frozen", f"{main.moment_effectiveness:.4g}", "N m/rad"),
        ("trim slope dpsi*/d(delta_z)", f"{results['equilibrium'].static_gain:.4g}",
         "rad/rad (gas in equilibrium; DC gain with p_c frozen: " + f"{main.static_gain:.4g})"),
    ]
    width = max(len(name) for name, _, _ in rows)
    for name, value, unit in rows:
        print(f"  {name:<{width}}  {value:>12}  {unit}")
    for gas, result in results.items():
        label = RIG_GAS_LABELS[gas]
        listed, left_out = _listed_modes(result.roots, trim.transit_time, order)
        print(f"  modes [1/s], {label}:")
        print(_pole_table(listed))
        if left_out:
            print(f"    ({left_out} further damped mode{'s' if left_out != 1 else ''} with |s| tau > {order} not listed)")
        print(f"    roots with Re > 0, confirmed / argument principle: {_root_count_text(result.roots, result.root_count)}"
              f" (R = {result.root_count.radius:.4g} 1/s" + (", same count at 2 R)" if gas == "balance" else ")"))
    print(f"  pitch mode against the tank's ricochet, {reference.value:g} Hz ({reference.source}): "
          f"{main.frequency:.3f} Hz (p_c frozen), {results['equilibrium'].frequency:.3f} Hz (gas in equilibrium), "
          f"{100.0 * (main.frequency / reference.value - 1.0):+.0f} %. A prediction: nothing of the rig was "
          f"fitted on the 4.6 Hz; the tank's ricochet is a wall-to-wall oscillation, this a small oscillation "
          f"about steady {contact}-wall contact")
    print(f"  delta_z -> pitch transfer function (p_c frozen): order {main.plant.nstates} (2 pitch states + "
          f"{main.plant.nstates - 2} Pade states), DC gain {main.static_gain:.4g} rad/rad (p_c frozen: not the "
          f"trim slope); "
          f"frequency response |psi/delta_z| [rad/rad], phase [deg]:")
    for hz in (0.1, 0.5, 1.0, main.frequency, 4.6, 10.0):
        value = complex(main.pitch_transfer(2j * math.pi * hz))
        print(f"    {hz:7.3f} Hz  {abs(value):10.4g}  {math.degrees(math.atan2(value.imag, value.real)):+8.2f}")
    trims = adapter_trims(speed, cone_angle_deg, contact)
    print("  trim pitch at the tank's fixed rotary angles (paper section 2) [deg]: " + ", ".join(
        f"delta_z {angle:+g}: {math.degrees(pitch):+.3f}" if math.isfinite(pitch) else f"delta_z {angle:+g}: no trim"
        for angle, pitch in trims.items()))
    print("  no loop margins: the rig is not controlled (the rotary angle is a fixed adapter in each tank run), "
          "so there is no feedback loop whose gain or phase margin would mean something; the open-loop "
          "poles and the frequency response above describe it")
    return _export(results, export, command)


def _export(result, export: str | None, command: str, settings: dict | None = None,
            closed_loop_stable: bool | None = None) -> int:
    """Write ``result``'s linear models to ``export`` (None: nothing); the exit code (2 when it cannot be written).
    ``closed_loop_stable``: the printed verdict (vehicle; the file's delay margin is none when it is False)."""
    if export is None:
        return 0
    record = linear_model_record(result, command=command, settings=settings, closed_loop_stable=closed_loop_stable)
    folder = Path(export).parent
    made_folder = not folder.exists()  # write_linear_model makes it, as --out's folder is made; said below
    try:
        path = write_linear_model(record, export)
    except OSError as error:
        print(f"supercav margins --export: could not write {export!r}: {error}", file=sys.stderr)
        return 2
    # the blocks actually written: with the gas balance a block has no exact-delay form (a review of 2026-12-14
    # found "exact-delay and Pade state-space forms" printed for --gas balance, whose longitudinal block has none)
    exact = [name[:-len("_delay_A")] for name in record if name.endswith("_delay_A")]
    pade = [name[:-len("_A")] for name in record
            if name.endswith("_A") and not name.endswith("_delay_A") and name != "closed_loop_A"]
    print(f"  linear models written to {path} (state-space forms, Pade delays: {', '.join(pade) or 'none'}; "
          f"exact-delay forms: {', '.join(exact) or 'none'}; names, units, signs and FMU variables "
          f"(<block>_signal_conventions); "
          f"validation.linear_export.read_linear_model reads it back)"
          + (f"; made the folder {folder}, which did not exist" if made_folder else ""))
    return 0


def margins_main(argv=None) -> int:
    """``supercav margins --cone-angle DEG [--pade-order N]``: print the linearised results of one trim.

    With ``--rig [--speed V] [--contact upper|lower|free]``: the towing-tank rig instead
    (:func:`rig_margins_main`).

    Returns the exit code (0; 2 when no balance exists at that cone angle or an argument is invalid).
    """
    parser = argparse.ArgumentParser(prog="supercav margins",
                                     description="Linearised stability of a balanced point (paper sections 6-7)")
    parser.add_argument("--cone-angle", type=float, default=40.0, help="cone angle beta_n [deg], 30-180 (default 40)")
    parser.add_argument("--pade-order", type=int, default=DEFAULT_PADE_ORDER,
                        help=f"order of the Pade approximation of the transit delay, {PADE_ORDERS[0]}-{PADE_ORDERS[1]} "
                             f"(default {DEFAULT_PADE_ORDER})")
    parser.add_argument("--figures", default=None, metavar="DIR",
                        help="also write the Bode and Nyquist figures of the loops, with the margins and the Pade "
                             "limit marked, as DIR/linear_bode_<beta>.png and DIR/linear_nyquist_<beta>.png")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help="a vehicle parameter by its FMU name (repeatable; docs/fmu-interface.md), e.g. "
                             "--set x_cg=3.2 --set fin_span=0.2; the trim and its loops are then this vehicle's "
                             "(k1, k2, k3 set the law's gains)")
    parser.add_argument("--gas", choices=TrimLinearisation.GAS_MODELS, default=None,
                        help="the cavity gas of the vehicle's linearisation: frozen (p_c held, the default and the "
                             "report's), equilibrium (sigma held) or balance (the model's gas balance linearised; "
                             "docs/linearisation.md section 8)")
    parser.add_argument("--export", default=None, metavar="FILE",
                        help="also write the linear models the printout is computed from (the exact-delay form "
                             "dx/dt = A x + B u + E w(t - tau), the Pade state-space form, the law's gains, the "
                             f"modes; names, units, signs and the FMU variables, the rotary-angle limit, the "
                             f"code's commit) to FILE, in the format of its suffix: "
                             f"{', '.join(EXPORT_FORMATS)} (numpy, MATLAB, JSON)")
    add_rig_arguments(parser)
    words = sys.argv[1:] if argv is None else list(argv)
    args = parser.parse_args(words)
    command = " ".join(["supercav", "margins", *words])
    if args.rig:
        if args.gas is not None:
            parser.error("--gas applies to the vehicle's trim; --rig prints all three gas models")
        if args.set:
            parser.error("--set applies to the vehicle's trim; the rig's parameters are tank_data's "
                         "(tank_data/rig_assumptions.toml)")
        if args.figures is not None:
            parser.error("--figures draws the loops of a vehicle balance; the rig has no loop (use the report's "
                         "linear_rig.png)")
        from .tank_data import TankDataError, check_input_files
        try:  # a file selected by its environment variable: one line, exit 2; it was a traceback, exit 1
            check_input_files()
        except TankDataError as error:
            print(f"supercav margins --rig: {error}", file=sys.stderr)
            return 2
        return rig_margins_main(RIG_DEFAULT_SPEED if args.speed is None else args.speed, args.cone_angle,
                                args.contact, args.pade_order, args.export, command)
    ignored = [flag for flag, value in (("--speed", args.speed), ("--contact", args.contact)) if value is not None]
    if ignored:
        parser.error(f"{' and '.join(ignored)} only {'applies' if len(ignored) == 1 else 'apply'} with --rig "
                     f"(the vehicle's trim is at its section 5 speed)")
    gas = "frozen" if args.gas is None else args.gas
    if gas == "balance" and args.figures is not None:
        parser.error("--figures draws the exact-delay loops, which have no gas states; not with --gas balance")
    problem = None if args.figures is None else output_folder_problem("--figures", args.figures, "the PNGs")
    if problem is not None:  # before the analysis (it was "supercav: [Errno 17] File exists" after it, exit 1)
        parser.error(problem)
    try:
        check_range("pade_order", args.pade_order, *PADE_ORDERS, "margins_cli.margins_main", "")
        # the option's own name in the message (it was linear.trim_point's cone_angle_deg; new-user review)
        check_range("--cone-angle", args.cone_angle, 30.0, 180.0, "margins_cli.margins_main", "deg")
        if args.export is not None:
            export_suffix(args.export, "--export")
            check_export_path(args.export, "--export")
        parameters = vehicle_parameters(args.set)
        gains = tuple(float(parameters.get(name, default)) for name, default in zip(("k1", "k2", "k3"), PAPER_GAINS))
        trim = trim_point(args.cone_angle, parameters, gains)
        # the gas balance's breathing case refuses what its theory does not cover (e.g. --set
        # gas_supply_reference=1): a message and exit 2, as for the trim, not a traceback
        result = analyse(trim, args.pade_order, gas=gas)
    except BalanceError as error:
        print(f"supercav margins: no trim point at beta_n = {args.cone_angle:g} deg: {error}", file=sys.stderr)
        return 2
    except ParameterError as error:
        print(f"supercav margins: {error}", file=sys.stderr)
        return 2
    settings = ", ".join(f"{name} = {value:g}" if not isinstance(value, bool) else f"{name} = {value}"
                         for name, value in parameters.items())
    print(f"Linearised stability at the balanced point, beta_n = {args.cone_angle:g} deg "
          f"(paper section 6 balance, section 7 law ({trim.stabilizer.law}), k = {gains})"
          + (f"; vehicle set: {settings}" if settings else ""))
    print("  loop broken at the cavitator's rotary angle delta_z: L(s) = -K G(s), G the plant from delta_z to "
          "(y, v_y, psi, dpsi/dt), K the law's gains; margins are those of L (docs/linearisation.md section 2)")
    roots_closed = result.closed_loop_roots
    verdict = _closed_loop_verdict(result)  # the confirmed poles, or the exact root count where they miss roots
    exact = None if gas == "balance" else exact_loop_margins(result)
    delay_margins = None if gas == "balance" else result.delay_margins
    printed_phase = (math.nan, math.nan, "") if gas == "balance" else trusted_margins(result, exact)["phase"]
    rows = [
        ("delta_z*", f"{math.degrees(trim.delta_z):.4f}", "deg" + (" (eq. 1 extrapolated)" if trim.extrapolated else "")),
        ("psi*", f"{math.degrees(trim.pitch):.4f}", "deg"),
        ("tail load: planing / fins", f"{1e-3 * trim.planing_force:.3f} / {1e-3 * trim.fin_force:.3f}",
         "kN" + ("" if trim.planing_force > 0.0 else " (no planing contact: the fins carry the afterbody)")),
        ("sigma", f"{trim.sigma:.5f}", "1"),
        ("cavity gas", gas, RIG_GAS_LABELS[gas]),
        *((("  neutral depth", "two roots at s ~ 0", "with sigma held the loads do not see the depth: the root counts "
            "and the depth-mode loop near s = 0 are not meaningful (docs/linearisation.md section 8)"),)
          if gas == "equilibrium" else ()),
        ("transit delay tau", f"{1e3 * trim.transit_time:.3f}", "ms"),
        ("Pade order", f"{args.pade_order}", "(the verdicts count the Pade poles confirmed as roots with the exact "
                                              "delay, delay_root)"),
        ("law gains K (y, v_y, psi, dpsi/dt)", " ".join(f"{g:+.5g}" for g in result.gain[0]),
         "rad/m, rad s/m, 1, s"),
        ("dM_z/d(delta_z)", f"{1e-3 * result.moment_effectiveness:.3f}", "kN m/rad"),
        ("dF_y/d(delta_z)", f"{1e-3 * result.force_effectiveness:.3f}", "kN/rad"),
        (f"depth modes (|s| < {DEPTH_MODE_LIMIT:g} rad/s):", "", ""),
        ("  open loop", _pole_text(result.open_loop_depth_poles), "1/s"),
        (f"  law ({trim.stabilizer.law})", _pole_text(result.closed_loop_depth_poles), "1/s"),
        *_split_warning(result),
        *_depth_loop_rows(result, gas),
        ("full loop (all modes, planing-delay modes included):", "", ""),
        ("  open loop", "unstable" if result.open_loop_unstable else "stable", ""),
        (f"  closed loop law ({trim.stabilizer.law})", *verdict[1:]),
        ("  unstable closed-loop modes", _pole_text(roots_closed[roots_closed.real > 0.0]),
         "1/s (Pade poles confirmed as roots with the exact delay)"),
        ("  roots Re > 0, open loop", _root_count_text(result.open_loop_roots, result.open_loop_root_count),
         f"confirmed / argument principle (R = {result.open_loop_root_count.radius:.4g} 1/s)"),
        ("  roots Re > 0, closed loop", _root_count_text(result.closed_loop_roots, result.closed_loop_root_count),
         f"confirmed / argument principle (R = {result.closed_loop_root_count.radius:.4g} 1/s)"),
        *_margin_rows(result.loop, result.gain_margin, result.phase_margin, result.phase_crossover,
                      result.gain_crossover, verdict[0], trim.transit_time, result.order,
                      exact=exact),
        *_delay_margin_rows(delay_margins, verdict[0], printed_phase, trim.transit_time),
        ("  stable for K times", "not computed", "(the exact loop with the gas balance is counted at K only)")
        if gas == "balance" else
        _gain_range_row(*_full_loop_stable_gains(result),
                        f"(argument principle on the exact-delay loop at each factor; inf: stable up to the scan's "
                        f"last, {FULL_LOOP_GAIN_FACTORS[-1]:g})"),
    ]
    width = max(len(name) for name, _, _ in rows)
    for name, value, unit in rows:
        print(f"  {name:<{width}}  {value:>24}  {unit}")
    delay = (trim.transit_time, result.order)
    print("  longitudinal open-loop poles [1/s] (plant + Pade delay states):")
    print(_format_poles(result.open_loop_poles, *delay))
    print("  longitudinal closed-loop poles [1/s]:")
    print(_format_poles(result.closed_loop_poles, *delay))
    print("  lateral open-loop poles [1/s]:")
    print(_format_poles(result.lateral_poles, *delay))
    if args.figures is not None:
        _write_margin_figures(result, args.cone_angle, args.figures, delay_margins, verdict[0])
    return _export(result, args.export, command, parameters, closed_loop_stable=verdict[0])


#: ``supercav margins --set``: run options (``supercav_fmu.interface`` parameters) that neither the trim
#: (:func:`validation.linear.trim_point`) nor the linearised loops read, or whose other values the linearisation does not model;
#: :func:`vehicle_parameters` accepts them only at their interface default, so that the printed "vehicle set"
#: never names a setting the printed numbers ignore. Checked 2026-12-13: at 40 deg each non-default value
#: below gives the default's trim and closed-loop roots unchanged (speed_mode = 1 changes the balance, a
#: trim without thrust, but the linear model holds the speed by the thrust).
NOT_LINEARISED = {
    "autopilot": "the loops printed are always open and closed with law (16)/(17)",
    "program_path": "the closed loop printed is law (16)/(17), not the program path",
    "delta_z_from_balance": "an input convention of a run without the autopilot",
    "initial_pitch": "the trim is the section 6 balance, not a start pitch",
    "pivot_station": "a parameter of the rig (--rig)",
    "roll_control": "the linear model holds the roll at zero",
    "speed_mode": "the linear model holds the speed by the thrust, speed_mode = 0",
    "cavity_pressure_mode": "the linear model's gas is --gas (default p_c frozen), not the run's mode",
}


def vehicle_parameters(assignments) -> dict:
    """The ``--set NAME=VALUE`` words of ``supercav margins`` as interface parameters.

    Parameters
    ----------
    assignments : iterable of str
        ``NAME=VALUE`` with NAME an FMU parameter (``supercav_fmu.interface``; the names and ranges of
        docs/fmu-interface.md).

    Returns
    -------
    dict
        name -> value (bool, int or float by the parameter's type), each within its interface range.

    Raises
    ------
    ParameterError
        Not NAME=VALUE, an unknown name, an input or output (the cone angle is ``--cone-angle``), a value of
        the wrong type or out of range, a rig/balance switch that would not give a vehicle trim, a run option
        the linearisation does not represent set to another value than its default
        (:data:`NOT_LINEARISED`: the printout would name a setting its numbers ignore), or a name given twice;
        the message names the word and the valid range or value.
    """
    from supercav_fmu import interface
    from supercav_fmu.fmu_driver import parse_assignment

    table = interface.by_name()
    parameters, words = {}, {}
    for text in assignments:
        name, value = parse_assignment(text)
        variable = table[name]
        if name in words:
            raise ParameterError(f"--set {text}: {name} is already set by --set {words[name]} (give each parameter "
                                 f"once)")
        words[name] = text
        if variable.causality != "parameter":
            raise ParameterError(f"--set {text}: {name!r} is an FMU input; a trim is set by parameters "
                                 f"(the cone angle: --cone-angle)")
        if name in ("rig_mode", "start_balanced"):
            raise ParameterError(f"--set {text}: {name} cannot be changed here (a vehicle trim is the section 6 "
                                 f"balance; the rig: --rig)")
        problem = interface.value_problem(variable, value)
        if problem is not None:
            raise ParameterError(f"--set {text}: parameter {problem}")
        if name in NOT_LINEARISED and value != variable.start:
            raise ParameterError(f"--set {text}: {name} is not represented by the linearisation "
                                 f"({NOT_LINEARISED[name]}); only its default {name} = {variable.start} is accepted")
        parameters[name] = value
    return parameters


def _write_margin_figures(result: TrimAnalysis, beta: float, out_dir, delay_margins=None,
                          closed_loop_stable: bool | None = None) -> None:
    """``supercav margins --figures DIR``: the report's Bode and Nyquist figures of this trim (PNG).

    ``delay_margins`` (:func:`validation.linear.loop_delay_margins`, None with the gas balance) and
    ``closed_loop_stable`` (the printed verdict) are those of the printout: the Bode figure marks every gain
    crossover of the exact-delay loop and the delay margin the printout gives (:func:`validation.figures_linear.
    plot_bode`).
    """
    import matplotlib  # only with --figures: `supercav margins` itself draws nothing

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .figures_linear import plot_bode, plot_nyquist

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    for name, draw in (("bode", lambda *common: plot_bode(*common, delay_margins, closed_loop_stable)),
                       ("nyquist", plot_nyquist)):
        figure = draw(result, beta)
        try:
            path = out_dir / f"linear_{name}_{beta:g}.png"
            figure.savefig(path, dpi=120)
            print(f"  figure: {path}")
        finally:
            plt.close(figure)


if __name__ == "__main__":
    sys.exit(margins_main())
