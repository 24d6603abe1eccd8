"""Running the HyperSpin FMU through fmpy, and the model-description facts every caller needs.

* ``prepared`` / ``model_description`` / ``model_variables``: the FMU is extracted once per file
  version and its model description read once.
* ``coerce_start_values``: start values are checked against the model description and converted
  to each variable's type. The model switches may be declared ``Integer`` or ``Enumeration`` (a
  ``declaredType`` whose ``SimpleType`` lists named items), and a switch accepts an integer or an
  item *name*, e.g. ``{"environment.atmosphere": "exponential"}``.
* ``simulate``: one co-simulation run through ``fmpy.simulate_fmu`` (uniform communication step).
* ``simulate_schedule``: one run over an arbitrary increasing list of communication points
  (variable communication steps), driving ``fmpy.fmi2.FMU2Slave`` directly.

Value references are never hard-coded anywhere in this package: they are looked up by name in
the model description.
"""

from __future__ import annotations

import atexit
import shutil
import tempfile
from ctypes import byref
from pathlib import Path
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple

import numpy as np

# ---------------------------------------------------------------------------
# the model switches
# ---------------------------------------------------------------------------

#: Named items of HyperSpin's model switches. An FMU that declares a switch as an
#: ``Enumeration`` carries these items in its model description, and they are used from there
#: (``tests/interface/test_fmu_compliance.py`` checks that they agree with this table). For an
#: FMU that still declares the switch ``Integer``, this table lets callers use the names anyway.
SWITCH_ITEMS: Dict[str, Dict[str, int]] = {
    "aero.model": {"vacuum": 0, "coefficients": 1, "embedded_newtonian": 2, "modified_newtonian": 3,
                   "table": 4},
    "aero.table_extrapolation": {"clamp": 1, "error": 2},
    "aero.evaluation": {"table": 1, "direct": 2},
    "aero.alphadot_reading": {"convective_lag": 1, "as_printed": 2},
    "aero.magnus.model": {"integrated": 1, "thesis_closed_form": 2},
    "aero.magnus.reference_temperature": {"edge_mach": 1, "free_stream_mach": 2},
    "environment.atmosphere": {"us1976": 1, "exponential": 2, "constant_sea_level": 3},
    "environment.earth": {"wgs84_j2": 1, "sphere_rotating": 2, "sphere_fixed": 3},
    "solver.method": {"dopri54": 1, "rk4": 2, "dop853": 3},
    "thermal.shock_density": {"perfect_gas_shock": 1, "equation_of_state": 2},
}

#: FMI base type used to get/set a variable of each declared type (an enumeration is read and
#: written with fmi2GetInteger / fmi2SetInteger).
BASE_TYPE = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer", "Boolean": "Boolean",
             "String": "String"}


def base_type(variable) -> str:
    """``"Real"``, ``"Integer"``, ``"Boolean"`` or ``"String"``: the fmi2Get/Set family of
    ``variable`` (an fmpy ``ScalarVariable``); ``Enumeration`` maps to ``"Integer"``."""
    try:
        return BASE_TYPE[variable.type]
    except KeyError:
        raise TypeError(f"{variable.name}: unsupported variable type {variable.type!r}") from None


def enumeration_items(variable) -> Optional[Dict[str, int]]:
    """name -> value of the items of ``variable``'s declared type, or None if it has none."""
    declared = getattr(variable, "declaredType", None)
    items = getattr(declared, "items", None) if declared is not None else None
    if not items:
        return None
    return {item.name: int(item.value) for item in items}


def item_value(variable, name: str) -> int:
    """The integer value of the item ``name`` of a switch (declared items first, then
    ``SWITCH_ITEMS`` for a switch that is still declared Integer)."""
    items = enumeration_items(variable)
    origin = f"the items of its declared type {getattr(variable.declaredType, 'name', '?')}"
    if items is None:
        items = SWITCH_ITEMS.get(variable.name)
        origin = "HyperSpin's switch items (hyperspin_validation.fmu.SWITCH_ITEMS)"
    if items is None:
        raise ValueError(f"{variable.name}: {name!r} is not an integer, and the variable has no "
                         f"named items")
    if name not in items:
        raise ValueError(f"{variable.name}: no item {name!r} among {origin}: "
                         + ", ".join(f"{k} = {v}" for k, v in items.items()))
    return items[name]


