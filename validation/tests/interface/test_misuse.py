"""Misuse of the FMI interface: every illegal call is refused with the right status and a log message that
says what was wrong (variable, value, allowed range; or function and state), and the instance stays usable
or is cleanly in the error state, from which fmi2Reset brings it back.

All calls go through ``hyperspin_validation.slave.Slave`` (fmpy's FMU2Slave binary loading, raw status
codes, captured log) and, for the FMI 3.0 FMU, ``hyperspin_validation.slave3.Slave3`` (the same methods
over the FMI 3.0 C API): every test that does not call an FMI 2.0-only function runs against both FMUs
(``[fmi2]`` / ``[fmi3]``). The FMI 2.0-only ones (fmi2SetupExperiment, fmuType, the status queries, the
``"%s"`` format, raw-pointer calls with FMI 2.0 prototypes) skip for FMI 3.0, whose C API
``fmi3-fuzz`` (``./fmu-build fuzz3``) and ``test_fmi3.py`` check. Out-of-range switch values are sent
as raw integers on purpose.
"""

from __future__ import annotations

import math
import re
import threading
from ctypes import c_double, c_int, c_uint

import numpy as np
import pytest

from hyperspin_validation.slave3 import Slave3
from hyperspin_validation.slave import (
    DISCARD,
    ERROR,
    FATAL,
    OK,
    WARNING,
    Slave,
    fmi2DoStepStatus,
    fmi2LastSuccessfulTime,
    fmi2ModelExchange,
    fmi2PendingStatus,
    fmi2Terminated,
    status_name,
)

NAN = float("nan")
INF = float("inf")
DEG = math.pi / 180.0

_NUM = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")
_RANGE = re.compile(
    r"range|allowed|must|between|expected|valid|positive|negative|finite|one of|\bin\s*[\[(]|[<>≤≥]|\[.*\]|\(.*,.*\)|"
    r"\bmin\b|\bmax\b|minimum|maximum|exceed|greater|less|longer|shorter|at most|at least",
    re.IGNORECASE,
)
_STATES = (
    "instantiated", "initializationmode", "initialisationmode", "stepcomplete", "stepfailed", "stepcanceled",
    "terminated", "errorstate", "error state", "initialized", "initialised", "state",
)  # fmt: skip


# ------------------------------------------------------------------------------------------ fixtures


@pytest.fixture(params=["2.0", "3.0"], ids=["fmi2", "fmi3"])
def fmi_version(request) -> str:
    return request.param


@pytest.fixture(scope="module")
def fmi3_fmu(fmu_path, tmp_path_factory):
    """(extracted FMI 3.0 FMU, its model description): ``$HYPERSPIN_FMU3``, else
    ``HyperSpin-fmi3.fmu`` beside the FMI 2.0 FMU."""
    import os
    from pathlib import Path

    import fmpy

    path = Path(os.environ.get("HYPERSPIN_FMU3") or fmu_path.with_name(fmu_path.stem + "-fmi3.fmu"))
    if not path.exists():
        pytest.fail(f"FMI 3.0 FMU not found: {path} (build it with ./fmu-build build)", pytrace=False)
    unzipped = fmpy.extract(str(path), unzipdir=str(tmp_path_factory.mktemp("HyperSpin_fmi3_misuse")))
    return unzipped, fmpy.read_model_description(str(path))


@pytest.fixture
def make_slave(fmi_version, request):
    """``make_slave(**kwargs)`` for the FMU of ``fmi_version`` (``Slave`` or ``Slave3``)."""
    if fmi_version == "2.0":
        cls, args = Slave, (request.getfixturevalue("extracted_fmu"), request.getfixturevalue("model_description"))
    else:
        cls, args = Slave3, request.getfixturevalue("fmi3_fmu")
    made: list = []

    def factory(**kwargs):
        s = cls(*args, **kwargs)
        made.append(s)
        return s

    yield factory
    for s in reversed(made):
        s.free()


