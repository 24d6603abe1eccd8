//! One FMI 3.0 fuzzer operation = one FMI call (a few make an extra checking call), with
//! symbolic arguments resolved by the executor when the call is made, so that a sequence can
//! be replayed from its list of operations. The version-neutral argument kinds (instance slot,
//! strings, communication point, FMU-state handles, corruptions, Float64 values) are those of
//! the FMI 2.0 fuzzer ([`crate::ops`]).

use serde::{Deserialize, Serialize};

pub use crate::ops::{Corruption, Handle, RealVal, SerSize, Slot, StateOut, Str, Tc};

use super::md::VarType;

/// The instantiationToken argument.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Token {
    Right,
    Wrong(Str),
}

/// The resourcePath argument.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Resources {
    /// The native path of the unpacked FMU's resources directory, with a trailing '/'.
    Right,
    Odd(Str),
}

/// The interfaces this CS FMU does not provide (their instantiation must return NULL).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interface {
    ModelExchange,
    ScheduledExecution,
}

/// Functions of Model Exchange, Scheduled Execution, event mode, configuration mode, clocks,
/// derivatives and dependencies: this CS FMU without event mode provides none of them, and
/// none may return fmi3OK/fmi3Warning (called with valid buffers of `n` elements).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Unsupported {
    EnterEventMode,
    EnterStepMode,
    EvaluateDiscreteStates,
    UpdateDiscreteStates,
    EnterConfigurationMode,
    ExitConfigurationMode,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetContinuousStateDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    GetNumberOfEventIndicators,
    GetNumberOfContinuousStates,
    GetDirectionalDerivative,
    GetAdjointDerivative,
    GetOutputDerivatives,
    GetNumberOfVariableDependencies,
    GetVariableDependencies,
    GetIntervalDecimal,
    GetIntervalFraction,
    GetShiftDecimal,
    GetShiftFraction,
    SetIntervalDecimal,
    SetIntervalFraction,
    SetShiftDecimal,
    SetShiftFraction,
    ActivateModelPartition,
}

impl Unsupported {
    pub const ALL: [Unsupported; 30] = [
        Unsupported::EnterEventMode,
        Unsupported::EnterStepMode,
        Unsupported::EvaluateDiscreteStates,
        Unsupported::UpdateDiscreteStates,
        Unsupported::EnterConfigurationMode,
        Unsupported::ExitConfigurationMode,
        Unsupported::EnterContinuousTimeMode,
        Unsupported::CompletedIntegratorStep,
        Unsupported::SetTime,
        Unsupported::SetContinuousStates,
        Unsupported::GetContinuousStateDerivatives,
        Unsupported::GetEventIndicators,
        Unsupported::GetContinuousStates,
        Unsupported::GetNominalsOfContinuousStates,
        Unsupported::GetNumberOfEventIndicators,
        Unsupported::GetNumberOfContinuousStates,
        Unsupported::GetDirectionalDerivative,
        Unsupported::GetAdjointDerivative,
        Unsupported::GetOutputDerivatives,
        Unsupported::GetNumberOfVariableDependencies,
        Unsupported::GetVariableDependencies,
        Unsupported::GetIntervalDecimal,
        Unsupported::GetIntervalFraction,
        Unsupported::GetShiftDecimal,
        Unsupported::GetShiftFraction,
        Unsupported::SetIntervalDecimal,
        Unsupported::SetIntervalFraction,
        Unsupported::SetShiftDecimal,
        Unsupported::SetShiftFraction,
        Unsupported::ActivateModelPartition,
    ];

