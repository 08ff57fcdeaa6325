//! One instantiated FMU, with safe calls that turn every status into a typed result.
#![allow(non_upper_case_globals)]

use super::error::{MasterError, Result};
use super::fmu::Fmu;
use super::logger::LogEnv;
use crate::fmi2::ffi::*;
use std::ffi::CString;
use std::sync::Arc;

/// The outcome of a call that did not fail.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// fmi2OK or fmi2Warning.
    Ok,
    /// fmi2Discard.
    Discard,
}

/// The name of an fmi2Status.
pub fn status_name(s: fmi2Status) -> &'static str {
    match s {
        fmi2OK => "fmi2OK",
        fmi2Warning => "fmi2Warning",
        fmi2Discard => "fmi2Discard",
        fmi2Error => "fmi2Error",
        fmi2Fatal => "fmi2Fatal",
        fmi2Pending => "fmi2Pending",
        _ => "an unknown status",
    }
}

/// An instance of an [`Fmu`]. Dropping it frees the instance, unless it returned fmi2Fatal
/// (then no further call is made, as the standard requires).
pub struct Instance {
    /// The instance name (the SSP component name).
    pub name: String,
    /// The FMU.
    pub fmu: Arc<Fmu>,
    component: fmi2Component,
    env: Box<LogEnv>,
    callbacks: Box<fmi2CallbackFunctions>,
    /// Set once a call returned fmi2Fatal, or fmi2Error: no further calls but freeing.
    pub fatal: bool,
    /// Set once a call returned fmi2Error.
    pub errored: bool,
    /// Simulation time of the current call, for error messages.
    pub time_s: f64,
}

// SAFETY: FMI 2.0 instances may be called from any thread as long as one thread at a time
// calls each instance; `&mut self` on every call guarantees that.
unsafe impl Send for Instance {}

impl Instance {
    /// fmi2Instantiate (co-simulation, not visible, logging off). `echo_from` selects which
    /// FMU log messages go to stderr.
    pub fn new(fmu: Arc<Fmu>, name: &str, echo_from: fmi2Status) -> Result<Self> {
        let Some(lib) = fmu.library.as_ref() else {
            return Err(MasterError::Setting(format!(
                "{}: opened for its description only, so it cannot be instantiated",
                fmu.path.display()
            )));
        };
        let env = LogEnv::new(echo_from);
        let callbacks = Box::new(env.callbacks());
        let cname = CString::new(name)
            .map_err(|_| MasterError::Setting(format!("instance name `{name}` contains NUL")))?;
        let guid = CString::new(fmu.description.guid.as_str()).unwrap_or_default();
        let res = CString::new(fmu.resource_uri.as_str()).unwrap_or_default();
        // SAFETY: every pointer is valid for the call; the callback table and the environment
        // live in the Instance, as long as the FMU instance (FMI 2.0 lets it keep them).
        let component = unsafe {
            (lib.instantiate)(
                cname.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                res.as_ptr(),
                &*callbacks,
                fmi2False,
                fmi2False,
            )
        };
        if component.is_null() {
            let log = env.take_tail();
            if log.to_lowercase().contains("guid") {
                return Err(MasterError::GuidMismatch {
                    path: fmu.path.clone(),
                    guid: fmu.description.guid.clone(),
                    log,
                });
            }
            return Err(MasterError::InstantiateFailed {
                path: fmu.path.clone(),
                instance: name.to_string(),
                log,
            });
        }
        Ok(Self {
            name: name.to_string(),
            fmu,
            component,
            env,
            callbacks,
            fatal: false,
            errored: false,
            time_s: 0.0,
        })
    }

    /// The bound functions; [`Instance::new`] refuses an FMU without them.
    #[inline(always)]
    fn lib(&self) -> &super::library::Library {
        match self.fmu.library.as_ref() {
            Some(l) => l,
            None => unreachable!("Instance::new refuses an FMU whose library is not loaded"),
        }
    }

    /// Turns a status into a result: Discard is an [`Outcome`], Error and Fatal are errors.
    #[inline(always)]
    fn check(&mut self, call: &'static str, s: fmi2Status) -> Result<Outcome> {
        if s == fmi2OK || s == fmi2Warning {
            Ok(Outcome::Ok)
        } else {
            self.check_slow(call, s)
        }
    }

    #[cold]
    #[inline(never)]
    fn check_slow(&mut self, call: &'static str, s: fmi2Status) -> Result<Outcome> {
        match s {
            fmi2OK | fmi2Warning => Ok(Outcome::Ok),
            fmi2Discard => Ok(Outcome::Discard),
            _ => {
                if s == fmi2Fatal || !(0..=fmi2Pending).contains(&s) {
                    self.fatal = true;
                }
                self.errored = true;
                Err(MasterError::Fmu {
                    component: self.name.clone(),
                    call,
                    status: status_name(s),
                    time_s: self.time_s,
                    log: self.env.take_tail(),
                })
            }
        }
    }

