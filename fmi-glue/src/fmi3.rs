//! The FMI 3.0 Co-Simulation C ABI, on the same version-neutral instance core as FMI 2.0
//! ([`crate::core`]). With [`crate::fmi2`] the only module with `unsafe` code; it shares that
//! module's boundary helpers (the panic hook, the pointer checks, the FMU-state handles).
//!
//! The generic functions here are the bodies of the exported `fmi3*` functions; a model crate
//! exports all of them for its model type with [`export_fmi3!`](crate::export_fmi3), which also
//! checks every signature at compile time against the `fmi3…TYPE` typedefs of `fmi-sys`. The
//! Model Exchange, Scheduled Execution, event-mode, clock, configuration-mode and derivative
//! functions are exported too and return fmi3Error with a logged reason (the instantiation
//! functions of the other interfaces return NULL after logging), as FMI 3.0 requires of a
//! function an FMU does not support.
//!
//! How FMI 3.0 maps onto the core:
//! * `fmi3InstantiateCoSimulation` checks the instantiation token against the interface GUID;
//!   `eventModeUsed` must be false (`hasEventMode` is false) and no intermediate variables may be
//!   required (none is declared `intermediateUpdate`). The native `resourcePath` is handed to
//!   the core as a `file:` URI.
//! * `fmi3EnterInitializationMode` is the core's setup of the experiment followed by its entry
//!   into initialization mode.
//! * Float64, Int32, Boolean and String variables are read and written with their functions;
//!   Enumerations with `fmi3Get/SetInt64` (FMI 3.0 §2.4.7.5). The model's array outputs
//!   ([`crate::ArrayVariable`], `Float64` with a `<Dimension>`) are read with `fmi3GetFloat64`,
//!   one value per element, and stand for their scalar elements; every other variable is a
//!   scalar, so `nValues` must equal the number of values the value references hold. The other
//!   types have no variables here.
//! * `fmi3DoStep` returns `terminateSimulation` and `lastSuccessfulTime` from the core. A step
//!   that reaches the model's end (ground impact) returns early with fmi3OK, `earlyReturn` and
//!   the impact time when the importer allowed early return (`mightReturnEarlyFromDoStep` is
//!   declared), otherwise fmi3Discard with the same outputs.
//! * The core's messages name the FMI 2.0 functions; [`fmi3_wording`] renames them to their FMI
//!   3.0 counterparts before they reach the logger. FMI 3.0's logger takes the message itself
//!   (no format string), and every message carries a declared category.
#![allow(unsafe_code)]
#![allow(non_snake_case)]

use std::ffi::{CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub use fmi_sys::fmi3 as sys;
use sys::*;

use crate::core::{
    deserialize_state, serialize_state, Category, Func, Instance, LogRecord, Status, StringArgError,
};
use crate::description::{BaseType, Kind};
use crate::fmi2::{
    new_state, panic_text, read_string, slice, slice_mut, state_ref, to_cstring, InCall, StateBox,
};
use crate::model::Model;

const MAGIC: u64 = 0x464d_4947_4c55_4533; // "FMIGLUE3"

/// Renames the FMI 2.0 function, argument, type and state names of the core's messages to FMI
/// 3.0 ones (`fmi2SetupExperiment` → `fmi3EnterInitializationMode`, `fmi2GetFMUstate` →
/// `fmi3GetFMUState`, `fmi2Terminated` → `terminateSimulation`, state `StepComplete` →
/// `StepMode`, …; any other `fmi2` prefix becomes `fmi3`). `func` is the FMI 3.0 function
/// being called: the core's generic `fmi2Get` and `fmi2Set` become its name.
pub fn fmi3_wording(func: &str, text: &str) -> String {
    const RENAMES: &[(&str, &str)] = &[
        ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
        ("fmi2Instantiate", "fmi3InstantiateCoSimulation"),
        ("fmuGUID", "instantiationToken"),
        ("fmi2GetFMUstate", "fmi3GetFMUState"),
        ("fmi2SetFMUstate", "fmi3SetFMUState"),
        ("fmi2FreeFMUstate", "fmi3FreeFMUState"),
        ("fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize"),
        ("fmi2SerializeFMUstate", "fmi3SerializeFMUState"),
        ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
        ("FMUstate", "FMUState"),
        ("fmi2Terminated", "terminateSimulation"),
        ("fmi2LastSuccessfulTime", "lastSuccessfulTime"),
        ("fmi2GetReal", "fmi3GetFloat64"),
        ("fmi2SetReal", "fmi3SetFloat64"),
        ("fmi2GetInteger", "fmi3GetInt32"),
        ("fmi2SetInteger", "fmi3SetInt32"),
        ("fmi2Real", "fmi3Float64"),
        ("fmi2Integer", "fmi3Int32"),
        ("Real value reference", "Float64 value reference"),
        ("Integer value reference", "Int32 value reference"),
        // The core's state names (FMI 2.0's) as FMI 3.0 names them (§4.3.3).
        ("in state StepComplete", "in state StepMode"),
        (
            "in state StepFailed",
            "in state StepMode (after a discarded step)",
        ),
    ];
    let mut s = text.to_string();
    for (old, new) in RENAMES {
        if s.contains(old) {
            s = s.replace(old, new);
        }
    }
    for generic in ["fmi2Get:", "fmi2Set:"] {
        if s.contains(generic) {
            s = s.replace(generic, &format!("{func}:"));
        }
    }
    s.replace("fmi2", "fmi3")
}

/// What an `fmi3Instance` points to.
struct Component<M: Model> {
    magic: u64,
    inst: Instance<M>,
    logger: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    /// `earlyReturnAllowed` of fmi3InstantiateCoSimulation.
    early_return_allowed: bool,
    /// Messages taken from the core and adjusted by the glue, delivered before the core's.
    pending: Vec<LogRecord>,
    /// The values of the last successful fmi3GetString (valid until the next fmi3GetString or
    /// fmi3FreeInstance).
    strings: Vec<CString>,
}

fn status_code(s: Status) -> fmi3Status {
    match s {
        Status::Ok => fmi3Status_fmi3OK,
        Status::Warning => fmi3Status_fmi3Warning,
        Status::Discard => fmi3Status_fmi3Discard,
        Status::Error => fmi3Status_fmi3Error,
        Status::Fatal => fmi3Status_fmi3Fatal,
    }
}

/// Call the importer's logger (FMI 3.0: the message itself, no format string).
unsafe fn emit(
    logger: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    status: Status,
    category: Category,
    message: &str,
) {
    if let Some(log) = logger {
        let cat = to_cstring(category.name());
        let msg = to_cstring(message);
        log(env, status_code(status), cat.as_ptr(), msg.as_ptr());
    }
}

impl<M: Model> Component<M> {
    unsafe fn flush(&mut self, func: &str) {
        let mut records = std::mem::take(&mut self.pending);
        records.extend(self.inst.take_log());
        for rec in records {
            emit(
                self.logger,
                self.env,
                rec.status,
                rec.category,
                &fmi3_wording(func, &rec.message),
            );
        }
    }
}

/// Resolve the instance pointer, run `body` under `catch_unwind`, flush the log.
unsafe fn with<M: Model, F>(c: fmi3Instance, func: &str, body: F) -> fmi3Status
where
    F: FnOnce(&mut Component<M>) -> Status,
{
    if c.is_null() {
        return fmi3Status_fmi3Error;
    }
    let comp = &mut *(c as *mut Component<M>);
    if comp.magic != MAGIC {
        return fmi3Status_fmi3Error;
    }
    let _in_call = InCall::enter();
    let status = match catch_unwind(AssertUnwindSafe(|| body(&mut *comp))) {
        Ok(s) => s,
        Err(payload) => comp.inst.fatal(format!(
            "{func}: internal error (panic caught at the FMI boundary): {}",
            panic_text(payload.as_ref())
        )),
    };
    let _ = catch_unwind(AssertUnwindSafe(|| comp.flush(func)));
    status_code(status)
}

fn null_arg<M: Model>(comp: &mut Component<M>, func: &str, arg: &str) -> Status {
    comp.inst
        .report(Status::Error, format!("{func}: argument {arg} is NULL"))
}

fn not_a_state<M: Model>(comp: &mut Component<M>, func: &str) -> Status {
    comp.inst.report(
        Status::Error,
        format!(
            "{func}: FMUState is not a live FMU state of {} (freed, or from another model)",
            M::info().model_name
        ),
    )
}

/// One value per value reference: every variable of these types is a scalar.
fn check_n_values<M: Model>(comp: &mut Component<M>, func: &str, nvr: usize, nv: usize) -> bool {
    if nvr == nv {
        return true;
    }
    comp.inst.report(
        Status::Error,
        format!(
            "{func}: nValues = {nv} but nValueReferences = {nvr}; every variable of this type in {} is a scalar",
            M::info().model_name
        ),
    );
    false
}

/// The scalar value references behind `vrs` of a Float64 get (an array output stands for its
/// elements, in order; [`ModelInfo::with_arrays`]), checked against `nValues`; None (with an
/// error logged) when the counts disagree.
fn expand_arrays<'a, M: Model>(
    comp: &mut Component<M>,
    func: &str,
    vrs: &'a [u32],
    nv: usize,
) -> Option<std::borrow::Cow<'a, [u32]>> {
    let info = M::info();
    if info.arrays.is_empty() || !vrs.iter().any(|&vr| info.array(vr).is_some()) {
        return check_n_values(comp, func, vrs.len(), nv)
            .then_some(std::borrow::Cow::Borrowed(vrs));
    }
    let mut out = Vec::with_capacity(nv);
    for &vr in vrs {
        match info.array(vr) {
            Some((_, elements)) => out.extend_from_slice(elements),
            None => out.push(vr),
        }
    }
    if out.len() == nv {
        return Some(std::borrow::Cow::Owned(out));
    }
    let arrays: Vec<String> = vrs
        .iter()
        .filter_map(|&vr| info.array(vr))
        .map(|(a, e)| format!("{} has {}", a.name, e.len()))
        .collect();
    comp.inst.report(
        Status::Error,
        format!(
            "{func}: nValues = {nv} but the {} value references hold {} values ({}; every other variable is a scalar)",
            vrs.len(),
            out.len(),
            arrays.join(", ")
        ),
    );
    None
}

