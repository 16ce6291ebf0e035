//! The Timoshenko beam element of a rotor (Nelson and McVaugh 1976, the form ROSS uses):
//! 2 nodes × 6 degrees of freedom, consistent mass with rotary inertia, bending stiffness with
//! shear deformation in two planes, torsion, axial, and the gyroscopic matrix.
//!
//! Each bending plane is the textbook plane beam on (w1, β1, w2, β2) with β = dw/dz for
//! Euler–Bernoulli (the section rotation for Timoshenko). In the xz plane (ux, θy) β = +θy;
//! in the yz plane (uy, θx) a rotation +θx about +x tilts the axis towards −y, so β = −θx.

use nalgebra::{Matrix4, SMatrix};

use crate::Section;

/// 12×12 element matrix on (node 1: ux uy uz θx θy θz, node 2: …).
pub(crate) type Element = SMatrix<f64, 12, 12>;

/// The matrices of one beam element of section `section` and length `length_m`.
pub(crate) struct BeamElement {
    pub mass: Element,
    pub bending: Element,
    pub torsion: Element,
    pub axial: Element,
    /// Per rad/s of spin, skew-symmetric.
    pub gyroscopic: Element,
}

/// Area A (m²), diametral second moment I (m⁴) and polar moment J = 2I (m⁴) of an annulus.
pub(crate) fn area_inertia(section: &Section) -> (f64, f64, f64) {
    let (o, i) = (section.outer_diameter_m, section.inner_diameter_m);
    let area = std::f64::consts::PI / 4.0 * (o * o - i * i);
    let second = std::f64::consts::PI / 64.0 * (o.powi(4) - i.powi(4));
    (area, second, 2.0 * second)
}

/// Shear coefficient κ of a hollow circular section (Cowper 1966; Hutchinson's value for an
/// annulus is within a percent), ν = E/(2G) − 1, m = di/do.
pub(crate) fn shear_coefficient(section: &Section) -> f64 {
    let nu = section.material.youngs_modulus_pa / (2.0 * section.material.shear_modulus_pa) - 1.0;
    let m = section.inner_diameter_m / section.outer_diameter_m;
    let p = (1.0 + m * m).powi(2);
    6.0 * (1.0 + nu) * p / ((7.0 + 6.0 * nu) * p + (20.0 + 12.0 * nu) * m * m)
}

/// Indices into the 12 element dofs of a bending plane's (w1, β1, w2, β2) and the sign of
/// each (β = +θy in xz, β = −θx in yz).
const XZ: ([usize; 4], [f64; 4]) = ([0, 4, 6, 10], [1.0, 1.0, 1.0, 1.0]);
const YZ: ([usize; 4], [f64; 4]) = ([1, 3, 7, 9], [1.0, -1.0, 1.0, -1.0]);

/// Adds Pᵢᵀ·m·Pⱼ (scaled by `factor`) to `out`, Pᵢ, Pⱼ the planes' signed selections.
fn scatter(
    out: &mut Element,
    m: &Matrix4<f64>,
    pi: &([usize; 4], [f64; 4]),
    pj: &([usize; 4], [f64; 4]),
    factor: f64,
) {
    for a in 0..4 {
        for b in 0..4 {
            out[(pi.0[a], pj.0[b])] += factor * pi.1[a] * m[(a, b)] * pj.1[b];
        }
    }
}

