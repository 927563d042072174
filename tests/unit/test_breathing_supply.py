"""Unit tests of the supply's admittance in the breathing theory (supercav_fmu.cavity_breathing, validation.breathing;
docs/rig-runs.md section 23: could the tank's fan supply damp the breathing mode?).

What is verified (each test states its reference and tolerance):

* a constant admittance Y enters exactly as a leakage derivative dQ/dp_c = Y (the same roots, to round-off);
* the line's admittance 1 / (R + s I): its real part at i omega is at most 1 / (2 omega I), reached at R = omega I;
  the plenum's peaks at 1 / R at its Helmholtz frequency; bad arguments are named;
* at the default rig's 8.5 m/s lower-wall trim (the rig-lower-trim case): a supply without inertia damps the mode,
  one through 30 cm of the 30 mm pipe, or a 5 l pylon tuned to the mode behind it, does not (the study's values).
"""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from supercav_fmu import cavity_breathing as cb
from supercav_fmu.checks import ParameterError
from validation import breathing


@pytest.fixture(scope="module")
def case():
    return breathing.breathing_case(breathing.build_simulation("rig-lower-trim", 2.5e-4))


def test_a_constant_admittance_is_a_pressure_leakage(case):
    # reference: characteristic_function, where dQ_in = -Y dp_c adds Y to dQ_out/dp_c; tolerance 1e-9 relative
    extra = 5e-7
    as_supply = replace(case, supply_admittance=lambda s: extra)
    as_leakage = replace(case, leakage_pressure_derivative=case.leakage_pressure_derivative + extra)
    for s in (3.0 + 150.0j, -2.0 + 20.0j):
        assert cb.characteristic_function(s, as_supply) == pytest.approx(cb.characteristic_function(s, as_leakage),
                                                                          rel=1e-12)
    root = cb.breathing_eigenvalue(as_leakage)
    assert cb.breathing_eigenvalue(as_supply) == pytest.approx(root, rel=1e-9)


def test_the_line_and_plenum_admittances():
    # reference: Re 1 / (R + i omega I) = R / (R^2 + omega^2 I^2) <= 1 / (2 omega I), equal at R = omega I; the plenum
    # 1 / (R + s I + 1 / (s C)) is 1 / R at omega_H = 1 / sqrt(I C), C = V / (n p); tolerance 1e-12 relative
    omega, inertance = 145.0, 500.0
    best = cb.supply_line_admittance(omega * inertance, inertance)(1j * omega).real
    assert best == pytest.approx(1.0 / (2.0 * omega * inertance), rel=1e-12)
    for resistance in (1e3, 3e4, 1e6):
        assert cb.supply_line_admittance(resistance, inertance)(1j * omega).real <= best
    volume, pressure, resistance = 5e-3, 1e5, 4e4
    omega_h = 1.0 / math.sqrt(inertance * volume / pressure)
    assert cb.plenum_admittance(resistance, inertance, volume, pressure)(1j * omega_h) == pytest.approx(
        1.0 / resistance, rel=1e-12)
    with pytest.raises(ParameterError, match="resistance = 0.0 is outside the valid range"):
        cb.supply_line_admittance(0.0, inertance)
    with pytest.raises(ParameterError, match="volume"):
        cb.plenum_admittance(1e4, inertance, -1.0, pressure)
    with pytest.raises(ParameterError, match="supply_admittance = 3.0 is not a function of s"):
        cb.BreathingCase(lifetime=0.275, speed=8.5, free_volume=0.03, gas_pressure=1e5, supply_admittance=3.0)


def test_only_a_supply_without_inertia_damps_the_rig_cavity(case):
    # reference: python -m validation.breathing --supply (docs/rig-runs.md section 23, 2026-12-13, the best over 37
    # resistances 1e2-1e8 Pa s/m^3): no inertia -13.73 1/s at R = 100; I = 500 kg/m^4 (29.7 cm of the 30 mm pipe)
    # +5.03 at best; a 5 l plenum behind a 1000 kg/m^4 neck (f_H 22.5 Hz) +3.89 at best; the model's supply +6.52.
    # Re-measured 2026-12-13 with the consistent twin-vortex fit (docs/rig-runs.md section 26): -12.18, +4.90, +3.62,
    # the model's supply +6.25, at the same optimum resistances.
    # Here a few resistances around each optimum; tolerance 0.02 1/s on the values at the printed optimum
    assert breathing.prediction(case)[1] == pytest.approx(6.25, abs=0.01)
    free, _, _ = breathing.best_supply_damping(case, lambda r: cb.supply_line_admittance(r, 0.0), (100.0,))
    assert free == pytest.approx(-12.18, abs=0.02)
    line, resistance, _ = breathing.best_supply_damping(case, lambda r: cb.supply_line_admittance(r, 500.0),
                                                        (3.16e4, 1e5, 3.16e5))
    assert line == pytest.approx(4.90, abs=0.02) and resistance == 1e5
    plenum, resistance, _ = breathing.best_supply_damping(
        case, lambda r: cb.plenum_admittance(r, 1000.0, 5e-3, case.gas_pressure), (2.15e4, 4.64e4, 1e5))
    assert plenum == pytest.approx(3.62, abs=0.02) and resistance == 4.64e4
