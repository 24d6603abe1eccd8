//! Shock-layer radiation at the stagnation point: the stagnation (pitot) state behind the bow
//! shock, the post-shock temperature of thesis 5.2.3, Billig's shock stand-off, the Park–Bowen
//! opacity 5.2.2 and Probstein's radiation-slip flux 5.2.1; the Goulard number 7.2.6.1.
//!
//! SI units throughout (pressures Pa, densities kg/m³, opacities 1/m); conversions to the
//! thesis's atm and cm⁻¹ happen inside the functions that need them.

use crate::environment::atmosphere::{
    GAS_CONSTANT_AIR_J_KG_K, SEA_LEVEL_DENSITY_KG_M3, SEA_LEVEL_PRESSURE_PA,
};

/// Stefan–Boltzmann constant, W/(m² K⁴) (CODATA 2018, exact in the 2019 SI).
pub const STEFAN_BOLTZMANN_W_M2_K4: f64 = 5.670_374_419e-8;

/// One standard atmosphere, Pa (the unit of p in 5.2.3).
pub const STANDARD_ATMOSPHERE_PA: f64 = 101_325.0;

/// Park–Bowen reference opacity α_r of 5.2.2: 0.16 cm⁻¹ = 16 m⁻¹.
pub const PARK_BOWEN_REFERENCE_OPACITY_PER_M: f64 = 16.0;

/// Reference density ρ_r of 5.2.2: sea-level ambient (docs/thesis-readings.md, 5.2.2), 1.225 kg/m³.
pub const OPACITY_REFERENCE_DENSITY_KG_M3: f64 = SEA_LEVEL_DENSITY_KG_M3;

/// Reference pressure p_r of 5.2.2: sea-level ambient, 101 325 Pa.
pub const OPACITY_REFERENCE_PRESSURE_PA: f64 = SEA_LEVEL_PRESSURE_PA;

/// Largest ln(p/100 atm) admitted in 5.2.3. The correlation's H_r vanishes at ln(p/100) = 6
/// (p ≈ 40 000 atm); beyond 5 (p ≈ 14 800 atm, far outside any flight condition here) the
/// logarithm is clamped and the state flagged.
pub const ENTHALPY_CORRELATION_MAX_LOG: f64 = 5.0;

/// Black-body flux σT⁴, W/m² (56.7 kW/cm² at 10 000 K, 217.8 kW/cm² at 14 000 K).
pub fn blackbody_flux_w_m2(temperature_k: f64) -> f64 {
    let t2 = temperature_k * temperature_k;
    STEFAN_BOLTZMANN_W_M2_K4 * t2 * t2
}

/// Pitot (stagnation) pressure, Pa, for a perfect gas with γ = 1.4.
///
/// * M > 1: Rayleigh's pitot formula (normal shock, then isentropic compression):
///   p₀₂/p∞ = [(γ+1)² M² / (4γM² − 2(γ−1))]^{γ/(γ−1)} · (1 − γ + 2γM²)/(γ+1).
/// * M ≤ 1: isentropic, p₀/p∞ = (1 + (γ−1)M²/2)^{γ/(γ−1)}. The two agree at M = 1.
///
/// The real-gas pitot pressure at these speeds is within a few per cent of the perfect-gas
/// value (it is ≈ ρ∞V² either way); this is the reading prescribed for 5.2.3 (p in atm).
pub fn pitot_pressure_pa(pressure_pa: f64, mach_squared: f64) -> f64 {
    let m2 = mach_squared.max(0.0);
    if m2 > 1.0 {
        // γ = 1.4: (γ+1)² = 5.76, 4γ = 5.6, 2(γ−1) = 0.8, γ/(γ−1) = 3.5.
        let a = 5.76 * m2 / (5.6 * m2 - 0.8);
        let b = (2.8 * m2 - 0.4) / 2.4;
        pressure_pa * a * a * a * a.sqrt() * b
    } else {
        let a = 1.0 + 0.2 * m2;
        pressure_pa * a * a * a * a.sqrt()
    }
}

