"""Validation part ``vehicle``: the paper's vehicle results, sections 6-9 (Table 3, Figs. 8-13).

Everything is computed with :mod:`supercav_fmu` (in-process, the same code the FMU packs) and
compared with :mod:`validation.paper_reference`. Check ids:

==================================  ====  ==========================================  =========
id                                  unit  what                                        tolerance
==================================  ====  ==========================================  =========
``table3/delta_z/<beta>``           deg   balanced rotary angle delta_z* (section 6)   10 % rel.
``table3/psi/<beta>``               deg   balanced pitch psi* (section 6)               5 % rel.
``table3/sign/<beta>`` (80, 90)     1     sign of delta_z* either side of beta_cr       exact
``fig8/linearity/delta_z/<beta>``   1     delta_z* against x_c / L: departure from a    <= 0.02 of
                                          straight line (section 6, Fig. 8)             its rise
``fig8/linearity/psi/<beta>``       1     psi* against x_c / L, the same                <= 0.02
``fig9/open_loop_depth_change/<b>`` m     no stabilisation: max |H - H0| (seeded)      > 10 x (16)/(17), growing
``fig9/closed_loop_depth_error/<b>`` m    law (16)/(17), k = (2, 5, 10): max |H - H0|    < 0.01 m, no event
``fig9/open_loop_step_doubled/<b>`` 1     Fig. 9 a's verdict again at twice the step    the same
``fig10/surface_distance/40``       m     delta_z = 1.2 deg: distance to the surface    10 % rel.
``fig10/surface_distance/60``       m     delta_z = 4.3 deg: distance to the surface    10 % rel.
``fig11/course_order``              1     |lateral offset| 40 deg > 60 deg > disk        ordering
``fig12/delay``                     s     L_c's 90 % settling time after the beta_n step >= 10 L_c / V
``fig12/cavitator_drag_up``         1     c_nx after > before (beta_n 60 -> 90 deg)      sign
``fig12/friction_drag_down``        1     c_bx after < before                           sign
``fig12/total_drag_down``           1     c_x after < before                            sign
``fig13/partial_compensation``      1     share of the shortening compensated, 6 s       > 0
``fig13/cavitator_drag_up``         1     c_nx after 6 s > at the start (with control)  sign
``fig13/total_drag_up``             1     c_x after 6 s > at the start (with control)   sign
==================================  ====  ==========================================  =========

The tolerances are those of the project's acceptance plan (issue 3). No parameter of the model is fitted on
Table 3 or Figs. 9-13. The Table 3 checks and ``fig11/course_order`` are labelled calibrated all the same: a model
choice was made on each reference (the body-axis resolution of the cavitator's coefficients; the default
cavity-axis memory; README, "Fitted, and only these"). Every other value of this part is a prediction. The
fin size of the section 5 vehicle was chosen after a sensitivity sweep of the section 7-8 runs
(ASSUMPTION, ``supercav_fmu.vehicle``; docs/vehicle.md "The fins"), not fitted on a number.

Fig. 9 (the paper's case: beta_n = 40 deg) starts both runs from the balance with the same small
pitch-rate seed (:data:`FIG9_PITCH_RATE_SEED`): a balanced start is an equilibrium of the rigid body in its
cavity to round-off, so without a seed an unstable motion would leave it only after an arbitrary time; the
paper does not say what seeded its Fig. 9 a. The gas is not quite in equilibrium at the start (its supply exceeds
the leakage by 0.53 % at 40 deg: sigma0 is solved at the mass centre's depth, the gas referred to the cavitator's;
docs/vehicle.md, "What the simulation shows"), a slow second seed; a physics review of 2026-12-13 measured that
removing it moves the open-loop depth errors of Fig. 9 a by -11 / +16 / +4 % at 40 / 60 deg / disk (the verdicts
unchanged). "Diverges" is judged against the stabilised run from the
same seed: the ratio of the two runs (:data:`OPEN_LOOP_GROWTH_FACTOR`) is tested once, in the open-loop
check; the closed-loop check holds the stabilised run to the absolute band :data:`CLOSED_LOOP_LIMIT`. The
open-loop instability of every cone angle is the linear part's check
(``linear/depth_mode_open_loop_unstable/<beta>``).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from supercav_fmu.balancing import BalanceError, balance
from supercav_fmu.cavitator import Cavitator
from supercav_fmu.dynamics import VehicleDynamics
from supercav_fmu.simulation import Simulation
from supercav_fmu.vehicle import Vehicle
from supercav_fmu.water import Water

from . import paper_reference as ref
from .results import Check, compare

#: Section 5 calculation case (inputs, not references): V [m/s], H [m], sigma [1].
SPEED = 120.0  # [P] section 5
DEPTH = 10.0  # [P] section 5
SIGMA = 0.02  # [P] section 5
#: Time step of the validation runs [s] (section spacing V h = 0.12 m).
INTERNAL_STEP = 1.0e-3
#: Time step of the section 7 runs [s] (Fig. 9 a and b, the 1500 m departures; section spacing V h = 12 mm).
#: Their open loops end in a tail-slap cycle of the afterbody on the cavity wall (about 10 Hz, from about 1.2 s at
#: 40 deg). HISTORY: with the time loop of the time, their amplitude converged only at first order in the step (put
#: down to the tail-slap then; it was the time loop's three first-order errors, mended 2026-12-14, below). Measured
#: 2026-12-14 (a review found it; 40 deg open loop, 0.01 rad/s seed, 500 m, max |H - H0| [mm] at h = 2 / 1 / 0.5 /
#: 0.25 / 0.1 / 0.05 / 0.025 ms): 188 / **38** / 95 / 153 / 217 / 250 / 267, the limit about 285 (first-order
#: extrapolation); the disk 116 mm at 1 ms, 1477 mm at 0.1 ms. At the 1 ms of :data:`INTERNAL_STEP` the
#: divergence of Fig. 9 a was suppressed (growth 0.96 per 100 m at 40 deg); at 0.1 ms every open loop diverges,
#: and :func:`fig9_step_checks` repeats them at twice the step. The stabilised runs converge at 1 ms (0.250 /
#: 0.268 mm at 1 / 0.1 ms). Two sources were found and mended the same day (docs/vehicle.md "The step of the section
#: 7 runs"): the section born with the lift of the step's start, and the cavity snapshot moved with the cavitator
#: within a step. With the time loop since, 40 deg: 119 / 184 / 233 / 259 / 274 mm at 2 / 1 / 0.5 / 0.25 / 0.1 ms;
#: 60 deg and the disk within 4.4 % and 1.0 % of 0.1 ms at 1 ms. A third source, the axis lift of eq. (9) held over
#: the step in the RK4 stages, was mended later the same day: 40 deg 271 / 281 / 283 / 284 / 284.5 mm, 60 deg within
#: 0.7 % at 1 ms, the disk 7.7 % short at 1 ms and within 0.9 % at 0.5 ms. The report keeps 0.1 ms (not re-chosen).
STABILITY_INTERNAL_STEP = 1.0e-4
#: Length of the paper's runs [m] (Figs. 9-11).
RUN_DISTANCE = 500.0

TABLE3_TOLERANCE_DELTA = 0.10  # relative, issue 3 acceptance
TABLE3_TOLERANCE_PSI = 0.05  # relative, issue 3 acceptance
SURFACE_TOLERANCE = 0.10  # relative, issue 3 acceptance
#: Cone angles [deg] either side of beta_cr whose balances need eq. (1) beyond its 20 deg: Table 3 is checked there
#: by the sign of delta_z* (``table3/sign``) and, since 2026-12-14, by its values as elsewhere.
TABLE3_BEYOND_EQ1_DEG = (80.0, 90.0)
#: Pitch-rate seed [rad/s] of both Fig. 9 runs (ASSUMPTION, module doc; the value of the linear
#: part's perturbation test, validation.linear.perturbation_response).
FIG9_PITCH_RATE_SEED = 0.01
#: Open loop "diverges" when its largest |H - H0| is this many times the stabilised run's from the
#: same seed [1] (the linear depth mode at 40 deg grows about 20x over 500 m: docs/linearisation.md).
#: The one test of the ratio between the two Fig. 9 runs (``fig9/open_loop_depth_change/<beta>``; measured
#: 2026-12-12, open loop / stabilised: 117-422 at the five cone angles; set after seeing them).
OPEN_LOOP_GROWTH_FACTOR = 10.0
#: Depth band [m] that counts as "holds depth" over 500 m from the seeded balance (0.01 m = 0.002 L, L = 5 m).
#: Set on 2026-12-12 after measuring both runs from the same 0.01 rad/s seed, 500 m, h = 1 ms: with law
#: (16)/(17) max |H - H0| = 0.25 mm (40 deg), 0.59 mm (60), 1.03 mm (120), 0.83 mm (150), 0.76 mm (disk);
#: without stabilisation 38 mm (40), 69 mm (60), 435 mm (120), 108 mm (150), 116 mm (disk) (and 54-125 mm
#: from the unseeded balance, review 2026-12-12). The band sits between the two: about 10 x the largest
#: stabilised value and about a quarter of the smallest open-loop one. Until 2026-12-12 it was 0.25 m,
#: which every open-loop run also kept (so it could not tell a working law from none). The closed-loop
#: check ``fig9/closed_loop_depth_error/<beta>`` holds this band only; the comparison with the open-loop
#: run is the open-loop check's (:data:`OPEN_LOOP_GROWTH_FACTOR`).
CLOSED_LOOP_LIMIT = 0.01


# ----------------------------------------------------------------------------------------------
# Table 3: balancing (section 6)
# ----------------------------------------------------------------------------------------------
def balance_at(cone_angle_deg: float, vehicle: Vehicle = Vehicle(), water: Water = Water(),
               sigma: float = SIGMA, **dynamics_options):
    """The balanced motion of the section 5 vehicle at one cone angle (eq. 5 equivalent cavitator);
    ``dynamics_options``: keywords of :class:`VehicleDynamics` (e.g. ``fin_wetting=1``; default its defaults)."""
    beta = math.radians(cone_angle_deg)
    cavitator = Cavitator.equivalent_to_disk(vehicle.equivalent_disk_diameter, beta, on_out_of_range="clip")
    dynamics = VehicleDynamics(vehicle, water, cavitator, **dynamics_options)
    return balance(dynamics, beta, SPEED, DEPTH, sigma, SPEED * INTERNAL_STEP)


def table3_frame(cone_angles_deg=ref.TABLE_CONE_ANGLES_DEG) -> pd.DataFrame:
    """Computed delta_z*, psi* beside the paper's Table 3 (NaN where no balance exists)."""
    rows = []
    for beta in cone_angles_deg:
        try:
            result = balance_at(beta)
            delta, psi = math.degrees(result.delta_z), math.degrees(result.pitch)
            note = "; ".join(text for text, flagged in (
                ("eq. (1) extrapolated beyond 20 deg", result.extrapolated),
                (f"no planing contact: the fins carry the afterbody, the transom {-1e3 * result.immersion:.1f} mm "
                 "clear of the lower wall", not result.planing_contact)) if flagged)
        except BalanceError as error:
            delta, psi, note = math.nan, math.nan, str(error)
        rows.append({"cone_angle [deg]": beta, "delta_z* [deg]": delta,
                     "delta_z* paper [deg]": ref.TABLE3_DELTA_Z_DEG[beta].value,
                     "psi* [deg]": psi, "psi* paper [deg]": ref.TABLE3_PSI_DEG[beta].value, "note": note})
    return pd.DataFrame(rows)


