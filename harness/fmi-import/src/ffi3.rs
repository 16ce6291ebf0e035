//! The FMI 3.0 C interface of a co-simulation FMU (fmi3FunctionTypes.h, fmi3PlatformTypes.h):
//! the function-pointer table resolved once per loaded binary.
//!
//! Types: `fmi3Boolean` is C `bool`; passed by value it is Rust `bool` (same ABI); in arrays and
//! behind out-pointers it is a byte [`Fmi3Boolean`] (0 or 1), so that a value the FMU writes is
//! never read as a Rust `bool`. `fmi3Status` is a C enum (an `int`) 0..=4.

use std::ffi::c_char;
use std::path::Path;

use crate::Error;

pub use fmi2_types::fmi3::{
    Fmi3Boolean, Fmi3FmuState, Fmi3Instance, Fmi3InstanceEnvironment, Fmi3Status, Fmi3String,
    Fmi3ValueReference, IntermediateUpdate, LogMessage,
};

type InstantiateCoSimulation = unsafe extern "C" fn(
    Fmi3String,
    Fmi3String,
    Fmi3String,
    bool,
    bool,
    bool,
    bool,
    *const Fmi3ValueReference,
    usize,
    Fmi3InstanceEnvironment,
    Option<LogMessage>,
    Option<IntermediateUpdate>,
) -> Fmi3Instance;
type InstanceOnly = unsafe extern "C" fn(Fmi3Instance) -> Fmi3Status;
pub type GetValues<T> = unsafe extern "C" fn(
    Fmi3Instance,
    *const Fmi3ValueReference,
    usize,
    *mut T,
    usize,
) -> Fmi3Status;
pub type SetValues<T> = unsafe extern "C" fn(
    Fmi3Instance,
    *const Fmi3ValueReference,
    usize,
    *const T,
    usize,
) -> Fmi3Status;

/// The FMI 3.0 common and co-simulation functions this importer calls.
#[derive(Clone, Copy)]
pub struct Functions3 {
    pub get_version: unsafe extern "C" fn() -> *const c_char,
    pub set_debug_logging:
        unsafe extern "C" fn(Fmi3Instance, bool, usize, *const Fmi3String) -> Fmi3Status,
    pub instantiate_co_simulation: InstantiateCoSimulation,
    pub free_instance: unsafe extern "C" fn(Fmi3Instance),
    pub enter_initialization_mode:
        unsafe extern "C" fn(Fmi3Instance, bool, f64, f64, bool, f64) -> Fmi3Status,
    pub exit_initialization_mode: InstanceOnly,
    pub terminate: InstanceOnly,
    pub reset: InstanceOnly,
    pub get_float32: GetValues<f32>,
    pub get_float64: GetValues<f64>,
    pub get_int8: GetValues<i8>,
    pub get_uint8: GetValues<u8>,
    pub get_int16: GetValues<i16>,
    pub get_uint16: GetValues<u16>,
    pub get_int32: GetValues<i32>,
    pub get_uint32: GetValues<u32>,
    pub get_int64: GetValues<i64>,
    pub get_uint64: GetValues<u64>,
    pub get_boolean: GetValues<Fmi3Boolean>,
    pub get_string: GetValues<Fmi3String>,
    pub set_float32: SetValues<f32>,
    pub set_float64: SetValues<f64>,
    pub set_int8: SetValues<i8>,
    pub set_uint8: SetValues<u8>,
    pub set_int16: SetValues<i16>,
    pub set_uint16: SetValues<u16>,
    pub set_int32: SetValues<i32>,
    pub set_uint32: SetValues<u32>,
    pub set_int64: SetValues<i64>,
    pub set_uint64: SetValues<u64>,
    pub set_boolean: SetValues<Fmi3Boolean>,
    pub set_string: SetValues<Fmi3String>,
    pub enter_configuration_mode: InstanceOnly,
    pub exit_configuration_mode: InstanceOnly,
    pub get_fmu_state: unsafe extern "C" fn(Fmi3Instance, *mut Fmi3FmuState) -> Fmi3Status,
    pub set_fmu_state: unsafe extern "C" fn(Fmi3Instance, Fmi3FmuState) -> Fmi3Status,
    pub free_fmu_state: unsafe extern "C" fn(Fmi3Instance, *mut Fmi3FmuState) -> Fmi3Status,
    pub serialized_fmu_state_size:
        unsafe extern "C" fn(Fmi3Instance, Fmi3FmuState, *mut usize) -> Fmi3Status,
    pub serialize_fmu_state:
        unsafe extern "C" fn(Fmi3Instance, Fmi3FmuState, *mut u8, usize) -> Fmi3Status,
    pub deserialize_fmu_state:
        unsafe extern "C" fn(Fmi3Instance, *const u8, usize, *mut Fmi3FmuState) -> Fmi3Status,
    pub do_step: unsafe extern "C" fn(
        Fmi3Instance,
        f64,
        f64,
        bool,
        *mut Fmi3Boolean,
        *mut Fmi3Boolean,
        *mut Fmi3Boolean,
        *mut f64,
    ) -> Fmi3Status,
}

