"""Shared helpers for the HyperSpin physics validation.

* running the FMU through fmpy (co-simulation; the communication step is the
  output interval),
* reading the NASA/TM-2015-218675 check-case CSV files,
* extracting complex exponential modes from a sampled history (matrix pencil),
* small geometry helpers (Euler angles, angle wrapping).

All quantities are SI; angles are rad.
"""

from __future__ import annotations

import atexit
import csv
import math
import os
import shutil
import tempfile
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

REPO_ROOT = Path(__file__).resolve().parent.parent


# ---------------------------------------------------------------------------
# paths
# ---------------------------------------------------------------------------

def default_fmu_path() -> Path:
    """The FMU under test: $HYPERSPIN_FMU, else target/fmu/HyperSpin.fmu."""
    env = os.environ.get("HYPERSPIN_FMU")
    return Path(env) if env else REPO_ROOT / "target" / "fmu" / "HyperSpin.fmu"


def shared_dir() -> Path:
    """Shared reference material: $HYPERSPIN_SHARED, else <repo>/../shared."""
    env = os.environ.get("HYPERSPIN_SHARED")
    return Path(env) if env else REPO_ROOT.parent / "shared"


def nasa_dir() -> Path:
    return shared_dir() / "reference" / "nasa-check-cases"


def out_dir() -> Path:
    d = REPO_ROOT / "validation" / "out"
    d.mkdir(parents=True, exist_ok=True)
    return d


# ---------------------------------------------------------------------------
# running the FMU
# ---------------------------------------------------------------------------

_EXTRACTED: Dict[Tuple[str, float, int], Tuple[str, object]] = {}


def _prepared(fmu) -> Tuple[str, object]:
    """Extract the FMU once per (path, mtime, size) and read its model description.

    ``fmu`` may be a .fmu file or an already extracted directory.
    """
    import fmpy

    path = Path(fmu).resolve()
    st = path.stat()
    key = (str(path), st.st_mtime, st.st_size)
    if key not in _EXTRACTED:
        if path.is_dir():
            unzipdir = str(path)
        else:
            # a fresh directory per FMU version: dlopen caches libraries by path
            tmp = tempfile.mkdtemp(prefix="hs_fmu_")
            atexit.register(shutil.rmtree, tmp, True)
            unzipdir = fmpy.extract(str(path), unzipdir=tmp)
        md = fmpy.read_model_description(unzipdir, validate=False)
        _EXTRACTED[key] = (unzipdir, md)
    return _EXTRACTED[key]


def model_variables(fmu) -> Dict[str, object]:
    """name -> fmpy ScalarVariable of the FMU."""
    _, md = _prepared(fmu)
    return {v.name: v for v in md.modelVariables}


def coerce_start_values(fmu, start_values: Dict[str, object]) -> Dict[str, object]:
    """Check every start value names an existing variable and convert it to the variable's type.

    fmpy with validate=False silently drops unknown names; a misspelt parameter
    must fail loudly here instead.
    """
    variables = model_variables(fmu)
    out = {}
    for name, value in start_values.items():
        if name not in variables:
            raise KeyError(f"start value for unknown variable {name!r}")
        vtype = variables[name].type
        if vtype == "Real":
            out[name] = float(value)
        elif vtype in ("Integer", "Enumeration"):
            out[name] = int(value)
        elif vtype == "Boolean":
            if isinstance(value, str):
                if value.lower() not in ("true", "false", "1", "0"):
                    raise ValueError(f"{name}: not a Boolean: {value!r}")
                value = value.lower() in ("true", "1")
            out[name] = bool(value)
        else:
            out[name] = value
    return out


def simulate(fmu, start_values: Optional[Dict[str, object]] = None, output: Sequence[str] = (),
             stop_time: float = 1.0, output_interval: float = 0.01, **kwargs) -> np.ndarray:
    """Run the FMU in co-simulation; returns fmpy's structured result array (field 'time' first).

    The communication step equals ``output_interval``. If ``solver.relative_tolerance``
    is among the start values, the same value is passed to fmi2SetupExperiment so the
    FMU sees one consistent tolerance whichever source it honours.
    """
    import fmpy

    start_values = coerce_start_values(fmu, dict(start_values or {}))
    variables = model_variables(fmu)
    for name in output:
        if name not in variables:
            raise KeyError(f"unknown output variable {name!r}")
    unzipdir, md = _prepared(fmu)
    if "solver.relative_tolerance" in start_values and "relative_tolerance" not in kwargs:
        kwargs["relative_tolerance"] = start_values["solver.relative_tolerance"]
    return fmpy.simulate_fmu(
        unzipdir,
        validate=False,
        model_description=md,
        fmi_type="CoSimulation",
        start_values=start_values,
        output=list(output),
        stop_time=stop_time,
        output_interval=output_interval,
        **kwargs,
    )


