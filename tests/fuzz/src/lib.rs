#![doc = include_str!("../README.md")]

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

/// xorshift64*: a reproducible stream of pseudo-random numbers.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// A number in 0..n (0 for n = 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }
}

/// One to four edits of `seed`: a bit flipped, a truncation, a chunk duplicated, a random byte
/// inserted, a byte removed.
/// A fuzz input read as a program, byte by byte (then zeros): the FMI call-sequence targets'
/// reader.
pub struct Program<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Program<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Self { bytes, at: 0 }
    }
    /// The next byte, or 0 past the end.
    pub fn byte(&mut self) -> u8 {
        let b = self.bytes.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }
    /// True once every byte is read.
    pub fn done(&self) -> bool {
        self.at >= self.bytes.len()
    }
    /// One of `values`, chosen by the next byte.
    pub fn pick<T: Copy>(&mut self, values: &[T]) -> T {
        values[usize::from(self.byte()) % values.len()]
    }
    /// A value reference of `vrs`, or now and then (bytes 250–255, or no `vrs`) one the FMU
    /// lacks.
    pub fn vr(&mut self, vrs: &[u32]) -> u32 {
        match self.byte() {
            b @ 250..=255 => u32::MAX - u32::from(b),
            b if vrs.is_empty() => u32::from(b),
            b => vrs[usize::from(b) % vrs.len()],
        }
    }
}

pub fn mutate_bytes(rng: &mut Rng, seed: &[u8]) -> Vec<u8> {
    let mut b = seed.to_vec();
    for _ in 0..1 + rng.below(4) {
        let at = rng.below(b.len().max(1));
        match rng.below(5) {
            0 if !b.is_empty() => b[at] ^= 1 << rng.below(8),
            1 => b.truncate(at),
            2 if !b.is_empty() => {
                let end = (at + rng.below(64)).min(b.len());
                let chunk = b[at..end].to_vec();
                b.splice(at..at, chunk);
            }
            3 => b.insert(at.min(b.len()), rng.next_u64() as u8),
            _ if !b.is_empty() => {
                b.remove(at.min(b.len() - 1));
            }
            _ => {}
        }
    }
    b
}

/// The committed corpus folder of `target`.
pub fn corpus_dir(target: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("corpus")
        .join(target)
}

/// The inputs of `target`'s committed corpus, by file name.
pub fn corpus(target: &str) -> Vec<(String, Vec<u8>)> {
    let dir = corpus_dir(target);
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("a corpus entry").path())
        .filter(|p| p.is_file())
        .map(|p| {
            let bytes = std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            (p.file_name().unwrap().to_string_lossy().into_owned(), bytes)
        })
        .collect();
    files.sort();
    assert!(!files.is_empty(), "{}: an empty corpus", dir.display());
    files
}

/// Mutations per corpus input: `GEARMESH_FUZZ_CASES`, else `default`.
pub fn cases(default: usize) -> usize {
    std::env::var("GEARMESH_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// What one run of a target found.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Tally {
    /// Inputs run (corpus and mutations).
    pub runs: usize,
    /// Inputs the target accepted (returned `true`): a fuzzer whose mutations are all refused
    /// explores nothing past the first check.
    pub accepted: usize,
}

/// A hash of an input, to name its file.
fn hash(bytes: &[u8]) -> u64 {
    use std::hash::{DefaultHasher, Hasher};
    let mut h = DefaultHasher::new();
    h.write(bytes);
    h.finish()
}

/// Writes a failing input where the failure message points, and panics with how to keep it.
fn report(target: &str, origin: &str, input: &[u8], why: &str) -> ! {
    let dir = std::env::temp_dir().join("gearmesh-fuzz-failures");
    let _ = std::fs::create_dir_all(&dir);
    let path = dir.join(format!("{target}-{:016x}", hash(input)));
    let _ = std::fs::write(&path, input);
    panic!(
        "fuzz target {target}: {why} on {origin}; the input is in {} — copy it into {} to keep it as a regression test",
        path.display(),
        corpus_dir(target).display()
    );
}

/// Runs `target` on every input of `seeds` (the target's [`corpus`], and any inputs the test
/// adds) and on `per_input` mutations of each (`mutate`, from `seed`): each must return (`true`
/// when it accepted the input) without a panic. The input of a run that aborts the process is
/// in `…/gearmesh-fuzz-failures/<target>-last`.
pub fn fuzz(
    target_name: &str,
    seeds: Vec<(String, Vec<u8>)>,
    seed: u64,
    per_input: usize,
    mut mutate: impl FnMut(&mut Rng, &[u8]) -> Vec<u8>,
    mut target: impl FnMut(&[u8]) -> bool,
) -> Tally {
    let last = std::env::temp_dir()
        .join("gearmesh-fuzz-failures")
        .join(format!("{target_name}-last"));
    let _ = std::fs::create_dir_all(last.parent().unwrap());
    let mut rng = Rng(seed);
    let mut tally = Tally::default();
    for (name, input) in seeds {
        for i in 0..=per_input {
            let m = if i == 0 {
                input.clone()
            } else {
                mutate(&mut rng, &input)
            };
            // Kept until the run returns, so that an abort leaves its input behind.
            let _ = std::fs::write(&last, &m);
            let origin = if i == 0 {
                format!("corpus input {name}")
            } else {
                format!("mutation {i} of {name} (seed {seed:#x})")
            };
            match catch_unwind(AssertUnwindSafe(|| target(&m))) {
                Ok(ok) => tally.accepted += usize::from(ok),
                Err(_) => report(target_name, &origin, &m, "a panic"),
            }
            tally.runs += 1;
        }
    }
    let _ = std::fs::remove_file(&last);
    println!(
        "fuzz target {target_name}: {} runs, {} accepted",
        tally.runs, tally.accepted
    );
    tally
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mutations_are_reproducible_and_differ() {
        let seed = b"<fmiModelDescription fmiVersion=\"2.0\"/>";
        let a: Vec<Vec<u8>> = {
            let mut r = Rng(7);
            (0..50).map(|_| mutate_bytes(&mut r, seed)).collect()
        };
        let b: Vec<Vec<u8>> = {
            let mut r = Rng(7);
            (0..50).map(|_| mutate_bytes(&mut r, seed)).collect()
        };
        assert_eq!(a, b);
        assert!(a.iter().filter(|m| m.as_slice() != seed).count() > 40);
    }

    #[test]
    fn a_panicking_target_is_reported_with_its_input() {
        let r = catch_unwind(|| {
            fuzz("fmi_calls", corpus("fmi_calls"), 1, 3, mutate_bytes, |b| {
                assert!(b.len() < 2, "boom");
                true
            })
        });
        let msg = *r.unwrap_err().downcast::<String>().unwrap();
        assert!(msg.contains("a panic on corpus input"), "{msg}");
        let path = msg.split("the input is in ").nth(1).unwrap();
        let path = path.split(" — ").next().unwrap();
        assert!(Path::new(path).is_file(), "{path}");
        std::fs::remove_file(path).unwrap();
    }
}
