//! One FMU instance: the FMI 2.0 co-simulation state machine over a [`Model`], in safe Rust.

use std::ffi::CString;

use model_description::{Causality, VarDef, VarType, Variability};
use serde::{Deserialize, Serialize};

use crate::ffi::Status;
use crate::log::{emit, Category, Logger};
use crate::ModelError;
use crate::{FmiError, Model, Store};

/// The co-simulation states (FMI 2.0 section 4.2.4; FMI 3.0 adds Configuration Mode, and calls
/// StepComplete Step Mode).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    /// FMI 3.0 only: structural parameters may be set.
    ConfigurationMode,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

#[path = "instance3.rs"]
mod fmi3;

/// Marks live instances and FMU states, so that a stray pointer is refused, not followed far.
pub(crate) const INSTANCE_MAGIC: u64 = 0x4745_4152_4d45_5348;
pub(crate) const SNAPSHOT_MAGIC: u64 = 0x4745_4152_5354_4154;

/// Everything an FMU state (fmi2GetFMUstate) restores. `repr(C)` with the magic first, so
/// that checking a pointer the importer hands back reads only its first 8 bytes.
#[derive(Clone, Serialize, Deserialize)]
#[repr(C)]
#[serde(bound = "M: Model")]
pub(crate) struct Snapshot<M: Model> {
    #[serde(skip, default = "snapshot_magic")]
    pub(crate) magic: u64,
    guid: String,
    model: M,
    store: Store,
    time: f64,
    state: State,
    dirty: bool,
    #[serde(default)]
    inputs_changed: bool,
}

/// Tag and format version at the start of a serialized FMU state.
const STATE_HEADER: &[u8] = b"fmi2-slave state v1\n";

/// 64-bit FNV-1a of `bytes`: detects a corrupted serialized state (not a forged one). Public
/// so that a fuzzer can re-sum an edited payload and reach the checks behind the checksum.
pub fn state_checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

fn snapshot_magic() -> u64 {
    SNAPSHOT_MAGIC
}

/// A co-simulation instance of model `M` (`repr(C)` with the magic first, as [`Snapshot`]).
#[repr(C)]
pub struct Instance<M: Model> {
    pub(crate) magic: u64,
    name: CString,
    logger: Logger,
    log_enabled: [bool; 3],
    state: State,
    store: Store,
    model: M,
    /// Current communication time, s.
    time: f64,
    start_time: f64,
    /// Parameters or inputs changed (before stepping) since the model last initialized.
    dirty: bool,
    /// Inputs set since the model last wrote its outputs (while stepping).
    inputs_changed: bool,
    /// Declaration and element of each value reference (a lookup per get/set element).
    index: Vec<(&'static VarDef, u32)>,
    /// What each FMI 3.0 value reference is (a lookup per FMI 3.0 get/set variable).
    index3: Vec<Option<fmi3::Var3>>,
    /// This model's GUID, stamped on its FMU states.
    guid: String,
}

/// Which FMI the importer called the instance through.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Api {
    Fmi2,
    Fmi3,
}

/// Tolerance on matching the importer's communication point with the FMU's own time:
/// importers accumulate steps such as 0.0099999999999999985 s differently.
fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

impl<M: Model> Instance<M> {
    /// A new instance (the arguments are already checked by the C shim).
    pub fn new(name: &str, logger: Logger, logging_on: bool) -> Self {
        Self {
            magic: INSTANCE_MAGIC,
            name: CString::new(name.replace('\0', " ")).unwrap_or_default(),
            logger,
            log_enabled: [logging_on; 3],
            state: State::Instantiated,
            store: Store::from_table(&M::TABLE),
            model: M::new(),
            time: 0.0,
            start_time: 0.0,
            dirty: true,
            inputs_changed: false,
            index: M::TABLE
                .scalars()
                .map(|(_, def, element)| (def, element))
                .collect(),
            index3: fmi3::Var3::index(&M::TABLE),
            guid: model_description::guid_of(&M::TABLE),
        }
    }

    /// The declaration holding `vr`, with the element index.
    fn lookup(&self, vr: u32) -> Option<(&'static VarDef, u32)> {
        self.index.get(vr as usize).copied()
    }

