//! Resolving a binary's FMI functions once, into a table of typed pointers: one macro for both
//! FMI versions, so each table is only its list of (field, type, symbol).

use std::path::Path;

use crate::Error;

/// The symbol `name` of `lib` as the function-pointer type `T`.
///
/// # Safety
/// `T` must be the function-pointer type the FMI standard gives `name` (the `*TYPE` aliases of
/// `fmi2-types`), and the pointer may only be used while `lib` stays loaded.
pub(crate) unsafe fn symbol<T: Copy>(
    lib: &libloading::Library,
    path: &Path,
    name: &'static str,
) -> Result<T, Error> {
    // SAFETY: the caller's contract above.
    unsafe { lib.get::<T>(name.as_bytes()) }
        .map(|s| *s)
        .map_err(|source| Error::MissingSymbol {
            library: path.to_path_buf(),
            symbol: name,
            source,
        })
}

/// A `Copy` struct of function pointers and its `resolve(lib, path)`, which looks up every
/// symbol and names the first one missing.
macro_rules! function_table {
    ($(#[$doc:meta])* $name:ident { $($field:ident: $ty:ty = $symbol:literal,)* }) => {
        $(#[$doc])*
        #[derive(Clone, Copy)]
        pub struct $name {
            $(pub $field: $ty,)*
        }

        impl $name {
            /// Resolves every function; the first one missing is named in the error.
            pub fn resolve(
                lib: &libloading::Library,
                path: &std::path::Path,
            ) -> Result<Self, crate::Error> {
                Ok($name {
                    // SAFETY: each field's type is the standard's function type of its symbol
                    // (fmi2-types); the table lives in `fmu::Inner` next to `lib`, which stays
                    // loaded as long as the table does.
                    $($field: unsafe { crate::symbols::symbol::<$ty>(lib, path, $symbol)? },)*
                })
            }
        }
    };
}
pub(crate) use function_table;
