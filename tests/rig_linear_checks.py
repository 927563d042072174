"""Verifications of the rig's linearisation at one trim, shared by the test modules of two rigs.

``tests/unit/test_linear_rig.py`` applies them at the earlier default rig's upper-wall trim (8.5 m/s, 40 deg;
``tank_data/rig_assumptions_balanced_120mm.toml``), ``tests/acceptance/test_default_rig.py`` at the default rig's
lower-wall trim (docs/rig-runs.md section 21). Each function states its reference and tolerance; the rig is the
one selected when it is called (``validation.tank_data.selected_file``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import control

from validation import linear as lin


def cached_trim(speed: float, cone_angle_deg: float, contact: str, why: str):
    """The selected rig's trim on ``contact`` at delta_z = 0 (``validation.linear.cached_rig_trim``), failing with
    ``why`` (where the documentation says it exists) when there is none."""
    trim = lin.cached_rig_trim(speed, cone_angle_deg, contact)
    assert trim is not None, why
    return trim


def assert_trim_is_a_restoring_equilibrium(trim, core, contact: str) -> None:
    """Reference: the definition of the trim (moment about the pivot zero to RIG_TRIM_TOLERANCE); tolerance 1e-6
    rad/s^2 on d omega/dt, exactly 0 on d psi/dt; the planing contact on ``contact``; statically restoring."""
    x_dot, signals = core.evaluate(np.zeros(2), np.zeros(3), np.zeros(6))
    assert x_dot[0] == 0.0 and abs(x_dot[1]) < 1e-6
    assert np.max(np.abs(signals)) < 1e-12
    loads = trim.dynamics.loads(core.rigid_state(np.zeros(2)), core.controls(np.zeros(3)),
                                core.delayed_cavity(np.zeros(6), float(trim.dynamics.cavitator_position(trim.state)[0])),
                                trim.cavity_pressure)
    assert loads.wall_contact == lin.RIG_CONTACTS[contact]
    assert trim.stiffness < 0.0


def assert_jacobian_matches_forward_differences(core) -> None:
    """Reference: ct.linearize (forward differences, eps = 1e-6) of the ct.nlsys core; tolerance 1e-3 of the largest
    entry of each block (first-order truncation of the forward difference)."""
    jac = core.jacobians(raw=True)
    linear = control.linearize(core.nonlinear_core(), np.zeros(2), np.zeros(9), eps=1e-6)
    n_u = len(lin.INPUTS)
    for name, central, forward in (("A", jac.A, linear.A), ("B", jac.B, linear.B[:, :n_u]),
                                   ("E", jac.E, linear.B[:, n_u:]), ("C", jac.C, linear.C[2:, :])):
        assert np.max(np.abs(central - forward)) <= 1e-3 * np.max(np.abs(central)), name


def assert_quasi_steady_stiffness_matches_the_moment_curve(trim) -> None:
    """Reference: central difference (1e-5 rad) of RigMomentCurve, the steady pivot moment of the nonlinear model with
    its own steady tank cavity at sigma0 (the trim solver's function); the Jacobian with the gas in equilibrium
    (sigma held) and the delays at DC must give the same slope; tolerance 1 % relative."""
    result = lin.rig_analyse(trim, gas="equilibrium")
    assert result.quasi_steady_stiffness == pytest.approx(trim.stiffness, rel=0.01)


def assert_static_gain_matches_two_nonlinear_trims(trim, speed: float, cone_angle_deg: float, contact: str) -> None:
    """Reference: (psi*(delta_z = +0.5 deg) - psi*(-0.5 deg)) / 1 deg from rig_trim_point (the nonlinear trim solver);
    the DC gain of delta_z -> pitch with the gas in equilibrium; tolerance 2 % relative (second-order terms over
    +/-0.5 deg)."""
    plus = lin.rig_trim_point(speed, cone_angle_deg, contact, delta_z_deg=0.5).pitch
    minus = lin.rig_trim_point(speed, cone_angle_deg, contact, delta_z_deg=-0.5).pitch
    expected = (plus - minus) / math.radians(1.0)
    assert lin.rig_analyse(trim, gas="equilibrium").static_gain == pytest.approx(expected, rel=0.02)


def assert_pitch_response_matches_the_nonlinear_rig(speed: float, cone_angle_deg: float, contact: str) -> None:
    """Reference: the difference of two nonlinear rig Simulation runs (pitch rate +0.01 rad/s, p_c frozen, true
    unsteady cavity), 0.1 s (before the transit delay); tolerance 2 % of the peak; the unperturbed run keeps its
    planing contact (planing force > 0 throughout)."""
    frame = lin.rig_perturbation_response(speed, cone_angle_deg, duration=0.1, contact=contact)
    for quantity, unit in (("pitch", "rad"), ("pitch_rate", "rad/s")):
        nonlinear, linear = frame[f"nonlinear {quantity} [{unit}]"], frame[f"linear {quantity} [{unit}]"]
        assert np.max(np.abs(nonlinear - linear)) <= 0.02 * np.max(np.abs(nonlinear)), quantity
    assert frame["base planing_force [N]"].min() > 0.0
