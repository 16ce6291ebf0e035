//! The EV gearbox as it is built (harness/cases/ev_gearbox_6dof.toml) stepped in time
//! (`gearkv::analysis::structure_time`): GearMesh's mesh law on the structure's modes. Where
//! the teeth stay in contact it is the frequency domain's answer; it converges over the step
//! and over the modes it keeps (the truncated ones' flexibility included); where they
//! separate it shows what the linearised mesh cannot.

use gearkv::analysis::structure::Models;
use gearkv::analysis::structure_time::{TimeDomain, TimeKv, TimeSettings};
use gearkv::analysis::MeteredPlan;

struct Setup {
    plan: MeteredPlan,
    models: Models,
    modes: Vec<gear_structure::Mode>,
}

/// The case at `torque_nm` on the input pinion (N·m; the case's 50 N·m if None).
fn setup(torque_nm: Option<f64>) -> Setup {
    let sets: Vec<String> = torque_nm
        .map(|t| format!("operating.pinion_torque_nm={t}"))
        .into_iter()
        .collect();
    let case = gearkv::case::load(
        Some(&gearmesh_tests::case_path("ev_gearbox_6dof.toml")),
        &sets,
    )
    .unwrap();
    let (plan, _) = gearkv::plan::case_plan(&case, 3500.0, "GearMesh").unwrap();
    let models = Models::of(&case, &plan).unwrap();
    let modes = models.gearbox.model.modes().unwrap();
    Setup {
        plan,
        models,
        modes,
    }
}

impl Setup {
    fn time(&self, settings: TimeSettings, rpm: f64) -> Vec<TimeKv> {
        let g = &self.models.gearbox;
        TimeDomain::on_structure(&self.plan, g, &g.model, &self.modes, settings)
            .unwrap()
            .kv_at(rpm)
            .unwrap()
    }
    fn frequency(&self, rpm: f64) -> Vec<gearkv::analysis::frequency::FrequencyKv> {
        let g = &self.models.gearbox;
        gearkv::analysis::frequency::FrequencyDomain::on_structure(
            &self.plan,
            g,
            &g.model,
            &self.modes,
        )
        .unwrap()
        .kv_at(rpm)
    }
}

/// At the rated 50 N·m the teeth never separate (the dynamic force stays within ±21 % of the
/// static one), so the nonlinear law is the linearised one but for the stiffness variation's
/// product with the dynamic stretch: the time domain's Kv is the frequency domain's within
/// 0.008 at every speed from 1,000 to 18,000 r/min (measured at most 0.0062, at the
/// 12,000 r/min peak, and 5e-4 at the 6,900 r/min one), with no contact loss.
#[test]
fn without_contact_loss_the_time_domain_is_the_frequency_domain() {
    let s = setup(None);
    let mut worst: f64 = 0.0;
    for rpm in [1000.0, 3000.0, 6900.0, 12_000.0, 18_000.0] {
        let (t, f) = (s.time(TimeSettings::default(), rpm), s.frequency(rpm));
        for (t, f) in t.iter().zip(&f) {
            assert!(t.settled, "{rpm}: {t:?}");
            assert_eq!(t.loss_fraction, 0.0, "{rpm}: {t:?}");
            let d = (t.kv - f.kv).abs();
            println!(
                "{rpm} r/min {}: Kv time {:.5}, frequency {:.5}",
                t.mesh, t.kv, f.kv
            );
            assert!(
                d < 0.008,
                "{rpm} r/min {}: time {} vs frequency {}",
                t.mesh,
                t.kv,
                f.kv
            );
            worst = worst.max(d);
        }
    }
    println!("largest |Kv_time − Kv_frequency|: {worst:.5}");
}

/// With the mesh stiffness held at its mean (every k(ψ) harmonic set to 0 in the plan), the
/// law is linear in contact, F = k̄·(δ − e) + c·(δ̇ − ė), and stepped in time it is the
/// frequency domain's steady response up to the modes it keeps: within 5e-4 of Kv at every
/// speed with the default span (modes to 6× the highest exciting harmonic, here the TE's
/// fundamental; measured 3.9e-4), within 1e-4 with modes to 20× (8.1e-5), the error falling
/// as the kept modes' distance from the excitation grows. So what differs with k(ψ) on (up
/// to 0.008 on the 6-DOF structure, 0.04 at the torsional-only 15,000 r/min peak) is the
/// parametric term (k(ψ) − k̄)·(δ − δ0) that the frequency domain linearises away.
#[test]
fn with_a_constant_mesh_stiffness_the_time_domain_is_the_frequency_domain() {
    let mut s = setup(None);
    for c in &mut s.plan.plan.components {
        for (name, v) in c.start.iter_mut() {
            if name.starts_with("k_cos[") || name.starts_with("k_sin[") {
                *v = cosim_engine::plan::Value::Real(0.0);
            }
        }
    }
    for (span, tol) in [(TimeSettings::default().mode_span, 5e-4), (20.0, 1e-4)] {
        let settings = TimeSettings {
            mode_span: span,
            ..TimeSettings::default()
        };
        let mut worst: f64 = 0.0;
        for rpm in [1000.0, 6900.0, 12_000.0, 15_000.0, 18_000.0] {
            let (t, f) = (s.time(settings, rpm), s.frequency(rpm));
            for (t, f) in t.iter().zip(&f) {
                assert!(f.kv > 1.001, "the TE still excites: {f:?}");
                let d = (t.kv - f.kv).abs();
                assert!(
                    d < tol,
                    "span {span}, {rpm} r/min {}: {} vs {}",
                    t.mesh,
                    t.kv,
                    f.kv
                );
                worst = worst.max(d);
            }
        }
        println!("modes to {span}x: largest |Kv_time − Kv_frequency| {worst:.2e}");
    }
}

