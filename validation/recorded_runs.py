"""Recorded tank runs against the simulated rig (issue 5: a user adds a recorded series, the suite compares).

[P] prints no time series; a user who has one (time, pitch, cavity pressure, wall contact, ...) writes it as a
CSV in the schema of ``tank_data/README.md`` into ``tank_data/series/`` and lists it in the ``series`` of its
regime in ``tank_data/tank_test.toml``. The report's rig part then simulates the same run with the shipped
model, through the FMU, and compares:

* **Starting data** (:func:`run_start`): the header lines ``# start_pitch_deg:``, ``# towing_speed_m_s:`` and,
  optionally, ``# rotary_angle_deg:``, ``# cone_angle_deg:`` (``validation.tank_data.SERIES_RUN_KEYS``);
  without ``start_pitch_deg`` the first recorded ``pitch_deg``; without ``towing_speed_m_s`` the mean of the
  recorded column of that name; rotary angle and cone default to the assumed rig's
  (``tank_data/rig_assumptions.toml``). A series that lacks a speed or a start pitch, or whose values lie
  outside the ranges the rig run accepts, is not compared, and its check says why.
* **The run**: the rig from the record's first sample (the recorded times shifted to start at 0), the model at
  rest in pitch there (as every rig run), for the record's span up to :data:`MAX_DURATION` (rounded up to whole
  communication steps); a longer record is compared, classified and its frequency estimated over that window
  only. A comparison that fails for any other reason becomes a failing check with the error, never an
  exception of the rig part; so does a listed series the loader refused (missing, malformed, or
  ``# recorded: false``: ``RecordedRegime.refused``, the loader's message naming file, line and field as the
  check's note), and the console names the file.
* **Columns**: every recorded column the run frame has is compared (:data:`validation.rig.FRAME_COLUMNS`, with
  ``cavity_gauge_pressure_Pa`` = p_c minus the model's atmospheric pressure); the others, inputs the run holds
  (:data:`NOT_COMPARED`), are named with the reason in the check's note and on the console ("not compared: ...").
* **Checks** (:func:`checks`): ``tank/series/<name>/regime``: 1 when the simulated run is classified as the
  regime the series is listed under (the map's classifier and settled window, :mod:`validation.regimes`),
  else 0; its note gives the classifier's verdict on the recorded series itself (when it has ``pitch_deg``
  and ``wall_contact``) and ``compare_series``' RMS and largest error of every common column. For a series
  listed under the ricochet: ``tank/series/<name>/frequency`` [Hz], the simulated pitch frequency against
  the recorded one (the same estimator, the settled window of both), tolerance ``rig.FREQUENCY_TOLERANCE``.
  Both are predictions: nothing is fitted on a recorded series.
* **Table and figure**: ``recorded_series.csv`` (the comparison rows of every series) and ``rig_recorded_<name>``
  (recorded and simulated pitch and wall contact), drawn by :mod:`validation.figures_rig`.

Public API
----------
``MAX_DURATION``
    Longest simulated run [s].
``run_start(series, assumptions) -> (dict | None, str)``
    The run's starting data from a loaded series, or None and why not.
``from_first_sample(series)``, ``run_duration(recorded)``
    The record's times from its first sample; the simulated time of a comparison.
``RecordedComparison``, ``compare_recorded(path, regime, run, assumptions, tank)``
    One series against its simulated run.
``comparisons(tank, run, assumptions) -> list[RecordedComparison]``
    Every series the tank test lists.
``checks(comparison) -> list[Check]``, ``error_table(comparisons) -> DataFrame``
    The report's checks and table.
``for_report(out_dir, tank, run, assumptions, progress=None) -> list[Check]``
    The rig part's use: every listed series compared, ``recorded_series.csv`` and the figures written.
``not_compared(recorded, simulated) -> str``
    "not compared: <column> (why); ..." for the recorded columns the run frame lacks.
``run_listed(out_dir, run=None) -> list[Check]``
    The series comparison alone (``python -m validation rig --recorded-only``), through the FMU of ``out_dir``.

References
----------
[P] Semenenko, Moroz, Kochin, Naumova, "Dynamics of supercavitating vehicles with cone cavitators"
    (``shared/seed``), section 10 (the rig's three regimes, 4.6 Hz).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from supercav_fmu.checks import ParameterError

from . import regimes as rg
from . import rig
from .results import Check, compare
from .tank_data import (SERIES_RUN_KEYS, RigAssumptions, TankTest, compare_series, load_time_series,
                        shown_path)

#: Longest simulated run of a comparison [s] (CHOICE: a record longer than this is compared over its first
#: 5 s; the map's runs are 1 s, its diagnostics 2-3 s).
MAX_DURATION = 5.0
#: Why a schema column a recorded series may have is not compared with the rig run: the run holds it as an input.
#: Every other column of ``validation.tank_data.SERIES_COLUMNS`` is in the run frame (``rig.FRAME_COLUMNS``).
NOT_COMPARED = {
    "towing_speed_m_s": "the run is towed at one constant speed, an input: the header's, or this column's mean",
    "depth_m": "the run holds its pivot at the tank's immersion depth (tank_test.toml), an input",
    "air_supply_rate_m3_s": "the run blows the constant Q_in of tank_test.toml, an input",
}
#: Columns of :func:`error_table`.
TABLE_COLUMNS = ["series", "regime", "column", "unit", "n_points", "rms_error", "max_abs_error", "agreement_fraction"]


def from_first_sample(series: pd.DataFrame) -> pd.DataFrame:
    """``series`` with its times shifted to start at 0 (the simulated run starts at the record's first sample)."""
    return series.assign(time_s=series["time_s"] - float(series["time_s"].iloc[0]))


def run_duration(recorded: pd.DataFrame) -> float:
    """The simulated time of a comparison [s]: the record's span (``recorded`` from :func:`from_first_sample`),
    at most :data:`MAX_DURATION`, rounded up to whole communication steps of the rig (at least one)."""
    span = min(float(recorded["time_s"].iloc[-1]), MAX_DURATION)
    return rig.COMMUNICATION_STEP * max(1, math.ceil(span / rig.COMMUNICATION_STEP - 1e-9))   # covers the span


def run_start(series: pd.DataFrame, assumptions: RigAssumptions) -> tuple[dict | None, str]:
    """The starting data of the recorded run ``series`` (:func:`validation.tank_data.load_time_series`).

    Returns
    -------
    (dict or None, str)
        ``{"start_pitch_deg", "towing_speed", "rotary_angle_deg", "cone_angle_deg"}`` (deg, m/s) and "", or
        None and the reason in words (which header line or column is missing, or which value taken from a
        column lies outside the range the rig run accepts, ``validation.tank_data.SERIES_RUN_KEYS``).
    """
    header = series.attrs.get("run", {})
    values = {"rotary_angle_deg": (header.get("rotary_angle_deg", rig.assumed_rotary_angle_deg(assumptions)),
                                   "rig_assumptions.toml"),
              "cone_angle_deg": (header.get("cone_angle_deg", round(math.degrees(assumptions.cavitator_cone_angle), 9)),
                                 "rig_assumptions.toml")}
    if "towing_speed_m_s" in header:
        values["towing_speed_m_s"] = (header["towing_speed_m_s"], "its header")
    elif "towing_speed_m_s" in series:
        values["towing_speed_m_s"] = (float(series["towing_speed_m_s"].mean()), "the mean of its towing_speed_m_s")
    else:
        return None, "the series gives no towing speed (header line '# towing_speed_m_s:' or a column of that name)"
    if "start_pitch_deg" in header:
        values["start_pitch_deg"] = (header["start_pitch_deg"], "its header")
    elif "pitch_deg" in series:
        values["start_pitch_deg"] = (float(series["pitch_deg"].iloc[0]), "its first pitch_deg")
    else:
        return None, "the series gives no starting pitch (header line '# start_pitch_deg:' or a pitch_deg column)"
    for key, (value, origin) in values.items():
        unit, low, high = SERIES_RUN_KEYS[key]
        if not low <= value <= high:
            return None, (f"{key} = {value:g} {unit} (from {origin}) is outside the range the rig run accepts, "
                          f"[{low:g}, {high:g}] {unit}")
    return {"start_pitch_deg": values["start_pitch_deg"][0], "towing_speed": values["towing_speed_m_s"][0],
            "rotary_angle_deg": values["rotary_angle_deg"][0], "cone_angle_deg": values["cone_angle_deg"][0]}, ""


@dataclass
class RecordedComparison:
    """One recorded series against the simulated rig run from its starting data.

    Attributes
    ----------
    name : str
        The CSV's stem (the check ids' ``<name>``).
    path : str
        The CSV, as ``tank_data/...`` when inside the tank data folder.
    regime : str
        The regime it is listed under.
    source : str
        Its ``# source:`` line.
    recorded : pandas.DataFrame
        The series, times shifted to start at 0, over the simulated window (at most :data:`MAX_DURATION`).
    start : dict or None
        :func:`run_start`'s starting data; None when not compared.
    reason : str
        Why it was not compared ("" when it was).
    simulated : pandas.DataFrame or None
        The rig run (:data:`validation.rig.FRAME_COLUMNS`).
    simulated_regime, recorded_regime : str
        The classifier's verdicts on the simulated run and on the series over the same window ("" when it lacks
        ``pitch_deg`` or ``wall_contact``, or is shorter than the settled window).
    simulated_reason, recorded_reason : str
        The classifier's reason for its verdict, or why there is none.
    errors : pandas.DataFrame
        :func:`validation.tank_data.compare_series` (simulated minus recorded).
    frequency_simulated, frequency_recorded : float
        Spectral pitch frequency over the settled window [Hz] (NaN when not estimated).
    frequency_reason : str
        Why a frequency is NaN ("" when both were estimated).
    not_compared : str
        :func:`not_compared` of the series and the run ("" when every recorded column was compared, or not run).
    loaded : bool
        False when the series has no data here (refused by the loader, or the comparison raised): no figure.
    """

    name: str
    path: str
    regime: str
    source: str
    recorded: pd.DataFrame
    start: dict | None = None
    reason: str = ""
    simulated: pd.DataFrame | None = None
    simulated_regime: str = ""
    recorded_regime: str = ""
    simulated_reason: str = ""
    recorded_reason: str = ""
    errors: pd.DataFrame = field(default_factory=pd.DataFrame)
    frequency_simulated: float = math.nan
    frequency_recorded: float = math.nan
    frequency_reason: str = ""
    not_compared: str = ""
    loaded: bool = True


def not_compared(recorded: pd.DataFrame, simulated: pd.DataFrame) -> str:
    """"not compared: <column> (why); ..." for the columns of ``recorded`` besides ``time_s`` that ``simulated`` (a
    run frame) lacks, with :data:`NOT_COMPARED`'s reason; "" when there are none."""
    missing = [column for column in recorded.columns if column != "time_s" and column not in simulated.columns]
    if not missing:
        return ""
    return "not compared: " + "; ".join(f"{column} ({NOT_COMPARED.get(column, 'the rig run does not compute it')})"
                                        for column in missing)


def classify_recorded(frame: pd.DataFrame) -> tuple[str, str]:
    """The map's classifier (:mod:`validation.regimes`, settled window from ``rig.SETTLE_TIME``) on a run or a
    recorded series: (regime, reason); ("", why not) when it lacks ``pitch_deg`` / ``wall_contact`` or is too
    short for the window."""
    missing = sorted({"pitch_deg", "wall_contact"} - set(frame.columns))
    if missing:
        return "", f"no {' / '.join(missing)} column for the classifier"
    too_short = rg.ends_before_window(frame, rig.SETTLE_TIME)
    if too_short:
        return "", too_short
    try:
        diagnostics = rg.classify_run(frame, settle_time=rig.SETTLE_TIME)
    except ParameterError as error:
        return "", f"not classified: {error}"
    return diagnostics.regime, diagnostics.reason


def _frequency(frame: pd.DataFrame) -> tuple[float, str]:
    """Spectral pitch frequency over the settled window [Hz] and, when NaN, why."""
    if "pitch_deg" not in frame:
        return math.nan, "no pitch_deg column"
    settled = frame[frame["time_s"] >= rig.SETTLE_TIME]
    try:
        estimate = rg.oscillation_frequency(settled["time_s"].to_numpy(), settled["pitch_deg"].to_numpy())
    except ParameterError as error:
        return math.nan, f"not estimated: {error}"
    if math.isnan(estimate.spectral):
        return math.nan, (f"not estimated: no spectral peak inside the search band (from 1.5 cycles per "
                          f"{estimate.duration:.2f} s window): the pitch's dominant content lies outside it")
    return float(estimate.spectral), ""


def compare_recorded(path, regime: str, run, assumptions: RigAssumptions, tank: TankTest) -> RecordedComparison:
    """Simulate the recorded run ``path`` (listed under ``regime``) with ``run`` (:func:`validation.rig.run_in_process`
    or ``FmuRig(...).run``) and compare. A run the model stops is compared over what ran; its regime is then
    "undetermined" (as in the map)."""
    path = Path(path)
    series = load_time_series(path)
    whole = from_first_sample(series)
    duration = run_duration(whole)
    recorded = whole[whole["time_s"] <= duration + 1e-9]   # the window the simulation covers (MAX_DURATION)
    result = RecordedComparison(path.stem, shown_path(path), regime, series.attrs["source"], recorded)
    result.recorded_regime, result.recorded_reason = classify_recorded(recorded)
    result.frequency_recorded, recorded_reason = _frequency(recorded)
    result.frequency_reason = f"recorded: {recorded_reason}" if recorded_reason else ""
    start, reason = run_start(series, assumptions)
    if start is None:
        result.reason = reason
        return result
    try:
        parameters = rig.rig_parameters(assumptions, tank, start_pitch_deg=start["start_pitch_deg"],
                                        towing_speed=start["towing_speed"])
        inputs = rig.rig_inputs(assumptions, tank, cone_angle_deg=start["cone_angle_deg"],
                                rotary_angle_deg=start["rotary_angle_deg"])
        simulated = run(parameters, inputs, duration, rig.COMMUNICATION_STEP)
    except ParameterError as error:   # a value the rig refuses: not compared, said in the check
        result.reason = f"the rig run was refused: {error}"
        return result
    result.start, result.simulated = start, simulated
    stop = simulated.attrs.get("stop_reason", "")
    if stop:
        result.simulated_regime, result.simulated_reason = rg.UNDETERMINED, f"stopped by the model: {stop}"
    else:
        result.simulated_regime, result.simulated_reason = classify_recorded(simulated)
    if stop:  # a truncated run is not classified, so its frequency is not estimated either (an audit of 2026-12-13:
        # a run stopped at 0.75 s gave 4.40 Hz against a 4.6 Hz record, a pass, its note silent on the stop)
        result.frequency_simulated, simulated_reason = math.nan, f"the run stopped early ({stop})"
    else:
        result.frequency_simulated, simulated_reason = _frequency(simulated)
        if not simulated_reason and result.simulated_regime and result.simulated_regime != rg.RICOCHET:
            # the map estimates a frequency for ricochets only; here the record is one, the run is not: say so
            simulated_reason = (f"the run is classified {result.simulated_regime}, not a ricochet: the frequency is "
                                f"that of its pitch swing")
    if simulated_reason:
        result.frequency_reason = "; ".join(filter(None, [result.frequency_reason, f"simulated: {simulated_reason}"]))
    result.not_compared = not_compared(recorded, simulated)
    try:
        result.errors = compare_series(recorded, simulated)
    except ValueError as error:   # no common column, no overlap (e.g. a run stopped at once): said in the note
        result.reason = f"compared by regime only: {error}"
    return result


def _not_loaded(path, regime: str, reason: str) -> RecordedComparison:
    """The comparison of a series that could not be compared at all (refused by the loader, or the comparison
    raised): no data, ``reason`` in its check."""
    return RecordedComparison(Path(path).stem, shown_path(Path(path)), regime, "", pd.DataFrame({"time_s": [0.0]}),
                              reason=reason, loaded=False)


def comparisons(tank: TankTest, run, assumptions: RigAssumptions, progress=None) -> list[RecordedComparison]:
    """:func:`compare_recorded` of every series listed in ``tank`` (in the order of its regimes, each regime's
    refused series after its loaded ones); ``progress(text)`` after each. A comparison that raises is kept as not
    compared, with the error as its reason (its check says so), so that one series cannot cost the rig part its
    other checks; a series the loader refused likewise, with the loader's message."""
    found = []
    for regime in tank.regimes:
        for path in regime.series:
            try:
                found.append(compare_recorded(path, regime.name, run, assumptions, tank))
            except Exception as error:  # noqa: BLE001 - one series must not cost the rig part its checks
                found.append(_not_loaded(path, regime.name,
                                         f"the comparison failed: {type(error).__name__}: {error}"))
            if progress is not None:
                item = found[-1]
                progress(f"recorded series {item.path} ({regime.name}): simulated {item.simulated_regime or '-'}"
                         + "".join(f"; {text}" for text in (item.reason, item.not_compared) if text))
        for refused in regime.refused:
            found.append(_not_loaded(refused.path, regime.name, f"refused by the loader: {refused.error}"))
            if progress is not None:
                progress(f"recorded series {found[-1].path} ({regime.name}) REFUSED, not compared: {refused.error}")
    return found


def _errors_text(errors: pd.DataFrame) -> str:
    parts = []
    for row in errors.itertuples():
        if row.column == "wall_contact":
            parts.append(f"wall_contact agrees in {row.agreement_fraction:.0%} of {row.n_points} samples")
        else:
            parts.append(f"{row.column} RMS {row.rms_error:.4g} {row.unit}, max {row.max_abs_error:.4g} {row.unit}")
    return "; ".join(parts)


def checks(comparison: RecordedComparison) -> list[Check]:
    """The report's checks of one comparison (module docstring)."""
    base = f"tank/series/{comparison.name}"
    source = (f"recorded series {comparison.path}" + (f" ({comparison.source})" if comparison.source else "")
              + f", listed under {comparison.regime} in tank_data/tank_test.toml; [P] section 10")
    recorded_text = (f"the recorded series itself is classified {comparison.recorded_regime}"
                     if comparison.recorded_regime else f"the recorded series is not classified "
                                                        f"({comparison.recorded_reason})"
                     if comparison.recorded_reason else "")
    if comparison.start is None:
        found = [compare(f"{base}/regime", math.nan, 1.0, "1", 0.0, source,
                         note=f"[not compared] {'; '.join(filter(None, [comparison.reason, recorded_text]))}.")]
    else:
        start = comparison.start
        run_text = (f"simulated through the shipped model from psi0 {start['start_pitch_deg']:+.4g} deg, "
                    f"V {start['towing_speed']:g} m/s, delta_z {start['rotary_angle_deg']:+g} deg, "
                    f"beta_n {start['cone_angle_deg']:g} deg over "
                    f"{float(comparison.simulated['time_s'].iloc[-1]) if len(comparison.simulated) else 0.0:.2f} s")
        # a stop by the model is the verdict's reason (compare_recorded), said there once
        errors = _errors_text(comparison.errors) if len(comparison.errors) else comparison.reason
        if comparison.not_compared:
            errors += f"; {comparison.not_compared}"
        value = 1.0 if comparison.simulated_regime == comparison.regime else 0.0
        verdict = comparison.simulated_regime or "not classified"
        found = [compare(f"{base}/regime", value, 1.0, "1", 0.0, source,
                         note=f"[predicted] 1 = the simulated run is classified {comparison.regime}: {run_text}, "
                              f"{verdict} ({comparison.simulated_reason}); {recorded_text}; "
                              f"errors (simulated - recorded): {errors}. Nothing fitted on the series.")]
    if comparison.regime == rg.RICOCHET:
        found.append(compare(f"{base}/frequency", comparison.frequency_simulated, comparison.frequency_recorded,
                             "Hz", rig.FREQUENCY_TOLERANCE, source, "relative",
                             note=f"[{'predicted' if comparison.start is not None else 'not compared'}] spectral "
                                  f"pitch frequency over t >= {rig.SETTLE_TIME:g} s of the "
                                  f"simulated run against the recorded series' (the same estimator); tolerance "
                                  f"{rig.FREQUENCY_TOLERANCE:.0%} as tank/ricochet_frequency"
                                  + (f"; {comparison.frequency_reason}" if comparison.frequency_reason else "")
                                  + ("" if comparison.start is not None else f"; not simulated: {comparison.reason}")))
    return found


def error_table(found: list[RecordedComparison]) -> pd.DataFrame:
    """The comparison rows of every series (columns :data:`TABLE_COLUMNS`)."""
    parts = [item.errors.assign(series=item.path, regime=item.regime) for item in found if len(item.errors)]
    if not parts:
        return pd.DataFrame(columns=TABLE_COLUMNS)
    return pd.concat(parts, ignore_index=True)[TABLE_COLUMNS]


def for_report(out_dir, tank: TankTest, run, assumptions: RigAssumptions, progress=None) -> list[Check]:
    """The rig part's use (:func:`validation.rig.run`): every series ``tank`` lists compared with its run by ``run``
    (the part's FMU), ``out_dir/recorded_series.csv`` and the figures ``rig_recorded_<name>`` (of the series with
    data) written when there is one; returns the checks (none while tank_data lists no series, as now: [P] prints
    none)."""
    found = comparisons(tank, run, assumptions, progress)
    if not found:
        return []
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    error_table(found).to_csv(out_dir / "recorded_series.csv", index=False)
    from . import figures_rig

    figures_rig.write_recorded_figures(out_dir, [item for item in found if item.loaded])
    return [check for comparison in found for check in checks(comparison)]


def run_listed(out_dir, run=None) -> list[Check]:
    """The rig part's comparison of the recorded series alone (``python -m validation rig --recorded-only``): every
    series ``tank_data/tank_test.toml`` lists (refused ones included) as :func:`for_report` makes it, with its
    progress on the console, through the FMU of ``out_dir`` (built or reused, :func:`validation.fmu_step.ensure_fmu`)
    or with ``run``; no FMU and no checks when none is listed. Raises what the loaders raise for the tank data
    itself."""
    from .tank_data import load_rig_assumptions, load_tank_test

    tank, assumptions = load_tank_test(), load_rig_assumptions()

    def progress(text):
        print(f"[rig] {text}", flush=True)

    if not any(regime.series or regime.refused for regime in tank.regimes):
        progress(f"{shown_path(tank.path)} lists no recorded series: nothing to compare")
        return []
    if run is not None:
        return for_report(out_dir, tank, run, assumptions, progress)
    from .fmu_step import ensure_fmu

    with rig.FmuRig(ensure_fmu(out_dir)) as fmu_rig:
        return for_report(out_dir, tank, fmu_rig.run, assumptions, progress)
