"""Configuration studies over the HyperSpin FMU: grid sweeps and seeded Monte Carlo.

Each sample is one FMU run (one FMU instance stepped through fmpy's FMU2Slave at a uniform
communication step; the FMU's log is collected per sample, nothing is printed over the
progress bar) that is reduced to summary metrics. The results go to Parquet (default) or CSV,
with a plot next to them.

    validation/.venv/bin/python validation/study.py path/to/study.toml [--out results.parquet]
        [--workers N] [--scheduler tcp://host:8786] [--fmu F] [--no-plot] [--quiet]

(or ``python -m hyperspin_validation.study ...``; the default output is
validation/out/<name>.parquet). Example study definitions: validation/studies/.

Executors (the study definition and the results do not change between them, bit for bit):
* default: a local ``concurrent.futures.ProcessPoolExecutor`` with one worker per core, each pinned
  to a core of its own (its FMU then builds its aerodynamic tables on that core only);
* ``--workers 1``: sequential, in this process;
* ``--scheduler ADDRESS``: a Dask ``distributed`` cluster (``dask scheduler`` and ``dask worker``
  commands of the venv). The workers must see the FMU at the same path (shared file system) and
  have the pinned requirements; the hyperspin_validation package is uploaded to them as a zip
  archive so that they run the same code.

Result files carry their provenance (``metadata``): the study definition as JSON, the Monte
Carlo seed, the FMU's file name, GUID, version and SHA-256, the tool's version, the executor and
the time of the run — in the Parquet schema metadata (``read_results`` returns it), or in
``<out>.meta.json`` beside a CSV.

Study definition (TOML, JSON, or the same structure as a Python dict for ``run_study``)::

    name = "spin_alpha"            # optional
    stop_time = 2.0                # s
    output_interval = 0.01         # s, also the communication step
    fmu = "../target/fmu/HyperSpin.fmu"  # optional; relative to this file's directory

    [fixed]                        # start values for every sample
    "aero.model" = 1

    [grid]                         # full factorial over these values
    "initial.roll_rate" = [1000.0, 17000.0]
    "initial.angle_of_attack" = { linspace = [0.0, 0.0349066, 3] }   # also geomspace = [a, b, n]

    [monte_carlo]                  # seeded; combined with every grid point if both are given
    samples = 100
    seed = 1
    [monte_carlo.parameters]
    "vehicle.cg_to_length" = { dist = "normal", mean = 0.6, std = 0.01 }
    "initial.roll_rate" = { dist = "uniform", low = 0.0, high = 20000.0 }
    # also: { dist = "loguniform", low, high }, { dist = "choice", values = [...] }

Metrics per sample (outputs that the FMU does not have are skipped, so are their metrics):
``max_alpha_total`` (rad, attitude.alpha_total), ``impact`` (status.impact ever true),
``exit`` (final altitude > 100 km and climbing), ``outcome`` (impact | exit | flight),
``tumbled`` (status.tumbling), ``velocity_retained`` (V_end/V_0, velocity.airspeed),
``final_time``, ``final_altitude``, ``peak_q_convective`` (max thermal.q_convective),
``mass_lost`` (final thermal.mass_lost), ``min_stability_margin`` (min stability.margin over the
points where linear theory gives a finite margin; NaN where it never does — no sentinel values
reach the results), and ``error`` (empty, or the exception and the FMU's own error messages of a
failed run, whose metrics are then NaN). Per sample also ``warning_count`` and ``warnings`` (the
FMU's distinct warning messages) and ``wall_time_s`` (not a metric: it differs between runs).
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import contextlib
import csv
import itertools
import json
import math
import multiprocessing
import os
import sys
import tempfile
import time
import zipfile
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from .fmu import model_description, model_variables, simulate_schedule
from .paths import fmu_path, out_dir

EXIT_ALTITUDE_M = 100_000.0
#: |stability.margin| at or above this is the FMU's "no finite margin" value (see the FMU docs).
STABILITY_SENTINEL = 0.999e12

# (output variable, metric) pairs; metrics whose output is missing from the FMU are skipped.
BASE_OUTPUTS = ["position.altitude", "velocity.airspeed", "attitude.alpha_total",
                "status.impact", "status.tumbling", "velocity.down"]
OPTIONAL_OUTPUTS = {
    "thermal.q_convective": "peak_q_convective",
    "thermal.mass_lost": "mass_lost",
    "stability.margin": "min_stability_margin",
}
METRIC_NAMES = ["max_alpha_total", "impact", "exit", "outcome", "tumbled", "velocity_retained",
                "final_time", "final_altitude"]


# ---------------------------------------------------------------------------
# study definition
# ---------------------------------------------------------------------------

def load_study(path) -> Dict[str, Any]:
    """Read a study definition from a .toml or .json file. A relative ``fmu`` in the file is
    resolved against the file's directory here (a study file means the same wherever it is run
    from); see ``paths.fmu_path``."""
    path = Path(path)
    if path.suffix == ".toml":
        import tomllib
        with open(path, "rb") as f:
            study = tomllib.load(f)
    elif path.suffix == ".json":
        with open(path) as f:
            study = json.load(f)
    else:
        raise ValueError(f"{path}: study definition must be .toml or .json")
    if study.get("fmu"):
        study["fmu"] = str(fmu_path(study["fmu"], base=path.resolve().parent, must_exist=False))
    return study


def _grid_values(name: str, spec) -> List[Any]:
    if isinstance(spec, dict):
        if "values" in spec:
            return list(spec["values"])
        if "linspace" in spec:
            a, b, n = spec["linspace"]
            return [float(x) for x in np.linspace(a, b, int(n))]
        if "geomspace" in spec:
            a, b, n = spec["geomspace"]
            return [float(x) for x in np.geomspace(a, b, int(n))]
        raise ValueError(f"grid.{name}: expected a list, values, linspace or geomspace")
    if isinstance(spec, (list, tuple)):
        return list(spec)
    return [spec]


def _draw(name: str, spec: Dict[str, Any], rng: np.random.Generator, n: int) -> List[Any]:
    dist = spec.get("dist", "uniform")
    if dist == "uniform":
        return [float(x) for x in rng.uniform(spec["low"], spec["high"], n)]
    if dist == "normal":
        return [float(x) for x in rng.normal(spec["mean"], spec["std"], n)]
    if dist == "loguniform":
        lo, hi = math.log(spec["low"]), math.log(spec["high"])
        return [float(math.exp(x)) for x in rng.uniform(lo, hi, n)]
    if dist == "choice":
        values = list(spec["values"])
        return [values[int(i)] for i in rng.integers(0, len(values), n)]
    raise ValueError(f"monte_carlo.parameters.{name}: unknown dist {dist!r}")


def expand_samples(study: Dict[str, Any]) -> List[Dict[str, Any]]:
    """The parameter sets of a study, in a fixed order (grid in row-major order of the keys as
    written; Monte Carlo draws generated up front from the seed, parameter by parameter in the
    order written, so the samples do not depend on the executor)."""
    grid = study.get("grid", {}) or {}
    names = list(grid)
    grid_points = [dict(zip(names, combo))
                   for combo in itertools.product(*(_grid_values(k, grid[k]) for k in names))]
    mc = study.get("monte_carlo")
    if not mc:
        return grid_points
    n = int(mc.get("samples", 1))
    rng = np.random.default_rng(mc.get("seed", 0))
    params = mc.get("parameters", {}) or {}
    draws = {k: _draw(k, spec, rng, n) for k, spec in params.items()}
    mc_points = [{k: draws[k][i] for k in params} for i in range(n)]
    return [dict(g, **m) for g in grid_points for m in mc_points]


# ---------------------------------------------------------------------------
# one sample
# ---------------------------------------------------------------------------

def _outputs_for(fmu) -> List[str]:
    variables = model_variables(fmu)
    return [v for v in BASE_OUTPUTS + list(OPTIONAL_OUTPUTS) if v in variables]


def metric_names(fmu) -> List[str]:
    variables = model_variables(fmu)
    return METRIC_NAMES + [m for v, m in OPTIONAL_OUTPUTS.items() if v in variables] + ["error"]


def summarize(result: np.ndarray, outputs: Sequence[str]) -> Dict[str, Any]:
    """Summary metrics of one fmpy result array (see the module docs)."""
    have = set(outputs)
    t = result["time"]
    out: Dict[str, Any] = {"final_time": float(t[-1])}
    alt = result["position.altitude"]
    out["final_altitude"] = float(alt[-1])
    out["max_alpha_total"] = float(np.max(result["attitude.alpha_total"]))
    impact = bool(np.any(result["status.impact"])) if "status.impact" in have else bool(alt[-1] <= 0.0)
    if "velocity.down" in have:
        climbing = bool(result["velocity.down"][-1] < 0.0)
    else:
        climbing = len(alt) > 1 and bool(alt[-1] > alt[-2])
    leaving = bool(alt[-1] > EXIT_ALTITUDE_M and climbing)
    out["impact"] = impact
    out["exit"] = leaving
    out["outcome"] = "impact" if impact else ("exit" if leaving else "flight")
    out["tumbled"] = bool(np.any(result["status.tumbling"])) if "status.tumbling" in have else False
    v = result["velocity.airspeed"]
    out["velocity_retained"] = float(v[-1] / v[0]) if v[0] != 0 else math.nan
    for var, metric in OPTIONAL_OUTPUTS.items():
        if var in have:
            y = result[var]
            if metric == "peak_q_convective":
                out[metric] = float(np.max(y))
            elif metric == "mass_lost":
                out[metric] = float(y[-1])
            else:
                # The FMU's stability.margin is +-1e12 where linear theory has no finite margin
                # (no spin stabilises, or every spin does): undefined here, not a number.
                defined = y[np.abs(y) < STABILITY_SENTINEL]
                out[metric] = float(np.min(defined)) if defined.size else math.nan
    out["error"] = ""
    return {k: out[k] for k in METRIC_NAMES + [m for m in OPTIONAL_OUTPUTS.values() if m in out]
            + ["error"]}


def communication_points(stop_time: float, interval: float) -> np.ndarray:
    """0, h, 2h, ... up to ``stop_time`` (the last point is ``stop_time`` itself)."""
    n = max(1, int(round(stop_time / interval)))
    return np.linspace(0.0, stop_time, n + 1)


def _fmu_message(exc: Exception, log: Sequence[str]) -> str:
    """The error of a failed sample: the exception, then the FMU's own Error/Fatal messages
    (which name the variable, the value and the allowed range)."""
    msg = f"{type(exc).__name__}: {exc}"
    fmu = [line for line in log if line.startswith(("[Error]", "[Fatal]"))]
    if fmu:
        msg += " | FMU: " + " | ".join(dict.fromkeys(fmu))
    return msg.replace("\n", " ")


def run_sample(task: Dict[str, Any]) -> Dict[str, Any]:
    """Run one sample: ``task`` has keys index, fmu, start_values, stop_time, output_interval.

    Returns ``{"index", "params", "metrics", "warnings", "wall_time_s"}``. The FMU's log is
    collected (nothing is printed): ``warnings`` holds its distinct warning messages. A failing run
    is reported in ``metrics["error"]`` (the exception and the FMU's own error messages) with NaN
    metrics rather than raised, so one bad sample does not stop a study.
    """
    fmu = task["fmu"]
    t0 = time.perf_counter()
    outputs = _outputs_for(fmu)
    log: List[str] = []
    try:
        traj = simulate_schedule(fmu, task["start_values"], outputs,
                                 communication_points(task["stop_time"], task["output_interval"]),
                                 log=log)
        metrics = summarize(traj, outputs)
    except Exception as exc:  # noqa: BLE001 - reported per sample
        metrics = {m: math.nan for m in metric_names(fmu)}
        metrics["outcome"] = "error"
        metrics["error"] = _fmu_message(exc, log)
    warnings = list(dict.fromkeys(line for line in log if line.startswith("[Warning]")))
    return {"index": task["index"], "params": task["params"], "metrics": metrics,
            "warnings": warnings, "wall_time_s": time.perf_counter() - t0}


# ---------------------------------------------------------------------------
# executors
# ---------------------------------------------------------------------------

def progress_bar(total: int, label: str = "study", enabled: bool = True):
    """A tqdm progress bar on stderr (``update()``, ``close()``, a context manager)."""
    from tqdm import tqdm
    return tqdm(total=total, desc=label, unit="sample", file=sys.stderr, disable=not enabled)


def _cores() -> List[int]:
    """The cores this process may run on (empty where the platform cannot tell)."""
    return sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else []


def _pin_worker(counter, cores: Sequence[int]) -> None:
    """Pool initializer: pin this worker process to a core of its own (the k-th worker to
    ``cores[k]``). The FMU builds its aerodynamic tables on the cores its process may use
    (Rust's ``available_parallelism`` follows the affinity), so a pinned worker builds them on
    its own core instead of competing with the other workers for every core."""
    with counter.get_lock():
        k = counter.value
        counter.value += 1
    os.sched_setaffinity(0, {cores[k % len(cores)]})


@contextlib.contextmanager
def pinned_to_one_core():
    """Run the body with this process pinned to its first allowed core (the one-worker baseline
    of a throughput measurement that pins its workers); restores the affinity afterwards."""
    cores = _cores()
    if not cores:
        yield
        return
    os.sched_setaffinity(0, {cores[0]})
    try:
        yield
    finally:
        os.sched_setaffinity(0, set(cores))


def _run_local(tasks, workers: int, bar) -> List[Dict[str, Any]]:
    """Run the tasks here (one worker) or on a process pool; with no more workers than cores,
    each worker is pinned to a core of its own (``_pin_worker``)."""
    results = []
    if workers == 1:
        for task in tasks:
            results.append(run_sample(task))
            bar.update()
        return results
    cores = _cores()
    pin = {}
    if 1 < workers <= len(cores):
        pin = {"initializer": _pin_worker, "initargs": (multiprocessing.Value("i", 0), cores)}
    with cf.ProcessPoolExecutor(max_workers=workers, **pin) as ex:
        futures = [ex.submit(run_sample, task) for task in tasks]
        for fut in cf.as_completed(futures):
            results.append(fut.result())
            bar.update()
    return results


def _package_zip(directory: str) -> str:
    """hyperspin_validation as a zip archive (for Dask's upload_file)."""
    pkg = Path(__file__).resolve().parent
    archive = Path(directory) / "hyperspin_validation.zip"
    with zipfile.ZipFile(archive, "w") as z:
        for f in sorted(pkg.rglob("*.py")):
            z.write(f, Path("hyperspin_validation") / f.relative_to(pkg))
    return str(archive)


def _run_dask(tasks, scheduler: str, bar) -> List[Dict[str, Any]]:
    """Run the tasks on the Dask cluster at ``scheduler`` (imported only here). The workers
    must see the FMU at the same path; the package is uploaded to them so that they run the
    same code as this process."""
    from distributed import Client, as_completed

    with Client(scheduler) as client:
        with tempfile.TemporaryDirectory(prefix="hs_study_") as tmp:
            client.upload_file(_package_zip(tmp))
        futures = client.map(run_sample, tasks, pure=False)
        results = []
        for fut in as_completed(futures):
            results.append(fut.result())
            bar.update()
        return results


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def local_dask_cluster(workers: int = 2, directory=None, timeout_s: float = 120.0):
    """A real Dask cluster on 127.0.0.1 for tests and benchmarks: the ``dask scheduler`` command
    and ``workers`` ``dask worker`` processes (one thread each, no nanny, no statistical
    profiler, each pinned to a core of its own when there are enough) of this venv, as a user
    would start them on a cluster;
    yields the scheduler address and shuts them down on exit."""
    import subprocess

    from distributed import Client

    dask = str(Path(sys.executable).with_name("dask"))
    with tempfile.TemporaryDirectory(prefix="hs_dask_") as tmp:
        directory = Path(directory) if directory is not None else Path(tmp)
        port = _free_port()
        address = f"tcp://127.0.0.1:{port}"
        # Dask's statistical profiler samples every worker thread's stack every 10 ms, which
        # costs CPU-bound tasks like these samples several per cent; off here, as a user
        # would set it (distributed.worker.profile.enabled) on a cluster of simulations.
        env = dict(os.environ, DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED="False")
        quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL, "cwd": directory,
                 "env": env}
        procs = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", str(port),
                                   "--no-dashboard"], **quiet)]
        try:
            cores = _cores()
            for k in range(workers):
                # With no more workers than cores, each worker on a core of its own (as the
                # local pool pins its workers).
                pin = None
                if 1 < workers <= len(cores):
                    pin = (lambda core: lambda: os.sched_setaffinity(0, {core}))(cores[k])
                procs.append(subprocess.Popen(
                    [dask, "worker", address, "--nthreads", "1", "--nworkers", "1", "--no-nanny",
                     "--no-dashboard", "--host", "127.0.0.1", "--name", f"w{k}",
                     "--local-directory", str(directory / f"w{k}")], preexec_fn=pin, **quiet))
            with Client(address, timeout=60) as client:
                client.wait_for_workers(workers, timeout=timeout_s)
                if len(client.scheduler_info()["workers"]) != workers:
                    raise RuntimeError(f"Dask cluster at {address}: expected {workers} workers")
            yield address
        finally:
            for p in reversed(procs):
                p.terminate()
            for p in procs:
                try:
                    p.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    p.kill()


