//! Case files: TOML (serde; unknown keys and out-of-range values rejected with file, key and
//! line), `--set dotted.key=value` overrides, and the built-in default case.

mod drawn;
mod locate;
mod resolve;
mod schema;
pub mod shipped;
pub mod structure;
mod train;

pub use drawn::{Inspected, PairDraws, DEFAULT_TE_HARMONICS};
pub use resolve::{design_relief, FmuParams, Nominal, Resolved, MESH_MODE_CALIBRATION_TOLERANCE};
pub use schema::*;
pub use train::Train;

use std::path::{Path, PathBuf};

/// The rated aviation case, built into the binary (`gearkv kv` with no arguments).
pub const DEFAULT_CASE_NAME: &str = "aviation_no3_rated.toml";

/// Where a case came from, for error messages.
#[derive(Debug, Clone)]
pub enum Source {
    File(PathBuf),
    /// The default case (no `--case`).
    BuiltIn,
    /// A shipped case named by `--case NAME` ([`shipped::SHIPPED`]), its file name.
    Shipped(&'static str),
}

impl std::fmt::Display for Source {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Source::File(p) => write!(f, "{}", p.display()),
            Source::BuiltIn => write!(f, "<built-in {DEFAULT_CASE_NAME}>"),
            Source::Shipped(name) => write!(f, "<shipped {name}>"),
        }
    }
}

/// A problem with a case, located in its file.
#[derive(Debug, thiserror::Error)]
#[error("{source_name}{}: {}{message}", line.map(|l| format!(":{l}")).unwrap_or_default(), if key.is_empty() { String::new() } else { format!("{key}{}: ", if *overridden { " (set on the command line)" } else { "" }) })]
pub struct CaseError {
    pub source_name: String,
    pub key: String,
    pub line: Option<usize>,
    pub overridden: bool,
    pub message: String,
}

/// A loaded case: the parsed content and the text it came from.
#[derive(Debug, Clone)]
pub struct LoadedCase {
    pub case: Case,
    pub source: Source,
    pub text: String,
    /// Keys set with `--set`.
    pub overrides: Vec<String>,
}

impl LoadedCase {
    /// The error for `key` with `message`, located in the file.
    pub fn error(&self, key: &str, message: impl Into<String>) -> CaseError {
        CaseError {
            source_name: self.source.to_string(),
            key: key.to_string(),
            line: locate::line_of(&self.text, key),
            overridden: self.overrides.iter().any(|o| o == key),
            message: message.into(),
        }
    }
}

