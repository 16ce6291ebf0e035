//! The FMI 2.0 implementation of [`crate::Instance`].

use std::ffi::{c_void, CStr, CString};
use std::sync::atomic::Ordering;
use std::sync::Arc;

use crate::ffi::{self, CallbackFunctions, Component, Fmi2Status, Functions, FMI2_FALSE};
use crate::fmu::Api;
use crate::instance::{failed_call, Fallout, FmuState, Graveyard, StatusKind, NEXT_INSTANCE_ID};
use crate::log::{LogRecord, LogShared, Status};
use crate::{Error, Fmu, ModelDescription};

/// Where the instance is in the FMI 2.0 co-simulation state machine, as far as Drop needs it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    /// Initialization mode or stepping: `fmi2Terminate` is due before `fmi2FreeInstance`.
    Initialized,
    Terminated,
    /// After fmi2Error: only fmi2Reset, fmi2FreeInstance (and getters) are allowed.
    Error,
    /// After fmi2Fatal: no function may be called any more, not even fmi2FreeInstance.
    Fatal,
}

/// A co-simulation instance of an [`Fmu`]. Every method maps to one FMI 2.0 function and turns
/// any status other than fmi2OK into [`Error::Call`], which names the function, the
/// communication time and what the FMU logged during the call.
///
/// Dropping calls `fmi2Terminate` if the instance is initialized and then `fmi2FreeInstance`
/// (neither after fmi2Fatal, and no fmi2Terminate after fmi2Error, as FMI 2.0's state machine
/// demands).
///
/// `Send` but not `Sync`: FMI 2.0 allows an instance to be driven from any thread as long as
/// its calls never overlap, which `&mut self` on every call guarantees.
pub(crate) struct Instance2 {
    component: Component,
    /// Copied from the Fmu so a call costs one load less; valid while `fmu` lives.
    fns: Functions,
    fmu: Fmu,
    log: Arc<LogShared>,
    /// FMI 2.0 lets the FMU keep the pointer to this struct until fmi2FreeInstance: boxed so
    /// its address is stable, never read on this side.
    _callbacks: Box<CallbackFunctions>,
    name: String,
    phase: Phase,
    time: f64,
    /// Log position at the end of the previous call: errors quote what came after.
    mark: u64,
    warnings_are_errors: bool,
    id: u64,
    graveyard: Graveyard,
}

// SAFETY: FMI 2.0 requires only that the functions of one instance are not called concurrently
// (calls from different threads one after the other are allowed). Every FFI call here takes
// `&mut self`, and `Instance` is not `Sync`, so moving it to another thread can never produce
// concurrent calls. The raw pointers (component, callback environment) point to memory owned
// by the FMU or by this instance, neither tied to a thread.
unsafe impl Send for Instance2 {}