def default_workers() -> int:
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1))


def run_study(study: Dict[str, Any], fmu=None, workers: Optional[int] = None,
              scheduler: Optional[str] = None, progress: bool = True) -> List[Dict[str, Any]]:
    """Run every sample of ``study``; returns the per-sample records sorted by sample index."""
    return run_samples(study, expand_samples(study), fmu=fmu, workers=workers,
                       scheduler=scheduler, progress=progress)


def run_samples(study: Dict[str, Any], samples: Sequence[Dict[str, Any]], fmu=None,
                workers: Optional[int] = None, scheduler: Optional[str] = None,
                progress: bool = True) -> List[Dict[str, Any]]:
    """Run the listed parameter sets (each combined with the study's ``fixed`` values) with the
    study's stop time and step: ``run_study`` for an explicit list, which a grid (a full
    factorial) cannot express. Records sorted by sample index."""
    fmu = fmu_path(fmu if fmu is not None else study.get("fmu"))
    fixed = dict(study.get("fixed", {}) or {})
    variables = model_variables(fmu)
    names = set(fixed)
    for params in samples:
        names.update(params)
    for name in sorted(names):
        if name not in variables:
            raise KeyError(f"study names unknown FMU variable {name!r}")
    stop_time = float(study.get("stop_time", 1.0))
    interval = float(study.get("output_interval", 0.01))
    tasks = [{"index": i, "fmu": str(fmu), "params": params, "start_values": dict(fixed, **params),
              "stop_time": stop_time, "output_interval": interval}
             for i, params in enumerate(samples)]
    with progress_bar(len(tasks), study.get("name", "study"), progress) as bar:
        if scheduler:
            results = _run_dask(tasks, scheduler, bar)
        else:
            results = _run_local(tasks, workers or default_workers(), bar)
    return sorted(results, key=lambda r: r["index"])


