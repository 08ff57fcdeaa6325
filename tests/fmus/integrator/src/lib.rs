//! Test FMU `mt_integrator`: `x' = u`, exact for the input held over the step; `x` has no
//! direct feedthrough.

use arcc::fmi2::{Model, ModelError, Values, Variable};
use serde::{Deserialize, Serialize};

arcc::fmi2_variables! {
    u: Real, Input, Continuous, "", start Some(0.0), "Rate";
    x0: Real, Parameter, Fixed, "", start Some(0.0), "Initial value";
    x: Real, Output, Continuous, "", start None, "Integral of u", deps [];
}

/// The integrator.
#[derive(Clone, Serialize, Deserialize)]
pub struct Integrator {
    x: f64,
}

impl Model for Integrator {
    const MODEL_IDENTIFIER: &'static str = "mt_integrator";
    const GUID: &'static str = "{6d1c1f0e-0000-4000-8000-00000000a002}";
    const DESCRIPTION: &'static str = "Test integrator";
    const DEFAULT_EXPERIMENT: (f64, f64) = (1.0, 0.1);
    fn variables() -> &'static [Variable] {
        VARIABLES
    }
    fn new() -> Self {
        Integrator { x: 0.0 }
    }
    fn initialize(&mut self, v: &Values, _: f64) -> Result<(), ModelError> {
        self.x = v.real(Vr::x0);
        Ok(())
    }
    fn update_outputs(&mut self, v: &mut Values) -> Result<(), ModelError> {
        v.set_real(Vr::x, self.x);
        Ok(())
    }
    fn do_step(&mut self, v: &Values, _: f64, h: f64) -> Result<(), ModelError> {
        self.x += v.real(Vr::u) * h;
        Ok(())
    }
}

arcc::export_fmi2!(Integrator);
