"""Acceptance: the vehicle results of the paper, sections 6-8 (Table 3, Figs. 9-11).

Source of every reference: Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles
with cone cavitators" (shared/seed). Case: the section 5 calculation model (L = 5 m, D_b = 340 mm,
m = 600 kg, x_c = 3 m, I_y = 900 kg m^2, V = 120 m/s, H = 10 m, 70 mm equivalent disk,
Q_in = 72.125 l/s). Tolerances: issue 3 (psi* 5 %, delta_z* 10 %, surface distance 10 %).
Nothing in the model is fitted on these numbers: every comparison is a prediction. The assumed fin
size of the section 5 vehicle was chosen after a sensitivity sweep of the section 7-8 runs (the
smallest span at which they stop depending on it; docs/vehicle.md "The fins"), which is disclosed there.

Known disagreements are marked ``xfail(strict=True, raises=AssertionError)`` (a crash is no known disagreement) with the measured value and the reason, so
that a change which makes them pass is noticed (docs/vehicle.md).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from validation import paper_reference as ref
from validation import vehicle

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def table3():
    return vehicle.table3_frame().set_index("cone_angle [deg]")


# ----------------------------------------------------------------------------------------------
# Table 3 (section 6)
# ----------------------------------------------------------------------------------------------
#: 80 and 90 deg need |delta_z*| > 20 deg, beyond eq. (1)'s validity: the model extrapolates eq. (1) there,
#: as the paper's own Table 3 does (docs/vehicle.md, Table 3). Measured 2026-12-12: delta_z* 24.66 / -64.95 deg
#: (-0.13 % / -0.23 %), psi* 0.4446 / 0.4400 deg (-3.4 % / -4.8 %: close to the 5 % edge).
_EXTRAPOLATED = {80.0: "80-eq1-extrapolated", 90.0: "90-eq1-extrapolated"}
_PSI_SLOPE = ("the model's psi* falls with beta_n faster than the paper's (+0.7 % at 30 deg, -4.3 % at 120 deg); "
              "docs/vehicle.md 'Table 3 and the inflow angle'")


@pytest.mark.parametrize("beta", [30.0, 40.0, 60.0,
                                  *(pytest.param(beta, id=label) for beta, label in _EXTRAPOLATED.items()),
                                  120.0,
                                  pytest.param(150.0, marks=pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
                                      "measured 0.3638 deg against 0.3891 deg (-6.5 %): " + _PSI_SLOPE))),
                                  pytest.param(180.0, marks=pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
                                      "measured 0.3480 deg against 0.3725 deg (-6.6 %): " + _PSI_SLOPE)))])
def test_table3_pitch_within_5_percent(table3, beta):
    """psi*(beta_n), Table 3, within 5 % relative. At 80 and 90 deg the comparison holds beyond eq. (1)'s
    validity (|delta_z*| > 20 deg), as the paper's own table does; measured 2026-12-12: -3.4 % (80 deg),
    -4.8 % (90 deg, close to the edge)."""
    reference = ref.TABLE3_PSI_DEG[beta].value
    assert table3.loc[beta, "psi* [deg]"] == pytest.approx(reference, rel=0.05)


@pytest.mark.parametrize("beta", [
    30.0, 40.0, 60.0, *(pytest.param(beta, id=label) for beta, label in _EXTRAPOLATED.items()), 120.0, 150.0,
    pytest.param(180.0, marks=pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
        "measured -6.41 deg against -5.77 deg (+11 %): Table 3's disk column is inconsistent with its cone "
        "columns under one inflow-angle convention, docs/vehicle.md 'Table 3 and the inflow angle'"))),
])
def test_table3_rotary_angle_within_10_percent(table3, beta):
    """delta_z*(beta_n), Table 3, within 10 % relative. At 80 and 90 deg beyond eq. (1)'s validity, as in the
    paper's table; measured 2026-12-12: -0.13 % (80 deg), -0.23 % (90 deg)."""
    reference = ref.TABLE3_DELTA_Z_DEG[beta].value
    assert table3.loc[beta, "delta_z* [deg]"] == pytest.approx(reference, rel=0.10)


