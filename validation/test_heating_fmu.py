"""Heating and ablation through the FMU (issue 4, "what must be shown" items 1 and 3, and bad input).

Everything here goes through the binary: the reference correlations are evaluated in this file
from their published forms (validation references section 5) at the FMU's own outputs, never by
calling the model's code.

Case: the thesis's alpha = 0 transit, flown 3-DOF (``dynamics.point_mass = true``,
``initial.angle_of_attack = 0``) from the defaults -- 10 km/s at sea level, 20 deg flight-path
angle, Embedded Newtonian aerodynamics, graphite nose with ablation and radiation on.

Conventions the independent computations rely on (documented in src/thermal/convective.rs):
perfect air with gamma = 1.4 and R = 287.05287 J/(kg K), so c_p = gamma R/(gamma - 1);
h_w = c_p T_w, H_0 = c_p T_inf + V^2/2.
"""

from __future__ import annotations

import math

import pytest

from conftest import ERROR, OK, WARNING, status_name

POINT_MASS = {"dynamics.point_mass": True, "initial.angle_of_attack": 0.0}

GAMMA = 1.4
R_AIR = 287.05287
CP_AIR = GAMMA * R_AIR / (GAMMA - 1.0)
SIGMA = 5.670374419e-8
ATM = 101325.0

TAUBER_C = 1.83e-4  # Tauber (NASA TP-2914), thesis 5.1.1, SI
SUTTON_GRAVES_C = 1.7415e-4  # Sutton-Graves (NASA TR R-376), SI

LAUNCH_OUTPUTS = [
    "atmosphere.density", "atmosphere.temperature", "velocity.airspeed", "thermal.nose_radius",
    "thermal.q_convective_unblown", "thermal.q_convective", "thermal.shock_temperature",
    "thermal.stagnation_pressure", "thermal.goulard",
]


def _launch(make_slave, start=None):
    s = make_slave()
    assert s.component is not None, s.log_text()
    s.initialize({**POINT_MASS, **(start or {})})
    st, v = s.get(LAUNCH_OUTPUTS + ["thermal.wall_temperature"])
    s.expect_ok(st, "fmi2GetReal at t = 0")
    return v


@pytest.fixture
def launch(make_slave):
    return _launch(make_slave)


# ------------------------------------------------------------------------------------------------
# 1. correlations against their published forms at the launch point
# ------------------------------------------------------------------------------------------------


def test_launch_tauber_hot_wall_exact(launch):
    rho, v, rn = launch["atmosphere.density"], launch["velocity.airspeed"], launch["thermal.nose_radius"]
    h_w = CP_AIR * launch["thermal.wall_temperature"]
    h_0 = CP_AIR * launch["atmosphere.temperature"] + 0.5 * v * v
    q_tauber = TAUBER_C * math.sqrt(rho / rn) * v**3 * (1.0 - h_w / h_0)
    assert launch["thermal.q_convective_unblown"] == pytest.approx(q_tauber, rel=1e-9)
    # sanity of the point itself: 10 km/s, sea level, r_n = 0.13 r_b of a 0.65 m body
    assert v == pytest.approx(1e4, rel=1e-9)
    assert rn == pytest.approx(0.13 * 0.325, rel=1e-12)


def test_launch_sutton_graves_within_constant_ratio(launch):
    rho, v, rn = launch["atmosphere.density"], launch["velocity.airspeed"], launch["thermal.nose_radius"]
    q_sg = SUTTON_GRAVES_C * math.sqrt(rho / rn) * v**3
    ratio = launch["thermal.q_convective_unblown"] / q_sg
    band = TAUBER_C / SUTTON_GRAVES_C  # 1.0508: the two published constants
    assert 1.0 / band <= ratio <= band, f"q_unblown / q_SG = {ratio:.4f}, allowed [{1 / band:.4f}, {band:.4f}]"
    # the cold-wall part alone is exactly the ratio of the constants
    h_w = CP_AIR * launch["thermal.wall_temperature"]
    h_0 = CP_AIR * launch["atmosphere.temperature"] + 0.5 * v * v
    cold = launch["thermal.q_convective_unblown"] / (1.0 - h_w / h_0)
    assert cold / q_sg == pytest.approx(band, rel=1e-9)


