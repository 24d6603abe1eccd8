//! Linear-theory case A (McCoy's .308 168-grain bullet at Mach 2.2, docs/references.md §2)
//! flown through the crate API, for `validation/bench_jsbsim.py` (issue 13, item 6).
//!
//! The parameters are the FMU start values of `start_values(CASE_308)` in
//! `validation/hyperspin_validation/linear_theory.py`, set by the same structured names and
//! checked as the FMU checks them ([`Parameters::set`]). The run is 0.1 s with the outputs read
//! every 1e-4 s ([`Simulator::step_to`] then [`Simulator::outputs`]), at the default solver
//! tolerance unless `--rtol` is given.
//!
//! ```text
//! cargo run --release --example case_a_timing -- [--rounds N] [--rtol X] [--set NAME=VALUE]... [--csv]
//! ```
//!
//! `--set` changes one more parameter by its FMU name (a number; Booleans 0/1, choices by
//! code) after the case's values, e.g. `--set thermal.ablation=0` for a side measurement.
//!
//! Prints one line `case_a_timing: min_wall_s=<s> rounds=<N> samples=<n> rtol=<x> accepted=<n>
//! rejected=<n> evaluations=<n>`: the minimum over N rounds of the wall time of a whole run (Simulator::new, i.e. parameter
//! checks and model assembly, plus the 1000 steps and output reads). With `--csv`, the yaw
//! history of the last round follows as CSV with the columns `time` and the outputs that
//! `YAW_OUTPUTS` (validation/hyperspin_validation/frames.py) names.
use std::time::Instant;

use hyperspin::aero::AeroModelKind;
use hyperspin::choice::Choice;
use hyperspin::config::Parameters;
use hyperspin::environment::{AtmosphereKind, EarthKind};
use hyperspin::integrator::StepStatistics;
use hyperspin::sim::Simulator;

/// Stop time of the run, s.
const STOP_S: f64 = 0.1;
/// Output (communication) interval, s.
const OUTPUT_INTERVAL_S: f64 = 1e-4;

// CASE_308 of linear_theory.py.
const MASS_KG: f64 = 0.01088;
const DIAMETER_M: f64 = 7.82e-3;
const INERTIA_X: f64 = 7.2131e-8;
const INERTIA_Y: f64 = 5.3743e-7;
const SPEED_M_S: f64 = 792.48;
const SPIN_RAD_S: f64 = 16336.3;
const CL_ALPHA: f64 = 2.75;
const CM_ALPHA: f64 = 2.63;
const CM_DAMPING: f64 = -8.2;
const CM_P_ALPHA: f64 = -0.22;
const CD: f64 = 0.0;

/// One sample of the yaw history: time, attitude.theta, attitude.psi,
/// velocity.flight_path_angle, velocity.heading.
type Sample = [f64; 5];

/// The parameters of `start_values(CASE_308)`, set by the FMU's names.
fn case_a(
    rtol: Option<f64>,
    extra: &[(String, f64)],
) -> Result<Parameters, Box<dyn std::error::Error>> {
    let mut p = Parameters::default();
    let code = |c: i32| f64::from(c);
    let values: [(&str, f64); 27] = [
        (
            "aero.model",
            code(AeroModelKind::from_name("coefficients")?.code()),
        ),
        ("aero.coeff.cd0", CD),
        ("aero.coeff.cd_alpha2", 0.0),
        ("aero.coeff.cl_alpha", CL_ALPHA),
        ("aero.coeff.cm_alpha", CM_ALPHA),
        ("aero.coeff.cm_damping", CM_DAMPING),
        ("aero.coeff.cn_p_alpha", 0.0), // no Magnus force in the §2 theory
        ("aero.coeff.cm_p_alpha", CM_P_ALPHA),
        ("aero.coeff.cl_p", 0.0), // constant spin
        ("environment.gravity", 0.0),
        (
            "environment.atmosphere",
            code(AtmosphereKind::from_name("constant_sea_level")?.code()),
        ),
        (
            "environment.earth",
            code(EarthKind::from_name("sphere_fixed")?.code()),
        ),
        ("vehicle.inertia_from_shape", 0.0),
        ("vehicle.inertia_x", INERTIA_X),
        ("vehicle.inertia_y", INERTIA_Y),
        ("vehicle.inertia_z", INERTIA_Y),
        ("vehicle.mass", MASS_KG),
        ("vehicle.diameter", DIAMETER_M),
        ("initial.altitude", 1000.0),
        ("initial.flight_path_angle", 0.0),
        ("initial.speed", SPEED_M_S),
        ("initial.attitude_from_velocity", 1.0),
        ("initial.angle_of_attack", 1.0_f64.to_radians()),
        ("initial.sideslip", 0.0),
        ("initial.roll_rate", SPIN_RAD_S),
        ("initial.pitch_rate", 0.0),
        ("initial.yaw_rate", 0.0),
    ];
    for (name, value) in values {
        p.set(name, value)?;
    }
    if let Some(rtol) = rtol {
        p.set("solver.relative_tolerance", rtol)?;
    }
    for (name, value) in extra {
        p.set(name, *value)?;
    }
    Ok(p)
}

