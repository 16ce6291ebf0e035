//! Live tests against the project's GearMesh.fmu, when one has been built.
//!
//! The FMU is `$GEARMESH_FMU` or `target/fmu/GearMesh.fmu` in the workspace. Without one (or
//! with `GEARMESH_FMU=""`) each test prints `SKIPPED: ...` to stderr, past the test harness's
//! output capture, and returns. The workspace `tests/` crate can reuse these with
//! `#[path = "../../harness/fmi-import/tests/gearmesh_live.rs"] mod gearmesh_live;`.

use std::io::Write;
use std::path::PathBuf;

use fmi_import::{Error, Fmu, Instance};

fn gearmesh_fmu() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("GEARMESH_FMU") {
        if p.is_empty() {
            return None;
        }
        let p = PathBuf::from(p);
        assert!(p.is_file(), "GEARMESH_FMU={} does not exist", p.display());
        return Some(p);
    }
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu/GearMesh.fmu");
    p.is_file().then_some(p)
}

macro_rules! fmu_or_skip {
    ($test:literal) => {
        match gearmesh_fmu() {
            Some(p) => Fmu::open(&p).unwrap_or_else(|e| panic!("opening {}: {e}", p.display())),
            None => {
                skip(concat!(
                    $test,
                    ": no GearMesh.fmu (set GEARMESH_FMU or build target/fmu/GearMesh.fmu)"
                ));
                return;
            }
        }
    };
}

/// Written to stderr directly: libtest captures `println!`/`eprintln!` of passing tests, and a
/// skip must not look like a silent pass.
fn skip(why: &str) {
    let _ = writeln!(std::io::stderr(), "SKIPPED: {why}");
}

const INPUTS: [&str; 2] = ["tau1", "tau2"];
const OUTPUTS: [&str; 8] = [
    "phi1",
    "w1",
    "phi2",
    "w2",
    "mesh_force",
    "dte",
    "mesh_force_max",
    "mesh_force_min",
];

fn step_size(fmu: &Fmu) -> f64 {
    fmu.model_description()
        .default_experiment
        .and_then(|d| d.step_size)
        .unwrap_or(1e-5)
}