@pytest.fixture
def slave(make_slave):
    s = make_slave()
    if s.component is None:
        pytest.fail(f"instantiation returned NULL; FMU log:\n{s.log_text()}")
    return s


def fmi2_only(fmi_version: str, what: str) -> None:
    if fmi_version != "2.0":
        pytest.skip(f"FMI 2.0 C API only ({what}); the FMI 3.0 counterparts: fmi3-fuzz and test_fmi3.py")


# ------------------------------------------------------------------------------------------ helpers


def _norm(s: str) -> str:
    return re.sub(r"[\s_\-]", "", s.lower())


def errors_since(slave: Slave, start: int) -> str:
    """Text of the error (or fatal) log records from index ``start`` on; fails if there are none."""
    recs = [r for r in slave.log[start:] if r.status in (ERROR, FATAL)]
    assert recs, (
        "the FMU returned an error but logged no message with status fmi2Error; log:\n" + slave.log_text()
    )
    return "\n".join(r.message for r in recs)


def mentions_value(msg: str, value: float, *alternatives: float) -> bool:
    if isinstance(value, float) and math.isnan(value):
        return "nan" in msg.lower()
    if isinstance(value, float) and math.isinf(value):
        return "inf" in msg.lower()
    numbers = [float(x) for x in _NUM.findall(msg)]
    return any(math.isclose(n, t, rel_tol=1e-3, abs_tol=1e-12) for n in numbers for t in (value, *alternatives))


def mentions_range(msg: str) -> bool:
    return bool(_RANGE.search(msg))


def mentions_state(msg: str) -> bool:
    m = _norm(msg)
    return any(_norm(s) in m for s in _STATES)


def assert_message(msg: str, *, names=(), value=None, value_alt=(), range_=False, function=None, state=False):
    problems = []
    for n in names:
        if n.lower() not in msg.lower():
            problems.append(f"does not name {n!r}")
    if value is not None and not mentions_value(msg, value, *value_alt):
        problems.append(f"does not give the value {value!r}")
    if range_ and not mentions_range(msg):
        problems.append("does not state the allowed range")
    if function is not None and _norm(function) not in _norm(msg):
        problems.append(f"does not name the function {function!r}")
    if state and not mentions_state(msg):
        problems.append("does not name the state")
    assert not problems, f"log message {'; '.join(problems)}:\n{msg}"


def assert_recoverable(slave: Slave, legal_call, real_outputs) -> str:
    """After an error: the next legal call either works (instance usable) or is refused with fmi2Error
    and a message (instance cleanly in the error state, where even DoStep is refused); then fmi2Reset
    brings the instance back to a fresh, working one.  Returns "usable" or "error state"."""
    n = len(slave.log)
    st = legal_call()
    assert st in (OK, WARNING, ERROR), f"legal call after the error returned {status_name(st)}"
    outcome = "usable"
    if st == ERROR:
        outcome = "error state"
        errors_since(slave, n)
        n = len(slave.log)
        st2 = slave.do_step(0.0, 0.01)
        assert st2 == ERROR, f"DoStep in the error state returned {status_name(st2)}"
        errors_since(slave, n)
    st = slave.reset()
    assert st == OK, f"fmi2Reset returned {status_name(st)}; log:\n{slave.log_text()}"
    slave.clear_log()
    slave.initialize()
    assert slave.do_step(0.0, 0.01) in (OK, WARNING), slave.log_text()
    st, vals = slave.get_real(real_outputs)
    assert st == OK and all(math.isfinite(v) for v in vals), (st, vals)
    return outcome


def set_and_initialize(slave: Slave, values: dict) -> tuple[int, str, int]:
    """setupExperiment, set ``values``, enter and exit initialisation, stopping at the first non-OK
    status.  Returns (status, name of the call that returned it, log index before that call)."""
    assert slave.setup_experiment() == OK, slave.log_text()
    steps = [
        ("fmi2Set*", lambda: slave.set(values)),
        ("fmi2EnterInitializationMode", slave.enter_initialization_mode),
        ("fmi2ExitInitializationMode", slave.exit_initialization_mode),
    ]
    for name, call in steps:
        n = len(slave.log)
        st = call()
        if st != OK:
            return st, name, n
    return OK, "", len(slave.log)


