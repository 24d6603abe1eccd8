//! Aerodynamics below the hypersonic range: a component build-up valid from Mach 0 to the low
//! hypersonic range and at any total angle of attack 0 ≤ α_t ≤ π, blended into the Newtonian
//! models by [`super::surface::SurfaceModel`] over the Mach band `aero.low_mach.mach_low` …
//! `mach_high` (docs/model.html, "Low-speed aerodynamics").
//!
//! # Normal force and moment (Allen & Perkins 1951; Jorgensen 1973, 1977)
//! Slender-body (potential) term with Jorgensen's empirical factor cos(α/2), plus the viscous
//! crossflow integrated along the body:
//! ```text
//! C_N,pot = (A_b/A_r) sin 2α cos(α/2)
//! C_m,pot = [V_b − A_b (L − x_cg)] / (A_r d) · sin 2α cos(α/2)          (about the cg, nose-up +)
//! f_cf(s) = −½ ρ η C_dc(M_c, Re_c) |c(s)| c(s) · 2 r(s)                  (force per unit length)
//! c(s)    = v_⊥ − (s − x_cg) (ω_⊥ × x̂)                                  (local crossflow velocity)
//! ```
//! v_⊥ is the crossflow part of the velocity of the cg relative to the air, s the station behind
//! the tip, r(s) the local radius, M_c = |c|/a and Re_c = ρ|c| 2r/μ the local crossflow Mach and
//! Reynolds numbers. At ω = 0 the crossflow term is the classical
//! `η C_dc (A_p/A_r) sin²α` acting at the planform centroid; with rotation it is the exact
//! strip integral of the same law, so a tumbling body (|ω_⊥| L/V of order 10 after the tumble of
//! the default case) gets its crossflow damping without linearisation. The integral is split
//! where |c(s)| is smallest, so the kink of |c|c is a quadrature node.
//!
//! # Crossflow drag coefficient of a circular cylinder, C_dc(M_c, Re_c)
//! * subcritical, M_c ≤ 0.4: 1.2 (Gowen & Perkins, NACA TN 2960, 1953; Roshko 1961);
//! * 0.4 → 1.0: cubic rise (zero slope at both ends) to the measured maximum 2.1 at M_c = 1
//!   (Gowen & Perkins);
//! * M_c ≥ 1.5: `(2/3) C_pmax(M_c) + (2/γ)/M_c²` — modified-Newtonian windward side with the
//!   Rayleigh pitot C_pmax and a leeward side at vacuum; 1.337 at M_c = 2.9 against the measured
//!   "about 1.34" (Gowen & Perkins), and the modified-Newtonian crossflow drag (2/3)C_pmax of
//!   the hypersonic model for M_c → ∞;
//! * 1.0 → 1.5: cubic Hermite (value and slope matched at both ends);
//! * supercritical Reynolds numbers (option `aero.low_mach.crossflow_reynolds`): below
//!   M_c = 0.3, C_dc falls from 1.2 at Re_c ≤ 2·10⁵ to the transcritical 0.7 of Roshko (1961)
//!   at Re_c ≥ 3.5·10⁶ (smoothstep in log Re; the narrow drag-crisis minimum of 0.2–0.4 is not
//!   modelled); the reduction fades out between M_c = 0.3 and 0.6, where shock-induced
//!   separation takes over (no Reynolds effect in the compressible data of Gowen & Perkins).
//!
//! The finite-length factor η (Allen & Perkins) is `aero.low_mach.crossflow_factor` (default
//! 0.7, their value for a fineness ratio of about 10) for subsonic crossflow and rises to 1 for
//! supersonic crossflow (Jorgensen), smoothstep between M_c = 0.8 and 1.2.
//!
//! # Damping
//! The potential term gives slender-body pitch damping and the normal force due to pitch rate
//! (Bryson 1953; derivation in docs/model.html):
//! `C_mq + C_mα̇ = −2 (A_b/A_r) ((L − x_cg)/d)² g(α)`, `C_Nq = 2 (A_b/A_r) (L − x_cg)/d · g(α)`,
//! per q d/V, applied to ω_⊥ as a damping sum (no separate α̇ term), with
//! `g(α) = max(cos α, 0) cos(α/2)`: the slender-body damping is driven by the axial velocity
//! V cos α, and base-first (α > 90°) the trailing end is the pointed nose, of zero area, which
//! carries none. The crossflow adds its own damping through c(s).
//!
//! # Axial force (zero-yaw drag curve, pressure part; skin friction is the boundary-layer model's)
//! `C_A = C_A0(M) cos²α` for α ≤ 90° (Jorgensen) and `−C_A0,rev(M) cos²α` base-first, with
//! * forebody: supersonic (M ≥ 1.2, attached cone shock) the Taylor–Maccoll cone pressure on the
//!   cone frustum ([`super::conical`]) plus modified Newtonian on the spherical cap,
//!   `C_pmax (r_n/r_b)² (1 − sin⁴θ_c)/2`; subsonic (M ≤ 0.8) `0.8 sin²θ_c` (cone–cylinder
//!   junction of angle θ_c; Hoerner, *Fluid-Dynamic Drag*, 1965, p. 3-12, as used by OpenRocket);
//!   a cubic Hermite in M across the transonic range;
//! * base: McCoy's MC DRAG correlation (BRL-TR-02293, 1981), fitted to range data of projectiles
//!   for Mach 0.5–5: `p_b/p∞ = P₂ P₄`, `P₂ = 1/(1 + 0.1875M² + 0.0531M⁴)` (M < 1),
//!   `1/(1 + 0.2477M² + 0.0345M⁴)` (M > 1; the two joined by a smoothstep over M 0.95–1.05),
//!   `P₄ = 1 + 0.09 M² (1 − exp(L_n − L))` (lengths in calibres, L_n the nose length; no
//!   boattail), `C_Db = (2/(γM²)) (1 − p_b/p∞)`;
//! * base-first: the flat base leads: `C_A0,rev = 0.82 C_pmax(M)` (Hoerner's 0.82 for a long
//!   flat-faced cylinder in axial flow, scaled with the stagnation-pressure coefficient).
//!
//! The body used is the initial one (the nose recession of the ablating cap, a few mm, is
//! neglected here).