def final_row(result: np.ndarray, t: float, atol: float = 1e-9) -> np.void:
    """The result row at time t (must exist, e.g. the last communication point)."""
    idx = np.flatnonzero(np.abs(result["time"] - t) <= atol * max(1.0, abs(t)))
    if idx.size == 0:
        raise AssertionError(f"no result row at t = {t} (last time {result['time'][-1]})")
    return result[idx[-1]]


# ---------------------------------------------------------------------------
# NASA check cases
# ---------------------------------------------------------------------------

def read_nasa_csv(name: str) -> Dict[str, np.ndarray]:
    """Read one NASA check-case CSV (e.g. 'Atmos_09_sim_05.csv') into name -> float array."""
    path = nasa_dir() / name
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [[float(x) for x in row] for row in reader if row]
    data = np.array(rows, dtype=float)
    return {h: data[:, i] for i, h in enumerate(header)}


def nasa_files(case: str) -> List[str]:
    """All reference simulation files available for a case, e.g. case 'Atmos_09'."""
    return sorted(p.name for p in nasa_dir().glob(f"{case}_sim_*.csv"))


def nasa_value_at(data: Dict[str, np.ndarray], column: str, t: float) -> float:
    """Value of a column at the sample time t (the check-case files sample t = 30 s exactly)."""
    times = data["time"]
    i = int(np.argmin(np.abs(times - t)))
    if abs(times[i] - t) > 1e-6:
        raise AssertionError(f"no sample at t = {t} in reference data")
    return float(data[column][i])


def peak_parabolic(t: np.ndarray, y: np.ndarray) -> Tuple[float, float]:
    """(t_max, y_max) of a sampled maximum, refined with a parabola through the 3 samples around it."""
    i = int(np.argmax(y))
    if i == 0 or i == len(y) - 1:
        return float(t[i]), float(y[i])
    t0, t1, t2 = t[i - 1], t[i], t[i + 1]
    y0, y1, y2 = y[i - 1], y[i], y[i + 1]
    # parabola in local coordinate u = t - t1 (uniform or not)
    a = np.array([[(t0 - t1) ** 2, t0 - t1, 1.0], [0.0, 0.0, 1.0], [(t2 - t1) ** 2, t2 - t1, 1.0]])
    c2, c1, c0 = np.linalg.solve(a, np.array([y0, y1, y2]))
    if c2 >= 0:
        return float(t1), float(y1)
    u = -c1 / (2 * c2)
    return float(t1 + u), float(c0 + c1 * u + c2 * u * u)


# ---------------------------------------------------------------------------
# angles and frames
# ---------------------------------------------------------------------------

