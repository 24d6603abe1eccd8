//! The version-neutral instance core: the Co-Simulation state machine with its one table of
//! allowed states, the experiment and time, value-reference dispatch with the per-variable set
//! rules, the log, and the FMU-state envelope. Safe Rust, no C types: the per-version glue
//! ([`crate::fmi2`]) translates.
//!
//! Every call returns a [`Status`]; messages for the logger are queued and drained by the glue
//! after the call ([`Instance::take_log`]).

use serde::{Deserialize, Serialize};

use crate::description::{BaseType, Causality, Kind, Variability, MAX_STRING_BYTES};
use crate::model::{Context, Model, StepError, StepOutcome};

/// FMI status, in increasing severity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// The log categories. Every model declares all four (their descriptions are the model's, see
/// [`crate::ModelInfo::category_descriptions`]), so nothing can log to an undeclared category.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    StatusError,
    StatusWarning,
    Events,
    Verbose,
}

impl Category {
    pub const ALL: [Category; 4] = [
        Category::StatusError,
        Category::StatusWarning,
        Category::Events,
        Category::Verbose,
    ];

    /// The declared name.
    pub fn name(self) -> &'static str {
        match self {
            Category::StatusError => "logStatusError",
            Category::StatusWarning => "logStatusWarning",
            Category::Events => "logEvents",
            Category::Verbose => "logVerbose",
        }
    }

    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// One message for the logger.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    pub status: Status,
    pub category: Category,
    pub message: String,
}

/// The log of an instance: the messages of the current call and the debug-logging settings.
///
/// The rule: a message with a status other than OK (a warning, a discard, an error, a fatal
/// error: what a call's status reports) always reaches the logger, whatever `loggingOn` and
/// the category list of fmi2SetDebugLogging say; those select only the informational
/// categories, logEvents and logVerbose, which need `loggingOn`. The settings are the
/// instance's, not its variables': they survive fmi2Reset.
#[derive(Debug, Clone)]
pub struct Log {
    records: Vec<LogRecord>,
    logging_on: bool,
    categories: u8,
    /// A model warning was queued during the current call (the call then returns at least
    /// fmi2Warning).
    warned: bool,
}

impl Log {
    fn new(logging_on: bool) -> Self {
        Self {
            records: Vec::new(),
            logging_on,
            categories: 0xff,
            warned: false,
        }
    }

    /// Queue a message: always if its status is not OK, else if `loggingOn` and its category is
    /// enabled.
    pub fn push(&mut self, status: Status, category: Category, message: String) {
        if status != Status::Ok || (self.logging_on && self.categories & category.bit() != 0) {
            self.records.push(LogRecord {
                status,
                category,
                message,
            });
        }
    }

    /// Queue a model warning: delivered, and the call returns fmi2Warning.
    pub fn warn(&mut self, message: String) {
        self.warned = true;
        self.push(Status::Warning, Category::StatusWarning, message);
    }
}

/// FMI Co-Simulation model states.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ModelState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl ModelState {
    const fn bit(self) -> u16 {
        1 << (self as u16)
    }
}

/// The FMI functions, for the allowed-state table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Func {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetValues,
    SetValues,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializeFmuState,
    DeserializeFmuState,
    DoStep,
    GetStatus,
    Unsupported,
}

const INST: u16 = ModelState::Instantiated.bit();
const INIT: u16 = ModelState::InitializationMode.bit();
const DONE: u16 = ModelState::StepComplete.bit();
const FAIL: u16 = ModelState::StepFailed.bit();
const TERM: u16 = ModelState::Terminated.bit();
const ERR: u16 = ModelState::Error.bit();

/// The one table of allowed states per function (FMI 2.0.4 §4.2.4, Co-Simulation state
/// machine; the FMI 3.0 Co-Simulation machine maps onto the same states).
pub const fn allowed_states(f: Func) -> u16 {
    match f {
        Func::SetDebugLogging => INST | INIT | DONE | FAIL | TERM | ERR,
        Func::SetupExperiment | Func::EnterInitializationMode => INST,
        Func::ExitInitializationMode => INIT,
        Func::Terminate => DONE | FAIL,
        Func::Reset => INST | INIT | DONE | FAIL | TERM | ERR,
        Func::GetValues => INIT | DONE | FAIL | TERM | ERR,
        // Per-variable rules (fixed/tunable/input) narrow this further.
        Func::SetValues => INST | INIT | DONE,
        Func::GetFmuState | Func::SerializeFmuState => INST | INIT | DONE | FAIL | TERM | ERR,
        Func::SetFmuState | Func::DeserializeFmuState | Func::FreeFmuState => {
            INST | INIT | DONE | FAIL | TERM | ERR
        }
        Func::DoStep => DONE,
        Func::GetStatus => DONE | FAIL | TERM,
        Func::Unsupported => INST | INIT | DONE | FAIL | TERM | ERR,
    }
}

/// The states in which a variable of this causality and variability may be set.
pub const fn settable_in(causality: Causality, variability: Variability) -> u16 {
    match (causality, variability) {
        (Causality::Parameter, Variability::Fixed) => INST | INIT,
        (Causality::Parameter, Variability::Tunable) | (Causality::Input, _) => INST | INIT | DONE,
        _ => 0,
    }
}

/// A plain, serializable snapshot of an instance (FMU state): the core's part and the model's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FmuState<S> {
    pub model_state: ModelState,
    pub start_time_s: f64,
    pub stop_time_s: Option<f64>,
    pub time_s: f64,
    pub last_successful_time_s: f64,
    pub terminated: bool,
    pub model: S,
}

