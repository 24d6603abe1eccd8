//! The FMI 3.0 functions of an FMU binary, resolved with `libloading`, typed by the
//! `fmi3…TYPE` typedefs of `fmi-sys` (all of them: an FMI 3.0 binary exports every function of
//! the standard, also those of the interfaces it does not provide); the logger callback.
//!
//! FMI 3.0's `fmi3LogMessageCallback` has a fixed signature
//! `(instanceEnvironment, status, category, message)` (no format string, no varargs), so the
//! callback here is an ordinary `extern "C"` function.

use crate::api::{opt_string, LogBuffer};

pub use fmi_sys::fmi3 as sys;
use sys::*;

crate::api::fmi_api! {
    "3.0", "fmi3";
    activate_model_partition: fmi3ActivateModelPartitionTYPE = "fmi3ActivateModelPartition",
    completed_integrator_step: fmi3CompletedIntegratorStepTYPE = "fmi3CompletedIntegratorStep",
    deserialize_fmu_state: fmi3DeserializeFMUStateTYPE = "fmi3DeserializeFMUState",
    do_step: fmi3DoStepTYPE = "fmi3DoStep",
    enter_configuration_mode: fmi3EnterConfigurationModeTYPE = "fmi3EnterConfigurationMode",
    enter_continuous_time_mode: fmi3EnterContinuousTimeModeTYPE = "fmi3EnterContinuousTimeMode",
    enter_event_mode: fmi3EnterEventModeTYPE = "fmi3EnterEventMode",
    enter_initialization_mode: fmi3EnterInitializationModeTYPE = "fmi3EnterInitializationMode",
    enter_step_mode: fmi3EnterStepModeTYPE = "fmi3EnterStepMode",
    evaluate_discrete_states: fmi3EvaluateDiscreteStatesTYPE = "fmi3EvaluateDiscreteStates",
    exit_configuration_mode: fmi3ExitConfigurationModeTYPE = "fmi3ExitConfigurationMode",
    exit_initialization_mode: fmi3ExitInitializationModeTYPE = "fmi3ExitInitializationMode",
    free_fmu_state: fmi3FreeFMUStateTYPE = "fmi3FreeFMUState",
    free_instance: fmi3FreeInstanceTYPE = "fmi3FreeInstance",
    get_adjoint_derivative: fmi3GetAdjointDerivativeTYPE = "fmi3GetAdjointDerivative",
    get_binary: fmi3GetBinaryTYPE = "fmi3GetBinary",
    get_boolean: fmi3GetBooleanTYPE = "fmi3GetBoolean",
    get_clock: fmi3GetClockTYPE = "fmi3GetClock",
    get_continuous_state_derivatives: fmi3GetContinuousStateDerivativesTYPE = "fmi3GetContinuousStateDerivatives",
    get_continuous_states: fmi3GetContinuousStatesTYPE = "fmi3GetContinuousStates",
    get_directional_derivative: fmi3GetDirectionalDerivativeTYPE = "fmi3GetDirectionalDerivative",
    get_event_indicators: fmi3GetEventIndicatorsTYPE = "fmi3GetEventIndicators",
    get_fmu_state: fmi3GetFMUStateTYPE = "fmi3GetFMUState",
    get_float32: fmi3GetFloat32TYPE = "fmi3GetFloat32",
    get_float64: fmi3GetFloat64TYPE = "fmi3GetFloat64",
    get_int16: fmi3GetInt16TYPE = "fmi3GetInt16",
    get_int32: fmi3GetInt32TYPE = "fmi3GetInt32",
    get_int64: fmi3GetInt64TYPE = "fmi3GetInt64",
    get_int8: fmi3GetInt8TYPE = "fmi3GetInt8",
    get_interval_decimal: fmi3GetIntervalDecimalTYPE = "fmi3GetIntervalDecimal",
    get_interval_fraction: fmi3GetIntervalFractionTYPE = "fmi3GetIntervalFraction",
    get_nominals_of_continuous_states: fmi3GetNominalsOfContinuousStatesTYPE = "fmi3GetNominalsOfContinuousStates",
    get_number_of_continuous_states: fmi3GetNumberOfContinuousStatesTYPE = "fmi3GetNumberOfContinuousStates",
    get_number_of_event_indicators: fmi3GetNumberOfEventIndicatorsTYPE = "fmi3GetNumberOfEventIndicators",
    get_number_of_variable_dependencies: fmi3GetNumberOfVariableDependenciesTYPE = "fmi3GetNumberOfVariableDependencies",
    get_output_derivatives: fmi3GetOutputDerivativesTYPE = "fmi3GetOutputDerivatives",
    get_shift_decimal: fmi3GetShiftDecimalTYPE = "fmi3GetShiftDecimal",
    get_shift_fraction: fmi3GetShiftFractionTYPE = "fmi3GetShiftFraction",
    get_string: fmi3GetStringTYPE = "fmi3GetString",
    get_uint16: fmi3GetUInt16TYPE = "fmi3GetUInt16",
    get_uint32: fmi3GetUInt32TYPE = "fmi3GetUInt32",
    get_uint64: fmi3GetUInt64TYPE = "fmi3GetUInt64",
    get_uint8: fmi3GetUInt8TYPE = "fmi3GetUInt8",
    get_variable_dependencies: fmi3GetVariableDependenciesTYPE = "fmi3GetVariableDependencies",
    get_version: fmi3GetVersionTYPE = "fmi3GetVersion",
    instantiate_co_simulation: fmi3InstantiateCoSimulationTYPE = "fmi3InstantiateCoSimulation",
    instantiate_model_exchange: fmi3InstantiateModelExchangeTYPE = "fmi3InstantiateModelExchange",
    instantiate_scheduled_execution: fmi3InstantiateScheduledExecutionTYPE = "fmi3InstantiateScheduledExecution",
    reset: fmi3ResetTYPE = "fmi3Reset",
    serialize_fmu_state: fmi3SerializeFMUStateTYPE = "fmi3SerializeFMUState",
    serialized_fmu_state_size: fmi3SerializedFMUStateSizeTYPE = "fmi3SerializedFMUStateSize",
    set_binary: fmi3SetBinaryTYPE = "fmi3SetBinary",
    set_boolean: fmi3SetBooleanTYPE = "fmi3SetBoolean",
    set_clock: fmi3SetClockTYPE = "fmi3SetClock",
    set_continuous_states: fmi3SetContinuousStatesTYPE = "fmi3SetContinuousStates",
    set_debug_logging: fmi3SetDebugLoggingTYPE = "fmi3SetDebugLogging",
    set_fmu_state: fmi3SetFMUStateTYPE = "fmi3SetFMUState",
    set_float32: fmi3SetFloat32TYPE = "fmi3SetFloat32",
    set_float64: fmi3SetFloat64TYPE = "fmi3SetFloat64",
    set_int16: fmi3SetInt16TYPE = "fmi3SetInt16",
    set_int32: fmi3SetInt32TYPE = "fmi3SetInt32",
    set_int64: fmi3SetInt64TYPE = "fmi3SetInt64",
    set_int8: fmi3SetInt8TYPE = "fmi3SetInt8",
    set_interval_decimal: fmi3SetIntervalDecimalTYPE = "fmi3SetIntervalDecimal",
    set_interval_fraction: fmi3SetIntervalFractionTYPE = "fmi3SetIntervalFraction",
    set_shift_decimal: fmi3SetShiftDecimalTYPE = "fmi3SetShiftDecimal",
    set_shift_fraction: fmi3SetShiftFractionTYPE = "fmi3SetShiftFraction",
    set_string: fmi3SetStringTYPE = "fmi3SetString",
    set_time: fmi3SetTimeTYPE = "fmi3SetTime",
    set_uint16: fmi3SetUInt16TYPE = "fmi3SetUInt16",
    set_uint32: fmi3SetUInt32TYPE = "fmi3SetUInt32",
    set_uint64: fmi3SetUInt64TYPE = "fmi3SetUInt64",
    set_uint8: fmi3SetUInt8TYPE = "fmi3SetUInt8",
    terminate: fmi3TerminateTYPE = "fmi3Terminate",
    update_discrete_states: fmi3UpdateDiscreteStatesTYPE = "fmi3UpdateDiscreteStates",
}

