//! Magnus force and moment (thesis 4.2.1: Vaughn & Reis, extended to a turbulent boundary layer)
//! and the ablation side force (thesis 3.2.2.3).
//!
//! # Model
//! A spinning body at incidence has a boundary layer that is thicker on one side than on the other;
//! the displacement-thickness and centrifugal pressure asymmetry gives a pressure difference
//! `ΔP = P₁ − P₂` between the two sides of the plane of incidence and hence a side force.
//! With `φ_M` the meridian angle measured from the **windward** meridian (`φ_M = 0` windward,
//! `φ_M = π` leeward; this is *not* the pressure model's φ, for which sin φ = +1 is windward), and
//! the factor `h` of 4.2.1.3 included (docs/thesis-readings.md, 4.2.1.1–2: the printed loadings omit it although 4.2.1.7
//! needs it):
//!
//! ```text
//! forebody (cap, cones), 4.2.1.1:  ΔP = h ρ∞ p V∞ sin α_t · sin φ_M · δ_n          0 ≤ φ_M ≤ π
//! cylinder, 4.2.1.2:               ΔP = (3/2) h ρ∞ p V∞ sin α_t · sin φ_M · δ_a      0 ≤ φ_M ≤ π/2
//!                                  ΔP = (3/2) h ρ∞ p V∞ sin α_t · (sin φ_M
//!                                        + |α|[4.05 sin 2φ_M + 1.15 sin 4φ_M]) · δ_a  π/2 ≤ φ_M ≤ π
//! ```
//! (the printed `(ρ∞/2) r_b p (k V sin α …) δ/r_b` with the r_b cancelled).
//!
//! **Boattail and flare** (frusta behind the shoulder, [`BodyShape::has_aft_frusta`]): Vaughn &
//! Reis give loadings for the cone (growing three-dimensional boundary layer, Mangler factor √3)
//! and the cylinder only. Behind the shoulder the boundary layer is the one grown along the
//! cylinder, so an aft frustum carries the afterbody loading 4.2.1.2 with its local radius r(s)
//! (the cos θ of the normal and the 1/cos θ of the arc length cancel as on the cone, and the
//! axial component of ΔP integrates to zero over φ_M). This is an **extrapolation outside the
//! theory**: it ignores the pressure gradient of the boattail expansion or flare compression on
//! the boundary-layer asymmetry, the thickening of the boundary layer where the radius decreases,
//! and separation ahead of a flare or on a steep boattail (a run with either sets
//! `status.aft_body_extrapolated`). The side force per unit
//! axial length is `f(s) = −∫₀^π ΔP sin φ_M r(s) dφ_M` (surface element r dφ ds; on a cone the
//! cos θ of the normal and the 1/cos θ of ds cancel), done in closed form:
//! `∫₀^π sin²φ dφ = π/2` and, on the cylinder, `π/2 − (4.05·2/3 − 1.15·4/15)|α| = (π/2)(1 − 1.5237|α|)`
//! (the thesis rounds this to 1.52). The sign is that of the classical Magnus force: for p > 0,
//! α_t > 0 it points along −e_m, e_m = (v̂ × x̂)/|v̂ × x̂| (aero sign conventions; thesis Fig. 13: "negative in
//! the plane of yaw").
//!
//! Boundary layer (4.2.1.5), running length `x = s` (axial station from the nose tip, as in the
//! thesis's closed forms), free-stream Reynolds number `Re_x = ρ∞ V∞ x / μ(T∞)` with Sutherland's
//! `μ = 1.458e-6 T^1.5 / (T + 110.4)`:
//! ```text
//! δ_n = 0.37 x / (√3 Re_x^{1/5}) · (T'/T) · V_c/V∞       (forebody; √3 from the Mangler transformation)
//! δ_a = 0.37 x / Re_x^{1/5} · (T'/T)                      (cylinder)
//! ```
//! `Re_x` is floored at [`MIN_TURBULENT_REYNOLDS`] (only the first fraction of a millimetre at flight
//! conditions; it keeps the coefficients bounded as V → 0).
//!
//! `h` (4.2.1.3, with "L" read as L/d, docs/thesis-readings.md):
//! `h = 1.3 T/T' + 0.04 + [1 − 0.23 ν² + 0.0159 ν⁴] · 1.24/√|1 − M∞²|`, `ν = (p d/2V)(L/d)`.
//! `ν` is limited to [`MagnusOptions::max_spin_parameter`], set by [`MagnusSpinBound`]
//! (`aero.magnus.spin_bound`): by default at [`THEORY_SPIN_PARAMETER_LIMIT`] = 2.69, the
//! stationary point of the spin polynomial (the end of its monotone range), or at 5.5 as the
//! thesis uses it (launch ν = 5.41, polynomial 7.9); the quartic grows as ν⁴ and, extrapolated to
//! the low speeds after a tumble, pumps energy into the coning motion. The supersonic factor is
//! held at its Mach-2 value below Mach 2 (it is singular at M = 1; the theory is supersonic).
//!
//! # Range of the theory ([`magnus_range`], `status.magnus_extrapolated`)
//! Flagged, each once per crossing: ν above 2.69 (whatever the bound), M∞ below 2 (held factor),
//! body-length Reynolds number below 5·10⁵ (the turbulent law of 4.2.1.5 in a boundary layer that
//! is not turbulent), α_t (or π − α_t) above 0.2 rad (saturated cylinder loading).
//!
//! Compressibility (4.2.1.4, Eckert, turbulent): `T'/T = 1 + 0.037 M² + 0.5 (T_w/T − 1)`, read as
//! selected by [`MagnusReferenceTemperature`] (docs/thesis-readings.md, 4.2.1.4).
//!
//! # Dependence on the flight condition (for tabulation)
//! `C_Npα = h · K₁`, `C_Mpα = h · K₂` where `K₁, K₂` depend on α_t (only through the saturated
//! |α| of the cylinder loading), M∞ and T∞ (through T'/T and the edge estimate), T_w, the geometry
//! and the cg, and on the Reynolds number per metre `ρ∞V∞/μ(T∞)` as `Re^{-1/5}` (exactly, apart from
//! the floor). `h` alone carries the spin: it depends on `p d/V` (through ν), M∞ and T'/T. So at
//! initialisation one can tabulate `K = C/h` (returned [`MagnusCoefficients::h`]) over (α_t, M∞,
//! r_n) at a reference Reynolds number per metre, and evaluate `h` and `(Re/Re_ref)^{-1/5}` directly.
//!
//! # Any attitude
//! Vaughn & Reis is a small-angle theory. Here the loading is ∝ sin α_t at every α_t ∈ [0, π] (so it
//! vanishes at 0 and π), and the |α| of the cylinder loading is replaced by a saturated
//! `α̃ = sat(min(α_t, π − α_t))`: exact up to 0.2 rad, then `0.2 + 0.25 tanh((α − 0.2)/0.25)`
//! (C² at 0.2 rad, tending to 0.45 rad, so `1 − 1.5237 α̃ ≥ 0.31` never reverses the force). The
//! boundary layer is always taken to grow from the nose tip. Results beyond about 10–15° are outside
//! the theory (no separation model: thesis 7.2 notes that separation would reduce the Magnus force).
//!
//! # Sign conventions and normalisations (HyperSpin aero conventions)
//! * `C_Npα`: F = q∞ S (p d/V) C_Npα sin α_t e_m  (classical Magnus: C_Npα < 0 for p > 0).
//! * `C_Mpα`: M about the cg = q∞ S d (p d/V) C_Mpα sin α_t e_v, e_v = unit(v̂ − (v̂·x̂)x̂).
//!   A force f e_m at station s gives the moment f (s_cg − s) e_v, so
//!   `C_Mpα = C_Npα (s_cg − s_M)/d`, s_M the Magnus centre.
//! * Thesis 4.2.1.6: `C_Ypα = F_y / (q∞ S (p d/2V) α)` with F_y along e_m, so
//!   `C_Ypα = 2 C_Npα sin α_t / α_t` (→ 2 C_Npα at small α).
//! * Thesis 4.2.1.8 (as its first term shows, the moment of the loading about the nose is written
//!   ∫ f s ds): `C_Npα(thesis) = ∫ f (s − s_cg) ds / (q∞ S d (p d/2V) α) = −2 C_Mpα sin α_t / α_t`.

