//! The FMI 3.0 function-pointer types of fmi3FunctionTypes.h (common, co-simulation and FMU
//! state functions), under the standard's names: the importer resolves its symbols as these
//! types and the exporter's shims are checked against them at compile time.
//!
//! A C `bool` passed by value is the parameter `B`, by default Rust `bool` (what the caller, the
//! importer, passes); the exporter reads it as [`Fmi3Boolean`], a byte of the same ABI, so that
//! a byte a foreign caller passes is never taken for a Rust `bool` it may not be. In arrays and
//! behind pointers it is always [`Fmi3Boolean`].
#![allow(non_camel_case_types)]

use std::ffi::c_char;

use crate::fmi3::{
    Fmi3Boolean, Fmi3FmuState, Fmi3Instance, Fmi3InstanceEnvironment,
    Fmi3IntermediateUpdateCallback, Fmi3LogMessageCallback, Fmi3Status, Fmi3String,
    Fmi3ValueReference,
};

type Vr = *const Fmi3ValueReference;

pub type fmi3GetVersionTYPE = unsafe extern "C" fn() -> *const c_char;
pub type fmi3SetDebugLoggingTYPE<B = bool> =
    unsafe extern "C" fn(Fmi3Instance, B, usize, *const Fmi3String) -> Fmi3Status;
/// `(name, token, resourcePath, visible, loggingOn, eventModeUsed, earlyReturnAllowed,
/// requiredIntermediateVariables, n, environment, logMessage, intermediateUpdate)`.
pub type fmi3InstantiateCoSimulationTYPE<B = bool> = unsafe extern "C" fn(
    Fmi3String,
    Fmi3String,
    Fmi3String,
    B,
    B,
    B,
    B,
    Vr,
    usize,
    Fmi3InstanceEnvironment,
    Fmi3LogMessageCallback,
    Fmi3IntermediateUpdateCallback,
) -> Fmi3Instance;
pub type fmi3FreeInstanceTYPE = unsafe extern "C" fn(Fmi3Instance);
/// `(instance, toleranceDefined, tolerance, startTime [s], stopTimeDefined, stopTime [s])`.
pub type fmi3EnterInitializationModeTYPE<B = bool> =
    unsafe extern "C" fn(Fmi3Instance, B, f64, f64, B, f64) -> Fmi3Status;
/// ExitInitializationMode, Terminate, Reset, Enter/ExitConfigurationMode: the instance alone.
pub type fmi3InstanceOnlyTYPE = unsafe extern "C" fn(Fmi3Instance) -> Fmi3Status;
pub type fmi3ExitInitializationModeTYPE = fmi3InstanceOnlyTYPE;
pub type fmi3TerminateTYPE = fmi3InstanceOnlyTYPE;
pub type fmi3ResetTYPE = fmi3InstanceOnlyTYPE;
pub type fmi3EnterConfigurationModeTYPE = fmi3InstanceOnlyTYPE;
pub type fmi3ExitConfigurationModeTYPE = fmi3InstanceOnlyTYPE;
/// fmi3GetFloat32 … fmi3GetString with the value type `T`: `(instance, vrs, nvr, values, n)`.
pub type fmi3GetValuesTYPE<T> =
    unsafe extern "C" fn(Fmi3Instance, Vr, usize, *mut T, usize) -> Fmi3Status;
/// fmi3SetFloat32 … fmi3SetString with the value type `T`.
pub type fmi3SetValuesTYPE<T> =
    unsafe extern "C" fn(Fmi3Instance, Vr, usize, *const T, usize) -> Fmi3Status;
pub type fmi3GetFloat32TYPE = fmi3GetValuesTYPE<f32>;
pub type fmi3GetFloat64TYPE = fmi3GetValuesTYPE<f64>;
pub type fmi3GetInt8TYPE = fmi3GetValuesTYPE<i8>;
pub type fmi3GetUInt8TYPE = fmi3GetValuesTYPE<u8>;
pub type fmi3GetInt16TYPE = fmi3GetValuesTYPE<i16>;
pub type fmi3GetUInt16TYPE = fmi3GetValuesTYPE<u16>;
pub type fmi3GetInt32TYPE = fmi3GetValuesTYPE<i32>;
pub type fmi3GetUInt32TYPE = fmi3GetValuesTYPE<u32>;
pub type fmi3GetInt64TYPE = fmi3GetValuesTYPE<i64>;
pub type fmi3GetUInt64TYPE = fmi3GetValuesTYPE<u64>;
pub type fmi3GetBooleanTYPE = fmi3GetValuesTYPE<Fmi3Boolean>;
pub type fmi3GetStringTYPE = fmi3GetValuesTYPE<Fmi3String>;
pub type fmi3SetFloat32TYPE = fmi3SetValuesTYPE<f32>;
pub type fmi3SetFloat64TYPE = fmi3SetValuesTYPE<f64>;
pub type fmi3SetInt8TYPE = fmi3SetValuesTYPE<i8>;
pub type fmi3SetUInt8TYPE = fmi3SetValuesTYPE<u8>;
pub type fmi3SetInt16TYPE = fmi3SetValuesTYPE<i16>;
pub type fmi3SetUInt16TYPE = fmi3SetValuesTYPE<u16>;
pub type fmi3SetInt32TYPE = fmi3SetValuesTYPE<i32>;
pub type fmi3SetUInt32TYPE = fmi3SetValuesTYPE<u32>;
pub type fmi3SetInt64TYPE = fmi3SetValuesTYPE<i64>;
pub type fmi3SetUInt64TYPE = fmi3SetValuesTYPE<u64>;
pub type fmi3SetBooleanTYPE = fmi3SetValuesTYPE<Fmi3Boolean>;
pub type fmi3SetStringTYPE = fmi3SetValuesTYPE<Fmi3String>;
pub type fmi3GetFMUStateTYPE = unsafe extern "C" fn(Fmi3Instance, *mut Fmi3FmuState) -> Fmi3Status;
pub type fmi3SetFMUStateTYPE = unsafe extern "C" fn(Fmi3Instance, Fmi3FmuState) -> Fmi3Status;
pub type fmi3FreeFMUStateTYPE = fmi3GetFMUStateTYPE;
pub type fmi3SerializedFMUStateSizeTYPE =
    unsafe extern "C" fn(Fmi3Instance, Fmi3FmuState, *mut usize) -> Fmi3Status;
pub type fmi3SerializeFMUStateTYPE =
    unsafe extern "C" fn(Fmi3Instance, Fmi3FmuState, *mut u8, usize) -> Fmi3Status;
pub type fmi3DeserializeFMUStateTYPE =
    unsafe extern "C" fn(Fmi3Instance, *const u8, usize, *mut Fmi3FmuState) -> Fmi3Status;
/// `(instance, currentCommunicationPoint [s], communicationStepSize [s],
/// noSetFMUStatePriorToCurrentPoint, eventHandlingNeeded, terminateSimulation, earlyReturn,
/// lastSuccessfulTime [s])`.
pub type fmi3DoStepTYPE<B = bool> = unsafe extern "C" fn(
    Fmi3Instance,
    f64,
    f64,
    B,
    *mut Fmi3Boolean,
    *mut Fmi3Boolean,
    *mut Fmi3Boolean,
    *mut f64,
) -> Fmi3Status;
