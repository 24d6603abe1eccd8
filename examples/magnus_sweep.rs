//! Magnus coefficient sweeps as CSV on stdout (for `validation/report/magnus/`).
//!
//! `cargo run --release --example magnus_sweep [-- timing | shares]`
//!
//! `timing` prints the cost of one `magnus()` call; `shares` prints the forebody (cap + cone)
//! share of the Magnus force for the baseline and for a body whose cylinder is as long as its
//! cone (thesis 7.2, Fig. 34 text).
//!
//! Baseline: d 0.65 m, L/d 10, r_n/r_b 0.13, 10° cone, x_cg/L 0.7, sea level (T 288.15 K,
//! ρ 1.225 kg/m³, a 340.294 m/s), M 30, p = 17000 rad/s, α_t = 1°. Sweeps over Mach keep
//! p d/(2V) at its baseline value (p scales with V), so that h keeps its spin part.
//! Columns: sweep, x, variant, then the coefficients (see the header line).

use std::time::Instant;

use hyperspin::aero::magnus::{
    magnus, magnus_closed_form, magnus_factors, magnus_loading_n_per_m, BluntingCorrection,
    MagnusCondition, MagnusModel, MagnusOptions, MagnusReferenceTemperature,
};
use hyperspin::vehicle::BodyShape;

const A0: f64 = 340.294;
const P_BASE: f64 = 17000.0;

#[derive(Clone, Copy)]
struct Case {
    mach: f64,
    alpha_deg: f64,
    rn_rb: f64,
    ld: f64,
    xcg_l: f64,
}

const BASE: Case = Case {
    mach: 30.0,
    alpha_deg: 1.0,
    rn_rb: 0.13,
    ld: 10.0,
    xcg_l: 0.7,
};

fn variants() -> Vec<(&'static str, MagnusOptions)> {
    let d = MagnusOptions::default();
    vec![
        ("integrated_edge", d),
        (
            "integrated_freestream",
            MagnusOptions {
                reference_temperature: MagnusReferenceTemperature::FreeStream,
                ..d
            },
        ),
        (
            "integrated_edge_coldwall",
            MagnusOptions {
                wall_temperature_k: 300.0,
                ..d
            },
        ),
        (
            "integrated_edge_noblunting",
            MagnusOptions {
                blunting: BluntingCorrection::None,
                ..d
            },
        ),
        (
            "closedform_edge",
            MagnusOptions {
                model: MagnusModel::ThesisClosedForm,
                ..d
            },
        ),
        (
            "closedform_freestream",
            MagnusOptions {
                model: MagnusModel::ThesisClosedForm,
                reference_temperature: MagnusReferenceTemperature::FreeStream,
                ..d
            },
        ),
    ]
}

fn setup(c: &Case) -> (BodyShape, f64, MagnusCondition) {
    let body = BodyShape::sphere_cone_cylinder(0.65, c.ld, c.rn_rb, 10f64.to_radians())
        .expect("valid body");
    let s_cg = c.xcg_l * body.length_m;
    let v = c.mach * A0;
    let p = P_BASE * v / (BASE.mach * A0);
    let cond = MagnusCondition {
        speed_m_s: v,
        density_kg_m3: 1.225,
        temperature_k: 288.15,
        mach: c.mach,
        spin_rad_s: p,
        alpha_t_rad: c.alpha_deg.to_radians(),
    };
    (body, s_cg, cond)
}

fn row(sweep: &str, x: f64, c: &Case) {
    let (body, s_cg, cond) = setup(c);
    for (name, opts) in variants() {
        let m = magnus(&body, s_cg, &cond, &opts);
        let cf = magnus_closed_form(&body, s_cg, &cond, &opts);
        let f = magnus_factors(&body, &cond, &opts);
        let (force, moment) = m.force_moment(body.diameter_m, &cond);
        println!(
            "{sweep},{x},{name},{},{},{},{},{},{},{:.6e},{:.6e},{:.6},{:.6e},{:.6e},{:.6},{:.6},{:.6},{:.6},{:.6e},{:.6e},{:.6e},{:.6e},{:.6},{:.6},{:.6},{:.6},{:.6e},{:.6e}",
            c.mach,
            c.alpha_deg,
            c.rn_rb,
            c.ld,
            c.xcg_l,
            cond.spin_rad_s,
            m.cn_p_alpha,
            m.cm_p_alpha,
            m.center_m / body.diameter_m,
            m.cy_pa_thesis,
            m.cn_pa_thesis,
            m.h,
            m.reference_temperature_ratio,
            f.edge.mach,
            f.spin_parameter,
            cf.cy_pa,
            cf.cn_pa_printed,
            cf.cn_pa_corrected,
            f.reynolds_per_m * body.length_m,
            cf.center_printed_m / body.diameter_m,
            cf.center_corrected_m / body.diameter_m,
            s_cg / body.diameter_m,
            body.shoulder_station_m() / body.diameter_m,
            force,
            moment,
        );
    }
}

