//! Forward-mode dual numbers: a value and `N` first partial derivatives, propagated exactly
//! through `+ − × ÷`, `sqrt`, `ln`, `powf` and the one-sided clamps the pressure models need.
//!
//! Used where a coefficient and its derivatives must come from the same expression (the
//! Embedded Newtonian integrals give C_N, C_m and their α and pitch-rate derivatives in one pass).

use std::ops::{Add, Div, Mul, Neg, Sub};

/// A value `v` with partial derivatives `d[i]` = ∂v/∂xᵢ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dual<const N: usize> {
    pub v: f64,
    pub d: [f64; N],
}

impl<const N: usize> Default for Dual<N> {
    fn default() -> Self {
        Self::constant(0.0)
    }
}

impl<const N: usize> Dual<N> {
    /// A constant (all partials zero).
    #[inline]
    pub const fn constant(v: f64) -> Self {
        Self { v, d: [0.0; N] }
    }

    /// A value with the given partials.
    #[inline]
    pub const fn new(v: f64, d: [f64; N]) -> Self {
        Self { v, d }
    }

    /// The independent variable `i` at `v` (∂/∂xᵢ = 1).
    #[inline]
    pub fn variable(v: f64, i: usize) -> Self {
        let mut d = [0.0; N];
        d[i] = 1.0;
        Self { v, d }
    }

    /// `f(self)` given `f(v) = value` and `f'(v) = slope`.
    #[inline]
    pub fn chain(self, value: f64, slope: f64) -> Self {
        Self {
            v: value,
            d: self.d.map(|x| slope * x),
        }
    }

    /// √x, with √x clamped at 0 for x ≤ 0 (and a zero slope there).
    #[inline]
    pub fn sqrt(self) -> Self {
        let s = self.v.max(0.0).sqrt();
        let k = if s > 0.0 { 0.5 / s } else { 0.0 };
        self.chain(s, k)
    }

    /// Natural logarithm.
    #[inline]
    pub fn ln(self) -> Self {
        self.chain(self.v.ln(), 1.0 / self.v)
    }

    /// xᵖ (slope 0 at x = 0). At x = 1 (the embedded-layer factors f*, g* clamped at 1 over
    /// most of an afterbody) 1ᵖ = 1 and the slope p without a `pow` call: the same bits.
    #[inline]
    pub fn powf(self, p: f64) -> Self {
        if self.v == 1.0 {
            return self.chain(1.0, p);
        }
        let y = self.v.powf(p);
        let k = if self.v != 0.0 { p * y / self.v } else { 0.0 };
        self.chain(y, k)
    }

    /// x².
    #[inline]
    pub fn sq(self) -> Self {
        self * self
    }

    /// max(x, 0) (a constant 0 where x ≤ 0).
    #[inline]
    pub fn pos(self) -> Self {
        if self.v > 0.0 {
            self
        } else {
            Self::constant(0.0)
        }
    }

    /// min(x, c) (the constant c where x ≥ c).
    #[inline]
    pub fn min_c(self, c: f64) -> Self {
        if self.v < c {
            self
        } else {
            Self::constant(c)
        }
    }
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        let mut d = self.d;
        for (x, y) in d.iter_mut().zip(o.d) {
            *x += y;
        }
        Self { v: self.v + o.v, d }
    }
}

impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        let mut d = self.d;
        for (x, y) in d.iter_mut().zip(o.d) {
            *x -= y;
        }
        Self { v: self.v - o.v, d }
    }
}

impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    /// The product rule d(ab) = a' b + a b'.
    #[inline]
    #[allow(clippy::suspicious_arithmetic_impl)]
    fn mul(self, o: Self) -> Self {
        let d = std::array::from_fn(|i| self.d[i] * o.v + self.v * o.d[i]);
        Self { v: self.v * o.v, d }
    }
}

impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    #[inline]
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.v;
        let v = self.v * inv;
        let d = std::array::from_fn(|i| (self.d[i] - v * o.d[i]) * inv);
        Self { v, d }
    }
}

impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self {
            v: -self.v,
            d: self.d.map(|x| -x),
        }
    }
}

impl<const N: usize> Add<f64> for Dual<N> {
    type Output = Self;
    #[inline]
    fn add(self, o: f64) -> Self {
        Self {
            v: self.v + o,
            ..self
        }
    }
}

impl<const N: usize> Sub<f64> for Dual<N> {
    type Output = Self;
    #[inline]
    fn sub(self, o: f64) -> Self {
        Self {
            v: self.v - o,
            ..self
        }
    }
}

impl<const N: usize> Mul<f64> for Dual<N> {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        Self {
            v: self.v * k,
            d: self.d.map(|x| x * k),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_central_differences() {
        // A composite of every operation, against a central difference with h = 1e-6
        // (truncation error O(h²) ≈ 1e-12 relative, rounding ≈ 1e-10).
        let f = |x: Dual<2>| {
            ((x.sq() * 3.0 + 1.0).ln().powf(-7.0 / 3.0) / x.sqrt() - x * 0.5 + 2.0) * (-x)
                / (x + 1.0)
        };
        let x0 = 0.7;
        let h = 1e-6;
        let fd = (f(Dual::constant(x0 + h)).v - f(Dual::constant(x0 - h)).v) / (2.0 * h);
        let y = f(Dual::variable(x0, 1));
        assert!((y.d[1] - fd).abs() < 1e-8, "{} vs {fd}", y.d[1]);
        assert_eq!(y.d[0], 0.0);
    }

    #[test]
    fn powf_at_one_is_the_general_formula() {
        // The x = 1 shortcut against f64::powf and the slope p x^(p-1) = p, and a central
        // difference (h = 1e-6: truncation ≈ 1e-12, rounding ≈ 1e-10).
        for p in [0.35, -0.5, 2.0, 1.0 / 7.0, -3.25] {
            let y = Dual::<1>::variable(1.0, 0).powf(p);
            assert_eq!(y.v, 1f64.powf(p));
            assert_eq!(y.d[0], p); // p · 1^p / 1, exactly
            let h: f64 = 1e-6;
            let fd = ((1.0 + h).powf(p) - (1.0 - h).powf(p)) / (2.0 * h);
            assert!((y.d[0] - fd).abs() < 1e-8, "p = {p}: {} vs {fd}", y.d[0]);
        }
    }

    #[test]
    fn clamps_have_zero_slope_where_they_clamp() {
        let x = Dual::<1>::variable(-2.0, 0);
        assert_eq!(x.pos(), Dual::constant(0.0));
        assert_eq!(x.sqrt().d[0], 0.0);
        assert_eq!(Dual::<1>::variable(3.0, 0).min_c(1.0), Dual::constant(1.0));
        assert_eq!(Dual::<1>::variable(0.5, 0).min_c(1.0).d[0], 1.0);
    }
}
