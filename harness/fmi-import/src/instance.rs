//! A safe co-simulation instance: one API over FMI 2.0 (`instance2`) and FMI 3.0
//! (`instance3`) FMUs.

use std::sync::atomic::AtomicU64;
use std::sync::{Arc, Mutex};

use crate::ffi;
use crate::instance2::Instance2;
use crate::instance3::{Instance3, Snapshot};
use crate::log::{LogRecord, Status};
use crate::{Error, Fmu, ModelDescription};

/// Which status `fmi2Get*Status` is asked for (`fmi2StatusKind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
}

impl StatusKind {
    pub(crate) fn raw(self) -> i32 {
        match self {
            StatusKind::DoStepStatus => 0,
            StatusKind::PendingStatus => 1,
            StatusKind::LastSuccessfulTime => ffi::FMI2_LAST_SUCCESSFUL_TIME,
            StatusKind::Terminated => ffi::FMI2_TERMINATED,
        }
    }
}

pub(crate) static NEXT_INSTANCE_ID: AtomicU64 = AtomicU64::new(1);

/// What a call that did not return OK leaves the instance in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Fallout {
    /// A warning (or discard): the instance goes on.
    None,
    /// fmiXError: only reset, free and getters are allowed.
    Error,
    /// fmiXFatal (or a status the standard does not define): nothing may be called any more.
    Fatal,
}

/// A call of `function` on `instance` returned `status` (not OK), for either FMI version:
/// the log records since `mark` go with the error (and the mark moves on), a warning is an
/// error only with `warnings_are_errors`. Returns what the instance is left in, and the result.
pub(crate) fn failed_call(
    log: &crate::log::LogShared,
    mark: &mut u64,
    warnings_are_errors: bool,
    (instance, function, time): (&str, &'static str, f64),
    status: Status,
) -> (Fallout, Result<(), Error>) {
    let fallout = match status {
        Status::Error => Fallout::Error,
        Status::Fatal | Status::Invalid(_) => Fallout::Fatal,
        _ => Fallout::None,
    };
    let records = log.since(*mark);
    *mark = log.mark();
    if status == Status::Warning && !warnings_are_errors {
        return (fallout, Ok(()));
    }
    let error = Error::Call {
        instance: instance.to_string(),
        function,
        status,
        time,
        log: records,
    };
    (fallout, Err(error))
}

/// Refuses `vrs` value references with a different number of `values`.
#[inline]
pub(crate) fn same_len(
    instance: &str,
    function: &'static str,
    vrs: usize,
    values: usize,
) -> Result<(), Error> {
    if vrs == values {
        Ok(())
    } else {
        Err(Error::Usage {
            instance: instance.to_string(),
            function,
            reason: format!("{vrs} value references but {values} values"),
        })
    }
}

/// FMU states dropped by their owners, waiting for their instance to free them: freeing needs
/// the component, which only the (single-threaded) instance may touch.
pub(crate) type Graveyard = Arc<Mutex<Vec<usize>>>;

/// A saved FMU state (`fmi2FMUstate` / `fmi3FMUState`). Dropping it releases it: the owning instance calls
/// `fmi2FreeFMUstate` at its next state operation or when it is dropped, so the state can be
/// dropped anywhere without racing the instance. [`Instance::free_fmu_state`] frees at once.
#[derive(Debug)]
pub struct FmuState {
    /// The FMU's opaque pointer, as an address: never dereferenced on this side.
    pub(crate) ptr: usize,
    pub(crate) owner: u64,
    pub(crate) graveyard: Graveyard,
    /// FMI 3.0: the instance's shadow values when the state was saved.
    pub(crate) shadow: Option<Box<Snapshot>>,
}

impl Drop for FmuState {
    fn drop(&mut self) {
        if self.ptr != 0 {
            self.graveyard
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .push(self.ptr);
        }
    }
}

// FMI 2.0 inline: no extra indirection on its hot path (set_real, do_step, get_real).
#[allow(clippy::large_enum_variant)]
enum Imp {
    V2(Instance2),
    V3(Box<Instance3>),
}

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
    imp: Imp,
}

impl Instance {
    pub(crate) fn new(
        fmu: &Fmu,
        name: &str,
        guid: &str,
        logging_on: bool,
    ) -> Result<Instance, Error> {
        let imp = if fmu.inner.md.is_fmi3() {
            Imp::V3(Box::new(Instance3::new(fmu, name, guid, logging_on)?))
        } else {
            Imp::V2(Instance2::new(fmu, name, guid, logging_on)?)
        };
        Ok(Instance { imp })
    }

    pub fn name(&self) -> &str {
        match &self.imp {
            Imp::V2(i) => i.name(),
            Imp::V3(i) => i.name(),
        }
    }

    pub fn fmu(&self) -> &Fmu {
        match &self.imp {
            Imp::V2(i) => i.fmu(),
            Imp::V3(i) => i.fmu(),
        }
    }

    pub fn model_description(&self) -> &ModelDescription {
        match &self.imp {
            Imp::V2(i) => i.model_description(),
            Imp::V3(i) => i.model_description(),
        }
    }

