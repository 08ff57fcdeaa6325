//! Test FMU `mt_gain`: `y = k u + b`, with direct feedthrough from `u` to `y`.

use arcc::fmi2::{Model, ModelError, Values, Variable};
use serde::{Deserialize, Serialize};

arcc::fmi2_variables! {
    u: Real, Input, Continuous, "", start Some(0.0), "Input";
    k: Real, Parameter, Fixed, "", start Some(1.0), "Gain";
    b: Real, Parameter, Fixed, "", start Some(0.0), "Bias";
    y: Real, Output, Continuous, "", start None, "Output k u + b", deps [u];
}

/// The gain.
#[derive(Clone, Serialize, Deserialize)]
pub struct Gain;

impl Model for Gain {
    const MODEL_IDENTIFIER: &'static str = "mt_gain";
    const GUID: &'static str = "{6d1c1f0e-0000-4000-8000-00000000a001}";
    const DESCRIPTION: &'static str = "Test gain with direct feedthrough";
    const DEFAULT_EXPERIMENT: (f64, f64) = (1.0, 0.1);
    fn variables() -> &'static [Variable] {
        VARIABLES
    }
    fn new() -> Self {
        Gain
    }
    fn initialize(&mut self, _: &Values, _: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn update_outputs(&mut self, v: &mut Values) -> Result<(), ModelError> {
        let y = v.real(Vr::k) * v.real(Vr::u) + v.real(Vr::b);
        v.set_real(Vr::y, y);
        Ok(())
    }
    fn do_step(&mut self, _: &Values, _: f64, _: f64) -> Result<(), ModelError> {
        Ok(())
    }
}

arcc::export_fmi2!(Gain);
