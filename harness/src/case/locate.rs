//! Finds the line of a dotted key in TOML text, for error messages. Handles the forms case
//! files use: `[table]` / `[a.b]` headers, `key = value`, one level of inline tables, and
//! `[[stage]]` tables, named `stage[K]` by their stage number (K = 2 for the first: stage 1 is
//! the case's own pair, as gearkv numbers meshes).

/// 1-based line of `dotted` (e.g. `mesh.damping_ratio`), if it appears.
pub fn line_of(text: &str, dotted: &str) -> Option<usize> {
    let mut table = String::new();
    let mut best = None;
    // The deepest table holding the key, if the key itself is missing: (its name's length, line).
    let mut parent: Option<(usize, Option<usize>)> = None;
    let mut arrays: std::collections::HashMap<String, usize> = Default::default();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if let Some(header) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            table = header.trim_matches(['[', ']']).trim().to_string();
            if line.starts_with("[[") {
                let k = arrays.entry(table.clone()).or_insert(0);
                *k += 1;
                // Stages count from 2: stage 1 is the case's own pair.
                let number = if table == "stage" { *k + 1 } else { *k };
                table = format!("{table}[{number}]");
            }
            if table == dotted {
                best = Some(i + 1);
            }
            continue;
        }
        let Some((key, value)) = line.split_once('=') else {
            continue;
        };
        let full = if table.is_empty() {
            key.trim().to_string()
        } else {
            format!("{table}.{}", key.trim())
        };
        if full == dotted {
            return Some(i + 1);
        }
        // `key = { a = 1, b = 2 }`: the inner keys live on this line.
        if value.trim_start().starts_with('{') && dotted.starts_with(&format!("{full}.")) {
            best = Some(i + 1);
        }
        // The parent table's line is the best we know for a key that is missing.
        if dotted.starts_with(&format!("{table}."))
            && !table.is_empty()
            && parent.is_none_or(|p| table.len() > p.0)
        {
            let line = if let Some((array, _)) = table.split_once('[') {
                // This array table's header: the last one before this line.
                let header = format!("[[{array}]]");
                text.lines()
                    .take(i)
                    .enumerate()
                    .filter(|(_, l)| l.trim() == header)
                    .last()
                    .map(|(p, _)| p + 1)
            } else {
                text.lines()
                    .position(|l| l.trim() == format!("[{table}]"))
                    .map(|p| p + 1)
            };
            parent = Some((table.len(), line));
        }
    }
    best.or(parent.and_then(|p| p.1))
}

#[cfg(test)]
mod tests {
    #[test]
    fn finds_keys_in_tables_and_inline_tables() {
        let t = "a = 1\n[mesh]\n# comment\nzeta = 2\n[drive]\nshaft = { k = 1 }\n";
        assert_eq!(super::line_of(t, "a"), Some(1));
        assert_eq!(super::line_of(t, "mesh.zeta"), Some(4));
        assert_eq!(super::line_of(t, "drive.shaft.k"), Some(6));
        assert_eq!(super::line_of(t, "mesh.missing"), Some(2));
        let t =
            "[pair]\nz1 = 1\n[[stage]]\ncase = \"a\"\n[[stage]]\ncase = \"b\"\nshaft = { k = 1 }\n";
        assert_eq!(super::line_of(t, "stage[2].case"), Some(4));
        assert_eq!(super::line_of(t, "stage[3].case"), Some(6));
        assert_eq!(super::line_of(t, "stage[3].shaft.k"), Some(7));
        assert_eq!(super::line_of(t, "stage[3].set"), Some(5));
        let t = "[structure]\nx = 1\n[[structure.shaft]]\nname = \"a\"\n[[structure.shaft]]\nname = \"b\"\n";
        assert_eq!(super::line_of(t, "structure.shaft[2].name"), Some(6));
        assert_eq!(super::line_of(t, "structure.shaft[1].sections"), Some(3));
    }
}