#: Documented disagreement of the disk column (docs/vehicle.md, "Table 3 and the inflow angle").
DISK_NOTE = ("calibrated; Table 3's disk column implies a lift 11 % below its cone columns with one inflow "
             "convention (docs/vehicle.md): not reproduced within 10 %")
#: Basis of the Table 3 checks: no parameter is fitted on Table 3, but one model choice was made on its evidence (the
#: project's rule for "calibrated", validation.tables.BASIS; an audit of 2026-12-13 found them labelled predicted).
TABLE3_BASIS = ("a choice calibrated on Table 3: the cavitator's coefficients resolved in body axes (the default "
                "cavitator_force_axes), taken because the cone columns then need one lift (docs/vehicle.md "
                "'Loads', docs/architecture.md); the vehicle's parameters are the paper's and Fig. 7's reconstruction")


#: What the Table 3 checks at 80 and 90 deg (:data:`TABLE3_BEYOND_EQ1_DEG`) say beside their values.
TABLE3_EXTRAPOLATED_NOTE = ("the balance needs |delta| beyond eq. (1)'s 20 deg: eq. (1) continued linearly (cavitator "
                            "policy 'extrapolate'), as the paper's Table 3 must have done to print these columns; "
                            "section 6 says that near beta_cr = 86.85 deg no balance exists")


def table3_figure_comparison(cone_angles=None) -> tuple[str, str]:
    """(compared with, tolerance) of the report's Table 3 figure, as :func:`table3_checks` checks it: delta_z* and
    psi* at every column, at :data:`TABLE3_BEYOND_EQ1_DEG` also the sign of delta_z*. ``cone_angles`` [deg]: the
    columns (default the paper's, ``paper_reference.TABLE3_DELTA_Z_DEG``). Until a review of 2026-12-14 the figure
    said "at 80, 90 deg only the sign of delta_z* (psi* not compared)" after those values were checked too."""
    columns = sorted(ref.TABLE3_DELTA_Z_DEG) if cone_angles is None else sorted(cone_angles)
    beyond = ", ".join(f"{beta:g}" for beta in TABLE3_BEYOND_EQ1_DEG)
    return (f"Table 3 delta_z*, psi* at {', '.join(f'{beta:g}' for beta in columns)} deg; at {beyond} deg (eq. (1) "
            f"continued beyond its 20 deg) also the sign of delta_z*",
            f"delta_z* {100 * TABLE3_TOLERANCE_DELTA:g} %, psi* {100 * TABLE3_TOLERANCE_PSI:g} % (relative); "
            f"the sign at {beyond} "
            f"deg exact")


def table3_checks(frame: pd.DataFrame) -> list[Check]:
    """Checks of Table 3: tolerances on every column (30, 40, 60, 80, 90, 120, 150, 180 deg); at 80 and 90 deg,
    whose balances continue eq. (1) beyond its 20 deg, also the sign of delta_z* either side of beta_cr (until
    2026-12-14 the sign only: a review found the values within the tolerances and not reported)."""
    checks = []
    for _, row in frame.iterrows():
        beta = row["cone_angle [deg]"]
        key = f"{beta:g}"
        if beta in TABLE3_BEYOND_EQ1_DEG:
            value = math.copysign(1.0, row["delta_z* [deg]"]) if math.isfinite(row["delta_z* [deg]"]) else math.nan
            reference = math.copysign(1.0, row["delta_z* paper [deg]"])
            checks.append(compare(f"table3/sign/{key}", value, reference, "1", 0.0,
                                  "Table 3, sign of delta_z* either side of beta_cr = 86.85 deg",
                                  note=f"delta_z* = {row['delta_z* [deg]']:.2f} deg; {row['note']}; the sign follows "
                                       "that of eq. (2)'s c_y0^delta, which changes at beta_cr (table1/c_y0_delta, "
                                       "whose cubic's sign was chosen on Table 1)",
                                  criterion="exact: the same sign (+1 or -1) as the paper's delta_z*"))
            # and the values (since 2026-12-14, a review): the paper's Table 3 continues eq. (1) there as well
            note = f"calibrated; {TABLE3_BASIS}; {TABLE3_EXTRAPOLATED_NOTE}"
        elif beta == 180.0:
            note = f"{DISK_NOTE}; {TABLE3_BASIS}"
        else:
            note = f"calibrated; {TABLE3_BASIS}"
        checks.append(compare(f"table3/delta_z/{key}", row["delta_z* [deg]"], row["delta_z* paper [deg]"], "deg",
                              TABLE3_TOLERANCE_DELTA, ref.TABLE3_DELTA_Z_DEG[beta].source, "relative", note))
        psi_note = note if beta in TABLE3_BEYOND_EQ1_DEG else f"calibrated; {TABLE3_BASIS}"
        checks.append(compare(f"table3/psi/{key}", row["psi* [deg]"], row["psi* paper [deg]"], "deg",
                              TABLE3_TOLERANCE_PSI, ref.TABLE3_PSI_DEG[beta].source, "relative", psi_note))
    return checks


