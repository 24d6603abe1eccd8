//! What a model provides to the instance core: the [`Model`] trait.
//!
//! The core ([`crate::Instance`]) owns the FMI state machine, the experiment (start, stop and
//! current time), the log and the FMU-state envelope; it checks every call's state, every value
//! reference's type, causality and variability, and every value (through
//! [`Model::check_value`]) before the model sees anything. The model only computes: it reads and
//! writes its own variables, initializes, steps and snapshots itself. It never sees a C type.

use std::fmt::Debug;

use serde::{de::DeserializeOwned, Serialize};

use crate::core::{Category, Log, ModelState, Status};
use crate::description::{Kind, ModelInfo, Variable};

/// What a model may use during a call: the experiment and the logger.
pub struct Context<'a> {
    /// The instance's state when the call was made.
    pub state: ModelState,
    /// Start time of the experiment (fmi2SetupExperiment), s.
    pub start_time_s: f64,
    /// Stop time, if one was set, s.
    pub stop_time_s: Option<f64>,
    /// The FMU's resources directory (from fmuResourceLocation, percent-decoded), if the
    /// importer gave a `file:` URI; it may not exist.
    pub resource_dir: Option<&'a std::path::Path>,
    pub(crate) log: &'a mut Log,
}

impl Context<'_> {
    /// Log an event (category logEvents, status OK).
    pub fn event(&mut self, message: impl Into<String>) {
        self.log.push(Status::Ok, Category::Events, message.into());
    }

    /// Log a warning (category logStatusWarning): it always reaches the logger, and a call that
    /// would have returned fmi2OK returns fmi2Warning.
    pub fn warning(&mut self, message: impl Into<String>) {
        self.log.warn(message.into());
    }

    /// Log a detail of the call (category logVerbose, status OK).
    pub fn verbose(&mut self, message: impl Into<String>) {
        self.log.push(Status::Ok, Category::Verbose, message.into());
    }

    /// Whether initialization has ended (the model runs: step mode or after).
    pub fn initialized(&self) -> bool {
        !matches!(
            self.state,
            ModelState::Instantiated | ModelState::InitializationMode
        )
    }
}

/// How a step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The model reached the end of the communication step.
    Completed,
    /// The simulation cannot continue (e.g. ground impact) at `time_s`, inside the step: the
    /// core returns fmi2Discard with fmi2Terminated = true and fmi2LastSuccessfulTime = `time_s`.
    Terminated { time_s: f64, reason: String },
}

/// Why a step failed.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The step was refused and nothing changed (fmi2Error: the instance enters the error state
    /// as after every fmi2Error, and its model state is still the one before the step).
    Rejected(String),
    /// The model state is no longer usable (fmi2Error; the instance enters the error state:
    /// reset it or restore an FMU state).
    Failed(String),
}

