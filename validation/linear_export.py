"""The linearised models of a trim point as a file, for the user's own control design.

``supercav margins ... --export FILE`` (:func:`write_linear_model`) writes what the printout is computed from:

* the **exact-delay form** of each block, ``dx/dt = A x + B u + E w(t - tau)``, ``w = C x + D u``
  (:func:`validation.linear.core_blocks`): the model's Jacobians at the trim, the cavitator signals ``w`` laying
  the cavity at the transom one transit time ``tau`` later (Logvinovich's principle, [P] section 3); no
  approximation of the delay. Not with the gas balance linearised (``--gas balance``), whose memory is not of
  this form (docs/linearisation.md section 8): then only the state-space form is written;
* the **state-space form** the margins are computed on (``ct.StateSpace``: the block with each delayed signal
  through a Pade approximant of the chosen order, ``ct.pade(1, n)`` realised by ``ct.tf2ss`` with A and B divided by
  tau, states ``delay_<signal>_x[k]``, and with ``--gas balance`` the gas balance's states; the states no input drives
  or no output sees removed, :func:`dead_states`, named in ``<block>_removed_states``), with its state, input
  and output names and the units of its inputs and outputs; for the vehicle also the depth-mode plant of the
  printout's depth-mode loop (``depth_modes``: the fast modes residualised, :func:`validation.linear.depth_mode_plant`);
* for the vehicle, the **law (16)/(17)** as a gain row, ``delta_z - delta_z* = K y`` with ``y`` the longitudinal
  outputs (loop broken at delta_z: ``L = -K G``), mass and pitch inertia, and the printed control effectiveness
  (with the cavity frozen, ``longitudinal_delay_B_cavity_frozen``; the exact-delay ``B`` has the quasi-steady
  cavity-axis bend of eq. (9) folded in and differs from it); for the rig, its pivot inertia;
* the **modes**: the roots of the exact-delay characteristic equation that the Pade poles stand for, refined by
  Newton's method (``*_roots``; the printout's pole lists are the Pade poles, ``*_poles``, which differ from them
  by the Pade error, e.g. -2.0014 +- 163.98j against -1.9578 +- 163.90j at 40 deg); every confirmed root is
  written, also those the printout leaves out (|s| tau beyond the Pade order).

The exact-delay transfer function of a block is ``G(s) = (s I - A - exp(-s tau) E C)^-1 (B + exp(-s tau) E D)``
(:func:`exact_delay_response`).

Formats, by the file's suffix (:data:`EXPORT_FORMATS`): ``.npz`` (numpy), ``.mat`` (MATLAB, ``scipy.io.savemat``;
names as cell arrays of strings; ``loadmat(..., squeeze_me=True)`` flattens a 22 x 1 ``B`` to (22,), which
:func:`read_linear_model` undoes) and ``.json`` (complex arrays as ``{"real": [...], "imag": [...]}``). Every format holds the same flat record of named entries
(:func:`linear_model_record`); :func:`read_linear_model` reads any of them back into it, and
:func:`state_space` rebuilds a block as ``ct.StateSpace``. Units: SI and radians (the ``*_units`` entries);
the model's conventions are those of docs/linearisation.md section 1 (height up, pitch psi - psi*, ...), and the
file says them itself: per block a ``<block>_signal_conventions`` entry (:func:`signal_conventions`: for every
state, input, output and delayed signal its unit, positive direction, and the FMU variable with the conversion),
the rotary-angle limit of eq. (1) (``rotary_angle_limit_deg``, :func:`rotary_angle_entries`) and the code that
made it (``source_commit``, ``source_tree_dirty``, :func:`provenance_entries`).
"""

from __future__ import annotations

import json
import math
import subprocess
from pathlib import Path

import numpy as np

from supercav_fmu import interface
from supercav_fmu.cavitator import ROTARY_ANGLE_MAX
from supercav_fmu.checks import ParameterError

from .linear import (
    LATERAL,
    LONGITUDINAL,
    RIG_PITCH,
    RIG_STATE_UNITS,
    SIGNAL_UNITS,
    SIGNALS,
    STATE_UNITS,
    STATES,
    INPUT_UNITS,
    INPUTS,
    RigAnalysis,
    TrimAnalysis,
    closed_loop,
    core_blocks,
    delay_plant_response,
    depth_mode_plant,
)

#: File suffixes :func:`write_linear_model` writes and :func:`read_linear_model` reads.
EXPORT_FORMATS = (".npz", ".mat", ".json")

#: The record's layout version (``format`` entry); a reader refuses another.
FORMAT = "supercav linear model 1"

#: The matrices of a block's state-space and exact-delay forms, and the name lists that give their shapes
#: (rows, columns) when a format has flattened them (MATLAB's 1 x n rows, JSON's lists).
_SHAPES = {"A": ("states", "states"), "B": ("states", "inputs"), "C": ("outputs", "states"),
           "D": ("outputs", "inputs")}
_DELAY_SHAPES = {"A": ("states", "states"), "B": ("states", "inputs"), "E": ("states", "signals"),
                 "C": ("signals", "states"), "D": ("signals", "inputs"), "B_cavity_frozen": ("states", "inputs")}

