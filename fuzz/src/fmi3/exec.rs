//! The FMI 3.0 executor: makes the FMI call(s) of each [`Op`], keeps a model of the FMI 3.0
//! Co-Simulation state machine per instance, and checks every call against the oracle (see
//! [`crate::fmi3`] for the rules).

use std::collections::BTreeMap;
use std::ffi::{c_char, CStr, CString};
use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::api::{self, sys::*, Api, LogMsg};
use super::md::{ModelDescription, VarType};
use super::ops::*;
use crate::common::{log_faults, state_rule, Expect, LogContext, LogRecord, StateKind};
pub use crate::exec::Violation;

/// The modeled FMI 3.0 CS states. `StepTerminated` is Step Mode after fmi3DoStep returned
/// `terminateSimulation = true` (only fmi3Terminate, the getters, the FMU-state functions and
/// fmi3Reset remain: the FMU documents that it refuses further steps and sets). Unknown: after
/// a call whose effect the model cannot know (an accepted corrupted FMU state).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum MState {
    Instantiated,
    InitializationMode,
    StepMode,
    StepTerminated,
    Terminated,
    Error,
    Fatal,
    Unknown,
}

/// Oracle settings.
#[derive(Debug, Clone)]
pub struct Config {
    /// Time bound of every call, ms.
    pub time_bound_ms: f64,
    /// Extra time bound of fmi3DoStep per simulated second, ms.
    pub step_ms_per_s: f64,
    /// Print every call, its arguments, return and the log messages.
    pub verbose: bool,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            time_bound_ms: 5000.0,
            step_ms_per_s: 20_000.0,
            verbose: false,
        }
    }
}

/// The FMI 3.0 CS calling-sequence table of the functions this FMU provides (states in which a
/// function may be called). After fmi3Error (the Error state) FMI 3.0 allows fmi3Reset,
/// fmi3FreeInstance and fmi3SetFMUState; the gets (diagnostics), fmi3SetDebugLogging and the
/// other FMU-state functions are tolerated there as in FMI 2.0.
pub fn allowed(func: &str, s: MState) -> bool {
    use MState::*;
    match func {
        "fmi3SetDebugLogging"
        | "fmi3Reset"
        | "fmi3GetFMUState"
        | "fmi3SetFMUState"
        | "fmi3FreeFMUState"
        | "fmi3SerializedFMUStateSize"
        | "fmi3SerializeFMUState"
        | "fmi3DeserializeFMUState" => s != Fatal,
        "fmi3EnterInitializationMode" => s == Instantiated,
        "fmi3ExitInitializationMode" => s == InitializationMode,
        "fmi3Terminate" => matches!(s, StepMode | StepTerminated),
        "fmi3DoStep" => s == StepMode,
        f if f.starts_with("fmi3Get") => matches!(
            s,
            InitializationMode | StepMode | StepTerminated | Terminated | Error
        ),
        f if f.starts_with("fmi3Set") => matches!(s, Instantiated | InitializationMode | StepMode),
        _ => false,
    }
}

#[derive(Debug, Clone, PartialEq)]
struct Meta {
    state: MState,
    t: Option<f64>,
    start: f64,
    stop: Option<f64>,
    strings: Option<BTreeMap<u32, String>>,
    /// Status and bits of every Float64 when the state was taken (if they could be read).
    values: Option<(u32, Vec<u64>)>,
}

struct Inst {
    comp: fmi3Instance,
    env: usize,
    has_logger: bool,
    early_return_allowed: bool,
    state: MState,
    pre_error: Option<MState>,
    error_cause: String,
    start: f64,
    stop: Option<f64>,
    t: Option<f64>,
    touched: bool,
    probe: Option<(u32, Vec<u64>)>,
    generation: u64,
    /// The String values the instance must return (None: unknown).
    strings: Option<BTreeMap<u32, String>>,
}

impl Inst {
    fn meta(&self) -> Meta {
        Meta {
            state: self.state,
            t: self.t,
            start: self.start,
            stop: self.stop,
            strings: self.strings.clone(),
            values: None,
        }
    }
}

struct StateHandle {
    /// Boxed so that its address stays put for `fmi3FMUState*` arguments.
    ptr: Box<fmi3FMUState>,
    alive: bool,
    owner: (usize, u64),
    meta: Option<Meta>,
    size: Option<usize>,
}

struct Blob {
    bytes: Vec<u8>,
    meta: Option<Meta>,
}

/// A view of an instance for the generator.
#[derive(Debug, Clone, Copy)]
pub struct InstView {
    pub state: MState,
    pub t: Option<f64>,
    pub stop: Option<f64>,
    pub probing: bool,
}

/// The executor of one sequence.
pub struct Exec<'a> {
    api: Api,
    md: &'a ModelDescription,
    cfg: Config,
    resource_path: String,
    slots: [Option<Inst>; 2],
    handles: Vec<StateHandle>,
    blobs: Vec<Blob>,
    next_env: usize,
    generation: u64,
    progress_fd: Option<i32>,
    op_index: usize,
    pub calls: usize,
    pub by_function: BTreeMap<String, u64>,
    /// Returns by status code 0..=4, and 5 for anything else.
    pub by_status: [u64; 6],
    pub violations: Vec<Violation>,
    pub skipped: usize,
}

fn fmt_f(x: f64) -> String {
    if x.is_finite() && x != 0.0 && (x.abs() >= 1e6 || x.abs() < 1e-4) {
        format!("{x:e}")
    } else {
        format!("{x:?}")
    }
}

/// A string argument kept alive for a call.
struct CArg(Option<CString>);

impl CArg {
    fn new(s: &Str) -> Self {
        match s {
            Str::Null => CArg(None),
            Str::Text(t) => CArg(Some(
                CString::new(t.replace('\0', " ")).expect("NULs replaced"),
            )),
            Str::Bytes(b) => {
                let b: Vec<u8> = b.iter().copied().filter(|&c| c != 0).collect();
                CArg(Some(CString::new(b).expect("NULs removed")))
            }
        }
    }
    fn ptr(&self) -> *const c_char {
        self.0.as_ref().map_or(std::ptr::null(), |c| c.as_ptr())
    }
}

fn str_desc(s: &Str) -> String {
    match s {
        Str::Null => "NULL".into(),
        Str::Text(t) if t.len() > 60 => format!("<{} bytes of text>", t.len()),
        Str::Text(t) => format!("{t:?}"),
        Str::Bytes(b) => format!("<bytes {b:02x?}>"),
    }
}

/// A string value that fmi3SetString cannot accept (NULL, or not UTF-8).
fn bad_string(s: &Str) -> Option<&'static str> {
    match s {
        Str::Null => Some("a NULL fmi3String"),
        Str::Bytes(b) => {
            let b: Vec<u8> = b.iter().copied().filter(|&c| c != 0).collect();
            std::str::from_utf8(&b)
                .is_err()
                .then_some("bytes that are not UTF-8")
        }
        Str::Text(_) => None,
    }
}