fn initialized(fmu: &Fmu, name: &str) -> Instance {
    let mut inst = fmu.instantiate(name, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

/// Input torques in quasi-static balance (tau2 = tau1 * rb2/rb1) so the speeds stay moderate:
/// an unbalanced torque on these small inertias spins the gears up within milliseconds.
fn torques(fmu: &Fmu) -> [f64; 2] {
    let md = fmu.model_description();
    let start = |n: &str| md.variable(n).ok().and_then(|v| v.real_start());
    let ratio = match (start("rb1"), start("rb2")) {
        (Some(rb1), Some(rb2)) if rb1 > 0.0 => rb2 / rb1,
        _ => 1.0,
    };
    [5.0, 5.0 * ratio]
}

/// Steps `n` times from `t` with constant torques, returns the Real outputs and the new time.
fn run(inst: &mut Instance, fmu: &Fmu, t: f64, n: usize) -> ([f64; 8], f64) {
    let md = fmu.model_description();
    let inputs = md.vrs(&INPUTS).unwrap();
    let outputs = md.vrs(&OUTPUTS).unwrap();
    let h = step_size(fmu);
    let tau = torques(fmu);
    let mut t = t;
    for _ in 0..n {
        inst.set_real(&inputs, &tau).unwrap();
        inst.do_step(t, h, false).unwrap();
        t += h;
    }
    let mut y = [0.0; 8];
    inst.get_real(&outputs, &mut y).unwrap();
    (y, t)
}

#[test]
fn gearmesh_simulates() {
    let fmu = fmu_or_skip!("gearmesh_simulates");
    let md = fmu.model_description();
    assert_eq!(md.fmi_version, "2.0");
    for name in INPUTS.iter().chain(&OUTPUTS).chain(&["contact_state"]) {
        md.variable(name).unwrap();
    }
    assert_eq!(md.variable("contact_state").unwrap().type_name(), "Integer");
    assert_eq!(md.unit_of(md.variable("tau1").unwrap()), Some("N.m"));
    assert_eq!(md.unit_of(md.variable("mesh_force").unwrap()), Some("N"));
    assert_eq!(md.unit_of(md.variable("dte").unwrap()), Some("m"));

    let mut inst = initialized(&fmu, "live");
    let (y, t) = run(&mut inst, &fmu, 0.0, 20);
    assert!(y.iter().all(|v| v.is_finite()), "outputs {y:?}");
    let (f, fmax, fmin) = (y[4], y[6], y[7]);
    assert!(
        fmin <= f + 1e-9 * f.abs().max(1.0) && f <= fmax + 1e-9 * f.abs().max(1.0),
        "min {fmin} <= force {f} <= max {fmax}"
    );
    let mut state = [0];
    inst.get_integer(&[md.vr("contact_state").unwrap()], &mut state)
        .unwrap();
    println!(
        "GearMesh after t={t}: outputs {y:?}, contact_state {}",
        state[0]
    );
    assert!((inst.time() - t).abs() < 1e-12);
    inst.terminate().unwrap();
}

#[test]
fn gearmesh_state_round_trip() {
    let fmu = fmu_or_skip!("gearmesh_state_round_trip");
    if !fmu
        .model_description()
        .co_simulation
        .can_get_and_set_fmu_state
    {
        skip("gearmesh_state_round_trip: GearMesh declares canGetAndSetFMUstate=false");
        return;
    }
    let mut inst = initialized(&fmu, "state");
    let (_, t) = run(&mut inst, &fmu, 0.0, 5);
    let saved = inst.get_fmu_state().unwrap();
    let (first, t_end) = run(&mut inst, &fmu, t, 10);
    inst.set_fmu_state(&saved).unwrap();
    let (again, _) = run(&mut inst, &fmu, t, 10);
    assert_eq!(
        first, again,
        "replay from the saved state at t={t} up to t={t_end}"
    );
    inst.free_fmu_state(saved).unwrap();
    inst.terminate().unwrap();
}

#[test]
fn gearmesh_rejects_wrong_guid() {
    let fmu = fmu_or_skip!("gearmesh_rejects_wrong_guid");
    let err = fmu
        .instantiate_with_guid("wrong", "{00000000-0000-0000-0000-000000000000}", true)
        .unwrap_err();
    assert!(matches!(err, Error::Instantiate { .. }), "{err:?}");
    println!("GUID mismatch reported as: {err}");
}

#[test]
fn gearmesh_instances_per_thread() {
    let fmu = fmu_or_skip!("gearmesh_instances_per_thread");
    let reference = run(&mut initialized(&fmu, "reference"), &fmu, 0.0, 20).0;
    // One Fmu shared by reference, one instance per thread, as a rayon sweep does: instances
    // must not share state, so every thread reproduces the single-threaded result exactly.
    let results: Vec<[f64; 8]> = std::thread::scope(|s| {
        let workers: Vec<_> = (0..3)
            .map(|i| {
                let fmu = &fmu;
                s.spawn(move || run(&mut initialized(fmu, &format!("worker{i}")), fmu, 0.0, 20).0)
            })
            .collect();
        workers.into_iter().map(|w| w.join().unwrap()).collect()
    });
    for r in results {
        assert_eq!(r, reference);
    }
}

/// Step + input/output exchange cost with the real model: run with
/// `cargo test -p fmi-import --release --test gearmesh_live -- --ignored --nocapture`.
#[test]
#[ignore = "timing, run by hand in release mode"]
fn gearmesh_throughput() {
    let fmu = fmu_or_skip!("gearmesh_throughput");
    let md = fmu.model_description();
    let inputs = md.vrs(&INPUTS).unwrap();
    let outputs = md.vrs(&OUTPUTS).unwrap();
    let mut inst = initialized(&fmu, "throughput");
    let h = step_size(&fmu);
    let tau = torques(&fmu);
    let mut y = [0.0; 8];
    let n = 20_000;
    let t0 = std::time::Instant::now();
    for k in 0..n {
        inst.set_real(&inputs, &tau).unwrap();
        inst.do_step(k as f64 * h, h, true).unwrap();
        inst.get_real(&outputs, &mut y).unwrap();
    }
    let per = t0.elapsed().as_nanos() as f64 / n as f64;
    println!("GearMesh: {per:.0} ns per set_real(2) + do_step + get_real(8), h = {h}");
}
