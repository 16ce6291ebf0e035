//! A safe co-simulation instance: one API over FMI 2.0 (`instance2`) and FMI 3.0
//! (`instance3`) FMUs, the two [`Backend`]s of the importer core ([`Session`]).

use crate::instance2::Instance2;
use crate::instance3::Instance3;
use crate::log::{LogRecord, Status};
use crate::session::{Backend, Lone, Phase, Session};
pub use crate::session::{FmuState, StatusKind};
use crate::{Error, Fmu, ModelDescription};

/// A co-simulation instance of an [`Fmu`], FMI 2.0 or 3.0. Every method maps to one FMI 2.0
/// function (for FMI 3.0, to its FMI 3.0 counterparts: see the crate docs) and turns any status
/// other than OK into [`Error::Call`], which names the function, the communication time and
/// what the FMU logged during the call.
///
/// Dropping calls `fmi2Terminate` / `fmi3Terminate` if the instance is initialized and then
/// `fmi2FreeInstance` / `fmi3FreeInstance` (neither after a Fatal status, and no Terminate
/// after an Error status, as the state machines demand).
///
/// `Send` but not `Sync`: FMI allows an instance to be driven from any thread as long as its
/// calls never overlap, which `&mut self` on every call guarantees.
pub struct Instance {
    session: Session,
    backend: Box<dyn Backend>,
}

impl Instance {
    pub(crate) fn new(
        fmu: &Fmu,
        name: &str,
        guid: &str,
        logging_on: bool,
    ) -> Result<Instance, Error> {
        let (session, backend): (Session, Box<dyn Backend>) = if fmu.inner.md.is_fmi3() {
            let (s, b) = Instance3::new(fmu, name, guid, logging_on)?;
            (s, Box::new(b))
        } else {
            let (s, b) = Instance2::new(fmu, name, guid, logging_on)?;
            (s, Box::new(b))
        };
        Ok(Instance { session, backend })
    }

    pub fn name(&self) -> &str {
        &self.session.name
    }

    pub fn fmu(&self) -> &Fmu {
        &self.session.fmu
    }

    pub fn model_description(&self) -> &ModelDescription {
        &self.session.fmu.inner.md
    }

    /// The communication time [s]: the start time, then `t + h` after each successful step.
    pub fn time(&self) -> f64 {
        self.session.time
    }

    /// By default a Warning status is an error like the others; with `false` it is only logged.
    pub fn set_warnings_as_errors(&mut self, on: bool) {
        self.session.set_warnings_as_errors(on);
    }

    /// A copy of everything the FMU has logged (up to the last 100 000 records).
    pub fn log(&self) -> Vec<LogRecord> {
        self.session.log.snapshot()
    }

    /// Removes and returns the log.
    pub fn take_log(&self) -> Vec<LogRecord> {
        self.session.log.take()
    }

