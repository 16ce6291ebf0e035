//! Bad input at the FMI level, through the real shared library: every case returns an error
//! status and logs a message naming the value and what is allowed, with no crash.

use fmi_import::{Error, Fmu, Instance};
use gearmesh_tests::open_gearmesh;

/// The FMU's log message of a failed call.
fn message(e: &Error) -> String {
    match e {
        Error::Call { log, .. } => log
            .iter()
            .map(|r| r.message.clone())
            .collect::<Vec<_>>()
            .join(" | "),
        other => panic!("expected an FMI call error, got {other}"),
    }
}

fn in_init(fmu: &Fmu) -> Instance {
    let mut inst = fmu.instantiate("errors", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst
}

/// Each invalid parameter is refused when initialization ends, naming the variable.
#[test]
fn invalid_parameters_are_refused_at_exit_initialization() {
    let fmu = open_gearmesh();
    let md = fmu.model_description().clone();
    let reals: &[(&str, f64, &str)] = &[
        ("J1", 0.0, "J1"),
        ("J2", 0.0, "J2"),
        ("rb1", 0.0, "rb1"),
        ("rb2", 0.0, "rb2"),
        ("k_mean", 0.0, "k_mean"),
        ("k_cos[1]", 6.0e7, "k(psi)"), // amplitude above the 5e7 mean: k < 0 on part of the cycle
        ("k_cos[5]", 1.0e6, "k_harmonics"), // beyond k_harmonics = 1 (set below)
        ("te_sin[2]", 1.0e-6, "te_harmonics"), // beyond te_harmonics = 1 (set below)
        ("pitch_dev[30]", 1.0e-6, "z1"),
    ];
    for (name, value, named) in reals {
        let mut inst = in_init(&fmu);
        // Both counts start at 32 (every coefficient in use): lower them so that a
        // coefficient beyond the count is refused.
        let counts = [
            md.vr("k_harmonics").unwrap(),
            md.vr("te_harmonics").unwrap(),
        ];
        inst.set_integer(&counts, &[1, 1]).unwrap();
        inst.set_real(&[md.vr(name).unwrap()], &[*value]).unwrap();
        let e = inst.exit_initialization_mode().expect_err(name);
        let m = message(&e);
        assert!(m.contains(named), "{name} = {value}: {m}");
    }
    let ints: &[(&str, i32, &str)] = &[("z1", 0, "z1"), ("z2", 0, "z2")];
    for (name, value, named) in ints {
        let mut inst = in_init(&fmu);
        // The declared min refuses these at the set already.
        let e = inst
            .set_integer(&[md.vr(name).unwrap()], &[*value])
            .expect_err(name);
        assert!(message(&e).contains(named), "{}", message(&e));
    }
}

/// Values outside a variable's declared range, or not finite, are refused when set.
#[test]
fn out_of_range_and_non_finite_values_are_refused_when_set() {
    let fmu = open_gearmesh();
    let md = fmu.model_description().clone();
    let mut inst = in_init(&fmu);
    for (name, value) in [
        ("backlash_half", -1e-6),
        ("damping_ratio", -0.1),
        ("J1", f64::NAN),
        ("tau1", f64::INFINITY),
        ("step_fraction_mesh", 0.9),
    ] {
        let e = inst
            .set_real(&[md.vr(name).unwrap()], &[value])
            .expect_err(name);
        let m = message(&e);
        assert!(m.contains(name), "{name} = {value}: {m}");
    }
    let e = inst
        .set_integer(&[md.vr("k_harmonics").unwrap()], &[33])
        .expect_err("33 harmonics");
    assert!(
        message(&e).contains("k_harmonics") && message(&e).contains("32"),
        "{}",
        message(&e)
    );
    // The instance is still usable: the refused values were not applied.
    inst.exit_initialization_mode().unwrap();
}

/// Calls in the wrong state, unknown value references, outputs and fixed parameters set
/// while stepping, and bad step sizes: error status and a message, the instance survives.
#[test]
fn wrong_state_and_bad_calls() {
    let fmu = open_gearmesh();
    let md = fmu.model_description().clone();
    let mut inst = fmu.instantiate("states", false).unwrap();
    let e = inst
        .do_step(0.0, 1e-4, true)
        .expect_err("doStep before initialization");
    assert!(
        message(&e).contains("fmi2DoStep") && message(&e).contains("Instantiated"),
        "{}",
        message(&e)
    );
    let mut out = [0.0];
    assert!(inst
        .get_real(&[md.vr("mesh_force").unwrap()], &mut out)
        .is_err());
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    let e = inst
        .setup_experiment(None, 0.0, None)
        .expect_err("setup twice");
    assert!(message(&e).contains("fmi2SetupExperiment"));
    inst.set_real(
        &[md.vr("tau1").unwrap(), md.vr("tau2").unwrap()],
        &[5.0, 5.0 * 0.017673 / 0.0135946],
    )
    .unwrap();
    inst.exit_initialization_mode().unwrap();

    let e = inst
        .set_real(&[md.vr("J1").unwrap()], &[1e-5])
        .expect_err("fixed parameter after init");
    assert!(
        message(&e).contains("J1") && message(&e).contains("fixed parameter"),
        "{}",
        message(&e)
    );
    let e = inst
        .set_real(&[md.vr("mesh_force").unwrap()], &[1.0])
        .expect_err("setting an output");
    assert!(message(&e).contains("mesh_force"), "{}", message(&e));
    let e = inst
        .get_real(&[99_999], &mut out)
        .expect_err("unknown value reference");
    assert!(message(&e).contains("99999"), "{}", message(&e));
    let e = inst
        .set_real(&[md.vr("tau1").unwrap()], &[f64::NAN])
        .expect_err("NaN input");
    assert!(
        message(&e).contains("tau1") && message(&e).contains("finite"),
        "{}",
        message(&e)
    );
    for h in [0.0, -1e-4, f64::NAN] {
        let e = inst.do_step(0.0, h, true).expect_err("bad step");
        assert!(
            message(&e).contains("communicationStepSize"),
            "{}",
            message(&e)
        );
    }
    let e = inst
        .do_step(0.5, 1e-4, true)
        .expect_err("wrong communication point");
    assert!(
        message(&e).contains("currentCommunicationPoint"),
        "{}",
        message(&e)
    );
    let e = inst
        .set_real_input_derivatives(&[md.vr("tau1").unwrap()], &[2], &[1.0])
        .expect_err("second derivative");
    assert!(message(&e).contains("order 2"), "{}", message(&e));
    // Still stepping normally after all that.
    inst.do_step(0.0, 1e-4, true).unwrap();
    inst.get_real(&[md.vr("mesh_force").unwrap()], &mut out)
        .unwrap();
    assert!(
        (out[0] - 5.0 / 0.0135946).abs() < 1.0,
        "mesh force {}",
        out[0]
    );
    inst.terminate().unwrap();
}

/// A step that would need more internal steps than allowed ends promptly with fmi2Discard
/// and a message, instead of running for minutes; the master can go back to a saved state and
/// retry with a shorter step, as the standard describes for fmi2Discard.
#[test]
fn an_overlong_step_is_discarded_not_hung() {
    let fmu = open_gearmesh();
    let md = fmu.model_description().clone();
    let mut inst = in_init(&fmu);
    inst.set_integer(&[md.vr("max_substeps").unwrap()], &[1000])
        .unwrap();
    inst.exit_initialization_mode().unwrap();
    let saved = inst.get_fmu_state().unwrap();
    let started = std::time::Instant::now();
    let e = inst.do_step(0.0, 10.0, true).expect_err("10 s in one step");
    assert!(message(&e).contains("max_substeps"), "{}", message(&e));
    assert_eq!(e.status(), Some(fmi_import::Status::Discard), "{e}");
    assert!(started.elapsed().as_secs() < 5);
    // StepFailed: the last successful time is still the start, and stepping on is refused
    // until a state is restored.
    let last = inst
        .get_real_status(fmi_import::StatusKind::LastSuccessfulTime)
        .unwrap();
    assert_eq!(last, 0.0);
    assert!(inst.do_step(0.0, 1e-4, true).is_err());
    inst.set_fmu_state(&saved).unwrap();
    inst.do_step(0.0, 1e-4, true)
        .expect("a shorter step after restoring");
    inst.free_fmu_state(saved).unwrap();
    inst.terminate().unwrap();
}

/// Two instances in one process are independent.
#[test]
fn two_instances_are_independent() {
    let fmu = open_gearmesh();
    let md = fmu.model_description().clone();
    let run = |inst: &mut Instance, tau: f64| {
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.set_real(
            &[md.vr("tau1").unwrap(), md.vr("tau2").unwrap()],
            &[tau, tau * 0.017673 / 0.0135946],
        )
        .unwrap();
        inst.exit_initialization_mode().unwrap();
    };
    let mut a = fmu.instantiate("a", false).unwrap();
    let mut b = fmu.instantiate("b", false).unwrap();
    run(&mut a, 5.0);
    run(&mut b, 10.0);
    let vr = md.vr("mesh_force").unwrap();
    let (mut fa, mut fb) = ([0.0], [0.0]);
    for k in 0..10 {
        a.do_step(k as f64 * 1e-4, 1e-4, true).unwrap();
        b.do_step(k as f64 * 1e-4, 1e-4, true).unwrap();
    }
    a.get_real(&[vr], &mut fa).unwrap();
    b.get_real(&[vr], &mut fb).unwrap();
    assert!((fb[0] / fa[0] - 2.0).abs() < 1e-6, "{} vs {}", fa[0], fb[0]);
}

/// Every output is checked, not only the state: a far-end input that makes a port torque
/// infinite discards the step instead of returning fmi2OK with an infinite output.
#[test]
fn a_non_finite_output_discards_the_step() {
    let fmu = open_gearmesh();
    let md = fmu.model_description().clone();
    let mut inst = in_init(&fmu);
    inst.set_real(&[md.vr("shaft1_stiffness").unwrap()], &[500.0])
        .unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.set_real(&[md.vr("phi1_drive").unwrap()], &[1e308])
        .unwrap();
    let e = inst
        .do_step(0.0, 1e-5, true)
        .expect_err("an infinite shaft torque");
    assert_eq!(e.status(), Some(fmi_import::Status::Discard), "{e}");
    assert!(message(&e).contains("finite"), "{}", message(&e));
}
