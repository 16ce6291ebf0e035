//! Cost of GearMesh's integration: ns per internal RK4 step and µs per doStep on the rated
//! aviation pair (24 stiffness and 6 TE harmonics, backlash, speed 54,600 r/min, comm. step
//! 20 µs ≈ 22 internal steps).

use criterion::{criterion_group, criterion_main, Criterion};
use fmi2_slave::ffi::Fmi2CallbackFunctions;
use fmi2_slave::{Instance, Model};
use gearmesh_fmu::GearMesh;

fn rated() -> Instance<GearMesh> {
    let cb = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let mut inst = Instance::<GearMesh>::new("bench", cb, false);
    let vr = |n: &str| GearMesh::TABLE.vr_by_name(n).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    let k = 5.0e7;
    let mut reals = vec![
        ("J1", 5.7e-6),
        ("J2", 1.2e-5),
        ("k_mean", k),
        ("w1_start", 5717.7),
        ("tau1", 9.0),
        ("tau2", 9.0 * 0.017673 / 0.0135946),
        ("damping_ratio", 0.03),
    ];
    let names: Vec<(String, f64)> = (1..=24)
        .map(|n| (format!("k_cos[{n}]"), 0.2 * k / (n * n) as f64))
        .chain((1..=6).map(|n| (format!("te_sin[{n}]"), -1.5e-6 / n as f64)))
        .collect();
    reals.extend(names.iter().map(|(n, v)| (n.as_str(), *v)));
    for (n, v) in &reals {
        inst.set_real(&[vr(n)], &[*v]).unwrap();
    }
    inst.set_integer(&[vr("k_harmonics"), vr("te_harmonics")], &[24, 6])
        .unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

fn bench(c: &mut Criterion) {
    let h = 2.0e-5;
    let mut inst = rated();
    let mut t = 0.0;
    // Settle, and count the internal steps per communication step.
    for _ in 0..1000 {
        inst.do_step(t, h).unwrap();
        t += h;
    }
    let mut substeps = [0];
    inst.get_integer(
        &[GearMesh::TABLE.vr_by_name("substeps").unwrap()],
        &mut substeps,
    )
    .unwrap();
    println!("internal steps per doStep of {h} s: {}", substeps[0]);
    c.bench_function("doStep 20 us, rated aviation pair", |b| {
        b.iter(|| {
            inst.do_step(t, h).unwrap();
            t += h;
        })
    });
    let mut one = rated();
    let mut t1 = 0.0;
    let tiny = 1.0e-7; // below one internal step: exactly one RK4 step per doStep
    c.bench_function("one internal RK4 step (doStep of 0.1 us)", |b| {
        b.iter(|| {
            one.do_step(t1, tiny).unwrap();
            t1 += tiny;
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
