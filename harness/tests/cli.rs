//! The `gearkv` command line: outputs, and clear errors for bad input.

use std::process::Command;

fn gearkv(args: &[&str]) -> (bool, String, String) {
    gearkv_in(std::path::Path::new("."), args)
}

/// [`gearkv`] run in the folder `dir`.
fn gearkv_in(dir: &std::path::Path, args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_gearkv"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("gearkv runs");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn kv_json_has_the_documented_keys() {
    let (ok, out, err) = gearkv(&["kv", "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    for key in [
        "kv",
        "speed_rpm",
        "static_force_n",
        "max_force_n",
        "min_force_n",
        "contact_loss_fraction",
        "mesh_frequency_hz",
        "natural_frequency_hz",
        "speed_ratio_n",
    ] {
        assert!(v[key].is_number(), "{key} missing in {out}");
    }
    assert_eq!(v["speed_rpm"], 54600.0);
    assert!((v["mesh_frequency_hz"].as_f64().unwrap() - 18200.0).abs() < 1e-6);
}

#[test]
fn a_bad_override_names_the_key_and_the_allowed_range() {
    let (ok, _, err) = gearkv(&["kv", "--set", "mesh.damping_ratio=-1"]);
    assert!(!ok);
    assert!(
        err.contains("mesh.damping_ratio") && err.contains("[0, 1]"),
        "{err}"
    );
    let (ok, _, err) = gearkv(&["kv", "--set", "mesh.face_mismatch_um=-2"]);
    assert!(!ok);
    assert!(
        err.contains("mesh.face_mismatch_um") && err.contains("[0, 100]"),
        "{err}"
    );
    let (ok, _, err) = gearkv(&[
        "kv",
        "--set",
        "mesh.face_mismatch_um=3",
        "--set",
        "mesh.law=lumped",
    ]);
    assert!(!ok);
    assert!(
        err.contains("mesh.face_mismatch_um") && err.contains("pair law only"),
        "{err}"
    );
    let (ok, _, err) = gearkv(&["kv", "--set", "no_equals_sign"]);
    assert!(!ok);
    assert!(err.contains("dotted.key=value"), "{err}");
}

#[test]
fn a_bad_case_file_names_file_key_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.toml");
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/aviation_no3_rated.toml"),
    )
    .unwrap();
    let text = text.replacen("pinion_speed_rpm = 54600.0", "pinion_speed_rpm = -5.0", 1);
    std::fs::write(&path, &text).unwrap();
    let line = text
        .lines()
        .position(|l| l.starts_with("pinion_speed_rpm"))
        .unwrap()
        + 1;
    let (ok, _, err) = gearkv(&["kv", "--case", path.to_str().unwrap()]);
    assert!(!ok);
    assert!(
        err.contains(&format!("bad.toml:{line}")) && err.contains("operating.pinion_speed_rpm"),
        "{err}"
    );
    let (ok, _, err) = gearkv(&["kv", "--case", "/nonexistent/case.toml"]);
    assert!(!ok);
    assert!(
        err.contains("/nonexistent/case.toml") && err.contains("cannot read"),
        "{err}"
    );
}

#[test]
fn bad_command_line_values_are_refused() {
    let (ok, _, err) = gearkv(&["kv", "--speed=-100"]);
    assert!(!ok && err.contains("--speed"), "{err}");
    let (ok, _, err) = gearkv(&["sweep", "--from", "30000", "--to", "20000", "--points", "3"]);
    assert!(!ok && err.contains("--from"), "{err}");
    let (ok, _, err) = gearkv(&["run", "--stop", "0.01", "--out", "/nonexistent/dir/x.csv"]);
    assert!(!ok && err.contains("does not exist"), "{err}");
    let (ok, _, err) = gearkv(&["kv", "--fmu", "/nonexistent.fmu"]);
    assert!(!ok && err.contains("/nonexistent.fmu"), "{err}");
}

