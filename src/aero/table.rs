//! Tabulated coefficients: a rectilinear grid over (α_t, Mach, nose radius) with interpolation that is
//! C¹ in α_t (a natural cubic spline per grid line) and linear in Mach and nose radius. Values are
//! clamped to the grid edges in Mach and nose radius (the caller reports leaving the grid); α_t
//! covers [0, π] by construction.

/// A grid axis: strictly increasing node values.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub nodes: Vec<f64>,
}

impl Axis {
    pub fn new(nodes: Vec<f64>) -> Self {
        assert!(!nodes.is_empty(), "an axis needs at least one node");
        assert!(
            nodes.windows(2).all(|w| w[1] > w[0]),
            "axis nodes must increase strictly"
        );
        Self { nodes }
    }

    /// Evenly spaced nodes from `a` to `b` inclusive.
    pub fn linspace(a: f64, b: f64, n: usize) -> Self {
        if n == 1 {
            return Self::new(vec![a]);
        }
        Self::new(
            (0..n)
                .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
                .collect(),
        )
    }

    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Interval index and fraction for linear interpolation, clamped to the axis (index 0 and
    /// fraction 0 for a single node, and for NaN, which must not index out of the axis).
    pub fn locate(&self, x: f64) -> (usize, f64) {
        let n = self.nodes.len();
        if n == 1 || x.is_nan() || x <= self.nodes[0] {
            return (0, 0.0);
        }
        if x >= self.nodes[n - 1] {
            return (n - 2, 1.0);
        }
        let i = self.nodes.partition_point(|&v| v <= x) - 1;
        let i = i.min(n - 2);
        (i, (x - self.nodes[i]) / (self.nodes[i + 1] - self.nodes[i]))
    }

    /// Whether `x` lies within the axis range (inclusive).
    pub fn contains(&self, x: f64) -> bool {
        x >= self.nodes[0] && x <= self.nodes[self.nodes.len() - 1]
    }
}

/// Symmetry of a coefficient about α_t = 0 and α_t = π, which sets the spline's end conditions:
/// an even function (C_A, damping derivatives) has zero slope there, an odd one (C_N, C_m, Magnus)
/// zero curvature.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parity {
    Even,
    Odd,
}

/// Cubic-spline second derivatives for values `y` at nodes `x`, with end conditions from `parity`
/// (clamped to zero slope for even, natural for odd).
fn spline_second_derivatives(x: &[f64], y: &[f64], parity: Parity) -> Vec<f64> {
    let n = x.len();
    if n < 3 {
        return vec![0.0; n];
    }
    // Tridiagonal system a_i m_{i-1} + b_i m_i + c_i m_{i+1} = d_i (Thomas algorithm).
    let (mut a, mut b, mut c, mut d) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for i in 1..n - 1 {
        let h0 = x[i] - x[i - 1];
        let h1 = x[i + 1] - x[i];
        a[i] = h0 / 6.0;
        b[i] = (h0 + h1) / 3.0;
        c[i] = h1 / 6.0;
        d[i] = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
    }
    let (h0, hn) = (x[1] - x[0], x[n - 1] - x[n - 2]);
    match parity {
        Parity::Odd => {
            b[0] = 1.0;
            b[n - 1] = 1.0;
        }
        Parity::Even => {
            b[0] = h0 / 3.0;
            c[0] = h0 / 6.0;
            d[0] = (y[1] - y[0]) / h0;
            a[n - 1] = hn / 6.0;
            b[n - 1] = hn / 3.0;
            d[n - 1] = -(y[n - 1] - y[n - 2]) / hn;
        }
    }
    for i in 1..n {
        let w = a[i] / b[i - 1];
        b[i] -= w * c[i - 1];
        d[i] -= w * d[i - 1];
    }
    let mut m = vec![0.0; n];
    m[n - 1] = d[n - 1] / b[n - 1];
    for i in (0..n - 1).rev() {
        m[i] = (d[i] - c[i] * m[i + 1]) / b[i];
    }
    m
}

/// Most threads a table build uses.
pub const MAX_BUILD_THREADS: usize = 8;

/// Fewest nodes a build thread is given (below that the thread costs more than it saves).
const MIN_NODES_PER_THREAD: usize = 64;

