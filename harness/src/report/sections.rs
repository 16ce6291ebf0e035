//! The report's sections, each from the gearkv command shown under it.

use std::path::Path;

use serde_json::Value;

use super::{Arg, Ran, Runner, Section};
use crate::case::LoadedCase;
use crate::Error;

/// The report's speed range.
pub struct Range {
    pub from_rpm: f64,
    pub to_rpm: f64,
    pub points: usize,
}

impl Range {
    fn args(&self) -> Vec<Arg> {
        vec![
            "--from".into(),
            self.from_rpm.to_string().into(),
            "--to".into(),
            self.to_rpm.to_string().into(),
        ]
    }
}

/// `[k/n] what` lines on stderr while the sections run.
pub struct Progress {
    steps: usize,
    done: std::cell::Cell<usize>,
}

impl Progress {
    pub fn new(steps: usize) -> Self {
        Progress {
            steps,
            done: 0.into(),
        }
    }
    fn step(&self, what: &str) {
        self.done.set(self.done.get() + 1);
        eprintln!("gearkv report: [{}/{}] {what}", self.done.get(), self.steps);
    }
}

/// The command's JSON document.
fn json(ran: &Ran) -> Result<Value, Error> {
    serde_json::from_str(&ran.stdout).map_err(|e| Error::Report {
        section: ran.section.clone(),
        command: ran.command.clone(),
        message: format!("its output is not the JSON document expected: {e}"),
    })
}

/// The number at `key` of `v` (NaN when absent or not a number).
fn num(v: &Value, key: &str) -> f64 {
    v.get(key).and_then(Value::as_f64).unwrap_or(f64::NAN)
}

/// `x` with `digits` decimals, "—" for a missing value.
fn fixed(x: f64, digits: usize) -> String {
    if x.is_finite() {
        format!("{x:.digits$}")
    } else {
        "—".into()
    }
}

/// The command line and warnings of a section's command.
fn provenance(section: &mut Section, ran: &Ran) {
    for w in &ran.warnings {
        section.warning(w);
    }
    section.command(&ran.command);
}

/// The case: its name, where it was read from, its overrides and its file with the sources
/// every value names.
pub fn case_section(case: &LoadedCase, fmu: Option<&Path>) -> Section {
    let mut s = Section::new("case", "The case and its sources");
    let c = &case.case;
    let mut rows: Vec<(String, String)> = vec![
        ("case".into(), c.case.name.clone()),
        ("read from".into(), case.source.to_string()),
        (
            "operating point".into(),
            match (c.operating.pinion_torque_nm, c.operating.gear_torque_nm) {
                (Some(t), _) => format!(
                    "{} r/min, pinion torque {t} N·m",
                    c.operating.pinion_speed_rpm
                ),
                (None, Some(t)) => format!(
                    "{} r/min, gear torque {t} N·m",
                    c.operating.pinion_speed_rpm
                ),
                (None, None) => format!("{} r/min", c.operating.pinion_speed_rpm),
            },
        ),
        (
            "pair (stage 1)".into(),
            format!(
                "z {}/{}, m {} mm, α {}°, β {}°, b {} mm, ISO 1328 grade {}",
                c.pair.z1,
                c.pair.z2,
                c.pair.module_mm,
                c.pair.pressure_angle_deg,
                c.pair.helix_angle_deg,
                match c.pair.face_width_mm.widths_mm() {
                    [b1, b2] if b1 == b2 => format!("{b1}"),
                    [b1, b2] => format!("{b1}/{b2}"),
                },
                c.material.iso1328_grade
            ),
        ),
        (
            "FMU".into(),
            fmu.map_or("GearMesh.fmu built into gearkv".into(), |p| {
                p.display().to_string()
            }),
        ),
    ];
    if !c.stage.is_empty() {
        rows.push((
            "gear train".into(),
            format!(
                "{} stages after stage 1 (the standards rate stage 1's pair)",
                c.stage.len()
            ),
        ));
    }
    if !case.overrides.is_empty() {
        rows.push(("overrides (--set)".into(), case.overrides.join(", ")));
    }
    s.facts(&rows);
    s.pre(
        &format!(
            "the case file ({} lines; the comments name each value's source)",
            case.text.lines().count()
        ),
        &case.text,
        false,
    );
    s
}

