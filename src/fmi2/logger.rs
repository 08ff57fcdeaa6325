//! Messages to the host through the FMI logger callback, with the standard log categories.
//! Nothing here writes to stderr.
#![allow(non_upper_case_globals)]

use super::ffi::*;
use std::ffi::CString;

/// The log categories declared in every modelDescription.xml, in order.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Initialization, steps and state changes"),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusDiscard", "Calls that return fmi2Discard"),
    ("logStatusError", "Calls that return fmi2Error"),
    ("logStatusFatal", "Calls that return fmi2Fatal"),
    ("logAll", "Everything"),
];

/// The category a status is logged under.
pub fn category_for(status: fmi2Status) -> &'static str {
    match status {
        fmi2Warning => "logStatusWarning",
        fmi2Discard => "logStatusDiscard",
        fmi2Error => "logStatusError",
        fmi2Fatal => "logStatusFatal",
        _ => "logEvents",
    }
}

/// The logging side of an instance: the host's callback and which categories are on.
#[derive(Clone)]
pub struct Logger {
    callbacks: fmi2CallbackFunctions,
    instance_name: CString,
    /// Debug logging switched on by the host.
    pub logging_on: bool,
    /// One flag per entry of [`LOG_CATEGORIES`].
    pub enabled: [bool; LOG_CATEGORIES.len()],
}

// SAFETY: the callback table holds plain function pointers and the host's environment
// pointer; FMI requires the host to accept calls on whichever thread it calls the FMU from.
unsafe impl Send for Logger {}

impl Logger {
    /// A logger for `instance_name` using the host's callbacks.
    pub fn new(callbacks: fmi2CallbackFunctions, instance_name: &str, logging_on: bool) -> Self {
        let instance_name = CString::new(instance_name.replace('\0', "?")).unwrap_or_default();
        Self {
            callbacks,
            instance_name,
            logging_on,
            enabled: [true; LOG_CATEGORIES.len()],
        }
    }

    /// Sends `message`. Warnings, discards, errors and fatals always go out (the host needs
    /// them to understand the status); fmi2OK events only when debug logging is on and the
    /// `logEvents` category is enabled.
    pub fn log(&self, status: fmi2Status, message: &str) {
        let category = category_for(status);
        if status == fmi2OK {
            let idx = LOG_CATEGORIES.iter().position(|(c, _)| *c == category);
            let on = idx.map(|i| self.enabled[i]).unwrap_or(false);
            if !self.logging_on || !on {
                return;
            }
        }
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let category = CString::new(category).unwrap_or_default();
        let text = CString::new(message.replace('\0', "?")).unwrap_or_default();
        // SAFETY: a host-supplied logger; every pointer is a valid NUL-terminated string that
        // outlives the call, and "%s" keeps the message from being read as a format string.
        unsafe {
            logger(
                self.callbacks.component_environment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            );
        }
    }
}
