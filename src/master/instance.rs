//! One instantiated FMU, with safe calls that turn every status into a typed result. The
//! calls go through a `Backend`, one per FMI version (`instance_fmi2.rs`,
//! `instance_fmi3.rs`), so that the simulation loop never asks which version a component is.

use super::error::{MasterError, Result};
use super::fmu::Fmu;
use super::library::Binding;
use super::logger::LogEnv;
use std::ffi::{c_int, c_void, CString};
use std::mem::ManuallyDrop;
use std::sync::Arc;

/// The outcome of a call that did not fail.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// OK or Warning.
    Ok,
    /// Discard (FMI 3.0: also OK with `terminateSimulation`, so that the termination is
    /// handled where FMI 2.0's fmi2Terminated is).
    Discard,
}

/// The status codes both versions share (FMI 2.0 adds Pending, 5).
const OK: c_int = 0;
const WARNING: c_int = 1;
const DISCARD: c_int = 2;
const FATAL: c_int = 4;

/// The name of an fmi2Status.
pub fn status_name(s: c_int) -> &'static str {
    super::instance_fmi2::status_name(s)
}

/// A call's name and its raw status (FMI 2.0 and 3.0 share the codes OK..Fatal).
pub(crate) type Call = (&'static str, c_int);

/// The words a version uses for what the master reports.
pub(crate) struct Words {
    /// The name of a status code.
    pub status: fn(c_int) -> &'static str,
    /// How the FMU asks to end the simulation.
    pub terminated: &'static str,
    /// How the FMU says how far a discarded step got.
    pub last_successful_time: &'static str,
}

/// The calls of one FMI version on a live instance. Every method maps onto one standard
/// function; the statuses are interpreted by [`Instance`].
pub(crate) trait Backend {
    fn words(&self) -> &'static Words;
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_s: f64, stop: Option<f64>)
        -> Call;
    fn enter_initialization_mode(&mut self) -> Call;
    fn exit_initialization_mode(&mut self) -> Call;
    fn terminate(&mut self) -> Call;
    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Call;
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Call;
    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Call;
    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Call;
    /// Booleans as 0/1 integers, whatever the version's C type.
    fn get_boolean(&mut self, vr: &[u32], out: &mut [i32]) -> Call;
    fn set_boolean(&mut self, vr: &[u32], values: &[i32]) -> Call;
    fn get_string(&mut self, vr: u32, out: &mut String) -> Call;
    fn set_string(&mut self, vr: u32, value: &std::ffi::CStr) -> Call;
    /// A step; `may_restore`: a saved state may be restored to before this point.
    fn do_step(&mut self, t_s: f64, h_s: f64, may_restore: bool) -> Call;
    fn terminated(&mut self) -> bool;
    fn last_successful_time(&mut self) -> Option<f64>;
    fn has_state_functions(&self) -> bool;
    fn save_state(&mut self, slot: &mut *mut c_void) -> Option<Call>;
    fn restore_state(&mut self, state: *mut c_void) -> Option<Call>;
    fn free_state(&mut self, slot: &mut *mut c_void);
    fn free_instance(&mut self);
}

/// An instance of an [`Fmu`]. Dropping it frees the instance, unless it returned Fatal
/// (then no further call is made, as the standard requires).
pub struct Instance {
    /// The instance name (the SSP component name).
    pub name: String,
    /// The FMU.
    pub fmu: Arc<Fmu>,
    backend: ManuallyDrop<Box<dyn Backend>>,
    env: ManuallyDrop<Box<LogEnv>>,
    /// Set once a call returned Fatal, or Error: no further calls but freeing.
    pub fatal: bool,
    /// Set once a call returned Error.
    pub errored: bool,
    /// Simulation time of the current call, for error messages.
    pub time_s: f64,
    /// Set once a state was saved: a later step may be rolled back.
    saved_state: bool,
}

// SAFETY: FMI 2.0 and 3.0 instances may be called from any thread as long as one thread at a
// time calls each instance; `&mut self` on every call guarantees that.
unsafe impl Send for Instance {}

