//! Geared shafts: a helical pair's modes against a lumped model built by hand, the helical
//! mesh's axial thrust under a static torque, and the torsional-only model.

mod common;

use common::*;
use gear_structure::{
    external_pair, Bearing, BearingEnd, Disc, Dof, EnergyLabel, ExternalPair, GearSeat, Hand,
    Material, MeshLink, Model, Structure,
};
use nalgebra::{DMatrix, DVector, Vector3};

fn disc(name: &str, shaft: &str, z_m: f64, mass_kg: f64, polar: f64, diametral: f64) -> Disc {
    Disc {
        name: name.into(),
        shaft: shaft.into(),
        z_m,
        mass_kg,
        polar_inertia_kg_m2: polar,
        diametral_inertia_kg_m2: diametral,
        spins: true,
    }
}

fn pair(
    a: (&str, f64, f64),
    b: (&str, f64, f64),
    a_turns: f64,
    beta_b: f64,
    hand_a: Hand,
    k: f64,
) -> ExternalPair {
    ExternalPair {
        name: "mesh".into(),
        a: GearSeat {
            shaft: a.0.into(),
            z_m: a.1,
            base_radius_m: a.2,
        },
        b: GearSeat {
            shaft: b.0.into(),
            z_m: b.1,
            base_radius_m: b.2,
        },
        a_turns,
        helix_angle_base_rad: beta_b,
        hand_a,
        stiffness_n_per_m: k,
        damping_n_s_per_m: 0.0,
    }
}

/// Rotation of the transverse vector `v` by `angle` rad about +z.
fn rotate(v: Vector3<f64>, angle: f64) -> Vector3<f64> {
    Vector3::new(
        v.x * angle.cos() - v.y * angle.sin(),
        v.x * angle.sin() + v.y * angle.cos(),
        0.0,
    )
}

/// The contact point and normal by another route than the crate's: the tangents from the
/// pitch point P to a's base circle (the tangent point at angle acos(rba/rwa) either side of
/// the centre line), the line and its sense picked by what a driving flank does — the force
/// on b separates the gears (t·e > 0) and its moment about a's axis has the sense a turns —
/// and the helix's normal the one of ±ẑ tilts perpendicular to the base helix at that
/// tangent point (right hand: advancing +z turns counter-clockwise).
fn hand_geometry(
    ca: Vector3<f64>,
    cb: Vector3<f64>,
    p: &ExternalPair,
) -> (Vector3<f64>, Vector3<f64>) {
    let (rba, rbb, s) = (p.a.base_radius_m, p.b.base_radius_m, p.a_turns);
    let (ca, cb) = (Vector3::new(ca.x, ca.y, 0.0), Vector3::new(cb.x, cb.y, 0.0));
    let centre = (cb - ca).norm();
    let e = (cb - ca) / centre;
    let rwa = centre * rba / (rba + rbb);
    let pitch = ca + e * rwa;
    let gamma = (rba / rwa).acos();
    let z = Vector3::z();
    let mut found = None;
    for side in [1.0, -1.0] {
        let ta = ca + rotate(e, side * gamma) * rba;
        for sense in [1.0, -1.0] {
            let t = (pitch - ta).normalize() * sense;
            if t.dot(&e) > 0.0 && (pitch - ca).cross(&t).dot(&z) * s > 0.0 {
                // The same line is tangent to b's base circle.
                let dist_b = ((cb - pitch).cross(&t)).norm();
                assert!((dist_b - rbb).abs() < 1e-12);
                assert!(found.is_none(), "one line and sense only");
                found = Some((ta, t));
            }
        }
    }
    let (ta, t) = found.expect("a line of action");
    let tau = z.cross(&((ta - ca) / rba));
    let hand = if p.hand_a == Hand::Right { 1.0 } else { -1.0 };
    let (sb, cbeta) = (p.helix_angle_base_rad.sin(), p.helix_angle_base_rad.cos());
    let helix = tau * (hand * sb) + z * cbeta;
    let normal = [1.0, -1.0]
        .map(|sigma| t * cbeta + z * (sigma * sb))
        .into_iter()
        .find(|n| n.dot(&helix).abs() < 1e-12)
        .expect("⊥ helix");
    let point = Vector3::new(pitch.x, pitch.y, 0.5 * (p.a.z_m + p.b.z_m));
    (point, normal)
}