/// The text a string argument stands for (NULs as CArg passes it).
fn str_text(s: &Str) -> Option<String> {
    match s {
        Str::Text(t) => Some(t.replace('\0', " ")),
        _ => None,
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Replace the k-th number (depth first) by a string; `k` counts down.
fn replace_number(v: &mut serde_json::Value, k: &mut usize) -> bool {
    match v {
        serde_json::Value::Number(_) => {
            if *k == 0 {
                *v = serde_json::Value::String("corrupt".into());
                return true;
            }
            *k -= 1;
            false
        }
        serde_json::Value::Array(a) => a.iter_mut().any(|x| replace_number(x, k)),
        serde_json::Value::Object(o) => o.values_mut().any(|x| replace_number(x, k)),
        _ => false,
    }
}

/// Apply a corruption to a serialized state; also returns whether the result may still be a
/// valid state (a case flip of a hex digit of the header's CRC field, which the FMU parses
/// case-insensitively).
pub fn corrupt(bytes: &[u8], c: &Corruption) -> (Vec<u8>, bool) {
    let nl = bytes.iter().position(|&b| b == b'\n');
    let mut out = bytes.to_vec();
    let mut may_be_valid = false;
    match c {
        Corruption::None => {}
        Corruption::Truncate(f) => {
            let n = ((bytes.len() as f64) * f.clamp(0.0, 1.0)) as usize;
            out.truncate(n.min(bytes.len().saturating_sub(1)));
        }
        Corruption::FlipHeader(pos, bit) => {
            let hl = nl.map_or(bytes.len(), |n| n + 1);
            if hl > 0 {
                let p = pos % hl;
                out[p] ^= 1 << (bit % 8);
                let last_field = bytes[..hl].iter().rposition(|&b| b == b' ');
                if bit % 8 == 5
                    && bytes[p].is_ascii_alphabetic()
                    && last_field.is_some_and(|s| p > s)
                {
                    may_be_valid = true;
                }
            }
        }
        Corruption::FlipBody(f, bit) => {
            let start = nl.map_or(0, |n| n + 1);
            if bytes.len() > start {
                let p = start + ((bytes.len() - start - 1) as f64 * f.clamp(0.0, 1.0)) as usize;
                out[p] ^= 1 << (bit % 8);
            }
        }
        Corruption::NumberToString(_) | Corruption::InvalidParameter if nl.is_some() => {
            let n = nl.expect("checked");
            if let Ok(mut v) = serde_json::from_slice::<serde_json::Value>(&bytes[n + 1..]) {
                if let Corruption::NumberToString(k) = c {
                    let mut k = *k;
                    replace_number(&mut v, &mut k);
                } else if let Some(m) = v.pointer_mut("/model/params/vehicle/mass_kg") {
                    *m = serde_json::json!(-1.0);
                }
                out.truncate(n + 1);
                out.extend(serde_json::to_vec(&v).expect("JSON"));
            }
        }
        Corruption::BogusModelState => {
            if let Some(n) = nl {
                if let Ok(mut v) = serde_json::from_slice::<serde_json::Value>(&bytes[n + 1..]) {
                    if let Some(m) = v.get_mut("model_state") {
                        *m = serde_json::json!("Bogus");
                    }
                    out.truncate(n + 1);
                    out.extend(serde_json::to_vec(&v).expect("JSON"));
                }
            }
        }
        Corruption::OtherModel => {
            if let Some(n) = nl {
                let header = String::from_utf8_lossy(&bytes[..n]).into_owned();
                let mut f: Vec<String> = header.split(' ').map(String::from).collect();
                if f.len() > 2 {
                    f[2] = format!("{}X", f[2]);
                }
                out = f.join(" ").into_bytes();
                out.extend_from_slice(&bytes[n..]);
            }
        }
        Corruption::Empty => out.clear(),
        _ => {}
    }
    (out, may_be_valid)
}

impl<'a> Exec<'a> {
    pub fn new(
        api: Api,
        md: &'a ModelDescription,
        cfg: Config,
        resource_path: String,
        progress_fd: Option<i32>,
    ) -> Self {
        Self {
            api,
            md,
            cfg,
            resource_path,
            slots: [None, None],
            handles: Vec::new(),
            blobs: Vec::new(),
            next_env: 0x1000,
            generation: 0,
            progress_fd,
            op_index: 0,
            calls: 0,
            by_function: BTreeMap::new(),
            by_status: [0; 6],
            violations: Vec::new(),
            skipped: 0,
        }
    }

    // ------------------------------------------------------------ views for the generator --

    pub fn view(&self, slot: Slot) -> Option<InstView> {
        let i = self.slots[slot.index()?].as_ref()?;
        Some(InstView {
            state: i.state,
            t: i.t,
            stop: i.stop,
            probing: i.probe.is_some(),
        })
    }

    pub fn live_handles(&self) -> usize {
        self.handles.iter().filter(|h| h.alive).count()
    }

    pub fn blob_count(&self) -> usize {
        self.blobs.len()
    }

    /// The k-th live handle of the instance in slot `s`.
    fn own_handle(&self, s: usize, k: usize) -> Option<usize> {
        let g = self.slots[s].as_ref()?.generation;
        let own: Vec<usize> = (0..self.handles.len())
            .filter(|&i| self.handles[i].alive && self.handles[i].owner == (s, g))
            .collect();
        (!own.is_empty()).then(|| own[k % own.len()])
    }

    // ----------------------------------------------------------------------- reporting --

    fn violation(&mut self, kind: &str, function: &str, reason: String) {
        let call = self.calls.saturating_sub(1);
        let v = Violation::new(kind, function, call, self.op_index, reason);
        v.record(&mut self.violations, self.cfg.verbose);
    }

    fn progress(&self, line: &str) {
        if let Some(fd) = self.progress_fd {
            crate::campaign::write_all(fd, line.as_bytes());
        }
    }

    /// Make one FMI call: progress, timing, log checks, the expectation, statistics.
    #[allow(clippy::too_many_arguments)]
    fn call(
        &mut self,
        function: &'static str,
        slot: Option<usize>,
        desc: String,
        bound_ms: f64,
        expect: Expect,
        counts: bool,
        f: impl FnOnce() -> u32,
    ) -> u32 {
        let idx = self.calls;
        self.calls += 1;
        *self.by_function.entry(function.to_string()).or_default() += 1;
        self.progress(&format!(
            "P {idx} {} {} {function}\n",
            bound_ms.ceil() as u64,
            self.op_index
        ));
        let _ = api::take_log();
        let t0 = Instant::now();
        let status = f();
        let ms = t0.elapsed().as_secs_f64() * 1e3;
        let log = api::take_log();
        self.progress("D\n");
        if counts {
            self.by_status[(status as usize).min(5)] += 1;
        }
        if self.cfg.verbose {
            let who = slot.map_or("-".to_string(), |s| ["A", "B"][s].to_string());
            let st = if counts {
                api::status_name(status)
            } else {
                "-".into()
            };
            println!(
                "#{idx} [op {}] {who} {function}({desc}) -> {st} ({ms:.2} ms)",
                self.op_index
            );
            for m in &log {
                println!(
                    "    log env={:#x} status={} category={:?}: {}",
                    m.env,
                    api::status_name(m.status),
                    m.category.as_deref().unwrap_or("<NULL>"),
                    m.message.as_deref().unwrap_or("<NULL>")
                );
            }
        }
        self.check_log(function, slot, &log);
        if counts && status > 4 {
            self.violation(
                "invalid-status",
                function,
                format!("returned status code {status}"),
            );
        }
        // A non-OK status must come with a log message of the instance (the FMU documents that
        // every non-OK status reaches the logger whatever fmi3SetDebugLogging said).
        if counts && (1..=4).contains(&status) {
            if let Some(inst) = slot.and_then(|s| self.slots[s].as_ref()) {
                if inst.has_logger && !log.iter().any(|m| m.env == inst.env) {
                    self.violation(
                        "silent-non-ok",
                        function,
                        format!(
                            "returned {} without calling logMessage",
                            api::status_name(status)
                        ),
                    );
                }
            }
        }
        if ms > bound_ms {
            self.violation(
                "slow-call",
                function,
                format!("took {ms:.0} ms, bound {bound_ms:.0} ms"),
            );
        }
        if let Some((kind, reason)) = expect.check(status, api::status_name) {
            self.violation(kind, function, reason);
        }
        status
    }

    fn check_log(&mut self, function: &'static str, slot: Option<usize>, log: &[LogMsg]) {
        let envs: Vec<usize> = self.slots.iter().flatten().map(|i| i.env).collect();
        let own = slot.and_then(|s| self.slots[s].as_ref()).map(|i| i.env);
        let md = self.md;
        let cx = LogContext {
            declared: &md.log_categories,
            callback: "logMessage",
            env_name: "instanceEnvironment",
            // The instantiation functions log with the environment they were given (checked
            // there).
            check_env: !function.starts_with("fmi3Instantiate"),
            own,
            envs: &envs,
        };
        for m in log {
            let rec = LogRecord {
                category: m.category.as_deref(),
                text: m.message.as_deref().unwrap_or_default(),
                status: m.status,
                env: m.env,
            };
            let null_message = m
                .message
                .is_none()
                .then(|| ("log-null-message", "a NULL message".to_string()));
            for (kind, reason) in log_faults(&rec, &cx, null_message) {
                self.violation(kind, function, reason);
            }
        }
    }

    // ---------------------------------------------------------------- state-model rules --

    fn state_expect(&self, func: &str, slot: Option<usize>) -> Option<Expect> {
        let inst = slot.and_then(|s| self.slots[s].as_ref())?;
        let kind = match inst.state {
            MState::Unknown => StateKind::Unknown,
            MState::Fatal => StateKind::Fatal,
            MState::Error => StateKind::Error(&inst.error_cause),
            s => StateKind::Other(format!("{s:?}")),
        };
        state_rule(
            func,
            kind,
            allowed(func, inst.state),
            "fmi3",
            "fmi3Reset, fmi3FreeInstance, the FMU-state functions and gets",
        )
    }

    /// The expectation of the call itself: a NULL instance, then the state.
    fn base_expect(&self, func: &str, s: Option<usize>) -> Option<Expect> {
        if s.is_none() {
            return Some(Expect::Fail(
                "accepted-null-instance",
                format!("{func} with a NULL fmi3Instance"),
            ));
        }
        self.state_expect(func, s)
    }

    /// Update the model after a call with an instance: error, fatal, and resynchronization
    /// when a call was accepted in the error state.
    fn after(&mut self, function: &str, slot: Option<usize>, status: u32) {
        let calls = self.calls;
        let Some(inst) = slot.and_then(|s| self.slots[s].as_mut()) else {
            return;
        };
        match status {
            3 if !matches!(inst.state, MState::Error | MState::Fatal) => {
                inst.pre_error = Some(inst.state);
                inst.error_cause = format!("{function} (call #{})", calls - 1);
                inst.state = MState::Error;
            }
            4 => inst.state = MState::Fatal,
            0 | 1 if inst.state == MState::Error && !allowed(function, MState::Error) => {
                inst.state = inst.pre_error.take().unwrap_or(MState::Unknown);
            }
            _ => {}
        }
    }

    fn slot_of(&mut self, slot: Slot) -> Option<usize> {
        let s = slot.index()?;
        let inst = self.slots[s].as_mut()?;
        inst.touched = true;
        Some(s)
    }

    fn comp(&self, s: Option<usize>) -> fmi3Instance {
        s.and_then(|s| self.slots[s].as_ref())
            .map_or(std::ptr::null_mut(), |i| i.comp)
    }

    fn state_of(&self, s: Option<usize>) -> Option<MState> {
        s.and_then(|s| self.slots[s].as_ref()).map(|i| i.state)
    }

    fn bound(&self) -> f64 {
        self.cfg.time_bound_ms
    }

    // ------------------------------------------------------------------------- the ops --

    /// Execute one operation; false if it was skipped (its symbolic arguments resolve to
    /// nothing, e.g. no live FMU state).
    pub fn run(&mut self, op: &Op) -> bool {
        let ran = self.run_inner(op);
        if !ran {
            self.skipped += 1;
        }
        self.op_index += 1;
        ran
    }

    fn run_inner(&mut self, op: &Op) -> bool {
        // Calls on an empty slot are skipped (a freed instance must never be passed).
        if let Some(sl) = op.slot() {
            if let Some(i) = sl.index() {
                let occupied = self.slots[i].is_some();
                let is_inst = matches!(op, Op::Instantiate { .. });
                if occupied == is_inst {
                    return false;
                }
            } else if matches!(
                op,
                Op::Instantiate { .. } | Op::ProbeStart { .. } | Op::ProbeCheck { .. }
            ) {
                return false;
            }
        }
        match op {
            Op::Instantiate { .. } => self.instantiate(op),
            Op::InstantiateOther { interface } => self.instantiate_other(*interface),
            Op::FreeInstance { slot } => {
                let s = slot.index();
                let c = self.comp(s);
                let f = self.api.free_instance;
                self.call(
                    "fmi3FreeInstance",
                    s,
                    String::new(),
                    self.bound(),
                    Expect::Any,
                    false,
                    // SAFETY: a live instance (or NULL), freed exactly once.
                    || unsafe {
                        f(c);
                        0
                    },
                );
                if let Some(s) = s {
                    if let Some(inst) = self.slots[s].take() {
                        for h in &mut self.handles {
                            if h.owner == (s, inst.generation) {
                                h.alive = false;
                            }
                        }
                    }
                }
            }
            Op::SetDebugLogging {
                slot,
                logging_on,
                categories,
                n,
            } => self.set_debug_logging(*slot, *logging_on, categories.as_ref(), *n),
            Op::EnterInitializationMode {
                slot,
                tolerance_defined,
                tolerance,
                start,
                stop_defined,
                stop,
            } => {
                let s = self.slot_of(*slot);
                let func = "fmi3EnterInitializationMode";
                let mut exp = self.base_expect(func, s);
                if exp.is_none() {
                    if !start.is_finite() {
                        exp = Some(Expect::Fail(
                            "accepted-bad-experiment",
                            format!("startTime = {start}"),
                        ));
                    } else if *stop_defined && !(stop.is_finite() && stop >= start) {
                        exp = Some(Expect::Fail(
                            "accepted-bad-experiment",
                            format!("stopTime = {stop} with startTime = {start}"),
                        ));
                    }
                }
                let c = self.comp(s);
                let f = self.api.enter_initialization_mode;
                let (td, tol, t0, sd, t1) =
                    (*tolerance_defined, *tolerance, *start, *stop_defined, *stop);
                let desc = format!(
                    "toleranceDefined={td}, tolerance={}, startTime={}, stopTimeDefined={sd}, stopTime={}",
                    fmt_f(tol),
                    fmt_f(t0),
                    fmt_f(t1)
                );
                // SAFETY: scalar arguments only.
                let st = self.call(
                    func,
                    s,
                    desc,
                    self.bound(),
                    exp.unwrap_or(Expect::Any),
                    true,
                    || unsafe { f(c, td, tol, t0, sd, t1) },
                );
                if st <= 1 {
                    if let Some(inst) = s.and_then(|i| self.slots[i].as_mut()) {
                        inst.state = MState::InitializationMode;
                        inst.start = t0;
                        inst.stop = sd.then_some(t1);
                        inst.t = Some(t0);
                    }
                }
                self.after(func, s, st);
            }
            Op::ExitInitializationMode { slot } => {
                let f = self.api.exit_initialization_mode;
                self.simple_call("fmi3ExitInitializationMode", *slot, f, |i| {
                    i.state = MState::StepMode;
                    i.t = Some(i.start);
                });
            }
            Op::Terminate { slot } => {
                let f = self.api.terminate;
                self.simple_call("fmi3Terminate", *slot, f, |i| i.state = MState::Terminated);
            }
            Op::Reset { slot } => {
                let f = self.api.reset;
                let starts = self.start_strings();
                self.simple_call("fmi3Reset", *slot, f, |i| {
                    i.state = MState::Instantiated;
                    i.start = 0.0;
                    i.stop = None;
                    i.t = Some(0.0);
                    i.strings = Some(starts);
                });
            }
            Op::Get {
                slot,
                ty,
                vrs,
                delta,
                null_vr,
                null_value,
            } => {
                let s = self.slot_of(*slot);
                self.get(s, *ty, vrs, *delta, *null_vr, *null_value);
            }
            Op::SetFloat64 {
                slot,
                vrs,
                values,
                null_vr,
                null_value,
            } => {
                let s = self.slot_of(*slot);
                let vals: Vec<f64> = vrs
                    .iter()
                    .chain(std::iter::repeat(&0))
                    .zip(values)
                    .map(|(&vr, &v)| self.resolve_real(vr, v))
                    .collect();
                let exp = self.set_expect(
                    "fmi3SetFloat64",
                    s,
                    &[VarType::Float64],
                    vrs,
                    vals.len(),
                    *null_vr,
                    *null_value,
                    |md, vr, k| {
                        let x = vals[k];
                        let v = md.var(VarType::Float64, vr)?;
                        if !x.is_finite() {
                            return Some(format!("{} = {x} is not finite", v.name));
                        }
                        if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) {
                            return Some(format!(
                                "{} = {x} is outside [{:?}, {:?}]",
                                v.name, v.min, v.max
                            ));
                        }
                        None
                    },
                );
                let desc = format!(
                    "vr={vrs:?}{}, values=[{}]",
                    nulls(*null_vr, *null_value),
                    vals.iter()
                        .map(|x| fmt_f(*x))
                        .collect::<Vec<_>>()
                        .join(", ")
                );
                let f = self.api.set_float64;
                let st = self.call_set(
                    "fmi3SetFloat64",
                    s,
                    desc,
                    exp,
                    f,
                    vrs,
                    *null_vr,
                    &vals,
                    *null_value,
                );
                self.after("fmi3SetFloat64", s, st);
            }
            Op::SetInt {
                slot,
                wide,
                vrs,
                values,
                null_vr,
                null_value,
            } => {
                let s = self.slot_of(*slot);
                let func = if *wide {
                    "fmi3SetInt64"
                } else {
                    "fmi3SetInt32"
                };
                let types: &[VarType] = if *wide {
                    &[VarType::Int64, VarType::Enumeration]
                } else {
                    &[VarType::Int32]
                };
                let md = self.md;
                let exp = self.set_expect(
                    func,
                    s,
                    types,
                    vrs,
                    values.len(),
                    *null_vr,
                    *null_value,
                    |md2, vr, k| {
                        let x = values[k];
                        let v = types.iter().find_map(|t| md2.var(*t, vr))?;
                        if v.ty == VarType::Enumeration {
                            if let Some(items) = md.items_of(v) {
                                if !items.contains(&x) {
                                    return Some(format!(
                                        "{} = {x} is not an item of {:?}",
                                        v.name, v.declared_type
                                    ));
                                }
                            }
                        }
                        let xf = x as f64;
                        if v.min.is_some_and(|m| xf < m) || v.max.is_some_and(|m| xf > m) {
                            return Some(format!(
                                "{} = {x} is outside [{:?}, {:?}]",
                                v.name, v.min, v.max
                            ));
                        }
                        None
                    },
                );
                let desc = format!(
                    "vr={vrs:?}{}, values={values:?}",
                    nulls(*null_vr, *null_value)
                );
                let st = if *wide {
                    let f = self.api.set_int64;
                    self.call_set(func, s, desc, exp, f, vrs, *null_vr, values, *null_value)
                } else {
                    let f = self.api.set_int32;
                    let v32: Vec<i32> = values.iter().map(|&x| x as i32).collect();
                    self.call_set(func, s, desc, exp, f, vrs, *null_vr, &v32, *null_value)
                };
                self.after(func, s, st);
            }
            Op::SetBoolean {
                slot,
                vrs,
                values,
                null_vr,
                null_value,
            } => {
                let s = self.slot_of(*slot);
                let exp = self.set_expect(
                    "fmi3SetBoolean",
                    s,
                    &[VarType::Boolean],
                    vrs,
                    values.len(),
                    *null_vr,
                    *null_value,
                    |_, _, _| None,
                );
                let desc = format!(
                    "vr={vrs:?}{}, values={values:?}",
                    nulls(*null_vr, *null_value)
                );
                let f = self.api.set_boolean;
                let st = self.call_set(
                    "fmi3SetBoolean",
                    s,
                    desc,
                    exp,
                    f,
                    vrs,
                    *null_vr,
                    values,
                    *null_value,
                );
                self.after("fmi3SetBoolean", s, st);
            }
            Op::SetString {
                slot,
                vrs,
                values,
                null_vr,
                null_value,
            } => self.set_string(*slot, vrs, values, *null_vr, *null_value),
            Op::SetOther {
                slot,
                ty,
                vrs,
                n_values,
            } => self.set_other(*slot, *ty, vrs, *n_values),
            Op::GetFmuState { slot, out } => self.get_fmu_state(*slot, *out),
            Op::SetFmuState { slot, handle } => return self.set_fmu_state(*slot, *handle),
            Op::FreeFmuState { slot, handle } => return self.free_fmu_state(*slot, *handle),
            Op::SerializedSize {
                slot,
                handle,
                null_size,
            } => return self.serialized_size(*slot, *handle, *null_size).is_some(),
            Op::Serialize {
                slot,
                handle,
                size,
                null_buffer,
            } => return self.serialize(*slot, *handle, *size, *null_buffer),
            Op::Deserialize {
                slot,
                blob,
                corruption,
                null_buffer,
                out,
            } => return self.deserialize(*slot, *blob, corruption, *null_buffer, *out),
            Op::DoStep {
                slot,
                tc,
                h,
                no_set_prior,
                null_out,
            } => self.do_step(*slot, *tc, *h, *no_set_prior, *null_out),
            Op::Unsupported { slot, func, n } => self.unsupported(*slot, *func, *n),
            Op::GetVersion => {
                let f = self.api.get_version;
                let mut v = None;
                // SAFETY: no arguments; the result is a static string.
                self.call(
                    "fmi3GetVersion",
                    None,
                    String::new(),
                    self.bound(),
                    Expect::Any,
                    false,
                    || unsafe {
                        let p = f();
                        v = (!p.is_null())
                            .then(|| CStr::from_ptr(p).to_string_lossy().into_owned());
                        0
                    },
                );
                if v.as_deref() != Some("3.0") {
                    self.violation(
                        "wrong-version",
                        "fmi3GetVersion",
                        format!("returned {v:?}, not \"3.0\""),
                    );
                }
            }
            Op::ProbeStart { slot } => {
                let s = slot.index().expect("checked");
                let r = self.read_all_float64(s);
                if let Some(inst) = self.slots[s].as_mut() {
                    inst.probe = r;
                    inst.touched = false;
                }
            }
            Op::ProbeCheck { slot } => {
                let s = slot.index().expect("checked");
                let Some(inst) = self.slots[s].as_ref() else {
                    return false;
                };
                let (Some(before), false) = (inst.probe.clone(), inst.touched) else {
                    return false;
                };
                if let Some(inst) = self.slots[s].as_mut() {
                    inst.probe = None;
                }
                if let Some(now) = self.read_all_float64(s) {
                    if now != before {
                        let changed = before.1.iter().zip(&now.1).filter(|(a, b)| a != b).count();
                        self.violation(
                            "instances-not-independent",
                            "fmi3GetFloat64",
                            format!(
                                "instance {} was not called, yet its Float64 values changed while the other instance ran (status {} -> {}, {changed} values differ)",
                                ["A", "B"][s],
                                api::status_name(before.0),
                                api::status_name(now.0)
                            ),
                        );
                    }
                }
            }
        }
        true
    }

    fn start_strings(&self) -> BTreeMap<u32, String> {
        self.md
            .vars_of(VarType::String)
            .map(|v| (v.vr, v.start.clone().unwrap_or_default()))
            .collect()
    }

    fn simple_call(
        &mut self,
        func: &'static str,
        slot: Slot,
        f: unsafe extern "C" fn(fmi3Instance) -> fmi3Status,
        on_ok: impl FnOnce(&mut Inst),
    ) {
        let s = self.slot_of(slot);
        let exp = self.base_expect(func, s).unwrap_or(Expect::Any);
        let c = self.comp(s);
        // SAFETY: `c` is this slot's live instance or NULL (both are what is tested).
        let st = self.call(func, s, String::new(), self.bound(), exp, true, || unsafe {
            f(c)
        });
        if st <= 1 {
            if let Some(inst) = s.and_then(|i| self.slots[i].as_mut()) {
                if inst.state != MState::Unknown || func == "fmi3Reset" {
                    on_ok(inst);
                }
            }
        }
        self.after(func, s, st);
    }

    fn set_debug_logging(&mut self, slot: Slot, on: bool, cats: Option<&Vec<Str>>, n: usize) {
        let func = "fmi3SetDebugLogging";
        let s = self.slot_of(slot);
        let mut exp = self.base_expect(func, s);
        let args: Vec<CArg> = cats
            .map(|c| c.iter().map(CArg::new).collect())
            .unwrap_or_default();
        let ptrs: Vec<*const c_char> = args.iter().map(|a| a.ptr()).collect();
        let n = if cats.is_some() { ptrs.len() } else { n };
        if exp.is_none() {
            if cats.is_none() && n > 0 {
                exp = Some(Expect::Fail(
                    "accepted-null-pointer",
                    format!("categories NULL with nCategories = {n}"),
                ));
            } else if let Some(c) = cats {
                if let Some(bad) = c.iter().find(|x| match x {
                    Str::Text(t) => !self.md.log_categories.contains(t),
                    _ => true,
                }) {
                    exp = Some(Expect::Fail(
                        "accepted-unknown-category",
                        format!(
                            "category {} is not declared (the FMU documents fmi3Error)",
                            str_desc(bad)
                        ),
                    ));
                }
            }
        }
        let desc = format!(
            "loggingOn={on}, nCategories={n}, categories={}",
            cats.map_or("NULL".into(), |c| c
                .iter()
                .map(str_desc)
                .collect::<Vec<_>>()
                .join(", "))
        );
        let c = self.comp(s);
        let f = self.api.set_debug_logging;
        let p = if cats.is_some() {
            ptrs.as_ptr()
        } else {
            std::ptr::null()
        };
        // SAFETY: the array holds n strings (or is NULL, which is tested).
        let st = self.call(
            func,
            s,
            desc,
            self.bound(),
            exp.unwrap_or(Expect::Any),
            true,
            || unsafe { f(c, on, n, p) },
        );
        self.after(func, s, st);
    }

    /// The number of values `vrs` hold for a function of `types` and the first reference that
    /// is no variable of those types.
    fn count_values(&self, types: &[VarType], vrs: &[u32]) -> (Option<usize>, Option<u32>) {
        let mut n = Some(0usize);
        for &vr in vrs {
            match types.iter().find_map(|t| self.md.var(*t, vr)) {
                Some(v) => n = n.and_then(|n| v.n_elements().map(|e| n + e)),
                None => return (None, Some(vr)),
            }
        }
        (n, None)
    }

    fn resolve_real(&self, vr: u32, v: RealVal) -> f64 {
        let var = self.md.var(VarType::Float64, vr);
        let start = var.and_then(|v| v.start_f64()).unwrap_or(0.0);
        let (min, max) = (var.and_then(|v| v.min), var.and_then(|v| v.max));
        let width = |x: f64| x.abs().max(1.0) * 1e-6;
        match v {
            RealVal::Num(x) => x,
            RealVal::Start => start,
            RealVal::Min => min.unwrap_or(-1e300),
            RealVal::Max => max.unwrap_or(1e300),
            RealVal::BelowMin => min.map_or(-1e308, |m| m - width(m)),
            RealVal::AboveMax => max.map_or(1e308, |m| m + width(m)),
            RealVal::InRange(f) => match (min, max) {
                (Some(a), Some(b)) => a + f * (b - a),
                (Some(a), None) => a + f * (start - a).abs().max(1.0),
                (None, Some(b)) => b - f * (b - start).abs().max(1.0),
                (None, None) => start * (0.5 + f),
            },
        }
    }

    /// The expectation of a set: the state, NULL arrays, unknown references, the counts, the
    /// per-variable rules and the values (`bad_value(md, vr, k)` names a bad k-th value).
    #[allow(clippy::too_many_arguments)]
    fn set_expect(
        &self,
        func: &'static str,
        s: Option<usize>,
        types: &[VarType],
        vrs: &[u32],
        nv: usize,
        null_vr: bool,
        null_value: bool,
        bad_value: impl Fn(&ModelDescription, u32, usize) -> Option<String>,
    ) -> Expect {
        if let Some(e) = self.base_expect(func, s) {
            return e;
        }
        let state = self.state_of(s).unwrap_or(MState::Unknown);
        if null_vr && !vrs.is_empty() {
            return Expect::Fail("accepted-null-pointer", "valueReferences NULL".into());
        }
        if null_value && nv > 0 {
            return Expect::Fail("accepted-null-pointer", "values NULL".into());
        }
        let (count, unknown) = self.count_values(types, vrs);
        if let Some(vr) = unknown {
            return Expect::Fail(
                "accepted-unknown-vr",
                format!("value reference {vr} is no {types:?} variable"),
            );
        }
        if let Some(c) = count {
            if c != nv {
                return Expect::Fail(
                    "accepted-wrong-nvalues",
                    format!("nValues = {nv} but the value references hold {c} values"),
                );
            }
        }
        for (k, &vr) in vrs.iter().enumerate() {
            let Some(v) = types.iter().find_map(|t| self.md.var(*t, vr)) else {
                continue;
            };
            if !v.settable() {
                return Expect::Fail(
                    "accepted-set-not-settable",
                    format!("{} is {} and cannot be set", v.name, v.causality),
                );
            }
            if state == MState::StepMode && !v.settable_in_step_mode() {
                return Expect::Fail(
                    "accepted-set-fixed-after-init",
                    format!(
                        "{} ({} {}) in Step Mode",
                        v.name, v.variability, v.causality
                    ),
                );
            }
            if v.variability == "constant" {
                return Expect::Fail(
                    "accepted-set-not-settable",
                    format!("{} is a constant", v.name),
                );
            }
            if k < nv {
                if let Some(why) = bad_value(self.md, vr, k) {
                    return Expect::Fail("accepted-bad-value", why);
                }
            }
        }
        Expect::Any
    }

    /// Call the setter `f` with `vrs` and `values` (each passed as NULL when its flag says so)
    /// under the expectation `exp`; the status.
    #[allow(clippy::too_many_arguments)]
    fn call_set<T>(
        &mut self,
        func: &'static str,
        s: Option<usize>,
        desc: String,
        exp: Expect,
        f: SetFn<T>,
        vrs: &[u32],
        null_vr: bool,
        values: &[T],
        null_value: bool,
    ) -> u32 {
        let c = self.comp(s);
        let vp = if null_vr {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let xp = if null_value {
            std::ptr::null()
        } else {
            values.as_ptr()
        };
        let (nvr, nv) = (vrs.len(), values.len());
        // SAFETY: the arrays hold nvr / nv elements (or are NULL, which is tested).
        self.call(func, s, desc, self.bound(), exp, true, || unsafe {
            f(c, vp, nvr, xp, nv)
        })
    }

    fn set_string(
        &mut self,
        slot: Slot,
        vrs: &[u32],
        values: &[Str],
        null_vr: bool,
        null_value: bool,
    ) {
        let func = "fmi3SetString";
        let s = self.slot_of(slot);
        let exp = self.set_expect(
            func,
            s,
            &[VarType::String],
            vrs,
            values.len(),
            null_vr,
            null_value,
            |_, _, k| bad_string(&values[k]).map(|w| format!("value[{k}] is {w}")),
        );
        let legal = exp.is_any();
        let args: Vec<CArg> = values.iter().map(CArg::new).collect();
        let ptrs: Vec<*const c_char> = args.iter().map(|a| a.ptr()).collect();
        let desc = format!(
            "vr={vrs:?}{}, values=[{}]",
            nulls(null_vr, null_value),
            values.iter().map(str_desc).collect::<Vec<_>>().join(", ")
        );
        let f = self.api.set_string;
        // Every element is NULL or NUL-terminated.
        let st = self.call_set(func, s, desc, exp, f, vrs, null_vr, &ptrs, null_value);
        if st <= 1 {
            if let Some(inst) = s.and_then(|i| self.slots[i].as_mut()) {
                match (legal, inst.strings.as_mut()) {
                    (true, Some(m)) => {
                        for (vr, v) in vrs.iter().zip(values) {
                            match str_text(v) {
                                Some(t) => {
                                    m.insert(*vr, t);
                                }
                                None => {
                                    m.remove(vr);
                                }
                            }
                        }
                    }
                    _ => inst.strings = None,
                }
            }
        }
        self.after(func, s, st);
    }

    fn set_other(&mut self, slot: Slot, ty: VarType, vrs: &[u32], nv: usize) {
        let func = set_function(ty);
        let s = self.slot_of(slot);
        let has_vars = self.md.vars_of(ty).next().is_some();
        let exp = match self.base_expect(func, s) {
            Some(e) if !vrs.is_empty() => e,
            _ if !vrs.is_empty() && !has_vars => Expect::Fail(
                "accepted-unknown-vr",
                format!("value reference {} of a type without variables", vrs[0]),
            ),
            _ if vrs.is_empty() && !has_vars && nv != 0 && ty != VarType::Clock => Expect::Fail(
                "accepted-wrong-nvalues",
                format!("nValues = {nv} with nValueReferences = 0"),
            ),
            _ => Expect::Any,
        };
        let desc = format!("vr={vrs:?}, nValues={nv} (zeros)");
        let c = self.comp(s);
        let nvr = vrs.len();
        let vp = vrs.as_ptr();
        let zeros = vec![0u64; nv.max(1) + 8];
        let z = zeros.as_ptr();
        let a = self.api;
        // SAFETY: the value buffer holds at least nv zeros of any of these types.
        let st = self.call(func, s, desc, self.bound(), exp, true, || unsafe {
            match ty {
                VarType::Float32 => (a.set_float32)(c, vp, nvr, z.cast(), nv),
                VarType::Int8 => (a.set_int8)(c, vp, nvr, z.cast(), nv),
                VarType::UInt8 => (a.set_uint8)(c, vp, nvr, z.cast(), nv),
                VarType::Int16 => (a.set_int16)(c, vp, nvr, z.cast(), nv),
                VarType::UInt16 => (a.set_uint16)(c, vp, nvr, z.cast(), nv),
                VarType::UInt32 => (a.set_uint32)(c, vp, nvr, z.cast(), nv),
                VarType::UInt64 => (a.set_uint64)(c, vp, nvr, z.cast(), nv),
                VarType::Clock => (a.set_clock)(c, vp, nvr, z.cast()),
                VarType::Binary => {
                    let sizes = vec![0usize; nv.max(1)];
                    let ptrs: Vec<*const u8> = vec![z.cast(); nv.max(1)];
                    (a.set_binary)(c, vp, nvr, sizes.as_ptr(), ptrs.as_ptr(), nv)
                }
                _ => (a.set_float32)(c, vp, nvr, z.cast(), nv),
            }
        });
        self.after(func, s, st);
    }

    fn get(
        &mut self,
        s: Option<usize>,
        ty: VarType,
        vrs: &[u32],
        delta: i64,
        null_vr: bool,
        null_value: bool,
    ) {
        let func = get_function(ty);
        let types: Vec<VarType> = match ty {
            VarType::Int64 | VarType::Enumeration => vec![VarType::Int64, VarType::Enumeration],
            t => vec![t],
        };
        let (count, unknown) = self.count_values(&types, vrs);
        let base = count.unwrap_or(vrs.len());
        let nv = if ty == VarType::Clock {
            vrs.len()
        } else {
            (base as i64 + delta).max(0) as usize
        };
        let has_vars = types.iter().any(|t| self.md.vars_of(*t).next().is_some());
        let mut exp = self.base_expect(func, s);
        // A type without variables and no value references: only nValues is checked (the
        // state is not: lenient, FMI 3.0 does not say whether an empty get is a call).
        let lenient = !has_vars && vrs.is_empty();
        if lenient {
            exp = (nv != 0 && ty != VarType::Clock && !null_value).then(|| {
                Expect::Fail(
                    "accepted-wrong-nvalues",
                    format!("nValues = {nv} with nValueReferences = 0"),
                )
            });
        }
        if exp.is_none() && !lenient {
            if null_vr && !vrs.is_empty() {
                exp = Some(Expect::Fail(
                    "accepted-null-pointer",
                    "valueReferences NULL".into(),
                ));
            } else if null_value && nv > 0 {
                exp = Some(Expect::Fail("accepted-null-pointer", "values NULL".into()));
            } else if let Some(vr) = unknown {
                exp = Some(Expect::Fail(
                    "accepted-unknown-vr",
                    format!("value reference {vr} is no {types:?} variable"),
                ));
            } else if count.is_some_and(|c| c != nv) {
                exp = Some(Expect::Fail(
                    "accepted-wrong-nvalues",
                    format!(
                        "nValues = {nv} but the value references hold {} values (arrays count their elements)",
                        count.unwrap_or(0)
                    ),
                ));
            }
        }
        let legal = exp.is_none();
        let exp = exp.unwrap_or(Expect::Any);
        let desc = format!("vr={vrs:?}{}, nValues={nv}", nulls(null_vr, null_value));
        let c = self.comp(s);
        let vp = if null_vr {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let nvr = vrs.len();
        let a = self.api;
        // A buffer with room beyond nValues, filled with a sentinel: writes past nValues are
        // found.
        let cap = nv.max(base) + 16;
        const SENT: u64 = 0x5a5a_5a5a_5a5a_5a5a;
        let mut buf = vec![SENT; cap];
        let mut strs: Vec<*const c_char> = vec![std::ptr::dangling::<c_char>(); cap];
        let mut sizes = vec![usize::MAX; cap];
        let mut bins: Vec<*const u8> = vec![std::ptr::null(); cap];
        let bp = if null_value {
            std::ptr::null_mut()
        } else {
            buf.as_mut_ptr()
        };
        let sp = if null_value {
            std::ptr::null_mut()
        } else {
            strs.as_mut_ptr()
        };
        let st = self.call(func, s, desc, self.bound(), exp, true, || unsafe {
            // SAFETY: every buffer holds at least nValues elements of the function's type.
            match ty {
                VarType::Float64 => (a.get_float64)(c, vp, nvr, bp.cast(), nv),
                VarType::Float32 => (a.get_float32)(c, vp, nvr, bp.cast(), nv),
                VarType::Int8 => (a.get_int8)(c, vp, nvr, bp.cast(), nv),
                VarType::UInt8 => (a.get_uint8)(c, vp, nvr, bp.cast(), nv),
                VarType::Int16 => (a.get_int16)(c, vp, nvr, bp.cast(), nv),
                VarType::UInt16 => (a.get_uint16)(c, vp, nvr, bp.cast(), nv),
                VarType::Int32 => (a.get_int32)(c, vp, nvr, bp.cast(), nv),
                VarType::UInt32 => (a.get_uint32)(c, vp, nvr, bp.cast(), nv),
                VarType::Int64 | VarType::Enumeration => (a.get_int64)(c, vp, nvr, bp.cast(), nv),
                VarType::UInt64 => (a.get_uint64)(c, vp, nvr, bp.cast(), nv),
                VarType::Boolean => (a.get_boolean)(c, vp, nvr, bp.cast(), nv),
                VarType::String => (a.get_string)(c, vp, nvr, sp, nv),
                VarType::Binary => {
                    (a.get_binary)(c, vp, nvr, sizes.as_mut_ptr(), bins.as_mut_ptr(), nv)
                }
                VarType::Clock => (a.get_clock)(c, vp, nvr, bp.cast()),
            }
        });
        // Writes past nValues (element size of the type).
        let elem = match ty {
            VarType::Float64 | VarType::Int64 | VarType::UInt64 | VarType::Enumeration => 8,
            VarType::Float32 | VarType::Int32 | VarType::UInt32 => 4,
            VarType::Int16 | VarType::UInt16 => 2,
            _ => 1,
        };
        if !null_value && !matches!(ty, VarType::String | VarType::Binary) {
            // SAFETY: viewing the u64 buffer as bytes.
            let bytes: &[u8] = unsafe { std::slice::from_raw_parts(buf.as_ptr().cast(), cap * 8) };
            if bytes[nv * elem..].iter().any(|&b| b != 0x5a) {
                self.violation(
                    "wrote-past-nvalues",
                    func,
                    format!("wrote beyond the {nv} values of the buffer"),
                );
            }
        }
        if ty == VarType::String
            && strs[nv..]
                .iter()
                .any(|&p| p != std::ptr::dangling::<c_char>())
        {
            self.violation(
                "wrote-past-nvalues",
                func,
                format!("wrote beyond the {nv} values of the buffer"),
            );
        }
        if st <= 1 && legal {
            match ty {
                VarType::Float64 => {
                    let v: Vec<f64> = buf[..nv].iter().map(|&b| f64::from_bits(b)).collect();
                    if let Some(k) = v.iter().position(|x| !x.is_finite()) {
                        self.violation(
                            "non-finite-value",
                            func,
                            format!("{} with value[{k}] = {}", api::status_name(st), v[k]),
                        );
                    }
                    self.check_time(s, vrs, &v);
                }
                VarType::Boolean => {
                    // SAFETY: viewing the buffer as bytes.
                    let b: &[u8] = unsafe { std::slice::from_raw_parts(buf.as_ptr().cast(), nv) };
                    if let Some(k) = b.iter().position(|&x| x > 1) {
                        self.violation(
                            "invalid-boolean",
                            func,
                            format!("value[{k}] = {} is neither false nor true", b[k]),
                        );
                    }
                }
                VarType::Int64 | VarType::Enumeration => {
                    for (k, &vr) in vrs.iter().enumerate() {
                        let x = buf[k] as i64;
                        if let Some(v) = self.md.var(VarType::Enumeration, vr) {
                            if let Some(items) = self.md.items_of(v) {
                                if !items.contains(&x) {
                                    let name = v.name.clone();
                                    self.violation(
                                        "enum-not-item",
                                        func,
                                        format!("{name} = {x} is not an item"),
                                    );
                                }
                            }
                        }
                    }
                }
                VarType::String => self.check_strings(s, vrs, &strs[..nv], st),
                _ => {}
            }
        }
        self.after(func, s, st);
    }

    /// The independent variable reads the FMU's time (as the model tracks it).
    fn check_time(&mut self, s: Option<usize>, vrs: &[u32], values: &[f64]) {
        let Some(t) = s
            .and_then(|i| self.slots[i].as_ref())
            .filter(|i| !matches!(i.state, MState::Unknown | MState::Error))
            .and_then(|i| i.t)
        else {
            return;
        };
        let mut k = 0;
        for &vr in vrs {
            let Some(v) = self.md.var(VarType::Float64, vr) else {
                return;
            };
            if v.causality == "independent" {
                if let Some(&x) = values.get(k) {
                    if (x - t).abs() > 1e-9 * t.abs().max(1.0) {
                        let name = v.name.clone();
                        self.violation(
                            "wrong-time",
                            "fmi3GetFloat64",
                            format!("{name} = {x}, but the FMU's time is {t} (the last lastSuccessfulTime or the start time)"),
                        );
                    }
                }
            }
            k += v.n_elements().unwrap_or(1);
        }
    }

    fn check_strings(&mut self, s: Option<usize>, vrs: &[u32], ptrs: &[*const c_char], st: u32) {
        let known = s
            .and_then(|i| self.slots[i].as_ref())
            .and_then(|i| i.strings.clone());
        for (k, (&vr, &p)) in vrs.iter().zip(ptrs).enumerate() {
            if p.is_null() || p == std::ptr::dangling::<c_char>() {
                self.violation(
                    "string-null",
                    "fmi3GetString",
                    format!(
                        "{} but value[{k}] (vr {vr}) is {}",
                        api::status_name(st),
                        if p.is_null() { "NULL" } else { "not written" }
                    ),
                );
                continue;
            }
            // SAFETY: the FMU returned a NUL-terminated string, valid until its next call.
            let bytes = unsafe { CStr::from_ptr(p) }.to_bytes().to_vec();
            let Ok(text) = String::from_utf8(bytes) else {
                self.violation(
                    "string-not-utf8",
                    "fmi3GetString",
                    format!("value[{k}] (vr {vr}) is not UTF-8"),
                );
                continue;
            };
            if let Some(want) = known.as_ref().and_then(|m| m.get(&vr)) {
                if *want != text {
                    let cut = |x: &str| x.chars().take(80).collect::<String>();
                    self.violation(
                        "string-mismatch",
                        "fmi3GetString",
                        format!(
                            "vr {vr} reads {:?}, but {:?} was set (or is the start value)",
                            cut(&text),
                            cut(want)
                        ),
                    );
                }
            }
        }
    }

    /// fmi3GetFloat64 of every Float64 (arrays with their elements); the status and the bits
    /// (empty unless OK/Warning). None if no getter is allowed in the state.
    fn read_all_float64(&mut self, s: usize) -> Option<(u32, Vec<u64>)> {
        let state = self.slots[s].as_ref()?.state;
        if !matches!(
            state,
            MState::InitializationMode
                | MState::StepMode
                | MState::StepTerminated
                | MState::Terminated
        ) {
            return None;
        }
        let vars: Vec<(u32, usize)> = self
            .md
            .vars_of(VarType::Float64)
            .filter_map(|v| v.n_elements().map(|n| (v.vr, n)))
            .collect();
        let vrs: Vec<u32> = vars.iter().map(|v| v.0).collect();
        let nv: usize = vars.iter().map(|v| v.1).sum();
        let mut buf = vec![0.0f64; nv];
        let c = self.comp(Some(s));
        let f = self.api.get_float64;
        let (vp, bp) = (vrs.as_ptr(), buf.as_mut_ptr());
        let nvr = vrs.len();
        let desc = format!("<all {nvr} Float64 variables>, nValues={nv}");
        // SAFETY: the arrays hold nvr / nv elements.
        let st = self.call(
            "fmi3GetFloat64",
            Some(s),
            desc,
            self.bound(),
            Expect::Any,
            true,
            || unsafe { f(c, vp, nvr, bp, nv) },
        );
        self.after("fmi3GetFloat64", Some(s), st);
        if st <= 1 {
            if let Some(k) = buf.iter().position(|x| !x.is_finite()) {
                self.violation(
                    "non-finite-value",
                    "fmi3GetFloat64",
                    format!("value[{k}] = {}", buf[k]),
                );
            }
            self.check_time(Some(s), &vrs, &buf);
        }
        Some((st, if st <= 1 { bits(&buf) } else { Vec::new() }))
    }

    // -------------------------------------------------------------- FMU-state functions --

    fn state_fn_expect(&self, func: &str, s: Option<usize>, serialize: bool) -> Option<Expect> {
        if let Some(e) = self.base_expect(func, s) {
            return Some(e);
        }
        if !self.md.can_get_and_set_fmu_state || (serialize && !self.md.can_serialize_fmu_state) {
            return Some(Expect::Fail(
                "accepted-unsupported",
                format!("{func} but the capability flag is false"),
            ));
        }
        None
    }

    fn get_fmu_state(&mut self, slot: Slot, out: StateOut) {
        let func = "fmi3GetFMUState";
        let s = self.slot_of(slot);
        let target = match (out, s) {
            (StateOut::Overwrite(k), Some(si)) => self.own_handle(si, k),
            _ => None,
        };
        let out = if matches!(out, StateOut::Overwrite(_)) && target.is_none() {
            StateOut::New
        } else {
            out
        };
        let mut exp = self.state_fn_expect(func, s, false);
        if exp.is_none() && out == StateOut::NullPointer {
            exp = Some(Expect::Fail(
                "accepted-null-pointer",
                "FMUState pointer NULL".into(),
            ));
        }
        let legal = exp.is_none();
        let mut fresh: Box<fmi3FMUState> = Box::new(std::ptr::null_mut());
        let p: *mut fmi3FMUState = match (out, target) {
            (StateOut::NullPointer, _) => std::ptr::null_mut(),
            (StateOut::Overwrite(_), Some(h)) => &mut *self.handles[h].ptr,
            _ => &mut *fresh,
        };
        let c = self.comp(s);
        let f = self.api.get_fmu_state;
        let desc = format!("{out:?}");
        // SAFETY: `p` is NULL or points to a live fmi3FMUState slot.
        let st = self.call(
            func,
            s,
            desc,
            self.bound(),
            exp.unwrap_or(Expect::Any),
            true,
            || unsafe { f(c, p) },
        );
        self.after(func, s, st);
        if st <= 1 {
            let Some(si) = s else { return };
            let mut meta = self.slots[si].as_ref().map(|i| i.meta());
            if !legal {
                meta = None;
            }
            let h = match target {
                Some(h) => h,
                None => {
                    if fresh.is_null() {
                        self.violation(
                            "state-null",
                            func,
                            format!("{} but *FMUState is NULL", api::status_name(st)),
                        );
                        return;
                    }
                    let g = self.slots[si].as_ref().map_or(0, |i| i.generation);
                    self.handles.push(StateHandle {
                        ptr: fresh,
                        alive: true,
                        owner: (si, g),
                        meta: None,
                        size: None,
                    });
                    self.handles.len() - 1
                }
            };
            // The values of the state, for the round-trip check of fmi3SetFMUState.
            if let Some(m) = meta.as_mut() {
                m.values = self.read_all_float64(si);
                if let Some((vst, _)) = m.values {
                    if vst > 1 {
                        m.values = None;
                    }
                }
            }
            self.handles[h].meta = meta;
            self.handles[h].size = None;
        }
    }

    fn handle_arg(&self, s: Option<usize>, h: Handle) -> Option<Option<usize>> {
        match h {
            Handle::Null => Some(None),
            Handle::Live(k) => Some(Some(self.own_handle(s?, k)?)),
        }
    }

    fn set_fmu_state(&mut self, slot: Slot, handle: Handle) -> bool {
        let func = "fmi3SetFMUState";
        let s = slot.index();
        let Some(hi) = self.handle_arg(s, handle) else {
            return false;
        };
        let s = self.slot_of(slot);
        let mut exp = self.state_fn_expect(func, s, false);
        if exp.is_none() && hi.is_none() {
            exp = Some(Expect::Fail(
                "accepted-null-pointer",
                "FMUState NULL".into(),
            ));
        }
        let p = hi.map_or(std::ptr::null_mut(), |h| *self.handles[h].ptr);
        let c = self.comp(s);
        let f = self.api.set_fmu_state;
        let desc = format!("{handle:?} -> {p:?}");
        // SAFETY: `p` is a live state of this instance or NULL.
        let st = self.call(
            func,
            s,
            desc,
            self.bound(),
            exp.unwrap_or(Expect::Any),
            true,
            || unsafe { f(c, p) },
        );
        self.after(func, s, st);
        if st <= 1 {
            let (Some(si), Some(h)) = (s, hi) else {
                return true;
            };
            let meta = self.handles[h].meta.clone();
            if let Some(inst) = self.slots[si].as_mut() {
                match &meta {
                    Some(m) => {
                        inst.state = m.state;
                        inst.t = m.t;
                        inst.start = m.start;
                        inst.stop = m.stop;
                        inst.strings = m.strings.clone();
                    }
                    None => {
                        inst.state = MState::Unknown;
                        inst.t = None;
                        inst.strings = None;
                    }
                }
                if inst.state == MState::Error {
                    inst.pre_error = None;
                }
            }
            if let Some((vst, want)) = meta.and_then(|m| m.values) {
                if let Some((now_st, now)) = self.read_all_float64(si) {
                    if vst <= 1 && (now_st > 1 || now != want) {
                        let diff = want.iter().zip(&now).position(|(a, b)| a != b);
                        let what = match diff {
                            Some(k) => format!(
                                "value[{k}] was {} when the state was taken, now {}",
                                f64::from_bits(want[k]),
                                f64::from_bits(now[k])
                            ),
                            None => format!("the read returned {}", api::status_name(now_st)),
                        };
                        self.violation(
                            "state-round-trip-mismatch",
                            func,
                            format!(
                                "after restoring the FMU state the Float64 values differ: {what}"
                            ),
                        );
                    }
                }
            }
        }
        true
    }

    fn free_fmu_state(&mut self, slot: Slot, handle: Option<Handle>) -> bool {
        let func = "fmi3FreeFMUState";
        let s = slot.index();
        let hi = match handle {
            None => None,
            Some(h) => match self.handle_arg(s, h) {
                Some(x) => Some(x),
                None => return false,
            },
        };
        let s = self.slot_of(slot);
        let mut exp = self.state_fn_expect(func, s, false);
        if exp.is_none() && handle.is_none() {
            exp = Some(Expect::Fail(
                "accepted-null-pointer",
                "the fmi3FMUState* is NULL (the FMU documents fmi3Error)".into(),
            ));
        }
        let mut null_state: Box<fmi3FMUState> = Box::new(std::ptr::null_mut());
        let p: *mut fmi3FMUState = match hi {
            None => std::ptr::null_mut(),
            Some(None) => &mut *null_state,
            Some(Some(h)) => &mut *self.handles[h].ptr,
        };
        let c = self.comp(s);
        let f = self.api.free_fmu_state;
        let desc = format!("{handle:?}");
        // SAFETY: `p` is NULL or points to NULL or to a live state of this instance.
        let st = self.call(
            func,
            s,
            desc,
            self.bound(),
            exp.unwrap_or(Expect::Any),
            true,
            || unsafe { f(c, p) },
        );
        self.after(func, s, st);
        if st <= 1 {
            if let Some(Some(h)) = hi {
                if !self.handles[h].ptr.is_null() {
                    self.violation(
                        "free-state-not-null",
                        func,
                        "fmi3OK but *FMUState is not NULL".into(),
                    );
                }
                self.handles[h].alive = false;
            }
        }
        true
    }

    fn serialized_size(&mut self, slot: Slot, handle: Handle, null_size: bool) -> Option<usize> {
        let func = "fmi3SerializedFMUStateSize";
        let s = slot.index();
        let hi = self.handle_arg(s, handle)?;
        let s = self.slot_of(slot);
        let mut exp = self.state_fn_expect(func, s, true);
        if exp.is_none() && (hi.is_none() || null_size) {
            exp = Some(Expect::Fail(
                "accepted-null-pointer",
                "FMUState or size NULL".into(),
            ));
        }
        let p = hi.map_or(std::ptr::null_mut(), |h| *self.handles[h].ptr);
        let mut size: usize = usize::MAX;
        let sp: *mut usize = if null_size {
            std::ptr::null_mut()
        } else {
            &mut size
        };
        let c = self.comp(s);
        let f = self.api.serialized_fmu_state_size;
        let desc = format!("{handle:?}{}", if null_size { ", size=NULL" } else { "" });
        // SAFETY: `p` is a live state or NULL; `sp` is NULL or writable.
        let st = self.call(
            func,
            s,
            desc,
            self.bound(),
            exp.unwrap_or(Expect::Any),
            true,
            || unsafe { f(c, p, sp) },
        );
        self.after(func, s, st);
        if st <= 1 && !null_size {
            if let Some(h) = hi {
                if size == usize::MAX || size == 0 {
                    self.violation("bad-serialized-size", func, format!("size = {size}"));
                    return None;
                }
                self.handles[h].size = Some(size);
                return Some(size);
            }
        }
        Some(0)
    }

    fn serialize(&mut self, slot: Slot, handle: Handle, size: SerSize, null_buffer: bool) -> bool {
        let func = "fmi3SerializeFMUState";
        let si = slot.index();
        let Some(hi) = self.handle_arg(si, handle) else {
            return false;
        };
        let exact = match hi {
            Some(h) => match self.handles[h].size {
                Some(n) => n,
                None => match self.serialized_size(slot, handle, false) {
                    Some(n) if n > 0 => n,
                    _ => return true,
                },
            },
            None => 64,
        };
        // The size query may have freed nothing but may have changed the state model.
        let s = self.slot_of(slot);
        let n = match size {
            SerSize::Exact => exact,
            SerSize::Minus(k) => exact.saturating_sub(k.max(1)),
            SerSize::Plus(k) => exact + k,
        };
        let mut exp = self.state_fn_expect(func, s, true);
        if exp.is_none() {
            if hi.is_none() || null_buffer {
                exp = Some(Expect::Fail(
                    "accepted-null-pointer",
                    "FMUState or serializedState NULL".into(),
                ));
            } else if n < exact {
                exp = Some(Expect::Fail(
                    "accepted-short-buffer",
                    format!("size = {n} < fmi3SerializedFMUStateSize = {exact}"),
                ));
            }
        }
        let legal = exp.is_none();
        let p = hi.map_or(std::ptr::null_mut(), |h| *self.handles[h].ptr);
        let mut buf = vec![0u8; n.max(1)];
        let bp = if null_buffer {
            std::ptr::null_mut()
        } else {
            buf.as_mut_ptr()
        };
        let c = self.comp(s);
        let f = self.api.serialize_fmu_state;
        let desc = format!(
            "{handle:?}, size={n}{}",
            if null_buffer {
                ", serializedState=NULL"
            } else {
                ""
            }
        );
        // SAFETY: the buffer holds n bytes (or is NULL).
        let st = self.call(
            func,
            s,
            desc,
            self.bound(),
            exp.unwrap_or(Expect::Any),
            true,
            || unsafe { f(c, p, bp, n) },
        );
        self.after(func, s, st);
        if st <= 1 && legal {
            if let Some(h) = hi {
                buf.truncate(exact);
                let meta = self.handles[h].meta.clone();
                self.blobs.push(Blob { bytes: buf, meta });
            }
        }
        true
    }

    fn deserialize(
        &mut self,
        slot: Slot,
        blob: usize,
        corruption: &Corruption,
        null_buffer: bool,
        out: StateOut,
    ) -> bool {
        let func = "fmi3DeserializeFMUState";
        if self.blobs.is_empty() {
            return false;
        }
        let b = &self.blobs[blob % self.blobs.len()];
        let (bytes, may_be_valid) = corrupt(&b.bytes, corruption);
        let modified = bytes != b.bytes;
        let meta = b.meta.clone();
        let orig_len = b.bytes.len();
        let s = self.slot_of(slot);
        let target = match (out, s) {
            (StateOut::Overwrite(k), Some(si)) => self.own_handle(si, k),
            _ => None,
        };
        let out = if matches!(out, StateOut::Overwrite(_)) && target.is_none() {
            StateOut::New
        } else {
            out
        };
        let mut exp = self.state_fn_expect(func, s, true);
        if exp.is_none() {
            if null_buffer && !bytes.is_empty() {
                exp = Some(Expect::Fail(
                    "accepted-null-pointer",
                    "serializedState NULL".into(),
                ));
            } else if out == StateOut::NullPointer {
                exp = Some(Expect::Fail(
                    "accepted-null-pointer",
                    "FMUState pointer NULL".into(),
                ));
            } else if modified && !may_be_valid {
                exp = Some(Expect::Fail(
                    "accepted-corrupt-state",
                    format!(
                        "{corruption:?} of a serialization with a CRC-32 ({} of {orig_len} bytes)",
                        bytes.len()
                    ),
                ));
            } else if !modified {
                exp = Some(Expect::Ok(
                    "refused-valid-state",
                    "an unmodified serialization of this FMU".into(),
                ));
            }
        }
        let legal = matches!(exp, None | Some(Expect::Ok(..)));
        let mut fresh: Box<fmi3FMUState> = Box::new(std::ptr::null_mut());
        let p: *mut fmi3FMUState = match (out, target) {
            (StateOut::NullPointer, _) => std::ptr::null_mut(),
            (StateOut::Overwrite(_), Some(h)) => &mut *self.handles[h].ptr,
            _ => &mut *fresh,
        };
        let bp = if null_buffer {
            std::ptr::null()
        } else {
            bytes.as_ptr()
        };
        let n = bytes.len();
        let c = self.comp(s);
        let f = self.api.deserialize_fmu_state;
        let desc = format!(
            "blob {blob}, {corruption:?}, size={n}, {out:?}{}",
            if null_buffer {
                ", serializedState=NULL"
            } else {
                ""
            }
        );
        // SAFETY: the buffer holds n bytes (or is NULL); `p` is NULL or a state slot.
        let st = self.call(
            func,
            s,
            desc,
            self.bound(),
            exp.unwrap_or(Expect::Any),
            true,
            || unsafe { f(c, bp, n, p) },
        );
        self.after(func, s, st);
        if st <= 1 {
            let Some(si) = s else { return true };
            let meta = if legal && !modified { meta } else { None };
            match target {
                Some(h) => {
                    self.handles[h].meta = meta;
                    self.handles[h].size = None;
                }
                None if out == StateOut::New => {
                    if fresh.is_null() {
                        self.violation("state-null", func, "fmi3OK but *FMUState is NULL".into());
                        return true;
                    }
                    let g = self.slots[si].as_ref().map_or(0, |i| i.generation);
                    self.handles.push(StateHandle {
                        ptr: fresh,
                        alive: true,
                        owner: (si, g),
                        meta,
                        size: None,
                    });
                }
                None => {}
            }
        }
        true
    }

    // ------------------------------------------------------------------------ fmi3DoStep --

    fn do_step(&mut self, slot: Slot, tc: Tc, h: f64, no_set_prior: bool, null_out: u8) {
        let func = "fmi3DoStep";
        let s = self.slot_of(slot);
        let (t, stop, early_allowed) = s
            .and_then(|i| self.slots[i].as_ref())
            .map_or((None, None, false), |i| {
                (i.t, i.stop, i.early_return_allowed)
            });
        let tcv = match tc {
            Tc::Current => t.unwrap_or(0.0),
            Tc::Offset(d) => t.unwrap_or(0.0) + d,
            Tc::Abs(x) => x,
        };
        let mut exp = self.base_expect(func, s);
        if exp.is_none() {
            if null_out > 0 {
                exp = Some(Expect::Fail(
                    "accepted-null-pointer",
                    format!("output argument {null_out} NULL"),
                ));
            } else if !(h.is_finite() && h > 0.0) {
                exp = Some(Expect::Fail(
                    "accepted-bad-step",
                    format!("communicationStepSize = {h}"),
                ));
            } else if let Some(t) = t {
                let tol = 1e-6 * t.abs().max(1.0);
                if !tcv.is_finite() || (tcv - t).abs() > tol {
                    exp = Some(Expect::Fail(
                        "accepted-wrong-communication-point",
                        format!("currentCommunicationPoint = {tcv} but the FMU is at {t}"),
                    ));
                } else if let Some(stop) = stop {
                    if tcv + h > stop + 1e-6 * stop.abs().max(1.0) {
                        exp = Some(Expect::Fail(
                            "accepted-step-past-stop-time",
                            format!("step to {} past stopTime {stop}", tcv + h),
                        ));
                    }
                }
            }
        }
        let legal = exp.is_none() && t.is_some_and(|t| (tcv - t).abs() <= 1e-9 * t.abs().max(1.0));
        let exp = exp.unwrap_or(Expect::Any);
        let mut outs = [7u8; 3];
        let mut last: f64 = -1.2345e300;
        let (p0, p1, p2): (*mut u8, *mut u8, *mut u8) = {
            let base = outs.as_mut_ptr();
            // SAFETY: three distinct bytes of `outs`.
            unsafe { (base, base.add(1), base.add(2)) }
        };
        let e = if null_out == 1 {
            std::ptr::null_mut()
        } else {
            p0
        };
        let ts = if null_out == 2 {
            std::ptr::null_mut()
        } else {
            p1
        };
        let er = if null_out == 3 {
            std::ptr::null_mut()
        } else {
            p2
        };
        let lp: *mut f64 = if null_out == 4 {
            std::ptr::null_mut()
        } else {
            &mut last
        };
        let c = self.comp(s);
        let f = self.api.do_step;
        let bound = self.bound()
            + if h.is_finite() && h > 0.0 {
                (self.cfg.step_ms_per_s * h).min(1e7)
            } else {
                0.0
            };
        let desc = format!("currentCommunicationPoint={}, communicationStepSize={}, noSetFMUStatePriorToCurrentPoint={no_set_prior}{}", fmt_f(tcv), fmt_f(h), if null_out > 0 { format!(", output {null_out} NULL") } else { String::new() });
        // SAFETY: the output pointers are NULL or point to live bytes / an f64 (Booleans are
        // read as bytes).
        let st = self.call(func, s, desc, bound, exp, true, || unsafe {
            f(c, tcv, h, no_set_prior, e.cast(), ts.cast(), er.cast(), lp)
        });
        if self.cfg.verbose && st <= 2 {
            println!(
                "    eventHandlingNeeded={} terminateSimulation={} earlyReturn={} lastSuccessfulTime={}",
                outs[0], outs[1], outs[2], fmt_f(last)
            );
        }
        let resync_state = self.state_of(s);
        self.after(func, s, st);
        if !(legal && st <= 2) {
            if st <= 2 {
                // Accepted in a state the model did not expect (a violation already), or
                // with a communication point within the tolerance: follow the FMU.
                if let Some(inst) = s.and_then(|i| self.slots[i].as_mut()) {
                    if st <= 1
                        && resync_state != Some(MState::Unknown)
                        && last.is_finite()
                        && outs[2] == 0
                        && outs[1] == 0
                    {
                        inst.t = Some(last);
                    } else if st <= 2 {
                        inst.t = last.is_finite().then_some(last);
                    }
                }
            }
            return;
        }
        let t0 = t.unwrap_or(0.0);
        let t_end = tcv + h;
        let eps = 1e-9 * t_end.abs().max(1.0);
        if outs.iter().any(|&b| b > 1) {
            self.violation(
                "invalid-boolean",
                func,
                format!("output Booleans {outs:?} (7 = not written)"),
            );
        }
        let (event, term, early) = (outs[0] == 1, outs[1] == 1, outs[2] == 1);
        if event && !self.md.has_event_mode {
            self.violation(
                "event-handling-without-event-mode",
                func,
                "eventHandlingNeeded = true, but hasEventMode is false".into(),
            );
        }
        if early && !(early_allowed && self.md.might_return_early_from_do_step) {
            self.violation(
                "early-return-not-allowed",
                func,
                format!("earlyReturn = true but earlyReturnAllowed = {early_allowed}, mightReturnEarlyFromDoStep = {}", self.md.might_return_early_from_do_step),
            );
        }
        if !last.is_finite() {
            self.violation(
                "bad-last-successful-time",
                func,
                format!("{} with lastSuccessfulTime = {last}", api::status_name(st)),
            );
            return;
        }
        let mut new_state = MState::StepMode;
        match st {
            0 | 1 if !early => {
                if (last - t_end).abs() > eps {
                    self.violation(
                        "bad-last-successful-time",
                        func,
                        format!("{} without earlyReturn, but lastSuccessfulTime = {last} != {t_end} = currentCommunicationPoint + communicationStepSize", api::status_name(st)),
                    );
                }
                if term {
                    new_state = MState::StepTerminated;
                }
            }
            _ => {
                // Early return (OK) or Discard: the step ended at lastSuccessfulTime.
                if last < t0 - eps || last > t_end + eps {
                    self.violation(
                        "bad-last-successful-time",
                        func,
                        format!(
                            "{}{} with lastSuccessfulTime = {last} outside [{t0}, {t_end}]",
                            api::status_name(st),
                            if early { " + earlyReturn" } else { "" }
                        ),
                    );
                }
                if term {
                    new_state = MState::StepTerminated;
                } else if st == 2 {
                    // FMI 3.0 leaves the state after a discarded step without
                    // terminateSimulation to the FMU (retry with a smaller step or terminate):
                    // lenient.
                    new_state = MState::Unknown;
                }
            }
        }
        // The FMU documents: the step to the ground impact returns early (fmi3OK,
        // earlyReturn, terminateSimulation) when early return is allowed, otherwise fmi3Discard
        // with terminateSimulation.
        if st == 2 && !term {
            self.violation("discard-without-terminate", func, "fmi3Discard with terminateSimulation = false (the FMU documents a discard only at its end)".into());
        }
        if st == 2 && early_allowed && term {
            self.violation(
                "discard-instead-of-early-return",
                func,
                "fmi3Discard at the end of the simulation although early return was allowed (the FMU documents fmi3OK + earlyReturn)".into(),
            );
        }
        if let Some(inst) = s.and_then(|i| self.slots[i].as_mut()) {
            inst.t = Some(last);
            inst.state = new_state;
        }
    }

    // --------------------------------------------------------------- unsupported calls --

    fn capable(&self, u: Unsupported) -> bool {
        use Unsupported::*;
        let md = self.md;
        match u {
            EnterEventMode | EnterStepMode | UpdateDiscreteStates => md.has_event_mode,
            EvaluateDiscreteStates => md.provides_evaluate_discrete_states,
            GetDirectionalDerivative => md.provides_directional_derivatives,
            GetAdjointDerivative => md.provides_adjoint_derivatives,
            GetOutputDerivatives => md.max_output_derivative_order > 0,
            EnterConfigurationMode | ExitConfigurationMode => {
                md.vars.iter().any(|v| v.causality == "structuralParameter")
            }
            GetIntervalDecimal | GetIntervalFraction | GetShiftDecimal | GetShiftFraction
            | SetIntervalDecimal | SetIntervalFraction | SetShiftDecimal | SetShiftFraction => {
                md.vars_of(VarType::Clock).next().is_some()
            }
            // Model Exchange, Scheduled Execution and the dependency functions of a CS FMU.
            _ => false,
        }
    }

    fn unsupported(&mut self, slot: Slot, u: Unsupported, n: usize) {
        let func = u.function();
        let s = self.slot_of(slot);
        let exp = if s.is_none() {
            Expect::Fail(
                "accepted-null-instance",
                format!("{func} with a NULL fmi3Instance"),
            )
        } else if self.state_of(s) == Some(MState::Fatal) {
            Expect::FailStrict("accepted-in-fatal-state", format!("{func} after fmi3Fatal"))
        } else if self.capable(u) {
            Expect::Any
        } else {
            Expect::Fail(
                "accepted-unsupported",
                format!("{func}: this CS FMU does not provide it (capability flags / interface)"),
            )
        };
        let c = self.comp(s);
        let a = self.api;
        let vrs: Vec<u32> = self
            .md
            .vars_of(VarType::Float64)
            .take(n.max(1))
            .map(|v| v.vr)
            .collect();
        let vp = vrs.as_ptr();
        let nn = n.min(vrs.len());
        let mut f64s = vec![0.0f64; nn + 8];
        let fp = f64s.as_mut_ptr();
        let mut u64a = vec![0u64; nn + 8];
        let mut u64b = vec![0u64; nn + 8];
        let mut us = vec![0usize; nn + 8];
        let mut us2 = vec![0usize; nn + 8];
        let mut vr_out = vec![0u32; nn + 8];
        let mut kinds = vec![0u32; nn + 8];
        let mut quals = vec![0u32; nn + 8];
        let orders = vec![1i32; nn + 8];
        let mut bools = [0u8; 8];
        let bp = bools.as_mut_ptr();
        let desc = format!("n={nn}");
        // SAFETY: every buffer holds at least n elements; Booleans are bytes.
        let st = self.call(func, s, desc, self.bound(), exp, true, || unsafe {
            use Unsupported::*;
            let b = |k: usize| bp.add(k).cast::<bool>();
            match u {
                EnterEventMode => (a.enter_event_mode)(c),
                EnterStepMode => (a.enter_step_mode)(c),
                EvaluateDiscreteStates => (a.evaluate_discrete_states)(c),
                UpdateDiscreteStates => {
                    (a.update_discrete_states)(c, b(0), b(1), b(2), b(3), b(4), fp)
                }
                EnterConfigurationMode => (a.enter_configuration_mode)(c),
                ExitConfigurationMode => (a.exit_configuration_mode)(c),
                EnterContinuousTimeMode => (a.enter_continuous_time_mode)(c),
                CompletedIntegratorStep => (a.completed_integrator_step)(c, true, b(0), b(1)),
                SetTime => (a.set_time)(c, 0.0),
                SetContinuousStates => (a.set_continuous_states)(c, fp, nn),
                GetContinuousStateDerivatives => (a.get_continuous_state_derivatives)(c, fp, nn),
                GetEventIndicators => (a.get_event_indicators)(c, fp, nn),
                GetContinuousStates => (a.get_continuous_states)(c, fp, nn),
                GetNominalsOfContinuousStates => (a.get_nominals_of_continuous_states)(c, fp, nn),
                GetNumberOfEventIndicators => {
                    (a.get_number_of_event_indicators)(c, us.as_mut_ptr())
                }
                GetNumberOfContinuousStates => {
                    (a.get_number_of_continuous_states)(c, us.as_mut_ptr())
                }
                GetDirectionalDerivative => {
                    let seed = vec![1.0f64; nn + 1];
                    (a.get_directional_derivative)(c, vp, nn, vp, nn, seed.as_ptr(), nn, fp, nn)
                }
                GetAdjointDerivative => {
                    let seed = vec![1.0f64; nn + 1];
                    (a.get_adjoint_derivative)(c, vp, nn, vp, nn, seed.as_ptr(), nn, fp, nn)
                }
                GetOutputDerivatives => {
                    (a.get_output_derivatives)(c, vp, nn, orders.as_ptr(), fp, nn)
                }
                GetNumberOfVariableDependencies => {
                    (a.get_number_of_variable_dependencies)(c, vrs[0], us.as_mut_ptr())
                }
                GetVariableDependencies => (a.get_variable_dependencies)(
                    c,
                    vrs[0],
                    us.as_mut_ptr(),
                    vr_out.as_mut_ptr(),
                    us2.as_mut_ptr(),
                    kinds.as_mut_ptr(),
                    nn,
                ),
                GetIntervalDecimal => (a.get_interval_decimal)(c, vp, nn, fp, quals.as_mut_ptr()),
                GetIntervalFraction => (a.get_interval_fraction)(
                    c,
                    vp,
                    nn,
                    u64a.as_mut_ptr(),
                    u64b.as_mut_ptr(),
                    quals.as_mut_ptr(),
                ),
                GetShiftDecimal => (a.get_shift_decimal)(c, vp, nn, fp),
                GetShiftFraction => {
                    (a.get_shift_fraction)(c, vp, nn, u64a.as_mut_ptr(), u64b.as_mut_ptr())
                }
                SetIntervalDecimal => (a.set_interval_decimal)(c, vp, nn, fp),
                SetIntervalFraction => {
                    (a.set_interval_fraction)(c, vp, nn, u64a.as_ptr(), u64b.as_ptr())
                }
                SetShiftDecimal => (a.set_shift_decimal)(c, vp, nn, fp),
                SetShiftFraction => (a.set_shift_fraction)(c, vp, nn, u64a.as_ptr(), u64b.as_ptr()),
                ActivateModelPartition => (a.activate_model_partition)(c, vrs[0], 0.0),
            }
        });
        self.after(func, s, st);
    }

    // -------------------------------------------------------------------- instantiation --

    fn instantiate(&mut self, op: &Op) {
        let Op::Instantiate {
            slot,
            name,
            token,
            resources,
            visible,
            logging_on,
            event_mode_used,
            early_return_allowed,
            n_required,
            with_logger,
        } = op
        else {
            return;
        };
        let func = "fmi3InstantiateCoSimulation";
        let s = slot.index().expect("checked");
        let name_arg = CArg::new(name);
        let tok = match token {
            Token::Right => Str::Text(self.md.instantiation_token.clone()),
            Token::Wrong(t) => t.clone(),
        };
        let tok_arg = CArg::new(&tok);
        let res = match resources {
            Resources::Right => Str::Text(self.resource_path.clone()),
            Resources::Odd(r) => r.clone(),
        };
        let res_arg = CArg::new(&res);
        // Why the result must be NULL, if it must.
        let must_fail: Option<String> = match name {
            Str::Null => Some("instanceName NULL".into()),
            Str::Text(t) if t.is_empty() => Some("instanceName empty (the FMU documents NULL)".into()),
            n if bad_string(n).is_some() => Some("instanceName not UTF-8 (the FMU documents NULL)".into()),
            _ => None,
        }
        .or_else(|| match &tok {
            Str::Text(t) if *t == self.md.instantiation_token => None,
            t => Some(format!("instantiationToken {} is not {}", str_desc(t), self.md.instantiation_token)),
        })
        .or_else(|| {
            (*event_mode_used && !self.md.has_event_mode).then(|| "eventModeUsed = true but hasEventMode is false (the FMU documents NULL)".into())
        })
        .or_else(|| {
            (*n_required > 0).then(|| format!("nRequiredIntermediateVariables = {n_required} of unknown value references (the FMU documents NULL)"))
        });
        let env = self.next_env;
        self.next_env += 0x10;
        let required: Vec<u32> = self
            .md
            .unknown_vrs()
            .into_iter()
            .cycle()
            .take(*n_required)
            .collect();
        let desc = format!(
            "instanceName={}, instantiationToken={}, resourcePath={}, visible={visible}, loggingOn={logging_on}, eventModeUsed={event_mode_used}, earlyReturnAllowed={early_return_allowed}, nRequiredIntermediateVariables={n_required}, logMessage={}",
            str_desc(name),
            str_desc(&tok),
            str_desc(&res),
            if *with_logger { "set" } else { "NULL" }
        );
        let f = self.api.instantiate_co_simulation;
        let logger = if *with_logger { api::logger() } else { None };
        let (np, tp, rp) = (name_arg.ptr(), tok_arg.ptr(), res_arg.ptr());
        let (vis, lo, emu, era, nr) = (
            *visible,
            *logging_on,
            *event_mode_used,
            *early_return_allowed,
            *n_required,
        );
        let rq = if nr > 0 {
            required.as_ptr()
        } else {
            std::ptr::null()
        };
        let mut comp: fmi3Instance = std::ptr::null_mut();
        let _ = api::take_log();
        // SAFETY: the strings are NULL or NUL-terminated; the array holds nr references.
        self.call(
            func,
            None,
            desc,
            self.bound(),
            Expect::Any,
            false,
            || unsafe {
                comp = f(
                    np,
                    tp,
                    rp,
                    vis,
                    lo,
                    emu,
                    era,
                    rq,
                    nr,
                    env as *mut std::ffi::c_void,
                    logger,
                    None,
                );
                0
            },
        );
        // The log was checked (categories, statuses) in `call`; the environment here.
        if comp.is_null() {
            if self.cfg.verbose {
                println!("    -> NULL");
            }
            if let Some(why) = must_fail.clone() {
                let _ = why;
            } else {
                self.violation(
                    "instantiate-refused-valid",
                    func,
                    format!("NULL for valid arguments ({})", op_short(op)),
                );
            }
            return;
        }
        if let Some(why) = must_fail {
            self.violation(
                "instantiate-accepted-bad-args",
                func,
                format!("a non-NULL instance although {why}"),
            );
        }
        self.generation += 1;
        let strings = Some(self.start_strings());
        self.slots[s] = Some(Inst {
            comp,
            env,
            has_logger: *with_logger,
            early_return_allowed: *early_return_allowed,
            state: MState::Instantiated,
            pre_error: None,
            error_cause: String::new(),
            start: 0.0,
            stop: None,
            t: Some(0.0),
            touched: true,
            probe: None,
            generation: self.generation,
            strings,
        });
    }

    fn instantiate_other(&mut self, interface: Interface) {
        let func = match interface {
            Interface::ModelExchange => "fmi3InstantiateModelExchange",
            Interface::ScheduledExecution => "fmi3InstantiateScheduledExecution",
        };
        let tok = CString::new(self.md.instantiation_token.clone()).unwrap_or_default();
        let res = CString::new(self.resource_path.clone()).unwrap_or_default();
        let env = self.next_env;
        self.next_env += 0x10;
        let a = self.api;
        let mut comp: fmi3Instance = std::ptr::null_mut();
        let (tp, rp) = (tok.as_ptr(), res.as_ptr());
        // SAFETY: valid arguments (the right token); the FMU must refuse the interface.
        self.call(
            func,
            None,
            "valid arguments".into(),
            self.bound(),
            Expect::Any,
            false,
            || unsafe {
                let envp = env as *mut std::ffi::c_void;
                comp = match interface {
                    Interface::ModelExchange => (a.instantiate_model_exchange)(
                        c"x".as_ptr(),
                        tp,
                        rp,
                        false,
                        false,
                        envp,
                        api::logger(),
                    ),
                    Interface::ScheduledExecution => (a.instantiate_scheduled_execution)(
                        c"x".as_ptr(),
                        tp,
                        rp,
                        false,
                        false,
                        envp,
                        api::logger(),
                        None,
                        None,
                        None,
                    ),
                };
                0
            },
        );
        if !comp.is_null() {
            self.violation(
                "instantiated-unsupported-interface",
                func,
                "a non-NULL instance of an interface the FMU does not provide".into(),
            );
            // SAFETY: an instance the FMU returned; freed once.
            unsafe { (a.free_instance)(comp) };
        }
    }

    /// Free every instance left (end of a sequence).
    pub fn finish(&mut self) {
        for s in 0..2 {
            if self.slots[s].is_some() {
                self.run(&Op::FreeInstance {
                    slot: [Slot::A, Slot::B][s],
                });
            }
        }
    }
}

/// A setter of FMI 3.0: `(instance, valueReferences, nValueReferences, values, nValues)`.
type SetFn<T> =
    unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, usize, *const T, usize) -> u32;

fn op_short(op: &Op) -> String {
    let s = serde_json::to_string(op).unwrap_or_default();
    s.chars().take(300).collect()
}

fn nulls(null_vr: bool, null_value: bool) -> &'static str {
    match (null_vr, null_value) {
        (false, false) => "",
        (true, false) => " (valueReferences NULL)",
        (false, true) => " (values NULL)",
        (true, true) => " (valueReferences and values NULL)",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calling_sequence_table() {
        use MState::*;
        assert!(allowed("fmi3EnterInitializationMode", Instantiated));
        assert!(!allowed("fmi3EnterInitializationMode", StepMode));
        assert!(allowed("fmi3ExitInitializationMode", InitializationMode));
        assert!(allowed("fmi3DoStep", StepMode));
        assert!(!allowed("fmi3DoStep", StepTerminated));
        assert!(!allowed("fmi3DoStep", InitializationMode));
        assert!(allowed("fmi3Terminate", StepTerminated));
        assert!(!allowed("fmi3Terminate", Instantiated));
        assert!(!allowed("fmi3GetFloat64", Instantiated));
        assert!(allowed("fmi3GetFloat64", Terminated));
        assert!(allowed("fmi3GetString", Error));
        assert!(allowed("fmi3SetFloat64", Instantiated));
        assert!(!allowed("fmi3SetFloat64", Terminated));
        assert!(!allowed("fmi3SetFloat64", Error));
        assert!(allowed("fmi3GetFMUState", Error));
        assert!(allowed("fmi3SetFMUState", Terminated));
        assert!(!allowed("fmi3Reset", Fatal));
        assert!(!allowed("fmi3EnterEventMode", StepMode));
    }

    #[test]
    fn corruptions_change_a_serialization() {
        let body = br#"{"model_state":"StepComplete","time_s":1.5,"model":{"params":{"vehicle":{"mass_kg":2000.0}}}}"#;
        let mut s = format!("FMI-GLUE-STATE 2 M {{g}} {} 0000abcd\n", body.len()).into_bytes();
        s.extend_from_slice(body);
        for c in [
            Corruption::Truncate(0.5),
            Corruption::FlipBody(0.3, 1),
            Corruption::NumberToString(0),
            Corruption::BogusModelState,
            Corruption::InvalidParameter,
            Corruption::OtherModel,
            Corruption::Empty,
        ] {
            let (out, valid) = corrupt(&s, &c);
            assert_ne!(out, s, "{c:?}");
            assert!(!valid, "{c:?}");
        }
        assert_eq!(corrupt(&s, &Corruption::None).0, s);
        // A case flip of a CRC hex letter may leave a valid state.
        let p = s.iter().position(|&b| b == b'a').unwrap();
        let (out, valid) = corrupt(&s, &Corruption::FlipHeader(p, 5));
        assert_eq!(out[p], b'A');
        assert!(valid);
        assert!(!corrupt(&s, &Corruption::FlipHeader(0, 0)).1);
    }
}
