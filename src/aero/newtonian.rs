//! Newtonian surface-pressure models and their integration into aerodynamic coefficients.
//!
//! Two pressure models are available ([`PressureModel`]):
//!
//! * **Modified Newtonian** — `C_p = C_pmax sin²δ` on windward elements, 0 in the shadow
//!   (`sin δ ≤ 0`).
//! * **Embedded Newtonian** (Ericsson; thesis Eqs. 4.1.1.1–4.1.1.15 with the readings of
//!   `docs/thesis-readings.md`) — the nose's blast wave and entropy layer modify the Newtonian pressure
//!   on the cone and cylinder. This is the default.
//!
//! Both are integrated over the actual body ([`BodyShape`] segments plus the base disk) with the
//! surface element `dS = r dφ ds`, `ds` the meridian arc length, including the spherical cap,
//! frusta of either slope (boattail, flare) and the base disk of the actual base radius.
//!
//! # Frame, signs and normalisation
//! The loads are computed in the plane of the total angle of attack `α_t ∈ [0, π]`, in a
//! roll-aligned body frame: x along the symmetry axis towards the nose, the air-relative velocity
//! of the vehicle along `v̂ = (cos α_t, 0, sin α_t)`, so the windward meridian is +z. The meridian
//! angle φ is measured so that `sin φ = +1` on the windward meridian (thesis 4.1.1.2, docs/thesis-readings.md). A
//! surface point at station `s` (m behind the nose tip) and radius `r` has outward normal
//! `n = n_x x̂ + n_r (cos φ ŷ + sin φ ẑ)`, with `n_x = sin θ_E`, `n_r = cos θ_E`, θ_E the local
//! body angle (90° at the nose tip, θ_c on the cone, 0 on the cylinder, −θ_bt on a boattail,
//! +θ_fl on a flare; the base disk has `n_x = −1`, `n_r = 0`).
//!
//! Reference area `S = π d²/4`, reference length `d` (base diameter). Rates are normalised
//! with d/V: `q̂ = q d/V`, `α̇ d/V`. Thesis App. B uses `q d/U∞`, which is the same quantity
//! (U∞ = V), so the thesis's damping `C_mθ̇` (Fig. 12) compares directly with
//! [`Coefficients::cm_damping`]; linear-theory forms written with `q d/(2V)` (thesis Eq. 6.2.1)
//! need a factor 2: `C_m per (q d/2V) = 2 × C_m per (q d/V)`.
//!
//! * `C_A = (1/S) ∮ C_p n_x dS` (positive = drag-like; force `−q̄ S C_A x̂`),
//! * `C_N = (1/S) ∮ C_p n_r sin φ dS` (force `+q̄ S C_N n̂`, `n̂ = −ẑ` points away from the
//!   windward side),
//! * `C_m = −(1/(S d)) ∮ C_p sin φ [(s − s_cg) n_r + r n_x] dS` about the centre of gravity
//!   `s_cg`, positive nose-up (increasing α_t; moment vector along `v̂ × x̂`). This is thesis
//!   4.1.2.1 with the lever arm `(x − x_cg) cos θ_E + r sin θ_E` (the reading of docs/thesis-readings.md, 4.1.1.2, of the
//!   `r tan θ_E` term, written without the `tan θ_E` singularity on the cap).
//! * `x_cp = s_cg − C_m d / C_N`, m behind the nose tip.
//!
//! # Local impact angle (Eq. 4.1.1.2, docs/thesis-readings.md)
//! A pitch rate q about the cg (nose-up positive) moves the surface point with velocity
//! `q [(s − s_cg) ẑ + r sin φ x̂]` relative to the cg, so
//! ```text
//! sin δ = v/u = n_x cos α + n_r sin α sin φ + q̂ sin φ [(s − s_cg) n_r + r n_x] / d
//! ```
//! which is 4.1.1.2 with the lever-arm term read as `q̂ [(x − x_cg) cos θ_E + r sin θ_E] sin φ/d`.
//!
//! # Frusta of either slope: boattail and flare
//! Every cone or cylinder element uses its own body angle `θ_E = atan(dr/ds)`, so the same
//! integrals (static loads, the α- and q̂-derivatives, the α̇ time lag of App. B, the stand-off
//! shift and the embedded-flow functions, which depend on the station only through `s`, `r` and
//! `θ_E`) hold on a **boattail** (θ_E = −θ_bt < 0: `n_x < 0`, the element faces aft) and on a
//! **flare** (θ_E = θ_fl > 0 behind the cylinder, compressive like the nose cone). With q̂ = 0,
//! `sin δ = sin θ_E cos α_t + cos θ_E sin α_t sin φ`, whose largest value over φ is
//! `sin(α_t + θ_E)` and smallest `sin(θ_E − α_t)`. Hence, for 0 ≤ α_t ≤ π:
//! * a boattail is **entirely shadowed iff α_t ≤ θ_bt**; for α_t > θ_bt its windward part is
//!   `sin φ > tan θ_bt / tan α_t`, the whole circumference once α_t ≥ π − θ_bt;
//! * a flare is entirely windward iff α_t ≤ θ_fl; beyond, its shadowed part is
//!   `sin φ < −tan θ_fl / tan α_t`, the whole circumference once α_t ≥ π − θ_fl;
//! * with a pitch rate the boundary moves station by station: an element at lever arm ℓ(s) is in
//!   shadow at every φ iff `|cos θ_E sin α_t + q̂ ℓ(s)/d| ≤ −sin θ_E cos α_t`.
//!
//! Shadowed boattail elements get the pressure the model gives every shadowed element: 0 in
//! modified Newtonian, the blast-wave term `C_p0` in the embedded model (as on the leeward cone
//! and cylinder). No Prandtl–Meyer expansion is modelled: the expanded pressure lies between
//! p∞ and vacuum, `−2/(γ M∞²) ≤ C_p ≤ 0`, so the reading changes C_A by at most
//! `2/(γ M∞²)` times the boattail's projected (annular) area over S (1.6·10⁻³ × that ratio at
//! M 30). Newtonian theory has no shielding of one segment by another (a flare is not shadowed
//! by the body ahead of it) and no separation ahead of a flare. Ericsson's embedded Newtonian was
//! applied to flared bodies (thesis ref. 19), but not to negative body angles (thesis 7.2.5);
//! `status.aft_body_extrapolated` reports a run that uses it on a boattail. Closed forms of the
//! Newtonian integrals over a frustum at incidence: docs/references.md §4a.
//!
//! # Modified Newtonian
//! `C_p = C_pmax max(sin δ, 0)²`. `C_pmax` is by default the exact Rayleigh pitot value
//! `C_pmax = (p₀₂/p∞ − 1) / (γM²/2)` with
//! `p₀₂/p∞ = [(γ+1)²M²/(4γM² − 2(γ−1))]^{γ/(γ−1)} (1 − γ + 2γM²)/(γ+1)` for `M ≥ 1`
//! (isentropic `p₀/p∞` below M = 1): 1.8317 at M 10, 1.8385 at M 30, 1.8394 for M → ∞
//! (docs/references.md §4). See [`CpMax`].
//!
//! # Embedded Newtonian (thesis 4.1.1.1–4.1.1.15)
//! On cone and cylinder elements (`x = s`, lengths in units of the nose diameter `d_n = 2 r_n`):
//! ```text
//! C_pe = C_p0 + C_γ C_pmax max(sin δ, 0)² f*                                     (4.1.1.1)
//! C_p0 = 0.081 C_Dn^{1/2} / ((x − x_sh)/d_n) − 0.64/M∞²,   x_sh = −Δ             (4.1.1.3)
//! C_pmax = (γ+3)/(γ+1) [1 − 1.5/((γ+3) M∞²)]                                     (4.1.1.4)
//! C_γ = 1.01 + 1.31 [ln(10 M sin δ)]^{−7/3}  (M sin δ ≥ 0.4),  1.625 otherwise   (4.1.1.5)
//! M = M∞ g*^n / f*^{(γ−1)/2},  n = γ (docs/thesis-readings.md) or γ + 2 (printed)                 (4.1.1.6)
//! √χ* = max(R/d_n − ½, 0) / (R_sh/d_n)                                           (4.1.1.7)
//! f* = min(1, f0 + 2.75 χ*)                                                      (4.1.1.8)
//! g* = min(1, 1 − 0.362 √(1 − f0) + 0.6 √χ*)                                     (4.1.1.9)
//! f0 = 0.17 + (9.65/(M∞ + 8.7))³                                                 (4.1.1.10)
//! R_sh/d_n = K* C_Dn^{1/4} ((x − x_sh)/d_n)^{1/2}                                (4.1.1.11)
//! (R/d_n)² = (Δz/d_n)² + 2 (Δz/d_n)(r/d_n) cos α sin φ
//!            + (r/d_n)² (cos²α sin²φ + cos²φ)                                    (4.1.1.12)
//! Δz/d_n = (x/d_n) sin α                                                         (4.1.1.13)
//! K* = 1 + 1.57/(M∞² √C_Dn) X − 5.80/(M∞⁴ C_Dn) X²,  X = (x − x_sh)/d_n          (4.1.1.14)
//! C_Dn = C_pmax / 2  (hemisphere tip drag on π d_n²/4; docs/thesis-readings.md, 4.1.1.15)
//! ```
//! Readings and choices (each a named option in [`NewtonianOptions`] where the thesis is
//! ambiguous):
//! * **Cap**: the spherical cap carries modified Newtonian pressure `C_pmax sin²δ`
//!   (docs/thesis-readings.md,
//!   4.1.1.16–18). Hence `C_γ` is never applied at the stagnation point: it is applied only
//!   downstream of the cap, on the cone and cylinder (docs/thesis-readings.md, 7.1.1); the
//!   stagnation `C_p` equals `C_pmax` ≈ 1.83. `C_p` jumps at the cap–cone tangency from the
//!   Newtonian value to the embedded value (the thesis's "pressure recovers as the flow is
//!   compressed by the conical forebody", Fig. 8); the quadrature treats each segment separately,
//!   so this is exact in the integration.
//! * **4.1.1.2** lever arm as above (docs/thesis-readings.md).
//! * **4.1.1.3/11/14** `x_sh = −Δ` with the stand-off distance Δ of Billig's sphere correlation
//!   `Δ/r_n = 0.143 exp(3.24/M∞²)` ([`StandOff`]).
//! * **4.1.1.4** `C_pmax` of the embedded model is the printed approximation by default
//!   (1.8326 at M 30); [`CpMax`] selects the Rayleigh value or a fixed number. The cap uses the
//!   same `C_pmax` as the rest of the body.
//! * **4.1.1.5** θ is the local impact angle δ (docs/thesis-readings.md). To keep `C_p` continuous the switch
//!   to the constant 1.625 is made where the formula reaches 1.625, `M sin δ = 0.39858`, instead
//!   of at 0.4 (a change < 0.004 in `C_γ` for `0.39858 < M sin δ < 0.4`). That kink is located
//!   at every station and made a quadrature breakpoint.
//! * **4.1.1.6** exponent of g* ([`PostShockMachExponent`]); default γ (docs/thesis-readings.md).
//! * **4.1.1.7** the numerator `R/d_n − ½` is clipped at zero (docs/thesis-readings.md).
//! * **4.1.1.8–9** "limited to unity for χ* ≥ 0.302" is implemented as `min(1, ·)` on f* and g*
//!   separately; this coincides with the printed limit for M∞ → ∞ (f0 = 0.17) and stays
//!   continuous at finite Mach number.
//! * **4.1.1.14** the quadratic fit of K* turns over and would become negative far downstream at
//!   low Mach number; K* is held at its maximum value beyond the turning point
//!   `X_max = 1.57 M∞² √C_Dn / 11.6` (C¹; never active for the thesis vehicle at M∞ ≥ 30).
//! * **4.1.1.15** `C_Dn` is the hemisphere tip drag (docs/thesis-readings.md); the printed form with the nose-cone
//!   half-angle, `C_γ C_pmax sin²θ_c`, is [`TipDragReading::PrintedConeHalfAngle`].
//! * The correlations are for `3 ≤ M∞`; below `M∞ = 2` they are evaluated at `M∞ = 2`
//!   ([`EMBEDDED_MACH_FLOOR`]); `C_pmax` always uses the actual Mach number.
//! * A sharp nose (`r_n = 0`) has no entropy layer: `f* = g* = 1`, `C_p0 = −0.64/M∞²`.
//!
//! # Base disk
//! The base disk (`s = L`, `n = −x̂`) carries `C_p = C_pb + (C_pmax − C_pb) max(sin δ, 0)²`: the
//! base pressure [`BasePressure`] (default `−1/M∞²`) while it is in the wake, Newtonian impact
//! pressure when it faces the flow (α_t > 90°), continuous at α_t = 90°.
//!
//! # Small-slope correction (option, [`SmallSlopeCorrection`])
//! Newtonian theory gives `C_p ∝ sin²δ`, nothing at first order in δ, so where the local
//! inclination is small against 1/M∞ (the cylinder at small α_t, `δ = α_t sin φ`) it misses the
//! pressure that first-order (piston) theory gives, `C_p = 2δ/M∞`. With
//! [`SmallSlopeCorrection::TangentWedge`] every cone and cylinder element gets, on top of the
//! embedded or modified Newtonian pressure, the part of the hypersonic-similarity tangent-wedge /
//! Prandtl–Meyer pressure (Anderson, *Hypersonic and High-Temperature Gas Dynamics*, 2nd ed.
//! 2006, ch. 3–4) beyond its strong-shock (Newtonian-like, `(γ+1)δ²`) limit:
//! ```text
//! K = M∞ sin δ,  a = (γ+1)/2
//! ΔC_p = C_p,TW − (γ+1)δ² = δ² [√(a² + 4/K²) − a] = 4 sin δ / (M∞ [√(a²K² + 4) + aK])   δ ≥ 0
//! ΔC_p = C_p,PM = (2/(γM∞²)) [(1 + (γ−1)K/2)^{2γ/(γ−1)} − 1]  (≥ −2/(γM∞²), vacuum)    δ < 0
//! ```
//! Both branches tend to the piston-theory value `2δ/M∞` as `K → 0` (slope 2/M∞ on both sides of the
//! shadow boundary: C¹ there), and the compression branch falls to `4/((γ+1)M∞²)` for `K → ∞`
//! (a 1/M∞² remainder, 0.1 % of the stagnation value at M 30). The correction uses the free-stream
//! Mach number (M∞ floored at 1) and `sin δ` for δ, including the pitch-rate term of 4.1.1.2, so
//! the damping derivatives see it too; it is not applied on the cap (stagnation region) nor on the
//! base disk. At M 30 it adds about 0.6 per rad to the C_Nα of the thesis vehicle, almost all of it
//! on the cylinder, and moves the centre of pressure aft (docs/model.html, "Small-slope
//! correction").
//!
//! # Any attitude: blend to modified Newtonian
//! The embedded-flow correction describes a nose wake that streams along a body at small
//! incidence; at large incidence the entropy layer is swept off the leeward side and the
//! windward side sees the free stream. With `t = (α_t − α₁)/(α₂ − α₁)` clamped to [0, 1] and the
//! C¹ smoothstep `w = t²(3 − 2t)`,
//! ```text
//! C_p = (1 − w) C_pe + w C_p,modified-Newtonian
//! ```
//! with `α₁ = θ_c + blend_start_offset_rad` (default θ_c, i.e. 10° for the thesis vehicle) and
//! `α₂ = α₁ + blend_width_rad` (default 20°, so pure modified Newtonian from 30°). Both models
//! are continuous and piecewise smooth in α_t, so the loads are continuous (and C¹ wherever the
//! integrands are) over 0 ≤ α_t ≤ π, including shadowed leeward elements and the base disk
//! facing the flow.
//!
//! # Derivatives (4.1.1.18, 4.1.2.2–3, App. B)
//! All derivatives are computed in the same surface integration by forward-mode automatic
//! differentiation of the element pressure (exact derivatives of the integrand; the integral
//! of the derivative equals the derivative of the integral because the integrand is continuous
//! across the quadrature breakpoints that move with α):
//! * `C_Nα`, `C_mα` — total derivative in α_t: attitude change `(C_pα)₁` and nose translation
//!   `(Δⁱ C_pα)₁` (through Δz and R, 4.1.1.12–13). The blast-wave and nose-shape terms
//!   `(C_pα)₂`, `(Δⁱ C_pα)₂` vanish for a spherical nose tip (`∂C_Dn/∂α = 0`, B.3).
//! * `C_mq`, `C_Nq` — derivative in q̂ of the lever-arm term of 4.1.1.2 (B.2a; B.2b vanishes for
//!   a spherical tip). B.4 is garbled and not used (docs/thesis-readings.md).
//! * `C_mα̇`, `C_Nα̇` — convective time lag of the nose wake (B.2c; B.2d vanishes for a spherical
//!   tip): `ΔC_p = −(x_cg/d) G ∂C_p/∂α|_wake` per `α̇ d/V`, where `∂/∂α|_wake` differentiates
//!   only through the wake geometry (Δz and R) and `G = 1/g*` (docs/thesis-readings.md: the wake reaches station x
//!   after a lag x/(g* U∞), so the nose displacement `x_cg q` during the lag gives
//!   `Δz/d_n = (x/d_n)(α − (x_cg/d)(q d/U)/g*)`) or `G = g*` as printed
//!   ([`AlphaDotReading`]).
//!
//! At zero rates the surface pressure does not depend on the cg. The integration therefore
//! takes every moment about the nose tip and keeps the few extra integrals that carry the cg
//! ([`MomentIntegrals`]: the q̂ term differentiates `C_p` in `sin δ`, whose q̂ factor is the
//! lever arm); [`coefficients`] moves them to the cg, and a table of them serves every cg.
//!
//! # Quadrature
//! * Meridian: the cap is integrated in its polar angle η (`s = r_n(1 − cos η)`,
//!   `r = r_n sin η`, `ds = r_n dη`), which is regular at the tip; cones and cylinders in panels
//!   graded geometrically in `s + Δ` (the blast wave decays like `1/(s + Δ)`); the base disk in r.
//!   Gauss–Legendre on each panel ([`Grid`]).
//! * Circumference: the integrand depends on φ only through `sin φ` and `cos²φ`, so
//!   `∫_{−π}^{π} = 2 ∫_{−π/2}^{π/2}`. At each station that interval is split at the shadow
//!   boundary `sin δ = 0` and, for the embedded model, at the rings where the clips of 4.1.1.7–9
//!   become active (`R = d_n/2`, `f* = 1`, `g* = 1`), all found in closed form (linear or
//!   quadratic in `sin φ`). Each piece gets Gauss–Legendre nodes in proportion to its length
//!   (at least [`Grid::phi_min_nodes`]).

