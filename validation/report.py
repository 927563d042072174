"""The validation report: ``DIR/index.html`` from ``DIR/results.json``, the part log and the figures.

What a part does to appear in the report
----------------------------------------
* It returns its checks (:class:`validation.results.Check`); ``python -m validation`` merges them
  into ``DIR/results.json`` and records which part produced which ids in ``DIR/parts.json``
  (:func:`record_part_outcome`).
* It writes each figure as ``DIR/figures/<part>_<name>.png`` and registers it with
  :func:`register_figure` (caption, what it was compared with, tolerance, source), which keeps the
  manifest ``DIR/figures/manifest.json``. A PNG found under ``DIR`` without a manifest entry is
  still shown, under its part if its name starts with ``<part>_``, with a visible warning that it
  has no caption.
* It labels a check as calibrated, predicted or numerical verification, or as a known
  non-reproduction, with a tag at the start of the check's ``note`` (:func:`tagged_note`):
  ``[calibrated] fitted on ...``, ``[predicted] ...``, ``[verification] ...`` (the code checked
  against itself: a linear model against finite differences or nonlinear runs, a Pade order
  against a higher one; no paper or tank number is predicted), ``[not reproduced] ...`` (a failing
  check so tagged counts as "not reproduced", not as "failed", when its id is one of the documented
  disagreements of :mod:`validation.known_disagreements`; otherwise it is a failure). Untagged notes are read
  by keywords (:func:`basis_label`).

The page (:func:`write_report`): the input files of the run (``results.json``'s ``"inputs"``: path and sha256 of
the rig assumptions and the tank test, a user-supplied one as a warning; :func:`input_line`), a summary (checks
passed / failed / not reproduced, parts with
errors, which run each part comes from, links), the checks that changed since the previous full run in the
folder (:data:`PREVIOUS_RESULTS_FILE`, when there is one), one section per part (its error if it raised, a table
id / computed / reference / deviation / unit / tolerance or criterion / status / basis / source / note
(:func:`check_cells`), its figures with captions), the
environment (package versions, git commit, date) and links to the model assumptions (``docs/*.md``
and ``tank_data/README.md``, copied into ``DIR/docs/`` so that the report folder stands alone).

All HTML is built here with :func:`html.escape` (no template engine, no package data).
"""

from __future__ import annotations

import html
import json
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import asdict, dataclass, field
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path
from typing import Iterable, Mapping

from supercav_fmu.checks import ParameterError

from . import known_disagreements
from .results import RESULTS_FILE, read_inputs, read_results

REPORT_FILE = "index.html"
PARTS_FILE = "parts.json"
#: The results of the previous full run in the folder, kept by :func:`clear_previous_run` for the page's
#: "Changes since the previous full run" (:mod:`validation.compare`).
PREVIOUS_RESULTS_FILE = "previous_results.json"
FIGURES_DIR = "figures"
FIGURE_MANIFEST = "manifest.json"  # inside FIGURES_DIR
DOCS_DIR = "docs"  # inside the report folder: copies of the assumption documents

#: The eight bytes every PNG file starts with (PNG specification, section 5.2).
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

#: Outcome of one check as shown in the report.
OUTCOME_PASS = "pass"
OUTCOME_FAIL = "fail"
OUTCOME_NOT_REPRODUCED = "not reproduced"
OUTCOMES = (OUTCOME_PASS, OUTCOME_FAIL, OUTCOME_NOT_REPRODUCED)

#: Status of one part in ``parts.json``.
PART_RAN = "ran"
PART_ERROR = "error"
PART_MISSING = "not implemented"
PART_STATUSES = (PART_RAN, PART_ERROR, PART_MISSING)

#: Tags a part may put at the start of a check's note (see :func:`tagged_note`).
NOTE_TAGS = ("calibrated", "predicted", "verification", "not reproduced")

#: The basis column's labels a tag sets (:func:`basis_label`; "" is shown as "—").
BASIS_TAGS = ("calibrated", "predicted", "verification")

#: Packages whose versions the report lists (the model's and the validation's dependencies).
ENVIRONMENT_PACKAGES = ("numpy", "scipy", "pandas", "matplotlib", "control", "fmpy", "pythonfmu")

_NAME_PATTERN = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")
_TAG_PATTERN = re.compile(r"^\s*\[(?P<tag>[a-z -]+)\]\s*", re.IGNORECASE)


# ------------------------------------------------------------------------------------------------
# small helpers
# ------------------------------------------------------------------------------------------------

def _check_name(argument: str, value: str, where: str) -> str:
    if not isinstance(value, str) or not _NAME_PATTERN.match(value):
        raise ParameterError(f"{where}: {argument} = {value!r} is not a valid name (letters, digits, '_', '.', "
                             f"'-'; starting with a letter or digit)")
    return value


