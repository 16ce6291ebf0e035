//! The importer core shared by both FMI versions: the session of one instance (its log, the
//! phase of the co-simulation state machine, the communication time, FMU-state bookkeeping and
//! the mapping of a status to an [`Error`]), the C calls both versions type alike ([`Calls`],
//! driven through [`Raw`]), and the [`Backend`] trait that the FMI 2.0 and FMI 3.0 instances
//! implement.

use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use crate::log::{LogShared, Status};
use crate::values::Snapshot;
use crate::{Error, Fmu, Result};

/// Which status `fmi2Get*Status` is asked for (`fmi2StatusKind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
}

impl StatusKind {
    pub(crate) fn raw(self) -> fmi2_types::Fmi2StatusKind {
        match self {
            StatusKind::DoStepStatus => fmi2_types::FMI2_DO_STEP_STATUS,
            StatusKind::PendingStatus => fmi2_types::FMI2_PENDING_STATUS,
            StatusKind::LastSuccessfulTime => fmi2_types::FMI2_LAST_SUCCESSFUL_TIME,
            StatusKind::Terminated => fmi2_types::FMI2_TERMINATED,
        }
    }
}

/// What fmi2SetupExperiment takes: the tolerance, the start time and the stop time [s].
pub(crate) type Experiment = (Option<f64>, f64, Option<f64>);

/// Where an instance is in the co-simulation state machine, as far as this side needs it:
/// which calls it refuses, and what Drop owes the FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Phase {
    Instantiated,
    /// FMI 3.0: `enter_initialization_mode` was called; fmi3EnterInitializationMode is due.
    PendingInit,
    Initialization,
    Stepping,
    Terminated,
    /// After an Error status: only reset, free and getters are allowed.
    Error,
    /// After a Fatal status: no function may be called any more, not even the free.
    Fatal,
}

impl Phase {
    /// Initialization Mode or stepping: Terminate is due before the free.
    pub(crate) fn initialized(self) -> bool {
        matches!(self, Phase::Initialization | Phase::Stepping)
    }
}

static NEXT_INSTANCE_ID: AtomicU64 = AtomicU64::new(1);

/// FMU states dropped by their owners, waiting for their instance to free them: freeing needs
/// the instance, which only its (single-threaded) owner may touch.
type Graveyard = Arc<Mutex<Vec<usize>>>;

/// A saved FMU state (`fmi2FMUstate` / `fmi3FMUState`). Dropping it releases it: the owning
/// instance frees it at its next state operation or when it is dropped, so the state can be
/// dropped anywhere without racing the instance. [`crate::Instance::free_fmu_state`] frees at
/// once.
#[derive(Debug)]
pub struct FmuState {
    /// The FMU's opaque pointer, as an address: never dereferenced on this side.
    pub(crate) ptr: usize,
    owner: u64,
    graveyard: Graveyard,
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

/// The bookkeeping of one instance that does not depend on the FMI version.
pub(crate) struct Session {
    pub(crate) fmu: Fmu,
    pub(crate) log: Arc<LogShared>,
    pub(crate) name: String,
    pub(crate) phase: Phase,
    /// The communication time [s].
    pub(crate) time: f64,
    /// Log position at the end of the previous call: errors quote what came after.
    pub(crate) mark: u64,
    warnings_are_errors: bool,
    fmi3: bool,
    id: u64,
    graveyard: Graveyard,
}

impl Session {
    /// Claims one of the FMU's live-instance slots before instantiating, refusing a second
    /// instance of a model that can be instantiated only once per process.
    pub(crate) fn claim(fmu: &Fmu) -> Result<()> {
        let inner = &fmu.inner;
        if inner
            .md
            .co_simulation
            .can_be_instantiated_only_once_per_process
        {
            if inner
                .live_instances
                .compare_exchange(0, 1, Ordering::AcqRel, Ordering::Acquire)
                .is_err()
            {
                return Err(Error::OnlyOneInstance {
                    model: inner.md.model_name.clone(),
                });
            }
        } else {
            inner.live_instances.fetch_add(1, Ordering::AcqRel);
        }
        Ok(())
    }

