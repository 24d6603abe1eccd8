//! The version-neutral command line of the fuzzers (`fmi2-fuzz`, `fmi3-fuzz`): the common
//! arguments, the script and replay modes, the campaign over a range of seeds and its summary.
//! Each binary adds its own arguments (through the `extra` callback of [`parse_cli`]), its
//! [`Runner`] and its FMI version's status names and replay command.

use std::path::PathBuf;
use std::time::Instant;

use crate::campaign::{run_many_with, Limits, Runner, SeqResult, Source, Totals};
use crate::exec::Violation;

/// The arguments both fuzzers take; `x` holds the fuzzer's own (its `Config` among them).
pub struct Cli<X> {
    pub fmu: PathBuf,
    pub seeds: (u64, u64),
    pub calls: usize,
    pub jobs: usize,
    pub limits: Limits,
    pub replay: Option<u64>,
    pub script: Option<PathBuf>,
    pub verbose: bool,
    pub save_script: Option<PathBuf>,
    pub json: Option<PathBuf>,
    pub x: X,
}

/// The default number of calls of a sequence (`--calls`).
pub const DEFAULT_CALLS: usize = 200;

/// A number argument (`what` names it in the error).
pub fn num(s: Option<String>, what: &str) -> Result<f64, String> {
    s.ok_or(format!("{what} needs a value"))?
        .parse::<f64>()
        .map_err(|e| format!("{what}: {e}"))
}

/// Parse the process arguments. An argument that is not a common one goes to `extra` (with the
/// remaining arguments, for its value), which returns whether it knew it. `Err("")` asks for
/// the usage text (`-h`/`--help`).
pub fn parse_cli<X: Default>(
    mut extra: impl FnMut(&str, &mut X, &mut dyn Iterator<Item = String>) -> Result<bool, String>,
) -> Result<Cli<X>, String> {
    let mut a = Cli {
        fmu: PathBuf::new(),
        seeds: (0, 100),
        calls: DEFAULT_CALLS,
        jobs: 2,
        limits: Limits::default(),
        replay: None,
        script: None,
        verbose: false,
        save_script: None,
        json: None,
        x: X::default(),
    };
    let mut it = std::env::args().skip(1);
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
            "--max-call-ms" => a.limits.max_call_ms = num(it.next(), "--max-call-ms")?,
            "--replay" => a.replay = Some(num(it.next(), "--replay")? as u64),
            "--script" => a.script = Some(it.next().ok_or("--script needs a file")?.into()),
            "--verbose" | "-v" => a.verbose = true,
            "--save-script" => {
                a.save_script = Some(it.next().ok_or("--save-script needs a file")?.into())
            }
            "--json" => a.json = Some(it.next().ok_or("--json needs a file")?.into()),
            "-h" | "--help" => return Err(String::new()),
            other => {
                if !extra(other, &mut a.x, &mut it)? {
                    return Err(format!("unknown argument {other}"));
                }
            }
        }
    }
    if a.fmu.as_os_str().is_empty() {
        return Err("--fmu is required".into());
    }
    Ok(a)
}

/// Print a sequence's violations, one line per kind:function (the first, with a count).
pub fn print_violations(vs: &[Violation]) {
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

/// Run one sequence (in a child, as every sequence) and return its result.
pub fn run_one<R: Runner, X>(
    runner: &R,
    a: &Cli<X>,
    src: Source<R::Op>,
    label: &str,
    record: bool,
    verbose: bool,
) -> SeqResult<R::Op> {
    let mut out = None;
    run_many_with(
        runner,
        &a.limits,
        &[(label.to_string(), src)],
        a.calls,
        record,
        verbose,
        1,
        |_, r| out = Some(r),
    );
    out.expect("one result")
}

/// `--script FILE`: run the saved script; the exit status (0: no violation, 1, 2: unreadable).
pub fn run_script<R: Runner, X>(runner: &R, a: &Cli<X>, name: &str, p: &std::path::Path) -> i32 {
    let ops: Vec<R::Op> = match std::fs::read_to_string(p)
        .map_err(|e| e.to_string())
        .and_then(|t| serde_json::from_str(&t).map_err(|e| e.to_string()))
    {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{name}: {}: {e}", p.display());
            return 2;
        }
    };
    let r = run_one(runner, a, Source::Script(ops), "script", false, a.verbose);
    println!("script {}: {} calls", p.display(), r.calls);
    print_violations(&r.violations);
    i32::from(!r.violations.is_empty())
}