fn bearing_full(name: &str, shaft: &str, z_m: f64, k: [[f64; 6]; 6]) -> Bearing {
    Bearing {
        name: name.into(),
        shaft: shaft.into(),
        z_m,
        to: BearingEnd::Ground,
        stiffness: k,
        damping: [[0.0; 6]; 6],
    }
}

fn diag(k: [f64; 6]) -> [[f64; 6]; 6] {
    let mut m = [[0.0; 6]; 6];
    for i in 0..6 {
        m[i][i] = k[i];
    }
    m
}

#[test]
fn geared_pair_against_a_lumped_model() {
    // Each gear a rigid disc at node 0 of a one-element stub shaft whose node 1 is held and
    // whose material is nearly nothing (E = 1 mPa, ρ = 1 µg/m³: its stiffness ≈ 4e-3 N/m
    // against bearings of 1e8, its mass ≈ 2e-11 kg against kilograms): the model on the two
    // gear nodes is the 12-DOF lumped model of two rigid gears on their bearings and the mesh.
    let nothing = Material {
        youngs_modulus_pa: 1e-3,
        shear_modulus_pa: 4e-4,
        density_kg_per_m3: 1e-6,
    };
    let (ca, cb) = (Vector3::new(0.0, 0.0, 0.0), Vector3::new(0.12, 0.05, 0.01));
    let mut ka = diag([2e8, 1.5e8, 1e8, 1e6, 1.2e6, 5e4]);
    (ka[0][1], ka[1][0], ka[0][4], ka[4][0]) = (3e7, 3e7, 2e6, 2e6);
    let kb = diag([1e8, 1e8, 2e8, 2e6, 2e6, 0.0]);
    let mut s = Structure {
        shafts: vec![
            shaft("a", (ca.x, ca.y), ca.z, 0.01, 0.05, nothing, 1),
            shaft("b", (cb.x, cb.y), cb.z, 0.01, 0.05, nothing, 1),
        ],
        discs: vec![
            disc("ga", "a", ca.z, 3.0, 0.004, 0.003),
            disc("gb", "b", cb.z, 6.0, 0.015, 0.01),
        ],
        bearings: vec![
            bearing_full("ba", "a", ca.z, ka),
            bearing_full("bb", "b", cb.z, kb),
        ],
        meshes: vec![],
    };
    let p = pair(
        ("a", ca.z, 0.05),
        ("b", cb.z, 0.07),
        -1.0,
        0.3,
        Hand::Left,
        2e8,
    );
    let link = external_pair(&s, &p).unwrap();
    let (point, normal) = hand_geometry(ca, cb, &p);
    println!("mesh point {:?} normal {:?}", link.point_m, link.normal);
    assert!(
        (Vector3::from(link.point_m) - point).norm() < 1e-12
            && (Vector3::from(link.normal) - normal).norm() < 1e-12
    );
    s.meshes.push(link);
    let model = s.assemble().unwrap().restricted(|d| d.node == 0);
    // The lumped model: diagonal mass, the bearings, and k·v·vᵀ with
    // v = [n, (P − Na) × n | −n, −(P − Nb) × n].
    let mut m = DMatrix::zeros(12, 12);
    for (i, v) in [
        3.0, 3.0, 3.0, 0.003, 0.003, 0.004, 6.0, 6.0, 6.0, 0.01, 0.01, 0.015,
    ]
    .iter()
    .enumerate()
    {
        m[(i, i)] = *v;
    }
    let mut k = DMatrix::zeros(12, 12);
    for i in 0..6 {
        for j in 0..6 {
            k[(i, j)] = ka[i][j];
            k[(6 + i, 6 + j)] = kb[i][j];
        }
    }
    let (arm_a, arm_b) = ((point - ca).cross(&normal), (point - cb).cross(&normal));
    let v = DVector::from_iterator(
        12,
        normal
            .iter()
            .chain(arm_a.iter())
            .copied()
            .chain(normal.iter().chain(arm_b.iter()).map(|x| -x)),
    );
    k += &v * v.transpose() * p.stiffness_n_per_m;
    // Another method: the general (non-symmetric) eigenvalues of M⁻¹K by the real Schur form.
    let eig = (m.clone().try_inverse().unwrap() * &k).complex_eigenvalues();
    let mut reference: Vec<f64> = eig
        .iter()
        .map(|l| {
            assert!(l.im.abs() < 1e-6 * l.re.abs());
            l.re.sqrt()
        })
        .collect();
    reference.sort_by(f64::total_cmp);
    let fe: Vec<f64> = model
        .modes()
        .unwrap()
        .iter()
        .map(|m| 2.0 * PI * m.frequency_hz)
        .collect();
    assert_eq!(fe.len(), 12);
    let worst = fe
        .iter()
        .zip(&reference)
        .map(|(a, b)| rel(*a, *b))
        .fold(0.0, f64::max);
    println!(
        "geared pair: {fe:.3?} rad/s; worst relative difference from the lumped model {worst:.1e}"
    );
    assert!(worst < 1e-6);
    // Turning a alone in its driving sense compresses the teeth: stretch = ε·rba·cos βb.
    let mut q = DVector::zeros(model.dofs.len());
    q[model.dof_index("a", 0.0, Dof::Rz).unwrap()] = p.a_turns * 1e-6;
    let stretch = model.mesh_directions[0].1.dot(&q);
    assert!(
        rel(stretch, 1e-6 * 0.05 * 0.3_f64.cos()) < 1e-12,
        "{stretch}"
    );
}

