//! The aerodynamic table against direct surface integration along the default vehicle's tumbling
//! trajectory
//! (issue #3: agree within 0.5 % on C_N, C_m, C_mα, the damping sum and the Magnus coefficients).

use hyperspin::aero::AeroModel;
use hyperspin::config::Parameters;
use hyperspin::dynamics::StateVector;
use hyperspin::sim::Simulator;

fn relative(a: f64, b: f64, scale: f64) -> f64 {
    (a - b).abs() / b.abs().max(scale)
}

#[test]
fn table_matches_direct_integration_along_the_default_flight() {
    // The thesis reading of the Magnus spin bound (ν ≤ 5.5): the default vehicle then tumbles
    // within 0.3 s, so its first 0.8 s sweep α_t from 1° through 180° at Mach 30 down to ~14,
    // with the nose radius growing: the whole table is exercised.
    let mut p = Parameters::default();
    p.aero.magnus_spin_bound = hyperspin::aero::magnus::MagnusSpinBound::ThesisReading;
    let table = Simulator::new(p.clone(), 0.0).unwrap();
    p.aero.evaluation = hyperspin::aero::surface::Evaluation::Direct;
    let direct = Simulator::new(p, 0.0).unwrap();
    let mut sim = table.clone();
    let mut worst = [0.0f64; 6];
    let mut alphas = Vec::new();
    for k in 1..=400 {
        sim.step_to(k as f64 * 2e-3).unwrap();
        let y = StateVector::from(sim.state().y);
        let kin = sim.rigid_body().kinematics(sim.time_s(), &y);
        let input = sim.rigid_body().aero_input(&kin, &y);
        let a = table.rigid_body().aero.coefficients(&input);
        let b = direct.rigid_body().aero.coefficients(&input);
        alphas.push(sim.outputs().alpha_total_rad);
        // Scales below which a coefficient counts as zero (relative errors of a crossing are
        // meaningless): 1 % of each coefficient's magnitude at 1° and Mach 30.
        let errs = [
            relative(a.cn, b.cn, 4e-4),
            relative(a.cm, b.cm, 2e-3),
            relative(a.cm_alpha, b.cm_alpha, 0.1),
            relative(a.cm_q + a.cm_alphadot, b.cm_q + b.cm_alphadot, 0.6),
            relative(a.magnus_force, b.magnus_force, 0.025),
            relative(a.magnus_moment, b.magnus_moment, 0.006),
        ];
        for (w, e) in worst.iter_mut().zip(errs) {
            *w = w.max(e);
        }
        if std::env::var("AERO_TABLE_TRACE").is_ok() {
            eprintln!(
                "a {:.2} M {:.2} rn {:.5}: cma {:.3e} damp {:.3e} cn {:.2e}",
                sim.outputs().alpha_total_rad.to_degrees(),
                sim.outputs().mach,
                input.nose_radius_m,
                errs[2],
                errs[3],
                errs[0]
            );
        }
    }
    let max_alpha = alphas.iter().cloned().fold(0.0, f64::max);
    assert!(
        max_alpha > 2.5,
        "the flight must sweep the attitude range: max α_t {max_alpha}"
    );
    let names = [
        "C_N",
        "C_m",
        "C_m_alpha",
        "damping sum",
        "Magnus force",
        "Magnus moment",
    ];
    for (n, w) in names.iter().zip(worst) {
        eprintln!("{n}: worst relative difference table vs direct {w:.2e}");
    }
    for (n, w) in names.iter().zip(worst) {
        assert!(
            w < 5e-3,
            "{n}: table differs from direct integration by {w:.3e} (> 0.5 %)"
        );
    }
}

