//! Whole-run timing of the default case from Rust, through the FMU's C API (the `fmi` crate loads
//! the packaged `HyperSpin.fmu` and calls its exported functions).
//!
//! `cargo run --release --example whole_run -- target/fmu/HyperSpin.fmu [repetitions]`
//! Prints the median and minimum wall time of a 60 s run with communication step 0.01 s.

use std::time::Instant;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;

fn main() {
    let mut args = std::env::args().skip(1);
    let path = args
        .next()
        .unwrap_or_else(|| "target/fmu/HyperSpin.fmu".into());
    let reps: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(5);
    let import: Fmi2Import = fmi::import::from_path(&path).expect("import the FMU");
    let alt = import
        .model_description()
        .model_variable_by_name("position.altitude")
        .expect("position.altitude")
        .value_reference;
    let (stop, h): (f64, f64) = (60.0, 0.01);
    let mut times = Vec::new();
    let mut final_alt = 0.0;
    for _ in 0..reps {
        let start = Instant::now();
        let mut inst = import
            .instantiate_cs("timing", false, true)
            .expect("instantiate");
        Common::setup_experiment(&mut inst, None, 0.0, None).expect("setup");
        Common::enter_initialization_mode(&mut inst).expect("enter init");
        Common::exit_initialization_mode(&mut inst).expect("exit init");
        let n = (stop / h).round() as usize;
        for k in 0..n {
            if inst.do_step(k as f64 * h, h, true).is_err() {
                break;
            }
            let mut v = [0.0];
            Common::get_real(&mut inst, &[alt], &mut v).expect("get");
            final_alt = v[0];
        }
        times.push(start.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    println!(
        "rust_fmi_whole_run default case 0-{stop} s, h = {h} s: median {:.4} s, min {:.4} s over {reps} runs (final altitude {final_alt:.1} m)",
        times[times.len() / 2],
        times[0]
    );
}