/// `fmi3GetVersion`.
pub fn get_version() -> *const std::ffi::c_char {
    c"3.0".as_ptr()
}

/// The `file:` URI the core reads (FMI 2.0's resource location) of FMI 3.0's native
/// `resourcePath`: '%' escaped, so that the core's percent-decoding gives the path back; on
/// Windows (`windows`) the separators `\` become `/` (`C:\fmu\resources\` gives
/// `file:///C:/fmu/resources/`, which the core turns back into `C:/fmu/resources/`).
fn resource_uri(native_path: &str, windows: bool) -> String {
    let escaped = native_path.replace('%', "%25");
    let path = if windows {
        escaped.replace('\\', "/")
    } else {
        escaped
    };
    format!("file:///{}", path.trim_start_matches('/'))
}

/// `fmi3InstantiateCoSimulation`.
///
/// # Safety
/// The string arguments are NULL or NUL-terminated; `required_intermediate_variables` holds
/// `n_required_intermediate_variables` elements when non-NULL.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
    n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    const FUNC: &str = "fmi3InstantiateCoSimulation";
    let _in_call = InCall::enter();
    let r = catch_unwind(AssertUnwindSafe(|| {
        let fail = |msg: &str| {
            emit(
                log_message,
                instance_environment,
                Status::Error,
                Category::StatusError,
                &fmi3_wording(FUNC, msg),
            );
            std::ptr::null_mut()
        };
        let text = |p: fmi3String| -> Result<Option<&str>, ()> {
            if p.is_null() {
                Ok(None)
            } else {
                CStr::from_ptr(p).to_str().map(Some).map_err(|_| ())
            }
        };
        let name = match text(instance_name) {
            Ok(Some(n)) => n,
            Ok(None) => return fail("fmi3InstantiateCoSimulation: instanceName is NULL"),
            Err(()) => return fail("fmi3InstantiateCoSimulation: instanceName is not valid UTF-8"),
        };
        let token = match text(instantiation_token) {
            Ok(Some(g)) => g,
            Ok(None) => return fail("fmi3InstantiateCoSimulation: instantiationToken is NULL"),
            Err(()) => {
                return fail("fmi3InstantiateCoSimulation: instantiationToken is not valid UTF-8")
            }
        };
        if event_mode_used {
            return fail(&format!(
                "fmi3InstantiateCoSimulation: eventModeUsed = true, but {} has no event mode (hasEventMode is false)",
                M::info().model_name
            ));
        }
        if n_required_intermediate_variables != 0 {
            return fail(&format!(
                "fmi3InstantiateCoSimulation: nRequiredIntermediateVariables = {n_required_intermediate_variables}, but no variable of {} is declared intermediateUpdate",
                M::info().model_name
            ));
        }
        let resources = text(resource_path)
            .ok()
            .flatten()
            .map(|p| resource_uri(p, cfg!(windows)));
        match Instance::<M>::instantiate(name, true, token, resources.as_deref(), logging_on) {
            Ok(inst) => {
                let mut comp = Box::new(Component {
                    magic: MAGIC,
                    inst,
                    logger: log_message,
                    env: instance_environment,
                    early_return_allowed,
                    pending: Vec::new(),
                    strings: Vec::new(),
                });
                comp.flush(FUNC);
                crate::fmi2::keep_loaded::<M>();
                Box::into_raw(comp) as fmi3Instance
            }
            Err(msg) => fail(&msg),
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// `fmi3InstantiateModelExchange` and `fmi3InstantiateScheduledExecution`: not provided; the
/// reason goes to the logger and the result is NULL.
///
/// # Safety
/// `log_message` is NULL or a valid logger for `instance_environment`.
pub unsafe fn instantiate_unsupported<M: Model>(
    func: &str,
    interface: &str,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _in_call = InCall::enter();
    let _ = catch_unwind(AssertUnwindSafe(|| {
        emit(
            log_message,
            instance_environment,
            Status::Error,
            Category::StatusError,
            &format!(
                "{func}: {} provides no {interface} interface (Co-Simulation only)",
                M::info().model_name
            ),
        )
    }));
    std::ptr::null_mut()
}

/// `fmi3FreeInstance`.
///
/// # Safety
/// `c` is NULL or an instance returned by [`instantiate_co_simulation`] for the same `M`, not
/// yet freed.
pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    if c.is_null() {
        return;
    }
    let _in_call = InCall::enter();
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let comp = c as *mut Component<M>;
        if (*comp).magic != MAGIC {
            return;
        }
        (*comp).magic = 0;
        drop(Box::from_raw(comp));
    }));
}

