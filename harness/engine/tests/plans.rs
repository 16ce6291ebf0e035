//! The engine on in-process components only: plan checks, a two-inertia train against its
//! closed form, the coupling check.

use cosim_engine::observe::Recorder;
use cosim_engine::{ComponentPlan, Connection, Error, Kind, Plan, System};
use gear_drivetrain::{LoadTorque, Shaft, StepRamp};

fn comp(name: &str, kind: Kind) -> ComponentPlan {
    ComponentPlan {
        name: name.into(),
        kind,
        start: Default::default(),
    }
}

fn shaft_ends(c: &mut Vec<Connection>, s: &str, a: &str, b: &str) {
    for (end, from) in [("a", a), ("b", b)] {
        c.push(Connection::new(
            format!("{from}.phi"),
            format!("{s}.phi_{end}"),
        ));
        c.push(Connection::new(format!("{from}.w"), format!("{s}.w_{end}")));
    }
}

/// motor (fixed speed) → shaft → inertia, with the inertia twisted `twist` rad at the start.
fn motor_shaft_inertia(k: f64, c: f64, j: f64, w: f64, twist: f64, h: f64) -> Plan {
    let mut conns = Vec::new();
    shaft_ends(&mut conns, "shaft", "motor", "disc");
    conns.push(Connection::new("shaft.torque", "disc.torque_in"));
    Plan {
        name: "test".into(),
        step_s: h,
        components: vec![
            comp(
                "motor",
                Kind::SpeedSource {
                    speed: StepRamp::constant(w),
                    angle_offset_rad: 0.0,
                },
            ),
            comp(
                "shaft",
                Kind::Shaft {
                    shaft: Shaft {
                        stiffness_nm_per_rad: k,
                        damping_nm_s_per_rad: c,
                    },
                },
            ),
            comp(
                "disc",
                Kind::Inertia {
                    inertia_kg_m2: j,
                    load: LoadTorque::Constant { torque_nm: 0.0 },
                    start: [twist, w],
                },
            ),
        ],
        connections: conns,
        meshes: Vec::new(),
    }
}

#[test]
fn every_bad_connection_is_named() {
    let mut plan = motor_shaft_inertia(1e3, 0.0, 1e-2, 10.0, 0.0, 1e-4);
    plan.connections.retain(|c| c.to != "shaft.w_b"); // missing
    plan.connections
        .push(Connection::new("disc.omega", "shaft.phi_a")); // mistyped, and phi_a fed twice
    plan.connections
        .push(Connection::new("shaft.torque", "nowhere.tau"));
    let err = match System::new(plan, &[]) {
        Err(Error::Plan(errors)) => errors,
        Err(e) => panic!("unexpected error {e}"),
        Ok(_) => panic!("a broken plan was accepted"),
    };
    let text = err.join("\n");
    println!("{text}");
    assert!(
        text.contains("shaft.w_b is an input with no connection"),
        "{text}"
    );
    assert!(
        text.contains("disc.omega: component disc has no variable \"omega\""),
        "{text}"
    );
    assert!(text.contains("no component \"nowhere\""), "{text}");
    assert!(
        text.contains("shaft.phi_a is fed by more than one connection"),
        "{text}"
    );
    assert_eq!(err.len(), 4, "{text}");
}

#[test]
fn a_too_long_step_for_a_shaft_is_refused_with_the_largest_allowed() {
    let plan = motor_shaft_inertia(1e6, 0.0, 1e-2, 10.0, 0.0, 1e-3);
    match System::new(plan, &[]) {
        Err(Error::Coupling(m)) => assert!(
            m.contains("shaft shaft") && m.contains("<= 3.000e-5"),
            "{m}"
        ),
        Err(e) => panic!("unexpected error {e}"),
        Ok(_) => panic!("accepted"),
    }
}

/// Worst deviation (rad) over 0.2 s of a disc on a shaft to a constant-speed motor, twisted
/// at the start, from the closed form x = x0·e^(−ζωt)(cos ω_d t + ζ/√(1−ζ²) sin ω_d t).
fn ring_error(h: f64) -> f64 {
    let (k, c, j, w, twist) = (1e3, 0.02, 1e-2, 10.0, 1e-3);
    let plan = motor_shaft_inertia(k, c, j, w, twist, h);
    let train = cosim_engine::modal::LinearTrain::of(&plan).unwrap();
    let f = train.natural_frequencies_hz();
    let wn = (k / j).sqrt();
    assert_eq!(f.len(), 1);
    assert!((f[0] - wn / (2.0 * std::f64::consts::PI)).abs() < 1e-9 * f[0]);
    let mut sys = System::new(plan, &[]).unwrap();
    let mut rec = Recorder::new(&mut sys, &["disc.phi".into(), "motor.phi".into()]).unwrap();
    for _ in 0..(0.2 / h).round() as usize {
        sys.step().unwrap();
        rec.record(&sys);
    }
    let zeta = c / (2.0 * (k * j).sqrt());
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    rec.rows
        .iter()
        .map(|r| {
            let t = r[0];
            let exact = twist
                * (-zeta * wn * t).exp()
                * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin());
            (r[1] - r[2] - exact).abs()
        })
        .fold(0.0, f64::max)
}

/// The explicit coupling converges to the closed form at second order in the step.
#[test]
fn a_twisted_disc_rings_at_its_closed_form() {
    let e: Vec<f64> = [2e-4, 1e-4, 5e-5].iter().map(|&h| ring_error(h)).collect();
    println!(
        "worst deviation / twist at h = 2e-4, 1e-4, 5e-5 s: {:?}",
        e.iter().map(|x| x / 1e-3).collect::<Vec<_>>()
    );
    assert!(e[2] < 2e-3 * 1e-3, "{e:?}");
    for w in e.windows(2) {
        assert!(w[0] / w[1] > 3.5, "not second order: {e:?}");
    }
}

#[test]
fn plans_round_trip_through_json() {
    let plan = motor_shaft_inertia(1e3, 0.02, 1e-2, 10.0, 1e-3, 1e-4);
    let text = serde_json::to_string(&plan).unwrap();
    let back: Plan = serde_json::from_str(&text).unwrap();
    assert_eq!(plan, back);
}