/// `f(alpha, mach, nose_radius)` at every node of the grid, α fastest, then Mach, then nose
/// radius (index `((ir * n_mach) + im) * n_alpha + ia`). The nodes are shared out in contiguous
/// blocks over the available cores (`std::thread::available_parallelism`, at most
/// [`MAX_BUILD_THREADS`]); each value depends on its node only, so the values are the same, bit
/// for bit, whatever the number of threads.
pub fn node_values<T: Send>(
    alpha: &Axis,
    mach: &Axis,
    nose_radius: &Axis,
    f: impl Fn(f64, f64, f64) -> T + Sync,
) -> Vec<T> {
    let (na, nm, nr) = (alpha.len(), mach.len(), nose_radius.len());
    let n = na * nm * nr;
    // Node i: α index i % na, Mach index (i / na) % nm, radius index i / (na nm).
    let node = |i: usize| {
        (
            alpha.nodes[i % na],
            mach.nodes[(i / na) % nm],
            nose_radius.nodes[i / (na * nm)],
        )
    };
    let threads = std::thread::available_parallelism()
        .map_or(1, |p| p.get())
        .clamp(1, MAX_BUILD_THREADS)
        .min(n.div_ceil(MIN_NODES_PER_THREAD).max(1));
    let eval = |i: usize| {
        let (a, m, r) = node(i);
        f(a, m, r)
    };
    if threads <= 1 {
        return (0..n).map(eval).collect();
    }
    let block = n.div_ceil(threads);
    let eval = &eval;
    std::thread::scope(|scope| {
        let parts: Vec<_> = (0..n)
            .step_by(block)
            .map(|start| {
                scope.spawn(move || {
                    (start..(start + block).min(n))
                        .map(eval)
                        .collect::<Vec<T>>()
                })
            })
            .collect();
        parts
            .into_iter()
            .flat_map(|p| {
                p.join()
                    .unwrap_or_else(|e| std::panic::resume_unwind(e))
                    .into_iter()
            })
            .collect::<Vec<T>>()
    })
}

/// A table of `K` coefficients on (α_t, Mach, nose radius).
#[derive(Debug, Clone, PartialEq)]
pub struct CoefficientTable<const K: usize> {
    pub alpha: Axis,
    pub mach: Axis,
    pub nose_radius: Axis,
    /// values[((ir * n_mach) + im) * n_alpha + ia][k]
    values: Vec<[f64; K]>,
    /// Spline second derivatives in α, same layout.
    second: Vec<[f64; K]>,
}

impl<const K: usize> CoefficientTable<K> {
    /// Build by evaluating `f(alpha, mach, nose_radius)` at every node ([`node_values`]: in
    /// parallel, and the same bit for bit whatever the number of threads).
    pub fn build(
        alpha: Axis,
        mach: Axis,
        nose_radius: Axis,
        parity: [Parity; K],
        f: impl Fn(f64, f64, f64) -> [f64; K] + Sync,
    ) -> Self {
        let values = node_values(&alpha, &mach, &nose_radius, f);
        Self::from_values(alpha, mach, nose_radius, parity, values)
    }

    /// The table of the node values `values` (layout of [`node_values`]).
    ///
    /// # Panics
    /// If `values` does not hold one entry per node.
    pub fn from_values(
        alpha: Axis,
        mach: Axis,
        nose_radius: Axis,
        parity: [Parity; K],
        values: Vec<[f64; K]>,
    ) -> Self {
        let (na, nm, nr) = (alpha.len(), mach.len(), nose_radius.len());
        assert_eq!(values.len(), na * nm * nr, "one value per table node");
        let mut second = vec![[0.0; K]; values.len()];
        for line in 0..nm * nr {
            let base = line * na;
            for k in 0..K {
                let y: Vec<f64> = (0..na).map(|i| values[base + i][k]).collect();
                let m2 = spline_second_derivatives(&alpha.nodes, &y, parity[k]);
                for i in 0..na {
                    second[base + i][k] = m2[i];
                }
            }
        }
        Self {
            alpha,
            mach,
            nose_radius,
            values,
            second,
        }
    }

    /// Where α falls on the α axis: the interval i and the spline weights (t₁, t₂, h), the same
    /// for every line of the table (one search per [`Self::eval`]).
    #[inline]
    fn locate_alpha(&self, a: f64) -> AlphaLocation {
        let na = self.alpha.len();
        if na == 1 {
            return AlphaLocation {
                i: 0,
                t1: 1.0,
                t2: 0.0,
                h: 0.0,
            };
        }
        let x = &self.alpha.nodes;
        let a = a.clamp(x[0], x[na - 1]);
        let i = (x.partition_point(|&t| t <= a).max(1) - 1).min(na - 2);
        let h = x[i + 1] - x[i];
        AlphaLocation {
            i,
            t1: (x[i + 1] - a) / h,
            t2: (a - x[i]) / h,
            h,
        }
    }