def initialized(slave: Slave, steps: int = 1) -> Slave:
    slave.initialize()
    for k in range(steps):
        assert slave.do_step(k * 0.01, 0.01) in (OK, WARNING), slave.log_text()
    return slave


# ------------------------------------------------------------------------------------------ bad values


@pytest.mark.parametrize("value", [NAN, INF, -INF], ids=["nan", "inf", "-inf"])
def test_non_finite_parameter_rejected(slave, real_outputs, value):
    n = len(slave.log)
    st = slave.set_real(["vehicle.mass"], [value])
    assert st == ERROR, f"fmi2SetReal(vehicle.mass={value}) returned {status_name(st)}"
    assert_message(errors_since(slave, n), names=["vehicle.mass"], value=value)
    assert_recoverable(slave, lambda: slave.set_real(["vehicle.mass"], [2000.0]), real_outputs)


@pytest.mark.parametrize("value", [NAN, INF, -INF], ids=["nan", "inf", "-inf"])
def test_non_finite_input_rejected(slave, real_outputs, value):
    initialized(slave)
    n = len(slave.log)
    st = slave.set_real(["wind.north"], [value])
    assert st == ERROR, f"fmi2SetReal(wind.north={value}) returned {status_name(st)}"
    assert_message(errors_since(slave, n), names=["wind.north"], value=value)
    assert_recoverable(slave, lambda: slave.do_step(0.01, 0.01), real_outputs)


@pytest.mark.parametrize(
    "values, names, value, value_alt",
    [
        pytest.param({"vehicle.mass": -5.0}, ["vehicle.mass"], -5.0, (), id="negative-mass"),
        pytest.param({"vehicle.mass": 0.0}, ["vehicle.mass"], 0.0, (), id="zero-mass"),
        pytest.param({"vehicle.cg_to_length": 1.5}, ["vehicle.cg_to_length"], 1.5, (), id="cg-behind-base"),
        pytest.param({"vehicle.diameter": -0.65}, ["vehicle.diameter"], -0.65, (), id="negative-diameter"),
        pytest.param({"aero.model": 7}, ["aero.model"], 7, (), id="unknown-aero-model"),
        pytest.param({"aero.model": -1}, ["aero.model"], -1, (), id="negative-aero-model"),
        pytest.param({"environment.earth": 0}, ["environment.earth"], 0, (), id="unknown-earth"),
        pytest.param({"environment.atmosphere": 9}, ["environment.atmosphere"], 9, (), id="unknown-atmosphere"),
        pytest.param({"solver.method": 4}, ["solver.method"], 4, (), id="unknown-solver"),
        pytest.param({"solver.relative_tolerance": -1e-9}, ["solver.relative_tolerance"], -1e-9, (), id="neg-tol"),
    ],
)
def test_out_of_range_parameter_rejected(slave, real_outputs, values, names, value, value_alt):
    st, where, n = set_and_initialize(slave, values)
    assert st == ERROR, f"{values}: no fmi2Error up to fmi2ExitInitializationMode (last status {status_name(st)})"
    assert_message(errors_since(slave, n), names=names, value=value, value_alt=value_alt, range_=True)
    assert_recoverable(slave, slave.exit_initialization_mode if where != "fmi2Set*" else slave.enter_initialization_mode, real_outputs)


def test_cone_longer_than_body_rejected(slave, real_outputs):
    # L/d = 1 (body length 0.65 m) with a 5 deg cone: from the nose, the sphere-cone reaches the base
    # radius r_b = 0.325 m only after about (r_b - r_n cos 5deg) / tan 5deg ~ 3.2 m, five times the body.
    values = {"vehicle.length_to_diameter": 1.0, "vehicle.cone_half_angle": 5.0 * DEG}
    st, where, n = set_and_initialize(slave, values)
    assert st == ERROR, f"{values}: no fmi2Error up to fmi2ExitInitializationMode (last status {status_name(st)})"
    msg = errors_since(slave, n)
    assert "cone_half_angle" in msg or "length_to_diameter" in msg, msg
    assert mentions_value(msg, 5.0 * DEG, 5.0) or mentions_value(msg, 1.0), msg
    assert mentions_range(msg), msg
    assert_recoverable(slave, slave.exit_initialization_mode, real_outputs)


