//! A two-mesh train (harness/cases/two_stage_demo.toml) through the same engine as a single
//! pair: a Kv per mesh, each mesh's static force T/rb, and the linearised train's natural
//! frequencies against the engine's free response.

use cosim_engine::observe::Recorder;
use cosim_engine::{Kind, Value};
use gearkv::case;
use gearkv::case_run::{case_plan, start};
use gearkv::spectrum::amplitude_spectrum;
use gearmesh_tests::reference::{check, figure};
use gearmesh_tests::{case_path, open_gearmesh};

/// Base radius m·z·cos α / 2, m (module in mm).
fn base_radius_m(module_mm: f64, z: u32, alpha_deg: f64) -> f64 {
    0.5e-3 * module_mm * f64::from(z) * alpha_deg.to_radians().cos()
}

#[test]
fn each_mesh_carries_its_static_force_and_has_a_kv() {
    let fmu = open_gearmesh();
    let c = case::load(Some(&case_path("two_stage_demo.toml")), &[]).unwrap();
    let (results, plan) =
        gearkv::kv::kv_case(&fmu, &c, 3000.0, &mut gearkv::kv::PointProgress::hidden()).unwrap();
    assert_eq!(results.len(), 2);
    assert_eq!(plan.meshes.len(), 2);
    // T1 = 100 N·m on the 30-tooth m 3 mm pinion; stage 2's pinion (50 teeth, m 2 mm) carries
    // T1·70/30; both 20°.
    let t1 = 100.0;
    let f1 = t1 / base_radius_m(3.0, 30, 20.0);
    let f2 = t1 * 70.0 / 30.0 / base_radius_m(2.0, 50, 20.0);
    for (r, f) in results.iter().zip([f1, f2]) {
        println!(
            "{}: Kv {:.4}, mean force {:.2} N, T/rb {:.2} N, steady {}",
            r.mesh, r.kv, r.mean_force_n, f, r.steady
        );
        assert!(r.steady, "{} not steady", r.mesh);
        assert!(
            (r.static_force_n - f).abs() < 1e-9 * f,
            "{} vs {f}",
            r.static_force_n
        );
        assert!(
            (r.mean_force_n - f).abs() < 2e-3 * f,
            "{}: mean force {} N vs T/rb = {f} N",
            r.mesh,
            r.mean_force_n
        );
        assert!(r.kv > 1.0 && r.kv < 3.0, "{}: Kv {}", r.mesh, r.kv);
    }
    check(
        "two_stage_demo",
        "gearkv kv on harness/cases/two_stage_demo.toml (3000 r/min, 100 N·m)",
        &[
            figure("mesh1_kv", results[0].kv, "1", 2e-4),
            figure("mesh1_mean_force_n", results[0].mean_force_n, "N", 1e-4),
            figure("mesh2_kv", results[1].kv, "1", 2e-4),
            figure("mesh2_mean_force_n", results[1].mean_force_n, "N", 1e-4),
        ],
    );
}

