"""Linear (epicyclic) theory of a spinning symmetric projectile vs the FMU.

Reference: docs/references.md §2 (McCoy, Modern Exterior Ballistics, 1999, ch. 10;
Murphy, BRL Report 1216, 1963). Tolerances from the same section: an accurate 6-DOF
reproduces the modal frequencies within 0.5 % and the damping rates within 1 % of |sigma_F|.

The expected modes are computed here from the §2 formulas applied to the inputs
(never from the FMU): the exponents are the exact roots of
    r^2 + (H - iP) r - (M + iPT) = 0      (per caliber; s = r V/d in time).
For the .308 case the approximate closed forms of §2 are first checked against the worked
numbers printed there, and they agree with the exact roots to < 4e-4 relative.

Modes are extracted from the complex yaw of the body axis relative to the velocity in a
non-rolling frame (hyperspin_validation.frames.complex_yaw, built from attitude.theta/psi and
velocity.flight_path_angle/heading: the body x axis depends on theta and psi only).
attitude.alpha/beta are body-axis quantities and rotate with the spin, so they are not used.
"""

import math

import numpy as np
import pytest

from hyperspin_validation.frames import complex_yaw
from hyperspin_validation.fmu import simulate
from hyperspin_validation.linear_theory import ALPHA0, CASE_308, epicyclic, start_values
from hyperspin_validation.modes import fit_exponentials, fit_residual

# worked numbers printed in §2 (computed there independently)
WORKED_308 = dict(S_g=1.6999, S_d=0.1117, omega_F=1799.7, sigma_F=-32.96, omega_S=392.84, sigma_S=5.31)

FREQ_RTOL = 5e-3        # docs/references.md §2: frequencies within 0.5 %
DAMP_FRAC = 1e-2        # docs/references.md §2: damping rates within 1 % of |sigma_F| (largest |sigma|)
FIT_RESIDUAL_MAX = 1e-2  # sanity gate on the 2-mode model (not a physics tolerance): RMS misfit < 1 %

OUTPUTS = ["attitude.theta", "attitude.psi", "velocity.flight_path_angle", "velocity.heading",
           "rates.p", "velocity.airspeed", "atmosphere.density"]


def theory(case):
    return epicyclic(case["m"], case["d"], case["ix"], case["iy"], case["rho"], case["v"], case["p"],
                        case["cl_alpha"], case["cm_alpha"], case["cm_damping"], case["cm_p_alpha"], case["cd"])


def run_and_fit(fmu_path, case, stop_time, dt, **extra):
    res = simulate(fmu_path, start_values(case, **extra), OUTPUTS, stop_time=stop_time, output_interval=dt)
    t = res["time"]
    assert t[-1] == pytest.approx(stop_time, abs=dt * 1e-6), "run did not reach stop time"
    # the set-up itself: constant air density and (with C_D = 0, no gravity) constant speed and spin
    assert np.allclose(res["atmosphere.density"], case["rho"], rtol=1e-12)
    assert np.allclose(res["velocity.airspeed"], case["v"], rtol=1e-6)
    assert np.allclose(res["rates.p"], case["p"], rtol=1e-6, atol=1e-9)
    xi = complex_yaw(res["attitude.theta"], res["attitude.psi"],
                        res["velocity.flight_path_angle"], res["velocity.heading"])
    assert abs(xi[0]) == pytest.approx(math.sin(ALPHA0), rel=1e-6)
    modes = fit_exponentials(t, xi, 2)
    resid = fit_residual(t, xi, modes)
    return modes, resid


def compare(modes, expected, damp_scale, label):
    """Match fitted exponents to expected ones (nearest), check §2 tolerances; returns report lines."""
    lines = []
    ok = True
    remaining = list(modes)
    for name, s_th in expected:
        j = min(range(len(remaining)), key=lambda k: abs(remaining[k][0] - s_th))
        s_fit = remaining.pop(j)[0]
        f_err = abs(s_fit.imag - s_th.imag) / abs(s_th.imag)
        d_err = abs(s_fit.real - s_th.real) / damp_scale
        lines.append(f"{label} {name}: omega fit {s_fit.imag:.3f} theory {s_th.imag:.3f} rad/s "
                     f"(rel err {f_err:.2e}); sigma fit {s_fit.real:.4f} theory {s_th.real:.4f} 1/s "
                     f"(err {d_err:.2e} of {damp_scale:.3f})")
        ok = ok and f_err <= FREQ_RTOL and d_err <= DAMP_FRAC
    return ok, lines


# ---------------------------------------------------------------------------
# the theory implementation itself
# ---------------------------------------------------------------------------