/// Stagnation density behind the shock for a perfect gas with γ = 1.4, kg/m³: normal-shock
/// density ratio ρ₂/ρ∞ = (γ+1)M²/((γ−1)M² + 2), then isentropic deceleration of the
/// post-shock Mach number M₂ (ρ₀₂ = ρ₂ (1 + 0.2 M₂²)^{2.5}); isentropic for M ≤ 1. Tends to
/// about 6.4 ρ∞ at high Mach number.
pub fn perfect_gas_stagnation_density_kg_m3(density_kg_m3: f64, mach_squared: f64) -> f64 {
    let m2 = mach_squared.max(0.0);
    let (rho, m2_post) = if m2 > 1.0 {
        let rho2 = density_kg_m3 * 2.4 * m2 / (0.4 * m2 + 2.0);
        (rho2, (0.4 * m2 + 2.0) / (2.8 * m2 - 0.4))
    } else {
        (density_kg_m3, m2)
    };
    let a = 1.0 + 0.2 * m2_post;
    rho * a * a * a.sqrt()
}

/// Equation-of-state stagnation density ρ = p₀/(R T_s), kg/m³, with the undissociated-air gas
/// constant (an upper bound: dissociation and ionisation at T_s ≈ 14 000 K lower the molar
/// mass). 0 for a non-positive temperature.
pub fn equation_of_state_density_kg_m3(pressure_pa: f64, temperature_k: f64) -> f64 {
    if temperature_k > 0.0 {
        pressure_pa / (GAS_CONSTANT_AIR_J_KG_K * temperature_k)
    } else {
        0.0
    }
}

/// Post-shock (stagnation-region) temperature, K, from thesis 5.2.3 (docs/thesis-readings.md: natural log,
/// p = stagnation pressure in atm):
///
/// H = H_r (T/8000)^{1.5},  H_r = 3.6e7 (1 − ln(p/100)/6) J/kg  ⇒  T = 8000 (H/H_r)^{2/3},
///
/// with H the stagnation enthalpy (total enthalpy is conserved across the shock and the gas is
/// at rest at the stagnation point). Returns `(T, clamped)`; `clamped` is true when
/// ln(p/100) exceeded [`ENTHALPY_CORRELATION_MAX_LOG`]. Gives ≈ 14 100 K at 10 km/s, sea level.
/// 0 K for H ≤ 0 or p ≤ 0.
pub fn post_shock_temperature_k(
    stagnation_enthalpy_j_kg: f64,
    stagnation_pressure_pa: f64,
) -> (f64, bool) {
    if !(stagnation_enthalpy_j_kg > 0.0 && stagnation_pressure_pa > 0.0) {
        return (0.0, false);
    }
    let log = (stagnation_pressure_pa / (100.0 * STANDARD_ATMOSPHERE_PA)).ln();
    let clamped = log > ENTHALPY_CORRELATION_MAX_LOG;
    let h_r = 3.6e7 * (1.0 - log.min(ENTHALPY_CORRELATION_MAX_LOG) / 6.0);
    let x = stagnation_enthalpy_j_kg / h_r;
    (8000.0 * (x * x).cbrt(), clamped)
}

/// Billig's shock stand-off distance for a sphere (Billig, "Shock-wave shapes around
/// spherical- and cylindrical-nosed bodies", J. Spacecraft Rockets 4(6), 1967):
///
/// Δ/r_n = 0.143 exp(3.24/M∞²),
///
/// a perfect-gas (γ = 1.4) fit. M² is taken as at least 1 (no detached shock below it; the
/// caller flags subsonic flight). Real-gas equilibrium air at 10 km/s has roughly twice the
/// perfect-gas density ratio and about half this stand-off; the product Δ·ρ_s that sets τ
/// (5.2.2 is linear in ρ) is nearly independent of the density ratio, which is why the default
/// pairs Billig with the perfect-gas shock density.
pub fn billig_stand_off_m(nose_radius_m: f64, mach_squared: f64) -> f64 {
    nose_radius_m * 0.143 * (3.24 / mach_squared.max(1.0)).exp()
}

/// Park–Bowen mean opacity α, 1/m (thesis 5.2.2):
///
/// α = α_r (ρ/ρ_r) (p/p_r)^{1/2} (T/10 000)^{2.5},
///
/// with ρ, p, T the post-shock (here: stagnation) values and ρ_r, p_r sea-level ambient
/// ([`OPACITY_REFERENCE_DENSITY_KG_M3`], [`OPACITY_REFERENCE_PRESSURE_PA`]). The photon mean
/// free path is l_v = 1/α.
pub fn park_bowen_opacity_per_m(
    reference_opacity_per_m: f64,
    density_kg_m3: f64,
    pressure_pa: f64,
    temperature_k: f64,
) -> f64 {
    let t = (temperature_k / 10_000.0).max(0.0);
    reference_opacity_per_m
        * (density_kg_m3 / OPACITY_REFERENCE_DENSITY_KG_M3).max(0.0)
        * (pressure_pa / OPACITY_REFERENCE_PRESSURE_PA)
            .max(0.0)
            .sqrt()
        * t
        * t
        * t.sqrt()
}

