"""Cost of one communication point's outputs: ``Simulation.outputs`` and the body-wetting diagnostic in it.

An FMU evaluates ``Simulation.outputs`` once per communication step; since the outputs ``body_wetted_fraction``
and ``forebody_wetted`` it holds ``VehicleDynamics.body_wetting`` (the clearance of the body surface to the cavity
wall at 100 stations, five cavity queries each, docs/physics-planing-fins.md section 1a). Printed, each the median
of ``--repeats`` timed calls after one untimed call, for two states:

* ``vehicle``: the paper's run (section 7, Fig. 9 b: beta_n = 40 deg, balanced start, law (17)) after 0.5 s;
* ``rig``: the assumed tank rig (``validation.rig.rig_parameters``, 8.5 m/s, start pitch 0) after 0.5 s;

the time of ``Simulation.outputs``, of ``body_wetting`` with the disc search (the default,
``cavity_unsteady._disc_search_start``) and with every point's section searched from the newest section, and
the ratio of the two searches (medians; the machines are shared, read ratios, not microseconds). Run::

    .venv/bin/python benchmarks/bench_outputs.py [--repeats 2000]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from supercav_fmu.simulation import Simulation

#: The paper's run (as bench_simulation.py and bench_memory.py).
PAPER_PARAMETERS = {"start_balanced": True, "autopilot": True, "k1": 2.0, "k2": 5.0, "k3": 10.0}
PAPER_CONE_ANGLE_DEG = 40.0
#: Simulated time before the outputs are timed [s] (a cavity laid by the run, not only the initial one).
SETTLE_TIME = 0.5


def vehicle_simulation() -> Simulation:
    """The paper's 40 deg run after :data:`SETTLE_TIME`."""
    simulation = Simulation.from_parameters(dict(PAPER_PARAMETERS))
    simulation.set_inputs({"cone_angle": PAPER_CONE_ANGLE_DEG})
    simulation.initialize()
    simulation.run(stop_time=SETTLE_TIME)
    return simulation


def rig_simulation() -> Simulation:
    """The assumed tank rig at 8.5 m/s from a level start after :data:`SETTLE_TIME`."""
    from validation import rig

    parameters = rig.rig_parameters(rig.load_rig_assumptions(), rig.load_tank_test(), start_pitch_deg=0.0,
                                    towing_speed=8.5)
    simulation = Simulation.from_parameters(parameters)
    simulation.initialize()
    simulation.run(stop_time=SETTLE_TIME)
    return simulation


def median_seconds(function, repeats: int) -> float:
    """Median wall time of ``function()`` over ``repeats`` calls after one untimed call [s]."""
    function()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def clearance_call(simulation: Simulation, disc_search: bool):
    """A callable computing the 100-station clearance of ``simulation``'s state with or without the disc search."""
    dynamics, cavity = simulation.dynamics, simulation.cavity
    stations = dynamics.body_wetting(simulation.state, cavity).stations
    radii = np.asarray(dynamics.vehicle.radius_at(stations, dynamics.cavitator_radius), dtype=float)
    state = np.asarray(simulation.state, dtype=float)

    def call():
        return dynamics._clearance(state, cavity, stations, radii, disc_search)
    return call


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=2000, help="timed calls per figure (default 2000)")
    args = parser.parse_args(argv)
    print(f"{'state':8s} {'sections':>8s} {'outputs [us]':>13s} {'wetting, disc [us]':>19s} "
          f"{'wetting, full [us]':>19s} {'disc / full':>11s}")
    for name, build in (("vehicle", vehicle_simulation), ("rig", rig_simulation)):
        simulation = build()
        outputs = median_seconds(simulation.outputs, args.repeats)
        disc = median_seconds(clearance_call(simulation, True), args.repeats)
        full = median_seconds(clearance_call(simulation, False), args.repeats)
        sections = simulation.cavity._end - simulation.cavity._start
        print(f"{name:8s} {sections:8d} {outputs * 1e6:13.1f} {disc * 1e6:19.1f} {full * 1e6:19.1f} "
              f"{disc / full:11.3f}")


if __name__ == "__main__":
    main()
