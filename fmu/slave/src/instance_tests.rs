//! The instance's state machine and set/get rules in safe Rust, without the C shim: what each
//! state accepts, what a bad value is refused with, and how inputs reach the model.

use model_description::element as e;
use model_description::VariableTable;
use serde::{Deserialize, Serialize};

use super::*;
use crate::ffi::Fmi2CallbackFunctions;

/// φ' = torque_in (the input read ramped by its derivative): a model whose output shows what
/// the layer handed it. `do_step` with a step over 1 s fails as a step the model cannot take.
#[derive(Clone, Serialize, Deserialize)]
struct Ramp {
    phi: f64,
}

impl Model for Ramp {
    const TABLE: VariableTable = e::TABLE;
    fn new() -> Self {
        Ramp { phi: f64::NAN }
    }
    fn initialize(&mut self, store: &mut Store, _: f64) -> Result<(), ModelError> {
        self.phi = store.real(e::PHI_START);
        store.set_real(e::PHI, self.phi);
        Ok(())
    }
    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError> {
        if h > 1.0 {
            return Err(ModelError::StepFailed(format!("h = {h} s is too long")));
        }
        // Exact for a ramped input: the trapezoid of a linear function.
        self.phi += 0.5 * h * (store.input(e::TORQUE_IN, t) + store.input(e::TORQUE_IN, t + h));
        store.set_real(e::PHI, self.phi);
        Ok(())
    }
}

fn instance() -> Instance<Ramp> {
    let callbacks = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    Instance::new("ramp", Logger::Fmi2(callbacks), false)
}

/// An instance brought to StepComplete at t = 0 with φ(0) = `phi0`.
fn stepping(phi0: f64) -> Instance<Ramp> {
    let mut i = instance();
    i.setup_experiment(0.0, None).unwrap();
    i.set_real(&[e::PHI_START.vr], &[phi0]).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

fn phi(i: &mut Instance<Ramp>) -> f64 {
    let mut out = [0.0];
    i.get_real(&[e::PHI.vr], &mut out).unwrap();
    out[0]
}

#[test]
fn the_states_follow_the_calls_that_move_them() {
    let mut i = instance();
    assert_eq!(i.state(), State::Instantiated);
    i.setup_experiment(0.0, Some(1.0)).unwrap();
    i.enter_initialization_mode().unwrap();
    assert_eq!(i.state(), State::InitializationMode);
    i.exit_initialization_mode().unwrap();
    assert_eq!(i.state(), State::StepComplete);
    i.do_step(0.0, 0.1).unwrap();
    assert!((i.time() - 0.1).abs() < 1e-15);
    assert_eq!(i.last_successful_time().unwrap(), i.time());
    i.terminate().unwrap();
    assert_eq!(i.state(), State::Terminated);
    // After Terminate only reads and Reset remain.
    assert!(matches!(
        i.do_step(0.1, 0.1),
        Err(FmiError::WrongState {
            function: "fmi2DoStep",
            state: State::Terminated
        })
    ));
    i.reset();
    assert_eq!((i.state(), i.time()), (State::Instantiated, 0.0));
}

#[test]
fn calls_out_of_their_state_are_refused_naming_function_and_state() {
    let mut i = instance();
    let wrong = |r: Result<(), FmiError>, f: &str| match r {
        Err(err @ FmiError::WrongState { function, .. }) if function == f => err.to_string(),
        other => panic!("{f}: {other:?}"),
    };
    let text = wrong(i.do_step(0.0, 1e-3), "fmi2DoStep");
    assert_eq!(text, "fmi2DoStep is not allowed in state Instantiated");
    wrong(i.exit_initialization_mode(), "fmi2ExitInitializationMode");
    wrong(i.terminate(), "fmi2Terminate");
    assert!(i.last_successful_time().is_err());
    // Reading outputs before initialization mode is refused too.
    assert!(i.get_real(&[e::PHI.vr], &mut [0.0]).is_err());
    let mut s = stepping(0.0);
    wrong(s.setup_experiment(0.0, None), "fmi2SetupExperiment");
    wrong(s.enter_initialization_mode(), "fmi2EnterInitializationMode");
}

#[test]
fn bad_values_are_refused_with_their_name_and_the_allowed_range() {
    let mut i = instance();
    let err = i.set_real(&[e::INERTIA_PARAM.vr], &[-2.0]).unwrap_err();
    assert_eq!(
        err.to_string(),
        "fmi2SetReal: inertia = -2 is outside the allowed range [0, inf]"
    );
    let err = i.set_real(&[e::STIFFNESS.vr], &[f64::NAN]).unwrap_err();
    assert!(
        matches!(err, FmiError::NonFinite { ref name, .. } if name == "stiffness"),
        "{err}"
    );
    // Nothing is set unless every value is acceptable.
    let err = i
        .set_real(&[e::DAMPING.vr, e::INERTIA_PARAM.vr], &[3.0, -1.0])
        .unwrap_err();
    assert!(err.to_string().contains("inertia"), "{err}");
    let mut out = [0.0];
    i.enter_initialization_mode().unwrap();
    i.get_real(&[e::DAMPING.vr], &mut out).unwrap();
    assert_eq!(out[0], 0.0, "a refused call set a value");
    // A value reference of another type, or none at all.
    assert!(matches!(
        i.get_real(&[e::ELEMENT.vr], &mut out),
        Err(FmiError::UnknownVr { .. })
    ));
    assert!(matches!(
        i.get_real(&[1_000_000], &mut out),
        Err(FmiError::UnknownVr { vr: 1_000_000, .. })
    ));
    assert!(i.setup_experiment(0.0, None).is_err());
    let mut j = instance();
    let err = j.setup_experiment(1.0, Some(0.5)).unwrap_err();
    assert!(err.to_string().contains("stopTime = 0.5"), "{err}");
}

#[test]
fn while_stepping_inputs_are_settable_outputs_and_fixed_parameters_are_not() {
    let mut i = stepping(0.0);
    i.set_real(&[e::TORQUE_IN.vr], &[2.0]).unwrap();
    let err = i.set_real(&[e::PHI.vr], &[1.0]).unwrap_err();
    assert!(matches!(err, FmiError::NotSettable { ref causality, .. } if causality == "output"));
    // Element.fmu's parameters are all fixed: settable until initialization ends.
    assert_eq!(
        Ramp::TABLE
            .vr_by_name("stiffness")
            .map(|vr| i.lookup(vr).unwrap().0.variability),
        Some(Variability::Fixed)
    );
    let err = i.set_real(&[e::STIFFNESS.vr], &[1.0]).unwrap_err();
    assert_eq!(
        err.to_string(),
        "fmi2SetReal: stiffness (causality fixed parameter) cannot be set in state StepComplete"
    );
}

#[test]
fn a_step_at_the_wrong_time_or_of_no_length_is_refused_and_importer_rounding_accepted() {
    let mut i = stepping(0.0);
    let err = i.do_step(0.5, 1e-3).unwrap_err();
    assert!(
        err.to_string()
            .contains("currentCommunicationPoint = 0.5 s does not match the FMU's time 0 s"),
        "{err}"
    );
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert!(i.do_step(0.0, h).is_err(), "h = {h} accepted");
    }
    assert_eq!(
        i.state(),
        State::StepComplete,
        "a refused call moved the state"
    );
    // Ten steps of 0.1 summed by the importer differ from 1.0 in the last bits.
    let mut t = 0.0;
    for _ in 0..10 {
        i.do_step(t, 0.1).unwrap();
        t += 0.1;
    }
    assert_ne!(t, 1.0);
    i.do_step(1.0, 0.1).unwrap();
}

