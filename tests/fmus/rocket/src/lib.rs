//! Test FMU `mt_rocket`: a constant-thrust rocket engine. Thrust and propellant flow follow
//! the throttle directly; the propellant burns down to zero, then `burnout` becomes true.

use arcc::fmi2::{Model, ModelError, Values, Variable};
use serde::{Deserialize, Serialize};

arcc::fmi2_variables! {
    throttle: Real, Input, Continuous, "", start Some(1.0), min 0.0, max 1.0, "Throttle 0..1";
    thrust_max_n: Real, Parameter, Fixed, "N", start Some(20000.0), "Thrust at full throttle";
    flow_max_kg_s: Real, Parameter, Fixed, "kg/s", start Some(8.0), "Propellant flow at full throttle";
    propellant_kg: Real, Parameter, Fixed, "kg", start Some(400.0), "Initial propellant";
    thrust_n: Real, Output, Continuous, "N", start None, "Thrust", deps [throttle];
    propellant_flow_kg_s: Real, Output, Continuous, "kg/s", start None, "Propellant flow", deps [throttle];
    propellant_remaining_kg: Real, Output, Continuous, "kg", start None, "Propellant left", deps [];
    burnout: Boolean, Output, Discrete, "", start None, "True once the propellant is gone", deps [];
}

/// The rocket engine.
#[derive(Clone, Serialize, Deserialize)]
pub struct Rocket {
    propellant_kg: f64,
}

impl Model for Rocket {
    const MODEL_IDENTIFIER: &'static str = "mt_rocket";
    const GUID: &'static str = "{6d1c1f0e-0000-4000-8000-00000000a003}";
    const DESCRIPTION: &'static str = "Test constant-thrust rocket engine";
    const DEFAULT_EXPERIMENT: (f64, f64) = (60.0, 0.1);
    fn variables() -> &'static [Variable] {
        VARIABLES
    }
    fn new() -> Self {
        Rocket { propellant_kg: 0.0 }
    }
    fn initialize(&mut self, v: &Values, _: f64) -> Result<(), ModelError> {
        self.propellant_kg = v.real(Vr::propellant_kg);
        Ok(())
    }
    fn update_outputs(&mut self, v: &mut Values) -> Result<(), ModelError> {
        let on = if self.propellant_kg > 0.0 {
            v.real(Vr::throttle)
        } else {
            0.0
        };
        v.set_real(Vr::thrust_n, on * v.real(Vr::thrust_max_n));
        v.set_real(Vr::propellant_flow_kg_s, on * v.real(Vr::flow_max_kg_s));
        v.set_real(Vr::propellant_remaining_kg, self.propellant_kg);
        v.set_boolean(Vr::burnout, self.propellant_kg <= 0.0);
        Ok(())
    }
    fn do_step(&mut self, v: &Values, _: f64, h: f64) -> Result<(), ModelError> {
        if self.propellant_kg > 0.0 {
            let burnt_kg = v.real(Vr::throttle) * v.real(Vr::flow_max_kg_s) * h;
            self.propellant_kg = (self.propellant_kg - burnt_kg).max(0.0);
        }
        Ok(())
    }
}

arcc::export_fmi2!(Rocket);
