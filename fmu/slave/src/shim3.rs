//! The FMI 3.0 `extern "C"` boundary, over the same [`Instance`] as FMI 2.0's: null checks,
//! pointer-to-slice conversion with checked counts, panic catching (all from [`crate::shim`]).
//! [`export_fmi3!`](crate::export_fmi3) instantiates these under the FMI 3.0 names; the FMU
//! state functions have the same C signatures in both versions and are shared.

use std::ffi::c_char;

use crate::ffi::fmi3::*;
use crate::log::Logger;
use crate::shim::{
    checked_count, debug_logging, guarded, refuse, slice, slice_mut, string, with_instance, write,
};
use crate::{FmiError, Instance, Model};

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// FMI 3.0 contract of fmi3InstantiateCoSimulation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: Fmi3String,
    token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    _early_return_allowed: Fmi3Boolean,
    _required_intermediate: *const Fmi3ValueReference,
    n_required_intermediate: usize,
    environment: Fmi3InstanceEnvironment,
    log_message: Fmi3LogMessageCallback,
    _intermediate_update: Fmi3IntermediateUpdateCallback,
) -> Fmi3Instance {
    let logger = Logger::Fmi3 {
        environment,
        log_message,
    };
    let result = guarded(|| {
        // SAFETY: the importer passes NUL-terminated strings or null.
        let name = unsafe { string(instance_name) };
        let fail = |message: String| {
            refuse::<M>(
                &logger,
                name.as_deref(),
                "fmi3InstantiateCoSimulation",
                &message,
            )
        };
        let Some(name) = name.clone() else {
            return fail("instanceName is a null pointer".into());
        };
        if event_mode_used != 0 {
            return fail(
                "eventModeUsed = true, but the FMU declares hasEventMode=\"false\"".into(),
            );
        }
        if n_required_intermediate > 0 {
            return fail(format!(
                "{n_required_intermediate} required intermediate variables, but the FMU declares providesIntermediateUpdate=\"false\""
            ));
        }
        let expected = model_description::guid_of(&M::TABLE);
        // SAFETY: as above.
        match unsafe { string(token) } {
            Some(g) if g == expected => {}
            Some(g) => return fail(format!(
                "instantiationToken {g} does not match this binary's {expected}: modelDescription.xml and the binary come from different builds"
            )),
            None => return fail("instantiationToken is a null pointer".into()),
        }
        let instance = Instance::<M>::new(&name, logger, logging_on != 0);
        Box::into_raw(Box::new(instance)) as Fmi3Instance
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// Model exchange and scheduled execution: not provided; logs why and returns null.
///
/// # Safety
/// FMI 3.0 contract (strings NUL-terminated or null).
pub unsafe fn instantiate_other<M: Model>(
    instance_name: Fmi3String,
    environment: Fmi3InstanceEnvironment,
    log_message: Fmi3LogMessageCallback,
    function: &'static str,
) -> Fmi3Instance {
    let logger = Logger::Fmi3 {
        environment,
        log_message,
    };
    guarded(|| {
        // SAFETY: by the contract above.
        let name = unsafe { string(instance_name) };
        refuse::<M>(
            &logger,
            name.as_deref(),
            function,
            "this is a co-simulation FMU only",
        )
    })
    .unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// FMI 3.0 contract of fmi3SetDebugLogging.
pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi3Instance,
    on: Fmi3Boolean,
    n: usize,
    categories: *const Fmi3String,
) -> Fmi3Status {
    // SAFETY: FMI contract.
    unsafe { debug_logging::<M>(c, "fmi3SetDebugLogging", on != 0, n, categories) }
}

/// # Safety
/// FMI 3.0 contract.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: Fmi3Instance,
    _tolerance_defined: Fmi3Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi3Boolean,
    stop_time: f64,
) -> Fmi3Status {
    let stop = (stop_time_defined != 0).then_some(stop_time);
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, "fmi3EnterInitializationMode", |i| {
            i.enter_initialization_mode3(start_time, stop)
        })
    }
}

