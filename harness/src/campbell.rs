//! The Campbell diagram of a plan: its natural frequencies (the linearised train's, which do
//! not depend on speed in a torsional model) against input speed, with the excitation orders
//! — each mesh's frequency and its harmonics, each shaft's rotation — as lines through the
//! origin, and the speeds where an order meets a mode (the candidates for Kv peaks).

use crate::analysis::MeteredPlan;
use serde::Serialize;

/// An excitation order: frequency = `hz_per_rpm` × input (stage-1 pinion) speed in r/min.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Order {
    pub name: String,
    pub hz_per_rpm: f64,
    /// A mesh order (true) or a shaft's rotation (false).
    pub mesh: bool,
}

/// Where an order meets a natural frequency.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Crossing {
    pub order: String,
    pub mode_hz: f64,
    pub speed_rpm: f64,
}

/// The orders of `plan`: `harmonics` multiples of each mesh's frequency, and the rotation of
/// each gear (once per revolution), all referred to the first mesh's pinion speed.
pub fn orders(plan: &MeteredPlan, harmonics: u32) -> Vec<Order> {
    let Some(input) = plan.meshes.first() else {
        return Vec::new();
    };
    let rpm_in = input.w1_rad_s * 30.0 / std::f64::consts::PI;
    let mut out = Vec::new();
    for m in &plan.meshes {
        for k in 1..=harmonics {
            out.push(Order {
                name: format!("{} {}×fm", m.component, k),
                hz_per_rpm: f64::from(k) * m.mesh_frequency_hz / rpm_in,
                mesh: true,
            });
        }
    }
    let mut shafts: Vec<(String, f64)> = Vec::new();
    for m in &plan.meshes {
        let pinion = m.w1_rad_s / (2.0 * std::f64::consts::PI) / rpm_in;
        for (gear, per_rpm) in [
            ("pinion", pinion),
            ("gear", pinion * f64::from(m.z1) / f64::from(m.z2)),
        ] {
            // A shaft that carries two gears (an intermediate shaft) is one order.
            if !shafts
                .iter()
                .any(|(_, r)| (r - per_rpm).abs() <= 1e-12 * per_rpm)
            {
                shafts.push((format!("{} {gear} 1×", m.component), per_rpm));
            }
        }
    }
    out.extend(shafts.into_iter().map(|(name, hz_per_rpm)| Order {
        name,
        hz_per_rpm,
        mesh: false,
    }));
    out
}

/// The crossings of `orders` with `modes_hz` between `from_rpm` and `to_rpm`, by speed.
pub fn crossings(orders: &[Order], modes_hz: &[f64], from_rpm: f64, to_rpm: f64) -> Vec<Crossing> {
    let mut out: Vec<Crossing> = orders
        .iter()
        .flat_map(|o| {
            modes_hz.iter().map(move |&f| Crossing {
                order: o.name.clone(),
                mode_hz: f,
                speed_rpm: f / o.hz_per_rpm,
            })
        })
        .filter(|c| (from_rpm..=to_rpm).contains(&c.speed_rpm))
        .collect();
    out.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    out
}

/// The speeds of the local maxima of Kv in a sweep `(speed_rpm, kv)` (ascending speeds).
pub fn peaks(sweep: &[(f64, f64)]) -> Vec<(f64, f64)> {
    sweep
        .windows(3)
        .filter(|w| w[1].1 > w[0].1 && w[1].1 >= w[2].1)
        .map(|w| w[1])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rated pair: its mesh order meets the mesh mode (the mode whose strain energy is
    /// mostly in the mesh) at 60·f/z1, where the sweep's resonance peak is.
    #[test]
    fn the_mesh_order_meets_the_mesh_mode_where_fm_equals_it() {
        let case = crate::case::load(None, &[]).unwrap();
        let (plan, _) = crate::plan::case_plan(&case, 54_600.0, "GearMesh").unwrap();
        let train = crate::analysis::modal::LinearTrain::of(&plan).unwrap();
        let modes = train.modes();
        let mesh = train
            .springs
            .iter()
            .position(|s| s.name.ends_with(".mesh"))
            .unwrap();
        let mesh_mode = modes
            .iter()
            .max_by(|a, b| a.strain_energy[mesh].total_cmp(&b.strain_energy[mesh]))
            .unwrap();
        assert!(mesh_mode.strain_energy[mesh] > 0.5, "{mesh_mode:?}");
        for m in &modes {
            assert!((m.strain_energy.iter().sum::<f64>() - 1.0).abs() < 1e-9);
        }
        let o = orders(&plan, 3);
        assert_eq!(o.iter().filter(|o| o.mesh).count(), 3);
        assert_eq!(o.iter().filter(|o| !o.mesh).count(), 2);
        let c = crossings(&o, &[mesh_mode.frequency_hz], 1000.0, 70_000.0);
        let fm1 = c.iter().find(|c| c.order.ends_with(" 1×fm")).unwrap();
        let expected = 60.0 * mesh_mode.frequency_hz / 20.0;
        assert!(
            (fm1.speed_rpm - expected).abs() < 1e-6 * expected,
            "{fm1:?}"
        );
        assert_eq!(
            peaks(&[(1.0, 1.0), (2.0, 3.0), (3.0, 2.0), (4.0, 2.5)]),
            vec![(2.0, 3.0)]
        );
    }
}