use std::f64::consts::PI;

use crate::math::powers::{is_gamma_7_5, pow_1_5, pow_2_5, pow_3_5};
use crate::vehicle::{BodyShape, Segment};

const GAMMA: f64 = 1.4;
const _: () = assert!(is_gamma_7_5(GAMMA));
/// `MIN_TURBULENT_REYNOLDS^(−1/5)` (= 0.1 for 10⁵).
const MIN_TURBULENT_REYNOLDS_M02: f64 = 0.1;
/// 1/√3, the forebody loading factor of 4.2.1.1 (checked in the tests).
const FRAC_1_SQRT_3: f64 = 0.577_350_269_189_625_8;
/// `MIN_TURBULENT_REYNOLDS^(1/5)` (= 10 for 10⁵).
const MIN_TURBULENT_REYNOLDS_P02: f64 = 10.0;
/// `(2/π)(4.05·2/3 − 1.15·4/15)`: the |α| coefficient of the φ-integrated cylinder loading
/// (printed as 1.52 in 4.2.1.7).
pub const CYLINDER_ALPHA_COEFFICIENT: f64 = 2.0 / PI * (4.05 * 2.0 / 3.0 - 1.15 * 4.0 / 15.0);
/// Lower limit of the local Reynolds number in the turbulent thickness law (its validity limit).
pub const MIN_TURBULENT_REYNOLDS: f64 = 1.0e5;
/// Below this free-stream Mach number the edge-state estimate is frozen at its value here.
pub const EDGE_ESTIMATE_MIN_MACH: f64 = 2.0;
/// Spin-parameter limit of the theory range ([`MagnusSpinBound::TheoryRange`]): the stationary
/// point `ν* = √(0.23 / (2·0.0159)) = 2.6894` of the spin polynomial `1 − 0.23 ν² + 0.0159 ν⁴` of
/// 4.2.1.3. Up to ν* the polynomial decreases monotonically from 1 (the spin reduces the
/// displacement-thickness asymmetry, as its leading term says); beyond it the quartic term rises
/// without bound (8.6 at ν = 5.5), which a small-spin expansion does not support. At ν* the
/// quartic term is half the quadratic one; bounding ν there keeps h continuous and C¹ in ν
/// (docs/thesis-readings.md, 4.2.1.3).
pub const THEORY_SPIN_PARAMETER_LIMIT: f64 = 2.689_368_774;
/// Spin-parameter limit of the thesis reading ([`MagnusSpinBound::ThesisReading`]): 5.5, just
/// above the baseline launch value ν = 5.41, so the thesis's launch condition is unaffected.
pub const THESIS_SPIN_PARAMETER_LIMIT: f64 = 5.5;
/// Lowest Mach number of the supersonic theory: below it the factor 1.24/√|1 − M∞²| of 4.2.1.3
/// and the edge estimate are held at their Mach-2 values (flagged).
pub const MAGNUS_MIN_MACH: f64 = 2.0;
/// Lowest body-length Reynolds number ρ∞V∞L/μ(T∞) of the turbulent thickness law of 4.2.1.5:
/// Prandtl's 1/5-power law (δ = 0.37 x Re_x^{-1/5}) holds for 5·10⁵ < Re < 10⁷ (Schlichting,
/// *Boundary-Layer Theory*, turbulent flat plate); below 5·10⁵ the boundary layer over the body is
/// laminar or transitional and the turbulent law does not describe it (flagged). Above 10⁷ the law
/// is used as the thesis uses it (Re_L ≈ 4.5·10⁹ at launch; thesis 7.4: "highly turbulent"); it
/// gives a boundary layer about 30 % thinner there than White's wide-range law
/// δ/x ≈ 0.16 Re_x^{-1/7} (not flagged: a known bias of the thesis's model, documented).
pub const MIN_TURBULENT_BODY_REYNOLDS: f64 = 5.0e5;
/// Largest total angle of attack (or, base first, π − α_t) of the small-angle theory, rad: the
/// point where the |α| of the cylinder loading starts to be saturated (0.2 rad = 11.5°; the
/// module documentation, "Any attitude"). Beyond it the loading is an extrapolation (flagged).
pub const MAGNUS_SMALL_ANGLE_LIMIT_RAD: f64 = ALPHA_SAT_START;
/// Saturation of |α| in the cylinder loading: exact up to `ALPHA_SAT_START`, tending to
/// `ALPHA_SAT_START + ALPHA_SAT_WIDTH` (rad).
const ALPHA_SAT_START: f64 = 0.2;
const ALPHA_SAT_WIDTH: f64 = 0.25;

crate::choice_enum! {
    /// Which Magnus model [`magnus`] evaluates (`aero.magnus.model`).
    pub enum MagnusModel: "MagnusModel", "Magnus force and moment model (thesis 4.2.1)" {
        /// The loading of 4.2.1.1–2 integrated along the actual body, moment about the actual cg.
        #[default]
        Integrated = 1 => ("integrated", "loading 4.2.1.1-2 integrated along the body about the actual cg"),
        /// The printed closed forms 4.2.1.7–4.2.1.8 **including the wrong-sign transfer term of
        /// 4.2.1.8** (docs/thesis-readings.md, 4.2.1.8, a bug: it puts the Magnus centre outside
        /// the body). For reproducing the thesis only.
        ThesisClosedForm = 2 => ("thesis_closed_form", "thesis closed forms 4.2.1.7-8 as printed (wrong-sign transfer term)"),
    }
}

crate::choice_enum! {
    /// Treatment of the spin parameter ν = (p d/2V)(L/d) in the factor h of 4.2.1.3
    /// (`aero.magnus.spin_bound`; docs/thesis-readings.md, 4.2.1.3).
    pub enum MagnusSpinBound: "MagnusSpinBound", "Bound of the spin parameter (p d/2V)(L/d) in the Magnus factor h (thesis 4.2.1.3)" {
        /// Default. ν bounded at [`THEORY_SPIN_PARAMETER_LIMIT`] (2.69), the stationary point of
        /// the spin polynomial: the largest ν at which the small-spin fit is monotone.
        #[default]
        TheoryRange = 1 => ("theory_range", "spin parameter bounded at 2.69, the stationary point of the spin polynomial (end of its monotone range)"),
        /// ν bounded at [`THESIS_SPIN_PARAMETER_LIMIT`] (5.5): the quartic fit as the thesis uses
        /// it at launch (ν = 5.41), where it is 7.9 instead of about 1.
        ThesisReading = 2 => ("thesis_reading", "spin parameter bounded at 5.5, just above the thesis launch value 5.41 (the fit extrapolated as the thesis uses it)"),
    }
}

