"""The FMU build step of ``python -m validation``: the FMU the parts run is built from this clone.

``python -m validation --out DIR`` (no subcommand) builds ``DIR/SupercavVehicle.fmu`` first with
:func:`supercav_fmu.fmu_build.build_fmu_in_subprocess` (a child process: pythonfmu imports the
slave script in the building process, docs/fmi.md pitfall 1). A part that simulates through the
FMU finds it with :func:`fmu_path`, or, when run alone (``python -m validation rig``), builds it with
:func:`ensure_fmu` if it is missing or was built from other sources than this clone's.
"""

from __future__ import annotations

from pathlib import Path

FMU_FILE = "SupercavVehicle.fmu"  # = supercav_fmu.fmu_build.FMU_NAME + ".fmu" (tested)


def fmu_path(out_dir: Path | str) -> Path:
    """Where the validation run keeps the FMU: ``out_dir/SupercavVehicle.fmu`` (may not exist yet)."""
    return Path(out_dir) / FMU_FILE


def build_fmu(out_dir: Path | str, timeout: float = 300.0) -> Path:
    """Build (or rebuild) ``out_dir/SupercavVehicle.fmu`` in a child process; return its path.

    Raises
    ------
    supercav_fmu.fmu_build.FmuBuildError
        When the build fails or the FMU does not validate.
    """
    from supercav_fmu.fmu_build import build_fmu_in_subprocess

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    return build_fmu_in_subprocess(out_dir, timeout=timeout)


def ensure_fmu(out_dir: Path | str, progress=print) -> Path:
    """The FMU of ``out_dir``, built first when it is not there yet or when it was built from other
    sources than this clone's (:func:`supercav_fmu.fmu_build.stale_sources`: a report folder reused
    after the code changed would otherwise run the old model); ``progress`` says why it rebuilds."""
    from supercav_fmu.fmu_build import stale_sources

    path = fmu_path(out_dir)
    if not path.is_file():
        return build_fmu(out_dir)
    stale = stale_sources(path)
    if stale:
        shown = ", ".join(stale[:3]) + (f" and {len(stale) - 3} more" if len(stale) > 3 else "")
        progress(f"[fmu] {path} was built from other sources ({shown}): rebuilding it", flush=True)
        return build_fmu(out_dir)
    return path
