//! The importer core's state machine (`session.rs`), driven through the C dummy FMU
//! (tests/fixtures/dummy_fmu.c): what an Error or Fatal status leaves the instance in, and the
//! calls it refuses then, before the FMU sees them.

mod common;

use fmi_import::{Error, Fmu, Instance};

const U: u32 = 0;
const Y: u32 = 1;
const FAIL: u32 = 3;

/// The dummy, its requested failure (input `fail`) returning `status` from fmi2DoStep.
fn dummy_failing_with(dir: &std::path::Path, status: &str) -> Fmu {
    let failure = "return fmi2Error;\n    }\n    if (h <= 0.0)";
    let source = common::dummy_source();
    assert!(source.contains(failure), "the dummy's requested failure");
    let so = dir.join("Dummy.so");
    common::compile_so(
        &source.replace(failure, &failure.replace("fmi2Error", status)),
        &so,
    );
    let binary = std::fs::read(&so).unwrap();
    let archive = common::zip_fmu(
        dir,
        "Dummy.fmu",
        &[
            ("modelDescription.xml", common::DUMMY_MD.as_bytes()),
            ("binaries/linux64/Dummy.so", &binary),
        ],
    );
    Fmu::open(archive).unwrap()
}

/// Initialized, then a step that fails.
fn failed_step(fmu: &Fmu) -> (Instance, Error) {
    let mut inst = fmu.instantiate("sm", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.do_step(0.0, 0.1, true).unwrap();
    inst.set_boolean(&[FAIL], &[true]).unwrap();
    let err = inst.do_step(0.1, 0.1, true).unwrap_err();
    (inst, err)
}

/// A refusal of `function` by this side, saying why.
fn assert_refused(result: Result<(), Error>, function: &str, why: &str) {
    match result {
        Err(Error::Usage {
            function: f,
            reason,
            ..
        }) => {
            assert_eq!(f, function);
            assert!(reason.contains(why), "{reason}");
        }
        other => panic!("{function}: expected a refusal, got {other:?}"),
    }
}

#[test]
fn after_fatal_every_call_is_refused_before_the_fmu_sees_it() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = dummy_failing_with(dir.path(), "fmi2Fatal");
    let (mut inst, err) = failed_step(&fmu);
    assert!(
        matches!(&err, Error::Call { function: "fmi2DoStep", status, .. } if *status == fmi_import::Status::Fatal),
        "{err:?}"
    );
    let before = inst.log().len();
    let why = "returned fmi2Fatal before";
    assert_refused(inst.do_step(0.2, 0.1, true), "fmi2DoStep", why);
    assert_refused(inst.set_real(&[U], &[1.0]), "fmi2SetReal", why);
    assert_refused(inst.get_real(&[Y], &mut [0.0]), "fmi2GetReal", why);
    assert_refused(inst.terminate(), "fmi2Terminate", why);
    assert_refused(inst.reset(), "fmi2Reset", why);
    assert_refused(inst.get_fmu_state().map(drop), "fmi2GetFMUstate", why);
    assert_refused(
        inst.set_debug_logging(true, &[]),
        "fmi2SetDebugLogging",
        why,
    );
    assert_eq!(inst.log().len(), before, "the FMU was called");
    // Dropping frees nothing after fmi2Fatal (the standard forbids even fmi2FreeInstance), and
    // the model can be instantiated again.
    drop(inst);
    fmu.instantiate("again", false).unwrap();
}

#[test]
fn after_an_error_reset_starts_the_instance_over() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = dummy_failing_with(dir.path(), "fmi2Error");
    let (mut inst, err) = failed_step(&fmu);
    assert!(
        matches!(&err, Error::Call { function: "fmi2DoStep", status, .. } if *status == fmi_import::Status::Error),
        "{err:?}"
    );
    assert_eq!(
        inst.time(),
        0.1,
        "a failed step does not advance the time [s]"
    );
    inst.reset().unwrap();
    assert_eq!(inst.time(), 0.0);
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_boolean(&[FAIL], &[false]).unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.do_step(0.0, 0.1, true).unwrap();
    assert_eq!(inst.time(), 0.1);
    inst.terminate().unwrap();
}

#[test]
fn a_state_of_another_instance_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = dummy_failing_with(dir.path(), "fmi2Error");
    let (mut a, mut b) = (
        fmu.instantiate("a", false).unwrap(),
        fmu.instantiate("b", false).unwrap(),
    );
    for inst in [&mut a, &mut b] {
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
    }
    let mut state = a.get_fmu_state().unwrap();
    let why = "belongs to another instance";
    assert_refused(b.set_fmu_state(&state), "fmi2SetFMUstate", why);
    assert_refused(b.update_fmu_state(&mut state), "fmi2GetFMUstate", why);
    assert_refused(
        b.serialize_fmu_state(&state).map(drop),
        "fmi2SerializeFMUstate",
        why,
    );
    a.set_fmu_state(&state).unwrap();
    b.free_fmu_state(a.get_fmu_state().unwrap()).unwrap_err();
    a.free_fmu_state(state).unwrap();
}
