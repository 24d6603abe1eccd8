//! The FMI 2.0 Co-Simulation instance as safe Rust: state machine, value access through the
//! variable table, stepping, FMU state. No FFI types: [`super::ffi`] translates.
//!
//! Every call returns a [`Status`]; messages for the logger are queued in [`Instance::log`] and
//! drained by the FFI layer after the call.

use serde::{Deserialize, Serialize};

use super::model_description::guid;
use super::variables::{lookup, Access, Causality, VarType, Variability, Variable};
use crate::dynamics::ExternalInputs;
use crate::sim::{Outputs, Parameters, RunState, SimError, Simulator, StepOutcome};

/// FMI status, in increasing severity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// Log categories (declared in the model description, same order).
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

/// FMI 2.0 Co-Simulation model states.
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

/// The one table of allowed states per function (FMI 2.0.4 §4.2.4, CS state machine).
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

/// A plain, serializable snapshot of an instance (FMU state).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FmuState {
    pub model_state: ModelState,
    pub params: Parameters,
    pub inputs: ExternalInputs,
    pub start_time_s: f64,
    pub stop_time_s: Option<f64>,
    pub run: Option<RunState>,
    pub last_successful_time_s: f64,
    pub terminated: bool,
}

/// Magic prefix and format version of serialized FMU states.
const STATE_MAGIC: &[u8] = b"HYPERSPIN-STATE-1\n";

/// One FMU instance.
#[derive(Debug)]
pub struct Instance {
    pub instance_name: String,
    state: ModelState,
    params: Parameters,
    inputs: ExternalInputs,
    start_time_s: f64,
    stop_time_s: Option<f64>,
    sim: Option<Simulator>,
    /// Simulator built from the current parameters before initialization ends, for outputs.
    provisional: Option<Simulator>,
    last_successful_time_s: f64,
    terminated: bool,
    logging_on: bool,
    categories: u8,
    /// status.tumbling at the last communication point (to log its onset once).
    tumbling_seen: bool,
    /// Validity flags of the heating model at the last communication point (to warn once per
    /// crossing into a region where a correlation leaves its range).
    validity_seen: crate::thermal::Validity,
    /// Messages waiting for the logger.
    pub log: Vec<LogRecord>,
}

type Res<T = ()> = Result<T, (Status, String)>;

fn err<T>(msg: impl Into<String>) -> Res<T> {
    Err((Status::Error, msg.into()))
}

impl Instance {
    /// fmi2Instantiate: checks the GUID and the type. On failure returns the message to log.
    pub fn instantiate(
        instance_name: &str,
        is_co_simulation: bool,
        fmu_guid: &str,
        resource_location: Option<&str>,
        logging_on: bool,
    ) -> Result<Self, String> {
        if instance_name.is_empty() {
            return Err("fmi2Instantiate: instanceName must not be empty".into());
        }
        if !is_co_simulation {
            return Err(
                "fmi2Instantiate: fmuType must be fmi2CoSimulation; HyperSpin provides no Model Exchange interface"
                    .into(),
            );
        }
        if fmu_guid != guid() {
            return Err(format!(
                "fmi2Instantiate: fmuGUID {fmu_guid} does not match this binary's GUID {}: the modelDescription.xml and the binary come from different builds",
                guid()
            ));
        }
        let mut inst = Self {
            instance_name: instance_name.to_string(),
            state: ModelState::Instantiated,
            params: Parameters::default(),
            inputs: ExternalInputs::default(),
            start_time_s: 0.0,
            stop_time_s: None,
            sim: None,
            provisional: None,
            last_successful_time_s: 0.0,
            terminated: false,
            logging_on,
            categories: 0xff,
            tumbling_seen: false,
            validity_seen: Default::default(),
            log: Vec::new(),
        };
        if let Some(uri) = resource_location {
            let path = resource_path(uri);
            inst.verbose(format!(
                "fmi2Instantiate: resources at {} (none are needed)",
                path.as_deref().unwrap_or("<not a file URI>")
            ));
        }
        Ok(inst)
    }

    pub fn model_state(&self) -> ModelState {
        self.state
    }

    /// Queue a message if its category is enabled.
    fn push_log(&mut self, status: Status, category: Category, message: String) {
        // Errors and warnings are always reported; the other categories follow
        // fmi2SetDebugLogging.
        let essential = matches!(category, Category::StatusError | Category::StatusWarning);
        if (essential || self.logging_on) && self.categories & category.bit() != 0 {
            self.log.push(LogRecord {
                status,
                category,
                message,
            });
        }
    }