# ------------------------------------------------------------------------------------------ sequence errors


def test_do_step_before_initialization(slave, real_outputs):
    n = len(slave.log)
    st = slave.do_step(0.0, 0.01)
    assert st == ERROR, status_name(st)
    assert_message(errors_since(slave, n), function="DoStep", state=True)
    assert_recoverable(slave, slave.setup_experiment, real_outputs)


def test_setup_experiment_after_initialization(slave, real_outputs, fmi_version):
    fmi2_only(fmi_version, "fmi2SetupExperiment")
    initialized(slave)
    n = len(slave.log)
    st = slave.setup_experiment(None, 0.0, None)
    assert st == ERROR, status_name(st)
    assert_message(errors_since(slave, n), function="SetupExperiment", state=True)
    assert_recoverable(slave, lambda: slave.do_step(0.01, 0.01), real_outputs)


def test_exit_initialization_without_enter(slave, real_outputs):
    assert slave.setup_experiment() == OK
    n = len(slave.log)
    st = slave.exit_initialization_mode()
    assert st == ERROR, status_name(st)
    assert_message(errors_since(slave, n), function="ExitInitializationMode", state=True)
    assert_recoverable(slave, slave.enter_initialization_mode, real_outputs)


def test_fixed_parameter_rejected_at_communication_point(slave, real_outputs):
    initialized(slave)
    n = len(slave.log)
    st = slave.set_real(["vehicle.mass"], [2100.0])
    assert st == ERROR, status_name(st)
    msg = errors_since(slave, n)
    assert_message(msg, names=["vehicle.mass"])
    assert re.search(r"fixed|tunable|initiali[sz]ation|communication", msg, re.I), msg
    assert_recoverable(slave, lambda: slave.do_step(0.01, 0.01), real_outputs)


def test_tunable_parameter_and_input_accepted_at_communication_point(make_slave, real_outputs):
    base = initialized(make_slave(instance_name="base"))
    tuned = initialized(make_slave(instance_name="tuned"))
    assert tuned.set_real(["aero.coeff.cd0"], [2.0]) == OK, tuned.log_text()
    assert tuned.set_real(["wind.north"], [50.0]) == OK, tuned.log_text()
    for s in (base, tuned):
        assert s.do_step(0.01, 0.01) in (OK, WARNING), s.log_text()
    _, (v_base,) = base.get_real(["velocity.airspeed"])
    st, (v_tuned,) = tuned.get_real(["velocity.airspeed"])
    assert st == OK
    assert v_tuned != v_base, "setting aero.coeff.cd0 / wind.north had no effect on velocity.airspeed"
    st, (cd0,) = tuned.get_real(["aero.coeff.cd0"])
    assert st == OK and cd0 == 2.0


@pytest.mark.parametrize("func", ["fmi2GetReal", "fmi2SetReal", "fmi2GetInteger", "fmi2GetBoolean"])
def test_unknown_value_reference(slave, real_outputs, func):
    initialized(slave)  # at t = 0.01
    call = {
        "fmi2GetReal": lambda: slave.get_real([999999])[0],
        "fmi2SetReal": lambda: slave.set_real([999999], [1.0]),
        "fmi2GetInteger": lambda: slave.get_integer([999999])[0],
        "fmi2GetBoolean": lambda: slave.get_boolean([999999])[0],
    }[func]
    n = len(slave.log)
    st = call()
    assert st == ERROR, f"{func} with vr 999999 returned {status_name(st)}"
    assert_message(errors_since(slave, n), value=999999)
    assert_recoverable(slave, lambda: slave.do_step(0.01, 0.01), real_outputs)


