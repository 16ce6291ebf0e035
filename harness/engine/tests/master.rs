//! The master algorithm itself, on two-component plans whose co-simulated answer is known in
//! closed form: a torque law driving an inertia. The inertia integrates its input exactly
//! (RK4 on a polynomial), so every difference from the closed form is the master's coupling:
//! the Gauss–Seidel secant when the source steps first, the backward-difference extrapolation
//! when it steps second, and the derivative output (φ → ω) a receiver is ramped by.

use cosim_engine::observe::Recorder;
use cosim_engine::{ComponentPlan, Connection, Kind, Plan, System};
use gear_drivetrain::{LoadTorque, StepRamp};

const J_KG_M2: f64 = 0.02;
/// The torque ramp: 0 → 3 N·m over 0.4 s (ADAMS STEP, cubic), then constant.
const RAMP: StepRamp = StepRamp {
    start_s: 0.0,
    from: 0.0,
    end_s: 0.4,
    to: 3.0,
};
const W0_RAD_S: f64 = 5.0;

fn comp(name: &str, kind: Kind) -> ComponentPlan {
    ComponentPlan {
        name: name.into(),
        kind,
        start: Default::default(),
    }
}

/// A torque law `law` drives a free disc (no load); `source_first` puts the law before the
/// disc in stepping order.
fn torque_on_disc(law: LoadTorque, source_first: bool, h: f64) -> Plan {
    let source = comp("drive", Kind::Torque { law });
    let disc = comp(
        "disc",
        Kind::Inertia {
            inertia_kg_m2: J_KG_M2,
            load: LoadTorque::Constant { torque_nm: 0.0 },
            start: [0.0, W0_RAD_S],
        },
    );
    Plan {
        name: "master".into(),
        step_s: h,
        components: if source_first {
            vec![source, disc]
        } else {
            vec![disc, source]
        },
        connections: vec![
            Connection::new("drive.torque", "disc.torque_in"),
            Connection::new("disc.w", "drive.speed_in"),
        ],
    }
}

/// Rows [t, disc.phi, disc.w, drive.torque] at the communication points after each of
/// `steps` steps (the recorder's row at t = 0 left out).
fn run(plan: Plan, steps: usize) -> Vec<Vec<f64>> {
    let mut sys = System::new(plan, &[]).unwrap();
    let paths = ["disc.phi", "disc.w", "drive.torque"].map(String::from);
    let mut rec = Recorder::new(&mut sys, &paths).unwrap();
    for _ in 0..steps {
        sys.step().unwrap();
        rec.record(&sys);
    }
    assert_eq!(rec.rows.len(), steps + 1);
    assert_eq!(rec.rows[0][0], 0.0);
    rec.rows.split_off(1)
}

fn assert_close(what: &str, t: f64, got: f64, want: f64) {
    assert!(
        (got - want).abs() <= 1e-12 * want.abs().max(1.0),
        "{what} at t = {t} s: co-simulated {got}, predicted {want}"
    );
}

/// Source first: the disc sees the torque's value at t ramped by the secant to t + h, so its
/// speed is the trapezoidal integral of the torque samples and its angle the exact integral
/// of that piecewise-linear torque.
#[test]
fn gauss_seidel_passes_the_secant_of_a_stepped_source() {
    let h = 0.01;
    let rows = run(
        torque_on_disc(LoadTorque::Step { torque: RAMP }, true, h),
        60,
    );
    let (mut w, mut phi) = (W0_RAD_S, 0.0);
    for (n, row) in rows.iter().enumerate() {
        let (t0, t1) = (n as f64 * h, (n + 1) as f64 * h);
        let (a, b) = (RAMP.value(t0) / J_KG_M2, RAMP.value(t1) / J_KG_M2);
        // Over the step the acceleration is linear from a to b.
        phi += w * h + h * h * (a / 3.0 + b / 6.0);
        w += 0.5 * h * (a + b);
        assert_close("disc.w", t1, row[2], w);
        assert_close("disc.phi", t1, row[1], phi);
        assert_close("drive.torque", t1, row[3], RAMP.value(t1));
    }
    // That is the trapezoidal rule, not the exact integral: at mid-ramp the speed is off by
    // Euler–Maclaurin's h²/12·(T'(t) − T'(0))/J, exactly (higher terms vanish on a cubic).
    let (t, row) = (0.2, &rows[19]);
    let exact_w = W0_RAD_S + RAMP.integral(t) / J_KG_M2;
    let predicted = h * h / 12.0 * (RAMP.derivative(t) - RAMP.derivative(0.0)) / J_KG_M2;
    assert!(predicted > 1e-3, "{predicted}");
    assert!(
        ((row[2] - exact_w) - predicted).abs() < 1e-9 * predicted,
        "speed error {} rad/s, Euler–Maclaurin {predicted}",
        row[2] - exact_w
    );
}

