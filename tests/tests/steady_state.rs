//! A steady state that is steady: every pinned figure that comes from a time-marched Kv
//! (`kv_at`/`kv_case` points and the sweeps) is rerun with a ten times tighter steady
//! tolerance and twice the settling time (the start transient down by another
//! e^(−SETTLING_TIME_CONSTANTS)), and none may move by more than 0.05 %.
//!
//! The shipped value of each figure is also checked against its stored reference, so that
//! the list below reruns what the other tests pin. Left out: the tolerance studies (100 and
//! 1,000 drawn pairs, `rated_tolerance*.json`, `lumped_law.json`'s medians: each pair is a run
//! like the rated case's, which is here), the directed sweeps' jump (`rated_jump.json`: a
//! branch of a response with contact loss, reached by a ramp, not a start transient) and the
//! run-up cases (`gearkv run` means, no Kv verdict).

use gearkv::analysis::kv_meter::settling;
use gearkv::case::{self, LoadedCase};
use gearkv::kv::{kv_case, KvResult, PointProgress};
use gearmesh_tests::reference::{check, figure};
use gearmesh_tests::{case_path, open_gearmesh, workspace_root};
use rayon::prelude::*;

/// Largest relative move of a figure between the shipped verdict and the converged one, 1.
const ALLOWED_MOVE: f64 = 5e-4;

/// Where a figure is pinned: reference file, figure name.
type Pin = Option<(&'static str, &'static str)>;

/// One rerun: a case file (None: the built-in case) with overrides, and what is run.
struct Job {
    label: &'static str,
    file: Option<&'static str>,
    set: &'static [&'static str],
    run: Run,
}

