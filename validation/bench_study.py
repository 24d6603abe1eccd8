#!/usr/bin/env python3
"""Sweep throughput of the study tool (hyperspin_validation.study): samples per second,
sequential (--workers 1) vs the local process pool (one worker per core), and with --dask a
real 2-worker Dask cluster on 127.0.0.1 (study.local_dask_cluster), on the same samples.

The default sweep is the default case with the initial roll rate varied over N values (each run
--stop-time seconds at --interval communication steps); --study FILE runs a study definition
instead (e.g. validation/studies/dispersion_7_3.toml, its first --configs samples).

Every timed run starts cold, in a process of its own that has not loaded the FMU's library: a
fresh client process for each run, and for Dask a fresh cluster for each run. So no executor
inherits another's tables (the FMU keeps a process-wide table cache, and a process keeps the
library loaded once it has had an instance), and each pays its own one-time costs: the cone
table and the per-sample pressure tables, and for Dask the workers' imports. The FMU is
extracted beforehand (page cache). Pool timings include starting the pool (forked workers);
Dask timings exclude starting the cluster but include the client connection and the package
upload. Efficiency = rate / (workers × the rate of the one-core sequential run), the
like-for-like baseline of pinned workers (each pool or Dask worker runs on a core of its own;
the "all cores" row is the unpinned sequential run, whose table builds use every core). Prints
one table for validation/BENCHMARKS.md.

    python validation/bench_study.py [--configs 16] [--stop-time 60] [--interval 0.01] [--repeat 3]
        [--study FILE] [--dask]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time

import numpy as np

from hyperspin_validation import study
from hyperspin_validation.fmu import prepared
from hyperspin_validation.paths import FmuNotFound, fmu_path


def _sweep(args):
    if args.study:
        sweep = study.load_study(args.study)
        samples = study.expand_samples(sweep)[:args.configs]
        what = f"{len(samples)} samples of {sweep.get('name', args.study)}, {sweep.get('stop_time')} s each"
    else:
        sweep = {"name": "bench", "stop_time": args.stop_time, "output_interval": args.interval}
        samples = [{"initial.roll_rate": float(x)} for x in np.linspace(15000.0, 19000.0, args.configs)]
        what = f"{len(samples)} configurations of the default case, {args.stop_time:g} s each"
    return sweep, samples, what


def _child(args) -> int:
    """One timed run in this (fresh) process; prints {"wall_s": ..., "metrics": [...]}."""
    sweep, samples, _ = _sweep(args)
    fmu = fmu_path(args.fmu)
    prepared(fmu)  # extraction and model description: not part of the measurement
    if args.child == "one-core":
        with study.pinned_to_one_core():
            t0 = time.perf_counter()
            res = study.run_samples(sweep, samples, fmu=fmu, workers=1, progress=False)
    else:
        workers = {"all-cores": 1, "pool": args.workers}.get(args.child)
        t0 = time.perf_counter()
        res = study.run_samples(sweep, samples, fmu=fmu, workers=workers, progress=False,
                                scheduler=args.scheduler)
    wall = time.perf_counter() - t0
    print(json.dumps({"wall_s": wall, "metrics": [r["metrics"] for r in res]}, default=repr))
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--configs", type=int, default=16)
    ap.add_argument("--stop-time", type=float, default=60.0)
    ap.add_argument("--interval", type=float, default=0.01)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--workers", type=int, default=None, help="pool size (default: one per core)")
    ap.add_argument("--fmu", default=None, help="FMU (default $HYPERSPIN_FMU, else target/fmu/HyperSpin.fmu)")
    ap.add_argument("--study", default=None, help="study definition to time (default: a spin sweep of the default case)")
    ap.add_argument("--dask", action="store_true", help="also time a 2-worker Dask cluster on 127.0.0.1")
    ap.add_argument("--child", default=None, help=argparse.SUPPRESS)
    ap.add_argument("--scheduler", default=None, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    try:
        fmu = fmu_path(args.fmu)
    except FmuNotFound as exc:
        raise SystemExit(str(exc)) from None
    args.workers = args.workers or study.default_workers()
    if args.child:
        return _child(args)
    _, samples, what = _sweep(args)
    common = [sys.executable, __file__, "--configs", str(args.configs), "--stop-time", str(args.stop_time),
              "--interval", str(args.interval), "--workers", str(args.workers), "--fmu", str(fmu)]
    if args.study:
        common += ["--study", args.study]

    def cold_run(child, scheduler=None):
        cmd = common + ["--child", child] + (["--scheduler", scheduler] if scheduler else [])
        out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
        return json.loads(out.strip().splitlines()[-1])

    executors = [("sequential, one core", 1, "one-core"), ("sequential, all cores", 1, "all-cores"),
                 (f"process pool ({args.workers} workers, pinned)", args.workers, "pool")]
    if args.dask:
        executors.append(("Dask cluster (2 worker processes, pinned)", 2, "dask"))
    times = {label: [] for label, _, _ in executors}
    finals = {}
    # Interleaved rounds: each round runs every executor once, so slow phases of this shared
    # machine fall on all of them.
    for _ in range(args.repeat):
        for label, _, child in executors:
            if child == "dask":
                with study.local_dask_cluster(2) as address:
                    r = cold_run("dask", address)
            else:
                r = cold_run(child)
            times[label].append(r["wall_s"])
            # Compared as JSON text, so that NaN metrics (a failed sample) compare equal.
            finals[label] = json.dumps(r["metrics"], sort_keys=True)
    labels = list(times)
    same = all(finals[label] == finals[labels[0]] for label in labels)
    print(f"study throughput: {what}, median of {args.repeat} cold runs")
    print("| executor | wall time (median) | samples/s | efficiency | min wall time |")
    print("|---|---|---|---|---|")
    seq = len(samples) / statistics.median(times[labels[0]])
    for label, w, _ in executors:
        med = statistics.median(times[label])
        rate = len(samples) / med
        print(f"| {label} | {med:.3f} s | {rate:.3f} | {100 * rate / (w * seq):.0f} % | {min(times[label]):.3f} s |")
    print(f"metrics identical across executors: {same}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
