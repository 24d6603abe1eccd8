//! Whole-run timing through the FMU's C API (the `fmi` crate loads the packaged FMU and calls its
//! exported functions), one or more FMUs side by side in the same process, rounds interleaved.
//!
//! `cargo run --release --example whole_run -- [LABEL=]FMU... [reps=N] [case=default|climb_7_3|climb_7_3_dop853|all]`
//!
//! * `default`: the default case (the thesis baseline transit), 0–60 s or until impact;
//! * `climb_7_3`: the stable §7.3 climb at 12 000 rad/s (`vehicle.length_to_diameter` 6.5,
//!   `vehicle.cg_to_length` 0.6, `vehicle.nose_radius_ratio` 0.2, `initial.roll_rate` 12 000),
//!   0–60 s (issue 13, item 6);
//! * `climb_7_3_dop853`: the same with `solver.method = dop853` (not in `all`: an FMU built
//!   before that method refuses it).
//!
//! Communication step 0.01 s, one `fmi2GetReal` per step. For each case and FMU: median and
//! minimum wall time over `reps` runs (set-up included), the real-time factor at the median, and
//! the ratio of the medians to the first FMU's. A bare path (no `LABEL=`) is labelled by its
//! position; with no FMU, `target/fmu/HyperSpin.fmu`.

use std::time::Instant;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;

/// One case: start values (name, value) of Reals and of Integers/Enumerations, and the stop
/// time (s).
struct Case {
    name: &'static str,
    start: &'static [(&'static str, f64)],
    start_int: &'static [(&'static str, i32)],
    stop_s: f64,
}

const CLIMB_7_3: &[(&str, f64)] = &[
    ("vehicle.length_to_diameter", 6.5),
    ("vehicle.cg_to_length", 0.6),
    ("vehicle.nose_radius_ratio", 0.2),
    ("initial.roll_rate", 12000.0),
];

const CASES: [Case; 3] = [
    Case {
        name: "default",
        start: &[],
        start_int: &[],
        stop_s: 60.0,
    },
    Case {
        name: "climb_7_3",
        start: CLIMB_7_3,
        start_int: &[],
        stop_s: 60.0,
    },
    // The same climb with `solver.method = dop853` (an FMU without that method refuses it).
    Case {
        name: "climb_7_3_dop853",
        start: CLIMB_7_3,
        start_int: &[("solver.method", 3)],
        stop_s: 60.0,
    },
];

const H: f64 = 0.01;

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|e| panic!("{name}: {e:?}"))
        .value_reference
}

/// One run: wall time (s) and the simulated end time (s).
fn run(import: &Fmi2Import, case: &Case) -> (f64, f64) {
    let alt = vr(import, "position.altitude");
    let start: Vec<(u32, f64)> = case
        .start
        .iter()
        .map(|&(n, v)| (vr(import, n), v))
        .collect();
    let t0 = Instant::now();
    let mut inst = import
        .instantiate_cs("timing", false, true)
        .expect("instantiate");
    Common::setup_experiment(&mut inst, None, 0.0, None).expect("setup");
    for &(r, v) in &start {
        Common::set_real(&mut inst, &[r], &[v]).expect("set start value");
    }
    for &(n, v) in case.start_int {
        Common::set_integer(&mut inst, &[vr(import, n)], &[v]).expect("set start value");
    }
    Common::enter_initialization_mode(&mut inst).expect("enter init");
    Common::exit_initialization_mode(&mut inst).expect("exit init");
    let n = (case.stop_s / H).round() as usize;
    let mut t_end = 0.0;
    for k in 0..n {
        if inst.do_step(k as f64 * H, H, true).is_err() {
            break;
        }
        let mut v = [0.0];
        Common::get_real(&mut inst, &[alt], &mut v).expect("get");
        t_end = (k + 1) as f64 * H;
    }
    (t0.elapsed().as_secs_f64(), t_end)
}

fn main() {
    let mut fmus: Vec<(String, String)> = Vec::new();
    let mut reps = 5usize;
    let mut which = "default".to_string();
    for a in std::env::args().skip(1) {
        if let Some(n) = a.strip_prefix("reps=") {
            reps = n.parse().expect("reps=N");
        } else if let Some(c) = a.strip_prefix("case=") {
            which = c.to_string();
        } else if let Ok(n) = a.parse::<usize>() {
            reps = n; // the earlier form: whole_run FMU N
        } else if let Some((label, path)) = a.split_once('=') {
            fmus.push((label.to_string(), path.to_string()));
        } else {
            fmus.push((format!("fmu{}", fmus.len() + 1), a));
        }
    }
    if fmus.is_empty() {
        fmus.push(("fmu1".into(), "target/fmu/HyperSpin.fmu".into()));
    }
    let cases: Vec<&Case> = CASES
        .iter()
        .filter(|c| (which == "all" && c.start_int.is_empty()) || c.name == which)
        .collect();
    assert!(
        !cases.is_empty(),
        "case= must be default, climb_7_3, climb_7_3_dop853 or all"
    );
    let imports: Vec<Fmi2Import> = fmus
        .iter()
        .map(|(_, p)| fmi::import::from_path(p).unwrap_or_else(|e| panic!("import {p}: {e:?}")))
        .collect();
    for case in cases {
        // Warm-up (page cache, the process-wide table cache is per library: one run each).
        for imp in &imports {
            run(
                imp,
                &Case {
                    stop_s: 0.1,
                    ..*case
                },
            );
        }
        let mut times = vec![Vec::new(); imports.len()];
        let mut t_end = vec![0.0; imports.len()];
        for _ in 0..reps {
            for (i, imp) in imports.iter().enumerate() {
                let (w, t) = run(imp, case);
                times[i].push(w);
                t_end[i] = t;
            }
        }
        let mut first = None;
        for (i, (label, _)) in fmus.iter().enumerate() {
            let t = &mut times[i];
            t.sort_by(f64::total_cmp);
            let med = t[t.len() / 2];
            let base = *first.get_or_insert(med);
            println!(
                "rust_fmi_whole_run {} {label}: 0-{:.2} s, h = {H} s: median {med:.4} s, min {:.4} s over {reps} runs; {:.1}x real time; {:.3} of {}",
                case.name,
                t_end[i],
                t[0],
                t_end[i] / med,
                med / base,
                fmus[0].0
            );
        }
    }
}
