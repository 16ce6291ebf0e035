//! The FMI 3.0 implementation of [`crate::Instance`]: the FMI 2.0-style scalar calls mapped
//! onto FMI 3.0's whole-array calls, and FMI 2.0's state machine onto FMI 3.0's.
//!
//! - `enter_initialization_mode` only records that initialization is due: callers set
//!   parameters after it, and FMI 3.0 structural parameters can only be set in Configuration
//!   Mode, entered from Instantiated. While initialization is pending, a set goes to the FMU at
//!   once (in Instantiated), a structural parameter's wrapped in fmi3EnterConfigurationMode /
//!   fmi3ExitConfigurationMode; the first get, `exit_initialization_mode`, `terminate` or
//!   `get_fmu_state` calls fmi3EnterInitializationMode first, with the experiment that
//!   `setup_experiment` recorded.
//! - Every variable has a shadow copy of its values (from its start values, updated by every
//!   set and get through this instance). Setting elements patches the shadow and sends the whole
//!   array; getting fetches whole arrays into the shadows and picks the elements. A changed
//!   structural parameter resizes the shadows of the arrays it sizes.

use std::ffi::{c_char, CStr, CString};
use std::sync::Arc;

use crate::ffi3::{Fmi3Instance, Functions3};
use crate::fmu::Api;
use crate::layout3::{element_label, Dim3, Layout3, MAX_ELEMENTS};
use crate::log::{fmi3_log_message, Env3, LogShared, Status};
use crate::session::{
    call_fns, usage_before, Backend, Calls, Experiment, Names, Phase, Raw, Session, StatusKind,
};
use crate::values::{Snapshot, Values};
use crate::{Error, Fmu, ModelDescription, Result};

const NAMES: Names = Names {
    set_debug_logging: "fmi3SetDebugLogging",
    exit_initialization_mode: "fmi3ExitInitializationMode",
    terminate: "fmi3Terminate",
    reset: "fmi3Reset",
    get_fmu_state: "fmi3GetFMUState",
    set_fmu_state: "fmi3SetFMUState",
    free_fmu_state: "fmi3FreeFMUState",
    serialized_fmu_state_size: "fmi3SerializedFMUStateSize",
    serialize_fmu_state: "fmi3SerializeFMUState",
    deserialize_fmu_state: "fmi3DeserializeFMUState",
};

/// An FMI 3.0 instance, the functions of its binary and the shadow values of its variables.
pub(crate) struct Instance3 {
    instance: Fmi3Instance,
    fns: Functions3,
    calls: Calls<u8>,
    /// For the scalar view of the model description (names, derivatives) and its layout.
    fmu: Fmu,
    layout: Arc<Layout3>,
    /// The FMU may use this pointer until fmi3FreeInstance: boxed, so its address is stable.
    env: Box<Env3>,
    experiment: Experiment,
    /// Per variable of the layout: its current values and dimensions.
    shadow: Vec<Values>,
    dims: Vec<Vec<usize>>,
    /// Scratch: variables touched by the current call (epoch marks) and located elements.
    touched_epoch: Vec<u32>,
    epoch: u32,
    located: Vec<(usize, usize)>,
    last_successful_time: f64,
    terminated: bool,
}

// SAFETY: as for the FMI 2.0 instance: FMI 3.0 requires only that one instance's functions are
// not called concurrently; every FFI call takes `&mut self` and the type is not `Sync`. The
// raw pointers point to memory of the FMU or of this instance, tied to no thread.
unsafe impl Send for Instance3 {}