# ---------------------------------------------------------------------------
# output
# ---------------------------------------------------------------------------

def _cell(x):
    if isinstance(x, bool):
        return int(x)
    if isinstance(x, float):
        return repr(x)
    return x


def table(results: List[Dict[str, Any]]):
    """(columns, rows) of the results: sample, the parameters, the metrics, the FMU's warnings
    (count and distinct messages joined by " | "), wall_time_s."""
    params = list(dict.fromkeys(k for r in results for k in r["params"]))
    metrics = list(dict.fromkeys(k for r in results for k in r["metrics"]))
    cols = ["sample"] + params + metrics + ["warning_count", "warnings", "wall_time_s"]
    rows = [[r["index"]] + [r["params"].get(k) for k in params]
            + [r["metrics"].get(k) for k in metrics]
            + [len(r.get("warnings", [])), " | ".join(r.get("warnings", [])), r["wall_time_s"]]
            for r in results]
    return cols, rows


def _software_version() -> str:
    try:
        from importlib.metadata import version
        return version("hyperspin-validation")
    except Exception:  # noqa: BLE001 - not installed as a distribution
        return "unknown"


def metadata(study: Dict[str, Any], fmu, executor: str) -> Dict[str, str]:
    """What a result file says about where it came from: the study definition (JSON), the
    Monte Carlo seed, the FMU (file name, GUID, version, generation tool, SHA-256), the tool's
    version, the executor and the UTC time of the run."""
    import datetime
    import hashlib

    md = model_description(fmu)
    path = Path(fmu)
    sha = hashlib.sha256(path.read_bytes()).hexdigest() if path.is_file() else ""
    mc = study.get("monte_carlo") or {}
    return {
        "study": json.dumps(study, sort_keys=True, default=str),
        "seed": json.dumps(mc.get("seed")) if mc else "null",
        "fmu_file": path.name,
        "fmu_guid": md.guid,
        "fmu_version": md.version or "",
        "fmu_generation_tool": md.generationTool or "",
        "fmu_sha256": sha,
        "hyperspin_validation_version": _software_version(),
        "executor": executor,
        "created_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
    }


