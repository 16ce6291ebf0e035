//! `[structure]`: the gearbox as it is built (the multibody-gearbox seed's model): shafts of
//! annular sections as Timoshenko beams, the gears seated on them, rolling bearings, the motor
//! rotor and the load as discs. Absent: the lumped model (torsional shafts, each gear on its
//! own support). Lengths in mm as the pair's geometry; stiffnesses SI.

use gear_structure::Hand;
use serde::{Deserialize, Serialize};

use super::schema::{non_negative, positive, require, Invalid};

/// `[structure]`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StructureSpec {
    /// Where the values come from (shown by `gearkv modes`).
    #[serde(default)]
    pub source: String,
    /// No beam element longer than this, mm.
    pub max_element_length_mm: f64,
    /// Damping ratio of every elastic mode of the structure (the seed's 5 % modal damping),
    /// which then replaces the meshes' and bearings' viscous dampers in the frequency domain;
    /// absent: those dampers, 1.
    #[serde(default)]
    pub modal_damping_ratio: Option<f64>,
    /// The shafts, each along z.
    pub shaft: Vec<ShaftSpec>,
    /// Where each mesh's gears sit, in mesh order (stage 1 = the case's pair, then each
    /// `[[stage]]`).
    pub mesh: Vec<MeshSeats>,
    #[serde(default)]
    pub bearing: Vec<BearingSpec>,
    /// Further rigid discs (couplings, a differential's mass).
    #[serde(default)]
    pub disc: Vec<DiscSpec>,
    /// The motor rotor: its polar inertia is the drivetrain's `motor_inertia_kg_m2`.
    #[serde(default)]
    pub motor: Option<Placement>,
    /// The load (vehicle): its polar inertia is the drivetrain's `load_inertia_kg_m2`.
    #[serde(default)]
    pub load: Option<Placement>,
}

/// `[[structure.shaft]]`: a straight shaft of annular sections end to end, of the case's
/// `[material]`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftSpec {
    pub name: String,
    /// z of its first end, mm.
    #[serde(default)]
    pub z_start_mm: f64,
    pub sections: Vec<SectionSpec>,
}

/// One section of a shaft.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionSpec {
    pub length_mm: f64,
    pub outer_diameter_mm: f64,
    /// 0: solid.
    #[serde(default)]
    pub inner_diameter_mm: f64,
}

/// A place on a shaft.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Seat {
    pub shaft: String,
    pub z_mm: f64,
}

/// `[[structure.mesh]]`: where one mesh's pinion and gear sit and how the shafts are laid out.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshSeats {
    pub pinion: Seat,
    pub gear: Seat,
    /// Direction from the pinion's axis to the gear's in the transverse plane, from +x
    /// counter-clockwise, deg: places the gear's shaft at the working centre distance.
    pub direction_deg: f64,
    /// The pinion's helix hand (the gear has the other; spur: ignored).
    #[serde(default = "right")]
    pub pinion_hand: Hand,
}

fn right() -> Hand {
    Hand::Right
}

/// `[[structure.bearing]]`: a rolling bearing between a shaft and the housing, as linear
/// springs (radial in both directions, axial, tilting) with dampers.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BearingSpec {
    pub name: String,
    pub shaft: String,
    pub z_mm: f64,
    pub radial_n_per_m: f64,
    /// 0: the bearing takes no axial load (a floating bearing).
    #[serde(default)]
    pub axial_n_per_m: f64,
    #[serde(default)]
    pub tilt_nm_per_rad: f64,
    #[serde(default)]
    pub radial_damping_n_s_per_m: f64,
    #[serde(default)]
    pub axial_damping_n_s_per_m: f64,
}

/// `[[structure.disc]]`: a rigid disc on a shaft.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiscSpec {
    pub name: String,
    pub shaft: String,
    pub z_mm: f64,
    pub mass_kg: f64,
    pub polar_inertia_kg_m2: f64,
    pub diametral_inertia_kg_m2: f64,
}

/// The motor rotor's or the load's place, mass and diametral inertia (its polar inertia is
/// the drivetrain's).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Placement {
    pub shaft: String,
    pub z_mm: f64,
    pub mass_kg: f64,
    pub diametral_inertia_kg_m2: f64,
}

impl StructureSpec {
    /// Checks every value and reference; `meshes` is the number of meshes of the case.
    pub(super) fn validate(&self, meshes: usize) -> Result<(), Invalid> {
        let s = "structure";
        positive(
            &format!("{s}.max_element_length_mm"),
            self.max_element_length_mm,
        )?;
        if let Some(z) = self.modal_damping_ratio {
            require(
                &format!("{s}.modal_damping_ratio"),
                z.is_finite() && (0.0..1.0).contains(&z),
                z,
                "must be in [0, 1)",
            )?;
        }
        require(
            &format!("{s}.shaft"),
            !self.shaft.is_empty(),
            "no shaft",
            "at least one [[structure.shaft]]",
        )?;
        for (i, shaft) in self.shaft.iter().enumerate() {
            self.validate_shaft(i, shaft)?;
        }
        require(
            &format!("{s}.mesh"),
            self.mesh.len() == meshes,
            format!("{} [[structure.mesh]] tables", self.mesh.len()),
            &format!("one per mesh of the case ({meshes})"),
        )?;
        for (i, m) in self.mesh.iter().enumerate() {
            let key = format!("{s}.mesh[{}]", i + 1);
            self.seat(&format!("{key}.pinion"), &m.pinion)?;
            self.seat(&format!("{key}.gear"), &m.gear)?;
            require(
                &format!("{key}.gear.shaft"),
                m.gear.shaft != m.pinion.shaft,
                &m.gear.shaft,
                "the gear must sit on another shaft than its pinion",
            )?;
            require(
                &format!("{key}.direction_deg"),
                m.direction_deg.is_finite(),
                m.direction_deg,
                "must be a finite angle",
            )?;
        }
        self.validate_bearings_and_discs()
    }

