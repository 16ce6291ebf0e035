//! Mutation fuzzing of the case files (deterministic, stable Rust): thousands of corrupted
//! copies of the shipped rated case are parsed, validated and resolved into a plan; each gives
//! a case or an error naming what is wrong, never a panic. A failure prints the seed, the case
//! number and the text, which becomes a regression test.

/// xorshift64*.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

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
    for _ in 0..1 + rng.below(3) {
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

#[test]
fn case_files_never_panic_the_parser_or_the_resolver() {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/aviation_no3_rated.toml"),
    )
    .unwrap();
    let seed = 0x5eed_0003;
    let mut rng = Rng(seed);
    let mut resolved = 0;
    for i in 0..1000 {
        let m = mutate(&mut rng, &text);
        let r = std::panic::catch_unwind(|| {
            let Ok(case) = gearkv::case::parse(gearkv::case::Source::BuiltIn, m.clone(), &[])
            else {
                return false;
            };
            gearkv::plan::case_plan(&case, case.case.operating.pinion_speed_rpm, "GearMesh").is_ok()
        });
        match r {
            Ok(ok) => resolved += ok as usize,
            Err(_) => panic!("seed {seed:#x}, case {i}: a panic on\n{m}"),
        }
    }
    println!("{resolved} of 1000 mutated cases resolve to a plan");
}
