//! Aerodynamic models.
//!
//! Every model implements [`AeroModel`]: given the air-relative velocity of the centre of mass and
//! the body angular velocity, both resolved in a frame whose x axis is the body symmetry axis
//! (body axes, or the non-rolling frame of [`crate::dynamics`]), it returns the aerodynamic force
//! and the moment about the centre of gravity in the same frame. The models here are
//! axisymmetric, so they are invariant to the roll angle of that frame.
//!
//! Conventions: x forward along the symmetry axis (towards the nose), reference area
//! S = π d²/4, reference length d, angular rates non-dimensionalised with d/V (McCoy, *Modern
//! Exterior Ballistics*, 1999; the thesis's App. B uses q d/U and its Eq. 6.2.1 needs q d/(2V): the
//! conversion is explicit where those appear).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

pub mod boundary_layer;
pub mod conical;
pub mod dispersion;
pub mod low_mach;
pub mod magnus;
pub mod newtonian;
pub mod shared_tables;
pub mod surface;
pub mod table;
pub mod turbulent_moments;
pub mod validity;

pub use validity::{AeroDiagnostics, Validity};
pub mod user_table;

/// Flow state seen by an aerodynamic model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroInput {
    /// Velocity of the centre of mass relative to the air, in the x-axial frame (m/s).
    pub velocity_air_m_s: Vector3<f64>,
    /// Body angular velocity relative to inertial space, in the same frame (rad/s).
    pub angular_velocity_rad_s: Vector3<f64>,
    /// Free-stream density, kg/m³.
    pub density_kg_m3: f64,
    /// Free-stream speed of sound, m/s.
    pub speed_of_sound_m_s: f64,
    /// Free-stream static temperature, K.
    pub temperature_k: f64,
    /// Current nose radius, m (grows when the nose ablates).
    pub nose_radius_m: f64,
}

/// Aerodynamic force (N) and moment about the centre of gravity (N·m), in the frame of the input.
///
/// The α̇ (convective time-lag) moment depends on the rate of change of the flow direction, which
/// depends on the force through the translational acceleration. Models therefore return its gain
/// separately: the caller adds `alpha_dot_gain_nm_s · ω_α̇` to the moment once the acceleration is
/// known, with ω_α̇ = (dv̂/dt) × x̂ the angular rate of the flow direction seen from the body
/// (equal to the pitch rate q for pure pitching on a straight path).
///
/// `parts` splits the force and moment by contribution (for the energy budget,
/// [`crate::dynamics`]): `force_n` and `moment_nm` are always the sums of the parts
/// ([`AeroLoads::from_parts`]); the α̇ moment belongs to the damping contribution.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AeroLoads {
    pub force_n: Vector3<f64>,
    pub moment_nm: Vector3<f64>,
    /// q∞ S d (d/V) C_mα̇, N·m·s (0 for models that lump C_mα̇ into the damping sum).
    pub alpha_dot_gain_nm_s: f64,
    /// The same loads by contribution.
    pub parts: LoadParts,
    /// The boundary layer the friction loads came from (surface models with `aero.friction`
    /// on), so that the sidewall heating of the same state reuses it.
    pub boundary_layer: Option<boundary_layer::BoundaryLayer>,
}

impl AeroLoads {
    /// Loads whose totals are the sums of `parts`.
    pub fn from_parts(parts: LoadParts, alpha_dot_gain_nm_s: f64) -> Self {
        let total = parts.total();
        Self {
            force_n: total.force_n,
            moment_nm: total.moment_nm,
            alpha_dot_gain_nm_s,
            parts,
            boundary_layer: None,
        }
    }
}

/// A force (N) and a moment about the centre of gravity (N·m), in the frame of the input.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Wrench {
    pub force_n: Vector3<f64>,
    pub moment_nm: Vector3<f64>,
}

impl Wrench {
    /// A force and a moment.
    pub fn new(force_n: Vector3<f64>, moment_nm: Vector3<f64>) -> Self {
        Self { force_n, moment_nm }
    }

    /// `self + other`.
    pub fn plus(&self, other: &Wrench) -> Wrench {
        Wrench::new(
            self.force_n + other.force_n,
            self.moment_nm + other.moment_nm,
        )
    }

    /// `k · self`.
    pub fn scaled(&self, k: f64) -> Wrench {
        Wrench::new(k * self.force_n, k * self.moment_nm)
    }

