//! AttitudeController: a minimal FMI 2.0 Co-Simulation FMU that closes HyperSpin's attitude loop.
//!
//! The law (identical, operation for operation, to `validation/control/attitude_hold.py`):
//!
//! ```text
//!   c      = max(cm_alpha, cm_alpha_min)                  overturning slope used for scheduling
//!   k_ot   = max(dynamic_pressure * S * d * c, 0)         aerodynamic overturning stiffness, N m/rad
//!   K_p    = (1 + stiffness_ratio) * k_ot                 cancels k_ot, adds stiffness_ratio * k_ot
//!   K_d    = 2 * damping_ratio * sqrt(stiffness_ratio * k_ot * inertia_y)
//!   M_y    = -K_p * alpha - K_d * q                       (alpha' ~ +q)
//!   M_z    = +K_p * beta  - K_d * r                       (beta'  ~ -r)
//!   |(M_y, M_z)| limited to max_moment, direction kept    (authority limit)
//! ```
//!
//! The controller has no state: its outputs are a direct feedthrough of its inputs, evaluated
//! whenever they are read. `fmi2DoStep` only advances the slave's time.
//!
//! Every exported function checks its pointers, runs its body under `catch_unwind` (a panic
//! becomes fmi2Fatal and never unwinds into the importer) and follows the FMI 2.0 CS state
//! machine (instantiated -> initialization mode -> step mode -> terminated, error on misuse).
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi2::*;

/// GUID of this model description (bump when the variable list changes).
pub const GUID: &str = "{5e0c1a7e-2b7d-4c5e-9a51-a77c0c7e0001}";
pub const MODEL_IDENTIFIER: &str = "AttitudeController";

// ------------------------------------------------------------------------------------------
// Variables
// ------------------------------------------------------------------------------------------

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

pub struct Var {
    pub name: &'static str,
    pub vr: u32,
    pub causality: Causality,
    pub unit: &'static str,
    pub start: f64,
    pub description: &'static str,
}

pub const VR_ALPHA: u32 = 0;
pub const VR_BETA: u32 = 1;
pub const VR_Q: u32 = 2;
pub const VR_R: u32 = 3;
pub const VR_DYNAMIC_PRESSURE: u32 = 4;
pub const VR_CM_ALPHA: u32 = 5;
pub const VR_MOMENT_Y: u32 = 10;
pub const VR_MOMENT_Z: u32 = 11;
pub const VR_MOMENT_DEMAND: u32 = 12;
pub const VR_REFERENCE_AREA: u32 = 20;
pub const VR_REFERENCE_LENGTH: u32 = 21;
pub const VR_INERTIA_Y: u32 = 22;
pub const VR_STIFFNESS_RATIO: u32 = 23;
pub const VR_DAMPING_RATIO: u32 = 24;
pub const VR_MAX_MOMENT: u32 = 25;
pub const VR_CM_ALPHA_MIN: u32 = 26;

/// Thesis Ram Accelerator vehicle: d = 0.65 m, S = pi d^2 / 4.
const D_REF: f64 = 0.65;
const S_REF: f64 = std::f64::consts::PI * D_REF * D_REF / 4.0;

