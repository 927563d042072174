"""The documented disagreements: the only checks the report may count as "not reproduced".

A part tags a failing check ``[not reproduced]`` (:func:`validation.report.tagged_note`) when it fails the way the
docs explain. Until 2026-12-13 the tag alone decided the outcome, so a builder that tags every failure of a check
(the tank sigma, the free surface, the breathing mode, the rig's regimes) would have turned a future regression of
that check, or of a check that shares its builder, into a "not reproduced" with the old explanation (an audit of
the report's checks). Now the report counts a tagged failure as "not reproduced" only when its id is listed here,
with the page that explains it; any other tagged failure is a failure (``check_outcome``).

Adding an entry is a statement that the disagreement is understood and written down: name the doc and the
heading where it is (``tests/unit/test_known_disagreements.py`` checks that the heading exists).

The list is for the repository's default inputs (``tank_data/rig_assumptions.toml``, ``tank_data/tank_test.toml``),
and it is by id only: with another rig, a check outside the list that fails (one the default rig passes) is
shown as a failure, which is what a user comparing rigs needs to see; a listed id that fails is still "not
reproduced" there, whatever the reason of that failure (the entry explains the default inputs' failure only).
"""

from __future__ import annotations

import re

_TABLE3 = ("docs/vehicle.md", "Table 3 and the inflow angle")
_FIG8 = ("docs/vehicle.md", "Fig. 8: the balance against the mass-centre position")
_RUNS = ("docs/vehicle.md", "What the simulation shows")
_RICOCHET = ("docs/rig-runs.md", "15. Why the model has no ricochet")
_STEADY = ("docs/rig-runs.md", "30. The steady checks continued to 3 s")
_DOMAIN = ("docs/rig-runs.md", "18. The body in its cavity at the rig's trims")
_BREATHING = ("docs/rig-runs.md", "23. The paper's \"stable supercavitation flow\"")
_SIGMA = ("docs/rig-runs.md", "26. The model's cavitation number at the tank's air supply")
_SURFACE = ("docs/rig-runs.md", "28. The model's tank cavity against the free surface")
_CLOSED_LOOP = ("docs/linearisation.md", "3. Results")
_RIG_TRIM = ("docs/rig-runs.md", "21. The in-domain rig as the default")

#: Check id (a pattern where a check is parametrised: a segment ``*`` stands for exactly one non-empty segment of
#: the id, :func:`id_pattern`) -> (doc, the start of the text of the heading that explains the disagreement, without
#: its ``#`` marks).
DOCUMENTED: dict[str, tuple[str, str]] = {
    "table3/psi/150": _TABLE3,
    "table3/psi/180": _TABLE3,
    "table3/delta_z/180": _TABLE3,
    "fig8/linearity/delta_z/30": _FIG8,
    "fig8/linearity/psi/30": _FIG8,
    "fig10/surface_distance/40": _RUNS,
    "tank/regime/ricochet": _RICOCHET,
    "tank/ricochet_frequency": _RICOCHET,
    "tank/regime/lower_wall_planing/steady": _STEADY,
    "tank/regime/upper_wall_planing/steady": _STEADY,
    "tank/regime/upper_wall_planing/in_planing_domain": _DOMAIN,
    "tank/cavity/breathing_stable": _BREATHING,
    "tank/conditions/cavitation_number/40": _SIGMA,
    "tank/conditions/cavitation_number/60": _SIGMA,
    "tank/cavity/below_free_surface/*": _SURFACE,
    "linear/closed_loop_all_modes_stable/80": _CLOSED_LOOP,
    "linear/closed_loop_all_modes_stable/90": _CLOSED_LOOP,
    "linear/rig/*/*/lower_wall_trim_stable": _RIG_TRIM,
}


def id_pattern(pattern: str) -> re.Pattern:
    """The regular expression of one :data:`DOCUMENTED` key: its ``/``-separated segments literally, a segment ``*``
    as exactly one non-empty segment (``[^/]+``), matched against the whole id.

    ``fnmatch``'s ``*`` (used until this was found in review) also crosses ``/`` and matches nothing, so
    ``tank/cavity/below_free_surface/*`` documented ``tank/cavity/below_free_surface/`` and
    ``tank/cavity/below_free_surface/40/any/deeper/check`` as well.

    Raises
    ------
    ValueError
        A ``*`` that is part of a segment (``lower_*``): not a pattern this list uses.
    """
    segments = pattern.split("/")
    if any("*" in segment and segment != "*" for segment in segments):
        raise ValueError(f"known_disagreements: pattern {pattern!r} has a '*' inside a segment; only a whole "
                         f"segment '*' (one segment of the id) is supported")
    return re.compile("/".join("[^/]+" if segment == "*" else re.escape(segment) for segment in segments) + r"\Z")


def documentation(check_id) -> tuple[str, str] | None:
    """(doc, heading) of the documented disagreement ``check_id`` belongs to, or None.

    Parameters
    ----------
    check_id : str or None
        A check id as in ``results.json`` (e.g. ``"table3/psi/150"``); None or a non-string gives None.
    """
    if not isinstance(check_id, str):
        return None
    for pattern, where in DOCUMENTED.items():
        if id_pattern(pattern).match(check_id):
            return where
    return None


def is_documented(check_id) -> bool:
    """True when ``check_id`` is one of :data:`DOCUMENTED`'s disagreements."""
    return documentation(check_id) is not None