use std::sync::OnceLock;

use nalgebra::Vector3;

use super::conical::taylor_maccoll;
use super::magnus::sutherland_viscosity;
use super::newtonian::{cpmax_rayleigh, Coefficients};
use super::{incidence_frame, AeroInput, LoadParts, Wrench};
use crate::math::quadrature::GAUSS_LEGENDRE_16;
use crate::vehicle::{BodyShape, Segment};

const GAMMA: f64 = 1.4;

/// Subcritical crossflow drag coefficient of a circular cylinder (Gowen & Perkins 1953).
pub const CROSSFLOW_CD_SUBCRITICAL: f64 = 1.2;
/// Maximum crossflow drag coefficient, at crossflow Mach 1 (Gowen & Perkins 1953).
pub const CROSSFLOW_CD_SONIC: f64 = 2.1;
/// Transcritical crossflow drag coefficient, Re ≥ 3.5·10⁶ (Roshko 1961).
pub const CROSSFLOW_CD_TRANSCRITICAL: f64 = 0.7;
/// Hoerner's axial drag coefficient of a long flat-faced cylinder (base-first flight).
pub const FLAT_FACE_CD: f64 = 0.82;
/// Subsonic forebody pressure drag per sin² of the nose–body junction angle (Hoerner).
pub const JUNCTION_DRAG_FACTOR: f64 = 0.8;

/// Options of the low-speed model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowMachOptions {
    /// Allen–Perkins finite-length factor η for subsonic crossflow (→ 1 for supersonic crossflow).
    pub crossflow_factor: f64,
    /// Supercritical-Reynolds reduction of the crossflow drag at low crossflow Mach numbers.
    pub crossflow_reynolds: bool,
}

impl Default for LowMachOptions {
    fn default() -> Self {
        Self {
            crossflow_factor: 0.7,
            crossflow_reynolds: true,
        }
    }
}

