#!/usr/bin/env python3
"""HyperSpin demo (`./fmu-build demo`): simulate the default case through fmpy and summarise it.

Writes PNG plots and the result as CSV into validation/out/ and prints a summary:
apogee (or final altitude), speed retention V_end/V_0, max Mach, max dynamic pressure,
max total angle of attack, tumbling yes/no, run time.

    python validation/demo.py [--stop-time 60] [--start initial.speed=8000 --start aero.model=1 ...]
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import hs_tools as hs  # noqa: E402

R_MEAN = 6371008.8  # m, mean Earth radius, for the great-circle downrange of the plots

OUTPUTS = [
    "position.altitude", "position.latitude", "position.longitude",
    "velocity.airspeed", "velocity.mach", "velocity.dynamic_pressure",
    "velocity.north", "velocity.east", "velocity.down",
    "velocity.flight_path_angle", "velocity.heading",
    "attitude.phi", "attitude.theta", "attitude.psi",
    "attitude.alpha", "attitude.beta", "attitude.alpha_total",
    "rates.p", "rates.q", "rates.r",
    "atmosphere.density",
    "status.impact", "status.tumbling",
]


def parse_start(items):
    out = {}
    for item in items or []:
        if "=" not in item:
            raise SystemExit(f"--start expects key=value, got {item!r}")
        key, value = item.split("=", 1)
        out[key.strip()] = value.strip()
    return out


def downrange(lat0, lon0, lat, lon):
    """Great-circle distance (haversine) on a sphere of the mean Earth radius."""
    a = np.sin((lat - lat0) / 2) ** 2 + np.cos(lat0) * np.cos(lat) * np.sin((lon - lon0) / 2) ** 2
    return 2 * R_MEAN * np.arcsin(np.sqrt(np.clip(a, 0.0, 1.0)))


def summarise(res, wall):
    t = res["time"]
    h = res["position.altitude"]
    v = np.sqrt(res["velocity.north"] ** 2 + res["velocity.east"] ** 2 + res["velocity.down"] ** 2)
    i_max = int(np.argmax(h))
    lines = []
    if 0 < i_max < len(h) - 1:
        t_a, h_a = hs.peak_parabolic(t, h)
        lines.append(f"apogee                 {h_a:12.1f} m at t = {t_a:.2f} s")
    lines.append(f"final altitude         {h[-1]:12.1f} m at t = {t[-1]:.2f} s"
                 + ("  (ground impact)" if bool(res["status.impact"][-1]) else ""))
    lines.append(f"downrange              {downrange(res['position.latitude'][0], res['position.longitude'][0], res['position.latitude'][-1], res['position.longitude'][-1]) / 1e3:12.2f} km")
    lines.append(f"speed retention V_end/V_0 {v[-1] / v[0]:9.4f}  ({v[0]:.1f} -> {v[-1]:.1f} m/s, Earth-relative)")
    i = int(np.argmax(res["velocity.mach"]))
    lines.append(f"max Mach               {res['velocity.mach'][i]:12.3f} at t = {t[i]:.2f} s")
    i = int(np.argmax(res["velocity.dynamic_pressure"]))
    lines.append(f"max dynamic pressure   {res['velocity.dynamic_pressure'][i] / 1e6:12.3f} MPa at t = {t[i]:.2f} s")
    i = int(np.nanargmax(res["attitude.alpha_total"]))
    lines.append(f"max total AoA          {math.degrees(res['attitude.alpha_total'][i]):12.3f} deg at t = {t[i]:.2f} s")
    lines.append(f"tumbling               {'yes' if bool(np.any(res['status.tumbling'])) else 'no':>12}")
    lines.append(f"run time               {wall:12.3f} s wall ({len(t) - 1} communication steps)")
    return "\n".join(lines)


def plot(res, out):
    t = res["time"]
    lat, lon = res["position.latitude"], res["position.longitude"]
    dr = downrange(lat[0], lon[0], lat, lon) / 1e3
    h = res["position.altitude"] / 1e3
    figs = []

    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    ax[0].plot(dr, h)
    ax[0].set_xlabel("downrange [km]")
    ax[0].set_ylabel("altitude [km]")
    ax[1].plot(t, h)
    ax[1].set_xlabel("time [s]")
    ax[1].set_ylabel("altitude [km]")
    fig.suptitle("Trajectory")
    figs.append((fig, "trajectory.png"))

    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    ax[0].plot(t, res["velocity.airspeed"])
    ax[0].set_xlabel("time [s]")
    ax[0].set_ylabel("airspeed [m/s]")
    ax[1].plot(t, res["velocity.mach"])
    ax[1].set_xlabel("time [s]")
    ax[1].set_ylabel("Mach [-]")
    fig.suptitle("Speed")
    figs.append((fig, "speed_mach.png"))

    fig, ax = plt.subplots(figsize=(8, 4))
    for name, label in (("attitude.alpha", "alpha"), ("attitude.beta", "beta"), ("attitude.alpha_total", "alpha_total")):
        ax.plot(t, np.degrees(res[name]), label=label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("angle [deg]")
    ax.legend()
    ax.set_title("Angles of attack")
    figs.append((fig, "angles.png"))

    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    ax[0].plot(t, res["rates.p"], label="p")
    ax[0].set_xlabel("time [s]")
    ax[0].set_ylabel("roll rate p [rad/s]")
    ax[1].plot(t, res["rates.q"], label="q")
    ax[1].plot(t, res["rates.r"], label="r")
    ax[1].set_xlabel("time [s]")
    ax[1].set_ylabel("rate [rad/s]")
    ax[1].legend()
    fig.suptitle("Body rates (relative to inertial space)")
    figs.append((fig, "rates.png"))

    written = []
    for fig, name in figs:
        fig.tight_layout()
        path = out / name
        fig.savefig(path, dpi=120)
        plt.close(fig)
        written.append(path)
    return written


def write_csv(res, path):
    names = list(res.dtype.names)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        for row in res:
            w.writerow([int(x) if isinstance(x, (bool, np.bool_)) else repr(float(x)) for x in row])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stop-time", type=float, default=60.0, help="simulated time [s] (default 60; stops at impact)")
    ap.add_argument("--interval", type=float, default=0.01, help="output/communication interval [s] (default 0.01)")
    ap.add_argument("--start", action="append", metavar="KEY=VALUE", help="start value override (repeatable)")
    ap.add_argument("--fmu", default=None, help="FMU (default $HYPERSPIN_FMU or target/fmu/HyperSpin.fmu)")
    ap.add_argument("--out", default=None, help="output directory (default validation/out)")
    args = ap.parse_args(argv)

    fmu = Path(args.fmu) if args.fmu else hs.default_fmu_path()
    if not fmu.exists():
        raise SystemExit(f"FMU not found: {fmu} (run ./fmu-build build)")
    out = Path(args.out) if args.out else hs.out_dir()
    out.mkdir(parents=True, exist_ok=True)
    start = parse_start(args.start)

    t0 = time.perf_counter()
    try:
        res = hs.simulate(fmu, start, OUTPUTS, stop_time=args.stop_time, output_interval=args.interval)
    except (KeyError, ValueError) as e:
        raise SystemExit(f"demo: bad --start value: {e}")
    except Exception as e:  # fmpy.fmi1.FMICallException: the FMU rejected a value or failed
        raise SystemExit(f"demo: the FMU failed: {e} (out-of-range start value? see the FMU's "
                         "documentation/index.html for the allowed ranges)")
    wall = time.perf_counter() - t0

    print(f"HyperSpin demo: {fmu}")
    if start:
        print("start values: " + ", ".join(f"{k}={v}" for k, v in start.items()))
    print(summarise(res, wall))
    csv_path = out / "demo_result.csv"
    write_csv(res, csv_path)
    for p in plot(res, out) + [csv_path]:
        print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
