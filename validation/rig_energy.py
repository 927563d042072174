"""The energy of the rig's pitch motion, by load group (docs/rig-runs.md section 15).

The pitch-free rig (:mod:`validation.rig`) turns about its towed pivot: ``d omega / dt = M_P / I_P``
(``VehicleDynamics.pivot_derivative``), with ``M_P`` the moment of all loads about the pivot (z, body
axes) and ``I_P`` the pitch inertia about it. This module splits ``M_P`` into the load groups of
:data:`GROUPS` and integrates the work of each on the pitch motion, for one run made exactly as
:func:`validation.rig.run_in_process` makes it.

Design
------
* **The run is the model's.** :func:`energy_run` drives ``Simulation.step`` itself (the same RK4 steps,
  the same compiled loads); :func:`recorded_stage_loads` only *observes* the four RK4 stages of each step
  by wrapping the bound method ``dynamics.loads`` of that one simulation object, returning its result
  unchanged. No module kernel is replaced, so the run's pitch is bit-identical to ``run_in_process``'s
  (tested).
* **The breakdown is the model's own**, :func:`load_groups`: ``dynamics.loads_kernel`` returns, beside its
  totals, the parts it sums them from (``dynamics.load_groups_from_values``), so each group's force and
  moment come from the same evaluation the model integrates; tested to add up to the kernel's total force
  and moment to round-off at states of real runs (contacts on both walls, each planing law).
* **Exact discrete work.** RK4 gives ``omega_1 - omega_0 = h sum_s b_s M_P,s / I_P`` (``b`` =
  1/6, 1/3, 1/3, 1/6, the moments at the four stages), so ``Delta (I_P omega^2 / 2) = h omega_avg
  sum_s b_s M_P,s`` with ``omega_avg = (omega_0 + omega_1) / 2``. The work of group ``g`` over a step is
  taken as ``W_g = h omega_avg sum_s b_s M_g,s``; the works then add up to the change of kinetic energy
  to round-off (:attr:`EnergyRun.closure_residual`). The first-stage moments alone do not (off by up to
  40 %: the planing contact switches on and off between the stages). One group's work is a second-order
  quadrature of its integral of ``M_g omega dt`` (gravity's on a tail-heavy rig matches ``-m g Delta y``
  of the mass centre to 2e-5 at h = 1 ms, 6e-6 at 0.5 ms); only the sum is exact.

Groups (moments about the pivot, z, + nose up):

``cavitator``
    The cavitator force at its local inflow (eqs. 1-3, 11-13), at the cavitator base.
``planing``
    The transom's planing force (normal + pressure drag) at the contact point.
``fins``
    The cavity-piercing fins (force and moment of ``fins._fin_loads_kernel``).
``gravity``
    The weight at the mass centre.
``other``
    Skin friction and buoyancy of the body behind the cavity closure (partial cavitation), the thrust
    along the axis (speed mode 0) and the roll stabilisation; on the rig the last two have no pitch
    moment about a pivot on the body axis (round-off).

Example::

    python -m validation.rig_energy --start-pitch 2 --speed 10 --rotary-angle 0 --pressure-mode 1 --duration 3
"""

from __future__ import annotations

import argparse
import contextlib
import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from supercav_fmu import dynamics as dyn
from supercav_fmu.checks import ParameterError, check_range
from supercav_fmu.frames import euler_angles_kernel

from . import rig

#: The load groups of the breakdown (module docstring; ``dynamics.LOAD_GROUPS``).
GROUPS = dyn.LOAD_GROUPS
#: The weights of the classical RK4 stages (``rigid_body.rk4_step``).
RK4_WEIGHTS = (1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0)
#: Wall codes of ``Loads.wall_contact`` that count as a wall contact episode (1 lower, 2 upper).
WALL_NAMES = {1: "lower", 2: "upper"}


