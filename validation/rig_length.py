"""The rig's pitch mode against its ASSUMED length: a sensitivity, nothing adopted (docs/rig-runs.md section 25).

The report's ``linear/rig/<V>/40/pitch_mode_frequency`` fails (3.88 / 3.14 / 3.27 Hz at 7 / 8.5 / 10 m/s when this rule
was written, 3.58 / 3.06 / 3.20 Hz since the consistent twin-vortex fit of docs/rig-runs.md section 26, against the
tank's 4.6 Hz), and section 24 found that no pivot inertia reaches 4.6 Hz while the cavity's transit delay from the
cavitator to the transom lowers the mode. The paper gives no dimension of the rig; its length (1.2 m, ASSUMED in
``tank_data/rig_assumptions.toml``) sets that delay, the moment arms and the cavity at the transom together. This
module asks how the linearised pitch mode moves with the length alone.

The rule (written down, and committed, before the sweep was run):

* Lengths :data:`LENGTHS`, 0.8-1.4 m in 0.1 m steps (the default 1.2 m among them). Every other entry of the
  default rig file is kept, with the file's rules for what follows from the length:
* the stations scale with the length: the pivot at 0.55 / 1.2 of it, the mass centre at 0.60 / 1.2 (half); the fins
  stay at the tail (trailing edge at the model end, quarter-chord station = length - 0.75 chord); the body's cylinder
  starts at 0.3 of the length (``rig_geometry.cylinder_start``, the model's rule);
* the diameters (cavitator 50 mm, body 100 mm) and the fins (20 x 10 mm) do not change: the cavity sets them;
* mass = the assumed 1322 kg/m^3 (``strip_planing.RIG_DENSITY``) times the body's volume; inertia about the mass
  centre = 0.060 m L^2 (``strip_planing.RIG_INERTIA_RATIO``), the pivot's offset adding m d^2 in the dynamics;
* at each length: whether it meets the planing-domain criterion of section 20 (law "strip", every tank cone at every
  speed), and at 40 deg and each speed the report's trim (the upper-wall trim if there is one, else the lower-wall
  one, else the free one, as ``linear.rig_point_trim``; since 2026-12-13 that function takes the first
  statically restoring one in the same order, and the sweep, re-run, gives the same rows), its pitch mode with p_c frozen (the report's check), the
  transit delay, and the mode with the delay taken to zero (``linear.rig_quasi_steady_frequency``, the probe of
  section 24), all with the report's planing law;
* (added after the first sweep's numbers were seen, not part of the rule committed before it) at each point, the
  largest pitch-mode frequency over section 24's scan of the pivot inertia (``linear.rig_inertia_scan``, 0.02-2 x
  the rule's inertia) and the factor at which it is reached: whether the two assumptions together reach 4.6 Hz;
* nothing is adopted from it: a length that gave 4.6 Hz would be a calibration on the tank's frequency, to be
  recorded as one (on one speed, the other two predictions), not a change of this study.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys

from supercav_fmu.checks import ParameterError, check_range

from .results import write_study_rows
from .rig import RIG_SPEEDS

#: The lengths of the sweep [m] (the rule above).
LENGTHS = (0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4)
#: The sweep's cone [deg] and towing speeds [m/s]: those of the report's frequency checks.
CONE_ANGLE_DEG = 40.0
SPEEDS = RIG_SPEEDS
#: The range of lengths :func:`length_rig_overrides` takes [m]: the cavity closes 2.0-2.4 m behind the cavitator at
#: 40 deg (docs/rig-runs.md section 12), so a model past 2 m would not be in its cavity; below 0.5 m the 0.3 L frustum
#: would end ahead of the fins' chord scale.
LENGTH_RANGE = (0.5, 2.0)


def length_rig_overrides(model_length: float, planing_model: int = 0, body_diameter: float | None = None) -> dict:
    """Interface parameters of the default rig at another length [m], by the module's rule (ALL ASSUMED).

    Parameters
    ----------
    model_length : float
        The model's length from the cavitator base plane to the transom [m], in :data:`LENGTH_RANGE`.
    planing_model : int
        The interface's ``planing_model`` (0, the report's law; 3, "strip", for the domain criterion).
    body_diameter : float, optional
        Another body diameter [m] (``validation.vented_rig``), the mass and inertia following it by the same rule;
        default the rig's.

    Returns
    -------
    dict
        ``body_length``, ``pivot_station``, ``x_cg``, ``fin_station`` [m], ``mass`` [kg], ``inertia_y`` about the mass
        centre and ``inertia_x`` [kg m^2], ``planing_model`` (and ``body_diameter`` [m] when given): for
        ``rig.rig_parameters(**overrides)``.
    """
    from .strip_planing import rig_mass_overrides
    from .tank_data import load_rig_assumptions

    where = "rig_length.length_rig_overrides"
    check_range("model_length", model_length, *LENGTH_RANGE, where, "m")
    default = load_rig_assumptions()
    scale = float(model_length) / default.model_length
    body = dataclasses.replace(default, model_length=float(model_length))
    diameter = {} if body_diameter is None else {"body_diameter": float(body_diameter)}
    if diameter:
        body = dataclasses.replace(body, **diameter)
    return {"planing_model": int(planing_model), "body_length": float(model_length),
            "pivot_station": default.pivot_station * scale, "x_cg": default.mass_centre_station * scale,
            "fin_station": float(model_length) - (default.model_length - default.fin_station),
            **diameter, **rig_mass_overrides(body)}


def in_domain_cases(model_length: float) -> int:
    """How many of the nine (cone, speed) cases of docs/rig-runs.md section 20's criterion the rig of that length
    meets (law "strip": a restoring trim with the nose frustum dry; ``strip_planing.in_domain_trims``)."""
    from .strip_planing import domain_cases

    return sum(bool(trims) for trims in domain_cases(length_rig_overrides(model_length, planing_model=3)).values())


def length_point(model_length: float, speed: float, cone_angle_deg: float = CONE_ANGLE_DEG,
                 inertia_scan: bool = True) -> dict:
    """One row of the sweep: the trim, the pitch mode (p_c frozen), the transit delay, the zero-delay probe and,
    when ``inertia_scan``, the largest frequency over the pivot-inertia scan with its factor (about 1.5 s)."""
    from . import linear

    trim = linear.rig_point_trim(speed, cone_angle_deg, overrides=length_rig_overrides(model_length))
    row = {"length_m": float(model_length), "speed": float(speed), "cone_angle": float(cone_angle_deg),
           "contact": None, "pitch_deg": math.nan, "frequency_hz": math.nan, "damping": math.nan,
           "transit_time_s": math.nan, "frequency_no_delay_hz": math.nan,
           "frequency_max_over_inertia_hz": math.nan, "inertia_factor_at_max": math.nan, "problem": ""}
    return linear.rig_study_row(trim, row, inertia_scan=inertia_scan)


def length_sweep(lengths=LENGTHS, speeds=SPEEDS, cone_angle_deg: float = CONE_ANGLE_DEG, domain: bool = True,
                 inertia_scan: bool = True, progress=None) -> list[dict]:
    """The rows of :func:`length_point` for every length and speed, with the length's in-domain count (of 9) when
    ``domain`` (about 10 s a length with both options)."""
    rows = []
    for length in lengths:
        cases = in_domain_cases(length) if domain else None
        for speed in speeds:
            row = {**length_point(length, speed, cone_angle_deg, inertia_scan), "cases_in_domain": cases}
            rows.append(row)
            if progress is not None:
                progress(row)
    return rows


def format_row(row: dict) -> str:
    """One printed line of the sweep."""
    domain = "" if row.get("cases_in_domain") is None else f"  in domain {row['cases_in_domain']}/9"
    if row["contact"] is None:
        return f"L = {row['length_m']:.2f} m, V = {row['speed']:g} m/s: {row['problem']}{domain}"
    return (f"L = {row['length_m']:.2f} m, V = {row['speed']:g} m/s: {row['contact']} trim {row['pitch_deg']:+.2f} deg,"
            f" pitch mode {row['frequency_hz']:.3f} Hz (zeta {row['damping']:+.3f}), delay {row['transit_time_s']:.3f} s,"
            f" without the delay {row['frequency_no_delay_hz']:.3f} Hz"
            + ("" if math.isnan(row["frequency_max_over_inertia_hz"]) else
               f", over the inertia scan at most {row['frequency_max_over_inertia_hz']:.3f} Hz"
               f" (x {row['inertia_factor_at_max']:.3g})") + domain
            + (f"  [{row['problem']}]" if row["problem"] else ""))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m validation.rig_length", description=__doc__.splitlines()[0])
    parser.add_argument("--lengths", type=float, nargs="+", default=list(LENGTHS), help="model lengths [m]")
    parser.add_argument("--no-domain", action="store_true", help="skip the planing-domain criterion (faster)")
    parser.add_argument("--no-inertia-scan", action="store_true", help="skip the pivot-inertia scan (faster)")
    parser.add_argument("--csv", help="also write the rows to this CSV file")
    args = parser.parse_args(argv)
    try:
        for length in args.lengths:
            check_range("--lengths", length, *LENGTH_RANGE, "python -m validation.rig_length", "m")
    except ParameterError as error:
        parser.error(str(error))
    rows = length_sweep(args.lengths, domain=not args.no_domain, inertia_scan=not args.no_inertia_scan,
                        progress=lambda row: print(format_row(row), flush=True))
    write_study_rows(rows, args.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
