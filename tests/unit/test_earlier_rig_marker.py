"""The ``earlier_rig`` marker of tests/conftest.py, in child pytest runs of probe modules (written to tmp_path with a
copy of the conftest): a marked module's module-scoped fixture reads the earlier default rig
(tank_data/rig_assumptions_balanced_120mm.toml, 120 mm body), an unmarked one the default (100 mm), and a marked module
that read the rig at import (before the marker's fixture could select it) is refused by name."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

PROBES = {
    "test_marked.py": '''
import pytest
from validation.tank_data import load_rig_assumptions

pytestmark = pytest.mark.earlier_rig


@pytest.fixture(scope="module")
def assumed():
    return load_rig_assumptions()


def test_reads_the_earlier_rig(assumed):
    assert assumed.body_diameter == 0.120 and load_rig_assumptions().body_diameter == 0.120
''',
    "test_unmarked.py": '''
from validation.tank_data import load_rig_assumptions


def test_reads_the_default_rig():
    assert load_rig_assumptions().body_diameter == 0.100
''',
    "test_marked_reads_at_import.py": '''
import pytest
from validation.tank_data import load_rig_assumptions

pytestmark = pytest.mark.earlier_rig
ASSUMED = load_rig_assumptions()


def test_never_runs():
    assert False
''',
}


def test_the_marker_selects_the_earlier_rig_and_refuses_a_read_at_import(tmp_path):
    shutil.copy(ROOT / "tests" / "conftest.py", tmp_path / "conftest.py")
    for name, text in PROBES.items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-c",
                           str(ROOT / "pyproject.toml"), "--rootdir", str(tmp_path), str(tmp_path)],
                          cwd=tmp_path, capture_output=True, text=True, timeout=300)
    out = done.stdout + done.stderr
    assert "2 passed, 1 error" in out, out
    assert ("test_marked_reads_at_import is marked earlier_rig but read the default rig at import (ASSUMED)"
            in out), out