    /// A call that must not discard.
    #[inline(always)]
    fn strict(&mut self, call: &'static str, s: fmi2Status) -> Result<()> {
        if s == fmi2OK || s == fmi2Warning {
            Ok(())
        } else {
            self.strict_slow(call, s)
        }
    }

    #[cold]
    #[inline(never)]
    fn strict_slow(&mut self, call: &'static str, s: fmi2Status) -> Result<()> {
        match self.check_slow(call, s)? {
            Outcome::Ok => Ok(()),
            Outcome::Discard => Err(MasterError::Fmu {
                component: self.name.clone(),
                call,
                status: "fmi2Discard",
                time_s: self.time_s,
                log: self.env.take_tail(),
            }),
        }
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_s: f64,
        stop_s: Option<f64>,
    ) -> Result<()> {
        // SAFETY: a live instance; plain values.
        let s = unsafe {
            (self.lib().setup_experiment)(
                self.component,
                tolerance.is_some() as fmi2Boolean,
                tolerance.unwrap_or(0.0),
                start_s,
                stop_s.is_some() as fmi2Boolean,
                stop_s.unwrap_or(0.0),
            )
        };
        self.strict("fmi2SetupExperiment", s)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        // SAFETY: a live instance.
        let s = unsafe { (self.lib().enter_initialization_mode)(self.component) };
        self.strict("fmi2EnterInitializationMode", s)
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        // SAFETY: a live instance.
        let s = unsafe { (self.lib().exit_initialization_mode)(self.component) };
        self.strict("fmi2ExitInitializationMode", s)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Result<()> {
        // SAFETY: a live instance.
        let s = unsafe { (self.lib().terminate)(self.component) };
        self.strict("fmi2Terminate", s)
    }

    /// fmi2GetReal into `out` (same length as `vr`).
    #[inline(always)]
    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()> {
        debug_assert_eq!(vr.len(), out.len());
        if vr.is_empty() {
            return Ok(());
        }
        // SAFETY: both slices have vr.len() elements.
        let s = unsafe {
            (self.lib().get_real)(self.component, vr.as_ptr(), vr.len(), out.as_mut_ptr())
        };
        self.strict("fmi2GetReal", s)
    }

    /// fmi2SetReal.
    #[inline(always)]
    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        if vr.is_empty() {
            return Ok(());
        }
        // SAFETY: both slices have vr.len() elements.
        let s = unsafe {
            (self.lib().set_real)(self.component, vr.as_ptr(), vr.len(), values.as_ptr())
        };
        self.strict("fmi2SetReal", s)
    }

