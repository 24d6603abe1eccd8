"""A ctypes driver for one HyperSpin instance: raw fmi2Status codes and a captured log.

``Slave`` loads the binary through ``fmpy.fmi2.FMU2Slave`` but calls the FMI functions itself, with
their exact C prototypes (``Slave.raw``): every method returns the raw ``fmi2Status`` and never raises
on Discard or Error, unlike fmpy's wrappers, so misuse tests can see exactly what the FMU returned.
Log messages are captured per instance (``Slave.log``, a list of ``LogRecord``). Variables are
addressed by name (or by value reference as an ``int``); ``Slave.set`` groups values by base type,
with Enumeration variables written through fmi2SetInteger, and accepts the item names of a switch
(``{"environment.atmosphere": "exponential"}``).

``run_slave`` runs one whole simulation with a ``Slave`` and returns a ``RunResult`` (time grid,
outputs, per-step statuses and the captured log).

How log messages are captured
-----------------------------
The FMI logger is variadic: ``logger(env, instanceName, status, category, message, ...)``, and HyperSpin
always calls it with ``message = "%s"`` and the text as the first variadic argument.  ctypes cannot
declare variadic callbacks, so the callback here is declared with one extra ``void*`` argument: on x86-64
System V (the only platform of this FMU, ``binaries/linux64``) the first variadic pointer argument is
passed in the same register as a sixth fixed argument.  The text is read from it only when the format is
exactly ``"%s"``; any other format is recorded verbatim (``LogRecord.fmt``), so a test can assert on it.
(fmpy's own native logger proxy formats messages too, but it keeps a single process-global target, so
two instances or a concurrent ``simulate_fmu`` would steal each other's messages.)  Records are routed
by ``componentEnvironment``, which is unique per ``Slave``.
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
    Structure,
    byref,
    c_char_p,
    c_double,
    c_int,
    c_size_t,
    c_uint,
    c_void_p,
    create_string_buffer,
)
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import fmpy
import fmpy.fmi2 as _fmi2
import numpy as np

from .fmu import base_type, coerce_value, real_output_names

# fmi2Status
OK, WARNING, DISCARD, ERROR, FATAL, PENDING = 0, 1, 2, 3, 4, 5
_STATUS_NAMES = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"]

# fmi2StatusKind
fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated = 0, 1, 2, 3

# fmi2Type
fmi2ModelExchange, fmi2CoSimulation = 0, 1


def status_name(status: int) -> str:
    """Label of an fmi2Status code (``"fmi2Error"``), or ``"illegal(<n>)"``."""
    if isinstance(status, int) and 0 <= status < len(_STATUS_NAMES):
        return _STATUS_NAMES[status]
    return f"illegal({status!r})"


# --------------------------------------------------------------------------------------------------
# Logging
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class LogRecord:
    """One call of the FMU's logger."""

    instance: str
    status: int
    category: str
    message: str
    fmt: str

    def __str__(self) -> str:
        return f"[{status_name(self.status)}] [{self.category}] {self.instance}: {self.message}"


# logger(env, instanceName, status, category, message, <first variadic argument>) -- see module doc
_LOGGER_TYPE = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p, c_void_p)


class _CallbackFunctions(Structure):
    """``fmi2CallbackFunctions`` with the 6-argument logger declaration."""

    _fields_ = [
        ("logger", _LOGGER_TYPE),
        ("allocateMemory", _fmi2.fmi2CallbackAllocateMemoryTYPE),
        ("freeMemory", _fmi2.fmi2CallbackFreeMemoryTYPE),
        ("stepFinished", _fmi2.fmi2StepFinishedTYPE),
        ("componentEnvironment", c_void_p),
    ]


_sinks: dict[int, list[LogRecord]] = {}
_orphans: list[LogRecord] = []  # records whose componentEnvironment was not a registered Slave
_env_ids = itertools.count(1)
_sinks_lock = threading.Lock()


def _decode(b: bytes | None) -> str:
    return "" if b is None else b.decode("utf-8", errors="replace")


