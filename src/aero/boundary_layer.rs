//! Compressible boundary layer along the body at zero incidence: skin friction, roll damping and
//! the sidewall (cone, cylinder, aft segments) convective heating, all from one set of local
//! wall-shear values (docs/model.html, "Boundary layer").
//!
//! # Model (an engineering method; every step a documented reading)
//! 1. **Edge state, per segment** (perfect gas γ = 1.4, total enthalpy conserved). A forward-facing
//!    frustum of half-angle θ > 0 (the forebody cone, a flare) has the modified-Newtonian surface
//!    pressure p_e = p∞ (1 + ½γM∞² C_pmax sin²θ) (C_pmax of the Rayleigh pitot formula, capped at
//!    the normal-shock pressure); a cylinder or a boattail has p_e = p∞ (Newtonian theory gives
//!    no pressure there; the expansion below p∞ is neglected). The edge gas has the total pressure
//!    behind a sharp-cone shock of the forebody (the oblique shock whose normal Mach number gives
//!    the cone pressure: the "sharp-cone" entropy, as in the Magnus edge estimate
//!    [`super::magnus::edge_state`]); the nose's entropy layer is not modelled (it lowers the
//!    edge velocity near the nose, so the sharp-cone reading is the upper estimate of the heating).
//!    The edge Mach number follows isentropically from that total pressure to p_e, T_e from the
//!    conserved total temperature, u_e = M_e a_e, ρ_e = p_e/(R T_e).
//! 2. **Reference enthalpy** (Eckert 1955): h* = 0.28 h_e + 0.5 h_w + 0.22 h_aw with the recovery
//!    enthalpy h_aw = h_e + r u_e²/2, r = Pr^½ (laminar) or Pr^⅓ (turbulent), Pr = 0.71, h = c_p T.
//!    ρ* = p_e/(R T*), μ* = Sutherland(T*).
//! 3. **Skin friction** with the reference properties, Re* = ρ* u_e ℓ/μ*, ℓ the running length
//!    along the surface from the stagnation point: laminar Blasius C_f* = 0.664/√Re*; turbulent
//!    Schultz-Grunow C_f* = 0.370/(log₁₀ Re*)^2.584 (White, *Viscous Fluid Flow*, flat plate, local;
//!    Re from 10⁵ to 10⁹), turbulent from the stagnation point (virtual origin at the nose).
//!    τ_w = ½ ρ* u_e² C_f*. On the forebody cone the Mangler transformation: the cone at ℓ is
//!    the flat plate at ℓ/3 (laminar, exact: factor √3) and ℓ/2 (turbulent; the power-law value
//!    for C_f ∝ Re^−⅕ is 2.25, the customary engineering value 2 is used).
//! 4. **Transition** where the laminar Re_θ/M_e reaches `aero.bl.transition_re_theta_over_me`
//!    (default 150, in the 100–250 range used for ablating re-entry bodies), with the laminar
//!    momentum thickness of the reference-property solution: Re_θ,e = 0.664 √Re*(ℓ/k) μ*/μ_e
//!    (k the Mangler shift), M_e floored at 1. Downstream of the transition the layer stays
//!    turbulent; the switch is abrupt (the integrals are continuous in the transition station).
//! 5. **Heat flux** by the Reynolds analogy (Colburn): St* = (C_f*/2) Pr^−⅔, hot wall:
//!    q_w = St* ρ* u_e (h_aw − h_w), set to 0 where h_w ≥ h_aw.
//! 6. **Integrals over the surface** (the cap is the nose model's): axial friction force
//!    F_f = ∫ τ_w cosθ dA = ∫ τ_w 2π r dx; roll damping: the spinning wall slips against the edge
//!    flow by p r, the circumferential shear is τ_w p r/u_e (linear in p), the roll moment
//!    L = −p ∫ τ_w r²/u_e dA; heat rate Q̇ = ∫ q_w dA and the net Q̇_net = ∫ max(q_w − q_rerad, 0) dA.
//!    With r linear in ℓ on a segment, every integral is a sum of moments ∫ C_f ℓⁿ dℓ (n ≤ 3):
//!    in closed form for the laminar law, from the tabulated closed form of
//!    [`super::turbulent_moments`] for the turbulent one (the net heat rate up to the length
//!    where q_w falls to q_rerad, the law inverted there).
//!
//! At incidence the layer is taken as at zero incidence with the free-stream speed, and the
//! friction force acts on the axial flow component: F = −q∞ S C_Af,0 cos α_t x̂ (its work is
//! −q∞ S V C_Af,0 cos²α_t ≤ 0). No function here allocates or panics; zero density or zero speed
//! gives zero everything.