/// # Safety
/// FMI 3.0 contract.
pub unsafe fn enter_configuration_mode<M: Model>(c: Fmi3Instance) -> Fmi3Status {
    const F: &str = "fmi3EnterConfigurationMode";
    // SAFETY: FMI contract.
    unsafe { with_instance::<M>(c, F, Instance::enter_configuration_mode) }
}

/// # Safety
/// FMI 3.0 contract.
pub unsafe fn exit_configuration_mode<M: Model>(c: Fmi3Instance) -> Fmi3Status {
    const F: &str = "fmi3ExitConfigurationMode";
    // SAFETY: FMI contract.
    unsafe { with_instance::<M>(c, F, Instance::exit_configuration_mode) }
}

/// fmi3Get* (`get`: into `*mut` values) or fmi3Set* (`set`: from `*const` values) of a type
/// the FMU has variables of, through `Instance::$method`.
macro_rules! values3 {
    (get $name:ident, $fmi:literal, $ty:ty, $method:ident) => {
        values3!(@ $name, $fmi, *mut $ty, slice_mut, $method);
    };
    (set $name:ident, $fmi:literal, $ty:ty, $method:ident) => {
        values3!(@ $name, $fmi, *const $ty, slice, $method);
    };
    (@ $name:ident, $fmi:literal, $ptr:ty, $slice:ident, $method:ident) => {
        /// # Safety
        /// FMI 3.0 contract: `nvr` value references, `n_values` values.
        pub unsafe fn $name<M: Model>(
            c: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            values: $ptr,
            n_values: usize,
        ) -> Fmi3Status {
            // SAFETY: FMI contract: arrays of nvr and n_values elements.
            unsafe {
                with_instance::<M>(c, $fmi, |inst| {
                    let vrs = slice(vr, checked_count::<M>(nvr, $fmi)?, $fmi, "valueReferences")?;
                    let values =
                        $slice(values, checked_count::<M>(n_values, $fmi)?, $fmi, "values")?;
                    inst.$method(vrs, values)
                })
            }
        }
    };
}

values3!(get get_float64, "fmi3GetFloat64", f64, get_float64);
values3!(get get_int32, "fmi3GetInt32", i32, get_int32);
values3!(get get_uint64, "fmi3GetUInt64", u64, get_uint64);

values3!(set set_float64, "fmi3SetFloat64", f64, set_float64);
values3!(set set_int32, "fmi3SetInt32", i32, set_int32);
values3!(set set_uint64, "fmi3SetUInt64", u64, set_uint64);

/// # Safety
/// FMI 3.0 contract: `nvr` value references, `n_values` values (fmi3Boolean bytes).
pub unsafe fn get_boolean<M: Model>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut Fmi3Boolean,
    n_values: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetBoolean";
    // SAFETY: FMI contract: arrays of nvr and n_values elements.
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let vrs = slice(vr, checked_count::<M>(nvr, F)?, F, "valueReferences")?;
            let out = slice_mut(values, checked_count::<M>(n_values, F)?, F, "values")?;
            let mut tmp = vec![false; out.len()];
            inst.get_boolean3(vrs, &mut tmp)?;
            for (o, b) in out.iter_mut().zip(tmp) {
                *o = Fmi3Boolean::from(b);
            }
            Ok(())
        })
    }
}

/// # Safety
/// FMI 3.0 contract: `nvr` value references, `n_values` values (fmi3Boolean bytes: any
/// non-zero byte is true).
pub unsafe fn set_boolean<M: Model>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *const Fmi3Boolean,
    n_values: usize,
) -> Fmi3Status {
    const F: &str = "fmi3SetBoolean";
    // SAFETY: FMI contract: arrays of nvr and n_values elements.
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let vrs = slice(vr, checked_count::<M>(nvr, F)?, F, "valueReferences")?;
            let values: Vec<bool> = slice(values, checked_count::<M>(n_values, F)?, F, "values")?
                .iter()
                .map(|&b| b != 0)
                .collect();
            inst.set_boolean3(vrs, &values)
        })
    }
}