_ARRAY_FUNCS = {
    "fmi2GetReal": c_double,
    "fmi2SetReal": c_double,
    "fmi2GetInteger": c_int,
    "fmi2SetInteger": c_int,
    "fmi2GetBoolean": c_int,
    "fmi2SetBoolean": c_int,
}
# Variables that may legally be accessed in the state the test uses: setters are called in the
# instantiated state (any parameter may be set), getters after initialisation.
_ARRAY_VARS = {  # name, a legal value (the contract's default)
    "fmi2GetReal": ("position.altitude", None),
    "fmi2SetReal": ("vehicle.mass", 2000.0),
    "fmi2GetInteger": ("aero.model", None),
    "fmi2SetInteger": ("aero.model", 1),
    "fmi2GetBoolean": ("status.impact", None),
    "fmi2SetBoolean": ("environment.gravity", 1),
}


@pytest.mark.parametrize("null_arg", ["vr", "value"])
@pytest.mark.parametrize("func", sorted(_ARRAY_FUNCS))
def test_null_array_with_nonzero_count(slave, real_outputs, func, null_arg, fmi_version):
    fmi2_only(fmi_version, "raw calls with FMI 2.0 prototypes")
    name, legal_value = _ARRAY_VARS[func]
    var = slave.vars[name]
    setter = func.startswith("fmi2Set")
    if setter:
        assert slave.setup_experiment() == OK
        legal = lambda: slave.set({name: legal_value})  # noqa: E731
    else:
        initialized(slave)  # at t = 0.01
        legal = lambda: slave.do_step(0.01, 0.01)  # noqa: E731
    vrs = (c_uint * 1)(var.valueReference)
    vals = (_ARRAY_FUNCS[func] * 1)()
    if setter:
        vals[0] = legal_value
    n = len(slave.log)
    st = slave.raw(func)(slave.component, None if null_arg == "vr" else vrs, 1, None if null_arg == "value" else vals)
    assert st == ERROR, f"{func} with NULL {null_arg} array and nvr=1 returned {status_name(st)}"
    assert "null" in errors_since(slave, n).lower(), slave.log_text()
    assert_recoverable(slave, legal, real_outputs)


@pytest.mark.parametrize("func", sorted(_ARRAY_FUNCS))
def test_null_arrays_with_zero_count_are_legal(slave, func, fmi_version):
    fmi2_only(fmi_version, "raw calls with FMI 2.0 prototypes")
    initialized(slave)
    st = slave.raw(func)(slave.component, None, 0, None)
    assert st == OK, f"{func}(nvr=0, NULL, NULL) returned {status_name(st)}; log:\n{slave.log_text()}"


@pytest.mark.parametrize(
    "func, args",
    [
        ("fmi2DoStep", (0.0, 0.01, 1)),
        ("fmi2SetupExperiment", (0, 0.0, 0.0, 0, 0.0)),
        ("fmi2EnterInitializationMode", ()),
        ("fmi2ExitInitializationMode", ()),
        ("fmi2Terminate", ()),
        ("fmi2Reset", ()),
        ("fmi2GetReal", ((c_uint * 1)(0), 1, (c_double * 1)())),
        ("fmi2SetReal", ((c_uint * 1)(0), 1, (c_double * 1)())),
    ],
)
def test_null_instance_pointer(make_slave, func, args, fmi_version):
    fmi2_only(fmi_version, "raw calls with FMI 2.0 prototypes")
    s = make_slave(instantiate=False)
    st = s.raw(func)(None, *args)
    assert st == ERROR, f"{func}(NULL, ...) returned {status_name(st)}"


def test_null_instance_free_and_state_functions_do_not_crash(make_slave, fmi_version):
    fmi2_only(fmi_version, "raw calls with FMI 2.0 prototypes")
    s = make_slave(instantiate=False)
    s.raw("fmi2FreeInstance")(None)  # must simply return
    from ctypes import byref, c_void_p

    state = c_void_p()
    assert s.raw("fmi2GetFMUstate")(None, byref(state)) == ERROR
    assert s.raw("fmi2SetFMUstate")(None, None) == ERROR