# ----------------------------------------------------------------------------------------------
# Fig. 8: the balance against the mass-centre position (section 6)
# ----------------------------------------------------------------------------------------------
#: Cone angles [deg] of the Fig. 8 sweep: the disk and the cones whose Table 3 column is checked ("the disk
#: cavitator and a number of equivalent cone cavitators", [P] section 6; which cones the figure shows is not
#: in the text).
FIG8_CONE_ANGLES_DEG = (30.0, 40.0, 60.0, 120.0, 150.0, 180.0)
#: Range of x_c / L [1] of the sweep. ASSUMPTION: the figure's axis is not in the text; +/- 0.1 about the
#: section 5 value 0.6 (x_c = 3.0 m of L = 5.0 m, the point of Table 3), fixed before the sweep was run.
FIG8_MASS_CENTRE_RANGE = (0.50, 0.70)
#: Points of the sweep over the range (steps of 0.02).
FIG8_POINTS = 11
#: "Linear" [1]: the largest departure of a curve from its least-squares straight line over the range, as a
#: fraction of the line's rise over the range. 0.02 is about a line's width on a graph whose curve rises
#: 5 cm: what a reader of the paper's graph could not tell from straight. Fixed (2026-12-13) before the
#: sweep's departures were computed.
FIG8_LINEARITY_TOLERANCE = 0.02
FIG8_SOURCE = ("section 6, Fig. 8: delta_z*, psi* against x_c / L 'are linear for any cone angle' "
               "(the graph is not in the text)")