# ----------------------------------------------------------------------------------------------
# The breakdown of the loads at one state
# ----------------------------------------------------------------------------------------------
def load_groups(dynamics, state, controls, cavity, cavity_pressure, cavity_shift=None, stage_time=None) -> dict:
    """The loads of ``dynamics.loads`` at one state, kept apart by group.

    :meth:`supercav_fmu.dynamics.VehicleDynamics.load_groups`: the parts the model's ``loads_kernel`` sums its
    totals from, in one evaluation (tested to add up to the totals to round-off).

    Parameters
    ----------
    dynamics : supercav_fmu.dynamics.VehicleDynamics
    state : ndarray (13,)
        Rigid-body state.
    controls : supercav_fmu.dynamics.Controls
    cavity : supercav_fmu.cavity_unsteady.UnsteadyCavity
        The cavity snapshot.
    cavity_pressure : float
        p_c [Pa].
    cavity_shift : array_like (3,), optional
        How far the snapshot has moved with the cavitator [m] (``VehicleDynamics.loads``).
    stage_time : float, optional
        The RK4 stage's time after the snapshot [s] (``VehicleDynamics.loads``).

    Returns
    -------
    dict
        ``group -> (force_body (3,), moment_body (3,))`` for each of :data:`GROUPS` (force [N] in body
        axes, moment [N m] about the mass centre in body axes), and ``"contact"`` (wall code, 0 none),
        ``"planing_force"`` (normal force [N]) and ``"immersion"`` (transom immersion [m]).
    """
    loads, groups = dynamics.load_groups(state, controls, cavity, cavity_pressure, cavity_shift, stage_time)
    out = dict(groups)
    out.update(contact=loads.wall_contact, planing_force=loads.planing_force, immersion=loads.immersion)
    return out


def pivot_moment(force_body, moment_body, pivot_body) -> float:
    """Pitch moment about the pivot, ``(M_G + d x F)_z`` with ``d = -pivot_body`` [N m].

    Parameters
    ----------
    force_body, moment_body : array_like (3,)
        Force [N] and moment about the mass centre [N m], body axes.
    pivot_body : array_like (3,)
        Pivot relative to the mass centre, body axes [m] (``Simulation.pivot_body``).
    """
    d = -np.asarray(pivot_body, dtype=float)
    return float(moment_body[2] + d[0] * force_body[1] - d[1] * force_body[0])


def total_pivot_moment(loads, state, pivot_body) -> float:
    """The pitch moment about the pivot of the model's :class:`~supercav_fmu.dynamics.Loads`, as
    ``VehicleDynamics.pivot_derivative`` forms it [N m]."""
    from supercav_fmu.frames import rotation_matrix

    force_body = rotation_matrix(np.asarray(state, dtype=float)[6:10]).T @ loads.force_earth
    return pivot_moment(force_body, loads.moment_body, pivot_body)


# ----------------------------------------------------------------------------------------------
# The run
# ----------------------------------------------------------------------------------------------
@contextlib.contextmanager
def recorded_stage_loads(simulation, observe=None):
    """Record every call of ``simulation.dynamics.loads`` (the rig's RK4 stages) without changing it.

    Why a wrapper: ``Simulation._rig_rk4_step`` evaluates the loads of the four RK4 stages in a closure
    and keeps only the first; the stage states are needed for the exact work (module docstring). The
    wrapper is set on this one ``VehicleDynamics`` *instance* (an instance attribute shadowing the
    method), calls the original bound method with the same arguments and returns its result unchanged,
    so the run is the model's own to the bit; it is removed on exit. No module-level kernel is touched.

    Parameters
    ----------
    simulation : supercav_fmu.simulation.Simulation
    observe : callable, optional
        ``observe(state, controls, cavity, cavity_pressure, cavity_shift, stage_time)`` called at each call, *before*
        the step ends: the cavity snapshot is advanced in place after the RK4 stages, so anything that
        reads it (:func:`load_groups`) must run here. Its result is recorded.

    Yields
    ------
    list
        Filled with ``(state, controls, cavity, cavity_pressure, cavity_shift, loads, observed)`` per call
        (``observed`` None without ``observe``; the cavity is the live object, read it only in ``observe``).
    """
    dynamics = simulation.dynamics
    original = dynamics.loads
    calls = []

    def recording(state, controls, cavity, cavity_pressure, cavity_shift=None, stage_time=None):
        loads = original(state, controls, cavity, cavity_pressure, cavity_shift=cavity_shift, stage_time=stage_time)
        observed = (None if observe is None else
                    observe(state, controls, cavity, cavity_pressure, cavity_shift, stage_time))
        calls.append((np.array(state, dtype=float), controls, cavity, cavity_pressure,
                      None if cavity_shift is None else np.array(cavity_shift, dtype=float), loads, observed))
        return loads

    dynamics.loads = recording
    try:
        yield calls
    finally:
        del dynamics.loads   # the class's method again


