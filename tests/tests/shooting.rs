//! The periodic steady state by shooting (`gearkv::analysis::shooting`, `gearkv kv --steady
//! shooting`) against time marching on the same plan, and the orbit's Floquet multipliers
//! against the closed form of a linear train.

use gearkv::analysis::kv_meter::settling;
use gearkv::analysis::modal::LinearTrain;
use gearkv::case::{self, LoadedCase};
use gearkv::kv::{kv_of_plan, kv_shooting, PointProgress};
use gearmesh_tests::{case_path, open_gearmesh};

/// Largest relative difference of the shooting Kv from the time-marched one on the same
/// plan (the bar), 1.
const ALLOWED: f64 = 5e-4;

fn load(file: Option<&str>, set: &[&str]) -> LoadedCase {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    case::load(file.map(case_path).as_deref(), &set).unwrap_or_else(|e| panic!("{e}"))
}

/// Shooting and time marching give the same Kv on the orbit's plan (its communication step
/// divides the period), with the marching tolerance ten times tighter than shipped: the rated
/// case (drawn teeth: a hunting period of 13 pinion revolutions), the NASA rig at 16 % torque
/// (contact lost 12 % of the time, a PI motor: an autonomous train with a phase condition)
/// and the two-stage train (its 29.7 Hz vehicle mode, ζ 0.008, takes 4 s of marching).
#[test]
fn shooting_kv_equals_the_time_marched_kv() {
    let fmu = open_gearmesh();
    let cases: [(&str, Option<&str>, &[&str], f64); 3] = [
        ("rated", None, &[], 54_600.0),
        (
            "contact loss",
            Some("nasa_gear_noise_rig.toml"),
            &[
                "operating.pinion_torque_nm=11.4832",
                "mesh.damping_ratio=0.1",
            ],
            4_000.0,
        ),
        ("two-stage", Some("two_stage_demo.toml"), &[], 3_000.0),
    ];
    for (label, file, set, rpm) in cases {
        let c = load(file, set);
        let (orbit, plan) = kv_shooting(&fmu, &c, rpm, 1).unwrap();
        assert!(orbit.stable, "{label}: {orbit:?}");
        assert!(orbit.residual <= 1e-7, "{label}: {orbit:?}");
        let mut sim = c.case.simulation.clone();
        sim.steady_tolerance /= 10.0;
        sim.min_time_s = sim.min_time_s.max(settling(&plan).unwrap().time_s);
        sim.max_time_s = 2.0 * sim.max_time_s + sim.min_time_s;
        let marched = kv_of_plan(&fmu, plan, &sim, &mut PointProgress::hidden()).unwrap();
        assert_eq!(marched.len(), orbit.kv.len());
        for (m, s) in marched.iter().zip(&orbit.kv) {
            let rel = s.kv / m.kv - 1.0;
            println!(
                "{label} {}: shooting Kv {:.5} ({} Newton steps, {} periods of {:.4e} s, {:.4} s simulated, largest |mu| {:.4}), marched {:.5} ({:.4} s simulated): {:+.4} %",
                s.mesh,
                s.kv,
                orbit.iterations,
                orbit.periods_run,
                orbit.period_s,
                orbit.simulated_s,
                orbit.multiplier_moduli[0],
                m.kv,
                m.simulated_s,
                100.0 * rel
            );
            assert!(m.steady, "{label}: the marched run did not settle");
            assert!(rel.abs() <= ALLOWED, "{label} {}: {rel:+.2e}", s.mesh);
            if label == "two-stage" {
                // The slow vehicle mode is one Newton step, not 6 time constants of marching.
                assert!(
                    orbit.simulated_s < 0.2 * m.simulated_s,
                    "{} s against {} s",
                    orbit.simulated_s,
                    m.simulated_s
                );
            }
            if label == "contact loss" {
                assert!(s.contact_loss_fraction > 0.05, "{s:?}");
            }
        }
    }
}

