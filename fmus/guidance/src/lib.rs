//! The `guidance` FMU: maps FMI variables onto [`arcc::guidance::Guidance`]. Nothing else
//! lives here. The commands are computed in `fmi2DoStep` from the inputs at the start of the
//! step and held until the next one, so no output depends directly on an input.

use arcc::fmi2::{Adapter, CoreModel, ModelError, Values, Variable};
use arcc::guidance::{Guidance, GuidanceInputs, GuidanceParams};

mod variables;
pub use variables::{Vr, VARIABLES};

/// The mapping of the variables onto the guidance.
pub struct Mapping;

/// The FMU model.
pub type GuidanceFmu = Adapter<Mapping>;

/// The guidance inputs from the FMU values.
pub fn inputs(v: &Values) -> GuidanceInputs {
    arcc::read_fields! { v, Vr, GuidanceInputs {
        altitude_m, speed_m_s, flight_path_angle_rad, pitch_rad, pitch_rate_rad_s, mach,
        dynamic_pressure_pa, ambient_temperature_k, mass_kg, position_eci_x_m, position_eci_y_m,
        position_eci_z_m, velocity_eci_x_m_s, velocity_eci_y_m_s, velocity_eci_z_m_s, on_ground,
        specific_impulse_s, thrust_axial_n, air_flow_kg_s, thrust_normal_n, min_throttle,
        periapsis_altitude_m, j2_periapsis_altitude_m,
    } }
}

impl CoreModel for Mapping {
    type Params = GuidanceParams;
    type Core = Guidance;
    const MODEL_IDENTIFIER: &'static str = "guidance";
    const GUID: &'static str = "{3b8e2f71-5c4d-4a9e-b1f6-7d2c9e0a4b58}";
    const DESCRIPTION: &'static str = "Spaceplane guidance from the runway to orbit: takeoff, rotation, climb, constant-dynamic-pressure acceleration, pull-up, PEG linear-tangent steering to a transfer orbit, coast and insertion, with a pitch PID blending elevon and reaction control";
    const DEFAULT_EXPERIMENT: (f64, f64) = (3000.0, 0.1);

    fn variables() -> &'static [Variable] {
        VARIABLES
    }

    fn params(v: &Values) -> GuidanceParams {
        arcc::read_fields! { v, Vr, GuidanceParams {
            target_periapsis_altitude_m, target_apoapsis_altitude_m, target_inclination_rad,
            launch_latitude_rad, burnout_altitude_m, transfer_apoapsis_bias_m,
            climb_dynamic_pressure_pa, max_dynamic_pressure_pa, rotation_speed_m_s,
            rotation_pitch_rad, climb_flight_path_angle_rad, transition_mach, transition_altitude_m,
            transition_air_flow_kg_s, flight_path_gain_1_s, q_time_constant_s, q_integral_gain_1_s2,
            max_q_flight_path_angle_rad, q_throttle_gain, pullup_flight_path_angle_rad,
            max_alpha_rad, max_normal_load_factor, max_axial_load_factor, lift_slope_area_m2_rad,
            elevon_moment_m3_rad, max_elevon_rad, max_control_moment_nm,
            blend_low_dynamic_pressure_pa, blend_high_dynamic_pressure_pa, pitch_inertia_kg_m2,
            pitch_natural_frequency_rad_s, pitch_damping_ratio, pitch_integral_rate_1_s,
            max_integral_rad_s2, design_mixture_ratio, insertion_throttle,
            airbreathing_equivalence_ratio, airbreathing_rocket_throttle, airbreathing_rocket_mach,
            transonic_dynamic_pressure_pa, transonic_end_mach, climb_q_mach,
        } }
    }

    fn build(p: &GuidanceParams, v: &Values, _: f64) -> Result<Guidance, ModelError> {
        let g = Guidance::new(*p)?;
        inputs(v).validate()?;
        Ok(g)
    }

    fn outputs(g: &mut Guidance, v: &mut Values) -> Result<(), ModelError> {
        arcc::write_fields! { v, g.outputs, Vr, [
            throttle, mixture_ratio, elevon_rad, control_moment_nm, pitch_command_rad,
            mission_complete, duct_equivalence_ratio,
        ] }
        v.set_integer(Vr::phase, g.outputs.phase.number());
        Ok(())
    }

    fn step(g: &mut Guidance, v: &Values, time_s: f64, step_s: f64) -> Result<(), ModelError> {
        g.step(&inputs(v), time_s, step_s)?;
        Ok(())
    }
}

arcc::export_fmi2!(GuidanceFmu);
arcc::export_fmi3!(GuidanceFmu);
