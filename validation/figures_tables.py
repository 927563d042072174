"""Figures of the ``tables`` part: Tables 1-2 and the section 3-5 numbers of the paper against the model
(plotting only).

Curves are the model (:mod:`supercav_fmu.cavitator`, :mod:`supercav_fmu.cavity_steady`) evaluated on
a fine grid; markers are the paper's printed values (:mod:`validation.paper_reference`); a tolerance
band is drawn only where a check of :data:`validation.tables.TOLERANCES` compares that quantity.
Nothing here decides pass or fail: that is :mod:`validation.tables`. Each ``draw_*`` function returns
the figure; :func:`write_figures` saves and registers them.

* ``tables_table1_coefficients``: gamma (eq. 5), c_x0 (eq. 13), c_y0^delta (eq. 2) and
  |mu| = |c_y0^delta / c_x0| (eq. 15) against beta_n, Table 1 points overlaid (the mu points are the
  ratio of the two Table 1 rows: derived from the table, not printed), with beta_cr = 86.85 deg
  (section 3), |mu_disk| = 0.946, the crossover 65.4 deg and the gains at 60 and 40 deg (section 4).
* ``tables_table2_diameter_drag``: D_n (eq. 5) and F_nx (eq. 11) of the section 5 case against
  beta_n with the Table 2 points, and the relative deviation of F_nx with its +/- 1 % band. The
  disk (no friction term) is drawn as a point of its own, not joined to the cones.
* ``tables_cavity_shape``: the steady cavity (eqs. 6-8, 7) of cones equivalent to the 70 mm disk at
  sigma = 0.02, with the closure lengths, eq. (4)'s L_c and D_c, and the paper's L_c = 6.565 m with the
  check's band, zoomed in an inset.
* ``tables_fig4_relations``: c_y (eq. 1) and c_x (eqs. 3, 12) against delta_z at the conditions of
  the paper's Fig. 4 (sigma = 0.05, beta_n = 40 deg and the disk); illustrative, Fig. 4 is not tabulated.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from supercav_fmu import cavitator as cav
from supercav_fmu import cavity_steady

from . import paper_reference as ref
from . import report
from .tables import PAPER_CASE, TOLERANCES, Case

PART = "tables"
#: Cone angles of the curves [deg]: the validity range of eq. (13), 30-180 deg ([P] section 3).
CURVE_CONE_ANGLES_DEG = np.linspace(30.0, 180.0, 301)
#: Cone angles of the cavity-shape figure [deg] (columns of Tables 1-2; 180 = the disk).
CAVITY_CONE_ANGLES_DEG = (30.0, 40.0, 60.0, 90.0, 120.0, 180.0)
#: Cone angles [deg] and cavitation number [1] of the paper's Fig. 4 (a: 40 deg cone, b: disk; sigma = 0.05).
FIG4_CONE_ANGLES_DEG = (40.0, 180.0)
FIG4_SIGMA = 0.05
#: Rotary angles of the Fig. 4 curves [deg]: the range of eq. (1), |delta_z| <= 20 deg.
FIG4_ROTARY_ANGLES_DEG = np.linspace(-20.0, 20.0, 81)
#: |delta_z| [deg] within which eq. (3) agrees with the tank data ([P] section 2).
FIG4_EQ3_AGREEMENT_DEG = 15.0
DISK_DEG = 180.0


def _tolerance_text(prefix: str, unit: str) -> str:
    tolerance, kind = TOLERANCES[prefix]
    return f"{prefix}: " + (f"± {100 * tolerance:g} % relative" if kind == "relative" else f"± {tolerance:g} {unit}")


def _paper_points(table: dict) -> tuple[np.ndarray, np.ndarray]:
    angles = np.array(ref.TABLE_CONE_ANGLES_DEG)
    return angles, np.array([table[beta].value for beta in ref.TABLE_CONE_ANGLES_DEG])


def _is_disk_deg(cone_angles_deg) -> np.ndarray:
    """Mask of the disk (beta_n = 180 deg) in an array of cone angles [deg]."""
    return np.isclose(np.asarray(cone_angles_deg, dtype=float), DISK_DEG, rtol=0.0, atol=1e-9)


def _plot_cones_and_disk(axis, angles_deg, values, label, disk_label, **style):
    """Draw ``values`` of the cones as a curve and the disk's value as a separate marker.

    The disk is a different formula at 180 deg (c_y0^delta = -0.783 of [P] ref. [1]; no skin
    friction in eq. (11)), so joining it to the cone curve would draw a jump that is not a result.

    Parameters
    ----------
    axis : matplotlib.axes.Axes
    angles_deg : array_like
        Cone angles beta_n [deg].
    values : array_like
        Values at ``angles_deg`` (any unit).
    label, disk_label : str
        Legend entries of the cone curve and of the disk marker.
    """
    angles_deg = np.asarray(angles_deg, dtype=float)
    values = np.asarray(values, dtype=float)
    disk = _is_disk_deg(angles_deg)
    (line,) = axis.plot(angles_deg[~disk], values[~disk], label=label, **style)
    if disk.any():
        axis.plot(angles_deg[disk], values[disk], "s", color=line.get_color(), ms=5, label=disk_label)


# --------------------------------------------------------------------------------------------
# computed curves (the model's own functions, never the tables they are compared with)
# --------------------------------------------------------------------------------------------

def table1_curves(cone_angles_deg=CURVE_CONE_ANGLES_DEG) -> dict[str, np.ndarray]:
    """gamma, c_x0 [1], c_y0^delta and mu [1/rad] of the model on a grid of cone angles [deg]
    (eqs. 5, 13, 2, 15: the functions the ``tables`` checks use)."""
    beta = np.radians(np.asarray(cone_angles_deg, dtype=float))
    return {"beta_deg": np.asarray(cone_angles_deg, dtype=float), "gamma": cav.equivalent_disk_ratio(beta),
            "c_x0": cav.drag_coefficient_zero_sigma(beta), "c_y0_delta": cav.lift_slope_zero_sigma(beta),
            "mu": cav.efficiency(beta)}


def table2_curves(case: Case = PAPER_CASE, cone_angles_deg=CURVE_CONE_ANGLES_DEG) -> dict[str, np.ndarray]:
    """D_n [mm], F_nx and its pressure part F_nx1 [kN] of the section 5 case on a grid of cone angles
    (model: eqs. 5 and 11, the functions the ``tables`` checks use)."""
    water = case.water
    diameters, totals, pressures = [], [], []
    for beta_deg in cone_angles_deg:
        beta = math.radians(float(beta_deg))
        diameter = cav.base_diameter_for_equivalent_disk(case.equivalent_disk_diameter, beta)
        drag = cav.cavitator_drag_zero_rotation(diameter, beta, case.speed, case.sigma, water, case.friction)
        diameters.append(diameter * 1e3)
        totals.append(drag.total / 1e3)
        pressures.append(drag.pressure / 1e3)
    return {"beta_deg": np.asarray(cone_angles_deg, dtype=float), "D_n_mm": np.array(diameters),
            "F_nx_kN": np.array(totals), "F_nx1_kN": np.array(pressures)}


def cavity_profiles(case: Case = PAPER_CASE, cone_angles_deg=CAVITY_CONE_ANGLES_DEG, points: int = 800) -> dict:
    """Steady cavity of each cone equivalent to the case's disk, at the case's sigma.

    Parameters
    ----------
    case : Case
        D_n^(e) [m] and sigma [1] of [P] section 5.
    cone_angles_deg : sequence of float
        beta_n [deg].
    points : int
        Points of each profile from the base to the closure.

    Returns
    -------
    dict
        ``profiles``: beta [deg] -> dict of ``x_m`` (distance behind the base [m]), ``radius_m``
        (sqrt(S/pi) of eqs. 6-8 and 7 [m]), ``base_diameter_m`` (D_n, eq. 5 [m]), ``closure_m``
        (closure of the composite profile [m]); ``length_eq4_m`` and ``max_diameter_eq4_m``: L_c and
        D_c of eq. (4) [m], the same for every equivalent cone (D_n sqrt(c_x0) = const).
    """
    profiles = {}
    for beta_deg in cone_angles_deg:
        beta = math.radians(beta_deg)
        diameter = cav.base_diameter_for_equivalent_disk(case.equivalent_disk_diameter, beta)
        closure = float(cavity_steady.closure_length(diameter, beta, case.sigma))
        x = np.linspace(0.0, closure, points)
        profiles[beta_deg] = {"x_m": x, "radius_m": cavity_steady.section_radius(x, diameter, beta, case.sigma),
                              "base_diameter_m": diameter, "closure_m": closure}
    disk_c_x0 = cav.drag_coefficient_zero_sigma(math.pi)
    return {"profiles": profiles,
            "length_eq4_m": float(cavity_steady.cavity_length_eq4(case.equivalent_disk_diameter, disk_c_x0,
                                                                  case.sigma)),
            "max_diameter_eq4_m": float(cavity_steady.cavity_max_diameter(case.equivalent_disk_diameter,
                                                                          disk_c_x0, case.sigma))}


def fig4_curves(cone_angle_deg: float, sigma: float = FIG4_SIGMA,
                rotary_angles_deg=FIG4_ROTARY_ANGLES_DEG) -> dict[str, np.ndarray]:
    """c_y (eq. 1) and c_x (eq. 3 with c_x1 of eq. 12, no skin friction) [1] against delta_z [deg]."""
    beta = math.radians(cone_angle_deg)
    delta = np.radians(np.asarray(rotary_angles_deg, dtype=float))
    return {"delta_deg": np.asarray(rotary_angles_deg, dtype=float),
            "c_y": cav.lift_coefficient(beta, sigma, delta), "c_x": cav.drag_coefficient(beta, sigma, delta)}


# --------------------------------------------------------------------------------------------
# drawing
# --------------------------------------------------------------------------------------------

def _table1_mu_panel(axis, curves, angles, paper_mu):
    """|mu| of the model, Table 1's ratio and the section 4 numbers (disk, crossover, gains)."""
    disk = ref.DISK_EFFICIENCY.value
    axis.plot(curves["beta_deg"], np.abs(curves["mu"]), label="model |mu|, eq. (15)")
    axis.plot(angles, np.abs(paper_mu), "o", mfc="none", color="k", label="|c_y0^delta / c_x0| of Table 1 (derived)")
    gains = {60.0: 1.0 + ref.EFFICIENCY_GAIN_60_PERCENT.value / 100.0, 40.0: ref.EFFICIENCY_RATIO_40.value}
    axis.plot(list(gains), [disk * gain for gain in gains.values()], "+", color="C3", ms=11, mew=1.5,
              label="paper, section 4: 0.946 x 1.415 (60 deg), 0.946 x 4.4 (40 deg)")
    axis.axhline(disk, color="C2", ls=":", label=f"paper |mu_disk| = {disk:g} (section 4)")
    axis.axvline(ref.EFFICIENCY_CROSSOVER_DEG.value, color="C3", ls="--",
                 label=f"paper crossover {ref.EFFICIENCY_CROSSOVER_DEG.value:g} deg (section 4)")
    crossover = math.degrees(cav.efficiency_crossover_angle())
    axis.axvline(crossover, color="C0", ls=":", label=f"model crossover {crossover:.2f} deg")
    axis.set_ylabel("|mu| = |c_y0^delta / c_x0| [1/rad]")


