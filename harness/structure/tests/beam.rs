//! The beam element against closed forms: pinned–pinned and free–free Timoshenko and
//! Euler–Bernoulli bending, torsion and axial bars, and the two bending planes' signs.

mod common;

use common::*;
use gear_structure::{Dof, EnergyLabel, Model, Structure};
use nalgebra::{DVector, Matrix4};

/// A single steel shaft of `elements` elements, nothing else.
fn beam(length_m: f64, od_m: f64, elements: usize) -> Model {
    let s = Structure {
        shafts: vec![shaft(
            "s",
            (0.0, 0.0),
            0.0,
            length_m,
            od_m,
            steel(),
            elements,
        )],
        ..Default::default()
    };
    s.assemble().expect("valid")
}

/// (A, I) of a solid circle, m², m⁴.
fn area_inertia(d: f64) -> (f64, f64) {
    (PI * d * d / 4.0, PI * d.powi(4) / 64.0)
}

/// The lowest root ω (rad/s) of the simply supported Timoshenko beam's frequency equation
/// EI α⁴ − ρA ω² − (ρI + EIρ/(κG)) α² ω² + (ρ²I/(κG)) ω⁴ = 0, α = nπ/L.
fn timoshenko_pinned(n: usize, l: f64, d: f64) -> f64 {
    let m = steel();
    let (area, i) = area_inertia(d);
    let (e, rho, kg) = (
        m.youngs_modulus_pa,
        m.density_kg_per_m3,
        kappa_solid(&m) * m.shear_modulus_pa,
    );
    let alpha = n as f64 * PI / l;
    let qa = rho * rho * i / kg;
    let qb = rho * area + (rho * i + e * i * rho / kg) * alpha * alpha;
    let qc = e * i * alpha.powi(4);
    // The smaller root of qa x² − qb x + qc = 0 in the cancellation-free form.
    (2.0 * qc / (qb + (qb * qb - 4.0 * qa * qc).sqrt())).sqrt()
}

/// The first three elastic bending frequencies (rad/s) in the xz plane (ux, θy) of the steel
/// beam (`length_m`, `od_m`) in `elements` elements, `pinned` (ux held at both ends) or free.
fn bending_fe(length_m: f64, od_m: f64, elements: usize, pinned: bool) -> Vec<f64> {
    let end = |z: f64| z < 1e-9 || z > length_m - 1e-9;
    let one_plane = beam(length_m, od_m, elements)
        .restricted(|x| x.dof == Dof::Ry || (x.dof == Dof::Ux && !(pinned && end(x.z_m))));
    elastic_rad_s(&one_plane.modes().unwrap())[..3].to_vec()
}

/// `fe(n)` against `exact` for n = 40 and 80 elements and their Richardson extrapolation.
/// Of a thick beam, the elements are shear-dominated (Φ = 12EI/(κGAh²) ≈ 140 at 40), and the
/// interdependent-interpolation element then converges as h² (measured: the error falls 4× per
/// halving, from a few 1e-4 at 40 elements for mode 3); so: the error must fall 3.5–4.5× from
/// 40 to 80 elements, the extrapolation (4f₈₀ − f₄₀)/3 be within 2e-6 (measured ≤ 4.4e-7), and
/// Euler–Bernoulli be off by more than 1e-2.
fn check_thick(what: &str, fe: impl Fn(usize) -> Vec<f64>, exact: &[f64], euler: &[f64]) {
    let (coarse, fine) = (fe(40), fe(80));
    for n in 0..3 {
        let extrapolated = (4.0 * fine[n] - coarse[n]) / 3.0;
        let (e80, ex) = (rel(fine[n], exact[n]), rel(extrapolated, exact[n]));
        println!(
            "{what} n={}: exact {:.3} rad/s; FE 40 el. {:.2e}, 80 el. {e80:.2e}, extrapolated {ex:.2e}; Euler-Bernoulli off by {:.2e}",
            n + 1,
            exact[n],
            rel(coarse[n], exact[n]),
            rel(euler[n], exact[n])
        );
        let order = rel(coarse[n], exact[n]) / e80;
        assert!(
            (3.5..4.5).contains(&order) && ex < 2e-6,
            "{what} mode {}",
            n + 1
        );
        assert!(rel(euler[n], exact[n]) > 1e-2);
    }
}