/// The force of each bearing of `model` on its shaft: −K·(q_shaft − q_other), N, N·m.
fn bearing_forces(s: &Structure, model: &Model, q: &DVector<f64>, on: &str) -> Vector3<f64> {
    let mut f = Vector3::zeros();
    for b in s.bearings.iter().filter(|b| b.shaft == on) {
        assert_eq!(b.to, BearingEnd::Ground);
        for (r, row) in b.stiffness.iter().enumerate().take(3) {
            for (c, kv) in row.iter().enumerate() {
                f[r] -= kv * q[model.dof_index(on, b.z_m, Dof::ALL[c]).unwrap()];
            }
        }
    }
    f
}

#[test]
fn helical_axial_force_under_a_static_torque() {
    let (a_turns, beta_b, t) = (1.0, 0.25, 200.0);
    let cb = (0.15 * 0.5_f64.cos(), 0.15 * 0.5_f64.sin());
    let mut s = Structure {
        shafts: vec![
            shaft("a", (0.0, 0.0), 0.0, 0.2, 0.04, steel(), 10),
            shaft("b", cb, 0.0, 0.2, 0.05, steel(), 10),
        ],
        discs: vec![
            disc("ga", "a", 0.1, 2.0, 0.003, 0.002),
            disc("gb", "b", 0.12, 4.0, 0.01, 0.006),
        ],
        bearings: vec![
            bearing("a1", "a", 0.0, [1e8, 1e8, 1e8, 0.0, 0.0, 0.0]),
            bearing("a2", "a", 0.2, [1e8, 1e8, 5e7, 0.0, 0.0, 0.0]),
            bearing("hold", "a", 0.0, [0.0, 0.0, 0.0, 0.0, 0.0, 1e5]),
            bearing("b1", "b", 0.0, [2e8, 2e8, 1e8, 0.0, 0.0, 0.0]),
            bearing("b2", "b", 0.2, [2e8, 2e8, 0.0, 0.0, 0.0, 0.0]),
        ],
        meshes: vec![],
    };
    let link: MeshLink = external_pair(
        &s,
        &pair(
            ("a", 0.1, 0.05),
            ("b", 0.12, 0.08),
            a_turns,
            beta_b,
            Hand::Right,
            5e8,
        ),
    )
    .unwrap();
    s.meshes.push(link.clone());
    let model = s.assemble().unwrap();
    let mut load = DVector::zeros(model.dofs.len());
    load[model.dof_index("b", 0.12, Dof::Rz).unwrap()] = t;
    let q = model.static_displacement(&load).unwrap();
    let force = link.stiffness_n_per_m * model.mesh_directions[0].1.dot(&q);
    let n = Vector3::from(link.normal);
    let transverse = force * beta_b.cos();
    // The torque on b is carried by the mesh's transverse force at the base radius.
    println!(
        "mesh force {force:.3} N (transverse {transverse:.3} N, torque/rbb {:.3} N)",
        t / 0.08
    );
    assert!(rel(transverse.abs(), t / 0.08) < 1e-9);
    for (shaft, mesh_on_shaft) in [("a", -n * force), ("b", n * force)] {
        let f = bearing_forces(&s, &model, &q, shaft);
        let axial = transverse.abs() * beta_b.tan();
        println!("shaft {shaft}: bearings' axial {:.6} N, |transverse|·tan βb {axial:.6} N (rel {:.1e}); radial balance {:.1e} N", f.z, rel(f.z.abs(), axial), (f + mesh_on_shaft).xy().norm());
        assert!(rel(f.z.abs(), axial) < 1e-9);
        assert!(
            (f + mesh_on_shaft).norm() < 1e-9 * force.abs(),
            "bearings balance the mesh force"
        );
    }
}

