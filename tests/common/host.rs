//! A minimal in-process FMI host for tests: callbacks that collect log messages.
#![allow(dead_code)]

use arcc::fmi2::ffi::*;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

/// Messages received by the logger, as (status, category, message).
pub type Log = Mutex<Vec<(i32, String, String)>>;

/// The receiving end of the logger. The export layer always calls the logger as
/// `logger(env, name, status, category, "%s", message)`, so the one variadic argument is the
/// message pointer; on the x86-64 System V and AArch64 Linux ABIs a variadic pointer argument
/// travels in the same register as a sixth fixed one, which is what this relies on.
unsafe extern "C" fn collect(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    _fmt: fmi2String,
    message: *const c_char,
) {
    let log = &*(env as *const Log);
    let cat = CStr::from_ptr(category).to_string_lossy().into_owned();
    let msg = CStr::from_ptr(message).to_string_lossy().into_owned();
    log.lock().unwrap().push((status, cat, msg));
}

/// Callbacks that push every message into `log`.
pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        *const c_char,
    );
    // SAFETY: see `collect` for the calling-convention argument.
    let logger: fmi2CallbackLogger =
        unsafe { std::mem::transmute::<Option<Fixed>, fmi2CallbackLogger>(Some(collect)) };
    fmi2CallbackFunctions {
        logger,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log as *const Log as *mut c_void,
    }
}

/// A C string that lives for the test.
pub fn cstr(s: &str) -> CString {
    CString::new(s).unwrap()
}

/// True when some logged message contains all of `parts`.
pub fn logged(log: &Log, status: fmi2Status, parts: &[&str]) -> bool {
    log.lock()
        .unwrap()
        .iter()
        .any(|(s, _, m)| *s == status && parts.iter().all(|p| m.contains(p)))
}
