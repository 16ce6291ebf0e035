//! Each drivetrain element on its own, against a closed form: what it reads, what it writes,
//! how it ramps its inputs over a step, and its dynamics.

use gear_drivetrain::elements::{
    AnyElement, Element, Inertia, PiMotor, ShaftElement, SpeedSource, TorqueSource, INPUTS, OUTPUTS,
};
use gear_drivetrain::{LoadTorque, Shaft, StepRamp};

fn input(name: &str) -> usize {
    INPUTS.iter().position(|n| *n == name).unwrap()
}
fn output(name: &str) -> usize {
    OUTPUTS.iter().position(|n| *n == name).unwrap()
}
fn inputs(pairs: &[(&str, f64)]) -> [f64; 6] {
    let mut v = [0.0; 6];
    for (name, x) in pairs {
        v[input(name)] = *x;
    }
    v
}
fn close(got: f64, want: f64, rel: f64) -> bool {
    (got - want).abs() <= rel * want.abs().max(1.0)
}

/// Steps `e` from 0 to `t_end_s` in steps of `h_s`, with inputs fixed at `value` (rates 0).
fn run(e: &mut dyn Element, value: [f64; 6], h_s: f64, t_end_s: f64) {
    e.initialize(0.0);
    let n = (t_end_s / h_s).round() as usize;
    for k in 0..n {
        e.set_inputs(&value, &[0.0; 6]);
        e.step(k as f64 * h_s, h_s);
    }
}

const RAMP: StepRamp = StepRamp {
    start_s: 0.1,
    from: 20.0,
    end_s: 0.5,
    to: 100.0,
};

#[test]
fn the_speed_source_follows_its_ramp_and_its_angle_is_the_ramps_integral() {
    let mut motor = SpeedSource::new(RAMP, 0.25);
    assert!(motor.is_algebraic() && motor.inputs().is_empty());
    run(&mut motor, [0.0; 6], 1e-3, 0.3);
    let out = motor.outputs();
    assert!(close(out[output("w")], RAMP.value(0.3), 1e-14));
    // The angle against an independent quadrature of the speed (Simpson, 2000 panels).
    let n = 2000;
    let dt = 0.3 / n as f64;
    let simpson: f64 = (0..=n)
        .map(|i| {
            let wgt = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            wgt * RAMP.value(i as f64 * dt)
        })
        .sum::<f64>()
        * dt
        / 3.0;
    assert!(close(out[output("phi")], 0.25 + simpson, 1e-10), "{out:?}");

    // A retarget keeps the angle continuous and reaches the new speed after its ramp.
    let before = motor.outputs();
    motor.retarget(40.0, 0.2);
    let after = motor.outputs();
    assert!(close(after[output("phi")], before[output("phi")], 1e-14));
    assert!(close(after[output("w")], before[output("w")], 1e-14));
    for k in 0..300 {
        motor.step(0.3 + k as f64 * 1e-3, 1e-3);
    }
    assert!(close(motor.outputs()[output("w")], 40.0, 1e-12));
}

#[test]
fn the_shaft_carries_k_twist_plus_c_twist_rate_with_its_inputs_ramped() {
    let shaft = Shaft {
        stiffness_nm_per_rad: 2.0e4,
        damping_nm_s_per_rad: 3.0,
    };
    let mut e = ShaftElement::new(shaft);
    assert!(e.is_algebraic());
    e.initialize(0.0);
    let value = inputs(&[
        ("phi_a", 0.010),
        ("w_a", 50.0),
        ("phi_b", 0.004),
        ("w_b", 49.0),
    ]);
    let rate = inputs(&[
        ("phi_a", 50.0),
        ("w_a", 10.0),
        ("phi_b", 49.0),
        ("w_b", -5.0),
    ]);
    e.set_inputs(&value, &rate);
    let torque = |e: &ShaftElement| e.outputs()[output("torque")];
    assert!(close(torque(&e), 2.0e4 * 0.006 + 3.0 * 1.0, 1e-14));
    // After the step the inputs are read at t + h along their rates.
    let h = 1e-3;
    e.step(0.0, h);
    let twist = 0.006 + (50.0 - 49.0) * h;
    let twist_rate = 1.0 + (10.0 + 5.0) * h;
    assert!(close(torque(&e), 2.0e4 * twist + 3.0 * twist_rate, 1e-13));
}

#[test]
fn an_inertia_under_constant_torques_moves_by_the_closed_form_exactly() {
    let (j, drive, load, w0) = (0.5, 12.0, 2.0, 30.0);
    let mut e = Inertia::new(j, LoadTorque::Constant { torque_nm: load }, [1.0, w0]);
    run(&mut e, inputs(&[("torque_in", drive)]), 1e-2, 2.0);
    let a = (drive - load) / j;
    let out = e.outputs();
    assert!(close(out[output("w")], w0 + a * 2.0, 1e-13), "{out:?}");
    assert!(close(
        out[output("phi")],
        1.0 + w0 * 2.0 + 0.5 * a * 4.0,
        1e-13
    ));
    assert!(close(out[output("torque")], load, 1e-15));
    assert_eq!(e.state(), [out[output("phi")], out[output("w")]]);
}

