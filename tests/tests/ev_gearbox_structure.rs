//! The EV gearbox as it is built (harness/cases/ev_gearbox_6dof.toml: Timoshenko shafts,
//! bearings, the gears, the motor rotor and the vehicle on the shafts) against its
//! torsional-only restriction, the multibody-gearbox seed's Figure 10: Kv by the frequency
//! domain over the seed's 0–18,000 r/min.

use gearkv::analysis::structure::{fd_kv, ModelSweep};
use gearmesh_tests::reference::figure;

fn case() -> gearkv::case::LoadedCase {
    gearkv::case::load(
        Some(&gearmesh_tests::case_path("ev_gearbox_6dof.toml")),
        &[],
    )
    .unwrap()
}

fn sweep() -> (Vec<f64>, Vec<ModelSweep>) {
    let case = case();
    let (plan, _) = gearkv::plan::case_plan(&case, 3500.0, "GearMesh").unwrap();
    let speeds: Vec<f64> = (2..=360).map(|i| 50.0 * f64::from(i)).collect();
    let r = fd_kv(&case, &plan, &speeds, &[], Default::default()).unwrap();
    (speeds, r)
}

/// The modal assurance criterion of two shapes, |aᵀb|²/(aᵀa·bᵀb), 1.
fn mac(a: &[f64], b: &[f64]) -> f64 {
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
    dot(a, b).powi(2) / (dot(a, a) * dot(b, b))
}

/// A torsional-only peak and a 6-DOF peak are one shared peak if the same harmonic of the same
/// mesh excites them, within ±[`SHARED_SPEED`] of each other's speed, and their modes twist
/// the shafts alike: the 6-DOF mode's twist shape against the torsional one, MAC ≥ this, 1.
const SHARED_MAC: f64 = 0.85;

/// Relative speed band of a shared peak, 1.
const SHARED_SPEED: f64 = 0.25;

/// A peak counts if Kv − 1 is at least this: smaller local maxima are the ripple of the
/// stiffness harmonics' tails (Kv − 1 of 0.2–0.5 % below 1,000 r/min), not resonances, 1.
const PEAK_KV: f64 = 0.02;

/// The seed: "the dynamic factors predicted by the torsional only model will be higher than
/// the ones predicted by a full 6 DOF model … the full 6 DOF model has more resonance peaks …
/// some modes that are dominated by torsional deflections are present in both models".
/// Every shared peak of a mesh order (the same mesh's fundamental, modes of the same twist
/// shape) is lower on the 6-DOF structure, and it has more peaks, for both meshes. A shared
/// peak of a stiffness harmonic need not be: mesh 2's 4th harmonic on its own mode (7,246 Hz
/// torsional-only, 7,724 Hz on the structure) gives Kv 1.0354 at 11,800 r/min torsional-only
/// and 1.0376 at 12,900 r/min on the structure (printed, not asserted).
#[test]
fn the_6dof_gearbox_is_lower_at_every_shared_peak_and_has_more_peaks() {
    let (_, r) = sweep();
    let (six, torsional) = (&r[0], &r[1]);
    assert_eq!((six.model, torsional.model), ("6dof", "torsional"));
    let case = case();
    let (plan, _) = gearkv::plan::case_plan(&case, 3500.0, "GearMesh").unwrap();
    let models = gearkv::analysis::structure::Models::of(&case, &plan).unwrap();
    let six_modes = models.gearbox.model.modes().unwrap();
    let twist_modes = models.torsional.modes().unwrap();
    // The 6-DOF shapes' twist entries, in the torsional model's order.
    let twist = |shape: &[f64]| -> Vec<f64> {
        models
            .gearbox
            .model
            .dofs
            .iter()
            .zip(shape)
            .filter(|(d, _)| d.dof == gear_structure::Dof::Rz)
            .map(|(_, x)| *x)
            .collect()
    };
    let mut shared = 0;
    let peaks = |s: &ModelSweep, m: usize| -> Vec<gearkv::analysis::structure::Peak> {
        s.peaks[m]
            .iter()
            .filter(|p| p.kv - 1.0 >= PEAK_KV)
            .cloned()
            .collect()
    };
    for m in 0..2 {
        let (six_peaks, torsional_peaks) = (peaks(six, m), peaks(torsional, m));
        println!(
            "mesh {}: {} peaks 6-DOF, {} torsional-only (Kv − 1 ≥ {PEAK_KV})",
            m + 1,
            six_peaks.len(),
            torsional_peaks.len()
        );
        assert!(six_peaks.len() > torsional_peaks.len());
        for p in &torsional_peaks {
            let best = six_peaks
                .iter()
                .filter(|q| {
                    q.excited_by == p.excited_by && q.harmonic == p.harmonic && p.harmonic == 1
                })
                .filter(|q| (q.speed_rpm / p.speed_rpm - 1.0).abs() <= SHARED_SPEED)
                .map(|q| {
                    (
                        q,
                        mac(&twist(&six_modes[q.mode].shape), &twist_modes[p.mode].shape),
                    )
                })
                .max_by(|a, b| a.1.total_cmp(&b.1));
            let Some((q, mac)) = best.filter(|b| b.1 >= SHARED_MAC) else {
                println!(
                    "  torsional {:.0} r/min Kv {:.4} ({:.1} Hz): not in the 6-DOF curve",
                    p.speed_rpm, p.kv, p.mode_hz
                );
                continue;
            };
            shared += 1;
            println!(
                "  torsional {:.0} r/min Kv {:.4} ({:.1} Hz) ~ 6-DOF {:.0} r/min Kv {:.4} ({:.1} Hz), twist MAC {mac:.3}",
                p.speed_rpm, p.kv, p.mode_hz, q.speed_rpm, q.kv, q.mode_hz
            );
            assert!(
                q.kv < p.kv,
                "mesh {}: 6-DOF {q:?} vs torsional {p:?}",
                m + 1
            );
        }
    }
    assert!(shared >= 2, "{shared} shared peaks");
}

