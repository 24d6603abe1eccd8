//! The thesis's aerodynamics in the 6-DOF: surface-pressure coefficients (Embedded Newtonian or
//! modified Newtonian, [`super::newtonian`]), tabulated at initialization or evaluated directly,
//! plus the viscous Magnus force and moment ([`super::magnus`]) and the optional ablation side
//! force, assembled into body loads from the current flight state.
//!
//! # Loads (frame with x along the body axis; see [`super::AeroCoefficients`] for the signs)
//! With v̂ the air-relative velocity direction, e_v the crossflow direction, e_m = (v̂ × x̂)/|v̂ × x̂|,
//! n̂ = −e_v, ω_⊥ the transverse angular velocity, p the spin and q∞ = ½ρV²:
//! ```text
//! F = q∞ S [ −C_A x̂ + C_N n̂ + (d/V) C_Nq (ω_⊥ × x̂) + (p d/V) C_Npα sin α_t e_m ] + F_ablation
//! M = q∞ S d [ C_m e_m + (d/V) C_mq ω_⊥ + (p d/V) C_Mpα sin α_t e_v ] + M_ablation
//!     + q∞ S d (d/V) C_mα̇ ω_α̇          (α̇ term added by the dynamics, see AeroLoads)
//! ```
//! C_A, C_N, C_m, C_mq, C_Nq, C_mα̇ come from the pressure model at (α_t, M∞, r_n); C_Npα and
//! C_Mpα from the Magnus loading at the flight condition (Reynolds number, spin, temperature).
//! The normal force due to α̇ is neglected (it is of the order of C_Nq, and a force depending on
//! α̇ would make the equations implicit).
//!
//! # Table (`aero.evaluation = 1`)
//! The pressure coefficients are tabulated at initialization on α_t ∈ [0, π] (0.5° steps to 10°,
//! 1° to 40°, 2.5° to 150°, 1° to 180°), Mach 2–36 (13 nodes, interpolated linearly in 1/M²; clamped outside,
//! the embedded-flow fits hold for M ≥ 3) and,
//! when the nose ablates, the nose radius from r_n0 to 1.5 r_n0 (3 nodes; clamped beyond). Interpolation is
//! a cubic spline in α_t (C¹; zero-slope or zero-curvature ends by each coefficient's parity) and
//! linear in Mach and r_n. The Magnus model is a single integral along the body (≈ 1.5 µs) and is
//! evaluated directly in both modes, so table and direct Magnus values are the same function.
//! The body for a larger nose radius is the same body with the cap grown tangent to the cone:
//! the tip recedes (thermal::tip_recession_m), the length and the distance tip-to-cg shrink by
//! the recession, and the cylinder, boattail and flare keep their shape ([`BodyShape::blunted`]).
//! A body with a boattail or flare gets finer α and Mach nodes ([`alpha_axis_for`],
//! [`mach_axis_for`]). The table is keyed on the whole geometry (every segment) and the options
//! ([`TableKey`]), so a different boattail or flare builds a new table. It is made in two stages:
//! the surface integrals with the moments about the nose tip at every node ([`MomentTable`],
//! which does not depend on the cg), then the coefficients about the cg
//! ([`PressureTable::from_moments`], a few flops per node), so a new cg of a known geometry
//! costs about a millisecond ([`super::shared_tables`]).
//!
//! # Every Mach number (`aero.low_mach.*`)
//! With a low-speed model ([`SurfaceModel::with_low_mach`], [`super::low_mach`]) the pressure and
//! damping loads are `w L_Newtonian + (1 − w) L_low`, with the C¹ smoothstep weight
//! `w = t²(3 − 2t)`, `t = (M∞ − M_low)/(M_high − M_low)` clamped to [0, 1] (defaults Mach 3 and 5):
//! pure low-speed model below M_low, pure Newtonian above M_high. The α̇ gain is `w` times the
//! Newtonian one (the low-speed model lumps its C_mα̇ into the damping sum). The Magnus loads are
//! not blended. Without a low-speed model (`aero.low_mach.model = frozen_newtonian`, the thesis's
//! reading) `w = 1` at every Mach number: the coefficients below Mach 2 are those of Mach 2, and
//! [`AeroModel::diagnostics`] says so.
//!
//! # Loads by contribution ([`LoadParts`])
//! Pressure: `−C_A x̂ − C_N e_v + (d/V) C_Nq (ω_⊥ × x̂)` and `C_m e_m` (plus the ablation side
//! force); damping: `(d/V) C_mq ω_⊥` (plus the α̇ moment added by the dynamics); Magnus: the
//! Magnus force and moment; friction: the boundary layer's skin friction −q∞ S C_Af,0 cos α_t x̂
//! and roll damping q∞ S d (p d/V) C_lp x̂ ([`super::boundary_layer`], `aero.friction`), evaluated
//! directly in both evaluation modes and not blended with the low-speed model (C_A and the
//! output `aero.ca` include the friction part `aero.ca_friction`).