def draw_table1(cone_angles_deg=CURVE_CONE_ANGLES_DEG):
    """Figure: gamma, c_x0, c_y0^delta and |mu| against beta_n, model curves and Table 1 points.

    Parameters
    ----------
    cone_angles_deg : array_like
        Cone angles of the model curves [deg], within 30-180 deg.

    Returns
    -------
    matplotlib.figure.Figure
        Four panels (gamma, c_x0, c_y0^delta, |mu|), each with its own legend.
    """
    import matplotlib.pyplot as plt

    curves = table1_curves(cone_angles_deg)
    angles, paper_gamma = _paper_points(ref.TABLE1_GAMMA)
    _, paper_c_x0 = _paper_points(ref.TABLE1_C_X0)
    _, paper_c_y0 = _paper_points(ref.TABLE1_C_Y0_DELTA)
    paper = {"mfc": "none", "color": "k", "label": "paper, Table 1"}

    figure, grid = plt.subplots(2, 2, figsize=(12.0, 8.0), constrained_layout=True)
    gamma_axis, c_x0_axis, c_y0_axis, mu_axis = grid.ravel()
    gamma_axis.plot(curves["beta_deg"], curves["gamma"], label="model, eq. (5)")
    gamma_axis.plot(angles, paper_gamma, "o", **paper)
    gamma_axis.set_ylabel("gamma = D_n / D_n^(e) [1]")
    c_x0_axis.plot(curves["beta_deg"], curves["c_x0"], label="model, eq. (13)")
    c_x0_axis.plot(angles, paper_c_x0, "o", **paper)
    c_x0_axis.set_ylabel("c_x0 [1]")
    _plot_cones_and_disk(c_y0_axis, curves["beta_deg"], curves["c_y0_delta"],
                         "model, eq. (2) (sign of its cubic term corrected)",
                         "model disk: -0.783 (section 2, ref. [1])")
    c_y0_axis.plot(angles, paper_c_y0, "o", **paper)
    c_y0_axis.axhline(0.0, color="0.6", lw=0.8)
    critical = math.degrees(cav.critical_cone_angle())
    c_y0_axis.axvline(critical, color="C1", ls="--", label=f"model beta_cr = {critical:.2f} deg")
    c_y0_axis.plot([ref.CRITICAL_CONE_ANGLE_DEG.value], [0.0], "kx", ms=9,
                   label=f"paper beta_cr = {ref.CRITICAL_CONE_ANGLE_DEG.value:g} deg (section 3)")
    c_y0_axis.set_ylabel("c_y0^delta [1/rad]")
    _table1_mu_panel(mu_axis, curves, angles, paper_c_y0 / paper_c_x0)
    for axis in grid.ravel():
        axis.set_xlabel("cone angle beta_n [deg]")
        axis.grid(alpha=0.3)
        axis.legend(fontsize=7.5)
    figure.suptitle("Table 1: cavitator coefficients at sigma = 0, model against the paper")
    return figure