use super::super::vehicle::{BodyShape, Segment};
use crate::math::quadrature::rule as gl;
use crate::math::roots::{illinois, real_quadratic_roots, Tolerance};
use crate::math::Dual;
use std::f64::consts::PI;
use std::sync::OnceLock;

/// Below this free-stream Mach number the embedded-flow correlations (4.1.1.3, 4.1.1.10,
/// 4.1.1.14) are evaluated at this value (they were fitted for `M∞ ≥ 3`).
pub const EMBEDDED_MACH_FLOOR: f64 = 2.0;

/// Free-stream condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlowCondition {
    /// Free-stream Mach number M∞.
    pub mach: f64,
    /// Ratio of specific heats γ (1.4 for air).
    pub gamma: f64,
}

impl FlowCondition {
    /// Air (γ = 1.4) at Mach `mach`.
    pub fn air(mach: f64) -> Self {
        Self { mach, gamma: 1.4 }
    }
}

/// Surface-pressure model (`aero.model` sub-choice).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PressureModel {
    /// `C_p = C_pmax sin²δ` windward, 0 in shadow.
    ModifiedNewtonian,
    /// Ericsson's embedded Newtonian (thesis 4.1.1.1–15, readings of docs/thesis-readings.md), blended to modified
    /// Newtonian at large α_t.
    #[default]
    EmbeddedNewtonian,
}

