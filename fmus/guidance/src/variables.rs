//! The variable table of `guidance` (value reference = position). Parameter starts are
//! [`arcc::guidance::GuidanceParams::DEFAULT`].

use arcc::guidance::GuidanceParams as P;
use std::f64::consts::PI;

arcc::fmi2_variables! {
    // Parameters: the target
    target_periapsis_altitude_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.target_periapsis_altitude_m), "Target periapsis altitude above the equatorial radius (80..2000 km, not above the apoapsis)";
    target_apoapsis_altitude_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.target_apoapsis_altitude_m), "Target apoapsis altitude above the equatorial radius";
    target_inclination_rad: Real, Parameter, Fixed, "rad", start Some(P::DEFAULT.target_inclination_rad), "Target inclination; reached by the runway heading (no out-of-plane steering), so it must not be below |launch_latitude_rad|";
    launch_latitude_rad: Real, Parameter, Fixed, "rad", start Some(P::DEFAULT.launch_latitude_rad), "Geodetic latitude of the runway (as in vehicle_dynamics)";
    burnout_altitude_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.burnout_altitude_m), "Altitude of the ascent burn's cutoff, the transfer orbit's periapsis (60 km .. target periapsis)";
    transfer_apoapsis_bias_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.transfer_apoapsis_bias_m), "Transfer orbit apoapsis above the target apoapsis; the insertion starts at the target radius";
    // Parameters: atmospheric phases
    climb_dynamic_pressure_pa: Real, Parameter, Fixed, "Pa", start Some(P::DEFAULT.climb_dynamic_pressure_pa), "Dynamic pressure held in the constant-q acceleration";
    max_dynamic_pressure_pa: Real, Parameter, Fixed, "Pa", start Some(P::DEFAULT.max_dynamic_pressure_pa), "Largest dynamic pressure; thrust is bled above it";
    rotation_speed_m_s: Real, Parameter, Fixed, "m/s", start Some(P::DEFAULT.rotation_speed_m_s), "Runway speed at which the rotation starts";
    rotation_pitch_rad: Real, Parameter, Fixed, "rad", start Some(P::DEFAULT.rotation_pitch_rad), "Pitch held in the rotation";
    climb_flight_path_angle_rad: Real, Parameter, Fixed, "rad", start Some(P::DEFAULT.climb_flight_path_angle_rad), "Flight-path angle of the climb-out";
    transition_mach: Real, Parameter, Fixed, "", start Some(P::DEFAULT.transition_mach), "Mach number that ends the constant-q acceleration";
    transition_altitude_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.transition_altitude_m), "Altitude that ends the constant-q acceleration (whichever comes first)";
    transition_air_flow_kg_s: Real, Parameter, Fixed, "kg/s", start Some(P::DEFAULT.transition_air_flow_kg_s), "Engine criterion: transition when the air flow falls below this after exceeding it (0: off)";
    flight_path_gain_1_s: Real, Parameter, Fixed, "1/s", start Some(P::DEFAULT.flight_path_gain_1_s), "Flight-path loop gain, d(gamma)/dt = k (gamma_cmd - gamma)";
    q_time_constant_s: Real, Parameter, Fixed, "s", start Some(P::DEFAULT.q_time_constant_s), "Time constant of the dynamic-pressure loop";
    q_integral_gain_1_s2: Real, Parameter, Fixed, "1/s2", start Some(P::DEFAULT.q_integral_gain_1_s2), "Integral gain of the dynamic-pressure loop";
    max_q_flight_path_angle_rad: Real, Parameter, Fixed, "rad", start Some(P::DEFAULT.max_q_flight_path_angle_rad), "Steepest flight-path angle the constant-q law asks for";
    q_throttle_gain: Real, Parameter, Fixed, "", start Some(P::DEFAULT.q_throttle_gain), "Throttle reduction per unit relative dynamic-pressure excess";
    pullup_flight_path_angle_rad: Real, Parameter, Fixed, "rad", start Some(P::DEFAULT.pullup_flight_path_angle_rad), "Flight-path angle that ends the pull-up";
    max_alpha_rad: Real, Parameter, Fixed, "rad", start Some(P::DEFAULT.max_alpha_rad), "Largest angle of attack commanded in the air";
    max_normal_load_factor: Real, Parameter, Fixed, "", start Some(P::DEFAULT.max_normal_load_factor), "Largest normal load factor (g) of the lift plus the engine normal force thrust_normal_n";
    max_axial_load_factor: Real, Parameter, Fixed, "", start Some(P::DEFAULT.max_axial_load_factor), "Largest axial acceleration in rocket flight (g), by throttling";
    lift_slope_area_m2_rad: Real, Parameter, Fixed, "m2/rad", start Some(P::DEFAULT.lift_slope_area_m2_rad), "Guidance lift model: reference area times lift-curve slope";
    // Parameters: attitude control
    elevon_moment_m3_rad: Real, Parameter, Fixed, "m3/rad", start Some(P::DEFAULT.elevon_moment_m3_rad), "Elevon moment per dynamic pressure per radian, S c Cm_delta (its sign sets the elevon convention)";
    max_elevon_rad: Real, Parameter, Fixed, "rad", start Some(P::DEFAULT.max_elevon_rad), "Largest elevon deflection";
    max_control_moment_nm: Real, Parameter, Fixed, "N.m", start Some(P::DEFAULT.max_control_moment_nm), "Largest reaction-control pitching moment";
    blend_low_dynamic_pressure_pa: Real, Parameter, Fixed, "Pa", start Some(P::DEFAULT.blend_low_dynamic_pressure_pa), "Below this dynamic pressure only reaction control is used";
    blend_high_dynamic_pressure_pa: Real, Parameter, Fixed, "Pa", start Some(P::DEFAULT.blend_high_dynamic_pressure_pa), "Above this dynamic pressure only the elevon is used";
    pitch_inertia_kg_m2: Real, Parameter, Fixed, "kg.m2", start Some(P::DEFAULT.pitch_inertia_kg_m2), "Pitch moment of inertia the controller assumes";
    pitch_natural_frequency_rad_s: Real, Parameter, Fixed, "rad/s", start Some(P::DEFAULT.pitch_natural_frequency_rad_s), "Natural frequency of the pitch loop";
    pitch_damping_ratio: Real, Parameter, Fixed, "", start Some(P::DEFAULT.pitch_damping_ratio), "Damping ratio of the pitch loop";
    pitch_integral_rate_1_s: Real, Parameter, Fixed, "1/s", start Some(P::DEFAULT.pitch_integral_rate_1_s), "Integral gain of the pitch loop relative to the proportional one";
    max_integral_rad_s2: Real, Parameter, Fixed, "rad/s2", start Some(P::DEFAULT.max_integral_rad_s2), "Anti-windup clamp of the pitch integral (angular acceleration)";
    design_mixture_ratio: Real, Parameter, Fixed, "", start Some(P::DEFAULT.design_mixture_ratio), "Rocket mixture ratio (O/F) commanded";
    insertion_throttle: Real, Parameter, Fixed, "", start Some(P::DEFAULT.insertion_throttle), "Throttle of the orbit insertion burn";
    // Inputs: navigation (vehicle_dynamics outputs) and engine
    altitude_m: Real, Input, Continuous, "m", start Some(0.0), min -1.0e7, max 1.0e10, "Geodetic altitude";
    speed_m_s: Real, Input, Continuous, "m/s", start Some(0.0), min 0.0, max 1.0e5, "Earth-relative speed";
    flight_path_angle_rad: Real, Input, Continuous, "rad", start Some(0.0), min -PI, max PI, "Flight-path angle";
    pitch_rad: Real, Input, Continuous, "rad", start Some(0.0), "Pitch above the local horizontal";
    pitch_rate_rad_s: Real, Input, Continuous, "rad/s", start Some(0.0), min -100.0, max 100.0, "Inertial pitch rate";
    mach: Real, Input, Continuous, "", start Some(0.0), min 0.0, max 40.0, "Mach number";
    dynamic_pressure_pa: Real, Input, Continuous, "Pa", start Some(0.0), min 0.0, max 1.0e7, "Dynamic pressure";
    ambient_temperature_k: Real, Input, Continuous, "K", start Some(288.15), min 0.0, max 1.0e4, "Ambient temperature (density scale height)";
    mass_kg: Real, Input, Continuous, "kg", start Some(350000.0), min 0.0, max 1.0e8, "Vehicle mass";
    position_eci_x_m: Real, Input, Continuous, "m", start Some(0.0), min -1.0e10, max 1.0e10, "ECI position x";
    position_eci_y_m: Real, Input, Continuous, "m", start Some(0.0), min -1.0e10, max 1.0e10, "ECI position y";
    position_eci_z_m: Real, Input, Continuous, "m", start Some(0.0), min -1.0e10, max 1.0e10, "ECI position z";
    velocity_eci_x_m_s: Real, Input, Continuous, "m/s", start Some(0.0), min -1.0e5, max 1.0e5, "ECI velocity x";
    velocity_eci_y_m_s: Real, Input, Continuous, "m/s", start Some(0.0), min -1.0e5, max 1.0e5, "ECI velocity y";
    velocity_eci_z_m_s: Real, Input, Continuous, "m/s", start Some(0.0), min -1.0e5, max 1.0e5, "ECI velocity z";
    on_ground: Boolean, Input, Discrete, "", start Some(1.0), "Rolling on the runway";
    specific_impulse_s: Real, Input, Continuous, "s", start Some(0.0), min 0.0, max 1.0e5, "Engine specific impulse";
    thrust_axial_n: Real, Input, Continuous, "N", start Some(0.0), min -1.0e9, max 1.0e9, "Engine thrust along body x";
    air_flow_kg_s: Real, Input, Continuous, "kg/s", start Some(0.0), min 0.0, max 1.0e6, "Engine air mass flow";
    // Outputs: computed in the step from the inputs at its start and held (no feedthrough)
    throttle: Real, Output, Discrete, "", start None, "Engine throttle 0..1", deps [];
    mixture_ratio: Real, Output, Discrete, "", start None, "Rocket mixture ratio (O/F)", deps [];
    elevon_rad: Real, Output, Discrete, "rad", start None, "Elevon deflection (sign as elevon_moment_m3_rad)", deps [];
    control_moment_nm: Real, Output, Discrete, "N.m", start None, "Reaction-control pitching moment, nose-up positive", deps [];
    pitch_command_rad: Real, Output, Discrete, "rad", start None, "Pitch the attitude loop tracks", deps [];
    phase: Integer, Output, Discrete, "", start None, "Flight phase: 0 takeoff roll, 1 rotation, 2 climb, 3 constant-q, 4 transition, 5 rocket ascent, 6 coast, 7 insertion, 8 done", deps [];
    mission_complete: Boolean, Output, Discrete, "", start None, "The target orbit is reached", deps [];
    // Added for the ARCC engine (at the end, so earlier value references stay)
    airbreathing_equivalence_ratio: Real, Parameter, Fixed, "", start Some(P::DEFAULT.airbreathing_equivalence_ratio), min 0.0, max 4.0, "Equivalence ratio of the duct air with all the engine's hydrogen at full throttle (the duct_equivalence_ratio output is this times the throttle)";
    airbreathing_rocket_throttle: Real, Parameter, Fixed, "", start Some(P::DEFAULT.airbreathing_rocket_throttle), min 1.0e-6, max 1.0, "Factor on the rockets' throttle in the constant-q climb and transition from airbreathing_rocket_mach on (the duct fuel keeps the full command)";
    airbreathing_rocket_mach: Real, Parameter, Fixed, "", start Some(P::DEFAULT.airbreathing_rocket_mach), min 0.0, "Mach number from which airbreathing_rocket_throttle applies";
    thrust_normal_n: Real, Input, Continuous, "N", start Some(0.0), min -1.0e9, max 1.0e9, "Engine force along body z, upward (an ARCC's nozzle ramp), counted with the lift by the flight-path law";
    duct_equivalence_ratio: Real, Output, Discrete, "", start None, "Overall equivalence ratio of the engine's duct air with all its hydrogen: airbreathing_equivalence_ratio times the throttle (ARCC engines; a pure rocket ignores it)", deps [];
    // Added after the outputs to keep the value references of the table above
    min_throttle: Real, Input, Discrete, "", start Some(arcc::engine::RocketEngineParams::DEFAULT.chamber_pressure_min_pa / arcc::engine::RocketEngineParams::DEFAULT.chamber_pressure_max_pa), min 0.0, max 0.999, "The engine's lowest running throttle (connect from the engine's min_throttle; start: the default engines' 10/100 bar); no throttle command falls inside (0, min_throttle)";
    periapsis_altitude_m: Real, Input, Continuous, "m", start Some(0.0), min -1.0e10, max 1.0e10, "Osculating periapsis altitude above the equatorial radius (from vehicle_dynamics)";
    j2_periapsis_altitude_m: Real, Input, Continuous, "m", start Some(0.0), min -1.0e10, max 1.0e10, "Lowest altitude over one J2 revolution (from vehicle_dynamics): the target periapsis means this; the insertion aims the osculating periapsis higher by periapsis_altitude_m - j2_periapsis_altitude_m";
    // Added for the Mach schedule of the climb's dynamic pressure (at the end, so earlier value references stay)
    transonic_dynamic_pressure_pa: Real, Parameter, Fixed, "Pa", start Some(P::DEFAULT.transonic_dynamic_pressure_pa), "Dynamic pressure the constant-q law holds up to transonic_end_mach (the transonic drag rise is crossed at it)";
    transonic_end_mach: Real, Parameter, Fixed, "", start Some(P::DEFAULT.transonic_end_mach), min 0.0, "Mach number up to which transonic_dynamic_pressure_pa is held";
    climb_q_mach: Real, Parameter, Fixed, "", start Some(P::DEFAULT.climb_q_mach), "Mach number from which climb_dynamic_pressure_pa is held (the target rises linearly in Mach from transonic_end_mach)";
}
