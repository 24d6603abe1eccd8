//! Half-integer powers without `pow`: `x^(n + ½) = xⁿ √x`. With the ratio of specific heats
//! of air γ = 1.4 (= 7/5), the isentropic and normal-shock exponents γ/(γ − 1) = 7/2 and
//! 1/(γ − 1) = 5/2 are half-integers, and Sutherland's law has T^{3/2}; these replace `powf`
//! on the hot paths of the aerodynamics (issue 13: `pow` was a quarter of a right-hand side).
//! The results agree with `powf` to a few units in the last place (tested below).

/// `x^1.5` for `x ≥ 0` (NaN for `x < 0`, as `powf`).
#[inline]
pub fn pow_1_5(x: f64) -> f64 {
    x * x.sqrt()
}

/// `x^2.5` for `x ≥ 0` (NaN for `x < 0`).
#[inline]
pub fn pow_2_5(x: f64) -> f64 {
    x * x * x.sqrt()
}

/// `x^3.5` for `x ≥ 0` (NaN for `x < 0`).
#[inline]
pub fn pow_3_5(x: f64) -> f64 {
    let x2 = x * x;
    x2 * x * x.sqrt()
}

/// The exponents γ/(γ − 1) and 1/(γ − 1) for γ = 1.4, as the callers write them: a compile-time
/// check that a caller's γ is the one the half-integer forms assume.
pub const fn is_gamma_7_5(gamma: f64) -> bool {
    gamma == 1.4
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: `f64::powf` (correctly rounded to within 1 ulp in glibc); the product forms
    /// round 3 times, so ≤ 4 ulp relative.
    #[test]
    fn half_integer_powers_match_powf() {
        let tol = 4.0 * f64::EPSILON;
        for k in 0..2000 {
            let x = 1e-6 * 1.02f64.powi(k);
            for (got, want) in [
                (pow_1_5(x), x.powf(1.5)),
                (pow_2_5(x), x.powf(2.5)),
                (pow_3_5(x), x.powf(3.5)),
            ] {
                assert!(
                    ((got - want) / want).abs() <= tol,
                    "x = {x}: {got} vs {want}"
                );
            }
        }
        assert_eq!(pow_3_5(0.0), 0.0);
        assert!(pow_2_5(-1.0).is_nan());
        // γ/(γ − 1) and 1/(γ − 1) in floating point are within 1e-15 of 7/2 and 5/2.
        let g: f64 = 1.4;
        assert!((g / (g - 1.0) - 3.5).abs() < 1e-15);
        assert!((1.0 / (g - 1.0) - 2.5).abs() < 1e-15);
        assert!(is_gamma_7_5(g));
    }
}
