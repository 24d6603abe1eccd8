"""Configuration-study tool (hyperspin_validation.study, CLI validation/study.py): study expansion,
and the process-pool executor giving exactly the same metrics as sequential runs (issue #5, "What
must be shown")."""

from __future__ import annotations

import csv
import json
import math
import subprocess
import sys

import fmpy

import pytest

from hyperspin_validation import study
from hyperspin_validation.configs import THESIS_7_3

SWEEP = {
    "name": "test_sweep",
    "stop_time": 2.0,
    "output_interval": 0.01,
    # The thesis's section 7.3 configuration, which HyperSpin finds dynamically stable above
    # about 7400 rad/s (linear theory at launch) and unstable at 1000 rad/s.
    "fixed": dict(THESIS_7_3),
    "grid": {
        "initial.roll_rate": [1000.0, 10000.0],
        "initial.angle_of_attack": [0.0, 0.0174533],
    },
}


def _same(a, b) -> bool:
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b and type(a) is type(b)


def test_grid_expansion_order_and_count():
    samples = study.expand_samples(SWEEP)
    assert len(samples) == 4
    assert samples[0] == {"initial.roll_rate": 1000.0, "initial.angle_of_attack": 0.0}
    assert samples[1] == {"initial.roll_rate": 1000.0, "initial.angle_of_attack": 0.0174533}
    assert samples[3] == {"initial.roll_rate": 10000.0, "initial.angle_of_attack": 0.0174533}
    lin = study.expand_samples({"grid": {"x": {"linspace": [0.0, 1.0, 5]}}})
    assert [s["x"] for s in lin] == [0.0, 0.25, 0.5, 0.75, 1.0]


def test_monte_carlo_is_seeded_and_combines_with_grid():
    mc = {"grid": {"g": [1, 2]},
          "monte_carlo": {"samples": 3, "seed": 7, "parameters": {
              "u": {"dist": "uniform", "low": 0.0, "high": 1.0},
              "n": {"dist": "normal", "mean": 5.0, "std": 0.1},
              "c": {"dist": "choice", "values": [10, 20]}}}}
    a, b = study.expand_samples(mc), study.expand_samples(mc)
    assert a == b and len(a) == 6
    assert [s["u"] for s in a[:3]] == [s["u"] for s in a[3:]]
    other = study.expand_samples({**mc, "monte_carlo": {**mc["monte_carlo"], "seed": 8}})
    assert [s["u"] for s in other] != [s["u"] for s in a]
    assert all(0.0 <= s["u"] <= 1.0 and s["c"] in (10, 20) for s in a)