/// Radiative flux into the wall, W/m²: Probstein's radiation-slip result (thesis 5.2.1,
/// Probstein, AIAA J. 1(5), 1963) for an optically thick layer of optical depth τ = Δ/l_v
/// between the hot gas (treated as a black boundary at T) and a grey wall at T_w of
/// emissivity ε:
///
/// q = σ (T⁴ − T_w⁴) / (1/ε + 3τ/4)  =  ε σ (T⁴ − T_w⁴) / (1 + 3ετ/4).
///
/// ε = 1 is the printed 5.2.1. The wall's own emission is the −T_w⁴ term, attenuated by the
/// layer like the incoming radiation; no separate ε σ T_w⁴ is subtracted elsewhere.
/// Limits (derived): τ → 0 gives ε σ (T⁴ − T_w⁴), the black-body exchange (σT⁴ for a black,
/// cold wall); τ → ∞ gives the Rosseland diffusion flux 4σ(T⁴ − T_w⁴)/(3τ), independent of ε.
/// Clamped at 0 (T ≤ T_w: the caller flags it). ε is clamped to [0, 1], τ to ≥ 0.
pub fn probstein_radiative_flux_w_m2(
    gas_temperature_k: f64,
    wall_temperature_k: f64,
    optical_depth: f64,
    emissivity: f64,
) -> f64 {
    let eps = emissivity.clamp(0.0, 1.0);
    let tau = optical_depth.max(0.0);
    let dt4 = blackbody_flux_w_m2(gas_temperature_k) - blackbody_flux_w_m2(wall_temperature_k);
    if dt4 > 0.0 && eps > 0.0 && tau.is_finite() {
        eps * dt4 / (1.0 + 0.75 * eps * tau)
    } else {
        0.0
    }
}

/// Fraction of the black-body flux σT⁴ that an isothermal, non-scattering grey slab of optical
/// thickness τ sends to one of its faces: 1 − 2E₃(τ) (the complement of the slab's diffuse
/// transmittance 2E₃(τ); Siegel & Howell, *Thermal Radiation Heat Transfer*, plane-layer
/// chapter; E₃ from [`super::expint::expint_e`]).
///
/// Limits: 2τ [1 − (τ/2)(3/2 − γ − ln τ) + O(τ²)] → 2τ for τ → 0, γ Euler's constant (the
/// optically thin emission of a layer of emissive power σT⁴ through one face: 4κσT⁴ per unit
/// volume, half of it towards the wall), 1 for τ → ∞ (a black body).
/// 0 for τ ≤ 0 or NaN.
pub fn slab_emission_factor(optical_depth: f64) -> f64 {
    if optical_depth > 0.0 {
        super::expint::one_minus_two_e3(optical_depth).clamp(0.0, 1.0)
    } else {
        0.0
    }
}

/// Radiative flux from the shock layer absorbed by a grey wall, W/m², for each reading of the
/// layer's temperature profile ([`super::RadiationModel`]). It is the gross (incoming) part:
/// the wall's own emission is the re-radiation term of the wall energy balance (see
/// [`super::evaluate`]), except in the thesis reading, where 5.2.1 contains it.
///
/// * `Thesis`: the T⁴ part of Probstein's 5.2.1, ε σ T⁴ / (1 + 3ετ/4) (τ → 0: ε σ T⁴, the wrong
///   thin limit; τ → ∞: the Rosseland diffusion flux 4σT⁴/(3τ)).
/// * `IsothermalSlab`: the layer at T from the shock to the wall, ε σ T⁴ (1 − 2E₃(τ))
///   ([`slab_emission_factor`]): thin limit 2τεσT⁴, thick limit εσT⁴ (upper reading).
/// * `ThickLayerSlab`: 5.2.1 times the slab factor, ε σ T⁴ (1 − 2E₃(τ)) / (1 + 3ετ/4): the
///   thesis's radiatively cooled layer (T⁴ linear across the layer, Rosseland flux for τ ≫ 1)
///   with the slab's thin limit 2τεσT⁴ (lower reading).
///
/// ε is clamped to [0, 1]; 0 for T ≤ 0, τ < 0 or non-finite input.
pub fn absorbed_radiative_flux_w_m2(
    model: super::RadiationModel,
    gas_temperature_k: f64,
    optical_depth: f64,
    emissivity: f64,
) -> f64 {
    AbsorbedRadiativeFluxes::new(gas_temperature_k, optical_depth, emissivity).of(model)
}

