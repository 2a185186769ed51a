//! The importer's logger (FMI 3.0 `fmi3LogMessageCallback`), the statuses
//! and the log categories. Errors, discards and warnings are always passed
//! to the callback (the importer needs them to say why a call failed);
//! debug logging (`loggingOn`) adds nothing more here, the FMU has no events.

use std::ffi::{CString, c_char, c_void};

/// fmi3Status (FMI 3.0 §2.2.3).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// All well.
    Ok = 0,
    /// Done, with something the importer should read in the log.
    Warning = 1,
    /// The step was not completed (the model failed); the instance is kept.
    Discard = 2,
    /// The call was refused (bad input, wrong state); see the log.
    Error = 3,
    /// The instance cannot go on.
    Fatal = 4,
}

/// `fmi3LogMessageCallback`.
pub type LogFn = unsafe extern "C" fn(
    env: *mut c_void,
    status: Status,
    category: *const c_char,
    message: *const c_char,
);

/// The log categories of the model description: name, meaning.
pub const CATEGORIES: [(&str, &str); 3] = [
    (
        "logStatusWarning",
        "warnings: adjustments the model made to the data",
    ),
    (
        "logStatusDiscard",
        "a step the model failed (capsized, diverged, ...)",
    ),
    (
        "logStatusError",
        "a refused call: bad value reference, value or state",
    ),
];

/// The category of a status.
fn category(status: Status) -> &'static str {
    match status {
        Status::Warning => CATEGORIES[0].0,
        Status::Discard => CATEGORIES[1].0,
        _ => CATEGORIES[2].0,
    }
}

/// Where messages go.
#[derive(Debug)]
pub struct Logger {
    /// The callback, if the importer gave one.
    pub callback: Option<LogFn>,
    /// The importer's pointer handed back with every message.
    pub env: *mut c_void,
}

impl Logger {
    /// Pass `message` with `status` to the importer (nothing without a callback).
    pub fn log(&self, status: Status, message: &str) {
        let Some(f) = self.callback else {
            return;
        };
        let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
        let cat = CString::new(category(status)).unwrap_or_default();
        // SAFETY: the importer's callback, with NUL-terminated strings that
        // live across the call (FMI 3.0 §2.3.1).
        unsafe { f(self.env, status, cat.as_ptr(), text.as_ptr()) };
    }
}