def draw_table2(case: Case = PAPER_CASE, cone_angles_deg=CURVE_CONE_ANGLES_DEG):
    """Figure: D_n and F_nx against beta_n (section 5 case), Table 2 points, F_nx deviation band.

    Parameters
    ----------
    case : Case
        The section 5 case (D_n^(e) [m], V [m/s], sigma [1], rho [kg/m^3], nu [m^2/s], friction).
    cone_angles_deg : array_like
        Cone angles of the model curves [deg], within 30-180 deg.

    Returns
    -------
    matplotlib.figure.Figure
        Three panels: D_n [mm], F_nx [kN], F_nx deviation from Table 2 [%] with the checked band.
    """
    import matplotlib.pyplot as plt

    curves = table2_curves(case, cone_angles_deg)
    angles, paper_diameter = _paper_points(ref.TABLE2_BASE_DIAMETER_MM)
    _, paper_drag = _paper_points(ref.TABLE2_DRAG_KN)
    model_drag_at_points = table2_curves(case, angles)["F_nx_kN"]
    tolerance, _ = TOLERANCES["table2/F_nx"]

    figure, axes = plt.subplots(1, 3, figsize=(13.5, 4.2), constrained_layout=True)
    axes[0].plot(curves["beta_deg"], curves["D_n_mm"], label="model, eq. (5)")
    axes[0].plot(angles, paper_diameter, "o", mfc="none", color="k", label="paper, Table 2")
    axes[0].set_ylabel("base diameter D_n [mm]")
    _plot_cones_and_disk(axes[1], curves["beta_deg"], curves["F_nx_kN"], "model F_nx of the cones, eq. (11)",
                         "model F_nx of the disk (no friction term)")
    axes[1].plot(curves["beta_deg"], curves["F_nx1_kN"], ls="--", label="model F_nx1 (pressure part, eq. 12)")
    axes[1].plot(angles, paper_drag, "o", mfc="none", color="k", label="paper, Table 2")
    axes[1].set_ylabel("cavitator drag F_nx [kN]")
    deviation = 100.0 * (model_drag_at_points / paper_drag - 1.0)
    axes[2].axhspan(-100 * tolerance, 100 * tolerance, color="C2", alpha=0.15,
                    label=f"tolerance ± {100 * tolerance:g} % (checked)")
    axes[2].plot(angles, deviation, "o", ls="none", label="model / Table 2 - 1")
    axes[2].axhline(0.0, color="0.6", lw=0.8)
    axes[2].set_ylabel("F_nx deviation from Table 2 [%]")
    for axis in axes:
        axis.set_xlabel("cone angle beta_n [deg]")
        axis.grid(alpha=0.3)
        axis.legend(fontsize=7.5)
    figure.suptitle(f"Table 2: D_n^(e) = {1e3 * case.equivalent_disk_diameter:g} mm, V = {case.speed:g} m/s, "
                    f"sigma = {case.sigma:g}, rho = {case.density:g} kg/m^3, nu = {case.kinematic_viscosity:g} m^2/s "
                    f"(friction: {case.friction})")
    return figure