use std::sync::Arc;

use nalgebra::Vector3;

use super::boundary_layer::{boundary_layer, BoundaryLayerOptions, FreeStream};
use super::low_mach::LowMachModel;
use super::magnus::{
    ablation_side_force, magnus, magnus_range, spin_parameter, MagnusCondition, MagnusOptions,
};
use super::newtonian::{
    centre_of_pressure_m, coefficients, moment_integrals, Coefficients, FlowCondition,
    MomentIntegrals, NewtonianOptions,
};
use super::table::{node_values, Axis, CoefficientTable, Parity};
use super::validity::{AeroDiagnostics, Validity};
use super::{
    incidence_frame, AeroCoefficients, AeroInput, AeroLoads, AeroModel, LoadParts, Wrench,
};
use crate::vehicle::BodyShape;

crate::choice_enum! {
    /// How the pressure coefficients are evaluated (`aero.evaluation`).
    pub enum Evaluation: "AeroEvaluation", "How the surface-pressure coefficients are evaluated (aero.model embedded_newtonian, modified_newtonian)" {
        /// Table built at initialization (default).
        #[default]
        Table = 1 => ("table", "table built at initialization"),
        /// Direct surface integration at every evaluation (for verification; slow).
        Direct = 2 => ("direct", "direct surface integration at every evaluation (slow; for verification)"),
    }
}

/// The vehicle's body at its initial nose radius, where the moments are taken, and the range of
/// nose radii to cover.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceGeometry {
    /// The body at the initial nose radius (built once, by [`crate::config::Parameters::body_shape`]).
    pub body: BodyShape,
    /// Centre of gravity, m behind the initial nose tip.
    pub cg_from_nose_m: f64,
    /// Largest nose radius the table covers, m (= the initial one when the nose does not ablate).
    pub max_nose_radius_m: f64,
}

impl SurfaceGeometry {
    /// Base diameter d, m (the reference length).
    pub fn diameter_m(&self) -> f64 {
        self.body.diameter_m
    }

    /// Initial nose radius, m.
    pub fn nose_radius_m(&self) -> f64 {
        self.body.nose_radius_m
    }

    /// Centre of gravity, m behind the current tip, when the nose radius is `r_n`.
    pub fn cg_at(&self, r_n: f64) -> f64 {
        let tip = |r: f64| crate::thermal::tip_recession_m(r, self.body.cone_half_angle_rad);
        let recession = if r_n > self.body.nose_radius_m {
            (tip(r_n) - tip(self.body.nose_radius_m)).max(0.0)
        } else {
            0.0
        };
        self.cg_from_nose_m - recession
    }

    /// Body and cg (from the current tip) when the nose radius is `r_n`.
    pub fn body_at(&self, r_n: f64) -> (BodyShape, f64) {
        let (body, recession) = self.body.blunted(r_n);
        (body, self.cg_from_nose_m - recession)
    }
}

const K: usize = 9;
const PARITY: [Parity; K] = [
    Parity::Even, // C_A
    Parity::Odd,  // C_N
    Parity::Odd,  // C_m
    Parity::Even, // C_Nα
    Parity::Even, // C_mα
    Parity::Even, // C_mq
    Parity::Even, // C_mα̇
    Parity::Even, // C_Nq
    Parity::Even, // C_Nα̇
];

