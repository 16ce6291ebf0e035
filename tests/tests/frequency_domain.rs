//! The frequency-domain Kv (linearised train, `gearkv::analysis::frequency`) against the time
//! domain: close off resonance where the mesh stays in contact, and its resonance where the
//! mesh order meets the mesh mode.

use gearkv::analysis::frequency::FrequencyDomain;
use gearkv::analysis::modal::LinearTrain;
use gearmesh_tests::reference::figure;

#[test]
fn the_frequency_domain_agrees_with_the_time_domain_off_resonance() {
    let fmu = gearmesh_tests::open_gearmesh();
    // The linear train's law with a mesh-periodic TE: runouts and tooth-to-tooth deviations
    // are not mesh-periodic, the frequency domain leaves them out, so does this case.
    let case = gearmesh_tests::lumped_grade_case(&["te.include_runout=false"]);
    let (plan, _) = gearkv::plan::case_plan(&case, 54_600.0, "GearMesh").unwrap();
    let fd = FrequencyDomain::of(&plan).unwrap();
    for rpm in [45_000.0, 54_600.0, 65_000.0] {
        let time = gearkv::kv::kv_at(&fmu, &case, rpm).unwrap().0;
        assert!(time.contact_loss_fraction == 0.0, "{time:?}");
        let freq = &fd.kv_at(rpm)[0];
        let gap = (freq.kv - time.kv).abs() / time.kv;
        println!(
            "{rpm} r/min: time domain {:.4}, frequency domain {:.4} ({:.2} %)",
            time.kv,
            freq.kv,
            100.0 * gap
        );
        assert!(gap < 0.03, "{rpm} r/min: {} vs {}", freq.kv, time.kv);
    }
    // The largest peak over 6,000–70,000 r/min: where fm meets the mesh mode.
    let speeds: Vec<f64> = (0..=640).map(|i| 6000.0 + 100.0 * f64::from(i)).collect();
    let peak = speeds
        .iter()
        .map(|&s| (s, fd.kv_at(s)[0].kv))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    let train = LinearTrain::of(&plan).unwrap();
    let mesh_mode = train
        .natural_frequencies_hz()
        .into_iter()
        .fold(0.0, f64::max);
    let crossing = 60.0 * mesh_mode / 20.0;
    assert!(
        (peak.0 - crossing).abs() < 0.01 * crossing,
        "peak {peak:?}, fm = f at {crossing}"
    );
}

/// A train's meshes are phase-locked: the EV gearbox's two mesh frequencies are 65 and 27
/// times one common frequency (a revolution of the intermediate shaft), and each mesh's force
/// is the other's harmonics summed with their phases onto its own (a coherent sum), not their
/// magnitudes added (an upper bound that put mesh 2's Kv − 1 at 1,000 r/min 25 % above the time
/// domain's: 0.00554 against 0.00441). Measured: 0.00428 against 0.00441 (−3.1 %) for mesh 2,
/// 0.01106 against 0.01126 (−1.8 %) for mesh 1. The tolerance, 6 % of the time domain's
/// Kv − 1 (about twice the larger gap), is what the linearisation leaves out: the product of the
/// stiffness variation with the dynamic deflection (parametric excitation), which the time
/// domain keeps; the magnitude sum's +25 % lies far outside it.
#[test]
fn a_trains_phase_locked_harmonics_add_coherently() {
    let fmu = gearmesh_tests::open_gearmesh();
    let case =
        gearkv::case::load(Some(&gearmesh_tests::case_path("ev_gearbox.toml")), &[]).unwrap();
    let rpm = 1000.0;
    let (time, plan) =
        gearkv::kv::kv_case(&fmu, &case, rpm, &mut gearkv::kv::PointProgress::hidden()).unwrap();
    let freq = FrequencyDomain::of(&plan).unwrap().kv_at(rpm);
    for (t, f) in time.iter().zip(&freq) {
        assert!(t.steady && t.contact_loss_fraction == 0.0, "{t:?}");
        let gap = (f.kv - t.kv) / (t.kv - 1.0);
        println!(
            "{} at {rpm} r/min: Kv − 1 = {:.5} time domain, {:.5} frequency domain ({:+.1} %)",
            t.mesh,
            t.kv - 1.0,
            f.kv - 1.0,
            100.0 * gap
        );
        assert!(gap.abs() < 0.06, "{}: {} vs {}", t.mesh, f.kv, t.kv);
    }
    gearmesh_tests::reference::check(
        "frequency_domain_ev",
        "Kv of both meshes of harness/cases/ev_gearbox.toml at 1,000 r/min: gearkv kv (time domain) and the frequency domain's coherent sum (gearkv fdsweep)",
        &[
            figure("kv_mesh1_time", time[0].kv, "1", 1e-4),
            figure("kv_mesh2_time", time[1].kv, "1", 1e-4),
            figure("kv_mesh1_frequency", freq[0].kv, "1", 1e-6),
            figure("kv_mesh2_frequency", freq[1].kv, "1", 1e-6),
        ],
    );
}