#: Half-width [m] of the closure inset of the cavity-shape figure around the paper's L_c, and its height [m].
CLOSURE_INSET_HALF_WIDTH_M = 0.12
CLOSURE_INSET_HEIGHT_M = 0.09


def _closure_inset(whole, data, band, paper_length):
    """Zoom of ``whole`` (the cavity-shape panel) on the closures near the paper's L_c: the profiles, their closure
    ticks, the check's ``band`` (low, high) [m] and the paper's L_c [m]; drawn above the profiles' closing part,
    under the legend, with the zoomed window outlined in ``whole``. Returns the inset axes (gid ``closure inset``)."""
    low, high = paper_length - CLOSURE_INSET_HALF_WIDTH_M, paper_length + CLOSURE_INSET_HALF_WIDTH_M
    inset = whole.inset_axes((0.56, 0.435, 0.41, 0.33), xlim=(low, high), ylim=(0.0, CLOSURE_INSET_HEIGHT_M))
    inset.set_gid("closure inset")
    for index, profile in enumerate(data["profiles"].values()):
        color = f"C{index}"
        inset.plot(profile["x_m"], profile["radius_m"], color=color)
        inset.plot([profile["closure_m"]], [0.0], "|", color=color, ms=12, mew=2)
    inset.axvspan(*band, color="k", alpha=0.12, gid="check band")
    inset.axvline(paper_length, color="k", lw=0.8)
    disk = data["profiles"].get(DISK_DEG)
    if disk is not None:
        inset.annotate(f"disk closure {disk['closure_m']:.3f} m", (disk["closure_m"], 0.0), xytext=(6, 28),
                       textcoords="offset points", fontsize=6.5, arrowprops=dict(arrowstyle="-", lw=0.6))
    inset.set_title(f"closures: band {band[0]:.3f}-{band[1]:.3f} m", fontsize=7, pad=2)
    inset.tick_params(labelsize=6.5)
    inset.grid(alpha=0.3)
    whole.indicate_inset_zoom(inset, edgecolor="0.4")
    return inset