impl Instance2 {
    pub(crate) fn new(
        fmu: &Fmu,
        name: &str,
        guid: &str,
        logging_on: bool,
    ) -> Result<Instance2, Error> {
        let inner = &fmu.inner;
        let md = &inner.md;
        let usage = |reason: &str| Error::Usage {
            instance: name.to_string(),
            function: "fmi2Instantiate",
            reason: reason.to_string(),
        };
        let c_name = CString::new(name).map_err(|_| usage("instance name contains NUL"))?;
        let c_guid = CString::new(guid).map_err(|_| usage("GUID contains NUL"))?;
        let c_resources = CString::new(inner.resource_uri.as_str())
            .map_err(|_| usage("resource location contains NUL"))?;
        let fns = match &inner.api {
            Api::V2(f) => *f,
            Api::V3(_) => return Err(usage("not an FMI 2.0 FMU")),
        };

        if md.co_simulation.can_be_instantiated_only_once_per_process {
            if inner
                .live_instances
                .compare_exchange(0, 1, Ordering::AcqRel, Ordering::Acquire)
                .is_err()
            {
                return Err(Error::OnlyOneInstance {
                    model: md.model_name.clone(),
                });
            }
        } else {
            inner.live_instances.fetch_add(1, Ordering::AcqRel);
        }

        let log = Arc::new(LogShared::default());
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(ffi::fmi_import_logger),
            allocate_memory: Some(ffi::calloc),
            free_memory: Some(ffi::free),
            step_finished: None,
            component_environment: Arc::as_ptr(&log) as *mut c_void,
        });
        // SAFETY: the strings are NUL-terminated and outlive the call (the FMU copies what it
        // keeps); `callbacks` and the log it points to live in the Instance until after
        // fmi2FreeInstance, as FMI 2.0 requires.
        let component = unsafe {
            (fns.instantiate)(
                c_name.as_ptr(),
                ffi::FMI2_COSIMULATION,
                c_guid.as_ptr(),
                c_resources.as_ptr(),
                &*callbacks,
                FMI2_FALSE,
                i32::from(logging_on),
            )
        };
        if component.is_null() {
            inner.live_instances.fetch_sub(1, Ordering::AcqRel);
            return Err(Error::Instantiate {
                function: "fmi2Instantiate",
                model: md.model_name.clone(),
                instance: name.to_string(),
                guid: guid.to_string(),
                log: log.take(),
            });
        }
        let mark = log.mark();
        Ok(Instance2 {
            component,
            fns,
            fmu: fmu.clone(),
            log,
            _callbacks: callbacks,
            name: name.to_string(),
            phase: Phase::Instantiated,
            time: 0.0,
            mark,
            warnings_are_errors: true,
            id: NEXT_INSTANCE_ID.fetch_add(1, Ordering::Relaxed),
            graveyard: Arc::default(),
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn fmu(&self) -> &Fmu {
        &self.fmu
    }

    pub fn model_description(&self) -> &ModelDescription {
        &self.fmu.inner.md
    }

    /// The communication time: the start time, then `t + h` after each successful step.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// By default fmi2Warning is an error like the others; with `false` it is only logged.
    pub fn set_warnings_as_errors(&mut self, on: bool) {
        self.warnings_are_errors = on;
    }

    /// A copy of everything the FMU has logged (up to the last 100 000 records).
    pub fn log(&self) -> Vec<LogRecord> {
        self.log.snapshot()
    }

    /// Removes and returns the log.
    pub fn take_log(&self) -> Vec<LogRecord> {
        self.log.take()
    }

    /// Refuses calls after fmi2Fatal, which FMI 2.0 forbids.
    #[inline]
    fn usable(&self, function: &'static str) -> Result<(), Error> {
        if self.phase == Phase::Fatal {
            Err(self.usage(function, "the instance returned fmi2Fatal before".into()))
        } else {
            Ok(())
        }
    }

    fn usage(&self, function: &'static str, reason: String) -> Error {
        Error::Usage {
            instance: self.name.clone(),
            function,
            reason,
        }
    }

    #[inline]
    fn same_len(&self, function: &'static str, vrs: usize, values: usize) -> Result<(), Error> {
        crate::instance::same_len(&self.name, function, vrs, values)
    }

    #[inline]
    fn check(&mut self, function: &'static str, raw: Fmi2Status) -> Result<(), Error> {
        if raw == 0 {
            self.mark = self.log.mark();
            Ok(())
        } else {
            self.failed(function, raw)
        }
    }

    #[cold]
    #[inline(never)]
    fn failed(&mut self, function: &'static str, raw: Fmi2Status) -> Result<(), Error> {
        let (fallout, result) = failed_call(
            &self.log,
            &mut self.mark,
            self.warnings_are_errors,
            (&self.name, function, self.time),
            Status::from_raw(raw),
        );
        match fallout {
            Fallout::Error => self.phase = Phase::Error,
            Fallout::Fatal => self.phase = Phase::Fatal,
            Fallout::None => {}
        }
        result
    }

    /// `fmi2SetDebugLogging`; empty `categories` means all.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<(), Error> {
        const F: &str = "fmi2SetDebugLogging";
        self.usable(F)?;
        let owned = categories
            .iter()
            .map(|c| CString::new(*c))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| self.usage(F, "category contains NUL".into()))?;
        let ptrs: Vec<_> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: live component; `ptrs` holds `ptrs.len()` valid strings for the call.
        let s = unsafe {
            (self.fns.set_debug_logging)(
                self.component,
                i32::from(logging_on),
                ptrs.len(),
                ptrs.as_ptr(),
            )
        };
        self.check(F, s)
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Error> {
        const F: &str = "fmi2SetupExperiment";
        self.usable(F)?;
        self.time = start_time;
        // SAFETY: live component, plain values.
        let s = unsafe {
            (self.fns.setup_experiment)(
                self.component,
                i32::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start_time,
                i32::from(stop_time.is_some()),
                stop_time.unwrap_or(0.0),
            )
        };
        self.check(F, s)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<(), Error> {
        const F: &str = "fmi2EnterInitializationMode";
        self.usable(F)?;
        // SAFETY: live component.
        let s = unsafe { (self.fns.enter_initialization_mode)(self.component) };
        self.phase = Phase::Initialized;
        self.check(F, s)
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<(), Error> {
        const F: &str = "fmi2ExitInitializationMode";
        self.usable(F)?;
        // SAFETY: live component.
        let s = unsafe { (self.fns.exit_initialization_mode)(self.component) };
        self.check(F, s)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), Error> {
        const F: &str = "fmi2Terminate";
        self.usable(F)?;
        // SAFETY: live component.
        let s = unsafe { (self.fns.terminate)(self.component) };
        if self.phase == Phase::Initialized {
            self.phase = Phase::Terminated;
        }
        self.check(F, s)
    }

    /// `fmi2Reset`: back to the state right after instantiation.
    pub fn reset(&mut self) -> Result<(), Error> {
        const F: &str = "fmi2Reset";
        self.usable(F)?;
        // SAFETY: live component.
        let s = unsafe { (self.fns.reset)(self.component) };
        self.phase = Phase::Instantiated;
        self.time = 0.0;
        self.check(F, s)
    }

    /// `fmi2SetReal`.
    #[inline]
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Error> {
        const F: &str = "fmi2SetReal";
        self.usable(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        // SAFETY: live component; both slices have `vrs.len()` elements.
        let s = unsafe {
            (self.fns.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check(F, s)
    }

    /// `fmi2GetReal` into `values`.
    #[inline]
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Error> {
        const F: &str = "fmi2GetReal";
        self.usable(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        // SAFETY: live component; `values` has room for `vrs.len()` elements.
        let s = unsafe {
            (self.fns.get_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        };
        self.check(F, s)
    }

    /// `fmi2SetInteger`.
    #[inline]
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error> {
        const F: &str = "fmi2SetInteger";
        self.usable(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        // SAFETY: live component; both slices have `vrs.len()` elements.
        let s = unsafe {
            (self.fns.set_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check(F, s)
    }

    /// `fmi2GetInteger` into `values`.
    #[inline]
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Error> {
        const F: &str = "fmi2GetInteger";
        self.usable(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        // SAFETY: live component; `values` has room for `vrs.len()` elements.
        let s = unsafe {
            (self.fns.get_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        };
        self.check(F, s)
    }

    /// `fmi2SetBoolean`, converting through a stack buffer (fmi2Boolean is a C int).
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Error> {
        const F: &str = "fmi2SetBoolean";
        self.usable(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        let mut buf = [0i32; 64];
        for (vr, val) in vrs.chunks(buf.len()).zip(values.chunks(buf.len())) {
            for (b, v) in buf.iter_mut().zip(val) {
                *b = i32::from(*v);
            }
            // SAFETY: live component; `buf` holds at least `vr.len()` elements.
            let s = unsafe {
                (self.fns.set_boolean)(self.component, vr.as_ptr(), vr.len(), buf.as_ptr())
            };
            self.check(F, s)?;
        }
        Ok(())
    }

    /// `fmi2GetBoolean` into `values`.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), Error> {
        const F: &str = "fmi2GetBoolean";
        self.usable(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        let mut buf = [0i32; 64];
        for (vr, val) in vrs.chunks(buf.len()).zip(values.chunks_mut(buf.len())) {
            // SAFETY: live component; `buf` has room for `vr.len()` <= 64 elements.
            let s = unsafe {
                (self.fns.get_boolean)(self.component, vr.as_ptr(), vr.len(), buf.as_mut_ptr())
            };
            self.check(F, s)?;
            for (v, b) in val.iter_mut().zip(&buf) {
                *v = *b != 0;
            }
        }
        Ok(())
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), Error> {
        const F: &str = "fmi2SetString";
        self.usable(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        let owned = values
            .iter()
            .map(|v| CString::new(*v))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| self.usage(F, "string contains NUL".into()))?;
        let ptrs: Vec<_> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: live component; `ptrs` holds `vrs.len()` strings valid for the call.
        let s = unsafe {
            (self.fns.set_string)(self.component, vrs.as_ptr(), vrs.len(), ptrs.as_ptr())
        };
        self.check(F, s)
    }

    /// `fmi2GetString`, copying the strings (the FMU's pointers die with its next call).
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, Error> {
        const F: &str = "fmi2GetString";
        self.usable(F)?;
        let mut ptrs = vec![std::ptr::null(); vrs.len()];
        // SAFETY: live component; `ptrs` has room for `vrs.len()` pointers.
        let s = unsafe {
            (self.fns.get_string)(self.component, vrs.as_ptr(), vrs.len(), ptrs.as_mut_ptr())
        };
        self.check(F, s)?;
        Ok(ptrs
            .into_iter()
            .map(|p| {
                if p.is_null() {
                    String::new()
                } else {
                    // SAFETY: on fmi2OK the FMU filled in NUL-terminated strings, valid until
                    // its next call.
                    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
                }
            })
            .collect())
    }

    /// `fmi2SetRealInputDerivatives`: `orders[i]`-th derivative of input `vrs[i]`.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), Error> {
        const F: &str = "fmi2SetRealInputDerivatives";
        self.usable(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        self.same_len(F, vrs.len(), orders.len())?;
        // SAFETY: live component; all three slices have `vrs.len()` elements.
        let s = unsafe {
            (self.fns.set_real_input_derivatives)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_ptr(),
            )
        };
        self.check(F, s)
    }

    /// `fmi2GetRealOutputDerivatives` into `values`.
    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Result<(), Error> {
        const F: &str = "fmi2GetRealOutputDerivatives";
        self.usable(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        self.same_len(F, vrs.len(), orders.len())?;
        // SAFETY: live component; all three slices have `vrs.len()` elements.
        let s = unsafe {
            (self.fns.get_real_output_derivatives)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_mut_ptr(),
            )
        };
        self.check(F, s)
    }

    /// `fmi2GetDirectionalDerivative`: `dv_unknown = J * dv_known`.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), Error> {
        const F: &str = "fmi2GetDirectionalDerivative";
        self.usable(F)?;
        self.same_len(F, knowns.len(), dv_known.len())?;
        self.same_len(F, unknowns.len(), dv_unknown.len())?;
        // SAFETY: live component; slice lengths checked pairwise above.
        let s = unsafe {
            (self.fns.get_directional_derivative)(
                self.component,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                dv_known.as_ptr(),
                dv_unknown.as_mut_ptr(),
            )
        };
        self.check(F, s)
    }

    /// `fmi2DoStep` from `t` by `h`. On success [`Instance::time`] becomes `t + h`.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64, no_set_fmu_state_prior: bool) -> Result<(), Error> {
        const F: &str = "fmi2DoStep";
        self.usable(F)?;
        self.time = t;
        // SAFETY: live component, plain values.
        let s =
            unsafe { (self.fns.do_step)(self.component, t, h, i32::from(no_set_fmu_state_prior)) };
        self.check(F, s)?;
        self.time = t + h;
        Ok(())
    }

    /// `fmi2CancelStep`.
    pub fn cancel_step(&mut self) -> Result<(), Error> {
        const F: &str = "fmi2CancelStep";
        self.usable(F)?;
        // SAFETY: live component.
        let s = unsafe { (self.fns.cancel_step)(self.component) };
        self.check(F, s)
    }

    /// `fmi2GetStatus`.
    pub fn get_status(&mut self, kind: StatusKind) -> Result<Status, Error> {
        const F: &str = "fmi2GetStatus";
        self.usable(F)?;
        let mut v = 0;
        // SAFETY: live component; `v` is a valid out-pointer.
        let s = unsafe { (self.fns.get_status)(self.component, kind.raw(), &mut v) };
        self.check(F, s)?;
        Ok(Status::from_raw(v))
    }

    /// `fmi2GetRealStatus`, e.g. `LastSuccessfulTime` after a discarded step.
    pub fn get_real_status(&mut self, kind: StatusKind) -> Result<f64, Error> {
        const F: &str = "fmi2GetRealStatus";
        self.usable(F)?;
        let mut v = 0.0;
        // SAFETY: live component; `v` is a valid out-pointer.
        let s = unsafe { (self.fns.get_real_status)(self.component, kind.raw(), &mut v) };
        self.check(F, s)?;
        Ok(v)
    }

    /// `fmi2GetIntegerStatus`.
    pub fn get_integer_status(&mut self, kind: StatusKind) -> Result<i32, Error> {
        const F: &str = "fmi2GetIntegerStatus";
        self.usable(F)?;
        let mut v = 0;
        // SAFETY: live component; `v` is a valid out-pointer.
        let s = unsafe { (self.fns.get_integer_status)(self.component, kind.raw(), &mut v) };
        self.check(F, s)?;
        Ok(v)
    }

    /// `fmi2GetBooleanStatus`, e.g. `Terminated`.
    pub fn get_boolean_status(&mut self, kind: StatusKind) -> Result<bool, Error> {
        const F: &str = "fmi2GetBooleanStatus";
        self.usable(F)?;
        let mut v = 0;
        // SAFETY: live component; `v` is a valid out-pointer.
        let s = unsafe { (self.fns.get_boolean_status)(self.component, kind.raw(), &mut v) };
        self.check(F, s)?;
        Ok(v != 0)
    }

    /// `fmi2GetStringStatus`.
    pub fn get_string_status(&mut self, kind: StatusKind) -> Result<String, Error> {
        const F: &str = "fmi2GetStringStatus";
        self.usable(F)?;
        let mut v = std::ptr::null();
        // SAFETY: live component; `v` is a valid out-pointer.
        let s = unsafe { (self.fns.get_string_status)(self.component, kind.raw(), &mut v) };
        self.check(F, s)?;
        Ok(if v.is_null() {
            String::new()
        } else {
            // SAFETY: on fmi2OK a NUL-terminated string valid until the FMU's next call.
            unsafe { CStr::from_ptr(v) }.to_string_lossy().into_owned()
        })
    }

    /// Frees the states whose handles were dropped since the last state operation.
    fn reap_states(&mut self) {
        let dead = std::mem::take(&mut *self.graveyard.lock().unwrap_or_else(|e| e.into_inner()));
        for addr in dead {
            let mut p = addr as ffi::FmuStatePtr;
            // SAFETY: `p` came from this component's fmi2GetFMUstate and was not freed: its
            // handle pushed it here exactly once, on drop. A failure is only logged.
            let s = unsafe { (self.fns.free_fmu_state)(self.component, &mut p) };
            let _ = self.check("fmi2FreeFMUstate", s);
        }
    }

    fn own(&self, function: &'static str, state: &FmuState) -> Result<(), Error> {
        if state.owner == self.id {
            Ok(())
        } else {
            Err(self.usage(function, "the FMU state belongs to another instance".into()))
        }
    }

    /// `fmi2GetFMUstate` into a new state.
    pub fn get_fmu_state(&mut self) -> Result<FmuState, Error> {
        const F: &str = "fmi2GetFMUstate";
        self.usable(F)?;
        self.reap_states();
        let mut p: ffi::FmuStatePtr = std::ptr::null_mut();
        // SAFETY: live component; a NULL `p` asks the FMU for a new state.
        let s = unsafe { (self.fns.get_fmu_state)(self.component, &mut p) };
        let state = FmuState {
            ptr: p as usize,
            owner: self.id,
            graveyard: self.graveyard.clone(),
            shadow: None,
        };
        self.check(F, s)?;
        Ok(state)
    }

    /// `fmi2GetFMUstate` overwriting an existing state (no new allocation in the FMU).
    pub fn update_fmu_state(&mut self, state: &mut FmuState) -> Result<(), Error> {
        const F: &str = "fmi2GetFMUstate";
        self.usable(F)?;
        self.own(F, state)?;
        let mut p = state.ptr as ffi::FmuStatePtr;
        // SAFETY: live component; `p` is a state of this component, which FMI 2.0 lets the
        // FMU update in place.
        let s = unsafe { (self.fns.get_fmu_state)(self.component, &mut p) };
        state.ptr = p as usize;
        self.check(F, s)
    }

    /// `fmi2SetFMUstate`: roll back (or forward) to `state`.
    pub fn set_fmu_state(&mut self, state: &FmuState) -> Result<(), Error> {
        const F: &str = "fmi2SetFMUstate";
        self.usable(F)?;
        self.own(F, state)?;
        self.reap_states();
        // SAFETY: live component; `state` is a live state of this component.
        let s = unsafe { (self.fns.set_fmu_state)(self.component, state.ptr as ffi::FmuStatePtr) };
        self.check(F, s)
    }

    /// `fmi2FreeFMUstate` now, rather than at the next state operation.
    pub fn free_fmu_state(&mut self, mut state: FmuState) -> Result<(), Error> {
        const F: &str = "fmi2FreeFMUstate";
        self.usable(F)?;
        self.own(F, &state)?;
        let mut p = std::mem::replace(&mut state.ptr, 0) as ffi::FmuStatePtr;
        // SAFETY: live component; `p` is a live state of this component, and zeroing the
        // handle keeps its Drop from freeing it a second time.
        let s = unsafe { (self.fns.free_fmu_state)(self.component, &mut p) };
        self.check(F, s)
    }

    /// `fmi2SerializedFMUstateSize` + `fmi2SerializeFMUstate`.
    pub fn serialize_fmu_state(&mut self, state: &FmuState) -> Result<Vec<u8>, Error> {
        self.usable("fmi2SerializeFMUstate")?;
        self.own("fmi2SerializeFMUstate", state)?;
        let p = state.ptr as ffi::FmuStatePtr;
        let mut size = 0usize;
        // SAFETY: live component and state; `size` is a valid out-pointer.
        let s = unsafe { (self.fns.serialized_fmu_state_size)(self.component, p, &mut size) };
        self.check("fmi2SerializedFMUstateSize", s)?;
        let mut bytes = vec![0u8; size];
        // SAFETY: `bytes` has the `size` bytes the FMU asked for.
        let s = unsafe {
            (self.fns.serialize_fmu_state)(self.component, p, bytes.as_mut_ptr().cast(), size)
        };
        self.check("fmi2SerializeFMUstate", s)?;
        Ok(bytes)
    }

    /// `fmi2DeSerializeFMUstate` into a new state.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<FmuState, Error> {
        const F: &str = "fmi2DeSerializeFMUstate";
        self.usable(F)?;
        self.reap_states();
        let mut p: ffi::FmuStatePtr = std::ptr::null_mut();
        // SAFETY: live component; `bytes` is readable for its length; NULL `p` asks for a
        // new state.
        let s = unsafe {
            (self.fns.de_serialize_fmu_state)(
                self.component,
                bytes.as_ptr().cast(),
                bytes.len(),
                &mut p,
            )
        };
        let state = FmuState {
            ptr: p as usize,
            owner: self.id,
            graveyard: self.graveyard.clone(),
            shadow: None,
        };
        self.check(F, s)?;
        Ok(state)
    }
}

impl Drop for Instance2 {
    fn drop(&mut self) {
        if self.phase != Phase::Fatal {
            if self.phase == Phase::Initialized {
                // SAFETY: live component; FMI 2.0 wants fmi2Terminate before freeing an
                // initialized instance. Its status no longer matters.
                unsafe { (self.fns.terminate)(self.component) };
            }
            self.reap_states();
            // SAFETY: live component, freed exactly once; nothing uses it afterwards. The log
            // and callbacks it may still use are fields, dropped only after this body.
            unsafe { (self.fns.free_instance)(self.component) };
        }
        self.fmu.inner.live_instances.fetch_sub(1, Ordering::AcqRel);
    }
}

impl std::fmt::Debug for Instance2 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("model", &self.fmu.inner.md.model_name)
            .field("phase", &self.phase)
            .field("time", &self.time)
            .finish_non_exhaustive()
    }
}
