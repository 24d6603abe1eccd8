//! The 34 FMI 2.0 Co-Simulation functions of an FMU binary, resolved with `libloading`, typed by
//! the `fmi2…TYPE` typedefs of `fmi-sys`; the logger callback and the callbacks struct.
//!
//! # The logger callback
//!
//! `fmi2CallbackLogger` is a C-variadic function type, which stable Rust cannot define. The
//! callback here is a plain `extern "C"` function with six fixed parameters
//! `(env, instanceName, status, category, message, arg0)`. On x86-64 System V (the only
//! platform this crate builds for, see the `compile_error!` below) a variadic call passes its
//! first six integer/pointer arguments in the same registers as a non-variadic one (plus the
//! number of vector registers in `%al`, which a non-variadic callee ignores), so the callback
//! receives `arg0` exactly when the FMU calls `logger(env, name, status, category, "%s", text)`.
//! The callback reads `arg0` only when `message` is exactly `"%s"`; any other `message` is taken
//! as literal text, and if it holds a `%` conversion the call is recorded as unsafe (an importer
//! would read variadic arguments that were never passed).

#[cfg(not(all(target_arch = "x86_64", any(target_os = "linux", target_os = "macos"))))]
compile_error!("hyperspin-fuzz assumes the x86-64 System V calling convention for the logger callback (see api.rs)");

use std::ffi::{c_char, c_void, CStr};
use std::sync::Mutex;

pub use fmi_sys::fmi2 as sys;
use sys::*;

/// The function type inside an `Option<fn>` typedef.
pub trait FnOf {
    type F: Copy;
}
impl<F: Copy> FnOf for Option<F> {
    type F = F;
}
/// The function type of an `fmi…TYPE` typedef.
pub type Inner<T> = <T as FnOf>::F;

/// The `Api` struct of an FMI version (one field per function, typed by its `fmi-sys`
/// typedef), `FUNCTION_NAMES` and `Api::resolve`; shared by [`crate::fmi3::api`].
macro_rules! fmi_api {
    ($version:literal, $prefix:literal; $( $field:ident : $ty:ident = $sym:literal ),* $(,)?) => {
        /// The resolved functions (all must be present).
        #[derive(Clone, Copy)]
        pub struct Api {
            $( pub $field: $crate::api::Inner<$ty>, )*
        }

        /// The exported names, in the order of [`Api`].
        pub const FUNCTION_NAMES: &[&str] = &[$( $sym ),*];

        impl Api {
            /// Resolve every function in `lib`; the error names the missing ones.
            ///
            /// # Safety
            #[doc = concat!("`lib` must be an FMI ", $version, " binary whose `", $prefix, "*` symbols have the standard types.")]
            pub unsafe fn resolve(lib: &libloading::Library) -> Result<Api, String> {
                let mut missing = Vec::new();
                $(
                    let $field: Option<$crate::api::Inner<$ty>> = match lib.get::<$ty>(concat!($sym, "\0").as_bytes()) {
                        Ok(s) => *s,
                        Err(_) => None,
                    };
                    if $field.is_none() {
                        missing.push($sym);
                    }
                )*
                if !missing.is_empty() {
                    return Err(format!(concat!("missing FMI ", $version, " functions: {}"), missing.join(", ")));
                }
                Ok(Api { $( $field: $field.expect("checked"), )* })
            }
        }
    };
}
pub(crate) use fmi_api;