use serde::{Deserialize, Serialize};

use super::magnus::sutherland_viscosity;
use super::newtonian::cpmax_rayleigh;
use super::turbulent_moments::{self, length_where_cf_is};
use crate::environment::atmosphere::{GAS_CONSTANT_AIR_J_KG_K, HEAT_CAPACITY_RATIO_AIR};
use crate::math::powers::{is_gamma_7_5, pow_2_5, pow_3_5};
use crate::math::quadrature::rule;
use crate::validity::RangeFlags;
use crate::vehicle::{BodyShape, Segment};

/// Prandtl number of air used in the recovery factor and the Reynolds analogy.
pub const PRANDTL: f64 = 0.71;
/// Default transition criterion Re_θ/M_e.
pub const DEFAULT_TRANSITION_RE_THETA_OVER_ME: f64 = 150.0;
/// Mangler shift of the running length on the forebody cone, laminar (exact).
pub const MANGLER_LAMINAR: f64 = 3.0;
/// Mangler-type shift of the running length on the forebody cone, turbulent.
pub const MANGLER_TURBULENT: f64 = 2.0;
/// Upper Reynolds number of the Schultz-Grunow law (White).
pub const TURBULENT_MAX_REYNOLDS: f64 = 1.0e9;
/// Reference temperature above which the perfect-gas, Sutherland reference properties are an
/// extrapolation (oxygen dissociates from about 2500 K; Sutherland's law is fitted to about
/// 2000 K), K.
pub const REFERENCE_TEMPERATURE_LIMIT_K: f64 = 3000.0;
/// Edge Mach number above which the reference-enthalpy method is outside its validated range
/// (Eckert's comparisons reach edge Mach numbers of about 10–20).
pub const EDGE_MACH_LIMIT: f64 = 20.0;

const GAMMA: f64 = HEAT_CAPACITY_RATIO_AIR;
const _: () = assert!(is_gamma_7_5(GAMMA));
const R_AIR: f64 = GAS_CONSTANT_AIR_J_KG_K;
const CP: f64 = GAMMA * R_AIR / (GAMMA - 1.0);
/// Pr^½, Pr^⅓ and Pr^−⅔ for [`PRANDTL`] (checked in the tests).
const PRANDTL_SQRT: f64 = 0.842_614_977_317_635_8;
const PRANDTL_CBRT: f64 = 0.892_112_140_445_634_7;
const PRANDTL_M23: f64 = 1.256_495_972_458_640_4;
/// Gauss–Legendre points on the turbulent part of a segment where the closed-form moments of
/// [`turbulent_moments`] are not tabulated (Re* above 10¹⁵; the integrand is a power of log Re
/// times a polynomial in ℓ: 12 points give better than 1e-6 on the default body).
const TURBULENT_POINTS: usize = 12;

crate::choice_enum! {
    /// Skin friction and roll damping of the surface models (`aero.friction`).
    pub enum FrictionModel: "FrictionModel", "Skin friction and roll damping of the Newtonian surface models (aero.model embedded_newtonian, modified_newtonian)" {
        /// The boundary layer of this module (default).
        #[default]
        BoundaryLayer = 1 => ("boundary_layer", "compressible boundary layer (reference enthalpy, laminar/turbulent with transition): skin-friction axial force and roll damping"),
        /// No skin friction, C_lp = 0 (the thesis).
        Off = 2 => ("off", "no skin friction and no roll damping (thesis)"),
    }
}