/// Choice of the stagnation pressure coefficient `C_pmax`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum CpMax {
    /// Thesis 4.1.1.4 for the embedded model, exact Rayleigh pitot for modified Newtonian.
    #[default]
    ModelDefault,
    /// Exact Rayleigh pitot formula (normal shock + isentropic compression).
    Rayleigh,
    /// Thesis Eq. 4.1.1.4, `(γ+3)/(γ+1) [1 − 1.5/((γ+3) M²)]`.
    Thesis4114,
    /// A fixed value (e.g. 1.83937, the M → ∞ Rayleigh value for γ = 1.4, for the closed forms of
    /// docs/references.md §4).
    Fixed(f64),
}

/// Base-disk pressure coefficient while the base is in the wake.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum BasePressure {
    /// `C_pb = −1/M∞²` (M∞ floored at 1), the usual hypersonic base-pressure estimate
    /// (vacuum would be `−2/(γ M∞²)`).
    #[default]
    MinusInverseMachSquared,
    /// `C_pb = 0` (the closed forms of docs/references.md §4 and the thesis's integrals,
    /// which omit the base).
    Zero,
    /// A fixed value.
    Fixed(f64),
}

/// Shock stand-off distance Δ used for the shock origin `x_sh = −Δ` (docs/thesis-readings.md, 4.1.1.3/11/14).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum StandOff {
    /// Billig's sphere correlation `Δ/r_n = 0.143 exp(3.24/M∞²)`.
    #[default]
    Billig,
    /// A fixed ratio Δ/r_n.
    RatioToNoseRadius(f64),
}

/// Reading of the nose drag coefficient `C_Dn` (4.1.1.15).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TipDragReading {
    /// Modified-Newtonian drag of the hemispherical tip on its own frontal area, `C_pmax/2`
    /// (docs/thesis-readings.md, 4.1.1.15).
    #[default]
    HemisphereTip,
    /// As printed: `C_γ C_pmax sin²θ_N` with θ_N the nose-cone half-angle (C_γ at `M∞ sin θ_c`).
    PrintedConeHalfAngle,
}

/// Exponent n of g* in the post-shock Mach number `M = M∞ g*^n / f*^{(γ−1)/2}` (4.1.1.6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PostShockMachExponent {
    /// n = γ (docs/thesis-readings.md: isentropic argument).
    #[default]
    Gamma,
    /// n = γ + 2 (as printed).
    GammaPlusTwo,
}

crate::choice_enum! {
    /// Reading of the convective-time-lag term (App. B, B.2c/d; `aero.alphadot_reading`).
    pub enum AlphaDotReading: "AlphaDotReading", "Reading of the alpha-dot (convective time-lag) terms of App. B.2c/d" {
        /// `(Δⁱ C_pα̇)₁ = −(x_cg/d) (1/g*) (Δⁱ C_pα)₁`: the lag x/(g* U∞) carries 1/g*
        /// (docs/thesis-readings.md, App. B).
        #[default]
        ConvectiveLag = 1 => ("convective_lag", "convective time lag carries 1/g* (reading of App. B.2c/d)"),
        /// As printed in B.2c: `−(x_cg/d) g* (Δⁱ C_pα)₁` (reproduces the thesis).
        PrintedTimesGStar = 2 => ("as_printed", "as printed in App. B.2c/d (times g*)"),
    }
}

crate::choice_enum! {
    /// Pressure where the local inclination is small against 1/M∞ (`aero.small_slope_correction`;
    /// see the module docs, "Small-slope correction").
    pub enum SmallSlopeCorrection: "SmallSlopeCorrection", "Correction of the Newtonian pressure on cones and cylinders where the local inclination is small against 1/Mach" {
        /// None: Newtonian pressure only (the thesis's reading; default).
        #[default]
        None = 1 => ("none", "Newtonian pressure only (thesis)"),
        /// Tangent-wedge compression and Prandtl-Meyer expansion in hypersonic-similarity form
        /// (first-order piston theory 2δ/M∞ for M∞δ → 0) added to the Newtonian pressure.
        TangentWedge = 2 => ("tangent_wedge", "tangent-wedge / Prandtl-Meyer hypersonic-similarity pressure beyond its Newtonian limit (piston theory 2 delta/M for small M delta)"),
    }
}

/// ΔC_p of the small-slope correction at local impact sine `s = sin δ` (δ < 0 in the shadow) and
/// free-stream Mach `mach` (floored at 1), and its slope dΔC_p/ds (see the module docs):
/// compression `4s / (M [√(a²K² + 4) + aK])`, `a = (γ+1)/2`, `K = M s`; expansion
/// `(2/(γM²)) [(1 + (γ−1)K/2)^{2γ/(γ−1)} − 1]`, clipped at vacuum.
pub fn small_slope_delta_cp(s: f64, mach: f64, gamma: f64) -> (f64, f64) {
    let m = mach.max(1.0);
    let k = m * s;
    if s >= 0.0 {
        let a = 0.5 * (gamma + 1.0);
        let root = (a * a * k * k + 4.0).sqrt();
        let den = m * (root + a * k);
        let value = 4.0 * s / den;
        // d/ds of 4s/den, den' = m (a² K m / root + a m).
        let dden = m * (a * a * k * m / root + a * m);
        (value, 4.0 / den - 4.0 * s * dden / (den * den))
    } else {
        let b = 0.5 * (gamma - 1.0);
        let n = 2.0 * gamma / (gamma - 1.0);
        let base = 1.0 + b * k;
        let c = 2.0 / (gamma * m * m);
        if base <= 0.0 {
            (-c, 0.0)
        } else {
            (c * (base.powf(n) - 1.0), c * n * base.powf(n - 1.0) * b * m)
        }
    }
}

/// Quadrature grid (see the module docs). [`Grid::doubled`] doubles every count.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Grid {
    /// Gauss–Legendre nodes in the cap's polar angle.
    pub cap_nodes: usize,
    /// Panels on each cone segment.
    pub cone_panels: usize,
    /// Panels on each cylinder segment.
    pub cylinder_panels: usize,
    /// Gauss–Legendre nodes per cone/cylinder panel.
    pub panel_nodes: usize,
    /// Gauss–Legendre nodes in r on the base disk.
    pub base_nodes: usize,
    /// Nodes on the half circumference φ ∈ [−π/2, π/2], shared among its pieces in proportion
    /// to their length.
    pub phi_nodes: usize,
    /// Minimum number of nodes on each circumferential piece.
    pub phi_min_nodes: usize,
}

impl Default for Grid {
    fn default() -> Self {
        Self {
            cap_nodes: 10,
            cone_panels: 5,
            cylinder_panels: 4,
            panel_nodes: 6,
            base_nodes: 6,
            phi_nodes: 20,
            phi_min_nodes: 4,
        }
    }
}

impl Grid {
    /// The same grid with every node and panel count doubled ("halving the grid").
    pub fn doubled(&self) -> Self {
        Self {
            cap_nodes: 2 * self.cap_nodes,
            cone_panels: 2 * self.cone_panels,
            cylinder_panels: 2 * self.cylinder_panels,
            panel_nodes: self.panel_nodes,
            base_nodes: 2 * self.base_nodes,
            phi_nodes: 2 * self.phi_nodes,
            phi_min_nodes: 2 * self.phi_min_nodes,
        }
    }
}

/// Every modelling choice of the pressure model, with the documented defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonianOptions {
    /// Pressure model; default embedded Newtonian.
    pub model: PressureModel,
    /// `C_pmax` (4.1.1.4 or Rayleigh); default: per model.
    pub cpmax: CpMax,
    /// Base pressure in the wake; default `−1/M∞²`.
    pub base_pressure: BasePressure,
    /// Shock stand-off for `x_sh = −Δ` (4.1.1.3, 11, 14); default Billig.
    pub standoff: StandOff,
    /// `C_Dn` reading (4.1.1.15); default hemisphere tip drag.
    pub tip_drag: TipDragReading,
    /// Exponent of g* in 4.1.1.6; default γ.
    pub post_shock_mach_exponent: PostShockMachExponent,
    /// Time-lag reading of B.2c; default 1/g*.
    pub alpha_dot: AlphaDotReading,
    /// Small-slope correction on cones and cylinders; default none (the thesis's reading).
    pub small_slope: SmallSlopeCorrection,
    /// Blend start above the cone half-angle, rad (α₁ = θ_c + this); default 0.
    pub blend_start_offset_rad: f64,
    /// Blend width, rad (α₂ = α₁ + this); default 20°.
    pub blend_width_rad: f64,
    /// Quadrature grid.
    pub grid: Grid,
}