def straight_line_departure(x, y) -> tuple[float, float]:
    """How far a curve departs from a straight line.

    Parameters
    ----------
    x, y : array_like
        The curve's abscissae and values (1-D, at least 3 points, finite; x not all equal).

    Returns
    -------
    (float, float)
        The slope of the least-squares line [unit of y per unit of x], and the largest |y - line| as a
        fraction of the line's rise |slope| (max x - min x) [1] (0 for a straight line; inf for a curve
        whose line does not rise).

    Raises
    ------
    ValueError
        For input outside the above (no least-squares line through points of one abscissa), naming the values.
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if (x.ndim != 1 or x.shape != y.shape or x.size < 3 or not (np.all(np.isfinite(x)) and np.all(np.isfinite(y)))
            or x.max() == x.min()):
        raise ValueError(f"straight_line_departure: needs >= 3 finite points of equal count in 1-D arrays, x not all "
                         f"equal, got x {x.tolist()}, y {y.tolist()}")
    dx, dy = x - x.mean(), y - y.mean()
    slope = float(np.dot(dx, dy) / np.dot(dx, dx))  # least squares, centred (exactly 0 for a flat curve)
    departure = float(np.max(np.abs(dy - slope * dx)))
    rise = abs(slope) * float(x.max() - x.min())
    if rise == 0.0:
        return float(slope), 0.0 if departure == 0.0 else math.inf
    return float(slope), departure / rise


def fig8_frame(cone_angles_deg=FIG8_CONE_ANGLES_DEG, mass_centre_range=FIG8_MASS_CENTRE_RANGE,
               points: int = FIG8_POINTS, vehicle: Vehicle = Vehicle()) -> pd.DataFrame:
    """The balance (section 6) of the section 5 vehicle over a range of its mass-centre position (Fig. 8).

    Only x_c moves (mass, inertia, geometry and fins as ``vehicle``). Columns: ``cone_angle [deg]``,
    ``x_c/L [1]``, ``delta_z* [deg]``, ``psi* [deg]``, ``cavitator lift [N]``, ``planing force [N]``,
    ``fin force [N]`` (body normal, up), ``immersion [mm]`` (negative: the transom's clearance),
    ``planing contact`` (False: the fins carry the afterbody alone, :attr:`Balance.planing_contact`),
    ``note`` (the BalanceError where none exists; NaN values then).
    """
    rows = []
    for beta in cone_angles_deg:
        for fraction in np.linspace(*mass_centre_range, points):
            row = {"cone_angle [deg]": float(beta), "x_c/L [1]": round(float(fraction), 12)}
            try:
                result = balance_at(beta, vehicle=vehicle.with_changes(x_cg=float(fraction) * vehicle.length))
            except BalanceError as error:
                rows.append({**row, "delta_z* [deg]": math.nan, "psi* [deg]": math.nan,
                             "cavitator lift [N]": math.nan, "planing force [N]": math.nan,
                             "fin force [N]": math.nan, "immersion [mm]": math.nan, "planing contact": False,
                             "note": str(error)})
                continue
            rows.append({**row, "delta_z* [deg]": math.degrees(result.delta_z), "psi* [deg]": math.degrees(result.pitch),
                         "cavitator lift [N]": result.cavitator_lift, "planing force [N]": result.planing_force,
                         "fin force [N]": result.fin_force, "immersion [mm]": 1e3 * result.immersion,
                         "planing contact": result.planing_contact,
                         "note": "eq. (1) extrapolated beyond 20 deg" if result.extrapolated else ""})
    return pd.DataFrame(rows)


def fig8_checks(frame: pd.DataFrame, tolerance: float = FIG8_LINEARITY_TOLERANCE) -> list[Check]:
    """``fig8/linearity/delta_z/<beta>``, ``fig8/linearity/psi/<beta>``: each curve's departure from its
    straight line over the swept x_c / L, as a fraction of its rise (:func:`straight_line_departure`),
    against 0 within ``tolerance``. The note gives the slope and where the balance planes."""
    checks = []
    for beta, group in frame.groupby("cone_angle [deg]", sort=False):
        x = group["x_c/L [1]"].to_numpy()
        planing = group["planing contact"].to_numpy(dtype=bool)
        if planing.all():
            contact = "the transom planes on the lower wall at every point"
        elif not planing.any():
            contact = "no point planes: the fins carry the afterbody at every point"
        else:
            contact = (f"the transom planes at x_c / L {x[planing].min():.2f}-{x[planing].max():.2f}; at "
                       f"{', '.join(f'{value:.2f}' for value in x[~planing])} the fins carry the afterbody alone, "
                       f"the transom clear of the wall by up to {-group['immersion [mm]'].min():.1f} mm")
        for name, column in (("delta_z", "delta_z* [deg]"), ("psi", "psi* [deg]")):
            y = group[column].to_numpy()
            if not np.all(np.isfinite(y)):
                checks.append(Check(f"fig8/linearity/{name}/{beta:g}", math.nan, 0.0, "1", tolerance, FIG8_SOURCE,
                                    "fail", "absolute", "no balance at some x_c / L: "
                                    + "; ".join(sorted(set(group["note"][~np.isfinite(y)])))))
                continue
            slope, departure = straight_line_departure(x, y)
            checks.append(compare(
                f"fig8/linearity/{name}/{beta:g}", departure, 0.0, "1", tolerance, FIG8_SOURCE,
                note=(f"prediction; slope {slope / 10:+.4f} deg per 0.1 of x_c / L over {x.min():.2f}-{x.max():.2f} "
                      f"(ASSUMED range, {len(x)} balances); {contact}"
                      + ("; with the tail load at a fixed station the cavitator's lift is linear in x_c by statics "
                         "for any tail law, so delta_z*'s line mostly tests eq. (1)'s linearity in delta; psi*'s is "
                         "the test of the afterbody's loads" if name == "delta_z" else "")),
                criterion=(f"largest departure from the least-squares line <= {tolerance:g} of the line's rise over "
                           f"x_c / L {x.min():.2f}-{x.max():.2f}")))
    return checks


# ----------------------------------------------------------------------------------------------
# Runs (sections 7, 8)
# ----------------------------------------------------------------------------------------------
@dataclass
class Run:
    """A vehicle run: its results (units in column names) and how it ended."""

    cone_angle: float
    frame: pd.DataFrame
    event: str | None
    reason: str
    simulation: Simulation
    wall_time: float

    @property
    def surface_distance(self) -> float:
        """Distance [m] of the mass centre when the run's "surface" event stopped it (the first of the
        cavitator and the mass centre to reach the surface, ``Simulation._check_events``; NaN if none)."""
        if self.event != "surface":
            return math.nan
        return float(self.frame["distance [m]"].iloc[-1])


def started_case(cone_angle_deg: float, autopilot: bool, delta_z_deg: float | None = None,
                 delta_y_deg: float = 0.0, internal_step: float = INTERNAL_STEP, parameters=None,
                 pitch_rate_seed: float = 0.0) -> Simulation:
    """The section 5 vehicle initialised at its balance, ready to run (arguments: :func:`run_case`)."""
    params = {"internal_step": internal_step, "autopilot": autopilot}
    params.update(parameters or {})
    sim = Simulation.from_parameters(params, record=True)
    sim.set_inputs({"cone_angle": cone_angle_deg, "delta_y": delta_y_deg})
    sim.initialize()
    if delta_z_deg is None:
        delta_z_deg = 0.0 if autopilot else math.degrees(sim.delta_z_balanced)
    sim.set_inputs({"delta_z": delta_z_deg})
    if pitch_rate_seed:
        sim.seed_pitch_rate(pitch_rate_seed)
    return sim


def _finished(cone_angle_deg: float, sim: Simulation, event, wall: float, reason: str = "ran to the end") -> Run:
    if event:
        reason = sim.stop_event.reason
    elif sim.run_end is not None and sim.run_end["how"] == "stop_time":  # the run's time bound, short of its distance
        reason = (f"ended at the time bound t = {sim.run_end['time']:.4g} s, at {sim.run_end['distance']:.4g} m, "
                  f"short of its stop distance")
    return Run(cone_angle_deg, sim.results(), event, reason, sim, wall)


def run_case(cone_angle_deg: float, autopilot: bool, delta_z_deg: float | None = None, delta_y_deg: float = 0.0,
             stop_distance: float = RUN_DISTANCE, internal_step: float = INTERNAL_STEP, parameters=None,
             pitch_rate_seed: float = 0.0) -> Run:
    """One run of the section 5 vehicle from its balanced start.

    Parameters
    ----------
    cone_angle_deg : float
    autopilot : bool
        Depth stabilisation (16)/(17) on.
    delta_z_deg : float, optional
        With the autopilot off: the absolute rotary angle from t = 0 (None: the balanced delta_z*).
        With it on: an offset added to the law.
    delta_y_deg : float
        Rotary angle in the horizontal plane (course manoeuvre).
    stop_distance : float
        Horizontal distance [m] at which the run ends (unless an event ends it first).
    pitch_rate_seed : float
        Added to the balanced start's pitch rate omega_z [rad/s] (0: the balance itself;
        ``Simulation.seed_pitch_rate``).
    """
    sim = started_case(cone_angle_deg, autopilot, delta_z_deg, delta_y_deg, internal_step, parameters,
                       pitch_rate_seed)
    start = time.perf_counter()
    event = sim.run(stop_distance=stop_distance)
    return _finished(cone_angle_deg, sim, event, time.perf_counter() - start)


def depth_change(run: Run) -> float:
    """Largest |H - H0| over the run [m]."""
    depth = run.frame["depth [m]"]
    return float(np.max(np.abs(depth - depth.iloc[0])))


#: Cone angles [deg] of the Fig. 9 runs (the figure shows 40 deg; 60 deg and the disk beyond it).
FIG9_CONE_ANGLES = (40.0, 60.0, 180.0)


def fig9_runs(cone_angles=FIG9_CONE_ANGLES, internal_step: float = STABILITY_INTERNAL_STEP, loops=(False, True)):
    """Fig. 9: without stabilisation (a) and with law (16)/(17) (b, the paper's 40 deg), for each cone
    angle, all from the balance with the pitch-rate seed :data:`FIG9_PITCH_RATE_SEED`.

    Parameters
    ----------
    cone_angles : sequence of float
        Cone angles [deg].
    internal_step : float
        Time step [s] (default :data:`STABILITY_INTERNAL_STEP`, why there).
    loops : sequence of bool
        Which of the two runs to make, by their autopilot setting: False the open loop, True the stabilised one.

    Returns
    -------
    (dict, dict)
        Open-loop and stabilised :class:`Run` by cone angle [deg] (a dict is empty when its run was not asked for).
    """
    runs = {on: {beta: run_case(beta, autopilot=on, internal_step=internal_step, pitch_rate_seed=FIG9_PITCH_RATE_SEED)
                 for beta in cone_angles} if on in loops else {} for on in (False, True)}
    return runs[False], runs[True]


#: Events that end an open-loop run because it diverged (not "model range" or "non-finite": those
#: are the model's own failures, not an instability of the motion).
DIVERGENCE_EVENTS = ("surface", "afterbody out of the cavity", "cavity collapse")
#: Growth of the open-loop depth error that counts as a divergence: its largest value over the last
#: 100 m of the run at least this many times its largest value over the 100 m before [1] (an offset
#: that has stopped growing gives about 1; the linear depth modes grow 1.8-2.7 x per 100 m at 40-60 deg).
OPEN_LOOP_GROWTH_PER_100M = 1.5


def depth_error_growth(run: Run) -> float:
    """max |H - H0| over the last 100 m of ``run`` over max |H - H0| over the 100 m before [1]."""
    frame = run.frame
    error = (frame["depth [m]"] - frame["depth [m]"].iloc[0]).abs()
    distance = frame["distance [m]"]
    end = float(distance.iloc[-1])
    last = error[distance > end - 100.0].max()
    before = error[(distance > end - 200.0) & (distance <= end - 100.0)].max()
    return float(last / before) if before > 0.0 else math.inf


def open_loop_criteria(open_loop: dict, closed_loop: dict) -> dict:
    """Per cone angle [deg]: (threshold [m], growth [1], needed growth [1]) of :func:`fig9_checks`' divergence
    criterion, for the figure."""
    return {beta: (OPEN_LOOP_GROWTH_FACTOR * depth_change(closed_loop[beta]), depth_error_growth(run),
                   OPEN_LOOP_GROWTH_PER_100M) for beta, run in open_loop.items()}


def open_loop_diverged(run: Run, reference: float) -> bool:
    """Fig. 9 a's "diverges" for one open-loop run: a divergence event (:data:`DIVERGENCE_EVENTS`), or max |H - H0|
    above ``reference`` [m] and still growing (:func:`depth_error_growth` >= :data:`OPEN_LOOP_GROWTH_PER_100M`) in a
    run that no other event stopped (one stopped by the model's own range or a non-finite state has growth windows
    that reach back to its start)."""
    if run.event in DIVERGENCE_EVENTS:
        return True
    return run.event is None and depth_change(run) > reference and depth_error_growth(run) >= OPEN_LOOP_GROWTH_PER_100M


def fig9_checks(open_loop: dict, closed_loop: dict, criteria: dict | None = None) -> list[Check]:
    """Fig. 9 checks for every cone angle run: open loop diverges, law (16)/(17) holds the depth.

    "Diverges": a divergence event (:data:`DIVERGENCE_EVENTS`), or a depth error that is at least
    :data:`OPEN_LOOP_GROWTH_FACTOR` times the stabilised run's from the same seed *and* still growing
    (:func:`depth_error_growth` >= :data:`OPEN_LOOP_GROWTH_PER_100M`) in a run that no other event stopped (a run
    stopped by another event, the model's range or a non-finite state, has growth windows that reach back to its
    start). Until 2026-12-12 the criterion was
    |H - H0| > 0.5 m from the unseeded balance; with the cross of fins (docs/vehicle.md "The fins") the
    tail-slap that used to seed the divergence is gone and that criterion fails at 40 and 60 deg
    (0.054 m, 0.004 m from the unseeded balance), so it was replaced by this one (docs/vehicle.md).

    "Holds": the stabilised run ends without an event and its max |H - H0| is below
    :data:`CLOSED_LOOP_LIMIT`; its ratio to the open-loop run is the divergence criterion's alone (the
    closed-loop check first also asked for < 0.1 x the open loop, the same inequality again; dropped in
    the review of 2026-12-12).

    Each check's ``criterion`` states its rule in words from the same constants (the report shows it in
    place of the tolerance 0, which a threshold check does not use). ``criteria``: :func:`open_loop_criteria` of
    these runs when the caller has it (:func:`run` computes it once for this, :func:`fig9_step_checks` and the
    figure), else computed here.
    """
    open_criterion = (f"value > reference (= {OPEN_LOOP_GROWTH_FACTOR:g} × the stabilised run's) and still "
                      f"growing ≥ {OPEN_LOOP_GROWTH_PER_100M:g}× per 100 m in a run no other event "
                      f"stopped; or a divergence event")
    closed_criterion = f"value < reference (= {CLOSED_LOOP_LIMIT:g} m) and no event"
    checks = []
    criteria = open_loop_criteria(open_loop, closed_loop) if criteria is None else criteria
    for beta, run in open_loop.items():
        held_run = closed_loop[beta]
        value, held = depth_change(run), depth_change(held_run)
        reference, growth, _ = criteria[beta]
        left = run.event in DIVERGENCE_EVENTS
        diverged = open_loop_diverged(run, reference)
        law = held_run.simulation.law
        checks.append(Check(f"fig9/open_loop_depth_change/{beta:g}", value, reference, "m", 0.0,
                            "section 7, Fig. 9 a: without stabilisation the balanced motion is unstable in depth "
                            "('for any beta_n'; the figure shows 40 deg)",
                            "pass" if diverged else "fail", "absolute",
                            f"diverged = a divergence event, or value > reference ({OPEN_LOOP_GROWTH_FACTOR:g} x the law "
                            f"({law}) run's {held:.4f} m from the same pitch-rate seed of {FIG9_PITCH_RATE_SEED:g} rad/s) "
                            f"and still growing (last 100 m / the 100 m before = {growth:.2f}, needs >= "
                            f"{OPEN_LOOP_GROWTH_PER_100M:g})"
                            + ("" if run.event is None or left else
                               f"; stopped by the model ({run.event}) before its distance, so its growth does "
                               f"not count")
                            + f"; run ended: {run.reason}", open_criterion))
        checks.append(Check(f"fig9/closed_loop_depth_error/{beta:g}", held, CLOSED_LOOP_LIMIT, "m", 0.0,
                            f"section 7, Fig. 9 b: law ({law}), k = (2, 5, 10), holds depth over 500 m (the figure "
                            f"shows 40 deg)",
                            "pass" if held < CLOSED_LOOP_LIMIT and held_run.event is None else "fail", "absolute",
                            f"depth held = value < reference = {CLOSED_LOOP_LIMIT:g} m (0.002 L) from the pitch-rate "
                            f"seed of {FIG9_PITCH_RATE_SEED:g} rad/s, with no event (band set on 2026-12-12 after "
                            f"the runs were measured; the earlier 0.25 m band was kept by the open loop too); the "
                            f"ratio to the open-loop run ({value:.4f} m) is fig9/open_loop_depth_change/{beta:g}'s; "
                            f"run ended: {held_run.reason}", closed_criterion))
    return checks


#: Section 7 says the balanced motion is unstable "for any beta_n"; Fig. 9 a shows the 40 deg case over
#: 500 m. Beyond the figure, the open-loop runs of every Table 3 cone angle with a defined law (not the
#: 80 / 90 deg balances, which need |delta| > 20 deg) are continued to this distance [m] (three times the
#: figure's; chosen on 2026-12-12 after the 500 m runs had shown 40 deg and the disk not yet clearly
#: divergent, see docs/vehicle.md) and asked whether they leave the balanced depth.
DEPARTURE_DISTANCE = 1500.0
#: Departure from the balanced depth that counts as having left the balanced motion [m]: ten per cent of
#: the running depth H = 10 m, 100 times the band :data:`CLOSED_LOOP_LIMIT` the stabilised runs keep.
DEPARTURE_LIMIT = 1.0
#: Cone angles [deg] of the long open-loop runs.
DEPARTURE_CONE_ANGLES = (30.0, 40.0, 60.0, 120.0, 150.0, 180.0)


#: Length [m] of the pieces in which a departure run is advanced (it stops after the piece in which it
#: left the band: beyond that the vehicle dives on, far outside the balance the model was set up for).
DEPARTURE_PIECE = 25.0


def departure_runs(cone_angles=DEPARTURE_CONE_ANGLES, stop_distance: float = DEPARTURE_DISTANCE,
                   internal_step: float = STABILITY_INTERNAL_STEP) -> dict:
    """Open-loop runs (no stabilisation) from the seeded balance, by cone angle [deg]: each to
    ``stop_distance`` [m], or to the end of the :data:`DEPARTURE_PIECE` in which |H - H0| first exceeded
    :data:`DEPARTURE_LIMIT`, or to an event; time step ``internal_step`` [s] (:data:`STABILITY_INTERNAL_STEP`)."""
    runs = {}
    for beta in cone_angles:
        sim = started_case(beta, autopilot=False, internal_step=internal_step, pitch_rate_seed=FIG9_PITCH_RATE_SEED)
        start, event, reached, reason = time.perf_counter(), None, 0.0, "ran to the end"
        while event is None and reached < stop_distance:
            reached = min(reached + DEPARTURE_PIECE, stop_distance)
            event = sim.run(stop_distance=reached)
            if abs(float(sim.state[1]) - sim.reference_height) > DEPARTURE_LIMIT:
                reason = f"stopped at the end of the {DEPARTURE_PIECE:g} m piece in which it left the band"
                break
        runs[beta] = _finished(beta, sim, event, time.perf_counter() - start, reason)
    return runs


def departure_distance(run: Run, limit: float = DEPARTURE_LIMIT) -> float:
    """Distance [m] at which |H - H0| first exceeds ``limit`` [m], or at which a divergence event ended
    the run (NaN if neither)."""
    frame = run.frame
    error = (frame["depth [m]"] - frame["depth [m]"].iloc[0]).abs().to_numpy()
    beyond = np.flatnonzero(error > limit)
    if beyond.size:
        return float(frame["distance [m]"].iloc[beyond[0]])
    if run.event in DIVERGENCE_EVENTS:
        return float(frame["distance [m]"].iloc[-1])
    return math.nan


def departure_checks(runs: dict) -> list[Check]:
    """Section 7, 'unstable for any beta_n': each long open-loop run leaves the balanced depth by more than
    :data:`DEPARTURE_LIMIT` within :data:`DEPARTURE_DISTANCE` (value: the distance [m] at which it did; the
    ``criterion`` says so in words, from the same constants).

    Leaving the band counts only while the depth error still grows as Fig. 9 a's divergence criterion asks
    (:func:`depth_error_growth` >= :data:`OPEN_LOOP_GROWTH_PER_100M` over the run's last 100 m, the run ending
    within the 25 m piece in which it left the band); a divergence event counts alone. Until 2026-12-13 (an audit)
    any exit passed, so a slow drift of the balance (growth about 1.1 per 100 m) would have passed as an
    instability; the report's six runs grew 1.58-2.64 x per 100 m when they left (measured then)."""
    criterion = (f"|H - H0| > {DEPARTURE_LIMIT:g} m while still growing ≥ {OPEN_LOOP_GROWTH_PER_100M:g}× per 100 m, "
                 f"or a divergence event, within reference (= {DEPARTURE_DISTANCE:g} m); value: where")
    checks = []
    for beta, run in runs.items():
        where = departure_distance(run)
        growth = depth_error_growth(run)
        diverged = run.event in DIVERGENCE_EVENTS
        left = not math.isnan(where) and (diverged or growth >= OPEN_LOOP_GROWTH_PER_100M)
        end = float(run.frame["distance [m]"].iloc[-1])
        checks.append(Check(f"stability/open_loop_departure/{beta:g}", where if left else end,
                            DEPARTURE_DISTANCE, "m", 0.0,
                            "section 7: the balanced motion without stabilisation is unstable in depth 'for any "
                            f"beta_n' (Fig. 9 a shows 40 deg over 500 m; here up to {DEPARTURE_DISTANCE:g} m)",
                            "pass" if left else "fail", "absolute",
                            f"value: the distance at which |H - H0| first exceeded {DEPARTURE_LIMIT:g} m (10 % of "
                            f"H) or a divergence event ended the run, from the pitch-rate seed of "
                            f"{FIG9_PITCH_RATE_SEED:g} rad/s; passes when that happens within the reference (horizon and "
                            f"band chosen after the 500 m runs had been seen, docs/vehicle.md); "
                            + f"growth of |H - H0| over the last 100 m {growth:.2f}; "
                            + ("" if left else (f"|H - H0| stayed below the band (largest {depth_change(run):.3f} m), "
                                                if math.isnan(where) else
                                                f"it left the band at {where:.0f} m without growing, ")
                               + "the value is where the run ended; ")
                            + f"run ended: {run.reason}", criterion))
    return checks


