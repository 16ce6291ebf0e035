//! The `extern "C"` boundary: null checks, pointer-to-slice conversion, panic catching.
//! Each function here is generic over the model; [`export_fmi2!`](crate::export_fmi2)
//! instantiates them under the FMI names. `unsafe` lives here and nowhere else.

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::ffi::*;
use crate::instance::{Snapshot, INSTANCE_MAGIC, SNAPSHOT_MAGIC};
use crate::log::{emit, Category, Logger};
use crate::{FmiError, Instance, Model};

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    let text = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into());
    match CAUGHT.with(|c| c.borrow_mut().take()) {
        Some(location) => format!("{text} (at {location})"),
        None => text,
    }
}

thread_local! {
    /// Set while an FMI call runs on this thread: a panic then goes to the logger, not stderr.
    static IN_CALL: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
    /// Where the last panic inside a call happened.
    static CAUGHT: std::cell::RefCell<Option<String>> = const { std::cell::RefCell::new(None) };
}

/// Installs (once) a panic hook that, inside an FMI call, records the panic's location for the
/// logged message instead of printing to the host's stderr; outside one it defers to the
/// previous hook.
fn install_panic_hook() {
    type Hook = Box<dyn Fn(&std::panic::PanicHookInfo<'_>) + Sync + Send + 'static>;
    // The previous hook lives in a static and the new one captures nothing, so installing it
    // allocates nothing that would outlive this library when the importer unloads it.
    static PREVIOUS: std::sync::OnceLock<Hook> = std::sync::OnceLock::new();
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = PREVIOUS.set(std::panic::take_hook());
        std::panic::set_hook(Box::new(|info| {
            if IN_CALL.with(|c| c.get()) {
                let location = info
                    .location()
                    .map(|l| format!("{}:{}", l.file(), l.line()))
                    .unwrap_or_else(|| "an unknown place".into());
                CAUGHT.with(|c| *c.borrow_mut() = Some(location));
            } else if let Some(previous) = PREVIOUS.get() {
                previous(info);
            }
        }));
    });
}

/// Runs `f` with panics caught (and kept off stderr, see [`install_panic_hook`]).
pub(crate) fn guarded<T>(f: impl FnOnce() -> T) -> std::thread::Result<T> {
    install_panic_hook();
    let outer = IN_CALL.with(|c| c.replace(true));
    let result = catch_unwind(AssertUnwindSafe(f));
    IN_CALL.with(|c| c.set(outer));
    result
}

/// Runs `f` on the instance behind `c`, turning errors into a logged status and a panic into
/// fmi2Error (the instance is then in the error state); a panic never crosses into C.
///
/// # Safety
/// `c` must be null or a pointer returned by [`instantiate`] and not yet freed.
pub(crate) unsafe fn with_instance<M: Model>(
    c: Fmi2Component,
    function: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Result<(), FmiError>,
) -> Fmi2Status {
    let ptr = c as *mut Instance<M>;
    // SAFETY: by the contract above, ptr is null or points to a live instance.
    if ptr.is_null() || unsafe { (*ptr).magic } != INSTANCE_MAGIC {
        return Status::Error as Fmi2Status;
    }
    // SAFETY: as above; the importer does not call one instance from two threads at once.
    let result = guarded(|| f(unsafe { &mut *ptr }));
    // SAFETY: as above; the closure's borrow has ended.
    let instance = unsafe { &mut *ptr };
    match result {
        Ok(Ok(())) => Status::Ok as Fmi2Status,
        Ok(Err(e)) => instance.fail(&e) as Fmi2Status,
        Err(payload) => {
            instance.poison(&format!(
                "{function}: internal error: {}",
                panic_message(&*payload)
            ));
            Status::Error as Fmi2Status
        }
    }
}

