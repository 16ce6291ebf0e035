//! The FMI 2.0 C interface, with the C types of `fmi2-types` (shared with the exporter), and the
//! table of function pointers resolved once per loaded binary.

use std::ffi::{c_char, c_int, c_void};
use std::path::Path;

pub use fmi2_types::{
    Fmi2Boolean, Fmi2Byte, Fmi2Integer, Fmi2Real, Fmi2Status, Fmi2String, FMI2_FALSE,
    FMI2_LAST_SUCCESSFUL_TIME, FMI2_TERMINATED,
};

use crate::Error;

pub type Component = fmi2_types::Fmi2Component;
pub type ComponentEnvironment = fmi2_types::Fmi2ComponentEnvironment;
pub type FmuStatePtr = fmi2_types::Fmi2FmuState;
pub type ValueReference = fmi2_types::Fmi2ValueReference;
/// fmi2Type::fmi2CoSimulation.
pub const FMI2_COSIMULATION: c_int = fmi2_types::FMI2_CO_SIMULATION;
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

type SetDebugLogging =
    unsafe extern "C" fn(Component, Fmi2Boolean, usize, *const Fmi2String) -> Fmi2Status;
type Instantiate = unsafe extern "C" fn(
    Fmi2String,
    c_int,
    Fmi2String,
    Fmi2String,
    *const CallbackFunctions,
    Fmi2Boolean,
    Fmi2Boolean,
) -> Component;
type SetupExperiment =
    unsafe extern "C" fn(Component, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> Fmi2Status;
type ComponentOnly = unsafe extern "C" fn(Component) -> Fmi2Status;
type GetValues<T> =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *mut T) -> Fmi2Status;
type SetValues<T> =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *const T) -> Fmi2Status;
type Derivatives<T> = unsafe extern "C" fn(
    Component,
    *const ValueReference,
    usize,
    *const Fmi2Integer,
    T,
) -> Fmi2Status;
type StatusQuery<T> = unsafe extern "C" fn(Component, c_int, *mut T) -> Fmi2Status;

/// Every FMI 2.0 common and co-simulation function, resolved once when the binary is loaded.
/// Valid as long as the `Library` it came from is loaded (both live in `fmu::Inner`).
#[derive(Clone, Copy)]
pub struct Functions {
    pub get_types_platform: unsafe extern "C" fn() -> *const c_char,
    pub get_version: unsafe extern "C" fn() -> *const c_char,
    pub set_debug_logging: SetDebugLogging,
    pub instantiate: Instantiate,
    pub free_instance: unsafe extern "C" fn(Component),
    pub setup_experiment: SetupExperiment,
    pub enter_initialization_mode: ComponentOnly,
    pub exit_initialization_mode: ComponentOnly,
    pub terminate: ComponentOnly,
    pub reset: ComponentOnly,
    pub get_real: GetValues<Fmi2Real>,
    pub get_integer: GetValues<Fmi2Integer>,
    pub get_boolean: GetValues<Fmi2Boolean>,
    pub get_string: GetValues<Fmi2String>,
    pub set_real: SetValues<Fmi2Real>,
    pub set_integer: SetValues<Fmi2Integer>,
    pub set_boolean: SetValues<Fmi2Boolean>,
    pub set_string: SetValues<Fmi2String>,
    pub get_fmu_state: unsafe extern "C" fn(Component, *mut FmuStatePtr) -> Fmi2Status,
    pub set_fmu_state: unsafe extern "C" fn(Component, FmuStatePtr) -> Fmi2Status,
    pub free_fmu_state: unsafe extern "C" fn(Component, *mut FmuStatePtr) -> Fmi2Status,
    pub serialized_fmu_state_size:
        unsafe extern "C" fn(Component, FmuStatePtr, *mut usize) -> Fmi2Status,
    pub serialize_fmu_state:
        unsafe extern "C" fn(Component, FmuStatePtr, *mut Fmi2Byte, usize) -> Fmi2Status,
    pub de_serialize_fmu_state:
        unsafe extern "C" fn(Component, *const Fmi2Byte, usize, *mut FmuStatePtr) -> Fmi2Status,
    pub get_directional_derivative: unsafe extern "C" fn(
        Component,
        *const ValueReference,
        usize,
        *const ValueReference,
        usize,
        *const Fmi2Real,
        *mut Fmi2Real,
    ) -> Fmi2Status,
    pub set_real_input_derivatives: Derivatives<*const Fmi2Real>,
    pub get_real_output_derivatives: Derivatives<*mut Fmi2Real>,
    pub do_step: unsafe extern "C" fn(Component, f64, f64, Fmi2Boolean) -> Fmi2Status,
    pub cancel_step: ComponentOnly,
    pub get_status: StatusQuery<Fmi2Status>,
    pub get_real_status: StatusQuery<Fmi2Real>,
    pub get_integer_status: StatusQuery<Fmi2Integer>,
    pub get_boolean_status: StatusQuery<Fmi2Boolean>,
    pub get_string_status: StatusQuery<Fmi2String>,
}