enum Run {
    /// One point at this input speed; the pins of its meshes, in order.
    Point(f64, &'static [Pin]),
    /// The highest Kv of mesh 1 over these speeds (`gearkv::sweep::parallel`).
    PeakOf(&'static [f64], Pin),
    /// Every point of a sweep of mesh 1 over these speeds.
    Points(&'static [f64]),
}

fn load(file: Option<&str>, set: &[&str], extra: &[String]) -> LoadedCase {
    let mut all: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    all.extend(extra.iter().cloned());
    let path = file.map(case_path);
    case::load(path.as_deref(), &all).unwrap_or_else(|e| panic!("{file:?} {set:?}: {e}"))
}

/// The overrides of the converged rerun of `c` at `speeds`: the tolerance / 10, min_time_s
/// twice the largest settling time (and at least the case's), and room for the windows.
fn converged_sets(fmu: &fmi_import::Fmu, c: &LoadedCase, speeds: &[f64]) -> Vec<String> {
    let sim = &c.case.simulation;
    let settle = speeds
        .iter()
        .map(|&rpm| {
            let (plan, _) = gearkv::case_run::case_plan(fmu, c, rpm).unwrap();
            settling(&plan).unwrap().time_s
        })
        .fold(0.0, f64::max);
    let min_time = sim.min_time_s.max(2.0 * settle);
    vec![
        format!(
            "simulation.steady_tolerance={}",
            sim.steady_tolerance / 10.0
        ),
        format!("simulation.min_time_s={min_time}"),
        format!("simulation.max_time_s={}", min_time + 3.0 * sim.max_time_s),
    ]
}

fn point(fmu: &fmi_import::Fmu, c: &LoadedCase, rpm: f64) -> Vec<KvResult> {
    kv_case(fmu, c, rpm, &mut PointProgress::hidden())
        .unwrap_or_else(|e| panic!("{}: {e}", c.case.case.name))
        .0
}

fn peak(fmu: &fmi_import::Fmu, c: &LoadedCase, speeds: &[f64]) -> KvResult {
    gearkv::sweep::parallel(fmu, c, speeds, &indicatif::ProgressBar::hidden())
        .unwrap_or_else(|e| panic!("{}: {e}", c.case.case.name))
        .into_iter()
        .max_by(|a, b| a.kv.total_cmp(&b.kv))
        .expect("a point")
}

/// The stored value and relative tolerance of a pinned figure.
fn pinned(file: &str, name: &str) -> (f64, f64) {
    let p = workspace_root()
        .join("tests")
        .join("reference")
        .join(format!("{file}.json"));
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
    let f = &doc["figures"][name];
    match (f["value"].as_f64(), f["relative_tolerance"].as_f64()) {
        (Some(v), Some(r)) => (v, r),
        _ => panic!("{}: no figure {name}", p.display()),
    }
}

const RATED: f64 = 54_600.0;
const EV_PEAK_SPEEDS: [f64; 4] = [12_000.0, 14_000.0, 16_000.0, 18_000.0];
/// The rated sweep's speeds (`rated_sweep.json`): N = 0.6 … 2.6 at 27,008 r/min per unit N.
const SWEEP_RPM: [f64; 15] = {
    let n = [
        0.6, 0.8, 0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6,
    ];
    let mut rpm = [0.0; 15];
    let mut i = 0;
    while i < n.len() {
        rpm[i] = n[i] * 27_008.0;
        i += 1;
    }
    rpm
};
const EV_ERRORS: &[&str] = &["te.pitch_sinusoid_um=15", "te.pitch_random_um=5"];
fn jobs() -> Vec<Job> {
    vec![
        Job {
            label: "rated",
            file: None,
            set: &[],
            run: Run::Point(RATED, &[Some(("rated", "kv"))]),
        },
        Job {
            label: "rated, ideal teeth",
            file: None,
            set: &["te.model=none"],
            run: Run::Point(RATED, &[Some(("rated", "kv_ideal_teeth"))]),
        },
        Job {
            label: "rated, worst case",
            file: None,
            set: &["te.model=grade"],
            run: Run::Point(RATED, &[Some(("rated", "kv_worst_case"))]),
        },
        Job {
            label: "rated, ζ 0.03",
            file: None,
            set: &["mesh.damping_ratio=0.03"],
            run: Run::Point(RATED, &[Some(("rated", "kv_damping_0_03"))]),
        },
        Job {
            label: "rated, ζ 0.07",
            file: None,
            set: &["mesh.damping_ratio=0.07"],
            run: Run::Point(RATED, &[Some(("rated", "kv_damping_0_07"))]),
        },
        Job {
            label: "rated, ζ 0.12",
            file: None,
            set: &["mesh.damping_ratio=0.12"],
            run: Run::Point(RATED, &[Some(("rated", "kv_damping_0_12"))]),
        },
        Job {
            label: "rated, te.sample.index = 10",
            file: None,
            set: &["te.sample.index=10"],
            run: Run::Point(RATED, &[None]),
        },
        Job {
            label: "rated sweep (lumped, grade)",
            file: None,
            set: &["mesh.law=lumped", "te.model=grade"],
            run: Run::Points(&SWEEP_RPM),
        },
        Job {
            label: "lumped",
            file: None,
            set: &["mesh.law=\"lumped\""],
            run: Run::Point(RATED, &[Some(("lumped_law", "kv"))]),
        },
        Job {
            label: "lumped, ideal teeth",
            file: None,
            set: &["mesh.law=\"lumped\"", "te.model=\"none\""],
            run: Run::Point(RATED, &[Some(("lumped_law", "kv_ideal_teeth"))]),
        },
        Job {
            label: "lumped, worst case",
            file: None,
            set: &["mesh.law=\"lumped\"", "te.model=\"grade\""],
            run: Run::Point(RATED, &[Some(("lumped_law", "kv_worst_case"))]),
        },
        Job {
            label: "the seed's ADAMS contact (impact law)",
            file: Some("aviation_no3_adams.toml"),
            set: &[],
            run: Run::Point(RATED, &[Some(("adams_impact", "kv_rated"))]),
        },
        Job {
            label: "two-stage demo",
            file: Some("two_stage_demo.toml"),
            set: &[],
            run: Run::Point(
                3000.0,
                &[
                    Some(("two_stage_demo", "mesh1_kv")),
                    Some(("two_stage_demo", "mesh2_kv")),
                ],
            ),
        },
        Job {
            label: "EV gearbox 50 N·m",
            file: Some("ev_gearbox.toml"),
            set: &["operating.pinion_torque_nm=50"],
            run: Run::Point(
                3500.0,
                &[
                    Some(("ev_gearbox", "kv_mesh1_50nm")),
                    Some(("ev_gearbox", "kv_mesh2_50nm")),
                ],
            ),
        },
        Job {
            label: "EV gearbox 160 N·m",
            file: Some("ev_gearbox.toml"),
            set: &["operating.pinion_torque_nm=160"],
            run: Run::Point(
                3500.0,
                &[
                    Some(("ev_gearbox", "kv_mesh1_160nm")),
                    Some(("ev_gearbox", "kv_mesh2_160nm")),
                ],
            ),
        },
        Job {
            label: "EV gearbox torsional",
            file: Some("ev_gearbox.toml"),
            set: &["simulation.lateral_dofs=false"],
            run: Run::Point(
                3500.0,
                &[
                    Some(("ev_gearbox", "kv_mesh1_50nm_torsional")),
                    Some(("ev_gearbox", "kv_mesh2_50nm_torsional")),
                ],
            ),
        },
        Job {
            label: "EV gearbox peak, lateral",
            file: Some("ev_gearbox.toml"),
            set: &[],
            run: Run::PeakOf(
                &EV_PEAK_SPEEDS,
                Some(("ev_gearbox_peaks", "kv_peak_lateral")),
            ),
        },
        Job {
            label: "EV gearbox peak, torsional",
            file: Some("ev_gearbox.toml"),
            set: &["simulation.lateral_dofs=false"],
            run: Run::PeakOf(
                &EV_PEAK_SPEEDS,
                Some(("ev_gearbox_peaks", "kv_peak_torsional")),
            ),
        },
        Job {
            label: "EV gearbox peak, pitch errors",
            file: Some("ev_gearbox.toml"),
            set: EV_ERRORS,
            run: Run::PeakOf(
                &EV_PEAK_SPEEDS,
                Some(("ev_gearbox_peaks", "kv_peak_lateral_pitch_errors")),
            ),
        },
        Job {
            label: "seed 002 torsional",
            file: Some("multibody_55_75.toml"),
            set: &[],
            run: Run::Point(800.0, &[Some(("seed002_lateral", "kv_torsional"))]),
        },
        Job {
            label: "seed 002 lateral",
            file: Some("seed002_lateral.toml"),
            set: &["friction.coefficient=0"],
            run: Run::Point(800.0, &[Some(("seed002_lateral", "kv_lateral"))]),
        },
        Job {
            label: "seed 002 lateral, friction",
            file: Some("seed002_lateral.toml"),
            set: &[],
            run: Run::Point(800.0, &[Some(("seed002_lateral", "kv_lateral_friction"))]),
        },
    ]
}

/// One figure's shipped and converged values.
struct Moved {
    label: String,
    pin: Pin,
    shipped: KvResult,
    converged: KvResult,
}

fn rerun(fmu: &fmi_import::Fmu, job: &Job) -> Vec<Moved> {
    let shipped_case = load(job.file, job.set, &[]);
    let speeds: Vec<f64> = match &job.run {
        Run::Point(rpm, _) => vec![*rpm],
        Run::PeakOf(s, _) | Run::Points(s) => s.to_vec(),
    };
    let tight = converged_sets(fmu, &shipped_case, &speeds);
    let converged_case = load(job.file, job.set, &tight);
    match &job.run {
        Run::Point(rpm, pins) => {
            let (a, b) = (
                point(fmu, &shipped_case, *rpm),
                point(fmu, &converged_case, *rpm),
            );
            pins.iter()
                .enumerate()
                .map(|(m, pin)| Moved {
                    label: format!("{}, mesh {}", job.label, m + 1),
                    pin: *pin,
                    shipped: a[m].clone(),
                    converged: b[m].clone(),
                })
                .collect()
        }
        Run::Points(s) => {
            let sweep = |c: &LoadedCase| {
                gearkv::sweep::parallel(fmu, c, s, &indicatif::ProgressBar::hidden())
                    .unwrap_or_else(|e| panic!("{}: {e}", c.case.case.name))
            };
            let (a, b) = (sweep(&shipped_case), sweep(&converged_case));
            a.into_iter()
                .zip(b)
                .map(|(a, b)| Moved {
                    label: format!("{} at N = {:.3}", job.label, a.speed_ratio_n),
                    pin: None,
                    shipped: a,
                    converged: b,
                })
                .collect()
        }
        Run::PeakOf(s, pin) => vec![Moved {
            label: job.label.to_string(),
            pin: *pin,
            shipped: peak(fmu, &shipped_case, s),
            converged: peak(fmu, &converged_case, s),
        }],
    }
}

#[test]
fn pinned_kv_figures_do_not_move_with_a_ten_times_tighter_steady_tolerance() {
    let fmu = open_gearmesh();
    let moved: Vec<Moved> = jobs().par_iter().flat_map(|j| rerun(&fmu, j)).collect();
    let mut off = Vec::new();
    for m in &moved {
        let (a, b) = (&m.shipped, &m.converged);
        let rel = (a.kv - b.kv) / b.kv;
        println!(
            "{:<36} Kv {:.5} (window from {:.4} s, {:.4} s simulated) converged {:.5} (from {:.4} s): {:+.4} %",
            m.label,
            a.kv,
            a.window_start_s,
            a.simulated_s,
            b.kv,
            b.window_start_s,
            100.0 * rel
        );
        if !(a.steady && b.steady) {
            off.push(format!(
                "{}: no steady verdict (shipped {}, converged {})",
                m.label, a.steady, b.steady
            ));
        }
        if rel.abs() > ALLOWED_MOVE {
            off.push(format!(
                "{}: Kv {} moves to {} ({:+.4} %) with a ten times tighter tolerance",
                m.label,
                a.kv,
                b.kv,
                100.0 * rel
            ));
        }
        if let Some((file, name)) = m.pin {
            let (v, tol) = pinned(file, name);
            if (a.kv - v).abs() > tol * v.abs() {
                off.push(format!(
                    "{}: the rerun's shipped Kv {} is not {file}.{name} = {v} (±{tol}): the list does not rerun what is pinned",
                    m.label, a.kv
                ));
            }
        }
    }
    assert!(off.is_empty(), "{}", off.join("\n"));
}

/// The settling the verdict waits for on the rated case (its 222 Hz coupling mode) and the
/// two-stage demo (its lightly damped 29.7 Hz vehicle mode): the slowest mode below the mesh
/// frequency, its damping ratio and time constant, and the settling time.
#[test]
fn the_settling_of_the_rated_case_and_the_two_stage_demo() {
    let fmu = open_gearmesh();
    let of = |file: Option<&str>, rpm: f64| {
        let (plan, _) = gearkv::case_run::case_plan(&fmu, &load(file, &[], &[]), rpm).unwrap();
        settling(&plan).unwrap()
    };
    let (rated, two) = (of(None, RATED), of(Some("two_stage_demo.toml"), 3000.0));
    let (r, t) = (rated.slowest.unwrap(), two.slowest.unwrap());
    println!(
        "rated: {r:?}, {} s; two-stage demo: {t:?}, {} s",
        rated.time_s, two.time_s
    );
    assert!((r.frequency_hz - 222.4).abs() < 0.5, "{r:?}");
    assert!(
        (t.frequency_hz - 29.7).abs() < 0.2 && t.damping_ratio < 0.01,
        "{t:?}"
    );
    assert!(two.time_s > 10.0 * rated.time_s);
    check(
        "settling",
        "the slowest mode below the mesh frequency of the damped linearised train (gearkv::analysis::kv_meter::settling) of the rated case and of harness/cases/two_stage_demo.toml",
        &[
            figure("rated_slowest_hz", r.frequency_hz, "Hz", 1e-6),
            figure("rated_damping_ratio", r.damping_ratio, "1", 1e-6),
            figure("rated_time_constant_s", r.time_constant_s(), "s", 1e-6),
            figure("rated_settling_s", rated.time_s, "s", 1e-6),
            figure("two_stage_slowest_hz", t.frequency_hz, "Hz", 1e-6),
            figure("two_stage_damping_ratio", t.damping_ratio, "1", 1e-6),
            figure("two_stage_time_constant_s", t.time_constant_s(), "s", 1e-6),
            figure("two_stage_settling_s", two.time_s, "s", 1e-6),
        ],
    );
}
