"""The JSBSim model of linear-theory case A (validation/jsbsim/, the comparison benchmark of
issue 13 item 6, validation/bench_jsbsim.py) reproduces the linear-theory modes.

Reference: the exact roots of the epicyclic equation (linear theory, McCoy, *Modern Exterior
Ballistics*, 1999, ch. 10; docs/references.md §2), ``epicyclic(**CASE_308)``. JSBSim flies the
0.1 s case with all Adams–Bashforth-4 integrators at dt = 2.5e-6 s (sampled every 1e-4 s),
about 0.5 s of wall time. Skipped without the optional ``jsbsim`` package
(validation/requirements-bench.txt).
"""

from __future__ import annotations

import pytest

pytest.importorskip("jsbsim")

from hyperspin_validation import jsbsim_case  # noqa: E402
from hyperspin_validation.frames import complex_yaw_of  # noqa: E402
from hyperspin_validation.linear_theory import CASE_308, epicyclic  # noqa: E402
from hyperspin_validation.modes import fit_exponentials  # noqa: E402

DT = 2.5e-6
# Fast-mode damping σ_F within 0.1 % of |σ_F| of linear theory (McCoy ch. 10): the benchmark's
# criterion. Measured 2e-5 at this dt (3e-5 at 1e-6 s: the floor of the 1° nonlinear run against
# the linear roots), so the margin is ~50x and a model error (a sign, a d/V vs d/2V factor) fails.
SIGMA_F_FRAC = 1e-3
# Fast-mode frequency ω_F within 0.05 % of linear theory: measured 2.2e-4, the same offset the
# HyperSpin FMU shows on this case (2.4e-4), i.e. the run at 1° against the linear roots, not
# the integration.
OMEGA_F_RTOL = 5e-4
# Slow mode: the §2 tolerances of tests/reference/test_linear_theory.py (frequencies 0.5 %,
# damping rates 1 % of |σ_F|).
FREQ_RTOL = 5e-3
DAMP_FRAC = 1e-2


def test_jsbsim_case_a_reproduces_linear_theory():
    exact_fast, exact_slow = epicyclic(**CASE_308)["roots"]
    r = jsbsim_case.run_case_a(DT, jsbsim_case.SETTINGS["all AB4"])
    assert r["sim_time_s"] == pytest.approx(0.1, abs=DT / 10)
    assert abs(r["gravity_ft_s2"]) < 1e-12, "the planet of mccoy308.xml has no gravity"
    modes = sorted((s for s, _ in fit_exponentials(r["time"], complex_yaw_of(r), 2)), key=lambda s: -s.imag)
    fast, slow = modes
    sf = abs(exact_fast.real)
    assert abs(fast.real - exact_fast.real) <= SIGMA_F_FRAC * sf, (fast, exact_fast)
    assert fast.imag == pytest.approx(exact_fast.imag, rel=OMEGA_F_RTOL)
    assert slow.imag == pytest.approx(exact_slow.imag, rel=FREQ_RTOL)
    assert abs(slow.real - exact_slow.real) <= DAMP_FRAC * sf, (slow, exact_slow)