/// `fmi3SetDebugLogging`.
///
/// # Safety
/// As every function taking an instance: `c` is NULL or a live instance of `M`; array
/// arguments hold at least the given number of elements when non-NULL.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    const FUNC: &str = "fmi3SetDebugLogging";
    with::<M, _>(c, FUNC, |comp| {
        let Some(cats) = slice(categories, n_categories) else {
            return null_arg(comp, FUNC, "categories");
        };
        let mut names = Vec::with_capacity(cats.len());
        for &p in cats {
            if p.is_null() {
                return null_arg(comp, FUNC, "categories[i]");
            }
            match CStr::from_ptr(p).to_str() {
                Ok(s) => names.push(s.to_string()),
                Err(_) => {
                    return comp.inst.report(
                        Status::Error,
                        format!("{FUNC}: a category name is not valid UTF-8"),
                    )
                }
            }
        }
        comp.inst.set_debug_logging(logging_on, &names)
    })
}

/// `fmi3EnterInitializationMode`: the experiment (tolerance, start and stop time) and the
/// entry into initialization mode.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    with::<M, _>(c, "fmi3EnterInitializationMode", |comp| {
        let s = comp.inst.setup_experiment(
            tolerance_defined.then_some(tolerance),
            start_time,
            stop_time_defined.then_some(stop_time),
        );
        if s >= Status::Discard {
            return s;
        }
        s.max(comp.inst.enter_initialization_mode())
    })
}

/// `fmi3ExitInitializationMode`.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    with::<M, _>(c, "fmi3ExitInitializationMode", |comp| {
        comp.inst.exit_initialization_mode()
    })
}

/// `fmi3Terminate`.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    with::<M, _>(c, "fmi3Terminate", |comp| comp.inst.terminate())
}

/// `fmi3Reset`.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    with::<M, _>(c, "fmi3Reset", |comp| comp.inst.reset())
}

/// Which integer variables an integer function reaches: FMI 3.0 reads Enumerations with
/// fmi3Get/SetInt64 and Integer variables (declared Int32) with fmi3Get/SetInt32.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum IntWidth {
    /// Not an integer function.
    None,
    Int32,
    /// Enumerations.
    Int64,
}

/// Refuse an Integer value reference through the Int64 functions and an Enumeration one
/// through the Int32 functions, naming the function to use.
fn check_int_width<M: Model>(
    comp: &mut Component<M>,
    func: &str,
    width: IntWidth,
    vrs: &[u32],
) -> bool {
    if width == IntWidth::None {
        return true;
    }
    let info = M::info();
    for &vr in vrs {
        let Some(i) = info.index_of(vr) else {
            if width == IntWidth::Int64 {
                comp.inst.report(
                    Status::Error,
                    format!("{func}: unknown Int64 (Enumeration) value reference {vr}"),
                );
                return false;
            }
            continue;
        };
        let v = &info.variables[i];
        let is_enum = matches!(v.kind, Kind::Enumeration { .. });
        let msg = match (width, &v.kind) {
            (IntWidth::Int32, _) if is_enum => format!(
                "{func}: {} (value reference {vr}) is an Enumeration: read and write it with fmi3GetInt64/fmi3SetInt64",
                v.name
            ),
            (IntWidth::Int64, Kind::Integer { .. }) => format!(
                "{func}: {} (value reference {vr}) is an Int32: read and write it with fmi3GetInt32/fmi3SetInt32",
                v.name
            ),
            (IntWidth::Int64, _) if !is_enum => {
                format!("{func}: unknown Int64 (Enumeration) value reference {vr}")
            }
            _ => continue,
        };
        comp.inst.report(Status::Error, msg);
        return false;
    }
    true
}

/// Get values of one base type, converting from the core's `f64`.
///
/// # Safety
/// See [`set_debug_logging`].
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_values<M: Model, T: crate::core::ValueOut>(
    c: fmi3Instance,
    func: &str,
    base: BaseType,
    width: IntWidth,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut T,
    nvalues: usize,
    conv: fn(f64) -> T,
) -> fmi3Status {
    with::<M, _>(c, func, |comp| {
        let Some(vrs) = slice(vr, nvr) else {
            return null_arg(comp, func, "valueReferences");
        };
        let Some(out) = slice_mut(value, nvalues) else {
            return null_arg(comp, func, "values");
        };
        let vrs = if base == BaseType::Real {
            match expand_arrays(comp, func, vrs, nvalues) {
                Some(v) => v,
                None => return Status::Error,
            }
        } else if check_n_values(comp, func, nvr, nvalues) {
            std::borrow::Cow::Borrowed(vrs)
        } else {
            return Status::Error;
        };
        if !check_int_width(comp, func, width, &vrs) {
            return Status::Error;
        }
        comp.inst.get_as(base, &vrs, out, conv)
    })
}

/// Set values of one base type, converting to the core's `f64`.
///
/// # Safety
/// See [`set_debug_logging`].
#[allow(clippy::too_many_arguments)]
pub unsafe fn set_values<M: Model, T: Copy>(
    c: fmi3Instance,
    func: &str,
    base: BaseType,
    width: IntWidth,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const T,
    nvalues: usize,
    conv: fn(T) -> f64,
) -> fmi3Status {
    with::<M, _>(c, func, |comp| {
        let Some(vrs) = slice(vr, nvr) else {
            return null_arg(comp, func, "valueReferences");
        };
        let Some(vals) = slice(value, nvalues) else {
            return null_arg(comp, func, "values");
        };
        if base == BaseType::Real {
            if let Some((a, _)) = vrs.iter().find_map(|&vr| M::info().array(vr)) {
                return comp.inst.report(
                    Status::Error,
                    format!(
                        "{func}: {} (value reference {}) is an output array and cannot be set",
                        a.name, a.value_reference
                    ),
                );
            }
        }
        if !check_n_values(comp, func, nvr, nvalues) || !check_int_width(comp, func, width, vrs) {
            return Status::Error;
        }
        let buf: Vec<f64> = vals.iter().map(|&v| conv(v)).collect();
        comp.inst.set(base, vrs, &buf)
    })
}

/// Float64 from the core.
pub fn float64_out(v: f64) -> fmi3Float64 {
    v
}
/// Int32 from the core (values are exact integers in range).
pub fn int32_out(v: f64) -> fmi3Int32 {
    v as fmi3Int32
}
/// Int64 (Enumeration) from the core.
pub fn int64_out(v: f64) -> fmi3Int64 {
    v as fmi3Int64
}
/// Boolean from the core (0 or 1).
pub fn boolean_out(v: f64) -> fmi3Boolean {
    v != 0.0
}
/// Float64 to the core.
pub fn float64_in(v: fmi3Float64) -> f64 {
    v
}
/// Int32 to the core.
pub fn int32_in(v: fmi3Int32) -> f64 {
    f64::from(v)
}
/// Int64 to the core: exact for every item value; values beyond 2^53 are out of every
/// declared range and refused by the core's check anyway.
pub fn int64_in(v: fmi3Int64) -> f64 {
    v as f64
}
/// Boolean to the core.
pub fn boolean_in(v: fmi3Boolean) -> f64 {
    if v {
        1.0
    } else {
        0.0
    }
}