type Res<T = ()> = Result<T, (Status, String)>;

fn err<T>(msg: impl Into<String>) -> Res<T> {
    Err((Status::Error, msg.into()))
}

/// One FMU instance of model `M`.
pub struct Instance<M: Model> {
    pub instance_name: String,
    state: ModelState,
    start_time_s: f64,
    stop_time_s: Option<f64>,
    time_s: f64,
    last_successful_time_s: f64,
    terminated: bool,
    /// The resources directory from fmuResourceLocation (an instance property: it survives
    /// fmi2Reset).
    resource_dir: Option<std::path::PathBuf>,
    log: Log,
    model: M,
    /// The value references of the last get and their model indices: an importer reads the same
    /// list at every step, which is then not resolved again (the table is static).
    last_get: LastGet,
    /// The values of the current [`Instance::get_as`] (kept to reuse its allocation).
    values: Vec<f64>,
}

/// A value type of an FMI version's getters ([`Instance::get_as`]).
pub trait ValueOut: Copy + 'static {
    /// `out` as the core's `f64` values, when `Self` is `f64`.
    fn as_core(out: &mut [Self]) -> Option<&mut [f64]> {
        let _ = out;
        None
    }
}

impl ValueOut for f64 {
    fn as_core(out: &mut [f64]) -> Option<&mut [f64]> {
        Some(out)
    }
}
impl ValueOut for i32 {}
impl ValueOut for i64 {}
impl ValueOut for bool {}

/// The value references of the last [`Instance::get`] and what they resolved to.
#[derive(Debug, Default)]
struct LastGet {
    /// `None` until a list resolved (or after one failed to).
    base: Option<BaseType>,
    vrs: Vec<u32>,
    indices: Vec<usize>,
    has_time: bool,
}

/// The model indices of `vrs` (each of base type `base`) appended to `out`; the error names
/// the first unknown value reference.
fn resolve_into(info: &crate::ModelInfo, base: BaseType, vrs: &[u32], out: &mut Vec<usize>) -> Res {
    out.clear();
    out.reserve(vrs.len());
    for &vr in vrs {
        match info.index_of(vr) {
            Some(i) if info.base_type_of(i) == base => out.push(i),
            _ => {
                return Err((
                    Status::Error,
                    format!("unknown {base:?} value reference {vr}"),
                ))
            }
        }
    }
    Ok(())
}

/// Why a String argument of fmi2SetString cannot be read (found by the version's glue before
/// the call reaches the core, reported by the core with the variable's name).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StringArgError {
    /// The `fmi2String` element is NULL.
    Null,
    /// The bytes are not UTF-8.
    NotUtf8,
    /// No NUL byte within [`MAX_STRING_BYTES`] + 1 bytes: longer than allowed (or not
    /// terminated).
    TooLong,
}

impl std::fmt::Display for StringArgError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StringArgError::Null => write!(f, "a NULL fmi2String"),
            StringArgError::NotUtf8 => write!(f, "not valid UTF-8"),
            StringArgError::TooLong => write!(
                f,
                "longer than {MAX_STRING_BYTES} bytes (no NUL terminator within {MAX_STRING_BYTES} bytes)"
            ),
        }
    }
}

impl<M: Model> std::fmt::Debug for Instance<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("instance_name", &self.instance_name)
            .field("state", &self.state)
            .field("time_s", &self.time_s)
            .finish_non_exhaustive()
    }
}

impl<M: Model> Instance<M> {
    /// fmi2Instantiate: checks the instance name, the type and the GUID. On failure returns the
    /// message to log.
    pub fn instantiate(
        instance_name: &str,
        is_co_simulation: bool,
        fmu_guid: &str,
        resource_location: Option<&str>,
        logging_on: bool,
    ) -> Result<Self, String> {
        let info = M::info();
        if instance_name.is_empty() {
            return Err("fmi2Instantiate: instanceName must not be empty".into());
        }
        if !is_co_simulation {
            return Err(format!(
                "fmi2Instantiate: fmuType must be fmi2CoSimulation; {} provides no Model Exchange interface",
                info.model_name
            ));
        }
        if fmu_guid != info.guid() {
            return Err(format!(
                "fmi2Instantiate: fmuGUID {fmu_guid} does not match this binary's GUID {}: the modelDescription.xml and the binary come from different builds",
                info.guid()
            ));
        }
        let mut inst = Self {
            instance_name: instance_name.to_string(),
            state: ModelState::Instantiated,
            start_time_s: 0.0,
            stop_time_s: None,
            time_s: 0.0,
            last_successful_time_s: 0.0,
            terminated: false,
            resource_dir: None,
            log: Log::new(logging_on),
            model: M::new(),
            last_get: LastGet::default(),
            values: Vec::new(),
        };
        if let Some(uri) = resource_location {
            let path = resource_path(uri);
            inst.verbose(format!(
                "fmi2Instantiate: resources at {}",
                path.as_deref().unwrap_or("<not a file URI>")
            ));
            inst.resource_dir = path.map(std::path::PathBuf::from);
        }
        Ok(inst)
    }

    /// The resources directory given at instantiation (percent-decoded `file:` URI), if any.
    pub fn resource_dir(&self) -> Option<&std::path::Path> {
        self.resource_dir.as_deref()
    }

    pub fn model_state(&self) -> ModelState {
        self.state
    }

