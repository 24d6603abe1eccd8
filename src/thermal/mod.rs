//! Aerothermal heating of the nose and its ablation (thesis Chapter 5, read as in
//! `docs/thesis-readings.md`, section 4).
//!
//! Pure physics kernels: no state, no integration, no FMI types. [`evaluate`] maps one flight
//! condition ([`ThermalCondition`]) and the model options ([`ThermalOptions`]) to the heating,
//! the ablation rates and the nose-radius rate ([`ThermalState`]); the caller integrates the
//! rates. [`check_condition`] checks the launch condition, with messages naming the variable, its
//! value and the allowed range.
//!
//! # Model chain (stagnation region)
//! 1. Free stream → M∞² = V²/(γ R T∞), h∞ = c_p T∞, H₀ = h∞ + V²/2 (perfect air, γ = 1.4).
//! 2. Stagnation pressure p₀: Rayleigh pitot formula, perfect gas γ = 1.4
//!    ([`radiative::pitot_pressure_pa`]), or the equilibrium normal shock
//!    ([`equilibrium_air::normal_shock`], [`GasModel`]).
//! 3. Surface regime ([`SurfaceRegime`]): below graphite's triple-point pressure the wall sublimes
//!    at `wall_temperature_k` with `heat_of_ablation_j_kg`; above it (default) it melts at
//!    `triple_point_temperature_k` with `heat_of_ablation_melting_j_kg` (smooth blend).
//! 4. Convective, no blowing: Tauber 5.1.1, hot-wall form with h_w = c_p T_w
//!    ([`convective::tauber_stagnation_w_m2`]).
//! 5. Shock layer: post-shock temperature 5.2.3 (natural log, p₀ in atm) or the equilibrium
//!    stagnation temperature, shock-layer density ([`ShockDensityModel`] or equilibrium), stand-off
//!    Δ (Billig; scaled by the density ratio with equilibrium air), Park–Bowen opacity 5.2.2,
//!    τ = Δ α.
//! 6. Radiation absorbed by the grey wall by the layer's temperature profile ([`RadiationModel`],
//!    [`radiative::absorbed_radiative_flux_w_m2`]): 5.2.1 × (1 − 2E₃(τ)) (default), the isothermal
//!    slab, or 5.2.1 as printed; both slab readings are output as the low/high uncertainty.
//! 7. Wall energy balance: the wall's emission ε σ T_w⁴ is subtracted (`reradiation`, default);
//!    the net flux φ q₀ + q_rad − q_rerad ablates the wall; where it is ≤ 0 the wall is in radiative
//!    equilibrium below the ablation temperature and does not ablate.
//! 8. Blowing: Putz–Bartlett 5.1.3–5.1.6, with B from the ablation rate that the blown heating
//!    itself produces, solved at every call ([`convective::solve_blowing`]).
//! 9. Ablation at the tip: heat rates into the cap by the cosine law 5.1.2 up to the cone tangency
//!    (applied to every flux, as the thesis multiplies the stagnation values by the nose
//!    cross-section); ṁ = Q_net/H_abl, split between convective and radiative in proportion to the
//!    absorbed convective and radiative heat.
//! 10. Shape-preserving recession: ṙ_n = ṁ/(ρ_nose dV/dr_n) ([`recession`]).
//! 11. Goulard number 7.2.6.1 ([`radiative::goulard_number`]).
//!
//! [`ThermalOptions::thesis`] selects the thesis's readings of every step (5.2.1 as printed, no
//! separate re-radiation, sublimation at every pressure, perfect gas).
//!
//! # Assumptions worth knowing
//! * Steady ablation: the wall sits at the ablation temperature while it ablates; conduction into
//!   the nose and the sensible heat of the solid are not modelled (they would be part of an
//!   effective heat of ablation).
//! * Convective and radiative heating are independent except through the blowing (the
//!   radiatively ablated mass also blows the boundary layer), as in the thesis; the ablation
//!   vapour's absorption of radiation is not modelled (it is one reason for the low/high spread).
//!
//! Nothing here allocates; no function panics; finite input gives finite output. At zero
//! density or zero speed every flux and rate is 0.

pub mod convective;
pub mod equilibrium_air;
pub mod expint;
pub mod radiative;
pub mod recession;
pub mod sidewall;

use crate::validity::RangeFlags;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::environment::atmosphere::{GAS_CONSTANT_AIR_J_KG_K, HEAT_CAPACITY_RATIO_AIR};

pub use convective::{
    air_enthalpy_j_kg, blowing_phi, cap_effective_area_m2, cap_heat_rate_w, cap_tangency_angle_rad,
    cosine_law_ratio, putz_bartlett_phi_prime, solve_blowing, stagnation_enthalpy_j_kg,
    sutton_graves_w_m2, tauber_cold_wall_w_m2, tauber_stagnation_w_m2, BlowingSolution,
    PUTZ_BARTLETT_ZERO_B,
};
pub use radiative::{
    absorbed_radiative_flux_w_m2, billig_stand_off_m, blackbody_flux_w_m2, goulard_number,
    park_bowen_opacity_per_m, pitot_pressure_pa, post_shock_temperature_k,
    probstein_radiative_flux_w_m2, slab_emission_factor, STEFAN_BOLTZMANN_W_M2_K4,
};
pub use recession::{
    nose_radius_after_mass_loss_m, nose_radius_rate_m_s, nose_volume_derivative_m2,
    nose_volume_removed_m3, tip_recession_m,
};

/// Lower end of the correlation range of 5.1.1 stated by the thesis, m/s.
pub const TAUBER_MIN_SPEED_M_S: f64 = 1000.0;
/// Upper end of the correlation range of 5.1.1 stated by the thesis, m/s.
pub const TAUBER_MAX_SPEED_M_S: f64 = 10_000.0;

