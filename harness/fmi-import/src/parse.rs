//! Reading a modelDescription.xml: its `fmiVersion` first, then that version's parser
//! (`model_description` for FMI 2.0, `model_description3` for FMI 3.0's scalar view), so that
//! neither parser needs the other.

use std::path::Path;

use crate::model_description::deserialize;
use crate::{model_description, model_description3, Error, ModelDescription};

impl ModelDescription {
    /// Parses a modelDescription.xml document.
    pub fn parse(xml: &str) -> Result<ModelDescription, Error> {
        Self::parse_named(xml, "modelDescription.xml")
    }

    /// Reads and parses a modelDescription.xml file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<ModelDescription, Error> {
        let path = path.as_ref();
        let xml = std::fs::read_to_string(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::parse_named(&xml, &path.display().to_string())
    }

    /// Parses `xml`, naming it `file` in errors.
    pub(crate) fn parse_named(xml: &str, file: &str) -> Result<ModelDescription, Error> {
        let xml = xml.strip_prefix('\u{feff}').unwrap_or(xml);
        // The version first: an FMI 1.0 document would otherwise fail with a confusing
        // schema error.
        let header: fmi2_schema::Header = deserialize(xml, file)?;
        match header.fmi_version.trim() {
            "2.0" => model_description::parse(xml, file),
            "3.0" => model_description3::parse(xml, file),
            _ => Err(Error::UnsupportedVersion {
                file: file.to_string(),
                found: header.fmi_version,
            }),
        }
    }
}
