"""Your own depth controller from `supercav margins --export`, checked against the exact transit delay.

A worked example for control engineers (docs/linearisation.md section 9): everything below uses the exported file
alone, as a MATLAB user would use the .mat.

1. Read the 40 deg balance's linear models and rebuild the longitudinal plant (Pade state-space form).
2. Reproduce the printout's margins of the paper's law (17), L = -K G.
3. Design a static state feedback by LQR on the model *with the delay removed* (the cavity answering at once:
   A + E C, B + E D), u = delta_z - delta_z* = -K_lqr x.
4. Check it where it matters: the exact-delay closed loop det(s I - (A + B K) - exp(-s tau) (E C + E D K)) by the
   argument principle (validation.root_count), and its margins from the exact-delay frequency response. A design
   the Pade form calls stable can be unstable with the exact delay beyond the Pade range (a review found one,
   +2.06 +- 305j 1/s): always check step 4.

Run: ``python examples/design_from_export.py [FILE]`` (default: exports to ``margins/m40.npz`` first, about 6 s).
"""

from __future__ import annotations

import contextlib
import io
import sys
from pathlib import Path

import control as ct
import numpy as np

from validation import linear_export, margins_cli, root_count

#: LQR weights on (height [m], v_y [m/s], psi - psi* [rad], dpsi/dt [rad/s]) and on delta_z [rad]: a choice of this
#: example (of a small scan, the ones whose loop has a positive phase margin with the exact delay); the gains are
#: linear ones, the cavitator's +-20 deg of eq. (1) not considered.
STATE_WEIGHTS = (1.0e3, 1.0, 1.0e2, 1.0)
INPUT_WEIGHT = 10.0


def exact_margins(record: dict, gain: np.ndarray, omega: np.ndarray) -> tuple[float, float]:
    """(gain margin [1], phase margin [deg]) of L = -K G with G the exact-delay plant, from its frequency response."""
    response = np.array([complex(-(gain @ linear_export.exact_delay_response(record, "longitudinal", 1j * w))[0, 0])
                         for w in omega])
    gm, pm = ct.stability_margins(ct.frd(response, omega))[:2]
    return float(gm), float(pm)


def unstable_roots(record: dict, gain: np.ndarray) -> int:
    """Roots with Re s > 0 of the exact-delay closed loop with delta_z - delta_z* = gain x (argument principle)."""
    a, b, e, c, d = (record[f"longitudinal_delay_{m}"] for m in "ABECD")
    a0, a1 = a + b @ gain, e @ c + e @ d @ gain
    radius = 1.01 * root_count.retarded_root_bound(a0, a1) + 1.0
    count = root_count.right_half_plane_zeros(root_count.retarded_determinant(a0, a1, record["transit_time_s"]),
                                              radius, record["transit_time_s"])
    return int(count.count)


def main(argv=None) -> dict:
    argv = sys.argv[1:] if argv is None else argv
    path = Path(argv[0]) if argv else Path("margins/m40.npz")
    if not path.exists():  # the command of docs/linearisation.md section 9 (its printout not repeated here)
        print(f"{path} not found: exporting the section 5 vehicle's 40 deg balance there first "
              f"(supercav margins --cone-angle 40 --export {path}; about 6 s)")
        with contextlib.redirect_stdout(io.StringIO()):
            margins_cli.margins_main(["--cone-angle", "40", "--export", str(path)])
    record = linear_export.read_linear_model(path)
    print(f"linear model of {path}: cone angle {float(record['cone_angle_deg']):g} deg, {record['kind']}")
    plant = linear_export.state_space(record, "longitudinal")
    law = record["gain_K"]
    omega = np.logspace(-3, 3.5, 4000)

    # 2. the paper's law (17) on the Pade form, as the printout's Pade margins
    gm, pm = ct.stability_margins(ct.series(plant, ct.ss([], [], [], -law)))[:2]
    law_exact = exact_margins(record, law, omega)
    print(f"law {record['law']}, K = {np.round(law[0], 5)}: Pade-form margins GM {gm:.5g}, PM {pm:.3f} deg; "
          f"exact delay: GM {law_exact[0]:.5g}, PM {law_exact[1]:.3f} deg; unstable exact roots "
          f"{unstable_roots(record, law)}")

    # 3. LQR on the model without the delay
    a, b, e, c, d = (record[f"longitudinal_delay_{m}"] for m in "ABECD")
    k_lqr, _, _ = ct.lqr(a + e @ c, b + e @ d, np.diag(STATE_WEIGHTS), INPUT_WEIGHT)
    gain = -np.asarray(k_lqr)  # delta_z - delta_z* = gain x

    # 4. the check against the exact delay
    count = unstable_roots(record, gain)
    design_gm, design_pm = exact_margins(record, gain, omega)
    pade_closed = np.linalg.eigvals(ct.feedback(plant, ct.ss([], [], [], gain), sign=+1).A)
    print(f"LQR without the delay, K = {np.round(gain[0], 5)}: Pade-form closed loop "
          f"{'stable' if pade_closed.real.max() < 0 else 'UNSTABLE'}; exact delay: {count} unstable roots, "
          f"GM {design_gm:.4g}, PM {design_pm:.2f} deg")
    return {"law_margins": (gm, pm), "law_exact_margins": law_exact, "law_unstable": unstable_roots(record, law), "gain": gain,
            "unstable": count, "pade_stable": bool(pade_closed.real.max() < 0), "margins": (design_gm, design_pm)}


if __name__ == "__main__":
    main()