fn pack(c: &Coefficients) -> [f64; K] {
    [
        c.ca,
        c.cn,
        c.cm,
        c.cn_alpha,
        c.cm_alpha,
        c.cm_q,
        c.cm_alphadot,
        c.cn_q,
        c.cn_alphadot,
    ]
}

fn unpack(v: &[f64; K], s_cg: f64, d: f64) -> Coefficients {
    let (cn, cm, cn_a, cm_a) = (v[1], v[2], v[3], v[4]);
    let x_cp_m = centre_of_pressure_m(s_cg, d, cn, cm, cn_a, cm_a);
    Coefficients {
        ca: v[0],
        cn,
        cm,
        cn_alpha: cn_a,
        cm_alpha: cm_a,
        cm_q: v[5],
        cm_alphadot: v[6],
        cn_q: v[7],
        cn_alphadot: v[8],
        x_cp_m,
    }
}

/// The α_t nodes of the table: 0.5° steps to 10°, 1° to 40°, 2.5° to 150°, then 1° to 180°
/// (the base-first attitudes, where the shadow boundary of the forebody passes 180° − θ_c).
pub fn alpha_axis() -> Axis {
    let mut nodes: Vec<f64> = (0..20).map(|i| f64::from(i) * 0.5).collect();
    nodes.extend((10..40).map(f64::from));
    nodes.extend((0..44).map(|i| 40.0 + 2.5 * f64::from(i)));
    nodes.extend((150..=180).map(f64::from));
    Axis::new(nodes.into_iter().map(f64::to_radians).collect())
}

/// The α_t nodes of the table for `body`: [`alpha_axis`], with nodes every 0.1° up to 3° when
/// the body has a boattail or flare. The embedded-flow pressure on an aft frustum varies quickly
/// at small incidence (the nose wake, displaced by Δz = x sin α_t, moves across a flare 70–80
/// nose diameters downstream within a fraction of a degree: C_mα of a 1 d, 10° flare on the
/// baseline goes from 0.3 at 0° to 4.5 at 1° at Mach 30), which 0.5° steps do not resolve.
pub fn alpha_axis_for(body: &BodyShape) -> Axis {
    if !body.has_aft_frusta() {
        return alpha_axis();
    }
    let base = alpha_axis();
    let fine_to = 3f64.to_radians();
    let mut nodes: Vec<f64> = (0..30).map(|i| (f64::from(i) * 0.1).to_radians()).collect();
    nodes.extend(base.nodes.iter().copied().filter(|&a| a >= fine_to - 1e-12));
    Axis::new(nodes)
}

/// Mach nodes of the table.
pub const MACH_NODES: [f64; 13] = [
    2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 13.0, 16.0, 20.0, 25.0, 30.0, 36.0,
];

/// The table's Mach coordinate u = −1/M²: the hypersonic terms of the pressure model (C_pmax,
/// the blast-wave and base pressures) are close to linear in 1/M², so linear interpolation in u
/// is far more accurate than in M.
pub fn mach_coordinate(mach: f64) -> f64 {
    -1.0 / (mach * mach).max(1e-12)
}

/// The Mach axis in the table coordinate.
pub fn mach_axis() -> Axis {
    Axis::new(MACH_NODES.iter().map(|&m| mach_coordinate(m)).collect())
}

/// The Mach axis of the table for `body`: [`mach_axis`], with the midpoint (in the table
/// coordinate −1/M²) inserted between consecutive nodes when the body has a boattail or flare
/// (the small-incidence embedded-flow effects on an aft frustum depend strongly on Mach number
/// through the nose wake's size).
pub fn mach_axis_for(body: &BodyShape) -> Axis {
    let base = mach_axis();
    if !body.has_aft_frusta() {
        return base;
    }
    let mut nodes = Vec::with_capacity(2 * base.nodes.len());
    for w in base.nodes.windows(2) {
        nodes.push(w[0]);
        nodes.push(0.5 * (w[0] + w[1]));
    }
    nodes.extend(base.nodes.last());
    Axis::new(nodes)
}

/// Everything that determines the table (for reuse across simulator rebuilds).
#[derive(Debug, Clone, PartialEq)]
pub struct TableKey {
    pub geometry: SurfaceGeometry,
    pub options: NewtonianOptions,
}

