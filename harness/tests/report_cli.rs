//! `gearkv report`: one self-contained page with every section, made by the commands it
//! names, and clear errors. (The page rendered in a real browser: tests/python/test_report.py.)

use std::path::Path;
use std::process::Command;

/// gearkv `args` with TMPDIR in `tmp` (so that the report's scratch folder is seen to go).
fn gearkv(tmp: &Path, args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_gearkv"))
        .args(args)
        .env("TMPDIR", tmp)
        .output()
        .expect("gearkv runs");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// The section ids of a page, in order.
fn sections(html: &str) -> Vec<&str> {
    html.split("<section id=\"")
        .skip(1)
        .map(|s| &s[..s.find('"').unwrap()])
        .collect()
}

#[test]
fn the_built_in_case_gives_every_section_self_contained_with_the_commands_figures() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("report.html");
    let out_s = out.to_str().unwrap();
    let args = [
        "report",
        "--out",
        out_s,
        "--points",
        "4",
        "--samples",
        "6",
        "--rows",
        "4",
    ];
    let (ok, stdout, err) = gearkv(tmp.path(), &args);
    assert!(ok, "{err}");
    assert!(
        stdout.is_empty(),
        "the report prints nothing on stdout: {stdout}"
    );
    assert!(err.contains("wrote") && err.contains("[10/10]"), "{err}");
    // The scratch folder of the sections' files is gone; only the page is left.
    assert_eq!(entries(tmp.path()), ["report.html"]);
    let html = std::fs::read_to_string(&out).unwrap();
    assert_eq!(
        sections(&html),
        [
            "case",
            "kv",
            "standards",
            "sweep",
            "modes",
            "campbell",
            "stability",
            "stiffness",
            "spectrum",
            "study",
            "sobol"
        ]
    );
    assert_eq!(html.matches("<figure><svg").count(), 7, "seven figures");
    // Nothing is fetched when the page is viewed (SVG's xmlns is a name, not a fetch).
    for fetch in ["<script", "<link", " src=", "url(", "@import", "<img"] {
        assert!(!html.contains(fetch), "{fetch} in the page");
    }
    // Each section names the command that made it, and its figure is that command's.
    for cmd in [
        "gearkv kv --json --population 0",
        "gearkv rate --json",
        "gearkv sweep --from 5460 --to 70980 --points 4 --out sweep.csv --plot sweep.svg --json",
        "gearkv modes --json",
        "gearkv campbell --from 5460 --to 70980 --kv sweep.csv --plot campbell.svg --json",
        "gearkv stability --from 5460 --to 70980 --points 8 --plot stability.svg --json",
        "gearkv stiffness --plot stiffness.svg",
        "gearkv run --plot run.svg",
        "gearkv montecarlo --samples 6 --seed 1 --plot histogram.svg --json",
        "gearkv sensitivity --rows 4 --seed 1 --plot sobol.svg --json",
    ] {
        assert!(html.contains(cmd), "no `{cmd}` in the page");
    }
    let (ok, kv, err) = gearkv(tmp.path(), &["kv", "--json", "--population", "0"]);
    assert!(ok, "{err}");
    let kv: serde_json::Value = serde_json::from_str(&kv).unwrap();
    let kv = format!("Kv <b>{:.4}</b>", kv["kv"].as_f64().unwrap());
    assert!(html.contains(&kv), "the page's Kv is `gearkv kv`'s: {kv}");
    let plot = tmp.path().join("s.svg");
    let (ok, _, err) = gearkv(tmp.path(), &["stiffness", "--plot", plot.to_str().unwrap()]);
    assert!(ok, "{err}");
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(
        html.contains(&svg),
        "the stiffness figure is gearkv stiffness's plot"
    );
}

#[test]
fn a_train_without_a_drawn_pair_has_no_study_and_a_row_per_mesh() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("train.html");
    let args = [
        "report",
        "--case",
        "two_stage_demo",
        "--out",
        out.to_str().unwrap(),
        "--points",
        "3",
    ];
    let (ok, _, err) = gearkv(tmp.path(), &args);
    assert!(ok, "{err}");
    let html = std::fs::read_to_string(&out).unwrap();
    let ids = sections(&html);
    assert!(
        !ids.contains(&"study") && !ids.contains(&"sobol"),
        "{ids:?}"
    );
    assert!(html.contains("stages after stage 1"), "the train is named");
    let kv = &html
        [html.find("<section id=\"kv\"").unwrap()..html.find("<section id=\"standards\"").unwrap()];
    assert_eq!(
        kv.matches("<tr>").count(),
        1 + 2,
        "a head row and one row per mesh"
    );
    assert!(
        html.contains("--case two_stage_demo"),
        "the commands carry the case"
    );
}

#[test]
fn bad_report_arguments_are_refused_before_anything_runs_and_a_failed_section_is_named() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("r.html");
    let out_s = out.to_str().unwrap();
    for (args, expected) in [
        (vec!["--points", "1"], "--points 1"),
        (
            vec!["--from", "9000", "--to", "8000"],
            "--from 9000 --to 8000",
        ),
        (vec!["--samples", "8", "--rows", "2"], "--rows 2"),
    ] {
        let mut a = vec!["report", "--out", out_s];
        a.extend(args.iter());
        let (ok, _, err) = gearkv(tmp.path(), &a);
        assert!(!ok && err.contains(expected), "{a:?}: {err}");
        assert!(
            !err.contains("[1/"),
            "refused before the first section: {err}"
        );
    }
    let (ok, _, err) = gearkv(tmp.path(), &["report", "--out", "/no/such/folder/r.html"]);
    assert!(
        !ok && err.contains("the folder /no/such/folder does not exist"),
        "{err}"
    );
    // A section whose command fails: the error names the section, the command and its message.
    let args = [
        "report",
        "--out",
        out_s,
        "--from",
        "10",
        "--to",
        "20",
        "--points",
        "2",
        "--samples",
        "0",
    ];
    let (ok, _, err) = gearkv(tmp.path(), &args);
    assert!(!ok, "{err}");
    assert!(
        err.contains("report section sweep: `gearkv sweep --from 10 --to 20 --points 2")
            && err.contains("raise max_time_s"),
        "{err}"
    );
    assert!(!out.exists(), "no page is written when a section fails");
    assert_eq!(entries(tmp.path()), Vec::<String>::new(), "no scratch left");
}

/// SIGTERM (or Ctrl-C) during a report stops the running section's command and leaves no
/// scratch folder and no unpacked FMU behind.
#[test]
fn an_interrupted_report_leaves_nothing_behind() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("r.html");
    let mut child = Command::new(env!("CARGO_BIN_EXE_gearkv"))
        .args(["report", "--out", out.to_str().unwrap(), "--points", "40"])
        .env("TMPDIR", tmp.path())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    // A section's command runs: its FMU unpacked in TMPDIR beside the report's scratch folder.
    while !entries(tmp.path())
        .iter()
        .any(|n| n.starts_with("fmi-import-"))
        || !entries(tmp.path())
            .iter()
            .any(|n| n.starts_with("gearkv-report"))
    {
        assert!(
            started.elapsed().as_secs() < 60,
            "{:?}",
            entries(tmp.path())
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let status = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let exit = child.wait().unwrap();
    assert_eq!(exit.code(), Some(130), "{exit:?}");
    // The section's command ends on its own SIGTERM and removes its unpacked FMUs.
    while !entries(tmp.path()).is_empty() {
        assert!(
            started.elapsed().as_secs() < 60,
            "left: {:?}",
            entries(tmp.path())
        );
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    assert!(!out.exists());
}
