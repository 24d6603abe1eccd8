//! Sequences in forked children, the parent's watchdog, and campaign statistics.
//!
//! Each sequence runs in its own child process: the child dlopens the FMU binary, runs the
//! sequence, frees its instances, dlcloses the binary and writes one result line to a pipe.
//! Before and after every FMI call it writes a progress line (`P <call> <bound ms> <function>`,
//! `D`), so the parent knows which call is running and kills the child (SIGKILL) when that call
//! overruns its bound: a hang. A child killed by a signal, or exiting without its result line,
//! is a crash. The child's stderr (and, outside verbose mode, its stdout) goes to a second
//! pipe: anything the FMU prints there is a violation. The child's loop over the operations
//! ([`drive`], on a fuzzer's [`Executor`]) is shared by both fuzzers.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::api::Api;
use crate::exec::{Config, Exec, Violation};
use crate::gen::Gen;
use crate::md::ModelDescription;
use crate::ops::Op;

/// What a sequence runs (`O` is the operation type of the fuzzer: FMI 2.0 [`Op`] by default).
#[derive(Debug, Clone)]
pub enum Source<O = Op> {
    Seed(u64),
    Script(Vec<O>),
}

/// The result of one sequence.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound(serialize = "O: Serialize", deserialize = "O: DeserializeOwned"))]
pub struct SeqResult<O = Op> {
    pub label: String,
    pub calls: usize,
    pub ops: usize,
    pub skipped: usize,
    pub two_instances: bool,
    pub by_function: BTreeMap<String, u64>,
    pub by_status: [u64; 6],
    pub violations: Vec<Violation>,
    pub script: Option<Vec<O>>,
    pub wall_ms: f64,
}

impl<O> Default for SeqResult<O> {
    fn default() -> Self {
        Self {
            label: String::new(),
            calls: 0,
            ops: 0,
            skipped: 0,
            two_instances: false,
            by_function: BTreeMap::new(),
            by_status: [0; 6],
            violations: Vec::new(),
            script: None,
            wall_ms: 0.0,
        }
    }
}

/// What runs one sequence in a forked child: the version-specific part of a fuzzer (the
/// campaign machinery here is version-neutral). The child reports progress on `progress_fd`
/// with the lines `P <call> <bound ms> <op> <function>` before and `D` after every FMI call,
/// and, when `record` is set, `O <operation as JSON>` before each operation.
pub trait Runner {
    type Op: Clone + Serialize + DeserializeOwned;
    fn run(
        &self,
        source: &Source<Self::Op>,
        max_calls: usize,
        record: bool,
        verbose: bool,
        progress_fd: Option<i32>,
    ) -> Result<SeqResult<Self::Op>, String>;
}

/// The FMI 2.0 runner: [`run_sequence`] with `cfg` (its `verbose` set per sequence).
pub struct Fmi2Runner<'a> {
    pub target: &'a Target,
    pub cfg: &'a Config,
}

impl Runner for Fmi2Runner<'_> {
    type Op = Op;
    fn run(
        &self,
        source: &Source,
        max_calls: usize,
        record: bool,
        verbose: bool,
        progress_fd: Option<i32>,
    ) -> Result<SeqResult, String> {
        let mut cfg = self.cfg.clone();
        cfg.verbose = verbose;
        run_sequence(self.target, &cfg, source, max_calls, record, progress_fd)
    }
}

/// Everything a child needs.
#[derive(Clone)]
pub struct Target {
    pub so: PathBuf,
    pub md: ModelDescription,
    pub resource_uri: String,
    /// The names of the files in the FMU's resources directory (candidate String values: a
    /// model may take file names relative to it).
    pub resource_files: Vec<String>,
}

/// Run one sequence in this process (the child's body).
pub fn run_sequence(
    target: &Target,
    cfg: &Config,
    source: &Source,
    max_calls: usize,
    record: bool,
    progress_fd: Option<i32>,
) -> Result<SeqResult, String> {
    let lib = open_binary(&target.so)?;
    // SAFETY: the symbols are FMI 2.0 functions with the standard's types.
    let api: Api = unsafe { Api::resolve(&lib) }?;
    let mut ex = Exec::new(
        api,
        &target.md,
        cfg.clone(),
        target.resource_uri.clone(),
        progress_fd,
    );
    let mut g = match source {
        Source::Seed(seed) => {
            Some(Gen::new(*seed, &target.md).with_resource_files(&target.resource_files))
        }
        Source::Script(_) => None,
    };
    let two = g.as_ref().is_some_and(|g| g.two_instances());
    let res = drive(&mut ex, source, max_calls, record, progress_fd, two, |ex| {
        g.as_mut().expect("a seed").next(ex)
    });
    drop(ex);
    lib.close().map_err(|e| format!("dlclose: {e}"))?;
    Ok(res)
}