/// Highest wall temperature of the Tauber correlation 5.1.1 stated by the thesis, K ("wall
/// temperatures below about 4000 K"); above it `Validity::wall_temperature_outside_correlation`.
pub const TAUBER_MAX_WALL_TEMPERATURE_K: f64 = 4000.0;
/// Lowest stagnation pressure at which the Park–Bowen shock-layer fits 5.2.2–5.2.3 are used
/// without a flag, Pa (1 atm). They were fitted for mass-driver launches from the ground
/// (stagnation pressures of order 100–1000 atm; 5.2.3 is centred on 100 atm and the thesis checked
/// it at launch only); below 1 atm, H_r has risen by 77 % over its 100-atm value and the fit is an
/// extrapolation (`Validity::shock_layer_fit_extrapolated`).
pub const SHOCK_LAYER_FIT_MIN_PRESSURE_PA: f64 = radiative::STANDARD_ATMOSPHERE_PA;
/// Default pressure of graphite's solid–liquid–vapour triple point, Pa: ≈ 10 MPa
/// (docs/references.md §13; published values 10–12 MPa).
pub const DEFAULT_TRIPLE_POINT_PRESSURE_PA: f64 = 10.0e6;
/// Default temperature of graphite's triple point, K: ≈ 4800 K (docs/references.md §13; published
/// values about 4600–5100 K). The surface temperature above the triple-point pressure in the
/// melting regime.
pub const DEFAULT_TRIPLE_POINT_TEMPERATURE_K: f64 = 4800.0;
/// Default effective heat of ablation above the triple point (melting regime), J/kg: 25 MJ/kg, the
/// middle of the 20–30 MJ/kg range for a surface that melts and is partly vaporised
/// (docs/references.md §13: sensible heat to ≈ 4800 K and heat of fusion, each of order 10 MJ/kg,
/// plus the vaporised fraction; C₃-dominated vapour alone ≈ 23 MJ/kg). An engineering estimate,
/// exposed as `thermal.heat_of_ablation_melting`.
pub const DEFAULT_HEAT_OF_ABLATION_MELTING_J_KG: f64 = 25.0e6;
/// Half-width of the smooth transition between the sublimation and melting regimes, in
/// ln(p₀/p_tp): the surface temperature and heat of ablation blend over p_tp·e^{∓0.1} (±10 %) by
/// a smoothstep, so the right-hand side stays continuous.
pub const TRIPLE_POINT_BLEND_HALF_WIDTH: f64 = 0.1;

/// Default wall (ablation) temperature, K: the thesis's 4000 K (Ch. 5.1; graphite sublimes near
/// 3900 K at 1 atm, docs/references.md §5).
pub const DEFAULT_WALL_TEMPERATURE_K: f64 = 4000.0;
/// Default heat of ablation, J/kg: heat of sublimation of graphite to monatomic C(g),
/// 59.7 MJ/kg (docs/references.md §5; ≈ 717 kJ/mol / 12.011 g/mol).
///
/// Why this value and not a lower "effective" one (20–60 MJ/kg for C₃-dominated vapour, same
/// source): it is a single thermochemical constant, whereas the effective value depends on the
/// vapour composition at the wall pressure and temperature, which this model does not compute;
/// it is the upper end of the range, so the mass loss is the lower bound of the model (a lower
/// H_abl raises ṁ roughly in proportion, less the extra blowing). For scale: the thesis's
/// growth of r_n/r_b from 0.13 to 0.15 removes ≈ 0.3 kg of graphite under the
/// shape-preserving law.
pub const DEFAULT_HEAT_OF_ABLATION_J_KG: f64 = 59.7e6;
/// Default nose density, kg/m³: bulk polycrystalline graphite, 1.8 g/cm³ (validation
/// references §5: 1.7–2.26 g/cm³, the upper value being the single-crystal density).
pub const DEFAULT_NOSE_DENSITY_KG_M3: f64 = 1.8e3;
/// Default wall emissivity: 0.85, graphite at high temperature (docs/references.md §5:
/// about 0.85–0.9). 1 reproduces the printed (black-wall) 5.2.1.
pub const DEFAULT_EMISSIVITY: f64 = 0.85;

crate::choice_enum! {
    /// Shock-layer density in the opacity of 5.2.2 (`thermal.shock_density`).
    pub enum ShockDensityModel: "ShockDensity", "Shock-layer density in the Park-Bowen opacity 5.2.2 (the thesis does not say which)" {
        /// Perfect-gas (γ = 1.4) normal shock followed by isentropic deceleration to the
        /// stagnation point (≈ 6.4 ρ∞ at high Mach number). Consistent with the perfect-gas
        /// Billig stand-off (the product Δ·ρ that sets τ is then the one of a consistent shock
        /// layer). Default.
        #[default]
        PerfectGasShock = 1 => ("perfect_gas_shock", "perfect-gas normal shock and isentropic compression to the stagnation point"),
        /// Equation of state ρ = p₀/(R T_s) with the undissociated-air R and the 5.2.3
        /// temperature (≈ 23 ρ∞ at launch: an upper bound, dissociation lowers it).
        EquationOfState = 2 => ("equation_of_state", "equation of state with the stagnation pressure and the 5.2.3 temperature (upper bound)"),
    }
}

crate::choice_enum! {
    /// Reading of the shock layer's temperature profile in the absorbed radiative flux
    /// (`thermal.radiation_model`; see [`radiative::absorbed_radiative_flux_w_m2`]).
    pub enum RadiationModel: "RadiationModel", "Temperature profile of the shock layer assumed by the absorbed radiative flux" {
        /// 5.2.1 times the isothermal-slab factor (1 − 2E₃(τ)): the thesis's optically thick,
        /// radiatively cooled layer (T⁴ falling linearly to the wall: Rosseland flux for τ ≫ 1)
        /// with the slab's optically thin limit 2τ ε σ T_s⁴ for τ ≪ 1. Default: where τ ≫ 1
        /// (below ≈ 12 km on the thesis transit) the nose blows hard (B ≈ 0.5–3) and the
        /// stagnation region holds the cooler ablation-vapour layer that Park and Bowen, and
        /// the thesis, treat as optically thick; where τ < 1 both readings tend to the same thin
        /// emission, which this model gets right and 5.2.1 does not. The lower reading of
        /// `thermal.q_radiative_low`; the isothermal slab bounds it from above.
        #[default]
        ThickLayerSlab = 1 => ("thick_layer_slab", "thesis 5.2.1 times the slab factor (1 - 2 E3(tau)): Rosseland for tau >> 1, optically thin limit 2 tau eps sigma T^4 (lower reading)"),
        /// The layer is at the post-shock temperature from the shock to the wall: an isothermal
        /// grey slab, ε σ T_s⁴ (1 − 2E₃(τ)), exact for that profile at every τ (thin limit 2τ,
        /// thick limit the black body). Right for an adiabatic layer (Goulard number ≪ 1) with
        /// an optically thin boundary layer and no absorbing ablation vapour: the upper reading
        /// of `thermal.q_radiative_high`.
        IsothermalSlab = 2 => ("isothermal_slab", "isothermal grey slab at the post-shock temperature, eps sigma T^4 (1 - 2 E3(tau)) (upper reading)"),
        /// Thesis 5.2.1 as printed (Probstein radiation slip, optically thick): wrong optically
        /// thin limit (ε σ T⁴ instead of 2τ ε σ T⁴).
        Thesis = 3 => ("thesis", "Probstein radiation slip 5.2.1 as in the thesis (optically thick; wrong thin limit)"),
    }
}