impl TableKey {
    /// The key of the table's surface integrals, which do not depend on the cg.
    pub fn moments(&self) -> MomentKey {
        MomentKey {
            body: self.geometry.body.clone(),
            max_nose_radius_m: self.geometry.max_nose_radius_m,
            options: self.options,
        }
    }
}

/// Everything that determines a [`MomentTable`]: the body at its initial nose radius, the
/// largest nose radius covered and the pressure-model options (not the cg).
#[derive(Debug, Clone, PartialEq)]
pub struct MomentKey {
    pub body: BodyShape,
    /// Largest nose radius covered, m.
    pub max_nose_radius_m: f64,
    pub options: NewtonianOptions,
}

/// The surface integrals of the pressure table with the moments about the nose tip
/// ([`MomentIntegrals`]), at the nodes of the table's grid: one surface integration per node,
/// for every cg of the geometry. [`PressureTable::from_moments`] moves them to a cg, which costs
/// a few flops per node, so a study that varies the cg integrates the surface once.
#[derive(Debug, Clone)]
pub struct MomentTable {
    pub key: MomentKey,
    alpha: Axis,
    mach: Axis,
    nose_radius: Axis,
    /// Distance the tip has receded at each nose-radius node, m ([`BodyShape::blunted`]).
    recession_m: Vec<f64>,
    /// Layout of [`super::table::node_values`].
    values: Vec<MomentIntegrals>,
}

impl MomentTable {
    /// Integrate the surface at every node.
    pub fn build(key: MomentKey) -> Self {
        let rn0 = key.body.nose_radius_m;
        let nose_radius = if key.max_nose_radius_m > rn0 * (1.0 + 1e-12) {
            Axis::linspace(rn0, key.max_nose_radius_m, 3)
        } else {
            Axis::new(vec![rn0])
        };
        let bodies: Vec<(BodyShape, f64)> = nose_radius
            .nodes
            .iter()
            .map(|&r| key.body.blunted(r))
            .collect();
        let (alpha, mach) = (alpha_axis_for(&key.body), mach_axis_for(&key.body));
        let opts = key.options;
        let values = node_values(&alpha, &mach, &nose_radius, |a, m, r| {
            let i = nose_radius
                .nodes
                .iter()
                .position(|&rr| rr == r)
                .expect("node radius");
            let mach = 1.0 / (-m).sqrt();
            moment_integrals(&bodies[i].0, &FlowCondition::air(mach), a, &opts)
        });
        Self {
            recession_m: bodies.iter().map(|b| b.1).collect(),
            key,
            alpha,
            mach,
            nose_radius,
            values,
        }
    }
}

/// The pressure-coefficient table.
#[derive(Debug, Clone)]
pub struct PressureTable {
    pub key: TableKey,
    table: CoefficientTable<K>,
}

impl PressureTable {
    /// Build the table (one surface integration per node).
    pub fn build(key: TableKey) -> Self {
        let moments = MomentTable::build(key.moments());
        Self::from_moments(key, &moments)
    }

    /// The table of `moments` about the cg of `key`: at each node the coefficients of
    /// [`MomentIntegrals::about`] the cg measured from the tip of that node's nose radius
    /// ([`SurfaceGeometry::body_at`]), then the splines in α.
    ///
    /// # Panics
    /// If `moments` was built for another geometry or other options (`key.moments()`).
    pub fn from_moments(key: TableKey, moments: &MomentTable) -> Self {
        assert!(
            moments.key == key.moments(),
            "a pressure table needs the moment table of its own geometry and options"
        );
        let g = &key.geometry;
        let d = g.diameter_m();
        let per_radius = moments.alpha.len() * moments.mach.len();
        let values = moments
            .values
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let s_cg = g.cg_from_nose_m - moments.recession_m[i / per_radius];
                pack(&m.about(s_cg, d))
            })
            .collect();
        let table = CoefficientTable::from_values(
            moments.alpha.clone(),
            moments.mach.clone(),
            moments.nose_radius.clone(),
            PARITY,
            values,
        );
        Self { key, table }
    }

    /// Interpolated coefficients.
    pub fn eval(&self, alpha_t: f64, mach: f64, r_n: f64) -> Coefficients {
        let (v, _) = self.table.eval(alpha_t, mach_coordinate(mach), r_n);
        let g = &self.key.geometry;
        let s_cg = g.cg_at(r_n.clamp(g.nose_radius_m(), g.max_nose_radius_m));
        unpack(&v, s_cg, g.diameter_m())
    }
}