impl MagnusSpinBound {
    /// The upper limit of ν this treatment uses ([`MagnusOptions::max_spin_parameter`]).
    pub fn limit(self) -> f64 {
        match self {
            MagnusSpinBound::TheoryRange => THEORY_SPIN_PARAMETER_LIMIT,
            MagnusSpinBound::ThesisReading => THESIS_SPIN_PARAMETER_LIMIT,
        }
    }
}

/// Where a flight condition lies against the range of the Magnus theory (Vaughn & Reis, thesis
/// 4.2.1): each field is true when the model is used outside it (the loads are still computed,
/// bounded or held as stated).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct MagnusRange {
    /// ν = |p| L/(2V) above [`THEORY_SPIN_PARAMETER_LIMIT`].
    pub spin_beyond_theory: bool,
    /// M∞ below [`MAGNUS_MIN_MACH`]: the supersonic factor and the edge state are held.
    pub below_supersonic: bool,
    /// Body-length Reynolds number below [`MIN_TURBULENT_BODY_REYNOLDS`].
    pub reynolds_below_turbulent: bool,
    /// min(α_t, π − α_t) above [`MAGNUS_SMALL_ANGLE_LIMIT_RAD`].
    pub alpha_beyond_small_angle: bool,
}

impl MagnusRange {
    /// True when any limit is crossed.
    pub fn any(&self) -> bool {
        self.spin_beyond_theory
            || self.below_supersonic
            || self.reynolds_below_turbulent
            || self.alpha_beyond_small_angle
    }
}

/// The spin parameter ν = |p| L/(2V) = (|p| d/2V)(L/d) of 4.2.1.3 before any bound (infinite for
/// p ≠ 0 at V = 0, 0 without spin).
pub fn spin_parameter(body: &BodyShape, cond: &MagnusCondition) -> f64 {
    let p = finite_or(cond.spin_rad_s, 0.0).abs();
    let v = finite_or(cond.speed_m_s, 0.0).abs();
    if p == 0.0 {
        0.0
    } else if v > 0.0 {
        p * body.length_m / (2.0 * v)
    } else {
        f64::INFINITY
    }
}

/// Where `cond` lies against the Magnus theory's range for `body` (no spin: no Magnus force, no
/// flag; the limits are the constants above, independent of [`MagnusSpinBound`]).
pub fn magnus_range(body: &BodyShape, cond: &MagnusCondition) -> MagnusRange {
    if finite_or(cond.spin_rad_s, 0.0) == 0.0 || cond.speed_m_s.is_nan() || cond.speed_m_s <= 0.0 {
        return MagnusRange::default();
    }
    let a = finite_or(cond.alpha_t_rad, 0.0).abs().min(PI);
    let re_l = finite_or(cond.density_kg_m3, 0.0).max(0.0) * cond.speed_m_s * body.length_m
        / sutherland_viscosity(finite_or(cond.temperature_k, 288.15));
    MagnusRange {
        spin_beyond_theory: spin_parameter(body, cond) > THEORY_SPIN_PARAMETER_LIMIT,
        below_supersonic: finite_or(cond.mach, 0.0).abs() < MAGNUS_MIN_MACH,
        reynolds_below_turbulent: re_l < MIN_TURBULENT_BODY_REYNOLDS,
        alpha_beyond_small_angle: a.min(PI - a) > MAGNUS_SMALL_ANGLE_LIMIT_RAD,
    }
}

crate::choice_enum! {
    /// Reading of the reference temperature ratio T'/T of 4.2.1.4 (docs/thesis-readings.md,
    /// 4.2.1.4; `aero.magnus.reference_temperature`).
    pub enum MagnusReferenceTemperature: "MagnusReferenceTemperature", "Mach number and temperature in Eckert's reference temperature 4.2.1.4" {
        /// Default. Eckert's correlation in its own (edge) variables:
        /// `T'/T_E = 1 + 0.037 M_E² + 0.5 (T_w/T_E − 1)`, with M_E, T_E the boundary-layer edge
        /// state of the forebody cone from [`edge_state`]. Eckert's reference temperature is
        /// defined relative to the edge state, and the thesis names M_E; this is the consistent
        /// reading.
        #[default]
        Edge = 1 => ("edge_mach", "Eckert reference temperature with the boundary-layer edge Mach number and temperature"),
        /// `T'/T∞ = 1 + 0.037 M∞² + 0.5 (T_w/T∞ − 1)`: free-stream Mach and temperature (the
        /// printed normalisation by T∞, with M_E taken as M∞). At M 30 this gives T'/T ≈ 40 and a
        /// base boundary-layer thickness larger than the body radius.
        FreeStream = 2 => ("free_stream_mach", "with the free-stream Mach number and temperature (closest to the printed form)"),
    }
}

/// Nose-blunting velocity correction V_c/V∞ of 4.2.1.5 (forebody only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BluntingCorrection {
    /// V_c/V∞ = 1 (the assumption of the closed forms).
    None,
    /// Default. The forebody edge velocity goes from the entropy-layer value at the tip (gas that
    /// crossed the normal shock, expanded isentropically from the pitot pressure to the cone
    /// pressure) to the sharp-cone value (gas behind the cone shock), with weight
    /// `exp(−s / (swallowing_nose_radii · r_n))` on the entropy-layer value. A sharp nose (r_n = 0)
    /// gives the sharp-cone value everywhere, so the correction is continuous in r_n.
    EntropyLayer {
        /// Entropy-layer swallowing length in nose radii. Default 20: a mass balance between the
        /// normal-shock stream tube (≈ π(2 r_n)² ρ∞V∞) and the turbulent forebody boundary layer of
        /// the baseline vehicle swallows it within 10–30 nose radii.
        swallowing_nose_radii: f64,
    },
}

impl Default for BluntingCorrection {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl BluntingCorrection {
    /// The default entropy-layer correction (20 nose radii).
    pub const DEFAULT: Self = BluntingCorrection::EntropyLayer {
        swallowing_nose_radii: 20.0,
    };
}

/// Options of the Magnus model. `Default` gives the documented defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MagnusOptions {
    /// Default [`MagnusModel::Integrated`].
    pub model: MagnusModel,
    /// Default [`MagnusReferenceTemperature::Edge`] (see there for the reason).
    pub reference_temperature: MagnusReferenceTemperature,
    /// Side-wall temperature T_w, K. Default 4000 K: the graphite ablation temperature of the
    /// thermal model (docs/thesis-readings.md, 5.1.1; thesis ≈ 4000 K). At the launch heat fluxes (kW/cm²) the wall
    /// reaches radiative equilibrium near that temperature within a fraction of a second, so a cold
    /// 300 K wall would describe only the first instants. (300 K changes the Edge-reading
    /// coefficients by about −10 %.)
    pub wall_temperature_k: f64,
    /// Nose-blunting velocity correction. Default [`BluntingCorrection::DEFAULT`].
    pub blunting: BluntingCorrection,
    /// Upper limit of the spin parameter ν = (p d/2V)(L/d) inside h. Default
    /// [`MagnusSpinBound::default`]'s limit (`aero.magnus.spin_bound`: 2.69 for the theory
    /// range, 5.5 for the thesis reading, where the baseline launch ν ≈ 5.41 is unaffected;
    /// beyond its stationary point the quartic of 4.2.1.3 grows as ν⁴).
    pub max_spin_parameter: f64,
    /// Ablation side force as a fraction of the normal force (thesis 3.2.2.3). Default 0 ("may be
    /// neglected"); experiments give at most about 0.01. Used by [`ablation_side_force`] callers.
    pub ablation_side_force_ratio: f64,
}

