//! Bad input: each kind gives an error that names the item, the field and the value.

mod common;

use common::*;
use gear_structure::{
    external_pair, BearingEnd, Disc, Error, ExternalPair, GearSeat, Hand, Material, MeshLink,
    Structure,
};
use nalgebra::DVector;

fn base() -> Structure {
    Structure {
        shafts: vec![
            shaft("a", (0.0, 0.0), 0.0, 0.3, 0.04, steel(), 6),
            shaft("b", (0.2, 0.0), 0.0, 0.3, 0.05, steel(), 6),
        ],
        discs: vec![],
        bearings: vec![
            bearing("ba", "a", 0.0, [1e8; 6]),
            bearing("bb", "b", 0.3, [1e8; 6]),
        ],
        meshes: vec![],
    }
}

fn gear_pair(rbb: f64) -> ExternalPair {
    ExternalPair {
        name: "m1".into(),
        a: GearSeat {
            shaft: "a".into(),
            z_m: 0.1,
            base_radius_m: 0.06,
        },
        b: GearSeat {
            shaft: "b".into(),
            z_m: 0.1,
            base_radius_m: rbb,
        },
        a_turns: 1.0,
        helix_angle_base_rad: 0.2,
        hand_a: Hand::Left,
        stiffness_n_per_m: 1e8,
        damping_n_s_per_m: 0.0,
    }
}

/// The error's message, which must name every one of `words`.
fn says(err: Error, words: &[&str]) {
    let text = err.to_string();
    println!("{text}");
    for w in words {
        assert!(text.contains(w), "\"{text}\" does not name {w}");
    }
}

#[test]
fn bad_sections() {
    let mut s = base();
    s.shafts[1].sections[0].outer_diameter_m = -0.05;
    says(
        s.assemble().unwrap_err(),
        &["shaft \"b\" section 0", "outer_diameter_m", "-0.05", "> 0"],
    );
    let mut s = base();
    s.shafts[0].sections[0].inner_diameter_m = 0.04;
    says(
        s.assemble().unwrap_err(),
        &[
            "shaft \"a\" section 0",
            "inner_diameter_m = 0.04",
            "< outer_diameter_m = 0.04",
        ],
    );
    let mut s = base();
    s.shafts[0].sections[0].length_m = f64::NAN;
    says(s.assemble().unwrap_err(), &["length_m = NaN", "finite"]);
    let mut s = base();
    s.shafts[0].sections[0].material = Material {
        shear_modulus_pa: 1e9,
        ..steel()
    };
    says(
        s.assemble().unwrap_err(),
        &["material.shear_modulus_pa = 1000000000", "Poisson"],
    );
    let mut s = base();
    s.shafts[0].max_element_length_m = 0.0;
    says(
        s.assemble().unwrap_err(),
        &["shaft \"a\"", "max_element_length_m = 0"],
    );
}

#[test]
fn bad_references_and_names() {
    let mut s = base();
    s.discs.push(Disc {
        name: "d".into(),
        shaft: "c".into(),
        z_m: 0.1,
        mass_kg: 1.0,
        polar_inertia_kg_m2: 0.0,
        diametral_inertia_kg_m2: 0.0,
        spins: true,
    });
    says(
        s.assemble().unwrap_err(),
        &["disc \"d\"", "no shaft named \"c\"", "\"a\", \"b\""],
    );
    s.discs[0].shaft = "a".into();
    s.discs[0].z_m = 0.35;
    says(
        s.assemble().unwrap_err(),
        &[
            "disc \"d\"",
            "z = 0.35 m",
            "outside shaft \"a\"",
            "0 … 0.3 m",
        ],
    );
    s.discs[0].z_m = 0.1;
    s.discs[0].mass_kg = -1.0;
    says(
        s.assemble().unwrap_err(),
        &["disc \"d\"", "mass_kg = -1", "≥ 0"],
    );
    let mut s = base();
    s.bearings[1].name = "ba".into();
    assert_eq!(s.assemble().unwrap_err(), Error::Duplicate("ba".into()));
    let mut s = base();
    s.bearings[0].to = BearingEnd::Shaft {
        shaft: "b".into(),
        z_m: 1.0,
    };
    says(
        s.assemble().unwrap_err(),
        &["bearing \"ba\"", "z = 1 m", "outside shaft \"b\""],
    );
}