crate::choice_enum! {
    /// Gas model behind the bow shock (`thermal.gas_model`).
    pub enum GasModel: "GasModel", "Gas model of the stagnation state behind the bow shock (heating and radiation)" {
        /// The thesis's readings: perfect gas γ = 1.4 for the pitot pressure (Rayleigh), the
        /// shock density (`thermal.shock_density`) and Billig's stand-off; the post-shock
        /// temperature from the equilibrium-air enthalpy fit 5.2.3. Default (the thesis's
        /// model; equilibrium air is the option).
        #[default]
        PerfectGas = 1 => ("perfect_gas", "perfect gas gamma = 1.4 (pitot pressure, shock density, Billig stand-off) with the 5.2.3 temperature (thesis)"),
        /// Air in chemical equilibrium ([`equilibrium_air`]): equilibrium normal shock and
        /// stagnation state give p₀, T_s (replacing 5.2.3), the stagnation density and the
        /// stand-off (Billig scaled by the density ratio).
        EquilibriumAir = 2 => ("equilibrium_air", "air in chemical equilibrium (10 species): equilibrium normal shock and stagnation state"),
    }
}

crate::choice_enum! {
    /// What the nose surface does at stagnation pressures above graphite's triple point
    /// (`thermal.surface_regime`).
    pub enum SurfaceRegime: "SurfaceRegime", "Surface regime of the graphite nose above its triple-point pressure" {
        /// Above the triple-point pressure the surface melts: it sits at
        /// `thermal.triple_point_temperature` and ablates with `thermal.heat_of_ablation_melting`
        /// (blended smoothly over ±10 % around the triple-point pressure). Default: a solid
        /// cannot sublime above its triple-point pressure (docs/references.md §13).
        #[default]
        MeltingAboveTriplePoint = 1 => ("melting_above_triple_point", "melting above the triple-point pressure (surface at the triple-point temperature, heat_of_ablation_melting)"),
        /// Sublimation at every pressure at `thermal.wall_temperature` with
        /// `thermal.heat_of_ablation` (the thesis's reading; flagged above the triple point).
        Sublimation = 2 => ("sublimation", "sublimation at every pressure (thesis)"),
    }
}

/// Options of the heating and ablation model. Every modelling choice is a field; the defaults
/// ([`Default`]) are documented per field.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ThermalOptions {
    /// `thermal.ablation`: the nose ablates (blowing reduces the convective heating, mass is
    /// lost, r_n grows). Off: a non-ablating wall held at `wall_temperature_k` (hot-wall Tauber,
    /// no blowing, zero mass loss). Default true.
    pub ablation: bool,
    /// `thermal.radiation`: shock-layer radiation (5.2.1–5.2.3) is absorbed by the wall and
    /// ablates it. Off: q_radiative = 0 (the black-body diagnostic is still reported).
    /// Default true.
    pub radiation: bool,
    /// `thermal.wall_temperature`: wall (ablation) temperature T_w, K, in h_w = c_p T_w of
    /// 5.1.1/5.1.4 and in 5.2.1. Default [`DEFAULT_WALL_TEMPERATURE_K`] (thesis).
    pub wall_temperature_k: f64,
    /// `thermal.heat_of_ablation`: energy per unit ablated mass, J/kg. Default
    /// [`DEFAULT_HEAT_OF_ABLATION_J_KG`] (graphite → C(g)).
    pub heat_of_ablation_j_kg: f64,
    /// `thermal.nose_density`: density of the nose material, kg/m³. Default
    /// [`DEFAULT_NOSE_DENSITY_KG_M3`] (graphite).
    pub nose_density_kg_m3: f64,
    /// `thermal.emissivity`: grey-wall emissivity (= absorptivity) in 5.2.1. Default
    /// [`DEFAULT_EMISSIVITY`].
    pub emissivity: f64,
    /// `thermal.chemistry_enthalpy_ratio`: ΔH_c/H_e of 5.1.6 (gas-phase reactions of the
    /// injectant). Default 0: the thesis reads it off a Putz–Bartlett chart that it does not
    /// reproduce, and gives no value; 0 means no chemistry correction (φ = φ′).
    pub chemistry_enthalpy_ratio: f64,
    /// `thermal.opacity_reference`: α_r of 5.2.2, 1/m. Default 16 m⁻¹ (0.16 cm⁻¹, thesis).
    pub opacity_reference_per_m: f64,
    /// Shock-layer density model for 5.2.2. Default [`ShockDensityModel::PerfectGasShock`].
    pub shock_density: ShockDensityModel,
    /// `thermal.radiation_model`: temperature profile of the layer in the absorbed radiative
    /// flux. Default [`RadiationModel::ThickLayerSlab`].
    pub radiation_model: RadiationModel,
    /// `thermal.reradiation`: the wall's emission ε σ T_w⁴ is subtracted from the absorbed
    /// flux in the ablation energy balance whether or not the shock-layer radiation is on
    /// (default true). False is the thesis's reading: the wall's emission enters only through
    /// the −T_w⁴ term of 5.2.1 (with `radiation_model = thesis`, `q_radiative` is then 5.2.1
    /// as printed), nowhere else.
    pub reradiation: bool,
    /// `thermal.surface_regime`. Default [`SurfaceRegime::MeltingAboveTriplePoint`].
    pub surface_regime: SurfaceRegime,
    /// `thermal.triple_point_pressure`, Pa. Default [`DEFAULT_TRIPLE_POINT_PRESSURE_PA`].
    pub triple_point_pressure_pa: f64,
    /// `thermal.triple_point_temperature`, K. Default [`DEFAULT_TRIPLE_POINT_TEMPERATURE_K`].
    pub triple_point_temperature_k: f64,
    /// `thermal.heat_of_ablation_melting`, J/kg. Default
    /// [`DEFAULT_HEAT_OF_ABLATION_MELTING_J_KG`].
    pub heat_of_ablation_melting_j_kg: f64,
    /// `thermal.gas_model`. Default [`GasModel::PerfectGas`].
    pub gas_model: GasModel,
    /// `thermal.sidewall`: the cone, cylinder and aft segments are heated by the boundary layer
    /// ([`sidewall`]) and, with `ablation`, ablate. Default true (false: the thesis, only the
    /// nose cap is heated).
    pub sidewall: bool,
}