/// Lowest Mach number of the Newtonian models' range (the embedded-flow fits, thesis 4.1.1).
pub const NEWTONIAN_MIN_MACH: f64 = 3.0;

/// Rate-induced incidence at the body ends above which linear damping derivatives are flagged.
pub const LINEAR_RATE_LIMIT_RAD: f64 = 0.1;

/// The Mach band of the blend: Newtonian weight 0 at or below `mach_low`, 1 at or above
/// `mach_high`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MachBlend {
    pub mach_low: f64,
    pub mach_high: f64,
}

impl MachBlend {
    /// Weight of the Newtonian model at Mach `mach` (C¹ smoothstep).
    pub fn newtonian_weight(&self, mach: f64) -> f64 {
        let t =
            ((mach - self.mach_low) / (self.mach_high - self.mach_low).max(1e-12)).clamp(0.0, 1.0);
        t * t * (3.0 - 2.0 * t)
    }
}

/// Embedded/modified Newtonian aerodynamics with Magnus (aero.model = 2 or 3), blended with a
/// low-speed model below the hypersonic range when one is given.
#[derive(Debug, Clone)]
pub struct SurfaceModel {
    pub geometry: SurfaceGeometry,
    pub options: NewtonianOptions,
    pub magnus: MagnusOptions,
    pub evaluation: Evaluation,
    /// Present when `evaluation` is `Table`.
    pub table: Option<Arc<PressureTable>>,
    /// The low-speed model and its blend band (None: Newtonian at every Mach number).
    pub low_mach: Option<(Arc<LowMachModel>, MachBlend)>,
    /// Skin friction and roll damping from the boundary layer ([`super::boundary_layer`]);
    /// None: `aero.friction = off`.
    pub friction: Option<BoundaryLayerOptions>,
}

impl SurfaceModel {
    /// Build, reusing `cached` when it was built for the same geometry and options.
    pub fn new(
        geometry: SurfaceGeometry,
        options: NewtonianOptions,
        magnus: MagnusOptions,
        evaluation: Evaluation,
        cached: Option<&Arc<PressureTable>>,
    ) -> Self {
        let table = match evaluation {
            Evaluation::Direct => None,
            Evaluation::Table => {
                let key = TableKey {
                    geometry: geometry.clone(),
                    options,
                };
                Some(match cached {
                    Some(t) if t.key == key => Arc::clone(t),
                    _ => super::shared_tables::shared(key),
                })
            }
        };
        Self {
            geometry,
            options,
            magnus,
            evaluation,
            table,
            low_mach: None,
            friction: None,
        }
    }

    /// The same model with skin friction and roll damping from the boundary layer.
    pub fn with_friction(mut self, options: BoundaryLayerOptions) -> Self {
        self.friction = Some(options);
        self
    }

    /// The same model blended with the low-speed model `low` over `blend`.
    pub fn with_low_mach(mut self, low: Arc<LowMachModel>, blend: MachBlend) -> Self {
        self.low_mach = Some((low, blend));
        self
    }

    /// Weight of the Newtonian model at Mach `mach` (1 without a low-speed model).
    pub fn newtonian_weight(&self, mach: f64) -> f64 {
        self.low_mach
            .as_ref()
            .map_or(1.0, |(_, b)| b.newtonian_weight(mach))
    }

    /// Pressure coefficients at (α_t, Mach, r_n).
    pub fn pressure_coefficients(&self, alpha_t: f64, mach: f64, r_n: f64) -> Coefficients {
        match &self.table {
            Some(t) => t.eval(alpha_t, mach, r_n),
            None => {
                let (body, s_cg) = self.geometry.body_at(r_n);
                coefficients(
                    &body,
                    s_cg,
                    &FlowCondition::air(mach),
                    alpha_t,
                    &self.options,
                )
            }
        }
    }