/// dlopen an FMU binary (RTLD_NOW | RTLD_LOCAL).
pub fn open_binary(so: &Path) -> Result<libloading::Library, String> {
    // SAFETY: loading an FMU binary runs its initializers; that is what is being tested.
    let lib =
        unsafe { libloading::os::unix::Library::open(Some(so), libc::RTLD_NOW | libc::RTLD_LOCAL) }
            .map_err(|e| format!("dlopen {}: {e}", so.display()))?;
    Ok(lib.into())
}

/// What the sequence loop ([`drive`]) needs of a fuzzer's executor.
pub trait Executor {
    type Op: Serialize;
    /// The FMI calls made so far.
    fn calls_made(&self) -> usize;
    /// Run one operation.
    fn run_op(&mut self, op: &Self::Op);
    /// Free what the sequence left (at its end).
    fn finish_sequence(&mut self);
    /// Take the statistics and violations: (skipped, by_function, by_status, violations).
    fn take_stats(&mut self) -> (usize, BTreeMap<String, u64>, [u64; 6], Vec<Violation>);
}

/// The child's sequence loop, shared by the fuzzers: the script's operations, or (a seed) those
/// of `next` until `max_calls` calls (at most 20 × `max_calls` operations), each streamed to
/// `progress_fd` first when `record` is set; then the executor's `finish_sequence`; the result
/// (`two`: the seed uses two instances).
pub fn drive<E: Executor>(
    ex: &mut E,
    source: &Source<E::Op>,
    max_calls: usize,
    record: bool,
    progress_fd: Option<i32>,
    two: bool,
    mut next: impl FnMut(&E) -> E::Op,
) -> SeqResult<E::Op> {
    let mut script = Vec::new();
    match source {
        Source::Seed(_) => {
            let mut iterations = 0;
            while ex.calls_made() < max_calls && iterations < max_calls * 20 {
                let op = next(ex);
                if record {
                    // Streamed before the call, so that the parent has the script even when
                    // the call crashes or hangs.
                    if let Some(fd) = progress_fd {
                        let line =
                            format!("O {}\n", serde_json::to_string(&op).expect("plain data"));
                        write_all(fd, line.as_bytes());
                    }
                }
                ex.run_op(&op);
                if record {
                    script.push(op);
                }
                iterations += 1;
            }
        }
        Source::Script(ops) => {
            for op in ops {
                ex.run_op(op);
            }
        }
    }
    ex.finish_sequence();
    let calls = ex.calls_made();
    let (skipped, by_function, by_status, violations) = ex.take_stats();
    SeqResult {
        label: String::new(),
        calls,
        ops: match source {
            Source::Seed(_) => script.len(),
            Source::Script(s) => s.len(),
        },
        skipped,
        two_instances: two,
        by_function,
        by_status,
        violations,
        script: record.then_some(script),
        wall_ms: 0.0,
    }
}

/// Implement [`Executor`] for a fuzzer's `Exec` (its `calls`, `run`, `finish` and statistics
/// fields).
macro_rules! impl_executor {
    ($exec:ty, $op:ty) => {
        impl $crate::campaign::Executor for $exec {
            type Op = $op;
            fn calls_made(&self) -> usize {
                self.calls
            }
            fn run_op(&mut self, op: &$op) {
                self.run(op);
            }
            fn finish_sequence(&mut self) {
                self.finish();
            }
            fn take_stats(
                &mut self,
            ) -> (
                usize,
                std::collections::BTreeMap<String, u64>,
                [u64; 6],
                Vec<$crate::exec::Violation>,
            ) {
                (
                    self.skipped,
                    std::mem::take(&mut self.by_function),
                    self.by_status,
                    std::mem::take(&mut self.violations),
                )
            }
        }
    };
}
pub(crate) use impl_executor;

impl_executor!(Exec<'_>, Op);

/// Watchdog settings of the parent.
#[derive(Debug, Clone)]
pub struct Limits {
    /// A call is killed when it runs past 2 x its bound + 1 s, at most this long (ms).
    pub max_call_ms: f64,
    /// Between calls (the fuzzer's own work), ms.
    pub between_calls_ms: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_call_ms: 120_000.0,
            between_calls_ms: 20_000.0,
        }
    }
}

