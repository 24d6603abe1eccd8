//! The FMI 2.0 Co-Simulation C ABI: the only module of the workspace with `unsafe` code.
//!
//! The generic functions here are the bodies of the 34 exported `fmi2*` functions; a model crate
//! exports them for its model type with [`export_fmi2!`](crate::export_fmi2), which also checks
//! every signature at compile time against the `fmi2…TYPE` typedefs of `fmi-sys`.
//!
//! Every function checks its pointers and lengths (`n == 0 || !ptr.is_null()`, naming the
//! argument in the message), runs its body inside `catch_unwind` (a panic becomes fmi2Fatal, puts
//! the instance in the fatal state and never unwinds into the host), and forwards the queued
//! messages to the importer's logger with the format `"%s"` and a declared category.
#![allow(unsafe_code)]
#![allow(non_snake_case)]

use std::cell::Cell;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Once;

pub use fmi_sys::fmi2 as sys;
use sys::*;

use crate::core::{
    deserialize_state, serialize_state, Category, FmuState, Func, Instance, Status, StringArgError,
};
use crate::description::{BaseType, MAX_STRING_BYTES};
use crate::model::Model;

const MAGIC: u64 = 0x464d_4947_4c55_4532; // "FMIGLUE2"
const STATE_MAGIC: u64 = 0x464d_4953_5441_5445; // "FMISTATE"

/// What an `fmi2FMUstate` points to: a snapshot with a tag, so that a pointer that is not one of
/// this model's states (or one already freed) is refused instead of being read.
pub(crate) struct StateBox<S> {
    pub(crate) magic: u64,
    pub(crate) state: FmuState<S>,
}

/// The snapshot behind an `fmi2FMUstate`, if the pointer is one of this model's live states.
pub(crate) unsafe fn state_ref<'a, M: Model>(
    p: fmi2FMUstate,
) -> Option<&'a mut StateBox<M::State>> {
    if p.is_null() {
        return None;
    }
    let b = &mut *(p as *mut StateBox<M::State>);
    (b.magic == STATE_MAGIC).then_some(b)
}

pub(crate) fn new_state<M: Model>(state: FmuState<M::State>) -> fmi2FMUstate {
    Box::into_raw(Box::new(StateBox {
        magic: STATE_MAGIC,
        state,
    })) as fmi2FMUstate
}

