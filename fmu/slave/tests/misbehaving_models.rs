//! The slave layer with models that misbehave: one that panics in every callback and one that
//! returns errors. No panic crosses the C boundary; statuses and states follow the standard.

use std::ffi::CString;
use std::ptr::null_mut;

use fmi2_slave::ffi::*;
use fmi2_slave::shim;
use fmi2_slave::{Model, ModelError, Store};
use model_description::VariableTable;
use serde::{Deserialize, Serialize};

const OK: i32 = 0;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;

/// Panics wherever the layer calls it.
#[derive(Clone, Serialize, Deserialize)]
struct Panics;

impl Model for Panics {
    const TABLE: VariableTable = model_description::element::TABLE;
    fn new() -> Self {
        Panics
    }
    fn initialize(&mut self, _: &mut Store, _: f64) -> Result<(), ModelError> {
        panic!("initialize panics")
    }
    fn do_step(&mut self, _: &mut Store, _: f64, _: f64) -> Result<(), ModelError> {
        panic!("do_step panics")
    }
}

/// Initializes, then fails its steps: `Invalid` for a step longer than 1 s, else `StepFailed`.
#[derive(Clone, Serialize, Deserialize)]
struct Fails;

impl Model for Fails {
    const TABLE: VariableTable = model_description::element::TABLE;
    fn new() -> Self {
        Fails
    }
    fn initialize(&mut self, _: &mut Store, _: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _: &mut Store, _: f64, h: f64) -> Result<(), ModelError> {
        if h > 1.0 {
            Err(ModelError::Invalid("a parameter became invalid".into()))
        } else {
            Err(ModelError::StepFailed(
                "the step cannot be completed".into(),
            ))
        }
    }
}

fn callbacks() -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: null_mut(),
    }
}

fn instance<M: Model>() -> Fmi2Component {
    let guid = CString::new(model_description::guid_of(&M::TABLE)).unwrap();
    let cb = callbacks();
    // SAFETY: valid C strings and callbacks for the call.
    let c = unsafe {
        shim::instantiate::<M>(
            c"m".as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            c"file:///tmp".as_ptr(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    c
}

#[test]
fn a_model_that_panics_everywhere_gives_errors_not_unwinding() {
    let c = instance::<Panics>();
    let vr = [0u32];
    let mut x = [0.0];
    // SAFETY: c is live; arrays valid.
    unsafe {
        assert_eq!(shim::setup_experiment::<Panics>(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(shim::enter_initialization_mode::<Panics>(c), OK);
        // Reading outputs in initialization mode initializes the model: it panics.
        assert_eq!(
            shim::get_real::<Panics>(c, vr.as_ptr(), 1, x.as_mut_ptr()),
            ERROR
        );
        // Poisoned: the instance stays in the error state.
        assert_eq!(shim::exit_initialization_mode::<Panics>(c), ERROR);
        assert_eq!(shim::do_step::<Panics>(c, 0.0, 1e-3, 1), ERROR);
        shim::free_instance::<Panics>(c);
    }
}

#[test]
fn a_failed_step_is_discarded_and_an_invalid_model_is_an_error() {
    let c = instance::<Fails>();
    // SAFETY: c is live.
    unsafe {
        assert_eq!(shim::setup_experiment::<Fails>(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(shim::enter_initialization_mode::<Fails>(c), OK);
        assert_eq!(shim::exit_initialization_mode::<Fails>(c), OK);
        let mut state: Fmi2FmuState = null_mut();
        assert_eq!(shim::get_fmu_state::<Fails>(c, &mut state), OK);
        assert_eq!(shim::do_step::<Fails>(c, 0.0, 1e-3, 1), DISCARD);
        // StepFailed: another step is refused until a state is restored.
        assert_eq!(shim::do_step::<Fails>(c, 0.0, 1e-3, 1), ERROR);
        assert_eq!(shim::set_fmu_state::<Fails>(c, state), OK);
        assert_eq!(shim::do_step::<Fails>(c, 0.0, 2.0, 1), ERROR);
        assert_eq!(shim::free_fmu_state::<Fails>(c, &mut state), OK);
        shim::free_instance::<Fails>(c);
    }
}
