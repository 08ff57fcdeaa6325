//! Test FMU `mt_faulty`: an integrator `x' = u` that returns fmi2Discard for steps longer
//! than `max_step_s`, fmi2Error for a step that reaches `error_time_s`, and panics (which the
//! export layer turns into fmi2Fatal) for a step that reaches `panic_time_s`. A step that
//! crosses `terminate_time_s` integrates up to it, returns fmi2Discard, and then reports
//! fmi2Terminated with that time as fmi2LastSuccessfulTime.

use arcc::fmi2::{Adapter, CoreModel, ModelError, Values, Variable};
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

/// When the integrator misbehaves.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Faults {
    max_step_s: f64,
    error_time_s: f64,
    panic_time_s: f64,
    terminate_time_s: f64,
}

/// The faulty integrator.
#[derive(Clone, Serialize, Deserialize)]
pub struct Faulty {
    faults: Faults,
    x: f64,
    steps: i32,
    /// Where a step crossing `terminate_time_s` stopped.
    ended_at_s: Option<f64>,
}

/// The mapping.
pub struct Mapping;

impl CoreModel for Mapping {
    type Params = Faults;
    type Core = Faulty;
    const MODEL_IDENTIFIER: &'static str = "mt_faulty";
    const GUID: &'static str = "{6d1c1f0e-0000-4000-8000-00000000a005}";
    const DESCRIPTION: &'static str =
        "Test integrator that discards long steps and fails at a set time";
    const DEFAULT_EXPERIMENT: (f64, f64) = (1.0, 0.1);
    fn variables() -> &'static [Variable] {
        VARIABLES
    }
    fn params(v: &Values) -> Faults {
        arcc::read_fields! { v, Vr, Faults {
            max_step_s, error_time_s, panic_time_s, terminate_time_s,
        } }
    }
    fn build(faults: &Faults, _: &Values, _: f64) -> Result<Faulty, ModelError> {
        let faults = faults.clone();
        Ok(Faulty {
            faults,
            x: 0.0,
            steps: 0,
            ended_at_s: None,
        })
    }
    fn outputs(s: &mut Faulty, v: &mut Values) -> Result<(), ModelError> {
        arcc::write_fields! { v, s, Vr, [
            x, steps,
        ] }
        Ok(())
    }
    fn step(s: &mut Faulty, v: &Values, t: f64, h: f64) -> Result<(), ModelError> {
        let f = &s.faults;
        if h > f.max_step_s * (1.0 + 1e-12) {
            let max = f.max_step_s;
            return Err(ModelError::Discard(format!(
                "step {h} s is longer than max_step_s = {max} s"
            )));
        }
        if t + h >= f.error_time_s * (1.0 - 1e-12) {
            let at = f.error_time_s;
            return Err(ModelError::Error(format!(
                "planned failure at error_time_s = {at} s"
            )));
        }
        if t + h >= f.panic_time_s * (1.0 - 1e-12) {
            panic!("planned panic at panic_time_s = {} s", f.panic_time_s);
        }
        let end_s = f.terminate_time_s;
        if s.ended_at_s.is_some() || t + h > end_s * (1.0 + 1e-12) {
            let reached = s.ended_at_s.unwrap_or(end_s).max(t);
            s.x += v.real(Vr::u) * (reached - t);
            s.ended_at_s = Some(reached);
            return Err(ModelError::Discard(format!(
                "the simulation ends at terminate_time_s = {end_s} s"
            )));
        }
        s.x += v.real(Vr::u) * h;
        s.steps += 1;
        Ok(())
    }
    fn terminated(s: &Faulty) -> bool {
        s.ended_at_s.is_some()
    }
    fn last_successful_time_s(s: &Faulty) -> Option<f64> {
        s.ended_at_s
    }
}

arcc::export_fmi2!(Adapter<Mapping>);
