//! Print the linear-theory stability of the launch state for a list of spin rates.
//! `cargo run --release --example stability_now -- 17000 25000 ...`
use hyperspin::sim::{Parameters, Simulator};
fn main() {
    let spins: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    for p in spins {
        let mut params = Parameters::default();
        params.initial.body_rates_rad_s[0] = p;
        let sim = Simulator::new(params, 0.0).unwrap();
        let o = sim.outputs();
        let s = o.stability;
        println!(
            "p {p:>8.0}: S_g {:.3} S_d {:.3} S_d(thesis) {:.3} margin {:.3} req {:.0} req_full {:.0} fast ({:.1}, {:.2}) slow ({:.1}, {:.2})",
            s.gyroscopic, s.dynamic, s.dynamic_thesis, s.margin, s.required_spin_gyroscopic_rad_s,
            s.required_spin_full_rad_s, s.fast_frequency_rad_s, s.fast_damping_1_s, s.slow_frequency_rad_s, s.slow_damping_1_s
        );
    }
}