/// [`absorbed_radiative_flux_w_m2`] for the three readings at once, W/m²: the slab factor
/// 1 − 2E₃(τ) is evaluated once (the heating evaluates all three at every right-hand side: the
/// selected one, and the lower and upper readings it reports).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AbsorbedRadiativeFluxes {
    pub thesis: f64,
    pub isothermal_slab: f64,
    pub thick_layer_slab: f64,
}

impl AbsorbedRadiativeFluxes {
    /// The fluxes at gas temperature T (K), optical depth τ and wall emissivity ε (same
    /// clamping as [`absorbed_radiative_flux_w_m2`]).
    pub fn new(gas_temperature_k: f64, optical_depth: f64, emissivity: f64) -> Self {
        let eps = emissivity.clamp(0.0, 1.0);
        let tau = optical_depth.max(0.0);
        if !(gas_temperature_k > 0.0 && tau.is_finite() && gas_temperature_k.is_finite()) {
            return Self::default();
        }
        let bb = blackbody_flux_w_m2(gas_temperature_k);
        let slip = 1.0 / (1.0 + 0.75 * eps * tau);
        let slab = slab_emission_factor(tau);
        Self {
            thesis: eps * bb * slip,
            isothermal_slab: eps * bb * slab,
            thick_layer_slab: eps * bb * slab * slip,
        }
    }

    /// The flux of one reading.
    pub fn of(&self, model: super::RadiationModel) -> f64 {
        use super::RadiationModel as M;
        match model {
            M::Thesis => self.thesis,
            M::IsothermalSlab => self.isothermal_slab,
            M::ThickLayerSlab => self.thick_layer_slab,
        }
    }
}

/// Goulard number Γ = 2σT⁴ / (½ ρ∞ U∞³), thesis 7.2.6.1 as defined there (T the post-shock
/// temperature, ρ and U free-stream): the ratio of the black-body radiant flux of the shock
/// layer (both directions) to the flux of free-stream kinetic energy. 0 when ρ∞ U∞³ ≤ 0.
pub fn goulard_number(shock_temperature_k: f64, density_kg_m3: f64, speed_m_s: f64) -> f64 {
    let flow = 0.5 * density_kg_m3 * speed_m_s * speed_m_s * speed_m_s;
    if flow > 0.0 {
        2.0 * blackbody_flux_w_m2(shock_temperature_k) / flow
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pitot_is_continuous_at_mach_one() {
        let below = pitot_pressure_pa(1.0, 1.0);
        let above = pitot_pressure_pa(1.0, 1.0 + 1e-12);
        assert!((below - above).abs() < 1e-9);
        let rb = perfect_gas_stagnation_density_kg_m3(1.0, 1.0);
        let ra = perfect_gas_stagnation_density_kg_m3(1.0, 1.0 + 1e-12);
        assert!((rb - ra).abs() < 1e-9);
    }

    #[test]
    fn pitot_at_mach_two_matches_tables() {
        // NACA 1135 normal-shock table, γ = 1.4: p02/p1 = 5.640 at M = 2.
        assert!((pitot_pressure_pa(1.0, 4.0) - 5.640).abs() < 1e-3);
    }

    #[test]
    fn slip_limits() {
        let q0 = probstein_radiative_flux_w_m2(12_000.0, 4000.0, 0.0, 1.0);
        assert!(
            (q0 - (blackbody_flux_w_m2(12_000.0) - blackbody_flux_w_m2(4000.0))).abs() < 1e-6 * q0
        );
        let tau = 1e6;
        let q = probstein_radiative_flux_w_m2(12_000.0, 4000.0, tau, 0.5);
        assert!((q * 0.75 * tau / q0 - 1.0).abs() < 1e-5);
    }
}