_DESCRIPTION = (
    "Linearised model of supercav at one trim point (deviations from the trim; SI units and radians). "
    "Exact-delay form <block>_delay_*: dx/dt = A x + B u + E w(t - tau), w = C x + D u, tau = transit_time_s "
    "(the cavitator signals w lay the cavity at the transom one transit time later; no approximation). "
    "State-space form <block>_A.._D: the same block with each delayed signal through a Pade approximant of order "
    "pade_order (and, with gas = 'balance', the gas balance's states), outputs = the block's states; states that no "
    "input drives or no output sees are removed (<block>_removed_states: with cavity_axis_lift = current the delay "
    "states of the delayed cavitator lift, which nothing uses; the transfer function is unchanged). "
    "Vehicle: the law (16)/(17) is delta_z - delta_z* = gain_K @ y, y = longitudinal outputs; the loop broken at "
    "delta_z is L = -K G. Exact-delay transfer function: G(s) = (s I - A - exp(-s tau) E C)^-1 (B + exp(-s tau) E D). "
    "Modes *_roots: roots of the exact-delay characteristic equation that Pade poles stand for, Newton-refined "
    "[1/s]: open_loop_roots of det(s I - A - exp(-s tau) E C) = 0, closed_loop_roots of det(s I - (A + B K) - "
    "exp(-s tau) (E C + E D K)) = 0; *_poles: the eigenvalues of the Pade form. "
    "Vehicle, exact-delay loop L = -K G: every gain crossover |L| = 1 (loop_gain_crossovers_rad_s), its phase margin "
    "180 deg + arg L wrapped to (-180, 180] (loop_phase_margins_deg) and delay margin (PM mod 360 deg) / omega "
    "(loop_delay_margins_s); loop_delay_margin_s, the smallest, at loop_delay_margin_crossover_rad_s, is the largest "
    "extra loop delay (actuator, sensor, sampling) before a closed-loop root reaches the imaginary axis; written "
    "only when the closed loop is stable and has a gain crossover (loop_delay_margin_note says which). "
    "Signs, units and the FMU variable of every state, input, output and delayed signal: <block>_signal_conventions "
    "(JSON text in .npz and .mat, an object in .json). Rotary-angle limit of eq. (1): rotary_angle_limit_deg, "
    "rotary_angle_note. The code that wrote the file: supercav_version, source_commit, source_tree_dirty. "
    "Conventions: docs/linearisation.md sections 1 and 9 of the supercav repository.")


# ------------------------------------------------------------------------------------------------
# what the signals mean: units, positive directions, FMU variables (a control-engineer review of 2026-12-14 found
# the file silent on them: names and units only)
# ------------------------------------------------------------------------------------------------
#: Degrees per radian [deg/rad]: the FMU's angles are in degrees (supercav_fmu/interface.py), the file's in radians.
_DEG_PER_RAD = math.degrees(1.0)

#: The tests that check the signs and conversions written in ``<block>_signal_conventions`` against the model
#: (named in each entry's ``checked_by``).
_TESTS = "tests/unit/test_linear_export_conventions.py::"
_STATE_CHECK = (_TESTS + "test_export_conventions_map_the_states_onto_the_fmu_outputs (central differences of "
                "Simulation.outputs(), the FMU's outputs, at the rigid-body state of each perturbed state, "
                "validation.linear.TrimLinearisation.rigid_state; fmu_scale to 1e-6)")
_RATE_CHECK = (_TESTS + "test_export_conventions_map_the_states_onto_the_fmu_outputs (the file's exact-delay A: "
               "d/dt of the position state is this velocity, row = unit vector)")
_INPUT_CHECK = (_TESTS + "test_export_conventions_input_signs_match_the_simulation (a step of the FMU input in "
                "supercav_fmu.simulation.Simulation, the FMU's model, against the file's exact-delay B: same sign, "
                "10 ms response within 5 %; the words by supercav_fmu.frames.cavitator_axis of a positive angle)")
_RIG_CHECK = (_TESTS + "test_export_conventions_of_the_rig_match_its_simulation (central differences of the rig "
              "Simulation.outputs() at validation.linear.RigLinearisation.rigid_state; a delta_z step of the rig "
              "Simulation against the file's B: same sign)")
_SIGNAL_CHECK = (_TESTS + "test_export_conventions_of_the_delayed_signals_follow_the_geometry (the file's "
                 "exact-delay C: d cavitator height / d height = +1, d / d pitch = +x_cg, ...)")


def _entry(name, unit, meaning, positive, fmu_variable=None, fmu_unit=None, fmu_offset=None, fmu_scale=None,
           conversion="no FMU variable", checked_by="", note="") -> dict:
    """One signal's conventions: ``fmu_value = fmu_offset + fmu_scale * value`` (to first order about the trim) when
    it has an FMU variable; ``text`` says it all in one line."""
    text = f"{name} [{unit}]: {meaning}; positive {positive}; FMU: {conversion}"
    if note:
        text += f"; {note}"
    return {"name": name, "unit": unit, "meaning": meaning, "positive": positive, "fmu_variable": fmu_variable,
            "fmu_unit": fmu_unit, "fmu_offset": fmu_offset, "fmu_scale": fmu_scale, "conversion": conversion,
            "note": note, "checked_by": checked_by, "text": text}


def _input_range(name: str) -> str:
    """``[-20, 20] deg``: the FMU input's range (supercav_fmu.interface)."""
    return interface.range_text(interface.by_name()[name])


