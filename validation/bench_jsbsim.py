#!/usr/bin/env python3
"""JSBSim comparison benchmark of linear-theory case A (issue 13, item 6): McCoy's .308
168-grain bullet at Mach 2.2 (docs/references.md §2; McCoy, *Modern Exterior Ballistics*, 1999,
ch. 10), 0.1 s sampled every 1e-4 s, α₀ = 1°, no gravity, constant air, speed and spin.

The criterion is the fast-mode damping rate σ_F fitted from the sampled yaw (the matrix-pencil
two-mode fit of validation/convergence.py, ``modes_of``) against the exact linear-theory root
(``linear_theory.epicyclic(**CASE_308)``), relative to |σ_F|: 0.1 % (``--tolerance``).

1. JSBSim (the ``jsbsim`` package, validation/requirements-bench.txt) flies the same model,
   written as an aircraft in validation/jsbsim/ (README there), on a ladder of fixed steps
   dt = 1e-4 s / n (``--ladder``) with its default integrators, all Adams–Bashforth 4 and all
   Adams–Bashforth 5 (``simulation/integrator/{rate,position}/{rotational,translational}``).
   For each setting the coarsest dt that reaches the tolerance (it and every finer dt of the
   ladder) is timed.
2. HyperSpin flies ``start_values(CASE_308)`` at its default solver tolerance through fmpy
   (``hyperspin_validation.fmu.simulate``, i.e. ``fmpy.simulate_fmu``; the FMU is extracted
   once, before timing) and through the crate API (``examples/case_a_timing.rs``, built with
   ``cargo build --release --example case_a_timing`` unless ``--no-build``, timed inside the
   example: the minimum of its ``--crate-rounds`` rounds). Its σ_F error is checked too.
3. The timed configurations run in interleaved rounds (``--rounds``, default 3; these machines
   are shared and noisy) and the table shows the minimum wall time of each. A wall time is the
   whole run a user pays for: JSBSim's FGFDMExec construction, model and reset-file loading
   and ``run_ic`` plus the stepping and sampling loop (the load share is shown); fmpy's
   ``simulate_fmu`` (instantiation, start values, initialisation, stepping, result recording);
   the crate's ``Simulator::new`` plus the 1000 ``step_to`` and ``outputs()`` calls.

Without the ``jsbsim`` package the script prints why and exits with status 0 (skipped).

    validation/.venv/bin/pip install -r validation/requirements-bench.txt   # once
    validation/.venv/bin/python validation/bench_jsbsim.py [--fmu PATH] [--rounds 3]
        [--ladder 2,5,8,...] [--tolerance 1e-3] [--no-build] [--no-side]
"""

from __future__ import annotations

import argparse
import contextlib
import io
import math
import re
import subprocess
import sys
from pathlib import Path
from typing import Callable, Dict, List, Optional, Tuple

import numpy as np

from convergence import modes_of
from hyperspin_validation import jsbsim_case
from hyperspin_validation.fmu import simulate
from hyperspin_validation.frames import YAW_OUTPUTS
from hyperspin_validation.linear_theory import CASE_308, epicyclic, start_values
from hyperspin_validation.paths import REPO_ROOT, display_path, fmu_path
from hyperspin_validation.report import md_table

STOP_S = 0.1
OUTPUT_INTERVAL_S = 1e-4
TOLERANCE = 1e-3
#: JSBSim steps per output interval: dt = 1e-4 s / n.
LADDER = (2, 5, 8, 10, 12, 14, 16, 18, 20, 25, 32, 50, 100)
EXAMPLE = "case_a_timing"
#: Side measurement of the crate run (not case A as specified): the heating and ablation models,
#: which do not act on the yaw of this case, switched off.
SIDE_SET = "thermal.ablation=0"