#[test]
fn pinned_pinned_thick_timoshenko() {
    let (l, d) = (0.5, 0.1); // L/d = 5: shear and rotary inertia lower the modes by 5–34 %
    let m = steel();
    let (area, i) = area_inertia(d);
    let exact: Vec<f64> = (1..=3).map(|n| timoshenko_pinned(n, l, d)).collect();
    let euler: Vec<f64> = (1..=3)
        .map(|n| {
            (n as f64 * PI / l).powi(2)
                * (m.youngs_modulus_pa * i / (m.density_kg_per_m3 * area)).sqrt()
        })
        .collect();
    check_thick(
        "pinned-pinned",
        |e| bending_fe(l, d, e, true),
        &exact,
        &euler,
    );
}

/// det of the free–free Timoshenko beam's boundary conditions (ψ' = 0, w' − ψ = 0 at both
/// ends) on w = C1 cosh az + C2 sinh az + C3 cos bz + C4 sin bz at ω (rad/s).
fn free_free_det(omega: f64, l: f64, d: f64) -> f64 {
    let m = steel();
    let (area, i) = area_inertia(d);
    let (e, rho, kg) = (
        m.youngs_modulus_pa,
        m.density_kg_per_m3,
        kappa_solid(&m) * m.shear_modulus_pa,
    );
    let w2 = omega * omega;
    // λ² = s: EI s² + (ρI + EIρ/κG) ω² s + (ρ²I ω⁴/κG − ρA ω²) = 0, one root a², one −b².
    let (qa, qb, qc) = (
        e * i,
        (rho * i + e * i * rho / kg) * w2,
        rho * rho * i * w2 * w2 / kg - rho * area * w2,
    );
    let disc = (qb * qb - 4.0 * qa * qc).sqrt();
    let (a, b) = (
        ((-qb + disc) / (2.0 * qa)).sqrt(),
        ((qb + disc) / (2.0 * qa)).sqrt(),
    );
    let c = rho * w2 / kg; // ψ' = w'' + c·w from the shear equation
    let row_moment = |z: f64| {
        [
            (a * a + c) * (a * z).cosh(),
            (a * a + c) * (a * z).sinh(),
            (c - b * b) * (b * z).cos(),
            (c - b * b) * (b * z).sin(),
        ]
    };
    let row_shear = |z: f64| {
        [
            -c / a * (a * z).sinh(),
            -c / a * (a * z).cosh(),
            -c / b * (b * z).sin(),
            c / b * (b * z).cos(),
        ]
    };
    let (r0, r1, r2, r3) = (row_moment(0.0), row_shear(0.0), row_moment(l), row_shear(l));
    Matrix4::from_fn(|r, k| [r0, r1, r2, r3][r][k]).determinant()
}

/// The first `count` roots of the free–free determinant above `from` (rad/s): a scan for sign
/// changes, then bisection.
fn free_free_roots(l: f64, d: f64, from: f64, to: f64, count: usize) -> Vec<f64> {
    let steps = 4000;
    let mut roots = Vec::new();
    let f = |w: f64| free_free_det(w, l, d);
    for k in 0..steps {
        let (mut lo, mut hi) = (
            from + (to - from) * k as f64 / steps as f64,
            from + (to - from) * (k + 1) as f64 / steps as f64,
        );
        if f(lo).signum() == f(hi).signum() {
            continue;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if f(mid).signum() == f(lo).signum() {
                lo = mid
            } else {
                hi = mid
            }
        }
        roots.push(0.5 * (lo + hi));
        if roots.len() == count {
            break;
        }
    }
    roots
}

const FREE_FREE_BETA_L: [f64; 3] = [4.730_040_7, 7.853_204_6, 10.995_607_8];

#[test]
fn free_free_slender_euler_bernoulli() {
    let (l, d) = (1.0, 0.001); // L/d = 1000: shear and rotary inertia ≈ (βL·r/L)² ≈ 1e-5
    let one_plane = beam(l, d, 40).restricted(|x| matches!(x.dof, Dof::Ux | Dof::Ry));
    let modes = one_plane.modes().unwrap();
    assert_eq!(
        modes.iter().filter(|m| m.frequency_hz == 0.0).count(),
        2,
        "translation and tilt"
    );
    let fe = elastic_rad_s(&modes);
    let m = steel();
    let (area, i) = area_inertia(d);
    for (n, bl) in FREE_FREE_BETA_L.iter().enumerate() {
        let exact =
            (bl / l).powi(2) * (m.youngs_modulus_pa * i / (m.density_kg_per_m3 * area)).sqrt();
        let err = rel(fe[n], exact);
        println!(
            "free-free slender n={}: FE {:.5} EB {:.5} rad/s, rel {err:.2e}",
            n + 1,
            fe[n],
            exact
        );
        // βL given to 8 digits (≤ 1e-8 in ω), the Timoshenko effects ≈ (βL)²(r/L)²·3 ≤ 3e-5,
        // 40 elements' discretisation far below.
        assert!(err < 1e-4, "mode {}: {err}", n + 1);
        assert!((share(&modes[n + 2], &EnergyLabel::ShaftBending("s".into())) - 1.0).abs() < 1e-12);
    }
}

