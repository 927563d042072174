"""supercav_fmu.fmu_driver.FmuInstance: its own log while another instance lives; close twice; use after close.

Reference (review of 2026-12-13): the driver's log sink was one global list, which the newest instance took, so the
first instance's discard read "FMU status 2 at t = 0 s" without its reason (its message was in the other instance's
log), and closing one instance dropped every other's messages. A second close (or get/set/start/do_step after close)
called into the freed native instance: the process died with SIGSEGV (exit 139); that part runs in a child process.
"""

from __future__ import annotations

import subprocess
import sys

from supercav_fmu.fmu_driver import FmuInstance


def test_two_live_fmu_instances_keep_their_own_messages(fmu_path):
    with FmuInstance(fmu_path, instance_name="first") as first:
        first.start({})
        with FmuInstance(fmu_path, instance_name="second") as second:
            second.start({})
            # a step from a point where the FMU is not (FMI 2.0 section 4.2.2) is discarded with the reason (an
            # out-of-range input, the first way this test provoked a discard, FmuInstance.set now refuses itself)
            reason = first.do_step(0.001, time=5.0)
            assert "first: step discarded" in reason and "currentCommunicationPoint = 5.0 s" in reason
            assert any("currentCommunicationPoint = 5.0 s" in message for message in first.messages)
            assert second.messages == []
        # the second instance closed: the first still hears its model
        assert "currentCommunicationPoint = 5.0 s" in first.do_step(0.001, time=5.0) and first.time == 0.0


CHILD = r'''
import os, sys
from supercav_fmu.fmu_driver import FmuInstance

fmu = FmuInstance(sys.argv[1], instance_name="closed")
fmu.start({})
assert fmu.do_step(0.001) == ""
fmu.close()
fmu.close()
for label, call in (("get", lambda: fmu.get(["depth"])), ("set", lambda: fmu.set("delta_z", 1.0)),
                    ("start", lambda: fmu.start({})), ("do_step", lambda: fmu.do_step(0.001))):
    try:
        call()
        print(label, "answered")
    except RuntimeError as error:
        print(label, "refused:", error)
with FmuInstance(sys.argv[1], instance_name="with") as inside:
    inside.start({})
    inside.close()  # and __exit__ closes again
print("done", flush=True)
os._exit(0)
'''


def test_a_closed_fmu_instance_is_refused_and_closes_once(fmu_path, fmu_workdir):
    done = subprocess.run([sys.executable, "-c", CHILD, str(fmu_path)], cwd=fmu_workdir, capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, (done.returncode, done.stdout, done.stderr[-2000:])
    lines = done.stdout.splitlines()
    assert lines[-1] == "done"
    for label in ("get", "set", "start", "do_step"):
        assert f"{label} refused: fmu_driver.FmuInstance: the FMU instance is closed (make a new one)" in lines