/// What an `fmi2Component` points to.
struct Component<M: Model> {
    magic: u64,
    inst: Instance<M>,
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: CString,
    /// The values of the last successful fmi2GetString: owned by the instance, the returned
    /// pointers stay valid until the next fmi2GetString or fmi2FreeInstance (FMI 2.0 requires
    /// them only until the next call of any function of the instance).
    strings: Vec<CString>,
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

pub(crate) fn to_cstring(s: &str) -> CString {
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

impl<M: Model> Component<M> {
    unsafe fn flush(&mut self) {
        for rec in self.inst.take_log() {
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

pub(crate) fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    let text = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into());
    match PANIC_LOCATION.with(|l| l.take()) {
        Some(at) => format!("{text} (at {at})"),
        None => text,
    }
}

thread_local! {
    /// Whether this thread is inside an exported function (the panic hook stays quiet then).
    static IN_FMI_CALL: Cell<bool> = const { Cell::new(false) };
    /// Where the last quiet panic happened, for the fatal message.
    static PANIC_LOCATION: Cell<Option<String>> = const { Cell::new(None) };
}

/// Marks the current thread as inside an exported function while alive. The first one installs
/// the panic hook: a panic inside an exported function is reported through the importer's logger
/// only (with its location), never by the default hook on the host's stderr; any other panic goes
/// to the hook that was there before. The hook belongs to this library's copy of the Rust
/// runtime (a cdylib links its own), so the host's own panics, if it is Rust, are not affected.
pub(crate) struct InCall(bool);

impl InCall {
    pub(crate) fn enter() -> Self {
        static HOOK: Once = Once::new();
        HOOK.call_once(|| {
            let previous = std::panic::take_hook();
            std::panic::set_hook(Box::new(move |info| {
                if IN_FMI_CALL.with(Cell::get) {
                    let at = info
                        .location()
                        .map(|l| format!("{}:{}", l.file(), l.line()));
                    PANIC_LOCATION.with(|c| c.set(at));
                } else {
                    previous(info);
                }
            }));
        });
        InCall(IN_FMI_CALL.with(|f| f.replace(true)))
    }
}

impl Drop for InCall {
    fn drop(&mut self) {
        IN_FMI_CALL.with(|f| f.set(self.0));
    }
}

/// Keep this library loaded until the process ends, once a model with
/// [`Model::KEEP_LOADED`] has an instance (called by both FMI versions' instantiate). The
/// importer's unload (dlclose, FreeLibrary) then only drops its reference, so process-wide
/// caches survive a load / unload cycle per run as fmpy's `simulate_fmu` and many study scripts
/// do it. Without this, whether such a cache survived depended on the host: glibc keeps a
/// library loaded while a thread of the process has a live Rust thread-local destructor from
/// it, so the library stayed loaded where it had used a scoped thread pool (several cores) and
/// was unloaded where it had not (one core, e.g. a pinned study worker). Best effort: a
/// platform that cannot pin leaves the library to the importer.
pub(crate) fn keep_loaded<M: Model>() {
    static PINNED: Once = Once::new();
    if M::KEEP_LOADED {
        PINNED.call_once(pin_this_library);
    }
}

#[cfg(unix)]
fn pin_this_library() {
    let here = pin_this_library as fn() as *const std::ffi::c_void;
    // SAFETY: dladdr only reads the loader's tables for an address of this library; dli_fname
    // is a NUL-terminated path owned by the loader. dlopen with RTLD_NOLOAD never loads
    // anything: it takes one more reference to the already loaded library and marks it
    // RTLD_NODELETE; that reference is never closed on purpose.
    unsafe {
        let mut info: libc::Dl_info = std::mem::zeroed();
        if libc::dladdr(here, &mut info) != 0 && !info.dli_fname.is_null() {
            libc::dlopen(
                info.dli_fname,
                libc::RTLD_NOW | libc::RTLD_NOLOAD | libc::RTLD_NODELETE,
            );
        }
    }
}

#[cfg(windows)]
fn pin_this_library() {
    const GET_MODULE_HANDLE_EX_FLAG_PIN: u32 = 0x1;
    const GET_MODULE_HANDLE_EX_FLAG_FROM_ADDRESS: u32 = 0x4;
    #[link(name = "kernel32")]
    extern "system" {
        fn GetModuleHandleExW(
            flags: u32,
            name: *const u16,
            module: *mut *mut std::ffi::c_void,
        ) -> i32;
    }
    let here = pin_this_library as fn() as *const u16;
    let mut module = std::ptr::null_mut();
    // SAFETY: with FROM_ADDRESS the name argument is an address inside this DLL; PIN keeps the
    // module loaded until the process ends. The handle needs no release.
    unsafe {
        GetModuleHandleExW(
            GET_MODULE_HANDLE_EX_FLAG_PIN | GET_MODULE_HANDLE_EX_FLAG_FROM_ADDRESS,
            here,
            &mut module,
        );
    }
}

#[cfg(not(any(unix, windows)))]
fn pin_this_library() {}

/// Resolve the component pointer, run `body` under `catch_unwind`, flush the log.
unsafe fn with<M: Model, F>(c: fmi2Component, func: &str, body: F) -> fmi2Status
where
    F: FnOnce(&mut Component<M>) -> Status,
{
    if c.is_null() {
        return fmi2Status_fmi2Error;
    }
    let comp = &mut *(c as *mut Component<M>);
    if comp.magic != MAGIC {
        return fmi2Status_fmi2Error;
    }
    let _in_call = InCall::enter();
    let status = match catch_unwind(AssertUnwindSafe(|| body(&mut *comp))) {
        Ok(s) => s,
        Err(payload) => comp.inst.fatal(format!(
            "{func}: internal error (panic caught at the FMI boundary): {}",
            panic_text(payload.as_ref())
        )),
    };
    // Flushing itself must not unwind into the host either.
    let _ = catch_unwind(AssertUnwindSafe(|| comp.flush()));
    status_code(status)
}

/// Check an array argument: `n == 0 || !ptr.is_null()`.
pub(crate) unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(ptr, n))
    }
}