def core_conventions(trim, kind: str) -> dict:
    """The conventions of the core states, inputs and delayed signals at ``trim`` (name -> :func:`_entry` dict).

    Taken from the project's docs and code, not chosen here: docs/frames.md (earth y_E up, z_E to starboard, the
    yaw phi > 0 nose to port, the pitch psi > 0 nose up, delta_z > 0 cavitator nose up, delta_y > 0 nose to port),
    docs/linearisation.md section 1 (the blocks' states, deviations from the trim), supercav_fmu/interface.py and
    ``Simulation.outputs`` (the FMU: ``depth`` = -y_E positive down, angles in deg, ``pitch_rate`` and ``yaw_rate``
    the body rates omega_z and omega_y in deg/s), ``validation.linear.TrimLinearisation.rigid_state`` (how a state
    becomes the rigid body's: pitch rate about the yawed horizontal axis R_y(phi) z_E, which with the roll held at
    zero is the body rate omega_z; yaw rate dphi/dt about y_E, whose body component is omega_y = cos(psi) dphi/dt)
    and ``supercav_fmu.simulation.Simulation.controls`` (the FMU's inputs). Each entry's ``checked_by`` names the
    test that checks its sign and conversion against the model.

    Parameters
    ----------
    trim : validation.linear.TrimPoint or validation.linear.RigTrimPoint
        The trim: depth [m], pitch psi* [rad], delta_z* [rad] (the FMU's offsets).
    kind : str
        ``"vehicle"`` or ``"rig"`` (the towed rig of paper section 10, FMU ``rig_mode``: pitch about the pivot).

    Returns
    -------
    dict
        Name -> dict with ``unit``, ``meaning``, ``positive``, ``fmu_variable``, ``fmu_unit``, ``fmu_offset``,
        ``fmu_scale`` (FMU value = fmu_offset + fmu_scale * value, to first order; None without an FMU variable),
        ``conversion``, ``note``, ``checked_by``, ``text``.
    """
    depth, pitch_deg, delta_deg = float(trim.depth), math.degrees(trim.pitch), math.degrees(trim.delta_z)
    cos_pitch = math.cos(trim.pitch)
    limit = (f"FMU input range {_input_range('delta_z')}; the FMU's cavitator clips the applied |delta_z| at "
             f"{math.degrees(ROTARY_ANGLE_MAX):g} deg (eq. (1), rotary_angle_limit_deg)")
    if kind == "rig":
        return {
            "pitch": _entry("pitch", "rad", "pitch of the rig model about its pivot, psi - psi* (psi* = "
                            "pitch_trim_rad)", "nose up", "pitch", "deg", pitch_deg, _DEG_PER_RAD,
                            "pitch [deg] = degrees(pitch_trim_rad + pitch) (rig_mode = true)", _RIG_CHECK),
            "pitch_rate": _entry("pitch_rate", "rad/s", "pitch rate about the pivot, d psi / dt = the body rate "
                                 "omega_z (yaw and roll locked)", "nose up", "pitch_rate", "deg/s", 0.0,
                                 _DEG_PER_RAD, "pitch_rate [deg/s] = degrees(pitch_rate)", _RIG_CHECK),
            "delta_z": _entry("delta_z", "rad", "rotary angle of the cavitator in the vertical plane, deviation "
                              "from the rig trim's delta_z (delta_z_trim_rad: the adapter's fixed angle)",
                              "cavitator nose up (axis e_n = (cos delta_z, sin delta_z, 0) in body axes)",
                              "delta_z", "deg", delta_deg, _DEG_PER_RAD,
                              "input delta_z [deg] = degrees(delta_z_trim_rad + delta_z) (absolute: rig_mode, "
                              "autopilot = false); output delta_z_applied [deg] the same", _RIG_CHECK, limit),
            **_signal_conventions(),
        }
    if kind != "vehicle":
        raise ParameterError(f"linear_export.core_conventions: kind = {kind!r}; expected 'vehicle' or 'rig'")
    return {
        "height": _entry("height", "m", "height of the mass centre above its trim position (earth y_E - y_E*)", "up",
                         "depth", "m", depth, -1.0, "depth [m] = depth_m - height (depth positive down); height = "
                         "-(depth - depth_m)", _STATE_CHECK),
        "vertical_velocity": _entry("vertical_velocity", "m/s", "vertical velocity of the mass centre, earth v_y = "
                                    "d height / dt", "up", conversion="none (= -d depth / dt of the FMU's depth)",
                                    checked_by=_RATE_CHECK),
        "pitch": _entry("pitch", "rad", "pitch angle psi - psi* (psi* = pitch_trim_rad; yaw-pitch-roll angles of "
                        "docs/frames.md)", "nose up", "pitch", "deg", pitch_deg, _DEG_PER_RAD,
                        "pitch [deg] = degrees(pitch_trim_rad + pitch)", _STATE_CHECK),
        "pitch_rate": _entry("pitch_rate", "rad/s", "pitch rate about the yawed horizontal axis R_y(phi) z_E: with "
                             "the roll held at zero (roll_control) the body rate omega_z, = d psi / dt", "nose up",
                             "pitch_rate", "deg/s", 0.0, _DEG_PER_RAD,
                             "pitch_rate [deg/s] (the body rate omega_z) = degrees(pitch_rate)", _STATE_CHECK),
        "lateral_offset": _entry("lateral_offset", "m", "horizontal offset of the mass centre from the trim path "
                                 "(earth z_E)", "to starboard", "lateral_offset", "m", 0.0, 1.0,
                                 "lateral_offset [m] = lateral_offset", _STATE_CHECK),
        "lateral_velocity": _entry("lateral_velocity", "m/s", "lateral velocity of the mass centre, earth v_z = "
                                   "d lateral_offset / dt", "to starboard",
                                   conversion="none (= d lateral_offset / dt of the FMU's lateral_offset)",
                                   checked_by=_RATE_CHECK),
        "yaw": _entry("yaw", "rad", "yaw angle phi (trim 0)", "nose to port", "yaw", "deg", 0.0, _DEG_PER_RAD,
                      "yaw [deg] = degrees(yaw)", _STATE_CHECK),
        "yaw_rate": _entry("yaw_rate", "rad/s", "yaw rate d phi / dt about the earth's vertical y_E", "nose to port",
                           "yaw_rate", "deg/s", 0.0, _DEG_PER_RAD * cos_pitch,
                           "yaw_rate [deg/s] is the body rate omega_y = cos(psi) d phi / dt: yaw_rate [deg/s] = "
                           "degrees(yaw_rate) cos(pitch_trim_rad) to first order", _STATE_CHECK,
                           "the FMU's roll_rate (body omega_x) is sin(pitch_trim_rad) degrees(yaw_rate) with it"),
        "delta_z": _entry("delta_z", "rad", "rotary angle of the cavitator in the vertical plane, deviation from "
                          "the trim's delta_z* (delta_z_trim_rad)", "cavitator nose up (axis e_n = (cos delta_z, "
                          "sin delta_z, 0) in body axes, docs/frames.md)", "delta_z", "deg", delta_deg, _DEG_PER_RAD,
                          "input delta_z [deg] = degrees(delta_z_trim_rad + delta_z) with autopilot = false and "
                          "delta_z_from_balance = false (absolute); = degrees(delta_z) with delta_z_from_balance = "
                          "true; with the autopilot on the input is added to law (16)/(17)'s command; the output "
                          "delta_z_applied [deg] = degrees(delta_z_trim_rad + delta_z) in every mode", _INPUT_CHECK,
                          limit),
        "delta_y": _entry("delta_y", "rad", "rotary angle of the cavitator in the horizontal plane (trim 0)",
                          "cavitator nose to port (axis e_n = (cos delta_y, 0, -sin delta_y) in body axes, "
                          "docs/frames.md)", "delta_y", "deg", 0.0, _DEG_PER_RAD,
                          "input delta_y [deg] = degrees(delta_y) (absolute)", _INPUT_CHECK,
                          f"FMU input range {_input_range('delta_y')}; eq. (1) holds to |delta| <= "
                          f"{math.degrees(ROTARY_ANGLE_MAX):g} deg"),
        "fin_deflection": _entry("fin_deflection", "rad", "deflection of the vertical fins (trim 0)",
                                 "leading edges to port: the tail is pushed to port and the vehicle turns to "
                                 "starboard (yaw decreases)", "fin_deflection", "deg", 0.0, _DEG_PER_RAD,
                                 "input fin_deflection [deg] = degrees(fin_deflection)", _INPUT_CHECK,
                                 f"FMU input range {_input_range('fin_deflection')}"),
        **_signal_conventions(),
    }