    /// The model (for tests and diagnostics).
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The messages queued since the last call, oldest first.
    pub fn take_log(&mut self) -> Vec<LogRecord> {
        std::mem::take(&mut self.log.records)
    }

    /// Drop the queued messages.
    pub fn clear_log(&mut self) {
        self.log.records.clear();
    }

    fn verbose(&mut self, message: String) {
        self.log.push(Status::Ok, Category::Verbose, message);
    }

    fn context(&mut self) -> (Context<'_>, &mut M) {
        (
            Context {
                state: self.state,
                start_time_s: self.start_time_s,
                stop_time_s: self.stop_time_s,
                resource_dir: self.resource_dir.as_deref(),
                log: &mut self.log,
            },
            &mut self.model,
        )
    }

    /// Record the outcome of a call: log errors and warnings with the function's name.
    fn finish(&mut self, func: &str, r: Res) -> Status {
        let warned = std::mem::take(&mut self.log.warned);
        match r {
            Ok(()) if warned => Status::Warning,
            Ok(()) => Status::Ok,
            Err((status, msg)) => {
                let cat = if status >= Status::Error {
                    Category::StatusError
                } else {
                    Category::StatusWarning
                };
                self.log.push(status, cat, format!("{func}: {msg}"));
                self.enter_failure_state(status);
                status
            }
        }
    }

    fn check_state(&self, f: Func, name: &str) -> Res {
        if allowed_states(f) & self.state.bit() == 0 {
            return err(format!(
                "illegal call sequence: {name} is not allowed in state {:?}",
                self.state
            ));
        }
        Ok(())
    }

    /// Log a message from the glue (argument errors found before the call reaches the core).
    pub fn report(&mut self, status: Status, message: String) -> Status {
        let cat = if status >= Status::Error {
            Category::StatusError
        } else {
            Category::StatusWarning
        };
        self.log.push(status, cat, message);
        self.enter_failure_state(status);
        status
    }

    /// FMI 2.0 §2.1.3 and its state machine: after fmi2Error the instance is in the error state
    /// (only fmi2Reset, fmi2SetFMUstate, fmi2FreeInstance, the getters and the FMU-state
    /// functions are allowed); after fmi2Fatal in the fatal state (only fmi2FreeInstance).
    fn enter_failure_state(&mut self, status: Status) {
        match status {
            Status::Fatal => self.state = ModelState::Fatal,
            Status::Error if self.state != ModelState::Fatal => self.state = ModelState::Error,
            _ => {}
        }
    }

