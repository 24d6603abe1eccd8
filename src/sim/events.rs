//! Events inside an accepted step: ground impact, located by root finding on the altitude of a
//! single step of the same method from the start of the step.

use crate::dynamics::{RigidBody, StateVector};
use crate::integrator::{self, Method, OdeSystem, SolverSettings};
use crate::math::roots::{illinois, Tolerance};

/// Ground impact inside the accepted step (t0, y0) → (t1, y1), with altitude(t0) ≥ 0 >
/// altitude(t1): the time and state where the altitude crosses zero, to 1e-9 s or 1e-6 m
/// (Illinois). The state is that of one step of the solver's method from y0, so it is consistent
/// with the integration.
pub fn locate_impact(
    body: &RigidBody,
    settings: &SolverSettings,
    t0: f64,
    y0: &StateVector,
    t1: f64,
    y1: &StateVector,
) -> (f64, StateVector) {
    let k1 = body.derivative(t0, y0);
    let advance = |h: f64| -> StateVector {
        match settings.method {
            Method::Rk4 => integrator::rk4_step(body, t0, y0, h),
            Method::DormandPrince54 => integrator::dopri_step(body, t0, y0, &k1, h).0,
            Method::DormandPrince853 => integrator::dop853::step(body, t0, y0, &k1, h).0,
        }
    };
    let altitude = |y: &StateVector, t: f64| body.kinematics(t, y).geodetic.altitude_m;
    let f0 = altitude(y0, t0);
    if f0 <= 0.0 {
        return (t0, *y0);
    }
    let f1 = altitude(y1, t1);
    let mut last: Option<(f64, StateVector)> = None;
    let h = illinois(
        |h| {
            let y = advance(h);
            let alt = altitude(&y, t0 + h);
            last = Some((h, y));
            alt
        },
        0.0,
        t1 - t0,
        f0,
        f1,
        Tolerance {
            x: 1e-9,
            f: 1e-6,
            max_iterations: 100,
        },
    );
    match last {
        Some((hl, y)) if hl == h => (t0 + h, y),
        _ => (t0 + h, advance(h)),
    }
}