impl Default for NewtonianOptions {
    fn default() -> Self {
        Self {
            model: PressureModel::EmbeddedNewtonian,
            cpmax: CpMax::ModelDefault,
            base_pressure: BasePressure::MinusInverseMachSquared,
            standoff: StandOff::Billig,
            tip_drag: TipDragReading::HemisphereTip,
            post_shock_mach_exponent: PostShockMachExponent::Gamma,
            alpha_dot: AlphaDotReading::ConvectiveLag,
            small_slope: SmallSlopeCorrection::None,
            blend_start_offset_rad: 0.0,
            blend_width_rad: 20f64.to_radians(),
            grid: Grid::default(),
        }
    }
}

impl NewtonianOptions {
    /// Plain modified Newtonian with the default Rayleigh `C_pmax`.
    pub fn modified_newtonian() -> Self {
        Self {
            model: PressureModel::ModifiedNewtonian,
            ..Self::default()
        }
    }
}

/// Static loads from one surface integration.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StaticLoads {
    /// Axial-force coefficient C_A (positive drag-like).
    pub ca: f64,
    /// Normal-force coefficient C_N (positive away from the windward side).
    pub cn: f64,
    /// Pitching-moment coefficient about the cg, positive nose-up.
    pub cm: f64,
}

/// Coefficients at one attitude (module-level conventions; rates per d/V).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Coefficients {
    /// C_A.
    pub ca: f64,
    /// C_N.
    pub cn: f64,
    /// C_m about the cg.
    pub cm: f64,
    /// ∂C_N/∂α_t, per rad.
    pub cn_alpha: f64,
    /// ∂C_m/∂α_t, per rad (> 0 statically unstable).
    pub cm_alpha: f64,
    /// ∂C_N/∂q̂, q̂ = q d/V.
    pub cn_q: f64,
    /// ∂C_m/∂q̂, q̂ = q d/V (damping < 0).
    pub cm_q: f64,
    /// C_N per α̇ d/V (time-lag term).
    pub cn_alphadot: f64,
    /// C_m per α̇ d/V (time-lag term).
    pub cm_alphadot: f64,
    /// Centre of pressure, m behind the nose tip: `s_cg − C_m d/C_N` (at C_N = 0 the limit
    /// `s_cg − C_mα d/C_Nα`).
    pub x_cp_m: f64,
}

impl Coefficients {
    /// Pitch-damping sum `C_mq + C_mα̇` per d/V (the thesis's `C_mθ̇`, per q d/U∞).
    pub fn cm_damping(&self) -> f64 {
        self.cm_q + self.cm_alphadot
    }
}

/// Value and three partials: d[A] total α, d[Q] the pitch rate q̂, d[W] α through the wake
/// geometry only.
type D = Dual<3>;
const A: usize = 0;
const Q: usize = 1;
const W: usize = 2;

// ---------------------------------------------------------------------------------------------
// Flow-dependent constants.

/// Exact Rayleigh pitot pressure coefficient `(p₀₂/p∞ − 1)/(γM²/2)`.
pub fn cpmax_rayleigh(mach: f64, gamma: f64) -> f64 {
    let g = gamma.max(1.0 + 1e-9);
    let m = mach.abs();
    if m < 1e-6 {
        return 1.0;
    }
    let m2 = m * m;
    // γ/(γ − 1) = 7/2 for air's γ = 1.4 without `pow` (math::powers; it runs per right-hand side).
    let isentropic = |x: f64| {
        if crate::math::powers::is_gamma_7_5(g) {
            crate::math::powers::pow_3_5(x)
        } else {
            x.powf(g / (g - 1.0))
        }
    };
    let p0_p = if m >= 1.0 {
        isentropic((g + 1.0).powi(2) * m2 / (4.0 * g * m2 - 2.0 * (g - 1.0)))
            * (1.0 - g + 2.0 * g * m2)
            / (g + 1.0)
    } else {
        isentropic(1.0 + 0.5 * (g - 1.0) * m2)
    };
    (p0_p - 1.0) / (0.5 * g * m2)
}

/// Thesis Eq. 4.1.1.4 (Mach number floored at 1).
pub fn cpmax_thesis(mach: f64, gamma: f64) -> f64 {
    let m = mach.abs().max(1.0);
    (gamma + 3.0) / (gamma + 1.0) * (1.0 - 1.5 / ((gamma + 3.0) * m * m))
}

/// C_γ of Eq. 4.1.1.5 with the continuous switch described in the module docs.
fn c_gamma(msin: D) -> D {
    if msin.v <= cgamma_switch() {
        return D::constant(1.625);
    }
    (msin * 10.0).ln().powf(-7.0 / 3.0) * 1.31 + 1.01
}

fn c_gamma_f64(msin: f64) -> f64 {
    c_gamma(D::constant(msin)).v
}

#[derive(Debug, Clone, Copy)]
struct Embedded {
    dn: f64,
    standoff_m: f64,
    c0: f64,
    m2term: f64,
    ka: f64,
    kb: f64,
    xmax: f64,
    cdn14: f64,
    f0: f64,
    g0: f64,
    g_exp: f64,
    f_exp: f64,
    mach: f64,
    sharp: bool,
    lag_reciprocal: bool,
}

#[derive(Debug, Clone, Copy)]
struct Ctx {
    cpmax: f64,
    cpb: f64,
    d: f64,
    s_cg: f64,
    length: f64,
    blend: D,
    /// Embedded constants, `None` for pure modified Newtonian (model or blend = 1).
    emb: Option<Embedded>,
    sa: D,
    ca: D,
    saw: D,
    caw: D,
    /// Pitch rate q̂ = q d/V of the element velocities (the q̂-derivative is taken through
    /// `sin δ`, see [`element_cp`]).
    qhat: f64,
    /// Free-stream Mach number and γ of the small-slope correction (None: off).
    small_slope: Option<(f64, f64)>,
}

fn finite_or(x: f64, fallback: f64) -> f64 {
    if x.is_finite() {
        x
    } else {
        fallback
    }
}