#[test]
fn bad_bearing_matrices() {
    let mut s = base();
    s.bearings[0].stiffness[0][1] = 1e6;
    says(
        s.assemble().unwrap_err(),
        &[
            "bearing \"ba\"",
            "stiffness",
            "symmetric",
            "[0][1] = 1000000",
            "[1][0] = 0",
        ],
    );
    let mut s = base();
    s.bearings[0].stiffness[2][2] = -5.0;
    says(
        s.assemble().unwrap_err(),
        &["bearing \"ba\"", "stiffness = -5", "positive semi-definite"],
    );
    let mut s = base();
    s.bearings[1].damping[3][3] = f64::INFINITY;
    says(
        s.assemble().unwrap_err(),
        &["bearing \"bb\"", "damping = inf", "finite"],
    );
}

#[test]
fn bad_meshes() {
    let s = base();
    // Centre distance 0.2 m, base radii 0.06 + 0.15: the base circles overlap.
    says(
        external_pair(&s, &gear_pair(0.15)).unwrap_err(),
        &[
            "mesh \"m1\"",
            "centre distance (m) = 0.2",
            "> rba + rbb = 0.21",
        ],
    );
    let mut p = gear_pair(0.1);
    p.helix_angle_base_rad = 1.6;
    says(
        external_pair(&s, &p).unwrap_err(),
        &["helix_angle_base_rad = 1.6", "π/2"],
    );
    let mut p = gear_pair(0.1);
    p.a_turns = 0.5;
    says(external_pair(&s, &p).unwrap_err(), &["a_turns = 0.5"]);
    let mut p = gear_pair(0.1);
    p.b.shaft = "x".into();
    says(
        external_pair(&s, &p).unwrap_err(),
        &["mesh \"m1\"", "no shaft named \"x\""],
    );
    let mut s = base();
    let mut link: MeshLink = external_pair(&s, &gear_pair(0.1)).unwrap();
    link.normal = [1.0, 1.0, 0.0];
    s.meshes.push(link);
    says(
        s.assemble().unwrap_err(),
        &["mesh \"m1\"", "normal (its length) = 1.414", "unit vector"],
    );
}

#[test]
fn singular_mass_and_stiffness() {
    // No density, no discs: nothing to accelerate.
    let mut s = base();
    for sh in &mut s.shafts {
        sh.sections[0].material.density_kg_per_m3 = 0.0;
    }
    let err = s.assemble().unwrap().modes().unwrap_err();
    assert!(matches!(err, Error::SingularMass(_)));
    says(err, &["shaft \"a\" node 0 (z = 0 m) Ux", "mass"]);
    // No bearings: the static problem has rigid-body motions free.
    let mut s = base();
    s.bearings.clear();
    let model = s.assemble().unwrap();
    let err = model
        .static_displacement(&DVector::zeros(model.dofs.len()))
        .unwrap_err();
    assert!(matches!(err, Error::SingularStiffness(_)));
    says(err, &["shaft \"a\"", "singular"]);
    let err = model.whirl(&[("c".into(), 10.0)]).unwrap_err();
    says(err, &["no shaft named \"c\""]);
}

#[test]
fn empty_structure_is_empty_not_a_panic() {
    let model = Structure::default().assemble().unwrap();
    assert!(model.dofs.is_empty());
    assert!(model.modes().unwrap().is_empty());
    assert!(model.whirl(&[]).unwrap().is_empty());
    let held = base().assemble().unwrap().restricted(|_| false);
    assert!(held.modes().unwrap().is_empty());
}
