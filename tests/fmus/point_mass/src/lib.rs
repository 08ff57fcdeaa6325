//! Test FMU `mt_point_mass`: vertical flight of a point mass under thrust and constant
//! gravity, exact for inputs held over the step. Outputs depend on the state only.

use arcc::constants::G0_M_S2;
use arcc::fmi2::{Model, ModelError, Values, Variable};
use serde::{Deserialize, Serialize};

arcc::fmi2_variables! {
    force_n: Real, Input, Continuous, "N", start Some(0.0), "Upward force";
    propellant_flow_kg_s: Real, Input, Continuous, "kg/s", start Some(0.0), "Mass loss rate";
    mass0_kg: Real, Parameter, Fixed, "kg", start Some(1000.0), "Initial mass";
    altitude0_m: Real, Parameter, Fixed, "m", start Some(0.0), "Initial altitude";
    altitude_m: Real, Output, Continuous, "m", start None, "Altitude", deps [];
    speed_m_s: Real, Output, Continuous, "m/s", start None, "Vertical speed", deps [];
    mass_kg: Real, Output, Continuous, "kg", start None, "Mass", deps [];
}

/// The point mass.
#[derive(Clone, Serialize, Deserialize)]
pub struct PointMass {
    altitude_m: f64,
    speed_m_s: f64,
    mass_kg: f64,
}

impl Model for PointMass {
    const MODEL_IDENTIFIER: &'static str = "mt_point_mass";
    const GUID: &'static str = "{6d1c1f0e-0000-4000-8000-00000000a004}";
    const DESCRIPTION: &'static str = "Test vertical point mass";
    const DEFAULT_EXPERIMENT: (f64, f64) = (60.0, 0.1);
    fn variables() -> &'static [Variable] {
        VARIABLES
    }
    fn new() -> Self {
        PointMass {
            altitude_m: 0.0,
            speed_m_s: 0.0,
            mass_kg: 1.0,
        }
    }
    fn initialize(&mut self, v: &Values, _: f64) -> Result<(), ModelError> {
        if v.real(Vr::mass0_kg) <= 0.0 {
            return Err(ModelError::Error("mass0_kg must be positive".into()));
        }
        self.altitude_m = v.real(Vr::altitude0_m);
        self.speed_m_s = 0.0;
        self.mass_kg = v.real(Vr::mass0_kg);
        Ok(())
    }
    fn update_outputs(&mut self, v: &mut Values) -> Result<(), ModelError> {
        v.set_real(Vr::altitude_m, self.altitude_m);
        v.set_real(Vr::speed_m_s, self.speed_m_s);
        v.set_real(Vr::mass_kg, self.mass_kg);
        Ok(())
    }
    fn do_step(&mut self, v: &Values, _: f64, h: f64) -> Result<(), ModelError> {
        let a_m_s2 = v.real(Vr::force_n) / self.mass_kg - G0_M_S2;
        self.altitude_m += self.speed_m_s * h + 0.5 * a_m_s2 * h * h;
        self.speed_m_s += a_m_s2 * h;
        self.mass_kg = (self.mass_kg - v.real(Vr::propellant_flow_kg_s) * h).max(1e-3);
        Ok(())
    }
}

arcc::export_fmi2!(PointMass);