def _signal_conventions() -> dict:
    """The delayed cavitator signals (validation.linear.SIGNALS, ``TrimLinearisation.signals``): deviations from the
    trim, none an FMU variable."""
    return {
        "cavitator_height": _entry("cavitator_height", "m", "height of the cavitator above its trim position (earth "
                                   "y_E)", "up", checked_by=_SIGNAL_CHECK),
        "cavitator_path_angle": _entry("cavitator_path_angle", "rad", "path angle of the cavitator's velocity "
                                       "atan2(v_y, hypot(v_x, v_z)), earth frame", "climbing",
                                       checked_by=_SIGNAL_CHECK),
        "cavitator_lift_vertical": _entry("cavitator_lift_vertical", "1", "vertical (earth y_E) component of the "
                                          "cavitator's lift vector c_y e_lift (eq. (1)), which bends the cavity axis "
                                          "by eq. (9)", "up", conversion="none (the FMU's cavitator_lift [N] is "
                                          "q S_n c_y along the inclination plane, not this component)",
                                          checked_by=_SIGNAL_CHECK),
        "cavitator_lateral_offset": _entry("cavitator_lateral_offset", "m", "horizontal offset of the cavitator "
                                           "from its trim position (earth z_E)", "to starboard",
                                           checked_by=_SIGNAL_CHECK),
        "cavitator_course_angle": _entry("cavitator_course_angle", "rad", "course path angle of the cavitator's "
                                         "velocity atan2(-v_z, v_x), earth frame", "to port (as the yaw)",
                                         checked_by=_SIGNAL_CHECK),
        "cavitator_lift_lateral": _entry("cavitator_lift_lateral", "1", "lateral (earth z_E) component of the "
                                         "cavitator's lift vector c_y e_lift", "to starboard",
                                         conversion="none (see cavitator_lift_vertical)", checked_by=_SIGNAL_CHECK),
    }


def _named_conventions(label: str, core: dict) -> dict:
    """The conventions of one state / input / output label of a block: a core name, ``<block>_core_<name>``, a Pade
    state ``delay_<signal>_x[k]``, a gas-balance state ``gas_balance_...`` or a depth-mode coordinate ``x[k]``.

    Raises
    ------
    ParameterError
        A label none of these (a new state must be described before it is exported).
    """
    import re

    if label in core:
        return core[label]
    match = re.fullmatch(r"[a-z]+_core_(\w+)", label)
    if match and match.group(1) in core:
        return {**core[match.group(1)], "name": label,
                "text": core[match.group(1)]["text"].replace(match.group(1), label, 1)}
    match = re.fullmatch(r"delay_(\w+)_x\[(\d+)\]", label)
    if match and match.group(1) in core:
        signal = core[match.group(1)]
        return _entry(label, signal["unit"], f"state {match.group(2)} of the Pade approximant of exp(-s tau) that "
                      f"delays {match.group(1)} (ct.pade(1, pade_order) realised by ct.tf2ss, A and B divided by "
                      f"tau: docs/linearisation.md section 1); an internal state, in the signal's unit",
                      "none of its own", note="not a physical quantity")
    gas = {"gas_balance_gas_content": ("m^3", "gas content M = W dm / m of the linearised gas balance "
                                              "(validation.linear.gas_balance_system)")}
    match = re.fullmatch(r"gas_balance_(pressure|height)_line_(\d+)", label)
    if label in gas:
        unit, meaning = gas[label]
        return _entry(label, unit, meaning, "more gas in the cavity", note="internal state of the gas balance")
    if match:
        carried = "the cavity-pressure perturbation dp_c [Pa]" if match.group(1) == "pressure" else \
            "the cavitator height dy [m]"
        return _entry(label, "see validation.memory_line", f"cell {match.group(2)} of the memory line (ages 0..T "
                      f"of the cavity's sections) carrying {carried} (validation.linear.gas_balance_system)",
                      "none of its own", note="internal state of the gas balance")
    match = re.fullmatch(r"x\[(\d+)\]", label)
    if match:
        return _entry(label, "mixed", f"coordinate {match.group(1)} of the depth-mode plant: the slow part of "
                      f"the full plant's state is Q x, Q an orthonormal basis of its slow invariant subspace "
                      f"(validation.linear.depth_mode_plant); the outputs C x are the longitudinal states",
                      "none of its own", note="not a physical quantity")
    raise ParameterError(f"linear_export.signal_conventions: no conventions for the label {label!r} (a core name of "
                         f"{sorted(core)}, <block>_core_<name>, delay_<signal>_x[k], gas_balance_..., x[k])")


def signal_conventions(block: dict, prefix: str, core: dict) -> dict:
    """``<prefix>_signal_conventions``: the conventions of every label of a block's entries, list by list.

    Parameters
    ----------
    block : dict
        The block's record entries (:func:`_block`): ``<prefix>_states``, ``_inputs``, ``_outputs`` and, with the
        exact-delay form, ``_delay_states``, ``_delay_inputs``, ``_delay_signals``.
    prefix : str
        The block's name (``longitudinal``, ``lateral``, ``depth_modes``, ``rig_<gas>``).
    core : dict
        :func:`core_conventions` of the trim.

    Returns
    -------
    dict
        ``"states"``, ``"inputs"``, ``"outputs"`` (and ``"delay_states"``, ``"delay_inputs"``, ``"delay_signals"``):
        lists of :func:`_entry` dicts in the order of the name lists.
    """
    lists = ("states", "inputs", "outputs", "delay_states", "delay_inputs", "delay_signals")
    return {name: [_named_conventions(label, core) for label in block[f"{prefix}_{name}"]]
            for name in lists if f"{prefix}_{name}" in block}


