//! Parameters of the guidance and their defaults, and the guidance errors (the checks are in
//! [`super::validate`]).

use serde::{Deserialize, Serialize};

/// Guidance parameters. Angles in rad, pressures in Pa, altitudes above the equatorial radius
/// (the convention of the navigation's apoapsis and periapsis outputs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GuidanceParams {
    /// Target periapsis altitude (m). Default 100 km.
    pub target_periapsis_altitude_m: f64,
    /// Target apoapsis altitude (m). Default 400 km.
    pub target_apoapsis_altitude_m: f64,
    /// Target inclination (rad). Default 30.4° (due-east launch from the default runway). It
    /// is reached by the launch azimuth (the runway heading): the vehicle flies wings level and
    /// has no out-of-plane control, so guidance only checks that it is reachable.
    pub target_inclination_rad: f64,
    /// Geodetic latitude of the runway (rad), same name as in vehicle_dynamics. Default 30.4°.
    pub launch_latitude_rad: f64,
    /// Altitude of the ascent burn's cutoff, the periapsis of the transfer orbit (m).
    /// Default 100 km.
    pub burnout_altitude_m: f64,
    /// The ascent burn aims the transfer orbit's apoapsis this far above the target apoapsis
    /// (m), so that the insertion can start where the radius crosses the target apoapsis
    /// even after J2 and drag have lowered the coast arc. Default 20 km.
    pub transfer_apoapsis_bias_m: f64,
    /// Dynamic pressure held in the constant-q phase (Pa). Default 50 kPa.
    pub climb_dynamic_pressure_pa: f64,
    /// Highest dynamic pressure allowed anywhere (Pa). Default 60 kPa.
    pub max_dynamic_pressure_pa: f64,
    /// Speed at which rotation starts on the runway (m/s). Default 120 m/s.
    pub rotation_speed_m_s: f64,
    /// Pitch held during the rotation (rad). Default 10°.
    pub rotation_pitch_rad: f64,
    /// Flight-path angle of the climb-out (rad). Default 12°.
    pub climb_flight_path_angle_rad: f64,
    /// Mach number that ends the constant-q acceleration. Default 6.
    pub transition_mach: f64,
    /// Altitude that ends the constant-q acceleration, whichever comes first (m). Default 40 km.
    pub transition_altitude_m: f64,
    /// Engine criterion: when positive, the transition also starts once the engine's air flow
    /// falls below it after having exceeded it (kg/s). Default 0 (off).
    pub transition_air_flow_kg_s: f64,
    /// Gain of the flight-path loop, γ̇ = k (γ_cmd − γ) (1/s). Default 0.5.
    pub flight_path_gain_1_s: f64,
    /// Time constant of the dynamic-pressure loop of the constant-q phase (s). Default 4.
    pub q_time_constant_s: f64,
    /// Integral gain of the dynamic-pressure loop (1/s²). Default 0.02.
    pub q_integral_gain_1_s2: f64,
    /// Steepest flight-path angle the constant-q law may ask for (rad). Default 45°.
    pub max_q_flight_path_angle_rad: f64,
    /// Throttle reduction per unit of relative dynamic-pressure excess. Default 30.
    pub q_throttle_gain: f64,
    /// Flight-path angle that ends the pull-up and hands over to the steering law (rad).
    /// Default 15°.
    pub pullup_flight_path_angle_rad: f64,
    /// Largest angle of attack commanded in the atmosphere (rad). Default 10°.
    pub max_alpha_rad: f64,
    /// Largest normal load factor (g) of the whole normal force, the lift plus the engine's own
    /// normal force (`thrust_normal_n`), in either direction ([`super::laws::alpha_range_rad`]).
    /// Default 2.5.
    pub max_normal_load_factor: f64,
    /// Largest axial acceleration in rocket flight over g0, met by throttling. Default 4.
    pub max_axial_load_factor: f64,
    /// Lift-curve slope times reference area, the guidance's lift model L = q S CLα α (m²/rad).
    /// Default 1750 (700 m² and 2.5 per rad).
    pub lift_slope_area_m2_rad: f64,
    /// Elevon pitching moment per dynamic pressure and per radian, S c Cm_δ (m³/rad); its
    /// sign sets the elevon convention. Default −21000 (700 m², 60 m, Cm_δ = −0.5 per rad:
    /// positive elevon, trailing edge down, pitches the nose down).
    pub elevon_moment_m3_rad: f64,
    /// Largest elevon deflection (rad). Default 20°.
    pub max_elevon_rad: f64,
    /// Largest reaction-control pitching moment (N·m). Default 5e6.
    pub max_control_moment_nm: f64,
    /// Dynamic pressure below which only reaction control is used (Pa). Default 500.
    pub blend_low_dynamic_pressure_pa: f64,
    /// Dynamic pressure above which only the elevon is used (Pa). Default 5 kPa.
    pub blend_high_dynamic_pressure_pa: f64,
    /// Pitch moment of inertia the controller assumes (kg·m²). Default 8e7 (vehicle_dynamics).
    pub pitch_inertia_kg_m2: f64,
    /// Natural frequency of the pitch loop (rad/s). Default 1.5.
    pub pitch_natural_frequency_rad_s: f64,
    /// Damping ratio of the pitch loop. Default 0.9.
    pub pitch_damping_ratio: f64,
    /// Integral gain of the pitch loop, in units of the natural frequency (1/s). Default 0.3.
    pub pitch_integral_rate_1_s: f64,
    /// Largest angular acceleration the integrator may hold (rad/s²), the anti-windup clamp.
    /// Default 0.05.
    pub max_integral_rad_s2: f64,
    /// Rocket mixture ratio commanded (O/F), the `mixture_ratio` output. Default 6.
    pub design_mixture_ratio: f64,
    /// Throttle of the orbit insertion burn (0–1]. Default 0.1.
    pub insertion_throttle: f64,
    /// Equivalence ratio of the duct's air with all the engine's hydrogen at full throttle; the
    /// `duct_equivalence_ratio` output is this times the throttle (an ARCC engine injects duct
    /// fuel up to it, so its thrust follows the throttle; a pure rocket ignores it). Default 1
    /// (stoichiometric).
    pub airbreathing_equivalence_ratio: f64,
    /// Factor on the rockets' throttle in the constant-q climb and the transition from
    /// `airbreathing_rocket_mach` on, while the duct fuel keeps following the full command:
    /// at ram and scram speeds an ARCC's duct burns the air at a far higher specific impulse
    /// than its rockets give. Default 1 (the rockets follow the command, as a pure rocket).
    pub airbreathing_rocket_throttle: f64,
    /// Mach number from which `airbreathing_rocket_throttle` applies. Default 3.
    pub airbreathing_rocket_mach: f64,
    /// Dynamic pressure the constant-q law holds up to `transonic_end_mach` (Pa): the
    /// transonic drag rise (C_D S about twice its supersonic value near Mach 1) is cheapest
    /// crossed at a lower q. Default 50 kPa, `climb_dynamic_pressure_pa`'s default (no
    /// transonic schedule).
    pub transonic_dynamic_pressure_pa: f64,
    /// Mach number up to which `transonic_dynamic_pressure_pa` is held. Default 1.2.
    pub transonic_end_mach: f64,
    /// Mach number from which `climb_dynamic_pressure_pa` is held; between `transonic_end_mach`
    /// and it the target rises linearly in Mach. Default 2.
    pub climb_q_mach: f64,
}