/// Options of the boundary layer.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BoundaryLayerOptions {
    /// Transition where the laminar Re_θ/M_e reaches this value.
    pub transition_re_theta_over_me: f64,
    /// Wall temperature T_w, K (the ablation temperature of the nose model).
    pub wall_temperature_k: f64,
    /// Flux the wall re-radiates, W/m² (ε σ T_w⁴, or 0), subtracted in the net heat rate.
    pub reradiated_flux_w_m2: f64,
}

impl Default for BoundaryLayerOptions {
    fn default() -> Self {
        Self {
            transition_re_theta_over_me: DEFAULT_TRANSITION_RE_THETA_OVER_ME,
            wall_temperature_k: crate::thermal::DEFAULT_WALL_TEMPERATURE_K,
            reradiated_flux_w_m2: 0.0,
        }
    }
}

/// Free-stream condition of the boundary layer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeStream {
    /// Air-relative speed V∞, m/s.
    pub speed_m_s: f64,
    /// Density ρ∞, kg/m³.
    pub density_kg_m3: f64,
    /// Static temperature T∞, K (p∞ = ρ∞ R T∞).
    pub temperature_k: f64,
}

/// Where the boundary-layer model leaves its range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct BoundaryLayerValidity {
    /// A turbulent Re* above 10⁹ (Schultz-Grunow extrapolated) or a laminar one below 10³.
    pub reynolds_outside: bool,
    /// M∞ ≤ 1 (no shock: the edge state is the free stream) or an edge Mach number above 20.
    pub mach_outside: bool,
    /// The wall enthalpy reaches the recovery enthalpy on some segment: no heating there.
    pub wall_above_recovery: bool,
    /// Reference temperature above 3000 K: perfect-gas, Sutherland reference properties
    /// extrapolated into the dissociated range.
    pub reference_temperature_high: bool,
}

impl BoundaryLayerValidity {
    /// Whether a correlation is used outside its range (`status.bl_extrapolated`).
    pub fn extrapolated(&self) -> bool {
        self.reynolds_outside || self.mach_outside || self.reference_temperature_high
    }
}

impl RangeFlags<4> for BoundaryLayerValidity {
    const MESSAGES: [&'static str; 4] = [
        "boundary layer: Reynolds number outside the skin-friction laws (turbulent above 1e9 or laminar below 1e3)",
        "boundary layer: free stream subsonic or edge Mach number above 20: the reference-enthalpy method is extrapolated",
        "boundary layer: wall enthalpy at or above the recovery enthalpy on a segment: sidewall heating set to 0 there",
        "boundary layer: reference temperature above 3000 K: perfect-gas Sutherland reference properties extrapolated (dissociation)",
    ];

    fn flags(&self) -> [bool; 4] {
        [
            self.reynolds_outside,
            self.mach_outside,
            self.wall_above_recovery,
            self.reference_temperature_high,
        ]
    }
}

/// The boundary layer integrated over the body (the cap excluded).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct BoundaryLayer {
    /// Zero-incidence skin-friction axial force, N (positive rearward).
    pub axial_force_n: f64,
    /// ∫ τ_w r²/u_e dA, N·m·s: the roll moment is −this · p.
    pub roll_damping_nm_s: f64,
    /// Hot-wall convective heat rate into the sidewall, W.
    pub heat_rate_w: f64,
    /// The same less the re-radiated flux (element-wise, not below 0), W.
    pub net_heat_rate_w: f64,
    /// Area-mean convective flux on the forebody cone, W/m² (0 without a cone).
    pub cone_mean_flux_w_m2: f64,
    /// Area-mean convective flux on the cylinder, W/m² (0 without a cylinder).
    pub cylinder_mean_flux_w_m2: f64,
    /// Axial station of the transition, m from the tip (the body length when laminar throughout).
    pub transition_station_m: f64,
    /// Wetted area of the segments, m².
    pub wetted_area_m2: f64,
    pub validity: BoundaryLayerValidity,
}

