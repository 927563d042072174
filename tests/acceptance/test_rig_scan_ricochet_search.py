"""docs/rig-runs.md section 15 by validation.rig_scan: the search for a ricochet over the rig's unknowns.

Reference: [P] section 10 records a ricochet at 4.6 Hz on the tank rig. Section 15's scan (181 runs, rerun
with ``python -m validation.rig_scan``, 84 s) found none under the report's rule and slow wall-to-wall cycles
under the longer rule; these tests rerun two of its families (30 runs, about 17 s) and the four gas-balance
runs with the most changes, and hold the documented numbers: verdicts exactly, frequencies to 0.01 Hz
(measured 2026-12-12 with the module, h = 1 ms; the documented values have two decimals), restitution medians
to 0.01. The numbers of the two tests below whose values moved (test_slow_cycles_with_pc_held_are_ricochets_only_by_
the_long_rule, test_gas_balance_best_runs_make_three_changes; neither fails) were re-measured on 2026-12-13 with the consistent
twin-vortex constant k_tv 0.0735 (docs/rig-runs.md section 26; whole scan rerun, 181 runs, 77 s); each test gives the
values of k_tv 0.0971, which are section 15's.
"""

from __future__ import annotations

import pandas as pd
import pytest

from validation import regimes as rg
from validation import rig_scan
from validation.tank_data import load_tank_test

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = pytest.mark.earlier_rig

#: [P] section 10's ricochet frequency from tank_data [Hz] (4.6).
TANK_HZ = load_tank_test().regime(rg.RICOCHET).frequency.value


@pytest.fixture(scope="module")
def cycle_family():
    return rig_scan.scan_table(rig_scan.scan_cases(["cycle: inertia x pivot"]))


@pytest.fixture(scope="module")
def adapter_family():
    return rig_scan.scan_table(rig_scan.scan_cases(["adapters x speeds"]))


def test_no_ricochet_by_the_reports_rule(cycle_family, adapter_family):
    """Under the report's rule (>= 4 lower/upper changes in 0.5-1 s) no run of either family is a ricochet;
    over the settled part of the 1 s runs at most 2 changes are made."""
    both = pd.concat([cycle_family, adapter_family])
    assert not (both["regime_1s"] == rg.RICOCHET).any()
    assert int(adapter_family["changes_settled"].max()) == 2


def test_slow_cycles_with_pc_held_are_ricochets_only_by_the_long_rule(cycle_family):
    """p_c held, 10 m/s, 0 deg adapter, psi0 +2 deg, 2 s: over 0.5-2 s the classifier names a ricochet at the pivot
    0.6 m with I = 1.33 and 0.8 kg m^2, at 2.07 and 1.89 Hz (section 15: the swing frequency barely moves with the
    inertia; here -9 % for -40 % of I, where 1/sqrt(I) would give +29 %), and nowhere else in the family; both more
    than 50 % below the tank's 4.6 Hz ([P] section 10). Re-measured with k_tv 0.0735; with k_tv 0.0971 the same two
    cases at 2.14 and 2.07 Hz. Re-measured 2026-12-14 with the time loop of stage-aged sections (docs/vehicle.md "The
    step of the section 7 runs"): the same two cases, at 2.10 and 1.95 Hz (-7 % for -40 % of I); and again with the
    stages' own eq. (9) axis lift: 2.10 and 1.96 Hz (-7 %)."""
    ricochets = cycle_family[cycle_family["regime_long"] == rg.RICOCHET]
    found = {(row.pivot_station_m, row.pivot_inertia_kg_m2): row.frequency_Hz for row in ricochets.itertuples()}
    assert set(found) == {(0.6, 1.33), (0.6, 0.8)}
    assert found[(0.6, 1.33)] == pytest.approx(2.10, abs=0.01)
    assert found[(0.6, 0.8)] == pytest.approx(1.96, abs=0.01)
    assert TANK_HZ == pytest.approx(4.6)
    assert max(found.values()) < 0.5 * TANK_HZ


def test_gas_balance_best_runs_make_three_changes():
    """The gas-balance runs with the scan's most changes (3: the 60 deg cone at 8.5 and 10 m/s, the 120 deg cone at
    10 m/s) make 3 changes, none is a ricochet, each is stopped by the model before its 2 s. (That no other
    gas-balance run of the scan makes more is the whole scan's result, `python -m validation.rig_scan`, not rerun
    here: with k_tv 0.0735 on 2026-12-13, 3 runs with 3 changes, 9 with 2, 17 with 1, 50 with 0.)

    Moved on 2026-12-13 with the consistent k_tv 0.0735 (docs/rig-runs.md section 26): with k_tv 0.0971 the best
    runs were the four section 15 names (planing law 2 at 8.5 m/s and +7.5 deg, 30 mm fins at 10 m/s, the 60 deg cone
    at 8.5 m/s, the 120 deg cone at 10 m/s), 3 changes each. With 0.0735 the first two make 2 and 1 changes, and the
    60 deg cone at 10 m/s (then fewer) makes 3. The claim is kept on the new best runs: the model's gas balance
    stops short of the 4 changes of a ricochet, and stops the run."""
    cases = [rig_scan.ScanCase("rate factor, cones", 2.0, 8.5, cone_angle_deg=60.0, cavity_pressure_mode=0, duration=2.0),
             rig_scan.ScanCase("rate factor, cones", 2.0, 10.0, cone_angle_deg=60.0, cavity_pressure_mode=0,
                               duration=2.0),
             rig_scan.ScanCase("rate factor, cones", 2.0, 10.0, cone_angle_deg=120.0, cavity_pressure_mode=0,
                               duration=2.0)]
    table = rig_scan.scan_table(cases)
    assert list(table["changes_settled"]) == [3, 3, 3]
    assert not (table["regime_long"] == rg.RICOCHET).any()
    assert (table["stop_reason"] != "").all()


def test_lower_wall_restitution_of_the_1s_runs(adapter_family):
    """Median of the runs' median lower-wall restitution, p_c held, adapters x speeds: 0.42 (section 15; the scratch
    study's 0.43 was not traced to its run); 0.45 since 2026-12-14 (0.4476, re-measured with the time loop of
    stage-aged sections)."""
    held = adapter_family[adapter_family["gas"] == "p_c held"]
    assert held["restitution_lower"].median() == pytest.approx(0.45, abs=0.01)