/// Parses `key=value` from `--set`; the value is read as a TOML value (number, boolean,
/// string, array, inline table), and as a plain string if it is none of those.
fn parse_override(spec: &str) -> Result<(String, toml::Value), String> {
    let (key, value) = spec
        .split_once('=')
        .ok_or_else(|| format!("--set {spec:?}: expected dotted.key=value"))?;
    let key = key.trim();
    if key.is_empty() || key.split('.').any(|p| p.trim().is_empty()) {
        return Err(format!(
            "--set {spec:?}: the key {key:?} is not a dotted key"
        ));
    }
    let value = value.trim();
    let parsed = toml::from_str::<toml::Table>(&format!("v = {value}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(value.to_string()));
    Ok((key.to_string(), parsed))
}

fn apply_override(table: &mut toml::Table, key: &str, value: toml::Value) -> Result<(), String> {
    let mut parts: Vec<&str> = key.split('.').collect();
    let last = parts.pop().expect("non-empty key");
    let mut t = table;
    for (i, p) in parts.iter().enumerate() {
        let entry = t
            .entry(p.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        t = entry
            .as_table_mut()
            .ok_or_else(|| format!("--set {key}: {} is not a table", parts[..=i].join(".")))?;
    }
    t.insert(last.to_string(), value);
    Ok(())
}

/// The keys of a `[[stage]]` table itself; any other key under `stage[K].` is one of the
/// stage's pair case file.
const STAGE_TABLE_KEYS: [&str; 3] = ["case", "set", "shaft"];

/// A `--set stage[K].rest=value` override, K the stage's number as gearkv names meshes (1 the
/// case's own pair, 2… its `[[stage]]` tables in file order): (K, rest), or None for a key
/// that does not start with `stage[`.
fn stage_override(key: &str) -> Option<Result<(usize, &str), String>> {
    let tail = key.strip_prefix("stage[")?;
    let parsed = (|| {
        let (index, rest) = tail.split_once(']')?;
        let rest = rest.strip_prefix('.').filter(|r| !r.is_empty())?;
        Some((index.trim().parse::<usize>().ok()?, rest))
    })();
    Some(parsed.ok_or_else(|| {
        "expected stage[K].dotted.key=value, K the stage's number (1 the case's own pair, 2… its [[stage]] tables in file order)".to_string()
    }))
}

/// Applies the override `value` (its text `text`) of stage K (`stage[K].rest`) to the
/// case table: K = 1 to the case's own keys, K ≥ 2 to `[[stage]]` table K − 1 (its `case`,
/// `set` and `shaft`) or, for any other key, to the overrides of its pair case file (its
/// `set`, after the file's own).
fn apply_stage_override(
    table: &mut toml::Table,
    (k, rest): (usize, &str),
    value: toml::Value,
    text: &str,
) -> Result<(), String> {
    let stages = table
        .get("stage")
        .and_then(toml::Value::as_array)
        .map_or(0, Vec::len);
    if k == 1 {
        return apply_override(table, rest, value);
    }
    let Some(entry) = k
        .checked_sub(2)
        .and_then(|i| table.get_mut("stage")?.as_array_mut()?.get_mut(i))
        .and_then(toml::Value::as_table_mut)
    else {
        return Err(format!(
            "there is no stage {k}: the case has {} stage{} (stage[1] is its own pair{})",
            stages + 1,
            if stages == 0 { "" } else { "s" },
            match stages {
                0 => String::new(),
                1 => ", stage[2] its [[stage]] table".into(),
                n => format!(
                    ", stage[2]…stage[{}] its [[stage]] tables in file order",
                    n + 1
                ),
            }
        ));
    };
    let first = rest.split('.').next().unwrap_or(rest);
    if STAGE_TABLE_KEYS.contains(&first) {
        return apply_override(entry, rest, value);
    }
    let set = entry
        .entry("set")
        .or_insert_with(|| toml::Value::Array(Vec::new()));
    set.as_array_mut()
        .ok_or_else(|| format!("stage {k}'s set is not an array"))?
        .push(toml::Value::String(format!("{rest}={text}")));
    Ok(())
}

/// Reads a case from `path` (or the built-in default) and applies `--set` overrides.
pub fn load(path: Option<&Path>, overrides: &[String]) -> Result<LoadedCase, CaseError> {
    let (source, text) = match path {
        // A bare name that is no file here names a shipped case.
        Some(p) if !p.exists() && p.parent().is_some_and(|d| d.as_os_str().is_empty()) => {
            match shipped::find(&p.to_string_lossy()) {
                Some((name, text)) => (Source::Shipped(name), text.to_string()),
                None => return Err(unreadable(p, "no such file, nor a shipped case")),
            }
        }
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|e| unreadable(p, e))?;
            (Source::File(p.to_path_buf()), text)
        }
        None => (Source::BuiltIn, default_case_text().to_string()),
    };
    parse(source, text, overrides)
}

/// The default case's text ([`DEFAULT_CASE_NAME`], shipped).
pub fn default_case_text() -> &'static str {
    shipped::find(DEFAULT_CASE_NAME)
        .expect("the default case is shipped")
        .1
}

/// The error for a case file `p` that cannot be read (`why`), naming the shipped cases.
fn unreadable(p: &Path, why: impl std::fmt::Display) -> CaseError {
    CaseError {
        source_name: p.display().to_string(),
        key: String::new(),
        line: None,
        overridden: false,
        message: format!(
            "cannot read the case file: {why} (shipped cases, by name from any folder: {}; `gearkv cases` lists them)",
            shipped::names()
        ),
    }
}

