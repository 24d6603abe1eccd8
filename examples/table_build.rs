//! Time the construction of the default simulator (which builds the aerodynamic table).
use hyperspin::sim::{Parameters, Simulator};
fn main() {
    for ablation in [false, true] {
        let mut p = Parameters::default();
        p.thermal.ablation = ablation;
        let t = std::time::Instant::now();
        let sim = Simulator::new(p, 0.0).unwrap();
        println!(
            "ablation {ablation}: build {:.3} s",
            t.elapsed().as_secs_f64()
        );
        let o = sim.outputs();
        println!("  ca {:.4} cn {:.4} cm {:.4} cn_a {:.4} cm_a {:.4} cmq {:.3} cmad {:.3} magF {:.3} magM {:.3} xcp/L {:.4}", o.coefficients.ca, o.coefficients.cn, o.coefficients.cm, o.coefficients.cn_alpha, o.coefficients.cm_alpha, o.coefficients.cm_q, o.coefficients.cm_alphadot, o.coefficients.magnus_force, o.coefficients.magnus_moment, o.coefficients.x_cp_m/6.5);
    }
}