/// A status as text.
pub fn status_name(s: u32) -> String {
    match s {
        0 => "fmi3OK".into(),
        1 => "fmi3Warning".into(),
        2 => "fmi3Discard".into(),
        3 => "fmi3Error".into(),
        4 => "fmi3Fatal".into(),
        n => format!("<invalid status {n}>"),
    }
}

/// One logMessage call.
#[derive(Debug, Clone, PartialEq)]
pub struct LogMsg {
    /// The instanceEnvironment passed back by the FMU.
    pub env: usize,
    pub status: u32,
    pub category: Option<String>,
    /// None for a NULL message.
    pub message: Option<String>,
}

static LOG: LogBuffer<LogMsg> = LogBuffer::new();

/// Take every message logged since the last call.
pub fn take_log() -> Vec<LogMsg> {
    LOG.take()
}

unsafe extern "C" fn log_message(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let msg = LogMsg {
        env: env as usize,
        status,
        category: opt_string(category),
        message: opt_string(message),
    };
    LOG.push(msg);
}

/// The logger.
pub fn logger() -> fmi3LogMessageCallback {
    Some(log_message)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function_of_the_standard() {
        assert_eq!(FUNCTION_NAMES.len(), 75);
        assert!(FUNCTION_NAMES.contains(&"fmi3InstantiateCoSimulation"));
        assert!(FUNCTION_NAMES.contains(&"fmi3GetUInt64"));
    }
}
