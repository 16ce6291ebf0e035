//! The FMI 2.0 [`Backend`]: every call maps to the FMI 2.0 function of the same name.

use std::ffi::{c_char, c_void, CString};
use std::sync::Arc;

use fmi2_types::{fmi2GetStatusValueTYPE, fmi2GetValuesTYPE, fmi2SetValuesTYPE};

use crate::ffi::{self, CallbackFunctions, Component, Functions, FMI2_FALSE};
use crate::fmu::Api;
use crate::log::{LogShared, Status};
use crate::session::{
    call_fns, owned_string, usage_before, Backend, Calls, Experiment, Names, Phase, Raw, Session,
    StatusKind,
};
use crate::{Fmu, Result};

const NAMES: Names = Names {
    set_debug_logging: "fmi2SetDebugLogging",
    exit_initialization_mode: "fmi2ExitInitializationMode",
    terminate: "fmi2Terminate",
    reset: "fmi2Reset",
    get_fmu_state: "fmi2GetFMUstate",
    set_fmu_state: "fmi2SetFMUstate",
    free_fmu_state: "fmi2FreeFMUstate",
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize",
    serialize_fmu_state: "fmi2SerializeFMUstate",
    deserialize_fmu_state: "fmi2DeSerializeFMUstate",
};

/// An FMI 2.0 component and the functions of its binary.
pub(crate) struct Instance2 {
    component: Component,
    /// Copied from the Fmu so a call costs one load less; valid while the session's Fmu lives.
    fns: Functions,
    calls: Calls<c_char>,
    /// FMI 2.0 lets the FMU keep the pointer to this struct until fmi2FreeInstance: boxed so
    /// its address is stable, never read on this side.
    _callbacks: Box<CallbackFunctions>,
}

// SAFETY: FMI 2.0 requires only that the functions of one instance are not called concurrently
// (calls from different threads one after the other are allowed). Every FFI call here takes
// `&mut self`, and `Instance` is not `Sync`, so moving it to another thread can never produce
// concurrent calls. The raw pointers (component, callback environment) point to memory owned
// by the FMU or by this instance, neither tied to a thread.
unsafe impl Send for Instance2 {}

impl Instance2 {
    /// fmi2Instantiate, and the session of the new component.
    pub(crate) fn new(
        fmu: &Fmu,
        name: &str,
        guid: &str,
        logging_on: bool,
    ) -> Result<(Session, Instance2)> {
        const F: &str = "fmi2Instantiate";
        let inner = &fmu.inner;
        let usage = usage_before(name, F);
        let c_name = CString::new(name).map_err(|_| usage("instance name contains NUL"))?;
        let c_guid = CString::new(guid).map_err(|_| usage("GUID contains NUL"))?;
        let c_resources = CString::new(inner.resource_uri.as_str())
            .map_err(|_| usage("resource location contains NUL"))?;
        let fns = match &inner.api {
            Api::V2(f) => *f,
            Api::V3(_) => return Err(usage("not an FMI 2.0 FMU")),
        };
        Session::claim(fmu)?;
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
        let session = Session::start(fmu, (name, guid, F), log, !component.is_null())?;
        Ok((
            session,
            Instance2 {
                component,
                fns,
                // SAFETY: a live component (Session::start refused NULL) of the binary of
                // `fns`, freed only by the core's last call.
                calls: unsafe {
                    Calls::new(component, call_fns!(fns, de_serialize_fmu_state), &NAMES)
                },
                _callbacks: callbacks,
            },
        ))
    }

