//! Every value of a [`Structure`] checked before assembly, each failure a clear [`Error`].

use std::collections::HashSet;

use crate::{Bearing, BearingEnd, Error, MeshLink, Section, Shaft, Structure};

/// Axial positions closer than this are one node, m.
pub(crate) const Z_TOL_M: f64 = 1e-9;

fn value(item: &str, field: &'static str, v: f64, allowed: &str) -> Error {
    Error::Value {
        item: item.into(),
        field,
        value: v,
        allowed: allowed.into(),
    }
}

pub(crate) fn finite(item: &str, field: &'static str, v: f64) -> Result<(), Error> {
    match v.is_finite() {
        true => Ok(()),
        false => Err(value(item, field, v, "a finite number")),
    }
}

pub(crate) fn positive(item: &str, field: &'static str, v: f64) -> Result<(), Error> {
    match v.is_finite() && v > 0.0 {
        true => Ok(()),
        false => Err(value(item, field, v, "finite and > 0")),
    }
}

pub(crate) fn non_negative(item: &str, field: &'static str, v: f64) -> Result<(), Error> {
    match v.is_finite() && v >= 0.0 {
        true => Ok(()),
        false => Err(value(item, field, v, "finite and ≥ 0")),
    }
}

/// The shaft named `name`, or an error naming `item` and the shafts there are.
pub(crate) fn shaft<'a>(s: &'a Structure, item: &str, name: &str) -> Result<&'a Shaft, Error> {
    s.shafts
        .iter()
        .find(|x| x.name == name)
        .ok_or_else(|| Error::UnknownShaft {
            item: item.into(),
            shaft: name.into(),
            known: s
                .shafts
                .iter()
                .map(|x| format!("\"{}\"", x.name))
                .collect::<Vec<_>>()
                .join(", "),
        })
}

/// The shaft's end z, m (its start plus its sections' lengths).
pub(crate) fn shaft_end_m(shaft: &Shaft) -> f64 {
    shaft.z_start_m + shaft.sections.iter().map(|s| s.length_m).sum::<f64>()
}

/// `z_m` on `shaft` (within [`Z_TOL_M`]), or an error naming `item`.
pub(crate) fn on_shaft(item: &str, shaft: &Shaft, z_m: f64) -> Result<(), Error> {
    let (start_m, end_m) = (shaft.z_start_m, shaft_end_m(shaft));
    match z_m.is_finite() && z_m >= start_m - Z_TOL_M && z_m <= end_m + Z_TOL_M {
        true => Ok(()),
        false => Err(Error::OffShaft {
            item: item.into(),
            shaft: shaft.name.clone(),
            z_m,
            start_m,
            end_m,
        }),
    }
}

fn unique<'a>(names: impl Iterator<Item = &'a String>) -> Result<(), Error> {
    let mut seen = HashSet::new();
    for n in names {
        if !seen.insert(n) {
            return Err(Error::Duplicate(n.clone()));
        }
    }
    Ok(())
}

fn section(item: &str, s: &Section) -> Result<(), Error> {
    positive(item, "length_m", s.length_m)?;
    positive(item, "outer_diameter_m", s.outer_diameter_m)?;
    non_negative(item, "inner_diameter_m", s.inner_diameter_m)?;
    if s.inner_diameter_m >= s.outer_diameter_m {
        let allowed = format!("< outer_diameter_m = {} m", s.outer_diameter_m);
        return Err(value(
            item,
            "inner_diameter_m",
            s.inner_diameter_m,
            &allowed,
        ));
    }
    let m = &s.material;
    positive(item, "material.youngs_modulus_pa", m.youngs_modulus_pa)?;
    positive(item, "material.shear_modulus_pa", m.shear_modulus_pa)?;
    non_negative(item, "material.density_kg_per_m3", m.density_kg_per_m3)?;
    // Poisson's ratio ν = E/(2G) − 1 ≤ 0.5 for an isotropic solid.
    if m.youngs_modulus_pa > 3.0 * m.shear_modulus_pa {
        let allowed = format!(
            "≥ E/3 = {} Pa (Poisson's ratio E/(2G) − 1 ≤ 0.5)",
            m.youngs_modulus_pa / 3.0
        );
        return Err(value(
            item,
            "material.shear_modulus_pa",
            m.shear_modulus_pa,
            &allowed,
        ));
    }
    Ok(())
}