#: The record's entries that hold :func:`signal_conventions` (JSON text in .npz and .mat, an object in .json).
CONVENTIONS_SUFFIX = "_signal_conventions"


def rotary_angle_entries(trim) -> dict:
    """``rotary_angle_limit_deg`` (eq. (1)'s validity |delta| <= 20 deg, [P] section 2,
    ``supercav_fmu.cavitator.ROTARY_ANGLE_MAX``) and whether the trim's delta_z* lies beyond it
    (``trim_beyond_rotary_angle_limit``, "yes" / "no", and ``rotary_angle_note``): beyond it (80 and 90 deg) the
    balance and the matrices use eq. (1) continued ("extrapolate", docs/linearisation.md section 1), which the FMU's
    cavitator does not (it clips at the limit), so the FMU cannot hold that trim."""
    limit = math.degrees(ROTARY_ANGLE_MAX)
    delta = math.degrees(float(trim.delta_z))
    beyond = abs(delta) > limit + 1e-9
    if beyond:
        note = (f"delta_z* = {delta:.4g} deg is BEYOND eq. (1)'s validity |delta| <= {limit:g} deg ([P] section 2): "
                f"the balance and these matrices use eq. (1) continued beyond it (extrapolated, no physics claimed); "
                f"the FMU's cavitator clips the applied angle at +-{limit:g} deg and its delta_z input takes "
                f"{_input_range('delta_z')}, so the FMU cannot hold this trim")
    else:
        note = (f"delta_z* = {delta:.4g} deg is within eq. (1)'s validity |delta| <= {limit:g} deg ([P] section 2); "
                f"a deviation delta_z keeps it while |delta_z_trim_rad + delta_z| <= {limit:g} deg (the FMU's "
                f"cavitator clips beyond; its delta_z and delta_y inputs take {_input_range('delta_z')})")
    return {"rotary_angle_limit_deg": limit, "trim_beyond_rotary_angle_limit": "yes" if beyond else "no",
            "rotary_angle_note": note}


#: Seconds a git call may take before the provenance says "unknown" [s] (a CHOICE: git answers in ~10 ms).
GIT_TIMEOUT = 10.0


def provenance_entries(package_dir=None) -> dict:
    """Which code wrote the file: ``supercav_version`` (the package's version; constant between releases),
    ``source_commit`` (``git rev-parse HEAD``) and ``source_tree_dirty`` (``git status --porcelain
    --untracked-files=no`` not empty: tracked files changed; untracked files are not imported by tracked code) when
    the code runs from a git checkout of the project, and ``source_note`` saying which.

    ``"unknown"`` (never an error) without git, on a timeout (:data:`GIT_TIMEOUT`), or when the code does not run from
    a checkout: an installed package, or one inside another repository (git's top level must be the folder holding
    ``package_dir``, else the commit would be the other repository's).

    Parameters
    ----------
    package_dir : path, optional
        The folder of the ``validation`` package (default: this module's folder).

    Returns
    -------
    dict
        ``supercav_version``, ``source_commit``, ``source_tree_dirty`` ("true" / "false" / "unknown"), ``source_note``.
    """
    from supercav_fmu import __version__

    package_dir = Path(__file__).resolve().parent if package_dir is None else Path(package_dir).resolve()
    root = package_dir.parent

    def git(*arguments) -> str:
        return subprocess.run(["git", *arguments], cwd=root, capture_output=True, text=True, timeout=GIT_TIMEOUT,
                              check=True).stdout.strip()

    unknown = {"supercav_version": __version__, "source_commit": "unknown", "source_tree_dirty": "unknown"}
    try:
        top = Path(git("rev-parse", "--show-toplevel")).resolve()
        if top != root:
            return {**unknown, "source_note": f"not a git checkout of the code: {root} lies inside the repository "
                                              f"{top} (an installed package?); commit unknown"}
        commit = git("rev-parse", "HEAD")
        dirty = git("status", "--porcelain", "--untracked-files=no")
    except (OSError, subprocess.SubprocessError) as error:
        return {**unknown, "source_note": f"not from a git checkout, or git not available ({type(error).__name__}); "
                                          f"commit unknown"}
    return {"supercav_version": __version__, "source_commit": commit,
            "source_tree_dirty": "true" if dirty else "false",
            "source_note": f"git checkout {root}" + (" with uncommitted changes to tracked files" if dirty else "")}


def dead_states(a, b, c) -> list[int]:
    """Indices of the states of ``dx/dt = a x + b u, y = c x + d u`` that are structurally unobservable or
    uncontrollable: the largest set S with ``c[:, S] = 0`` and ``a[not S, S] = 0`` (nothing outside S, and no output,
    reads S), joined with the largest set with ``b[S, :] = 0`` and ``a[S, not S] = 0`` (no input, and nothing outside
    S, drives S). Exact zeros only: such states can be removed without changing the transfer function at all (the
    Kalman decomposition, e.g. [Kailath 1980, Linear Systems, section 2.4]; here by the sparsity pattern, not by a
    rank test with a tolerance).

    In the Pade forms of the model these are the delay states of a delayed signal that the block does not use: with
    ``cavity_axis_lift`` = current (the default) the cavity's axis bends with the current cavitator lift, so the lift
    signals delayed by one transit time, ``cavitator_lift_vertical`` / ``_lateral``, enter nowhere (their column of
    the exact-delay form's ``E`` is zero) and their Pade chains (``pade_order`` states each) are unobservable.
    """
    a, b, c = (np.asarray(m, dtype=float) for m in (a, b, c))
    n = a.shape[0]

    def largest(reads, others):  # the largest set S whose states are read by no row of `reads` and no state outside S
        inside = np.array([not np.any(reads[:, j]) for j in range(n)], dtype=bool)
        changed = True
        while changed:
            changed = False
            for j in np.flatnonzero(inside):
                if np.any(others[~inside, j]):
                    inside[j], changed = False, True
        return inside

    unobservable = largest(c != 0.0, a != 0.0)
    uncontrollable = largest((b != 0.0).T, (a != 0.0).T)
    return [int(j) for j in np.flatnonzero(unobservable | uncontrollable)]


