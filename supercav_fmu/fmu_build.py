"""Build the vehicle FMU: pythonfmu archive + units, ranges and start attributes from the interface.

``supercav build-fmu --out DIR`` calls :func:`build_fmu`, which

1. runs pythonfmu 0.7.0 on the slave script ``fmu_src/supercav_vehicle_slave.py`` with the
   ``supercav_fmu`` package packed into ``resources/`` (so the FMU needs only numpy, scipy, pandas, numba
   in the host's environment), with get/set and serialisation of the FMU state enabled;
2. rewrites ``modelDescription.xml`` from :mod:`supercav_fmu.interface` (pythonfmu 0.7.0 writes no
   units, no ``min``/``max``, no ``initial`` for outputs): ``<UnitDefinitions>``, ``unit``,
   ``displayUnit``, ``min``, ``max``, ``initial="calculated"`` on every output (listed in ``<InitialUnknowns>``), ``variability`` fixed /
   continuous / discrete (docs/fmi.md, pitfalls 5 and "Integer outputs");
3. validates the result with ``fmpy.validation.validate_fmu`` and refuses to leave an invalid FMU.

The README's interface table is generated here too (:func:`interface_table_markdown`).
Heavy imports (pythonfmu, fmpy) happen inside the functions.
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import stat
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from supercav_fmu import interface
from supercav_fmu.checks import output_folder_problem

FMU_NAME = "SupercavVehicle"  # model identifier = slave class name (fmu_src/supercav_vehicle_slave.py)
SLAVE_SCRIPT_NAME = "supercav_vehicle_slave.py"
MODEL_DESCRIPTION = "modelDescription.xml"

# SI base-unit exponents and factor to SI of every interface unit (FMI 2.0 section 2.2.2:
# value_SI = factor * value + offset). deg -> rad: factor pi/180.
_UNIT_DEFINITIONS: dict[str, tuple[dict[str, int], float]] = {
    "1": ({}, 1.0),
    "m": ({"m": 1}, 1.0),
    "m/s": ({"m": 1, "s": -1}, 1.0),
    "1/m": ({"m": -1}, 1.0),
    "s": ({"s": 1}, 1.0),
    "kg": ({"kg": 1}, 1.0),
    "kg.m2": ({"kg": 1, "m": 2}, 1.0),
    "m3/s": ({"m": 3, "s": -1}, 1.0),
    "Pa": ({"kg": 1, "m": -1, "s": -2}, 1.0),
    "N": ({"kg": 1, "m": 1, "s": -2}, 1.0),
    "deg": ({"rad": 1}, math.pi / 180.0),
    "deg/s": ({"rad": 1, "s": -1}, math.pi / 180.0),
}

# Extra display units (FMI: value_display = factor * value + offset), the units the paper prints:
# mm (Table 2, section 5), l/s (section 5), kN (Table 2), kPa.
_DISPLAY_UNITS: dict[str, dict[str, float]] = {
    "m": {"mm": 1000.0},
    "m3/s": {"l/s": 1000.0},
    "N": {"kN": 1.0e-3},
    "Pa": {"kPa": 1.0e-3},
}

# Display choice per variable (presentation only; the FMU value stays in the interface unit).
DISPLAY_UNIT_BY_NAME: dict[str, str] = {
    "equivalent_disk_diameter": "mm",
    "cavitator_diameter": "mm",
    "cavitator_base_diameter": "mm",
    "body_diameter": "mm",
    "gas_supply_rate_initial": "l/s",
    "gas_supply_rate": "l/s",
    "cavitator_drag": "kN",
    "cavitator_lift": "kN",
    "planing_force": "kN",
    "fin_force_normal": "kN",
    "fin_force_side": "kN",
    "cavity_pressure": "kPa",
}


class FmuBuildError(RuntimeError):
    """The FMU could not be built or does not validate."""


# ------------------------------------------------------------------------------------------------
# locating the sources
def package_dir() -> Path:
    """Folder of the installed ``supercav_fmu`` package (packed into the FMU resources)."""
    return Path(__file__).resolve().parent


def slave_script_path() -> Path:
    """The slave script ``supercav_vehicle_slave.py``.

    Looked up, in order: ``$SUPERCAV_SLAVE_SCRIPT``; ``fmu_src/`` next to the package (source tree,
    editable install); ``<prefix>/share/supercav/fmu_src/`` (a wheel that ships ``fmu_src`` as data
    files).

    Raises
    ------
    FmuBuildError
        If the script is found nowhere.
    """
    candidates = []
    if os.environ.get("SUPERCAV_SLAVE_SCRIPT"):
        candidates.append(Path(os.environ["SUPERCAV_SLAVE_SCRIPT"]))
    candidates.append(package_dir().parent / "fmu_src" / SLAVE_SCRIPT_NAME)
    candidates.append(Path(sys.prefix) / "share" / "supercav" / "fmu_src" / SLAVE_SCRIPT_NAME)
    for candidate in candidates:
        if candidate.is_file():
            return candidate
    raise FmuBuildError("fmu_build.slave_script_path: slave script not found; looked at "
                        + ", ".join(str(c) for c in candidates))


# ------------------------------------------------------------------------------------------------
# modelDescription.xml from the interface table
def _number(value: float) -> str:
    """XML text of a number that round-trips the double (Python's shortest repr)."""
    return repr(float(value))


def _start_text(variable: interface.Variable) -> str:
    """XML text of the start value of a parameter or input."""
    if variable.type == "Boolean":
        return "true" if variable.start else "false"
    if variable.type == "Integer":
        return str(int(variable.start))
    return repr(float(variable.start))


def unit_definitions_element(units: list[str]) -> ET.Element:
    """``<UnitDefinitions>`` for the given interface units, each with its display units.

    Parameters
    ----------
    units : list of str
        Unit symbols as in :mod:`supercav_fmu.interface` (``"deg"``, ``"m/s"``, ...).
    """
    root = ET.Element("UnitDefinitions")
    for unit in units:
        exponents, factor = _UNIT_DEFINITIONS[unit]
        unit_node = ET.SubElement(root, "Unit", {"name": unit})
        base = {k: str(v) for k, v in exponents.items()}
        if factor != 1.0:
            base["factor"] = _number(factor)
        ET.SubElement(unit_node, "BaseUnit", base)
        ET.SubElement(unit_node, "DisplayUnit", {"name": unit})
        for display, display_factor in _DISPLAY_UNITS.get(unit, {}).items():
            ET.SubElement(unit_node, "DisplayUnit", {"name": display, "factor": _number(display_factor)})
    return root


def _variability(variable: interface.Variable) -> str:
    if variable.causality == "parameter":
        return "fixed"
    return "continuous" if variable.type == "Real" else "discrete"


def rewrite_model_description(xml_text: str | bytes) -> bytes:
    """Add units, display units, ranges, ``initial`` and ``variability`` to a pythonfmu description.

    Parameters
    ----------
    xml_text : str or bytes
        ``modelDescription.xml`` as written by pythonfmu 0.7.0.

    Returns
    -------
    bytes
        The rewritten description (UTF-8, with XML declaration).

    Raises
    ------
    FmuBuildError
        If the description and :mod:`supercav_fmu.interface` disagree about the variables.
    """
    root = ET.fromstring(xml_text)
    table = interface.by_name()
    model_variables = root.find("ModelVariables")
    declared = {sv.get("name"): sv for sv in model_variables.findall("ScalarVariable")}
    if set(declared) != set(table):
        raise FmuBuildError("fmu_build.rewrite_model_description: the FMU declares "
                            f"{sorted(set(declared) ^ set(table))} differently from interface.py")
    units_used: list[str] = []
    for name, variable in table.items():
        sv = declared[name]
        if sv.get("causality") != variable.causality:
            raise FmuBuildError(f"fmu_build.rewrite_model_description: {name} has causality "
                                f"{sv.get('causality')}, interface.py says {variable.causality}")
        sv.set("variability", _variability(variable))
        if variable.causality == "output":
            # calculated at initialisation, with no start value (listed in <InitialUnknowns> below): until
            # 2026-12-13 "exact" with pythonfmu's start 0, which promised a vehicle at 0 m, 0 m/s before its first
            # step (a review); "exact" was chosen then because validate_fmu wants <InitialUnknowns> otherwise
            sv.set("initial", "calculated")
        type_node = sv.find(variable.type)
        if type_node is None:
            raise FmuBuildError(f"fmu_build.rewrite_model_description: {name} is not of type "
                                f"{variable.type} in the FMU")
        if variable.type == "Real":
            type_node.set("unit", variable.unit)
            type_node.set("displayUnit", DISPLAY_UNIT_BY_NAME.get(name, variable.unit))
            if variable.unit not in units_used:
                units_used.append(variable.unit)
        if variable.causality != "output":
            # pythonfmu writes starts with 16 digits; write the interface's value exactly.
            type_node.set("start", _start_text(variable))
        else:
            type_node.attrib.pop("start", None)  # FMI 2.0: no start with initial="calculated"
        if variable.type in ("Real", "Integer"):
            if variable.minimum is not None:
                type_node.set("min", _number(variable.minimum) if variable.type == "Real"
                              else str(int(variable.minimum)))
            if variable.maximum is not None:
                type_node.set("max", _number(variable.maximum) if variable.type == "Real"
                              else str(int(variable.maximum)))
    _declare_initial_unknowns(root)
    for old in root.findall("UnitDefinitions"):
        root.remove(old)
    # FMI 2.0 schema order: ModelExchange/CoSimulation, UnitDefinitions, TypeDefinitions, ...
    position = max(i for i, child in enumerate(root) if child.tag in ("CoSimulation", "ModelExchange")) + 1
    root.insert(position, unit_definitions_element(units_used))
    ET.indent(root)
    return ET.tostring(root, encoding="UTF-8", xml_declaration=True)


def _declare_initial_unknowns(root) -> None:
    """``<ModelStructure><InitialUnknowns>``: every output, by its 1-based index in ``<ModelVariables>`` (FMI 2.0
    section 2.2.8: the outputs with initial="calculated"; no ``dependencies`` attribute: each may depend on every
    parameter and input), after ``<Outputs>`` and ``<Derivatives>`` (the schema's order)."""
    structure = root.find("ModelStructure")
    if structure is None:
        raise FmuBuildError("fmu_build.rewrite_model_description: the FMU has no <ModelStructure>")
    for old in structure.findall("InitialUnknowns"):
        structure.remove(old)
    variables = root.find("ModelVariables").findall("ScalarVariable")
    unknowns = ET.Element("InitialUnknowns")
    for index, sv in enumerate(variables, start=1):
        if sv.get("causality") == "output":
            ET.SubElement(unknowns, "Unknown", index=str(index))
    position = max((i for i, child in enumerate(structure) if child.tag in ("Outputs", "Derivatives")),
                   default=-1) + 1
    structure.insert(position, unknowns)


def rewrite_fmu_model_description(fmu_path: Path) -> None:
    """Replace ``modelDescription.xml`` inside the archive by :func:`rewrite_model_description`."""
    fmu_path = Path(fmu_path)
    mode = stat.S_IMODE(fmu_path.stat().st_mode)  # pythonfmu's archive has the umask's mode (e.g. 0644)
    with tempfile.NamedTemporaryFile(dir=fmu_path.parent, suffix=".fmu.tmp", delete=False) as handle:
        temporary = Path(handle.name)
    try:
        with zipfile.ZipFile(fmu_path) as source, zipfile.ZipFile(temporary, "w", zipfile.ZIP_DEFLATED) as target:
            for item in source.infolist():
                data = source.read(item.filename)
                if item.filename == MODEL_DESCRIPTION:
                    data = rewrite_model_description(data)
                target.writestr(item, data)
        # NamedTemporaryFile creates 0600: without this the FMU became unreadable to a toolchain running
        # as another user (new-user review, 2026-12-12)
        os.chmod(temporary, mode)
        os.replace(temporary, fmu_path)
    finally:
        if temporary.exists():
            temporary.unlink()


def validate(fmu_path: Path) -> list[str]:
    """Problems that ``fmpy.validation.validate_fmu`` finds (empty list: valid)."""
    from fmpy.validation import validate_fmu
    return list(validate_fmu(str(fmu_path)))


# ------------------------------------------------------------------------------------------------
# the build
def build_fmu(out_dir: Path | str, slave_script: Path | str | None = None,
              package_source: Path | str | None = None) -> Path:
    """Build, rewrite and validate ``out_dir/SupercavVehicle.fmu``.

    Parameters
    ----------
    out_dir : path
        Destination folder (created if needed).
    slave_script : path, optional
        Slave script; default :func:`slave_script_path`.
    package_source : path, optional
        Folder of the ``supercav_fmu`` package to pack; default :func:`package_dir` (the
        installed package).

    Returns
    -------
    Path
        The FMU file.

    Raises
    ------
    FmuBuildError
        If pythonfmu fails or the FMU does not validate.

    Notes
    -----
    pythonfmu imports the slave script by its module name in the calling process and leaves its
    folder on ``sys.path``; a process that also loads the FMU should therefore build in a child
    process (:func:`build_fmu_in_subprocess`, docs/fmi.md pitfall 1).
    """
    from pythonfmu.builder import FmuBuilder

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    script = Path(slave_script) if slave_script is not None else slave_script_path()
    with tempfile.TemporaryDirectory(prefix="supercav_fmu_build_") as staging:
        # Pack a clean copy of the package (no caches, no stray artefacts).
        packed = Path(staging) / "supercav_fmu"
        source = Path(package_source) if package_source is not None else package_dir()
        shutil.copytree(source, packed, ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "*.fmu"))
        built = FmuBuilder.build_FMU(script, dest=out_dir, project_files=[packed],
                                     canGetAndSetFMUstate=True, canSerializeFMUstate=True)
    fmu_path = out_dir / f"{FMU_NAME}.fmu"
    if Path(built).resolve() != fmu_path.resolve():
        shutil.move(str(built), fmu_path)
    rewrite_fmu_model_description(fmu_path)
    problems = validate(fmu_path)
    if problems:
        raise FmuBuildError(f"fmu_build.build_fmu: {fmu_path} does not validate: " + "; ".join(problems))
    return fmu_path