@dataclass
class EnergyRun:
    """The energy of one rig run by load group (:func:`energy_run`).

    Attributes
    ----------
    steps : pandas.DataFrame
        One row per completed internal step ``t -> t + h``: ``t_s`` (start), ``pitch_deg`` and ``omega``
        [rad/s] at the start, ``omega_end`` [rad/s], ``omega_avg`` [rad/s], ``contact`` (first-stage wall
        code), ``stage_contacts`` (the four stages' codes, e.g. ``"1100"``), ``planing_force_N`` and
        ``immersion_m`` (first stage), ``M_<group>`` (first-stage pitch moment about the pivot [N m]),
        ``Meff_<group>`` (RK4-weighted moment of the step [N m]), ``W_<group>`` (work on the pitch motion
        in the step [J]), ``M_total`` / ``Meff_total`` / ``W_total`` of the model's own loads, ``dKE``
        (change of ``I_P omega^2 / 2`` in the step [J]).
    frame : pandas.DataFrame
        The run frame of :func:`validation.rig.run_in_process` (communication points).
    inertia_pivot : float
        I_P [kg m^2].
    internal_step : float
        h [s].
    stop_reason : str
        Empty, or why the model stopped the run.
    """

    steps: pd.DataFrame
    frame: pd.DataFrame
    inertia_pivot: float
    internal_step: float
    stop_reason: str = ""
    works: dict = field(init=False)

    def __post_init__(self):
        self.works = {g: float(self.steps["W_" + g].sum()) if len(self.steps) else 0.0 for g in GROUPS}

    @property
    def kinetic_energy_change(self) -> float:
        """``I_P (omega_end^2 - omega_0^2) / 2`` over the run [J]."""
        if not len(self.steps):
            return 0.0
        w0, w1 = float(self.steps["omega"].iloc[0]), float(self.steps["omega_end"].iloc[-1])
        return 0.5 * self.inertia_pivot * (w1 * w1 - w0 * w0)

    @property
    def closure_residual(self) -> float:
        """Sum of the groups' works minus the change of kinetic energy over the run [J] (round-off)."""
        return sum(self.works.values()) - self.kinetic_energy_change


def energy_run(parameters, inputs, duration: float = rig.RUN_DURATION,
               communication_step: float = rig.COMMUNICATION_STEP) -> EnergyRun:
    """One rig run as :func:`validation.rig.run_in_process` makes it, with the work of each load group.

    Parameters
    ----------
    parameters, inputs : mapping
        As :func:`validation.rig.run_in_process` takes them (``rig.rig_parameters``, ``rig.rig_inputs``);
        ``rig_mode`` must be on.
    duration : float
        Simulated time [s].
    communication_step : float
        Spacing of the run frame's rows [s] (the internal steps are the model's).

    Returns
    -------
    EnergyRun
    """
    from supercav_fmu.simulation import Simulation, SimulationStop

    where = "rig_energy.energy_run"
    rig.check_run_arguments(duration, communication_step, where)
    simulation = Simulation.from_parameters(dict(parameters))
    if not simulation.settings.rig_mode:
        raise ParameterError(f"{where}: rig_mode = False; the energy of the pitch about a pivot needs the rig")
    simulation.set_inputs(dict(inputs))
    simulation.initialize()
    h = simulation.settings.internal_step
    pivot_body = np.array(simulation.pivot_body, dtype=float)
    inertia_pivot = simulation.dynamics.pivot_inertia(pivot_body)
    rows, times, frame_rows, stop_reason = [], [], [], ""
    def groups(state, controls, cavity, cavity_pressure, cavity_shift, stage_time):
        parts = load_groups(simulation.dynamics, state, controls, cavity, cavity_pressure, cavity_shift, stage_time)
        return {g: pivot_moment(*parts[g], pivot_body) for g in GROUPS}

    with recorded_stage_loads(simulation, groups) as calls:
        try:
            values = simulation.outputs()
            times.append(0.0)
            frame_rows.append([values[name] for name in rig.FMU_OUTPUTS])
            for k in range(1, int(round(duration / communication_step)) + 1):
                n_end = int(math.floor((k * communication_step - simulation.t0) / h + 0.5))  # as advance_to
                while simulation.step_index < n_end:
                    calls.clear()
                    state_0, t_0, index_0 = simulation.state.copy(), simulation.time, simulation.step_index
                    try:
                        simulation.step()
                    finally:
                        if simulation.step_index > index_0:   # the step completed (an event may stop after it)
                            rows.append(_step_row(simulation, calls, state_0, t_0, h, pivot_body, inertia_pivot))
                values = simulation.outputs()
                times.append(k * communication_step)
                frame_rows.append([values[name] for name in rig.FMU_OUTPUTS])
        except SimulationStop as stop:
            stop_reason = f"SimulationStop: {stop.reason}"
    frame = rig.run_frame(times, frame_rows, stop_reason, "in-process")
    return EnergyRun(pd.DataFrame(rows), frame, inertia_pivot, h, stop_reason)


