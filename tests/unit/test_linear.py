"""Unit tests of validation.linear: the numerical linearisation of the nonlinear model at a trim.

What is verified (each test states its reference and tolerance):

* the core is at equilibrium at the trim (the balance residual of ``balancing.balance``);
* the delayed-cavity construction reproduces the balance's own steady cavity at zero deviation;
* the central-difference Jacobian matches an independent forward-difference linearisation of the
  same nonlinear loads (``ct.linearize`` of the ``ct.nlsys`` core) and is insensitive to its steps;
* the Pade delay block has unit DC gain and the phase -omega tau of exp(-tau s);
* the linearised law (16)/(17) has the signs and magnitudes of ``DepthStabilizer``;
* the control effectiveness has the sign of c_y0^delta of eq. (2) for every cone angle (hypothesis);
* bad input raises ParameterError naming the argument.

The trim (one balance, about 0.5 s) is cached by ``validation.linear.cached_trim`` for the session.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import control  # pinned in pyproject.toml: a missing install is a collection error, not a skip

from supercav_fmu import interface, simulation
from supercav_fmu.cavitator import lift_slope_zero_sigma
from supercav_fmu.checks import ParameterError
from validation import figures_linear, margins_cli
from validation import linear as lin


@pytest.fixture(scope="module")
def trim40():
    trim = lin.cached_trim(40.0)
    assert trim is not None, "the 40 deg cone must balance (Table 3)"
    return trim


@pytest.fixture(scope="module")
def core40(trim40):
    return lin.TrimLinearisation(trim40)


@pytest.fixture(scope="module")
def jac40(core40):
    return core40.jacobians()


@pytest.fixture(scope="module")
def raw40(core40):
    """The Jacobians of the nonlinear core itself (every cavitator signal through its delay)."""
    return core40.jacobians(raw=True)


def test_core_is_at_equilibrium_at_the_trim(core40, trim40):
    # reference: balancing.balance solves vertical force = 0 and pitching moment = 0 to about 1e-8 N
    # (N m); tolerance 1e-6 m/s^2 (1/s^2) on the accelerations, exactly 0 on the signals.
    x_dot, signals = core40.evaluate(np.zeros(8), np.zeros(3), np.zeros(6))
    assert np.max(np.abs(x_dot)) < 1e-6
    assert np.max(np.abs(signals)) < 1e-12


def test_delayed_cavity_at_zero_deviation_is_the_balance_cavity(core40, trim40):
    # reference: VehicleDynamics.steady_cavity at the trim (the cavity of the balance); tolerance 1e-12 m
    dynamics = trim40.dynamics
    state = trim40.state
    expected, _ = dynamics.steady_cavity(state, trim40.controls, trim40.sigma, trim40.spacing)
    transom = state[0:3] + np.array([-trim40.transit_distance, -dynamics.vehicle.length * math.sin(trim40.pitch), 0.0])
    cavity = core40.delayed_cavity(np.zeros(6), float(dynamics.cavitator_position(state)[0]))
    r_expected, c_expected = expected.query(transom[None, :])
    r_got, c_got = cavity.query(transom[None, :])
    np.testing.assert_allclose(r_got, r_expected, rtol=0, atol=1e-12)
    np.testing.assert_allclose(c_got, c_expected, rtol=0, atol=1e-12)


def test_jacobian_matches_independent_forward_differences(core40, raw40):
    # reference: ct.linearize (forward differences, eps = 1e-6 in every variable) of the ct.nlsys core;
    # tolerance 1e-3 of the largest entry of each block (first-order truncation of the forward difference)
    linear = control.linearize(core40.nonlinear_core(), np.zeros(8), np.zeros(9), eps=1e-6)
    n_u = len(lin.INPUTS)
    blocks = {
        "A": (raw40.A, linear.A),
        "B": (raw40.B, linear.B[:, :n_u]),
        "E": (raw40.E, linear.B[:, n_u:]),
        "C": (raw40.C, linear.C[8:, :]),
        "D": (raw40.D, linear.D[8:, :n_u]),
    }
    for name, (central, forward) in blocks.items():
        scale = np.max(np.abs(central))
        assert np.max(np.abs(central - forward)) <= 1e-3 * scale, name


@pytest.mark.parametrize("factor", [0.5, 2.0])
def test_jacobian_does_not_depend_on_the_difference_steps(core40, jac40, factor):
    # reference: the Jacobian with all steps halved and doubled (DEFAULT_STEPS says both); tolerance 1e-3
    # of the largest entry per block (measured 2026-12-12, entry by entry in the longitudinal block:
    # <= 3.5e-5 relative for factors 0.01-2; 0.35 at 10, where the height step reaches the 1-2 mm immersion)
    steps = {key: tuple(factor * s for s in value) for key, value in lin.DEFAULT_STEPS.items()}
    halved = core40.jacobians(steps)
    for name in ("A", "B", "E", "C", "D"):
        a, b = getattr(jac40, name), getattr(halved, name)
        assert np.max(np.abs(a - b)) <= 1e-3 * np.max(np.abs(a)), name


def test_longitudinal_and_lateral_decouple_at_the_symmetric_trim(jac40):
    # reference: symmetry of the level trim about the vertical plane: cross blocks vanish; tolerance
    # 1e-9 of the largest entry (round-off)
    scale = np.max(np.abs(jac40.A))
    assert np.max(np.abs(jac40.A[4:, :4])) <= 1e-9 * scale
    assert np.max(np.abs(jac40.A[:4, 4:])) <= 1e-9 * scale
    assert np.max(np.abs(jac40.B[:4, 1:])) <= 1e-9 * np.max(np.abs(jac40.B))
    assert np.max(np.abs(jac40.F)) == 0.0  # the cavitator does not see the cavity: no algebraic loop


@pytest.mark.parametrize("order, phase_tolerance", [(2, 2e-3), (6, 1e-9)])
def test_pade_block_approximates_the_transit_delay(order, phase_tolerance):
    # reference: exp(-j omega tau): |.| = 1, arg = -omega tau; tolerance 1e-9 on the magnitude (a Pade
    # approximant is all-pass), on the phase for omega tau <= 1: 2e-3 rad at order 2 (the Pade error
    # (omega tau)^5 / 720 ~ 1.4e-3), 1e-9 rad at order 6
    tau = 5.0 / 120.0
    block = lin.delay_system(tau, order, "cavitator_height")
    omega = np.linspace(0.0, 1.0 / tau, 11)
    response = np.array([complex(block(1j * w)) for w in omega])
    np.testing.assert_allclose(np.abs(response), 1.0, atol=1e-9)
    np.testing.assert_allclose(np.unwrap(np.angle(response)), -omega * tau, atol=phase_tolerance)


def test_stabilizer_gain_is_law_17_for_the_40_deg_cone(trim40):
    # reference: law (17) with k = (2, 5, 10), y / L, omega_z L / V (supercav_fmu.autopilot docstring):
    # delta_z - delta_z* = -(k1 / L) y - k2 (psi - psi*) - k3 (L / V) dpsi/dt; tolerance 1e-9 relative
    length, speed = trim40.dynamics.vehicle.length, trim40.speed
    assert trim40.stabilizer.law == 17
    expected = np.array([[-2.0 / length, 0.0, -5.0, -10.0 * length / speed]])
    np.testing.assert_allclose(lin.stabilizer_gain(trim40), expected, rtol=1e-9, atol=1e-12)


def test_effectiveness_at_the_trim_is_the_jacobian_column(raw40, trim40):
    # reference: dM/d(delta_z) from control_effectiveness at the trim state (cavity frozen) and
    # I_z B[pitch rate, delta_z] of the Jacobian: the same derivative; tolerance 1e-4 relative (measured
    # 2026-12-12: 3e-13 / 6e-13)
    moment, force = lin.control_effectiveness([trim40.cone_angle], trim40, pitch=trim40.pitch)
    # control_effectiveness evaluates at delta_z = 0, the Jacobian at delta_z*: eq. (1) is linear in delta
    inertia, mass = trim40.dynamics.inertia[2, 2], trim40.dynamics.vehicle.mass
    np.testing.assert_allclose(moment[0], raw40.B[3, 0] * inertia, rtol=1e-4)
    np.testing.assert_allclose(force[0], raw40.B[1, 0] * mass, rtol=1e-4)


@settings(max_examples=25, deadline=None)
@given(st.floats(min_value=30.0, max_value=180.0).filter(lambda b: abs(b - 86.85) > 0.5))
def test_effectiveness_has_the_sign_of_the_lift_slope(trim40, beta_deg):
    # reference: eq. (2): the cavitator lift slope c_y0^delta(beta_n) sets the sign of the moment of
    # delta_z (cavitator ahead of the mass centre); exact sign agreement required
    beta = math.radians(beta_deg)
    moment, force = lin.control_effectiveness([beta], trim40)
    slope = float(lift_slope_zero_sigma(beta))
    assert np.sign(moment[0]) == np.sign(slope)
    assert np.sign(force[0]) == np.sign(slope)


def test_effectiveness_root_interpolates_a_single_sign_change():
    # reference: a straight line through (1, -1) and (2, 1) vanishes at 1.5; tolerance 1e-12
    assert lin.effectiveness_root([0.0, 1.0, 2.0, 3.0], [-2.0, -1.0, 1.0, 3.0]) == pytest.approx(1.5, abs=1e-12)
    with pytest.raises(ParameterError, match="changes sign 0 times"):
        lin.effectiveness_root([0.0, 1.0], [1.0, 2.0])


def test_effectiveness_roots_are_the_calibrated_lift_root(trim40):
    """linear/effectiveness_root/*: with the cavity frozen only the cavitator's lift answers delta_z, so the root is
    the cubic's (cavitator.critical_cone_angle, 86.8505 deg; 0.01 deg on a 0.5 deg bracket), whose sign was chosen on
    the 86.85 deg: the checks are tagged calibrated, as text/beta_critical (audit of 2026-12-13: they read
    "predicted")."""
    from supercav_fmu.cavitator import critical_cone_angle
    from validation import report

    grid = np.radians([86.5, 87.0])
    moment, force = lin.control_effectiveness(grid, trim40)
    for values in (moment, force):
        assert math.degrees(lin.effectiveness_root(grid, values)) == pytest.approx(
            math.degrees(critical_cone_angle()), abs=0.01)
    checks = lin.effectiveness_checks(86.8514, 86.8514)
    assert [c.id for c in checks] == ["linear/effectiveness_root/moment", "linear/effectiveness_root/force"]
    assert [c.status for c in checks] == ["pass", "pass"]
    assert [report.basis_label(c.note) for c in checks] == ["calibrated"] * 2
    assert all("text/beta_critical" in c.note for c in checks)


@pytest.mark.parametrize("call, pattern", [
    pytest.param(lambda trim: lin.trim_point(20.0),
                 r"^linear\.trim_point: cone_angle_deg = 20\.0 is outside the valid range \[30, 180\] deg$",
                 id="trim_point"),
    pytest.param(lambda trim: lin.delay_system(0.04, 0, "cavitator_height"),
                 r"^linear\.delay_system: order = 0\.0 is outside the valid range \[1, 10\]$", id="delay_system-order"),
    pytest.param(lambda trim: lin.delay_system(0.0, 2, "cavitator_height"),
                 r"^linear\.delay_system: transit_time = 0\.0 is outside the valid range \(0, inf\] s$",
                 id="delay_system-transit_time"),
    pytest.param(lambda trim: lin.control_effectiveness([math.radians(10.0)], trim),
                 r"^linear\.control_effectiveness: cone_angle = 0\.1745\d* is outside the valid range "
                 r"\[0\.523599, 3\.14159\] rad$", id="control_effectiveness"),
])
def test_bad_input_names_argument_and_range(trim40, call, pattern):
    # reference: checks.py's message: place, argument, value and the function's valid range
    with pytest.raises(ParameterError, match=pattern):
        call(trim40)


def test_margins_main_prints_the_table(capsys, tmp_path):
    # reference: the printed rows of margins_main; exit code 0 at a balanced cone angle; --figures writes the
    # report's two margin figures of that cone angle
    assert margins_cli.margins_main(["--cone-angle", "40", "--figures", str(tmp_path)]) == 0
    text = capsys.readouterr().out
    for row in ("delta_z*", "open loop", "closed loop law (17)", "gain margin", "phase margin",
                "longitudinal open-loop poles", "lateral open-loop poles",
                "loop broken at the cavitator's rotary angle delta_z: L(s) = -K G(s)"):
        assert row in text
    # the afterbody's load split at the 40 deg balance, printed from the balance (balancing.Balance, kN, 3 decimals)
    balance = lin.cached_analysis(40.0).trim
    assert (f"{1e-3 * balance.planing_force:.3f} / {1e-3 * balance.fin_force:.3f}  kN" in text
            and balance.planing_force > 0.0 and balance.fin_force > 0.0)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["linear_bode_40.png", "linear_nyquist_40.png"]
    # and they are those figures (whose content test_bode_and_nyquist_mark_the_printed_margins_and_the_pade_limit
    # checks): the files are, byte for byte, plot_bode and plot_nyquist of the 40 deg analysis saved at the
    # CLI's 120 dpi (exact; a file that merely exists, or the same figure twice, fails), and each is printed
    import io

    import matplotlib.pyplot as plt

    analysis = lin.cached_analysis(40.0)  # the Bode figure with the printout's delay margins and verdict
    bode = (lambda *common: figures_linear.plot_bode(*common, lin.loop_delay_margins(analysis),
                                                     margins_cli._closed_loop_verdict(analysis)[0]))
    for name, draw in (("bode", bode), ("nyquist", figures_linear.plot_nyquist)):
        path = tmp_path / f"linear_{name}_40.png"
        assert f"  figure: {path}" in text.splitlines()
        figure = draw(analysis, 40.0)
        try:
            expected = io.BytesIO()
            figure.savefig(expected, dpi=120, format="png")
        finally:
            plt.close(figure)
        assert path.read_bytes() == expected.getvalue(), name


def test_pole_lists_tag_the_pade_poles_and_the_neutral_ones():
    # reference: the poles of ct.pade(tau, order) alone (1e-6 relative) and |s| < margins_cli.NEUTRAL_POLE
    import control as ct

    tau, order = 0.04, 6
    pade = np.roots(ct.pade(tau, order)[1])
    lines = margins_cli._format_poles(np.array([pade[0], -3.0 + 7.0j, 2e-4 + 0j, pade[0] * (1 + 1e-3)]), tau, order)
    tags = [line.split("j", 1)[1].strip() for line in lines.splitlines()]
    assert tags[0].startswith("[Pade") and tags[1] == "" and tags[2].startswith("[neutral") and tags[3] == ""
    assert margins_cli._format_poles(np.array([pade[0]])).endswith("j")  # without tau: no tags


def test_resolved_poles_keep_those_within_the_pade_range():
    # reference: |s| tau <= order; exact selection
    poles = np.array([-1.0, 10.0 + 100.0j, 10.0 - 100.0j, 5.0 + 500.0j])
    kept = lin.resolved_poles(poles, transit_time=0.04, order=6)  # limit 150 rad/s
    np.testing.assert_array_equal(kept, poles[:3])


def test_margins_main_reports_bad_cone_angle(capsys):
    # reference: the error policy (docs/architecture.md): the message names argument, value and range
    # the option as the user typed it (new-user review of 2026-12-13: it said linear.trim_point's cone_angle_deg)
    assert margins_cli.margins_main(["--cone-angle", "20"]) == 2
    text = capsys.readouterr().err  # on stderr since 2026-12-13 (a review: simulate's errors were, these not)
    assert "--cone-angle = 20" in text and "[30, 180] deg" in text and "cone_angle_deg" not in text
    assert text.count("supercav margins:") == 1


@pytest.mark.parametrize("order", ["0", "11", "20"])
def test_margins_main_reports_a_pade_order_out_of_range(order, capsys):
    # reference: the error policy; delay_system's valid orders 1-10 (lin.PADE_ORDERS: beyond 11 the loop's
    # frequency response is wrong, test_loop_frequency_response_is_the_pade_transfer_function; 11-20 were
    # accepted and printed noise as margins; a traceback before that)
    assert margins_cli.margins_main(["--pade-order", order]) == 2
    assert (f"supercav margins: margins_cli.margins_main: pade_order = {float(order)!r} is outside the valid range "
            "[1, 10]") in capsys.readouterr().err


@pytest.mark.parametrize("words", [["--speed", "9"], ["--contact", "lower"]])
def test_margins_refuses_rig_options_without_rig(words, capsys):
    # reference: argparse's usage error (exit 2); they were silently ignored, the vehicle's table printed
    with pytest.raises(SystemExit) as raised:
        margins_cli.margins_main(words)
    assert raised.value.code == 2
    assert f"{words[0]} only applies with --rig" in capsys.readouterr().err


def test_quasi_steady_axis_deflection_folds_the_lift_signals_without_delay(core40, raw40, jac40):
    """cavity_axis_lift = 1 (the default; docs/physics-cavity.md): the cavitator-lift signals act without
    the transit delay, A = A_raw + E_k C_k, B = B_raw + E_k D_k, E_k = 0 (linear.undelayed; exact algebra,
    tolerance 1e-12 of the largest entry); with cavity_axis_lift = 0 the Jacobians are the raw ones."""
    assert core40.trim.dynamics.cavity_axis_lift == "current"
    k = lin.LIFT_SIGNALS
    expected_a = raw40.A + sum(np.outer(raw40.E[:, i], raw40.C[i]) for i in k)
    np.testing.assert_allclose(jac40.A, expected_a, atol=1e-12 * np.max(np.abs(expected_a)))
    assert np.all(jac40.E[:, list(k)] == 0.0)
    np.testing.assert_array_equal(np.delete(jac40.E, list(k), axis=1), np.delete(raw40.E, list(k), axis=1))
    memory = lin.TrimLinearisation(lin.trim_point(40.0, {"cavity_axis_lift": 0}))
    assert memory.trim.dynamics.cavity_axis_lift == "section"
    plain = memory.jacobians()
    np.testing.assert_array_equal(plain.E, memory.jacobians(raw=True).E)


def test_gas_models_are_the_run_pressure_modes_and_their_codes_the_models():
    """One list of the gas representations: TrimLinearisation.GAS_MODELS is the keys of RUN_PRESSURE_MODES
    in the documented order (frozen, equilibrium, balance: the order of the rig's gas comparison); each
    maps to supercav_fmu.simulation's cavity_pressure_mode code (PRESSURE_HELD, SIGMA_HELD, GAS_BALANCE),
    and the three codes with VENTED (p_c = p_atm, since 2026-12-13: a run's option whose linearisation is "frozen"
    about a vented trim, docs/rig-runs.md section 28) are the interface parameter's whole range. Exact."""
    assert lin.TrimLinearisation.GAS_MODELS == tuple(lin.RUN_PRESSURE_MODES) == ("frozen", "equilibrium", "balance")
    assert lin.RUN_PRESSURE_MODES == {"frozen": simulation.PRESSURE_HELD, "equilibrium": simulation.SIGMA_HELD,
                                      "balance": simulation.GAS_BALANCE}
    mode = interface.by_name()["cavity_pressure_mode"]
    assert sorted([*lin.RUN_PRESSURE_MODES.values(), simulation.VENTED]) == list(range(int(mode.minimum),
                                                                                       int(mode.maximum) + 1))


@pytest.mark.parametrize("loop_name", ["loop", "depth_loop"])
def test_margin_crossovers_are_where_the_loop_crosses(loop_name):
    """The crossover frequencies of TrimAnalysis (40 deg, law 17) are those of their margins: at the
    phase crossover arg L = -180 deg and GM = 1 / |L|; at the gain crossover |L| = 1 and PM = 180 deg +
    arg L (the definitions, Skogestad & Postlethwaite, Multivariable Feedback Control, 2nd ed., section
    2.4.3). A loop without gain crossover (the depth loop: PM infinite) has nan there. Tolerance 1e-6
    relative on |L| and GM, 1e-6 deg on the phase. (Before the fix the printed "phase crossover" was
    ct.stability_margins' stability margin sm = 1.65 [1] and the "gain crossover" its phase crossover.)"""
    result = lin.cached_analysis(40.0)
    prefix = "depth_" if loop_name == "depth_loop" else ""
    loop = getattr(result, loop_name)
    gm, pm = getattr(result, f"{prefix}gain_margin"), getattr(result, f"{prefix}phase_margin")
    wpc, wgc = getattr(result, f"{prefix}phase_crossover"), getattr(result, f"{prefix}gain_crossover")
    at_wpc = complex(loop(1j * wpc))
    assert abs(at_wpc.imag) <= 1e-6 * abs(at_wpc) and at_wpc.real < 0.0  # arg L = -180 deg
    assert 1.0 / abs(at_wpc) == pytest.approx(gm, rel=1e-6)
    if math.isinf(pm):
        assert math.isnan(wgc)
        return
    at_wgc = complex(loop(1j * wgc))
    assert abs(at_wgc) == pytest.approx(1.0, rel=1e-6)
    phase = math.degrees(np.angle(at_wgc))
    assert (180.0 + phase - pm + 180.0) % 360.0 - 180.0 == pytest.approx(0.0, abs=1e-6)


def test_every_phase_crossover_is_listed_where_the_loop_has_several(capsys):
    """The 40 deg full loop (law 17) reaches arg L = -180 deg twice: at 0 rad/s (|L| = 113, GM 0.00885) and at
    67.7 rad/s (GM 0.0874, the one ct.stability_margins reports, closest to 1). Each listed crossover is one of
    the loop (arg L = -180 deg to 1e-6 relative, GM = 1 / |L| to 1e-6 relative), the reported margin is among
    them, and supercav margins prints the list; the depth loop, with one crossover, prints none."""
    result = lin.cached_analysis(40.0)
    crossovers = lin.phase_crossovers(result.loop)
    assert len(crossovers) == 2 and [w for _, w in crossovers] == sorted(w for _, w in crossovers)
    for margin, omega in crossovers:
        value = complex(result.loop(1j * omega))
        assert abs(value.imag) <= 1e-6 * abs(value) and value.real < 0.0
        assert 1.0 / abs(value) == pytest.approx(margin, rel=1e-6)
    assert any(margin == pytest.approx(result.gain_margin, rel=1e-9) for margin, _ in crossovers)
    assert len(lin.phase_crossovers(result.depth_loop)) == 1
    assert margins_cli.margins_main(["--cone-angle", "40"]) == 0
    lines = [line for line in capsys.readouterr().out.splitlines() if "every phase crossover" in line]
    assert len(lines) == 1 and "0.008849 at 0; 0.08738 at 67.7" in lines[0], lines


def test_margins_main_says_none_for_a_missing_crossover(capsys):
    """The 40 deg depth-mode loop has |L| > 1 at every frequency (docs/linearisation.md section 3 item 4):
    its gain crossover is printed as none with the reason, not as a number. Exact text."""
    assert margins_cli.margins_main(["--cone-angle", "40"]) == 0
    text = capsys.readouterr().out
    assert "none  (no gain crossover: |L| > 1 at every frequency)" in text
    assert "lower margin: K may be scaled down to this factor" in text


@pytest.mark.parametrize("order", [lin.DEFAULT_PADE_ORDER, 8, lin.PADE_ORDERS[1]])
def test_loop_frequency_response_is_the_pade_transfer_function(order):
    """The state-space loop L = -K G (40 deg, law 17) at Pade order n has the frequency response of the
    Jacobians closed through the Pade transfer function itself, ct.pade(tau, n) evaluated as a ratio of
    polynomials (lin.delay_loop_response, no realisation of the delay). Tolerance 1e-8 relative over
    1e-2 ... 1e4 rad/s (measured 2026-12-12: <= 2e-12 up to order 11). Before the time-scaled realisation of
    delay_system the order-8 response was wrong by a factor 25 (the supercav margins of orders 10-20 were
    GM ~ 1.00, PM ~ 0 deg, noise), and orders up to 20 were accepted."""
    result = lin.cached_analysis(40.0)
    plant = lin.longitudinal_system(result.trim, order, result.jacobians)
    loop = lin.loop_transfer(plant, result.gain)
    numerator, denominator = control.pade(result.trim.transit_time, order)
    omega = np.logspace(-2, 4, 300)
    reference = lin.delay_loop_response(result, omega,
                                        lambda s: np.polyval(numerator, s) / np.polyval(denominator, s))
    response = np.array([complex(loop(1j * w)) for w in omega])
    np.testing.assert_allclose(response, reference, rtol=1e-8)


@pytest.mark.parametrize("order", [lin.DEFAULT_PADE_ORDER, 8, lin.PADE_ORDERS[1]])
def test_margins_agree_with_the_exact_delay(order):
    """The effect of the Pade order on the full loop's margins (40 deg, law 17): against the margins of
    the frequency response with exp(-tau s) itself (lin.delay_loop_response on 1e-3 ... 1e4 rad/s,
    40001 points; measured 2026-12-12: GM 0.0874 at 67.7 rad/s, PM 92.26 deg at 768 rad/s). GM within
    1 % (its crossover, omega tau = 2.8, is inside every order's range); PM within 3 deg (measured 93.52,
    91.56, 94.19 deg at orders 6, 8, 10: its crossover, omega tau ~ 31, is beyond every order's range)."""
    result = lin.cached_analysis(40.0)
    omega = np.logspace(-3, 4, 40001)
    exact_gm, exact_pm, *_ = control.stability_margins(control.frd(lin.delay_loop_response(result, omega), omega))
    plant = lin.longitudinal_system(result.trim, order, result.jacobians)
    gm, pm, _, _ = lin.loop_margins(lin.loop_transfer(plant, result.gain))
    assert gm == pytest.approx(exact_gm, rel=0.01)
    assert pm == pytest.approx(exact_pm, abs=3.0)


def test_delay_root_solves_the_characteristic_equation_with_the_exact_delay():
    """lin.delay_root (Newton on det(s I - A - z E C - (B + z E D) K) = 0, z = exp(-tau s)) from the 40 deg
    closed-loop Pade poles: the depth mode (|s| tau = 0.3) is found within 1e-6 relative of the order-6
    pole (the Pade error there is (|s| tau)^13-small), and every confirmed root makes M(s) singular:
    smallest / largest singular value <= 1e-10 (reference: the characteristic equation itself)."""
    result = lin.cached_analysis(40.0)
    depth = result.closed_loop_depth_poles[0]
    assert lin.delay_root(result, depth) == pytest.approx(depth, rel=1e-6)
    a, b, e, c, d = lin._longitudinal_blocks(result.jacobians)
    for root in result.closed_loop_roots:
        z = np.exp(-result.trim.transit_time * root)
        matrix = root * np.eye(4) - a - z * e @ c - (b + z * e @ d) @ result.gain
        singular = np.linalg.svd(matrix, compute_uv=False)
        assert singular[-1] <= 1e-10 * singular[0], root


def _artist(figure, gid):
    found = [a for ax in figure.axes for a in ax.get_children() if a.get_gid() == gid]
    assert len(found) == 1, gid
    return found[0]


def test_bode_and_nyquist_mark_the_printed_margins_and_the_pade_limit():
    """The Bode and Nyquist figures of the 40 deg loops carry the margins where ct.stability_margins read them.

    Reference: the margins of analyse (loop_margins, ct.stability_margins; printed by supercav margins) and the
    rule of the printed flag, omega tau > order. Bode: the GM mark (gid gain_margin:full) sits at the phase
    crossover, its height |L(j w_pc)| = 1 / GM; the PM mark (phase_margin:full) at the gain crossover, its phase
    -180 deg + PM (mod 360); the shaded band (pade_untrusted) starts at order / tau. Nyquist: the marks are
    L(j w_pc) = -1 / GM and L(j w_gc) on the unit circle; the grey part of the curve (pade_untrusted:full) starts
    at the first plotted omega > order / tau. The legends state the printed values. Tolerances: 1e-9 relative
    for frequencies and values taken from the same numbers; 1e-6 for 1 / GM and |L| = 1 (the margin solver's
    accuracy); 1e-6 deg for the phase."""
    import matplotlib.pyplot as plt

    result = lin.cached_analysis(40.0)
    limit = result.order / result.trim.transit_time
    bode = figures_linear.plot_bode(result, 40.0)
    try:
        gm = _artist(bode, "gain_margin:full")
        assert gm.get_xdata()[0] == pytest.approx(result.phase_crossover, rel=1e-9)
        assert gm.get_ydata()[0] == pytest.approx(1.0 / result.gain_margin, rel=1e-6)
        pm = _artist(bode, "phase_margin:full")
        assert pm.get_xdata()[0] == pytest.approx(result.gain_crossover, rel=1e-9)
        assert (pm.get_ydata()[0] + 180.0 - result.phase_margin) % 360.0 == pytest.approx(0.0, abs=1e-6)
        span = _artist(bode, "pade_untrusted")
        left = span.get_x() if hasattr(span, "get_x") else np.min(span.get_xy()[:, 0])  # Rectangle or Polygon
        assert left == pytest.approx(limit, rel=1e-9)
        labels = [t.get_text() for legend in [*bode.legends, *(ax.get_legend() for ax in bode.axes)] if legend
                  for t in legend.get_texts()]  # the Bode plot's legend is the figure's (below the axes) since 2026-12-13
        assert any(f"GM {result.gain_margin:.4g}" in t and f"{result.phase_crossover:.4g} rad/s" in t for t in labels)
        printed_pm, printed_omega, source = lin.trusted_margins(result)["phase"]
        assert source == "exact delay"  # 40 deg: the full loop's gain crossover lies beyond the Pade range
        assert any(f"PM {result.phase_margin:.3f} deg at {result.gain_crossover:.4g} rad/s (beyond the Pade range; "
                   f"printed: {printed_pm:.3f} deg at {printed_omega:.4g} rad/s, exact delay)" in t for t in labels)
        assert any(f"omega tau > {result.order}" in t for t in labels)
        assert any("depth loop: PM inf deg (no gain crossover)" in t for t in labels)  # 40 deg: |L| > 1 everywhere
    finally:
        plt.close(bode)
    nyquist = figures_linear.plot_nyquist(result, 40.0)
    try:
        gm = _artist(nyquist, "gain_margin:full")
        assert gm.get_xdata()[0] == pytest.approx(-1.0 / result.gain_margin, rel=1e-6)
        assert abs(gm.get_ydata()[0]) <= 1e-6 / result.gain_margin
        pm = _artist(nyquist, "phase_margin:full")
        point = complex(pm.get_xdata()[0], pm.get_ydata()[0])
        assert abs(point) == pytest.approx(1.0, rel=1e-6)
        assert math.degrees(np.angle(-point)) == pytest.approx(result.phase_margin, abs=1e-6)  # PM = 180 + arg L
        grey = _artist(nyquist, "pade_untrusted:full")
        first = figures_linear.NYQUIST_FREQUENCIES[figures_linear.NYQUIST_FREQUENCIES > limit][0]
        assert complex(grey.get_xdata()[0], grey.get_ydata()[0]) == pytest.approx(complex(result.loop(1j * first)),
                                                                                 rel=1e-9)
    finally:
        plt.close(nyquist)


def test_bode_crossover_verticals_sit_on_the_axes_the_legend_names():
    """The Bode figure's legend says "dotted verticals: ... gain crossover on the phase axes, phase crossover on the
    magnitude" (where each margin is read: the GM on |L| at the phase crossover, the PM on arg L at the gain
    crossover). Reference: the 40 deg full loop's crossovers of analyse (67.7 and 734 rad/s, both inside the plotted
    band). Read off the figure's vertical lines (two equal x values), 1e-9 relative. A review of 2026-12-14 found the
    two drawn on the other axes."""
    import matplotlib.pyplot as plt

    result = lin.cached_analysis(40.0)
    bode = figures_linear.plot_bode(result, 40.0)
    try:
        magnitude, phase = bode.axes[:2]

        def verticals(axis):
            return [float(line.get_xdata()[0]) for line in axis.get_lines()
                    if len(line.get_xdata()) == 2 and line.get_xdata()[0] == line.get_xdata()[1]
                    and line.get_linestyle() == ":"]

        assert any(x == pytest.approx(result.phase_crossover, rel=1e-9) for x in verticals(magnitude))
        assert any(x == pytest.approx(result.gain_crossover, rel=1e-9) for x in verticals(phase))
        assert not any(x == pytest.approx(result.gain_crossover, rel=1e-9) for x in verticals(magnitude))
        assert not any(x == pytest.approx(result.phase_crossover, rel=1e-9) for x in verticals(phase))
        labels = [t.get_text() for legend in bode.legends for t in legend.get_texts()]
        assert any("gain crossover on the phase axes, phase crossover on the magnitude" in t for t in labels)
    finally:
        plt.close(bode)


def test_margin_marks_are_the_analysis_margins():
    """lin.margin_marks returns analyse's margins unchanged (the printed ones) and L at each crossover:
    |L(j w_pc)| = 1 / GM, |L(j w_gc)| = 1 (1e-6: ct.stability_margins' accuracy); nan without a crossover."""
    result = lin.cached_analysis(40.0)
    full, depth = lin.margin_marks(result), lin.margin_marks(result, "depth")
    assert (full.gain_margin, full.phase_margin, full.phase_crossover, full.gain_crossover) == (
        result.gain_margin, result.phase_margin, result.phase_crossover, result.gain_crossover)
    assert abs(full.phase_crossover_value) == pytest.approx(1.0 / full.gain_margin, rel=1e-6)
    assert abs(full.gain_crossover_value) == pytest.approx(1.0, rel=1e-6)
    assert math.isnan(depth.gain_crossover) and np.isnan(depth.gain_crossover_value)
    assert full.pade_limit == pytest.approx(result.order / result.trim.transit_time, rel=1e-12)
    # the values supercav margins prints where a crossover lies beyond the Pade range (full loop only)
    trusted = lin.trusted_margins(result)
    for kind, exact in (("gain", full.exact_gain), ("phase", full.exact_phase)):
        margin, omega, source = trusted[kind]
        assert exact == ((margin, omega) if source == "exact delay" else None)
    assert depth.exact_gain is None and depth.exact_phase is None
    with pytest.raises(ParameterError, match="loop = 'lateral'"):
        lin.margin_marks(result, "lateral")


def test_a_margin_beyond_the_pade_range_is_read_on_the_exact_delay_loop(capsys):
    """The 40 deg full loop's gain crossover lies at 734 rad/s on the Pade loop, omega tau = 30.6 > 6, where the
    approximant is not the delay: supercav margins printed its 93.52 deg as the phase margin (new-user review,
    2026-12-12). Now the margin is read on the exact-delay loop (lin.delay_loop_response) at its own crossover,
    which is checked here as one: |L(j w)| = 1 to 1e-3 and PM = 180 + arg L(j w) to 0.05 deg (measured: 92.26
    deg at 768.1 rad/s); the gain margin at 67.7 rad/s (omega tau 2.82) stays the Pade loop's."""
    result = lin.cached_analysis(40.0)
    margins = lin.trusted_margins(result)
    pm, wgc, source = margins["phase"]
    assert source == "exact delay" and result.gain_crossover * result.trim.transit_time > result.order
    value = complex(lin.delay_loop_response(result, [wgc])[0])
    assert abs(value) == pytest.approx(1.0, abs=1e-3)
    assert pm == pytest.approx(180.0 + math.degrees(np.angle(value)), abs=0.05)
    assert pm == pytest.approx(92.26, abs=0.01) and wgc == pytest.approx(768.1, rel=1e-3)
    assert margins["gain"] == (result.gain_margin, result.phase_crossover, "pade")
    assert margins_cli.margins_main(["--cone-angle", "40"]) == 0
    rows = [line for line in capsys.readouterr().out.splitlines() if line.strip().startswith("phase margin")]
    assert rows[-1].split()[2] == "92.260" and "the Pade loop's 93.524 at 734.1 rad/s" in rows[-1], rows
    assert "exact delay" in rows[-1]


def test_the_exact_loops_binding_margin_is_chosen_by_the_stability_margins_rule():
    """lin.ExactDelayMargins.binding (its docstring): of several crossovers the margin ct.stability_margins itself
    would return, the gain margin closest to 1 on a log scale, the phase margin smallest in magnitude; (nan, nan)
    without a crossover of that kind. Reference: hand-made crossovers, and ct.stability_margins on a loop with two
    of each (exact). An audit of 2026-12-13 found the nearest-in-frequency choice it replaces printing 132.1 deg for
    the -8.5 deg that binds at 80 deg, Pade order 4."""
    import control as ct

    margins = lin.ExactDelayMargins(gain_margins=np.array([0.5, 0.25, 4.0]),
                                    phase_crossovers=np.array([10.0, 700.0, 5000.0]),
                                    phase_margins=np.array([132.1, -8.5]), gain_crossovers=np.array([75.7, 71.1]))
    assert margins.binding("gain") == (0.5, 10.0)          # |log 0.5| < |log 0.25|, |log 4|
    assert margins.binding("phase") == (-8.5, 71.1)
    empty = lin.ExactDelayMargins(*(np.array([]),) * 4)
    for kind in ("gain", "phase"):
        assert all(math.isnan(x) for x in empty.binding(kind)), kind
    # the same rule as ct.stability_margins on a frequency response with several crossovers
    omega = np.logspace(-1, 3, 4000)
    loop = ct.tf([40.0, 40.0], [1.0, 2.0, 100.0, 0.0]) * ct.tf([1.0], [0.01, 1.0])
    frd = ct.frd(loop(1j * omega), omega)
    gms, pms, _, wpcs, wgcs, _ = ct.stability_margins(frd, returnall=True)
    every = lin.ExactDelayMargins(np.asarray(gms), np.asarray(wpcs), np.asarray(pms), np.asarray(wgcs))
    gm, pm, _, wpc, wgc, _ = ct.stability_margins(frd)
    assert every.binding("gain") == pytest.approx((gm, wpc)) and every.binding("phase") == pytest.approx((pm, wgc))


def test_a_margin_beyond_the_pade_range_without_an_exact_loop_is_not_resolved():
    """margins_cli._margin_rows (its docstring): a margin whose crossover lies beyond the Pade range is printed from the
    exact-delay loop when given, else "not resolved" with the Pade value beside it (the depth loop has no exact
    counterpart), and also when the exact loop has no such crossover. Reference: the 40 deg full loop's phase
    margin, read at 734.1 rad/s (omega tau 30.6 > 6; test above); its gain margin, within the range, is printed as
    a number in both cases. Text; review of 2026-12-12."""
    result = lin.cached_analysis(40.0)
    empty = lin.ExactDelayMargins(*(np.array([]),) * 4)
    for exact in (None, empty):
        rows = margins_cli._margin_rows(result.loop, result.gain_margin, result.phase_margin, result.phase_crossover,
                                result.gain_crossover, result.closed_loop_stable, result.trim.transit_time,
                                result.order, exact=exact)
        by_name = {name.strip(): (value, unit) for name, value, unit in rows}
        value, unit = by_name["phase margin"]
        assert value == "not resolved" and "the Pade loop's 93.524 at 734.1 rad/s" in unit, rows
        assert "at (gain crossover)" not in by_name
        assert float(by_name["gain margin"][0].split()[0]) == pytest.approx(result.gain_margin, rel=1e-3)


def test_the_phase_crossover_list_says_whose_they_are_when_the_margin_is_read_exactly(capsys):
    """At 180 deg the full loop's gain margin is read on the exact-delay loop (0.4304 at 182.9 rad/s; the Pade loop's
    0.4291 at 183.2 rad/s, omega tau 7.63 > 6; measured 2026-12-12, docs/linearisation.md); the row listing every
    phase crossover is the Pade loop's (0.4291 among them), so it must not call the margin above one of them, as it
    did until the review of 2026-12-12. Text."""
    assert margins_cli.margins_main(["--cone-angle", "180"]) == 0
    rows = [line for line in capsys.readouterr().out.splitlines() if line.strip().startswith(("gain margin",
                                                                                              "every phase crossover"))]
    full_gain, full_list = rows[-2], rows[-1]
    assert full_gain.split()[2] == "0.4304" and "exact delay" in full_gain, rows
    assert "0.4291 at 183.2" in full_list
    assert "the Pade loop's; the gain margin above is the exact-delay loop's" in full_list


def test_margins_set_linearises_the_vehicle_it_is_given(capsys):
    # reference: the balance of the same vehicle by validation.vehicle.balance_at (x_c = 2.5 m, the 30 deg
    # cone: a fin-borne balance, docs/vehicle.md "Fig. 8"); the printed delta_z*, psi* to their 4 printed
    # decimals, and the printed note that the transom does not plane
    from supercav_fmu.vehicle import Vehicle
    from validation.vehicle import balance_at

    assert margins_cli.margins_main(["--cone-angle", "30", "--set", "x_cg=2.5"]) == 0
    text = capsys.readouterr().out
    expected = balance_at(30.0, vehicle=Vehicle().with_changes(x_cg=2.5))
    assert "vehicle set: x_cg = 2.5" in text.splitlines()[0]
    rows = {line.split()[0]: line.split()[1] for line in text.splitlines()[2:4]}  # after the title and the loop line
    assert rows == {"delta_z*": f"{math.degrees(expected.delta_z):.4f}", "psi*": f"{math.degrees(expected.pitch):.4f}"}
    assert "no planing contact: the fins carry the afterbody" in text


@pytest.mark.parametrize("word, message", [
    ("x_cg=abc", "'abc' is not a valid Real for x_cg"),
    ("cone_angle=40", "is an FMU input"),
    ("x_cg=99", "x_cg = 99.0 is outside the valid range [0, 50] m"),
    ("x_cg=6", "x_cg = 6.0 is outside the valid range [0, 5] m"),
    ("bogus=1", "'bogus' is not an FMU parameter or input"),
    ("rig_mode=true", "rig_mode cannot be changed here"),
])
def test_margins_set_refuses_bad_words(word, message, capsys):
    # reference: exit code 2 and the message naming the word, the value and the valid range
    assert margins_cli.margins_main(["--set", word]) == 2
    assert message in capsys.readouterr().err


def test_margins_set_is_refused_with_the_rig(capsys):
    # reference: argparse's error exit (2) naming where the rig's parameters come from
    with pytest.raises(SystemExit) as stop:
        margins_cli.margins_main(["--rig", "--set", "x_cg=3"])
    assert stop.value.code == 2
    assert "tank_data/rig_assumptions.toml" in capsys.readouterr().err


def test_the_closed_loop_verdict_follows_the_exact_root_count_when_the_pade_poles_miss_roots():
    """margins_cli._closed_loop_verdict (its docstring). Reference, measured by an audit of 2026-12-13 and here: at the
    extrapolated 80 deg balance with Pade order 2 the confirmed Pade poles are all stable while the argument principle
    on the exact-delay characteristic equation resolves 2 closed-loop roots with Re > 0 (exact counts); the verdict
    is then "UNSTABLE" with the count named. At the default order 6 the two agree at 40 deg: "stable", no note."""
    low = lin.cached_analysis(80.0, order=2)
    assert low.closed_loop_stable and low.closed_loop_root_count.resolved and low.closed_loop_root_count.count == 2
    stable, word, note = margins_cli._closed_loop_verdict(low)
    assert (stable, word) == (False, "UNSTABLE") and "counts 2 root(s) with Re > 0" in note and "order 2" in note
    assert margins_cli._closed_loop_verdict(lin.cached_analysis(40.0)) == (True, "stable", "")
