"""Tank data of the paper's sections 2 and 10: loader, checks and comparison with simulations.

The data live in ``tank_data/`` at the repository root (schema and provenance:
``tank_data/README.md``):

* ``tank_test.toml``        the tank test as the paper describes it (every value from the paper,
                            or from a named data sheet, each with its source);
* ``rig_assumptions.toml``  the pitch-free rig quantities the paper does NOT give: every value is an
                            assumption, with its reason and what it affects;
* ``series/*.csv``          recorded time series, if a user adds them (the paper prints none).

Every quantity in a TOML file is an inline table that declares its unit,
``{ value = 150.0, unit = "mm", source = "paper section 2" }`` (or ``min``/``max`` for a range,
``values`` for a list). The loader checks the keys against the schema of this module, converts the
declared unit to SI (m, rad, m/s, m^3/s, Pa, kg, kg m^2, Hz) and checks the range; anything wrong
raises :class:`TankDataError` naming the file, the line and the field.

Other files for a run
---------------------
:func:`load_tank_test` and :func:`load_rig_assumptions` called without a path read the file the
environment variable ``SUPERCAV_TANK_TEST`` (resp. ``SUPERCAV_RIG_ASSUMPTIONS``) names, when it is set and
not empty, else the repository's file (:data:`TANK_TEST_FILE`, :data:`RIG_ASSUMPTIONS_FILE`). So every caller
of the suite and every child process it starts (they inherit the environment) reads the same selected file.
``python -m validation --rig-assumptions FILE --tank-test FILE`` and ``supercav rig`` with the same options
set the variables for their run (:func:`selected_files`, which restores them afterwards);
:func:`input_files` gives the path and sha256 of the two files in use, which the report records.

Time series are CSV files with a commented header::

    # source: IHM NAS of Ukraine tank, run 12, pitch digitised from the 50 frame/s video by J. Doe
    # recorded: true
    # units: time_s=s, pitch_deg=deg, wall_contact=1
    time_s,pitch_deg,wall_contact
    0.00,1.20,1
    0.02,1.31,1

``# recorded: true`` is reserved for measured data; anything computed says ``false``.
The recognised columns are those of :data:`SERIES_COLUMNS` (the unit is part of the name, and the
``# units:`` line must declare the same unit for every column).

References
----------
[P] Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone
    cavitators" (``shared/seed``), sections 2 and 10.
"""

from __future__ import annotations

import difflib
import hashlib
import math
import os
import re
import tomllib
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

#: Repository folder of the tank data.
TANK_DATA_DIR = Path(__file__).resolve().parent.parent / "tank_data"
TANK_TEST_FILE = TANK_DATA_DIR / "tank_test.toml"
RIG_ASSUMPTIONS_FILE = TANK_DATA_DIR / "rig_assumptions.toml"
SERIES_DIR = TANK_DATA_DIR / "series"

#: The two core files a run may replace: name -> (environment variable that selects another file, the name of
#: this module's constant holding the repository's file, label in the report). The constant is read when it is
#: needed, not when this module is imported (tests replace it).
INPUT_FILES: dict[str, tuple[str, str, str]] = {
    "rig_assumptions": ("SUPERCAV_RIG_ASSUMPTIONS", "RIG_ASSUMPTIONS_FILE", "rig assumptions"),
    "tank_test": ("SUPERCAV_TANK_TEST", "TANK_TEST_FILE", "tank test"),
}
RIG_ASSUMPTIONS_ENV = INPUT_FILES["rig_assumptions"][0]
TANK_TEST_ENV = INPUT_FILES["tank_test"][0]

TANK_TEST_SCHEMA = "supercav-tank-test/1"
RIG_ASSUMPTIONS_SCHEMA = "supercav-rig-assumptions/1"


def _input_name(name: str, where: str) -> str:
    if name not in INPUT_FILES:
        raise ValueError(f"{where}: name = {name!r} is not one of {list(INPUT_FILES)}")
    return name


def default_file(name: str) -> Path:
    """The repository's file of input ``name`` (``"rig_assumptions"`` or ``"tank_test"``), read from this
    module's constant at the call."""
    return Path(globals()[INPUT_FILES[_input_name(name, "tank_data.default_file")][1]])


def selected_file(name: str) -> Path:
    """The file the loader of input ``name`` reads when called without a path: the one the environment
    variable of :data:`INPUT_FILES` names (when set and not empty), else :func:`default_file`.

    Raises
    ------
    ValueError
        ``name`` is not a key of :data:`INPUT_FILES`.
    """
    variable = INPUT_FILES[_input_name(name, "tank_data.selected_file")][0]
    chosen = os.environ.get(variable, "")
    return Path(chosen) if chosen else default_file(name)


def is_default_file(name: str, path: str | Path) -> bool:
    """True when ``path`` is the repository's file of input ``name`` (:func:`default_file`), compared resolved."""
    return Path(path).resolve() == default_file(name).resolve()


@contextmanager
def selected_files(rig_assumptions: str | Path | None = None, tank_test: str | Path | None = None):
    """Within the ``with`` block, the loaders called without a path read these files (None: leave that
    selection as it is). The environment variables are set to the absolute paths (child processes inherit them,
    also with another working directory) and restored when the block ends, also after an exception.

    Nothing is loaded here: a missing or malformed file raises :class:`TankDataError` at its first load.
    """
    saved: dict[str, str | None] = {}
    try:
        for name, path in (("rig_assumptions", rig_assumptions), ("tank_test", tank_test)):
            if path is None:
                continue
            variable = INPUT_FILES[name][0]
            saved.setdefault(variable, os.environ.get(variable))
            os.environ[variable] = str(Path(path).expanduser().resolve())
        yield
    finally:
        for variable, value in saved.items():
            if value is None:
                os.environ.pop(variable, None)
            else:
                os.environ[variable] = value


def is_repository_file(path: str | Path) -> bool:
    """True when ``path`` is a file directly in the repository's ``tank_data/`` (the default or a variant it
    ships), compared resolved; a user's file elsewhere is not."""
    return Path(path).resolve().parent == TANK_DATA_DIR.resolve()


def shown_path(path: str | Path) -> str:
    """``path`` as the printouts name it: ``tank_data/<path inside it>`` for a file under the repository's
    ``tank_data/``, else the path as given."""
    try:
        return "tank_data/" + Path(path).resolve().relative_to(TANK_DATA_DIR.resolve()).as_posix()
    except ValueError:
        return str(path)


def file_sha256(path: str | Path) -> str:
    """The sha256 of the file's bytes (hex), or "" when it cannot be read."""
    try:
        return hashlib.sha256(Path(path).read_bytes()).hexdigest()
    except OSError:
        return ""


def input_files() -> dict[str, dict]:
    """The input files a run uses now (:func:`selected_file`), as the report records them (``results.json``'s
    ``"inputs"``): name -> ``{"label", "path" (absolute), "sha256" ("" when unreadable), "default" (True for the
    repository's file), "repository" (True for any file in ``tank_data/``, e.g. a variant the repository ships),
    "variable" (the environment variable that selects another)}``."""
    records = {}
    for name, (variable, _, label) in INPUT_FILES.items():
        path = selected_file(name).resolve()
        records[name] = {"label": label, "path": str(path), "sha256": file_sha256(path),
                         "default": is_default_file(name, path), "repository": is_repository_file(path),
                         "variable": variable}
    return records


def inputs_key() -> tuple[tuple[str, str], ...]:
    """(path, sha256) of each selected input file: the key under which results computed from them are cached
    (:mod:`validation.linear`), so that another file, or the same file changed, is never served a stale result."""
    return tuple((str(selected_file(name)), file_sha256(selected_file(name))) for name in INPUT_FILES)


def add_input_file_arguments(parser) -> None:
    """The options ``--rig-assumptions FILE`` and ``--tank-test FILE`` of ``python -m validation`` and
    ``supercav rig`` (argparse destinations ``rig_assumptions``, ``tank_test``; None when not given)."""
    for name, option in (("rig_assumptions", "--rig-assumptions"), ("tank_test", "--tank-test")):
        variable, _, label = INPUT_FILES[name]
        parser.add_argument(option, type=Path, default=None, metavar="FILE",
                            help=f"{label} file to use instead of tank_data/{default_file(name).name} (schema of "
                                 f"tank_data/README.md; sets {variable} for the run)")


