//! Single-step ODE integrators: adaptive Dormand–Prince 5(4) and 8(5,3), fixed-step classical RK4.
//!
//! Only single-step methods are offered: the state at a communication point is then the complete
//! solver memory (plus the proposed next step size), which is what FMU state save/restore and a
//! variable communication step need. The integrators know nothing of the vehicle: they step any
//! [`OdeSystem`].

pub mod dop853;

use nalgebra::SVector;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// A first-order system y' = f(t, y) of fixed dimension `N`.
pub trait OdeSystem<const N: usize> {
    /// Right-hand side f(t, y).
    fn derivative(&self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N>;
}

crate::choice_enum! {
    /// Integration method (`solver.method`).
    pub enum Method: "SolverMethod", "Integration method" {
        /// Dormand–Prince 5(4), adaptive step, local extrapolation (Hairer, Nørsett & Wanner,
        /// *Solving ODEs I*, §II.4–5).
        #[default]
        DormandPrince54 = 1 => ("dopri54", "Dormand-Prince 5(4), adaptive step"),
        /// Classical fourth-order Runge–Kutta with a fixed step (the last step of an interval is
        /// shortened to land exactly on its end).
        Rk4 = 2 => ("rk4", "classical RK4 with the fixed step solver.max_step"),
        /// Dormand–Prince 8(5,3), adaptive step (Hairer's DOP853: Hairer, Nørsett & Wanner,
        /// *Solving ODEs I*, §II.10): fewer right-hand sides than 5(4) at tight tolerances.
        DormandPrince853 = 3 => ("dop853", "Dormand-Prince 8(5,3), adaptive step (DOP853)"),
    }
}

/// Step-control settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SolverSettings {
    pub method: Method,
    /// Relative tolerance of the adaptive method.
    pub relative_tolerance: f64,
    /// Maximum step (adaptive) or the fixed step (RK4), s.
    pub max_step_s: f64,
    /// Step budget per simulated second (see [`STEP_ALLOWANCE`]), 1/s.
    pub max_steps_per_second: f64,
}

/// Steps every call may take besides its budget per simulated second.
pub const STEP_ALLOWANCE: u64 = 1000;

/// The smallest step the adaptive method takes at time t: 10⁻⁹ max(|t|, 1 s). Below it the
/// time itself keeps fewer than about seven significant digits of the step.
pub fn min_step_s(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

impl SolverSettings {
    /// The number of steps (accepted and rejected) an integration over `span_s` may take.
    pub fn step_budget(&self, span_s: f64) -> u64 {
        let b = STEP_ALLOWANCE as f64 + self.max_steps_per_second * span_s.max(0.0);
        if b >= u64::MAX as f64 {
            u64::MAX
        } else {
            b as u64
        }
    }
}

/// Integration failures. `component` is the index of the state component that limited the
/// step (the largest weighted error), for the caller to name.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum IntegrationError {
    #[error("the state became non-finite at t = {time_s} s (divergence)")]
    NonFinite {
        time_s: f64,
        component: Option<usize>,
    },
    #[error("step size underflow at t = {time_s} s: the step fell to {step_s:e} s, below the floor {floor_s:e} s, to meet the tolerance")]
    StepSizeUnderflow {
        time_s: f64,
        step_s: f64,
        floor_s: f64,
        component: Option<usize>,
    },
    #[error("step budget exhausted at t = {time_s} s: {steps} steps for {span_s} s of simulated time (solver.max_steps_per_second = {per_second:e} plus 1000 per call); the last step was {step_s:e} s")]
    StepBudget {
        time_s: f64,
        steps: u64,
        span_s: f64,
        per_second: f64,
        step_s: f64,
        component: Option<usize>,
    },
}

impl IntegrationError {
    /// The state component that limited the step, if known.
    pub fn component(&self) -> Option<usize> {
        match self {
            Self::NonFinite { component, .. }
            | Self::StepSizeUnderflow { component, .. }
            | Self::StepBudget { component, .. } => *component,
        }
    }
}

