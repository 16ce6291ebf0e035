//! Assembly details: node placement, stepped shafts, bearings between shafts, energy shares.

mod common;

use common::*;
use gear_structure::{Bearing, BearingEnd, Disc, Dof, EnergyLabel, Material, Section, Structure};
use nalgebra::{DVector, Matrix2};

#[test]
fn nodes_and_stepped_shaft_in_series() {
    // Two sections (⌀40 then ⌀30 hollow ⌀10, the second of another steel) and a disc seat at
    // 0.13 m: nodes at the ends, the boundary, the seat, and enough to keep elements ≤ 0.05 m.
    let soft = Material {
        youngs_modulus_pa: 1.9e11,
        shear_modulus_pa: 7.3e10,
        ..steel()
    };
    let sec = |length_m, od, id, material| Section {
        length_m,
        outer_diameter_m: od,
        inner_diameter_m: id,
        material,
    };
    let mut sh = shaft("s", (0.0, 0.0), 0.1, 0.2, 0.04, steel(), 1);
    sh.sections = vec![sec(0.12, 0.04, 0.0, steel()), sec(0.1, 0.03, 0.01, soft)];
    sh.max_element_length_m = 0.05;
    let s = Structure {
        shafts: vec![sh],
        discs: vec![Disc {
            name: "d".into(),
            shaft: "s".into(),
            z_m: 0.23,
            mass_kg: 1.0,
            polar_inertia_kg_m2: 0.0,
            diametral_inertia_kg_m2: 0.0,
            spins: true,
        }],
        ..Default::default()
    };
    let model = s.assemble().unwrap();
    let z: Vec<f64> = model
        .dofs
        .iter()
        .filter(|d| d.dof == Dof::Ux)
        .map(|d| d.z_m)
        .collect();
    let expected = [0.1, 0.14, 0.18, 0.22, 0.23, 0.275, 0.32];
    println!("nodes at {z:?}");
    assert_eq!(z.len(), expected.len());
    assert!(z.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-12));
    // Clamped at its start, pulled and twisted at its end: the sections' compliances add
    // (exact for bar elements under end loads).
    let clamped = model.restricted(|d| d.node != 0);
    let mut load = DVector::zeros(clamped.dofs.len());
    let (f, t) = (1e4, 300.0);
    load[clamped.dof_index("s", 0.32, Dof::Uz).unwrap()] = f;
    load[clamped.dof_index("s", 0.32, Dof::Rz).unwrap()] = t;
    let q = clamped.static_displacement(&load).unwrap();
    let area = |o: f64, i: f64| PI / 4.0 * (o * o - i * i);
    let polar = |o: f64, i: f64| PI / 32.0 * (o.powi(4) - i.powi(4));
    let stretch = f * (0.12 / (2.1e11 * area(0.04, 0.0)) + 0.1 / (1.9e11 * area(0.03, 0.01)));
    let twist = t * (0.12 / (8.1e10 * polar(0.04, 0.0)) + 0.1 / (7.3e10 * polar(0.03, 0.01)));
    let (uz, rz) = (
        q[clamped.dof_index("s", 0.32, Dof::Uz).unwrap()],
        q[clamped.dof_index("s", 0.32, Dof::Rz).unwrap()],
    );
    println!("stepped shaft: stretch {uz:.6e} m (series {stretch:.6e}), twist {rz:.6e} rad (series {twist:.6e})");
    assert!(rel(uz, stretch) < 1e-10 && rel(rz, twist) < 1e-10);
}

#[test]
fn bearing_between_shafts() {
    // Two gears on stubs of nearly nothing (as in the geared test), their far nodes held:
    // ground —k1— m1 —k2— m2 along every translation, a two-mass chain.
    let nothing = Material {
        youngs_modulus_pa: 1e-3,
        shear_modulus_pa: 4e-4,
        density_kg_per_m3: 1e-6,
    };
    let (m1, m2, k1, k2) = (2.0, 3.0, 4e7, 1e7);
    let disc = |name: &str, shaft: &str, mass_kg| Disc {
        name: name.into(),
        shaft: shaft.into(),
        z_m: 0.0,
        mass_kg,
        polar_inertia_kg_m2: 0.01,
        diametral_inertia_kg_m2: 0.01,
        spins: true,
    };
    let mut inter = Bearing::diagonal("between", "b", 0.0, [k2; 6], [0.0; 6]);
    inter.to = BearingEnd::Shaft {
        shaft: "a".into(),
        z_m: 0.0,
    };
    let s = Structure {
        shafts: vec![
            shaft("a", (0.0, 0.0), 0.0, 0.01, 0.05, nothing, 1),
            shaft("b", (0.0, 0.0), 0.0, 0.01, 0.05, nothing, 1),
        ],
        discs: vec![disc("d1", "a", m1), disc("d2", "b", m2)],
        bearings: vec![bearing("ground", "a", 0.0, [k1; 6]), inter],
        meshes: vec![],
    };
    let model = s
        .assemble()
        .unwrap()
        .restricted(|d| d.node == 0 && d.dof == Dof::Ux);
    let fe: Vec<f64> = model
        .modes()
        .unwrap()
        .iter()
        .map(|m| 2.0 * PI * m.frequency_hz)
        .collect();
    let k = Matrix2::new(k1 + k2, -k2, -k2, k2);
    let m_half = Matrix2::new(m1.powf(-0.5), 0.0, 0.0, m2.powf(-0.5));
    let mut exact: Vec<f64> = (m_half * k * m_half)
        .symmetric_eigenvalues()
        .iter()
        .map(|l| l.sqrt())
        .collect();
    exact.sort_by(f64::total_cmp);
    println!("two-mass chain: FE {fe:?}, exact {exact:?} rad/s");
    // The stubs' stiffness (≈ 4e-3 N/m) and mass (≈ 2e-11 kg) perturb at ≈ 1e-10.
    assert!(rel(fe[0], exact[0]) < 1e-8 && rel(fe[1], exact[1]) < 1e-8);
    // The energy shares: ground spring and bearing between, summing to 1.
    for mode in model.modes().unwrap() {
        let sum: f64 = mode.energy_shares.iter().map(|s| s.1).sum();
        assert!((sum - 1.0).abs() < 1e-12);
        assert!(
            share(&mode, &EnergyLabel::Bearing("ground".into()))
                + share(&mode, &EnergyLabel::Bearing("between".into()))
                > 1.0 - 1e-9
        );
    }
}