/// A slice from a C array, refusing a null pointer with a non-zero length.
///
/// # Safety
/// A non-null `ptr` must point to `n` valid elements.
pub(crate) unsafe fn slice<'a, T>(
    ptr: *const T,
    n: usize,
    function: &'static str,
    argument: &'static str,
) -> Result<&'a [T], FmiError> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(FmiError::NullPointer { function, argument })
    } else {
        // SAFETY: non-null, and the caller guarantees n elements.
        Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// Most values one get or set call may exchange: 16 times the model's scalar variables (a
/// caller may repeat references, but not without bound). A larger count is refused before
/// anything is read or allocated, so that a wild `nvr` cannot exhaust memory.
pub(crate) fn checked_count<M: Model>(n: usize, function: &'static str) -> Result<usize, FmiError> {
    let scalars = M::TABLE.scalar_count() as usize;
    let max = scalars.max(1).saturating_mul(16);
    if n > max {
        return Err(FmiError::InvalidArgument {
            function,
            reason: format!(
                "nvr = {n} is more than the {max} values one call may exchange (16 × the FMU's {scalars} scalar variables)"
            ),
        });
    }
    Ok(n)
}

/// Largest serialized FMU state accepted, bytes.
pub(crate) const MAX_SERIALIZED_STATE: usize = 64 << 20;

/// # Safety
/// As [`slice`], for writing.
pub(crate) unsafe fn slice_mut<'a, T>(
    ptr: *mut T,
    n: usize,
    function: &'static str,
    argument: &'static str,
) -> Result<&'a mut [T], FmiError> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(FmiError::NullPointer { function, argument })
    } else {
        // SAFETY: non-null, and the caller guarantees n elements.
        Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

/// # Safety
/// A non-null `ptr` must be a NUL-terminated string.
pub(crate) unsafe fn string(ptr: *const c_char) -> Option<String> {
    // SAFETY: by the contract above.
    (!ptr.is_null()).then(|| {
        unsafe { CStr::from_ptr(ptr) }
            .to_string_lossy()
            .into_owned()
    })
}

/// # Safety
/// A non-null `ptr` must be valid for a write of `T`.
pub(crate) unsafe fn write<T>(
    ptr: *mut T,
    value: T,
    function: &'static str,
    argument: &'static str,
) -> Result<(), FmiError> {
    if ptr.is_null() {
        return Err(FmiError::NullPointer { function, argument });
    }
    // SAFETY: non-null and valid by the contract above.
    unsafe { ptr.write(value) };
    Ok(())
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// FMI 2.0 contract of fmi2Instantiate.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    guid: Fmi2String,
    _resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-null, and the importer passes a valid fmi2CallbackFunctions; copying it
    // means the FMU does not depend on the struct outliving this call.
    let callbacks = unsafe { *functions };
    let result = guarded(|| {
        // SAFETY: the importer passes NUL-terminated strings or null.
        let name = unsafe { string(instance_name) };
        let logger = Logger::Fmi2(callbacks);
        let fail =
            |message: String| refuse::<M>(&logger, name.as_deref(), "fmi2Instantiate", &message);
        let Some(name) = name.clone() else {
            return fail("instanceName is a null pointer".into());
        };
        if fmu_type != FMI2_CO_SIMULATION {
            return fail(format!(
                "fmuType = {fmu_type}: {} is a co-simulation FMU only (fmi2CoSimulation = 1); model exchange is not supported",
                M::TABLE.info.model_name
            ));
        }
        let expected = model_description::guid_of(&M::TABLE);
        // SAFETY: as above.
        match unsafe { string(guid) } {
            Some(g) if g == expected => {}
            Some(g) => {
                return fail(format!(
                    "GUID {g} does not match this binary's {expected}: modelDescription.xml and the binary come from different builds"
                ))
            }
            None => return fail("fmuGUID is a null pointer".into()),
        }
        let instance = Instance::<M>::new(&name, Logger::Fmi2(callbacks), logging_on != FMI2_FALSE);
        Box::into_raw(Box::new(instance)) as Fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is null or a live instance, not used after this call.
pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    let ptr = c as *mut Instance<M>;
    // SAFETY: null or a live instance by the contract above.
    if ptr.is_null() || unsafe { (*ptr).magic } != INSTANCE_MAGIC {
        return;
    }
    // SAFETY: the pointer came from Box::into_raw in instantiate; clearing the magic makes a
    // second free a no-op as long as the memory has not been reused.
    unsafe {
        (*ptr).magic = 0;
        drop(Box::from_raw(ptr));
    }
}

/// # Safety
/// FMI 2.0 contract of fmi2SetDebugLogging.
pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi2Component,
    on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: FMI contract.
    unsafe { debug_logging::<M>(c, "fmi2SetDebugLogging", on != FMI2_FALSE, n, categories) }
}

/// fmi2SetDebugLogging and fmi3SetDebugLogging: `n` category names (C strings), each checked.
///
/// # Safety
/// FMI contract: `categories` holds `n` NUL-terminated strings.
pub(crate) unsafe fn debug_logging<M: Model>(
    c: Fmi2Component,
    function: &'static str,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, function, |inst| {
            let names = slice(
                categories,
                checked_count::<M>(n, function)?,
                function,
                "categories",
            )?
            .iter()
            .map(|p| {
                string(*p).ok_or(FmiError::NullPointer {
                    function,
                    argument: "categories[i]",
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
            inst.set_debug_logging(on, &names)
        })
    }
}

/// Logs, through `logger` and under the instance name (or the model's), why `function` made
/// no instance, and returns null.
pub(crate) fn refuse<M: Model>(
    logger: &Logger,
    name: Option<&str>,
    function: &str,
    message: &str,
) -> *mut c_void {
    let shown = CString::new(name.unwrap_or(M::TABLE.info.model_name).replace('\0', " "))
        .unwrap_or_default();
    emit(
        logger,
        &shown,
        Status::Error,
        Category::Error,
        &format!("{function}: {message}"),
    );
    std::ptr::null_mut()
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, "fmi2SetupExperiment", |i| {
            i.setup_experiment(start_time, stop)
        })
    }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn enter_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, "fmi2EnterInitializationMode", |i| {
            i.enter_initialization_mode()
        })
    }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn exit_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, "fmi2ExitInitializationMode", |i| {
            i.exit_initialization_mode()
        })
    }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn terminate<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: FMI contract.
    unsafe { with_instance::<M>(c, "fmi2Terminate", |i| i.terminate()) }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn reset<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, "fmi2Reset", |i| {
            i.reset();
            Ok(())
        })
    }
}

