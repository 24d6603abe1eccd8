"""Linear-theory case A (McCoy's .308, docs/references.md §2) flown in JSBSim, for the JSBSim
comparison benchmark (``validation/bench_jsbsim.py``, issue 13 item 6) and its test.

The aircraft and the initial state are ``validation/jsbsim/mccoy308.xml`` and
``validation/jsbsim/reset_case_a.xml`` (the coefficient mapping is in
``validation/jsbsim/README.md``). ``jsbsim`` is an optional dependency
(``validation/requirements-bench.txt``): this module imports it only when a run is made.

``run_case_a`` returns the history in the FMU's names (``frames.YAW_OUTPUTS`` plus ``time``),
so ``frames.complex_yaw_of`` and the mode fits apply unchanged.
"""

from __future__ import annotations

import math
import os
import time
from typing import Dict, Mapping, Optional

import numpy as np

from .paths import VALIDATION_DIR

#: The JSBSim aircraft directory of case A.
JSBSIM_DIR = VALIDATION_DIR / "jsbsim"
MODEL = "mccoy308"
RESET = "reset_case_a"

#: JSBSim's integrator selectors (FGPropagate, ``simulation/integrator/...``) and their codes
#: (FGPropagate::eIntegrateType).
INTEGRATOR_PROPERTIES = {
    "rate/rotational": "simulation/integrator/rate/rotational",
    "rate/translational": "simulation/integrator/rate/translational",
    "position/rotational": "simulation/integrator/position/rotational",
    "position/translational": "simulation/integrator/position/translational",
}
INTEGRATORS = {"none": 0, "rect_euler": 1, "trapezoidal": 2, "ab2": 3, "ab3": 4, "ab4": 5,
               "buss1": 6, "buss2": 7, "local_linearization": 8, "ab5": 9}
INTEGRATOR_NAMES = {v: k for k, v in INTEGRATORS.items()}

#: Integrator settings of the benchmark: None keeps JSBSim's defaults (rotational rate and
#: attitude rectangular Euler, translational rate AB2, position AB3).
SETTINGS: Dict[str, Optional[Dict[str, int]]] = {
    "defaults": None,
    "all AB4": {k: INTEGRATORS["ab4"] for k in INTEGRATOR_PROPERTIES},
    "all AB5": {k: INTEGRATORS["ab5"] for k in INTEGRATOR_PROPERTIES},
}


def available() -> Optional[str]:
    """None if the ``jsbsim`` package imports, else the reason it does not."""
    try:
        import jsbsim  # noqa: F401
    except Exception as exc:  # ImportError, or a broken binary wheel
        return f"{type(exc).__name__}: {exc}"
    return None


def version() -> str:
    import jsbsim

    return getattr(jsbsim, "__version__", "?")


def integrators_text(integrators: Optional[Mapping[str, int]]) -> str:
    """E.g. ``rate/rotational=ab4, ...``; the defaults for None."""
    if integrators is None:
        return ("JSBSim defaults: rate/rotational=rect_euler, rate/translational=ab2, "
                "position/rotational=rect_euler, position/translational=ab3")
    return ", ".join(f"{k}={INTEGRATOR_NAMES[v]}" for k, v in integrators.items())


def run_case_a(dt: float, integrators: Optional[Mapping[str, int]] = None, stop_time: float = 0.1,
               output_interval: float = 1e-4) -> Dict[str, object]:
    """Fly case A in JSBSim at the fixed step ``dt`` (``output_interval`` must be a whole
    number of steps) and sample the yaw every ``output_interval``.

    Returns ``time`` and the ``YAW_OUTPUTS`` (attitude.theta, attitude.psi from JSBSim's Euler
    angles; velocity.flight_path_angle, velocity.heading from its NED velocity), plus
    ``load_s`` (FGFDMExec construction, model and reset file loading, ``run_ic``), ``run_s``
    (the stepping and sampling), ``wall_s`` (both), ``integrators`` (the codes in effect, read
    back) and ``gravity_ft_s2`` (JSBSim's gravity at the start: zero, the planet has GM = 1
    ft^3/s^2). A diverged run has non-finite samples (no exception).
    """
    quiet_env()
    import jsbsim

    per = output_interval / dt
    n_per = int(round(per))
    if n_per < 1 or abs(per - n_per) > 1e-9 * per:
        raise ValueError(f"output interval {output_interval} is not a whole number of steps {dt}")
    n_out = int(round(stop_time / output_interval))
    t0 = time.perf_counter()
    fdm = jsbsim.FGFDMExec(str(JSBSIM_DIR))
    fdm.set_debug_level(0)
    fdm.set_aircraft_path(str(JSBSIM_DIR))
    if not fdm.load_model(MODEL, False):
        raise RuntimeError(f"JSBSim could not load {JSBSIM_DIR / (MODEL + '.xml')}")
    if not fdm.load_ic(RESET, True):
        raise RuntimeError(f"JSBSim could not load {JSBSIM_DIR / (RESET + '.xml')}")
    fdm.set_dt(dt)
    for key, code in (integrators or {}).items():
        fdm[INTEGRATOR_PROPERTIES[key]] = code
    fdm.run_ic()
    t1 = time.perf_counter()
    samples = np.empty((n_out + 1, 4))
    get = fdm.get_property_value

    def sample(i: int) -> None:
        vn = get("velocities/v-north-fps")
        ve = get("velocities/v-east-fps")
        vd = get("velocities/v-down-fps")
        samples[i] = (get("attitude/theta-rad"), get("attitude/psi-rad"),
                      math.atan2(-vd, math.hypot(vn, ve)), math.atan2(ve, vn))

    sample(0)
    run = fdm.run
    for i in range(1, n_out + 1):
        for _ in range(n_per):
            run()
        sample(i)
    t2 = time.perf_counter()
    return {
        "time": np.arange(n_out + 1) * output_interval,
        "attitude.theta": samples[:, 0],
        "attitude.psi": samples[:, 1],
        "velocity.flight_path_angle": samples[:, 2],
        "velocity.heading": samples[:, 3],
        "load_s": t1 - t0,
        "run_s": t2 - t1,
        "wall_s": t2 - t0,
        "sim_time_s": get("simulation/sim-time-sec"),
        "integrators": {k: int(get(p)) for k, p in INTEGRATOR_PROPERTIES.items()},
        "gravity_ft_s2": get("accelerations/gravity-ft_sec2"),
    }


def quiet_env() -> None:
    """Ask JSBSim for no start-up banner (read when an FGFDMExec is constructed)."""
    os.environ.setdefault("JSBSIM_DEBUG", "0")
