"""Shared test configuration.

* matplotlib uses the Agg backend (no display on CI).
* ``SUPERCAV_RIG_ASSUMPTIONS`` / ``SUPERCAV_TANK_TEST`` are removed: the tests read the repository's tank data.
* A test module marked ``pytestmark = pytest.mark.earlier_rig`` runs on the rig that was the default until
  2026-12-13 (``tank_data/rig_assumptions_balanced_120mm.toml``, selected through ``SUPERCAV_RIG_ASSUMPTIONS`` for
  the whole module and its child processes): the modules that hold the measurements docs/rig-runs.md sections 1-19
  and docs/linearisation.md section 6 made on that rig. A marked module that read the default rig at import (a
  module-level ``load_rig_assumptions()``, run before the selection) is refused by name
  (tests/unit/test_earlier_rig_marker.py).
* With ``CI`` set, hypothesis draws derandomized (reproducible) examples.
* pythonfmu 0.7.0's binary can abort at interpreter exit ("corrupted double-linked list", exit
  134, after pytest printed "N passed") in any process that instantiated one of its FMUs: it
  destroys a static Python-state holder twice (docs/fmi.md). The session therefore leaves with
  ``os._exit`` after every other plugin has finished (``trylast``), carrying pytest's own exit
  status, so that CI sees the real result. ``tests/integration/test_exit_mitigation.py`` checks
  this in child pytest processes that load the FMU with their output on a pipe (the layout where
  the abort was measured 40 times in 40).
"""

from __future__ import annotations

import os
import shutil
import sys

import matplotlib
import pytest
from hypothesis import settings

matplotlib.use("Agg")

# The suite tests the repository's tank data: a rig or tank file selected in the developer's shell
# (SUPERCAV_RIG_ASSUMPTIONS / SUPERCAV_TANK_TEST, validation.tank_data.selected_files) must not reach the
# tests, nor the child processes they start.
for _variable in ("SUPERCAV_RIG_ASSUMPTIONS", "SUPERCAV_TANK_TEST"):
    os.environ.pop(_variable, None)

# CI runs once on a fresh clone: there the property tests draw a fixed, reproducible set of examples
# (derandomize), so a submission cannot fail on an example no earlier run has seen; locally they
# keep exploring with fresh random examples.
settings.register_profile("ci", derandomize=True, deadline=None)
if os.environ.get("CI"):
    settings.load_profile("ci")

_EXIT_STATUS = {"code": None}

#: The rig that was the default until 2026-12-13 (docs/rig-runs.md section 21), on which sections 1-19 were measured.
EARLIER_RIG_FILE = "rig_assumptions_balanced_120mm.toml"


@pytest.fixture(scope="module", autouse=True)
def _earlier_rig_for_marked_modules(request):
    """Select :data:`EARLIER_RIG_FILE` for a module marked ``earlier_rig`` (module scope and autouse, so that it is
    set before the module's own module-scoped fixtures compute anything); other modules read the default rig."""
    if request.node.get_closest_marker("earlier_rig") is None:
        yield None
        return
    from validation.tank_data import TANK_DATA_DIR, RigAssumptions, is_default_file

    # A module-level rig read at import ran before this fixture and holds the default rig, not the earlier one.
    early = [name for name, value in vars(request.module).items()
             if isinstance(value, RigAssumptions) and is_default_file("rig_assumptions", value.path)]
    if early:
        pytest.fail(f"{request.module.__name__} is marked earlier_rig but read the default rig at import "
                    f"({', '.join(early)}): load it in a fixture or a function (tests/conftest.py)", pytrace=False)
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("SUPERCAV_RIG_ASSUMPTIONS", str(TANK_DATA_DIR / EARLIER_RIG_FILE))
        yield TANK_DATA_DIR / EARLIER_RIG_FILE

#: The source line of the series :func:`listed_series` writes: a FIXTURE, never data.
FIXTURE_SOURCE = "TEST FIXTURE: a simulated rig run written by the tests, not a measurement"
_SERIES_UNITS = {"time_s": "s", "pitch_deg": "deg", "wall_contact": "1", "cavitation_number": "1"}


@pytest.fixture
def listed_series(tmp_path):
    """``make(regime, name, frame=None, header_lines=(), time_offset=0.0, text=None, units=None) -> path of
    tank_test.toml``: a copy of ``tank_data/`` in ``tmp_path`` whose regime ``regime`` lists ``series/<name>.csv``,
    written from the run frame ``frame`` (columns time_s, pitch_deg, wall_contact, cavitation_number, or those of
    ``units``, a {column: unit} starting with time_s; 17 digits) in the
    recorded-series schema with :data:`FIXTURE_SOURCE` as its source line and ``header_lines`` after the required
    ones, or, given ``text``, holding ``text`` as it is (a malformed file for the loader's tests); a second call
    for the same regime adds to its list. Nothing is written into ``tank_data/`` (tests of
    :mod:`validation.recorded_runs` and of the loader)."""
    from validation.tank_data import TANK_DATA_DIR

    folder = tmp_path / "tank_data"
    shutil.copytree(TANK_DATA_DIR, folder)
    toml = folder / "tank_test.toml"

    def make(regime, name, frame=None, header_lines=(), time_offset=0.0, text=None, units=None):
        assert (frame is None) != (text is None), "listed_series: give a run frame or the file's text"
        if text is None:
            units = _SERIES_UNITS if units is None else units
            columns = list(units)
            lines = [f"# source: {FIXTURE_SOURCE}", "# recorded: true",
                     "# units: " + ", ".join(f"{c}={u}" for c, u in units.items()), *header_lines,
                     ",".join(columns)]
            for row in frame[columns].itertuples(index=False):
                values = list(row)
                values[0] += time_offset
                lines.append(",".join(f"{value:.17g}" for value in values))
            text = "\n".join(lines) + "\n"
        (folder / "series" / f"{name}.csv").write_text(text, encoding="utf-8")
        blocks = toml.read_text(encoding="utf-8").split("[[regimes]]")
        listed = 0
        for index, block in enumerate(blocks[1:], start=1):
            if f'name = "{regime}"' in block:
                head, _, tail = block.partition("series = [")
                assert tail, f"listed_series: no 'series = [' in the {regime} table of {toml}"
                entry = f'"series/{name}.csv"' + ("" if tail.startswith("]") else ", ")
                blocks[index] = head + "series = [" + entry + tail
                listed += 1
        assert listed == 1, f"listed_series: regime {regime!r} found {listed} times in {toml}"
        toml.write_text("[[regimes]]".join(blocks), encoding="utf-8")
        return toml

    return make


def pytest_sessionfinish(session, exitstatus):
    _EXIT_STATUS["code"] = int(exitstatus)


@pytest.hookimpl(trylast=True)
def pytest_unconfigure(config):
    code = _EXIT_STATUS["code"]
    if code is None:
        return
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