def _dispatch(env, instance_name, status, category, fmt, arg):
    fmt_s = _decode(fmt)
    if fmt_s == "%s":
        message = _decode(ctypes.string_at(arg)) if arg else "(null)"
    else:
        message = fmt_s  # not the "%s" convention: keep the raw format, never read varargs
    rec = LogRecord(_decode(instance_name), int(status), _decode(category), message, fmt_s)
    sink = _sinks.get(env or 0)
    if sink is None:
        _orphans.append(rec)
        print(f"(unrouted FMU log) {rec}")
    else:
        sink.append(rec)


_LOGGER = _LOGGER_TYPE(_dispatch)
_CALLOC = _fmi2.fmi2CallbackAllocateMemoryTYPE(fmpy.calloc)
_FREE = _fmi2.fmi2CallbackFreeMemoryTYPE(fmpy.free)


# --------------------------------------------------------------------------------------------------
# Slave
# --------------------------------------------------------------------------------------------------

_RAW_SIGNATURES = {
    # name: (restype, argtypes) -- the FMI 2.0 C signatures, for ``Slave.raw``
    "fmi2Instantiate": (c_void_p, [c_char_p, c_int, c_char_p, c_char_p, c_void_p, c_int, c_int]),
    "fmi2FreeInstance": (None, [c_void_p]),
    "fmi2SetDebugLogging": (c_int, [c_void_p, c_int, c_size_t, POINTER(c_char_p)]),
    "fmi2SetupExperiment": (c_int, [c_void_p, c_int, c_double, c_double, c_int, c_double]),
    "fmi2EnterInitializationMode": (c_int, [c_void_p]),
    "fmi2ExitInitializationMode": (c_int, [c_void_p]),
    "fmi2Terminate": (c_int, [c_void_p]),
    "fmi2Reset": (c_int, [c_void_p]),
    "fmi2GetReal": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)]),
    "fmi2GetInteger": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)]),
    "fmi2GetBoolean": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)]),
    "fmi2GetString": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_char_p)]),
    "fmi2SetReal": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)]),
    "fmi2SetInteger": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)]),
    "fmi2SetBoolean": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)]),
    "fmi2SetString": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_char_p)]),
    "fmi2GetFMUstate": (c_int, [c_void_p, POINTER(c_void_p)]),
    "fmi2SetFMUstate": (c_int, [c_void_p, c_void_p]),
    "fmi2FreeFMUstate": (c_int, [c_void_p, POINTER(c_void_p)]),
    "fmi2SerializedFMUstateSize": (c_int, [c_void_p, c_void_p, POINTER(c_size_t)]),
    "fmi2SerializeFMUstate": (c_int, [c_void_p, c_void_p, c_char_p, c_size_t]),
    "fmi2DeSerializeFMUstate": (c_int, [c_void_p, c_char_p, c_size_t, POINTER(c_void_p)]),
    "fmi2GetDirectionalDerivative": (
        c_int,
        [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_uint), c_size_t, POINTER(c_double), POINTER(c_double)],
    ),
    "fmi2SetRealInputDerivatives": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int), POINTER(c_double)]),
    "fmi2GetRealOutputDerivatives": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int), POINTER(c_double)]),
    "fmi2DoStep": (c_int, [c_void_p, c_double, c_double, c_int]),
    "fmi2CancelStep": (c_int, [c_void_p]),
    "fmi2GetStatus": (c_int, [c_void_p, c_int, POINTER(c_int)]),
    "fmi2GetRealStatus": (c_int, [c_void_p, c_int, POINTER(c_double)]),
    "fmi2GetIntegerStatus": (c_int, [c_void_p, c_int, POINTER(c_int)]),
    "fmi2GetBooleanStatus": (c_int, [c_void_p, c_int, POINTER(c_int)]),
    "fmi2GetStringStatus": (c_int, [c_void_p, c_int, POINTER(c_char_p)]),
    "fmi2GetTypesPlatform": (c_char_p, []),
    "fmi2GetVersion": (c_char_p, []),
}