/// The figures the README quotes: the highest Kv peak of each mesh on each model, its speed
/// and the frequency of the mode it sits on.
#[test]
fn the_6dof_and_torsional_peaks_are_the_stored_ones() {
    let (_, r) = sweep();
    let mut figures = Vec::new();
    for s in &r {
        for m in 0..2 {
            let top = s.peaks[m]
                .iter()
                .max_by(|a, b| a.kv.total_cmp(&b.kv))
                .unwrap();
            println!("{} mesh {}: {top:?}", s.model, m + 1);
            let name = |what: &str| -> &'static str {
                Box::leak(format!("mesh{}_{}_{what}", m + 1, s.model).into_boxed_str())
            };
            figures.push(figure(name("peak_kv"), top.kv, "1", 1e-6));
            figures.push(figure(name("peak_speed"), top.speed_rpm, "r/min", 1e-9));
            figures.push(figure(name("peak_mode"), top.mode_hz, "Hz", 1e-6));
            // The mode's largest strain-energy share and what holds it.
            let (label, share) = &top.energy_shares[0];
            let holder = match (s.model, m) {
                ("6dof", 0) => "bearing intermediate_a",
                ("6dof", _) => "bearing output_a",
                (_, 0) => "output torsion",
                _ => "intermediate torsion",
            };
            assert_eq!(label, holder, "{} mesh {}: {top:?}", s.model, m + 1);
            figures.push(figure(name("peak_mode_top_share"), *share, "1", 1e-6));
            let significant = s.peaks[m].iter().filter(|p| p.kv - 1.0 >= PEAK_KV).count();
            figures.push(figure(name("peaks"), significant as f64, "1", 0.0));
        }
    }
    gearmesh_tests::reference::check(
        "ev_gearbox_6dof",
        "The highest frequency-domain Kv peak of each mesh of harness/cases/ev_gearbox_6dof.toml over 100–18,000 r/min (50 r/min steps) on the 6-DOF structure and on its torsional-only restriction, and the mode it sits on (gearkv fdsweep)",
        &figures,
    );
}

