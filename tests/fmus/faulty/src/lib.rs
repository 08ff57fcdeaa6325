//! Test FMU `mt_faulty`: an integrator `x' = u` that returns fmi2Discard for steps longer
//! than `max_step_s`, fmi2Error for a step that reaches `error_time_s`, and panics (which the
//! export layer turns into fmi2Fatal) for a step that reaches `panic_time_s`. A step that
//! crosses `terminate_time_s` integrates up to it, returns fmi2Discard, and then reports
//! fmi2Terminated with that time as fmi2LastSuccessfulTime.

use arcc::fmi2::{Model, ModelError, Values, Variable};
use serde::{Deserialize, Serialize};

arcc::fmi2_variables! {
    u: Real, Input, Continuous, "", start Some(1.0), "Rate";
    max_step_s: Real, Parameter, Fixed, "s", start Some(1e300), "Longest step accepted";
    error_time_s: Real, Parameter, Fixed, "s", start Some(1e300), "Time at which a step fails";
    panic_time_s: Real, Parameter, Fixed, "s", start Some(1e300), "Time at which a step panics";
    terminate_time_s: Real, Parameter, Fixed, "s", start Some(1e300), "Time at which the FMU ends the simulation";
    x: Real, Output, Continuous, "", start None, "Integral of u", deps [];
    steps: Integer, Output, Discrete, "", start None, "Accepted steps", deps [];
}

/// The faulty integrator.
#[derive(Clone, Serialize, Deserialize)]
pub struct Faulty {
    x: f64,
    steps: i32,
    /// Where a step crossing `terminate_time_s` stopped.
    ended_at_s: Option<f64>,
}

impl Model for Faulty {
    const MODEL_IDENTIFIER: &'static str = "mt_faulty";
    const GUID: &'static str = "{6d1c1f0e-0000-4000-8000-00000000a005}";
    const DESCRIPTION: &'static str =
        "Test integrator that discards long steps and fails at a set time";
    const DEFAULT_EXPERIMENT: (f64, f64) = (1.0, 0.1);
    fn variables() -> &'static [Variable] {
        VARIABLES
    }
    fn new() -> Self {
        Faulty {
            x: 0.0,
            steps: 0,
            ended_at_s: None,
        }
    }
    fn initialize(&mut self, _: &Values, _: f64) -> Result<(), ModelError> {
        self.x = 0.0;
        self.steps = 0;
        self.ended_at_s = None;
        Ok(())
    }
    fn update_outputs(&mut self, v: &mut Values) -> Result<(), ModelError> {
        v.set_real(Vr::x, self.x);
        v.set_integer(Vr::steps, self.steps);
        Ok(())
    }
    fn do_step(&mut self, v: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        if h > v.real(Vr::max_step_s) * (1.0 + 1e-12) {
            return Err(ModelError::Discard(format!(
                "step {h} s is longer than max_step_s = {} s",
                v.real(Vr::max_step_s)
            )));
        }
        if t + h >= v.real(Vr::error_time_s) * (1.0 - 1e-12) {
            return Err(ModelError::Error(format!(
                "planned failure at error_time_s = {} s",
                v.real(Vr::error_time_s)
            )));
        }
        if t + h >= v.real(Vr::panic_time_s) * (1.0 - 1e-12) {
            panic!(
                "planned panic at panic_time_s = {} s",
                v.real(Vr::panic_time_s)
            );
        }
        let end_s = v.real(Vr::terminate_time_s);
        if self.ended_at_s.is_some() || t + h > end_s * (1.0 + 1e-12) {
            let reached = self.ended_at_s.unwrap_or(end_s).max(t);
            self.x += v.real(Vr::u) * (reached - t);
            self.ended_at_s = Some(reached);
            return Err(ModelError::Discard(format!(
                "the simulation ends at terminate_time_s = {end_s} s"
            )));
        }
        self.x += v.real(Vr::u) * h;
        self.steps += 1;
        Ok(())
    }
    fn terminated(&self) -> bool {
        self.ended_at_s.is_some()
    }
    fn last_successful_time_s(&self) -> Option<f64> {
        self.ended_at_s
    }
}

arcc::export_fmi2!(Faulty);