    /// The session of an instance that `function` created (`created`), or the error that it
    /// did not, with what the FMU logged; the slot [`Session::claim`] took is given back then.
    pub(crate) fn start(
        fmu: &Fmu,
        (name, guid, function): (&str, &str, &'static str),
        log: Arc<LogShared>,
        created: bool,
    ) -> Result<Session> {
        if !created {
            fmu.inner.live_instances.fetch_sub(1, Ordering::AcqRel);
            return Err(Error::Instantiate {
                function,
                model: fmu.inner.md.model_name.clone(),
                instance: name.to_string(),
                guid: guid.to_string(),
                log: log.take(),
            });
        }
        Ok(Session {
            fmu: fmu.clone(),
            mark: log.mark(),
            log,
            name: name.to_string(),
            phase: Phase::Instantiated,
            time: 0.0,
            warnings_are_errors: true,
            fmi3: fmu.inner.md.is_fmi3(),
            id: NEXT_INSTANCE_ID.fetch_add(1, Ordering::Relaxed),
            graveyard: Arc::default(),
        })
    }

    pub(crate) fn set_warnings_as_errors(&mut self, on: bool) {
        self.warnings_are_errors = on;
    }

    pub(crate) fn usage(&self, function: &'static str, reason: String) -> Error {
        Error::Usage {
            instance: self.name.clone(),
            function,
            reason,
        }
    }

    /// Refuses every call after a Fatal status, which both standards forbid.
    #[inline]
    pub(crate) fn usable(&self, function: &'static str) -> Result<()> {
        if self.phase == Phase::Fatal {
            let fatal = if self.fmi3 { "fmi3Fatal" } else { "fmi2Fatal" };
            Err(self.usage(function, format!("the instance returned {fatal} before")))
        } else {
            Ok(())
        }
    }

    /// Refuses `vrs` value references with a different number of `values`.
    #[inline]
    pub(crate) fn same_len(&self, function: &'static str, vrs: usize, values: usize) -> Result<()> {
        if vrs == values {
            Ok(())
        } else {
            Err(self.usage(
                function,
                format!("{vrs} value references but {values} values"),
            ))
        }
    }

    /// `strings` as C strings for `function`; one with a NUL is refused, named as `what`.
    pub(crate) fn c_strings(
        &self,
        function: &'static str,
        strings: &[&str],
        what: &str,
    ) -> Result<Vec<CString>> {
        strings
            .iter()
            .map(|c| CString::new(*c))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| self.usage(function, format!("{what} contains NUL")))
    }

    /// The raw status of `function`: OK moves the log mark on, anything else is [`failed`].
    ///
    /// [`failed`]: Session::failed
    #[inline]
    pub(crate) fn check(&mut self, function: &'static str, raw: i32) -> Result<()> {
        if raw == 0 {
            self.mark = self.log.mark();
            Ok(())
        } else {
            self.failed(function, raw)
        }
    }

    /// A status other than OK: the log records since the mark go with the error (and the mark
    /// moves on), a warning is an error only with warnings as errors, an Error or Fatal status
    /// moves the phase there.
    #[cold]
    #[inline(never)]
    fn failed(&mut self, function: &'static str, raw: i32) -> Result<()> {
        let status = if self.fmi3 {
            Status::from_raw3(raw)
        } else {
            Status::from_raw(raw)
        };
        match status {
            Status::Error => self.phase = Phase::Error,
            Status::Fatal | Status::Invalid(_) => self.phase = Phase::Fatal,
            _ => {}
        }
        let log = self.log.since(self.mark);
        self.mark = self.log.mark();
        if status == Status::Warning && !self.warnings_are_errors {
            return Ok(());
        }
        Err(Error::Call {
            instance: self.name.clone(),
            function,
            status,
            time: self.time,
            log,
        })
    }

    /// A handle for the FMU state at address `ptr` of this instance.
    pub(crate) fn state(&self, ptr: usize, shadow: Option<Box<Snapshot>>) -> FmuState {
        FmuState {
            ptr,
            owner: self.id,
            graveyard: self.graveyard.clone(),
            shadow,
        }
    }

