"""The FMI 3.0 Co-Simulation FMU (``target/fmu/HyperSpin-fmi3.fmu``) against the FMI 2.0 one.

Both FMUs are built from the same Rust core (``fmi-glue``'s instance core and the same model); only
the C ABI differs (``fmi-glue/src/fmi2.rs``, ``fmi-glue/src/fmi3.rs``).  So:

* fmpy's ``validate_fmu`` and the FMU Manipulation Toolbox's check find nothing wrong with the FMI 3.0 FMU;
* the importer scenario of ``test_importers.py`` (§7.3 configuration at 10 000 rad/s, 0 to 2 s,
  communication step 0.01 s) run by fmpy through each FMU gives the same value of every Float64 output
  at every communication point to 1e-12 relative (issue 14: "same core, so they should agree to
  rounding"; fmpy computes the communication points the same way for both versions);
* the misuse rules are the FMI 2.0 ones, with FMI 3.0 names in the messages.

The FMI 3.0 FMU is ``$HYPERSPIN_FMU3``, else ``HyperSpin-fmi3.fmu`` beside the FMI 2.0 FMU under test.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from hyperspin_validation.configs import THESIS_7_3_AT_10000
from hyperspin_validation.fmu import coerce_start_values

STOP_TIME = 2.0
STEP = 0.01
# Issue 14 (FMI 3.0 validation): the same core gives the FMI 2.0 results "to 1e-12 (same core, so
# they should agree to rounding)". Criterion per output: |a - b| <= RTOL * max(|b|, peak of |b|).
RTOL = 1e-12


@pytest.fixture(scope="module")
def fmu3_path(fmu_path) -> Path:
    path = Path(os.environ.get("HYPERSPIN_FMU3") or fmu_path.with_name(fmu_path.stem + "-fmi3.fmu"))
    if not path.exists():
        pytest.fail(f"FMI 3.0 FMU not found: {path} (build it with ./fmu-build build)", pytrace=False)
    return path


@pytest.fixture(scope="module")
def md3(fmu3_path):
    return fmpy.read_model_description(str(fmu3_path))


@pytest.fixture(scope="module")
def unzipped3(fmu3_path, tmp_path_factory) -> str:
    return fmpy.extract(str(fmu3_path), unzipdir=str(tmp_path_factory.mktemp("HyperSpin_fmi3")))


def test_validate_fmu_reports_nothing(fmu3_path):
    assert validate_fmu(str(fmu3_path)) == []


def test_fmutool_check_reports_compliant(fmu3_path, tmp_path):
    """The FMU Manipulation Toolbox's FMI 3.0 conformity and semantic checks (as
    test_fmu_compliance.py does for the FMI 2.0 FMU)."""
    fmu = tmp_path / fmu3_path.name
    shutil.copy(fmu3_path, fmu)
    exe = Path(sys.executable).with_name("fmutool")
    cmd = [str(exe)] if exe.exists() else [shutil.which("fmutool") or "fmutool"]
    proc = subprocess.run(cmd + ["-input", str(fmu), "-check"], capture_output=True, text=True,
                          timeout=300, cwd=tmp_path)
    out = re.sub(r"\x1b\[[0-9;]*m", "", proc.stdout + proc.stderr)
    report = f"exit code {proc.returncode}; output:\n{out}"
    assert proc.returncode == 0, report
    assert "This FMU seems to be compliant with FMI-3.0" in out, report
    assert "No semantic error against the FMI-3 standard" in out, report
    assert [ln for ln in out.splitlines() if re.match(r"\s*(ERROR|CRITICAL)\b", ln)] == [], report


def test_same_variables_value_references_and_units(model_description, md3, fmu3_path):
    """The same table drives both descriptions: names, value references, causality, variability,
    units and starts agree; Real is Float64, Integer is Int32."""
    fmi3_type = {"Real": "Float64", "Integer": "Int32"}
    v3 = {v.name: v for v in md3.modelVariables}
    assert md3.fmiVersion == "3.0"
    assert md3.guid == model_description.guid, "the instantiation token is the FMI 2.0 GUID"
    scalars3 = [v.name for v in md3.modelVariables if not v.dimensions]
    assert scalars3 == [v.name for v in model_description.modelVariables]
    for v in model_description.modelVariables:
        w = v3[v.name]
        assert w.valueReference == v.valueReference, v.name
        assert w.type == fmi3_type.get(v.type, v.type), v.name
        assert (w.causality, w.variability) == (v.causality, v.variability), v.name
        assert (w.unit, w.displayUnit) == (v.unit, v.displayUnit), v.name
        assert str(w.start) == str(v.start), v.name
    with zipfile.ZipFile(fmu3_path) as z:
        cs = ET.fromstring(z.read("modelDescription.xml")).find("CoSimulation").attrib
    for flag in ("canGetAndSetFMUState", "canSerializeFMUState", "mightReturnEarlyFromDoStep",
                 "canHandleVariableCommunicationStepSize"):
        assert cs.get(flag) == "true", flag
    assert [c.name for c in md3.logCategories] == [c.name for c in model_description.logCategories]


def _run(fmu: Path, params: dict, outputs: list[str]) -> np.ndarray:
    return fmpy.simulate_fmu(
        str(fmu),
        fmi_type="CoSimulation",
        start_time=0.0,
        stop_time=STOP_TIME,
        output_interval=STEP,  # the communication step in CS mode
        output=outputs,
        start_values=params,
    )


def test_fmi3_gives_the_fmi2_results(fmu_path, fmu3_path, model_description, md3, real_outputs):
    outputs3 = [
        v.name for v in md3.modelVariables if v.causality == "output" and v.type == "Float64" and not v.dimensions
    ]
    assert outputs3 == real_outputs, "every FMI 2.0 Real output is an FMI 3.0 Float64 output"
    params = coerce_start_values(model_description, THESIS_7_3_AT_10000)
    r2 = _run(fmu_path, params, real_outputs)
    r3 = _run(fmu3_path, params, real_outputs)
    assert len(r2) == len(r3) == round(STOP_TIME / STEP) + 1
    assert np.array_equal(r2["time"], r3["time"])
    worst = []
    for name in real_outputs:
        a, b = np.asarray(r3[name]), np.asarray(r2[name])
        assert np.all(np.isfinite(a)) and np.all(np.isfinite(b)), name
        allowed = RTOL * np.maximum(np.abs(b), np.max(np.abs(b)))
        err = np.abs(a - b)
        if np.any(err > allowed):
            i = int(np.argmax(err - allowed))
            worst.append(f"{name} at t={r2['time'][i]:.2f}: fmi3={a[i]!r} fmi2={b[i]!r}")
    assert not worst, "FMI 3.0 differs from FMI 2.0:\n" + "\n".join(worst)


# ------------------------------------------------------------------------------------ misuse


class Logged:
    """An FMI 3.0 logger that keeps (status, category, message)."""

    def __init__(self):
        self.records: list[tuple[int, str, str]] = []

    def __call__(self, env, status, category, message):
        self.records.append((status, category.decode(), message.decode()))

    def errors(self) -> str:
        return "\n".join(m for s, c, m in self.records if s >= 3)

    def categories(self) -> set[str]:
        return {c for _, c, _ in self.records}


def _slave(md3, unzipped3, log: Logged, **kwargs) -> FMU3Slave:
    s = FMU3Slave(guid=md3.guid, unzipDirectory=unzipped3,
                  modelIdentifier=md3.coSimulation.modelIdentifier, instanceName="misuse")
    s.instantiate(logMessage=log, **kwargs)
    return s


def _vr(md3, name: str) -> int:
    return next(v.valueReference for v in md3.modelVariables if v.name == name)


def test_step_before_initialization_is_an_error_with_its_reason(md3, unzipped3):
    log = Logged()
    s = _slave(md3, unzipped3, log)
    with pytest.raises(FMICallException):
        s.doStep(0.0, STEP)
    assert "fmi3DoStep: illegal call sequence: fmi3DoStep is not allowed in state Instantiated" in log.errors()
    assert log.categories() <= {c.name for c in md3.logCategories}
    s.freeInstance()


def test_bad_value_names_the_variable_and_the_range(md3, unzipped3):
    log = Logged()
    s = _slave(md3, unzipped3, log)
    vr = _vr(md3, "vehicle.mass")
    with pytest.raises(FMICallException):
        s.setFloat64([vr], [-1.0])
    assert "fmi3SetFloat64: vehicle.mass = -1" in log.errors(), log.errors()
    s.reset()
    # An Enumeration is read and written with the Int64 functions (FMI 3.0).
    with pytest.raises(FMICallException):
        s.setInt32([_vr(md3, "environment.atmosphere")], [1])
    assert "is an Enumeration: read and write it with fmi3GetInt64/fmi3SetInt64" in log.errors()
    s.reset()
    with pytest.raises(FMICallException):
        s.setInt64([_vr(md3, "environment.atmosphere")], [99])
    assert "environment.atmosphere = 99: unknown value" in log.errors(), log.errors()
    s.reset()
    with pytest.raises(FMICallException):
        s.setInt64([_vr(md3, "vehicle.mass")], [1])
    assert "fmi3SetInt64: unknown Int64 (Enumeration) value reference" in log.errors(), log.errors()
    s.freeInstance()


def test_fixed_parameter_after_initialization_and_wrong_time(md3, unzipped3):
    log = Logged()
    s = _slave(md3, unzipped3, log)
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    with pytest.raises(FMICallException):
        s.setFloat64([_vr(md3, "vehicle.mass")], [10.0])
    assert "vehicle.mass (fixed parameter) cannot be set in state StepMode" in log.errors()
    s.reset()
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    with pytest.raises(FMICallException):
        s.doStep(1.0, STEP)
    assert "currentCommunicationPoint = 1 s does not match the FMU time 0 s" in log.errors()
    s.freeInstance()


def test_unsupported_interfaces_are_refused_with_a_message(md3, unzipped3):
    log = Logged()
    s = _slave(md3, unzipped3, log)
    with pytest.raises(FMICallException):
        s.enterEventMode()
    assert "fmi3EnterEventMode: not supported: hasEventMode is false" in log.errors()
    s.freeInstance()
    log = Logged()
    with pytest.raises(Exception, match="Failed to instantiate"):
        _slave(md3, unzipped3, log, eventModeUsed=True)
    assert "eventModeUsed = true" in log.errors()


def test_fmu_state_round_trip_and_serialization(md3, unzipped3):
    """Get, serialize, deserialize and restore an FMU state: the continued run repeats exactly."""
    log = Logged()
    s = _slave(md3, unzipped3, log)
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    outs = [
        v.valueReference
        for v in md3.modelVariables
        if v.causality == "output" and v.type == "Float64" and not v.dimensions
    ]
    s.doStep(0.0, STEP)
    state = s.getFMUState()
    blob = s.serializeFMUState(state)
    s.doStep(STEP, STEP)
    first = s.getFloat64(outs)
    restored = s.deserializeFMUState(blob)
    s.setFMUState(restored)
    s.doStep(STEP, STEP)
    assert s.getFloat64(outs) == first
    s.freeFMUState(state)
    s.freeFMUState(restored)
    s.terminate()
    s.freeInstance()


# The FMI 3.0 array outputs (fmi_glue ArrayVariable): each is its scalar elements, in order.
ARRAYS = {
    "position.ecef": ["position.ecef_x", "position.ecef_y", "position.ecef_z"],
    "attitude.q": ["attitude.q_w", "attitude.q_x", "attitude.q_y", "attitude.q_z"],
    "rates.body": ["rates.p", "rates.q", "rates.r"],
    "aero.force": ["aero.force_x", "aero.force_y", "aero.force_z"],
}


def test_array_outputs_are_their_elements(md3, unzipped3):
    """Every array output is a Float64 output with a Dimension of its element count and the unit of
    its elements; fmi3GetFloat64 of arrays mixed with scalars gives the elements' values in order;
    a wrong nValues and a set of an array are errors that name them."""
    by_name = {v.name: v for v in md3.modelVariables}
    arrays = [v for v in md3.modelVariables if v.dimensions]
    assert len(arrays) == 12, [v.name for v in arrays]
    for name, elements in ARRAYS.items():
        a = by_name[name]
        assert (a.type, a.causality, a.variability) == ("Float64", "output", "continuous"), name
        assert [int(d.start) for d in a.dimensions] == [len(elements)], name
        assert a.unit == by_name[elements[0]].unit, name
    log = Logged()
    s = _slave(md3, unzipped3, log)
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    t = 0.0
    for _ in range(3):
        s.doStep(t, STEP)
        t += STEP
        names = ["position.altitude", *ARRAYS, "velocity.airspeed"]
        vrs = [by_name[n].valueReference for n in names]
        flat = ["position.altitude", *(e for es in ARRAYS.values() for e in es), "velocity.airspeed"]
        got = s.getFloat64(vrs, nValues=len(flat))
        assert got == s.getFloat64([by_name[n].valueReference for n in flat]), f"t = {t}"
    with pytest.raises(FMICallException):
        s.getFloat64([by_name["position.ecef"].valueReference], nValues=1)
    assert "nValues = 1 but the 1 value references hold 3 values (position.ecef has 3" in log.errors(), log.errors()
    s.reset()
    with pytest.raises(FMICallException):
        s.setFloat64([by_name["aero.force"].valueReference], [1.0, 2.0, 3.0])
    assert "fmi3SetFloat64: aero.force (value reference" in log.errors(), log.errors()
    s.freeInstance()


IMPACT = {"initial.altitude": 50.0, "initial.flight_path_angle": -1.2}  # m, rad: down at once


def test_step_reaching_the_ground_returns_early_with_the_impact_time(fmu_path, model_description, md3,
                                                                     unzipped3, tmp_path):
    """A 1 s step that reaches the ground: with earlyReturnAllowed fmi3OK, earlyReturn and
    terminateSimulation true and lastSuccessfulTime the impact time; without it fmi3Discard with the
    same time. The time is fmi2LastSuccessfulTime of the FMI 2.0 FMU (same core: exactly equal)."""
    from fmpy.fmi2 import FMU2Slave, fmi2LastSuccessfulTime

    times = {}
    for allowed in (True, False):
        log = Logged()
        s = _slave(md3, unzipped3, log, earlyReturnAllowed=allowed)
        s.setFloat64([_vr(md3, n) for n in IMPACT], list(IMPACT.values()))
        s.enterInitializationMode(startTime=0.0)
        s.exitInitializationMode()
        if allowed:
            event, terminate, early, t_last = s.doStep(0.0, 1.0)
            assert (event, terminate, early) == (False, True, True)
            assert "early return" in "\n".join(m for _, _, m in log.records)
        else:
            with pytest.raises(FMICallException, match="discard"):
                s.doStep(0.0, 1.0)
            t_last = None
            assert "fmi3DoStep: ground impact at t = " in "\n".join(m for st, _, m in log.records if st == 2)
        [alt] = s.getFloat64([_vr(md3, "position.altitude")])
        assert abs(alt) < 1e-6, f"altitude at the returned time: {alt} m"
        s.terminate()
        s.freeInstance()
        times[allowed] = t_last
    assert 0.0 < times[True] < 1.0

    unzipped2 = fmpy.extract(str(fmu_path), unzipdir=str(tmp_path / "fmi2"))
    s2 = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipped2,
                   modelIdentifier=model_description.coSimulation.modelIdentifier, instanceName="impact")
    s2.instantiate()
    s2.setReal([_vr(md3, n) for n in IMPACT], list(IMPACT.values()))
    s2.setupExperiment(startTime=0.0)
    s2.enterInitializationMode()
    s2.exitInitializationMode()
    with pytest.raises(FMICallException):
        s2.doStep(0.0, 1.0)
    assert s2.getRealStatus(fmi2LastSuccessfulTime) == times[True]
    s2.terminate()
    s2.freeInstance()