/// A linear train under harmonic forcing (the seed-002 pair with a constant mesh stiffness
/// and a harmonic TE, no contact loss): the orbit's multipliers are e^(λT) of the damped
/// train's eigenvalues λ, the modulus e^(−σT) per mode of decay rate σ
/// (`LinearTrain::decays`, an eigen-solve of the assembled matrices independent of the
/// stepping), each twice (λ and its conjugate). The co-simulation's explicit shaft coupling
/// and the master's extrapolation add multipliers near 0, and shift the rest a little.
#[test]
fn multipliers_of_a_forced_linear_train_are_its_modal_decays() {
    let fmu = open_gearmesh();
    let c = load(
        Some("multibody_55_75.toml"),
        &[
            "stiffness.k_cos_n_per_m=[0.0]",
            "te.model=\"fourier\"",
            "te.te_cos_m=[1e-6]",
        ],
    );
    let (orbit, plan) = kv_shooting(&fmu, &c, 800.0, 1).unwrap();
    assert_eq!(orbit.kv[0].contact_loss_fraction, 0.0);
    let decays = LinearTrain::of(&plan).unwrap().decays(1e6).unwrap();
    let mut expected: Vec<f64> = decays
        .iter()
        .flat_map(|d| {
            let m = (-d.decay_rate_per_s * orbit.period_s).exp();
            [m, m]
        })
        .collect();
    expected.sort_by(|a, b| b.total_cmp(a));
    println!(
        "multipliers {:?}; e^(-sigma T) of the train's modes {expected:?} (T = {:.4e} s)",
        orbit.multiplier_moduli, orbit.period_s
    );
    // The slowest mode, resolved over many steps, to 0.1 % in its decay rate.
    let rate = |m: f64| -m.ln() / orbit.period_s;
    let (got, want) = (rate(orbit.multiplier_moduli[0]), rate(expected[0]));
    assert!(
        (got / want - 1.0).abs() < 1e-3,
        "decay rate {got} 1/s against {want} 1/s"
    );
    assert!((orbit.multiplier_moduli[0] - orbit.multiplier_moduli[1]).abs() < 1e-9 * expected[0]);
    // The Kv of a linear response: forced by the TE alone, it is the same from any start.
    assert!(orbit.kv[0].kv > 1.0 && orbit.stable);
}

/// Ideal teeth at the rated speed: the mesh-periodic orbit — the response that grows from
/// the start, the one the short warm-up leads Newton to — is unstable (the principal
/// parametric resonance, fm ≈ 2·fe: a multiplier outside the unit circle), and its Kv is far
/// below the time-marched one; after a warm-up long enough for the instability to grow, Newton
/// finds the stable orbit time marching settles on, of 4 mesh cycles (a subharmonic: the
/// map of one mesh cycle, at a step that divides it, finds only the unstable orbit), with the
/// time-marched Kv. The seed's ADAMS Kv (1.22, ideal involutes) sits by the unstable
/// mesh-periodic orbit's.
#[test]
fn ideal_teeth_at_the_rated_speed_the_mesh_periodic_orbit_is_unstable() {
    use gearmesh_tests::reference::{check, figure};
    let fmu = open_gearmesh();
    let c = load(None, &["te.model=none"]);
    let (harmonic, _) = kv_shooting(&fmu, &c, 54_600.0, 1).unwrap();
    let long = load(None, &["te.model=none", "simulation.min_time_s=0.18"]);
    let (settled, plan) = kv_shooting(&fmu, &long, 54_600.0, 1).unwrap();
    let mut sim = c.case.simulation.clone();
    sim.steady_tolerance /= 10.0;
    let marched = kv_of_plan(&fmu, plan, &sim, &mut PointProgress::hidden()).unwrap();
    println!(
        "mesh-periodic orbit: Kv {:.4}, largest |mu| {:.5} over {} mesh cycles; settled orbit: Kv {:.4}, largest |mu| {:.5}; time-marched Kv {:.4}",
        harmonic.kv[0].kv,
        harmonic.multiplier_moduli[0],
        harmonic.excitation_periods,
        settled.kv[0].kv,
        settled.multiplier_moduli[0],
        marched[0].kv
    );
    assert!(!harmonic.stable && harmonic.multiplier_moduli[0] > 1.001);
    // The map of one mesh cycle (three steps of T/3, 8 % below the case's step) from the same
    // start: the same unstable orbit, so that is mesh-periodic.
    let t_mesh = 60.0 / (54_600.0 * 20.0);
    let one = load(
        None,
        &[
            "te.model=none",
            &format!("simulation.communication_step_s={:e}", t_mesh / 3.0),
        ],
    );
    let (cycle, _) = kv_shooting(&fmu, &one, 54_600.0, 1).unwrap();
    assert_eq!(cycle.excitation_periods, 1);
    assert!(!cycle.stable, "{cycle:?}");
    assert!(
        (cycle.kv[0].kv / harmonic.kv[0].kv - 1.0).abs() < 2e-3,
        "{} against {}",
        cycle.kv[0].kv,
        harmonic.kv[0].kv
    );
    assert!(settled.stable);
    assert!(harmonic.kv[0].kv < settled.kv[0].kv - 0.1);
    assert!((settled.kv[0].kv / marched[0].kv - 1.0).abs() <= ALLOWED);
    check(
        "shooting",
        "ideal teeth at the rated speed: the mesh-periodic orbit and the settled one (gearkv kv --set te.model=none --steady shooting)",
        &[
            figure("ideal_mesh_periodic_kv", harmonic.kv[0].kv, "1", 1e-3),
            figure(
                "ideal_mesh_periodic_max_multiplier",
                harmonic.multiplier_moduli[0],
                "1",
                1e-4,
            ),
            figure("ideal_settled_kv", settled.kv[0].kv, "1", 1e-3),
        ],
    );
}