class Slave:
    """One HyperSpin Co-Simulation instance with raw status codes and a captured log.

    ``Slave(extracted_fmu, model_description)`` loads the binary (through ``fmpy.fmi2.FMU2Slave``) and,
    unless ``instantiate=False``, calls ``fmi2Instantiate``.  Keyword arguments:

    ``instance_name``  (default ``"hyperspin"``)       ``logging_on`` (default True)
    ``guid``           (default: the GUID of the XML)   ``fmu_type``   (default ``fmi2CoSimulation``)
    ``resource_location`` (default: ``file:`` URI of the ``resources`` directory)
    ``visible``        (default False)                  ``instantiate`` (default True)

    All FMI methods return the raw ``fmi2Status`` int; getters return ``(status, values)``.
    ``slave3.Slave3`` is the same for the FMI 3.0 FMU.
    """

    fmi_version = "2.0"

    def __init__(
        self,
        extracted_fmu: str | os.PathLike,
        model_description,
        *,
        instance_name: str = "hyperspin",
        logging_on: bool = True,
        guid: str | None = None,
        fmu_type: int = fmi2CoSimulation,
        resource_location: str | None = None,
        visible: bool = False,
        instantiate: bool = True,
    ):
        self.unzipdir = str(extracted_fmu)
        self.md = model_description
        self.instance_name = instance_name
        self.vars = {v.name: v for v in model_description.modelVariables}
        self.log: list[LogRecord] = []
        self.component = None
        self._env_id = next(_env_ids)
        with _sinks_lock:
            _sinks[self._env_id] = self.log
        self._callbacks = _CallbackFunctions()
        self._callbacks.logger = _LOGGER
        self._callbacks.allocateMemory = _CALLOC
        self._callbacks.freeMemory = _FREE
        self._callbacks.componentEnvironment = self._env_id
        self.fmu = _fmi2.FMU2Slave(
            guid=model_description.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self._raw: dict[str, object] = {}
        self._freed = False
        if instantiate:
            self.instantiate(
                guid=guid,
                fmu_type=fmu_type,
                resource_location=resource_location,
                visible=visible,
                logging_on=logging_on,
            )

    # ---------------------------------------------------------------- plumbing

    def raw(self, name: str):
        """The C function ``name`` of the loaded binary with its exact FMI 2.0 prototype.

        It returns the plain status int (no exception); pass ``None`` for a NULL pointer.
        """
        f = self._raw.get(name)
        if f is None:
            restype, argtypes = _RAW_SIGNATURES[name]
            f = ctypes.CFUNCTYPE(restype, *argtypes)(ctypes.cast(getattr(self.fmu.dll, name), c_void_p).value)
            self._raw[name] = f
        return f

    def vr(self, var: str | int) -> int:
        """Value reference of a variable given by name (an ``int`` is returned unchanged)."""
        if isinstance(var, int):
            return var
        try:
            return self.vars[var].valueReference
        except KeyError:
            raise KeyError(f"no variable {var!r} in modelDescription.xml") from None

    def type_of(self, var: str) -> str:
        """The fmi2Get/Set family of a variable: "Real", "Integer" (also for an Enumeration),
        "Boolean" or "String"."""
        try:
            return base_type(self.vars[var])
        except KeyError:
            raise KeyError(f"no variable {var!r} in modelDescription.xml") from None

    @staticmethod
    def _vr_array(vrs: Sequence[int]):
        return (c_uint * len(vrs))(*vrs)

    # ---------------------------------------------------------------- life cycle

    def instantiate(self, *, guid=None, fmu_type=fmi2CoSimulation, resource_location=None, visible=False, logging_on=True):
        """Call ``fmi2Instantiate``; returns the component pointer (``None`` on failure)."""
        if resource_location is None:
            resource_location = pathlib.Path(self.unzipdir, "resources").as_uri()
        self.component = self.raw("fmi2Instantiate")(
            self.instance_name.encode(),
            fmu_type,
            (self.md.guid if guid is None else guid).encode(),
            resource_location.encode(),
            ctypes.addressof(self._callbacks),
            int(visible),
            int(logging_on),
        )
        return self.component

    def free(self) -> None:
        """``fmi2FreeInstance`` (if instantiated) and unload the library; idempotent."""
        if self._freed:
            return
        self._freed = True
        if self.component is not None:
            self.raw("fmi2FreeInstance")(self.component)
            self.component = None
        with _sinks_lock:
            _sinks.pop(self._env_id, None)
        try:
            self.fmu.freeLibrary()
        except Exception:  # pragma: no cover - unloading is best effort
            pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()

    def set_debug_logging(self, on: bool, categories: Sequence[str] = ()) -> int:
        arr = (c_char_p * len(categories))(*[c.encode() for c in categories]) if categories else None
        return self.raw("fmi2SetDebugLogging")(self.component, int(on), len(categories), arr)

    def setup_experiment(self, tolerance: float | None = None, start_time: float = 0.0, stop_time: float | None = None) -> int:
        return self.raw("fmi2SetupExperiment")(
            self.component,
            int(tolerance is not None),
            0.0 if tolerance is None else tolerance,
            start_time,
            int(stop_time is not None),
            0.0 if stop_time is None else stop_time,
        )

    def enter_initialization_mode(self) -> int:
        return self.raw("fmi2EnterInitializationMode")(self.component)

    def exit_initialization_mode(self) -> int:
        return self.raw("fmi2ExitInitializationMode")(self.component)

    def terminate(self) -> int:
        return self.raw("fmi2Terminate")(self.component)

    def reset(self) -> int:
        return self.raw("fmi2Reset")(self.component)

    def do_step(self, t: float, h: float, no_set_prior: bool = True) -> int:
        return self.raw("fmi2DoStep")(self.component, t, h, int(no_set_prior))

    def initialize(
        self,
        start_values: dict | None = None,
        start_time: float = 0.0,
        stop_time: float | None = None,
        tolerance: float | None = None,
    ) -> None:
        """setupExperiment, set start values, enter and exit initialisation; asserts fmi2OK (or
        fmi2Warning: a correlation outside its range at the launch condition, logged) at each call."""
        self.expect_ok(self.setup_experiment(tolerance, start_time, stop_time), "fmi2SetupExperiment")
        if start_values:
            self.expect_ok(self.set(start_values), f"setting start values {start_values}")
        self.expect_ok(self.enter_initialization_mode(), "fmi2EnterInitializationMode")
        self.expect_ok(self.exit_initialization_mode(), "fmi2ExitInitializationMode")

    def expect_ok(self, status: int, what: str) -> None:
        """Raise unless ``status`` is fmi2OK or fmi2Warning (the call did its work; a warning says
        that a correlation left its range of validity, and its message is in the log)."""
        if status not in (OK, WARNING):
            raise AssertionError(f"{what} returned {status_name(status)}; FMU log:\n{self.log_text()}")

    # ---------------------------------------------------------------- values

    def set_real(self, vars: Iterable[str | int], values: Iterable[float]) -> int:
        vrs = [self.vr(v) for v in vars]
        vals = list(values)
        return self.raw("fmi2SetReal")(self.component, self._vr_array(vrs), len(vrs), (c_double * len(vals))(*vals))

    def set_integer(self, vars: Iterable[str | int], values: Iterable[int]) -> int:
        vrs = [self.vr(v) for v in vars]
        vals = [int(v) for v in values]
        return self.raw("fmi2SetInteger")(self.component, self._vr_array(vrs), len(vrs), (c_int * len(vals))(*vals))

    def set_boolean(self, vars: Iterable[str | int], values: Iterable[bool]) -> int:
        vrs = [self.vr(v) for v in vars]
        vals = [int(bool(v)) for v in values]
        return self.raw("fmi2SetBoolean")(self.component, self._vr_array(vrs), len(vrs), (c_int * len(vals))(*vals))

    def set_string(self, vars: Iterable[str | int], values: Iterable[str | bytes | None]) -> int:
        """``fmi2SetString``: a ``str`` is sent as UTF-8, ``bytes`` as they are (to send invalid
        UTF-8), ``None`` as a NULL ``fmi2String``."""
        vrs = [self.vr(v) for v in vars]
        vals = [v.encode() if isinstance(v, str) else v for v in values]
        return self.raw("fmi2SetString")(self.component, self._vr_array(vrs), len(vrs), (c_char_p * len(vals))(*vals))

    def get_string(self, vars: Iterable[str | int]) -> tuple[int, list[str | None]]:
        """``fmi2GetString``: the values decoded from UTF-8 (copied at once: the FMU owns them)."""
        vrs = [self.vr(v) for v in vars]
        out = (c_char_p * len(vrs))()
        st = self.raw("fmi2GetString")(self.component, self._vr_array(vrs), len(vrs), out)
        return st, [None if x is None else x.decode() for x in out]

    def get_real(self, vars: Iterable[str | int]) -> tuple[int, list[float]]:
        vrs = [self.vr(v) for v in vars]
        out = (c_double * len(vrs))()
        st = self.raw("fmi2GetReal")(self.component, self._vr_array(vrs), len(vrs), out)
        return st, list(out)

    def get_integer(self, vars: Iterable[str | int]) -> tuple[int, list[int]]:
        vrs = [self.vr(v) for v in vars]
        out = (c_int * len(vrs))()
        st = self.raw("fmi2GetInteger")(self.component, self._vr_array(vrs), len(vrs), out)
        return st, list(out)

    def get_boolean(self, vars: Iterable[str | int]) -> tuple[int, list[bool]]:
        vrs = [self.vr(v) for v in vars]
        out = (c_int * len(vrs))()
        st = self.raw("fmi2GetBoolean")(self.component, self._vr_array(vrs), len(vrs), out)
        return st, [bool(x) for x in out]

    def set(self, values: dict) -> int:
        """Set variables by name, grouped by base type; returns the worst status.

        An Integer or Enumeration variable takes an integer or the name of one of its items;
        integers are passed on unchanged (out-of-range values included, so that misuse tests can
        send them)."""
        groups: dict[str, tuple[list, list]] = {}
        for name, value in values.items():
            typ = self.type_of(name)
            if typ == "Integer" and isinstance(value, str):
                value = coerce_value(self.vars[name], value)
            groups.setdefault(typ, ([], []))
            groups[typ][0].append(name)
            groups[typ][1].append(value)
        worst = OK
        for typ, (names, vals) in groups.items():
            setter = {"Real": self.set_real, "Integer": self.set_integer, "Boolean": self.set_boolean,
                      "String": self.set_string}[typ]
            worst = max(worst, setter(names, vals))
        return worst

    def get(self, names: Iterable[str]) -> tuple[int, dict]:
        """Get variables by name (any base type); returns ``(worst status, {name: value})``."""
        names = list(names)
        result: dict = {}
        worst = OK
        for typ, getter in (("Real", self.get_real), ("Integer", self.get_integer), ("Boolean", self.get_boolean),
                            ("String", self.get_string)):
            sel = [n for n in names if self.type_of(n) == typ]
            if sel:
                st, vals = getter(sel)
                worst = max(worst, st)
                result.update(zip(sel, vals))
        return worst, {n: result[n] for n in names if n in result}

    # ---------------------------------------------------------------- status

    def get_real_status(self, kind: int) -> tuple[int, float]:
        v = c_double(float("nan"))
        return self.raw("fmi2GetRealStatus")(self.component, kind, byref(v)), v.value

    def get_boolean_status(self, kind: int) -> tuple[int, bool]:
        v = c_int(-1)
        st = self.raw("fmi2GetBooleanStatus")(self.component, kind, byref(v))
        return st, bool(v.value) if v.value in (0, 1) else v.value

    # ---------------------------------------------------------------- FMU state

    #: The C functions behind the FMU-state methods (``Slave3``: their FMI 3.0 names; the
    #: prototypes are the same).
    _STATE_FUNCS = {
        "get": "fmi2GetFMUstate",
        "set": "fmi2SetFMUstate",
        "free": "fmi2FreeFMUstate",
        "size": "fmi2SerializedFMUstateSize",
        "serialize": "fmi2SerializeFMUstate",
        "deserialize": "fmi2DeSerializeFMUstate",
    }

    def get_fmu_state(self, state: c_void_p | None = None) -> tuple[int, c_void_p]:
        state = c_void_p() if state is None else state
        return self.raw(self._STATE_FUNCS["get"])(self.component, byref(state)), state

    def set_fmu_state(self, state: c_void_p) -> int:
        return self.raw(self._STATE_FUNCS["set"])(self.component, state)

    def free_fmu_state(self, state: c_void_p) -> int:
        return self.raw(self._STATE_FUNCS["free"])(self.component, byref(state))

    def serialize_fmu_state(self, state: c_void_p) -> tuple[int, bytes]:
        size = c_size_t(0)
        st = self.raw(self._STATE_FUNCS["size"])(self.component, state, byref(size))
        if st != OK:
            return st, b""
        buf = create_string_buffer(size.value)
        st = self.raw(self._STATE_FUNCS["serialize"])(self.component, state, buf, size.value)
        return st, buf.raw

    def deserialize_fmu_state(self, data: bytes) -> tuple[int, c_void_p]:
        state = c_void_p()
        buf = create_string_buffer(data, len(data))
        return self.raw(self._STATE_FUNCS["deserialize"])(self.component, buf, len(data), byref(state)), state

    # ---------------------------------------------------------------- log

    def log_text(self) -> str:
        return "\n".join(str(r) for r in self.log) or "(no log messages)"

    def clear_log(self) -> None:
        del self.log[:]

    def logged(self, status: int | None = None, *fragments: str) -> list[LogRecord]:
        """Records with the given status (``None``: any) whose message contains all fragments
        (case-insensitive)."""
        frags = [f.lower() for f in fragments]
        return [
            r
            for r in self.log
            if (status is None or r.status == status) and all(f in r.message.lower() for f in frags)
        ]

    def assert_logged(self, status: int | None, *fragments: str) -> LogRecord:
        """Assert that some record has ``status`` and contains every fragment; returns the first one."""
        found = self.logged(status, *fragments)
        if not found:
            want = "any status" if status is None else status_name(status)
            raise AssertionError(
                f"no log record with {want} containing {list(fragments)}; FMU log:\n{self.log_text()}"
            )
        return found[0]

    # ---------------------------------------------------------------- whole runs

    def run(
        self,
        stop_time: float = 2.0,
        step: float = 0.01,
        outputs: Sequence[str] | None = None,
        start_time: float = 0.0,
    ) -> "RunResult":
        """Step an *initialised* instance from ``start_time`` to ``stop_time`` with communication points
        ``start_time + k * step`` and sample ``outputs`` (default: all Real outputs) at every point,
        including the start.  Stops at the first status other than fmi2OK/fmi2Warning."""
        if outputs is None:
            outputs = real_output_names(self.md)
        n = int(round((stop_time - start_time) / step))
        times, rows, statuses = [], [], []
        st, vals = self.get_real(outputs)
        self.expect_ok(st, "fmi2GetReal at the start time")
        times.append(start_time)
        rows.append(vals)
        for k in range(n):
            t = start_time + k * step
            st = self.do_step(t, step)
            statuses.append(st)
            if st not in (OK, WARNING):
                break
            st, vals = self.get_real(outputs)
            self.expect_ok(st, f"fmi2GetReal after the step to {t + step}")
            times.append(start_time + (k + 1) * step)
            rows.append(vals)
        arr = np.array(rows, dtype=float)
        return RunResult(
            time=np.array(times),
            values={name: arr[:, i] for i, name in enumerate(outputs)},
            statuses=statuses,
            log=list(self.log),
        )


@dataclass
class RunResult:
    """Result of ``Slave.run`` / ``run_slave``: ``time[k]`` and ``values[name][k]`` at each communication
    point (start included), ``statuses`` of every ``fmi2DoStep`` and the log captured so far."""

    time: np.ndarray
    values: dict[str, np.ndarray]
    statuses: list[int]
    log: list[LogRecord] = field(default_factory=list)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.time if name == "time" else self.values[name]


def run_slave(
    extracted_fmu,
    model_description,
    start_values: dict | None = None,
    stop_time: float = 2.0,
    step: float = 0.01,
    outputs: Sequence[str] | None = None,
    start_time: float = 0.0,
    tolerance: float | None = None,
    instance_name: str = "hyperspin",
) -> RunResult:
    """Instantiate, initialise (with ``start_values``), run and free one instance through FMU2Slave."""
    with Slave(extracted_fmu, model_description, instance_name=instance_name) as s:
        if s.component is None:
            raise AssertionError(f"fmi2Instantiate returned NULL; FMU log:\n{s.log_text()}")
        s.initialize(start_values, start_time=start_time, tolerance=tolerance)
        return s.run(stop_time=stop_time, step=step, outputs=outputs, start_time=start_time)