    fn verbose(&mut self, message: String) {
        self.push_log(Status::Ok, Category::Verbose, message);
    }

    /// Record the outcome of a call: log errors, move to the error state when required.
    fn finish(&mut self, func: &str, r: Res, fatal_state: bool) -> Status {
        match r {
            Ok(()) => Status::Ok,
            Err((status, msg)) => {
                let cat = if status >= Status::Error {
                    Category::StatusError
                } else {
                    Category::StatusWarning
                };
                self.push_log(status, cat, format!("{func}: {msg}"));
                if fatal_state && status >= Status::Error {
                    self.state = if status == Status::Fatal {
                        ModelState::Fatal
                    } else {
                        ModelState::Error
                    };
                }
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

    /// Log a message from the FFI layer (argument errors found before the call reaches here).
    pub fn report(&mut self, status: Status, message: String) -> Status {
        let cat = if status >= Status::Error {
            Category::StatusError
        } else {
            Category::StatusWarning
        };
        self.push_log(status, cat, message);
        status
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::SetDebugLogging, "fmi2SetDebugLogging")?;
            let mut mask = 0u8;
            for c in categories {
                match Category::ALL.iter().find(|k| k.name() == c) {
                    Some(k) => mask |= k.bit(),
                    None => {
                        return err(format!(
                            "unknown log category \"{c}\"; declared: logStatusError, logStatusWarning, logEvents, logVerbose"
                        ))
                    }
                }
            }
            self.logging_on = on;
            self.categories = if categories.is_empty() { 0xff } else { mask };
            Ok(())
        })();
        self.finish("fmi2SetDebugLogging", r, false)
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
                    "fmi2SetupExperiment: tolerance {tol} noted; the solver uses solver.relative_tolerance = {}",
                    self.params.solver.relative_tolerance
                ));
            }
            self.start_time_s = start_time;
            self.stop_time_s = stop_time;
            self.last_successful_time_s = start_time;
            Ok(())
        })();
        self.finish("fmi2SetupExperiment", r, false)
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        let r = self.check_state(Func::EnterInitializationMode, "fmi2EnterInitializationMode");
        if r.is_ok() {
            self.state = ModelState::InitializationMode;
        }
        self.finish("fmi2EnterInitializationMode", r, false)
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::ExitInitializationMode, "fmi2ExitInitializationMode")?;
            let mut sim = Simulator::new_reusing(
                self.params.clone(),
                self.start_time_s,
                self.provisional.as_ref(),
            )
            .map_err(|e| (Status::Error, e.to_string()))?;
            self.provisional = None;
            sim.set_inputs(self.inputs);
            let mp = *sim.mass_properties();
            let validity = sim.outputs().heating.validity;
            let at_launch: Vec<&str> = validity.newly_set(&Default::default()).collect();
            for what in at_launch {
                self.push_log(
                    Status::Warning,
                    Category::StatusWarning,
                    format!("heating model at the start: {what}"),
                );
            }
            self.validity_seen = validity;
            self.sim = Some(sim);
            self.state = ModelState::StepComplete;
            self.terminated = false;
            self.last_successful_time_s = self.start_time_s;
            self.push_log(
                Status::Ok,
                Category::Events,
                format!(
                    "initialized at t = {} s: mass {} kg, I = ({:.6}, {:.6}, {:.6}) kg m2",
                    self.start_time_s,
                    mp.mass_kg,
                    mp.inertia_x_kg_m2,
                    mp.inertia_y_kg_m2,
                    mp.inertia_z_kg_m2
                ),
            );
            Ok(())
        })();
        // Bad parameters leave the instance in initialization mode, so they can be corrected.
        self.finish("fmi2ExitInitializationMode", r, false)
    }

    pub fn terminate(&mut self) -> Status {
        let r = self.check_state(Func::Terminate, "fmi2Terminate");
        if r.is_ok() {
            self.state = ModelState::Terminated;
        }
        self.finish("fmi2Terminate", r, false)
    }

    pub fn reset(&mut self) -> Status {
        let r = self.check_state(Func::Reset, "fmi2Reset");
        if r.is_ok() {
            self.state = ModelState::Instantiated;
            self.params = Parameters::default();
            self.inputs = ExternalInputs::default();
            self.start_time_s = 0.0;
            self.stop_time_s = None;
            // Keep the last simulator as a cache of derived data (the aerodynamic table).
            if let Some(sim) = self.sim.take() {
                self.provisional = Some(sim);
            }
            self.last_successful_time_s = 0.0;
            self.terminated = false;
        }
        self.finish("fmi2Reset", r, false)
    }

    /// Outputs now: from the running simulator, or from a provisional one built from the current
    /// parameters (before and during initialization; rebuilt only when a parameter changed, and
    /// reusing the aerodynamic table when the geometry did not change).
    fn outputs(&mut self) -> Res<Outputs> {
        if let Some(sim) = &self.sim {
            return Ok(sim.outputs());
        }
        let stale = self
            .provisional
            .as_ref()
            .is_none_or(|p| p.parameters() != &self.params || p.time_s() != self.start_time_s);
        if stale {
            let sim = Simulator::new_reusing(
                self.params.clone(),
                self.start_time_s,
                self.provisional.as_ref(),
            )
            .map_err(|e| (Status::Error, e.to_string()))?;
            self.provisional = Some(sim);
        }
        let sim = self.provisional.as_mut().expect("built above");
        sim.set_inputs(self.inputs);
        Ok(sim.outputs())
    }

    /// Read values of one base type.
    pub fn get(&mut self, var_type: VarType, vrs: &[u32], out: &mut [f64]) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::GetValues, "fmi2Get")?;
            let vars: Vec<&Variable> = vrs
                .iter()
                .map(|&vr| {
                    lookup(var_type, vr).ok_or((
                        Status::Error,
                        format!("unknown {var_type:?} value reference {vr}"),
                    ))
                })
                .collect::<Res<_>>()?;
            let need_outputs = vars.iter().any(|v| matches!(v.access, Access::Output(_)));
            let outputs = if need_outputs {
                Some(self.outputs()?)
            } else {
                None
            };
            let need_mass = vars.iter().any(|v| matches!(v.access, Access::Derived(_)));
            let mass = if need_mass {
                Some(
                    self.params
                        .effective_mass()
                        .map_err(|e| (Status::Error, e.to_string()))?,
                )
            } else {
                None
            };
            for (v, o) in vars.iter().zip(out.iter_mut()) {
                *o = match v.access {
                    Access::Param { get, .. } => get(&self.params),
                    Access::Input { get, .. } => get(&self.inputs),
                    Access::Output(get) => get(outputs.as_ref().expect("computed above")),
                    Access::Derived(get) => {
                        get(mass.as_ref().expect("computed above"), &self.params)
                    }
                    Access::Time => self.sim.as_ref().map_or(self.start_time_s, |s| s.time_s()),
                };
            }
            Ok(())
        })();
        self.finish("fmi2Get", r, false)
    }

    /// Check that `v` may be set to `x` now.
    fn check_set(&self, v: &Variable, x: f64) -> Res {
        let when = match (v.causality, v.variability) {
            (Causality::Parameter, Variability::Fixed) => INST | INIT,
            (Causality::Parameter, Variability::Tunable) | (Causality::Input, _) => {
                INST | INIT | DONE
            }
            _ => {
                return err(format!(
                    "{} is an {} and cannot be set",
                    v.name,
                    match v.causality {
                        Causality::Output => "output",
                        Causality::CalculatedParameter => "calculated parameter",
                        _ => "independent variable",
                    }
                ))
            }
        };
        if when & self.state.bit() == 0 {
            return err(format!(
                "{} ({:?} {:?}) cannot be set in state {:?}: fixed parameters only before the end of initialization, tunable parameters and inputs also at communication points",
                v.name, v.variability, v.causality, self.state
            ));
        }
        if !x.is_finite() {
            return err(format!(
                "{} = {x}: not a finite number; allowed {}",
                v.name,
                v.range_text()
            ));
        }
        if !v.enumeration.is_empty() && !v.enumeration.iter().any(|e| f64::from(e.0) == x) {
            return err(format!(
                "{} = {x}: unknown value; allowed {}",
                v.name,
                v.range_text()
            ));
        }
        if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) {
            return err(format!(
                "{} = {x}: out of range; allowed {}",
                v.name,
                v.range_text()
            ));
        }
        Ok(())
    }

    /// Write values of one base type. All values are checked before any is applied.
    pub fn set(&mut self, var_type: VarType, vrs: &[u32], values: &[f64]) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::SetValues, "fmi2Set")?;
            let mut vars = Vec::with_capacity(vrs.len());
            for (&vr, &x) in vrs.iter().zip(values) {
                let v = lookup(var_type, vr).ok_or((
                    Status::Error,
                    format!("unknown {var_type:?} value reference {vr}"),
                ))?;
                self.check_set(v, x)?;
                vars.push(v);
            }
            let mut params = self.params.clone();
            let mut inputs = self.inputs;
            let mut tunable_changed = false;
            for (v, &x) in vars.iter().zip(values) {
                match v.access {
                    Access::Param { set, .. } => {
                        set(&mut params, x);
                        tunable_changed = true;
                    }
                    Access::Input { set, .. } => set(&mut inputs, x),
                    _ => unreachable!("checked by check_set"),
                }
            }
            if let Some(sim) = self.sim.as_mut() {
                if tunable_changed {
                    sim.set_tunable(&params)
                        .map_err(|e| (Status::Error, e.to_string()))?;
                }
                sim.set_inputs(inputs);
            }
            self.params = params;
            self.inputs = inputs;
            Ok(())
        })();
        self.finish("fmi2Set", r, false)
    }

    pub fn do_step(&mut self, tc: f64, h: f64) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::DoStep, "fmi2DoStep")?;
            if !h.is_finite() || h <= 0.0 {
                return err(format!(
                    "communicationStepSize = {h}: must be finite and > 0"
                ));
            }
            let sim = self.sim.as_mut().expect("simulator exists in stepComplete");
            let t = sim.time_s();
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
            match sim.step_to(t_end) {
                Ok(StepOutcome::Completed) => {
                    let outputs = sim.outputs();
                    if !sim.state().y.iter().all(|v| v.is_finite())
                        || !outputs.altitude_m.is_finite()
                    {
                        self.state = ModelState::Error;
                        return Err((
                            Status::Error,
                            format!("non-finite state at t = {t_end} s (divergence); reset or restore an FMU state"),
                        ));
                    }
                    self.last_successful_time_s = t_end;
                    if outputs.tumbling && !self.tumbling_seen {
                        self.push_log(
                            Status::Ok,
                            Category::Events,
                            format!(
                                "tumbling: total angle of attack exceeded analysis.tumble_threshold = {} rad by t = {t_end} s",
                                self.params.tumble_threshold_rad
                            ),
                        );
                    }
                    self.tumbling_seen = outputs.tumbling;
                    let validity = outputs.heating.validity;
                    let crossed: Vec<&str> = validity.newly_set(&self.validity_seen).collect();
                    for what in crossed {
                        self.push_log(
                            Status::Warning,
                            Category::StatusWarning,
                            format!("heating model at t = {t_end:.6} s: {what}"),
                        );
                    }
                    self.validity_seen = validity;
                    Ok(())
                }
                Ok(StepOutcome::Impact { time_s }) => {
                    self.last_successful_time_s = time_s;
                    self.terminated = true;
                    self.state = ModelState::StepFailed;
                    self.push_log(
                        Status::Ok,
                        Category::Events,
                        format!("ground impact at t = {time_s} s"),
                    );
                    Err((
                        Status::Discard,
                        format!(
                            "ground impact at t = {time_s} s, before the end of the step at {t_end} s; the simulation has terminated (fmi2Terminated = true, fmi2LastSuccessfulTime = {time_s})"
                        ),
                    ))
                }
                Err(SimError::Integration(e)) => {
                    self.state = ModelState::Error;
                    Err((Status::Error, format!("{e}; reset or restore an FMU state")))
                }
                Err(e) => err(e.to_string()),
            }
        })();
        self.finish("fmi2DoStep", r, false)
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&mut self) -> Result<f64, Status> {
        match self.check_state(Func::GetStatus, "fmi2GetRealStatus") {
            Ok(()) => Ok(self.last_successful_time_s),
            Err(e) => Err(self.finish("fmi2GetRealStatus", Err(e), false)),
        }
    }

    /// fmi2GetBooleanStatus(fmi2Terminated).
    pub fn terminated(&mut self) -> Result<bool, Status> {
        match self.check_state(Func::GetStatus, "fmi2GetBooleanStatus") {
            Ok(()) => Ok(self.terminated),
            Err(e) => Err(self.finish("fmi2GetBooleanStatus", Err(e), false)),
        }
    }

    /// Report a call that HyperSpin does not support.
    pub fn unsupported(&mut self, func: &str, why: &str) -> Status {
        self.finish(func, err(format!("not supported: {why}")), false)
    }

    /// fmi2GetFMUstate: a snapshot of everything that defines the instance.
    pub fn snapshot(&mut self) -> Result<FmuState, Status> {
        if let Err(e) = self.check_state(Func::GetFmuState, "fmi2GetFMUstate") {
            return Err(self.finish("fmi2GetFMUstate", Err(e), false));
        }
        Ok(FmuState {
            model_state: self.state,
            params: self.params.clone(),
            inputs: self.inputs,
            start_time_s: self.start_time_s,
            stop_time_s: self.stop_time_s,
            run: self.sim.as_ref().map(|s| s.state().clone()),
            last_successful_time_s: self.last_successful_time_s,
            terminated: self.terminated,
        })
    }

    /// fmi2SetFMUstate: restore a snapshot (which is not consumed).
    pub fn restore(&mut self, s: &FmuState) -> Status {
        let r = (|| -> Res {
            self.check_state(Func::SetFmuState, "fmi2SetFMUstate")?;
            let sim = match &s.run {
                Some(run) => {
                    let cache = self.sim.as_ref().or(self.provisional.as_ref());
                    let mut sim = Simulator::new_reusing(s.params.clone(), s.start_time_s, cache)
                        .map_err(|e| {
                        (
                            Status::Error,
                            format!("the FMU state holds invalid parameters: {e}"),
                        )
                    })?;
                    sim.set_inputs(s.inputs);
                    sim.set_state(run.clone());
                    Some(sim)
                }
                None => None,
            };
            self.sim = sim;
            self.state = s.model_state;
            self.params = s.params.clone();
            self.inputs = s.inputs;
            self.start_time_s = s.start_time_s;
            self.stop_time_s = s.stop_time_s;
            self.last_successful_time_s = s.last_successful_time_s;
            self.terminated = s.terminated;
            self.tumbling_seen = s.run.as_ref().is_some_and(|r| r.tumbling);
            self.verbose(format!(
                "fmi2SetFMUstate: restored state {:?} at t = {} s",
                s.model_state,
                s.run.as_ref().map_or(s.start_time_s, |r| r.time_s)
            ));
            Ok(())
        })();
        self.finish("fmi2SetFMUstate", r, false)
    }

    /// Check that a state function may be called now (free/serialize/deserialize).
    pub fn check_call(&mut self, f: Func, name: &str) -> Status {
        let r = self.check_state(f, name);
        self.finish(name, r, false)
    }
}

