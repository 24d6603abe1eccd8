//! Gauss–Legendre quadrature on [−1, 1]: nodes and weights of the n-point rule (exact for
//! polynomials of degree ≤ 2n − 1), computed by Newton's method on Pₙ from Tricomi's initial
//! guess, and cached for n ≤ [`MAX_POINTS`].

use std::f64::consts::PI;
use std::sync::OnceLock;

/// Largest rule kept in the cache.
pub const MAX_POINTS: usize = 96;

/// Nodes (ascending) and weights of the n-point rule.
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n.div_ceil(2) {
        // Pₙ(z) and P'ₙ(z) by the three-term recurrence.
        let legendre = |z: f64| {
            let (mut p0, mut p1) = (1.0, z);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * z * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 0 { 1.0 } else { p1 };
            let pnm1 = if n == 1 { 1.0 } else { p0 };
            (pn, n as f64 * (z * pn - pnm1) / (z * z - 1.0))
        };
        let mut z = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        for _ in 0..100 {
            let (pn, dpn) = legendre(z);
            let dz = pn / dpn;
            z -= dz;
            if dz.abs() < 1e-15 {
                break;
            }
        }
        // The weight from the derivative at the converged node.
        let mut dp = legendre(z).1;
        // Odd n: the middle node is exactly 0, where P'ₙ(0) = n Pₙ₋₁(0).
        if 2 * i + 1 == n {
            z = 0.0;
            let (mut p_km1, mut p_k) = (1.0, 0.0); // P₀(0), P₁(0)
            for k in 2..=n {
                let p_next = -((k - 1) as f64) * p_km1 / k as f64;
                p_km1 = p_k;
                p_k = p_next;
            }
            // After the loop p_km1 = Pₙ₋₁(0).
            dp = n as f64 * p_km1;
        }
        x[i] = -z;
        x[n - 1 - i] = z;
        let wi = 2.0 / ((1.0 - z * z) * dp * dp);
        w[i] = wi;
        w[n - 1 - i] = wi;
    }
    (x, w)
}

/// A rule whose nodes and weights are constants, for hot loops (the compiler folds them into the
/// integrand); checked against [`gauss_legendre`] in the tests.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedRule<const N: usize> {
    /// Nodes on [−1, 1], ascending.
    pub nodes: [f64; N],
    pub weights: [f64; N],
}

/// The 4-point Gauss–Legendre rule (exact to degree 7).
pub const GAUSS_LEGENDRE_4: FixedRule<4> = FixedRule {
    nodes: [
        -0.861_136_311_594_052_6,
        -0.339_981_043_584_856_26,
        0.339_981_043_584_856_26,
        0.861_136_311_594_052_6,
    ],
    weights: [
        0.347_854_845_137_453_57,
        0.652_145_154_862_546_4,
        0.652_145_154_862_546_4,
        0.347_854_845_137_453_57,
    ],
};

/// The 8-point Gauss–Legendre rule (exact to degree 15).
pub const GAUSS_LEGENDRE_8: FixedRule<8> = FixedRule {
    nodes: [
        -0.960_289_856_497_536_2,
        -0.796_666_477_413_626_7,
        -0.525_532_409_916_329,
        -0.183_434_642_495_649_78,
        0.183_434_642_495_649_78,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_2,
    ],
    weights: [
        0.101_228_536_290_377_06,
        0.222_381_034_453_374_43,
        0.313_706_645_877_886_9,
        0.362_683_783_378_361_66,
        0.362_683_783_378_361_66,
        0.313_706_645_877_886_9,
        0.222_381_034_453_374_43,
        0.101_228_536_290_377_06,
    ],
};

/// The 16-point Gauss–Legendre rule (exact to degree 31).
pub const GAUSS_LEGENDRE_16: FixedRule<16> = FixedRule {
    nodes: [
        -0.989_400_934_991_649_9,
        -0.944_575_023_073_232_6,
        -0.865_631_202_387_831_8,
        -0.755_404_408_355_003,
        -0.617_876_244_402_643_8,
        -0.458_016_777_657_227_37,
        -0.281_603_550_779_258_9,
        -0.095_012_509_837_637_44,
        0.095_012_509_837_637_44,
        0.281_603_550_779_258_9,
        0.458_016_777_657_227_37,
        0.617_876_244_402_643_8,
        0.755_404_408_355_003,
        0.865_631_202_387_831_8,
        0.944_575_023_073_232_6,
        0.989_400_934_991_649_9,
    ],
    weights: [
        0.027_152_459_411_754_176,
        0.062_253_523_938_647_456,
        0.095_158_511_682_492_6,
        0.124_628_971_255_534_07,
        0.149_595_988_816_576_7,
        0.169_156_519_395_002_65,
        0.182_603_415_044_923_64,
        0.189_450_610_455_068_64,
        0.189_450_610_455_068_64,
        0.182_603_415_044_923_64,
        0.169_156_519_395_002_65,
        0.149_595_988_816_576_7,
        0.124_628_971_255_534_07,
        0.095_158_511_682_492_6,
        0.062_253_523_938_647_456,
        0.027_152_459_411_754_176,
    ],
};