impl ThermalOptions {
    /// The thesis's readings of Chapter 5: radiation 5.2.1 as printed, no separate
    /// re-radiation, sublimation at every pressure, only the nose cap heated (no sidewall);
    /// every other option at its default.
    pub fn thesis() -> Self {
        Self {
            sidewall: false,
            radiation_model: RadiationModel::Thesis,
            reradiation: false,
            surface_regime: SurfaceRegime::Sublimation,
            ..Self::default()
        }
    }
}

impl Default for ThermalOptions {
    fn default() -> Self {
        Self {
            ablation: true,
            radiation: true,
            wall_temperature_k: DEFAULT_WALL_TEMPERATURE_K,
            heat_of_ablation_j_kg: DEFAULT_HEAT_OF_ABLATION_J_KG,
            nose_density_kg_m3: DEFAULT_NOSE_DENSITY_KG_M3,
            emissivity: DEFAULT_EMISSIVITY,
            chemistry_enthalpy_ratio: 0.0,
            opacity_reference_per_m: radiative::PARK_BOWEN_REFERENCE_OPACITY_PER_M,
            shock_density: ShockDensityModel::PerfectGasShock,
            radiation_model: RadiationModel::ThickLayerSlab,
            reradiation: true,
            surface_regime: SurfaceRegime::MeltingAboveTriplePoint,
            triple_point_pressure_pa: DEFAULT_TRIPLE_POINT_PRESSURE_PA,
            triple_point_temperature_k: DEFAULT_TRIPLE_POINT_TEMPERATURE_K,
            heat_of_ablation_melting_j_kg: DEFAULT_HEAT_OF_ABLATION_MELTING_J_KG,
            gas_model: GasModel::PerfectGas,
            sidewall: true,
        }
    }
}

/// The flight condition seen by the nose: free-stream (air-relative) state and nose geometry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ThermalCondition {
    /// Air-relative speed V∞, m/s.
    pub speed_m_s: f64,
    /// Free-stream density ρ∞, kg/m³.
    pub density_kg_m3: f64,
    /// Free-stream static pressure p∞, Pa.
    pub pressure_pa: f64,
    /// Free-stream static temperature T∞, K.
    pub temperature_k: f64,
    /// Current nose radius r_n, m.
    pub nose_radius_m: f64,
    /// Cone half-angle θ_c, rad (the cap is tangent to the cone).
    pub cone_half_angle_rad: f64,
}

/// Where the state leaves the models' range of validity. Not errors: the values are still
/// computed (with the clamp described per flag); the caller warns once per crossing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Validity {
    /// B reached the zero of the Putz–Bartlett polynomial (B ≥ 2.997): φ′ clamped to 0.
    pub blowing_clamped: bool,
    /// V∞ outside the 1–10 km/s range of 5.1.1.
    pub speed_outside_correlation: bool,
    /// h_w ≥ H₀: no convective heating (hot-wall factor clamped to 0).
    pub wall_enthalpy_above_stagnation: bool,
    /// T_w ≥ T_s: the radiative flux is clamped to 0.
    pub wall_above_shock_temperature: bool,
    /// p₀ beyond the range of 5.2.3 (ln(p/100 atm) > 5): logarithm clamped.
    pub enthalpy_correlation_clamped: bool,
    /// τ < 1 with radiation on and `thermal.radiation_model = thesis`: the optically thick
    /// (Rosseland/radiation-slip) 5.2.1 is outside its range and overestimates the radiation
    /// (thesis Ch. 5.2). The slab models hold at every τ.
    pub optically_thin: bool,
    /// M∞ ≤ 1: no bow shock; radiation set to 0.
    pub subsonic: bool,
    /// A non-physical or non-finite condition (r_n ≤ 0, θ_c ∉ (0, π/2), p∞ ≤ 0, T∞ ≤ 0, NaN):
    /// every output is 0.
    pub invalid_condition: bool,
    /// Radiation on and p₀ below [`SHOCK_LAYER_FIT_MIN_PRESSURE_PA`]: the Park–Bowen fits 5.2.2
    /// (opacity) and 5.2.3 (post-shock temperature) are extrapolated.
    pub shock_layer_fit_extrapolated: bool,
    /// Surface temperature above [`TAUBER_MAX_WALL_TEMPERATURE_K`], the wall-temperature limit of
    /// 5.1.1 (e.g. the melting surface at the triple-point temperature).
    pub wall_temperature_outside_correlation: bool,
    /// `thermal.surface_regime = sublimation` and p₀ above `thermal.triple_point_pressure`:
    /// graphite melts rather than sublimes there, so the sublimation model is outside its
    /// physics. (In the melting regime the model covers that pressure range: no flag; the
    /// state's `above_triple_point` and `status.surface_above_triple_point` say it in both.)
    pub sublimation_above_triple_point: bool,
    /// Ablation on and the absorbed heating does not reach the re-radiation at the ablation
    /// temperature: the wall is in radiative equilibrium below it and does not ablate.
    pub wall_below_ablation_temperature: bool,
    /// `thermal.gas_model = equilibrium_air` and the stagnation state outside the species model
    /// (T > 20 000 K or p outside 1e-3–1e9 Pa) or the equilibrium solve failed (then the
    /// perfect-gas values are used).
    pub equilibrium_air_outside_range: bool,
}

impl Validity {
    /// True when a heating correlation is used outside its stated range or clamped
    /// (`status.heating_extrapolated`): the speed range of 5.1.1, its wall-temperature limit,
    /// the Putz–Bartlett clamp, the 5.2.3 clamp, the Park–Bowen fits below 1 atm, and the
    /// optically thick 5.2.1 at τ < 1.
    pub fn heating_extrapolated(&self) -> bool {
        self.speed_outside_correlation
            || self.wall_temperature_outside_correlation
            || self.blowing_clamped
            || self.enthalpy_correlation_clamped
            || self.shock_layer_fit_extrapolated
            || self.optically_thin
            || self.sublimation_above_triple_point
            || self.equilibrium_air_outside_range
    }

