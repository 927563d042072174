"""Close the depth loop outside the FMU: a controller of your own on the SupercavVehicle FMU, through fmpy.

    .venv/bin/supercav build-fmu --out build/
    .venv/bin/python examples/external_autopilot.py build/SupercavVehicle.fmu [--cone-angle 40] [--distance 500]
        [--supply-drop 0.2] [--out run_external/]

The FMU runs twice from the balanced start of [P] section 6 (``start_balanced``), with the same disturbance: the
gas supply drops by ``--supply-drop`` (a share, default 20 %) at ``--drop-time`` (default 0.5 s), so that the cavity
shrinks and the vehicle must be held at depth while it does.

* **internal**: the FMU's own stabiliser (``autopilot = true``: law (16) or (17) of [P] section 7 inside the model,
  evaluated at every internal step).
* **external**: ``autopilot = false``; this script reads the outputs ``depth``, ``pitch``, ``pitch_rate``, ``speed``
  and the balance ``delta_z_balanced``, ``pitch_balanced`` at every communication point and sets the input
  ``delta_z`` from the same law, :class:`supercav_fmu.autopilot.DepthStabilizer`, held over the step (a
  zero-order hold, as any sampled controller); with ``delta_z_from_balance = true`` the input is the command's
  offset from the balanced delta_z*, so that it stays within the input's [-20, 20] deg at every cone. Replace :func:`law_17_controller` by your own law.

It prints the largest depth error of each run and their largest difference, and writes ``runs.csv`` and
``runs.png`` into ``--out``. With the communication step equal to the model's internal step (1 ms, the defaults of
both) the two runs agree to round-off: the model, too, computes its controls once per internal step, at the step's
start (``Simulation._step``), so a controller sampled at that step is the same law (measured 2026-12-13 on the
500 m run at 40 deg with a 20 % supply drop: 7.66 mm both, 9e-15 m apart; the integration test
``tests/integration/test_external_autopilot_example.py`` holds them within 1e-9 m over 100 m). Sampled more
coarsely, the law loses the fast planing and cavity dynamics: ``--step 0.005`` gave 8.11 mm, ``--step 0.01``
27.20 mm with delta_z bursting to 6 deg (the same run; the stabiliser's gains are the paper's k = (2, 5, 10), tuned
for a continuous law).

The loop uses :class:`supercav_fmu.fmu_driver.FmuInstance` (fmpy's ``FMU2Slave`` with the driver's log callbacks:
fmpy's ``simulate_fmu`` cannot feed outputs back to inputs). Names and units are the FMU interface's
(docs/fmu-interface.md: degrees and deg/s at the interface).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path

from supercav_fmu import interface
from supercav_fmu.autopilot import DepthStabilizer, law_for_cone_angle
from supercav_fmu.checks import ParameterError, check_range, output_folder_problem
from supercav_fmu.fmu_driver import INITIALISATION_FAILED, FmuInstance
from supercav_fmu.fmu_experiment import STOP_TIME_MARGIN

#: Outputs recorded at every communication point (interface names and units).
RECORDED = ("distance", "depth", "pitch", "pitch_rate", "speed", "delta_z_applied", "cavity_length",
            "cavitation_number")


def law_17_controller(outputs: dict, parameters: dict) -> float:
    """The rotary angle delta_z [deg] of laws (16)/(17) ([P] section 7) from the FMU's outputs: a stand-in for the
    user's own law. ``outputs`` by interface name and unit (depth [m], pitch [deg], pitch_rate [deg/s], speed [m/s],
    delta_z_balanced / pitch_balanced [deg]); ``parameters`` the run's start values (gains k1-k3, body_length,
    initial_depth, cone angle)."""
    stabilizer = DepthStabilizer(
        delta_z_balanced=math.radians(outputs["delta_z_balanced"]), pitch_balanced=math.radians(outputs["pitch_balanced"]),
        k1=parameters["k1"], k2=parameters["k2"], k3=parameters["k3"],
        law=law_for_cone_angle(math.radians(parameters["cone_angle"])), reference_length=parameters["body_length"])
    # the height above the start's depth (positive up), as the FMU's own stabiliser refers it
    height = parameters["initial_depth"] - outputs["depth"]
    # pitch_rate is the body rate omega_z; in a run without yaw and roll it is d psi / dt, the stabiliser's rate
    command = stabilizer.command(height, math.radians(outputs["pitch"]), math.radians(outputs["pitch_rate"]),
                                 outputs["speed"])
    return math.degrees(command)


def run(fmu_path, cone_angle: float = 40.0, distance: float = 500.0, supply_drop: float = 0.2,
        drop_time: float = 0.5, step: float = 1.0e-3, external: bool = True, progress=None):
    """One run of the FMU at ``cone_angle`` [deg] to ``distance`` [m] with communication step ``step`` [s]; the gas
    supply falls by the share ``supply_drop`` at ``drop_time`` [s]. ``external``: the loop closed by
    :func:`law_17_controller` here (``autopilot = false``); else the FMU's own stabiliser. Returns a
    pandas DataFrame (``time`` [s] and :data:`RECORDED`, interface units; ``attrs["stop_reason"]``)."""
    import pandas as pd

    where = "external_autopilot.run"
    check_range("supply_drop", supply_drop, 0.0, 1.0, where, "1", high_inclusive=False)
    check_range("distance", distance, 0.0, 1.0e4, where, "m", low_inclusive=False)
    check_range("step", step, 1.0e-4, 0.1, where, "s")
    # nan never dropped the supply (k * step >= nan is false): a run without the disturbance, exit 0
    check_range("drop_time", drop_time, 0.0, math.inf, where, "s", high_inclusive=False)
    problem = interface.value_problem(interface.by_name()["cone_angle"], cone_angle)
    if problem is not None:  # before a run: the FMU's discard, then the law's own error on the radian round trip
        raise ParameterError(f"{where}: {problem}")
    defaults = {v.name: v.start for v in interface.ALL_VARIABLES}
    # external: the input delta_z is the offset from the balance (delta_z_from_balance), so the law's command, which
    # holds delta_z* (-65 deg at 90 deg), stays in the input's [-20, 20] deg as the FMU's own stabiliser does
    parameters = {"start_balanced": True, "autopilot": not external, "delta_z_from_balance": external,
                  "cone_angle": float(cone_angle)}
    settings = {**defaults, **parameters}
    supply = float(settings["gas_supply_rate"])
    # a bound on the run, as fmu_driver.simulate's: the distance at the initial speed, times the margin
    last_step = math.ceil(STOP_TIME_MARGIN * distance / float(settings["initial_speed"]) / step)
    rows, stop_reason = [], ""
    with FmuInstance(fmu_path, instance_name="external" if external else "internal") as fmu:
        fmu.start(parameters)
        balance = dict(zip(("delta_z_balanced", "pitch_balanced"), fmu.get(["delta_z_balanced", "pitch_balanced"])))
        k = 0
        if not fmu.get("model_running")[0]:  # the start was refused (e.g. no balance near beta_cr): its reason
            failed = [m for m in fmu.messages if INITIALISATION_FAILED in m]
            stop_reason = failed[-1] if failed else fmu.do_step(step, time=0.0)
            rows.append({"time": 0.0, **dict(zip(RECORDED, fmu.get(RECORDED)))})
        while not stop_reason:
            values = dict(zip(RECORDED, fmu.get(RECORDED)))
            rows.append({"time": k * step, **values})
            if values["distance"] >= distance:
                break
            if k >= last_step:
                stop_reason = (f"{where}: {distance:g} m not reached within {STOP_TIME_MARGIN:g} x its time at the "
                               f"initial speed ({k * step:g} s)")
                break
            if k * step >= drop_time:
                fmu.set("gas_supply_rate", supply * (1.0 - supply_drop))
            if external:
                fmu.set("delta_z", law_17_controller({**values, **balance}, settings) - balance["delta_z_balanced"])
            stop_reason = fmu.do_step(step, time=k * step)
            if stop_reason:
                break
            k += 1
            if progress is not None and k % 500 == 0:
                progress(values["distance"])
    frame = pd.DataFrame(rows)
    frame.attrs["stop_reason"] = stop_reason
    return frame


def depth_error(frame) -> float:
    """max |H - H0| [m] of a run."""
    return float((frame["depth"] - frame["depth"].iloc[0]).abs().max())


def compare(internal, external) -> dict:
    """The largest depth errors [m] of both runs and their largest difference in depth [m] at common times."""
    common = min(len(internal), len(external))
    difference = (internal["depth"].iloc[:common].to_numpy() - external["depth"].iloc[:common].to_numpy())
    return {"internal_m": depth_error(internal), "external_m": depth_error(external),
            "difference_m": float(abs(difference).max())}


def plot(internal, external, path, step: float) -> Path:
    """Depth error and rotary angle of both runs against distance (PNG at ``path``); ``step`` the external loop's
    communication step [s]."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, (depth_axis, angle_axis) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for frame, label, style in ((internal, "the FMU's own stabiliser", "-"),
                                (external, f"closed outside the FMU, sampled every {1e3 * step:g} ms", "--")):
        depth_axis.plot(frame["distance"], 1e3 * (frame["depth"] - frame["depth"].iloc[0]), style, label=label)
        angle_axis.plot(frame["distance"], frame["delta_z_applied"], style, label=label)
    depth_axis.set_ylabel("H - H0 [mm] (deeper +, climbing -)")
    angle_axis.set_ylabel("delta_z applied [deg]")
    angle_axis.set_xlabel("distance [m]")
    depth_axis.legend(fontsize=8)
    for axis in (depth_axis, angle_axis):
        axis.grid(alpha=0.3)
    figure.suptitle("Law (16)/(17) inside and outside the FMU, gas supply dropped (examples/external_autopilot.py)",
                    fontsize=10)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return Path(path)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("fmu", type=Path, help="SupercavVehicle.fmu (supercav build-fmu --out build/)")
    parser.add_argument("--cone-angle", type=float, default=40.0, help="beta_n [deg] (default 40)")
    parser.add_argument("--distance", type=float, default=500.0, help="run length [m] (default 500)")
    parser.add_argument("--supply-drop", type=float, default=0.2, help="share of the gas supply lost (default 0.2)")
    parser.add_argument("--drop-time", type=float, default=0.5, help="time of the drop [s] (default 0.5)")
    parser.add_argument("--step", type=float, default=1.0e-3, help="communication step [s] (default 1e-3)")
    parser.add_argument("--out", type=Path, default=Path("run_external"), help="folder of runs.csv, runs.png")
    args = parser.parse_args(argv)
    problem = output_folder_problem("--out", args.out, "runs.csv, runs.png")
    if problem is not None:  # checked before the runs (mkdir raised after them)
        print(f"external_autopilot: {problem}", file=sys.stderr)
        return 2
    try:
        options = dict(cone_angle=args.cone_angle, distance=args.distance, supply_drop=args.supply_drop,
                       drop_time=args.drop_time, step=args.step)
        report = lambda d: print(f"  {d:6.0f} m", file=sys.stderr, flush=True)  # noqa: E731
        internal = run(args.fmu, external=False, progress=report, **options)
        external = run(args.fmu, external=True, progress=report, **options)
    except (ParameterError, FileNotFoundError) as error:
        print(f"external_autopilot: {error}", file=sys.stderr)
        return 2
    for name, frame in (("internal", internal), ("external", external)):
        if frame.attrs["stop_reason"]:
            print(f"{name} run stopped: {frame.attrs['stop_reason']}")
    if any(INITIALISATION_FAILED in frame.attrs["stop_reason"] for frame in (internal, external)):
        # no run was made (e.g. no balance near beta_cr): nothing to compare (supercav simulate's exit 1)
        print("external_autopilot: the FMU could not initialise the run", file=sys.stderr)
        return 1
    result = compare(internal, external)
    common = min(len(internal), len(external))
    over = ("" if len(internal) == len(external) else
            f" (over the first {common} rows only, to {min(internal['distance'].iloc[common - 1], external['distance'].iloc[common - 1]):.4g} m)")
    print(f"max |H - H0|: {1e3 * result['internal_m']:.2f} mm with the FMU's stabiliser, "
          f"{1e3 * result['external_m']:.2f} mm closed outside; largest difference {1e3 * result['difference_m']:.3f} mm"
          + over)
    args.out.mkdir(parents=True, exist_ok=True)
    internal.assign(run="internal").to_csv(args.out / "runs.csv", index=False)
    external.assign(run="external").to_csv(args.out / "runs.csv", index=False, mode="a", header=False)
    print(f"wrote {args.out / 'runs.csv'} and {plot(internal, external, args.out / 'runs.png', args.step)}")
    return 0


if __name__ == "__main__":
    status = main()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(status)  # pythonfmu 0.7.0's binary can abort at interpreter exit (docs/fmi.md)
