//! Moments of the Schultz-Grunow skin-friction law in closed form (issue 13): the turbulent
//! part of the boundary layer ([`super::boundary_layer`]) without a quadrature.
//!
//! The boundary layer needs, on a turbulent stretch [a, b] of running length with the local
//! Reynolds number Re* = c ℓ (c = ρ* u_e/(k μ*), 1/m),
//!
//! Mₙ(c; a, b) = ∫ₐᵇ C_f(c ℓ) ℓⁿ dℓ,  n = 0…3,  C_f(Re) = 0.370 (log₁₀ max(Re, 10³))^−2.584.
//!
//! With ℓ = e^y/c, dℓ = ℓ dy, and F(y) = C_f(e^y), Mₙ = c^−k ∫ F(y) e^{k y} dy over
//! [ln ca, ln cb], k = n + 1. One function of one variable per k does it:
//!
//! H_k(Y) = e^{−kY} ∫_{−∞}^{Y} F(y) e^{k y} dy,  so  Mₙ = b^k H_k(ln cb) − a^k H_k(ln ca).
//!
//! H_k does not depend on the flight condition or the body: it is a constant of the friction
//! law. Below the law's floor (Re ≤ 10³, Y ≤ Y₀ = ln 10³) F is the constant F₀ and H_k = F₀/k
//! exactly. Above it H_k solves H_k' = F − k H_k from H_k(Y₀) = F₀/k and is tabulated once per
//! process on a uniform grid in Y (step 1/128, up to Re = 10¹⁵, beyond the law's range of 10⁹:
//! the boundary layer flags that) with its exact derivative at every node; between nodes a
//! cubic Hermite interpolant, whose error (h⁴/384 · max|H''''|, H varying on the scale of
//! Y ≈ 7–35) is below 1e-11 relative, far below the 1e-6 of the 12-point Gauss–Legendre rule it
//! replaces. Each table interval is filled exactly: H_k(Y + h) = e^{−kh} H_k(Y) +
//! ∫ F(y) e^{−k(Y + h − y)} dy over the interval, by an 8-point Gauss–Legendre rule (the
//! integrand is smooth there; the floor's kink is a grid node).
//!
//! Outside the table (Re above 10¹⁵, a non-finite argument) [`moments`] returns `None` and the
//! caller integrates numerically. Tested against an independent composite quadrature of the law
//! (`tests::moments_match_a_fine_composite_quadrature`).

use std::sync::OnceLock;

use crate::math::quadrature::rule;

/// Coefficient and exponent of the Schultz-Grunow law C_f = 0.370 (log₁₀ Re)^−2.584 (White,
/// *Viscous Fluid Flow*, flat plate, local).
pub const SCHULTZ_GRUNOW_COEFFICIENT: f64 = 0.370;
/// See [`SCHULTZ_GRUNOW_COEFFICIENT`].
pub const SCHULTZ_GRUNOW_EXPONENT: f64 = 2.584;
/// Reynolds number below which the law is held at its value there (the law is singular at
/// Re = 1).
pub const FLOOR_REYNOLDS: f64 = 1.0e3;
/// ln [`FLOOR_REYNOLDS`] (checked in the tests).
const Y0: f64 = 6.907_755_278_982_137;
/// Grid step in Y = ln Re.
const STEP: f64 = 1.0 / 128.0;
/// Grid nodes: Y₀ … Y₀ + (NODES − 1)/128, to Re ≈ 1.1·10¹⁵.
const NODES: usize = 3_550;
/// Points of the rule that fills each table interval.
const FILL_POINTS: usize = 8;

/// The local turbulent skin friction C_f at Re (floored at [`FLOOR_REYNOLDS`]).
pub fn schultz_grunow_cf(re: f64) -> f64 {
    f_of_y(re.max(FLOOR_REYNOLDS).ln())
}

/// F(y) = C_f(e^y) (floored at Y₀). (log₁₀ Re)^−2.584 as exp(−2.584 ln log₁₀ Re): cheaper than
/// `powf`, equal to a few ulp.
fn f_of_y(y: f64) -> f64 {
    let y = y.max(Y0);
    SCHULTZ_GRUNOW_COEFFICIENT
        * (-SCHULTZ_GRUNOW_EXPONENT * (y * std::f64::consts::LOG10_E).ln()).exp()
}

/// H_k and H_k' (k = 1…4) at every grid node.
struct Table {
    /// Per node: [H₁, H₂, H₃, H₄, h·H₁', h·H₂', h·H₃', h·H₄'] (derivatives times the step).
    nodes: Vec<[f64; 8]>,
}

