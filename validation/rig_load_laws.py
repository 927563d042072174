"""The rig's pitch mode against the model's selectable load laws: a sensitivity, nothing adopted (docs/rig-runs.md
section 27).

The report's ``linear/rig/<V>/40/pitch_mode_frequency`` fails (3.58 / 3.06 / 3.20 Hz at 7 / 8.5 / 10 m/s against the
tank's 4.6 Hz). Sections 24 and 25 found that neither the pivot inertia nor the model length brings it there, and left
"the wall's stiffness and damping (the planing law)" untried. The model offers, where the literature offers more than
one, several relations for the loads at the tail (issue 3, "selectable"): this module takes the report's rig point
(40 deg, delta_z = 0, each towing speed) with each of them in turn, everything else as the report's, and gives the
trim and its linearised pitch mode.

The variants (each one interface parameter away from the report's model, :data:`VARIANTS`; sources in
docs/physics-planing-fins.md and docs/physics-cavity.md):

* planing: ``planing_model`` 1 (the sin*cos form), 2 (the unsteady impulse form, with the immersion-rate term that
  damps), 3 ("strip": the transom law along the wetted body, derived here, section 19);
* fins: ``fin_model`` 1 (Dzielski & Kurdila), 2 (the free-streamline Kirchhoff-Rayleigh plate); ``fin_wetting`` 1
  (the fully wetted plate where a fin does not pierce the cavity, section 17);
* the cavity axis: ``cavity_axis_lift`` 0 (the cavitator lift bends the axis at each section's birth, Logvinovich's
  memory, against the report's quasi-steady 1).

What is computed at each point: the report's trim choice (``linear.rig_point_trim``: the first statically restoring
trim of the upper-wall, lower-wall and free ones), its pitch and static stiffness, the pitch mode with p_c frozen (the
report's check) and with the gas in equilibrium, and the mode with the transit delay taken to zero (section 24's
probe). Disclosed: the three planing laws' frequencies were computed once, in an exploration, before this module was
written; the fin and axis variants were listed before any of them was run. A law that gave 4.6 Hz would not be
adopted for it: the choice of a relation on the tank's frequency would be a calibration on that target.
"""

from __future__ import annotations

import argparse
import math
import sys

from supercav_fmu.checks import ParameterError

from .results import write_study_rows
from .rig import RIG_SPEEDS

#: name -> (interface overrides, what it is); the first is the report's model.
VARIANTS = {
    "report": ({}, "the report's model: Logvinovich planing at the transom, Tulin fins, quasi-steady axis"),
    "planing sin*cos": ({"planing_model": 1}, "planing normal force with the sin*cos incidence form"),
    "planing unsteady": ({"planing_model": 2}, "planing in the unsteady impulse form (immersion-rate term)"),
    "planing strip": ({"planing_model": 3}, "the transom law at 48 stations along the wetted body (derived)"),
    "fins Dzielski-Kurdila": ({"fin_model": 1}, "fin relation of Dzielski & Kurdila"),
    "fins free-streamline": ({"fin_model": 2}, "free-streamline (Kirchhoff-Rayleigh) plate fins"),
    "fins wetted": ({"fin_wetting": 1}, "the fully wetted plate where a fin does not pierce the cavity"),
    "axis memory": ({"cavity_axis_lift": 0}, "the cavitator lift bends the axis at each section's birth"),
}
#: The report's frequency checks' cone [deg] and towing speeds [m/s].
CONE_ANGLE_DEG = 40.0
SPEEDS = RIG_SPEEDS


def law_point(variant: str, speed: float, cone_angle_deg: float = CONE_ANGLE_DEG) -> dict:
    """One row: the trim and pitch mode of the report's rig point with the load law ``variant`` (about 1 s).

    Parameters
    ----------
    variant : str
        A key of :data:`VARIANTS`.
    speed : float
        Towing speed [m/s], 7-10.
    cone_angle_deg : float
        Cone angle beta_n [deg].

    Returns
    -------
    dict
        ``variant``, ``speed`` [m/s], ``contact``, ``pitch_deg`` [deg], ``stiffness`` [1/s^2] (the pivot
        acceleration's slope against pitch; < 0 restoring), ``frequency_hz`` [Hz] and ``damping`` [1] of the pitch
        mode with p_c frozen, the same with the gas in equilibrium (``..._gas``), ``frequency_no_delay_hz`` [Hz];
        ``problem`` names what could not be computed (NaN values then).
    """
    from . import linear

    if variant not in VARIANTS:
        raise ParameterError(f"rig_load_laws.law_point: variant = {variant!r} is not one of {list(VARIANTS)}")
    row = {"variant": variant, "speed": float(speed), "cone_angle": float(cone_angle_deg), "contact": None,
           "pitch_deg": math.nan, "stiffness": math.nan, "frequency_hz": math.nan, "damping": math.nan,
           "frequency_gas_hz": math.nan, "damping_gas": math.nan, "frequency_no_delay_hz": math.nan, "problem": ""}
    trim = linear.rig_point_trim(speed, cone_angle_deg, overrides=dict(VARIANTS[variant][0]))
    return linear.rig_study_row(trim, row, gas_equilibrium=True)


def law_sweep(variants=tuple(VARIANTS), speeds=SPEEDS, cone_angle_deg: float = CONE_ANGLE_DEG,
              progress=None) -> list[dict]:
    """:func:`law_point` for every variant and speed (under 30 s for all; 6 s measured on a quiet machine)."""
    rows = []
    for variant in variants:
        for speed in speeds:
            row = law_point(variant, speed, cone_angle_deg)
            rows.append(row)
            if progress is not None:
                progress(row)
    return rows


def format_row(row: dict) -> str:
    """One printed line of the sweep."""
    head = f"{row['variant']:<22} V = {row['speed']:>4g} m/s:"
    if row["contact"] is None:
        return f"{head} {row['problem']}"
    return (f"{head} {row['contact']} trim {row['pitch_deg']:+.2f} deg (k {row['stiffness']:+.0f} 1/s^2), pitch mode "
            f"{row['frequency_hz']:.3f} Hz (zeta {row['damping']:+.3f}), gas in equilibrium "
            f"{row['frequency_gas_hz']:.3f} Hz (zeta {row['damping_gas']:+.3f}), without the delay "
            f"{row['frequency_no_delay_hz']:.3f} Hz" + (f"  [{row['problem']}]" if row["problem"] else ""))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m validation.rig_load_laws", description=__doc__.splitlines()[0])
    parser.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS), metavar="NAME",
                        help=f"load-law variants (default all: {', '.join(VARIANTS)})")
    parser.add_argument("--csv", help="also write the rows to this CSV file")
    args = parser.parse_args(argv)
    rows = law_sweep(args.variants, progress=lambda row: print(format_row(row), flush=True))
    write_study_rows(rows, args.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
