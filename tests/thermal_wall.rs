//! Issue 11: the exponential integrals, the radiation models with the right optically thin and
//! thick limits, the wall energy balance (re-radiation, radiative equilibrium, triple point) and
//! the heating range flags. Each tolerance names its reference.

use hyperspin::environment::{Atmosphere, Us1976};
use hyperspin::thermal::expint::expint_e;
use hyperspin::thermal::{
    absorbed_radiative_flux_w_m2, air_enthalpy_j_kg, blackbody_flux_w_m2, evaluate,
    probstein_radiative_flux_w_m2, slab_emission_factor, tauber_cold_wall_w_m2, RadiationModel,
    SurfaceRegime, ThermalCondition, ThermalOptions, Validity,
};
use hyperspin::validity::RangeFlags;

fn at_altitude(h_m: f64, v: f64, rn: f64) -> ThermalCondition {
    let a = Us1976.sample(h_m);
    ThermalCondition {
        speed_m_s: v,
        density_kg_m3: a.density_kg_m3,
        pressure_pa: a.pressure_pa,
        temperature_k: a.temperature_k,
        nose_radius_m: rn,
        cone_half_angle_rad: 10f64.to_radians(),
    }
}

fn launch() -> ThermalCondition {
    at_altitude(0.0, 10_000.0, 0.13 * 0.325)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

// ---------------------------------------------------------------- exponential integrals

#[test]
fn exponential_integrals_match_abramowitz_stegun_table_5_2() {
    // Abramowitz & Stegun (NBS AMS 55, 1964), Table 5.2: E_n(x) for n = 2, 3, 4, 10, 20,
    // x = 0(.01)2, tabulated to 7 decimals: tolerance half a unit of the 7th decimal.
    let xs = [0.01, 0.1, 0.5, 1.0, 1.5, 2.0];
    let table: [(u32, [f64; 6]); 5] = [
        (
            2,
            [
                0.9496705, 0.7225450, 0.3266439, 0.1484955, 0.0731008, 0.0375343,
            ],
        ),
        (
            3,
            [
                0.4902766, 0.4162915, 0.2216044, 0.1096920, 0.0567395, 0.0301334,
            ],
        ),
        (
            4,
            [
                0.3283824, 0.2877361, 0.1652428, 0.0860625, 0.0460070, 0.0250228,
            ],
        ),
        (
            10,
            [
                0.1098682, 0.0992984, 0.0634583, 0.0363940, 0.0209461, 0.0120921,
            ],
        ),
        (
            20,
            [
                0.0520790, 0.0473600, 0.0310612, 0.0183460, 0.0108440, 0.0064143,
            ],
        ),
    ];
    for (n, row) in table {
        for (x, want) in xs.iter().zip(row) {
            let got = expint_e(n, *x);
            assert!(
                (got - want).abs() <= 0.5e-7,
                "E_{n}({x}) = {got}, A&S {want}"
            );
        }
    }
    // E_n(0) = 1/(n − 1) (A&S 5.1.23).
    for n in [2_u32, 3, 4, 10, 20] {
        assert_eq!(expint_e(n, 0.0), 1.0 / f64::from(n - 1));
    }
}

#[test]
fn exponential_integral_large_argument_asymptotics() {
    // A&S 5.1.51: E_n(x) = e^{−x}/x [1 − n/x + n(n+1)/x² − n(n+1)(n+2)/x³ + …]; at x = 50 the
    // series truncated after the x⁻⁴ term errs by less than its first omitted term,
    // 3·4·5·6·7/50⁵ = 8.1e-6 relative for n = 3.
    let x: f64 = 50.0;
    let n = 3.0;
    let series = (-x).exp() / x
        * (1.0 - n / x + n * (n + 1.0) / x.powi(2) - n * (n + 1.0) * (n + 2.0) / x.powi(3)
            + n * (n + 1.0) * (n + 2.0) * (n + 3.0) / x.powi(4));
    assert!(rel(expint_e(3, x), series) < 8.1e-6);
}

// ---------------------------------------------------------------- radiation limits

#[test]
fn slab_factor_has_the_thin_and_thick_limits() {
    // Isothermal grey slab (Siegel & Howell, plane layer): 1 − 2E₃(τ) = 2τ − τ²(3/2 − γ − ln τ)
    // + O(τ³) for τ → 0 (A&S 5.1.12 with n = 3), → 1 for τ → ∞ (E₃(τ) < e^{−τ}/τ).
    let gamma = 0.577_215_664_901_532_9_f64;
    for &tau in &[1e-6_f64, 1e-4, 1e-3] {
        let lead = 2.0 * tau - tau * tau * (1.5 - gamma - tau.ln());
        // Remainder O(τ³): below 2τ³ relative to 2τ (computed bound of the next term).
        assert!(
            rel(slab_emission_factor(tau), lead) < tau * tau,
            "tau {tau}"
        );
    }
    for &tau in &[20.0_f64, 48.0, 100.0] {
        let f = slab_emission_factor(tau);
        assert!(1.0 - f <= 2.0 * (-tau).exp() / tau && f <= 1.0);
    }
    assert_eq!(slab_emission_factor(0.0), 0.0);
}

#[test]
fn radiation_models_have_the_right_limits() {
    let (t, eps) = (12_000.0, 0.85);
    let bb = blackbody_flux_w_m2(t);
    // Optically thin: both slab readings → 2τ ε σT⁴ (the emission of a thin layer through one
    // face), to O(τ ln τ); the thesis's 5.2.1 → ε σT⁴ (the defect of issue 11).
    let tau = 1e-5;
    for m in [
        RadiationModel::ThickLayerSlab,
        RadiationModel::IsothermalSlab,
    ] {
        let q = absorbed_radiative_flux_w_m2(m, t, tau, eps);
        assert!(rel(q, 2.0 * tau * eps * bb) < 1e-3, "{m:?}");
    }
    let thesis = absorbed_radiative_flux_w_m2(RadiationModel::Thesis, t, tau, eps);
    assert!(rel(thesis, eps * bb) < 1e-5);
    // Optically thick: the isothermal slab → ε σT⁴ (black body), the thick-layer reading → the
    // Rosseland diffusion flux 4σT⁴/(3τ) of 5.2.1 (independent of ε), 1/τ relative.
    let tau = 1e4;
    let iso = absorbed_radiative_flux_w_m2(RadiationModel::IsothermalSlab, t, tau, eps);
    assert!(rel(iso, eps * bb) < 1e-12);
    let thick = absorbed_radiative_flux_w_m2(RadiationModel::ThickLayerSlab, t, tau, eps);
    assert!(rel(thick, 4.0 * bb / (3.0 * tau)) < 1.0 / (0.75 * eps * tau));
    // The thesis model is the T⁴ part of Probstein's 5.2.1: with the −T_w⁴ part it is 5.2.1.
    let tw: f64 = 4000.0;
    let tau = 3.0;
    let gross = absorbed_radiative_flux_w_m2(RadiationModel::Thesis, t, tau, eps);
    let wall = eps * blackbody_flux_w_m2(tw) / (1.0 + 0.75 * eps * tau);
    let printed = probstein_radiative_flux_w_m2(t, tw, tau, eps);
    assert!(rel(gross - wall, printed) < 1e-14);
    // The thesis's reading of the whole model (no separate re-radiation) is 5.2.1 as printed.
    let th = evaluate(&launch(), &ThermalOptions::thesis());
    let p = probstein_radiative_flux_w_m2(th.shock_temperature_k, 4000.0, th.optical_depth, eps);
    assert_eq!(th.q_radiative_w_m2, p);
    assert_eq!(th.q_reradiated_w_m2, 0.0);
    // Ordering at every τ: low (thick-layer) ≤ high (isothermal) ≤ ε σT⁴.
    for &tau in &[1e-3, 0.1, 1.0, 10.0, 48.0] {
        let lo = absorbed_radiative_flux_w_m2(RadiationModel::ThickLayerSlab, t, tau, eps);
        let hi = absorbed_radiative_flux_w_m2(RadiationModel::IsothermalSlab, t, tau, eps);
        assert!(lo <= hi && hi <= eps * bb, "tau {tau}");
    }
}

#[test]
fn launch_radiation_within_blackbody_bounds() {
    // Issue 11: at launch τ ≈ 48 (computed by the model: Billig stand-off, Park–Bowen opacity);
    // the absorbed flux of every reading lies between 0 and the grey-wall black-body bound
    // ε σ T_s⁴. The isothermal slab is that bound to within 2E₃(48) (< 1e-22); the
    // thick-layer reading is the Rosseland value ≈ 4/(3τ) of it (2.7 % at τ = 48, issue 11).
    let s = evaluate(&launch(), &ThermalOptions::default());
    assert!(
        (s.optical_depth - 48.0).abs() < 1.0,
        "tau {}",
        s.optical_depth
    );
    let eps = ThermalOptions::default().emissivity;
    let bound = eps * blackbody_flux_w_m2(s.shock_temperature_k);
    assert!(rel(s.q_radiative_high_w_m2, bound) < 1e-15);
    let tau = s.optical_depth;
    assert!(rel(s.q_radiative_low_w_m2, bound / (1.0 + 0.75 * eps * tau)) < 1e-15);
    assert!((s.q_radiative_low_w_m2 / (bound / eps) - 0.027).abs() < 0.0005);
    assert!(s.q_radiative_low_w_m2 <= s.q_radiative_w_m2 && s.q_radiative_w_m2 <= bound);
    // Default = the low reading.
    assert_eq!(s.q_radiative_w_m2, s.q_radiative_low_w_m2);
}

// ---------------------------------------------------------------- wall energy balance

#[test]
fn reradiation_is_subtracted_with_radiation_off_too() {
    // Issue 11: ε σ T_w⁴ always leaves the wall. With radiation off the ablation is
    // (φ q₀ − ε σ T_w⁴)/H_abl, so less mass than without re-radiation (thesis reading).
    let c = at_altitude(10_000.0, 9000.0, 0.045);
    let dark = ThermalOptions {
        radiation: false,
        surface_regime: SurfaceRegime::Sublimation,
        ..ThermalOptions::default()
    };
    let s = evaluate(&c, &dark);
    let eps = dark.emissivity;
    assert!(rel(s.q_reradiated_w_m2, eps * blackbody_flux_w_m2(4000.0)) < 1e-15);
    assert!(
        rel(
            s.mass_flux_kg_m2_s * 59.7e6,
            s.q_convective_w_m2 - s.q_reradiated_w_m2
        ) < 1e-12
    );
    let thesis = evaluate(
        &c,
        &ThermalOptions {
            reradiation: false,
            ..dark
        },
    );
    assert_eq!(thesis.q_reradiated_w_m2, 0.0);
    assert!(thesis.mass_flux_kg_m2_s > s.mass_flux_kg_m2_s);
}

#[test]
fn wall_in_radiative_equilibrium_where_heating_is_weak() {
    // High and slow: the absorbed heating is below ε σ (4000 K)⁴ = 1.23e7 W/m²; the wall does
    // not ablate and sits at the temperature where q_conv(T) + q_rad = ε σ T⁴ (the hot-wall
    // Tauber flux at that T), to rounding (Newton from above, docs/model.html).
    let c = at_altitude(60_000.0, 6000.0, 0.045);
    let o = ThermalOptions::default();
    let s = evaluate(&c, &o);
    assert!(s.validity.wall_below_ablation_temperature);
    assert_eq!(s.mass_loss_rate_kg_s, 0.0);
    assert_eq!(s.nose_radius_rate_m_s, 0.0);
    let t = s.surface_temperature_k;
    assert!(t > 300.0 && t < 4000.0, "T_w {t}");
    let q_conv = tauber_cold_wall_w_m2(c.density_kg_m3, c.nose_radius_m, c.speed_m_s)
        * (1.0 - air_enthalpy_j_kg(t) / s.stagnation_enthalpy_j_kg);
    assert!(rel(s.q_convective_w_m2, q_conv) < 1e-12);
    let emitted = o.emissivity * blackbody_flux_w_m2(t);
    assert!(rel(s.q_convective_w_m2 + s.q_radiative_w_m2, emitted) < 1e-10);
    assert!(rel(s.q_reradiated_w_m2, emitted) < 1e-10);
    // The thesis reading has no re-radiation and keeps ablating there.
    let thesis = evaluate(&c, &ThermalOptions::thesis());
    assert!(!thesis.validity.wall_below_ablation_temperature);
    assert!(thesis.mass_loss_rate_kg_s > 0.0);
}

#[test]
fn triple_point_regime_and_flags() {
    // Graphite triple point ≈ 10 MPa, 4800 K (docs/references.md §13). At launch p₀ ≈ 111 MPa.
    let o = ThermalOptions::default();
    let s = evaluate(&launch(), &o);
    assert!(s.stagnation_pressure_pa > 10.0 * o.triple_point_pressure_pa);
    assert!(s.above_triple_point);
    // Melting regime (default): surface at 4800 K, H_abl the melting value; no validity flag
    // for the regime itself, but 4800 K is above the 4000 K limit of 5.1.1.
    assert_eq!(s.surface_temperature_k, 4800.0);
    assert_eq!(s.heat_of_ablation_j_kg, 25.0e6);
    assert!(!s.validity.sublimation_above_triple_point);
    assert!(s.validity.wall_temperature_outside_correlation);
    assert!(s.validity.heating_extrapolated());
    // Sublimation regime (thesis): 4000 K, 59.7 MJ/kg, flagged as outside its physics.
    let sub = ThermalOptions {
        surface_regime: SurfaceRegime::Sublimation,
        ..o
    };
    let t = evaluate(&launch(), &sub);
    assert_eq!(t.surface_temperature_k, 4000.0);
    assert_eq!(t.heat_of_ablation_j_kg, 59.7e6);
    assert!(t.validity.sublimation_above_triple_point && t.above_triple_point);
    // The lower heat of ablation ablates more (issue 11: 20–30 MJ/kg gives 2–3× the mass loss;
    // here the blowing feedback and the hotter surface take some of it back).
    let ratio = s.mass_loss_rate_kg_s / t.mass_loss_rate_kg_s;
    assert!(ratio > 1.3 && ratio < 59.7 / 25.0, "ratio {ratio}");
    // Well below the triple point both regimes agree exactly (smoothstep weight 0).
    let c = at_altitude(25_000.0, 7500.0, 0.045);
    let (a, b) = (evaluate(&c, &o), evaluate(&c, &sub));
    assert!(a.stagnation_pressure_pa < 0.9 * o.triple_point_pressure_pa);
    assert_eq!(a, b);
    assert!(!a.above_triple_point);
    // The blend is continuous across the triple point: sweep p₀ through it.
    let mut prev: Option<f64> = None;
    for i in 0..400 {
        let h = 14_000.0 + 10.0 * f64::from(i);
        let x = evaluate(&at_altitude(h, 9000.0, 0.045), &o);
        if let Some(p) = prev {
            assert!(
                (x.heat_of_ablation_j_kg - p).abs() < 0.02 * 59.7e6,
                "jump at {h} m"
            );
        }
        prev = Some(x.heat_of_ablation_j_kg);
    }
}

#[test]
fn shock_layer_fits_flagged_below_one_atmosphere() {
    // Issue 11: 5.2.3 was used down to 0.01 atm without a flag. p₀ ≈ 0.1 atm at 45 km, 6.5 km/s.
    let s = evaluate(
        &at_altitude(45_000.0, 6500.0, 0.045),
        &ThermalOptions::default(),
    );
    assert!(s.stagnation_pressure_pa < 101_325.0);
    assert!(s.validity.shock_layer_fit_extrapolated);
    assert!(s.validity.heating_extrapolated());
    let dark = ThermalOptions {
        radiation: false,
        ..ThermalOptions::default()
    };
    let d = evaluate(&at_altitude(45_000.0, 6500.0, 0.045), &dark);
    assert!(!d.validity.shock_layer_fit_extrapolated);
    let low = evaluate(
        &at_altitude(5000.0, 9500.0, 0.045),
        &ThermalOptions::default(),
    );
    assert!(!low.validity.shock_layer_fit_extrapolated);
}

#[test]
fn every_new_flag_has_its_own_message() {
    let all = Validity {
        shock_layer_fit_extrapolated: true,
        wall_temperature_outside_correlation: true,
        sublimation_above_triple_point: true,
        wall_below_ablation_temperature: true,
        ..Validity::default()
    };
    let msgs: Vec<_> = all.messages().collect();
    assert_eq!(msgs.len(), 4);
    assert!(msgs[0].contains("1 atm") && msgs[1].contains("4000 K"));
    assert!(msgs[2].contains("triple point") && msgs[3].contains("radiative equilibrium"));
    assert_eq!(all.bits() >> 8, 0b1111);
}