def test_formulas_reproduce_worked_308_numbers():
    th = theory(CASE_308)
    for key, val in WORKED_308.items():
        # docs/references.md §2 prints the worked numbers to 4-5 significant digits
        assert th[key] == pytest.approx(val, rel=1e-3), key
    # docs/references.md §2 identities (exact: rounding-level tolerances)
    c = CASE_308
    S = math.pi * c["d"] ** 2 / 4
    assert th["omega_F"] + th["omega_S"] == pytest.approx(c["ix"] * c["p"] / c["iy"], rel=1e-12)
    assert th["omega_F"] * th["omega_S"] == pytest.approx(
        0.5 * c["rho"] * c["v"] ** 2 * S * c["d"] * c["cm_alpha"] / c["iy"], rel=1e-12)
    # S_g closed form of §2
    sg = 2 * c["ix"] ** 2 * c["p"] ** 2 / (math.pi * c["rho"] * c["d"] ** 3 * c["iy"] * c["v"] ** 2 * c["cm_alpha"])
    assert th["S_g"] == pytest.approx(sg, rel=1e-12)
    # exact roots of the characteristic equation agree with the closed forms (small-H,T approximation)
    fast, slow = th["roots"]
    assert fast.imag == pytest.approx(th["omega_F"], rel=1e-3)
    assert slow.imag == pytest.approx(th["omega_S"], rel=1e-3)
    assert fast.real == pytest.approx(th["sigma_F"], abs=1e-3 * abs(th["sigma_F"]))
    assert slow.real == pytest.approx(th["sigma_S"], abs=1e-3 * abs(th["sigma_F"]))


# ---------------------------------------------------------------------------
# FMU vs theory
# ---------------------------------------------------------------------------

def test_308_spinning_stable(fmu_path):
    """Worked .308 case, Dormand-Prince: S_g = 1.70, fast mode damped, slow mode grows (S_d = 0.11)."""
    th = theory(CASE_308)
    # 0.1 s sampled at 1e-4 s: 29 fast periods (0.18 rad per sample), fast mode decays to e^-3.3
    modes, resid = run_and_fit(fmu_path, CASE_308, stop_time=0.1, dt=1e-4)
    assert resid < FIT_RESIDUAL_MAX, f"two-mode fit residual {resid:.2e}"
    ok, lines = compare(modes, [("fast", th["roots"][0]), ("slow", th["roots"][1])],
                        abs(th["roots"][0].real), ".308")
    print("\n".join(lines), f"\nfit residual {resid:.2e}")
    assert ok, "\n".join(lines)


def test_308_spinning_stable_dop853(fmu_path):
    """The same worked .308 case with solver.method = dop853 (Dormand-Prince 8(5,3)): both modes
    within the §2 tolerances of linear theory, as with the default 5(4) pair."""
    th = theory(CASE_308)
    modes, resid = run_and_fit(fmu_path, CASE_308, stop_time=0.1, dt=1e-4,
                               **{"solver.method": "dop853"})
    assert resid < FIT_RESIDUAL_MAX, f"two-mode fit residual {resid:.2e}"
    ok, lines = compare(modes, [("fast", th["roots"][0]), ("slow", th["roots"][1])],
                        abs(th["roots"][0].real), ".308 dop853")
    print("\n".join(lines), f"\nfit residual {resid:.2e}")
    assert ok, "\n".join(lines)


def test_nonspinning_static_stable(fmu_path):
    """p = 0, C_Malpha < 0: two modes of equal and opposite frequency ±sqrt(-M) V/d, equal damping -H/2 V/d."""
    case = dict(CASE_308, p=0.0, cm_alpha=-2.63)
    th = theory(case)
    w0 = math.sqrt(-th["M"]) * case["v"] / case["d"]
    pos, neg = th["roots"]
    # theory check: symmetric pair; |omega| = sqrt(-M - H^2/4) V/d, i.e. sqrt(-M) V/d to 1e-3 here
    assert pos.imag == pytest.approx(-neg.imag, rel=1e-12)
    assert pos.imag == pytest.approx(w0, rel=1e-3)
    assert pos.real == pytest.approx(-0.5 * th["H"] * case["v"] / case["d"], rel=1e-9)
    # 0.1 s at 1e-4 s: 13 periods of the 840 rad/s oscillation
    modes, resid = run_and_fit(fmu_path, case, stop_time=0.1, dt=1e-4)
    assert resid < FIT_RESIDUAL_MAX, f"two-mode fit residual {resid:.2e}"
    ok, lines = compare(modes, [("+", pos), ("-", neg)], abs(pos.real), "p=0")
    print("\n".join(lines), f"\nfit residual {resid:.2e}")
    assert ok, "\n".join(lines)