/// The cached n-point rule (n clamped to 1..=[`MAX_POINTS`]): (nodes, weights).
pub fn rule(n: usize) -> (&'static [f64], &'static [f64]) {
    static RULES: OnceLock<Vec<(Vec<f64>, Vec<f64>)>> = OnceLock::new();
    let rules = RULES.get_or_init(|| (1..=MAX_POINTS).map(gauss_legendre).collect());
    let r = &rules[n.clamp(1, MAX_POINTS) - 1];
    (&r.0, &r.1)
}

/// ∫ₐᵇ f(s) ds by the composite rule: `panels` equal panels of the `points`-point rule.
pub fn integrate(
    a: f64,
    b: f64,
    panels: usize,
    points: usize,
    mut f: impl FnMut(f64) -> f64,
) -> f64 {
    let (x, w) = rule(points);
    let h = (b - a) / panels.max(1) as f64;
    let mut sum = 0.0;
    for k in 0..panels.max(1) {
        let lo = a + k as f64 * h;
        for (xi, wi) in x.iter().zip(w) {
            sum += wi * f(lo + 0.5 * h * (xi + 1.0));
        }
    }
    0.5 * h * sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_integrate_polynomials_of_degree_2n_minus_1_exactly() {
        // ∫₋₁¹ x^k dx = 2/(k+1) for even k, 0 for odd k.
        for n in [1, 2, 5, 8, 16, 33, 96] {
            let (x, w) = rule(n);
            assert!((w.iter().sum::<f64>() - 2.0).abs() < 1e-13, "n = {n}");
            for k in 0..(2 * n).min(40) {
                let exact = if k % 2 == 0 {
                    2.0 / (k as f64 + 1.0)
                } else {
                    0.0
                };
                let q: f64 = x.iter().zip(w).map(|(x, w)| w * x.powi(k as i32)).sum();
                assert!(
                    (q - exact).abs() < 1e-13,
                    "n = {n}, k = {k}: {q} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn five_point_rule_matches_the_tabulated_values() {
        // Abramowitz & Stegun, Table 25.4, n = 5.
        let (x, w) = rule(5);
        let tab_x = [0.906_179_845_938_664, 0.538_469_310_105_683, 0.0];
        let tab_w = [
            0.236_926_885_056_189,
            0.478_628_670_499_366,
            0.568_888_888_888_889,
        ];
        for i in 0..3 {
            assert!((x[4 - i] - tab_x[i]).abs() < 1e-15);
            assert!((w[4 - i] - tab_w[i]).abs() < 1e-15);
        }
        assert_eq!(x[2], 0.0);
    }

    /// A fixed rule against the computed one of the same size.
    fn check_fixed<const N: usize>(fixed: &FixedRule<N>) {
        let (x, w) = rule(N);
        for i in 0..N {
            let (dx, dw) = (fixed.nodes[i] - x[i], fixed.weights[i] - w[i]);
            assert!(dx.abs() <= 1e-15, "{N} points, node {i}: {dx:e}");
            assert!(dw.abs() <= 1e-15, "{N} points, weight {i}: {dw:e}");
        }
    }

    #[test]
    fn fixed_rules_equal_the_computed_ones() {
        // The constants are the rules to the last digit (numpy.polynomial.legendre.leggauss);
        // the computed rules agree to the accuracy of their Newton iteration (1e-15).
        check_fixed(&GAUSS_LEGENDRE_4);
        check_fixed(&GAUSS_LEGENDRE_8);
        check_fixed(&GAUSS_LEGENDRE_16);
    }

    #[test]
    fn composite_rule_integrates_a_smooth_function() {
        // ∫₀^π sin = 2.
        let q = integrate(0.0, PI, 4, 5, f64::sin);
        assert!((q - 2.0).abs() < 1e-12);
    }
}
