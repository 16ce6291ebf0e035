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

/// The co-simulation state machine of FMI 2.0 (section 4.2.4), call by call: which functions
/// each state accepts (not refused with fmi2Error) and which it refuses.
#[test]
fn the_state_machine_accepts_exactly_what_the_standard_allows() {
    #[derive(Debug, Clone, Copy, PartialEq)]
    enum S {
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    }
    const ALL: [S; 6] = [
        S::Instantiated,
        S::InitializationMode,
        S::StepComplete,
        S::StepFailed,
        S::Terminated,
        S::Error,
    ];
    // Drives a fresh `Fails` instance into `s`.
    let into = |s: S| -> Fmi2Component {
        let c = instance::<Fails>();
        // SAFETY: c is live.
        unsafe {
            if s == S::Instantiated {
                return c;
            }
            assert_eq!(shim::setup_experiment::<Fails>(c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(shim::enter_initialization_mode::<Fails>(c), OK);
            if s == S::InitializationMode {
                return c;
            }
            assert_eq!(shim::exit_initialization_mode::<Fails>(c), OK);
            match s {
                S::StepComplete => {}
                S::StepFailed => assert_eq!(shim::do_step::<Fails>(c, 0.0, 1e-3, 1), DISCARD),
                S::Terminated => assert_eq!(shim::terminate::<Fails>(c), OK),
                S::Error => assert_eq!(shim::do_step::<Fails>(c, 0.0, 2.0, 1), ERROR),
                _ => unreachable!(),
            }
        }
        c
    };
    use S::*;
    // Value references: 0 is the input torque_in, 6 the output phi of Element's table.
    type Call = unsafe fn(Fmi2Component) -> Fmi2Status;
    let calls: Vec<(&str, Call, &[S])> = vec![
        (
            "fmi2SetupExperiment",
            |c| unsafe { shim::setup_experiment::<Fails>(c, 0, 0.0, 0.0, 0, 0.0) },
            &[Instantiated],
        ),
        (
            "fmi2EnterInitializationMode",
            |c| unsafe { shim::enter_initialization_mode::<Fails>(c) },
            &[Instantiated],
        ),
        (
            "fmi2ExitInitializationMode",
            |c| unsafe { shim::exit_initialization_mode::<Fails>(c) },
            &[InitializationMode],
        ),
        (
            "fmi2DoStep",
            |c| unsafe { shim::do_step::<Fails>(c, 0.0, 1e-3, 1) },
            &[StepComplete],
        ),
        (
            "fmi2Terminate",
            |c| unsafe { shim::terminate::<Fails>(c) },
            &[StepComplete, StepFailed],
        ),
        (
            "fmi2Reset",
            |c| unsafe { shim::reset::<Fails>(c) },
            &[
                Instantiated,
                InitializationMode,
                StepComplete,
                StepFailed,
                Terminated,
                Error,
            ],
        ),
        (
            "fmi2GetReal (output)",
            |c| unsafe {
                let mut x = [0.0];
                shim::get_real::<Fails>(c, [6u32].as_ptr(), 1, x.as_mut_ptr())
            },
            &[
                InitializationMode,
                StepComplete,
                StepFailed,
                Terminated,
                Error,
            ],
        ),
        (
            "fmi2SetReal (input)",
            |c| unsafe { shim::set_real::<Fails>(c, [0u32].as_ptr(), 1, [1.0].as_ptr()) },
            &[Instantiated, InitializationMode, StepComplete],
        ),
        (
            "fmi2SetRealInputDerivatives",
            |c| unsafe {
                shim::set_real_input_derivatives::<Fails>(
                    c,
                    [0u32].as_ptr(),
                    1,
                    [1].as_ptr(),
                    [1.0].as_ptr(),
                )
            },
            &[Instantiated, InitializationMode, StepComplete],
        ),
        (
            "fmi2GetFMUstate",
            |c| unsafe {
                let mut st: Fmi2FmuState = null_mut();
                let r = shim::get_fmu_state::<Fails>(c, &mut st);
                if r == OK {
                    shim::free_fmu_state::<Fails>(c, &mut st);
                }
                r
            },
            &[
                Instantiated,
                InitializationMode,
                StepComplete,
                StepFailed,
                Terminated,
                Error,
            ],
        ),
    ];
    let mut wrong = Vec::new();
    for (name, call, allowed) in &calls {
        for s in ALL {
            let c = into(s);
            // SAFETY: c is live; each call's arrays are valid.
            let status = unsafe { call(c) };
            let accepted = status != ERROR;
            if accepted != allowed.contains(&s) {
                wrong.push(format!(
                    "{name} in {s:?}: status {status}, the standard {}",
                    if allowed.contains(&s) {
                        "allows it"
                    } else {
                        "refuses it"
                    }
                ));
            }
            // SAFETY: c is live, freed once.
            unsafe { shim::free_instance::<Fails>(c) };
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