fn smoothstep(t: f64) -> f64 {
    let t = t.clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Cubic Hermite on [x0, x1] with values y and slopes dy.
fn hermite(x: f64, x0: f64, x1: f64, y0: f64, y1: f64, d0: f64, d1: f64) -> f64 {
    let h = x1 - x0;
    let t = ((x - x0) / h).clamp(0.0, 1.0);
    let (t2, t3) = (t * t, t * t * t);
    (2.0 * t3 - 3.0 * t2 + 1.0) * y0
        + (t3 - 2.0 * t2 + t) * h * d0
        + (-2.0 * t3 + 3.0 * t2) * y1
        + (t3 - t2) * h * d1
}

/// Supersonic crossflow drag: modified-Newtonian windward side, leeward side at vacuum.
fn crossflow_cd_supersonic(mach_c: f64) -> f64 {
    2.0 / 3.0 * cpmax_rayleigh(mach_c, GAMMA) + 2.0 / (GAMMA * mach_c * mach_c)
}

/// Crossflow drag coefficient of a circular cylinder at crossflow Mach number `mach_c` and
/// crossflow Reynolds number `reynolds_c` (on the local diameter); `reynolds_effect` enables the
/// supercritical reduction (module docs).
pub fn crossflow_drag_coefficient(mach_c: f64, reynolds_c: f64, reynolds_effect: bool) -> f64 {
    let m = mach_c.abs();
    let base = if m <= 0.4 {
        CROSSFLOW_CD_SUBCRITICAL
    } else if m <= 1.0 {
        hermite(
            m,
            0.4,
            1.0,
            CROSSFLOW_CD_SUBCRITICAL,
            CROSSFLOW_CD_SONIC,
            0.0,
            0.0,
        )
    } else if m < 1.5 {
        // Value and slope of the supersonic law at Mach 1.5 (constants, computed once).
        static JOIN: OnceLock<(f64, f64)> = OnceLock::new();
        let (y1, d1) = *JOIN.get_or_init(|| {
            let h = 1e-4;
            (
                crossflow_cd_supersonic(1.5),
                (crossflow_cd_supersonic(1.5 + h) - crossflow_cd_supersonic(1.5 - h)) / (2.0 * h),
            )
        });
        hermite(m, 1.0, 1.5, CROSSFLOW_CD_SONIC, y1, 0.0, d1)
    } else {
        crossflow_cd_supersonic(m)
    };
    if !reynolds_effect || m >= CROSSFLOW_REYNOLDS_MAX_MACH {
        return base;
    }
    let re = reynolds_c.abs().max(1.0);
    // The smoothstep is 0 up to Re_c = 2e5 and 1 from 3.5e6: the logarithm only between.
    let t = if re <= 2.0e5 {
        0.0
    } else if re >= 3.5e6 {
        1.0
    } else {
        smoothstep((re.ln() - 2.0e5f64.ln()) / (3.5e6f64.ln() - 2.0e5f64.ln()))
    };
    let k = 1.0 - t * (1.0 - CROSSFLOW_CD_TRANSCRITICAL / CROSSFLOW_CD_SUBCRITICAL);
    let w = 1.0 - smoothstep((m - 0.3) / 0.3);
    base * (1.0 - w * (1.0 - k))
}

/// Quadrature stations per body piece in the crossflow integral (the 16-point rule).
const STATIONS_PER_PIECE: usize = GAUSS_LEGENDRE_16.nodes.len();

/// Crossflow Mach number from which C_dc has no Reynolds-number effect.
const CROSSFLOW_REYNOLDS_MAX_MACH: f64 = 0.6;

/// Crossflow finite-length factor η at crossflow Mach `mach_c` for subsonic value `eta_sub`.
pub fn crossflow_factor(mach_c: f64, eta_sub: f64) -> f64 {
    eta_sub + (1.0 - eta_sub) * smoothstep((mach_c.abs() - 0.8) / 0.4)
}

/// McCoy's MC DRAG base-drag coefficient (no boattail) at Mach `mach` for a body of length
/// `length_cal` and nose length `nose_cal` (calibres).
pub fn base_drag_mccoy(mach: f64, length_cal: f64, nose_cal: f64) -> f64 {
    let m = mach.abs().max(0.01);
    let m2 = m * m;
    let p2_sub = 1.0 / (1.0 + 0.1875 * m2 + 0.0531 * m2 * m2);
    let p2_sup = 1.0 / (1.0 + 0.2477 * m2 + 0.0345 * m2 * m2);
    let t = smoothstep((m - 0.95) / 0.1);
    let p2 = (1.0 - t) * p2_sub + t * p2_sup;
    let p4 = 1.0 + 0.09 * m2 * (1.0 - (nose_cal - length_cal).exp());
    (2.0 / (GAMMA * m2) * (1.0 - p2 * p4)).max(0.0)
}

/// One quadrature station of the crossflow integral: station s (m behind the tip), local radius
/// r (m) and the weight of ds (m).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Station {
    s: f64,
    r: f64,
    w: f64,
}

/// An axial piece of the body for the crossflow integral.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Piece {
    /// Spherical cap of radius `radius` from the tip to `s1`.
    Cap { radius: f64, s1: f64 },
    /// Frustum or cylinder: linear radius from r0 at s0 to r1 at s1.
    Linear { s0: f64, r0: f64, s1: f64, r1: f64 },
}

/// The low-speed model of one body about one centre of gravity.
#[derive(Debug, Clone, PartialEq)]
pub struct LowMachModel {
    pub options: LowMachOptions,
    /// Reference (base) diameter d, m.
    pub diameter_m: f64,
    /// Centre of gravity, m behind the tip.
    pub cg_from_nose_m: f64,
    /// Body length L, m.
    pub length_m: f64,
    /// Body volume V_b, m³.
    pub volume_m3: f64,
    /// Base area over reference area.
    pub base_area_ratio: f64,
    /// Planform area A_p = ∫ 2r ds, m², and its centroid, m behind the tip.
    pub planform_area_m2: f64,
    pub planform_centroid_m: f64,
    /// Nose (cap + cone) length, m.
    pub nose_length_m: f64,
    cone_half_angle_rad: f64,
    /// (r_n/r_b)² (1 − sin⁴θ_c)/2: the cap's modified-Newtonian axial force per C_pmax.
    cap_factor: f64,
    /// 1 − (r_t/r_b)²: the cone frustum's frontal area over the reference area.
    cone_annulus: f64,
    pieces: Vec<Piece>,
    /// The quadrature stations of the unsplit pieces (the crossflow integral without rotation,
    /// where c(s) is the same at every station).
    stations: Vec<Station>,
    /// ∫ 2r (s − x_cg) ds over those stations, m³ (the crossflow moment arm without rotation).
    planform_moment_m3: f64,
    /// Taylor–Maccoll cone C_p at Mach nodes (attached from the first node on).
    cone_nodes: Vec<(f64, f64)>,
}