pub(crate) unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(ptr, n))
    }
}

unsafe fn opt_str<'a>(p: fmi2String) -> Result<Option<&'a str>, ()> {
    if p.is_null() {
        Ok(None)
    } else {
        CStr::from_ptr(p).to_str().map(Some).map_err(|_| ())
    }
}

fn not_a_state<M: Model>(comp: &mut Component<M>, func: &str) -> Status {
    comp.inst.report(
        Status::Error,
        format!(
            "{func}: FMUstate is not a live FMU state of {} (freed, or from another model)",
            M::info().model_name
        ),
    )
}

fn null_arg<M: Model>(comp: &mut Component<M>, func: &str, arg: &str) -> Status {
    comp.inst
        .report(Status::Error, format!("{func}: argument {arg} is NULL"))
}

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`.
///
/// # Safety
/// The string arguments are NULL or NUL-terminated; `functions` is NULL or points to an
/// `fmi2CallbackFunctions` (copied, so it need only be valid during the call).
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let _in_call = InCall::enter();
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let cb = std::ptr::read(functions);
        let name_c = if instance_name.is_null() {
            c"".to_owned()
        } else {
            CStr::from_ptr(instance_name).to_owned()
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
        let name = match opt_str(instance_name) {
            Ok(Some(n)) => n,
            Ok(None) => return fail("fmi2Instantiate: instanceName is NULL"),
            Err(()) => return fail("fmi2Instantiate: instanceName is not valid UTF-8"),
        };
        let guid = match opt_str(fmu_guid) {
            Ok(Some(g)) => g,
            Ok(None) => return fail("fmi2Instantiate: fmuGUID is NULL"),
            Err(()) => return fail("fmi2Instantiate: fmuGUID is not valid UTF-8"),
        };
        let resources = opt_str(fmu_resource_location).ok().flatten();
        match Instance::<M>::instantiate(
            name,
            fmu_type == fmi2Type_fmi2CoSimulation,
            guid,
            resources,
            logging_on != 0,
        ) {
            Ok(inst) => {
                let mut comp = Box::new(Component {
                    magic: MAGIC,
                    inst,
                    logger: cb.logger,
                    env: cb.componentEnvironment,
                    name: name_c.clone(),
                    strings: Vec::new(),
                });
                comp.flush();
                keep_loaded::<M>();
                Box::into_raw(comp) as fmi2Component
            }
            Err(msg) => fail(&msg),
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` is NULL or a component returned by [`instantiate`] for the same `M`, not yet freed.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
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

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// As every function taking a component: `c` is NULL or a live component of `M`; array
/// arguments hold at least the given number of elements when non-NULL.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with::<M, _>(c, "fmi2SetDebugLogging", |comp| {
        let Some(cats) = slice(categories, n_categories) else {
            return null_arg(comp, "fmi2SetDebugLogging", "categories");
        };
        let mut names = Vec::with_capacity(cats.len());
        for &p in cats {
            match opt_str(p) {
                Ok(Some(s)) => names.push(s.to_string()),
                _ => return null_arg(comp, "fmi2SetDebugLogging", "categories[i]"),
            }
        }
        comp.inst.set_debug_logging(logging_on != 0, &names)
    })
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    with::<M, _>(c, "fmi2SetupExperiment", |comp| {
        comp.inst.setup_experiment(
            (tolerance_defined != 0).then_some(tolerance),
            start_time,
            (stop_time_defined != 0).then_some(stop_time),
        )
    })
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with::<M, _>(c, "fmi2EnterInitializationMode", |comp| {
        comp.inst.enter_initialization_mode()
    })
}

/// `fmi2ExitInitializationMode`.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with::<M, _>(c, "fmi2ExitInitializationMode", |comp| {
        comp.inst.exit_initialization_mode()
    })
}

/// `fmi2Terminate`.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    with::<M, _>(c, "fmi2Terminate", |comp| comp.inst.terminate())
}

/// `fmi2Reset`.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    with::<M, _>(c, "fmi2Reset", |comp| comp.inst.reset())
}

