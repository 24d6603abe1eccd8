//! The executor: makes one FMI call per [`Op`], keeps a model of the FMI 2.0 Co-Simulation
//! state machine per instance, and checks every call against the oracle (see the crate
//! documentation for the rules).

use std::collections::BTreeMap;
use std::ffi::{c_char, CStr, CString};
use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::api::{self, sys::*, Api, LogMsg};
use crate::common::{log_faults, state_rule, Expect, LogContext, LogRecord, StateKind};
use crate::md::{BaseType, ModelDescription};
use crate::ops::*;

/// The FMI 2.0 CS states (the modeled ones), plus Unknown (after a call whose effect the model
/// cannot know, e.g. restoring a state the FMU accepted from corrupted bytes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum MState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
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
    /// Extra time bound of fmi2DoStep per simulated second, ms.
    pub step_ms_per_s: f64,
    /// Print every call, its arguments, return and the logger messages.
    pub verbose: bool,
    /// Expect fmi2DeSerializeFMUstate to reject every bit flip of the body (for an FMU whose
    /// serialization carries a checksum); by default only flips that break the JSON.
    pub state_integrity: bool,
    /// Do not model the error state: an fmi2Error leaves the model's state as it was (for an
    /// FMU whose argument errors are designed to change nothing); by default every fmi2Error
    /// enters the error state, as in the FMI 2.0 state machine.
    pub lenient_error_state: bool,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            time_bound_ms: 5000.0,
            step_ms_per_s: 20_000.0,
            verbose: false,
            state_integrity: false,
            lenient_error_state: false,
        }
    }
}

/// One oracle violation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Violation {
    pub kind: String,
    pub function: String,
    /// Index of the FMI call in the sequence (0-based).
    pub call: usize,
    /// Index of the operation in the sequence.
    pub op: usize,
    pub reason: String,
}

impl Violation {
    pub fn new(kind: &str, function: &str, call: usize, op: usize, reason: String) -> Self {
        Violation {
            kind: kind.to_string(),
            function: function.to_string(),
            call,
            op,
            reason,
        }
    }

    /// Add the violation to a sequence's list (at most 500 are kept), printing it when
    /// `verbose` (shared by the executors of both fuzzers).
    pub fn record(self, list: &mut Vec<Violation>, verbose: bool) {
        if verbose {
            println!("    !! VIOLATION {}: {}", self.kind, self.reason);
        }
        if list.len() < 500 {
            list.push(self);
        }
    }

