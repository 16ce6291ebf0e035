//! A GUID derived from the variable table, so that it changes whenever the table does.

use crate::VariableTable;

/// FNV-1a over `bytes`, from `seed`.
fn fnv1a64(seed: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(seed, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The GUID of a model: a 128-bit hash of its name, version and every variable's declaration,
/// formatted as `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
pub fn guid_of(table: &VariableTable) -> String {
    let canonical = format!("{:?}|{:?}", table.info, table.vars);
    let a = fnv1a64(0xcbf2_9ce4_8422_2325, canonical.as_bytes());
    let b = fnv1a64(0x84222325_cbf29ce4 ^ a, canonical.as_bytes());
    let hex = format!("{a:016x}{b:016x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}