def check_input_files(rig_assumptions: str | Path | None = None, tank_test: str | Path | None = None) -> None:
    """Load the given files and, for an input not given (None), the file its environment variable of
    :data:`INPUT_FILES` alone selects (README: ``export SUPERCAV_RIG_ASSUMPTIONS=FILE``), so that a command stops
    before it runs anything on a file that does not load (it was a traceback, exit 1, later in the run). The
    repository's defaults are not loaded here.

    Used by ``python -m validation``, ``supercav rig`` (:func:`validation.report.run_on_input_files`) and
    ``supercav margins --rig``, which reads both files (the rig trim checks the towing speed against the tank
    test's and takes its immersion depth and air supply, ``validation.rig.case_setup``; the printout compares
    with its ricochet frequency).

    Raises
    ------
    TankDataError
        The loader's error: the file, the line and the field; for a file selected by its environment variable,
        the variable is named after the problem.
    """
    for name, given, load in (("rig_assumptions", rig_assumptions, load_rig_assumptions),
                              ("tank_test", tank_test, load_tank_test)):
        variable = INPUT_FILES[name][0]
        if given is not None:
            load(given)
        elif os.environ.get(variable):
            try:
                load()
            except TankDataError as error:
                raise TankDataError(error.path, error.line, error.field,
                                    f"{error.problem} (selected by the environment variable {variable})") from error


class TankDataError(ValueError):
    """A tank-data file is malformed.

    The message reads ``"<file>[:<line>]: <field>: <problem>"``; the parts are also attributes.

    Attributes
    ----------
    path : str
        The file.
    line : int or None
        1-based line number in the file (None when it cannot be located).
    field : str
        Dotted TOML key (``conditions.towing_speed.unit``) or CSV column name.
    """

    def __init__(self, path, line, field_name, problem):
        self.path = str(path)
        self.line = line
        self.field = field_name
        self.problem = problem
        where = f"{self.path}:{line}" if line is not None else self.path
        super().__init__(f"{where}: {field_name}: {problem}")


# --------------------------------------------------------------------------------------------
# Units
# --------------------------------------------------------------------------------------------

#: Accepted units per dimension and their factor to the SI unit (the first entry).
UNITS: dict[str, dict[str, float]] = {
    "length": {"m": 1.0, "mm": 1.0e-3},
    "angle": {"rad": 1.0, "deg": math.pi / 180.0},
    "speed": {"m/s": 1.0},
    "volume_flow": {"m^3/s": 1.0, "l/s": 1.0e-3},
    "frequency": {"Hz": 1.0},
    "pressure": {"Pa": 1.0, "kPa": 1.0e3},
    "mass": {"kg": 1.0},
    "inertia": {"kg m^2": 1.0},
    "time": {"s": 1.0},
    "dimensionless": {"1": 1.0},
    "pixels": {"px": 1.0},
    "count": {"1": 1.0},
    "force": {"N": 1.0, "kN": 1.0e3},
}


def si_unit(dimension: str) -> str:
    """SI unit (the first accepted unit) of ``dimension``."""
    return next(iter(UNITS[dimension]))


# --------------------------------------------------------------------------------------------
# Dataclasses (values in SI units and radians)
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Quantity:
    """One value with its SI unit and its source.

    Attributes
    ----------
    value : float
        In SI units (``unit``).
    unit : str
        SI unit of ``value``.
    source : str
        Where the value comes from (paper section/figure, data sheet), as written in the file.
    given : str
        The value as the file gives it, with the file's unit (e.g. ``"150.0 mm"``).
    """

    value: float
    unit: str
    source: str
    given: str


@dataclass(frozen=True)
class Interval:
    """A range ``[low, high]`` in SI units, with its source (the paper's "a ÷ b")."""

    low: float
    high: float
    unit: str
    source: str
    given: str

    def contains(self, value: float) -> bool:
        """True when ``low <= value <= high``."""
        return self.low <= value <= self.high


@dataclass(frozen=True)
class ValueList:
    """A list of values in SI units, with its source."""

    values: tuple[float, ...]
    unit: str
    source: str
    given: str


@dataclass(frozen=True)
class Tank:
    """The high-speed experimental tank of the IHM NAS of Ukraine ([P] section 2)."""

    name: str
    length: Quantity
    width: Quantity
    depth: Quantity


@dataclass(frozen=True)
class Suspension:
    """The suspension of the cavitator models ([P] section 2, Fig. 2)."""

    description: str
    pipe_outer_diameter: Quantity
    immersion_depth: Quantity


@dataclass(frozen=True)
class CavitatorModel:
    """A tested cavitator model ([P] section 2, Fig. 1). A disk is a cone of angle pi."""

    name: str
    shape: str
    cone_angle: Quantity
    base_diameter: Quantity


@dataclass(frozen=True)
class TestConditions:
    """Ranges of the towing tests ([P] section 2)."""

    towing_speed: Interval
    cavitation_number: Interval
    froude_number_diameter: Interval
    air_supply_rate: Interval
    force_test_cavitation_number: Quantity


@dataclass(frozen=True)
class Video:
    """The underwater video of [P] section 2."""

    camera: str
    frame_rate: Quantity
    width: Quantity
    height: Quantity
    source: str


@dataclass(frozen=True)
class Sensor:
    """A sensor of the tank's measuring system ([P] section 2)."""

    quantity: str
    kind: str
    manufacturer: str
    model: str
    location: str
    source: str
    measuring_range: Interval | None


@dataclass(frozen=True)
class RecordedRegime:
    """A motion regime of the pitch-free model recorded in the tank ([P] section 10).

    Attributes
    ----------
    name : str
        Classifier label (see ``validation.regimes.REGIMES``).
    description : str
        What the paper says of it.
    kind : str
        "steady" or "oscillating".
    source : str
        Paper section / figure.
    figure : str
        Paper figure showing it ("" if none).
    frequency : Quantity or None
        Oscillation frequency [Hz]; only the ricochet has one in [P].
    starting_data : str
        What the paper says of the starting data that led to it.
    agreement_reported : str
        What the paper says of the agreement of calculation and experiment.
    series : tuple of Path
        Recorded time series of this regime (absolute paths; empty: the paper prints none).
    refused : tuple of RefusedSeries
        Series listed for this regime that the loader refused (a user's file, not the paper's data: it does
        not stop the load; the report's rig part makes each a failing check, :mod:`validation.recorded_runs`).
    """

    name: str
    description: str
    kind: str
    source: str
    figure: str
    frequency: Quantity | None
    starting_data: str
    agreement_reported: str
    series: tuple[Path, ...]
    refused: tuple[RefusedSeries, ...] = ()


@dataclass(frozen=True)
class RefusedSeries:
    """A series listed in ``tank_test.toml`` that the loader refused: missing, malformed (:func:`load_time_series`)
    or not recorded (``# recorded: false``).

    Attributes
    ----------
    path : Path
        The listed file (absolute; it may not exist).
    error : TankDataError
        Why: the loader's error, naming the file, the line and the field.
    """

    path: Path
    error: TankDataError


@dataclass(frozen=True)
class PitchRig:
    """The pitch-free rig as the paper describes it ([P] section 10, Fig. 14); no numbers in [P]."""

    description: str
    degrees_of_freedom: str
    cavitators_tested: str
    fins: str
    source: str


@dataclass(frozen=True)
class TankTest:
    """The tank test of [P] sections 2 and 10, as loaded from ``tank_test.toml``."""

    path: Path
    paper: str
    tank: Tank
    suspension: Suspension
    cavitators: tuple[CavitatorModel, ...]
    rotary_angles: ValueList
    conditions: TestConditions
    video: Video
    sensors: tuple[Sensor, ...]
    rig: PitchRig
    regimes: tuple[RecordedRegime, ...]

    def regime(self, name: str) -> RecordedRegime:
        """The recorded regime called ``name`` (KeyError if absent)."""
        for regime in self.regimes:
            if regime.name == name:
                return regime
        raise KeyError(f"TankTest.regime: no recorded regime {name!r}; "
                       f"have {[r.name for r in self.regimes]}")

    def refused_series(self) -> list[tuple[str, RefusedSeries]]:
        """(regime name, refused series) of every listed series the loader refused, in the order of the regimes."""
        return [(regime.name, item) for regime in self.regimes for item in regime.refused]

    def cavitator(self, name: str) -> CavitatorModel:
        """The cavitator model called ``name`` (KeyError if absent)."""
        for cavitator in self.cavitators:
            if cavitator.name == name:
                return cavitator
        raise KeyError(f"TankTest.cavitator: no cavitator {name!r}; "
                       f"have {[c.name for c in self.cavitators]}")


