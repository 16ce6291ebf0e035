//! Rotors: the Jeffcott rotor's lateral frequency and the gyroscopic split of an overhung disc.

mod common;

use common::*;
use gear_structure::{Disc, Material, Structure, Whirl};

fn disc(name: &str, z_m: f64, mass_kg: f64, polar: f64, diametral: f64) -> Disc {
    Disc {
        name: name.into(),
        shaft: "s".into(),
        z_m,
        mass_kg,
        polar_inertia_kg_m2: polar,
        diametral_inertia_kg_m2: diametral,
        spins: true,
    }
}

#[test]
fn jeffcott_rotor() {
    // A steel-stiff shaft of 1 kg/m³ (mass 1.6e-4 kg) with a central 10 kg disc on two bearings
    // of 1e6 N/m: the lateral pair ω² = k_eq/m, 1/k_eq = L³/(48EI) + L/(4κGA) + 1/(2k_b).
    let light = Material {
        density_kg_per_m3: 1.0,
        ..steel()
    };
    let (l, d, m, kb) = (0.5, 0.02, 10.0, 1e6);
    let s = Structure {
        shafts: vec![shaft("s", (0.0, 0.0), 0.0, l, d, light, 4)],
        discs: vec![disc("disc", l / 2.0, m, 0.02, 0.01)],
        // Axial and twist held at one end only (no rigid mode), far above the lateral pair.
        bearings: vec![
            bearing("left", "s", 0.0, [kb, kb, 1e9, 0.0, 0.0, 1e6]),
            bearing("right", "s", l, [kb, kb, 0.0, 0.0, 0.0, 0.0]),
        ],
        meshes: vec![],
    };
    let modes = s.assemble().unwrap().modes().unwrap();
    let (area, i) = (PI * d * d / 4.0, PI * d.powi(4) / 64.0);
    let mat = steel();
    let shaft_flex = l.powi(3) / (48.0 * mat.youngs_modulus_pa * i)
        + l / (4.0 * kappa_solid(&mat) * mat.shear_modulus_pa * area);
    let k_eq = 1.0 / (shaft_flex + 1.0 / (2.0 * kb));
    let exact = (k_eq / m).sqrt();
    let shaft_mass = light.density_kg_per_m3 * area * l;
    for mode in &modes[..2] {
        let err = rel(2.0 * PI * mode.frequency_hz, exact);
        println!("Jeffcott: FE {:.6} rad/s, k_eq/m {exact:.6} rad/s, rel {err:.2e} (shaft/disc mass {:.1e})", 2.0 * PI * mode.frequency_hz, shaft_mass / m);
        // The shaft's mass adds at most its own share m_shaft/m to ω², half that to ω: 1e-5.
        assert!(err < shaft_mass / m, "{err}");
    }
    assert!(modes[2].frequency_hz > 1.5 * modes[1].frequency_hz);
}

/// The first lateral pair (whirl ≠ None) at `speed` rad/s: (lower, upper).
fn first_pair(s: &Structure, speed: f64) -> ((f64, Whirl), (f64, Whirl)) {
    let modes = s.assemble().unwrap().whirl(&[("s".into(), speed)]).unwrap();
    let lateral: Vec<_> = modes.iter().filter(|m| m.whirl != Whirl::None).collect();
    (
        (lateral[0].frequency_hz, lateral[0].whirl),
        (lateral[1].frequency_hz, lateral[1].whirl),
    )
}

/// A disc at the free end of a shaft on two isotropic bearings.
fn overhung() -> Structure {
    let (l, d) = (0.6, 0.03);
    Structure {
        shafts: vec![shaft("s", (0.0, 0.0), 0.0, l, d, steel(), 6)],
        discs: vec![disc("overhung", l, 5.0, 0.1, 0.05)],
        bearings: vec![
            bearing("b1", "s", 0.0, [1e7, 1e7, 1e8, 0.0, 0.0, 1e5]),
            bearing("b2", "s", 0.4, [1e7, 1e7, 0.0, 0.0, 0.0, 0.0]),
        ],
        meshes: vec![],
    }
}