macro_rules! getter {
    ($name:ident, $fmi:literal, $ty:ty, $method:ident, $conv:expr, $default:expr) => {
        /// # Safety
        /// FMI 2.0 contract.
        pub unsafe fn $name<M: Model>(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            n: usize,
            value: *mut $ty,
        ) -> Fmi2Status {
            // SAFETY: FMI contract: arrays of n elements.
            unsafe {
                with_instance::<M>(c, $fmi, |inst| {
                    let n = checked_count::<M>(n, $fmi)?;
                    let vrs = slice(vr, n, $fmi, "vr")?;
                    let out = slice_mut(value, n, $fmi, "value")?;
                    let mut tmp = vec![$default; n];
                    inst.$method(vrs, &mut tmp)?;
                    for (o, t) in out.iter_mut().zip(tmp) {
                        *o = $conv(t);
                    }
                    Ok(())
                })
            }
        }
    };
}

macro_rules! setter {
    ($name:ident, $fmi:literal, $ty:ty, $method:ident, $conv:expr) => {
        /// # Safety
        /// FMI 2.0 contract.
        pub unsafe fn $name<M: Model>(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            n: usize,
            value: *const $ty,
        ) -> Fmi2Status {
            // SAFETY: FMI contract: arrays of n elements.
            unsafe {
                with_instance::<M>(c, $fmi, |inst| {
                    let n = checked_count::<M>(n, $fmi)?;
                    let vrs = slice(vr, n, $fmi, "vr")?;
                    let values: Vec<_> =
                        slice(value, n, $fmi, "value")?.iter().map($conv).collect();
                    inst.$method(vrs, &values)
                })
            }
        }
    };
}

getter!(get_real, "fmi2GetReal", Fmi2Real, get_real, |v: f64| v, 0.0);
getter!(
    get_integer,
    "fmi2GetInteger",
    Fmi2Integer,
    get_integer,
    |v: i32| v,
    0
);
getter!(
    get_boolean,
    "fmi2GetBoolean",
    Fmi2Boolean,
    get_boolean,
    |v: bool| v as Fmi2Boolean,
    false
);
setter!(set_real, "fmi2SetReal", Fmi2Real, set_real, |v: &f64| *v);
setter!(
    set_integer,
    "fmi2SetInteger",
    Fmi2Integer,
    set_integer,
    |v: &i32| *v
);
setter!(
    set_boolean,
    "fmi2SetBoolean",
    Fmi2Boolean,
    set_boolean,
    |v: &i32| *v != FMI2_FALSE
);