/// Two gears on short steel hubs (5 mm long, ⌀100 mm), no bearings: the pair of `pair`.
fn hub_pair(bearing_k: Option<f64>) -> Structure {
    hub_pair_damped(bearing_k, 0.0)
}

fn hub_pair_damped(bearing_k: Option<f64>, mesh_damping: f64) -> Structure {
    let mut s = Structure {
        shafts: vec![
            shaft("a", (0.0, 0.0), 0.0, 0.005, 0.1, steel(), 1),
            shaft("b", (0.13, 0.0), 0.0, 0.005, 0.1, steel(), 1),
        ],
        discs: vec![
            disc("ga", "a", 0.0, 5.0, 0.05, 0.03),
            disc("gb", "b", 0.0, 8.0, 0.1, 0.06),
        ],
        bearings: vec![],
        meshes: vec![],
    };
    if let Some(k) = bearing_k {
        s.bearings
            .push(bearing("ba", "a", 0.0, [k, k, k, k, k, 0.0]));
        s.bearings
            .push(bearing("bb", "b", 0.0, [k, k, k, k, k, 0.0]));
    }
    let mut p = pair(
        ("a", 0.0, 0.05),
        ("b", 0.0, 0.07),
        1.0,
        0.3,
        Hand::Right,
        1e7,
    );
    p.damping_n_s_per_m = mesh_damping;
    s.meshes.push(external_pair(&s, &p).unwrap());
    s
}