impl LowMachModel {
    /// The model for `body` with the cg at `cg_from_nose_m`, with the cone pressure tabulated up
    /// to at least `max_mach`.
    pub fn new(
        body: &BodyShape,
        cg_from_nose_m: f64,
        options: LowMachOptions,
        max_mach: f64,
    ) -> Self {
        let rb = 0.5 * body.diameter_m;
        let a_ref = std::f64::consts::PI * rb * rb;
        let mut pieces = Vec::new();
        let mut r_t = 0.0;
        for seg in &body.segments {
            match *seg {
                Segment::SphericalCap { radius_m, s1_m } => {
                    if radius_m > 0.0 && s1_m > 0.0 {
                        pieces.push(Piece::Cap {
                            radius: radius_m,
                            s1: s1_m,
                        });
                        r_t = seg.radius_at_m(s1_m);
                    }
                }
                Segment::Cone { s0_m, s1_m, .. } | Segment::Cylinder { s0_m, s1_m, .. } => {
                    if s1_m > s0_m {
                        pieces.push(Piece::Linear {
                            s0: s0_m,
                            r0: seg.radius_at_m(s0_m),
                            s1: s1_m,
                            r1: seg.radius_at_m(s1_m),
                        });
                    }
                }
            }
        }
        let mut m = Self {
            options,
            diameter_m: body.diameter_m,
            cg_from_nose_m,
            length_m: body.length_m,
            volume_m3: 0.0,
            base_area_ratio: 1.0,
            planform_area_m2: 0.0,
            planform_centroid_m: 0.0,
            nose_length_m: body.shoulder_station_m(),
            cone_half_angle_rad: body.cone_half_angle_rad,
            cap_factor: {
                let rn = body.nose_radius_m / rb;
                let s4 = body.cone_half_angle_rad.sin().powi(4);
                0.5 * rn * rn * (1.0 - s4)
            },
            cone_annulus: 1.0 - (r_t / rb).powi(2),
            pieces,
            stations: Vec::new(),
            planform_moment_m3: 0.0,
            cone_nodes: Vec::new(),
        };
        let (mut vol, mut ap, mut ap1) = (0.0, 0.0, 0.0);
        let mut r_end = 0.0;
        m.stations = m.stations_all();
        for st in &m.stations {
            vol += std::f64::consts::PI * st.r * st.r * st.w;
            ap += 2.0 * st.r * st.w;
            ap1 += 2.0 * st.r * st.w * st.s;
        }
        if let Some(Piece::Linear { r1, .. }) = m.pieces.last() {
            r_end = *r1;
        } else if let Some(Piece::Cap { radius, s1 }) = m.pieces.last() {
            r_end = (radius * radius - (radius - s1).powi(2)).max(0.0).sqrt();
        }
        m.volume_m3 = vol;
        m.planform_area_m2 = ap;
        m.planform_moment_m3 = m
            .stations
            .iter()
            .map(|st| 2.0 * st.r * st.w * (st.s - cg_from_nose_m))
            .sum();
        m.planform_centroid_m = if ap > 0.0 { ap1 / ap } else { 0.0 };
        m.base_area_ratio = std::f64::consts::PI * r_end * r_end / a_ref;
        m.cone_nodes =
            super::shared_tables::shared_cone_table(body.cone_half_angle_rad, max_mach, cone_table);
        m
    }

    /// Reference area π d²/4, m².
    pub fn reference_area_m2(&self) -> f64 {
        0.25 * std::f64::consts::PI * self.diameter_m * self.diameter_m
    }

    /// Quadrature stations of [a, b] within a piece (16-point Gauss–Legendre; the cap in its
    /// polar angle, regular at the tip), handed to `f`.
    /// The `STATIONS_PER_PIECE` stations of `piece` between `a` and `b`.
    fn for_stations(piece: &Piece, a: f64, b: f64, mut f: impl FnMut(Station)) {
        let gl = &GAUSS_LEGENDRE_16;
        match *piece {
            Piece::Cap { radius, .. } => {
                let eta = |s: f64| (1.0 - s / radius).clamp(-1.0, 1.0).acos();
                let (e0, e1) = (eta(a), eta(b));
                for (x, wk) in gl.nodes.iter().zip(gl.weights) {
                    let e = e0 + 0.5 * (e1 - e0) * (x + 1.0);
                    let (se, ce) = e.sin_cos();
                    f(Station {
                        s: radius * (1.0 - ce),
                        r: radius * se,
                        w: 0.5 * (e1 - e0) * wk * radius * se,
                    });
                }
            }
            Piece::Linear { s0, r0, s1, r1 } => {
                let slope = (r1 - r0) / (s1 - s0);
                for (x, wk) in gl.nodes.iter().zip(gl.weights) {
                    let s = a + 0.5 * (b - a) * (x + 1.0);
                    f(Station {
                        s,
                        r: r0 + slope * (s - s0),
                        w: 0.5 * (b - a) * wk,
                    });
                }
            }
        }
    }