impl Instance3 {
    /// fmi3InstantiateCoSimulation, and the session of the new instance.
    pub(crate) fn new(
        fmu: &Fmu,
        name: &str,
        token: &str,
        logging_on: bool,
    ) -> Result<(Session, Instance3)> {
        const F: &str = "fmi3InstantiateCoSimulation";
        let inner = &fmu.inner;
        let usage = usage_before(name, F);
        let fns = match &inner.api {
            Api::V3(f) => *f,
            Api::V2(_) => return Err(usage("not an FMI 3.0 FMU")),
        };
        let layout = inner
            .md
            .fmi3
            .clone()
            .ok_or_else(|| usage("the model description is not FMI 3.0"))?;
        let c_name = CString::new(name).map_err(|_| usage("instance name contains NUL"))?;
        let c_token = CString::new(token).map_err(|_| usage("instantiation token contains NUL"))?;
        let c_resources = CString::new(inner.resource_uri.as_str())
            .map_err(|_| usage("resource path contains NUL"))?;
        Session::claim(fmu)?;
        let log = Arc::new(LogShared::default());
        let env = Box::new(Env3 {
            log: log.clone(),
            name: name.to_string(),
        });
        let env_ptr = &*env as *const Env3 as *mut std::ffi::c_void;
        // SAFETY: the strings are NUL-terminated and outlive the call (the FMU copies what it
        // keeps); `env` lives in the Instance until after fmi3FreeInstance; no intermediate
        // variables (NULL, 0) and no intermediate-update callback, as FMI 3.0 allows.
        let instance = unsafe {
            (fns.instantiate_co_simulation)(
                c_name.as_ptr(),
                c_token.as_ptr(),
                c_resources.as_ptr(),
                false,
                logging_on,
                false,
                false,
                std::ptr::null(),
                0,
                env_ptr,
                Some(fmi3_log_message),
                None,
            )
        };
        let session = Session::start(fmu, (name, token, F), log, !instance.is_null())?;
        let (shadow, dims) = initial_values(&layout);
        let n = layout.vars.len();
        let backend = Instance3 {
            instance,
            fns,
            // SAFETY: a live instance (Session::start refused NULL) of the binary of `fns`,
            // freed only by the core's last call.
            calls: unsafe { Calls::new(instance, call_fns!(fns, deserialize_fmu_state), &NAMES) },
            fmu: fmu.clone(),
            layout,
            env,
            experiment: (None, 0.0, None),
            shadow,
            dims,
            touched_epoch: vec![0; n],
            epoch: 0,
            located: Vec::new(),
            last_successful_time: 0.0,
            terminated: false,
        };
        Ok((session, backend))
    }

    fn model_description(&self) -> &ModelDescription {
        &self.fmu.inner.md
    }

    fn usage(&self, function: &'static str, reason: String) -> Error {
        Error::Usage {
            instance: self.env.name.clone(),
            function,
            reason,
        }
    }

    fn not_in_fmi3(&self, function: &'static str, hint: &'static str) -> Error {
        Error::NotInFmi3 {
            instance: self.env.name.clone(),
            function,
            hint,
        }
    }

    /// The variable and the element's position in its current array, for scalar `vr`.
    fn locate(&self, function: &'static str, vr: u32) -> Result<(usize, usize)> {
        let Some(s) = self.layout.scalars.get(vr as usize) else {
            return Err(self.usage(function, format!("no variable has value reference {vr}")));
        };
        let var = &self.layout.vars[s.var];
        let cur = &self.dims[s.var];
        if *cur == var.view_dims {
            return Ok((s.var, s.elem));
        }
        // Row-major indices of the element in the view's dimensions, then in the current ones.
        let mut idx = vec![0usize; var.view_dims.len()];
        let mut r = s.elem;
        for k in (0..idx.len()).rev() {
            let d = var.view_dims[k].max(1);
            idx[k] = r % d;
            r /= d;
        }
        if idx.iter().zip(cur).any(|(i, d)| i >= d) {
            return Err(Error::BeyondArraySize {
                instance: self.env.name.clone(),
                function,
                element: format!("{}[{}]", var.name, element_label(&var.view_dims, s.elem)),
                variable: var.name.clone(),
                size: dims_label(cur),
            });
        }
        Ok((s.var, idx.iter().zip(cur).fold(0, |a, (i, d)| a * d + i)))
    }

    fn next_epoch(&mut self) -> u32 {
        self.epoch = self.epoch.wrapping_add(1);
        if self.epoch == 0 {
            self.touched_epoch.iter_mut().for_each(|e| *e = 0);
            self.epoch = 1;
        }
        self.epoch
    }