def test_table3_discontinuity_across_beta_cr(table3):
    """Table 3: delta_z* > 0 at 80 deg, < 0 at 90 deg, both large (|delta| > 15 deg) - the jump across
    beta_cr = 86.85 deg; near beta_cr no balance exists (section 6)."""
    assert table3.loc[80.0, "delta_z* [deg]"] > 15.0
    assert table3.loc[90.0, "delta_z* [deg]"] < -15.0
    from supercav_fmu.balancing import BalanceError

    with pytest.raises(BalanceError, match="beta_cr"):
        vehicle.balance_at(86.0)


# ----------------------------------------------------------------------------------------------
# Fig. 9 (section 7)
# ----------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def stabilised_run():
    """Law (17) at 40 deg from the balance with the Fig. 9 pitch-rate seed (the Fig. 9 b run)."""
    return vehicle.run_case(40.0, autopilot=True, pitch_rate_seed=vehicle.FIG9_PITCH_RATE_SEED)


def assert_law_holds_depth(beta, closed_loop, law):
    """``closed_loop`` (law (16)/(17) from the seeded balance) holds depth and the open loop does not.

    Both runs start from the balance at ``beta`` with the same pitch-rate seed
    (vehicle.FIG9_PITCH_RATE_SEED, 0.01 rad/s), 500 m. The stabilised max |H - H0| must be below
    vehicle.CLOSED_LOOP_LIMIT (0.01 m; the report's fig9/closed_loop_depth_error/<beta>), and the open-loop
    one above vehicle.OPEN_LOOP_GROWTH_FACTOR (10) x it (the ratio of fig9/open_loop_depth_change/<beta>).
    """
    open_loop = vehicle.run_case(beta, autopilot=False, pitch_rate_seed=vehicle.FIG9_PITCH_RATE_SEED)
    assert closed_loop.event is None, closed_loop.reason
    assert closed_loop.frame["distance [m]"].iloc[-1] >= 499.0
    assert closed_loop.simulation.law == law
    held, free = vehicle.depth_change(closed_loop), vehicle.depth_change(open_loop)
    assert held < vehicle.CLOSED_LOOP_LIMIT, f"law ({law}): {held:.5f} m"
    assert free > vehicle.OPEN_LOOP_GROWTH_FACTOR * held, f"law ({law}): {held:.5f} m, open loop {free:.5f} m"


def test_without_stabilisation_the_balanced_motion_diverges():
    """Section 7 / Fig. 9 a (the paper's case, beta_n = 40 deg): without stabilisation the balanced motion
    is unstable in depth. Both Fig. 9 runs start from the balance with the same pitch-rate seed
    (validation.vehicle.FIG9_PITCH_RATE_SEED, 0.01 rad/s; a balance is an equilibrium to round-off): over
    500 m the open-loop depth error must exceed 10 x the law (17) run's and still grow: over the last 100 m
    at least 1.5 x the 100 m before. 60 and 180 deg: the report's checks (fig9/open_loop_depth_change/<beta>);
    the instability of every cone angle is the linearisation's check (tests/acceptance/test_linear_stability.py).
    The runs are made at validation.vehicle.STABILITY_INTERNAL_STEP (0.1 ms). Until 2026-12-14 they were made at
    1 ms and this test was a strict xfail: 38 mm, growth 0.96 per 100 m, a step artefact of the open loop's
    tail-slap phase (measured 2026-12-14: 38 / 95 / 153 / 217 / 250 mm at 1 / 0.5 / 0.25 / 0.1 / 0.05 ms;
    at 0.1 ms 217 mm against 0.27 mm with law (17), growth 3.24)."""
    open_loop, closed_loop = vehicle.fig9_runs(cone_angles=(40.0,))
    assert open_loop[40.0].simulation.settings.internal_step == vehicle.STABILITY_INTERNAL_STEP
    run = open_loop[40.0]
    assert run.event is None, run.reason
    assert vehicle.depth_change(run) > vehicle.OPEN_LOOP_GROWTH_FACTOR * vehicle.depth_change(closed_loop[40.0])
    assert vehicle.depth_error_growth(run) >= vehicle.OPEN_LOOP_GROWTH_PER_100M
    checks = {check.id: check for check in vehicle.fig9_checks(open_loop, closed_loop)}
    assert checks["fig9/open_loop_depth_change/40"].status == "pass"
    assert checks["fig9/closed_loop_depth_error/40"].status == "pass"