#[test]
fn run_writes_series_and_spectrum() {
    let dir = tempfile::tempdir().unwrap();
    let series = dir.path().join("series.csv");
    let spectrum = dir.path().join("spectrum.csv");
    let plot = dir.path().join("run.svg");
    let (ok, out, err) = gearkv(&[
        "run",
        "--stop",
        "0.01",
        "--out",
        series.to_str().unwrap(),
        "--spectrum",
        spectrum.to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(out.contains("mean mesh force"), "{out}");
    let csv = std::fs::read_to_string(&series).unwrap();
    assert!(csv.starts_with("time_s,phi1_rad,w1_rad_s"));
    assert_eq!(csv.lines().count(), 1 + 500); // 0.01 s in steps of 2e-5 s
    assert!(std::fs::read_to_string(&spectrum)
        .unwrap()
        .starts_with("frequency_hz,mesh_force_amplitude_n"));
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.contains("mesh force (N)") && svg.contains("frequency (Hz)"));
    // fm = 18.2 kHz sampled at 50 kHz: 2·fm aliases to 13.6 kHz, which is marked and said.
    assert!(svg.contains("Nyquist limit 25.0 kHz"), "no Nyquist marker");
    assert!(svg.contains("aliases of harmonics above it"));
    assert!(
        err.contains("Nyquist limit 25.0 kHz") && err.contains("alias to 13.6"),
        "{err}"
    );
    // Every file written is named, on stderr (stdout stays the table).
    for p in [&series, &spectrum, &plot] {
        let notice = format!("gearkv: wrote {}", p.display());
        assert!(err.contains(&notice), "{notice} missing in {err}");
        assert!(!out.contains(&notice));
    }
}

/// The keys of a JSON document in the order it has them (serde_json here keeps it).
fn keys(v: &serde_json::Value) -> Vec<String> {
    v.as_object().unwrap().keys().cloned().collect()
}

/// Every command's JSON starts with `case`, and the result keys kv and sweep share stand in
/// the same order in both; sweep and stiffness name the files they write.
#[test]
fn json_documents_share_one_key_order() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("sweep.csv");
    let svg = dir.path().join("sweep.svg");
    let doc = |args: &[&str]| {
        let (ok, out, err) = gearkv(args);
        assert!(ok, "{args:?}: {err}");
        (
            serde_json::from_str::<serde_json::Value>(&out).expect("JSON"),
            err,
        )
    };
    let (kv, _) = doc(&["kv", "--json"]);
    let (sweep, err) = doc(&[
        "sweep",
        "--from",
        "50000",
        "--to",
        "54600",
        "--points",
        "2",
        "--direction",
        "up",
        "--json",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    let (rate, _) = doc(&["rate", "--json"]);
    let (params, _) = doc(&["params", "--json"]);
    for d in [&kv, &sweep, &rate, &params] {
        assert_eq!(keys(d)[0], "case", "{:?}", keys(d));
    }
    assert!(sweep["sweep"].as_str().unwrap().starts_with("up-sweep"));
    let point = &sweep["points"][1];
    assert_eq!(point["speed_rpm"], 54600.0);
    let kv_keys: Vec<String> = keys(&kv).into_iter().filter(|k| k != "case").collect();
    let shared: Vec<String> = keys(point)
        .into_iter()
        .filter(|k| kv_keys.contains(k))
        .collect();
    let in_kv: Vec<String> = kv_keys.into_iter().filter(|k| shared.contains(k)).collect();
    assert!(shared.len() >= 10, "{shared:?}");
    assert_eq!(shared, in_kv, "kv and sweep order their keys differently");
    // params keeps the case's order: k_cos[2] before k_cos[10].
    let names = keys(&params["gearmesh"]);
    let at = |n: &str| names.iter().position(|k| k == n).unwrap();
    assert!(at("k_cos[2]") < at("k_cos[10]"), "{names:?}");
    for p in [&csv, &svg] {
        assert!(
            err.contains(&format!("gearkv: wrote {}", p.display())),
            "{err}"
        );
    }
    assert!(std::fs::read_to_string(&svg).unwrap().contains("up-sweep"));
}

/// The FMUs are built into gearkv: several runs at once, from a folder outside the checkout
/// and without cargo on PATH, all succeed and agree.
#[test]
fn concurrent_runs_from_any_folder_need_no_cargo() {
    let dir = tempfile::tempdir().unwrap();
    let runs: Vec<_> = (0..4)
        .map(|i| {
            let out = dir.path().join(format!("GearMesh-{i}.fmu"));
            let fmu = Command::new(env!("CARGO_BIN_EXE_gearkv"))
                .args(["fmu", "--out"])
                .arg(&out)
                .current_dir(dir.path())
                .env("PATH", "/nonexistent")
                .env_remove("CARGO")
                .env_remove("GEARMESH_FMU")
                .spawn()
                .expect("gearkv fmu starts");
            let kv = Command::new(env!("CARGO_BIN_EXE_gearkv"))
                .args(["kv", "--json"])
                .current_dir(dir.path())
                .env("PATH", "/nonexistent")
                .env_remove("CARGO")
                .env_remove("GEARMESH_FMU")
                .stdout(std::process::Stdio::piped())
                .stderr(std::process::Stdio::piped())
                .spawn()
                .expect("gearkv kv starts");
            (out, fmu, kv)
        })
        .collect();
    let mut kvs = Vec::new();
    for (out, mut fmu, kv) in runs {
        assert!(fmu.wait().unwrap().success(), "gearkv fmu failed");
        let bytes = std::fs::read(&out).unwrap();
        assert!(
            bytes.starts_with(b"PK"),
            "{} is not a zip archive",
            out.display()
        );
        let o = kv.wait_with_output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
        kvs.push(v["kv"].as_f64().unwrap());
    }
    assert!(kvs.iter().all(|k| *k == kvs[0]), "{kvs:?}");
    // Nothing but the archives written: the runs left no build products in the folder.
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 4, "{names:?}");
}

/// A closed stdout ends gearkv quietly (SIGPIPE), not with a panic (exit 101).
#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_gearkv"))
        .args(["params", "--json"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Closed before gearkv has resolved the case and written anything: its first write fails.
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_ne!(out.status.code(), Some(101), "panicked: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

/// A negative number is read as a value and refused with what is allowed, not taken for an
/// option; parameters are listed in their natural order.
#[test]
fn negative_speeds_are_values_and_parameters_list_in_order() {
    let (ok, _, err) = gearkv(&["kv", "--speed", "-100"]);
    assert!(!ok);
    assert!(err.contains("--speed -100") && err.contains("> 0"), "{err}");
    let (ok, out, err) = gearkv(&["params"]);
    assert!(ok, "{err}");
    let at = |k: &str| {
        out.find(&format!("  {k} "))
            .unwrap_or_else(|| panic!("{k} in {out}"))
    };
    assert!(at("k_cos[1]") < at("k_cos[2]") && at("k_cos[2]") < at("k_cos[10]"));
}

/// An FMU that cannot be GearMesh is refused before anything is written, naming what it lacks.
#[test]
fn system_and_params_check_the_fmu_they_are_given() {
    let dir = tempfile::tempdir().unwrap();
    let other = dir.path().join("Element.fmu");
    let (ok, _, err) = gearkv(&[
        "fmu",
        "--model",
        "element",
        "--out",
        other.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let out = dir.path().join("system");
    let (ok, _, err) = gearkv(&[
        "system",
        "--fmu",
        other.to_str().unwrap(),
        "--out-dir",
        out.to_str().unwrap(),
    ]);
    assert!(!ok);
    assert!(
        err.contains("cannot be GearMesh") && err.contains("k_mean is missing"),
        "{err}"
    );
    assert!(!out.exists(), "files were written");
    let (ok, _, err) = gearkv(&["params", "--fmu", other.to_str().unwrap()]);
    assert!(!ok && err.contains("cannot be GearMesh"), "{err}");
}

/// A speed that would need hours of internal steps is refused at once, with the estimate.
#[test]
fn an_absurd_speed_is_refused_not_run_for_hours() {
    let started = std::time::Instant::now();
    let (ok, _, err) = gearkv(&["kv", "--speed", "1e9"]);
    assert!(!ok);
    assert!(
        err.contains("internal steps") && err.contains("max_time_s"),
        "{err}"
    );
    assert!(started.elapsed().as_secs() < 10);
}

/// A unit slip (krpm for r/min) is said before anything runs.
#[test]
fn a_speed_far_below_the_operating_speed_is_warned_of() {
    let (_, _, err) = gearkv(&["rate", "--speed", "54.6"]);
    assert!(
        err.contains("warning: --speed 54.6 r/min is 0.10 % of the case's operating 54600 r/min")
            && err.contains("--speed 54600"),
        "{err}"
    );
    let (ok, _, err) = gearkv(&["rate", "--speed", "546"]);
    assert!(ok && !err.contains("warning"), "{err}");
}

/// Case-file errors name the line and say what is allowed, without an empty key slot.
#[test]
fn case_errors_read_well() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/aviation_no3_rated.toml"),
    )
    .unwrap();
    let unknown = dir.path().join("unknown.toml");
    std::fs::write(
        &unknown,
        text.replacen("[mesh]\n", "[mesh]\nbacklash_typo = 1\n", 1),
    )
    .unwrap();
    let (ok, _, err) = gearkv(&["kv", "--case", unknown.to_str().unwrap()]);
    assert!(!ok);
    assert!(
        err.contains("unknown field `backlash_typo`") && !err.contains(": :"),
        "{err}"
    );
    let width = dir.path().join("width.toml");
    let bad = text
        .lines()
        .map(|l| {
            if l.starts_with("face_width_mm") {
                "face_width_mm = [4.0]"
            } else {
                l
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(&width, bad).unwrap();
    let (ok, _, err) = gearkv(&["kv", "--case", width.to_str().unwrap()]);
    assert!(!ok);
    assert!(
        err.contains("one number for both gears, or [pinion, wheel]"),
        "{err}"
    );
    assert!(!err.contains("untagged"), "{err}");
}

/// The ADAMS run-up case's defaults reproduce what the README quotes, and `kv` on it either
/// works or explains what it needs.
#[test]
fn the_run_up_case_defaults_give_the_quoted_figures() {
    let case =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/adams_30_70_runup.toml");
    let case = case.to_str().unwrap();
    let (ok, out, err) = gearkv(&["run", "--case", case]);
    assert!(ok, "{err}");
    for quoted in ["1050.00", "4560.8", "204.4"] {
        assert!(out.contains(quoted), "{quoted} not in\n{out}");
    }
    let (ok, _, err) = gearkv(&["kv", "--case", case, "--set", "simulation.max_time_s=1.0"]);
    assert!(!ok);
    assert!(
        err.contains("two windows") && err.contains("max_time_s"),
        "{err}"
    );
    let (ok, out, err) = gearkv(&["kv", "--case", case]);
    assert!(
        ok && out.contains("steady state              yes"),
        "{out}\n{err}"
    );
}

fn unpacked_dirs(tmp: &std::path::Path) -> Vec<String> {
    std::fs::read_dir(tmp)
        .unwrap()
        .filter_map(|e| {
            let n = e.ok()?.file_name().to_string_lossy().into_owned();
            n.starts_with("fmi-import-").then_some(n)
        })
        .collect()
}

/// SIGTERM (or Ctrl-C) during a run removes the folders the FMUs were unpacked into, and a
/// folder left by a process that died is removed by the next run.
#[test]
fn interrupted_runs_leave_no_unpacked_fmus_behind() {
    let tmp = tempfile::tempdir().unwrap();
    let stale = tmp.path().join("fmi-import-stale");
    std::fs::create_dir(&stale).unwrap();
    // A pid above the kernel's limit: that process cannot be alive.
    std::fs::write(stale.join(".fmi-import-owner"), "4194304999").unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_gearkv"))
        .args([
            "sweep", "--from", "20000", "--to", "60000", "--points", "40",
        ])
        .env("TMPDIR", tmp.path())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    while !unpacked_dirs(tmp.path())
        .iter()
        .any(|n| n != "fmi-import-stale")
    {
        assert!(started.elapsed().as_secs() < 20, "no FMU was unpacked");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    assert!(
        !stale.exists(),
        "the stale folder of a dead process was not removed"
    );
    let status = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let exit = child.wait().unwrap();
    assert_eq!(exit.code(), Some(130), "{exit:?}");
    assert!(
        unpacked_dirs(tmp.path()).is_empty(),
        "{:?}",
        unpacked_dirs(tmp.path())
    );
}

/// An out-of-range field is blamed on its own key and line, and a torque the designed relief
/// cannot follow is blamed on the torque.
#[test]
fn errors_name_the_key_that_is_wrong() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/aviation_no3_rated.toml"),
    )
    .unwrap();
    let z1_line = text.lines().position(|l| l.starts_with("z1 ")).unwrap() + 1;
    let bad = dir.path().join("z1.toml");
    std::fs::write(
        &bad,
        text.lines()
            .map(|l| {
                if l.starts_with("z1 ") {
                    "z1 = 0".to_string()
                } else {
                    l.to_string()
                }
            })
            .collect::<Vec<_>>()
            .join("\n"),
    )
    .unwrap();
    let (ok, _, err) = gearkv(&["kv", "--case", bad.to_str().unwrap()]);
    assert!(!ok);
    assert!(
        err.contains(&format!("z1.toml:{z1_line}: pair.z1:")),
        "{err}"
    );
    let (ok, _, err) = gearkv(&["kv", "--set", "operating.pinion_torque_nm=1e7"]);
    assert!(!ok);
    assert!(
        err.contains("operating.pinion_torque_nm")
            && err.contains("beyond what this pair can carry"),
        "{err}"
    );
}

/// `--max-wall` stops a run that would take longer, saying how far it got.
#[test]
fn a_wall_limit_stops_a_long_run() {
    let started = std::time::Instant::now();
    let (ok, _, err) = gearkv(&[
        "kv",
        "--max-wall",
        "0.05",
        "--set",
        "simulation.steady_tolerance=1e-12",
        "--set",
        "simulation.max_time_s=100",
    ]);
    assert!(!ok);
    assert!(
        err.contains("wall-clock") && err.contains("simulated"),
        "{err}"
    );
    assert!(started.elapsed().as_secs() < 10);
}

/// A tolerance study: the same seed gives the same pairs and Kv, the batch command (for Dask)
/// gives each sample exactly as the study of the same design does, bad batch input names its
/// line and a sample outside the design both values.
#[test]
fn a_tolerance_study_is_reproducible_and_batches_agree() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("mc.csv");
    let svg = dir.path().join("hist.svg");
    let args = |out: &str| {
        vec![
            "montecarlo".to_string(),
            "--samples".into(),
            "4".into(),
            "--seed".into(),
            "9".into(),
            "--json".into(),
            "--out".into(),
            out.into(),
        ]
    };
    let run = |a: Vec<String>| {
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        let (ok, out, err) = gearkv(&a);
        assert!(ok, "{err}");
        (
            serde_json::from_str::<serde_json::Value>(&out).unwrap(),
            err,
        )
    };
    let mut with_plot = args(csv.to_str().unwrap());
    with_plot.extend([
        "--plot".to_string(),
        svg.to_str().unwrap().to_string(),
        "--mark".to_string(),
        "the seed's ADAMS=1.22".to_string(),
    ]);
    let (first, err) = run(with_plot);
    assert!(
        err.contains(&format!("gearkv: wrote {}", svg.display())),
        "{err}"
    );
    let csv2 = dir.path().join("mc2.csv");
    let (second, _) = run(args(csv2.to_str().unwrap()));
    assert_eq!(first["speeds"], second["speeds"]);
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap(),
        std::fs::read_to_string(&csv2).unwrap()
    );
    let s = &first["speeds"][0];
    assert_eq!(s["samples"], 4);
    let (p05, med, p95) = (
        s["kv"]["p05"].as_f64().unwrap(),
        s["kv"]["median"].as_f64().unwrap(),
        s["kv"]["p95"].as_f64().unwrap(),
    );
    assert!(1.0 < p05 && p05 <= med && med <= p95, "{s}");
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(
        plot.contains("median") && plot.contains("ADAMS 1.2200"),
        "{plot}"
    );
    let (ok, _, err) = gearkv(&["montecarlo", "--mark", "seed", "--samples", "2"]);
    assert!(!ok && err.contains("expected LABEL=VALUE"), "{err}");

    // Sample 2 through the batch command equals row 2 of the study's CSV.
    let mut child = Command::new(env!("CARGO_BIN_EXE_gearkv"))
        .args(["batch", "--seed", "9", "--samples", "4"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    {
        use std::io::Write;
        let mut stdin = child.stdin.take().unwrap();
        writeln!(stdin, "{{\"sample\": 2, \"speed_rpm\": 54600.0}}").unwrap();
    }
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    let line: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let row: Vec<&str> = text.lines().nth(3).unwrap().split(',').collect();
    let cell = |name: &str| row[header.iter().position(|h| *h == name).unwrap()];
    assert_eq!((cell("sample"), cell("mesh_number")), ("2", "1"));
    assert_eq!(line["mesh_number"], 1);
    assert_eq!((cell("samples"), cell("sampling")), ("4", "random"));
    assert_eq!(
        line["kv"].as_f64().unwrap(),
        cell("kv").parse::<f64>().unwrap()
    );
    assert_eq!(
        line["pair"]["runout_wheel_um"].as_f64().unwrap(),
        cell("runout_wheel_um").parse::<f64>().unwrap()
    );
    assert_eq!(line["pair"]["sampling"], "random");
    // The rated case's pair law sees the profile slopes: a column and a value per tooth.
    assert!(header.contains(&"profile_slope_wheel_26_um"));
    assert_eq!(
        line["pair"]["profile_slope_pinion_um"]
            .as_array()
            .unwrap()
            .len(),
        20
    );

    let batch_error = |args: &[&str], job: &str| {
        let mut child = Command::new(env!("CARGO_BIN_EXE_gearkv"))
            .args(args)
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        {
            use std::io::Write;
            let mut stdin = child.stdin.take().unwrap();
            writeln!(stdin, "{job}").unwrap();
        }
        let out = child.wait_with_output().unwrap();
        assert!(!out.status.success());
        String::from_utf8_lossy(&out.stderr).into_owned()
    };
    let err = batch_error(
        &["batch", "--samples", "4"],
        "{\"sample\": 0, \"speed\": 5}",
    );
    assert!(err.contains("stdin line 1"), "{err}");
    let err = batch_error(
        &["batch", "--samples", "4"],
        "{\"sample\": 4, \"speed_rpm\": 54600.0}",
    );
    assert!(
        err.contains("sample 4") && err.contains("--samples 4 (0…3)"),
        "{err}"
    );
    let err = batch_error(&["batch", "--samples", "4", "--sampling", "sobol"], "");
    assert!(err.contains("\"sobol\" is not one of random, lhs"), "{err}");
}

/// Sensitivity on the lumped law: every group of deviations it sees gets indices, the profile
/// slopes (pair law only) are reported as not applied; the runouts (once per revolution, far below
/// the mesh modes) barely move Kv while the mesh-periodic and tooth-to-tooth deviations do.
#[test]
fn sensitivity_ranks_the_deviations() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("sobol.svg");
    let (ok, out, err) = gearkv(&[
        "sensitivity",
        "--set",
        "mesh.law=lumped",
        "--rows",
        "4",
        "--json",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["runs"], 40);
    let groups = v["groups"].as_array().unwrap();
    assert_eq!(groups.len(), 8);
    assert_eq!(
        v["not_applied"],
        serde_json::json!(["profile slope, pinion", "profile slope, wheel"])
    );
    let total = |name: &str| {
        groups.iter().find(|g| g["group"] == name).unwrap()["total"]
            .as_f64()
            .unwrap()
    };
    assert!(
        total("runout, pinion") < 0.05 && total("runout, wheel") < 0.05,
        "{out}"
    );
    let others = groups
        .iter()
        .filter(|g| !g["group"].as_str().unwrap().starts_with("runout"))
        .map(|g| g["total"].as_f64().unwrap())
        .fold(0.0, f64::max);
    assert!(others > 0.1, "{out}");
    assert!(std::fs::read_to_string(&svg)
        .unwrap()
        .contains("total effect"));
    let (ok, _, err) = gearkv(&["sensitivity", "--rows", "2"]);
    assert!(!ok && err.contains("--rows 2"), "{err}");
}

/// modes: the rated train's three modes with their strain energy; campbell: the mesh order
/// meets the mesh mode at 60·f/z1, and a sweep's peaks are read and marked.
#[test]
fn modes_and_campbell() {
    let (ok, out, err) = gearkv(&["modes", "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 3, "{out}");
    let springs: Vec<&str> = v["springs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    let mesh = springs.iter().position(|s| s.ends_with(".mesh")).unwrap();
    let top = &modes[2];
    assert!(top["strain_energy"][mesh].as_f64().unwrap() > 0.9, "{top}");

    let dir = tempfile::tempdir().unwrap();
    let sweep = dir.path().join("sweep.csv");
    std::fs::write(&sweep, "speed_rpm,kv\n20000,1.5\n25000,3.0\n30000,2.0\n").unwrap();
    let svg = dir.path().join("campbell.svg");
    let (ok, out, err) = gearkv(&[
        "campbell",
        "--json",
        "--kv",
        sweep.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let f = top["frequency_hz"].as_f64().unwrap();
    let c = v["crossings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["order"] == "mesh 1×fm" && c["mode_hz"].as_f64() == Some(f))
        .unwrap();
    assert!(
        (c["speed_rpm"].as_f64().unwrap() - 3.0 * f).abs() < 1e-6 * f,
        "{c}"
    );
    assert_eq!(v["kv_peaks"][0]["speed_rpm"], 25000.0);
    assert!(std::fs::read_to_string(&svg)
        .unwrap()
        .contains("Kv peaks of the sweep"));
    let (ok, _, err) = gearkv(&["campbell", "--kv", "/nonexistent.csv"]);
    assert!(!ok && err.contains("/nonexistent.csv"), "{err}");
    // A sweep written as Parquet is read as its CSV twin is.
    let (pq, csv) = (dir.path().join("s.parquet"), dir.path().join("s.csv"));
    for out in [&pq, &csv] {
        let (ok, _, err) = gearkv(&[
            "sweep",
            "--from",
            "20000",
            "--to",
            "30000",
            "--points",
            "3",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(ok, "{err}");
    }
    let peaks = |kv: &std::path::Path| {
        let (ok, out, err) = gearkv(&["campbell", "--json", "--kv", kv.to_str().unwrap()]);
        assert!(ok, "{err}");
        serde_json::from_str::<serde_json::Value>(&out).unwrap()["kv_peaks"].clone()
    };
    assert_eq!(peaks(&pq), peaks(&csv));
    let (ok, _, err) = gearkv(&["campbell", "--kv", svg.to_str().unwrap()]);
    assert!(
        !ok && err.contains("expected a gearkv sweep --out table"),
        "{err}"
    );
}

/// One calibration, one fe: `gearkv kv` prints the mesh natural frequency once, and that figure
/// is the calibration's target (the case's `inertia.natural_frequency_hz`, met within the
/// calibration's tolerance), the mesh mode of the linearised train (`gearkv modes`: the mode
/// whose strain energy is mostly in the mesh), the divisor of N = fm/fe, the sweep plot's
/// fm = fe line and the Campbell crossing of the mesh order with the mesh mode.
#[test]
fn kv_prints_one_fe_and_the_modes_n_plot_and_campbell_agree_with_it() {
    let case: toml::Value = toml::from_str(
        &std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/aviation_no3_rated.toml"),
        )
        .unwrap(),
    )
    .unwrap();
    let target = case["inertia"]["natural_frequency_hz"].as_float().unwrap();
    let z1 = case["pair"]["z1"].as_integer().unwrap() as f64;
    let close = |a: f64, b: f64, rel: f64| (a - b).abs() <= rel * b.abs();

    // The text: one line gives fe, and its value appears nowhere else.
    let (ok, out, err) = gearkv(&["kv"]);
    assert!(ok, "{err}");
    let fe_lines: Vec<&str> = out.lines().filter(|l| l.contains(" fe ")).collect();
    assert_eq!(fe_lines.len(), 1, "{out}");
    let shown = format!("{target:.1}");
    assert!(fe_lines[0].contains(&format!("fe {shown} Hz")), "{out}");
    assert_eq!(
        out.matches(&shown).count(),
        1,
        "fe printed more than once:\n{out}"
    );
    let others = out
        .lines()
        .find(|l| l.starts_with("other natural frequencies"))
        .unwrap_or_else(|| panic!("{out}"));
    assert!(others.contains("its mesh mode is fe"), "{others}");

    // The figures: fe is the target and one of the train's modes, N = fm/fe.
    let (ok, out, err) = gearkv(&["kv", "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let fe = v["natural_frequency_hz"].as_f64().unwrap();
    let fm = v["mesh_frequency_hz"].as_f64().unwrap();
    assert!(
        close(fe, target, 1e-9),
        "fe {fe} Hz, calibrated to {target} Hz"
    );
    assert!(
        close(v["speed_ratio_n"].as_f64().unwrap(), fm / fe, 1e-12),
        "{out}"
    );
    assert!(
        v["natural_frequencies_hz"]
            .as_array()
            .unwrap()
            .iter()
            .any(|f| close(f.as_f64().unwrap(), fe, 1e-6)),
        "{out}"
    );

    // `gearkv modes`: the mesh mode is fe.
    let (ok, out, err) = gearkv(&["modes", "--json"]);
    assert!(ok, "{err}");
    let m: serde_json::Value = serde_json::from_str(&out).unwrap();
    let mesh = m["springs"]
        .as_array()
        .unwrap()
        .iter()
        .position(|s| s["name"] == "mesh.mesh")
        .unwrap();
    let mesh_mode = m["modes"]
        .as_array()
        .unwrap()
        .iter()
        .max_by(|a, b| {
            a["strain_energy"][mesh]
                .as_f64()
                .unwrap()
                .total_cmp(&b["strain_energy"][mesh].as_f64().unwrap())
        })
        .unwrap();
    let f_mode = mesh_mode["frequency_hz"].as_f64().unwrap();
    assert!(close(f_mode, fe, 1e-6), "mesh mode {f_mode} Hz, fe {fe} Hz");

    // `gearkv campbell`: the mesh order meets the mesh mode at 60·fe/z1.
    let rpm_at_fe = 60.0 * fe / z1;
    let (ok, out, err) = gearkv(&["campbell", "--json"]);
    assert!(ok, "{err}");
    let c: serde_json::Value = serde_json::from_str(&out).unwrap();
    let crossing = c["crossings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["order"] == "mesh 1×fm" && close(c["mode_hz"].as_f64().unwrap(), fe, 1e-6))
        .unwrap_or_else(|| panic!("no crossing of the mesh order with fe = {fe} Hz: {out}"));
    assert!(
        close(crossing["speed_rpm"].as_f64().unwrap(), rpm_at_fe, 1e-6),
        "{crossing}"
    );

    // The sweep plot's fm = fe line.
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("sweep.svg");
    let (ok, _, err) = gearkv(&[
        "sweep",
        "--from",
        "26000",
        "--to",
        "28000",
        "--points",
        "2",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(
        plot.contains(&format!("fm = fe, the mesh mode ({rpm_at_fe:.0} r/min)")),
        "the sweep plot has no fm = fe line at {rpm_at_fe:.0} r/min"
    );
    assert!(
        plot.contains(&format!("fe = {fe:.0} Hz")),
        "the N axis is not fm/fe"
    );

    // `gearkv rate` says where ISO's nE1 differs from it.
    let (ok, out, err) = gearkv(&["rate"]);
    assert!(ok, "{err}");
    assert!(
        out.contains(&format!("mesh mode fe = {shown} Hz"))
            && out.contains("cγα from the standard"),
        "{out}"
    );
}

/// A 1 µm position deviation of one wheel tooth excites the mesh once per wheel revolution as
/// one of a pinion tooth does once per pinion revolution: both raise the ideal pair's Kv by
/// about as much. Off the parametric threshold (ζ 0.07): at the built-in ζ 0.05 the rated point
/// sits on the edge of the principal parametric resonance, where a deviation's effect depends
/// on its phase more than on which gear carries it.
#[test]
fn a_wheel_tooth_deviation_acts_as_a_pinion_tooths() {
    let kv = |sets: &[String]| {
        let mut args = vec![
            "kv",
            "--json",
            "--set",
            "te.model=none",
            "--set",
            "mesh.damping_ratio=0.07",
        ];
        for s in sets {
            args.extend(["--set", s.as_str()]);
        }
        let (ok, out, err) = gearkv(&args);
        assert!(ok, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        v["kv"].as_f64().unwrap()
    };
    let one = |teeth: usize| {
        let mut v = vec!["0".to_string(); teeth];
        v[0] = "1e-6".into();
        format!("[{}]", v.join(","))
    };
    let ideal = kv(&[]);
    let pinion = kv(&[format!("te.pitch_dev_m={}", one(20))]);
    let wheel = kv(&[format!("te.gear_pitch_dev_m={}", one(26))]);
    assert!(wheel > ideal + 0.02, "ideal {ideal}, wheel tooth {wheel}");
    assert!(
        (wheel - pinion).abs() < 0.01,
        "pinion {pinion}, wheel {wheel}"
    );
}

/// `mesh.law = "pairs"` (the tooth-pair-resolved law) against the lumped law on the rated pair
/// without tip relief and with ideal teeth: the same physics (Kv within 1 %), the lumped k(ψ) a 32-harmonic
/// series of the pairs' sum (its Gibbs ripple at the contact jumps is the difference); with
/// a Fourier stiffness the pair law is refused, naming the key; a tolerance study runs it.
#[test]
fn the_pair_law_agrees_with_the_lumped_law_and_is_refused_without_its_curve() {
    let dir = tempfile::tempdir().unwrap();
    let rated = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/cases/aviation_no3_rated.toml"
    ))
    .unwrap();
    let no_relief: String = rated
        .lines()
        .filter(|l| !l.starts_with("tip_relief_design"))
        .map(|l| format!("{l}\n"))
        .collect();
    let case = dir.path().join("no_relief.toml");
    std::fs::write(&case, no_relief).unwrap();
    // `gearkv COMMAND --json` on `case` with 32 stiffness harmonics, the mesh law and `more`.
    let json = |command: &str, case: &str, law: &str, more: &[&str]| -> serde_json::Value {
        let law = format!("mesh.law={law}");
        let mut args = vec![command, "--json", "--case", case];
        args.extend(["--set", "stiffness.harmonics=32", "--set", &law]);
        // The same physics: the nominal path only (the lumped k(ψ) has no corner contact).
        args.extend(["--set", "mesh.corner_contact=false"]);
        args.extend(more);
        let (ok, out, err) = gearkv(&args);
        assert!(ok, "{err}");
        serde_json::from_str(&out).unwrap()
    };
    let plain = case.to_str().unwrap();
    let kv = |law: &str, rpm: &str| {
        json(
            "kv",
            plain,
            law,
            &["--set", "te.model=none", "--speed", rpm],
        )["kv"]
            .as_f64()
            .unwrap()
    };
    // At the rated speed without relief both rattle (their impacts differ by ~2 %); compared
    // at 65,000 r/min, where the teeth stay in contact.
    let rattle = [kv("lumped", "54600"), kv("pairs", "54600")];
    assert!(
        rattle.iter().all(|k| *k > 2.0),
        "without relief the pair rattles: {rattle:?}"
    );
    let (lumped, pairs) = (kv("lumped", "65000"), kv("pairs", "65000"));
    // The linearised train takes the pair law's own mean stiffness: without relief the same
    // mesh mode as the lumped law's (within the curves' interpolation); with the designed
    // relief the loaded pairs' tangent stiffness, above the lumped law's secant F/δ.
    let mesh_mode = |case: &str, law: &str| {
        json("modes", case, law, &[])["modes"]
            .as_array()
            .unwrap()
            .last()
            .unwrap()["frequency_hz"]
            .as_f64()
            .unwrap()
    };
    let (f_lumped, f_pairs) = (mesh_mode(plain, "lumped"), mesh_mode(plain, "pairs"));
    assert!(
        ((f_pairs - f_lumped) / f_lumped).abs() < 1e-3,
        "mesh mode {f_lumped} Hz lumped, {f_pairs} Hz pairs"
    );
    let relieved = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/aviation_no3_rated.toml");
    // On the shipped case both laws' blanks are calibrated to the same mesh mode (one fe).
    let (a, b) = (mesh_mode(relieved, "pairs"), mesh_mode(relieved, "lumped"));
    assert!(
        ((a - b) / b).abs() < 1e-6,
        "calibrated mesh modes {a} and {b} Hz"
    );
    assert!(
        ((pairs - lumped) / lumped).abs() < 0.01,
        "lumped {lumped}, pairs {pairs}"
    );
    let fourier = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/multibody_55_75.toml");
    let (ok, _, err) = gearkv(&["kv", "--case", fourier, "--set", "mesh.law=pairs"]);
    assert!(
        !ok && err.contains("mesh.law") && err.contains("potential_energy"),
        "{err}"
    );
    let median = |law: &str| {
        let (ok, out, err) = gearkv(&[
            "montecarlo",
            "--samples",
            "4",
            "--json",
            "--set",
            &format!("mesh.law={law}"),
        ]);
        assert!(ok, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        v.to_string()
    };
    assert_ne!(
        median("pairs"),
        median("lumped"),
        "the study runs the law it is given"
    );
}

/// A helical pair end to end (harness/cases/helical_demo.toml, the EV gearbox's stage 1):
/// `gearkv stiffness` writes the thin-slice k(ψ) beside its transverse section alone, with its
/// mean within ±25 % of ISO 6336-1's cγα·b; `gearkv rate` rates it with the case's own Ca;
/// `gearkv params` gives βb; a helix angle out of range and the pair law are refused, naming
/// the key (and the line).
#[test]
fn a_helical_case_runs_through_stiffness_rate_and_params() {
    let case = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/helical_demo.toml");
    let text = std::fs::read_to_string(case).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("k.csv");
    let svg = dir.path().join("k.svg");
    let (ok, out, err) = gearkv(&[
        "stiffness",
        "--case",
        case,
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(
        out.contains("helical (thin slice)") && out.contains("β = 25°"),
        "{out}"
    );
    let ratio: f64 = out
        .split("mean / (cγα·b) = ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no ISO ratio in {out}"));
    assert!((0.75..=1.25).contains(&ratio), "{ratio}");

    let mut r = csv::Reader::from_path(&csv).unwrap();
    let header: Vec<String> = r.headers().unwrap().iter().map(str::to_string).collect();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (total, transverse, fit) = (
        col("k_total_n_per_m"),
        col("k_transverse_unstaggered_n_per_m"),
        col("k_fit_n_per_m"),
    );
    let rows: Vec<Vec<f64>> = r
        .records()
        .map(|rec| rec.unwrap().iter().map(|v| v.parse().unwrap()).collect())
        .collect();
    let ptp = |c: usize| {
        let v = rows.iter().map(|row| row[c]);
        v.clone().fold(f64::NEG_INFINITY, f64::max) - v.fold(f64::INFINITY, f64::min)
    };
    let mean = rows.iter().map(|row| row[total]).sum::<f64>() / rows.len() as f64;
    // εβ = 1.65: the helix smooths the transverse section's cycle several times over.
    assert!(
        ptp(total) < 0.3 * ptp(transverse),
        "{} vs {}",
        ptp(total),
        ptp(transverse)
    );
    // The FMU's series reproduces the thin-slice cycle (tip relief: no jumps left).
    let worst = rows
        .iter()
        .map(|row| (row[fit] - row[total]).abs())
        .fold(0.0, f64::max);
    assert!(worst < 0.01 * mean, "{worst} vs mean {mean}");
    assert!(std::fs::read_to_string(&svg)
        .unwrap()
        .contains("helical (thin slice)"));

    let (ok, out, err) = gearkv(&["rate", "--case", case, "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["pair"]["helix_angle_deg"], 25.0);
    assert_eq!(v["method_b"]["result"]["tip_relief_used_um"], 8.0);
    assert!(v["summary"]["kv_method_b"].as_f64().unwrap() > 1.0);

    // The lumped law runs the helical k(ψ) (a grade-6 TE at N = 0.15: Kv from the TE alone).
    let (ok, out, err) = gearkv(&["kv", "--case", case, "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let kv = v["kv"].as_f64().unwrap();
    assert!(kv > 1.0 && kv < 2.0, "{kv}");

    let (ok, out, err) = gearkv(&["params", "--case", case, "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    // tan βb = tan β·cos αt, tan αt = tan αn/cos β.
    let (b, an) = (25f64.to_radians(), 22f64.to_radians());
    let bb = (b.tan() * (an.tan() / b.cos()).atan().cos()).atan();
    let got = v["nominal"]["helix_angle_base_rad"].as_f64().unwrap();
    assert!((got - bb).abs() < 1e-12, "{got} vs {bb}");
    assert!(v["gearmesh"]["k_cos[1]"].is_number());

    let line = text
        .lines()
        .position(|l| l.starts_with("helix_angle_deg"))
        .unwrap()
        + 1;
    // Beyond GearPair's range (ISO 6336's 45°) in the file: its own line.
    let steep = dir.path().join("steep.toml");
    std::fs::write(
        &steep,
        text.replace("helix_angle_deg = 25.0", "helix_angle_deg = 50.0"),
    )
    .unwrap();
    let (ok, _, err) = gearkv(&["stiffness", "--case", steep.to_str().unwrap()]);
    assert!(
        !ok && err.contains(&format!("steep.toml:{line}: pair.helix_angle_deg")),
        "{err}"
    );
    // 45° itself: the case format keeps below it (a pair that still meshes at 45°).
    let spur = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/multibody_55_75.toml");
    let (ok, _, err) = gearkv(&["rate", "--case", spur, "--set", "pair.helix_angle_deg=45"]);
    assert!(
        !ok && err.contains("pair.helix_angle_deg (set on the command line)")
            && err.contains("[0, 45)"),
        "{err}"
    );
    let (ok, _, err) = gearkv(&["kv", "--case", case, "--set", "mesh.law=pairs"]);
    assert!(
        !ok && err.contains("mesh.law") && err.contains("spur pairs only"),
        "{err}"
    );
}

/// `gearkv sweep --vs` runs each variant on the same speeds (`;` joins a variant's
/// overrides) and writes them beside the case's own Kv; `--mesh` picks a train's mesh and a
/// mesh the case does not have is refused by number.
#[test]
fn sweep_variants_and_meshes() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("sweep.csv");
    let svg = dir.path().join("sweep.svg");
    let (ok, out, err) = gearkv(&[
        "sweep",
        "--set",
        "te.model=grade",
        "--from",
        "50000",
        "--to",
        "56000",
        "--points",
        "2",
        "--vs",
        "mesh.damping_ratio=0.12",
        "--vs",
        "mesh.damping_ratio=0.12; te.model=\"none\"",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let variants = v["variants"].as_array().unwrap();
    assert_eq!(variants.len(), 2);
    assert_eq!(variants[1]["set"][1], "te.model=\"none\"");
    let kv = |p: &serde_json::Value, i: usize| p["kv"][i].as_f64().unwrap();
    let own: Vec<f64> = v["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["kv"].as_f64().unwrap())
        .collect();
    // Each variant is its own run: the damping changes Kv (at N ≈ 2 the damper's force adds
    // to the peak: it rises), ideal teeth then lower it.
    for (i, own) in own.iter().enumerate() {
        assert!(kv(&variants[0], i) > *own, "{out}");
        assert!(kv(&variants[1], i) < kv(&variants[0], i), "{out}");
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    let header = text.lines().next().unwrap();
    assert!(
        header.ends_with("kv_vs1,steady_vs1,kv_vs2,steady_vs2"),
        "{header}"
    );
    assert!(std::fs::read_to_string(&svg)
        .unwrap()
        .contains("simulated, mesh.damping_ratio=0.12, te.model=&quot;none&quot;"));
    let (ok, _, err) = gearkv(&["sweep", "--from", "50000", "--to", "56000", "--mesh", "2"]);
    assert!(
        !ok && err.contains("--mesh 2 is not allowed: the case has 1 mesh"),
        "{err}"
    );
    let (ok, _, err) = gearkv(&["sweep", "--from", "50000", "--to", "56000", "--mesh", "0"]);
    assert!(!ok && err.contains("--mesh 0 is not allowed"), "{err}");
}

/// A profile slope deviation of one pinion tooth acts in the tooth-pair-resolved law (its
/// pair's separation changes along its path: Kv rises) and is refused, by key, with the
/// lumped law.
#[test]
fn a_tooth_profile_deviation_needs_the_pair_law() {
    let mut dev = vec!["0.0"; 20];
    dev[5] = "3e-6";
    let profile = format!("te.profile_slope_dev_m=[{}]", dev.join(", "));
    let kv = |extra: &[&str]| {
        let mut args = vec!["kv", "--json", "--set", "te.model=grade"];
        args.extend(extra);
        let (ok, out, err) = gearkv(&args);
        assert!(ok, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        v["kv"].as_f64().unwrap()
    };
    let (plain, with) = (kv(&[]), kv(&["--set", &profile]));
    assert!(
        with > plain + 0.01,
        "Kv {plain} without, {with} with the deviation"
    );
    let (ok, _, err) = gearkv(&["kv", "--set", "mesh.law=lumped", "--set", &profile]);
    assert!(
        !ok && err.contains("te.profile_slope_dev_m") && err.contains("mesh.law = \"pairs\""),
        "{err}"
    );
}

/// `gearkv bench` times the rated case as given (the pair law) and on the lumped law, each
/// labelled, with the same rows.
#[test]
fn bench_reports_both_mesh_laws() {
    let (ok, out, err) = gearkv(&["bench", "--json", "--repeat", "1", "--points", "2"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    let laws = v["laws"].as_array().expect("laws");
    let names: Vec<&str> = laws.iter().map(|l| l["law"].as_str().unwrap()).collect();
    assert_eq!(names, ["pairs", "lumped"], "{out}");
    assert!(laws[1]["label"]
        .as_str()
        .unwrap()
        .contains("mesh.law=lumped"));
    for l in laws {
        for key in [
            "kv_point_cpu_best_s",
            "kv_point_simulated_s",
            "cpu_s_per_simulated_s",
            "sweep_wall_s",
            "sweep_cpu_s_per_simulated_s",
        ] {
            assert!(l[key].as_f64().is_some_and(|x| x > 0.0), "{key} in {l}");
        }
    }
    // Already on the lumped law: one set of figures.
    let (ok, out, err) = gearkv(&[
        "bench",
        "--json",
        "--repeat",
        "1",
        "--points",
        "2",
        "--set",
        "mesh.law=lumped",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v["laws"].as_array().unwrap().len(), 1, "{out}");
}

/// `gearkv fdsweep` on coast: the lumped law's back flank is its drive flank's k(ψ) mirrored,
/// so with ideal teeth coast gives the drive Kv (the same linearisation with a negative static
/// deflection); the tooth-pair-resolved law's back flank (every pair on the path, no relief) is
/// not linearised, and coast on it is refused with the torque named and a non-zero exit.
#[test]
fn fdsweep_linearises_lumped_coast_and_refuses_pair_law_coast() {
    let kv = |torque: &str| -> Vec<f64> {
        let (ok, out, err) = gearkv(&[
            "fdsweep",
            "--set",
            "te.model=none",
            "--set",
            "mesh.law=lumped",
            "--set",
            &format!("operating.pinion_torque_nm={torque}"),
            "--from",
            "30000",
            "--to",
            "70000",
            "--points",
            "5",
            "--json",
        ]);
        assert!(ok, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
        v["points"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p["kv"].as_f64().expect("a number"))
            .collect()
    };
    let (drive, coast) = (kv("9"), kv("-9"));
    for (d, c) in drive.iter().zip(&coast) {
        assert!(
            *d > 1.01 && (d - c).abs() < 1e-9 * d,
            "{drive:?} vs {coast:?}"
        );
    }
    let (ok, out, err) = gearkv(&[
        "fdsweep",
        "--set",
        "operating.pinion_torque_nm=-9",
        "--json",
    ]);
    assert!(!ok && out.is_empty(), "{out}");
    assert!(
        err.contains("operating.pinion_torque_nm = -9 N·m")
            && err.contains("back flank")
            && err.contains("mesh.law=lumped"),
        "{err}"
    );
}

/// `--set stage[K].key=value` reaches stage K of a train (1-based as meshes are: 1 the case's
/// own pair, 2 its first [[stage]]): a TE on stage 2 of the two-stage demo changes mesh 2's
/// start values and its Kv, leaves mesh 1's TE as it was; a stage that does not exist names its
/// index and the number of stages, an unknown key under a stage names the key.
#[test]
fn set_reaches_every_stage_of_a_train() {
    let case = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/two_stage_demo.toml");
    let te = [
        "--set",
        "stage[2].te.model=fourier",
        "--set",
        "stage[2].te.te_cos_m=[2e-6]",
        "--set",
        "stage[2].te.te_sin_m=[0.0]",
    ];
    let run = |command: &str, set: &[&str]| -> serde_json::Value {
        let mut args = vec![command, "--case", case, "--json"];
        args.extend(set);
        let (ok, out, err) = gearkv(&args);
        assert!(ok, "{err}");
        serde_json::from_str(&out).expect("JSON")
    };
    let params = run("params", &te);
    let start = |mesh: &str| {
        params["plan"]["components"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["name"] == mesh)
            .unwrap()["start"]
            .clone()
    };
    assert_eq!(start("mesh1")["te_harmonics"], 0, "stage 1's TE untouched");
    assert_eq!(start("mesh2")["te_harmonics"], 1);
    assert_eq!(start("mesh2")["te_cos[1]"], 2e-6);
    let kv = |set: &[&str]| -> Vec<f64> {
        run("kv", set)["meshes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| m["kv"].as_f64().unwrap())
            .collect()
    };
    let (ideal, with_te) = (kv(&[]), kv(&te));
    println!("two_stage_demo Kv: ideal teeth {ideal:?}, 2 µm TE on stage 2 {with_te:?}");
    // 2 µm of TE against mesh 2's static deflection (about 10 µm) moves its Kv by percents.
    assert!(
        (with_te[1] - ideal[1]).abs() > 0.01,
        "{ideal:?} vs {with_te:?}"
    );
    for (set, words) in [
        (
            "stage[3].te.model=none",
            &["stage[3].te.model", "no stage 3", "has 2 stages"][..],
        ),
        (
            "stage[2].te.modle=none",
            &["stage[2].te.modle", "unknown field `modle`"][..],
        ),
    ] {
        let (ok, _, err) = gearkv(&["kv", "--case", case, "--set", set]);
        assert!(!ok);
        assert!(words.iter().all(|w| err.contains(w)), "{set}: {err}");
    }
}

/// The main command on the built-in case (a drawn grade-5 pair) also prints ideal teeth and a
/// population of the same study, and where the seed's 1.22 and 1.5636 fall: the ideal-teeth
/// figure is the Kv of `--set te.model=none`, the population's band brackets its median, and
/// `--population 0` leaves the block out.
#[test]
fn kv_places_the_drawn_pair_among_ideal_teeth_and_its_population() {
    let (ok, out, err) = gearkv(&["kv", "--population", "8"]);
    assert!(ok, "{err}");
    let line = |start: &str| {
        out.lines()
            .find(|l| l.starts_with(start))
            .unwrap_or_else(|| panic!("no line {start:?} in {out}"))
            .to_string()
    };
    let number_after = |l: &str, key: &str| -> f64 {
        let rest = &l[l.find(key).unwrap_or_else(|| panic!("{key:?} in {l}")) + key.len()..];
        rest.trim_start()
            .split(|c: char| !(c.is_ascii_digit() || c == '.'))
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    let ideal = number_after(&line("ideal teeth"), "Kv");
    let (ok, json, err) = gearkv(&["kv", "--json", "--set", "te.model=none"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert!(
        (ideal - v["kv"].as_f64().unwrap()).abs() < 1e-4,
        "{ideal} vs {json}"
    );
    let band = line("grade 5 population");
    let (median, p05) = (number_after(&band, "median"), number_after(&band, "%"));
    assert!(
        p05 <= median && band.contains("8 inspected pairs"),
        "{band}"
    );
    assert!(line("seed's figures").contains("ADAMS 1.22"), "{out}");
    let (ok, out, err) = gearkv(&["kv", "--population", "0"]);
    assert!(ok, "{err}");
    assert!(!out.contains("ideal teeth"), "{out}");
}

/// Every case file in harness/cases/ is shipped in the binary and listed by `gearkv cases`;
/// `--case NAME` finds one from a folder without case files, a train's stages included; a
/// name that is neither a file nor shipped is refused with the shipped names.
#[test]
fn shipped_cases_are_found_by_name_from_any_folder() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|f| f.ends_with(".toml"))
        .collect();
    files.sort();
    let shipped: Vec<&str> = gearkv::case::shipped::SHIPPED
        .iter()
        .map(|(file, _)| *file)
        .collect();
    assert_eq!(
        files, shipped,
        "harness/cases/ and the shipped cases differ"
    );
    let (ok, out, err) = gearkv(&["cases"]);
    assert!(ok, "{err}");
    for file in &files {
        let name = file.trim_end_matches(".toml");
        assert!(
            out.contains(&format!("  {name} ")),
            "{name} not listed:\n{out}"
        );
    }
    assert!(
        out.contains("A two-stage reduction as one gear train"),
        "{out}"
    );
    let (ok, text, _) = gearkv(&["cases", "--show", "two_stage_demo"]);
    assert!(ok);
    assert_eq!(
        text,
        std::fs::read_to_string(dir.join("two_stage_demo.toml")).unwrap()
    );
    let elsewhere = tempfile::tempdir().unwrap();
    let run = |args: &[&str]| gearkv_in(elsewhere.path(), args);
    // A train: its stage 2 is the shipped multibody_55_75.toml.
    let (ok, out, err) = run(&["params", "--case", "two_stage_demo", "--json"]);
    assert!(ok, "{err}");
    assert!(out.contains("\"mesh2\""), "{out}");
    let (ok, _, err) = run(&["rate", "--case", "aviation_no3_adams.toml"]);
    assert!(ok, "{err}");
    let (ok, _, err) = run(&["rate", "--case", "no_such_case"]);
    assert!(!ok);
    assert!(
        err.contains("no_such_case")
            && err.contains("two_stage_demo")
            && err.contains("gearkv cases"),
        "{err}"
    );
    let (ok, _, err) = gearkv(&["cases", "--show", "nope"]);
    assert!(!ok);
    assert!(
        err.contains("--show nope") && err.contains("ev_gearbox"),
        "{err}"
    );
}

/// Every `--out` that writes a table writes what its extension says: Parquet for `.parquet`
/// (the file's magic at both ends), CSV otherwise, and names the format on stderr.
#[test]
fn table_outputs_follow_their_extension() {
    let dir = tempfile::tempdir().unwrap();
    let at = |name: &str| dir.path().join(name).to_str().unwrap().to_string();
    let is_parquet = |path: &str| {
        let bytes = std::fs::read(path).unwrap();
        bytes.len() > 8 && bytes.starts_with(b"PAR1") && bytes.ends_with(b"PAR1")
    };
    let (series, spectrum, sweep, cycle) = (
        at("series.parquet"),
        at("spectrum.parquet"),
        at("sweep.parquet"),
        at("k.parquet"),
    );
    let runs: [(Vec<&str>, &str); 3] = [
        (
            vec![
                "run",
                "--stop",
                "0.005",
                "--out",
                &series,
                "--spectrum",
                &spectrum,
            ],
            "the time series (Parquet)",
        ),
        (
            vec![
                "sweep",
                "--from",
                "50000",
                "--to",
                "54600",
                "--points",
                "2",
                "--vs",
                "mesh.damping_ratio=0.12",
                "--out",
                &sweep,
            ],
            "the sweep (Parquet)",
        ),
        (
            vec!["stiffness", "--out", &cycle],
            "the stiffness cycle (Parquet)",
        ),
    ];
    for (args, said) in runs {
        let (ok, out, err) = gearkv(&args);
        assert!(ok, "{args:?}: {err}");
        assert!(err.contains(said), "{args:?}: {err}");
        // The sweep's stdout table names its variant and carries its Kv.
        if args[0] == "sweep" {
            assert!(
                out.contains("variant vs1: --set mesh.damping_ratio=0.12")
                    && out.contains("Kv_vs1"),
                "{out}"
            );
        }
    }
    for path in [&series, &spectrum, &sweep, &cycle] {
        assert!(is_parquet(path), "{path} is not Parquet");
    }
    let csv = at("k.csv");
    let (ok, _, err) = gearkv(&["stiffness", "--out", &csv]);
    assert!(ok && err.contains("the stiffness cycle (CSV)"), "{err}");
    assert!(std::fs::read_to_string(&csv)
        .unwrap()
        .starts_with("psi_rad,"));
}

/// `gearkv kv --steady shooting`: the orbit's figures in the JSON beside the Kv, which is the
/// time-marched one's within the case's tolerance; the cases it cannot shoot are refused
/// with the component and the reason.
#[test]
fn kv_by_shooting() {
    let (ok, out, err) = gearkv(&["kv", "--steady", "shooting", "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    let o = &v["shooting"];
    for key in [
        "period_s",
        "step_s",
        "residual",
        "growth_rate_per_s",
        "simulated_s",
    ] {
        assert!(o[key].is_number(), "{key} missing in {out}");
    }
    assert_eq!(o["stable"], true);
    assert!(o["multiplier_moduli"]
        .as_array()
        .is_some_and(|m| !m.is_empty()));
    // The period: 13 pinion revolutions at 54,600 r/min (the drawn pair's hunting period).
    let period = o["period_s"].as_f64().unwrap();
    assert!((period - 13.0 * 60.0 / 54_600.0).abs() < 1e-12, "{period}");
    let (ok, marched, err) = gearkv(&["kv", "--json"]);
    assert!(ok, "{err}");
    let marched: serde_json::Value = serde_json::from_str(&marched).unwrap();
    let (a, b) = (v["kv"].as_f64().unwrap(), marched["kv"].as_f64().unwrap());
    assert!((a / b - 1.0).abs() < 5e-3, "shooting {a}, marched {b}");
    let (ok, _, err) = gearkv(&["kv", "--case", "ev_gearbox", "--steady", "shooting"]);
    assert!(!ok);
    assert!(err.contains("mesh1") && err.contains("lateral"), "{err}");
    // A long period (13 revolutions at 600 r/min) over the case's budget is refused before
    // it runs, with what it needs.
    let (ok, _, err) = gearkv(&["kv", "--steady", "shooting", "--speed", "600"]);
    assert!(!ok);
    assert!(
        err.contains("needs at least") && err.contains("simulation.max_time_s"),
        "{err}"
    );
    let (ok, _, err) = gearkv(&["kv", "--steady", "shooting", "--subharmonic", "0"]);
    assert!(!ok);
    assert!(
        err.contains("subharmonic") && err.contains("1 or more"),
        "{err}"
    );
}

/// `gearkv sweep --continuation`: the branch as JSON and as a table, every point with its
/// stability; the flags that do not apply are refused.
#[test]
fn sweep_by_continuation() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("branch.csv");
    let (ok, json, err) = gearkv(&[
        "sweep",
        "--continuation",
        "--from",
        "54000",
        "--to",
        "56000",
        "--points",
        "3",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).expect("JSON");
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 3, "{json}");
    for p in points {
        assert!(p["speed_rpm"].as_f64().unwrap() >= 54_000.0);
        assert!(p["kv"][0].as_f64().unwrap() > 1.0);
        assert!(p["stable"].is_boolean() && p["max_multiplier"].is_number());
    }
    let table = std::fs::read_to_string(&out).unwrap();
    assert!(
        table.starts_with("speed_rpm,kv,stable,max_multiplier"),
        "{table}"
    );
    assert_eq!(table.lines().count(), 4);
    let (ok, _, err) = gearkv(&[
        "sweep",
        "--continuation",
        "--from",
        "54000",
        "--to",
        "56000",
        "--direction",
        "up",
    ]);
    assert!(!ok);
    assert!(
        err.contains("--continuation") && err.contains("--direction"),
        "{err}"
    );
}

#[test]
fn loads_of_a_structure_case_and_a_clear_refusal_without_one() {
    let (ok, out, err) = gearkv(&["loads", "--case", "ev_gearbox_6dof", "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v["torque_nm"], 50.0);
    assert_eq!(v["bearings"].as_array().unwrap().len(), 8);
    assert_eq!(v["meshes"].as_array().unwrap().len(), 2);
    let (ok, _, err) = gearkv(&["loads"]);
    assert!(!ok);
    assert!(err.contains("has no [structure]"), "{err}");
    let (ok, _, err) = gearkv(&["loads", "--case", "ev_gearbox_6dof", "--torque", "nan"]);
    assert!(!ok);
    assert!(err.contains("--torque NaN"), "{err}");
}

/// `gearkv unbalance`: by default ISO 21940-11's permissible unbalance of grade G 2.5 for the
/// 12 kg motor rotor at 18,000 r/min (15.915 g·mm), the response linear in the unbalance and,
/// well below the first lateral mode, growing as Ω²; a disc that is not there is named with
/// those that are.
#[test]
fn unbalance_response_of_the_motor_rotor() {
    let run = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec![
            "unbalance",
            "--case",
            "ev_gearbox_6dof",
            "--points",
            "2",
            "--json",
        ];
        args.extend_from_slice(extra);
        let (ok, out, err) = gearkv(&args);
        assert!(ok, "{err}");
        serde_json::from_str(&out).expect("JSON")
    };
    let force = |v: &serde_json::Value, point: usize| -> f64 {
        v["points"][point]["bearing_force_n"]
            .as_array()
            .unwrap()
            .iter()
            .find(|b| b[0] == "input_front")
            .unwrap()[1]
            .as_f64()
            .unwrap()
    };
    let grade = run(&["--from", "17000", "--to", "18000"]);
    let u = grade["unbalance_g_mm"].as_f64().unwrap();
    assert!((u - 15.915_494).abs() < 1e-5, "{u}");
    let low = ["--from", "500", "--to", "1000"];
    let one = run(&[&low[..], &["--unbalance-g-mm", "10"]].concat());
    let two = run(&[&low[..], &["--unbalance-g-mm", "20"]].concat());
    let (f500, f1000) = (force(&one, 0), force(&one, 1));
    assert!(f500 > 0.0 && ((force(&two, 1) / f1000) - 2.0).abs() < 1e-9);
    assert!(
        (f1000 / f500 / 4.0 - 1.0).abs() < 0.01,
        "{f500} N at 500 r/min, {f1000} N at 1000"
    );
    let (ok, _, err) = gearkv(&[
        "unbalance",
        "--case",
        "ev_gearbox_6dof",
        "--disc",
        "flywheel",
        "--unbalance-g-mm",
        "1",
    ]);
    assert!(
        !ok && err.contains("--disc flywheel") && err.contains("motor"),
        "{err}"
    );
    let (ok, _, err) = gearkv(&["unbalance", "--case", "ev_gearbox_6dof", "--grade", "0"]);
    assert!(!ok && err.contains("--grade 0"), "{err}");
    let (ok, _, err) = gearkv(&["unbalance"]);
    assert!(!ok && err.contains("has no [structure]"), "{err}");
}

/// `gearkv fdsweep --time-domain`: a structure case stepped in time beside the frequency
/// domain, both models, in the JSON; its settings checked; a lumped case refused with what
/// steps it instead.
#[test]
fn fdsweep_steps_a_structure_in_time() {
    let (ok, out, err) = gearkv(&[
        "fdsweep",
        "--case",
        "ev_gearbox_6dof",
        "--from",
        "6000",
        "--to",
        "8000",
        "--points",
        "5",
        "--time-domain",
        "2",
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    let td = v["time_domain"].as_array().unwrap();
    // 2 speeds × 2 meshes × 2 models.
    assert_eq!(td.len(), 8, "{out}");
    for p in td {
        let (t, f) = (
            p["kv"].as_f64().unwrap(),
            p["kv_frequency_domain"].as_f64().unwrap(),
        );
        assert!(t > 1.0 && (t - f).abs() < 0.05, "{p}");
        assert_eq!(p["settled"], true, "{p}");
        assert!(p["model"] == "6dof" || p["model"] == "torsional", "{p}");
    }
    for (flag, value) in [("--time-mode-span", "0.5"), ("--time-omega-step", "2")] {
        let (ok, _, err) = gearkv(&[
            "fdsweep",
            "--case",
            "ev_gearbox_6dof",
            "--time-domain",
            "2",
            flag,
            value,
        ]);
        assert!(!ok && err.contains(&format!("{flag} {value}")), "{err}");
    }
    let (ok, _, err) = gearkv(&["fdsweep", "--case", "ev_gearbox_6dof", "--time-domain", "1"]);
    assert!(!ok && err.contains("--time-domain 1"), "{err}");
    let (ok, _, err) = gearkv(&["fdsweep", "--case", "ev_gearbox", "--time-domain", "2"]);
    assert!(
        !ok && err.contains("--time-domain 2") && err.contains("gearkv sweep"),
        "{err}"
    );
}
