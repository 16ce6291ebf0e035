//! The seed's ADAMS model like for like (harness/cases/aviation_no3_adams.toml): aviation pair
//! No.3 with rigid ideal involutes touching through the ADAMS IMPACT contact (shared seed 000
//! §3: Hertz K = 4/3·√R·E*, exponent 1.5, damping 50 N·s/mm over 0.1 mm of penetration,
//! friction 0.1), the rated case's gear bodies and drivetrain. The seed reports Kv ≈ 1.22
//! from it; the figures computed here are pinned (tests/reference/adams_impact.json), not
//! asserted to be 1.22.

use gearkv::case;
use gearkv::kv::{kv_at, SEED_ADAMS_KV};
use gearmesh_tests::reference::{check, figure};
use gearmesh_tests::{case_path, open_gearmesh};
use model_description::gearmesh as v;

/// The seed's rated speed of pair No.3, r/min.
const RATED_RPM: f64 = 54_600.0;

fn adams(sets: &[&str]) -> case::LoadedCase {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    case::load(Some(&case_path("aviation_no3_adams.toml")), &sets).unwrap()
}

/// The case is the rated pair with the seed's contact: K from eq. 12 on the pitch radii
/// (computed here from the drawing, independently of gear_engineering), the seed's exponent,
/// damping and depth in SI, no mesh damping besides the contact's, and the rated case's
/// calibrated gear bodies.
#[test]
fn the_adams_case_is_the_rated_pair_with_the_seeds_contact() {
    let r = adams(&[]).resolve().unwrap();
    let rated = case::load(Some(&case_path("aviation_no3_rated.toml")), &[])
        .unwrap()
        .resolve()
        .unwrap();
    for (what, a, b) in [
        ("J1", r.nominal.j1_kg_m2, rated.nominal.j1_kg_m2),
        ("J2", r.nominal.j2_kg_m2, rated.nominal.j2_kg_m2),
    ] {
        assert!(
            (a / b - 1.0).abs() < 1e-6,
            "{what}: the ADAMS case's {a:e} kg·m² is not the rated case's calibrated {b:e} (copy it into aviation_no3_adams.toml)"
        );
    }
    // z 20/26, m 1.5 mm, unshifted: pitch radii 15 and 19.5 mm; E 206 GPa, ν 0.3.
    let radius_mm = 15.0 * 19.5 / (15.0 + 19.5);
    let e_star_mpa = 206_000.0 / (2.0 * (1.0 - 0.3 * 0.3));
    let k_si = 4.0 / 3.0 * f64::sqrt(radius_mm) * e_star_mpa * 1e3f64.powf(1.5);
    let get = |name: &str| r.params.get_real(name).unwrap();
    assert!((get(v::IMPACT_STIFFNESS.name) / k_si - 1.0).abs() < 1e-9);
    assert_eq!(get(v::IMPACT_EXPONENT.name), 1.5);
    assert!((get(v::IMPACT_DAMPING.name) - 5.0e4).abs() < 1e-9);
    assert!((get(v::IMPACT_DEPTH.name) - 1e-4).abs() < 1e-15);
    assert_eq!(get(v::MESH_DAMPING.name), 0.0);
    assert!(r
        .params
        .booleans
        .iter()
        .any(|(n, b)| n == v::USE_DAMPING_RATIO.name && !b));
    // A single pair's static penetration under the nominal load, (F/K)^(2/3): 13 µm.
    let single = (r.nominal.static_force_n / k_si).powf(1.0 / 1.5);
    assert!((get(v::IMPACT_PENETRATION_MAX.name) / single - 2.5).abs() < 1e-9);
    println!(
        "K = {k_si:.4e} N/m^1.5, one pair's static penetration {:.2} µm, the impact law's mesh mode {:.1} Hz (N = {:.3})",
        single * 1e6,
        r.nominal.natural_frequency_hz,
        r.nominal.speed_ratio_n
    );
}

/// Kv at the rated speed with the seed's contact, without its damping, and at 1 % of the
/// rated speed, against the seed's 1.22. Each run reaches a steady state and balances the
/// static load; the contact damping's share (the entering pairs' tip corners close at
/// several m/s at this speed) shows as the difference of the first two.
#[test]
fn the_seeds_adams_contact_at_the_rated_speed() {
    let fmu = open_gearmesh();
    let run = |sets: &[&str], rpm: f64| {
        let r = kv_at(&fmu, &adams(sets), rpm).unwrap().0;
        assert!(r.steady, "{sets:?} at {rpm} r/min: no steady state");
        assert!(
            (r.mean_force_n / r.static_force_n - 1.0).abs() < 0.02,
            "{sets:?}: mean force {} N against the static {} N",
            r.mean_force_n,
            r.static_force_n
        );
        r
    };
    let seed = run(&[], RATED_RPM);
    let undamped = run(&["mesh.impact.damping_n_s_per_mm=0"], RATED_RPM);
    let slow = run(&["simulation.max_time_s=40"], 0.01 * RATED_RPM);
    println!(
        "impact law at {RATED_RPM} r/min: Kv {:.4} (seed's ADAMS {SEED_ADAMS_KV}), {:.4} without the contact damping, {:.4} at 1 % of the speed; fe {:.1} Hz, N {:.3}",
        seed.kv, undamped.kv, slow.kv, seed.natural_frequency_hz, seed.speed_ratio_n
    );
    assert!(
        seed.kv > undamped.kv,
        "the contact damping must add to the peak here"
    );
    check(
        "adams_impact",
        "The seed's ADAMS contact (mesh.law = \"impact\") on aviation pair No.3, harness/cases/aviation_no3_adams.toml",
        &[
            figure("kv_rated", seed.kv, "1", 0.01),
            figure("kv_rated_undamped_contact", undamped.kv, "1", 0.01),
            figure("kv_one_percent_speed", slow.kv, "1", 0.01),
            figure(
                "mesh_natural_frequency_hz",
                seed.natural_frequency_hz,
                "Hz",
                0.005,
            ),
        ],
    );
}
