//! Driving an instance of the C dummy FMU (tests/fixtures/dummy_fmu.c).

mod common;

use std::time::Instant;

use fmi_import::{Error, Fmu, Status, StatusKind};

struct Fixture {
    _dir: tempfile::TempDir,
    fmu: Fmu,
}

fn fixture() -> Fixture {
    let dir = tempfile::tempdir().unwrap();
    let fmu = Fmu::open(common::dummy_fmu(dir.path())).unwrap();
    Fixture { _dir: dir, fmu }
}

const U: u32 = 0;
const Y: u32 = 1;
const STEPS: u32 = 2;
const FAIL: u32 = 3;
const K: u32 = 4;
const LABEL: u32 = 5;

fn initialized(fmu: &Fmu, name: &str) -> fmi_import::Instance {
    let mut inst = fmu.instantiate(name, true).unwrap();
    inst.setup_experiment(Some(1e-6), 0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_real(&[K], &[2.0]).unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

#[test]
fn simulate() {
    let fx = fixture();
    let md = fx.fmu.model_description();
    assert_eq!(md.vr("y").unwrap(), Y);
    let mut inst = initialized(&fx.fmu, "sim");

    // The logger formatted the FMU's variadic arguments.
    let log = inst.log();
    assert_eq!(log.len(), 1, "{log:?}");
    assert_eq!(log[0].instance_name, "sim");
    assert_eq!(log[0].category, "logAll");
    assert!(
        log[0]
            .message
            .starts_with("instantiated sim (42) resources=file:///"),
        "{}",
        log[0].message
    );

    let h = 0.01;
    for k in 0..10 {
        inst.set_real(&[U], &[1.0]).unwrap();
        inst.do_step(k as f64 * h, h, true).unwrap();
    }
    assert!((inst.time() - 0.1).abs() < 1e-12);
    let mut y = [0.0; 2];
    inst.get_real(&[Y, K], &mut y).unwrap();
    assert!((y[0] - 0.2).abs() < 1e-12, "y = {}", y[0]);
    assert_eq!(y[1], 2.0);
    let mut steps = [0];
    inst.get_integer(&[STEPS], &mut steps).unwrap();
    assert_eq!(steps[0], 10);
    let mut flag = [true];
    inst.get_boolean(&[FAIL], &mut flag).unwrap();
    assert!(!flag[0]);
    inst.set_string(&[LABEL], &["gear pair"]).unwrap();
    assert_eq!(inst.get_string(&[LABEL]).unwrap(), ["gear pair"]);
    let mut d = [1.0];
    inst.get_real_output_derivatives(&[Y], &[1], &mut d)
        .unwrap();
    assert_eq!(d[0], 0.0);
    assert!(
        (inst
            .get_real_status(StatusKind::LastSuccessfulTime)
            .unwrap()
            - 0.1)
            .abs()
            < 1e-12
    );
    assert_eq!(
        inst.get_status(StatusKind::DoStepStatus).unwrap(),
        Status::Ok
    );

    assert!(!inst.get_boolean_status(StatusKind::Terminated).unwrap());
    inst.terminate().unwrap();
    assert!(inst.get_boolean_status(StatusKind::Terminated).unwrap());
    assert_eq!(inst.take_log().last().unwrap().message, "terminated");
    assert!(inst.log().is_empty());

    inst.reset().unwrap();
    inst.get_real(&[Y], &mut y[..1]).unwrap();
    assert_eq!(y[0], 0.0);
}

#[test]
fn error_status_names_function_time_and_log() {
    let fx = fixture();
    let mut inst = initialized(&fx.fmu, "failing");
    inst.do_step(0.0, 0.5, true).unwrap();
    inst.set_boolean(&[FAIL], &[true]).unwrap();
    let err = inst.do_step(0.5, 0.5, true).unwrap_err();
    match &err {
        Error::Call {
            function,
            status,
            time,
            log,
            instance,
        } => {
            assert_eq!(*function, "fmi2DoStep");
            assert_eq!(*status, Status::Error);
            assert_eq!(*time, 0.5);
            assert_eq!(instance, "failing");
            // Only this call's messages, not the earlier "instantiated" one; a message longer
            // than the C shim's stack buffer arrives whole.
            assert_eq!(log.len(), 1, "{log:?}");
            assert!(log[0]
                .message
                .starts_with("failure requested at t=0.5: xxx"));
            assert!(log[0].message.ends_with("xxxEND"));
            assert_eq!(
                log[0].message.len(),
                "failure requested at t=0.5: ".len() + 699 + 3
            );
        }
        other => panic!("{other:?}"),
    }
    let msg = err.to_string();
    assert!(
        msg.contains("fmi2DoStep returned fmi2Error at t=0.5"),
        "{msg}"
    );
    assert!(msg.contains("failure requested"), "{msg}");
    assert_eq!(err.status(), Some(Status::Error));
    // Dropping after fmi2Error frees without fmi2Terminate (not allowed in the error state).
}

#[test]
fn bad_value_reference_is_an_error_with_the_fmu_message() {
    let fx = fixture();
    let mut inst = initialized(&fx.fmu, "vr");
    let mut v = [0.0];
    let err = inst.get_real(&[99], &mut v).unwrap_err();
    let msg = err.to_string();
    assert!(msg.contains("fmi2GetReal returned fmi2Error"), "{msg}");
    assert!(msg.contains("bad value reference 99"), "{msg}");
}

#[test]
fn discard_then_status_queries() {
    let fx = fixture();
    let mut inst = initialized(&fx.fmu, "discard");
    inst.set_real(&[U], &[1.0]).unwrap();
    inst.do_step(0.0, 0.25, true).unwrap();
    let err = inst.do_step(0.25, 0.0, true).unwrap_err();
    assert_eq!(err.status(), Some(Status::Discard), "{err}");
    assert!(
        err.to_string().contains("step size 0 is not positive"),
        "{err}"
    );
    assert_eq!(
        inst.get_real_status(StatusKind::LastSuccessfulTime)
            .unwrap(),
        0.25
    );
    assert!(!inst.get_boolean_status(StatusKind::Terminated).unwrap());
    // Discard is not fatal: the simulation goes on.
    inst.do_step(0.25, 0.25, true).unwrap();
}

#[test]
fn warnings_are_errors_unless_disabled() {
    let fx = fixture();
    let mut inst = initialized(&fx.fmu, "warn");
    let err = inst
        .set_real_input_derivatives(&[U], &[1], &[3.0])
        .unwrap_err();
    assert_eq!(err.status(), Some(Status::Warning));
    assert!(
        err.to_string().contains("fmi2SetRealInputDerivatives"),
        "{err}"
    );
    assert!(
        err.to_string()
            .contains("ignoring derivative 1 of vr 0 = 3"),
        "{err}"
    );
    inst.set_warnings_as_errors(false);
    inst.set_real_input_derivatives(&[U], &[1], &[3.0]).unwrap();
    assert_eq!(inst.log().last().unwrap().status, Status::Warning);
}

#[test]
fn slice_length_mismatch_is_refused() {
    let fx = fixture();
    let mut inst = initialized(&fx.fmu, "len");
    let err = inst.set_real(&[U, K], &[1.0]).unwrap_err();
    assert!(
        matches!(
            err,
            Error::Usage {
                function: "fmi2SetReal",
                ..
            }
        ),
        "{err:?}"
    );
}

#[test]
fn guid_mismatch_quotes_the_fmu_log() {
    let fx = fixture();
    let err = fx
        .fmu
        .instantiate_with_guid("wrong", "{00000000-0000-0000-0000-000000000000}", false)
        .unwrap_err();
    match &err {
        Error::Instantiate { log, guid, .. } => {
            assert_eq!(guid, "{00000000-0000-0000-0000-000000000000}");
            assert!(
                log.iter().any(|r| r.message.contains("GUID mismatch")),
                "{log:?}"
            );
        }
        other => panic!("{other:?}"),
    }
    assert!(err.to_string().contains("returned NULL"), "{err}");
    assert!(err.to_string().contains("GUID mismatch: expected"), "{err}");
}

#[test]
fn fmu_state_round_trip_and_serialization() {
    let fx = fixture();
    let mut inst = initialized(&fx.fmu, "state");
    inst.set_real(&[U], &[1.0]).unwrap();
    inst.do_step(0.0, 0.1, false).unwrap();
    let mut saved = inst.get_fmu_state().unwrap();
    let mut y = [0.0];
    let run = |inst: &mut fmi_import::Instance, y: &mut [f64; 1]| {
        for k in 1..5 {
            inst.do_step(k as f64 * 0.1, 0.1, false).unwrap();
        }
        inst.get_real(&[Y], y).unwrap();
        y[0]
    };
    let first = run(&mut inst, &mut y);
    inst.set_fmu_state(&saved).unwrap();
    let again = run(&mut inst, &mut y);
    assert_eq!(first, again);

    // Update in place, serialize, deserialize into a new state.
    inst.update_fmu_state(&mut saved).unwrap();
    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    inst.do_step(0.5, 0.1, false).unwrap();
    let restored = inst.deserialize_fmu_state(&bytes).unwrap();
    inst.set_fmu_state(&restored).unwrap();
    inst.get_real(&[Y], &mut y).unwrap();
    assert_eq!(y[0], again);
    inst.free_fmu_state(restored).unwrap();

    // A state of another instance is refused; a dropped one is freed by its instance.
    let mut other = initialized(&fx.fmu, "other");
    let err = other.set_fmu_state(&saved).unwrap_err();
    assert!(matches!(err, Error::Usage { .. }), "{err:?}");
    drop(saved);
    let s = inst.get_fmu_state().unwrap();
    drop(inst);
    drop(s); // after its instance: a no-op, not a use-after-free
}

#[test]
fn instances_on_many_threads() {
    let fx = fixture();
    let fmu = &fx.fmu;
    let results: Vec<f64> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4)
            .map(|i| {
                scope.spawn(move || {
                    let mut inst = initialized(fmu, &format!("worker{i}"));
                    inst.set_real(&[U], &[i as f64]).unwrap();
                    for k in 0..100 {
                        inst.do_step(k as f64 * 0.01, 0.01, true).unwrap();
                    }
                    let mut y = [0.0];
                    inst.get_real(&[Y], &mut y).unwrap();
                    y[0]
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (i, y) in results.iter().enumerate() {
        assert!((y - 2.0 * i as f64).abs() < 1e-9, "worker {i}: {y}");
    }

    // An instance moved to another thread keeps working there.
    let mut inst = initialized(fmu, "moved");
    let inst = std::thread::spawn(move || {
        inst.do_step(0.0, 0.1, true).unwrap();
        inst
    })
    .join()
    .unwrap();
    assert!((inst.time() - 0.1).abs() < 1e-12);
}

#[test]
fn only_one_instance_per_process_is_enforced() {
    let dir = tempfile::tempdir().unwrap();
    let md = common::DUMMY_MD.replace(
        "canSerializeFMUstate=\"true\"",
        "canSerializeFMUstate=\"true\" canBeInstantiatedOnlyOncePerProcess=\"true\"",
    );
    let fmu = Fmu::open(common::dummy_fmu_with(dir.path(), &md)).unwrap();
    let first = fmu.instantiate("one", false).unwrap();
    let err = fmu.instantiate("two", false).unwrap_err();
    assert!(matches!(err, Error::OnlyOneInstance { .. }), "{err:?}");
    drop(first);
    fmu.instantiate("three", false).unwrap();
}

/// Per-call overhead of the safe wrapper: run with
/// `cargo test -p fmi-import --release --test instance -- --ignored --nocapture overhead`.
#[test]
#[ignore = "timing, run by hand in release mode"]
fn overhead() {
    let fx = fixture();
    let mut inst = initialized(&fx.fmu, "bench");
    let vrs = [Y, U, K];
    let mut out = [0.0; 3];
    let n = 5_000_000;
    let t0 = Instant::now();
    for k in 0..n {
        inst.do_step(k as f64 * 1e-6, 1e-6, true).unwrap();
    }
    let step = t0.elapsed().as_nanos() as f64 / n as f64;
    let t0 = Instant::now();
    for _ in 0..n {
        inst.get_real(&vrs, &mut out).unwrap();
    }
    let get = t0.elapsed().as_nanos() as f64 / n as f64;
    let t0 = Instant::now();
    for _ in 0..n {
        inst.set_real(&[U], &[1.0]).unwrap();
    }
    let set = t0.elapsed().as_nanos() as f64 / n as f64;
    println!("do_step {step:.1} ns, get_real(3) {get:.1} ns, set_real(1) {set:.1} ns per call (dummy FMU, wrapper + FMU)");
    std::hint::black_box(out);
}