    /// Power `F·v + M·ω` for the velocity `v` of the centre of mass relative to the air and the
    /// angular velocity `ω` relative to the air, W.
    pub fn power_w(&self, v: &Vector3<f64>, omega: &Vector3<f64>) -> f64 {
        self.force_n.dot(v) + self.moment_nm.dot(omega)
    }
}

/// The aerodynamic loads by contribution (docs/model.html, "Energy budget"). Which term goes
/// where is fixed by what it does to the energy:
/// * `pressure` — the steady surface pressure at the current attitude (axial and normal force,
///   overturning moment, ablation side force) **and the rate-dependent forces** (normal force
///   due to pitch rate C_Nq, the rate-dependent part of the low-speed crossflow force). A force
///   that depends linearly on the rate does work `F·v` of either sign (it is a rate-dependent
///   lift), so it is booked with the pressure, not with the dissipative terms.
/// * `damping` — the damping **moments**: C_mq ω_⊥, the α̇ moment (added by the dynamics), the
///   rate-dependent part of the low-speed crossflow moment. Their work is never positive in
///   still air (C_mq ≤ 0 for a pressure that grows with the impact angle; the crossflow drag
///   law is the gradient of a convex function of the local crossflow velocity).
/// * `magnus` — the Magnus force and moment.
/// * `friction` — skin friction and roll damping (today: the C_lp term of the coefficient model;
///   the boundary-layer model adds its friction force and moment here).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LoadParts {
    pub pressure: Wrench,
    pub damping: Wrench,
    pub magnus: Wrench,
    pub friction: Wrench,
}

impl LoadParts {
    /// The sum of every contribution.
    pub fn total(&self) -> Wrench {
        self.pressure
            .plus(&self.damping)
            .plus(&self.magnus)
            .plus(&self.friction)
    }
}

/// Aerodynamic coefficients at a flow state, for outputs and stability analysis.
///
/// Plane of the total angle of attack; reference area π d²/4, length d, rates × d/V. C_A is positive
/// rearward, C_N positive away from the windward side, C_m about the cg positive nose-up (increasing
/// α_t; C_mα > 0 is statically unstable). Magnus: force F = q∞ S (p d/V) C_Npα sin α_t along
/// (v̂ × x̂)/|v̂ × x̂| and moment M = q∞ S d (p d/V) C_Mpα sin α_t along the crossflow direction
/// (McCoy naming; the thesis calls the force C_Ypα and the moment C_Npα, normalised by p d/(2V) and α).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AeroCoefficients {
    /// Axial-force coefficient, including the skin-friction part `ca_friction`.
    pub ca: f64,
    /// Skin-friction part of C_A (boundary layer; 0 for models without one).
    pub ca_friction: f64,
    pub cn: f64,
    pub cm: f64,
    pub cn_alpha: f64,
    pub cm_alpha: f64,
    pub cm_q: f64,
    pub cm_alphadot: f64,
    pub magnus_force: f64,
    pub magnus_moment: f64,
    pub cl_p: f64,
    /// Centre of pressure of the normal force, m behind the nose tip (at the cg when C_N = 0).
    pub x_cp_m: f64,
}

/// An aerodynamic model: flow state in, loads out.
pub trait AeroModel {
    /// Loads for the given flow state. Must be finite for finite inputs, including V = 0.
    fn loads(&self, input: &AeroInput) -> AeroLoads;
    /// Coefficients at the given flow state (same conventions as [`AeroCoefficients`]).
    fn coefficients(&self, input: &AeroInput) -> AeroCoefficients;
    /// Loads and coefficients together (for outputs); models whose loads come from their
    /// coefficients override it to evaluate them once.
    fn loads_and_coefficients(&self, input: &AeroInput) -> (AeroLoads, AeroCoefficients) {
        (self.loads(input), self.coefficients(input))
    }
    /// Range-of-validity flags and the weight of the low-speed model at the given flow state
    /// (for outputs and FMU warnings; models without range limits keep the default).
    fn diagnostics(&self, _input: &AeroInput) -> AeroDiagnostics {
        AeroDiagnostics::default()
    }
}