/// Halving ω·h of the fastest mode kept (0.3 → 0.15 rad) moves Kv by less than 1e-4, and
/// keeping the modes up to 10× rather than 6× the highest exciting harmonic by less than
/// 1e-3, at 1,000 r/min (where the modes left out are most of the structure's flexibility
/// and only their quasi-static correction holds Kv) and at the 6-DOF peak; keeping them up
/// to 1.5× only, by less than 3e-3.
#[test]
fn kv_converges_over_the_step_and_the_modes_kept() {
    let s = setup(None);
    let base = TimeSettings::default();
    for rpm in [1000.0, 6900.0] {
        let kv = |settings: TimeSettings| -> Vec<f64> {
            s.time(settings, rpm).iter().map(|k| k.kv).collect()
        };
        let reference = kv(base);
        for (what, settings, tol) in [
            (
                "half the step",
                TimeSettings {
                    omega_step: 0.15,
                    ..base
                },
                1e-4,
            ),
            (
                "modes to 10x",
                TimeSettings {
                    mode_span: 10.0,
                    ..base
                },
                1e-3,
            ),
            (
                "modes to 1.5x",
                TimeSettings {
                    mode_span: 1.5,
                    ..base
                },
                3e-3,
            ),
        ] {
            for (m, (a, b)) in reference.iter().zip(kv(settings)).enumerate() {
                println!("{rpm} r/min mesh {m}: {what}: {a:.6} -> {b:.6}");
                assert!(
                    (a - b).abs() < tol,
                    "{rpm} r/min mesh {m}, {what}: {a} vs {b}"
                );
            }
        }
    }
}

/// At 3 N·m the input mesh's dynamic force at the 6-DOF peak exceeds the static one: the
/// linearised mesh pulls (its smallest force, −83 N, is half the static 166 N), the law lets
/// the flanks part: out of contact for a fifth of the window, the smallest force is the
/// backlash damper's (the case damps inside the gap), −9 N. Kv (2.493 against the linear
/// 2.493: the peak force is that of the flanks' return) converges over the step (halved:
/// 3e-4) and over the modes kept (to 20×: 1.5e-3), each within 0.5 %: the impacts reach
/// higher modes than the linear response, so a span of 3 is 1.6 % off.
#[test]
fn at_light_load_the_teeth_separate_where_the_linear_mesh_pulls() {
    let s = setup(Some(3.0));
    let rpm = 7000.0;
    let (t, f) = (s.time(TimeSettings::default(), rpm), s.frequency(rpm));
    let (t, f) = (&t[0], &f[0]);
    println!("{t:?}\n{f:?}");
    assert!(f.min_force_n < 0.0, "the linear mesh pulls: {f:?}");
    assert!(t.loss_fraction > 0.1, "{t:?}");
    let static_force = s.plan.meshes[0].static_force_n;
    assert!(
        t.min_force_n > 0.25 * f.min_force_n && t.min_force_n > -0.1 * static_force,
        "only the backlash damper's force while apart: {t:?}, static {static_force} N"
    );
    let base = TimeSettings::default();
    for settings in [
        TimeSettings {
            omega_step: 0.15,
            ..base
        },
        TimeSettings {
            mode_span: 20.0,
            ..base
        },
    ] {
        let other = &s.time(settings, rpm)[0];
        println!("{settings:?}: {other:?}");
        assert!(
            (other.kv - t.kv).abs() < 0.005 * t.kv,
            "{} vs {}",
            other.kv,
            t.kv
        );
    }
}

/// The figures the README quotes: the input mesh's time-domain Kv at the 6-DOF peaks of the
/// rated 50 N·m (6,900 and 12,000 r/min) and at 18,000 r/min, and at 3 N·m and 7,000 r/min
/// its Kv, the fraction of the window out of contact and the smallest force.
#[test]
fn the_time_domain_figures_are_the_stored_ones() {
    use gearmesh_tests::reference::figure;
    let rated = setup(None);
    let mut figures = Vec::new();
    for (name, rpm) in [
        ("mesh1_rated_kv_6900rpm", 6900.0),
        ("mesh1_rated_kv_12000rpm", 12_000.0),
        ("mesh1_rated_kv_18000rpm", 18_000.0),
    ] {
        let t = &rated.time(TimeSettings::default(), rpm)[0];
        figures.push(figure(name, t.kv, "1", 1e-6));
    }
    let light = setup(Some(3.0));
    let t = &light.time(TimeSettings::default(), 7000.0)[0];
    figures.push(figure("mesh1_3nm_kv_7000rpm", t.kv, "1", 1e-6));
    figures.push(figure("mesh1_3nm_loss_7000rpm", t.loss_fraction, "1", 1e-6));
    figures.push(figure(
        "mesh1_3nm_min_force_7000rpm",
        t.min_force_n,
        "N",
        1e-6,
    ));
    gearmesh_tests::reference::check(
        "ev_gearbox_6dof_time",
        "The input mesh's Kv of harness/cases/ev_gearbox_6dof.toml on the 6-DOF structure stepped in time with GearMesh's mesh law (gearkv fdsweep --time-domain, default settings): at 50 N·m and 6,900, 12,000, 18,000 r/min; at 3 N·m and 7,000 r/min with its fraction of the window out of contact and its smallest mesh force",
        &figures,
    );
}