impl Instance {
    /// Instantiates a co-simulation instance (not visible, logging off; FMI 3.0: no event
    /// mode, no early return, no intermediate variables). `echo_from` selects which FMU log
    /// messages go to stderr.
    pub fn new(fmu: Arc<Fmu>, name: &str, echo_from: c_int) -> Result<Self> {
        let env = LogEnv::named(echo_from, name);
        let cname = CString::new(name)
            .map_err(|_| MasterError::Setting(format!("instance name `{name}` contains NUL")))?;
        let made = match fmu.library.as_ref() {
            Some(Binding::V2(_)) => super::instance_fmi2::V2::instantiate(&fmu, &cname, &env),
            Some(Binding::V3(_)) => super::instance_fmi3::V3::instantiate(&fmu, &cname, &env),
            None => {
                return Err(MasterError::Setting(format!(
                    "{}: opened for its description only, so it cannot be instantiated",
                    fmu.path.display()
                )))
            }
        };
        let backend = match made {
            Ok(b) => b,
            Err(call) => {
                let log = env.take_tail();
                let lower = log.to_lowercase();
                if lower.contains("guid") || lower.contains("instantiationtoken") {
                    return Err(MasterError::GuidMismatch {
                        path: fmu.path.clone(),
                        guid: fmu.description.guid.clone(),
                        log,
                    });
                }
                return Err(MasterError::InstantiateFailed {
                    path: fmu.path.clone(),
                    call,
                    instance: name.to_string(),
                    log,
                });
            }
        };
        Ok(Self {
            name: name.to_string(),
            fmu,
            backend: ManuallyDrop::new(backend),
            env: ManuallyDrop::new(env),
            fatal: false,
            errored: false,
            time_s: 0.0,
            saved_state: false,
        })
    }

    /// Turns a status into a result: Discard is an [`Outcome`], Error and Fatal are errors.
    #[inline(always)]
    fn check(&mut self, (call, s): Call) -> Result<Outcome> {
        if s == OK || s == WARNING {
            Ok(Outcome::Ok)
        } else {
            self.check_slow(call, s)
        }
    }

    #[cold]
    #[inline(never)]
    fn check_slow(&mut self, call: &'static str, s: c_int) -> Result<Outcome> {
        match s {
            OK | WARNING => Ok(Outcome::Ok),
            DISCARD => Ok(Outcome::Discard),
            _ => {
                // Fatal, or a code the standard does not define (FMI 2.0's Pending is 5).
                if s == FATAL || !(0..=5).contains(&s) {
                    self.fatal = true;
                }
                self.errored = true;
                Err(MasterError::Fmu {
                    component: self.name.clone(),
                    call,
                    status: (self.backend.words().status)(s),
                    time_s: self.time_s,
                    log: self.env.take_tail(),
                })
            }
        }
    }

    /// A call that must not discard.
    #[inline(always)]
    fn strict(&mut self, (call, s): Call) -> Result<()> {
        if s == OK || s == WARNING {
            Ok(())
        } else {
            self.strict_slow(call, s)
        }
    }

    #[cold]
    #[inline(never)]
    fn strict_slow(&mut self, call: &'static str, s: c_int) -> Result<()> {
        match self.check_slow(call, s)? {
            Outcome::Ok => Ok(()),
            Outcome::Discard => Err(MasterError::Fmu {
                component: self.name.clone(),
                call,
                status: (self.backend.words().status)(s),
                time_s: self.time_s,
                log: self.env.take_tail(),
            }),
        }
    }