/// Unit vectors of the α_t plane for an air velocity in an x-axial frame: (v̂, crossflow direction
/// e_v = unit(v̂ − (v̂·x̂)x̂), overturning direction e_m = unit(v̂ × x̂), sin α_t, cos α_t).
/// At α_t = 0 the plane is undefined; e_v, e_m are then zero.
pub fn incidence_frame(v: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>, f64, f64) {
    let speed = v.norm();
    if speed <= 0.0 {
        return (Vector3::x(), Vector3::zeros(), Vector3::zeros(), 0.0, 1.0);
    }
    let vh = v / speed;
    let cross = Vector3::new(0.0, vh.y, vh.z);
    let sin_a = cross.norm();
    if sin_a <= 0.0 {
        return (vh, Vector3::zeros(), Vector3::zeros(), 0.0, vh.x);
    }
    let e_v = cross / sin_a;
    // v̂ × x̂ = (0, v_z, −v_y)
    let e_m = Vector3::new(0.0, vh.z, -vh.y) / sin_a;
    (vh, e_v, e_m, sin_a, vh.x)
}

/// No aerodynamics (vacuum): zero loads.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Vacuum;

impl AeroModel for Vacuum {
    fn loads(&self, _input: &AeroInput) -> AeroLoads {
        AeroLoads::default()
    }
    fn coefficients(&self, _input: &AeroInput) -> AeroCoefficients {
        AeroCoefficients::default()
    }
}

/// Linear-theory coefficients of a symmetric projectile (McCoy ch. 10 naming and signs).
///
/// Reference area π d²/4, reference length d, rates normalised by d/V.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LinearCoefficients {
    /// Zero-yaw drag coefficient C_D0.
    pub cd0: f64,
    /// Yaw-drag coefficient C_Dδ², with δ = sin(α_t) the total yaw.
    pub cd_alpha2: f64,
    /// Lift-force slope C_Lα (per rad).
    pub cl_alpha: f64,
    /// Overturning-moment slope C_Mα (per rad); positive is statically unstable.
    pub cm_alpha: f64,
    /// Pitch-damping sum C_Mq + C_Mα̇ (per rad, rate normalised by d/V).
    pub cm_damping: f64,
    /// Magnus-force coefficient C_Npα.
    pub cn_p_alpha: f64,
    /// Magnus-moment coefficient C_Mpα.
    pub cm_p_alpha: f64,
    /// Roll-damping coefficient C_lp (rate normalised by d/V).
    pub cl_p: f64,
}

/// Constant-coefficient linear-theory model (aero.model = 1).
///
/// With x̂ the body axis, v̂ the air-relative velocity direction, p = ω·x̂, ω_⊥ = ω − p x̂ and
/// q∞ = ½ρV² (docs/references.md §2, McCoy eq. 9.x vector forms):
/// ```text
/// F_drag   = −q∞ S C_D v̂,                C_D = C_D0 + C_Dδ² δ²,  δ = |v̂ × x̂|
/// F_lift   = +q∞ S C_Lα [x̂ − (x̂·v̂) v̂]
/// F_Magnus = +q∞ S (p d/V) C_Npα (v̂ × x̂)
/// M_ot     = +q∞ S d C_Mα (v̂ × x̂)
/// M_damp   = +q∞ S d (d/V) (C_Mq + C_Mα̇) ω_⊥
/// M_Magnus = +q∞ S d (p d/V) C_Mpα [v̂ − (v̂·x̂) x̂]
/// L_roll   = +q∞ S d (d/V) C_lp p x̂
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CoefficientModel {
    pub coefficients: LinearCoefficients,
    /// Reference length d (m); the reference area is π d²/4.
    pub reference_length_m: f64,
    /// Centre of gravity, m behind the nose tip (only for reporting the centre of pressure).
    pub cg_from_nose_m: f64,
}

impl AeroModel for CoefficientModel {
    fn loads(&self, input: &AeroInput) -> AeroLoads {
        let c = &self.coefficients;
        let v = input.velocity_air_m_s;
        let speed = v.norm();
        if speed <= 0.0 || input.density_kg_m3 <= 0.0 {
            return AeroLoads::default();
        }
        let d = self.reference_length_m;
        let s_ref = 0.25 * std::f64::consts::PI * d * d;
        let qbar_s = 0.5 * input.density_kg_m3 * speed * speed * s_ref;
        let vh = v / speed;
        let xh = Vector3::x();
        let w = input.angular_velocity_rad_s;
        let p = w.x;
        let w_perp = Vector3::new(0.0, w.y, w.z);
        let cos_a = vh.x;
        let vxx = vh.cross(&xh);
        let delta2 = vxx.norm_squared();
        let cd = c.cd0 + c.cd_alpha2 * delta2;
        let pd_v = p * d / speed;

        let lift_dir = xh - vh * cos_a;
        let magnus_dir = vh - xh * cos_a;
        let qsd = qbar_s * d;
        let parts = LoadParts {
            pressure: Wrench::new(
                qbar_s * (-cd * vh + c.cl_alpha * lift_dir),
                qsd * c.cm_alpha * vxx,
            ),
            damping: Wrench::new(Vector3::zeros(), qsd * (d / speed) * c.cm_damping * w_perp),
            magnus: Wrench::new(
                qbar_s * pd_v * c.cn_p_alpha * vxx,
                qsd * pd_v * c.cm_p_alpha * magnus_dir,
            ),
            friction: Wrench::new(
                Vector3::zeros(),
                Vector3::new(qsd * (d / speed) * c.cl_p * p, 0.0, 0.0),
            ),
        };
        AeroLoads::from_parts(parts, 0.0)
    }

