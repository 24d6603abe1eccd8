//! Supersonic flow past a sharp cone at zero incidence: the Taylor–Maccoll solution (perfect
//! gas), for the forebody pressure of the low-speed model ([`super::low_mach`]).
//!
//! # Equations
//! Behind an attached conical shock of angle β the flow is conical; with the velocity in units of
//! the limiting velocity, V' = V/V_max, and θ the polar angle from the cone axis (Taylor &
//! Maccoll 1933; Anderson, *Modern Compressible Flow*, 3rd ed. 2003, §10.4):
//! ```text
//! dV_r/dθ = V_θ
//! dV_θ/dθ = [V_θ² V_r − A (2 V_r + V_θ cot θ)] / (A − V_θ²),   A = (γ−1)/2 (1 − V_r² − V_θ²)
//! ```
//! integrated from the shock (θ = β, the post-shock state of the oblique-shock relations,
//! NACA Report 1135 eqs. 128–132) inwards until V_θ = 0, which is the cone surface θ_c. The
//! shock angle is found by bracketing and the Illinois method so that the surface lands on the
//! given cone: the weak (attached) solution, the first root above the Mach angle. The surface
//! pressure follows isentropically from the post-shock state.
//!
//! Integration: classical RK4 in θ with 600 steps from β towards the axis, graded quadratically
//! from the shock (the equation is stiff behind weak shocks), the surface located by linear
//! interpolation of V_θ to 0 in the last step; the pressure coefficient converges to ~1e-6.
//! Shocks weaker than β − μ = 10⁻⁶ rad (cones thinner than about 0.8° at Mach 2, 0.12° at
//! Mach 30) are not resolved: None.

use crate::math::roots::{illinois, Tolerance};

/// The cone surface state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConeFlow {
    /// Shock angle β, rad.
    pub shock_angle_rad: f64,
    /// Surface Mach number.
    pub surface_mach: f64,
    /// Surface pressure over free-stream pressure.
    pub pressure_ratio: f64,
    /// Surface pressure coefficient (p_c − p∞)/(γ p∞ M∞²/2).
    pub pressure_coefficient: f64,
}

/// Post-shock (V_r, V_θ) in units of V_max, post-shock Mach number and pressure ratio, for
/// shock angle `beta` (rad) at Mach `m`.
fn post_shock(m: f64, beta: f64, g: f64) -> (f64, f64, f64, f64) {
    let (sb, cb) = beta.sin_cos();
    let mn1 = m * sb;
    let mn1_2 = mn1 * mn1;
    let mn2_2 = (1.0 + 0.5 * (g - 1.0) * mn1_2) / (g * mn1_2 - 0.5 * (g - 1.0));
    let tan_delta =
        2.0 * cb / sb * (m * m * sb * sb - 1.0) / (m * m * (g + (2.0 * beta).cos()) + 2.0);
    let delta = tan_delta.atan();
    let m2 = mn2_2.sqrt() / (beta - delta).sin();
    let vp = (2.0 / ((g - 1.0) * m2 * m2) + 1.0).powf(-0.5);
    let p2 = 1.0 + 2.0 * g / (g + 1.0) * (mn1_2 - 1.0);
    (
        vp * (beta - delta).cos(),
        -vp * (beta - delta).sin(),
        m2,
        p2,
    )
}

/// The right-hand side at polar angle θ, given as `tan_theta` = tan θ (each step's stages need
/// only two new tangents: both midpoint stages share one, and the end of a step is the start of
/// the next).
fn rhs(tan_theta: f64, vr: f64, vt: f64, g: f64) -> (f64, f64) {
    let a = 0.5 * (g - 1.0) * (1.0 - vr * vr - vt * vt);
    let dvt = (vt * vt * vr - a * (2.0 * vr + vt / tan_theta)) / (a - vt * vt);
    (vt, dvt)
}

/// Integrate from the shock at `beta` to V_θ = 0; returns (θ_surface, V_r there), or None when
/// V_θ does not reach 0 before the axis.
fn march(beta: f64, vr0: f64, vt0: f64, g: f64) -> Option<(f64, f64)> {
    const N: usize = 600;
    let (mut th, mut vr, mut vt) = (beta, vr0, vt0);
    let mut tan_th = th.tan();
    for i in 0..N {
        // Steps graded quadratically from the shock, where the equation is stiff for weak shocks
        // (A − V_θ² → 0 as β → the Mach angle).
        let (t0, t1) = (i as f64 / N as f64, (i + 1) as f64 / N as f64);
        let h = -beta * (t1 * t1 - t0 * t0);
        let tan_mid = (th + 0.5 * h).tan();
        let tan_end = (th + h).tan();
        let (k1r, k1t) = rhs(tan_th, vr, vt, g);
        let (k2r, k2t) = rhs(tan_mid, vr + 0.5 * h * k1r, vt + 0.5 * h * k1t, g);
        let (k3r, k3t) = rhs(tan_mid, vr + 0.5 * h * k2r, vt + 0.5 * h * k2t, g);
        let (k4r, k4t) = rhs(tan_end, vr + h * k3r, vt + h * k3t, g);
        let vr1 = vr + h / 6.0 * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
        let vt1 = vt + h / 6.0 * (k1t + 2.0 * k2t + 2.0 * k3t + k4t);
        if !(vr1.is_finite() && vt1.is_finite()) {
            return None;
        }
        if vt1 >= 0.0 {
            // Linear interpolation of V_θ to 0 within the last step.
            let f = vt / (vt - vt1);
            return Some((th + f * h, vr + f * (vr1 - vr)));
        }
        th += h;
        tan_th = tan_end;
        vr = vr1;
        vt = vt1;
    }
    None
}

