//! The `guidance` FMU: maps FMI variables onto [`arcc::guidance::Guidance`]. Nothing else
//! lives here. The commands are computed in `fmi2DoStep` from the inputs at the start of the
//! step and held until the next one, so no output depends directly on an input.

use arcc::fmi2::{Model, ModelError, Values};
use arcc::guidance::{Guidance, GuidanceInputs, GuidanceParams};
use serde::{Deserialize, Serialize};

mod variables;
pub use variables::{Vr, VARIABLES};

/// The FMU model: the core guidance, built at initialization.
#[derive(Clone, Serialize, Deserialize)]
pub struct GuidanceFmu {
    guidance: Option<Guidance>,
}

/// The guidance parameters from the FMU values.
pub fn params(v: &Values) -> GuidanceParams {
    GuidanceParams {
        target_periapsis_altitude_m: v.real(Vr::target_periapsis_altitude_m),
        target_apoapsis_altitude_m: v.real(Vr::target_apoapsis_altitude_m),
        target_inclination_rad: v.real(Vr::target_inclination_rad),
        launch_latitude_rad: v.real(Vr::launch_latitude_rad),
        burnout_altitude_m: v.real(Vr::burnout_altitude_m),
        transfer_apoapsis_bias_m: v.real(Vr::transfer_apoapsis_bias_m),
        climb_dynamic_pressure_pa: v.real(Vr::climb_dynamic_pressure_pa),
        max_dynamic_pressure_pa: v.real(Vr::max_dynamic_pressure_pa),
        rotation_speed_m_s: v.real(Vr::rotation_speed_m_s),
        rotation_pitch_rad: v.real(Vr::rotation_pitch_rad),
        climb_flight_path_angle_rad: v.real(Vr::climb_flight_path_angle_rad),
        transition_mach: v.real(Vr::transition_mach),
        transition_altitude_m: v.real(Vr::transition_altitude_m),
        transition_air_flow_kg_s: v.real(Vr::transition_air_flow_kg_s),
        flight_path_gain_1_s: v.real(Vr::flight_path_gain_1_s),
        q_time_constant_s: v.real(Vr::q_time_constant_s),
        q_integral_gain_1_s2: v.real(Vr::q_integral_gain_1_s2),
        max_q_flight_path_angle_rad: v.real(Vr::max_q_flight_path_angle_rad),
        q_throttle_gain: v.real(Vr::q_throttle_gain),
        pullup_flight_path_angle_rad: v.real(Vr::pullup_flight_path_angle_rad),
        max_alpha_rad: v.real(Vr::max_alpha_rad),
        max_normal_load_factor: v.real(Vr::max_normal_load_factor),
        max_axial_load_factor: v.real(Vr::max_axial_load_factor),
        lift_slope_area_m2_rad: v.real(Vr::lift_slope_area_m2_rad),
        elevon_moment_m3_rad: v.real(Vr::elevon_moment_m3_rad),
        max_elevon_rad: v.real(Vr::max_elevon_rad),
        max_control_moment_nm: v.real(Vr::max_control_moment_nm),
        blend_low_dynamic_pressure_pa: v.real(Vr::blend_low_dynamic_pressure_pa),
        blend_high_dynamic_pressure_pa: v.real(Vr::blend_high_dynamic_pressure_pa),
        pitch_inertia_kg_m2: v.real(Vr::pitch_inertia_kg_m2),
        pitch_natural_frequency_rad_s: v.real(Vr::pitch_natural_frequency_rad_s),
        pitch_damping_ratio: v.real(Vr::pitch_damping_ratio),
        pitch_integral_rate_1_s: v.real(Vr::pitch_integral_rate_1_s),
        max_integral_rad_s2: v.real(Vr::max_integral_rad_s2),
        design_mixture_ratio: v.real(Vr::design_mixture_ratio),
        insertion_throttle: v.real(Vr::insertion_throttle),
    }
}

/// The guidance inputs from the FMU values.
pub fn inputs(v: &Values) -> GuidanceInputs {
    GuidanceInputs {
        altitude_m: v.real(Vr::altitude_m),
        speed_m_s: v.real(Vr::speed_m_s),
        flight_path_angle_rad: v.real(Vr::flight_path_angle_rad),
        pitch_rad: v.real(Vr::pitch_rad),
        pitch_rate_rad_s: v.real(Vr::pitch_rate_rad_s),
        mach: v.real(Vr::mach),
        dynamic_pressure_pa: v.real(Vr::dynamic_pressure_pa),
        ambient_temperature_k: v.real(Vr::ambient_temperature_k),
        mass_kg: v.real(Vr::mass_kg),
        position_eci_x_m: v.real(Vr::position_eci_x_m),
        position_eci_y_m: v.real(Vr::position_eci_y_m),
        position_eci_z_m: v.real(Vr::position_eci_z_m),
        velocity_eci_x_m_s: v.real(Vr::velocity_eci_x_m_s),
        velocity_eci_y_m_s: v.real(Vr::velocity_eci_y_m_s),
        velocity_eci_z_m_s: v.real(Vr::velocity_eci_z_m_s),
        on_ground: v.boolean(Vr::on_ground),
        specific_impulse_s: v.real(Vr::specific_impulse_s),
        thrust_axial_n: v.real(Vr::thrust_axial_n),
        air_flow_kg_s: v.real(Vr::air_flow_kg_s),
    }
}

impl GuidanceFmu {
    fn guidance(&mut self) -> Result<&mut Guidance, ModelError> {
        self.guidance
            .as_mut()
            .ok_or_else(|| ModelError::Error("guidance is not initialized".into()))
    }
}

impl Model for GuidanceFmu {
    const MODEL_IDENTIFIER: &'static str = "guidance";
    const GUID: &'static str = "{3b8e2f71-5c4d-4a9e-b1f6-7d2c9e0a4b58}";
    const DESCRIPTION: &'static str = "Spaceplane guidance from the runway to orbit: takeoff, rotation, climb, constant-dynamic-pressure acceleration, pull-up, PEG linear-tangent steering to a transfer orbit, coast and insertion, with a pitch PID blending elevon and reaction control";
    const DEFAULT_EXPERIMENT: (f64, f64) = (3000.0, 0.1);

    fn variables() -> &'static [arcc::fmi2::Variable] {
        VARIABLES
    }

    fn new() -> Self {
        Self { guidance: None }
    }

    fn initialize(&mut self, values: &Values, _start_time_s: f64) -> Result<(), ModelError> {
        let g = Guidance::new(params(values)).map_err(|e| ModelError::Error(e.to_string()))?;
        inputs(values)
            .validate()
            .map_err(|e| ModelError::Error(e.to_string()))?;
        self.guidance = Some(g);
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values) -> Result<(), ModelError> {
        let o = self.guidance()?.outputs;
        v.set_real(Vr::throttle, o.throttle);
        v.set_real(Vr::mixture_ratio, o.mixture_ratio);
        v.set_real(Vr::elevon_rad, o.elevon_rad);
        v.set_real(Vr::control_moment_nm, o.control_moment_nm);
        v.set_real(Vr::pitch_command_rad, o.pitch_command_rad);
        v.set_integer(Vr::phase, o.phase.number());
        v.set_boolean(Vr::mission_complete, o.mission_complete);
        Ok(())
    }

    fn do_step(&mut self, values: &Values, time_s: f64, step_s: f64) -> Result<(), ModelError> {
        let u = inputs(values);
        self.guidance()?
            .step(&u, time_s, step_s)
            .map(|_| ())
            .map_err(|e| ModelError::Error(e.to_string()))
    }
}

arcc::export_fmi2!(GuidanceFmu);