def without_dead_states(system):
    """``system`` (``ct.StateSpace``) without its :func:`dead_states`, names kept, and the names removed."""
    import control as ct

    a, b, c, d = (np.asarray(m, dtype=float) for m in (system.A, system.B, system.C, system.D))
    dead = set(dead_states(a, b, c))
    keep = [j for j in range(a.shape[0]) if j not in dead]
    names = list(system.state_labels)
    reduced = ct.ss(a[np.ix_(keep, keep)], b[keep, :], c[:, keep], d, states=[names[j] for j in keep],
                    inputs=list(system.input_labels), outputs=list(system.output_labels), name=system.name)
    return reduced, [names[j] for j in sorted(dead)]


def _block(prefix: str, system, part: dict, state_units, core: dict, jacobians=None) -> dict:
    """The entries of one block: its state-space form ``system`` (outputs: the block's states, ``state_units``) without
    its dead states (:func:`without_dead_states`; their names in ``<prefix>_removed_states``), given ``jacobians`` its exact-delay form (:func:`validation.linear.core_blocks` of ``part``), and the
    conventions of every label (``<prefix>_signal_conventions``, :func:`signal_conventions` of ``core``)."""
    inputs = [INPUT_UNITS[k] for k in part["inputs"]]
    system, removed = without_dead_states(system)
    record = {
        f"{prefix}_A": np.asarray(system.A, dtype=float), f"{prefix}_B": np.asarray(system.B, dtype=float),
        f"{prefix}_C": np.asarray(system.C, dtype=float), f"{prefix}_D": np.asarray(system.D, dtype=float),
        f"{prefix}_states": list(system.state_labels), f"{prefix}_inputs": list(system.input_labels),
        f"{prefix}_outputs": list(system.output_labels), f"{prefix}_input_units": inputs,
        f"{prefix}_output_units": list(state_units),
        f"{prefix}_poles": np.sort_complex(np.linalg.eigvals(np.asarray(system.A, dtype=float))),
    }
    if removed:  # (absent when none: an empty name list does not survive every format as a list)
        record[f"{prefix}_removed_states"] = removed
    if jacobians is not None:
        a, b, e, c, d = core_blocks(jacobians, part)
        names = part.get("state_names", STATES)
        states = [names[k] for k in part["states"]]
        record.update({
            f"{prefix}_delay_A": a, f"{prefix}_delay_B": b, f"{prefix}_delay_E": e, f"{prefix}_delay_C": c,
            f"{prefix}_delay_D": d, f"{prefix}_delay_states": states,
            f"{prefix}_delay_state_units": list(state_units),
            f"{prefix}_delay_inputs": [INPUTS[k] for k in part["inputs"]], f"{prefix}_delay_input_units": inputs,
            f"{prefix}_delay_signals": [SIGNALS[k] for k in part["signals"]],
            f"{prefix}_delay_signal_units": [SIGNAL_UNITS[k] for k in part["signals"]],
        })
        if jacobians.B_cavity_frozen is not None:
            frozen = jacobians.B_cavity_frozen[np.ix_(list(part["states"]), list(part["inputs"]))]
            record[f"{prefix}_delay_B_cavity_frozen"] = np.asarray(frozen, dtype=float)
    record[f"{prefix}{CONVENTIONS_SUFFIX}"] = signal_conventions(record, prefix, core)
    return record


def linear_model_record(result, *, command: str = "", settings: dict | None = None,
                        closed_loop_stable: bool | None = None) -> dict:
    """The flat record of :func:`write_linear_model` for a vehicle trim or the rig's trims.

    Parameters
    ----------
    result : validation.linear.TrimAnalysis or dict of str to validation.linear.RigAnalysis
        A vehicle trim's analysis (:func:`validation.linear.analyse`), or the rig's analyses of one trim by cavity
        gas model (``{"frozen": ..., "equilibrium": ..., "balance": ...}``, :func:`validation.linear.rig_analyse`;
        any non-empty subset).
    command : str
        The command line that made it (written as ``command``).
    settings : dict, optional
        The vehicle parameters set (``--set``), written as JSON text (``settings_json``).
    closed_loop_stable : bool, optional
        Vehicle: the closed loop's verdict as printed (``supercav margins``); default
        ``result.closed_loop_stable``. The delay margin (:func:`_delay_margin_entries`) is written only for a stable
        closed loop.

    Returns
    -------
    dict
        Name -> float, str, list of str or ndarray (real or complex).
    """
    record = {"format": FORMAT, "description": _DESCRIPTION, **provenance_entries(),
              "command": command, "settings_json": json.dumps(settings or {}, sort_keys=True)}
    if isinstance(result, TrimAnalysis):
        trim = result.trim
        exact = result.gas != "balance"
        core = core_conventions(trim, "vehicle")
        record.update(_trim_entries("vehicle", trim, result.order, result.gas))
        record.update(_block("longitudinal", result.longitudinal, LONGITUDINAL, STATE_UNITS[:4], core,
                             result.jacobians if exact else None))
        record.update(_block("lateral", result.lateral, LATERAL, STATE_UNITS[4:], core, result.jacobians))
        record.update(_block("depth_modes", depth_mode_plant(result.longitudinal), LONGITUDINAL, STATE_UNITS[:4],
                             core))
        record.update({
            "mass_kg": float(trim.dynamics.vehicle.mass), "pitch_inertia_kg_m2": float(trim.dynamics.inertia[2, 2]),
            "moment_effectiveness_N_m_per_rad": float(result.moment_effectiveness),
            "force_effectiveness_N_per_rad": float(result.force_effectiveness),
            "law": f"({trim.stabilizer.law})", "gain_K": np.asarray(result.gain, dtype=float),
            "gain_signals": list(result.longitudinal.output_labels),
            "gain_units": ["rad/m", "rad s/m", "1", "s"],
            # of the exported longitudinal form (its dead states removed, as in _block)
            "closed_loop_A": np.asarray(closed_loop(without_dead_states(result.longitudinal)[0], result.gain).A,
                                        dtype=float),
            "open_loop_roots": np.asarray(result.open_loop_roots, dtype=complex),
            "closed_loop_roots": np.asarray(result.closed_loop_roots, dtype=complex),
        })
        if exact:
            stable = result.closed_loop_stable if closed_loop_stable is None else closed_loop_stable
            record.update(_delay_margin_entries(result, bool(stable)))
        return record
    if isinstance(result, dict) and result and all(isinstance(value, RigAnalysis) for value in result.values()):
        first = next(iter(result.values()))
        record.update(_trim_entries("rig", first.trim, first.order, ",".join(result)))  # gas: the models written
        core = core_conventions(first.trim, "rig")
        record["pivot_inertia_kg_m2"] = float(first.trim.pivot_inertia)
        # which ASSUMED rig (the printout names it; the file did not until a review of 2026-12-14): the file selected
        # when the record is made (tank_data.selected_file: the SUPERCAV_RIG_ASSUMPTIONS override included), which
        # supercav margins --rig analyses in the same process
        from .tank_data import file_sha256, selected_file, shown_path

        rig_file = selected_file("rig_assumptions").resolve()
        record["rig_assumptions_file"] = shown_path(rig_file)
        record["rig_assumptions_sha256"] = file_sha256(rig_file)
        for gas, analysis in result.items():
            prefix = f"rig_{gas}"
            record.update(_block(prefix, analysis.plant, RIG_PITCH, RIG_STATE_UNITS, core,
                                 analysis.jacobians if gas != "balance" else None))
            record[f"{prefix}_roots"] = np.asarray(analysis.roots, dtype=complex)
        return record
    raise ParameterError(f"linear_export.linear_model_record: result is {type(result).__name__}; expected a "
                         "validation.linear.TrimAnalysis or a non-empty dict of gas model -> RigAnalysis")