def write_results(results: List[Dict[str, Any]], out, meta: Optional[Dict[str, str]] = None) -> Path:
    """Write the results: Parquet (``.parquet``, the metadata in the file's schema metadata) or
    CSV (``.csv``, floats written with repr so they read back exactly; the metadata in
    ``<out>.meta.json`` beside it)."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    cols, rows = table(results)
    meta = dict(meta or {})
    if out.suffix == ".parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq

        t = pa.table({c: [row[i] for row in rows] for i, c in enumerate(cols)})
        t = t.replace_schema_metadata({k.encode(): v.encode() for k, v in meta.items()})
        pq.write_table(t, out)
        return out
    if out.suffix != ".csv":
        raise ValueError(f"{out}: results go to .parquet or .csv")
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for row in rows:
            w.writerow([_cell(x) for x in row])
    if meta:
        out.with_suffix(".meta.json").write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n")
    return out


def read_results(path):
    """(rows as a list of dicts, metadata dict) of a Parquet result file."""
    import pyarrow.parquet as pq

    t = pq.read_table(path)
    meta = {k.decode(): v.decode() for k, v in (t.schema.metadata or {}).items()}
    return t.to_pylist(), meta


def plot_results(results: List[Dict[str, Any]], path) -> Optional[Path]:
    """One panel per swept parameter: max α_total (deg) against it, coloured by outcome; a
    second row with the minimum stability margin when the FMU provides it."""
    if not results:
        return None
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    params = [k for k in dict.fromkeys(k for r in results for k in r["params"])
              if all(isinstance(r["params"].get(k), (int, float)) for r in results)]
    if not params:
        return None
    rows = [("max_alpha_total", "max α_total (deg)", math.degrees)]
    if any("min_stability_margin" in r["metrics"] for r in results):
        rows.append(("min_stability_margin", "min stability margin", lambda x: x))
    colours = {"impact": "tab:red", "exit": "tab:green", "flight": "tab:blue", "error": "k"}
    fig, axes = plt.subplots(len(rows), len(params), figsize=(4.2 * len(params), 3.4 * len(rows)),
                             squeeze=False)
    for j, p in enumerate(params):
        for i, (metric, label, f) in enumerate(rows):
            ax = axes[i][j]
            for outcome, colour in colours.items():
                sel = [r for r in results if r["metrics"].get("outcome") == outcome]
                if sel:
                    ax.scatter([r["params"][p] for r in sel],
                               [f(r["metrics"].get(metric, math.nan)) for r in sel],
                               s=18, c=colour, label=outcome)
            ax.set_xlabel(p)
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study", help="study definition (.toml or .json)")
    ap.add_argument("--out", default=None, help="results file (.parquet, or .csv with a .meta.json "
                    "beside it); default validation/out/<study name>.parquet")
    ap.add_argument("--workers", type=int, default=None, help="local processes (default: one per core; 1 = sequential)")
    ap.add_argument("--scheduler", default=None, help="Dask distributed scheduler address, e.g. tcp://127.0.0.1:8786")
    ap.add_argument("--fmu", default=None, help="FMU (default: the study's 'fmu', else $HYPERSPIN_FMU, "
                    "else target/fmu/HyperSpin.fmu)")
    ap.add_argument("--no-plot", action="store_true")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    args = ap.parse_args(argv)
    study = load_study(args.study)
    name = study.get("name", Path(args.study).stem)
    out = Path(args.out) if args.out else out_dir() / f"{name}.parquet"
    fmu = fmu_path(args.fmu if args.fmu is not None else study.get("fmu"))
    workers = args.workers or default_workers()
    executor = f"dask {args.scheduler}" if args.scheduler else f"local, {workers} worker(s)"
    t0 = time.perf_counter()
    results = run_study(study, fmu=fmu, workers=workers, scheduler=args.scheduler,
                        progress=not args.quiet)
    wall = time.perf_counter() - t0
    path = write_results(results, out, metadata(study, fmu, executor))
    print(f"{len(results)} samples in {wall:.2f} s ({len(results) / wall:.2f} configurations/s) -> {path}")
    failed = [r for r in results if r["metrics"].get("error")]
    if failed:
        print(f"{len(failed)} samples failed, e.g. sample {failed[0]['index']}: {failed[0]['metrics']['error']}")
    warned = [r for r in results if r.get("warnings")]
    if warned:
        print(f"{len(warned)} samples logged FMU warnings (column 'warnings'), e.g. sample "
              f"{warned[0]['index']}: {warned[0]['warnings'][0]}")
    if not args.no_plot:
        png = plot_results(results, path.with_suffix(".png"))
        if png:
            print(f"plot -> {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