    /// A panic was caught at the boundary: the instance is unusable from now on.
    pub fn fatal(&mut self, message: String) -> Status {
        self.log.records.clear();
        self.state = ModelState::Fatal;
        self.report(Status::Fatal, message)
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::SetDebugLogging, "fmi2SetDebugLogging")?;
            let mut mask = 0u8;
            for c in categories {
                match Category::ALL.iter().find(|k| k.name() == c) {
                    Some(k) => mask |= k.bit(),
                    None => {
                        let declared: Vec<&str> = Category::ALL.iter().map(|k| k.name()).collect();
                        return err(format!(
                            "unknown log category \"{c}\"; declared: {}",
                            declared.join(", ")
                        ));
                    }
                }
            }
            self.log.logging_on = on;
            self.log.categories = if categories.is_empty() { 0xff } else { mask };
            Ok(())
        })();
        self.finish("fmi2SetDebugLogging", r)
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::SetupExperiment, "fmi2SetupExperiment")?;
            if !start_time.is_finite() {
                return err(format!("startTime = {start_time}: must be finite"));
            }
            if let Some(stop) = stop_time {
                if !stop.is_finite() || stop < start_time {
                    return err(format!(
                        "stopTime = {stop}: must be finite and >= startTime = {start_time}"
                    ));
                }
            }
            if let Some(tol) = tolerance {
                self.verbose(format!(
                    "fmi2SetupExperiment: tolerance {tol} noted; the model's own solver settings apply"
                ));
            }
            self.start_time_s = start_time;
            self.stop_time_s = stop_time;
            self.time_s = start_time;
            self.last_successful_time_s = start_time;
            Ok(())
        })();
        self.finish("fmi2SetupExperiment", r)
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        let r = self.check_state(Func::EnterInitializationMode, "fmi2EnterInitializationMode");
        if r.is_ok() {
            self.state = ModelState::InitializationMode;
        }
        self.finish("fmi2EnterInitializationMode", r)
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::ExitInitializationMode, "fmi2ExitInitializationMode")?;
            let (mut ctx, model) = self.context();
            model
                .exit_initialization(&mut ctx)
                .map_err(|e| (Status::Error, e))?;
            self.state = ModelState::StepComplete;
            self.terminated = false;
            self.time_s = self.start_time_s;
            self.last_successful_time_s = self.start_time_s;
            Ok(())
        })();
        // Bad parameters are an fmi2Error: the instance enters the error state (reset it).
        self.finish("fmi2ExitInitializationMode", r)
    }

    pub fn terminate(&mut self) -> Status {
        let r = self.check_state(Func::Terminate, "fmi2Terminate");
        if r.is_ok() {
            self.state = ModelState::Terminated;
        }
        self.finish("fmi2Terminate", r)
    }

    pub fn reset(&mut self) -> Status {
        let r = self.check_state(Func::Reset, "fmi2Reset");
        if r.is_ok() {
            self.state = ModelState::Instantiated;
            self.start_time_s = 0.0;
            self.stop_time_s = None;
            self.time_s = 0.0;
            self.last_successful_time_s = 0.0;
            self.terminated = false;
            self.model.reset();
        }
        self.finish("fmi2Reset", r)
    }

    /// Resolve value references of one base type to variable indices.
    fn resolve(&self, base: BaseType, vrs: &[u32]) -> Res<Vec<usize>> {
        let mut out = Vec::with_capacity(vrs.len());
        resolve_into(M::info(), base, vrs, &mut out)?;
        Ok(out)
    }

    /// Read values of one base type (Integer covers Enumeration).
    pub fn get(&mut self, base: BaseType, vrs: &[u32], out: &mut [f64]) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::GetValues, "fmi2Get")?;
            if base == BaseType::String {
                return err("String values are read with fmi2GetString");
            }
            // The indices live in the instance's buffer (no allocation per call once it is large
            // enough), which is put back below whatever the outcome.
            let mut last = std::mem::take(&mut self.last_get);
            if last.base != Some(base) || last.vrs != vrs {
                let info = M::info();
                last.base = None;
                if let Err(e) = resolve_into(info, base, vrs, &mut last.indices) {
                    self.last_get = last;
                    return Err(e);
                }
                last.vrs.clear();
                last.vrs.extend_from_slice(vrs);
                last.base = Some(base);
                last.has_time = last.indices.iter().any(|&i| info.is_independent(i));
            }
            let r = self.get_resolved(&last.indices, last.has_time, out);
            self.last_get = last;
            r
        })();
        self.finish("fmi2Get", r)
    }

    /// [`Instance::get`] converted by `conv` into `out` (an FMI version's value type). The core's
    /// own `f64` (fmi2Real, fmi3Float64) is read straight into `out`, which then holds undefined
    /// values after an error (as FMI allows); other types go through the instance's buffer (no
    /// allocation per call once it is large enough) and `out` is written only on OK or Warning.
    pub fn get_as<T: ValueOut>(
        &mut self,
        base: BaseType,
        vrs: &[u32],
        out: &mut [T],
        conv: impl Fn(f64) -> T,
    ) -> Status {
        if let Some(direct) = T::as_core(out) {
            if direct.len() == vrs.len() {
                return self.get(base, vrs, direct);
            }
        }
        let mut buf = std::mem::take(&mut self.values);
        buf.clear();
        buf.resize(vrs.len(), 0.0);
        let s = self.get(base, vrs, &mut buf);
        if s <= Status::Warning {
            for (o, &v) in out.iter_mut().zip(&buf) {
                *o = conv(v);
            }
        }
        self.values = buf;
        s
    }

    /// [`Instance::get`] after the value references were resolved to `indices`.
    /// `has_time`: one of them is the independent variable.
    fn get_resolved(&mut self, indices: &[usize], has_time: bool, out: &mut [f64]) -> Res {
        let info = M::info();
        let vars = &info.variables;
        let is_time = |i: usize| info.is_independent(i);
        if !has_time {
            // The usual case: every value from the model, straight into `out`.
            if !indices.is_empty() {
                let (mut ctx, model) = self.context();
                model
                    .get(&mut ctx, indices, out)
                    .map_err(|e| (Status::Error, e))?;
            }
        } else {
            let (model_idx, model_pos): (Vec<usize>, Vec<usize>) = indices
                .iter()
                .enumerate()
                .filter(|(_, &i)| !is_time(i))
                .map(|(k, &i)| (i, k))
                .unzip();
            let mut buf = vec![0.0; model_idx.len()];
            if !model_idx.is_empty() {
                let (mut ctx, model) = self.context();
                model
                    .get(&mut ctx, &model_idx, &mut buf)
                    .map_err(|e| (Status::Error, e))?;
            }
            for (k, &i) in indices.iter().enumerate() {
                if is_time(i) {
                    out[k] = self.time_s;
                }
            }
            for (k, v) in model_pos.into_iter().zip(buf) {
                out[k] = v;
            }
        }
        // Never fmi2OK with a value that is not a number.
        if let Some(k) = out.iter().position(|v| !v.is_finite()) {
            return err(format!(
                "{} = {}: the model produced a value that is not finite (a bug or a state outside the model's range; the values are not usable)",
                vars[indices[k]].name, out[k]
            ));
        }
        Ok(())
    }

    /// The per-variable set rule: causality and variability against the current state.
    fn check_settable(&self, i: usize) -> Res {
        let v = &M::info().variables[i];
        let when = settable_in(v.causality, v.variability);
        if when == 0 {
            return err(format!(
                "{} is {} and cannot be set",
                v.name,
                match v.causality {
                    Causality::Output => "an output",
                    Causality::CalculatedParameter => "a calculated parameter",
                    _ => "the independent variable",
                }
            ));
        }
        if when & self.state.bit() == 0 {
            return err(format!(
                "{} ({} {}) cannot be set in state {:?}: fixed parameters only before the end of initialization, tunable parameters and inputs also at communication points",
                v.name,
                v.variability.as_str(),
                v.causality.as_str(),
                self.state
            ));
        }
        Ok(())
    }

    /// Read String values (fmi2GetString): the same state rule as the other getters.
    pub fn get_strings(&mut self, vrs: &[u32], out: &mut Vec<String>) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::GetValues, "fmi2GetString")?;
            let indices = self.resolve(BaseType::String, vrs)?;
            let mut buf = vec![String::new(); indices.len()];
            if !indices.is_empty() {
                let (mut ctx, model) = self.context();
                model
                    .get_strings(&mut ctx, &indices, &mut buf)
                    .map_err(|e| (Status::Error, e))?;
            }
            let vars = &M::info().variables;
            for (k, s) in buf.iter().enumerate() {
                if s.contains('\0') || s.len() > MAX_STRING_BYTES {
                    return err(format!(
                        "{}: the model produced a value with a NUL byte or longer than {MAX_STRING_BYTES} bytes, which cannot be returned as an fmi2String",
                        vars[indices[k]].name
                    ));
                }
            }
            *out = buf;
            Ok(())
        })();
        self.finish("fmi2GetString", r)
    }

    /// Write String values (fmi2SetString): the state and per-variable rules of [`Instance::set`];
    /// then every argument must be readable (`values[k]` is the glue's reading of the k-th
    /// `fmi2String`) and pass [`Model::check_string`], before any is applied.
    pub fn set_strings(&mut self, vrs: &[u32], values: &[Result<&str, StringArgError>]) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::SetValues, "fmi2SetString")?;
            let indices = self.resolve(BaseType::String, vrs)?;
            let vars = &M::info().variables;
            let mut texts = Vec::with_capacity(indices.len());
            for (k, (&i, x)) in indices.iter().zip(values).enumerate() {
                self.check_settable(i)?;
                let v = &vars[i];
                let text = x.map_err(|e| {
                    (
                        Status::Error,
                        format!(
                            "{} (value reference {}): value[{k}] is {e}",
                            v.name, v.value_reference
                        ),
                    )
                })?;
                debug_assert!(matches!(v.kind, Kind::String { .. }));
                self.model
                    .check_string(v, text)
                    .map_err(|e| (Status::Error, e))?;
                texts.push(text);
            }
            let (mut ctx, model) = self.context();
            model
                .set_strings(&mut ctx, &indices, &texts)
                .map_err(|e| (Status::Error, e))
        })();
        self.finish("fmi2SetString", r)
    }

    /// Write values of one base type. Every value is checked before any is applied.
    pub fn set(&mut self, base: BaseType, vrs: &[u32], values: &[f64]) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::SetValues, "fmi2Set")?;
            if base == BaseType::String {
                return err("String values are written with fmi2SetString");
            }
            let indices = self.resolve(base, vrs)?;
            let vars = &M::info().variables;
            for (&i, &x) in indices.iter().zip(values) {
                self.check_settable(i)?;
                self.model
                    .check_value(&vars[i], x)
                    .map_err(|e| (Status::Error, e))?;
            }
            let (mut ctx, model) = self.context();
            model
                .set(&mut ctx, &indices, values)
                .map_err(|e| (Status::Error, e))
        })();
        self.finish("fmi2Set", r)
    }

    pub fn do_step(&mut self, tc: f64, h: f64) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::DoStep, "fmi2DoStep")?;
            if !h.is_finite() || h <= 0.0 {
                return err(format!(
                    "communicationStepSize = {h}: must be finite and > 0"
                ));
            }
            let t = self.time_s;
            if !tc.is_finite() || (tc - t).abs() > 1e-9 * t.abs().max(1.0) {
                return err(format!(
                    "currentCommunicationPoint = {tc} s does not match the FMU time {t} s"
                ));
            }
            let t_end = tc + h;
            if let Some(stop) = self.stop_time_s {
                if t_end > stop + 1e-12 * stop.abs().max(1.0) {
                    return err(format!(
                        "the step to {t_end} s would pass the stop time {stop} s set in fmi2SetupExperiment"
                    ));
                }
            }
            let (mut ctx, model) = self.context();
            match model.do_step(&mut ctx, t, t_end) {
                Ok(StepOutcome::Completed) => {
                    self.time_s = t_end;
                    self.last_successful_time_s = t_end;
                    Ok(())
                }
                Ok(StepOutcome::Terminated { time_s, reason }) => {
                    self.time_s = time_s;
                    self.last_successful_time_s = time_s;
                    self.terminated = true;
                    self.state = ModelState::StepFailed;
                    Err((
                        Status::Discard,
                        format!(
                            "{reason} at t = {time_s} s, before the end of the step at {t_end} s; the simulation has terminated (fmi2Terminated = true, fmi2LastSuccessfulTime = {time_s})"
                        ),
                    ))
                }
                Err(StepError::Rejected(msg)) => err(msg),
                Err(StepError::Failed(msg)) => {
                    self.state = ModelState::Error;
                    err(format!("{msg}; reset or restore an FMU state"))
                }
            }
        })();
        self.finish("fmi2DoStep", r)
    }

    /// The end of the last step (the impact time after a terminating step), s, and whether the
    /// run has terminated, without a state check: what FMI 3.0 fmi3DoStep returns in
    /// `lastSuccessfulTime` and `terminateSimulation` after every step, successful or not.
    pub fn step_result(&self) -> (f64, bool) {
        (self.last_successful_time_s, self.terminated)
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&mut self) -> Result<f64, Status> {
        match self.check_state(Func::GetStatus, "fmi2GetRealStatus") {
            Ok(()) => Ok(self.last_successful_time_s),
            Err(e) => Err(self.finish("fmi2GetRealStatus", Err(e))),
        }
    }

    /// fmi2GetBooleanStatus(fmi2Terminated).
    pub fn terminated(&mut self) -> Result<bool, Status> {
        match self.check_state(Func::GetStatus, "fmi2GetBooleanStatus") {
            Ok(()) => Ok(self.terminated),
            Err(e) => Err(self.finish("fmi2GetBooleanStatus", Err(e))),
        }
    }

    /// A status query the model cannot answer (FMI 2.0 §4.2.3: fmi2Discard), after the same
    /// state check as the answered ones.
    pub fn status_unavailable(&mut self, func: &str, why: &str) -> Status {
        let r = self
            .check_state(Func::GetStatus, func)
            .and_then(|()| Err((Status::Discard, format!("status not available: {why}"))));
        self.finish(func, r)
    }

    /// Report a call that the model does not support.
    pub fn unsupported(&mut self, func: &str, why: &str) -> Status {
        self.finish(func, err(format!("not supported: {why}")))
    }

    /// fmi2GetFMUstate: a snapshot of everything that defines the instance.
    pub fn snapshot(&mut self) -> Result<FmuState<M::State>, Status> {
        if let Err(e) = self.check_state(Func::GetFmuState, "fmi2GetFMUstate") {
            return Err(self.finish("fmi2GetFMUstate", Err(e)));
        }
        Ok(FmuState {
            model_state: self.state,
            start_time_s: self.start_time_s,
            stop_time_s: self.stop_time_s,
            time_s: self.time_s,
            last_successful_time_s: self.last_successful_time_s,
            terminated: self.terminated,
            model: self.model.snapshot(),
        })
    }

    /// fmi2SetFMUstate: restore a snapshot (which is not consumed).
    pub fn restore(&mut self, s: &FmuState<M::State>) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::SetFmuState, "fmi2SetFMUstate")?;
            s.validate::<M>().map_err(|e| (Status::Error, e))?;
            {
                let mut ctx = Context {
                    state: s.model_state,
                    start_time_s: s.start_time_s,
                    stop_time_s: s.stop_time_s,
                    resource_dir: self.resource_dir.as_deref(),
                    log: &mut self.log,
                };
                self.model
                    .restore(&mut ctx, &s.model)
                    .map_err(|e| (Status::Error, e))?;
            }
            self.state = s.model_state;
            self.start_time_s = s.start_time_s;
            self.stop_time_s = s.stop_time_s;
            self.time_s = s.time_s;
            self.last_successful_time_s = s.last_successful_time_s;
            self.terminated = s.terminated;
            self.verbose(format!(
                "fmi2SetFMUstate: restored state {:?} at t = {} s",
                s.model_state, s.time_s
            ));
            Ok(())
        })();
        self.finish("fmi2SetFMUstate", r)
    }

    /// Check that a state function may be called now (free/serialize/deserialize).
    pub fn check_call(&mut self, f: Func, name: &str) -> Status {
        let r = self.check_state(f, name);
        self.finish(name, r)
    }
}