/// Get values of one base type, converting from the core's `f64`.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn get_values<M: Model, T: crate::core::ValueOut>(
    c: fmi2Component,
    func: &str,
    base: BaseType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    conv: fn(f64) -> T,
) -> fmi2Status {
    with::<M, _>(c, func, |comp| {
        let Some(vrs) = slice(vr, nvr) else {
            return null_arg(comp, func, "vr");
        };
        let Some(out) = slice_mut(value, nvr) else {
            return null_arg(comp, func, "value");
        };
        comp.inst.get_as(base, vrs, out, conv)
    })
}

/// Set values of one base type, converting to the core's `f64`.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn set_values<M: Model, T: Copy>(
    c: fmi2Component,
    func: &str,
    base: BaseType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    conv: fn(T) -> f64,
) -> fmi2Status {
    with::<M, _>(c, func, |comp| {
        let Some(vrs) = slice(vr, nvr) else {
            return null_arg(comp, func, "vr");
        };
        let Some(vals) = slice(value, nvr) else {
            return null_arg(comp, func, "value");
        };
        let buf: Vec<f64> = vals.iter().map(|&v| conv(v)).collect();
        comp.inst.set(base, vrs, &buf)
    })
}

/// Real from the core.
pub fn real_out(v: f64) -> fmi2Real {
    v
}
/// Integer from the core (values are exact integers).
pub fn integer_out(v: f64) -> fmi2Integer {
    v as fmi2Integer
}
/// Boolean from the core (0 or 1).
pub fn boolean_out(v: f64) -> fmi2Boolean {
    fmi2Boolean::from(v != 0.0)
}
/// Real to the core.
pub fn real_in(v: fmi2Real) -> f64 {
    v
}
/// Integer to the core.
pub fn integer_in(v: fmi2Integer) -> f64 {
    f64::from(v)
}
/// Boolean to the core: any non-zero value is true.
pub fn boolean_in(v: fmi2Boolean) -> f64 {
    if v != 0 {
        1.0
    } else {
        0.0
    }
}

/// Read one `fmi2String` argument: NUL-terminated UTF-8 of at most [`MAX_STRING_BYTES`] bytes.
/// At most `MAX_STRING_BYTES + 1` bytes are read, so an unterminated argument is refused
/// instead of being scanned without end.
///
/// # Safety
/// `p` is NULL or points to readable bytes up to its NUL terminator or for
/// `MAX_STRING_BYTES + 1` bytes, whichever comes first.
pub(crate) unsafe fn read_string<'a>(p: fmi2String) -> Result<&'a str, StringArgError> {
    if p.is_null() {
        return Err(StringArgError::Null);
    }
    let bytes = p as *const u8;
    let mut n = 0;
    while n <= MAX_STRING_BYTES && *bytes.add(n) != 0 {
        n += 1;
    }
    if n > MAX_STRING_BYTES {
        return Err(StringArgError::TooLong);
    }
    std::str::from_utf8(std::slice::from_raw_parts(bytes, n)).map_err(|_| StringArgError::NotUtf8)
}

/// `fmi2GetString`: the values are copied into the instance (kept until its next fmi2GetString
/// or fmi2FreeInstance) and `value[k]` points into that copy.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn get_strings<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    const FUNC: &str = "fmi2GetString";
    with::<M, _>(c, FUNC, |comp| {
        let Some(vrs) = slice(vr, nvr) else {
            return null_arg(comp, FUNC, "vr");
        };
        let Some(out) = slice_mut(value, nvr) else {
            return null_arg(comp, FUNC, "value");
        };
        let mut texts = Vec::new();
        let s = comp.inst.get_strings(vrs, &mut texts);
        if s <= Status::Warning {
            // The core refused values with NUL bytes: the conversion cannot fail.
            comp.strings = texts.iter().map(|t| to_cstring(t)).collect();
            for (o, t) in out.iter_mut().zip(&comp.strings) {
                *o = t.as_ptr();
            }
        }
        s
    })
}

