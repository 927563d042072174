"""The linearised models of a trim point as a file, for the user's own control design.

``supercav margins ... --export FILE`` (:func:`write_linear_model`) writes what the printout is computed from:

* the **exact-delay form** of each block, ``dx/dt = A x + B u + E w(t - tau)``, ``w = C x + D u``
  (:func:`validation.linear.core_blocks`): the model's Jacobians at the trim, the cavitator signals ``w`` laying
  the cavity at the transom one transit time ``tau`` later (Logvinovich's principle, [P] section 3); no
  approximation of the delay. Not with the gas balance linearised (``--gas balance``), whose memory is not of
  this form (docs/linearisation.md section 8): then only the state-space form is written;
* the **state-space form** the margins are computed on (``ct.StateSpace``: the block with each delayed signal
  through a Pade approximant of the chosen order, ``ct.pade(1, n)`` realised by ``ct.tf2ss`` with A and B divided by
  tau, states ``delay_<signal>_x[k]``, and with ``--gas balance`` the gas balance's states), with its state, input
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
the model's conventions are those of docs/linearisation.md section 1 (height up, pitch psi - psi*, ...).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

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
    loop_delay_margins,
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
    "pade_order (and, with gas = 'balance', the gas balance's states), outputs = the block's states. "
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
    "Conventions: docs/linearisation.md sections 1 and 9 of the supercav repository.")


def _block(prefix: str, system, part: dict, state_units, jacobians=None) -> dict:
    """The entries of one block: its state-space form ``system`` (outputs: the block's states, ``state_units``) and,
    given ``jacobians``, its exact-delay form (:func:`validation.linear.core_blocks` of ``part``)."""
    inputs = [INPUT_UNITS[k] for k in part["inputs"]]
    record = {
        f"{prefix}_A": np.asarray(system.A, dtype=float), f"{prefix}_B": np.asarray(system.B, dtype=float),
        f"{prefix}_C": np.asarray(system.C, dtype=float), f"{prefix}_D": np.asarray(system.D, dtype=float),
        f"{prefix}_states": list(system.state_labels), f"{prefix}_inputs": list(system.input_labels),
        f"{prefix}_outputs": list(system.output_labels), f"{prefix}_input_units": inputs,
        f"{prefix}_output_units": list(state_units),
        f"{prefix}_poles": np.sort_complex(np.linalg.eigvals(np.asarray(system.A, dtype=float))),
    }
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
    from supercav_fmu import __version__

    record = {"format": FORMAT, "description": _DESCRIPTION, "supercav_version": __version__,
              "command": command, "settings_json": json.dumps(settings or {}, sort_keys=True)}
    if isinstance(result, TrimAnalysis):
        trim = result.trim
        exact = result.gas != "balance"
        record.update(_trim_entries("vehicle", trim, result.order, result.gas))
        record.update(_block("longitudinal", result.longitudinal, LONGITUDINAL, STATE_UNITS[:4],
                             result.jacobians if exact else None))
        record.update(_block("lateral", result.lateral, LATERAL, STATE_UNITS[4:], result.jacobians))
        record.update(_block("depth_modes", depth_mode_plant(result.longitudinal), LONGITUDINAL, STATE_UNITS[:4]))
        record.update({
            "mass_kg": float(trim.dynamics.vehicle.mass), "pitch_inertia_kg_m2": float(trim.dynamics.inertia[2, 2]),
            "moment_effectiveness_N_m_per_rad": float(result.moment_effectiveness),
            "force_effectiveness_N_per_rad": float(result.force_effectiveness),
            "law": f"({trim.stabilizer.law})", "gain_K": np.asarray(result.gain, dtype=float),
            "gain_signals": list(result.longitudinal.output_labels),
            "gain_units": ["rad/m", "rad s/m", "1", "s"],
            "closed_loop_A": np.asarray(closed_loop(result.longitudinal, result.gain).A, dtype=float),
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
            record.update(_block(prefix, analysis.plant, RIG_PITCH, RIG_STATE_UNITS,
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
    margins = loop_delay_margins(result)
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
    """Shapes of the matrices and single-name lists, which MATLAB and JSON flatten."""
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