    fn validate_shaft(&self, i: usize, shaft: &ShaftSpec) -> Result<(), Invalid> {
        let key = format!("structure.shaft[{}]", i + 1);
        require(
            &format!("{key}.name"),
            self.shaft.iter().filter(|x| x.name == shaft.name).count() == 1,
            &shaft.name,
            "shaft names must be unique",
        )?;
        require(
            &format!("{key}.z_start_mm"),
            shaft.z_start_mm.is_finite(),
            shaft.z_start_mm,
            "must be finite",
        )?;
        require(
            &format!("{key}.sections"),
            !shaft.sections.is_empty(),
            "[]",
            "at least one section",
        )?;
        for (j, c) in shaft.sections.iter().enumerate() {
            let k = format!("{key}.sections[{}]", j + 1);
            positive(&format!("{k}.length_mm"), c.length_mm)?;
            positive(&format!("{k}.outer_diameter_mm"), c.outer_diameter_mm)?;
            require(
                &format!("{k}.inner_diameter_mm"),
                c.inner_diameter_mm.is_finite()
                    && c.inner_diameter_mm >= 0.0
                    && c.inner_diameter_mm < c.outer_diameter_mm,
                c.inner_diameter_mm,
                &format!(
                    "must be in [0, {}) mm (the outer diameter)",
                    c.outer_diameter_mm
                ),
            )?;
        }
        Ok(())
    }

    /// A seat's shaft exists and the seat is on it.
    fn seat(&self, key: &str, seat: &Seat) -> Result<(), Invalid> {
        let names: Vec<&str> = self.shaft.iter().map(|s| s.name.as_str()).collect();
        let Some(shaft) = self.shaft.iter().find(|s| s.name == seat.shaft) else {
            return Err((
                format!("{key}.shaft"),
                format!(
                    "\"{}\" is not a shaft of [[structure.shaft]] ({})",
                    seat.shaft,
                    names.join(", ")
                ),
            ));
        };
        let length: f64 = shaft.sections.iter().map(|c| c.length_mm).sum();
        let (a, b) = (shaft.z_start_mm, shaft.z_start_mm + length);
        require(
            &format!("{key}.z_mm"),
            seat.z_mm.is_finite() && seat.z_mm >= a && seat.z_mm <= b,
            seat.z_mm,
            &format!("must be on shaft \"{}\": {a} … {b} mm", shaft.name),
        )
    }

    fn validate_bearings_and_discs(&self) -> Result<(), Invalid> {
        for (i, b) in self.bearing.iter().enumerate() {
            let key = format!("structure.bearing[{}]", i + 1);
            require(
                &format!("{key}.name"),
                self.bearing.iter().filter(|x| x.name == b.name).count() == 1,
                &b.name,
                "bearing names must be unique",
            )?;
            self.seat(
                &key,
                &Seat {
                    shaft: b.shaft.clone(),
                    z_mm: b.z_mm,
                },
            )?;
            positive(&format!("{key}.radial_n_per_m"), b.radial_n_per_m)?;
            for (field, v) in [
                ("axial_n_per_m", b.axial_n_per_m),
                ("tilt_nm_per_rad", b.tilt_nm_per_rad),
                ("radial_damping_n_s_per_m", b.radial_damping_n_s_per_m),
                ("axial_damping_n_s_per_m", b.axial_damping_n_s_per_m),
            ] {
                non_negative(&format!("{key}.{field}"), v)?;
            }
        }
        for (i, d) in self.disc.iter().enumerate() {
            let key = format!("structure.disc[{}]", i + 1);
            self.seat(
                &key,
                &Seat {
                    shaft: d.shaft.clone(),
                    z_mm: d.z_mm,
                },
            )?;
            for (field, v) in [
                ("mass_kg", d.mass_kg),
                ("polar_inertia_kg_m2", d.polar_inertia_kg_m2),
                ("diametral_inertia_kg_m2", d.diametral_inertia_kg_m2),
            ] {
                non_negative(&format!("{key}.{field}"), v)?;
            }
        }
        for (name, p) in [("motor", &self.motor), ("load", &self.load)] {
            if let Some(p) = p {
                let key = format!("structure.{name}");
                self.seat(
                    &key,
                    &Seat {
                        shaft: p.shaft.clone(),
                        z_mm: p.z_mm,
                    },
                )?;
                non_negative(&format!("{key}.mass_kg"), p.mass_kg)?;
                non_negative(
                    &format!("{key}.diametral_inertia_kg_m2"),
                    p.diametral_inertia_kg_m2,
                )?;
            }
        }
        Ok(())
    }
}