impl Functions {
    /// Resolves all 34 functions; the first one missing is named in the error.
    pub fn resolve(lib: &libloading::Library, path: &Path) -> Result<Self, Error> {
        fn sym<T: Copy>(
            lib: &libloading::Library,
            path: &Path,
            name: &'static str,
        ) -> Result<T, Error> {
            // SAFETY: each call site's `T` is the function-pointer type that the FMI 2.0 standard
            // (fmi2FunctionTypes.h) gives the symbol `name`; the pointer is only used while
            // `lib` stays loaded, which `fmu::Inner` guarantees by owning both.
            unsafe { lib.get::<T>(name.as_bytes()) }
                .map(|s| *s)
                .map_err(|source| Error::MissingSymbol {
                    library: path.to_path_buf(),
                    symbol: name,
                    source,
                })
        }
        Ok(Functions {
            get_types_platform: sym(lib, path, "fmi2GetTypesPlatform")?,
            get_version: sym(lib, path, "fmi2GetVersion")?,
            set_debug_logging: sym(lib, path, "fmi2SetDebugLogging")?,
            instantiate: sym(lib, path, "fmi2Instantiate")?,
            free_instance: sym(lib, path, "fmi2FreeInstance")?,
            setup_experiment: sym(lib, path, "fmi2SetupExperiment")?,
            enter_initialization_mode: sym(lib, path, "fmi2EnterInitializationMode")?,
            exit_initialization_mode: sym(lib, path, "fmi2ExitInitializationMode")?,
            terminate: sym(lib, path, "fmi2Terminate")?,
            reset: sym(lib, path, "fmi2Reset")?,
            get_real: sym(lib, path, "fmi2GetReal")?,
            get_integer: sym(lib, path, "fmi2GetInteger")?,
            get_boolean: sym(lib, path, "fmi2GetBoolean")?,
            get_string: sym(lib, path, "fmi2GetString")?,
            set_real: sym(lib, path, "fmi2SetReal")?,
            set_integer: sym(lib, path, "fmi2SetInteger")?,
            set_boolean: sym(lib, path, "fmi2SetBoolean")?,
            set_string: sym(lib, path, "fmi2SetString")?,
            get_fmu_state: sym(lib, path, "fmi2GetFMUstate")?,
            set_fmu_state: sym(lib, path, "fmi2SetFMUstate")?,
            free_fmu_state: sym(lib, path, "fmi2FreeFMUstate")?,
            serialized_fmu_state_size: sym(lib, path, "fmi2SerializedFMUstateSize")?,
            serialize_fmu_state: sym(lib, path, "fmi2SerializeFMUstate")?,
            de_serialize_fmu_state: sym(lib, path, "fmi2DeSerializeFMUstate")?,
            get_directional_derivative: sym(lib, path, "fmi2GetDirectionalDerivative")?,
            set_real_input_derivatives: sym(lib, path, "fmi2SetRealInputDerivatives")?,
            get_real_output_derivatives: sym(lib, path, "fmi2GetRealOutputDerivatives")?,
            do_step: sym(lib, path, "fmi2DoStep")?,
            cancel_step: sym(lib, path, "fmi2CancelStep")?,
            get_status: sym(lib, path, "fmi2GetStatus")?,
            get_real_status: sym(lib, path, "fmi2GetRealStatus")?,
            get_integer_status: sym(lib, path, "fmi2GetIntegerStatus")?,
            get_boolean_status: sym(lib, path, "fmi2GetBooleanStatus")?,
            get_string_status: sym(lib, path, "fmi2GetStringStatus")?,
        })
    }
}