/// Source second: the disc steps before the torque is known at t + h, so it is ramped by the
/// backward difference over the last step (zero on the first step): a second-order
/// extrapolation (Adams–Bashforth 2 in the speed).
#[test]
fn a_source_stepped_later_is_extrapolated_by_its_backward_difference() {
    let h = 0.01;
    let rows = run(
        torque_on_disc(LoadTorque::Step { torque: RAMP }, false, h),
        60,
    );
    let (mut w, mut phi) = (W0_RAD_S, 0.0);
    for (n, row) in rows.iter().enumerate() {
        let t0 = n as f64 * h;
        let a = RAMP.value(t0) / J_KG_M2;
        let rate = if n == 0 {
            0.0
        } else {
            (RAMP.value(t0) - RAMP.value(t0 - h)) / h / J_KG_M2
        };
        phi += w * h + h * h * (a / 2.0 + rate * h / 6.0);
        w += h * a + 0.5 * h * h * rate;
        assert_close("disc.w", t0 + h, row[2], w);
        assert_close("disc.phi", t0 + h, row[1], phi);
    }
}

/// A constant torque is carried exactly whatever the order: ω and φ are the closed form.
#[test]
fn a_constant_torque_is_exact_in_either_order() {
    let (h, torque_nm) = (1e-3, 1.5);
    for source_first in [true, false] {
        let rows = run(
            torque_on_disc(LoadTorque::Constant { torque_nm }, source_first, h),
            500,
        );
        for row in &rows {
            let (t, a) = (row[0], torque_nm / J_KG_M2);
            assert_close("disc.w", t, row[2], W0_RAD_S + a * t);
            assert_close("disc.phi", t, row[1], W0_RAD_S * t + 0.5 * a * t * t);
        }
    }
}

/// A feedback loop through the master: the torque law brakes the disc in proportion to its
/// speed, so ω = ω0·e^(−c t / J). The coupling converges to it at second order in h in both
/// stepping orders.
#[test]
fn a_speed_feedback_loop_converges_at_second_order() {
    let c_nm_s_per_rad = -0.05; // negative: the drive torque brakes
    let t_end_s = 0.8;
    for source_first in [true, false] {
        let error = |h: f64| {
            let steps = (t_end_s / h).round() as usize;
            let law = LoadTorque::SpeedProportional {
                coefficient_nm_s_per_rad: c_nm_s_per_rad,
            };
            run(torque_on_disc(law, source_first, h), steps)
                .iter()
                .map(|r| {
                    let exact = W0_RAD_S * (c_nm_s_per_rad * r[0] / J_KG_M2).exp();
                    (r[2] - exact).abs()
                })
                .fold(0.0, f64::max)
        };
        let e: Vec<f64> = [4e-3, 2e-3, 1e-3].map(error).to_vec();
        println!("source first {source_first}: worst |ω − closed form| (rad/s) {e:?}");
        assert!(e[2] < 1e-3 * W0_RAD_S, "{e:?}");
        for pair in e.windows(2) {
            let order = (pair[0] / pair[1]).log2();
            assert!((1.8..2.3).contains(&order), "order {order}: {e:?}");
        }
    }
}