#[test]
fn torsional_only_model() {
    let (rba, rbb, beta, k) = (0.05, 0.07, 0.3_f64, 1e7);
    let torsional = hub_pair(None).assemble().unwrap().torsional_only();
    assert!(torsional.dofs.iter().all(|d| d.dof == Dof::Rz));
    // The mesh's torsional lever arms: ±rb·cos βb on the gears' twists.
    let v = &torsional.mesh_directions[0].1;
    assert!(
        rel(
            v[torsional.dof_index("a", 0.0, Dof::Rz).unwrap()],
            rba * beta.cos()
        ) < 1e-12
    );
    assert!(
        rel(
            v[torsional.dof_index("b", 0.0, Dof::Rz).unwrap()],
            rbb * beta.cos()
        ) < 1e-12
    );
    let modes = torsional.modes().unwrap();
    assert_eq!(modes[0].frequency_hz, 0.0, "the pair turning together");
    // Rigid gears: ω² = k cos²βb (rba²/Ja + rbb²/Jb), each J with its hub's ρJpL. The hubs'
    // far nodes (ρJpL/2 ≈ 2e-4 kg·m²) ride on GJ/L ≈ 1.6e8 N·m/rad: ω²·J/(GJ/L) ≈ 1e-6.
    let m = steel();
    let hub = m.density_kg_per_m3 * PI * 0.1_f64.powi(4) / 32.0 * 0.005;
    let exact =
        (k * beta.cos().powi(2) * (rba * rba / (0.05 + hub) + rbb * rbb / (0.1 + hub))).sqrt();
    let fe = 2.0 * PI * modes[1].frequency_hz;
    println!(
        "torsional-only: FE {fe:.6} rad/s, rigid gears {exact:.6} rad/s, rel {:.2e}",
        rel(fe, exact)
    );
    assert!(rel(fe, exact) < 1e-5);
    assert!(share(&modes[1], &EnergyLabel::Mesh("mesh".into())) > 0.999);
    assert!(
        modes[0].energy_shares.iter().all(|s| s.1 == 0.0),
        "a rigid-body mode has no strain energy"
    );
    // The 6-DOF model with stiffer and stiffer bearings (all but the twist): its torsional mode
    // (the one nearest) tends to the torsional-only one, the gap ∝ k_mesh/k_bearing (1e-4 at
    // 1e11 N/m, times a geometric factor of order 1).
    let gap = |kb: f64| {
        let modes = hub_pair(Some(kb)).assemble().unwrap().modes().unwrap();
        modes
            .iter()
            .map(|m| rel(2.0 * PI * m.frequency_hz, fe))
            .fold(f64::INFINITY, f64::min)
    };
    let (soft, stiff) = (gap(1e9), gap(1e11));
    println!("6-DOF torsional mode against torsional-only: bearings 1e9 N/m {soft:.2e}, 1e11 N/m {stiff:.2e}");
    assert!(stiff < 3e-4 && stiff < soft / 50.0);
}

#[test]
fn damped_torsional_pair_whirl() {
    // The relative coordinate x = (rba θa + rbb θb) cos βb of rigid gears obeys
    // ẍ + C(c ẋ + k x) = 0, C = cos²βb (rba²/Ja + rbb²/Jb): ζ = c·√(C/k)/2 and the damped
    // frequency ωn·√(1 − ζ²). The hubs add ρJpL to each J and their compliance ≈ 1e-6.
    let (rba, rbb, beta, k, c) = (0.05, 0.07, 0.3_f64, 1e7, 2e3);
    let hub = steel().density_kg_per_m3 * PI * 0.1_f64.powi(4) / 32.0 * 0.005;
    let cc = beta.cos().powi(2) * (rba * rba / (0.05 + hub) + rbb * rbb / (0.1 + hub));
    let (zeta, wn) = (c * (cc / k).sqrt() / 2.0, (k * cc).sqrt());
    let model = hub_pair_damped(None, c)
        .assemble()
        .unwrap()
        .torsional_only();
    let first = &model.whirl(&[("a".into(), 100.0)]).unwrap()[0];
    let w = 2.0 * PI * first.frequency_hz;
    println!(
        "damped pair: ζ {:.8} (exact {zeta:.8}), ωd {w:.6} (exact {:.6}) rad/s",
        first.damping_ratio,
        wn * (1.0 - zeta * zeta).sqrt()
    );
    assert!(
        rel(first.damping_ratio, zeta) < 1e-5 && rel(w, wn * (1.0 - zeta * zeta).sqrt()) < 1e-5
    );
    assert_eq!(first.whirl, gear_structure::Whirl::None);
}
