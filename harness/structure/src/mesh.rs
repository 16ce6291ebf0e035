//! An external gear pair's mesh link from its geometry: where the line of action runs between
//! the two shafts' axes and how the helix tilts its normal.

use serde::{Deserialize, Serialize};

use crate::check;
use crate::{Error, MeshLink, Structure};

/// The hand of a helical gear (its mate has the other hand).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Hand {
    Left,
    Right,
}

/// A gear seated on a shaft at axial position `z_m`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearSeat {
    pub shaft: String,
    /// m, within the shaft.
    pub z_m: f64,
    /// Base circle radius, m, > 0.
    pub base_radius_m: f64,
}

/// An external pair: gear `a` drives gear `b`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExternalPair {
    pub name: String,
    pub a: GearSeat,
    pub b: GearSeat,
    /// The sense in which `a` turns when driving: +1 counter-clockwise about +z, −1 clockwise.
    pub a_turns: f64,
    /// Base helix angle βb, rad, 0 ≤ βb < π/2 (0: spur).
    pub helix_angle_base_rad: f64,
    /// Hand of gear `a` (ignored for spur).
    pub hand_a: Hand,
    /// Mean mesh stiffness along the normal line of action, N/m.
    pub stiffness_n_per_m: f64,
    /// Mesh damping along the normal line of action, N·s/m.
    pub damping_n_s_per_m: f64,
}

/// The mesh link of `pair` on `structure`'s shafts: the transverse line of action is the
/// common internal tangent of the two base circles on the side where `a`'s driving flank
/// turning in the sense `a_turns` pushes `b` (the operating pressure angle follows from the
/// shafts' centre distance, cos αwt = (rba + rbb)/a′); the contact point is the operating
/// pitch point at the seats' mean z; the normal is cos βb·(transverse direction) ± sin βb·ẑ
/// with the sign of the hand. The stretch is positive when the teeth are compressed: a
/// positive mesh force turns `b` opposite to `a` and resists `a`'s turning.
///
/// Signs, with e the unit vector from a's axis to b's, e⊥ = ẑ × e, s = `a_turns`:
/// - transverse direction t = sin αwt·e + s·cos αwt·e⊥. Its moment arm about a's axis,
///   ((P − Ca) × t)·ẑ = rwa·s·cos αwt = s·rba, so the force −F·t on a resists its turning s
///   and F·t turns b the other way; the component along e separates the gears, which picks
///   the one of the two internal tangents that a driving flank loads.
/// - helix: the tooth normal lies in the plane tangent to the base cylinder, perpendicular to
///   the base helix, whose tangent is sin βb·τ + cos βb·ẑ (τ = ẑ × radius, counter-clockwise,
///   for a right hand) with t = s·τ on a; so n = cos βb·t − s·h·sin βb·ẑ, h = +1 for a right
///   hand of a, −1 for left (a right-hand driver turning counter-clockwise is pushed to +z:
///   the right-hand rule of helical thrust).
/// - check: θ_a = ε·s·ẑ alone gives stretch n·(θ_a × (P − Na)) = ε·rba·cos βb > 0.
pub fn external_pair(structure: &Structure, pair: &ExternalPair) -> Result<MeshLink, Error> {
    let item = format!("mesh \"{}\"", pair.name);
    let sa = check::shaft(structure, &item, &pair.a.shaft)?;
    let sb = check::shaft(structure, &item, &pair.b.shaft)?;
    check::on_shaft(&item, sa, pair.a.z_m)?;
    check::on_shaft(&item, sb, pair.b.z_m)?;
    check::positive(&item, "a.base_radius_m", pair.a.base_radius_m)?;
    check::positive(&item, "b.base_radius_m", pair.b.base_radius_m)?;
    check::non_negative(&item, "stiffness_n_per_m", pair.stiffness_n_per_m)?;
    check::non_negative(&item, "damping_n_s_per_m", pair.damping_n_s_per_m)?;
    let value = |field, v, allowed: &str| Error::Value {
        item: item.clone(),
        field,
        value: v,
        allowed: allowed.into(),
    };
    if pair.a_turns != 1.0 && pair.a_turns != -1.0 {
        return Err(value(
            "a_turns",
            pair.a_turns,
            "+1 (counter-clockwise about +z) or −1",
        ));
    }
    let beta = pair.helix_angle_base_rad;
    if !(beta.is_finite() && (0.0..std::f64::consts::FRAC_PI_2).contains(&beta)) {
        return Err(value("helix_angle_base_rad", beta, "0 ≤ βb < π/2 rad"));
    }
    let (rba, rbb) = (pair.a.base_radius_m, pair.b.base_radius_m);
    let (dx, dy) = (sb.x_m - sa.x_m, sb.y_m - sa.y_m);
    let centre = dx.hypot(dy);
    if centre <= rba + rbb {
        let allowed = format!(
            "> rba + rbb = {} m (the shafts' axes' distance must exceed the base radii's sum)",
            rba + rbb
        );
        return Err(value("centre distance (m)", centre, &allowed));
    }
    let s = pair.a_turns;
    let cos_a = (rba + rbb) / centre;
    let sin_a = (1.0 - cos_a * cos_a).sqrt();
    let (ex, ey) = (dx / centre, dy / centre);
    let (px, py) = (-ey, ex);
    let t = [sin_a * ex + s * cos_a * px, sin_a * ey + s * cos_a * py];
    let hand = match pair.hand_a {
        Hand::Right => 1.0,
        Hand::Left => -1.0,
    };
    let (cb, sbeta) = (beta.cos(), beta.sin());
    let rwa = centre * rba / (rba + rbb);
    Ok(MeshLink {
        name: pair.name.clone(),
        shaft_a: sa.name.clone(),
        z_a_m: pair.a.z_m,
        shaft_b: sb.name.clone(),
        z_b_m: pair.b.z_m,
        point_m: [
            sa.x_m + rwa * ex,
            sa.y_m + rwa * ey,
            0.5 * (pair.a.z_m + pair.b.z_m),
        ],
        normal: [cb * t[0], cb * t[1], -s * hand * sbeta],
        stiffness_n_per_m: pair.stiffness_n_per_m,
        damping_n_s_per_m: pair.damping_n_s_per_m,
    })
}