    /// fmi2SetupExperiment (FMI 3.0: kept for fmi3EnterInitializationMode).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_s: f64,
        stop_s: Option<f64>,
    ) -> Result<()> {
        let c = self.backend.setup_experiment(tolerance, start_s, stop_s);
        self.strict(c)
    }

    /// fmi2EnterInitializationMode / fmi3EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        let c = self.backend.enter_initialization_mode();
        self.strict(c)
    }

    /// fmi2ExitInitializationMode / fmi3ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        let c = self.backend.exit_initialization_mode();
        self.strict(c)
    }

    /// fmi2Terminate / fmi3Terminate.
    pub fn terminate(&mut self) -> Result<()> {
        let c = self.backend.terminate();
        self.strict(c)
    }

    /// fmi2GetReal / fmi3GetFloat64 into `out` (same length as `vr`).
    #[inline(always)]
    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()> {
        debug_assert_eq!(vr.len(), out.len());
        if vr.is_empty() {
            return Ok(());
        }
        let c = self.backend.get_real(vr, out);
        self.strict(c)
    }

    /// fmi2SetReal / fmi3SetFloat64 of `values` (same length as `vr`).
    #[inline(always)]
    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        debug_assert_eq!(vr.len(), values.len());
        if vr.is_empty() {
            return Ok(());
        }
        let c = self.backend.set_real(vr, values);
        self.strict(c)
    }

    /// fmi2GetInteger / fmi3GetInt32.
    pub fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
        if vr.is_empty() {
            return Ok(());
        }
        let c = self.backend.get_integer(vr, out);
        self.strict(c)
    }

    /// fmi2SetInteger / fmi3SetInt32.
    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        if vr.is_empty() {
            return Ok(());
        }
        let c = self.backend.set_integer(vr, values);
        self.strict(c)
    }

    /// fmi2GetBoolean / fmi3GetBoolean, as 0/1.
    pub fn get_boolean(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
        if vr.is_empty() {
            return Ok(());
        }
        let c = self.backend.get_boolean(vr, out);
        self.strict(c)
    }

    /// fmi2SetBoolean / fmi3SetBoolean, from 0/1 (any non-zero is true).
    pub fn set_boolean(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        if vr.is_empty() {
            return Ok(());
        }
        let c = self.backend.set_boolean(vr, values);
        self.strict(c)
    }

    /// fmi2GetString of one variable, copied (the FMU's pointer is valid only until its next
    /// call); a null pointer reads as the empty string.
    pub fn get_string(&mut self, vr: u32) -> Result<String> {
        let mut out = String::new();
        let c = self.backend.get_string(vr, &mut out);
        self.strict(c)?;
        Ok(out)
    }

    /// fmi2SetString of one variable; a value with a NUL byte is refused by name.
    pub fn set_string(&mut self, vr: u32, value: &str) -> Result<()> {
        let c = CString::new(value).map_err(|_| {
            MasterError::Setting(format!(
                "{}: a String value with a NUL byte cannot be passed to fmi2SetString",
                self.name
            ))
        })?;
        let call = self.backend.set_string(vr, &c);
        self.strict(call)
    }

    /// fmi2DoStep / fmi3DoStep; Discard is returned as an outcome.
    #[inline(always)]
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<Outcome> {
        self.time_s = t_s;
        let c = self.backend.do_step(t_s, h_s, self.saved_state);
        self.check(c)
    }

    /// True when the FMU wants the simulation to end (fmi2GetBooleanStatus(fmi2Terminated),
    /// or fmi3DoStep's `terminateSimulation`).
    pub fn terminated(&mut self) -> bool {
        self.backend.terminated()
    }

    /// How far a discarded step got, when the FMU says (fmi2GetRealStatus
    /// (fmi2LastSuccessfulTime), or fmi3DoStep's `lastSuccessfulTime`).
    pub fn last_successful_time(&mut self) -> Option<f64> {
        self.backend.last_successful_time()
    }

    /// The version's name of the termination request (`fmi2Terminated`,
    /// `terminateSimulation`) and of the last successful time, for messages.
    pub fn termination_words(&self) -> (&'static str, &'static str) {
        let w = self.backend.words();
        (w.terminated, w.last_successful_time)
    }

    /// The version's names of the status codes (`fmi2Discard`, `fmi3Discard`), for messages.
    pub fn status_names(&self) -> fn(c_int) -> &'static str {
        self.backend.words().status
    }

    /// True when the instance can save and restore its state.
    pub fn can_save_state(&self) -> bool {
        self.fmu.description.can_get_and_set_fmu_state && self.backend.has_state_functions()
    }

    /// fmi2GetFMUstate / fmi3GetFMUState into `slot` (reusing a previous state there).
    pub(crate) fn save_state(&mut self, slot: &mut *mut c_void) -> Result<()> {
        let Some(c) = self.backend.save_state(slot) else {
            return Err(MasterError::Setting(format!(
                "{} cannot save its state",
                self.name
            )));
        };
        self.saved_state = true;
        self.strict(c)
    }

    /// fmi2SetFMUstate / fmi3SetFMUState.
    pub(crate) fn restore_state(&mut self, state: *mut c_void) -> Result<()> {
        let Some(c) = self.backend.restore_state(state) else {
            return Err(MasterError::Setting(format!(
                "{} cannot restore its state",
                self.name
            )));
        };
        self.strict(c)
    }

    /// fmi2FreeFMUstate / fmi3FreeFMUState.
    pub(crate) fn free_state(&mut self, slot: &mut *mut c_void) {
        if slot.is_null() || self.fatal {
            return;
        }
        self.backend.free_state(slot);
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
            // Fatal: "it is not possible to call any other function" (FMI 2.0, 2.1.3; FMI
            // 3.0, 2.2.3). The instance is never freed, so what it may still point to (the
            // environment, the callback table) stays alive: neither is dropped.
            return;
        }
        self.backend.free_instance();
        // SAFETY: dropped once, here, after the instance that pointed to them was freed.
        unsafe {
            ManuallyDrop::drop(&mut self.backend);
            ManuallyDrop::drop(&mut self.env);
        }
    }
}