impl Ctx {
    fn new(
        body: &BodyShape,
        s_cg_m: f64,
        flow: &FlowCondition,
        alpha_t: f64,
        q_hat: f64,
        opts: &NewtonianOptions,
    ) -> Self {
        let gamma = if flow.gamma.is_finite() && flow.gamma > 1.0 + 1e-6 {
            flow.gamma
        } else {
            1.4
        };
        let mach = finite_or(flow.mach.abs(), 0.0);
        let alpha = finite_or(alpha_t, 0.0);
        let q_hat = finite_or(q_hat, 0.0);
        let embedded_model = opts.model == PressureModel::EmbeddedNewtonian;
        let cpmax = match opts.cpmax {
            CpMax::ModelDefault if embedded_model => cpmax_thesis(mach, gamma),
            CpMax::ModelDefault | CpMax::Rayleigh => cpmax_rayleigh(mach, gamma),
            CpMax::Thesis4114 => cpmax_thesis(mach, gamma),
            CpMax::Fixed(v) => finite_or(v, 0.0),
        };
        let cpb = match opts.base_pressure {
            BasePressure::MinusInverseMachSquared => -1.0 / mach.max(1.0).powi(2),
            BasePressure::Zero => 0.0,
            BasePressure::Fixed(v) => finite_or(v, 0.0),
        };
        // Blend weight (smoothstep in |α_t|).
        let a1 = body.cone_half_angle_rad.abs() + finite_or(opts.blend_start_offset_rad, 0.0);
        let width = finite_or(opts.blend_width_rad, 0.0).max(1e-6);
        let t = (alpha.abs() - a1) / width;
        let blend = if !embedded_model || t >= 1.0 {
            D::constant(1.0)
        } else if t <= 0.0 {
            D::constant(0.0)
        } else {
            let dt = alpha.signum() / width;
            D::new(
                t * t * (3.0 - 2.0 * t),
                [6.0 * t * (1.0 - t) * dt, 0.0, 0.0],
            )
        };
        let emb = if blend.v < 1.0 {
            let m = mach.max(EMBEDDED_MACH_FLOOR);
            let rn = body.nose_radius_m.max(0.0);
            let dn = 2.0 * rn;
            let sharp = !dn.is_finite() || dn <= 1e-9 * body.diameter_m.abs();
            let ratio = match opts.standoff {
                StandOff::Billig => 0.143 * (3.24 / (m * m)).exp(),
                StandOff::RatioToNoseRadius(r) => finite_or(r, 0.0).max(0.0),
            };
            let cdn = match opts.tip_drag {
                TipDragReading::HemisphereTip => 0.5 * cpmax,
                TipDragReading::PrintedConeHalfAngle => {
                    let st = body.cone_half_angle_rad.sin();
                    c_gamma_f64(m * st.abs()) * cpmax * st * st
                }
            }
            .max(1e-6);
            let m2 = m * m;
            let ka = 1.57 / (m2 * cdn.sqrt());
            let kb = 5.80 / (m2 * m2 * cdn);
            let f0 = 0.17 + (9.65 / (m + 8.7)).powi(3);
            Some(Embedded {
                dn,
                standoff_m: ratio * rn,
                c0: 0.081 * cdn.sqrt(),
                m2term: 0.64 / m2,
                ka,
                kb,
                xmax: ka / (2.0 * kb),
                cdn14: cdn.powf(0.25),
                f0,
                g0: 1.0 - 0.362 * (1.0 - f0).max(0.0).sqrt(),
                g_exp: match opts.post_shock_mach_exponent {
                    PostShockMachExponent::Gamma => gamma,
                    PostShockMachExponent::GammaPlusTwo => gamma + 2.0,
                },
                f_exp: 0.5 * (gamma - 1.0),
                mach: m,
                sharp,
                lag_reciprocal: opts.alpha_dot == AlphaDotReading::ConvectiveLag,
            })
        } else {
            None
        };
        let (s, c) = alpha.sin_cos();
        Self {
            cpmax,
            cpb,
            d: body.diameter_m,
            s_cg: finite_or(s_cg_m, 0.0),
            length: body.length_m,
            blend,
            emb,
            sa: D::new(s, [c, 0.0, 0.0]),
            ca: D::new(c, [-s, 0.0, 0.0]),
            saw: D::new(s, [c, 0.0, c]),
            caw: D::new(c, [-s, 0.0, -s]),
            qhat: q_hat,
            small_slope: match opts.small_slope {
                SmallSlopeCorrection::None => None,
                SmallSlopeCorrection::TangentWedge => Some((mach, gamma)),
            },
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// Spherical cap: modified Newtonian.
    Cap,
    /// Cone or cylinder: embedded (blended) or modified Newtonian.
    Lateral,
    /// Base disk.
    Base,
}

/// A ring of the surface at one meridian station.
#[derive(Debug, Clone, Copy)]
struct Station {
    s: f64,
    r: f64,
    nx: f64,
    nr: f64,
    kind: Kind,
}

impl Station {
    /// Lever arm `(s − s_cg) n_r + r n_x`; the moment weight is `sin φ × lever`.
    #[inline]
    fn lever(&self, ctx: &Ctx) -> f64 {
        self.lever_about(ctx.s_cg)
    }

    /// Lever arm about a point `s_ref` m behind the nose tip: `(s − s_ref) n_r + r n_x`.
    #[inline]
    fn lever_about(&self, s_ref: f64) -> f64 {
        (self.s - s_ref) * self.nr + self.r * self.nx
    }
}

/// Element pressure: returns C_p and g* (1 where the embedded model is not used). The
/// component `d[Q]` of C_p is `∂C_p/∂ sin δ` (the q̂ seed of `sin δ` is 1): q̂ enters the
/// pressure only through `sin δ`, linearly with the factor `sin φ × lever / d`, so the caller
/// gets `∂C_p/∂q̂` about any cg by multiplying with that factor ([`MomentIntegrals`]).
#[inline]
fn element_cp(ctx: &Ctx, st: &Station, u: f64, cos2: f64) -> (D, f64) {
    let lever = st.lever(ctx);
    let sin_delta = ctx.ca * st.nx
        + ctx.sa * (st.nr * u)
        + D::new(ctx.qhat * (u * lever / ctx.d), [0.0, 1.0, 0.0]);
    let imp = sin_delta.pos();
    let newt = imp.sq() * ctx.cpmax;
    match st.kind {
        Kind::Cap => (newt, 1.0),
        Kind::Base => (newt * (1.0 - ctx.cpb / ctx.cpmax.max(1e-12)) + ctx.cpb, 1.0),
        Kind::Lateral => {
            let corr = match ctx.small_slope {
                Some((m, g)) => {
                    let (v, k) = small_slope_delta_cp(sin_delta.v, m, g);
                    sin_delta.chain(v, k)
                }
                None => D::constant(0.0),
            };
            let Some(e) = ctx.emb.as_ref() else {
                return (newt + corr, 1.0);
            };
            let x = st.s + e.standoff_m;
            let (cp0, fstar, gstar) = if e.sharp {
                (D::constant(-e.m2term), D::constant(1.0), D::constant(1.0))
            } else {
                let xn = x / e.dn;
                let cp0 = e.c0 / xn - e.m2term;
                let xk = xn.min(e.xmax);
                let kstar = 1.0 + e.ka * xk - e.kb * xk * xk;
                let rsh = kstar * e.cdn14 * xn.sqrt();
                // 4.1.1.12–13 in units of d_n.
                let dz = ctx.saw * (st.s / e.dn);
                let rr = st.r / e.dn;
                let r2 = dz.sq()
                    + dz * ctx.caw * (2.0 * rr * u)
                    + (ctx.caw.sq() * (u * u) + cos2) * (rr * rr);
                let r2 = if r2.v > 1e-300 {
                    r2
                } else {
                    D::constant(1e-300)
                };
                let num = (r2.sqrt() - 0.5).pos();
                let sqrt_chi = num * (1.0 / rsh);
                let fstar = (sqrt_chi.sq() * 2.75 + e.f0).min_c(1.0);
                let gstar = (sqrt_chi * 0.6 + e.g0).min_c(1.0);
                (D::constant(cp0), fstar, gstar)
            };
            let cpe = if imp.v > 0.0 {
                let mloc = power_ratio(gstar, e.g_exp, fstar, e.f_exp) * e.mach;
                let cg = c_gamma(mloc * imp);
                cp0 + cg * newt * fstar
            } else {
                cp0
            };
            let cp = cpe * (D::constant(1.0) - ctx.blend) + newt * ctx.blend + corr;
            (cp, gstar.v)
        }
    }
}

/// Accumulated integrals (unnormalised; `w` is the surface weight, `u = sin φ`, `ℓ₀` the lever
/// arm about the nose tip `s n_r + r n_x`, `P = ∂C_p/∂ sin δ`, `G C_pW` the α̇ time-lag factor
/// of the element).
#[derive(Debug, Clone, Copy, Default)]
struct Acc {
    /// ∑ C_p w n_x.
    ca: f64,
    /// ∑ C_p w n_r u and its α-derivative.
    cn: f64,
    cn_a: f64,
    /// −∑ C_p w u ℓ₀ (the pitching moment about the nose tip) and its α-derivative.
    cm0: f64,
    cm0_a: f64,
    /// ∑ P w u² ℓ₀², ∑ P w u² ℓ₀ n_r and ∑ P w u² n_r²: `C_mq` is quadratic in s_cg, and
    /// `C_Nq` linear (from the last two).
    mq0: f64,
    mq1: f64,
    mq2: f64,
    /// ∑ G C_pW w n_r u and ∑ G C_pW w u ℓ₀ (the α̇ terms carry one more factor s_cg).
    na: f64,
    ma0: f64,
}

/// Roots of `a u² + b u + c = 0` in (−1, 1), pushed to `out`.
fn push_roots(a: f64, b: f64, c: f64, out: &mut Vec<f64>) {
    for u in real_quadratic_roots(a, b, c).into_iter().flatten() {
        if u.is_finite() && u > -1.0 && u < 1.0 {
            out.push(u);
        }
    }
}

/// Root of `f` in `[lo, hi]` given `f(lo) = flo`, `f(hi) = fhi` of opposite signs, to 1e-13
/// relative (Illinois).
fn refine_root(f: impl Fn(f64) -> f64, lo: f64, hi: f64, flo: f64, fhi: f64) -> f64 {
    let tol = Tolerance {
        x: 1e-13 * (1.0 + lo.abs().max(hi.abs())),
        f: 0.0,
        max_iterations: 60,
    };
    illinois(f, lo, hi, flo, fhi, tol)
}

/// `M sin δ` where 4.1.1.5 switches to the constant 1.625 (the formula equals 1.625 there).
fn cgamma_switch() -> f64 {
    static X0: OnceLock<f64> = OnceLock::new();
    *X0.get_or_init(|| ((0.615f64 / 1.31).powf(-3.0 / 7.0)).exp() / 10.0)
}

/// Local Mach number × sin δ (argument of C_γ) in plain f64, for locating the C_γ switch.
fn cgamma_argument(ctx: &Ctx, e: &Embedded, st: &Station, u: f64) -> f64 {
    let sin_delta = ctx.ca.v * st.nx + ctx.sa.v * st.nr * u + ctx.qhat * u * st.lever(ctx) / ctx.d;
    if e.sharp {
        return e.mach * sin_delta;
    }
    let xn = (st.s + e.standoff_m) / e.dn;
    let xk = xn.min(e.xmax);
    let rsh = (1.0 + e.ka * xk - e.kb * xk * xk) * e.cdn14 * xn.sqrt();
    let dz = ctx.saw.v * st.s / e.dn;
    let rr = st.r / e.dn;
    let cw = ctx.caw.v;
    let r2 = dz * dz + 2.0 * dz * rr * cw * u + (cw * cw * u * u + (1.0 - u * u)) * rr * rr;
    let sqrt_chi = (r2.max(0.0).sqrt() - 0.5).max(0.0) / rsh;
    let fstar = (e.f0 + 2.75 * sqrt_chi * sqrt_chi).min(1.0);
    let gstar = (e.g0 + 0.6 * sqrt_chi).min(1.0);
    e.mach * power_ratio_f64(gstar, e.g_exp, fstar, e.f_exp) * sin_delta
}

/// `g^a / f^b` for `g, f > 0` (the local Mach number factor of 4.1.1.5 with f*, g*) from two
/// `ln` and one `exp` instead of two `pow`; exactly 1 where both are clamped at 1.
#[inline]
fn power_ratio_f64(g: f64, a: f64, f: f64, b: f64) -> f64 {
    if g == 1.0 && f == 1.0 {
        1.0
    } else {
        (a * g.ln() - b * f.ln()).exp()
    }
}

/// [`power_ratio_f64`] with its derivatives: `y (a g'/g − b f'/f)`.
#[inline]
fn power_ratio(g: D, a: f64, f: D, b: f64) -> D {
    let y = power_ratio_f64(g.v, a, f.v, b);
    let (kg, kf) = (y * a / g.v, y * b / f.v);
    D::new(y, std::array::from_fn(|i| kg * g.d[i] - kf * f.d[i]))
}

/// Adds the points (in u = sin φ) where `M sin δ` crosses the C_γ switch, so that the kink of
/// 4.1.1.5 is a quadrature breakpoint. `brk` must be sorted; it stays sorted.
fn cgamma_breakpoints(ctx: &Ctx, st: &Station, brk: &mut Vec<f64>) {
    let Some(e) = ctx.emb.as_ref() else {
        return;
    };
    let x0 = cgamma_switch();
    // Bounds of the local Mach number: f0 ≤ f* ≤ 1, g0 ≤ g* ≤ 1.
    let m_hi = e.mach / e.f0.max(1e-6).powf(e.f_exp);
    let m_lo = e.mach * e.g0.max(1e-6).powf(e.g_exp);
    let n0 = brk.len();
    for k in 0..n0 - 1 {
        let (ua, ub) = (brk[k], brk[k + 1]);
        let lever = st.lever(ctx);
        let sd = |u: f64| ctx.ca.v * st.nx + ctx.sa.v * st.nr * u + ctx.qhat * u * lever / ctx.d;
        let (sa, sb) = (sd(ua), sd(ub));
        let (smin, smax) = (sa.min(sb), sa.max(sb));
        if smax * m_hi <= x0 || smin * m_lo >= x0 {
            continue;
        }
        const N: usize = 4;
        let h = |u: f64| cgamma_argument(ctx, e, st, u) - x0;
        let mut pa = ua;
        let mut ha = h(pa);
        for j in 1..=N {
            let pb = ua + (ub - ua) * j as f64 / N as f64;
            let hb = h(pb);
            if ha * hb < 0.0 {
                brk.push(refine_root(h, pa, pb, ha, hb));
            }
            pa = pb;
            ha = hb;
        }
    }
    if brk.len() > n0 {
        brk.sort_by(|x, y| x.total_cmp(y));
    }
}

/// Circumferential integral at one station, accumulated with meridian weight `wm`
/// (dS = r dφ × wm for lateral stations; base: r dr dφ, wm = dr).
fn integrate_ring(
    ctx: &Ctx,
    st: &Station,
    wm: f64,
    grid: &Grid,
    acc: &mut Acc,
    brk: &mut Vec<f64>,
) {
    brk.clear();
    brk.push(-1.0);
    brk.push(1.0);
    let lever = st.lever(ctx);
    let lever0 = st.lever_about(0.0);
    // Shadow boundary: sin δ = A + B u.
    let a = ctx.ca.v * st.nx;
    let b = ctx.sa.v * st.nr + ctx.qhat * lever / ctx.d;
    push_roots(0.0, b, a, brk);
    if st.kind == Kind::Lateral {
        if let Some(e) = ctx.emb.as_ref().filter(|e| !e.sharp) {
            // Rings R = R_c: r²sin²α u² − 2Δz r cos α u + (R_c² − Δz² − r²) = 0 (units of d_n).
            let xn = (st.s + e.standoff_m) / e.dn;
            let xk = xn.min(e.xmax);
            let rsh = (1.0 + e.ka * xk - e.kb * xk * xk) * e.cdn14 * xn.sqrt();
            let dz = ctx.saw.v * st.s / e.dn;
            let rr = st.r / e.dn;
            let sw2 = ctx.saw.v * ctx.saw.v;
            let chi_f = ((1.0 - e.f0) / 2.75).max(0.0).sqrt();
            let chi_g = ((1.0 - e.g0) / 0.6).max(0.0);
            for rc in [0.5, 0.5 + rsh * chi_f, 0.5 + rsh * chi_g] {
                push_roots(
                    rr * rr * sw2,
                    -2.0 * dz * rr * ctx.caw.v,
                    rc * rc - dz * dz - rr * rr,
                    brk,
                );
            }
        }
    }
    brk.sort_by(|x, y| x.total_cmp(y));
    if st.kind == Kind::Lateral {
        cgamma_breakpoints(ctx, st, brk);
    }
    let lateral_weight = if st.kind == Kind::Base { 1.0 } else { st.r };
    for k in 0..brk.len() - 1 {
        let (p0, p1) = (brk[k].asin(), brk[k + 1].asin());
        let len = p1 - p0;
        if len <= 1e-12 {
            continue;
        }
        let n = ((grid.phi_nodes as f64 * len / PI).ceil() as usize).max(grid.phi_min_nodes);
        let (xs, ws) = gl(n);
        let half = 0.5 * len;
        let mid = 0.5 * (p0 + p1);
        for (xi, wi) in xs.iter().zip(ws) {
            let phi = mid + half * xi;
            let (u, cphi) = phi.sin_cos();
            // Factor 2: the other half of the circumference.
            let w = 2.0 * wi * half * wm * lateral_weight;
            let (cp, gstar) = element_cp(ctx, st, u, cphi * cphi);
            let wx = w * st.nx;
            let wn = w * st.nr * u;
            let wu = w * u;
            let wm0 = -wu * lever0;
            acc.ca += cp.v * wx;
            acc.cn += cp.v * wn;
            acc.cn_a += cp.d[A] * wn;
            acc.cm0 += cp.v * wm0;
            acc.cm0_a += cp.d[A] * wm0;
            let p = cp.d[Q];
            if p != 0.0 {
                let pwu2 = p * wu * u;
                acc.mq0 += pwu2 * lever0 * lever0;
                acc.mq1 += pwu2 * lever0 * st.nr;
                acc.mq2 += pwu2 * st.nr * st.nr;
            }
            if cp.d[W] != 0.0 {
                if let Some(e) = ctx.emb.as_ref() {
                    let g = if e.lag_reciprocal {
                        1.0 / gstar.max(1e-6)
                    } else {
                        gstar
                    };
                    let gw = g * cp.d[W];
                    acc.na += gw * wn;
                    acc.ma0 += gw * wu * lever0;
                }
            }
        }
    }
}

/// Stations in (s0, s1) where a kink curve of the embedded integrand reaches the windward or
/// leeward meridian (`sin φ = ±1`): the clip rings of 4.1.1.7–9 (`R = d_n/2`, `f* = 1`,
/// `g* = 1`, with `R = |Δz ± r cos α|` there) and the C_γ switch of 4.1.1.5. The circumferential
/// integral behaves like a square root of the distance to such a station, so they become panel
/// edges with a square-root-removing node map. Found by sampling and bisection.
#[allow(clippy::too_many_arguments)]
fn embedded_kink_stations(
    ctx: &Ctx,
    s0: f64,
    s1: f64,
    r0: f64,
    slope: f64,
    nx: f64,
    nr: f64,
    off: f64,
    out: &mut Vec<(f64, bool)>,
) {
    let Some(e) = ctx.emb.as_ref() else {
        return;
    };
    let chi_f = ((1.0 - e.f0) / 2.75).max(0.0).sqrt();
    let chi_g = ((1.0 - e.g0) / 0.6).max(0.0);
    let (sw, cw) = (ctx.saw.v, ctx.caw.v);
    let x0 = cgamma_switch();
    for which in 0..4 {
        if e.sharp && which < 3 {
            continue;
        }
        for side in [-1.0, 1.0] {
            let g = |s: f64| {
                let r = r0 + slope * (s - s0);
                if which == 3 {
                    let st = Station {
                        s,
                        r,
                        nx,
                        nr,
                        kind: Kind::Lateral,
                    };
                    return cgamma_argument(ctx, e, &st, side) - x0;
                }
                let xn = (s + e.standoff_m) / e.dn;
                let xk = xn.min(e.xmax);
                let rsh = (1.0 + e.ka * xk - e.kb * xk * xk) * e.cdn14 * xn.sqrt();
                let rc = match which {
                    0 => 0.5,
                    1 => 0.5 + rsh * chi_f,
                    _ => 0.5 + rsh * chi_g,
                };
                ((s * sw + side * r * cw) / e.dn).abs() - rc
            };
            const N: usize = 24;
            let mut sa = s0;
            let mut ga = g(sa);
            for k in 1..=N {
                let sb = graded(s0, s1, off, N, k);
                let gb = g(sb);
                if ga * gb < 0.0 {
                    out.push((refine_root(g, sa, sb, ga, gb), true));
                }
                sa = sb;
                ga = gb;
            }
        }
    }
}

/// Panel boundaries on [s0, s1] graded geometrically in s + off.
fn graded(s0: f64, s1: f64, off: f64, panels: usize, k: usize) -> f64 {
    let t = k as f64 / panels as f64;
    (s0 + off) * ((s1 + off) / (s0 + off)).powf(t) - off
}

fn integrate(
    body: &BodyShape,
    s_cg_m: f64,
    flow: &FlowCondition,
    alpha_t: f64,
    q_hat: f64,
    opts: &NewtonianOptions,
) -> (MomentIntegrals, Ctx) {
    let ctx = Ctx::new(body, s_cg_m, flow, alpha_t, q_hat, opts);
    let grid = &opts.grid;
    let mut acc = Acc::default();
    let mut brk = Vec::with_capacity(16);
    let mut edges = Vec::with_capacity(32);
    let off = ctx
        .emb
        .map(|e| e.standoff_m)
        .unwrap_or(0.0)
        .max(1e-3 * body.length_m.abs())
        .max(1e-12);
    let mut base_radius = 0.0;
    for seg in &body.segments {
        match *seg {
            Segment::SphericalCap { radius_m, s1_m } => {
                if radius_m.is_nan() || s1_m.is_nan() || radius_m <= 0.0 || s1_m <= 0.0 {
                    continue;
                }
                let eta_t = (1.0 - s1_m / radius_m).clamp(-1.0, 1.0).acos();
                let (xs, ws) = gl(grid.cap_nodes);
                for (xi, wi) in xs.iter().zip(ws) {
                    let eta = 0.5 * eta_t * (xi + 1.0);
                    let (se, ce) = eta.sin_cos();
                    let st = Station {
                        s: radius_m * (1.0 - ce),
                        r: radius_m * se,
                        nx: ce,
                        nr: se,
                        kind: Kind::Cap,
                    };
                    integrate_ring(
                        &ctx,
                        &st,
                        0.5 * eta_t * wi * radius_m,
                        grid,
                        &mut acc,
                        &mut brk,
                    );
                }
                base_radius = radius_m * eta_t.sin();
            }
            Segment::Cone { s0_m, s1_m, .. } | Segment::Cylinder { s0_m, s1_m, .. } => {
                if s0_m.is_nan() || s1_m.is_nan() || s1_m <= s0_m {
                    continue;
                }
                let (r0, r1) = (seg.radius_at_m(s0_m), seg.radius_at_m(s1_m));
                let slope = (r1 - r0) / (s1_m - s0_m);
                let theta = slope.atan();
                let (nx, nr) = theta.sin_cos();
                let panels = if matches!(seg, Segment::Cone { .. }) {
                    grid.cone_panels
                } else {
                    grid.cylinder_panels
                }
                .max(1);
                let (xs, ws) = gl(grid.panel_nodes);
                edges.clear();
                edges.extend((0..=panels).map(|k| (graded(s0_m, s1_m, off, panels, k), false)));
                embedded_kink_stations(&ctx, s0_m, s1_m, r0, slope, nx, nr, off, &mut edges);
                edges.sort_by(|x, y| x.0.total_cmp(&y.0));
                let tol = 1e-10 * (s1_m - s0_m);
                edges.dedup_by(|x, y| {
                    let same = (x.0 - y.0).abs() <= tol;
                    if same {
                        y.1 |= x.1;
                    }
                    same
                });
                for k in 0..edges.len() - 1 {
                    let ((a, sing_a), (b, sing_b)) = (edges[k], edges[k + 1]);
                    let len = b - a;
                    for (xi, wi) in xs.iter().zip(ws) {
                        // t ∈ [0, 1]; near a square-root end point s − a ∝ t² (smoothstep map
                        // when both ends are singular).
                        let t = 0.5 * (xi + 1.0);
                        let (s, jac) = match (sing_a, sing_b) {
                            (false, false) => (a + len * t, len),
                            (true, false) => (a + len * t * t, 2.0 * len * t),
                            (false, true) => {
                                (b - len * (1.0 - t) * (1.0 - t), 2.0 * len * (1.0 - t))
                            }
                            (true, true) => {
                                (a + len * t * t * (3.0 - 2.0 * t), 6.0 * len * t * (1.0 - t))
                            }
                        };
                        let st = Station {
                            s,
                            r: r0 + slope * (s - s0_m),
                            nx,
                            nr,
                            kind: Kind::Lateral,
                        };
                        // Arc length ds / cos θ_E.
                        integrate_ring(&ctx, &st, 0.5 * wi * jac / nr, grid, &mut acc, &mut brk);
                    }
                }
                base_radius = r1;
            }
        }
    }
    // Base disk at s = L.
    if base_radius > 0.0 {
        let (xs, ws) = gl(grid.base_nodes);
        for (xi, wi) in xs.iter().zip(ws) {
            let r = 0.5 * base_radius * (xi + 1.0);
            let st = Station {
                s: ctx.length,
                r,
                nx: -1.0,
                nr: 0.0,
                kind: Kind::Base,
            };
            // dS = r dr dφ.
            integrate_ring(
                &ctx,
                &st,
                0.5 * base_radius * wi * r,
                grid,
                &mut acc,
                &mut brk,
            );
        }
    }
    let sref = 0.25 * PI * ctx.d * ctx.d;
    let inv_s = 1.0 / sref;
    let inv_sd = inv_s / ctx.d;
    let integrals = MomentIntegrals {
        ca: acc.ca * inv_s,
        cn: acc.cn * inv_s,
        cn_alpha: acc.cn_a * inv_s,
        cm_nose: acc.cm0 * inv_sd,
        cm_alpha_nose: acc.cm0_a * inv_sd,
        cn_q_nose: acc.mq1 * inv_sd,
        cm_q_nose: -acc.mq0 * inv_sd / ctx.d,
        q_transfer: acc.mq2 * inv_s,
        cn_alphadot_per_cg: -acc.na * inv_s,
        cm_alphadot_per_cg_nose: acc.ma0 * inv_sd,
    };
    (integrals, ctx)
}

/// The coefficients of one surface integration with every moment taken about the nose tip
/// (s = 0), and the integrals that move them to any cg: [`MomentIntegrals::about`]. At zero
/// rates nothing in the surface pressure depends on the cg, which enters the coefficients only
/// through the lever arm `ℓ = ℓ₀ − s_cg n_r` (`ℓ₀ = s n_r + r n_x`) of the moment weight, of the
/// q̂ term of `sin δ` and of the α̇ lag (module docs). With `σ = s_cg/d`:
/// ```text
/// C_m   = C_m,0 + σ C_N                  C_mα = C_mα,0 + σ C_Nα
/// C_Nq  = C_Nq,0 − σ K                   C_mq = C_mq,0 + 2σ C_Nq,0 − σ² K
/// C_Nα̇ = σ N₁                           C_mα̇ = σ (M₁ + σ N₁)
/// ```
/// where `,0` denotes the value for a cg at the nose tip, `K = (1/S) ∮ ∂C_p/∂sin δ · sin²φ n_r²
/// dS` and `N₁`, `M₁` are the α̇ force and moment about the nose per unit σ. A table of these
/// integrals serves every cg of one geometry ([`crate::aero::surface::MomentTable`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MomentIntegrals {
    /// C_A.
    pub ca: f64,
    /// C_N.
    pub cn: f64,
    /// ∂C_N/∂α_t, per rad.
    pub cn_alpha: f64,
    /// C_m about the nose tip, positive nose-up.
    pub cm_nose: f64,
    /// ∂C_m/∂α_t about the nose tip, per rad.
    pub cm_alpha_nose: f64,
    /// ∂C_N/∂q̂ for a pitch rate about the nose tip.
    pub cn_q_nose: f64,
    /// ∂C_m/∂q̂ about the nose tip.
    pub cm_q_nose: f64,
    /// `K`: `−∂C_Nq/∂σ`.
    pub q_transfer: f64,
    /// `N₁ = C_Nα̇/σ` (the α̇ lag is proportional to the cg distance).
    pub cn_alphadot_per_cg: f64,
    /// `M₁`: the α̇ moment about the nose tip per unit σ.
    pub cm_alphadot_per_cg_nose: f64,
}

impl MomentIntegrals {
    /// The coefficients about a cg `s_cg_m` (m behind the nose tip) for a body of reference
    /// diameter `diameter_m` (m).
    pub fn about(&self, s_cg_m: f64, diameter_m: f64) -> Coefficients {
        let sg = s_cg_m / diameter_m;
        let (cn, cn_a) = (self.cn, self.cn_alpha);
        let cm = self.cm_nose + sg * cn;
        let cm_a = self.cm_alpha_nose + sg * cn_a;
        let x_cp_m = centre_of_pressure_m(s_cg_m, diameter_m, cn, cm, cn_a, cm_a);
        let cn_ad = sg * self.cn_alphadot_per_cg;
        Coefficients {
            ca: self.ca,
            cn,
            cm,
            cn_alpha: cn_a,
            cm_alpha: cm_a,
            cn_q: self.cn_q_nose - sg * self.q_transfer,
            cm_q: self.cm_q_nose + sg * (2.0 * self.cn_q_nose - sg * self.q_transfer),
            cn_alphadot: cn_ad,
            cm_alphadot: sg * self.cm_alphadot_per_cg_nose + sg * cn_ad,
            x_cp_m,
        }
    }
}

fn valid_body(body: &BodyShape) -> bool {
    body.diameter_m.is_finite()
        && body.diameter_m > 0.0
        && body.length_m.is_finite()
        && body.length_m > 0.0
}

/// Surface pressure coefficient `C_p` on the lateral surface at station `s_m` (m behind the nose
/// tip, clamped to [0, L]) and meridian angle `phi` (`sin φ = +1` windward), for total angle of
/// attack `alpha_t` (rad) and pitch rate `q_hat = q d/V`, about a cg at `s_cg_m`. On the cap
/// this is the modified-Newtonian value, so at the stagnation point (`s = 0`, α_t = 0) it equals
/// `C_pmax`. Returns 0 for an invalid body.
#[allow(clippy::too_many_arguments)]
pub fn pressure_coefficient(
    body: &BodyShape,
    s_cg_m: f64,
    flow: &FlowCondition,
    alpha_t: f64,
    q_hat: f64,
    s_m: f64,
    phi: f64,
    opts: &NewtonianOptions,
) -> f64 {
    if !valid_body(body) {
        return 0.0;
    }
    let ctx = Ctx::new(body, s_cg_m, flow, alpha_t, q_hat, opts);
    let s = finite_or(s_m, 0.0).clamp(0.0, body.length_m);
    let Some(seg) = body
        .segments
        .iter()
        .find(|g| {
            let (a, b) = g.span_m();
            s >= a && s <= b
        })
        .or(body.segments.last())
    else {
        return 0.0;
    };
    let st = match *seg {
        Segment::SphericalCap { radius_m, .. } => {
            let ce = (1.0 - s / radius_m.max(1e-300)).clamp(-1.0, 1.0);
            let se = (1.0 - ce * ce).max(0.0).sqrt();
            Station {
                s,
                r: radius_m * se,
                nx: ce,
                nr: se,
                kind: Kind::Cap,
            }
        }
        Segment::Cone { s0_m, s1_m, .. } | Segment::Cylinder { s0_m, s1_m, .. } => {
            let (r0, r1) = (seg.radius_at_m(s0_m), seg.radius_at_m(s1_m));
            let theta = ((r1 - r0) / (s1_m - s0_m).max(1e-300)).atan();
            let (nx, nr) = theta.sin_cos();
            Station {
                s,
                r: seg.radius_at_m(s),
                nx,
                nr,
                kind: Kind::Lateral,
            }
        }
    };
    let (u, c) = finite_or(phi, 0.0).sin_cos();
    element_cp(&ctx, &st, u, c * c).0.v
}

/// Pressure coefficient on the base disk at radius `r_m` and meridian angle `phi` (same
/// arguments as [`pressure_coefficient`]).
#[allow(clippy::too_many_arguments)]
pub fn base_pressure_coefficient(
    body: &BodyShape,
    s_cg_m: f64,
    flow: &FlowCondition,
    alpha_t: f64,
    q_hat: f64,
    r_m: f64,
    phi: f64,
    opts: &NewtonianOptions,
) -> f64 {
    if !valid_body(body) {
        return 0.0;
    }
    let ctx = Ctx::new(body, s_cg_m, flow, alpha_t, q_hat, opts);
    let st = Station {
        s: body.length_m,
        r: finite_or(r_m, 0.0).abs(),
        nx: -1.0,
        nr: 0.0,
        kind: Kind::Base,
    };
    let (u, c) = finite_or(phi, 0.0).sin_cos();
    element_cp(&ctx, &st, u, c * c).0.v
}

/// `C_A`, `C_N`, `C_m` (about `s_cg_m`) at total angle of attack `alpha_t` (rad, 0…π) and pitch
/// rate `q_hat = q d/V`, from one surface integration. Zero for an invalid body.
pub fn static_loads(
    body: &BodyShape,
    s_cg_m: f64,
    flow: &FlowCondition,
    alpha_t: f64,
    q_hat: f64,
    opts: &NewtonianOptions,
) -> StaticLoads {
    if !valid_body(body) {
        return StaticLoads::default();
    }
    let (m, ctx) = integrate(body, s_cg_m, flow, alpha_t, q_hat, opts);
    StaticLoads {
        ca: m.ca,
        cn: m.cn,
        cm: m.cm_nose + ctx.s_cg / ctx.d * m.cn,
    }
}

/// All coefficients at `alpha_t` (rad) and zero rates, in one surface integration (static loads,
/// α-derivatives, q-derivatives and the α̇ time-lag terms; see the module docs).
pub fn coefficients(
    body: &BodyShape,
    s_cg_m: f64,
    flow: &FlowCondition,
    alpha_t: f64,
    opts: &NewtonianOptions,
) -> Coefficients {
    if !valid_body(body) {
        return Coefficients::default();
    }
    moment_integrals(body, flow, alpha_t, opts).about(finite_or(s_cg_m, 0.0), body.diameter_m)
}

/// Centre of pressure, m behind the nose tip, of `C_N`, `C_m` about a cg `s_cg_m` (m behind the
/// tip) with reference length `diameter_m`: `s_cg − C_m d/C_N`, at `C_N = 0` the limit
/// `s_cg − C_mα d/C_Nα`, and the cg itself when both vanish.
pub fn centre_of_pressure_m(
    s_cg_m: f64,
    diameter_m: f64,
    cn: f64,
    cm: f64,
    cn_alpha: f64,
    cm_alpha: f64,
) -> f64 {
    if cn.abs() > 1e-10 {
        s_cg_m - cm * diameter_m / cn
    } else if cn_alpha.abs() > 1e-10 {
        s_cg_m - cm_alpha * diameter_m / cn_alpha
    } else {
        s_cg_m
    }
}

/// The integrals of [`coefficients`] with the moments about the nose tip, from which
/// [`MomentIntegrals::about`] gives the coefficients about any cg (the same values as
/// `coefficients` to rounding). Zero for an invalid body.
pub fn moment_integrals(
    body: &BodyShape,
    flow: &FlowCondition,
    alpha_t: f64,
    opts: &NewtonianOptions,
) -> MomentIntegrals {
    if !valid_body(body) {
        return MomentIntegrals::default();
    }
    integrate(body, 0.0, flow, alpha_t, 0.0, opts).0
}

/// `C_pmax` used by the options at this flow condition.
pub fn stagnation_cp(flow: &FlowCondition, opts: &NewtonianOptions) -> f64 {
    let body = BodyShape {
        diameter_m: 1.0,
        length_m: 1.0,
        nose_radius_m: 0.0,
        cone_half_angle_rad: 0.0,
        segments: Vec::new(),
    };
    Ctx::new(&body, 0.0, flow, 0.0, 0.0, opts).cpmax
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        // Reference: an n-point Gauss–Legendre rule is exact for degree 2n − 1.
        for n in [1usize, 2, 5, 12, 40] {
            let (x, w) = gl(n);
            let deg = 2 * n - 1;
            let num: f64 = x
                .iter()
                .zip(w)
                .map(|(x, w)| w * x.powi(deg as i32 - 1))
                .sum();
            let exact = if (deg - 1) % 2 == 0 {
                2.0 / deg as f64
            } else {
                0.0
            };
            assert!((num - exact).abs() < 1e-13, "n {n}: {num} vs {exact}");
        }
    }