fn shaft_values(s: &Shaft) -> Result<(), Error> {
    let item = format!("shaft \"{}\"", s.name);
    finite(&item, "x_m", s.x_m)?;
    finite(&item, "y_m", s.y_m)?;
    finite(&item, "z_start_m", s.z_start_m)?;
    positive(&item, "max_element_length_m", s.max_element_length_m)?;
    if s.sections.is_empty() {
        return Err(value(&item, "sections", 0.0, "at least one section"));
    }
    for (i, sec) in s.sections.iter().enumerate() {
        section(&format!("shaft \"{}\" section {i}", s.name), sec)?;
    }
    Ok(())
}

/// A symmetric, positive semi-definite 6×6 of finite entries.
fn bearing_matrix(item: &str, field: &'static str, m: &[[f64; 6]; 6]) -> Result<(), Error> {
    let scale = m.iter().flatten().fold(0.0_f64, |a, v| a.max(v.abs()));
    m.iter()
        .flatten()
        .try_for_each(|&v| finite(item, field, v))?;
    for (i, row) in m.iter().enumerate() {
        for (j, &v) in row.iter().enumerate() {
            if (v - m[j][i]).abs() > 1e-12 * scale {
                let allowed = format!(
                    "symmetric: entry [{i}][{j}] = {v} but [{j}][{i}] = {}",
                    m[j][i]
                );
                return Err(value(item, field, v, &allowed));
            }
        }
    }
    let eig = nalgebra::Matrix6::from_fn(|i, j| m[i][j]).symmetric_eigenvalues();
    let least = eig.min();
    if least < -1e-12 * scale {
        return Err(value(
            item,
            field,
            least,
            "positive semi-definite (the value is its least eigenvalue, which must be ≥ 0)",
        ));
    }
    Ok(())
}

fn bearing(s: &Structure, b: &Bearing) -> Result<(), Error> {
    let item = format!("bearing \"{}\"", b.name);
    on_shaft(&item, shaft(s, &item, &b.shaft)?, b.z_m)?;
    if let BearingEnd::Shaft { shaft: other, z_m } = &b.to {
        on_shaft(&item, shaft(s, &item, other)?, *z_m)?;
    }
    bearing_matrix(&item, "stiffness", &b.stiffness)?;
    bearing_matrix(&item, "damping", &b.damping)
}

fn mesh(s: &Structure, m: &MeshLink) -> Result<(), Error> {
    let item = format!("mesh \"{}\"", m.name);
    on_shaft(&item, shaft(s, &item, &m.shaft_a)?, m.z_a_m)?;
    on_shaft(&item, shaft(s, &item, &m.shaft_b)?, m.z_b_m)?;
    for (field, v) in ["point_m[0]", "point_m[1]", "point_m[2]"]
        .into_iter()
        .zip(m.point_m)
    {
        finite(&item, field, v)?;
    }
    for (field, v) in ["normal[0]", "normal[1]", "normal[2]"]
        .into_iter()
        .zip(m.normal)
    {
        finite(&item, field, v)?;
    }
    let norm = m.normal.iter().map(|v| v * v).sum::<f64>().sqrt();
    if (norm - 1.0).abs() > 1e-9 {
        return Err(value(
            &item,
            "normal (its length)",
            norm,
            "a unit vector (length 1 within 1e-9)",
        ));
    }
    non_negative(&item, "stiffness_n_per_m", m.stiffness_n_per_m)?;
    non_negative(&item, "damping_n_s_per_m", m.damping_n_s_per_m)
}

/// Every value of `s` checked.
pub(crate) fn structure(s: &Structure) -> Result<(), Error> {
    unique(s.shafts.iter().map(|x| &x.name))?;
    unique(s.discs.iter().map(|x| &x.name))?;
    unique(s.bearings.iter().map(|x| &x.name))?;
    unique(s.meshes.iter().map(|x| &x.name))?;
    s.shafts.iter().try_for_each(shaft_values)?;
    for d in &s.discs {
        let item = format!("disc \"{}\"", d.name);
        on_shaft(&item, shaft(s, &item, &d.shaft)?, d.z_m)?;
        non_negative(&item, "mass_kg", d.mass_kg)?;
        non_negative(&item, "polar_inertia_kg_m2", d.polar_inertia_kg_m2)?;
        non_negative(&item, "diametral_inertia_kg_m2", d.diametral_inertia_kg_m2)?;
    }
    s.bearings.iter().try_for_each(|b| bearing(s, b))?;
    s.meshes.iter().try_for_each(|m| mesh(s, m))
}