def test_gyroscopically_unstable(fmu_path):
    """.308 with the spin reduced to S_g = 0.6: P^2 < 4M, one mode grows exponentially."""
    sg_target = 0.6
    th0 = theory(CASE_308)
    case = dict(CASE_308, p=CASE_308["p"] * math.sqrt(sg_target / th0["S_g"]))
    th = theory(case)
    assert th["S_g"] == pytest.approx(sg_target, rel=1e-9)
    grow = max(th["roots"], key=lambda r: r.real)
    decay = min(th["roots"], key=lambda r: r.real)
    assert grow.real > 0
    # both modes turn at about P/2 V/d; growth about (+sqrt(M - P^2/4) - H/2) V/d
    assert grow.real == pytest.approx((math.sqrt(th["M"] - th["P"] ** 2 / 4) - th["H"] / 2) * th["scale"], rel=1e-2)
    assert grow.imag == pytest.approx(th["P"] / 2 * th["scale"], rel=5e-2)
    # Window: until the growing mode has doubled (about 1.3 ms, |xi| up to about 1.6 deg), sampled
    # at 1e-5 s (135 samples). The theory is linear; the model is not (moments ~ sin of the angle),
    # and the growth soon takes the motion out of the linear range: fitting up to a factor 8
    # (|xi| up to 6.4 deg) shifts the fitted decaying mode by 1.3 % in frequency and 1.5 % of
    # sigma, an amplitude effect that vanishes at small amplitude (initial.angle_of_attack =
    # 0.01 deg, same window: 2e-4) -- so the window is kept short instead.
    dt = 1e-5
    stop = round(math.log(2.0) / grow.real / dt) * dt
    modes, resid = run_and_fit(fmu_path, case, stop_time=stop, dt=dt)
    assert resid < FIT_RESIDUAL_MAX, f"two-mode fit residual {resid:.2e}"
    # 1 % tolerance scaled with the largest |sigma| of the case (the growth rate), as §2 uses |sigma_F|
    ok, lines = compare(modes, [("growing", grow), ("decaying", decay)], abs(grow.real), "S_g=0.6")
    print(f"window {stop * 1e3:.2f} ms; " + "\n".join(lines), f"\nfit residual {resid:.2e}")
    assert ok, "\n".join(lines)


RK4_STEP = 1e-4  # p * dt = 1.63 rad for the .308 spin; omega_F * dt = 0.18 rad


def _rk4_308(fmu_path):
    th = theory(CASE_308)
    assert CASE_308["p"] * RK4_STEP > 1.0
    modes, resid = run_and_fit(fmu_path, CASE_308, stop_time=0.1, dt=RK4_STEP,
                               **{"solver.method": "rk4", "solver.max_step": RK4_STEP})
    return th, modes, resid


def test_rk4_step_not_limited_by_spin_frequencies(fmu_path):
    """Fixed-step RK4 with p*dt = 1.6 rad: the frequencies must still be within 0.5 % (§2)."""
    th, modes, resid = _rk4_308(fmu_path)
    lines = []
    ok = True
    for name, s_th in [("fast", th["roots"][0]), ("slow", th["roots"][1])]:
        s_fit = min(modes, key=lambda m: abs(m[0] - s_th))[0]
        f_err = abs(s_fit.imag - s_th.imag) / abs(s_th.imag)
        lines.append(f"RK4 {name}: omega fit {s_fit.imag:.3f} theory {s_th.imag:.3f} (rel err {f_err:.2e}); "
                     f"sigma fit {s_fit.real:.4f} theory {s_th.real:.4f}")
        ok = ok and f_err <= FREQ_RTOL
    print("\n".join(lines), f"\nfit residual {resid:.2e}")
    assert resid < FIT_RESIDUAL_MAX, f"two-mode fit residual {resid:.2e}"
    assert ok, "\n".join(lines)


def test_rk4_step_not_limited_by_spin_damping(fmu_path):
    """Same RK4 run: damping rates within 1 % of |sigma_F| (§2; body-axis RK4 would need p*dt <~ 0.15)."""
    th, modes, resid = _rk4_308(fmu_path)
    assert resid < FIT_RESIDUAL_MAX, f"two-mode fit residual {resid:.2e}"
    ok, lines = compare(modes, [("fast", th["roots"][0]), ("slow", th["roots"][1])],
                        abs(th["roots"][0].real), "RK4")
    print("\n".join(lines))
    assert ok, "\n".join(lines)
