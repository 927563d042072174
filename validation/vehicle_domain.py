"""The section 5 vehicle's runs against the transom planing law's domain (a study; ``python -m validation.vehicle_domain``).

The planing law loads the transom only (``supercav_fmu.planing``); ``VehicleDynamics.body_wetting`` says where
else the body surface lies beyond the cavity wall (docs/physics-planing-fins.md section 1a). The report checks
the domain at the Table 3 balances (``linear/planing_domain/vehicle/<beta>``); this study follows it along the
report's vehicle runs (``validation.vehicle.started_case``: Figs. 9-11, section 8), sampling the body every
``sample_interval`` seconds of model time, and prints one line per run. Measured 2026-12-13: docs/vehicle.md
"The planing law's domain along the runs".
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass

import numpy as np

from supercav_fmu.checks import check_positive

from . import vehicle as vh

#: Sample interval of the study [s] of model time (CHOICE: 1.2 m of path at 120 m/s; the runs' pitch
#: oscillations are 11-12 Hz, so a wetting that lasts a cycle is seen).
SAMPLE_INTERVAL = 0.01

#: The report's vehicle cases: (label, cone angle [deg], autopilot, delta_z [deg] or None, delta_y [deg],
#: pitch-rate seed [rad/s], distance [m]) (validation.vehicle: Fig. 9 a / b, section 8, Fig. 11).
CASES = (
    ("section 8, 40 deg, delta_z 1.2 deg", 40.0, False, 1.2, 0.0, 0.0, 700.0),
    ("section 8, 60 deg, delta_z 4.3 deg", 60.0, False, 4.3, 0.0, 0.0, 700.0),
    ("Fig. 9 b, 40 deg, law (17)", 40.0, True, None, 0.0, vh.FIG9_PITCH_RATE_SEED, 500.0),
    ("Fig. 9 a, 40 deg, open loop", 40.0, False, None, 0.0, vh.FIG9_PITCH_RATE_SEED, 500.0),
    ("Fig. 9 a, disk, open loop", 180.0, False, None, 0.0, vh.FIG9_PITCH_RATE_SEED, 500.0),
    ("course, 40 deg, delta_y 0.3 deg", 40.0, True, None, 0.3, 0.0, 500.0),
    ("course, disk, delta_y 0.3 deg", 180.0, True, None, 0.3, 0.0, 500.0),
)


@dataclass(frozen=True)
class DomainRun:
    """The domain along one run: samples, the share with the nose frustum wetted, the body's wetted share."""

    label: str
    samples: int
    distance: float          # horizontal distance reached [m]
    event: str | None        # the event that ended the run (None: the distance reached)
    frustum_wetted_share: float   # share of the samples with the nose frustum wetted [1]
    first_frustum_wetting: float  # distance [m] of the first such sample (nan: none)
    max_wetted_share: float       # largest share of the body's stations wetted [1]
    median_wetted_share: float

    def text(self) -> str:
        first = "" if math.isnan(self.first_frustum_wetting) else f", first at {self.first_frustum_wetting:.0f} m"
        return (f"{self.label}: {self.samples} samples to {self.distance:.0f} m (event {self.event or 'none'}); "
                f"nose frustum wetted in {100.0 * self.frustum_wetted_share:.1f} % of them{first}; wetted share of "
                f"the body max {self.max_wetted_share:.3f}, median {self.median_wetted_share:.3f}")


def domain_run(label, cone_angle_deg, autopilot, delta_z_deg, delta_y_deg, pitch_rate_seed, distance,
               sample_interval: float = SAMPLE_INTERVAL) -> DomainRun:
    """Run one case (``validation.vehicle.started_case``) to ``distance`` [m] or its event, sampling the body."""
    check_positive("sample_interval", sample_interval, "vehicle_domain.domain_run", "s")
    check_positive("distance", distance, "vehicle_domain.domain_run", "m")
    sim = vh.started_case(cone_angle_deg, autopilot, delta_z_deg, delta_y_deg, vh.INTERNAL_STEP, None,
                          pitch_rate_seed)
    wetted, shares, positions = [], [], []
    event, k = None, 0
    while event is None and float(sim.state[0]) < distance:
        k += 1
        event = sim.run(stop_time=k * sample_interval, stop_distance=distance)  # an event: its name, else None
        wetting = sim.dynamics.body_wetting(sim.state, sim.cavity)
        wetted.append(wetting.forebody_wetted)
        shares.append(wetting.wetted_fraction)
        positions.append(float(sim.state[0]))
    wetted, shares = np.array(wetted, dtype=bool), np.array(shares, dtype=float)
    first = positions[int(np.argmax(wetted))] if wetted.any() else math.nan
    return DomainRun(label, len(shares), float(sim.state[0]), event, float(wetted.mean()), first,
                     float(shares.max()), float(np.median(shares)))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m validation.vehicle_domain", description=__doc__.splitlines()[0])
    parser.add_argument("--sample-interval", type=float, default=SAMPLE_INTERVAL, help="[s] of model time")
    args = parser.parse_args(argv)
    for case in CASES:
        print(domain_run(*case, sample_interval=args.sample_interval).text(), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
