//! The C types of the FMI 2.0 standard (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`).
//!
//! Written out by hand from the FMI 2.0.4 specification (section 2.1) rather than taken from
//! `fmi-sys`, whose bindgen build step would need libclang on every machine that builds an FMU.
//! Enumerations that cross the ABI are plain `c_int`s so that an out-of-range value coming from
//! a host is a checked error, not undefined behaviour.
#![allow(non_camel_case_types, non_upper_case_globals)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the instance handle handed to the host.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the host's opaque pointer passed back to its callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: an opaque snapshot of an instance.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean` (`fmi2True` = 1, `fmi2False` = 0).
pub type fmi2Boolean = c_int;
/// `fmi2Char`.
pub type fmi2Char = c_char;
/// `fmi2String`.
pub type fmi2String = *const c_char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;
/// `fmi2Status`, one of the `fmi2OK` … `fmi2Pending` constants.
pub type fmi2Status = c_int;
/// `fmi2Type`, `fmi2ModelExchange` or `fmi2CoSimulation`.
pub type fmi2Type = c_int;
/// `fmi2StatusKind`.
pub type fmi2StatusKind = c_int;

/// `fmi2True`.
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2False`.
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2OK`.
pub const fmi2OK: fmi2Status = 0;
/// `fmi2Warning`.
pub const fmi2Warning: fmi2Status = 1;
/// `fmi2Discard`.
pub const fmi2Discard: fmi2Status = 2;
/// `fmi2Error`.
pub const fmi2Error: fmi2Status = 3;
/// `fmi2Fatal`.
pub const fmi2Fatal: fmi2Status = 4;
/// `fmi2Pending`.
pub const fmi2Pending: fmi2Status = 5;

/// `fmi2ModelExchange`.
pub const fmi2ModelExchange: fmi2Type = 0;
/// `fmi2CoSimulation`.
pub const fmi2CoSimulation: fmi2Type = 1;

/// `fmi2DoStepStatus`.
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const fmi2PendingStatus: fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const fmi2Terminated: fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: variadic, printf-style. We always pass `"%s"` and the message.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
/// `fmi2CallbackAllocateMemory`.
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory`.
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// `fmi2StepFinished`.
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// `fmi2CallbackFunctions`, passed by the host to `fmi2Instantiate`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// The host's logger; may be NULL.
    pub logger: fmi2CallbackLogger,
    /// Memory allocator (unused: we declare `canNotUseMemoryManagementFunctions`).
    pub allocate_memory: fmi2CallbackAllocateMemory,
    /// Memory release (unused).
    pub free_memory: fmi2CallbackFreeMemory,
    /// Asynchronous step notification (unused: steps are synchronous).
    pub step_finished: fmi2StepFinished,
    /// Handed back to every callback.
    pub component_environment: fmi2ComponentEnvironment,
}

/// The string `fmi2GetTypesPlatform` returns.
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// The string `fmi2GetVersion` returns.
pub const VERSION: &std::ffi::CStr = c"2.0";