/// `--replay SEED`: run the seed (saving its script with `--save-script`); the exit status.
pub fn replay<R: Runner, X>(runner: &R, a: &Cli<X>, seed: u64) -> i32 {
    let r = run_one(
        runner,
        a,
        Source::Seed(seed),
        &seed.to_string(),
        a.save_script.is_some(),
        a.verbose,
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
    i32::from(!r.violations.is_empty())
}

/// The campaign over `--seeds`: a header line (`name`, the FMU, `model` and `token`), the
/// sequences in `--jobs` children, the summary ([`print_summary`]) and `--json`; the exit
/// status (1 when a sequence failed).
pub fn campaign<R: Runner, X>(
    runner: &R,
    a: &Cli<X>,
    name: &str,
    model: &str,
    token: &str,
    fmi: &str,
    replay_command: impl Fn(&str) -> String,
) -> i32 {
    let (s0, s1) = a.seeds;
    let sources: Vec<(String, Source<R::Op>)> =
        (s0..s1).map(|s| (s.to_string(), Source::Seed(s))).collect();
    println!(
        "{name}: {} ({model} {token}), seeds {s0}..{s1}, up to {} calls each, {} jobs",
        a.fmu.display(),
        a.calls,
        a.jobs
    );
    let t0 = Instant::now();
    let mut totals = Totals::default();
    let mut all: Vec<SeqResult<R::Op>> = Vec::new();
    run_many_with(
        runner,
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
    print_summary(&totals, wall, fmi, replay_command);
    if let Some(p) = &a.json {
        let _ = std::fs::write(p, serde_json::to_string(&all).expect("plain data"));
    }
    i32::from(totals.failed())
}

/// The campaign summary: counts, returns by status (`fmi` is the prefix of the status names,
/// `fmi2`/`fmi3`), calls by function, violations by kind and kind:function, the failing seeds
/// with `replay_command(label)`.
pub fn print_summary(
    totals: &Totals,
    wall: f64,
    fmi: &str,
    replay_command: impl Fn(&str) -> String,
) {
    println!(
        "sequences {}, calls {} ({} operations skipped), wall {wall:.1} s",
        totals.sequences, totals.calls, totals.skipped
    );
    let b = totals.by_status;
    println!(
        "returns: {fmi}OK {}, {fmi}Warning {}, {fmi}Discard {}, {fmi}Error {}, {fmi}Fatal {}, other {}",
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
        return;
    }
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
            "  seed {label}: {}   replay: {}",
            kinds.join(", "),
            replay_command(label)
        );
    }
}

