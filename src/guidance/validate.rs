//! The checks of the guidance parameters: ranges, and the feasibility of the target orbit.

use super::params::{GuidanceError, GuidanceParams};

use crate::validation::require as check;

impl GuidanceParams {
    /// Checks every parameter and the feasibility of the target, naming the first culprit.
    pub fn validate(&self) -> Result<(), GuidanceError> {
        use std::f64::consts::{FRAC_PI_2, PI};
        let p = self;
        let (hp, ha) = (p.target_periapsis_altitude_m, p.target_apoapsis_altitude_m);
        check(
            "target_periapsis_altitude_m",
            hp,
            (80e3..=2.0e6).contains(&hp),
            "must be within 80..2000 km (above the sensible atmosphere)",
        )?;
        check(
            "target_apoapsis_altitude_m",
            ha,
            ha.is_finite() && ha <= 4.0e7,
            "must be finite and below 40000 km",
        )?;
        check(
            "target_periapsis_altitude_m",
            hp,
            hp <= ha,
            "periapsis must not be above the apoapsis",
        )?;
        crate::rule!(
            p.launch_latitude_rad,
            p.launch_latitude_rad.abs() <= FRAC_PI_2,
            "must be within ±π/2"
        );
        crate::rule!(
            p.target_inclination_rad,
            (0.0..=PI).contains(&p.target_inclination_rad),
            "must be within 0..π"
        );
        let i_min = p.launch_latitude_rad.abs();
        let i_reach = p.target_inclination_rad >= i_min - 1e-9
            && p.target_inclination_rad <= PI - i_min + 1e-9;
        crate::rule!(p.target_inclination_rad, i_reach, "is below the launch latitude: without out-of-plane steering an inclination below |launch_latitude_rad| cannot be reached");
        crate::rule!(
            p.burnout_altitude_m,
            p.burnout_altitude_m >= 60e3 && p.burnout_altitude_m <= hp,
            "must be within 60 km .. target_periapsis_altitude_m"
        );
        crate::rule!(
            p.climb_dynamic_pressure_pa,
            p.climb_dynamic_pressure_pa > 1e3
                && p.climb_dynamic_pressure_pa <= p.max_dynamic_pressure_pa,
            "must be within 1 kPa .. max_dynamic_pressure_pa"
        );
        crate::rule!(
            p.max_dynamic_pressure_pa,
            p.max_dynamic_pressure_pa <= 2e5,
            "must not exceed 200 kPa"
        );
        crate::rule!(
            p.rotation_speed_m_s,
            p.rotation_speed_m_s > 0.0 && p.rotation_speed_m_s < 400.0,
            "must be within (0, 400) m/s"
        );
        crate::rule!(
            p.rotation_pitch_rad,
            p.rotation_pitch_rad > 0.0 && p.rotation_pitch_rad < 0.5,
            "must be within (0, 0.5) rad"
        );
        crate::rule!(
            p.climb_flight_path_angle_rad,
            p.climb_flight_path_angle_rad > 0.0 && p.climb_flight_path_angle_rad < 1.2,
            "must be within (0, 1.2) rad"
        );
        crate::rule!(
            p.transition_mach,
            p.transition_mach > 1.0 && p.transition_mach <= 25.0,
            "must be within (1, 25]"
        );
        crate::rule!(
            p.transition_altitude_m,
            p.transition_altitude_m > 5e3,
            "must be above 5 km"
        );
        crate::rule!(
            p.transition_air_flow_kg_s,
            p.transition_air_flow_kg_s >= 0.0,
            "must not be negative"
        );
        crate::rule!(
            p.flight_path_gain_1_s,
            p.flight_path_gain_1_s > 0.0 && p.flight_path_gain_1_s <= 10.0,
            "must be within (0, 10] 1/s"
        );
        crate::rule!(
            p.q_time_constant_s,
            p.q_time_constant_s > 0.0,
            "must be positive"
        );
        crate::rule!(
            p.q_integral_gain_1_s2,
            p.q_integral_gain_1_s2 >= 0.0,
            "must not be negative"
        );
        crate::rule!(
            p.max_q_flight_path_angle_rad,
            p.max_q_flight_path_angle_rad > 0.0 && p.max_q_flight_path_angle_rad < 1.5,
            "must be within (0, 1.5) rad"
        );
        crate::rule!(
            p.q_throttle_gain,
            p.q_throttle_gain >= 0.0,
            "must not be negative"
        );
        crate::rule!(
            p.pullup_flight_path_angle_rad,
            p.pullup_flight_path_angle_rad > 0.0 && p.pullup_flight_path_angle_rad < 1.2,
            "must be within (0, 1.2) rad"
        );
        crate::rule!(
            p.max_alpha_rad,
            p.max_alpha_rad > 0.0 && p.max_alpha_rad < 0.7,
            "must be within (0, 0.7) rad"
        );
        crate::rule!(
            p.max_normal_load_factor,
            p.max_normal_load_factor > 1.0,
            "must exceed 1 g"
        );
        crate::rule!(
            p.max_axial_load_factor,
            p.max_axial_load_factor > 1.0,
            "must exceed 1 g"
        );
        crate::rule!(
            p.lift_slope_area_m2_rad,
            p.lift_slope_area_m2_rad > 0.0,
            "must be positive"
        );
        crate::rule!(
            p.elevon_moment_m3_rad,
            p.elevon_moment_m3_rad != 0.0,
            "must not be zero"
        );
        crate::rule!(
            p.max_elevon_rad,
            p.max_elevon_rad > 0.0 && p.max_elevon_rad < 0.8,
            "must be within (0, 0.8) rad"
        );
        crate::rule!(
            p.max_control_moment_nm,
            p.max_control_moment_nm > 0.0,
            "must be positive"
        );
        crate::rule!(
            p.blend_low_dynamic_pressure_pa,
            p.blend_low_dynamic_pressure_pa >= 0.0,
            "must not be negative"
        );
        crate::rule!(
            p.blend_high_dynamic_pressure_pa,
            p.blend_high_dynamic_pressure_pa > p.blend_low_dynamic_pressure_pa,
            "must exceed blend_low_dynamic_pressure_pa"
        );
        crate::rule!(
            p.pitch_inertia_kg_m2,
            p.pitch_inertia_kg_m2 > 0.0,
            "must be positive"
        );
        crate::rule!(
            p.pitch_natural_frequency_rad_s,
            p.pitch_natural_frequency_rad_s > 0.0 && p.pitch_natural_frequency_rad_s <= 10.0,
            "must be within (0, 10] rad/s"
        );
        crate::rule!(
            p.pitch_damping_ratio,
            p.pitch_damping_ratio > 0.0 && p.pitch_damping_ratio <= 3.0,
            "must be within (0, 3]"
        );
        crate::rule!(
            p.pitch_integral_rate_1_s,
            p.pitch_integral_rate_1_s >= 0.0,
            "must not be negative"
        );
        crate::rule!(
            p.max_integral_rad_s2,
            p.max_integral_rad_s2 >= 0.0,
            "must not be negative"
        );
        crate::rule!(
            p.design_mixture_ratio,
            p.design_mixture_ratio > 0.0 && p.design_mixture_ratio < 20.0,
            "must be within (0, 20)"
        );
        crate::rule!(
            p.insertion_throttle,
            p.insertion_throttle > 0.0 && p.insertion_throttle <= 1.0,
            "must be within (0, 1]"
        );
        crate::rule!(
            p.airbreathing_equivalence_ratio,
            (0.0..=4.0).contains(&p.airbreathing_equivalence_ratio),
            "must be within 0..4"
        );
        crate::rule!(
            p.airbreathing_rocket_throttle,
            p.airbreathing_rocket_throttle > 0.0 && p.airbreathing_rocket_throttle <= 1.0,
            "must be within (0, 1]"
        );
        crate::rule!(
            p.airbreathing_rocket_mach,
            p.airbreathing_rocket_mach >= 0.0,
            "must not be negative"
        );
        crate::rule!(
            p.transonic_dynamic_pressure_pa,
            p.transonic_dynamic_pressure_pa > 1e3
                && p.transonic_dynamic_pressure_pa <= p.max_dynamic_pressure_pa,
            "must be within 1 kPa..max_dynamic_pressure_pa"
        );
        crate::rule!(
            p.transonic_end_mach,
            p.transonic_end_mach >= 0.0,
            "must not be negative"
        );
        crate::rule!(
            p.climb_q_mach,
            p.climb_q_mach > p.transonic_end_mach,
            "must be above transonic_end_mach"
        );
        Ok(())
    }
}