use Causality::*;
pub const VARIABLES: &[Var] = &[
    Var { name: "alpha", vr: VR_ALPHA, causality: Input, unit: "rad", start: 0.0,
          description: "Angle of attack atan2(w, u) in body axes (HyperSpin attitude.alpha)" },
    Var { name: "beta", vr: VR_BETA, causality: Input, unit: "rad", start: 0.0,
          description: "Sideslip asin(v/V) in body axes (HyperSpin attitude.beta)" },
    Var { name: "q", vr: VR_Q, causality: Input, unit: "rad/s", start: 0.0,
          description: "Body pitch rate (HyperSpin rates.q)" },
    Var { name: "r", vr: VR_R, causality: Input, unit: "rad/s", start: 0.0,
          description: "Body yaw rate (HyperSpin rates.r)" },
    Var { name: "dynamic_pressure", vr: VR_DYNAMIC_PRESSURE, causality: Input, unit: "Pa", start: 0.0,
          description: "Dynamic pressure (HyperSpin velocity.dynamic_pressure)" },
    Var { name: "cm_alpha", vr: VR_CM_ALPHA, causality: Input, unit: "1/rad", start: 0.0,
          description: "Overturning-moment slope, positive unstable (HyperSpin aero.cm_alpha)" },
    Var { name: "moment_y", vr: VR_MOMENT_Y, causality: Output, unit: "N.m", start: 0.0,
          description: "Commanded control moment about body y (to HyperSpin control.moment_y)" },
    Var { name: "moment_z", vr: VR_MOMENT_Z, causality: Output, unit: "N.m", start: 0.0,
          description: "Commanded control moment about body z (to HyperSpin control.moment_z)" },
    Var { name: "moment_demand", vr: VR_MOMENT_DEMAND, causality: Output, unit: "N.m", start: 0.0,
          description: "Magnitude of the unlimited PD demand; above max_moment the output is saturated" },
    Var { name: "reference_area", vr: VR_REFERENCE_AREA, causality: Parameter, unit: "m2", start: S_REF,
          description: "Aerodynamic reference area S" },
    Var { name: "reference_length", vr: VR_REFERENCE_LENGTH, causality: Parameter, unit: "m", start: D_REF,
          description: "Aerodynamic reference length d of C_m" },
    Var { name: "inertia_y", vr: VR_INERTIA_Y, causality: Parameter, unit: "kg.m2", start: 5231.0,
          description: "Transverse inertia I_y about the cg, sets the damping gain" },
    Var { name: "stiffness_ratio", vr: VR_STIFFNESS_RATIO, causality: Parameter, unit: "1", start: 1.0,
          description: "Closed-loop restoring stiffness as a multiple of the aerodynamic overturning stiffness" },
    Var { name: "damping_ratio", vr: VR_DAMPING_RATIO, causality: Parameter, unit: "1", start: 0.7,
          description: "Closed-loop damping ratio of the (rigid-body, constant-coefficient) short-period mode" },
    Var { name: "max_moment", vr: VR_MAX_MOMENT, causality: Parameter, unit: "N.m", start: 4.0e6,
          description: "Authority limit on the magnitude of (moment_y, moment_z)" },
    Var { name: "cm_alpha_min", vr: VR_CM_ALPHA_MIN, causality: Parameter, unit: "1/rad", start: 1.0,
          description: "Floor on the scheduling slope so that the gains stay finite and damped if C_m,alpha falls" },
];

fn var(vr: u32) -> Option<&'static Var> {
    VARIABLES.iter().find(|v| v.vr == vr)
}

// ------------------------------------------------------------------------------------------
// The control law
// ------------------------------------------------------------------------------------------

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    pub reference_area: f64,
    pub reference_length: f64,
    pub inertia_y: f64,
    pub stiffness_ratio: f64,
    pub damping_ratio: f64,
    pub max_moment: f64,
    pub cm_alpha_min: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    pub alpha: f64,
    pub beta: f64,
    pub q: f64,
    pub r: f64,
    pub dynamic_pressure: f64,
    pub cm_alpha: f64,
}

/// (moment_y, moment_z, unlimited demand magnitude).
pub fn law(p: &Params, u: &Inputs) -> (f64, f64, f64) {
    let c = if u.cm_alpha > p.cm_alpha_min {
        u.cm_alpha
    } else {
        p.cm_alpha_min
    };
    let k_ot = u.dynamic_pressure * p.reference_area * p.reference_length * c;
    let k_ot = if k_ot > 0.0 { k_ot } else { 0.0 };
    let kp = (1.0 + p.stiffness_ratio) * k_ot;
    let kd = 2.0 * p.damping_ratio * (p.stiffness_ratio * k_ot * p.inertia_y).sqrt();
    let my = -kp * u.alpha - kd * u.q;
    let mz = kp * u.beta - kd * u.r;
    let demand = (my * my + mz * mz).sqrt();
    if demand > p.max_moment {
        let s = p.max_moment / demand;
        (my * s, mz * s, demand)
    } else {
        (my, mz, demand)
    }
}