/// One degree in radians.
const DEG: f64 = std::f64::consts::PI / 180.0;

impl GuidanceParams {
    /// The defaults (the FMU's parameter starts are these).
    pub const DEFAULT: Self = Self {
        target_periapsis_altitude_m: 100e3,
        target_apoapsis_altitude_m: 400e3,
        target_inclination_rad: 30.4 * DEG,
        launch_latitude_rad: 30.4 * DEG,
        burnout_altitude_m: 100e3,
        transfer_apoapsis_bias_m: 20e3,
        climb_dynamic_pressure_pa: 50e3,
        max_dynamic_pressure_pa: 60e3,
        rotation_speed_m_s: 120.0,
        rotation_pitch_rad: 10.0 * DEG,
        climb_flight_path_angle_rad: 12.0 * DEG,
        transition_mach: 6.0,
        transition_altitude_m: 40e3,
        transition_air_flow_kg_s: 0.0,
        flight_path_gain_1_s: 0.5,
        q_time_constant_s: 4.0,
        q_integral_gain_1_s2: 0.02,
        max_q_flight_path_angle_rad: 45.0 * DEG,
        q_throttle_gain: 30.0,
        pullup_flight_path_angle_rad: 15.0 * DEG,
        max_alpha_rad: 10.0 * DEG,
        max_normal_load_factor: 2.5,
        max_axial_load_factor: 4.0,
        lift_slope_area_m2_rad: 1750.0,
        elevon_moment_m3_rad: -21000.0,
        max_elevon_rad: 20.0 * DEG,
        max_control_moment_nm: 5e6,
        blend_low_dynamic_pressure_pa: 500.0,
        blend_high_dynamic_pressure_pa: 5e3,
        pitch_inertia_kg_m2: 8e7,
        pitch_natural_frequency_rad_s: 1.5,
        pitch_damping_ratio: 0.9,
        pitch_integral_rate_1_s: 0.3,
        max_integral_rad_s2: 0.05,
        design_mixture_ratio: 6.0,
        airbreathing_equivalence_ratio: 1.0,
        airbreathing_rocket_throttle: 1.0,
        airbreathing_rocket_mach: 3.0,
        transonic_dynamic_pressure_pa: 50e3,
        transonic_end_mach: 1.2,
        climb_q_mach: 2.0,
        insertion_throttle: 0.1,
    };
}

impl Default for GuidanceParams {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// What can go wrong in guidance.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GuidanceError {
    /// A parameter is out of range, or the targets are impossible.
    #[error("parameter {0}")]
    Parameter(#[from] crate::validation::InvalidValue),
    /// No guidance input has this name.
    #[error("`{0}` is not a guidance input")]
    UnknownInput(String),
    /// An input is NaN or infinite.
    #[error("input `{name}` = {value} is not finite")]
    Input {
        /// Input name.
        name: &'static str,
        /// Its value.
        value: f64,
    },
}

impl crate::validation::ErrorClass for GuidanceError {
    /// Every guidance error is bad input (a parameter, an unknown or non-finite input): a
    /// smaller step does not help.
    fn may_succeed_with_smaller_step(&self) -> bool {
        false
    }
}