/// fmi3Get/Set of a type the FMU has no variable of (Float32, Int8, …, String, Binary, Clock):
/// no value reference is known.
///
/// # Safety
/// FMI 3.0 contract: `nvr` value references.
pub unsafe fn no_variables<M: Model>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    function: &'static str,
    expected: &'static str,
) -> Fmi3Status {
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, function, |_| {
            match slice(
                vr,
                checked_count::<M>(nvr, function)?,
                function,
                "valueReferences",
            )?
            .first()
            {
                None => Ok(()),
                Some(vr) => Err(FmiError::UnknownVr {
                    function,
                    vr: *vr,
                    expected,
                }),
            }
        })
    }
}

/// # Safety
/// FMI 3.0 contract of fmi3DoStep.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: Fmi3Instance,
    t: f64,
    h: f64,
    _no_set_prior: Fmi3Boolean,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut f64,
) -> Fmi3Status {
    const F: &str = "fmi3DoStep";
    // SAFETY: FMI contract: the four outputs point to writable values.
    unsafe {
        with_instance::<M>(c, F, |inst| {
            // A NULL output fails the call before the step, the FMU left where it was.
            for (null, argument) in [
                (event_handling_needed.is_null(), "eventHandlingNeeded"),
                (terminate_simulation.is_null(), "terminateSimulation"),
                (early_return.is_null(), "earlyReturn"),
                (last_successful_time.is_null(), "lastSuccessfulTime"),
            ] {
                if null {
                    return Err(FmiError::NullPointer {
                        function: F,
                        argument,
                    });
                }
            }
            let result = inst.do_step(t, h);
            // The flags and the time are written whatever the step's outcome: after a
            // discarded step lastSuccessfulTime says where the FMU stands.
            write(event_handling_needed, 0, F, "eventHandlingNeeded")?;
            write(terminate_simulation, 0, F, "terminateSimulation")?;
            write(early_return, 0, F, "earlyReturn")?;
            write(last_successful_time, inst.time(), F, "lastSuccessfulTime")?;
            result
        })
    }
}

pub use crate::shim::{NO_DIRECTIONAL, NO_MODEL_EXCHANGE, NO_OUTPUT_DERIVATIVES};
pub const NO_EVENT_MODE: &str = "the FMU declares hasEventMode=\"false\"";
pub const NO_CLOCKS: &str = "the FMU has no clocks";
pub const NO_DEPENDENCIES: &str =
    "the FMU declares no per-element dependencies (see ModelStructure)";
pub const NO_STEP_MODE_ENTRY: &str =
    "fmi3EnterStepMode leaves Event Mode, which this FMU does not have (hasEventMode=\"false\")";