/// Kv at the operating point, per mesh.
pub fn operating_point(runner: &Runner, progress: &Progress) -> Result<(Section, f64), Error> {
    progress.step("Kv at the operating point");
    let ran = runner.run(
        "operating point",
        "kv",
        true,
        &["--json".into(), "--population".into(), "0".into()],
    )?;
    let doc = json(&ran)?;
    let meshes: Vec<&Value> = match doc.get("meshes").and_then(Value::as_array) {
        Some(list) => list.iter().collect(),
        None => vec![&doc],
    };
    let first_kv = meshes.first().map_or(f64::NAN, |m| num(m, "kv"));
    let mut s = Section::new("kv", "Kv at the operating point");
    s.markup(&format!(
        "<p class=\"key\">Kv <b>{}</b> at {} r/min (N = fm/fe = {}){}</p>",
        fixed(first_kv, 4),
        fixed(meshes.first().map_or(f64::NAN, |m| num(m, "speed_rpm")), 0),
        fixed(
            meshes.first().map_or(f64::NAN, |m| num(m, "speed_ratio_n")),
            3
        ),
        if meshes.len() > 1 { ", stage 1" } else { "" }
    ));
    s.text("Kv is the largest mesh force over a steady window of whole pinion revolutions divided by the static mesh force; fe is the mesh mode of the linearised train.");
    let rows: Vec<Vec<String>> = meshes
        .iter()
        .map(|m| {
            vec![
                m.get("mesh")
                    .and_then(Value::as_str)
                    .unwrap_or("")
                    .to_string(),
                fixed(num(m, "speed_rpm"), 1),
                fixed(num(m, "mesh_frequency_hz"), 1),
                fixed(num(m, "natural_frequency_hz"), 1),
                fixed(num(m, "speed_ratio_n"), 3),
                fixed(num(m, "static_force_n"), 2),
                fixed(num(m, "max_force_n"), 2),
                fixed(num(m, "min_force_n"), 2),
                fixed(num(m, "kv"), 4),
                fixed(100.0 * num(m, "contact_loss_fraction"), 3),
                fixed(num(m, "dte_amplitude_m") * 1e6, 3),
                match m.get("steady").and_then(Value::as_bool) {
                    Some(true) => "yes".into(),
                    _ => "NOT REACHED".into(),
                },
            ]
        })
        .collect();
    s.table(
        &[
            "mesh",
            "pinion speed (r/min)",
            "fm (Hz)",
            "fe (Hz)",
            "N = fm/fe",
            "static force (N)",
            "max force (N)",
            "min force (N)",
            "Kv",
            "out of contact (%)",
            "DTE amplitude (µm)",
            "steady",
        ],
        &rows,
        &[0],
    );
    let modes: Vec<String> = doc
        .get("natural_frequencies_hz")
        .and_then(Value::as_array)
        .map(|a| {
            a.iter()
                .filter_map(Value::as_f64)
                .map(|f| fixed(f, 1))
                .collect()
        })
        .unwrap_or_default();
    s.text(&format!(
        "Natural frequencies of the linearised train: {} Hz.",
        modes.join(", ")
    ));
    provenance(&mut s, &ran);
    Ok((s, first_kv))
}