    /// True when any flag is set.
    pub fn any(&self) -> bool {
        self.flags().iter().any(|&f| f)
    }
}

impl RangeFlags<13> for Validity {
    const MESSAGES: [&'static str; 13] = [
        "blowing parameter B reached the Putz-Bartlett clamp (B >= 2.997): phi' held at 0",
        "airspeed outside the 1-10 km/s range of the Tauber correlation (5.1.1)",
        "wall enthalpy at or above the stagnation enthalpy: convective heating set to 0",
        "wall temperature at or above the post-shock temperature: radiative heating set to 0",
        "stagnation pressure beyond the range of the enthalpy correlation (5.2.3): clamped",
        "shock layer optically thin (tau < 1): the optically thick radiation model overestimates",
        "subsonic flight: no bow shock, radiative heating set to 0",
        "non-physical flight condition or nose geometry: thermal outputs set to 0",
        "stagnation pressure below 1 atm: the Park-Bowen shock-layer fits (5.2.2 opacity, 5.2.3 temperature) are extrapolated",
        "surface temperature above the 4000 K wall limit of the Tauber correlation (5.1.1)",
        "stagnation pressure above the triple point of graphite with thermal.surface_regime = sublimation: graphite melts rather than sublimes there",
        "absorbed heating below the re-radiation at the ablation temperature: the wall is in radiative equilibrium and does not ablate",
        "stagnation state outside the equilibrium-air species model (T > 20000 K or p outside 1e-3 to 1e9 Pa), or its solve failed: perfect gas used",
    ];

    fn flags(&self) -> [bool; 13] {
        [
            self.blowing_clamped,
            self.speed_outside_correlation,
            self.wall_enthalpy_above_stagnation,
            self.wall_above_shock_temperature,
            self.enthalpy_correlation_clamped,
            self.optically_thin,
            self.subsonic,
            self.invalid_condition,
            self.shock_layer_fit_extrapolated,
            self.wall_temperature_outside_correlation,
            self.sublimation_above_triple_point,
            self.wall_below_ablation_temperature,
            self.equilibrium_air_outside_range,
        ]
    }
}

/// Outputs of one evaluation. Per-area quantities at the stagnation point (W/m², kg/(m² s));
/// heat and mass rates integrated over the cap.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ThermalState {
    /// `thermal.q_convective`: stagnation convective flux with blowing, W/m² (= unblown when
    /// ablation is off).
    pub q_convective_w_m2: f64,
    /// `thermal.q_convective_unblown`: hot-wall Tauber flux without blowing, W/m².
    pub q_convective_unblown_w_m2: f64,
    /// `thermal.q_radiative`: radiative flux from the shock layer absorbed by the wall, W/m²,
    /// by `thermal.radiation_model` (0 when radiation is off). The incoming part; the wall's
    /// own emission is `q_reradiated_w_m2`. In the thesis's reading (model `thesis`,
    /// `thermal.reradiation = false`) it is 5.2.1 as printed, the net exchange.
    pub q_radiative_w_m2: f64,
    /// `thermal.q_radiative_low`: the lower reading of the absorbed flux (thick-layer slab,
    /// [`RadiationModel::ThickLayerSlab`]), W/m²; computed whether or not radiation is on.
    pub q_radiative_low_w_m2: f64,
    /// `thermal.q_radiative_high`: the upper reading (isothermal slab), W/m².
    pub q_radiative_high_w_m2: f64,
    /// `thermal.q_reradiated`: the wall's emission subtracted in the energy balance, W/m²:
    /// ε σ T_w⁴ with `thermal.reradiation` (default), 0 without (in the thesis's reading the
    /// wall's emission is then only the −T_w⁴ term inside 5.2.1).
    pub q_reradiated_w_m2: f64,
    /// `thermal.surface_temperature`: the wall temperature used, K: the ablation temperature
    /// (`thermal.wall_temperature`, blended to the triple-point temperature above the triple
    /// point in the melting regime), or the radiative-equilibrium temperature below it when the
    /// wall does not ablate.
    pub surface_temperature_k: f64,
    /// `thermal.heat_of_ablation_effective`: the heat of ablation used, J/kg.
    pub heat_of_ablation_j_kg: f64,
    /// `status.surface_above_triple_point`: p₀ above `thermal.triple_point_pressure` (either
    /// surface regime).
    pub above_triple_point: bool,
    /// `thermal.stagnation_pressure_coefficient`: C_pmax = (p₀ − p∞)/(½ρ∞V²) of the gas model.
    pub stagnation_pressure_coefficient: f64,
    /// `thermal.shock_density_ratio`: ρ₂/ρ∞ right behind the normal shock (perfect gas γ = 1.4
    /// or equilibrium air).
    pub shock_density_ratio: f64,
    /// `thermal.q_radiative_blackbody`: the τ → 0 limit of 5.2.1 for a black wall,
    /// σ(T_s⁴ − T_w⁴) clamped at 0, W/m² (an upper bound of `q_radiative_w_m2`).
    pub q_radiative_blackbody_w_m2: f64,
    /// `thermal.shock_temperature`: post-shock temperature T_s from 5.2.3, K.
    pub shock_temperature_k: f64,
    /// `thermal.stagnation_pressure`: pitot pressure p₀, Pa.
    pub stagnation_pressure_pa: f64,
    /// Stagnation enthalpy H₀ = c_p T∞ + V²/2, J/kg.
    pub stagnation_enthalpy_j_kg: f64,
    /// Shock-layer density used in 5.2.2, kg/m³.
    pub shock_density_kg_m3: f64,
    /// Billig shock stand-off distance Δ, m.
    pub shock_stand_off_m: f64,
    /// Optical depth τ = Δ α of the shock layer.
    pub optical_depth: f64,
    /// `thermal.blowing_parameter`: B of 5.1.4 (0 when ablation is off).
    pub blowing_parameter: f64,
    /// φ = q_convective / q_convective_unblown (1 when ablation is off or unheated).
    pub blowing_phi: f64,
    /// `thermal.goulard`: Goulard number 7.2.6.1.
    pub goulard: f64,
    /// Stagnation-point ablation mass flux ṁ_w, kg/(m² s).
    pub mass_flux_kg_m2_s: f64,
    /// Heat rate into the cap that ablates it, attributed to convection, W: the net heat rate
    /// (convective + absorbed radiative − re-radiated, cosine law up to the tangency) times the
    /// convective share of the absorbed heating. Equals the gross convective rate when nothing
    /// is re-radiated.
    pub heat_rate_convective_w: f64,
    /// The radiative share of the net heat rate that ablates the cap, W.
    pub heat_rate_radiative_w: f64,
    /// Heat rate re-radiated by the cap, W (`q_reradiated_w_m2` times the cap's area).
    pub heat_rate_reradiated_w: f64,
    /// `thermal.mass_loss_rate`: total ablation rate, kg/s (0 when ablation is off).
    pub mass_loss_rate_kg_s: f64,
    /// Ablation rate due to the convective heat rate, kg/s.
    pub mass_loss_rate_convective_kg_s: f64,
    /// Ablation rate due to the radiative heat rate, kg/s.
    pub mass_loss_rate_radiative_kg_s: f64,
    /// dr_n/dt, m/s (shape-preserving recession).
    pub nose_radius_rate_m_s: f64,
    /// Rate at which the nose tip moves aft, m/s: (1/sin θ_c − 1) ṙ_n (the body length shrinks
    /// at this rate).
    pub tip_recession_rate_m_s: f64,
    /// Range-of-validity flags.
    pub validity: Validity,
}