@dataclass(frozen=True)
class AssumedValue:
    """A rig quantity the paper does not give: the value, why it was chosen (or, in a user's file, who measured
    it), what it affects."""

    name: str
    value: float
    unit: str
    given: str
    reason: str
    affects: str
    basis: str

    @property
    def measured(self) -> bool:
        """True when the reason starts with :data:`MEASURED_TAG` (a user's file: measured by the user)."""
        return self.reason.lstrip().startswith(MEASURED_TAG)


@dataclass(frozen=True)
class RigAssumptions:
    """Assumed quantities of the pitch-free tank model (``rig_assumptions.toml``). ALL ASSUMED.

    Every attribute is in SI units / radians; ``entries`` holds the reason and what each affects.
    Stations are distances along the model axis measured aft from the cavitator base plane [m].
    """

    path: Path
    model_length: float                 # [m]
    body_diameter: float                # [m]
    mass: float                         # [kg]
    pitch_inertia_about_pivot: float    # [kg m^2]
    pivot_station: float                # [m]
    mass_centre_station: float          # [m]
    cavitator_cone_angle: float         # [rad]
    cavitator_base_diameter: float      # [m]
    cavitator_rotary_angle: float       # [rad]
    fin_count: int                      # [1] fins acting in pitch (horizontal pair)
    fin_span: float                     # [m] from the body surface to the tip
    fin_chord: float                    # [m]
    fin_station: float                  # [m] station of the fin quarter chord
    towing_speed: float                 # [m/s] default speed of a single rig run
    map_start_pitch: tuple[float, ...]  # [rad] regime-map grid
    map_towing_speed: tuple[float, ...]  # [m/s] regime-map grid
    map_cone_angle: tuple[float, ...]   # [rad] regime-map grid
    entries: dict[str, AssumedValue] = field(default_factory=dict)

    def measured_names(self) -> list[str]:
        """The entries marked ``MEASURED`` (only a user's file, ``status = "USER"``, has any), in file order."""
        return [name for name, entry in self.entries.items() if entry.measured]


# --------------------------------------------------------------------------------------------
# TOML helpers
# --------------------------------------------------------------------------------------------

def _read_text(path: Path) -> str:
    """The text of a tank-data file: UTF-8, with or without the byte-order mark a spreadsheet writes.

    Raises
    ------
    TankDataError
        No such file, a directory, or bytes that are not UTF-8 (their line and value named).
    """
    if path.is_dir():
        raise TankDataError(path, None, "<file>", "is a directory, not a file")
    if not path.is_file():
        raise TankDataError(path, None, "<file>", "file not found")
    raw = path.read_bytes()
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise TankDataError(path, raw.count(b"\n", 0, error.start) + 1, "<file>",
                            f"not UTF-8 text (byte 0x{raw[error.start]:02x}); save the file as UTF-8") from None


def _read_toml(path: Path) -> tuple[dict, list[str]]:
    """Parse ``path``; a syntax error becomes a TankDataError with tomllib's line."""
    path = Path(path)
    text = _read_text(path)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        match = re.search(r"line (\d+)", str(exc))
        line = int(match.group(1)) if match else None
        raise TankDataError(path, line, "<syntax>", f"invalid TOML: {exc}") from None
    return data, text.splitlines()


_TABLE_HEADER = re.compile(r"^\s*\[\[?\s*([A-Za-z0-9_.\-]+)\s*\]\]?\s*(#.*)?$")


def _line_of(lines: list[str], dotted: str) -> int | None:
    """Best-effort 1-based line of a dotted TOML key (first match inside its table).

    Handles ``[table]`` / ``[[array]]`` headers, ``key = ...`` lines and keys of inline tables
    (``key = { unit = "m" }``). Array indices in ``dotted`` (``cavitators[2].name``) pick the n-th
    ``[[cavitators]]`` block.
    """
    parts = [p for p in re.split(r"\.(?![^\[]*\])", dotted) if p]
    steps: list[tuple[str, int | None]] = []
    for part in parts:
        m = re.fullmatch(r"([^\[]+)(?:\[(\d+)\])?", part)
        if not m:
            return None
        steps.append((m.group(1), int(m.group(2)) if m.group(2) is not None else None))
    # Find the table header that covers the longest prefix, then the key below it.
    start = 0
    end = len(lines)
    consumed = 0
    for depth in range(len(steps), 0, -1):
        header = ".".join(name for name, _ in steps[:depth])
        index = steps[depth - 1][1]
        hits = [i for i, text in enumerate(lines)
                if (m := _TABLE_HEADER.match(text)) and m.group(1) == header]
        if hits:
            pick = hits[index] if index is not None and index < len(hits) else hits[0]
            start = pick
            following = [i for i, text in enumerate(lines) if i > pick and _TABLE_HEADER.match(text)]
            end = following[0] if following else len(lines)
            consumed = depth
            break
    remaining = [name for name, _ in steps[consumed:]]
    if not remaining:
        return start + 1
    line_index = None
    search_from = start
    for position, name in enumerate(remaining):
        pattern = re.compile(r"(^|[{,\s])" + re.escape(name) + r"\s*=")
        found = None
        if position == 0:   # a key of the table itself starts its line: not a key of an inline table above it
            own = re.compile(r"^\s*" + re.escape(name) + r"\s*=")
            found = next((i for i in range(search_from, end) if own.search(lines[i])), None)
        for i in range(search_from, end) if found is None else ():
            if pattern.search(lines[i]):
                found = i
                break
        if found is None:
            return line_index + 1 if line_index is not None else (start + 1 if consumed else None)
        line_index = found
        search_from = found
    return line_index + 1


