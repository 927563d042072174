"""Acceptance: the body in its steady cavity at the linearised trims (the transom planing law's domain).

Criterion (``validation.body_wetting``): at a trim the body may be wetted only on its cylindrical afterbody,
the nose frustum dry, because the model loads the transom only (``supercav_fmu.planing``, Logvinovich's
relation as in Dzielski & Kurdila 2003). Values measured 2026-12-13 (docs/rig-runs.md section 18).
"""

from __future__ import annotations

import pytest

from validation import linear
from validation.body_wetting import forebody_wetted_length, trim_wetting

# The measurements of the rig that was the default until 2026-12-13 (tests/conftest.py).
pytestmark = pytest.mark.earlier_rig


@pytest.mark.parametrize("beta", [30.0, 40.0, 60.0, 80.0, 90.0, 120.0, 150.0, 180.0])
def test_table3_balances_plane_at_the_transom_only(beta):
    # Reference: paper section 6 ("planing on the lower wall"); measured transom immersion 0.14-0.35 mm, the
    # body dry ahead of the last 1 % of its length. Tolerance: the immersion below 1 mm (h/R < 0.006).
    result = trim_wetting(linear.trim_point(beta))
    assert forebody_wetted_length(result) == 0.0
    assert result.first_wetted_station >= 0.98 * result.length
    assert 0.0 < result.transom_immersion < 1e-3


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="docs/rig-runs.md section 18: at the rig's upper-wall trim (8.5 m/s, 40 deg, psi* -7.22 deg) "
                          "the body is wetted from station 0.096 m, 0.264 m of its nose frustum, the transom 46 mm "
                          "into the wall: outside the law's domain (consistent k_tv 0.0735, re-measured by the h19 "
                          "audit, 2026-12-13; -6.94 deg, 0.108 m, 0.252 m, 43 mm with k_tv 0.0971, section 18's)")
def test_rig_upper_wall_trim_keeps_the_nose_frustum_dry():
    trim = linear.cached_rig_trim(8.5, 40.0, "upper")
    assert trim is not None
    assert forebody_wetted_length(trim_wetting(trim)) == 0.0


def test_rig_lower_wall_trim_of_the_blunt_cone_is_within_the_domain():
    # Reference: the 120 deg cone's lower-wall trim at 8.5 m/s, the frustum dry. Tolerance: immersion below 1 mm.
    # Measured (docs/rig-runs.md section 18, k_tv 0.0971): psi* -0.51 deg, the load path's transom contact 0.09 mm,
    # the body's surface just clear of the wall. Re-measured by the h19 audit (2026-12-13, consistent k_tv 0.0735):
    # psi* -0.330 deg, transom_immersion 0.0 mm, no wetted station (the whole body clear of the wall), so the
    # immersion bound passes at its lower edge.
    trim = linear.cached_rig_trim(8.5, 120.0, "lower")
    assert trim is not None
    result = trim_wetting(trim)
    assert forebody_wetted_length(result) == 0.0
    assert 0.0 <= result.transom_immersion < 1e-3