impl Default for MagnusOptions {
    fn default() -> Self {
        Self {
            model: MagnusModel::Integrated,
            reference_temperature: MagnusReferenceTemperature::Edge,
            wall_temperature_k: 4000.0,
            blunting: BluntingCorrection::DEFAULT,
            max_spin_parameter: MagnusSpinBound::default().limit(),
            ablation_side_force_ratio: 0.0,
        }
    }
}

/// Flight condition for the Magnus model (free stream and body rates).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MagnusCondition {
    /// Air-relative speed V∞, m/s.
    pub speed_m_s: f64,
    /// Free-stream density ρ∞, kg/m³.
    pub density_kg_m3: f64,
    /// Free-stream static temperature T∞, K.
    pub temperature_k: f64,
    /// Free-stream Mach number M∞.
    pub mach: f64,
    /// Spin rate p about the symmetry axis, rad/s (signed).
    pub spin_rad_s: f64,
    /// Total angle of attack α_t ∈ [0, π], rad.
    pub alpha_t_rad: f64,
}

/// Magnus coefficients (see the module documentation for the conventions).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MagnusCoefficients {
    /// C_Npα: force per q∞ S (p d/V) sin α_t along e_m (< 0: classical direction).
    pub cn_p_alpha: f64,
    /// C_Mpα: moment about the cg per q∞ S d (p d/V) sin α_t along e_v.
    pub cm_p_alpha: f64,
    /// Centre of the Magnus force, m behind the nose tip (`s_cg − C_Mpα d / C_Npα`).
    pub center_m: f64,
    /// Thesis 4.2.1.6 C_Ypα (per p d/(2V) and α): `2 C_Npα sin α_t / α_t`.
    pub cy_pa_thesis: f64,
    /// Thesis 4.2.1.8 C_Npα (per p d/(2V) and α, thesis sign): `−2 C_Mpα sin α_t / α_t`.
    pub cn_pa_thesis: f64,
    /// The factor h (4.2.1.3) used; the coefficients are proportional to it.
    pub h: f64,
    /// The reference-temperature ratio T'/T used (4.2.1.4, per the selected reading).
    pub reference_temperature_ratio: f64,
}

impl MagnusCoefficients {
    /// Magnus force along e_m (N) and moment about the cg along e_v (N·m) for body diameter
    /// `diameter_m` at `cond`. Zero for p = 0, V = 0 or α_t ∈ {0, π}.
    pub fn force_moment(&self, diameter_m: f64, cond: &MagnusCondition) -> (f64, f64) {
        let s_ref = 0.25 * PI * diameter_m * diameter_m;
        // q∞ S (p d / V) = ½ ρ V p d S: no division by V.
        let k = 0.5
            * cond.density_kg_m3
            * cond.speed_m_s
            * cond.spin_rad_s
            * diameter_m
            * s_ref
            * cond.alpha_t_rad.sin();
        (k * self.cn_p_alpha, k * diameter_m * self.cm_p_alpha)
    }
}

/// Boundary-layer edge state of the forebody cone at zero incidence (used for the Edge reading of
/// T'/T and for the blunting correction).
///
/// Tangent-cone estimate, γ = 1.4 perfect gas: cone surface pressure from modified Newtonian,
/// `p_c/p∞ = 1 + (γ/2) M∞² C_pmax sin²θ_c` (C_pmax the Rayleigh pitot value); the cone shock is the
/// oblique shock with that pressure ratio (normal Mach `M_n² = 1 + (p_c/p∞ − 1)(γ+1)/(2γ)`), whose
/// total-pressure loss sets the edge entropy; the edge Mach number follows isentropically from that
/// total pressure to p_c, and T_E from the conserved total temperature. For the entropy layer of a
/// blunted nose the total pressure is the pitot pressure instead. At M 30 and θ_c = 10° this gives
/// M_E ≈ 11.2, T_E ≈ 7.0 T∞ (a Taylor–Maccoll solution gives M_E ≈ 11), and an entropy-layer Mach
/// number ≈ 2.9. Below [`EDGE_ESTIMATE_MIN_MACH`] the ratios are frozen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeState {
    /// Edge Mach number behind the cone shock, M_E.
    pub mach: f64,
    /// Edge temperature over free-stream temperature, T_E/T∞.
    pub temperature_ratio: f64,
    /// Sharp-cone edge velocity over V∞.
    pub velocity_ratio: f64,
    /// Entropy-layer (normal-shock) edge Mach number at the cone pressure.
    pub entropy_layer_mach: f64,
    /// Entropy-layer edge velocity over V∞.
    pub entropy_layer_velocity_ratio: f64,
}

/// Edge state on a cone of half-angle `cone_half_angle_rad` at free-stream Mach `mach`.
pub fn edge_state(mach: f64, cone_half_angle_rad: f64) -> EdgeState {
    let g = GAMMA;
    let m = if mach.is_finite() {
        mach.max(EDGE_ESTIMATE_MIN_MACH)
    } else {
        EDGE_ESTIMATE_MIN_MACH
    };
    let m2 = m * m;
    // γ = 1.4: γ/(γ − 1) = 7/2 and 1/(γ − 1) = 5/2 (math::powers).
    let t0 = 1.0 + 0.5 * (g - 1.0) * m2; // T0/T∞
    let p0 = pow_3_5(t0); // p0/p∞
                          // Rayleigh pitot p02/p∞ (m ≥ 2 > 1).
    let pitot = pow_3_5((g + 1.0).powi(2) * m2 / (4.0 * g * m2 - 2.0 * (g - 1.0)))
        * (1.0 - g + 2.0 * g * m2)
        / (g + 1.0);
    let cp_max = (pitot - 1.0) / (0.5 * g * m2);
    let th = cone_half_angle_rad.clamp(0.0, 0.5 * PI);
    let p_normal = 1.0 + 2.0 * g / (g + 1.0) * (m2 - 1.0);
    let pc = (1.0 + 0.5 * g * m2 * cp_max * th.sin().powi(2)).min(p_normal);
    let mn2 = 1.0 + (pc - 1.0) * (g + 1.0) / (2.0 * g);
    let shock_p0_ratio = pow_3_5((g + 1.0) * mn2 / ((g - 1.0) * mn2 + 2.0))
        * pow_2_5((g + 1.0) / (2.0 * g * mn2 - (g - 1.0)));
    let expand = |p0_edge: f64| -> (f64, f64) {
        let tt = (p0_edge / pc).max(1.0).powf((g - 1.0) / g); // 1 + (γ−1)/2 M_E²
        let me2 = (tt - 1.0) / (0.5 * (g - 1.0));
        let v_ratio = (t0 * me2 / (tt * m2)).sqrt().min(1.0);
        (me2.sqrt(), v_ratio)
    };
    let (me, vr) = expand(p0 * shock_p0_ratio);
    let (meb, vrb) = expand(pitot);
    EdgeState {
        mach: me,
        temperature_ratio: t0 / (1.0 + 0.5 * (g - 1.0) * me * me),
        velocity_ratio: vr,
        entropy_layer_mach: meb,
        entropy_layer_velocity_ratio: vrb,
    }
}

