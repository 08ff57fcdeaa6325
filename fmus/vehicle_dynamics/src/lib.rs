//! The `vehicle_dynamics` FMU: maps FMI variables onto [`arcc::dynamics::Vehicle`]. Nothing
//! else lives here.

use arcc::dynamics::{Vehicle, VehicleInputs, VehicleParams};
use arcc::fmi2::{Model, ModelError, Values};
use serde::{Deserialize, Serialize};

mod variables;
pub use variables::{Vr, VARIABLES};

/// The FMU model: the core vehicle, built at initialization.
#[derive(Clone, Serialize, Deserialize)]
pub struct VehicleDynamics {
    vehicle: Option<Vehicle>,
}

fn params(v: &Values) -> VehicleParams {
    VehicleParams {
        launch_latitude_rad: v.real(Vr::launch_latitude_rad),
        launch_longitude_rad: v.real(Vr::launch_longitude_rad),
        launch_altitude_m: v.real(Vr::launch_altitude_m),
        runway_heading_rad: v.real(Vr::runway_heading_rad),
        dry_mass_kg: v.real(Vr::dry_mass_kg),
        propellant_mass_kg: v.real(Vr::propellant_mass_kg),
        pitch_inertia_kg_m2: v.real(Vr::pitch_inertia_kg_m2),
        runway_friction: v.real(Vr::runway_friction),
        max_ground_pitch_rad: v.real(Vr::max_ground_pitch_rad),
        j2_enabled: v.boolean(Vr::j2_enabled),
        max_integration_step_s: v.real(Vr::max_integration_step_s),
        start_in_flight: v.boolean(Vr::start_in_flight),
        initial_altitude_m: v.real(Vr::initial_altitude_m),
        initial_speed_m_s: v.real(Vr::initial_speed_m_s),
        initial_flight_path_angle_rad: v.real(Vr::initial_flight_path_angle_rad),
        initial_heading_rad: v.real(Vr::initial_heading_rad),
        initial_pitch_rad: v.real(Vr::initial_pitch_rad),
    }
}

fn inputs(v: &Values) -> VehicleInputs {
    VehicleInputs {
        thrust_axial_n: v.real(Vr::thrust_axial_n),
        thrust_normal_n: v.real(Vr::thrust_normal_n),
        thrust_moment_nm: v.real(Vr::thrust_moment_nm),
        lift_n: v.real(Vr::lift_n),
        drag_n: v.real(Vr::drag_n),
        aero_moment_nm: v.real(Vr::aero_moment_nm),
        control_moment_nm: v.real(Vr::control_moment_nm),
        propellant_flow_kg_s: v.real(Vr::propellant_flow_kg_s),
    }
}

impl VehicleDynamics {
    fn vehicle(&mut self) -> Result<&mut Vehicle, ModelError> {
        self.vehicle
            .as_mut()
            .ok_or_else(|| ModelError::Error("vehicle_dynamics is not initialized".into()))
    }
}

impl Model for VehicleDynamics {
    const MODEL_IDENTIFIER: &'static str = "vehicle_dynamics";
    const GUID: &'static str = "{6f1d3a52-9b7e-4c1a-8d2e-0a5c7e9b1f34}";
    const DESCRIPTION: &'static str = "Spaceplane point mass with pitch dynamics over a rotating WGS-84 Earth with J2 gravity, runway roll and liftoff, mass depletion, the US Standard Atmosphere 1976 and osculating orbit elements";
    const DEFAULT_EXPERIMENT: (f64, f64) = (600.0, 0.01);

    fn variables() -> &'static [arcc::fmi2::Variable] {
        VARIABLES
    }

    fn new() -> Self {
        Self { vehicle: None }
    }

    fn initialize(&mut self, values: &Values, start_time_s: f64) -> Result<(), ModelError> {
        let vehicle = Vehicle::new(params(values), start_time_s)
            .map_err(|e| ModelError::Error(e.to_string()))?;
        self.vehicle = Some(vehicle);
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values) -> Result<(), ModelError> {
        let nav = self
            .vehicle()?
            .navigation()
            .map_err(|e| ModelError::Error(e.to_string()))?;
        v.set_real(Vr::altitude_m, nav.altitude_m);
        v.set_real(Vr::latitude_rad, nav.latitude_rad);
        v.set_real(Vr::longitude_rad, nav.longitude_rad);
        v.set_real(Vr::downrange_m, nav.downrange_m);
        v.set_real(Vr::speed_m_s, nav.speed_m_s);
        v.set_real(Vr::inertial_speed_m_s, nav.inertial_speed_m_s);
        v.set_real(Vr::flight_path_angle_rad, nav.flight_path_angle_rad);
        v.set_real(Vr::heading_rad, nav.heading_rad);
        v.set_real(Vr::pitch_rad, nav.pitch_rad);
        v.set_real(Vr::pitch_rate_rad_s, nav.pitch_rate_rad_s);
        v.set_real(Vr::alpha_rad, nav.alpha_rad);
        v.set_real(Vr::mach, nav.mach);
        v.set_real(Vr::dynamic_pressure_pa, nav.dynamic_pressure_pa);
        v.set_real(Vr::ambient_pressure_pa, nav.ambient_pressure_pa);
        v.set_real(Vr::ambient_temperature_k, nav.ambient_temperature_k);
        v.set_real(Vr::ambient_density_kg_m3, nav.ambient_density_kg_m3);
        v.set_real(Vr::speed_of_sound_m_s, nav.speed_of_sound_m_s);
        v.set_real(Vr::mass_kg, nav.mass_kg);
        v.set_real(Vr::propellant_remaining_kg, nav.propellant_remaining_kg);
        v.set_real(Vr::apoapsis_altitude_m, nav.apoapsis_altitude_m);
        v.set_real(Vr::periapsis_altitude_m, nav.periapsis_altitude_m);
        v.set_real(Vr::inclination_rad, nav.inclination_rad);
        v.set_real(Vr::specific_energy_j_kg, nav.specific_energy_j_kg);
        v.set_real(Vr::load_factor, nav.load_factor);
        v.set_real(Vr::position_eci_x_m, nav.position_eci_x_m);
        v.set_real(Vr::position_eci_y_m, nav.position_eci_y_m);
        v.set_real(Vr::position_eci_z_m, nav.position_eci_z_m);
        v.set_real(Vr::velocity_eci_x_m_s, nav.velocity_eci_x_m_s);
        v.set_real(Vr::velocity_eci_y_m_s, nav.velocity_eci_y_m_s);
        v.set_real(Vr::velocity_eci_z_m_s, nav.velocity_eci_z_m_s);
        v.set_boolean(Vr::on_ground, nav.on_ground);
        v.set_boolean(Vr::propellant_exhausted, nav.propellant_exhausted);
        Ok(())
    }

    fn do_step(&mut self, values: &Values, time_s: f64, step_s: f64) -> Result<(), ModelError> {
        let u = inputs(values);
        self.vehicle()?
            .step(&u, time_s, step_s)
            .map_err(|e| ModelError::Error(e.to_string()))
    }
}

arcc::export_fmi2!(VehicleDynamics);