/// RK4 inside the element: a speed-proportional load decays the speed as e^(−ct/J), with an
/// error that falls 16-fold per halved step.
#[test]
fn an_inertia_with_a_speed_proportional_load_decays_at_fourth_order() {
    let (j, c, w0, t_end) = (0.2, 0.8, 100.0, 0.5);
    let error = |h: f64| {
        let law = LoadTorque::SpeedProportional {
            coefficient_nm_s_per_rad: c,
        };
        let mut e = Inertia::new(j, law, [0.0, w0]);
        run(&mut e, [0.0; 6], h, t_end);
        (e.outputs()[output("w")] - w0 * (-c * t_end / j).exp()).abs()
    };
    let e: Vec<f64> = [0.05, 0.025, 0.0125].map(error).to_vec();
    for pair in e.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        assert!((3.8..4.2).contains(&order), "order {order}: {e:?}");
    }
}

#[test]
fn the_torque_source_evaluates_its_law_at_the_ramped_speed() {
    let law = LoadTorque::SpeedProportional {
        coefficient_nm_s_per_rad: 0.3,
    };
    let mut e = TorqueSource::new(law);
    e.initialize(0.0);
    e.set_inputs(
        &inputs(&[("speed_in", 100.0)]),
        &inputs(&[("speed_in", 400.0)]),
    );
    e.step(0.0, 0.01);
    assert!(close(e.outputs()[output("torque")], 0.3 * 104.0, 1e-14));

    let mut e = TorqueSource::new(LoadTorque::Step { torque: RAMP });
    e.initialize(0.0);
    e.set_inputs(&[0.0; 6], &[0.0; 6]);
    e.step(0.0, 0.3);
    assert!(close(e.outputs()[output("torque")], RAMP.value(0.3), 1e-14));
}

/// The PI motor on no load: the speed error e = ω_ref − ω obeys J e'' + kp e' + ki e = 0, with
/// e(0) = e0, e'(0) = −kp·e0/J (the integral starts at 0).
#[test]
fn the_pi_motor_settles_as_its_second_order_closed_form() {
    let (j, kp, ki, w_ref, w0) = (0.1, 2.0, 40.0, 100.0, 90.0);
    let mut m = PiMotor::new(StepRamp::constant(w_ref), j, kp, ki, 1e6, [0.0, w0, 0.0]);
    let t_end = 0.7;
    run(&mut m, [0.0; 6], 1e-4, t_end);
    // Underdamped: roots −σ ± iωd.
    let sigma = kp / (2.0 * j);
    let wd = (ki / j - sigma * sigma).sqrt();
    let e0 = w_ref - w0;
    let de0 = -kp * e0 / j;
    let e = (-sigma * t_end).exp()
        * (e0 * (wd * t_end).cos() + (de0 + sigma * e0) / wd * (wd * t_end).sin());
    let out = m.outputs();
    assert!(
        close(out[output("w")], w_ref - e, 1e-9),
        "{out:?} vs {}",
        w_ref - e
    );
    // The command is kp·e + ki·∫e, which on no load is J·ω'.
    let integral = m.state()[2];
    assert!(close(out[output("command")], kp * e + ki * integral, 1e-8));
}

#[test]
fn the_pi_motor_saturates_at_its_torque_limit() {
    let (j, limit) = (0.1, 5.0);
    let mut m = PiMotor::new(
        StepRamp::constant(1e4),
        j,
        2.0,
        40.0,
        limit,
        [0.0, 0.0, 0.0],
    );
    run(&mut m, inputs(&[("torque_in", 1.0)]), 1e-3, 0.5);
    let out = m.outputs();
    assert!(close(out[output("command")], limit, 1e-15));
    assert!(
        close(out[output("w")], (limit - 1.0) / j * 0.5, 1e-12),
        "{out:?}"
    );
}

/// A restored element takes its state from the snapshot and its parameters from the element
/// built from checked parameters; another kind is refused.
#[test]
fn a_rebuilt_element_keeps_its_state_and_takes_the_new_parameters() {
    let mut saved = AnyElement::Inertia(Inertia::new(
        1.0,
        LoadTorque::Constant { torque_nm: 0.0 },
        [0.0, 10.0],
    ));
    run(&mut saved, inputs(&[("torque_in", 2.0)]), 0.1, 1.0);
    let params = AnyElement::Inertia(Inertia::new(
        4.0,
        LoadTorque::Constant { torque_nm: 0.0 },
        [0.0, 0.0],
    ));
    let rebuilt = saved.rebuilt_on(&params).unwrap();
    let AnyElement::Inertia(r) = &rebuilt else {
        panic!("{rebuilt:?}")
    };
    assert_eq!(r.inertia_kg_m2, 4.0);
    assert!(close(r.state()[1], 12.0, 1e-14));
    let shaft = AnyElement::Shaft(ShaftElement::new(Shaft {
        stiffness_nm_per_rad: 1.0,
        damping_nm_s_per_rad: 0.0,
    }));
    assert!(saved.rebuilt_on(&shaft).is_none());
}