def draw_cavity_shape(case: Case = PAPER_CASE, cone_angles_deg=CAVITY_CONE_ANGLES_DEG):
    """Figure: steady cavity radius against the distance behind the base, cones equivalent to one disk.

    Parameters
    ----------
    case : Case
        D_n^(e) [m] and sigma [1] of [P] section 5.
    cone_angles_deg : sequence of float
        beta_n [deg] of the profiles.

    Returns
    -------
    matplotlib.figure.Figure
        Left: the whole cavity [m] with the closures, eq. (4)'s L_c and D_c / 2 and the paper's
        L_c (solid line) with the checked band, and an inset under the profiles zooming on the closures
        around that band (:func:`_closure_inset`); right: the frontal part (eqs. 6, 8) and the start of
        eq. (7) [mm].
    """
    import matplotlib.pyplot as plt

    data = cavity_profiles(case, cone_angles_deg)
    tolerance, _ = TOLERANCES["text/cavity_length"]
    paper_length = ref.CAVITY_LENGTH_M.value
    figure, (whole, front) = plt.subplots(1, 2, figsize=(13.5, 5.4), constrained_layout=True,
                                          gridspec_kw={"width_ratios": [2.0, 1.0]})
    for index, (beta_deg, profile) in enumerate(data["profiles"].items()):
        color = f"C{index}"
        name = "disk" if beta_deg == DISK_DEG else f"{beta_deg:g} deg"
        whole.plot(profile["x_m"], profile["radius_m"], color=color,
                   label=f"model {name}: D_n = {1e3 * profile['base_diameter_m']:.1f} mm, "
                         f"closure {profile['closure_m']:.3f} m")
        whole.plot([profile["closure_m"]], [0.0], "|", color=color, ms=12, mew=2)
        near = profile["x_m"] <= 3.0 * profile["base_diameter_m"]
        front.plot(1e3 * profile["x_m"][near], 1e3 * profile["radius_m"][near], color=color, label=f"model {name}")
        x_1 = profile["base_diameter_m"]
        front.plot([1e3 * x_1], [1e3 * cavity_steady.section_radius(x_1, x_1, math.radians(beta_deg), case.sigma)],
                   "o", color=color, ms=4)
    band = (paper_length * (1 - tolerance), paper_length * (1 + tolerance))
    whole.axvspan(*band, color="k", alpha=0.12, gid="check band",
                  label=f"the check's band: paper L_c ± {100 * tolerance:g} % (compared with the disk's closure)")
    whole.axvline(paper_length, color="k", lw=0.8, gid="paper length",
                  label=f"paper L_c = {paper_length:g} m (section 5)")
    whole.axvline(data["length_eq4_m"], color="0.4", ls=":",
                  label=f"model eq. (4): L_c = {data['length_eq4_m']:.3f} m (not the reported length)")
    whole.axhline(0.5 * data["max_diameter_eq4_m"], color="0.4", ls="--",
                  label=f"model eq. (4): D_c / 2 = {0.5 * data['max_diameter_eq4_m']:.3f} m")
    whole.set_xlabel("distance behind the cavitator base x [m]")
    whole.set_ylabel("cavity radius R = sqrt(S / pi) [m]")
    whole.set_ylim(0.0, 1.35 * data["max_diameter_eq4_m"])  # room for the legend and the inset above the profiles
    whole.legend(fontsize=7, loc="upper center", ncol=2)
    _closure_inset(whole, data, band, paper_length)
    front.set_xlabel("x [mm]")
    front.set_ylabel("cavity radius R [mm]")
    front.set_title("frontal part: eq. (8) below 90 deg, eq. (6) from 90 deg;\ndots: x_1 = D_n", fontsize=8.5)
    front.legend(fontsize=7, loc="lower right")
    for axis in (whole, front):
        axis.grid(alpha=0.3)
    figure.suptitle(f"Steady cavity (eqs. 6-8) behind cavitators equivalent to the D_n^(e) = "
                    f"{1e3 * case.equivalent_disk_diameter:g} mm disk, sigma = {case.sigma:g}")
    return figure


