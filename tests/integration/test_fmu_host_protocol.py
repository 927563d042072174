"""The FMU against the host protocol of FMI 2.0, the cases an audit of 2026-12-13 found wrong (a child process).

| check                                                              | reference                                  | tolerance |
|--------------------------------------------------------------------|--------------------------------------------|-----------|
| a '%s' in the instance name and in a rejected snapshot's text, with  | FMI 2.0 section 2.1.5 (a log message is a  | exit 0;   |
| fmpy's own logger: the host survives; our logger shows the text     | printf format); measured before: exit 139  | text      |
| a step of 1e9 s: discarded at once, named, the next step made        | the standard: a clear error, never hang    | discard   |
| steps past setupExperiment's stopTime: discarded, named              | FMI 2.0 section 4.2.2 (fmi2Error asked)    | discard   |
| at t = 1.7e9 s a step 0.4 s behind or 0.5 s ahead: discarded         | FMI 2.0 section 4.2.2; before: accepted    | discard   |
| at t = 1.7e9 s steps of 0.01 s (host round-off): no off-grid warning  | the step grid, 4 ulp of the host's time    | no log    |
| doStep in initialisation mode: discarded, and after exit the run     | FMI 2.0 state machine; before: blocked for | ok        |
| steps normally                                                       | good with a wrong message                  |           |
| setupExperiment / enter / exit initialisation after initialisation:  | FMI 2.0 state machine; before: accepted,   | discard   |
| refused, named; after fmi2Reset a new experiment runs                | the model silently rebuilt                 |           |
| an edited FMU state (13-value state cut to 2; an input of nan):      | the standard: an error naming the value;   | text; ok  |
| refused at setFMUstate, named; a valid state restored afterwards     | before: accepted, failed at the next step  |           |
| steps on                                                             |                                            |           |
"""

from __future__ import annotations

import json
import subprocess
import sys

from fmu_child import PREAMBLE

CHILD = PREAMBLE + r'''

def running(fmu):
    return bool(fmu.getBoolean([vr["model_running"]])[0])


result = {}

# '%' in messages, fmpy's own logger (the crash), then ours (the text)
fmu, record = instance("v%s%s%s", ours=False), []
call(record, "reject", lambda: fmu.setReal([vr["cone_angle"]], [500.0]))
call(record, "step", lambda: fmu.doStep(0.0, 0.01))
fmu.freeInstance()
fmu = instance("w", ours=False)
fmu.doStep(0.0, 0.01)
fmu.setFMUstate(fmu.deSerializeFMUstate(b'{"error": "100%s"}'))
call(record, "step after the %s state", lambda: fmu.doStep(0.01, 0.01))
fmu.freeInstance()
fmu = instance("x%s")
call(record, "ours", lambda: fmu.setFMUstate(fmu.deSerializeFMUstate(b'{"error": "100%s done"}')))
result["percent"] = record
fmu.freeInstance()

fmu, record = instance("long"), []
call(record, "1e9 s", lambda: fmu.doStep(0.0, 1e9))
call(record, "next", lambda: fmu.doStep(0.0, 0.01))
result["long step"] = record
fmu.freeInstance()

fmu, record = instance("stop", stop_time=0.05), []
for k in range(6):
    call(record, f"step {k}", lambda: fmu.doStep(k * 0.01, 0.01))
result["stop time"] = record
fmu.freeInstance()

fmu, record, t = instance("late", start_time=1.7e9), [], 1.7e9
for k in range(5):
    call(record, f"late step {k}", lambda: fmu.doStep(t, 0.01))
    t += 0.01
call(record, "0.4 s behind", lambda: fmu.doStep(t - 0.4, 0.01))
call(record, "0.5 s ahead", lambda: fmu.doStep(t + 0.5, 0.01))
call(record, "on time", lambda: fmu.doStep(t, 0.01))
result["late start"] = record
fmu.freeInstance()

fmu, record = instance("early", initialise=False), []
call(record, "step in initialisation mode", lambda: fmu.doStep(0.0, 0.01))
fmu.exitInitializationMode()
call(record, "first step", lambda: fmu.doStep(0.0, 0.01))
record.append({"call": "running", "status": running(fmu)})
result["early step"] = record
fmu.freeInstance()

fmu, record = instance("again"), []
fmu.doStep(0.0, 0.01)
call(record, "setupExperiment", lambda: fmu.setupExperiment(startTime=0.0))
call(record, "step", lambda: fmu.doStep(0.01, 0.01))
call(record, "enter", lambda: fmu.enterInitializationMode())
call(record, "exit", lambda: fmu.exitInitializationMode())
fmu.reset()
fmu.setupExperiment(startTime=0.0)
fmu.enterInitializationMode()
fmu.exitInitializationMode()
call(record, "after reset", lambda: fmu.doStep(0.0, 0.01))
result["life cycle"] = record
fmu.freeInstance()

fmu, record = instance("state"), []
fmu.doStep(0.0, 0.01)
good = fmu.getFMUstate()
snapshot = json.loads(bytes(fmu.serializeFMUstate(good)))
for label, edit in (("state cut", ("simulation", "state", [1.0, 2.0])), ("nan input", ("inputs", "delta_z", math.nan))):
    edited = json.loads(json.dumps(snapshot))
    edited[edit[0]][edit[1]] = edit[2]
    call(record, label, lambda: fmu.setFMUstate(fmu.deSerializeFMUstate(json.dumps(edited).encode())))
    call(record, "step", lambda: fmu.doStep(0.01, 0.01))
fmu.setFMUstate(good)
call(record, "restored good", lambda: fmu.doStep(0.01, 0.01))
result["edited state"] = record
# a state the model refuses leaves the instance's outputs as they were (a second audit of 2026-12-13: the snapshot's
# outputs were restored before the model refused its state): the distance after 0.02 s, not the snapshot's 0.01 s
before = fmu.getReal([vr["distance"]])[0]
edited = json.loads(json.dumps(snapshot))
edited["simulation"]["state"] = [1.0, 2.0]
fmu.setFMUstate(fmu.deSerializeFMUstate(json.dumps(edited).encode()))
result["refused state outputs"] = {"before": before, "after": fmu.getReal([vr["distance"]])[0],
                                   "snapshot": snapshot["outputs"]["distance"]}
fmu.freeInstance()
print("RESULT" + json.dumps(result))
sys.stdout.flush()
os._exit(0)
'''

