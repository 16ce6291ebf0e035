//! Cost of the gear pair's integration: ns per internal RK4 step and µs per communication
//! step on the rated aviation pair (24 stiffness and 6 TE harmonics, backlash, speed
//! 54,600 r/min, comm. step 20 µs ≈ 22 internal steps). No FMI layer: its per-doStep overhead
//! (inputs, outputs into the store) is not included.

use criterion::{criterion_group, criterion_main, Criterion};
use gearmesh_model::{Boundary, GearPair, Params, ParamsInput, Start};

const TAU1: f64 = 9.0;
const TAU2: f64 = 9.0 * 0.017673 / 0.0135946;

fn rated() -> GearPair {
    let k = 5.0e7;
    let mut raw = ParamsInput {
        j1_kg_m2: 5.7e-6,
        j2_kg_m2: 1.2e-5,
        k_mean_n_per_m: k,
        damping_ratio: 0.03,
        k_harmonics: 24,
        te_harmonics: 6,
        ..ParamsInput::default()
    };
    for n in 1..=24 {
        raw.k_cos_n_per_m[n - 1] = 0.2 * k / (n * n) as f64;
    }
    for n in 1..=6 {
        raw.te_sin_m[n - 1] = -1.5e-6 / n as f64;
    }
    let start = Start {
        w1_rad_s: 5717.7,
        ..Start::default()
    };
    GearPair::start(
        Params::new(&raw).unwrap(),
        &start,
        &Boundary::torques(TAU1, 0.0),
    )
    .unwrap()
}

fn bench(c: &mut Criterion) {
    let torques = |_t: f64| (TAU1, TAU2);
    let h = 2.0e-5;
    let mut pair = rated();
    let mut t = 0.0;
    // Settle, and count the internal steps per communication step.
    let mut substeps = 0;
    for _ in 0..1000 {
        substeps = pair.step(&torques, t, h).unwrap().substeps;
        t += h;
    }
    println!("internal steps per step of {h} s: {substeps}");
    c.bench_function("step 20 us, rated aviation pair", |b| {
        b.iter(|| {
            pair.step(&torques, t, h).unwrap();
            t += h;
        })
    });
    let mut one = rated();
    let mut t1 = 0.0;
    let tiny = 1.0e-7; // below one internal step: exactly one RK4 step per step
    c.bench_function("one internal RK4 step (step of 0.1 us)", |b| {
        b.iter(|| {
            one.step(&torques, t1, tiny).unwrap();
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
