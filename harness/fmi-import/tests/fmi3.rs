//! FMI 3.0 import through the FMI 2.0-shaped API: the scalar view of the C dummy
//! (tests/fixtures/dummy_fmu3.c), structural parameters and arrays, stepping, FMU states and
//! refusals.

mod common;

use common::{dummy3_fmu, dummy3_fmu_with, zip_fmu, DUMMY3_MD, DUMMY3_TOKEN};
use fmi_import::{
    Causality, Error, Fmu, Instance, ModelDescription, SimpleTypeKind, Status, StatusKind,
    VariableKind,
};

struct Fixture {
    _dir: tempfile::TempDir,
    fmu: Fmu,
}

fn fixture() -> Fixture {
    let dir = tempfile::tempdir().unwrap();
    let fmu = Fmu::open(dummy3_fmu(dir.path())).unwrap();
    Fixture { _dir: dir, fmu }
}

fn vr(fmu: &Fmu, name: &str) -> u32 {
    fmu.model_description().vr(name).unwrap()
}

/// Instantiated and initialized as the harness's FmuComponent does it: parameters set after
/// enter_initialization_mode.
fn initialized(fmu: &Fmu, name: &str) -> Instance {
    let mut inst = fmu.instantiate(name, true).unwrap();
    inst.setup_experiment(Some(1e-6), 0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_real(&[vr(fmu, "u")], &[1.0]).unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

#[test]
fn scalar_view() {
    let fx = fixture();
    let fmu = &fx.fmu;
    assert_eq!(fmu.fmi_version(), "3.0");
    assert!(fmu
        .library_path()
        .ends_with("binaries/x86_64-linux/Dummy3.so"));
    assert!(fmu.resource_location().starts_with('/'));
    assert!(fmu.resource_location().ends_with("/resources/"));
    assert!(fmu.raw_functions().is_none() && fmu.raw_functions3().is_some());

    let md = fmu.model_description();
    assert!(md.is_fmi3());
    assert_eq!(md.fmi_version, "3.0");
    assert_eq!(md.guid, DUMMY3_TOKEN);
    assert_eq!(md.model_name, "Dummy3");
    let names: Vec<&str> = md.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "time", "u", "y", "n", "a[1]", "a[2]", "a[3]", "on", "big", "s", "m[1,1]", "m[1,2]",
            "m[1,3]", "m[2,1]", "m[2,2]", "m[2,3]", "level"
        ]
    );
    // Synthetic value references: consecutive positions.
    for (i, v) in md.variables.iter().enumerate() {
        assert_eq!(v.value_reference, i as u32, "{}", v.name);
    }
    assert_eq!(
        md.fmi3_value_reference(md.vr("a[2]").unwrap()),
        Some((4, 1))
    );
    assert_eq!(
        md.fmi3_value_reference(md.vr("m[2,1]").unwrap()),
        Some((8, 3))
    );
    let c = |n: &str| md.variable(n).unwrap().causality;
    assert_eq!(c("time"), Causality::Independent);
    assert_eq!(c("u"), Causality::Input);
    assert_eq!(c("y"), Causality::Output);
    assert_eq!(c("n"), Causality::Parameter);
    assert_eq!(c("a[3]"), Causality::Parameter);
    assert!(matches!(
        md.variable("a[2]").unwrap().kind,
        VariableKind::Real(ref r) if r.start == Some(2.0)
    ));
    assert!(matches!(
        md.variable("n").unwrap().kind,
        VariableKind::Integer(ref i) if i.start == Some(3)
    ));
    assert!(
        matches!(md.variable("on").unwrap().kind, VariableKind::Boolean(ref b) if b.start == Some(true))
    );
    assert!(
        matches!(md.variable("s").unwrap().kind, VariableKind::String(ref s) if s.start.as_deref() == Some("hello"))
    );
    assert!(matches!(
        md.variable("m[1,1]").unwrap().kind,
        VariableKind::Integer(_)
    ));
    assert_eq!(md.unit_of(md.variable("y").unwrap()), Some("m"));
    // Binary and an Int64 whose max is beyond i32 are not in the view.
    assert!(md.variable("blob").is_err());
    assert!(md.variable("wide").is_err());

    // ModelStructure in the view's 1-based indices; an array's entry for each element.
    let idx = |n: &str| md.vr(n).unwrap() + 1;
    let outs = &md.model_structure.outputs;
    assert_eq!(outs.len(), 1 + 1 + 6);
    assert_eq!(outs[0].index, idx("y"));
    assert_eq!(
        outs[0].dependencies.as_deref(),
        Some(&[idx("u"), idx("a[1]"), idx("a[2]"), idx("a[3]")][..])
    );
    assert_eq!(
        outs[0].dependencies_kind.as_ref().unwrap(),
        &["dependent", "constant", "constant", "constant"]
    );
    assert_eq!(outs[1].index, idx("big"));
    assert_eq!(outs[1].dependencies.as_deref(), Some(&[][..]));
    for (k, o) in outs[2..].iter().enumerate() {
        assert_eq!(o.index, idx("m[1,1]") + k as u32);
        assert_eq!(o.dependencies.as_deref(), Some(&[idx("n")][..]));
    }
    let outputs: Vec<&str> = md.outputs().map(|v| v.name.as_str()).collect();
    assert_eq!(&outputs[..3], ["y", "big", "m[1,1]"]);
    assert_eq!(md.model_structure.initial_unknowns.len(), 1);

    let cs = &md.co_simulation;
    assert_eq!(cs.model_identifier, "Dummy3");
    assert!(cs.can_handle_variable_communication_step_size);
    assert!(cs.can_get_and_set_fmu_state && cs.can_serialize_fmu_state);
    assert!(!cs.can_interpolate_inputs);
    assert_eq!(md.log_categories.len(), 2);
    assert_eq!(md.default_experiment.unwrap().step_size, Some(0.01));
    assert_eq!(md.unit_definitions[0].display_units[0].factor, 0.001);
    let kinds: Vec<_> = md
        .type_definitions
        .iter()
        .map(|t| (t.name.as_str(), &t.kind))
        .collect();
    assert!(matches!(
        kinds[0],
        ("Length", SimpleTypeKind::Real { min: Some(0.0), .. })
    ));
    assert!(matches!(
        kinds[1],
        ("Wide", SimpleTypeKind::Integer { max: None, .. })
    ));
    assert!(
        matches!(kinds[2], ("Mode", SimpleTypeKind::Enumeration { items, .. }) if items.len() == 2)
    );
    assert_eq!(kinds.len(), 3, "ClockType is left out");
}

