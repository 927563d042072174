"""Acceptance tests of the linearised stability of the balanced points (issue 5, part 4).

| verifies | reference | source | tolerance |
|---|---|---|---|
| open loop unstable in depth at every balanced beta_n of Table 3 | "unstable for any beta_n" | paper section 7, Fig. 9 a | a depth mode (|s| < 20 rad/s) with Re > 0 |
| law (16)/(17), k = (2, 5, 10), stabilises the depth modes | Fig. 9 b | paper section 7 | every depth mode Re < 0 |
| depth and planing modes separated | no pole in 12-40 rad/s | the split itself | exact |
| closed loop of law (17) stable in all modes at 40 deg | Fig. 9 b | paper section 7 | every mode Re < 0 (Pade poles confirmed with the exact delay; with the default quasi-steady eq. (9) axis deflection) |
| the 80 deg closed loop has an unstable mode at |s| tau = 7.2 | +1.819 +/- 173.381j 1/s | exact-delay characteristic equation | 1e-3 relative |
| effectiveness changes sign at beta_cr (calibrated: eq. (2)'s sign chosen on this value) | 86.85 deg | paper section 3, eq. (2) | +/- 0.05 deg |
| Pade order converged | order 8 | numerical | 1 % on the rightmost closed-loop pole |
| Nyquist count consistent with the closed-loop poles | Z = N + P | Nyquist criterion | exact |
| margins finite (full loop) | | ct.stability_margins | finite, GM > 0 |
| depth-mode loop reproduces the full depth poles | full closed loop | the model | 10 % of abs(s) |
| depth-loop margins positive, GM = pole-scan boundary | pole scan | ct.stability_margins | 2 % |
| linear response = nonlinear Simulation response | difference of two runs | the model | 2 % height, 10 % pitch |
| with the per-section eq. (9) memory no gains of the (17) structure stabilise continuous planing | finding | docs/linearisation.md | max Re > 0 |
| every linear check states its basis (the report's column) | report.basis_label | the report | exact |
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import control  # pinned in pyproject.toml: a missing install is a collection error, not a skip

from validation import linear as lin

#: Table 3 cone angles [deg] (paper section 6).
CONE_ANGLES = lin.TABLE3_CONE_ANGLES_DEG


def analysis(beta):
    """``lin.cached_analysis(beta)``, which must exist: Table 3 prints a balance at every one of its
    cone angles (paper section 6), and all eight balance in this model. A missing balance is a failure
    (an angle expected not to balance would be listed as ``xfail(strict=True)``)."""
    result = lin.cached_analysis(beta)
    assert result is not None, f"no balance at {beta} deg (Table 3 has one)"
    return result


@pytest.mark.parametrize("beta", CONE_ANGLES)
def test_open_loop_is_unstable_in_depth(beta):
    # reference: paper section 7 ("the motion of the balanced SC-vehicle with the cone cavitators in the
    # planing in the cavity regime is also unstable for any beta_n", Fig. 9 a): a depth mode
    # (|s| < DEPTH_MODE_LIMIT) with Re > 0
    result = analysis(beta)
    assert np.max(result.open_loop_depth_poles.real) > 0.0


@pytest.mark.parametrize("beta", CONE_ANGLES)
def test_law_16_17_stabilises_the_depth_modes(beta):
    # reference: paper section 7, Fig. 9 b: law (17) (beta_n < beta_cr) or (16) with k = (2, 5, 10)
    # holds the depth: every depth mode (|s| < DEPTH_MODE_LIMIT) with Re < 0, and the law is the one
    # the paper prescribes for the side of beta_cr
    result = analysis(beta)
    assert result.trim.stabilizer.law == (17 if beta < 86.85 else 16)
    assert result.closed_loop_depth_poles.size >= 2
    assert np.max(result.closed_loop_depth_poles.real) < 0.0


def test_depth_and_planing_modes_are_separated():
    # reference: the split of DEPTH_MODE_LIMIT = 20 rad/s (validation.linear): no pole, open or closed
    # loop, in 12-40 rad/s at any Table 3 balance, so the split does not cut through a mode family
    assert len(CONE_ANGLES) == 8  # Table 3's columns, every one checked (analysis() fails without a balance)
    for beta in CONE_ANGLES:
        result = analysis(beta)
        for poles in (result.open_loop_poles, result.closed_loop_poles):
            magnitude = np.abs(poles)
            assert not np.any((magnitude > 12.0) & (magnitude < 40.0)), beta


def test_closed_loop_law_17_is_stable_at_40_deg():
    # reference: paper section 7, Fig. 9 b: law (17), k1 = 2, k2 = 5, k3 = 10 holds beta_n = 40 deg;
    # here: every closed-loop mode (the Pade poles confirmed as roots with the exact delay), the fast planing modes included,
    # with Re < 0 (measured: rightmost -2.99 +/- 7.62j 1/s). With the default quasi-steady axis
    # deflection of eq. (9) (cavity_axis_lift = 1); with the per-section memory (0) the fast mode is
    # +30.7 +/- 91.4j 1/s (next test; docs/linearisation.md)
    result = analysis(40.0)
    assert result.trim.stabilizer.law == 17
    assert result.closed_loop_stable


def test_closed_loop_at_80_deg_has_an_unstable_mode_beyond_the_pade_range():
    # reference: the root of the linearised model's characteristic equation with the exact delay
    # exp(-tau s) (lin.delay_root; no Pade approximation), +1.819 +/- 173.381j 1/s (measured 2026-12-12),
    # |s| tau = 7.2 > 6; the Pade poles of orders 6 and 8 agree with it within 0.1 % of |s|. Until
    # 2026-12-12 the verdict counted only the poles with |s| tau <= 6 and called the 80 deg closed loop
    # stable. Tolerance: 1e-3 relative on the root; the verdict exact.
    result = analysis(80.0)
    unstable = result.closed_loop_roots[(result.closed_loop_roots.real > 0.0) & (result.closed_loop_roots.imag > 0)]
    assert unstable.size == 1
    assert unstable[0] == pytest.approx(1.819 + 173.381j, rel=1e-3)
    assert abs(unstable[0]) * result.trim.transit_time > lin.DEFAULT_PADE_ORDER
    for order in (lin.DEFAULT_PADE_ORDER, lin.DEFAULT_PADE_ORDER + 2):
        poles = control.poles(lin.closed_loop(lin.longitudinal_system(result.trim, order, result.jacobians),
                                              result.gain))
        assert np.min(np.abs(poles - unstable[0])) <= 1e-3 * abs(unstable[0]), order
    assert not result.closed_loop_stable


def test_control_effectiveness_changes_sign_at_beta_cr():
    # reference: beta_cr = 86.85 deg, root of c_y0^delta of eq. (2), paper section 3; tolerance 0.05 deg.
    # Calibrated, not predicted: with the cavity frozen only the cavitator's lift answers delta_z, so both roots
    # are the root of the model's c_y0^delta, whose cubic term's sign was chosen on Table 1 and on this 86.85 deg
    # (docs/physics-cavitator.md section 2; the report's linear/effectiveness_root/* are tagged calibrated,
    # validation.linear.EFFECTIVENESS_BASIS); it checks the linearisation's sign change, not the paper's value.
    trim = lin.cached_trim(40.0)
    grid = np.radians(np.arange(80.0, 94.0 + 1e-9, 0.5))
    moment, force = lin.control_effectiveness(grid, trim)
    assert np.sign(moment[0]) != np.sign(moment[-1])
    assert math.degrees(lin.effectiveness_root(grid, moment)) == pytest.approx(86.85, abs=0.05)
    assert math.degrees(lin.effectiveness_root(grid, force)) == pytest.approx(86.85, abs=0.05)


def test_pade_order_is_converged():
    # reference: Pade order DEFAULT_PADE_ORDER + 2; tolerance 1 % relative on the rightmost open- and
    # closed-loop poles at 40 deg
    trim = lin.cached_trim(40.0)
    table = lin.pade_convergence(trim, orders=(lin.DEFAULT_PADE_ORDER, lin.DEFAULT_PADE_ORDER + 2),
                                 jacobians=analysis(40.0).jacobians)
    for column in ("open_loop_max_real [1/s]", "closed_loop_max_real [1/s]"):
        low, high = table[column]
        assert low == pytest.approx(high, rel=0.01)


@pytest.mark.parametrize("beta", [40.0, 180.0])
def test_nyquist_count_agrees_with_the_closed_loop_poles(beta):
    # reference: Nyquist criterion Z = N + P (closed-loop RHP poles = clockwise encirclements of -1 +
    # open-loop RHP poles); exact integer agreement
    result = analysis(beta)
    response = control.nyquist_response(result.loop, omega_limits=[1e-3, 1e4], omega_num=4000,
                                        warn_encirclements=False, warn_nyquist=False)
    open_rhp = int(np.sum(control.poles(result.loop).real > 0.0))
    closed_rhp = int(np.sum(result.closed_loop_poles.real > 0.0))
    assert closed_rhp == response.count + open_rhp


def test_margins_are_finite():
    # reference: ct.stability_margins of the full loop broken at delta_z (law 17, 40 deg): finite numbers,
    # gain margin > 0. PM > 0 is not required: the open loop has right-half-plane poles (3, measured
    # 2026-12-12; GM = 0.087 is a lower margin, PM = 93.5 deg), so the margins' signs are no stability
    # criterion; the closed loop's stability is test_closed_loop_law_17_is_stable_at_40_deg's
    result = analysis(40.0)
    assert math.isfinite(result.gain_margin) and result.gain_margin > 0.0
    assert math.isfinite(result.phase_margin)
    assert result.gain_crossover > 0.0 and result.phase_crossover > 0.0


@pytest.mark.parametrize("beta", CONE_ANGLES)
def test_depth_mode_loop_reproduces_the_full_depth_poles(beta):
    # reference: the depth modes (|s| < 20 rad/s) of the full closed loop (all Pade and planing states);
    # tolerance 10 % of |s| for the residualised depth-mode loop (measured <= 6 %)
    result = analysis(beta)
    reduced = np.sort_complex(result.depth_closed_loop_poles)
    full = np.sort_complex(result.closed_loop_depth_poles)
    assert reduced.shape == full.shape
    assert np.max(np.abs(reduced - full) / np.abs(full)) < 0.10


@pytest.mark.parametrize("beta", [40.0, 180.0])
def test_depth_loop_margins_are_positive_and_agree_with_a_pole_scan(beta):
    # reference: the stable loop (depth modes, law 17 at 40 deg, law 16 at 180 deg): ct.stability_margins
    # gives a finite positive (lower) gain margin equal, within 2 % (the scan's grid), to the smallest
    # stable gain factor of a direct scan of the closed-loop poles, and a positive phase margin
    # (infinite at 40 deg: |L| > 1 at every frequency, no gain crossover)
    result = analysis(beta)
    assert np.max(result.depth_closed_loop_poles.real) < 0.0
    low, high = result.depth_stable_gains
    assert math.isfinite(result.depth_gain_margin) and result.depth_gain_margin > 0.0
    assert result.depth_gain_margin == pytest.approx(low, rel=0.02)
    assert low < 1.0 < high
    assert result.depth_phase_margin > 0.0


def test_linear_response_matches_the_nonlinear_simulation():
    # reference: the nonlinear model itself - the difference of two Simulation runs from the 40 deg
    # balance (true unsteady Logvinovich cavity, RK4 with h = 0.25 ms, p_c frozen at the trim), one with
    # dpsi/dt raised by 0.01 rad/s, over 0.06 s, delta_z held at delta_z*. Tolerance: max deviation
    # 2 % of the peak height response and 10 % of the peak pitch response (measured 0.53 % and 2.2 %;
    # the remainder shrinks with the step: it is the simulation's O(h) drift from the trim,
    # docs/linearisation.md).
    frame = lin.perturbation_response(40.0, pitch_rate_perturbation=0.01, duration=0.06,
                                      internal_step=lin.PERTURBATION_STEP)
    assert frame["base planing_force [N]"].min() > 0.0  # the linearisation holds only in contact
    for quantity, unit, tolerance in (("height", "m", 0.02), ("pitch", "rad", 0.10)):
        nonlinear = frame[f"nonlinear {quantity} [{unit}]"].to_numpy()
        linear = frame[f"linear {quantity} [{unit}]"].to_numpy()
        assert np.max(np.abs(nonlinear - linear)) <= tolerance * np.max(np.abs(nonlinear)), quantity


def test_with_the_per_section_axis_memory_no_gains_of_the_law_17_structure_stabilise_planing():
    # reference: the finding of docs/linearisation.md - with cavity_axis_lift = 0 (the lift at each
    # section's birth bends its axis, eq. (9), so the law's action reaches the transom one transit time
    # later), over k1, k2, k3 in {0, 0.5, 1, 2, 5, 10, 20, 50} no law of the (17) structure moves the
    # delay-planing mode into the left half-plane at 40 deg (best measured +0.55 1/s). This test documents
    # the finding; it fails (as it should) if a model change makes one stable.
    trim = lin.trim_point(40.0, {"cavity_axis_lift": 0})
    study = lin.gain_study(trim)
    assert study["closed_loop_max_real [1/s]"].min() > 0.0


def test_every_linear_check_states_its_basis(tmp_path):
    """The report's basis column (report.basis_label: calibrated / predicted / verification) is stated for every
    check of the linear part; the 80 and 90 deg closed loops, not reproduced, read "—" (new-user review,
    2026-12-12): they are predictions (no parameter is fitted on a linear result). The root-count checks (a
    count of mismatches that must be 0) state their criterion. Exact."""
    from validation import report

    checks = lin.run(tmp_path)
    # the part's disagreements are the documented ones (validation.known_disagreements; fresh clone of 8168a9b,
    # 2026-12-14: 67 pass, 11 not reproduced, 3 failures, the rig's pitch mode against 4.6 Hz)
    from collections import Counter
    from dataclasses import asdict

    assert [check.id for check in checks if report.undocumented_claim(asdict(check))] == []
    assert Counter(report.check_outcome(asdict(check)) for check in checks) == {
        report.OUTCOME_PASS: 67, report.OUTCOME_NOT_REPRODUCED: 11, report.OUTCOME_FAIL: 3}
    bases = {check.id: report.basis_label(check.note) for check in checks}
    assert all(bases.values()), [check_id for check_id, basis in bases.items() if not basis]
    for beta in ("80", "90"):
        check = next(c for c in checks if c.id == f"linear/closed_loop_all_modes_stable/{beta}")
        assert report.note_tag(check.note) == "not reproduced" and bases[check.id] == "predicted"
    # The section 7 verdicts with the model's gas balance linearised (docs/linearisation.md section 8, measured
    # 2026-12-13: open-loop depth mode +1.124 ... +0.022 1/s, closed loop stable at every Table 3 balance): one
    # pair of checks per balance, all passing, the poles in the note.
    by_id = {check.id: check for check in checks}
    for beta in ("30", "40", "60", "80", "90", "120", "150", "180"):
        for kind in ("depth_mode_open_loop_unstable", "depth_mode_closed_loop_stable"):
            check = by_id[f"linear/gas_balance/{kind}/{beta}"]
            assert check.status == "pass" and "gas balance linearised" in check.note, check
    counts = [c for c in checks if c.id.startswith("linear/unstable_root_count/")]
    assert len(counts) == 2 and all(c.criterion.startswith("0 cases where the two counts differ") for c in counts)