    #[test]
    fn rayleigh_pitot_values() {
        // Reference: docs/references.md §4: 1.8317 (M 10), 1.8385 (M 30), 1.8394 (M → ∞).
        assert!((cpmax_rayleigh(10.0, 1.4) - 1.8317).abs() < 1e-4);
        assert!((cpmax_rayleigh(30.0, 1.4) - 1.8385).abs() < 1e-4);
        assert!((cpmax_rayleigh(1e6, 1.4) - 1.8394).abs() < 1e-4);
        // Continuous at M = 1 (normal shock vanishes) and → 1 for M → 0 (incompressible).
        assert!((cpmax_rayleigh(1.0 - 1e-9, 1.4) - cpmax_rayleigh(1.0 + 1e-9, 1.4)).abs() < 1e-6);
        assert!((cpmax_rayleigh(1e-3, 1.4) - 1.0).abs() < 1e-5);
    }

    #[test]
    fn power_ratio_is_the_quotient_of_the_powers() {
        // Reference: f64::powf (value, 4e-15 relative over the range of f*, g* ∈ [0.17, 1] and
        // the exponents γ, γ + 2, (γ − 1)/2 of the options) and central differences of that
        // quotient for the derivatives (h = 1e-6: truncation ≈ 1e-12, rounding ≈ 1e-10).
        let q = |g: f64, a: f64, f: f64, b: f64| g.powf(a) / f.powf(b);
        for (a, b) in [(1.4, 0.2), (3.4, 0.2), (1.2, 0.1)] {
            for g in [0.2, 0.55, 0.93, 1.0] {
                for f in [0.17, 0.6, 0.999, 1.0] {
                    let gd = D::new(g, [1.0, 0.0, 0.3]);
                    let fd = D::new(f, [0.0, 1.0, -0.7]);
                    let y = power_ratio(gd, a, fd, b);
                    let want = q(g, a, f, b);
                    assert!(
                        (y.v - want).abs() <= 4e-15 * want,
                        "{g} {f}: {} vs {want}",
                        y.v
                    );
                    let h = 1e-6;
                    let dg = (q(g + h, a, f, b) - q(g - h, a, f, b)) / (2.0 * h);
                    let df = (q(g, a, f + h, b) - q(g, a, f - h, b)) / (2.0 * h);
                    for (i, want) in [dg, df, 0.3 * dg - 0.7 * df].into_iter().enumerate() {
                        assert!((y.d[i] - want).abs() < 1e-8 * want.abs().max(1.0), "{i}");
                    }
                }
            }
        }
        assert_eq!(power_ratio_f64(1.0, 1.4, 1.0, 0.2), 1.0);
    }

    #[test]
    fn c_gamma_is_continuous() {
        // 4.1.1.5 with the continuous switch: 1.625 below M sin δ ≈ 0.3986.
        assert_eq!(c_gamma_f64(0.05), 1.625);
        let x0 = cgamma_switch();
        assert!((x0 - 0.39858).abs() < 1e-5, "{x0}");
        assert!((c_gamma_f64(x0 * (1.0 + 1e-9)) - 1.625).abs() < 1e-7);
        assert!((c_gamma_f64(0.4) - 1.621).abs() < 1e-3);
        let v = c_gamma_f64(5.0);
        let expect = 1.01 + 1.31 * 50f64.ln().powf(-7.0 / 3.0);
        assert!((v - expect).abs() < 1e-14);
    }
}