    /// Refuses a state saved by another instance.
    pub(crate) fn own(&self, function: &'static str, state: &FmuState) -> Result<()> {
        if state.owner == self.id {
            Ok(())
        } else {
            Err(self.usage(function, "the FMU state belongs to another instance".into()))
        }
    }

    /// The addresses of the states whose handles were dropped since the last call.
    pub(crate) fn dead_states(&self) -> Vec<usize> {
        std::mem::take(&mut *self.graveyard.lock().unwrap_or_else(|e| e.into_inner()))
    }
}

/// The usage error of `function` on the instance `name` before it has a session (while it is
/// instantiated).
pub(crate) fn usage_before<'a>(
    name: &'a str,
    function: &'static str,
) -> impl Fn(&str) -> Error + 'a {
    move |reason| Error::Usage {
        instance: name.to_string(),
        function,
        reason: reason.to_string(),
    }
}

/// A copy of the C string at `p` (empty for NULL).
///
/// # Safety
/// `p` is NULL or a NUL-terminated string valid for the call, as an FMU's OK status promises
/// for the strings it returns.
pub(crate) unsafe fn owned_string(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the caller's contract.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The calls that take nothing but the instance.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Lone {
    ExitInitializationMode,
    Terminate,
    Reset,
}

/// `fmi2ComponentOnlyTYPE` = `fmi3InstanceOnlyTYPE`.
type InstanceOnly = fmi2_types::fmi2ComponentOnlyTYPE;
/// `fmi2SerializeFMUstateTYPE` / `fmi3SerializeFMUStateTYPE` with the byte `B`.
type Serialize<B> = unsafe extern "C" fn(*mut c_void, *mut c_void, *mut B, usize) -> i32;
/// `fmi2DeSerializeFMUstateTYPE` / `fmi3DeserializeFMUStateTYPE` with the byte `B`.
type Deserialize<B> = unsafe extern "C" fn(*mut c_void, *const B, usize, *mut *mut c_void) -> i32;

/// The C functions on one instance that FMI 2.0 and FMI 3.0 type alike but for the byte `B`
/// of a serialized FMU state (`fmi2Byte` is a `char`, FMI 3.0's an `uint8_t`): the phase
/// changes that take the instance alone, the free, and the FMU states.
#[derive(Clone, Copy)]
pub(crate) struct CallFns<B> {
    /// ExitInitializationMode, Terminate, Reset.
    pub(crate) lone: [InstanceOnly; 3],
    pub(crate) free_instance: fmi2_types::fmi2FreeInstanceTYPE,
    pub(crate) get_fmu_state: fmi2_types::fmi2GetFMUstateTYPE,
    pub(crate) set_fmu_state: fmi2_types::fmi2SetFMUstateTYPE,
    pub(crate) free_fmu_state: fmi2_types::fmi2FreeFMUstateTYPE,
    pub(crate) serialized_fmu_state_size: fmi2_types::fmi2SerializedFMUstateSizeTYPE,
    pub(crate) serialize_fmu_state: Serialize<B>,
    pub(crate) deserialize_fmu_state: Deserialize<B>,
}

/// The [`CallFns`] of a version's function table `$fns`, whose fields are named as these but
/// for the deserialize, `$deserialize`.
macro_rules! call_fns {
    ($fns:expr, $deserialize:ident) => {
        $crate::session::CallFns {
            lone: [$fns.exit_initialization_mode, $fns.terminate, $fns.reset],
            free_instance: $fns.free_instance,
            get_fmu_state: $fns.get_fmu_state,
            set_fmu_state: $fns.set_fmu_state,
            free_fmu_state: $fns.free_fmu_state,
            serialized_fmu_state_size: $fns.serialized_fmu_state_size,
            serialize_fmu_state: $fns.serialize_fmu_state,
            deserialize_fmu_state: $fns.$deserialize,
        }
    };
}
pub(crate) use call_fns;

/// [`CallFns`] bound to one live instance: what a backend hands the core as [`Raw`].
#[derive(Clone, Copy)]
pub(crate) struct Calls<B> {
    instance: *mut c_void,
    fns: CallFns<B>,
    names: &'static Names,
}

