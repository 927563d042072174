"""Where the body lies in its cavity at the linearised trims: the domain of the transom planing law.

The model loads the afterbody at the transom only (``supercav_fmu.planing``: Logvinovich's relation
of a cylinder whose aft end planes on the cavity wall, [DK03]); it puts no pressure load where else the
body surface lies beyond the cavity wall (behind a cavity closure only friction and buoyancy). ``VehicleDynamics.body_wetting`` measures that along the whole
body; this module does it at the trims the report linearises (the Table 3 balances of paper section
6 and the towing-tank rig's trims of section 10), writes the table ``body_wetting.csv`` and the checks

* ``linear/planing_domain/vehicle/<beta>`` and ``linear/planing_domain/rig/<V>/<beta>``: the length of
  the nose frustum (ahead of the cylinder start) that is wetted at the trim [m], reference 0, exact.
  The criterion (stated 2026-12-13 with the first measurement of the rig's trims in view, see
  ``docs/rig-runs.md`` section 18): the transom law's wetted strip must lie on the cylindrical
  afterbody; a wetted frustum is a load the model does not have, so a number computed about that trim
  (a pitch-mode frequency, a margin) is outside the model's domain. A dry frustum is a necessary condition of
  the domain, not a sufficient one (a transom immersion beyond about one body radius is outside it too; the
  table gives h/R); and it is resolved to one station spacing (L / 100).

The table's columns are :data:`WETTING_COLUMNS`; the figure is ``figures_linear.plot_body_wetting``.
"""

from __future__ import annotations

import math

import numpy as np

from supercav_fmu.planing import BodyWetting

#: Columns of :func:`wetting_table` (``body_wetting.csv``).
WETTING_COLUMNS = ("point", "kind", "speed [m/s]", "beta_n [deg]", "contact", "psi* [deg]",
                   "first wetted station [m]", "cylinder start [m]", "length [m]", "forebody wetted [m]",
                   "wetted share [1]", "transom immersion [mm]", "transom immersion / R [1]")

#: Source text of the checks (the planing module's statement of its domain).
DOMAIN_SOURCE = ("domain of the transom planing law (supercav_fmu.planing, Logvinovich's relation as in Dzielski & "
                 "Kurdila 2003): the wetted strip lies on the cylindrical afterbody, the nose frustum dry")


def trim_wetting(trim, stations=None) -> BodyWetting:
    """The body's clearance to its steady cavity at a trim (``linear.TrimPoint`` or ``RigTrimPoint``).

    The cavity is the trim's own developed steady cavity (``VehicleDynamics.steady_cavity`` at the trim's
    state, controls, sigma and section spacing), the one its loads were balanced in.

    Parameters
    ----------
    trim : validation.linear.TrimPoint
        A trim of :func:`validation.linear.trim_point` or :func:`validation.linear.rig_trim_point`.
    stations : array_like, optional
        Body stations [m]; default those of ``VehicleDynamics.body_wetting``.

    Returns
    -------
    supercav_fmu.planing.BodyWetting
    """
    dynamics = trim.dynamics
    state = trim.state
    cavity, _ = dynamics.steady_cavity(state, trim.controls, trim.sigma, trim.spacing)
    return dynamics.body_wetting(state, cavity, stations)


def forebody_wetted_length(wetting: BodyWetting) -> float:
    """Length of the nose frustum that is wetted [m]: cylinder start minus the foremost wetted station, or 0."""
    first = wetting.first_wetted_station
    if math.isnan(first) or first >= wetting.cylinder_start:
        return 0.0
    return float(wetting.cylinder_start - first)


def wetting_row(point: str, kind: str, trim, wetting: BodyWetting, contact: str) -> dict:
    """One row of :func:`wetting_table` (SI inside, the columns' units in their names)."""
    radius = trim.dynamics.vehicle.body_radius
    return {"point": point, "kind": kind, "speed [m/s]": trim.speed,
            "beta_n [deg]": round(math.degrees(trim.cone_angle), 9), "contact": contact,
            "psi* [deg]": math.degrees(trim.pitch), "first wetted station [m]": wetting.first_wetted_station,
            "cylinder start [m]": wetting.cylinder_start, "length [m]": wetting.length,
            "forebody wetted [m]": forebody_wetted_length(wetting),
            "wetted share [1]": wetting.wetted_fraction, "transom immersion [mm]": 1e3 * wetting.transom_immersion,
            "transom immersion / R [1]": wetting.transom_immersion / radius}


def wetting_points(vehicle_trims: dict, rig_trims: dict) -> list[tuple[str, str, object, BodyWetting, str]]:
    """``(point id, kind, trim, wetting, contact)`` for every trim given.

    Parameters
    ----------
    vehicle_trims : dict
        beta_n [deg] -> ``TrimPoint`` (None entries are skipped).
    rig_trims : dict
        (towing speed [m/s], beta_n [deg]) -> ``RigTrimPoint`` (None entries are skipped).
    """
    points = []
    for beta, trim in sorted(vehicle_trims.items()):
        if trim is not None:
            points.append((f"vehicle/{beta:g}", "vehicle", trim, trim_wetting(trim), "lower"))
    for (speed, beta), trim in sorted(rig_trims.items()):
        if trim is not None:
            points.append((f"rig/{speed:g}/{beta:g}", "rig", trim, trim_wetting(trim), trim.contact))
    return points


def wetting_table(points):
    """The rows of :func:`wetting_points` as a ``pandas.DataFrame`` (:data:`WETTING_COLUMNS`)."""
    import pandas as pd

    return pd.DataFrame([wetting_row(*point) for point in points], columns=list(WETTING_COLUMNS))


def wetting_checks(points) -> list:
    """The checks ``linear/planing_domain/<point>`` (module docstring) of :func:`wetting_points`."""
    from .report import tagged_note
    from .results import compare

    checks = []
    for point, kind, trim, wetting, contact in points:
        radius = trim.dynamics.vehicle.body_radius
        first = wetting.first_wetted_station
        where = "dry everywhere" if math.isnan(first) else f"wetted from station {first:.3f} m"
        text = (f"{kind} trim, psi* = {math.degrees(trim.pitch):+.3f} deg, tail on the {contact} wall: body {where} "
                f"(cylinder from {wetting.cylinder_start:.3f} m, length {wetting.length:.3f} m), "
                f"{100.0 * wetting.wetted_fraction:.0f} % of the stations wetted, transom immersion "
                f"{1e3 * wetting.transom_immersion:.2f} mm (h/R = {wetting.transom_immersion / radius:.3f})")
        checks.append(compare(f"linear/planing_domain/{point}", forebody_wetted_length(wetting), 0.0, "m", 0.0,
                              DOMAIN_SOURCE, note=tagged_note("verification", text),
                              criterion="exact: no station of the nose frustum wetted (a necessary condition of "
                                        "the domain; stations every L / 100)"))
    return checks


def clearance_profiles(points) -> dict:
    """point id -> (stations / L [1], clearance [m]) of :func:`wetting_points`, for the figure."""
    return {point: (np.asarray(w.stations) / w.length, np.asarray(w.clearance)) for point, _, _, w, _ in points}