/// A model behind the FMI interface.
pub trait Model: Sized + Send + 'static {
    /// The model's part of an FMU state: plain, serializable data.
    type State: Clone + PartialEq + Debug + Serialize + DeserializeOwned + Send;

    /// The interface (built once, immutable).
    fn info() -> &'static ModelInfo;

    /// Keep the library loaded until the process ends once it has an instance (see
    /// `fmi2::keep_loaded`): for a model with process-wide caches that must survive the
    /// importer unloading and reloading the FMU between runs. Off by default.
    const KEEP_LOADED: bool = false;

    /// A model with its default parameters (fmi2Instantiate).
    fn new() -> Self;

    /// Back to the default parameters (fmi2Reset). A model may keep caches of derived data.
    fn reset(&mut self) {
        *self = Self::new();
    }

    /// Check one value before any value of the call is applied. The default accepts finite
    /// values inside the variable's declared range or item set; a model overrides it to give
    /// the same answer (and message) as its own parameter validation.
    fn check_value(&self, var: &Variable, value: f64) -> Result<(), String> {
        check_declared(Self::info(), var, value)
    }

    /// Read the variables at `indices` (into [`ModelInfo::variables`]; never the independent
    /// variable, which the core answers) into `out`.
    fn get(&mut self, ctx: &mut Context, indices: &[usize], out: &mut [f64]) -> Result<(), String>;

    /// Write checked values. The core has checked the state, causality and variability of each
    /// variable and every value with [`Model::check_value`]; an error here leaves the model
    /// unchanged.
    fn set(&mut self, ctx: &mut Context, indices: &[usize], values: &[f64]) -> Result<(), String>;

    /// Check one String value before any value of the call is applied (the core has checked
    /// that it is UTF-8 without NUL bytes and at most [`crate::description::MAX_STRING_BYTES`]
    /// long). The default accepts it.
    fn check_string(&self, _var: &Variable, _value: &str) -> Result<(), String> {
        Ok(())
    }

    /// Read the String variables at `indices` into `out`. A model that declares String
    /// variables implements it; the default refuses (it is only called for declared ones).
    fn get_strings(
        &mut self,
        _ctx: &mut Context,
        indices: &[usize],
        _out: &mut [String],
    ) -> Result<(), String> {
        Err(format!(
            "{} declares String variables ({} asked) but does not implement Model::get_strings",
            Self::info().model_name,
            indices.len()
        ))
    }

    /// Write checked String values (as [`Model::set`]: an error leaves the model unchanged;
    /// the error names the variable). The default refuses.
    fn set_strings(
        &mut self,
        _ctx: &mut Context,
        indices: &[usize],
        _values: &[&str],
    ) -> Result<(), String> {
        Err(format!(
            "{} declares String variables ({} given) but does not implement Model::set_strings",
            Self::info().model_name,
            indices.len()
        ))
    }

    /// fmi2ExitInitializationMode: validate everything and get ready to step from
    /// `ctx.start_time_s`. An error is fmi2Error: the instance enters the error state (reset it,
    /// or restore an FMU state, and set the parameters again).
    fn exit_initialization(&mut self, ctx: &mut Context) -> Result<(), String>;

    /// Advance from `t_start_s` (the current time) to `t_end_s`.
    fn do_step(
        &mut self,
        ctx: &mut Context,
        t_start_s: f64,
        t_end_s: f64,
    ) -> Result<StepOutcome, StepError>;

    /// The model's state now.
    fn snapshot(&self) -> Self::State;

    /// Check a snapshot before it is restored or accepted from serialized bytes: that it can
    /// have been taken in `model_state` at `time_s` (with `terminated` as fmi2Terminated) and
    /// that every value in it is valid. The core has checked its own fields.
    fn validate_state(
        state: &Self::State,
        model_state: ModelState,
        time_s: f64,
        terminated: bool,
    ) -> Result<(), String>;

    /// Restore a snapshot taken by [`Model::snapshot`] (possibly of another instance), checked
    /// by [`Model::validate_state`].
    fn restore(&mut self, ctx: &mut Context, state: &Self::State) -> Result<(), String>;
}

/// The default value check: finite, inside `[min, max]` of a Real or Integer, an item of an
/// Enumeration, 0 or 1 for a Boolean. Messages name the variable, the value and what is allowed.
/// (String values are checked by the core and [`Model::check_string`], never here.)
pub fn check_declared(info: &ModelInfo, var: &Variable, value: f64) -> Result<(), String> {
    let allowed = info.range_text(var);
    if let Kind::String { .. } = var.kind {
        return Err(format!(
            "{} is a String variable: set it with fmi2SetString",
            var.name
        ));
    }
    if !value.is_finite() {
        return Err(format!(
            "{} = {value}: not a finite number; allowed {allowed}",
            var.name
        ));
    }
    let in_range = match var.kind {
        Kind::Real { min, max, .. } => {
            min.is_none_or(|m| value >= m) && max.is_none_or(|m| value <= m)
        }
        Kind::Integer { min, max } => {
            min.is_none_or(|m| value >= f64::from(m)) && max.is_none_or(|m| value <= f64::from(m))
        }
        Kind::Boolean => value == 0.0 || value == 1.0,
        Kind::Enumeration { declared_type } => info
            .enumeration(declared_type)
            .is_some_and(|t| t.item(value as i32).is_some() && value.fract() == 0.0),
        Kind::String { .. } => unreachable!("answered above"),
    };
    if in_range {
        Ok(())
    } else {
        let what = if matches!(var.kind, Kind::Enumeration { .. }) {
            "unknown value"
        } else {
            "out of range"
        };
        Err(format!("{} = {value}: {what}; allowed {allowed}", var.name))
    }
}