def test_launch_blowing_reduces_convective_heating(launch):
    assert 0.0 < launch["thermal.q_convective"] < launch["thermal.q_convective_unblown"]


def test_launch_goulard_matches_thesis(launch):
    # thesis 7.2.6: Gamma = 7.5e-3 at launch; +-5 % (issue 4, item 1)
    assert launch["thermal.goulard"] == pytest.approx(7.5e-3, rel=0.05)
    # and it is 7.2.6.1 evaluated at the FMU's own T_s, rho, U
    t, rho, u = launch["thermal.shock_temperature"], launch["atmosphere.density"], launch["velocity.airspeed"]
    assert launch["thermal.goulard"] == pytest.approx(2 * SIGMA * t**4 / (0.5 * rho * u**3), rel=1e-6)


def _post_shock_temperature(h_0, p0_pa, log):
    h_r = 3.6e7 * (1.0 - log(p0_pa / ATM / 100.0) / 6.0)
    return 8000.0 * (h_0 / h_r) ** (2.0 / 3.0)


def test_launch_shock_temperature(launch):
    """Thesis: "on the order of 14,000 K" behind the shock at launch; the errata state that 5.2.3 read
    with the natural logarithm reproduces it and the log10 reading does not.

    Tolerance: the thesis gives the value to two significant figures, so the band is its rounding
    interval 14,000 +- 500 K. That band is tight enough to reject the log10 reading (about 11,400 K
    here, 19 % low) and loose enough for the 14,200 K that reproduces the thesis's Goulard number
    (validation references 5). T_s itself is then checked against 5.2.3 evaluated here at the FMU's
    stagnation pressure and stagnation enthalpy."""
    t_s = launch["thermal.shock_temperature"]
    assert t_s == pytest.approx(14_000.0, abs=500.0)
    v = launch["velocity.airspeed"]
    h_0 = CP_AIR * launch["atmosphere.temperature"] + 0.5 * v * v
    p0 = launch["thermal.stagnation_pressure"]
    assert t_s == pytest.approx(_post_shock_temperature(h_0, p0, math.log), rel=1e-9)
    t_log10 = _post_shock_temperature(h_0, p0, math.log10)
    assert abs(t_log10 - 14_000.0) > 500.0, "the band must discriminate the two readings of 'log'"


# ------------------------------------------------------------------------------------------------
# 3. coupling: ablation on vs off after the transit
# ------------------------------------------------------------------------------------------------

TRANSIT_OUTPUTS = [
    "position.altitude", "velocity.airspeed", "aero.ca", "vehicle.current_mass", "thermal.nose_radius",
    "thermal.nose_radius_ratio", "thermal.mass_lost", "thermal.mass_lost_convective",
    "thermal.mass_lost_radiative", "thermal.heat_absorbed",
]
STEP = 0.01


def _transit(make_slave, start, stop_time=60.0, exit_altitude=100e3, sample_time=20.0):
    """Fly until the first communication point above exit_altitude (or stop_time); returns the final
    outputs, the outputs at sample_time, and the parameters read after initialisation."""
    s = make_slave()
    assert s.component is not None, s.log_text()
    s.initialize({**POINT_MASS, **start}, stop_time=stop_time)
    _, params = s.get(["thermal.heat_of_ablation", "thermal.nose_density", "vehicle.cone_half_angle",
                       "vehicle.diameter", "vehicle.mass"])
    st, first = s.get(TRANSIT_OUTPUTS)
    s.expect_ok(st, "fmi2GetReal at t = 0")
    sample = None
    n = int(round(stop_time / STEP))
    for k in range(n):
        st = s.do_step(k * STEP, STEP)
        assert st in (OK, WARNING), f"fmi2DoStep at t = {k * STEP} returned {status_name(st)}\n{s.log_text()}"
        if (k + 1) == int(round(sample_time / STEP)):
            _, sample = s.get(TRANSIT_OUTPUTS)
        if (k + 1) % 10 == 0 or k == n - 1:
            _, alt = s.get_real(["position.altitude"])
            if alt[0] > exit_altitude:
                break
    st, last = s.get(TRANSIT_OUTPUTS)
    s.expect_ok(st, "fmi2GetReal at the end")
    return first, sample, last, params