@pytest.mark.parametrize("beta, tolerance", [(60.0, 0.03), (180.0, 0.10), (40.0, 0.03)])
def test_open_loop_amplitude_at_the_default_step(beta, tolerance):
    """Fig. 9 a's open loop at the FMU's default internal step (1 ms) against the report's 0.1 ms
    (vehicle.STABILITY_INTERNAL_STEP): max |H - H0| over 500 m from the seeded balance within ``tolerance``
    (relative). Until 2026-12-14 the RK4 stages saw the cavity snapshot moved with the cavitator and a new section
    took the lift of the step's start; measured then, 1 ms against 0.1 ms: 69 / 732 mm at 60 deg, 116 / 1477 mm for
    the disk, 38 / 217 mm at 40 deg (-82 to -92 %). With the stages against the sections aged to their instant and
    the new section's lift at the step's end (measured 2026-12-14): 763 / 798 mm (-4.4 %), 1479 / 1464 mm (+1.0 %),
    184 / 274 mm (-33 %; the 40 deg tail-slap converges at first order, the limit about 285 mm: docs/vehicle.md "The
    step of the section 7 runs"). Tolerances set after those measurements: 10 %, and 40 % at 40 deg. With the
    mid-step p_c of c642799 (re-measured 2026-12-14): 763.9 / 797.6 mm (-4.2 %), 1486.2 / 1463.8 mm (+1.5 %),
    186.1 / 274.6 mm (-32 %). With the stages' own eq. (9) axis lift (the default "current" axis lift bent by the
    stage state's cavitator lift, not held at the step start's; measured 2026-12-14): 795.5 / 801.0 mm (-0.7 %),
    1348.5 / 1460.4 mm (-7.7 %), 281.0 / 284.5 mm (-1.2 %); the tolerances at 40 and 60 deg then tightened to 3 %
    (the held lift gives -32 % and -4.2 %). The disk's run is not in the asymptotic range at 1 ms: 1487.5 mm at
    0.8 ms, 1447.6 mm at 0.5 ms (its depth at 300 m: -194 / -259 / -223 mm at 1 / 0.8 / 0.5 ms, -230 at 0.1 ms)."""
    fine = vehicle.fig9_runs(cone_angles=(beta,), loops=(False,))[0][beta]
    coarse = vehicle.run_case(beta, autopilot=False, internal_step=1e-3, pitch_rate_seed=vehicle.FIG9_PITCH_RATE_SEED)
    assert fine.simulation.settings.internal_step == vehicle.STABILITY_INTERNAL_STEP
    assert fine.event is None and coarse.event is None, (fine.reason, coarse.reason)
    reference = vehicle.depth_change(fine)
    assert vehicle.depth_change(coarse) == pytest.approx(reference, rel=tolerance)