def test_wrong_guid_returns_null_and_logs(make_slave, fmi_version):
    s = make_slave(guid="{00000000-0000-0000-0000-000000000000}")
    assert s.component is None, "instantiation accepted a wrong GUID / instantiationToken"
    s.assert_logged(ERROR, "guid" if fmi_version == "2.0" else "instantiationToken")


def test_wrong_fmu_type_returns_null_and_logs(make_slave, fmi_version):
    fmi2_only(fmi_version, "fmuType")
    s = make_slave(fmu_type=fmi2ModelExchange)
    assert s.component is None, "fmi2Instantiate accepted fmuType=fmi2ModelExchange"
    msg = errors_since(s, 0)
    assert re.search(r"model ?exchange|fmuType|co-?simulation", msg, re.I), msg


def test_invalid_fmu_type_value_returns_null(make_slave, fmi_version):
    fmi2_only(fmi_version, "fmuType")
    s = make_slave(fmu_type=42)
    assert s.component is None
    errors_since(s, 0)


@pytest.mark.parametrize("resource", ["file:///tmp/does%20not/exist", "file:/tmp/x", "file:////tmp/x"])
def test_resource_location_variants_accepted(make_slave, resource, fmi_version):
    fmi2_only(fmi_version, "fmuResourceLocation URIs")
    s = make_slave(resource_location=resource)
    assert s.component is not None, s.log_text()


@pytest.mark.parametrize("h", [0.0, -0.01], ids=["zero", "negative"])
def test_do_step_non_positive_step(slave, real_outputs, h):
    initialized(slave)
    n = len(slave.log)
    st = slave.do_step(0.01, h)
    assert st == ERROR, f"DoStep(h={h}) returned {status_name(st)}"
    assert_message(errors_since(slave, n), value=h)
    assert_recoverable(slave, lambda: slave.do_step(0.01, 0.01), real_outputs)


def test_do_step_beyond_stop_time(slave, real_outputs):
    slave.initialize(stop_time=0.1)
    for k in range(10):
        assert slave.do_step(k * 0.01, 0.01) in (OK, WARNING), f"step {k}: {slave.log_text()}"
    n = len(slave.log)
    st = slave.do_step(0.1, 0.01)
    assert st == ERROR, f"DoStep past stopTime returned {status_name(st)}"
    assert_message(errors_since(slave, n), value=0.1, value_alt=(0.11,))
    assert_recoverable(slave, slave.terminate, real_outputs)


# ------------------------------------------------------------------------------------------ numerics


# RK4 with a 10 s fixed step at 2000 rad/s roll rate: w*h = 2e4, far outside the stability region,
# so the attitude (and with it everything else) blows up within a few steps.
DIVERGENT = {
    "solver.method": "rk4",
    "solver.max_step": 10.0,
    "initial.roll_rate": 2000.0,
    "initial.pitch_rate": 5.0,
}


def test_divergent_state_is_an_error_not_ok_with_nan(slave, real_outputs):
    slave.initialize(DIVERGENT)
    statuses = []
    t = 0.0
    for _ in range(50):
        n = len(slave.log)
        st = slave.do_step(t, 10.0)
        statuses.append(st)
        gst, vals = slave.get_real(real_outputs)
        if st in (OK, WARNING):  # a warning: a heating correlation left its range (logged)
            bad = {k: v for k, v in zip(real_outputs, vals) if not math.isfinite(v)}
            assert not bad, f"DoStep returned {status_name(st)} at t={t + 10} with non-finite outputs {bad}"
        else:
            break
        t += 10.0
    assert statuses[-1] not in (OK, WARNING), (
        "the divergent case did not diverge in 50 steps of 10 s; make DIVERGENT harsher. "
        f"statuses={[status_name(s) for s in statuses]}"
    )
    assert statuses[-1] == ERROR, f"divergence reported as {status_name(statuses[-1])}; log:\n{slave.log_text()}"
    errors_since(slave, n)
    if gst == OK:
        bad = {k: v for k, v in zip(real_outputs, vals) if not math.isfinite(v)}
        assert not bad, f"fmi2GetReal returned fmi2OK with non-finite values after the divergence: {bad}"
    assert_recoverable(slave, lambda: slave.do_step(t + 10.0, 10.0), real_outputs)