#[test]
fn gyroscopic_split_of_an_overhung_disc() {
    // A disc at the free end of a shaft on two isotropic bearings: its tilt makes the
    // gyroscopic moment stiffen forward whirl and soften backward whirl.
    let s = overhung();
    let ((f0a, _), (f0b, _)) = first_pair(&s, 0.0);
    println!(
        "at rest: {f0a:.6} Hz and {f0b:.6} Hz (rel {:.1e})",
        rel(f0a, f0b)
    );
    assert!(
        rel(f0a, f0b) < 1e-8,
        "an isotropic rotor at rest: a double frequency"
    );
    let (mut backward, mut forward) = (f0a, f0b);
    for speed in [200.0, 400.0, 800.0] {
        let ((fb, wb), (ff, wf)) = first_pair(&s, speed);
        println!("Ω = {speed} rad/s: backward {fb:.4} Hz ({wb:?}), forward {ff:.4} Hz ({wf:?})");
        assert_eq!((wb, wf), (Whirl::Backward, Whirl::Forward));
        assert!(
            fb < backward && ff > forward,
            "backward falls, forward rises with speed"
        );
        (backward, forward) = (fb, ff);
    }
    // An inertia reflected onto the shaft (spins = false) twists with it but has no
    // gyroscopic moment: the pair stays split only by the shaft's own rotary inertia.
    let mut reflected = s.clone();
    reflected.discs[0].spins = false;
    let ((rb, _), (rf, _)) = first_pair(&reflected, 800.0);
    assert!(
        rel(rb, f0a) < 0.05 && rel(rf, f0b) < 0.05,
        "{rb} {rf} against {f0a}"
    );
    assert!(rf - rb < 0.1 * (forward - backward), "{rb} {rf}");
    // Spinning the other way about z: the same frequencies, still backward below forward.
    let ((fb, wb), (ff, wf)) = first_pair(&s, -800.0);
    assert!(rel(fb, backward) < 1e-8 && rel(ff, forward) < 1e-8);
    assert_eq!((wb, wf), (Whirl::Backward, Whirl::Forward));
}

#[test]
fn whirl_on_the_modes_span() {
    // The overhung disc again: on the span of every undamped mode the reduced whirl is the
    // full one; on the modes up to five times the upper frequency of the first forward and
    // backward pair (7 of 42), that pair moves by the modes left out, 2e-4.
    let s = overhung();
    let model = s.assemble().unwrap();
    let modes = model.modes().unwrap();
    let speeds = [("s".to_string(), 800.0)];
    let full = model.whirl(&speeds).unwrap();
    let all = model.whirl_in(&modes, &speeds, None).unwrap();
    assert_eq!(full.len(), all.len());
    for (f, a) in full.iter().zip(&all) {
        assert!(
            rel(f.frequency_hz, a.frequency_hz) < 1e-8,
            "{} vs {}",
            f.frequency_hz,
            a.frequency_hz
        );
        assert_eq!(f.whirl, a.whirl);
    }
    let lateral = |w: &[gear_structure::WhirlMode]| -> Vec<(f64, Whirl)> {
        w.iter()
            .filter(|m| m.whirl != Whirl::None)
            .take(2)
            .map(|m| (m.frequency_hz, m.whirl))
            .collect()
    };
    let first = lateral(&full);
    let low: Vec<_> = modes
        .iter()
        .filter(|m| m.frequency_hz <= 5.0 * first[1].0)
        .cloned()
        .collect();
    assert!(
        low.len() < modes.len() / 4,
        "{} of {} modes kept",
        low.len(),
        modes.len()
    );
    let reduced = lateral(&model.whirl_in(&low, &speeds, None).unwrap());
    for ((f, wf), (r, wr)) in first.iter().zip(&reduced) {
        println!(
            "first pair: full {f:.4} Hz, on {} modes {r:.4} Hz (rel {:.1e})",
            low.len(),
            rel(*f, *r)
        );
        assert_eq!(wf, wr);
        assert!(rel(*f, *r) < 1e-3, "{f} vs {r}");
    }
}