    fn body_for(&self, r_n: f64) -> std::borrow::Cow<'_, BodyShape> {
        let rn0 = self.geometry.nose_radius_m();
        if (r_n - rn0).abs() <= 1e-9 * rn0.max(1e-300) {
            std::borrow::Cow::Borrowed(&self.geometry.body)
        } else {
            std::borrow::Cow::Owned(self.geometry.body_at(r_n).0)
        }
    }

    /// Everything at one flow state: pressure coefficients, Magnus coefficients and the
    /// ablation side force (cy, cm along the Magnus direction).
    fn evaluate(&self, input: &AeroInput) -> Option<Evaluated> {
        let v = input.velocity_air_m_s;
        let speed = v.norm();
        if speed <= 0.0 || input.density_kg_m3 <= 0.0 {
            return None;
        }
        let (_, e_v, e_m, sin_a, cos_a) = incidence_frame(&v);
        let alpha_t = sin_a.atan2(cos_a);
        let mach = speed / input.speed_of_sound_m_s;
        let r_n = input.nose_radius_m;
        let weight = self.newtonian_weight(mach);
        let c = if weight > 0.0 {
            self.pressure_coefficients(alpha_t, mach, r_n)
        } else {
            Coefficients::default()
        };
        let low = match &self.low_mach {
            Some((m, _)) if weight < 1.0 => m.loads(input),
            _ => None,
        };
        let cn_blend = weight * c.cn + low.as_ref().map_or(0.0, |l| (1.0 - weight) * l.1);
        let p = input.angular_velocity_rad_s.x;
        let body = self.body_for(r_n);
        let s_cg = self.geometry.cg_at(r_n);
        let mg = magnus(
            &body,
            s_cg,
            &MagnusCondition {
                speed_m_s: speed,
                density_kg_m3: input.density_kg_m3,
                temperature_k: input.temperature_k,
                mach,
                spin_rad_s: p,
                alpha_t_rad: alpha_t,
            },
            &self.magnus,
        );
        let side = if self.magnus.ablation_side_force_ratio != 0.0 && p != 0.0 {
            Some(ablation_side_force(
                &body,
                s_cg,
                cn_blend,
                self.magnus.ablation_side_force_ratio,
            ))
        } else {
            None
        };
        // Skin friction and roll damping (not blended: the boundary layer holds at every Mach
        // number the low-speed model covers, and that model's drag curve has no friction part).
        let (ca_friction0, cl_p, bl) = match &self.friction {
            Some(opts) => {
                let bl = boundary_layer(
                    &body,
                    &FreeStream {
                        speed_m_s: speed,
                        density_kg_m3: input.density_kg_m3,
                        temperature_k: input.temperature_k,
                    },
                    opts,
                );
                let d = self.geometry.diameter_m();
                let qs =
                    0.5 * input.density_kg_m3 * speed * speed * 0.25 * std::f64::consts::PI * d * d;
                (
                    bl.axial_force_n / qs,
                    -bl.roll_damping_nm_s * speed / (qs * d * d),
                    Some(bl),
                )
            }
            None => (0.0, 0.0, None),
        };
        Some(Evaluated {
            bl,
            ca_friction: ca_friction0 * cos_a,
            cl_p,
            c,
            weight,
            low: low.map(|l| l.0),
            magnus_force: mg.cn_p_alpha,
            magnus_moment: mg.cm_p_alpha,
            side,
            e_v,
            e_m,
            sin_a,
            speed,
            p,
        })
    }
}

struct Evaluated {
    /// The boundary layer behind the friction terms.
    bl: Option<super::boundary_layer::BoundaryLayer>,
    /// Skin-friction axial coefficient at the current incidence, C_Af,0 cos α_t.
    ca_friction: f64,
    /// Roll-damping coefficient C_lp (rate p d/V).
    cl_p: f64,
    /// Newtonian coefficients (zero when `weight` is 0).
    c: Coefficients,
    /// Weight of the Newtonian model.
    weight: f64,
    /// Loads of the low-speed model (pressure and damping), when it carries weight.
    low: Option<LoadParts>,
    magnus_force: f64,
    magnus_moment: f64,
    side: Option<super::magnus::AblationSideForce>,
    e_v: Vector3<f64>,
    e_m: Vector3<f64>,
    sin_a: f64,
    speed: f64,
    p: f64,
}