    /// The scalar view's name of `vr`.
    fn scalar_name(&self, vr: u32) -> String {
        self.fmu
            .inner
            .md
            .variables
            .get(vr as usize)
            .map_or_else(|| vr.to_string(), |v| v.name.clone())
    }

    /// Sends variable `var`'s whole shadow to the FMU.
    fn send(&mut self, ses: &mut Session, var: usize) -> Result<()> {
        let vr = [self.layout.vars[var].vr];
        let (inst, f) = (self.instance, &self.fns);
        macro_rules! put {
            ($fn:ident, $name:literal, $b:expr) => {
                // SAFETY: live instance; one value reference and `len` values, the whole
                // array at its current size, as fmi3Set* requires.
                ($name, unsafe {
                    (f.$fn)(inst, vr.as_ptr(), 1, $b.as_ptr(), $b.len())
                })
            };
        }
        let (name, s) = match &self.shadow[var] {
            Values::F32(b) => put!(set_float32, "fmi3SetFloat32", b),
            Values::F64(b) => put!(set_float64, "fmi3SetFloat64", b),
            Values::I8(b) => put!(set_int8, "fmi3SetInt8", b),
            Values::U8(b) => put!(set_uint8, "fmi3SetUInt8", b),
            Values::I16(b) => put!(set_int16, "fmi3SetInt16", b),
            Values::U16(b) => put!(set_uint16, "fmi3SetUInt16", b),
            Values::I32(b) => put!(set_int32, "fmi3SetInt32", b),
            Values::U32(b) => put!(set_uint32, "fmi3SetUInt32", b),
            Values::I64(b) => put!(set_int64, "fmi3SetInt64", b),
            Values::U64(b) => put!(set_uint64, "fmi3SetUInt64", b),
            Values::Bool(b) => put!(set_boolean, "fmi3SetBoolean", b),
            Values::Str(b) => {
                let ptrs: Vec<*const c_char> = b.iter().map(|c| c.as_ptr()).collect();
                put!(set_string, "fmi3SetString", ptrs)
            }
        };
        ses.check(name, s)
    }

    /// Fetches variable `var`'s whole array from the FMU into its shadow.
    fn fetch(&mut self, ses: &mut Session, var: usize) -> Result<()> {
        let vr = [self.layout.vars[var].vr];
        let (inst, f) = (self.instance, self.fns);
        macro_rules! get {
            ($fn:ident, $name:literal, $b:expr) => {
                // SAFETY: live instance; the buffer has room for the whole array at its
                // current size, which is what fmi3Get* writes for one value reference.
                ($name, unsafe {
                    (f.$fn)(inst, vr.as_ptr(), 1, $b.as_mut_ptr(), $b.len())
                })
            };
        }
        let (name, s) = match &mut self.shadow[var] {
            Values::F32(b) => get!(get_float32, "fmi3GetFloat32", b),
            Values::F64(b) => get!(get_float64, "fmi3GetFloat64", b),
            Values::I8(b) => get!(get_int8, "fmi3GetInt8", b),
            Values::U8(b) => get!(get_uint8, "fmi3GetUInt8", b),
            Values::I16(b) => get!(get_int16, "fmi3GetInt16", b),
            Values::U16(b) => get!(get_uint16, "fmi3GetUInt16", b),
            Values::I32(b) => get!(get_int32, "fmi3GetInt32", b),
            Values::U32(b) => get!(get_uint32, "fmi3GetUInt32", b),
            Values::I64(b) => get!(get_int64, "fmi3GetInt64", b),
            Values::U64(b) => get!(get_uint64, "fmi3GetUInt64", b),
            Values::Bool(b) => {
                let r = get!(get_boolean, "fmi3GetBoolean", b);
                // A C bool is 0 or 1; normalise anything else the FMU wrote.
                b.iter_mut().for_each(|x| *x = u8::from(*x != 0));
                r
            }
            Values::Str(b) => {
                let mut ptrs: Vec<*const c_char> = vec![std::ptr::null(); b.len()];
                let r = get!(get_string, "fmi3GetString", ptrs);
                if r.1 == 0 {
                    for (dst, p) in b.iter_mut().zip(&ptrs) {
                        *dst = if p.is_null() {
                            CString::default()
                        } else {
                            // SAFETY: on fmi3OK the FMU filled in NUL-terminated strings,
                            // valid until its next call; copied at once.
                            unsafe { CStr::from_ptr(*p) }.to_owned()
                        };
                    }
                }
                r
            }
        };
        ses.check(name, s)
    }

