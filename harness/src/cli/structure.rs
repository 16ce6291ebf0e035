//! The structure's side of `gearkv modes` and `gearkv fdsweep` for a case with `[structure]`:
//! the gearbox's modes with each one's strain energy split over each shaft's bending,
//! torsion and axial stretch, each bearing and each mesh, for the full structure (six degrees
//! of freedom per node) and for its torsional-only restriction; and Kv against speed by the
//! frequency domain on both (`crate::analysis::structure::fd_kv`), the multibody-gearbox
//! seed's Figure 10 comparison.

use gear_structure::{Dof, Mode, Model};
use serde::Serialize;

use crate::analysis::structure::{label, Models};
use crate::analysis::MeteredPlan;
use crate::case::LoadedCase;
use crate::Error;

/// A strain-energy share below this is left out of the text, 1.
const SHOWN_SHARE: f64 = 0.01;

/// A mode as JSON gives it: frequency, shares by label, and the shape per shaft node
/// (x, y, z in m, θz in rad; each column scaled so that its largest magnitude over the
/// structure is 1, as the seed draws them).
#[derive(Serialize)]
struct ModeJson {
    frequency_hz: f64,
    energy_shares: Vec<(String, f64)>,
    shape: Vec<NodeShape>,
}

#[derive(Serialize)]
struct NodeShape {
    shaft: String,
    z_m: f64,
    x: f64,
    y: f64,
    axial: f64,
    twist: f64,
}

/// The mode shape per node, each direction normalised over the structure.
fn node_shapes(model: &Model, mode: &Mode) -> Vec<NodeShape> {
    let max = |dof: Dof| {
        model
            .dofs
            .iter()
            .zip(&mode.shape)
            .filter(|(d, _)| d.dof == dof)
            .fold(0.0_f64, |m, (_, x)| m.max(x.abs()))
    };
    let scale: Vec<f64> = Dof::ALL.iter().map(|&d| max(d)).collect();
    let mut nodes: Vec<NodeShape> = Vec::new();
    for (d, x) in model.dofs.iter().zip(&mode.shape) {
        let norm = scale[d.dof as usize];
        let v = if norm > 0.0 { x / norm } else { 0.0 };
        let node = match nodes.last_mut() {
            Some(n) if n.shaft == d.shaft && n.z_m == d.z_m => n,
            _ => {
                nodes.push(NodeShape {
                    shaft: d.shaft.clone(),
                    z_m: d.z_m,
                    x: 0.0,
                    y: 0.0,
                    axial: 0.0,
                    twist: 0.0,
                });
                nodes.last_mut().expect("pushed")
            }
        };
        match d.dof {
            Dof::Ux => node.x = v,
            Dof::Uy => node.y = v,
            Dof::Uz => node.axial = v,
            Dof::Rz => node.twist = v,
            Dof::Rx | Dof::Ry => {}
        }
    }
    nodes
}

/// `gearkv modes` on a structure case; with `shape` = (Hz, SVG path) the 6-DOF mode nearest
/// that frequency drawn first ([`plot_shape`]).
pub(super) fn run_modes(
    case: &LoadedCase,
    plan: &MeteredPlan,
    below_hz: f64,
    json: bool,
    shape: Option<(f64, &std::path::Path)>,
) -> Result<(), Error> {
    let models = Models::of(case, plan)?;
    let mut out = serde_json::Map::new();
    for (name, model) in models.both() {
        let all = model.modes()?;
        if let Some((hz, path)) = shape.filter(|_| name == "6dof") {
            plot_shape(case, &models, &all, hz, path)?;
        }
        let modes: Vec<Mode> = all
            .into_iter()
            .filter(|m| m.frequency_hz <= below_hz)
            .collect();
        if json {
            let list: Vec<ModeJson> = modes
                .iter()
                .map(|m| ModeJson {
                    frequency_hz: m.frequency_hz,
                    energy_shares: m
                        .energy_shares
                        .iter()
                        .map(|(l, e)| (label(l), *e))
                        .collect(),
                    shape: node_shapes(model, m),
                })
                .collect();
            out.insert(
                name.into(),
                serde_json::to_value(list).expect("serializable"),
            );
            continue;
        }
        println!(
            "\n{} modes of {} up to {below_hz:.0} Hz ({} degrees of freedom{}):",
            if name == "6dof" {
                "structure"
            } else {
                "torsional-only"
            },
            case.case.case.name,
            model.dofs.len(),
            if name == "6dof" {
                ", six per node"
            } else {
                ", the twist of each node"
            },
        );
        for (i, m) in modes.iter().enumerate() {
            let text: Vec<String> = m
                .energy_shares
                .iter()
                .filter(|e| e.1 >= SHOWN_SHARE)
                .map(|(l, e)| format!("{} {:.1} %", label(l), 100.0 * e))
                .collect();
            println!(
                "  mode {:>3} {:>10.1} Hz   {}",
                i + 1,
                m.frequency_hz,
                text.join(", ")
            );
        }
    }
    if json {
        super::print_json(&case.case.case.name, serde_json::Value::Object(out));
    }
    Ok(())
}

