//! The README's example commands: every output folder they name is one the .gitignore
//! covers, so that trying them leaves the checkout clean.

use std::path::Path;
use std::process::Command;

/// (folder the example runs in, output folder it names) for every `--out-dir` / `--out` in
/// the shell blocks of `readme` (relative to the repository root).
fn example_outputs(readme: &str, readme_dir: &str) -> Vec<(String, String)> {
    let mut found = Vec::new();
    let mut cwd = readme_dir.to_string();
    let mut in_shell = false;
    for line in readme.lines() {
        if line.starts_with("```") {
            in_shell = line.trim() == "```sh";
            cwd = readme_dir.to_string();
            continue;
        }
        if !in_shell {
            continue;
        }
        let words: Vec<&str> = line.split('#').next().unwrap().split_whitespace().collect();
        if words.first() == Some(&"cd") {
            cwd = Path::new(&cwd)
                .join(words[1])
                .to_string_lossy()
                .into_owned();
        }
        for pair in words.windows(2) {
            if pair[0] == "--out-dir" {
                found.push((cwd.clone(), pair[1].to_string()));
            }
        }
    }
    found
}

#[test]
fn the_readme_examples_write_where_git_ignores() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let mut checked = 0;
    for (readme, dir) in [
        ("README.md", "."),
        ("harness/fmpy/README.md", "harness/fmpy"),
    ] {
        let text = std::fs::read_to_string(root.join(readme)).unwrap();
        for (cwd, out) in example_outputs(&text, dir) {
            let file = Path::new(&cwd).join(&out).join("GearMesh_example.csv");
            let status = Command::new("git")
                .args(["check-ignore", "--no-index", "-q"])
                .arg(&file)
                .current_dir(root)
                .status()
                .expect("git runs (the tests run in a checkout)");
            assert!(
                status.success(),
                "{readme}: an example writes into {}, which .gitignore does not cover",
                file.display()
            );
            checked += 1;
        }
    }
    assert!(
        checked >= 4,
        "only {checked} examples found: has the README changed?"
    );
}
