//! The `vehicle_dynamics` FMU: maps FMI variables onto [`arcc::dynamics::Vehicle`]. Nothing
//! else lives here.

use arcc::dynamics::{Vehicle, VehicleInputs, VehicleParams};
use arcc::fmi2::{Adapter, CoreModel, ModelError, Values, Variable};

mod variables;
pub use variables::{Vr, VARIABLES};

/// The mapping of the variables onto the vehicle.
pub struct Mapping;

/// The FMU model.
pub type VehicleDynamics = Adapter<Mapping>;

impl CoreModel for Mapping {
    type Params = VehicleParams;
    type Core = Vehicle;
    const MODEL_IDENTIFIER: &'static str = "vehicle_dynamics";
    const GUID: &'static str = "{6f1d3a52-9b7e-4c1a-8d2e-0a5c7e9b1f34}";
    const DESCRIPTION: &'static str = "Spaceplane point mass with pitch dynamics over a rotating WGS-84 Earth with J2 gravity, runway roll and liftoff, mass depletion, the US Standard Atmosphere 1976 and osculating orbit elements";
    const DEFAULT_EXPERIMENT: (f64, f64) = (600.0, 0.01);

    fn variables() -> &'static [Variable] {
        VARIABLES
    }

    fn params(v: &Values) -> VehicleParams {
        arcc::read_fields! { v, Vr, VehicleParams {
            launch_latitude_rad, launch_longitude_rad, launch_altitude_m, runway_heading_rad,
            dry_mass_kg, propellant_mass_kg, pitch_inertia_kg_m2, runway_friction,
            max_ground_pitch_rad, j2_enabled, max_integration_step_s, start_in_flight,
            initial_altitude_m, initial_speed_m_s, initial_flight_path_angle_rad,
            initial_heading_rad, initial_pitch_rad, lox_mass_kg, lh2_mass_kg, density_scale,
        } }
    }

    fn build(p: &VehicleParams, _: &Values, start_time_s: f64) -> Result<Vehicle, ModelError> {
        Ok(Vehicle::new(*p, start_time_s)?)
    }

    fn outputs(vehicle: &mut Vehicle, v: &mut Values) -> Result<(), ModelError> {
        let nav = vehicle.navigation()?;
        // The J2 apsides are a pure function of the ECI state: when the state published last
        // time is bit for bit the same (outputs read again after new inputs), keep them.
        let eci = |v: &Values| {
            [
                Vr::position_eci_x_m,
                Vr::position_eci_y_m,
                Vr::position_eci_z_m,
                Vr::velocity_eci_x_m_s,
                Vr::velocity_eci_y_m_s,
                Vr::velocity_eci_z_m_s,
            ]
            .map(|r| v.real(r).to_bits())
        };
        let before = eci(v);
        let seen = v.real(Vr::j2_periapsis_altitude_m) != 0.0;
        arcc::write_fields! { v, nav, Vr, [
            altitude_m, latitude_rad, longitude_rad, downrange_m, speed_m_s, inertial_speed_m_s,
            flight_path_angle_rad, heading_rad, pitch_rad, pitch_rate_rad_s, alpha_rad, mach,
            dynamic_pressure_pa, ambient_pressure_pa, ambient_temperature_k, ambient_density_kg_m3,
            speed_of_sound_m_s, mass_kg, propellant_remaining_kg, apoapsis_altitude_m,
            periapsis_altitude_m, inclination_rad, specific_energy_j_kg, load_factor,
            position_eci_x_m, position_eci_y_m, position_eci_z_m, velocity_eci_x_m_s,
            velocity_eci_y_m_s, velocity_eci_z_m_s, on_ground, propellant_exhausted,
            lox_remaining_kg, lh2_remaining_kg,
        ] }
        if seen && eci(v) == before {
            return Ok(());
        }
        let j2 = vehicle.free_orbit.published(
            [
                nav.position_eci_x_m,
                nav.position_eci_y_m,
                nav.position_eci_z_m,
            ],
            [
                nav.velocity_eci_x_m_s,
                nav.velocity_eci_y_m_s,
                nav.velocity_eci_z_m_s,
            ],
            (nav.periapsis_altitude_m, nav.apoapsis_altitude_m),
            vehicle.params.j2_enabled,
        );
        v.set_real(Vr::j2_periapsis_altitude_m, j2.periapsis_altitude_m);
        v.set_real(Vr::j2_apoapsis_altitude_m, j2.apoapsis_altitude_m);
        Ok(())
    }

    fn step(vehicle: &mut Vehicle, v: &Values, time_s: f64, step_s: f64) -> Result<(), ModelError> {
        let u = arcc::read_fields! { v, Vr, VehicleInputs {
            thrust_axial_n, thrust_normal_n, thrust_moment_nm, lift_n, drag_n, aero_moment_nm,
            control_moment_nm, propellant_flow_kg_s, lox_flow_kg_s, lh2_flow_kg_s,
        } };
        Ok(vehicle.step(&u, time_s, step_s)?)
    }
}

arcc::export_fmi2!(VehicleDynamics);
arcc::export_fmi3!(VehicleDynamics);