/// The standards' Kv beside the simulated one; Method B's Kv for the histogram's marks.
pub fn standards(
    runner: &Runner,
    progress: &Progress,
    case: &LoadedCase,
    simulated_kv: f64,
) -> Result<(Section, Option<f64>), Error> {
    progress.step("the standards (ISO 6336-1 Methods B and C, AGMA 2001)");
    let ran = runner.run("standards", "rate", false, &["--json".into()])?;
    let doc = json(&ran)?;
    let text = runner.run("standards", "rate", false, &[])?;
    let mut s = Section::new("standards", "Kv by the standards");
    s.text(&format!(
        "The simulated Kv of {} beside the dynamic factors of ISO 6336-1:2006 (Methods B and C) and AGMA 2001-D04 for the same pair, load and grade{}.",
        case.case.case.name,
        if case.case.stage.is_empty() { "" } else { " (stage 1's pair)" }
    ));
    let method = |key: &str| -> (String, String) {
        let m = &doc[key];
        match m.get("status").and_then(Value::as_str) {
            Some("valid") => {
                let kv = m["result"]
                    .get("kv")
                    .and_then(Value::as_f64)
                    .unwrap_or(f64::NAN);
                (fixed(kv, 4), "valid".into())
            }
            _ => (
                "—".into(),
                m.get("reason")
                    .and_then(Value::as_str)
                    .unwrap_or("not valid")
                    .to_string(),
            ),
        }
    };
    let (b, b_note) = method("method_b");
    let (c, c_note) = method("method_c");
    let (agma, agma_note) = method("agma");
    let summary = &doc["summary"];
    let b_note = match summary.get("method_b_range").and_then(Value::as_str) {
        Some(range) if b_note == "valid" => format!(
            "valid; N = n1/nE1 = {} ({range} range; nE1 = {} r/min, ISO's reduced mass and cγα)",
            fixed(num(summary, "resonance_ratio"), 4),
            fixed(num(&doc, "iso_resonance_speed_rpm"), 0)
        ),
        _ => b_note,
    };
    s.table(
        &["method", "Kv", "note"],
        &[
            vec![
                "GearMesh (simulated)".into(),
                fixed(simulated_kv, 4),
                "time-marched, this case's teeth".into(),
            ],
            vec!["ISO 6336-1 Method B".into(), b, b_note],
            vec!["ISO 6336-1 Method C".into(), c, c_note],
            vec!["AGMA 2001-D04".into(), agma, agma_note],
        ],
        &[0, 2],
    );
    s.pre(
        "the full rating (geometry, tolerances, stiffness, each method's terms)",
        &text.stdout,
        false,
    );
    provenance(&mut s, &ran);
    let method_b = summary.get("kv_method_b").and_then(Value::as_f64);
    Ok((s, method_b))
}

/// Kv over the speed range with the standards' curves.
pub fn sweep(runner: &Runner, progress: &Progress, range: &Range) -> Result<Section, Error> {
    progress.step(&format!("the sweep ({} speeds)", range.points));
    let mut args = range.args();
    args.extend([
        "--points".into(),
        range.points.to_string().into(),
        "--out".into(),
        Arg::File("sweep.csv"),
        "--plot".into(),
        Arg::File("sweep.svg"),
        "--json".into(),
    ]);
    let ran = runner.run("sweep", "sweep", true, &args)?;
    let doc = json(&ran)?;
    let mut s = Section::new("sweep", "Kv against speed");
    let points: Vec<&Value> = doc
        .get("points")
        .and_then(Value::as_array)
        .map(|a| a.iter().collect())
        .unwrap_or_default();
    if let Some(peak) = points
        .iter()
        .max_by(|a, b| num(a, "kv").total_cmp(&num(b, "kv")))
    {
        s.text(&format!(
            "Highest Kv of the sweep {} at {} r/min (N = {}), of {} speeds from {} to {} r/min, each started afresh.",
            fixed(num(peak, "kv"), 4),
            fixed(num(peak, "speed_rpm"), 0),
            fixed(num(peak, "speed_ratio_n"), 3),
            points.len(),
            fixed(range.from_rpm, 0),
            fixed(range.to_rpm, 0)
        ));
    }
    s.figure(
        &runner.read("sweep.svg")?,
        "Kv against pinion speed: the simulation, and ISO 6336-1 Methods B, C and AGMA 2001 where they are valid.",
    );
    let rows: Vec<Vec<String>> = points
        .iter()
        .map(|p| {
            vec![
                fixed(num(p, "speed_rpm"), 0),
                fixed(num(p, "speed_ratio_n"), 3),
                fixed(num(p, "kv"), 4),
                fixed(num(p, "max_force_n"), 1),
                fixed(num(p, "min_force_n"), 1),
                fixed(100.0 * num(p, "contact_loss_fraction"), 2),
                if p.get("steady").and_then(Value::as_bool) == Some(true) {
                    "yes".into()
                } else {
                    "no".into()
                },
            ]
        })
        .collect();
    s.folded_table(
        "the sweep's table",
        &[
            "speed (r/min)",
            "N",
            "Kv",
            "max force (N)",
            "min force (N)",
            "out of contact (%)",
            "steady",
        ],
        &rows,
        &[],
    );
    provenance(&mut s, &ran);
    Ok(s)
}