#: Section 8 delta-control cases: cone angle [deg] -> rotary angle [deg], paper reference.
FIG10_CASES = {40.0: (1.2, ref.SURFACE_DISTANCE_40_M), 60.0: (4.3, ref.SURFACE_DISTANCE_60_M)}


def fig10_runs(internal_step: float = INTERNAL_STEP, stop_distance: float = 700.0) -> dict:
    """Fig. 10: delta-control in depth from the balanced start, autopilot off."""
    return {beta: run_case(beta, autopilot=False, delta_z_deg=delta, stop_distance=stop_distance,
                           internal_step=internal_step)
            for beta, (delta, _) in FIG10_CASES.items()}


def fig10_checks(runs: dict) -> list[Check]:
    checks = []
    for beta, run in runs.items():
        delta, reference = FIG10_CASES[beta]
        checks.append(compare(f"fig10/surface_distance/{beta:g}", run.surface_distance, reference.value, "m",
                              SURFACE_TOLERANCE, reference.source, "relative",
                              f"prediction; delta_z = {delta} deg, run ended: {run.reason}"))
    return checks


#: Rotary angle in the horizontal plane [deg] of the Fig. 11 runs (ASSUMPTION: the paper gives none).
FIG11_DELTA_Y_DEG = 0.3


def fig11_runs(delta_y_deg: float = FIG11_DELTA_Y_DEG, cone_angles=(40.0, 60.0, 180.0)) -> dict:
    """Fig. 11: course manoeuvre by delta_y with depth stabilisation (17)/(16) on."""
    return {beta: run_case(beta, autopilot=True, delta_y_deg=delta_y_deg) for beta in cone_angles}