impl<B> Calls<B> {
    /// The calls on `instance`, the standard's names of its version's calls.
    ///
    /// # Safety
    /// `instance` is a live instance of the binary `fns` come from and stays live until
    /// [`Raw::free_instance`]; each function is the standard's of its field.
    pub(crate) unsafe fn new(
        instance: *mut c_void,
        fns: CallFns<B>,
        names: &'static Names,
    ) -> Calls<B> {
        Calls {
            instance,
            fns,
            names,
        }
    }

    /// fmi*GetFMUstate or fmi*FreeFMUstate (`f`) on the state at `*state`, which the FMU may
    /// replace.
    fn state_out(&self, f: fmi2_types::fmi2GetFMUstateTYPE, state: &mut usize) -> i32 {
        let mut p = *state as *mut c_void;
        // SAFETY: live instance (`Calls::new`); `p` is NULL (get: a new state) or a live
        // state of this instance, which the FMU may update in place (get) or frees once (the
        // core zeroes or forgets its handle).
        let status = unsafe { f(self.instance, &mut p) };
        *state = p as usize;
        status
    }
}

/// The raw calls of a backend's [`Calls`], whatever its byte type, each returning the FMU's
/// raw status; FMU states cross as addresses (`usize`).
pub(crate) trait Raw {
    /// The standard's names of the calls, for the errors.
    fn names(&self) -> &'static Names;
    /// fmi2/fmi3 ExitInitializationMode, Terminate or Reset: the instance alone.
    fn lone(&self, call: Lone) -> i32;
    /// Frees the instance: the last call of this backend.
    fn free_instance(&self);
    fn get_fmu_state(&self, state: &mut usize) -> i32;
    fn set_fmu_state(&self, state: usize) -> i32;
    fn free_fmu_state(&self, state: &mut usize) -> i32;
    fn serialized_fmu_state_size(&self, state: usize, size: &mut usize) -> i32;
    fn serialize_fmu_state(&self, state: usize, bytes: &mut [u8]) -> i32;
    fn deserialize_fmu_state(&self, bytes: &[u8], state: &mut usize) -> i32;
}

impl<B> Raw for Calls<B> {
    fn names(&self) -> &'static Names {
        self.names
    }

    fn lone(&self, call: Lone) -> i32 {
        // SAFETY: live instance (`Calls::new`).
        unsafe { (self.fns.lone[call as usize])(self.instance) }
    }

    fn free_instance(&self) {
        // SAFETY: live instance, freed exactly once (the core calls this last); the callbacks
        // or environment it may still use are fields of the backend, dropped after.
        unsafe { (self.fns.free_instance)(self.instance) };
    }

    fn get_fmu_state(&self, state: &mut usize) -> i32 {
        self.state_out(self.fns.get_fmu_state, state)
    }

    fn set_fmu_state(&self, state: usize) -> i32 {
        // SAFETY: live instance; `state` is a live state of this instance.
        unsafe { (self.fns.set_fmu_state)(self.instance, state as *mut c_void) }
    }

    fn free_fmu_state(&self, state: &mut usize) -> i32 {
        self.state_out(self.fns.free_fmu_state, state)
    }

    fn serialized_fmu_state_size(&self, state: usize, size: &mut usize) -> i32 {
        // SAFETY: live instance and state; `size` is a valid out-pointer.
        unsafe { (self.fns.serialized_fmu_state_size)(self.instance, state as *mut c_void, size) }
    }

    fn serialize_fmu_state(&self, state: usize, bytes: &mut [u8]) -> i32 {
        // SAFETY: live instance and state; `bytes` is writable for its length (`B` is a byte).
        unsafe {
            (self.fns.serialize_fmu_state)(
                self.instance,
                state as *mut c_void,
                bytes.as_mut_ptr().cast(),
                bytes.len(),
            )
        }
    }

    fn deserialize_fmu_state(&self, bytes: &[u8], state: &mut usize) -> i32 {
        let mut p = *state as *mut c_void;
        // SAFETY: live instance; `bytes` is readable for its length (`B` is a byte); NULL `p`
        // asks for a new state.
        let status = unsafe {
            (self.fns.deserialize_fmu_state)(
                self.instance,
                bytes.as_ptr().cast(),
                bytes.len(),
                &mut p,
            )
        };
        *state = p as usize;
        status
    }
}