    /// Fetches every variable of `vrs` once and records where each element is in `located`.
    fn get_prepare(&mut self, s: &mut Session, function: &'static str, vrs: &[u32]) -> Result<()> {
        s.usable(function)?;
        self.ensure_initialization(s)?;
        let epoch = self.next_epoch();
        let mut located = std::mem::take(&mut self.located);
        located.clear();
        let result = (|| {
            for &vr in vrs {
                let (var, idx) = self.locate(function, vr)?;
                located.push((var, idx));
                if self.touched_epoch[var] != epoch {
                    self.touched_epoch[var] = epoch;
                    self.fetch(s, var)?;
                }
            }
            Ok(())
        })();
        self.located = located;
        result
    }

    fn wrong_type(&self, function: &'static str, vr: u32, want: &str) -> Error {
        let var = self
            .layout
            .scalars
            .get(vr as usize)
            .map_or("?", |s| self.layout.vars[s.var].type_name);
        self.usage(
            function,
            format!("{} is a {var} variable, not {want}", self.scalar_name(vr)),
        )
    }

    /// Checks that every `vrs` is of a type `ok` accepts, before anything is sent or fetched.
    fn check_types(
        &self,
        function: &'static str,
        vrs: &[u32],
        want: &str,
        ok: fn(&Values) -> bool,
    ) -> Result<()> {
        for &vr in vrs {
            match self.layout.scalars.get(vr as usize) {
                Some(s) if ok(&self.shadow[s.var]) => {}
                Some(_) => return Err(self.wrong_type(function, vr, want)),
                None => {
                    return Err(
                        self.usage(function, format!("no variable has value reference {vr}"))
                    )
                }
            }
        }
        Ok(())
    }

    /// Patches the shadows with `patch(values, element, k)` for each `vrs[k]` and sends the
    /// arrays touched; structural parameters first, inside Configuration Mode, resizing the
    /// arrays they size.
    fn set_with(
        &mut self,
        s: &mut Session,
        function: &'static str,
        vrs: &[u32],
        patch: &mut dyn FnMut(&mut Values, usize, usize) -> Result<(), &'static str>,
        show: &dyn Fn(usize) -> String,
    ) -> Result<()> {
        s.usable(function)?;
        let structural = |me: &Self, vr: u32| {
            me.layout
                .scalars
                .get(vr as usize)
                .is_some_and(|s| me.layout.vars[s.var].structural)
        };
        if vrs.iter().any(|&vr| structural(self, vr)) {
            self.set_structural(s, function, vrs, patch, show)?;
        }
        let epoch = self.next_epoch();
        let mut touched = Vec::new();
        for (k, &vr) in vrs.iter().enumerate() {
            if structural(self, vr) {
                continue;
            }
            let (var, idx) = self.locate(function, vr)?;
            if let Err(target) = patch(&mut self.shadow[var], idx, k) {
                return Err(self.out_of_range(function, vr, show(k), target));
            }
            if self.touched_epoch[var] != epoch {
                self.touched_epoch[var] = epoch;
                touched.push(var);
            }
        }
        for var in touched {
            self.send(s, var)?;
        }
        Ok(())
    }

    fn out_of_range(
        &self,
        function: &'static str,
        vr: u32,
        value: String,
        target: &'static str,
    ) -> Error {
        Error::OutOfRange {
            instance: self.env.name.clone(),
            function,
            variable: self.scalar_name(vr),
            value,
            target,
        }
    }