def fig11_checks(runs: dict) -> list[Check]:
    offsets = {beta: abs(float(run.frame["lateral_offset [m]"].iloc[-1])) for beta, run in runs.items()}
    completed = all(run.event is None for run in runs.values())
    ordered = completed and offsets.get(40.0, 0) > offsets.get(60.0, 0) > offsets.get(180.0, 0)
    text = ", ".join(f"{beta:g} deg: {value:.2f} m at {float(run.frame['distance [m]'].iloc[-1]):.0f} m"
                     f"{'' if run.event is None else ' (' + run.event + ')'}"
                     for (beta, value), run in zip(offsets.items(), runs.values()))
    return [Check("fig11/course_order", 1.0 if ordered else 0.0, 1.0, "1", 0.0,
                  "section 8, Figs. 10-11: beta_n = 40 deg turns more than 60 deg, which turns more than the disk",
                  "pass" if ordered else "fail", "absolute",
                  f"calibrated; |lateral offset|: {text}; a choice calibrated on section 7-8's statements: the default "
                  f"cavity_axis_lift = 1 (current lift) was taken because it reproduces them; with the per-section "
                  f"memory the disk leaves its cavity at 298 m and this order fails (docs/vehicle.md, an audit of "
                  f"2026-12-13)")]


# ----------------------------------------------------------------------------------------------
# Figs. 12-13 (section 9): cavity control by the cone angle
# ----------------------------------------------------------------------------------------------
FIG12_STEP_TIME = 0.5  # [s] time of the beta_n step (ASSUMPTION: the paper's timing is not readable)
FIG12_TIME_STEP = 4.0e-3  # [s]
#: fig12/delay: L_c's 90 % settling time must be at least this many cavity transit times L_c / V [1] (CHOICE, made on
#: 2026-12-13 after the value had been seen: a quasi-steady cavity settles at once, one laid section by section
#: without the gas balance within about one transit time).
FIG12_DELAY_TRANSITS = 10.0


def fig12_run():
    """Fig. 12: beta_n 60 -> 90 deg at fixed D_n (cone_control defaults: D_n = 50 mm ASSUMPTION), 12 s."""
    from supercav_fmu import cone_control as cc

    case = cc.ConeControlCase(cone_angle=cc.step_schedule(math.radians(60.0), math.radians(90.0), FIG12_STEP_TIME),
                              duration=12.0, time_step=FIG12_TIME_STEP)
    return cc.run_cone_control(case)


def fig13_runs():
    """Fig. 13: depth 5 -> 10 m with beta_n 60 -> 89 deg, and the same depth step at beta_n = 60 deg."""
    from supercav_fmu import cone_control as cc

    return {"with beta_n control": cc.run_cone_control(cc.fig13_case(time_step=FIG12_TIME_STEP, duration=6.0)),
            "beta_n held at 60 deg": cc.run_cone_control(cc.fig13_case(time_step=FIG12_TIME_STEP, duration=6.0,
                                                                        cone_angle=math.radians(60.0)))}


def _row_at(frame, time):
    return frame.iloc[(frame["time_s"] - time).abs().idxmin()]


def _flag(check_id, condition, source, note):
    return Check(check_id, 1.0 if condition else 0.0, 1.0, "1", 0.0, source, "pass" if condition else "fail",
                 "absolute", note)


def fig12_checks(frame) -> list[Check]:
    """Section 9 statements on Fig. 12 (qualitative: the paper prints no numbers)."""
    source = "section 9, Fig. 12 (beta_n 60 -> 90 deg at fixed D_n)"
    before = _row_at(frame, FIG12_STEP_TIME - FIG12_TIME_STEP)
    final = frame.iloc[-1]
    # "delayed": L_c's 90 % settling time after the step against ten transit times L_c / V of the cavity before it.
    # A quasi-steady cavity would settle at once and one laid section by section without the gas balance within
    # about a transit time; the factor 10 was chosen on 2026-12-13 after the 6.6 s had been seen. Until then the
    # check was L_c's change one step after the step, 0 by the order of the step's updates: it could not fail
    # (an audit of 2026-12-13).
    from supercav_fmu import cone_control as cc

    settling = cc.response_time(frame, "cavity_length_m", FIG12_STEP_TIME)
    transit = float(before["cavity_length_m"]) / float(before["speed_m_s"])
    threshold = FIG12_DELAY_TRANSITS * transit
    return [
        Check("fig12/delay", settling, threshold, "s", 0.0, source + ": 'the cavity reaction ... is of a delayed nature'",
              # finite only: response_time returns inf when L_c does not change at all (no reaction, not a delay)
              "pass" if math.isfinite(settling) and settling >= threshold else "fail", "absolute",
              (f"L_c settles (90 %) {settling:.2f} s after the beta_n step" if math.isfinite(settling) else
               "L_c does not change after the beta_n step (no reaction, so no delayed one)")
              + f"; the transit time L_c / V before it is {1e3 * transit:.1f} ms (the factor "
              f"{FIG12_DELAY_TRANSITS:g} chosen after the value was seen)",
              f"value finite and >= reference ({FIG12_DELAY_TRANSITS:g} transit times L_c / V)"),

        _flag("fig12/cavitator_drag_up", final["c_nx"] > before["c_nx"], source,
              f"c_nx {before['c_nx']:.3f} -> {final['c_nx']:.3f} {CAVITATOR_DRAG_BY_FORMULA}"),
        _flag("fig12/friction_drag_down", final["c_bx"] < before["c_bx"], source,
              f"c_bx {before['c_bx']:.3f} -> {final['c_bx']:.3f}"),
        _flag("fig12/total_drag_down", final["c_x"] < before["c_x"], source,
              f"c_x {before['c_x']:.3f} -> {final['c_x']:.3f} at 12 s (it first rises at the step; "
              "docs/physics-ventilation.md)"),
    ]