/// Sutherland viscosity of air, Pa·s.
pub fn sutherland_viscosity(temperature_k: f64) -> f64 {
    let t = temperature_k.max(1.0);
    1.458e-6 * pow_1_5(t) / (t + 110.4)
}

/// The factors of the Magnus model at a flight condition (for reports and tabulation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MagnusFactors {
    /// h of 4.2.1.3.
    pub h: f64,
    /// T'/T of 4.2.1.4 (selected reading).
    pub reference_temperature_ratio: f64,
    /// Spin parameter ν = (p d/2V)(L/d) used in h (after the limit).
    pub spin_parameter: f64,
    /// Free-stream Reynolds number per metre ρ∞V∞/μ(T∞), 1/m.
    pub reynolds_per_m: f64,
    /// Edge state of the forebody cone.
    pub edge: EdgeState,
}

/// Half-angle of the first cone segment (0 if there is none).
fn forebody_cone_angle(body: &BodyShape) -> f64 {
    body.segments
        .iter()
        .find_map(Segment::cone_inclination_rad)
        .unwrap_or(0.0)
}

fn finite_or(x: f64, v: f64) -> f64 {
    if x.is_finite() {
        x
    } else {
        v
    }
}

/// h, T'/T, ν, Re per metre and the edge state at `cond` (model-independent parts).
pub fn magnus_factors(
    body: &BodyShape,
    cond: &MagnusCondition,
    opts: &MagnusOptions,
) -> MagnusFactors {
    let t_inf = finite_or(cond.temperature_k, 288.15).max(1.0);
    let mach = finite_or(cond.mach, 0.0).abs();
    let speed = finite_or(cond.speed_m_s, 0.0).abs();
    let rho = finite_or(cond.density_kg_m3, 0.0).max(0.0);
    let p = finite_or(cond.spin_rad_s, 0.0);
    let edge = edge_state(mach, forebody_cone_angle(body));
    let tw = opts.wall_temperature_k.max(1.0);
    let tau = match opts.reference_temperature {
        MagnusReferenceTemperature::FreeStream => {
            1.0 + 0.037 * mach * mach + 0.5 * (tw / t_inf - 1.0)
        }
        MagnusReferenceTemperature::Edge => {
            let te = edge.temperature_ratio * t_inf;
            1.0 + 0.037 * edge.mach * edge.mach + 0.5 * (tw / te - 1.0)
        }
    };
    // ν = (p d / 2V)(L/d) = p L / (2V), limited.
    let nu_max = opts.max_spin_parameter.max(0.0);
    let nu = if p == 0.0 {
        0.0
    } else if speed > 0.0 {
        (p.abs() * body.length_m / (2.0 * speed)).min(nu_max)
    } else {
        nu_max
    };
    let nu2 = nu * nu;
    let bracket = 1.0 - 0.23 * nu2 + 0.0159 * nu2 * nu2;
    // The supersonic factor 1.24/sqrt|1 − M²| is held at its Mach-2 value below Mach 2: the
    // theory is a supersonic one and the factor is singular at M = 1.
    let h = 1.3 / tau + 0.04 + bracket * 1.24 / (mach * mach - 1.0).max(3.0).sqrt();
    MagnusFactors {
        h,
        reference_temperature_ratio: tau,
        spin_parameter: nu,
        reynolds_per_m: rho * speed / sutherland_viscosity(t_inf),
        edge,
    }
}

/// Saturated |α| of the cylinder loading (see the module documentation).
fn saturated_alpha(alpha_t: f64) -> f64 {
    let a = alpha_t.abs().min(PI);
    let a = a.min(PI - a);
    if a <= ALPHA_SAT_START {
        a
    } else {
        ALPHA_SAT_START + ALPHA_SAT_WIDTH * ((a - ALPHA_SAT_START) / ALPHA_SAT_WIDTH).tanh()
    }
}

/// Everything the loading needs, evaluated once per call.
struct Loading {
    tau: f64,
    re_per_m: f64,
    /// Cylinder φ-integral factor 1 − 1.5237 α̃.
    cyl_alpha: f64,
    /// (V_sharp, V_blunt − V_sharp, 1/(K r_n)) of the blunting correction.
    v_sharp: f64,
    v_blunt_excess: f64,
    inv_swallow_m: f64,
}

impl Loading {
    fn new(body: &BodyShape, f: &MagnusFactors, alpha_t: f64, opts: &MagnusOptions) -> Self {
        let (v_sharp, v_blunt_excess, inv_swallow_m) = match opts.blunting {
            BluntingCorrection::None => (1.0, 0.0, 0.0),
            BluntingCorrection::EntropyLayer {
                swallowing_nose_radii,
            } => {
                let vs = f.edge.velocity_ratio;
                let l = swallowing_nose_radii * body.nose_radius_m;
                if l > 0.0 {
                    (vs, f.edge.entropy_layer_velocity_ratio - vs, 1.0 / l)
                } else {
                    (vs, 0.0, 0.0)
                }
            }
        };
        Self {
            tau: f.reference_temperature_ratio,
            re_per_m: f.reynolds_per_m,
            cyl_alpha: 1.0 - CYLINDER_ALPHA_COEFFICIENT * saturated_alpha(alpha_t),
            v_sharp,
            v_blunt_excess,
            inv_swallow_m,
        }
    }

    /// Turbulent thickness 0.37 x Re_x^{-1/5} (T'/T), without the cone factors.
    #[inline]
    fn delta(&self, s: f64) -> f64 {
        let re = (self.re_per_m * s).max(MIN_TURBULENT_REYNOLDS);
        0.37 * s * self.tau / re.powf(0.2)
    }

    /// Weight w(s) (m²) of the loading: f(s) = −h ρ p V sin α_t (π/2) w(s). `forebody`: the
    /// segment is the cap or the nose cone (4.2.1.1); otherwise it is behind the shoulder and
    /// carries the afterbody loading 4.2.1.2 with its local radius (cylinder, boattail, flare).
    #[inline]
    fn weight(&self, seg: &Segment, forebody: bool, s: f64) -> f64 {
        self.shape(seg, forebody, s) * self.delta(s)
    }

    /// w(s)/δ(s): the weight without the boundary-layer thickness.
    #[inline]
    fn shape(&self, seg: &Segment, forebody: bool, s: f64) -> f64 {
        match *seg {
            Segment::Cone { .. } if !forebody => 1.5 * seg.radius_at_m(s) * self.cyl_alpha,
            Segment::SphericalCap { .. } | Segment::Cone { .. } => {
                let vc = if self.inv_swallow_m > 0.0 {
                    self.v_sharp + self.v_blunt_excess * (-s * self.inv_swallow_m).exp()
                } else {
                    self.v_sharp
                };
                seg.radius_at_m(s) * vc / 3f64.sqrt()
            }
            Segment::Cylinder { radius_m, .. } => 1.5 * radius_m * self.cyl_alpha,
        }
    }
}

