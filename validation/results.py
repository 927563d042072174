"""Validation checks and the shared results file ``DIR/results.json``.

Every part of the validation suite (paper tables, vehicle cases, tank rig, linearisation) returns a
list of :class:`Check` and merges it into one file::

    {"checks": [{"id", "value", "reference", "unit", "tolerance", "tolerance_kind", "source",
                 "status", "note", "criterion"}, ...]}

``tolerance`` is absolute, in ``unit``, when ``tolerance_kind == "absolute"``; a fraction of
``|reference|`` when ``tolerance_kind == "relative"`` (0.01 = 1 %). ``status`` is "pass" or "fail".
``criterion`` is "" for a comparison within the tolerance, or the pass rule in words when the check is
not one (a threshold the value must cross, a yes/no statement): the report shows it instead of the
tolerance. Files written before it existed have no ``criterion`` (read as "").

``outcome`` is the report page's word for the check, written with every record (files before 2026-12-13 lack it):
"pass", "fail" or "not reproduced", the last a failing check (``status`` "fail") that its note tags as a known
disagreement and whose id is listed in :mod:`validation.known_disagreements` (:func:`validation.report.check_outcome`).
A "not reproduced" record also has ``explained_in``, the doc and heading of its entry in that list (e.g.
``"docs/vehicle.md: Table 3 and the inflow angle"``; since 2026-12-14); other records have none.
A top-level ``"outcomes"`` counts them over the whole file (``{"total", "pass", "fail", "not reproduced"}``), as the
page's summary does.
Merging replaces checks of the same id and keeps all others, so the parts may run separately.

A top-level ``"inputs"`` (written by ``python -m validation``; absent in files written before it) names the two
input files of the run that wrote the file last, :func:`validation.tank_data.input_files`::

    "inputs": {"rig_assumptions": {"label", "path", "sha256", "default", "variable"}, "tank_test": {...}}

``path`` is absolute, ``default`` is true for the repository's file. Readers of ``"checks"``
(:mod:`validation.compare`) ignore it.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Iterable, Mapping

TOLERANCE_KINDS = ("absolute", "relative")
RESULTS_FILE = "results.json"


@dataclass(frozen=True)
class Check:
    """One computed value against one published value.

    Attributes
    ----------
    id : str
        Unique, slash-separated (e.g. ``table2/F_nx/40``).
    value : float
        Computed value, in ``unit``.
    reference : float
        Published value, in ``unit``.
    unit : str
    tolerance : float
        Allowed deviation (see ``tolerance_kind``).
    source : str
        Where the reference comes from (table, equation, section).
    status : str
        "pass" or "fail".
    tolerance_kind : str
        "absolute" (in ``unit``) or "relative" (fraction of |reference|).
    note : str
        Free text (e.g. a known, documented disagreement).
    criterion : str
        "" when the check passes for ``|value - reference| <= tolerance``; otherwise its pass rule in words,
        built where the check is defined from the same constants as its status (e.g. "value > reference
        (10 x the stabilised run's) and growing >= 1.5 x per 100 m"): a threshold or a yes/no check, whose
        ``tolerance`` (0) and deviation say nothing. Presentation only: the status does not read it.
    """

    id: str
    value: float
    reference: float
    unit: str
    tolerance: float
    source: str
    status: str
    tolerance_kind: str = "absolute"
    note: str = ""
    criterion: str = ""

    @property
    def passed(self) -> bool:
        return self.status == "pass"

    @property
    def deviation(self) -> float:
        """value - reference, in ``unit``."""
        return self.value - self.reference

    @property
    def relative_error(self) -> float:
        """(value - reference) / |reference| [1] (nan for a zero reference)."""
        return self.deviation / abs(self.reference) if self.reference != 0 else math.nan


def within(value: float, reference: float, tolerance: float, tolerance_kind: str = "absolute") -> bool:
    """True when ``value`` lies within ``tolerance`` of ``reference`` (absolute or relative)."""
    if tolerance_kind not in TOLERANCE_KINDS:
        raise ValueError(f"within: tolerance_kind = {tolerance_kind!r} is not one of {list(TOLERANCE_KINDS)}")
    if not (math.isfinite(value) and math.isfinite(reference)):
        return False
    allowed = tolerance if tolerance_kind == "absolute" else tolerance * abs(reference)
    return abs(value - reference) <= allowed


def compare(id: str, value: float, reference: float, unit: str, tolerance: float, source: str,
            tolerance_kind: str = "absolute", note: str = "", criterion: str = "") -> Check:
    """Build a :class:`Check` with its status computed from the tolerance (``criterion``: how the
    report states that rule when ``± tolerance`` would not, e.g. "exact: the same sign")."""
    value, reference = float(value), float(reference)
    status = "pass" if within(value, reference, tolerance, tolerance_kind) else "fail"
    return Check(id, value, reference, unit, float(tolerance), source, status, tolerance_kind, note, criterion)


def _to_json(check: Check) -> dict:
    record = asdict(check)
    for key in ("value", "reference", "tolerance"):
        if not math.isfinite(record[key]):
            record[key] = None  # JSON has no nan/inf
    return record


def read_results(out_dir) -> list[dict]:
    """The checks stored in ``out_dir/results.json`` (empty list if the file does not exist)."""
    path = Path(out_dir) / RESULTS_FILE
    if not path.exists():
        return []
    with path.open(encoding="utf-8") as stream:
        return list(json.load(stream).get("checks", []))


def read_inputs(out_dir) -> dict | None:
    """The ``"inputs"`` of ``out_dir/results.json`` (None when the file or the entry is absent)."""
    path = Path(out_dir) / RESULTS_FILE
    if not path.exists():
        return None
    with path.open(encoding="utf-8") as stream:
        return json.load(stream).get("inputs")


def merge_results(out_dir, checks: Iterable[Check], inputs: Mapping | None = None) -> Path:
    """Merge ``checks`` into ``out_dir/results.json`` and return its path.

    Existing checks with the same id are replaced in place; new ids are appended; all other
    checks are kept. ``inputs`` (:func:`validation.tank_data.input_files`), when given, replaces the file's
    ``"inputs"``; None keeps it. The file is written atomically (temporary file + rename).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    inputs = read_inputs(out_dir) if inputs is None else dict(inputs)
    records = read_results(out_dir)
    index = {record["id"]: position for position, record in enumerate(records)}
    for check in checks:
        record = _to_json(check)
        if check.id in index:
            records[index[check.id]] = record
        else:
            index[check.id] = len(records)
            records.append(record)
    from .known_disagreements import documentation
    from .report import OUTCOME_NOT_REPRODUCED, check_outcome, count_outcomes

    for record in records:  # older records too: the outcome follows the status and the note as they are now
        record["outcome"] = check_outcome(record)
        record.pop("explained_in", None)
        if record["outcome"] == OUTCOME_NOT_REPRODUCED:
            doc, heading = documentation(record["id"])
            record["explained_in"] = f"{doc}: {heading}"
    path = out_dir / RESULTS_FILE
    handle, temporary = tempfile.mkstemp(dir=out_dir, prefix=".results.", suffix=".json")
    with os.fdopen(handle, "w", encoding="utf-8") as stream:
        json.dump({"checks": records, "outcomes": count_outcomes(records),
                   **({"inputs": inputs} if inputs is not None else {})}, stream, indent=2)
        stream.write("\n")
    os.replace(temporary, path)
    return path


def summary(checks: Iterable[Check]) -> str:
    """``"N checks, N passed, N failed, N not reproduced"``: the three outcomes of the report's page
    (:func:`validation.report.check_outcome`; a failing check tagged ``[not reproduced]`` whose id is a
    documented disagreement, :mod:`validation.known_disagreements`, is not counted as failed), in the words of
    :func:`validation.report.counts_text`."""
    from .report import count_outcomes, counts_text

    return counts_text(count_outcomes(asdict(check) for check in checks))


def write_study_rows(rows, path) -> None:
    """Write a study command's rows (a list of dicts) to the CSV ``path`` and say so; nothing when ``path`` is None
    (the ``--csv`` option of ``python -m validation.rig_length``, ``validation.rig_load_laws``)."""
    if path is None:
        return
    import pandas as pd

    pd.DataFrame(rows).to_csv(path, index=False)
    print(f"rows written to {path}")