impl Params {
    fn defaults() -> Self {
        let s = |vr| var(vr).map(|v| v.start).unwrap_or(f64::NAN);
        Params {
            reference_area: s(VR_REFERENCE_AREA),
            reference_length: s(VR_REFERENCE_LENGTH),
            inertia_y: s(VR_INERTIA_Y),
            stiffness_ratio: s(VR_STIFFNESS_RATIO),
            damping_ratio: s(VR_DAMPING_RATIO),
            max_moment: s(VR_MAX_MOMENT),
            cm_alpha_min: s(VR_CM_ALPHA_MIN),
        }
    }

    /// The first out-of-range parameter, as (name, reason).
    pub fn check(&self) -> Result<(), String> {
        let positive = [
            ("reference_area", self.reference_area),
            ("reference_length", self.reference_length),
            ("inertia_y", self.inertia_y),
            ("stiffness_ratio", self.stiffness_ratio),
            ("max_moment", self.max_moment),
        ];
        for (n, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{n} = {v} must be finite and > 0"));
            }
        }
        for (n, v) in [
            ("damping_ratio", self.damping_ratio),
            ("cm_alpha_min", self.cm_alpha_min),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{n} = {v} must be finite and >= 0"));
            }
        }
        Ok(())
    }
}

// ------------------------------------------------------------------------------------------
// Instance and state machine
// ------------------------------------------------------------------------------------------

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum State {
    Instantiated,
    Initialization,
    StepMode,
    Terminated,
    Error,
}

const MAGIC: u64 = 0x4154_5449_5455_4445; // "ATTITUDE"

struct Instance {
    magic: u64,
    name: CString,
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    logging_on: bool,
    state: State,
    time: f64,
    params: Params,
    inputs: Inputs,
}

impl Instance {
    fn log(&self, status: fmi2Status, category: &str, msg: &str) {
        if status == fmi2Status_fmi2OK && !self.logging_on {
            return;
        }
        if let Some(f) = self.logger {
            let cat = CString::new(category.replace('\0', " ")).unwrap_or_default();
            let m = CString::new(msg.replace('\0', " ")).unwrap_or_default();
            // SAFETY: the importer's logger with a "%s" format and one C string argument.
            unsafe {
                f(
                    self.env,
                    self.name.as_ptr(),
                    status,
                    cat.as_ptr(),
                    c"%s".as_ptr(),
                    m.as_ptr(),
                )
            };
        }
    }

    fn error(&mut self, msg: &str) -> fmi2Status {
        self.log(fmi2Status_fmi2Error, "logStatusError", msg);
        fmi2Status_fmi2Error
    }

    /// An illegal call for the current state: error, and the instance enters the error state.
    fn illegal(&mut self, func: &str) -> fmi2Status {
        let msg = format!("{func}: not allowed in state {:?}", self.state);
        self.state = State::Error;
        self.error(&msg)
    }

    fn get(&self, vr: u32) -> Option<f64> {
        let p = &self.params;
        let u = &self.inputs;
        Some(match vr {
            VR_ALPHA => u.alpha,
            VR_BETA => u.beta,
            VR_Q => u.q,
            VR_R => u.r,
            VR_DYNAMIC_PRESSURE => u.dynamic_pressure,
            VR_CM_ALPHA => u.cm_alpha,
            VR_MOMENT_Y => law(p, u).0,
            VR_MOMENT_Z => law(p, u).1,
            VR_MOMENT_DEMAND => law(p, u).2,
            VR_REFERENCE_AREA => p.reference_area,
            VR_REFERENCE_LENGTH => p.reference_length,
            VR_INERTIA_Y => p.inertia_y,
            VR_STIFFNESS_RATIO => p.stiffness_ratio,
            VR_DAMPING_RATIO => p.damping_ratio,
            VR_MAX_MOMENT => p.max_moment,
            VR_CM_ALPHA_MIN => p.cm_alpha_min,
            _ => return None,
        })
    }