/// Invalid options or an inconsistent launch condition.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ThermalError {
    /// A parameter outside its allowed range.
    #[error("{name} = {value}: out of range; allowed {range}")]
    OutOfRange {
        name: &'static str,
        value: f64,
        range: &'static str,
    },
    /// The wall would be hotter than the gas behind the shock at this condition.
    #[error("thermal.wall_temperature = {wall_temperature_k} K: above the post-shock temperature {shock_temperature_k:.1} K at the launch condition (speed {speed_m_s} m/s, density {density_kg_m3:.4e} kg/m3); allowed below the post-shock temperature")]
    WallAboveShockTemperature {
        wall_temperature_k: f64,
        shock_temperature_k: f64,
        speed_m_s: f64,
        density_kg_m3: f64,
    },
}

fn check_range(
    name: &'static str,
    value: f64,
    ok: bool,
    range: &'static str,
) -> Result<(), ThermalError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(ThermalError::OutOfRange { name, value, range })
    }
}

/// Checks a flight condition, normally the launch condition: positive finite speed, density,
/// pressure, temperature and nose radius, and a wall temperature below the post-shock
/// temperature of 5.2.3 there. The option ranges are declared with the parameters
/// ([`crate::config::parameter_fields`]) and checked there.
pub fn check_condition(cond: &ThermalCondition, opts: &ThermalOptions) -> Result<(), ThermalError> {
    let c = cond;
    check_range("speed", c.speed_m_s, c.speed_m_s > 0.0, "> 0 m/s")?;
    check_range(
        "density",
        c.density_kg_m3,
        c.density_kg_m3 > 0.0,
        "> 0 kg/m3",
    )?;
    check_range("pressure", c.pressure_pa, c.pressure_pa > 0.0, "> 0 Pa")?;
    check_range(
        "temperature",
        c.temperature_k,
        c.temperature_k > 0.0,
        "> 0 K",
    )?;
    check_range(
        "thermal.nose_radius",
        c.nose_radius_m,
        c.nose_radius_m > 0.0,
        "> 0 m",
    )?;
    let s = evaluate(cond, opts);
    if opts.wall_temperature_k >= s.shock_temperature_k {
        return Err(ThermalError::WallAboveShockTemperature {
            wall_temperature_k: opts.wall_temperature_k,
            shock_temperature_k: s.shock_temperature_k,
            speed_m_s: c.speed_m_s,
            density_kg_m3: c.density_kg_m3,
        });
    }
    Ok(())
}