def test_ground_impact_discards_at_impact_time(slave, real_outputs):
    slave.initialize({"initial.altitude": 100.0, "initial.flight_path_angle": -0.5})
    # ~4.8 km/s downward: impact after ~0.021 s, inside the first 0.1 s step.
    st = slave.do_step(0.0, 0.1)
    assert st == DISCARD, f"DoStep over the impact returned {status_name(st)}; log:\n{slave.log_text()}"
    st, terminated = slave.get_boolean_status(fmi2Terminated)
    assert st == OK and terminated is True, (st, terminated)
    st, t_impact = slave.get_real_status(fmi2LastSuccessfulTime)
    assert st == OK, status_name(st)
    t_est = 100.0 / (10000.0 * math.sin(0.5))
    assert 0.0 < t_impact < 0.1, t_impact
    assert math.isclose(t_impact, t_est, rel_tol=0.05), f"impact at {t_impact}, expected ~{t_est}"
    st, (impact,) = slave.get_boolean(["status.impact"])
    assert st == OK and impact is True
    st, (alt,) = slave.get_real(["position.altitude"])
    assert st == OK and abs(alt) < 0.01, f"altitude at the reported impact time: {alt} m"
    st, (time_out,) = slave.get_real(["time"]) if "time" in slave.vars else (OK, [t_impact])
    assert st == OK and math.isclose(time_out, t_impact, rel_tol=1e-12, abs_tol=1e-15)
    st = slave.terminate()
    assert st == OK, f"fmi2Terminate after the discarded step returned {status_name(st)}"
    assert slave.reset() == OK
    slave.clear_log()
    slave.initialize()
    assert slave.do_step(0.0, 0.01) in (OK, WARNING), slave.log_text()


# ------------------------------------------------------------------------------------------ threads