    fn coefficients(&self, input: &AeroInput) -> AeroCoefficients {
        let c = &self.coefficients;
        let (_, _, _, sin_a, cos_a) = incidence_frame(&input.velocity_air_m_s);
        // Body-axis resolution of drag along v̂ and lift along x̂ − (x̂·v̂)v̂ (unit dynamic pressure).
        let cd = c.cd0 + c.cd_alpha2 * sin_a * sin_a;
        let ca = cd * cos_a - c.cl_alpha * sin_a * sin_a;
        let cn = cd * sin_a + c.cl_alpha * sin_a * cos_a;
        let cm = c.cm_alpha * sin_a;
        let d = self.reference_length_m;
        AeroCoefficients {
            ca,
            ca_friction: 0.0,
            cn,
            cm,
            cn_alpha: c.cl_alpha + c.cd0,
            cm_alpha: c.cm_alpha,
            cm_q: c.cm_damping,
            cm_alphadot: 0.0,
            magnus_force: c.cn_p_alpha,
            magnus_moment: c.cm_p_alpha,
            cl_p: c.cl_p,
            x_cp_m: if cn != 0.0 {
                self.cg_from_nose_m - cm * d / cn
            } else {
                self.cg_from_nose_m - c.cm_alpha * d / (c.cl_alpha + c.cd0)
            },
        }
    }
}

crate::choice_enum! {
    /// Which aerodynamic model a run uses (`aero.model`).
    pub enum AeroModelKind: "AeroModel", "Aerodynamic model" {
        /// No aerodynamics ([`Vacuum`]).
        Vacuum = 0 => ("vacuum", "none (vacuum)"),
        /// Constant linear-theory coefficients `aero.coeff.*` ([`CoefficientModel`]).
        Coefficients = 1 => ("coefficients", "constant linear-theory coefficients aero.coeff.*"),
        /// Embedded Newtonian surface pressure with the unsteady terms and Magnus (thesis Ch. 4,
        /// App. B; [`surface::SurfaceModel`]).
        #[default]
        EmbeddedNewtonian = 2 => ("embedded_newtonian", "Embedded Newtonian surface pressure with damping and Magnus (thesis Ch. 4, App. B)"),
        /// Modified Newtonian surface pressure (C_pmax sin² δ) with the same damping and Magnus.
        ModifiedNewtonian = 3 => ("modified_newtonian", "modified Newtonian surface pressure with damping and Magnus"),
        /// The user's coefficient table named by `aero.table_file` ([`user_table::UserTableModel`]).
        Table = 4 => ("table", "user table of coefficients over Mach, alpha_t and spin parameter (aero.table_file)"),
    }
}

/// The aerodynamic model selected for a run (the `aero.model` enumeration).
#[derive(Debug, Clone)]
pub enum AeroChoice {
    /// 0: vacuum.
    None(Vacuum),
    /// 1: constant linear-theory coefficients.
    Coefficients(CoefficientModel),
    /// 2: Embedded Newtonian, 3: modified Newtonian (surface pressure + Magnus).
    Surface(Box<surface::SurfaceModel>),
    /// 4: the user's table.
    Table(user_table::UserTableModel),
}

impl AeroChoice {
    /// Where a flow state falls in the user table (None for the other models).
    pub fn table_query(&self, input: &AeroInput) -> Option<user_table::TableQuery> {
        match self {
            AeroChoice::Table(m) => Some(m.query(input)),
            _ => None,
        }
    }
}