fmi_api! {
    "2.0", "fmi2";
    get_types_platform: fmi2GetTypesPlatformTYPE = "fmi2GetTypesPlatform",
    get_version: fmi2GetVersionTYPE = "fmi2GetVersion",
    set_debug_logging: fmi2SetDebugLoggingTYPE = "fmi2SetDebugLogging",
    instantiate: fmi2InstantiateTYPE = "fmi2Instantiate",
    free_instance: fmi2FreeInstanceTYPE = "fmi2FreeInstance",
    setup_experiment: fmi2SetupExperimentTYPE = "fmi2SetupExperiment",
    enter_initialization_mode: fmi2EnterInitializationModeTYPE = "fmi2EnterInitializationMode",
    exit_initialization_mode: fmi2ExitInitializationModeTYPE = "fmi2ExitInitializationMode",
    terminate: fmi2TerminateTYPE = "fmi2Terminate",
    reset: fmi2ResetTYPE = "fmi2Reset",
    get_real: fmi2GetRealTYPE = "fmi2GetReal",
    get_integer: fmi2GetIntegerTYPE = "fmi2GetInteger",
    get_boolean: fmi2GetBooleanTYPE = "fmi2GetBoolean",
    get_string: fmi2GetStringTYPE = "fmi2GetString",
    set_real: fmi2SetRealTYPE = "fmi2SetReal",
    set_integer: fmi2SetIntegerTYPE = "fmi2SetInteger",
    set_boolean: fmi2SetBooleanTYPE = "fmi2SetBoolean",
    set_string: fmi2SetStringTYPE = "fmi2SetString",
    get_fmu_state: fmi2GetFMUstateTYPE = "fmi2GetFMUstate",
    set_fmu_state: fmi2SetFMUstateTYPE = "fmi2SetFMUstate",
    free_fmu_state: fmi2FreeFMUstateTYPE = "fmi2FreeFMUstate",
    serialized_fmu_state_size: fmi2SerializedFMUstateSizeTYPE = "fmi2SerializedFMUstateSize",
    serialize_fmu_state: fmi2SerializeFMUstateTYPE = "fmi2SerializeFMUstate",
    de_serialize_fmu_state: fmi2DeSerializeFMUstateTYPE = "fmi2DeSerializeFMUstate",
    get_directional_derivative: fmi2GetDirectionalDerivativeTYPE = "fmi2GetDirectionalDerivative",
    set_real_input_derivatives: fmi2SetRealInputDerivativesTYPE = "fmi2SetRealInputDerivatives",
    get_real_output_derivatives: fmi2GetRealOutputDerivativesTYPE = "fmi2GetRealOutputDerivatives",
    do_step: fmi2DoStepTYPE = "fmi2DoStep",
    cancel_step: fmi2CancelStepTYPE = "fmi2CancelStep",
    get_status: fmi2GetStatusTYPE = "fmi2GetStatus",
    get_real_status: fmi2GetRealStatusTYPE = "fmi2GetRealStatus",
    get_integer_status: fmi2GetIntegerStatusTYPE = "fmi2GetIntegerStatus",
    get_boolean_status: fmi2GetBooleanStatusTYPE = "fmi2GetBooleanStatus",
    get_string_status: fmi2GetStringStatusTYPE = "fmi2GetStringStatus",
}

/// A status as text.
pub fn status_name(s: u32) -> String {
    match s {
        0 => "fmi2OK".into(),
        1 => "fmi2Warning".into(),
        2 => "fmi2Discard".into(),
        3 => "fmi2Error".into(),
        4 => "fmi2Fatal".into(),
        5 => "fmi2Pending".into(),
        n => format!("<invalid status {n}>"),
    }
}

/// One logger call.
#[derive(Debug, Clone, PartialEq)]
pub struct LogMsg {
    /// The componentEnvironment passed back by the FMU.
    pub env: usize,
    pub instance_name: Option<String>,
    pub status: u32,
    pub category: Option<String>,
    /// The `message` (format) argument.
    pub format: Option<String>,
    /// The text: `arg0` for `"%s"`, else the format itself.
    pub text: String,
    /// `message` was `"%s"` or held no `%` conversion.
    pub format_safe: bool,
}

/// The records a logger callback collects until the executor takes them (one per FMI version,
/// shared by [`crate::fmi3::api`]).
pub struct LogBuffer<T>(Mutex<Vec<T>>);

impl<T> LogBuffer<T> {
    pub const fn new() -> Self {
        LogBuffer(Mutex::new(Vec::new()))
    }

    pub fn push(&self, m: T) {
        self.0.lock().unwrap_or_else(|e| e.into_inner()).push(m);
    }

    /// Take every record since the last call.
    pub fn take(&self) -> Vec<T> {
        std::mem::take(&mut *self.0.lock().unwrap_or_else(|e| e.into_inner()))
    }
}

impl<T> Default for LogBuffer<T> {
    fn default() -> Self {
        Self::new()
    }
}

static LOG: LogBuffer<LogMsg> = LogBuffer::new();

/// Take every message logged since the last call.
pub fn take_log() -> Vec<LogMsg> {
    LOG.take()
}

