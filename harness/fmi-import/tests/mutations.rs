//! Mutation fuzzing (deterministic, stable Rust): the modelDescription.xml parser and the
//! archive reader, given thousands of corrupted inputs derived from a valid one (byte flips,
//! truncations, duplications, random bytes), return an error or a result and never panic.
//! A failure prints the seed and the mutation, which becomes a regression test.

mod common;

use common::{zip_fmu, DUMMY_MD};
use fmi2_import::{Fmu, ModelDescription};

/// xorshift64*: a reproducible stream of pseudo-random numbers.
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

/// A mutation of `seed`: one to four edits.
fn mutate(rng: &mut Rng, seed: &[u8]) -> Vec<u8> {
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
            3 => b.insert(at.min(b.len()), rng.next() as u8),
            _ if !b.is_empty() => {
                b.remove(at.min(b.len() - 1));
            }
            _ => {}
        }
    }
    b
}

#[test]
fn the_model_description_parser_never_panics() {
    let seed = 0x5eed_0001;
    let mut rng = Rng(seed);
    let mut accepted = 0;
    for i in 0..4000 {
        let m = mutate(&mut rng, DUMMY_MD.as_bytes());
        let text = String::from_utf8_lossy(&m).into_owned();
        let r = std::panic::catch_unwind(|| ModelDescription::parse(&text).is_ok());
        match r {
            Ok(ok) => accepted += ok as usize,
            Err(_) => panic!("seed {seed:#x}, case {i}: the parser panicked on\n{text}"),
        }
    }
    println!("{accepted} of 4000 mutations still parse");
}

#[test]
fn the_archive_reader_never_panics() {
    let dir = tempfile::tempdir().unwrap();
    let valid = zip_fmu(
        dir.path(),
        "Valid.fmu",
        &[
            ("modelDescription.xml", DUMMY_MD.as_bytes()),
            ("resources/data.txt", b"resource"),
        ],
    );
    let seed_bytes = std::fs::read(&valid).unwrap();
    let seed = 0x5eed_0002;
    let mut rng = Rng(seed);
    let path = dir.path().join("Mutated.fmu");
    for i in 0..600 {
        let m = mutate(&mut rng, &seed_bytes);
        std::fs::write(&path, &m).unwrap();
        let r = std::panic::catch_unwind(|| Fmu::open(&path).is_ok());
        assert!(
            r.is_ok(),
            "seed {seed:#x}, case {i}: the archive reader panicked"
        );
        // No binary in these archives: none may open.
        assert!(!r.unwrap(), "seed {seed:#x}, case {i} opened");
    }
}
