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

use std::path::PathBuf;
use std::time::Instant;

use hyperspin_fuzz::campaign::{self, Limits, SeqResult, Source, Totals};
use hyperspin_fuzz::exec::Violation;
use hyperspin_fuzz::fmi3::exec::Config;
use hyperspin_fuzz::fmi3::ops::Op;
use hyperspin_fuzz::fmi3::run::{self, Fmi3Runner, Target};

struct Args {
    fmu: PathBuf,
    seeds: (u64, u64),
    calls: usize,
    jobs: usize,
    cfg: Config,
    limits: Limits,
    replay: Option<u64>,
    script: Option<PathBuf>,
    verbose: bool,
    save_script: Option<PathBuf>,
    json: Option<PathBuf>,
}

const USAGE: &str = "usage: fmi3-fuzz --fmu FMU [--seeds A..B] [--calls N] [--jobs J] [--time-bound-ms MS] [--step-ms-per-s MS] [--max-call-ms MS] [--json FILE]
       fmi3-fuzz --fmu FMU --replay SEED [--verbose] [--calls N] [--save-script FILE]
       fmi3-fuzz --fmu FMU --script FILE [--verbose]";

const DEFAULT_CALLS: usize = 200;

fn parse() -> Result<Args, String> {
    let mut a = Args {
        fmu: PathBuf::new(),
        seeds: (0, 100),
        calls: DEFAULT_CALLS,
        jobs: 2,
        cfg: Config::default(),
        limits: Limits::default(),
        replay: None,
        script: None,
        verbose: false,
        save_script: None,
        json: None,
    };
    let mut it = std::env::args().skip(1);
    let num = |s: Option<String>, what: &str| -> Result<f64, String> {
        s.ok_or(format!("{what} needs a value"))?
            .parse::<f64>()
            .map_err(|e| format!("{what}: {e}"))
    };
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--fmu" => a.fmu = it.next().ok_or("--fmu needs a path")?.into(),
            "--seeds" => {
                let s = it.next().ok_or("--seeds needs A..B")?;
                let (x, y) = s
                    .split_once("..")
                    .ok_or("--seeds takes A..B (B exclusive)")?;
                a.seeds = (
                    x.parse().map_err(|e| format!("--seeds: {e}"))?,
                    y.parse().map_err(|e| format!("--seeds: {e}"))?,
                );
            }
            "--calls" => a.calls = num(it.next(), "--calls")? as usize,
            "--jobs" => a.jobs = num(it.next(), "--jobs")? as usize,
            "--time-bound-ms" => a.cfg.time_bound_ms = num(it.next(), "--time-bound-ms")?,
            "--step-ms-per-s" => a.cfg.step_ms_per_s = num(it.next(), "--step-ms-per-s")?,
            "--max-call-ms" => a.limits.max_call_ms = num(it.next(), "--max-call-ms")?,
            "--replay" => a.replay = Some(num(it.next(), "--replay")? as u64),
            "--script" => a.script = Some(it.next().ok_or("--script needs a file")?.into()),
            "--verbose" | "-v" => a.verbose = true,
            "--save-script" => {
                a.save_script = Some(it.next().ok_or("--save-script needs a file")?.into())
            }
            "--json" => a.json = Some(it.next().ok_or("--json needs a file")?.into()),
            "-h" | "--help" => return Err(String::new()),
            other => return Err(format!("unknown argument {other}")),
        }
    }
    if a.fmu.as_os_str().is_empty() {
        return Err("--fmu is required".into());
    }
    Ok(a)
}

fn print_violations(vs: &[Violation]) {
    let mut seen: Vec<String> = Vec::new();
    for v in vs {
        if seen.contains(&v.key()) {
            continue;
        }
        seen.push(v.key());
        let n = vs.iter().filter(|w| w.key() == v.key()).count();
        println!(
            "  {} at call #{}{}: {}{}",
            v.key(),
            v.call,
            if v.op == usize::MAX {
                String::new()
            } else {
                format!(" (op {})", v.op)
            },
            v.reason,
            if n > 1 {
                format!(" ({n} times)")
            } else {
                String::new()
            }
        );
    }
}

fn run_one(target: &Target, a: &Args, src: Source<Op>, label: &str, record: bool) -> SeqResult<Op> {
    let mut out = None;
    campaign::run_many_with(
        &Fmi3Runner {
            target,
            cfg: &a.cfg,
        },
        &a.limits,
        &[(label.to_string(), src)],
        a.calls,
        record,
        a.verbose,
        1,
        |_, r| out = Some(r),
    );
    out.expect("one result")
}

fn main() {
    let a = match parse() {
        Ok(a) => a,
        Err(e) => {
            if !e.is_empty() {
                eprintln!("fmi3-fuzz: {e}");
            }
            eprintln!("{USAGE}");
            std::process::exit(2);
        }
    };
    let (target, dir) = match run::prepare(&a.fmu) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("fmi3-fuzz: {e}");
            std::process::exit(2);
        }
    };
    let code = match run::check_binary(&target) {
        Ok(()) => run_all(&a, &target),
        Err(e) => {
            eprintln!("fmi3-fuzz: {e}");
            2
        }
    };
    let _ = std::fs::remove_dir_all(&dir);
    std::process::exit(code);
}