/// One whole run: its wall time and the yaw history.
fn run(
    params: &Parameters,
) -> Result<(f64, Vec<Sample>, StepStatistics), Box<dyn std::error::Error>> {
    let n = (STOP_S / OUTPUT_INTERVAL_S).round() as usize;
    let mut history = Vec::with_capacity(n + 1);
    let start = Instant::now();
    let mut sim = Simulator::new(params.clone(), 0.0)?;
    let sample = |sim: &Simulator| {
        let o = sim.outputs();
        [
            o.time_s,
            o.euler_rad[1],
            o.euler_rad[2],
            o.flight_path_angle_rad,
            o.heading_rad,
        ]
    };
    history.push(sample(&sim));
    for k in 1..=n {
        sim.step_to(k as f64 * OUTPUT_INTERVAL_S)?;
        history.push(sample(&sim));
    }
    let wall = start.elapsed().as_secs_f64();
    Ok((wall, history, sim.state().stats))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut rounds = 5_usize;
    let mut rtol = None;
    let mut csv = false;
    let mut extra = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--rounds" => rounds = args.next().ok_or("--rounds needs a value")?.parse()?,
            "--rtol" => rtol = Some(args.next().ok_or("--rtol needs a value")?.parse()?),
            "--csv" => csv = true,
            "--set" => {
                let kv = args.next().ok_or("--set needs NAME=VALUE")?;
                let (name, value) = kv.split_once('=').ok_or("--set needs NAME=VALUE")?;
                extra.push((name.to_string(), value.parse::<f64>()?));
            }
            "-h" | "--help" => {
                println!(
                    "usage: case_a_timing [--rounds N] [--rtol X] [--set NAME=VALUE]... [--csv]"
                );
                return Ok(());
            }
            other => return Err(format!("unknown argument {other:?}").into()),
        }
    }
    if rounds == 0 {
        return Err("--rounds must be at least 1".into());
    }
    let params = case_a(rtol, &extra)?;
    let mut best = f64::INFINITY;
    let mut history = Vec::new();
    let mut stats = StepStatistics::default();
    for _ in 0..rounds {
        let (wall, h, st) = run(&params)?;
        best = best.min(wall);
        history = h;
        stats = st;
    }
    println!(
        "case_a_timing: min_wall_s={best:.6e} rounds={rounds} samples={} rtol={:e} accepted={} rejected={} evaluations={}",
        history.len(),
        params.solver.relative_tolerance,
        stats.accepted,
        stats.rejected,
        stats.evaluations
    );
    if csv {
        println!("time,attitude.theta,attitude.psi,velocity.flight_path_angle,velocity.heading");
        for s in &history {
            println!(
                "{:.10e},{:.17e},{:.17e},{:.17e},{:.17e}",
                s[0], s[1], s[2], s[3], s[4]
            );
        }
    }
    Ok(())
}
