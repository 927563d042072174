"""CI is immune to pythonfmu 0.7.0's abort at process exit (docs/fmi.md).

The abort ("corrupted double-linked list", exit 134) comes after the process printed its result,
in processes that instantiated a pythonfmu FMU; with output to a pipe it was measured 40 times in
40. These tests run, with output on a pipe, (1) a child pytest session that loads the FMU, using
this suite's ``tests/conftest.py``, and (2) the ``supercav simulate`` console path; each must exit
with its true status, several times in a row.

The abort depends on the heap layout and did not reproduce with this FMU on the development
machine, so "exit status 0" alone would also pass without the mitigation. Each child therefore
also registers an ``atexit`` handler that prints a marker: it runs only at a normal interpreter
exit, so its absence proves the child left through ``os._exit`` (the mitigation) and never reached
the double destruction.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parents[1]
REPEATS = 3

ATEXIT_MARKER = "ATEXIT-HANDLER-RAN"

_CHILD_TEST = '''
import atexit
import os
import fmpy

atexit.register(print, "ATEXIT-HANDLER-RAN", flush=True)

def test_loads_the_fmu():
    result = fmpy.simulate_fmu(os.environ["SUPERCAV_TEST_FMU"], stop_time=0.02, output_interval=0.01)
    assert len(result) >= 2

def test_outcome():
    assert os.environ["SUPERCAV_CHILD_OUTCOME"] == "pass"
'''


def _child_session(tmp_path, fmu_path, outcome):
    folder = tmp_path / f"child_{outcome}"
    folder.mkdir()
    shutil.copy(TESTS / "conftest.py", folder / "conftest.py")
    (folder / "test_child.py").write_text(_CHILD_TEST)
    env = {**os.environ, "SUPERCAV_TEST_FMU": str(fmu_path), "SUPERCAV_CHILD_OUTCOME": outcome}
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(folder)],
                          cwd=folder, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          timeout=240)


@pytest.mark.parametrize("outcome, expected_status", [("pass", 0), ("fail", 1)])
def test_child_pytest_session_exits_with_its_true_status(tmp_path, fmu_path, outcome, expected_status):
    statuses = []
    for repeat in range(REPEATS):
        target = tmp_path / f"r{repeat}"
        target.mkdir()
        done = _child_session(target, fmu_path, outcome)
        statuses.append(done.returncode)
        assert ("2 passed" if outcome == "pass" else "1 failed, 1 passed") in done.stdout, done.stdout + done.stderr
        assert ATEXIT_MARKER not in done.stdout + done.stderr, "the session ended by a normal interpreter exit"
    assert statuses == [expected_status] * REPEATS


def _console(tmp_path, argv):
    """``supercav`` with ``argv`` (after the program name) in a child, output on pipes, an atexit marker set."""
    code = (f"import atexit, sys; atexit.register(print, {ATEXIT_MARKER!r}, flush=True); "
            f"sys.argv = {['supercav', *argv]!r}; from supercav_fmu.cli import main; sys.exit(main())")
    return subprocess.run([sys.executable, "-c", code], cwd=tmp_path, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True, timeout=240)


def test_console_script_exits_cleanly_after_running_the_fmu(tmp_path, fmu_path):
    for repeat in range(REPEATS):
        out = tmp_path / f"run{repeat}"
        done = _console(tmp_path, ["simulate", "--fmu", str(fmu_path), "--out", str(out), "--stop-distance", "3",
                                   "--no-plot", "--quiet"])
        assert done.returncode == 0, done.stdout + done.stderr
        assert (out / "run.csv").exists()
        assert ATEXIT_MARKER not in done.stdout + done.stderr, "the CLI ended by a normal interpreter exit"


def test_console_script_exits_cleanly_after_an_error_that_follows_the_fmu_run(tmp_path, fmu_path):
    """Writing run.csv fails after the run was made. The OSError escaped main(), the interpreter exited normally and
    aborted (measured: traceback, "corrupted double-linked list", exit 134); now one line naming the path, exit 1,
    through os._exit. The failing write: a folder where run.csv goes (until 2026-12-14 --out naming a file, which
    the CLI now refuses before the run, exit 2)."""
    out = tmp_path / "out"
    (out / "run.csv").mkdir(parents=True)
    for _ in range(REPEATS):
        done = _console(tmp_path, ["simulate", "--fmu", str(fmu_path), "--out", str(out),
                                   "--stop-distance", "3", "--no-plot", "--quiet"])
        assert done.returncode == 1, done.stdout + done.stderr
        last = done.stderr.strip().splitlines()[-1]
        assert last.startswith("supercav: [Errno 21] Is a directory") and str(out / "run.csv") in last, last
        assert ATEXIT_MARKER not in done.stdout + done.stderr, "the CLI ended by a normal interpreter exit"


def test_console_script_without_an_fmu_exits_normally(tmp_path):
    """A CLI call that loads no FMU (here: a usage error) needs no os._exit: atexit handlers run."""
    done = _console(tmp_path, ["simulate", "--set", "k1"])
    assert done.returncode == 2
    assert ATEXIT_MARKER in done.stdout