/// (∫ w ds, ∫ w s ds) over the body, each segment [a, b] in the variable t = s^{1/5} (s = t⁵,
/// ds = 5t⁴ dt) by Gauss–Legendre in t, each segment split where the local Reynolds number
/// crosses the law's floor (t = 10⁵^{1/5} Re^{−1/5}: the loading has a kink there). On each
/// side of the floor the thickness is a monomial in t (δ ∝ t⁴ above, t⁵ below), so the
/// integrand is a polynomial in t on the cylinder (degree ≤ 9) and on a boattail or flare
/// (degree ≤ 14): 8 points integrate it exactly. On the nose cone the blunting factor
/// e^{−s/(K r_n)} makes it smooth but not polynomial (8 points), and on the cap (a share below
/// 1e-4 of the loading) the radius is a square root (4 points); the loading integrals agree with
/// a 1024-point composite rule per segment to 3e-8, also for noses of r_n/d = 0.01 and 0.001
/// (test). No `pow` per node: one for Re^{−1/5} and one per segment end (issue 13).
fn integrate(body: &BodyShape, l: &Loading) -> (f64, f64) {
    let (mut i0, mut i1) = (0.0, 0.0);
    // 0.37 τ Re^{-1/5}; Re = 0 (no flow) leaves every node on the floor branch.
    let thick = 0.37 * l.tau;
    let (re_m02, t_floor) = if l.re_per_m > 0.0 {
        let r = l.re_per_m.powf(-0.2);
        (r, MIN_TURBULENT_REYNOLDS_P02 * r)
    } else {
        (0.0, f64::INFINITY)
    };
    let mut t_end = (f64::NAN, 0.0); // (s, s^{1/5}) of the last segment end
    let mut fifth_root = |s: f64| {
        if s == t_end.0 {
            t_end.1
        } else {
            let t = if s > 0.0 { s.powf(0.2) } else { 0.0 };
            t_end = (s, t);
            t
        }
    };
    let gl4 = &crate::math::quadrature::GAUSS_LEGENDRE_4;
    let gl8 = &crate::math::quadrature::GAUSS_LEGENDRE_8;
    for seg in &body.segments {
        let (a, b) = seg.span_m();
        if b <= a {
            continue;
        }
        let forebody = body.is_forebody(seg);
        let (ta, tb) = (fifth_root(a), fifth_root(b));
        let (nodes, weights): (&[f64], &[f64]) = match seg {
            Segment::SphericalCap { .. } => (&gl4.nodes, &gl4.weights),
            _ => (&gl8.nodes, &gl8.weights),
        };
        // w/δ on this segment (`Loading::shape`, hoisted): factor · radius(s) · blunting(s),
        // the radius c0 + c1 s on a frustum or cylinder, √(s (2R − s)) on the cap.
        let (factor, blunted) = if forebody {
            if l.inv_swallow_m > 0.0 {
                (FRAC_1_SQRT_3, true)
            } else {
                (FRAC_1_SQRT_3 * l.v_sharp, false)
            }
        } else {
            (1.5 * l.cyl_alpha, false)
        };
        let (c0, c1, cap_radius) = match *seg {
            Segment::SphericalCap { radius_m, .. } => (0.0, 0.0, Some(radius_m)),
            Segment::Cone {
                s0_m,
                r0_m,
                s1_m,
                r1_m,
            } => {
                let c1 = (r1_m - r0_m) / (s1_m - s0_m);
                (r0_m - c1 * s0_m, c1, None)
            }
            Segment::Cylinder { radius_m, .. } => (radius_m, 0.0, None),
        };
        // The pieces [ta, t_floor] (below the floor) and [t_floor, tb] (above).
        let split = t_floor.clamp(ta, tb);
        for (p0, p1, above) in [(ta, split, false), (split, tb, true)] {
            let dt = p1 - p0;
            if dt <= 0.0 {
                continue;
            }
            let scale = if above {
                thick * re_m02
            } else {
                thick * MIN_TURBULENT_REYNOLDS_M02
            };
            let ds_weight = 2.5 * factor * dt; // ds = 5 t⁴ dt, the rule on [−1, 1] halved
            for (x, wt) in nodes.iter().zip(weights) {
                let t = p0 + 0.5 * dt * (1.0 + x);
                let t4 = (t * t) * (t * t);
                let s = t4 * t;
                // δ = scale · t⁴ above the floor, scale · t⁵ below it.
                let delta = if above { scale * t4 } else { scale * s };
                let radius = match cap_radius {
                    Some(r) => (s * (2.0 * r - s)).max(0.0).sqrt(),
                    None => c0 + c1 * s,
                };
                let vc = if blunted {
                    l.v_sharp + l.v_blunt_excess * (-s * l.inv_swallow_m).exp()
                } else {
                    1.0
                };
                let w = radius * vc * delta * t4 * ds_weight * wt;
                i0 += w;
                i1 += w * s;
            }
        }
    }
    (i0, i1)
}

/// Magnus loading along e_m at station `s_m` (N/m): `f(s) = −h ρ∞ p V∞ sin α_t (π/2) w(s)`.
/// Zero outside the body. [`magnus`] integrates exactly this.
pub fn magnus_loading_n_per_m(
    body: &BodyShape,
    cond: &MagnusCondition,
    opts: &MagnusOptions,
    s_m: f64,
) -> f64 {
    let f = magnus_factors(body, cond, opts);
    let l = Loading::new(body, &f, cond.alpha_t_rad, opts);
    let Some(seg) = body.segments.iter().find(|seg| {
        let (a, b) = seg.span_m();
        s_m >= a && s_m <= b
    }) else {
        return 0.0;
    };
    -f.h * cond.density_kg_m3
        * cond.spin_rad_s
        * cond.speed_m_s
        * cond.alpha_t_rad.sin()
        * 0.5
        * PI
        * l.weight(seg, body.is_forebody(seg), s_m)
}

/// `sin α / α`, 1 at 0.
fn sinc(a: f64) -> f64 {
    if a.abs() < 1e-8 {
        1.0
    } else {
        a.sin() / a
    }
}

/// Magnus coefficients of `body` about the cg at `s_cg_m` (m behind the nose tip).
///
/// Cheap (≈ 0.4 µs): one edge estimate and 8 or 16 Gauss points per segment piece, no `pow` per point.
/// Finite for any α_t, p, and V ≥ 0. The cap carries the forebody (cone) loading with its local
/// radius (Vaughn & Reis give no separate sphere loading; its share is below 1e-4 for the
/// baseline vehicle).
pub fn magnus(
    body: &BodyShape,
    s_cg_m: f64,
    cond: &MagnusCondition,
    opts: &MagnusOptions,
) -> MagnusCoefficients {
    let f = magnus_factors(body, cond, opts);
    let a = finite_or(cond.alpha_t_rad, 0.0);
    let d = body.diameter_m;
    let (cn, cm, center) = match opts.model {
        MagnusModel::Integrated => {
            let l = Loading::new(body, &f, a, opts);
            let (i0, i1) = integrate(body, &l);
            let s_ref = 0.25 * PI * d * d;
            // C_Npα = −(π h / (S d)) ∫ w ds ; C_Mpα = −(π h / (S d²)) ∫ w (s_cg − s) ds.
            let cn = -PI * f.h * i0 / (s_ref * d);
            let cm = -PI * f.h * (s_cg_m * i0 - i1) / (s_ref * d * d);
            let center = if i0 > 0.0 { i1 / i0 } else { s_cg_m };
            (cn, cm, center)
        }
        MagnusModel::ThesisClosedForm => {
            let c = closed_form_from_factors(body, s_cg_m, &f, a);
            let cn = 0.5 * c.cy_pa;
            let cm = -0.5 * c.cn_pa_printed;
            (cn, cm, c.center_printed_m)
        }
    };
    let sc = sinc(a);
    MagnusCoefficients {
        cn_p_alpha: cn,
        cm_p_alpha: cm,
        center_m: center,
        cy_pa_thesis: 2.0 * cn * sc,
        cn_pa_thesis: -2.0 * cm * sc,
        h: f.h,
        reference_temperature_ratio: f.reference_temperature_ratio,
    }
}

