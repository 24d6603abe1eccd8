"""``Slave3``: the FMI 3.0 counterpart of ``slave.Slave`` (raw status codes, a captured log) for the
FMI 3.0 FMU, with the same methods, so that a test written against ``Slave`` runs against both FMUs
(``validation/tests/interface/test_misuse.py``).

The binary ``binaries/x86_64-linux/<id>.so`` of the extracted FMU is loaded with ctypes and called
with the FMI 3.0 C prototypes (``Slave3.raw``). Where the two versions differ:

* FMI 3.0 has no ``fmi2SetupExperiment``: ``setup_experiment`` keeps its arguments, which
  ``enter_initialization_mode`` passes to ``fmi3EnterInitializationMode`` (as FMI 3.0 defines them),
  and returns fmi3OK without a call.
* Integer variables go through ``fmi3Get/SetInt32``, Enumerations through ``fmi3Get/SetInt64``
  (FMI 3.0 §2.4.7.5), Booleans as ``fmi3Boolean`` (C ``bool``).
* ``fmi3DoStep`` returns ``terminateSimulation`` and ``lastSuccessfulTime``; ``get_boolean_status``
  and ``get_real_status`` answer ``fmi2Terminated`` / ``fmi2LastSuccessfulTime`` from the last step
  (FMI 3.0 has no status queries). The instance is created with ``earlyReturnAllowed = false``, so a
  step that reaches the ground returns fmi3Discard, as in FMI 2.0.
* The logger (``fmi3LogMessageCallback``) has a fixed signature without a format; records keep
  ``fmt = ""``.
"""

from __future__ import annotations

import ctypes
import itertools
import os
import pathlib
import threading
from ctypes import (
    CFUNCTYPE,
    POINTER,
    byref,
    c_bool,
    c_char_p,
    c_double,
    c_int,
    c_int32,
    c_int64,
    c_size_t,
    c_uint,
    c_void_p,
)
from typing import Iterable, Sequence

from .slave import OK, LogRecord, Slave, fmi2LastSuccessfulTime, fmi2Terminated

# logMessage(instanceEnvironment, status, category, message)
_LOGGER3_TYPE = CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)

_sinks3: dict[int, tuple[str, list[LogRecord]]] = {}
_env3_ids = itertools.count(1)
_sinks3_lock = threading.Lock()


def _decode(b: bytes | None) -> str:
    return "" if b is None else b.decode("utf-8", errors="replace")


def _dispatch3(env, status, category, message):
    entry = _sinks3.get(env or 0)
    rec = LogRecord("" if entry is None else entry[0], int(status), _decode(category), _decode(message), "")
    if entry is None:
        print(f"(unrouted FMU log) {rec}")
    else:
        entry[1].append(rec)


_LOGGER3 = _LOGGER3_TYPE(_dispatch3)

_U = POINTER(c_uint)
_RAW3 = {
    "fmi3InstantiateCoSimulation": (
        c_void_p,
        [c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_bool, c_bool, _U, c_size_t, c_void_p, _LOGGER3_TYPE,
         c_void_p],
    ),
    "fmi3FreeInstance": (None, [c_void_p]),
    "fmi3SetDebugLogging": (c_int, [c_void_p, c_bool, c_size_t, POINTER(c_char_p)]),
    "fmi3EnterInitializationMode": (c_int, [c_void_p, c_bool, c_double, c_double, c_bool, c_double]),
    "fmi3ExitInitializationMode": (c_int, [c_void_p]),
    "fmi3Terminate": (c_int, [c_void_p]),
    "fmi3Reset": (c_int, [c_void_p]),
    "fmi3DoStep": (
        c_int,
        [c_void_p, c_double, c_double, c_bool, POINTER(c_bool), POINTER(c_bool), POINTER(c_bool), POINTER(c_double)],
    ),
    "fmi3GetFloat64": (c_int, [c_void_p, _U, c_size_t, POINTER(c_double), c_size_t]),
    "fmi3SetFloat64": (c_int, [c_void_p, _U, c_size_t, POINTER(c_double), c_size_t]),
    "fmi3GetInt32": (c_int, [c_void_p, _U, c_size_t, POINTER(c_int32), c_size_t]),
    "fmi3SetInt32": (c_int, [c_void_p, _U, c_size_t, POINTER(c_int32), c_size_t]),
    "fmi3GetInt64": (c_int, [c_void_p, _U, c_size_t, POINTER(c_int64), c_size_t]),
    "fmi3SetInt64": (c_int, [c_void_p, _U, c_size_t, POINTER(c_int64), c_size_t]),
    "fmi3GetBoolean": (c_int, [c_void_p, _U, c_size_t, POINTER(c_bool), c_size_t]),
    "fmi3SetBoolean": (c_int, [c_void_p, _U, c_size_t, POINTER(c_bool), c_size_t]),
    "fmi3GetString": (c_int, [c_void_p, _U, c_size_t, POINTER(c_char_p), c_size_t]),
    "fmi3SetString": (c_int, [c_void_p, _U, c_size_t, POINTER(c_char_p), c_size_t]),
    "fmi3GetFMUState": (c_int, [c_void_p, POINTER(c_void_p)]),
    "fmi3SetFMUState": (c_int, [c_void_p, c_void_p]),
    "fmi3FreeFMUState": (c_int, [c_void_p, POINTER(c_void_p)]),
    "fmi3SerializedFMUStateSize": (c_int, [c_void_p, c_void_p, POINTER(c_size_t)]),
    "fmi3SerializeFMUState": (c_int, [c_void_p, c_void_p, c_char_p, c_size_t]),
    "fmi3DeserializeFMUState": (c_int, [c_void_p, c_char_p, c_size_t, POINTER(c_void_p)]),
}