    pub fn state(&self) -> State {
        self.state
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn store(&self) -> &Store {
        &self.store
    }

    /// Logs `message`. A discarded step and errors are logged even with debug logging off, so
    /// that a call that did not succeed always explains itself.
    pub fn log(&self, status: Status, category: Category, message: &str) {
        if status >= Status::Discard || self.log_enabled[category.index()] {
            emit(&self.logger, &self.name, status, category, message);
        }
    }

    /// The FMI the importer uses.
    pub fn api(&self) -> Api {
        match self.logger {
            Logger::Fmi2(_) => Api::Fmi2,
            Logger::Fmi3 { .. } => Api::Fmi3,
        }
    }

    /// Logs an error (under the FMI 3.0 function's name for an FMI 3.0 importer) and returns
    /// its status.
    pub fn fail(&self, error: &FmiError) -> Status {
        let message = match self.api() {
            Api::Fmi2 => error.to_string(),
            Api::Fmi3 => fmi3::rename(error.to_string()),
        };
        self.log(error.status(), Category::Error, &message);
        error.status()
    }

    fn require(&self, function: &'static str, allowed: &[State]) -> Result<(), FmiError> {
        if allowed.contains(&self.state) {
            Ok(())
        } else {
            Err(FmiError::WrongState {
                function,
                state: self.state,
            })
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), FmiError> {
        if categories.is_empty() {
            self.log_enabled = [on; 3];
            return Ok(());
        }
        let mut chosen = Vec::new();
        for name in categories {
            chosen.push(Category::from_name(name).ok_or_else(|| {
                FmiError::InvalidArgument {
                    function: "fmi2SetDebugLogging",
                    reason: format!(
                        "unknown log category {name:?}; known: logStatusError, logStatusWarning, logEvents"
                    ),
                }
            })?);
        }
        for c in chosen {
            self.log_enabled[c.index()] = on;
        }
        Ok(())
    }

    pub fn setup_experiment(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), FmiError> {
        const F: &str = "fmi2SetupExperiment";
        self.require(F, &[State::Instantiated])?;
        if !start_time.is_finite() {
            return Err(FmiError::InvalidArgument {
                function: F,
                reason: format!("startTime = {start_time} is not finite"),
            });
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return Err(FmiError::InvalidArgument {
                    function: F,
                    reason: format!(
                        "stopTime = {stop} must be finite and not before startTime = {start_time}"
                    ),
                });
            }
        }
        self.start_time = start_time;
        self.time = start_time;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.require("fmi2EnterInitializationMode", &[State::Instantiated])?;
        self.state = State::InitializationMode;
        Ok(())
    }

    fn initialize_model(&mut self, function: &'static str) -> Result<(), FmiError> {
        if self.dirty {
            self.model
                .initialize(&mut self.store, self.start_time)
                .map_err(|source| FmiError::Model { function, source })?;
            self.dirty = false;
        }
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        const F: &str = "fmi2ExitInitializationMode";
        self.require(F, &[State::InitializationMode])?;
        self.dirty = true;
        if let Err(e) = self.initialize_model(F) {
            self.state = State::Error;
            return Err(e);
        }
        self.state = State::StepComplete;
        self.log(
            Status::Ok,
            Category::Events,
            &format!("initialized at t = {} s", self.time),
        );
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<(), FmiError> {
        self.require("fmi2Terminate", &[State::StepComplete, State::StepFailed])?;
        self.state = State::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) {
        self.state = State::Instantiated;
        self.store = Store::from_table(&M::TABLE);
        self.model = M::new();
        self.time = 0.0;
        self.start_time = 0.0;
        self.dirty = true;
        self.inputs_changed = false;
    }

    const GET_STATES: [State; 5] = [
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
    ];

    /// Checks a get call and brings the outputs up to date (during initialization they
    /// follow the parameters set so far).
    fn prepare_get(&mut self, function: &'static str) -> Result<(), FmiError> {
        self.require(function, &Self::GET_STATES)?;
        if self.state == State::InitializationMode {
            self.initialize_model(function)?;
        } else if self.state == State::StepComplete && self.inputs_changed {
            self.model
                .update_outputs(&mut self.store, self.time)
                .map_err(|source| FmiError::Model { function, source })?;
            self.inputs_changed = false;
        }
        Ok(())
    }

    fn check_type(
        &self,
        function: &'static str,
        vr: u32,
        ty: VarType,
        expected: &'static str,
    ) -> Result<(), FmiError> {
        if self.lookup(vr).map(|(def, _)| def.ty) == Some(ty) {
            Ok(())
        } else {
            Err(FmiError::UnknownVr {
                function,
                vr,
                expected,
            })
        }
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmiError> {
        self.get_real_as("fmi2GetReal", vrs, out)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmiError> {
        self.get_integer_as("fmi2GetInteger", vrs, out)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), FmiError> {
        self.get_boolean_as("fmi2GetBoolean", vrs, out)
    }

    pub(crate) fn get_real_as(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        self.prepare_get(function)?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            self.check_type(function, *vr, VarType::Real, "Real")?;
            *o = self.store.raw_real(*vr);
        }
        Ok(())
    }

    pub(crate) fn get_integer_as(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        out: &mut [i32],
    ) -> Result<(), FmiError> {
        self.prepare_get(function)?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            self.check_type(function, *vr, VarType::Integer, "Integer")?;
            *o = self.store.raw_integer(*vr);
        }
        Ok(())
    }

    pub(crate) fn get_boolean_as(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        out: &mut [bool],
    ) -> Result<(), FmiError> {
        self.prepare_get(function)?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            self.check_type(function, *vr, VarType::Boolean, "Boolean")?;
            *o = self.store.raw_boolean(*vr);
        }
        Ok(())
    }

    /// Checks that `vr` (of type `ty`) may be set now with `value`: causality and
    /// variability against the state, finiteness, and the declared min/max.
    fn check_set(
        &self,
        function: &'static str,
        vr: u32,
        ty: VarType,
        expected: &'static str,
        value: f64,
    ) -> Result<(), FmiError> {
        self.check_type(function, vr, ty, expected)?;
        let (def, element) = self.lookup(vr).expect("type checked above");
        // Named only for an error: a set that passes allocates nothing.
        let name = || def.element_name(element);
        // FMI 3.0: a structural parameter may be set in Configuration Mode (and, as fmpy and
        // other importers do, in Instantiated), not in Initialization Mode; in Configuration
        // Mode nothing else may be set.
        let structural = self.api() == Api::Fmi3 && M::TABLE.is_structural(def);
        let allowed = match self.state {
            State::ConfigurationMode => structural,
            State::InitializationMode if structural => false,
            State::Instantiated | State::InitializationMode => def.settable_before_init(),
            State::StepComplete => def.settable_while_stepping(),
            _ => false,
        };
        if !allowed {
            let causality = match def.causality {
                Causality::Parameter if structural => "structural parameter",
                Causality::Parameter if def.variability == Variability::Fixed => "fixed parameter",
                Causality::Parameter => "parameter",
                Causality::Output => "output",
                Causality::Input => "input",
                _ => "not settable",
            };
            return Err(FmiError::NotSettable {
                function,
                name: name(),
                causality: causality.into(),
                state: self.state,
            });
        }
        if !value.is_finite() {
            return Err(FmiError::NonFinite {
                function,
                name: name(),
                value,
            });
        }
        let (min, max) = (
            def.min.unwrap_or(f64::NEG_INFINITY),
            def.max.unwrap_or(f64::INFINITY),
        );
        if value < min || value > max {
            return Err(FmiError::OutOfRange {
                function,
                name: name(),
                value,
                min,
                max,
            });
        }
        Ok(())
    }

    const SET_STATES: [State; 4] = [
        State::Instantiated,
        State::ConfigurationMode,
        State::InitializationMode,
        State::StepComplete,
    ];

    fn mark_set(&mut self, vrs: &[u32]) {
        let any = |causality: Causality| {
            vrs.iter().any(|vr| {
                self.lookup(*vr)
                    .is_some_and(|(def, _)| def.causality == causality)
            })
        };
        let (any_parameter, any_input) = (any(Causality::Parameter), any(Causality::Input));
        if self.state == State::StepComplete {
            self.inputs_changed |= any_input;
        } else if any_parameter || any_input {
            // Before stepping the initial outputs follow the parameters and the inputs (an
            // initial state may depend on both, as GearMesh's static equilibrium on tau1).
            self.dirty = true;
        }
    }

    /// Sets Real variables; nothing is set unless every value is acceptable.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmiError> {
        self.set_real_as("fmi2SetReal", vrs, values)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmiError> {
        self.set_integer_as("fmi2SetInteger", vrs, values)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmiError> {
        self.set_boolean_as("fmi2SetBoolean", vrs, values)
    }

    pub(crate) fn set_real_as(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &[f64],
    ) -> Result<(), FmiError> {
        self.require(function, &Self::SET_STATES)?;
        for (vr, v) in vrs.iter().zip(values) {
            self.check_set(function, *vr, VarType::Real, "Real", *v)?;
        }
        for (vr, v) in vrs.iter().zip(values) {
            self.store.raw_set_real(*vr, *v);
        }
        self.mark_set(vrs);
        Ok(())
    }

    pub(crate) fn set_integer_as(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &[i32],
    ) -> Result<(), FmiError> {
        self.require(function, &Self::SET_STATES)?;
        for (vr, v) in vrs.iter().zip(values) {
            self.check_set(function, *vr, VarType::Integer, "Integer", f64::from(*v))?;
        }
        for (vr, v) in vrs.iter().zip(values) {
            self.store.raw_set_integer(*vr, *v);
        }
        self.mark_set(vrs);
        Ok(())
    }

    pub(crate) fn set_boolean_as(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &[bool],
    ) -> Result<(), FmiError> {
        self.require(function, &Self::SET_STATES)?;
        for vr in vrs {
            self.check_set(function, *vr, VarType::Boolean, "Boolean", 0.0)?;
        }
        for (vr, v) in vrs.iter().zip(values) {
            self.store.raw_set_boolean(*vr, *v);
        }
        self.mark_set(vrs);
        Ok(())
    }

    /// Sets first time derivatives of Real inputs (canInterpolateInputs); the input then
    /// follows a ramp from the current communication point.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), FmiError> {
        const F: &str = "fmi2SetRealInputDerivatives";
        self.require(
            F,
            &[
                State::Instantiated,
                State::InitializationMode,
                State::StepComplete,
            ],
        )?;
        for ((vr, order), v) in vrs.iter().zip(orders).zip(values) {
            self.check_type(F, *vr, VarType::Real, "Real")?;
            let (def, element) = self.lookup(*vr).expect("type checked above");
            let name = def.element_name(element);
            if def.causality != Causality::Input {
                return Err(FmiError::InvalidArgument {
                    function: F,
                    reason: format!("{name} is not an input"),
                });
            }
            if *order != 1 {
                return Err(FmiError::InvalidArgument {
                    function: F,
                    reason: format!(
                        "derivative order {order} of {name}: only order 1 is supported"
                    ),
                });
            }
            if !v.is_finite() {
                return Err(FmiError::NonFinite {
                    function: F,
                    name,
                    value: *v,
                });
            }
        }
        for (vr, v) in vrs.iter().zip(values) {
            self.store.raw_set_derivative(*vr, *v, self.time);
        }
        if self.state == State::StepComplete && !vrs.is_empty() {
            self.inputs_changed = true;
        }
        Ok(())
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError> {
        const F: &str = "fmi2DoStep";
        self.require(F, &[State::StepComplete])?;
        if !(h.is_finite() && h > 0.0) {
            return Err(FmiError::InvalidArgument {
                function: F,
                reason: format!("communicationStepSize = {h} s must be a finite number > 0"),
            });
        }
        if !t.is_finite() || (t - self.time).abs() > time_tolerance(self.time) {
            return Err(FmiError::InvalidArgument {
                function: F,
                reason: format!(
                    "currentCommunicationPoint = {t} s does not match the FMU's time {} s",
                    self.time
                ),
            });
        }
        match self.model.do_step(&mut self.store, self.time, h) {
            Ok(()) => {
                self.time = t + h;
                self.inputs_changed = false;
                Ok(())
            }
            Err(source) => {
                // A step the model could not complete leaves it where it was (fmi2Discard,
                // state StepFailed); an invalid model is an error.
                self.state = match source {
                    ModelError::StepFailed(_) => State::StepFailed,
                    ModelError::Invalid(_) => State::Error,
                };
                Err(FmiError::Model {
                    function: F,
                    source,
                })
            }
        }
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&self) -> Result<f64, FmiError> {
        self.require(
            "fmi2GetRealStatus",
            &[
                State::StepComplete,
                State::StepFailed,
                State::Terminated,
                State::Error,
            ],
        )?;
        Ok(self.time)
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: the FMU never asks to end the simulation.
    pub fn terminated(&self) -> Result<bool, FmiError> {
        self.require(
            "fmi2GetBooleanStatus",
            &[
                State::StepComplete,
                State::StepFailed,
                State::Terminated,
                State::Error,
            ],
        )?;
        Ok(false)
    }

    pub(crate) fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            magic: SNAPSHOT_MAGIC,
            guid: self.guid.clone(),
            model: self.model.clone(),
            store: self.store.clone(),
            time: self.time,
            state: self.state,
            dirty: self.dirty,
            inputs_changed: self.inputs_changed,
        }
    }

    pub(crate) fn restore(&mut self, snapshot: &Snapshot<M>) -> Result<(), FmiError> {
        if snapshot.guid != self.guid {
            return Err(FmiError::InvalidArgument {
                function: "fmi2SetFMUstate",
                reason: "the FMU state was saved by a different FMU (GUID mismatch)".into(),
            });
        }
        // A restored state is checked as initialization checks one (an edited or corrupted
        // state must not bring back parameters that initialization would refuse).
        let mut model = snapshot.model.clone();
        let mut store = snapshot.store.clone();
        store
            .check_shape(&M::TABLE)
            .map_err(|reason| FmiError::InvalidArgument {
                function: "fmi2SetFMUstate",
                reason,
            })?;
        if !snapshot.time.is_finite() {
            return Err(FmiError::InvalidArgument {
                function: "fmi2SetFMUstate",
                reason: format!("the FMU state's time {} is not finite", snapshot.time),
            });
        }
        if matches!(snapshot.state, State::StepComplete | State::StepFailed) {
            model
                .validate_restored(&mut store)
                .map_err(|source| FmiError::Model {
                    function: "fmi2SetFMUstate",
                    source,
                })?;
        }
        self.model = model;
        self.store = store;
        self.time = snapshot.time;
        self.state = snapshot.state;
        self.dirty = snapshot.dirty;
        self.inputs_changed = snapshot.inputs_changed;
        Ok(())
    }

    /// The serialized form: a header (format tag and version), a 64-bit FNV-1a checksum of
    /// the payload, then the payload (the snapshot as JSON, with the GUID).
    pub(crate) fn serialize(snapshot: &Snapshot<M>) -> Result<Vec<u8>, FmiError> {
        let payload = serde_json::to_vec(snapshot)?;
        let mut out = Vec::with_capacity(STATE_HEADER.len() + 8 + payload.len());
        out.extend_from_slice(STATE_HEADER);
        out.extend_from_slice(&state_checksum(&payload).to_le_bytes());
        out.extend_from_slice(&payload);
        Ok(out)
    }

    pub(crate) fn deserialize(bytes: &[u8]) -> Result<Snapshot<M>, FmiError> {
        let bad = |reason: String| FmiError::InvalidArgument {
            function: "fmi2DeSerializeFMUstate",
            reason,
        };
        let rest = bytes.strip_prefix(STATE_HEADER).ok_or_else(|| {
            bad("not a serialized FMU state of this layer (or of another format version)".into())
        })?;
        if rest.len() < 8 {
            return Err(bad("the serialized FMU state is truncated".into()));
        }
        let (sum, payload) = rest.split_at(8);
        if u64::from_le_bytes(sum.try_into().expect("8 bytes")) != state_checksum(payload) {
            return Err(bad(
                "the serialized FMU state is corrupted (checksum mismatch)".into(),
            ));
        }
        Ok(serde_json::from_slice(payload)?)
    }

    /// Marks the instance failed after an internal error (a caught panic).
    pub(crate) fn poison(&mut self, message: &str) {
        self.state = State::Error;
        self.log(Status::Error, Category::Error, message);
    }
}

#[cfg(test)]
#[path = "instance_tests.rs"]
mod tests;