    fn set_structural(
        &mut self,
        ses: &mut Session,
        function: &'static str,
        vrs: &[u32],
        patch: &mut dyn FnMut(&mut Values, usize, usize) -> Result<(), &'static str>,
        show: &dyn Fn(usize) -> String,
    ) -> Result<()> {
        if ses.phase == Phase::Initialization {
            let vr = vrs
                .iter()
                .copied()
                .find(|&vr| {
                    self.layout
                        .scalars
                        .get(vr as usize)
                        .is_some_and(|s| self.layout.vars[s.var].structural)
                })
                .unwrap_or_default();
            return Err(self.usage(
                function,
                format!(
                    "{} is a structural parameter, which FMI 3.0 sets only in Configuration Mode: before initialization or between steps",
                    self.scalar_name(vr)
                ),
            ));
        }
        let mut params = Vec::new();
        let saved_shadow = self.shadow.clone();
        for (k, &vr) in vrs.iter().enumerate() {
            let Some(s) = self.layout.scalars.get(vr as usize).copied() else {
                continue;
            };
            if !self.layout.vars[s.var].structural {
                continue;
            }
            let (var, idx) = self.locate(function, vr)?;
            if let Err(target) = patch(&mut self.shadow[var], idx, k) {
                self.shadow = saved_shadow;
                return Err(self.out_of_range(function, vr, show(k), target));
            }
            if !params.contains(&var) {
                params.push(var);
            }
        }
        // The new sizes, checked before the FMU sees the values.
        let mut resized = Vec::new();
        for &p in &params {
            for &a in &self.layout.vars[p].sizes {
                match self.current_dims(a) {
                    Ok(d) => resized.push((a, d)),
                    Err(reason) => {
                        self.shadow = saved_shadow;
                        return Err(self.usage(function, reason));
                    }
                }
            }
        }
        const ENTER: &str = "fmi3EnterConfigurationMode";
        const EXIT: &str = "fmi3ExitConfigurationMode";
        // SAFETY: live instance.
        let s = unsafe { (self.fns.enter_configuration_mode)(self.instance) };
        if let Err(e) = ses.check(ENTER, s) {
            self.shadow = saved_shadow;
            return Err(e);
        }
        for &p in &params {
            self.send(ses, p)?;
        }
        // SAFETY: live instance, in Configuration Mode.
        let s = unsafe { (self.fns.exit_configuration_mode)(self.instance) };
        ses.check(EXIT, s)?;
        for (a, d) in resized {
            let var = &self.layout.vars[a];
            self.shadow[a] = Values::remap(&self.shadow[a], &var.start, &self.dims[a], &d);
            self.dims[a] = d;
        }
        Ok(())
    }

    /// Variable `a`'s dimensions from the structural parameters' shadow values.
    fn current_dims(&self, a: usize) -> Result<Vec<usize>, String> {
        let var = &self.layout.vars[a];
        let mut dims = Vec::with_capacity(var.dims.len());
        for d in &var.dims {
            dims.push(match *d {
                Dim3::Fixed(n) => n,
                Dim3::Param(p) => {
                    let param = &self.layout.vars[p];
                    let n = self.shadow[p].int(0).unwrap_or(0);
                    usize::try_from(n)
                        .ok()
                        .filter(|&n| n <= MAX_ELEMENTS)
                        .ok_or_else(|| {
                            format!(
                                "{} = {n} would size {} beyond 0..={MAX_ELEMENTS}",
                                param.name, var.name
                            )
                        })?
                }
            });
        }
        match dims.iter().try_fold(1usize, |a, &d| a.checked_mul(d)) {
            Some(n) if n <= MAX_ELEMENTS => Ok(dims),
            _ => Err(format!(
                "{} would have more than {MAX_ELEMENTS} elements",
                var.name
            )),
        }
    }

    /// The real-valued scalars of `vrs` (Float64 or Float32 variables), checked.
    fn reals(&self, s: &Session, f: &'static str, vrs: &[u32], n: usize) -> Result<()> {
        s.same_len(f, vrs.len(), n)?;
        self.check_types(f, vrs, "Real", |v| {
            matches!(v, Values::F64(_) | Values::F32(_))
        })
    }
}