    pub fn function(self) -> &'static str {
        match self {
            Unsupported::EnterEventMode => "fmi3EnterEventMode",
            Unsupported::EnterStepMode => "fmi3EnterStepMode",
            Unsupported::EvaluateDiscreteStates => "fmi3EvaluateDiscreteStates",
            Unsupported::UpdateDiscreteStates => "fmi3UpdateDiscreteStates",
            Unsupported::EnterConfigurationMode => "fmi3EnterConfigurationMode",
            Unsupported::ExitConfigurationMode => "fmi3ExitConfigurationMode",
            Unsupported::EnterContinuousTimeMode => "fmi3EnterContinuousTimeMode",
            Unsupported::CompletedIntegratorStep => "fmi3CompletedIntegratorStep",
            Unsupported::SetTime => "fmi3SetTime",
            Unsupported::SetContinuousStates => "fmi3SetContinuousStates",
            Unsupported::GetContinuousStateDerivatives => "fmi3GetContinuousStateDerivatives",
            Unsupported::GetEventIndicators => "fmi3GetEventIndicators",
            Unsupported::GetContinuousStates => "fmi3GetContinuousStates",
            Unsupported::GetNominalsOfContinuousStates => "fmi3GetNominalsOfContinuousStates",
            Unsupported::GetNumberOfEventIndicators => "fmi3GetNumberOfEventIndicators",
            Unsupported::GetNumberOfContinuousStates => "fmi3GetNumberOfContinuousStates",
            Unsupported::GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
            Unsupported::GetAdjointDerivative => "fmi3GetAdjointDerivative",
            Unsupported::GetOutputDerivatives => "fmi3GetOutputDerivatives",
            Unsupported::GetNumberOfVariableDependencies => "fmi3GetNumberOfVariableDependencies",
            Unsupported::GetVariableDependencies => "fmi3GetVariableDependencies",
            Unsupported::GetIntervalDecimal => "fmi3GetIntervalDecimal",
            Unsupported::GetIntervalFraction => "fmi3GetIntervalFraction",
            Unsupported::GetShiftDecimal => "fmi3GetShiftDecimal",
            Unsupported::GetShiftFraction => "fmi3GetShiftFraction",
            Unsupported::SetIntervalDecimal => "fmi3SetIntervalDecimal",
            Unsupported::SetIntervalFraction => "fmi3SetIntervalFraction",
            Unsupported::SetShiftDecimal => "fmi3SetShiftDecimal",
            Unsupported::SetShiftFraction => "fmi3SetShiftFraction",
            Unsupported::ActivateModelPartition => "fmi3ActivateModelPartition",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Op {
    Instantiate {
        slot: Slot,
        name: Str,
        token: Token,
        resources: Resources,
        visible: bool,
        logging_on: bool,
        event_mode_used: bool,
        early_return_allowed: bool,
        /// nRequiredIntermediateVariables (with an array of that many unknown references).
        n_required: usize,
        with_logger: bool,
    },
    /// fmi3InstantiateModelExchange / fmi3InstantiateScheduledExecution: must return NULL.
    InstantiateOther {
        interface: Interface,
    },
    FreeInstance {
        slot: Slot,
    },
    SetDebugLogging {
        slot: Slot,
        logging_on: bool,
        /// None: a NULL array with the count `n`.
        categories: Option<Vec<Str>>,
        n: usize,
    },
    EnterInitializationMode {
        slot: Slot,
        tolerance_defined: bool,
        tolerance: f64,
        start: f64,
        stop_defined: bool,
        stop: f64,
    },
    ExitInitializationMode {
        slot: Slot,
    },
    Terminate {
        slot: Slot,
    },
    Reset {
        slot: Slot,
    },
    /// `fmi3Get<ty>` (Enumeration: `fmi3GetInt64`) with nValues = the values the references hold
    /// + `delta`.
    Get {
        slot: Slot,
        ty: VarType,
        vrs: Vec<u32>,
        delta: i64,
        null_vr: bool,
        null_value: bool,
    },
    SetFloat64 {
        slot: Slot,
        vrs: Vec<u32>,
        values: Vec<RealVal>,
        null_vr: bool,
        null_value: bool,
    },
    /// fmi3SetInt64 (`wide`, Enumerations) or fmi3SetInt32.
    SetInt {
        slot: Slot,
        wide: bool,
        vrs: Vec<u32>,
        values: Vec<i64>,
        null_vr: bool,
        null_value: bool,
    },
    SetBoolean {
        slot: Slot,
        vrs: Vec<u32>,
        values: Vec<bool>,
        null_vr: bool,
        null_value: bool,
    },
    SetString {
        slot: Slot,
        vrs: Vec<u32>,
        values: Vec<Str>,
        null_vr: bool,
        null_value: bool,
    },
    /// `fmi3Set<ty>` of a type without variables (zeros; nValues = `n_values`).
    SetOther {
        slot: Slot,
        ty: VarType,
        vrs: Vec<u32>,
        n_values: usize,
    },
    GetFmuState {
        slot: Slot,
        out: StateOut,
    },
    SetFmuState {
        slot: Slot,
        handle: Handle,
    },
    FreeFmuState {
        slot: Slot,
        /// None: a NULL `fmi3FMUState*`.
        handle: Option<Handle>,
    },
    SerializedSize {
        slot: Slot,
        handle: Handle,
        null_size: bool,
    },
    Serialize {
        slot: Slot,
        handle: Handle,
        size: SerSize,
        null_buffer: bool,
    },
    Deserialize {
        slot: Slot,
        blob: usize,
        corruption: Corruption,
        null_buffer: bool,
        out: StateOut,
    },
    DoStep {
        slot: Slot,
        tc: Tc,
        h: f64,
        no_set_prior: bool,
        /// 0: all output pointers valid; 1..=4: that output pointer is NULL.
        null_out: u8,
    },
    Unsupported {
        slot: Slot,
        func: Unsupported,
        n: usize,
    },
    GetVersion,
    /// fmi3GetFloat64 of every Float64 of the slot: the reference for [`Op::ProbeCheck`].
    ProbeStart {
        slot: Slot,
    },
    /// The same fmi3GetFloat64 again: if the slot was not called since its probe, the values
    /// and the status must be the same.
    ProbeCheck {
        slot: Slot,
    },
}

/// The FMI 3.0 get/set function of a variable type.
pub fn get_function(ty: VarType) -> &'static str {
    match ty {
        VarType::Float32 => "fmi3GetFloat32",
        VarType::Float64 => "fmi3GetFloat64",
        VarType::Int8 => "fmi3GetInt8",
        VarType::UInt8 => "fmi3GetUInt8",
        VarType::Int16 => "fmi3GetInt16",
        VarType::UInt16 => "fmi3GetUInt16",
        VarType::Int32 => "fmi3GetInt32",
        VarType::UInt32 => "fmi3GetUInt32",
        VarType::Int64 | VarType::Enumeration => "fmi3GetInt64",
        VarType::UInt64 => "fmi3GetUInt64",
        VarType::Boolean => "fmi3GetBoolean",
        VarType::String => "fmi3GetString",
        VarType::Binary => "fmi3GetBinary",
        VarType::Clock => "fmi3GetClock",
    }
}

pub fn set_function(ty: VarType) -> &'static str {
    match ty {
        VarType::Float32 => "fmi3SetFloat32",
        VarType::Float64 => "fmi3SetFloat64",
        VarType::Int8 => "fmi3SetInt8",
        VarType::UInt8 => "fmi3SetUInt8",
        VarType::Int16 => "fmi3SetInt16",
        VarType::UInt16 => "fmi3SetUInt16",
        VarType::Int32 => "fmi3SetInt32",
        VarType::UInt32 => "fmi3SetUInt32",
        VarType::Int64 | VarType::Enumeration => "fmi3SetInt64",
        VarType::UInt64 => "fmi3SetUInt64",
        VarType::Boolean => "fmi3SetBoolean",
        VarType::String => "fmi3SetString",
        VarType::Binary => "fmi3SetBinary",
        VarType::Clock => "fmi3SetClock",
    }
}