def _write_text_atomic(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    with os.fdopen(handle, "w", encoding="utf-8") as stream:
        stream.write(text)
    os.replace(temporary, path)


def _read_json(path: Path, default):
    if not path.exists():
        return default
    with path.open(encoding="utf-8") as stream:
        return json.load(stream)


def is_png(path: Path | str) -> bool:
    """True when the file exists and starts with the PNG signature (PNG specification 5.2)."""
    path = Path(path)
    if not path.is_file():
        return False
    with path.open("rb") as stream:
        return stream.read(len(PNG_SIGNATURE)) == PNG_SIGNATURE


# ------------------------------------------------------------------------------------------------
# figures
# ------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class FigureRecord:
    """One figure of the report.

    Attributes
    ----------
    part : str
        Part that made it (``tables``, ``vehicle``, ...).
    name : str
        Short name, unique within the part.
    file : str
        Path relative to the report folder, POSIX separators (``figures/<part>_<name>.png``).
    caption : str
        What the figure shows.
    compared_with : str
        The reference drawn in it (e.g. "paper Table 1 points").
    tolerance : str
        The tolerance of the comparison, in words with units ("" when it is illustrative only).
    source : str
        Source of the reference (table / figure / equation / section).
    registered : bool
        False for a PNG found in the folder without a manifest entry.
    """

    part: str
    name: str
    file: str
    caption: str
    compared_with: str = ""
    tolerance: str = ""
    source: str = ""
    registered: bool = True


def figure_path(out_dir: Path | str, part: str, name: str, where: str = "report.figure_path") -> Path:
    """Where a part writes its figure ``name``: ``out_dir/figures/<part>_<name>.png``.

    Raises
    ------
    ParameterError
        When ``part`` or ``name`` is not a plain file-name fragment (``where`` names the caller).
    """
    _check_name("part", part, where)
    _check_name("name", name, where)
    return Path(out_dir) / FIGURES_DIR / f"{part}_{name}.png"


def read_figure_manifest(out_dir: Path | str) -> list[FigureRecord]:
    """The registered figures of ``out_dir`` (empty when there is no manifest)."""
    records = _read_json(Path(out_dir) / FIGURES_DIR / FIGURE_MANIFEST, {"figures": []})
    return [FigureRecord(**record) for record in records.get("figures", [])]


def register_figure(out_dir: Path | str, part: str, name: str, *, caption: str, compared_with: str,
                    tolerance: str, source: str, figure=None, dpi: int = 110) -> FigureRecord:
    """Save (optionally) and register one figure of a part in the report's manifest.

    Parameters
    ----------
    out_dir : path
        Report folder.
    part, name : str
        Part and figure name; the file is :func:`figure_path` ``(out_dir, part, name)``.
    caption : str
        What the figure shows (non-empty).
    compared_with : str
        The reference drawn in the figure, or "" when it is illustrative only.
    tolerance : str
        The tolerance of the comparison in words with units, or "".
    source : str
        Source of the reference (table, figure, equation, section), or "".
    figure : matplotlib.figure.Figure, optional
        When given it is saved as PNG to the figure's path (not closed: the caller owns it).
        Otherwise the PNG must already be there.
    dpi : int
        Resolution of the saved PNG [dots per inch].

    Returns
    -------
    FigureRecord

    Raises
    ------
    ParameterError
        Invalid part or name, empty caption, or no valid PNG at the figure's path.
    """
    where = "report.register_figure"
    path = figure_path(out_dir, part, name, where)
    if not isinstance(caption, str) or not caption.strip():
        raise ParameterError(f"{where}: caption = {caption!r} must be a non-empty text")
    if figure is not None:
        path.parent.mkdir(parents=True, exist_ok=True)
        figure.savefig(path, format="png", dpi=dpi)
    if not is_png(path):
        raise ParameterError(f"{where}: figure file = {str(path)!r} is missing or not a PNG "
                             f"(expected the signature {PNG_SIGNATURE!r})")
    record = FigureRecord(part, name, path.relative_to(Path(out_dir)).as_posix(), caption.strip(),
                          compared_with, tolerance, source)
    manifest = Path(out_dir) / FIGURES_DIR / FIGURE_MANIFEST
    figures = [existing for existing in read_figure_manifest(out_dir) if existing.file != record.file]
    figures.append(record)
    _write_text_atomic(manifest, json.dumps({"figures": [asdict(f) for f in figures]}, indent=2) + "\n")
    return record


def collect_figures(out_dir: Path | str, part_names: Iterable[str] = ()) -> list[FigureRecord]:
    """Registered figures plus every unregistered PNG under ``out_dir`` (captionless, flagged).

    An unregistered PNG is attributed to a part when its file name starts with ``<part>_`` or it
    lies in a folder named after the part; otherwise to the pseudo-part ``"unattributed"``.
    """
    out_dir = Path(out_dir)
    part_names = list(part_names)
    figures = read_figure_manifest(out_dir)
    known = {figure.file for figure in figures}
    for path in sorted(out_dir.rglob("*.png")):
        relative = path.relative_to(out_dir).as_posix()
        if relative in known or relative.startswith(f"{DOCS_DIR}/"):
            continue
        part = next((name for name in part_names
                     if path.name.startswith(f"{name}_") or name in path.relative_to(out_dir).parts[:-1]),
                    "unattributed")
        figures.append(FigureRecord(part, path.stem, relative,
                                    "No caption registered for this figure (validation.report.register_figure "
                                    "was not called): what it is compared with, the tolerance and the source "
                                    "are not stated.", registered=False))
    return figures


# ------------------------------------------------------------------------------------------------
# parts
# ------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class PartOutcome:
    """What happened to one part (or to the FMU build) in a run.

    Attributes
    ----------
    name : str
    status : str
        One of :data:`PART_STATUSES`.
    seconds : float
        Wall-clock time of the part [s].
    check_ids : tuple of str
        Ids of the checks it returned (the rows of its section).
    error : str
        Traceback or message when it raised ("" otherwise).
    detail : str
        Free text (e.g. the path of the built FMU).
    run_started : str
        When the ``python -m validation`` run that ran it started, UTC, ``YYYY-MM-DD HH:MM:SS.ffffff``
        (:func:`run_stamp`; shown to the second; "" in a part log written before it was recorded). A run of one part merges
        into a folder that holds earlier parts: the page tells the parts of the latest run from the
        others by it (:func:`run_provenance`).
    inputs : dict
        The input files the part ran on (:func:`validation.tank_data.input_files`; empty for the FMU build and in
        a part log written before they were recorded): the page warns when the parts it shows ran on different
        files (:func:`inputs_provenance`).
    """

    name: str
    status: str
    seconds: float = 0.0
    check_ids: tuple[str, ...] = field(default_factory=tuple)
    error: str = ""
    detail: str = ""
    run_started: str = ""
    inputs: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.status not in PART_STATUSES:
            raise ParameterError(f"report.PartOutcome: status = {self.status!r} is not one of "
                                 f"{list(PART_STATUSES)}")


def read_part_outcomes(out_dir: Path | str) -> list[PartOutcome]:
    """The part log ``out_dir/parts.json`` (empty when absent), in run order."""
    records = _read_json(Path(out_dir) / PARTS_FILE, {"parts": []})
    return [PartOutcome(**{**record, "check_ids": tuple(record.get("check_ids", ()))})
            for record in records.get("parts", [])]


def record_part_outcome(out_dir: Path | str, outcome: PartOutcome) -> Path:
    """Replace (by name) or append ``outcome`` in ``out_dir/parts.json``; return the file's path."""
    path = Path(out_dir) / PARTS_FILE
    outcomes = read_part_outcomes(out_dir)
    names = [existing.name for existing in outcomes]
    if outcome.name in names:
        outcomes[names.index(outcome.name)] = outcome
    else:
        outcomes.append(outcome)
    records = [{**asdict(item), "check_ids": list(item.check_ids)} for item in outcomes]
    _write_text_atomic(path, json.dumps({"parts": records}, indent=2) + "\n")
    return path


def run_stamp(now: datetime | None = None) -> str:
    """The :attr:`PartOutcome.run_started` of a run starting ``now`` (default: now), UTC, to the microsecond
    (two runs of a fast part within one second are still told apart)."""
    return (now or datetime.now(timezone.utc)).astimezone(timezone.utc).strftime("%Y-%m-%d %H:%M:%S.%f")


def input_line(record: Mapping) -> str:
    """One input file in words: ``"rig assumptions: <path> (user-supplied, sha256 <hex>)"``, ``"(a variant in
    tank_data/, not the default, ...)"`` or ``"(the repository's default, sha256 <hex>)"`` (``record``: an entry of
    :func:`validation.tank_data.input_files`). The repository's own files are named by their path in it (e.g.
    ``tank_data/rig_assumptions.toml``), a user's file by its absolute path."""
    kind = ("the repository's default" if record.get("default") else
            "a variant in tank_data/, not the default" if record.get("repository") else "user-supplied")
    shown = record.get("path", "?")
    if record.get("default") or record.get("repository"):  # the repository's files by their place in it (portable)
        try:
            shown = Path(shown).resolve().relative_to(Path(__file__).resolve().parents[1]).as_posix()
        except (TypeError, ValueError, OSError):
            pass
    return f"{record.get('label', '?')}: {shown} ({kind}, sha256 {record.get('sha256') or 'not readable'})"


def run_on_input_files(prog: str, rig_assumptions, tank_test, run, *, error_exit: int, error_file=None,
                       parse=None) -> int:
    """The command-line preamble of ``python -m validation`` and ``supercav rig``: select the input files
    (``--rig-assumptions`` / ``--tank-test``, :func:`validation.tank_data.selected_files`), check the given
    ones and those selected by their environment variable alone (:func:`validation.tank_data.check_input_files`),
    parse the command line if asked, print one :func:`input_line` per file, then return the run's exit status; the
    selection is restored on return.

    Parameters
    ----------
    prog : str
        The command's name, the prefix of every printed line.
    rig_assumptions, tank_test : str or path or None
        The files given on the command line (None: the selected or default one).
    run : callable
        ``run() -> int``, or ``run(parse()) -> int`` with ``parse``; called with the files selected.
    error_exit : int
        Exit status when a given or environment-selected file does not load (its error printed, nothing run).
    error_file : file, optional
        Where that error goes (default ``sys.stdout``).
    parse : callable, optional
        ``parse() -> arguments``, called with the files selected (a parser whose defaults come from them) and before
        the input lines are printed, so that ``--help`` or a usage error prints nothing else.
    """
    from . import tank_data

    with tank_data.selected_files(rig_assumptions, tank_test):
        try:
            tank_data.check_input_files(rig_assumptions, tank_test)   # also a file selected by its variable alone
        except tank_data.TankDataError as error:
            print(f"{prog}: {error}", file=error_file or sys.stdout, flush=True)
            return error_exit
        arguments = parse() if parse is not None else None
        for record in tank_data.input_files().values():
            print(f"{prog}: {input_line(record)}", flush=True)
        return run(arguments) if parse is not None else run()


def inputs_provenance(outcomes: Iterable[PartOutcome]) -> str:
    """"" when every part of the log that recorded its input files ran on the same ones; otherwise which parts
    ran on which (path and the first 12 hex digits of the sha256), e.g. "rig: rig assumptions /x/my_rig.toml
    (3f2a...), ...; linear: rig assumptions .../tank_data/rig_assumptions.toml (...), ..."."""
    groups: dict[tuple, list[str]] = {}
    for outcome in outcomes:
        if outcome.inputs:
            key = tuple((record.get("label", name), record.get("path", ""), record.get("sha256", ""))
                        for name, record in outcome.inputs.items())
            groups.setdefault(key, []).append(outcome.name)
    if len(groups) <= 1:
        return ""
    return "; ".join(f"{', '.join(parts)}: " + ", ".join(f"{label} {path} ({sha[:12]})" for label, path, sha in key)
                     for key, parts in groups.items())


def _inputs_html(inputs: Mapping | None, outcomes: list[PartOutcome]) -> list[str]:
    """The page's lines on the input files (below its title): each file, a user-supplied one as a warning."""
    if not inputs:
        return [f'<p class="muted">Input files: not recorded in {RESULTS_FILE} (written before they were).</p>']
    lines = [f'<p class="{"muted" if record.get("default") else "warning"} inputs">{_e(input_line(record))}</p>'
             for record in inputs.values()]
    mixed = inputs_provenance(outcomes)
    if mixed:
        lines.append(f'<p class="warning">The parts of this page ran on different input files: {_e(mixed)}.</p>')
    return lines


@dataclass(frozen=True)
class RunGroup:
    """The parts of ``parts.json`` that one run left: its start (UTC, "" when not recorded), whether it
    is the latest run (the one that wrote the page), and the parts' names in log order."""

    run_started: str
    latest: bool
    parts: tuple[str, ...]

    def label(self) -> str:
        """"this run (started 2026-12-12 21:05:10 UTC)" or "an earlier run (started ...)"."""
        when = f"started {self.run_started[:19]} UTC" if self.run_started else "start not recorded"
        return f"{'this run' if self.latest else 'an earlier run'} ({when})"


def run_provenance(outcomes: Iterable[PartOutcome]) -> list[RunGroup]:
    """The part log grouped by the run that left each entry, the latest run first (then the earlier
    ones, newest first; entries without a start last). With one group every part is from the same run."""
    outcomes = list(outcomes)
    stamps = sorted({o.run_started for o in outcomes}, key=lambda stamp: (stamp != "", stamp), reverse=True)
    latest = stamps[0] if stamps and stamps[0] else None
    return [RunGroup(stamp, stamp == latest, tuple(o.name for o in outcomes if o.run_started == stamp))
            for stamp in stamps]


def provenance_text(outcomes: Iterable[PartOutcome]) -> str:
    """Which run each part of the page comes from, in words: "all parts (fmu, tables) from this run (started
    ...)", or "vehicle from this run (started ...); fmu, tables, rig, linear from an earlier run (started
    ...)". The console's last line and the page say the same."""
    groups = run_provenance(outcomes)
    if not groups:
        return "no part logged"
    if len(groups) == 1:
        return f"all parts ({', '.join(groups[0].parts)}) from {groups[0].label()}"
    return "; ".join(f"{', '.join(group.parts)} from {group.label()}" for group in groups)


def completed_parts(out_dir: Path | str) -> set[str]:
    """The names of the parts the part log of ``out_dir`` records (ran, raised or missing: each finished; a full
    run starts a new log, so an interrupted one lacks the parts it did not reach; a run of one part after a full
    run adds to the full run's log)."""
    return {outcome.name for outcome in read_part_outcomes(out_dir)}


def clear_previous_run(out_dir: Path | str, part_names: Iterable[str] = ()) -> list[Path]:
    """Remove what an earlier full run left in ``out_dir`` and the report owns: ``results.json``,
    ``parts.json``, ``index.html`` and the PNGs and manifest of ``figures/`` (so that a full run
    shows only its own results). Other files (e.g. PNGs a part wrote elsewhere) are left alone.

    ``results.json`` is first copied to :data:`PREVIOUS_RESULTS_FILE` (replacing an older copy), which the
    page compares with (:func:`render_html`), when the run that wrote it finished every part of
    ``part_names`` (:func:`completed_parts`); the results of an interrupted run do not replace those of the
    last complete one (review of 2026-12-13). With no ``part_names`` any earlier results are kept.

    Returns the removed paths."""
    out_dir = Path(out_dir)
    if (out_dir / RESULTS_FILE).is_file() and set(part_names) <= completed_parts(out_dir):
        shutil.copyfile(out_dir / RESULTS_FILE, out_dir / PREVIOUS_RESULTS_FILE)
    candidates = [out_dir / RESULTS_FILE, out_dir / PARTS_FILE, out_dir / REPORT_FILE,
                  out_dir / FIGURES_DIR / FIGURE_MANIFEST]
    candidates += sorted((out_dir / FIGURES_DIR).glob("*.png"))
    removed = []
    for path in candidates:
        if path.is_file():
            path.unlink()
            removed.append(path)
    return removed


# ------------------------------------------------------------------------------------------------
# checks: outcome, basis, formatting
# ------------------------------------------------------------------------------------------------

def tagged_note(tag: str, text: str = "") -> str:
    """A check note starting with a tag the report reads: ``"[calibrated] fitted on section 5"``.

    Raises
    ------
    ParameterError
        When ``tag`` is not one of :data:`NOTE_TAGS`.
    """
    if tag not in NOTE_TAGS:
        raise ParameterError(f"report.tagged_note: tag = {tag!r} is not one of {list(NOTE_TAGS)}")
    return f"[{tag}] {text}".rstrip()


def note_tag(note: str) -> str:
    """The tag at the start of a note (lower case, one of :data:`NOTE_TAGS`), or ""."""
    match = _TAG_PATTERN.match(note or "")
    if not match:
        return ""
    tag = " ".join(match.group("tag").lower().replace("-", " ").split())
    return tag if tag in NOTE_TAGS else ""


def check_outcome(record: Mapping) -> str:
    """:data:`OUTCOME_PASS`, :data:`OUTCOME_FAIL` or :data:`OUTCOME_NOT_REPRODUCED` of one check.

    ``status`` "pass" is a pass. A failing check is "not reproduced" when its status says so
    ("xfail", "not reproduced", "not-reproduced") or its note starts with ``[not reproduced]``, *and* its
    ``id`` is one of the documented disagreements (:mod:`validation.known_disagreements`); every other
    status (including a missing one), and a tagged failure whose id is not documented, is a failure
    (:func:`undocumented_claim` tells the two apart).
    """
    if _status(record) == "pass":
        return OUTCOME_PASS
    if _claims_not_reproduced(record) and known_disagreements.is_documented(record.get("id")):
        return OUTCOME_NOT_REPRODUCED
    return OUTCOME_FAIL


def _status(record: Mapping) -> str:
    return str(record.get("status", "")).strip().lower().replace("-", " ").replace("_", " ")


def _claims_not_reproduced(record: Mapping) -> bool:
    return _status(record) in ("xfail", "not reproduced") or note_tag(record.get("note", "")) == "not reproduced"


def undocumented_claim(record: Mapping) -> bool:
    """True for a failing check tagged "not reproduced" whose id is not a documented disagreement
    (:mod:`validation.known_disagreements`): :func:`check_outcome` counts it as a failure, and the summary
    says why."""
    return (_status(record) != "pass" and _claims_not_reproduced(record)
            and not known_disagreements.is_documented(record.get("id")))


def basis_label(note: str) -> str:
    """"calibrated", "predicted", "verification" or "" (not stated) for a check, from its note.

    The tag wins (:func:`tagged_note`; "verification" is set by its tag only). Without a tag:
    "predicted" when it denies a calibration ("not calibrated", "nothing calibrated on ...",
    "no rig parameter was calibrated", "nothing fitted on this cavitator": a negation up to four words before the
    verb, or "uncalibrated"), "calibrated" when it says calibrated / fitted, "predicted" when it says predicted.
    Keywords cannot read a note that both affirms and denies a calibration ("c_x0 fitted on Table 2;
    not calibrated on this value" reads as predicted): such a note must carry its tag (the report's
    parts tag every note that speaks of a calibration).
    """
    tag = note_tag(note)
    if tag in BASIS_TAGS:
        return tag
    text = (note or "").lower()
    negated = re.search(r"\b(?:not|nothing|never|no)\s+(?:[\w.]+\s+){0,4}(?:calibrat|fitted)|\bun-?calibrat", text)
    if negated:
        return "predicted"
    if re.search(r"\b(calibrat\w*|fitted)\b", text):
        return "calibrated"
    if re.search(r"\b(predicted|prediction)\b", text):
        return "predicted"
    return ""


def format_number(value) -> str:
    """A value with 6 significant digits; "n/a" for a missing (null / nan) one."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "n/a"
    return f"{float(value):.6g}"


def format_tolerance(tolerance, tolerance_kind: str, unit: str) -> str:
    """"± 0.001 mm" (absolute, in the unit), "± 1 %" (relative, of |reference|) or "exact" (absolute 0)."""
    if tolerance is None:
        return "n/a"
    if tolerance_kind == "relative":
        return f"± {100.0 * float(tolerance):.4g} % of |reference|"
    if float(tolerance) == 0.0:
        return "exact"
    return f"± {float(tolerance):.6g} {unit}".rstrip()


def format_deviation(value, reference) -> str:
    """"value - reference (relative %)" or "n/a"."""
    if value is None or reference is None or not (math.isfinite(value) and math.isfinite(reference)):
        return "n/a"
    deviation = value - reference
    if reference == 0:
        return f"{deviation:+.3g}"
    return f"{deviation:+.3g} ({100.0 * deviation / abs(reference):+.3g} %)"


#: Shown where a number has no meaning for a check (the deviation of a threshold or yes/no check).
NOT_APPLICABLE = "—"


def is_yes_no(record: Mapping) -> bool:
    """True for a yes/no check: unit "1", tolerance 0, reference 1 and value 0, 1 or missing (1 = yes: the
    statement its note spells out holds; the parts' convention). Reference 0 is not one: a count that must
    be 0 (``linear/unstable_root_count/*``: mismatches) reads as an exact comparison."""
    value, reference, tolerance = record.get("value"), record.get("reference"), record.get("tolerance")
    return (record.get("unit") == "1" and tolerance == 0 and reference == 1
            and (value is None or (isinstance(value, (int, float)) and not math.isnan(value) and value in (0, 1))))


def _yes_no(value) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "n/a"
    return "yes (1)" if value == 1 else "no (0)"


@dataclass(frozen=True)
class CheckCells:
    """How the page shows the numbers of one check: computed, reference, deviation, tolerance (texts)."""

    computed: str
    reference: str
    deviation: str
    tolerance: str


def check_cells(record: Mapping) -> CheckCells:
    """The computed / reference / deviation / tolerance cells of one check.

    * a comparison within a tolerance: the numbers, ``value - reference (%)``, ``± tolerance``;
    * a check with a ``criterion`` (a threshold: ``fig9/open_loop_depth_change/*``): the numbers, no deviation
      (:data:`NOT_APPLICABLE`: the distance to a threshold is not an error) and the criterion in place of
      the tolerance;
    * a yes/no check without a criterion (:func:`is_yes_no`): "yes (1)" / "no (0)", no deviation, "yes/no".

    Presentation only: the record's numbers and status are those of ``results.json``."""
    unit = record.get("unit", "")
    value, reference = record.get("value"), record.get("reference")
    criterion = (record.get("criterion") or "").strip()
    if criterion:
        return CheckCells(format_number(value), format_number(reference), NOT_APPLICABLE, criterion)
    if is_yes_no(record):
        return CheckCells(_yes_no(value), _yes_no(reference), NOT_APPLICABLE, "yes/no")
    return CheckCells(format_number(value), format_number(reference), format_deviation(value, reference),
                      format_tolerance(record.get("tolerance"), record.get("tolerance_kind", "absolute"), unit))


#: Longest excerpt of a note in the summary's list of checks that did not pass [characters].
SUMMARY_NOTE_LENGTH = 200


def problem_summary(record: Mapping) -> str:
    """One line on a check that did not pass, for the summary. A comparison within a tolerance gives its
    numbers ("computed 290.379 m, reference 416 m ± 10 % of |reference|; deviation -126 (-30.2 %)"); a
    threshold check its numbers and its criterion ("computed 0.0382 m, reference 0.0025 m; passes when
    value > reference ..."); a check without a value, or with tolerance 0 and no criterion (a yes/no check,
    a criterion only its note states), the start of its note without the tag, cut at
    :data:`SUMMARY_NOTE_LENGTH` characters. A tagged failure whose id is not documented
    (:func:`undocumented_claim`) is prefixed once with why it counts as a failure."""
    if undocumented_claim(record):
        return ("tagged 'not reproduced', but not one of the documented disagreements "
                "(validation/known_disagreements.py), so counted as a failure: " + _check_summary(record))
    return _check_summary(record)


def _check_summary(record: Mapping) -> str:
    """:func:`problem_summary`'s numbers, criterion or note, without the undocumented-claim prefix (no recursion:
    a note that repeats its tag gave the prefix once per tag, and about a thousand tags a RecursionError)."""
    unit = record.get("unit", "")
    value, reference, tolerance = record.get("value"), record.get("reference"), record.get("tolerance")
    criterion = (record.get("criterion") or "").strip()
    finite = lambda number: isinstance(number, (int, float)) and math.isfinite(number)  # noqa: E731
    shown = lambda number: f"{format_number(number)} {unit}".rstrip()  # noqa: E731
    if finite(value) and finite(reference) and criterion:
        return f"computed {shown(value)}, reference {shown(reference)}; passes when {criterion}"
    if finite(value) and finite(reference) and finite(tolerance) and tolerance > 0:
        return (f"computed {shown(value)}, reference {shown(reference)} "
                f"{format_tolerance(tolerance, record.get('tolerance_kind', 'absolute'), unit)}; "
                f"deviation {format_deviation(value, reference)}")
    text = _untagged(record.get("note", "")).strip() or "see its row"
    return text if len(text) <= SUMMARY_NOTE_LENGTH else text[:SUMMARY_NOTE_LENGTH - 1].rstrip() + "…"


def _untagged(note) -> str:
    note = note or ""
    match = _TAG_PATTERN.match(note)
    return note[match.end():] if match and note_tag(note) else note


def count_outcomes(records: Iterable[Mapping]) -> dict[str, int]:
    """Number of checks per outcome, plus ``"total"``."""
    counts = {outcome: 0 for outcome in OUTCOMES}
    for record in records:
        counts[check_outcome(record)] += 1
    counts["total"] = sum(counts[outcome] for outcome in OUTCOMES)
    return counts


def counts_text(counts: Mapping[str, int]) -> str:
    """``"34 checks, 28 passed, 3 failed, 3 not reproduced"`` (:func:`count_outcomes`): the words of every
    count of checks, on the console and on the page."""
    return (f"{counts['total']} checks, {counts[OUTCOME_PASS]} passed, {counts[OUTCOME_FAIL]} failed, "
            f"{counts[OUTCOME_NOT_REPRODUCED]} not reproduced")


# ------------------------------------------------------------------------------------------------
# environment and documents
# ------------------------------------------------------------------------------------------------

def repository_root() -> Path:
    """Folder holding ``validation/`` (the clone's root in a development install)."""
    return Path(__file__).resolve().parent.parent


def git_commit(repo_dir: Path | str | None = None) -> str:
    """``<sha>`` of HEAD, with " (with uncommitted changes)" when the tree is dirty; "" without git."""
    repo_dir = Path(repo_dir) if repo_dir is not None else repository_root()
    try:
        sha = subprocess.run(["git", "rev-parse", "HEAD"], cwd=repo_dir, capture_output=True, text=True,
                             timeout=10, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=repo_dir,
                               capture_output=True, text=True, timeout=10, check=True).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""
    return sha + (" (with uncommitted changes)" if dirty else "")


def package_version(name: str) -> str:
    """Installed version of a distribution, or "not installed"."""
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "not installed"


def environment_info(repo_dir: Path | str | None = None, now: datetime | None = None) -> dict[str, str]:
    """Python, platform, versions of :data:`ENVIRONMENT_PACKAGES`, git commit and date (UTC)."""
    now = now or datetime.now(timezone.utc)
    info = {"date (UTC)": now.strftime("%Y-%m-%d %H:%M:%S"),
            "git commit": git_commit(repo_dir) or "not available (no git repository)",
            "python": sys.version.split()[0],
            "platform": platform.platform()}
    info["supercav"] = package_version("supercav")
    for name in ENVIRONMENT_PACKAGES:
        info[name] = package_version(name)
    return info


@dataclass(frozen=True)
class DocumentLink:
    """A model-assumption document copied into the report folder."""

    title: str
    file: str  # relative to the report folder


def _markdown_title(path: Path) -> str:
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("# "):
            return line[2:].strip()
    return path.stem


def copy_documents(out_dir: Path | str, repo_dir: Path | str | None = None) -> list[DocumentLink]:
    """Copy ``docs/*.md`` and ``tank_data/README.md`` into ``out_dir/docs/``; return their links.

    Returns an empty list when the documents are not there (e.g. an install without the clone).
    """
    repo_dir = Path(repo_dir) if repo_dir is not None else repository_root()
    sources = sorted((repo_dir / "docs").glob("*.md"))
    tank_readme = repo_dir / "tank_data" / "README.md"
    target_dir = Path(out_dir) / DOCS_DIR
    links = []
    for source in sources + ([tank_readme] if tank_readme.exists() else []):
        target_name = source.name if source.parent.name == "docs" else f"{source.parent.name}-{source.name}"
        target_dir.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, target_dir / target_name)
        links.append(DocumentLink(_markdown_title(source), f"{DOCS_DIR}/{target_name}"))
    return links


# ------------------------------------------------------------------------------------------------
# HTML
# ------------------------------------------------------------------------------------------------

_CSS = """
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 1400px; padding: 0 1em; color: #222; }
h1 { margin-bottom: 0.2em; } h2 { border-bottom: 2px solid #ccc; padding-bottom: 0.2em; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.88em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.5em; vertical-align: top; }
th { background: #f0f0f0; text-align: left; }
table.checks { width: 100%; } td.text { min-width: 16em; } table.checks code { white-space: nowrap; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
.pass { background: #d8f5d8; } .fail { background: #f9d0d0; font-weight: bold; }
.not-reproduced { background: #fbe9c0; } .error { background: #f9d0d0; }
.badge { display: inline-block; padding: 0.1em 0.6em; border-radius: 0.8em; font-size: 0.9em; }
.calibrated { color: #8a4b00; font-weight: bold; } .predicted { color: #0b5394; }
.verification { color: #555; font-style: italic; }
pre.traceback { background: #fff0f0; border: 1px solid #e0a0a0; padding: 0.6em; overflow-x: auto; font-size: 0.85em; }
.figures { display: grid; grid-template-columns: repeat(auto-fill, minmax(520px, 1fr)); gap: 1em; }
figure { margin: 0; border: 1px solid #ddd; padding: 0.5em; background: #fafafa; }
figure img { max-width: 100%; height: auto; }
figcaption { font-size: 0.88em; } .warning { color: #a00; font-weight: bold; }
.summary td { font-size: 1.05em; } .muted { color: #666; }
"""


_BASIS_TITLE = {"calibrated": "a model quantity was fitted on this reference (see the note)",
                "predicted": "no model quantity was fitted on this reference",
                "verification": "numerical verification: the code against itself (finite differences, "
                                "nonlinear runs, a higher Pade order), not a prediction of the paper or the tank",
                "": "the part did not label this check as calibrated, predicted or verification"}


def _e(text) -> str:
    return html.escape(str(text), quote=True)


def _css_class(outcome: str) -> str:
    return outcome.replace(" ", "-")


def _anchor(prefix: str, name: str) -> str:
    return f"{prefix}-" + re.sub(r"[^A-Za-z0-9_-]", "-", name)


def _check_rows(records: list[Mapping], row_anchor: dict[str, str]) -> str:
    header = ("<tr><th>id</th><th>computed</th><th>reference</th><th>deviation</th><th>unit</th>"
              "<th title='± tolerance of a comparison, or the criterion of a threshold or yes/no check'>"
              "tolerance / criterion</th><th>status</th><th title='calibrated, predicted or verification, from the note of the check'>basis</th><th>source</th><th>note</th></tr>")
    rows = []
    for record in records:
        outcome = check_outcome(record)
        basis = basis_label(record.get("note", ""))
        unit = record.get("unit", "")
        cells = check_cells(record)
        tolerance_class = "text" if (record.get("criterion") or "").strip() else "num"
        rows.append(
            f'<tr id="{row_anchor[record["id"]]}">'
            f"<td><code>{_e(record['id'])}</code></td>"
            f'<td class="num">{_e(cells.computed)}</td>'
            f'<td class="num">{_e(cells.reference)}</td>'
            f'<td class="num">{_e(cells.deviation)}</td>'
            f"<td>{_e(unit)}</td>"
            f'<td class="{tolerance_class}">{_e(cells.tolerance)}</td>'
            f'<td class="{_css_class(outcome)}">{_e(outcome)}</td>'
            f'<td class="{basis}" title="{_e(_BASIS_TITLE[basis])}">{_e(basis or "—")}</td>'
            f'<td class="text">{_e(record.get("source", ""))}</td>'
            f'<td class="text">{_e(record.get("note", ""))}</td></tr>')
    return f'<table class="checks">{header}{"".join(rows)}</table>'


def _figure_html(figure: FigureRecord, out_dir: Path) -> str:
    if not is_png(out_dir / figure.file):
        return (f'<figure><p class="warning">Figure missing or not a PNG: <code>{_e(figure.file)}</code></p>'
                f"<figcaption>{_e(figure.caption)}</figcaption></figure>")
    details = []
    if figure.compared_with:
        details.append(f"<b>Compared with:</b> {_e(figure.compared_with)}")
    if figure.tolerance:
        details.append(f"<b>Tolerance:</b> {_e(figure.tolerance)}")
    if figure.source:
        details.append(f"<b>Source:</b> {_e(figure.source)}")
    caption_class = "" if figure.registered else ' class="warning"'
    return (f'<figure id="{_anchor("figure", figure.file)}"><a href="{_e(figure.file)}">'
            f'<img src="{_e(figure.file)}" alt="{_e(figure.caption)}"></a>'
            f"<figcaption><span{caption_class}>{_e(figure.caption)}</span>"
            f"{'<br>' if details else ''}{'<br>'.join(details)}</figcaption></figure>")


def _part_section(outcome: PartOutcome | None, name: str, records: list[Mapping], figures: list[FigureRecord],
                  out_dir: Path, row_anchor: dict[str, str], group: RunGroup | None = None) -> str:
    counts = count_outcomes(records)
    status = outcome.status if outcome else "checks from an earlier run"
    status_class = "error" if status == PART_ERROR else ("pass" if status == PART_RAN else "not-reproduced")
    timing = f", {outcome.seconds:.1f} s" if outcome and outcome.status != PART_MISSING else ""
    timing += f", {group.label()}" if group is not None else ""
    origin = (f' <span class="badge {"pass" if group.latest else "not-reproduced"}">'
              f'{"this run" if group.latest else "from an earlier run"}</span>') if group is not None else ""
    parts = [f'<section id="{_anchor("part", name)}"><h2>Part <code>{_e(name)}</code> '
             f'<span class="badge {status_class}">{_e(status)}</span>{origin}</h2>',
             f"<p>{_e(counts_text(counts))}{_e(timing)}.</p>"]
    if outcome and not records and not outcome.check_ids and outcome.detail:
        parts[-1] = f"<p>{_e(timing.lstrip(', '))}</p>"  # a step without checks by design (the FMU build)
    if outcome and outcome.detail:
        parts.append(f"<p>{_e(outcome.detail)}</p>")
    if outcome and outcome.error:
        parts.append(f'<p class="warning">This part raised an error; its checks or figures are missing.</p>'
                     f'<pre class="traceback">{_e(outcome.error)}</pre>')
    if records:
        parts.append(_check_rows(records, row_anchor))
    if figures:
        parts.append('<div class="figures">' + "".join(_figure_html(f, out_dir) for f in figures) + "</div>")
    parts.append("</section>")
    return "\n".join(parts)


def _changes_section(differences, previous_count: int, row_anchor: Mapping[str, str]) -> list[str]:
    """The page's "Changes since the previous full run": a line of counts and a table of the checks
    that differ (:func:`validation.compare.compare_records`, values compared exactly)."""
    lines = ['<h2 id="changes">Changes since the previous full run</h2>',
             f'<p class="muted">Against <a href="{PREVIOUS_RESULTS_FILE}">{PREVIOUS_RESULTS_FILE}</a> '
             f"({previous_count} checks), the results of the previous full run in this folder, by check id; "
             "values compared exactly, notes not compared (<code>python -m validation.compare</code> does the "
             "same between any two runs).</p>"]
    if not differences:
        lines.append("<p>No check changed.</p>")
        return lines
    from .compare import counts_text

    lines.append(f"<p>{len(differences)} checks differ: {_e(counts_text(differences))}.</p>")
    lines.append("<table><tr><th>check</th><th>change</th><th>previous</th><th>now</th><th>relative change</th>"
                 "<th>outcome</th><th>also changed</th></tr>")
    css = {"worse": "fail", "better": "pass", "removed": "fail"}
    for d in differences:
        name = (f'<a href="#{row_anchor[d.id]}"><code>{_e(d.id)}</code></a>' if d.id in row_anchor
                else f"<code>{_e(d.id)}</code>")
        relative = "" if math.isnan(d.relative_change) else f"{d.relative_change:+.3%}"
        outcome = d.outcome_text("→")
        row_class = f' class="{css[d.change]}"' if d.change in css else ""
        lines.append(f"<tr{row_class}><td>{name}</td><td>{_e(d.change)}</td>"
                     f"<td>{_e(format_number(d.old_value))}</td><td>{_e(format_number(d.new_value))}</td>"
                     f"<td>{_e(relative)}</td><td>{_e(outcome)}</td><td>{_e(', '.join(d.fields))}</td></tr>")
    lines.append("</table>")
    return lines


def explanation_link(record: Mapping, out_dir: Path | str) -> str:
    """HTML after a not-reproduced check in the summary: where the disagreement is explained
    (:mod:`validation.known_disagreements`), a link to the report folder's copy of the doc when it is there
    (:func:`copy_documents`), else the doc's name; "" for any other check."""
    if check_outcome(record) != OUTCOME_NOT_REPRODUCED:
        return ""
    where = known_disagreements.documentation(record.get("id"))
    if where is None:  # an xfail status of an undocumented id is a failure: not reached
        return ""
    doc, heading = where
    copy = f"{DOCS_DIR}/{Path(doc).name}"
    name = (f'<a href="{_e(copy)}">{_e(doc)}</a>' if (Path(out_dir) / copy).is_file() else _e(doc))
    return f" — explained in {name}, “{_e(heading)}…”"


def render_html(out_dir: Path | str, records: list[Mapping], outcomes: list[PartOutcome],
                figures: list[FigureRecord], environment: Mapping[str, str],
                documents: list[DocumentLink], title: str = "supercav validation report",
                previous: list[Mapping] | None = None, inputs: Mapping | None = None) -> str:
    """The whole page as a string (see the module docstring for its content); ``previous``: the check
    records of the previous full run (None: no "Changes" section); ``inputs``: the input files of
    ``results.json`` (:func:`validation.results.read_inputs`; None: "not recorded")."""
    out_dir = Path(out_dir)
    by_id = {record["id"]: record for record in records}
    row_anchor = {record["id"]: f"check-{position}" for position, record in enumerate(records)}
    section_names, claimed = [], set()
    for outcome in outcomes:
        section_names.append(outcome.name)
        claimed.update(outcome.check_ids)
    unclaimed = [record for record in records if record["id"] not in claimed]
    figure_parts = [f.part for f in figures if f.part not in section_names]
    for name in dict.fromkeys(figure_parts):
        section_names.append(name)
    if unclaimed:
        section_names.append("other")

    counts = count_outcomes(records)
    errors = [o.name for o in outcomes if o.status == PART_ERROR]
    missing = [o.name for o in outcomes if o.status == PART_MISSING]
    problems = [record for record in records if check_outcome(record) != OUTCOME_PASS]
    total_seconds = sum(o.seconds for o in outcomes)
    groups = run_provenance(outcomes)
    group_of = {part: group for group in groups for part in group.parts}
    latest_seconds = sum(o.seconds for o in outcomes if group_of[o.name].latest)
    run_time = f"{total_seconds:.1f} s" + (f" (this run: {latest_seconds:.1f} s; the rest from earlier runs)"
                                          if len(groups) > 1 else "")
    merged = len(groups) > 1 or bool(unclaimed)

    lines = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
             f"<title>{_e(title)}</title><style>{_CSS}</style></head><body>",
             f"<h1>{_e(title)}</h1>",
             f'<p class="muted">Generated {_e(environment.get("date (UTC)", ""))} UTC from '
             f'<a href="{RESULTS_FILE}">{RESULTS_FILE}</a> (schema in validation/results.py). Every computed value '
             f"comes from the model; every reference from the source named in its row.</p>",
             *_inputs_html(inputs, outcomes),
             '<h2 id="summary">Summary</h2>',
             (f'<p class="warning">This page holds checks of more than one run: {_e(counts_text(counts))} '
              f"in all, merged in {RESULTS_FILE} ({_e(provenance_text(outcomes))}"
              + (f"; {len(unclaimed)} checks no logged part claims, under <code>other</code>" if unclaimed else "")
              + ").</p>" if merged else ""),
             '<table class="summary">',
             f"<tr><th>checks</th><td>{counts['total']}</td></tr>",
             f'<tr><th>passed</th><td class="pass">{counts[OUTCOME_PASS]}</td></tr>',
             f'<tr><th>failed</th><td class="{"fail" if counts[OUTCOME_FAIL] else "pass"}">'
             f"{counts[OUTCOME_FAIL]}</td></tr>",
             f'<tr><th>not reproduced (known, documented; status "fail" in {RESULTS_FILE}, where "outcome" '
             f'says "not reproduced")</th><td class="not-reproduced">{counts[OUTCOME_NOT_REPRODUCED]}</td></tr>',
             f'<tr><th>parts with errors</th><td class="{"error" if errors else "pass"}">'
             + (", ".join(f'<a href="#{_anchor("part", n)}">{_e(n)}</a>' for n in errors) or "none")
             + "</td></tr>",
             f"<tr><th>parts not implemented</th><td>{_e(', '.join(missing) or 'none')}</td></tr>",
             f"<tr><th>figures</th><td>{len(figures)}</td></tr>",
             f"<tr><th>results from</th><td>{_e(provenance_text(outcomes))}</td></tr>",
             f"<tr><th>run time of the parts</th><td>{_e(run_time)}</td></tr></table>",
             "<p>Parts: " + " · ".join(f'<a href="#{_anchor("part", n)}">{_e(n)}</a>' for n in section_names)
             + (' · <a href="#changes">changes since the previous run</a>' if previous is not None else "")
             + ' · <a href="#environment">environment</a> · <a href="#assumptions">model assumptions</a></p>']
    if problems:
        lines.append("<p><b>Checks that did not pass:</b></p><ul>")
        for record in problems:
            lines.append(f'<li class="{_css_class(check_outcome(record))}"><a href="#{row_anchor[record["id"]]}">'
                         f"<code>{_e(record['id'])}</code></a>: {_e(check_outcome(record))} "
                         f'<span class="muted">({_e(problem_summary(record))})</span>'
                         f"{explanation_link(record, out_dir)}</li>")
        lines.append("</ul>")
    if previous is not None:
        from .compare import compare_records

        lines.extend(_changes_section(compare_records(previous, records), len(previous), row_anchor))

    outcome_by_name = {o.name: o for o in outcomes}
    for name in section_names:
        if name == "other":
            part_records = unclaimed
        else:
            ids = outcome_by_name[name].check_ids if name in outcome_by_name else ()
            part_records = [by_id[i] for i in ids if i in by_id]
        part_figures = [f for f in figures if f.part == name]
        lines.append(_part_section(outcome_by_name.get(name), name, part_records, part_figures, out_dir,
                                   row_anchor, group_of.get(name)))

    lines.append('<h2 id="environment">Environment</h2><table>')
    lines.extend(f"<tr><th>{_e(key)}</th><td>{_e(value)}</td></tr>" for key, value in environment.items())
    lines.append("</table>")
    lines.append('<h2 id="assumptions">Model assumptions</h2>'
                 "<p>The documents below state the equations as implemented, every assumption and calibration "
                 "with its reason, and the provenance of the tank data (copies made at report time).</p><ul>")
    if documents:
        lines.extend(f'<li><a href="{_e(d.file)}">{_e(d.title)}</a> <span class="muted">({_e(d.file)})</span></li>'
                     for d in documents)
    else:
        lines.append('<li class="warning">docs/*.md not found beside the validation package.</li>')
    lines.append("</ul></body></html>")
    return "\n".join(lines) + "\n"


def read_previous_results(out_dir: Path | str) -> list[dict] | None:
    """The check records of :data:`PREVIOUS_RESULTS_FILE` in ``out_dir``; None when there is none, or when
    it cannot be read (a warning is printed: the page is still written, without the comparison)."""
    from .compare import ComparisonInputError, read_records

    path = Path(out_dir) / PREVIOUS_RESULTS_FILE
    if not path.is_file():
        return None
    try:
        return read_records(path)
    except ComparisonInputError as error:
        print(f"validation: WARNING: no comparison with the previous run: {error}", file=sys.stderr, flush=True)
        return None


def write_report(out_dir: Path | str, environment: Mapping[str, str] | None = None,
                 repo_dir: Path | str | None = None) -> Path:
    """Write ``out_dir/index.html`` from ``results.json``, ``parts.json`` and the figures.

    Parameters
    ----------
    out_dir : path
        Report folder (created if needed).
    environment : mapping, optional
        Environment table; default :func:`environment_info`.
    repo_dir : path, optional
        Clone whose ``docs/`` and ``tank_data/README.md`` are copied; default :func:`repository_root`.

    Returns
    -------
    Path
        The written ``index.html``.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    records = read_results(out_dir)
    outcomes = read_part_outcomes(out_dir)
    figures = collect_figures(out_dir, [o.name for o in outcomes])
    documents = copy_documents(out_dir, repo_dir)
    page = render_html(out_dir, records, outcomes, figures,
                       environment if environment is not None else environment_info(repo_dir), documents,
                       previous=read_previous_results(out_dir), inputs=read_inputs(out_dir))
    path = out_dir / REPORT_FILE
    _write_text_atomic(path, page)
    return path


def referenced_files(html_text: str) -> list[str]:
    """Every ``src``/``href`` of a page that is a relative file (no scheme, no ``#`` anchor)."""
    targets = re.findall(r'(?:src|href)="([^"]+)"', html_text)
    return [html.unescape(t) for t in targets if not t.startswith("#") and ":" not in t.split("/")[0]]
