//! Cost of the potential-energy mesh stiffness for GearMesh.fmu on the rated aviation pair
//! No. 3 (20/26, m 1.5 mm, 25°, b 3 mm; parabolic "long" tip relief Ca = Fn/(c′·b) on both
//! gears at the rated 662 N, 24 harmonics — the built-in rated case of `gearkv kv`):
//! the series alone (the Kv path) and with the sampled curve (`mesh_stiffness_fourier`).

use criterion::{criterion_group, criterion_main, Criterion};
use gear_engineering::geometry::{FaceWidth, GearPair};
use gear_engineering::iso6336::stiffness::single_stiffness;
use gear_engineering::stiffness::{
    mesh_stiffness_fourier, mesh_stiffness_series, ReliefShape, StiffnessSpec, TipRelief,
};
use std::hint::black_box;

/// Rated static normal force, N.
const FN: f64 = 662.03;

fn rated() -> StiffnessSpec {
    let pair = GearPair::new(20, 26, 1.5, 25.0, FaceWidth::PerGear([4.0, 3.0])).unwrap();
    let g = pair.geometry().unwrap();
    let b = g.effective_face_width_mm;
    let ft = FN * pair.pressure_angle_deg.to_radians().cos();
    let c_prime = single_stiffness(&pair, &g, ft / b)
        .unwrap()
        .c_prime_n_per_mm_um;
    let relief = Some(TipRelief {
        amount_um: FN / (c_prime * b),
        length_mm: (g.contact_ratio_transverse - 1.0) * g.transverse_base_pitch_mm,
        shape: ReliefShape::Parabolic,
    });
    let mut spec = StiffnessSpec::steel(pair);
    spec.pinion.tip_relief = relief;
    spec.gear.tip_relief = relief;
    spec.nominal_load_n = Some(FN);
    spec
}

fn bench(c: &mut Criterion) {
    let spec = rated();
    let plain = StiffnessSpec::steel(spec.pair.clone());
    c.bench_function("mesh_stiffness_fourier rated (relief, 24 harmonics)", |b| {
        b.iter(|| mesh_stiffness_fourier(black_box(&spec), 24).unwrap())
    });
    c.bench_function("mesh_stiffness_series rated (relief, 24 harmonics)", |b| {
        b.iter(|| mesh_stiffness_series(black_box(&spec), 24).unwrap())
    });
    c.bench_function("mesh_stiffness_series no relief (24 harmonics)", |b| {
        b.iter(|| mesh_stiffness_series(black_box(&plain), 24).unwrap())
    });
    c.bench_function("mesh_stiffness_fourier no relief (24 harmonics)", |b| {
        b.iter(|| mesh_stiffness_fourier(black_box(&plain), 24).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
