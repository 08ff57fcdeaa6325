//! Test FMU `mt_rocket`: a constant-thrust rocket engine. Thrust and propellant flow follow
//! the throttle directly; the propellant burns down to zero, then `burnout` becomes true.

use arcc::fmi2::{Adapter, CoreModel, ModelError, Values, Variable};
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

/// The engine's parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Engine {
    thrust_max_n: f64,
    flow_max_kg_s: f64,
    propellant_kg: f64,
}

/// The mapping: the core is the engine with the propellant left (`propellant_kg`).
pub struct Mapping;

impl CoreModel for Mapping {
    type Params = Engine;
    type Core = Engine;
    const MODEL_IDENTIFIER: &'static str = "mt_rocket";
    const GUID: &'static str = "{6d1c1f0e-0000-4000-8000-00000000a003}";
    const DESCRIPTION: &'static str = "Test constant-thrust rocket engine";
    const DEFAULT_EXPERIMENT: (f64, f64) = (60.0, 0.1);
    fn variables() -> &'static [Variable] {
        VARIABLES
    }
    fn params(v: &Values) -> Engine {
        arcc::read_fields! { v, Vr, Engine {
            thrust_max_n, flow_max_kg_s, propellant_kg,
        } }
    }
    fn build(p: &Engine, _: &Values, _: f64) -> Result<Engine, ModelError> {
        Ok(p.clone())
    }
    fn outputs(e: &mut Engine, v: &mut Values) -> Result<(), ModelError> {
        let on = if e.propellant_kg > 0.0 {
            v.real(Vr::throttle)
        } else {
            0.0
        };
        v.set_real(Vr::thrust_n, on * e.thrust_max_n);
        v.set_real(Vr::propellant_flow_kg_s, on * e.flow_max_kg_s);
        v.set_real(Vr::propellant_remaining_kg, e.propellant_kg);
        v.set_boolean(Vr::burnout, e.propellant_kg <= 0.0);
        Ok(())
    }
    fn step(e: &mut Engine, v: &Values, _: f64, h: f64) -> Result<(), ModelError> {
        if e.propellant_kg > 0.0 {
            let burnt_kg = v.real(Vr::throttle) * e.flow_max_kg_s * h;
            e.propellant_kg = (e.propellant_kg - burnt_kg).max(0.0);
        }
        Ok(())
    }
}

arcc::export_fmi2!(Adapter<Mapping>);