/// Edge state of one segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeConditions {
    pub pressure_pa: f64,
    pub temperature_k: f64,
    pub velocity_m_s: f64,
    pub mach: f64,
    pub density_kg_m3: f64,
}

/// Total-pressure ratio across an oblique shock whose pressure ratio is `p_ratio` (≥ 1).
fn shock_total_pressure_ratio(p_ratio: f64) -> f64 {
    let g = GAMMA;
    let mn2 = (1.0 + (p_ratio - 1.0) * (g + 1.0) / (2.0 * g)).max(1.0);
    // γ = 1.4: γ/(γ − 1) = 7/2 and 1/(γ − 1) = 5/2 (math::powers).
    pow_3_5((g + 1.0) * mn2 / ((g - 1.0) * mn2 + 2.0))
        * pow_2_5((g + 1.0) / (2.0 * g * mn2 - (g - 1.0)))
}

/// Edge state on a segment of inclination `theta` behind a forebody cone of half-angle
/// `forebody_theta` (module docs, step 1).
pub fn edge_conditions(fs: &FreeStream, forebody_theta: f64, theta: f64) -> EdgeConditions {
    EdgeSolver::new(fs, forebody_theta).at(theta)
}

/// What the edge states of all segments share (the free stream and the forebody shock's total
/// pressure), computed once per boundary layer.
struct EdgeSolver {
    fs: FreeStream,
    mach: f64,
    p_inf: f64,
    /// T0/T∞.
    t0: f64,
    /// Edge total pressure over p∞ (behind the forebody cone's shock).
    p0_edge: f64,
    /// ½ γ M² C_pmax and the normal-shock pressure ratio of [`Self::pressure_ratio`].
    newtonian: f64,
    p_normal: f64,
}

impl EdgeSolver {
    fn new(fs: &FreeStream, forebody_theta: f64) -> Self {
        let g = GAMMA;
        let t_inf = fs.temperature_k;
        let p_inf = fs.density_kg_m3 * R_AIR * t_inf;
        let mach = fs.speed_m_s / (g * R_AIR * t_inf).sqrt();
        let m2 = mach * mach;
        let mut solver = Self {
            fs: *fs,
            mach,
            p_inf,
            t0: 1.0 + 0.5 * (g - 1.0) * m2,
            p0_edge: 1.0,
            newtonian: 0.0,
            p_normal: 1.0,
        };
        if mach > 1.0 {
            solver.newtonian = 0.5 * g * m2 * cpmax_rayleigh(mach, g);
            solver.p_normal = 1.0 + 2.0 * g / (g + 1.0) * (m2 - 1.0);
            // p0/p∞ isentropic (γ/(γ − 1) = 7/2), times the forebody shock's loss.
            solver.p0_edge = pow_3_5(solver.t0)
                * shock_total_pressure_ratio(solver.pressure_ratio(forebody_theta));
        }
        solver
    }

    /// Surface pressure over p∞ on a frustum of inclination `theta` (rad, > 0 forward-facing):
    /// modified Newtonian, capped at the normal-shock value; p∞ elsewhere.
    fn pressure_ratio(&self, theta: f64) -> f64 {
        if theta <= 0.0 || self.mach <= 1.0 {
            return 1.0;
        }
        (1.0 + self.newtonian * theta.sin().powi(2)).min(self.p_normal)
    }

