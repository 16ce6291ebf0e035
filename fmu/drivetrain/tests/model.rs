//! Drivetrain.fmu through the generic FMI layer's safe API: its outputs are
//! `gear-drivetrain`'s equations, it starts steady, extrapolates its inputs as documented and
//! refuses bad parameters by name. (Coupled to GearMesh.fmu it is tested as a system, in
//! harness/fmpy/tests: both cdylibs export the same C symbols, so they cannot link into one
//! test binary.)

use drivetrain_fmu::DrivetrainModel;
use fmi2_slave::ffi::Fmi2CallbackFunctions;
use fmi2_slave::{Instance, Model};
use gear_drivetrain::{Drive, Drivetrain, GearSide, Load, LoadTorque, Shaft, State, StepRamp};

fn no_callbacks() -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

fn vr<M: Model>(name: &str) -> u32 {
    M::TABLE
        .vr_by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

enum P {
    R(f64),
    I(i32),
    B(bool),
}

/// An instance with the given parameters and inputs, left in initialization mode.
fn instance<M: Model>(params: &[(&str, P)]) -> Instance<M> {
    let mut inst = Instance::<M>::new("test", no_callbacks(), false);
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    for (n, p) in params {
        let r = match p {
            P::R(v) => inst.set_real(&[vr::<M>(n)], &[*v]),
            P::I(v) => inst.set_integer(&[vr::<M>(n)], &[*v]),
            P::B(v) => inst.set_boolean(&[vr::<M>(n)], &[*v]),
        };
        r.unwrap_or_else(|e| panic!("{n}: {e}"));
    }
    inst
}

fn get<M: Model>(inst: &mut Instance<M>, name: &str) -> f64 {
    let mut out = [0.0];
    inst.get_real(&[vr::<M>(name)], &mut out).unwrap();
    out[0]
}

fn set<M: Model>(inst: &mut Instance<M>, name: &str, v: f64) {
    inst.set_real(&[vr::<M>(name)], &[v]).unwrap();
}

const W: f64 = 5717.698629533423; // 54,600 r/min
const RATIO: f64 = 1.3;
const T2: f64 = 11.7;

fn rated(drive: i32) -> Vec<(&'static str, P)> {
    vec![
        ("drive", P::I(drive)),
        ("speed_from", P::R(W)),
        ("speed_to", P::R(W)),
        ("gear_ratio", P::R(RATIO)),
        ("load_torque_constant", P::R(T2)),
        ("input_shaft_stiffness", P::R(500.0)),
        ("input_shaft_damping", P::R(0.02)),
        ("output_shaft_stiffness", P::R(800.0)),
        ("output_shaft_damping", P::R(0.03)),
        ("load_inertia", P::R(2.0e-4)),
        // the inputs at initialization, as a master propagates them from GearMesh.fmu
        ("w1", P::R(W)),
        ("w2", P::R(W / RATIO)),
    ]
}

/// Steps the drivetrain against a pinion and gear turning rigidly at W and W/RATIO.
fn run_rigid(inst: &mut Instance<DrivetrainModel>, steps: usize, h: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for i in 0..steps {
        let t = i as f64 * h;
        for (n, v) in [
            ("phi1", W * t),
            ("w1", W),
            ("phi2", W * t / RATIO),
            ("w2", W / RATIO),
        ] {
            set(inst, n, v);
        }
        inst.do_step(t, h).unwrap();
        out.push((get(inst, "tau1"), get(inst, "tau2")));
    }
    out
}

#[test]
fn steady_start_stays_steady_with_a_speed_source_and_a_pi_motor() {
    for drive in [0, 1] {
        let mut inst = instance::<DrivetrainModel>(&rated(drive));
        inst.exit_initialization_mode().unwrap();
        assert!((get(&mut inst, "tau2") - T2).abs() < 1e-9, "drive {drive}");
        assert!(
            (get(&mut inst, "tau1") - T2 / RATIO).abs() < 1e-9,
            "drive {drive}"
        );
        for (tau1, tau2) in run_rigid(&mut inst, 2000, 1e-5) {
            assert!(
                (tau1 - T2 / RATIO).abs() < 1e-6 * T2,
                "drive {drive}: tau1 = {tau1}"
            );
            assert!(
                (tau2 - T2).abs() < 1e-6 * T2,
                "drive {drive}: tau2 = {tau2}"
            );
        }
        assert!((get(&mut inst, "load_speed") - W / RATIO).abs() < 1e-6 * W);
        assert!((get(&mut inst, "motor_speed") - W).abs() < 1e-6 * W);
    }
}

/// The FMU's steps are gear-drivetrain's `advance` with the inputs extrapolated by their
/// speeds: the same numbers to rounding.
#[test]
fn outputs_are_the_gear_drivetrain_equations() {
    let mut params = rated(1);
    params.push(("steady_start", P::B(false)));
    params.push(("motor_speed_start", P::R(100.0)));
    params.push(("speed_from", P::R(0.0)));
    params.push(("speed_ramp_start", P::R(0.001)));
    params.push(("speed_ramp_end", P::R(0.004)));
    params.push(("load_kind", P::I(1)));
    params.push(("load_ramp_end", P::R(0.003)));
    params.push(("min_substeps", P::I(3)));
    let mut inst = instance::<DrivetrainModel>(&params);
    inst.exit_initialization_mode().unwrap();
    let train = Drivetrain {
        drive: Drive::PiMotor {
            speed: StepRamp {
                start_s: 0.001,
                from: 0.0,
                end_s: 0.004,
                to: W,
            },
            inertia_kg_m2: 1.0e-4,
            kp_nm_s_per_rad: 0.05,
            ki_nm_per_rad: 5.0,
            torque_limit_nm: 100.0,
        },
        input_shaft: Some(Shaft {
            stiffness_nm_per_rad: 500.0,
            damping_nm_s_per_rad: 0.02,
        }),
        output_shaft: Some(Shaft {
            stiffness_nm_per_rad: 800.0,
            damping_nm_s_per_rad: 0.03,
        }),
        load: Some(Load {
            inertia_kg_m2: 2.0e-4,
            torque: LoadTorque::Step {
                torque: StepRamp {
                    start_s: 0.0,
                    from: 0.0,
                    end_s: 0.003,
                    to: T2,
                },
            },
        }),
    };
    let mut s = State {
        motor_speed: 100.0,
        ..State::default()
    };
    let h = 2e-5;
    // A pinion and gear accelerating: the FMU extrapolates angles by the speeds given.
    let gear = |t: f64| GearSide {
        phi1: 50.0 * t * t,
        w1: 100.0 * t,
        phi2: 30.0 * t * t,
        w2: 60.0 * t,
    };
    for i in 0..300 {
        let t = i as f64 * h;
        let g = gear(t);
        for (n, v) in [
            ("phi1", g.phi1),
            ("w1", g.w1),
            ("phi2", g.phi2),
            ("w2", g.w2),
        ] {
            set(&mut inst, n, v);
        }
        inst.do_step(t, h).unwrap();
        let held = |tt: f64| GearSide {
            phi1: g.phi1 + g.w1 * (tt - t),
            phi2: g.phi2 + g.w2 * (tt - t),
            ..g
        };
        train.advance(t, h, &mut s, held, 3);
        let (tau1, tau2) = train.torques(t + h, &s, &held(t + h));
        assert!(
            (get(&mut inst, "tau1") - tau1).abs() <= 1e-12 * (1.0 + tau1.abs()),
            "step {i}"
        );
        assert!(
            (get(&mut inst, "tau2") - tau2).abs() <= 1e-12 * (1.0 + tau2.abs()),
            "step {i}"
        );
        assert!(
            (get(&mut inst, "motor_speed") - s.motor_speed).abs()
                <= 1e-12 * (1.0 + s.motor_speed.abs())
        );
        assert!(
            (get(&mut inst, "load_angle") - s.load_angle).abs()
                <= 1e-12 * (1.0 + s.load_angle.abs())
        );
    }
    assert_eq!(get(&mut inst, "speed_reference"), W, "the ramp has ended");
}

#[test]
fn input_derivatives_are_used_and_outputs_follow_new_inputs() {
    let mut a = instance::<DrivetrainModel>(&rated(0));
    a.exit_initialization_mode().unwrap();
    let mut b = instance::<DrivetrainModel>(&rated(0));
    b.exit_initialization_mode().unwrap();
    let (p1, p2) = (vr::<DrivetrainModel>("phi1"), vr::<DrivetrainModel>("phi2"));
    for inst in [&mut a, &mut b] {
        set(inst, "w1", W);
        set(inst, "w2", W / RATIO);
    }
    // b: the importer says the angles do not move; a: they follow the speeds.
    b.set_real_input_derivatives(&[p1, p2], &[1, 1], &[0.0, 0.0])
        .unwrap();
    a.do_step(0.0, 1e-4).unwrap();
    b.do_step(0.0, 1e-4).unwrap();
    let (ta, tb) = (get(&mut a, "tau1"), get(&mut b, "tau1"));
    assert!((ta - T2 / RATIO).abs() < 1e-3, "tau1 = {ta}");
    // held angle: the motor runs 1e-4 s·W ahead, 500 N·m/rad on the shaft
    assert!(
        (tb - ta - 500.0 * W * 1e-4).abs() < 1e-2 * 500.0 * W * 1e-4,
        "{tb} vs {ta}"
    );
    // direct feedthrough: a new pinion angle shows in tau1 before the next step
    set(&mut a, "phi1", W * 1e-4 + 0.001);
    assert!((get(&mut a, "tau1") - (ta - 0.5)).abs() < 1e-9);
}

#[test]
fn bad_parameters_are_refused_by_name_and_range() {
    for (name, value, expected) in [
        (
            "input_shaft_stiffness",
            P::R(0.0),
            "input_shaft_stiffness = 0 N.m/rad: must be a finite number > 0",
        ),
        (
            "load_inertia",
            P::R(0.0),
            "load_inertia = 0 kg.m2: must be a finite number > 0",
        ),
        (
            "speed_ramp_start",
            P::R(0.5),
            "speed_ramp_end = 0 s: must not be before speed_ramp_start = 0.5 s",
        ),
        (
            "gear_ratio",
            P::R(0.0),
            "gear_ratio = 0: must be a finite number > 0",
        ),
    ] {
        let mut params = rated(1);
        params.push((name, value));
        let mut inst = instance::<DrivetrainModel>(&params);
        let e = inst.exit_initialization_mode().unwrap_err().to_string();
        assert!(e.contains(expected), "{name}: {e}");
    }
    // The table's ranges are enforced when setting.
    let mut inst = instance::<DrivetrainModel>(&[]);
    let e = inst
        .set_integer(&[vr::<DrivetrainModel>("drive")], &[3])
        .unwrap_err()
        .to_string();
    assert!(e.contains("drive = 3") && e.contains("[0, 2]"), "{e}");
    let mut params = rated(0);
    params.push(("max_substeps", P::I(2)));
    params.push(("min_substeps", P::I(1)));
    let mut inst = instance::<DrivetrainModel>(&params);
    inst.exit_initialization_mode().unwrap();
    let e = inst.do_step(0.0, 1.0).unwrap_err().to_string();
    assert!(e.contains("max_substeps = 2"), "{e}");
}

#[test]
fn without_an_output_shaft_the_load_torque_acts_on_the_gear() {
    let mut params = rated(0);
    params.push(("output_shaft_stiffness", P::R(0.0)));
    let mut inst = instance::<DrivetrainModel>(&params);
    let e = inst.exit_initialization_mode().unwrap_err().to_string();
    assert!(
        e.contains("load_inertia = 0.0002 kg.m2: must be 0 with output_shaft_stiffness = 0"),
        "{e}"
    );
    params.push(("load_inertia", P::R(0.0)));
    let mut inst = instance::<DrivetrainModel>(&params);
    inst.exit_initialization_mode().unwrap();
    for (tau1, tau2) in run_rigid(&mut inst, 100, 1e-5) {
        assert_eq!(tau2, T2);
        assert!((tau1 - T2 / RATIO).abs() < 1e-6 * T2, "tau1 = {tau1}");
    }
    assert_eq!(get(&mut inst, "load_speed"), W / RATIO);
}
