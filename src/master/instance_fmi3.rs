//! The FMI 3.0 [`Backend`]: fmi3 calls on one live Co-Simulation instance.
//!
//! What differs from FMI 2.0, and how it maps onto the master: the experiment (tolerance,
//! start, stop) goes to fmi3EnterInitializationMode; fmi3Boolean is a one-byte C `bool`,
//! converted to and from the master's 0/1 integers; fmi3DoStep returns `terminateSimulation`
//! and `lastSuccessfulTime` itself, kept for [`Backend::terminated`] and
//! [`Backend::last_successful_time`], and a step that returns OK with `terminateSimulation` is
//! reported as a Discard, so that the master ends the run as for FMI 2.0's fmi2Terminated.
#![allow(non_upper_case_globals)]

use super::fmu::Fmu;
use super::instance::{Backend, Call, Words};
use super::library::Binding;
use super::library3::*;
use super::logger::{sink3, LogEnv};
use std::ffi::{c_int, c_void, CStr, CString};
use std::sync::Arc;

/// The name of an fmi3Status.
pub fn status_name(s: c_int) -> &'static str {
    match s {
        fmi3OK => "fmi3OK",
        fmi3Warning => "fmi3Warning",
        fmi3Discard => "fmi3Discard",
        fmi3Error => "fmi3Error",
        fmi3Fatal => "fmi3Fatal",
        _ => "an unknown status",
    }
}

static WORDS: Words = Words {
    status: status_name,
    terminated: "terminateSimulation",
    last_successful_time: "lastSuccessfulTime",
};

/// An FMI 3.0 Co-Simulation instance.
pub(crate) struct V3 {
    fmu: Arc<Fmu>,
    instance: fmi3Instance,
    /// The experiment, passed on at fmi3EnterInitializationMode.
    experiment: (Option<f64>, f64, Option<f64>),
    /// What the last fmi3DoStep said.
    terminate: bool,
    last_successful_time_s: f64,
    /// Scratch for fmi3Boolean values.
    bools: Vec<fmi3Boolean>,
}

impl V3 {
    /// fmi3InstantiateCoSimulation (not visible, logging off, no event mode, no early return,
    /// no intermediate variables; the log callback forwards to `env`); `Err` names the call
    /// when it returned NULL.
    pub(crate) fn instantiate(
        fmu: &Arc<Fmu>,
        name: &CStr,
        env: &LogEnv,
    ) -> std::result::Result<Box<dyn Backend>, &'static str> {
        const CALL: &str = "fmi3InstantiateCoSimulation";
        let Some(Binding::V3(lib)) = fmu.library.as_ref() else {
            return Err(CALL);
        };
        let token = CString::new(fmu.description.guid.as_str()).unwrap_or_default();
        let res = CString::new(fmu.resource_path.as_str()).unwrap_or_default();
        // SAFETY: every pointer is valid for the call; the environment lives as long as the
        // instance (the Instance frees the instance before it, or leaks both after Fatal).
        let instance = unsafe {
            (lib.instantiate)(
                name.as_ptr(),
                token.as_ptr(),
                res.as_ptr(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                env as *const LogEnv as *mut c_void,
                Some(sink3),
                None,
            )
        };
        if instance.is_null() {
            return Err(CALL);
        }
        Ok(Box::new(Self {
            fmu: fmu.clone(),
            instance,
            experiment: (None, 0.0, None),
            terminate: false,
            last_successful_time_s: f64::NAN,
            bools: Vec::new(),
        }))
    }

    /// The bound functions; [`V3::instantiate`] refuses an FMU without them.
    #[inline(always)]
    fn lib(&self) -> &Library3 {
        match self.fmu.library.as_ref() {
            Some(Binding::V3(l)) => l,
            _ => unreachable!("V3::instantiate refuses an FMU without an FMI 3.0 library"),
        }
    }
}