def test_toml_definition(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text('stop_time = 2.0\n[fixed]\n"aero.model" = 1\n'
                    '[grid]\n"initial.roll_rate" = { geomspace = [1000.0, 100000.0, 3] }\n')
    s = study.load_study(path)
    assert s["fixed"] == {"aero.model": 1}
    assert [x["initial.roll_rate"] for x in study.expand_samples(s)] == pytest.approx([1e3, 1e4, 1e5])


def test_unknown_variable_is_rejected(fmu_path):
    with pytest.raises(KeyError, match="initial.rol_rate"):
        study.run_study({"grid": {"initial.rol_rate": [1.0]}}, fmu=fmu_path, workers=1, progress=False)


def test_process_pool_equals_sequential(fmu_path, tmp_path):
    seq = study.run_study(SWEEP, fmu=fmu_path, workers=1, progress=False)
    pool = study.run_study(SWEEP, fmu=fmu_path, workers=2, progress=False)
    assert [r["index"] for r in pool] == [0, 1, 2, 3]
    for a, b in zip(seq, pool):
        assert a["params"] == b["params"]
        assert not a["metrics"]["error"], a["metrics"]["error"]
        assert a["metrics"].keys() == b["metrics"].keys()
        for k in a["metrics"]:
            assert _same(a["metrics"][k], b["metrics"][k]), (k, a["metrics"][k], b["metrics"][k])
    # The sweep separates the configurations physically: slow spin tumbles, fast spin does not.
    by = {(r["params"]["initial.roll_rate"], r["params"]["initial.angle_of_attack"]): r["metrics"]
          for r in seq}
    assert by[(10000.0, 0.0174533)]["max_alpha_total"] < 0.1
    assert by[(10000.0, 0.0174533)]["max_alpha_total"] > 0.0174533 * 0.9
    assert by[(1000.0, 0.0174533)]["tumbled"]
    assert all(0.0 < m["velocity_retained"] < 1.0 for m in by.values())
    assert all(m["outcome"] == "flight" for m in by.values())
    # CSV round trip is exact (floats are written with repr); the metadata goes beside it.
    out = study.write_results(seq, tmp_path / "sweep.csv", {"fmu_guid": "g"})
    assert (tmp_path / "sweep.meta.json").read_text().count('"fmu_guid": "g"') == 1
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 4
    for r, row in zip(seq, rows):
        assert float(row["max_alpha_total"]) == r["metrics"]["max_alpha_total"]
        assert float(row["velocity_retained"]) == r["metrics"]["velocity_retained"]
        assert int(row["impact"]) == int(r["metrics"]["impact"])
    assert study.plot_results(seq, tmp_path / "sweep.png").exists()


def test_dask_is_imported_only_for_a_cluster():
    code = ("import sys, hyperspin_validation.study as s; "
            "sys.exit(int('distributed' in sys.modules or 'dask' in sys.modules))")
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


def test_errors_carry_the_fmu_message_and_warnings_are_collected(fmu_path, capfd):
    # Issue 12: the error column used to say only "fmi2SetReal failed with status 3", the FMU's
    # message (which names the variable and the range) went to the console.
    spec = {"name": "errors", "stop_time": 0.2, "output_interval": 0.01}
    bad, launch_high = study.run_samples(
        spec, [{"vehicle.mass": -1.0}, {"initial.altitude": 60000.0}], fmu=fmu_path, workers=1,
        progress=False)
    err = bad["metrics"]["error"]
    assert "status 3" in err and "vehicle.mass = -1" in err and "allowed [" in err, err
    assert bad["metrics"]["outcome"] == "error" and math.isnan(bad["metrics"]["max_alpha_total"])
    # A launch at 60 km leaves heating correlations' ranges at once: the warnings are in the
    # sample's record and nothing of the FMU's log reaches the console.
    assert launch_high["warnings"] and all(w.startswith("[Warning]") for w in launch_high["warnings"])
    out, errout = capfd.readouterr()
    assert "logStatus" not in out + errout
    # stability.margin is the sentinel -1e12 all along that flight (S_d outside (0, 2)): the
    # metric is undefined, not a number of size 1e12.
    assert math.isnan(launch_high["metrics"]["min_stability_margin"])


def test_parquet_results_carry_their_provenance(fmu_path, tmp_path):
    spec = {"name": "mc", "stop_time": 0.05, "output_interval": 0.01,
            "monte_carlo": {"samples": 3, "seed": 11, "parameters": {
                "initial.roll_rate": {"dist": "uniform", "low": 9000.0, "high": 12000.0}}}}
    res = study.run_study(spec, fmu=fmu_path, workers=1, progress=False)
    meta = study.metadata(spec, fmu_path, "local, 1 worker(s)")
    path = study.write_results(res, tmp_path / "mc.parquet", meta)
    rows, back = study.read_results(path)
    assert back == meta
    assert back["fmu_guid"] == fmpy.read_model_description(str(fmu_path)).guid
    assert json.loads(back["study"]) == spec and back["seed"] == "11"
    assert len(back["fmu_sha256"]) == 64
    assert [r["initial.roll_rate"] for r in rows] == [r["params"]["initial.roll_rate"] for r in res]
    assert [r["max_alpha_total"] for r in rows] == [r["metrics"]["max_alpha_total"] for r in res]


# In a fresh interpreter pinned to one core (as a pinned pool or Dask worker runs): load the
# FMU, instantiate it, free it (fmpy's freeInstance also unloads the library), then report
# whether the library is still mapped. The process-wide table cache lives in the library.
_STAYS_LOADED = r"""
import os, sys
os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
import fmpy
unzipdir = str(fmpy.extract(sys.argv[1], unzipdir=sys.argv[2]))
md = fmpy.read_model_description(unzipdir, validate=False)
if md.fmiVersion.startswith("3"):
    from fmpy.fmi3 import FMU3Slave as Slave
else:
    from fmpy.fmi2 import FMU2Slave as Slave
binary = md.coSimulation.modelIdentifier + ".so"
slave = Slave(guid=md.guid, unzipDirectory=unzipdir,
              modelIdentifier=md.coSimulation.modelIdentifier, instanceName="pin")
slave.instantiate()
slave.freeInstance()
with open("/proc/self/maps") as maps:
    print(sum(1 for line in maps if unzipdir in line and line.rstrip().endswith(binary)))
"""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc/self/maps")
@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
def test_the_library_stays_loaded_after_the_importer_unloads_it(fmu_path, tmp_path, version):
    """fmi_glue's keep_loaded (Model::KEEP_LOADED): after an importer's dlclose the library,
    and with it the process-wide aerodynamic table cache, stays in the process. Before it, a
    process on one core (no scoped thread ever registered a thread-local destructor) unloaded
    the library at every freeInstance, and every Dask sample rebuilt its cone table."""
    fmu = fmu_path if version == "fmi2" else fmu_path.with_name(fmu_path.stem + "-fmi3.fmu")
    if not fmu.exists():
        pytest.skip(f"{fmu} not built")
    out = subprocess.run([sys.executable, "-c", _STAYS_LOADED, str(fmu), str(tmp_path / "x")],
                         capture_output=True, text=True, timeout=120, check=True)
    assert int(out.stdout.strip().splitlines()[-1]) > 0, out.stdout + out.stderr


@pytest.fixture()
def dask_cluster(tmp_path):
    """A real Dask cluster on 127.0.0.1 (`dask scheduler` and two `dask worker` processes of this
    venv, study.local_dask_cluster); shut down afterwards."""
    with study.local_dask_cluster(2, tmp_path) as address:
        yield address


def test_a_dask_cluster_gives_the_local_results_bit_for_bit(fmu_path, dask_cluster):
    spec = {"name": "dask_mc", "stop_time": 0.3, "output_interval": 0.01,
            "fixed": dict(THESIS_7_3),
            "monte_carlo": {"samples": 4, "seed": 3, "parameters": {
                "initial.roll_rate": {"dist": "uniform", "low": 1000.0, "high": 12000.0},
                "vehicle.cg_to_length": {"dist": "normal", "mean": 0.6, "std": 0.01}}}}
    local = study.run_study(spec, fmu=fmu_path, workers=2, progress=False)
    cluster = study.run_study(spec, fmu=fmu_path, scheduler=dask_cluster, progress=False)
    assert [r["index"] for r in cluster] == [0, 1, 2, 3]
    for a, b in zip(local, cluster):
        assert a["params"] == b["params"]
        assert not a["metrics"]["error"], a["metrics"]["error"]
        assert a["metrics"].keys() == b["metrics"].keys()
        for k in a["metrics"]:
            assert _same(a["metrics"][k], b["metrics"][k]), (k, a["metrics"][k], b["metrics"][k])
        assert a["warnings"] == b["warnings"]


@pytest.mark.parametrize("name", ["spin_window", "dispersion_7_3"])
def test_example_studies_expand_against_the_fmu(name, repo_root, fmu_path):
    s = study.load_study(repo_root / "validation" / "studies" / f"{name}.toml")
    samples = study.expand_samples(s)
    variables = study.model_variables(fmu_path)
    assert samples and all(k in variables for p in samples for k in p)
    assert all(k in variables for k in s.get("fixed", {}))