    fn set(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let v = var(vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
        match v.causality {
            Output => return Err(format!("{} is an output and cannot be set", v.name)),
            Parameter if !matches!(self.state, State::Instantiated | State::Initialization) => {
                return Err(format!(
                    "{} is a fixed parameter: set it before fmi2ExitInitializationMode",
                    v.name
                ))
            }
            _ => {}
        }
        if !value.is_finite() {
            return Err(format!("{} = {value} is not finite", v.name));
        }
        let p = &mut self.params;
        let u = &mut self.inputs;
        match vr {
            VR_ALPHA => u.alpha = value,
            VR_BETA => u.beta = value,
            VR_Q => u.q = value,
            VR_R => u.r = value,
            VR_DYNAMIC_PRESSURE => u.dynamic_pressure = value,
            VR_CM_ALPHA => u.cm_alpha = value,
            VR_REFERENCE_AREA => p.reference_area = value,
            VR_REFERENCE_LENGTH => p.reference_length = value,
            VR_INERTIA_Y => p.inertia_y = value,
            VR_STIFFNESS_RATIO => p.stiffness_ratio = value,
            VR_DAMPING_RATIO => p.damping_ratio = value,
            VR_MAX_MOMENT => p.max_moment = value,
            VR_CM_ALPHA_MIN => p.cm_alpha_min = value,
            _ => return Err(format!("unknown value reference {vr}")),
        }
        Ok(())
    }
}

/// Resolve the component, run `body` under `catch_unwind`.
unsafe fn with<F>(c: fmi2Component, func: &str, body: F) -> fmi2Status
where
    F: FnOnce(&mut Instance) -> fmi2Status,
{
    if c.is_null() {
        return fmi2Status_fmi2Error;
    }
    let inst = &mut *(c as *mut Instance);
    if inst.magic != MAGIC {
        return fmi2Status_fmi2Error;
    }
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(s) => s,
        Err(_) => {
            inst.state = State::Error;
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.log(
                    fmi2Status_fmi2Fatal,
                    "logStatusFatal",
                    &format!("{func}: internal error (panic)"),
                )
            }));
            fmi2Status_fmi2Fatal
        }
    }
}

unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(p, n))
    }
}