impl SurfaceModel {
    fn loads_of(&self, input: &AeroInput, ev: &Evaluated) -> AeroLoads {
        let d = self.geometry.diameter_m();
        let s_ref = 0.25 * std::f64::consts::PI * d * d;
        let qs = 0.5 * input.density_kg_m3 * ev.speed * ev.speed * s_ref;
        let xh = Vector3::x();
        let w = input.angular_velocity_rad_s;
        let w_perp = Vector3::new(0.0, w.y, w.z);
        let d_v = d / ev.speed;
        let pd_v = ev.p * d_v;
        let c = &ev.c;
        let w = ev.weight;
        let mut parts = LoadParts {
            pressure: Wrench::new(
                qs * (-c.ca * xh - c.cn * ev.e_v + d_v * c.cn_q * w_perp.cross(&xh)),
                qs * d * c.cm * ev.e_m,
            )
            .scaled(w),
            damping: Wrench::new(Vector3::zeros(), qs * d * d_v * c.cm_q * w_perp).scaled(w),
            magnus: Wrench::new(
                qs * pd_v * ev.magnus_force * ev.sin_a * ev.e_m,
                qs * d * pd_v * ev.magnus_moment * ev.sin_a * ev.e_v,
            ),
            // Skin friction along −x̂ (∝ cos α_t) and roll damping.
            friction: Wrench::new(-qs * ev.ca_friction * xh, qs * d * pd_v * ev.cl_p * xh),
        };
        if let Some(low) = &ev.low {
            parts.pressure = parts.pressure.plus(&low.pressure.scaled(1.0 - w));
            parts.damping = parts.damping.plus(&low.damping.scaled(1.0 - w));
        }
        if let Some(side) = ev.side {
            // Along u_M = −sign(p) e_m; moment along x̂ × u_M = −sign(p) e_v.
            let sgn = -ev.p.signum();
            parts.pressure = parts.pressure.plus(&Wrench::new(
                qs * side.cy * sgn * ev.e_m,
                qs * d * side.cm * sgn * ev.e_v,
            ));
        }
        let mut loads = AeroLoads::from_parts(parts, w * qs * d * d_v * c.cm_alphadot);
        loads.boundary_layer = ev.bl;
        loads
    }

    /// The pressure coefficients blended with the low-speed model's (which are evaluated here,
    /// for outputs only).
    fn blended_coefficients(&self, input: &AeroInput, ev: &Evaluated) -> Coefficients {
        let Some((low, _)) = self.low_mach.as_ref().filter(|_| ev.weight < 1.0) else {
            return ev.c;
        };
        let l = low.coefficients(input);
        let (w, n) = (ev.weight, &ev.c);
        let mix = |a: f64, b: f64| w * a + (1.0 - w) * b;
        let cn = mix(n.cn, l.cn);
        let cm = mix(n.cm, l.cm);
        let cn_alpha = mix(n.cn_alpha, l.cn_alpha);
        let cm_alpha = mix(n.cm_alpha, l.cm_alpha);
        let s_cg = self.geometry.cg_at(input.nose_radius_m);
        let d = self.geometry.diameter_m();
        let x_cp_m = if cn.abs() > 1e-10 {
            s_cg - cm * d / cn
        } else if cn_alpha.abs() > 1e-10 {
            s_cg - cm_alpha * d / cn_alpha
        } else {
            s_cg
        };
        Coefficients {
            ca: mix(n.ca, l.ca),
            cn,
            cm,
            cn_alpha,
            cm_alpha,
            cn_q: mix(n.cn_q, l.cn_q),
            cm_q: mix(n.cm_q, l.cm_q),
            cn_alphadot: w * n.cn_alphadot,
            cm_alphadot: w * n.cm_alphadot,
            x_cp_m,
        }
    }

    fn coefficients_of(&self, input: &AeroInput, ev: &Evaluated) -> AeroCoefficients {
        let c = self.blended_coefficients(input, ev);
        AeroCoefficients {
            ca: c.ca + ev.ca_friction,
            ca_friction: ev.ca_friction,
            cn: c.cn,
            cm: c.cm,
            cn_alpha: c.cn_alpha,
            cm_alpha: c.cm_alpha,
            cm_q: c.cm_q,
            cm_alphadot: c.cm_alphadot,
            magnus_force: ev.magnus_force,
            magnus_moment: ev.magnus_moment,
            cl_p: ev.cl_p,
            x_cp_m: c.x_cp_m,
        }
    }
}