DISCARD = 2


def _run(fmu_path, fmu_workdir) -> dict:
    done = subprocess.run([sys.executable, "-c", CHILD, str(fmu_path)], cwd=fmu_workdir, capture_output=True,
                          text=True, timeout=600)
    lines = [line for line in done.stdout.splitlines() if line.startswith("RESULT")]
    assert done.returncode == 0 and lines, f"exit {done.returncode}\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return json.loads(lines[-1][len("RESULT"):])


def _logged(record, *texts) -> bool:
    return any(all(text in message for text in texts) for message in record["log"])


def test_the_host_protocol_cases_are_refused_named_and_survived(fmu_path, fmu_workdir):
    result = _run(fmu_path, fmu_workdir)

    reject, step, after_state, ours = result["percent"]     # the child lived through fmpy's own logger
    assert reject["status"] == "ok" and step["status"] == DISCARD and after_state["status"] == DISCARD
    assert ours["status"] == "ok" and _logged(ours, "x%s: restored an invalid FMU state: 100%s done"), ours

    long_step, following = result["long step"]
    assert long_step["status"] == DISCARD and _logged(long_step, "1000000000.0 s needs more than 1000000 internal "
                                                                 "steps", "step not made"), long_step
    assert following["status"] == "ok", following            # this step only

    steps = result["stop time"]
    assert [s["status"] for s in steps] == ["ok"] * 5 + [DISCARD], steps
    assert _logged(steps[-1], "goes past the stopTime = 0.05 s"), steps[-1]

    *late_steps, behind, ahead, on_time = result["late start"]
    # on the step grid up to the host's round-off at t = 1.7e9 s (ulp 2.4e-7 s): no off-grid warning (a review of
    # 2026-12-13 found one, naming two equal times)
    assert len(late_steps) == 5 and all(step["status"] == "ok" for step in late_steps), late_steps
    assert not any(_logged(step, "not a whole number of internal steps") for step in late_steps + [on_time])
    for record in (behind, ahead):
        assert record["status"] == DISCARD and _logged(record, "but the FMU is at 1700000000.05"), record
    assert on_time["status"] == "ok", on_time

    early, first, running = result["early step"]
    assert early["status"] == DISCARD and _logged(early, "fmi2DoStep before fmi2ExitInitializationMode"), early
    assert first["status"] == "ok" and running["status"] is True, result["early step"]

    setup, step, enter, exit_, after_reset = result["life cycle"]
    assert _logged(setup, "fmi2SetupExperiment after initialisation"), setup
    assert step["status"] == DISCARD and _logged(step, "fmi2SetupExperiment after initialisation"), step
    assert _logged(enter, "fmi2EnterInitializationMode after initialisation"), enter
    assert _logged(exit_, "fmi2ExitInitializationMode after initialisation"), exit_
    assert after_reset["status"] == "ok", after_reset

    cut, cut_step, nan_input, nan_step, restored = result["edited state"]
    assert _logged(cut, "state = [1.0, 2.0] is not 13 finite values"), cut
    assert cut_step["status"] == DISCARD
    assert _logged(nan_input, "restored an invalid FMU state: input delta_z = nan"), nan_input
    assert nan_step["status"] == DISCARD
    assert restored["status"] == "ok", restored               # a valid state brings the instance back
    outputs = result["refused state outputs"]                 # all or nothing: the instance's own outputs kept
    assert outputs["after"] == outputs["before"] != outputs["snapshot"], outputs