/// `fmi2SetString`: every element is read (NUL-terminated UTF-8 of at most
/// [`MAX_STRING_BYTES`] bytes; no more than that is read) and handed to the core, which
/// reports an unreadable one with the variable's name.
///
/// # Safety
/// See [`set_debug_logging`]; every non-NULL element is readable up to its NUL terminator or
/// for `MAX_STRING_BYTES + 1` bytes, whichever comes first.
pub unsafe fn set_strings<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    const FUNC: &str = "fmi2SetString";
    with::<M, _>(c, FUNC, |comp| {
        let Some(vrs) = slice(vr, nvr) else {
            return null_arg(comp, FUNC, "vr");
        };
        let Some(ptrs) = slice(value, nvr) else {
            return null_arg(comp, FUNC, "value");
        };
        let texts: Vec<Result<&str, StringArgError>> =
            ptrs.iter().map(|&p| read_string(p)).collect();
        comp.inst.set_strings(vrs, &texts)
    })
}

/// `fmi2GetFMUstate`.
///
/// # Safety
/// See [`set_debug_logging`]; `*fmu_state` is NULL or a state of this model.
pub unsafe fn get_fmu_state<M: Model>(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    with::<M, _>(c, "fmi2GetFMUstate", |comp| {
        if fmu_state.is_null() {
            return null_arg(comp, "fmi2GetFMUstate", "FMUstate");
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
            return not_a_state(comp, "fmi2GetFMUstate");
        }
        Status::Ok
    })
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// See [`get_fmu_state`].
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, fmu_state: fmi2FMUstate) -> fmi2Status {
    with::<M, _>(c, "fmi2SetFMUstate", |comp| {
        if fmu_state.is_null() {
            return null_arg(comp, "fmi2SetFMUstate", "FMUstate");
        }
        match state_ref::<M>(fmu_state) {
            Some(b) => comp.inst.restore(&b.state),
            None => not_a_state(comp, "fmi2SetFMUstate"),
        }
    })
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// See [`get_fmu_state`].
pub unsafe fn free_fmu_state<M: Model>(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    with::<M, _>(c, "fmi2FreeFMUstate", |comp| {
        let st = comp.inst.check_call(Func::FreeFmuState, "fmi2FreeFMUstate");
        if st != Status::Ok {
            return st;
        }
        if fmu_state.is_null() {
            return null_arg(comp, "fmi2FreeFMUstate", "FMUstate");
        }
        if !(*fmu_state).is_null() {
            let Some(b) = state_ref::<M>(*fmu_state) else {
                return not_a_state(comp, "fmi2FreeFMUstate");
            };
            b.magic = 0;
            drop(Box::from_raw(b as *mut StateBox<M::State>));
            *fmu_state = std::ptr::null_mut();
        }
        Status::Ok
    })
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// See [`get_fmu_state`].
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with::<M, _>(c, "fmi2SerializedFMUstateSize", |comp| {
        let st = comp
            .inst
            .check_call(Func::SerializeFmuState, "fmi2SerializedFMUstateSize");
        if st != Status::Ok {
            return st;
        }
        if fmu_state.is_null() {
            return null_arg(comp, "fmi2SerializedFMUstateSize", "FMUstate");
        }
        if size.is_null() {
            return null_arg(comp, "fmi2SerializedFMUstateSize", "size");
        }
        let Some(b) = state_ref::<M>(fmu_state) else {
            return not_a_state(comp, "fmi2SerializedFMUstateSize");
        };
        *size = serialize_state::<M>(&b.state).len();
        Status::Ok
    })
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// See [`get_fmu_state`]; `serialized_state` holds at least `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with::<M, _>(c, "fmi2SerializeFMUstate", |comp| {
        let st = comp
            .inst
            .check_call(Func::SerializeFmuState, "fmi2SerializeFMUstate");
        if st != Status::Ok {
            return st;
        }
        if fmu_state.is_null() {
            return null_arg(comp, "fmi2SerializeFMUstate", "FMUstate");
        }
        let Some(b) = state_ref::<M>(fmu_state) else {
            return not_a_state(comp, "fmi2SerializeFMUstate");
        };
        let bytes = serialize_state::<M>(&b.state);
        if bytes.len() > size {
            return comp.inst.report(
                Status::Error,
                format!(
                    "fmi2SerializeFMUstate: size = {size} is too small; fmi2SerializedFMUstateSize gives {}",
                    bytes.len()
                ),
            );
        }
        let Some(out) = slice_mut(serialized_state as *mut u8, bytes.len()) else {
            return null_arg(comp, "fmi2SerializeFMUstate", "serializedState");
        };
        out.copy_from_slice(&bytes);
        Status::Ok
    })
}

