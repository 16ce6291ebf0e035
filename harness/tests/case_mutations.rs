//! Mutation fuzzing of the case files (deterministic, stable Rust; see gearmesh-fuzz):
//! the committed corpus (tests/fuzz/corpus/case), the shipped cases and a thousand corrupted
//! copies are parsed, validated and resolved into a plan; each gives a case or an error naming
//! what is wrong, never a panic. A failure names a file with the text, which joins the corpus
//! as a regression test.

use gearmesh_fuzz::{cases, corpus, fuzz, Rng};

/// Replacements a user might type for a value: extreme, wrong-typed, empty.
const VALUES: [&str; 12] = [
    "0",
    "-1",
    "1e308",
    "-1e308",
    "nan",
    "inf",
    "\"x\"",
    "[]",
    "{}",
    "true",
    "1e-300",
    "4294967296",
];

/// One to three edits of `text`: a value replaced, a line dropped or duplicated, bytes flipped.
fn mutate(rng: &mut Rng, text: &str) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    if lines.is_empty() {
        lines.push(format!(
            "[case]\nname = {}",
            VALUES[rng.below(VALUES.len())]
        ));
    }
    for _ in 0..1 + rng.below(3) {
        if lines.is_empty() {
            lines.push(String::new());
        }
        let i = rng.below(lines.len());
        match rng.below(4) {
            0 => {
                if let Some((k, _)) = lines[i].split_once('=') {
                    lines[i] = format!("{k}= {}", VALUES[rng.below(VALUES.len())]);
                }
            }
            1 => {
                lines.remove(i);
            }
            2 => {
                let l = lines[i].clone();
                lines.insert(i, l);
            }
            _ => {
                let mut b = lines[i].clone().into_bytes();
                if !b.is_empty() {
                    let at = rng.below(b.len());
                    b[at] ^= 1 << rng.below(7);
                }
                lines[i] = String::from_utf8_lossy(&b).into_owned();
            }
        }
    }
    lines.join("\n")
}

/// The shipped cases, as seeds beside the committed corpus.
fn shipped_cases() -> Vec<(String, Vec<u8>)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases");
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read(&p).unwrap())
        })
        .collect();
    v.sort();
    v
}

#[test]
fn case_files_never_panic_the_parser_or_the_resolver() {
    let seeds = [corpus("case"), shipped_cases()].concat();
    let tally = fuzz(
        "case",
        seeds,
        0x5eed_0003,
        cases(200),
        |rng, bytes| mutate(rng, &String::from_utf8_lossy(bytes)).into_bytes(),
        |bytes| {
            let text = String::from_utf8_lossy(bytes).into_owned();
            let Ok(case) = gearkv::case::parse(gearkv::case::Source::BuiltIn, text, &[]) else {
                return false;
            };
            gearkv::plan::case_plan(&case, case.case.operating.pinion_speed_rpm, "GearMesh").is_ok()
        },
    );
    // The shipped cases resolve, and so do some of their mutations.
    assert!(tally.accepted > shipped_cases().len(), "{tally:?}");
}