    /// Spline value and α-derivative on one α line at `loc`.
    #[inline]
    fn along_alpha(&self, line: usize, loc: &AlphaLocation) -> ([f64; K], [f64; K]) {
        let base = line * self.alpha.len();
        let mut v = [0.0; K];
        let mut dv = [0.0; K];
        if self.alpha.len() == 1 {
            return (self.values[base], dv);
        }
        let AlphaLocation { i, t1, t2, h } = *loc;
        let (c0, c1) = (
            (t1 * t1 * t1 - t1) * h * h / 6.0,
            (t2 * t2 * t2 - t2) * h * h / 6.0,
        );
        let (d0, d1) = (
            -(3.0 * t1 * t1 - 1.0) * h / 6.0,
            (3.0 * t2 * t2 - 1.0) * h / 6.0,
        );
        let (y0s, y1s) = (&self.values[base + i], &self.values[base + i + 1]);
        let (m0s, m1s) = (&self.second[base + i], &self.second[base + i + 1]);
        for k in 0..K {
            let (y0, y1, m0, m1) = (y0s[k], y1s[k], m0s[k], m1s[k]);
            v[k] = t1 * y0 + t2 * y1 + c0 * m0 + c1 * m1;
            dv[k] = (y1 - y0) / h + d0 * m0 + d1 * m1;
        }
        (v, dv)
    }

    /// Interpolated values and their α-derivatives at (α_t, Mach, nose radius). Inlined, so a
    /// caller that drops the derivatives does not compute them.
    #[inline]
    pub fn eval(&self, alpha: f64, mach: f64, nose_radius: f64) -> ([f64; K], [f64; K]) {
        let (im, fm) = self.mach.locate(mach);
        let (ir, fr) = self.nose_radius.locate(nose_radius);
        let loc = self.locate_alpha(alpha);
        let nm = self.mach.len();
        let mut v = [0.0; K];
        let mut dv = [0.0; K];
        let corners = [
            (ir, im, (1.0 - fr) * (1.0 - fm)),
            (ir, im + 1, (1.0 - fr) * fm),
            (ir + 1, im, fr * (1.0 - fm)),
            (ir + 1, im + 1, fr * fm),
        ];
        for (r, m, w) in corners {
            if w == 0.0 {
                continue;
            }
            let (r, m) = (r.min(self.nose_radius.len() - 1), m.min(nm - 1));
            let (cv, cdv) = self.along_alpha(r * nm + m, &loc);
            for k in 0..K {
                v[k] += w * cv[k];
                dv[k] += w * cdv[k];
            }
        }
        (v, dv)
    }
}

/// A point on the α axis of a [`CoefficientTable`]: interval and cubic-spline weights.
#[derive(Debug, Clone, Copy)]
struct AlphaLocation {
    i: usize,
    t1: f64,
    t2: f64,
    h: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_nodes_and_cubic_accuracy_in_alpha() {
        let t = CoefficientTable::<2>::build(
            Axis::linspace(0.0, std::f64::consts::PI, 61),
            Axis::new(vec![5.0, 10.0, 20.0]),
            Axis::new(vec![0.01, 0.02]),
            [Parity::Odd, Parity::Even],
            |a, m, r| [a.sin() * m, a.cos() + r],
        );
        // At a node: exact.
        let a0 = t.alpha.nodes[7];
        let (v, _) = t.eval(a0, 10.0, 0.01);
        assert!((v[0] - a0.sin() * 10.0).abs() < 1e-12);
        // Between nodes (h = 3°): cubic-spline error ≈ (5/384) h⁴ max|f⁗| ≈ 1.5e-6 of the amplitude
        // (de Boor, *A Practical Guide to Splines*), derivative error O(h³); the parity end
        // conditions are exact for sin (odd) and cos (even), so no boundary layer.
        for k in 0..200 {
            let a = 0.1 + k as f64 * 0.015;
            let (v, dv) = t.eval(a, 15.0, 0.015);
            assert!((v[0] - 15.0 * a.sin()).abs() < 2e-5, "{a}");
            assert!((dv[0] - 15.0 * a.cos()).abs() < 2e-3, "{a}");
            assert!((v[1] - (a.cos() + 0.015)).abs() < 2e-5);
        }
    }

    #[test]
    fn locate_is_clamped_and_total() {
        let a = Axis::new(vec![1.0, 2.0, 4.0]);
        assert_eq!(a.locate(0.0), (0, 0.0));
        assert_eq!(a.locate(3.0), (1, 0.5));
        assert_eq!(a.locate(9.0), (1, 1.0));
        assert_eq!(a.locate(f64::NAN), (0, 0.0));
    }

    #[test]
    fn interpolant_is_c1_in_alpha_across_nodes() {
        let t = CoefficientTable::<1>::build(
            Axis::linspace(0.0, 1.0, 11),
            Axis::new(vec![1.0]),
            Axis::new(vec![1.0]),
            [Parity::Odd],
            |a, _, _| [(3.0 * a).exp()],
        );
        for i in 1..10 {
            let x = t.alpha.nodes[i];
            let (_, dl) = t.eval(x - 1e-9, 1.0, 1.0);
            let (_, dr) = t.eval(x + 1e-9, 1.0, 1.0);
            assert!((dl[0] - dr[0]).abs() < 1e-6, "derivative jump at node {i}");
        }
    }
}