/// Format version of serialized FMU states.
const STATE_FORMAT: u32 = 2;

/// Serialize an FMU state to position-independent bytes: a one-line header
/// `FMI-GLUE-STATE <format> <model identifier> <GUID> <body length> <CRC-32 of the body>` and a
/// JSON body (floats round-trip exactly). The GUID ties the bytes to the build of the interface
/// they were taken with; the length and the checksum detect truncation and corruption.
pub fn serialize_state<M: Model>(s: &FmuState<M::State>) -> Vec<u8> {
    let body = serde_json::to_vec(s).expect("FMU states are plain data");
    let info = M::info();
    let mut out = format!(
        "FMI-GLUE-STATE {STATE_FORMAT} {} {} {} {:08x}\n",
        info.model_identifier,
        info.guid(),
        body.len(),
        crc32fast::hash(&body)
    )
    .into_bytes();
    out.extend(body);
    out
}

/// Inverse of [`serialize_state`], with the whole state validated ([`FmuState::validate`]):
/// the header (format, model, GUID), the length and the checksum of the body, and the
/// consistency of every field. Every refusal says what is wrong.
pub fn deserialize_state<M: Model>(bytes: &[u8]) -> Result<FmuState<M::State>, String> {
    let info = M::info();
    let name = info.model_name;
    let nl = bytes
        .iter()
        .take(512)
        .position(|&b| b == b'\n')
        .ok_or_else(|| format!("not a serialized {name} FMU state (no header line)"))?;
    let header = std::str::from_utf8(&bytes[..nl])
        .map_err(|_| format!("not a serialized {name} FMU state (header is not text)"))?;
    let body = &bytes[nl + 1..];
    let f: Vec<&str> = header.split(' ').collect();
    if f.len() != 6 || f[0] != "FMI-GLUE-STATE" {
        return Err(format!(
            "not a serialized {name} FMU state (header \"{header}\")"
        ));
    }
    if f[1] != STATE_FORMAT.to_string() {
        return Err(format!(
            "serialized FMU state of format {}; this binary reads format {STATE_FORMAT}",
            f[1]
        ));
    }
    if f[2] != info.model_identifier {
        return Err(format!(
            "the serialized FMU state is of model {}, not {}",
            f[2], info.model_identifier
        ));
    }
    if f[3] != info.guid() {
        return Err(format!(
            "the serialized FMU state was taken with a different build of the interface (GUID {}; this binary's is {})",
            f[3],
            info.guid()
        ));
    }
    let len: usize = f[4]
        .parse()
        .map_err(|_| format!("corrupt serialized FMU state: body length \"{}\"", f[4]))?;
    if body.len() != len {
        return Err(format!(
            "truncated or padded serialized FMU state: the body holds {} bytes, the header says {len}",
            body.len()
        ));
    }
    let crc = u32::from_str_radix(f[5], 16)
        .map_err(|_| format!("corrupt serialized FMU state: checksum \"{}\"", f[5]))?;
    let actual = crc32fast::hash(body);
    if actual != crc {
        return Err(format!(
            "corrupt serialized FMU state: CRC-32 of the body is {actual:08x}, the header says {crc:08x}"
        ));
    }
    let s: FmuState<M::State> =
        serde_json::from_slice(body).map_err(|e| format!("corrupt serialized FMU state: {e}"))?;
    s.validate::<M>()?;
    Ok(s)
}

