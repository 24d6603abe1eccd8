//! The exported FMI 2.0 Co-Simulation C API: the only module with `unsafe` code.
//!
//! Every function checks its pointers and lengths, runs its body inside `catch_unwind` (a panic
//! becomes fmi2Fatal with a log message; it never unwinds into the host), and forwards the
//! instance's queued messages to the importer's logger with the format `"%s"` and a declared
//! category. Each signature is checked at compile time against the `fmi2…TYPE` typedef of
//! `fmi-sys`.
#![allow(unsafe_code)]
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi2::*;

use super::instance::{
    deserialize_state, serialize_state, Category, FmuState, Func, Instance, Status,
};
use super::variables::VarType;

const MAGIC: u64 = 0x4859_5045_5253_5049; // "HYPERSPI"

/// What an `fmi2Component` points to.
struct Component {
    magic: u64,
    inst: Instance,
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: CString,
}

fn status_code(s: Status) -> fmi2Status {
    match s {
        Status::Ok => fmi2Status_fmi2OK,
        Status::Warning => fmi2Status_fmi2Warning,
        Status::Discard => fmi2Status_fmi2Discard,
        Status::Error => fmi2Status_fmi2Error,
        Status::Fatal => fmi2Status_fmi2Fatal,
    }
}

fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("NULs removed")
}

/// Call the importer's logger with the "%s" format.
unsafe fn emit(
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: &CStr,
    status: Status,
    category: Category,
    message: &str,
) {
    if let Some(log) = logger {
        let cat = to_cstring(category.name());
        let msg = to_cstring(message);
        log(
            env,
            name.as_ptr(),
            status_code(status),
            cat.as_ptr(),
            c"%s".as_ptr(),
            msg.as_ptr(),
        );
    }
}

impl Component {
    unsafe fn flush(&mut self) {
        for rec in std::mem::take(&mut self.inst.log) {
            emit(
                self.logger,
                self.env,
                &self.name,
                rec.status,
                rec.category,
                &rec.message,
            );
        }
    }
}

/// Resolve the component pointer, run `body` under `catch_unwind`, flush the log.
unsafe fn with<F>(c: fmi2Component, func: &str, body: F) -> fmi2Status
where
    F: FnOnce(&mut Component) -> Status,
{
    if c.is_null() {
        return fmi2Status_fmi2Error;
    }
    let comp = &mut *(c as *mut Component);
    if comp.magic != MAGIC {
        return fmi2Status_fmi2Error;
    }
    let result = catch_unwind(AssertUnwindSafe(|| body(&mut *comp)));
    let status = match result {
        Ok(s) => s,
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            comp.inst.log.clear();
            comp.inst.report(
                Status::Fatal,
                format!("{func}: internal error (panic caught at the FMI boundary): {what}"),
            );
            Status::Fatal
        }
    };
    // Flushing itself must not unwind into the host either.
    let _ = catch_unwind(AssertUnwindSafe(|| comp.flush()));
    status_code(status)
}

/// Check an array argument: `n == 0 || !ptr.is_null()`.
unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(ptr, n))
    }
}

unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(ptr, n))
    }
}

unsafe fn opt_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

fn null_arg(comp: &mut Component, func: &str, arg: &str) -> Status {
    comp.inst
        .report(Status::Error, format!("{func}: argument {arg} is NULL"))
}

