//! Print the linear-theory stability of the launch state for a list of spin rates.
//! `LD=6.5 XCG=0.6 RN=0.2 MAGT=1 cargo run --release --example stability_now -- 17000 25000`
//! (environment variables override vehicle.length_to_diameter, vehicle.cg_to_length,
//! vehicle.nose_radius_ratio and aero.magnus.reference_temperature).
use hyperspin::sim::{Parameters, Simulator};

fn env(key: &str, default: f64) -> f64 {
    std::env::var(key)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let spins: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    for p in spins {
        let mut params = Parameters::default();
        params.vehicle.length_to_diameter = env("LD", 10.0);
        params.vehicle.cg_to_length = env("XCG", 0.7);
        params.vehicle.nose_radius_ratio = env("RN", 0.13);
        params.aero.magnus_reference_temperature = env("MAGT", 1.0) as i32;
        params.initial.body_rates_rad_s[0] = p;
        let sim = Simulator::new(params, 0.0).unwrap();
        let s = sim.outputs().stability;
        println!(
            "p {p:>8.0}: S_g {:.3} S_d {:.3} S_d(thesis) {:.3} margin {:.3} req {:.0} req_full {:.0} fast ({:.1}, {:.2}) slow ({:.1}, {:.2})",
            s.gyroscopic,
            s.dynamic,
            s.dynamic_thesis,
            s.margin,
            s.required_spin_gyroscopic_rad_s,
            s.required_spin_full_rad_s,
            s.fast_frequency_rad_s,
            s.fast_damping_1_s,
            s.slow_frequency_rad_s,
            s.slow_damping_1_s
        );
    }
}