def wrap_pi(a):
    """Wrap angle(s) to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def dcm_body_from_ned(phi, theta, psi) -> np.ndarray:
    """3-2-1 Euler angles -> direction cosine matrix C_b<-n (rows: body axes in NED)."""
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    return np.array([
        [ct * cp, ct * sp, -st],
        [sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct],
        [cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct],
    ])


def body_x_in_ned(theta, psi) -> np.ndarray:
    """Unit body x axis in NED (depends only on theta, psi — not on the roll angle)."""
    theta = np.asarray(theta)
    psi = np.asarray(psi)
    return np.stack([np.cos(theta) * np.cos(psi), np.cos(theta) * np.sin(psi), -np.sin(theta)], axis=-1)


def complex_yaw(theta, psi, fpa, heading) -> np.ndarray:
    """Complex yaw of the body axis relative to the velocity in a non-rolling frame.

    Frame attached to the velocity direction v: e_r = horizontal, to the right of v;
    e_d = v x e_r (the 'down' direction perpendicular to v). xi = x.e_r + i x.e_d.
    A rotation of xi in the positive sense (right -> down) is a rotation about +v,
    i.e. in the sense of a positive (right-hand) spin about the forward axis, so with
    this xi both epicyclic frequencies of a right-spinning stable projectile are positive.
    Body-axis alpha/beta cannot be used: for a spinning body they rotate at the spin rate.
    """
    x = body_x_in_ned(theta, psi)
    fpa = np.asarray(fpa)
    heading = np.asarray(heading)
    v = np.stack([np.cos(fpa) * np.cos(heading), np.cos(fpa) * np.sin(heading), -np.sin(fpa)], axis=-1)
    e_r = np.stack([-np.sin(heading), np.cos(heading), np.zeros_like(heading)], axis=-1)
    e_d = np.cross(v, e_r)
    return np.sum(x * e_r, axis=-1) + 1j * np.sum(x * e_d, axis=-1)


# ---------------------------------------------------------------------------
# modal fitting
# ---------------------------------------------------------------------------

def fit_exponentials(t: np.ndarray, x: np.ndarray, n_modes: int = 2,
                     pencil: Optional[int] = None) -> List[Tuple[complex, complex]]:
    """Fit x(t) ~ sum_k a_k exp(s_k t) with the matrix-pencil method (Hua & Sarkar 1990).

    t must be uniformly sampled. Returns [(s_k, a_k)] with s_k = sigma_k + i omega_k
    (sigma in 1/s, omega in rad/s), sorted by decreasing omega.
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=complex)
    n = len(x)
    dt = np.diff(t)
    if n < 3 * n_modes + 2:
        raise ValueError("too few samples for the fit")
    if np.max(np.abs(dt - dt.mean())) > 1e-6 * dt.mean():
        raise ValueError("matrix pencil needs uniformly sampled data")
    h = float(dt.mean())
    L = pencil or n // 3
    Y = np.array([x[i:i + L + 1] for i in range(n - L)])
    _, _, vh = np.linalg.svd(Y, full_matrices=False)
    # signal subspace of the row space: Vh_M = C Z with Z_mk = z_m^k, so
    # Vh_M[:, 1:] pinv(Vh_M[:, :-1]) = C diag(z) C^-1
    vm = vh[:n_modes]
    z = np.linalg.eigvals(vm[:, 1:] @ np.linalg.pinv(vm[:, :-1]))
    s = np.log(z) / h
    A = np.exp(np.outer(t - t[0], s))
    amps, *_ = np.linalg.lstsq(A, x, rcond=None)
    modes = sorted(zip(s, amps), key=lambda m: -m[0].imag)
    return [(complex(si), complex(ai)) for si, ai in modes]


def fit_residual(t, x, modes) -> float:
    """RMS residual of a modal fit relative to RMS of the data."""
    t = np.asarray(t, dtype=float)
    model = sum(a * np.exp(s * (t - t[0])) for s, a in modes)
    return float(np.sqrt(np.mean(np.abs(x - model) ** 2)) / np.sqrt(np.mean(np.abs(x) ** 2)))


# ---------------------------------------------------------------------------
# linear (epicyclic) theory, validation-references §2 (McCoy ch. 10, Murphy BRL 1216)
# ---------------------------------------------------------------------------

def epicyclic(m, d, ix, iy, rho, v, p, cl_alpha, cm_alpha, cm_damping, cm_p_alpha, cd=0.0) -> Dict[str, object]:
    """Linear-theory quantities of a spinning symmetric projectile.

    Returns P, M, T, H (per caliber), S_g, S_d, the approximate modal formulas
    (omega/sigma of the fast and slow modes, valid for P^2 > 4M) and the exact roots
    of r^2 + (H - iP) r - (M + iPT) = 0 converted to time (s = r V/d, 1/s and rad/s).
    """
    S = math.pi * d * d / 4.0
    star = lambda c: rho * S * d * c / (2.0 * m)  # noqa: E731
    kx2 = m * d * d / ix  # k_x^-2
    ky2 = m * d * d / iy  # k_y^-2
    P = ix / iy * p * d / v
    M = rho * S * d ** 3 * cm_alpha / (2.0 * iy)
    T = star(cl_alpha) + kx2 * star(cm_p_alpha)
    H = star(cl_alpha) - star(cd) - ky2 * star(cm_damping)
    out = dict(P=P, M=M, T=T, H=H, scale=v / d)
    out["S_g"] = P * P / (4.0 * M) if M != 0 else math.inf
    out["S_d"] = 2.0 * T / H if H != 0 else math.inf
    disc = P * P - 4.0 * M
    if disc > 0:
        sq = math.sqrt(disc)
        out["omega_F"] = 0.5 * (P + sq) * v / d
        out["omega_S"] = 0.5 * (P - sq) * v / d
        out["sigma_F"] = -0.5 * (H - P * (2 * T - H) / sq) * v / d
        out["sigma_S"] = -0.5 * (H + P * (2 * T - H) / sq) * v / d
    roots = np.roots([1.0, H - 1j * P, -(M + 1j * P * T)]) * v / d
    out["roots"] = sorted((complex(r) for r in roots), key=lambda r: -r.imag)
    return out
