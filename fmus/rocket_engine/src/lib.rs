//! The `rocket_engine` FMU: maps FMI variables onto [`arcc::engine::RocketEngine`], the ARCC
//! engine's pure-rocket limit, behind the arcc_engine interface so that the ARCC engine can
//! take its place in a system unchanged.

use arcc::engine::{RocketEngine, RocketEngineParams};
use arcc::fmi2::{Model, ModelError, Values};
use serde::{Deserialize, Serialize};

mod variables;
pub use variables::{Vr, VARIABLES};

/// The FMU model: the engine, built at initialization.
#[derive(Clone, Serialize, Deserialize)]
pub struct RocketEngineFmu {
    engine: Option<RocketEngine>,
}

/// The core parameters from the FMU's values.
pub fn params(v: &Values) -> RocketEngineParams {
    RocketEngineParams {
        strut_count: v.integer(Vr::strut_count),
        rocket_throat_area_m2: v.real(Vr::rocket_throat_area_m2),
        chamber_pressure_max_pa: v.real(Vr::chamber_pressure_max_pa),
        chamber_pressure_min_pa: v.real(Vr::chamber_pressure_min_pa),
        rocket_expansion_ratio: v.real(Vr::rocket_expansion_ratio),
        thrust_offset_m: v.real(Vr::thrust_offset_m),
    }
}

impl Model for RocketEngineFmu {
    const MODEL_IDENTIFIER: &'static str = "rocket_engine";
    const GUID: &'static str = "{3c9e2b71-5d4a-4f8e-9a61-7b2d0c4e8f15}";
    const DESCRIPTION: &'static str = "The ARCC engine's pure-rocket limit: LO2/LH2 strut rockets with shifting-equilibrium performance, behind the arcc_engine interface";
    const DEFAULT_EXPERIMENT: (f64, f64) = (10.0, 0.01);

    fn variables() -> &'static [arcc::fmi2::Variable] {
        VARIABLES
    }

    fn new() -> Self {
        Self { engine: None }
    }

    fn initialize(&mut self, values: &Values, _start_time_s: f64) -> Result<(), ModelError> {
        if self
            .engine
            .as_ref()
            .is_some_and(|e| e.params == params(values))
        {
            return Ok(()); // already tabulated for these parameters
        }
        let engine =
            RocketEngine::new(params(values)).map_err(|e| ModelError::Error(e.to_string()))?;
        self.engine = Some(engine);
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values) -> Result<(), ModelError> {
        let engine = self
            .engine
            .as_ref()
            .ok_or_else(|| ModelError::Error("rocket_engine is not initialized".into()))?;
        // Empty tanks (from vehicle_dynamics): the engines give nothing, whatever the throttle.
        let throttle = if v.boolean(Vr::propellant_exhausted) {
            0.0
        } else {
            v.real(Vr::throttle)
        };
        let o = engine
            .evaluate(
                throttle,
                v.real(Vr::mixture_ratio),
                v.real(Vr::ambient_pressure_pa),
            )
            .map_err(|e| ModelError::Error(e.to_string()))?;
        v.set_real(Vr::thrust_axial_n, o.thrust_axial_n);
        v.set_real(Vr::thrust_normal_n, o.thrust_normal_n);
        v.set_real(Vr::thrust_moment_nm, o.thrust_moment_nm);
        v.set_real(Vr::propellant_flow_kg_s, o.propellant_flow_kg_s);
        v.set_real(Vr::lox_flow_kg_s, o.lox_flow_kg_s);
        v.set_real(Vr::lh2_flow_kg_s, o.lh2_flow_kg_s);
        v.set_real(Vr::air_flow_kg_s, 0.0);
        v.set_real(Vr::specific_impulse_s, o.specific_impulse_s);
        v.set_real(Vr::thrust_augmentation, 1.0);
        v.set_integer(Vr::operating_phase, 3);
        v.set_real(Vr::chamber_pressure_pa, o.chamber_pressure_pa);
        v.set_real(Vr::nozzle_exit_pressure_ratio, o.nozzle_exit_pressure_ratio);
        v.set_real(Vr::nozzle_exit_mach, o.nozzle_exit_mach);
        Ok(())
    }

    fn do_step(&mut self, _values: &Values, _time_s: f64, _step_s: f64) -> Result<(), ModelError> {
        Ok(()) // no state: the outputs follow the inputs
    }
}

arcc::export_fmi2!(RocketEngineFmu);