/// The get and set functions of a type without variables (Float32, Int8, …, Binary, Clock):
/// fmi3OK for an empty list in a state where the getters (`set = false`) or setters
/// (`set = true`) are allowed, otherwise fmi3Error: a value reference (naming the first), or
/// `nValues` (`n_values`, absent for the Clock functions) other than 0 for an empty list.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn no_variables_of_type<M: Model>(
    c: fmi3Instance,
    func: &str,
    type_name: &str,
    set: bool,
    vr: *const fmi3ValueReference,
    nvr: usize,
    n_values: Option<usize>,
) -> fmi3Status {
    with::<M, _>(c, func, |comp| {
        let Some(vrs) = slice(vr, nvr) else {
            return null_arg(comp, func, "valueReferences");
        };
        match vrs.first() {
            None => match n_values {
                Some(nv) if nv != 0 => comp.inst.report(
                    Status::Error,
                    format!(
                        "{func}: nValues = {nv} but nValueReferences = 0; {} has no {type_name} variables",
                        M::info().model_name
                    ),
                ),
                _ => comp.inst.check_call(
                    if set {
                        Func::SetValues
                    } else {
                        Func::GetValues
                    },
                    func,
                ),
            },
            Some(vr) => comp.inst.report(
                Status::Error,
                format!(
                    "{func}: unknown {type_name} value reference {vr}: {} has no {type_name} variables",
                    M::info().model_name
                ),
            ),
        }
    })
}

/// `fmi3GetString`: the values are copied into the instance (kept until its next fmi3GetString
/// or fmi3FreeInstance) and `values[k]` points into that copy.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn get_strings<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3String,
    nvalues: usize,
) -> fmi3Status {
    const FUNC: &str = "fmi3GetString";
    with::<M, _>(c, FUNC, |comp| {
        let Some(vrs) = slice(vr, nvr) else {
            return null_arg(comp, FUNC, "valueReferences");
        };
        let Some(out) = slice_mut(value, nvalues) else {
            return null_arg(comp, FUNC, "values");
        };
        if !check_n_values(comp, FUNC, nvr, nvalues) {
            return Status::Error;
        }
        let mut texts = Vec::new();
        let s = comp.inst.get_strings(vrs, &mut texts);
        if s <= Status::Warning {
            comp.strings = texts.iter().map(|t| to_cstring(t)).collect();
            for (o, t) in out.iter_mut().zip(&comp.strings) {
                *o = t.as_ptr();
            }
        }
        s
    })
}

/// `fmi3SetString`: every element is read (NUL-terminated UTF-8, bounded) and handed to the
/// core, which reports an unreadable one with the variable's name.
///
/// # Safety
/// See [`set_debug_logging`]; every non-NULL element is readable up to its NUL terminator or
/// for `MAX_STRING_BYTES + 1` bytes, whichever comes first.
pub unsafe fn set_strings<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3String,
    nvalues: usize,
) -> fmi3Status {
    const FUNC: &str = "fmi3SetString";
    with::<M, _>(c, FUNC, |comp| {
        let Some(vrs) = slice(vr, nvr) else {
            return null_arg(comp, FUNC, "valueReferences");
        };
        let Some(ptrs) = slice(value, nvalues) else {
            return null_arg(comp, FUNC, "values");
        };
        if !check_n_values(comp, FUNC, nvr, nvalues) {
            return Status::Error;
        }
        let texts: Vec<Result<&str, StringArgError>> =
            ptrs.iter().map(|&p| read_string(p)).collect();
        comp.inst.set_strings(vrs, &texts)
    })
}

/// `fmi3GetFMUState`.
///
/// # Safety
/// See [`set_debug_logging`]; `*fmu_state` is NULL or a state of this model.
pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, fmu_state: *mut fmi3FMUState) -> fmi3Status {
    const FUNC: &str = "fmi3GetFMUState";
    with::<M, _>(c, FUNC, |comp| {
        if fmu_state.is_null() {
            return null_arg(comp, FUNC, "FMUState");
        }
        let snap = match comp.inst.snapshot() {
            Ok(s) => s,
            Err(status) => return status,
        };
        if (*fmu_state).is_null() {
            *fmu_state = new_state::<M>(snap);
        } else if let Some(b) = state_ref::<M>(*fmu_state) {
            b.state = snap;
        } else {
            return not_a_state(comp, FUNC);
        }
        Status::Ok
    })
}

/// `fmi3SetFMUState`.
///
/// # Safety
/// See [`get_fmu_state`].
pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, fmu_state: fmi3FMUState) -> fmi3Status {
    const FUNC: &str = "fmi3SetFMUState";
    with::<M, _>(c, FUNC, |comp| {
        if fmu_state.is_null() {
            return null_arg(comp, FUNC, "FMUState");
        }
        match state_ref::<M>(fmu_state) {
            Some(b) => comp.inst.restore(&b.state),
            None => not_a_state(comp, FUNC),
        }
    })
}

/// `fmi3FreeFMUState`.
///
/// # Safety
/// See [`get_fmu_state`].
pub unsafe fn free_fmu_state<M: Model>(
    c: fmi3Instance,
    fmu_state: *mut fmi3FMUState,
) -> fmi3Status {
    const FUNC: &str = "fmi3FreeFMUState";
    with::<M, _>(c, FUNC, |comp| {
        let st = comp.inst.check_call(Func::FreeFmuState, FUNC);
        if st != Status::Ok {
            return st;
        }
        if fmu_state.is_null() {
            return null_arg(comp, FUNC, "FMUState");
        }
        if !(*fmu_state).is_null() {
            let Some(b) = state_ref::<M>(*fmu_state) else {
                return not_a_state(comp, FUNC);
            };
            b.magic = 0;
            drop(Box::from_raw(b as *mut StateBox<M::State>));
            *fmu_state = std::ptr::null_mut();
        }
        Status::Ok
    })
}

/// `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// See [`get_fmu_state`].
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    fmu_state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const FUNC: &str = "fmi3SerializedFMUStateSize";
    with::<M, _>(c, FUNC, |comp| {
        let st = comp.inst.check_call(Func::SerializeFmuState, FUNC);
        if st != Status::Ok {
            return st;
        }
        if fmu_state.is_null() {
            return null_arg(comp, FUNC, "FMUState");
        }
        if size.is_null() {
            return null_arg(comp, FUNC, "size");
        }
        let Some(b) = state_ref::<M>(fmu_state) else {
            return not_a_state(comp, FUNC);
        };
        *size = serialize_state::<M>(&b.state).len();
        Status::Ok
    })
}

