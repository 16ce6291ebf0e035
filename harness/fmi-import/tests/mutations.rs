//! Mutation fuzzing (deterministic, stable Rust; see gearmesh-fuzz): the modelDescription.xml
//! parser and the archive reader, given their committed corpora (tests/fuzz/corpus/
//! model_description, archive) and thousands of corrupted copies (byte flips, truncations,
//! duplications, random bytes), return an error or a result and never panic. A failure names
//! a file with the input, which joins the corpus as a regression test.

use fmi_import::{Fmu, ModelDescription};
use gearmesh_fuzz::{cases, corpus, fuzz, mutate_bytes};

#[test]
fn the_model_description_parser_never_panics() {
    let tally = fuzz(
        "model_description",
        corpus("model_description"),
        0x5eed_0001,
        cases(600),
        mutate_bytes,
        |bytes| ModelDescription::parse(&String::from_utf8_lossy(bytes)).is_ok(),
    );
    // The corpus itself parses, and so do some of its mutations (the parser is reached).
    assert!(
        tally.accepted > corpus("model_description").len(),
        "{tally:?}"
    );
}

#[test]
fn the_archive_reader_never_panics() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("Mutated.fmu");
    fuzz(
        "archive",
        corpus("archive"),
        0x5eed_0002,
        cases(300),
        mutate_bytes,
        |bytes| {
            std::fs::write(&path, bytes).unwrap();
            // No binary in these archives: none may open.
            assert!(
                Fmu::open(&path).is_err(),
                "an archive without a binary opened"
            );
            false
        },
    );
}