    fn span(piece: &Piece) -> (f64, f64) {
        match *piece {
            Piece::Cap { s1, .. } => (0.0, s1),
            Piece::Linear { s0, s1, .. } => (s0, s1),
        }
    }

    fn stations_all(&self) -> Vec<Station> {
        let mut out = Vec::with_capacity(STATIONS_PER_PIECE * self.pieces.len());
        for p in &self.pieces {
            let (a, b) = Self::span(p);
            Self::for_stations(p, a, b, |st| out.push(st));
        }
        out
    }

    /// Taylor–Maccoll cone pressure coefficient at Mach `mach` (≥ the first attached node).
    fn cone_cp(&self, mach: f64) -> f64 {
        let n = &self.cone_nodes;
        if n.is_empty() {
            // No attached solution (very blunt cone): modified Newtonian.
            return cpmax_rayleigh(mach, GAMMA) * self.cone_half_angle_rad.sin().powi(2);
        }
        if mach <= n[0].0 {
            return n[0].1;
        }
        let last = n.len() - 1;
        if mach >= n[last].0 {
            return n[last].1;
        }
        let i = n.partition_point(|p| p.0 <= mach) - 1;
        let slope = |j: usize| -> f64 {
            if j == 0 {
                (n[1].1 - n[0].1) / (n[1].0 - n[0].0)
            } else if j == last {
                (n[last].1 - n[last - 1].1) / (n[last].0 - n[last - 1].0)
            } else {
                (n[j + 1].1 - n[j - 1].1) / (n[j + 1].0 - n[j - 1].0)
            }
        };
        hermite(
            mach,
            n[i].0,
            n[i + 1].0,
            n[i].1,
            n[i + 1].1,
            slope(i),
            slope(i + 1),
        )
    }

    /// Supersonic forebody pressure drag (cone frustum + cap).
    fn forebody_supersonic(&self, mach: f64) -> f64 {
        self.cone_cp(mach) * self.cone_annulus + self.cap_factor * cpmax_rayleigh(mach, GAMMA)
    }

    /// Lower end of the supersonic forebody model (1.2, or the first attached Mach node).
    fn supersonic_start(&self) -> f64 {
        self.cone_nodes.first().map_or(1.2, |n| n.0.max(1.2))
    }

    /// Forebody pressure drag coefficient C_A,fore(M) at zero yaw.
    pub fn forebody_drag(&self, mach: f64) -> f64 {
        let m = mach.abs();
        let sub = JUNCTION_DRAG_FACTOR * self.cone_half_angle_rad.sin().powi(2);
        let m1 = self.supersonic_start();
        if m <= 0.8 {
            sub
        } else if m < m1 {
            let h = 1e-3;
            let y1 = self.forebody_supersonic(m1);
            let d1 = (self.forebody_supersonic(m1 + h) - y1) / h;
            hermite(m, 0.8, m1, sub, y1, 0.0, d1)
        } else {
            self.forebody_supersonic(m)
        }
    }

    /// Base drag coefficient C_Db(M) (McCoy).
    pub fn base_drag(&self, mach: f64) -> f64 {
        let d = self.diameter_m;
        base_drag_mccoy(mach, self.length_m / d, self.nose_length_m / d) * self.base_area_ratio
    }

    /// Zero-yaw axial-force coefficient (pressure part) C_A0(M), nose first.
    pub fn zero_yaw_axial(&self, mach: f64) -> f64 {
        self.forebody_drag(mach) + self.base_drag(mach)
    }

    /// Zero-yaw axial-force coefficient base first, C_A0,rev(M) (positive: drag).
    pub fn base_first_axial(&self, mach: f64) -> f64 {
        FLAT_FACE_CD * cpmax_rayleigh(mach, GAMMA) * self.base_area_ratio
    }

    /// C_A at total angle of attack `alpha_t` (rad) and Mach `mach`.
    pub fn axial(&self, mach: f64, alpha_t: f64) -> f64 {
        let c = alpha_t.cos();
        if alpha_t <= 0.5 * std::f64::consts::PI {
            self.zero_yaw_axial(mach) * c * c
        } else {
            -self.base_first_axial(mach) * c * c
        }
    }

    /// Potential (slender-body) C_N and C_m about the cg at `alpha_t`.
    pub fn potential(&self, alpha_t: f64) -> (f64, f64) {
        let f = (2.0 * alpha_t).sin() * (0.5 * alpha_t).cos();
        let d = self.diameter_m;
        let cn = self.base_area_ratio * f;
        let cm = (self.volume_m3 / self.reference_area_m2()
            - self.base_area_ratio * (self.length_m - self.cg_from_nose_m))
            / d
            * f;
        (cn, cm)
    }

    /// Slender-body C_Nq and damping sum C_mq + C_mα̇ (per q d/V) at `alpha_t`.
    pub fn potential_damping(&self, alpha_t: f64) -> (f64, f64) {
        let g = alpha_t.cos().max(0.0) * (0.5 * alpha_t).cos();
        let arm = (self.length_m - self.cg_from_nose_m) / self.diameter_m;
        (
            2.0 * self.base_area_ratio * arm * g,
            -2.0 * self.base_area_ratio * arm * arm * g,
        )
    }