def _integer(variable, value) -> int:
    if isinstance(value, (bool, np.bool_)):
        return int(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        if not float(value).is_integer():
            raise ValueError(f"{variable.name}: {value!r} is not an integer")
        return int(value)
    if isinstance(value, str):
        text = value.strip()
        try:
            return int(text)
        except ValueError:
            pass
        try:
            number = float(text)
        except ValueError:
            return item_value(variable, text)
        if not number.is_integer():
            raise ValueError(f"{variable.name}: {value!r} is not an integer")
        return int(number)
    raise TypeError(f"{variable.name}: cannot use {value!r} ({type(value).__name__}) as an integer")


def coerce_value(variable, value) -> Any:
    """``value`` converted to the type of ``variable``: Real -> float, Integer/Enumeration ->
    int (an item name is looked up), Boolean -> bool ("true"/"false"/"1"/"0" accepted), String
    -> str."""
    kind = variable.type
    if kind == "Real":
        return float(value)
    if kind in ("Integer", "Enumeration"):
        return _integer(variable, value)
    if kind == "Boolean":
        if isinstance(value, str):
            if value.strip().lower() not in ("true", "false", "1", "0"):
                raise ValueError(f"{variable.name}: not a Boolean: {value!r}")
            return value.strip().lower() in ("true", "1")
        return bool(value)
    if kind == "String":
        if not isinstance(value, str):
            raise TypeError(f"{variable.name}: a String parameter takes text, not {type(value).__name__}")
        return value
    return value


def _variables_of(source) -> Dict[str, Any]:
    if isinstance(source, Mapping):
        return dict(source)
    if hasattr(source, "modelVariables"):
        return {v.name: v for v in source.modelVariables}
    return model_variables(source)


def coerce_start_values(source, start_values: Mapping[str, Any]) -> Dict[str, Any]:
    """Check that every start value names an existing variable and convert it to the variable's
    type (``coerce_value``). ``source`` is an FMU path, a model description, or a
    name -> ScalarVariable mapping.

    fmpy with ``validate=False`` silently drops unknown names; a misspelt parameter fails loudly
    here instead.
    """
    variables = _variables_of(source)
    out = {}
    for name, value in start_values.items():
        if name not in variables:
            raise KeyError(f"start value for unknown variable {name!r}")
        out[name] = coerce_value(variables[name], value)
    return out


# ---------------------------------------------------------------------------
# extraction and model description
# ---------------------------------------------------------------------------

_EXTRACTED: Dict[Tuple[str, float, int], Tuple[str, object]] = {}


def prepared(fmu) -> Tuple[str, object]:
    """(extracted directory, fmpy ModelDescription) of ``fmu``, extracted once per
    (path, mtime, size). ``fmu`` may be a .fmu file or an already extracted directory."""
    import fmpy

    path = Path(fmu).resolve()
    st = path.stat()
    key = (str(path), st.st_mtime, st.st_size)
    if key not in _EXTRACTED:
        if path.is_dir():
            unzipdir = str(path)
        else:
            # a fresh directory per FMU version: dlopen caches libraries by path
            tmp = tempfile.mkdtemp(prefix="hs_fmu_")
            atexit.register(shutil.rmtree, tmp, True)
            unzipdir = fmpy.extract(str(path), unzipdir=tmp)
        md = fmpy.read_model_description(unzipdir, validate=False)
        _EXTRACTED[key] = (unzipdir, md)
    return _EXTRACTED[key]


def model_description(fmu):
    """The fmpy ModelDescription of ``fmu`` (cached)."""
    return prepared(fmu)[1]


def model_variables(fmu) -> Dict[str, object]:
    """name -> fmpy ScalarVariable of the FMU."""
    return {v.name: v for v in model_description(fmu).modelVariables}


def real_output_names(md) -> List[str]:
    """Names of all Real outputs in model-description order."""
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


# ---------------------------------------------------------------------------
# runs
# ---------------------------------------------------------------------------

def simulate(fmu, start_values: Optional[Dict[str, object]] = None, output: Sequence[str] = (),
             stop_time: float = 1.0, output_interval: float = 0.01, **kwargs) -> np.ndarray:
    """Run the FMU in co-simulation; returns fmpy's structured result array (field 'time' first).

    The communication step equals ``output_interval``. If ``solver.relative_tolerance`` is among
    the start values, the same value is passed to fmi2SetupExperiment so the FMU sees one
    consistent tolerance whichever source it honours.
    """
    import fmpy

    start_values = coerce_start_values(fmu, dict(start_values or {}))
    variables = model_variables(fmu)
    for name in output:
        if name not in variables:
            raise KeyError(f"unknown output variable {name!r}")
    unzipdir, md = prepared(fmu)
    if "solver.relative_tolerance" in start_values and "relative_tolerance" not in kwargs:
        kwargs["relative_tolerance"] = start_values["solver.relative_tolerance"]
    return fmpy.simulate_fmu(
        unzipdir,
        validate=False,
        model_description=md,
        fmi_type="CoSimulation",
        start_values=start_values,
        output=list(output),
        stop_time=stop_time,
        output_interval=output_interval,
        **kwargs,
    )


def final_row(result: np.ndarray, t: float, atol: float = 1e-9) -> np.void:
    """The result row at time t (must exist, e.g. the last communication point)."""
    idx = np.flatnonzero(np.abs(result["time"] - t) <= atol * max(1.0, abs(t)))
    if idx.size == 0:
        raise AssertionError(f"no result row at t = {t} (last time {result['time'][-1]})")
    return result[idx[-1]]


class Trajectory(dict):
    """Result of ``simulate_schedule``: name -> numpy array (``"time"`` included), plus
    ``impact`` (the run ended at ground impact, fmi2Discard with fmi2Terminated) and
    ``end_time`` (the last time reached)."""

    impact: bool = False
    end_time: float = 0.0


#: The list that fmi2 log messages go to (``_collecting_callbacks``); None: fmpy's printer.
_LOG_TARGET: List[Optional[List[str]]] = [None]
_LOG_DISPATCH: List[Any] = []


def _log_dispatch():
    """The process's one collecting logger, created once and never freed. fmpy's logger proxy
    (which formats the variadic message) keeps ONE process-global pointer to the Python logger,
    shared with fmpy's own default callbacks: a logger object that could be garbage-collected
    would leave that pointer dangling and crash the next fmpy run that logs. This one sends the
    messages to ``_LOG_TARGET[0]`` while a collecting run is on, else to fmpy's printer."""
    if not _LOG_DISPATCH:
        from fmpy.fmi2 import fmi2CallbackLoggerTYPE, printLogMessage

        names = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]

        def logger(env, instance, status, category, message):
            log = _LOG_TARGET[0]
            if log is None:
                printLogMessage(env, instance, status, category, message)
                return
            label = names[status] if 0 <= status < len(names) else str(status)
            log.append(f"[{label}] {(category or b'').decode(errors='replace')}: "
                       f"{(message or b'').decode(errors='replace')}")

        _LOG_DISPATCH.append(fmi2CallbackLoggerTYPE(logger))
    return _LOG_DISPATCH[0]