    /// `fmi2SetDebugLogging` / `fmi3SetDebugLogging`; empty `categories` means all.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<(), Error> {
        let f = self.backend.raw().names().set_debug_logging;
        self.session.usable(f)?;
        let owned = self.session.c_strings(f, categories, "category")?;
        let ptrs: Vec<_> = owned.iter().map(|c| c.as_ptr()).collect();
        let status = self.backend.raw_set_debug_logging(logging_on, &ptrs);
        self.session.check(f, status)
    }

    /// `fmi2SetupExperiment`; FMI 3.0: recorded for fmi3EnterInitializationMode. Times in s.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Error> {
        let experiment = (tolerance, start_time, stop_time);
        self.backend.setup_experiment(&mut self.session, experiment)
    }

    /// `fmi2EnterInitializationMode`. FMI 3.0: fmi3EnterInitializationMode is called by the
    /// next get, `exit_initialization_mode`, `terminate` or `get_fmu_state`, so that
    /// parameters (structural ones in Configuration Mode) can still be set.
    pub fn enter_initialization_mode(&mut self) -> Result<(), Error> {
        self.backend.enter_initialization_mode(&mut self.session)
    }

    /// `fmi2ExitInitializationMode` / `fmi3ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<(), Error> {
        let f = self.backend.raw().names().exit_initialization_mode;
        self.session.usable(f)?;
        self.backend.ensure_initialization(&mut self.session)?;
        let status = self.backend.raw().lone(Lone::ExitInitializationMode);
        if self.session.phase == Phase::Initialization {
            self.session.phase = Phase::Stepping;
        }
        self.session.check(f, status)
    }

    /// `fmi2Terminate` / `fmi3Terminate`.
    pub fn terminate(&mut self) -> Result<(), Error> {
        let f = self.backend.raw().names().terminate;
        self.session.usable(f)?;
        self.backend.ensure_initialization(&mut self.session)?;
        let status = self.backend.raw().lone(Lone::Terminate);
        if self.session.phase.initialized() {
            self.session.phase = Phase::Terminated;
        }
        self.session.check(f, status)
    }

    /// `fmi2Reset` / `fmi3Reset`: back to the state right after instantiation.
    pub fn reset(&mut self) -> Result<(), Error> {
        let f = self.backend.raw().names().reset;
        self.session.usable(f)?;
        let status = self.backend.raw().lone(Lone::Reset);
        self.session.phase = Phase::Instantiated;
        self.session.time = 0.0;
        self.backend.after_reset();
        self.session.check(f, status)
    }

    /// `fmi2SetReal`; FMI 3.0: fmi3SetFloat64/Float32 of the whole arrays touched.
    #[inline]
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Error> {
        self.backend.set_real(&mut self.session, vrs, values)
    }

    /// `fmi2GetReal` into `values`; FMI 3.0: fmi3GetFloat64/Float32.
    #[inline]
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Error> {
        self.backend.get_real(&mut self.session, vrs, values)
    }

    /// `fmi2SetInteger`; FMI 3.0: fmi3SetInt8 ... fmi3SetUInt64 (a value the type cannot
    /// hold is an [`Error::OutOfRange`]).
    #[inline]
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error> {
        self.backend.set_integer(&mut self.session, vrs, values)
    }

    /// `fmi2GetInteger` into `values`; FMI 3.0: fmi3GetInt8 ... fmi3GetUInt64 (a value
    /// beyond i32 is an [`Error::OutOfRange`]).
    #[inline]
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Error> {
        self.backend.get_integer(&mut self.session, vrs, values)
    }

    /// `fmi2SetBoolean` / `fmi3SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Error> {
        self.backend.set_boolean(&mut self.session, vrs, values)
    }

    /// `fmi2GetBoolean` / `fmi3GetBoolean` into `values`.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), Error> {
        self.backend.get_boolean(&mut self.session, vrs, values)
    }

    /// `fmi2SetString` / `fmi3SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), Error> {
        self.backend.set_string(&mut self.session, vrs, values)
    }

    /// `fmi2GetString` / `fmi3GetString`, copying the strings.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, Error> {
        self.backend.get_string(&mut self.session, vrs)
    }

    /// `fmi2DoStep` / `fmi3DoStep` from `t` by `h` [s]. On success [`Instance::time`] becomes
    /// `t + h`. FMI 3.0: terminateSimulation is an [`Error::TerminateRequested`].
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64, no_set_fmu_state_prior: bool) -> Result<(), Error> {
        (self.backend).do_step(&mut self.session, t, h, no_set_fmu_state_prior)
    }

    /// `fmi2GetRealStatus`, e.g. `LastSuccessfulTime` after a discarded step (FMI 3.0: that
    /// of the last fmi3DoStep; other kinds are [`Error::NotInFmi3`]).
    pub fn get_real_status(&mut self, kind: StatusKind) -> Result<f64, Error> {
        self.backend.get_real_status(&mut self.session, kind)
    }

    /// `fmi2GetBooleanStatus`, e.g. `Terminated` (FMI 3.0: the last fmi3DoStep's
    /// terminateSimulation; other kinds are [`Error::NotInFmi3`]).
    pub fn get_boolean_status(&mut self, kind: StatusKind) -> Result<bool, Error> {
        self.backend.get_boolean_status(&mut self.session, kind)
    }

    /// Frees the states whose handles were dropped since the last state operation; a failure
    /// is only logged.
    fn reap_states(&mut self) {
        let f = self.backend.raw().names().free_fmu_state;
        for mut addr in self.session.dead_states() {
            let status = self.backend.raw().free_fmu_state(&mut addr);
            let _ = self.session.check(f, status);
        }
    }

    /// `fmi2GetFMUstate` / `fmi3GetFMUState` into a new state.
    pub fn get_fmu_state(&mut self) -> Result<FmuState, Error> {
        let f = self.backend.raw().names().get_fmu_state;
        self.session.usable(f)?;
        self.backend.ensure_initialization(&mut self.session)?;
        self.reap_states();
        let mut ptr = 0;
        let status = self.backend.raw().get_fmu_state(&mut ptr);
        let state = self.session.state(ptr, self.backend.snapshot());
        self.session.check(f, status)?;
        Ok(state)
    }

    /// `fmi2GetFMUstate` overwriting an existing state (no new allocation in the FMU).
    pub fn update_fmu_state(&mut self, state: &mut FmuState) -> Result<(), Error> {
        let f = self.backend.raw().names().get_fmu_state;
        self.session.usable(f)?;
        self.session.own(f, state)?;
        let status = self.backend.raw().get_fmu_state(&mut state.ptr);
        if let Some(snapshot) = self.backend.snapshot() {
            state.shadow = Some(snapshot);
        }
        self.session.check(f, status)
    }

    /// `fmi2SetFMUstate` / `fmi3SetFMUState`: roll back (or forward) to `state`.
    pub fn set_fmu_state(&mut self, state: &FmuState) -> Result<(), Error> {
        let f = self.backend.raw().names().set_fmu_state;
        self.session.usable(f)?;
        self.session.own(f, state)?;
        self.reap_states();
        let status = self.backend.raw().set_fmu_state(state.ptr);
        self.session.check(f, status)?;
        if let Some(snapshot) = &state.shadow {
            self.backend.restore(snapshot);
        }
        Ok(())
    }

    /// `fmi2FreeFMUstate` / `fmi3FreeFMUState` now, rather than at the next state operation.
    pub fn free_fmu_state(&mut self, mut state: FmuState) -> Result<(), Error> {
        let f = self.backend.raw().names().free_fmu_state;
        self.session.usable(f)?;
        self.session.own(f, &state)?;
        // Zeroing the handle keeps its Drop from freeing the state a second time.
        let mut ptr = std::mem::replace(&mut state.ptr, 0);
        let status = self.backend.raw().free_fmu_state(&mut ptr);
        self.session.check(f, status)
    }

    /// `fmi2SerializedFMUstateSize` + `fmi2SerializeFMUstate` (FMI 3.0 likewise).
    pub fn serialize_fmu_state(&mut self, state: &FmuState) -> Result<Vec<u8>, Error> {
        let raw = self.backend.raw();
        let names = raw.names();
        self.session.usable(names.serialize_fmu_state)?;
        self.session.own(names.serialize_fmu_state, state)?;
        let mut size = 0usize;
        let status = raw.serialized_fmu_state_size(state.ptr, &mut size);
        self.session
            .check(names.serialized_fmu_state_size, status)?;
        let mut bytes = Vec::new();
        bytes.try_reserve_exact(size).map_err(|_| {
            self.session.usage(
                names.serialized_fmu_state_size,
                format!("{size} bytes cannot be allocated"),
            )
        })?;
        bytes.resize(size, 0u8);
        let status = raw.serialize_fmu_state(state.ptr, &mut bytes);
        self.session.check(names.serialize_fmu_state, status)?;
        Ok(bytes)
    }

    /// `fmi2DeSerializeFMUstate` / `fmi3DeserializeFMUState` into a new state (FMI 3.0: the
    /// bytes carry no shadow values, the current ones stay).
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<FmuState, Error> {
        let f = self.backend.raw().names().deserialize_fmu_state;
        self.session.usable(f)?;
        self.reap_states();
        let mut ptr = 0;
        let status = self.backend.raw().deserialize_fmu_state(bytes, &mut ptr);
        let state = self.session.state(ptr, None);
        self.session.check(f, status)?;
        Ok(state)
    }

    /// `fmi2SetRealInputDerivatives`: `orders[i]`-th derivative of input `vrs[i]`; an
    /// [`Error::NotInFmi3`] for FMI 3.0.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), Error> {
        (self.backend).set_real_input_derivatives(&mut self.session, vrs, orders, values)
    }

    /// `fmi2GetRealOutputDerivatives` into `values`; an [`Error::NotInFmi3`] for FMI 3.0.
    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Result<(), Error> {
        (self.backend).get_real_output_derivatives(&mut self.session, vrs, orders, values)
    }

    /// `fmi2GetDirectionalDerivative`: `dv_unknown = J * dv_known` (not bound for FMI 3.0).
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), Error> {
        let s = &mut self.session;
        (self.backend).get_directional_derivative(s, unknowns, knowns, dv_known, dv_unknown)
    }

    /// `fmi2CancelStep`; an [`Error::NotInFmi3`] for FMI 3.0.
    pub fn cancel_step(&mut self) -> Result<(), Error> {
        self.backend.cancel_step(&mut self.session)
    }

    /// `fmi2GetStatus`; an [`Error::NotInFmi3`] for FMI 3.0.
    pub fn get_status(&mut self, kind: StatusKind) -> Result<Status, Error> {
        self.backend.get_status(&mut self.session, kind)
    }

    /// `fmi2GetIntegerStatus`; an [`Error::NotInFmi3`] for FMI 3.0.
    pub fn get_integer_status(&mut self, kind: StatusKind) -> Result<i32, Error> {
        self.backend.get_integer_status(&mut self.session, kind)
    }

    /// `fmi2GetStringStatus`; an [`Error::NotInFmi3`] for FMI 3.0.
    pub fn get_string_status(&mut self, kind: StatusKind) -> Result<String, Error> {
        self.backend.get_string_status(&mut self.session, kind)
    }
}

impl Drop for Instance {
    /// Terminate if initialized, free the states dropped meanwhile, free the instance (none of
    /// it after a Fatal status), and give the live-instance slot back.
    fn drop(&mut self) {
        if self.session.phase != Phase::Fatal {
            if self.session.phase.initialized() {
                // Its status no longer matters.
                self.backend.raw().lone(Lone::Terminate);
            }
            self.reap_states();
            self.backend.raw().free_instance();
        }
        (self.session.fmu.inner.live_instances).fetch_sub(1, std::sync::atomic::Ordering::AcqRel);
    }
}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = &self.session;
        let mut d = f.debug_struct("Instance");
        d.field("name", &s.name)
            .field("model", &s.fmu.inner.md.model_name);
        if s.fmu.inner.md.is_fmi3() {
            d.field("fmi_version", &"3.0");
        }
        d.field("phase", &s.phase)
            .field("time", &s.time)
            .finish_non_exhaustive()
    }
}
