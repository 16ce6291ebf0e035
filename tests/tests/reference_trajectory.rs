//! GearMesh's reference trajectory, as the Modelica Reference FMUs keep one per model
//! (`<Model>_ref.csv` beside its sources, its inputs in `<Model>_in.csv`): GearMesh.fmu run
//! alone over its default experiment with every start value as shipped and the shaft torques
//! of `fmu/GearMesh_in.csv` (a pinion torque above the balanced one: the pair spins up from rest
//! through some seventeen mesh cycles), each output at each communication point. The FMI 2.0
//! archive and its FMI 3.0 twin, both through this workspace's importer, must reproduce
//! `fmu/GearMesh_ref.csv`; tests/python/test_reference_trajectory.py holds fmpy to it too.
//! `GEARMESH_BLESS=1` rewrites the file when a change of the model's answer is intended.

use fmi_import::{Causality, Fmu, VariableKind};

/// Relative tolerance of a value, of its column's largest magnitude: the libm of another
/// machine may round a last bit differently; a change of the physics moves far more.
const RELATIVE: f64 = 1e-9;

fn reference_path() -> std::path::PathBuf {
    gearmesh_tests::workspace_root()
        .join("fmu")
        .join("GearMesh_ref.csv")
}

/// The inputs of `fmu/GearMesh_in.csv`: names and rows [t, values…], linear between rows.
fn inputs() -> (Vec<String>, Vec<Vec<f64>>) {
    let path = gearmesh_tests::workspace_root()
        .join("fmu")
        .join("GearMesh_in.csv");
    parse(&std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display())))
}

fn parse(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// Column `c` of `rows` at `t`, linear between rows, constant beyond the last.
fn at(rows: &[Vec<f64>], c: usize, t: f64) -> f64 {
    match rows.windows(2).find(|w| t <= w[1][0]) {
        Some(w) => w[0][c] + (w[1][c] - w[0][c]) * (t - w[0][0]) / (w[1][0] - w[0][0]),
        None => rows[rows.len() - 1][c],
    }
}

/// Header ("time" and each scalar Real output) and one row per communication point.
fn simulate(fmu: &Fmu) -> (Vec<String>, Vec<Vec<f64>>) {
    let md = fmu.model_description();
    let outputs: Vec<(String, u32)> = md
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && matches!(v.kind, VariableKind::Real(_)))
        .map(|v| (v.name.clone(), v.value_reference))
        .collect();
    let vrs: Vec<u32> = outputs.iter().map(|(_, vr)| *vr).collect();
    let ex = md
        .default_experiment
        .as_ref()
        .expect("a default experiment");
    let (t0, stop, h) = (
        ex.start_time.unwrap_or(0.0),
        ex.stop_time.expect("a stop time"),
        ex.step_size.expect("a step size"),
    );
    let (names, table) = inputs();
    let input_vrs: Vec<u32> = names[1..]
        .iter()
        .map(|n| md.variable(n).unwrap().value_reference)
        .collect();
    let set_inputs = |inst: &mut fmi_import::Instance, t: f64| {
        let u: Vec<f64> = (1..names.len()).map(|c| at(&table, c, t)).collect();
        inst.set_real(&input_vrs, &u).unwrap();
    };
    let mut inst = fmu.instantiate("reference", false).unwrap();
    inst.setup_experiment(None, t0, Some(stop)).unwrap();
    inst.enter_initialization_mode().unwrap();
    set_inputs(&mut inst, t0);
    inst.exit_initialization_mode().unwrap();
    let mut values = vec![0.0; vrs.len()];
    let mut rows = Vec::new();
    let steps = ((stop - t0) / h).round() as usize;
    for n in 0..=steps {
        let t = t0 + n as f64 * h;
        if n > 0 {
            let from = t0 + (n - 1) as f64 * h;
            set_inputs(&mut inst, from);
            inst.do_step(from, h, true).unwrap();
        }
        inst.get_real(&vrs, &mut values).unwrap();
        rows.push(std::iter::once(t).chain(values.iter().copied()).collect());
    }
    inst.terminate().unwrap();
    let header = std::iter::once("time".to_string())
        .chain(outputs.into_iter().map(|(n, _)| n))
        .collect();
    (header, rows)
}

fn write_csv(header: &[String], rows: &[Vec<f64>]) {
    let mut text = header.join(",") + "\n";
    for row in rows {
        let cells: Vec<String> = row.iter().map(|x| format!("{x:e}")).collect();
        text += &(cells.join(",") + "\n");
    }
    std::fs::write(reference_path(), text).unwrap();
}

fn read_csv() -> (Vec<String>, Vec<Vec<f64>>) {
    let path = reference_path();
    parse(
        &std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e} (GEARMESH_BLESS=1 writes it)", path.display())),
    )
}

/// Every difference beyond the tolerance, as "column at t: got vs reference".
fn differences(
    got: &(Vec<String>, Vec<Vec<f64>>),
    want: &(Vec<String>, Vec<Vec<f64>>),
) -> Vec<String> {
    assert_eq!(
        got.0, want.0,
        "the outputs differ from the reference's columns"
    );
    assert_eq!(got.1.len(), want.1.len(), "number of communication points");
    let mut off = Vec::new();
    for (c, name) in want.0.iter().enumerate() {
        let scale = want
            .1
            .iter()
            .map(|r| r[c].abs())
            .fold(0.0, f64::max)
            .max(1e-300);
        for (g, w) in got.1.iter().zip(&want.1) {
            if (g[c] - w[c]).abs() > RELATIVE * scale {
                off.push(format!("{name} at t = {} s: {} vs {}", w[0], g[c], w[c]));
            }
        }
    }
    off
}

#[test]
fn gearmesh_reproduces_its_reference_trajectory_in_fmi2_and_fmi3() {
    let fmu2 = gearmesh_tests::open_gearmesh();
    let run2 = simulate(&fmu2);
    if std::env::var_os("GEARMESH_BLESS").is_some_and(|v| v == "1") {
        write_csv(&run2.0, &run2.1);
    }
    let reference = read_csv();
    // The trajectory is not trivial: the mesh force moves over the run.
    let force = reference
        .0
        .iter()
        .position(|n| n == "mesh_force")
        .expect("mesh_force column");
    let (lo, hi) = reference
        .1
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), r| {
            (lo.min(r[force]), hi.max(r[force]))
        });
    assert!(
        hi - lo > 1e-3 * hi.abs(),
        "mesh_force stays at {lo}..{hi} N"
    );
    let off = differences(&run2, &reference);
    assert!(
        off.is_empty(),
        "GearMesh.fmu (FMI 2.0):\n{}",
        off.join("\n")
    );

    let fmu3 = match std::env::var_os("GEARMESH3_FMU") {
        Some(p) => Fmu::open(std::path::Path::new(&p)).unwrap(),
        None => gearkv::package::open_embedded(&gearkv::package::GEARMESH3).unwrap(),
    };
    let off = differences(&simulate(&fmu3), &reference);
    assert!(
        off.is_empty(),
        "GearMesh3.fmu (FMI 3.0):\n{}",
        off.join("\n")
    );
}
