"""The breathing mode of the model's ventilated cavity: linear prediction against the time loop
(docs/rig-runs.md section 12).

The physics is :mod:`supercav_fmu.cavity_breathing` (pure functions); this module only reads a running
:class:`~supercav_fmu.simulation.Simulation` for the parameters of a :class:`BreathingCase`, builds the
three cases of the study, and measures the mode in the time loop: two runs from the same start, one
with the gas mass raised by a small fraction, and a damped sinusoid fitted to the *difference* of
their cavitation numbers (the linear response to the perturbation, free of whatever the unperturbed
run does by itself). Nothing of the model is changed.

Cases (:data:`CASES`)
---------------------
``"rig-trim"``
    Tank rig, 8.5 m/s, start pitch -6.9 deg, delta_z 0: the earlier default rig's upper-wall trim (docs/rig-runs.md
    section 6; on the default rig since 2026-12-13 a start of the map, not a trim: select
    tank_data/rig_assumptions_balanced_120mm.toml to reproduce section 12).
``"rig-swing"``
    Tank rig, +7.5 deg adapter, 7 m/s, start pitch +2 deg (the large-amplitude ringing).
``"vehicle"``
    The section 5 vehicle, ``Simulation`` defaults (re-entrant-jet leakage).
``"rig-lower-trim"``
    Tank rig, 8.5 m/s, delta_z 0, started at the selected rig's lower-wall trim (-1.082 deg on the default rig, -1.263
    deg before the consistent twin-vortex fit of docs/rig-runs.md section 26;
    docs/rig-runs.md section 22).

Run: ``python -m validation.breathing [--steps 5e-4 2.5e-4 1.25e-4] [--duration 0.4]``; with ``--vortex-spacing``
only the roots at the selected rig's lower-wall trims under three twin-vortex vortex spacings
(:func:`vortex_spacing_roots`, docs/rig-runs.md section 22); with ``--supply`` only the best damping a supply that answers
the cavity pressure could give (:func:`supply_damping_study`, section 23). The report's check of the tank's "stable
supercavitation flow" is :func:`tank_cavity_check`.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass, replace

import numpy as np

from supercav_fmu import cavity_breathing
from supercav_fmu.cavity_breathing import BreathingCase
from supercav_fmu.cavity_steady import SIGMA_MAX, max_diameter_kernel
from supercav_fmu.cavitator import drag_coefficient_zero_sigma
from supercav_fmu.checks import ParameterError
from supercav_fmu.simulation import Simulation
from supercav_fmu.ventilation import leakage_rate

from . import rig
from .rig_pulsation import lower_trim_cases
from .tank_data import load_rig_assumptions

#: name -> (rig start pitch [deg], towing speed [m/s], delta_z [deg]); None: the section 5 vehicle; a start pitch of
#: None: the selected rig's lower-wall trim at that speed and delta_z (``linear.rig_trim_point``).
CASES = {"rig-trim": (-6.9, 8.5, 0.0), "rig-swing": (2.0, 7.0, 7.5), "vehicle": None,
         "rig-lower-trim": (None, 8.5, 0.0)}
#: Length of the measured response [s] per case: the rig's mode grows ~7/s (0.6 s: x 70 from a 1e-6
#: mass perturbation, still linear); the vehicle's decays ~25/s (0.25 s: e^-6). The two rig trims 0.8 s since the
#: consistent twin-vortex fit of 2026-12-13 (docs/rig-runs.md section 26), because on 0.6 s the matrix pencil no
#: longer resolves their mode from its ladder neighbours (3.6 Hz apart):
#: * "rig-trim": 0.6 s split it into 23.35 and 25.10 Hz either side of the predicted 24.41 Hz; from 0.7 s on one
#:   mode (x 340 at 0.8 s, largest |d sigma| 2.5e-4, still linear);
#: * "rig-lower-trim" (h = 0.5 ms): growth +5.36 / +6.74 / +6.82 1/s on 0.6 / 0.7 / 0.8 s against the predicted
#:   +6.25 (24.12 Hz), at 23.97 / 24.04 / 24.03 Hz.
#: Section 12's table was measured on 0.6 s.
DURATIONS = {"rig-trim": 0.8, "rig-swing": 0.6, "vehicle": 0.25, "rig-lower-trim": 0.8}


def build_simulation(case: str, internal_step: float) -> Simulation:
    """An initialised :class:`Simulation` of one of :data:`CASES` at the internal step [s]."""
    spec = CASES[case]
    if spec is None:
        sim = Simulation.from_parameters({"internal_step": internal_step})
        sim.initialize()
        return sim
    pitch, speed, delta_z = spec
    cone = round(math.degrees(load_rig_assumptions().cavitator_cone_angle), 9)
    if pitch is None:
        from .linear import rig_trim_point

        pitch = math.degrees(rig_trim_point(speed, cone, "lower", delta_z_deg=delta_z).pitch)
    return rig.case_simulation(rig.MapCase(pitch, speed, cone, delta_z), internal_step=internal_step)


def breathing_case(sim: Simulation, memory: bool = True) -> BreathingCase:
    """The :class:`BreathingCase` of a simulation's current state.

    * lifetime T: the cavity time minus the birth time of the closure (interpolated between the
      closing and the oldest living section as ``UnsteadyCavity.length`` does);
    * speed V: the mean birth speed of the living sections; W: ``sim.free_gas_volume()``;
      p_g: ``sim.gas.gas_pressure``;
    * leakage derivatives of the simulation's law at the cavitator's sigma, with the cavity volume
      W_c and the leakage Q_out of the current state (:func:`cavity_breathing.twin_vortex_derivatives`,
      :func:`cavity_breathing.reentrant_jet_derivatives`; zero for ``"none"``); for the re-entrant jet also
      dQ/dp_inf at constant p_c (:func:`cavity_breathing.reentrant_jet_ambient_derivative`: its sigma_v moves
      with the depth; the depth-coupled gas balance of ``validation.linear.gas_balance_system`` uses it);
    * the body's cross-section at the closure when the cavity closes on the body (L_c < body length).

    The breathing theory is derived with the supply referred to the cavity gas state
    (``cavity_breathing``); a simulation with ``gas_supply_reference = 1`` (a fixed mass rate) is refused
    with a :class:`ParameterError` rather than linearised with the wrong supply term.
    """
    cavity, gas, water = sim.cavity, sim.gas, sim.water
    leakage, sigma, sigma_v, q_dyn, cavity_volume = _leakage_state(sim, "breathing_case")
    sections = cavity.sections()
    birth, area, rate = sections["birth_time"], sections["area"], sections["area_rate"]
    if area[0] <= 0.0:  # a closing section: interpolate the closure between it and the oldest living one
        fraction = area[1] / (area[1] - area[0])
        closure_birth = birth[1] - fraction * (birth[1] - birth[0])
        closure_rate = abs(rate[1] + fraction * (rate[0] - rate[1]))
    else:
        closure_birth, closure_rate = birth[0], abs(rate[0])
    lifetime = cavity.time - closure_birth
    speed = float(np.mean(sections["speed"]))
    d_ambient = None  # a law of sigma alone (BreathingCase.ambient_derivative)
    if sim.leakage_law == "twin-vortex":
        d_pressure, d_volume = cavity_breathing.twin_vortex_derivatives(leakage, sigma, cavity_volume, q_dyn)
    elif sim.leakage_law == "re-entrant-jet":
        d_pressure, d_volume = cavity_breathing.reentrant_jet_derivatives(leakage, sigma, sigma_v, q_dyn)
        d_ambient = cavity_breathing.reentrant_jet_ambient_derivative(leakage, sigma, sigma_v, q_dyn)
    else:
        d_pressure, d_volume = 0.0, 0.0
    body_area = 0.0
    if cavity.length < sim.vehicle.length:
        radius = float(sim.vehicle.radius_at(cavity.length, 0.5 * sim.cavitator.base_diameter))
        body_area = math.pi * radius * radius
    return BreathingCase(lifetime=lifetime, speed=speed, free_volume=sim.free_gas_volume(),
                         gas_pressure=gas.gas_pressure, leakage_pressure_derivative=d_pressure,
                         leakage_volume_derivative=d_volume, body_area_at_closure=body_area,
                         closure_area_rate=max(closure_rate, 1e-12), density=water.density,
                         polytropic_exponent=gas.polytropic_exponent, memory=memory,
                         leakage_ambient_derivative=d_ambient)


def _leakage_state(sim: Simulation, where: str):
    """``(Q_out [m^3/s at cavity state], sigma, sigma_v [1], q [Pa], W_c [m^3])`` of a simulation's current state:
    the leakage of its law at the cavitator's sigma and depth (as the time loop evaluates it). Refuses a
    supply not referred to the cavity gas state (``gas_supply_reference = 1``), for which the linear gas
    theory of ``cavity_breathing`` is not derived; ``where`` names the caller."""
    gas, water = sim.gas, sim.water
    if gas.supply_pressure is not None:
        raise ParameterError(f"{where}: gas_supply_reference = {sim.settings.gas_supply_reference!r} is "
                             "outside the valid range [0, 0] of the linear breathing theory (derived for the supply "
                             "referred to the cavity gas state, supercav_fmu.cavity_breathing)")
    outputs = sim.outputs()
    sigma = outputs["cavitation_number"]
    depth = -float(sim.dynamics.cavitator_position(sim.state)[1])
    flow_speed = outputs["speed"]
    q_dyn = float(water.dynamic_pressure(flow_speed))
    sigma_v = float(water.cavitation_number(depth, water.vapour_pressure, flow_speed))
    c_x0 = float(drag_coefficient_zero_sigma(sim.cavitator.cone_angle))
    diameter = float(max_diameter_kernel(sim.cavitator.base_diameter, c_x0, min(max(sigma, 1e-4), SIGMA_MAX)))
    cavity_volume = sim.cavity.volume
    leakage = leakage_rate(sim.leakage_law, speed=flow_speed, sigma=sigma, vapour_sigma=sigma_v,
                           max_diameter=diameter, cavity_volume=cavity_volume,
                           leakage_constant=gas.leakage_constant, gravity=water.gravity)
    return leakage, sigma, sigma_v, q_dyn, cavity_volume


def supply_excess(sim: Simulation) -> float:
    """Q_in - Q_out of a simulation's current state [m^3/s at cavity state]: the supply (referred to the cavity
    gas state) less the leakage of :func:`_leakage_state`. Zero at an exact gas balance; at the vehicle's
    balanced start 0.53 % of Q_in at 40 deg (docs/vehicle.md, "What the simulation shows"). As ``dM/dt`` it is
    the constant forcing of the gas content of ``validation.linear.gas_balance_system``."""
    leakage = _leakage_state(sim, "supply_excess")[0]
    return float(sim.inputs["gas_supply_rate"]) - leakage


def matrix_pencil(signal, sample, order):
    """Complex exponents s [1/s] and amplitudes of ``signal ~ sum_k c_k exp(s_k t)`` by the matrix
    pencil method (Hua & Sarkar, IEEE Trans. ASSP 38 (1990) 814): Hankel matrix of the samples,
    truncated SVD of rank ``order``, eigenvalues z_k = exp(s_k sample) of the shifted pencil, amplitudes
    by least squares. Returns (s, c) sorted by |c| descending.
    """
    x = np.asarray(signal, dtype=float)
    n = x.size
    pencil = n // 3
    hankel = np.array([x[i:i + pencil + 1] for i in range(n - pencil)])
    _, _, vh = np.linalg.svd(hankel, full_matrices=False)
    basis = vh[:order]
    z = np.linalg.eigvals(np.linalg.pinv(basis[:, :-1].T) @ basis[:, 1:].T)
    vandermonde = z[None, :] ** np.arange(n)[:, None]
    amplitudes = np.linalg.lstsq(vandermonde, x.astype(complex), rcond=None)[0]
    order_of = np.argsort(-np.abs(amplitudes))
    return np.log(z[order_of]) / sample, amplitudes[order_of]


def oscillatory_modes(signal, sample, order=12, minimum_share=0.05):
    """The oscillating modes (Im s > 0) of :func:`matrix_pencil` whose amplitude is at least
    ``minimum_share`` of the largest oscillating one: a list of (frequency [Hz], rate [1/s], |amplitude|),
    largest first. Each conjugate pair is counted once (|amplitude| of one member)."""
    exponents, amplitudes = matrix_pencil(signal, sample, order)
    modes = [(s.imag / (2.0 * math.pi), s.real, abs(c)) for s, c in zip(exponents, amplitudes) if s.imag > 0.0]
    if not modes:
        return []
    largest = max(m[2] for m in modes)
    return [m for m in modes if m[2] >= minimum_share * largest]


@dataclass(frozen=True)
class Measurement:
    """One time-loop measurement of the breathing mode (:func:`measure`)."""

    case: str
    internal_step: float       # [s]
    modes: list                # (frequency [Hz], rate [1/s], |amplitude| [1]) of :func:`oscillatory_modes`
    amplitude: float           # largest |d sigma| of the difference signal [1]

    @property
    def dominant(self):
        """(frequency [Hz], rate [1/s]) of the largest mode."""
        return self.modes[0][:2]


def measure(case: str, internal_step: float, duration: float = 0.6, perturbation: float = 1e-6,
            sample: float = 5e-4, analysis_sample: float = 2e-3, order: int = 12):
    """Measure the breathing mode of one case in the time loop (module docstring).

    Two runs from the initialised start (t = 0, the laid steady cavity and the gas at its
    equilibrium), the second with the gas mass multiplied by ``1 + perturbation`` before the first
    step; sigma (cavitator depth) sampled every ``sample`` s for ``duration`` s; the modes of the
    difference (decimated to ``analysis_sample``) by :func:`oscillatory_modes`.

    Returns
    -------
    (Measurement, BreathingCase at t = 0, (time [s], difference of sigma [1]))
    """
    traces = []
    for relative in (0.0, perturbation):
        sim = build_simulation(case, internal_step)
        if relative:
            sim.gas.gas_mass *= 1.0 + relative
        else:
            linear_case = breathing_case(sim)
        sigma = []
        for k in range(1, int(round(duration / sample)) + 1):
            sim.advance_to(k * sample)
            sigma.append(sim.outputs()["cavitation_number"])
        traces.append(np.asarray(sigma))
    difference = traces[1] - traces[0]
    time = sample * np.arange(1, difference.size + 1)
    every = max(int(round(analysis_sample / sample)), 1)
    modes = oscillatory_modes(difference[::every], sample * every, order)
    return (Measurement(case, internal_step, modes, float(np.max(np.abs(difference)))), linear_case,
            (time, difference))


def prediction(case: BreathingCase):
    """(frequency [Hz], growth rate [1/s]) of the breathing mode, the least stable *oscillatory*
    eigenvalue (:func:`supercav_fmu.cavity_breathing.breathing_eigenvalue` without a guess: its root
    search). The real root, the gas content's relaxation, is
    :func:`supercav_fmu.cavity_breathing.gas_relaxation_root` (less stable than the breathing mode for
    the vehicle: -0.1148 against -22.40 1/s; docs/rig-runs.md section 12)."""
    root = cavity_breathing.breathing_eigenvalue(case)
    return root.imag / (2.0 * math.pi), root.real


def frozen_predictions(case: str, internal_step: float, settle: float = 0.3, duration: float = 1.0,
                       every: float = 0.02, sample: float = 2e-3):
    """The breathing eigenvalue of the *current* state along an unperturbed run (frozen coefficients).

    For a run whose state does not stay near its start (the swinging rig run): every ``every`` s after
    ``settle`` the :class:`BreathingCase` of the state and its breathing mode (:func:`prediction`); sigma sampled
    every ``sample`` s over the same window for its spectral peak above 5 Hz (as
    tests/acceptance/test_rig_cavity_ringing.py measures it).

    Returns
    -------
    dict of arrays: ``time`` [s], ``frequency`` [Hz], ``rate`` [1/s], ``lumped`` [Hz], ``omega`` [1]
    (omega_0 T), and the float ``peak`` [Hz].
    """
    sim = build_simulation(case, internal_step)
    rows, sigma = [], []
    stride = int(round(every / sample))
    for k in range(1, int(round(duration / sample)) + 1):
        sim.advance_to(k * sample)
        if k * sample <= settle:
            continue
        sigma.append(sim.outputs()["cavitation_number"])
        if k % stride == 0:
            linear = breathing_case(sim)
            frequency, rate = prediction(linear)
            omega_0 = cavity_breathing.lumped_angular_frequency(linear)
            rows.append((sim.time, frequency, rate, omega_0 / (2.0 * math.pi), omega_0 * linear.lifetime))
    x = np.asarray(sigma) - np.mean(sigma)
    spectrum = np.abs(np.fft.rfft(x * np.hanning(x.size), 16 * x.size))
    frequencies = np.fft.rfftfreq(16 * x.size, sample)
    band = frequencies > 5.0
    table = np.asarray(rows)
    return {"time": table[:, 0], "frequency": table[:, 1], "rate": table[:, 2], "lumped": table[:, 3],
            "omega": table[:, 4], "peak": float(frequencies[band][np.argmax(spectrum[band])])}


#: The twin-vortex vortex spacing b of :func:`vortex_spacing_roots`: as the time loop evaluates it, D_c(sigma) of
#: eq. (4); the cavity's own width held; the cavity's own width with b^2 ~ W_c.
VORTEX_SPACINGS = ("D_c(sigma), the model", "own width, held", "own width, b^2 ~ W_c")


def vortex_spacing_roots(sim: Simulation, count: int = 3) -> dict[str, list[complex]]:
    """The ``count`` least stable oscillatory breathing roots [1/s] of a twin-vortex simulation's state under each
    vortex spacing of :data:`VORTEX_SPACINGS` (docs/rig-runs.md section 22; the model's time loop uses the first).

    Only the leakage derivatives change (:func:`supercav_fmu.cavity_breathing.twin_vortex_derivatives_own_spacing`);
    the rest of the :class:`BreathingCase` is :func:`breathing_case`'s."""
    if sim.leakage_law != "twin-vortex":
        raise ParameterError(f"breathing.vortex_spacing_roots: leakage law {sim.leakage_law!r} is outside the valid "
                             "range ['twin-vortex'] (the vortex spacing is the twin-vortex law's)")
    base = breathing_case(sim)
    leakage, sigma, _, q_dyn, cavity_volume = _leakage_state(sim, "vortex_spacing_roots")
    cases = [base]
    for follows in (False, True):
        d_pressure, d_volume = cavity_breathing.twin_vortex_derivatives_own_spacing(leakage, sigma, cavity_volume,
                                                                                    q_dyn, follows)
        cases.append(replace(base, leakage_pressure_derivative=d_pressure, leakage_volume_derivative=d_volume))
    return {name: sorted(cavity_breathing.breathing_eigenvalues(case), key=lambda z: -z.real)[:count]
            for name, case in zip(VORTEX_SPACINGS, cases)}


#: [P] section 2 on the tank's ventilated cavity (the force tests' supply; the section 10 rig ran in the same tank).
TANK_CAVITY_STATEMENT = ("paper section 2: the air-supply rate Q_in = 6.4-7.2 l/s 'made it possible ... to achieve a "
                         "stable supercavitation flow'")


@dataclass(frozen=True)
class TankCavityRoot:
    """The breathing mode of the model's tank cavity at one of the rig's lower-wall trims (:func:`tank_cavity_roots`)."""

    speed: float  # towing speed [m/s]
    cone_angle_deg: float  # beta_n [deg]
    rotary_angle_deg: float  # the adapter's delta_z [deg]
    trim_pitch_deg: float  # the lower-wall trim psi* [deg]
    sigma: float  # the cavitator's cavitation number at the trim's gas equilibrium [1]
    vapour_sigma: float  # sigma_v at the cavitator's depth [1]
    frequency: float  # of the least stable oscillatory root [Hz]
    growth_rate: float  # its real part [1/s] (> 0: the cavity breathes unstably)

    @property
    def paryshev_ratio(self) -> float:
        """sigma_v / sigma [1], against Paryshev's 2.645 (docs/rig-runs.md section 12)."""
        return self.vapour_sigma / self.sigma


def tank_cavity_roots(cases=None, internal_step: float = 2.5e-4) -> list[TankCavityRoot]:
    """The least stable breathing root (:func:`prediction`) of the model's cavity at each lower-wall trim of the
    report's rig map (every cone, adapter and speed with such a trim; :func:`validation.rig_pulsation.lower_trim_cases`,
    the trims themselves, not their 0.1 deg neighbours), the rig Simulation laid steady at the trim with the gas in
    equilibrium (:func:`validation.rig.case_simulation`; about 0.4 s a trim). ``cases``: other
    :class:`validation.rig.MapCase` starts instead."""
    if cases is None:
        cases = [case for case in lower_trim_cases() if case.start_data == "lower-wall trim"]
    rows = []
    for case in cases:
        sim = rig.case_simulation(case, internal_step=internal_step)
        _, sigma, sigma_v, _, _ = _leakage_state(sim, "tank_cavity_roots")
        frequency, rate = prediction(breathing_case(sim))
        rows.append(TankCavityRoot(case.speed, case.cone_angle_deg, case.rotary_angle_deg, case.start_pitch_deg,
                                   sigma, sigma_v, frequency, rate))
    return rows


def tank_paryshev_ratios(tank=None) -> tuple[float, float]:
    """sigma_v / sigma [1], lowest and highest over the tank's printed conditions (``tank_data/tank_test.toml``:
    sigma 0.03-0.04, towing speed 7-10 m/s, the cavitator at its immersion depth; water of ``supercav_fmu.water``)."""
    from supercav_fmu.water import Water

    from .tank_data import load_tank_test

    tank = tank or load_tank_test()
    water, conditions = Water(), tank.conditions
    depth = tank.suspension.immersion_depth.value
    ratios = [float(water.cavitation_number(depth, water.vapour_pressure, speed)) / sigma
              for speed in (conditions.towing_speed.low, conditions.towing_speed.high)
              for sigma in (conditions.cavitation_number.low, conditions.cavitation_number.high)]
    return min(ratios), max(ratios)


def tank_cavity_check(rows: list[TankCavityRoot]):
    """``tank/cavity/breathing_stable``: the largest breathing growth rate over ``rows`` (:func:`tank_cavity_roots`)
    against the tank's stable cavity (:data:`TANK_CAVITY_STATEMENT`); passes when it is < 0 (every trim's breathing
    mode damped). Tagged "not reproduced" when it fails (docs/rig-runs.md section 23)."""
    from .report import tagged_note
    from .results import Check

    if not rows:
        raise ParameterError("breathing.tank_cavity_check: rows is empty; expected the roots of at least one "
                             "lower-wall trim (tank_cavity_roots)")
    worst = max(rows, key=lambda row: row.growth_rate)
    rates = [row.growth_rate for row in rows]
    ratios = [row.paryshev_ratio for row in rows]
    stable = worst.growth_rate < 0.0
    low, high = tank_paryshev_ratios()
    text = (f"least stable oscillatory root of the linearised gas + section-law cavity (supercav_fmu.cavity_breathing) "
            f"at the rig map's {len(rows)} lower-wall trims: growth {min(rates):+.2f} to {max(rates):+.2f} 1/s, the "
            f"largest at {worst.speed:g} m/s, {worst.cone_angle_deg:g} deg, delta_z {worst.rotary_angle_deg:+g} deg "
            f"({worst.frequency:.1f} Hz); sigma_v / sigma {min(ratios):.0f}-{max(ratios):.0f} at the trims (the tank's "
            f"printed sigma and speeds give {low:.0f}-{high:.0f}), far above Paryshev's 2.645, which the same theory "
            f"reproduces. Reading: 'stable' as no self-sustained pulsation (it may also "
            f"mean only a sustained supercavity); the statement is the force tests' (section 2), taken for the section "
            f"10 rig in the same tank. The model's leakage, polytropic gas, pinch-off gas and vortex spacing do not "
            f"damp it, nor would (a linear estimate) a fan supply that answers the cavity pressure through an ASSUMED "
            f"line down the pylon (docs/rig-runs.md "
            f"sections 12, 22, 23); this is why its lower-wall planing is not steady. Each trim's root: table "
            f"rig_breathing.csv")
    return Check("tank/cavity/breathing_stable", float(worst.growth_rate), 0.0, "1/s", 0.0, TANK_CAVITY_STATEMENT,
                 "pass" if stable else "fail",
                 note=tagged_note("predicted" if stable else "not reproduced", text),
                 criterion="value < 0 1/s: the breathing mode damped at every lower-wall trim")


#: Air density in the supply line [kg/m^3]: the tank cavity's gas state (p_g ~ 99.8 kPa, 293.15 K), rounded.
SUPPLY_AIR_DENSITY = 1.19
#: Bore of the supply's narrowest part [m^2]: ASSUMED to be the suspension's pipe of 30 mm outer diameter ([P] section 2,
#: which does not describe the air's path), taken as all bore (walls and the drainage tube inside neglected: the largest
#: area, hence the smallest inertance, it can have).
SUPPLY_PIPE_AREA = math.pi * 0.030 ** 2 / 4.0
#: Supply-line inertances I = rho_air L / A of the study [kg/m^4] (0: a supply that answers p_c without inertia; 168:
#: 10 cm of the 30 mm pipe at full bore; a line from the fan on the carriage down the pylon, ASSUMED, is metres long;
#: a lumped inertance holds below about 2 m at 23 Hz, docs/rig-runs.md section 23).
SUPPLY_INERTANCES = (0.0, 25.0, 50.0, 100.0, 168.0, 500.0, 1000.0, 3000.0)
#: Gas volumes of the hollow pylon behind the pipe, as a resonator on the cavity [m^3] (ASSUMED path and range: a pylon of
#: some 30 mm x 60 mm inside over 0.3-3 m); the rig cavity's free volume is 0.031 m^3.
PLENUM_VOLUMES = (0.5e-3, 1.0e-3, 2.0e-3, 5.0e-3)
#: Line resistances scanned for the best damping [Pa s/m^3] (the fan's characteristic is not printed).
SUPPLY_RESISTANCES = tuple(float(r) for r in np.logspace(2.0, 8.0, 37))


def best_supply_damping(case: BreathingCase, admittance_of, resistances=SUPPLY_RESISTANCES) -> tuple[float, float, float]:
    """(growth rate [1/s], resistance [Pa s/m^3], frequency [Hz]) of the least stable breathing root with the supply
    admittance ``admittance_of(R)`` (:func:`cavity_breathing.supply_line_admittance`, ``plenum_admittance``), at the
    resistance among ``resistances`` that makes it least unstable: the most a supply of that kind can damp."""
    import warnings

    best = None
    for resistance in resistances:
        trial = replace(case, supply_admittance=admittance_of(resistance))
        with warnings.catch_warnings():  # secant trials that overflow far from a root: _secant_root drops them
            warnings.simplefilter("ignore", RuntimeWarning)
            roots = cavity_breathing.breathing_eigenvalues(trial)
        if roots and (best is None or roots[0].real < best[0]):
            best = (roots[0].real, resistance, roots[0].imag / (2.0 * math.pi))
    if best is None:
        raise ParameterError("breathing.best_supply_damping: no breathing root at any resistance")
    return best


def supply_damping_study(case: BreathingCase, inertances=SUPPLY_INERTANCES, volumes=PLENUM_VOLUMES,
                         resistances=SUPPLY_RESISTANCES) -> dict:
    """Could the tank's supply damp the breathing mode (docs/rig-runs.md section 23)? ``{"line": {I: best},
    "plenum": {(V_p, I): best}}`` of :func:`best_supply_damping`: a line of inertance I from a fixed pressure, and the
    hollow pylon's volume V_p behind a neck of inertance I (a resonator)."""
    line = {inertance: best_supply_damping(
        case, lambda r, i=inertance: cavity_breathing.supply_line_admittance(r, i), resistances)
        for inertance in inertances}
    plenum = {(volume, inertance): best_supply_damping(
        case, lambda r, v=volume, i=inertance: cavity_breathing.plenum_admittance(r, i, v, case.gas_pressure,
                                                                               case.polytropic_exponent),
        resistances) for volume in volumes for inertance in inertances if inertance > 0.0}
    return {"line": line, "plenum": plenum}


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m validation.breathing", description=__doc__.splitlines()[0])
    parser.add_argument("--cases", nargs="+", choices=list(CASES), default=list(CASES), help="cases (default: all)")
    parser.add_argument("--steps", nargs="+", type=float, default=[5e-4, 2.5e-4, 1.25e-4],
                        help="internal steps [s] (default 5e-4 2.5e-4 1.25e-4)")
    parser.add_argument("--duration", type=float, default=None, help="[s]; default per case (DURATIONS)")
    parser.add_argument("--perturbation", type=float, default=1e-6,
                        help="relative perturbation of the cavity's gas mass [1] (default 1e-6)")
    parser.add_argument("--frozen", action="store_true", help="also the frozen-coefficient predictions along "
                                                                  "an unperturbed 1 s run (0.25 ms)")
    parser.add_argument("--vortex-spacing", action="store_true",
                        help="only the breathing roots at the selected rig's lower-wall trims at delta_z 0 under the "
                             "three twin-vortex spacings (VORTEX_SPACINGS; section 22)")
    parser.add_argument("--supply", action="store_true",
                        help="only the best damping a pressure-dependent supply (a line, the pylon as a resonator) "
                             "could give the breathing mode at the rig-lower-trim case (supply_damping_study; "
                             "docs/rig-runs.md section 23)")
    args = parser.parse_args(argv)
    if args.supply:
        case = breathing_case(build_simulation("rig-lower-trim", 2.5e-4))
        frequency, rate = prediction(case)
        print(f"rig-lower-trim: {rate:+.2f} 1/s at {frequency:.2f} Hz with the model's supply (fixed volume rate); "
              f"W = {case.free_volume:.4g} m^3, p_g = {case.gas_pressure:.5g} Pa", flush=True)
        study = supply_damping_study(case)
        for inertance, (growth, resistance, hz) in study["line"].items():
            length = inertance * SUPPLY_PIPE_AREA / SUPPLY_AIR_DENSITY
            print(f"  line I = {inertance:g} kg/m^4 ({100 * length:.1f} cm of the 30 mm pipe): best {growth:+.2f} 1/s "
                  f"at R = {resistance:.3g} Pa s/m^3 ({hz:.1f} Hz)", flush=True)
        for (volume, inertance), (growth, resistance, hz) in study["plenum"].items():
            tuned = 1.0 / (2.0 * math.pi * math.sqrt(inertance * volume / case.gas_pressure))
            print(f"  plenum V_p = {1e3 * volume:g} l, neck I = {inertance:g} kg/m^4 (f_H {tuned:.1f} Hz): best "
                  f"{growth:+.2f} 1/s at R = {resistance:.3g} Pa s/m^3 ({hz:.1f} Hz)", flush=True)
        return
    if args.vortex_spacing:
        for case in lower_trim_cases():
            if case.start_data == "lower-wall trim" and case.rotary_angle_deg == 0.0:
                roots = vortex_spacing_roots(rig.case_simulation(case, internal_step=2.5e-4))
                text = "; ".join(f"{name}: " + ", ".join(f"{z.real:+.2f} 1/s at {z.imag / (2 * math.pi):.1f} Hz"
                                                          for z in found) for name, found in roots.items())
                print(f"{case.speed:g} m/s, {case.cone_angle_deg:g} deg, trim {case.trim_pitch_deg:+.3f} deg: {text}",
                      flush=True)
        return
    if args.frozen:
        for name in args.cases:
            frozen = frozen_predictions(name, 2.5e-4)
            q = lambda v: " / ".join(f"{x:.2f}" for x in np.percentile(v, [10, 50, 90]))  # noqa: E731
            print(f"{name:10s} frozen 0.3-1 s (10/50/90 %): predicted {q(frozen['frequency'])} Hz, "
                  f"{q(frozen['rate'])} 1/s; lumped {q(frozen['lumped'])} Hz; Omega {q(frozen['omega'])}; "
                  f"spectral peak of sigma {frozen['peak']:.2f} Hz", flush=True)
    for name in args.cases:
        for h in args.steps:
            result, linear, _ = measure(name, h, args.duration or DURATIONS[name], args.perturbation)
            f_mem, r_mem = prediction(linear)
            f_nol, r_nol = prediction(linear.without_leakage())
            f_lump = cavity_breathing.lumped_angular_frequency(linear) / (2.0 * math.pi)
            measured = ", ".join(f"{f:.2f} Hz {r:+.2f} 1/s ({a:.1e})" for f, r, a in result.modes[:4])
            print(f"{name:10s} h={h:.3g} s: measured {measured}; max dsigma {result.amplitude:.2e}; predicted "
                  f"{f_mem:.2f} Hz, {r_mem:+.2f} 1/s (no leakage {f_nol:.2f} Hz, {r_nol:+.2f} 1/s; lumped "
                  f"{f_lump:.2f} Hz); T = {linear.lifetime:.4f} s, Omega = "
                  f"{cavity_breathing.lumped_angular_frequency(linear) * linear.lifetime:.2f}, "
                  f"W = {linear.free_volume:.4g} m^3, p_g = {linear.gas_pressure:.5g} Pa, "
                  f"dQ/dp = {linear.leakage_pressure_derivative:.3g}, dQ/dW = {linear.leakage_volume_derivative:.3g}, "
                  f"A_body = {linear.body_area_at_closure:.3g}; real root (gas relaxation) "
                  f"{cavity_breathing.gas_relaxation_root(linear):+.4f} 1/s", flush=True)


if __name__ == "__main__":
    main()