def _bits(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


def test_two_instances_in_two_threads_match_sequential(make_slave, real_outputs):
    scenarios = [{}, {"initial.angle_of_attack": 0.05, "initial.roll_rate": 30.0}]
    steps = 100

    def run(slave: Slave, values: dict, barrier: threading.Barrier | None, out: dict, key: int):
        try:
            slave.initialize(values)
            rows = []
            if barrier is not None:
                barrier.wait(timeout=60)
            for k in range(steps):
                assert slave.do_step(k * 0.01, 0.01) in (OK, WARNING), slave.log_text()
                st, vals = slave.get_real(real_outputs)
                assert st == OK
                rows.append(vals)
            out[key] = np.array(rows)
        except BaseException as e:  # propagate to the main thread
            out[key] = e

    sequential: dict = {}
    for i, sc in enumerate(scenarios):
        run(make_slave(instance_name=f"seq{i}"), sc, None, sequential, i)

    # Instances are created in the main thread (fmpy chdir()s while loading), then stepped concurrently.
    slaves = [make_slave(instance_name=f"thr{i}") for i in range(len(scenarios))]
    barrier = threading.Barrier(len(scenarios))
    threaded: dict = {}
    threads = [
        threading.Thread(target=run, args=(s, sc, barrier, threaded, i)) for i, (s, sc) in enumerate(zip(slaves, scenarios))
    ]
    for th in threads:
        th.start()
    for th in threads:
        th.join(timeout=600)
    for i in range(len(scenarios)):
        for res in (sequential[i], threaded[i]):
            if isinstance(res, BaseException):
                raise res
        assert np.array_equal(_bits(sequential[i]), _bits(threaded[i])), (
            f"scenario {i}: threaded results differ from sequential ones"
        )
    assert not np.array_equal(sequential[0], sequential[1]), "the two scenarios should differ"


# ------------------------------------------------------------------------------------------ logging


def test_log_calls_use_percent_s_format_and_declared_categories(make_slave, model_description, fmi_version):
    """Every logger call passes the format "%s" (so '%' in a message is harmless; FMI 2.0: FMI 3.0's
    logger has no format) and a category declared in <LogCategories> (both FMUs declare the same)."""
    declared = {c.name if hasattr(c, "name") else c for c in (model_description.logCategories or [])}
    s = make_slave()
    s.initialize()
    s.set_real(["vehicle.mass"], [NAN])  # an error with a message
    s.do_step(0.0, 0.1)
    s.reset()
    s.initialize({"initial.altitude": 100.0, "initial.flight_path_angle": -0.5})
    s.do_step(0.0, 0.1)  # the impact: events and a warning
    bad = make_slave(guid="wrong")  # logged from fmi2Instantiate
    records = s.log + bad.log
    assert records, "nothing was logged"
    if fmi_version == "2.0":
        assert all(r.fmt == "%s" for r in records), [r.fmt for r in records if r.fmt != "%s"]
    undeclared = {r.category for r in records} - declared
    assert not undeclared, f"categories not in <LogCategories>: {undeclared} (declared: {declared})"


def test_status_queries_that_cannot_be_answered_return_discard(make_slave, fmi_version):
    fmi2_only(fmi_version, "fmi2Get*Status")
    """FMI 2.0 CS (fmi2GetXXXStatus): a slave that cannot provide the status returns fmi2Discard.
    fmi2GetStatus and fmi2GetStringStatus are defined only after fmi2Pending (never returned),
    FMI 2.0 defines no Integer status, and only fmi2LastSuccessfulTime / fmi2Terminated have Real /
    Boolean values; each such query is fmi2Discard with a logged reason. The answered kinds work;
    before any step (instantiated) every status query is an illegal call (fmi2Error), and a NULL
    value pointer is an error."""
    from ctypes import POINTER, byref, c_char_p

    def ptr():
        return {"fmi2GetStatus": byref(c_int(0)), "fmi2GetIntegerStatus": byref(c_int(0)),
                "fmi2GetStringStatus": byref(c_char_p())}

    for fn, arg in ptr().items():
        early = make_slave()
        st = early.raw(fn)(early.component, fmi2DoStepStatus, arg)
        assert st == ERROR, f"{fn} before any step gave {status_name(st)}"
        early.assert_logged(ERROR, fn, "not allowed in state Instantiated")
    slave = make_slave()
    slave.initialize({})
    assert slave.do_step(0.0, 0.01) in (OK, WARNING)
    n = len(slave.log)
    for fn, arg in ptr().items():
        for kind in (fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated):
            st = slave.raw(fn)(slave.component, kind, arg)
            assert st == DISCARD, f"{fn}(kind {kind}) gave {status_name(st)}"
    assert len(slave.log) > n and all(r.status == DISCARD for r in slave.log[n:])
    slave.assert_logged(DISCARD, "fmi2GetIntegerStatus", "status not available")
    for kind in (fmi2DoStepStatus, fmi2PendingStatus, fmi2Terminated):
        st, _ = slave.get_real_status(kind)
        assert st == DISCARD, f"fmi2GetRealStatus(kind {kind}) gave {status_name(st)}"
    for kind in (fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime):
        st, _ = slave.get_boolean_status(kind)
        assert st == DISCARD, f"fmi2GetBooleanStatus(kind {kind}) gave {status_name(st)}"
    st, t = slave.get_real_status(fmi2LastSuccessfulTime)
    assert st == OK and t == 0.01
    st, term = slave.get_boolean_status(fmi2Terminated)
    assert st == OK and not term
    null = POINTER(c_int)()
    assert slave.raw("fmi2GetIntegerStatus")(slave.component, fmi2DoStepStatus, null) == ERROR
    slave.assert_logged(ERROR, "fmi2GetIntegerStatus", "value is NULL")