def stale_sources(fmu_path: Path | str, slave_script: Path | str | None = None,
                  package_source: Path | str | None = None) -> list[str]:
    """The source files whose packed copy in ``fmu_path`` differs from the current one ([] if none).

    Compares, byte for byte, the FMU's ``resources/supercav_vehicle_slave.py`` with the slave script
    (default :func:`slave_script_path`) and its ``resources/supercav_fmu/`` with every file of the
    package that :func:`build_fmu` packs (default :func:`package_dir`; not ``__pycache__``, ``*.pyc``,
    ``*.fmu``): a file changed, added or removed since the build is named. An FMU that cannot be read
    as a zip archive is named as a whole (rebuild it).
    """
    import zipfile

    script = Path(slave_script) if slave_script is not None else slave_script_path()
    source = Path(package_source) if package_source is not None else package_dir()
    current = {f"resources/{SLAVE_SCRIPT_NAME}": script}
    current.update({f"resources/supercav_fmu/{path.relative_to(source).as_posix()}": path
                    for path in sorted(source.rglob("*")) if path.is_file() and "__pycache__" not in path.parts
                    and path.suffix not in (".pyc", ".fmu")})
    try:
        with zipfile.ZipFile(fmu_path) as archive:
            packed = {name for name in archive.namelist()
                      if name == f"resources/{SLAVE_SCRIPT_NAME}"
                      or (name.startswith("resources/supercav_fmu/") and not name.endswith("/"))}
            stale = sorted(name for name in packed ^ set(current))
            stale += sorted(name for name in packed & set(current)
                            if archive.read(name) != current[name].read_bytes())
    except (OSError, zipfile.BadZipFile) as error:
        return [f"{fmu_path} ({error})"]
    return stale