/// The natural modes with the share of strain energy in each mesh and shaft.
pub fn modes(runner: &Runner, progress: &Progress) -> Result<Section, Error> {
    progress.step("the natural modes");
    let ran = runner.run("modes", "modes", true, &["--json".into()])?;
    let doc = json(&ran)?;
    let springs: Vec<String> = doc
        .get("springs")
        .and_then(Value::as_array)
        .map(|a| {
            a.iter()
                .map(|s| s["name"].as_str().unwrap_or("").to_string())
                .collect()
        })
        .unwrap_or_default();
    let mut s = Section::new("modes", "Natural modes and where their energy is");
    s.text("The linearised train (mean mesh stiffnesses, prescribed motions held): each mode's frequency and the share of its strain energy in each mesh and shaft (1 % and more), so that a Kv peak can be traced to what vibrates.");
    let rows: Vec<Vec<String>> = doc
        .get("modes")
        .and_then(Value::as_array)
        .map(|modes| {
            modes
                .iter()
                .enumerate()
                .map(|(i, m)| {
                    let mut shares: Vec<(usize, f64)> = m["strain_energy"]
                        .as_array()
                        .map(|e| {
                            e.iter()
                                .map(|x| x.as_f64().unwrap_or(0.0))
                                .enumerate()
                                .collect()
                        })
                        .unwrap_or_default();
                    shares.sort_by(|a, b| b.1.total_cmp(&a.1));
                    let text: Vec<String> = shares
                        .iter()
                        .filter(|e| e.1 >= 0.01)
                        .map(|(k, e)| {
                            format!(
                                "{} {:.1} %",
                                springs.get(*k).map_or("?", String::as_str),
                                100.0 * e
                            )
                        })
                        .collect();
                    vec![
                        (i + 1).to_string(),
                        fixed(num(m, "frequency_hz"), 1),
                        text.join(", "),
                    ]
                })
                .collect()
        })
        .unwrap_or_default();
    s.table(&["mode", "frequency (Hz)", "strain energy"], &rows, &[2]);
    let settle = num(&doc, "settling_time_s");
    if settle.is_finite() {
        s.text(&format!(
            "A steady verdict waits {} s (time constants of the slowest decaying mode below the mesh frequency).",
            fixed(settle, 4)
        ));
    }
    provenance(&mut s, &ran);
    Ok(s)
}