/// Counters of the work done, for benchmarks and diagnostics.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct StepStatistics {
    pub accepted: u64,
    pub rejected: u64,
    pub evaluations: u64,
}

// Dormand–Prince 5(4) tableau (Dormand & Prince 1980; Hairer et al., Table II.5.2).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// Error coefficients b − b̂.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

/// One Dormand–Prince step of size `h` from (t, y) with k1 = f(t, y) given.
/// Returns (y_{n+1}, k7 = f(t+h, y_{n+1}), error estimate vector).
#[allow(clippy::type_complexity)]
pub fn dopri_step<const N: usize, S: OdeSystem<N>>(
    sys: &S,
    t: f64,
    y: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
) -> (SVector<f64, N>, SVector<f64, N>, SVector<f64, N>) {
    let k2 = sys.derivative(t + C2 * h, &(y + k1 * (h * A21)));
    let k3 = sys.derivative(t + C3 * h, &(y + (k1 * A31 + k2 * A32) * h));
    let k4 = sys.derivative(t + C4 * h, &(y + (k1 * A41 + k2 * A42 + k3 * A43) * h));
    let k5 = sys.derivative(
        t + C5 * h,
        &(y + (k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * h),
    );
    let k6 = sys.derivative(
        t + h,
        &(y + (k1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * h),
    );
    let y1 = y + (k1 * B1 + k3 * B3 + k4 * B4 + k5 * B5 + k6 * B6) * h;
    let k7 = sys.derivative(t + h, &y1);
    let err = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;
    (y1, k7, err)
}

/// One classical RK4 step of size `h`.
pub fn rk4_step<const N: usize, S: OdeSystem<N>>(
    sys: &S,
    t: f64,
    y: &SVector<f64, N>,
    h: f64,
) -> SVector<f64, N> {
    let k1 = sys.derivative(t, y);
    let k2 = sys.derivative(t + 0.5 * h, &(y + k1 * (0.5 * h)));
    let k3 = sys.derivative(t + 0.5 * h, &(y + k2 * (0.5 * h)));
    let k4 = sys.derivative(t + h, &(y + k3 * h));
    y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
}

/// Number of components under step-size control: those with a finite absolute scale (an
/// infinite one marks a quadrature state that must not influence the steps).
fn controlled<const N: usize>(atol: &SVector<f64, N>) -> f64 {
    atol.iter().filter(|a| a.is_finite()).count().max(1) as f64
}

/// Weighted RMS norm of an error vector (Hairer et al. eq. II.4.11), with per-component absolute
/// scales `atol` and relative tolerance `rtol`, and the component with the largest weighted error.
/// Components with an infinite `atol` contribute nothing and are not counted.
fn error_norm<const N: usize>(
    err: &SVector<f64, N>,
    y0: &SVector<f64, N>,
    y1: &SVector<f64, N>,
    atol: &SVector<f64, N>,
    rtol: f64,
) -> (f64, usize) {
    let mut sum = 0.0;
    let (mut worst, mut worst_i) = (-1.0, 0);
    for i in 0..N {
        let sc = atol[i] + rtol * y0[i].abs().max(y1[i].abs());
        let e = err[i] / sc;
        let e2 = e * e;
        if e2 > worst || e2.is_nan() {
            worst = if e2.is_nan() { f64::INFINITY } else { e2 };
            worst_i = i;
        }
        sum += e2;
    }
    ((sum / controlled(atol)).sqrt(), worst_i)
}

/// The error norm of DOP853 (Hairer et al., §II.10, and their code `dop853.f`): the 5th-order
/// estimate `err5` scaled by the 3rd-order one `err3`, ‖e₅‖² / √(‖e₅‖² + 0.01 ‖e₃‖²) in the
/// weighted RMS norm of [`error_norm`] (an 8th-order-like estimate that stays reliable at large
/// steps), and the component with the largest weighted 5th-order error.
fn dop853_error_norm<const N: usize>(
    err5: &SVector<f64, N>,
    err3: &SVector<f64, N>,
    y0: &SVector<f64, N>,
    y1: &SVector<f64, N>,
    atol: &SVector<f64, N>,
    rtol: f64,
) -> (f64, usize) {
    let (e5, worst) = error_norm(err5, y0, y1, atol, rtol);
    let (e3, _) = error_norm(err3, y0, y1, atol, rtol);
    let deno = e5 * e5 + 0.01 * e3 * e3;
    let err = if deno > 0.0 {
        e5 * e5 / deno.sqrt()
    } else {
        e5
    };
    (err, worst)
}

/// A step that was accepted: (t0, y0) → (t1, y1).
pub struct AcceptedStep<'a, const N: usize> {
    pub t0: f64,
    pub y0: &'a SVector<f64, N>,
    pub t1: f64,
    pub y1: &'a SVector<f64, N>,
}

/// What the observer of accepted steps asks the integrator to do.
pub enum Control {
    Continue,
    /// Stop integrating; the observer has taken over the state.
    Stop,
}

/// A right-hand side already evaluated: f(`t`, `y`) = `f`. The last stage of an accepted
/// Dormand–Prince step is f at the step's end ("first same as last", FSAL); handed to the next
/// call of [`integrate_fsal`] it saves that call's first evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stage<const N: usize> {
    /// Time of the evaluation, s.
    pub t: f64,
    /// State of the evaluation.
    pub y: SVector<f64, N>,
    /// f(t, y).
    pub f: SVector<f64, N>,
}