/// The plane beam's stiffness, translational mass and rotary mass on (w1, β1, w2, β2).
#[rustfmt::skip]
fn plane(section: &Section, l: f64) -> (Matrix4<f64>, Matrix4<f64>, Matrix4<f64>) {
    let (area, inertia, _) = area_inertia(section);
    let mat = section.material;
    let ei = mat.youngs_modulus_pa * inertia;
    let phi = 12.0 * ei / (shear_coefficient(section) * mat.shear_modulus_pa * area * l * l);
    let d = 1.0 + phi;
    let k = ei / (d * l.powi(3));
    let stiffness = Matrix4::new(
        12.0, 6.0 * l, -12.0, 6.0 * l,
        6.0 * l, (4.0 + phi) * l * l, -6.0 * l, (2.0 - phi) * l * l,
        -12.0, -6.0 * l, 12.0, -6.0 * l,
        6.0 * l, (2.0 - phi) * l * l, -6.0 * l, (4.0 + phi) * l * l,
    ) * k;
    let p2 = phi * phi;
    let (a, b, c) = (312.0 + 588.0 * phi + 280.0 * p2, (44.0 + 77.0 * phi + 35.0 * p2) * l, 108.0 + 252.0 * phi + 140.0 * p2);
    let (dd, e, f) = ((26.0 + 63.0 * phi + 35.0 * p2) * l, (8.0 + 14.0 * phi + 7.0 * p2) * l * l, (6.0 + 14.0 * phi + 7.0 * p2) * l * l);
    let translational = Matrix4::new(
        a, b, c, -dd,
        b, e, dd, -f,
        c, dd, a, -b,
        -dd, -f, -b, e,
    ) * (mat.density_kg_per_m3 * area * l / (840.0 * d * d));
    let (g, h, i) = ((3.0 - 15.0 * phi) * l, (4.0 + 5.0 * phi + 10.0 * p2) * l * l, (-1.0 - 5.0 * phi + 5.0 * p2) * l * l);
    let rotary = Matrix4::new(
        36.0, g, -36.0, g,
        g, h, -g, i,
        -36.0, -g, 36.0, -g,
        g, i, -g, h,
    ) * (mat.density_kg_per_m3 * inertia / (30.0 * l * d * d));
    (stiffness, translational, rotary)
}

/// A two-node bar pattern on dof `dof` of both nodes: `diag` on the diagonal, `off` between.
fn bar(dof: usize, diag: f64, off: f64) -> Element {
    let (i, j) = (dof, dof + 6);
    let mut m = Element::zeros();
    m[(i, i)] = diag;
    m[(j, j)] = diag;
    m[(i, j)] = off;
    m[(j, i)] = off;
    m
}

pub(crate) fn timoshenko(section: &Section, length_m: f64) -> BeamElement {
    let (stiff, trans, rot) = plane(section, length_m);
    let mut e = BeamElement {
        mass: Element::zeros(),
        bending: Element::zeros(),
        torsion: Element::zeros(),
        axial: Element::zeros(),
        gyroscopic: Element::zeros(),
    };
    for p in [&XZ, &YZ] {
        scatter(&mut e.bending, &stiff, p, p, 1.0);
        scatter(&mut e.mass, &(trans + rot), p, p, 1.0);
    }
    // The spinning section's polar inertia per length is 2ρI: G = 2(P_xzᵀ R P_yz − P_yzᵀ R P_xz),
    // R the rotary mass, so that a tilt rate θ̇y gives the moment +IpΩθ̇y about x, as a disc.
    scatter(&mut e.gyroscopic, &rot, &XZ, &YZ, 2.0);
    scatter(&mut e.gyroscopic, &rot, &YZ, &XZ, -2.0);
    let (area, _, polar) = area_inertia(section);
    let mat = section.material;
    let (axial_kg, twist_kg_m2) = (
        mat.density_kg_per_m3 * length_m * area,
        mat.density_kg_per_m3 * length_m * polar,
    );
    let (ea_l, gj_l) = (
        mat.youngs_modulus_pa * area / length_m,
        mat.shear_modulus_pa * polar / length_m,
    );
    e.axial = bar(2, ea_l, -ea_l);
    e.torsion = bar(5, gj_l, -gj_l);
    e.mass += bar(2, axial_kg / 3.0, axial_kg / 6.0) + bar(5, twist_kg_m2 / 3.0, twist_kg_m2 / 6.0);
    e
}