#[test]
fn inputs_reach_the_model_ramped_by_the_derivative_the_importer_set() {
    let mut i = stepping(1.0);
    assert_eq!(phi(&mut i), 1.0);
    i.set_real(&[e::TORQUE_IN.vr], &[2.0]).unwrap();
    i.set_real_input_derivatives(&[e::TORQUE_IN.vr], &[1], &[4.0])
        .unwrap();
    i.do_step(0.0, 0.5).unwrap();
    // ∫₀^0.5 (2 + 4t) dt = 1 + 0.5
    assert!((phi(&mut i) - 2.5).abs() < 1e-15, "{}", phi(&mut i));
    // A derivative of a parameter or of order 2 is refused.
    assert!(i
        .set_real_input_derivatives(&[e::INERTIA_PARAM.vr], &[1], &[1.0])
        .is_err());
    assert!(i
        .set_real_input_derivatives(&[e::TORQUE_IN.vr], &[2], &[1.0])
        .is_err());
}

#[test]
fn a_failed_step_leaves_the_time_and_step_failed_accepts_only_what_it_should() {
    let mut i = stepping(0.0);
    i.do_step(0.0, 0.25).unwrap();
    let err = i.do_step(0.25, 2.0).unwrap_err();
    assert!(err.to_string().contains("too long"), "{err}");
    assert_eq!(i.state(), State::StepFailed);
    assert_eq!(i.last_successful_time().unwrap(), 0.25);
    assert!(i.do_step(0.25, 0.1).is_err());
    assert!(phi(&mut i).is_finite());
    i.terminate().unwrap();
}

#[test]
fn reset_brings_back_the_start_values() {
    let mut i = stepping(3.0);
    i.do_step(0.0, 0.1).unwrap();
    i.reset();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    assert_eq!(phi(&mut i), 0.0, "phi_start's start value is 0");
}

#[test]
fn an_unknown_log_category_is_refused_naming_the_known_ones() {
    let mut i = instance();
    let err = i
        .set_debug_logging(true, &["logEverything".into()])
        .unwrap_err();
    assert!(err
        .to_string()
        .contains("logStatusError, logStatusWarning, logEvents"));
    i.set_debug_logging(true, &["logEvents".into()]).unwrap();
}