impl Op {
    /// The FMI function this operation calls.
    pub fn function(&self) -> &'static str {
        match self {
            Op::Instantiate { .. } => "fmi3InstantiateCoSimulation",
            Op::InstantiateOther { interface } => match interface {
                Interface::ModelExchange => "fmi3InstantiateModelExchange",
                Interface::ScheduledExecution => "fmi3InstantiateScheduledExecution",
            },
            Op::FreeInstance { .. } => "fmi3FreeInstance",
            Op::SetDebugLogging { .. } => "fmi3SetDebugLogging",
            Op::EnterInitializationMode { .. } => "fmi3EnterInitializationMode",
            Op::ExitInitializationMode { .. } => "fmi3ExitInitializationMode",
            Op::Terminate { .. } => "fmi3Terminate",
            Op::Reset { .. } => "fmi3Reset",
            Op::Get { ty, .. } => get_function(*ty),
            Op::SetFloat64 { .. } => "fmi3SetFloat64",
            Op::SetInt { wide: true, .. } => "fmi3SetInt64",
            Op::SetInt { wide: false, .. } => "fmi3SetInt32",
            Op::SetBoolean { .. } => "fmi3SetBoolean",
            Op::SetString { .. } => "fmi3SetString",
            Op::SetOther { ty, .. } => set_function(*ty),
            Op::GetFmuState { .. } => "fmi3GetFMUState",
            Op::SetFmuState { .. } => "fmi3SetFMUState",
            Op::FreeFmuState { .. } => "fmi3FreeFMUState",
            Op::SerializedSize { .. } => "fmi3SerializedFMUStateSize",
            Op::Serialize { .. } => "fmi3SerializeFMUState",
            Op::Deserialize { .. } => "fmi3DeserializeFMUState",
            Op::DoStep { .. } => "fmi3DoStep",
            Op::Unsupported { func, .. } => func.function(),
            Op::GetVersion => "fmi3GetVersion",
            Op::ProbeStart { .. } | Op::ProbeCheck { .. } => "fmi3GetFloat64",
        }
    }

    /// The instance slot the operation addresses (None for the instance-free functions).
    pub fn slot(&self) -> Option<Slot> {
        use Op::*;
        match self {
            Instantiate { slot, .. }
            | FreeInstance { slot }
            | SetDebugLogging { slot, .. }
            | EnterInitializationMode { slot, .. }
            | ExitInitializationMode { slot }
            | Terminate { slot }
            | Reset { slot }
            | Get { slot, .. }
            | SetFloat64 { slot, .. }
            | SetInt { slot, .. }
            | SetBoolean { slot, .. }
            | SetString { slot, .. }
            | SetOther { slot, .. }
            | GetFmuState { slot, .. }
            | SetFmuState { slot, .. }
            | FreeFmuState { slot, .. }
            | SerializedSize { slot, .. }
            | Serialize { slot, .. }
            | Deserialize { slot, .. }
            | DoStep { slot, .. }
            | Unsupported { slot, .. }
            | ProbeStart { slot }
            | ProbeCheck { slot } => Some(*slot),
            InstantiateOther { .. } | GetVersion => None,
        }
    }
}