    /// The communication time: the start time, then `t + h` after each successful step.
    pub fn time(&self) -> f64 {
        match &self.imp {
            Imp::V2(i) => i.time(),
            Imp::V3(i) => i.time(),
        }
    }

    /// By default a Warning status is an error like the others; with `false` it is only logged.
    pub fn set_warnings_as_errors(&mut self, on: bool) {
        match &mut self.imp {
            Imp::V2(i) => i.set_warnings_as_errors(on),
            Imp::V3(i) => i.set_warnings_as_errors(on),
        }
    }

    /// A copy of everything the FMU has logged (up to the last 100 000 records).
    pub fn log(&self) -> Vec<LogRecord> {
        match &self.imp {
            Imp::V2(i) => i.log(),
            Imp::V3(i) => i.log(),
        }
    }

    /// Removes and returns the log.
    pub fn take_log(&self) -> Vec<LogRecord> {
        match &self.imp {
            Imp::V2(i) => i.take_log(),
            Imp::V3(i) => i.take_log(),
        }
    }

    /// `fmi2SetDebugLogging` / `fmi3SetDebugLogging`; empty `categories` means all.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.set_debug_logging(logging_on, categories),
            Imp::V3(i) => i.set_debug_logging(logging_on, categories),
        }
    }

    /// `fmi2SetupExperiment`; FMI 3.0: recorded for fmi3EnterInitializationMode.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.setup_experiment(tolerance, start_time, stop_time),
            Imp::V3(i) => i.setup_experiment(tolerance, start_time, stop_time),
        }
    }

    /// `fmi2EnterInitializationMode`. FMI 3.0: fmi3EnterInitializationMode is called by the
    /// next get, `exit_initialization_mode`, `terminate` or `get_fmu_state`, so that
    /// parameters (structural ones in Configuration Mode) can still be set.
    pub fn enter_initialization_mode(&mut self) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.enter_initialization_mode(),
            Imp::V3(i) => i.enter_initialization_mode(),
        }
    }

    /// `fmi2ExitInitializationMode` / `fmi3ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.exit_initialization_mode(),
            Imp::V3(i) => i.exit_initialization_mode(),
        }
    }

    /// `fmi2Terminate` / `fmi3Terminate`.
    pub fn terminate(&mut self) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.terminate(),
            Imp::V3(i) => i.terminate(),
        }
    }

    /// `fmi2Reset` / `fmi3Reset`: back to the state right after instantiation.
    pub fn reset(&mut self) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.reset(),
            Imp::V3(i) => i.reset(),
        }
    }

    /// `fmi2SetReal`; FMI 3.0: fmi3SetFloat64/Float32 of the whole arrays touched.
    #[inline]
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.set_real(vrs, values),
            Imp::V3(i) => i.set_real(vrs, values),
        }
    }

    /// `fmi2GetReal` into `values`; FMI 3.0: fmi3GetFloat64/Float32.
    #[inline]
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.get_real(vrs, values),
            Imp::V3(i) => i.get_real(vrs, values),
        }
    }

    /// `fmi2SetInteger`; FMI 3.0: fmi3SetInt8 ... fmi3SetUInt64 (a value the type cannot
    /// hold is an [`Error::OutOfRange`]).
    #[inline]
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.set_integer(vrs, values),
            Imp::V3(i) => i.set_integer(vrs, values),
        }
    }

    /// `fmi2GetInteger` into `values`; FMI 3.0: fmi3GetInt8 ... fmi3GetUInt64 (a value
    /// beyond i32 is an [`Error::OutOfRange`]).
    #[inline]
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.get_integer(vrs, values),
            Imp::V3(i) => i.get_integer(vrs, values),
        }
    }

    /// `fmi2SetBoolean` / `fmi3SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.set_boolean(vrs, values),
            Imp::V3(i) => i.set_boolean(vrs, values),
        }
    }

    /// `fmi2GetBoolean` / `fmi3GetBoolean` into `values`.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.get_boolean(vrs, values),
            Imp::V3(i) => i.get_boolean(vrs, values),
        }
    }

    /// `fmi2SetString` / `fmi3SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.set_string(vrs, values),
            Imp::V3(i) => i.set_string(vrs, values),
        }
    }

    /// `fmi2GetString` / `fmi3GetString`, copying the strings.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, Error> {
        match &mut self.imp {
            Imp::V2(i) => i.get_string(vrs),
            Imp::V3(i) => i.get_string(vrs),
        }
    }

    /// `fmi2DoStep` / `fmi3DoStep` from `t` by `h`. On success [`Instance::time`] becomes
    /// `t + h`. FMI 3.0: terminateSimulation is an [`Error::TerminateRequested`].
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64, no_set_fmu_state_prior: bool) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.do_step(t, h, no_set_fmu_state_prior),
            Imp::V3(i) => i.do_step(t, h, no_set_fmu_state_prior),
        }
    }

    /// `fmi2GetRealStatus`, e.g. `LastSuccessfulTime` after a discarded step (FMI 3.0: that
    /// of the last fmi3DoStep; other kinds are [`Error::NotInFmi3`]).
    pub fn get_real_status(&mut self, kind: StatusKind) -> Result<f64, Error> {
        match &mut self.imp {
            Imp::V2(i) => i.get_real_status(kind),
            Imp::V3(i) => i.get_real_status(kind),
        }
    }

    /// `fmi2GetBooleanStatus`, e.g. `Terminated` (FMI 3.0: the last fmi3DoStep's
    /// terminateSimulation; other kinds are [`Error::NotInFmi3`]).
    pub fn get_boolean_status(&mut self, kind: StatusKind) -> Result<bool, Error> {
        match &mut self.imp {
            Imp::V2(i) => i.get_boolean_status(kind),
            Imp::V3(i) => i.get_boolean_status(kind),
        }
    }

    /// `fmi2GetFMUstate` / `fmi3GetFMUState` into a new state.
    pub fn get_fmu_state(&mut self) -> Result<FmuState, Error> {
        match &mut self.imp {
            Imp::V2(i) => i.get_fmu_state(),
            Imp::V3(i) => i.get_fmu_state(),
        }
    }

    /// `fmi2GetFMUstate` overwriting an existing state (no new allocation in the FMU).
    pub fn update_fmu_state(&mut self, state: &mut FmuState) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.update_fmu_state(state),
            Imp::V3(i) => i.update_fmu_state(state),
        }
    }

    /// `fmi2SetFMUstate` / `fmi3SetFMUState`: roll back (or forward) to `state`.
    pub fn set_fmu_state(&mut self, state: &FmuState) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.set_fmu_state(state),
            Imp::V3(i) => i.set_fmu_state(state),
        }
    }

    /// `fmi2FreeFMUstate` / `fmi3FreeFMUState` now, rather than at the next state operation.
    pub fn free_fmu_state(&mut self, state: FmuState) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.free_fmu_state(state),
            Imp::V3(i) => i.free_fmu_state(state),
        }
    }

    /// `fmi2SerializedFMUstateSize` + `fmi2SerializeFMUstate` (FMI 3.0 likewise).
    pub fn serialize_fmu_state(&mut self, state: &FmuState) -> Result<Vec<u8>, Error> {
        match &mut self.imp {
            Imp::V2(i) => i.serialize_fmu_state(state),
            Imp::V3(i) => i.serialize_fmu_state(state),
        }
    }

    /// `fmi2DeSerializeFMUstate` / `fmi3DeserializeFMUState` into a new state.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<FmuState, Error> {
        match &mut self.imp {
            Imp::V2(i) => i.deserialize_fmu_state(bytes),
            Imp::V3(i) => i.deserialize_fmu_state(bytes),
        }
    }

    /// `fmi2SetRealInputDerivatives`: `orders[i]`-th derivative of input `vrs[i]`; an
    /// [`Error::NotInFmi3`] for FMI 3.0.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.set_real_input_derivatives(vrs, orders, values),
            Imp::V3(i) => i.set_real_input_derivatives(vrs, orders, values),
        }
    }

    /// `fmi2GetRealOutputDerivatives` into `values`; an [`Error::NotInFmi3`] for FMI 3.0.
    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.get_real_output_derivatives(vrs, orders, values),
            Imp::V3(i) => i.get_real_output_derivatives(),
        }
    }

    /// `fmi2GetDirectionalDerivative`: `dv_unknown = J * dv_known` (not bound for FMI 3.0).
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.get_directional_derivative(unknowns, knowns, dv_known, dv_unknown),
            Imp::V3(i) => i.get_directional_derivative(),
        }
    }

    /// `fmi2CancelStep`; an [`Error::NotInFmi3`] for FMI 3.0.
    pub fn cancel_step(&mut self) -> Result<(), Error> {
        match &mut self.imp {
            Imp::V2(i) => i.cancel_step(),
            Imp::V3(i) => i.cancel_step(),
        }
    }

    /// `fmi2GetStatus`; an [`Error::NotInFmi3`] for FMI 3.0.
    pub fn get_status(&mut self, kind: StatusKind) -> Result<Status, Error> {
        match &mut self.imp {
            Imp::V2(i) => i.get_status(kind),
            Imp::V3(i) => i.get_status(kind),
        }
    }

    /// `fmi2GetIntegerStatus`; an [`Error::NotInFmi3`] for FMI 3.0.
    pub fn get_integer_status(&mut self, kind: StatusKind) -> Result<i32, Error> {
        match &mut self.imp {
            Imp::V2(i) => i.get_integer_status(kind),
            Imp::V3(i) => i.get_integer_status(kind),
        }
    }

    /// `fmi2GetStringStatus`; an [`Error::NotInFmi3`] for FMI 3.0.
    pub fn get_string_status(&mut self, kind: StatusKind) -> Result<String, Error> {
        match &mut self.imp {
            Imp::V2(i) => i.get_string_status(kind),
            Imp::V3(i) => i.get_string_status(kind),
        }
    }
}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.imp {
            Imp::V2(i) => i.fmt(f),
            Imp::V3(i) => i.fmt(f),
        }
    }
}