#[test]
fn a_table_for_another_cg_moves_the_same_surface_integrals() {
    // Reference: the moment transfer of statics (a force C_N moved by Δs_cg adds (Δs_cg/d) C_N
    // to the moment; the forces do not depend on the cg), thesis App. B.2c (the α̇ lag of the
    // nose wake is proportional to the cg distance x_cg), and issue #3 "Internal consistency"
    // (C_Nq, C_mq against central differences in q̂ at the same cg: step 1e-5, 2e-4 relative,
    // floor 1e-3). The default vehicle ablates, so the table has three nose radii, each with its
    // own tip and hence its own cg distance; cg at 0.7 L and 0.55 L.
    use hyperspin::aero::newtonian::{static_loads, FlowCondition};
    use hyperspin::aero::shared_tables::shared_moments;
    use std::sync::Arc;
    let p1 = Parameters::default();
    let mut p2 = p1.clone();
    p2.vehicle.cg_to_length = 0.55;
    let (s1, s2) = (
        Simulator::new(p1, 0.0).unwrap(),
        Simulator::new(p2, 0.0).unwrap(),
    );
    let (t1, t2) = (s1.pressure_table().unwrap(), s2.pressure_table().unwrap());
    assert_ne!(t1.key, t2.key);
    let m1 = shared_moments(t1.key.moments());
    assert!(
        Arc::ptr_eq(&m1, &shared_moments(t2.key.moments())),
        "both cgs use one moment table"
    );
    let (g1, g2) = (&t1.key.geometry, &t2.key.geometry);
    let d = g2.diameter_m();
    let r0 = g2.nose_radius_m();
    let radii = [r0, 0.5 * (r0 + g2.max_nose_radius_m), g2.max_nose_radius_m];
    let opts = t2.key.options;
    let h = 1e-5;
    // Table nodes (the table is exact there): α 2°, 9°, 40°, 120°; Mach 8, 30.
    for &r in &radii {
        let (body, cg2) = g2.body_at(r);
        let (_, cg1) = g1.body_at(r);
        for mach in [8.0, 30.0] {
            let flow = FlowCondition::air(mach);
            for a_deg in [2.0f64, 9.0, 40.0, 120.0] {
                let a = a_deg.to_radians();
                let (c1, c2) = (t1.eval(a, mach, r), t2.eval(a, mach, r));
                let pq = static_loads(&body, cg2, &flow, a, h, &opts);
                let mq = static_loads(&body, cg2, &flow, a, -h, &opts);
                let sg = (cg2 - cg1) / d;
                let (ratio, scale) = (cg2 / cg1, |x: f64| x.abs().max(1e-3));
                let checks = [
                    ("C_A", c2.ca, c1.ca, 1e-14),
                    ("C_N", c2.cn, c1.cn, 1e-14),
                    ("C_m", c2.cm, c1.cm + sg * c1.cn, 1e-12),
                    ("C_mα", c2.cm_alpha, c1.cm_alpha + sg * c1.cn_alpha, 1e-12),
                    ("C_Nα̇", c2.cn_alphadot, ratio * c1.cn_alphadot, 1e-12),
                    (
                        "C_mα̇",
                        c2.cm_alphadot,
                        ratio * (c1.cm_alphadot + sg * c1.cn_alphadot),
                        1e-12,
                    ),
                    ("C_Nq", c2.cn_q, (pq.cn - mq.cn) / (2.0 * h), 2e-4),
                    ("C_mq", c2.cm_q, (pq.cm - mq.cm) / (2.0 * h), 2e-4),
                ];
                for (name, got, want, tol) in checks {
                    let err = (got - want).abs() / scale(want);
                    assert!(
                        err < tol,
                        "r_n {r} M{mach} α {a_deg}°: {name} {got} vs {want} ({err:.1e} > {tol:.0e})"
                    );
                }
            }
        }
    }
    // Between the nodes the splines are linear in the node values, so the interpolated C_m of
    // the other cg is the transfer of the interpolated C_m and C_N (same parity).
    for k in 0..40 {
        let a = (0.37 + 4.41 * k as f64).to_radians();
        let (mach, r) = (
            9.0 + 0.53 * k as f64,
            r0 + (radii[2] - r0) * (k as f64 / 39.0),
        );
        let (c1, c2) = (t1.eval(a, mach, r), t2.eval(a, mach, r));
        let sg = (g2.cg_at(r) - g1.cg_at(r)) / d;
        let want = c1.cm + sg * c1.cn;
        assert!(
            (c2.cm - want).abs() <= 1e-12 * want.abs().max(1e-3),
            "α {a} M{mach} r_n {r}: C_m {} vs {want}",
            c2.cm
        );
    }
}