    /// The key violations are grouped by in a campaign.
    pub fn key(&self) -> String {
        format!("{}:{}", self.kind, self.function)
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Meta {
    state: MState,
    t: Option<f64>,
    start: f64,
    stop: Option<f64>,
    terminated: Option<bool>,
}

struct Inst {
    comp: fmi2Component,
    env: usize,
    has_logger: bool,
    _callbacks: Box<fmi2CallbackFunctions>,
    state: MState,
    /// The state before the call that returned fmi2Error (to resynchronize when the FMU
    /// evidently did not enter the error state).
    pre_error: Option<MState>,
    error_cause: String,
    start: f64,
    stop: Option<f64>,
    t: Option<f64>,
    terminated: Option<bool>,
    touched: bool,
    probe: Option<(u32, Vec<u64>)>,
    generation: u64,
    /// String values known to be in the instance (set with fmi2OK/fmi2Warning since the last
    /// instantiate, reset or FMU-state restore), by value reference: fmi2GetString must return
    /// them.
    strings: BTreeMap<u32, String>,
}

impl Inst {
    fn meta(&self) -> Meta {
        Meta {
            state: self.state,
            t: self.t,
            start: self.start,
            stop: self.stop,
            terminated: self.terminated,
        }
    }
}

struct StateHandle {
    /// Boxed so that its address stays put for `fmi2FMUstate*` arguments.
    ptr: Box<fmi2FMUstate>,
    alive: bool,
    owner: (usize, u64),
    meta: Option<Meta>,
    size: Option<usize>,
    /// Deserialized from deliberately invalid content: fmi2SetFMUstate must refuse it.
    invalid: Option<String>,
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
    resource_uri: String,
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

fn st(s: MState) -> &'static str {
    match s {
        MState::Instantiated => "Instantiated",
        MState::InitializationMode => "InitializationMode",
        MState::StepComplete => "StepComplete",
        MState::StepFailed => "StepFailed",
        MState::Terminated => "Terminated",
        MState::Error => "Error",
        MState::Fatal => "Fatal",
        MState::Unknown => "Unknown",
    }
}

/// The FMI 2.0 CS calling-sequence table (states in which a function may be called).
fn allowed(func: &str, s: MState) -> bool {
    use MState::*;
    match func {
        "fmi2SetDebugLogging"
        | "fmi2Reset"
        | "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => s != Fatal,
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => s == Instantiated,
        "fmi2ExitInitializationMode" => s == InitializationMode,
        "fmi2Terminate" => matches!(s, StepComplete | StepFailed),
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => {
            matches!(
                s,
                InitializationMode | StepComplete | StepFailed | Terminated | Error
            )
        }
        "fmi2SetReal" | "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => {
            matches!(s, Instantiated | InitializationMode | StepComplete)
        }
        "fmi2DoStep" => s == StepComplete,
        "fmi2GetStatus"
        | "fmi2GetRealStatus"
        | "fmi2GetIntegerStatus"
        | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => {
            matches!(s, StepComplete | StepFailed | Terminated)
        }
        // fmi2CancelStep needs a pending step (never: the FMU is synchronous); the derivative
        // functions are not provided (their capability flags are false).
        _ => false,
    }
}

fn real_bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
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

/// Split a serialized state into (header line incl. '\n', JSON body) when it has that layout.
fn split_state(bytes: &[u8]) -> Option<(usize, serde_json::Value)> {
    let nl = bytes.iter().position(|&b| b == b'\n')?;
    let body = &bytes[nl + 1..];
    if body.first() != Some(&b'{') {
        return None;
    }
    let v: serde_json::Value = serde_json::from_slice(body).ok()?;
    Some((nl + 1, v))
}

fn meta_from_json(v: &serde_json::Value) -> Option<Meta> {
    let state = match v.get("model_state")?.as_str()? {
        "Instantiated" => MState::Instantiated,
        "InitializationMode" => MState::InitializationMode,
        "StepComplete" => MState::StepComplete,
        "StepFailed" => MState::StepFailed,
        "Terminated" => MState::Terminated,
        "Error" => MState::Error,
        "Fatal" => MState::Fatal,
        _ => return None,
    };
    Some(Meta {
        state,
        t: v.get("time_s").and_then(|x| x.as_f64()),
        start: v
            .get("start_time_s")
            .and_then(|x| x.as_f64())
            .unwrap_or(0.0),
        stop: v.get("stop_time_s").and_then(|x| x.as_f64()),
        terminated: v.get("terminated").and_then(|x| x.as_bool()),
    })
}

fn count_numbers(v: &serde_json::Value) -> usize {
    match v {
        serde_json::Value::Number(_) => 1,
        serde_json::Value::Array(a) => a.iter().map(count_numbers).sum(),
        serde_json::Value::Object(o) => o.values().map(count_numbers).sum(),
        _ => 0,
    }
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

impl<'a> Exec<'a> {
    pub fn new(
        api: Api,
        md: &'a ModelDescription,
        cfg: Config,
        resource_uri: String,
        progress_fd: Option<i32>,
    ) -> Self {
        Self {
            api,
            md,
            cfg,
            resource_uri,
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

    /// Whether the k-th live handle has a known serialized size.
    pub fn handle_has_size(&self, k: usize) -> bool {
        self.live_index(k)
            .is_some_and(|i| self.handles[i].size.is_some())
    }

    fn live_index(&self, k: usize) -> Option<usize> {
        let live: Vec<usize> = (0..self.handles.len())
            .filter(|&i| self.handles[i].alive)
            .collect();
        (!live.is_empty()).then(|| live[k % live.len()])
    }

    // ----------------------------------------------------------------------- reporting --

    fn violation(&mut self, kind: &str, function: &str, reason: String) {
        let call = self.calls.saturating_sub(1);
        let v = Violation::new(kind, function, call, self.op_index, reason);
        v.record(&mut self.violations, self.cfg.verbose);
    }

    fn progress(&self, line: &str) {
        if let Some(fd) = self.progress_fd {
            let b = line.as_bytes();
            // SAFETY: writing a byte slice to a pipe fd owned by this process.
            unsafe {
                libc::write(fd, b.as_ptr().cast(), b.len());
            }
        }
    }

    /// Make one FMI call: progress, timing, logger checks, the expectation, statistics.
    fn call(
        &mut self,
        function: &'static str,
        slot: Option<usize>,
        desc: String,
        bound_ms: f64,
        expect: Expect,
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
        if !matches!(
            function,
            "fmi2FreeInstance" | "fmi2GetTypesPlatform" | "fmi2GetVersion"
        ) {
            self.by_status[(status as usize).min(5)] += 1;
        }
        if self.cfg.verbose {
            let who = slot.map_or("-".to_string(), |s| ["A", "B"][s].to_string());
            println!(
                "#{idx} [op {}] {who} {function}({desc}) -> {} ({ms:.2} ms)",
                self.op_index,
                api::status_name(status)
            );
            for m in &log {
                println!(
                    "    log env={:#x} name={:?} status={} category={:?} format={:?}: {}",
                    m.env,
                    m.instance_name.as_deref().unwrap_or("<NULL>"),
                    api::status_name(m.status),
                    m.category.as_deref().unwrap_or("<NULL>"),
                    m.format.as_deref().unwrap_or("<NULL>"),
                    m.text
                );
            }
        }
        self.check_log(function, slot, &log);
        if status > 4 {
            self.violation(
                "invalid-status",
                function,
                format!("returned status code {status}"),
            );
        }
        // A non-OK status must come with a logger message (errors reach the logger whatever
        // fmi2SetDebugLogging said).
        if (1..=4).contains(&status) {
            if let Some(inst) = slot.and_then(|s| self.slots[s].as_ref()) {
                if inst.has_logger && !log.iter().any(|m| m.env == inst.env) {
                    self.violation(
                        "silent-non-ok",
                        function,
                        format!(
                            "returned {} without calling the logger",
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
            callback: "logger",
            env_name: "componentEnvironment",
            // Instantiate logs with the environment it was given (checked there).
            check_env: function != "fmi2Instantiate",
            own,
            envs: &envs,
        };
        for m in log {
            let rec = LogRecord {
                category: m.category.as_deref(),
                text: &m.text,
                status: m.status,
                env: m.env,
            };
            let unsafe_format = (!m.format_safe).then(|| {
                (
                    "log-unsafe-format",
                    format!(
                        "message argument {:?} is not \"%s\" and holds a conversion (or its argument is NULL)",
                        m.format
                    ),
                )
            });
            for (kind, reason) in log_faults(&rec, &cx, unsafe_format) {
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
            s => StateKind::Other(st(s).to_string()),
        };
        state_rule(
            func,
            kind,
            allowed(func, inst.state),
            "fmi2",
            "fmi2Reset, fmi2FreeInstance, FMU-state functions and gets",
        )
    }

    /// Update the model after a call with an instance: errors, fatal, and resynchronization
    /// when a call was accepted in the error state.
    fn after(&mut self, function: &str, slot: usize, status: u32) {
        let Some(inst) = self.slots[slot].as_mut() else {
            return;
        };
        match status {
            3 if !self.cfg.lenient_error_state
                && !matches!(inst.state, MState::Error | MState::Fatal) =>
            {
                inst.pre_error = Some(inst.state);
                inst.error_cause = format!("{function} (call #{})", self.calls - 1);
                inst.state = MState::Error;
            }
            4 => {
                inst.state = MState::Fatal;
            }
            0 | 1 if inst.state == MState::Error && !allowed(function, MState::Error) => {
                // The FMU evidently did not enter the error state: continue from where it was.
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

    fn comp(&self, s: Option<usize>) -> fmi2Component {
        s.and_then(|s| self.slots[s].as_ref())
            .map_or(std::ptr::null_mut(), |i| i.comp)
    }

    fn bound(&self) -> f64 {
        self.cfg.time_bound_ms
    }

    /// A call of a function that takes only the component (fmi2EnterInitializationMode,
    /// fmi2ExitInitializationMode, fmi2Terminate, fmi2Reset); on fmi2OK or fmi2Warning,
    /// `on_ok` updates the model of the instance in slot `s`.
    fn component_call(
        &mut self,
        func: &'static str,
        s: Option<usize>,
        f: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
        state_exp: Option<Expect>,
        on_ok: impl FnOnce(&mut Inst),
    ) -> u32 {
        let c = self.comp(s);
        let st = self.call(
            func,
            s,
            String::new(),
            self.bound(),
            state_exp.unwrap_or(Expect::Any),
            // SAFETY: `c` is this slot's live component or NULL (both are what is tested).
            || unsafe { f(c) },
        );
        if st <= 1 {
            if let Some(inst) = s.and_then(|i| self.slots[i].as_mut()) {
                on_ok(inst);
            }
        }
        st
    }

    fn null_comp_expect(func: &str) -> Expect {
        Expect::Fail(
            "accepted-null-pointer",
            format!("{func} with a NULL fmi2Component"),
        )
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
        let func = op.function();
        // Calls on an empty slot are skipped (a freed component must never be passed).
        if let Some(sl) = op.slot() {
            if let Some(i) = sl.index() {
                let occupied = self.slots[i].is_some();
                let is_inst = matches!(op, Op::Instantiate { .. });
                if occupied == is_inst {
                    return false;
                }
            }
        }
        if let Op::ProbeStart { slot } | Op::ProbeCheck { slot } = op {
            return self.probe(*slot, matches!(op, Op::ProbeCheck { .. }));
        }
        let s = match op.slot() {
            Some(sl) if !matches!(op, Op::Instantiate { .. }) => self.slot_of(sl),
            _ => None,
        };
        let is_null_comp = op.slot() == Some(Slot::Null);
        let state_exp = if is_null_comp {
            Some(Self::null_comp_expect(func))
        } else {
            self.state_expect(func, s)
        };
        // Capability flags: a function the model description says is not provided must fail.
        let state_exp = state_exp.or_else(|| {
            let flag = match func {
                "fmi2GetFMUstate" | "fmi2SetFMUstate" | "fmi2FreeFMUstate" => {
                    Some(self.md.can_get_and_set_fmu_state)
                }
                "fmi2SerializedFMUstateSize"
                | "fmi2SerializeFMUstate"
                | "fmi2DeSerializeFMUstate" => Some(self.md.can_serialize_fmu_state),
                _ => None,
            };
            (flag == Some(false)).then(|| {
                Expect::Fail(
                    "accepted-unsupported",
                    format!("{func}: its capability flag is false in modelDescription.xml"),
                )
            })
        });
        let status = match op {
            Op::Instantiate { .. } => {
                self.instantiate(op);
                return true;
            }
            Op::FreeInstance { .. } => {
                let c = self.comp(s);
                let f = self.api.free_instance;
                // SAFETY: `c` is NULL or a live component of this FMU.
                self.call(func, s, String::new(), self.bound(), Expect::Any, || {
                    unsafe { f(c) };
                    0
                });
                if let Some(i) = s {
                    let inst = self.slots[i].take().expect("occupied");
                    for h in &mut self.handles {
                        if h.owner == (i, inst.generation) {
                            h.alive = false;
                        }
                    }
                }
                return true;
            }
            Op::SetDebugLogging {
                logging_on,
                categories,
                n,
                ..
            } => {
                let args: Vec<CArg> = categories
                    .as_ref()
                    .map(|c| c.iter().map(CArg::new).collect())
                    .unwrap_or_default();
                let ptrs: Vec<*const c_char> = args.iter().map(|a| a.ptr()).collect();
                let n = if categories.is_some() { ptrs.len() } else { *n };
                let mut exp = state_exp.unwrap_or(Expect::Any);
                if matches!(exp, Expect::Any) {
                    if categories.is_none() && n > 0 {
                        exp = Expect::Fail(
                            "accepted-null-pointer",
                            format!("categories = NULL with nCategories = {n}"),
                        );
                    } else if ptrs.iter().any(|p| p.is_null()) {
                        exp = Expect::Fail("accepted-null-pointer", "a NULL category name".into());
                    }
                }
                let arr = if categories.is_some() {
                    ptrs.as_ptr()
                } else {
                    std::ptr::null()
                };
                let (c, f, lo) = (self.comp(s), self.api.set_debug_logging, *logging_on);
                let desc = format!("loggingOn={lo}, n={n}, categories={categories:?}");
                // SAFETY: `arr` holds `n` pointers when non-NULL.
                self.call(func, s, desc, self.bound(), exp, || unsafe {
                    f(c, lo, n, arr)
                })
            }
            Op::SetupExperiment {
                tolerance_defined,
                tolerance,
                start,
                stop_defined,
                stop,
                ..
            } => {
                let (c, f) = (self.comp(s), self.api.setup_experiment);
                let (td, tol, t0, sd, t1) =
                    (*tolerance_defined, *tolerance, *start, *stop_defined, *stop);
                let desc = format!(
                    "toleranceDefined={td}, tolerance={}, startTime={}, stopTimeDefined={sd}, stopTime={}",
                    fmt_f(tol),
                    fmt_f(t0),
                    fmt_f(t1)
                );
                let st = self.call(
                    func,
                    s,
                    desc,
                    self.bound(),
                    state_exp.unwrap_or(Expect::Any),
                    || unsafe { f(c, td, tol, t0, sd, t1) },
                );
                if st <= 1 {
                    if let Some(inst) = s.and_then(|i| self.slots[i].as_mut()) {
                        inst.start = t0;
                        inst.t = Some(t0);
                        inst.stop = (sd != 0).then_some(t1);
                    }
                }
                st
            }
            Op::EnterInitializationMode { .. } => {
                let f = self.api.enter_initialization_mode;
                self.component_call(func, s, f, state_exp, |inst| {
                    inst.state = MState::InitializationMode;
                })
            }
            Op::ExitInitializationMode { .. } => {
                let f = self.api.exit_initialization_mode;
                self.component_call(func, s, f, state_exp, |inst| {
                    inst.state = MState::StepComplete;
                    inst.t = Some(inst.start);
                    inst.terminated = Some(false);
                })
            }
            Op::Terminate { .. } => {
                let f = self.api.terminate;
                self.component_call(func, s, f, state_exp, |inst| {
                    inst.state = MState::Terminated;
                })
            }
            Op::Reset { .. } => {
                let f = self.api.reset;
                self.component_call(func, s, f, state_exp, |inst| {
                    inst.state = MState::Instantiated;
                    inst.pre_error = None;
                    inst.strings.clear();
                    inst.t = Some(0.0);
                    inst.start = 0.0;
                    inst.stop = None;
                    inst.terminated = None;
                })
            }
            Op::GetReal {
                vrs,
                null_vr,
                null_value,
                ..
            } => self.get_values(
                func,
                s,
                BaseType::Real,
                vrs,
                *null_vr,
                *null_value,
                state_exp,
            ),
            Op::GetInteger {
                vrs,
                null_vr,
                null_value,
                ..
            } => self.get_values(
                func,
                s,
                BaseType::Integer,
                vrs,
                *null_vr,
                *null_value,
                state_exp,
            ),
            Op::GetBoolean {
                vrs,
                null_vr,
                null_value,
                ..
            } => self.get_values(
                func,
                s,
                BaseType::Boolean,
                vrs,
                *null_vr,
                *null_value,
                state_exp,
            ),
            Op::GetString {
                vrs,
                null_vr,
                null_value,
                ..
            } => self.get_values(
                func,
                s,
                BaseType::String,
                vrs,
                *null_vr,
                *null_value,
                state_exp,
            ),
            Op::SetReal {
                vrs,
                values,
                null_vr,
                null_value,
                ..
            } => {
                let vals: Vec<f64> = vrs
                    .iter()
                    .zip(values)
                    .map(|(&vr, &v)| self.resolve_real(vr, v))
                    .collect();
                self.set_values(
                    func,
                    s,
                    BaseType::Real,
                    vrs,
                    &vals,
                    *null_vr,
                    *null_value,
                    state_exp,
                )
            }
            Op::SetInteger {
                vrs,
                values,
                null_vr,
                null_value,
                ..
            } => {
                let vals: Vec<f64> = values.iter().map(|&v| f64::from(v)).collect();
                self.set_values(
                    func,
                    s,
                    BaseType::Integer,
                    vrs,
                    &vals,
                    *null_vr,
                    *null_value,
                    state_exp,
                )
            }
            Op::SetBoolean {
                vrs,
                values,
                null_vr,
                null_value,
                ..
            } => {
                let vals: Vec<f64> = values.iter().map(|&v| f64::from(v)).collect();
                self.set_values(
                    func,
                    s,
                    BaseType::Boolean,
                    vrs,
                    &vals,
                    *null_vr,
                    *null_value,
                    state_exp,
                )
            }
            Op::SetString {
                vrs,
                values,
                null_vr,
                null_value,
                ..
            } => {
                let args: Vec<CArg> = values.iter().map(CArg::new).collect();
                let ptrs: Vec<*const c_char> = args.iter().map(|a| a.ptr()).collect();
                let n = vrs.len().min(ptrs.len());
                let exp = state_exp.unwrap_or_else(|| {
                    match self.value_expect(
                        BaseType::String,
                        s,
                        &vrs[..n],
                        &[],
                        *null_vr || *null_value,
                        true,
                    ) {
                        Expect::Any => Self::string_values_expect(&vrs[..n], &values[..n]),
                        e => e,
                    }
                });
                let vp = if *null_vr {
                    std::ptr::null()
                } else {
                    vrs.as_ptr()
                };
                let pp = if *null_value {
                    std::ptr::null()
                } else {
                    ptrs.as_ptr()
                };
                let (c, f) = (self.comp(s), self.api.set_string);
                let desc = format!(
                    "vr={:?}, n={n}, value={values:?}{}",
                    &vrs[..n],
                    nulls(*null_vr, *null_value)
                );
                // SAFETY: arrays hold `n` elements when non-NULL.
                let st = self.call(func, s, desc, self.bound(), exp, || unsafe {
                    f(c, vp, n, pp)
                });
                if let Some(inst) = s.and_then(|i| self.slots[i].as_mut()) {
                    for (&vr, v) in vrs[..n].iter().zip(&values[..n]) {
                        match (st <= 1 && !*null_vr && !*null_value, v) {
                            (true, Str::Text(t)) => {
                                inst.strings.insert(vr, t.replace('\0', " "));
                            }
                            _ => {
                                inst.strings.remove(&vr);
                            }
                        }
                    }
                }
                st
            }
            Op::GetFmuState { out, .. } => return self.get_fmu_state(func, s, *out, state_exp),
            Op::SetFmuState { handle, .. } => {
                let (ptr, hmeta, invalid) = match handle {
                    Handle::Null => (std::ptr::null_mut(), None, None),
                    Handle::Live(k) => match self.live_index(*k) {
                        Some(i) => (
                            *self.handles[i].ptr,
                            Some(self.handles[i].meta),
                            self.handles[i].invalid.clone(),
                        ),
                        None => return false,
                    },
                };
                let exp = state_exp.unwrap_or_else(|| {
                    if ptr.is_null() {
                        Expect::Fail("accepted-null-pointer", "FMUstate = NULL".into())
                    } else if let Some(why) = invalid {
                        Expect::Fail("accepted-invalid-state", why)
                    } else {
                        Expect::Any
                    }
                });
                let (c, f) = (self.comp(s), self.api.set_fmu_state);
                let desc = format!("FMUstate={handle:?} ({ptr:p})");
                let st = self.call(func, s, desc, self.bound(), exp, || unsafe { f(c, ptr) });
                if st <= 1 {
                    if let (Some(inst), Some(m)) = (s.and_then(|i| self.slots[i].as_mut()), hmeta) {
                        inst.pre_error = None;
                        inst.strings.clear();
                        match m {
                            Some(m) => {
                                inst.state = m.state;
                                inst.t = m.t;
                                inst.start = m.start;
                                inst.stop = m.stop;
                                inst.terminated = m.terminated;
                            }
                            None => {
                                inst.state = MState::Unknown;
                                inst.t = None;
                            }
                        }
                        if let Some(sl) = s {
                            self.after(func, sl, st);
                        }
                        return true;
                    }
                }
                st
            }
            Op::FreeFmuState { handle, .. } => {
                let idx = match handle {
                    Some(Handle::Live(k)) => match self.live_index(*k) {
                        Some(i) => Some(i),
                        None => return false,
                    },
                    _ => None,
                };
                let mut null_state: fmi2FMUstate = std::ptr::null_mut();
                let p: *mut fmi2FMUstate = match (handle, idx) {
                    (None, _) => std::ptr::null_mut(),
                    (Some(Handle::Null), _) => &mut null_state,
                    (_, Some(i)) => &mut *self.handles[i].ptr,
                    _ => unreachable!(),
                };
                let (c, f) = (self.comp(s), self.api.free_fmu_state);
                let desc = format!("FMUstate={handle:?}");
                let st = self.call(
                    func,
                    s,
                    desc,
                    self.bound(),
                    state_exp.unwrap_or(Expect::Any),
                    || unsafe { f(c, p) },
                );
                if st <= 1 {
                    if let Some(i) = idx {
                        self.handles[i].alive = false;
                        if !self.handles[i].ptr.is_null() {
                            self.violation(
                                "free-state-not-nulled",
                                func,
                                "fmi2FreeFMUstate returned OK but did not set *FMUstate to NULL"
                                    .into(),
                            );
                        }
                    }
                }
                st
            }
            Op::SerializedSize {
                handle, null_size, ..
            } => {
                let (ptr, idx) = match handle {
                    Handle::Null => (std::ptr::null_mut(), None),
                    Handle::Live(k) => match self.live_index(*k) {
                        Some(i) => (*self.handles[i].ptr, Some(i)),
                        None => return false,
                    },
                };
                let exp = state_exp.unwrap_or_else(|| {
                    if ptr.is_null() || *null_size {
                        Expect::Fail("accepted-null-pointer", "NULL FMUstate or size".into())
                    } else {
                        Expect::Any
                    }
                });
                let mut size: usize = 0;
                let sp: *mut usize = if *null_size {
                    std::ptr::null_mut()
                } else {
                    &mut size
                };
                let (c, f) = (self.comp(s), self.api.serialized_fmu_state_size);
                let desc = format!(
                    "FMUstate={handle:?}{}",
                    if *null_size { ", size=NULL" } else { "" }
                );
                let st = self.call(func, s, desc, self.bound(), exp, || unsafe {
                    f(c, ptr, sp)
                });
                if st <= 1 && !*null_size {
                    if let Some(i) = idx {
                        self.handles[i].size = Some(size);
                    }
                }
                st
            }
            Op::Serialize {
                handle,
                size,
                null_buffer,
                ..
            } => {
                let (ptr, idx) = match handle {
                    Handle::Null => (std::ptr::null_mut(), None),
                    Handle::Live(k) => match self.live_index(*k) {
                        Some(i) if self.handles[i].size.is_some() => {
                            (*self.handles[i].ptr, Some(i))
                        }
                        _ => return false,
                    },
                };
                let need = idx.and_then(|i| self.handles[i].size).unwrap_or(64);
                let n = match size {
                    SerSize::Exact => need,
                    SerSize::Minus(k) => need.saturating_sub((*k).max(1)),
                    SerSize::Plus(k) => need + k,
                };
                const CANARY: usize = 64;
                let mut buf = vec![0xA5u8; n + CANARY];
                let exp = state_exp.unwrap_or_else(|| {
                    if ptr.is_null() {
                        Expect::Fail("accepted-null-pointer", "FMUstate = NULL".into())
                    } else if *null_buffer && n > 0 {
                        Expect::Fail(
                            "accepted-null-pointer",
                            format!("serializedState = NULL with size = {n}"),
                        )
                    } else if n < need {
                        Expect::Fail(
                            "accepted-small-buffer",
                            format!("size = {n} < fmi2SerializedFMUstateSize = {need}"),
                        )
                    } else {
                        Expect::Any
                    }
                });
                let bp: *mut fmi2Byte = if *null_buffer {
                    std::ptr::null_mut()
                } else {
                    buf.as_mut_ptr().cast()
                };
                let (c, f) = (self.comp(s), self.api.serialize_fmu_state);
                let desc = format!(
                    "FMUstate={handle:?}, size={n} (needed {need}){}",
                    if *null_buffer {
                        ", serializedState=NULL"
                    } else {
                        ""
                    }
                );
                let st = self.call(func, s, desc, self.bound(), exp, || unsafe {
                    f(c, ptr, bp, n)
                });
                if !*null_buffer && buf[n..].iter().any(|&b| b != 0xA5) {
                    self.violation(
                        "buffer-overrun",
                        func,
                        format!("wrote past serializedState[{n}]"),
                    );
                }
                if st <= 1 && !*null_buffer && n >= need {
                    if let Some(i) = idx {
                        buf.truncate(need);
                        let meta = self.handles[i].meta;
                        self.blobs.push(Blob { bytes: buf, meta });
                        if self.cfg.verbose {
                            let b = &self.blobs.last().expect("pushed").bytes;
                            let show = String::from_utf8_lossy(&b[..b.len().min(400)]);
                            println!(
                                "    serialized {} bytes: {show}{}",
                                b.len(),
                                if b.len() > 400 { "…" } else { "" }
                            );
                        }
                    }
                }
                st
            }
            Op::DeSerialize {
                blob,
                corruption,
                null_buffer,
                out,
                ..
            } => {
                return self.deserialize(func, s, *blob, corruption, *null_buffer, *out, state_exp)
            }
            Op::GetDirectionalDerivative {
                n_unknown,
                n_known,
                null_arrays,
                ..
            } => {
                let (nu, nk) = (*n_unknown, *n_known);
                let vr_u = self.real_vrs_of("output", nu);
                let vr_k = self.real_vrs_of("input", nk);
                let dk = vec![1.0; nk];
                let mut du = vec![0.0; nu];
                let exp = state_exp.unwrap_or_else(|| {
                    self.unsupported_expect(func, nu + nk, self.md.provides_directional_derivative)
                });
                let na = *null_arrays;
                let (c, f) = (self.comp(s), self.api.get_directional_derivative);
                let desc = format!(
                    "nUnknown={nu}, nKnown={nk}{}",
                    if na { ", arrays NULL" } else { "" }
                );
                self.call(func, s, desc, self.bound(), exp, || unsafe {
                    if na {
                        f(
                            c,
                            std::ptr::null(),
                            nu,
                            std::ptr::null(),
                            nk,
                            std::ptr::null(),
                            std::ptr::null_mut(),
                        )
                    } else {
                        f(
                            c,
                            vr_u.as_ptr(),
                            nu,
                            vr_k.as_ptr(),
                            nk,
                            dk.as_ptr(),
                            du.as_mut_ptr(),
                        )
                    }
                })
            }
            Op::SetRealInputDerivatives { n, null_arrays, .. }
            | Op::GetRealOutputDerivatives { n, null_arrays, .. } => {
                let set = matches!(op, Op::SetRealInputDerivatives { .. });
                let caus = if set { "input" } else { "output" };
                let vrs = self.real_vrs_of(caus, *n);
                let n = vrs.len();
                let order = vec![1i32; n];
                let mut vals = vec![0.0f64; n];
                let capable = if set {
                    self.md.can_interpolate_inputs
                } else {
                    self.md.max_output_derivative_order > 0
                };
                let exp = state_exp.unwrap_or_else(|| self.unsupported_expect(func, n, capable));
                let na = *null_arrays;
                let c = self.comp(s);
                let desc = format!("nvr={n}, order=1{}", if na { ", arrays NULL" } else { "" });
                if set {
                    let f = self.api.set_real_input_derivatives;
                    self.call(func, s, desc, self.bound(), exp, || unsafe {
                        if na {
                            f(c, std::ptr::null(), n, std::ptr::null(), std::ptr::null())
                        } else {
                            f(c, vrs.as_ptr(), n, order.as_ptr(), vals.as_ptr())
                        }
                    })
                } else {
                    let f = self.api.get_real_output_derivatives;
                    self.call(func, s, desc, self.bound(), exp, || unsafe {
                        if na {
                            f(
                                c,
                                std::ptr::null(),
                                n,
                                std::ptr::null(),
                                std::ptr::null_mut(),
                            )
                        } else {
                            f(c, vrs.as_ptr(), n, order.as_ptr(), vals.as_mut_ptr())
                        }
                    })
                }
            }
            Op::DoStep {
                tc,
                h,
                no_set_prior,
                ..
            } => return self.do_step(func, s, *tc, *h, *no_set_prior, state_exp),
            Op::CancelStep { .. } => {
                let exp = state_exp.unwrap_or_else(|| {
                    Expect::Fail(
                        "accepted-illegal-state",
                        "fmi2CancelStep without a pending fmi2DoStep".into(),
                    )
                });
                let (c, f) = (self.comp(s), self.api.cancel_step);
                self.call(func, s, String::new(), self.bound(), exp, || unsafe {
                    f(c)
                })
            }
            Op::GetStatus {
                kind, null_value, ..
            }
            | Op::GetRealStatus {
                kind, null_value, ..
            }
            | Op::GetIntegerStatus {
                kind, null_value, ..
            }
            | Op::GetBooleanStatus {
                kind, null_value, ..
            }
            | Op::GetStringStatus {
                kind, null_value, ..
            } => {
                return self.status_query(op, func, s, *kind, *null_value, state_exp);
            }
            Op::GetTypesPlatform | Op::GetVersion => {
                let (want, f) = if matches!(op, Op::GetTypesPlatform) {
                    ("default", self.api.get_types_platform)
                } else {
                    ("2.0", self.api.get_version)
                };
                let mut got: Option<String> = None;
                self.call(func, None, String::new(), self.bound(), Expect::Any, || {
                    // SAFETY: returns a static NUL-terminated string (or NULL).
                    let p = unsafe { f() };
                    got = (!p.is_null())
                        .then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
                    0
                });
                if got.as_deref() != Some(want) {
                    self.violation(
                        "wrong-platform-or-version",
                        func,
                        format!("returned {got:?}, expected {want:?}"),
                    );
                }
                return true;
            }
            Op::ProbeStart { .. } | Op::ProbeCheck { .. } => unreachable!("handled above"),
        };
        if let Some(sl) = s {
            self.after(func, sl, status);
        }
        true
    }

    fn real_vrs_of(&self, causality: &str, n: usize) -> Vec<u32> {
        let all: Vec<u32> = self
            .md
            .vars_of(BaseType::Real)
            .filter(|v| v.causality == causality)
            .map(|v| v.vr)
            .collect();
        all.iter()
            .copied()
            .cycle()
            .take(if all.is_empty() { 0 } else { n })
            .collect()
    }

    fn unsupported_expect(&self, func: &str, n: usize, capable: bool) -> Expect {
        if !capable && n > 0 {
            Expect::Fail(
                "accepted-unsupported",
                format!("{func}: the capability flag is false in modelDescription.xml"),
            )
        } else {
            Expect::Any
        }
    }

    fn resolve_real(&self, vr: u32, v: RealVal) -> f64 {
        let var = self.md.var_by_vr(BaseType::Real, vr);
        let (min, max, start) = var.map_or((None, None, None), |v| (v.min, v.max, v.start_f64()));
        let start = start.unwrap_or(0.0);
        match v {
            RealVal::Num(x) => x,
            RealVal::Start => start,
            RealVal::Min => min.unwrap_or(-1e308),
            RealVal::Max => max.unwrap_or(1e308),
            RealVal::BelowMin => min.map_or(-1e308, |m| m - (m.abs() * 1e-9).max(1e-300)),
            RealVal::AboveMax => max.map_or(1e308, |m| m + (m.abs() * 1e-9).max(1e-300)),
            RealVal::InRange(f) => {
                let span = (start.abs() + 1.0) * 2.0;
                let lo =
                    min.unwrap_or_else(|| max.map_or(start - span / 2.0, |m| m.min(start) - span));
                let hi = max.unwrap_or_else(|| lo.max(start) + span);
                (lo + f * (hi - lo)).clamp(lo, hi)
            }
        }
    }

    /// The value-level expectation of a get or set (the state allows the call).
    fn value_expect(
        &self,
        base: BaseType,
        s: Option<usize>,
        vrs: &[u32],
        values: &[f64],
        any_null: bool,
        set: bool,
    ) -> Expect {
        if any_null && !vrs.is_empty() {
            return Expect::Fail(
                "accepted-null-array",
                format!("a NULL array with nvr = {}", vrs.len()),
            );
        }
        let state = s.and_then(|s| self.slots[s].as_ref()).map(|i| i.state);
        for (k, &vr) in vrs.iter().enumerate() {
            let Some(var) = self.md.var_by_vr(base, vr) else {
                return Expect::Fail(
                    "accepted-unknown-vr",
                    format!("{base:?} value reference {vr} is not in modelDescription.xml"),
                );
            };
            if !set {
                continue;
            }
            if !var.settable() {
                return Expect::Fail(
                    "accepted-non-settable",
                    format!("{} has causality {}", var.name, var.causality),
                );
            }
            if state == Some(MState::StepComplete) && !var.settable_at_communication_points() {
                return Expect::Fail(
                    "accepted-fixed-after-init",
                    format!(
                        "{} is a {} {} set after initialization",
                        var.name, var.variability, var.causality
                    ),
                );
            }
            let Some(&x) = values.get(k) else { continue };
            match base {
                BaseType::Real => {
                    if !x.is_finite() {
                        return Expect::Fail("accepted-non-finite", format!("{} = {x}", var.name));
                    }
                    if var.min.is_some_and(|m| x < m) || var.max.is_some_and(|m| x > m) {
                        return Expect::Fail(
                            "accepted-out-of-range",
                            format!(
                                "{} = {} outside [{:?}, {:?}]",
                                var.name,
                                fmt_f(x),
                                var.min,
                                var.max
                            ),
                        );
                    }
                }
                BaseType::Integer => {
                    if let Some(items) = self.md.items_of(var) {
                        if !items.contains(&(x as i32)) {
                            return Expect::Fail(
                                "accepted-bad-enum",
                                format!(
                                    "{} = {x} is not an item of {:?} {items:?}",
                                    var.name, var.enumeration
                                ),
                            );
                        }
                    }
                    if var.min.is_some_and(|m| x < m) || var.max.is_some_and(|m| x > m) {
                        return Expect::Fail(
                            "accepted-out-of-range",
                            format!("{} = {x} outside [{:?}, {:?}]", var.name, var.min, var.max),
                        );
                    }
                }
                BaseType::Boolean | BaseType::String => {}
            }
        }
        Expect::Any
    }

    /// FMI 2.0 strings are NUL-terminated UTF-8: a NULL element or bytes that are not UTF-8
    /// cannot be a value.
    fn string_values_expect(vrs: &[u32], values: &[Str]) -> Expect {
        for (vr, v) in vrs.iter().zip(values) {
            match v {
                Str::Null => {
                    return Expect::Fail(
                        "accepted-null-string",
                        format!("fmi2SetString with value[] = NULL for vr {vr}"),
                    )
                }
                Str::Bytes(b) => {
                    let b: Vec<u8> = b.iter().copied().filter(|&c| c != 0).collect();
                    if std::str::from_utf8(&b).is_err() {
                        return Expect::Fail(
                            "accepted-invalid-utf8",
                            format!("fmi2SetString with bytes {b:?} (not UTF-8) for vr {vr}"),
                        );
                    }
                }
                Str::Text(_) => {}
            }
        }
        Expect::Any
    }

    /// After an fmi2GetString that returned fmi2OK/fmi2Warning: every element points to UTF-8
    /// text, and a value the instance is known to hold is returned unchanged.
    ///
    /// # Safety
    /// `out[k]` holds what the FMU wrote into the k-th `fmi2String` (or NULL).
    unsafe fn check_strings(
        &mut self,
        func: &'static str,
        s: Option<usize>,
        vrs: &[u32],
        out: &[u64],
    ) {
        let known = s
            .and_then(|i| self.slots[i].as_ref())
            .map(|i| i.strings.clone())
            .unwrap_or_default();
        for (k, &vr) in vrs.iter().enumerate() {
            let p = out[k] as usize as *const c_char;
            if p.is_null() {
                self.violation(
                    "getstring-null",
                    func,
                    format!("returned OK with value[{k}] = NULL (vr {vr})"),
                );
                continue;
            }
            let text = CStr::from_ptr(p).to_bytes();
            match std::str::from_utf8(text) {
                Err(_) => self.violation(
                    "getstring-not-utf8",
                    func,
                    format!("value[{k}] (vr {vr}) is not UTF-8: {text:?}"),
                ),
                Ok(t) => {
                    if let Some(want) = known.get(&vr) {
                        if t != want {
                            self.violation(
                                "getstring-mismatch",
                                func,
                                format!(
                                    "vr {vr} = {t:?}, but {want:?} was set (fmi2OK) and nothing changed it"
                                ),
                            );
                        }
                    }
                }
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn get_values(
        &mut self,
        func: &'static str,
        s: Option<usize>,
        base: BaseType,
        vrs: &[u32],
        null_vr: bool,
        null_value: bool,
        state_exp: Option<Expect>,
    ) -> u32 {
        let n = vrs.len();
        let exp = state_exp
            .unwrap_or_else(|| self.value_expect(base, s, vrs, &[], null_vr || null_value, false));
        // 8 bytes per element holds any of fmi2Real, fmi2Integer, fmi2Boolean, fmi2String.
        let mut out = vec![0u64; n.max(1)];
        let vp = if null_vr {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let op = if null_value {
            std::ptr::null_mut()
        } else {
            out.as_mut_ptr()
        };
        let c = self.comp(s);
        let desc = format!("vr={vrs:?}, n={n}{}", nulls(null_vr, null_value));
        let api = self.api;
        let st = self.call(func, s, desc, self.bound(), exp, || unsafe {
            match base {
                BaseType::Real => (api.get_real)(c, vp, n, op.cast()),
                BaseType::Integer => (api.get_integer)(c, vp, n, op.cast()),
                BaseType::Boolean => (api.get_boolean)(c, vp, n, op.cast()),
                BaseType::String => (api.get_string)(c, vp, n, op.cast()),
            }
        });
        if base == BaseType::String && st <= 1 && !null_value && !null_vr {
            // SAFETY: the FMU wrote `n` fmi2String pointers (or left the zeros).
            unsafe { self.check_strings(func, s, vrs, &out[..n]) };
        }
        if base == BaseType::Real && st <= 1 && !null_value {
            let vals: Vec<f64> = out[..n].iter().map(|&x| f64::from_bits(x)).collect();
            if self.cfg.verbose && n > 0 {
                let shown: Vec<String> = vals.iter().take(12).map(|&x| fmt_f(x)).collect();
                println!(
                    "    values: [{}{}]",
                    shown.join(", "),
                    if n > 12 { ", …" } else { "" }
                );
            }
            if let Some((k, x)) = vals.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                let name = self
                    .md
                    .var_by_vr(BaseType::Real, vrs[k])
                    .map_or("?".into(), |v| v.name.clone());
                self.violation(
                    "getreal-non-finite",
                    func,
                    format!(
                        "{} returned with {name} (vr {}) = {x}",
                        api::status_name(st),
                        vrs[k]
                    ),
                );
            }
            // The independent variable tells the FMU's time.
            if let (Some(tvr), Some(i)) = (self.md.time_vr(), s) {
                if let Some(k) = vrs.iter().position(|&v| v == tvr) {
                    let tf = vals[k];
                    let inst = self.slots[i].as_mut().expect("called");
                    if matches!(
                        inst.state,
                        MState::StepComplete
                            | MState::StepFailed
                            | MState::Terminated
                            | MState::InitializationMode
                            | MState::Unknown
                    ) {
                        match inst.t {
                            Some(t)
                                if inst.state != MState::Unknown
                                    && (tf - t).abs() > 1e-9 * t.abs().max(1.0) =>
                            {
                                let msg = format!("time = {tf} but the model expects {t}");
                                inst.t = Some(tf);
                                self.violation("time-mismatch", func, msg);
                            }
                            _ => inst.t = Some(tf),
                        }
                    }
                }
            }
        }
        st
    }

    #[allow(clippy::too_many_arguments)]
    fn set_values(
        &mut self,
        func: &'static str,
        s: Option<usize>,
        base: BaseType,
        vrs: &[u32],
        vals: &[f64],
        null_vr: bool,
        null_value: bool,
        state_exp: Option<Expect>,
    ) -> u32 {
        let n = vrs.len().min(vals.len());
        let exp = state_exp.unwrap_or_else(|| {
            self.value_expect(base, s, &vrs[..n], vals, null_vr || null_value, true)
        });
        let vp = if null_vr {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let c = self.comp(s);
        let api = self.api;
        let shown: Vec<String> = vals[..n].iter().map(|&x| fmt_f(x)).collect();
        let desc = format!(
            "vr={:?}, n={n}, value=[{}]{}",
            &vrs[..n],
            shown.join(", "),
            nulls(null_vr, null_value)
        );
        let ints: Vec<i32> = vals.iter().map(|&x| x as i32).collect();
        self.call(func, s, desc, self.bound(), exp, || unsafe {
            match base {
                BaseType::Real => (api.set_real)(
                    c,
                    vp,
                    n,
                    if null_value {
                        std::ptr::null()
                    } else {
                        vals.as_ptr()
                    },
                ),
                BaseType::Integer => (api.set_integer)(
                    c,
                    vp,
                    n,
                    if null_value {
                        std::ptr::null()
                    } else {
                        ints.as_ptr()
                    },
                ),
                BaseType::Boolean => (api.set_boolean)(
                    c,
                    vp,
                    n,
                    if null_value {
                        std::ptr::null()
                    } else {
                        ints.as_ptr()
                    },
                ),
                BaseType::String => unreachable!("SetString has its own arm"),
            }
        })
    }

    fn get_fmu_state(
        &mut self,
        func: &'static str,
        s: Option<usize>,
        out: StateOut,
        state_exp: Option<Expect>,
    ) -> bool {
        let idx = match out {
            StateOut::Overwrite(k) => match self.live_index(k) {
                Some(i) => Some(i),
                None => return false,
            },
            _ => None,
        };
        let exp = state_exp.unwrap_or_else(|| {
            if out == StateOut::NullPointer {
                Expect::Fail("accepted-null-pointer", "FMUstate* = NULL".into())
            } else {
                Expect::Any
            }
        });
        let mut fresh: Box<fmi2FMUstate> = Box::new(std::ptr::null_mut());
        let p: *mut fmi2FMUstate = match (out, idx) {
            (StateOut::NullPointer, _) => std::ptr::null_mut(),
            (_, Some(i)) => &mut *self.handles[i].ptr,
            _ => &mut *fresh,
        };
        let (c, f) = (self.comp(s), self.api.get_fmu_state);
        let st = self.call(func, s, format!("{out:?}"), self.bound(), exp, || unsafe {
            f(c, p)
        });
        if let Some(sl) = s {
            self.after(func, sl, st);
        }
        if st <= 1 && out != StateOut::NullPointer {
            let (meta, owner) = match s.and_then(|i| self.slots[i].as_ref().map(|x| (i, x))) {
                Some((i, inst)) => (Some(inst.meta()), (i, inst.generation)),
                None => (None, (9, 0)),
            };
            match idx {
                Some(i) => {
                    self.handles[i].meta = meta;
                    self.handles[i].size = None;
                    self.handles[i].invalid = None;
                }
                None if !fresh.is_null() => self.handles.push(StateHandle {
                    ptr: fresh,
                    alive: true,
                    owner,
                    meta,
                    size: None,
                    invalid: None,
                }),
                None => self.violation(
                    "null-state-returned",
                    func,
                    "fmi2GetFMUstate returned OK and a NULL state".into(),
                ),
            }
        }
        true
    }

    #[allow(clippy::too_many_arguments)]
    fn deserialize(
        &mut self,
        func: &'static str,
        s: Option<usize>,
        blob: usize,
        corruption: &Corruption,
        null_buffer: bool,
        out: StateOut,
        state_exp: Option<Expect>,
    ) -> bool {
        let needs_blob = !matches!(corruption, Corruption::Empty);
        if needs_blob && self.blobs.is_empty() {
            return false;
        }
        let idx = match out {
            StateOut::Overwrite(k) => match self.live_index(k) {
                Some(i) => Some(i),
                None => return false,
            },
            _ => None,
        };
        let (orig, orig_meta) = if self.blobs.is_empty() {
            (Vec::new(), None)
        } else {
            let b = &self.blobs[blob % self.blobs.len()];
            (b.bytes.clone(), b.meta)
        };
        let layout = split_state(&orig);
        let mut bytes = orig.clone();
        // What the corruption must give: Some(true) = must be rejected.
        let must_reject: Option<bool> = match corruption {
            Corruption::None => Some(false),
            Corruption::Empty => {
                bytes.clear();
                Some(true)
            }
            Corruption::Truncate(f) => {
                let k = ((orig.len() as f64 * f.clamp(0.0, 1.0)) as usize)
                    .min(orig.len().saturating_sub(1));
                bytes.truncate(k);
                Some(true)
            }
            Corruption::FlipHeader(pos, bit) => match layout {
                Some((hl, _)) => {
                    bytes[pos % (hl - 1)] ^= 1 << (bit % 8);
                    Some(true)
                }
                None => {
                    let l = bytes.len();
                    bytes[pos % l] ^= 1 << (bit % 8);
                    None
                }
            },
            Corruption::FlipBody(frac, bit) => match &layout {
                Some((hl, _)) => {
                    let body_len = orig.len() - hl;
                    let p = hl
                        + ((body_len as f64 * frac.clamp(0.0, 0.999_999)) as usize)
                            .min(body_len - 1);
                    bytes[p] ^= 1 << (bit % 8);
                    // Must be rejected when the body is no longer JSON at all (or always,
                    // for an integrity-protected format).
                    (self.cfg.state_integrity
                        || serde_json::from_slice::<serde_json::Value>(&bytes[*hl..]).is_err())
                    .then_some(true)
                }
                None => None,
            },
            Corruption::NumberToString(k) => match &layout {
                Some((hl, v)) => {
                    let mut v = v.clone();
                    let count = count_numbers(&v);
                    if count == 0 {
                        return false;
                    }
                    replace_number(&mut v, &mut (k % count));
                    bytes.truncate(*hl);
                    bytes.extend(serde_json::to_vec(&v).expect("a JSON value"));
                    Some(true)
                }
                None => return false,
            },
            Corruption::BogusModelState => match &layout {
                Some((hl, v)) if v.get("model_state").is_some() => {
                    let mut v = v.clone();
                    v["model_state"] = serde_json::Value::String("Bogus".into());
                    bytes.truncate(*hl);
                    bytes.extend(serde_json::to_vec(&v).expect("a JSON value"));
                    Some(true)
                }
                _ => return false,
            },
            Corruption::InvalidParameter => match &layout {
                Some((hl, v)) if v.pointer("/model/params/vehicle/mass_kg").is_some() => {
                    let mut v = v.clone();
                    if let Some(x) = v.pointer_mut("/model/params/vehicle/mass_kg") {
                        *x = serde_json::json!(-1.0);
                    }
                    bytes.truncate(*hl);
                    bytes.extend(serde_json::to_vec(&v).expect("a JSON value"));
                    None
                }
                _ => return false,
            },
            Corruption::OtherModel => match &layout {
                Some((hl, _)) => {
                    let header = String::from_utf8_lossy(&orig[..*hl]).to_string();
                    let other = match header.rsplit_once(' ') {
                        Some((a, _)) => format!("{a} SomeOtherModel\n"),
                        None => "SomeOtherModel\n".into(),
                    };
                    let mut b = other.into_bytes();
                    b.extend_from_slice(&orig[*hl..]);
                    bytes = b;
                    Some(true)
                }
                None => return false,
            },
        };
        let n = bytes.len();
        let exp = state_exp.unwrap_or_else(|| {
            if out == StateOut::NullPointer {
                Expect::Fail("accepted-null-pointer", "FMUstate* = NULL".into())
            } else if null_buffer && n > 0 {
                Expect::Fail(
                    "accepted-null-pointer",
                    format!("serializedState = NULL with size {n}"),
                )
            } else if must_reject == Some(true) {
                Expect::Fail(
                    "accepted-corrupt-state",
                    format!("{corruption:?} of a {}-byte serialized state", orig.len()),
                )
            } else if must_reject == Some(false) && !null_buffer {
                Expect::Ok(
                    "valid-state-rejected",
                    "an unmodified serialization by this FMU".into(),
                )
            } else {
                Expect::Any
            }
        });
        let mut fresh: Box<fmi2FMUstate> = Box::new(std::ptr::null_mut());
        let p: *mut fmi2FMUstate = match (out, idx) {
            (StateOut::NullPointer, _) => std::ptr::null_mut(),
            (_, Some(i)) => &mut *self.handles[i].ptr,
            _ => &mut *fresh,
        };
        let bp: *const fmi2Byte = if null_buffer {
            std::ptr::null()
        } else {
            bytes.as_ptr().cast()
        };
        let (c, f) = (self.comp(s), self.api.de_serialize_fmu_state);
        let desc = format!(
            "blob {} ({} bytes), {corruption:?}, size={n}{}, {out:?}",
            blob % self.blobs.len().max(1),
            orig.len(),
            if null_buffer {
                ", serializedState=NULL"
            } else {
                ""
            }
        );
        let st = self.call(func, s, desc, self.bound(), exp, || unsafe {
            f(c, bp, n, p)
        });
        if let Some(sl) = s {
            self.after(func, sl, st);
        }
        if st <= 1 && out != StateOut::NullPointer {
            let meta = if must_reject == Some(false) {
                orig_meta
            } else {
                split_state(&bytes).and_then(|(_, v)| meta_from_json(&v))
            };
            let owner = s
                .and_then(|i| self.slots[i].as_ref().map(|x| (i, x.generation)))
                .unwrap_or((9, 0));
            let invalid = matches!(corruption, Corruption::InvalidParameter).then(|| {
                "deserialized from a state with vehicle.mass = -1 (declared min 1e-6)".to_string()
            });
            match idx {
                Some(i) => {
                    self.handles[i].meta = meta;
                    self.handles[i].size = None;
                    self.handles[i].invalid = invalid;
                }
                None if !fresh.is_null() => self.handles.push(StateHandle {
                    ptr: fresh,
                    alive: true,
                    owner,
                    meta,
                    size: None,
                    invalid,
                }),
                None => self.violation(
                    "null-state-returned",
                    func,
                    "fmi2DeSerializeFMUstate returned OK and a NULL state".into(),
                ),
            }
        }
        true
    }

    fn do_step(
        &mut self,
        func: &'static str,
        s: Option<usize>,
        tc: Tc,
        h: f64,
        nsp: i32,
        state_exp: Option<Expect>,
    ) -> bool {
        let inst = s.and_then(|i| self.slots[i].as_ref());
        let t = inst.and_then(|i| i.t);
        let tcv = match tc {
            Tc::Current => t.unwrap_or(0.0),
            Tc::Offset(x) => t.unwrap_or(0.0) + x,
            Tc::Abs(x) => x,
        };
        let exp = state_exp.unwrap_or_else(|| {
            let stop = inst.and_then(|i| i.stop);
            if !h.is_finite() || h <= 0.0 {
                Expect::Fail(
                    "accepted-bad-step-size",
                    format!("communicationStepSize = {h}"),
                )
            } else if !tcv.is_finite() {
                Expect::Fail(
                    "accepted-wrong-tc",
                    format!("currentCommunicationPoint = {tcv}"),
                )
            } else if t.is_some_and(|t| (tcv - t).abs() > 1e-6 * t.abs().max(1.0)) {
                Expect::Fail(
                    "accepted-wrong-tc",
                    format!(
                        "currentCommunicationPoint = {tcv} but the FMU is at t = {}",
                        t.unwrap_or(0.0)
                    ),
                )
            } else if stop.is_some_and(|st| tcv + h > st + 1e-9 * st.abs().max(1.0)) {
                Expect::Fail(
                    "accepted-past-stop-time",
                    format!("tc + h = {} > stopTime = {}", tcv + h, stop.unwrap_or(0.0)),
                )
            } else {
                Expect::Any
            }
        });
        let bound = self.cfg.time_bound_ms
            + if h.is_finite() && h > 0.0 {
                self.cfg.step_ms_per_s * h.min(1e9)
            } else {
                0.0
            };
        let (c, f) = (self.comp(s), self.api.do_step);
        let desc = format!("currentCommunicationPoint={}, communicationStepSize={}, noSetFMUStatePriorToCurrentPoint={nsp}", fmt_f(tcv), fmt_f(h));
        let st = self.call(func, s, desc, bound, exp, || unsafe { f(c, tcv, h, nsp) });
        if let Some(i) = s {
            self.after(func, i, st);
            let inst = self.slots[i].as_mut().expect("called");
            match st {
                0 | 1 => {
                    if inst.state != MState::Unknown {
                        inst.state = MState::StepComplete;
                    }
                    inst.t = Some(tcv + h);
                }
                2 => {
                    inst.state = MState::StepFailed;
                    inst.t = None;
                    inst.terminated = None;
                }
                _ => {}
            }
        }
        true
    }

    fn status_query(
        &mut self,
        op: &Op,
        func: &'static str,
        s: Option<usize>,
        kind: u32,
        null_value: bool,
        state_exp: Option<Expect>,
    ) -> bool {
        let supported = match op {
            Op::GetRealStatus { .. } => kind == fmi2StatusKind_fmi2LastSuccessfulTime,
            Op::GetBooleanStatus { .. } => kind == fmi2StatusKind_fmi2Terminated,
            _ => false,
        };
        let exp = state_exp.unwrap_or_else(|| {
            if null_value {
                Expect::Any
            } else if supported {
                Expect::Ok(
                    "status-query-failed",
                    format!("{func}(kind {kind}) after a step"),
                )
            } else if kind <= 3 {
                Expect::Discard(format!(
                    "{func}(kind {kind}): this status cannot be provided"
                ))
            } else {
                Expect::Fail(
                    "accepted-bad-status-kind",
                    format!("status kind {kind} does not exist"),
                )
            }
        });
        let c = self.comp(s);
        let desc = format!(
            "kind={kind}{}",
            if null_value { ", value=NULL" } else { "" }
        );
        let mut real = f64::NAN;
        let mut int: i32 = -7;
        let mut status_v: u32 = 99;
        let mut string: *const c_char = std::ptr::null();
        let api = self.api;
        let st = self.call(func, s, desc, self.bound(), exp, || unsafe {
            match op {
                Op::GetStatus { .. } => (api.get_status)(
                    c,
                    kind,
                    if null_value {
                        std::ptr::null_mut()
                    } else {
                        &mut status_v
                    },
                ),
                Op::GetRealStatus { .. } => (api.get_real_status)(
                    c,
                    kind,
                    if null_value {
                        std::ptr::null_mut()
                    } else {
                        &mut real
                    },
                ),
                Op::GetIntegerStatus { .. } => (api.get_integer_status)(
                    c,
                    kind,
                    if null_value {
                        std::ptr::null_mut()
                    } else {
                        &mut int
                    },
                ),
                Op::GetBooleanStatus { .. } => (api.get_boolean_status)(
                    c,
                    kind,
                    if null_value {
                        std::ptr::null_mut()
                    } else {
                        &mut int
                    },
                ),
                _ => (api.get_string_status)(
                    c,
                    kind,
                    if null_value {
                        std::ptr::null_mut()
                    } else {
                        &mut string
                    },
                ),
            }
        });
        if let Some(i) = s {
            self.after(func, i, st);
            if st == 0 && supported && !null_value {
                let inst = self.slots[i].as_mut().expect("called");
                let known = inst.state != MState::Unknown;
                let mut bad = None;
                if matches!(op, Op::GetRealStatus { .. }) {
                    if self.cfg.verbose {
                        println!("    fmi2LastSuccessfulTime = {real}");
                    }
                    match inst.t {
                        Some(t) if known && (real - t).abs() > 1e-9 * t.abs().max(1.0) => {
                            bad = Some(format!("fmi2LastSuccessfulTime = {real}, expected {t}"));
                        }
                        _ if !real.is_finite() => {
                            bad = Some(format!("fmi2LastSuccessfulTime = {real}"))
                        }
                        _ => {}
                    }
                    if inst.t.is_none() || !known {
                        inst.t = Some(real);
                    }
                } else {
                    if self.cfg.verbose {
                        println!("    fmi2Terminated = {int}");
                    }
                    if known
                        && inst.state == MState::StepComplete
                        && int != 0
                        && inst.terminated == Some(false)
                    {
                        bad = Some(format!(
                            "fmi2Terminated = {int} in StepComplete after fmi2OK steps"
                        ));
                    }
                    inst.terminated = Some(int != 0);
                }
                if let Some(b) = bad {
                    self.violation("status-query-wrong-value", func, b);
                }
            }
        }
        true
    }

    fn probe(&mut self, slot: Slot, check: bool) -> bool {
        let Some(i) = slot.index() else { return false };
        let Some(inst) = self.slots[i].as_ref() else {
            return false;
        };
        if check && (inst.probe.is_none() || inst.touched) {
            return false;
        }
        if !allowed("fmi2GetReal", inst.state) {
            return false;
        }
        let vrs: Vec<u32> = self.md.vars_of(BaseType::Real).map(|v| v.vr).collect();
        let mut out = vec![0.0f64; vrs.len()];
        let (c, f, n) = (inst.comp, self.api.get_real, vrs.len());
        let desc = format!(
            "every Real ({n}), {} instance {}",
            if check { "check of" } else { "probe of" },
            slot.name()
        );
        let st = self.call(
            "fmi2GetReal",
            Some(i),
            desc,
            self.bound(),
            Expect::Any,
            || unsafe { f(c, vrs.as_ptr(), n, out.as_mut_ptr()) },
        );
        self.after("fmi2GetReal", i, st);
        let bits = real_bits(&out);
        let inst = self.slots[i].as_mut().expect("live");
        if check {
            let (st0, bits0) = inst.probe.take().expect("checked above");
            if st0 != st || bits0 != bits {
                let diff = bits0.iter().zip(&bits).position(|(a, b)| a != b);
                let what = match diff {
                    Some(k) if st0 == st => format!(
                        "{} changed from {} to {}",
                        self.md
                            .var_by_vr(BaseType::Real, vrs[k])
                            .map_or("?", |v| v.name.as_str()),
                        f64::from_bits(bits0[k]),
                        f64::from_bits(bits[k])
                    ),
                    _ => format!(
                        "status changed from {} to {}",
                        api::status_name(st0),
                        api::status_name(st)
                    ),
                };
                self.violation(
                    "instance-interference",
                    "fmi2GetReal",
                    format!("instance {} was not called, yet {what} while the other instance was called", slot.name()),
                );
            }
        } else {
            inst.probe = Some((st, bits));
            inst.touched = false;
        }
        true
    }

    fn instantiate(&mut self, op: &Op) {
        let Op::Instantiate {
            slot,
            name,
            fmu_type,
            guid,
            resources,
            callbacks,
            visible,
            logging_on,
        } = op
        else {
            unreachable!()
        };
        let Some(si) = slot.index() else { return };
        let env = self.next_env;
        self.next_env += 0x10;
        let cb = Box::new(api::callbacks(
            env,
            *callbacks != Callbacks::NullLogger,
            *callbacks != Callbacks::NullMemory,
        ));
        let name_c = CArg::new(name);
        let guid_c = match guid {
            Guid::Right => CArg::new(&Str::Text(self.md.guid.clone())),
            Guid::Wrong(s) => CArg::new(s),
        };
        let res_c = match resources {
            Resources::Right => CArg::new(&Str::Text(self.resource_uri.clone())),
            Resources::Odd(s) => CArg::new(s),
        };
        let bad = match name {
            Str::Null => Some("instanceName = NULL"),
            Str::Text(t) if t.is_empty() => Some("instanceName is empty"),
            _ => None,
        }
        .or((*fmu_type != fmi2Type_fmi2CoSimulation)
            .then_some("fmuType is not fmi2CoSimulation (a Co-Simulation-only FMU)"))
        .or(matches!(guid, Guid::Wrong(_)).then_some("fmuGUID differs from modelDescription.xml"))
        .or((*callbacks == Callbacks::NullPointer).then_some("functions = NULL"));
        let cbp: *const fmi2CallbackFunctions = if *callbacks == Callbacks::NullPointer {
            std::ptr::null()
        } else {
            &*cb
        };
        let f = self.api.instantiate;
        let (ty, vis, lo) = (*fmu_type, *visible, *logging_on);
        let desc = format!("instanceName={name:?}, fmuType={ty}, fmuGUID={guid:?}, fmuResourceLocation={resources:?}, functions={callbacks:?}, visible={vis}, loggingOn={lo}");
        let idx = self.calls;
        self.calls += 1;
        *self
            .by_function
            .entry("fmi2Instantiate".into())
            .or_default() += 1;
        self.progress(&format!(
            "P {idx} {} {} fmi2Instantiate\n",
            self.cfg.time_bound_ms.ceil() as u64,
            self.op_index
        ));
        let _ = api::take_log();
        let t0 = Instant::now();
        // SAFETY: every pointer is NULL or valid for the call; the callbacks outlive the instance.
        let comp = unsafe { f(name_c.ptr(), ty, guid_c.ptr(), res_c.ptr(), cbp, vis, lo) };
        let ms = t0.elapsed().as_secs_f64() * 1e3;
        let log = api::take_log();
        self.progress("D\n");
        if self.cfg.verbose {
            println!(
                "#{idx} [op {}] {} fmi2Instantiate({desc}) -> {comp:p} ({ms:.2} ms)",
                self.op_index,
                slot.name()
            );
            for m in &log {
                println!(
                    "    log env={:#x} status={} category={:?}: {}",
                    m.env,
                    api::status_name(m.status),
                    m.category.as_deref().unwrap_or("<NULL>"),
                    m.text
                );
            }
        }
        self.check_log("fmi2Instantiate", None, &log);
        for m in &log {
            if m.env != env {
                self.violation(
                    "log-wrong-environment",
                    "fmi2Instantiate",
                    format!("componentEnvironment {:#x}, given {env:#x}", m.env),
                );
            }
        }
        if ms > self.cfg.time_bound_ms {
            self.violation("slow-call", "fmi2Instantiate", format!("took {ms:.0} ms"));
        }
        match (comp.is_null(), bad) {
            (false, Some(why)) => self.violation(
                "accepted-bad-instantiate",
                "fmi2Instantiate",
                format!("returned an instance although {why}"),
            ),
            (true, None)
                if matches!(name, Str::Text(_))
                    && matches!(resources, Resources::Right)
                    && *callbacks == Callbacks::Full =>
            {
                self.violation(
                    "instantiate-rejected-valid",
                    "fmi2Instantiate",
                    "returned NULL for valid arguments".into(),
                );
            }
            _ => {}
        }
        if comp.is_null() && *callbacks == Callbacks::Full && log.is_empty() {
            self.violation(
                "silent-non-ok",
                "fmi2Instantiate",
                "returned NULL without calling the logger".into(),
            );
        }
        if !comp.is_null() {
            self.generation += 1;
            self.slots[si] = Some(Inst {
                comp,
                env,
                has_logger: *callbacks != Callbacks::NullLogger,
                _callbacks: cb,
                state: MState::Instantiated,
                pre_error: None,
                error_cause: String::new(),
                start: 0.0,
                stop: None,
                t: Some(0.0),
                terminated: None,
                touched: true,
                probe: None,
                generation: self.generation,
                strings: BTreeMap::new(),
            });
        }
    }

    /// Free every live instance (the end of a sequence).
    pub fn finish(&mut self) {
        for sl in [Slot::A, Slot::B] {
            if self.slots[sl.index().expect("A/B")].is_some() {
                self.run(&Op::FreeInstance { slot: sl });
            }
        }
    }
}

fn nulls(null_vr: bool, null_value: bool) -> &'static str {
    match (null_vr, null_value) {
        (false, false) => "",
        (true, false) => ", vr=NULL",
        (false, true) => ", value=NULL",
        (true, true) => ", vr=NULL, value=NULL",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calling_sequence_table() {
        assert!(allowed("fmi2DoStep", MState::StepComplete));
        assert!(!allowed("fmi2DoStep", MState::StepFailed));
        assert!(allowed("fmi2Reset", MState::Error));
        assert!(!allowed("fmi2Reset", MState::Fatal));
        assert!(!allowed("fmi2SetReal", MState::Terminated));
        assert!(!allowed("fmi2GetReal", MState::Instantiated));
        assert!(allowed("fmi2GetRealStatus", MState::StepFailed));
        assert!(!allowed("fmi2GetRealStatus", MState::Error));
        assert!(!allowed("fmi2CancelStep", MState::StepComplete));
    }

    #[test]
    fn serialized_state_layout() {
        let b = b"FMI-GLUE-STATE 1 M\n{\"model_state\":\"StepComplete\",\"time_s\":0.5,\"start_time_s\":0.0,\"model\":{\"x\":[1,2.5]}}";
        let (hl, v) = split_state(b).unwrap();
        assert_eq!(hl, 19);
        let m = meta_from_json(&v).unwrap();
        assert_eq!((m.state, m.t), (MState::StepComplete, Some(0.5)));
        let mut v2 = v.clone();
        assert_eq!(count_numbers(&v2), 4);
        assert!(replace_number(&mut v2, &mut 1));
        assert_eq!(v2["model"]["x"][1], serde_json::json!("corrupt"));
        assert!(split_state(b"no newline").is_none());
    }
}