/// Evaluates the heating and ablation model at one flight condition (see the module
/// documentation for the chain of models). Options are assumed validated ([`crate::config::Parameters::validate`]);
/// out-of-range values are clamped so that the result stays finite.
pub fn evaluate(cond: &ThermalCondition, opts: &ThermalOptions) -> ThermalState {
    let mut state = ThermalState {
        blowing_phi: 1.0,
        ..ThermalState::default()
    };
    let v = cond.speed_m_s;
    let rho = cond.density_kg_m3;
    let p = cond.pressure_pa;
    let t_inf = cond.temperature_k;
    let rn = cond.nose_radius_m;
    let theta = cond.cone_half_angle_rad;

    let finite = v.is_finite()
        && rho.is_finite()
        && p.is_finite()
        && t_inf.is_finite()
        && rn.is_finite()
        && theta.is_finite();
    if !(finite
        && p > 0.0
        && t_inf > 0.0
        && rn > 0.0
        && theta > 0.0
        && theta < core::f64::consts::FRAC_PI_2)
    {
        state.validity.invalid_condition = true;
        return state;
    }
    let v = v.max(0.0);
    let rho = rho.max(0.0);

    // Free stream and stagnation state.
    let mach2 = v * v / (HEAT_CAPACITY_RATIO_AIR * GAS_CONSTANT_AIR_J_KG_K * t_inf);
    let h0 = stagnation_enthalpy_j_kg(t_inf, v);
    // Equilibrium normal shock (thermal.gas_model = equilibrium_air), where there is a shock.
    let eq = match opts.gas_model {
        GasModel::EquilibriumAir if mach2 > 1.0 && rho > 0.0 => {
            let sh = equilibrium_air::normal_shock(v, p, t_inf, rho);
            state.validity.equilibrium_air_outside_range = match &sh {
                Some(x) => {
                    let (lo, hi) = equilibrium_air::PRESSURE_RANGE_PA;
                    x.stagnation.temperature_k > equilibrium_air::MAX_TEMPERATURE_K
                        || !(lo..=hi).contains(&x.stagnation.pressure_pa)
                }
                None => true,
            };
            sh
        }
        _ => None,
    };
    let p0 = match &eq {
        Some(x) => x.stagnation.pressure_pa,
        None => pitot_pressure_pa(p, mach2),
    };
    state.stagnation_enthalpy_j_kg = h0;
    state.stagnation_pressure_pa = p0;
    if v == 0.0 || rho == 0.0 {
        state.shock_temperature_k = t_inf;
        return state;
    }
    state.stagnation_pressure_coefficient = (p0 - p) / (0.5 * rho * v * v);
    state.shock_density_ratio = match &eq {
        Some(x) => x.density_ratio,
        None if mach2 > 1.0 => 2.4 * mach2 / (0.4 * mach2 + 2.0),
        None => 1.0,
    };
    // Surface regime: above the triple-point pressure the melting surface (blended smoothly).
    let p_tp = opts.triple_point_pressure_pa;
    state.above_triple_point = p_tp > 0.0 && p0 > p_tp;
    state.validity.sublimation_above_triple_point =
        state.above_triple_point && opts.surface_regime == SurfaceRegime::Sublimation;
    let melt = match opts.surface_regime {
        SurfaceRegime::Sublimation => 0.0,
        SurfaceRegime::MeltingAboveTriplePoint if p_tp > 0.0 => {
            let x = ((p0 / p_tp).ln() / TRIPLE_POINT_BLEND_HALF_WIDTH * 0.5 + 0.5).clamp(0.0, 1.0);
            x * x * (3.0 - 2.0 * x)
        }
        SurfaceRegime::MeltingAboveTriplePoint => 0.0,
    };
    let t_abl = (1.0 - melt) * opts.wall_temperature_k.max(0.0)
        + melt * opts.triple_point_temperature_k.max(0.0);
    let h_abl =
        (1.0 - melt) * opts.heat_of_ablation_j_kg + melt * opts.heat_of_ablation_melting_j_kg;
    state.heat_of_ablation_j_kg = h_abl;
    state.surface_temperature_k = t_abl;
    let t_w = t_abl;
    let h_w = air_enthalpy_j_kg(t_w);
    state.validity.speed_outside_correlation =
        !(TAUBER_MIN_SPEED_M_S..=TAUBER_MAX_SPEED_M_S).contains(&v);
    state.validity.subsonic = mach2 <= 1.0;

    // Convective, no blowing (5.1.1, hot wall).
    let q_cold = tauber_cold_wall_w_m2(rho, rn, v);
    let wall_factor = convective::hot_wall_factor(h_w, h0);
    state.validity.wall_enthalpy_above_stagnation = wall_factor <= 0.0;
    let q0 = q_cold * wall_factor;
    state.q_convective_unblown_w_m2 = q0;

    // Post-shock state and radiation (5.2.1–5.2.3).
    let (t_s, clamped) = match &eq {
        Some(x) => (x.stagnation.temperature_k, false),
        None => post_shock_temperature_k(h0, p0),
    };
    state.shock_temperature_k = t_s;
    state.validity.enthalpy_correlation_clamped = clamped;
    // Only a warning when radiation is modelled: it is what the flag switches off.
    state.validity.wall_above_shock_temperature = opts.radiation && t_w >= t_s;
    state.validity.shock_layer_fit_extrapolated =
        opts.radiation && p0 < SHOCK_LAYER_FIT_MIN_PRESSURE_PA;
    state.q_radiative_blackbody_w_m2 =
        (blackbody_flux_w_m2(t_s) - blackbody_flux_w_m2(t_w)).max(0.0);
    state.goulard = goulard_number(t_s, rho, v);
    let rho_s = match (&eq, opts.shock_density) {
        (Some(x), _) => x.stagnation.density_kg_m3,
        (None, ShockDensityModel::PerfectGasShock) => {
            radiative::perfect_gas_stagnation_density_kg_m3(rho, mach2)
        }
        (None, ShockDensityModel::EquationOfState) => {
            radiative::equation_of_state_density_kg_m3(p0, t_s)
        }
    };
    state.shock_density_kg_m3 = rho_s;
    // Stand-off: Billig (perfect gas); with equilibrium air scaled by the ratio of the density
    // ratios, Δ ∝ ρ∞/ρ₂ at hypersonic speed (Lobb 1964; docs/references.md §13).
    let stand_off = match &eq {
        Some(x) => {
            let pg_ratio = 2.4 * mach2 / (0.4 * mach2 + 2.0);
            billig_stand_off_m(rn, mach2) * pg_ratio / x.density_ratio
        }
        None => billig_stand_off_m(rn, mach2),
    };
    let alpha = park_bowen_opacity_per_m(opts.opacity_reference_per_m.max(0.0), rho_s, p0, t_s);
    let tau = stand_off * alpha;
    state.shock_stand_off_m = stand_off;
    state.optical_depth = tau;
    let eps = opts.emissivity.clamp(0.0, 1.0);
    // No radiative heating without a bow shock or with the wall at or above the gas temperature.
    let radiating = !state.validity.subsonic && t_s > t_w;
    let absorbed = if radiating {
        radiative::AbsorbedRadiativeFluxes::new(t_s, tau, eps)
    } else {
        radiative::AbsorbedRadiativeFluxes::default()
    };
    state.q_radiative_low_w_m2 = absorbed.thick_layer_slab;
    state.q_radiative_high_w_m2 = absorbed.isothermal_slab;
    let thesis_model = opts.radiation_model == RadiationModel::Thesis;
    state.validity.optically_thin =
        opts.radiation && !state.validity.subsonic && thesis_model && tau < 1.0;
    // The thesis's reading (5.2.1 without a separate re-radiation) keeps 5.2.1 as printed, the
    // net exchange with the wall's −T_w⁴ term inside it; otherwise the absorbed (incoming) flux
    // by the model, and the wall's emission ε σ T_w⁴ separately.
    let thesis_net = thesis_model && !opts.reradiation;
    let q_rad = if opts.radiation && radiating {
        if thesis_net {
            probstein_radiative_flux_w_m2(t_s, t_w, tau, eps)
        } else {
            absorbed.of(opts.radiation_model)
        }
    } else {
        0.0
    };
    state.q_radiative_w_m2 = q_rad;
    // Wall emission in the energy balance.
    let q_rerad = if opts.reradiation {
        eps * blackbody_flux_w_m2(t_w)
    } else {
        0.0
    };
    state.q_reradiated_w_m2 = q_rerad;
    state.validity.wall_temperature_outside_correlation =
        t_w > TAUBER_MAX_WALL_TEMPERATURE_K * (1.0 + 1e-12);

    // Blowing (5.1.3–5.1.6) coupled to the ablation rate, and the mass loss: the net flux
    // φ q₀ + q_rad − q_rerad ablates the wall at H_abl.
    let area = cap_effective_area_m2(rn, theta);
    let ablating = opts.ablation && h_abl > 0.0;
    let phi0 = blowing_phi(0.0, opts.chemistry_enthalpy_ratio, wall_factor);
    let net0 = phi0 * q0 + q_rad - q_rerad;
    if ablating && net0 <= 0.0 {
        // Radiative equilibrium below the ablation temperature: q_conv(T) + q_rad = ε σ T⁴.
        state.validity.wall_below_ablation_temperature = true;
        let balance = |t: f64| {
            q_cold * convective::hot_wall_factor(air_enthalpy_j_kg(t), h0) + q_rad
                - eps * blackbody_flux_w_m2(t)
        };
        let (b0, bw) = (balance(0.0), balance(t_w));
        let t_eq = if bw >= 0.0 || eps <= 0.0 {
            t_w
        } else if b0 <= 0.0 {
            0.0 // nothing heats the wall
        } else {
            // The balance falls with T (the hot-wall factor falls, the emission rises): one
            // root in (0, T_w). The hot-wall factor reaches 0 at T_c = H₀/c_p (the recovery
            // temperature of the calorically perfect gas): above it the balance is
            // q_rad − εσT⁴ and the root is (q_rad/εσ)^¼; below it the balance
            // q_cold (1 − T/T_c) + q_rad − εσT⁴ is smooth and concave, and Newton's method
            // from a point at or above the root (the emission-only bound T⁴ = b(0)/(εσ), or
            // T_c) decreases monotonically onto it.
            let es = eps * STEFAN_BOLTZMANN_W_M2_K4;
            let t_c = if h0 > 0.0 {
                h0 / convective::AIR_CP_J_KG_K
            } else {
                0.0
            };
            if t_c < t_w && balance(t_c) > 0.0 {
                (q_rad / es).sqrt().sqrt()
            } else {
                let k = if t_c > 0.0 { q_cold / t_c } else { 0.0 };
                let mut t = (b0 / es).sqrt().sqrt().min(t_c).min(t_w);
                for _ in 0..100 {
                    // balance(t) ≤ 0 and the slope < 0: the step is ≥ 0.
                    let step = balance(t) / (-k - 4.0 * es * t * t * t);
                    let next = t - step;
                    if next.is_nan() || next >= t {
                        break; // at the root to rounding
                    }
                    t = next;
                    if step <= 1e-15 * t {
                        break;
                    }
                }
                t
            }
        };
        let q_conv = q_cold * convective::hot_wall_factor(air_enthalpy_j_kg(t_eq), h0);
        state.surface_temperature_k = t_eq;
        state.q_convective_unblown_w_m2 = q_conv;
        state.q_convective_w_m2 = q_conv;
        state.q_reradiated_w_m2 = q_conv + q_rad;
        state.heat_rate_reradiated_w = state.q_reradiated_w_m2 * area;
        state.validity.wall_temperature_outside_correlation =
            t_eq > TAUBER_MAX_WALL_TEMPERATURE_K * (1.0 + 1e-12);
        return state;
    }
    let q_conv = if ablating {
        let sol = solve_blowing(
            h0 - h_w,
            h_abl,
            q0,
            q_rad - q_rerad,
            opts.chemistry_enthalpy_ratio,
            wall_factor,
        );
        state.blowing_parameter = sol.blowing_parameter;
        state.validity.blowing_clamped = sol.clamped;
        if q0 > 0.0 {
            state.blowing_phi = sol.phi;
            q0 * sol.phi
        } else {
            0.0
        }
    } else {
        q0
    };
    state.q_convective_w_m2 = q_conv;
    state.heat_rate_reradiated_w = q_rerad * area;
    let gross = q_conv + q_rad;
    let net = (gross - q_rerad).max(0.0);
    let (share_conv, share_rad) = if gross > 0.0 {
        (q_conv / gross, q_rad / gross)
    } else {
        (0.0, 0.0)
    };
    state.heat_rate_convective_w = net * share_conv * area;
    state.heat_rate_radiative_w = net * share_rad * area;
    if ablating {
        state.mass_flux_kg_m2_s = net / h_abl;
        state.mass_loss_rate_convective_kg_s = state.heat_rate_convective_w / h_abl;
        state.mass_loss_rate_radiative_kg_s = state.heat_rate_radiative_w / h_abl;
        state.mass_loss_rate_kg_s =
            state.mass_loss_rate_convective_kg_s + state.mass_loss_rate_radiative_kg_s;
        state.nose_radius_rate_m_s = nose_radius_rate_m_s(
            state.mass_loss_rate_kg_s,
            opts.nose_density_kg_m3,
            rn,
            theta,
        );
        state.tip_recession_rate_m_s = state.nose_radius_rate_m_s * (1.0 / theta.sin() - 1.0);
    }
    state
}