def mode_errors(result, exact: complex) -> Tuple[float, float]:
    """(|Δσ_F| / |σ_F|, |Δω_F| / ω_F) of the fast mode fitted from ``result``; NaN if the run
    diverged or the fit fails."""
    try:
        for name in YAW_OUTPUTS:
            if not np.all(np.isfinite(np.asarray(result[name], dtype=float))):
                return math.nan, math.nan
        fast = modes_of(result)[0]
    except (np.linalg.LinAlgError, ValueError):
        return math.nan, math.nan
    if not (math.isfinite(fast.real) and math.isfinite(fast.imag)):
        return math.nan, math.nan
    return abs(fast.real - exact.real) / abs(exact.real), abs(fast.imag - exact.imag) / abs(exact.imag)


def passes(err: float, tol: float) -> bool:
    return math.isfinite(err) and err <= tol


def coarsest_passing(ladder: List[int], errs: Dict[int, float], tol: float) -> Optional[int]:
    """The smallest n (coarsest dt) whose run and every finer run of the ladder pass."""
    best = None
    for n in sorted(ladder, reverse=True):
        if not passes(errs[n], tol):
            break
        best = n
    return best


def fmt_err(x: float) -> str:
    return "diverged" if not math.isfinite(x) else f"{100 * x:.3g} %"


def fmt_ms(x: Optional[float]) -> str:
    return "—" if x is None else f"{1e3 * x:.1f} ms"


# ---------------------------------------------------------------------------
# HyperSpin runs
# ---------------------------------------------------------------------------

def crate_binary() -> Path:
    return REPO_ROOT / "target" / "release" / "examples" / EXAMPLE


def build_example() -> None:
    cmd = ["cargo", "build", "--release", "--example", EXAMPLE]
    print("building:", " ".join(cmd), flush=True)
    subprocess.run(cmd, cwd=REPO_ROOT, check=True)


def run_crate(rounds: int, csv: bool = False, extra: Tuple[str, ...] = ()) -> Tuple[float, Optional[dict]]:
    """(min wall time of ``rounds`` runs, yaw history if ``csv``) from the Rust example."""
    cmd = [str(crate_binary()), "--rounds", str(rounds)]
    for kv in extra:
        cmd += ["--set", kv]
    if csv:
        cmd.append("--csv")
    out = subprocess.run(cmd, cwd=REPO_ROOT, check=True, capture_output=True, text=True).stdout
    lines = out.splitlines()
    m = re.search(r"min_wall_s=(\S+)", lines[0])
    if not m:
        raise RuntimeError(f"unexpected output of {EXAMPLE}: {lines[0]!r}")
    history = None
    if csv:
        header = lines[1].split(",")
        data = np.loadtxt(io.StringIO("\n".join(lines[2:])), delimiter=",", ndmin=2)
        history = {name: data[:, i] for i, name in enumerate(header)}
    return float(m.group(1)), history


def run_fmpy(fmu: Path):
    """One fmpy run of case A; the FMU's start-up log messages (heating-model range notes) are
    captured, not printed."""
    with contextlib.redirect_stdout(io.StringIO()):
        return simulate(fmu, start_values(CASE_308), YAW_OUTPUTS, stop_time=STOP_S,
                        output_interval=OUTPUT_INTERVAL_S)


# ---------------------------------------------------------------------------