@pytest.fixture(scope="module")
def transits(request):
    # module-scoped runs through the function-scoped factory are not possible; build a local one
    extracted = request.getfixturevalue("extracted_fmu")
    md = request.getfixturevalue("model_description")
    from conftest import Slave

    made = []

    def factory(**kw):
        s = Slave(extracted, md, **kw)
        made.append(s)
        return s

    on = _transit(factory, {"thermal.ablation": True})
    off = _transit(factory, {"thermal.ablation": False})
    yield on, off
    for s in made:
        s.free()


def _nose_volume_coefficient(theta):
    """V_removed = K r_n^3 for a sphere tangent to a cone of half-angle theta: the sharp cone up to
    the tangency plane minus the spherical cap (per unit r_n: r_t = cos theta, x_t = cos^2/sin theta,
    cap height 1 - sin theta)."""
    s, c = math.sin(theta), math.cos(theta)
    h = 1.0 - s
    return math.pi / 3.0 * (c * c) * (c * c / s) - math.pi / 3.0 * h * h * (3.0 - h)


def test_transit_reaches_exit(transits):
    (_, _, on, _), (_, _, off, _) = transits
    assert on["position.altitude"] > 100e3 and off["position.altitude"] > 100e3


def test_ablation_blunts_lightens_and_changes_drag(transits):
    (on0, _, on, _), (off0, _, off, _) = transits
    assert on["thermal.nose_radius"] > off["thermal.nose_radius"]
    assert off["thermal.nose_radius"] == off0["thermal.nose_radius"]  # non-ablating wall keeps its shape
    assert on["vehicle.current_mass"] < off["vehicle.current_mass"]
    assert off["vehicle.current_mass"] == off0["vehicle.current_mass"]
    assert off["thermal.mass_lost"] == 0.0 and off["thermal.heat_absorbed"] == 0.0
    # a blunter sphere-cone has more axial force in the Newtonian family
    assert on["aero.ca"] > off["aero.ca"]
    assert on["aero.ca"] / off["aero.ca"] - 1.0 > 1e-3


def test_ablation_mass_heat_radius_consistent(transits):
    (on0, _, on, p), _ = transits
    m = on["thermal.mass_lost"]
    assert m > 0.0
    # energy bookkeeping: mass lost = absorbed heat / heat of ablation
    assert m == pytest.approx(on["thermal.heat_absorbed"] / p["thermal.heat_of_ablation"], rel=1e-6)
    # split adds up
    assert on["thermal.mass_lost_convective"] + on["thermal.mass_lost_radiative"] == pytest.approx(m, rel=1e-9)
    # the dynamics see the lost mass
    assert on0["vehicle.current_mass"] - on["vehicle.current_mass"] == pytest.approx(m, rel=1e-6)
    # the nose radius is the shape-preserving recession of exactly that mass
    k = _nose_volume_coefficient(p["vehicle.cone_half_angle"])
    m_geom = p["thermal.nose_density"] * k * (on["thermal.nose_radius"] ** 3 - on0["thermal.nose_radius"] ** 3)
    assert m_geom == pytest.approx(m, rel=1e-6)
    assert on["thermal.nose_radius_ratio"] == pytest.approx(on["thermal.nose_radius"] / (p["vehicle.diameter"] / 2), rel=1e-12)