#[cfg(test)]
mod tests {
    use super::*;

    fn launch() -> ThermalCondition {
        ThermalCondition {
            speed_m_s: 10_000.0,
            density_kg_m3: 1.225,
            pressure_pa: 101_325.0,
            temperature_k: 288.15,
            nose_radius_m: 0.13 * 0.325,
            cone_half_angle_rad: 10f64.to_radians(),
        }
    }

    #[test]
    fn nan_input_is_flagged_not_propagated() {
        let mut c = launch();
        c.speed_m_s = f64::NAN;
        let s = evaluate(&c, &ThermalOptions::default());
        assert!(s.validity.invalid_condition);
        assert_eq!(s.q_convective_w_m2, 0.0);
    }

    #[test]
    fn validity_bits_and_messages() {
        let v = Validity {
            blowing_clamped: true,
            subsonic: true,
            ..Validity::default()
        };
        assert_eq!(v.bits(), 1 | (1 << 6));
        assert_eq!(v.messages().count(), 2);
        assert_eq!(v.newly_set(&v).count(), 0);
        assert_eq!(v.newly_set(&Validity::default()).count(), 2);
    }

    #[test]
    fn options_round_trip_through_serde() {
        let o = ThermalOptions {
            shock_density: ShockDensityModel::EquationOfState,
            ..ThermalOptions::default()
        };
        let s = serde_json::to_string(&o).unwrap();
        let back: ThermalOptions = serde_json::from_str(&s).unwrap();
        assert_eq!(o, back);
    }

    #[test]
    fn tip_rate_matches_recession_geometry() {
        let s = evaluate(&launch(), &ThermalOptions::default());
        let th = launch().cone_half_angle_rad;
        let d = tip_recession_m(1.0, th);
        assert!((s.tip_recession_rate_m_s - d * s.nose_radius_rate_m_s).abs() < 1e-15);
    }
}
