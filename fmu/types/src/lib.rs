#![doc = include_str!("../README.md")]

use std::ffi::{c_char, c_int, c_uint, c_void};

mod functions2;
mod functions3;
pub use functions2::*;

pub type Fmi2Component = *mut c_void;
pub type Fmi2ComponentEnvironment = *mut c_void;
pub type Fmi2FmuState = *mut c_void;
pub type Fmi2ValueReference = c_uint;
pub type Fmi2Real = f64;
pub type Fmi2Integer = c_int;
pub type Fmi2Boolean = c_int;
pub type Fmi2Char = c_char;
pub type Fmi2String = *const c_char;
pub type Fmi2Byte = c_char;
pub type Fmi2Status = c_int;
pub type Fmi2Type = c_int;
pub type Fmi2StatusKind = c_int;

pub const FMI2_TRUE: Fmi2Boolean = 1;
pub const FMI2_FALSE: Fmi2Boolean = 0;

/// `fmi2Status` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

impl Status {
    /// The status of a raw `fmi2Status`, `None` for a value outside the enumeration.
    pub fn from_raw(raw: Fmi2Status) -> Option<Status> {
        Some(match raw {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            _ => return None,
        })
    }
    /// The standard's name of the value (`fmi2OK`, …).
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }
}

/// `fmi2Type`: model exchange or co-simulation.
pub const FMI2_MODEL_EXCHANGE: Fmi2Type = 0;
pub const FMI2_CO_SIMULATION: Fmi2Type = 1;

/// `fmi2StatusKind` values.
pub const FMI2_DO_STEP_STATUS: Fmi2StatusKind = 0;
pub const FMI2_PENDING_STATUS: Fmi2StatusKind = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: Fmi2StatusKind = 2;
pub const FMI2_TERMINATED: Fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: variadic; GearMesh always calls it with the format `"%s"`.
pub type Fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        Fmi2ComponentEnvironment,
        Fmi2String,
        Fmi2Status,
        Fmi2String,
        Fmi2String,
        ...
    ),
>;
pub type Fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
pub type Fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
pub type Fmi2StepFinished = Option<unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2Status)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct Fmi2CallbackFunctions {
    pub logger: Fmi2CallbackLogger,
    pub allocate_memory: Fmi2CallbackAllocateMemory,
    pub free_memory: Fmi2CallbackFreeMemory,
    pub step_finished: Fmi2StepFinished,
    pub component_environment: Fmi2ComponentEnvironment,
}

/// The C types of the FMI 3.0 API that differ from FMI 2.0's (fmi3PlatformTypes.h,
/// fmi3FunctionTypes.h), declared once for the exporter and the importer. Status codes are
/// FMI 2.0's (fmi3OK = 0 … fmi3Fatal = 4).
pub mod fmi3 {
    use std::ffi::{c_char, c_int, c_void};

    pub type Fmi3Instance = *mut c_void;
    pub type Fmi3InstanceEnvironment = *mut c_void;
    pub type Fmi3FmuState = *mut c_void;
    pub type Fmi3ValueReference = u32;
    /// C `bool`, taken as its byte (0 false, anything else true), so that a byte the other
    /// side passes is never read as a Rust `bool` it may not be.
    pub type Fmi3Boolean = u8;
    pub type Fmi3String = *const c_char;
    pub type Fmi3Status = c_int;
    /// `fmi3LogMessageCallback` (not variadic).
    pub type LogMessage =
        unsafe extern "C" fn(Fmi3InstanceEnvironment, Fmi3Status, Fmi3String, Fmi3String);
    /// `fmi3IntermediateUpdateCallback`.
    pub type IntermediateUpdate = unsafe extern "C" fn(
        Fmi3InstanceEnvironment,
        f64,
        Fmi3Boolean,
        Fmi3Boolean,
        Fmi3Boolean,
        Fmi3Boolean,
        *mut Fmi3Boolean,
        *mut f64,
    );
    pub type Fmi3LogMessageCallback = Option<LogMessage>;
    pub type Fmi3IntermediateUpdateCallback = Option<IntermediateUpdate>;

    pub use crate::functions3::*;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statuses_read_back_from_their_raw_values() {
        for s in [
            Status::Ok,
            Status::Warning,
            Status::Discard,
            Status::Error,
            Status::Fatal,
            Status::Pending,
        ] {
            assert_eq!(Status::from_raw(s as Fmi2Status), Some(s));
        }
        assert_eq!(Status::from_raw(6), None);
        assert_eq!(Status::Ok.name(), "fmi2OK");
    }
}