/// `fmi2DeSerializeFMUstate`.
///
/// # Safety
/// See [`get_fmu_state`]; `serialized_state` holds at least `size` bytes.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    with::<M, _>(c, "fmi2DeSerializeFMUstate", |comp| {
        let st = comp
            .inst
            .check_call(Func::DeserializeFmuState, "fmi2DeSerializeFMUstate");
        if st != Status::Ok {
            return st;
        }
        if fmu_state.is_null() {
            return null_arg(comp, "fmi2DeSerializeFMUstate", "FMUstate");
        }
        let Some(bytes) = slice(serialized_state as *const u8, size) else {
            return null_arg(comp, "fmi2DeSerializeFMUstate", "serializedState");
        };
        match deserialize_state::<M>(bytes) {
            Ok(s) => {
                if (*fmu_state).is_null() {
                    *fmu_state = new_state::<M>(s);
                } else if let Some(b) = state_ref::<M>(*fmu_state) {
                    b.state = s;
                } else {
                    return not_a_state(comp, "fmi2DeSerializeFMUstate");
                }
                Status::Ok
            }
            Err(msg) => comp
                .inst
                .report(Status::Error, format!("fmi2DeSerializeFMUstate: {msg}")),
        }
    })
}

/// A status query that cannot be answered: fmi2Discard with the reason (fmi2Error for a NULL
/// `value` or a call in a state where status queries are not allowed).
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn status_unavailable<M: Model, T>(
    c: fmi2Component,
    func: &str,
    value: *mut T,
    why: &str,
) -> fmi2Status {
    with::<M, _>(c, func, |comp| {
        if value.is_null() {
            return null_arg(comp, func, "value");
        }
        comp.inst.status_unavailable(func, why)
    })
}

/// A function the models do not support: fmi2Error with the reason.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn unsupported<M: Model>(c: fmi2Component, func: &str, why: &str) -> fmi2Status {
    with::<M, _>(c, func, |comp| comp.inst.unsupported(func, why))
}

/// `fmi2DoStep`.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
) -> fmi2Status {
    with::<M, _>(c, "fmi2DoStep", |comp| {
        comp.inst
            .do_step(current_communication_point, communication_step_size)
    })
}

