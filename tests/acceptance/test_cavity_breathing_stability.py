"""The linear breathing eigenvalue of supercav_fmu.cavity_breathing against the nonlinear time loop.

Not a paper number: a verification of the linear analysis (docs/rig-runs.md section 12)
on the model's own time loop. validation.breathing.measure runs a case
twice from its initialised start (laid steady cavity, gas at equilibrium), once with the gas mass
raised by 1e-6, and takes the oscillatory modes of the difference of sigma by the matrix pencil; the
mode nearest the predicted eigenvalue (the breathing mode: the least stable *oscillatory* root of the
characteristic function at the t = 0 state, breathing_eigenvalue without a guess) must be the least
stable measured oscillatory mode, and is compared with it. The characteristic function's real root
(gas_relaxation_root, the gas content's relaxation) is compared with the vehicle's slow tail, where it
is the slowest mode (test_vehicle_gas_relaxation_matches_the_time_loop).

Tolerances: frequency 2 % (the delay equation's roots are 1/T apart, 14 % of the frequency at the
rig, so 2 % identifies the mode; the pencil's frequency error on a 0.6 s record of growing modes is
well below that), growth rate 15 % (the O(h) growth of the explicit section update was estimated at
up to ~1.7 1/s at 0.25 ms from the lumped oscillator, det = 1 + omega^2 h^2 / 2 per step; the
measured step dependence, smaller, 0.5 -> 0.125 ms is 8.19 -> 7.64 1/s; plus the slow drift of the rig's state).
Honest note on the order: the tolerances were written after the exploratory runs of 2026-12-12 whose
numbers are these, measured at h = 0.25 ms on 2026-12-12:

* rig upper-wall trim (8.5 m/s, psi0 -6.9 deg, delta_z 0): measured 26.11 Hz, +7.82 1/s; predicted
  26.21 Hz, +7.20 1/s (-0.4 %, +8.6 %);
* section 5 vehicle (Simulation defaults): measured 15.67 Hz, -21.75 1/s; predicted 15.51 Hz,
  -22.40 1/s (+1.0 %, -2.9 %).

Re-measured on 2026-12-13 with the consistent twin-vortex constant k_tv 0.0735 (docs/rig-runs.md section 26; the
rig numbers above are those of k_tv 0.0971): rig-trim predicted 24.41 Hz, +6.78 1/s (the earlier rig's upper-wall
trim is now at -7.22 deg; the case keeps its -6.9 deg start). On the 0.6 s record the pencil no longer isolates the
mode: it splits it into 23.35 Hz (+4.64 1/s) and 25.10 Hz (+5.57 1/s) of equal amplitude straddling the prediction
(+2.8 %; 0.5 s: -2.3 %), while the zero crossings of the same difference signal give 24.34 Hz over 0.1-1 s. From
0.7 s on the pencil resolves one mode: 24.39 / 24.40 / 24.37 / 24.37 Hz at 0.7 / 0.8 / 0.9 / 1.0 s (rates +6.95 to
+7.26 1/s, within 0.2 % and 7 % of the prediction; the same at the -7.22 deg trim: 24.39 Hz, +7.10 1/s at 0.8 s).
The rig case therefore uses a 0.8 s record (``breathing.DURATIONS["rig-trim"]``, since then also the study command's;
growth x 340 from the 1e-6 perturbation,
largest |d sigma| 2.5e-4, still linear): measured 24.40 Hz, +7.26 1/s against 24.41 Hz, +6.78 1/s (-0.04 %, +7.0 %).
The tolerances are unchanged; the note above on the 0.6 s record's pencil error held for the old numbers only.
"""

from __future__ import annotations

import numpy as np
import pytest

from supercav_fmu import cavity_breathing
from validation import breathing

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = [pytest.mark.slow, pytest.mark.earlier_rig]

INTERNAL_STEP = 2.5e-4  # [s] (the rig's step-converged ringing, docs/rig-runs.md section 10)


@pytest.mark.parametrize("case", ["rig-trim", "vehicle"])
def test_breathing_eigenvalue_matches_the_time_loop(case):
    result, linear, _ = breathing.measure(case, INTERNAL_STEP, breathing.DURATIONS[case])
    frequency, rate = breathing.prediction(linear)
    nearest = min(result.modes, key=lambda mode: abs(mode[0] - frequency))
    # the predicted (least stable oscillatory) root is the least stable of the measured oscillatory modes
    # too, not just any mode near its frequency (review of 2026-12-12)
    assert nearest == max(result.modes, key=lambda mode: mode[1]), (result.modes, frequency, rate)
    assert nearest[0] == pytest.approx(frequency, rel=0.02), (result.modes, frequency, rate)
    assert nearest[1] == pytest.approx(rate, rel=0.15), (result.modes, frequency, rate)


def test_vehicle_gas_relaxation_matches_the_time_loop():
    """The section 5 vehicle's real root (cavity_breathing.gas_relaxation_root, -0.1148 1/s) against the
    time loop: the sigma difference of validation.breathing.measure (h = 0.5 ms, 1.5 s) after the
    breathing modes (-22 1/s and faster, below e^-11 by 0.5 s) have died keeps one sign, and the slope
    of ln|d sigma| over 0.5-1.5 s is the real root within 5 % relative.

    Honest note: the tolerance was written after the measurement of 2026-12-12: slope -0.1180 1/s
    (+2.7 % from -0.11484); the same to 1e-4 at h = 1, 0.5 and 0.25 ms, but depending on the window
    (-0.116 over 0.5-2.5 s, local 0.2 s slopes -0.105 to -0.127: a slow wobble of the vehicle's
    state on the tail), so 5 % covers the fit, not a step error.
    """
    _, linear, (time, difference) = breathing.measure("vehicle", 5e-4, 1.5)
    expected = cavity_breathing.gas_relaxation_root(linear)
    tail = time > 0.5
    assert np.all(np.sign(difference[tail]) == np.sign(difference[tail][0]))
    slope = np.polyfit(time[tail], np.log(np.abs(difference[tail])), 1)[0]
    assert slope == pytest.approx(expected, rel=0.05), (slope, expected)