/// The FMU has no String variables: any value reference is unknown.
///
/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_string<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    const F: &str = "fmi2GetString";
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, F, |_| {
            no_strings(F, slice(vr, checked_count::<M>(n, F)?, F, "vr")?)
        })
    }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn set_string<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    _value: *const Fmi2String,
) -> Fmi2Status {
    const F: &str = "fmi2SetString";
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, F, |_| {
            no_strings(F, slice(vr, checked_count::<M>(n, F)?, F, "vr")?)
        })
    }
}

fn no_strings(function: &'static str, vrs: &[u32]) -> Result<(), FmiError> {
    match vrs.first() {
        None => Ok(()),
        Some(vr) => Err(FmiError::UnknownVr {
            function,
            vr: *vr,
            expected: "String",
        }),
    }
}

/// # Safety
/// A non-null `state` must be a pointer this layer returned and not yet freed.
unsafe fn snapshot_ref<'a, M: Model>(
    state: Fmi2FmuState,
    function: &'static str,
) -> Result<&'a mut Snapshot<M>, FmiError> {
    let ptr = state as *mut Snapshot<M>;
    // SAFETY: null or a live snapshot by the contract above.
    if ptr.is_null() || unsafe { (*ptr).magic } != SNAPSHOT_MAGIC {
        return Err(FmiError::InvalidArgument {
            function,
            reason: "not an FMU state of this FMU".into(),
        });
    }
    // SAFETY: as above.
    Ok(unsafe { &mut *ptr })
}

/// Stores `snapshot` in `*state`, reusing the FMU state already there.
///
/// # Safety
/// `state` is valid for reads and writes; `*state` is null or a live snapshot.
unsafe fn store_snapshot<M: Model>(
    state: *mut Fmi2FmuState,
    snapshot: Snapshot<M>,
    function: &'static str,
) -> Result<(), FmiError> {
    if state.is_null() {
        return Err(FmiError::NullPointer {
            function,
            argument: "FMUstate",
        });
    }
    // SAFETY: by the contract above.
    unsafe {
        if (*state).is_null() {
            *state = Box::into_raw(Box::new(snapshot)) as Fmi2FmuState;
        } else {
            *snapshot_ref::<M>(*state, function)? = snapshot;
        }
    }
    Ok(())
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    // SAFETY: FMI contract.
    unsafe { with_instance::<M>(c, F, |inst| store_snapshot(state, inst.snapshot(), F)) }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    // SAFETY: FMI contract.
    unsafe { with_instance::<M>(c, F, |inst| inst.restore(snapshot_ref::<M>(state, F)?)) }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn free_fmu_state<M: Model>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, F, |_| {
            if state.is_null() {
                return Err(FmiError::NullPointer {
                    function: F,
                    argument: "FMUstate",
                });
            }
            if !(*state).is_null() {
                let snapshot = snapshot_ref::<M>(*state, F)?;
                snapshot.magic = 0;
                drop(Box::from_raw(snapshot as *mut Snapshot<M>));
                *state = std::ptr::null_mut();
            }
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, F, |_| {
            let bytes = Instance::<M>::serialize(snapshot_ref::<M>(state, F)?)?;
            write(size, bytes.len(), F, "size")
        })
    }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    out: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, F, |_| {
            let bytes = Instance::<M>::serialize(snapshot_ref::<M>(state, F)?)?;
            if size < bytes.len() {
                return Err(FmiError::InvalidArgument {
                    function: F,
                    reason: format!(
                        "buffer of {size} bytes is smaller than the {} the state needs",
                        bytes.len()
                    ),
                });
            }
            let out = slice_mut(out as *mut u8, bytes.len(), F, "serializedState")?;
            out.copy_from_slice(&bytes);
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, F, |_| {
            if size > MAX_SERIALIZED_STATE {
                return Err(FmiError::InvalidArgument {
                    function: F,
                    reason: format!(
                        "size = {size} bytes is more than a serialized state of this FMU can be ({MAX_SERIALIZED_STATE} bytes)"
                    ),
                });
            }
            let bytes = slice(bytes as *const u8, size, F, "serializedState")?;
            let snapshot = Instance::<M>::deserialize(bytes)?;
            store_snapshot(state, snapshot, F)
        })
    }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    order: *const Fmi2Integer,
    value: *const Fmi2Real,
) -> Fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    // SAFETY: FMI contract: arrays of n elements.
    unsafe {
        with_instance::<M>(c, F, |inst| {
            let n = checked_count::<M>(n, F)?;
            inst.set_real_input_derivatives(
                slice(vr, n, F, "vr")?,
                slice(order, n, F, "order")?,
                slice(value, n, F, "value")?,
            )
        })
    }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn do_step<M: Model>(
    c: Fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: FMI contract.
    unsafe { with_instance::<M>(c, "fmi2DoStep", |i| i.do_step(t, h)) }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_real_status<M: Model>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut f64,
) -> Fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if kind != FMI2_LAST_SUCCESSFUL_TIME {
                return Err(FmiError::InvalidArgument {
                    function: F,
                    reason: format!(
                        "status kind {kind}: only fmi2LastSuccessfulTime (2) is a Real status"
                    ),
                });
            }
            write(value, inst.last_successful_time()?, F, "value")
        })
    }
}

