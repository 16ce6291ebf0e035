//! The Floquet stability map of a case ([`crate::analysis::floquet`]): the largest Floquet
//! multiplier of its linearised train over speed × mesh damping ratio, the unstable speed
//! bands (parametric resonances) at each damping ratio, and the speeds where the mesh
//! frequency is twice and once the mesh mode.

use rayon::prelude::*;
use serde::Serialize;

use crate::analysis::floquet::{Floquet, PeriodicTrain};

use crate::case::LoadedCase;
use crate::Error;

/// One damping ratio's row of the map.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    /// The mesh damping ratio ζ of every point of the row, 1.
    pub damping_ratio: f64,
    /// The multipliers at each speed of the map.
    pub points: Vec<Floquet>,
    /// Contiguous speed ranges where the train is unstable: (from, to) r/min, the grid's
    /// first and last unstable speed, and the largest |μ| in it.
    pub unstable_bands: Vec<Band>,
}

/// An unstable speed band of a row.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Band {
    pub from_rpm: f64,
    pub to_rpm: f64,
    pub max_modulus: f64,
}

/// The map.
#[derive(Debug, Clone, Serialize)]
pub struct Map {
    pub speeds_rpm: Vec<f64>,
    pub rows: Vec<Row>,
    /// The mesh mode fe of the first mesh at the case's own damping, Hz, and the speeds where
    /// its mesh frequency is 2·fe (the principal parametric resonance) and fe, r/min.
    pub mesh_mode_hz: Option<f64>,
    pub twice_mode_rpm: Option<f64>,
    pub mode_rpm: Option<f64>,
    /// The multipliers of the case as given at its operating speed.
    pub operating: Floquet,
}

/// The unstable bands of `points` (in speed order).
fn bands(points: &[Floquet]) -> Vec<Band> {
    let mut out: Vec<Band> = Vec::new();
    let mut open = false;
    for p in points {
        if p.stable() {
            open = false;
            continue;
        }
        match (open, out.last_mut()) {
            (true, Some(b)) => {
                b.to_rpm = p.speed_rpm;
                b.max_modulus = b.max_modulus.max(p.max_modulus);
            }
            _ => out.push(Band {
                from_rpm: p.speed_rpm,
                to_rpm: p.speed_rpm,
                max_modulus: p.max_modulus,
            }),
        }
        open = true;
    }
    out
}

/// The periodic train of `case` (its plan at the operating speed: the linearisation does not
/// depend on the speed, which enters through the mesh frequency only).
pub fn train(case: &LoadedCase) -> Result<(PeriodicTrain, crate::analysis::MeteredPlan), Error> {
    crate::case_run::refuse_structure(case, "the Floquet analysis")?;
    let (plan, _) = crate::plan::case_plan(
        case,
        case.case.operating.pinion_speed_rpm,
        crate::package::GEARMESH.identifier(),
    )?;
    Ok((PeriodicTrain::of(&plan)?, plan))
}

/// The map over `speeds_rpm` of each case of `rows` (ζ, the case with that damping ratio);
/// the mesh mode and the operating point's multipliers from `reference` (the case as given).
pub fn map(
    reference: &LoadedCase,
    rows: &[(f64, LoadedCase)],
    speeds_rpm: &[f64],
) -> Result<Map, Error> {
    let rows = rows
        .iter()
        .map(|(zeta, case)| {
            let (train, _) = train(case)?;
            let points = speeds_rpm
                .par_iter()
                .map(|&rpm| train.at(rpm * std::f64::consts::PI / 30.0))
                .collect::<Result<Vec<_>, Error>>()?;
            Ok(Row {
                damping_ratio: *zeta,
                unstable_bands: bands(&points),
                points,
            })
        })
        .collect::<Result<Vec<_>, Error>>()?;
    let (reference_train, plan) = train(reference)?;
    let operating = reference_train
        .at(reference.case.operating.pinion_speed_rpm * std::f64::consts::PI / 30.0)?;
    let linear = crate::analysis::modal::LinearTrain::of(&plan)?;
    let first = plan.meshes.first();
    let fe = first.and_then(|m| linear.mesh_mode(&m.component).map(|m| m.frequency_hz));
    // fm = z1·n/60 on stage 1, referred to the input speed by the plan's speeds.
    let rpm_per_hz = first.map(|m| {
        let w1 = m.w1_rad_s.abs() * 30.0 / std::f64::consts::PI;
        w1 / m.mesh_frequency_hz
    });
    let at = |multiple: f64| match (fe, rpm_per_hz) {
        (Some(f), Some(r)) => Some(multiple * f * r),
        _ => None,
    };
    Ok(Map {
        speeds_rpm: speeds_rpm.to_vec(),
        mesh_mode_hz: fe,
        twice_mode_rpm: at(2.0),
        mode_rpm: at(1.0),
        rows,
        operating,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(rpm: f64, modulus: f64) -> Floquet {
        Floquet {
            speed_rpm: rpm,
            period_s: 1.0,
            moduli: vec![modulus],
            max_modulus: modulus,
            growth_rate_per_s: modulus.ln(),
            steps: 1,
        }
    }

    #[test]
    fn unstable_speeds_are_grouped_into_bands() {
        let pts = [
            point(1.0, 0.9),
            point(2.0, 1.1),
            point(3.0, 1.3),
            point(4.0, 0.8),
            point(5.0, 1.01),
        ];
        let b = bands(&pts);
        assert_eq!(b.len(), 2);
        assert_eq!(
            (b[0].from_rpm, b[0].to_rpm, b[0].max_modulus),
            (2.0, 3.0, 1.3)
        );
        assert_eq!((b[1].from_rpm, b[1].to_rpm), (5.0, 5.0));
    }
}