@pytest.mark.parametrize("beta", vehicle.DEPARTURE_CONE_ANGLES)
def test_without_stabilisation_every_cone_angle_leaves_the_balanced_depth(beta):
    """Section 7: "the motion of the balanced SC-vehicle with the cone cavitators ... is also unstable for
    any beta_n". Reference: |H - H0| > 1.0 m (10 % of H = 10 m, 100 times the 0.01 m band the stabilised
    runs keep) within 1500 m of open-loop flight from the balance with the 0.01 rad/s pitch-rate seed, for
    every Table 3 cone angle with a defined law (30, 40, 60, 120, 150, 180 deg). The horizon is beyond
    Fig. 9 a's 500 m (that figure's check is the test above; a strict xfail until 2026-12-14) and was set after the
    500 m runs were seen (docs/vehicle.md). Measured 2026-12-12 (h = 1 ms): the 1 m band is left at 959 m (30 deg),
    962 m (40), 986 m (60), 630 m (120), 771 m (150), 1008 m (disk). Leaving counts while the error still grows by
    Fig. 9 a's 1.5 x per 100 m (vehicle.OPEN_LOOP_GROWTH_PER_100M; since an audit of 2026-12-13, measured then:
    2.64, 2.12, 1.58, 1.81, 2.17, 2.02 x over the last 100 m), so a drift of the balance does not count as the
    instability.
    Since 2026-12-14 at vehicle.STABILITY_INTERNAL_STEP (0.1 ms), measured then: 560, 686, 541, 507, 451, 439 m,
    growth 2.73, 2.15, 2.25, 1.92, 2.02, 2.29."""
    run = vehicle.departure_runs(cone_angles=(beta,))[beta]
    assert run.event in (None, *vehicle.DIVERGENCE_EVENTS), run.reason
    where = vehicle.departure_distance(run)
    assert not math.isnan(where), f"|H - H0| stayed below 1 m: {vehicle.depth_change(run):.3f} m over 1500 m"
    assert where <= vehicle.DEPARTURE_DISTANCE
    assert run.event in vehicle.DIVERGENCE_EVENTS or vehicle.depth_error_growth(run) >= vehicle.OPEN_LOOP_GROWTH_PER_100M


def test_law_17_holds_depth_over_500_m(stabilised_run):
    """Section 7 / Fig. 9 b: law (17), k = (2, 5, 10), beta_n = 40 deg holds depth over s = 500 m.
    Reference: the open-loop run from the same seeded balance (Fig. 9 a). The run reaches 500 m without
    an event and its max |H - H0| is < 0.01 m (0.002 L), the open loop's > 10 x it.
    Measured 2026-12-12 (h = 1 ms): 0.25 mm with law (17), 38 mm open loop (ratio 0.0066). Both bounds were
    set after seeing these values; the earlier 0.25 m band was kept by the open loop too (0.054 m from
    the unseeded balance, 0.038 m from the seeded one), so it could not fail with the law switched off."""
    assert_law_holds_depth(40.0, stabilised_run, 17)


@pytest.fixture(scope="module")
def stabilised_run_half_step():
    return vehicle.run_case(40.0, autopilot=True, internal_step=0.5 * vehicle.INTERNAL_STEP,
                            pitch_rate_seed=vehicle.FIG9_PITCH_RATE_SEED)


def test_stabilised_run_converges_with_the_step(stabilised_run, stabilised_run_half_step):
    """Issue 3, results converge: halving the step (1 ms -> 0.5 ms; the cavity section spacing halves with
    it) changes the depth response H(s) - H0 of the seeded stabilised 500 m run by at most 20 % of its
    largest value (compared at the coarse run's distances), and its mean pitch (the balance psi*, which
    depends on the section spacing) by less than 1 %. Tolerances from the review of 2026-12-12, kept after
    measuring on 2026-12-12: depth difference 1.1e-5 m against an excursion of 2.5e-4 m (4.6 %); mean pitch
    -0.002 %. The section 8 distances: test_surface_distance_converges_with_the_step."""
    coarse, fine = stabilised_run.frame, stabilised_run_half_step.frame
    dz_coarse = coarse["depth [m]"] - coarse["depth [m]"].iloc[0]
    dz_fine = (np.interp(coarse["distance [m]"], fine["distance [m]"], fine["depth [m]"])
               - fine["depth [m]"].iloc[0])
    assert np.max(np.abs(dz_coarse - dz_fine)) <= 0.2 * np.max(np.abs(dz_coarse))
    assert coarse["pitch [deg]"].mean() == pytest.approx(fine["pitch [deg]"].mean(), rel=0.01)


# ----------------------------------------------------------------------------------------------
# Fig. 10 (section 8): delta-control in depth
# ----------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def depth_runs():
    return vehicle.fig10_runs()


@pytest.mark.parametrize("beta", [pytest.param(40.0, marks=pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "not reproduced: measured 286.4 m against 416 m (-31 %; the cavitator's surface event, 290.4 m by the mass "
    "centre's); the model's 40 deg cone climbs faster than the paper's, whatever the fin span from 0.24 to 0.30 m "
    "(289-292 m by the mass centre) and with either eq. (9) axis memory; Table 3's own lift slopes with the "
    "section 8 rotary angles imply s40 / s60 = 0.65 against the printed 416 / 474 = 0.88 (model 0.63); "
    "docs/vehicle.md 'The fins' and 'What the simulation shows'"))), 60.0])
