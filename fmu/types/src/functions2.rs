//! The FMI 2.0 function-pointer types of fmi2FunctionTypes.h (common and co-simulation
//! functions), under the standard's names: the importer resolves its symbols as these types and
//! the exporter's shims are checked against them at compile time, so the two sides cannot
//! drift apart.
#![allow(non_camel_case_types)]

use std::ffi::c_char;

use crate::{
    Fmi2Boolean, Fmi2Byte, Fmi2CallbackFunctions, Fmi2Component, Fmi2FmuState, Fmi2Integer,
    Fmi2Real, Fmi2Status, Fmi2StatusKind, Fmi2String, Fmi2Type, Fmi2ValueReference,
};

type Vr = *const Fmi2ValueReference;

pub type fmi2GetTypesPlatformTYPE = unsafe extern "C" fn() -> *const c_char;
pub type fmi2GetVersionTYPE = unsafe extern "C" fn() -> *const c_char;
pub type fmi2SetDebugLoggingTYPE =
    unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, usize, *const Fmi2String) -> Fmi2Status;
pub type fmi2InstantiateTYPE = unsafe extern "C" fn(
    Fmi2String,
    Fmi2Type,
    Fmi2String,
    Fmi2String,
    *const Fmi2CallbackFunctions,
    Fmi2Boolean,
    Fmi2Boolean,
) -> Fmi2Component;
pub type fmi2FreeInstanceTYPE = unsafe extern "C" fn(Fmi2Component);
/// `(c, toleranceDefined, tolerance, startTime [s], stopTimeDefined, stopTime [s])`.
pub type fmi2SetupExperimentTYPE = unsafe extern "C" fn(
    Fmi2Component,
    Fmi2Boolean,
    Fmi2Real,
    Fmi2Real,
    Fmi2Boolean,
    Fmi2Real,
) -> Fmi2Status;
/// Enter/ExitInitializationMode, Terminate, Reset, CancelStep: the component alone.
pub type fmi2ComponentOnlyTYPE = unsafe extern "C" fn(Fmi2Component) -> Fmi2Status;
pub type fmi2EnterInitializationModeTYPE = fmi2ComponentOnlyTYPE;
pub type fmi2ExitInitializationModeTYPE = fmi2ComponentOnlyTYPE;
pub type fmi2TerminateTYPE = fmi2ComponentOnlyTYPE;
pub type fmi2ResetTYPE = fmi2ComponentOnlyTYPE;
pub type fmi2CancelStepTYPE = fmi2ComponentOnlyTYPE;
/// fmi2GetReal … fmi2GetString with the value type `T`.
pub type fmi2GetValuesTYPE<T> =
    unsafe extern "C" fn(Fmi2Component, Vr, usize, *mut T) -> Fmi2Status;
/// fmi2SetReal … fmi2SetString with the value type `T`.
pub type fmi2SetValuesTYPE<T> =
    unsafe extern "C" fn(Fmi2Component, Vr, usize, *const T) -> Fmi2Status;
pub type fmi2GetRealTYPE = fmi2GetValuesTYPE<Fmi2Real>;
pub type fmi2GetIntegerTYPE = fmi2GetValuesTYPE<Fmi2Integer>;
pub type fmi2GetBooleanTYPE = fmi2GetValuesTYPE<Fmi2Boolean>;
pub type fmi2GetStringTYPE = fmi2GetValuesTYPE<Fmi2String>;
pub type fmi2SetRealTYPE = fmi2SetValuesTYPE<Fmi2Real>;
pub type fmi2SetIntegerTYPE = fmi2SetValuesTYPE<Fmi2Integer>;
pub type fmi2SetBooleanTYPE = fmi2SetValuesTYPE<Fmi2Boolean>;
pub type fmi2SetStringTYPE = fmi2SetValuesTYPE<Fmi2String>;
pub type fmi2GetFMUstateTYPE = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> Fmi2Status;
pub type fmi2SetFMUstateTYPE = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState) -> Fmi2Status;
pub type fmi2FreeFMUstateTYPE = fmi2GetFMUstateTYPE;
pub type fmi2SerializedFMUstateSizeTYPE =
    unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut usize) -> Fmi2Status;
pub type fmi2SerializeFMUstateTYPE =
    unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut Fmi2Byte, usize) -> Fmi2Status;
pub type fmi2DeSerializeFMUstateTYPE =
    unsafe extern "C" fn(Fmi2Component, *const Fmi2Byte, usize, *mut Fmi2FmuState) -> Fmi2Status;
pub type fmi2GetDirectionalDerivativeTYPE = unsafe extern "C" fn(
    Fmi2Component,
    Vr,
    usize,
    Vr,
    usize,
    *const Fmi2Real,
    *mut Fmi2Real,
) -> Fmi2Status;
pub type fmi2SetRealInputDerivativesTYPE = unsafe extern "C" fn(
    Fmi2Component,
    Vr,
    usize,
    *const Fmi2Integer,
    *const Fmi2Real,
) -> Fmi2Status;
pub type fmi2GetRealOutputDerivativesTYPE =
    unsafe extern "C" fn(Fmi2Component, Vr, usize, *const Fmi2Integer, *mut Fmi2Real) -> Fmi2Status;
/// `(c, currentCommunicationPoint [s], communicationStepSize [s], noSetFMUStatePriorToCurrentPoint)`.
pub type fmi2DoStepTYPE =
    unsafe extern "C" fn(Fmi2Component, Fmi2Real, Fmi2Real, Fmi2Boolean) -> Fmi2Status;
/// fmi2GetStatus … fmi2GetStringStatus with the value type `T`.
pub type fmi2GetStatusValueTYPE<T> =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut T) -> Fmi2Status;
pub type fmi2GetStatusTYPE = fmi2GetStatusValueTYPE<Fmi2Status>;
pub type fmi2GetRealStatusTYPE = fmi2GetStatusValueTYPE<Fmi2Real>;
pub type fmi2GetIntegerStatusTYPE = fmi2GetStatusValueTYPE<Fmi2Integer>;
pub type fmi2GetBooleanStatusTYPE = fmi2GetStatusValueTYPE<Fmi2Boolean>;
pub type fmi2GetStringStatusTYPE = fmi2GetStatusValueTYPE<Fmi2String>;