struct Child<O> {
    pid: libc::pid_t,
    label: String,
    res_fd: i32,
    cap_fd: i32,
    res_buf: Vec<u8>,
    cap_buf: Vec<u8>,
    res_eof: bool,
    cap_eof: bool,
    deadline: Instant,
    in_call: Option<(usize, String, u64, usize)>,
    ops: Vec<O>,
    killed: Option<String>,
    started: Instant,
    result: Option<SeqResult<O>>,
    harness_error: Option<String>,
}

fn pipe() -> (i32, i32) {
    let mut fds = [0i32; 2];
    // SAFETY: `fds` has room for two descriptors.
    let r = unsafe { libc::pipe2(fds.as_mut_ptr(), libc::O_CLOEXEC) };
    assert_eq!(r, 0, "pipe2 failed");
    (fds[0], fds[1])
}

/// Write all of `b` to `fd` (a pipe; errors end the write).
pub fn write_all(fd: i32, b: &[u8]) {
    let mut off = 0;
    while off < b.len() {
        // SAFETY: writing from a live slice.
        let n = unsafe { libc::write(fd, b[off..].as_ptr().cast(), b.len() - off) };
        if n <= 0 {
            return;
        }
        off += n as usize;
    }
}

/// Fork a child that runs `source`; returns its bookkeeping.
fn spawn<R: Runner>(
    runner: &R,
    source: &Source<R::Op>,
    label: String,
    max_calls: usize,
    record: bool,
    verbose: bool,
    limits: &Limits,
) -> Child<R::Op> {
    let (res_r, res_w) = pipe();
    let (cap_r, cap_w) = pipe();
    let _ = std::io::stdout().flush();
    // SAFETY: the parent is single-threaded; the child only uses its own copies.
    let pid = unsafe { libc::fork() };
    assert!(pid >= 0, "fork failed");
    if pid == 0 {
        // Child.
        unsafe {
            libc::close(res_r);
            libc::close(cap_r);
            libc::dup2(cap_w, 2);
            if !verbose {
                libc::dup2(cap_w, 1);
            }
        }
        std::panic::set_hook(Box::new(move |info| {
            let msg = format!("H {}\n", info.to_string().replace('\n', " "));
            write_all(res_w, msg.as_bytes());
            unsafe { libc::_exit(3) };
        }));
        let line = match runner.run(source, max_calls, record, verbose, Some(res_w)) {
            Ok(r) => format!("R {}\n", serde_json::to_string(&r).expect("plain data")),
            Err(e) => format!("E {}\n", e.replace('\n', " ")),
        };
        let _ = std::io::stdout().flush();
        write_all(res_w, line.as_bytes());
        unsafe { libc::_exit(0) };
    }
    unsafe {
        libc::close(res_w);
        libc::close(cap_w);
    }
    Child {
        pid,
        label,
        res_fd: res_r,
        cap_fd: cap_r,
        res_buf: Vec::new(),
        cap_buf: Vec::new(),
        res_eof: false,
        cap_eof: false,
        deadline: Instant::now() + Duration::from_secs_f64(limits.between_calls_ms / 1e3),
        in_call: None,
        ops: Vec::new(),
        killed: None,
        started: Instant::now(),
        result: None,
        harness_error: None,
    }
}

fn read_some(fd: i32, buf: &mut Vec<u8>) -> bool {
    let mut tmp = [0u8; 65536];
    // SAFETY: reading into a live buffer.
    let n = unsafe { libc::read(fd, tmp.as_mut_ptr().cast(), tmp.len()) };
    if n <= 0 {
        return false;
    }
    buf.extend_from_slice(&tmp[..n as usize]);
    true
}

impl<O: Clone + Serialize + DeserializeOwned> Child<O> {
    fn handle_lines(&mut self, limits: &Limits) {
        while let Some(nl) = self.res_buf.iter().position(|&b| b == b'\n') {
            let line: Vec<u8> = self.res_buf.drain(..=nl).collect();
            let line = String::from_utf8_lossy(&line[..line.len() - 1]).into_owned();
            let (tag, rest) = line.split_at(1.min(line.len()));
            let rest = rest.trim_start();
            match tag {
                "P" => {
                    let mut it = rest.splitn(4, ' ');
                    let idx = it.next().and_then(|s| s.parse().ok()).unwrap_or(0);
                    let bound: u64 = it.next().and_then(|s| s.parse().ok()).unwrap_or(0);
                    let op = it.next().and_then(|s| s.parse().ok()).unwrap_or(usize::MAX);
                    let f = it.next().unwrap_or("?").to_string();
                    let allow = (2.0 * bound as f64 + 1000.0).min(limits.max_call_ms);
                    self.deadline = Instant::now() + Duration::from_secs_f64(allow / 1e3);
                    self.in_call = Some((idx, f, bound, op));
                }
                "D" => {
                    self.in_call = None;
                    self.deadline =
                        Instant::now() + Duration::from_secs_f64(limits.between_calls_ms / 1e3);
                }
                "O" => {
                    if let Ok(op) = serde_json::from_str::<O>(rest) {
                        self.ops.push(op);
                    }
                }
                "R" => match serde_json::from_str::<SeqResult<O>>(rest) {
                    Ok(r) => self.result = Some(r),
                    Err(e) => self.harness_error = Some(format!("unreadable result: {e}")),
                },
                "E" | "H" => self.harness_error = Some(rest.to_string()),
                _ => {}
            }
        }
    }