# The get/set family of an FMI 3.0 variable type, as ``Slave.type_of`` names them for FMI 2.0.
_FAMILY = {"Float64": "Real", "Int32": "Integer", "Enumeration": "Integer", "Boolean": "Boolean", "String": "String"}


class Slave3(Slave):
    """One instance of the FMI 3.0 FMU (see the module documentation); the keyword arguments of
    ``Slave`` (``guid`` is the instantiationToken; ``fmu_type`` is not an FMI 3.0 argument and
    must be left at its default)."""

    fmi_version = "3.0"
    _STATE_FUNCS = {
        "get": "fmi3GetFMUState",
        "set": "fmi3SetFMUState",
        "free": "fmi3FreeFMUState",
        "size": "fmi3SerializedFMUStateSize",
        "serialize": "fmi3SerializeFMUState",
        "deserialize": "fmi3DeserializeFMUState",
    }

    def __init__(self, extracted_fmu, model_description, *, instance_name: str = "hyperspin",
                 logging_on: bool = True, guid: str | None = None, fmu_type=None,
                 resource_location: str | None = None, visible: bool = False, instantiate: bool = True):
        if fmu_type is not None:
            raise TypeError("fmu_type is an FMI 2.0 argument")
        self.unzipdir = str(extracted_fmu)
        self.md = model_description
        self.instance_name = instance_name
        self.vars = {v.name: v for v in model_description.modelVariables}
        self.log: list[LogRecord] = []
        self.component = None
        self._env_id = next(_env3_ids)
        with _sinks3_lock:
            _sinks3[self._env_id] = (instance_name, self.log)
        ident = model_description.coSimulation.modelIdentifier
        self.dll = ctypes.CDLL(str(pathlib.Path(self.unzipdir, "binaries", "x86_64-linux", ident + ".so")))
        self._raw: dict[str, object] = {}
        self._freed = False
        self._experiment = (None, 0.0, None)
        self._terminated = False
        self._last_time = float("nan")
        if instantiate:
            self.instantiate(guid=guid, resource_location=resource_location, visible=visible, logging_on=logging_on)

    # ---------------------------------------------------------------- plumbing

    def raw(self, name: str):
        """The C function ``name`` with its FMI 3.0 prototype (plain status int, no exception)."""
        f = self._raw.get(name)
        if f is None:
            restype, argtypes = _RAW3[name]
            f = getattr(self.dll, name)
            f.restype, f.argtypes = restype, argtypes
            self._raw[name] = f
        return f

    def type_of(self, var: str) -> str:
        try:
            return _FAMILY[self.vars[var].type]
        except KeyError:
            raise KeyError(f"no variable {var!r} of a known type in modelDescription.xml") from None

    # ---------------------------------------------------------------- life cycle

    def instantiate(self, *, guid=None, fmu_type=None, resource_location=None, visible=False, logging_on=True):
        """``fmi3InstantiateCoSimulation`` (no event mode, no early return); the instance pointer or
        ``None``."""
        if resource_location is None:
            resource_location = os.path.join(self.unzipdir, "resources") + os.sep
        token = self.md.instantiationToken if guid is None else guid
        self.component = self.raw("fmi3InstantiateCoSimulation")(
            self.instance_name.encode(), token.encode(), resource_location.encode(), bool(visible),
            bool(logging_on), False, False, None, 0, self._env_id, _LOGGER3, None)
        return self.component

    def free(self) -> None:
        if self._freed:
            return
        self._freed = True
        if self.component is not None:
            self.raw("fmi3FreeInstance")(self.component)
            self.component = None
        with _sinks3_lock:
            _sinks3.pop(self._env_id, None)

    def set_debug_logging(self, on: bool, categories: Sequence[str] = ()) -> int:
        arr = (c_char_p * len(categories))(*[c.encode() for c in categories]) if categories else None
        return self.raw("fmi3SetDebugLogging")(self.component, bool(on), len(categories), arr)

    def setup_experiment(self, tolerance: float | None = None, start_time: float = 0.0,
                         stop_time: float | None = None) -> int:
        """Keeps the experiment for ``fmi3EnterInitializationMode`` (no FMI 3.0 call)."""
        self._experiment = (tolerance, start_time, stop_time)
        return OK

    def enter_initialization_mode(self) -> int:
        tol, start, stop = self._experiment
        return self.raw("fmi3EnterInitializationMode")(
            self.component, tol is not None, 0.0 if tol is None else tol, start, stop is not None,
            0.0 if stop is None else stop)

    def exit_initialization_mode(self) -> int:
        return self.raw("fmi3ExitInitializationMode")(self.component)

    def terminate(self) -> int:
        return self.raw("fmi3Terminate")(self.component)

    def reset(self) -> int:
        self._experiment = (None, 0.0, None)
        return self.raw("fmi3Reset")(self.component)

    def do_step(self, t: float, h: float, no_set_prior: bool = True) -> int:
        event, term, early, last = c_bool(), c_bool(), c_bool(), c_double(float("nan"))
        st = self.raw("fmi3DoStep")(self.component, t, h, bool(no_set_prior), byref(event), byref(term),
                                    byref(early), byref(last))
        self._terminated, self._last_time = bool(term.value), last.value
        return st

    # ---------------------------------------------------------------- values

    def _set(self, func: str, ctype, vars, values) -> int:
        vrs = [self.vr(v) for v in vars]
        vals = list(values)
        return self.raw(func)(self.component, self._vr_array(vrs), len(vrs), (ctype * len(vals))(*vals), len(vals))

    def _get(self, func: str, ctype, vars) -> tuple[int, list]:
        vrs = [self.vr(v) for v in vars]
        out = (ctype * len(vrs))()
        st = self.raw(func)(self.component, self._vr_array(vrs), len(vrs), out, len(vrs))
        return st, list(out)

    def _is_enum(self, var) -> bool:
        if isinstance(var, int):
            v = next((x for x in self.vars.values() if x.valueReference == var), None)
            return v is not None and v.type == "Enumeration"
        return self.vars[var].type == "Enumeration"

    def set_real(self, vars: Iterable[str | int], values: Iterable[float]) -> int:
        return self._set("fmi3SetFloat64", c_double, vars, values)

    def set_integer(self, vars: Iterable[str | int], values: Iterable[int]) -> int:
        """Int32 variables through ``fmi3SetInt32``, Enumerations through ``fmi3SetInt64``."""
        pairs = list(zip(vars, [int(v) for v in values]))
        worst = OK
        for enum, func, ctype in ((False, "fmi3SetInt32", c_int32), (True, "fmi3SetInt64", c_int64)):
            sel = [(n, v) for n, v in pairs if self._is_enum(n) == enum]
            if sel:
                worst = max(worst, self._set(func, ctype, [n for n, _ in sel], [v for _, v in sel]))
        return worst

    def set_boolean(self, vars: Iterable[str | int], values: Iterable[bool]) -> int:
        return self._set("fmi3SetBoolean", c_bool, vars, [bool(v) for v in values])

    def set_string(self, vars: Iterable[str | int], values: Iterable[str | bytes | None]) -> int:
        vals = [v.encode() if isinstance(v, str) else v for v in values]
        return self._set("fmi3SetString", c_char_p, vars, vals)

    def get_string(self, vars: Iterable[str | int]) -> tuple[int, list[str | None]]:
        st, out = self._get("fmi3GetString", c_char_p, vars)
        return st, [None if x is None else x.decode() for x in out]

    def get_real(self, vars: Iterable[str | int]) -> tuple[int, list[float]]:
        return self._get("fmi3GetFloat64", c_double, vars)

    def get_integer(self, vars: Iterable[str | int]) -> tuple[int, list[int]]:
        vars = list(vars)
        result: dict = {}
        worst = OK
        for enum, func, ctype in ((False, "fmi3GetInt32", c_int32), (True, "fmi3GetInt64", c_int64)):
            sel = [k for k, n in enumerate(vars) if self._is_enum(n) == enum]
            if sel:
                st, vals = self._get(func, ctype, [vars[k] for k in sel])
                worst = max(worst, st)
                result.update(zip(sel, vals))
        return worst, [result.get(k, 0) for k in range(len(vars))]

    def get_boolean(self, vars: Iterable[str | int]) -> tuple[int, list[bool]]:
        st, out = self._get("fmi3GetBoolean", c_bool, vars)
        return st, [bool(x) for x in out]

    # ---------------------------------------------------------------- status (from fmi3DoStep)

    def get_real_status(self, kind: int) -> tuple[int, float]:
        """``fmi2LastSuccessfulTime``: the ``lastSuccessfulTime`` of the last ``fmi3DoStep``."""
        if kind != fmi2LastSuccessfulTime:
            raise ValueError("FMI 3.0 has no status queries; only lastSuccessfulTime of fmi3DoStep")
        return OK, self._last_time

    def get_boolean_status(self, kind: int) -> tuple[int, bool]:
        """``fmi2Terminated``: the ``terminateSimulation`` of the last ``fmi3DoStep``."""
        if kind != fmi2Terminated:
            raise ValueError("FMI 3.0 has no status queries; only terminateSimulation of fmi3DoStep")
        return OK, self._terminated