    fn at(&self, theta: f64) -> EdgeConditions {
        let g = GAMMA;
        let fs = &self.fs;
        let t_inf = fs.temperature_k;
        if self.mach <= 1.0 {
            return EdgeConditions {
                pressure_pa: self.p_inf,
                temperature_k: t_inf,
                velocity_m_s: fs.speed_m_s,
                mach: self.mach,
                density_kg_m3: fs.density_kg_m3,
            };
        }
        let pe = self.pressure_ratio(theta).min(self.p0_edge);
        let tt = (self.p0_edge / pe).max(1.0).powf((g - 1.0) / g); // 1 + (γ−1)/2 M_e²
        let me2 = (tt - 1.0) / (0.5 * (g - 1.0));
        let te = t_inf * self.t0 / tt;
        let pressure_pa = pe * self.p_inf;
        EdgeConditions {
            pressure_pa,
            temperature_k: te,
            velocity_m_s: me2.sqrt() * (g * R_AIR * te).sqrt(),
            mach: me2.sqrt(),
            density_kg_m3: pressure_pa / (R_AIR * te),
        }
    }
}

/// Local skin friction C_f* (reference density and velocity u_e) at Re*.
pub fn laminar_cf(re: f64) -> f64 {
    0.664 / re.max(1.0).sqrt()
}

/// Schultz-Grunow local turbulent C_f* at Re* (floored at Re = 10³ to stay finite).
pub fn turbulent_cf(re: f64) -> f64 {
    turbulent_moments::schultz_grunow_cf(re)
}

/// Reference-enthalpy properties of one segment and regime.
#[derive(Debug, Clone, Copy)]
struct Reference {
    rho: f64,
    mu: f64,
    h_aw: f64,
}

fn reference(e: &EdgeConditions, h_w: f64, turbulent: bool) -> Reference {
    let r = if turbulent {
        PRANDTL_CBRT
    } else {
        PRANDTL_SQRT
    };
    let h_e = CP * e.temperature_k;
    let h_aw = h_e + r * 0.5 * e.velocity_m_s * e.velocity_m_s;
    let h_star = 0.28 * h_e + 0.5 * h_w + 0.22 * h_aw;
    let t_star = (h_star / CP).max(1.0);
    Reference {
        rho: e.pressure_pa / (R_AIR * t_star),
        mu: sutherland_viscosity(t_star),
        h_aw,
    }
}

/// Inclination of a segment (rad, positive when the radius grows aft) and its slant factor
/// dℓ/dx.
fn inclination(seg: &Segment) -> (f64, f64) {
    let th = seg.cone_inclination_rad().unwrap_or(0.0);
    (th, 1.0 / th.cos())
}

