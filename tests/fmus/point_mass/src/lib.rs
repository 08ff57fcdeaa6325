//! Test FMU `mt_point_mass`: vertical flight of a point mass under thrust and constant
//! gravity, exact for inputs held over the step. Outputs depend on the state only.

use arcc::constants::G0_M_S2;
use arcc::fmi2::{Adapter, CoreModel, ModelError, Values, Variable};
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

/// The start.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Start {
    mass0_kg: f64,
    altitude0_m: f64,
}

/// The point mass.
#[derive(Clone, Serialize, Deserialize)]
pub struct PointMass {
    altitude_m: f64,
    speed_m_s: f64,
    mass_kg: f64,
}

/// The mapping.
pub struct Mapping;

impl CoreModel for Mapping {
    type Params = Start;
    type Core = PointMass;
    const MODEL_IDENTIFIER: &'static str = "mt_point_mass";
    const GUID: &'static str = "{6d1c1f0e-0000-4000-8000-00000000a004}";
    const DESCRIPTION: &'static str = "Test vertical point mass";
    const DEFAULT_EXPERIMENT: (f64, f64) = (60.0, 0.1);
    fn variables() -> &'static [Variable] {
        VARIABLES
    }
    fn params(v: &Values) -> Start {
        arcc::read_fields! { v, Vr, Start {
            mass0_kg, altitude0_m,
        } }
    }
    fn build(p: &Start, _: &Values, _: f64) -> Result<PointMass, ModelError> {
        if p.mass0_kg <= 0.0 {
            return Err(ModelError::Error("mass0_kg must be positive".into()));
        }
        let (altitude_m, mass_kg) = (p.altitude0_m, p.mass0_kg);
        Ok(PointMass {
            altitude_m,
            speed_m_s: 0.0,
            mass_kg,
        })
    }
    fn outputs(s: &mut PointMass, v: &mut Values) -> Result<(), ModelError> {
        arcc::write_fields! { v, s, Vr, [
            altitude_m, speed_m_s, mass_kg,
        ] }
        Ok(())
    }
    fn step(s: &mut PointMass, v: &Values, _: f64, h: f64) -> Result<(), ModelError> {
        let a_m_s2 = v.real(Vr::force_n) / s.mass_kg - G0_M_S2;
        s.altitude_m += s.speed_m_s * h + 0.5 * a_m_s2 * h * h;
        s.speed_m_s += a_m_s2 * h;
        s.mass_kg = (s.mass_kg - v.real(Vr::propellant_flow_kg_s) * h).max(1e-3);
        Ok(())
    }
}

arcc::export_fmi2!(Adapter<Mapping>);
