"""The 26 Hz "ringing" of the model's tank cavity is the lumped breathing mode of the ventilated cavity.

Not a paper number: a verification of the mechanism behind the rig's cavity pulsation
(docs/rig-runs.md sections 6 and 10-12). The rig runs' cavitation number oscillates at a
step-independent frequency (25.8-26.1 Hz at the upper-wall trim, 8.5 m/s; 41-46 Hz in the swinging
run at +7.5 deg, 7 m/s); supercav_fmu.ventilation.cavity_breathing_frequency predicts it from the
section law of eq. (7) and the isothermal gas: f = sqrt(k L_c p_c / (rho W)) / 2 pi, with the run's
mean cavity length, free gas volume and cavity pressure. Tolerance 5 % (the lumped estimate ignores
the sections born and closed within a cycle, and the second case's oscillation is of large amplitude,
sigma between 0 and 0.14; tolerance set before these measurements): measured at h = 0.25 ms on
2026-12-12, 26.07 Hz against the lumped 26.44 Hz (-1.4 %) and 45.80 Hz against 43.91 Hz (+4.3 %).

Re-measured on 2026-12-13 with the consistent twin-vortex constant k_tv 0.0735 (docs/rig-runs.md section 26; the
values above are those of k_tv 0.0971): 24.20 Hz against the lumped 24.97 Hz (-3.1 %) at the upper-wall start, but
45.09 Hz against 41.54 Hz (+8.5 %) in the swinging run (sigma between 0 and 0.127), outside the 5 %: a strict xfail.
The neighbouring starts of the swing give +9.3 % (1.5 deg), +8.6 % (2.5 deg) and +6.3 % (2 deg at 8.5 m/s), only
the 1 deg start is within (+0.8 %), so the case is not moved: with the new constant the lumped estimate
under-predicts the large-amplitude ringing by 6-9 %.
"""

from __future__ import annotations

import numpy as np
import pytest

from supercav_fmu.simulation import Simulation
from supercav_fmu.ventilation import cavity_breathing_frequency
from validation import rig
from validation.tank_data import load_rig_assumptions, load_tank_test

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = [pytest.mark.slow, pytest.mark.earlier_rig]

SAMPLE = 0.002  # [s] sampling of sigma (250 Hz, above twice the mode)
#: [s] internal step: 0.25 ms, where the ringing is step-converged (docs/rig-runs.md section 10; at the
#: rig's 1 ms the large-amplitude case rings at 41.8 Hz instead of 45.8 Hz)
INTERNAL_STEP = 2.5e-4


def _ringing(start_pitch_deg, speed, delta_z_deg, duration=1.0, settle=0.3):
    assumptions, tank = load_rig_assumptions(), load_tank_test()
    sim = Simulation.from_parameters(rig.rig_parameters(assumptions, tank, start_pitch_deg=start_pitch_deg,
                                                        towing_speed=speed, internal_step=INTERNAL_STEP))
    sim.set_inputs({**rig.rig_inputs(assumptions, tank), "delta_z": delta_z_deg})
    sim.initialize()
    sigma, length, volume, pressure = [], [], [], []
    for k in range(1, int(round(duration / SAMPLE)) + 1):
        sim.advance_to(k * SAMPLE)
        if k * SAMPLE > settle:
            sigma.append(sim.outputs()["cavitation_number"])
            length.append(sim.cavity.length)
            volume.append(sim.free_gas_volume())
            pressure.append(sim.cavity_pressure())
    x = np.asarray(sigma) - np.mean(sigma)
    spectrum = np.abs(np.fft.rfft(x * np.hanning(x.size), 16 * x.size))
    frequencies = np.fft.rfftfreq(16 * x.size, SAMPLE)
    band = frequencies > 5.0  # above the pitch motion (< 3 Hz)
    # the 0.7 s window resolves 1.43 Hz; the zero-padded peak of a single dominant tone is located much
    # finer than that (its error is what the tolerance has to cover, with the lumped estimate's)
    measured = float(frequencies[band][np.argmax(spectrum[band])])
    lumped = cavity_breathing_frequency(float(np.mean(length)), float(np.mean(volume)), float(np.mean(pressure)))
    return measured, lumped


SWING_XFAIL = pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "changed with the consistent k_tv 0.0735 (docs/rig-runs.md section 26): the large-amplitude swing (+2 deg, 7 m/s, "
    "+7.5 deg) rings at 45.09 Hz against the lumped 41.54 Hz, +8.5 % (was 45.80 against 43.91 Hz, +4.3 %, with "
    "k_tv 0.0971); the neighbouring starts 1.5 / 2.5 deg give +9.3 / +8.6 %"))


@pytest.mark.parametrize("start_pitch_deg, speed, delta_z_deg",
                         [(-6.9, 8.5, 0.0), pytest.param(2.0, 7.0, 7.5, marks=SWING_XFAIL)])
def test_cavity_ringing_is_the_lumped_breathing_mode(start_pitch_deg, speed, delta_z_deg):
    measured, lumped = _ringing(start_pitch_deg, speed, delta_z_deg)
    assert measured == pytest.approx(lumped, rel=0.05), (measured, lumped)