/// Undamped, with constant mesh stiffness and no TE, the train is linear: a start off
/// equilibrium rings in its natural modes, which must be the linearised train's.
#[test]
fn free_response_rings_at_the_linearised_natural_frequencies() {
    let fmu = open_gearmesh();
    let c = case::load(Some(&case_path("two_stage_demo.toml")), &[]).unwrap();
    let (mut plan, _) = case_plan(&fmu, &c, 3000.0).unwrap();
    for comp in &mut plan.components {
        match &mut comp.kind {
            // Every shaft twisted off equilibrium: the vehicle, the motor, the second pinion.
            Kind::Inertia { start, .. } => start[0] += 5e-4,
            Kind::SpeedSource {
                angle_offset_rad, ..
            } => *angle_offset_rad += 2e-4,
            Kind::Fmu { .. } => {
                if comp.name == "mesh2" {
                    if let Some(Value::Real(phi)) = comp.start.get_mut("phi1_start") {
                        *phi += 2e-5;
                    }
                }
                comp.start.insert("damping_ratio".into(), Value::Real(0.0));
                comp.start.insert("k_harmonics".into(), Value::Integer(0));
                for (k, v) in comp.start.iter_mut() {
                    let shaft_damping = k == "shaft1_damping" || k == "shaft2_damping";
                    if k.starts_with("k_cos[") || k.starts_with("k_sin[") || shaft_damping {
                        *v = Value::Real(0.0);
                    }
                }
            }
            _ => {}
        }
    }
    let expected = gearkv::analysis::modal::LinearTrain::of(&plan)
        .unwrap()
        .natural_frequencies_hz();
    assert_eq!(expected.len(), 5, "{expected:?}");
    let h = plan.step_s;
    let mut sys = start(&fmu, plan).unwrap();
    let signals: Vec<String> = [
        "mesh1.shaft1_torque",
        "mesh2.shaft1_torque",
        "mesh2.shaft2_torque",
        "mesh1.mesh_force",
        "mesh2.mesh_force",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let mut rec = Recorder::new(&mut sys, &signals).unwrap();
    let steps = (0.8 / h).round() as usize;
    for _ in 0..steps {
        sys.step().unwrap();
        rec.record(&sys);
    }
    // Undamped, the coupling neither adds nor takes energy: the response neither grows nor
    // decays (the pinion shaft's torque swing over the last quarter of the run within 5 % of
    // the second quarter's).
    let x: Vec<f64> = rec.rows.iter().map(|r| r[1]).collect();
    let q = x.len() / 4;
    let swing = |c: &[f64]| {
        c.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
            - c.iter().cloned().fold(f64::INFINITY, f64::min)
    };
    let (early, late) = (swing(&x[q..2 * q]), swing(&x[3 * q..]));
    println!("pinion shaft torque swing: {early:.3} N·m, later {late:.3} N·m");
    assert!(
        (late / early - 1.0).abs() < 0.05,
        "swing {early} -> {late} N·m"
    );

    // The normalised spectra of all signals, summed: every mode shows in some of them.
    let mut total: Vec<(f64, f64)> = Vec::new();
    for k in 0..signals.len() {
        let x: Vec<f64> = rec.rows.iter().map(|r| r[k + 1]).collect();
        let lines = amplitude_spectrum(&x, h);
        let peak = lines.iter().map(|l| l.amplitude).fold(0.0, f64::max);
        if total.is_empty() {
            total = lines.iter().map(|l| (l.frequency_hz, 0.0)).collect();
        }
        for (t, l) in total.iter_mut().zip(&lines) {
            t.1 += l.amplitude / peak;
        }
    }
    let df = total[1].0 - total[0].0;
    // At each linearised mode, a resonance peak: the strongest line within ±1 % (at least
    // ±1.5 lines) stands 5× above the median of the band 0.8…1.2 f around it.
    let band = |lo: f64, hi: f64| -> Vec<(f64, f64)> {
        total
            .iter()
            .copied()
            .filter(|t| t.0 >= lo && t.0 <= hi)
            .collect()
    };
    for f in &expected {
        let tol = (0.01 * f).max(1.5 * df);
        let near = band(f - tol, f + tol);
        let (fp, ap) = near
            .iter()
            .copied()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .expect("lines near the mode");
        let mut around: Vec<f64> = band(0.8 * f, 1.2 * f).iter().map(|t| t.1).collect();
        around.sort_by(f64::total_cmp);
        let median = around[around.len() / 2];
        println!(
            "mode {f:8.1} Hz: response peak {fp:8.1} Hz, {:.0}x the band's median",
            ap / median
        );
        assert!(
            ap > 5.0 * median,
            "mode {f:.1} Hz: no resonance peak in the free response (strongest line {fp:.1} Hz, {:.1}x the median)",
            ap / median
        );
    }
}