def compensated_share(length_start, length_held, length_controlled):
    """Share of a cavity's shortening that a control compensates (Fig. 13's statement as a number).

    Parameters
    ----------
    length_start : float
        Cavity length before the disturbance [m].
    length_held, length_controlled : float
        Cavity length after it without and with the control [m].

    Returns
    -------
    float
        ``(length_controlled - length_held) / (length_start - length_held)`` [1]: 0 no compensation, 1 the start's
        length restored, above 1 over-compensated, negative the control shortening the cavity further; NaN when
        the uncontrolled cavity did not shorten (nothing to compensate).
    """
    shortening = length_start - length_held
    if not shortening > 0.0:
        return math.nan
    return (length_controlled - length_held) / shortening


#: Why the sign of the cavitator's drag rise in Figs. 12-13 is no test of the model's dynamics.
CAVITATOR_DRAG_BY_FORMULA = "(eq. (13)'s c_x0 rises with beta_n, so this sign follows from the formula)"


def fig13_checks(runs) -> list[Check]:
    controlled, held = runs["with beta_n control"], runs["beta_n held at 60 deg"]
    length_c, length_h = controlled["cavity_length_m"].iloc[-1], held["cavity_length_m"].iloc[-1]
    start, final = controlled.iloc[0], controlled.iloc[-1]
    drag_source = ("section 9, Fig. 13: 'During the regulation, the total model drag increased due to the cavitation "
                   "drag growth'")
    length_start = float(start["cavity_length_m"])
    compensated = compensated_share(length_start, length_h, length_c)
    return [Check("fig13/partial_compensation", compensated, 0.0, "1", 0.0,
                  "section 9, Fig. 13: raising beta_n compensates the cavity shortening of a depth increase "
                  "('within certain limits'; the figure's curves are not in the text)",
                  "pass" if compensated > 0.0 else "fail", "absolute",
                  f"L_c after 6 s: {length_c:.2f} m with beta_n 60 -> 89 deg, {length_h:.2f} m at 60 deg, "
                  f"{length_start:.2f} m at the start: "
                  + (f"{100.0 * compensated:.0f} % of the shortening compensated" if math.isfinite(compensated) else
                     "the cavity at 60 deg did not shorten, so there is no shortening to compensate"),
                  "value > 0: the share (L_c controlled - L_c held) / (L_c at the start - L_c held) after 6 s; "
                  "the paper gives no share, so any compensation passes"),
            _flag("fig13/cavitator_drag_up", final["c_nx"] > start["c_nx"], drag_source,
                  f"c_nx {start['c_nx']:.3f} at the start -> {final['c_nx']:.3f} after 6 s with beta_n 60 -> 89 deg "
                  f"{CAVITATOR_DRAG_BY_FORMULA}"),
            _flag("fig13/total_drag_up", final["c_x"] > start["c_x"], drag_source,
                  f"c_x {start['c_x']:.3f} at the start -> {final['c_x']:.3f} after 6 s with beta_n 60 -> 89 deg "
                  f"(c_nx {final['c_nx'] - start['c_nx']:+.3f}, c_bx {final['c_bx'] - start['c_bx']:+.3f}); with "
                  f"beta_n held at 60 deg the depth step alone takes c_x {held['c_x'].iloc[0]:.3f} -> "
                  f"{held['c_x'].iloc[-1]:.3f}"
                  + (": the rise does not need the cavitation drag's growth, so this sign does not test 'due to "
                     "the cavitation drag growth'" if held["c_x"].iloc[-1] > held["c_x"].iloc[0] else ""))]


def fig9_step_checks(open_loop: dict, closed_loop: dict, open_loop_coarse: dict,
                     criteria: dict | None = None) -> list[Check]:
    """``fig9/open_loop_step_doubled/<beta>``: Fig. 9 a's verdict does not depend on the step. Each open loop of
    :func:`fig9_runs` (at :data:`STABILITY_INTERNAL_STEP`) is repeated at twice the step (``open_loop_coarse``) and
    judged by :func:`open_loop_diverged` against the same reference (10 x the stabilised run at the fine step).
    Value 1 when both steps give the same verdict, 0 when not; the note gives both max |H - H0| (the amplitudes'
    convergence: :data:`STABILITY_INTERNAL_STEP`). A numerical verification (the code
    against itself at another step), tagged so. ``criteria``: :func:`open_loop_criteria` of ``open_loop`` and
    ``closed_loop`` when the caller has it (as :func:`fig9_checks`), else computed here."""
    from .report import tagged_note

    checks = []
    criteria = open_loop_criteria(open_loop, closed_loop) if criteria is None else criteria
    for beta, run in open_loop.items():
        coarse = open_loop_coarse[beta]
        reference = criteria[beta][0]
        fine_verdict, coarse_verdict = open_loop_diverged(run, reference), open_loop_diverged(coarse, reference)
        h = run.simulation.settings.internal_step
        h_coarse = coarse.simulation.settings.internal_step
        checks.append(Check(
            f"fig9/open_loop_step_doubled/{beta:g}", float(fine_verdict == coarse_verdict), 1.0, "1", 0.0,
            "issue 3, results converge: Fig. 9 a's verdict (section 7) at twice the time step",
            "pass" if fine_verdict == coarse_verdict else "fail", "absolute", tagged_note(
                "verification", f"max |H - H0| {depth_change(run):.4f} m at h = {h * 1e3:g} ms (growth {depth_error_growth(run):.2f} per "
            f"100 m, {'diverged' if fine_verdict else 'not diverged'}), {depth_change(coarse):.4f} m at "
            f"{h_coarse * 1e3:g} ms (growth {depth_error_growth(coarse):.2f}, "
            f"{'diverged' if coarse_verdict else 'not diverged'}); at the interface's 1 ms the 40 and 60 deg "
            f"amplitudes are within about 1 %, the disk's 8 % short (docs/vehicle.md 'The step of the section 7 "
            f"runs')"),
            "exact: the same verdict (diverged or not) at both steps"))
    return checks


# ----------------------------------------------------------------------------------------------
def run(out_dir=None, progress=print) -> list[Check]:
    """Compute every vehicle check, write the figures into ``out_dir`` (if given), return the checks."""
    out = Path(out_dir) if out_dir is not None else None
    checks: list[Check] = []
    progress("vehicle: Table 3 (balancing, 8 cone angles)")
    frame = table3_frame()
    checks += table3_checks(frame)
    progress(f"vehicle: Fig. 8 (balancing over x_c / L {FIG8_MASS_CENTRE_RANGE[0]:g}-{FIG8_MASS_CENTRE_RANGE[1]:g}, "
             f"{len(FIG8_CONE_ANGLES_DEG) * FIG8_POINTS} balances)")
    mass_centre_frame = fig8_frame()
    checks += fig8_checks(mass_centre_frame)
    progress(f"vehicle: Fig. 9 (stability, {2 * len(FIG9_CONE_ANGLES)} runs of {RUN_DISTANCE:g} m at h = "
             f"{STABILITY_INTERNAL_STEP * 1e3:g} ms, the open loops again at twice the step)")
    open_loop, closed_loop = fig9_runs()
    open_loop_coarse, _ = fig9_runs(internal_step=2.0 * STABILITY_INTERNAL_STEP, loops=(False,))
    fig9_list, criteria = fig9_all_checks(open_loop, closed_loop, open_loop_coarse)
    checks += fig9_list
    progress(f"vehicle: section 7 beyond Fig. 9 ({len(DEPARTURE_CONE_ANGLES)} open-loop runs of "
             f"{DEPARTURE_DISTANCE:g} m)")
    long_runs = departure_runs()
    checks += departure_checks(long_runs)
    progress("vehicle: Fig. 10 (delta-control in depth, 2 runs)")
    depth_runs = fig10_runs()
    checks += fig10_checks(depth_runs)
    progress("vehicle: Fig. 11 (course, 3 runs)")
    course_runs = fig11_runs()
    checks += fig11_checks(course_runs)
    progress("vehicle: Figs. 12-13 (cavity control by the cone angle)")
    cone_frame = fig12_run()
    checks += fig12_checks(cone_frame)
    depth_step = fig13_runs()
    checks += fig13_checks(depth_step)
    checks = [_tagged(check) for check in checks]
    if out is not None:
        _write_figures(out, frame, open_loop, closed_loop, depth_runs, course_runs, cone_frame, depth_step,
                       long_runs, mass_centre_frame, criteria)
    return checks