class _TomlContext:
    """Carries the file path and lines so that every check can name file, line and field."""

    def __init__(self, path: Path, lines: list[str]):
        self.path = Path(path)
        self.lines = lines

    def error(self, dotted: str, problem: str) -> TankDataError:
        return TankDataError(self.path, _line_of(self.lines, dotted), dotted, problem)

    def table(self, data: dict, dotted: str, required: set[str], optional: set[str] = frozenset()):
        """Check that ``data`` is a table with exactly the allowed keys."""
        if not isinstance(data, dict):
            raise self.error(dotted, f"expected a table, got {type(data).__name__}")
        allowed = required | set(optional)
        for key in data:   # first: a misspelt key is named at its own line, not as the key it misses
            if key not in allowed:
                name = f"{dotted}.{key}" if dotted else key
                raise self.error(name, f"unknown key (allowed: {', '.join(sorted(allowed))})")
        for key in sorted(required - set(data)):
            name = f"{dotted}.{key}" if dotted else key
            raise TankDataError(self.path, _line_of(self.lines, dotted) if dotted else None, name,
                                "required key is missing")
        if "note" in allowed and "note" in data and not isinstance(data["note"], str):
            name = f"{dotted}.note" if dotted else "note"
            raise self.error(name, f"expected a string, got {data['note']!r}")
        return data

    def text(self, data: dict, dotted: str, key: str, required: bool = True) -> str:
        name = f"{dotted}.{key}" if dotted else key
        if key not in data:
            if required:
                raise TankDataError(self.path, _line_of(self.lines, dotted) if dotted else None,
                                    name, "required key is missing")
            return ""
        value = data[key]
        if not isinstance(value, str):
            raise self.error(name, f"expected a string, got {value!r}")
        if required and not value.strip():
            raise self.error(name, "must not be empty")
        return value

    def _unit(self, spec: dict, dotted: str, dimension: str) -> float:
        if "unit" not in spec:
            raise self.error(dotted, f"{dotted}.unit: required key is missing "
                             f"(expected one of {list(UNITS[dimension])})")
        unit = spec["unit"]
        if not isinstance(unit, str):   # a TOML array or table is not hashable: named, not a raw TypeError
            raise self.error(f"{dotted}.unit", f"expected a string, got {unit!r} "
                             f"(expected one of {list(UNITS[dimension])})")
        if unit not in UNITS[dimension]:
            raise self.error(f"{dotted}.unit", f"unit {unit!r} is not a unit of {dimension} "
                             f"(expected one of {list(UNITS[dimension])})")
        return UNITS[dimension][unit]

    def _number(self, spec: dict, dotted: str, key: str, valid: str = "") -> float:
        """``spec[key]`` as a float; ``valid``: the valid range in words, for the message of a NaN or inf."""
        value = spec[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.error(f"{dotted}.{key}", f"expected a number, got {value!r}")
        if not math.isfinite(value):
            raise self.error(f"{dotted}.{key}",
                             f"{value!r} is not finite" + (f" (valid range {valid})" if valid else ""))
        return float(value)

    @staticmethod
    def _range_text(low: float, high: float, factor: float, unit: str) -> str:
        """``[low, high] unit`` in the file's unit (``low``, ``high`` in SI), as :meth:`_check_range` writes it."""
        return f"[{low / factor:g}, {high / factor:g}] {unit}"

    def _check_range(self, dotted: str, key: str, value_si: float, given: float, unit: str,
                     low: float, high: float, dimension: str):
        if not low <= value_si <= high:
            factor = UNITS[dimension][unit]
            raise self.error(f"{dotted}.{key}", f"{given:g} {unit} is outside the valid range "
                                                f"{self._range_text(low, high, factor, unit)}")

    def quantity(self, data: dict, dotted: str, dimension: str, low: float, high: float,
                 source_key: str = "source") -> Quantity:
        """``{value, unit, source}`` -> Quantity in SI; range ``[low, high]`` in SI."""
        spec = self.table(data, dotted, {"value", "unit", source_key}, {"note"})
        factor = self._unit(spec, dotted, dimension)
        given = self._number(spec, dotted, "value", self._range_text(low, high, factor, spec["unit"]))
        self._check_range(dotted, "value", given * factor, given, spec["unit"], low, high, dimension)
        source = self.text(spec, dotted, source_key)
        return Quantity(given * factor, si_unit(dimension), source, f"{given:g} {spec['unit']}")

    def interval(self, data: dict, dotted: str, dimension: str, low: float, high: float) -> Interval:
        """``{min, max, unit, source}`` -> Interval in SI; both ends within ``[low, high]``."""
        spec = self.table(data, dotted, {"min", "max", "unit", "source"}, {"note"})
        factor = self._unit(spec, dotted, dimension)
        unit = spec["unit"]
        lo = self._number(spec, dotted, "min", self._range_text(low, high, factor, unit))
        hi = self._number(spec, dotted, "max", self._range_text(low, high, factor, unit))
        self._check_range(dotted, "min", lo * factor, lo, unit, low, high, dimension)
        self._check_range(dotted, "max", hi * factor, hi, unit, low, high, dimension)
        if hi < lo:
            raise self.error(f"{dotted}.max", f"max = {hi:g} is below min = {lo:g} {unit}")
        return Interval(lo * factor, hi * factor, si_unit(dimension), self.text(spec, dotted, "source"),
                        f"{lo:g} to {hi:g} {unit}")

    def value_list(self, data: dict, dotted: str, dimension: str, low: float, high: float,
                   source_key: str = "source") -> ValueList:
        """``{values = [...], unit, source}`` -> ValueList in SI."""
        spec = self.table(data, dotted, {"values", "unit", source_key}, {"note"})
        factor = self._unit(spec, dotted, dimension)
        raw = spec["values"]
        if not isinstance(raw, list) or not raw:
            raise self.error(f"{dotted}.values", f"expected a non-empty list of numbers, got {raw!r}")
        values = []
        for i, item in enumerate(raw):
            if isinstance(item, bool) or not isinstance(item, (int, float)) or not math.isfinite(item):
                raise self.error(f"{dotted}.values", f"item {i} = {item!r} is not a finite number (valid range "
                                 f"{self._range_text(low, high, factor, spec['unit'])})")
            self._check_range(dotted, "values", item * factor, item, spec["unit"], low, high, dimension)
            values.append(float(item) * factor)
        return ValueList(tuple(values), si_unit(dimension), self.text(spec, dotted, source_key),
                         f"{raw} {spec['unit']}")


# --------------------------------------------------------------------------------------------
# tank_test.toml
# --------------------------------------------------------------------------------------------

_INF = math.inf
_DEG = math.pi / 180.0
#: Valid range of a towing speed of the tank [m/s], shared by every towing speed the tank data give: the tank
#: test's ``conditions.towing_speed``, the rig file's ``towing_speed`` and regime-map speeds, a series'
#: ``# towing_speed_m_s:`` line (and the upper bound of its column, :data:`SERIES_COLUMNS`). [P] section 2 tows at
#: 7-10 m/s; 20 m/s is a plausibility bound (the rig file's since the first version, twice the paper's highest), not
#: a carriage limit from a source; 1 m/s is the FMU's lowest ``initial_speed``. It is not the FMU's interface range of
#: ``initial_speed`` (1-400 m/s, the full-scale vehicle of [P] section 5), which ``validation.rig.rig_parameters``
#: (``supercav rig --speed``, studies) keeps accepting. tank_data/README.md, "Towing speed ranges".
TOWING_SPEED_RANGE = (1.0, 20.0)
REGIME_NAMES = ("lower_wall_planing", "upper_wall_planing", "ricochet", "no_contact", "undetermined")
#: The recorded regime whose frequency the rig part compares with (required in a tank test, with its frequency).
RICOCHET_NAME = REGIME_NAMES[2]


#: Quantities a sensor may measure, and the dimension of its measuring range.
SENSOR_QUANTITIES = {"cavity_pressure": "pressure", "air_supply_rate": "volume_flow",
                     "cavitator_force": "force"}


def _load_sensor(ctx: _TomlContext, data: dict, dotted: str) -> Sensor:
    ctx.table(data, dotted, {"quantity", "kind", "manufacturer", "model", "location", "source"},
              {"range", "note"})
    quantity = ctx.text(data, dotted, "quantity")
    if quantity not in SENSOR_QUANTITIES:
        raise ctx.error(f"{dotted}.quantity", f"{quantity!r} is not one of {list(SENSOR_QUANTITIES)}")
    measuring_range = None
    if "range" in data:
        measuring_range = ctx.interval(data["range"], f"{dotted}.range", SENSOR_QUANTITIES[quantity],
                                       -_INF, _INF)
    return Sensor(quantity, *(ctx.text(data, dotted, k) for k in
                              ("kind", "manufacturer", "model", "location", "source")),
                  measuring_range=measuring_range)


def _load_regime(ctx: _TomlContext, data: dict, dotted: str, base: Path) -> RecordedRegime:
    ctx.table(data, dotted, {"name", "description", "kind", "source", "starting_data",
                             "agreement_reported", "series"}, {"figure", "frequency", "note"})
    name = ctx.text(data, dotted, "name")
    if name not in REGIME_NAMES[:3]:
        raise ctx.error(f"{dotted}.name", f"{name!r} is not a recorded regime name "
                        f"(expected one of {list(REGIME_NAMES[:3])})")
    kind = ctx.text(data, dotted, "kind")
    if kind not in ("steady", "oscillating"):
        raise ctx.error(f"{dotted}.kind", f"{kind!r} is not 'steady' or 'oscillating'")
    expected_kind = "oscillating" if name == RICOCHET_NAME else "steady"
    if kind != expected_kind:
        raise ctx.error(f"{dotted}.kind", f"{kind!r}: the regime {name!r} is {expected_kind!r} ([P] section 10)")
    frequency = None
    if "frequency" in data:
        if kind == "steady":
            raise ctx.error(f"{dotted}.frequency", f"a steady regime ({name!r}) has no frequency; only the ricochet "
                                                   f"has one")
        frequency = ctx.quantity(data["frequency"], f"{dotted}.frequency", "frequency", 0.0, 1.0e3)
    elif name == RICOCHET_NAME:   # the rig part's frequency checks compare with it (validation/rig.py)
        raise TankDataError(ctx.path, _line_of(ctx.lines, dotted), f"{dotted}.frequency",
                            "required key is missing: the ricochet's frequency ([P] section 10: f = 4.6 Hz), "
                            "with which the rig part compares the simulated one")
    series_raw = data["series"]
    if not isinstance(series_raw, list) or not all(isinstance(s, str) for s in series_raw):
        raise ctx.error(f"{dotted}.series", f"expected a list of CSV paths, got {series_raw!r}")
    series, refused = [], []
    for item in series_raw:
        path = (base / item).resolve()
        try:
            _check_listed_series(ctx, f"{dotted}.series", item, path, base)
        except TankDataError as error:   # a user's series: refused alone, the tank test still loads
            refused.append(RefusedSeries(path, error))
        else:
            series.append(path)
    return RecordedRegime(name=name, description=ctx.text(data, dotted, "description"), kind=kind,
                          source=ctx.text(data, dotted, "source"),
                          figure=ctx.text(data, dotted, "figure", required=False),
                          frequency=frequency, starting_data=ctx.text(data, dotted, "starting_data"),
                          agreement_reported=ctx.text(data, dotted, "agreement_reported"),
                          series=tuple(series), refused=tuple(refused))


def _check_listed_series(ctx: _TomlContext, dotted: str, item: str, path: Path, base: Path) -> None:
    """Raise TankDataError unless the listed series ``item`` (``path``) exists, loads in its schema and is
    recorded. An absolute path, or one whose '..' leads out of ``base``, is refused before anything is read."""
    if Path(item).is_absolute():
        raise ctx.error(dotted, f"time-series path {item!r} is an absolute path: a series path is relative to the "
                                f"folder of this file ({base}), e.g. 'series/<name>.csv'")
    if os.path.normpath(item).split(os.sep)[0] == os.pardir:
        raise ctx.error(dotted, f"time-series path {item!r} leaves the folder of this file ({base}): a series path "
                                f"is relative to it and inside it, e.g. 'series/<name>.csv'")
    if path.is_dir():
        raise ctx.error(dotted, f"time-series path {item!r} is a directory, not a CSV file (in {base}; a series path "
                                f"names a file, e.g. 'series/<name>.csv')")
    if not path.is_file():
        raise ctx.error(dotted, f"time-series file {item!r} not found in {base} (a series path is relative to the "
                                f"folder of this file, e.g. 'series/<name>.csv')")
    # the series itself, in its schema (a malformed one raises naming its own file, line and column)
    if not load_time_series(path).attrs["recorded"]:
        raise ctx.error(dotted, f"{item!r} says '# recorded: false': a regime lists only measured series")


def load_tank_test(path: str | Path | None = None) -> TankTest:
    """Load and check the tank-test description (``tank_data/tank_test.toml`` by default).

    Parameters
    ----------
    path : str or Path, optional
        TOML file in the schema of ``tank_data/README.md``; default :func:`selected_file` ``("tank_test")``:
        the file ``SUPERCAV_TANK_TEST`` names, else ``tank_data/tank_test.toml``.

    Returns
    -------
    TankTest
        Values in SI units and radians, each with its source.

    Raises
    ------
    TankDataError
        Missing or unknown key, wrong unit, non-finite or out-of-range value, bad TOML, a ``series`` entry that is
        not a list of paths or whose file name cannot name a check (or names two); the message names the file, the
        line and the field.

    Notes
    -----
    A listed series file that is missing, malformed or not recorded, or listed by an absolute path or one leaving
    the file's folder, does not raise: the paper's data still load,
    and the series is in its regime's ``refused`` with the loader's error (every user of the tank test keeps
    working; the report's rig part makes it a failing check of that series, :mod:`validation.recorded_runs`).
    ``TankTest.refused_series()`` lists them all.
    """
    path = Path(path) if path is not None else selected_file("tank_test")
    data, lines = _read_toml(path)
    ctx = _TomlContext(path, lines)
    top = {"schema", "paper", "tank", "suspension", "cavitators", "rotary_angles", "conditions",
           "video", "sensors", "rig", "regimes"}
    ctx.table(data, "", top, {"note"})
    if data["schema"] != TANK_TEST_SCHEMA:
        raise ctx.error("schema", f"{data['schema']!r} is not {TANK_TEST_SCHEMA!r}")

    t = ctx.table(data["tank"], "tank", {"name", "length", "width", "depth"})
    tank = Tank(ctx.text(t, "tank", "name"),
                ctx.quantity(t["length"], "tank.length", "length", 1.0, 1.0e4),
                ctx.quantity(t["width"], "tank.width", "length", 0.1, 1.0e3),
                ctx.quantity(t["depth"], "tank.depth", "length", 0.1, 1.0e3))

    s = ctx.table(data["suspension"], "suspension",
                  {"description", "pipe_outer_diameter", "immersion_depth"})
    suspension = Suspension(
        ctx.text(s, "suspension", "description"),
        ctx.quantity(s["pipe_outer_diameter"], "suspension.pipe_outer_diameter", "length", 1e-3, 1.0),
        ctx.quantity(s["immersion_depth"], "suspension.immersion_depth", "length", 0.0,
                     tank.depth.value))

    if not isinstance(data["cavitators"], list) or not data["cavitators"]:
        raise ctx.error("cavitators", "expected one or more [[cavitators]] tables")
    cavitators = []
    for i, c in enumerate(data["cavitators"]):
        dotted = f"cavitators[{i}]"
        ctx.table(c, dotted, {"name", "shape", "cone_angle", "base_diameter"}, {"note"})
        shape = ctx.text(c, dotted, "shape")
        if shape not in ("cone", "disk"):
            raise ctx.error(f"{dotted}.shape", f"{shape!r} is not 'cone' or 'disk'")
        cone = ctx.quantity(c["cone_angle"], f"{dotted}.cone_angle", "angle", 0.0, math.pi)
        if shape == "disk" and not math.isclose(cone.value, math.pi):
            raise ctx.error(f"{dotted}.cone_angle", f"a disk has cone angle 180 deg, got {cone.given}")
        name = ctx.text(c, dotted, "name")
        if name in (earlier.name for earlier in cavitators):   # TankTest.cavitator(name) would find the first only
            raise ctx.error(f"{dotted}.name", f"cavitator names repeat: {name!r} is also an earlier cavitator's")
        cavitators.append(CavitatorModel(
            name, shape, cone,
            ctx.quantity(c["base_diameter"], f"{dotted}.base_diameter", "length", 1e-3, 1.0)))

    rotary = ctx.value_list(data["rotary_angles"], "rotary_angles", "angle", -45 * _DEG, 45 * _DEG)

    c = ctx.table(data["conditions"], "conditions",
                  {"towing_speed", "cavitation_number", "froude_number_diameter",
                   "air_supply_rate", "force_test_cavitation_number"})
    conditions = TestConditions(
        ctx.interval(c["towing_speed"], "conditions.towing_speed", "speed", *TOWING_SPEED_RANGE),
        ctx.interval(c["cavitation_number"], "conditions.cavitation_number", "dimensionless", 0.0, 1.0),
        ctx.interval(c["froude_number_diameter"], "conditions.froude_number_diameter",
                     "dimensionless", 0.0, 1.0e3),
        ctx.interval(c["air_supply_rate"], "conditions.air_supply_rate", "volume_flow", 0.0, 1.0),
        ctx.quantity(c["force_test_cavitation_number"], "conditions.force_test_cavitation_number",
                     "dimensionless", 0.0, 1.0))

    v = ctx.table(data["video"], "video", {"camera", "frame_rate", "width", "height", "source"})
    video = Video(ctx.text(v, "video", "camera"),
                  ctx.quantity(v["frame_rate"], "video.frame_rate", "frequency", 1.0, 1.0e5),
                  ctx.quantity(v["width"], "video.width", "pixels", 1.0, 1.0e5),
                  ctx.quantity(v["height"], "video.height", "pixels", 1.0, 1.0e5),
                  ctx.text(v, "video", "source"))

    if not isinstance(data["sensors"], list):
        raise ctx.error("sensors", "expected [[sensors]] tables")
    sensors = tuple(_load_sensor(ctx, item, f"sensors[{i}]") for i, item in enumerate(data["sensors"]))

    r = ctx.table(data["rig"], "rig",
                  {"description", "degrees_of_freedom", "cavitators_tested", "fins", "source"})
    rig = PitchRig(*(ctx.text(r, "rig", k) for k in
                     ("description", "degrees_of_freedom", "cavitators_tested", "fins", "source")))

    if not isinstance(data["regimes"], list) or not data["regimes"]:
        raise ctx.error("regimes", "expected one or more [[regimes]] tables")
    regimes = tuple(_load_regime(ctx, item, f"regimes[{i}]", path.parent)
                    for i, item in enumerate(data["regimes"]))
    names = [reg.name for reg in regimes]
    if len(set(names)) != len(names):
        raise ctx.error("regimes", f"regime names repeat: {names}")
    if RICOCHET_NAME not in names:
        raise ctx.error("regimes", f"no {RICOCHET_NAME!r} regime (have {names}): the rig part compares with its "
                                   f"frequency ([P] section 10)")
    stems: dict[str, str] = {}
    for i, regime in enumerate(regimes):
        listed = list(regime.series) + [item.path for item in regime.refused]
        for series_path in listed:   # the stem names the series' checks and figure in the report
            if not SERIES_STEM.fullmatch(series_path.stem):
                raise ctx.error(f"regimes[{i}].series", f"{series_path.name!r}: a series file name must be ASCII "
                                                        f"letters, digits, '_', '-' or '.' before '.csv'")
            if series_path.stem in stems:
                raise ctx.error(f"regimes[{i}].series", f"{series_path.name!r} is listed twice or shares its name "
                                                        f"with {stems[series_path.stem]!r}: each listed series "
                                                        f"needs its own file name")
            stems[series_path.stem] = str(series_path)

    return TankTest(path=path, paper=ctx.text(data, "", "paper"), tank=tank, suspension=suspension,
                    cavitators=tuple(cavitators), rotary_angles=rotary, conditions=conditions,
                    video=video, sensors=sensors, rig=rig, regimes=regimes)


# --------------------------------------------------------------------------------------------
# rig_assumptions.toml
# --------------------------------------------------------------------------------------------

#: Schema of rig_assumptions.toml: key -> (dimension, low, high) with bounds in SI.
RIG_ASSUMPTION_FIELDS: dict[str, tuple[str, float, float]] = {
    "model_length": ("length", 0.05, 3.0),
    "body_diameter": ("length", 0.005, 0.5),
    "mass": ("mass", 0.01, 100.0),
    "pitch_inertia_about_pivot": ("inertia", 1e-6, 100.0),
    "pivot_station": ("length", 0.0, 3.0),
    "mass_centre_station": ("length", 0.0, 3.0),
    "cavitator_cone_angle": ("angle", 30 * _DEG, math.pi),
    "cavitator_base_diameter": ("length", 1e-3, 0.5),
    "cavitator_rotary_angle": ("angle", -20 * _DEG, 20 * _DEG),
    "fin_count": ("count", 0.0, 8.0),
    "fin_span": ("length", 0.0, 0.5),
    "fin_chord": ("length", 0.0, 0.5),
    "fin_station": ("length", 0.0, 3.0),
    "towing_speed": ("speed", *TOWING_SPEED_RANGE),
}

#: Regime-map grid lists of rig_assumptions.toml: key -> (dimension, low, high) in SI.
RIG_MAP_FIELDS: dict[str, tuple[str, float, float]] = {
    "start_pitch": ("angle", -30 * _DEG, 30 * _DEG),
    "towing_speed": ("speed", *TOWING_SPEED_RANGE),
    "cone_angle": ("angle", 30 * _DEG, math.pi),
}


#: First word of every ``reason`` in rig_assumptions.toml.
ASSUMED_TAG = "ASSUMED"
#: First word of a ``reason`` in a user's rig file for a value the user measured on the real model.
MEASURED_TAG = "MEASURED"
#: ``status`` of the repository's file (every value assumed) and of a user's file (each value ASSUMED or MEASURED).
RIG_STATUSES = {"ASSUMED": (ASSUMED_TAG,), "USER": (ASSUMED_TAG, MEASURED_TAG)}


def load_rig_assumptions(path: str | Path | None = None) -> RigAssumptions:
    """Load the ASSUMED rig quantities (``tank_data/rig_assumptions.toml`` by default).

    Each entry of ``[assumed.<name>]`` must give ``value``, ``unit``, ``reason`` (starting with
    ``ASSUMED``) and ``affects`` (optional ``basis``: the arithmetic behind the value);
    ``[regime_map]`` gives the default grid. A user's file (``status = "USER"``) may also start a reason with
    ``MEASURED`` (a value the user measured on the real model, with who and how: not the paper's);
    the repository's file (``status = "ASSUMED"``) may not.

    Parameters
    ----------
    path : str or Path, optional
        TOML file in the schema of ``tank_data/README.md``; default :func:`selected_file`
        ``("rig_assumptions")``: the file ``SUPERCAV_RIG_ASSUMPTIONS`` names, else
        ``tank_data/rig_assumptions.toml``.

    Raises
    ------
    TankDataError
        As :func:`load_tank_test`; also when an entry has no reason, a reason that does not start with
        ``ASSUMED`` (or, with ``status = "USER"``, ``MEASURED``), or no "affects".
    """
    path = Path(path) if path is not None else selected_file("rig_assumptions")
    data, lines = _read_toml(path)
    ctx = _TomlContext(path, lines)
    ctx.table(data, "", {"schema", "status", "assumed", "regime_map"}, {"note"})
    if data["schema"] != RIG_ASSUMPTIONS_SCHEMA:
        raise ctx.error("schema", f"{data['schema']!r} is not {RIG_ASSUMPTIONS_SCHEMA!r}")
    if not isinstance(data["status"], str):
        raise ctx.error("status", f"expected a string, 'ASSUMED' or 'USER', got {data['status']!r}")
    if data["status"] not in RIG_STATUSES:
        raise ctx.error("status", f"must be 'ASSUMED' (these values are not from the paper) or 'USER' (a user's "
                        f"file whose reasons say ASSUMED or MEASURED), got {data['status']!r}")
    tags = RIG_STATUSES[data["status"]]
    assumed = ctx.table(data["assumed"], "assumed", set(RIG_ASSUMPTION_FIELDS))
    entries: dict[str, AssumedValue] = {}
    values: dict[str, float] = {}
    for key, (dimension, low, high) in RIG_ASSUMPTION_FIELDS.items():
        dotted = f"assumed.{key}"
        spec = ctx.table(assumed[key], dotted, {"value", "unit", "reason", "affects"}, {"basis", "note"})
        q = ctx.quantity({k: spec[k] for k in ("value", "unit", "reason")}, dotted, dimension,
                         low, high, source_key="reason")
        if not q.source.lstrip().startswith(tags):
            allowed = " or ".join(repr(tag) for tag in tags)
            raise ctx.error(f"{dotted}.reason", f"must start with {allowed} with status = {data['status']!r} (the "
                                                f"paper gives none of these values; a value fitted on the tank is "
                                                f"reported as calibrated by the rig module, not stored here; a "
                                                f"user's measured value goes in a file of status 'USER')")
        affects = ctx.text(spec, dotted, "affects")
        basis = ctx.text(spec, dotted, "basis", required=False)
        entries[key] = AssumedValue(key, q.value, q.unit, q.given, q.source, affects, basis)
        values[key] = q.value
    if values["fin_count"] != int(values["fin_count"]):
        raise ctx.error("assumed.fin_count.value", f"{values['fin_count']!r} is not a whole number")
    for station in ("pivot_station", "mass_centre_station", "fin_station"):
        if values[station] > values["model_length"]:
            raise ctx.error(f"assumed.{station}.value",
                            f"station {values[station]:g} m lies beyond the model length "
                            f"{values['model_length']:g} m")
    grid = ctx.table(data["regime_map"], "regime_map", set(RIG_MAP_FIELDS) | {"reason"})
    ctx.text(grid, "regime_map", "reason")
    lists = {key: ctx.value_list(grid[key], f"regime_map.{key}", dim, lo, hi, source_key="reason").values
             for key, (dim, lo, hi) in RIG_MAP_FIELDS.items()}
    return RigAssumptions(path=path, **{k: v for k, v in values.items() if k != "fin_count"},
                          fin_count=int(values["fin_count"]),
                          map_start_pitch=lists["start_pitch"], map_towing_speed=lists["towing_speed"],
                          map_cone_angle=lists["cone_angle"], entries=entries)


# --------------------------------------------------------------------------------------------
# Time series (CSV)
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class SeriesColumn:
    """A recognised time-series column: its unit, valid range and meaning."""

    unit: str
    low: float
    high: float
    description: str


#: Recognised columns of a time-series CSV (the unit is part of the name).
SERIES_COLUMNS: dict[str, SeriesColumn] = {
    "time_s": SeriesColumn("s", 0.0, 1.0e4, "time from the start of the record"),
    "pitch_deg": SeriesColumn("deg", -90.0, 90.0, "pitch angle psi of the model axis, > 0 nose up"),
    "pitch_rate_deg_s": SeriesColumn("deg/s", -1.0e4, 1.0e4, "pitch rate omega_z, > 0 nose up"),
    "cavity_pressure_Pa": SeriesColumn("Pa", 0.0, 1.0e6, "absolute cavity pressure p_c"),
    "cavity_gauge_pressure_Pa": SeriesColumn(
        "Pa", -1.0e5, 1.0e5, "cavity pressure minus atmospheric pressure (what a differential "
        "sensor vented to the atmosphere reads)"),
    "cavitation_number": SeriesColumn("1", 0.0, 10.0, "sigma = 2 (p_inf - p_c) / (rho V^2)"),
    "depth_m": SeriesColumn("m", -10.0, 100.0, "depth of the pivot below the free surface, > 0 below"),
    "towing_speed_m_s": SeriesColumn("m/s", 0.0, TOWING_SPEED_RANGE[1],
                                     "carriage speed (0 allowed: a record may hold the carriage at rest)"),
    "air_supply_rate_m3_s": SeriesColumn("m^3/s", 0.0, 1.0, "air supply rate Q_in"),
    "cavity_length_m": SeriesColumn("m", 0.0, 100.0, "cavity length from the cavitator"),
    "wall_contact": SeriesColumn(
        "1", 0.0, 3.0, "afterbody contact with the cavity wall, the FMU output's code "
        "(supercav_fmu/interface.py): 0 none, 1 lower wall, 2 upper wall, 3 elsewhere (side wall)"),
}

#: Codes of ``wall_contact`` (as the FMU output: 0 none, 1 lower, 2 upper, 3 side wall).
WALL_CONTACT_CODES = (0.0, 1.0, 2.0, 3.0)

_HEADER_KEYS = ("source", "recorded", "units")
#: The file stems a listed series may have (they name its checks ``tank/series/<stem>/...`` and its figure).
SERIES_STEM = re.compile(r"[A-Za-z0-9_.\-]+")

#: Optional header lines of a series: the starting data of the recorded run, with which the report's rig part
#: simulates it for the comparison (:mod:`validation.recorded_runs`): name -> (unit, low, high). The ranges are
#: the ones a rig run accepts, defined here once: ``validation.rig.rig_parameters`` / ``rig_inputs`` check
#: the start pitch, cone and rotary angle against them; the speed's is the tank's, :data:`TOWING_SPEED_RANGE`
#: (a recorded run of the tank, not the FMU's wider ``initial_speed`` range that ``rig_parameters`` checks).
SERIES_RUN_KEYS: dict[str, tuple[str, float, float]] = {
    "start_pitch_deg": ("deg", -30.0, 30.0),
    "towing_speed_m_s": ("m/s", *TOWING_SPEED_RANGE),
    "rotary_angle_deg": ("deg", -20.0, 20.0),
    "cone_angle_deg": ("deg", 30.0, 180.0),
}


def _parse_header(path: Path, lines: list[str]) -> tuple[dict[str, tuple[str, int]], int]:
    """Read the ``# key: value`` header; returns {key: (value, line)} and the first data line index."""
    header: dict[str, tuple[str, int]] = {}
    index = 0
    while index < len(lines) and (lines[index].lstrip().startswith("#") or not lines[index].strip()):
        if not lines[index].strip():   # a blank line inside the header does not end it
            index += 1
            continue
        body = lines[index].lstrip()[1:].strip()
        if ":" in body:
            key, value = body.split(":", 1)
            key = key.strip().lower()
            if key in header:
                raise TankDataError(path, index + 1, f"# {key}", "header key given twice")
            header[key] = (value.strip(), index + 1)
        index += 1
    column = index
    while column < len(lines) and not lines[column].strip():
        column += 1
    known = set(_HEADER_KEYS) | set(SERIES_RUN_KEYS)
    for later in range(column + 1, len(lines)):   # '#' lines among the rows are comments, but not a header line
        text = lines[later].strip()
        if text.startswith("#") and ":" in text and text[1:].split(":", 1)[0].strip().lower() in known:
            key = text[1:].split(":", 1)[0].strip().lower()
            raise TankDataError(path, later + 1, f"# {key}", f"header line after the column line (line {column + 1}): "
                                                             "header lines must come before the column line")
    for key in _HEADER_KEYS:
        if key not in header:
            raise TankDataError(path, None, f"# {key}", "required header line is missing "
                                "(the header needs '# source:', '# recorded: true|false', '# units:')")
    return header, index


def _parse_units(path: Path, text: str, line: int) -> dict[str, str]:
    units = {}
    for item in filter(None, (p.strip() for p in text.split(","))):
        if "=" not in item:
            raise TankDataError(path, line, "# units", f"{item!r} is not 'column=unit'")
        column, unit = (s.strip() for s in item.split("=", 1))
        if column in units:   # "pitch_deg=rad, pitch_deg=deg": the last one would silently win
            raise TankDataError(path, line, column, f"unit declared twice in '# units:' ({units[column]!r} and "
                                                    f"{unit!r})")
        units[column] = unit
    return units


def load_time_series(path: str | Path) -> pd.DataFrame:
    """Load and check a time-series CSV in the schema of this module.

    Parameters
    ----------
    path : str or Path
        CSV with the ``# source:``, ``# recorded:`` and ``# units:`` header.

    Returns
    -------
    pandas.DataFrame
        Columns as in the file (units in the names). ``df.attrs`` holds ``source`` (str),
        ``recorded`` (bool), ``units`` (dict), ``path`` (str) and ``run`` (dict: the optional starting-data
        lines of :data:`SERIES_RUN_KEYS` the header gives, in their units).

    Raises
    ------
    TankDataError
        Missing header line, a header line after the column line, unknown column, missing ``time_s``, undeclared
        or wrong unit, a
        non-number, NaN/inf, a value out of range, time not strictly increasing, a starting-data line
        that is not a number in its range; names the file, the line (1-based, of the file) and the column
        (or the header key).
    """
    path = Path(path)
    lines = _read_text(path).splitlines()
    header, first = _parse_header(path, lines)
    source, source_line = header["source"]
    if not source:
        raise TankDataError(path, source_line, "# source", "must say where the data come from")
    recorded_text, recorded_line = header["recorded"]
    if recorded_text.lower() not in ("true", "false"):
        raise TankDataError(path, recorded_line, "# recorded", f"{recorded_text!r} is not true or false")
    recorded = recorded_text.lower() == "true"
    units = _parse_units(path, *header["units"])
    units_line = header["units"][1]
    known = set(_HEADER_KEYS) | set(SERIES_RUN_KEYS)
    for key, (_, line) in header.items():   # other '# key: value' lines are free notes, unless a known key misspelt
        close = difflib.get_close_matches(key, sorted(known), n=1, cutoff=0.8)
        if key not in known and close:
            raise TankDataError(path, line, f"# {key}", f"unknown header key; did you mean '# {close[0]}:'?")
    run = {}
    for key, (unit, low, high) in SERIES_RUN_KEYS.items():
        if key not in header:
            continue
        text, line = header[key]
        try:
            value = float(text)
        except ValueError:
            raise TankDataError(path, line, f"# {key}", f"{text!r} is not a number [{unit}]") from None
        if not math.isfinite(value):   # a NaN is in no range: said so, with the range (as a NaN cell)
            raise TankDataError(path, line, f"# {key}", f"{text} is not finite (valid range [{low:g}, {high:g}] "
                                                        f"{unit})")
        if not low <= value <= high:
            raise TankDataError(path, line, f"# {key}", f"{text} {unit} is outside the valid range "
                                                        f"[{low:g}, {high:g}] {unit}")
        run[key] = value

    while first < len(lines) and not lines[first].strip():
        first += 1
    if first >= len(lines):
        raise TankDataError(path, None, "<columns>", "no column line after the header")
    column_line = first + 1
    columns = [c.strip() for c in lines[first].split(",")]
    if "time_s" not in columns:
        separator = ("; the column line contains ';': the columns must be separated by ',' (save the file as "
                     "comma-separated, with '.' as the decimal mark)" if ";" in lines[first] else "")
        raise TankDataError(path, column_line, "time_s", "required column is missing" + separator)
    if "" in columns:
        raise TankDataError(path, column_line, "<columns>", f"column {columns.index('') + 1} has no name (a ',' at "
                                                            f"the end of the column line?): {columns}")
    if len(set(columns)) != len(columns):
        raise TankDataError(path, column_line, "<columns>", f"column names repeat: {columns}")
    if columns == ["time_s"]:  # a record of nothing (an audit of 2026-12-13 found it loaded)
        raise TankDataError(path, column_line, "<columns>",
                            f"no recorded quantity besides time_s (known: {', '.join(SERIES_COLUMNS)})")
    for column in columns:
        if column not in SERIES_COLUMNS:
            raise TankDataError(path, column_line, column,
                                f"unknown column (known: {', '.join(SERIES_COLUMNS)})")
        if column not in units:
            raise TankDataError(path, units_line, column, "unit not declared in '# units:'")
        if units[column] != SERIES_COLUMNS[column].unit:
            raise TankDataError(path, units_line, column,
                                f"unit {units[column]!r} does not match the column's unit "
                                f"{SERIES_COLUMNS[column].unit!r}")
    for column in units:
        if column not in columns:
            raise TankDataError(path, units_line, column, "unit declared for an absent column")

    rows: list[list[float]] = []
    line_numbers: list[int] = []
    for index in range(first + 1, len(lines)):
        text = lines[index].strip()
        if not text or text.startswith("#"):
            continue
        cells = [c.strip() for c in text.split(",")]
        if len(cells) != len(columns):
            raise TankDataError(path, index + 1, "<row>",
                                f"{len(cells)} values for {len(columns)} columns")
        row = []
        for column, cell in zip(columns, cells):
            try:
                if "_" in cell:  # float() reads "1_0" as 10 (an audit of 2026-12-13): not a number a CSV writes
                    raise ValueError(cell)
                value = float(cell)
            except ValueError:
                raise TankDataError(path, index + 1, column, f"{cell!r} is not a number") from None
            spec = SERIES_COLUMNS[column]
            if not math.isfinite(value):
                raise TankDataError(path, index + 1, column, f"{cell} is not finite (valid range "
                                                             f"[{spec.low:g}, {spec.high:g}] {spec.unit})")
            if not spec.low <= value <= spec.high:
                raise TankDataError(path, index + 1, column,
                                    f"{value:g} {spec.unit} is outside the valid range "
                                    f"[{spec.low:g}, {spec.high:g}] {spec.unit}")
            row.append(value)
        rows.append(row)
        line_numbers.append(index + 1)
    if len(rows) < 2:
        raise TankDataError(path, None, "<rows>", f"needs at least 2 data rows, has {len(rows)}")
    frame = pd.DataFrame(rows, columns=columns)
    time = frame["time_s"].to_numpy()
    steps = np.diff(time)
    if np.any(steps <= 0.0):
        bad = int(np.argmax(steps <= 0.0)) + 1
        raise TankDataError(path, line_numbers[bad], "time_s",
                            f"time is not strictly increasing ({time[bad - 1]:g} s then {time[bad]:g} s)")
    if "wall_contact" in frame:
        contact = frame["wall_contact"].to_numpy()
        bad_rows = np.flatnonzero(~np.isin(contact, WALL_CONTACT_CODES))
        if bad_rows.size:
            raise TankDataError(path, line_numbers[bad_rows[0]], "wall_contact",
                                f"{contact[bad_rows[0]]:g} is not a contact code 0, 1, 2 or 3")
    frame.attrs.update(source=source, recorded=recorded, units={c: units[c] for c in columns},
                       path=str(path), run=run)
    return frame


def recorded_series_paths(directory: str | Path | None = None) -> list[Path]:
    """The recorded time series in ``directory`` (``tank_data/series`` by default), sorted.

    Every CSV there must be a valid series with ``# recorded: true``: simulated data never belong
    in ``tank_data``.

    Raises
    ------
    TankDataError
        A CSV in the folder is malformed or says ``# recorded: false``.
    """
    directory = Path(directory) if directory is not None else SERIES_DIR
    if not directory.is_dir():
        return []
    paths = sorted(directory.glob("*.csv"))
    for path in paths:
        frame = load_time_series(path)
        if not frame.attrs["recorded"]:
            raise TankDataError(path, None, "# recorded",
                                "a series that is not recorded (simulated) must not be stored in tank_data")
    return paths


# --------------------------------------------------------------------------------------------
# Comparison of a recorded series with a simulation
# --------------------------------------------------------------------------------------------

def _previous_sample(sim_time: np.ndarray, sim_values: np.ndarray, times: np.ndarray) -> np.ndarray:
    """Zero-order hold: the last simulated value at or before each time (for categorical data). A time within
    1e-9 s of a simulated sample counts as at it (recorded times shifted or read back from text differ from the
    simulation's by round-off)."""
    index = np.searchsorted(sim_time, times + 1e-9, side="right") - 1
    return sim_values[np.clip(index, 0, len(sim_values) - 1)]


def compare_series(recorded: pd.DataFrame, simulated: pd.DataFrame,
                   columns: list[str] | None = None) -> pd.DataFrame:
    """Compare a recorded series with a simulated one on the recorded times.

    The simulated columns are interpolated linearly onto the recorded times that lie within the
    simulated time span (``wall_contact`` by zero-order hold, since it is categorical). Errors are
    simulated minus recorded.

    Parameters
    ----------
    recorded : pandas.DataFrame
        With ``time_s`` [s] (e.g. from :func:`load_time_series`).
    simulated : pandas.DataFrame
        With ``time_s`` [s], strictly increasing, and columns named as in :data:`SERIES_COLUMNS`.
    columns : list of str, optional
        Columns to compare; default every common column except ``time_s``.

    Returns
    -------
    pandas.DataFrame
        One row per column: ``column``, ``unit``, ``n_points``, ``rms_error``, ``max_abs_error``
        (in the column's unit), ``agreement_fraction`` (share of equal samples; ``wall_contact``
        only, NaN otherwise).

    Raises
    ------
    ValueError
        No ``time_s``, no rows, no common column, time not increasing, or no recorded time within the
        simulated span.
    """
    for name, frame in (("recorded", recorded), ("simulated", simulated)):
        if "time_s" not in frame:
            raise ValueError(f"compare_series: {name} has no time_s column")
        if not len(frame):
            raise ValueError(f"compare_series: {name} has no rows")
        if np.any(np.diff(frame["time_s"].to_numpy(dtype=float)) <= 0):
            raise ValueError(f"compare_series: {name}.time_s is not strictly increasing")
    common = [c for c in recorded.columns if c != "time_s" and c in simulated.columns]
    if columns is not None:
        missing = [c for c in columns if c not in common]
        if missing:
            raise ValueError(f"compare_series: columns {missing} are not in both frames "
                             f"(common: {common})")
        common = list(columns)
    if not common:
        raise ValueError("compare_series: recorded and simulated have no common column besides time_s")
    sim_time = simulated["time_s"].to_numpy(dtype=float)
    rec_time = recorded["time_s"].to_numpy(dtype=float)
    inside = (rec_time >= sim_time[0] - 1e-9) & (rec_time <= sim_time[-1] + 1e-9)   # round-off of shifted times
    if not np.any(inside):
        raise ValueError(f"compare_series: no recorded time within the simulated span "
                         f"[{sim_time[0]:g}, {sim_time[-1]:g}] s")
    times = rec_time[inside]
    rows = []
    for column in common:
        rec = recorded[column].to_numpy(dtype=float)[inside]
        sim_values = simulated[column].to_numpy(dtype=float)
        if column == "wall_contact":
            sim = _previous_sample(sim_time, sim_values, times)
            agreement = float(np.mean(sim == rec))
        else:
            sim = np.interp(times, sim_time, sim_values)
            agreement = math.nan
        error = sim - rec
        unit = SERIES_COLUMNS[column].unit if column in SERIES_COLUMNS else ""
        rows.append({"column": column, "unit": unit, "n_points": int(times.size),
                     "rms_error": float(np.sqrt(np.mean(error ** 2))),
                     "max_abs_error": float(np.max(np.abs(error))),
                     "agreement_fraction": agreement})
    return pd.DataFrame(rows, columns=["column", "unit", "n_points", "rms_error", "max_abs_error",
                                       "agreement_fraction"])