def _step_row(simulation, stages, state_0, t_0, h, pivot_body, inertia_pivot) -> dict:
    """The row of :attr:`EnergyRun.steps` of one completed step from its four recorded stages (the
    calls of :func:`recorded_stage_loads` with the groups' pivot moments observed)."""
    if len(stages) != 4:
        raise RuntimeError(f"rig_energy: {len(stages)} load evaluations in one RK4 step, expected 4")
    omega_0, omega_1 = float(state_0[12]), float(simulation.state[12])
    omega_avg = 0.5 * (omega_0 + omega_1)
    q = state_0[6:10]
    row = {"t_s": t_0, "pitch_deg": math.degrees(euler_angles_kernel(*q, float(q @ q))[1]),
           "omega": omega_0, "omega_end": omega_1, "omega_avg": omega_avg}
    moments = {g: [] for g in GROUPS + ("total",)}
    codes = []
    for s, (y, _, _, _, _, loads, group_moments) in enumerate(stages):
        for g in GROUPS:
            moments[g].append(group_moments[g])
        moments["total"].append(total_pivot_moment(loads, y, pivot_body))
        codes.append(str(loads.wall_contact))
        if s == 0:
            row.update(contact=loads.wall_contact, planing_force_N=loads.planing_force, immersion_m=loads.immersion)
    row["stage_contacts"] = "".join(codes)
    for g, values in moments.items():
        row["M_" + g] = values[0]
        effective = sum(b * m for b, m in zip(RK4_WEIGHTS, values))
        row["Meff_" + g] = effective
        row["W_" + g] = h * omega_avg * effective
    row["dKE"] = 0.5 * inertia_pivot * (omega_1 * omega_1 - omega_0 * omega_0)
    return row


# ----------------------------------------------------------------------------------------------
# Tables
# ----------------------------------------------------------------------------------------------
def contact_episodes(run: EnergyRun) -> pd.DataFrame:
    """Wall contact episodes and their restitution.

    An episode is a run of consecutive internal steps whose first-stage contact is the same wall
    (lower 1 / upper 2; a step of another code ends it: the flicker of docs/rig-runs.md section 11 splits
    an episode).

    Returns
    -------
    pandas.DataFrame
        One row per episode: ``wall``, ``t_in_s`` / ``t_out_s`` (start of the first step, end of the last),
        ``duration_ms``, ``omega_in`` / ``omega_out`` [rad/s] (pitch rate at entry and exit),
        ``restitution`` (``|omega_out / omega_in|``), ``reversed`` (the pitch rate changed sign),
        ``W_planing_J`` (work of the planing over the episode), ``W_total_J``, ``max_immersion_mm``.
    """
    steps, h = run.steps, run.internal_step
    columns = ["wall", "t_in_s", "t_out_s", "duration_ms", "omega_in", "omega_out", "restitution", "reversed",
               "W_planing_J", "W_total_J", "max_immersion_mm"]
    if not len(steps):
        return pd.DataFrame(columns=columns)
    code = steps["contact"].to_numpy()
    rows, i, n = [], 0, len(code)
    while i < n:
        if code[i] not in WALL_NAMES:
            i += 1
            continue
        j = i
        while j + 1 < n and code[j + 1] == code[i]:
            j += 1
        seg = steps.iloc[i:j + 1]
        w_in, w_out = float(seg["omega"].iloc[0]), float(seg["omega_end"].iloc[-1])
        rows.append([WALL_NAMES[int(code[i])], float(seg["t_s"].iloc[0]), float(seg["t_s"].iloc[-1]) + h,
                     1e3 * (j - i + 1) * h, w_in, w_out, abs(w_out / w_in) if w_in != 0.0 else math.nan,
                     bool(np.sign(w_in) != np.sign(w_out)), float(seg["W_planing"].sum()),
                     float(sum(seg["W_" + g].sum() for g in GROUPS)), 1e3 * float(seg["immersion_m"].max())])
        i = j + 1
    return pd.DataFrame(rows, columns=columns)