/// A structure's bad values are named with their key and line.
#[test]
fn structure_errors_name_key_and_line() {
    let path = gearmesh_tests::case_path("ev_gearbox_6dof.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let bad = |from: &str, to: &str| {
        assert!(text.contains(from), "{from}");
        let t = text.replacen(from, to, 1);
        let e = gearkv::case::parse(gearkv::case::Source::File(path.clone()), t, &[])
            .expect_err("refused")
            .to_string();
        println!("{e}");
        e
    };
    let e = bad(
        "{ length_mm = 95.0, outer_diameter_mm = 45.0 },",
        "{ length_mm = 95.0, outer_diameter_mm = 45.0, inner_diameter_mm = 50.0 },",
    );
    assert!(
        e.contains("structure.shaft[3].sections[1].inner_diameter_mm"),
        "{e}"
    );
    assert!(e.contains("must be in [0, 45) mm"), "{e}");
    let e = bad(
        "gear = { shaft = \"output\", z_mm = 250.0 }",
        "gear = { shaft = \"outptu\", z_mm = 250.0 }",
    );
    assert!(
        e.contains("structure.mesh[2].gear.shaft") && e.contains("input, intermediate, output"),
        "{e}"
    );
    let e = bad("z_mm = 313.0", "z_mm = 700.0");
    assert!(
        e.contains("structure.bearing[7].z_mm") && e.contains("225 … 620 mm"),
        "{e}"
    );
    let line = text
        .lines()
        .position(|l| l.trim() == "z_mm = 313.0")
        .unwrap()
        + 1;
    assert!(e.contains(&format!(":{line}:")), "line {line}: {e}");
    // A time-domain run refuses the structure rather than run the lumped model silently.
    let fmu = gearmesh_tests::open_gearmesh();
    let e = gearkv::kv::kv_case(
        &fmu,
        &case(),
        3500.0,
        &mut gearkv::kv::PointProgress::hidden(),
    )
    .expect_err("refused")
    .to_string();
    assert!(e.contains("structure") && e.contains("gearkv modes"), "{e}");
}

/// The helical meshes' axial forces load the locating bearings: in the static state under the
/// motor's 50 N·m with the vehicle held, mesh 1 carries the torque over its pinion's base
/// radius (transverse), each shaft's locating bearing the axial force of its meshes,
/// F·tan βb: the input and output shafts one mesh's, the intermediate shaft the difference of
/// its two (its gear and pinion have one hand, so their thrusts oppose: the usual layout).
#[test]
fn helical_thrust_loads_the_locating_bearings() {
    use gear_structure::Dof;
    let case = case();
    let (plan, train) = gearkv::plan::case_plan(&case, 3500.0, "GearMesh").unwrap();
    let g = gearkv::analysis::structure::Models::of(&case, &plan)
        .unwrap()
        .gearbox;
    let mut model = g.model.clone();
    let load = model.dof_index("output", 0.620, Dof::Rz).unwrap();
    model.stiffness[(load, load)] += 1e9;
    let motor = model.dof_index("input", 0.080, Dof::Rz).unwrap();
    let mut force = nalgebra::DVector::zeros(model.dofs.len());
    force[motor] = 50.0;
    let q = model.static_displacement(&force).unwrap();
    let transverse: Vec<f64> = g
        .structure
        .meshes
        .iter()
        .zip(g.transverse_directions(&model))
        .zip(&g.meshes)
        .map(|((link, dir), m)| link.stiffness_n_per_m * m.cos_helix_base.powi(2) * dir.dot(&q))
        .collect();
    let rb1 = |k: usize| {
        train.stages[k]
            .params
            .reals
            .iter()
            .find(|(n, _)| n == "rb1")
            .unwrap()
            .1
    };
    let rb2 = |k: usize| {
        train.stages[k]
            .params
            .reals
            .iter()
            .find(|(n, _)| n == "rb2")
            .unwrap()
            .1
    };
    let tan_b = |k: usize| {
        train.stages[k]
            .geometry
            .base_helix_angle_deg
            .to_radians()
            .tan()
    };
    let close = |a: f64, b: f64, what: &str| {
        println!("{what}: {a:.6} N against {b:.6} N");
        assert!((a - b).abs() <= 1e-6 * b.abs(), "{what}: {a} vs {b}");
    };
    close(
        transverse[0],
        50.0 / rb1(0),
        "mesh 1 transverse force against T/rb1",
    );
    close(
        transverse[1],
        transverse[0] * rb2(0) / rb1(1),
        "mesh 2 transverse force",
    );
    let axial = |bearing: &str| {
        let b = g
            .structure
            .bearings
            .iter()
            .find(|b| b.name == bearing)
            .unwrap();
        let i = model.dof_index(&b.shaft, b.z_m, Dof::Uz).unwrap();
        (b.stiffness[2][2] * q[i]).abs()
    };
    let thrust = |k: usize| transverse[k] * tan_b(k);
    close(
        axial("input_front"),
        thrust(0),
        "input shaft's axial bearing force against F·tan βb",
    );
    close(
        axial("output_a"),
        thrust(1),
        "output shaft's axial bearing force",
    );
    close(
        axial("intermediate_a"),
        (thrust(0) - thrust(1)).abs(),
        "intermediate shaft's",
    );
}