def draw_fig4_relations(cone_angles_deg=FIG4_CONE_ANGLES_DEG, sigma: float = FIG4_SIGMA):
    """Figure: c_y and c_x against delta_z at the conditions of the paper's Fig. 4 (model only).

    Parameters
    ----------
    cone_angles_deg : sequence of float
        beta_n [deg], one panel each (the paper's Fig. 4: 40 deg and the disk).
    sigma : float
        Cavitation number [1] (Fig. 4: 0.05).

    Returns
    -------
    matplotlib.figure.Figure
        One panel per cone angle with c_y (eq. 1) and c_x (eqs. 3, 12) [1] against delta_z [deg].
    """
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(1, len(cone_angles_deg), figsize=(6.0 * len(cone_angles_deg), 4.2),
                                constrained_layout=True, squeeze=False)
    for axis, beta_deg in zip(axes[0], cone_angles_deg):
        curves = fig4_curves(beta_deg, sigma)
        axis.plot(curves["delta_deg"], curves["c_y"], label="model c_y, eq. (1)")
        axis.plot(curves["delta_deg"], curves["c_x"], ls="--", label="model c_x, eqs. (3), (12) (no skin friction)")
        for side in (-1.0, 1.0):
            axis.axvline(side * FIG4_EQ3_AGREEMENT_DEG, color="0.5", ls=":",
                         label=None if side < 0 else f"eq. (3) agrees with the tank data for |delta_z| < "
                                                     f"{FIG4_EQ3_AGREEMENT_DEG:g} deg (section 2)")
        axis.axhline(0.0, color="0.6", lw=0.8)
        name = "disk" if beta_deg == DISK_DEG else f"cone beta_n = {beta_deg:g} deg"
        axis.set_title(f"{name}, sigma = {sigma:g}", fontsize=9)
        axis.set_xlabel("rotary angle delta_z [deg]")
        axis.set_ylabel("c_y, c_x [1] (on pi D_n^2 / 4)")
        axis.grid(alpha=0.3)
        axis.legend(fontsize=7.5)
    figure.suptitle("Relations of the paper's Fig. 4 (model; the figure's measured points are not tabulated)")
    return figure


# --------------------------------------------------------------------------------------------
# saving and registering
# --------------------------------------------------------------------------------------------

def save_figure(out_dir: Path | str, name: str, figure, **record) -> report.FigureRecord:
    """Save ``figure`` as ``tables_<name>.png``, register it with ``record`` (caption, compared_with,
    tolerance, source: :func:`validation.report.register_figure`), close it and return the record."""
    import matplotlib.pyplot as plt

    try:
        return report.register_figure(out_dir, PART, name, figure=figure, **record)
    finally:
        plt.close(figure)