/// A C string as an owned string (lossy UTF-8); None for NULL.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string.
pub unsafe fn opt_string(p: *const c_char) -> Option<String> {
    (!p.is_null()).then(|| CStr::from_ptr(p).to_string_lossy().into_owned())
}

/// Whether a printf format holds a conversion other than `%%`.
pub fn has_conversion(fmt: &str) -> bool {
    let b = fmt.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            if b.get(i + 1) == Some(&b'%') {
                i += 2;
                continue;
            }
            return true;
        }
        i += 1;
    }
    false
}

/// The logger: see the module documentation for the calling-convention assumption.
unsafe extern "C" fn logger_fixed(
    env: fmi2ComponentEnvironment,
    instance_name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
    arg0: *const c_char,
) {
    let format = opt_string(message);
    let (text, format_safe) = match format.as_deref() {
        Some("%s") => (
            opt_string(arg0).unwrap_or_else(|| "<NULL argument for %s>".into()),
            !arg0.is_null(),
        ),
        Some(f) => (f.replace("%%", "%"), !has_conversion(f)),
        None => ("<NULL message>".into(), false),
    };
    let msg = LogMsg {
        env: env as usize,
        instance_name: opt_string(instance_name),
        status,
        category: opt_string(category),
        format,
        text,
        format_safe,
    };
    LOG.push(msg);
}

/// The logger as the standard's variadic function type.
pub fn logger() -> fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        *const c_char,
    );
    let f: Fixed = logger_fixed;
    // SAFETY: see the module documentation (x86-64 System V: the FMU's variadic call with
    // "%s" and one pointer lands in these six parameters).
    Some(unsafe { std::mem::transmute::<Fixed, Inner<fmi2CallbackLogger>>(f) })
}

unsafe extern "C" fn allocate(n: usize, size: usize) -> *mut c_void {
    libc::calloc(n, size)
}

unsafe extern "C" fn free(p: *mut c_void) {
    libc::free(p)
}

/// The callbacks for an instance whose logger messages carry `env`.
pub fn callbacks(env: usize, with_logger: bool, with_memory: bool) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: if with_logger { logger() } else { None },
        allocateMemory: if with_memory { Some(allocate) } else { None },
        freeMemory: if with_memory { Some(free) } else { None },
        stepFinished: None,
        componentEnvironment: env as *mut c_void,
    }
}

/// Unzip an FMU into `dir` with the system `unzip`; returns the binary's path and the model
/// description text.
pub fn unpack_fmu(
    fmu: &std::path::Path,
    dir: &std::path::Path,
) -> Result<(std::path::PathBuf, String), String> {
    let xml = unzip_fmu(fmu, dir)?;
    let md = crate::md::ModelDescription::parse(&xml)?;
    let so = dir
        .join("binaries")
        .join("linux64")
        .join(format!("{}.so", md.model_identifier));
    if !so.exists() {
        return Err(format!("{} is not in the FMU", so.display()));
    }
    Ok((so, xml))
}

/// Unzip an FMU (any FMI version) into `dir` with the system `unzip`; returns the text of its
/// `modelDescription.xml`.
pub fn unzip_fmu(fmu: &std::path::Path, dir: &std::path::Path) -> Result<String, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let out = std::process::Command::new("unzip")
        .arg("-q")
        .arg("-o")
        .arg(fmu)
        .arg("-d")
        .arg(dir)
        .output()
        .map_err(|e| format!("cannot run unzip: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "unzip {} failed: {}",
            fmu.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    std::fs::read_to_string(dir.join("modelDescription.xml"))
        .map_err(|e| format!("modelDescription.xml: {e}"))
}

/// A fresh temporary directory.
pub fn temp_dir(tag: &str) -> std::path::PathBuf {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.subsec_nanos())
        .unwrap_or(0);
    std::env::temp_dir().join(format!("{tag}-{}-{nanos}", std::process::id()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_are_found() {
        assert!(!has_conversion("100%% done"));
        assert!(has_conversion("%s"));
        assert!(has_conversion("at 50% load"));
        assert!(!has_conversion("plain"));
    }

    #[test]
    fn thirty_four_functions() {
        assert_eq!(FUNCTION_NAMES.len(), 34);
    }
}