/// `fmi3SerializeFMUState`.
///
/// # Safety
/// See [`get_fmu_state`]; `serialized_state` holds at least `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    fmu_state: fmi3FMUState,
    serialized_state: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    const FUNC: &str = "fmi3SerializeFMUState";
    with::<M, _>(c, FUNC, |comp| {
        let st = comp.inst.check_call(Func::SerializeFmuState, FUNC);
        if st != Status::Ok {
            return st;
        }
        if fmu_state.is_null() {
            return null_arg(comp, FUNC, "FMUState");
        }
        let Some(b) = state_ref::<M>(fmu_state) else {
            return not_a_state(comp, FUNC);
        };
        let bytes = serialize_state::<M>(&b.state);
        if bytes.len() > size {
            return comp.inst.report(
                Status::Error,
                format!(
                    "{FUNC}: size = {size} is too small; fmi3SerializedFMUStateSize gives {}",
                    bytes.len()
                ),
            );
        }
        let Some(out) = slice_mut(serialized_state, bytes.len()) else {
            return null_arg(comp, FUNC, "serializedState");
        };
        out.copy_from_slice(&bytes);
        Status::Ok
    })
}

/// `fmi3DeserializeFMUState`.
///
/// # Safety
/// See [`get_fmu_state`]; `serialized_state` holds at least `size` bytes.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    serialized_state: *const fmi3Byte,
    size: usize,
    fmu_state: *mut fmi3FMUState,
) -> fmi3Status {
    const FUNC: &str = "fmi3DeserializeFMUState";
    with::<M, _>(c, FUNC, |comp| {
        let st = comp.inst.check_call(Func::DeserializeFmuState, FUNC);
        if st != Status::Ok {
            return st;
        }
        if fmu_state.is_null() {
            return null_arg(comp, FUNC, "FMUState");
        }
        let Some(bytes) = slice(serialized_state, size) else {
            return null_arg(comp, FUNC, "serializedState");
        };
        match deserialize_state::<M>(bytes) {
            Ok(s) => {
                if (*fmu_state).is_null() {
                    *fmu_state = new_state::<M>(s);
                } else if let Some(b) = state_ref::<M>(*fmu_state) {
                    b.state = s;
                } else {
                    return not_a_state(comp, FUNC);
                }
                Status::Ok
            }
            Err(msg) => comp.inst.report(Status::Error, format!("{FUNC}: {msg}")),
        }
    })
}

/// A function the models do not support: fmi3Error with the reason.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn unsupported<M: Model>(c: fmi3Instance, func: &str, why: &str) -> fmi3Status {
    with::<M, _>(c, func, |comp| comp.inst.unsupported(func, why))
}

/// `fmi3DoStep`.
///
/// # Safety
/// See [`set_debug_logging`]; the four output pointers are writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    const FUNC: &str = "fmi3DoStep";
    with::<M, _>(c, FUNC, |comp| {
        for (p, name) in [
            (event_handling_needed.is_null(), "eventHandlingNeeded"),
            (terminate_simulation.is_null(), "terminateSimulation"),
            (early_return.is_null(), "earlyReturn"),
            (last_successful_time.is_null(), "lastSuccessfulTime"),
        ] {
            if p {
                return null_arg(comp, FUNC, name);
            }
        }
        let s = comp
            .inst
            .do_step(current_communication_point, communication_step_size);
        let (t_last, terminated) = comp.inst.step_result();
        *event_handling_needed = false;
        *terminate_simulation = terminated;
        *last_successful_time = t_last;
        *early_return = false;
        if s == Status::Discard && terminated && comp.early_return_allowed {
            // The step ended early at the model's end: an early return, not a discard.
            *early_return = true;
            comp.pending = comp
                .inst
                .take_log()
                .into_iter()
                .map(|mut r| {
                    if r.status == Status::Discard {
                        r.status = Status::Ok;
                        r.category = Category::Events;
                        r.message = r.message.replace(
                            "the simulation has terminated",
                            "early return; the simulation has terminated",
                        );
                    }
                    r
                })
                .collect();
            return Status::Ok;
        }
        s
    })
}