/// The Campbell diagram with the sweep's Kv peaks.
pub fn campbell(runner: &Runner, progress: &Progress, range: &Range) -> Result<Section, Error> {
    progress.step("the Campbell diagram");
    let mut args = range.args();
    args.extend([
        "--kv".into(),
        Arg::File("sweep.csv"),
        "--plot".into(),
        Arg::File("campbell.svg"),
        "--json".into(),
    ]);
    let ran = runner.run("Campbell diagram", "campbell", true, &args)?;
    let doc = json(&ran)?;
    let mut s = Section::new("campbell", "Campbell diagram");
    s.figure(
        &runner.read("campbell.svg")?,
        "Natural frequencies against input speed with the mesh orders (harmonics of the mesh frequency) and the shaft orders; the sweep's Kv peaks marked.",
    );
    let rows: Vec<Vec<String>> = doc
        .get("crossings")
        .and_then(Value::as_array)
        .map(|c| {
            c.iter()
                .map(|x| {
                    vec![
                        fixed(num(x, "speed_rpm"), 0),
                        fixed(num(x, "mode_hz"), 1),
                        x["order"].as_str().unwrap_or("").to_string(),
                    ]
                })
                .collect()
        })
        .unwrap_or_default();
    if rows.is_empty() {
        s.text("No order crosses a natural frequency in this range.");
    } else {
        s.table(&["speed (r/min)", "mode (Hz)", "order"], &rows, &[2]);
    }
    provenance(&mut s, &ran);
    Ok(s)
}

/// Speeds of the stability map per speed of the report's sweep: the map is cheap for a pair
/// (milliseconds a speed) and resolves bands narrower than the sweep's spacing; a train's
/// common period makes it about a second a speed.
const STABILITY_POINTS_PER_SWEEP_POINT: usize = 2;

/// The Floquet stability map: parametric resonances over speed × mesh damping ratio.
pub fn stability(runner: &Runner, progress: &Progress, range: &Range) -> Result<Section, Error> {
    progress.step("the Floquet stability map");
    let mut args = range.args();
    args.extend([
        "--points".into(),
        (STABILITY_POINTS_PER_SWEEP_POINT * range.points)
            .to_string()
            .into(),
        "--plot".into(),
        Arg::File("stability.svg"),
        "--json".into(),
    ]);
    let ran = runner.run("stability map", "stability", false, &args)?;
    let doc = json(&ran)?;
    let mut s = Section::new("stability", "Parametric stability");
    let op = &doc["operating_point"];
    let modulus = num(&op["floquet"], "max_modulus");
    s.text(&format!(
        "Floquet multipliers of the linearised train with each mesh's stiffness varying over its cycle: where the largest |μ| exceeds 1 the mesh is parametrically unstable (principal resonance at fm = 2·fe, {} r/min). At the operating point ({} r/min, ζ {}) the largest |μ| is {}: {}.",
        fixed(num(&doc, "twice_mode_rpm"), 0),
        fixed(num(op, "speed_rpm"), 0),
        num(op, "damping_ratio"),
        fixed(modulus, 4),
        if modulus < 1.0 {
            "stable"
        } else {
            "unstable, a parametric resonance bounded only by the mesh's nonlinearity"
        }
    ));
    s.figure(
        &runner.read("stability.svg")?,
        "Unstable (largest |μ| ≥ 1) and stable points over pinion speed and mesh damping ratio, with the operating point and the speeds of fm = 2·fe and fm = fe.",
    );
    let rows: Vec<Vec<String>> = doc["rows"]
        .as_array()
        .map(|rows| {
            rows.iter()
                .map(|r| {
                    let bands: Vec<String> = r["unstable_bands"]
                        .as_array()
                        .map(|b| {
                            b.iter()
                                .map(|b| {
                                    format!(
                                        "{}–{} (|μ| {})",
                                        fixed(num(b, "from_rpm"), 0),
                                        fixed(num(b, "to_rpm"), 0),
                                        fixed(num(b, "max_modulus"), 4)
                                    )
                                })
                                .collect()
                        })
                        .unwrap_or_default();
                    vec![
                        format!("{}", num(r, "damping_ratio")),
                        if bands.is_empty() {
                            "none".into()
                        } else {
                            bands.join(", ")
                        },
                    ]
                })
                .collect()
        })
        .unwrap_or_default();
    s.table(&["ζ", "unstable speed bands (r/min)"], &rows, &[1]);
    provenance(&mut s, &ran);
    orbit(runner, &mut s)?;
    Ok(s)
}

