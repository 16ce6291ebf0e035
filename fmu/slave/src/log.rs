//! Log categories and the call into the importer's variadic logger.

use std::ffi::CString;

use crate::ffi::fmi3::{Fmi3InstanceEnvironment, Fmi3LogMessageCallback};
use crate::ffi::{Fmi2CallbackFunctions, Status};

/// The importer's logger: FMI 2.0's variadic callback (in its callback struct) or FMI 3.0's
/// `logMessage` with its instance environment.
#[derive(Clone, Copy)]
pub enum Logger {
    Fmi2(Fmi2CallbackFunctions),
    Fmi3 {
        environment: Fmi3InstanceEnvironment,
        log_message: Fmi3LogMessageCallback,
    },
}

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

/// Calls the importer's logger. FMI 2.0: with the copied instance name, `componentEnvironment`
/// passed back unchanged, and the message as the argument of a `"%s"` format (never as the
/// format). FMI 3.0: with the instance environment, and the instance name leading the message
/// (its logger has no name argument).
pub(crate) fn emit(
    logger: &Logger,
    instance_name: &CString,
    status: Status,
    category: Category,
    message: &str,
) {
    let callbacks = match logger {
        Logger::Fmi2(callbacks) => callbacks,
        Logger::Fmi3 {
            environment,
            log_message: Some(log),
        } => {
            let category = c_string(category.name());
            let message = c_string(&format!("{}: {message}", instance_name.to_string_lossy()));
            // SAFETY: the importer's logMessage, called as fmi3LogMessageCallback is declared,
            // with NUL-terminated strings that outlive the call.
            unsafe {
                log(
                    *environment,
                    status as i32,
                    category.as_ptr(),
                    message.as_ptr(),
                )
            };
            return;
        }
        Logger::Fmi3 { .. } => return,
    };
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
