"""Review of 2026-12-14 (FMI integration): a cone_angle input across beta_cr with the depth stabilisation on.

The stabilisation law, (17) below beta_cr = 86.85 deg and (16) above (paper section 7; ``law_for_cone_angle``), is
chosen once from the cone angle at initialisation; across beta_cr the cavitator's lift slope c_y0^delta changes sign
and the kept law feeds back with the wrong sign (measured through the FMU: 40 -> 120 deg at 0.2 s, the depth 11.6 m
off 3 s later, with fmi2OK at every step and no message). The FMU now says so once, as a warning naming the value,
beta_cr and the law kept; a cone angle on the same side (60 deg), or with the stabilisation off, gives none.

| check                                       | reference                                     | tolerance |
|---------------------------------------------|-----------------------------------------------|-----------|
| 40 -> 120 deg with law (17): one warning    | beta_cr = 86.85 deg ([P] section 3)           | text      |
| the step is still made                      | the input's range [30, 180] deg               | status OK |
| 40 -> 60 deg, or autopilot off: no warning  | the same side of beta_cr / no law             | text      |
"""

from __future__ import annotations

import pytest

from test_fmu_semantics import make, unzipped  # noqa: F401  (fixtures)

CROSSING = "lies across beta_cr"


def _run_with_cone_change(vehicle, new_cone_angle, steps_before=2, steps_after=3):
    vehicle.run(steps_before)
    vehicle.set("cone_angle", new_cone_angle)
    vehicle.run(steps_after)  # raises FMICallException on a non-OK status


def test_a_cone_angle_across_beta_cr_with_the_autopilot_on_is_warned_once(make):  # noqa: F811
    vehicle = make("cross")
    vehicle.start({"cone_angle": 40.0})
    _run_with_cone_change(vehicle, 120.0)
    vehicle.set("cone_angle", 130.0)
    vehicle.run(2)
    warnings = [m for m in vehicle.messages if CROSSING in m]
    assert len(warnings) == 1, vehicle.messages
    assert "cone_angle = 120.0 deg" in warnings[0] and "beta_cr = 86.85 deg" in warnings[0], warnings[0]
    assert "(40.0 deg)" in warnings[0] and "law (17)" in warnings[0], warnings[0]
    assert vehicle.get("model_running")


@pytest.mark.parametrize("values, new_cone_angle", [({"cone_angle": 40.0}, 60.0),
                                                    ({"cone_angle": 40.0, "autopilot": False}, 120.0)])
def test_no_law_warning_on_the_same_side_of_beta_cr_or_without_a_law(make, values, new_cone_angle):  # noqa: F811
    vehicle = make("same")
    vehicle.start(values)
    _run_with_cone_change(vehicle, new_cone_angle)
    assert not [m for m in vehicle.messages if CROSSING in m], vehicle.messages


def test_the_fmu_cautions_once_about_a_tail_slap_at_the_default_step(make):  # noqa: F811
    """Review of 2026-12-14: the Fig. 9 a open loop at 40 deg through the FMU gave 38 mm over 500 m at the default 1 ms
    against 217 mm at 0.1 ms with fmi2OK and no message. Reference: Simulation.tail_slap_step_warning (>= 20 changes
    between planing contact and none at a step above 0.5 ms, 0.2 ms until the third change of 2026-12-14;
    docs/vehicle.md 'The step of the section 7 runs'): one
    warning over the 4.2 s (500 m) run, the steps still OK."""
    vehicle = make("slap")
    vehicle.start({"autopilot": False, "delta_z_from_balance": True, "initial_pitch_rate": 0.573})
    vehicle.run(417)
    cautions = [m for m in vehicle.messages if "tail-slaps on the cavity wall" in m]
    assert len(cautions) == 1, vehicle.messages
    assert "internal_step = 0.001 s" in cautions[0] and "logged once" in cautions[0], cautions[0]
    assert vehicle.get("model_running")


@pytest.mark.parametrize("values, cautioned", [({"inertia_y": 240.0}, True), ({}, False)])
def test_the_fmu_cautions_once_at_initialisation_about_a_step_beyond_the_rate_damping_boundary(make, values,  # noqa: F811
                                                                                               cautioned):
    """Review of 2026-12-14: the section 5 vehicle with inertia_y below 247.3 kg m^2 (550.6 and 577 with the time loops
    before that day's third change) chatters on the cavity wall at the
    default 1 ms (the measured boundary, tests/unit/test_step_stability_caution.py) with fmi2OK and no message.
    Reference: Simulation.step_stability_warning; one warning at fmi2ExitInitializationMode, none at the defaults,
    the steps still OK."""
    vehicle = make("rate")
    vehicle.start(values)
    vehicle.run(3)
    cautions = [m for m in vehicle.messages if "too large for this vehicle's" in m]
    assert len(cautions) == int(cautioned), vehicle.messages
    if cautioned:
        assert "inertia_y = 240 kg m^2" in cautions[0] and "logged once, at initialisation" in cautions[0], cautions[0]
    assert vehicle.get("model_running")