/// The boundary layer over `body` in the free stream `fs` (module docs).
pub fn boundary_layer(
    body: &BodyShape,
    fs: &FreeStream,
    opts: &BoundaryLayerOptions,
) -> BoundaryLayer {
    let mut out = BoundaryLayer {
        transition_station_m: body.length_m,
        ..BoundaryLayer::default()
    };
    let finite = fs.speed_m_s.is_finite()
        && fs.density_kg_m3.is_finite()
        && fs.temperature_k.is_finite()
        && fs.temperature_k > 0.0;
    if !finite || fs.speed_m_s <= 0.0 || fs.density_kg_m3 <= 0.0 {
        return out;
    }
    let h_w = CP * opts.wall_temperature_k;
    let mach_inf = fs.speed_m_s / (GAMMA * R_AIR * fs.temperature_k).sqrt();
    out.validity.mach_outside = mach_inf <= 1.0;
    // Forebody cone: the first cone segment with a positive slope.
    let forebody_theta = body
        .segments
        .iter()
        .find_map(|s| match s {
            Segment::Cone { .. } if body.is_forebody(s) => Some(inclination(s).0),
            _ => None,
        })
        .unwrap_or(body.cone_half_angle_rad)
        .max(0.0);
    let mu_e_of = |e: &EdgeConditions| sutherland_viscosity(e.temperature_k);
    let edges = EdgeSolver::new(fs, forebody_theta);
    // Running length at the start of the current segment.
    let mut ell0 = 0.0;
    let mut transition: Option<f64> = None; // running length of the transition
    let (mut cone_q, mut cone_a, mut cyl_q, mut cyl_a) = (0.0, 0.0, 0.0, 0.0);
    for seg in &body.segments {
        let (x0, x1) = seg.span_m();
        if let Segment::SphericalCap { radius_m, .. } = *seg {
            // Arc length from the pole to the tangency with the cone.
            let phi = 0.5 * std::f64::consts::PI - body.cone_half_angle_rad;
            ell0 = radius_m * phi.max(0.0);
            continue;
        }
        let (theta, slant) = inclination(seg);
        let forebody_cone = matches!(seg, Segment::Cone { .. }) && body.is_forebody(seg);
        let ell1 = ell0 + (x1 - x0) * slant;
        let e = edges.at(theta);
        out.validity.mach_outside |= e.mach > EDGE_MACH_LIMIT;
        let mu_e = mu_e_of(&e);
        let lam = reference(&e, h_w, false);
        let tur = reference(&e, h_w, true);
        for r in [&lam, &tur] {
            let t_star = e.pressure_pa / (R_AIR * r.rho);
            out.validity.reference_temperature_high |= t_star > REFERENCE_TEMPERATURE_LIMIT_K;
            out.validity.wall_above_recovery |= h_w >= r.h_aw;
        }
        let (k_lam, k_tur) = if forebody_cone {
            (MANGLER_LAMINAR, MANGLER_TURBULENT)
        } else {
            (1.0, 1.0)
        };
        // Transition within this segment: Re_θ/M_e = C at ℓ_tr.
        if transition.is_none() {
            let a = 0.664 * (lam.mu / mu_e) * (lam.rho * e.velocity_m_s / (lam.mu * k_lam)).sqrt();
            let ell_tr =
                (opts.transition_re_theta_over_me * e.mach.max(1.0) / a.max(1e-300)).powi(2);
            if ell_tr < ell1 {
                transition = Some(ell_tr.max(ell0));
            }
        }
        // Parts of the segment: laminar [ℓ0, ℓ_t], turbulent [ℓ_t, ℓ1].
        let ell_t = transition.map_or(ell1, |t| t.clamp(ell0, ell1));
        if transition.is_some() && ell_t < ell1 && out.transition_station_m >= body.length_m {
            out.transition_station_m = x0 + (ell_t - ell0) / slant;
        }
        // r = α + β ℓ along the segment; dA = 2π r dℓ.
        let (beta, alpha) = (theta.sin(), seg.radius_at_m(x0) - ell0 * theta.sin());
        let cos_t = theta.cos();
        let u = e.velocity_m_s;
        let two_pi = 2.0 * std::f64::consts::PI;
        let mut add = |f: f64, roll: f64, q: f64, q_net: f64, area: f64| {
            out.axial_force_n += f * cos_t;
            out.roll_damping_nm_s += roll / u;
            out.heat_rate_w += q;
            out.net_heat_rate_w += q_net;
            out.wetted_area_m2 += area;
            if forebody_cone {
                cone_q += q;
                cone_a += area;
            } else if matches!(seg, Segment::Cylinder { .. }) {
                cyl_q += q;
                cyl_a += area;
            }
        };
        // Laminar part [ℓ0, ℓ_t], in closed form: τ = C ℓ^−½.
        if ell_t > ell0 {
            let rf = &lam;
            out.validity.reynolds_outside |= rf.rho * u * ell0 / (k_lam * rf.mu) < 1.0e3;
            let c = 0.5 * rf.rho * u * u * 0.664 * (k_lam * rf.mu / (rf.rho * u)).sqrt();
            let q_factor = PRANDTL_M23 * (rf.h_aw - h_w).max(0.0) / u;
            // ∫ ℓ^(n − ½) dℓ over [a, b] for n = 0..3, from one square root per end.
            let moments = |a: f64, b: f64| {
                let (ra, rb) = (a.sqrt(), b.sqrt());
                let (mut pa, mut pb) = (ra, rb); // ℓ^(n + ½)
                let mut out = [0.0; 4];
                for (n, o) in out.iter_mut().enumerate() {
                    *o = (pb - pa) / (n as f64 + 0.5);
                    pa *= a;
                    pb *= b;
                }
                out
            };
            let [i0, i1, i2, i3] = moments(ell0, ell_t);
            let tau_r = c * (alpha * i0 + beta * i1); // ∫ τ r dℓ
            let tau_r3 = c
                * (alpha.powi(3) * i0
                    + 3.0 * alpha * alpha * beta * i1
                    + 3.0 * alpha * beta * beta * i2
                    + beta.powi(3) * i3);
            let area =
                two_pi * (alpha * (ell_t - ell0) + 0.5 * beta * (ell_t * ell_t - ell0 * ell0));
            // Net of the re-radiation: q falls as ℓ^−½, so it exceeds q_rr up to ℓ_c.
            let q_rr = opts.reradiated_flux_w_m2;
            let ell_c = if q_rr > 0.0 {
                ((q_factor * c / q_rr).powi(2)).clamp(ell0, ell_t)
            } else {
                ell_t
            };
            let [j0, j1, _, _] = moments(ell0, ell_c);
            let q_net = two_pi
                * (q_factor * c * (alpha * j0 + beta * j1)
                    - q_rr * (alpha * (ell_c - ell0) + 0.5 * beta * (ell_c * ell_c - ell0 * ell0)));
            add(
                two_pi * tau_r,
                two_pi * tau_r3,
                two_pi * q_factor * tau_r,
                q_net.max(0.0),
                area,
            );
        }
        // Turbulent part [ℓ_t, ℓ1]: the law's moments in closed form (`turbulent_moments`),
        // Gauss–Legendre where they are not tabulated (Re above 10¹⁵).
        if ell1 > ell_t {
            let rf = &tur;
            out.validity.reynolds_outside |=
                rf.rho * u * ell1 / (k_tur * rf.mu) > TURBULENT_MAX_REYNOLDS;
            let q_factor = PRANDTL_M23 * (rf.h_aw - h_w).max(0.0) / u;
            let c = rf.rho * u / (k_tur * rf.mu); // Re*/ℓ
            let t = 0.5 * rf.rho * u * u; // τ_w = t C_f
            let q_rr = opts.reradiated_flux_w_m2;
            let r3 = |[m0, m1, m2, m3]: [f64; 4]| {
                alpha.powi(3) * m0
                    + 3.0 * alpha * alpha * beta * m1
                    + 3.0 * alpha * beta * beta * m2
                    + beta.powi(3) * m3
            };
            let span = |a: f64, b: f64| alpha * (b - a) + 0.5 * beta * (b * b - a * a);
            // q = t q_factor C_f falls with ℓ: it exceeds q_rr up to ℓ_c.
            let ell_c = if q_rr <= 0.0 {
                ell1
            } else {
                length_where_cf_is(c, q_rr / (t * q_factor)).map_or(ell_t, |l| l.clamp(ell_t, ell1))
            };
            // The moments over [ℓ_t, ℓ1] and [ℓ_t, ℓ_c] from the antiderivative at the three ends.
            let at = |l: f64| turbulent_moments::antiderivative(c, l);
            let closed = at(ell_t).zip(at(ell1)).and_then(|(p_t, p_1)| {
                let p_c = if ell_c == ell1 {
                    p_1
                } else if ell_c == ell_t {
                    p_t
                } else {
                    at(ell_c)?
                };
                let diff = |p: [f64; 4]| -> [f64; 4] { std::array::from_fn(|n| p[n] - p_t[n]) };
                Some((diff(p_1), diff(p_c)))
            });
            if let Some((m, j)) = closed {
                let tau_r = t * (alpha * m[0] + beta * m[1]); // ∫ τ r dℓ
                let q_net = two_pi
                    * (t * q_factor * (alpha * j[0] + beta * j[1]) - q_rr * span(ell_t, ell_c));
                add(
                    two_pi * tau_r,
                    two_pi * t * r3(m),
                    two_pi * q_factor * tau_r,
                    q_net.max(0.0),
                    two_pi * span(ell_t, ell1),
                );
            } else {
                let half = 0.5 * (ell1 - ell_t);
                let (nodes, weights) = rule(TURBULENT_POINTS);
                for (xi, wi) in nodes.iter().zip(weights) {
                    let ell = ell_t + half * (xi + 1.0);
                    let radius = alpha + beta * ell;
                    let tau = t * turbulent_cf(c * ell);
                    let q = tau * q_factor;
                    let da = two_pi * radius * wi * half;
                    add(
                        tau * da,
                        tau * radius * radius * da,
                        q * da,
                        (q - q_rr).max(0.0) * da,
                        da,
                    );
                }
            }
        }
        ell0 = ell1;
    }
    if cone_a > 0.0 {
        out.cone_mean_flux_w_m2 = cone_q / cone_a;
    }
    if cyl_a > 0.0 {
        out.cylinder_mean_flux_w_m2 = cyl_q / cyl_a;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn laminar_and_turbulent_laws_match_their_closed_forms() {
        // Blasius (White, Viscous Fluid Flow, eq. 4-49): C_f = 0.664/sqrt(Re_x).
        assert!((laminar_cf(1.0e6) - 0.664e-3).abs() < 1e-12);
        // Schultz-Grunow (White, Viscous Fluid Flow, ch. 6): 0.370/(log10 Re)^2.584 at Re = 1e7 is 2.94e-3; the
        // 1/5-power law 0.0592 Re^-0.2 gives 2.35e-3 there, within 25 % (White, ch. 6).
        let cf = turbulent_cf(1.0e7);
        assert!((cf - 0.370 / 7f64.powf(2.584)).abs() < 1e-15);
        assert!((cf / (0.0592 * 1.0e7f64.powf(-0.2)) - 1.0).abs() < 0.3);
    }

    #[test]
    fn prandtl_powers() {
        assert!((PRANDTL_SQRT - PRANDTL.sqrt()).abs() < 1e-15);
        assert!((PRANDTL_CBRT - PRANDTL.powf(1.0 / 3.0)).abs() < 1e-15);
        assert!((PRANDTL_M23 - PRANDTL.powf(-2.0 / 3.0)).abs() < 1e-15);
    }

    #[test]
    fn turbulent_quadrature_is_converged() {
        // The rule against a 64-point composite rule of the same integrand.
        let (a, b, c) = (0.07, 1.7, 3.0e7);
        let f = |l: f64| turbulent_cf(c * l) * (0.04 + 0.17 * l);
        let (x, w) = rule(TURBULENT_POINTS);
        let h = 0.5 * (b - a);
        let q_n: f64 = x
            .iter()
            .zip(w)
            .map(|(xi, wi)| wi * h * f(a + h * (xi + 1.0)))
            .sum();
        let q_ref = crate::math::quadrature::integrate(a, b, 16, 16, f);
        assert!((q_n / q_ref - 1.0).abs() < 1e-6, "{q_n} vs {q_ref}");
    }

    #[test]
    fn zero_speed_gives_zero() {
        let body =
            BodyShape::sphere_cone_cylinder(0.1, 10.0, 0.13, 10f64.to_radians()).expect("body");
        let bl = boundary_layer(
            &body,
            &FreeStream {
                speed_m_s: 0.0,
                density_kg_m3: 1.2,
                temperature_k: 288.0,
            },
            &BoundaryLayerOptions::default(),
        );
        assert_eq!(bl.axial_force_n, 0.0);
        assert_eq!(bl.heat_rate_w, 0.0);
    }
}