impl AeroModel for SurfaceModel {
    fn loads(&self, input: &AeroInput) -> AeroLoads {
        match self.evaluate(input) {
            Some(ev) => self.loads_of(input, &ev),
            None => AeroLoads::default(),
        }
    }

    fn coefficients(&self, input: &AeroInput) -> AeroCoefficients {
        match self.evaluate(input) {
            Some(ev) => self.coefficients_of(input, &ev),
            None => AeroCoefficients::default(),
        }
    }

    fn loads_and_coefficients(&self, input: &AeroInput) -> (AeroLoads, AeroCoefficients) {
        match self.evaluate(input) {
            Some(ev) => (self.loads_of(input, &ev), self.coefficients_of(input, &ev)),
            None => (AeroLoads::default(), AeroCoefficients::default()),
        }
    }

    fn diagnostics(&self, input: &AeroInput) -> AeroDiagnostics {
        let v = input.velocity_air_m_s;
        let speed = v.norm();
        let a = input.speed_of_sound_m_s;
        let finite = speed.is_finite()
            && input.density_kg_m3.is_finite()
            && input.angular_velocity_rad_s.iter().all(|x| x.is_finite())
            && input.nose_radius_m.is_finite();
        if !(finite && a > 0.0 && a.is_finite()) {
            return AeroDiagnostics {
                validity: Validity {
                    invalid_condition: true,
                    ..Validity::default()
                },
                ..AeroDiagnostics::default()
            };
        }
        if speed <= 0.0 || input.density_kg_m3 <= 0.0 {
            return AeroDiagnostics::default();
        }
        let mach = speed / a;
        let w = self.newtonian_weight(mach);
        let low = w < 1.0;
        let newtonian = w > 0.0;
        let (_, _, _, sin_a, cos_a) = incidence_frame(&v);
        let alpha_t = sin_a.atan2(cos_a);
        let g = &self.geometry;
        let w_perp = input
            .angular_velocity_rad_s
            .y
            .hypot(input.angular_velocity_rad_s.z);
        let s_cg = g.cg_at(input.nose_radius_m);
        let arm = s_cg.max(g.body.length_m - s_cg);
        let table = self.table.is_some();
        let body = self.body_for(input.nose_radius_m);
        let mcond = MagnusCondition {
            speed_m_s: speed,
            density_kg_m3: input.density_kg_m3,
            temperature_k: input.temperature_k,
            mach,
            spin_rad_s: input.angular_velocity_rad_s.x,
            alpha_t_rad: alpha_t,
        };
        let mr = magnus_range(&body, &mcond);
        AeroDiagnostics {
            validity: Validity {
                low_mach_model: low,
                mach_blend: low && newtonian,
                newtonian_below_range: newtonian && mach < NEWTONIAN_MIN_MACH,
                newtonian_mach_clamped: newtonian
                    && (mach < MACH_NODES[0] || (table && mach > MACH_NODES[MACH_NODES.len() - 1])),
                nose_radius_clamped: newtonian
                    && table
                    && input.nose_radius_m > g.max_nose_radius_m * (1.0 + 1e-9),
                transonic: low && (0.8..=1.2).contains(&mach),
                below_base_drag_range: low && mach < 0.5,
                base_first: low && alpha_t > 0.5 * std::f64::consts::PI,
                rates_beyond_linear: w_perp * arm / speed > LINEAR_RATE_LIMIT_RAD,
                invalid_condition: false,
                magnus_spin_beyond_theory: mr.spin_beyond_theory,
                magnus_below_supersonic: mr.below_supersonic,
                magnus_reynolds_below_turbulent: mr.reynolds_below_turbulent,
                magnus_alpha_beyond_small_angle: mr.alpha_beyond_small_angle,
            },
            low_mach_weight: 1.0 - w,
            magnus_spin_parameter: spin_parameter(&body, &mcond),
        }
    }
}