// ---------------------------------------------------------------------------------------------
// Inquiry and instance lifetime
// ---------------------------------------------------------------------------------------------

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
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // Copy the callbacks: the struct is only valid during this call.
        let cb = std::ptr::read(functions);
        let name_c = if instanceName.is_null() {
            c"".to_owned()
        } else {
            CStr::from_ptr(instanceName).to_owned()
        };
        let fail = |msg: &str| {
            emit(
                cb.logger,
                cb.componentEnvironment,
                &name_c,
                Status::Error,
                Category::StatusError,
                msg,
            );
            std::ptr::null_mut()
        };
        let Some(name) = opt_str(instanceName) else {
            return fail("fmi2Instantiate: instanceName is NULL or not UTF-8");
        };
        let Some(guid) = opt_str(fmuGUID) else {
            return fail("fmi2Instantiate: fmuGUID is NULL");
        };
        let resources = opt_str(fmuResourceLocation);
        match Instance::instantiate(
            name,
            fmuType == fmi2Type_fmi2CoSimulation,
            guid,
            resources,
            loggingOn != 0,
        ) {
            Ok(inst) => {
                let mut comp = Box::new(Component {
                    magic: MAGIC,
                    inst,
                    logger: cb.logger,
                    env: cb.componentEnvironment,
                    name: name_c.clone(),
                });
                comp.flush();
                Box::into_raw(comp) as fmi2Component
            }
            Err(msg) => fail(&msg),
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let comp = c as *mut Component;
        if (*comp).magic != MAGIC {
            return;
        }
        (*comp).magic = 0;
        drop(Box::from_raw(comp));
    }));
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with(c, "fmi2SetDebugLogging", |comp| {
        let Some(cats) = slice(categories, nCategories) else {
            return null_arg(comp, "fmi2SetDebugLogging", "categories");
        };
        let mut names = Vec::with_capacity(cats.len());
        for &p in cats {
            match opt_str(p) {
                Some(s) => names.push(s.to_string()),
                None => return null_arg(comp, "fmi2SetDebugLogging", "categories[i]"),
            }
        }
        comp.inst.set_debug_logging(loggingOn != 0, &names)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    with(c, "fmi2SetupExperiment", |comp| {
        comp.inst.setup_experiment(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2EnterInitializationMode", |comp| {
        comp.inst.enter_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2ExitInitializationMode", |comp| {
        comp.inst.exit_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2Terminate", |comp| comp.inst.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2Reset", |comp| comp.inst.reset())
}

// ---------------------------------------------------------------------------------------------
// Values
// ---------------------------------------------------------------------------------------------

unsafe fn get_values<T: Copy>(
    c: fmi2Component,
    func: &str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    conv: fn(f64) -> T,
) -> fmi2Status {
    with(c, func, |comp| {
        let Some(vrs) = slice(vr, nvr) else {
            return null_arg(comp, func, "vr");
        };
        let Some(out) = slice_mut(value, nvr) else {
            return null_arg(comp, func, "value");
        };
        let mut buf = vec![0.0; nvr];
        let s = comp.inst.get(ty, vrs, &mut buf);
        if s <= Status::Warning {
            for (o, v) in out.iter_mut().zip(buf) {
                *o = conv(v);
            }
        }
        s
    })
}

unsafe fn set_values<T: Copy>(
    c: fmi2Component,
    func: &str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    conv: fn(T) -> f64,
) -> fmi2Status {
    with(c, func, |comp| {
        let Some(vrs) = slice(vr, nvr) else {
            return null_arg(comp, func, "vr");
        };
        let Some(vals) = slice(value, nvr) else {
            return null_arg(comp, func, "value");
        };
        let buf: Vec<f64> = vals.iter().map(|&v| conv(v)).collect();
        comp.inst.set(ty, vrs, &buf)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values(c, "fmi2GetReal", VarType::Real, vr, nvr, value, |v| v)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values(c, "fmi2GetInteger", VarType::Integer, vr, nvr, value, |v| {
        v as fmi2Integer
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values(c, "fmi2GetBoolean", VarType::Boolean, vr, nvr, value, |v| {
        fmi2Boolean::from(v != 0.0)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    with(c, "fmi2GetString", |comp| {
        let Some(vrs) = slice(vr, nvr) else {
            return null_arg(comp, "fmi2GetString", "vr");
        };
        if slice_mut(value, nvr).is_none() {
            return null_arg(comp, "fmi2GetString", "value");
        }
        match vrs.first() {
            None => comp.inst.check_call(Func::GetValues, "fmi2GetString"),
            Some(v) => comp.inst.report(
                Status::Error,
                format!("fmi2GetString: unknown String value reference {v} (HyperSpin has no String variables)"),
            ),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values(c, "fmi2SetReal", VarType::Real, vr, nvr, value, |v| v)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values(
        c,
        "fmi2SetInteger",
        VarType::Integer,
        vr,
        nvr,
        value,
        f64::from,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values(c, "fmi2SetBoolean", VarType::Boolean, vr, nvr, value, |v| {
        if v != 0 {
            1.0
        } else {
            0.0
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    with(c, "fmi2SetString", |comp| {
        let Some(vrs) = slice(vr, nvr) else {
            return null_arg(comp, "fmi2SetString", "vr");
        };
        if slice(value, nvr).is_none() {
            return null_arg(comp, "fmi2SetString", "value");
        }
        match vrs.first() {
            None => comp.inst.check_call(Func::SetValues, "fmi2SetString"),
            Some(v) => comp.inst.report(
                Status::Error,
                format!("fmi2SetString: unknown String value reference {v} (HyperSpin has no String variables)"),
            ),
        }
    })
}

// ---------------------------------------------------------------------------------------------
// FMU state
// ---------------------------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with(c, "fmi2GetFMUstate", |comp| {
        if FMUstate.is_null() {
            return null_arg(comp, "fmi2GetFMUstate", "FMUstate");
        }
        let snap = match comp.inst.snapshot() {
            Ok(s) => s,
            Err(status) => return status,
        };
        if (*FMUstate).is_null() {
            *FMUstate = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
        } else {
            *((*FMUstate) as *mut FmuState) = snap;
        }
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    with(c, "fmi2SetFMUstate", |comp| {
        if FMUstate.is_null() {
            return null_arg(comp, "fmi2SetFMUstate", "FMUstate");
        }
        let s = &*(FMUstate as *const FmuState);
        comp.inst.restore(s)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with(c, "fmi2FreeFMUstate", |comp| {
        if FMUstate.is_null() {
            return null_arg(comp, "fmi2FreeFMUstate", "FMUstate");
        }
        if !(*FMUstate).is_null() {
            drop(Box::from_raw((*FMUstate) as *mut FmuState));
            *FMUstate = std::ptr::null_mut();
        }
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with(c, "fmi2SerializedFMUstateSize", |comp| {
        if FMUstate.is_null() {
            return null_arg(comp, "fmi2SerializedFMUstateSize", "FMUstate");
        }
        if size.is_null() {
            return null_arg(comp, "fmi2SerializedFMUstateSize", "size");
        }
        *size = serialize_state(&*(FMUstate as *const FmuState)).len();
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with(c, "fmi2SerializeFMUstate", |comp| {
        if FMUstate.is_null() {
            return null_arg(comp, "fmi2SerializeFMUstate", "FMUstate");
        }
        let bytes = serialize_state(&*(FMUstate as *const FmuState));
        if bytes.len() > size {
            return comp.inst.report(
                Status::Error,
                format!(
                    "fmi2SerializeFMUstate: size = {size} is too small; fmi2SerializedFMUstateSize gives {}",
                    bytes.len()
                ),
            );
        }
        let Some(out) = slice_mut(serializedState as *mut u8, bytes.len()) else {
            return null_arg(comp, "fmi2SerializeFMUstate", "serializedState");
        };
        out.copy_from_slice(&bytes);
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with(c, "fmi2DeSerializeFMUstate", |comp| {
        if FMUstate.is_null() {
            return null_arg(comp, "fmi2DeSerializeFMUstate", "FMUstate");
        }
        let Some(bytes) = slice(serializedState as *const u8, size) else {
            return null_arg(comp, "fmi2DeSerializeFMUstate", "serializedState");
        };
        match deserialize_state(bytes) {
            Ok(s) => {
                if (*FMUstate).is_null() {
                    *FMUstate = Box::into_raw(Box::new(s)) as fmi2FMUstate;
                } else {
                    *((*FMUstate) as *mut FmuState) = s;
                }
                Status::Ok
            }
            Err(msg) => comp
                .inst
                .report(Status::Error, format!("fmi2DeSerializeFMUstate: {msg}")),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    with(c, "fmi2GetDirectionalDerivative", |comp| {
        comp.inst.unsupported(
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative is false",
        )
    })
}

// ---------------------------------------------------------------------------------------------
// Co-simulation
// ---------------------------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    with(c, "fmi2SetRealInputDerivatives", |comp| {
        comp.inst.unsupported(
            "fmi2SetRealInputDerivatives",
            "canInterpolateInputs is false; inputs are held constant over a step",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    with(c, "fmi2GetRealOutputDerivatives", |comp| {
        comp.inst.unsupported(
            "fmi2GetRealOutputDerivatives",
            "maxOutputDerivativeOrder is 0",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    with(c, "fmi2DoStep", |comp| {
        comp.inst
            .do_step(currentCommunicationPoint, communicationStepSize)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    with(c, "fmi2CancelStep", |comp| {
        comp.inst.unsupported(
            "fmi2CancelStep",
            "fmi2DoStep is synchronous and never returns fmi2Pending",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    with(c, "fmi2GetStatus", |comp| {
        comp.inst.unsupported(
            "fmi2GetStatus",
            "fmi2DoStepStatus is only defined after fmi2Pending, which HyperSpin never returns",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    with(c, "fmi2GetRealStatus", |comp| {
        if value.is_null() {
            return null_arg(comp, "fmi2GetRealStatus", "value");
        }
        if s != fmi2StatusKind_fmi2LastSuccessfulTime {
            return comp.inst.report(
                Status::Error,
                format!(
                    "fmi2GetRealStatus: status kind {s} not supported; only fmi2LastSuccessfulTime"
                ),
            );
        }
        match comp.inst.last_successful_time() {
            Ok(t) => {
                *value = t;
                Status::Ok
            }
            Err(st) => st,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    with(c, "fmi2GetIntegerStatus", |comp| {
        comp.inst.unsupported(
            "fmi2GetIntegerStatus",
            "FMI 2.0 defines no Integer status kind",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with(c, "fmi2GetBooleanStatus", |comp| {
        if value.is_null() {
            return null_arg(comp, "fmi2GetBooleanStatus", "value");
        }
        if s != fmi2StatusKind_fmi2Terminated {
            return comp.inst.report(
                Status::Error,
                format!("fmi2GetBooleanStatus: status kind {s} not supported; only fmi2Terminated"),
            );
        }
        match comp.inst.terminated() {
            Ok(t) => {
                *value = fmi2Boolean::from(t);
                Status::Ok
            }
            Err(st) => st,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    with(c, "fmi2GetStringStatus", |comp| {
        comp.inst.unsupported(
            "fmi2GetStringStatus",
            "fmi2PendingStatus is only defined after fmi2Pending, which HyperSpin never returns",
        )
    })
}

// Compile-time check of every exported signature against the standard's typedefs.
const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);
const _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
const _: fmi2InstantiateTYPE = Some(fmi2Instantiate);
const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
const _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
const _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
const _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
const _: fmi2TerminateTYPE = Some(fmi2Terminate);
const _: fmi2ResetTYPE = Some(fmi2Reset);
const _: fmi2GetRealTYPE = Some(fmi2GetReal);
const _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);
const _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
const _: fmi2GetStringTYPE = Some(fmi2GetString);
const _: fmi2SetRealTYPE = Some(fmi2SetReal);
const _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);
const _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
const _: fmi2SetStringTYPE = Some(fmi2SetString);
const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
const _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
const _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
const _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
const _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
const _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
const _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
const _: fmi2DoStepTYPE = Some(fmi2DoStep);
const _: fmi2CancelStepTYPE = Some(fmi2CancelStep);
const _: fmi2GetStatusTYPE = Some(fmi2GetStatus);
const _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
const _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
const _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);

#[allow(dead_code)]
fn _assert_void_ptr_types(_: *mut c_void) {}
