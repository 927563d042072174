"""The strip probe of the planing load (validation/strip_planing.py; docs/rig-runs.md section 19)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from supercav_fmu import planing
from supercav_fmu.checks import ParameterError
from validation import strip_planing as sp

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = pytest.mark.earlier_rig

RADIUS, GAP, SPEED, DENSITY = 0.06, 0.02, 8.5, 1000.0


def test_a_straight_strip_carries_the_transom_law_force_at_the_centroid_of_its_added_mass():
    # Reference: planing.planing_normal_force, model "logvinovich" ([DK03] as in supercav_fmu.planing), at the
    # transom immersion h_T and the incidence alpha = dh/ds of a straight generatrix on a straight wall: the strip
    # load's total is the momentum flux V m(h_T) V alpha past the transom, i.e. that force (1e-12 relative), with
    # and without the no-suction floor (every segment pushes: w is constant, m grows). Its centre of pressure is
    # the centroid of dm/ds, int s dm / m(h_T), computed here by a 20 000-segment sum (tolerance 1 mm).
    alpha = math.radians(2.0)
    stations = np.linspace(0.0, 1.2, 401)
    immersion = np.maximum(alpha * (stations - 0.5), 0.0)
    force = planing.planing_normal_force(immersion[-1], GAP, alpha, RADIUS, SPEED, DENSITY, "logvinovich")
    for suction in (True, False):
        load = sp.strip_load(stations, immersion, GAP, RADIUS, SPEED, DENSITY, suction=suction)
        assert load.total == pytest.approx(force, rel=1e-12)
        assert load.transom_flux == pytest.approx(force, rel=1e-12)
    fine = np.linspace(0.5, 1.2, 20001)
    mass = planing.planing_added_mass_per_length(alpha * (fine - 0.5), GAP, RADIUS, DENSITY)
    centroid = float(np.sum(0.5 * (fine[1:] + fine[:-1]) * np.diff(mass)) / mass[-1])
    assert load.centre_of_pressure == pytest.approx(centroid, abs=1e-3)
    assert 0.5 < load.centre_of_pressure < 1.2


def test_the_no_suction_floor_keeps_the_largest_momentum_where_the_strip_flattens():
    # Reference: the strip load's definition (module docstring). A generatrix entering the wall at 6 deg and
    # flattening to 1 deg (the rig's frustum-then-cylinder profile): the momentum flux V m w (formed here from
    # planing.planing_added_mass_per_length and w = V dh/ds) rises to a peak at the kink and falls there (w drops
    # 6-fold; along the cylinder m(h) then changes slowly, the [DK03] factor is not monotone at depth). The plain
    # strip total is the flux past the transom; floored, the sum of the flux's rises (the floor's definition); both
    # to 1e-12 relative. The floored load is more than 3 times the plain one and lies ahead of the kink, where the
    # plain load's largest suction is.
    stations = np.linspace(0.0, 1.2, 401)
    slope = np.where(stations < 0.36, math.tan(math.radians(6.0)), math.tan(math.radians(1.0)))
    immersion = np.maximum(np.concatenate([[0.0], np.cumsum(slope[1:] * np.diff(stations))]) - 0.006, 0.0)
    mass = planing.planing_added_mass_per_length(immersion, GAP, RADIUS, DENSITY)
    flux = SPEED * mass * SPEED * np.gradient(immersion, stations)
    plain = sp.strip_load(stations, immersion, GAP, RADIUS, SPEED, DENSITY, suction=True)
    floored = sp.strip_load(stations, immersion, GAP, RADIUS, SPEED, DENSITY, suction=False)
    assert plain.total == pytest.approx(flux[-1], rel=1e-12)
    assert floored.total == pytest.approx(np.sum(np.maximum(np.diff(flux), 0.0)), rel=1e-12)
    assert floored.total > 3.0 * plain.total
    assert floored.centre_of_pressure < 0.36
    assert plain.segment_station[np.argmin(plain.segment_force)] == pytest.approx(0.36, abs=0.01)


@pytest.mark.parametrize("kwargs, word", [({"stations": [0.0, 0.5]}, "stations"),
                                          ({"stations": [0.0, 0.6, 0.5]}, "increasing"),
                                          ({"immersion": [0.0, math.nan, 0.0]}, "immersion"),
                                          ({"radius": [0.06, 0.0, 0.06]}, "radius"),
                                          ({"speed": -1.0}, "speed")])
def test_bad_strip_inputs_are_refused_with_their_name(kwargs, word):
    arguments = {"stations": [0.0, 0.5, 1.0], "immersion": [0.0, 0.001, 0.002], "gap": GAP, "radius": RADIUS,
                 "speed": SPEED, "density": DENSITY, **kwargs}
    with pytest.raises(ParameterError, match=word):
        sp.strip_load(**arguments)


def test_the_side_profiles_are_the_body_surface_of_the_five_point_clearance_at_a_rig_trim():
    # Reference: VehicleDynamics.body_wetting (the least clearance round each section, five points) at the rig's
    # 8.5 m/s, 40 deg upper-wall trim: in the pitch plane the least clearance lies on the upper or lower generatrix,
    # so the smaller of the two profiles equals it (measured 0.0; tolerance 1e-9 m) behind the first station.
    from validation import linear

    trim = linear.cached_rig_trim(8.5, 40.0, "upper")
    cavity, _ = trim.dynamics.steady_cavity(trim.state, trim.controls, trim.sigma, trim.spacing)
    profiles = sp.side_profiles(trim.dynamics, trim.state, cavity)
    stations = profiles["upper"].stations[1:]
    wetting = trim.dynamics.body_wetting(trim.state, cavity, stations)
    least = np.minimum(profiles["upper"].clearance, profiles["lower"].clearance)[1:]
    np.testing.assert_allclose(least, wetting.clearance, rtol=0, atol=1e-9)
    # the strips begin where the cavity surrounds the body (its radius is 0 at the cavitator base's edge)
    assert profiles["upper"].immersion[0] == 0.0 and profiles["upper"].gap[0] < 0.0


def test_the_transom_variant_is_the_model_and_the_strips_leave_no_upper_wall_trim_at_40_deg():
    # Reference: linear.rig_trim_point (the report's trim, psi* = -6.939 deg at 8.5 m/s, 40 deg; docs/rig-runs.md
    # section 18): the "transom" variant is the same moment curve, to 1e-9 deg. Measured 2026-12-13 (section 19):
    # with either strip variant no equilibrium with the tail on the upper wall exists in the scan [-15, 10] deg at
    # 8.5 m/s, and none of their equilibria is statically restoring (stiffness > 0 or none found).
    from validation import linear

    transom = sp.probe_case(8.5, 40.0, "transom")
    assert [row["contact"] for row in transom] == ["upper"]
    assert transom[0]["pitch_deg"] == pytest.approx(math.degrees(linear.cached_rig_trim(8.5, 40.0, "upper").pitch),
                                                    abs=1e-9)
    for variant in ("strip", "strip-no-suction"):
        rows = sp.probe_case(8.5, 40.0, variant)
        assert all(row["contact"] != "upper" for row in rows)
        assert all(not row.get("stiffness", math.nan) < 0.0 for row in rows)


def test_inside_the_domain_the_strips_give_the_transom_laws_trim():
    # Reference: the 120 deg lower-wall trim at 7 m/s (psi* = -2.465 deg, frustum dry, docs/rig-runs.md section 18):
    # where only the transom planes the strip load is the transom law's, so the strip variants' restoring
    # lower-wall trim lies near it: within 0.1 deg (measured -2.413 deg, both variants, with the probe's 25 mm
    # stations and one-sided dh/ds over the 0.3 mm deep transom strip; the model's law "strip" gives -2.465 deg
    # exactly, tests/unit/test_planing_strip_model.py).
    from validation import linear

    reference = math.degrees(linear.cached_rig_trim(7.0, 120.0, "lower").pitch)
    for variant in ("strip", "strip-no-suction"):
        restoring = [row for row in sp.probe_case(7.0, 120.0, variant)
                     if row["contact"] == "lower" and row["stiffness"] < 0.0]
        assert len(restoring) == 1
        assert restoring[0]["pitch_deg"] == pytest.approx(reference, abs=0.1)
        assert restoring[0]["frustum_wetted_m"] == 0.0


def test_an_unknown_variant_is_refused():
    from validation import rig

    sim = rig.case_simulation(rig.MapCase(0.0, 8.5, 40.0, 0.0))
    with pytest.raises(ParameterError, match="variant"):
        sp.StripMomentCurve(sim, 0.0, "distributed")


def test_the_command_line_writes_the_table_and_refuses_a_speed_outside_the_tank(tmp_path, capsys):
    # Reference: the tank's towing speeds 7-10 m/s (tank_data/tank_test.toml, paper section 2), checked by
    # linear.check_rig_arguments; a refused value is a usage error (exit 2) naming it, not a traceback.
    import pandas as pd

    out = tmp_path / "strip.csv"
    assert sp.main(["--cones", "40", "--speeds", "8.5", "--variants", "transom", "--csv", str(out)]) == 0
    table = pd.read_csv(out)
    # -7.218 deg since the consistent twin-vortex fit (docs/rig-runs.md section 26; -6.939 deg with k_tv 0.0971)
    assert list(table["contact"]) == ["upper"] and table["pitch_deg"].iloc[0] == pytest.approx(-7.218, abs=1e-3)
    with pytest.raises(SystemExit) as raised:
        sp.main(["--cones", "40", "--speeds", "12", "--variants", "transom"])
    assert raised.value.code == 2
    assert "speed" in capsys.readouterr().err


def test_the_changed_rig_keeps_the_assumed_rules_for_mass_and_inertia():
    # Reference: tank_data/rig_assumptions.toml, mass 15.4 kg (1322 kg/m^3 x 0.01166 m^3) and pitch inertia
    # 1.33 kg m^2 (0.060 m L^2) for the default 120 mm body: the rules reproduce them (0.1 %, 0.2 % against the
    # rounded 1.33); a 100 mm body has the
    # mass of its own volume (10.90 kg, measured) and the inertia ratio 0.060.
    from validation.tank_data import load_rig_assumptions

    rig = load_rig_assumptions()
    default = sp.domain_rig_overrides(rig.pivot_station, rig.body_diameter)
    assert default["mass"] == pytest.approx(rig.mass, rel=1e-3)
    assert default["inertia_y"] == pytest.approx(rig.pitch_inertia_about_pivot, rel=2e-3)  # the file rounds 1.332
    thinner = sp.domain_rig_overrides(0.55, 0.100)
    assert thinner["mass"] == pytest.approx(10.90, abs=0.01) and thinner["planing_model"] == 3
    assert thinner["inertia_y"] / (thinner["mass"] * rig.model_length ** 2) == pytest.approx(0.060)


def test_the_domain_criterion_fails_on_the_default_rig_and_holds_on_the_chosen_one():
    # Reference: docs/rig-runs.md section 20 (measured 2026-12-13, law "strip"): at 8.5 m/s, 40 deg the default rig
    # (pivot 0.60 m, 120 mm) has no restoring trim with the frustum dry; the rig chosen by the stated rule (pivot
    # 0.55 m, 100 mm) has one, on the lower wall at -1.274 deg, -1.093 deg since the consistent twin-vortex fit of
    # section 26 (tolerance 0.01 deg).
    assert sp.in_domain_trims(8.5, 40.0, sp.domain_rig_overrides(0.60, 0.120)) == []
    trims = sp.in_domain_trims(8.5, 40.0, sp.domain_rig_overrides(0.55, 0.100))
    assert len(trims) == 1 and trims[0][1] == "lower"
    assert trims[0][0] == pytest.approx(-1.093, abs=0.01)


def test_the_choice_rule_takes_the_full_row_nearest_the_default():
    # Reference: the rule of nearest_in_domain (stated before the frequencies): grid steps from (0.60 m, 120 mm),
    # ties to the larger diameter, then the pivot further aft; None when no row meets the criterion everywhere.
    rows = [{"pivot_m": p, "diameter_m": d, "cases_in_domain": n}
            for p, d, n in ((0.60, 0.12, 3), (0.55, 0.12, 8), (0.55, 0.10, 9), (0.50, 0.12, 9), (0.45, 0.08, 9))]
    assert (sp.nearest_in_domain(rows)["pivot_m"], sp.nearest_in_domain(rows)["diameter_m"]) == (0.50, 0.12)
    rows[3]["cases_in_domain"] = 8
    assert (sp.nearest_in_domain(rows)["pivot_m"], sp.nearest_in_domain(rows)["diameter_m"]) == (0.55, 0.10)
    assert sp.nearest_in_domain([r for r in rows if r["cases_in_domain"] < 9]) is None


def test_the_in_domain_rigs_pitch_mode_is_a_prediction_below_the_tanks_4_6_hz():
    # Reference: docs/rig-runs.md section 20 (measured 2026-12-13; nothing fitted, the geometry chosen by the stated
    # rule before this number was computed): at 8.5 m/s, 40 deg the linearised pitch mode is 3.168 Hz with p_c frozen
    # (damped) and 2.910 Hz with the gas in equilibrium (growing); re-measured with the consistent twin-vortex fit of
    # section 26: 3.090 and 2.853 Hz; tolerance 1 %. The tank's 4.6 Hz ([P] section 10) lies above both: the model is
    # 33-38 % below it, recorded as a prediction of this assumed rig.
    row, = sp.domain_rig_linear(0.55, 0.100, cones=(40.0,), speeds=(8.5,))
    assert row["frequency_hz"] == pytest.approx(3.090, rel=0.01) and row["stable"]
    assert row["frequency_gas_equilibrium_hz"] == pytest.approx(2.853, rel=0.01)
    assert not row["stable_gas_equilibrium"] and row["damping_gas_equilibrium"] < 0.0


def test_the_default_rig_file_is_the_studys_choice_by_the_earlier_rigs_rules():
    # Reference: validation.strip_planing.domain_rig_overrides(0.55, 0.100), the geometry chosen in docs/rig-runs.md
    # section 20 and the default since section 21: tank_data/rig_assumptions.toml holds its diameter, pivot, mass
    # (10.90 kg, 0.1 %) and pitch inertia about the pivot (I_cg + m d^2, 0.969 kg m^2, 0.1 %), the other entries the
    # earlier default's (rig_assumptions_balanced_120mm.toml, selected for this module); with it
    # selected, the rig's 8.5 m/s, 40 deg lower-wall trim under the default law is -1.263 deg (measured; -1.082 deg
    # since the consistent twin-vortex fit of section 26; 0.01 deg) with the nose frustum dry.
    from validation import linear, tank_data
    from validation.body_wetting import forebody_wetted_length, trim_wetting

    path = tank_data.default_file("rig_assumptions")
    variant, default = tank_data.load_rig_assumptions(path), tank_data.load_rig_assumptions()
    assert not tank_data.is_default_file("rig_assumptions", default.path)  # the earlier rig, as this module selects
    study = sp.domain_rig_overrides(0.55, 0.100)
    assert (variant.body_diameter, variant.pivot_station) == (0.100, 0.55)
    assert variant.mass == pytest.approx(study["mass"], rel=1e-3)
    offset = variant.mass_centre_station - variant.pivot_station
    assert variant.pitch_inertia_about_pivot == pytest.approx(study["inertia_y"] + study["mass"] * offset ** 2,
                                                              rel=1e-3)
    for name in ("model_length", "mass_centre_station", "fin_span", "fin_chord", "fin_station", "towing_speed"):
        assert getattr(variant, name) == getattr(default, name)
    with tank_data.selected_files(rig_assumptions=path):
        trim = linear.rig_trim_point(8.5, 40.0, "lower")
        assert math.degrees(trim.pitch) == pytest.approx(-1.082, abs=0.01)
        assert forebody_wetted_length(trim_wetting(trim)) == 0.0


def test_with_the_cavity_pressure_held_the_in_domain_rig_ricochets_at_120_deg():
    # Reference: docs/rig-runs.md section 20 (measured 2026-12-13; nothing fitted): the in-domain rig (pivot 0.55 m,
    # 100 mm), cavity_pressure_mode 1, 4 s from -4 deg at 8.5 m/s with the 120 deg cone is classified ricochet
    # (validation.regimes.classify_run over the report map's window, 0.5 s to the end) at 1.749 Hz, 1.683 Hz since
    # the consistent twin-vortex fit of section 26 (rig.settled_frequency, spectral, the same window; tolerance 2 %),
    # and from 0 deg
    # at 8.5 m/s with the 40 deg cone lower-wall planing with the frustum dry; with the gas balance (mode 0) the
    # ricochet start stops before 4 s (the pitch-breathing growth).
    ricochet, = sp.domain_rig_runs(cavity_pressure_mode=1, start_pitches=(-4.0,), speeds=(8.5,), cones=(120.0,))
    assert ricochet["regime"] == "ricochet" and not ricochet["stopped"]
    assert ricochet["frequency_hz"] == pytest.approx(1.683, rel=0.02)
    planing, = sp.domain_rig_runs(cavity_pressure_mode=1, start_pitches=(0.0,), speeds=(8.5,), cones=(40.0,))
    assert planing["regime"] == "lower_wall_planing" and planing["forebody_wetted_share"] == 0.0
    gas, = sp.domain_rig_runs(cavity_pressure_mode=0, start_pitches=(-4.0,), speeds=(8.5,), cones=(120.0,))
    assert gas["stopped"] and gas["regime"] == "undetermined"