/// The standard's names of the calls the core makes through a [`Backend`] and its [`Raw`].
pub(crate) struct Names {
    pub(crate) set_debug_logging: &'static str,
    pub(crate) exit_initialization_mode: &'static str,
    pub(crate) terminate: &'static str,
    pub(crate) reset: &'static str,
    pub(crate) get_fmu_state: &'static str,
    pub(crate) set_fmu_state: &'static str,
    pub(crate) free_fmu_state: &'static str,
    pub(crate) serialized_fmu_state_size: &'static str,
    pub(crate) serialize_fmu_state: &'static str,
    pub(crate) deserialize_fmu_state: &'static str,
}

/// One FMI version's instance: the calls whose mapping differs by version, each given the
/// [`Session`] to check its status in, and the raw calls the core drives for the
/// version-independent ones: debug logging, and through [`Raw`] the phase changes after
/// initialization, FMU states and the free on drop.
pub(crate) trait Backend: Send {
    fn setup_experiment(&mut self, s: &mut Session, experiment: Experiment) -> Result<()>;
    fn enter_initialization_mode(&mut self, s: &mut Session) -> Result<()>;
    fn set_real(&mut self, s: &mut Session, vrs: &[u32], values: &[f64]) -> Result<()>;
    fn get_real(&mut self, s: &mut Session, vrs: &[u32], values: &mut [f64]) -> Result<()>;
    fn set_integer(&mut self, s: &mut Session, vrs: &[u32], values: &[i32]) -> Result<()>;
    fn get_integer(&mut self, s: &mut Session, vrs: &[u32], values: &mut [i32]) -> Result<()>;
    fn set_boolean(&mut self, s: &mut Session, vrs: &[u32], values: &[bool]) -> Result<()>;
    fn get_boolean(&mut self, s: &mut Session, vrs: &[u32], values: &mut [bool]) -> Result<()>;
    fn set_string(&mut self, s: &mut Session, vrs: &[u32], values: &[&str]) -> Result<()>;
    fn get_string(&mut self, s: &mut Session, vrs: &[u32]) -> Result<Vec<String>>;
    /// `t`, `h` [s].
    fn do_step(&mut self, s: &mut Session, t: f64, h: f64, no_set_prior: bool) -> Result<()>;
    fn set_real_input_derivatives(
        &mut self,
        s: &mut Session,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<()>;
    fn get_real_output_derivatives(
        &mut self,
        s: &mut Session,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Result<()>;
    fn get_directional_derivative(
        &mut self,
        s: &mut Session,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<()>;
    fn cancel_step(&mut self, s: &mut Session) -> Result<()>;
    fn get_status(&mut self, s: &mut Session, kind: StatusKind) -> Result<Status>;
    fn get_real_status(&mut self, s: &mut Session, kind: StatusKind) -> Result<f64>;
    fn get_integer_status(&mut self, s: &mut Session, kind: StatusKind) -> Result<i32>;
    fn get_boolean_status(&mut self, s: &mut Session, kind: StatusKind) -> Result<bool>;
    fn get_string_status(&mut self, s: &mut Session, kind: StatusKind) -> Result<String>;

    /// Before a call that needs Initialization Mode reached (exit, terminate, a new FMU
    /// state): FMI 3.0 calls the fmi3EnterInitializationMode it left pending.
    fn ensure_initialization(&mut self, _s: &mut Session) -> Result<()> {
        Ok(())
    }
    /// After the FMU's reset: the importer-side values go back to their start too.
    fn after_reset(&mut self) {}
    /// The importer-side values to save with a state (FMI 3.0's shadows).
    fn snapshot(&self) -> Option<Box<Snapshot>> {
        None
    }
    /// Puts back what [`Backend::snapshot`] saved, after the FMU took the state back.
    fn restore(&mut self, _snapshot: &Snapshot) {}

    fn raw_set_debug_logging(&mut self, on: bool, categories: &[*const c_char]) -> i32;
    /// The raw calls both versions share.
    fn raw(&self) -> &dyn Raw;
}