#[test]
fn modal_damping_in_the_whirl() {
    // At rest, modal damping ζ in place of the element dampers keeps the modes apart: each
    // whirl mode is an undamped mode at ωn·√(1 − ζ²) with damping ratio ζ.
    // Radial dampers on the first bearing, which the modal damping replaces.
    let mut s = overhung();
    s.bearings[0].damping[0][0] = 500.0;
    s.bearings[0].damping[1][1] = 500.0;
    let model = s.assemble().unwrap();
    let modes = model.modes().unwrap();
    let low: Vec<_> = modes.iter().take(8).cloned().collect();
    let dampers = model.whirl_in(&low, &[], None).unwrap();
    assert!(dampers.iter().any(|w| w.damping_ratio > 1e-3));
    let zeta = 0.05;
    let whirl = model.whirl_in(&low, &[], Some(zeta)).unwrap();
    let elastic: Vec<_> = low.iter().filter(|m| m.frequency_hz > 0.0).collect();
    assert_eq!(whirl.len(), elastic.len());
    for (w, m) in whirl.iter().zip(&elastic) {
        let damped = m.frequency_hz * (1.0 - zeta * zeta).sqrt();
        assert!(
            rel(w.frequency_hz, damped) < 1e-9,
            "{} vs {damped}",
            w.frequency_hz
        );
        assert!((w.damping_ratio - zeta).abs() < 1e-9, "{}", w.damping_ratio);
    }
    let err = model
        .whirl_in(&low, &[], Some(-0.1))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("modal_damping_ratio") && err.contains("-0.1"),
        "{err}"
    );
}

#[test]
fn unbalance_response_of_a_jeffcott_rotor() {
    // A rigid, massless-ish shaft (E × 1e6, 1 kg/m³) with a central 10 kg disc on two damped
    // bearings k, c: the disc's orbit under a rotating unbalance U at Ω (force UΩ²(x − iy)
    // for spin about +z) is a circle of radius UΩ²/|2k − mΩ² + 2icΩ|.
    let stiff = Material {
        youngs_modulus_pa: steel().youngs_modulus_pa * 1e6,
        shear_modulus_pa: steel().shear_modulus_pa * 1e6,
        density_kg_per_m3: 1.0,
    };
    let (l, m, kb, cb, u) = (0.5, 10.0, 1e6, 400.0, 1e-4);
    let mut left = bearing("left", "s", 0.0, [kb, kb, 1e9, 0.0, 0.0, 1e6]);
    let mut right = bearing("right", "s", l, [kb, kb, 0.0, 0.0, 0.0, 0.0]);
    for b in [&mut left, &mut right] {
        b.damping[0][0] = cb;
        b.damping[1][1] = cb;
    }
    let s = Structure {
        shafts: vec![shaft("s", (0.0, 0.0), 0.0, l, 0.02, stiff, 4)],
        discs: vec![disc("disc", l / 2.0, m, 0.02, 0.01)],
        bearings: vec![left, right],
        meshes: vec![],
    };
    let model = s.assemble().unwrap();
    let modes = model.modes().unwrap();
    let ux = model
        .dof_index("s", l / 2.0, gear_structure::Dof::Ux)
        .unwrap();
    let uy = model
        .dof_index("s", l / 2.0, gear_structure::Dof::Uy)
        .unwrap();
    let critical = (2.0 * kb / m).sqrt();
    for ratio in [0.3, 0.9, 1.0, 1.1, 3.0] {
        let w = ratio * critical;
        let mut f =
            nalgebra::DVector::from_element(model.dofs.len(), nalgebra::Complex::new(0.0, 0.0));
        f[ux] = nalgebra::Complex::new(u * w * w, 0.0);
        f[uy] = nalgebra::Complex::new(0.0, -u * w * w);
        let q = model
            .harmonic_response_in(&modes, &[("s".into(), w)], None, w, &f)
            .unwrap();
        let exact = u * w * w / nalgebra::Complex::new(2.0 * kb - m * w * w, 2.0 * cb * w).norm();
        println!(
            "Ω/ωc {ratio}: |x| {:.6e} m, |y| {:.6e} m, closed form {exact:.6e} m",
            q[ux].norm(),
            q[uy].norm()
        );
        assert!(rel(q[ux].norm(), exact) < 1e-4 && rel(q[uy].norm(), exact) < 1e-4);
        // A forward circle: y lags x by a quarter turn.
        assert!(rel((q[uy] / q[ux]).im, -1.0) < 1e-4);
    }
}