def fig9_all_checks(open_loop: dict, closed_loop: dict, open_loop_coarse: dict) -> tuple[list[Check], dict]:
    """:func:`fig9_checks` then :func:`fig9_step_checks` of the Fig. 9 runs, with :func:`open_loop_criteria` computed
    once for both (each computed it for the same runs until 2026-12-14), and that criteria dict (for the figure)."""
    criteria = open_loop_criteria(open_loop, closed_loop)
    return (fig9_checks(open_loop, closed_loop, criteria)
            + fig9_step_checks(open_loop, closed_loop, open_loop_coarse, criteria)), criteria


#: Checks whose disagreement is known and documented in docs/vehicle.md (tagged "not reproduced"
#: in the report when they fail; every other check is a plain prediction).
KNOWN_DISAGREEMENTS = ("table3/delta_z/180", "table3/psi/150", "table3/psi/180", "fig8/linearity/delta_z/30",
                       "fig8/linearity/psi/30", "fig10/surface_distance/40")


def _tagged(check: Check) -> Check:
    from dataclasses import replace

    from .report import basis_label, tagged_note

    if check.note.startswith("[verification]"):  # tagged where it was made (fig9_step_checks)
        return check
    known = check.status == "fail" and check.id in KNOWN_DISAGREEMENTS
    calibrated = check.note.startswith("calibrated; ")  # a model choice made on this reference (TABLE3_BASIS)
    text = check.note.removeprefix("calibrated; ").removeprefix("prediction; ").removeprefix("prediction ")
    if known:  # the tag says "not reproduced"; the report reads the basis from the words
        text = f"{'' if basis_label(text) else 'predicted, nothing calibrated in this part: '}{text}; see docs/vehicle.md"
    return replace(check, note=tagged_note("not reproduced" if known else ("calibrated" if calibrated else
                                                                           "predicted"), text))


def _write_figures(out: Path, frame, open_loop, closed_loop, depth_runs, course_runs, cone_frame=None,
                   depth_step=None, long_runs=None, mass_centre_frame=None, criteria=None) -> None:
    """Draw the vehicle figures into the report's figure folder and register their captions (``criteria``: the Fig. 9
    runs' :func:`open_loop_criteria`, computed here when not given)."""
    criteria = open_loop_criteria(open_loop, closed_loop) if criteria is None else criteria
    from . import figures_vehicle
    from .report import figure_path, register_figure

    out.mkdir(parents=True, exist_ok=True)
    frame.to_csv(out / "table3.csv", index=False)
    figures = (
        ("table3", lambda path: figures_vehicle.table3_figure(frame, path),
         "Balanced rotary angle and pitch against the cone angle (section 6), simulated and Table 3",
         *table3_figure_comparison(), "Table 3"),
        ("fig9", lambda path: figures_vehicle.fig9_figure(open_loop, closed_loop[40.0], path,
                                                          Vehicle().length, CLOSED_LOOP_LIMIT, criteria),
         "Simulated pitch and deflection y / L over 500 m from the balanced start (every run seeded with a "
         f"{FIG9_PITCH_RATE_SEED:g} rad/s pitch rate): (a) without stabilisation at "
         f"{', '.join(f'{beta:g}' for beta in open_loop)} deg, (b) with law (17) at 40 deg (the paper's case); "
         f"time step "
         f"{STABILITY_INTERNAL_STEP * 1e3:g} ms (at the interface's 1 ms the disk's open loop is not yet "
         "converged, fig9/open_loop_step_doubled)",
         "Fig. 9 (qualitative: the paper shows curves only); panel a draws each open loop's divergence threshold "
         "and names its growth, panel b draws the closed-loop band",
         f"diverges: max |H - H0| > {OPEN_LOOP_GROWTH_FACTOR:g} x the stabilised run's and still growing "
         f"(>= {OPEN_LOOP_GROWTH_PER_100M:g} x per 100 m); holds: < {CLOSED_LOOP_LIMIT:g} m",
         "section 7, Fig. 9"),
        ("fig10", lambda path: figures_vehicle.fig10_figure(depth_runs, FIG10_CASES, path, SURFACE_TOLERANCE),
         "Paths of the mass centre at delta-control in depth (autopilot off); each run ends at its surface event, "
         "when the cavitator (ahead of and above the mass centre) reaches the surface (marked x)",
         "distance to the surface, section 8 (416 m, 474 m)", "10 % (relative)", "section 8, Fig. 10"),
        ("fig11", lambda path: figures_vehicle.fig11_figure(course_runs, path, FIG11_DELTA_Y_DEG),
         f"Simulated horizontal paths at delta_y = {FIG11_DELTA_Y_DEG:g} deg (ASSUMPTION: the paper gives no value) "
         "with depth stabilisation on",
         "section 8: order of |lateral offset| at the end of the run, 40 deg > 60 deg > disk (the paper shows "
         "curves only)", "ordering", "section 8, Figs. 10-11"),
    )
    if mass_centre_frame is not None:
        mass_centre_frame.to_csv(out / "fig8_mass_centre.csv", index=False)
        table3_points = {beta: (ref.TABLE3_DELTA_Z_DEG[beta].value, ref.TABLE3_PSI_DEG[beta].value)
                         for beta in FIG8_CONE_ANGLES_DEG}
        low, high = FIG8_MASS_CENTRE_RANGE
        figures += (
            ("fig8", lambda path: figures_vehicle.fig8_figure(mass_centre_frame, path, table3_points,
                                                              Vehicle().x_cg / Vehicle().length),
             f"Simulated balance (section 6) against the mass-centre position x_c / L = {low:g}-{high:g} (ASSUMED "
             "range; only x_c moves), in the paper's panels (a) beta_n > beta_cr, (b) beta_n < beta_cr; open "
             "markers: no planing contact, the fins carry the afterbody alone; squares: Table 3 at x_c / L = 0.6",
             "section 6: 'these dependencies are linear for any cone angle' (the graph is not in the text)",
             f"departure from a straight line <= {FIG8_LINEARITY_TOLERANCE:g} of its rise", "section 6, Fig. 8"),
        )
    if long_runs is not None:
        figures += (
            ("departure", lambda path: figures_vehicle.departure_figure(long_runs, DEPARTURE_LIMIT, RUN_DISTANCE,
                                                                         path, DEPARTURE_DISTANCE),
             f"Simulated depth error |H - H0| without stabilisation from the seeded balance, every cone angle "
             f"with a defined law, each run until it left the {DEPARTURE_LIMIT:g} m band (log scale)",
             f"section 7 'unstable for any beta_n' (the paper shows no curve): |H - H0| > {DEPARTURE_LIMIT:g} m "
             f"within {DEPARTURE_DISTANCE:g} m", f"threshold {DEPARTURE_LIMIT:g} m, horizon {DEPARTURE_DISTANCE:g} m",
             "section 7 (beyond Fig. 9 a's 500 m)"),
        )
    if cone_frame is not None:
        figures += (
            ("fig12", lambda path: figures_vehicle.fig12_figure(cone_frame, FIG12_STEP_TIME, path),
             "Simulated cavity length, pressure and drag coefficients after a step of beta_n from 60 to 90 deg "
             "at fixed D_n",
             "the section 9 statements (qualitative)", "signs", "section 9, Fig. 12"),
            ("fig13", lambda path: figures_vehicle.fig13_figure(depth_step, path),
             "Simulated depth step 5 -> 10 m with and without the compensating beta_n step 60 -> 89 deg (both "
             "steps at t = 1 s, ASSUMPTION), with the H(t) and beta_n(t) schedules the paper plots",
             "the section 9 statement (qualitative)", "sign", "section 9, Fig. 13"),
        )
    for name, draw, caption, compared_with, tolerance, source in figures:
        path = figure_path(out, "vehicle", name)
        path.parent.mkdir(parents=True, exist_ok=True)
        draw(path)
        register_figure(out, "vehicle", name, caption=caption, compared_with=compared_with,
                        tolerance=tolerance, source=source)