#: The record's arrays of the exact-delay loop's gain crossovers (:func:`_delay_margin_entries`), one value a
#: crossover: 1-d however a format flattens them (MATLAB squeezes one value to a scalar).
LOOP_CROSSOVER_ARRAYS = ("loop_gain_crossovers_rad_s", "loop_phase_margins_deg", "loop_delay_margins_s")


def _delay_margin_entries(result: TrimAnalysis, closed_loop_stable: bool) -> dict:
    """The exact-delay loop's gain crossovers [rad/s], phase margins [deg] and delay margins [s]
    (:func:`validation.linear.loop_delay_margins`), and its delay margin [s] with its crossover [rad/s] when the
    closed loop is stable and has a gain crossover (else absent: JSON has no nan or inf); a note says which."""
    margins = result.delay_margins
    entries = {"loop_gain_crossovers_rad_s": np.asarray(margins.gain_crossovers, dtype=float),
               "loop_phase_margins_deg": np.asarray(margins.phase_margins, dtype=float),
               "loop_delay_margins_s": np.asarray(margins.delay_margins, dtype=float)}
    if not closed_loop_stable:
        entries["loop_delay_margin_note"] = "closed loop unstable without extra delay: no delay margin"
    elif margins.binding_index is None:
        entries["loop_delay_margin_note"] = ("no gain crossover: no extra delay puts a closed-loop root on the "
                                             "imaginary axis (delay margin infinite)")
    else:
        entries.update({"loop_delay_margin_s": float(margins.delay_margin),
                        "loop_delay_margin_crossover_rad_s": float(margins.binding_crossover),
                        "loop_delay_margin_note": ("the smallest of loop_delay_margins_s: the extra loop delay up "
                                                   "to which the closed loop stays stable (the model has no actuator "
                                                   "or sensor dynamics)")})
    return entries


def _trim_entries(kind: str, trim, order: int, gas: str) -> dict:
    entries = {"kind": kind, "cone_angle_deg": math.degrees(trim.cone_angle), "speed_m_s": float(trim.speed),
               "depth_m": float(trim.depth), "delta_z_trim_rad": float(trim.delta_z),
               "pitch_trim_rad": float(trim.pitch), "sigma": float(trim.sigma),
               "transit_time_s": float(trim.transit_time), "pade_order": int(order), "gas": gas}
    if kind == "rig":
        entries["contact"] = trim.contact
    entries.update(rotary_angle_entries(trim))
    return entries