/// The printed closed forms 4.2.1.7–4.2.1.8 (thesis normalisation: per p d/(2V) and α, thesis
/// moment sign; see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MagnusClosedForm {
    /// 4.2.1.7 as printed: `−1.233 h (T'/T)(1 − 1.52|α|) (L₁/d)²/Re_{L₁}^{1/5}
    /// [1 − (1 − 0.284/(1 − 1.52|α|)) (L_c/L₁)^{9/5}]`.
    pub cy_pa: f64,
    /// 4.2.1.8 as printed, **with the wrong-sign transfer term `+ (x_cg/d) C_Ypα`** (a bug: docs/thesis-readings.md, 4.2.1.8).
    pub cn_pa_printed: f64,
    /// 4.2.1.8 with the moment moved to the cg with the right sign: first term − (x_cg/d) C_Ypα.
    pub cn_pa_corrected: f64,
    /// Magnus centre implied by the printed 4.2.1.8, m behind the nose: `s_cg + d C_Npα/C_Ypα`.
    pub center_printed_m: f64,
    /// Magnus centre implied by the corrected transfer (= the first term's centre about the nose).
    pub center_corrected_m: f64,
}

/// Closed forms 4.2.1.7–4.2.1.8 at `cond` with the selected T'/T reading and h. L₁ = body length,
/// L_c = shoulder station (cone taken from the tip), both in calibers; Re_{L₁} free-stream. |α| is
/// the saturated α̃ of the integrated model (identical below 0.2 rad).
///
/// Assumptions of the closed forms: sharp cone from the tip to L_c and a cylinder to L₁, one T'/T
/// and h for the whole body, V_c/V∞ = 1, sin α ≈ α, boundary layer from the tip. Re-deriving them
/// from 4.2.1.1–2 under these assumptions gives the force and nose-moment constants 1.2333 and
/// 0.79286 and the |α| coefficient 1.5237 (printed 1.233, 0.793, 1.52), but cone constants 0.2474
/// (force) and 0.2836 (moment), where the thesis prints 0.284 and 0.866 (docs/thesis-readings.md, 4.2.1.7/8: mutually
/// inconsistent; the printed force constant is the moment's).
pub fn magnus_closed_form(
    body: &BodyShape,
    s_cg_m: f64,
    cond: &MagnusCondition,
    opts: &MagnusOptions,
) -> MagnusClosedForm {
    let f = magnus_factors(body, cond, opts);
    closed_form_from_factors(body, s_cg_m, &f, finite_or(cond.alpha_t_rad, 0.0))
}

fn closed_form_from_factors(
    body: &BodyShape,
    s_cg_m: f64,
    f: &MagnusFactors,
    alpha_t: f64,
) -> MagnusClosedForm {
    let d = body.diameter_m;
    let l1 = body.length_m / d;
    let lc = (body.shoulder_station_m() / d).min(l1);
    let re_l1 = (f.reynolds_per_m * body.length_m).max(MIN_TURBULENT_REYNOLDS);
    let k = 1.0 - 1.52 * saturated_alpha(alpha_t);
    let base = f.h * f.reference_temperature_ratio * k / re_l1.powf(0.2);
    let r = lc / l1;
    let cy = -1.233 * base * l1 * l1 * (1.0 - (1.0 - 0.284 / k) * r.powf(1.8));
    let first = -0.793 * base * l1 * l1 * l1 * (1.0 - (1.0 - 0.866 / k) * r.powf(2.8));
    let xcg = s_cg_m / d;
    let printed = first + xcg * cy;
    let corrected = first - xcg * cy;
    let ratio = |c: f64| if cy != 0.0 { c / cy } else { 0.0 };
    MagnusClosedForm {
        cy_pa: cy,
        cn_pa_printed: printed,
        cn_pa_corrected: corrected,
        center_printed_m: s_cg_m + d * ratio(printed),
        center_corrected_m: s_cg_m + d * ratio(corrected),
    }
}

/// Ablation side force (thesis 3.2.2.3), per q∞ S and q∞ S d.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AblationSideForce {
    /// Force coefficient along the direction u_M of the Magnus force: `−ratio·|C_N|` (≤ 0, i.e.
    /// opposite to the Magnus force). For the classical Magnus force u_M = −sign(p) e_m, so the
    /// e_m component is `−sign(p)·cy`.
    pub cy: f64,
    /// Moment about the cg, per q∞ S d, along x̂ × u_M: `cy (s_cg − center)/d` (the same relation
    /// as C_Mpα to C_Npα). Its e_v component is `−sign(p)·cm` for u_M = −sign(p) e_m.
    pub cm: f64,
    /// Point of action, m behind the nose tip.
    pub center_m: f64,
}

