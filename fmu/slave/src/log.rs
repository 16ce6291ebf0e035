//! Log categories and the call into the importer's variadic logger.

use std::ffi::CString;

use crate::ffi::{Fmi2CallbackFunctions, Status};

/// The log categories every FMU of this layer declares (names as in its LogCategories).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Error,
    Warning,
    Events,
}

impl Category {
    pub const ALL: [Category; 3] = [Category::Error, Category::Warning, Category::Events];

    /// The category's name, as declared in every table's LogCategories.
    pub fn name(self) -> &'static str {
        model_description::SLAVE_LOG_CATEGORIES[self.index()].0
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }

    pub(crate) fn index(self) -> usize {
        self as usize
    }
}

/// Interior NULs would truncate a C string: replace them.
fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

/// Calls the importer's logger with the copied instance name, `componentEnvironment` passed
/// back unchanged, and the message as the argument of a `"%s"` format (never as the format).
pub(crate) fn emit(
    callbacks: &Fmi2CallbackFunctions,
    instance_name: &CString,
    status: Status,
    category: Category,
    message: &str,
) {
    let Some(logger) = callbacks.logger else {
        return;
    };
    let category = c_string(category.name());
    let message = c_string(message);
    // SAFETY: the logger is the importer's function, called as fmi2CallbackLogger is declared;
    // every string is a valid NUL-terminated C string that outlives the call.
    unsafe {
        logger(
            callbacks.component_environment,
            instance_name.as_ptr(),
            status as i32,
            category.as_ptr(),
            c"%s".as_ptr(),
            message.as_ptr(),
        );
    }
}