def test_ablated_drag_is_that_of_the_blunter_nose(transits, make_slave):
    """The C_A change is the one the aerodynamics give for the grown r_n: non-ablating FMUs started
    at the flight condition sampled at t = 20 s (altitude, speed, hence Mach) with the initial and
    with the ablated nose-radius ratio bracket the change.

    Tolerance: in flight the Embedded Newtonian C_A comes from the aero table's nose-radius axis
    (a few nodes, linear interpolation), whereas a non-ablating start evaluates the table at its
    own single r_n node; Newtonian cap drag grows like r_n^2, so the linear interpolation
    over-estimates between nodes. Measured: +0.14 % on C_A at r_n/r_b = 0.152 (2.4 % of the
    ablation-induced change). Allowed: 0.5 % on C_A and 5 % on the change."""
    (_, sample, _, _), _ = transits

    def ca_at(ratio):
        s = make_slave()
        s.initialize({
            **POINT_MASS,
            "thermal.ablation": False,
            "vehicle.nose_radius_ratio": ratio,
            "initial.altitude": sample["position.altitude"],
            "initial.speed": sample["velocity.airspeed"],
        })
        st, v = s.get(["aero.ca", "velocity.airspeed"])
        s.expect_ok(st, "fmi2GetReal")
        assert v["velocity.airspeed"] == pytest.approx(sample["velocity.airspeed"], rel=1e-9)
        return v["aero.ca"]

    ca_grown = ca_at(sample["thermal.nose_radius_ratio"])
    ca_initial = ca_at(0.13)
    assert sample["thermal.nose_radius_ratio"] > 0.14
    assert sample["aero.ca"] == pytest.approx(ca_grown, rel=5e-3)
    assert sample["aero.ca"] - ca_initial == pytest.approx(ca_grown - ca_initial, rel=0.05)
    assert ca_grown > ca_initial


# ------------------------------------------------------------------------------------------------
# bad input
# ------------------------------------------------------------------------------------------------


def _init_status(make_slave, start):
    s = make_slave()
    assert s.component is not None, s.log_text()
    assert s.setup_experiment() == OK
    st_set = s.set({**POINT_MASS, **start})
    st_enter = s.enter_initialization_mode()
    st_exit = s.exit_initialization_mode() if st_enter == OK else None
    return s, st_set, st_enter, st_exit


def test_wall_temperature_above_shock_temperature_20000K(make_slave):
    # 20,000 K is above the 14,077 K post-shock temperature at launch (and above the 10,000 K cap)
    s, st_set, st_enter, st_exit = _init_status(make_slave, {"thermal.wall_temperature": 20_000.0})
    assert st_set == OK and st_enter == OK
    assert st_exit == ERROR, f"fmi2ExitInitializationMode returned {status_name(st_exit)}\n{s.log_text()}"
    s.assert_logged(ERROR, "thermal.wall_temperature", "20000")


def test_wall_temperature_above_shock_temperature_at_slow_launch(make_slave):
    # below the 10,000 K cap but above T_s (about 4,550 K at 5 km/s at sea level): the launch-condition check
    s, st_set, st_enter, st_exit = _init_status(make_slave, {"thermal.wall_temperature": 5000.0,
                                                              "initial.speed": 5000.0})
    assert st_exit == ERROR, f"fmi2ExitInitializationMode returned {status_name(st_exit)}\n{s.log_text()}"
    s.assert_logged(ERROR, "thermal.wall_temperature", "post-shock")


def test_negative_emissivity_is_an_error(make_slave):
    s = make_slave()
    assert s.setup_experiment() == OK
    st = s.set({"thermal.emissivity": -0.1})
    if st == OK:  # accepted by the setter: then initialisation must refuse it
        assert s.enter_initialization_mode() == OK
        st = s.exit_initialization_mode()
    assert st == ERROR, f"negative emissivity gave {status_name(st)}\n{s.log_text()}"
    s.assert_logged(ERROR, "thermal.emissivity")


def test_nonpositive_heat_of_ablation_is_an_error(make_slave):
    s = make_slave()
    assert s.setup_experiment() == OK
    st = s.set({"thermal.heat_of_ablation": 0.0})
    if st == OK:
        assert s.enter_initialization_mode() == OK
        st = s.exit_initialization_mode()
    assert st == ERROR, f"zero heat of ablation gave {status_name(st)}\n{s.log_text()}"
    s.assert_logged(ERROR, "thermal.heat_of_ablation")