/// The nonlinear periodic orbit at the operating point by shooting, and its stability (or why
/// shooting does not run on the case: the section then says so and goes on).
fn orbit(runner: &Runner, s: &mut Section) -> Result<(), Error> {
    let args: Vec<Arg> = ["--steady", "shooting", "--json", "--population", "0"]
        .map(Arg::from)
        .to_vec();
    match runner.run("stability map", "kv", true, &args) {
        Ok(ran) => {
            let doc = json(&ran)?;
            let first = doc
                .get("meshes")
                .and_then(|m| m.get(0))
                .unwrap_or(&doc)
                .clone();
            let o = &doc["shooting"];
            let stable = o.get("stable").and_then(Value::as_bool) == Some(true);
            let largest = o["multiplier_moduli"]
                .get(0)
                .and_then(Value::as_f64)
                .unwrap_or(f64::NAN);
            s.text(&format!(
                "The nonlinear periodic orbit at the operating point, by shooting (Newton on the co-simulation's period map, period {} s): Kv {}, its largest Floquet multiplier |μ| {}: {}.",
                fixed(num(o, "period_s"), 6),
                fixed(num(&first, "kv"), 4),
                fixed(largest, 5),
                if stable {
                    "stable, the steady state a time-marched run settles on"
                } else {
                    "unstable: a time-marched run leaves it for another orbit"
                }
            ));
            provenance(s, &ran);
        }
        Err(Error::Report {
            command, message, ..
        }) => {
            s.text(&format!("Shooting does not run on this case: {message}"));
            s.command(&command);
        }
        Err(e) => return Err(e),
    }
    Ok(())
}

/// The mesh stiffness over one mesh cycle.
pub fn stiffness(runner: &Runner, progress: &Progress) -> Result<Section, Error> {
    progress.step("the mesh stiffness");
    let ran = runner.run(
        "mesh stiffness",
        "stiffness",
        false,
        &["--plot".into(), Arg::File("stiffness.svg")],
    )?;
    let mut s = Section::new("stiffness", "Mesh stiffness over one mesh cycle");
    s.figure(
        &runner.read("stiffness.svg")?,
        "Each tooth pair's stiffness, their total, the Fourier series GearMesh.fmu is given, its mean and ISO 6336-1's cγα·b.",
    );
    s.pre("the stiffness summary", &ran.stdout, true);
    provenance(&mut s, &ran);
    Ok(s)
}

/// A time series of the co-simulation and the mesh-force spectrum.
pub fn time_series(runner: &Runner, progress: &Progress) -> Result<Section, Error> {
    progress.step("the time series and spectrum");
    let ran = runner.run(
        "time series",
        "run",
        true,
        &["--plot".into(), Arg::File("run.svg")],
    )?;
    let mut s = Section::new("spectrum", "Time series and mesh-force spectrum");
    s.figure(
        &runner.read("run.svg")?,
        "Mesh force and speeds over the run (dense series as their band per pixel column), and the Hann-windowed amplitude spectrum of the mesh force over its steady part with the mesh harmonics.",
    );
    s.pre("the run's summary", &ran.stdout, true);
    provenance(&mut s, &ran);
    Ok(s)
}

/// What the tolerance study runs.
pub struct StudySpec {
    pub samples: u64,
    pub seed: u64,
    pub rows: u64,
    /// Reference values marked on the histogram, (label, Kv).
    pub marks: Vec<(String, f64)>,
}