fn run_all(a: &Args, target: &Target) -> i32 {
    if let Some(p) = &a.script {
        let ops: Vec<Op> = match std::fs::read_to_string(p)
            .map_err(|e| e.to_string())
            .and_then(|t| serde_json::from_str(&t).map_err(|e| e.to_string()))
        {
            Ok(o) => o,
            Err(e) => {
                eprintln!("fmi3-fuzz: {}: {e}", p.display());
                return 2;
            }
        };
        let r = run_one(target, a, Source::Script(ops), "script", false);
        println!("script {}: {} calls", p.display(), r.calls);
        print_violations(&r.violations);
        return i32::from(!r.violations.is_empty());
    }
    if let Some(seed) = a.replay {
        let r = run_one(
            target,
            a,
            Source::Seed(seed),
            &seed.to_string(),
            a.save_script.is_some(),
        );
        if let (Some(p), Some(s)) = (&a.save_script, &r.script) {
            let _ = std::fs::write(p, serde_json::to_string_pretty(s).expect("plain data"));
        }
        println!(
            "seed {seed}: {} calls ({} instance{}), {:.0} ms, {} violation{}",
            r.calls,
            if r.two_instances { 2 } else { 1 },
            if r.two_instances { "s" } else { "" },
            r.wall_ms,
            r.violations.len(),
            if r.violations.len() == 1 { "" } else { "s" }
        );
        print_violations(&r.violations);
        return i32::from(!r.violations.is_empty());
    }

    let (s0, s1) = a.seeds;
    let sources: Vec<(String, Source<Op>)> =
        (s0..s1).map(|s| (s.to_string(), Source::Seed(s))).collect();
    println!(
        "fmi3-fuzz: {} ({} {}), seeds {s0}..{s1}, up to {} calls each, {} jobs",
        a.fmu.display(),
        target.md.model_name,
        target.md.instantiation_token,
        a.calls,
        a.jobs
    );
    let t0 = Instant::now();
    let mut totals = Totals::default();
    let mut all: Vec<SeqResult<Op>> = Vec::new();
    campaign::run_many_with(
        &Fmi3Runner {
            target,
            cfg: &a.cfg,
        },
        &a.limits,
        &sources,
        a.calls,
        false,
        false,
        a.jobs,
        |_, r| {
            totals.add(&r);
            if a.json.is_some() {
                all.push(r);
            }
        },
    );
    let wall = t0.elapsed().as_secs_f64();
    println!(
        "sequences {}, calls {} ({} operations skipped), wall {wall:.1} s",
        totals.sequences, totals.calls, totals.skipped
    );
    let b = totals.by_status;
    println!(
        "returns: fmi3OK {}, fmi3Warning {}, fmi3Discard {}, fmi3Error {}, fmi3Fatal {}, other {}",
        b[0], b[1], b[2], b[3], b[4], b[5]
    );
    println!("calls by function:");
    let mut line = String::new();
    for (f, n) in &totals.by_function {
        let item = format!("{f} {n}");
        if line.len() + item.len() > 100 {
            println!("  {line}");
            line.clear();
        }
        if !line.is_empty() {
            line.push_str(", ");
        }
        line.push_str(&item);
    }
    if !line.is_empty() {
        println!("  {line}");
    }
    println!("hangs {}, crashes {}", totals.hangs, totals.crashes);
    if totals.by_key.is_empty() {
        println!("no violations");
    } else {
        let mut kinds: std::collections::BTreeMap<&str, usize> = Default::default();
        for (_, vs) in &totals.failing {
            let mut seen: Vec<&str> = Vec::new();
            for v in vs {
                if !seen.contains(&v.kind.as_str()) {
                    seen.push(v.kind.as_str());
                    *kinds.entry(v.kind.as_str()).or_default() += 1;
                }
            }
        }
        let list: Vec<String> = kinds.iter().map(|(k, n)| format!("{k} {n}")).collect();
        println!("violations by kind (sequences): {}", list.join(", "));
        println!("violations by kind:function (sequences, first):");
        for (k, (n, label, v)) in &totals.by_key {
            println!(
                "  {k}: {n} sequence{} — seed {label} call #{}: {}",
                if *n == 1 { "" } else { "s" },
                v.call,
                v.reason
            );
        }
        println!("failing seeds ({}):", totals.failing.len());
        for (label, vs) in &totals.failing {
            let kinds: Vec<String> = vs
                .iter()
                .map(|v| format!("{} @#{}", v.key(), v.call))
                .collect();
            println!(
                "  seed {label}: {}   replay: fmi3-fuzz --fmu {} --replay {label}{} --verbose",
                kinds.join(", "),
                a.fmu.display(),
                if a.calls == DEFAULT_CALLS {
                    String::new()
                } else {
                    format!(" --calls {}", a.calls)
                }
            );
        }
    }
    if let Some(p) = &a.json {
        let _ = std::fs::write(p, serde_json::to_string(&all).expect("plain data"));
    }
    i32::from(totals.failed())
}