impl<const N: usize> Stage<N> {
    /// Whether this is the evaluation at exactly (t, y): bit for bit, so that reusing it gives
    /// the same result as evaluating again (−0.0 and 0.0 differ here).
    pub fn is_at(&self, t: f64, y: &SVector<f64, N>) -> bool {
        self.t.to_bits() == t.to_bits()
            && self
                .y
                .iter()
                .zip(y.iter())
                .all(|(a, b)| a.to_bits() == b.to_bits())
    }
}

/// Integrate from `t0` to exactly `t_end` (> t0). `h_proposal` is the step proposed by the previous
/// call (0 for none) and is updated; `atol_scale` holds the per-component absolute scales, which
/// are multiplied by the relative tolerance. `observe` sees every accepted step and may stop the
/// integration (event handling). Returns the end time reached and the state there.
#[allow(clippy::too_many_arguments)]
pub fn integrate<const N: usize, S, F>(
    sys: &S,
    settings: &SolverSettings,
    atol_scale: &SVector<f64, N>,
    t0: f64,
    y0: SVector<f64, N>,
    t_end: f64,
    h_proposal: &mut f64,
    stats: &mut StepStatistics,
    observe: F,
) -> Result<(f64, SVector<f64, N>), IntegrationError>
where
    S: OdeSystem<N>,
    F: FnMut(&AcceptedStep<'_, N>) -> Control,
{
    integrate_fsal(
        sys, settings, atol_scale, t0, y0, t_end, h_proposal, stats, &mut None, observe,
    )
}

/// [`integrate`] with the right-hand side carried across calls: `fsal` on entry is a stage the
/// caller kept from the previous call (used for the first Dormand–Prince stage only when it is
/// the evaluation at exactly (`t0`, `y0`), [`Stage::is_at`]; the caller must drop it when
/// anything else the right-hand side depends on has changed). On a normal return it holds the
/// last stage of the last accepted step (the right-hand side at the returned state; `None` for
/// RK4 and when the observer stopped the integration). The results are bit-identical to
/// [`integrate`], which evaluates that stage again.
#[allow(clippy::too_many_arguments)]
pub fn integrate_fsal<const N: usize, S, F>(
    sys: &S,
    settings: &SolverSettings,
    atol_scale: &SVector<f64, N>,
    t0: f64,
    y0: SVector<f64, N>,
    t_end: f64,
    h_proposal: &mut f64,
    stats: &mut StepStatistics,
    fsal: &mut Option<Stage<N>>,
    mut observe: F,
) -> Result<(f64, SVector<f64, N>), IntegrationError>
where
    S: OdeSystem<N>,
    F: FnMut(&AcceptedStep<'_, N>) -> Control,
{
    let carried = fsal.take().filter(|s| s.is_at(t0, &y0));
    let mut t = t0;
    let mut y = y0;
    let span = t_end - t0;
    // A step shorter than this (relative to the time scale) is taken as "arrived".
    let t_eps = 4.0 * f64::EPSILON * t_end.abs().max(t0.abs()).max(1.0);
    match settings.method {
        Method::Rk4 => {
            let h_fixed = settings.max_step_s;
            // Integer step count from the interval start: no accumulation of rounding in t.
            let n_steps = (span / h_fixed - 1e-9).ceil().max(1.0);
            let budget = settings.step_budget(span);
            if n_steps > budget as f64 {
                return Err(IntegrationError::StepBudget {
                    time_s: t0,
                    steps: if n_steps >= u64::MAX as f64 {
                        u64::MAX
                    } else {
                        n_steps as u64
                    },
                    span_s: span,
                    per_second: settings.max_steps_per_second,
                    step_s: h_fixed,
                    component: None,
                });
            }
            let n_full = n_steps as u64;
            let h = span / n_full as f64;
            for k in 0..n_full {
                let ta = t0 + k as f64 * h;
                let tb = if k + 1 == n_full {
                    t_end
                } else {
                    t0 + (k + 1) as f64 * h
                };
                let y1 = rk4_step(sys, ta, &y, tb - ta);
                stats.evaluations += 4;
                stats.accepted += 1;
                if let Some(i) = y1.iter().position(|v| !v.is_finite()) {
                    return Err(IntegrationError::NonFinite {
                        time_s: tb,
                        component: Some(i),
                    });
                }
                let ctrl = observe(&AcceptedStep {
                    t0: ta,
                    y0: &y,
                    t1: tb,
                    y1: &y1,
                });
                y = y1;
                t = tb;
                if let Control::Stop = ctrl {
                    return Ok((t, y));
                }
            }
            *h_proposal = h_fixed;
            Ok((t_end, y))
        }
        Method::DormandPrince54 | Method::DormandPrince853 => {
            let high = settings.method == Method::DormandPrince853;
            // Step-size exponent 1/(q + 1) of the error estimate's order q, and the bounds of
            // the step ratio (Hairer et al.'s codes: dopri5 0.2 … 5 with 1/5, dop853 1/3 … 6
            // with 1/8).
            let (expo, fac_min, fac_max) = if high {
                (-1.0 / 8.0, 1.0 / 3.0, 6.0)
            } else {
                (-0.2, 0.2, 5.0)
            };
            let rtol = settings.relative_tolerance;
            let atol = atol_scale * rtol;
            let h_max = settings.max_step_s;
            let mut k1 = match carried {
                Some(stage) => stage.f,
                None => {
                    stats.evaluations += 1;
                    sys.derivative(t, &y)
                }
            };
            // Time at which k1 was evaluated (t, except after a stretched last step, where
            // t + h may round differently from t_end).
            let mut t_k1 = t;
            let mut h = if *h_proposal > 0.0 {
                *h_proposal
            } else {
                initial_step(sys, t, &y, &k1, &atol, rtol, h_max, -expo, stats)
            };
            h = h.min(h_max);
            let budget = settings.step_budget(span);
            let mut steps = 0u64;
            let mut limiting: Option<usize> = None;
            loop {
                let remaining = t_end - t;
                if remaining <= t_eps {
                    break;
                }
                steps += 1;
                if steps > budget {
                    return Err(IntegrationError::StepBudget {
                        time_s: t,
                        steps: steps - 1,
                        span_s: span,
                        per_second: settings.max_steps_per_second,
                        step_s: h,
                        component: limiting,
                    });
                }
                let floor = min_step_s(t);
                // Stretch slightly to avoid a sliver step; never beyond t_end.
                let last = h >= remaining * (1.0 - 1e-10);
                let h_try = if last { remaining } else { h };
                let (y1, k7, (err, worst)) = if high {
                    let (y1, k13, e5, e3) = dop853::step(sys, t, &y, &k1, h_try);
                    stats.evaluations += dop853::EVALUATIONS_PER_STEP;
                    let norm = dop853_error_norm(&e5, &e3, &y, &y1, &atol, rtol);
                    (y1, k13, norm)
                } else {
                    let (y1, k7, err_vec) = dopri_step(sys, t, &y, &k1, h_try);
                    stats.evaluations += 6;
                    let norm = error_norm(&err_vec, &y, &y1, &atol, rtol);
                    (y1, k7, norm)
                };
                limiting = Some(worst);
                if !err.is_finite() || !y1.iter().all(|v| v.is_finite()) {
                    stats.rejected += 1;
                    h = 0.25 * h_try;
                    if h < floor {
                        let bad = y1.iter().position(|v| !v.is_finite()).unwrap_or(worst);
                        return Err(IntegrationError::NonFinite {
                            time_s: t,
                            component: Some(bad),
                        });
                    }
                    continue;
                }
                if err <= 1.0 {
                    if h_try < floor && !last {
                        return Err(IntegrationError::StepSizeUnderflow {
                            time_s: t,
                            step_s: h_try,
                            floor_s: floor,
                            component: limiting,
                        });
                    }
                    stats.accepted += 1;
                    let t1 = if last { t_end } else { t + h_try };
                    let fac = if err == 0.0 {
                        fac_max
                    } else {
                        (0.9 * err.powf(expo)).clamp(fac_min, fac_max)
                    };
                    let h_next = (h_try * fac).min(h_max);
                    let ctrl = observe(&AcceptedStep {
                        t0: t,
                        y0: &y,
                        t1,
                        y1: &y1,
                    });
                    t_k1 = t + h_try;
                    t = t1;
                    y = y1;
                    k1 = k7;
                    // Keep the unclipped proposal for the next interval.
                    if !last || h_next > h {
                        h = h_next;
                    }
                    if let Control::Stop = ctrl {
                        *h_proposal = h;
                        return Ok((t, y));
                    }
                    if last {
                        break;
                    }
                } else {
                    stats.rejected += 1;
                    h = h_try * (0.9 * err.powf(expo)).clamp(fac_min, 1.0);
                    if h < floor && h < remaining {
                        return Err(IntegrationError::StepSizeUnderflow {
                            time_s: t,
                            step_s: h,
                            floor_s: floor,
                            component: limiting,
                        });
                    }
                }
            }
            *h_proposal = h;
            *fsal = Some(Stage { t: t_k1, y, f: k1 });
            Ok((t_end, y))
        }
    }
}

/// Starting step (Hairer et al., §II.4, "automatic step size selection"); `exponent` is
/// 1/(q + 1) for the method's error order q.
#[allow(clippy::too_many_arguments)]
fn initial_step<const N: usize, S: OdeSystem<N>>(
    sys: &S,
    t: f64,
    y: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    atol: &SVector<f64, N>,
    rtol: f64,
    h_max: f64,
    exponent: f64,
    stats: &mut StepStatistics,
) -> f64 {
    let sc = |i: usize| atol[i] + rtol * y[i].abs();
    let (mut d0, mut d1) = (0.0, 0.0);
    for i in 0..N {
        d0 += (y[i] / sc(i)).powi(2);
        d1 += (f0[i] / sc(i)).powi(2);
    }
    let n = controlled(atol);
    d0 = (d0 / n).sqrt();
    d1 = (d1 / n).sqrt();
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    }
    .min(h_max);
    let y1 = y + f0 * h0;
    let f1 = sys.derivative(t + h0, &y1);
    stats.evaluations += 1;
    let mut d2 = 0.0;
    for i in 0..N {
        d2 += ((f1[i] - f0[i]) / sc(i)).powi(2);
    }
    d2 = (d2 / n).sqrt() / h0;
    let h1 = if d1.max(d2) <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(exponent)
    };
    (100.0 * h0).min(h1).min(h_max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    /// Harmonic oscillator y'' = −ω² y: exact solution cos/sin.
    struct Oscillator {
        omega: f64,
    }
    impl OdeSystem<2> for Oscillator {
        fn derivative(&self, _t: f64, y: &Vector2<f64>) -> Vector2<f64> {
            Vector2::new(y[1], -self.omega * self.omega * y[0])
        }
    }

    fn run(method: Method, rtol: f64, h: f64, t_end: f64) -> Vector2<f64> {
        let sys = Oscillator { omega: 2.0 };
        let s = SolverSettings {
            method,
            relative_tolerance: rtol,
            max_step_s: h,
            max_steps_per_second: 1e6,
        };
        let mut hp = 0.0;
        let mut st = StepStatistics::default();
        let (t, y) = integrate(
            &sys,
            &s,
            &Vector2::new(1.0, 1.0),
            0.0,
            Vector2::new(1.0, 0.0),
            t_end,
            &mut hp,
            &mut st,
            |_| Control::Continue,
        )
        .unwrap();
        assert_eq!(t, t_end);
        y
    }

    #[test]
    fn dopri_meets_tolerance_on_oscillator() {
        // Analytic reference: y = cos(2t). Global error should be a small multiple of rtol.
        let y = run(Method::DormandPrince54, 1e-10, 1.0, 10.0);
        assert!((y[0] - (20.0f64).cos()).abs() < 1e-8, "{}", y[0]);
    }

    #[test]
    fn dop853_meets_tolerance_on_oscillator_with_fewer_evaluations() {
        // Analytic reference y = cos(2t); at rtol 1e-10 the 8th-order pair needs fewer
        // right-hand sides than the 5(4) pair for the same error bound.
        let sys = Oscillator { omega: 2.0 };
        let cost = |method| {
            let s = SolverSettings {
                method,
                relative_tolerance: 1e-10,
                max_step_s: 1.0,
                max_steps_per_second: 1e6,
            };
            let (mut hp, mut st) = (0.0, StepStatistics::default());
            let y0 = Vector2::new(1.0, 0.0);
            let scale = Vector2::new(1.0, 1.0);
            let (_, y) = integrate(&sys, &s, &scale, 0.0, y0, 10.0, &mut hp, &mut st, |_| {
                Control::Continue
            })
            .unwrap();
            assert!((y[0] - 20f64.cos()).abs() < 1e-8, "{method:?}: {}", y[0]);
            st.evaluations
        };
        let (dp5, dp8) = (
            cost(Method::DormandPrince54),
            cost(Method::DormandPrince853),
        );
        assert!(2 * dp8 < dp5, "dop853 {dp8} vs dopri5 {dp5} evaluations");
    }

    #[test]
    fn dop853_step_is_eighth_order() {
        // Fixed steps of the 8th-order solution: halving h cuts the global error by ≈ 2⁸ = 256
        // (order 8; Hairer et al., §II.10), and the 5th-order error estimate of one step by
        // ≈ 2⁶ (the local error of the embedded 5th-order solution, O(h⁶)).
        let sys = Oscillator { omega: 2.0 };
        let global = |h: f64| {
            let (mut t, mut y) = (0.0, Vector2::new(1.0, 0.0));
            let n = (2.0 / h).round() as usize;
            for _ in 0..n {
                let k1 = sys.derivative(t, &y);
                y = dop853::step(&sys, t, &y, &k1, h).0;
                t += h;
            }
            (y[0] - 4f64.cos()).abs()
        };
        let ratio = global(0.2) / global(0.1);
        assert!((200.0..320.0).contains(&ratio), "global ratio {ratio}");
        let y0 = Vector2::new(1.0, 0.0);
        let k1 = sys.derivative(0.0, &y0);
        let local = |h: f64| dop853::step(&sys, 0.0, &y0, &k1, h).2.norm();
        let ratio = local(0.2) / local(0.1);
        assert!(
            (50.0..80.0).contains(&ratio),
            "5th-order estimate ratio {ratio}"
        );
    }

    #[test]
    fn rk4_is_fourth_order() {
        // Halving the step must cut the error by ≈ 2⁴ = 16 (order-4 method).
        let e1 = (run(Method::Rk4, 0.0, 0.02, 2.0)[0] - 4.0f64.cos()).abs();
        let e2 = (run(Method::Rk4, 0.0, 0.01, 2.0)[0] - 4.0f64.cos()).abs();
        let ratio = e1 / e2;
        assert!((14.0..18.0).contains(&ratio), "ratio {ratio}");
    }

    #[test]
    fn splitting_an_interval_agrees_to_tolerance() {
        let sys = Oscillator { omega: 2.0 };
        let s = SolverSettings {
            method: Method::DormandPrince54,
            relative_tolerance: 1e-10,
            max_step_s: 1.0,
            max_steps_per_second: 1e6,
        };
        let scale = Vector2::new(1.0, 1.0);
        let mut st = StepStatistics::default();
        let mut hp = 0.0;
        let (_, whole) = integrate(
            &sys,
            &s,
            &scale,
            0.0,
            Vector2::new(1.0, 0.0),
            3.0,
            &mut hp,
            &mut st,
            |_| Control::Continue,
        )
        .unwrap();
        let mut y = Vector2::new(1.0, 0.0);
        let mut hp = 0.0;
        for k in 0..300 {
            let (_, y1) = integrate(
                &sys,
                &s,
                &scale,
                k as f64 * 0.01,
                y,
                (k + 1) as f64 * 0.01,
                &mut hp,
                &mut st,
                |_| Control::Continue,
            )
            .unwrap();
            y = y1;
        }
        assert!((whole - y).norm() < 1e-8);
    }

    /// y' = −λ y (component 1 stiff), whose explicit stability limit h ≈ 3.3/λ lies far below the
    /// step floor.
    struct Stiff {
        lambda: f64,
    }
    impl OdeSystem<2> for Stiff {
        fn derivative(&self, _t: f64, y: &Vector2<f64>) -> Vector2<f64> {
            Vector2::new(-y[0], -self.lambda * y[1])
        }
    }

    fn stiff_run(lambda: f64, per_second: f64) -> Result<(f64, Vector2<f64>), IntegrationError> {
        let s = SolverSettings {
            method: Method::DormandPrince54,
            relative_tolerance: 1e-8,
            max_step_s: 1.0,
            max_steps_per_second: per_second,
        };
        let (mut hp, mut st) = (0.0, StepStatistics::default());
        integrate(
            &Stiff { lambda },
            &s,
            &Vector2::new(1.0, 1.0),
            0.0,
            Vector2::new(1.0, 1.0),
            1.0,
            &mut hp,
            &mut st,
            |_| Control::Continue,
        )
    }

    #[test]
    fn a_step_below_the_floor_is_an_underflow_naming_the_component() {
        // λ = 1e12: stable steps ≈ 3e-12 s, below the floor 1e-9 s at t < 1 s.
        match stiff_run(1e12, 1e12) {
            Err(IntegrationError::StepSizeUnderflow {
                step_s,
                floor_s,
                component,
                ..
            }) => {
                assert!(step_s < floor_s && floor_s == 1e-9, "{step_s} {floor_s}");
                assert_eq!(component, Some(1), "the stiff component limits the step");
            }
            other => panic!("expected an underflow, got {other:?}"),
        }
    }

    #[test]
    fn the_step_budget_stops_a_costly_integration() {
        // λ = 1e6: stable steps ≈ 3e-6 s, i.e. ~3e5 steps for 1 s; a budget of 1e4 per second
        // (plus 1000) stops it, naming the stiff component.
        match stiff_run(1e6, 1e4) {
            Err(IntegrationError::StepBudget {
                steps, component, ..
            }) => {
                assert_eq!(steps, 11_000);
                assert_eq!(component, Some(1));
            }
            other => panic!("expected the budget error, got {other:?}"),
        }
        // With a budget that suffices the same problem is integrated.
        let (t, y) = stiff_run(1e6, 1e6).unwrap();
        assert_eq!(t, 1.0);
        assert!((y[0] - (-1.0f64).exp()).abs() < 1e-6, "{}", y[0]);
    }
}