/// The Kv histogram of pairs made to the grade, and the Sobol indices of its deviations.
pub fn study(
    runner: &Runner,
    progress: &Progress,
    spec: &StudySpec,
) -> Result<Vec<Section>, Error> {
    progress.step(&format!("the tolerance study ({} pairs)", spec.samples));
    let mut args: Vec<Arg> = vec![
        "--samples".into(),
        spec.samples.to_string().into(),
        "--seed".into(),
        spec.seed.to_string().into(),
        "--plot".into(),
        Arg::File("histogram.svg"),
        "--json".into(),
    ];
    for (label, kv) in &spec.marks {
        args.extend(["--mark".into(), format!("{label}={kv:.4}").into()]);
    }
    let ran = runner.run("tolerance study", "montecarlo", true, &args)?;
    let doc = json(&ran)?;
    let mut hist = Section::new("study", "Kv of pairs made to the grade");
    hist.text(&format!(
        "{} pairs drawn to ISO 1328-1 grade {} (edition {}, process capability Cp {}) by study seed {}, accepted by inspection ({} rejected), each run at the operating speed.",
        doc["samples"].as_u64().unwrap_or(0),
        doc["grade"].as_u64().unwrap_or(0),
        doc["edition"].as_u64().unwrap_or(0),
        fixed(num(&doc, "process_capability_cp"), 2),
        spec.seed,
        doc["rejected"].as_u64().unwrap_or(0)
    ));
    hist.figure(
        &runner.read("histogram.svg")?,
        "Histogram of the pairs' Kv with this case's pair and the standard's figure marked.",
    );
    let rows: Vec<Vec<String>> = doc
        .get("speeds")
        .and_then(Value::as_array)
        .map(|list| {
            list.iter()
                .map(|p| {
                    let band = |key: &str, q: &str| num(&p[key], q);
                    vec![
                        p["mesh"].as_u64().unwrap_or(0).to_string(),
                        fixed(num(p, "speed_rpm"), 0),
                        p["samples"].as_u64().unwrap_or(0).to_string(),
                        fixed(band("kv", "p05"), 4),
                        fixed(band("kv", "median"), 4),
                        fixed(band("kv", "p95"), 4),
                        fixed(band("kv", "median") - band("kv_first_half", "median"), 4),
                    ]
                })
                .collect()
        })
        .unwrap_or_default();
    hist.table(
        &[
            "mesh",
            "speed (r/min)",
            "pairs",
            "Kv 5 %",
            "Kv median",
            "Kv 95 %",
            "Δ median (N/2 → N)",
        ],
        &rows,
        &[],
    );
    provenance(&mut hist, &ran);

    progress.step(&format!("the Sobol indices ({} rows)", spec.rows));
    let ran = runner.run(
        "Sobol indices",
        "sensitivity",
        true,
        &[
            "--rows".into(),
            spec.rows.to_string().into(),
            "--seed".into(),
            spec.seed.to_string().into(),
            "--plot".into(),
            Arg::File("sobol.svg"),
            "--json".into(),
        ],
    )?;
    let doc = json(&ran)?;
    let mut sobol = Section::new("sobol", "Which deviation drives Kv");
    sobol.text(&format!(
        "Sobol indices of Kv at {} r/min to each group of the grade's deviations: the first-order index is the share of Kv's variance a group explains alone, the total index alone and with the others ({} runs of {} rows; Kv mean {}, standard deviation {}). Indices whose 95 % interval is wider than they are are not resolved by this many rows.",
        fixed(num(&doc, "speed_rpm"), 0),
        doc["runs"].as_u64().unwrap_or(0),
        spec.rows,
        fixed(num(&doc, "kv_mean"), 4),
        fixed(num(&doc, "kv_sd"), 4)
    ));
    sobol.figure(
        &runner.read("sobol.svg")?,
        "First-order and total Sobol indices with their 95 % bootstrap intervals.",
    );
    let rows: Vec<Vec<String>> = doc
        .get("groups")
        .and_then(Value::as_array)
        .map(|g| {
            g.iter()
                .map(|x| {
                    vec![
                        x["group"].as_str().unwrap_or("").to_string(),
                        format!(
                            "{} ± {}",
                            fixed(num(x, "first_order"), 3),
                            fixed(num(x, "first_order_ci95"), 3)
                        ),
                        format!(
                            "{} ± {}",
                            fixed(num(x, "total"), 3),
                            fixed(num(x, "total_ci95"), 3)
                        ),
                    ]
                })
                .collect()
        })
        .unwrap_or_default();
    sobol.table(&["group", "first order", "total"], &rows, &[0]);
    provenance(&mut sobol, &ran);
    Ok(vec![hist, sobol])
}