impl<S> FmuState<S> {
    /// The consistency of the core's fields with the model state, then the model's own check
    /// ([`Model::validate_state`]). A state taken in the fatal state is refused.
    pub fn validate<M: Model<State = S>>(&self) -> Result<(), String> {
        let st = self.model_state;
        let bad = |what: String| Err(format!("inconsistent FMU state ({st:?}): {what}"));
        if st == ModelState::Fatal {
            return Err("the FMU state was taken in the fatal state and cannot be restored".into());
        }
        if !self.start_time_s.is_finite() {
            return bad(format!("start time {} is not finite", self.start_time_s));
        }
        if let Some(stop) = self.stop_time_s {
            if !(stop.is_finite() && stop >= self.start_time_s) {
                return bad(format!(
                    "stop time {stop} is not a finite time >= the start time {}",
                    self.start_time_s
                ));
            }
        }
        if !(self.time_s.is_finite() && self.time_s >= self.start_time_s) {
            return bad(format!(
                "time {} is not a finite time >= the start time {}",
                self.time_s, self.start_time_s
            ));
        }
        if !(self.last_successful_time_s.is_finite()
            && self.last_successful_time_s >= self.start_time_s
            && self.last_successful_time_s <= self.time_s)
        {
            return bad(format!(
                "last successful time {} is not between the start time {} and the time {}",
                self.last_successful_time_s, self.start_time_s, self.time_s
            ));
        }
        let before_run = matches!(
            st,
            ModelState::Instantiated | ModelState::InitializationMode
        );
        if before_run && (self.time_s != self.start_time_s || self.terminated) {
            return bad(format!(
                "before the end of initialization the time must be the start time {} and the run not terminated (time {}, terminated {})",
                self.start_time_s, self.time_s, self.terminated
            ));
        }
        if st == ModelState::StepComplete && self.terminated {
            return bad("a terminated run cannot be in step mode".into());
        }
        M::validate_state(&self.model, st, self.time_s, self.terminated)
            .map_err(|e| format!("inconsistent FMU state ({st:?}): {e}"))
    }
}

