//! Element.fmu runs the in-process elements' equations: a plan with every element replaced by
//! an Element.fmu instance gives the same result as the in-process plan, to round-off.

use gearkv::analysis::MeteredSystem as System;
use gearkv::case;
use gearkv::case_run::case_plan;
use gearkv::package::{open_embedded, ELEMENT};
use gearmesh_tests::{case_path, open_gearmesh};

fn kv_both_ways(c: &case::LoadedCase) -> (Vec<f64>, Vec<f64>) {
    let fmu = open_gearmesh();
    let element = open_embedded(&ELEMENT).unwrap();
    let (plan, _) = case_plan(&fmu, c, c.case.operating.pinion_speed_rpm).unwrap();
    let rule = gearkv::kv::steady_rule(&c.case.simulation, &plan).unwrap();
    let mut a = System::new(plan.clone(), std::slice::from_ref(&fmu)).unwrap();
    let in_process = gearkv::kv::measure_all(&mut a, &rule).unwrap();
    let fmus_only = plan.with_element_fmus();
    assert!(fmus_only
        .components
        .iter()
        .all(|c| matches!(c.kind, cosim_engine::Kind::Fmu { .. })));
    let mut b = System::new(fmus_only, &[fmu, element]).unwrap();
    let as_fmus = gearkv::kv::measure_all(&mut b, &rule).unwrap();
    (
        in_process.iter().map(|r| r.kv).collect(),
        as_fmus.iter().map(|r| r.kv).collect(),
    )
}

#[test]
fn the_rated_case_as_fmus_only_gives_the_same_kv() {
    let (a, b) = kv_both_ways(&case::load(None, &[]).unwrap());
    println!("in process {a:?}, as FMUs {b:?}");
    assert!((a[0] - b[0]).abs() <= 1e-12 * a[0], "{a:?} vs {b:?}");
}

#[test]
fn a_pi_motor_and_a_two_stage_train_as_fmus_give_the_same_kv() {
    let pi = case::load(
        None,
        &[
            "drivetrain.drive=\"pi_motor\"".into(),
            "drivetrain.motor_inertia_kg_m2=1e-4".into(),
            "drivetrain.kp_nm_s_per_rad=0.05".into(),
            "drivetrain.ki_nm_per_rad=5.0".into(),
            "drivetrain.torque_limit_nm=50".into(),
            "drivetrain.load=\"speed_proportional\"".into(),
        ],
    )
    .unwrap();
    let train = case::load(Some(&case_path("two_stage_demo.toml")), &[]).unwrap();
    for c in [pi, train] {
        let (a, b) = kv_both_ways(&c);
        println!("{}: in process {a:?}, as FMUs {b:?}", c.case.case.name);
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() <= 1e-12 * x, "{a:?} vs {b:?}");
        }
    }
}