#[test]
fn free_free_thick_timoshenko() {
    let (l, d) = (0.5, 0.1);
    let m = steel();
    let (area, i) = area_inertia(d);
    let euler: Vec<f64> = FREE_FREE_BETA_L
        .iter()
        .map(|bl| {
            (bl / l).powi(2) * (m.youngs_modulus_pa * i / (m.density_kg_per_m3 * area)).sqrt()
        })
        .collect();
    let exact = free_free_roots(l, d, 0.3 * euler[0], 1.05 * euler[2], 3);
    assert_eq!(exact.len(), 3);
    check_thick("free-free", |e| bending_fe(l, d, e, false), &exact, &euler);
}

#[test]
fn torsion_and_axial_free_free() {
    let (l, d, elements) = (1.0, 0.05, 100);
    let full = beam(l, d, elements);
    let m = steel();
    for (dof, modulus, label) in [
        (
            Dof::Rz,
            m.shear_modulus_pa,
            EnergyLabel::ShaftTorsion("s".into()),
        ),
        (
            Dof::Uz,
            m.youngs_modulus_pa,
            EnergyLabel::ShaftAxial("s".into()),
        ),
    ] {
        let modes = full.restricted(|x| x.dof == dof).modes().unwrap();
        assert_eq!(modes[0].frequency_hz, 0.0, "{dof:?}: the rigid mode");
        for (n, mode) in modes.iter().enumerate().skip(1).take(3) {
            let c = (modulus / m.density_kg_per_m3).sqrt();
            let (exact, fe) = (c * n as f64 * PI / l, 2.0 * PI * mode.frequency_hz);
            // Linear consistent-mass bars overestimate by (kh)²/24 to leading order, k = nπ/L,
            // h = L/elements: so within twice that of the continuum (≤ 7.4e-4 for n = 3) and
            // above it; and the uniform free–free chain's modes are exactly cos(kz) with
            // ω² = (6c²/h²)(1 − cos kh)/(2 + cos kh): that to rounding (1e-9).
            let (h, kh) = (l / elements as f64, n as f64 * PI / elements as f64);
            let discrete = (6.0 * c * c / (h * h) * (1.0 - kh.cos()) / (2.0 + kh.cos())).sqrt();
            println!("{dof:?} n={n}: FE {fe:.4} exact {exact:.4} rad/s, rel {:.2e} (leading (kh)²/24 = {:.2e}); against the discrete chain {:.1e}", rel(fe, exact), kh * kh / 24.0, rel(fe, discrete));
            assert!(
                fe > exact && rel(fe, exact) < kh * kh / 12.0,
                "{dof:?} mode {n}"
            );
            assert!(rel(fe, discrete) < 1e-9, "{dof:?} mode {n}");
            assert!((share(mode, &label) - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn bending_plane_signs_cantilever() {
    // dux/dz = +θy and duy/dz = −θx: a tip force along +x tilts the tip by +FL²/(2EI) about y,
    // along +y by −FL²/(2EI) about x. The Timoshenko element is exact for a tip load.
    let (l, d, f) = (0.4, 0.02, 100.0);
    let clamped = beam(l, d, 8).restricted(|x| x.node != 0);
    let m = steel();
    let (area, i) = area_inertia(d);
    let ei = m.youngs_modulus_pa * i;
    let deflection =
        f * l.powi(3) / (3.0 * ei) + f * l / (kappa_solid(&m) * m.shear_modulus_pa * area);
    let tilt = f * l * l / (2.0 * ei);
    for (push, along, about, sign) in [
        (Dof::Ux, Dof::Ux, Dof::Ry, 1.0),
        (Dof::Uy, Dof::Uy, Dof::Rx, -1.0),
    ] {
        let mut load = DVector::zeros(clamped.dofs.len());
        load[clamped.dof_index("s", l, push).unwrap()] = f;
        let q = clamped.static_displacement(&load).unwrap();
        let (u, th) = (
            q[clamped.dof_index("s", l, along).unwrap()],
            q[clamped.dof_index("s", l, about).unwrap()],
        );
        println!("tip force along {push:?}: u {u:.6e} (exact {deflection:.6e}), tilt {about:?} {th:.6e} (exact {:.6e})", sign * tilt);
        assert!(rel(u, deflection) < 1e-9 && rel(th, sign * tilt) < 1e-9);
    }
}