    /// fmi2Set* of `values`, one per value reference.
    #[inline]
    fn set<T>(
        &mut self,
        s: &mut Session,
        function: &'static str,
        f: fmi2SetValuesTYPE<T>,
        vrs: &[u32],
        values: &[T],
    ) -> Result<()> {
        s.usable(function)?;
        s.same_len(function, vrs.len(), values.len())?;
        // SAFETY: live component; both slices have `vrs.len()` elements.
        let status = unsafe { f(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        s.check(function, status)
    }

    /// fmi2Get* into `values`, one per value reference.
    #[inline]
    fn get<T>(
        &mut self,
        s: &mut Session,
        function: &'static str,
        f: fmi2GetValuesTYPE<T>,
        vrs: &[u32],
        values: &mut [T],
    ) -> Result<()> {
        s.usable(function)?;
        s.same_len(function, vrs.len(), values.len())?;
        // SAFETY: live component; `values` has room for `vrs.len()` elements.
        let status = unsafe { f(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        s.check(function, status)
    }

    /// fmi2Get*Status of `kind`, starting from `value`.
    fn status<T>(
        &mut self,
        s: &mut Session,
        function: &'static str,
        f: fmi2GetStatusValueTYPE<T>,
        kind: StatusKind,
        mut value: T,
    ) -> Result<T> {
        s.usable(function)?;
        // SAFETY: live component; `value` is a valid out-pointer.
        let status = unsafe { f(self.component, kind.raw(), &mut value) };
        s.check(function, status)?;
        Ok(value)
    }
}

impl Backend for Instance2 {
    fn raw(&self) -> &dyn Raw {
        &self.calls
    }

    fn setup_experiment(&mut self, s: &mut Session, experiment: Experiment) -> Result<()> {
        const F: &str = "fmi2SetupExperiment";
        s.usable(F)?;
        let (tolerance, start_time, stop_time) = experiment;
        s.time = start_time;
        // SAFETY: live component, plain values.
        let status = unsafe {
            (self.fns.setup_experiment)(
                self.component,
                i32::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start_time,
                i32::from(stop_time.is_some()),
                stop_time.unwrap_or(0.0),
            )
        };
        s.check(F, status)
    }

    fn enter_initialization_mode(&mut self, s: &mut Session) -> Result<()> {
        const F: &str = "fmi2EnterInitializationMode";
        s.usable(F)?;
        // SAFETY: live component.
        let status = unsafe { (self.fns.enter_initialization_mode)(self.component) };
        s.phase = Phase::Initialization;
        s.check(F, status)
    }

    #[inline]
    fn set_real(&mut self, s: &mut Session, vrs: &[u32], values: &[f64]) -> Result<()> {
        let f = self.fns.set_real;
        self.set(s, "fmi2SetReal", f, vrs, values)
    }

    #[inline]
    fn get_real(&mut self, s: &mut Session, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        let f = self.fns.get_real;
        self.get(s, "fmi2GetReal", f, vrs, values)
    }

    #[inline]
    fn set_integer(&mut self, s: &mut Session, vrs: &[u32], values: &[i32]) -> Result<()> {
        let f = self.fns.set_integer;
        self.set(s, "fmi2SetInteger", f, vrs, values)
    }

    #[inline]
    fn get_integer(&mut self, s: &mut Session, vrs: &[u32], values: &mut [i32]) -> Result<()> {
        let f = self.fns.get_integer;
        self.get(s, "fmi2GetInteger", f, vrs, values)
    }

    /// Through a stack buffer, 64 at a time: fmi2Boolean is a C int.
    fn set_boolean(&mut self, s: &mut Session, vrs: &[u32], values: &[bool]) -> Result<()> {
        const F: &str = "fmi2SetBoolean";
        s.usable(F)?;
        s.same_len(F, vrs.len(), values.len())?;
        let mut buf = [0i32; 64];
        for (vr, val) in vrs.chunks(buf.len()).zip(values.chunks(buf.len())) {
            for (b, v) in buf.iter_mut().zip(val) {
                *b = i32::from(*v);
            }
            self.set(s, F, self.fns.set_boolean, vr, &buf[..vr.len()])?;
        }
        Ok(())
    }

    fn get_boolean(&mut self, s: &mut Session, vrs: &[u32], values: &mut [bool]) -> Result<()> {
        const F: &str = "fmi2GetBoolean";
        s.usable(F)?;
        s.same_len(F, vrs.len(), values.len())?;
        let mut buf = [0i32; 64];
        for (vr, val) in vrs.chunks(buf.len()).zip(values.chunks_mut(buf.len())) {
            self.get(s, F, self.fns.get_boolean, vr, &mut buf[..vr.len()])?;
            for (v, b) in val.iter_mut().zip(&buf) {
                *v = *b != 0;
            }
        }
        Ok(())
    }

    fn set_string(&mut self, s: &mut Session, vrs: &[u32], values: &[&str]) -> Result<()> {
        const F: &str = "fmi2SetString";
        s.usable(F)?;
        s.same_len(F, vrs.len(), values.len())?;
        let owned = s.c_strings(F, values, "string")?;
        let ptrs: Vec<_> = owned.iter().map(|c| c.as_ptr()).collect();
        self.set(s, F, self.fns.set_string, vrs, &ptrs)
    }

    /// Copies the strings: the FMU's pointers die with its next call.
    fn get_string(&mut self, s: &mut Session, vrs: &[u32]) -> Result<Vec<String>> {
        let mut ptrs = vec![std::ptr::null(); vrs.len()];
        self.get(s, "fmi2GetString", self.fns.get_string, vrs, &mut ptrs)?;
        // SAFETY: on fmi2OK the FMU filled in NULL or NUL-terminated strings, valid until its
        // next call; copied at once.
        Ok(ptrs
            .into_iter()
            .map(|p| unsafe { owned_string(p) })
            .collect())
    }

    fn do_step(&mut self, s: &mut Session, t: f64, h: f64, no_set_prior: bool) -> Result<()> {
        const F: &str = "fmi2DoStep";
        s.usable(F)?;
        s.time = t;
        // SAFETY: live component, plain values.
        let status = unsafe { (self.fns.do_step)(self.component, t, h, i32::from(no_set_prior)) };
        s.check(F, status)?;
        s.time = t + h;
        Ok(())
    }

    fn set_real_input_derivatives(
        &mut self,
        s: &mut Session,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<()> {
        const F: &str = "fmi2SetRealInputDerivatives";
        s.usable(F)?;
        s.same_len(F, vrs.len(), values.len())?;
        s.same_len(F, vrs.len(), orders.len())?;
        // SAFETY: live component; all three slices have `vrs.len()` elements.
        let status = unsafe {
            (self.fns.set_real_input_derivatives)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_ptr(),
            )
        };
        s.check(F, status)
    }

    fn get_real_output_derivatives(
        &mut self,
        s: &mut Session,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Result<()> {
        const F: &str = "fmi2GetRealOutputDerivatives";
        s.usable(F)?;
        s.same_len(F, vrs.len(), values.len())?;
        s.same_len(F, vrs.len(), orders.len())?;
        // SAFETY: live component; all three slices have `vrs.len()` elements.
        let status = unsafe {
            (self.fns.get_real_output_derivatives)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_mut_ptr(),
            )
        };
        s.check(F, status)
    }

    fn get_directional_derivative(
        &mut self,
        s: &mut Session,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<()> {
        const F: &str = "fmi2GetDirectionalDerivative";
        s.usable(F)?;
        s.same_len(F, knowns.len(), dv_known.len())?;
        s.same_len(F, unknowns.len(), dv_unknown.len())?;
        // SAFETY: live component; slice lengths checked pairwise above.
        let status = unsafe {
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
        s.check(F, status)
    }

    fn cancel_step(&mut self, s: &mut Session) -> Result<()> {
        const F: &str = "fmi2CancelStep";
        s.usable(F)?;
        // SAFETY: live component.
        let status = unsafe { (self.fns.cancel_step)(self.component) };
        s.check(F, status)
    }

    fn get_status(&mut self, s: &mut Session, kind: StatusKind) -> Result<Status> {
        let f = self.fns.get_status;
        self.status(s, "fmi2GetStatus", f, kind, 0)
            .map(Status::from_raw)
    }

    fn get_real_status(&mut self, s: &mut Session, kind: StatusKind) -> Result<f64> {
        let f = self.fns.get_real_status;
        self.status(s, "fmi2GetRealStatus", f, kind, 0.0)
    }

    fn get_integer_status(&mut self, s: &mut Session, kind: StatusKind) -> Result<i32> {
        let f = self.fns.get_integer_status;
        self.status(s, "fmi2GetIntegerStatus", f, kind, 0)
    }

    fn get_boolean_status(&mut self, s: &mut Session, kind: StatusKind) -> Result<bool> {
        let f = self.fns.get_boolean_status;
        self.status(s, "fmi2GetBooleanStatus", f, kind, 0)
            .map(|v| v != 0)
    }

    fn get_string_status(&mut self, s: &mut Session, kind: StatusKind) -> Result<String> {
        let f = self.fns.get_string_status;
        let p = self.status(s, "fmi2GetStringStatus", f, kind, std::ptr::null())?;
        // SAFETY: on fmi2OK a NULL or NUL-terminated string valid until the FMU's next call.
        Ok(unsafe { owned_string(p) })
    }

    fn raw_set_debug_logging(&mut self, on: bool, categories: &[*const c_char]) -> i32 {
        // SAFETY: live component; `categories` holds valid strings for the call.
        unsafe {
            (self.fns.set_debug_logging)(
                self.component,
                i32::from(on),
                categories.len(),
                categories.as_ptr(),
            )
        }
    }
}