    /// The crossflow strip integral: force and moment about the cg (N, N·m) for the crossflow
    /// velocity of the cg `v_perp` (x component ignored) and `b = ω_⊥ × x̂` (local crossflow
    /// `c(s) = v_perp − (s − x_cg) b`), air density, speed of sound and viscosity.
    pub fn crossflow(
        &self,
        v_perp: &Vector3<f64>,
        b: &Vector3<f64>,
        density_kg_m3: f64,
        speed_of_sound_m_s: f64,
        viscosity_pa_s: f64,
    ) -> Wrench {
        let vp = Vector3::new(0.0, v_perp.y, v_perp.z);
        let bp = Vector3::new(0.0, b.y, b.z);
        let b2 = bp.norm_squared();
        if b2 == 0.0 {
            return self.uniform_crossflow(&vp, density_kg_m3, speed_of_sound_m_s, viscosity_pa_s);
        }
        // Station of the smallest |c(s)| (a quadrature break).
        let s_star = if b2 > 0.0 {
            Some(self.cg_from_nose_m + vp.dot(&bp) / b2)
        } else {
            None
        };
        let eta_sub = self.options.crossflow_factor;
        let re_on = self.options.crossflow_reynolds;
        let a_inv = if speed_of_sound_m_s > 0.0 {
            1.0 / speed_of_sound_m_s
        } else {
            0.0
        };
        let mu = viscosity_pa_s.max(1e-30);
        let mut force = Vector3::zeros();
        let mut moment = Vector3::zeros();
        let mut add = |st: Station| {
            let arm = st.s - self.cg_from_nose_m;
            let c = vp - arm * bp;
            let cn = c.norm();
            if cn <= 0.0 {
                return;
            }
            let mc = cn * a_inv;
            let re = density_kg_m3 * cn * 2.0 * st.r / mu;
            let cd = crossflow_drag_coefficient(mc, re, re_on);
            let eta = crossflow_factor(mc, eta_sub);
            let f = c * (-0.5 * density_kg_m3 * eta * cd * cn * 2.0 * st.r * st.w);
            force += f;
            // r_p × f with r_p = −arm x̂ (f has no x component).
            moment += Vector3::new(0.0, arm * f.z, -arm * f.y);
        };
        // The stations of the unsplit pieces are the precomputed ones (`stations_all`).
        let stored = self.stations.chunks_exact(STATIONS_PER_PIECE);
        for (p, stations) in self.pieces.iter().zip(stored) {
            let (a, e) = Self::span(p);
            match s_star {
                Some(x) if x > a && x < e => {
                    Self::for_stations(p, a, x, &mut add);
                    Self::for_stations(p, x, e, &mut add);
                }
                _ => stations.iter().for_each(|st| add(*st)),
            }
        }
        Wrench::new(force, moment)
    }

    /// [`Self::crossflow`] without rotation: c(s) = v_⊥ at every station, so M_c and η are the
    /// same along the body, and so is C_dc unless its Reynolds-number effect applies (then
    /// evaluated per station). Same stations and sums as the general case.
    fn uniform_crossflow(
        &self,
        vp: &Vector3<f64>,
        density_kg_m3: f64,
        speed_of_sound_m_s: f64,
        viscosity_pa_s: f64,
    ) -> Wrench {
        let cn = vp.norm();
        if cn <= 0.0 {
            return Wrench::new(Vector3::zeros(), Vector3::zeros());
        }
        let mc = if speed_of_sound_m_s > 0.0 {
            cn / speed_of_sound_m_s
        } else {
            0.0
        };
        let eta = crossflow_factor(mc, self.options.crossflow_factor);
        let k = -0.5 * density_kg_m3 * eta * cn;
        let re_on = self.options.crossflow_reynolds;
        // (∫ C_dc 2r ds, ∫ C_dc 2r (s − x_cg) ds) over the stations.
        let (area, first) = if !re_on || mc >= CROSSFLOW_REYNOLDS_MAX_MACH {
            let cd = crossflow_drag_coefficient(mc, 0.0, false);
            (cd * self.planform_area_m2, cd * self.planform_moment_m3)
        } else {
            let mu = viscosity_pa_s.max(1e-30);
            self.stations.iter().fold((0.0, 0.0), |(a, f), st| {
                let re = density_kg_m3 * cn * 2.0 * st.r / mu;
                let w = crossflow_drag_coefficient(mc, re, true) * 2.0 * st.r * st.w;
                (a + w, f + w * (st.s - self.cg_from_nose_m))
            })
        };
        let force = vp * (k * area);
        let m = k * first;
        Wrench::new(force, Vector3::new(0.0, m * vp.z, -m * vp.y))
    }

