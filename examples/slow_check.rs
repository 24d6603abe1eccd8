//! Diagnostic: step statistics, rates and energies of the default flight over 5 s, with
//! optional variations (`MODEL=3`, `SPIN=0`, `ALPHADOT=2`).
use hyperspin::sim::{Parameters, Simulator};
fn main() {
    let mut p = Parameters::default();
    if let Ok(m) = std::env::var("MODEL") {
        p.aero.model = m.parse().unwrap();
    }
    if let Ok(s) = std::env::var("SPIN") {
        p.initial.body_rates_rad_s[0] = s.parse().unwrap();
    }
    let mut sim = Simulator::new(p, 0.0).unwrap();
    let inertia = sim.rigid_body().inertia_kg_m2;
    let t0 = std::time::Instant::now();
    for k in 1..=10 {
        let t = k as f64 * 0.5;
        if sim.step_to(t).is_err() {
            break;
        }
        let o = sim.outputs();
        let w = o.body_rates_rad_s;
        let e_rot =
            0.5 * (inertia.x * w[0] * w[0] + inertia.y * w[1] * w[1] + inertia.z * w[2] * w[2]);
        let e_kin = 0.5 * o.mass_kg * o.airspeed_m_s * o.airspeed_m_s;
        println!("t {t:.1} wall {:.2}s V {:.1} p {:.0} |qr| {:.1} E_rot {:.3e} E_kin {:.3e} cm_q {:.1} cm_ad {:.1}", t0.elapsed().as_secs_f64(), o.airspeed_m_s, w[0], w[1].hypot(w[2]), e_rot, e_kin, o.coefficients.cm_q, o.coefficients.cm_alphadot);
    }
}