/// Parses case text (see [`load`]).
pub fn parse(source: Source, text: String, overrides: &[String]) -> Result<LoadedCase, CaseError> {
    let fail = |key: String, line: Option<usize>, overridden: bool, message: String| CaseError {
        source_name: source.to_string(),
        key,
        line,
        overridden,
        message,
    };
    // Parse the text as it is first, so that syntax and schema errors carry its lines.
    let direct: Result<Case, toml::de::Error> = toml::from_str(&text);
    let case = match (direct, overrides.is_empty()) {
        (Err(e), _) => {
            let line = e.span().map(|s| text[..s.start].matches('\n').count() + 1);
            let (key, line) = field_of(&text, line, e.message());
            return Err(fail(key, line, false, e.message().to_string()));
        }
        (Ok(case), true) => case,
        (Ok(_), false) => {
            let mut table: toml::Table = toml::from_str(&text).expect("parsed above");
            let mut keys = Vec::new();
            // The stages (≥ 2) that command-line overrides reach, with their keys.
            let mut stages: Vec<(usize, String)> = Vec::new();
            for spec in overrides {
                let (key, value) =
                    parse_override(spec).map_err(|m| fail(spec.clone(), None, true, m))?;
                match stage_override(&key) {
                    None => apply_override(&mut table, &key, value),
                    Some(Err(m)) => Err(m),
                    Some(Ok(stage)) => {
                        let text = spec.split_once('=').map_or("", |(_, v)| v.trim());
                        if stage.0 >= 2 {
                            stages.push((stage.0, key.clone()));
                        }
                        apply_stage_override(&mut table, stage, value, text)
                    }
                }
                .map_err(|m| fail(key.clone(), None, true, m))?;
                keys.push(key);
            }
            let case: Case =
                toml::Value::Table(table)
                    .try_into()
                    .map_err(|e: toml::de::Error| {
                        fail(keys.join(", "), None, true, e.message().to_string())
                    })?;
            let loaded = finish(source, text, case, keys)?;
            // A stage's overrides are checked now, not when the train is resolved: the stage's
            // case loads with them (unknown keys and out-of-range values named).
            for (k, _) in &stages {
                if let Err(e) = loaded.stage_case(k - 2) {
                    let keys: Vec<&str> = stages
                        .iter()
                        .filter(|(j, _)| j == k)
                        .map(|(_, key)| key.as_str())
                        .collect();
                    return Err(CaseError {
                        source_name: loaded.source.to_string(),
                        key: keys.join(", "),
                        line: None,
                        overridden: true,
                        message: e.message,
                    });
                }
            }
            return Ok(loaded);
        }
    };
    finish(source, text, case, Vec::new())
}

/// A table's validation error names its field first (`z1 (pinion teeth) = 0 is outside …`)
/// while TOML locates the table: the key and line of that field within the table, if found.
fn field_of(text: &str, line: Option<usize>, message: &str) -> (String, Option<usize>) {
    let field = message.split([' ', '(']).next().unwrap_or("");
    let (Some(start), true) = (
        line,
        !field.is_empty() && field.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'),
    ) else {
        return (String::new(), line);
    };
    let lines: Vec<&str> = text.lines().collect();
    let table = lines.get(start.saturating_sub(1)).and_then(|l| {
        l.trim()
            .strip_prefix('[')?
            .strip_suffix(']')
            .map(str::to_string)
    });
    for (i, l) in lines.iter().enumerate().skip(start) {
        let l = l.split('#').next().unwrap_or("").trim();
        if l.starts_with('[') {
            break;
        }
        if l.split('=').next().map(str::trim) == Some(field) {
            let key = table.map_or(field.to_string(), |t| format!("{t}.{field}"));
            return (key, Some(i + 1));
        }
    }
    (String::new(), line)
}

fn finish(
    source: Source,
    text: String,
    case: Case,
    overrides: Vec<String>,
) -> Result<LoadedCase, CaseError> {
    let loaded = LoadedCase {
        case,
        source,
        text,
        overrides,
    };
    loaded
        .case
        .validate()
        .map_err(|(key, msg)| loaded.error(&key, msg))?;
    Ok(loaded)
}

#[cfg(test)]
mod tests {
    /// A drawn pair's TE names its sample fully: an LHS sample needs its study's N, and the
    /// index must be in it; the error names the key.
    #[test]
    fn a_drawn_pair_is_named_within_its_study() {
        let set = |s: &str| {
            parse(
                Source::BuiltIn,
                default_case_text().to_string(),
                &[format!("te.sample={s}")],
            )
        };
        assert!(set("{ seed = 1, index = 3 }").is_ok());
        let e = set("{ seed = 1, index = 3, sampling = \"lhs\" }").unwrap_err();
        assert_eq!(e.key, "te.sample");
        assert!(e.to_string().contains("needs samples = N"), "{e}");
        let e = set("{ seed = 1, index = 8, samples = 8 }").unwrap_err();
        assert!(
            e.to_string()
                .contains("index 8 is not a sample of a study of samples = 8 (0…7)"),
            "{e}"
        );
    }

    use super::*;

    #[test]
    fn the_built_in_case_loads() {
        let c = load(None, &[]).unwrap();
        assert_eq!(c.case.pair.z1, 20);
    }

