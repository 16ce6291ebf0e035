//! The case files shipped in `harness/cases/`, built into the binary so that `--case NAME`
//! finds them from any folder (`gearkv cases` lists them; a test checks the list against the
//! folder).

/// `(file, include_str!(cases/file))`.
macro_rules! shipped {
    ($file:literal) => {
        ($file, include_str!(concat!("../../cases/", $file)))
    };
}

/// (file name, text) of every shipped case, in name order.
pub const SHIPPED: &[(&str, &str)] = &[
    shipped!("adams_30_70_runup.toml"),
    shipped!("aviation_no3_adams.toml"),
    shipped!("aviation_no3_rated.toml"),
    shipped!("ev_gearbox.toml"),
    shipped!("ev_gearbox_6dof.toml"),
    shipped!("ev_gearbox_stage2.toml"),
    shipped!("helical_demo.toml"),
    shipped!("multibody_55_75.toml"),
    shipped!("nasa_gear_noise_rig.toml"),
    shipped!("seed002_lateral.toml"),
    shipped!("two_stage_demo.toml"),
];

/// A case's name: its file name without `.toml`.
pub fn name(file: &str) -> &str {
    file.strip_suffix(".toml").unwrap_or(file)
}

/// The shipped case `name` (its file name, with or without `.toml`): (file name, text).
pub fn find(wanted: &str) -> Option<(&'static str, &'static str)> {
    SHIPPED
        .iter()
        .find(|(file, _)| name(file) == name(wanted))
        .copied()
}

/// The shipped cases' names, comma-separated, for error messages.
pub fn names() -> String {
    SHIPPED
        .iter()
        .map(|(file, _)| name(file))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A case's title: its leading comment's first sentence (up to the first ". " or ":"), on one
/// line.
pub fn title(text: &str) -> String {
    let lead: Vec<&str> = text
        .lines()
        .map_while(|l| l.strip_prefix('#'))
        .map(str::trim)
        .take_while(|l| !l.is_empty())
        .collect();
    let joined = lead.join(" ");
    let end = [joined.find(". "), joined.find(':')]
        .into_iter()
        .flatten()
        .min()
        .unwrap_or(joined.len());
    joined[..end].trim_end_matches('.').to_string()
}