/// Path of a `file:` resource URI (`file:/abs`, `file:///abs`, `file:////abs`, or
/// `file://localhost/abs`), percent-decoded; None for other schemes. On Windows a drive path
/// (`file:///C:/dir`) becomes `C:/dir`.
pub fn resource_path(uri: &str) -> Option<String> {
    let path = uri_path(uri)?;
    Some(if cfg!(windows) {
        drive_path(path)
    } else {
        path
    })
}

/// A URI path naming a Windows drive (`/C:/dir`, `/C:`) without its leading slash (`C:/dir`);
/// any other path unchanged. Used on Windows only, where `/C:/dir` is not a valid path.
fn drive_path(path: String) -> String {
    let b = path.as_bytes();
    if b.len() >= 3
        && b[0] == b'/'
        && b[1].is_ascii_alphabetic()
        && b[2] == b':'
        && (b.len() == 3 || b[3] == b'/')
    {
        path[1..].to_string()
    } else {
        path
    }
}

/// The percent-decoded absolute path of a `file:` URI, always starting with one `/`.
fn uri_path(uri: &str) -> Option<String> {
    let rest = uri.strip_prefix("file:")?;
    let rest = rest.strip_prefix("//localhost").unwrap_or(rest);
    let trimmed = rest.trim_start_matches('/');
    let path = format!("/{trimmed}");
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris_of_all_importers_are_accepted() {
        for uri in [
            "file:/tmp/x%20y/resources",
            "file:///tmp/x%20y/resources",
            "file:////tmp/x%20y/resources",
            "file://localhost/tmp/x%20y/resources",
        ] {
            assert_eq!(
                resource_path(uri).as_deref(),
                Some("/tmp/x y/resources"),
                "{uri}"
            );
        }
        assert_eq!(resource_path("http://x"), None);
        // Windows drive paths (as fmi2_drive.c passes under Wine: file:///Z:/...).
        assert_eq!(drive_path("/Z:/tmp/x y".into()), "Z:/tmp/x y");
        assert_eq!(drive_path("/C:".into()), "C:");
        assert_eq!(drive_path("/tmp/C:".into()), "/tmp/C:");
        assert_eq!(drive_path("/Cx/y".into()), "/Cx/y");
        assert_eq!(
            uri_path("file:///Z:/tmp/x%20y/resources")
                .map(drive_path)
                .as_deref(),
            Some("Z:/tmp/x y/resources")
        );
    }

    #[test]
    fn fixed_parameters_only_before_initialization_ends() {
        let fixed = settable_in(Causality::Parameter, Variability::Fixed);
        assert_ne!(fixed & INIT, 0);
        assert_eq!(fixed & DONE, 0);
        let tunable = settable_in(Causality::Parameter, Variability::Tunable);
        assert_ne!(tunable & DONE, 0);
        assert_eq!(settable_in(Causality::Output, Variability::Continuous), 0);
    }

    mod strings {
        use super::super::*;
        use crate::testmodel::{info, TextModel, GAIN_VR, LABEL_VR, NOTE_VR, OUT_VR};

        fn instance() -> Instance<TextModel> {
            Instance::instantiate("t", true, info().guid(), Some("file:///tmp/r%20s"), false)
                .unwrap()
        }

        fn last_error(i: &mut Instance<TextModel>) -> String {
            i.take_log()
                .into_iter()
                .rev()
                .find(|r| r.status >= Status::Error)
                .map(|r| r.message)
                .unwrap_or_default()
        }

        fn get(i: &mut Instance<TextModel>, vrs: &[u32]) -> Vec<String> {
            let mut out = Vec::new();
            assert_eq!(i.get_strings(vrs, &mut out), Status::Ok);
            out
        }

        #[test]
        fn start_values_are_read_and_set_values_replace_them() {
            let mut i = instance();
            assert_eq!(i.resource_dir(), Some(std::path::Path::new("/tmp/r s")));
            // Getters are not allowed before initialization mode (FMI 2.0 state machine).
            let mut out = Vec::new();
            assert_eq!(i.get_strings(&[LABEL_VR], &mut out), Status::Error);
            assert!(last_error(&mut i).contains("illegal call sequence"));
            i.reset();
            assert_eq!(
                i.set_strings(&[LABEL_VR, NOTE_VR], &[Ok("héllo"), Ok("")]),
                Status::Ok
            );
            i.enter_initialization_mode();
            assert_eq!(get(&mut i, &[LABEL_VR, NOTE_VR]), vec!["héllo", ""]);
            let mut x = [0.0];
            assert_eq!(i.get(BaseType::Real, &[OUT_VR], &mut x), Status::Ok);
            assert_eq!(x[0], 2.0 * 5.0, "five characters");
        }

        #[test]
        fn fixed_strings_only_before_the_end_of_initialization_tunable_ones_after() {
            let mut i = instance();
            i.enter_initialization_mode();
            assert_eq!(i.exit_initialization_mode(), Status::Ok);
            assert_eq!(i.set_strings(&[NOTE_VR], &[Ok("later")]), Status::Ok);
            assert_eq!(i.set_strings(&[LABEL_VR], &[Ok("late")]), Status::Error);
            let m = last_error(&mut i);
            assert!(m.contains("label (fixed parameter) cannot be set"), "{m}");
            assert_eq!(i.model_state(), ModelState::Error);
            // Getters still work in the error state; the refused value was not applied.
            assert_eq!(get(&mut i, &[LABEL_VR, NOTE_VR])[0], "a<b & \"c\"");
        }

        #[test]
        fn unreadable_or_refused_values_name_the_variable_and_change_nothing() {
            for (arg, want) in [
                (Err(StringArgError::Null), "value[1] is a NULL fmi2String"),
                (Err(StringArgError::NotUtf8), "value[1] is not valid UTF-8"),
                (
                    Err(StringArgError::TooLong),
                    "value[1] is longer than 65536 bytes",
                ),
                (Ok("two\nlines"), "note = \"two\\nlines\": line breaks"),
            ] {
                let mut i = instance();
                assert_eq!(
                    i.set_strings(&[LABEL_VR, NOTE_VR], &[Ok("first"), arg]),
                    Status::Error
                );
                let m = last_error(&mut i);
                assert!(m.starts_with("fmi2SetString: "), "{m}");
                assert!(m.contains(want), "{m} / {want}");
                if arg.is_err() {
                    assert!(m.contains("note (value reference 4)"), "{m}");
                }
                i.reset();
                i.enter_initialization_mode();
                assert_eq!(
                    get(&mut i, &[LABEL_VR])[0],
                    "a<b & \"c\"",
                    "nothing applied"
                );
            }
        }

        #[test]
        fn base_types_do_not_mix() {
            let mut i = instance();
            assert_eq!(i.set_strings(&[GAIN_VR], &[Ok("x")]), Status::Error);
            assert!(last_error(&mut i).contains("unknown String value reference 1"));
            i.reset();
            assert_eq!(i.set(BaseType::Real, &[LABEL_VR], &[1.0]), Status::Error);
            assert!(last_error(&mut i).contains("unknown Real value reference 2"));
            i.reset();
            assert_eq!(i.set(BaseType::String, &[LABEL_VR], &[1.0]), Status::Error);
            i.reset();
            assert_eq!(i.set_strings(&[OUT_VR + 100], &[Ok("x")]), Status::Error);
            i.reset();
            assert_eq!(i.set_strings(&[OUT_VR], &[Ok("x")]), Status::Error);
        }

        #[test]
        fn strings_are_part_of_the_fmu_state_and_its_serialization() {
            let mut i = instance();
            i.set_strings(&[LABEL_VR], &[Ok("saved \u{1F680}")]);
            i.enter_initialization_mode();
            let s = i.snapshot().unwrap();
            let bytes = serialize_state::<TextModel>(&s);
            i.set_strings(&[LABEL_VR], &[Ok("changed")]);
            let back = deserialize_state::<TextModel>(&bytes).unwrap();
            assert_eq!(back, s);
            assert_eq!(i.restore(&back), Status::Ok);
            assert_eq!(get(&mut i, &[LABEL_VR])[0], "saved \u{1F680}");
            // A state whose text the model refuses is refused on deserialization.
            let mut bad = s.clone();
            bad.model.label = "a\nb".into();
            let e =
                deserialize_state::<TextModel>(&serialize_state::<TextModel>(&bad)).unwrap_err();
            assert!(e.contains("label holds a line break"), "{e}");
        }
    }
}
