"""validation.breathing.vortex_spacing_roots: the rig cavity's breathing roots with the twin-vortex law's vortex
spacing the cavity's own width (docs/rig-runs.md section 22). The derivatives themselves are tested against finite
differences of the law in tests/unit/test_cavity_breathing.py."""

from __future__ import annotations

import pytest

from supercav_fmu.checks import ParameterError
from supercav_fmu.simulation import Simulation
from validation import breathing, rig, rig_pulsation


def test_vortex_spacing_roots_refuse_a_law_without_vortices():
    simulation = Simulation.from_parameters({})  # the section 5 vehicle: re-entrant jet
    simulation.initialize()
    with pytest.raises(ParameterError,
                       match=r"leakage law 're-entrant-jet' is outside the valid range \['twin-vortex'\]"):
        breathing.vortex_spacing_roots(simulation)


def test_own_vortex_spacing_slows_but_does_not_remove_the_trim_growth():
    """docs/rig-runs.md section 22 (measured 2026-12-13, linear theory of section 12 at the default rig's lower-wall
    trim, 8.5 m/s, 40 deg, delta_z 0, h = 0.25 ms): least stable breathing root +6.52 1/s with the model's
    D_c(sigma), +4.33 1/s with the cavity's own width held; re-measured 2026-12-13 with the consistent twin-vortex
    fit of section 26: +6.25 and +4.03 1/s. Tolerance 0.05 1/s on each; the statement tested is that the own spacing
    slows the mode's growth by about a third and leaves it unstable."""
    case = next(c for c in rig_pulsation.lower_trim_cases()
                if c.speed == 8.5 and c.rotary_angle_deg == 0.0 and c.start_data == "lower-wall trim")
    roots = breathing.vortex_spacing_roots(rig.case_simulation(case, internal_step=2.5e-4), count=1)
    model, held, follows = (roots[name][0] for name in breathing.VORTEX_SPACINGS)
    assert model.real == pytest.approx(6.25, abs=0.05)
    assert held.real == pytest.approx(4.03, abs=0.05)
    assert follows.real > 0.0 and held.real > 0.0