/// `fmi2GetRealStatus`: fmi2LastSuccessfulTime.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    with::<M, _>(c, "fmi2GetRealStatus", |comp| {
        if value.is_null() {
            return null_arg(comp, "fmi2GetRealStatus", "value");
        }
        if s != fmi2StatusKind_fmi2LastSuccessfulTime {
            return comp.inst.status_unavailable(
                "fmi2GetRealStatus",
                &format!("status kind {s}: only fmi2LastSuccessfulTime has a Real value"),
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

/// `fmi2GetBooleanStatus`: fmi2Terminated.
///
/// # Safety
/// See [`set_debug_logging`].
pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with::<M, _>(c, "fmi2GetBooleanStatus", |comp| {
        if value.is_null() {
            return null_arg(comp, "fmi2GetBooleanStatus", "value");
        }
        if s != fmi2StatusKind_fmi2Terminated {
            return comp.inst.status_unavailable(
                "fmi2GetBooleanStatus",
                &format!("status kind {s}: only fmi2Terminated has a Boolean value"),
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

/// Export the 34 FMI 2.0 Co-Simulation functions for a model type, with a compile-time check of
/// every signature against the `fmi-sys` typedefs. Invoke once, in the cdylib crate of the model,
/// in a module that allows `unsafe_code`.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        type Fmi2ExportedModel = $model;

        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod fmi2_exports {
            use super::Fmi2ExportedModel as M;
            use $crate::description::BaseType;
            use $crate::fmi2 as g;
            use $crate::fmi2::sys::*;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
                g::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
                g::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: fmi2String,
                fmu_type: fmi2Type,
                fmu_guid: fmi2String,
                fmu_resource_location: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                g::instantiate::<M>(
                    instance_name,
                    fmu_type,
                    fmu_guid,
                    fmu_resource_location,
                    functions,
                    visible,
                    logging_on,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                g::free_instance::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                logging_on: fmi2Boolean,
                n_categories: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                g::set_debug_logging::<M>(c, logging_on, n_categories, categories)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tolerance_defined: fmi2Boolean,
                tolerance: fmi2Real,
                start_time: fmi2Real,
                stop_time_defined: fmi2Boolean,
                stop_time: fmi2Real,
            ) -> fmi2Status {
                g::setup_experiment::<M>(
                    c,
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                g::enter_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                g::exit_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                g::terminate::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                g::reset::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                g::get_values::<M, _>(
                    c,
                    "fmi2GetReal",
                    BaseType::Real,
                    vr,
                    nvr,
                    value,
                    g::real_out,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                g::get_values::<M, _>(
                    c,
                    "fmi2GetInteger",
                    BaseType::Integer,
                    vr,
                    nvr,
                    value,
                    g::integer_out,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                g::get_values::<M, _>(
                    c,
                    "fmi2GetBoolean",
                    BaseType::Boolean,
                    vr,
                    nvr,
                    value,
                    g::boolean_out,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2String,
            ) -> fmi2Status {
                g::get_strings::<M>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                g::set_values::<M, _>(c, "fmi2SetReal", BaseType::Real, vr, nvr, value, g::real_in)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                g::set_values::<M, _>(
                    c,
                    "fmi2SetInteger",
                    BaseType::Integer,
                    vr,
                    nvr,
                    value,
                    g::integer_in,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                g::set_values::<M, _>(
                    c,
                    "fmi2SetBoolean",
                    BaseType::Boolean,
                    vr,
                    nvr,
                    value,
                    g::boolean_in,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2String,
            ) -> fmi2Status {
                g::set_strings::<M>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                fmu_state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                g::get_fmu_state::<M>(c, fmu_state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                fmu_state: fmi2FMUstate,
            ) -> fmi2Status {
                g::set_fmu_state::<M>(c, fmu_state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                fmu_state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                g::free_fmu_state::<M>(c, fmu_state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                fmu_state: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                g::serialized_fmu_state_size::<M>(c, fmu_state, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                fmu_state: fmi2FMUstate,
                serialized_state: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                g::serialize_fmu_state::<M>(c, fmu_state, serialized_state, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                serialized_state: *const fmi2Byte,
                size: usize,
                fmu_state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                g::deserialize_fmu_state::<M>(c, serialized_state, size, fmu_state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _v_unknown_ref: *const fmi2ValueReference,
                _n_unknown: usize,
                _v_known_ref: *const fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                g::unsupported::<M>(
                    c,
                    "fmi2GetDirectionalDerivative",
                    "providesDirectionalDerivative is false",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *const fmi2Real,
            ) -> fmi2Status {
                g::unsupported::<M>(
                    c,
                    "fmi2SetRealInputDerivatives",
                    "canInterpolateInputs is false; inputs are held constant over a step",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                g::unsupported::<M>(
                    c,
                    "fmi2GetRealOutputDerivatives",
                    "maxOutputDerivativeOrder is 0",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                current_communication_point: fmi2Real,
                communication_step_size: fmi2Real,
                _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
            ) -> fmi2Status {
                g::do_step::<M>(c, current_communication_point, communication_step_size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                g::unsupported::<M>(
                    c,
                    "fmi2CancelStep",
                    "fmi2DoStep is synchronous and never returns fmi2Pending",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                _s: fmi2StatusKind,
                value: *mut fmi2Status,
            ) -> fmi2Status {
                g::status_unavailable::<M, _>(
                    c,
                    "fmi2GetStatus",
                    value,
                    "fmi2DoStepStatus is only defined after fmi2Pending, which is never returned",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                g::get_real_status::<M>(c, s, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                _s: fmi2StatusKind,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                g::status_unavailable::<M, _>(
                    c,
                    "fmi2GetIntegerStatus",
                    value,
                    "FMI 2.0 defines no Integer status kind",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                g::get_boolean_status::<M>(c, s, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                _s: fmi2StatusKind,
                value: *mut fmi2String,
            ) -> fmi2Status {
                g::status_unavailable::<M, _>(
                    c,
                    "fmi2GetStringStatus",
                    value,
                    "fmi2PendingStatus is only defined after fmi2Pending, which is never returned",
                )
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
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_inside_a_call_is_quiet_and_reported_with_its_location() {
        // The hook records where the panic happened instead of printing it; outside a call the
        // previous hook runs (not exercised here: it would print).
        let text = {
            let _in_call = InCall::enter();
            let r = catch_unwind(|| panic!("boom"));
            panic_text(r.unwrap_err().as_ref())
        };
        assert!(
            text.starts_with("boom (at ") && text.contains("fmi2.rs:"),
            "{text}"
        );
        assert!(
            !IN_FMI_CALL.with(Cell::get),
            "the flag is cleared after the call"
        );
    }

    mod strings {
        use super::super::*;
        use crate::testmodel::{info, TextModel, LABEL_VR, NOTE_VR, OUT_VR};

        unsafe fn component() -> fmi2Component {
            let cb = fmi2CallbackFunctions {
                logger: None,
                allocateMemory: None,
                freeMemory: None,
                stepFinished: None,
                componentEnvironment: std::ptr::null_mut(),
            };
            let guid = CString::new(info().guid()).unwrap();
            let c = instantiate::<TextModel>(
                c"t".as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                c"file:///tmp".as_ptr(),
                &cb,
                0,
                0,
            );
            assert!(!c.is_null());
            c
        }

        unsafe fn set(c: fmi2Component, vrs: &[u32], values: &[fmi2String]) -> fmi2Status {
            set_strings::<TextModel>(c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        }

        #[test]
        fn bad_arguments_are_errors_and_good_ones_round_trip() {
            unsafe {
                let c = component();
                let ok = fmi2Status_fmi2OK;
                let err = fmi2Status_fmi2Error;
                // NULL arrays with n > 0; NULL, non-UTF-8 and unterminated elements.
                assert_eq!(
                    set_strings::<TextModel>(c, [LABEL_VR].as_ptr(), 1, std::ptr::null()),
                    err
                );
                assert_eq!(reset::<TextModel>(c), ok);
                assert_eq!(set(c, &[LABEL_VR], &[std::ptr::null()]), err);
                assert_eq!(reset::<TextModel>(c), ok);
                let bad = [0xffu8, 0xfe, 0];
                assert_eq!(set(c, &[LABEL_VR], &[bad.as_ptr().cast()]), err);
                assert_eq!(reset::<TextModel>(c), ok);
                let mut long = vec![b'a'; MAX_STRING_BYTES + 10];
                long.push(0);
                assert_eq!(set(c, &[LABEL_VR], &[long.as_ptr().cast()]), err);
                assert_eq!(reset::<TextModel>(c), ok);
                // The longest accepted value.
                let mut max = vec![b'b'; MAX_STRING_BYTES];
                max.push(0);
                assert_eq!(set(c, &[NOTE_VR], &[max.as_ptr().cast()]), ok);
                // n = 0 with NULL arrays is a no-op.
                assert_eq!(
                    set_strings::<TextModel>(c, std::ptr::null(), 0, std::ptr::null()),
                    ok
                );
                let label = c"\u{e9}t\u{e9}";
                assert_eq!(set(c, &[LABEL_VR], &[label.as_ptr()]), ok);
                assert_eq!(enter_initialization_mode::<TextModel>(c), ok);
                let vrs = [LABEL_VR, NOTE_VR];
                let mut out: [fmi2String; 2] = [std::ptr::null(); 2];
                assert_eq!(
                    get_strings::<TextModel>(c, vrs.as_ptr(), 2, out.as_mut_ptr()),
                    ok
                );
                // The values are the instance's: still valid after another call.
                let mut x = [0.0];
                assert_eq!(
                    get_values::<TextModel, _>(
                        c,
                        "fmi2GetReal",
                        BaseType::Real,
                        [OUT_VR].as_ptr(),
                        1,
                        x.as_mut_ptr(),
                        real_out
                    ),
                    ok
                );
                assert_eq!(CStr::from_ptr(out[0]), label);
                assert_eq!(CStr::from_ptr(out[1]).to_bytes().len(), MAX_STRING_BYTES);
                assert_eq!(x[0], 2.0 * 3.0);
                assert_eq!(
                    get_strings::<TextModel>(c, vrs.as_ptr(), 2, std::ptr::null_mut()),
                    err
                );
                free_instance::<TextModel>(c);
            }
        }
    }
}