/// Ablation side force for normal-force coefficient `cn` and `ratio` (fraction of the normal force,
/// [`MagnusOptions::ablation_side_force_ratio`]).
///
/// Point of action: the planform-area centroid of the forebody (cap and nose cone; not a boattail
/// or flare, [`BodyShape::is_forebody`]), which for a sharp
/// cone is the Newtonian centre of pressure of the cone (2/3 of its length). The differential
/// ablation that causes the force is concentrated where the heating is, on the nose and forebody.
/// The force requires spin (thermal lag); the caller applies it only for p ≠ 0.
pub fn ablation_side_force(
    body: &BodyShape,
    s_cg_m: f64,
    cn: f64,
    ratio: f64,
) -> AblationSideForce {
    let (mut a0, mut a1) = (0.0, 0.0);
    for seg in body.segments.iter().filter(|s| body.is_forebody(s)) {
        let (a, b) = seg.span_m();
        let gl = &crate::math::quadrature::GAUSS_LEGENDRE_16;
        for (x, wk) in gl.nodes.iter().zip(gl.weights) {
            let s = a + (b - a) * 0.5 * (1.0 + x);
            let w = seg.radius_at_m(s) * 0.5 * wk * (b - a);
            a0 += w;
            a1 += w * s;
        }
    }
    let center = if a0 > 0.0 { a1 / a0 } else { 0.0 };
    let cy = -ratio.max(0.0) * finite_or(cn, 0.0).abs();
    AblationSideForce {
        cy,
        cm: cy * (s_cg_m - center) / body.diameter_m,
        center_m: center,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Ref.: 4.2.1.2 integrated numerically over φ_M (midpoint rule, 20000 cells) against the
    /// closed-form factor (π/2)(1 − 1.5237|α|); tolerance 1e-8 (midpoint error ~1e-9).
    #[test]
    fn cylinder_phi_integral_matches_closed_form() {
        for alpha in [0.0, 0.01, 0.1] {
            let n = 20000;
            let mut sum = 0.0;
            for i in 0..n {
                let phi = (i as f64 + 0.5) * PI / n as f64;
                let load = if phi <= 0.5 * PI {
                    phi.sin()
                } else {
                    phi.sin() + alpha * (4.05 * (2.0 * phi).sin() + 1.15 * (4.0 * phi).sin())
                };
                sum += load * phi.sin() * PI / n as f64;
            }
            let closed = 0.5 * PI * (1.0 - CYLINDER_ALPHA_COEFFICIENT * alpha);
            assert_relative_eq!(sum, closed, max_relative = 1e-8);
        }
        assert_relative_eq!(CYLINDER_ALPHA_COEFFICIENT, 1.5237, epsilon = 1e-4);
    }

    /// Ref.: oblique/normal-shock relations (NACA 1135); a 10° cone at M 30 has M_E ≈ 11 (Taylor–
    /// Maccoll); tolerance: the tangent-cone estimate is within ±1.5 of that.
    #[test]
    fn edge_state_is_plausible() {
        let e = edge_state(30.0, 10f64.to_radians());
        assert!((9.5..12.5).contains(&e.mach), "{e:?}");
        assert!((5.0..9.0).contains(&e.temperature_ratio), "{e:?}");
        assert!(e.entropy_layer_mach < e.mach && e.entropy_layer_velocity_ratio < e.velocity_ratio);
        // No cone: no shock, edge = free stream.
        let e0 = edge_state(30.0, 0.0);
        assert_relative_eq!(e0.mach, 30.0, max_relative = 1e-9);
        assert_relative_eq!(e0.velocity_ratio, 1.0, max_relative = 1e-9);
    }

    /// The t = s^{1/5} rule of `integrate` (no `pow` per node) against an independent
    /// quadrature of the same loading in s: 64 panels × 16 points per segment of
    /// [`magnus_loading_n_per_m`] (which evaluates δ with `powf`), on the thesis body, a
    /// boattail-and-flare body, at sea level (Re ≈ 5·10⁸ /m, the Reynolds floor only in the first
    /// 0.2 mm of the cap), at a density whose floor Re·s = 10⁵ falls inside the cylinder (the kink
    /// of δ) and at 80 km (the whole body on the floor). Tolerance 1e-9 relative without a kink
    /// (measured 1e-11), 2e-4 with it (measured 8e-5: a 16-point rule of a function with a slope
    /// jump); issue 13 asks ≤ 0.5 %.
    #[test]
    fn integrated_quadrature_matches_a_fine_reference() {
        use crate::vehicle::AftBody;
        let bodies = [
            BodyShape::sphere_cone_cylinder(0.1, 10.0, 0.13, 10f64.to_radians()).expect("body"),
            // Small noses: the blunting factor decays within the first part of the cone.
            BodyShape::sphere_cone_cylinder(0.1, 10.0, 0.01, 10f64.to_radians()).expect("body"),
            BodyShape::sphere_cone_cylinder(0.1, 10.0, 0.001, 20f64.to_radians()).expect("body"),
            BodyShape::with_aft_body(
                0.1,
                10.0,
                0.13,
                10f64.to_radians(),
                &AftBody {
                    boattail_length_m: 0.08,
                    boattail_angle_rad: 5f64.to_radians(),
                    flare_length_m: 0.05,
                    flare_angle_rad: 8f64.to_radians(),
                },
            )
            .expect("body"),
        ];
        let opts = MagnusOptions::default();
        // (density, temperature, tolerance): sea level, Re·s floor inside the cylinder, 80 km.
        // The model splits its segments at the floor's kink and is exact there (the reference's
        // composite rule has the kink inside one panel: 1e-8 in the middle case); the 8-point
        // rule on the blunted nose cone gives up to 2e-8 (the issue's limit for the Magnus
        // model is 0.5 %).
        for (rho, t, tol) in [
            (1.225, 288.15, 4e-8),
            (3.4e-4, 250.0, 4e-8),
            (1.8e-5, 198.6, 4e-8),
        ] {
            for body in &bodies {
                let cond = MagnusCondition {
                    speed_m_s: 8000.0,
                    density_kg_m3: rho,
                    temperature_k: t,
                    mach: 8000.0 / (1.4f64 * 287.053 * t).sqrt(),
                    spin_rad_s: 17000.0,
                    alpha_t_rad: 0.05,
                };
                let f = magnus_factors(body, &cond, &opts);
                let l = Loading::new(body, &f, cond.alpha_t_rad, &opts);
                let (i0, i1) = integrate(body, &l);
                let scale = -f.h * rho * 17000.0 * 8000.0 * 0.05f64.sin() * 0.5 * PI;
                let (mut r0, mut r1) = (0.0, 0.0);
                for seg in &body.segments {
                    let (a, b) = seg.span_m();
                    if b > a {
                        let load = |s: f64| magnus_loading_n_per_m(body, &cond, &opts, s) / scale;
                        r0 += crate::math::quadrature::integrate(a, b, 64, 16, load);
                        r1 += crate::math::quadrature::integrate(a, b, 64, 16, |s| s * load(s));
                    }
                }
                assert_relative_eq!(i0, r0, max_relative = tol);
                assert_relative_eq!(i1, r1, max_relative = tol);
            }
        }
        assert_relative_eq!(
            MIN_TURBULENT_REYNOLDS.powf(-0.2),
            MIN_TURBULENT_REYNOLDS_M02,
            max_relative = 1e-15
        );
        assert_eq!(FRAC_1_SQRT_3, 1.0 / 3f64.sqrt());
        assert_relative_eq!(
            MIN_TURBULENT_REYNOLDS.powf(0.2),
            MIN_TURBULENT_REYNOLDS_P02,
            max_relative = 1e-15
        );
    }

    /// Ref.: 4.2.1.3, d/dν of 1 − 0.23 ν² + 0.0159 ν⁴ vanishes at ν² = 0.23/(2·0.0159).
    #[test]
    fn theory_limit_is_the_stationary_point_of_the_spin_polynomial() {
        let n = THEORY_SPIN_PARAMETER_LIMIT;
        assert_relative_eq!(n * n, 0.23 / (2.0 * 0.0159), max_relative = 1e-8);
        let slope = -0.46 * n + 4.0 * 0.0159 * n * n * n;
        assert!(slope.abs() < 1e-7, "{slope}");
    }

    #[test]
    fn saturation_is_exact_then_bounded_and_smooth() {
        assert_eq!(saturated_alpha(0.1), 0.1);
        assert!(saturated_alpha(1.0) < ALPHA_SAT_START + ALPHA_SAT_WIDTH);
        assert!(1.0 - CYLINDER_ALPHA_COEFFICIENT * saturated_alpha(PI / 2.0) > 0.3);
        let e = 1e-6;
        let d1 = (saturated_alpha(ALPHA_SAT_START + e) - saturated_alpha(ALPHA_SAT_START - e))
            / (2.0 * e);
        assert_relative_eq!(d1, 1.0, epsilon = 1e-6);
    }
}