def export_suffix(path, where: str) -> str:
    """The format suffix of ``path`` (lower case, one of :data:`EXPORT_FORMATS`); ``where`` names the caller
    in the error.

    Raises
    ------
    ParameterError
        Another suffix (the message names the file, its suffix and the formats).
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in EXPORT_FORMATS:
        raise ParameterError(f"{where}: file {str(path)!r} has the suffix {path.suffix!r}; expected one of "
                             f"{', '.join(EXPORT_FORMATS)}")
    return suffix


def check_export_path(path, where: str) -> None:
    """Check before the analysis that ``path`` can be written as the export file, as ``--out`` is checked
    (``supercav_fmu.checks.output_folder_problem``): its folder may be missing (:func:`write_linear_model` makes it,
    as ``--out`` does, and ``supercav margins`` says so), but the path must not be a folder and no parent of it a
    file (until 2026-12-14 that failed after the seconds-long analysis with the system's "[Errno 17] File exists"
    or "[Errno 20] Not a directory").

    Raises
    ------
    ParameterError
        The message names the path and the parent that is a file (or the folder it is).
    """
    path = Path(path)
    if path.is_dir():
        raise ParameterError(f"{where} {path}: is a folder, not a file (give the file, e.g. {path / 'linear.npz'})")
    for parent in path.parents:
        if parent.exists():
            if not parent.is_dir():
                raise ParameterError(f"{where} {path}: {parent} is a file, not a folder (give a file in a folder)")
            break


def _to_json(value):
    if isinstance(value, np.ndarray):
        if np.iscomplexobj(value):
            return {"real": value.real.tolist(), "imag": value.imag.tolist()}
        return value.tolist()
    return value


def write_linear_model(record: dict, path) -> Path:
    """Write ``record`` (:func:`linear_model_record`) to ``path`` in the format of its suffix
    (:data:`EXPORT_FORMATS`); parent folders are made. Returns the path.

    Raises
    ------
    ParameterError
        The suffix is not one of :data:`EXPORT_FORMATS`.
    """
    path = Path(path)
    suffix = export_suffix(path, "linear_export.write_linear_model")
    path.parent.mkdir(parents=True, exist_ok=True)
    if suffix in (".npz", ".mat"):  # the conventions' nested lists and dicts as JSON text (MATLAB: jsondecode)
        record = {name: (json.dumps(value) if name.endswith(CONVENTIONS_SUFFIX) else value)
                  for name, value in record.items()}
    if suffix == ".npz":
        np.savez(path, **{name: np.asarray(value) for name, value in record.items()})
    elif suffix == ".mat":
        from scipy.io import savemat

        savemat(path, {name: (np.array(value, dtype=object) if isinstance(value, list) else value)
                       for name, value in record.items()}, long_field_names=True)
    else:
        path.write_text(json.dumps({name: _to_json(value) for name, value in record.items()}, indent=1) + "\n")
    return path


def read_linear_model(path) -> dict:
    """The record of a file written by :func:`write_linear_model`, in any of :data:`EXPORT_FORMATS`.

    Matrices come back with their shapes (rows and columns from the block's name lists), name lists as lists
    of str, scalars as float / int / str, modes as complex arrays.

    Raises
    ------
    ParameterError
        Unknown suffix, or a file that is not such a record (its ``format`` entry missing or another).
    """
    path = Path(path)
    suffix = export_suffix(path, "linear_export.read_linear_model")
    if suffix == ".npz":
        with np.load(path, allow_pickle=False) as data:
            raw = {name: data[name] for name in data.files}
        record = {name: (value.item() if value.ndim == 0 else
                         [str(v) for v in value] if value.dtype.kind == "U" else value) for name, value in raw.items()}
    elif suffix == ".mat":
        from scipy.io import loadmat

        raw = loadmat(path, squeeze_me=True, chars_as_strings=True)
        record = {}
        for name, value in raw.items():
            if name.startswith("__"):
                continue
            if isinstance(value, np.ndarray) and value.dtype == object:
                value = [str(v) for v in np.atleast_1d(value)]
            elif isinstance(value, np.ndarray) and value.ndim == 0:
                value = value.item()
            elif isinstance(value, np.ndarray) and value.dtype.kind == "U":
                value = str(value)
            record[name] = value
    else:
        raw = json.loads(path.read_text())
        record = {name: (np.asarray(value["real"]) + 1j * np.asarray(value["imag"])
                         if isinstance(value, dict) and set(value) == {"real", "imag"} else value)
                  for name, value in raw.items()}
    if record.get("format") != FORMAT:
        raise ParameterError(f"linear_export.read_linear_model: {str(path)!r} has format "
                             f"{record.get('format')!r}; expected {FORMAT!r} (a file of supercav margins --export)")
    return _restore(record)


def _restore(record: dict) -> dict:
    """Shapes of the matrices and single-name lists, which MATLAB and JSON flatten; the conventions (JSON text in
    .npz and .mat) as dicts."""
    for name, value in list(record.items()):
        if name.endswith(CONVENTIONS_SUFFIX) and isinstance(value, str):
            record[name] = json.loads(value)
    for name, value in list(record.items()):
        if name.endswith(("_states", "_inputs", "_outputs", "_signals", "_units")) and isinstance(value, str):
            record[name] = [value]  # a one-name list that MATLAB squeezed to a string
    for name, value in list(record.items()):
        if name.endswith("_roots") or name.endswith("_poles"):
            record[name] = np.atleast_1d(np.asarray(value, dtype=complex))
    blocks = {name[:-len("_states")] for name in record if name.endswith("_states")}
    for block in blocks:
        shapes = _DELAY_SHAPES if block.endswith("_delay") else _SHAPES
        for matrix, (rows, columns) in shapes.items():
            key = f"{block}_{matrix}"
            if key in record:
                record[key] = np.asarray(record[key], dtype=float).reshape(
                    len(record[f"{block}_{rows}"]), len(record[f"{block}_{columns}"]))
    for name in LOOP_CROSSOVER_ARRAYS:
        if name in record:
            record[name] = np.atleast_1d(np.asarray(record[name], dtype=float)).ravel()
    if "gain_K" in record:
        record["gain_K"] = np.asarray(record["gain_K"], dtype=float).reshape(1, len(record["gain_signals"]))
        n = len(record["longitudinal_states"])
        record["closed_loop_A"] = np.asarray(record["closed_loop_A"], dtype=float).reshape(n, n)
    return record


def exact_delay_response(record: dict, block: str, s) -> np.ndarray:
    """``G(s) = (s I - A - exp(-s tau) E C)^-1 (B + exp(-s tau) E D)`` of a block's exact-delay form (outputs: its
    states; inputs: its inputs) at the complex frequency ``s`` [1/s]; no Pade approximation.

    Raises
    ------
    ParameterError
        The record has no exact-delay form of ``block`` (the gas balance's blocks have none).
    """
    if f"{block}_delay_A" not in record:
        raise ParameterError(f"linear_export.exact_delay_response: no exact-delay form of block {block!r} in the "
                             "record (the gas balance's blocks have none)")
    s = complex(s)
    blocks = tuple(record[f"{block}_delay_{name}"] for name in "ABECD")
    return delay_plant_response(blocks, s, np.exp(-s * record["transit_time_s"]))


def state_space(record: dict, block: str):
    """Block ``block`` of a record (e.g. ``"longitudinal"``, ``"lateral"``, ``"rig_frozen"``) as a named
    ``ct.StateSpace`` (its state-space form, Pade delays included).

    Raises
    ------
    ParameterError
        The record has no such block (the message lists those it has).
    """
    import control as ct

    if f"{block}_A" not in record or block.endswith("_delay"):
        have = sorted(name[:-2] for name in record if name.endswith("_A") and not name.endswith("_delay_A")
                      and name != "closed_loop_A")
        raise ParameterError(f"linear_export.state_space: no block {block!r} in the record; it has "
                             f"{', '.join(have)}")
    return ct.ss(record[f"{block}_A"], record[f"{block}_B"], record[f"{block}_C"], record[f"{block}_D"],
                 states=record[f"{block}_states"], inputs=record[f"{block}_inputs"],
                 outputs=record[f"{block}_outputs"], name=block)