    /// Wait for the child and turn everything into a result.
    fn finish(mut self) -> SeqResult<O> {
        let mut status = 0;
        // SAFETY: waiting for our own child.
        unsafe {
            libc::waitpid(self.pid, &mut status, 0);
            libc::close(self.res_fd);
            libc::close(self.cap_fd);
        }
        let wall_ms = self.started.elapsed().as_secs_f64() * 1e3;
        let had_result = self.result.is_some();
        let mut r = self.result.take().unwrap_or_default();
        r.label = self.label.clone();
        r.wall_ms = wall_ms;
        if r.script.is_none() && !self.ops.is_empty() {
            r.script = Some(std::mem::take(&mut self.ops));
        }
        let (call, func, op) = match &self.in_call {
            Some((i, f, _, op)) => (*i, f.clone(), *op),
            None => (r.calls, "-".to_string(), usize::MAX),
        };
        let mut push = |kind: &str, function: &str, reason: String| {
            r.violations.push(Violation {
                kind: kind.into(),
                function: function.into(),
                call,
                op,
                reason,
            });
        };
        if let Some(why) = &self.killed {
            push("hang", &func, why.clone());
        } else if libc::WIFSIGNALED(status) {
            let sig = libc::WTERMSIG(status);
            // SAFETY: strsignal returns a static string.
            let name = unsafe { std::ffi::CStr::from_ptr(libc::strsignal(sig)) }
                .to_string_lossy()
                .into_owned();
            push(
                "crash",
                &func,
                format!("killed by signal {sig} ({name}) during call #{call} {func}"),
            );
        } else if let Some(e) = &self.harness_error {
            push("harness-error", &func, e.clone());
        } else if !had_result {
            let code = libc::WEXITSTATUS(status);
            push(
                "crash",
                &func,
                format!("exited with code {code} without a result (during call #{call} {func})"),
            );
        }
        if !self.cap_buf.is_empty() {
            let text = String::from_utf8_lossy(&self.cap_buf);
            let first: String = text.chars().take(400).collect();
            push(
                "fmu-printed-output",
                "-",
                format!("{} bytes on stdout/stderr: {first:?}", self.cap_buf.len()),
            );
        }
        r
    }
}

/// Run FMI 2.0 sequences with up to `jobs` children at a time; `on_done` gets each result in
/// the order the sources were given.
#[allow(clippy::too_many_arguments)]
pub fn run_many(
    target: &Target,
    cfg: &Config,
    limits: &Limits,
    sources: &[(String, Source)],
    max_calls: usize,
    record: bool,
    verbose: bool,
    jobs: usize,
    on_done: impl FnMut(usize, SeqResult),
) {
    run_many_with(
        &Fmi2Runner { target, cfg },
        limits,
        sources,
        max_calls,
        record,
        verbose,
        jobs,
        on_done,
    )
}