/// Export every FMI 3.0 function for a model type (Co-Simulation; the others return fmi3Error
/// or NULL with a logged reason), with a compile-time check of every signature against the
/// `fmi-sys` typedefs. Invoke once, in the cdylib crate of the model, in a module that allows
/// `unsafe_code`.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        type Fmi3ExportedModel = $model;

        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        mod fmi3_exports {
            use super::Fmi3ExportedModel as M;
            use $crate::description::BaseType;
            use $crate::fmi3 as g;
            use $crate::fmi3::sys::*;
            use $crate::fmi3::IntWidth;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
                g::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: fmi3Instance,
                logging_on: fmi3Boolean,
                n_categories: usize,
                categories: *const fmi3String,
            ) -> fmi3Status {
                g::set_debug_logging::<M>(instance, logging_on, n_categories, categories)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                _instance_name: fmi3String,
                _instantiation_token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                instance_environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                g::instantiate_unsupported::<M>(
                    "fmi3InstantiateModelExchange",
                    "Model Exchange",
                    instance_environment,
                    log_message,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instance_name: fmi3String,
                instantiation_token: fmi3String,
                resource_path: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                early_return_allowed: fmi3Boolean,
                _required_intermediate_variables: *const fmi3ValueReference,
                n_required_intermediate_variables: usize,
                instance_environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _intermediate_update: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                g::instantiate_co_simulation::<M>(
                    instance_name,
                    instantiation_token,
                    resource_path,
                    logging_on,
                    event_mode_used,
                    early_return_allowed,
                    n_required_intermediate_variables,
                    instance_environment,
                    log_message,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                _instance_name: fmi3String,
                _instantiation_token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                instance_environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock_preemption: fmi3LockPreemptionCallback,
                _unlock_preemption: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                g::instantiate_unsupported::<M>(
                    "fmi3InstantiateScheduledExecution",
                    "Scheduled Execution",
                    instance_environment,
                    log_message,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
                g::free_instance::<M>(instance)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: fmi3Instance,
                tolerance_defined: fmi3Boolean,
                tolerance: fmi3Float64,
                start_time: fmi3Float64,
                stop_time_defined: fmi3Boolean,
                stop_time: fmi3Float64,
            ) -> fmi3Status {
                g::enter_initialization_mode::<M>(
                    instance,
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                g::exit_initialization_mode::<M>(instance)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
                g::terminate::<M>(instance)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
                g::reset::<M>(instance)
            }

            $crate::__fmi3_values!(
                fmi3GetFloat64: fmi3GetFloat64TYPE, get, fmi3Float64, Real, None, float64_out;
                fmi3GetInt32: fmi3GetInt32TYPE, get, fmi3Int32, Integer, Int32, int32_out;
                fmi3GetInt64: fmi3GetInt64TYPE, get, fmi3Int64, Integer, Int64, int64_out;
                fmi3GetBoolean: fmi3GetBooleanTYPE, get, fmi3Boolean, Boolean, None, boolean_out;
                fmi3SetFloat64: fmi3SetFloat64TYPE, set, fmi3Float64, Real, None, float64_in;
                fmi3SetInt32: fmi3SetInt32TYPE, set, fmi3Int32, Integer, Int32, int32_in;
                fmi3SetInt64: fmi3SetInt64TYPE, set, fmi3Int64, Integer, Int64, int64_in;
                fmi3SetBoolean: fmi3SetBooleanTYPE, set, fmi3Boolean, Boolean, None, boolean_in;
            );
            $crate::__fmi3_no_type!(
                fmi3GetFloat32: fmi3GetFloat32TYPE, get, fmi3Float32, "Float32";
                fmi3GetInt8: fmi3GetInt8TYPE, get, fmi3Int8, "Int8";
                fmi3GetUInt8: fmi3GetUInt8TYPE, get, fmi3UInt8, "UInt8";
                fmi3GetInt16: fmi3GetInt16TYPE, get, fmi3Int16, "Int16";
                fmi3GetUInt16: fmi3GetUInt16TYPE, get, fmi3UInt16, "UInt16";
                fmi3GetUInt32: fmi3GetUInt32TYPE, get, fmi3UInt32, "UInt32";
                fmi3GetUInt64: fmi3GetUInt64TYPE, get, fmi3UInt64, "UInt64";
                fmi3SetFloat32: fmi3SetFloat32TYPE, set, fmi3Float32, "Float32";
                fmi3SetInt8: fmi3SetInt8TYPE, set, fmi3Int8, "Int8";
                fmi3SetUInt8: fmi3SetUInt8TYPE, set, fmi3UInt8, "UInt8";
                fmi3SetInt16: fmi3SetInt16TYPE, set, fmi3Int16, "Int16";
                fmi3SetUInt16: fmi3SetUInt16TYPE, set, fmi3UInt16, "UInt16";
                fmi3SetUInt32: fmi3SetUInt32TYPE, set, fmi3UInt32, "UInt32";
                fmi3SetUInt64: fmi3SetUInt64TYPE, set, fmi3UInt64, "UInt64";
            );
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                g::get_strings::<M>(instance, vr, nvr, values, n_values)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                g::set_strings::<M>(instance, vr, nvr, values, n_values)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _value_sizes: *mut usize,
                _values: *mut fmi3Binary,
                n_values: usize,
            ) -> fmi3Status {
                g::no_variables_of_type::<M>(
                    instance,
                    "fmi3GetBinary",
                    "Binary",
                    false,
                    vr,
                    nvr,
                    Some(n_values),
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _value_sizes: *const usize,
                _values: *const fmi3Binary,
                n_values: usize,
            ) -> fmi3Status {
                g::no_variables_of_type::<M>(
                    instance,
                    "fmi3SetBinary",
                    "Binary",
                    true,
                    vr,
                    nvr,
                    Some(n_values),
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut fmi3Clock,
            ) -> fmi3Status {
                g::no_variables_of_type::<M>(
                    instance, "fmi3GetClock", "Clock", false, vr, nvr, None,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const fmi3Clock,
            ) -> fmi3Status {
                g::no_variables_of_type::<M>(
                    instance, "fmi3SetClock", "Clock", true, vr, nvr, None,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                instance: fmi3Instance,
                fmu_state: *mut fmi3FMUState,
            ) -> fmi3Status {
                g::get_fmu_state::<M>(instance, fmu_state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(
                instance: fmi3Instance,
                fmu_state: fmi3FMUState,
            ) -> fmi3Status {
                g::set_fmu_state::<M>(instance, fmu_state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                instance: fmi3Instance,
                fmu_state: *mut fmi3FMUState,
            ) -> fmi3Status {
                g::free_fmu_state::<M>(instance, fmu_state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: fmi3Instance,
                fmu_state: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                g::serialized_fmu_state_size::<M>(instance, fmu_state, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: fmi3Instance,
                fmu_state: fmi3FMUState,
                serialized_state: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                g::serialize_fmu_state::<M>(instance, fmu_state, serialized_state, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: fmi3Instance,
                serialized_state: *const fmi3Byte,
                size: usize,
                fmu_state: *mut fmi3FMUState,
            ) -> fmi3Status {
                g::deserialize_fmu_state::<M>(instance, serialized_state, size, fmu_state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: fmi3Instance,
                current_communication_point: fmi3Float64,
                communication_step_size: fmi3Float64,
                _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                g::do_step::<M>(
                    instance,
                    current_communication_point,
                    communication_step_size,
                    event_handling_needed,
                    terminate_simulation,
                    early_return,
                    last_successful_time,
                )
            }

            $crate::__fmi3_unsupported!(
                fmi3EnterEventMode: fmi3EnterEventModeTYPE,
                    "hasEventMode is false; the FMU was instantiated with eventModeUsed = false", ();
                fmi3EnterStepMode: fmi3EnterStepModeTYPE,
                    "hasEventMode is false: the instance is in step mode after initialization", ();
                fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE,
                    "hasEventMode and providesEvaluateDiscreteStates are false", ();
                fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE,
                    "hasEventMode is false",
                    (_a: *mut fmi3Boolean, _b: *mut fmi3Boolean, _c: *mut fmi3Boolean,
                     _d: *mut fmi3Boolean, _e: *mut fmi3Boolean, _f: *mut fmi3Float64);
                fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE,
                    "providesPerElementDependencies is false",
                    (_vr: fmi3ValueReference, _n: *mut usize);
                fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE,
                    "providesPerElementDependencies is false",
                    (_vr: fmi3ValueReference, _a: *mut usize, _b: *mut fmi3ValueReference,
                     _c: *mut usize, _d: *mut fmi3DependencyKind, _n: usize);
                fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE,
                    "providesDirectionalDerivatives is false",
                    (_u: *const fmi3ValueReference, _nu: usize, _k: *const fmi3ValueReference,
                     _nk: usize, _s: *const fmi3Float64, _ns: usize, _o: *mut fmi3Float64,
                     _no: usize);
                fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE,
                    "providesAdjointDerivatives is false",
                    (_u: *const fmi3ValueReference, _nu: usize, _k: *const fmi3ValueReference,
                     _nk: usize, _s: *const fmi3Float64, _ns: usize, _o: *mut fmi3Float64,
                     _no: usize);
                fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE,
                    "the model has no structural parameters", ();
                fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE,
                    "the model has no structural parameters", ();
                fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE, "the model has no clocks",
                    (_vr: *const fmi3ValueReference, _n: usize, _i: *mut fmi3Float64,
                     _q: *mut fmi3IntervalQualifier);
                fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE, "the model has no clocks",
                    (_vr: *const fmi3ValueReference, _n: usize, _c: *mut fmi3UInt64,
                     _r: *mut fmi3UInt64, _q: *mut fmi3IntervalQualifier);
                fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE, "the model has no clocks",
                    (_vr: *const fmi3ValueReference, _n: usize, _s: *mut fmi3Float64);
                fmi3GetShiftFraction: fmi3GetShiftFractionTYPE, "the model has no clocks",
                    (_vr: *const fmi3ValueReference, _n: usize, _c: *mut fmi3UInt64,
                     _r: *mut fmi3UInt64);
                fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE, "the model has no clocks",
                    (_vr: *const fmi3ValueReference, _n: usize, _i: *const fmi3Float64);
                fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE, "the model has no clocks",
                    (_vr: *const fmi3ValueReference, _n: usize, _c: *const fmi3UInt64,
                     _r: *const fmi3UInt64);
                fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE, "the model has no clocks",
                    (_vr: *const fmi3ValueReference, _n: usize, _s: *const fmi3Float64);
                fmi3SetShiftFraction: fmi3SetShiftFractionTYPE, "the model has no clocks",
                    (_vr: *const fmi3ValueReference, _n: usize, _c: *const fmi3UInt64,
                     _r: *const fmi3UInt64);
                fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE,
                    "Model Exchange only; this FMU is Co-Simulation only", ();
                fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE,
                    "Model Exchange only; this FMU is Co-Simulation only",
                    (_a: fmi3Boolean, _b: *mut fmi3Boolean, _c: *mut fmi3Boolean);
                fmi3SetTime: fmi3SetTimeTYPE,
                    "Model Exchange only; this FMU is Co-Simulation only", (_t: fmi3Float64);
                fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE,
                    "Model Exchange only; this FMU is Co-Simulation only",
                    (_x: *const fmi3Float64, _n: usize);
                fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE,
                    "Model Exchange only; this FMU is Co-Simulation only",
                    (_x: *mut fmi3Float64, _n: usize);
                fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE,
                    "Model Exchange only; this FMU is Co-Simulation only",
                    (_x: *mut fmi3Float64, _n: usize);
                fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE,
                    "Model Exchange only; this FMU is Co-Simulation only",
                    (_x: *mut fmi3Float64, _n: usize);
                fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE,
                    "Model Exchange only; this FMU is Co-Simulation only",
                    (_x: *mut fmi3Float64, _n: usize);
                fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE,
                    "Model Exchange only; this FMU is Co-Simulation only", (_n: *mut usize);
                fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE,
                    "Model Exchange only; this FMU is Co-Simulation only", (_n: *mut usize);
                fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE,
                    "maxOutputDerivativeOrder is 0",
                    (_vr: *const fmi3ValueReference, _n: usize, _o: *const fmi3Int32,
                     _v: *mut fmi3Float64, _nv: usize);
                fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE,
                    "Scheduled Execution only; this FMU is Co-Simulation only",
                    (_c: fmi3ValueReference, _t: fmi3Float64);
            );

            // Compile-time check of every signature written out here against the standard's
            // typedefs (the helper macros check theirs).
            const _: fmi3GetVersionTYPE = Some(fmi3GetVersion);
            const _: fmi3SetDebugLoggingTYPE = Some(fmi3SetDebugLogging);
            const _: fmi3InstantiateModelExchangeTYPE = Some(fmi3InstantiateModelExchange);
            const _: fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);
            const _: fmi3InstantiateScheduledExecutionTYPE =
                Some(fmi3InstantiateScheduledExecution);
            const _: fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);
            const _: fmi3EnterInitializationModeTYPE = Some(fmi3EnterInitializationMode);
            const _: fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);
            const _: fmi3TerminateTYPE = Some(fmi3Terminate);
            const _: fmi3ResetTYPE = Some(fmi3Reset);
            const _: fmi3GetStringTYPE = Some(fmi3GetString);
            const _: fmi3SetStringTYPE = Some(fmi3SetString);
            const _: fmi3GetBinaryTYPE = Some(fmi3GetBinary);
            const _: fmi3SetBinaryTYPE = Some(fmi3SetBinary);
            const _: fmi3GetClockTYPE = Some(fmi3GetClock);
            const _: fmi3SetClockTYPE = Some(fmi3SetClock);
            const _: fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);
            const _: fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);
            const _: fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);
            const _: fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);
            const _: fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);
            const _: fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);
            const _: fmi3DoStepTYPE = Some(fmi3DoStep);
        }
    };
}

/// Part of [`export_fmi3!`]: the get/set functions of the types with variables.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_values {
    ($($name:ident : $ty_check:ident, $dir:ident, $t:ty, $base:ident, $width:ident, $conv:ident;)*) => {
        $( $crate::__fmi3_values!(@one $name, $ty_check, $dir, $t, $base, $width, $conv); )*
    };
    (@one $name:ident, $ty_check:ident, get, $t:ty, $base:ident, $width:ident, $conv:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            g::get_values::<M, _>(
                instance, stringify!($name), BaseType::$base, IntWidth::$width, vr, nvr, values,
                n_values, g::$conv,
            )
        }
        const _: $ty_check = Some($name);
    };
    (@one $name:ident, $ty_check:ident, set, $t:ty, $base:ident, $width:ident, $conv:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            g::set_values::<M, _>(
                instance, stringify!($name), BaseType::$base, IntWidth::$width, vr, nvr, values,
                n_values, g::$conv,
            )
        }
        const _: $ty_check = Some($name);
    };
}