    #[test]
    fn unknown_keys_are_rejected_with_their_line() {
        let text = default_case_text().replacen("[mesh]\n", "[mesh]\nbacklash_typo = 1.0\n", 1);
        let line = text
            .lines()
            .position(|l| l.starts_with("backlash_typo"))
            .unwrap()
            + 1;
        let e = parse(Source::BuiltIn, text, &[]).unwrap_err();
        assert_eq!(e.line, Some(line), "{e}");
        assert!(e.message.contains("backlash_typo"), "{e}");
    }

    #[test]
    fn out_of_range_values_name_file_key_and_line() {
        let text = default_case_text().to_string();
        let e = parse(
            Source::BuiltIn,
            text.clone(),
            &["mesh.damping_ratio=-0.5".into()],
        )
        .unwrap_err();
        assert_eq!(e.key, "mesh.damping_ratio");
        assert!(e.overridden);
        assert_eq!(e.line, locate::line_of(&text, "mesh.damping_ratio"));
        assert!(e.line.is_some());
        assert!(e.to_string().contains("mesh.damping_ratio"), "{e}");
    }

    /// `--set stage[K].key=value` reaches stage K of a train (1 the case's own pair, 2… its
    /// `[[stage]]` tables): the stage's case changes, the other stage's keys do not; a stage
    /// that does not exist and an unknown key under a stage are named.
    #[test]
    fn overrides_reach_every_stage_of_a_train() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/ev_gearbox.toml");
        let base = load(Some(&path), &[]).unwrap();
        let set = load(Some(&path), &["stage[2].te.model=none".into()]).unwrap();
        let te = |c: &LoadedCase| {
            let stage = c.stage_case(0).unwrap();
            (
                serde_json::to_string(&c.case.te).unwrap(),
                serde_json::to_string(&stage.case.te).unwrap(),
            )
        };
        let ((own, stage), (own_set, stage_set)) = (te(&base), te(&set));
        assert_eq!(own, own_set, "stage 1's TE is untouched");
        assert!(
            stage.contains("fourier") && stage_set.contains("none"),
            "{stage_set}"
        );
        // stage[1] is the case's own pair: the same as the key without the prefix.
        let one = load(Some(&path), &["stage[1].te.model=none".into()]).unwrap();
        assert!(serde_json::to_string(&one.case.te)
            .unwrap()
            .contains("none"));
        assert_eq!(te(&one).1, stage, "stage 2's TE is untouched");
        // A [[stage]] table's own key (its shaft), and a stage's later override wins.
        let shaft = load(
            Some(&path),
            &[
                "stage[2].shaft.stiffness_nm_per_rad=5e4".into(),
                "stage[2].mesh.damping_ratio=0.1".into(),
                "stage[2].mesh.damping_ratio=0.08".into(),
            ],
        )
        .unwrap();
        assert_eq!(shaft.case.stage[0].shaft.stiffness_nm_per_rad, 5e4);
        assert_eq!(shaft.stage_case(0).unwrap().case.mesh.damping_ratio, 0.08);
        for (spec, words) in [
            (
                "stage[3].te.model=none",
                vec!["stage[3].te.model", "no stage 3", "has 2 stages"],
            ),
            ("stage[0].te.model=none", vec!["no stage 0", "has 2 stages"]),
            ("stage[x].te.model=none", vec!["stage[K]"]),
            (
                "stage[2].te.modle=none",
                vec!["stage[2].te.modle", "stage 2", "modle"],
            ),
            (
                "stage[2].shaft.stiffness_nm_per_rad=-1",
                vec!["stage[2].shaft.stiffness_nm_per_rad"],
            ),
        ] {
            let e = load(Some(&path), &[spec.into()]).unwrap_err();
            let text = e.to_string();
            assert!(words.iter().all(|w| text.contains(w)), "{spec}: {text}");
        }
        // Out-of-range values of a stage's [[stage]] table name its line.
        let e = load(
            Some(&path),
            &["stage[2].shaft.damping_nm_s_per_rad=-1".into()],
        )
        .unwrap_err();
        assert_eq!(
            e.line,
            locate::line_of(&base.text, "stage[2].shaft.damping_nm_s_per_rad")
        );
        assert!(e.line.is_some(), "{e}");
    }

    #[test]
    fn overrides_set_nested_values() {
        let c = load(None, &["operating.pinion_speed_rpm=30000".into()]).unwrap();
        assert_eq!(c.case.operating.pinion_speed_rpm, 30000.0);
        assert!(load(None, &["nonsense".into()]).is_err());
        assert!(load(None, &["operating.pinion_speed_rpm=\"fast\"".into()]).is_err());
    }
}
