//! The other drivetrains, and directed sweeps that carry the state from speed to speed.

use gearkv::case;
use gearkv::kv::kv_at;
use gearkv::sweep;
use gearmesh_tests::open_gearmesh;
use indicatif::ProgressBar;

/// A PI speed-controlled motor with its inertia and a speed-proportional load reach the
/// operating speed and give the same Kv as the speed-source drive: the couplings are soft,
/// so the mesh sees the same boundary conditions.
#[test]
fn pi_motor_with_speed_proportional_load() {
    let fmu = open_gearmesh();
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
    let (r, resolved) = kv_at(&fmu, &pi, 54_600.0).unwrap();
    let (reference, _) = kv_at(&fmu, &case::load(None, &[]).unwrap(), 54_600.0).unwrap();
    println!(
        "PI motor: Kv {:.4}, speed-source drive: Kv {:.4}",
        r.kv, reference.kv
    );
    assert!(r.steady);
    assert!(
        (r.mean_force_n - r.static_force_n).abs() < 0.01 * r.static_force_n,
        "mean force {}",
        r.mean_force_n
    );
    assert!(
        (r.kv - reference.kv).abs() < 0.02,
        "{} vs {}",
        r.kv,
        reference.kv
    );
    // The linearised drivetrain: the PI motor's rigid-body mode (left out) and three elastic
    // modes, the highest the mesh mode.
    let plan = gearkv::case_run::plan_for(&fmu, &resolved, pi.case.simulation.communication_step_s);
    let modes = gearkv::analysis::modal::LinearTrain::of(&plan)
        .unwrap()
        .natural_frequencies_hz();
    assert_eq!(modes.len(), 3, "{modes:?}");
    let (reference_plan, _) =
        gearkv::case_run::case_plan(&fmu, &case::load(None, &[]).unwrap(), 54_600.0).unwrap();
    let mesh_mode = gearkv::analysis::modal::LinearTrain::of(&reference_plan)
        .unwrap()
        .natural_frequencies_hz()[2];
    assert!(
        (modes[2] - mesh_mode).abs() < 20.0,
        "{modes:?} vs {mesh_mode}"
    );
}

/// Kahraman & Singh: with contact loss the response of their single-DOF mesh (the lumped law,
/// a periodic TE) is multivalued near resonance. Sweeping down, the run stays on the upper (impacting) branch below the speed where the up-sweep
/// jumps onto it.
#[test]
fn up_and_down_sweeps_show_the_jump() {
    let fmu = open_gearmesh();
    // Light damping, as the multivalued response needs (at ζ = 0.05 the branches meet in
    // this window). The window straddles the jump below fm = fe (27,008 r/min).
    let c = gearmesh_tests::lumped_grade_case(&["mesh.damping_ratio=0.03"]);
    let speeds = sweep::speeds(22_000.0, 26_000.0, 5).unwrap();
    let up = sweep::directed(&fmu, &c, &speeds, 50.0, &ProgressBar::hidden()).unwrap();
    let down_speeds: Vec<f64> = speeds.iter().rev().copied().collect();
    let down = sweep::directed(&fmu, &c, &down_speeds, 50.0, &ProgressBar::hidden()).unwrap();
    for (u, d) in up.iter().zip(down.iter().rev()) {
        println!(
            "{:>8.0} r/min: up Kv {:.3} (loss {:.3}), down Kv {:.3} (loss {:.3})",
            u.speed_rpm, u.kv, u.contact_loss_fraction, d.kv, d.contact_loss_fraction
        );
        assert_eq!(u.speed_rpm, d.speed_rpm);
        assert!(u.steady && d.steady);
    }
    // Somewhere in the window the branches differ: the up-sweep still without contact loss,
    // the down-sweep impacting with a much higher Kv.
    let split = up
        .iter()
        .zip(down.iter().rev())
        .find(|(u, d)| {
            u.contact_loss_fraction == 0.0 && d.contact_loss_fraction > 0.2 && d.kv > u.kv + 0.5
        })
        .expect("a speed where the up and down branches differ");
    let (u, d) = split;
    gearmesh_tests::reference::check(
        "rated_jump",
        "directed sweeps of the rated case over 22,000 … 26,000 r/min (5 points, 50-revolution ramps)",
        &[
            gearmesh_tests::reference::figure("split_speed_rpm", u.speed_rpm, "r/min", 1e-9),
            gearmesh_tests::reference::figure("up_kv", u.kv, "1", 1e-3),
            gearmesh_tests::reference::figure("down_kv", d.kv, "1", 1e-3),
            gearmesh_tests::reference::figure("down_contact_loss_fraction", d.contact_loss_fraction, "1", 5e-3),
        ],
    );
    // Away from the jump both directions agree.
    assert!((up[0].kv - down[4].kv).abs() < 0.01 && (up[4].kv - down[0].kv).abs() < 0.01);
}

/// A directed sweep needs a drive that sets the speed.
#[test]
fn a_directed_sweep_refuses_a_constant_torque_drive() {
    let fmu = open_gearmesh();
    let c = case::load(None, &["drivetrain.drive=\"constant_torque\"".into()]).unwrap();
    let e = sweep::directed(
        &fmu,
        &c,
        &[50_000.0, 54_600.0],
        50.0,
        &ProgressBar::hidden(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("drivetrain.drive"), "{e}");
    // The isolated mesh itself runs, and at N ≈ 2 gives nearly the drivetrain's Kv with a
    // mesh-periodic TE (a drawn pair's shaft orders meet the drivetrain's modes differently).
    let free = gearmesh_tests::lumped_grade_case(&["drivetrain.drive=\"constant_torque\""]);
    let (r, _) = kv_at(&fmu, &free, 54_600.0).unwrap();
    let (driven, _) = kv_at(&fmu, &gearmesh_tests::lumped_grade_case(&[]), 54_600.0).unwrap();
    println!(
        "constant-torque drive: Kv {:.4}, speed source {:.4}",
        r.kv, driven.kv
    );
    assert!(r.steady && (r.kv - driven.kv).abs() < 0.05, "Kv {}", r.kv);
}