impl Functions3 {
    /// Resolves every function; the first one missing is named in the error.
    pub fn resolve(lib: &libloading::Library, path: &Path) -> Result<Self, Error> {
        fn sym<T: Copy>(
            lib: &libloading::Library,
            path: &Path,
            name: &'static str,
        ) -> Result<T, Error> {
            // SAFETY: each call site's `T` is the function-pointer type that FMI 3.0
            // (fmi3FunctionTypes.h) gives the symbol `name`; the pointer is only used while
            // `lib` stays loaded, which `fmu::Inner` guarantees by owning both.
            unsafe { lib.get::<T>(name.as_bytes()) }
                .map(|s| *s)
                .map_err(|source| Error::MissingSymbol {
                    library: path.to_path_buf(),
                    symbol: name,
                    source,
                })
        }
        Ok(Functions3 {
            get_version: sym(lib, path, "fmi3GetVersion")?,
            set_debug_logging: sym(lib, path, "fmi3SetDebugLogging")?,
            instantiate_co_simulation: sym(lib, path, "fmi3InstantiateCoSimulation")?,
            free_instance: sym(lib, path, "fmi3FreeInstance")?,
            enter_initialization_mode: sym(lib, path, "fmi3EnterInitializationMode")?,
            exit_initialization_mode: sym(lib, path, "fmi3ExitInitializationMode")?,
            terminate: sym(lib, path, "fmi3Terminate")?,
            reset: sym(lib, path, "fmi3Reset")?,
            get_float32: sym(lib, path, "fmi3GetFloat32")?,
            get_float64: sym(lib, path, "fmi3GetFloat64")?,
            get_int8: sym(lib, path, "fmi3GetInt8")?,
            get_uint8: sym(lib, path, "fmi3GetUInt8")?,
            get_int16: sym(lib, path, "fmi3GetInt16")?,
            get_uint16: sym(lib, path, "fmi3GetUInt16")?,
            get_int32: sym(lib, path, "fmi3GetInt32")?,
            get_uint32: sym(lib, path, "fmi3GetUInt32")?,
            get_int64: sym(lib, path, "fmi3GetInt64")?,
            get_uint64: sym(lib, path, "fmi3GetUInt64")?,
            get_boolean: sym(lib, path, "fmi3GetBoolean")?,
            get_string: sym(lib, path, "fmi3GetString")?,
            set_float32: sym(lib, path, "fmi3SetFloat32")?,
            set_float64: sym(lib, path, "fmi3SetFloat64")?,
            set_int8: sym(lib, path, "fmi3SetInt8")?,
            set_uint8: sym(lib, path, "fmi3SetUInt8")?,
            set_int16: sym(lib, path, "fmi3SetInt16")?,
            set_uint16: sym(lib, path, "fmi3SetUInt16")?,
            set_int32: sym(lib, path, "fmi3SetInt32")?,
            set_uint32: sym(lib, path, "fmi3SetUInt32")?,
            set_int64: sym(lib, path, "fmi3SetInt64")?,
            set_uint64: sym(lib, path, "fmi3SetUInt64")?,
            set_boolean: sym(lib, path, "fmi3SetBoolean")?,
            set_string: sym(lib, path, "fmi3SetString")?,
            enter_configuration_mode: sym(lib, path, "fmi3EnterConfigurationMode")?,
            exit_configuration_mode: sym(lib, path, "fmi3ExitConfigurationMode")?,
            get_fmu_state: sym(lib, path, "fmi3GetFMUState")?,
            set_fmu_state: sym(lib, path, "fmi3SetFMUState")?,
            free_fmu_state: sym(lib, path, "fmi3FreeFMUState")?,
            serialized_fmu_state_size: sym(lib, path, "fmi3SerializedFMUStateSize")?,
            serialize_fmu_state: sym(lib, path, "fmi3SerializeFMUState")?,
            deserialize_fmu_state: sym(lib, path, "fmi3DeserializeFMUState")?,
            do_step: sym(lib, path, "fmi3DoStep")?,
        })
    }
}
