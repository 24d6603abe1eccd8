#!/usr/bin/env python3
"""Convergence study of the solver tolerance (issue 13, item 5): which default relative tolerance
keeps the outputs users read within stated accuracies, and what it costs.

For each case the FMU is run at solver.relative_tolerance = 1e-5 … 1e-12 and compared with the
1e-12 run at every communication point:

* point-mass transit (the thesis's α = 0 transit, 3-DOF, 40 s, output every 0.1 s): position
  (ECEF) and velocity error;
* the stable §7.3 6-DOF climb at 12 000 rad/s (10 s, output every 0.01 s): position, velocity
  and α_total error;
* the linear-theory .308 case (docs/references.md §2, 0.1 s sampled every 1e-4 s): the fitted
  fast and slow mode rates (matrix pencil of the non-rolling yaw) against the 1e-12 fit, as a
  fraction of |σ_F| (damping) and relative (frequency).

Accuracies the default must keep (the figures users compare with references, docs/model.html
"Solver"): position 1 m and velocity 1 mm/s over the transit and the climb (the NASA check-case
band is 0.1 %, i.e. far wider); α_total 1e-4 rad; mode frequencies 1e-4 relative and damping
1e-4 of |σ_F| (a tenth of the §2 validation tolerance's smallest measured error, so the solver
never decides a validation result). The real-time factor is the simulated time over the wall
time of the run through fmpy (noisy on a shared machine: compare ratios within one run).

    validation/.venv/bin/python validation/convergence.py [--fmu PATH] [--out DIR] [--method NAME]

`--method` sets solver.method (dopri54, dop853) in every run and writes convergence-METHOD.md
and .csv; without it the FMU's default and convergence.md, .csv.

Writes validation/report/convergence/convergence.md and convergence.csv (with `--method`:
convergence-METHOD.md and .csv).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

from hyperspin_validation import configs
from hyperspin_validation.fmu import simulate
from hyperspin_validation.frames import complex_yaw_of, YAW_OUTPUTS
from hyperspin_validation.linear_theory import CASE_308, start_values
from hyperspin_validation.modes import fit_exponentials
from hyperspin_validation.paths import fmu_path, report_dir
from hyperspin_validation.provenance import provenance_line
from hyperspin_validation.report import md_table, write_csv, write_text

TOLERANCES = [1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12]
ACCURACY = {"position_m": 1.0, "velocity_m_s": 1e-3, "alpha_total_rad": 1e-4,
            "frequency_rel": 1e-4, "damping_of_sigma_f": 1e-4}
POS = ["position.ecef_x", "position.ecef_y", "position.ecef_z"]
VEL = ["velocity.ecef_x", "velocity.ecef_y", "velocity.ecef_z"]

CASES = {
    "point-mass transit (40 s)": ({"dynamics.point_mass": True, "initial.angle_of_attack": 0.0}, 40.0, 0.1),
    "§7.3 climb at 12 000 rad/s (10 s)": (dict(configs.THESIS_7_3_AT_12000), 10.0, 0.01),
    ".308 linear theory (0.1 s)": (start_values(CASE_308), 0.1, 1e-4),
}


def run(fmu, sv, stop, dt, rtol, outputs, method=None):
    t0 = time.perf_counter()
    extra = {"solver.method": method} if method else {}
    r = simulate(fmu, {**sv, **extra, "solver.relative_tolerance": rtol}, outputs, stop_time=stop,
                 output_interval=dt)
    return r, time.perf_counter() - t0


def modes_of(r):
    xi = complex_yaw_of(r)
    return sorted((s for s, _ in fit_exponentials(r["time"], xi, 2)), key=lambda s: -s.imag)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=None)
    ap.add_argument("--out", default=None)
    ap.add_argument("--method", default=None, choices=["dopri54", "dop853"])
    args = ap.parse_args(argv)
    fmu = fmu_path(args.fmu)
    out = Path(args.out) if args.out else report_dir("convergence")
    rows = []
    for case, (sv, stop, dt) in CASES.items():
        linear = case.startswith(".308")
        outputs = list(YAW_OUTPUTS) if linear else POS + VEL + ["attitude.alpha_total"]
        runs = {tol: run(fmu, sv, stop, dt, tol, outputs, args.method) for tol in TOLERANCES}
        ref, _ = runs[1e-12]
        ref_modes = modes_of(ref) if linear else None
        for tol, (r, wall) in runs.items():
            row = {"case": case, "rtol": tol, "wall_s": wall, "real_time_factor": stop / wall}
            if linear:
                m = modes_of(r)
                sf = abs(ref_modes[0].real)
                row["frequency_rel"] = max(abs(a.imag - b.imag) / abs(b.imag) for a, b in zip(m, ref_modes))
                row["damping_of_sigma_f"] = max(abs(a.real - b.real) / sf for a, b in zip(m, ref_modes))
            else:
                pos = np.stack([r[k] - ref[k] for k in POS])
                vel = np.stack([r[k] - ref[k] for k in VEL])
                row["position_m"] = float(np.max(np.linalg.norm(pos, axis=0)))
                row["velocity_m_s"] = float(np.max(np.linalg.norm(vel, axis=0)))
                row["alpha_total_rad"] = float(np.max(np.abs(r["attitude.alpha_total"] - ref["attitude.alpha_total"])))
            row["within"] = all(row[k] <= v for k, v in ACCURACY.items() if k in row)
            rows.append(row)
            print(f"{case}, rtol {tol:g}: " + ", ".join(f"{k} {v:.3g}" for k, v in row.items()
                                                        if isinstance(v, float) and k != "rtol"), flush=True)
    cols = ["case", "rtol", "position_m", "velocity_m_s", "alpha_total_rad", "frequency_rel",
            "damping_of_sigma_f", "within", "wall_s", "real_time_factor"]
    stem = f"convergence-{args.method}" if args.method else "convergence"
    write_csv(out / f"{stem}.csv", cols, ([r.get(c, math.nan) for c in cols] for r in rows),
              optional=cols)
    # The loosest tolerance at which every case is within the accuracies (and every tighter one is).
    ok = {tol: all(r["within"] for r in rows if r["rtol"] == tol) for tol in TOLERANCES}
    chosen = None
    for tol in sorted(TOLERANCES):
        if ok[tol]:
            chosen = tol
        else:
            break
    fmt = lambda x: "—" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.2e}"  # noqa: E731
    lines = ["# Solver tolerance: convergence study", "",
             provenance_line(fmu, "validation/convergence.py"), "",
             f"Solver: {('solver.method = ' + args.method) if args.method else 'the default solver.method'}. "
             "Each case at solver.relative_tolerance 1e-5 … 1e-12, compared with its 1e-12 run at every "
             "communication point (module docs of `validation/convergence.py`). Accuracies required: "
             + ", ".join(f"{k} ≤ {v:g}" for k, v in ACCURACY.items()) + ".", "",
             md_table(["case", "rtol", "position (m)", "velocity (m/s)", "α_total (rad)",
                       "mode frequency (rel)", "mode damping (of |σ_F|)", "within", "wall (s)",
                       "real-time factor"],
                      [[r["case"], f"{r['rtol']:g}", fmt(r.get("position_m")), fmt(r.get("velocity_m_s")),
                        fmt(r.get("alpha_total_rad")), fmt(r.get("frequency_rel")),
                        fmt(r.get("damping_of_sigma_f")), "yes" if r["within"] else "no",
                        f"{r['wall_s']:.2f}", f"{r['real_time_factor']:.1f}"] for r in rows]), "",
             (f"**The loosest tolerance that keeps every case within the accuracies is {chosen:g}** "
              "(every tighter tolerance also is)." if chosen else
              "**No tolerance of the scan keeps every case within the accuracies.**"), "",
             "Wall times are single runs through fmpy on a shared machine (other jobs running): read them as "
             "orders of magnitude; the real-time factors measured side by side are in validation/BENCHMARKS.md. "
             "Why the default stays at 1e-9 although looser tolerances meet these accuracies: docs/model.html, "
             "\"Solver tolerance\".", ""]
    write_text(out / f"{stem}.md", "\n".join(lines))
    print(f"loosest tolerance within the accuracies: {chosen}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
