//! Cost of the gear pair's integration, ns per internal RK4 step, on the rated aviation pair's
//! inertias and mesh (54,600 r/min, communication step 20 µs) with every excitation on:
//! backlash, both runouts and pitch deviations, at 24 stiffness + 6 TE harmonics (the rated
//! case's counts) and at 32 + 32 (the most supported). No FMI layer: its per-doStep overhead is
//! measured in gearmesh-fmu's bench.
//!
//! The tooth-pair-resolved law is timed on the same pair and excitation (24 + 6 harmonics: the
//! stiffness series then sets only the step), εα = 1.6, a 65-sample single-pair stiffness
//! with jumps at the path's ends and 33 samples of 8 µm tip relief, per-pair deviations of
//! both gears: with it a mesh cycle has two path changes and up to four load changes to
//! locate, whose extra RK4 evaluations the figure per internal step includes.
//!
//! Each excitation is timed tabulated (what the integrator uses) and analytic (the series
//! evaluated at every call: the reference, as all evaluations were before the table).
//!
//! Times are the thread's CPU time (the machine is shared with other work). Each step figure
//! is the time of whole communication steps divided by the internal steps they took, so a
//! communication step's own overhead is shared among its internal steps as in use.

use criterion::{criterion_group, criterion_main, Criterion};
use gearmesh_model::{limits, GearPair, PairLawInput, Params};

#[path = "../tests/support/cpu_time.rs"]
mod cpu_time;
use cpu_time::cpu_time_of;

#[path = "../tests/support/loaded_pair.rs"]
mod loaded_pair;
use loaded_pair::{input, params, start, TAU1, TAU2};

/// Communication step, s.
const H: f64 = 2.0e-5;

/// Benchmarks ns per internal step of `pair` (settled first) under the name `name`.
fn per_internal_step(c: &mut Criterion, name: &str, mut pair: GearPair) {
    let torques = |_t: f64| (TAU1, TAU2);
    let mut t = 0.0;
    for _ in 0..2000 {
        pair.step(&torques, t, H).unwrap();
        t += H;
    }
    c.bench_function(name, |b| {
        b.iter_custom(|iters| {
            let mut substeps = 0;
            let cpu = cpu_time_of(|| {
                for _ in 0..iters {
                    substeps += pair.step(&torques, t, H).unwrap().substeps;
                    t += H;
                }
            });
            // Criterion divides by `iters`: scale so that it reports per internal step.
            cpu.mul_f64(iters as f64 / substeps as f64)
        })
    });
}

/// ns per evaluation of k and e at successive angles a step apart, as the integrator asks.
fn per_evaluation(c: &mut Criterion, name: &str, params: &Params) {
    // A fiftieth of the mesh period, rad.
    let dphi = 2.0 * std::f64::consts::PI / f64::from(params.excitation.z1) / 50.0;
    let mut phi = 0.0;
    c.bench_function(name, |b| {
        b.iter_custom(|iters| {
            cpu_time_of(|| {
                for _ in 0..iters {
                    phi += dphi;
                    std::hint::black_box(params.excitation.at(std::hint::black_box(phi)));
                }
            })
        })
    });
}

/// The bench's pair law: εα 1.6, k_pair 0.7…1 of 3.2e7 N/m (65 samples), 8 µm of tip relief
/// falling off quadratically over 0.3 mesh cycles at both ends (33 samples).
fn pair_law() -> PairLawInput {
    let eps = 1.6;
    let sampled = |n: usize, f: &dyn Fn(f64) -> f64| -> Vec<f64> {
        (0..n).map(|i| f(eps * i as f64 / (n - 1) as f64)).collect()
    };
    let ramp = |d: f64| 8e-6 * (1.0 - d / 0.3).max(0.0).powi(2);
    PairLawInput {
        contact_ratio: eps,
        k_pair_samples: 65,
        k_pair_n_per_m: sampled(65, &|s| {
            3.2e7 * (0.7 + 0.3 * (std::f64::consts::PI * s / eps).sin())
        }),
        relief_samples: 33,
        relief_m: sampled(33, &|s| ramp(s) + ramp(eps - s)),
    }
}

fn bench(c: &mut Criterion) {
    // What the table costs once, when the parameters are set.
    c.bench_function("parameters checked and tabulated, 32+32 harmonics", |b| {
        b.iter_custom(|iters| {
            cpu_time_of(|| {
                for _ in 0..iters {
                    std::hint::black_box(params(32, 32, limits::STEP_FRACTION_MESH_DEFAULT));
                }
            })
        })
    });
    for (nk, ne) in [(24, 6), (32, 32)] {
        let p = params(nk, ne, limits::STEP_FRACTION_MESH_DEFAULT);
        per_evaluation(c, &format!("excitation, {nk}+{ne}, tabulated"), &p);
        per_evaluation(
            c,
            &format!("excitation, {nk}+{ne}, analytic"),
            &p.with_analytic_excitation(),
        );
    }
    let mut raw = input(24, 6, limits::STEP_FRACTION_MESH_DEFAULT);
    for (j, p) in raw.gear_pitch_dev_m.iter_mut().take(26).enumerate() {
        *p = 0.5e-6 * ((j * 3) % 4) as f64;
    }
    per_internal_step(
        c,
        "internal step, 24+6 harmonics, backlash+runouts+pitch of both gears, lumped law",
        start(Params::new(&raw).unwrap()),
    );
    raw.pair_law = Some(pair_law());
    per_internal_step(
        c,
        "internal step, 24+6 harmonics, backlash+runouts+pitch of both gears, pair law",
        start(Params::new(&raw).unwrap()),
    );
    for (nk, ne) in [(24, 6), (32, 32)] {
        let p = params(nk, ne, limits::STEP_FRACTION_MESH_DEFAULT);
        let name = format!("internal step, {nk}+{ne} harmonics, backlash+runouts+pitch");
        per_internal_step(c, &format!("{name}, tabulated"), start(p.clone()));
        per_internal_step(
            c,
            &format!("{name}, analytic"),
            start(p.with_analytic_excitation()),
        );
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