impl Table {
    fn build() -> Self {
        let (x, w) = rule(FILL_POINTS);
        // Offsets of the rule's points in one interval and their kernels e^{−k(h − ξ)}·w·h/2.
        let offsets: Vec<f64> = x.iter().map(|xi| 0.5 * STEP * (xi + 1.0)).collect();
        let kernel: Vec<[f64; 4]> = offsets
            .iter()
            .zip(w)
            .map(|(xi, wi)| {
                std::array::from_fn(|j| (-(j as f64 + 1.0) * (STEP - xi)).exp() * wi * 0.5 * STEP)
            })
            .collect();
        let decay: [f64; 4] = std::array::from_fn(|j| (-(j as f64 + 1.0) * STEP).exp());
        let f0 = f_of_y(Y0);
        let mut h: [f64; 4] = std::array::from_fn(|j| f0 / (j as f64 + 1.0));
        let mut nodes = Vec::with_capacity(NODES);
        for i in 0..NODES {
            let y = Y0 + i as f64 * STEP;
            let f = f_of_y(y);
            let mut node = [0.0; 8];
            for j in 0..4 {
                node[j] = h[j];
                node[4 + j] = STEP * (f - (j as f64 + 1.0) * h[j]);
            }
            nodes.push(node);
            // Next node: the exact propagation over [y, y + h].
            let fs: Vec<f64> = offsets.iter().map(|o| f_of_y(y + o)).collect();
            for j in 0..4 {
                let integral: f64 = fs.iter().zip(&kernel).map(|(f, k)| f * k[j]).sum();
                h[j] = decay[j] * h[j] + integral;
            }
        }
        Self { nodes }
    }

    fn get() -> &'static Self {
        static TABLE: OnceLock<Table> = OnceLock::new();
        TABLE.get_or_init(Table::build)
    }

    /// [H₁, H₂, H₃, H₄] at Y = ln Re, or `None` above the table.
    #[inline]
    fn eval(&self, y: f64) -> Option<[f64; 4]> {
        let u = (y - Y0) * (1.0 / STEP);
        if u <= 0.0 {
            let f0 = self.nodes[0];
            return Some([f0[0], f0[1], f0[2], f0[3]]);
        }
        if u.is_nan() || u >= (NODES - 1) as f64 {
            return None; // above the table or NaN
        }
        let i = u as usize;
        let t = u - i as f64;
        let (n0, n1) = (&self.nodes[i], &self.nodes[i + 1]);
        let s = 1.0 - t;
        let h00 = (1.0 + 2.0 * t) * s * s;
        let h10 = t * s * s;
        let h01 = t * t * (3.0 - 2.0 * t);
        let h11 = -t * t * s;
        Some(std::array::from_fn(|j| {
            h00 * n0[j] + h10 * n0[4 + j] + h01 * n1[j] + h11 * n1[4 + j]
        }))
    }
}

/// The antiderivative Pₙ(c; ℓ) = ℓ^k H_k(ln cℓ) (k = n + 1) of C_f(c ℓ) ℓⁿ for n = 0…3, so that
/// Mₙ(c; a, b) = Pₙ(c; b) − Pₙ(c; a) (module docs); 0 at ℓ = 0. `None` where c ℓ is above the
/// table (Re > 10¹⁵) or an argument is not finite or negative, or c ≤ 0.
pub fn antiderivative(c: f64, ell: f64) -> Option<[f64; 4]> {
    if !(c > 0.0 && ell >= 0.0 && (c * ell).is_finite()) {
        return None;
    }
    if ell == 0.0 {
        return Some([0.0; 4]);
    }
    let h = Table::get().eval((c * ell).ln())?;
    let mut p = ell;
    let mut out = [0.0; 4];
    for (o, hk) in out.iter_mut().zip(h) {
        *o = p * hk;
        p *= ell;
    }
    Some(out)
}

/// Mₙ(c; a, b) = ∫ₐᵇ C_f(c ℓ) ℓⁿ dℓ for n = 0…3 (module docs), 0 ≤ a ≤ b, c > 0; `None` where
/// c b is above the table (Re > 10¹⁵) or an argument is not finite.
pub fn moments(c: f64, a: f64, b: f64) -> Option<[f64; 4]> {
    if b < a {
        return None; // NaN ends: `antiderivative` refuses them
    }
    let (pa, pb) = (antiderivative(c, a)?, antiderivative(c, b)?);
    Some(std::array::from_fn(|n| pb[n] - pa[n]))
}