/// Serialize an FMU state to position-independent bytes (a versioned JSON document; floats
/// round-trip exactly).
pub fn serialize_state(s: &FmuState) -> Vec<u8> {
    let mut out = STATE_MAGIC.to_vec();
    out.extend(serde_json::to_vec(s).expect("FmuState is plain data"));
    out
}

/// Inverse of [`serialize_state`].
pub fn deserialize_state(bytes: &[u8]) -> Result<FmuState, String> {
    let body = bytes.strip_prefix(STATE_MAGIC).ok_or_else(|| {
        "not a serialized HyperSpin FMU state (wrong header or version)".to_string()
    })?;
    serde_json::from_slice(body).map_err(|e| format!("corrupt serialized FMU state: {e}"))
}

/// Path of a `file:` resource URI (`file:/abs`, `file:///abs`, `file:////abs`, or
/// `file://localhost/abs`), percent-decoded; None for other schemes.
pub fn resource_path(uri: &str) -> Option<String> {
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
    }

    #[test]
    fn serialized_state_round_trips_bit_identically() {
        let mut i = Instance::instantiate("a", true, guid(), None, false).unwrap();
        i.setup_experiment(None, 0.0, None);
        i.enter_initialization_mode();
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        assert_eq!(i.do_step(0.0, 0.05), Status::Ok);
        let s = i.snapshot().unwrap();
        let back = deserialize_state(&serialize_state(&s)).unwrap();
        assert_eq!(s, back);
    }
}
