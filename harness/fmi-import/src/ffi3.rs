//! The FMI 3.0 C interface of a co-simulation FMU, with the C types and function types of
//! `fmi2-types::fmi3` (shared with the exporter): the function-pointer table resolved once per
//! loaded binary.
//!
//! Types: `fmi3Boolean` is C `bool`; passed by value it is Rust `bool` (same ABI); in arrays and
//! behind out-pointers it is a byte [`Fmi3Boolean`] (0 or 1), so that a value the FMU writes is
//! never read as a Rust `bool`. `fmi3Status` is a C enum (an `int`) 0..=4.

use fmi2_types::fmi3::*;
pub use fmi2_types::fmi3::{
    Fmi3Boolean, Fmi3FmuState, Fmi3Instance, Fmi3Status, Fmi3ValueReference,
};

use crate::symbols::function_table;

function_table! {
    /// The FMI 3.0 common and co-simulation functions this importer calls.
    Functions3 {
        get_version: fmi3GetVersionTYPE = "fmi3GetVersion",
        set_debug_logging: fmi3SetDebugLoggingTYPE = "fmi3SetDebugLogging",
        instantiate_co_simulation: fmi3InstantiateCoSimulationTYPE = "fmi3InstantiateCoSimulation",
        free_instance: fmi3FreeInstanceTYPE = "fmi3FreeInstance",
        enter_initialization_mode: fmi3EnterInitializationModeTYPE = "fmi3EnterInitializationMode",
        exit_initialization_mode: fmi3ExitInitializationModeTYPE = "fmi3ExitInitializationMode",
        terminate: fmi3TerminateTYPE = "fmi3Terminate",
        reset: fmi3ResetTYPE = "fmi3Reset",
        get_float32: fmi3GetFloat32TYPE = "fmi3GetFloat32",
        get_float64: fmi3GetFloat64TYPE = "fmi3GetFloat64",
        get_int8: fmi3GetInt8TYPE = "fmi3GetInt8",
        get_uint8: fmi3GetUInt8TYPE = "fmi3GetUInt8",
        get_int16: fmi3GetInt16TYPE = "fmi3GetInt16",
        get_uint16: fmi3GetUInt16TYPE = "fmi3GetUInt16",
        get_int32: fmi3GetInt32TYPE = "fmi3GetInt32",
        get_uint32: fmi3GetUInt32TYPE = "fmi3GetUInt32",
        get_int64: fmi3GetInt64TYPE = "fmi3GetInt64",
        get_uint64: fmi3GetUInt64TYPE = "fmi3GetUInt64",
        get_boolean: fmi3GetBooleanTYPE = "fmi3GetBoolean",
        get_string: fmi3GetStringTYPE = "fmi3GetString",
        set_float32: fmi3SetFloat32TYPE = "fmi3SetFloat32",
        set_float64: fmi3SetFloat64TYPE = "fmi3SetFloat64",
        set_int8: fmi3SetInt8TYPE = "fmi3SetInt8",
        set_uint8: fmi3SetUInt8TYPE = "fmi3SetUInt8",
        set_int16: fmi3SetInt16TYPE = "fmi3SetInt16",
        set_uint16: fmi3SetUInt16TYPE = "fmi3SetUInt16",
        set_int32: fmi3SetInt32TYPE = "fmi3SetInt32",
        set_uint32: fmi3SetUInt32TYPE = "fmi3SetUInt32",
        set_int64: fmi3SetInt64TYPE = "fmi3SetInt64",
        set_uint64: fmi3SetUInt64TYPE = "fmi3SetUInt64",
        set_boolean: fmi3SetBooleanTYPE = "fmi3SetBoolean",
        set_string: fmi3SetStringTYPE = "fmi3SetString",
        enter_configuration_mode: fmi3EnterConfigurationModeTYPE = "fmi3EnterConfigurationMode",
        exit_configuration_mode: fmi3ExitConfigurationModeTYPE = "fmi3ExitConfigurationMode",
        get_fmu_state: fmi3GetFMUStateTYPE = "fmi3GetFMUState",
        set_fmu_state: fmi3SetFMUStateTYPE = "fmi3SetFMUState",
        free_fmu_state: fmi3FreeFMUStateTYPE = "fmi3FreeFMUState",
        serialized_fmu_state_size: fmi3SerializedFMUStateSizeTYPE = "fmi3SerializedFMUStateSize",
        serialize_fmu_state: fmi3SerializeFMUStateTYPE = "fmi3SerializeFMUState",
        deserialize_fmu_state: fmi3DeserializeFMUStateTYPE = "fmi3DeserializeFMUState",
        do_step: fmi3DoStepTYPE = "fmi3DoStep",
    }
}
