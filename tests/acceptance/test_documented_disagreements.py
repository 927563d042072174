"""The report's not-reproduced checks are the documented ones (validation.known_disagreements), on the default inputs.

The report counts a tagged failure as "not reproduced" only when its id is on the list; an unlisted one is a failure
(validation.report.check_outcome). These tests run the vehicle and tables parts as the report does and assert that
no failure of theirs claims a disagreement the list does not hold, and the outcome counts of a fresh clone's report
of 8168a9b (2026-12-14): tables 46 pass; vehicle 40 pass, 8 not reproduced, 0 failures; since the Fig. 9 runs at the
converged step, the Table 3 values at 80 and 90 deg and the step-doubling checks (2026-12-14, measured on the vehicle
part then): vehicle 49 pass, 6 not reproduced. The linear part's are in
test_linear_stability.py (it runs that part already); the rig part (about 3 min) is checked by the report itself.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import asdict

from validation import report, tables, vehicle


def _outcomes(checks):
    undocumented = [check.id for check in checks if report.undocumented_claim(asdict(check))]
    return Counter(report.check_outcome(asdict(check)) for check in checks), undocumented


def test_the_vehicle_parts_disagreements_are_the_documented_ones():
    counts, undocumented = _outcomes(vehicle.run(None, progress=lambda text: None))
    assert undocumented == []
    assert counts == {report.OUTCOME_PASS: 49, report.OUTCOME_NOT_REPRODUCED: 6}


def test_the_tables_part_passes_every_check():
    counts, undocumented = _outcomes(tables.all_checks())
    assert undocumented == [] and counts == {report.OUTCOME_PASS: 46}