    /// Loads of the low-speed model by contribution (pressure, damping; no Magnus, no friction),
    /// and its static C_N at ω = 0 (for the ablation side force). None at zero speed or density.
    pub fn loads(&self, input: &AeroInput) -> Option<(LoadParts, f64)> {
        let v = input.velocity_air_m_s;
        let speed = v.norm();
        let a = input.speed_of_sound_m_s;
        if !(speed > 0.0 && input.density_kg_m3 > 0.0 && a > 0.0) {
            return None;
        }
        let (_, e_v, e_m, sin_a, cos_a) = incidence_frame(&v);
        let alpha = sin_a.atan2(cos_a);
        let mach = speed / a;
        let d = self.diameter_m;
        let qs = 0.5 * input.density_kg_m3 * speed * speed * self.reference_area_m2();
        let d_v = d / speed;
        let xh = Vector3::x();
        let w = input.angular_velocity_rad_s;
        let w_perp = Vector3::new(0.0, w.y, w.z);
        let ca = self.axial(mach, alpha);
        let (cnp, cmp) = self.potential(alpha);
        let (cnq, cmq) = self.potential_damping(alpha);
        let mu = sutherland_viscosity(input.temperature_k);
        let v_perp = Vector3::new(0.0, v.y, v.z);
        let rho = input.density_kg_m3;
        let cf = self.crossflow(&v_perp, &w_perp.cross(&xh), rho, a, mu);
        let cf0 = self.crossflow(&v_perp, &Vector3::zeros(), rho, a, mu);
        let pressure = Wrench::new(
            qs * (-ca * xh - cnp * e_v + d_v * cnq * w_perp.cross(&xh)) + cf.force_n,
            qs * d * cmp * e_m + cf0.moment_nm,
        );
        let damping = Wrench::new(
            Vector3::zeros(),
            qs * d * d_v * cmq * w_perp + (cf.moment_nm - cf0.moment_nm),
        );
        let cn_static = cnp - cf0.force_n.dot(&e_v) / qs;
        Some((
            LoadParts {
                pressure,
                damping,
                ..LoadParts::default()
            },
            cn_static,
        ))
    }

    /// Static C_A, C_N, C_m in the α_t plane at speed `speed` (canonical frame: v̂ = (cos α, 0,
    /// sin α), pitch about +y), with pitch rate `q_hat = q d/V`.
    fn plane_coefficients(
        &self,
        input: &AeroInput,
        speed: f64,
        alpha: f64,
        q_hat: f64,
    ) -> (f64, f64, f64) {
        let v = speed * Vector3::new(alpha.cos(), 0.0, alpha.sin());
        let q = q_hat * speed / self.diameter_m;
        let i = AeroInput {
            velocity_air_m_s: v,
            angular_velocity_rad_s: Vector3::new(0.0, q, 0.0),
            ..*input
        };
        let Some((parts, _)) = self.loads(&i) else {
            return (0.0, 0.0, 0.0);
        };
        let t = parts.total();
        let qs = 0.5 * input.density_kg_m3 * speed * speed * self.reference_area_m2();
        (
            -t.force_n.x / qs,
            -t.force_n.z / qs,
            t.moment_nm.y / (qs * self.diameter_m),
        )
    }

    /// Coefficients at the flow state of `input` (its speed, α_t, density, temperature, speed
    /// of sound; rates zero), in the conventions of [`Coefficients`]: derivatives by central
    /// differences (α step 10⁻⁴ rad, one-sided at 0 and π; q d/V step 10⁻⁶). The damping sum is
    /// reported as C_mq (C_mα̇ = 0: the low-speed model applies the sum to ω_⊥).
    pub fn coefficients(&self, input: &AeroInput) -> Coefficients {
        let v = input.velocity_air_m_s;
        let speed = v.norm();
        if !(speed > 0.0 && input.density_kg_m3 > 0.0 && input.speed_of_sound_m_s > 0.0) {
            return Coefficients::default();
        }
        let (_, _, _, sin_a, cos_a) = incidence_frame(&v);
        let alpha = sin_a.atan2(cos_a);
        let (ca, cn, cm) = self.plane_coefficients(input, speed, alpha, 0.0);
        let h = 1e-4;
        let (a0, a1) = ((alpha - h).max(0.0), (alpha + h).min(std::f64::consts::PI));
        let (_, cn0, cm0) = self.plane_coefficients(input, speed, a0, 0.0);
        let (_, cn1, cm1) = self.plane_coefficients(input, speed, a1, 0.0);
        let (cn_alpha, cm_alpha) = ((cn1 - cn0) / (a1 - a0), (cm1 - cm0) / (a1 - a0));
        // The crossflow is ∝ q|q| at α = 0: a small rate step keeps its contribution (∝ step) at
        // the 1e-3 level.
        let hq = 1e-6;
        let (_, cnqm, cmqm) = self.plane_coefficients(input, speed, alpha, -hq);
        let (_, cnqp, cmqp) = self.plane_coefficients(input, speed, alpha, hq);
        let s_cg = self.cg_from_nose_m;
        let d = self.diameter_m;
        let x_cp_m = if cn.abs() > 1e-10 {
            s_cg - cm * d / cn
        } else if cn_alpha.abs() > 1e-10 {
            s_cg - cm_alpha * d / cn_alpha
        } else {
            s_cg
        };
        Coefficients {
            ca,
            cn,
            cm,
            cn_alpha,
            cm_alpha,
            cn_q: (cnqp - cnqm) / (2.0 * hq),
            cm_q: (cmqp - cmqm) / (2.0 * hq),
            cn_alphadot: 0.0,
            cm_alphadot: 0.0,
            x_cp_m,
        }
    }
}