    /// fmi2GetInteger.
    pub fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
        if vr.is_empty() {
            return Ok(());
        }
        // SAFETY: both slices have vr.len() elements.
        let s = unsafe {
            (self.lib().get_integer)(self.component, vr.as_ptr(), vr.len(), out.as_mut_ptr())
        };
        self.strict("fmi2GetInteger", s)
    }

    /// fmi2SetInteger.
    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        if vr.is_empty() {
            return Ok(());
        }
        // SAFETY: both slices have vr.len() elements.
        let s = unsafe {
            (self.lib().set_integer)(self.component, vr.as_ptr(), vr.len(), values.as_ptr())
        };
        self.strict("fmi2SetInteger", s)
    }

    /// fmi2GetBoolean.
    pub fn get_boolean(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
        if vr.is_empty() {
            return Ok(());
        }
        // SAFETY: both slices have vr.len() elements.
        let s = unsafe {
            (self.lib().get_boolean)(self.component, vr.as_ptr(), vr.len(), out.as_mut_ptr())
        };
        self.strict("fmi2GetBoolean", s)
    }

    /// fmi2GetString of one variable, copied (the FMU's pointer is valid only until its next
    /// call); a null pointer reads as the empty string.
    pub fn get_string(&mut self, vr: u32) -> Result<String> {
        let mut p: crate::fmi2::ffi::fmi2String = std::ptr::null();
        // SAFETY: one value reference and one out pointer.
        let s = unsafe { (self.lib().get_string)(self.component, &vr, 1, &mut p) };
        self.strict("fmi2GetString", s)?;
        if p.is_null() {
            return Ok(String::new());
        }
        // SAFETY: the FMU returns a NUL-terminated string, valid until its next call.
        Ok(unsafe { std::ffi::CStr::from_ptr(p) }
            .to_string_lossy()
            .into_owned())
    }

    /// fmi2SetString of one variable; a value with a NUL byte is refused by name.
    pub fn set_string(&mut self, vr: u32, value: &str) -> Result<()> {
        let c = std::ffi::CString::new(value).map_err(|_| {
            MasterError::Setting(format!(
                "{}: a String value with a NUL byte cannot be passed to fmi2SetString",
                self.name
            ))
        })?;
        let p = c.as_ptr();
        // SAFETY: one value reference and one pointer to a NUL-terminated string that lives
        // until the call returns (the FMU copies it, FMI 2.0 section 2.1.7).
        let s = unsafe { (self.lib().set_string)(self.component, &vr, 1, &p) };
        self.strict("fmi2SetString", s)
    }

    /// fmi2SetBoolean.
    pub fn set_boolean(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        if vr.is_empty() {
            return Ok(());
        }
        // SAFETY: both slices have vr.len() elements.
        let s = unsafe {
            (self.lib().set_boolean)(self.component, vr.as_ptr(), vr.len(), values.as_ptr())
        };
        self.strict("fmi2SetBoolean", s)
    }

    /// fmi2DoStep; Discard is returned as an outcome.
    #[inline(always)]
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<Outcome> {
        self.time_s = t_s;
        // SAFETY: a live instance.
        let s = unsafe { (self.lib().do_step)(self.component, t_s, h_s, fmi2True) };
        self.check("fmi2DoStep", s)
    }

    /// fmi2GetBooleanStatus(fmi2Terminated): true when the FMU wants the simulation to end.
    pub fn terminated(&mut self) -> bool {
        let mut b: fmi2Boolean = fmi2False;
        // SAFETY: a live instance; `b` is a valid out pointer.
        let s = unsafe { (self.lib().get_boolean_status)(self.component, fmi2Terminated, &mut b) };
        s == fmi2OK && b != fmi2False
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): how far a discarded step got, when the FMU
    /// says (the standard allows the call after fmi2DoStep returned fmi2Discard).
    pub fn last_successful_time(&mut self) -> Option<f64> {
        let mut t: fmi2Real = f64::NAN;
        // SAFETY: a live instance; `t` is a valid out pointer.
        let s =
            unsafe { (self.lib().get_real_status)(self.component, fmi2LastSuccessfulTime, &mut t) };
        (s == fmi2OK && t.is_finite()).then_some(t)
    }

    /// True when the instance can save and restore its state.
    pub fn can_save_state(&self) -> bool {
        self.fmu.description.can_get_and_set_fmu_state && self.lib().get_fmu_state.is_some()
    }

    /// fmi2GetFMUstate into `slot` (reusing a previous state there).
    pub(crate) fn save_state(&mut self, slot: &mut fmi2FMUstate) -> Result<()> {
        let Some(f) = self.lib().get_fmu_state else {
            return Err(MasterError::Setting(format!(
                "{} cannot save its state",
                self.name
            )));
        };
        // SAFETY: `slot` is NULL or a state this instance returned before.
        let s = unsafe { f(self.component, slot) };
        self.strict("fmi2GetFMUstate", s)
    }

    /// fmi2SetFMUstate.
    pub(crate) fn restore_state(&mut self, state: fmi2FMUstate) -> Result<()> {
        let Some(f) = self.lib().set_fmu_state else {
            return Err(MasterError::Setting(format!(
                "{} cannot restore its state",
                self.name
            )));
        };
        // SAFETY: `state` was returned by this instance's fmi2GetFMUstate.
        let s = unsafe { f(self.component, state) };
        self.strict("fmi2SetFMUstate", s)
    }

    /// fmi2FreeFMUstate.
    pub(crate) fn free_state(&mut self, slot: &mut fmi2FMUstate) {
        if slot.is_null() || self.fatal {
            return;
        }
        if let Some(f) = self.lib().free_fmu_state {
            // SAFETY: `slot` holds a state of this instance.
            unsafe { f(self.component, slot) };
        }
        *slot = std::ptr::null_mut();
    }

    /// The kept log messages of this instance, as a sentence tail.
    pub fn log_tail(&self) -> String {
        self.env.take_tail()
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if self.fatal {
            // fmi2Fatal: "it is not possible to call any other function" (FMI 2.0, 2.1.3).
            // The instance is never freed, so what it may still point to must stay alive.
            let env = std::mem::replace(&mut self.env, LogEnv::new(fmi2Fatal));
            std::mem::forget(env);
            let copy = Box::new(*self.callbacks);
            let cb = std::mem::replace(&mut self.callbacks, copy);
            std::mem::forget(cb);
            return;
        }
        // SAFETY: a live instance, freed once.
        unsafe { (self.lib().free_instance)(self.component) };
    }
}