/// Speeds at which `gearkv campbell --whirl` solves the whirl modes.
pub(super) const WHIRL_SPEEDS: usize = 13;

/// The whirl modes at one input speed.
#[derive(Debug, Serialize)]
pub(super) struct WhirlAt {
    pub speed_rpm: f64,
    pub modes: Vec<gear_structure::WhirlMode>,
}

/// The 6-DOF structure's modes up to `top_hz` (not spinning) and, with `whirl` = (from, to)
/// r/min, its whirl modes up to `top_hz` at [`WHIRL_SPEEDS`] speeds evenly over that range.
pub(super) fn campbell_modes(
    case: &LoadedCase,
    plan: &MeteredPlan,
    top_hz: f64,
    whirl: Option<(f64, f64)>,
) -> Result<(Vec<f64>, Vec<WhirlAt>), Error> {
    let models = Models::of(case, plan)?;
    let all = models.gearbox.model.modes()?;
    let modes = all
        .iter()
        .map(|m| m.frequency_hz)
        .filter(|&f| f > 0.0 && f <= top_hz)
        .collect();
    let whirl = match whirl {
        Some((from, to)) => {
            let rpms: Vec<f64> = (0..WHIRL_SPEEDS)
                .map(|i| from + (to - from) * i as f64 / (WHIRL_SPEEDS - 1) as f64)
                .collect();
            let modes = models.gearbox.whirl_over(&rpms, &all, top_hz)?;
            rpms.into_iter()
                .zip(modes)
                .map(|(speed_rpm, modes)| WhirlAt { speed_rpm, modes })
                .collect()
        }
        None => Vec::new(),
    };
    Ok((modes, whirl))
}

/// One direction of a node's normalised displacement.
type Component = fn(&NodeShape) -> f64;

/// `gearkv modes --shape-at HZ --plot FILE` on a structure case: of the 6-DOF `modes`, the one
/// nearest `hz` drawn as the multibody-gearbox seed draws its modes (Figs. 5–7, 11): x, y, z
/// and θz along each shaft, each direction normalised to its largest magnitude over the
/// structure.
fn plot_shape(
    case: &LoadedCase,
    models: &Models,
    modes: &[Mode],
    hz: f64,
    path: &std::path::Path,
) -> Result<(), Error> {
    use crate::plot::{Series, Style, PALETTE};
    let model = &models.gearbox.model;
    let mode = modes
        .iter()
        .filter(|m| m.frequency_hz > 0.0)
        .min_by(|a, b| {
            (a.frequency_hz - hz)
                .abs()
                .total_cmp(&(b.frequency_hz - hz).abs())
        })
        .ok_or_else(|| Error::Usage("the structure has no elastic mode".into()))?;
    let nodes = node_shapes(model, mode);
    let styles = [Style::Line(2), Style::Dashed(2), Style::LinePoints(2)];
    let mut series = Vec::new();
    let shafts: Vec<&str> = models
        .gearbox
        .structure
        .shafts
        .iter()
        .map(|s| s.name.as_str())
        .collect();
    for (k, shaft) in shafts.iter().enumerate() {
        let along: Vec<&NodeShape> = nodes.iter().filter(|n| n.shaft == *shaft).collect();
        let parts: [(&str, Component); 4] = [
            ("x", |n| n.x),
            ("y", |n| n.y),
            ("z", |n| n.axial),
            ("θz", |n| n.twist),
        ];
        for (c, (name, get)) in parts.iter().enumerate() {
            series.push(Series::new(
                format!("{shaft} {name}"),
                along.iter().map(|n| (n.z_m * 1e3, get(n))).collect(),
                PALETTE[c],
                styles[k % styles.len()],
            ));
        }
    }
    crate::plot::xy_plot(
        path,
        &format!(
            "Mode at {:.1} Hz of {} (each direction normalised over the structure)",
            mode.frequency_hz, case.case.case.name
        ),
        "axial position z (mm)",
        "normalised displacement (1)",
        &series,
    )?;
    super::wrote("the mode shape (SVG)", path);
    Ok(())
}