def build_fmu_in_subprocess(out_dir: Path | str, timeout: float = 300.0) -> Path:
    """:func:`build_fmu` in a child Python process (keeps the caller's modules and sys.path clean).

    The child imports the ``supercav_fmu`` this process has imported (its folder's parent first on ``sys.path``) and
    not the working directory: ``-P`` keeps the folder the child runs in off ``sys.path``, so that a user's file
    there named like a module of the standard library (``bisect.py``, ``random.py``, ...) cannot shadow it (until
    2026-12-14 one did, and the build failed with an ImportError from inside ``tempfile``)."""
    out_dir = Path(out_dir).resolve()
    command = [sys.executable, "-P", "-c",
               "import sys; sys.path.insert(0, sys.argv[2]); from supercav_fmu.fmu_build import build_fmu; "
               "print(build_fmu(sys.argv[1]))",
               str(out_dir), str(package_dir().parent)]
    completed = subprocess.run(command, cwd=out_dir.parent if out_dir.parent.exists() else None,
                               capture_output=True, text=True, timeout=timeout)
    if completed.returncode != 0:
        raise FmuBuildError(f"fmu_build.build_fmu_in_subprocess: build failed (exit {completed.returncode}):\n"
                            f"{completed.stdout}\n{completed.stderr}")
    return out_dir / f"{FMU_NAME}.fmu"


