"""A balanced start with the body wetted ahead of its cylinder is refused (Simulation.initialize).

Reference: an FMU review of 2026-12-14 (docs/fmu-interface.md, "Bad input and model stops"): body_diameter = 0.5-2 m,
wider than the section 5 cavity (494.4 mm at sigma0 = 0.02, eq. (4)), initialised as "balanced" at psi* = 0.0892 deg
whatever the diameter, and ran with the nose frustum wetted (forebody_wetted = 1). The balance of paper section 6 loads
the afterbody at the transom only (planing module), so such a start is outside the model's domain.
"""

from __future__ import annotations

import pytest

from supercav_fmu.checks import ParameterError
from supercav_fmu.simulation import Simulation


@pytest.mark.parametrize("diameter", [0.5, 1.0])
def test_a_body_wider_than_its_cavity_is_no_balanced_start(diameter):
    sim = Simulation.from_parameters({"body_diameter": diameter})
    with pytest.raises(ParameterError, match=r"outside the model's domain.*body_diameter = .*cavity's largest "
                                             r"diameter 494\.4 mm"):
        sim.initialize()
    assert not sim.initialized


def test_the_section_5_vehicle_is_a_balanced_start_with_a_dry_forebody():
    # the paper's D_b = 340 mm: dry ahead of the cylinder, the run starts (the check does not refuse the defaults)
    sim = Simulation.from_parameters({})
    sim.initialize()
    assert sim.initialized and sim.outputs()["forebody_wetted"] == 0


def test_an_unbalanced_start_keeps_its_freedom():
    # the check is the balance's: a level start (start_balanced = false) is the user's state, run as given
    sim = Simulation.from_parameters({"body_diameter": 0.5, "start_balanced": False})
    sim.initialize()
    assert sim.initialized and sim.outputs()["forebody_wetted"] == 1