def _collecting_callbacks(log: List[str]):
    """fmi2CallbackFunctions whose logger appends "[status] category: message" to ``log``
    until ``_LOG_TARGET[0]`` is reset (one collecting run at a time per process)."""
    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions)
    from fmpy.logging import addLoggerProxy

    cb = fmi2CallbackFunctions()
    cb.logger = _log_dispatch()
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(byref(cb))
    _LOG_TARGET[0] = log
    return cb


def simulate_schedule(fmu, start_values: Optional[Mapping[str, Any]], outputs: Sequence[str],
                      times: Iterable[float], tolerance: Optional[float] = None,
                      log: Optional[List[str]] = None) -> Trajectory:
    """Run the FMU over the communication points ``times`` (increasing, starting at the start
    time): one fmi2DoStep from each point to the next, so the steps may differ in length (the
    FMU declares canHandleVariableCommunicationStepSize). ``outputs`` may mix Real and Boolean
    variables; they are sampled at every point reached. A ground impact (fmi2Discard with
    fmi2Terminated) ends the run at the FMU's last successful time, which becomes the last
    sample. With ``log`` (a list), the FMU's log messages are appended to it instead of being
    printed.
    """
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave, fmi2Discard, fmi2LastSuccessfulTime, fmi2Terminated

    times = np.asarray(list(times), dtype=float)
    if times.size < 2 or np.any(np.diff(times) <= 0):
        raise ValueError("times must be increasing, with at least two points")
    unzipdir, md = prepared(fmu)
    variables = {v.name: v for v in md.modelVariables}
    values = coerce_start_values(variables, dict(start_values or {}))
    for name in outputs:
        if name not in variables:
            raise KeyError(f"unknown output variable {name!r}")
    reals = [n for n in outputs if base_type(variables[n]) == "Real"]
    bools = [n for n in outputs if base_type(variables[n]) == "Boolean"]
    others = set(outputs) - set(reals) - set(bools)
    if others:
        raise TypeError(f"simulate_schedule samples Real and Boolean outputs only, not {sorted(others)}")
    real_vrs = [variables[n].valueReference for n in reals]
    bool_vrs = [variables[n].valueReference for n in bools]
    if tolerance is None and "solver.relative_tolerance" in values:
        tolerance = values["solver.relative_tolerance"]

    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="hyperspin")
    samples_t: List[float] = []
    samples_r: List[List[float]] = []
    samples_b: List[List[bool]] = []
    impact = False

    def sample(t: float) -> None:
        samples_t.append(t)
        samples_r.append(list(slave.getReal(real_vrs)) if real_vrs else [])
        samples_b.append(list(slave.getBoolean(bool_vrs)) if bool_vrs else [])

    callbacks = _collecting_callbacks(log) if log is not None else None
    slave.instantiate(callbacks=callbacks)
    try:
        slave.setupExperiment(tolerance=tolerance, startTime=float(times[0]), stopTime=float(times[-1]))
        setters = {"Real": slave.setReal, "Integer": slave.setInteger, "Boolean": slave.setBoolean,
                   "String": slave.setString}
        for name, value in values.items():
            setters[base_type(variables[name])]([variables[name].valueReference], [value])
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        sample(float(times[0]))
        for t0, t1 in zip(times[:-1], times[1:]):
            try:
                slave.doStep(currentCommunicationPoint=float(t0), communicationStepSize=float(t1 - t0))
            except FMICallException as exc:
                if exc.status == fmi2Discard and slave.getBooleanStatus(fmi2Terminated):
                    impact = True
                    sample(float(slave.getRealStatus(fmi2LastSuccessfulTime)))
                    break
                raise
            sample(float(t1))
        slave.terminate()
    finally:
        slave.freeInstance()
        _LOG_TARGET[0] = None
    out = Trajectory()
    out["time"] = np.array(samples_t)
    r = np.array(samples_r, dtype=float).reshape(len(samples_t), len(reals))
    b = np.array(samples_b, dtype=bool).reshape(len(samples_t), len(bools))
    out.update({n: r[:, i] for i, n in enumerate(reals)})
    out.update({n: b[:, i] for i, n in enumerate(bools)})
    out.impact = impact
    out.end_time = float(samples_t[-1])
    return out