def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=None, help="HyperSpin.fmu (default: hyperspin_validation.paths.fmu_path)")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved timing rounds (default 3)")
    ap.add_argument("--crate-rounds", type=int, default=3,
                    help="runs inside each call of the Rust example (its minimum is taken; default 3)")
    ap.add_argument("--ladder", default=",".join(map(str, LADDER)),
                    help="JSBSim steps per 1e-4 s output interval, comma-separated (dt = 1e-4 s / n)")
    ap.add_argument("--tolerance", type=float, default=TOLERANCE, help="σ_F criterion, relative (default 1e-3)")
    ap.add_argument("--no-build", action="store_true", help="use the existing examples/case_a_timing binary")
    ap.add_argument("--no-side", action="store_true",
                    help=f"skip the side measurement of the crate run with {SIDE_SET}")
    args = ap.parse_args(argv)

    missing = jsbsim_case.available()
    if missing is not None:
        print(f"bench_jsbsim: skipped, the jsbsim package is not importable ({missing}); install it with "
              "`validation/.venv/bin/pip install -r validation/requirements-bench.txt`")
        return 0
    if args.rounds < 1 or args.crate_rounds < 1:
        ap.error("--rounds and --crate-rounds must be at least 1")
    ladder = sorted({int(x) for x in args.ladder.split(",") if x.strip()})
    tol = args.tolerance
    fmu = fmu_path(args.fmu)

    lt = epicyclic(**CASE_308)
    exact = lt["roots"][0]
    print(f"linear theory (McCoy ch. 10), case A: σ_F = {exact.real:.6g} 1/s, ω_F = {exact.imag:.6g} rad/s; "
          f"σ_S = {lt['roots'][1].real:.6g} 1/s, ω_S = {lt['roots'][1].imag:.6g} rad/s")
    print(f"JSBSim {jsbsim_case.version()}, aircraft {display_path(jsbsim_case.JSBSIM_DIR)}; "
          f"HyperSpin FMU {display_path(fmu)}; criterion |Δσ_F|/|σ_F| ≤ {100 * tol:g} %", flush=True)

    # -- 1. JSBSim ladder ---------------------------------------------------------------------
    scan_rows = []
    chosen: Dict[str, int] = {}
    errors: Dict[str, Dict[int, Tuple[float, float]]] = {}
    gravity = None
    for setting, integ in jsbsim_case.SETTINGS.items():
        errors[setting] = {}
        for n in ladder:
            r = jsbsim_case.run_case_a(OUTPUT_INTERVAL_S / n, integ, STOP_S, OUTPUT_INTERVAL_S)
            gravity = r["gravity_ft_s2"]
            es, ew = mode_errors(r, exact)
            errors[setting][n] = (es, ew)
            used = ", ".join(f"{k}={jsbsim_case.INTEGRATOR_NAMES[v]}" for k, v in r["integrators"].items())
            scan_rows.append([setting, f"{OUTPUT_INTERVAL_S / n:.3g}", fmt_err(es), fmt_err(ew),
                              fmt_ms(r["wall_s"]), "yes" if passes(es, tol) else "no"])
            print(f"  JSBSim {setting:9s} dt = {OUTPUT_INTERVAL_S / n:.3e} s: σ_F error {fmt_err(es):>10s}, "
                  f"ω_F error {fmt_err(ew):>10s}, wall {fmt_ms(r['wall_s'])} ({used})", flush=True)
        best = coarsest_passing(ladder, {n: e[0] for n, e in errors[setting].items()}, tol)
        if best is not None:
            chosen[setting] = best
    print(f"JSBSim gravity at the start: {gravity:.3g} ft/s² (planet GM = 1 ft³/s²: none)")
    for setting, integ in jsbsim_case.SETTINGS.items():
        print(f"JSBSim integrators '{setting}': {jsbsim_case.integrators_text(integ)}")
    print()
    print("JSBSim ladder (single runs; wall = load + stepping):")
    print(md_table(["JSBSim integrators", "dt (s)", "σ_F error", "ω_F error", "wall", f"≤ {100 * tol:g} %"],
                   scan_rows))
    print()

    # -- 2. HyperSpin accuracy ----------------------------------------------------------------
    if not args.no_build:
        build_example()
    if not crate_binary().is_file():
        raise SystemExit(f"{crate_binary()} is missing: run without --no-build")
    run_fmpy(fmu)  # extracts the FMU and reads its model description outside the timing
    fmpy_err = mode_errors(run_fmpy(fmu), exact)
    _, crate_hist = run_crate(1, csv=True)
    crate_err = mode_errors(crate_hist, exact)
    side_err = None
    if not args.no_side:
        _, side_hist = run_crate(1, csv=True, extra=(SIDE_SET,))
        side_err = mode_errors(side_hist, exact)

    # -- 3. interleaved timing ----------------------------------------------------------------
    timed: List[Tuple[str, Callable[[], float]]] = []
    load_share: Dict[str, List[float]] = {}
    for setting, n in chosen.items():
        key = f"jsbsim:{setting}"

        def jsb(setting=setting, n=n, key=key) -> float:
            r = jsbsim_case.run_case_a(OUTPUT_INTERVAL_S / n, jsbsim_case.SETTINGS[setting], STOP_S,
                                       OUTPUT_INTERVAL_S)
            load_share.setdefault(key, []).append(r["load_s"])
            return r["wall_s"]
        timed.append((key, jsb))

    def fmpy_run() -> float:
        import time
        t0 = time.perf_counter()
        run_fmpy(fmu)
        return time.perf_counter() - t0
    timed.append(("fmpy", fmpy_run))
    timed.append(("crate", lambda: run_crate(args.crate_rounds)[0]))
    if not args.no_side:
        timed.append(("crate-side", lambda: run_crate(args.crate_rounds, extra=(SIDE_SET,))[0]))
    walls: Dict[str, List[float]] = {k: [] for k, _ in timed}
    for i in range(args.rounds):
        for key, fn in timed:
            walls[key].append(fn())
        print(f"timing round {i + 1}/{args.rounds}: "
              + ", ".join(f"{k} {1e3 * w[-1]:.1f} ms" for k, w in walls.items()), flush=True)
    best = {k: min(w) for k, w in walls.items()}
    crate = best["crate"]

    # -- 4. table -----------------------------------------------------------------------------
    rows = []
    jsb = f"JSBSim {jsbsim_case.version()} (Python)"
    for setting in jsbsim_case.SETTINGS:
        if setting in chosen:
            n = chosen[setting]
            key = f"jsbsim:{setting}"
            es, ew = errors[setting][n]
            text = (f"{setting}, dt = {OUTPUT_INTERVAL_S / n:.3g} s (coarsest at ≤ {100 * tol:g} %); "
                    f"load {1e3 * min(load_share[key]):.1f} ms of it")
            rows.append([jsb, text, fmt_err(es), fmt_err(ew), fmt_ms(best[key]), f"{best[key] / crate:.1f}"])
        else:
            n = max(ladder)
            es, ew = errors[setting][n]
            text = f"{setting}: no dt reaches {100 * tol:g} %; finest, dt = {OUTPUT_INTERVAL_S / n:.3g} s, shown"
            rows.append([jsb, text, fmt_err(es), fmt_err(ew), "not timed", "—"])
    rows.append(["HyperSpin FMU through fmpy", "start_values(CASE_308), default solver tolerance",
                 fmt_err(fmpy_err[0]), fmt_err(fmpy_err[1]), fmt_ms(best["fmpy"]), f"{best['fmpy'] / crate:.1f}"])
    rows.append(["HyperSpin crate API", "examples/case_a_timing.rs, default solver tolerance",
                 fmt_err(crate_err[0]), fmt_err(crate_err[1]), fmt_ms(crate), "1.0"])
    if not args.no_side:
        rows.append(["HyperSpin crate API (side measurement)", f"as above with {SIDE_SET} (heating models off)",
                     fmt_err(side_err[0]), fmt_err(side_err[1]), fmt_ms(best["crate-side"]),
                     f"{best['crate-side'] / crate:.2f}"])
    print()
    print(f"Case A, 0.1 s sampled every 1e-4 s; wall time = minimum of {args.rounds} interleaved rounds "
          f"(crate: minimum of {args.rounds} × {args.crate_rounds} runs, timed inside the example); "
          "errors against linear theory:")
    print(md_table(["program", "settings", "σ_F error", "ω_F error", f"wall (min of {args.rounds})",
                    "ratio to crate API"], rows))
    if chosen:
        fastest = min(chosen, key=lambda s: best[f"jsbsim:{s}"])
        ratio = best[f"jsbsim:{fastest}"] / crate
        print()
        print(f"JSBSim at {100 * tol:g} % ({fastest}) / HyperSpin crate API = {ratio:.1f}× "
              f"(issue 13 target ≥ 100×: {'met' if ratio >= 100 else 'NOT met'}); "
              f"HyperSpin σ_F within {100 * tol:g} %: fmpy {'yes' if passes(fmpy_err[0], tol) else 'NO'}, "
              f"crate {'yes' if passes(crate_err[0], tol) else 'NO'}")
    else:
        print()
        print(f"No JSBSim setting reaches {100 * tol:g} % on the ladder: refine it (--ladder).")
    return 0


if __name__ == "__main__":
    sys.exit(main())