impl Backend for Instance3 {
    fn raw(&self) -> &dyn Raw {
        &self.calls
    }

    /// Records the experiment for fmi3EnterInitializationMode (FMI 3.0 has no
    /// fmi3SetupExperiment).
    fn setup_experiment(&mut self, s: &mut Session, experiment: Experiment) -> Result<()> {
        s.usable("fmi3EnterInitializationMode")?;
        self.experiment = experiment;
        s.time = experiment.1;
        Ok(())
    }

    /// Only records that initialization is due, unless out of order: then the FMU is asked at
    /// once, to say what is wrong.
    fn enter_initialization_mode(&mut self, s: &mut Session) -> Result<()> {
        s.usable("fmi3EnterInitializationMode")?;
        let in_order = s.phase == Phase::Instantiated;
        s.phase = Phase::PendingInit;
        if in_order {
            Ok(())
        } else {
            self.ensure_initialization(s)
        }
    }

    /// fmi3EnterInitializationMode, if `enter_initialization_mode` left it pending.
    fn ensure_initialization(&mut self, s: &mut Session) -> Result<()> {
        if s.phase != Phase::PendingInit {
            return Ok(());
        }
        const F: &str = "fmi3EnterInitializationMode";
        let (tol, t0, stop) = self.experiment;
        // SAFETY: live instance, plain values.
        let status = unsafe {
            (self.fns.enter_initialization_mode)(
                self.instance,
                tol.is_some(),
                tol.unwrap_or(0.0),
                t0,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        };
        s.phase = Phase::Initialization;
        s.check(F, status)
    }

    fn after_reset(&mut self) {
        self.last_successful_time = 0.0;
        self.terminated = false;
        let (shadow, dims) = initial_values(&self.layout);
        self.shadow = shadow;
        self.dims = dims;
    }

    fn set_real(&mut self, s: &mut Session, vrs: &[u32], values: &[f64]) -> Result<()> {
        const F: &str = "fmi3SetFloat64";
        self.reals(s, F, vrs, values.len())?;
        self.set_with(s, F, vrs, &mut |b, i, k| b.set_real(i, values[k]), &|k| {
            values[k].to_string()
        })
    }

    fn get_real(&mut self, s: &mut Session, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        const F: &str = "fmi3GetFloat64";
        self.reals(s, F, vrs, values.len())?;
        self.get_prepare(s, F, vrs)?;
        for (out, &(var, idx)) in values.iter_mut().zip(&self.located) {
            *out = self.shadow[var].real(idx).unwrap_or_default();
        }
        Ok(())
    }

    fn set_integer(&mut self, s: &mut Session, vrs: &[u32], values: &[i32]) -> Result<()> {
        const F: &str = "fmi3SetInt32";
        s.same_len(F, vrs.len(), values.len())?;
        self.check_types(F, vrs, "Integer", Values::is_integer)?;
        self.set_with(s, F, vrs, &mut |b, i, k| b.set_int(i, values[k]), &|k| {
            values[k].to_string()
        })
    }

    fn get_integer(&mut self, s: &mut Session, vrs: &[u32], values: &mut [i32]) -> Result<()> {
        const F: &str = "fmi3GetInt32";
        s.same_len(F, vrs.len(), values.len())?;
        self.check_types(F, vrs, "Integer", Values::is_integer)?;
        self.get_prepare(s, F, vrs)?;
        for (k, &(var, idx)) in self.located.iter().enumerate() {
            let x = self.shadow[var].int(idx).unwrap_or_default();
            values[k] = match i32::try_from(x) {
                Ok(x) => x,
                Err(_) => {
                    return Err(self.out_of_range(F, vrs[k], x.to_string(), "an Integer (i32)"))
                }
            };
        }
        Ok(())
    }

    fn set_boolean(&mut self, s: &mut Session, vrs: &[u32], values: &[bool]) -> Result<()> {
        const F: &str = "fmi3SetBoolean";
        s.same_len(F, vrs.len(), values.len())?;
        self.check_types(F, vrs, "Boolean", |v| matches!(v, Values::Bool(_)))?;
        self.set_with(s, F, vrs, &mut |b, i, k| b.set_bool(i, values[k]), &|k| {
            values[k].to_string()
        })
    }

    fn get_boolean(&mut self, s: &mut Session, vrs: &[u32], values: &mut [bool]) -> Result<()> {
        const F: &str = "fmi3GetBoolean";
        s.same_len(F, vrs.len(), values.len())?;
        self.check_types(F, vrs, "Boolean", |v| matches!(v, Values::Bool(_)))?;
        self.get_prepare(s, F, vrs)?;
        for (out, &(var, idx)) in values.iter_mut().zip(&self.located) {
            *out = self.shadow[var].boolean(idx).unwrap_or_default();
        }
        Ok(())
    }

    fn set_string(&mut self, s: &mut Session, vrs: &[u32], values: &[&str]) -> Result<()> {
        const F: &str = "fmi3SetString";
        s.same_len(F, vrs.len(), values.len())?;
        self.check_types(F, vrs, "String", |v| matches!(v, Values::Str(_)))?;
        let owned = s.c_strings(F, values, "string")?;
        self.set_with(
            s,
            F,
            vrs,
            &mut |b, i, k| b.set_str(i, owned[k].clone()),
            &|k| format!("{:?}", values[k]),
        )
    }

    fn get_string(&mut self, s: &mut Session, vrs: &[u32]) -> Result<Vec<String>> {
        const F: &str = "fmi3GetString";
        self.check_types(F, vrs, "String", |v| matches!(v, Values::Str(_)))?;
        self.get_prepare(s, F, vrs)?;
        Ok(self
            .located
            .iter()
            .map(|&(var, idx)| self.shadow[var].string(idx).unwrap_or_default())
            .collect())
    }

    /// FMI 2.0's input derivatives through the inputs the FMU declares as their derivatives
    /// (`der(u)` with `derivative` = u): first order only.
    fn set_real_input_derivatives(
        &mut self,
        s: &mut Session,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<()> {
        let mut rates = Vec::with_capacity(vrs.len());
        for (&vr, &order) in vrs.iter().zip(orders) {
            let md = self.model_description();
            let name = || {
                md.variables
                    .get(vr as usize)
                    .map_or_else(|| format!("value reference {vr}"), |v| v.name.clone())
            };
            if order != 1 {
                return Err(Error::Usage {
                    instance: self.env.name.clone(),
                    function: "fmi2SetRealInputDerivatives",
                    reason: format!(
                        "derivative order {order} of {}: an FMI 3.0 FMU takes first derivatives only (inputs declared with `derivative`)",
                        name()
                    ),
                });
            }
            match md.input_derivative_of(vr) {
                Some(d) => rates.push(d),
                None => {
                    return Err(self.not_in_fmi3(
                        "fmi2SetRealInputDerivatives",
                        "the FMU declares no input that is this input's derivative",
                    ))
                }
            }
        }
        self.set_real(s, &rates, &values[..rates.len().min(values.len())])
    }

    fn get_real_output_derivatives(
        &mut self,
        _s: &mut Session,
        _vrs: &[u32],
        _orders: &[i32],
        _values: &mut [f64],
    ) -> Result<()> {
        Err(self.not_in_fmi3(
            "fmi2GetRealOutputDerivatives",
            "its successor fmi3GetOutputDerivatives is not bound by this importer",
        ))
    }

    fn get_directional_derivative(
        &mut self,
        _s: &mut Session,
        _unknowns: &[u32],
        _knowns: &[u32],
        _dv_known: &[f64],
        _dv_unknown: &mut [f64],
    ) -> Result<()> {
        Err(self.usage(
            "fmi3GetDirectionalDerivative",
            "not bound by this importer for FMI 3.0".into(),
        ))
    }

    /// terminateSimulation is an [`Error::TerminateRequested`], an early return (never
    /// allowed) a usage error.
    fn do_step(&mut self, s: &mut Session, t: f64, h: f64, no_set_prior: bool) -> Result<()> {
        const F: &str = "fmi3DoStep";
        s.usable(F)?;
        s.time = t;
        let mark = s.mark;
        let (mut event, mut terminate, mut early) = (0u8, 0u8, 0u8);
        let mut last = t;
        // SAFETY: live instance; the out-pointers are valid one-byte fmi3Booleans and an f64.
        let status = unsafe {
            (self.fns.do_step)(
                self.instance,
                t,
                h,
                no_set_prior,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        self.last_successful_time = last;
        self.terminated = terminate != 0;
        s.check(F, status)?;
        if terminate != 0 {
            s.time = last;
            return Err(Error::TerminateRequested {
                instance: s.name.clone(),
                time: last,
                log: s.log.since(mark),
            });
        }
        if early != 0 {
            s.time = last;
            return Err(s.usage(
                F,
                format!("returned early at t={last} although early return was not allowed"),
            ));
        }
        s.time = t + h;
        Ok(())
    }

    fn cancel_step(&mut self, _s: &mut Session) -> Result<()> {
        Err(self.not_in_fmi3("fmi2CancelStep", "fmi3DoStep never runs asynchronously"))
    }

    fn get_status(&mut self, _s: &mut Session, _kind: StatusKind) -> Result<Status> {
        Err(self.not_in_fmi3("fmi2GetStatus", "fmi3DoStep returns its status"))
    }

    /// `LastSuccessfulTime` from the last fmi3DoStep.
    fn get_real_status(&mut self, _s: &mut Session, kind: StatusKind) -> Result<f64> {
        match kind {
            StatusKind::LastSuccessfulTime => Ok(self.last_successful_time),
            _ => Err(self.not_in_fmi3(
                "fmi2GetRealStatus",
                "only LastSuccessfulTime, from fmi3DoStep, is answered",
            )),
        }
    }

    fn get_integer_status(&mut self, _s: &mut Session, _kind: StatusKind) -> Result<i32> {
        Err(self.not_in_fmi3("fmi2GetIntegerStatus", ""))
    }

    /// `Terminated`: whether the last fmi3DoStep asked to terminate the simulation.
    fn get_boolean_status(&mut self, _s: &mut Session, kind: StatusKind) -> Result<bool> {
        match kind {
            StatusKind::Terminated => Ok(self.terminated),
            _ => Err(self.not_in_fmi3(
                "fmi2GetBooleanStatus",
                "only Terminated, from fmi3DoStep, is answered",
            )),
        }
    }

    fn get_string_status(&mut self, _s: &mut Session, _kind: StatusKind) -> Result<String> {
        Err(self.not_in_fmi3("fmi2GetStringStatus", ""))
    }

    fn snapshot(&self) -> Option<Box<Snapshot>> {
        Some(Box::new(Snapshot {
            shadow: self.shadow.clone(),
            dims: self.dims.clone(),
        }))
    }

    fn restore(&mut self, snapshot: &Snapshot) {
        self.shadow.clone_from(&snapshot.shadow);
        self.dims.clone_from(&snapshot.dims);
    }

    fn raw_set_debug_logging(&mut self, on: bool, categories: &[*const c_char]) -> i32 {
        // SAFETY: live instance; `categories` holds valid strings for the call.
        unsafe {
            (self.fns.set_debug_logging)(self.instance, on, categories.len(), categories.as_ptr())
        }
    }
}

/// The shadows and dimensions right after instantiation: from the start values.
fn initial_values(layout: &Layout3) -> (Vec<Values>, Vec<Vec<usize>>) {
    let shadow = layout
        .vars
        .iter()
        .map(|v| Values::initial(&v.start, v.view_dims.iter().product()))
        .collect();
    let dims = layout.vars.iter().map(|v| v.view_dims.clone()).collect();
    (shadow, dims)
}

/// "3" or "2x3".
fn dims_label(dims: &[usize]) -> String {
    dims.iter()
        .map(|d| d.to_string())
        .collect::<Vec<_>>()
        .join("x")
}
