//! The variable table of `arcc_engine`: every variable of `rocket_engine` under the same name
//! (docs/interfaces.md), plus `duct_equivalence_ratio`, the station states and the geometry.
//! Parameter starts are [`ArccParams::DEFAULT`].

use arcc::engine::ArccParams as P;

use std::f64::consts::PI;

arcc::fmi2_variables! {
    ramp_angle_rad: Real, Parameter, Fixed, "rad", start Some(P::DEFAULT.ramp_angle_rad), min 0.0, max 0.5, "Forebody compression-ramp angle";
    ramp_length_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.ramp_length_m), min 0.0, "Forebody ramp length, nose to inlet lip";
    capture_width_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.capture_width_m), min 0.0, "Capture (duct) width b";
    capture_height_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.capture_height_m), min 0.0, "Capture (duct) height h; A1 = b h, the duct's constant area";
    strut_count: Integer, Parameter, Fixed, "", start Some(P::DEFAULT.strut_count as f64), min 1.0, max 64.0, "Number of struts, one rocket engine each";
    strut_blockage_m2: Real, Parameter, Fixed, "m2", start Some(P::DEFAULT.strut_blockage_m2), min 0.0, "Strut frontal area besides the rocket exits, all struts";
    strut_drag_coefficient: Real, Parameter, Fixed, "", start Some(P::DEFAULT.strut_drag_coefficient), min 0.0, "Strut drag coefficient on its frontal area and the station-1 dynamic pressure";
    rocket_throat_area_m2: Real, Parameter, Fixed, "m2", start Some(P::DEFAULT.rocket_throat_area_m2), min 0.0, "Throat area of one rocket engine";
    rocket_expansion_ratio: Real, Parameter, Fixed, "", start Some(P::DEFAULT.rocket_expansion_ratio), min 1.0, max 400.0, "Rocket nozzle area ratio Ae/A*";
    chamber_pressure_max_pa: Real, Parameter, Fixed, "Pa", start Some(P::DEFAULT.chamber_pressure_max_pa), min 1.0e5, max 3.0e7, "Chamber pressure at full throttle";
    chamber_pressure_min_pa: Real, Parameter, Fixed, "Pa", start Some(P::DEFAULT.chamber_pressure_min_pa), min 0.0, max 3.0e7, "Lowest running chamber pressure";
    mixing_length_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.mixing_length_m), min 0.0, "Mixing length, stations 3 to 4";
    combustor_length_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.combustor_length_m), min 0.0, "Combustor length, stations 4 to 5";
    nozzle_ramp_angle_rad: Real, Parameter, Fixed, "rad", start Some(P::DEFAULT.nozzle_ramp_angle_rad), min 0.0, max 0.35, "External-nozzle ramp angle of the aft underbody";
    nozzle_ramp_length_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.nozzle_ramp_length_m), min 0.0, "External-nozzle ramp length";
    nozzle_ramp_start_aft_of_cg_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.nozzle_ramp_start_aft_of_cg_m), "Start of the external-nozzle ramp aft of the centre of gravity";
    thrust_offset_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.thrust_offset_m), "Thrust line below the c.g. (nose-up moment for positive thrust)";
    wall_roughness_m: Real, Parameter, Fixed, "m", start Some(P::DEFAULT.wall_roughness_m), min 0.0, "Equivalent sand roughness of the duct walls";
    wall_temperature_k: Real, Parameter, Fixed, "K", start Some(P::DEFAULT.wall_temperature_k), min 0.0, "Duct wall temperature";
    heat_release_shape: Real, Parameter, Fixed, "", start Some(P::DEFAULT.heat_release_shape), min 1.0, max 10.0, "Heat-release shape theta of the burner's mixing efficiency theta x/(1 + (theta - 1) x), x the fraction of the burner length";
    inlet_subsonic_recovery: Real, Parameter, Fixed, "", start Some(P::DEFAULT.inlet_subsonic_recovery), min 0.0, max 1.0, "Total-pressure recovery of the subsonic inlet";
    airbreathing_q_min_pa: Real, Parameter, Fixed, "Pa", start Some(P::DEFAULT.airbreathing_q_min_pa), min 0.0, "In supersonic flight below this dynamic pressure the duct takes no air";
    mach: Real, Input, Continuous, "", start Some(0.0), min 0.0, max 40.0, "Flight Mach number";
    ambient_pressure_pa: Real, Input, Continuous, "Pa", start Some(101325.0), min 0.0, max 1.0e7, "Ambient pressure";
    ambient_temperature_k: Real, Input, Continuous, "K", start Some(288.15), min 100.0, max 3000.0, "Ambient temperature";
    alpha_rad: Real, Input, Continuous, "rad", start Some(0.0), min -PI, max PI, "Angle of attack (beyond 0.7 rad the duct is taken to be closed: the rockets fire alone)";
    throttle: Real, Input, Continuous, "", start Some(0.0), min 0.0, max 1.0, "Throttle: chamber pressure over its maximum (0 = off)";
    mixture_ratio: Real, Input, Continuous, "", start Some(6.0), min 3.0, max 8.0, "Rocket oxidizer-to-fuel mass ratio O/F";
    duct_equivalence_ratio: Real, Input, Continuous, "", start Some(1.0), min 0.0, max 4.0, "Overall equivalence ratio of the air with all the hydrogen (rocket excess plus duct fuel, which is injected up to it)";
    propellant_exhausted: Boolean, Input, Discrete, "", start Some(0.0), "The tanks are empty (from vehicle_dynamics): the engine gives nothing";
    thrust_axial_n: Real, Output, Continuous, "N", start None, "Thrust along body x (stream thrust of the internal flow from station 1 to the end of the expansion)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    thrust_normal_n: Real, Output, Continuous, "N", start None, "Force along body z: the external-nozzle ramp pressure, upward", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    thrust_moment_nm: Real, Output, Continuous, "N.m", start None, "Engine pitching moment about the c.g., nose-up positive", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    propellant_flow_kg_s: Real, Output, Continuous, "kg/s", start None, "All propellant: LOX, rocket LH2, duct LH2 and coolant", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    lox_flow_kg_s: Real, Output, Continuous, "kg/s", start None, "Liquid oxygen flow", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    lh2_flow_kg_s: Real, Output, Continuous, "kg/s", start None, "Liquid hydrogen flow: rockets, duct injection and transpiration coolant", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    air_flow_kg_s: Real, Output, Continuous, "kg/s", start None, "Air through the duct", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    specific_impulse_s: Real, Output, Continuous, "s", start None, "Specific impulse on all propellant (0 when off)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    thrust_augmentation: Real, Output, Continuous, "", start None, "Thrust over the same rockets' thrust alone at the same ambient pressure", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    operating_phase: Integer, Output, Discrete, "", start None, "0 ejector, 1 ram, 2 scram, 3 rocket", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    chamber_pressure_pa: Real, Output, Continuous, "Pa", start None, "Rocket chamber pressure (0 when off)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    nozzle_exit_pressure_ratio: Real, Output, Continuous, "", start None, "Exit pressure of the expansion over ambient (capped at 1e6; 0 when off)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    nozzle_exit_mach: Real, Output, Continuous, "", start None, "Mach number at the end of the expansion (0 when off)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    nozzle_separated: Boolean, Output, Discrete, "", start None, "The rocket-phase jet has separated from the duct and ramp it cannot fill (false while the duct breathes)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_1_pressure_pa: Real, Output, Continuous, "Pa", start None, "Static pressure at station 1 (inlet, air)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_1_temperature_k: Real, Output, Continuous, "K", start None, "Static temperature at station 1 (inlet, air)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_1_mach: Real, Output, Continuous, "", start None, "Mach number at station 1 (inlet, air)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_2_pressure_pa: Real, Output, Continuous, "Pa", start None, "Static pressure at station 2 (rocket exit)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_2_temperature_k: Real, Output, Continuous, "K", start None, "Static temperature at station 2 (rocket exit)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_2_mach: Real, Output, Continuous, "", start None, "Mach number at station 2 (rocket exit)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_3_pressure_pa: Real, Output, Continuous, "Pa", start None, "Static pressure at station 3 (start of mixing, air side)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_3_temperature_k: Real, Output, Continuous, "K", start None, "Static temperature at station 3 (start of mixing, air side)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_3_mach: Real, Output, Continuous, "", start None, "Mach number at station 3 (start of mixing, air side)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_4_pressure_pa: Real, Output, Continuous, "Pa", start None, "Static pressure at station 4 (start of burning)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_4_temperature_k: Real, Output, Continuous, "K", start None, "Static temperature at station 4 (start of burning)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_4_mach: Real, Output, Continuous, "", start None, "Mach number at station 4 (start of burning)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_5_pressure_pa: Real, Output, Continuous, "Pa", start None, "Static pressure at station 5 (burner exit)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_5_temperature_k: Real, Output, Continuous, "K", start None, "Static temperature at station 5 (burner exit)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_5_mach: Real, Output, Continuous, "", start None, "Mach number at station 5 (burner exit)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_e_pressure_pa: Real, Output, Continuous, "Pa", start None, "Static pressure at station e (end of the external expansion)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_e_temperature_k: Real, Output, Continuous, "K", start None, "Static temperature at station e (end of the external expansion)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    station_e_mach: Real, Output, Continuous, "", start None, "Mach number at station e (end of the external expansion)", deps [mach, ambient_pressure_pa, ambient_temperature_k, alpha_rad, throttle, mixture_ratio, duct_equivalence_ratio, propellant_exhausted];
    // Dispersion factors (at the end, so earlier value references stay)
    thrust_scale: Real, Parameter, Fixed, "", start Some(1.0), min 0.5, max 2.0, "Factor on the thrust, forces and moment (dispersion studies; the flows follow thrust over Isp)";
    isp_scale: Real, Parameter, Fixed, "", start Some(1.0), min 0.5, max 2.0, "Factor on the specific impulse (dispersion studies: the propellant flows are divided by it)";
    min_throttle: Real, Output, Discrete, "", start None, "Lowest running throttle, chamber_pressure_min_pa / chamber_pressure_max_pa: a throttle in (0, min_throttle) runs at min_throttle (docs/interfaces.md, throttle floor)", deps [];
}