# ------------------------------------------------------------------------------------------------
# documentation
def _format_value(value) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def interface_table_markdown() -> str:
    """The README's interface table (name, causality, type, unit, default, range, description)."""
    lines = ["| name | causality | type | unit | default | range | description |",
             "|---|---|---|---|---|---|---|"]
    for v in interface.ALL_VARIABLES:
        if v.minimum is None and v.maximum is None:
            valid = ""
        else:
            valid = f"[{_format_value(v.minimum)}, {_format_value(v.maximum)}]"
        lines.append(f"| `{v.name}` | {v.causality} | {v.type} | {v.unit} | {_format_value(v.start)} | "
                     f"{valid} | {v.description} |")
    return "\n".join(lines) + "\n"


TABLE_BEGIN = "<!-- interface table: generated by `python -m supercav_fmu.fmu_build --update-doc FILE` -->"
TABLE_END = "<!-- end of the generated interface table -->"


def update_interface_doc(path: Path | str) -> bool:
    """Rewrite the interface table between :data:`TABLE_BEGIN` and :data:`TABLE_END` in ``path``.

    Returns
    -------
    bool
        True if the file changed.
    """
    path = Path(path)
    text = path.read_text()
    if TABLE_BEGIN not in text or TABLE_END not in text:
        raise FmuBuildError(f"fmu_build.update_interface_doc: {path} lacks the table markers")
    head, rest = text.split(TABLE_BEGIN, 1)
    _, tail = rest.split(TABLE_END, 1)
    new = f"{head}{TABLE_BEGIN}\n{interface_table_markdown()}{TABLE_END}{tail}"
    if new != text:
        path.write_text(new)
    return new != text


# ------------------------------------------------------------------------------------------------
# command line (`supercav build-fmu`)
def add_cli_arguments(parser) -> None:
    """Arguments of ``supercav build-fmu``."""
    parser.add_argument("--out", required=True, type=Path, help="destination folder of SupercavVehicle.fmu")


def run_cli(args) -> int:
    """``supercav build-fmu --out DIR``: build, rewrite, validate; print the FMU path.

    Exit status: 0 built; 1 the build failed; 2 ``--out`` names a file, not a folder."""
    problem = output_folder_problem("--out", args.out, f"{FMU_NAME}.fmu")
    if problem is not None:
        print(f"supercav build-fmu: {problem}", file=sys.stderr)
        return 2
    try:
        path = build_fmu(args.out)
    except FmuBuildError as error:
        print(error, file=sys.stderr)
        return 1
    print(path)
    return 0


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description="FMU build helpers")
    parser.add_argument("--update-doc", type=Path, required=True, help="Markdown file with the table markers")
    print("updated" if update_interface_doc(parser.parse_args().update_doc) else "up to date")
