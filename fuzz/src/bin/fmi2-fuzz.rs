//! fmi2-fuzz: the FMI 2.0 Co-Simulation call-sequence fuzzer (see the crate documentation).
//!
//! ```text
//! fmi2-fuzz --fmu FMU [--seeds A..B] [--calls N] [--jobs J] [--time-bound-ms MS]
//!           [--step-ms-per-s MS] [--max-call-ms MS] [--state-integrity]
//!           [--lenient-error-state] [--json FILE]
//! fmi2-fuzz --fmu FMU --replay SEED [--verbose] [--calls N] [--reduce [--kind KIND:FUNCTION]]
//!           [--save-script FILE]
//! fmi2-fuzz --fmu FMU --script FILE [--verbose]
//! ```
//!
//! Exit status: 0 when no sequence had a violation, hang or crash; 1 when one had; 2 on a usage
//! or setup error.

use std::time::Instant;

use hyperspin_fuzz::campaign::{self, Fmi2Runner, SeqResult, Source, Target};
use hyperspin_fuzz::common::{self, num, Cli, DEFAULT_CALLS};
use hyperspin_fuzz::exec::Config;
use hyperspin_fuzz::ops::Op;

/// The arguments of fmi2-fuzz only.
#[derive(Default)]
struct Extra {
    cfg: Config,
    reduce: bool,
    kind: Option<String>,
}

type Args = Cli<Extra>;

const USAGE: &str = "usage: fmi2-fuzz --fmu FMU [--seeds A..B] [--calls N] [--jobs J] [--time-bound-ms MS] [--step-ms-per-s MS] [--max-call-ms MS] [--state-integrity] [--lenient-error-state] [--json FILE]
       fmi2-fuzz --fmu FMU --replay SEED [--verbose] [--calls N] [--reduce [--kind KIND:FUNCTION]] [--save-script FILE]
       fmi2-fuzz --fmu FMU --script FILE [--verbose]";

fn parse() -> Result<Args, String> {
    common::parse_cli(|arg, x: &mut Extra, it| {
        match arg {
            "--time-bound-ms" => x.cfg.time_bound_ms = num(it.next(), "--time-bound-ms")?,
            "--step-ms-per-s" => x.cfg.step_ms_per_s = num(it.next(), "--step-ms-per-s")?,
            "--state-integrity" => x.cfg.state_integrity = true,
            "--lenient-error-state" => x.cfg.lenient_error_state = true,
            "--reduce" => x.reduce = true,
            "--kind" => x.kind = Some(it.next().ok_or("--kind needs KIND:FUNCTION")?),
            _ => return Ok(false),
        }
        Ok(true)
    })
}

fn replay_command(seed: &str, calls: usize) -> String {
    let extra = if calls == DEFAULT_CALLS {
        String::new()
    } else {
        format!(" --calls {calls}")
    };
    format!("./fmu-build fuzz --replay {seed}{extra}")
}

fn run_one(
    target: &Target,
    a: &Args,
    src: Source,
    label: &str,
    record: bool,
    verbose: bool,
) -> SeqResult {
    let runner = Fmi2Runner {
        target,
        cfg: &a.x.cfg,
    };
    common::run_one(&runner, a, src, label, record, verbose)
}

fn reduce(target: &Target, a: &Args, seed: u64) -> Result<bool, String> {
    let first = run_one(
        target,
        a,
        Source::Seed(seed),
        &seed.to_string(),
        true,
        false,
    );
    let Some(key) =
        a.x.kind
            .clone()
            .or_else(|| first.violations.first().map(|v| v.key()))
    else {
        println!("seed {seed}: no violation to reduce");
        return Ok(false);
    };
    let mut ops: Vec<Op> = first.script.clone().unwrap_or_default();
    let cut = |r: &SeqResult, ops: &[Op]| -> Option<Vec<Op>> {
        let v = r.violations.iter().find(|v| v.key() == key)?;
        let end = if v.op == usize::MAX {
            ops.len()
        } else {
            (v.op + 1).min(ops.len())
        };
        Some(ops[..end].to_vec())
    };
    ops = cut(&first, &ops).ok_or_else(|| format!("seed {seed} has no violation {key}"))?;
    println!("reducing seed {seed} for {key}: {} operations", ops.len());
    let t0 = Instant::now();
    let mut trials = 0;
    // Remove chunks, halving their size: O(n log n) trials.
    let mut chunk = ops.len().div_ceil(2).max(1);
    loop {
        let mut i = 0;
        while i < ops.len() {
            let hi = (i + chunk).min(ops.len());
            let cand: Vec<Op> = ops[..i].iter().chain(&ops[hi..]).cloned().collect();
            trials += 1;
            let r = run_one(
                target,
                a,
                Source::Script(cand.clone()),
                "reduce",
                false,
                false,
            );
            match cut(&r, &cand) {
                Some(c) => ops = c,
                None => i += chunk,
            }
        }
        if chunk == 1 {
            break;
        }
        chunk = chunk.div_ceil(2);
    }
    println!(
        "reduced to {} operations in {trials} trials ({:.1} s); the script:",
        ops.len(),
        t0.elapsed().as_secs_f64()
    );
    for op in &ops {
        println!("  {}", serde_json::to_string(op).expect("plain data"));
    }
    if let Some(p) = &a.save_script {
        std::fs::write(p, serde_json::to_string_pretty(&ops).expect("plain data"))
            .map_err(|e| format!("{}: {e}", p.display()))?;
        println!("saved to {}", p.display());
    }
    println!("\nreplay of the reduced script:");
    let r = run_one(target, a, Source::Script(ops), "reduced", false, true);
    common::print_violations(&r.violations);
    Ok(true)
}

fn main() {
    common::main(
        "fmi2-fuzz",
        USAGE,
        parse,
        |a: &Args| campaign::prepare(&a.fmu),
        run,
    )
}

fn run(a: &Args, target: &Target) -> i32 {
    let runner = Fmi2Runner {
        target,
        cfg: &a.x.cfg,
    };
    if let Some(p) = &a.script {
        return common::run_script(&runner, a, "fmi2-fuzz", p);
    }
    if let Some(seed) = a.replay {
        if a.x.reduce {
            return match reduce(target, a, seed) {
                Ok(found) => i32::from(found),
                Err(e) => {
                    eprintln!("fmi2-fuzz: {e}");
                    2
                }
            };
        }
        return common::replay(&runner, a, seed);
    }
    common::campaign(
        &runner,
        a,
        "fmi2-fuzz",
        &target.md.model_name,
        &target.md.guid,
        "fmi2",
        |label| replay_command(label, a.calls),
    )
}