#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi3_impl {
    ($m:ty) => {
        #[doc(hidden)]
        pub mod __fmi3_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use std::ffi::c_void;
            use $crate::ffi::fmi3::*;
            use $crate::shim3;
            use $crate::shim;
            type M = $m;
            type Vr = *const Fmi3ValueReference;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const std::ffi::c_char {
                shim3::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: Fmi3Instance,
                on: Fmi3Boolean,
                n: usize,
                cat: *const Fmi3String,
            ) -> Fmi3Status {
                unsafe { shim3::set_debug_logging::<M>(c, on, n, cat) }
            }
            $crate::__fmi3_instantiate_other!(fmi3InstantiateModelExchange());
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: Fmi3String,
                token: Fmi3String,
                res: Fmi3String,
                visible: Fmi3Boolean,
                logging: Fmi3Boolean,
                event_mode: Fmi3Boolean,
                early_return: Fmi3Boolean,
                required: Vr,
                n_required: usize,
                env: Fmi3InstanceEnvironment,
                log: Fmi3LogMessageCallback,
                update: Fmi3IntermediateUpdateCallback,
            ) -> Fmi3Instance {
                unsafe {
                    shim3::instantiate_co_simulation::<M>(
                        name, token, res, visible, logging, event_mode, early_return, required,
                        n_required, env, log, update,
                    )
                }
            }
            $crate::__fmi3_instantiate_other!(fmi3InstantiateScheduledExecution(
                _clock_update: *mut c_void,
                _lock: *mut c_void,
                _unlock: *mut c_void
            ));
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: Fmi3Instance) {
                unsafe { shim::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: Fmi3Instance,
                td: Fmi3Boolean,
                tol: f64,
                t0: f64,
                sd: Fmi3Boolean,
                t1: f64,
            ) -> Fmi3Status {
                unsafe { shim3::enter_initialization_mode::<M>(c, td, tol, t0, sd, t1) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: Fmi3Instance) -> Fmi3Status {
                unsafe { shim::exit_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(c: Fmi3Instance) -> Fmi3Status {
                unsafe { shim::terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(c: Fmi3Instance) -> Fmi3Status {
                unsafe { shim::reset::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: Fmi3Instance) -> Fmi3Status {
                unsafe { shim3::enter_configuration_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: Fmi3Instance) -> Fmi3Status {
                unsafe { shim3::exit_configuration_mode::<M>(c) }
            }

            $crate::__fmi3_values!(fmi3GetFloat64, fmi3SetFloat64, f64, get_float64, set_float64);
            $crate::__fmi3_values!(fmi3GetInt32, fmi3SetInt32, i32, get_int32, set_int32);
            $crate::__fmi3_values!(fmi3GetUInt64, fmi3SetUInt64, u64, get_uint64, set_uint64);
            $crate::__fmi3_values!(fmi3GetBoolean, fmi3SetBoolean, Fmi3Boolean, get_boolean, set_boolean);
            $crate::__fmi3_none!(fmi3GetFloat32, fmi3SetFloat32, f32, "Float32");
            $crate::__fmi3_none!(fmi3GetInt8, fmi3SetInt8, i8, "Int8");
            $crate::__fmi3_none!(fmi3GetUInt8, fmi3SetUInt8, u8, "UInt8");
            $crate::__fmi3_none!(fmi3GetInt16, fmi3SetInt16, i16, "Int16");
            $crate::__fmi3_none!(fmi3GetUInt16, fmi3SetUInt16, u16, "UInt16");
            $crate::__fmi3_none!(fmi3GetUInt32, fmi3SetUInt32, u32, "UInt32");
            $crate::__fmi3_none!(fmi3GetInt64, fmi3SetInt64, i64, "Int64");
            $crate::__fmi3_none!(fmi3GetString, fmi3SetString, Fmi3String, "String");

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: Fmi3Instance,
                vr: Vr,
                nvr: usize,
                _sizes: *mut usize,
                _values: *mut *const u8,
                _n: usize,
            ) -> Fmi3Status {
                unsafe { shim3::no_variables::<M>(c, vr, nvr, "fmi3GetBinary", "Binary") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: Fmi3Instance,
                vr: Vr,
                nvr: usize,
                _sizes: *const usize,
                _values: *const *const u8,
                _n: usize,
            ) -> Fmi3Status {
                unsafe { shim3::no_variables::<M>(c, vr, nvr, "fmi3SetBinary", "Binary") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                c: Fmi3Instance,
                vr: Vr,
                nvr: usize,
                _values: *mut Fmi3Boolean,
            ) -> Fmi3Status {
                unsafe { shim3::no_variables::<M>(c, vr, nvr, "fmi3GetClock", "Clock") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                c: Fmi3Instance,
                vr: Vr,
                nvr: usize,
                _values: *const Fmi3Boolean,
            ) -> Fmi3Status {
                unsafe { shim3::no_variables::<M>(c, vr, nvr, "fmi3SetClock", "Clock") }
            }

            // FMU state: the same C signatures as FMI 2.0's.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                c: Fmi3Instance,
                s: *mut Fmi3FmuState,
            ) -> Fmi3Status {
                unsafe { shim::get_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(c: Fmi3Instance, s: Fmi3FmuState) -> Fmi3Status {
                unsafe { shim::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                c: Fmi3Instance,
                s: *mut Fmi3FmuState,
            ) -> Fmi3Status {
                unsafe { shim::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: Fmi3Instance,
                s: Fmi3FmuState,
                size: *mut usize,
            ) -> Fmi3Status {
                unsafe { shim::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: Fmi3Instance,
                s: Fmi3FmuState,
                out: *mut u8,
                size: usize,
            ) -> Fmi3Status {
                unsafe { shim::serialize_fmu_state::<M>(c, s, out as *mut _, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: Fmi3Instance,
                bytes: *const u8,
                size: usize,
                s: *mut Fmi3FmuState,
            ) -> Fmi3Status {
                unsafe { shim::deserialize_fmu_state::<M>(c, bytes as *const _, size, s) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: Fmi3Instance,
                t: f64,
                h: f64,
                no_set_prior: Fmi3Boolean,
                event: *mut Fmi3Boolean,
                terminate: *mut Fmi3Boolean,
                early: *mut Fmi3Boolean,
                last: *mut f64,
            ) -> Fmi3Status {
                unsafe { shim3::do_step::<M>(c, t, h, no_set_prior, event, terminate, early, last) }
            }

            // The exports have the standard's function types, the ones the importer calls them
            // by; a by-value C bool is read as its byte.
            const _: fmi3GetVersionTYPE = fmi3GetVersion;
            const _: fmi3SetDebugLoggingTYPE<Fmi3Boolean> = fmi3SetDebugLogging;
            const _: fmi3InstantiateCoSimulationTYPE<Fmi3Boolean> = fmi3InstantiateCoSimulation;
            const _: fmi3FreeInstanceTYPE = fmi3FreeInstance;
            const _: fmi3EnterInitializationModeTYPE<Fmi3Boolean> = fmi3EnterInitializationMode;
            const _: fmi3ExitInitializationModeTYPE = fmi3ExitInitializationMode;
            const _: fmi3TerminateTYPE = fmi3Terminate;
            const _: fmi3ResetTYPE = fmi3Reset;
            const _: fmi3GetFloat32TYPE = fmi3GetFloat32;
            const _: fmi3GetFloat64TYPE = fmi3GetFloat64;
            const _: fmi3GetInt8TYPE = fmi3GetInt8;
            const _: fmi3GetUInt8TYPE = fmi3GetUInt8;
            const _: fmi3GetInt16TYPE = fmi3GetInt16;
            const _: fmi3GetUInt16TYPE = fmi3GetUInt16;
            const _: fmi3GetInt32TYPE = fmi3GetInt32;
            const _: fmi3GetUInt32TYPE = fmi3GetUInt32;
            const _: fmi3GetInt64TYPE = fmi3GetInt64;
            const _: fmi3GetUInt64TYPE = fmi3GetUInt64;
            const _: fmi3GetBooleanTYPE = fmi3GetBoolean;
            const _: fmi3GetStringTYPE = fmi3GetString;
            const _: fmi3SetFloat32TYPE = fmi3SetFloat32;
            const _: fmi3SetFloat64TYPE = fmi3SetFloat64;
            const _: fmi3SetInt8TYPE = fmi3SetInt8;
            const _: fmi3SetUInt8TYPE = fmi3SetUInt8;
            const _: fmi3SetInt16TYPE = fmi3SetInt16;
            const _: fmi3SetUInt16TYPE = fmi3SetUInt16;
            const _: fmi3SetInt32TYPE = fmi3SetInt32;
            const _: fmi3SetUInt32TYPE = fmi3SetUInt32;
            const _: fmi3SetInt64TYPE = fmi3SetInt64;
            const _: fmi3SetUInt64TYPE = fmi3SetUInt64;
            const _: fmi3SetBooleanTYPE = fmi3SetBoolean;
            const _: fmi3SetStringTYPE = fmi3SetString;
            const _: fmi3EnterConfigurationModeTYPE = fmi3EnterConfigurationMode;
            const _: fmi3ExitConfigurationModeTYPE = fmi3ExitConfigurationMode;
            const _: fmi3GetFMUStateTYPE = fmi3GetFMUState;
            const _: fmi3SetFMUStateTYPE = fmi3SetFMUState;
            const _: fmi3FreeFMUStateTYPE = fmi3FreeFMUState;
            const _: fmi3SerializedFMUStateSizeTYPE = fmi3SerializedFMUStateSize;
            const _: fmi3SerializeFMUStateTYPE = fmi3SerializeFMUState;
            const _: fmi3DeserializeFMUStateTYPE = fmi3DeserializeFMUState;
            const _: fmi3DoStepTYPE<Fmi3Boolean> = fmi3DoStep;

            // Unsupported: each logs why and returns fmi3Error.
            $crate::__fmi3_unsupported!(fmi3EnterEventMode(), shim3::NO_EVENT_MODE);
            $crate::__fmi3_unsupported!(fmi3EnterStepMode(), shim3::NO_STEP_MODE_ENTRY);
            $crate::__fmi3_unsupported!(fmi3EvaluateDiscreteStates(), shim3::NO_EVENT_MODE);
            $crate::__fmi3_unsupported!(
                fmi3UpdateDiscreteStates(a: *mut Fmi3Boolean, b: *mut Fmi3Boolean, d: *mut Fmi3Boolean, e: *mut Fmi3Boolean, f: *mut Fmi3Boolean, g: *mut f64),
                shim3::NO_EVENT_MODE
            );
            $crate::__fmi3_unsupported!(
                fmi3GetNumberOfVariableDependencies(vr: Fmi3ValueReference, n: *mut usize),
                shim3::NO_DEPENDENCIES
            );
            $crate::__fmi3_unsupported!(
                fmi3GetVariableDependencies(d: Fmi3ValueReference, a: *mut usize, b: *mut Fmi3ValueReference, e: *mut usize, k: *mut i32, n: usize),
                shim3::NO_DEPENDENCIES
            );
            $crate::__fmi3_unsupported!(
                fmi3GetDirectionalDerivative(u: Vr, nu: usize, k: Vr, nk: usize, s: *const f64, ns: usize, o: *mut f64, no: usize),
                shim3::NO_DIRECTIONAL
            );
            $crate::__fmi3_unsupported!(
                fmi3GetAdjointDerivative(u: Vr, nu: usize, k: Vr, nk: usize, s: *const f64, ns: usize, o: *mut f64, no: usize),
                shim3::NO_DIRECTIONAL
            );
            $crate::__fmi3_unsupported!(
                fmi3GetOutputDerivatives(vr: Vr, n: usize, o: *const i32, v: *mut f64, nv: usize),
                shim3::NO_OUTPUT_DERIVATIVES
            );
            $crate::__fmi3_unsupported!(
                fmi3GetIntervalDecimal(vr: Vr, n: usize, i: *mut f64, q: *mut i32),
                shim3::NO_CLOCKS
            );
            $crate::__fmi3_unsupported!(
                fmi3GetIntervalFraction(vr: Vr, n: usize, a: *mut u64, b: *mut u64, q: *mut i32),
                shim3::NO_CLOCKS
            );
            $crate::__fmi3_unsupported!(
                fmi3GetShiftDecimal(vr: Vr, n: usize, s: *mut f64),
                shim3::NO_CLOCKS
            );
            $crate::__fmi3_unsupported!(
                fmi3GetShiftFraction(vr: Vr, n: usize, a: *mut u64, b: *mut u64),
                shim3::NO_CLOCKS
            );
            $crate::__fmi3_unsupported!(
                fmi3SetIntervalDecimal(vr: Vr, n: usize, i: *const f64),
                shim3::NO_CLOCKS
            );
            $crate::__fmi3_unsupported!(
                fmi3SetIntervalFraction(vr: Vr, n: usize, a: *const u64, b: *const u64),
                shim3::NO_CLOCKS
            );
            $crate::__fmi3_unsupported!(
                fmi3SetShiftDecimal(vr: Vr, n: usize, s: *const f64),
                shim3::NO_CLOCKS
            );
            $crate::__fmi3_unsupported!(
                fmi3SetShiftFraction(vr: Vr, n: usize, a: *const u64, b: *const u64),
                shim3::NO_CLOCKS
            );
            $crate::__fmi3_unsupported!(
                fmi3ActivateModelPartition(vr: Fmi3ValueReference, t: f64),
                shim3::NO_CLOCKS
            );
            $crate::__fmi3_unsupported!(fmi3EnterContinuousTimeMode(), shim3::NO_MODEL_EXCHANGE);
            $crate::__fmi3_unsupported!(
                fmi3CompletedIntegratorStep(p: Fmi3Boolean, e: *mut Fmi3Boolean, t: *mut Fmi3Boolean),
                shim3::NO_MODEL_EXCHANGE
            );
            $crate::__fmi3_unsupported!(fmi3SetTime(t: f64), shim3::NO_MODEL_EXCHANGE);
            $crate::__fmi3_unsupported!(
                fmi3SetContinuousStates(x: *const f64, n: usize),
                shim3::NO_MODEL_EXCHANGE
            );
            $crate::__fmi3_unsupported!(
                fmi3GetContinuousStateDerivatives(x: *mut f64, n: usize),
                shim3::NO_MODEL_EXCHANGE
            );
            $crate::__fmi3_unsupported!(
                fmi3GetEventIndicators(x: *mut f64, n: usize),
                shim3::NO_MODEL_EXCHANGE
            );
            $crate::__fmi3_unsupported!(
                fmi3GetContinuousStates(x: *mut f64, n: usize),
                shim3::NO_MODEL_EXCHANGE
            );
            $crate::__fmi3_unsupported!(
                fmi3GetNominalsOfContinuousStates(x: *mut f64, n: usize),
                shim3::NO_MODEL_EXCHANGE
            );
            $crate::__fmi3_unsupported!(
                fmi3GetNumberOfEventIndicators(n: *mut usize),
                shim3::NO_MODEL_EXCHANGE
            );
            $crate::__fmi3_unsupported!(
                fmi3GetNumberOfContinuousStates(n: *mut usize),
                shim3::NO_MODEL_EXCHANGE
            );
        }
    };
}

/// fmi3Get/Set for a type the FMU has variables of.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_values {
    (@ $name:ident, $values:ty, $f:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: Fmi3Instance,
            vr: Vr,
            nvr: usize,
            values: $values,
            n: usize,
        ) -> Fmi3Status {
            unsafe { shim3::$f::<M>(c, vr, nvr, values, n) }
        }
    };
    ($get_name:ident, $set_name:ident, $c:ty, $get:ident, $set:ident) => {
        $crate::__fmi3_values!(@ $get_name, *mut $c, $get);
        $crate::__fmi3_values!(@ $set_name, *const $c, $set);
    };
}

/// fmi3Get/Set for a type the FMU has no variables of.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_none {
    (@ $name:ident, $values:ty, $ty:literal) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: Fmi3Instance,
            vr: Vr,
            nvr: usize,
            _values: $values,
            _n: usize,
        ) -> Fmi3Status {
            unsafe { shim3::no_variables::<M>(c, vr, nvr, stringify!($name), $ty) }
        }
    };
    ($get_name:ident, $set_name:ident, $c:ty, $ty:literal) => {
        $crate::__fmi3_none!(@ $get_name, *mut $c, $ty);
        $crate::__fmi3_none!(@ $set_name, *const $c, $ty);
    };
}

/// An fmi3Instantiate* of an interface the FMU does not provide (the arguments after the
/// logger's are the interface's own): logs why, returns NULL.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_instantiate_other {
    ($name:ident($($arg:ident: $ty:ty),*)) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            name: Fmi3String,
            _token: Fmi3String,
            _res: Fmi3String,
            _visible: Fmi3Boolean,
            _logging: Fmi3Boolean,
            env: Fmi3InstanceEnvironment,
            log: Fmi3LogMessageCallback,
            $($arg: $ty),*
        ) -> Fmi3Instance {
            unsafe { shim3::instantiate_other::<M>(name, env, log, stringify!($name)) }
        }
    };
}

/// An FMI 3.0 function the FMU exports but does not support: logs why, returns fmi3Error.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_unsupported {
    ($name:ident($($arg:ident: $ty:ty),*), $reason:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: Fmi3Instance, $($arg: $ty),*) -> Fmi3Status {
            $(let _ = $arg;)*
            unsafe { shim::unsupported::<M>(c, stringify!($name), $reason) }
        }
    };
}