#[test]
fn structural_parameter_resizes_arrays() {
    let fx = fixture();
    let fmu = &fx.fmu;
    let [n, a1, a2, a3, y, on, s, u] =
        ["n", "a[1]", "a[2]", "a[3]", "y", "on", "s", "u"].map(|x| vr(fmu, x));
    let [m13, m22] = ["m[1,3]", "m[2,2]"].map(|x| vr(fmu, x));

    let mut inst = fmu.instantiate("resize", true).unwrap();
    let log = inst.log();
    assert!(
        log[0]
            .message
            .starts_with("instantiated resize resources=/"),
        "{log:?}"
    );
    assert_eq!(log[0].instance_name, "resize");
    inst.setup_experiment(Some(1e-6), 0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    // The dummy refuses n outside Configuration Mode and any array of another length.
    inst.set_integer(&[n], &[2]).unwrap();
    inst.set_real(&[a1], &[10.0]).unwrap();
    let err = inst.set_real(&[a3], &[1.0]).unwrap_err();
    assert!(matches!(err, Error::BeyondArraySize { .. }), "{err:?}");
    let msg = err.to_string();
    assert!(
        msg.contains("a[3]") && msg.contains("current size of a, which is 2"),
        "{msg}"
    );
    inst.set_boolean(&[on], &[true]).unwrap();
    inst.set_string(&[s], &["world"]).unwrap();
    inst.set_real(&[u], &[1.0]).unwrap();
    inst.exit_initialization_mode().unwrap();
    assert!(
        inst.log()
            .iter()
            .any(|r| r.message == "init tol=1e-06 t0=0 stop=1"),
        "{:?}",
        inst.log()
    );

    let mut v = [0.0; 2];
    inst.get_real(&[a1, a2], &mut v).unwrap();
    assert_eq!(v, [10.0, 2.0]);
    assert_eq!(inst.get_string(&[s]).unwrap(), ["world"]);
    let mut b = [false];
    inst.get_boolean(&[on], &mut b).unwrap();
    assert!(b[0]);
    let mut k = [0];
    inst.get_integer(&[n], &mut k).unwrap();
    assert_eq!(k, [2]);

    let h = 0.01;
    for step in 0..10 {
        inst.do_step(step as f64 * h, h, true).unwrap();
    }
    assert!((inst.time() - 0.1).abs() < 1e-12);
    let mut yv = [0.0];
    inst.get_real(&[y], &mut yv).unwrap();
    assert!((yv[0] - 0.1 * (1.0 + 12.0)).abs() < 1e-12, "{}", yv[0]);

    // m is 2 x n: element [2,2] is the 4th of the current 2x2 array.
    let mut mv = [0];
    inst.get_integer(&[m22], &mut mv).unwrap();
    assert_eq!(mv, [22]);
    let err = inst.get_integer(&[m13], &mut mv).unwrap_err();
    assert!(
        err.to_string()
            .contains("m[1,3] is beyond the current size of m, which is 2x2"),
        "{err}"
    );

    // Between steps a structural parameter is set in (Re)configuration Mode.
    inst.set_integer(&[n], &[3]).unwrap();
    let mut a = [0.0; 3];
    inst.get_real(&[a1, a2, a3], &mut a).unwrap();
    assert_eq!(a, [10.0, 2.0, 0.5], "the dummy fills new elements with 0.5");
    inst.get_integer(&[m13], &mut mv).unwrap();
    assert_eq!(mv, [13]);
    inst.terminate().unwrap();
}

#[test]
fn values_beyond_their_type_are_refused() {
    let fx = fixture();
    let fmu = &fx.fmu;
    let mut inst = initialized(fmu, "range");
    inst.do_step(0.0, 0.1, true).unwrap();
    // big = steps * 3e9: an Int64 beyond i32.
    let mut v = [0];
    let err = inst.get_integer(&[vr(fmu, "big")], &mut v).unwrap_err();
    assert!(matches!(err, Error::OutOfRange { .. }), "{err:?}");
    assert!(
        err.to_string()
            .contains("big = 3000000000 does not fit an Integer (i32)"),
        "{err}"
    );
    let err = inst.set_integer(&[vr(fmu, "level")], &[-1]).unwrap_err();
    assert!(
        err.to_string().contains("level = -1 does not fit UInt8"),
        "{err}"
    );
    inst.set_integer(&[vr(fmu, "level")], &[200]).unwrap();
    inst.get_integer(&[vr(fmu, "level")], &mut v).unwrap();
    assert_eq!(v, [200]);
    // A type mismatch names the variable and its FMI 3.0 type.
    let err = inst.set_real(&[vr(fmu, "n")], &[1.0]).unwrap_err();
    assert!(
        err.to_string().contains("n is a UInt64 variable, not Real"),
        "{err}"
    );
    let err = inst.get_real(&[999], &mut [0.0]).unwrap_err();
    assert!(
        err.to_string()
            .contains("no variable has value reference 999"),
        "{err}"
    );
}

#[test]
fn structural_parameter_in_initialization_mode_is_refused() {
    let fx = fixture();
    let fmu = &fx.fmu;
    let mut inst = fmu.instantiate("init", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    // A get enters Initialization Mode.
    let mut y = [0.0];
    inst.get_real(&[vr(fmu, "y")], &mut y).unwrap();
    let err = inst.set_integer(&[vr(fmu, "n")], &[4]).unwrap_err();
    assert!(matches!(err, Error::Usage { .. }), "{err:?}");
    assert!(err.to_string().contains("Configuration Mode"), "{err}");
    inst.exit_initialization_mode().unwrap();
}

#[test]
fn discard_terminate_and_fmi2_only_calls() {
    let fx = fixture();
    let fmu = &fx.fmu;
    let mut inst = initialized(fmu, "status");
    inst.do_step(0.0, 0.25, true).unwrap();
    let err = inst.do_step(0.25, 0.0, true).unwrap_err();
    assert_eq!(err.status(), Some(Status::Discard), "{err}");
    let msg = err.to_string();
    assert!(
        msg.contains("fmi3DoStep returned fmi3Discard at t=0.25"),
        "{msg}"
    );
    assert!(msg.contains("step size 0 is not positive"), "{msg}");
    assert_eq!(
        inst.get_real_status(StatusKind::LastSuccessfulTime)
            .unwrap(),
        0.25
    );
    assert!(!inst.get_boolean_status(StatusKind::Terminated).unwrap());

    inst.set_real(&[vr(fmu, "u")], &[1000.0]).unwrap();
    let err = inst.do_step(0.25, 0.25, true).unwrap_err();
    assert!(matches!(err, Error::TerminateRequested { .. }), "{err:?}");
    assert!(err.to_string().contains("u = 1000: stopping"), "{err}");
    assert!(inst.get_boolean_status(StatusKind::Terminated).unwrap());

    for err in [
        inst.set_real_input_derivatives(&[1], &[1], &[0.0])
            .unwrap_err(),
        inst.cancel_step().unwrap_err(),
        inst.get_status(StatusKind::DoStepStatus).unwrap_err(),
        inst.get_real_status(StatusKind::PendingStatus).unwrap_err(),
    ] {
        assert!(matches!(err, Error::NotInFmi3 { .. }), "{err:?}");
        assert!(
            err.to_string().contains("does not exist in FMI 3.0"),
            "{err}"
        );
    }
}

#[test]
fn fmu_state_round_trip_and_serialization() {
    let fx = fixture();
    let fmu = &fx.fmu;
    let [y, n, a3] = ["y", "n", "a[3]"].map(|x| vr(fmu, x));
    let mut inst = initialized(fmu, "state");
    inst.do_step(0.0, 0.1, false).unwrap();
    let saved = inst.get_fmu_state().unwrap();
    let run = |inst: &mut Instance| {
        for k in 1..5 {
            inst.do_step(k as f64 * 0.1, 0.1, false).unwrap();
        }
        let mut v = [0.0];
        inst.get_real(&[y], &mut v).unwrap();
        v[0]
    };
    let first = run(&mut inst);
    // Shrink a, then roll back: the state brings back n = 3 and a's three elements.
    inst.set_integer(&[n], &[2]).unwrap();
    assert!(inst.get_real(&[a3], &mut [0.0]).is_err());
    inst.set_fmu_state(&saved).unwrap();
    let mut a = [0.0];
    inst.get_real(&[a3], &mut a).unwrap();
    assert_eq!(a, [3.0]);
    let again = run(&mut inst);
    assert_eq!(first, again);

    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    let restored = inst.deserialize_fmu_state(&bytes).unwrap();
    inst.set_fmu_state(&restored).unwrap();
    assert_eq!(run(&mut inst), again);
    inst.free_fmu_state(restored).unwrap();

    let mut other = initialized(fmu, "other");
    assert!(matches!(
        other.set_fmu_state(&saved).unwrap_err(),
        Error::Usage { .. }
    ));
    drop(saved);
    inst.reset().unwrap();
}

#[test]
fn token_mismatch_quotes_the_fmu_log() {
    let fx = fixture();
    let err = fx
        .fmu
        .instantiate_with_guid("bad", "{wrong}", false)
        .unwrap_err();
    match &err {
        Error::Instantiate { log, guid, .. } => {
            assert_eq!(guid, "{wrong}");
            assert!(log
                .iter()
                .any(|r| r.message.contains("instantiation token mismatch")));
        }
        other => panic!("expected Instantiate, got {other:?}"),
    }
    assert!(
        err.to_string()
            .contains("fmi3InstantiateCoSimulation of Dummy3"),
        "{err}"
    );
}

#[test]
fn no_binary_for_x86_64_linux_lists_what_there_is() {
    let dir = tempfile::tempdir().unwrap();
    let path = dummy3_fmu_with(dir.path(), DUMMY3_MD, "linux64");
    let err = Fmu::open(&path).unwrap_err();
    match &err {
        Error::NoBinary {
            expected,
            available,
            ..
        } => {
            assert_eq!(expected, "binaries/x86_64-linux/Dummy3.so");
            assert_eq!(available, &["linux64/Dummy3.so"]);
        }
        other => panic!("expected NoBinary, got {other:?}"),
    }
}

#[test]
fn unknown_fmi_version_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let md = DUMMY3_MD.replace("fmiVersion=\"3.0\"", "fmiVersion=\"4.0\"");
    let path = zip_fmu(
        dir.path(),
        "Four.fmu",
        &[("modelDescription.xml", md.as_bytes())],
    );
    let err = Fmu::open(&path).unwrap_err();
    assert!(
        matches!(&err, Error::UnsupportedVersion { found, .. } if found == "4.0"),
        "{err:?}"
    );
    let msg = err.to_string();
    assert!(msg.contains("Four.fmu") && msg.contains("\"4.0\""), "{msg}");
}

#[test]
fn broken_fmi3_model_descriptions_are_refused() {
    let cases = [
        (
            DUMMY3_MD.replace(
                r#"<Dimension valueReference="3"/>
    </Float64>"#,
                r#"<Dimension valueReference="1"/>
    </Float64>"#,
            ),
            "Float64 variable \"a\": Dimension valueReference 1 (u) is not a scalar integer structural parameter",
        ),
        (
            DUMMY3_MD.replace(r#"start="1 2 3""#, r#"start="1 2""#),
            "Float64 variable \"a\": 2 start values for 3 elements",
        ),
        (
            DUMMY3_MD.replace(r#"<Dimension start="2"/>"#, r#"<Dimension start="99999999999"/>"#),
            "Int32 variable \"m\": Dimension start 99999999999 exceeds",
        ),
        (
            DUMMY3_MD.replace(r#"causality="input" start="0""#, r#"causality="sideways" start="0""#),
            "Float64 variable \"u\": causality \"sideways\"",
        ),
        (
            DUMMY3_MD.replace(r#"dependencies="1 4""#, r#"dependencies="1 77""#),
            "ModelStructure/Output 2: dependency \"77\"",
        ),
        (
            DUMMY3_MD.replace(r#"valueReference="11""#, r#"valueReference="10""#),
            "valueReference 10 is used twice",
        ),
        (
            DUMMY3_MD.replace(r#"start="true""#, r#"start="maybe""#),
            "\"maybe\" is not a Boolean value",
        ),
    ];
    for (xml, want) in cases {
        let err = ModelDescription::parse(&xml).unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.contains("modelDescription.xml") && msg.contains(want),
            "{msg}\nwant: {want}"
        );
    }
    let no_cs = DUMMY3_MD.replace("<CoSimulation", "<ModelExchange");
    assert!(matches!(
        ModelDescription::parse(&no_cs).unwrap_err(),
        Error::NotCoSimulation { .. }
    ));
}