/// What the oracle expects of a call.
#[derive(Debug, Clone)]
pub enum Expect {
    Any,
    /// Not OK/Warning (kind, reason).
    Fail(&'static str, String),
    /// Error or Fatal only.
    FailStrict(&'static str, String),
    /// Discard (the FMI 2.0 status queries).
    Discard(String),
    /// OK.
    Ok(&'static str, String),
}

impl Expect {
    /// No failure is required (any status, or OK).
    pub fn is_any(&self) -> bool {
        matches!(self, Expect::Any | Expect::Ok(..))
    }

    /// The violation (kind, reason) when `status` does not meet the expectation;
    /// `status_name` names the statuses of the FMI version.
    pub fn check(
        &self,
        status: u32,
        status_name: fn(u32) -> String,
    ) -> Option<(&'static str, String)> {
        let got = status_name(status);
        match self {
            Expect::Any => None,
            Expect::Fail(kind, why) => {
                (status <= 1).then(|| (*kind, format!("{got} but expected an error: {why}")))
            }
            Expect::FailStrict(kind, why) => (!(3..=4).contains(&status)).then(|| {
                (
                    *kind,
                    format!(
                        "{got} but expected {}/{}: {why}",
                        status_name(3),
                        status_name(4)
                    ),
                )
            }),
            Expect::Discard(why) => (status != 2).then(|| {
                (
                    "status-query-not-discard",
                    format!("{got} but expected {}: {why}", status_name(2)),
                )
            }),
            Expect::Ok(kind, why) => (status != 0).then(|| {
                (
                    *kind,
                    format!("{got} but expected {}: {why}", status_name(0)),
                )
            }),
        }
    }
}

/// Whether an event of probability `p` happens (the generators' draws).
pub fn chance(rng: &mut fastrand::Rng, p: f64) -> bool {
    rng.f64() < p
}

/// One of `xs`, uniformly.
pub fn pick<T: Clone>(rng: &mut fastrand::Rng, xs: &[T]) -> T {
    xs[rng.usize(..xs.len())].clone()
}

/// Weighted choice of an index.
pub fn weighted(rng: &mut fastrand::Rng, w: &[f64]) -> usize {
    let total: f64 = w.iter().sum();
    let mut x = rng.f64() * total;
    for (i, &wi) in w.iter().enumerate() {
        if x < wi {
            return i;
        }
        x -= wi;
    }
    w.len() - 1
}

/// One logger record as the checks of [`log_faults`] see it.
pub struct LogRecord<'a> {
    pub category: Option<&'a str>,
    /// The message text (for the reasons).
    pub text: &'a str,
    pub status: u32,
    /// The environment pointer the FMU passed back.
    pub env: usize,
}

/// The version's words and the calling context for [`log_faults`].
pub struct LogContext<'a> {
    /// The declared `<LogCategories>`.
    pub declared: &'a [String],
    /// What the status is of (`logger`, `logMessage`).
    pub callback: &'a str,
    /// The name of the environment argument (`componentEnvironment`, `instanceEnvironment`).
    pub env_name: &'a str,
    /// Whether the environment is checked (not for the instantiation, checked there).
    pub check_env: bool,
    /// The calling instance's environment, if any.
    pub own: Option<usize>,
    /// The environments of all live instances (for a call without an instance).
    pub envs: &'a [usize],
}

/// The faults (kind, reason) of one logger record, in the order they are reported: an
/// undeclared or NULL category, then `extra` (the version's own check of the message), an
/// invalid status and an environment that is not the calling instance's.
pub fn log_faults(
    m: &LogRecord,
    cx: &LogContext,
    extra: Option<(&'static str, String)>,
) -> Vec<(&'static str, String)> {
    let mut out = Vec::new();
    let text = m.text;
    match m.category {
        None => out.push(("log-null-category", format!("message {text:?}"))),
        Some(c) if !cx.declared.iter().any(|d| d == c) => out.push((
            "log-undeclared-category",
            format!("category {c:?}, message {text:?}"),
        )),
        _ => {}
    }
    out.extend(extra);
    if m.status > 4 {
        out.push((
            "log-invalid-status",
            format!("{} status {}", cx.callback, m.status),
        ));
    }
    if cx.check_env {
        let ok = match cx.own {
            Some(e) => m.env == e,
            None => cx.envs.contains(&m.env),
        };
        if !ok {
            out.push((
                "log-wrong-environment",
                format!("{} {:#x} is not the calling instance's", cx.env_name, m.env),
            ));
        }
    }
    out
}

/// Where an instance is, for [`state_rule`].
pub enum StateKind<'a> {
    /// After a call whose effect cannot be known: no expectation.
    Unknown,
    Fatal,
    /// The error state, entered by `cause` (function and call).
    Error(&'a str),
    /// Any other state, by its name.
    Other(String),
}

/// The state-machine rules of both fuzzers: a call is expected to fail (`allowed`: whether the
/// version's table allows `func` in the state); after Fatal only FreeInstance (Error or Fatal
/// required). `fmi` is the function prefix (`fmi2`, `fmi3`), `error_allowed` lists what the
/// error state allows (for the reason).
pub fn state_rule(
    func: &str,
    state: StateKind,
    allowed: bool,
    fmi: &str,
    error_allowed: &str,
) -> Option<Expect> {
    match state {
        StateKind::Unknown => None,
        StateKind::Fatal => Some(Expect::FailStrict(
            "accepted-in-fatal-state",
            format!("{func} after {fmi}Fatal (only {fmi}FreeInstance is allowed)"),
        )),
        StateKind::Error(cause) if !allowed => Some(Expect::Fail(
            "accepted-in-error-state",
            format!("{func} after {fmi}Error from {cause} (only {error_allowed} are allowed)"),
        )),
        StateKind::Other(name) if !allowed => Some(Expect::Fail(
            "accepted-illegal-state",
            format!("{func} is not allowed in state {name}"),
        )),
        _ => None,
    }
}

/// The `main` of a fuzzer (`name` in its messages): parse the arguments (on an error the
/// message and `usage`, exit status 2), unpack the FMU with `prepare` (exit status 2 on an
/// error), `run`, remove the unpacked FMU and exit with `run`'s status.
pub fn main<A, T>(
    name: &str,
    usage: &str,
    parse: impl FnOnce() -> Result<A, String>,
    prepare: impl FnOnce(&A) -> Result<(T, PathBuf), String>,
    run: impl FnOnce(&A, &T) -> i32,
) -> ! {
    let a = match parse() {
        Ok(a) => a,
        Err(e) => {
            if !e.is_empty() {
                eprintln!("{name}: {e}");
            }
            eprintln!("{usage}");
            std::process::exit(2);
        }
    };
    let (target, dir) = match prepare(&a) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("{name}: {e}");
            std::process::exit(2);
        }
    };
    let code = run(&a, &target);
    let _ = std::fs::remove_dir_all(&dir);
    std::process::exit(code);
}