def cycle_works(run: EnergyRun, start_time: float = rig.SETTLE_TIME) -> dict:
    """Mean work per pitch cycle of each group over the whole cycles after ``start_time``.

    Cycles run between successive pitch maxima (omega changing sign from + to -) at or after
    ``start_time`` [s].

    Returns
    -------
    dict
        ``cycles`` (count), ``frequency_Hz`` (cycles / their time), ``t0_s`` / ``t1_s`` (the window) and
        ``W_<group>`` [J per cycle] for each group and ``W_sum`` (their sum); ``cycles`` 0 and NaN works
        when fewer than two maxima fall in the window.
    """
    steps = run.steps
    if len(steps) < 2:
        maxima = []
    else:
        w0, w1 = steps["omega"].to_numpy(), steps["omega_end"].to_numpy()
        ends = np.flatnonzero((w0 > 0.0) & (w1 <= 0.0) & (steps["t_s"].to_numpy() >= start_time))
        maxima = list(ends)
    out = {"cycles": max(len(maxima) - 1, 0)}
    if len(maxima) < 2:
        out.update(frequency_Hz=math.nan, t0_s=math.nan, t1_s=math.nan, **{"W_" + g: math.nan for g in GROUPS},
                   W_sum=math.nan)
        return out
    a, b = maxima[0] + 1, maxima[-1] + 1           # steps after the first maximum up to the last
    seg = steps.iloc[a:b]
    t0, t1 = float(steps["t_s"].iloc[a]), float(steps["t_s"].iloc[b - 1]) + run.internal_step
    cycles = len(maxima) - 1
    out.update(frequency_Hz=cycles / (t1 - t0), t0_s=t0, t1_s=t1)
    for g in GROUPS:
        out["W_" + g] = float(seg["W_" + g].sum()) / cycles
    out["W_sum"] = sum(out["W_" + g] for g in GROUPS)
    return out


# ----------------------------------------------------------------------------------------------
# Command line
# ----------------------------------------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    """The parser of ``python -m validation.rig_energy`` (the starting data of ``supercav rig``,
    :func:`validation.rig_cli.add_case_arguments`, with psi(0) = +2 deg by default)."""
    from .rig_cli import add_case_arguments

    parser = argparse.ArgumentParser(prog="python -m validation.rig_energy", description=__doc__.splitlines()[0],
                                     formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    add_case_arguments(parser, start_pitch_deg=2.0)
    parser.add_argument("--cycles-from", type=float, default=rig.SETTLE_TIME,
                        help="start of the window of whole cycles for the works per cycle [s], >= 0")
    return parser


def run_arguments(args) -> tuple[dict, dict]:
    """(parameters, inputs) of the run the command-line arguments ask for
    (:func:`validation.rig_cli.case_parameters`)."""
    from .rig_cli import case_parameters

    return case_parameters(args)


def report_lines(run: EnergyRun, cycles_from: float = rig.SETTLE_TIME) -> list[str]:
    """The CLI's text: works by group, closure residual, works per cycle, contact table."""
    end = float(run.steps["t_s"].iloc[-1]) + run.internal_step if len(run.steps) else 0.0
    lines = [f"run: {end:.3f} s" + (f", stopped by the model: {run.stop_reason}" if run.stop_reason else ""),
             f"I_pivot = {run.inertia_pivot:.4f} kg m^2, h = {run.internal_step:g} s",
             "work on the pitch motion over the run [J]:"]
    lines += [f"  {g:<10s} {run.works[g]:+.6f}" for g in GROUPS]
    lines.append(f"  {'sum':<10s} {sum(run.works.values()):+.6f}")
    lines.append(f"  Delta KE   {run.kinetic_energy_change:+.6f}   closure residual {run.closure_residual:+.3e} J")
    cyc = cycle_works(run, cycles_from)
    if cyc["cycles"]:
        lines.append(f"per cycle over {cyc['cycles']} whole cycles ({cyc['t0_s']:.3f}-{cyc['t1_s']:.3f} s, "
                     f"{cyc['frequency_Hz']:.2f} Hz) [J]: "
                     + ", ".join(f"{g} {cyc['W_' + g]:+.3f}" for g in GROUPS) + f", sum {cyc['W_sum']:+.3f}")
    else:
        lines.append(f"per cycle: fewer than two pitch maxima after {cycles_from:g} s")
    episodes = contact_episodes(run)
    lines.append(f"wall contact episodes: {len(episodes)}")
    if len(episodes):
        table = episodes.assign(omega_in=np.degrees(episodes["omega_in"]), omega_out=np.degrees(episodes["omega_out"]))
        table = table.rename(columns={"omega_in": "omega_in_deg/s", "omega_out": "omega_out_deg/s"})
        lines += table.to_string(index=False, float_format=lambda x: f"{x:.3f}").splitlines()
    return lines


def main(argv=None) -> int:
    """``python -m validation.rig_energy``: exit 0 when the run was made, 2 for an invalid argument."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        parameters, inputs = run_arguments(args)
        check_range("cycles_from", args.cycles_from, 0.0, math.inf, "rig_energy.main", "s")
        run = energy_run(parameters, inputs, args.duration)
    except ParameterError as error:
        print(f"error: {error}")
        return 2
    print("\n".join(report_lines(run, args.cycles_from)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
