//! fmi3-fuzz: the FMI 3.0 Co-Simulation call-sequence fuzzer (see `hyperspin_fuzz::fmi3`).
//!
//! ```text
//! fmi3-fuzz --fmu FMU [--seeds A..B] [--calls N] [--jobs J] [--time-bound-ms MS]
//!           [--step-ms-per-s MS] [--max-call-ms MS] [--json FILE]
//! fmi3-fuzz --fmu FMU --replay SEED [--verbose] [--calls N] [--save-script FILE]
//! fmi3-fuzz --fmu FMU --script FILE [--verbose]
//! ```
//!
//! Exit status: 0 when no sequence had a violation, hang or crash; 1 when one had; 2 on a usage
//! or setup error (also when the binary lacks an FMI 3.0 function).

use hyperspin_fuzz::common::{self, num, Cli, DEFAULT_CALLS};
use hyperspin_fuzz::fmi3::exec::Config;
use hyperspin_fuzz::fmi3::run::{self, Fmi3Runner, Target};

type Args = Cli<Config>;

const USAGE: &str = "usage: fmi3-fuzz --fmu FMU [--seeds A..B] [--calls N] [--jobs J] [--time-bound-ms MS] [--step-ms-per-s MS] [--max-call-ms MS] [--json FILE]
       fmi3-fuzz --fmu FMU --replay SEED [--verbose] [--calls N] [--save-script FILE]
       fmi3-fuzz --fmu FMU --script FILE [--verbose]";

fn parse() -> Result<Args, String> {
    common::parse_cli(|arg, cfg: &mut Config, it| {
        match arg {
            "--time-bound-ms" => cfg.time_bound_ms = num(it.next(), "--time-bound-ms")?,
            "--step-ms-per-s" => cfg.step_ms_per_s = num(it.next(), "--step-ms-per-s")?,
            _ => return Ok(false),
        }
        Ok(true)
    })
}

fn main() {
    common::main(
        "fmi3-fuzz",
        USAGE,
        parse,
        |a: &Args| run::prepare(&a.fmu),
        |a, target| match run::check_binary(target) {
            Ok(()) => run_all(a, target),
            Err(e) => {
                eprintln!("fmi3-fuzz: {e}");
                2
            }
        },
    )
}

fn run_all(a: &Args, target: &Target) -> i32 {
    let runner = Fmi3Runner { target, cfg: &a.x };
    if let Some(p) = &a.script {
        return common::run_script(&runner, a, "fmi3-fuzz", p);
    }
    if let Some(seed) = a.replay {
        return common::replay(&runner, a, seed);
    }
    common::campaign(
        &runner,
        a,
        "fmi3-fuzz",
        &target.md.model_name,
        &target.md.instantiation_token,
        "fmi3",
        |label| {
            format!(
                "fmi3-fuzz --fmu {} --replay {label}{} --verbose",
                a.fmu.display(),
                if a.calls == DEFAULT_CALLS {
                    String::new()
                } else {
                    format!(" --calls {}", a.calls)
                }
            )
        },
    )
}
