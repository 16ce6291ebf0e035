//! The engine's master on in-process components with gearkv's analyses of the same plans: a
//! two-inertia train against its closed form and its linearised train, the coupling check.

#[path = "../engine/tests/common/mod.rs"]
mod common;

use common::motor_shaft_inertia;
use cosim_engine::observe::Recorder;
use cosim_engine::Plan;
use gearkv::analysis::modal::LinearTrain;
use gearkv::analysis::MeteredPlan;
use gearkv::Error;

/// `plan` with no mesh to meter.
fn metered(plan: Plan) -> MeteredPlan {
    MeteredPlan {
        plan,
        meshes: Vec::new(),
    }
}

#[test]
fn a_too_long_step_for_a_shaft_is_refused_with_the_largest_allowed() {
    let plan = motor_shaft_inertia(1e6, 0.0, 1e-2, 10.0, 0.0, 1e-3);
    match metered(plan).start(&[]) {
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
    let plan = metered(plan);
    let train = LinearTrain::of(&plan).unwrap();
    let f = train.natural_frequencies_hz();
    let wn = (k / j).sqrt();
    assert_eq!(f.len(), 1);
    assert!((f[0] - wn / (2.0 * std::f64::consts::PI)).abs() < 1e-9 * f[0]);
    let mut sys = plan.start(&[]).unwrap();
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