impl AeroModel for AeroChoice {
    #[inline]
    fn loads(&self, input: &AeroInput) -> AeroLoads {
        match self {
            AeroChoice::None(m) => m.loads(input),
            AeroChoice::Coefficients(m) => m.loads(input),
            AeroChoice::Surface(m) => m.loads(input),
            AeroChoice::Table(m) => m.loads(input),
        }
    }
    fn coefficients(&self, input: &AeroInput) -> AeroCoefficients {
        match self {
            AeroChoice::None(m) => m.coefficients(input),
            AeroChoice::Coefficients(m) => m.coefficients(input),
            AeroChoice::Surface(m) => m.coefficients(input),
            AeroChoice::Table(m) => m.coefficients(input),
        }
    }
    fn loads_and_coefficients(&self, input: &AeroInput) -> (AeroLoads, AeroCoefficients) {
        match self {
            AeroChoice::None(m) => m.loads_and_coefficients(input),
            AeroChoice::Coefficients(m) => m.loads_and_coefficients(input),
            AeroChoice::Surface(m) => m.loads_and_coefficients(input),
            AeroChoice::Table(m) => m.loads_and_coefficients(input),
        }
    }
    fn diagnostics(&self, input: &AeroInput) -> AeroDiagnostics {
        match self {
            AeroChoice::None(m) => m.diagnostics(input),
            AeroChoice::Coefficients(m) => m.diagnostics(input),
            AeroChoice::Surface(m) => m.diagnostics(input),
            AeroChoice::Table(m) => m.diagnostics(input),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn model() -> CoefficientModel {
        CoefficientModel {
            coefficients: LinearCoefficients {
                cd0: 0.3,
                cd_alpha2: 2.0,
                cl_alpha: 2.5,
                cm_alpha: 3.0,
                cm_damping: -8.0,
                cn_p_alpha: 0.1,
                cm_p_alpha: -0.2,
                cl_p: -0.01,
            },
            reference_length_m: 0.1,
            cg_from_nose_m: 0.5,
        }
    }

    fn input(alpha: f64, w: Vector3<f64>) -> AeroInput {
        AeroInput {
            velocity_air_m_s: 100.0 * Vector3::new(alpha.cos(), 0.0, alpha.sin()),
            angular_velocity_rad_s: w,
            density_kg_m3: 1.2,
            speed_of_sound_m_s: 340.0,
            temperature_k: 288.15,
            nose_radius_m: 0.01,
        }
    }

    #[test]
    fn zero_yaw_gives_pure_drag() {
        let l = model().loads(&input(0.0, Vector3::zeros()));
        let qs = 0.5 * 1.2 * 1e4 * 0.25 * std::f64::consts::PI * 0.01;
        assert_relative_eq!(l.force_n.x, -0.3 * qs, max_relative = 1e-14);
        assert_eq!(l.force_n.y, 0.0);
        assert_eq!(l.moment_nm.norm(), 0.0);
    }

    #[test]
    fn positive_cm_alpha_is_nose_up_divergent() {
        // Body-axis convention: air velocity w > 0 means α > 0 (nose above the velocity).
        // C_Mα > 0 (statically unstable) must then give a positive (nose-up) pitching moment.
        let l = model().loads(&input(0.05, Vector3::zeros()));
        assert!(l.moment_nm.y > 0.0, "{:?}", l.moment_nm);
        // Lift opposes the air-relative w component (normal force towards −z, "up").
        assert!(l.force_n.z < 0.0);
    }

    #[test]
    fn damping_opposes_rate_and_roll_damping_opposes_spin() {
        let l = model().loads(&input(0.0, Vector3::new(100.0, 1.0, 0.0)));
        assert!(l.moment_nm.y < 0.0);
        assert!(l.moment_nm.x < 0.0);
    }

    #[test]
    fn parts_sum_to_the_totals_and_roll_damping_is_friction() {
        let l = model().loads(&input(0.1, Vector3::new(100.0, 1.0, -2.0)));
        let t = l.parts.total();
        assert_relative_eq!(t.force_n, l.force_n, max_relative = 1e-15);
        assert_relative_eq!(t.moment_nm, l.moment_nm, max_relative = 1e-15);
        assert!(l.parts.friction.moment_nm.x < 0.0);
        assert_eq!(l.parts.friction.moment_nm.y, 0.0);
        // The damping moment opposes the transverse rate (C_Mq + C_Mα̇ < 0): negative power.
        let w = Vector3::new(100.0, 1.0, -2.0);
        assert!(l.parts.damping.moment_nm.dot(&w) < 0.0);
    }

    #[test]
    fn zero_speed_is_finite() {
        let mut i = input(0.0, Vector3::new(1.0, 2.0, 3.0));
        i.velocity_air_m_s = Vector3::zeros();
        let l = model().loads(&i);
        assert_eq!(l, AeroLoads::default());
    }
}
