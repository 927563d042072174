"""Memory of the paper's run in process: what the model holds, what recording costs, what an FMU state weighs.

The run is the one of ``bench_simulation.py`` (paper section 7, Fig. 9 b: beta_n = 40 deg, balanced start,
law (17) with k = (2, 5, 10), V = 120 m/s). Printed, each a median over ``--repeats`` runs (the Python heap is
deterministic; the repeats show that it is):

* the Python-heap peak of ``initialize()`` and of the time loop over ``--distance`` (default 500 m), four and
  sixteen times that distance, without recording: the model's state (the unsteady cavity's section store, the
  gas balance) must not grow with the distance run, so the last two peaks should agree (the first is lower:
  a few lazily built objects come after 500 m);
* the same 500 m with recording (``record=True``, the rows behind ``Simulation.results()``): the heap held by
  the record at the end, per internal step [bytes], and the DataFrame's size;
* the size of the time-stepping state an FMU serialises for ``fmi2GetFMUstate`` (``Simulation.get_state()``
  as JSON, the slave's format) [bytes];
* the process's peak resident set (``getrusage``, includes numpy, numba and their compiled code).

The heap is measured with ``tracemalloc`` (numpy reports its array buffers to it); numba's compiled kernels
allocate no Python objects in the loop. Run::

    .venv/bin/python benchmarks/bench_memory.py [--repeats 3] [--distance 500]
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import sys
import tracemalloc

from supercav_fmu.simulation import Simulation

#: The paper's run (sections 5-7): distance [m] and cone angle [deg] (as in bench_simulation.py).
PAPER_DISTANCE = 500.0
PAPER_CONE_ANGLE_DEG = 40.0
#: Parameters of the paper's run (interface names).
PAPER_PARAMETERS = {"start_balanced": True, "autopilot": True, "k1": 2.0, "k2": 5.0, "k3": 10.0}


def build(record: bool) -> Simulation:
    """The paper's 40 deg run with the interface defaults, recording each internal step if ``record``."""
    simulation = Simulation.from_parameters(dict(PAPER_PARAMETERS), record=record)
    simulation.set_inputs({"cone_angle": PAPER_CONE_ANGLE_DEG})
    return simulation


def heap_of_run(distance: float, record: bool) -> dict:
    """Python-heap figures [bytes] of one run over ``distance`` [m]: the peak of ``initialize()``, the peak of
    the time loop above what was held after initialisation, what is held at the end, and the steps run."""
    simulation = build(record)
    tracemalloc.start()
    simulation.initialize()
    init_current, init_peak = tracemalloc.get_traced_memory()
    tracemalloc.reset_peak()
    simulation.run(stop_distance=distance)
    end_current, loop_peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return {"init_peak": init_peak, "loop_peak": loop_peak - init_current, "held": end_current - init_current,
            "steps": simulation.step_index, "simulation": simulation}


def mib(n_bytes: float) -> str:
    """``n_bytes`` as MiB text."""
    return f"{n_bytes / 2 ** 20:.2f} MiB"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--distance", type=float, default=PAPER_DISTANCE, help="run distance [m] (paper: 500)")
    args = parser.parse_args(argv)
    if args.repeats < 1 or not args.distance > 0.0:
        parser.error(f"--repeats {args.repeats} must be >= 1 and --distance {args.distance} > 0")

    warm = build(False)   # the one-off imports, numba's compilation and lazy caches land outside the measurements
    warm.initialize()
    warm.run(stop_distance=10.0)
    figures: dict[str, list[float]] = {}
    for k in range(args.repeats):
        short = heap_of_run(args.distance, record=False)
        long = heap_of_run(4.0 * args.distance, record=False)
        longer = heap_of_run(16.0 * args.distance, record=False)
        recorded = heap_of_run(args.distance, record=True)
        frame = recorded["simulation"].results()
        state_json = json.dumps(recorded["simulation"].get_state())
        values = {"init_peak": short["init_peak"], "loop_peak_short": short["loop_peak"],
                  "loop_peak_long": long["loop_peak"], "loop_peak_longer": longer["loop_peak"],
                  "held_longer": longer["held"],
                  "record_per_step": recorded["held"] / recorded["steps"],
                  "frame": float(frame.memory_usage(deep=True).sum()), "state_json": float(len(state_json))}
        for key, value in values.items():
            figures.setdefault(key, []).append(value)
        print(f"repeat {k + 1}: loop peak " + ", ".join(
            f"{run['loop_peak'] / 1024:.1f} KiB over {factor * args.distance:g} m ({run['steps']} steps)"
            for factor, run in ((1, short), (4, long), (16, longer)))
            + f"; record {values['record_per_step']:.0f} B per step", flush=True)

    median = {key: statistics.median(value) for key, value in figures.items()}
    print(f"median over {args.repeats}:")
    print(f"  initialize(): heap peak {mib(median['init_peak'])}")
    growth = median["loop_peak_longer"] - median["loop_peak_long"]
    print(f"  time loop, no recording: heap peak above the initialised model {median['loop_peak_short'] / 1024:.1f} / "
          f"{median['loop_peak_long'] / 1024:.1f} / {median['loop_peak_longer'] / 1024:.1f} KiB over "
          f"{args.distance:g} / {4 * args.distance:g} / {16 * args.distance:g} m (growth from the second to the "
          f"third {growth / 1024:+.1f} KiB: 0 when the state is bounded); held after the longest run "
          f"{median['held_longer'] / 1024:.1f} KiB")
    print(f"  recording: {median['record_per_step']:.0f} bytes of heap per internal step "
          f"({mib(median['record_per_step'] * 1000.0)} per simulated second at 1 ms); results() DataFrame "
          f"{mib(median['frame'])} for {args.distance:g} m")
    print(f"  FMU state (Simulation.get_state() as JSON, fmi2GetFMUstate): {median['state_json'] / 1024:.1f} KiB")
    print(f"  process peak resident set: {mib(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
