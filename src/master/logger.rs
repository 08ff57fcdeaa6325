//! The host side of the FMI logger: `logger.c` formats the variadic message and calls
#![allow(non_upper_case_globals)]
//! `sink` with the finished text. Each instance keeps its last messages so that an error
//! can quote what the FMU said.

use crate::fmi2::ffi::*;
use std::collections::VecDeque;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

extern "C" {
    /// The variadic logger compiled from `src/master/logger.c`.
    fn arcc_master_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        fmt: *const c_char,
        ...
    );
}

/// How many messages an instance keeps.
const KEPT: usize = 8;

/// The component environment handed to an FMU. `sink` must stay the first field: the C side
/// reads it from there.
#[repr(C)]
pub struct LogEnv {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    /// Messages at or above this status are echoed to stderr.
    pub echo_from: fmi2Status,
    /// The last messages, oldest first, as `[status] category: text`.
    pub recent: Mutex<VecDeque<String>>,
    /// The instance name, for FMI 3.0 messages (whose callback does not pass it).
    name: String,
}

fn status_name(s: fmi2Status) -> &'static str {
    match s {
        fmi2OK => "OK",
        fmi2Warning => "Warning",
        fmi2Discard => "Discard",
        fmi2Error => "Error",
        fmi2Fatal => "Fatal",
        fmi2Pending => "Pending",
        _ => "?",
    }
}

unsafe fn text<'a>(p: *const c_char) -> std::borrow::Cow<'a, str> {
    if p.is_null() {
        "".into()
    } else {
        CStr::from_ptr(p).to_string_lossy()
    }
}

/// Called by `logger.c` with the formatted message.
unsafe extern "C" fn sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let env = &*(env as *const LogEnv);
    env.record(&text(instance), status, &text(category), &text(message));
}

/// The FMI 3.0 `fmi3LogMessageCallback`: the message comes formatted, and the instance is
/// named by the environment.
pub(crate) unsafe extern "C" fn sink3(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    let env = &*(env as *const LogEnv);
    env.record(&env.name, status, &text(category), &text(message));
}

impl LogEnv {
    /// A boxed environment (its address is handed to the FMU and must not move).
    pub fn new(echo_from: fmi2Status) -> Box<Self> {
        Self::named(echo_from, "")
    }

    /// A boxed environment of the instance `name` (FMI 3.0 messages are tagged with it).
    pub fn named(echo_from: fmi2Status, name: &str) -> Box<Self> {
        Box::new(Self {
            sink,
            echo_from,
            recent: Mutex::new(VecDeque::new()),
            name: name.to_string(),
        })
    }

    /// Keeps one message (and echoes it to stderr at or above `echo_from`). The FMI 2.0 and
    /// 3.0 status codes agree from OK (0) to Fatal (4).
    fn record(&self, instance: &str, status: c_int, category: &str, message: &str) {
        let line = format!("[{}] {category}: {message}", status_name(status));
        if status >= self.echo_from {
            eprintln!("{instance}: {line}");
        }
        if let Ok(mut q) = self.recent.lock() {
            if q.len() == KEPT {
                q.pop_front();
            }
            q.push_back(line);
        }
    }

    /// The callback table for fmi2Instantiate.
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        // SAFETY: the C function has exactly the fmi2CallbackLogger signature.
        let logger: unsafe extern "C" fn(
            fmi2ComponentEnvironment,
            fmi2String,
            fmi2Status,
            fmi2String,
            fmi2String,
            ...
        ) = arcc_master_logger;
        fmi2CallbackFunctions {
            logger: Some(logger),
            allocate_memory: Some(alloc),
            free_memory: Some(free),
            step_finished: None,
            component_environment: self as *const LogEnv as *mut c_void,
        }
    }

    /// The kept messages as a sentence tail (`": msg; msg"`), empty if none; clears them.
    pub fn take_tail(&self) -> String {
        let mut q = match self.recent.lock() {
            Ok(q) => q,
            Err(p) => p.into_inner(),
        };
        if q.is_empty() {
            return String::new();
        }
        let joined: Vec<String> = q.drain(..).collect();
        format!(" (FMU log: {})", joined.join("; "))
    }
}

extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

unsafe extern "C" fn alloc(n: usize, size: usize) -> *mut c_void {
    calloc(n, size)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fmi3_messages_are_kept_and_a_null_environment_is_ignored() {
        // echo_from above Fatal: nothing is echoed to stderr by the test.
        let env = LogEnv::named(5, "engine");
        let p = &*env as *const LogEnv as *mut c_void;
        // SAFETY: `p` points to a live LogEnv; the strings are NUL-terminated.
        unsafe {
            sink3(p, 3, c"logStatusError".as_ptr(), c"bad input".as_ptr());
            sink3(std::ptr::null_mut(), 3, c"x".as_ptr(), c"lost".as_ptr());
        }
        assert_eq!(
            env.take_tail(),
            " (FMU log: [Error] logStatusError: bad input)"
        );
        assert_eq!(env.take_tail(), "");
    }
}