/// # Safety
/// FMI 2.0 contract.
pub unsafe fn get_boolean_status<M: Model>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if kind != FMI2_TERMINATED {
                return Err(FmiError::InvalidArgument {
                    function: F,
                    reason: format!(
                        "status kind {kind}: only fmi2Terminated (3) is a Boolean status"
                    ),
                });
            }
            write(value, inst.terminated()? as Fmi2Boolean, F, "value")
        })
    }
}

/// A function the FMU exports but does not support: logs why and returns fmi2Error.
///
/// # Safety
/// FMI 2.0 contract.
pub unsafe fn unsupported<M: Model>(
    c: Fmi2Component,
    function: &'static str,
    reason: &'static str,
) -> Fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        with_instance::<M>(c, function, |_| {
            Err(FmiError::Unsupported { function, reason })
        })
    }
}

pub const NOT_ASYNC: &str =
    "the FMU declares canRunAsynchronuously=\"false\": doStep never returns fmi2Pending";
pub const NO_OUTPUT_DERIVATIVES: &str = "the FMU declares maxOutputDerivativeOrder=\"0\"";
pub const NO_DIRECTIONAL: &str = "the FMU declares providesDirectionalDerivative=\"false\"";
pub const NO_MODEL_EXCHANGE: &str = "this is a co-simulation FMU; model exchange is not supported";

pub type Ptr = *mut c_void;
pub type Int = c_int;