/// Part of [`export_fmi3!`]: the get/set functions of the types without variables.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_no_type {
    ($($name:ident : $ty_check:ident, $dir:ident, $t:ty, $type_name:literal;)*) => {
        $( $crate::__fmi3_no_type!(@one $name, $ty_check, $dir, $t, $type_name); )*
    };
    (@one $name:ident, $ty_check:ident, get, $t:ty, $type_name:literal) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            g::no_variables_of_type::<M>(
                instance, stringify!($name), $type_name, false, vr, nvr, Some(n_values),
            )
        }
        const _: $ty_check = Some($name);
    };
    (@one $name:ident, $ty_check:ident, set, $t:ty, $type_name:literal) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            g::no_variables_of_type::<M>(
                instance, stringify!($name), $type_name, true, vr, nvr, Some(n_values),
            )
        }
        const _: $ty_check = Some($name);
    };
}

/// Part of [`export_fmi3!`]: the functions that return fmi3Error with a reason.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_unsupported {
    ($($name:ident : $ty_check:ident, $why:literal, ($($arg:ident : $t:ty),* $(,)?);)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name(instance: fmi3Instance $(, $arg: $t)*) -> fmi3Status {
                g::unsupported::<M>(instance, stringify!($name), $why)
            }
            const _: $ty_check = Some($name);
        )*
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testmodel::{info, TextModel, GAIN_VR, LABEL_VR, OUT_VR};

    #[test]
    fn native_resource_paths_become_the_cores_file_uris() {
        // Linux: the path as it is, '%' escaped; the core decodes it back.
        let uri = resource_uri("/tmp/a b%41/resources/", false);
        assert_eq!(uri, "file:///tmp/a b%2541/resources/");
        assert_eq!(
            crate::core::resource_path(&uri).as_deref(),
            Some("/tmp/a b%41/resources/")
        );
        // Windows (what fmi3_drive.c passes under Wine): backslashes become '/', and the core
        // strips the slash before the drive on Windows (fmi-glue core tests).
        assert_eq!(
            resource_uri("Z:\\tmp\\fmu\\resources\\", true),
            "file:///Z:/tmp/fmu/resources/"
        );
    }

    thread_local! {
        static MESSAGES: std::cell::RefCell<Vec<(fmi3Status, String, String)>> =
            const { std::cell::RefCell::new(Vec::new()) };
    }

    unsafe extern "C" fn logger(
        _env: fmi3InstanceEnvironment,
        status: fmi3Status,
        category: fmi3String,
        message: fmi3String,
    ) {
        let text = |p: fmi3String| CStr::from_ptr(p).to_string_lossy().into_owned();
        MESSAGES.with(|m| m.borrow_mut().push((status, text(category), text(message))));
    }

    fn last_error() -> String {
        MESSAGES.with(|m| {
            m.borrow()
                .iter()
                .rev()
                .find(|r| r.0 >= fmi3Status_fmi3Error)
                .map(|r| r.2.clone())
                .unwrap_or_default()
        })
    }

    unsafe fn instance() -> fmi3Instance {
        let token = CString::new(info().guid()).unwrap();
        let c = instantiate_co_simulation::<TextModel>(
            c"t".as_ptr(),
            token.as_ptr(),
            c"/tmp/x%y/resources/".as_ptr(),
            false,
            false,
            false,
            0,
            std::ptr::null_mut(),
            Some(logger),
        );
        assert!(!c.is_null(), "{}", last_error());
        c
    }

    #[test]
    fn values_strings_and_steps_through_the_c_abi() {
        unsafe {
            let ok = fmi3Status_fmi3OK;
            let err = fmi3Status_fmi3Error;
            let c = instance();
            let comp = &*(c as *const Component<TextModel>);
            assert_eq!(
                comp.inst.resource_dir(),
                Some(std::path::Path::new("/tmp/x%y/resources/")),
                "the native resource path survives the core's URI decoding"
            );
            let set_f64 = |vrs: &[u32], v: &[f64], n: usize| {
                set_values::<TextModel, _>(
                    c,
                    "fmi3SetFloat64",
                    BaseType::Real,
                    IntWidth::None,
                    vrs.as_ptr(),
                    vrs.len(),
                    v.as_ptr(),
                    n,
                    float64_in,
                )
            };
            // nValues must equal nValueReferences (scalars only).
            assert_eq!(set_f64(&[GAIN_VR], &[2.0], 2), err);
            assert!(last_error().contains("nValues = 2 but nValueReferences = 1"));
            assert_eq!(reset::<TextModel>(c), ok);
            // A String value reference is not a Float64 one; the message has FMI 3.0 names.
            assert_eq!(set_f64(&[LABEL_VR], &[1.0], 1), err);
            assert_eq!(
                last_error(),
                "fmi3SetFloat64: unknown Float64 value reference 2"
            );
            assert_eq!(reset::<TextModel>(c), ok);
            let label = c"\u{e9}t\u{e9}";
            assert_eq!(
                set_strings::<TextModel>(c, [LABEL_VR].as_ptr(), 1, [label.as_ptr()].as_ptr(), 1),
                ok
            );
            assert_eq!(
                enter_initialization_mode::<TextModel>(c, false, 0.0, 0.0, true, 1.0),
                ok
            );
            assert_eq!(exit_initialization_mode::<TextModel>(c), ok);
            let mut out: [fmi3String; 1] = [std::ptr::null()];
            assert_eq!(
                get_strings::<TextModel>(c, [LABEL_VR].as_ptr(), 1, out.as_mut_ptr(), 1),
                ok
            );
            assert_eq!(CStr::from_ptr(out[0]), label);
            let mut x = [0.0];
            assert_eq!(
                get_values::<TextModel, _>(
                    c,
                    "fmi3GetFloat64",
                    BaseType::Real,
                    IntWidth::None,
                    [OUT_VR].as_ptr(),
                    1,
                    x.as_mut_ptr(),
                    1,
                    float64_out
                ),
                ok
            );
            assert_eq!(x[0], 2.0 * 3.0);
            // Past the stop time of fmi3EnterInitializationMode.
            let (mut e, mut t, mut r, mut last) = (true, true, true, -1.0);
            assert_eq!(
                do_step::<TextModel>(c, 0.0, 2.0, &mut e, &mut t, &mut r, &mut last),
                err
            );
            assert!(
                last_error().contains("fmi3DoStep: the step to 2 s would pass the stop time 1 s set in fmi3EnterInitializationMode"),
                "{}",
                last_error()
            );
            assert!(!e && !t && !r && last == 0.0);
            assert_eq!(
                do_step::<TextModel>(c, 0.0, 0.5, std::ptr::null_mut(), &mut t, &mut r, &mut last),
                err
            );
            assert_eq!(
                last_error(),
                "fmi3DoStep: argument eventHandlingNeeded is NULL"
            );
            // A type without variables (fmi3-fuzz seed 5): nValues must be 0 for an empty
            // list, and the setters follow the setters' state rule (none in the error state).
            let none: [u32; 0] = [];
            let no_vars = |func: &str, set: bool, nv: usize| {
                no_variables_of_type::<TextModel>(
                    c,
                    func,
                    "UInt32",
                    set,
                    none.as_ptr(),
                    0,
                    Some(nv),
                )
            };
            assert_eq!(reset::<TextModel>(c), ok);
            assert_eq!(
                no_vars("fmi3GetUInt32", false, 0),
                err,
                "no gets before initialization"
            );
            assert_eq!(reset::<TextModel>(c), ok);
            assert_eq!(
                enter_initialization_mode::<TextModel>(c, false, 0.0, 0.0, false, 0.0),
                ok
            );
            assert_eq!(no_vars("fmi3GetUInt32", false, 0), ok);
            assert_eq!(no_vars("fmi3SetUInt32", true, 0), ok);
            assert_eq!(no_vars("fmi3GetUInt32", false, 1), err);
            assert!(
                last_error().contains("nValues = 1 but nValueReferences = 0"),
                "{}",
                last_error()
            );
            assert_eq!(
                no_vars("fmi3GetUInt32", false, 0),
                ok,
                "gets in the error state"
            );
            assert_eq!(
                no_vars("fmi3SetUInt32", true, 0),
                err,
                "no sets in the error state"
            );
            free_instance::<TextModel>(c);
        }
    }

    #[test]
    fn a_wrong_token_or_event_mode_gives_null_and_a_message() {
        unsafe {
            let c = instantiate_co_simulation::<TextModel>(
                c"t".as_ptr(),
                c"{not-it}".as_ptr(),
                std::ptr::null(),
                false,
                false,
                false,
                0,
                std::ptr::null_mut(),
                Some(logger),
            );
            assert!(c.is_null());
            assert!(
                last_error().starts_with(
                    "fmi3InstantiateCoSimulation: instantiationToken {not-it} does not match"
                ),
                "{}",
                last_error()
            );
            let token = CString::new(info().guid()).unwrap();
            let c = instantiate_co_simulation::<TextModel>(
                c"t".as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                true,
                false,
                0,
                std::ptr::null_mut(),
                Some(logger),
            );
            assert!(c.is_null());
            assert!(last_error().contains("hasEventMode is false"));
        }
    }

    #[test]
    fn core_messages_are_worded_for_fmi3() {
        assert_eq!(
            fmi3_wording("fmi3GetFloat64", "fmi2Get: unknown Real value reference 7"),
            "fmi3GetFloat64: unknown Float64 value reference 7"
        );
        assert_eq!(
            fmi3_wording(
                "fmi3EnterInitializationMode",
                "fmi2SetupExperiment: startTime = NaN: must be finite"
            ),
            "fmi3EnterInitializationMode: startTime = NaN: must be finite"
        );
        assert_eq!(
            fmi3_wording(
                "fmi3DoStep",
                "fmi2DoStep: x (fmi2Terminated = true, fmi2LastSuccessfulTime = 1)"
            ),
            "fmi3DoStep: x (terminateSimulation = true, lastSuccessfulTime = 1)"
        );
        assert_eq!(
            fmi3_wording(
                "fmi3SetFMUState",
                "fmi2SetFMUstate: FMUstate is not a live FMU state"
            ),
            "fmi3SetFMUState: FMUState is not a live FMU state"
        );
        assert_eq!(
            fmi3_wording(
                "fmi3ExitInitializationMode",
                "illegal call sequence: fmi2ExitInitializationMode is not allowed in state StepComplete"
            ),
            "illegal call sequence: fmi3ExitInitializationMode is not allowed in state StepMode"
        );
    }
}