fn main() {
    if std::env::args().any(|a| a == "timing") {
        let (body, s_cg, cond) = setup(&BASE);
        let opts = MagnusOptions::default();
        let n = 200_000;
        let t = Instant::now();
        let mut acc = 0.0;
        for i in 0..n {
            let mut c = cond;
            c.alpha_t_rad = 1e-3 + 1e-7 * i as f64;
            acc += magnus(&body, s_cg, &c, &opts).cn_p_alpha;
        }
        let dt = t.elapsed().as_secs_f64() / n as f64;
        println!(
            "magnus() default options: {:.3} us per call (checksum {acc:.3e})",
            dt * 1e6
        );
        return;
    }
    if std::env::args().any(|a| a == "shares") {
        shares();
        return;
    }
    println!("sweep,x,variant,mach,alpha_deg,rn_rb,ld,xcg_l,p_rad_s,cn_p_alpha,cm_p_alpha,center_d,cy_pa_thesis,cn_pa_thesis,h,t_ref_ratio,edge_mach,spin_parameter,cf_cy_pa,cf_cn_pa_printed,cf_cn_pa_corrected,re_length,cf_center_printed_d,cf_center_corrected_d,s_cg_d,shoulder_d,force_n,moment_nm");
    row("baseline", 0.0, &BASE);
    for i in 0..=40 {
        let a = 0.5 * i as f64;
        row(
            "alpha",
            a,
            &Case {
                alpha_deg: a,
                ..BASE
            },
        );
    }
    for i in 0..=20 {
        let m = 10.0 + i as f64;
        row("mach", m, &Case { mach: m, ..BASE });
    }
    for i in 0..=16 {
        let r = 0.025 * i as f64;
        row("rn_rb", r, &Case { rn_rb: r, ..BASE });
    }
    for i in 0..=14 {
        let ld = 6.0 + 0.5 * i as f64;
        row("ld", ld, &Case { ld, ..BASE });
    }
    for i in 0..=12 {
        let x = 0.5 + 0.025 * i as f64;
        row("xcg_l", x, &Case { xcg_l: x, ..BASE });
    }
    for i in 0..=20 {
        // Spin sweep at the baseline speed (the p scaling of `setup` is undone here).
        let p = 1000.0 * i as f64;
        let (body, s_cg, mut cond) = setup(&BASE);
        cond.spin_rad_s = p;
        spin_row(p, &body, s_cg, &cond);
    }
}

fn spin_row(p: f64, body: &BodyShape, s_cg: f64, cond: &MagnusCondition) {
    for (name, opts) in variants() {
        let m = magnus(body, s_cg, cond, &opts);
        let f = magnus_factors(body, cond, &opts);
        let (force, moment) = m.force_moment(body.diameter_m, cond);
        println!(
            "spin,{p},{name},{},{},0.13,10,0.7,{p},{:.6e},{:.6e},{:.6},{:.6e},{:.6e},{:.6},{:.6},{:.6},{:.6},,,,,,,{:.6},{:.6},{:.6e},{:.6e}",
            BASE.mach,
            BASE.alpha_deg,
            m.cn_p_alpha,
            m.cm_p_alpha,
            m.center_m / body.diameter_m,
            m.cy_pa_thesis,
            m.cn_pa_thesis,
            m.h,
            m.reference_temperature_ratio,
            f.edge.mach,
            f.spin_parameter,
            s_cg / body.diameter_m,
            body.shoulder_station_m() / body.diameter_m,
            force,
            moment,
        );
    }
}

/// Forebody share of the Magnus force from the loading (midpoint rule in t, s = a + (b − a) t²).
fn shares() {
    println!("case,ld,variant,forebody_share");
    let (b0, _, _) = setup(&BASE);
    let shoulder_d = b0.shoulder_station_m() / b0.diameter_m;
    for (case, ld) in [
        ("baseline", BASE.ld),
        ("equal_cone_cylinder", 2.0 * shoulder_d),
    ] {
        let (body, _, cond) = setup(&Case { ld, ..BASE });
        for (name, opts) in variants()
            .into_iter()
            .filter(|v| v.0.starts_with("integrated"))
        {
            let (mut fore, mut total) = (0.0, 0.0);
            for seg in &body.segments {
                let (a, b) = seg.span_m();
                let n = 2000;
                for i in 0..n {
                    let t = (i as f64 + 0.5) / n as f64;
                    let s = a + (b - a) * t * t;
                    let q = magnus_loading_n_per_m(&body, &cond, &opts, s) * (b - a) * 2.0 * t
                        / n as f64;
                    total += q;
                    if s < body.shoulder_station_m() {
                        fore += q;
                    }
                }
            }
            println!("{case},{ld:.4},{name},{:.6}", fore / total);
        }
    }
}
