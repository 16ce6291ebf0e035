//! The .fmu archive as an importer unpacks it: the entries, the platform folder, the XML and
//! documentation written from the same table, and the atomic write.

use std::io::Read;
use std::path::PathBuf;

use fmu_packaging::{
    by_name, documentation_html, fmu_bytes, write_atomically, FmiVersion, ALL, ELEMENT, GEARMESH,
    GEARMESH3, PLATFORM, PLATFORM3,
};
use model_description::{write_model_description, write_model_description3};

/// The archive's entries, name → bytes.
fn entries(bytes: &[u8]) -> Vec<(String, Vec<u8>)> {
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
    (0..zip.len())
        .map(|i| {
            let mut f = zip.by_index(i).unwrap();
            let mut data = Vec::new();
            f.read_to_end(&mut data).unwrap();
            (f.name().to_string(), data)
        })
        .collect()
}

#[test]
fn every_archive_holds_its_xml_its_binary_in_the_versions_platform_folder_and_its_docs() {
    let binary = b"\x7fELF not really a library".to_vec();
    for spec in ALL {
        let files = entries(&fmu_bytes(spec, &binary).unwrap());
        let names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
        let (xml, platform) = match spec.fmi {
            FmiVersion::V2 => (write_model_description(&spec.table).unwrap(), PLATFORM),
            FmiVersion::V3 => (write_model_description3(&spec.table).unwrap(), PLATFORM3),
        };
        let lib = format!(
            "binaries/{platform}/{}{}",
            spec.identifier(),
            std::env::consts::DLL_SUFFIX
        );
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                lib.as_str(),
                "documentation/index.html"
            ],
            "{}",
            spec.archive
        );
        assert_eq!(
            files[0].1,
            xml.as_bytes(),
            "{}: XML not the table's",
            spec.archive
        );
        assert_eq!(files[1].1, binary);
        assert_eq!(files[2].1, documentation_html(spec).as_bytes());
    }
    // The binary sits where each version's importers look for it.
    assert_eq!(GEARMESH3.identifier(), GEARMESH.identifier());
    if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
        assert_eq!((PLATFORM, PLATFORM3), ("linux64", "x86_64-linux"));
    }
}

#[test]
fn the_documentation_lists_every_variable_and_escapes_html() {
    for spec in ALL {
        let html = documentation_html(spec);
        for def in spec.table.vars {
            assert!(
                html.contains(def.name),
                "{}: {} missing",
                spec.archive,
                def.name
            );
        }
        // Descriptions such as "a < b" must not open a tag.
        let text_outside_tags = html.split('<').skip(1).all(|piece| {
            piece.starts_with(|c: char| c.is_ascii_alphabetic() || c == '/' || c == '!')
        });
        assert!(
            text_outside_tags,
            "{}: an unescaped '<' in the page",
            spec.archive
        );
        assert!(
            html.contains(spec.table.info.model_name),
            "{}",
            spec.archive
        );
    }
}

#[test]
fn archives_are_reproducible_and_found_by_name_in_any_case() {
    let a = fmu_bytes(&ELEMENT, b"lib").unwrap();
    let b = fmu_bytes(&ELEMENT, b"lib").unwrap();
    assert_eq!(a, b, "two builds of the same binary differ");
    assert_eq!(by_name("GEARMESH3").map(|s| s.archive), Some("GearMesh3"));
    assert_eq!(
        by_name("element").map(|s| s.file_name()),
        Some("Element.fmu".into())
    );
    assert!(by_name("gearmesh4").is_none());
}

/// A scratch folder removed when dropped.
struct Scratch(PathBuf);
impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[test]
fn writing_is_atomic_creates_the_folder_replaces_the_old_archive_and_leaves_no_partial_file() {
    let dir = Scratch(std::env::temp_dir().join(format!("fmu-packaging-{}", std::process::id())));
    let out = dir.0.join("nested/GearMesh.fmu");
    write_atomically(&out, b"first").unwrap();
    write_atomically(&out, b"second").unwrap();
    assert_eq!(std::fs::read(&out).unwrap(), b"second");
    let left: Vec<_> = std::fs::read_dir(out.parent().unwrap())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, ["GearMesh.fmu"], "partial files left: {left:?}");

    // A folder where the archive should go: refused naming the path, nothing left behind.
    let blocked = dir.0.join("blocked.fmu");
    std::fs::create_dir_all(blocked.join("inside")).unwrap();
    let err = write_atomically(&blocked, b"x").unwrap_err().to_string();
    assert!(err.contains("blocked.fmu"), "{err}");
    let left = std::fs::read_dir(&dir.0).unwrap().count();
    assert_eq!(left, 2, "a partial file stayed beside the blocked target");
}