def write_figures(out_dir: Path | str) -> list[report.FigureRecord]:
    """Draw and register the figures of the ``tables`` part in ``out_dir/figures/``."""
    tolerance_table1 = [_tolerance_text("table1/gamma", "1"), _tolerance_text("table1/c_x0", "1"),
                        _tolerance_text("table1/c_y0_delta", "1/rad"), _tolerance_text("text/beta_critical", "deg"),
                        _tolerance_text("text/disk_efficiency", "1/rad"),
                        _tolerance_text("text/efficiency_crossover", "deg"),
                        _tolerance_text("text/efficiency_gain/60", "%"), _tolerance_text("text/efficiency_gain/40", "1")]
    return [
        save_figure(
            out_dir, "table1_coefficients", draw_table1(),
            caption="gamma (eq. 5), c_x0 (eq. 13), c_y0^delta (eq. 2, cubic term's sign corrected; the disk's "
                    "-0.783 of ref. [1] as its own square) and |mu| = |c_y0^delta / c_x0| (eq. 15) against the "
                    "cone angle: model curves, Table 1 values as circles (the |mu| circles are the ratio of the two "
                    "Table 1 rows, derived, not printed; the + are the section 4 gains times 0.946). The sign of "
                    "c_y0^delta changes at beta_cr; |mu| of a cone exceeds the disk's below the crossover.",
            compared_with="Table 1 (gamma, c_x0, c_y0^delta); section 3: beta_cr = 86.85 deg; section 4: |mu_disk| "
                          "= 0.946, crossover 65.4 deg, efficiency +41.5 % at 60 deg and 4.4 times at 40 deg",
            tolerance="; ".join(tolerance_table1),
            source="paper Table 1, section 3 (beta_cr), section 4 (efficiency)"),
        save_figure(
            out_dir, "table2_diameter_drag", draw_table2(),
            caption="Base diameter of the cone equivalent to the 70 mm disk (eq. 5) and its drag at zero rotary "
                    "angle (eq. 11, with turbulent skin friction on the generatrix; dashed: the pressure part, the "
                    "same for all equivalent cavitators) against the cone angle; the disk, whose drag has no friction "
                    "term (docs/physics-cavitator.md), is a separate square. Right: deviation of F_nx from Table 2 "
                    "with the checked tolerance band.",
            compared_with="Table 2 (D_n, F_nx)",
            tolerance="; ".join([_tolerance_text("table2/D_n", "mm"), _tolerance_text("table2/F_nx", "kN")]),
            source="paper Table 2, section 5 case"),
        save_figure(
            out_dir, "cavity_shape", draw_cavity_shape(),
            caption="Steady cavity radius of the composite profile (frontal part eq. (8) below 90 deg, eq. (6) from "
                    "90 deg, main part eq. (7)) behind cavitators equivalent to the 70 mm disk at sigma = 0.02, with "
                    "each closure (the length the model reports), eq. (4)'s L_c and D_c / 2 (equal for all equivalent "
                    "cavitators) and the paper's L_c = 6.565 m (solid line) with the band of the check, which compares the disk's "
                    "closure only; the inset zooms on the closures around that band. Right: the first 3 D_n behind "
                    "the base.",
            compared_with="section 5: L_c = 6.565 m (the disk's closure; the cones' profiles are not compared)",
            tolerance=_tolerance_text("text/cavity_length", "m"),
            source="paper section 5 (L_c), section 3 (eqs. 4, 6-8)"),
        save_figure(
            out_dir, "fig4_relations", draw_fig4_relations(),
            caption="Lift c_y (eq. 1 with c_y0^delta of eq. 2) and drag c_x (eq. 3 with c_x1 of eqs. 12-13, no skin "
                    "friction) against the rotary angle delta_z at the conditions of the paper's Fig. 4 (sigma = 0.05; "
                    "a: 40 deg cone, b: disk), over eq. (1)'s range |delta_z| <= 20 deg. Illustrative: the measured "
                    "points of Fig. 4 are not printed, so nothing is compared. The curve of Fig. 5, c_y0^delta(beta_n), "
                    "is the c_y0^delta panel of the Table 1 figure.",
            compared_with="", tolerance="",
            source="paper section 2, eqs. (1)-(3), Fig. 4 conditions; eqs. (12)-(13)"),
    ]