impl Backend for V3 {
    fn words(&self) -> &'static Words {
        &WORDS
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_s: f64,
        stop: Option<f64>,
    ) -> Call {
        self.experiment = (tolerance, start_s, stop);
        ("fmi3EnterInitializationMode", fmi3OK)
    }

    fn enter_initialization_mode(&mut self) -> Call {
        let (tolerance, start_s, stop) = self.experiment;
        // SAFETY: a live instance; plain values.
        let s = unsafe {
            (self.lib().enter_initialization_mode)(
                self.instance,
                tolerance.is_some(),
                tolerance.unwrap_or(0.0),
                start_s,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        };
        ("fmi3EnterInitializationMode", s)
    }

    fn exit_initialization_mode(&mut self) -> Call {
        // SAFETY: a live instance.
        let s = unsafe { (self.lib().exit_initialization_mode)(self.instance) };
        ("fmi3ExitInitializationMode", s)
    }

    fn terminate(&mut self) -> Call {
        // SAFETY: a live instance.
        let s = unsafe { (self.lib().terminate)(self.instance) };
        ("fmi3Terminate", s)
    }

    #[inline(always)]
    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Call {
        // As for FMI 2.0, the caller passes slices of one length ([`Instance::get_real`]).
        debug_assert_eq!(vr.len(), out.len());
        let n = vr.len();
        // SAFETY: both pointers are valid for n elements; scalars, so nValues = nvr.
        let s =
            unsafe { (self.lib().get_float64)(self.instance, vr.as_ptr(), n, out.as_mut_ptr(), n) };
        ("fmi3GetFloat64", s)
    }

    #[inline(always)]
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Call {
        debug_assert_eq!(vr.len(), values.len());
        let n = vr.len();
        // SAFETY: both pointers are valid for n elements.
        let s =
            unsafe { (self.lib().set_float64)(self.instance, vr.as_ptr(), n, values.as_ptr(), n) };
        ("fmi3SetFloat64", s)
    }

    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Call {
        let n = vr.len().min(out.len());
        // SAFETY: both pointers are valid for n elements.
        let s =
            unsafe { (self.lib().get_int32)(self.instance, vr.as_ptr(), n, out.as_mut_ptr(), n) };
        ("fmi3GetInt32", s)
    }

    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Call {
        let n = vr.len().min(values.len());
        // SAFETY: both pointers are valid for n elements.
        let s =
            unsafe { (self.lib().set_int32)(self.instance, vr.as_ptr(), n, values.as_ptr(), n) };
        ("fmi3SetInt32", s)
    }

    fn get_boolean(&mut self, vr: &[u32], out: &mut [i32]) -> Call {
        let n = vr.len().min(out.len());
        self.bools.clear();
        self.bools.resize(n, false);
        let f = self.lib().get_boolean;
        // SAFETY: both pointers are valid for n elements of their C types.
        let s = unsafe { f(self.instance, vr.as_ptr(), n, self.bools.as_mut_ptr(), n) };
        for (o, b) in out.iter_mut().zip(&self.bools) {
            *o = *b as i32;
        }
        ("fmi3GetBoolean", s)
    }

    fn set_boolean(&mut self, vr: &[u32], values: &[i32]) -> Call {
        let n = vr.len().min(values.len());
        self.bools.clear();
        self.bools.extend(values[..n].iter().map(|&v| v != 0));
        let f = self.lib().set_boolean;
        // SAFETY: both pointers are valid for n elements of their C types.
        let s = unsafe { f(self.instance, vr.as_ptr(), n, self.bools.as_ptr(), n) };
        ("fmi3SetBoolean", s)
    }

    fn get_string(&mut self, _vr: u32, _out: &mut String) -> Call {
        // FMI 3.0 String variables are left out of the description (unsupported), so no
        // connection or parameter reaches here.
        ("fmi3GetString (not supported by this master)", fmi3Error)
    }

    fn set_string(&mut self, _vr: u32, _value: &CStr) -> Call {
        ("fmi3SetString (not supported by this master)", fmi3Error)
    }

    #[inline(always)]
    fn do_step(&mut self, t_s: f64, h_s: f64, may_restore: bool) -> Call {
        // eventHandlingNeeded and earlyReturn: never acted on (no Event Mode, no early
        // return asked for). terminateSimulation and lastSuccessfulTime are written straight
        // into the fields that keep them, preset in case the FMU leaves them unwritten.
        let mut ignored = [false; 2];
        self.terminate = false;
        self.last_successful_time_s = f64::NAN;
        let f = self.lib().do_step;
        let [event, early] = &mut ignored;
        // SAFETY: a live instance; every out pointer is valid for the call.
        let s = unsafe {
            f(
                self.instance,
                t_s,
                h_s,
                !may_restore,
                event,
                &mut self.terminate,
                early,
                &mut self.last_successful_time_s,
            )
        };
        if self.terminate && (s == fmi3OK || s == fmi3Warning) {
            // The termination request is handled where a Discard is (see the module doc).
            return ("fmi3DoStep", fmi3Discard);
        }
        ("fmi3DoStep", s)
    }

    fn terminated(&mut self) -> bool {
        self.terminate
    }

    fn last_successful_time(&mut self) -> Option<f64> {
        let t = self.last_successful_time_s;
        t.is_finite().then_some(t)
    }

    fn has_state_functions(&self) -> bool {
        self.lib().get_fmu_state.is_some()
    }

    fn save_state(&mut self, slot: &mut *mut c_void) -> Option<Call> {
        let f = self.lib().get_fmu_state?;
        // SAFETY: `slot` is NULL or a state this instance returned before.
        let s = unsafe { f(self.instance, slot) };
        Some(("fmi3GetFMUState", s))
    }

    fn restore_state(&mut self, state: *mut c_void) -> Option<Call> {
        let f = self.lib().set_fmu_state?;
        // SAFETY: `state` was returned by this instance's fmi3GetFMUState.
        let s = unsafe { f(self.instance, state) };
        Some(("fmi3SetFMUState", s))
    }

    fn free_state(&mut self, slot: &mut *mut c_void) {
        if let Some(f) = self.lib().free_fmu_state {
            // SAFETY: `slot` holds a state of this instance.
            unsafe { f(self.instance, slot) };
        }
    }

    fn free_instance(&mut self) {
        // SAFETY: a live instance, freed once (by the Instance's Drop).
        unsafe { (self.lib().free_instance)(self.instance) };
    }
}