/// The running length where C_f(c ℓ) falls to `cf` (C_f decreases with ℓ): `None` when the law
/// never reaches `cf` above its floor (cf ≥ F₀ = C_f(10³)) or cf ≤ 0.
pub fn length_where_cf_is(c: f64, cf: f64) -> Option<f64> {
    let f0 = f_of_y(Y0);
    if !(cf > 0.0 && cf < f0 && c > 0.0) {
        return None;
    }
    // 0.370 s^−2.584 = cf  ⇒  log₁₀ Re = s = (0.370/cf)^{1/2.584}.
    let s = ((SCHULTZ_GRUNOW_COEFFICIENT / cf).ln() * (1.0 / SCHULTZ_GRUNOW_EXPONENT)).exp();
    Some((s * std::f64::consts::LN_10).exp() / c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::quadrature::integrate;

    #[test]
    fn floor_constant_is_ln_1000() {
        assert_eq!(Y0, FLOOR_REYNOLDS.ln());
    }

    /// Independent reference: the law itself by a composite 16-point rule on panels uniform in
    /// ln ℓ (the integrand is smooth in ln ℓ), split at the floor's kink.
    fn reference(c: f64, a: f64, b: f64, n: i32) -> f64 {
        let f = |l: f64| schultz_grunow_cf(c * l) * l.powi(n);
        let kink = FLOOR_REYNOLDS / c;
        let mut pieces = vec![a];
        if kink > a && kink < b {
            pieces.push(kink);
        }
        pieces.push(b);
        let mut sum = 0.0;
        for p in pieces.windows(2) {
            let (lo, hi) = (p[0], p[1]);
            if lo == 0.0 {
                // Below the floor from 0: C_f constant.
                let top = hi.min(kink);
                sum += schultz_grunow_cf(FLOOR_REYNOLDS) * top.powi(n + 1) / (n + 1) as f64;
                if hi > top {
                    sum += integrate(top, hi, 64, 16, f);
                }
                continue;
            }
            // In y = ln ℓ: ∫ f(e^y) e^y dy.
            sum += integrate(lo.ln(), hi.ln(), 64, 16, |y| f(y.exp()) * y.exp());
        }
        sum
    }

    #[test]
    fn moments_match_a_fine_composite_quadrature() {
        // Stretches of the default body and far outside it: short and long, across the floor,
        // from the stagnation point, up to Re = 1e14. The tabulated closed form must agree with
        // the quadrature of the law to 1e-10 relative (the interpolation error bound of the
        // module docs is 1e-11; the Gauss–Legendre rule it replaces was good to 1e-6), plus, for
        // a short stretch, the rounding of the difference b^k H_k(ln cb) − a^k H_k(ln ca) of two
        // nearly equal terms: 1e-14 of b^k C_f(cb).
        let cases = [
            (3.0e7, 0.07, 1.7),
            (3.0e7, 0.2, 0.2000001),
            (1.0e4, 0.01, 0.9), // crosses the floor at ℓ = 0.1
            (1.0e4, 0.0, 0.5),  // from the stagnation point
            (5.0e2, 0.1, 1.0),  // entirely below the floor
            (1.0e9, 1e-6, 2.0), // seven decades
            (5.0e13, 0.5, 1.9), // Re ≈ 1e14
        ];
        for (c, a, b) in cases {
            let m = moments(c, a, b).expect("inside the table");
            for (n, mn) in m.iter().enumerate() {
                let r = reference(c, a, b, n as i32);
                let rounding = 1e-14 * b.powi(n as i32 + 1) * schultz_grunow_cf(c * b);
                assert!(
                    (mn - r).abs() < 1e-10 * r.abs() + rounding,
                    "c = {c}, [{a}, {b}], n = {n}: {mn} vs {r}"
                );
            }
        }
    }

    #[test]
    fn outside_the_table_is_none() {
        assert!(moments(1e16, 0.1, 1.0).is_none());
        assert!(moments(f64::NAN, 0.1, 1.0).is_none());
        assert!(moments(1e6, 0.5, 0.1).is_none());
    }

    #[test]
    fn crossing_length_inverts_the_law() {
        let c = 2.0e7;
        let l = length_where_cf_is(c, 2.5e-3).expect("inside");
        assert!((schultz_grunow_cf(c * l) / 2.5e-3 - 1.0).abs() < 1e-13);
        assert!(length_where_cf_is(c, 1.0).is_none());
    }
}