def test_surface_distance_of_delta_control(depth_runs, beta):
    """Section 8: beta_n = 40 deg, delta_z = 1.2 deg reaches the surface after 416 m; 60 deg, 4.3 deg after
    474 m; within 10 %. The model's distance is the mass centre's at the 'surface' event, the first of the
    cavitator and the mass centre to reach the surface (the cavitator here; measured 2026-12-13: 454.4 m at
    60 deg)."""
    reference = vehicle.FIG10_CASES[beta][1].value
    assert depth_runs[beta].surface_distance == pytest.approx(reference, rel=0.10)


def test_surface_distance_converges_with_the_step(depth_runs):
    """Issue 3, results converge: halving the step (1 ms -> 0.5 ms) changes the section 8 distances to the
    surface by less than 1 %."""
    fine = vehicle.fig10_runs(internal_step=0.5 * vehicle.INTERNAL_STEP)
    for beta, run in depth_runs.items():
        assert run.event == "surface" and fine[beta].event == "surface", (run.reason, fine[beta].reason)
        assert fine[beta].surface_distance == pytest.approx(run.surface_distance, rel=0.01)


@pytest.mark.parametrize("beta", [40.0, 60.0])
def test_delta_control_climbs(depth_runs, beta):
    """Section 8, Fig. 10 (qualitative): the increased rotary angle makes the vehicle climb: its depth
    after the run is at least 1.5 m less than at the start."""
    frame = depth_runs[beta].frame
    assert frame["depth [m]"].iloc[-1] < frame["depth [m]"].iloc[0] - 1.5


# ----------------------------------------------------------------------------------------------
# Fig. 11 (section 8): course manoeuvre
# ----------------------------------------------------------------------------------------------
def test_course_manoeuvre_order():
    """Section 8, Figs. 10-11: the 40 deg cone turns more than the 60 deg cone, which turns more than the
    equivalent disk, at the same delta_y with depth stabilisation on; each run completes 500 m (measured at
    delta_y = 0.3 deg: 25.5, 6.4, 4.0 m; with the per-section eq. (9) memory the disk leaves its cavity at
    298 m in a lateral ricochet, docs/vehicle.md)."""
    runs = vehicle.fig11_runs()
    offsets = {beta: abs(run.frame["lateral_offset [m]"].iloc[-1]) for beta, run in runs.items()}
    assert offsets[40.0] > offsets[60.0] > offsets[180.0] > 0.0
    for run in runs.values():
        assert np.all(np.isfinite(run.frame["depth [m]"]))
        assert run.event is None, run.reason
        assert math.isclose(run.frame["distance [m]"].iloc[-1], 500.0, abs_tol=1.0)


@pytest.mark.parametrize("beta", [120.0, 150.0, 180.0])
def test_law_16_holds_depth_of_blunt_cavitators(beta):
    """Section 7: 'the stabilization algorithm (16) is applicable for the cone cavitators when
    beta_cr < beta_n < 180 deg' (and for the disk, [26]): with law (16), k = (2, 5, 10), from the seeded
    balance, the run reaches 500 m without an event and its max |H - H0| is < 0.01 m, the open-loop run's
    from the same start > 10 x it (the Fig. 9 b criterion, test_law_17_holds_depth_over_500_m).
    Measured 2026-12-12 (h = 1 ms), law (16) / open loop: 1.03 / 435 mm (120 deg), 0.83 / 108 mm (150),
    0.76 / 116 mm (disk); the bounds were set after seeing these values (the earlier 0.25 m band was kept
    by the open loop too: 0.125, 0.056, 0.075 m from the unseeded balance)."""
    run = vehicle.run_case(beta, autopilot=True, pitch_rate_seed=vehicle.FIG9_PITCH_RATE_SEED)
    assert_law_holds_depth(beta, run, 16)