/// Cone angle reached from shock angle `beta` (rad) at Mach `m`, with the surface V_r and the
/// post-shock Mach number and pressure ratio.
fn cone_for_shock(m: f64, beta: f64, g: f64) -> Option<(f64, f64, f64, f64)> {
    let (vr, vt, m2, p2) = post_shock(m, beta, g);
    march(beta, vr, vt, g).map(|(th, vrs)| (th, vrs, m2, p2))
}

/// Taylor–Maccoll flow over a sharp cone of half-angle `cone_half_angle_rad` (0 < θ_c < π/2)
/// at free-stream Mach `mach` > 1 and ratio of specific heats `gamma`. None when the shock is
/// detached (no attached weak solution) or the input is not physical.
pub fn taylor_maccoll(mach: f64, cone_half_angle_rad: f64, gamma: f64) -> Option<ConeFlow> {
    solve(mach, cone_half_angle_rad, gamma, true)
}

/// [`taylor_maccoll`]; `skip_thin` skips the march at the scan points below the cone angle
/// (false: march at every scan point, the reference the skip must reproduce bit for bit).
fn solve(mach: f64, cone_half_angle_rad: f64, gamma: f64, skip_thin: bool) -> Option<ConeFlow> {
    let (m, tc, g) = (mach, cone_half_angle_rad, gamma);
    if !(m.is_finite() && m > 1.0 && tc > 0.0 && tc < 0.5 * std::f64::consts::PI && g > 1.0) {
        return None;
    }
    let mu = (1.0 / m).asin();
    // Scan the shock angle upwards (geometrically in β − μ, from 1e-6 rad above the Mach angle,
    // below which the integration from an almost-Mach wave is not resolved) to the first β whose
    // cone exceeds θ_c (the weak solution); past the detachment angle the reached cone decreases.
    let f = |beta: f64| cone_for_shock(m, beta, g).map(|(th, ..)| th - tc);
    const SCAN: usize = 240;
    let top = 0.5 * std::f64::consts::PI - 1e-9;
    let (d0, d1) = (1e-6, top - mu);
    let mut lo = mu + d0;
    let mut flo = f(lo)?;
    if flo >= 0.0 {
        // A cone thinner than the weakest resolved shock gives.
        return None;
    }
    let scan = |k: usize| mu + d0 * (d1 / d0).powf(k as f64 / SCAN as f64);
    // A shock at β ≤ θ_c reaches a cone thinner than θ_c (the surface lies inside the shock):
    // those scan points need no march, only the last of them, which becomes the lower end.
    // This finds the same bracket as scanning them all; a march that fails there falls back
    // to the full scan.
    let mut first = 1;
    let thin = (1..=SCAN).take_while(|&k| skip_thin && scan(k) < tc).last();
    if let Some(k) = thin {
        let b = scan(k);
        if let Some(fb) = f(b) {
            if fb < 0.0 {
                (lo, flo, first) = (b, fb, k + 1);
            }
        }
    }
    let mut bracket = None;
    for k in first..=SCAN {
        let b = scan(k);
        let Some(fb) = f(b) else { continue };
        if fb >= 0.0 {
            bracket = Some((lo, b, flo, fb));
            break;
        }
        lo = b;
        flo = fb;
    }
    let (a, b, fa, fb) = bracket?;
    let beta = illinois(
        |x| f(x).unwrap_or(-tc),
        a,
        b,
        fa,
        fb,
        Tolerance {
            x: 1e-13,
            f: 0.0,
            max_iterations: 100,
        },
    );
    let (_, vrs, m2, p2) = cone_for_shock(m, beta, g)?;
    let ms2 = 2.0 / (g - 1.0) * vrs * vrs / (1.0 - vrs * vrs);
    let e = g / (g - 1.0);
    let pc = p2 * ((1.0 + 0.5 * (g - 1.0) * m2 * m2) / (1.0 + 0.5 * (g - 1.0) * ms2)).powf(e);
    Some(ConeFlow {
        shock_angle_rad: beta,
        surface_mach: ms2.sqrt(),
        pressure_ratio: pc,
        pressure_coefficient: (pc - 1.0) / (0.5 * g * m * m),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weak_solution_is_attached_and_compressive() {
        let c = taylor_maccoll(3.0, 10f64.to_radians(), 1.4).unwrap();
        assert!(c.shock_angle_rad > (1.0f64 / 3.0).asin());
        assert!(c.shock_angle_rad < 30f64.to_radians());
        assert!(c.pressure_ratio > 1.0 && c.surface_mach < 3.0 && c.surface_mach > 1.0);
        // Detached: a 40° cone at Mach 1.2.
        assert!(taylor_maccoll(1.2, 40f64.to_radians(), 1.4).is_none());
        assert!(taylor_maccoll(0.9, 10f64.to_radians(), 1.4).is_none());
    }

    #[test]
    fn skipping_the_thin_shocks_finds_the_full_scans_solution() {
        // The scan points below θ_c are skipped because their cones are thinner than θ_c; the
        // full scan (a march at every point) must give the same bits, attached or not.
        for tc_deg in [3.0, 8.0, 12.5, 20.0, 35.0] {
            let mut m = 1.1f64;
            while m < 40.0 {
                let tc = f64::to_radians(tc_deg);
                assert_eq!(
                    solve(m, tc, 1.4, true),
                    solve(m, tc, 1.4, false),
                    "M {m}, {tc_deg}°"
                );
                m *= 1.6;
            }
        }
    }
}