/// Run sequences of any [`Runner`] with up to `jobs` children at a time; `on_done` gets each
/// result in the order the sources were given.
#[allow(clippy::too_many_arguments)]
pub fn run_many_with<R: Runner>(
    runner: &R,
    limits: &Limits,
    sources: &[(String, Source<R::Op>)],
    max_calls: usize,
    record: bool,
    verbose: bool,
    jobs: usize,
    mut on_done: impl FnMut(usize, SeqResult<R::Op>),
) {
    let mut next = 0;
    let mut running: Vec<(usize, Child<R::Op>)> = Vec::new();
    let mut done: BTreeMap<usize, SeqResult<R::Op>> = BTreeMap::new();
    let mut emitted = 0;
    while next < sources.len() || !running.is_empty() {
        while running.len() < jobs.max(1) && next < sources.len() {
            let (label, src) = &sources[next];
            running.push((
                next,
                spawn(
                    runner,
                    src,
                    label.clone(),
                    max_calls,
                    record,
                    verbose,
                    limits,
                ),
            ));
            next += 1;
        }
        let mut pfds: Vec<libc::pollfd> = Vec::new();
        for (_, c) in &running {
            if !c.res_eof {
                pfds.push(libc::pollfd {
                    fd: c.res_fd,
                    events: libc::POLLIN,
                    revents: 0,
                });
            }
            if !c.cap_eof {
                pfds.push(libc::pollfd {
                    fd: c.cap_fd,
                    events: libc::POLLIN,
                    revents: 0,
                });
            }
        }
        if !pfds.is_empty() {
            // SAFETY: polling a live array of descriptors.
            unsafe { libc::poll(pfds.as_mut_ptr(), pfds.len() as libc::nfds_t, 20) };
        }
        let now = Instant::now();
        for (_, c) in running.iter_mut() {
            for p in &pfds {
                if p.revents == 0 {
                    continue;
                }
                if p.fd == c.res_fd && !c.res_eof {
                    if !read_some(c.res_fd, &mut c.res_buf) {
                        c.res_eof = true;
                    }
                    c.handle_lines(limits);
                } else if p.fd == c.cap_fd && !c.cap_eof && !read_some(c.cap_fd, &mut c.cap_buf) {
                    c.cap_eof = true;
                }
            }
            if c.killed.is_none() && now > c.deadline && !c.res_eof {
                let why = match &c.in_call {
                    Some((i, f, b, _)) => format!(
                        "call #{i} {f} still running after {:.0} ms (its bound is {b} ms): killed",
                        (2.0 * *b as f64 + 1000.0).min(limits.max_call_ms)
                    ),
                    None => "no progress between calls: killed".to_string(),
                };
                // SAFETY: killing our own child.
                unsafe { libc::kill(c.pid, libc::SIGKILL) };
                c.killed = Some(why);
            }
        }
        let mut k = 0;
        while k < running.len() {
            if running[k].1.res_eof && running[k].1.cap_eof {
                let (i, c) = running.swap_remove(k);
                done.insert(i, c.finish());
            } else {
                k += 1;
            }
        }
        while let Some(r) = done.remove(&emitted) {
            on_done(emitted, r);
            emitted += 1;
        }
    }
}

/// Campaign totals.
#[derive(Debug, Default)]
pub struct Totals {
    pub sequences: usize,
    pub calls: usize,
    pub skipped: usize,
    pub by_function: BTreeMap<String, u64>,
    pub by_status: [u64; 6],
    /// key -> (number of sequences, first label, first violation)
    pub by_key: BTreeMap<String, (usize, String, Violation)>,
    pub hangs: usize,
    pub crashes: usize,
    pub failing: Vec<(String, Vec<Violation>)>,
}

impl Totals {
    pub fn add<O>(&mut self, r: &SeqResult<O>) {
        self.sequences += 1;
        self.calls += r.calls;
        self.skipped += r.skipped;
        for (f, n) in &r.by_function {
            *self.by_function.entry(f.clone()).or_default() += n;
        }
        for (a, b) in self.by_status.iter_mut().zip(r.by_status) {
            *a += b;
        }
        let mut firsts: Vec<Violation> = Vec::new();
        for v in &r.violations {
            if !firsts.iter().any(|f| f.key() == v.key()) {
                firsts.push(v.clone());
            }
        }
        for v in &firsts {
            let e = self
                .by_key
                .entry(v.key())
                .or_insert_with(|| (0, r.label.clone(), v.clone()));
            e.0 += 1;
            match v.kind.as_str() {
                "hang" => self.hangs += 1,
                "crash" => self.crashes += 1,
                _ => {}
            }
        }
        if !firsts.is_empty() {
            self.failing.push((r.label.clone(), firsts));
        }
    }

    pub fn failed(&self) -> bool {
        !self.by_key.is_empty()
    }
}

/// The names of the files in a directory (sorted; none if it cannot be read).
pub fn file_names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map(|d| {
            d.filter_map(|e| e.ok())
                .filter(|e| e.path().is_file())
                .filter_map(|e| e.file_name().into_string().ok())
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

/// Where the child gets its FMU: unpack once into a temporary directory.
pub fn prepare(fmu: &Path) -> Result<(Target, PathBuf), String> {
    let dir = crate::api::temp_dir("fmi2-fuzz");
    let (so, xml) = crate::api::unpack_fmu(fmu, &dir)?;
    let md = ModelDescription::parse(&xml)?;
    let res = dir.join("resources");
    let resource_uri = format!("file://{}", res.display()).replace(' ', "%20");
    let resource_files = file_names(&res);
    Ok((
        Target {
            so,
            md,
            resource_uri,
            resource_files,
        },
        dir,
    ))
}