/// The Campbell diagram's whirl modes (on the span of the structure's modes up to
/// `WHIRL_MODE_SPAN` times the highest frequency) against the full first-order eigenproblem
/// (all 492 modes, the same 5 % modal damping), at the top speed: every whirl mode up to
/// 5 kHz within 1e-4, with the same sense.
#[test]
fn campbell_whirl_on_the_modes_span_is_the_full_one() {
    let case = case();
    let (plan, _) = gearkv::plan::case_plan(&case, 3500.0, "GearMesh").unwrap();
    let models = gearkv::analysis::structure::Models::of(&case, &plan).unwrap();
    let gearbox = &models.gearbox;
    let (rpm, up_to_hz) = (18_000.0, 5_000.0);
    let modes = gearbox.model.modes().unwrap();
    let reduced = gearbox
        .whirl_over(&[rpm], &modes, up_to_hz)
        .unwrap()
        .remove(0);
    let speeds = gearbox.shaft_speeds(rpm);
    let full: Vec<_> = gearbox
        .model
        .whirl_in(&modes, &speeds, gearbox.modal_damping_ratio)
        .unwrap()
        .into_iter()
        .filter(|w| w.frequency_hz <= up_to_hz)
        .collect();
    assert!(
        full.len() > 20,
        "{} whirl modes below {up_to_hz} Hz",
        full.len()
    );
    assert_eq!(reduced.len(), full.len());
    let mut worst = 0.0_f64;
    for (r, f) in reduced.iter().zip(&full) {
        let rel = (r.frequency_hz - f.frequency_hz).abs() / f.frequency_hz;
        worst = worst.max(rel);
        assert!(
            rel < 1e-4,
            "{} Hz against {} Hz",
            r.frequency_hz,
            f.frequency_hz
        );
        assert_eq!(r.whirl, f.whirl, "the sense at {} Hz", f.frequency_hz);
    }
    println!(
        "{} whirl modes up to {up_to_hz} Hz at {rpm} r/min: worst rel {worst:.1e}",
        full.len()
    );
}

/// `Gearbox::static_loads` (what `gearkv loads` prints): the bearings' forces balance (no
/// external force but the torques), mesh 1 carries T/rb1 in the transverse plane and its
/// thrust F·tan βb, and each shaft's locating bearing carries the axial forces of its meshes.
#[test]
fn static_bearing_loads_balance_the_meshes() {
    let case = case();
    let (plan, train) = gearkv::plan::case_plan(&case, 3500.0, "GearMesh").unwrap();
    let g = gearkv::analysis::structure::Models::of(&case, &plan)
        .unwrap()
        .gearbox;
    let loads = g.static_loads(50.0).unwrap();
    let largest = loads
        .bearings
        .iter()
        .map(|b| b.radial_n().max(b.force_n[2].abs()))
        .fold(0.0, f64::max);
    for axis in 0..3 {
        let sum: f64 = loads.bearings.iter().map(|b| b.force_n[axis]).sum();
        assert!(sum.abs() <= 1e-9 * largest, "axis {axis}: Σ F = {sum} N");
    }
    let rb1 = train.stages[0]
        .params
        .reals
        .iter()
        .find(|(n, _)| n == "rb1")
        .unwrap()
        .1;
    let close = |a: f64, b: f64, what: &str| {
        println!("{what}: {a:.6} N against {b:.6} N");
        assert!((a - b).abs() <= 1e-6 * b.abs(), "{what}: {a} vs {b}");
    };
    let (m1, m2) = (&loads.meshes[0], &loads.meshes[1]);
    close(
        m1.transverse_n,
        50.0 / rb1,
        "mesh 1 transverse against T/rb1",
    );
    let tan_b = train.stages[0]
        .geometry
        .base_helix_angle_deg
        .to_radians()
        .tan();
    close(
        m1.axial_n,
        m1.transverse_n * tan_b,
        "mesh 1 thrust against F·tan βb",
    );
    let fz = |name: &str| {
        loads
            .bearings
            .iter()
            .find(|b| b.bearing == name)
            .unwrap()
            .force_n[2]
            .abs()
    };
    close(
        fz("input_front"),
        m1.axial_n,
        "input shaft's locating bearing",
    );
    close(
        fz("output_a"),
        m2.axial_n,
        "output shaft's locating bearing",
    );
    // The intermediate shaft's two helices are of one hand as a pair's gear and the next
    // pinion: their thrusts oppose, the locating bearing takes the difference.
    close(
        fz("intermediate_a"),
        (m2.axial_n - m1.axial_n).abs(),
        "intermediate shaft's locating bearing",
    );
}
