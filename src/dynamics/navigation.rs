//! The navigation outputs of the vehicle: position, velocity, attitude, air data, mass and
//! orbit, all computed from the state (never from the inputs of the current step).

use super::earth::great_circle_m;
use super::frames::LocalFrame;
use super::ground;
use super::orbit;
use super::vehicle::{earth_angle_rad, Mode, Vehicle};
use crate::atmosphere::{ussa1976_extended, AtmosphereError};
use crate::constants::G0_M_S2;
use serde::Serialize;

/// Everything the vehicle publishes; the field names are the FMU's output names.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Navigation {
    /// Geodetic altitude above WGS-84 (m).
    pub altitude_m: f64,
    /// Geodetic latitude (rad).
    pub latitude_rad: f64,
    /// Longitude (rad).
    pub longitude_rad: f64,
    /// Great-circle distance from the runway start on the mean sphere (m).
    pub downrange_m: f64,
    /// Earth-relative speed (m/s).
    pub speed_m_s: f64,
    /// Inertial speed (m/s).
    pub inertial_speed_m_s: f64,
    /// Flight-path angle of the Earth-relative velocity (rad).
    pub flight_path_angle_rad: f64,
    /// Heading of the Earth-relative velocity from north (rad).
    pub heading_rad: f64,
    /// Pitch above the local horizontal (rad).
    pub pitch_rad: f64,
    /// Inertial pitch rate (rad/s).
    pub pitch_rate_rad_s: f64,
    /// Angle of attack, pitch − flight-path angle (rad).
    pub alpha_rad: f64,
    /// Mach number.
    pub mach: f64,
    /// Dynamic pressure ½ρV² (Pa).
    pub dynamic_pressure_pa: f64,
    /// Ambient pressure (Pa).
    pub ambient_pressure_pa: f64,
    /// Ambient temperature (K).
    pub ambient_temperature_k: f64,
    /// Ambient density (kg/m³).
    pub ambient_density_kg_m3: f64,
    /// Speed of sound (m/s).
    pub speed_of_sound_m_s: f64,
    /// Mass (kg).
    pub mass_kg: f64,
    /// Propellant left (kg).
    pub propellant_remaining_kg: f64,
    /// LOX left (kg; zero with a common tank).
    pub lox_remaining_kg: f64,
    /// LH2 left (kg; zero with a common tank).
    pub lh2_remaining_kg: f64,
    /// Osculating apoapsis altitude above the equatorial radius (m).
    pub apoapsis_altitude_m: f64,
    /// Osculating periapsis altitude above the equatorial radius (m).
    pub periapsis_altitude_m: f64,
    /// Orbit inclination (rad).
    pub inclination_rad: f64,
    /// Specific orbital energy (J/kg).
    pub specific_energy_j_kg: f64,
    /// Non-gravitational acceleration over g0 (what an accelerometer reads), from the inputs
    /// of the last step.
    pub load_factor: f64,
    /// ECI position x (m).
    pub position_eci_x_m: f64,
    /// ECI position y (m).
    pub position_eci_y_m: f64,
    /// ECI position z (m).
    pub position_eci_z_m: f64,
    /// ECI velocity x (m/s).
    pub velocity_eci_x_m_s: f64,
    /// ECI velocity y (m/s).
    pub velocity_eci_y_m_s: f64,
    /// ECI velocity z (m/s).
    pub velocity_eci_z_m_s: f64,
    /// Rolling on the runway.
    pub on_ground: bool,
    /// The propellant is used up: either tank is empty.
    pub propellant_exhausted: bool,
}

impl Vehicle {
    /// The navigation outputs of the current state.
    pub fn navigation(&self) -> Result<Navigation, AtmosphereError> {
        let (r, v) = self.inertial_state();
        let frame = LocalFrame::at(&r, &v, earth_angle_rad(self.time_s), self.heading_hint_rad);
        let g = frame.geodetic;
        let mut air = ussa1976_extended(g.altitude_m)?;
        air.density_kg_m3 *= self.params.density_scale;
        air.pressure_pa *= self.params.density_scale;
        let el = orbit::elements(&r, &v);
        let p = &self.params;
        let u = &self.last_inputs;
        let (speed, gamma) = match self.mode {
            Mode::Ground { v_m_s, .. } => (v_m_s, 0.0),
            Mode::Flight { .. } => (frame.speed_m_s, frame.flight_path_angle_rad()),
        };
        let specific_force_n = match self.mode {
            Mode::Ground { runway, v_m_s, .. } => {
                let gf = ground::forces(
                    &runway,
                    u,
                    self.pitch_rad,
                    v_m_s,
                    self.mass_kg(),
                    p.runway_friction,
                );
                gf.along_n.hypot(gf.vertical_n + gf.normal_n.max(0.0))
            }
            Mode::Flight { .. } => frame.applied_force(self.pitch_rad, u).norm(),
        };
        Ok(Navigation {
            altitude_m: g.altitude_m,
            latitude_rad: g.latitude_rad,
            longitude_rad: g.longitude_rad,
            downrange_m: great_circle_m(
                p.launch_latitude_rad,
                p.launch_longitude_rad,
                g.latitude_rad,
                g.longitude_rad,
            ),
            speed_m_s: speed,
            inertial_speed_m_s: v.norm(),
            flight_path_angle_rad: gamma,
            heading_rad: frame.heading_rad(),
            pitch_rad: self.pitch_rad,
            pitch_rate_rad_s: self.pitch_rate_rad_s,
            alpha_rad: self.pitch_rad - gamma,
            mach: speed / air.speed_of_sound_m_s,
            dynamic_pressure_pa: 0.5 * air.density_kg_m3 * speed * speed,
            ambient_pressure_pa: air.pressure_pa,
            ambient_temperature_k: air.temperature_k,
            ambient_density_kg_m3: air.density_kg_m3,
            speed_of_sound_m_s: air.speed_of_sound_m_s,
            mass_kg: self.mass_kg(),
            propellant_remaining_kg: self.tanks.total_kg(),
            lox_remaining_kg: self.tanks.lox_kg,
            lh2_remaining_kg: self.tanks.lh2_kg,
            apoapsis_altitude_m: el.apoapsis_altitude_m,
            periapsis_altitude_m: el.periapsis_altitude_m,
            inclination_rad: el.inclination_rad,
            specific_energy_j_kg: el.specific_energy_j_kg,
            load_factor: specific_force_n / (self.mass_kg() * G0_M_S2),
            position_eci_x_m: r.x,
            position_eci_y_m: r.y,
            position_eci_z_m: r.z,
            velocity_eci_x_m_s: v.x,
            velocity_eci_y_m_s: v.y,
            velocity_eci_z_m_s: v.z,
            on_ground: self.on_ground(),
            propellant_exhausted: self.tanks.exhausted(),
        })
    }
}