/// Mach nodes of the Taylor–Maccoll table.
fn cone_mach_nodes(max_mach: f64) -> Vec<f64> {
    let mut v: Vec<f64> = (12..=20).map(|i| f64::from(i) * 0.1).collect();
    v.extend((1..=12).map(|i| 2.0 + 0.25 * f64::from(i)));
    v.extend((1..=10).map(|i| 5.0 + 0.5 * f64::from(i)));
    let mut m = 11.0;
    while m <= max_mach.max(10.0) + 1.0 {
        v.push(m);
        m += 1.0;
    }
    v
}

/// (Mach, cone C_p) from the first attached node on (empty when no node is attached).
fn cone_table(cone_half_angle_rad: f64, max_mach: f64) -> Vec<(f64, f64)> {
    let nodes = cone_mach_nodes(max_mach);
    // Each node is an independent cone solution: the nodes are shared out over the cores
    // (the values do not depend on the split).
    let node =
        |m: f64| taylor_maccoll(m, cone_half_angle_rad, GAMMA).map(|c| c.pressure_coefficient);
    let threads = std::thread::available_parallelism()
        .map_or(1, |p| p.get())
        .clamp(1, 8);
    let mut vals: Vec<Option<f64>> = vec![None; nodes.len()];
    if threads <= 1 || nodes.len() < 8 {
        for (v, &m) in vals.iter_mut().zip(&nodes) {
            *v = node(m);
        }
    } else {
        let block = nodes.len().div_ceil(threads);
        std::thread::scope(|scope| {
            for (vs, ms) in vals.chunks_mut(block).zip(nodes.chunks(block)) {
                let node = &node;
                scope.spawn(move || {
                    for (v, &m) in vs.iter_mut().zip(ms) {
                        *v = node(m);
                    }
                });
            }
        });
    }
    // The last run of attached nodes.
    let first = vals.iter().rposition(|v| v.is_none()).map_or(0, |i| i + 1);
    nodes[first..]
        .iter()
        .zip(&vals[first..])
        .map(|(&m, v)| (m, v.expect("attached")))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossflow_drag_curve_is_continuous() {
        for m in [0.4, 1.0, 1.5, 0.3, 0.6] {
            let a = crossflow_drag_coefficient(m - 1e-9, 1e5, true);
            let b = crossflow_drag_coefficient(m + 1e-9, 1e5, true);
            assert!((a - b).abs() < 1e-6, "{m}: {a} {b}");
        }
    }

    #[test]
    fn crossflow_without_rotation_is_the_limit_of_the_strip_integral() {
        // The uniform-crossflow shortcut (ω_⊥ = 0) against the general strip integral at a
        // rotation too small to matter (|ω_⊥| L / |v_⊥| ≈ 1e-10, its own effect ≈ 1e-10
        // relative), both regimes of C_dc: with the Reynolds effect (slow crossflow) and
        // without it (M_c ≥ 0.6).
        let body =
            BodyShape::sphere_cone_cylinder(0.1, 10.0, 0.13, 10f64.to_radians()).expect("body");
        let m = LowMachModel::new(&body, 0.6, LowMachOptions::default(), 5.0);
        let (rho, a, mu) = (1.2, 340.0, 1.8e-5);
        for vp in [
            Vector3::new(0.0, 3.0, -40.0),
            Vector3::new(0.0, 300.0, 150.0),
        ] {
            let tiny = Vector3::new(0.0, 1e-10 * vp.norm(), 0.0);
            let exact = m.crossflow(&vp, &Vector3::zeros(), rho, a, mu);
            let strip = m.crossflow(&vp, &tiny, rho, a, mu);
            let close = |x: &Vector3<f64>, y: &Vector3<f64>| (x - y).norm() <= 1e-8 * y.norm();
            assert!(
                close(&exact.force_n, &strip.force_n),
                "{exact:?} vs {strip:?}"
            );
            assert!(
                close(&exact.moment_nm, &strip.moment_nm),
                "{exact:?} vs {strip:?}"
            );
        }
    }

    #[test]
    fn base_drag_is_continuous_through_mach_one() {
        let (a, b) = (
            base_drag_mccoy(0.95 - 1e-9, 10.0, 2.5),
            base_drag_mccoy(0.95 + 1e-9, 10.0, 2.5),
        );
        assert!((a - b).abs() < 1e-8);
        let (a, b) = (
            base_drag_mccoy(1.05 - 1e-9, 10.0, 2.5),
            base_drag_mccoy(1.05 + 1e-9, 10.0, 2.5),
        );
        assert!((a - b).abs() < 1e-8);
    }
}
