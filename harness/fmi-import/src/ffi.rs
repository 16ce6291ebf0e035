//! The FMI 2.0 C interface, with the C types and function types of `fmi2-types` (shared with
//! the exporter), and the table of function pointers resolved once per loaded binary.

use std::ffi::c_void;

use fmi2_types::*;
pub use fmi2_types::{Fmi2Status, Fmi2String, FMI2_FALSE};

use crate::symbols::function_table;

pub type Component = fmi2_types::Fmi2Component;
pub type ComponentEnvironment = fmi2_types::Fmi2ComponentEnvironment;
pub type FmuStatePtr = fmi2_types::Fmi2FmuState;
pub type ValueReference = fmi2_types::Fmi2ValueReference;
/// fmi2Type::fmi2CoSimulation.
pub const FMI2_COSIMULATION: Fmi2Type = fmi2_types::FMI2_CO_SIMULATION;
/// `fmi2CallbackFunctions`; its logger is defined in csrc/logger.c (stable Rust can name a
/// C-variadic function type but not define one).
pub type CallbackFunctions = fmi2_types::Fmi2CallbackFunctions;

unsafe extern "C" {
    /// The logger of csrc/logger.c.
    pub fn fmi_import_logger(
        env: ComponentEnvironment,
        instance_name: Fmi2String,
        status: Fmi2Status,
        category: Fmi2String,
        message: Fmi2String,
        ...
    );
    pub fn calloc(nobj: usize, size: usize) -> *mut c_void;
    pub fn free(ptr: *mut c_void);
}

function_table! {
    /// Every FMI 2.0 common and co-simulation function, resolved once when the binary is
    /// loaded. Valid as long as the `Library` it came from is loaded (both live in `fmu::Inner`).
    Functions {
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
}