// ------------------------------------------------------------------------------------------
// Exported FMI 2.0 functions
// ------------------------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let r = catch_unwind(AssertUnwindSafe(|| {
        let (logger, env) = if functions.is_null() {
            (None, std::ptr::null_mut())
        } else {
            ((*functions).logger, (*functions).componentEnvironment)
        };
        let name = if instanceName.is_null() {
            None
        } else {
            CStr::from_ptr(instanceName).to_str().ok()
        };
        let mut inst = Box::new(Instance {
            magic: MAGIC,
            name: CString::new(name.unwrap_or("AttitudeController")).unwrap_or_default(),
            logger,
            env,
            logging_on: loggingOn != 0,
            state: State::Instantiated,
            time: 0.0,
            params: Params::defaults(),
            inputs: Inputs::default(),
        });
        let fail = |inst: &mut Instance, msg: &str| {
            inst.error(msg);
            std::ptr::null_mut()
        };
        if name.is_none_or(|n| n.is_empty()) {
            return fail(
                &mut inst,
                "fmi2Instantiate: instanceName is NULL, empty or not UTF-8",
            );
        }
        if fmuType != fmi2Type_fmi2CoSimulation {
            return fail(
                &mut inst,
                "fmi2Instantiate: only fmi2CoSimulation is supported",
            );
        }
        if fmuGUID.is_null() || CStr::from_ptr(fmuGUID).to_bytes() != GUID.as_bytes() {
            return fail(
                &mut inst,
                "fmi2Instantiate: fmuGUID does not match this FMU's model description",
            );
        }
        Box::into_raw(inst) as fmi2Component
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() || (*(c as *mut Instance)).magic != MAGIC {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let mut b = Box::from_raw(c as *mut Instance);
        b.magic = 0;
        drop(b);
    }));
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with(c, "fmi2SetDebugLogging", |i| {
        if slice(categories, nCategories).is_none() {
            return i.error("fmi2SetDebugLogging: categories is NULL");
        }
        i.logging_on = loggingOn != 0;
        fmi2Status_fmi2OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    _stopTimeDefined: fmi2Boolean,
    _stopTime: fmi2Real,
) -> fmi2Status {
    with(c, "fmi2SetupExperiment", |i| {
        if i.state != State::Instantiated {
            return i.illegal("fmi2SetupExperiment");
        }
        if !startTime.is_finite() {
            return i.error("fmi2SetupExperiment: startTime is not finite");
        }
        i.time = startTime;
        fmi2Status_fmi2OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2EnterInitializationMode", |i| {
        if i.state != State::Instantiated {
            return i.illegal("fmi2EnterInitializationMode");
        }
        i.state = State::Initialization;
        fmi2Status_fmi2OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2ExitInitializationMode", |i| {
        if i.state != State::Initialization {
            return i.illegal("fmi2ExitInitializationMode");
        }
        if let Err(e) = i.params.check() {
            return i.error(&format!("fmi2ExitInitializationMode: {e}"));
        }
        i.state = State::StepMode;
        fmi2Status_fmi2OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2Terminate", |i| {
        if i.state != State::StepMode {
            return i.illegal("fmi2Terminate");
        }
        i.state = State::Terminated;
        fmi2Status_fmi2OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2Reset", |i| {
        i.state = State::Instantiated;
        i.time = 0.0;
        i.params = Params::defaults();
        i.inputs = Inputs::default();
        fmi2Status_fmi2OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    with(c, "fmi2GetReal", |i| {
        if matches!(i.state, State::Instantiated) {
            return i.illegal("fmi2GetReal");
        }
        let (Some(vr), Some(value)) = (slice(vr, nvr), slice_mut(value, nvr)) else {
            return i.error("fmi2GetReal: vr or value is NULL");
        };
        for (r, v) in vr.iter().zip(value.iter_mut()) {
            match i.get(*r) {
                Some(x) => *v = x,
                None => return i.error(&format!("fmi2GetReal: unknown value reference {r}")),
            }
        }
        fmi2Status_fmi2OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    with(c, "fmi2SetReal", |i| {
        if matches!(i.state, State::Terminated | State::Error) {
            return i.illegal("fmi2SetReal");
        }
        let (Some(vr), Some(value)) = (slice(vr, nvr), slice(value, nvr)) else {
            return i.error("fmi2SetReal: vr or value is NULL");
        };
        for (r, v) in vr.iter().zip(value.iter()) {
            if let Err(e) = i.set(*r, *v) {
                return i.error(&format!("fmi2SetReal: {e}"));
            }
        }
        fmi2Status_fmi2OK
    })
}

/// Integer, Boolean and String variables: there are none; only empty calls succeed.
macro_rules! no_vars_of_type {
    ($name:ident, $t:ty, $mutability:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            _vr: *const fmi2ValueReference,
            nvr: usize,
            _value: *$mutability $t,
        ) -> fmi2Status {
            with(c, stringify!($name), |i| {
                if nvr == 0 {
                    fmi2Status_fmi2OK
                } else {
                    i.error(concat!(stringify!($name), ": this FMU has no variables of this type"))
                }
            })
        }
    };
}
no_vars_of_type!(fmi2GetInteger, fmi2Integer, mut);
no_vars_of_type!(fmi2GetBoolean, fmi2Boolean, mut);
no_vars_of_type!(fmi2GetString, fmi2String, mut);
no_vars_of_type!(fmi2SetInteger, fmi2Integer, const);
no_vars_of_type!(fmi2SetBoolean, fmi2Boolean, const);
no_vars_of_type!(fmi2SetString, fmi2String, const);

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    with(c, "fmi2DoStep", |i| {
        if i.state != State::StepMode {
            return i.illegal("fmi2DoStep");
        }
        if !(communicationStepSize.is_finite() && communicationStepSize > 0.0) {
            return i.error("fmi2DoStep: communicationStepSize must be finite and > 0");
        }
        let tol = 1e-9 * i.time.abs().max(1.0);
        let gap = (currentCommunicationPoint - i.time).abs();
        if gap.is_nan() || gap > tol {
            let msg = format!(
                "fmi2DoStep: currentCommunicationPoint {currentCommunicationPoint} differs from the slave time {}",
                i.time
            );
            return i.error(&msg);
        }
        i.time = currentCommunicationPoint + communicationStepSize;
        fmi2Status_fmi2OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2CancelStep", |i| {
        i.error("fmi2CancelStep: doStep is synchronous, nothing to cancel")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    with(c, "fmi2GetStatus", |i| {
        if value.is_null() {
            return i.error("fmi2GetStatus: value is NULL");
        }
        i.error("fmi2GetStatus: doStep never returns fmi2Pending")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    with(c, "fmi2GetRealStatus", |i| {
        if value.is_null() {
            return i.error("fmi2GetRealStatus: value is NULL");
        }
        if s == fmi2StatusKind_fmi2LastSuccessfulTime {
            *value = i.time;
            fmi2Status_fmi2OK
        } else {
            i.error("fmi2GetRealStatus: only fmi2LastSuccessfulTime is available")
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    with(c, "fmi2GetIntegerStatus", |i| {
        if value.is_null() {
            return i.error("fmi2GetIntegerStatus: value is NULL");
        }
        i.error("fmi2GetIntegerStatus: no integer status is available")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with(c, "fmi2GetBooleanStatus", |i| {
        if value.is_null() {
            return i.error("fmi2GetBooleanStatus: value is NULL");
        }
        if s == fmi2StatusKind_fmi2Terminated {
            *value = 0;
            fmi2Status_fmi2OK
        } else {
            i.error("fmi2GetBooleanStatus: only fmi2Terminated is available")
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    with(c, "fmi2GetStringStatus", |i| {
        if value.is_null() {
            return i.error("fmi2GetStringStatus: value is NULL");
        }
        i.error("fmi2GetStringStatus: doStep never returns fmi2Pending")
    })
}

/// Capabilities declared false in the model description: always fmi2Error.
macro_rules! unsupported {
    ($name:ident ( $($arg:ident : $t:ty),* )) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, $($arg: $t),*) -> fmi2Status {
            $(let _ = $arg;)*
            with(c, stringify!($name), |i| i.error(concat!(stringify!($name), ": not supported by this FMU")))
        }
    };
}
unsupported!(fmi2GetFMUstate(s: *mut fmi2FMUstate));
unsupported!(fmi2SetFMUstate(s: fmi2FMUstate));
unsupported!(fmi2FreeFMUstate(s: *mut fmi2FMUstate));
unsupported!(fmi2SerializedFMUstateSize(s: fmi2FMUstate, n: *mut usize));
unsupported!(fmi2SerializeFMUstate(s: fmi2FMUstate, b: *mut fmi2Byte, n: usize));
unsupported!(fmi2DeSerializeFMUstate(b: *const fmi2Byte, n: usize, s: *mut fmi2FMUstate));
unsupported!(fmi2GetDirectionalDerivative(
    u: *const fmi2ValueReference, nu: usize, z: *const fmi2ValueReference, nz: usize,
    dv: *const fmi2Real, dz: *mut fmi2Real));
unsupported!(fmi2SetRealInputDerivatives(
    vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, v: *const fmi2Real));
unsupported!(fmi2GetRealOutputDerivatives(
    vr: *const fmi2ValueReference, n: usize, order: *const fmi2Integer, v: *mut fmi2Real));

// Compile-time check of the exported signatures against the fmi2 typedefs of fmi-sys.
const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);
const _: fmi2InstantiateTYPE = Some(fmi2Instantiate);
const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
const _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
const _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
const _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
const _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
const _: fmi2TerminateTYPE = Some(fmi2Terminate);
const _: fmi2ResetTYPE = Some(fmi2Reset);
const _: fmi2GetRealTYPE = Some(fmi2GetReal);
const _: fmi2SetRealTYPE = Some(fmi2SetReal);
const _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);
const _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
const _: fmi2GetStringTYPE = Some(fmi2GetString);
const _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);
const _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
const _: fmi2SetStringTYPE = Some(fmi2SetString);
const _: fmi2DoStepTYPE = Some(fmi2DoStep);
const _: fmi2CancelStepTYPE = Some(fmi2CancelStep);
const _: fmi2GetStatusTYPE = Some(fmi2GetStatus);
const _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
const _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
const _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
const _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
const _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
const _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
const _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
const _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
const _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);

// ------------------------------------------------------------------------------------------
// Model description
// ------------------------------------------------------------------------------------------

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The modelDescription.xml of this FMU.
pub fn model_description() -> String {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{MODEL_IDENTIFIER}\" guid=\"{GUID}\" \
         description=\"Gain-scheduled PD attitude hold for HyperSpin (control.moment_y/z from alpha, beta, q, r), \
         with an authority limit\" author=\"HyperSpin developers\" version=\"{}\" \
         generationTool=\"attitude-controller-md\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n",
        env!("CARGO_PKG_VERSION")
    ));
    x.push_str(&format!(
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" canHandleVariableCommunicationStepSize=\"true\" \
         canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"false\" canSerializeFMUstate=\"false\"/>\n"
    ));
    x.push_str("  <UnitDefinitions>\n");
    for (u, base) in [
        ("1", ""),
        ("rad", ""),
        ("rad/s", " s=\"-1\""),
        ("Pa", " kg=\"1\" m=\"-1\" s=\"-2\""),
        ("1/rad", ""),
        ("N.m", " kg=\"1\" m=\"2\" s=\"-2\""),
        ("m", " m=\"1\""),
        ("m2", " m=\"2\""),
        ("kg.m2", " kg=\"1\" m=\"2\""),
    ] {
        x.push_str(&format!(
            "    <Unit name=\"{u}\">\n      <BaseUnit{base}/>\n    </Unit>\n"
        ));
    }
    x.push_str("  </UnitDefinitions>\n  <ModelVariables>\n");
    for (k, v) in VARIABLES.iter().enumerate() {
        let (causality, variability, initial, start) = match v.causality {
            Input => ("input", "continuous", "", true),
            Output => ("output", "continuous", " initial=\"calculated\"", false),
            Parameter => ("parameter", "fixed", " initial=\"exact\"", true),
        };
        x.push_str(&format!(
            "    <!-- index {} -->\n    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" \
             causality=\"{causality}\" variability=\"{variability}\"{initial}>\n",
            k + 1,
            v.name,
            v.vr,
            xml_escape(v.description)
        ));
        let start = if start {
            format!(" start=\"{:?}\"", v.start)
        } else {
            String::new()
        };
        x.push_str(&format!(
            "      <Real unit=\"{}\"{start}/>\n    </ScalarVariable>\n",
            v.unit
        ));
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let inputs: Vec<String> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Input)
        .map(|(k, _)| (k + 1).to_string())
        .collect();
    let kinds = vec!["dependent"; inputs.len()].join(" ");
    let outputs: Vec<usize> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Output)
        .map(|(k, _)| k + 1)
        .collect();
    for k in &outputs {
        x.push_str(&format!(
            "      <Unknown index=\"{k}\" dependencies=\"{}\" dependenciesKind=\"{kinds}\"/>\n",
            inputs.join(" ")
        ));
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for k in &outputs {
        x.push_str(&format!("      <Unknown index=\"{k}\"/>\n"));
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inputs(alpha: f64, q: f64) -> Inputs {
        Inputs {
            alpha,
            q,
            dynamic_pressure: 6.1e7,
            cm_alpha: 10.8,
            ..Default::default()
        }
    }

    #[test]
    fn law_is_restoring_damping_and_limited() {
        let p = Params {
            max_moment: 1e12,
            ..Params::defaults()
        };
        let (my, mz, _) = law(&p, &inputs(0.01, 0.0));
        assert!(my < 0.0 && mz == 0.0);
        let k_ot = 6.1e7 * p.reference_area * p.reference_length * 10.8;
        assert!((my + 2.0 * k_ot * 0.01).abs() < 1e-6 * k_ot * 0.01);
        let (my, _, _) = law(&p, &inputs(0.0, 1.0));
        assert!(my < 0.0);
        // yaw: beta' ~ -r, so positive beta needs positive M_z
        let (_, mz, _) = law(
            &p,
            &Inputs {
                beta: 0.01,
                ..inputs(0.0, 0.0)
            },
        );
        assert!(mz > 0.0);
        let lim = Params::defaults();
        let (my, mz, demand) = law(
            &lim,
            &Inputs {
                beta: 0.5,
                ..inputs(0.5, 3.0)
            },
        );
        assert!(demand > lim.max_moment);
        assert!(((my * my + mz * mz).sqrt() - lim.max_moment).abs() <= 1e-9 * lim.max_moment);
    }

    #[test]
    fn defaults_are_valid_and_checks_name_the_variable() {
        assert!(Params::defaults().check().is_ok());
        let bad = Params {
            max_moment: -1.0,
            ..Params::defaults()
        };
        assert!(bad.check().unwrap_err().contains("max_moment"));
    }

    #[test]
    fn model_description_lists_every_variable_once() {
        let md = model_description();
        for v in VARIABLES {
            assert_eq!(
                md.matches(&format!("name=\"{}\"", v.name)).count(),
                1,
                "{}",
                v.name
            );
        }
        assert!(md.contains(GUID));
        let mut vrs: Vec<u32> = VARIABLES.iter().map(|v| v.vr).collect();
        vrs.sort();
        vrs.dedup();
        assert_eq!(vrs.len(), VARIABLES.len());
    }

    #[test]
    fn state_machine_and_null_checks() {
        unsafe {
            let name = c"ctrl";
            let guid = CString::new(GUID).unwrap();
            assert!(fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                c"{wrong}".as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0
            )
            .is_null());
            assert!(fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2ModelExchange,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0
            )
            .is_null());
            let c = fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0,
            );
            assert!(!c.is_null());
            assert_eq!(
                fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 0),
                fmi2Status_fmi2Error
            );
            assert_eq!(
                fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                fmi2Status_fmi2OK
            );
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Status_fmi2OK);
            let vr = [VR_ALPHA, VR_DYNAMIC_PRESSURE, VR_CM_ALPHA];
            let val = [0.01, 6.1e7, 10.8];
            assert_eq!(
                fmi2SetReal(c, vr.as_ptr(), 3, val.as_ptr()),
                fmi2Status_fmi2OK
            );
            assert_eq!(
                fmi2SetReal(c, vr.as_ptr(), 3, std::ptr::null()),
                fmi2Status_fmi2Error
            );
            let out = [VR_MOMENT_Y];
            assert_eq!(
                fmi2SetReal(c, out.as_ptr(), 1, val.as_ptr()),
                fmi2Status_fmi2Error
            );
            assert_eq!(fmi2ExitInitializationMode(c), fmi2Status_fmi2OK);
            let mut m = [0.0];
            assert_eq!(
                fmi2GetReal(c, out.as_ptr(), 1, m.as_mut_ptr()),
                fmi2Status_fmi2OK
            );
            assert!(m[0] < 0.0 && m[0] >= -4.0e6);
            // a fixed parameter cannot change in step mode
            let par = [VR_MAX_MOMENT];
            assert_eq!(
                fmi2SetReal(c, par.as_ptr(), 1, [1.0].as_ptr()),
                fmi2Status_fmi2Error
            );
            assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2Status_fmi2OK);
            assert_eq!(fmi2DoStep(c, 0.5, 1e-3, 1), fmi2Status_fmi2Error);
            assert_eq!(fmi2DoStep(c, 1e-3, 1e-3, 1), fmi2Status_fmi2OK);
            assert_eq!(fmi2Terminate(c), fmi2Status_fmi2OK);
            assert_eq!(fmi2DoStep(c, 2e-3, 1e-3, 1), fmi2Status_fmi2Error);
            assert_eq!(fmi2Reset(c), fmi2Status_fmi2OK);
            fmi2FreeInstance(c);
        }
    }
}