#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2_impl {
    ($m:ty) => {
        #[doc(hidden)]
        pub mod __fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use $crate::ffi::*;
            use $crate::shim::{self, Int, Ptr};
            type M = $m;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const std::ffi::c_char {
                shim::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const std::ffi::c_char {
                shim::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: Fmi2Component,
                on: Fmi2Boolean,
                n: usize,
                cat: *const Fmi2String,
            ) -> Fmi2Status {
                unsafe { shim::set_debug_logging::<M>(c, on, n, cat) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: Fmi2String,
                ty: Fmi2Type,
                guid: Fmi2String,
                res: Fmi2String,
                f: *const Fmi2CallbackFunctions,
                visible: Fmi2Boolean,
                logging: Fmi2Boolean,
            ) -> Fmi2Component {
                unsafe { shim::instantiate::<M>(name, ty, guid, res, f, visible, logging) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
                unsafe { shim::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: Fmi2Component,
                td: Fmi2Boolean,
                tol: f64,
                t0: f64,
                sd: Fmi2Boolean,
                t1: f64,
            ) -> Fmi2Status {
                unsafe { shim::setup_experiment::<M>(c, td, tol, t0, sd, t1) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
                unsafe { shim::enter_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
                unsafe { shim::exit_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
                unsafe { shim::terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
                unsafe { shim::reset::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *mut Fmi2Real,
            ) -> Fmi2Status {
                unsafe { shim::get_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *mut Fmi2Integer,
            ) -> Fmi2Status {
                unsafe { shim::get_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                unsafe { shim::get_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *mut Fmi2String,
            ) -> Fmi2Status {
                unsafe { shim::get_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *const Fmi2Real,
            ) -> Fmi2Status {
                unsafe { shim::set_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *const Fmi2Integer,
            ) -> Fmi2Status {
                unsafe { shim::set_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *const Fmi2Boolean,
            ) -> Fmi2Status {
                unsafe { shim::set_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *const Fmi2String,
            ) -> Fmi2Status {
                unsafe { shim::set_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: Fmi2Component,
                s: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                unsafe { shim::get_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: Fmi2Component,
                s: Fmi2FmuState,
            ) -> Fmi2Status {
                unsafe { shim::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: Fmi2Component,
                s: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                unsafe { shim::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: Fmi2Component,
                s: Fmi2FmuState,
                size: *mut usize,
            ) -> Fmi2Status {
                unsafe { shim::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Fmi2Component,
                s: Fmi2FmuState,
                b: *mut Fmi2Byte,
                size: usize,
            ) -> Fmi2Status {
                unsafe { shim::serialize_fmu_state::<M>(c, s, b, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Fmi2Component,
                b: *const Fmi2Byte,
                size: usize,
                s: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                unsafe { shim::deserialize_fmu_state::<M>(c, b, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: Fmi2Component,
                _u: *const Fmi2ValueReference,
                _nu: usize,
                _z: *const Fmi2ValueReference,
                _nz: usize,
                _dv: *const Fmi2Real,
                _dz: *mut Fmi2Real,
            ) -> Fmi2Status {
                unsafe {
                    shim::unsupported::<M>(c, "fmi2GetDirectionalDerivative", shim::NO_DIRECTIONAL)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                o: *const Fmi2Integer,
                v: *const Fmi2Real,
            ) -> Fmi2Status {
                unsafe { shim::set_real_input_derivatives::<M>(c, vr, n, o, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: Fmi2Component,
                _vr: *const Fmi2ValueReference,
                _n: usize,
                _o: *const Fmi2Integer,
                _v: *mut Fmi2Real,
            ) -> Fmi2Status {
                unsafe {
                    shim::unsupported::<M>(
                        c,
                        "fmi2GetRealOutputDerivatives",
                        shim::NO_OUTPUT_DERIVATIVES,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Fmi2Component,
                t: f64,
                h: f64,
                ns: Fmi2Boolean,
            ) -> Fmi2Status {
                unsafe { shim::do_step::<M>(c, t, h, ns) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
                unsafe { shim::unsupported::<M>(c, "fmi2CancelStep", shim::NOT_ASYNC) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: Fmi2Component,
                _k: Fmi2StatusKind,
                _v: *mut Fmi2Status,
            ) -> Fmi2Status {
                unsafe { shim::unsupported::<M>(c, "fmi2GetStatus", shim::NOT_ASYNC) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: Fmi2Component,
                k: Fmi2StatusKind,
                v: *mut Fmi2Real,
            ) -> Fmi2Status {
                unsafe { shim::get_real_status::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: Fmi2Component,
                _k: Fmi2StatusKind,
                _v: *mut Fmi2Integer,
            ) -> Fmi2Status {
                unsafe {
                    shim::unsupported::<M>(
                        c,
                        "fmi2GetIntegerStatus",
                        "no Integer status is defined for co-simulation",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: Fmi2Component,
                k: Fmi2StatusKind,
                v: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                unsafe { shim::get_boolean_status::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: Fmi2Component,
                _k: Fmi2StatusKind,
                _v: *mut Fmi2String,
            ) -> Fmi2Status {
                unsafe { shim::unsupported::<M>(c, "fmi2GetStringStatus", shim::NOT_ASYNC) }
            }
            // Model-exchange entry points, exported so that importers resolving every FMI 2.0
            // symbol load the binary; each reports that model exchange is not supported.
            // The exports have the standard's function types, the ones the importer calls them by.
            const _: fmi2GetTypesPlatformTYPE = fmi2GetTypesPlatform;
            const _: fmi2GetVersionTYPE = fmi2GetVersion;
            const _: fmi2SetDebugLoggingTYPE = fmi2SetDebugLogging;
            const _: fmi2InstantiateTYPE = fmi2Instantiate;
            const _: fmi2FreeInstanceTYPE = fmi2FreeInstance;
            const _: fmi2SetupExperimentTYPE = fmi2SetupExperiment;
            const _: fmi2EnterInitializationModeTYPE = fmi2EnterInitializationMode;
            const _: fmi2ExitInitializationModeTYPE = fmi2ExitInitializationMode;
            const _: fmi2TerminateTYPE = fmi2Terminate;
            const _: fmi2ResetTYPE = fmi2Reset;
            const _: fmi2GetRealTYPE = fmi2GetReal;
            const _: fmi2GetIntegerTYPE = fmi2GetInteger;
            const _: fmi2GetBooleanTYPE = fmi2GetBoolean;
            const _: fmi2GetStringTYPE = fmi2GetString;
            const _: fmi2SetRealTYPE = fmi2SetReal;
            const _: fmi2SetIntegerTYPE = fmi2SetInteger;
            const _: fmi2SetBooleanTYPE = fmi2SetBoolean;
            const _: fmi2SetStringTYPE = fmi2SetString;
            const _: fmi2GetFMUstateTYPE = fmi2GetFMUstate;
            const _: fmi2SetFMUstateTYPE = fmi2SetFMUstate;
            const _: fmi2FreeFMUstateTYPE = fmi2FreeFMUstate;
            const _: fmi2SerializedFMUstateSizeTYPE = fmi2SerializedFMUstateSize;
            const _: fmi2SerializeFMUstateTYPE = fmi2SerializeFMUstate;
            const _: fmi2DeSerializeFMUstateTYPE = fmi2DeSerializeFMUstate;
            const _: fmi2GetDirectionalDerivativeTYPE = fmi2GetDirectionalDerivative;
            const _: fmi2SetRealInputDerivativesTYPE = fmi2SetRealInputDerivatives;
            const _: fmi2GetRealOutputDerivativesTYPE = fmi2GetRealOutputDerivatives;
            const _: fmi2DoStepTYPE = fmi2DoStep;
            const _: fmi2CancelStepTYPE = fmi2CancelStep;
            const _: fmi2GetStatusTYPE = fmi2GetStatus;
            const _: fmi2GetRealStatusTYPE = fmi2GetRealStatus;
            const _: fmi2GetIntegerStatusTYPE = fmi2GetIntegerStatus;
            const _: fmi2GetBooleanStatusTYPE = fmi2GetBooleanStatus;
            const _: fmi2GetStringStatusTYPE = fmi2GetStringStatus;
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
                unsafe { shim::unsupported::<M>(c, "fmi2EnterEventMode", shim::NO_MODEL_EXCHANGE) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: Fmi2Component,
                _i: Ptr,
            ) -> Fmi2Status {
                unsafe {
                    shim::unsupported::<M>(c, "fmi2NewDiscreteStates", shim::NO_MODEL_EXCHANGE)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
                unsafe {
                    shim::unsupported::<M>(
                        c,
                        "fmi2EnterContinuousTimeMode",
                        shim::NO_MODEL_EXCHANGE,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: Fmi2Component,
                _n: Int,
                _e: Ptr,
                _t: Ptr,
            ) -> Fmi2Status {
                unsafe {
                    shim::unsupported::<M>(
                        c,
                        "fmi2CompletedIntegratorStep",
                        shim::NO_MODEL_EXCHANGE,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, _t: f64) -> Fmi2Status {
                unsafe { shim::unsupported::<M>(c, "fmi2SetTime", shim::NO_MODEL_EXCHANGE) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: Fmi2Component,
                _x: Ptr,
                _n: usize,
            ) -> Fmi2Status {
                unsafe {
                    shim::unsupported::<M>(c, "fmi2SetContinuousStates", shim::NO_MODEL_EXCHANGE)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: Fmi2Component,
                _x: Ptr,
                _n: usize,
            ) -> Fmi2Status {
                unsafe { shim::unsupported::<M>(c, "fmi2GetDerivatives", shim::NO_MODEL_EXCHANGE) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: Fmi2Component,
                _x: Ptr,
                _n: usize,
            ) -> Fmi2Status {
                unsafe {
                    shim::unsupported::<M>(c, "fmi2GetEventIndicators", shim::NO_MODEL_EXCHANGE)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: Fmi2Component,
                _x: Ptr,
                _n: usize,
            ) -> Fmi2Status {
                unsafe {
                    shim::unsupported::<M>(c, "fmi2GetContinuousStates", shim::NO_MODEL_EXCHANGE)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: Fmi2Component,
                _x: Ptr,
                _n: usize,
            ) -> Fmi2Status {
                unsafe {
                    shim::unsupported::<M>(
                        c,
                        "fmi2GetNominalsOfContinuousStates",
                        shim::NO_MODEL_EXCHANGE,
                    )
                }
            }
        }
    };
}
